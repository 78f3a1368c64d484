// footing: the command line. A thin edge: parse, load, call the library, write.
#include <fmt/format.h>
#include <unistd.h>

#include <cstdio>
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

OutputFile::OutputFile(const std::string& path) : path_(path) {
  temp_ = path + ".partial";
  file_ = std::fopen(temp_.c_str(), "wb");
  if (!file_) throw InputError("--out " + path, 0, "--out", "cannot write there");
}

OutputFile::~OutputFile() {
  if (file_) {
    std::fclose(file_);
    std::remove(temp_.c_str());
  }
}

void OutputFile::write(const std::string& text) {
  if (std::fwrite(text.data(), 1, text.size(), file_) != text.size())
    throw std::runtime_error("writing " + temp_ + " failed");
}

void OutputFile::commit() {
  const bool ok = std::fclose(file_) == 0;
  file_ = nullptr;
  if (!ok || std::rename(temp_.c_str(), path_.c_str()) != 0) {
    std::remove(temp_.c_str());
    throw std::runtime_error("could not write " + path_);
  }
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

}  // namespace footing::cli

int main(int argc, char** argv) {
  using namespace footing::cli;
  CLI::App app{
      "footing: where a two-legged robot rests on terrain, and which forces hold it there"};
  app.set_version_flag("--version", FOOTING_VERSION);
  app.require_subcommand(1, 1);
  std::map<CLI::App*, Action> actions;
  for (auto add : {add_pose, add_sweep, add_map, add_draw, add_simulate, add_report, add_serve,
                   add_scenario_keys}) {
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
  } catch (const std::system_error& e) {  // the system refused a resource (a thread, a file)
    fmt::print(stderr, "footing: {}\n", e.what());
    return kInternal;
  } catch (const std::exception& e) {
    fmt::print(stderr, "footing: internal error: {}\n", e.what());
    return kInternal;
  }
  return kInternal;
}
