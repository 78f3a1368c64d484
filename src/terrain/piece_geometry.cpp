#include "terrain/piece_geometry.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

#include "numeric/roots.hpp"

namespace footing::piece {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
// Consecutive pieces closer than this at their ends are joined (a junction).
constexpr double kJoinTol = 1e-12;
// Tangents this close to parallel make no vertex (collinear polyline points).
constexpr double kParallelTol = 1e-14;

// Roots s of |p + s·d|² = R² in [0, 1] (p relative to the circle's centre).
void line_circle(const Vec2& p0, const Vec2& d, const Vec2& centre, double radius,
                 std::vector<Vec2>& out) {
  const Vec2 w = p0 - centre;
  const double a = d.squaredNorm();
  if (a == 0.0) return;
  std::array<double, 2> roots;
  const int n =
      numeric::quadratic_roots(a, 2.0 * d.dot(w), w.squaredNorm() - radius * radius, roots);
  for (int i = 0; i < n; ++i)
    if (roots[i] >= 0.0 && roots[i] <= 1.0) out.push_back(p0 + roots[i] * d);
}

bool on_arc(const Piece& pc, const Vec2& p) {
  return p.y() >= pc.centre.y() && p.x() >= pc.p0.x() && p.x() <= pc.p1.x();
}

double point_arc_distance(const Piece& pc, const Vec2& p) {
  const Vec2 v = p - pc.centre;
  const double n = v.norm();
  if (n > 0.0 && on_arc(pc, pc.centre + v * (pc.radius / n))) return std::abs(n - pc.radius);
  return std::min((p - pc.p0).norm(), (p - pc.p1).norm());
}

bool segments_cross(const Segment& s, const Segment& t) {
  const double d1 = cross(s.b - s.a, t.a - s.a), d2 = cross(s.b - s.a, t.b - s.a);
  const double d3 = cross(t.b - t.a, s.a - t.a), d4 = cross(t.b - t.a, s.b - t.a);
  return ((d1 <= 0 && d2 >= 0) || (d1 >= 0 && d2 <= 0)) &&
         ((d3 <= 0 && d4 >= 0) || (d3 >= 0 && d4 <= 0));
}

// Relative margin of the tests that a circle misses a line (ends inside it, box clear of it).
constexpr double kMissMargin = 1e-12;

// Cells this fraction of the sampling step that a certified search still cannot decide get the
// sampled search (double roots).
constexpr double kMinCellFraction = 1.0 / 1024.0;
// Relative widening of the band-derived x ranges, against rounding at their ends.
constexpr double kRangeSlack = 1e-9;

// Up to four x ranges, merged and increasing.
struct Ranges {
  std::array<std::pair<double, double>, 4> r;
  int n = 0;
  const std::pair<double, double>* begin() const { return r.data(); }
  const std::pair<double, double>* end() const { return r.data() + n; }
  void add(double lo, double hi) {
    if (!(hi >= lo)) return;
    // Into its place among the sorted ones (at most three: an insertion, not a sort).
    int j = n++;
    for (; j > 0 && std::pair(lo, hi) < r[j - 1]; --j) r[j] = r[j - 1];
    r[j] = {lo, hi};
    int k = 0;
    for (int i = 1; i < n; ++i) {
      if (r[i].first <= r[k].second)
        r[k].second = std::max(r[k].second, r[i].second);
      else
        r[++k] = r[i];
    }
    n = k + 1;
  }
};

// The x range of the part of the circle (c, R)'s upper (branch +1) or lower (−1) half in the
// directions `d` from c, widened by `slack`. It is one arc (d spans at most π), along which x is
// monotone: its extremes are among the ends of d and of the half. Empty when lo > hi.
std::pair<double, double> directions_range(const Vec2& c, double R, double branch,
                                           const Directions& d, double slack) {
  if (d.every) return {c.x() - R, c.x() + R};
  double lo = kInf, hi = -kInf;
  const auto take = [&](const Vec2& u) { lo = std::min(lo, u.x()), hi = std::max(hi, u.x()); };
  if (branch * d.from.y() >= 0) take(d.from);
  if (branch * d.to.y() >= 0) take(d.to);
  for (const Vec2& end : {Vec2(1.0, 0.0), Vec2(-1.0, 0.0)})
    if (d.contains(end)) take(end);
  slack += d.slack * R;
  return {c.x() + R * lo - slack, c.x() + R * hi + slack};
}

// The x ranges within [lo, hi] where the circle (c, R) can meet a graph whose heights lie in
// [h_lo, h_hi]: where the circle's upper point c.y + s or lower point c.y − s above x, with
// s = √(R² − (x − c.x)²), is in the band and in the directions wanted from c.
void circle_band_ranges(const Vec2& c, double R, const JetBounds& jb, double lo, double hi,
                        const Directions& wanted, Ranges& out) {
  const std::pair<double, double> s_ranges[2] = {{jb.h_lo - c.y(), jb.h_hi - c.y()},
                                                 {c.y() - jb.h_hi, c.y() - jb.h_lo}};
  const double slack = kRangeSlack * (R + std::abs(c.x()));
  for (int half = 0; half < 2; ++half) {
    auto [s1, s2] = s_ranges[half];
    s1 = std::max(s1, 0.0);
    s2 = std::min(s2, R);
    if (s1 > s2) continue;
    const auto [w_lo, w_hi] = directions_range(c, R, half == 0 ? 1.0 : -1.0, wanted, slack);
    const double a = std::max(lo, w_lo), b = std::min(hi, w_hi);
    const double d1 = std::sqrt(std::max(R * R - s2 * s2, 0.0)) - slack;
    const double d2 = std::sqrt(std::max(R * R - s1 * s1, 0.0)) + slack;
    if (d1 <= 0.0) {
      out.add(std::max(a, c.x() - d2), std::min(b, c.x() + d2));
    } else {
      out.add(std::max(a, c.x() - d2), std::min(b, c.x() - d1));
      out.add(std::max(a, c.x() + d1), std::min(b, c.x() + d2));
    }
  }
}

// The heights of a line and an arc piece, one expression each for jet_at and height_at, so that
// both give the same bits.
double line_slope(const Piece& pc) { return (pc.p1.y() - pc.p0.y()) / (pc.p1.x() - pc.p0.x()); }
double line_height(const Piece& pc, double m, double x) { return pc.p0.y() + m * (x - pc.p0.x()); }
double arc_rise(const Piece& pc, double u) {
  return std::sqrt(std::max(pc.radius * pc.radius - u * u, 0.0));
}
// At its ends an arc's height is theirs, the vertex its neighbour shares. Where its tangent is
// vertical there (a half disc), the circle's height at an end x rounded off c ± r is √(2r·δx),
// about 1e-9 m for δx of one rounding: a robot point on the vertex would be that deep in the arc.
double arc_height(const Piece& pc, double x) {
  if (x == pc.p0.x()) return pc.p0.y();
  if (x == pc.p1.x()) return pc.p1.y();
  return pc.centre.y() + arc_rise(pc, x - pc.centre.x());
}

// g(x) = |X(x) − c|² − R² along an analytic piece, X(x) = (x, h(x)): zero where the circle (c, R)
// meets it. g″ = 2(1 + h′² + (h − y_c)h″), g‴ = 2(3h′h″ + (h − y_c)h‴), bounded through the
// terrain's jet bounds.
struct CircleGap {
  const Terrain& t;
  Vec2 c;
  double R;
  numeric::Certificate certificate(const JetBounds& jb) const {
    const double reach_y = std::max(std::abs(jb.h_hi - c.y()), std::abs(jb.h_lo - c.y()));
    return {2.0 * (1.0 + jb.d1 * jb.d1 + reach_y * jb.d2),
            2.0 * (3.0 * jb.d1 * jb.d2 + reach_y * jb.d3)};
  }
  numeric::ValueSlope operator()(double x) const {
    const Jet j = t.smooth_jet2(x);
    const double dx = x - c.x(), dy = j.h - c.y();
    return {dx * dx + dy * dy - R * R, 2.0 * (dx + dy * j.dh),
            2.0 * (1.0 + j.dh * j.dh + dy * j.d2h)};
  }
};

}  // namespace

