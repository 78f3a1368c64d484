// What footing reads from untrusted input, bounded: the limits of docs/cli.md ("Limits"). Each is
// far above any real scenario or terrain, and each keeps time and memory bounded.
#pragma once

#include <cstddef>

namespace footing::limits {

/// A scenario's YAML text (a file or one --set value), bytes. yaml-cpp holds about 470 bytes per
/// node, so the largest document costs at most a few hundred MB while it is parsed.
inline constexpr std::size_t kYamlBytes = std::size_t{1} << 20;
/// Maps and lists nested inside each other; a scenario needs 4 (terrain.points' pairs).
inline constexpr std::size_t kYamlDepth = 64;
/// Nodes reached while walking a document, each alias counted again wherever it is used: a
/// document that expands past this is refused instead of expanded.
inline constexpr std::size_t kYamlNodes = 1'000'000;
/// A map's key, bytes (the longest real key is under 30).
inline constexpr std::size_t kYamlKeyBytes = 256;
/// A polyline's CSV file (terrain.file), bytes: ten million points of 25 characters.
inline constexpr std::size_t kCsvBytes = std::size_t{256} << 20;
/// A polyline's points from its CSV file.
inline constexpr std::size_t kPolylinePoints = 10'000'000;

}  // namespace footing::limits
