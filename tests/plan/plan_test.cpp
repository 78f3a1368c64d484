// The leg planner against expectations from elsewhere: a brute-force grid ten times finer than
// its own, the slope's plateau derived by hand, the symmetric valley's μ* = 0, a terrain where
// only adapted legs hold a whole period (checked by independent sweeps), and the robust design's
// invariants.
#include "footing/plan.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>

#include "footing/scenario.hpp"
#include "support/tolerances.hpp"

namespace {

using namespace footing;
using test::kEquilibriumTol;

// The planner's value against a brute-force grid: no grid point may be better by more than this
// (relative to max(1, |value|)): the refinement ends where the candidates tie to 1e-9.
constexpr double kPlanValueTol = 1e-8;
constexpr double kInf = std::numeric_limits<double>::infinity();

Scenario example(const std::string& name) {
  return load_scenario(std::filesystem::path(FOOTING_SOURCE_DIR) / "examples" / name);
}

// The cost the planner minimises, computed here from the analysis alone.
double cost(PlanObjective objective, const Analysis& a) {
  if (!a.statics) return kInf;
  const Statics& s = *a.statics;
  switch (objective) {
    case PlanObjective::mu_star:
      return s.mu_star_factor ? *s.mu_star_factor : kInf;
    case PlanObjective::margin:
      return s.margin ? -*s.margin : kInf;
    case PlanObjective::tilt:
      if (!s.feasible) return kInf;
      return -std::min(s.critical_tilt_down.value_or(std::numbers::pi / 2),
                       s.critical_tilt_up.value_or(std::numbers::pi / 2));
  }
  return kInf;
}

double cost_with(const Model& model, std::array<double, 2> legs, double q,
                 PlanObjective objective) {
  Workspace ws;
  return cost(objective, analyze(with_leg_lengths(model, legs), ws, q));
}

// The best cost over an n × n grid of both legs within the limits (n_free = 1: the free leg or
// the sum's L1 only, as the options say).
double brute_force(const Model& model, double q, const PlanOptions& o, int n) {
  const RobotSpec& r = model.robot.spec();
  Workspace ws;
  double best = kInf;
  const auto at = [&](int k, int i) {
    return r.leg_min[k] + (r.leg_max[k] - r.leg_min[k]) * i / (n - 1);
  };
  const double sum = r.leg_lengths[0] + r.leg_lengths[1];
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < (o.fixed_leg || o.fixed_sum ? 1 : n); ++j) {
      std::array<double, 2> legs{at(0, i), at(1, j)};
      if (o.fixed_leg) {
        legs = r.leg_lengths;
        legs[1 - *o.fixed_leg] = at(1 - *o.fixed_leg, i);
      } else if (o.fixed_sum) {
        const double lo = std::max(r.leg_min[0], sum - r.leg_max[1]),
                     hi = std::min(r.leg_max[0], sum - r.leg_min[1]);
        legs = {lo + (hi - lo) * i / (n - 1), 0.0};
        legs[1] = std::clamp(sum - legs[0], r.leg_min[1], r.leg_max[1]);
      }
      best = std::min(best, cost(o.objective, analyze(with_leg_lengths(model, legs), ws, q)));
    }
  return best;
}

void expect_no_better(double brute, double planned, const std::string& what) {
  if (planned == kInf) {
    EXPECT_EQ(brute, kInf) << what;
    return;
  }
  EXPECT_GE(brute, planned - kPlanValueTol * std::max(1.0, std::abs(planned))) << what;
}

TEST(Plan, NoBruteForceGridTenTimesFinerFindsABetterValue) {
  const Model model = compile(example("sinusoid.yaml").model);
  for (const PlanObjective objective :
       {PlanObjective::mu_star, PlanObjective::margin, PlanObjective::tilt})
    for (const double q : {0.0, 0.13, 0.31}) {
      PlanOptions o;
      o.objective = objective;
      Workspace ws;
      const LegChoice c = plan_at(model, ws, q, o);
      ASSERT_TRUE(c.value);
      const double planned = cost(objective, c.analysis);
      // The reported value is the analysis's own, at the reported legs.
      EXPECT_EQ(planned, objective == PlanObjective::mu_star ? *c.value : -*c.value);
      EXPECT_EQ(planned, cost_with(model, c.leg_lengths, q, objective));
      const std::string what = std::string(to_string(objective)) + " q=" + std::to_string(q);
      expect_no_better(brute_force(model, q, o, 10 * (o.grid - 1) + 1), planned, what);
      for (int k = 0; k < 2; ++k) {
        EXPECT_GE(c.leg_lengths[k], model.robot.spec().leg_min[k]);
        EXPECT_LE(c.leg_lengths[k], model.robot.spec().leg_max[k]);
      }
      // The μ* solution at the choice is in equilibrium.
      if (c.analysis.statics->mu_star_forces) {
        const StaticsProblem pb = statics_problem(with_leg_lengths(model, c.leg_lengths),
                                                  c.analysis.pose, *c.analysis.statics->mu_star);
        EXPECT_LE(equilibrium_residual(pb, *c.analysis.statics->mu_star_forces), kEquilibriumTol);
      }
    }
}