Jet jet_at(const Terrain& t, const Piece& pc, double x) {
  switch (pc.kind) {
    case PieceKind::line: {
      const double m = line_slope(pc);
      return {line_height(pc, m, x), m, 0.0, 0.0};
    }
    case PieceKind::arc: {
      const double u = x - pc.centre.x();
      const double s = arc_rise(pc, u);
      const double r2 = pc.radius * pc.radius, s3 = s * s * s;
      return {arc_height(pc, x), -u / s, -r2 / s3, -3 * r2 * u / (s3 * s * s)};
    }
    case PieceKind::smooth:
      return t.smooth_jet(x);
  }
  return {};
}

Vec2 tangent_at(const Terrain& t, const Piece& pc, const Vec2& p) {
  switch (pc.kind) {
    case PieceKind::line:
      return (pc.p1 - pc.p0).normalized();
    case PieceKind::arc: {
      const Vec2 v = (p - pc.centre).normalized();
      return {v.y(), -v.x()};
    }
    case PieceKind::smooth:
      return Vec2(1.0, t.smooth_jet2(p.x()).dh).normalized();
  }
  return Vec2::UnitX();
}

double height_at(const Terrain& t, const Piece& pc, double x) {
  switch (pc.kind) {
    case PieceKind::line:
      return line_height(pc, line_slope(pc), x);
    case PieceKind::arc:
      return arc_height(pc, x);
    case PieceKind::smooth:
      return t.smooth_jet2(x).h;
  }
  return 0.0;
}

