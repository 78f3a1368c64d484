// The rest pose (MODEL.md §3): foot A placed at q, the nose lowered until the robot touches.
#pragma once

#include <array>
#include <limits>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "footing/model.hpp"

namespace footing {

/// What touches the terrain.
enum class Feature { A_tip, B_tip, B_leg, A_leg, spine };
std::string_view to_string(Feature f);

/// The seed's zig-zag cases (its §1): which faces the two tips stand on.
enum class SeedCase { none, same_face, valley, ridge, face_gap, gap_gap };
std::string_view to_string(SeedCase c);  ///< "" for none

enum class PoseStatus { ok, no_pose };
std::string_view to_string(PoseStatus s);

/// Why there is no pose.
enum class NoPoseReason {
  none,
  outside_terrain,  ///< q is outside the terrain's x range
  body_inside,      ///< at every pitch some part of the robot is inside the solid
  out_of_reach      ///< the nose can be lowered through the whole window: nothing to rest on
};

/// One contact between robot and terrain.
struct Contact {
  Feature feature = Feature::A_tip;
  Vec2 point_W = Vec2::Zero();
  /// Terrain normals at the point, outward: one on a smooth piece, two (left face, right face)
  /// where a tip stands on a vertex; for a robot side resting on a convex vertex, the one normal
  /// of the robot's segment pointing from the terrain into the robot.
  std::array<Vec2, 2> normals_W{Vec2::UnitY(), Vec2::UnitY()};
  int normal_count = 1;
  Vec2 normal_W = Vec2::UnitY();  ///< the normal, or the normalised mean of the two
  double tangent_angle = 0;  ///< θ_i = atan2(t_y, t_x) of the tangent (n rotated clockwise), rad
  bool on_vertex = false;    ///< the point is a terrain vertex
  long piece = 0;            ///< index of the terrain piece (the left one at a vertex)
};

/// The rest pose at one q. Filled by stage `rest_pose`.
struct Pose {
  PoseStatus status = PoseStatus::no_pose;
  NoPoseReason reason = NoPoseReason::none;
  double q = 0;      ///< x of foot A, m
  double pitch = 0;  ///< β, rad, from world x to the spine, counter-clockwise (nose up > 0)
  Vec2 com_W = Vec2::Zero();
  std::array<Vec2, 2> hips_W{Vec2::Zero(), Vec2::Zero()};  ///< H1, H2
  std::array<Vec2, 2> feet_W{Vec2::Zero(), Vec2::Zero()};  ///< tips A, B
  std::array<Contact, 2> contacts{};                       ///< [0]: foot A; [1]: the second contact
  /// The body (spine, hips, leg A's side) touches the terrain: the seed's Assumption 0.1 broken.
  bool body_contact = false;
  SeedCase seed_case = SeedCase::none;
  double window_lo = 0, window_hi = 0;  ///< the pitch window searched, rad
};

/// A readable sentence for the status ("ok", or why there is no pose).
std::string describe(const Pose& pose);

namespace detail {
/// A pitch at which some robot feature touches some terrain feature.
struct PitchEvent {
  double pitch;
  Feature feature;  ///< the robot's touching feature
  Vec2 point_W;     ///< where, at that pitch
  int vertex = -1;  ///< index into the workspace's vertices when the terrain touches with a vertex
  int piece = -1;   ///< index into the workspace's pieces otherwise
};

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

/// One robot segment's tangency search, on one side (smooth_tangencies): the pivots also within
/// margin/2 in the tangent's offset, x within `gap` of x_A left out.
struct TangencyClear : SweepRoom {
  double c_s = 0, r_min = 0, r_max = 0;  ///< the segment's offset and distances from the pivot
  double line_angle = 0;                 ///< and its line's angle in the body
  std::array<double, 4> body{};  ///< its directions in the body: middle, cosine and sine of half
  double gap = 0;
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

/// One hip's search for the terrain points at its distance from the pivot (point_events): the
/// pivots within `margin` of (x_A, y_A) in distance.
struct HipClear : SweepRoom {
  Vec2 point = Vec2::Zero();  ///< the hip in the body, from tip A
};
}  // namespace detail

/// Scratch memory for the pose stages; one per thread, reused from pose to pose.
struct Workspace {
  std::vector<Piece> pieces;
  std::vector<Vertex> vertices;
  /// The pieces a pose fetches, before they replace `pieces`: the next pose of a sweep most often
  /// fetches the same ones, whose vertices are then those already found.
  std::vector<Piece> fetched;
  std::vector<detail::PitchEvent> events;
  std::vector<double> samples;
  std::vector<Vec2> points;
  /// Per robot segment and side: a region its tangency search on an analytic terrain was shown
  /// to find nothing over, with room for the next poses of a fine sweep.
  std::array<std::array<detail::TangencyClear, 2>, 3> tangency_clear;
  /// Per hip (A, B): a region its search was shown to find nothing over, likewise.
  std::array<detail::HipClear, 2> hip_clear;
  std::vector<Piece> room_pieces;  ///< the pieces a region shown clear reaches
  /// The last pose's pivot (foot A's tip), to tell a fine sweep's next pose.
  Vec2 pivot = Vec2::Constant(std::numeric_limits<double>::quiet_NaN());
  /// The jets the last pose's rest_pose computed at foot A and at the second contact where each
  /// stands on an analytic piece: pose_derivatives reads them instead of evaluating the terrain
  /// again (of that pose's terrain, as `pieces` are).
  std::array<detail::JetAt, 2> contact_jets;
  /// The tangent angles of the last poses' contacts: foot A's, the second contact's.
  std::array<detail::AngleMemo, 2> tangent_angles;
  /// Tangency searches spared, counted: those a TangencyClear answered.
  long tangency_searches_spared = 0;
  /// Hips' searches spared, counted: those a HipClear answered.
  long hip_searches_spared = 0;
};

/// Stage `rest_pose`: foot A at x = q on the terrain; lowers the nose from the highest free pitch
/// until a second part of the robot touches (MODEL.md §3). Never returns a penetrating pose.
Pose rest_pose(const Model& model, Workspace& ws, double q);

/// Derivatives of the pose along the sliding coordinate q, both contacts kept (MODEL.md §5):
/// exact, by implicit differentiation of the second contact's constraint.
struct PoseDerivatives {
  double dpitch = 0, d2pitch = 0;                        ///< β′, β″ (rad/m, rad/m²)
  Vec2 dcom = Vec2::Zero(), d2com = Vec2::Zero();        ///< G′, G″
  Vec2 dfoot_A = Vec2::Zero(), d2foot_A = Vec2::Zero();  ///< p_A′, p_A″
  Vec2 dcontact_B = Vec2::Zero();  ///< velocity of the second contact's material point per unit q̇
};

/// Stage `pose_derivatives`. nullopt where the pose is not twice differentiable in q: foot A or
/// a tip on a vertex, a robot side along a straight piece or tangent to an analytic one.
std::optional<PoseDerivatives> pose_derivatives(const Model& model, const Pose& pose);
/// The same, for the pose the workspace's last rest_pose solved: reads the terrain pieces it
/// fetched instead of fetching them again.
std::optional<PoseDerivatives> pose_derivatives(const Model& model, const Workspace& ws,
                                                const Pose& pose);

/// The robot's three segments (leg A: tip→hip, spine, leg B: hip→tip) for foot A at p_A_W, pitch β.
std::array<Segment, 3> robot_segments(const Robot& robot, const Vec2& p_A_W, double pitch);

/// The rigid robot with foot A's tip at p_A_W and pitch β: status ok, q = p_A_W.x, feet, hips and
/// CoM placed as the rest pose places them; the contacts are left to the caller (hand-built poses
/// for statics, tests and benchmarks).
Pose placed_pose(const Robot& robot, const Vec2& p_A_W, double pitch);

}  // namespace footing