TEST(Plan, WithOneLegOrTheSumFixedNoBruteForceGridFindsABetterValue) {
  const Model model = compile(example("sinusoid.yaml").model);
  for (int mode = 0; mode < 3; ++mode)
    for (const double q : {0.05, 0.2}) {
      PlanOptions o;
      if (mode < 2) o.fixed_leg = mode == 0 ? kFootA : kFootB;
      o.fixed_sum = mode == 2;
      Workspace ws;
      const LegChoice c = plan_at(model, ws, q, o);
      const double planned = cost(o.objective, c.analysis);
      expect_no_better(brute_force(model, q, o, 10 * (o.grid - 1) + 1), planned,
                       "mode " + std::to_string(mode) + " q=" + std::to_string(q));
      if (o.fixed_leg) {
        EXPECT_EQ(c.leg_lengths[*o.fixed_leg], model.robot.leg_length(*o.fixed_leg));
      }
      if (o.fixed_sum) {
        EXPECT_NEAR(c.leg_lengths[0] + c.leg_lengths[1],
                    model.robot.leg_length(kFootA) + model.robot.leg_length(kFootB), 1e-15);
      }
    }
}

TEST(Plan, TheOptimumIsLocatedToAMicrometre) {
  // Off a plateau the planner's legs are a local optimum to 1e-6 m: no step of 1e-6 m along either
  // leg improves the value beyond rounding.
  const Model model = compile(example("sinusoid.yaml").model);
  for (const PlanObjective objective : {PlanObjective::margin, PlanObjective::tilt}) {
    PlanOptions o;
    o.objective = objective;
    Workspace ws;
    const LegChoice c = plan_at(model, ws, 0.13, o);
    ASSERT_FALSE(c.plateau);
    const double here = cost_with(model, c.leg_lengths, 0.13, objective);
    for (int k = 0; k < 2; ++k)
      for (const double step : {-1e-6, 1e-6}) {
        std::array<double, 2> legs = c.leg_lengths;
        legs[k] = std::clamp(legs[k] + step, model.robot.spec().leg_min[k],
                             model.robot.spec().leg_max[k]);
        EXPECT_GE(cost_with(model, legs, 0.13, objective), here - 1e-9 * std::abs(here))
            << to_string(objective) << " leg " << k << " step " << step;
      }
  }
}

