// Shared pieces of the subcommands: the scenario options and the exit codes.
#pragma once

#include <CLI/CLI.hpp>
#include <cstdio>
#include <functional>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "footing/scenario.hpp"

namespace footing::cli {

/// Exit codes: any analysis outcome is 0 (no pose and slipping are answers).
inline constexpr int kOk = 0;
inline constexpr int kInternal = 1;
inline constexpr int kBadInput = 2;

/// A scenario file (optional) and its --set overrides.
struct ScenarioOptions {
  std::string file;
  std::vector<std::string> sets;
  void add_to(CLI::App& cmd);
  Scenario load() const;
};

/// An output file written whole or not at all: text goes to a temporary file beside it, which
/// replaces the target on commit() and is removed if the object dies first.
class OutputFile {
 public:
  explicit OutputFile(const std::string& path);
  ~OutputFile();
  OutputFile(const OutputFile&) = delete;
  OutputFile& operator=(const OutputFile&) = delete;
  void write(const std::string& text);
  void commit();

 private:
  std::string path_, temp_;
  std::FILE* file_ = nullptr;
};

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
    throw InputError(option + " " + text, 0, option, e.what());
  }
}

/// A subcommand: registers itself and returns the action to run when chosen.
using Action = std::function<int()>;
Action add_pose(CLI::App& app);
Action add_scenario_keys(CLI::App& app);
Action add_sweep(CLI::App& app);
Action add_draw(CLI::App& app);
Action add_map(CLI::App& app);
Action add_report(CLI::App& app);
Action add_simulate(CLI::App& app);
Action add_serve(CLI::App& app);

}  // namespace footing::cli
