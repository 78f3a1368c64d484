// The free-body diagram of one pose: its layout in pixels, labels placed clear of the marks, then
// the SVG.
#include <algorithm>
#include <cmath>
#include <utility>

#include "footing/figures.hpp"
#include "footing/output.hpp"
#include "report/diagram_layout.hpp"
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
const char* kNormal = "#6c757d";
const char* kScale = "#222";
constexpr double kCaption = 120;  // px under the drawing: numbers and legend
constexpr double kClear = 2;      // px kept between a label and any other mark

}  // namespace

namespace diagram {
namespace {

std::string fmt_force(const Vec2& f) { return fmt::format("{:.3g} N", f.norm()); }

double cross(const Vec2& u, const Vec2& w) { return u.x() * w.y() - u.y() * w.x(); }

// Whether segments a–b and c–d cross at a point inside both.
bool segments_cross(const Vec2& a, const Vec2& b, const Vec2& c, const Vec2& d) {
  const double d1 = cross(b - a, c - a), d2 = cross(b - a, d - a);
  const double d3 = cross(d - c, a - c), d4 = cross(d - c, b - c);
  return ((d1 > 0) != (d2 > 0)) && ((d3 > 0) != (d4 > 0));
}

// Distance from box b to the segment a–c (0 when they meet).
double distance(const Box& b, const Vec2& a, const Vec2& c) {
  const auto inside = [&](const Vec2& p) {
    return p.x() >= b.x0 && p.x() <= b.x1 && p.y() >= b.y0 && p.y() <= b.y1;
  };
  if (inside(a) || inside(c)) return 0;
  const auto point_segment = [](const Vec2& p, const Vec2& s0, const Vec2& s1) {
    const Vec2 d = s1 - s0;
    const double l2 = d.squaredNorm();
    const double t = l2 > 0 ? std::clamp((p - s0).dot(d) / l2, 0.0, 1.0) : 0.0;
    return (s0 + t * d - p).norm();
  };
  const Vec2 corner[4] = {{b.x0, b.y0}, {b.x1, b.y0}, {b.x1, b.y1}, {b.x0, b.y1}};
  double d = std::numeric_limits<double>::infinity();
  for (int k = 0; k < 4; ++k) {
    const Vec2 &p = corner[k], &q = corner[(k + 1) % 4];
    if (segments_cross(p, q, a, c)) return 0;
    d = std::min({d, point_segment(p, a, c), point_segment(a, p, q), point_segment(c, p, q)});
  }
  return d;
}

bool overlap(const Box& a, const Box& b, double gap) {
  return a.x0 < b.x1 + gap && b.x0 < a.x1 + gap && a.y0 < b.y1 + gap && b.y0 < a.y1 + gap;
}

Vec2 nearest_in(const Box& b, const Vec2& p) {
  return {std::clamp(p.x(), b.x0, b.x1), std::clamp(p.y(), b.y0, b.y1)};
}

std::size_t code_points(const std::string& s) {
  return static_cast<std::size_t>(
      std::count_if(s.begin(), s.end(), [](char ch) { return (ch & 0xC0) != 0x80; }));
}

// Places labels one at a time where they cover no other label, arrow, leader or the scale bar,
// and, where possible, none of the robot, the normals or the terrain's outline: candidates on
// rings ever farther from the anchor, the nearest clear one taken, a leader drawn when it is far.
class Placer {
 public:
  Placer(Layout& layout, std::vector<Stroke> outline) : l_(layout), outline_(std::move(outline)) {}

  void place(std::string text, double size, const char* colour, bool bold, const Vec2& anchor,
             const Vec2& prefer) {
    const Box unit = text_box({0, 0}, text, size);
    const double hw = (unit.x1 - unit.x0) / 2, hh = (unit.y1 - unit.y0) / 2;
    constexpr double kRings[] = {4, 7, 11, 16, 22, 30, 40, 52, 66, 82, 100, 125, 155, 190};
    constexpr int kAngles = 32;
    const Vec2 u0 = prefer.normalized();
    double best = std::numeric_limits<double>::infinity();
    Box chosen{};
    double chosen_ring = 0;
    for (const double d : kRings) {
      for (int k = 0; k < kAngles; ++k) {
        const double th = 2 * std::numbers::pi * k / kAngles;
        const Vec2 u(std::cos(th), std::sin(th));
        const Vec2 c = anchor + Vec2(u.x() * (hw + d), u.y() * (hh + d));
        const Box b{c.x() - hw, c.y() - hh, c.x() + hw, c.y() + hh};
        const double cost = d + 6 * (1 - u.dot(u0)) + penalty(b, anchor, d > kLeaderRing);
        if (cost < best) best = cost, chosen = b, chosen_ring = d;
      }
      if (best < kSoft) break;  // a clear place on this ring: no farther ring is nearer
    }
    Label lb{std::move(text), size,
             colour,          bold,
             anchor,          Vec2(chosen.x0 - unit.x0, chosen.y0 - unit.y0),
             chosen,          chosen_ring > kLeaderRing};
    if (lb.leader) l_.leaders.push_back({anchor, nearest_in(chosen, anchor), colour, 1, 0.5});
    l_.labels.push_back(std::move(lb));
  }