TEST(Plan, OnASlopeMuStarIsTanThetaOnAPlateauWhoseExtentIsDerivedByHand) {
  // Slope θ, CoM on the spine's middle. With both tips on the slope the link lies along it, so
  // the pitch is β = θ + atan((L2 − L1)/Ls), and μ* = tan θ exactly when x_A ≤ x_G ≤ x_B
  // (docs/model.md §7); otherwise there is no μ*. In the body frame G − A = (Ls/2, L1) and
  // B − G = (Ls/2, −L2), so with cos β > 0: tan β ≤ Ls/(2·L1) and tan β ≥ −Ls/(2·L2).
  ModelSpec spec = example("slope_equal_legs.yaml").model;
  const double theta = std::get<SlopeSpec>(spec.terrain).angle, ls = spec.robot.spine_length;
  spec.robot.leg_min = {0.05, 0.05};
  spec.robot.leg_max = {0.8, 0.8};
  const Model model = compile(spec);
  const auto on_plateau = [&](double l1, double l2) {
    const double beta = theta + std::atan((l2 - l1) / ls);
    return beta < std::numbers::pi / 2 && std::tan(beta) <= ls / (2 * l1) &&
           std::tan(beta) >= -ls / (2 * l2);
  };
  PlanOptions o;
  Workspace ws;
  const LegChoice c = plan_at(model, ws, 0.0, o);
  ASSERT_TRUE(c.value);
  EXPECT_NEAR(*c.value, std::tan(theta), 1e-12);
  ASSERT_TRUE(c.plateau);
  EXPECT_TRUE(on_plateau(c.leg_lengths[0], c.leg_lengths[1]));
  // The grid points on the hand-derived plateau are the reported ones: count and extent.
  long count = 0;
  std::array<double, 2> lo{kInf, kInf}, hi{-kInf, -kInf};
  const auto at = [&](int i) { return 0.05 + 0.75 * i / (o.grid - 1); };
  for (int i = 0; i < o.grid; ++i)
    for (int j = 0; j < o.grid; ++j)
      if (on_plateau(at(i), at(j))) {
        ++count;
        lo = {std::min(lo[0], at(i)), std::min(lo[1], at(j))};
        hi = {std::max(hi[0], at(i)), std::max(hi[1], at(j))};
      }
  EXPECT_EQ(c.plateau->points, count);
  EXPECT_EQ(c.plateau->grid_points, static_cast<long>(o.grid) * o.grid);
  EXPECT_NEAR(c.plateau->leg_A[0], lo[0], 1e-12);
  EXPECT_NEAR(c.plateau->leg_A[1], hi[0], 1e-12);
  EXPECT_NEAR(c.plateau->leg_B[0], lo[1], 1e-12);
  EXPECT_NEAR(c.plateau->leg_B[1], hi[1], 1e-12);
  // The plateau's L2 reaches the largest L2 on the plateau's boundary: at L1 = L_max,
  // L2 = L1 + Ls·tan(atan(Ls/(2·L1)) − θ), here inside the limits; the grid's extent is within a
  // step of it.
  const double l2_edge = 0.8 + ls * std::tan(std::atan(ls / (2 * 0.8)) - theta);
  EXPECT_LE(c.plateau->leg_B[1], l2_edge);
  EXPECT_GT(c.plateau->leg_B[1], l2_edge - 0.75 / (o.grid - 1));
}

TEST(Plan, InTheSymmetricValleyFreeLegsReachMuStarZero) {
  // examples/zigzag_valley.yaml: faces at 30° meeting at x = 0.4; foot A at q = 0.25 = 0.4 − Ls/2.
  // With equal legs the pose is the symmetric one (the link level, its ends at 0.25 and 0.55) and
  // μ* = 0 (docs/model.md §7); the scenario's own legs (0.10, 0.12) need friction.
  const Model model = compile(example("zigzag_valley.yaml").model);
  Workspace ws;
  const LegChoice c = plan_at(model, ws, 0.25, {});
  ASSERT_TRUE(c.value);
  EXPECT_LE(*c.value, 1e-9);
  EXPECT_LE(cost_with(model, c.leg_lengths, 0.25, PlanObjective::mu_star), 1e-9);
  EXPECT_GT(cost_with(model, model.robot.spec().leg_lengths, 0.25, PlanObjective::mu_star), 0.01);
}

