// footing map: a grid over q and one scenario parameter of μ*, feasibility and margin.
#include <fmt/format.h>

#include <cmath>

#include "cli.hpp"
#include "footing/figures.hpp"
#include "footing/output.hpp"
#include "footing/sweep.hpp"

namespace footing::cli {
namespace {

struct PoseContext : ItemContext {
  Workspace ws;
};

std::string extension(const std::string& path) {
  const auto dot = path.rfind('.');
  return dot == std::string::npos ? "" : path.substr(dot);
}

}  // namespace

Action add_map(CLI::App& app) {
  struct Options {
    ScenarioOptions scenario;
    std::string q, vary, out, shard = "1/1";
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
    const Shard shard = parse_option("--shard", o->shard, parse_shard);
    if (ext == ".svg" && shard.count != 1)
      throw InputError("--shard " + o->shard, 0, "--shard", "an SVG map cannot be sharded");
    // One compiled model per value of the parameter (each validated like a --set).
    std::vector<Model> models;
    for (long r = 0; r < vr.count; ++r) {
      ScenarioOptions so = o->scenario;
      so.sets.push_back(fmt::format("{}={}", key, vr.at(r)));
      models.push_back(compile(so.load().model));
    }
    const long total = qr.count * vr.count;
    OutputFile file(o->out);
    Progress progress("map", o->quiet);
    RunOptions run;
    run.threads = o->threads;
    run.progress = [&](long done, long all) { progress(done, all); };
    const auto make = [] { return std::make_unique<PoseContext>(); };
    if (ext == ".svg") {
      const AnalysisOptions mu_star_only = analysis_for_mu_star();
      HeatMap hm{"μ* over q and " + key, "q (m)", key, "μ*", {}, {}, {}};
      for (long k = 0; k < qr.count; ++k) hm.x.push_back(qr.at(k));
      for (long r = 0; r < vr.count; ++r) hm.y.push_back(vr.at(r));
      hm.v.assign(vr.count, std::vector<double>(qr.count, std::nan("")));
      run_ordered(
          0, total, run, make,
          [&](long i, ItemContext& ctx, std::string&) {
            const long r = i / qr.count, k = i % qr.count;
            const Analysis a =
                analyze(models[r], static_cast<PoseContext&>(ctx).ws, qr.at(k), mu_star_only);
            if (a.statics && a.statics->mu_star_factor) hm.v[r][k] = *a.statics->mu_star_factor;
          },
          [](const std::string&) {});
      file.write(heat_map_svg(hm));
      file.commit();
      return kOk;
    }
    const bool json = ext == ".json";
    const AnalysisOptions needs = analysis_for_map();
    // Shard 1 carries the header (the .npy header counts the whole grid) or the opening bracket.
    if (shard.index == 1)
      file.write(json ? "[\n" : ext == ".npy" ? map_npy_header(key, total) : map_csv_header(key));
    run_ordered(
        shard.begin(total), shard.end(total), run, make,
        [&](long i, ItemContext& ctx, std::string& text) {
          const long r = i / qr.count, k = i % qr.count;
          const MapPoint p = map_point(
              vr.at(r), analyze(models[r], static_cast<PoseContext&>(ctx).ws, qr.at(k), needs));
          if (json) {
            if (i > 0) text += ",\n";
            text += to_json(p).dump();
          } else if (ext == ".npy") {
            append_map_npy_record(p, text);
          } else {
            append_map_csv_row(p, text);
          }
        },
        [&](const std::string& text) { file.write(text); });
    if (json && shard.index == shard.count) file.write("\n]\n");
    file.commit();
    return kOk;
  };
}

}  // namespace footing::cli
