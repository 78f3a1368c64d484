// Runs the rest pose, the full analysis, a map point's analysis or the full analysis written as a
// CSV row of every column (csv) on `rounds` passes over STEPS (257 unless given) values of q: the
// workload whose instructions bench/instructions.sh counts under callgrind. Instruction counts do
// not drift with the machine's speed, as times do. With
// --calls it also prints how often a pose asks the terrain for a jet, a clearance in closed form
// and its pieces (the terrain wrapped in a counter, so not for callgrind's counts).
//   count_poses EXAMPLE.yaml Q_FROM Q_TO ROUNDS rest|full|map|csv [STEPS] [--calls]
#include <atomic>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <string_view>

#include "footing/analysis.hpp"
#include "footing/output.hpp"
#include "footing/scenario.hpp"
#include "footing/sweep.hpp"

namespace {

// A terrain that counts the calls the library makes on the one it wraps (the wrapped terrain's
// own calls inside, such as an analytic piece list's heights at its ends, are not seen).
class CountingTerrain : public footing::Terrain {
 public:
  explicit CountingTerrain(std::shared_ptr<const footing::Terrain> t) : t_(std::move(t)) {}
  footing::TerrainKind kind() const override { return t_->kind(); }
  double x_min() const override { return t_->x_min(); }
  double x_max() const override { return t_->x_max(); }
  void pieces(double x_lo, double x_hi, std::vector<footing::Piece>& out) const override {
    ++piece_lists;
    t_->pieces(x_lo, x_hi, out);
  }
  footing::Jet smooth_jet(double x) const override { return ++jets, t_->smooth_jet(x); }
  footing::Jet smooth_jet2(double x) const override { return ++jets2, t_->smooth_jet2(x); }
  double sample_step() const override { return t_->sample_step(); }
  footing::JetBounds smooth_bounds() const override { return t_->smooth_bounds(); }
  std::optional<double> least_above_graph(double y0, double m, double x0, double lo,
                                          double hi) const override {
    ++clearances;
    return t_->least_above_graph(y0, m, x0, lo, hi);
  }
  const footing::TerrainSpec& spec() const override { return t_->spec(); }
  // One thread runs the poses; atomic because the terrain is const and shared by contract.
  mutable std::atomic<long> jets{0}, jets2{0}, clearances{0}, piece_lists{0};

 private:
  std::shared_ptr<const footing::Terrain> t_;
};

}  // namespace

int main(int argc, char** argv) {
  const bool calls = argc > 1 && std::string_view(argv[argc - 1]) == "--calls";
  if (calls) --argc;
  if (argc != 6 && argc != 7) {
    std::fprintf(
        stderr,
        "usage: count_poses EXAMPLE.yaml Q_FROM Q_TO ROUNDS rest|full|map|csv [STEPS] [--calls]\n");
    return 2;
  }
  footing::Model model = footing::compile(
      footing::load_scenario(std::string(FOOTING_SOURCE_DIR) + "/examples/" + argv[1]).model);
  std::shared_ptr<const CountingTerrain> counter;
  if (calls) model.terrain = counter = std::make_shared<const CountingTerrain>(model.terrain);
  const double from = std::atof(argv[2]), to = std::atof(argv[3]);
  const int rounds = std::atoi(argv[4]);
  const std::string_view stage = argv[5];
  if (stage != "rest" && stage != "full" && stage != "map" && stage != "csv") {
    std::fprintf(stderr, "count_poses: the stage must be rest, full, map or csv, not %s\n",
                 argv[5]);
    return 2;
  }
  const bool rest = stage == "rest";
  const footing::AnalysisOptions needs =
      stage == "map" ? footing::analysis_for_map() : footing::AnalysisOptions{};
  const int steps = argc == 7 ? std::atoi(argv[6]) : 257;  // as analysis_bench
  if (steps < 2) {
    std::fprintf(stderr, "count_poses: STEPS must be at least 2, not %s\n", argv[6]);
    return 2;
  }
  // csv: each analysis as a one-row block of every column, appended as CSV as a sweep's thread
  // does (the text cleared each row, so it keeps its capacity).
  const footing::SweepLayout layout = footing::sweep_layout({});
  footing::SweepBlock row{.first = 0,
                          .rows = 1,
                          .layout = &layout,
                          .numbers = std::vector<double>(static_cast<std::size_t>(layout.numbers)),
                          .codes = std::vector<std::int8_t>(static_cast<std::size_t>(layout.codes)),
                          .analyses = {}};
  std::string text;
  footing::Workspace ws;
  double sum = 0;
  for (int r = 0; r < rounds; ++r)
    for (int i = 0; i < steps; ++i) {
      const double q = from + (to - from) * i / (steps - 1);
      if (rest) {
        sum += footing::rest_pose(model, ws, q).pitch;
        continue;
      }
      const footing::Analysis a = footing::analyze(model, ws, q, needs);
      sum += a.pose.pitch;
      if (stage != "csv") continue;
      footing::fill_sweep_row(a, layout, row.numbers.data(), row.codes.data());
      text.clear();
      footing::append_csv_rows(row, text);
      sum += static_cast<double>(text.size());
    }
  std::printf("%.17g\n", sum);
  if (counter) {
    const double poses = static_cast<double>(rounds) * steps;
    const auto per_pose = [&](const std::atomic<long>& n) {
      return static_cast<double>(n.load()) / poses;
    };
    std::printf(
        "a pose asks the terrain for %.2f jets, %.2f jets without h‴, %.2f clearances and %.2f "
        "piece lists\n",
        per_pose(counter->jets), per_pose(counter->jets2), per_pose(counter->clearances),
        per_pose(counter->piece_lists));
  }
  return 0;
}
