// footing plan: the leg lengths that hold the robot best at each q, and one design for them all.
#include "footing/plan.hpp"

#include <fmt/format.h>

#include <algorithm>

#include "cli.hpp"

namespace footing::cli {
namespace {

// The most q one plan may have (docs/cli.md, "Limits"): the schedule is held in memory, each q's
// whole analysis with it, and each q costs about 1.5 ms.
constexpr long kMaxPlanQ = 100'000;

// "Q", "FROM:TO" (101 values) or "FROM:TO:COUNT".
Range plan_range(const std::string& text) {
  const auto colons = std::count(text.begin(), text.end(), ':');
  if (colons == 2) return parse_range(text);
  if (colons == 1) return parse_range(text + ":101");
  return parse_range(text + ":" + text + ":1");
}

}  // namespace

Action add_plan(CLI::App& app) {
  struct Options {
    ScenarioOptions scenario;
    std::string q, objective = "mu_star", format, out;
    std::optional<int> fix_leg;
    bool fixed_sum = false, robust = false, quiet = false;
    int threads = 0;
  };
  auto o = std::make_shared<Options>();
  CLI::App* cmd = app.add_subcommand(
      "plan", "The leg lengths within the robot's limits that hold it best at each q");
  o->scenario.add_to(*cmd);
  cmd->add_option("--q", o->q,
                  "FROM:TO[:COUNT], m (COUNT values, default 101), or one q (default: the "
                  "scenario's q)");
  cmd->add_option("--objective", o->objective,
                  "mu_star (least μ*), margin (largest CoM margin) or tilt (largest critical "
                  "tilt, the smaller end)")
      ->check(CLI::IsMember({"mu_star", "margin", "tilt"}));
  cmd->add_option("--fix-leg", o->fix_leg, "Keep this leg (0: leg 1, foot A; 1: leg 2) as it is")
      ->check(CLI::IsMember({0, 1}));
  cmd->add_flag("--fixed-sum", o->fixed_sum, "Keep L1 + L2 as it is");
  cmd->add_flag("--robust", o->robust,
                "Also the one pair of lengths best in the worst case over the q");
  cmd->add_option(
         "--format", o->format,
         "text, json, csv or npy (npy needs --out); default: from the --out extension, else text")
      ->check(CLI::IsMember({"text", "json", "csv", "npy"}));
  cmd->add_option("--out", o->out, "Output file (default: standard output)");
  cmd->add_option("--threads", o->threads, "Threads (0: every core)")
      ->check(CLI::NonNegativeNumber);
  cmd->add_flag("--quiet", o->quiet, "No progress bar");
  return [o] {
    if (o->fix_leg && o->fixed_sum)
      throw UsageError("--fixed-sum", "with --fix-leg", "no length is left free");
    const std::string format = format_of(o->format, o->out, {"json", "csv", "npy"});
    if (format == "npy" && o->out.empty()) throw UsageError("--format", "npy", "needs --out FILE");
    const Scenario sc = o->scenario.load();
    const Range range = o->q.empty() ? Range{sc.q, sc.q, 1} : parse_option("--q", o->q, plan_range);
    if (range.count > kMaxPlanQ)
      throw UsageError("--q", o->q, fmt::format("a plan takes at most {} q", kMaxPlanQ));
    const Model model = compile(sc.model);
    PlanOptions options;
    options.objective = parse_plan_objective(o->objective);
    if (o->fix_leg) options.fixed_leg = *o->fix_leg == 0 ? kFootA : kFootB;
    options.fixed_sum = o->fixed_sum;
    // A fixed sum must be one the legs' limits allow.
    parse_option("--fixed-sum",
                 fmt::format("{}", model.robot.leg_length(kFootA) + model.robot.leg_length(kFootB)),
                 [&](const std::string&) {
                   check_plan_options(model, options);
                   return 0;
                 });
    std::optional<OutputFile> file;
    if (!o->out.empty()) file.emplace(o->out);
    Progress progress("plan", o->quiet);
    RunOptions run;
    run.threads = o->threads;
    run.progress = [&](long done, long total) { progress(done, total); };
    const PlanReport report = plan_report(model, range, options, o->robust, run);
    const std::string text = format == "json"  ? to_json(model, report).dump(2) + "\n"
                             : format == "csv" ? plan_csv(report)
                             : format == "npy" ? plan_npy(report)
                                               : plan_table(model, report);
    if (file) {
      file->write(text);
      file->commit();
    } else {
      fmt::print("{}", text);
    }
    return kOk;
  };
}

}  // namespace footing::cli
