// Stage `pose_derivatives`: β(q) is defined implicitly by the second contact's constraint
// F(q, β) = 0 with foot A at (q, h(q)); β′ = −F_q/F_β and β″ from differentiating F twice.
#include <cmath>
#include <span>
#include <tuple>

#include "footing/pose.hpp"
#include "pose/implicit.hpp"
#include "pose/workspace.hpp"
#include "terrain/piece_geometry.hpp"

namespace footing {
namespace {

// The pieces within 1e-9 of x, in a per-thread buffer: no allocation per pose.
std::span<const Piece> pieces_at(const Terrain& t, double x) {
  thread_local std::vector<Piece> ps;
  t.pieces(x - 1e-9, x + 1e-9, ps);
  return ps;
}

// The jet at p of the first graph piece over p.x among `near`, or those within 1e-9 of it: one
// of `known` where it is that terrain's and piece's at that x (the rest pose's, on an analytic
// piece; a workspace asked about another terrain's pose computes it anew).
std::optional<Jet> jet_at_point(const Terrain& t, std::span<const Piece> near, const Vec2& p,
                                std::span<const detail::JetAt> known) {
  for (const Piece& pc : near.empty() ? pieces_at(t, p.x()) : near) {
    if (piece::vertical(pc) || p.x() < piece::x_lo(pc) || p.x() > piece::x_hi(pc)) continue;
    for (const detail::JetAt& k : known)
      if (k.terrain == &t && k.x == p.x() && k.piece == pc.index && pc.kind == PieceKind::smooth)
        return k.jet;
    return piece::jet_at(t, pc, p.x());
  }
  return std::nullopt;
}

std::optional<PoseDerivatives> derivatives(const Model& m, std::span<const Piece> near,
                                           std::span<const detail::JetAt> known, const Pose& pose);

}  // namespace

std::optional<PoseDerivatives> pose_derivatives(const Model& m, const Pose& pose) {
  return derivatives(m, {}, {}, pose);
}

std::optional<PoseDerivatives> pose_derivatives(const Model& m, const Workspace& ws,
                                                const Pose& pose) {
  const WorkspaceImpl& w = WorkspaceAccess::of(ws);
  return derivatives(m, w.pieces, w.contact_jets, pose);
}

namespace {

// `near`: pieces about both contacts (the rest pose's), or empty to fetch them; `known`: jets
// the rest pose computed on them.
std::optional<PoseDerivatives> derivatives(const Model& m, std::span<const Piece> near,
                                           std::span<const detail::JetAt> known, const Pose& pose) {
  if (pose.status != PoseStatus::ok || pose.contacts[0].on_vertex) return std::nullopt;
  const Terrain& t = *m.terrain;
  const Robot& r = m.robot;
  const Contact& c = pose.contacts[1];
  // The rigid point at body offset `rel` from tip A is w = R(β)·rel, dw/dβ = perp(w),
  // d²w/dβ² = −w; R(β) read off the spine, x_b = (H_B − H_A)/Ls, without trigonometry.
  const Rotation to_world =
      Rotation::between(Vec2::UnitX(), (pose.hips_W[1] - pose.hips_W[0]).normalized());
  const auto jA = jet_at_point(t, near, pose.feet_W[0], known);
  if (!jA) return std::nullopt;
  const Vec2 dpA(1.0, jA->dh), d2pA(0.0, jA->d2h);
  const Vec2 tipA = r.tip_B(kFootA);

  implicit::Partials F{};
  Vec2 rel_contact;  // body offset (from tip A) of the robot's material point at the contact
  if (c.feature == Feature::B_tip || (c.feature == Feature::spine && !c.on_vertex &&
                                      ((c.point_W - pose.hips_W[0]).norm() < 1e-9 ||
                                       (c.point_W - pose.hips_W[1]).norm() < 1e-9))) {
    // A robot point P on the terrain: F = h(q) + w_y − h(q + w_x).
    if (c.on_vertex) return std::nullopt;
    if (c.feature == Feature::B_tip)
      rel_contact = r.tip_B(kFootB) - tipA;
    else
      rel_contact =
          ((c.point_W - pose.hips_W[0]).norm() < 1e-9 ? r.hip_B(kFootA) : r.hip_B(kFootB)) - tipA;
    const Vec2 w = to_world(rel_contact);
    const auto jP = jet_at_point(t, near, c.point_W, known);
    if (!jP) return std::nullopt;
    F = implicit::point_on_curve(*jA, *jP, w);
  } else {
    // A robot side on a circle (an arc's centre at distance r, or a convex vertex: r = 0):
    // F = n_w(β)·(C − p_A(q)) − c_s − σr, with n_w the segment's normal.
    Vec2 centre = c.point_W;
    double radius = 0;
    if (!c.on_vertex) {
      const Piece* arc = nullptr;
      for (const Piece& pc : near.empty() ? pieces_at(t, c.point_W.x()) : near)
        if (pc.kind == PieceKind::arc && pc.index == c.piece) arc = &pc;
      if (!arc) return std::nullopt;
      centre = arc->centre;
      radius = arc->radius;
    }
    const Vec2 n = c.normal_W;  // from the terrain into the robot: n_w up to sign
    const Vec2 D = centre - pose.feet_W[0];
    // F(q, β) = n(β)·D(q) + const, dn/dβ = perp(n), dD/dq = −p_A′.
    F.q = -n.dot(dpA);
    F.b = perp(n).dot(D);
    F.qq = -n.dot(d2pA);
    F.qb = -perp(n).dot(dpA);
    F.bb = -n.dot(D);
    (void)radius;  // the constant offset c_s + σr drops out of every derivative
    rel_contact = to_world.inverse(c.point_W - pose.feet_W[0]);
  }
  if (F.b == 0.0 || !std::isfinite(F.b)) return std::nullopt;
  PoseDerivatives d;
  std::tie(d.dpitch, d.d2pitch) = implicit::pitch_slopes(F);
  const Vec2 g = to_world(r.com_B() - tipA);
  d.dfoot_A = dpA;
  d.d2foot_A = d2pA;
  d.dcom = dpA + perp(g) * d.dpitch;
  d.d2com = d2pA + perp(g) * d.d2pitch - g * (d.dpitch * d.dpitch);
  d.dcontact_B = dpA + perp(to_world(rel_contact)) * d.dpitch;
  return d;
}

}  // namespace
}  // namespace footing