 private:
  static constexpr double kHard = 1e6, kSoft = 1e3, kLeaderRing = 12;

  // Cost of box b beyond its distance: kHard per mark it must not touch, kSoft per mark it
  // should not.
  double penalty(const Box& b, const Vec2& anchor, bool leader) const {
    double p = 0;
    if (b.x0 < kClear || b.y0 < kClear || b.x1 > l_.width - kClear || b.y1 > l_.height - kClear)
      p += kHard;
    for (const Label& o : l_.labels) p += overlap(b, o.box, kClear) ? kHard : 0;
    // A capsule's reach, with room for the test's square inflation of it.
    const auto hits = [&](const Stroke& s) {
      const double m = 1.5 * s.reach + kClear;
      const Box sb{std::min(s.a.x(), s.b.x()), std::min(s.a.y(), s.b.y()),
                   std::max(s.a.x(), s.b.x()), std::max(s.a.y(), s.b.y())};
      return overlap(b, sb, m) && distance(b, s.a, s.b) < m;  // the cheap test first
    };
    for (const std::vector<Stroke>* set : {&l_.arrows, &l_.leaders, &l_.scale_bar})
      for (const Stroke& s : *set) p += hits(s) ? kHard : 0;
    for (const std::vector<Stroke>* set :
         {&std::as_const(l_.robot), &std::as_const(l_.normals), &outline_})
      for (const Stroke& s : *set) p += hits(s) ? kSoft : 0;
    for (const Dot& dt : l_.dots) {
      const Vec2 n = nearest_in(b, dt.centre);
      p += (n - dt.centre).norm() < dt.radius + kClear ? kSoft : 0;
    }
    if (leader) {
      const Vec2 e = nearest_in(b, anchor);
      for (const Label& o : l_.labels) p += distance(o.box, anchor, e) < kClear ? kHard : 0;
      for (const Stroke& s : l_.arrows) p += segments_cross(anchor, e, s.a, s.b) ? kSoft : 0;
    }
    return p;
  }