TEST(Plan, OnlyAdaptedLegsHoldAWholePeriod) {
  // A zig-zag of long 40° faces (half-base 0.8 m, no gap), legs within [0.2, 0.6] m, μ = 1 ≥
  // tan 40°. With both feet on one face μ* = tan 40° exactly while the CoM is between the feet
  // (docs/model.md §7), which needs the spine's pitch β = θ + atan((L2 − L1)/Ls) small enough:
  // tan β ≤ Ls/(2·L1) uphill (θ = 40°) and tan β ≥ −Ls/(2·L2) downhill (θ = −40°). Uphill that
  // asks for L1 long and L2 short; downhill the other way round; so no one pair holds on both
  // faces, while legs adapted at each q do.
  ModelSpec spec;
  spec.terrain = ZigzagSpec{.angle = 40 * std::numbers::pi / 180, .half_base = 0.8, .gap = 0.0};
  spec.robot.leg_min = {0.2, 0.2};
  spec.robot.leg_max = {0.6, 0.6};
  spec.robot.leg_lengths = {0.3, 0.3};
  spec.robot.mu_static = {1.0, 1.0};
  spec.robot.mu_kinetic = {0.8, 0.8};
  const Model model = compile(spec);
  const Range q{0.0, 1.6, 33};  // one period

  // Adapted, checked by an independent sweep of analyses with each q's legs.
  const std::vector<LegChoice> schedule = plan(model, q);
  const std::vector<HoldInterval> verdict = hold_intervals(schedule);
  ASSERT_EQ(verdict.size(), 1u);
  EXPECT_TRUE(verdict[0].holds);
  EXPECT_EQ(verdict[0].from, 0.0);
  EXPECT_EQ(verdict[0].to, 1.6);
  Workspace ws;
  for (const LegChoice& c : schedule) {
    const Analysis a = analyze(with_leg_lengths(model, c.leg_lengths), ws, c.q);
    ASSERT_TRUE(a.statics);
    EXPECT_TRUE(a.statics->feasible) << "q = " << c.q;
  }
  // Midway up the rising face and down the falling one, both feet on the face: μ* = tan 40°.
  for (const long i : {4L, 20L}) {
    ASSERT_TRUE(schedule[static_cast<std::size_t>(i)].value);
    EXPECT_NEAR(*schedule[static_cast<std::size_t>(i)].value, std::tan(40 * std::numbers::pi / 180),
                1e-12);
  }

  // Fixed: footing::sweep at the robust legs, at the scenario's, and at every pair of a grid of
  // fixed legs, fails somewhere.
  const auto fails_somewhere = [&](std::array<double, 2> legs) {
    struct Feasible final : SweepSink {
      bool all = true;
      void write(const SweepBlock& b, const std::string&) override {
        for (long r = 0; r < b.rows; ++r) all = all && b.code(r, 0) == 1;
      }
    } sink;
    SweepSpec s;
    s.q = q;
    s.columns = parse_sweep_columns("feasible");
    sweep(with_leg_lengths(model, legs), s, {}, sink);
    return !sink.all;
  };
  const RobustDesign fixed = robust_design(model, q);
  EXPECT_GT(fixed.missing, 0);
  EXPECT_TRUE(fails_somewhere(fixed.leg_lengths));
  EXPECT_TRUE(fails_somewhere(spec.robot.leg_lengths));
  for (int i = 0; i < 9; ++i)
    for (int j = 0; j < 9; ++j)
      EXPECT_TRUE(fails_somewhere({std::min(0.6, 0.2 + 0.05 * i), std::min(0.6, 0.2 + 0.05 * j)}))
          << i << " " << j;
}

TEST(Plan, TheRobustWorstIsNoBetterThanThePerQOptimaAndIsAttainedAtItsQ) {
  const Model model = compile(example("sinusoid.yaml").model);
  const Range q{0.0, 0.4, 21};
  for (const PlanObjective objective : {PlanObjective::mu_star, PlanObjective::margin}) {
    PlanOptions o;
    o.objective = objective;
    const RobustDesign d = robust_design(model, q, o);
    ASSERT_TRUE(d.worst_value);
    EXPECT_EQ(d.missing, 0);
    double worst_best = -kInf;  // the worst over q of the per-q best cost
    for (const LegChoice& c : plan(model, q, o))
      worst_best = std::max(worst_best, cost(objective, c.analysis));
    const double robust_cost =
        objective == PlanObjective::mu_star ? *d.worst_value : -*d.worst_value;
    EXPECT_GE(robust_cost, worst_best - kPlanValueTol * std::max(1.0, std::abs(worst_best)));
    // The reported worst q attains the worst value, and no q is worse.
    EXPECT_EQ(cost_with(model, d.leg_lengths, d.worst_q, objective), robust_cost);
    for (long i = 0; i < q.count; ++i)
      EXPECT_LE(cost_with(model, d.leg_lengths, q.at(i), objective), robust_cost);
  }
}

TEST(Plan, TheScheduleIsTheSameForAnyThreadCountAndMarksNoJumpOnASlope) {
  const Model model = compile(example("sinusoid.yaml").model);
  const Range q{0.0, 0.4, 24};
  RunOptions one, two;
  one.threads = 1;
  two.threads = 2;
  const auto a = plan(model, q, {}, one), b = plan(model, q, {}, two);
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i].leg_lengths, b[i].leg_lengths);
    EXPECT_EQ(a[i].value, b[i].value);
    EXPECT_EQ(a[i].jump, b[i].jump);
  }
  // On a slope every q has the same plateau: the best never leaves it.
  const Model slope = compile(example("slope_equal_legs.yaml").model);
  for (const LegChoice& c : plan(slope, Range{-0.2, 0.2, 9})) {
    EXPECT_TRUE(c.plateau);
    EXPECT_FALSE(c.jump);
  }
}

