// footing map: a grid over q and one scenario parameter of μ*, feasibility and margin.
#include <fmt/format.h>

#include <cmath>

#include "cli.hpp"
#include "footing/figures.hpp"
#include "footing/output.hpp"
#include "footing/paper_figures.hpp"
#include "footing/sweep.hpp"
#include "footing/table_writer.hpp"

namespace footing::cli {
namespace {

std::string extension(const std::string& path) {
  const auto dot = path.rfind('.');
  return dot == std::string::npos ? "" : path.substr(dot);
}

}  // namespace

Action add_map(CLI::App& app) {
  struct Options {
    ScenarioOptions scenario;
    std::string q, vary, out, summary, shard = "1/1";
    int threads = 0;
    bool quiet = false;
  };
  auto o = std::make_shared<Options>();
  CLI::App* cmd = app.add_subcommand("map",
                                     "μ*, feasibility and margin on a grid over q and one "
                                     "parameter (CSV, NumPy .npy, JSON, or an SVG heat "
                                     "map of μ*)");
  o->scenario.add_to(*cmd);
  cmd->add_option("--q", o->q, "FROM:TO:N, m")->required();
  cmd->add_option("--vary", o->vary,
                  "KEY=FROM:TO:M: the scenario key to vary (e.g. robot.leg_lengths, terrain.gap)")
      ->required();
  cmd->add_option("--out", o->out, "Output file: .csv, .npy, .json or .svg")->required();
  cmd->add_option("--summary", o->summary,
                  "Also write per value of the key the worst and mean μ* and the fraction of q "
                  "that holds (.csv)");
  cmd->add_option("--threads", o->threads, "Threads (0: every core)")
      ->check(CLI::NonNegativeNumber);
  cmd->add_option("--shard", o->shard,
                  "K/N: compute only the K-th of N contiguous parts (CSV, .npy and JSON)");
  cmd->add_flag("--quiet", o->quiet, "No progress bar");
  return [o] {
    const std::string ext = extension(o->out);
    if (ext != ".csv" && ext != ".npy" && ext != ".json" && ext != ".svg")
      throw InputError("--out " + o->out, 0, "--out", "must end in .csv, .npy, .json or .svg");
    const auto eq = o->vary.find('=');
    if (eq == std::string::npos)
      throw InputError("--vary " + o->vary, 0, "--vary", "must be KEY=FROM:TO:M");
    const std::string key = o->vary.substr(0, eq);
    const Range qr = parse_option("--q", o->q, parse_range);
    const Range vr = parse_option("--vary", o->vary.substr(eq + 1), parse_range);
    // The map compiles and keeps one model per value before it computes any point.
    if (vr.count > kMaxMapValues)
      throw InputError("--vary " + o->vary, 0, "--vary",
                       fmt::format("M = {} values; at most {} (the map values limit, docs/cli.md)",
                                   vr.count, kMaxMapValues));
    const Shard shard = parse_option("--shard", o->shard, parse_shard);
    if (ext == ".svg" && shard.count != 1)
      throw InputError("--shard " + o->shard, 0, "--shard", "an SVG map cannot be sharded");
    if (!o->summary.empty() && extension(o->summary) != ".csv")
      throw InputError("--summary " + o->summary, 0, "--summary", "must end in .csv");
    if (!o->summary.empty() && shard.count != 1)
      throw InputError("--shard " + o->shard, 0, "--shard",
                       "a summary covers the whole map and cannot be sharded");
    const Scenario sc = o->scenario.load();
    MapSpec spec{
        .q = qr, .key = key, .values = vr, .analysis = analysis_for_map(), .source = "--vary"};
    parse_option("--vary", o->vary, [&](const std::string&) { return map_points(spec); });
    OutputFile file(o->out);
    Progress progress("map", o->quiet);
    RunOptions run;
    run.threads = o->threads;
    run.shard = shard;
    run.progress = [&](long done, long all) { progress(done, all); };
    std::optional<OutputFile> summary_file;
    if (!o->summary.empty()) summary_file.emplace(o->summary);
    // Sums the map up on its way to the output (an empty summary when none is asked for).
    const auto finish = [&](MapSink& sink) {
      MapSummary summary(qr.count, &sink);
      map(sc.model, spec, run, summary);
      if (summary_file) summary_file->write(map_summary_csv(key, summary.rows()));
      file.commit();
      if (summary_file) summary_file->commit();
    };
    if (ext == ".svg") {
      // μ* alone, gathered into the heat map's grid (row: the value, column: q).
      struct Grid final : MapSink {
        HeatMap hm;
        long columns = 0;
        void write(const MapBlock& b, const std::string&) override {
          for (long j = 0; j < b.rows; ++j) {
            const long i = b.first + j;
            hm.v[static_cast<std::size_t>(i / columns)][static_cast<std::size_t>(i % columns)] =
                b.points[static_cast<std::size_t>(j)].mu_star;
          }
        }
      } grid;
      const auto& mu = sc.model.robot.mu_static;
      // With per-foot friction μ* is the factor k on both coefficients: it holds up to k = 1.
      const double level = mu[0] == mu[1] ? mu[0] : 1.0;
      grid.hm = {"μ* over q and " + key,
                 "q (m)",
                 key_axis_label(key),
                 "μ*",
                 {},
                 {},
                 {},
                 level,
                 mu[0] == mu[1] ? fmt::format("μ* = μ = {:g}", level) : "k = 1 (μ* = μ)"};
      grid.columns = qr.count;
      for (long k = 0; k < qr.count; ++k) grid.hm.x.push_back(qr.at(k));
      for (long r = 0; r < vr.count; ++r) grid.hm.y.push_back(vr.at(r));
      grid.hm.v.assign(static_cast<std::size_t>(vr.count),
                       std::vector<double>(static_cast<std::size_t>(qr.count), std::nan("")));
      spec.analysis = analysis_for_mu_star();
      if (!o->summary.empty()) spec.analysis = analysis_for_map();  // feasibility too
      struct Svg final : MapSink {
        Grid& grid;
        OutputFile& file;
        Svg(Grid& g, OutputFile& f) : grid(g), file(f) {}
        void write(const MapBlock& b, const std::string& bytes) override { grid.write(b, bytes); }
        void finish(const RunExtent&) override { file.write(heat_map_svg(grid.hm)); }
      } svg(grid, file);
      finish(svg);
      return kOk;
    }
    const TableFormat format = ext == ".json"  ? TableFormat::json
                               : ext == ".npy" ? TableFormat::npy
                                               : TableFormat::csv;
    MapWriter writer(format, key, [&](const std::string& text) { file.write(text); });
    finish(writer);
    return kOk;
  };
}

}  // namespace footing::cli