  Layout& l_;
  std::vector<Stroke> outline_;
};

}  // namespace

Box text_box(const Vec2& at, const std::string& text, double size) {
  const double w = kEmPerChar * size * static_cast<double>(code_points(text));
  return {at.x() - 1, at.y() - 0.95 * size, at.x() + w + 1, at.y() + 0.25 * size};
}

Layout free_body_layout(const Model& model, const Analysis& a, int width_px) {
  Layout l;
  const Pose& p = a.pose;
  l.width = width_px;
  if (p.status != PoseStatus::ok) return l;
  l.posed = true;
  const double W = width_px;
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
  l.height = H_draw, l.x0 = xmin, l.y1 = ymax, l.scale = scale, l.span = span;
  const auto px = [&](const Vec2& w) {
    return Vec2((w.x() - xmin) * scale, (ymax - w.y()) * scale);
  };

  for (const Contact& ct : p.contacts)
    for (int k = 0; k < ct.normal_count; ++k)
      l.normals.push_back(
          {px(ct.point_W), px(ct.point_W + ct.normals_W[k] * (0.16 * span)), kNormal, 1.2, 0.6});
  l.robot = {{px(p.feet_W[0]), px(p.hips_W[0]), kLeg, 4, 2},
             {px(p.feet_W[1]), px(p.hips_W[1]), kLeg, 4, 2},
             {px(p.hips_W[0]), px(p.hips_W[1]), kSpine, 6, 3}};
  for (const Vec2& h : p.hips_W) l.dots.push_back({px(h), 5.5});
  for (const Vec2& f : p.feet_W) l.dots.push_back({px(f), 4});
  for (const Contact& ct : p.contacts)
    if (ct.feature != Feature::A_tip && ct.feature != Feature::B_tip)
      l.dots.push_back({px(ct.point_W), 4.75});
  const Vec2 g = px(p.com_W), gw = px(p.com_W + Vec2(0, -model.weight() * fscale));
  l.dots.push_back({g, 6.9});
  // An arrow's ink reaches half its head's width from the centre line (svg::Canvas::arrow).
  const auto arrow = [&](const Vec2& o, const Vec2& e, const char* col, double w) {
    const double head = std::min((e - o).norm() * 0.45, 5.0 + 2.5 * w);
    l.arrows.push_back({o, e, col, w, std::max(w / 2, head * 0.45)});
  };
  arrow(g, gw, kWeight, 2.2);
  struct Force {
    Vec2 tip, along;
    std::string text;
    const char* colour;
  };
  std::vector<Force> forces;
  const auto add_arrows = [&](const std::array<Vec2, 2>& f, const char* col) {
    for (int i = 0; i < 2; ++i) {
      const Vec2 o = px(p.contacts[i].point_W), e = px(p.contacts[i].point_W + f[i] * fscale);
      arrow(o, e, col, 2.6);
      forces.push_back({e, e - o, fmt_force(f[i]), col});
    }
  };
  if (st && st->vertical_defined && st->particular) add_arrows(*st->particular, kVertical);
  if (st && st->mu_star_forces) add_arrows(*st->mu_star_forces, kMuStar);

  // The length scale, bottom right; its label is fixed.
  const double bar = std::pow(10.0, std::floor(std::log10(span / 2)));
  const double bx = W - 20 - bar * scale, by = H_draw - 18;
  l.scale_bar = {{{bx, by}, {bx + bar * scale, by}, kScale, 2, 1},
                 {{bx, by - 4}, {bx, by + 4}, kScale, 2, 1},
                 {{bx + bar * scale, by - 4}, {bx + bar * scale, by + 4}, kScale, 2, 1}};
  const std::string bar_text = fmt::format("{:g} m", bar);
  const Box bar_box = text_box({0, 0}, bar_text, 12);
  const Vec2 bar_at(bx + bar * scale / 2, by - 7);
  const double half = (bar_box.x1 - bar_box.x0) / 2;
  l.labels.push_back(
      {bar_text,
       12,
       kScale,
       false,
       bar_at,
       bar_at,
       {bar_at.x() - half, bar_at.y() + bar_box.y0, bar_at.x() + half, bar_at.y() + bar_box.y1},
       false,
       "middle"});

  // The terrain's outline, to keep labels off its line where they can be.
  std::vector<Stroke> outline_strokes;
  const auto ol = outline(*model.terrain, xmin, xmax, (xmax - xmin) / 120);
  for (std::size_t k = 1; k < ol.size(); ++k)
    outline_strokes.push_back({px(ol[k - 1]), px(ol[k]), kTerrainLine, 2, 1});
  Placer placer(l, std::move(outline_strokes));
  placer.place("A", 13, kSpine, true, px(p.feet_W[0]), {-1, 1});
  placer.place("B", 13, kSpine, true, px(p.feet_W[1]), {1, 1});
  placer.place("G", 13, kWeight, true, g, {1, -1});
  placer.place(fmt::format("m·g = {:.3g} N", model.weight()), 12, kWeight, false, gw, {1, 0});
  for (const Force& f : forces) placer.place(f.text, 12, f.colour, true, f.tip, f.along);
  return l;
}

}  // namespace diagram

