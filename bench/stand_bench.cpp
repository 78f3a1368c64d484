// ms per `stand` over one period of the sinusoid (examples/sinusoid.yaml, q in [0, 0.4]): at its
// own μ (one interval) and at μ = 0.2 (five), with the default 401 seeds and with 101.
#include <benchmark/benchmark.h>

#include "footing/scenario.hpp"
#include "footing/stand.hpp"

namespace {

void stand_sinusoid(benchmark::State& state, double mu) {
  std::vector<std::string> sets;
  if (mu > 0) sets = {"robot.friction.kinetic=0", "robot.friction.static=" + std::to_string(mu)};
  const footing::Model model = footing::compile(
      footing::load_scenario(std::string(FOOTING_SOURCE_DIR) + "/examples/sinusoid.yaml", sets)
          .model);
  footing::Workspace ws;
  long analyses = 0;
  for (auto _ : state) {
    const footing::Stand st = footing::stand(model, ws, 0.0, 0.4, state.range(0));
    analyses = st.analyses;
    benchmark::DoNotOptimize(st);
  }
  state.counters["analyses"] = static_cast<double>(analyses);
}

BENCHMARK_CAPTURE(stand_sinusoid, own_mu, 0.0)->Arg(401)->Arg(101)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(stand_sinusoid, mu_0_2, 0.2)->Arg(401)->Arg(101)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
