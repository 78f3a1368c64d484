// footing: the command line. A thin edge: parse, load, call the library, write.
#include <fmt/format.h>

#include <cstdio>
#include <map>

#include "cli.hpp"
#include "footing/error.hpp"

namespace footing::cli {

void ScenarioOptions::add_to(CLI::App& cmd) {
  cmd.add_option("scenario", file, "Scenario file (YAML); none: the built-in default");
  cmd.add_option("--set", sets, "Override a scenario key: KEY=VALUE, VALUE in YAML (repeatable)");
}

Scenario ScenarioOptions::load() const {
  return load_scenario(file.empty() ? std::nullopt : std::optional<std::filesystem::path>(file), sets);
}

}  // namespace footing::cli

int main(int argc, char** argv) {
  using namespace footing::cli;
  CLI::App app{"footing: where a two-legged robot rests on terrain, and which forces hold it there"};
  app.set_version_flag("--version", FOOTING_VERSION);
  app.require_subcommand(1, 1);
  std::map<CLI::App*, Action> actions;
  for (auto add : {add_pose, add_scenario_keys}) {
    const auto before = app.get_subcommands({});
    Action a = add(app);
    for (CLI::App* sub : app.get_subcommands({}))
      if (std::find(before.begin(), before.end(), sub) == before.end()) actions[sub] = a;
  }
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    app.exit(e);
    return kBadInput;
  }
  try {
    for (auto& [sub, action] : actions)
      if (sub->parsed()) return action();
  } catch (const footing::InputError& e) {
    fmt::print(stderr, "footing: {}\n", e.what());
    return kBadInput;
  } catch (const footing::SpecError& e) {
    fmt::print(stderr, "footing: {}\n", e.what());
    return kBadInput;
  } catch (const std::exception& e) {
    fmt::print(stderr, "footing: internal error: {}\n", e.what());
    return kInternal;
  }
  return kInternal;
}