std::string free_body_diagram_svg(const Model& model, const Analysis& a, int width_px) {
  const diagram::Layout l = diagram::free_body_layout(model, a, width_px);
  const Pose& p = a.pose;
  const double W = width_px;
  const double caption = kCaption;
  if (!l.posed) {
    svg::Canvas c(W, 160);
    c.text(W / 2, 80, "No pose: " + describe(p), 16, "#9b2226", "middle");
    return c.str();
  }
  const Statics* st = a.statics ? &*a.statics : nullptr;
  const double H_draw = l.height, span = l.span, scale = l.scale, xmin = l.x0,
               xmax = l.x0 + W / scale;
  const auto X = [&](double x) { return (x - l.x0) * scale; };
  const auto Y = [&](double y) { return (l.y1 - y) * scale; };
  svg::Canvas c(W, H_draw + caption);
  c.rect(0, 0, W, H_draw + caption, "#ffffff", "none", 0);

  // Terrain: the outline closed down to the bottom of the view.
  const auto outline_pts = outline(*model.terrain, xmin, xmax, (xmax - xmin) / 600);
  std::string poly;
  if (!outline_pts.empty()) {
    poly += fmt::format("{:.2f},{:.2f} ", X(outline_pts.front().x()), H_draw);
    for (const Vec2& q : outline_pts)
      poly += fmt::format("{:.2f},{:.2f} ", X(q.x()), std::min(Y(q.y()), H_draw));
    poly += fmt::format("{:.2f},{:.2f}", X(outline_pts.back().x()), H_draw);
    c.polygon(poly, kTerrainFill, kTerrainLine, 2);
  }

  // Friction cones at the configured μ.
  if (st) {
    for (int i = 0; i < 2; ++i) {
      const ContactCone cone = contact_cone(p.contacts[i], st->mu[i]);
      const Vec2 o = p.contacts[i].point_W;
      const double L = 0.22 * span;
      if (cone.shape == ConeShape::plane) {
        c.circle(X(o.x()), Y(o.y()), L * scale, kCone, "none", 0);
        continue;
      }
      const Vec2 e1 = o + cone.lo * L, e2 = o + cone.hi * L;
      const int large = cone.opening > std::numbers::pi ? 1 : 0;
      c.path(fmt::format("M {:.2f} {:.2f} L {:.2f} {:.2f} A {:.2f} {:.2f} 0 {} 0 {:.2f} {:.2f} Z",
                         X(o.x()), Y(o.y()), X(e1.x()), Y(e1.y()), L * scale, L * scale, large,
                         X(e2.x()), Y(e2.y())),
             kCone, kCone, 1, R"(fill-opacity="0.16" stroke-opacity="0.7")");
    }
  }
  for (const diagram::Stroke& s : l.normals)
    c.line(s.a.x(), s.a.y(), s.b.x(), s.b.y(), s.colour, s.width, R"(stroke-dasharray="4 3")");
  // The robot.
  for (const diagram::Stroke& s : l.robot)
    c.line(s.a.x(), s.a.y(), s.b.x(), s.b.y(), s.colour, s.width, R"(stroke-linecap="round")");
  for (const Vec2& h : p.hips_W) c.circle(X(h.x()), Y(h.y()), 4.5, "#ffffff", kSpine, 2);
  for (const Vec2& f : p.feet_W) c.circle(X(f.x()), Y(f.y()), 3.5, kSpine, kSpine, 1);
  for (const Contact& ct : p.contacts)
    if (ct.feature != Feature::A_tip && ct.feature != Feature::B_tip)
      c.circle(X(ct.point_W.x()), Y(ct.point_W.y()), 4, kMuStar, "#ffffff", 1.5);

  // CoM and weight (the first arrow), then the force solutions.
  const diagram::Stroke& w = l.arrows.front();
  c.arrow(w.a.x(), w.a.y(), w.b.x(), w.b.y(), w.colour, w.width);
  const double gx = w.a.x(), gy = w.a.y();
  c.circle(gx, gy, 6, "#ffffff", kWeight, 1.8);
  c.path(fmt::format("M {0:.2f} {1:.2f} L {2:.2f} {1:.2f} A 6 6 0 0 1 {0:.2f} {3:.2f} Z M {0:.2f} "
                     "{1:.2f} L {4:.2f} {1:.2f} A 6 6 0 0 1 {0:.2f} {5:.2f} Z",
                     gx, gy, gx + 6, gy + 6, gx - 6, gy - 6),
         kWeight, "none", 0);
  for (std::size_t k = 1; k < l.arrows.size(); ++k) {
    const diagram::Stroke& s = l.arrows[k];
    c.arrow(s.a.x(), s.a.y(), s.b.x(), s.b.y(), s.colour, s.width);
  }
  for (const diagram::Stroke& s : l.scale_bar)
    c.line(s.a.x(), s.a.y(), s.b.x(), s.b.y(), s.colour, s.width);
  for (const diagram::Stroke& s : l.leaders)
    c.line(s.a.x(), s.a.y(), s.b.x(), s.b.y(), s.colour, s.width, R"(stroke-opacity="0.6")");
  for (const diagram::Label& lb : l.labels)
    c.text(lb.at.x(), lb.at.y(), lb.text, lb.size, lb.colour, lb.align,
           lb.bold ? R"(font-weight="bold")" : "");

  // Legend: one row under the caption's numbers.
  struct Item {
    const char* colour;
    std::string label;
  };
  std::vector<Item> items = {{kSpine, "robot"}, {kWeight, "weight at G"}, {kNormal, "normals"}};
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
    c.text(12, cy + 22,
           fmt::format("μ* = {}  ·  {}  ·  holds at μ = {:.3g}: {}  · "
                       " λ interval {}",
                       st->mu_star ? fmt::format("{:.4g}", (*st->mu_star)[0]) : "none",
                       st->vertical_mu_required ? fmt::format("the vertical solution needs μ ≥ {}",
                                                              o(st->vertical_mu_required, ""))
                                                : std::string(no_vertical_requirement(*st)),
                       st->mu[0], st->feasible ? "yes" : "no", lam),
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