void circle_intersections(const Terrain& t, const Piece& pc, const Vec2& centre, double radius,
                          std::vector<Vec2>& out, std::vector<double>& roots,
                          const Directions& wanted) {
  switch (pc.kind) {
    case PieceKind::line: {
      // The circle misses a line with both ends inside it, or whose box lies clear of it: tests
      // without a root, kept on the safe side of rounding by a margin.
      const Vec2 d0 = pc.p0 - centre, d1 = pc.p1 - centre;
      if (std::max(d0.squaredNorm(), d1.squaredNorm()) < radius * radius * (1 - kMissMargin))
        return;
      const double reach = radius * (1 + kMissMargin);
      if (std::min(d0.x(), d1.x()) > reach || std::max(d0.x(), d1.x()) < -reach ||
          std::min(d0.y(), d1.y()) > reach || std::max(d0.y(), d1.y()) < -reach)
        return;
      // A line wholly beyond either edge of the directions wanted has no wanted point. The
      // slack scales with |d|₁ ≥ |d|, wider than asked and free of square roots.
      if (!wanted.every) {
        const double t0 = wanted.slack * (std::abs(d0.x()) + std::abs(d0.y()));
        const double t1 = wanted.slack * (std::abs(d1.x()) + std::abs(d1.y()));
        if (cross(wanted.from, d0) < -t0 && cross(wanted.from, d1) < -t1) return;
        if (cross(d0, wanted.to) < -t0 && cross(d1, wanted.to) < -t1) return;
      }
      line_circle(pc.p0, pc.p1 - pc.p0, centre, radius, out);
      return;
    }
    case PieceKind::arc: {
      const Vec2 dc = pc.centre - centre;
      const double d = dc.norm(), r = pc.radius;
      if (d == 0.0 || d > radius + r || d < std::abs(radius - r)) return;
      const double a = (radius * radius - r * r + d * d) / (2.0 * d);
      const double h = std::sqrt(std::max(radius * radius - a * a, 0.0));
      const Vec2 e = dc / d, mid = centre + a * e;
      for (const Vec2& p : {Vec2(mid + h * perp(e)), Vec2(mid - h * perp(e))})
        if (on_arc(pc, p)) out.push_back(p);
      return;
    }
    case PieceKind::smooth: {
      // Roots only where the circle's upper or lower point above x is in the band.
      const JetBounds jb = t.smooth_bounds();
      const CircleGap g{t, centre, radius};
      const numeric::Certificate cert = g.certificate(jb);
      roots.clear();
      Ranges ranges;
      circle_band_ranges(centre, radius, jb, pc.p0.x(), pc.p1.x(), wanted, ranges);
      for (const auto& [lo, hi] : ranges)
        numeric::isolate_roots(g, lo, hi, cert, t.sample_step() * kMinCellFraction, roots);
      for (double x : roots) out.emplace_back(x, t.smooth_jet2(x).h);
      return;
    }
  }
}

bool circle_clear(const Terrain& t, const Piece& pc, const Vec2& centre, double radius,
                  const Directions& wanted, double widen, double margin) {
  if (pc.kind != PieceKind::smooth) return false;
  const JetBounds jb = t.smooth_bounds();
  JetBounds band = jb;
  band.h_lo -= widen;
  band.h_hi += widen;
  const CircleGap g{t, centre, radius};
  const numeric::Certificate cert = g.certificate(jb);
  Ranges ranges;
  circle_band_ranges(centre, radius, band, -kInf, kInf, wanted, ranges);
  for (const auto& [lo, hi] : ranges)
    if (lo - widen < pc.p0.x() || hi + widen > pc.p1.x() ||
        !numeric::clear_of(g, lo - widen, hi + widen, cert, margin,
                           t.sample_step() * kMinCellFraction))
      return false;
  return true;
}

