// footing::stand against the analysis itself: a dense sweep, an independent bisection of each
// end, closed forms on a slope and a zig-zag, and the extrema against an independent search.
#include "footing/stand.hpp"

#include <fmt/format.h>
#include <gtest/gtest.h>

#include <boost/math/tools/minima.hpp>
#include <cmath>
#include <filesystem>
#include <limits>
#include <numbers>
#include <optional>
#include <stdexcept>
#include <vector>

#include "footing/scenario.hpp"
#include "support/examples.hpp"
#include "support/tolerances.hpp"

namespace footing {
namespace {

using test::kStandEndTol;

// The answer at q, read straight off analyze(): the test's own notion of what starts an interval.
struct Answer {
  bool holds = false;
  StandReason reason = StandReason::no_pose;
  std::optional<std::array<Feature, 2>> features;
  bool body_contact = false;
  double mu_star = std::numeric_limits<double>::quiet_NaN();
  double margin = std::numeric_limits<double>::quiet_NaN();
  bool same(const StandInterval& i) const {
    return holds == i.holds && reason == i.reason && features == i.features &&
           body_contact == i.body_contact;
  }
  bool same(const Answer& o) const {
    return holds == o.holds && reason == o.reason && features == o.features &&
           body_contact == o.body_contact;
  }
};

Answer answer_at(const Model& model, Workspace& ws, double q) {
  const Analysis a = analyze(model, ws, q);
  Answer r;
  if (a.pose.status != PoseStatus::ok) return r;
  r.holds = a.statics->feasible;
  r.reason = r.holds                     ? StandReason::none
             : a.statics->mu_star_factor ? StandReason::mu_star_above_mu
                                         : StandReason::no_equilibrium;
  r.features = {{a.pose.contacts[0].feature, a.pose.contacts[1].feature}};
  r.body_contact = a.pose.body_contact;
  if (a.statics->mu_star_factor) r.mu_star = *a.statics->mu_star_factor;
  if (a.statics->margin) r.margin = *a.statics->margin;
  return r;
}

// Where the answer first departs from `left`'s, going right from lo (which has it) to hi (which
// does not): plain bisection to 1e-12 m.
double first_change(const Model& model, Workspace& ws, double lo, double hi, const Answer& left) {
  while (hi - lo > 1e-12) {
    const double m = lo + (hi - lo) / 2;
    (answer_at(model, ws, m).same(left) ? lo : hi) = m;
  }
  return lo + (hi - lo) / 2;
}

const StandInterval& interval_at(const Stand& st, double q) {
  for (const StandInterval& i : st.intervals)
    if (q <= i.to) return i;
  return st.intervals.back();
}

void expect_covers(const Stand& st, double from, double to) {
  ASSERT_FALSE(st.intervals.empty());
  EXPECT_EQ(st.intervals.front().from, from);
  EXPECT_EQ(st.intervals.back().to, to);
  for (std::size_t k = 0; k < st.intervals.size(); ++k) {
    const StandInterval& i = st.intervals[k];
    EXPECT_LE(i.from, i.to);
    EXPECT_EQ(i.holds, i.reason == StandReason::none);
    if (k == 0) continue;
    const StandInterval& p = st.intervals[k - 1];
    EXPECT_EQ(p.to, i.from);
    EXPECT_FALSE(p.holds == i.holds && p.reason == i.reason &&
                 p.no_pose_reason == i.no_pose_reason && p.features == i.features &&
                 p.body_contact == i.body_contact)
        << "neighbours at " << i.from << " do not differ";
  }
}

std::string static_mu(double mu) { return fmt::format("robot.friction.static={}", mu); }

Model model_of(const std::vector<std::string>& sets) {
  return compile(load_scenario(std::nullopt, sets).model);
}

// Every q of a dense sweep has the answer of the interval it lies in, and its μ* and margin lie
// within the interval's extrema.
TEST(Stand, EveryExampleAgreesWithADenseSweep) {
  test::for_each_example([](const auto& path, const Scenario&, const Model& model) {
    SCOPED_TRACE(path.filename().string());
    const double from = -0.3, to = 0.7;
    const Stand st = stand(model, from, to, 401);
    expect_covers(st, from, to);
    Workspace ws;
    const int n = 4001;
    for (int k = 0; k < n; ++k) {
      const double q = from + (to - from) * k / (n - 1);
      const StandInterval& i = interval_at(st, q);
      if (q - i.from < kStandEndTol || i.to - q < kStandEndTol) continue;
      const Answer a = answer_at(model, ws, q);
      ASSERT_TRUE(a.same(i)) << "q = " << q << " in [" << i.from << ", " << i.to << "]";
      if (std::isfinite(a.mu_star)) {
        ASSERT_TRUE(i.mu_star_min && i.mu_star_max);
        EXPECT_GE(a.mu_star, *i.mu_star_min) << q;
        EXPECT_LE(a.mu_star, *i.mu_star_max) << q;
      }
      if (!std::isnan(a.margin)) {
        ASSERT_TRUE(i.margin_min);
        EXPECT_GE(a.margin, *i.margin_min) << q;
      }
    }
  });
}

// Each end between two intervals is where an independent bisection of analyze()'s answer, from
// inside the one interval towards the other, finds the change.
TEST(Stand, EndsAreThoseOfAnIndependentBisection) {
  test::for_each_example([](const auto& path, const Scenario&, const Model& model) {
    SCOPED_TRACE(path.filename().string());
    const Stand st = stand(model, -0.3, 0.7, 201);
    Workspace ws;
    for (std::size_t k = 0; k + 1 < st.intervals.size(); ++k) {
      const StandInterval &l = st.intervals[k], &r = st.intervals[k + 1];
      const double end = l.to;
      // From within the left interval (its middle when it is narrow) to within the right one.
      const double lo = std::max(end - 1e-6, (l.from + l.to) / 2);
      const double hi = std::min(end + 1e-6, (r.from + r.to) / 2);
      if (l.to - l.from < kStandEndTol || r.to - r.from < kStandEndTol) continue;
      const Answer left = answer_at(model, ws, lo);
      ASSERT_TRUE(left.same(l)) << lo;
      ASSERT_TRUE(answer_at(model, ws, hi).same(r)) << hi;
      EXPECT_NEAR(first_change(model, ws, lo, hi, left), end, kStandEndTol) << "end " << end;
    }
  });
}

// On a slope with both feet on it μ* = tan θ at every q (docs/model.md §7): the robot holds over
// the whole range when tan θ ≤ μ and nowhere when tan θ > μ.
TEST(Stand, ASlopeHoldsEverywhereExactlyWhenTanThetaIsAtMostMu) {
  const double theta = 20 * std::numbers::pi / 180, t = std::tan(theta);
  for (const double mu : {t * (1 + 1e-6), t * (1 - 1e-6), 0.6, 0.3}) {
    SCOPED_TRACE(mu);
    const Model model = model_of(
        {"terrain.type=slope", "terrain.angle_deg=20", "robot.friction.kinetic=0", static_mu(mu)});
    const Stand st = stand(model, -0.5, 0.5, 101);
    ASSERT_EQ(st.intervals.size(), 1u);
    const StandInterval& i = st.intervals[0];
    EXPECT_EQ(i.holds, t <= mu);
    EXPECT_EQ(i.reason, t <= mu ? StandReason::none : StandReason::mu_star_above_mu);
    EXPECT_NEAR(*i.mu_star_min, t, 1e-12);
    EXPECT_NEAR(*i.mu_star_max, t, 1e-12);
    EXPECT_EQ(i.features, (std::array<Feature, 2>{Feature::A_tip, Feature::B_tip}));
    EXPECT_FALSE(i.body_contact);
  }
}

// A zig-zag of faces at θ = 30°, r = 0.5 m and no gap, at μ = 0.4 < tan θ. With foot A on the
// rising face [0, r] at q, a foot B on that face is L_AB from it along the face: x_B = q +
// L_AB·cos θ, there while x_B ≤ r, and μ* = tan θ: it does not hold. Past q = r − L_AB·cos θ foot
// B stands beyond the peak, the feet on faces back to back (μ* < μ: it holds), until foot A passes
// the peak at q = r onto the falling face, where B on the same face makes μ* = tan θ again. At
// q = 2r − L_AB·cos θ foot B passes the valley's vertex and the feet face each other: it holds.
TEST(Stand, AZigzagChangesWhereFootBPassesAVertexAndFootAThePeak) {
  const double theta = std::numbers::pi / 6, r = 0.5, ls = 0.3, l1 = 0.1, l2 = 0.12;
  const Model model =
      model_of({"terrain.type=zigzag", "terrain.angle_deg=30", "terrain.half_base=0.5",
                "terrain.gap=0", "robot.spine_length=0.3", "robot.leg_lengths=[0.1,0.12]",
                "robot.friction.kinetic=0", "robot.friction.static=0.4"});
  const double lab = std::hypot(ls, l2 - l1), q1 = r - lab * std::cos(theta),
               q2 = 2 * r - lab * std::cos(theta);
  const Stand st = stand(model, 0.01, 0.99, 50);
  ASSERT_EQ(st.intervals.size(), 4u);
  const double ends[] = {q1, r, q2};
  for (int k = 0; k < 3; ++k) EXPECT_NEAR(st.intervals[k].to, ends[k], kStandEndTol) << k;
  for (int k = 0; k < 4; ++k) {
    const StandInterval& i = st.intervals[k];
    EXPECT_EQ(i.holds, k % 2 == 1) << k;
    EXPECT_EQ(i.reason, k % 2 == 1 ? StandReason::none : StandReason::mu_star_above_mu) << k;
    EXPECT_EQ(i.features, (std::array<Feature, 2>{Feature::A_tip, Feature::B_tip}));
    if (k % 2 == 0) {
      EXPECT_NEAR(*i.mu_star_min, std::tan(theta), 1e-12);
      EXPECT_NEAR(*i.mu_star_max, std::tan(theta), 1e-12);
    } else {
      EXPECT_LE(*i.mu_star_max, 0.4);
    }
  }
}

// μ* of the sinusoid at μ = 0.2 rises above μ twice a period. Five seeds (0, 0.1, …, 0.4) all
// hold, but the one at 0.2 is a local maximum of μ* among them: the search for the largest μ*
// between its neighbours meets the second excursion, whose ends are then those the dense seeds
// give. The first excursion (near 0.05) shows no extremum among the five and is not found.
TEST(Stand, AnExcursionBetweenSeedsIsFoundFromTheirExtremum) {
  const Scenario sc =
      load_scenario(std::filesystem::path(FOOTING_SOURCE_DIR) / "examples/sinusoid.yaml",
                    {"robot.friction.kinetic=0", "robot.friction.static=0.2"});
  const Model model = compile(sc.model);
  const Stand dense = stand(model, 0, 0.4, 401), sparse = stand(model, 0, 0.4, 5);
  ASSERT_EQ(dense.intervals.size(), 5u);
  ASSERT_EQ(sparse.intervals.size(), 3u);
  EXPECT_FALSE(sparse.intervals[1].holds);
  EXPECT_NEAR(sparse.intervals[1].from, dense.intervals[3].from, kStandEndTol);
  EXPECT_NEAR(sparse.intervals[1].to, dense.intervals[3].to, kStandEndTol);
  EXPECT_NEAR(*sparse.intervals[1].mu_star_max, *dense.intervals[3].mu_star_max, 1e-12);
}

// The extrema over an interval are those of μ*(q) and the margin themselves: against Brent's
// method (Boost) started from the best of a dense scan.
TEST(Stand, ExtremaAreTheFunctionsOwn) {
  const Scenario sc =
      load_scenario(std::filesystem::path(FOOTING_SOURCE_DIR) / "examples/sinusoid.yaml", {});
  const Model model = compile(sc.model);
  const Stand st = stand(model, 0, 0.4, 101);
  ASSERT_EQ(st.intervals.size(), 1u);
  const StandInterval& i = st.intervals[0];
  Workspace ws;
  const auto extremum = [&](auto value) {
    const int n = 4001;
    double best = 0, best_v = std::numeric_limits<double>::infinity();
    for (int k = 0; k < n; ++k) {
      const double q = 0.4 * k / (n - 1), v = value(answer_at(model, ws, q));
      if (v < best_v) best = q, best_v = v;
    }
    const auto f = [&](double q) { return value(answer_at(model, ws, q)); };
    return std::min(best_v, boost::math::tools::brent_find_minima(f, std::max(0.0, best - 1e-4),
                                                                  std::min(0.4, best + 1e-4), 40)
                                .second);
  };
  EXPECT_NEAR(*i.mu_star_max, -extremum([](const Answer& a) { return -a.mu_star; }), 1e-12);
  EXPECT_NEAR(*i.margin_min, extremum([](const Answer& a) { return a.margin; }), 1e-12);
  // μ* = |f|/N of the μ* solution's friction force, which changes sign: its least value is 0,
  // at a kink, found to the slope of μ* times the extremum tolerance.
  EXPECT_LE(*i.mu_star_min, 1e-8);
  EXPECT_LE(*i.mu_star_min, extremum([](const Answer& a) { return a.mu_star; }) + 1e-9);
}

// The seeds stand_seed names are the ones the search started from: each lies in an interval of
// its own answer, and its μ* within that interval's extremes, which include every point analysed
// (what `footing plot` holds a report's scenario to). Evenly spaced, with both ends exact.
TEST(Stand, SeedsAreInTheirIntervalsWithinItsExtremes) {
  EXPECT_EQ(stand_seed(-0.1, 0.3, 7, 0), -0.1);
  EXPECT_EQ(stand_seed(-0.1, 0.3, 7, 6), 0.3);
  EXPECT_DOUBLE_EQ(stand_seed(-0.1, 0.3, 5, 2), 0.1);
  test::for_each_example([](const auto& path, const Scenario&, const Model&) {
    SCOPED_TRACE(path.filename().string());
    const Model model =
        compile(load_scenario(path, {"robot.friction.kinetic=0.05", static_mu(0.3)}).model);
    const long count = 23;
    const Stand st = stand(model, 0, 0.4, count);
    Workspace ws;
    for (long i = 0; i < count; ++i) {
      const double q = stand_seed(0, 0.4, count, i);
      const Answer a = answer_at(model, ws, q);
      const StandInterval& in = interval_at(st, q);
      EXPECT_TRUE(a.same(in)) << q;
      if (in.mu_star_min && in.mu_star_max) {
        EXPECT_GE(a.mu_star, *in.mu_star_min) << q;
        EXPECT_LE(a.mu_star, *in.mu_star_max) << q;
      }
    }
  });
}

TEST(Stand, MisuseThrows) {
  const Model model = model_of({});
  EXPECT_THROW(stand(model, 0.1, 0.1, 10), std::invalid_argument);
  EXPECT_THROW(stand(model, 0.2, 0.1, 10), std::invalid_argument);
  EXPECT_THROW(stand(model, 0, std::nan(""), 10), std::invalid_argument);
  EXPECT_THROW(stand(model, 0, 1, 1), std::invalid_argument);
  EXPECT_THROW(stand(model, 0, 1, kMaxStandSeeds + 1), std::invalid_argument);
  StandOptions o;
  o.tolerance = 0;
  EXPECT_THROW(stand(model, 0, 1, 10, o), std::invalid_argument);
  o = {};
  o.mu = std::array<double, 2>{0.5, -1};
  EXPECT_THROW(stand(model, 0, 1, 10, o), std::invalid_argument);
}

// With per-foot friction the extrema are of the factor k on the pair, and it holds where k ≤ 1.
TEST(Stand, PerFootFrictionReportsTheFactor) {
  const Model model = model_of({"terrain.type=slope", "terrain.angle_deg=20"});
  StandOptions o;
  o.mu = std::array<double, 2>{0.2, 0.8};
  const Stand st = stand(model, -0.2, 0.2, 21, o);
  EXPECT_TRUE(st.per_foot);
  ASSERT_EQ(st.intervals.size(), 1u);
  Workspace ws;
  AnalysisOptions a;
  a.statics.mu = o.mu;
  const Analysis at = analyze(model, ws, 0.0, a);
  EXPECT_NEAR(*st.intervals[0].mu_star_min, *at.statics->mu_star_factor, 1e-12);
  EXPECT_EQ(st.intervals[0].holds, *at.statics->mu_star_factor <= 1);
}

}  // namespace
}  // namespace footing
