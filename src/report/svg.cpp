#include "report/svg.hpp"

#include <cmath>

namespace footing::svg {

std::string escape(const std::string& s) {
  std::string o;
  for (char c : s) {
    switch (c) {
      case '<':
        o += "&lt;";
        break;
      case '>':
        o += "&gt;";
        break;
      case '&':
        o += "&amp;";
        break;
      case '"':
        o += "&quot;";
        break;
      default:
        o += c;
    }
  }
  return o;
}

Canvas::Canvas(double width, double height) : w_(width), h_(height) {}

void Canvas::line(double x1, double y1, double x2, double y2, const std::string& stroke,
                  double width, const std::string& extra) {
  body_ += fmt::format(
      R"(<line x1="{:.2f}" y1="{:.2f}" x2="{:.2f}" y2="{:.2f}" stroke="{}" stroke-width="{:.2f}" {}/>)",
      x1, y1, x2, y2, stroke, width, extra);
  body_ += '\n';
}
void Canvas::polyline(const std::string& points, const std::string& stroke, double width,
                      const std::string& extra) {
  body_ += fmt::format(
      R"(<polyline points="{}" fill="none" stroke="{}" stroke-width="{:.2f}" stroke-linejoin="round" {}/>)",
      points, stroke, width, extra);
  body_ += '\n';
}
void Canvas::polygon(const std::string& points, const std::string& fill, const std::string& stroke,
                     double width, const std::string& extra) {
  body_ += fmt::format(R"(<polygon points="{}" fill="{}" stroke="{}" stroke-width="{:.2f}" {}/>)",
                       points, fill, stroke, width, extra);
  body_ += '\n';
}
void Canvas::circle(double cx, double cy, double r, const std::string& fill,
                    const std::string& stroke, double width) {
  body_ += fmt::format(
      R"(<circle cx="{:.2f}" cy="{:.2f}" r="{:.2f}" fill="{}" stroke="{}" stroke-width="{:.2f}"/>)",
      cx, cy, r, fill, stroke, width);
  body_ += '\n';
}
void Canvas::rect(double x, double y, double w, double h, const std::string& fill,
                  const std::string& stroke, double width, const std::string& extra) {
  body_ += fmt::format(
      R"(<rect x="{:.2f}" y="{:.2f}" width="{:.2f}" height="{:.2f}" fill="{}" stroke="{}" stroke-width="{:.2f}" {}/>)",
      x, y, w, h, fill, stroke, width, extra);
  body_ += '\n';
}
void Canvas::path(const std::string& d, const std::string& fill, const std::string& stroke,
                  double width, const std::string& extra) {
  body_ += fmt::format(R"(<path d="{}" fill="{}" stroke="{}" stroke-width="{:.2f}" {}/>)", d, fill,
                       stroke, width, extra);
  body_ += '\n';
}
void Canvas::text(double x, double y, const std::string& s, double size, const std::string& fill,
                  const std::string& anchor, const std::string& extra) {
  body_ += fmt::format(
      R"(<text x="{:.2f}" y="{:.2f}" font-size="{:.1f}" fill="{}" text-anchor="{}" {}>{}</text>)",
      x, y, size, fill, anchor, extra, escape(s));
  body_ += '\n';
}
void Canvas::arrow(double x1, double y1, double x2, double y2, const std::string& colour,
                   double width) {
  const double dx = x2 - x1, dy = y2 - y1, len = std::hypot(dx, dy);
  if (len < 1e-9) return;
  const double ux = dx / len, uy = dy / len, head = std::min(len * 0.45, 5.0 + 2.5 * width);
  const double bx = x2 - ux * head, by = y2 - uy * head, hw = head * 0.45;
  line(x1, y1, bx, by, colour, width, R"(stroke-linecap="round")");
  polygon(fmt::format("{:.2f},{:.2f} {:.2f},{:.2f} {:.2f},{:.2f}", x2, y2, bx - uy * hw,
                      by + ux * hw, bx + uy * hw, by - ux * hw),
          colour, colour, 0.5);
}

std::string Canvas::str() const {
  const std::string w = width_attr_.empty() ? fmt::format("{:.0f}", w_) : width_attr_,
                    h = height_attr_.empty() ? fmt::format("{:.0f}", h_) : height_attr_;
  return fmt::format(
             R"(<svg xmlns="http://www.w3.org/2000/svg" viewBox="0 0 {} {}" width="{}" height="{}" font-family="DejaVu Sans, Helvetica, Arial, sans-serif">)",
             fmt::format("{:.{}f}", w_, width_attr_.empty() ? 0 : 2),
             fmt::format("{:.{}f}", h_, height_attr_.empty() ? 0 : 2), w, h) +
         "\n" + body_ + "</svg>\n";
}

}  // namespace footing::svg
