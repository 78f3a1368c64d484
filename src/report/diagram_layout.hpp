// The free-body diagram's marks in pixels (y down), laid out before any SVG is written: arrows,
// the robot's segments and dots, normals, and labels with their boxes and leader lines. The labels
// are placed clear of each other and of every arrow, so the writer only prints what is here.
#pragma once

#include <string>
#include <vector>

#include "footing/analysis.hpp"
#include "footing/model.hpp"

namespace footing::diagram {

/// An axis-aligned box, px.
struct Box {
  double x0, y0, x1, y1;
};

/// A straight stroke from a to b, px; `reach` is how far its ink extends from the centre line
/// (half the stroke width, or half an arrow head's width).
struct Stroke {
  Vec2 a, b;
  std::string colour;
  double width, reach;
};

/// A filled or outlined dot (hip, foot, CoM, contact marker), px.
struct Dot {
  Vec2 centre;
  double radius;
};

/// One text at its baseline's left end (or centre, see align); `box` is its conservative extent
/// (text_box), `anchor` the point it names, `leader` whether a thin line joins the box to the
/// anchor.
struct Label {
  std::string text;
  double size;
  std::string colour;
  bool bold;
  Vec2 anchor, at;
  Box box;
  bool leader = false;
  std::string align = "start";  ///< SVG text-anchor: "middle" centres the text on `at`
};

/// Width per character of a label, in em: no string the diagram writes averages wider in DejaVu
/// Sans, bold or regular (digits are 0.64 em regular and 0.70 bold, the widest capitals in
/// the labels, A, B, G and N, at most 0.84 bold; spaces and points are 0.32 to 0.38).
inline constexpr double kEmPerChar = 0.75;

/// The conservative box of text written from baseline point `at` at font size `size`: the
/// character count times kEmPerChar wide plus 1 px each side, from 0.95 em above the baseline to
/// 0.25 em below (the labels' glyphs in DejaVu Sans rise at most 0.76 em and fall 0.24 em).
Box text_box(const Vec2& at, const std::string& text, double size);

/// Everything of the diagram that labels must keep clear of, and the labels.
struct Layout {
  bool posed = false;
  double width = 0, height = 0;      ///< the drawing above the caption, px
  double x0 = 0, y1 = 0, scale = 0;  ///< the view: px = (x − x0)·scale, py = (y1 − y)·scale
  double span = 0;                   ///< the robot's largest dimension, m
  std::vector<Stroke> arrows;        ///< the weight, then the force solutions
  std::vector<Stroke> robot;         ///< legs and spine
  std::vector<Stroke> normals;       ///< contact normals (dashed)
  std::vector<Stroke> scale_bar;     ///< the length scale's three lines
  std::vector<Stroke> leaders;       ///< leaders[k] joins the k-th label that has one
  std::vector<Dot> dots;             ///< hips, feet, CoM, contact markers
  std::vector<Label> labels;         ///< A, B, G, m·g, the forces, the scale's length
};

/// The diagram's layout at `width_px`, labels placed (free_body_diagram_svg prints it).
Layout free_body_layout(const Model& model, const Analysis& analysis, int width_px);

}  // namespace footing::diagram
