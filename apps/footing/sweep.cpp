// footing sweep: one row per q, streamed in order from all cores, to CSV, NumPy's .npy or JSON.
#include "footing/sweep.hpp"

#include <fmt/format.h>

#include <algorithm>

#include "cli.hpp"
#include "footing/output.hpp"
#include "footing/table_writer.hpp"

namespace footing::cli {

Action add_sweep(CLI::App& app) {
  struct Options {
    ScenarioOptions scenario;
    std::string q, out, shard = "1/1", columns;
    int threads = 0;
    bool quiet = false;
  };
  auto o = std::make_shared<Options>();
  CLI::App* cmd = app.add_subcommand(
      "sweep", "The full analysis at every q of a range, one row each (CSV, NumPy .npy or JSON)");
  o->scenario.add_to(*cmd);
  cmd->add_option("--q", o->q, "FROM:TO:COUNT, m (COUNT values, both ends included)")->required();
  cmd->add_option("--out", o->out, "Output file: .csv, .npy (NumPy structured array) or .json")
      ->required();
  cmd->add_option("--threads", o->threads, "Threads (0: every core)")
      ->check(CLI::NonNegativeNumber);
  cmd->add_option("--shard", o->shard,
                  "K/N: compute only the K-th of N contiguous parts (outputs concatenate)");
  cmd->add_option(
      "--columns", o->columns,
      "CSV and .npy: the columns to write, comma-separated, in that order (default: all; "
      "see docs/cli.md)");
  cmd->add_flag("--quiet", o->quiet, "No progress bar");
  return [o] {
    const TableFormat format =
        o->out.ends_with(".json")  ? TableFormat::json
        : o->out.ends_with(".npy") ? TableFormat::npy
        : o->out.ends_with(".csv")
            ? TableFormat::csv
            : throw InputError("--out " + o->out, 0, "--out", "must end in .csv, .npy or .json");
    const Range range = parse_option("--q", o->q, parse_range);
    const Shard shard = parse_option("--shard", o->shard, parse_shard);
    if (format == TableFormat::json && !o->columns.empty())
      throw InputError("--columns " + o->columns, 0, "--columns",
                       "applies to CSV and .npy output only");
    const SweepColumns columns = o->columns.empty()
                                     ? SweepColumns{}
                                     : parse_option("--columns", o->columns, parse_sweep_columns);
    // A .npy record's fields need distinct names (numpy.load refuses a repeated one).
    for (std::size_t k = 0; format == TableFormat::npy && k < columns.index.size(); ++k)
      if (std::count(columns.index.begin(), columns.index.begin() + static_cast<std::ptrdiff_t>(k),
                     columns.index[k]) > 0)
        throw InputError("--columns " + o->columns, 0, "--columns",
                         "names a column twice; a .npy file's fields must differ");
    const Scenario sc = o->scenario.load();
    const Model model = compile(sc.model);
    OutputFile file(o->out);
    Progress progress("sweep", o->quiet);
    RunOptions run;
    run.threads = o->threads;
    run.shard = shard;
    run.progress = [&](long done, long total) { progress(done, total); };
    // JSON holds the whole analysis; CSV and .npy only what their columns read.
    SweepWriter writer(format, model, columns, [&](const std::string& text) { file.write(text); });
    SweepSpec spec;
    spec.q = range;
    spec.columns = columns;
    spec.keep_analyses = format == TableFormat::json;
    sweep(model, spec, run, writer);
    file.commit();
    return kOk;
  };
}

}  // namespace footing::cli
