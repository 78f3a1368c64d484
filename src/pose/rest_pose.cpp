// Stage `rest_pose` (MODEL.md §3). Foot A is a pivot; every pitch at which some part of the robot
// starts or stops touching the terrain is an event found in closed form (lines, arcs) or as a
// bracketed root (analytic pieces). Between consecutive events the robot is either free or not,
// so one test per interval decides the free set exactly; the rest pose is the lower end of the
// free interval that reaches the highest free pitch.
#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>
#include <optional>
#include <stdexcept>

#include "footing/pose.hpp"
#include "numeric/roots.hpp"
#include "terrain/piece_geometry.hpp"

namespace footing {
namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kTouchTol = 1e-10;     // a robot point this far inside the solid still touches, m
constexpr double kVertexSnap = 1e-12;   // q this close to a vertex's x stands on the vertex, m
constexpr double kOnVertexTol = 1e-10;  // a contact point this close to a vertex is on it, m
constexpr double kMergeTol = 1e-11;     // events this close in pitch happen together, rad
constexpr double kEndTol = 1e-12;       // a segment parameter this close to 0 or 1 is its end
constexpr std::size_t kPiecesForExtent = 4;  // x extents pay from this many pieces within reach
constexpr double kDirectionSlack =
    2e-9;  // a robot point's directions over a range, widened by this, rad
constexpr double kMaxCoordinate =
    1e9;  // |q| beyond this is outside every terrain, m (periodic indices stay exact)
constexpr double kRangeTol =
    1e-9;  // pitch ranges searched for deferred events overlap by this, rad
constexpr double kSplitSteps =
    32;  // a tangency search over more of the terrain's sample steps is made in halves
constexpr double kReachMargin = 1e-9;  // relative: terrain this much beyond a segment's distances
                                       // from the pivot may still touch it
constexpr double kWitnessGap =
    1e-4;  // the interval under the rest pitch is tested this far under it, rad
// A fine sweep's tangency searches on analytic terrain are shown clear with room for the next
// poses (smooth_tangencies): χ by this much of the segment's reach, m/m; the pitch range widened
// by this turn, rad; the x region by the margin; a sweep is fine where the pivot moved χ by under
// 1/16 of the margin since the last pose; after a failure, this many searches are not retried
// (twice as many after each further failure in a row).
constexpr double kSweepMargin = 1e-3;
constexpr double kSweepMarginLimit = 1e-2;
constexpr double kSweepPoses = 16;
constexpr double kSweepTurn = 1e-3;
constexpr int kSweepWait = 16;

// Body-frame points relative to tip A (the pivot).
struct Relative {
  Vec2 H1, H2, B, G;
};

Relative relative_points(const Robot& r) {
  const auto& f = r.from_tip_A();
  return {f.hip_A, f.hip_B, f.tip_B, f.com};
}

// The three robot segments in pivot-relative body coordinates.
std::array<Segment, 3> relative_segments(const Relative& p) {
  return {Segment{Vec2::Zero(), p.H1}, Segment{p.H1, p.H2}, Segment{p.H2, p.B}};
}

// The robot's points in the world with the pivot at p_A and pitch β.
void place(const Relative& rel, const Vec2& p_A, double pitch, Pose& pose, const Rotation& rot) {
  pose.pitch = pitch;
  pose.feet_W = {p_A, p_A + rot(rel.B)};
  pose.hips_W = {p_A + rot(rel.H1), p_A + rot(rel.H2)};
  pose.com_W = p_A + rot(rel.G);
}
void place(const Relative& rel, const Vec2& p_A, double pitch, Pose& pose) {
  place(rel, p_A, pitch, pose, Rotation(pitch));
}

// The robot's segments in the world with the pivot at p_A and the body turned by `rot`.
std::array<Segment, 3> placed_segments(const Relative& rel, const Vec2& p_A, const Rotation& rot) {
  const Vec2 h1 = p_A + rot(rel.H1), h2 = p_A + rot(rel.H2);
  return {Segment{p_A, h1}, Segment{h1, h2}, Segment{h2, p_A + rot(rel.B)}};
}

// Whether two lists hold the same line and arc pieces, in order (false with an analytic piece).
bool same_lines_and_arcs(const std::vector<Piece>& a, const std::vector<Piece>& b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i) {
    const Piece &u = a[i], &v = b[i];
    if (u.kind == PieceKind::smooth || u.kind != v.kind || u.index != v.index || u.p0 != v.p0 ||
        u.p1 != v.p1 || u.centre != v.centre || u.radius != v.radius)
      return false;
  }
  return true;
}

// Feature of a point at parameter s along relative segment k (0: leg A, 1: spine, 2: leg B).
Feature feature_on_segment(int k, double s) {
  if (k == 0) return s >= 1 - kEndTol ? Feature::spine : Feature::A_leg;
  if (k == 1) return Feature::spine;
  if (s >= 1 - kEndTol) return Feature::B_tip;
  return s <= kEndTol ? Feature::spine : Feature::B_leg;
}

int priority(Feature f) {
  switch (f) {
    case Feature::B_tip:
      return 0;
    case Feature::B_leg:
      return 1;
    case Feature::A_leg:
      return 2;
    case Feature::spine:
      return 3;
    case Feature::A_tip:
      return 4;
  }
  return 5;
}

Vec2 tangent_of_normal(const Vec2& n) { return {n.y(), -n.x()}; }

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
  double lo = kInf, hi = -kInf;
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

// angle_of(d), from the memo where d has the bits it last held (signed zeros included).
double memo_angle_of(detail::AngleMemo& memo, const Vec2& d) {
  const auto same = [](double a, double b) {
    return std::bit_cast<std::uint64_t>(a) == std::bit_cast<std::uint64_t>(b);
  };
  if (!same(memo.direction.x(), d.x()) || !same(memo.direction.y(), d.y())) memo = {d, angle_of(d)};
  return memo.angle;
}

