// Scenario YAML parsed under the limits of docs/cli.md: size, nesting, alias expansion, and maps
// whose keys are distinct words.
#pragma once

#include <yaml-cpp/yaml.h>

#include <string>

namespace footing {

/// Parses `text` and checks the whole document before anything reads it: at most kYamlBytes,
/// maps and lists nested at most kYamlDepth deep, at most kYamlNodes nodes reached with aliases
/// expanded (an alias that contains itself is refused), and every map's keys distinct words of
/// at most kYamlKeyBytes. Throws InputError naming `source`, the line and the rule broken.
YAML::Node load_yaml(const std::string& text, const std::string& source);

}  // namespace footing
