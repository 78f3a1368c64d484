// footing report: the HTML report of the given scenarios, or of the built-in seed cases.
#include "footing/report.hpp"

#include <fmt/format.h>

#include <filesystem>

#include "cli.hpp"

namespace footing::cli {

Action add_report(CLI::App& app) {
  struct Options {
    std::vector<std::string> files;
    std::vector<std::string> sets;
    std::string out = "footing-report";
    bool quiet = false;
  };
  auto o = std::make_shared<Options>();
  CLI::App* cmd = app.add_subcommand(
      "report", "The HTML report of the scenarios (none: the built-in seed cases)");
  cmd->add_option("scenarios", o->files, "Scenario files (YAML)");
  cmd->add_option("--set", o->sets, "Override a key in every scenario: KEY=VALUE (repeatable)");
  cmd->add_option("--out", o->out, "Output folder (index.html is written there)");
  cmd->add_flag("--quiet", o->quiet, "No progress bar, no closing line");
  return [o] {
    std::vector<ReportCase> cases;
    if (o->files.empty()) {
      cases = builtin_report_cases();
      if (!o->sets.empty())
        for (std::size_t i = 0; i < cases.size(); ++i)
          cases[i].scenario = load_scenario_text(builtin_scenarios()[i].text,
                                                 cases[i].scenario.source, {}, o->sets);
    }
    for (const std::string& f : o->files)
      cases.push_back({std::filesystem::path(f).stem().string(),
                       load_scenario(std::filesystem::path(f), o->sets)});
    for (const ReportCase& c : cases)
      if (const auto why = too_long_a_simulation(c.scenario.t_end, c.scenario.dynamics.max_step))
        throw InputError(c.scenario.source, 0, "dynamics.t_end", *why);
    std::error_code ec;
    std::filesystem::create_directories(o->out, ec);
    if (ec) throw UsageError("--out", o->out, "cannot create the folder: " + ec.message());
    const std::string path = (std::filesystem::path(o->out) / "index.html").string();
    OutputFile file(path);
    Progress progress("report", o->quiet);
    file.write(report_html(cases, [&](long d, long t) { progress(d, t); }));
    file.commit();
    if (!o->quiet) fmt::print("footing: report of {} case(s) written to {}\n", cases.size(), path);
    return kOk;
  };
}

}  // namespace footing::cli