namespace {

// A non-vertical segment as the graph y_s(x) = p.y + m(x − p.x) over [p.x, q.x].
struct SegmentGraph {
  Vec2 p, q;
  double m;
  explicit SegmentGraph(const Segment& s)
      : p(s.a.x() < s.b.x() ? s.a : s.b),
        q(s.a.x() < s.b.x() ? s.b : s.a),
        m((q.y() - p.y()) / (q.x() - p.x())) {}
  double y(double x) const { return p.y() + m * (x - p.x()); }
};

// Lowest surface under a vertical segment's x, minus its low end (+inf where no piece is there):
// a vertical face is boundary, not solid.
double vertical_segment_gap(const Terrain& t, std::span<const Piece> pieces, const Segment& s) {
  const double x = s.a.x(), y = std::min(s.a.y(), s.b.y());
  double h = kInf;
  for (const Piece& pc : pieces)
    if (!vertical(pc) && x >= x_lo(pc) && x <= x_hi(pc)) h = std::min(h, height_at(t, pc, x));
  return h == kInf ? kInf : y - h;
}

// Least of y_s − h over [lo, hi] on a line or an arc, in closed form; on a smooth piece the ends.
double closed_form_gap(const Terrain& t, const Piece& pc, const SegmentGraph& sg, double lo,
                       double hi) {
  if (pc.kind == PieceKind::line) {
    // Two lines: the least is at an end. The piece's slope is divided out once.
    const double m = line_slope(pc);
    return std::min(sg.y(lo) - line_height(pc, m, lo), sg.y(hi) - line_height(pc, m, hi));
  }
  const auto f = [&](double x) { return sg.y(x) - height_at(t, pc, x); };
  double gap = std::min(f(lo), f(hi));
  if (pc.kind == PieceKind::arc) {
    // y_s − h is convex over an arc: its least value is where the slopes match.
    const double x = pc.centre.x() - sg.m * pc.radius / std::sqrt(1.0 + sg.m * sg.m);
    if (x > lo && x < hi) gap = std::min(gap, f(x));
  }
  return gap;
}

}  // namespace

double vertical_gap(const Terrain& t, std::span<const Piece> pieces, const Segment& s) {
  if (s.a.x() == s.b.x()) return vertical_segment_gap(t, pieces, s);
  const SegmentGraph sg(s);
  double gap = kInf;
  for (const Piece& pc : pieces) {
    if (vertical(pc)) continue;
    const double lo = std::max(sg.p.x(), x_lo(pc)), hi = std::min(sg.q.x(), x_hi(pc));
    if (lo > hi) continue;
    gap = std::min(gap, closed_form_gap(t, pc, sg, lo, hi));
    if (pc.kind == PieceKind::smooth) {
      if (const auto least = t.least_above_graph(sg.p.y(), sg.m, sg.p.x(), lo, hi)) {
        gap = std::min(gap, *least);
        continue;
      }
      const double x = numeric::find_minimum(
          [&](double xx) {
            const Jet j = t.smooth_jet2(xx);
            return numeric::ValueSlope{sg.y(xx) - j.h, sg.m - j.dh, -j.d2h};
          },
          lo, hi, t.sample_step());
      gap = std::min(gap, sg.y(x) - t.smooth_jet2(x).h);
    }
  }
  return gap;
}

bool enters_solid(const Terrain& t, std::span<const Piece> pieces, const Segment& s, double depth) {
  if (s.a.x() == s.b.x()) return vertical_segment_gap(t, pieces, s) < -depth;
  const SegmentGraph sg(s);
  // The pieces run left to right: only those from the first reaching the segment's left end to
  // the last starting before its right end lie under it.
  const auto first = std::partition_point(pieces.begin(), pieces.end(),
                                          [&](const Piece& pc) { return x_hi(pc) < sg.p.x(); });
  for (auto it = first; it != pieces.end() && x_lo(*it) <= sg.q.x(); ++it) {
    const Piece& pc = *it;
    if (vertical(pc)) continue;
    const double lo = std::max(sg.p.x(), x_lo(pc)), hi = std::min(sg.q.x(), x_hi(pc));
    if (lo > hi) continue;
    if (pc.kind != PieceKind::smooth) {
      // A segment wholly above an arc's top cannot dip into it: no square roots.
      if (pc.kind == PieceKind::arc && std::min(sg.p.y(), sg.q.y()) >= pc.centre.y() + pc.radius)
        continue;
      if (closed_form_gap(t, pc, sg, lo, hi) < -depth) return true;
      continue;
    }
    // y_s − h has derivatives −h″, −h‴: certified by |h″| ≤ d2, |h‴| ≤ d3. Above the band it
    // cannot dip.
    const JetBounds jb = t.smooth_bounds();
    if (std::min(sg.y(lo), sg.y(hi)) - jb.h_hi >= -depth) continue;
    if (const auto least = t.least_above_graph(sg.p.y(), sg.m, sg.p.x(), lo, hi)) {
      if (*least < -depth) return true;
      continue;
    }
    const auto f = [&](double x) {
      const Jet j = t.smooth_jet2(x);
      return numeric::ValueSlope{sg.y(x) - j.h, sg.m - j.dh, -j.d2h};
    };
    if (numeric::dips_below(f, lo, hi, {jb.d2, jb.d3}, -depth, t.sample_step() * kMinCellFraction))
      return true;
  }
  return false;
}

