// Where the robot stands: the intervals of q over which it holds at the configured friction, and
// why it does not elsewhere (docs/design.md, "Where can it stand?").
#pragma once

#include <array>
#include <optional>
#include <string_view>
#include <vector>

#include "footing/analysis.hpp"

namespace footing {

/// Why the robot does not hold at a q, in the words of the pose and statics outcomes.
enum class StandReason {
  none,              ///< it holds: equilibrium exists at the configured μ
  mu_star_above_mu,  ///< equilibrium needs more friction than configured: μ* > μ
  no_equilibrium,    ///< no friction gives equilibrium (μ* does not exist)
  no_pose            ///< there is no rest pose (see no_pose_reason)
};
std::string_view to_string(StandReason r);  ///< "" for none

/// One interval of q over which the robot's answer stays the same: whether it holds, why not,
/// what touches, whether the body touches.
struct StandInterval {
  double from = 0, to = 0;  ///< m, the interval's ends (of foot A's place q)
  bool holds = false;       ///< equilibrium exists at the configured μ
  StandReason reason = StandReason::no_pose;
  NoPoseReason no_pose_reason = NoPoseReason::none;  ///< with reason no_pose
  /// The contacts' features (foot A's, the second contact's), as the pose names them; null
  /// without a pose.
  std::optional<std::array<Feature, 2>> features;
  bool body_contact = false;  ///< the pose's body_contact (false without a pose)
  /// The least and largest μ* over the interval (with per-foot friction the factor k on the
  /// configured pair, as the map's mu_star); null where μ* exists nowhere in it.
  std::optional<double> mu_star_min, mu_star_max;
  /// The least support margin over the interval, m (+∞ where the support interval has no finite
  /// end anywhere); null where the support interval is empty throughout.
  std::optional<double> margin_min;
};

/// Options of `stand`.
struct StandOptions {
  /// Friction coefficients [foot A's contact, the second contact], ≥ 0; default the robot's
  /// static coefficients (as StaticsOptions::mu).
  std::optional<std::array<double, 2>> mu;
  /// Width, m, to which each interval end is bracketed: the end reported is the middle of a
  /// bracket [a, b], b − a ≤ tolerance, with the one answer at a and the other at b.
  double tolerance = 1e-10;
  /// Width, m, to which each interior extremum of μ* and of the margin is located.
  double extremum_tolerance = 1e-10;
};

/// What `stand` found over [from, to].
struct Stand {
  double from = 0, to = 0;     ///< m, the range asked for
  long seeds = 0;              ///< the seeds asked for
  std::array<double, 2> mu{};  ///< the coefficients used
  bool per_foot = false;       ///< mu[0] ≠ mu[1]: μ* is the factor k
  /// In order, covering [from, to]: intervals[0].from = from, each interval's `to` the next's
  /// `from`, the last's `to` = to; neighbours differ in holds, reason, features or body contact.
  std::vector<StandInterval> intervals;
  long analyses = 0;  ///< the analyses computed (seeds, brackets and extremum searches)
};

/// The most seeds one call takes: every analysis is kept, about 56 bytes, until the intervals are
/// assembled.
inline constexpr long kMaxStandSeeds = 1'000'000;

/// The intervals of q in [from, to] where the robot holds, and where and why it does not.
/// `count` evenly spaced seeds (both ends included) find the changes; each change between two
/// neighbouring seeds is bracketed by bisection on the answer itself to `options.tolerance`.
/// Within each interval every seed that is a local extremum of μ* (or a local minimum of the
/// margin) among its neighbours is refined by golden-section search between them; every point
/// that search visits is an analysis like the seeds, so a change it meets (μ* dipping below μ
/// between seeds) starts intervals too. What is and is not caught: docs/design.md.
/// Throws std::invalid_argument unless from < to (both finite), 2 ≤ count ≤ kMaxStandSeeds, the
/// tolerances are positive and finite and the coefficients ≥ 0 and finite.
Stand stand(const Model& model, Workspace& ws, double from, double to, long count,
            const StandOptions& options = {});
/// The same with a workspace of its own.
Stand stand(const Model& model, double from, double to, long count,
            const StandOptions& options = {});

/// The i-th of the `count` seeds stand() starts from over [from, to]: evenly spaced, the first
/// exactly `from` and the last exactly `to`.
double stand_seed(double from, double to, long count, long i);

}  // namespace footing
