// What a Workspace holds (include/footing/pose.hpp keeps it opaque): the pose stages' scratch
// memory, and what the last pose leaves for the next and for its derivatives.
#pragma once

#include <array>
#include <limits>
#include <vector>

#include "footing/pose.hpp"
#include "footing/terrain.hpp"
#include "pose/sweep_cache.hpp"

namespace footing {
namespace detail {

/// A pitch at which some robot feature touches some terrain feature.
struct PitchEvent {
  double pitch;
  Feature feature;  ///< the robot's touching feature
  Vec2 point_W;     ///< where, at that pitch
  int vertex = -1;  ///< index into the workspace's vertices when the terrain touches with a vertex
  int piece = -1;   ///< index into the workspace's pieces otherwise
};

/// The jet of `terrain` at x on piece `piece` (the piece's index; x NaN: none). Pointed to, not
/// held as the rooms' terrain is: a kept jet lives only until the next rest_pose clears it, and is
/// read for the pose that rest_pose solved, whose model keeps the terrain alive meanwhile.
struct JetAt {
  const Terrain* terrain = nullptr;
  double x = std::numeric_limits<double>::quiet_NaN();
  long piece = -1;
  Jet jet;
};

/// The polar angle of the direction last asked for (NaN: none): the next pose of a sweep on the
/// same straight piece asks for the same bits, and is spared the arctangent.
struct AngleMemo {
  Vec2 direction = Vec2::Constant(std::numeric_limits<double>::quiet_NaN());
  double angle = std::numeric_limits<double>::quiet_NaN();
};

}  // namespace detail

struct Workspace::Impl {
  std::vector<Piece> pieces;
  std::vector<Vertex> vertices;
  /// The pieces a pose fetches, before they replace `pieces`: the next pose of a sweep most often
  /// fetches the same ones, whose vertices are then those already found.
  std::vector<Piece> fetched;
  std::vector<detail::PitchEvent> events;
  std::vector<double> samples;
  std::vector<double> roots;  ///< a circle's roots on an analytic piece (circle_intersections)
  std::vector<Vec2> points;
  detail::SweepCache sweep;
  /// The last pose's pivot (foot A's tip), to tell a fine sweep's next pose.
  Vec2 pivot = Vec2::Constant(std::numeric_limits<double>::quiet_NaN());
  /// The jets the last pose's rest_pose computed at foot A and at the second contact where each
  /// stands on an analytic piece: pose_derivatives reads them instead of evaluating the terrain
  /// again (of that pose's terrain, as `pieces` are).
  std::array<detail::JetAt, 2> contact_jets;
  /// The tangent angles of the last poses' contacts: foot A's, the second contact's.
  std::array<detail::AngleMemo, 2> tangent_angles;
};

/// The pose stages' (and tests') way into a workspace.
struct WorkspaceAccess {
  using Impl = Workspace::Impl;
  static Impl& of(Workspace& ws) { return *ws.impl_; }
  static const Impl& of(const Workspace& ws) { return *ws.impl_; }
};
using WorkspaceImpl = WorkspaceAccess::Impl;

}  // namespace footing
