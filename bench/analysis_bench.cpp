// ns per rest pose, per full analysis (rest pose + derivatives + statics: μ*, λ and support
// intervals, leg loads, tilt) and per map point (what `footing map` computes: no derivatives, leg
// loads or tilt; the pose, statics, μ* and support interval) on each built-in terrain, the full
// analysis less each optional part, and sweep throughput against the thread count.
#include <benchmark/benchmark.h>

#include <thread>
#include <vector>

#include "footing/analysis.hpp"
#include "footing/output.hpp"
#include "footing/scenario.hpp"
#include "footing/sweep.hpp"

namespace {

footing::Model model_of(const char* example) {
  return footing::compile(
      footing::load_scenario(std::string(FOOTING_SOURCE_DIR) + "/examples/" + example).model);
}

// Runs `stage(model, ws, q)` once per iteration, q stepping over [q_from, q_to] in `steps` values
// (257: poses far enough apart that each is solved as if alone).
template <class Stage>
void over_q(benchmark::State& state, const char* example, double q_from, double q_to, Stage stage,
            int steps = 257) {
  const footing::Model model = model_of(example);
  footing::Workspace ws;
  int i = 0;
  for (auto _ : state) {
    const double q = q_from + (q_to - q_from) * (i % steps) / (steps - 1);
    benchmark::DoNotOptimize(stage(model, ws, q));
    ++i;
  }
}

void rest_pose(benchmark::State& state, const char* example, double q_from, double q_to) {
  over_q(state, example, q_from, q_to,
         [](const auto& m, auto& ws, double q) { return footing::rest_pose(m, ws, q); });
}

void full_analysis(benchmark::State& state, const char* example, double q_from, double q_to) {
  over_q(state, example, q_from, q_to,
         [](const auto& m, auto& ws, double q) { return footing::analyze(m, ws, q); });
}

// The full analysis along a fine sweep, 100 001 q a period as the Python comparison's: the
// tangency searches there are shown clear for the next poses (docs/terrain-and-pose.md).
void full_analysis_fine(benchmark::State& state, const char* example, double q_from, double q_to) {
  over_q(
      state, example, q_from, q_to,
      [](const auto& m, auto& ws, double q) { return footing::analyze(m, ws, q); }, 100001);
}

void map_analysis(benchmark::State& state, const char* example, double q_from, double q_to) {
  const footing::AnalysisOptions needs = footing::analysis_for_map();
  over_q(state, example, q_from, q_to,
         [&](const auto& m, auto& ws, double q) { return footing::analyze(m, ws, q, needs); });
}

// The full analysis less one of its optional parts: its time less full_analysis's is what that
// part costs a pose.
enum class Part { derivatives, leg_loads, critical_tilt };
template <Part part>
void full_analysis_less(benchmark::State& state, const char* example, double q_from, double q_to) {
  footing::AnalysisOptions needs;
  if constexpr (part == Part::derivatives) needs.derivatives = false;
  if constexpr (part == Part::leg_loads) needs.statics.parts.leg_loads = false;
  if constexpr (part == Part::critical_tilt) needs.statics.parts.critical_tilt = false;
  over_q(state, example, q_from, q_to,
         [&](const auto& m, auto& ws, double q) { return footing::analyze(m, ws, q, needs); });
}
void full_analysis_less_derivatives(benchmark::State& s, const char* e, double a, double b) {
  full_analysis_less<Part::derivatives>(s, e, a, b);
}
void full_analysis_less_leg_loads(benchmark::State& s, const char* e, double a, double b) {
  full_analysis_less<Part::leg_loads>(s, e, a, b);
}
void full_analysis_less_critical_tilt(benchmark::State& s, const char* e, double a, double b) {
  full_analysis_less<Part::critical_tilt>(s, e, a, b);
}

struct Context : footing::ItemContext {
  footing::Workspace ws;
};

// A 20 000-pose sweep through the ordered runner, each pose analysed as a full CSV sweep's (every
// column's parts), its pitch written as text; items per second.
void sweep_threads(benchmark::State& state) {
  const footing::Model model = model_of("zigzag_ridge.yaml");
  const footing::Range range{0.0, 0.25, 20000};
  const footing::AnalysisOptions every_column = footing::analysis_for_columns({});
  footing::RunOptions opt;
  opt.threads = static_cast<int>(state.range(0));
  std::size_t bytes = 0;
  for (auto _ : state) {
    footing::run_ordered(
        0, range.count, opt, [] { return std::make_unique<Context>(); },
        [&](long i, footing::ItemContext& ctx, std::string& out) {
          const auto a =
              footing::analyze(model, static_cast<Context&>(ctx).ws, range.at(i), every_column);
          out += std::to_string(a.pose.pitch);
          out += '\n';
        },
        [&](const std::string& text) { bytes += text.size(); });
  }
  benchmark::DoNotOptimize(bytes);
  state.SetItemsProcessed(state.iterations() * range.count);
}

// The machine's own ceiling for the runner: the same 20 000 analyses dealt round-robin (so that
// cheap and dear stretches of q are shared evenly) to plain threads that share nothing and write
// nothing.
void independent_threads(benchmark::State& state) {
  const footing::Model model = model_of("zigzag_ridge.yaml");
  const footing::Range range{0.0, 0.25, 20000};
  const int threads = static_cast<int>(state.range(0));
  for (auto _ : state) {
    std::vector<std::thread> pool;
    std::vector<double> sums(static_cast<std::size_t>(threads));
    for (int t = 0; t < threads; ++t)
      pool.emplace_back([&, t] {
        footing::Workspace ws;
        double sum = 0;
        for (long i = t; i < range.count; i += threads)
          sum += footing::analyze(model, ws, range.at(i)).pose.pitch;
        sums[static_cast<std::size_t>(t)] = sum;
      });
    for (auto& th : pool) th.join();
    benchmark::DoNotOptimize(sums.data());
  }
  state.SetItemsProcessed(state.iterations() * range.count);
}

}  // namespace

