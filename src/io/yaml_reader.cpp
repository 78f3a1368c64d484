// Scenario YAML parsed under the limits of docs/cli.md: size, nesting, alias expansion, and maps
// whose keys are distinct words.
#include "io/yaml_reader.hpp"

#include <fmt/format.h>
#include <yaml-cpp/depthguard.h>

#include <string_view>
#include <unordered_map>
#include <vector>

#include "footing/scenario.hpp"
#include "io/excerpt.hpp"
#include "io/limits.hpp"

namespace footing {
namespace {

std::string too_deep() {
  return fmt::format("maps and lists nest deeper than {} levels (docs/cli.md, Limits)",
                     limits::kYamlDepth);
}

// A walk over the document as its readers will see it: an alias is walked again wherever it is
// used, so what the walk reaches bounds what flattening and reading the values can reach.
struct Walk {
  const std::string& source;
  std::size_t reached = 0;
  std::vector<YAML::Node> open;  // the maps and lists enclosing the node being walked

  [[noreturn]] void fail(const YAML::Node& at, const std::string& key,
                         const std::string& rule) const {
    throw InputError(source, at.Mark().line + 1, key, rule);
  }

  void key(const YAML::Node& k, std::unordered_map<std::string_view, int>& seen) const {
    if (!k.IsScalar()) fail(k, "yaml", "a map's key must be a word, not a list, a map or nothing");
    const std::string& word = k.Scalar();
    if (word.size() > limits::kYamlKeyBytes)
      fail(k, excerpt(word),
           fmt::format("a key is at most {} bytes (docs/cli.md, Limits)", limits::kYamlKeyBytes));
    const int line = k.Mark().line + 1;
    const auto [first, fresh] = seen.emplace(word, line);
    if (!fresh)
      fail(k, excerpt(word),
           fmt::format("the key appears twice in one map (first on line {})", first->second));
  }

  void node(const YAML::Node& n) {
    if (++reached > limits::kYamlNodes)
      fail(n, "yaml",
           fmt::format("the document reaches more than {} nodes with its aliases expanded "
                       "(docs/cli.md, Limits)",
                       limits::kYamlNodes));
    if (!n.IsMap() && !n.IsSequence()) return;
    if (open.size() >= limits::kYamlDepth) {
      // A walk this deep through a real document is rare; through an alias of an enclosing
      // node it never ends, so say which it is.
      for (const YAML::Node& o : open)
        if (o.is(n)) fail(n, "yaml", "an alias refers to a map or list that contains it");
      fail(n, "yaml", too_deep());
    }
    open.push_back(n);
    if (n.IsMap()) {
      std::unordered_map<std::string_view, int> seen;
      for (const auto& kv : n) {
        key(kv.first, seen);
        node(kv.second);
      }
    } else {
      for (const auto& element : n) node(element);
    }
    open.pop_back();
  }
};

}  // namespace

YAML::Node load_yaml(const std::string& text, const std::string& source) {
  if (text.size() > limits::kYamlBytes)
    throw InputError(source, 0, "yaml",
                     fmt::format("the document is larger than {} bytes (docs/cli.md, Limits)",
                                 limits::kYamlBytes));
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::DeepRecursion& e) {
    throw InputError(source, e.mark.line + 1, "yaml", too_deep());
  } catch (const YAML::Exception& e) {
    throw InputError(source, e.mark.line + 1, "yaml", e.msg);
  }
  Walk{source, 0, {}}.node(root);
  return root;
}

}  // namespace footing
