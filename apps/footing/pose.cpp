// footing pose: the rest pose at one q, as a table or JSON.
#include <fmt/format.h>

#include "cli.hpp"
#include "footing/output.hpp"

namespace footing::cli {

Action add_pose(CLI::App& app) {
  struct Options {
    ScenarioOptions scenario;
    std::optional<double> q;
    std::string format = "text";
  };
  auto o = std::make_shared<Options>();
  CLI::App* cmd =
      app.add_subcommand("pose", "The rest pose at one place of foot A, and the forces holding it");
  o->scenario.add_to(*cmd);
  cmd->add_option("--q", o->q, "x of foot A, m (default: the scenario's q)");
  cmd->add_option("--format", o->format, "text or json")->check(CLI::IsMember({"text", "json"}));
  return [o] {
    const Scenario sc = o->scenario.load();
    const Model model = compile(sc.model);
    Workspace ws;
    const Analysis a = analyze(model, ws, o->q.value_or(sc.q));
    if (o->format == "json")
      fmt::print("{}\n", to_json(model, a).dump(2));
    else
      fmt::print("{}", to_table(model, a));
    return kOk;
  };
}

Action add_scenario_keys(CLI::App& app) {
  CLI::App* cmd =
      app.add_subcommand("scenario-keys", "Print the reference of every scenario key (Markdown)");
  (void)cmd;
  return [] {
    fmt::print("{}", scenario_reference_markdown());
    return kOk;
  };
}

}  // namespace footing::cli
