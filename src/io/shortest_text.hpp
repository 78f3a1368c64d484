// A double as CSV writes it: std::to_chars's shortest round-trip text, written straight into a
// buffer, faster (the sweep writes tens of millions of these).
#pragma once

namespace footing::io {

/// The most characters put_shortest writes: "-2.2250738585072014e-308".
inline constexpr int kShortestMax = 24;

/// The room put_shortest needs at p: it copies whole registers of digits past the end it returns.
inline constexpr int kShortestRoom = 48;

/// Writes the characters std::to_chars(p, p + kShortestMax, v) writes for finite v (the shortest
/// text that reads back to v, fixed or scientific, whichever is shorter, fixed on a tie) and
/// returns the end; the bytes after it up to p + kShortestRoom are overwritten.
char* put_shortest(double v, char* p);

}  // namespace footing::io
