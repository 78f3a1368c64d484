// The pipeline pose → pose_derivatives → statics: V′ and V″ along q against MODEL.md §7 and
// against the rest pose itself, and equilibrium of every reported solution on every example.
#include <fmt/format.h>
#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <new>
#include <string>
#include <vector>

#include "footing/analysis.hpp"
#include "footing/scenario.hpp"
#include "support/tolerances.hpp"

namespace {

// Every allocation in this test program is counted, so that a test can say none happens.
std::atomic<long> g_allocations{0};

}  // namespace

// GCC pairs the malloc inside this operator new with the free inside operator delete once both are
// inlined into a caller, and warns of a mismatch that is not there.
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmismatched-new-delete"
void* operator new(std::size_t n) {
  g_allocations.fetch_add(1, std::memory_order_relaxed);
  if (void* p = std::malloc(n == 0 ? 1 : n)) return p;
  throw std::bad_alloc();
}
void operator delete(void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
#pragma GCC diagnostic pop

namespace {

using namespace footing;

// A symmetric V valley or ridge of zig-zag faces at θ, with equal legs and G on the spine's
// middle at height d above the spine; foot A placed so that the pose is symmetric.
Model symmetric(double theta, double legs, double d) {
  ModelSpec s;
  s.robot.spine_length = 0.30;
  s.robot.leg_lengths = {legs, legs};
  s.robot.com_offset = {0.0, d};
  // Big triangles (r = 0.4): the feet stay on the two faces that meet at x = r (ridge) or x = 2r.
  s.terrain = ZigzagSpec{theta, 0.4, 0.0};
  return compile(s);
}

// Calls f(path, scenario, model) for every example scenario.
template <class F>
void for_each_example(const F& f) {
  for (const auto& entry : std::filesystem::directory_iterator(std::string(FOOTING_SOURCE_DIR) + "/examples")) {
    const Scenario sc = load_scenario(entry.path());
    f(entry.path(), sc, compile(sc.model));
  }
}

// V″ = ∓4·mg·t²·(t/2 ∓ e/L)/L (MODEL.md §7) with e the height of G above the feet's line.
TEST(Potential, SecondDerivativeInTheSymmetricValleyAndOnTheRidge) {
  const double theta = 20 * std::numbers::pi / 180, t = std::tan(theta), L = 0.30;
  for (bool ridge : {false, true}) {
    for (double d : {0.0, 0.03, -0.05}) {
      const double legs = ridge ? 0.12 : 0.10;
      const Model m = symmetric(theta, legs, d);
      Workspace ws;
      // Equal legs: the feet are L apart and level; the axis is the vertex at x = r (ridge) or 2r.
      const double axis = ridge ? 0.4 : 0.8;
      const Analysis a = analyze(m, ws, axis - L / 2);
      ASSERT_EQ(a.pose.status, PoseStatus::ok);
      ASSERT_EQ(a.pose.contacts[1].feature, Feature::B_tip);
      ASSERT_NEAR(a.pose.feet_W[1].x(), axis + L / 2, 1e-12);
      ASSERT_TRUE(a.d2V && a.dV);
      const double e = legs + d;  // the spine is level: G is L1 + d above the feet
      const double mg = m.weight();
      const double expected = ridge ? 4 * mg * t * t * (t / 2 - e / L) / L : -4 * mg * t * t * (t / 2 + e / L) / L;
      EXPECT_NEAR(*a.dV, 0.0, 1e-12 * mg);
      EXPECT_NEAR(*a.d2V, expected, 1e-9 * std::abs(expected)) << (ridge ? "ridge" : "valley") << " d = " << d;
      // μ* = 0 in both (MODEL.md §7).
      ASSERT_TRUE(a.statics && a.statics->mu_star);
      EXPECT_NEAR((*a.statics->mu_star)[0], 0.0, 1e-12);
    }
  }
}

// On a slope with both tips on it the robot only translates: V′ = m·g·tan θ and V″ = 0, to the
// last digits, near the origin and far along the slope.
TEST(Potential, ExactOnASlopeAnywhereAlongIt) {
  ModelSpec s;
  s.robot.spine_length = 0.30;
  s.robot.leg_lengths = {0.10, 0.14};
  const double theta = 20 * std::numbers::pi / 180;
  s.terrain = SlopeSpec{theta};
  const Model m = compile(s);
  Workspace ws;
  const double expected = m.weight() * std::tan(theta);
  for (double q : {-0.1, 0.0, 0.123, 3.0, -250.0, 1e4}) {
    const Analysis a = analyze(m, ws, q);
    ASSERT_TRUE(a.dV && a.d2V) << q;
    EXPECT_NEAR(*a.dV, expected, 1e-13 * expected * (1 + std::abs(q))) << "q = " << q;
    EXPECT_NEAR(*a.d2V, 0.0, 1e-12 * m.weight()) << "q = " << q;
  }
}

// V′ and V″ against central differences of m·g·y_G of the rest pose itself on smooth terrains.
TEST(Potential, DerivativesMatchTheRestPoseAlongQ) {
  for (const char* name : {"sinusoid.yaml", "zigzag_fourier.yaml", "cylinders_case2.yaml", "slope_unequal_legs.yaml"}) {
    const Scenario sc = load_scenario(std::string(FOOTING_SOURCE_DIR) + "/examples/" + name);
    const Model m = compile(sc.model);
    Workspace ws;
    const double h = 1e-5;
    const Analysis a = analyze(m, ws, sc.q);
    ASSERT_TRUE(a.dV && a.d2V) << name;
    const double yp = rest_pose(m, ws, sc.q + h).com_W.y(), y0 = a.pose.com_W.y(), ym = rest_pose(m, ws, sc.q - h).com_W.y();
    const double mg = m.weight();
    EXPECT_NEAR(*a.dV, mg * (yp - ym) / (2 * h), 1e-6 * mg) << name;
    EXPECT_NEAR(*a.d2V, mg * (yp - 2 * y0 + ym) / (h * h), 1e-3 * std::max(1.0, std::abs(*a.d2V))) << name;
  }
}

// The derivatives read from the rest pose's pieces are those of a fresh fetch, on every example
// along a stretch of q (vertices, arcs and analytic pieces included): to rounding, as a straight
// piece's slope is read from ends that depend on the stretch fetched.
TEST(Potential, DerivativesFromTheWorkspaceArePoseDerivatives) {
  const auto near = [](double a, double b) { return std::abs(a - b) <= 1e-13 * (1 + std::abs(a)); };
  const auto near2 = [&](const Vec2& a, const Vec2& b) { return near(a.x(), b.x()) && near(a.y(), b.y()); };
  int compared = 0;
  for_each_example([&](const std::filesystem::path& path, const Scenario& sc, const Model& m) {
    Workspace ws;
    for (int i = 0; i <= 100; ++i) {
      const Pose p = rest_pose(m, ws, sc.q - 0.1 + 0.002 * i);
      const auto fetched = pose_derivatives(m, p), reused = pose_derivatives(m, ws, p);
      ASSERT_EQ(fetched.has_value(), reused.has_value()) << path << " q = " << p.q;
      if (!fetched) continue;
      EXPECT_TRUE(near(fetched->dpitch, reused->dpitch)) << path << " q = " << p.q;
      EXPECT_TRUE(near(fetched->d2pitch, reused->d2pitch)) << path << " q = " << p.q;
      EXPECT_TRUE(near2(fetched->d2com, reused->d2com)) << path << " q = " << p.q;
      EXPECT_TRUE(near2(fetched->dcontact_B, reused->dcontact_B)) << path << " q = " << p.q;
      ++compared;
    }
  });
  EXPECT_GT(compared, 1000);
}

TEST(Potential, NullWhereThePoseIsNotDifferentiable) {
  // Foot A on a zig-zag peak (a vertex).
  ModelSpec s;
  s.terrain = ZigzagSpec{};
  const Model m = compile(s);
  Workspace ws;
  const Analysis a = analyze(m, ws, 0.10);
  ASSERT_EQ(a.pose.status, PoseStatus::ok);
  ASSERT_TRUE(a.pose.contacts[0].on_vertex);
  EXPECT_FALSE(a.dV);
  EXPECT_FALSE(a.d2V);
}

TEST(Equilibrium, EveryReportedSolutionOnEveryExampleBalances) {
  int checked = 0;
  for_each_example([&](const std::filesystem::path& path, const Scenario& sc, const Model& m) {
    Workspace ws;
    for (int i = 0; i <= 40; ++i) {
      const double q = sc.q - 0.1 + 0.005 * i;
      const Analysis a = analyze(m, ws, q);
      if (!a.statics) continue;
      const StaticsProblem prob = statics_problem(m, a.pose, a.statics->mu);
      for (const auto& f : {a.statics->vertical_defined ? a.statics->particular : std::nullopt, a.statics->mu_star_forces}) {
        if (!f) continue;
        // Σ F + W = 0 and Σ (p − G) × F = 0, written out here.
        const Vec2 W(0, -m.weight());
        const Vec2 sum = (*f)[0] + (*f)[1] + W;
        const double moment = cross(a.pose.contacts[0].point_W - a.pose.com_W, (*f)[0]) +
                              cross(a.pose.contacts[1].point_W - a.pose.com_W, (*f)[1]);
        EXPECT_LE(sum.norm(), test::kEquilibriumTol * m.weight()) << path << " q = " << q;
        EXPECT_LE(std::abs(moment), test::kEquilibriumTol * m.weight() * m.robot.spine_length()) << path;
        EXPECT_LE(equilibrium_residual(prob, *f), test::kEquilibriumTol);
        ++checked;
      }
    }
  });
  EXPECT_GT(checked, 500);
}

// A sweep allocates nothing per pose: after a warm-up that sizes the workspace and the per-thread
// buffers, a whole period of analyses on every example makes no allocation at all.
TEST(Workspace, NoAllocationPerPose) {
  for_each_example([&](const std::filesystem::path& path, const Scenario& sc, const Model& m) {
    Workspace ws;
    const auto sweep = [&] {
      double sink = 0;
      for (int i = 0; i <= 200; ++i) sink += analyze(m, ws, sc.q - 0.2 + 0.002 * i).pose.pitch;
      return sink;
    };
    sweep();
    const long before = g_allocations.load();
    const double sink = sweep();
    EXPECT_EQ(g_allocations.load() - before, 0) << path << " (" << sink << ")";
  });
}

}  // namespace

// Each part asked for alone gives exactly the full analysis's values for it, and leaves every
// other part absent: a part's inputs are computed with it, and nothing left out is computed.
TEST(Parts, EachPartAloneGivesTheFullAnalysisValuesAndNothingElse) {
  using Check = void (*)(const Analysis& full, const Analysis& part, bool asked, const std::string& where);
  const auto same = [](const auto& a, const auto& b) { return a.has_value() == b.has_value() && (!a || *a == *b); };
  struct Case {
    const char* name;
    AnalysisOptions options;
    Check check;
  };
  AnalysisOptions none;
  none.derivatives = false;
  none.statics.parts = {false, false, false, false, false};
  const auto with = [&](auto set) {
    AnalysisOptions o = none;
    set(o);
    return o;
  };
  // The fields of a part: equal to the full analysis's when asked for, absent when not.
  const Check derivatives = [](const Analysis& f, const Analysis& p, bool asked, const std::string& where) {
    EXPECT_EQ(p.dV.has_value(), asked && f.dV.has_value()) << where;
    if (asked && f.dV) { EXPECT_EQ(*p.dV, *f.dV) << where; }
    if (asked && f.d2V) { EXPECT_EQ(*p.d2V, *f.d2V) << where; }
  };
  const Check mu_star = [](const Analysis& f, const Analysis& p, bool asked, const std::string& where) {
    const Statics &fs = *f.statics, &ps = *p.statics;
    EXPECT_EQ(ps.mu_star_factor.has_value(), asked && fs.mu_star_factor.has_value()) << where;
    if (!asked) return;
    EXPECT_EQ(ps.mu_star_factor, fs.mu_star_factor) << where;
    EXPECT_EQ(ps.lambda_at_mu_star, fs.lambda_at_mu_star) << where;
    EXPECT_EQ(ps.mu_star_forces.has_value(), fs.mu_star_forces.has_value()) << where;
    if (fs.mu_star_forces) { EXPECT_TRUE((*ps.mu_star_forces)[0] == (*fs.mu_star_forces)[0] && (*ps.mu_star_forces)[1] == (*fs.mu_star_forces)[1]) << where; }
  };
  const Check interval = [](const Analysis& f, const Analysis& p, bool asked, const std::string& where) {
    const Statics &fs = *f.statics, &ps = *p.statics;
    EXPECT_EQ(ps.feasible, asked && fs.feasible) << where;
    EXPECT_EQ(ps.lambda_lo.has_value(), asked && fs.lambda_lo.has_value()) << where;
    if (!asked) return;
    EXPECT_EQ(ps.interval_empty, fs.interval_empty) << where;
    EXPECT_EQ(ps.lambda_lo, fs.lambda_lo) << where;
    EXPECT_EQ(ps.lambda_hi, fs.lambda_hi) << where;
  };
  const Check support = [](const Analysis& f, const Analysis& p, bool asked, const std::string& where) {
    const Statics &fs = *f.statics, &ps = *p.statics;
    EXPECT_EQ(ps.margin.has_value(), asked && fs.margin.has_value()) << where;
    EXPECT_EQ(ps.support_interval.has_value(), asked && fs.support_interval.has_value()) << where;
    if (!asked) return;
    EXPECT_EQ(ps.margin, fs.margin) << where;
    if (fs.support_interval) { EXPECT_TRUE(ps.support_interval->lo == fs.support_interval->lo && ps.support_interval->hi == fs.support_interval->hi) << where; }
  };
  const Check legs = [](const Analysis& f, const Analysis& p, bool asked, const std::string& where) {
    const Statics &fs = *f.statics, &ps = *p.statics;
    EXPECT_EQ(ps.legs.has_value(), asked && fs.legs.has_value()) << where;
    if (!asked || !fs.legs) return;
    for (int i = 0; i < 2; ++i) {
      EXPECT_TRUE((*ps.legs)[i].axial == (*fs.legs)[i].axial && (*ps.legs)[i].lateral == (*fs.legs)[i].lateral &&
                  (*ps.legs)[i].hip_moment == (*fs.legs)[i].hip_moment) << where;
    }
  };
  const Check tilt = [](const Analysis& f, const Analysis& p, bool asked, const std::string& where) {
    const Statics &fs = *f.statics, &ps = *p.statics;
    EXPECT_EQ(ps.critical_tilt_down.has_value(), asked && fs.critical_tilt_down.has_value()) << where;
    if (!asked) return;
    EXPECT_EQ(ps.critical_tilt_down, fs.critical_tilt_down) << where;
    EXPECT_EQ(ps.critical_tilt_up, fs.critical_tilt_up) << where;
  };
  const std::vector<Case> cases = {
      {"derivatives", with([](AnalysisOptions& o) { o.derivatives = true; }), derivatives},
      {"mu_star", with([](AnalysisOptions& o) { o.statics.parts.mu_star = true; }), mu_star},
      {"lambda_interval", with([](AnalysisOptions& o) { o.statics.parts.lambda_interval = true; }), interval},
      {"support", with([](AnalysisOptions& o) { o.statics.parts.support = true; }), support},
      {"leg_loads", with([](AnalysisOptions& o) { o.statics.parts.leg_loads = true; }), legs},
      {"critical_tilt", with([](AnalysisOptions& o) { o.statics.parts.critical_tilt = true; }), tilt},
  };
  int compared = 0, with_tilt = 0;
  for_each_example([&](const std::filesystem::path& path, const Scenario& sc, const Model& m) {
    Workspace ws;
    for (int i = 0; i <= 30; ++i) {
      const double q = sc.q - 0.15 + 0.01 * i;
      const Analysis full = analyze(m, ws, q);
      if (!full.statics) continue;
      with_tilt += full.statics->critical_tilt_down.has_value();
      for (const Case& c : cases) {
        const Analysis part = analyze(m, ws, q, c.options);
        const std::string where = fmt::format("{} q = {} asking for {}", path.filename().string(), q, c.name);
        ASSERT_TRUE(part.statics) << where;
        // The pose and the vertical solution are always there.
        EXPECT_EQ(part.pose.pitch, full.pose.pitch) << where;
        EXPECT_TRUE(same(part.statics->vertical_mu_required, full.statics->vertical_mu_required)) << where;
        // The part asked for (legs also bring μ*, the tilt also feasibility), and none other.
        for (const Case& other : cases) {
          const bool implied = (c.check == legs && other.check == mu_star) || (c.check == tilt && other.check == interval);
          other.check(full, part, other.check == c.check || implied, where);
        }
        ++compared;
      }
    }
  });
  EXPECT_GT(compared, 1500);
  EXPECT_GT(with_tilt, 100);
}
