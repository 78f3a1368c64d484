// The pose as a function of the sliding coordinate q (docs/model.md §5): foot A at (q, h(q)), the
// pitch β(q) defined implicitly by the second contact's constraint F(q, β) = 0, and the exact
// first and second derivatives of β, G and the contact's material point by implicit
// differentiation. The one kinematics of stage pose_derivatives and of the dynamics.
#pragma once

#include <optional>
#include <span>
#include <utility>
#include <vector>

#include "footing/pose.hpp"
#include "pose/workspace.hpp"

namespace footing::kinematics {

/// ∂F/∂q, ∂F/∂β and the second partials of a second-contact constraint F(q, β).
struct Partials {
  double q = 0, b = 0, qq = 0, qb = 0, bb = 0;
};

/// A body point P at world offset w = R(β)·(P − A) from tip A on the terrain:
/// F = h(q) + w_y − h(q + w_x), with dw/dβ = perp(w) and d²w/dβ² = −w. jA, jP: terrain at A, P.
inline Partials point_on_curve(const Jet& jA, const Jet& jP, const Vec2& w) {
  return {jA.dh - jP.dh, w.x() + jP.dh * w.y(), jA.d2h - jP.d2h, jP.d2h * w.y(),
          -w.y() - jP.d2h * w.y() * w.y() + jP.dh * w.x()};
}

/// A body point P at world offset w = R(β)·(P − A) from tip A on a straight face of unit normal n
/// (any direction, vertical included): F = n·(p_A(q) + w − X₀), X₀ a point of the face.
inline Partials point_on_line(const Jet& jA, const Vec2& n, const Vec2& w) {
  return {n.x() + n.y() * jA.dh, n.dot(perp(w)), n.y() * jA.d2h, 0.0, -n.dot(w)};
}

/// A robot side resting on a circle of centre C (an arc, or a convex vertex of radius 0):
/// F = n(β)·(C − p_A(q)) − const, n the side's unit normal, dn/dβ = perp(n); D = C − p_A.
/// The constant (the side's offset and the radius) drops out of every derivative.
inline Partials side_on_circle(const Jet& jA, const Vec2& n, const Vec2& D) {
  const Vec2 dpA(1.0, jA.dh), d2pA(0.0, jA.d2h);
  return {-n.dot(dpA), perp(n).dot(D), -n.dot(d2pA), -perp(n).dot(dpA), -n.dot(D)};
}

/// β′ = −F_q/F_β and β″ = −(F_qq + 2F_qβ β′ + F_ββ β′²)/F_β.
inline std::pair<double, double> pitch_slopes(const Partials& F) {
  const double d1 = -F.q / F.b;
  return {d1, -(F.qq + 2 * F.qb * d1 + F.bb * d1 * d1) / F.b};
}

/// The pose's derivatives along q from foot A's jet, the constraint's partials, the CoM's world
/// offset g = R(β)·(G − A) and the contact's material point's w = R(β)·(P − A) (world, m):
/// G′ = p_A′ + perp(g)·β′, G″ = p_A″ + perp(g)·β″ − g·β′², P′ = p_A′ + perp(w)·β′.
/// Not finite where F_β = 0 (the branch ends there).
PoseDerivatives along_q(const Jet& jet_A, const Partials& F, const Vec2& g, const Vec2& w);

/// The jet at x of the first graph piece over x among `pieces`: one of `known` where it is that
/// terrain's and piece's at that x (on an analytic piece), else evaluated. nullopt: none.
std::optional<Jet> graph_jet(const Terrain& terrain, std::span<const Piece> pieces, double x,
                             std::span<const detail::JetAt> known = {});

/// Tip B on the terrain with foot A at (q, h(q)): the pitch, both tips' jets and w = p_B − p_A.
struct TipOnTerrain {
  double pitch = 0;
  Jet jet_A, jet_B;
  Vec2 w = Vec2::Zero();
};

/// Solves F(q, β) = 0 for tip B by Newton's method on the pitch from `pitch_guess` (a nearby
/// solution). `scratch` holds the terrain pieces near each tip, reused from call to call.
/// nullopt when it does not converge, or a tip is off the terrain's x range.
std::optional<TipOnTerrain> tip_B_on_terrain(const Terrain& terrain, const Robot& robot, double q,
                                             double pitch_guess, std::vector<Piece>& scratch);

}  // namespace footing::kinematics
