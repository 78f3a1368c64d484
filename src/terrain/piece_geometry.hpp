// Geometry of one terrain piece against points, circles and segments: closed forms for lines
// and arcs, bracketed roots for analytic pieces. Shared by the terrain queries and the pose.
#pragma once

#include <span>
#include <vector>

#include "footing/terrain.hpp"

namespace footing::piece {

/// The directions counter-clockwise from unit vector `from` to unit vector `to`, at most π apart,
/// and those within `slack` rad beyond either edge (`every`: all directions).
struct Directions {
  Vec2 from = Vec2::Zero(), to = Vec2::Zero();
  double slack = 0.0;
  bool every = true;
  /// The directions within the angle of `half_turn` (≤ π/2) of unit vector `mid`, and `slack`
  /// beyond.
  static Directions around(const Vec2& mid, const Rotation& half_turn, double slack) {
    return {half_turn.inverse(mid), half_turn(mid), slack, false};
  }
  bool contains(const Vec2& v) const {
    const double tol = slack * v.norm();
    return every || (cross(from, v) >= -tol && cross(v, to) >= -tol);
  }
};

/// Points where the circle (centre, radius) meets the piece, appended to `out`. Only the points
/// in the directions `wanted` from the centre are needed: a piece is searched only there (others
/// may still be returned). `roots`: the caller's scratch for the roots on an analytic piece.
void circle_intersections(const Terrain& t, const Piece& pc, const Vec2& centre, double radius,
                          std::vector<Vec2>& out, std::vector<double>& roots,
                          const Directions& wanted = {});

/// Whether the circle (centre, radius) is shown, with certified bounds, to keep |g| > margin,
/// g = |X(x) − centre|² − radius², along the analytic piece pc over the x ranges of its points in
/// the directions `wanted` from the centre with heights within `widen` of the terrain's band,
/// each range widened by `widen` (where the circle about a centre moved by under `widen` may meet
/// the terrain in those directions): then no function within `margin` of g has a root there.
/// False where not shown, or where the ranges leave pc.
bool circle_clear(const Terrain& t, const Piece& pc, const Vec2& centre, double radius,
                  const Directions& wanted, double widen, double margin);

/// Least of y_s − h(x) over the part of segment s above the pieces (+inf where none is below it).
/// Negative means s enters the solid. Vertical pieces are skipped: a segment crossing a vertical
/// face inside the solid is seen by the piece on the face's high side.
double vertical_gap(const Terrain& t, std::span<const Piece> pieces, const Segment& s);

/// Whether segment s reaches deeper than `depth` into the solid: vertical_gap(s) < −depth, decided
/// with certified bounds on smooth pieces (no sampling).
bool enters_solid(const Terrain& t, std::span<const Piece> pieces, const Segment& s, double depth);

/// Euclidean distance from p to the piece.
double distance(const Terrain& t, const Piece& pc, const Vec2& p);
/// Euclidean distance from segment s to the piece (0 where they cross).
double distance(const Terrain& t, const Piece& pc, const Segment& s);

/// The vertices between consecutive pieces, appended to `out`.
void vertices_between(const Terrain& t, std::span<const Piece> pieces, std::vector<Vertex>& out);

/// x range of a piece.
inline double x_lo(const Piece& pc) { return std::min(pc.p0.x(), pc.p1.x()); }
inline double x_hi(const Piece& pc) { return std::max(pc.p0.x(), pc.p1.x()); }
inline bool vertical(const Piece& pc) {
  return pc.kind == PieceKind::line && pc.p0.x() == pc.p1.x();
}

/// Height, slope and h″ of a non-vertical piece at x.
Jet jet_at(const Terrain& t, const Piece& pc, double x);

}  // namespace footing::piece
