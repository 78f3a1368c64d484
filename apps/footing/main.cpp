// footing: the command line. A thin edge: parse, load, call the library, write.
#include <fmt/format.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <iostream>
#include <map>
#include <system_error>

#include "cli.hpp"
#include "footing/error.hpp"

namespace footing::cli {

void ScenarioOptions::add_to(CLI::App& cmd) {
  cmd.add_option("scenario", file, "Scenario file (YAML); none: the built-in default");
  cmd.add_option("--set", sets, "Override a scenario key: KEY=VALUE, VALUE in YAML (repeatable)");
}

Scenario ScenarioOptions::load() const {
  return load_scenario(file.empty() ? std::nullopt : std::optional<std::filesystem::path>(file),
                       sets);
}

Progress::Progress(std::string label, bool quiet)
    : label_(std::move(label)), on_(!quiet && ::isatty(2)) {}

void Progress::operator()(long done, long total) {
  if (!on_ || total <= 0) return;
  const int pct = static_cast<int>(100 * done / total);
  if (pct == last_) return;
  last_ = pct;
  const int width = 30, filled = pct * width / 100;
  fmt::print(stderr, "\r{} {:3d}% [{}{}] {}/{}", label_, pct, std::string(filled, '#'),
             std::string(width - filled, ' '), done, total);
  std::fflush(stderr);
}

Progress::~Progress() {
  if (on_ && last_ >= 0) fmt::print(stderr, "\n");
}

namespace {

// The text of a number option as a double, or nothing when the whole text is not one number.
std::optional<double> read_number(const std::string& text) {
  char* end = nullptr;
  const double v = std::strtod(text.c_str(), &end);
  if (text.empty() || end != text.c_str() + text.size()) return std::nullopt;
  return v;
}

// What every number option refuses, as the scenario keys do: text that is not a number and a
// number that is not finite. CLI11's sign checks are reworded: theirs print the largest double in
// all its 309 digits.
void check_number_options(CLI::App& app) {
  const auto rule = [](std::string name, const char* text, auto holds) {
    return [name, text, holds](std::string& value) {
      const std::optional<double> v = read_number(value);
      if (!v) throw UsageError(name, value, "must be a number");
      if (!holds(*v)) throw UsageError(name, value, text);
      return std::string();
    };
  };
  const auto finite = [](double v) { return std::isfinite(v); };
  for (CLI::App* sub : app.get_subcommands({}))
    for (CLI::Option* opt : sub->get_options()) {
      const std::string name = opt->get_name();
      // The type name carries the checks' descriptions: FLOAT:POSITIVE.
      const std::string type = opt->get_type_name();
      for (int k = 0;; ++k) {
        CLI::Validator* check = nullptr;
        try {
          check = opt->get_validator(k);
        } catch (const CLI::OptionNotFound&) {
          break;
        }
        if (check->get_description() == "NONNEGATIVE")
          check->operation(rule(name, "must be a number >= 0", [](double v) { return v >= 0; }));
        if (check->get_description() == "POSITIVE")
          check->operation(rule(name, "must be a number > 0", [](double v) { return v > 0; }));
      }
      if (type == "FLOAT" || type.rfind("FLOAT:", 0) == 0)
        opt->transform(CLI::Validator(rule(name, "must be a finite number", finite), ""));
    }
}

// CLI11's message on one line (some of its messages span several).
std::string one_line(std::string text) {
  std::replace(text.begin(), text.end(), '\n', ' ');
  while (!text.empty() && text.back() == ' ') text.pop_back();
  return text;
}

// The one line a failed run writes on stderr; returns the run's exit code. It cannot throw: this
// is how failures are told, including a failed write.
int fail(int code, const std::string& message) {
  std::fputs(("footing: " + message + "\n").c_str(), stderr);
  return code;
}

// Standard output is buffered: a write to it that failed (a full disk, a closed pipe) shows when
// it is flushed at the latest. The run has then failed, whatever it computed.
int flush_standard_output(int code) {
  errno = 0;
  std::cout.flush();
  const bool flushed = std::fflush(stdout) == 0;
  const int error = errno;
  if (flushed && !std::ferror(stdout) && std::cout) return code;
  return fail(kInternal, std::string("cannot write to standard output: ") +
                             (error != 0 ? std::strerror(error) : "a write failed"));
}

int run(CLI::App& app, const std::map<CLI::App*, Action>& actions, int argc, char** argv) {
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    return fail(kBadInput, one_line(e.what()));
  } catch (const UsageError& e) {
    return fail(kBadInput, e.what());
  }
  try {
    for (const auto& [sub, action] : actions)
      if (sub->parsed()) return action();
  } catch (const footing::InputError& e) {
    return fail(kBadInput, e.what());
  } catch (const footing::SpecError& e) {
    return fail(kBadInput, e.what());
  } catch (const UsageError& e) {
    return fail(kBadInput, e.what());
  } catch (const OutputError& e) {
    return fail(kInternal, e.what());
  } catch (const std::system_error& e) {
    // fmt::print throws this when a write to standard output fails.
    if (std::ferror(stdout))
      return fail(kInternal, "cannot write to standard output: " + e.code().message());
    // Otherwise the system refused a resource (a thread): its own words say which.
    return fail(kInternal, e.what());
  } catch (const std::exception& e) {
    return fail(kInternal, std::string("internal error: ") + e.what());
  }
  return kInternal;
}

}  // namespace
}  // namespace footing::cli

int main(int argc, char** argv) {
  using namespace footing::cli;
  CLI::App app{
      "footing: where a two-legged robot rests on terrain, and which forces hold it there"};
  app.set_version_flag("--version", FOOTING_VERSION);
  app.require_subcommand(1, 1);
  std::map<CLI::App*, Action> actions;
  for (auto add : {add_pose, add_sweep, add_map, add_stand, add_plan, add_plot, add_draw,
                   add_simulate, add_report, add_serve, add_scenario_keys}) {
    const auto before = app.get_subcommands({});
    Action a = add(app);
    for (CLI::App* sub : app.get_subcommands({}))
      if (std::find(before.begin(), before.end(), sub) == before.end()) actions[sub] = a;
  }
  check_number_options(app);
  remove_output_files_on_signals();
  const int code = run(app, actions, argc, argv);
  // A run that failed with standard output in error has said why.
  if (code == kInternal && std::ferror(stdout)) return code;
  return flush_standard_output(code);
}
