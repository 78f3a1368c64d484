// The statics stage alone (docs/model.md §4) on hand-built poses: the whole stage, and its parts
// (μ*, the support interval, the critical tilt) on the same problems.
#include <benchmark/benchmark.h>

#include <cmath>
#include <numbers>
#include <vector>

#include "footing/model.hpp"
#include "footing/pose.hpp"
#include "footing/statics.hpp"

namespace footing {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

Model make_model() {
  ModelSpec spec;
  spec.robot.spine_length = 0.30;
  spec.robot.leg_lengths = {0.10, 0.10};
  spec.robot.com_offset = {0.0, 0.02};
  spec.robot.mass = 1.5;
  spec.robot.mu_static = {0.6, 0.6};
  spec.robot.mu_kinetic = {0.5, 0.5};
  return compile(spec);
}

Contact contact(Feature f, const Vec2& p, const Vec2& n1, const Vec2& n2) {
  Contact c;
  c.feature = f;
  c.point_W = p;
  c.normal_count = n1 == n2 ? 1 : 2;
  c.normals_W = {n1, n2};
  c.normal_W = (n1 + n2).normalized();
  return c;
}

/// The rigid robot with foot A's tip at p_A and pitch β, touching at the given contacts.
Pose make_pose(const Model& model, const Vec2& p_A, double pitch, const Vec2& n_A1,
               const Vec2& n_A2, const Vec2& n_B1, const Vec2& n_B2) {
  Pose p = placed_pose(model.robot, p_A, pitch);
  p.contacts = {contact(Feature::A_tip, p.feet_W[0], n_A1, n_A2),
                contact(Feature::B_tip, p.feet_W[1], n_B1, n_B2)};
  return p;
}

/// Slope, V valley, ridge, a corner (two normals) and a self-locking V.
std::vector<Pose> poses(const Model& model) {
  const double t = 20 * kDeg;
  const Vec2 slope(-std::sin(t), std::cos(t)), left(std::sin(t), std::cos(t)),
      right(-std::sin(t), std::cos(t));
  const Vec2 up = Vec2::UnitY(), wall = Vec2::UnitX();
  return {make_pose(model, {0, 0}, t, slope, slope, slope, slope),
          make_pose(model, {-0.15, 0}, 0, left, left, right, right),
          make_pose(model, {-0.15, 0}, 0, right, right, left, left),
          make_pose(model, {0, 0}, 0, up, wall, up, up),
          make_pose(model, {0, 0}, 0, unit(10 * kDeg), unit(170 * kDeg), up, up)};
}

void BM_StaticsStage(benchmark::State& state) {
  const Model model = make_model();
  const Pose pose = poses(model)[static_cast<std::size_t>(state.range(0))];
  for (auto _ : state) benchmark::DoNotOptimize(statics(model, pose));
}
BENCHMARK(BM_StaticsStage)->DenseRange(0, 4)->ArgName("pose");

StaticsProblem problem(int which) {
  const Model model = make_model();
  const Pose pose = poses(model)[static_cast<std::size_t>(which)];
  return statics_problem(model, pose, {0.6, 0.6});
}

void BM_MuStar(benchmark::State& state) {
  const StaticsProblem pb = problem(static_cast<int>(state.range(0)));
  const ForceLine line = force_line(pb);
  for (auto _ : state) benchmark::DoNotOptimize(mu_star(pb, line));
}
BENCHMARK(BM_MuStar)->DenseRange(0, 4)->ArgName("pose");

void BM_LambdaInterval(benchmark::State& state) {
  const StaticsProblem pb = problem(static_cast<int>(state.range(0)));
  const ForceLine line = force_line(pb);
  for (auto _ : state) benchmark::DoNotOptimize(lambda_interval(pb, line));
}
BENCHMARK(BM_LambdaInterval)->DenseRange(0, 4)->ArgName("pose");

void BM_SupportInterval(benchmark::State& state) {
  const StaticsProblem pb = problem(static_cast<int>(state.range(0)));
  for (auto _ : state) benchmark::DoNotOptimize(support_interval(pb));
}
BENCHMARK(BM_SupportInterval)->DenseRange(0, 4)->ArgName("pose");

void BM_CriticalTilt(benchmark::State& state) {
  const StaticsProblem pb = problem(static_cast<int>(state.range(0)));
  for (auto _ : state) benchmark::DoNotOptimize(critical_tilt(pb));
}
BENCHMARK(BM_CriticalTilt)->DenseRange(0, 4)->ArgName("pose");

}  // namespace
}  // namespace footing

BENCHMARK_MAIN();
