// The fine-sweep cache (src/pose/sweep_cache.hpp) changes no result: along fine sweeps of every
// example scenario and of the property tests' random terrains and robots, a workspace with the
// cache on and one with it off (every pose solved from scratch) give the same bits for every
// double of every pose and of its derivatives. The cache must also have spared searches on the
// way, or the comparison would show nothing.
#include "pose/sweep_cache.hpp"

#include <gtest/gtest.h>

#include <cstring>
#include <optional>
#include <random>
#include <string>
#include <vector>

#include "footing/pose.hpp"
#include "support/examples.hpp"
#include "support/scenarios.hpp"

namespace footing {
namespace {

void push(std::vector<double>& out, const Vec2& v) {
  out.push_back(v.x());
  out.push_back(v.y());
}

// Every double of the pose, in a fixed order.
std::vector<double> doubles_of(const Pose& p) {
  std::vector<double> out{p.q, p.pitch, p.window_lo, p.window_hi};
  push(out, p.com_W);
  for (const Vec2& v : p.hips_W) push(out, v);
  for (const Vec2& v : p.feet_W) push(out, v);
  for (const Contact& c : p.contacts) {
    push(out, c.point_W);
    for (const Vec2& n : c.normals_W) push(out, n);
    push(out, c.normal_W);
    out.push_back(c.tangent_angle);
  }
  return out;
}

std::vector<double> doubles_of(const PoseDerivatives& d) {
  std::vector<double> out{d.dpitch, d.d2pitch};
  for (const Vec2* v : {&d.dcom, &d.d2com, &d.dfoot_A, &d.d2foot_A, &d.dcontact_B}) push(out, *v);
  return out;
}

bool same_bits(const std::vector<double>& a, const std::vector<double>& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(double)) == 0;
}

// The same pose from the two workspaces, bit for bit: its doubles, its discrete fields and its
// derivatives (read through each workspace, as a sweep reads them).
void expect_same(const Model& m, Workspace& on, Workspace& off, double q, const std::string& what) {
  const Pose a = rest_pose(m, on, q), b = rest_pose(m, off, q);
  const std::string at = what + " at q = " + std::to_string(q);
  ASSERT_EQ(a.status, b.status) << at;
  EXPECT_EQ(a.reason, b.reason) << at;
  EXPECT_EQ(a.body_contact, b.body_contact) << at;
  EXPECT_EQ(a.seed_case, b.seed_case) << at;
  for (int c = 0; c < 2; ++c) {
    EXPECT_EQ(a.contacts[c].feature, b.contacts[c].feature) << at;
    EXPECT_EQ(a.contacts[c].normal_count, b.contacts[c].normal_count) << at;
    EXPECT_EQ(a.contacts[c].on_vertex, b.contacts[c].on_vertex) << at;
    EXPECT_EQ(a.contacts[c].piece, b.contacts[c].piece) << at;
  }
  EXPECT_TRUE(same_bits(doubles_of(a), doubles_of(b))) << at;
  const auto da = pose_derivatives(m, on, a), db = pose_derivatives(m, off, b);
  ASSERT_EQ(da.has_value(), db.has_value()) << at;
  if (da) {
    EXPECT_TRUE(same_bits(doubles_of(*da), doubles_of(*db))) << at;
  }
}

// A fine sweep of `steps` poses from q0, `step` apart, on a workspace with the cache on and one
// with it off. Returns the searches the cache spared.
long sweep_both(const Model& m, double q0, double step, int steps, const std::string& what) {
  Workspace on, off;
  detail::set_sweep_cache(off, false);
  for (int i = 0; i <= steps && !::testing::Test::HasFatalFailure(); ++i)
    expect_same(m, on, off, q0 + step * i, what);
  const auto spared_off = detail::sweep_searches_spared(off);
  EXPECT_EQ(spared_off[0] + spared_off[1], 0) << what;
  const auto spared = detail::sweep_searches_spared(on);
  return spared[0] + spared[1];
}

TEST(SweepCache, EveryExampleOverAFineSweepHasTheSameBitsWithTheCacheOnAndOff) {
  long spared = 0;
  int examples = 0;
  test::for_each_example([&](const auto& path, const Scenario& sc, const Model& m) {
    ++examples;
    // 0.4 m about the example's q in steps of 10⁻⁴ m: fine enough for the rooms to be shown.
    spared += sweep_both(m, sc.q - 0.2, 1e-4, 4000, path.filename().string());
  });
  EXPECT_GE(examples, 10);
  EXPECT_GT(spared, 10000);  // the analytic examples' sweeps are spared most searches
}

TEST(SweepCache, RandomTerrainsAndRobotsOverFineSweepsHaveTheSameBitsWithTheCacheOnAndOff) {
  using test::RandomKind;
  const int n = static_cast<int>(12 * test::property_scale());
  std::mt19937_64 rng(0x5eedcac4u);
  long spared_analytic = 0;
  for (RandomKind kind :
       {RandomKind::flat, RandomKind::slope, RandomKind::zigzag, RandomKind::zigzag_fourier,
        RandomKind::sinusoid, RandomKind::cylinders, RandomKind::discs, RandomKind::polyline}) {
    for (int i = 0; i < n; ++i) {
      const test::RandomScenario sc = test::random_scenario(kind, rng);
      const Model m = test::make_model(sc.terrain, sc.robot);
      const std::string what = test::describe_scenario(sc.terrain, sc.robot, sc.q);
      // From q, 300 poses 2·10⁻⁵ m apart: a fine sweep for every robot drawn.
      const long spared = sweep_both(m, sc.q, 2e-5, 300, what);
      if (kind == RandomKind::zigzag_fourier || kind == RandomKind::sinusoid)
        spared_analytic += spared;
      else
        EXPECT_EQ(spared, 0) << what;  // rooms are shown on analytic terrain only
    }
  }
  EXPECT_GT(spared_analytic, 100L * n);
}

}  // namespace
}  // namespace footing
