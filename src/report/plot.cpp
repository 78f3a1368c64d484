// Line plots and heat maps (SVG) with axes, nice ticks, labels and legends.
#include <algorithm>
#include <cmath>
#include <limits>

#include "footing/figures.hpp"
#include "footing/paper_figures.hpp"
#include "report/scales.hpp"
#include "report/svg.hpp"

namespace footing {
namespace {

constexpr const char* kBandColour = "#b7e4c7";  // the shade of a band

struct Frame {
  double left, top, width, height, x0, x1, y0, y1;
  double X(double x) const { return left + (x - x0) / (x1 - x0) * width; }
  double Y(double y) const { return top + height - (y - y0) / (y1 - y0) * height; }
};

void axes(svg::Canvas& c, const Frame& f, const std::string& title, const std::string& xl,
          const std::string& yl, bool grid) {
  c.text(f.left, f.top - 14, title, 14, "#222", "start", R"(font-weight="bold")");
  for (double t : scales::nice(f.x0, f.x1)) {
    if (t < f.x0 || t > f.x1) continue;
    if (grid) c.line(f.X(t), f.top, f.X(t), f.top + f.height, "#eeeeee", 1);
    c.line(f.X(t), f.top + f.height, f.X(t), f.top + f.height + 5, "#444", 1);
    c.text(f.X(t), f.top + f.height + 18, scales::label(t), 11, "#444", "middle");
  }
  for (double t : scales::nice(f.y0, f.y1)) {
    if (t < f.y0 || t > f.y1) continue;
    if (grid) c.line(f.left, f.Y(t), f.left + f.width, f.Y(t), "#eeeeee", 1);
    c.line(f.left - 5, f.Y(t), f.left, f.Y(t), "#444", 1);
    c.text(f.left - 8, f.Y(t) + 4, scales::label(t), 11, "#444", "end");
  }
  c.rect(f.left, f.top, f.width, f.height, "none", "#444", 1);
  c.text(f.left + f.width / 2, f.top + f.height + 36, xl, 12, "#222", "middle");
  c.text(16, f.top + f.height / 2, yl, 12, "#222", "middle",
         fmt::format(R"x(transform="rotate(-90 16 {:.1f})")x", f.top + f.height / 2));
}

}  // namespace

std::string line_plot_svg(const Plot& p, int width_px, int height_px) {
  const double W = width_px, H = height_px;
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  for (const Series& s : p.series)
    for (double y : s.y)
      if (std::isfinite(y)) lo = std::min(lo, y), hi = std::max(hi, y);
  if (!std::isfinite(lo)) lo = 0, hi = 1;
  const auto yt = scales::nice(lo, hi);
  lo = std::min(lo, yt.front());
  hi = std::max(hi, yt.back());
  const double x0 = p.x.empty() ? 0 : p.x.front(), x1 = p.x.empty() ? 1 : p.x.back();
  const std::size_t entries = p.series.size() + (p.bands_label.empty() ? 0 : 1);
  Frame f{64,          34,
          W - 64 - 16, H - 34 - 48 - 18.0 * std::ceil(static_cast<double>(entries) / 3.0),
          x0,          x1 > x0 ? x1 : x0 + 1,
          lo,          hi};
  svg::Canvas c(W, H);
  c.rect(0, 0, W, H, "#ffffff", "none", 0);
  // The bands lie under the grid and the curves.
  for (const Band& b : p.bands) {
    const double from = std::max(b.from, f.x0), to = std::min(b.to, f.x1);
    if (!(to >= from)) continue;
    // At least a hairline: an interval narrower than a pixel still shows.
    c.rect(f.X(from), f.top, std::max(f.X(to) - f.X(from), 0.75), f.height, kBandColour, "none", 0,
           R"(fill-opacity="0.55")");
  }
  axes(c, f, p.title, p.x_label, p.y_label, true);
  if (lo < 0 && hi > 0) c.line(f.left, f.Y(0), f.left + f.width, f.Y(0), "#999", 1);
  for (const Series& s : p.series) {
    std::string pts;
    const auto flush = [&] {
      if (!pts.empty()) c.polyline(pts, s.colour, 2, s.dashed ? R"(stroke-dasharray="6 4")" : "");
      pts.clear();
    };
    for (std::size_t i = 0; i < p.x.size() && i < s.y.size(); ++i) {
      if (!std::isfinite(s.y[i])) {
        flush();
        continue;
      }
      pts += fmt::format("{:.2f},{:.2f} ", f.X(p.x[i]), f.Y(s.y[i]));
    }
    flush();
  }
  if (p.marker_x)
    c.line(f.X(*p.marker_x), f.top, f.X(*p.marker_x), f.top + f.height, "#e63946", 1.5,
           R"(stroke-dasharray="3 3")");
  for (std::size_t i = 0; i < entries; ++i) {
    const double lx = f.left + static_cast<double>(i % 3) * (f.width / 3),
                 ly = H - 12 - 18.0 * static_cast<double>((entries - 1) / 3 - i / 3);
    if (i == p.series.size()) {
      c.rect(lx, ly - 10, 22, 12, kBandColour, "none", 0, R"(fill-opacity="0.55")");
      c.text(lx + 28, ly, p.bands_label, 11);
      continue;
    }
    c.line(lx, ly - 4, lx + 22, ly - 4, p.series[i].colour, 3,
           p.series[i].dashed ? R"(stroke-dasharray="6 4")" : "");
    c.text(lx + 28, ly, p.series[i].label, 11);
  }
  return c.str();
}

std::string heat_map_svg(const HeatMap& m, int width_px, int height_px) {
  const double W = width_px, H = height_px;
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  for (const auto& row : m.v)
    for (double z : row)
      if (std::isfinite(z)) lo = std::min(lo, z), hi = std::max(hi, z);
  if (!std::isfinite(lo)) lo = 0, hi = 1;
  if (!(hi > lo)) hi = lo + 1;
  const double x0 = m.x.front(), x1 = m.x.size() > 1 ? m.x.back() : x0 + 1;
  const double y0 = m.y.front(), y1 = m.y.size() > 1 ? m.y.back() : y0 + 1;
  Frame f{70, 34, W - 70 - 90, H - 34 - 50, x0, x1, y0, y1};
  svg::Canvas c(W, H);
  c.rect(0, 0, W, H, "#ffffff", "none", 0);
  const auto colour = [&](double z) { return scales::viridis((z - lo) / (hi - lo)); };
  const double cw = f.width / static_cast<double>(m.x.size()),
               ch = f.height / static_cast<double>(m.y.size());
  for (std::size_t r = 0; r < m.y.size(); ++r)
    for (std::size_t k = 0; k < m.x.size(); ++k) {
      const double z = m.v[r][k];
      c.rect(f.left + static_cast<double>(k) * cw,
             f.top + f.height - static_cast<double>(r + 1) * ch, cw + 0.3, ch + 0.3,
             std::isfinite(z) ? colour(z) : "#d9d9d9", "none", 0);
    }
  // Axes over cell centres' range.
  Frame fa = f;
  fa.x0 = x0 - (x1 - x0) / (2.0 * std::max<double>(1, static_cast<double>(m.x.size()) - 1));
  fa.x1 = x1 + (x1 - x0) / (2.0 * std::max<double>(1, static_cast<double>(m.x.size()) - 1));
  fa.y0 = y0 - (y1 - y0) / (2.0 * std::max<double>(1, static_cast<double>(m.y.size()) - 1));
  fa.y1 = y1 + (y1 - y0) / (2.0 * std::max<double>(1, static_cast<double>(m.y.size()) - 1));
  axes(c, fa, m.title, m.x_label, m.y_label, false);
  if (m.contour_level) {
    // White over a dark halo: it reads on both ends of the ramp.
    const auto segments = contour(m.x, m.y, m.v, *m.contour_level);
    struct Pass {
      const char *role, *colour;
      double width;
    };
    for (const Pass& pass : {Pass{"contour-halo", "#222222", 3.5}, Pass{"contour", "#ffffff", 1.8}})
      for (const ContourSegment& s : segments)
        c.line(fa.X(s.x0), fa.Y(s.y0), fa.X(s.x1), fa.Y(s.y1), pass.colour, pass.width,
               fmt::format(R"(class="{}" stroke-linecap="round")", pass.role));
  }
  // Colour bar.
  const double bx = f.left + f.width + 18, bw = 16;
  for (int i = 0; i < 64; ++i) {
    const double z = lo + (hi - lo) * (i + 0.5) / 64;
    c.rect(bx, f.top + f.height * (1 - (i + 1) / 64.0), bw, f.height / 64 + 0.5, colour(z), "none",
           0);
  }
  c.rect(bx, f.top, bw, f.height, "none", "#444", 1);
  for (double t : scales::nice(lo, hi, 5)) {
    if (t < lo || t > hi) continue;
    const double y = f.top + f.height * (1 - (t - lo) / (hi - lo));
    c.line(bx + bw, y, bx + bw + 4, y, "#444", 1);
    c.text(bx + bw + 6, y + 4, scales::label(t), 10, "#444");
  }
  c.text(bx, f.top - 8, m.value_label, 11, "#222");
  if (m.contour_level && *m.contour_level >= lo && *m.contour_level <= hi) {
    const double y = f.top + f.height * (1 - (*m.contour_level - lo) / (hi - lo));
    c.line(bx - 3, y, bx + bw + 3, y, "#222222", 2, R"(class="colour-bar-level")");
  }
  if (m.contour_level) {  // its legend on the right, clear of the centred axis label
    const double lx = f.left + f.width - 150;
    c.line(lx, H - 13, lx + 22, H - 13, "#222222", 3.5);
    c.line(lx, H - 13, lx + 22, H - 13, "#ffffff", 1.8);
    c.text(lx + 28, H - 9, m.contour_label, 10, "#555");
  }
  c.rect(f.left, H - 18, 10, 10, "#d9d9d9", "#999", 0.5);
  c.text(f.left + 14, H - 9, "no pose, or no value", 10, "#555");
  return c.str();
}

}  // namespace footing
