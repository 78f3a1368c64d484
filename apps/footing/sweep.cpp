// footing sweep: one row per q, streamed in order from all cores, to CSV or JSON.
#include <fmt/format.h>

#include "cli.hpp"
#include "footing/output.hpp"
#include "footing/sweep.hpp"

namespace footing::cli {
namespace {

struct PoseContext : ItemContext {
  Workspace ws;
};

bool ends_with(const std::string& s, const std::string& suffix) {
  return s.size() >= suffix.size() && s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

}  // namespace

Action add_sweep(CLI::App& app) {
  struct Options {
    ScenarioOptions scenario;
    std::string q, out, shard = "1/1", columns;
    int threads = 0;
    bool quiet = false;
  };
  auto o = std::make_shared<Options>();
  CLI::App* cmd = app.add_subcommand("sweep", "The full analysis at every q of a range, one row each (CSV or JSON)");
  o->scenario.add_to(*cmd);
  cmd->add_option("--q", o->q, "FROM:TO:COUNT, m (COUNT values, both ends included)")->required();
  cmd->add_option("--out", o->out, "Output file: .csv or .json")->required();
  cmd->add_option("--threads", o->threads, "Threads (0: every core)")->check(CLI::NonNegativeNumber);
  cmd->add_option("--shard", o->shard, "K/N: compute only the K-th of N contiguous parts (outputs concatenate)");
  cmd->add_option("--columns", o->columns,
                  "CSV only: the columns to write, comma-separated, in that order (default: all; "
                  "see docs/cli.md)");
  cmd->add_flag("--quiet", o->quiet, "No progress bar");
  return [o] {
    const bool json = ends_with(o->out, ".json");
    if (!json && !ends_with(o->out, ".csv")) throw InputError("--out " + o->out, 0, "--out", "must end in .csv or .json");
    const Range range = parse_option("--q", o->q, parse_range);
    const Shard shard = parse_option("--shard", o->shard, parse_shard);
    if (json && !o->columns.empty()) throw InputError("--columns " + o->columns, 0, "--columns", "applies to CSV output only");
    const CsvColumns columns = o->columns.empty() ? CsvColumns{} : parse_option("--columns", o->columns, parse_csv_columns);
    const Scenario sc = o->scenario.load();
    const Model model = compile(sc.model);
    OutputFile file(o->out);
    const long begin = shard.begin(range.count), end = shard.end(range.count);
    // Shard 1 carries the header (CSV) or the opening bracket (JSON), shard N the closing one.
    if (shard.index == 1) file.write(json ? "[\n" : csv_header(columns));
    Progress progress("sweep", o->quiet);
    RunOptions run;
    run.threads = o->threads;
    run.progress = [&](long done, long total) { progress(done, total); };
    run_ordered(
        begin, end, run, [] { return std::make_unique<PoseContext>(); },
        [&](long i, ItemContext& ctx, std::string& text) {
          const Analysis a = analyze(model, static_cast<PoseContext&>(ctx).ws, range.at(i));
          if (json) {
            if (i > 0) text += ",\n";
            text += to_json(model, a).dump();
          } else {
            append_csv_row(model, a, text, columns);
          }
        },
        [&](const std::string& text) { file.write(text); });
    if (json && shard.index == shard.count) file.write("\n]\n");
    file.commit();
    return kOk;
  };
}

}  // namespace footing::cli
