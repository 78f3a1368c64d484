// A polyline terrain's CSV file (terrain.file): one point x, y per line.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "footing/geometry.hpp"

namespace footing {

/// The points of a CSV file and the line each came from (1-based), so that a rule a point breaks
/// later is reported at its own line.
struct PolylineCsv {
  std::vector<Vec2> points;
  std::vector<int> lines;
};

/// Reads "x, y" lines: cells separated by a comma, a semicolon, or spaces and tabs; LF or CRLF
/// line ends; an optional UTF-8 byte-order mark; blank lines and `#` comment lines anywhere; one
/// optional header of two names (not numbers) before the first point. Anything else is refused:
/// throws InputError naming `source`, the line, `key` and the rule. At most kPolylinePoints points.
PolylineCsv read_polyline_csv(std::string_view text, const std::string& source,
                              const std::string& key);

}  // namespace footing
