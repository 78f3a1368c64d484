// The pitch events: every pitch at which some part of the robot starts or stops touching the
// terrain, found in closed form (lines, arcs) or as a bracketed root (analytic pieces), within
// the pitch range a pass of the search wants and the x extents the robot reaches over it. The
// analytic pieces' tangencies are smooth_tangencies.cpp's.
#include <algorithm>
#include <array>
#include <cmath>
#include <optional>
#include <vector>

#include "numeric/roots.hpp"
#include "pose/solver.hpp"
#include "terrain/piece_geometry.hpp"

namespace footing::detail {
namespace {

constexpr std::size_t kPiecesForExtent = 4;  // x extents pay from this many pieces within reach

}  // namespace

// `lo_direction`, where given, is the unit vector of pitch lo, and the range reaches the top of
// the window: the range's middle and half-width then need no trigonometry.
void Solver::set_range(double lo, double hi, const Vec2* lo_direction) {
  range_lo_ = lo;
  range_hi_ = hi;
  const double p_lo = std::max(lo_, lo), p_hi = std::min(hi_, hi),
               half = 0.5 * (p_hi - p_lo) + kRangeTol;
  const Vec2 sum =
      lo_direction ? Vec2(*lo_direction + Vec2(-to_window_.s, to_window_.c)) : Vec2::Zero();
  // The whole window, or nearly (ends almost opposite): no trigonometry.
  if (half >= kPi / 2 || (lo_direction && sum.squaredNorm() < 1e-6)) {
    range_mid_ = to_window_;
    range_half_ = Rotation::between(Vec2::UnitX(), Vec2::UnitY());
  } else if (lo_direction) {
    // The middle direction bisects the ends'; the half-width, widened by kRangeTol as above.
    const Vec2 mid = sum.normalized(), &u = *lo_direction;
    const double c = u.dot(mid), s = cross(u, mid);
    range_mid_ = Rotation::between(Vec2::UnitX(), mid);
    range_half_ = Rotation::between(Vec2::UnitX(), Vec2(c - s * kRangeTol, s + c * kRangeTol));
  } else {
    range_mid_ = Rotation(0.5 * (p_lo + p_hi));
    range_half_ = Rotation(half);
  }
  range_cone_ = point_cone(Vec2::UnitX());
  range_edges_found_ = false;
  set_extents();
  if (ws_.vertices.empty() && !has_arcs_ && !has_smooth_) return;
  for (int k = 0; k < 3; ++k) {
    const auto& d = m_.robot.from_tip_A().directions[k];
    segment_cone_[k] =
        Cone::swept(range_mid_, range_half_.c, range_half_.s, d.mid, d.cos_half, d.sin_half);
  }
}

// Each point's direction at the range's middle pitch, and where they pay, the x extents over the
// range of the points and segments: an event of theirs in the range lies within. With few pieces,
// or an analytic one, extents spare less than they cost: every piece is then within.
void Solver::set_extents() {
  // The directions the range's pitches give each point: its own turned by the middle pitch, ±
  // half the range (within π/2 of it over the whole window, a half-plane).
  const Vec2* points[] = {&rel_.H1, &rel_.H2, &rel_.B};
  const auto& rho = m_.robot.from_tip_A().distance;
  for (int n = 0; n < 3; ++n) point_ahead_[n] = range_mid_(*points[n]) / rho[n];
  extents_ = !has_smooth_ && ws_.pieces.size() >= kPiecesForExtent;
  if (!extents_) return;
  for (int n = 0; n < 3; ++n)
    point_extent_[n] = arc_x_extent(
        p_A_, rho[n], piece::Directions::around(point_ahead_[n], range_half_, kDirectionSlack));
  // A point of a segment is a convex combination of its ends, turned alike: between theirs.
  const auto hull = [](const std::pair<double, double>& a, const std::pair<double, double>& b) {
    return std::pair(std::min(a.first, b.first), std::max(a.second, b.second));
  };
  segment_extent_ = {hull({p_A_.x(), p_A_.x()}, point_extent_[0]),
                     hull(point_extent_[0], point_extent_[1]),
                     hull(point_extent_[1], point_extent_[2])};
  robot_extent_ = hull(segment_extent_[0], hull(segment_extent_[1], segment_extent_[2]));
}

std::pair<int, int> Solver::pieces_within(const std::pair<double, double>& extent) const {
  if (!extents_) return {0, static_cast<int>(ws_.pieces.size())};
  return run_within(
      ws_.pieces, extent, [](const Piece& pc) { return piece::x_lo(pc); },
      [](const Piece& pc) { return piece::x_hi(pc); });
}

// The directions of the robot point whose body direction is p_unit, over the range.
Cone Solver::point_cone(const Vec2& p_unit) const {
  return Cone::swept(range_mid_, range_half_.c, range_half_.s, p_unit, 1.0, 0.0);
}

// Out of line: inlined into the arc tangencies' loop it costs the cylinders 1 % more
// instructions than the call (bench/instructions.sh).
[[gnu::noinline]] void Solver::add(double pitch_raw, Feature f, const Vec2& point, int vertex,
                                   int piece) {
  const double b = wrap_near(pitch_raw, theta_A_);
  if (!(b > lo_ && b < hi_ && b > range_lo_ && b <= range_hi_)) return;
  ws_.events.push_back({b, f, point, vertex, piece});
}

// A robot point (hip or tip B) reaching a piece: its circle about the pivot meets the piece. Only
// the events above the rest pitch matter: tip B's, which most often hold the rest pose, are the
// first pass; the hips' are `deferred` to the search down from the top (solve), in the pitch
// range (range_lo_, range_hi_].
void Solver::point_events(bool deferred) {
  const std::pair<Vec2, Feature> points[] = {
      {rel_.H1, Feature::spine}, {rel_.H2, Feature::spine}, {rel_.B, Feature::B_tip}};
  std::vector<Vec2>& hits = ws_.points;
  for (int n = 0; n < 3; ++n) {
    const auto& [p, f] = points[n];
    const bool hip = f != Feature::B_tip;
    if (deferred != hip) continue;
    const double rho = m_.robot.from_tip_A().distance[n];
    const Vec2& ahead = point_ahead_[n];
    if (hip && has_smooth_ && hip_room(ws_.sweep.hip[n], p, rho, ahead)) continue;
    const auto wanted = piece::Directions::around(ahead, range_half_, kDirectionSlack);
    // Only the pieces within the point's x extent over the range can hold a point of its arc.
    const auto [from, to] = pieces_within(point_extent_[n]);
    std::optional<Cone> cone;  // for arcs
    for (int i = from; i < to; ++i) {
      const Piece& pc = ws_.pieces[i];
      if (pc.kind == PieceKind::arc) {
        if (!cone) cone = point_cone(p / rho);
        const Vec2 D = pc.centre - p_A_;
        if (!cone->meets_disc(D, D.norm(), pc.radius)) continue;
      }
      hits.clear();
      piece::circle_intersections(t_, pc, p_A_, rho, hits, ws_.roots, wanted);
      // The pitch is the angle from p to x − p_A: its direction, a dot and a cross product,
      // spares the arctangent of those outside the range.
      for (const Vec2& x : hits) {
        const Vec2 d = x - p_A_;
        if (range_cone_.contains({p.dot(d), cross(p, d)})) add(angle_between(p, d), f, x, -1, i);
      }
    }
  }
}

// A terrain vertex reaching a robot segment: the points of the segment at the vertex's distance
// from the pivot.
void Solver::vertex_events() {
  const auto segs = relative_segments(rel_);
  // The squared distances from the pivot of each segment's points, widened: a vertex outside
  // them meets no point of the segment, which spares its quadratic.
  std::array<std::pair<double, double>, 3> reach2;
  for (int k = 0; k < 3; ++k) {
    const auto [r_min, r_max] = m_.robot.from_tip_A().reach[k];
    reach2[k] = {r_min * r_min * (1 - kReachMargin), r_max * r_max * (1 + kReachMargin)};
  }
  // A vertex beside the robot's x extent over the range meets none of its segments: those at
  // either end are skipped (the vertices run left to right, as the pieces).
  const auto x = [](const Vertex& v) { return v.point.x(); };
  const auto [from, to] = extents_ ? run_within(ws_.vertices, robot_extent_, x, x)
                                   : std::pair(0, static_cast<int>(ws_.vertices.size()));
  for (int vi = from; vi < to; ++vi) {
    if (vi == vertex_A_) continue;
    const Vec2 v = ws_.vertices[vi].point, d = v - p_A_;
    const double rho2 = d.squaredNorm();
    if (std::none_of(reach2.begin(), reach2.end(),
                     [&](const auto& r) { return rho2 >= r.first && rho2 <= r.second; }))
      continue;
    const double rho = d.norm();
    if (rho <= kVertexSnap) continue;
    for (int k = 0; k < 3; ++k) {
      if (rho2 < reach2[k].first || rho2 > reach2[k].second || !segment_cone_[k].contains(d))
        continue;
      const Vec2 q0 = segs[k].a, e = segs[k].b - segs[k].a;
      std::array<double, 2> roots;
      const int n = numeric::quadratic_roots(e.squaredNorm(), 2 * e.dot(q0),
                                             q0.squaredNorm() - rho * rho, roots);
      for (int j = 0; j < n; ++j) {
        const double s = roots[j];
        if (s < -kEndTol || s > 1 + kEndTol) continue;
        const Vec2 w = q0 + s * e;
        if (range_cone_.contains({w.dot(d), cross(w, d)}))
          add(angle_between(w, d), feature_on_segment(k, s), v, vi, -1);
      }
    }
  }
}

// A robot segment's side tangent to a curved piece of the kind given (arc or analytic) at an
// inner point of both.
void Solver::tangency_events(PieceKind kind) {
  if (std::none_of(ws_.pieces.begin(), ws_.pieces.end(),
                   [&](const Piece& pc) { return pc.kind == kind; }))
    return;
  const auto segs = relative_segments(rel_);
  const auto& from_A = m_.robot.from_tip_A();
  for (int k = 0; k < 3; ++k) {
    const Vec2 q0 = segs[k].a, e = from_A.line_direction[k], ne = perp(e);
    const double len = from_A.line_length[k], c_s = from_A.line_offset[k];
    // The distances from the pivot of the segment's points: a touch point lies among them.
    const auto [r_min, r_max] = from_A.reach[k];
    // Whether the touch point is inside the segment with the body turned by `rot`.
    const InnerPoint inner{p_A_, q0, e, len};
    const auto [from, to] = pieces_within(segment_extent_[k]);
    for (int i = from; i < to; ++i) {
      const Piece& pc = ws_.pieces[i];
      if (pc.kind != kind) continue;
      if (pc.kind == PieceKind::arc) {
        // The segment's line at offset c_s from the pivot is tangent to the circle where the
        // turned normal n makes n·D = c_s + σ·r: n is D/|D| turned by ±acos((c_s + σ·r)/|D|),
        // whose cosine and sine need no trigonometry.
        const Vec2 D = pc.centre - p_A_;
        const double delta = D.norm();
        if (delta == 0) continue;
        // The arc's points lie within r of its centre: none at the segment's distances.
        if (delta - pc.radius > r_max * (1 + kReachMargin) ||
            delta + pc.radius < r_min * (1 - kReachMargin) ||
            !segment_cone_[k].meets_disc(D, delta, pc.radius))
          continue;
        const Vec2 u = D / delta;
        for (double sigma : {1.0, -1.0}) {
          const double val = (c_s + sigma * pc.radius) / delta;
          if (std::abs(val) > 1) continue;
          const double sn = std::sqrt(1 - val * val);
          for (double tau : {1.0, -1.0}) {
            const Vec2 n(val * u.x() - tau * sn * u.y(), tau * sn * u.x() + val * u.y());
            const Vec2 touch = pc.centre - sigma * pc.radius * n;
            if (!(touch.y() >= pc.centre.y() && touch.x() >= pc.p0.x() && touch.x() <= pc.p1.x()))
              continue;
            const Rotation rot = Rotation::between(ne, n);
            if (!range_cone_.contains({rot.c, rot.s})) continue;
            if (inner(touch, rot)) add(rot.angle(), feature_on_segment(k, 0.5), touch, -1, i);
          }
        }
      } else if (pc.kind == PieceKind::smooth) {
        smooth_tangencies(k, e, c_s, r_min, r_max, i, inner);
      }
    }
  }
}

// Foot A on a vertex: leg A swinging through the direction of either face leaving the pivot.
// Along a straight face the leg lies on it; a curved face (a disc at its foot) bends away from
// its tangent, so the leg touches it at the tip alone (A_tip: no body contact).
void Solver::pivot_face_events() {
  if (vertex_A_ < 0) return;
  const Vertex& v = ws_.vertices[vertex_A_];
  const auto straight = [&](long index) {
    for (const Piece& pc : ws_.pieces)
      if (pc.index == index) return pc.kind == PieceKind::line;
    return true;
  };
  const auto leg = [&](long index) { return straight(index) ? Feature::A_leg : Feature::A_tip; };
  add(angle_of(-v.t_in) - kPi / 2, leg(v.piece_in), p_A_, vertex_A_, -1);
  add(angle_of(v.t_out) - kPi / 2, leg(v.piece_out), p_A_, vertex_A_, -1);
}

}  // namespace footing::detail
