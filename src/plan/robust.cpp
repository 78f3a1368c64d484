// The robust design (docs/design.md, "One design for the whole terrain"): the one pair of leg
// lengths whose worst value over a range of q is best, by the planner's own search with the
// worst case over the q as its cost.
#include <limits>

#include "footing/plan.hpp"
#include "plan/freedom.hpp"

namespace footing {
namespace {

using namespace plan_detail;

// The worst over the q of fixed legs: first the q with no value, then the worst cost of the rest.
struct Worst {
  long missing = 0;
  double cost = -std::numeric_limits<double>::infinity();
  long at = 0;  ///< index of the first q where it is
};

Worst worst_over(const Model& model, const Freedom& f, Workspace& ws, const QValues& q,
                 PlanObjective objective, const Point& t) {
  Worst w;
  const Model m = with_leg_lengths(model, f.legs(f.box.clamp(t)));
  const AnalysisOptions ao = analysis_for(objective);
  long first_missing = -1;
  for (long i = 0; i < q.size(); ++i) {
    const double c = cost_of(objective, plan_value(objective, analyze(m, ws, q.at(i), ao)));
    if (c == std::numeric_limits<double>::infinity()) {
      if (w.missing++ == 0) first_missing = i;
    } else if (c > w.cost) {
      w.cost = c, w.at = i;
    }
  }
  if (w.missing > 0) w.at = first_missing;
  return w;
}

}  // namespace

RobustDesign robust_design(const Model& model, const QValues& q, const PlanOptions& options,
                           const RunOptions& run) {
  const Freedom f = freedom(model, options);
  const Grid g = grid(f, options);
  const auto less = [](const Worst& a, const Worst& b) {
    return a.missing != b.missing ? a.missing < b.missing : a.cost < b.cost;
  };
  const auto ties_with = [&](const Worst& a, const Worst& b) {
    return a.missing == b.missing && ties(a.cost, b.cost, options.tie_tolerance);
  };

  // The grid on every thread, each point a whole pass over the q.
  std::vector<Worst> cost(static_cast<std::size_t>(g.size()));
  RunOptions opt = run;
  opt.block = 1;
  for_each_index(g.size(), opt, [&](Workspace& ws, long i) {
    cost[static_cast<std::size_t>(i)] = worst_over(model, f, ws, q, options.objective, g.at(i));
  });

  Workspace ws;
  const auto eval = [&](const Point& t) {
    return worst_over(model, f, ws, q, options.objective, t);
  };
  const SearchResult<Worst> s = search(g, cost, options.refine, options.leg_tolerance,
                                       f.parameters(f.own), eval, less, ties_with);
  RobustDesign d;
  d.leg_lengths = f.legs(s.choice);
  const Worst w = eval(s.choice);
  d.missing = w.missing;
  if (w.missing < q.size())
    d.worst_value = options.objective == PlanObjective::mu_star ? w.cost : -w.cost;
  d.worst_q = q.at(w.at);
  if (s.ties.size() >= 2) d.plateau = plateau_of(g, f, s.ties);
  return d;
}

}  // namespace footing
