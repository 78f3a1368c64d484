// The fuzz targets' entry points: bad input (InputError, SpecError, std::invalid_argument) is an
// expected answer; any other exception escapes and is reported by libFuzzer as a crash.
#include "entries.hpp"

#include <fmt/format.h>

#include <string>
#include <vector>

#include "footing/error.hpp"
#include "footing/model.hpp"
#include "footing/scenario.hpp"
#include "footing/sweep.hpp"
#include "io/polyline_csv.hpp"

namespace footing::fuzz {
namespace {

// Runs `f`, taking bad input as an answer.
template <class F>
void expecting_bad_input(F f) {
  try {
    f();
  } catch (const InputError&) {
  } catch (const SpecError&) {
  } catch (const std::invalid_argument&) {
  }
}

// A folder that does not exist: a relative terrain.file is not found, an absolute one is read.
const char* const kNowhere = "/nonexistent/footing-fuzz";

std::vector<std::string> lines(std::string_view text) {
  std::vector<std::string> out;
  for (std::size_t a = 0; a <= text.size();) {
    const auto b = text.find('\n', a);
    out.emplace_back(text.substr(a, b == std::string_view::npos ? b : b - a));
    if (b == std::string_view::npos) break;
    a = b + 1;
  }
  return out;
}

}  // namespace

void scenario(std::string_view text) {
  expecting_bad_input([&] { (void)load_scenario_text(std::string(text), "fuzz.yaml", kNowhere); });
}

void polyline_csv(std::string_view text) {
  expecting_bad_input([&] {
    ModelSpec spec;
    spec.terrain = PolylineSpec{read_polyline_csv(text, "fuzz.csv", "terrain.file").points};
    (void)compile(spec);
  });
}

void values(std::string_view text) {
  const std::vector<std::string> line = lines(text);
  Range range;
  expecting_bad_input([&] {
    range = parse_range(line[0]);
    (void)range.at(range.count - 1);
  });
  if (line.size() > 1)
    expecting_bad_input([&] {
      const Shard shard = parse_shard(line[1]);
      if (shard.begin(range.count) > shard.end(range.count) || shard.end(range.count) > range.count)
        throw std::logic_error("a shard outside its range");
    });
  if (line.size() < 3) return;
  const std::vector<std::string> sets(line.begin() + 2, line.end());
  expecting_bad_input([&] { (void)load_scenario_text("", "fuzz", kNowhere, sets); });
  // --vary KEY=FROM:TO:M: the range's first value set as KEY, as footing map does.
  expecting_bad_input([&] {
    const auto eq = sets[0].find('=');
    if (eq == std::string::npos) return;
    const Range vary = parse_range(sets[0].substr(eq + 1));
    (void)load_scenario_text("", "fuzz", kNowhere,
                             {fmt::format("{}={}", sets[0].substr(0, eq), vary.at(0))});
  });
}

}  // namespace footing::fuzz
