// Stage `rest_pose` (docs/model.md §3). Foot A is a pivot; every pitch at which some part of the
// robot starts or stops touching the terrain is an event found in closed form (lines, arcs) or as a
// bracketed root (analytic pieces). Between consecutive events the robot is either free or not,
// so one test per interval decides the free set exactly; the rest pose is the lower end of the
// free interval that reaches the highest free pitch. Here the search's order: which events are
// found over which pitches, and when the walk (walk.cpp) stands.

#include <algorithm>
#include <cmath>
#include <utility>

#include "footing/pose.hpp"
#include "numeric/roots.hpp"
#include "numeric/text.hpp"
#include "pose/solver.hpp"
#include "terrain/piece_geometry.hpp"

namespace footing {
namespace detail {
namespace {

constexpr double kMaxCoordinate =
    1e9;  // |q| beyond this is outside every terrain, m (periodic indices stay exact)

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

}  // namespace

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
  place(rel_, p_A_, w.pitch, pose);
  classify(pose, w.pitch);
  return pose;
}

}  // namespace detail

std::array<Segment, 3> robot_segments(const Robot& robot, const Vec2& p_A_W, double pitch) {
  const detail::Relative rel = detail::relative_points(robot);
  return detail::placed_segments(rel, p_A_W, Rotation(pitch));
}

Pose placed_pose(const Robot& robot, const Vec2& p_A_W, double pitch) {
  Pose pose;
  pose.status = PoseStatus::ok;
  pose.q = p_A_W.x();
  detail::place(detail::relative_points(robot), p_A_W, pitch, pose);
  return pose;
}

Pose rest_pose(const Model& model, Workspace& ws, double q) {
  return detail::Solver(model, ws).solve(q);
}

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

std::string_view to_string(NoPoseReason r) {
  switch (r) {
    case NoPoseReason::none:
      return "";
    case NoPoseReason::outside_terrain:
      return "outside_terrain";
    case NoPoseReason::body_inside:
      return "body_inside";
    case NoPoseReason::out_of_reach:
      return "out_of_reach";
  }
  return "";
}

std::string describe(const Pose& p) {
  switch (p.reason) {
    case NoPoseReason::none:
      return p.body_contact ? "ok; the body touches the terrain" : "ok";
    case NoPoseReason::outside_terrain:
      return numeric::text("foot A at q = ", p.q, " is outside the terrain");
    case NoPoseReason::body_inside:
      return numeric::text("with foot A at q = ", p.q,
                           " some part of the robot is inside the terrain at every pitch");
    case NoPoseReason::out_of_reach:
      return numeric::text("with foot A at q = ", p.q,
                           " nothing is within reach: the nose can be lowered all the way");
  }
  return "?";
}

}  // namespace footing
