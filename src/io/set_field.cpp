// set_field: one scenario key of a spec set to a number, checked as `--set KEY=VALUE` checks it.
#include <fmt/format.h>

#include "footing/error.hpp"
#include "footing/scenario.hpp"
#include "footing/sweep.hpp"
#include "io/fields.hpp"

namespace footing {

void set_field(ModelSpec& spec, const std::string& key, double value, const std::string& source) {
  // The value as --set gives it: the shortest text that reads back to the same double, read by
  // the parser's own reader (so "must be a number" or "unknown terrain type" read the same).
  const std::string text = fmt::format("{}", value);
  const std::string src = source.empty() ? fmt::format("--set {}={}", key, text) : source;
  if (key == "q" || key.rfind("dynamics.", 0) == 0)
    throw InputError(src, 0, key, "is not part of the model spec (it sets no model)");
  // KEY[0] / KEY[1]: one foot's value of a per-foot pair.
  const bool indexed = key.size() > 3 && key[key.size() - 3] == '[' && key.back() == ']' &&
                       (key[key.size() - 2] == '0' || key[key.size() - 2] == '1');
  const std::string base = indexed ? key.substr(0, key.size() - 3) : key;
  if (const std::string rule = detail::pair_index_rule(key); !indexed && !rule.empty())
    throw InputError(src, 0, key, rule);
  ModelSpec changed = spec;
  if (!detail::apply_field(changed, base, indexed ? key[key.size() - 2] - '0' : -1, text, src))
    throw InputError(src, 0, key,
                     fmt::format("unknown key; did you mean '{}'?", detail::nearest_field(base)));
  // compile()'s own validation, reported against the key set, as the parser reports it against
  // the key where the user wrote it.
  try {
    (void)compile(changed);
  } catch (const SpecError& e) {
    std::string at = e.field() == key ? key : e.field().substr(0, e.field().find('['));
    if (at == "terrain.angle" && key != at) at = "terrain.angle_deg";
    if (at == "terrain.phase" && key != at) at = "terrain.phase_deg";
    if (at.rfind("terrain.points", 0) == 0 && key == "terrain.file") at = "terrain.file";
    throw InputError(src, 0, at, detail::compile_rule(e, at, text));
  }
  spec = std::move(changed);
}

}  // namespace footing
