// The fine-sweep cache: what a fine sweep's searches on an analytic terrain were shown to find
// nothing over, with room for the next poses, so that those poses skip the searches. Switched off,
// every pose is solved from scratch; either way every pose has the same bits.
#pragma once

#include <array>
#include <memory>
#include <vector>

#include "footing/pose.hpp"
#include "footing/terrain.hpp"

namespace footing::detail {

/// What a fine sweep showed a search on an analytic terrain to find nothing over, with room for
/// the next poses (the rest pose's `covers`): the pivots within `margin` of (x_A, y_A), the
/// pitches mid ± half.
struct SweepRoom {
  /// null: nothing shown. Held, not pointed to: a terrain freed while the workspace lives cannot
  /// leave its address to another.
  std::shared_ptr<const Terrain> terrain;
  double x_A = 0, y_A = 0, margin = 0;
  double mid_c = 1, mid_s = 0, half_c = 1, half_s = 0;  ///< the pitch range's middle and half-width
  int wait = 0;      ///< searches to wait after one that could not be shown clear
  int failures = 0;  ///< such searches in a row
};

/// One robot segment's tangency search, on one side (smooth tangencies): the pivots also within
/// margin/2 in the tangent's offset, x within `gap` of x_A left out.
struct TangencyClear : SweepRoom {
  double c_s = 0, r_min = 0, r_max = 0;  ///< the segment's offset and distances from the pivot
  double line_angle = 0;                 ///< and its line's angle in the body
  std::array<double, 4> body{};  ///< its directions in the body: middle, cosine and sine of half
  double gap = 0;
};

/// One hip's search for the terrain points at its distance from the pivot (point events): the
/// pivots within `margin` of (x_A, y_A) in distance.
struct HipClear : SweepRoom {
  Vec2 point = Vec2::Zero();  ///< the hip in the body, from tip A
};

/// The rooms a workspace keeps, whether it uses them, and how many searches they spared.
struct SweepCache {
  /// Off: no room is shown, kept or read, and every search runs.
  bool enabled = true;
  /// Per robot segment and side: a region its tangency search was shown to find nothing over.
  std::array<std::array<TangencyClear, 2>, 3> tangency;
  /// Per hip (A, B): a region its search was shown to find nothing over, likewise.
  std::array<HipClear, 2> hip;
  std::vector<Piece> room_pieces;     ///< the pieces a region shown clear reaches
  long tangency_searches_spared = 0;  ///< those a TangencyClear answered
  long hip_searches_spared = 0;       ///< those a HipClear answered
};

/// The switch, for tests: with the cache off every pose of `ws` is solved from scratch.
void set_sweep_cache(Workspace& ws, bool enabled);
/// The searches the cache of `ws` spared so far: tangency searches, hips' searches.
std::array<long, 2> sweep_searches_spared(const Workspace& ws);

}  // namespace footing::detail