TEST(Plan, BetweenJumpsTheScheduleFollowsItsLegsAlongTheirBranch) {
  // On the sinusoid with both legs free μ* = 0 along a curve of leg pairs at most q, and the
  // choice made at each q alone lands anywhere on it. The schedule follows the previous q's legs:
  // at the first q, at a jump and on a plateau its choice is the one made at that q alone; else
  // it is as good as that one within the jump tolerance, and the legs travel far less between
  // unmarked q than the choices made at each q alone do.
  const Model model = compile(example("sinusoid.yaml").model);
  const Range q{0.0, 0.4, 41};
  const PlanOptions o;
  const std::vector<LegChoice> s = plan(model, q, o);
  ASSERT_EQ(s.size(), 41u);
  Workspace ws;
  std::vector<LegChoice> alone;
  for (long i = 0; i < q.count; ++i) alone.push_back(plan_at(model, ws, q.at(i), o));
  const auto step = [](const LegChoice& a, const LegChoice& b) {
    return std::abs(a.leg_lengths[0] - b.leg_lengths[0]) +
           std::abs(a.leg_lengths[1] - b.leg_lengths[1]);
  };
  double travel = 0, alone_travel = 0;
  for (std::size_t i = 0; i < s.size(); ++i) {
    ASSERT_TRUE(s[i].value && alone[i].value) << "q = " << s[i].q;
    if (i == 0 || s[i].jump || s[i].plateau) {
      EXPECT_EQ(s[i].leg_lengths, alone[i].leg_lengths) << "q = " << s[i].q;
    } else {
      EXPECT_LE(*s[i].value, *alone[i].value + o.jump_tolerance * std::max(1.0, *alone[i].value))
          << "q = " << s[i].q;
      travel += step(s[i], s[i - 1]);
      alone_travel += step(alone[i], alone[i - 1]);
    }
    // The value is the analysis's at the legs reported.
    EXPECT_EQ(s[i].value, plan_value(o.objective, analyze(with_leg_lengths(model, s[i].leg_lengths),
                                                          ws, s[i].q)));
  }
  EXPECT_LT(travel, 0.5 * alone_travel) << travel << " against " << alone_travel;
}

TEST(Plan, AJumpIsMarkedWhereTheBestLegsLeaveTheirBranch) {
  // Leg A fixed in the valley of examples/zigzag_valley.yaml, foot A walking down the left face in
  // steps of 1 cm: the best L2 follows foot B's face and then leaves it for another contact. Off
  // plateaus, a step of the best L2 by more than 0.2 m between neighbouring q is no branch
  // followed: it must be marked; and there is such a step.
  const Model model = compile(example("zigzag_valley.yaml").model);
  PlanOptions o;
  o.fixed_leg = kFootA;
  const std::vector<LegChoice> s = plan(model, Range{0.05, 0.39, 35}, o);
  EXPECT_FALSE(s.front().jump);
  int big_steps = 0;
  for (std::size_t i = 1; i < s.size(); ++i) {
    if (s[i].plateau || s[i - 1].plateau) continue;
    if (std::abs(s[i].leg_lengths[1] - s[i - 1].leg_lengths[1]) > 0.2) {
      ++big_steps;
      EXPECT_TRUE(s[i].jump) << "q = " << s[i].q;
    }
  }
  EXPECT_GT(big_steps, 0);
}

TEST(Plan, RefusesOptionsThatLeaveNothingFree) {
  const Model model = compile(example("sinusoid.yaml").model);
  PlanOptions o;
  o.fixed_leg = kFootA;
  o.fixed_sum = true;
  EXPECT_THROW(check_plan_options(model, o), std::invalid_argument);
  o = {};
  o.grid = 2;
  EXPECT_THROW(check_plan_options(model, o), std::invalid_argument);
  EXPECT_THROW(parse_plan_objective("speed"), std::invalid_argument);
  EXPECT_EQ(parse_plan_objective("tilt"), PlanObjective::tilt);
}

}  // namespace
