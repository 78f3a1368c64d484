// Stage `pose_derivatives`: β(q) is defined implicitly by the second contact's constraint
// F(q, β) = 0 with foot A at (q, h(q)); the one kinematics (kinematics.hpp) differentiates it.
#include <algorithm>
#include <cmath>
#include <span>
#include <vector>

#include "footing/pose.hpp"
#include "pose/kinematics.hpp"
#include "pose/workspace.hpp"
#include "terrain/piece_geometry.hpp"

namespace footing {
namespace {

// The terrain pieces about x: `near` (the rest pose's), or those within 1e-9 of x fetched into
// `fetched` when near is empty.
std::span<const Piece> pieces_about(const Terrain& t, std::span<const Piece> near, double x,
                                    std::vector<Piece>& fetched) {
  if (!near.empty()) return near;
  t.pieces(x - 1e-9, x + 1e-9, fetched);
  return fetched;
}

std::optional<PoseDerivatives> derivatives(const Model& m, std::span<const Piece> near,
                                           std::span<const detail::JetAt> known, const Pose& pose,
                                           std::vector<Piece>& fetched);

}  // namespace

std::optional<PoseDerivatives> pose_derivatives(const Model& m, const Pose& pose) {
  std::vector<Piece> fetched;
  return derivatives(m, {}, {}, pose, fetched);
}

std::optional<PoseDerivatives> pose_derivatives(const Model& m, const Workspace& ws,
                                                const Pose& pose) {
  const WorkspaceImpl& w = WorkspaceAccess::of(ws);
  std::vector<Piece> fetched;  // filled only where the workspace holds no pieces
  return derivatives(m, w.pieces, w.contact_jets, pose, fetched);
}

namespace {

// `near`: pieces about both contacts (the rest pose's), or empty to fetch them into `fetched`;
// `known`: jets the rest pose computed on them.
std::optional<PoseDerivatives> derivatives(const Model& m, std::span<const Piece> near,
                                           std::span<const detail::JetAt> known, const Pose& pose,
                                           std::vector<Piece>& fetched) {
  if (pose.status != PoseStatus::ok || pose.contacts[0].on_vertex) return std::nullopt;
  const Terrain& t = *m.terrain;
  const Robot& r = m.robot;
  const Contact& c = pose.contacts[1];
  // The rigid point at body offset `rel` from tip A is w = R(β)·rel; R(β) read off the spine,
  // x_b = (H_B − H_A)/Ls, without trigonometry.
  const Rotation to_world =
      Rotation::between(Vec2::UnitX(), (pose.hips_W[1] - pose.hips_W[0]).normalized());
  const Vec2& p_A = pose.feet_W[0];
  const auto jA = kinematics::graph_jet(t, pieces_about(t, near, p_A.x(), fetched), p_A.x(), known);
  if (!jA) return std::nullopt;
  const Vec2 tipA = r.tip_B(kFootA);

  kinematics::Partials F{};
  Vec2 w;  // world offset from tip A of the robot's material point at the contact
  if (c.feature == Feature::B_tip || (c.feature == Feature::spine && !c.on_vertex &&
                                      ((c.point_W - pose.hips_W[0]).norm() < 1e-9 ||
                                       (c.point_W - pose.hips_W[1]).norm() < 1e-9))) {
    // A robot point P on the terrain: F = h(q) + w_y − h(q + w_x).
    if (c.on_vertex) return std::nullopt;
    Vec2 rel_contact;
    if (c.feature == Feature::B_tip)
      rel_contact = r.tip_B(kFootB) - tipA;
    else
      rel_contact =
          ((c.point_W - pose.hips_W[0]).norm() < 1e-9 ? r.hip_B(kFootA) : r.hip_B(kFootB)) - tipA;
    w = to_world(rel_contact);
    const double x = c.point_W.x();
    const std::span<const Piece> about = pieces_about(t, near, x, fetched);
    // A vertical face (a step's, a cliff's) is no graph over x: the constraint along the face's
    // own normal there. Elsewhere the graph's, whose slopes cancel exactly on one straight piece.
    const auto face = std::find_if(about.begin(), about.end(), [&](const Piece& pc) {
      return pc.index == c.piece && piece::vertical(pc);
    });
    if (face != about.end()) {
      F = kinematics::point_on_line(*jA, perp((face->p1 - face->p0).normalized()), w);
    } else {
      const auto jP = kinematics::graph_jet(t, about, x, known);
      if (!jP) return std::nullopt;
      F = kinematics::point_on_curve(*jA, *jP, w);
    }
  } else {
    // A robot side on a circle: an arc's centre at its radius, or a convex vertex (radius 0).
    Vec2 centre = c.point_W;
    if (!c.on_vertex) {
      const Piece* arc = nullptr;
      for (const Piece& pc : pieces_about(t, near, c.point_W.x(), fetched))
        if (pc.kind == PieceKind::arc && pc.index == c.piece) arc = &pc;
      if (!arc) return std::nullopt;
      centre = arc->centre;
    }
    // c.normal_W points from the terrain into the robot: the side's normal up to sign.
    F = kinematics::side_on_circle(*jA, c.normal_W, centre - p_A);
    w = to_world(to_world.inverse(c.point_W - p_A));
  }
  if (F.b == 0.0 || !std::isfinite(F.b)) return std::nullopt;
  return kinematics::along_q(*jA, F, to_world(r.com_B() - tipA), w);
}

}  // namespace
}  // namespace footing
