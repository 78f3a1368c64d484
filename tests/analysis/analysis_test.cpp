// The pipeline pose → pose_derivatives → statics: V′ and V″ along q against docs/model.md §7 and
// against the rest pose itself, and equilibrium of every reported solution on every example.
#include "footing/analysis.hpp"

#include <fmt/format.h>
#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <new>
#include <random>
#include <string>
#include <vector>

#include "footing/scenario.hpp"
#include "support/differences.hpp"
#include "support/examples.hpp"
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

using test::for_each_example;

// V″ = ∓4·mg·t²·(t/2 ∓ e/L)/L (docs/model.md §7) with e the height of G above the feet's line.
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
      const double expected =
          ridge ? 4 * mg * t * t * (t / 2 - e / L) / L : -4 * mg * t * t * (t / 2 + e / L) / L;
      EXPECT_NEAR(*a.dV, 0.0, 1e-12 * mg);
      EXPECT_NEAR(*a.d2V, expected, 1e-9 * std::abs(expected))
          << (ridge ? "ridge" : "valley") << " d = " << d;
      // μ* = 0 in both (docs/model.md §7).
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
  for (const char* name : {"sinusoid.yaml", "zigzag_fourier.yaml", "cylinders_case2.yaml",
                           "slope_unequal_legs.yaml"}) {
    const Scenario sc = load_scenario(std::string(FOOTING_SOURCE_DIR) + "/examples/" + name);
    const Model m = compile(sc.model);
    Workspace ws;
    const double h = 1e-5;
    const Analysis a = analyze(m, ws, sc.q);
    ASSERT_TRUE(a.dV && a.d2V) << name;
    const double yp = rest_pose(m, ws, sc.q + h).com_W.y(), y0 = a.pose.com_W.y(),
                 ym = rest_pose(m, ws, sc.q - h).com_W.y();
    const double mg = m.weight();
    EXPECT_NEAR(*a.dV, mg * (yp - ym) / (2 * h), 1e-6 * mg) << name;
    EXPECT_NEAR(*a.d2V, mg * (yp - 2 * y0 + ym) / (h * h), 1e-3 * std::max(1.0, std::abs(*a.d2V)))
        << name;
  }
}

// A tip pressed against a vertical face slides along it (docs/model.md §8): V′ and V″ are those of
// m·g·y_G of the rest pose itself, on a step up (the face looks back at the robot), a deep step
// down (the face looks forward, tip B caught under its edge) and random polylines with vertical
// faces, both ways.
TEST(Potential, TipOnAVerticalFaceSlidesAlongIt) {
  std::vector<std::vector<Vec2>> profiles = {{{-1.0, 0.0}, {0.2, 0.0}, {0.2, 0.05}, {1.0, 0.05}},
                                             {{-1.0, 0.3}, {0.0, 0.3}, {0.0, 0.0}, {1.0, 0.0}}};
  std::mt19937 rng(20261222);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  for (int k = 0; k < 6; ++k) {
    std::vector<Vec2> pts{{-1.0, 0.0}};
    while (pts.back().x() < 1.0) {
      const Vec2 last = pts.back();
      if (unit(rng) < 0.6) {
        const double rise = (unit(rng) < 0.5 ? -1 : 1) * (0.02 + 0.25 * unit(rng));
        pts.push_back({last.x(), last.y() + rise});
      }
      pts.push_back(
          {pts.back().x() + 0.08 + 0.3 * unit(rng), pts.back().y() + 0.1 * (unit(rng) - 0.5)});
    }
    profiles.push_back(pts);
  }
  std::array<int, 2> checked{};  // faces looking back (n_x < 0), forward (n_x > 0)
  for (std::size_t k = 0; k < profiles.size(); ++k) {
    ModelSpec s;
    s.robot.spine_length = 0.30;
    s.robot.leg_lengths = {0.10, 0.12};
    s.terrain = PolylineSpec{profiles[k]};
    const Model m = compile(s);
    const double mg = m.weight();
    const auto y_G = [&m](double q) {
      Workspace w;
      return analyze(m, w, q).pose.com_W.y();
    };
    Workspace ws;
    for (double q = profiles[k].front().x() + 0.01; q < profiles[k].back().x(); q += 0.0031) {
      const Analysis a = analyze(m, ws, q);
      if (a.pose.status != PoseStatus::ok) continue;
      const Contact& c = a.pose.contacts[1];
      if (c.feature != Feature::B_tip || c.on_vertex || c.normal_W.y() != 0.0) continue;
      if (!test::same_contacts(m, ws, q)) continue;
      const std::string where = fmt::format("profile {} q = {}", k, q);
      ASSERT_TRUE(a.dV && a.d2V) << where;
      const test::Difference d1 = test::first(y_G, q), d2 = test::second(y_G, q);
      EXPECT_LE(std::abs(*a.dV - mg * d1.value), mg * d1.bound) << where << " V′ " << *a.dV;
      EXPECT_LE(std::abs(*a.d2V - mg * d2.value), mg * d2.bound) << where << " V″ " << *a.d2V;
      ++checked[c.normal_W.x() > 0 ? 1 : 0];
    }
  }
  EXPECT_GT(checked[0], 10);
  EXPECT_GT(checked[1], 10);
}

