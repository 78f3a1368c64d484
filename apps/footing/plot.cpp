// footing plot: a figure for a paper (SVG or PDF) from a sweep, map, stand report or leg plan.
#include <fmt/format.h>

#include <cmath>

#include "cli.hpp"
#include "footing/paper_figures.hpp"

namespace footing::cli {

Action add_plot(CLI::App& app) {
  struct Options {
    std::string input, out, scenario;
    std::vector<std::string> sets;
    double width_mm = 89;
    std::optional<double> mu;
  };
  auto o = std::make_shared<Options>();
  CLI::App* cmd = app.add_subcommand(
      "plot",
      "A figure for a paper (SVG or PDF, a journal column wide) from the output of sweep "
      "(.csv, .npy), map (.csv, .npy), stand (.json) or plan (.json, .csv)");
  cmd->add_option("input", o->input, "The output file to draw")->required();
  cmd->add_option("--out", o->out, "Figure file: .svg or .pdf")->required();
  cmd->add_option("--width", o->width_mm, "Width, mm (40 to 400; 89: one journal column)")
      ->check(CLI::PositiveNumber);
  cmd->add_option("--scenario", o->scenario,
                  "The scenario the output came from: its terrain beneath a sweep, its μ as a "
                  "line and as the map's contour, μ* itself over a stand report (default for a "
                  "stand report: the scenario and --set it records, where they can be found "
                  "and agree with it)");
  cmd->add_option("--set", o->sets,
                  "Override a key of that scenario: KEY=VALUE (repeatable). For a stand report "
                  "without --scenario: on top of the scenario and overrides it records, refused "
                  "where the result is not the report's");
  cmd->add_option("--mu", o->mu, "The μ to draw (instead of the scenario's or the report's)")
      ->check(CLI::NonNegativeNumber);
  return [o] {
    const auto dot = o->out.rfind('.');
    const std::string ext = dot == std::string::npos ? "" : o->out.substr(dot);
    if (ext != ".svg" && ext != ".pdf")
      throw UsageError("--out", o->out, "must end in .svg or .pdf");
    if (!(o->width_mm >= 40 && o->width_mm <= 400))
      throw UsageError("--width", fmt::format("{:g}", o->width_mm), "must be 40 to 400 (mm)");
    FigureOptions options;
    options.width_mm = o->width_mm;
    options.mu = o->mu;
    const auto load = [&] {
      options.model = compile(ScenarioOptions{o->scenario, o->sets}.load().model);
    };
    if (!o->scenario.empty()) load();
    const FigureData data = read_figure_data(std::filesystem::path(o->input));
    OutputFile file(o->out);  // opened before any warning: a bad --out is told in one line
    const auto* stand = std::get_if<StandFigureData>(&data);
    std::optional<StandScenario> recorded;
    if (stand && o->scenario.empty()) {
      try {
        recorded = recorded_stand_scenario(*stand, o->input, o->sets);
      } catch (const InputError& e) {
        // --set asks for this scenario: refused like --scenario. Else a report that moved without
        // its scenario, or whose scenario changed, is still drawn.
        if (!o->sets.empty()) throw;
        fmt::print(stderr,
                   "footing: warning: {}; drawn with μ*'s range over each interval; give "
                   "--scenario FILE\n",
                   e.what());
      }
    }
    if (recorded) {
      options.model = std::move(recorded->model);
      options.stand_curve = std::move(recorded->curve);
    } else if (!options.model && !o->sets.empty()) {
      load();  // the built-in default with them: a sweep's or map's, or a stand report's that
               // records no scenario
    }
    const std::string figure =
        paper_figure(data, options, ext == ".svg" ? FigureFormat::svg : FigureFormat::pdf);
    file.write(figure);
    file.commit();
    return kOk;
  };
}

}  // namespace footing::cli