double distance(const Terrain& t, const Piece& pc, const Vec2& p) {
  switch (pc.kind) {
    case PieceKind::line:
      return footing::distance(Segment{pc.p0, pc.p1}, p);
    case PieceKind::arc:
      return point_arc_distance(pc, p);
    case PieceKind::smooth: {
      const double x = numeric::find_minimum(
          [&](double xx) {
            const Jet j = t.smooth_jet2(xx);
            const double dx = xx - p.x(), dy = j.h - p.y();
            return numeric::ValueSlope{dx * dx + dy * dy, 2.0 * (dx + dy * j.dh),
                                       2.0 * (1.0 + j.dh * j.dh + dy * j.d2h)};
          },
          pc.p0.x(), pc.p1.x(), t.sample_step());
      return (Vec2(x, t.smooth_jet2(x).h) - p).norm();
    }
  }
  return kInf;
}

double distance(const Terrain& t, const Piece& pc, const Segment& s) {
  double d = std::min(distance(t, pc, s.a), distance(t, pc, s.b));
  switch (pc.kind) {
    case PieceKind::line: {
      const Segment e{pc.p0, pc.p1};
      if (segments_cross(s, e)) return 0.0;
      return std::min({d, footing::distance(s, pc.p0), footing::distance(s, pc.p1)});
    }
    case PieceKind::arc: {
      d = std::min({d, footing::distance(s, pc.p0), footing::distance(s, pc.p1)});
      std::vector<Vec2> hits;
      line_circle(s.a, s.b - s.a, pc.centre, pc.radius, hits);
      for (const Vec2& h : hits)
        if (on_arc(pc, h)) return 0.0;
      return std::min(d, point_arc_distance(pc, closest_point(s, pc.centre)));
    }
    case PieceKind::smooth: {
      // Signed distance of the curve from the segment's line, where it projects inside s.
      const Vec2 e = s.b - s.a;
      const double len = e.norm();
      if (len == 0.0) return d;
      const Vec2 n = perp(e / len);
      const double lo = std::max(pc.p0.x(), std::min(s.a.x(), s.b.x()));
      const double hi = std::min(pc.p1.x(), std::max(s.a.x(), s.b.x()));
      if (lo >= hi) return d;
      const auto phi = [&](double x) {
        const Jet j = t.smooth_jet2(x);
        const double v = n.dot(Vec2(x, j.h) - s.a);
        return numeric::ValueSlope{v * v, 2.0 * v * n.dot(Vec2(1.0, j.dh))};
      };
      const double x = numeric::find_minimum(phi, lo, hi, t.sample_step());
      const Vec2 c(x, t.smooth_jet2(x).h);
      const double along = (c - s.a).dot(e) / (len * len);
      if (along >= 0.0 && along <= 1.0) d = std::min(d, std::sqrt(phi(x).f));
      return d;
    }
  }
  return d;
}

void vertices_between(const Terrain& t, std::span<const Piece> pieces, std::vector<Vertex>& out) {
  for (std::size_t i = 0; i + 1 < pieces.size(); ++i) {
    const Piece &a = pieces[i], &b = pieces[i + 1];
    if ((a.p1 - b.p0).squaredNorm() > kJoinTol * kJoinTol) continue;
    const Vec2 t_in = tangent_at(t, a, a.p1), t_out = tangent_at(t, b, b.p0);
    const double c = cross(t_in, t_out);
    if (std::abs(c) <= kParallelTol && t_in.dot(t_out) > 0) continue;
    Vertex v;
    v.point = b.p0;
    v.t_in = t_in;
    v.t_out = t_out;
    // Turning left while walking with the solid on the right is a valley; a cusp is concave
    // when it points down.
    v.concave = std::abs(c) > kParallelTol ? c > 0 : t_in.y() < 0;
    v.piece_in = a.index;
    v.piece_out = b.index;
    out.push_back(v);
  }
}

}  // namespace footing::piece
