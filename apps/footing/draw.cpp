// footing draw: the free-body diagram of one pose, as SVG.
#include "cli.hpp"
#include "footing/figures.hpp"

namespace footing::cli {

Action add_draw(CLI::App& app) {
  struct Options {
    ScenarioOptions scenario;
    std::optional<double> q;
    std::string out;
  };
  auto o = std::make_shared<Options>();
  CLI::App* cmd =
      app.add_subcommand("draw", "The free-body diagram of the rest pose at one q (SVG)");
  o->scenario.add_to(*cmd);
  cmd->add_option("--q", o->q, "x of foot A, m (default: the scenario's q)");
  cmd->add_option("--out", o->out, "Output file (.svg)")->required();
  return [o] {
    if (o->out.size() < 4 || o->out.substr(o->out.size() - 4) != ".svg")
      throw UsageError("--out", o->out, "must end in .svg");
    const Scenario sc = o->scenario.load();
    const Model model = compile(sc.model);
    OutputFile file(o->out);
    Workspace ws;
    const Analysis a = analyze(model, ws, o->q.value_or(sc.q));
    file.write(free_body_diagram_svg(model, a));
    file.commit();
    return kOk;
  };
}

}  // namespace footing::cli
