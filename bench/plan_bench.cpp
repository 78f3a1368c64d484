// The leg planner (docs/design.md, "Which leg lengths?"): a plan over one period of the sinusoid
// of examples/sinusoid.yaml at 1 001 q with both legs free, on one thread (target: under 2 s);
// one q of it; and what trying one pair of leg lengths costs, the robot recompiled alone
// (with_leg_lengths) against the whole spec set and compiled again.
#include <benchmark/benchmark.h>

#include <filesystem>

#include "footing/plan.hpp"
#include "footing/scenario.hpp"

namespace footing {
namespace {

Scenario sinusoid() {
  return load_scenario(std::filesystem::path(FOOTING_SOURCE_DIR) / "examples/sinusoid.yaml");
}

void plan_period(benchmark::State& state) {
  const Model model = compile(sinusoid().model);
  RunOptions run;
  run.threads = 1;
  for (auto _ : state) benchmark::DoNotOptimize(plan(model, Range{0.0, 0.4, 1001}, {}, run));
  state.counters["q"] = 1001;
}
BENCHMARK(plan_period)->Unit(benchmark::kMillisecond)->UseRealTime();

void plan_one_q(benchmark::State& state) {
  const Model model = compile(sinusoid().model);
  Workspace ws;
  long i = 0;
  for (auto _ : state)
    benchmark::DoNotOptimize(plan_at(model, ws, 0.0004 * static_cast<double>(i++ % 1000)));
}
BENCHMARK(plan_one_q)->Unit(benchmark::kMicrosecond);

// The legs the planner tries: a 101 × 101 grid over the default limits.
std::array<double, 2> legs(long i) {
  return {0.01 + 0.0099 * static_cast<double>(i % 101),
          0.01 + 0.0099 * static_cast<double>((i / 101) % 101)};
}

void legs_with_leg_lengths(benchmark::State& state) {
  const Model model = compile(sinusoid().model);
  long i = 0;
  for (auto _ : state) benchmark::DoNotOptimize(with_leg_lengths(model, legs(i++)));
}
BENCHMARK(legs_with_leg_lengths);

void legs_set_field_and_compile(benchmark::State& state) {
  ModelSpec spec = sinusoid().model;
  long i = 0;
  for (auto _ : state) {
    const auto l = legs(i++);
    set_field(spec, "robot.leg_lengths[0]", l[0]);
    set_field(spec, "robot.leg_lengths[1]", l[1]);
    benchmark::DoNotOptimize(compile(spec));
  }
}
BENCHMARK(legs_set_field_and_compile);

}  // namespace
}  // namespace footing

BENCHMARK_MAIN();
