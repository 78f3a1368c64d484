// The fuzz targets' entry points, shared by the libFuzzer harnesses and the corpus replay test:
// each reads its input as the command line would, and lets through only what is not bad input.
#pragma once

#include <string_view>

namespace footing::fuzz {

/// A scenario's YAML text through load_scenario_text.
void scenario(std::string_view text);
/// A polyline's CSV text through its reader, then the terrain compiled from its points.
void polyline_csv(std::string_view text);
/// The option values: line 1 as --q (parse_range), line 2 as --shard (parse_shard) applied to
/// that range's count, every further line as a --set override, the first as --vary KEY=RANGE.
void values(std::string_view text);

}  // namespace footing::fuzz
