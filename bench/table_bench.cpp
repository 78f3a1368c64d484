// ns per row of a sweep's block written as CSV and as .npy records, every column: the rows of one
// period of the sinusoid and of the slope with unequal legs (257 poses), as `footing sweep`'s
// threads encode them.
#include <benchmark/benchmark.h>

#include <string>

#include "footing/analysis.hpp"
#include "footing/output.hpp"
#include "footing/scenario.hpp"
#include "footing/sweep.hpp"

namespace {

// 257 rows of every column over [q_from, q_to].
struct Rows {
  footing::SweepLayout layout = footing::sweep_layout({});
  footing::SweepBlock block;
  Rows(const char* example, double q_from, double q_to) {
    const footing::Model model = footing::compile(
        footing::load_scenario(std::string(FOOTING_SOURCE_DIR) + "/examples/" + example).model);
    constexpr long kRows = 257;
    block.rows = kRows;
    block.layout = &layout;
    block.numbers.resize(static_cast<std::size_t>(kRows * layout.numbers));
    block.codes.resize(static_cast<std::size_t>(kRows * layout.codes));
    footing::Workspace ws;
    for (long r = 0; r < kRows; ++r)
      footing::fill_sweep_row(
          footing::analyze(model, ws,
                           q_from + (q_to - q_from) * static_cast<double>(r) / (kRows - 1)),
          layout, &block.numbers[static_cast<std::size_t>(r * layout.numbers)],
          &block.codes[static_cast<std::size_t>(r * layout.codes)]);
  }
};

template <void (*append)(const footing::SweepBlock&, std::string&)>
void rows(benchmark::State& state, const char* example, double q_from, double q_to) {
  const Rows r(example, q_from, q_to);
  std::string out;
  for (auto _ : state) {
    out.clear();
    append(r.block, out);
    benchmark::DoNotOptimize(out.data());
  }
  state.SetItemsProcessed(state.iterations() * r.block.rows);
  // Time per row: the benchmark's time over the block's rows.
  state.counters["ns_per_row"] =
      benchmark::Counter(static_cast<double>(state.iterations() * r.block.rows),
                         benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
  state.counters["bytes_per_row"] =
      static_cast<double>(out.size()) / static_cast<double>(r.block.rows);
}

void csv_row(benchmark::State& s, const char* e, double a, double b) {
  rows<footing::append_csv_rows>(s, e, a, b);
}
void npy_record(benchmark::State& s, const char* e, double a, double b) {
  rows<footing::append_npy_records>(s, e, a, b);
}

}  // namespace

BENCHMARK_CAPTURE(csv_row, sinusoid, "sinusoid.yaml", 0.0, 0.4);
BENCHMARK_CAPTURE(csv_row, slope, "slope_unequal_legs.yaml", -0.2, 0.2);
BENCHMARK_CAPTURE(npy_record, sinusoid, "sinusoid.yaml", 0.0, 0.4);
BENCHMARK_CAPTURE(npy_record, slope, "slope_unequal_legs.yaml", -0.2, 0.2);

BENCHMARK_MAIN();