// The derivatives read from the rest pose's pieces are those of a fresh fetch, on every example
// along a stretch of q (vertices, arcs and analytic pieces included): to rounding, as a straight
// piece's slope is read from ends that depend on the stretch fetched; on analytic terrain, whose
// jets the rest pose keeps, to the bit.
TEST(Potential, DerivativesFromTheWorkspaceArePoseDerivatives) {
  const auto near = [](double a, double b) { return std::abs(a - b) <= 1e-13 * (1 + std::abs(a)); };
  const auto near2 = [&](const Vec2& a, const Vec2& b) {
    return near(a.x(), b.x()) && near(a.y(), b.y());
  };
  int compared = 0, analytic = 0;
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
      if (m.terrain->kind() == TerrainKind::sinusoid ||
          m.terrain->kind() == TerrainKind::zigzag_fourier) {
        EXPECT_EQ(fetched->dpitch, reused->dpitch) << path << " q = " << p.q;
        EXPECT_EQ(fetched->d2pitch, reused->d2pitch) << path << " q = " << p.q;
        EXPECT_EQ(fetched->dcontact_B, reused->dcontact_B) << path << " q = " << p.q;
        ++analytic;
      }
      ++compared;
    }
  });
  EXPECT_GT(compared, 1000);
  EXPECT_GT(analytic, 300);
}

