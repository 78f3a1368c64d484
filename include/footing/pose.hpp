// The rest pose (docs/model.md §3): foot A placed at q, the nose lowered until the robot touches.
#pragma once

#include <array>
#include <memory>
#include <optional>
#include <string>
#include <string_view>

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
/// The word of a no-pose reason: outside_terrain, body_inside, out_of_reach ("" for none).
std::string_view to_string(NoPoseReason r);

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

/// Scratch memory for the pose stages; one per thread, reused from pose to pose. Opaque: what it
/// holds from one pose to the next changes no result, only how fast the next pose is solved.
/// Movable, not copyable; a moved-from workspace may only be assigned to or destroyed.
class Workspace {
 public:
  Workspace();
  ~Workspace();
  Workspace(Workspace&&) noexcept;
  Workspace& operator=(Workspace&&) noexcept;
  Workspace(const Workspace&) = delete;
  Workspace& operator=(const Workspace&) = delete;

 private:
  friend struct WorkspaceAccess;  // the pose stages' way in (src/pose/workspace.hpp)
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

/// Stage `rest_pose`: foot A at x = q on the terrain; lowers the nose from the highest free pitch
/// until a second part of the robot touches (docs/model.md §3). Never returns a penetrating pose.
Pose rest_pose(const Model& model, Workspace& ws, double q);

/// Derivatives of the pose along the sliding coordinate q, both contacts kept (docs/model.md §5):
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
