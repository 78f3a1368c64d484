// The free-body diagram's labels: over every example at its own q and at other q, no label's box
// meets another label's box, an arrow, another label's leader or the length scale, and every box
// lies inside the drawing. Boxes are estimated here from each label's text and font size, and the
// SVG is checked to print exactly the laid-out labels and arrows.
#include <fmt/format.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <regex>
#include <string>
#include <vector>

#include "footing/analysis.hpp"
#include "footing/figures.hpp"
#include "report/diagram_layout.hpp"
#include "support/examples.hpp"

namespace {

using footing::Vec2;
using footing::diagram::Layout;
using footing::diagram::Stroke;

// A DejaVu Sans glyph is at most 0.84 em wide among the characters the labels use (bold N), most
// are 0.64 to 0.70 em (digits): 0.75 em a character, plus a 1 px margin, bounds every label.
constexpr double kEmPerChar = 0.75;
constexpr double kAscent = 0.95, kDescent = 0.25;  // em; the glyphs reach 0.76 and 0.24

struct Rect {
  double x0, y0, x1, y1;
};

std::size_t characters(const std::string& s) {
  std::size_t n = 0;
  for (const char ch : s) n += (static_cast<unsigned char>(ch) & 0xC0) != 0x80;
  return n;
}

// The text's extent on the page: from its baseline point and text-anchor.
Rect estimated_box(const footing::diagram::Label& lb) {
  const double w = kEmPerChar * lb.size * static_cast<double>(characters(lb.text)) + 2;
  const double x0 = lb.align == "middle" ? lb.at.x() - w / 2 : lb.at.x() - 1;
  return {x0, lb.at.y() - kAscent * lb.size, x0 + w, lb.at.y() + kDescent * lb.size};
}

bool boxes_meet(const Rect& a, const Rect& b) {
  return a.x0 < b.x1 && b.x0 < a.x1 && a.y0 < b.y1 && b.y0 < a.y1;
}

// Whether segment a–b enters the box grown by `grow` on every side (Liang–Barsky clipping).
bool segment_meets(const Rect& r, const Vec2& a, const Vec2& b, double grow) {
  const Rect g{r.x0 - grow, r.y0 - grow, r.x1 + grow, r.y1 + grow};
  const Vec2 d = b - a;
  double t0 = 0, t1 = 1;
  const double p[4] = {-d.x(), d.x(), -d.y(), d.y()};
  const double q[4] = {a.x() - g.x0, g.x1 - a.x(), a.y() - g.y0, g.y1 - a.y()};
  for (int k = 0; k < 4; ++k) {
    if (p[k] == 0) {
      if (q[k] < 0) return false;
      continue;
    }
    const double t = q[k] / p[k];
    if (p[k] < 0) t0 = std::max(t0, t);
    if (p[k] > 0) t1 = std::min(t1, t);
    if (t0 > t1) return false;
  }
  return true;
}

// The problems of one layout, one line each.
std::vector<std::string> problems(const Layout& l) {
  std::vector<std::string> out;
  std::vector<Rect> boxes;
  for (const auto& lb : l.labels) boxes.push_back(estimated_box(lb));
  std::vector<int> leader_of(l.labels.size(), -1);
  for (std::size_t i = 0, k = 0; i < l.labels.size(); ++i)
    if (l.labels[i].leader) leader_of[i] = static_cast<int>(k++);
  for (std::size_t i = 0; i < boxes.size(); ++i) {
    const std::string name = "label '" + l.labels[i].text + "'";
    const Rect& b = boxes[i];
    if (b.x0 < 0 || b.y0 < 0 || b.x1 > l.width || b.y1 > l.height)
      out.push_back(name + " leaves the drawing");
    for (std::size_t j = i + 1; j < boxes.size(); ++j)
      if (boxes_meet(b, boxes[j])) out.push_back(name + " meets label '" + l.labels[j].text + "'");
    for (const Stroke& s : l.arrows)
      if (segment_meets(b, s.a, s.b, s.reach)) out.push_back(name + " meets an arrow");
    for (const Stroke& s : l.robot)
      if (segment_meets(b, s.a, s.b, s.reach)) out.push_back(name + " meets the robot");
    for (const Stroke& s : l.normals)
      if (segment_meets(b, s.a, s.b, s.reach)) out.push_back(name + " meets a normal");
    for (const auto& dot : l.dots)
      if (segment_meets(b, dot.centre, dot.centre, dot.radius))
        out.push_back(name + " covers a hip, a foot, G or a contact marker");
    for (const Stroke& s : l.scale_bar)
      if (segment_meets(b, s.a, s.b, s.reach)) out.push_back(name + " meets the length scale");
    for (std::size_t k = 0; k < l.leaders.size(); ++k)
      if (static_cast<int>(k) != leader_of[i] &&
          segment_meets(b, l.leaders[k].a, l.leaders[k].b, l.leaders[k].reach))
        out.push_back(name + " meets another label's leader");
  }
  return out;
}

// The SVG prints the layout: one <text> per label at its place, one arrow head per arrow.
void expect_svg_prints(const std::string& svg, const Layout& l, const std::string& where) {
  std::vector<std::string> texts;
  const std::regex text_re(R"re(<text x="([-0-9.]+)" y="([-0-9.]+)"[^>]*>([^<]*)</text>)re");
  for (std::sregex_iterator it(svg.begin(), svg.end(), text_re), end; it != end; ++it)
    if (std::stod((*it)[2].str()) <= l.height) texts.push_back((*it)[0].str());
  ASSERT_EQ(texts.size(), l.labels.size()) << where;
  for (const auto& lb : l.labels) {
    const std::string head = fmt::format(R"(<text x="{:.2f}" y="{:.2f}")", lb.at.x(), lb.at.y());
    const bool found = std::any_of(texts.begin(), texts.end(), [&](const std::string& t) {
      return t.starts_with(head) && t.ends_with(">" + lb.text + "</text>");
    });
    EXPECT_TRUE(found) << where << ": no <text> for label '" << lb.text << "'";
  }
  for (const Stroke& s : l.arrows)
    EXPECT_NE(svg.find(fmt::format(R"(<polygon points="{:.2f},{:.2f} )", s.b.x(), s.b.y())),
              std::string::npos)
        << where << ": no arrow head at an arrow's tip";
}

TEST(DiagramLabels, NoLabelMeetsAnotherLabelOrAnArrowInAnyExample) {
  int drawn = 0, with_two_normals = 0;
  footing::test::for_each_example([&](const auto& path, const auto& sc, const auto& model) {
    footing::Workspace ws;
    // The scenario's q, others across a period of the terrains, and x = 0, 0.1, 0.2, 0.4 m:
    // vertices of the zig-zags and the step's foot (a tip on a vertex has two normals).
    std::vector<double> qs = {0.0, 0.1, 0.2, 0.4};
    for (const double dq : {0.0, -0.13, -0.05, 0.04, 0.11, 0.23, 0.35}) qs.push_back(sc.q + dq);
    for (const double q : qs) {
      const footing::Analysis a = footing::analyze(model, ws, q);
      if (a.pose.status != footing::PoseStatus::ok) continue;
      for (const int width : {820, 760}) {
        const Layout l = footing::diagram::free_body_layout(model, a, width);
        const std::string where =
            fmt::format("{} at q = {:g} m, {} px", path.filename().string(), q, width);
        for (const std::string& p : problems(l)) ADD_FAILURE() << where << ": " << p;
        expect_svg_prints(footing::free_body_diagram_svg(model, a, width), l, where);
        ++drawn;
        with_two_normals += l.normals.size() > 2;
      }
    }
  });
  EXPECT_GT(drawn, 100);
  EXPECT_GT(with_two_normals, 0);  // a tip on a vertex was among the poses
}

}  // namespace