TEST(Potential, DerivativesFromAWorkspaceLastUsedOnAnotherTerrainAreThePosesOwn) {
  // The rest pose keeps the terrain's jets at the contacts for the derivatives; a workspace that
  // solved another terrain's pose since (both analytic, one piece of index 0, the same q) must
  // not lend that terrain's jets to this pose's derivatives.
  ModelSpec a, b;
  a.terrain = SinusoidSpec{0.02, 0.4, 0.0, 0.01};
  b.terrain = SinusoidSpec{0.03, 0.3, 1.0, 0.0};
  const Model ma = compile(a), mb = compile(b);
  Workspace ws;
  int compared = 0;
  for (int i = 0; i <= 20; ++i) {
    const double q = 0.02 * i;
    const Pose pb = rest_pose(mb, ws, q);
    rest_pose(ma, ws, q);
    const auto fetched = pose_derivatives(mb, pb), reused = pose_derivatives(mb, ws, pb);
    ASSERT_EQ(fetched.has_value(), reused.has_value()) << "q = " << q;
    if (!fetched) continue;
    EXPECT_EQ(fetched->dpitch, reused->dpitch) << "q = " << q;
    EXPECT_EQ(fetched->d2pitch, reused->d2pitch) << "q = " << q;
    ++compared;
  }
  EXPECT_GT(compared, 15);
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
      for (const auto& f : {a.statics->vertical_defined ? a.statics->particular : std::nullopt,
                            a.statics->mu_star_forces}) {
        if (!f) continue;
        // Σ F + W = 0 and Σ (p − G) × F = 0, written out here.
        const Vec2 W(0, -m.weight());
        const Vec2 sum = (*f)[0] + (*f)[1] + W;
        const double moment = cross(a.pose.contacts[0].point_W - a.pose.com_W, (*f)[0]) +
                              cross(a.pose.contacts[1].point_W - a.pose.com_W, (*f)[1]);
        EXPECT_LE(sum.norm(), test::kEquilibriumTol * m.weight()) << path << " q = " << q;
        EXPECT_LE(std::abs(moment), test::kEquilibriumTol * m.weight() * m.robot.spine_length())
            << path;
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

namespace {

// Each part asked for alone gives exactly the full analysis's values for it, and leaves every
// other part absent: a part's inputs are computed with it, and nothing left out is computed.
struct PartCheck {
  const char* name;
  AnalysisOptions options;
  bool (*same)(const Analysis& full, const Analysis& part);  // the part's fields, bit for bit
  bool (*absent)(const Analysis& part);                      // none of them computed
};

bool same_vectors(const std::optional<std::array<Vec2, 2>>& a,
                  const std::optional<std::array<Vec2, 2>>& b) {
  return a.has_value() == b.has_value() && (!a || ((*a)[0] == (*b)[0] && (*a)[1] == (*b)[1]));
}

std::vector<PartCheck> part_checks() {
  AnalysisOptions none;
  none.derivatives = false;
  none.statics.parts = {.mu_star = false,
                        .lambda_interval = false,
                        .support = false,
                        .leg_loads = false,
                        .critical_tilt = false};
  std::vector<PartCheck> checks(6, PartCheck{"", none, nullptr, nullptr});
  checks[0].name = "derivatives";
  checks[0].options.derivatives = true;
  checks[0].same = [](const Analysis& f, const Analysis& p) {
    return f.derivatives.has_value() == p.derivatives.has_value() && f.dV == p.dV && f.d2V == p.d2V;
  };
  checks[0].absent = [](const Analysis& p) { return !p.derivatives && !p.dV && !p.d2V; };
  checks[1].name = "mu_star";
  checks[1].options.statics.parts.mu_star = true;
  checks[1].same = [](const Analysis& f, const Analysis& p) {
    const Statics &a = *f.statics, &b = *p.statics;
    return a.mu_star_factor == b.mu_star_factor && a.mu_star == b.mu_star &&
           a.mu_star_attained == b.mu_star_attained && a.lambda_at_mu_star == b.lambda_at_mu_star &&
           same_vectors(a.mu_star_forces, b.mu_star_forces);
  };
  checks[1].absent = [](const Analysis& p) {
    const Statics& b = *p.statics;
    return !b.mu_star_factor && !b.mu_star && !b.mu_star_attained && !b.lambda_at_mu_star &&
           !b.mu_star_forces;
  };
  checks[2].name = "lambda_interval";
  checks[2].options.statics.parts.lambda_interval = true;
  checks[2].same = [](const Analysis& f, const Analysis& p) {
    const Statics &a = *f.statics, &b = *p.statics;
    return a.feasible == b.feasible && a.interval_empty == b.interval_empty &&
           a.lambda_lo == b.lambda_lo && a.lambda_hi == b.lambda_hi;
  };
  checks[2].absent = [](const Analysis& p) {
    const Statics& b = *p.statics;
    return !b.feasible && b.interval_empty && !b.lambda_lo && !b.lambda_hi;
  };
  checks[3].name = "support";
  checks[3].options.statics.parts.support = true;
  checks[3].same = [](const Analysis& f, const Analysis& p) {
    const auto &a = f.statics->support_interval, &b = p.statics->support_interval;
    return f.statics->margin == p.statics->margin && a.has_value() == b.has_value() &&
           (!a || (a->lo == b->lo && a->hi == b->hi && a->axis_W == b->axis_W));
  };
  checks[3].absent = [](const Analysis& p) {
    return !p.statics->margin && !p.statics->support_interval;
  };
  checks[4].name = "leg_loads";
  checks[4].options.statics.parts.leg_loads = true;
  checks[4].same = [](const Analysis& f, const Analysis& p) {
    const auto &a = f.statics->legs, &b = p.statics->legs;
    if (a.has_value() != b.has_value()) return false;
    for (std::size_t i = 0; a && i < 2; ++i)
      if ((*a)[i].axial != (*b)[i].axial || (*a)[i].lateral != (*b)[i].lateral ||
          (*a)[i].hip_moment != (*b)[i].hip_moment)
        return false;
    return true;
  };
  checks[4].absent = [](const Analysis& p) { return !p.statics->legs; };
  checks[5].name = "critical_tilt";
  checks[5].options.statics.parts.critical_tilt = true;
  checks[5].same = [](const Analysis& f, const Analysis& p) {
    return f.statics->critical_tilt_down == p.statics->critical_tilt_down &&
           f.statics->critical_tilt_up == p.statics->critical_tilt_up;
  };
  checks[5].absent = [](const Analysis& p) {
    return !p.statics->critical_tilt_down && !p.statics->critical_tilt_up;
  };
  return checks;
}

TEST(Parts, EachPartAloneGivesTheFullAnalysisValuesAndNothingElse) {
  const std::vector<PartCheck> checks = part_checks();
  // Leg loads read the μ* solution, the critical tilt feasibility: asking for either brings its
  // input.
  const auto implied = [](const std::string& asked, const std::string& other) {
    return (asked == "leg_loads" && other == "mu_star") ||
           (asked == "critical_tilt" && other == "lambda_interval");
  };
  int compared = 0, with_tilt = 0, with_legs = 0, with_derivatives = 0;
  for_each_example([&](const std::filesystem::path& path, const Scenario& sc, const Model& m) {
    Workspace ws;
    for (int i = 0; i <= 30; ++i) {
      const double q = sc.q - 0.15 + 0.01 * i;
      const Analysis full = analyze(m, ws, q);
      if (!full.statics) continue;
      with_tilt += full.statics->critical_tilt_down.has_value();
      with_legs += full.statics->legs.has_value();
      with_derivatives += full.dV.has_value();
      for (const PartCheck& c : checks) {
        const Analysis part = analyze(m, ws, q, c.options);
        const std::string where =
            fmt::format("{} q = {} asking for {}", path.filename().string(), q, c.name);
        ASSERT_TRUE(part.statics) << where;
        // The pose and the vertical solution are always there.
        EXPECT_EQ(part.pose.pitch, full.pose.pitch) << where;
        EXPECT_EQ(part.statics->vertical_mu_required, full.statics->vertical_mu_required) << where;
        EXPECT_TRUE(same_vectors(part.statics->particular, full.statics->particular)) << where;
        for (const PartCheck& other : checks) {
          if (other.name == std::string(c.name) || implied(c.name, other.name))
            EXPECT_TRUE(other.same(full, part)) << where << ": " << other.name << " differs";
          else
            EXPECT_TRUE(other.absent(part)) << where << ": " << other.name << " computed";
        }
        ++compared;
      }
    }
  });
  EXPECT_GT(compared, 1500);
  EXPECT_GT(with_tilt, 100);
  EXPECT_GT(with_legs, 100);
  EXPECT_GT(with_derivatives, 100);
}

}  // namespace
