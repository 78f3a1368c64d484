// footing stand: the intervals of q where the robot holds at its friction, and why not elsewhere.
#include "footing/stand.hpp"

#include <fmt/format.h>

#include "cli.hpp"
#include "footing/figures.hpp"
#include "footing/output.hpp"
#include "footing/sweep.hpp"

namespace footing::cli {
namespace {

// The default seed count when --q gives FROM:TO alone.
constexpr long kDefaultSeeds = 401;

// FROM:TO[:COUNT] with from < to and 2 ≤ COUNT ≤ kMaxStandSeeds.
Range stand_range(const std::string& text) {
  const bool two = std::count(text.begin(), text.end(), ':') == 1;
  const Range r = parse_option("--q", text, [&](const std::string& t) {
    return parse_range(two ? t + ":" + std::to_string(kDefaultSeeds) : t);
  });
  if (!(r.from < r.to)) throw UsageError("--q", text, "needs FROM < TO (FROM:TO[:COUNT])");
  if (r.count < 2 || r.count > kMaxStandSeeds)
    throw UsageError("--q", text,
                     fmt::format("COUNT must be in [2, {}] (FROM:TO[:COUNT])", kMaxStandSeeds));
  return r;
}

}  // namespace

Action add_stand(CLI::App& app) {
  struct Options {
    ScenarioOptions scenario;
    std::string q, format, out;
  };
  auto o = std::make_shared<Options>();
  CLI::App* cmd = app.add_subcommand(
      "stand", "The intervals of q where the robot holds at its friction, and why not elsewhere");
  o->scenario.add_to(*cmd);
  cmd->add_option("--q", o->q,
                  fmt::format("FROM:TO[:COUNT], m: the range of foot A's place, COUNT seeds "
                              "(default {}) that start the search for the intervals' ends",
                              kDefaultSeeds))
      ->required();
  cmd->add_option("--format", o->format,
                  "text, json, csv or svg (μ* over q with the holding intervals shaded; "
                  "default: from --out's .json, .csv or .svg, else text)")
      ->check(CLI::IsMember({"text", "json", "csv", "svg"}));
  cmd->add_option("--out", o->out, "Output file (default: standard output)");
  return [o] {
    const Range range = stand_range(o->q);
    const std::string format = format_of(o->format, o->out, {"json", "csv", "svg"});
    const Scenario sc = o->scenario.load();
    const Model model = compile(sc.model);
    std::optional<OutputFile> file;
    if (!o->out.empty()) file.emplace(o->out);
    const Stand st = stand(model, range.from, range.to, range.count);
    std::string text;
    if (format == "json") {
      // Where it came from, whole: `footing plot` rebuilds the scenario from these, and finds the
      // file by its absolute path from any folder (null: the built-in default).
      const nlohmann::ordered_json path =
          o->scenario.file.empty()
              ? nlohmann::ordered_json(nullptr)
              : nlohmann::ordered_json(std::filesystem::absolute(o->scenario.file).string());
      nlohmann::ordered_json doc = {{"scenario", sc.source},
                                    {"scenario_path", path},
                                    {"set", nlohmann::ordered_json(o->scenario.sets)}};
      doc.update(to_json(st));
      text = doc.dump(2) + "\n";
    } else if (format == "csv") {
      text = to_csv(st);
    } else if (format == "svg") {
      text = stand_plot_svg(model, st);
    } else {
      text = fmt::format("Scenario: {}\nTerrain: {}\n", sc.source, describe(*model.terrain)) +
             to_table(st);
    }
    if (!file) {
      fmt::print("{}", text);
      return kOk;
    }
    file->write(text);
    file->commit();
    return kOk;
  };
}

}  // namespace footing::cli
