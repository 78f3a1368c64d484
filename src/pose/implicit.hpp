// Implicit differentiation of a second-contact constraint F(q, β) = 0 (foot A at (q, h(q))),
// shared by the pose derivatives and the dynamics.
#pragma once

#include <utility>

#include "footing/terrain.hpp"

namespace footing::implicit {

/// ∂F/∂q, ∂F/∂β and the second partials.
struct Partials {
  double q = 0, b = 0, qq = 0, qb = 0, bb = 0;
};

/// A body point P at world offset w = R(β)·(P − A) from tip A on the terrain:
/// F = h(q) + w_y − h(q + w_x), with dw/dβ = perp(w) and d²w/dβ² = −w. jA, jP: terrain at A, P.
inline Partials point_on_curve(const Jet& jA, const Jet& jP, const Vec2& w) {
  return {jA.dh - jP.dh, w.x() + jP.dh * w.y(), jA.d2h - jP.d2h, jP.d2h * w.y(),
          -w.y() - jP.d2h * w.y() * w.y() + jP.dh * w.x()};
}

/// β′ = −F_q/F_β and β″ = −(F_qq + 2F_qβ β′ + F_ββ β′²)/F_β.
inline std::pair<double, double> pitch_slopes(const Partials& F) {
  const double d1 = -F.q / F.b;
  return {d1, -(F.qq + 2 * F.qb * d1 + F.bb * d1 * d1) / F.b};
}

}  // namespace footing::implicit
