// footing simulate: the robot sliding along the terrain from a rest pose, with its events.
#include <fmt/format.h>

#include "cli.hpp"
#include "footing/output.hpp"

namespace footing::cli {

Action add_simulate(CLI::App& app) {
  struct Options {
    ScenarioOptions scenario;
    std::optional<double> q0;
    double v0 = 0, t_end = 0, every = 0.01;
    std::string format = "text", out;
  };
  auto o = std::make_shared<Options>();
  CLI::App* cmd = app.add_subcommand(
      "simulate", "Slide the robot from the rest pose at q0 (dynamics with friction and events)");
  o->scenario.add_to(*cmd);
  cmd->add_option("--q0", o->q0, "Start: x of foot A, m (default: the scenario's q)");
  cmd->add_option("--v0", o->v0, "Start: q̇, m/s");
  cmd->add_option("--t-end", o->t_end, "End time, s")->required()->check(CLI::PositiveNumber);
  cmd->add_option("--samples-every", o->every, "Sample interval, s (events are sampled too)")
      ->check(CLI::PositiveNumber);
  cmd->add_option("--format", o->format, "text or json (stdout)")
      ->check(CLI::IsMember({"text", "json"}));
  cmd->add_option("--out", o->out,
                  "Write the samples and events to FILE.json, or the samples to FILE.csv");
  return [o] {
    const bool to_file = !o->out.empty();
    const bool json = o->out.size() >= 5 && o->out.substr(o->out.size() - 5) == ".json";
    const bool csv = o->out.size() >= 4 && o->out.substr(o->out.size() - 4) == ".csv";
    if (to_file && !json && !csv) throw UsageError("--out", o->out, "must end in .json or .csv");
    if (const auto why = too_many_samples(o->t_end, o->every))
      throw UsageError("--samples-every", fmt::format("{:g}", o->every), *why);
    const Scenario sc = o->scenario.load();
    if (const auto why = too_long_a_simulation(o->t_end, sc.dynamics.max_step))
      throw UsageError("--t-end", fmt::format("{:g}", o->t_end), *why);
    const Model model = compile(sc.model);
    std::optional<OutputFile> file;
    if (to_file) file.emplace(o->out);
    const Simulation sim =
        simulate(model, o->q0.value_or(sc.q), o->v0, o->t_end, o->every, sc.dynamics);
    if (file) {
      file->write(json ? to_json(sim).dump(1) + "\n" : to_csv(sim));
      file->commit();
    }
    if (o->format == "json") {
      if (!to_file) fmt::print("{}\n", to_json(sim).dump(1));
      return kOk;
    }
    fmt::print("simulate: {} ({}), {} samples\n", to_string(sim.status), sim.message,
               sim.samples.size());
    for (const SimulationEvent& e : sim.events)
      fmt::print("  t = {:.12f} s  {:<12} {}\n", e.t, to_string(e.kind), e.detail);
    if (!sim.samples.empty()) {
      const SimulationSample &a = sim.samples.front(), &b = sim.samples.back();
      fmt::print("  start: q = {:.9f} m, q̇ = {:.9f} m/s, E = {:.12g} J\n", a.q, a.v, a.energy);
      fmt::print("  end:   q = {:.9f} m, q̇ = {:.9f} m/s, E = {:.12g} J (t = {:g} s)\n", b.q, b.v,
                 b.energy, b.t);
    }
    return kOk;
  };
}

}  // namespace footing::cli
