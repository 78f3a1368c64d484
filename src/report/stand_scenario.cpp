// A stand report's own scenario: found from the file and overrides the report records, rebuilt,
// and held to the report, so that `footing plot` draws μ* itself without being told it again.
#include <fmt/format.h>

#include <system_error>

#include "footing/error.hpp"
#include "footing/paper_figures.hpp"
#include "footing/scenario.hpp"

namespace footing {
namespace {

// What `footing stand` records for a run without a scenario file (Scenario::source).
constexpr const char* kBuiltinDefault = "built-in default";

bool is_file(const std::filesystem::path& p) {
  std::error_code e;
  return std::filesystem::is_regular_file(p, e);
}

// The recorded file as the report names it: a relative name is read from the current directory
// where stand most likely ran, else from beside the report, which may have moved with it.
std::filesystem::path find(const std::string& recorded, const std::filesystem::path& report_file) {
  const std::filesystem::path p(recorded), beside = report_file.parent_path() / p;
  if (is_file(p) || p.is_absolute()) return p;
  if (is_file(beside)) return beside;
  throw InputError(report_file.string(), 0, "scenario",
                   beside == p ? fmt::format("{} is not found from the current directory", recorded)
                               : fmt::format("{} is found neither from the current directory nor "
                                             "beside the report (as {})",
                                             recorded, beside.string()));
}

}  // namespace

std::optional<Model> recorded_stand_model(const StandFigureData& report,
                                          const std::filesystem::path& report_file) {
  if (!report.scenario) return std::nullopt;
  const bool builtin = *report.scenario == kBuiltinDefault;
  const std::optional<std::filesystem::path> file =
      builtin ? std::nullopt : std::optional(find(*report.scenario, report_file));
  const std::string name =
      (builtin ? std::string(kBuiltinDefault) : file->string()) +
      (report.set.empty() ? "" : fmt::format(" with the report's {} --set", report.set.size()));
  // Every reason it cannot be the report's scenario, said as the report's.
  const auto refuse = [&](const std::string& why) {
    return InputError(report_file.string(), 0, "scenario", why);
  };
  try {
    Model model = compile(load_scenario(file, report.set).model);
    check_stand_scenario(report, model, name);
    return model;
  } catch (const InputError& e) {
    throw refuse(e.what());
  } catch (const SpecError& e) {
    throw refuse(fmt::format("{}: {}", name, e.what()));
  }
}

}  // namespace footing
