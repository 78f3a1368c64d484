// The fine-sweep cache (sweep_cache.hpp): a fine sweep's searches on analytic terrain shown to
// find nothing over a region with room for the next poses, which then skip them. Each room is
// shown by the search it spares (smooth_tangencies.cpp, hip_room here); what it keeps and when it
// covers a later pose's search are here. Off, no room is shown, kept or read.
#include <algorithm>
#include <cmath>

#include "pose/solver.hpp"
#include "terrain/piece_geometry.hpp"

namespace footing {

void detail::set_sweep_cache(Workspace& ws, bool enabled) {
  WorkspaceAccess::of(ws).sweep.enabled = enabled;
}

std::array<long, 2> detail::sweep_searches_spared(const Workspace& ws) {
  const SweepCache& s = WorkspaceAccess::of(ws).sweep;
  return {s.tangency_searches_spared, s.hip_searches_spared};
}

namespace detail {
namespace {

// Rooms are shown with a margin (χ's, or the hip's distance's) of this much of the segment's
// reach or the hip's distance from the pivot, m/m, or 16 steps of the pivot; a sweep is fine where
// the pivot moved by under 1/16 of the margin since the last pose; after a failure, this many
// searches are not retried (twice as many after each further failure in a row).
constexpr double kSweepMargin = 1e-3;
constexpr double kSweepMarginLimit = 1e-2;
constexpr double kSweepPoses = 16;
constexpr int kSweepWait = 16;

}  // namespace

// A step NaN (a first pose) is not fine.
bool Solver::sweep_fine(double step, double reach) const {
  return ws_.sweep.enabled && first_pass_ && !range_cone_.all && range_cone_.c > 0.01 &&
         kSweepPoses * step <= kSweepMarginLimit * reach;
}

double Solver::sweep_margin(double step, double reach) {
  return std::max(kSweepMargin * reach, kSweepPoses * step);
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
  if (!ws_.sweep.enabled) return false;
  if (covers(clear, p)) return ++ws_.sweep.hip_searches_spared, true;
  const double step = (p_A_ - previous_pivot_).norm();  // NaN on a first pose: not fine
  if (!sweep_fine(step, rho)) return false;
  if (clear.wait > 0) return --clear.wait, false;
  const double margin = sweep_margin(step, rho);
  const auto wanted = piece::Directions::around(ahead, wider_half(), kDirectionSlack);
  // The room reaches beyond this pose's pieces: shown only where the terrain there is one
  // analytic piece (as for the tangencies).
  const double reach = rho + 2 * margin;
  t_.pieces(p_A_.x() - reach, p_A_.x() + reach, ws_.sweep.room_pieces);
  if (ws_.sweep.room_pieces.size() != 1 ||
      !piece::circle_clear(t_, ws_.sweep.room_pieces[0], p_A_, rho, wanted, margin,
                           (2 * rho + margin) * margin)) {
    wait_after_failure(clear);
    return false;
  }
  keep_room(clear, margin);
  clear.point = p;
  return ++ws_.sweep.hip_searches_spared, true;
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

}  // namespace detail
}  // namespace footing