// The x extent of the points at distance r from c in the directions (a turn of at most π between
// from and to): the ends' and, where the arc passes them, its leftmost and rightmost points;
// widened past rounding and the directions' slack.
std::pair<double, double> arc_x_extent(const Vec2& c, double r, const piece::Directions& d) {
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
std::pair<int, int> run_within(const std::vector<T>& items, const std::pair<double, double>& extent,
                               X0 x0, X1 x1) {
  int from = 0, to = static_cast<int>(items.size());
  while (from < to && x1(items[from]) < extent.first) ++from;
  while (to > from && x0(items[to - 1]) > extent.second) --to;
  return {from, to};
}

class Solver {
 public:
  Solver(const Model& m, Workspace& ws)
      : m_(m), t_(*m.terrain), ws_(ws), rel_(relative_points(m.robot)) {}

  Pose solve(double q);

 private:
  bool place_foot_a(double q, Pose& pose);
  // The outcome of walking down the events: the rest pitch, and the pitch below it that was
  // found not free (just under the rest pitch).
  struct Walk {
    NoPoseReason reason = NoPoseReason::none;
    double pitch = 0, below = 0;
  };
  void add(double pitch_raw, Feature f, const Vec2& point, int vertex, int piece);
  void set_range(double lo, double hi, const Vec2* lo_direction = nullptr);
  void set_extents();
  std::pair<int, int> pieces_within(
      const std::pair<double, double>& extent) const;  // run_within, where extents_
  void point_events(bool deferred);
  void vertex_events();
  void tangency_events(PieceKind kind);
  template <class Inner>
  void smooth_tangencies(int k, const Vec2& e, double c_s, double r_min, double r_max, int piece_i,
                         const Inner& inner);
  bool covers(const detail::TangencyClear& clear, int k, double c_s, double r_min, double r_max,
              double d_lo) const;
  bool covers(const detail::HipClear& clear, const Vec2& p) const;
  bool hip_room(detail::HipClear& clear, const Vec2& p, double rho, const Vec2& ahead);
  // A fine sweep's rooms (SweepRoom): the range widened by kSweepTurn, as a turn from its middle;
  // whether this pose's range lies within a room's; what a room shown clear now keeps of this
  // pose; the wait after a failure.
  Rotation wider_half() const;
  bool range_within(const detail::SweepRoom& room) const;
  void keep_room(detail::SweepRoom& room, double margin) const;
  static void wait_after_failure(detail::SweepRoom& room);
  void pivot_face_events();
  bool rest_on_one_line(Pose& pose, double reach);
  Walk walk();
  bool free_at(double pitch) const;
  bool free_at_remembered(double pitch);
  void assemble(Pose& pose, double pitch) const;
  void classify(Pose& pose, double pitch);
  Contact terrain_contact(Feature f, const Vec2& point, int piece);  // keeps its jet

  const Model& m_;
  const Terrain& t_;
  Workspace& ws_;
  Relative rel_;
  Vec2 p_A_ = Vec2::Zero();
  double theta_A_ = 0, lo_ = 0, hi_ = 0;
  Rotation to_window_{0.0};             // by θ_A
  double range_lo_ = 0, range_hi_ = 0;  // events are kept with pitches in (range_lo_, range_hi_]
  // The range's pitches within the window: within the turn range_half_ of range_mid_, widened by
  // kRangeTol (a quarter turn about θ_A: the whole window). range_cone_: their directions.
  Rotation range_mid_{0.0}, range_half_{0.0};
  Cone range_cone_;
  // The unit directions of range_cone_'s edges (not `all`), found once a range: every segment's
  // tangency search reads them.
  std::pair<Vec2, Vec2> range_edges_;
  bool range_edges_found_ = false;
  const std::pair<Vec2, Vec2>& range_edges() {
    if (!range_edges_found_) range_edges_ = range_cone_.edges(), range_edges_found_ = true;
    return range_edges_;
  }
  // The terrain's jet bounds and sampling step, asked once a pose where an analytic piece is in
  // reach (each a virtual call; the step a division).
  JetBounds smooth_bounds_;
  double sample_step_ = 0;
  // The directions of each segment's points over the range, made where vertices, arcs or
  // analytic pieces need them.
  std::array<Cone, 3> segment_cone_;
  // The x extents of the robot's points (hip A, hip B, tip B), segments and whole body over the
  // range: where their events can be (set_extents).
  std::array<std::pair<double, double>, 3> point_extent_, segment_extent_;
  std::pair<double, double> robot_extent_;  // the three segments' together
  std::array<Vec2, 3> point_ahead_;         // each point's direction at the range's middle pitch
  bool extents_ = false;                    // else every piece and vertex is within
  bool has_arcs_ = false, has_smooth_ = false;
  bool first_pass_ = false;  // the first range of deferred events, from the top of the window
  Vec2 previous_pivot_ = Vec2::Zero();  // the workspace's last pose's, set by solve (NaN: none)
  double top_ = kInf;                   // no piece within reach rises above this
  Cone point_cone(const Vec2& p_unit) const;
  // The walk's clearance tests of this pose: a second walk, after the deferred events, repeats
  // the tests of the intervals those did not split, at the same pitches.
  // Left uninitialised: only the first n_tested_ are read, and a pose need not clear them.
  struct Tested {
    double pitch;
    bool free;
  };
  std::array<Tested, 32> tested_;
  int n_tested_ = 0;
  int vertex_A_ = -1;
  long piece_A_ = -1;      // the piece foot A stands on (off a vertex)
  Jet jet_A_;              // and the terrain's jet there
  bool smooth_A_ = false;  // that piece is analytic
};

bool Solver::place_foot_a(double q, Pose& pose) {
  Contact& c = pose.contacts[0];
  c.feature = Feature::A_tip;
  // On a vertex (the highest, where a vertical face has two at one x).
  vertex_A_ = -1;
  piece_A_ = -1;
  smooth_A_ = false;
  for (int i = 0; i < static_cast<int>(ws_.vertices.size()); ++i) {
    const Vertex& v = ws_.vertices[i];
    if (std::abs(v.point.x() - q) <= kVertexSnap &&
        (vertex_A_ < 0 || v.point.y() > ws_.vertices[vertex_A_].point.y()))
      vertex_A_ = i;
  }
  if (vertex_A_ >= 0) {
    const Vertex& v = ws_.vertices[vertex_A_];
    p_A_ = v.point;
    c.point_W = v.point;
    c.normal_count = 2;
    c.normals_W = {perp(v.t_in), perp(v.t_out)};
    c.normal_W = (c.normals_W[0] + c.normals_W[1]).normalized();
    const double a_in = angle_of(v.t_in);
    theta_A_ = a_in + wrap_near(angle_of(v.t_out) - a_in, 0.0) / 2;
    to_window_ = Rotation(theta_A_);
    c.tangent_angle = theta_A_;
    c.on_vertex = true;
    c.piece = v.piece_in;
    return true;
  }
  for (const Piece& pc : ws_.pieces) {
    if (piece::vertical(pc) || q < piece::x_lo(pc) || q > piece::x_hi(pc)) continue;
    jet_A_ = piece::jet_at(t_, pc, q);
    smooth_A_ = pc.kind == PieceKind::smooth;
    if (smooth_A_) ws_.contact_jets[0] = {&t_, q, pc.index, jet_A_};
    p_A_ = {q, jet_A_.h};
    // On an analytic piece the tangent from the jet's slope: the bits tangent_at gives, without
    // evaluating the terrain again.
    const Vec2 tg =
        smooth_A_ ? Vec2(Vec2(1.0, jet_A_.dh).normalized()) : piece::tangent_at(t_, pc, p_A_);
    c.point_W = p_A_;
    c.normal_count = 1;
    c.normal_W = perp(tg);
    c.normals_W = {c.normal_W, c.normal_W};
    // Along an analytic piece a sweep's tangents differ from pose to pose: no memo.
    theta_A_ = smooth_A_ ? angle_of(tg) : memo_angle_of(ws_.tangent_angles[0], tg);
    to_window_ = Rotation::between(Vec2::UnitX(), tg);
    c.tangent_angle = theta_A_;
    c.on_vertex = false;
    c.piece = pc.index;
    piece_A_ = pc.index;
    return true;
  }
  return false;
}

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
    if (hip && has_smooth_ && hip_room(ws_.hip_clear[n], p, rho, ahead)) continue;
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
      piece::circle_intersections(t_, pc, p_A_, rho, hits, wanted);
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
    const auto inner = [&](const Vec2& touch, const Rotation& rot) {
      const double s = (rot.inverse(touch - p_A_) - q0).dot(e) / len;
      return s > kEndTol && s < 1 - kEndTol;
    };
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

// A segment's line tangent to the analytic graph at X(x): the tangent line at X passes at the
// segment's offset c_s from the pivot, χ(x) = (h − y_A) − h′·(x − x_A) − σ·c_s·√(1 + h′²) = 0 for
// a side σ. The touch point is at the distance from the pivot of some point of the segment, and
// in the terrain's height band, which bounds |x − x_A| ≤ X. With D = √(1 + h′²),
//   χ′ = −h″·(x − x_A) − σ·c_s·h′h″/D,
//   χ″ = −h‴·(x − x_A) − h″ − σ·c_s·(h″²/D³ + h′h‴/D),
// so |χ″| ≤ d3·X + d2 + |c_s|(d2² + d3) and |χ‴| ≤ d4·X + 2·d3 + |c_s|(4·d2·d3 + 3·d2³ + d4)
// (|h′| ≤ D, D ≥ 1) certify the search. Only pitches in (range_lo_, range_hi_] are wanted: the
// pitch is atan h′ plus a constant, so that bounds h′, a second guard.
template <class Inner>
void Solver::smooth_tangencies(int k, const Vec2& e, double c_s, double r_min, double r_max,
                               int piece_i, const Inner& inner) {
  const Piece& pc = ws_.pieces[piece_i];
  const auto& from_A = m_.robot.from_tip_A();
  const double phi_e = from_A.line_angle[k];
  const JetBounds& jb = smooth_bounds_;
  const double p_lo = std::max(lo_, range_lo_), p_hi = std::min(hi_, range_hi_);
  // The pitches side σ can give, centre + atan h′ (|h′| ≤ d1), against the range wanted: the
  // cheapest test first.
  const double half = jb.slope_angle;
  const auto reaches_from = [&](double sign) {
    const double centre = wrap_near((sign < 0 ? kPi : 0.0) - phi_e, theta_A_);
    return centre + half > p_lo && centre - half < p_hi;
  };
  const std::array<bool, 2> reach_side{reaches_from(1.0), c_s != 0.0 && reaches_from(-1.0)};
  const auto reaches = [&](double sign) { return reach_side[sign < 0 ? 1 : 0]; };
  if (!reach_side[0] && !reach_side[1]) return;
  const double X = r_max * (1 + 1e-9), ac = std::abs(c_s);
  // No touch point within d_lo of x_A, found where first wanted. The segment's points are r_min
  // or more from the pivot, and the touch point is in the band. Leg A's line passes through the
  // pivot, where χ has a double root: keep clear of it. Where h″ keeps its sign, the graph lies
  // strictly on one side of each tangent line, so no tangent line there passes through the
  // pivot, a point of the graph: no tangency of leg A within the radius r about x_A over which
  // |h″ − h″(x_A)| ≤ |h‴(x_A)|·r + d4·r²/2 stays below |h″(x_A)|.
  double d_lo = numeric::kNaN;
  const auto find_d_lo = [&] {
    if (d_lo == d_lo) return d_lo;
    const double dy = std::max(std::abs(jb.h_hi - p_A_.y()), std::abs(jb.h_lo - p_A_.y()));
    const double d_min = std::sqrt(std::max(r_min * r_min - dy * dy, 0.0)) * (1 - 1e-9);
    double gap = 0.0;
    if (k == 0) {
      // Foot A's jet where it stands on the analytic piece (off a vertex).
      const Jet j = smooth_A_ ? jet_A_ : t_.smooth_jet(p_A_.x());
      const double a2 = std::abs(j.d2h), a3 = std::abs(j.d3h);
      const double convex = 2 * a2 / (a3 + std::sqrt(a3 * a3 + 2 * jb.d4 * a2)) * (1 - 1e-9);
      gap = std::max(1e-9 * (1 + std::abs(p_A_.x())), convex);
    }
    d_lo = std::max(d_min, gap);
    return d_lo;
  };
  // A side a fine sweep showed clear with room for this pose is not searched (covers).
  std::array<bool, 2> spared{false, false};
  auto& kept = ws_.tangency_clear[k];
  if (kept[0].terrain.get() == m_.terrain.get() || kept[1].terrain.get() == m_.terrain.get()) {
    bool all_spared = true;
    for (double sign : {1.0, -1.0}) {
      if (sign < 0 && c_s == 0.0) break;
      if (!reaches(sign)) continue;
      const int side = sign < 0 ? 1 : 0;
      spared[side] = covers(kept[side], k, c_s, r_min, r_max, find_d_lo());
      if (spared[side]) ++ws_.tangency_searches_spared;
      all_spared = all_spared && spared[side];
    }
    if (all_spared) return;
  }
  // A fine sweep, where the pivot moved χ by little since the last pose: a side is shown clear
  // with room for the next poses (TangencyClear), over the x region of the pitch range widened
  // by kSweepTurn, of the band widened by the margin, widened by the margin; the range stays
  // under a half-turn.
  const double step =
      std::abs(p_A_.y() - previous_pivot_.y()) + jb.d1 * std::abs(p_A_.x() - previous_pivot_.x());
  const double margin = std::max(kSweepMargin * r_max, kSweepPoses * step);
  const bool fine = first_pass_ && !range_cone_.all && range_cone_.c > 0.01 &&
                    kSweepPoses * step <= kSweepMarginLimit * r_max;
  static const Rotation turn(kSweepTurn);
  double room_lo = kInf, room_hi = -kInf;  // found where first wanted
  const auto find_room = [&] {
    if (room_lo <= room_hi) return;
    const Rotation wide_half = wider_half();
    const auto& d = from_A.directions[k];
    const Cone wider =
        Cone::swept(range_mid_, wide_half.c, wide_half.s, d.mid, d.cos_half, d.sin_half);
    room_lo = p_A_.x() - X - margin;
    room_hi = p_A_.x() + X + margin;
    if (!wider.all) {
      const auto [e_lo, e_hi] =
          sector_band_extent(p_A_, r_min, r_max, wider, jb.h_lo - margin, jb.h_hi + margin);
      room_lo = std::max(room_lo, e_lo - margin);
      room_hi = std::min(room_hi, e_hi + margin);
    }
  };
  // What a side shown clear keeps: what covers reads.
  const auto keep = [&](detail::TangencyClear& clear) {
    const auto& d = from_A.directions[k];
    keep_room(clear, margin);
    clear.c_s = c_s, clear.r_min = r_min, clear.r_max = r_max, clear.line_angle = phi_e;
    clear.body = {d.mid.x(), d.mid.y(), d.cos_half, d.sin_half};
    clear.gap = std::max(find_d_lo() - margin, 0.0);
  };
  double x_lo = std::max(pc.p0.x(), p_A_.x() - X), x_hi = std::min(pc.p1.x(), p_A_.x() + X);
  // At a pitch in the range the segment's points lie in its cone of directions about the pivot.
  if (!segment_cone_[k].all) {
    const auto [e_lo, e_hi] =
        sector_band_extent(p_A_, r_min, r_max, segment_cone_[k], jb.h_lo, jb.h_hi);
    x_lo = std::max(x_lo, e_lo);
    x_hi = std::min(x_hi, e_hi);
    if (!(x_lo < x_hi)) {
      // Nothing to search; where the room is empty too, the next poses need not look.
      if (fine) {
        find_room();
        if (!(room_lo < room_hi))
          for (double sign : {1.0, -1.0})
            if (!(sign < 0 && c_s == 0.0) && reaches(sign) && !spared[sign < 0 ? 1 : 0])
              keep(ws_.tangency_clear[k][sign < 0 ? 1 : 0]);
      }
      return;
    }
  }
  find_d_lo();
  // The guards are h″, whose slope is h‴ and second derivative h⁗, and h′'s distance outside
  // the slopes wanted, whose slope is ±h″ and second derivative ±h‴. |x − x_A| ≤ reach.
  const auto certificate = [&](double reach) {
    return numeric::Certificate{
        jb.d3 * reach + jb.d2 + ac * (jb.d2 * jb.d2 + jb.d3),
        jb.d4 * reach + 2 * jb.d3 + ac * (4 * jb.d2 * jb.d3 + 3 * jb.d2 * jb.d2 * jb.d2 + jb.d4),
        {jb.d3, jb.d2},
        {jb.d4, jb.d3}};
  };
  const numeric::Certificate cert = certificate(X);
  const double min_width = sample_step_ / 1024.0;
  const auto& pitch_edges = range_edges();  // read only where the range is not `all`
  // A wide search is made in two halves of the range, each over the x extent of the segment's
  // sector over its own pitches and for its own slopes: the touch points no half's sector
  // reaches are not searched (the Fourier zig-zag's spine: 0.39× the evaluations of χ). Wide:
  // over an extent of more than kSplitSteps of the terrain's sample steps, where the cells are
  // many and cost more than the halves' extents. Each half's middle and width by the half-angle
  // formulas, without trigonometry.
  struct Half {
    double x_lo, x_hi;
    Vec2 lo_edge, hi_edge;
  };
  std::array<Half, 2> halves{};
  const bool split = !range_cone_.all && x_hi - x_lo > kSplitSteps * sample_step_;
  bool halves_found = false;
  const auto find_halves = [&] {
    if (halves_found) return;
    halves_found = true;
    const double hc = std::sqrt(0.5 * (1 + range_half_.c)), hs = range_half_.s / (2 * hc);
    const auto& d = from_A.directions[k];
    for (int h = 0; h < 2; ++h) {
      const double sine = h == 0 ? -hs : hs;  // the half's middle, turned from the range's
      const Rotation to_mid = Rotation::between(
          Vec2::UnitX(),
          Vec2(range_mid_.c * hc - range_mid_.s * sine, range_mid_.s * hc + range_mid_.c * sine));
      const Cone cone = Cone::swept(to_mid, hc, hs, d.mid, d.cos_half, d.sin_half);
      Half& half_range = halves[h];
      half_range.x_lo = x_lo, half_range.x_hi = x_hi;
      if (!cone.all) {
        const auto [e_lo, e_hi] = sector_band_extent(p_A_, r_min, r_max, cone, jb.h_lo, jb.h_hi);
        half_range.x_lo = std::max(x_lo, e_lo);
        half_range.x_hi = std::min(x_hi, e_hi);
      }
      const Vec2 mid(range_mid_.c, range_mid_.s);
      half_range.lo_edge = h == 0 ? pitch_edges.first : mid;
      half_range.hi_edge = h == 0 ? mid : pitch_edges.second;
    }
  };
  for (double sign : {1.0, -1.0}) {
    if (sign < 0 && c_s == 0.0) break;  // both sides are one line
    if (!reaches(sign) || spared[sign < 0 ? 1 : 0]) continue;
    // The slopes the range's pitches give the tangent, tan(pitch − centre), from the directions
    // of its ends turned by the segment's (turned a half-turn more on side −1): ±∞ where an end
    // is a quarter turn or more from the centre.
    const auto slope = [&](const Vec2& end, double unbounded) {
      const Vec2 v =
          sign * Vec2(end.x() * e.x() - end.y() * e.y(), end.x() * e.y() + end.y() * e.x());
      return v.x() > 0 ? v.y() / v.x() : unbounded;
    };
    const double u_lo = range_cone_.all ? -kInf : slope(pitch_edges.first, -kInf);
    const double u_hi = range_cone_.all ? kInf : slope(pitch_edges.second, kInf);
    // Where h″ > 0 the tangent line runs inside the solid on both sides of X: the robot is not
    // free there at that pitch or near it, so the event changes nothing. Guard: h″ ≤ 0.
    // The slopes the guard wants: this range's, but the wider range's while it is shown clear.
    double want_lo = u_lo, want_hi = u_hi;
    const auto chi = [&](double x) {
      const Jet j = t_.smooth_jet(x);
      const double D = std::sqrt(1 + j.dh * j.dh), dx = x - p_A_.x(), sc = sign * c_s;
      numeric::ValueSlope v{
          (j.h - p_A_.y()) - j.dh * dx - sc * D, -j.d2h * dx - sc * j.dh * j.d2h / D,
          -j.d3h * dx - j.d2h - sc * (j.d2h * j.d2h / (D * D * D) + j.dh * j.d3h / D)};
      v.guard = {j.d2h, std::max(want_lo - j.dh, j.dh - want_hi)};
      v.dguard = {j.d3h, j.d2h};
      return v;
    };
    detail::TangencyClear& clear = ws_.tangency_clear[k][sign < 0 ? 1 : 0];
    if (fine && clear.wait > 0) {
      --clear.wait;
    } else if (fine && (k != 0 || d_lo > margin)) {
      // |χ| > margin wherever the slope is within the widened range's: the guard h″ ≤ 0 is left
      // out, for a root it drops would still be an event of the search.
      const auto show_clear = [&] {
        find_room();
        // The room reaches beyond this pose's pieces, which end at its reach: shown only where
        // the terrain there is one analytic piece too. Always so on today's analytic terrains
        // (one piece, whatever the window); the test guards a terrain that mixes pieces.
        t_.pieces(room_lo, room_hi, ws_.room_pieces);
        if (!(ws_.room_pieces.size() == 1 && ws_.room_pieces[0].kind == PieceKind::smooth &&
              ws_.room_pieces[0].p0.x() <= room_lo && ws_.room_pieces[0].p1.x() >= room_hi))
          return false;
        const numeric::Certificate room_cert =
            certificate(std::max(p_A_.x() - room_lo, room_hi - p_A_.x()) * (1 + 1e-9));
        const double room_gap = d_lo - margin;
        const auto chi_room = [&](double x) {
          numeric::ValueSlope v = chi(x);
          v.guard[0] = numeric::kNaN;
          return v;
        };
        const auto shown_over = [&](double a, double b) {
          return numeric::clear_of(chi_room, a, b, room_cert, margin, min_width);
        };
        want_lo = u_lo == -kInf ? -kInf : slope(turn.inverse(pitch_edges.first), -kInf);
        want_hi = u_hi == kInf ? kInf : slope(turn(pitch_edges.second), kInf);
        const bool shown = room_gap > 0
                               ? shown_over(room_lo, std::min(room_hi, p_A_.x() - room_gap)) &&
                                     shown_over(std::max(room_lo, p_A_.x() + room_gap), room_hi)
                               : shown_over(room_lo, room_hi);
        want_lo = u_lo, want_hi = u_hi;
        return shown;
      };
      if (show_clear()) {
        keep(clear);
        if (covers(clear, k, c_s, r_min, r_max, d_lo)) {
          ++ws_.tangency_searches_spared;
          continue;
        }
      } else {
        wait_after_failure(clear);
      }
    }
    ws_.samples.clear();
    // Over the cells of [x_lo, x_hi] whatever is wanted, so that each root has one bracket.
    const auto search = [&](numeric::Within within) {
      if (d_lo > 0) {
        numeric::isolate_roots(chi, x_lo, std::min(x_hi, p_A_.x() - d_lo), cert, min_width,
                               ws_.samples, within);
        numeric::isolate_roots(chi, std::max(x_lo, p_A_.x() + d_lo), x_hi, cert, min_width,
                               ws_.samples, within);
      } else {
        numeric::isolate_roots(chi, x_lo, x_hi, cert, min_width, ws_.samples, within);
      }
    };
    if (split) {
      find_halves();
      for (const Half& half_range : halves) {
        want_lo = slope(half_range.lo_edge, -kInf);
        want_hi = slope(half_range.hi_edge, kInf);
        if (half_range.x_lo < half_range.x_hi) search({half_range.x_lo, half_range.x_hi});
      }
      want_lo = u_lo, want_hi = u_hi;
      // In increasing x, as one search finds them; a root both halves find, once (the same bits).
      std::sort(ws_.samples.begin(), ws_.samples.end());
      ws_.samples.erase(std::unique(ws_.samples.begin(), ws_.samples.end()), ws_.samples.end());
    } else {
      search({});
    }
    for (double x : ws_.samples) {
      const Jet j = t_.smooth_jet2(x);
      const Vec2 touch(x, j.h), tg = sign * Vec2(1.0, j.dh).normalized();
      const double pitch = angle_of(tg) - phi_e;
      if (inner(touch, Rotation(pitch))) add(pitch, feature_on_segment(k, 0.5), touch, -1, piece_i);
    }
  }
}

// Whether `clear` covers this pose's search of segment k (its offset c_s, its points' distances
// [r_min, r_max] from the pivot, its line's angle, none within d_lo of x_A searched): then the
// search would add no event. An event `add` keeps has its pitch in this pose's range, and
// `inner` puts its touch point on the segment, so:
// - its pitch is within the range shown clear (mid ± half, this range's middle and half-width
//   inside it), so the tangent's slope is within the slopes shown clear;
// - its touch point lies in the segment's sector over that range about this pivot and in the
//   band, which for a pivot moved by under the margin in x and in y is within the room shown
//   clear (the band and the x extent were widened by the margin), and outside the gap about x_A
//   left out there, which this pose's gap covers;
// - χ differs from the one shown clear by (y_A′ − y_A) − h′·(x_A′ − x_A), at most
//   |Δy_A| + d1·|Δx_A|, under half the margin, so it cannot vanish there.
bool Solver::covers(const detail::TangencyClear& clear, int k, double c_s, double r_min,
                    double r_max, double d_lo) const {
  if (!range_within(clear)) return false;
  const auto& d = m_.robot.from_tip_A().directions[k];
  const double dx = std::abs(p_A_.x() - clear.x_A), dy = std::abs(p_A_.y() - clear.y_A);
  return clear.c_s == c_s && clear.r_min == r_min && clear.r_max == r_max &&
         clear.line_angle == m_.robot.from_tip_A().line_angle[k] &&
         clear.body == std::array<double, 4>{d.mid.x(), d.mid.y(), d.cos_half, d.sin_half} &&
         dx < clear.margin && dy < clear.margin &&
         dy + smooth_bounds_.d1 * dx < 0.5 * clear.margin &&
         (clear.gap <= 0 || (d_lo > 0 && p_A_.x() - d_lo <= clear.x_A - clear.gap &&
                             p_A_.x() + d_lo >= clear.x_A + clear.gap));
}

Rotation Solver::wider_half() const {
  static const Rotation turn(kSweepTurn);
  return Rotation::between(Vec2::UnitX(), turn(Vec2(range_half_.c, range_half_.s)));
}

// Whether this pose's pitch range (its middle and half-width) lies within the room's, on the
// room's terrain: the middles closer than the difference of the half-widths.
bool Solver::range_within(const detail::SweepRoom& room) const {
  return room.terrain.get() == m_.terrain.get() && !range_cone_.all &&
         range_half_.c >= room.half_c &&
         range_mid_.c * room.mid_c + range_mid_.s * room.mid_s >=
             room.half_c * range_half_.c + room.half_s * range_half_.s;
}

// The room kept is 10⁻⁶ rad inside the range widened by kSweepTurn that was shown clear, against
// the rounding of the ranges compared.
void Solver::keep_room(detail::SweepRoom& room, double margin) const {
  static const Rotation turn_in(kSweepTurn - 1e-6);
  room.terrain = m_.terrain;
  room.x_A = p_A_.x(), room.y_A = p_A_.y(), room.margin = margin;
  room.mid_c = range_mid_.c, room.mid_s = range_mid_.s;
  const Vec2 half = turn_in(Vec2(range_half_.c, range_half_.s));
  room.half_c = half.x(), room.half_s = half.y();
  room.wait = room.failures = 0;
}

// Each failure in a row doubles the wait (up to 64 times).
void Solver::wait_after_failure(detail::SweepRoom& room) {
  room.terrain.reset();
  room.wait = kSweepWait << std::min(room.failures, 6);
  ++room.failures;
}

// Whether hip p's search need not run, for a room shown clear covers it: one shown for an earlier
// pose of a fine sweep, or one shown now. A fine sweep's pose shows its room when the pivot moved
// by under 1/16 of the margin since the last pose (the margin 10⁻³ of ρ = |p|, or 16 steps):
// g = |X − p_A|² − ρ², whose roots are where the hip's circle meets the terrain, is shown to keep
// |g| > (2ρ + margin)·margin over the x ranges of the circle's points at the pitches of the range
// widened by kSweepTurn with heights within the margin of the terrain's band, widened by the
// margin (circle_clear).
bool Solver::hip_room(detail::HipClear& clear, const Vec2& p, double rho, const Vec2& ahead) {
  if (covers(clear, p)) return ++ws_.hip_searches_spared, true;
  const double step = (p_A_ - previous_pivot_).norm();  // NaN on a first pose: not fine
  if (!(first_pass_ && !range_cone_.all && range_cone_.c > 0.01 &&
        kSweepPoses * step <= kSweepMarginLimit * rho))
    return false;
  if (clear.wait > 0) return --clear.wait, false;
  const double margin = std::max(kSweepMargin * rho, kSweepPoses * step);
  const auto wanted = piece::Directions::around(ahead, wider_half(), kDirectionSlack);
  // The room reaches beyond this pose's pieces: shown only where the terrain there is one
  // analytic piece (as for the tangencies).
  const double reach = rho + 2 * margin;
  t_.pieces(p_A_.x() - reach, p_A_.x() + reach, ws_.room_pieces);
  if (ws_.room_pieces.size() != 1 || !piece::circle_clear(t_, ws_.room_pieces[0], p_A_, rho, wanted,
                                                          margin, (2 * rho + margin) * margin)) {
    wait_after_failure(clear);
    return false;
  }
  keep_room(clear, margin);
  clear.point = p;
  return ++ws_.hip_searches_spared, true;
}

// Whether `clear` covers this pose's search of hip p: then the search would add no event. An
// event `add` keeps has its pitch in this pose's range, within the room's, so its point X lies on
// the circle of radius ρ about this pivot in a direction the room was shown clear in. Moved by
// −Δp (Δp: this pivot less the room's, |Δp| < margin), X lands on the room's circle in that
// direction at a height within the margin of the band, so X lies in the x ranges shown clear;
// and there |X − p_A,room| is within |Δp| of ρ, so the room's g at X is at most
// 2ρ|Δp| + |Δp|² < (2ρ + margin)·margin: no such X.
bool Solver::covers(const detail::HipClear& clear, const Vec2& p) const {
  const double dx = p_A_.x() - clear.x_A, dy = p_A_.y() - clear.y_A;
  return range_within(clear) && clear.point == p && dx * dx + dy * dy < clear.margin * clear.margin;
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

// Foot A on a line that is the whole terrain within the robot's reach (a slope, a long flat):
// each robot point is on the solid's side of the line over one half-turn of pitch, starting where
// it meets the line ahead of the pivot, so the free set is one interval of the window between
// closed-form events, and the rest pitch is its lower end: no walk. A point that meets the line
// ahead at the window's lower edge (hip A: the legs stand square to the spine) is free over the
// whole window. Returns false, for the walk to decide, when an event falls at the window's upper
// edge, the interval shrinks to a point or it could reach an edge.
bool Solver::rest_on_one_line(Pose& pose, double reach) {
  if (ws_.pieces.size() != 1 || !ws_.vertices.empty()) return false;
  const Piece& pc = ws_.pieces[0];
  if (pc.kind != PieceKind::line || piece::vertical(pc) || pc.p0.x() > p_A_.x() - reach ||
      pc.p1.x() < p_A_.x() + reach)
    return false;
  constexpr double kEdge = 1e-9;  // rad: events this close to the window's edges or each other
  const Vec2 t = (pc.p1 - pc.p0).normalized();
  double lower = lo_, upper = hi_;
  bool held = false, edge = false;
  Vec2 rest_point = Vec2::Zero();  // the point at the lower end, relative to the pivot
  const std::pair<Vec2, Feature> points[] = {
      {rel_.H1, Feature::spine}, {rel_.H2, Feature::spine}, {rel_.B, Feature::B_tip}};
  for (int i = 0; i < 3; ++i) {
    const auto& [p, f] = points[i];
    const double rho = m_.robot.from_tip_A().distance[i];  // |p|
    if (rho == 0) return false;
    // At pitch `ahead` the point lies on the line ahead of the pivot (its polar angle turned onto
    // the line's); raising the nose lifts it.
    const double ahead = theta_A_ - m_.robot.from_tip_A().angle[i];
    if (std::abs(ahead - hi_) < kEdge) return false;
    if (std::abs(ahead - lo_) < kEdge) {
      edge = true;
    } else if (ahead > lo_ && ahead < hi_) {
      if (!held || ahead > lower) lower = ahead, rest_point = p;
      held = true;
      ws_.events.push_back({ahead, f, p_A_ + rho * t, -1, 0});
    } else {
      // Free up to where it meets the line behind the pivot, half a turn on.
      const double behind = ahead < lo_ ? ahead + kPi : ahead - kPi;
      upper = std::min(upper, behind);
      ws_.events.push_back({behind, f, p_A_ - rho * t, -1, 0});
    }
  }
  if (std::abs(lower - upper) <= kEdge || (edge && (!held || lower > hi_ - 2 * kEdge)))
    return false;
  if (lower > upper || !held) {
    pose.reason = lower > upper ? NoPoseReason::body_inside : NoPoseReason::out_of_reach;
    return true;
  }
  pose.status = PoseStatus::ok;
  // The body turned so that the resting point's direction lies along the line: no trigonometry.
  place(rel_, p_A_, lower, pose, Rotation::between(rest_point.normalized(), t));
  classify(pose, lower);
  return true;
}

bool Solver::free_at_remembered(double pitch) {
  for (int i = 0; i < n_tested_; ++i)
    if (tested_[i].pitch == pitch) return tested_[i].free;
  const bool free = free_at(pitch);
  if (n_tested_ < static_cast<int>(tested_.size())) tested_[n_tested_++] = {pitch, free};
  return free;
}

bool Solver::free_at(double pitch) const {
  // Whether a segment is inside does not depend on the others, so the order is free: leg B
  // first, then leg A, then the spine. Below the rest pitch, where most tests find the robot not
  // free, tip B is usually what went in, and the test stops at the first segment inside. (Trying
  // first the segment found inside last cost more than it saved.)
  // A segment wholly above every piece within reach (the spine, most often) is not inside.
  const auto segs = placed_segments(rel_, p_A_, Rotation(pitch));
  for (int k : {2, 0, 1})
    if (std::min(segs[k].a.y(), segs[k].b.y()) <= top_ &&
        piece::enters_solid(t_, ws_.pieces, segs[k], kTouchTol))
      return false;
  return true;
}

void Solver::assemble(Pose& pose, double pitch) const { place(rel_, p_A_, pitch, pose); }

Contact Solver::terrain_contact(Feature f, const Vec2& point, int piece_i) {
  Contact c;
  c.feature = f;
  c.point_W = point;
  for (const Vertex& v : ws_.vertices) {
    if ((v.point - point).norm() > kOnVertexTol) continue;
    c.point_W = v.point;
    c.normal_count = 2;
    c.normals_W = {perp(v.t_in), perp(v.t_out)};
    c.normal_W = (c.normals_W[0] + c.normals_W[1]).normalized();
    c.on_vertex = true;
    c.piece = v.piece_in;
    c.tangent_angle = memo_angle_of(ws_.tangent_angles[1], tangent_of_normal(c.normal_W));
    return c;
  }
  const Piece& pc = ws_.pieces[piece_i];
  // On an analytic piece the whole jet, kept for the pose's derivatives; the tangent from its
  // slope is the one tangent_at gives, to the bit.
  Vec2 tg;
  if (pc.kind == PieceKind::smooth) {
    const Jet j = piece::jet_at(t_, pc, point.x());
    ws_.contact_jets[1] = {&t_, point.x(), pc.index, j};
    tg = Vec2(1.0, j.dh).normalized();
  } else {
    tg = piece::tangent_at(t_, pc, point);
  }
  c.normal_W = perp(tg);
  c.normals_W = {c.normal_W, c.normal_W};
  c.normal_count = 1;
  c.piece = pc.index;
  // On the straight piece foot A stands on, the tangent is foot A's: its angle is known.
  const bool on_A_line = pc.kind == PieceKind::line && vertex_A_ < 0 && pc.index == piece_A_;
  c.tangent_angle = on_A_line                      ? theta_A_
                    : pc.kind == PieceKind::smooth ? angle_of(tg)
                                                   : memo_angle_of(ws_.tangent_angles[1], tg);
  return c;
}

void Solver::classify(Pose& pose, double pitch) {
  const detail::PitchEvent* best = nullptr;
  for (const auto& ev : ws_.events) {
    if (std::abs(ev.pitch - pitch) > kMergeTol) continue;
    if (ev.feature == Feature::A_leg || ev.feature == Feature::spine) pose.body_contact = true;
    if (!best || priority(ev.feature) < priority(best->feature)) best = &ev;
  }
  // The rest pitch is always an event's: anything else is a defect of the search, not an outcome.
  if (!best)
    throw std::logic_error(
        fmt::format("rest pose at q = {}: no event at the rest pitch {}", pose.q, pitch));
  // Only leg A, tangent at its own tip to a curved face, holds the nose: a side contact of leg A.
  const Feature best_feature = best->feature == Feature::A_tip ? Feature::A_leg : best->feature;
  if (best_feature == Feature::A_leg) pose.body_contact = true;
  Contact& c = pose.contacts[1];
  if (best->feature == Feature::B_tip) {
    const int piece_i = best->piece >= 0 ? best->piece : 0;
    c = terrain_contact(Feature::B_tip, pose.feet_W[1], piece_i);
  } else if (best->vertex >= 0) {
    // A robot side resting on a convex vertex: the segment's normal, away from the solid.
    const Vertex& v = ws_.vertices[best->vertex];
    const auto segs = placed_segments(rel_, p_A_, Rotation(pitch));
    const int k = best_feature == Feature::A_leg ? 0 : best_feature == Feature::B_leg ? 2 : 1;
    Vec2 n = perp((segs[k].b - segs[k].a).normalized());
    if (n.dot(perp(v.t_in) + perp(v.t_out)) < 0) n = -n;
    c.feature = best_feature;
    c.point_W = v.point;
    c.normal_W = n;
    c.normals_W = {n, n};
    c.normal_count = 1;
    c.on_vertex = true;
    c.piece = v.piece_in;
    c.tangent_angle = angle_of(tangent_of_normal(n));
  } else {
    c = terrain_contact(best->feature, best->point_W, best->piece);
  }
  // The seed's zig-zag cases: both tips on faces.
  if (t_.kind() == TerrainKind::zigzag && c.feature == Feature::B_tip && !c.on_vertex &&
      !pose.contacts[0].on_vertex) {
    const ZigzagFace fa = zigzag_face(pose.contacts[0].piece), fb = zigzag_face(c.piece);
    const bool ga = fa == ZigzagFace::gap, gb = fb == ZigzagFace::gap;
    if (ga && gb)
      pose.seed_case = SeedCase::gap_gap;
    else if (ga || gb)
      pose.seed_case = SeedCase::face_gap;
    else if (fa == ZigzagFace::falling && fb == ZigzagFace::rising &&
             pose.contacts[0].piece != c.piece)
      pose.seed_case = SeedCase::valley;
    else if (fa == ZigzagFace::rising && fb == ZigzagFace::falling)
      pose.seed_case = SeedCase::ridge;
    else
      pose.seed_case = SeedCase::same_face;
  }
}

Pose Solver::solve(double q) {
  Pose pose;
  pose.q = q;
  ws_.contact_jets[0].x = ws_.contact_jets[1].x = numeric::kNaN;
  if (!std::isfinite(q) || std::abs(q) > kMaxCoordinate || q < t_.x_min() || q > t_.x_max()) {
    pose.reason = NoPoseReason::outside_terrain;
    return pose;
  }
  const auto& rho = m_.robot.from_tip_A().distance;  // |H1|, |H2|, |B|
  const double reach = std::max({rho[0], rho[1], rho[2]});
  const double margin = 1e-6 * (1 + reach);
  // The vertices of the pieces within reach: the last pose's where its pieces were the same
  // lines and arcs, whose vertices depend on nothing else (whatever terrain they came from).
  t_.pieces(q - reach - margin, q + reach + margin, ws_.fetched);
  const bool same = ws_.fetched.size() > 1 && same_lines_and_arcs(ws_.fetched, ws_.pieces);
  std::swap(ws_.fetched, ws_.pieces);
  if (!same) {
    ws_.vertices.clear();
    piece::vertices_between(t_, ws_.pieces, ws_.vertices);
  }
  if (!place_foot_a(q, pose)) {
    pose.reason = NoPoseReason::outside_terrain;
    return pose;
  }
  previous_pivot_ = ws_.pivot;
  ws_.pivot = p_A_;
  lo_ = theta_A_ - kPi / 2;
  hi_ = theta_A_ + kPi / 2;
  pose.window_lo = lo_;
  pose.window_hi = hi_;

  ws_.events.clear();
  if (rest_on_one_line(pose, reach + margin)) return pose;
  ws_.events.clear();
  has_arcs_ = has_smooth_ = false;
  top_ = -kInf;
  for (const Piece& pc : ws_.pieces) {
    has_arcs_ = has_arcs_ || pc.kind == PieceKind::arc;
    if (pc.kind == PieceKind::smooth && !has_smooth_)
      has_smooth_ = true, smooth_bounds_ = t_.smooth_bounds(), sample_step_ = t_.sample_step();
    top_ = std::max({top_, pc.p0.y(), pc.p1.y(),
                     pc.kind == PieceKind::arc      ? pc.centre.y() + pc.radius
                     : pc.kind == PieceKind::smooth ? smooth_bounds_.h_hi
                                                    : -kInf});
  }
  set_range(lo_, hi_);
  // Only the events above the rest pitch, and the interval under it, decide the rest pose. Tip
  // B's events and the pivot's faces are found over the whole window; the others (the hips', the
  // terrain vertices', the tangencies) only down to a pitch `want`, first just under tip B's
  // highest event, where tip B most often holds the rest pose. The walk over what is found gives
  // the pitch found not free under the rest pitch; while that is below what was searched, the
  // search goes on down to it and the walk again. The walk then rests on every event above that
  // pitch, so its answer is the full search's, without the events under it (most of them, and
  // on analytic pieces the dearest).
  point_events(false);
  pivot_face_events();
  double want = lo_;
  const detail::PitchEvent* top_B = nullptr;  // read before the events grow
  for (const auto& ev : ws_.events)
    if (ev.feature == Feature::B_tip && ev.pitch - kWitnessGap - kRangeTol > want)
      want = ev.pitch - kWitnessGap - kRangeTol, top_B = &ev;
  // The pitch `want` as a direction: the event's (from its point) turned down by kWitnessGap +
  // kRangeTol (cosine and sine to double precision by their series' first two terms).
  const bool from_B = top_B != nullptr;
  Vec2 want_direction = Vec2::UnitX();
  if (from_B) {
    constexpr double g = kWitnessGap + kRangeTol;
    const Vec2 d = top_B->point_W - p_A_, e = Vec2(rel_.B.dot(d), cross(rel_.B, d)).normalized();
    want_direction = Rotation::between(Vec2::UnitX(), e)(Vec2(1 - g * g / 2, -(g - g * g * g / 6)));
  }
  double searched = hi_ + kRangeTol;  // every event above this is in the events
  Walk w;
  while (true) {
    const std::size_t before = ws_.events.size();
    set_range(want, searched, from_B && searched > hi_ ? &want_direction : nullptr);
    first_pass_ = searched > hi_;
    point_events(true);
    vertex_events();
    tangency_events(PieceKind::arc);
    tangency_events(PieceKind::smooth);
    const bool walked = searched <= hi_;
    searched = want;
    if (walked && ws_.events.size() == before) break;  // the last walk stands
    w = walk();
    want = w.reason == NoPoseReason::none ? w.below - kRangeTol : lo_;
    if (want >= searched) break;
  }
  if (w.reason != NoPoseReason::none) {
    pose.reason = w.reason;
    return pose;
  }
  pose.status = PoseStatus::ok;
  assemble(pose, w.pitch);
  classify(pose, w.pitch);
  return pose;
}

// The interval under the rest pitch is tested close to it, not at its middle: the events still to
// be searched below the rest pitch then have a short range to cover.
Solver::Walk Solver::walk() {
  // Distinct event pitches, highest first; intervals between them are free or not as a whole.
  auto& pitches = ws_.samples;
  pitches.clear();
  for (const auto& ev : ws_.events) pitches.push_back(ev.pitch);
  std::sort(pitches.begin(), pitches.end(), std::greater<>());
  std::size_t n = 0;
  for (std::size_t i = 0; i < pitches.size(); ++i)
    if (n == 0 || pitches[n - 1] - pitches[i] > kMergeTol) pitches[n++] = pitches[i];
  pitches.resize(n);

  // Walk down: interval k lies above pitches[k] (k = n: the bottom interval).
  const auto middle = [&](std::size_t k) {
    const double top = k == 0 ? hi_ : pitches[k - 1], bottom = k == n ? lo_ : pitches[k];
    return 0.5 * (top + bottom);
  };
  Walk w;
  bool found = false;
  std::size_t k = 0;
  bool at_event = false;  // the walk stands on pitches[k] (else on interval k)
  while (true) {
    if (!at_event) {
      if (free_at_remembered(middle(k))) {
        found = true;
        break;
      }
      if (k == n) break;
      at_event = true;
      continue;
    }
    // At event k, below an interval that is not free. Where the interval below it is free, the
    // event is too (the free set is closed): test that interval first, and the event only when
    // it is not, as a free pitch alone (foot A in a corner). The walk then stands on that free
    // interval.
    if (free_at_remembered(middle(k + 1))) {
      found = true;
      ++k;
      at_event = false;
      break;
    }
    if (free_at_remembered(pitches[k])) {
      found = true;
      break;
    }
    // On to the next event, below the interval just found not free; none below the bottom one.
    if (++k == n) break;
  }
  if (!found) {
    w.reason = NoPoseReason::body_inside;
    return w;
  }
  // Lower the nose while free.
  while (true) {
    if (!at_event) {
      if (k == n) {
        w.reason = NoPoseReason::out_of_reach;
        return w;
      }
      at_event = true;  // the interval's bottom event: free by continuity of the free set
      continue;
    }
    // At an event k ≤ n − 1: the interval below it, k + 1, exists. Any of its pitches decides it;
    // one close under the event keeps short the search for the events still below.
    const double bottom = k + 1 == n ? lo_ : pitches[k + 1];
    w.below = pitches[k] - std::min(kWitnessGap, 0.5 * (pitches[k] - bottom));
    if (free_at_remembered(w.below)) {
      ++k;
      at_event = false;
      continue;
    }
    break;
  }
  w.pitch = pitches[k];
  return w;
}

}  // namespace

std::array<Segment, 3> robot_segments(const Robot& robot, const Vec2& p_A_W, double pitch) {
  const Relative rel = relative_points(robot);
  return placed_segments(rel, p_A_W, Rotation(pitch));
}

Pose placed_pose(const Robot& robot, const Vec2& p_A_W, double pitch) {
  Pose pose;
  pose.status = PoseStatus::ok;
  pose.q = p_A_W.x();
  place(relative_points(robot), p_A_W, pitch, pose);
  return pose;
}

Pose rest_pose(const Model& model, Workspace& ws, double q) { return Solver(model, ws).solve(q); }

std::string_view to_string(Feature f) {
  switch (f) {
    case Feature::A_tip:
      return "A_tip";
    case Feature::B_tip:
      return "B_tip";
    case Feature::B_leg:
      return "B_leg";
    case Feature::A_leg:
      return "A_leg";
    case Feature::spine:
      return "spine";
  }
  return "?";
}

std::string_view to_string(SeedCase c) {
  switch (c) {
    case SeedCase::none:
      return "";
    case SeedCase::same_face:
      return "same_face";
    case SeedCase::valley:
      return "valley";
    case SeedCase::ridge:
      return "ridge";
    case SeedCase::face_gap:
      return "face_gap";
    case SeedCase::gap_gap:
      return "gap_gap";
  }
  return "?";
}

std::string_view to_string(PoseStatus s) { return s == PoseStatus::ok ? "ok" : "no_pose"; }

std::string describe(const Pose& p) {
  switch (p.reason) {
    case NoPoseReason::none:
      return p.body_contact ? "ok; the body touches the terrain" : "ok";
    case NoPoseReason::outside_terrain:
      return fmt::format("foot A at q = {} is outside the terrain", p.q);
    case NoPoseReason::body_inside:
      return fmt::format(
          "with foot A at q = {} some part of the robot is inside the terrain at every pitch", p.q);
    case NoPoseReason::out_of_reach:
      return fmt::format(
          "with foot A at q = {} nothing is within reach: the nose can be lowered all the way",
          p.q);
  }
  return "?";
}

}  // namespace footing
