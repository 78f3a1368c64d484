// ns per rest pose on each built-in terrain, sweeping q over one terrain period.
#include <benchmark/benchmark.h>

#include "footing/pose.hpp"
#include "footing/scenario.hpp"

namespace {

void rest_pose_on(benchmark::State& state, const char* example, double q_from, double q_to) {
  const footing::Scenario sc = footing::load_scenario(std::string(FOOTING_SOURCE_DIR) + "/examples/" + example);
  const footing::Model model = footing::compile(sc.model);
  footing::Workspace ws;
  constexpr int kSteps = 257;
  int i = 0;
  for (auto _ : state) {
    const double q = q_from + (q_to - q_from) * (i % kSteps) / (kSteps - 1);
    benchmark::DoNotOptimize(footing::rest_pose(model, ws, q));
    ++i;
  }
}

}  // namespace

BENCHMARK_CAPTURE(rest_pose_on, flat_slope, "slope_unequal_legs.yaml", -0.2, 0.2);
BENCHMARK_CAPTURE(rest_pose_on, zigzag, "zigzag_ridge.yaml", 0.0, 0.25);
BENCHMARK_CAPTURE(rest_pose_on, cylinders, "cylinders_case1.yaml", 0.0, 0.2);
BENCHMARK_CAPTURE(rest_pose_on, step, "step.yaml", -0.2, 0.3);
BENCHMARK_CAPTURE(rest_pose_on, sinusoid, "sinusoid.yaml", 0.0, 0.4);
BENCHMARK_CAPTURE(rest_pose_on, zigzag_fourier, "zigzag_fourier.yaml", 0.0, 0.25);

BENCHMARK_MAIN();
