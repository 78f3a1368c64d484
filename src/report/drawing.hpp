// A figure as a list of marks in points (1/72 in, y down), rendered by two back ends: SVG text
// (through svg::Canvas, text kept as text) and PDF (cairo). Both draw the same marks in the same
// order, so the two files show the same figure.
#pragma once

#include <optional>
#include <string>
#include <variant>
#include <vector>

namespace footing::drawing {

struct Point {
  double x, y;
};

/// A stroke: colour as #rrggbb, width in pt, a dash pattern in pt (empty: solid).
struct Pen {
  std::string colour = "#000000";
  double width = 0.5;
  std::vector<double> dash = {};
  bool round = false;  ///< round caps and joins (a line drawn in pieces shows no seams)
};

/// A polyline (open) or polygon (closed, filled with `fill` unless it is empty), clipped to
/// clip box `clip` (−1: none).
struct Shape {
  std::vector<Point> points;
  bool closed = false;
  std::string fill;  ///< #rrggbb, or empty for none
  double fill_opacity = 1;
  std::optional<Pen> pen;
  int clip = -1;
  std::string role;  ///< names the mark in the SVG (class="…"), for readers and tests
};

enum class Anchor { start, middle, end };

/// Text at its baseline point, rotated by `angle_deg` counter-clockwise about it.
struct Text {
  Point at;
  std::string text;
  double size = 8;  ///< pt
  std::string colour = "#000000";
  Anchor anchor = Anchor::start;
  double angle_deg = 0;
  std::string role;
};

struct Box {
  double x0, y0, x1, y1;
};

struct Drawing {
  double width = 0, height = 0;  ///< pt
  std::vector<Box> clips;
  std::vector<std::variant<Shape, Text>> marks;
  void add(Shape s) { marks.emplace_back(std::move(s)); }
  void add(Text t) { marks.emplace_back(std::move(t)); }
};

/// The font of both back ends.
inline constexpr const char* kFont = "DejaVu Sans";

/// SVG text, width and height in mm, the view box in pt.
std::string to_svg(const Drawing& drawing);
/// A one-page PDF of the page size width × height pt, fonts embedded.
std::string to_pdf(const Drawing& drawing);

}  // namespace footing::drawing