// Each stage on each built-in terrain: the example scenario and one period of q.
#define FOOTING_ON_EVERY_TERRAIN(stage)                                   \
  BENCHMARK_CAPTURE(stage, slope, "slope_unequal_legs.yaml", -0.2, 0.2);  \
  BENCHMARK_CAPTURE(stage, zigzag, "zigzag_ridge.yaml", 0.0, 0.25);       \
  BENCHMARK_CAPTURE(stage, cylinders, "cylinders_case1.yaml", 0.0, 0.15); \
  BENCHMARK_CAPTURE(stage, step, "step.yaml", -0.2, 0.3);                 \
  BENCHMARK_CAPTURE(stage, sinusoid, "sinusoid.yaml", 0.0, 0.4);          \
  BENCHMARK_CAPTURE(stage, zigzag_fourier, "zigzag_fourier.yaml", 0.0, 0.25)
FOOTING_ON_EVERY_TERRAIN(rest_pose);
FOOTING_ON_EVERY_TERRAIN(full_analysis);
FOOTING_ON_EVERY_TERRAIN(map_analysis);
// What the parts the targets' "full analysis" leaves out cost, on the slope (where the statics
// stage is most of the time) and the sinusoid.
#define FOOTING_ON_SLOPE_AND_SINUSOID(stage)                             \
  BENCHMARK_CAPTURE(stage, slope, "slope_unequal_legs.yaml", -0.2, 0.2); \
  BENCHMARK_CAPTURE(stage, sinusoid, "sinusoid.yaml", 0.0, 0.4)
FOOTING_ON_SLOPE_AND_SINUSOID(full_analysis_less_derivatives);
FOOTING_ON_SLOPE_AND_SINUSOID(full_analysis_less_leg_loads);
FOOTING_ON_SLOPE_AND_SINUSOID(full_analysis_less_critical_tilt);
BENCHMARK_CAPTURE(full_analysis_fine, sinusoid, "sinusoid.yaml", 0.0, 0.4);
BENCHMARK_CAPTURE(full_analysis_fine, zigzag_fourier, "zigzag_fourier.yaml", 0.0, 0.25);
BENCHMARK(sweep_threads)->Arg(1)->Arg(2)->UseRealTime()->Unit(benchmark::kMillisecond);
BENCHMARK(independent_threads)->Arg(1)->Arg(2)->UseRealTime()->Unit(benchmark::kMillisecond);

BENCHMARK_MAIN();
