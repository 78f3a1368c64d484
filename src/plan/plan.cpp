// The best leg lengths at one q and along a range of q (docs/design.md, "Which leg lengths?").
#include "footing/plan.hpp"

#include <numbers>
#include <stdexcept>

#include "plan/freedom.hpp"

namespace footing {

using plan_detail::Point;

std::string_view to_string(PlanObjective objective) {
  switch (objective) {
    case PlanObjective::mu_star:
      return "mu_star";
    case PlanObjective::margin:
      return "margin";
    case PlanObjective::tilt:
      return "tilt";
  }
  return "";
}

PlanObjective parse_plan_objective(const std::string& text) {
  for (const PlanObjective o : {PlanObjective::mu_star, PlanObjective::margin, PlanObjective::tilt})
    if (text == to_string(o)) return o;
  throw std::invalid_argument("must be mu_star, margin or tilt");
}

Model with_leg_lengths(const Model& model, const std::array<double, 2>& leg_lengths) {
  RobotSpec spec = model.robot.spec();
  spec.leg_lengths = leg_lengths;
  return Model{compile(spec), model.terrain, model.gravity};
}

std::optional<double> plan_value(PlanObjective objective, const Analysis& a) {
  if (!a.statics) return std::nullopt;
  const Statics& s = *a.statics;
  switch (objective) {
    case PlanObjective::mu_star:
      return s.mu_star_factor;
    case PlanObjective::margin:
      return s.margin;
    case PlanObjective::tilt: {
      if (!s.feasible) return std::nullopt;
      // An end without bound: no rotation up to a quarter turn loses equilibrium.
      constexpr double kQuarter = std::numbers::pi / 2;
      return std::min(s.critical_tilt_down.value_or(kQuarter),
                      s.critical_tilt_up.value_or(kQuarter));
    }
  }
  return std::nullopt;
}

namespace plan_detail {

Freedom freedom(const Model& model, const PlanOptions& options) {
  if (options.fixed_leg && options.fixed_sum)
    throw std::invalid_argument("a fixed leg and a fixed sum leave no length free");
  if (options.grid < 3) throw std::invalid_argument("the grid needs at least 3 points");
  const RobotSpec& r = model.robot.spec();
  Freedom f;
  f.fixed_leg = options.fixed_leg;
  f.fixed_sum = options.fixed_sum;
  f.own = r.leg_lengths;
  f.leg_lo = r.leg_min;
  f.leg_hi = r.leg_max;
  if (options.fixed_leg) {
    const int free = 1 - *options.fixed_leg;
    f.box = {1, {r.leg_min[free], 0.0}, {r.leg_max[free], 0.0}};
  } else if (options.fixed_sum) {
    const double sum = r.leg_lengths[0] + r.leg_lengths[1];
    f.box = {1,
             {std::max(r.leg_min[0], sum - r.leg_max[1]), 0.0},
             {std::min(r.leg_max[0], sum - r.leg_min[1]), 0.0}};
    if (!(f.box.lo[0] <= f.box.hi[0]))
      throw std::invalid_argument("no lengths within the limits have the legs' sum");
  } else {
    f.box = {2, {r.leg_min[0], r.leg_min[1]}, {r.leg_max[0], r.leg_max[1]}};
  }
  return f;
}

AnalysisOptions analysis_for(PlanObjective objective) {
  AnalysisOptions o;
  o.derivatives = false;
  o.statics.parts = {.mu_star = objective == PlanObjective::mu_star,
                     .lambda_interval = false,
                     .support = objective == PlanObjective::margin,
                     .leg_loads = false,
                     .critical_tilt = objective == PlanObjective::tilt};
  return o;
}

Plateau plateau_of(const Grid& g, const Freedom& f, const std::vector<long>& ties) {
  Plateau p;
  p.points = static_cast<long>(ties.size());
  p.grid_points = g.size();
  p.leg_A = {std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity()};
  p.leg_B = p.leg_A;
  for (const long i : ties) {
    const auto l = f.legs(g.at(i));
    p.leg_A = {std::min(p.leg_A[0], l[0]), std::max(p.leg_A[1], l[0])};
    p.leg_B = {std::min(p.leg_B[0], l[1]), std::max(p.leg_B[1], l[1])};
  }
  return p;
}

double cost_at(const Model& model, const Freedom& f, Workspace& ws, double q,
               PlanObjective objective, const Point& t) {
  const Model m = with_leg_lengths(model, f.legs(f.box.clamp(t)));
  return cost_of(objective, plan_value(objective, analyze(m, ws, q, analysis_for(objective))));
}

}  // namespace plan_detail

namespace {

using namespace plan_detail;

// The search at q, its choice filled in (the analysis and jump marker aside).
struct AtQ {
  SearchResult<double> search;
  Grid grid;
};

AtQ search_at(const Model& model, const Freedom& f, Workspace& ws, double q, const PlanOptions& o) {
  AtQ r{{}, grid(f, o)};
  const auto eval = [&](const Point& t) { return cost_at(model, f, ws, q, o.objective, t); };
  std::vector<double> cost(static_cast<std::size_t>(r.grid.size()));
  for (long i = 0; i < r.grid.size(); ++i) cost[static_cast<std::size_t>(i)] = eval(r.grid.at(i));
  r.search = search(
      r.grid, cost, o.refine, o.leg_tolerance, f.parameters(f.own), eval,
      [](double a, double b) { return a < b; },
      [&](double a, double b) { return ties(a, b, o.tie_tolerance); });
  return r;
}

LegChoice choice_of(const Model& model, const Freedom& f, Workspace& ws, double q,
                    const PlanOptions& o, const AtQ& at) {
  LegChoice c;
  c.q = q;
  const bool found = at.search.best.cost < std::numeric_limits<double>::infinity();
  c.leg_lengths = found ? f.legs(at.search.choice) : f.own;
  const Model m = with_leg_lengths(model, c.leg_lengths);
  c.analysis = analyze(m, ws, q);
  if (found) c.value = plan_value(o.objective, c.analysis);
  if (found && at.search.ties.size() >= 2) c.plateau = plateau_of(at.grid, f, at.search.ties);
  return c;
}

// The choice at q followed from the previous q's legs: the optimum a local refinement at this q
// reaches from them. Where it is as good as the best here (within the jump tolerance), the
// schedule keeps to it off a plateau, so that the legs change smoothly along their branch, also
// where equally good choices form a curve (on smooth terrain the pairs with μ* = 0) instead of
// wandering along it. Where it is worse, the best here is on another branch: a jump, and the
// choice is the best.
void follow(const Model& model, const Freedom& f, Workspace& ws, const PlanOptions& o,
            const LegChoice& previous, LegChoice& here) {
  if (previous.value.has_value() != here.value.has_value()) {
    here.jump = true;
    return;
  }
  if (!here.value) return;
  const Grid g = grid(f, o);
  const auto eval = [&](const Point& t) { return cost_at(model, f, ws, here.q, o.objective, t); };
  const Point start = f.parameters(previous.leg_lengths);
  const Found<double> followed = refine(
      g, Found<double>{start, eval(start)}, o.leg_tolerance, eval,
      [](double a, double b) { return a < b; },
      [&](double a, double b) { return ties(a, b, o.tie_tolerance); });
  const double best = cost_of(o.objective, here.value);
  if (!(followed.cost < std::numeric_limits<double>::infinity()) ||
      (followed.cost > best && !ties(followed.cost, best, o.jump_tolerance))) {
    here.jump = true;
    return;
  }
  if (here.plateau) return;  // its tie-break's choice: the most room for error in the lengths
  here.leg_lengths = f.legs(f.box.clamp(followed.at));
  here.analysis = analyze(with_leg_lengths(model, here.leg_lengths), ws, here.q);
  here.value = plan_value(o.objective, here.analysis);
}

}  // namespace

void check_plan_options(const Model& model, const PlanOptions& options) {
  (void)freedom(model, options);
}

LegChoice plan_at(const Model& model, Workspace& ws, double q, const PlanOptions& options) {
  const Freedom f = freedom(model, options);
  return choice_of(model, f, ws, q, options, search_at(model, f, ws, q, options));
}

std::vector<LegChoice> plan(const Model& model, const QValues& q, const PlanOptions& options,
                            const RunOptions& run) {
  const Freedom f = freedom(model, options);
  const long n = q.size();
  std::vector<LegChoice> out(static_cast<std::size_t>(n));
  RunOptions opt = run;
  opt.block =
      std::max(1L, std::min(run.block, 16L));  // a choice is costly: small blocks share well
  // Pass 1: each q on its own, on the run's threads; pass 2: in order along q, each choice
  // followed from the one before it (which pass 2 may have changed), so on one thread.
  const auto pass = [&](auto step, const std::function<void(long, long)>& progress, bool in_order) {
    RunOptions p = opt;
    p.progress = progress;
    if (in_order) p.threads = 1;
    return for_each_index(n, p, step);
  };
  const auto progress = [&](long base) -> std::function<void(long, long)> {
    if (!run.progress) return {};
    return [&, base](long done, long) { run.progress(base + done, 2 * n); };
  };
  const RunResult first = pass(
      [&](Workspace& ws, long i) {
        const double qi = q.at(i);
        out[static_cast<std::size_t>(i)] =
            choice_of(model, f, ws, qi, options, search_at(model, f, ws, qi, options));
      },
      progress(0), false);
  if (first.cancelled) return {};
  const RunResult second = pass(
      [&](Workspace& ws, long i) {
        if (i > 0)
          follow(model, f, ws, options, out[static_cast<std::size_t>(i - 1)],
                 out[static_cast<std::size_t>(i)]);
      },
      progress(n), true);
  if (second.cancelled) return {};
  return out;
}

std::vector<HoldInterval> hold_intervals(const std::vector<LegChoice>& schedule) {
  std::vector<HoldInterval> out;
  for (const LegChoice& c : schedule) {
    const bool holds = c.analysis.statics && c.analysis.statics->feasible;
    if (out.empty() || out.back().holds != holds)
      out.push_back({c.q, c.q, holds});
    else
      out.back().to = c.q;
  }
  return out;
}

}  // namespace footing
