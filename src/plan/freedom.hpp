// Which leg lengths the planner may change, as the free parameters of its search, and the cost it
// minimises at one q.
#pragma once

#include <limits>
#include <optional>

#include "footing/plan.hpp"
#include "plan/search.hpp"
#include "sweep/ordered.hpp"

namespace footing::plan_detail {

/// The free parameters: (L1, L2) with both legs free; the free leg's length with one fixed; L1
/// with the sum fixed (L2 = S − L1).
struct Freedom {
  Box box;
  std::optional<Foot> fixed_leg;
  bool fixed_sum = false;
  std::array<double, 2> own{};  ///< the model's leg lengths
  std::array<double, 2> leg_lo{}, leg_hi{};

  std::array<double, 2> legs(const Point& t) const {
    if (fixed_leg) {
      std::array<double, 2> l = own;
      l[1 - *fixed_leg] = t[0];
      return l;
    }
    if (fixed_sum)  // rounding may put S − L1 a hair outside L2's limits
      return {t[0], std::clamp(own[0] + own[1] - t[0], leg_lo[1], leg_hi[1])};
    return {t[0], t[1]};
  }
  Point parameters(const std::array<double, 2>& l) const {
    if (fixed_leg) return {l[1 - *fixed_leg], 0.0};
    if (fixed_sum) return {l[0], 0.0};
    return {l[0], l[1]};
  }
};

/// The free parameters of the options for the model (throws std::invalid_argument for a
/// combination that leaves nothing free).
Freedom freedom(const Model& model, const PlanOptions& options);

/// The grid of the options over the freedom's box.
inline Grid grid(const Freedom& f, const PlanOptions& options) { return Grid{f.box, options.grid}; }

/// The cost minimised: μ* itself, or minus margin or tilt; +∞ where the objective has no value.
inline double cost_of(PlanObjective objective, const std::optional<double>& value) {
  if (!value) return std::numeric_limits<double>::infinity();
  return objective == PlanObjective::mu_star ? *value : -*value;
}

/// Whether two costs tie within the options' tolerance (equal infinities tie).
inline bool ties(double a, double b, double tolerance) {
  if (a == b) return true;
  if (!std::isfinite(a) || !std::isfinite(b)) return false;
  return std::abs(a - b) <= tolerance * std::max(1.0, std::abs(b));
}

/// What the analysis must compute for the objective (no more).
AnalysisOptions analysis_for(PlanObjective objective);

/// The plateau of the tying grid points `ties` (at least two).
Plateau plateau_of(const Grid& g, const Freedom& f, const std::vector<long>& ties);

/// The cost at parameters t and q: the robot recompiled with the lengths, the analysis of the
/// objective's parts.
double cost_at(const Model& model, const Freedom& f, Workspace& ws, double q,
               PlanObjective objective, const Point& t);

/// step(ws, i) for every i in [0, n) on the run's threads, a workspace each; the steps write their
/// results in place, so nothing is handed on in order.
template <class Step>
RunResult for_each_index(long n, const RunOptions& run, Step step) {
  struct Nothing {
    bool unused = false;
  };
  return detail::run_in_order<Nothing>(
      0, n, run, [] { return std::make_unique<Workspace>(); },
      [&](std::unique_ptr<Workspace>& ws, long i0, long i1, Nothing&) {
        for (long i = i0; i < i1; ++i) step(*ws, i);
      },
      [](const Nothing&) {});
}

}  // namespace footing::plan_detail
