// The walk down the events that decides the free set and the rest pitch: between consecutive
// events the robot is either free or not, so one clearance test per interval decides the free set
// exactly; the rest pose is the lower end of the free interval that reaches the highest free
// pitch. On a terrain that is one line within reach the free set is known in closed form.
#include <algorithm>
#include <cmath>
#include <functional>

#include "pose/solver.hpp"
#include "terrain/piece_geometry.hpp"

namespace footing::detail {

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

}  // namespace footing::detail
