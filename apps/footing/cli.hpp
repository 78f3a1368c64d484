// Shared pieces of the subcommands: the scenario options and the exit codes.
#pragma once

#include <CLI/CLI.hpp>

#include <functional>
#include <optional>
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

/// A subcommand: registers itself and returns the action to run when chosen.
using Action = std::function<int()>;
Action add_pose(CLI::App& app);
Action add_scenario_keys(CLI::App& app);

}  // namespace footing::cli
