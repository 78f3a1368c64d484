// Leg planning (docs/design.md, "Which leg lengths?"): at each place of foot A, the leg lengths
// within the robot's limits [robot.leg_min, robot.leg_max] that hold it best by one objective;
// and the one pair of lengths that holds it best over a whole range of q (a robust design).
#pragma once

#include <array>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "footing/analysis.hpp"
#include "footing/sweep.hpp"

namespace footing {

/// What "best" means: the least μ* (the factor of docs/model.md §4.2 with per-foot friction),
/// the largest CoM margin (§4.4, m), or the largest critical tilt (§4.7), the smaller of its two
/// ends, an end without bound counting as π/2 (rad).
enum class PlanObjective { mu_star, margin, tilt };
std::string_view to_string(PlanObjective objective);
/// "mu_star", "margin" or "tilt"; throws std::invalid_argument otherwise.
PlanObjective parse_plan_objective(const std::string& text);

/// How the planner searches. Lengths outside the robot's limits are never tried.
struct PlanOptions {
  PlanObjective objective = PlanObjective::mu_star;
  std::optional<Foot> fixed_leg;  ///< this leg keeps the model's length
  bool fixed_sum = false;         ///< L1 + L2 keeps the model's sum (with fixed_leg: refused)
  /// Coarse grid points along each free direction (≥ 3): the global stage.
  int grid = 11;
  /// Grid cells refined locally (the best local minima of the grid, in order).
  int refine = 3;
  /// Local refinement stops when the candidates lie within this of each other, m.
  double leg_tolerance = 1e-7;
  /// Objective values within this of the best tie (a plateau), relative to max(1, |best|).
  double tie_tolerance = 1e-9;
  /// A followed optimum worse than the best by more than this (relative to max(1, |best|)) is a
  /// jump: above what the refinement's own leg tolerance can cost at a kink.
  double jump_tolerance = 1e-6;
};

/// The grid points that tie the best value, when there are at least two: the optimum is not one
/// pair of lengths. The extent is that of those grid points, so known to one grid step.
struct Plateau {
  std::array<double, 2> leg_A{}, leg_B{};  ///< least and greatest L1, and L2, among them, m
  long points = 0;                         ///< grid points that tie
  long grid_points = 0;                    ///< grid points searched
};

/// The tie-break on a plateau: the tying grid point farthest from every grid point that does not
/// tie (the most room for error in the lengths), then the nearest to the model's own lengths.
inline constexpr std::string_view kPlateauTieBreak =
    "the tying grid point farthest from the plateau's edge, then nearest the scenario's legs";

/// The choice at one q.
struct LegChoice {
  double q = 0;                         ///< x of foot A, m
  std::array<double, 2> leg_lengths{};  ///< L1, L2, m
  /// The objective at the choice (μ* factor, margin in m, or tilt in rad); null when no leg pair
  /// in the limits has one (no pose, or no equilibrium at any friction).
  std::optional<double> value;
  std::optional<Plateau> plateau;
  /// The best choice is on another branch than at the previous q of the schedule: no choice as
  /// good continues from the previous legs (the optimum followed from them is worse here), so the
  /// legs must change by a jump to stay best. Always false at the first q. Where false and off a
  /// plateau, a schedule's legs are the previous q's followed (a local refinement from them at
  /// this q), as good as the best here within PlanOptions::jump_tolerance.
  bool jump = false;
  Analysis analysis;  ///< the full analysis with the chosen legs (docs/model.md §3, §4)
};

/// The model with other leg lengths: only the robot is compiled again (the terrain is shared).
/// Throws SpecError for lengths outside the limits.
Model with_leg_lengths(const Model& model, const std::array<double, 2>& leg_lengths);

/// The objective's value for one analysis (null where it has none); larger is better for margin
/// and tilt, smaller for μ*.
std::optional<double> plan_value(PlanObjective objective, const Analysis& analysis);

/// Throws std::invalid_argument when the options cannot be planned for this model: fixed_leg
/// with fixed_sum, a grid below 3, or a fixed sum no lengths in the limits reach.
void check_plan_options(const Model& model, const PlanOptions& options);

/// The best leg lengths at q. Throws std::invalid_argument for fixed_leg with fixed_sum, a grid
/// below 3, or a fixed sum no lengths in the limits reach.
LegChoice plan_at(const Model& model, Workspace& ws, double q, const PlanOptions& options = {});

/// plan_at at every q, on options' threads (the shard does not apply), with the jump markers
/// between consecutive q. The result does not depend on the thread count.
std::vector<LegChoice> plan(const Model& model, const QValues& q, const PlanOptions& options = {},
                            const RunOptions& run = {});

/// A stretch of consecutive q of a schedule that all hold, or all do not.
struct HoldInterval {
  double from = 0, to = 0;  ///< the first and last q of the stretch, m
  bool holds = false;       ///< the chosen legs are in equilibrium at the configured friction
};
/// The stretches of a schedule where some leg pair holds (the choice is feasible) and where none
/// does: the traversability verdict with the legs adapted at each q.
std::vector<HoldInterval> hold_intervals(const std::vector<LegChoice>& schedule);

/// The one pair of lengths best in the worst case over the q (minimax for μ*, maximin for margin
/// and tilt). Lengths with fewer q where the objective has no value come first; among those
/// with as few, the best worst value.
struct RobustDesign {
  std::array<double, 2> leg_lengths{};  ///< m
  long missing = 0;  ///< q where the objective has no value with these legs (no pose, no μ*, …)
  /// The worst value over the q that have one; null when none has.
  std::optional<double> worst_value;
  double worst_q = 0;  ///< the first q where the worst value (or, with missing > 0, none) is, m
  std::optional<Plateau> plateau;  ///< when several grid points tie
};

/// The robust design over the q (fixed_leg and fixed_sum apply as in plan_at), on run's threads.
RobustDesign robust_design(const Model& model, const QValues& q, const PlanOptions& options = {},
                           const RunOptions& run = {});

// ---------------------------------------------------------------------------------------------
// What `footing plan` writes (docs/cli.md)

/// A plan over a range of q, as `footing plan` reports it: the schedule, the traversability
/// verdict and, when asked for, the robust design with its value at every q.
struct PlanReport {
  PlanOptions options;
  std::vector<LegChoice> schedule;
  std::vector<HoldInterval> holds;                   ///< hold_intervals(schedule)
  std::optional<RobustDesign> robust;                ///< with robust
  std::vector<std::optional<double>> robust_values;  ///< the objective at the robust legs, per q
};

/// The schedule, its verdict and (with `robust`) the robust design.
PlanReport plan_report(const Model& model, const QValues& q, const PlanOptions& options,
                       bool robust, const RunOptions& run = {});

/// The JSON document: objective, freedom, leg limits, tie-break, `plan` (per q: q, leg_lengths,
/// objective, value, plateau, jump and the pose document of `footing pose --format json` at the
/// choice), `traversable` and `robust`.
nlohmann::ordered_json to_json(const Model& model, const PlanReport& report);
/// The schedule as CSV: q, L1, L2, value, plateau, jump, holds (and robust_value with a robust
/// design), header first.
std::string plan_csv(const PlanReport& report);
/// The same columns as a NumPy structured array (.npy format 1.0).
std::string plan_npy(const PlanReport& report);
/// A table a person reads: the schedule, the verdict and the robust design.
std::string plan_table(const Model& model, const PlanReport& report);

}  // namespace footing
