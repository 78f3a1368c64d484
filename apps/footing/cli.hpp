// Shared pieces of the subcommands: the scenario options, the exit codes, output files and the
// limits on what one run may ask for.
#pragma once

#include <CLI/CLI.hpp>
#include <cstdio>
#include <functional>
#include <initializer_list>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "footing/scenario.hpp"

namespace footing::cli {

/// Exit codes: any analysis outcome is 0 (no pose and slipping are answers).
inline constexpr int kOk = 0;
inline constexpr int kInternal = 1;  ///< an internal failure, or an output that cannot be written
inline constexpr int kBadInput = 2;

/// A command-line option given a value it does not allow (exit 2): "OPTION VALUE: RULE".
class UsageError : public std::runtime_error {
 public:
  UsageError(const std::string& option, const std::string& value, const std::string& rule)
      : std::runtime_error(option + " " + excerpt(value) + ": " + rule) {}
};

/// An output that could not be written (exit 1): names the file and the system's reason.
class OutputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// A scenario file (optional) and its --set overrides.
struct ScenarioOptions {
  std::string file;
  std::vector<std::string> sets;
  void add_to(CLI::App& cmd);
  Scenario load() const;
};

/// An output file written whole or not at all: text goes to a temporary file of its own in the
/// target's folder (.NAME.XXXXXX), which replaces the target on commit() and is removed if the
/// object dies first or the process is stopped by SIGINT, SIGTERM or SIGHUP. Throws UsageError
/// when `path` is a directory or its folder cannot take a file, OutputError when a write fails.
class OutputFile {
 public:
  explicit OutputFile(const std::string& path);
  ~OutputFile();
  OutputFile(const OutputFile&) = delete;
  OutputFile& operator=(const OutputFile&) = delete;
  void write(const std::string& text);
  void commit();

 private:
  [[noreturn]] void fail(int error);
  void discard();
  std::string path_, temp_;
  std::FILE* file_ = nullptr;
  int slot_ = -1;  ///< where the signal handler finds temp_
};

/// Installs the handlers that remove OutputFile's temporary files on SIGINT, SIGTERM and SIGHUP
/// (then die of the signal, as without them). A signal the caller ignores stays ignored.
void remove_output_files_on_signals();

/// The limits on a simulation (docs/cli.md, "Limits"): sample intervals (t_end / sample
/// interval) and integration steps of the largest size (t_end / dynamics.max_step).
inline constexpr double kMaxSampleIntervals = 1e6;
inline constexpr double kMaxSimulationSteps = 1e6;
/// A map's values M (--vary KEY=FROM:TO:M): one model is compiled and kept per value.
inline constexpr long kMaxMapValues = 10'000;

/// Why a simulation of `t_end` s sampled every `every` s is refused, or nothing.
std::optional<std::string> too_many_samples(double t_end, double every);
/// Why a simulation of `t_end` s with steps of at most `max_step` s is refused, or nothing.
std::optional<std::string> too_long_a_simulation(double t_end, double max_step);

/// A progress bar on stderr when it is a terminal (and not --quiet).
class Progress {
 public:
  Progress(std::string label, bool quiet);
  void operator()(long done, long total);
  ~Progress();

 private:
  std::string label_;
  bool on_;
  int last_ = -1;
};

/// Parses an option's text with `parse`, turning its std::invalid_argument into bad input that
/// names the option.
template <class Parse>
auto parse_option(const std::string& option, const std::string& text, Parse parse) {
  try {
    return parse(text);
  } catch (const std::invalid_argument& e) {
    throw UsageError(option, text, e.what());
  }
}

/// A subcommand: registers itself and returns the action to run when chosen.
/// The output format: `given` where set, else the first of `formats` whose extension `out` ends
/// in ("json" for ".json"), else "text".
inline std::string format_of(const std::string& given, const std::string& out,
                             std::initializer_list<const char*> formats) {
  if (!given.empty()) return given;
  for (const char* f : formats)
    if (out.ends_with(std::string(".") + f)) return f;
  return "text";
}

using Action = std::function<int()>;
Action add_pose(CLI::App& app);
Action add_scenario_keys(CLI::App& app);
Action add_sweep(CLI::App& app);
Action add_draw(CLI::App& app);
Action add_map(CLI::App& app);
Action add_report(CLI::App& app);
Action add_simulate(CLI::App& app);
Action add_serve(CLI::App& app);
Action add_plan(CLI::App& app);
Action add_plot(CLI::App& app);
Action add_stand(CLI::App& app);

}  // namespace footing::cli
