// The free-body diagram of one pose (SVG).
#include <algorithm>
#include <cmath>

#include "footing/figures.hpp"
#include "footing/output.hpp"
#include "report/svg.hpp"

namespace footing {
namespace {

constexpr double kDeg = 180.0 / std::numbers::pi;
const char* kTerrainFill = "#efe6d5";
const char* kTerrainLine = "#8a6d3b";
const char* kSpine = "#1d3557";
const char* kLeg = "#457b9d";
const char* kCone = "#2a9d8f";
const char* kVertical = "#e76f51";
const char* kMuStar = "#9b2226";
const char* kWeight = "#333333";

struct View {
  double x0, y1, scale, top;
  double X(double x) const { return (x - x0) * scale; }
  double Y(double y) const { return top + (y1 - y) * scale; }
};

std::string fmt_force(const Vec2& f) { return fmt::format("{:.3g} N", f.norm()); }

}  // namespace

std::string free_body_diagram_svg(const Model& model, const Analysis& a, int width_px) {
  const Pose& p = a.pose;
  const double W = width_px;
  const double caption = 120;
  if (p.status != PoseStatus::ok) {
    svg::Canvas c(W, 160);
    c.text(W / 2, 80, "No pose: " + describe(p), 16, "#9b2226", "middle");
    return c.str();
  }
  const Robot& r = model.robot;
  const double span =
      std::max({r.spine_length(), r.tip_distance(), r.leg_length(kFootA), r.leg_length(kFootB)});
  // Forces are drawn at a common scale: the weight is 0.4 span long.
  const double fscale = 0.4 * span / model.weight();
  std::vector<Vec2> pts = {
      p.feet_W[0],          p.feet_W[1], p.hips_W[0],
      p.hips_W[1],          p.com_W,     p.com_W + Vec2(0, -model.weight() * fscale),
      p.contacts[1].point_W};
  const Statics* st = a.statics ? &*a.statics : nullptr;
  const auto add_forces = [&](const std::optional<std::array<Vec2, 2>>& f) {
    if (!f) return;
    pts.push_back(p.contacts[0].point_W + (*f)[0] * fscale);
    pts.push_back(p.contacts[1].point_W + (*f)[1] * fscale);
  };
  if (st) {
    if (st->vertical_defined) add_forces(st->particular);
    add_forces(st->mu_star_forces);
  }
  double xmin = pts[0].x(), xmax = xmin, ymin = pts[0].y(), ymax = ymin;
  for (const Vec2& q : pts) {  // NOLINT: q is a point here
    xmin = std::min(xmin, q.x()), xmax = std::max(xmax, q.x());
    ymin = std::min(ymin, q.y()), ymax = std::max(ymax, q.y());
  }
  const double pad = 0.18 * std::max(xmax - xmin, ymax - ymin);
  xmin -= pad, xmax += pad, ymin -= pad, ymax += pad;
  const double scale = W / (xmax - xmin);
  const double H_draw = std::clamp((ymax - ymin) * scale, 320.0, 720.0);
  ymax = ymin + H_draw / scale;  // extra room goes above
  const View v{xmin, ymax, scale, 0};
  svg::Canvas c(W, H_draw + caption);
  c.rect(0, 0, W, H_draw + caption, "#ffffff", "none", 0);

  // Terrain: the outline closed down to the bottom of the view.
  const auto outline_pts = outline(*model.terrain, xmin, xmax, (xmax - xmin) / 600);
  std::string poly;
  if (!outline_pts.empty()) {
    poly += fmt::format("{:.2f},{:.2f} ", v.X(outline_pts.front().x()), H_draw);
    for (const Vec2& q : outline_pts)
      poly += fmt::format("{:.2f},{:.2f} ", v.X(q.x()), std::min(v.Y(q.y()), H_draw));
    poly += fmt::format("{:.2f},{:.2f}", v.X(outline_pts.back().x()), H_draw);
    c.polygon(poly, kTerrainFill, kTerrainLine, 2);
  }

  // Friction cones at the configured μ.
  if (st) {
    for (int i = 0; i < 2; ++i) {
      const ContactCone cone = contact_cone(p.contacts[i], st->mu[i]);
      const Vec2 o = p.contacts[i].point_W;
      const double L = 0.22 * span;
      if (cone.shape == ConeShape::plane) {
        c.circle(v.X(o.x()), v.Y(o.y()), L * scale, kCone, "none", 0);
        continue;
      }
      const Vec2 e1 = o + cone.lo * L, e2 = o + cone.hi * L;
      const int large = cone.opening > std::numbers::pi ? 1 : 0;
      c.path(fmt::format("M {:.2f} {:.2f} L {:.2f} {:.2f} A {:.2f} {:.2f} 0 {} 0 {:.2f} {:.2f} Z",
                         v.X(o.x()), v.Y(o.y()), v.X(e1.x()), v.Y(e1.y()), L * scale, L * scale,
                         large, v.X(e2.x()), v.Y(e2.y())),
             kCone, kCone, 1, R"(fill-opacity="0.16" stroke-opacity="0.7")");
    }
  }
  // Contact normals.
  for (const Contact& ct : p.contacts) {
    for (int k = 0; k < ct.normal_count; ++k) {
      const Vec2 o = ct.point_W, e = o + ct.normals_W[k] * (0.16 * span);
      c.line(v.X(o.x()), v.Y(o.y()), v.X(e.x()), v.Y(e.y()), "#6c757d", 1.2,
             R"(stroke-dasharray="4 3")");
    }
  }
  // The robot.
  const auto seg = [&](const Vec2& a1, const Vec2& b1, const char* col, double w) {
    c.line(v.X(a1.x()), v.Y(a1.y()), v.X(b1.x()), v.Y(b1.y()), col, w, R"(stroke-linecap="round")");
  };
  seg(p.feet_W[0], p.hips_W[0], kLeg, 4);
  seg(p.feet_W[1], p.hips_W[1], kLeg, 4);
  seg(p.hips_W[0], p.hips_W[1], kSpine, 6);
  for (const Vec2& h : p.hips_W) c.circle(v.X(h.x()), v.Y(h.y()), 4.5, "#ffffff", kSpine, 2);
  for (const Vec2& f : p.feet_W) c.circle(v.X(f.x()), v.Y(f.y()), 3.5, kSpine, kSpine, 1);
  c.text(v.X(p.feet_W[0].x()) - 8, v.Y(p.feet_W[0].y()) + 16, "A", 13, kSpine, "end",
         R"(font-weight="bold")");
  c.text(v.X(p.feet_W[1].x()) + 8, v.Y(p.feet_W[1].y()) + 16, "B", 13, kSpine, "start",
         R"(font-weight="bold")");
  for (const Contact& ct : p.contacts)
    if (ct.feature != Feature::A_tip && ct.feature != Feature::B_tip)
      c.circle(v.X(ct.point_W.x()), v.Y(ct.point_W.y()), 4, kMuStar, "#ffffff", 1.5);

  // CoM and weight.
  const Vec2 g = p.com_W, gw = g + Vec2(0, -model.weight() * fscale);
  c.arrow(v.X(g.x()), v.Y(g.y()), v.X(gw.x()), v.Y(gw.y()), kWeight, 2.2);
  c.circle(v.X(g.x()), v.Y(g.y()), 6, "#ffffff", kWeight, 1.8);
  c.path(fmt::format("M {0:.2f} {1:.2f} L {2:.2f} {1:.2f} A 6 6 0 0 1 {0:.2f} {3:.2f} Z M {0:.2f} "
                     "{1:.2f} L {4:.2f} {1:.2f} A 6 6 0 0 1 {0:.2f} {5:.2f} Z",
                     v.X(g.x()), v.Y(g.y()), v.X(g.x()) + 6, v.Y(g.y()) + 6, v.X(g.x()) - 6,
                     v.Y(g.y()) - 6),
         kWeight, "none", 0);
  c.text(v.X(gw.x()) + 8, v.Y(gw.y()), fmt::format("m·g = {:.3g} N", model.weight()), 12, kWeight);
  c.text(v.X(g.x()) + 9, v.Y(g.y()) - 8, "G", 13, kWeight, "start", R"(font-weight="bold")");

  // Force solutions.
  const auto draw_forces = [&](const std::array<Vec2, 2>& f, const char* col, double dy) {
    for (int i = 0; i < 2; ++i) {
      const Vec2 o = p.contacts[i].point_W, e = o + f[i] * fscale;
      c.arrow(v.X(o.x()), v.Y(o.y()), v.X(e.x()), v.Y(e.y()), col, 2.6);
      c.text(v.X(e.x()) + 6, v.Y(e.y()) + dy, fmt_force(f[i]), 12, col, "start",
             R"(font-weight="bold")");
    }
  };
  if (st && st->vertical_defined && st->particular) draw_forces(*st->particular, kVertical, -4);
  if (st && st->mu_star_forces) draw_forces(*st->mu_star_forces, kMuStar, 12);

  // Length and force scales (bottom right of the drawing).
  const double bar = std::pow(10.0, std::floor(std::log10(span / 2)));
  const double bx = W - 20 - bar * scale, by = H_draw - 18;
  c.line(bx, by, bx + bar * scale, by, "#222", 2);
  c.line(bx, by - 4, bx, by + 4, "#222", 2);
  c.line(bx + bar * scale, by - 4, bx + bar * scale, by + 4, "#222", 2);
  c.text(bx + bar * scale / 2, by - 7, fmt::format("{:g} m", bar), 12, "#222", "middle");

  // Legend: one row under the caption's numbers.
  struct Item {
    const char* colour;
    std::string label;
  };
  std::vector<Item> items = {{kSpine, "robot"}, {kWeight, "weight at G"}, {"#6c757d", "normals"}};
  if (st) items.push_back({kCone, fmt::format("friction cones at μ = {:.3g}", st->mu[0])});
  if (st && st->vertical_defined) items.push_back({kVertical, "vertical solution"});
  if (st && st->mu_star_forces) items.push_back({kMuStar, "μ* solution"});
  double lx = 12;
  const double ly = H_draw + caption - 30;
  for (const Item& it : items) {
    c.line(lx, ly - 4, lx + 22, ly - 4, it.colour, 4, R"(stroke-linecap="round")");
    c.text(lx + 28, ly, it.label, 12);
    lx += 44 + 6.4 * static_cast<double>(it.label.size());
  }

  // Caption: the numbers.
  const double cy = H_draw + 22;
  c.line(0, H_draw, W, H_draw, "#dddddd", 1);
  c.text(12, cy,
         fmt::format("{}  ·  q = {:g} m  ·  β = {:.4f}°  ·  second contact: {}{}",
                     describe(*model.terrain), p.q, p.pitch * kDeg,
                     to_string(p.contacts[1].feature), p.body_contact ? " (body touches)" : ""),
         13, "#222", "start", R"(font-weight="bold")");
  if (st) {
    const auto o = [](const std::optional<double>& x, const char* unit) {
      return x ? fmt::format("{:.4g}{}", *x, unit) : std::string("none");
    };
    const std::string lam =
        st->interval_empty
            ? "empty"
            : fmt::format("[{}, {}] N",
                          st->lambda_lo ? fmt::format("{:.4g}", *st->lambda_lo) : "−∞",
                          st->lambda_hi ? fmt::format("{:.4g}", *st->lambda_hi) : "+∞");
    c.text(
        12, cy + 22,
        fmt::format("μ* = {}  ·  the vertical solution needs μ ≥ {}  ·  holds at μ = {:.3g}: {}  · "
                    " λ interval {}",
                    st->mu_star ? fmt::format("{:.4g}", (*st->mu_star)[0]) : "none",
                    o(st->vertical_mu_required, ""), st->mu[0], st->feasible ? "yes" : "no", lam),
        13);
    c.text(
        12, cy + 44,
        fmt::format(
            "margin of x_G: {}  ·  critical tilt: down {}, up {}",
            st->margin
                ? (std::isinf(*st->margin) ? "unbounded" : fmt::format("{:.4g} m", *st->margin))
                : "none",
            st->critical_tilt_down ? fmt::format("{:.2f}°", *st->critical_tilt_down * kDeg) : "-",
            st->critical_tilt_up ? fmt::format("{:.2f}°", *st->critical_tilt_up * kDeg) : "-"),
        13);
  }
  c.text(12, cy + 90,
         "Forces are those the terrain exerts on the robot, drawn to the scale of the weight "
         "arrow; λ > 0 squeezes the robot.",
         11, "#666");
  return c.str();
}

}  // namespace footing
