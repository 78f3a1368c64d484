// Scenario files (YAML, SI units, `_deg` for degrees): parsed into a ModelSpec through one list of
// fields, which also drives the error messages and docs/scenario.md.
#pragma once

#include <cstddef>
#include <filesystem>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "footing/dynamics.hpp"
#include "footing/model.hpp"

namespace footing {

/// Bad input in a scenario file or a --set override: names the source (file or --set), the line
/// (0 when unknown), the key and the rule.
class InputError : public std::runtime_error {
 public:
  InputError(std::string source, int line, std::string key, std::string rule);
  const std::string& source() const { return source_; }
  int line() const { return line_; }
  const std::string& key() const { return key_; }
  const std::string& rule() const { return rule_; }

 private:
  std::string source_, key_, rule_;
  int line_;
};

/// `text` with control characters written as escapes (\n, \t, \x01), cut after `max` bytes (at a
/// UTF-8 character's start) with an ellipsis: a message quoting input stays one short line.
std::string excerpt(std::string_view text, std::size_t max = 80);

/// A loaded scenario: the model spec and where it came from.
struct Scenario {
  ModelSpec model;
  double q = 0;  ///< where foot A stands when the command line does not say (key `q`), m
  DynamicsOptions dynamics;  ///< keys dynamics.*
  double t_end = 0;  ///< key dynamics.t_end: how long the report simulates this case (0: not), s
  double v0 = 0;     ///< key dynamics.v0: q̇ at the start of that simulation, m/s
  std::string source = "built-in default";
  std::filesystem::path directory;  ///< relative paths in the file are resolved from here
};

/// Loads `file` (none: the built-in default), then applies each "KEY=VALUE" override, VALUE in
/// YAML syntax (`robot.leg_lengths=[0.1,0.15]`). Throws InputError for anything malformed or
/// unknown, and for values compile() rejects (so errors name file, line and key).
Scenario load_scenario(const std::optional<std::filesystem::path>& file,
                       const std::vector<std::string>& overrides = {});

/// The same from YAML text; `source` names it in messages, `directory` resolves relative paths.
Scenario load_scenario_text(const std::string& text, const std::string& source,
                            const std::filesystem::path& directory,
                            const std::vector<std::string>& overrides = {});

/// A scenario's text parsed once, with the point lists it gives or names read once: each load()
/// is what load_scenario_text(text, source, directory, overrides) gives, without reading or
/// parsing the text or its files again (the viewer derives every request's scenario from one).
class ScenarioSource {
 public:
  /// Throws InputError for text that is not a YAML map, as load_scenario_text would.
  ScenarioSource(const std::string& text, const std::string& source,
                 const std::filesystem::path& directory);
  Scenario load(const std::vector<std::string>& overrides = {}) const;
  const std::string& source() const;

 private:
  struct Parsed;
  std::shared_ptr<const Parsed> parsed_;
};

/// A scenario built into the binary: the seed cases of examples/.
struct BuiltinScenario {
  std::string name;  ///< the example's file name without .yaml
  std::string text;  ///< its YAML
};
/// Every file of examples/, compiled in (so the report needs no files at run time).
const std::vector<BuiltinScenario>& builtin_scenarios();

/// One documented scenario key.
struct FieldDoc {
  std::string key;       ///< dotted path, e.g. robot.spine_length
  std::string type;      ///< number, pair, integer, text, points, discs, path
  std::string unit;      ///< SI unit, or "" for none
  std::string fallback;  ///< the default, as text
  std::string applies;   ///< terrain types it applies to ("" for all)
  std::string doc;       ///< one sentence
};
/// Every scenario key, in file order.
const std::vector<FieldDoc>& scenario_fields();
/// docs/scenario.md, generated from scenario_fields().
std::string scenario_reference_markdown();

}  // namespace footing
