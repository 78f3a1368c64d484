// The directions a robot point or segment can take about the pivot over a range of pitches, and
// the x extents the points in them reach: tests that spare the search of terrain no event in the
// range can come from. Small and hot: inlined into the searches.
#pragma once

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>
#include <vector>

#include "footing/geometry.hpp"
#include "terrain/piece_geometry.hpp"

namespace footing::detail {

// The directions within a turn (cosine c, sine s) of the unit vector mid, widened against rounding:
// those a robot point or segment can take over a range of pitches, every one when `all`. Tests
// that spare the search of terrain no event in the range can come from. No square root but the
// disc's.
struct Cone {
  Vec2 mid = Vec2::UnitX();
  double c = -1, s = 0;
  bool all = true;

  // The directions of a body sector (unit mid, turn (bc, bs)) over the pitches within the turn
  // (rc, rs) of the rotation `to_mid`.
  static Cone swept(const Rotation& to_mid, double rc, double rs, const Vec2& body_mid, double bc,
                    double bs) {
    Cone k;
    k.mid = to_mid(body_mid);
    k.s = rs * bc + rc * bs;
    k.c = rc * bc - rs * bs - 1e-9;
    k.all = k.s < 0;  // over a half-turn
    return k;
  }
  // Whether direction u (any length) may be in the cone.
  bool contains(const Vec2& u) const {
    if (all) return true;
    const double along = mid.dot(u), bound = c * c * u.squaredNorm();
    return c >= 0 ? along >= 0 && along * along >= bound : along >= 0 || along * along <= bound;
  }
  // Whether some point of the disc of radius r about D (from the pivot, |D| = delta) may be.
  bool meets_disc(const Vec2& D, double delta, double r) const {
    if (all || delta <= r) return true;
    const double sp = r / delta, cp = std::sqrt(1 - sp * sp);
    Cone wide{mid, c * cp - s * sp, s * cp + c * sp, false};
    return wide.s < 0 || wide.contains(D);
  }
  // The unit directions of its clockwise and counter-clockwise edges (not `all`).
  std::pair<Vec2, Vec2> edges() const {
    return {Vec2(c * mid.x() + s * mid.y(), c * mid.y() - s * mid.x()).normalized(),
            Vec2(c * mid.x() - s * mid.y(), c * mid.y() + s * mid.x()).normalized()};
  }
};

// The x extent of the points at distances [r0, r1] from c, at polar angles in the cone, with
// heights in [y0, y1]: a compact region whose extremes in x are among its corners and its arcs'
// leftmost and rightmost points. Empty when lo > hi. Inlined into the hot tangency search, as it
// was when it had one caller.
[[gnu::always_inline]] inline std::pair<double, double> sector_band_extent(const Vec2& c, double r0,
                                                                           double r1,
                                                                           const Cone& cone,
                                                                           double y0, double y1) {
  // Named, not a structured binding: clang 14 (the fuzz preset) cannot capture a binding.
  const std::pair<Vec2, Vec2> edges = cone.edges();
  const Vec2 &u0 = edges.first, &u1 = edges.second;
  const bool wide = cone.c < 0;  // over a half-turn between the edges
  // v at distance r from c (every point tested is): the tolerance needs no square root.
  const auto in_angles = [&](const Vec2& v, double r) {
    const double tol = 1e-12 * r;
    return wide ? !(cross(u1, v) > tol && cross(v, u0) > tol)
                : cross(u0, v) >= -tol && cross(v, u1) >= -tol;
  };
  const auto in_band = [&](double y) { return y >= y0 && y <= y1; };
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  const auto take = [&](double x) { lo = std::min(lo, x), hi = std::max(hi, x); };
  for (double r : {r0, r1}) {
    if (r <= 0) continue;
    for (double side : {1.0, -1.0})
      if (in_band(c.y()) && in_angles(Vec2(side * r, 0.0), r)) take(c.x() + side * r);
    for (double y : {y0, y1}) {
      const double dy = y - c.y();
      if (std::abs(dy) > r) continue;
      const double dx = std::sqrt(r * r - dy * dy);
      for (double side : {1.0, -1.0})
        if (in_angles(Vec2(side * dx, dy), r)) take(c.x() + side * dx);
    }
  }
  for (const Vec2& u : {u0, u1}) {
    for (double r : {r0, r1})
      if (in_band(c.y() + r * u.y())) take(c.x() + r * u.x());
    if (u.y() == 0) continue;
    for (double y : {y0, y1}) {
      const double r = (y - c.y()) / u.y();
      if (r >= r0 && r <= r1) take(c.x() + r * u.x());
    }
  }
  const double slack = 1e-9 * (1 + r1 + std::abs(c.x()));
  return {lo - slack, hi + slack};
}

// The x extent of the points at distance r from c in the directions (a turn of at most π between
// from and to): the ends' and, where the arc passes them, its leftmost and rightmost points;
// widened past rounding and the directions' slack.
inline std::pair<double, double> arc_x_extent(const Vec2& c, double r, const piece::Directions& d) {
  double lo = r * std::min(d.from.x(), d.to.x()), hi = r * std::max(d.from.x(), d.to.x());
  if (d.from.y() <= d.slack && d.to.y() >= -d.slack) hi = r;   // (1, 0) within: d.contains
  if (d.from.y() >= -d.slack && d.to.y() <= d.slack) lo = -r;  // (−1, 0)
  const double slack = 2 * d.slack * r + 1e-12 * (r + std::abs(c.x()));
  return {c.x() + lo - slack, c.x() + hi + slack};
}

// The items [from, to) less those at either end wholly beside the x extent (item i spans
// [x0(i), x1(i)]): as pieces and vertices run left to right, nearly all of those beside it (any
// order would still be right, only slower).
template <class T, class X0, class X1>
inline std::pair<int, int> run_within(const std::vector<T>& items,
                                      const std::pair<double, double>& extent, X0 x0, X1 x1) {
  int from = 0, to = static_cast<int>(items.size());
  while (from < to && x1(items[from]) < extent.first) ++from;
  while (to > from && x0(items[to - 1]) > extent.second) --to;
  return {from, to};
}

}  // namespace footing::detail
