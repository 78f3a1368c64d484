// A stand report's own scenario: found from the file and overrides the report records, rebuilt,
// and held to the report, so that `footing plot` draws μ* itself without being told it again.
#include <fmt/format.h>

#include <system_error>

#include "footing/error.hpp"
#include "footing/paper_figures.hpp"
#include "footing/scenario.hpp"

namespace footing {
namespace {

namespace fs = std::filesystem;

// The same place however it is written: two names of one file are tried once.
fs::path place(const fs::path& p) {
  std::error_code e;
  const fs::path a = fs::absolute(p, e);
  return (e ? p : a).lexically_normal();
}

// The recorded file: where stand found it, which holds wherever plot runs; else the name stand
// was given from the current directory, where stand most likely ran; else that name's last part
// beside the report, which may have moved with its scenario.
fs::path find(const StandFigureData& report, const fs::path& report_file) {
  const std::string given = report.scenario.value_or("");
  struct Candidate {
    fs::path path;
    std::string where;
  };
  std::vector<Candidate> tried;
  const auto add = [&](const fs::path& p, const std::string& where) {
    for (const Candidate& c : tried)
      if (place(c.path) == place(p)) return;
    tried.push_back({p, where});
  };
  if (report.scenario_path && !report.scenario_path->empty())
    add(*report.scenario_path, fmt::format("at {}", report.scenario_path->string()));
  if (!given.empty()) {
    const fs::path p(given);
    add(p, p.is_absolute() ? fmt::format("at {}", given) : "from the current directory");
    if (p.has_filename()) {
      const fs::path beside = report_file.parent_path() / p.filename();
      add(beside, fmt::format("beside the report (as {})", beside.string()));
    }
  }
  const std::string name = given.empty() ? report.scenario_path.value_or("").string() : given;
  if (tried.empty())
    throw InputError(report_file.string(), 0, "scenario", "is empty: it names no scenario file");
  std::error_code e;
  for (const Candidate& c : tried)
    if (fs::is_regular_file(c.path, e)) return c.path;
  for (const Candidate& c : tried)
    if (fs::exists(c.path, e))
      throw InputError(report_file.string(), 0, "scenario",
                       fs::is_directory(c.path, e)
                           ? fmt::format("{} is a directory, not a file", c.path.string())
                           : fmt::format("{} is not a regular file", c.path.string()));
  std::string places;
  for (std::size_t i = 0; i < tried.size(); ++i)
    places += (i == 0 ? "" : i + 1 == tried.size() ? " nor " : ", ") + tried[i].where;
  throw InputError(
      report_file.string(), 0, "scenario",
      fmt::format("{} is {}{}", name, tried.size() > 1 ? "found neither " : "not found ", places));
}

// "FILE with the report's 2 --set and 1 --set given": what the scenario was rebuilt from.
std::string rebuilt_from(const std::string& file, std::size_t recorded, std::size_t more) {
  const std::string report = fmt::format("the report's {} --set", recorded),
                    given = fmt::format("{} --set given", more);
  return recorded > 0 && more > 0 ? fmt::format("{} with {} and {}", file, report, given)
         : recorded > 0           ? fmt::format("{} with {}", file, report)
         : more > 0               ? fmt::format("{} with {}", file, given)
                                  : file;
}

}  // namespace

std::optional<StandScenario> recorded_stand_scenario(const StandFigureData& report,
                                                     const fs::path& report_file,
                                                     const std::vector<std::string>& more_sets) {
  if (!report.scenario && !report.scenario_path && !report.builtin_default) return std::nullopt;
  const std::optional<fs::path> file =
      report.builtin_default ? std::nullopt : std::optional(find(report, report_file));
  const std::string name =
      rebuilt_from(file ? file->string() : "built-in default", report.set.size(), more_sets.size());
  std::vector<std::string> sets = report.set;
  sets.insert(sets.end(), more_sets.begin(), more_sets.end());
  // Every reason it cannot be the report's scenario, said as the report's.
  const auto refuse = [&](const std::string& why) {
    return InputError(report_file.string(), 0, "scenario", why);
  };
  try {
    Model model = compile(load_scenario(file, sets).model);
    StandCurve curve = stand_curve(report, model, name);
    return StandScenario{std::move(model), std::move(curve)};
  } catch (const InputError& e) {
    throw refuse(e.what());
  } catch (const SpecError& e) {
    throw refuse(fmt::format("{}: {}", name, e.what()));
  }
}

}  // namespace footing
