// Simulated seconds per wall-clock second: 10 s of sliding on the sinusoid, with its events.
#include <benchmark/benchmark.h>

#include "footing/dynamics.hpp"
#include "footing/scenario.hpp"

namespace {

void sliding_on_sinusoid(benchmark::State& state, double mu_k) {
  footing::Scenario sc =
      footing::load_scenario(std::string(FOOTING_SOURCE_DIR) + "/examples/dynamics_sinusoid.yaml");
  sc.model.robot.mu_static = {mu_k * 1.25, mu_k * 1.25};
  sc.model.robot.mu_kinetic = {mu_k, mu_k};
  const footing::Model model = footing::compile(sc.model);
  constexpr double kSimulated = 10.0;
  std::size_t events = 0;
  for (auto _ : state) {
    const footing::Simulation sim =
        footing::simulate(model, sc.q, 0.0, kSimulated, 0.01, sc.dynamics);
    events = sim.events.size();
    benchmark::DoNotOptimize(sim);
  }
  state.counters["simulated_s_per_s"] = benchmark::Counter(
      kSimulated * static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
  state.counters["events"] = static_cast<double>(events);
}

}  // namespace

BENCHMARK_CAPTURE(sliding_on_sinusoid, frictionless, 0.0)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(sliding_on_sinusoid, mu_k_0_01, 0.01)->Unit(benchmark::kMillisecond);

BENCHMARK_MAIN();
