// The line of equilibria and the λ constraints of the cones (docs/model.md §4.1 and §4.3).
#include <algorithm>
#include <cmath>

#include "statics/detail.hpp"

namespace footing {

using statics_detail::kInf;

namespace {

// Contacts closer than this, relative to the larger of their distances from G, act as one point.
// Two contacts |d| apart hold G's moment with a couple of about W·ℓ/|d|, beyond
// kMaxReportedForce·W here. Such contacts are a touch tolerance apart at most, on the robot's
// scale the same point.
constexpr double kOnePoint = 1.0 / statics_detail::kMaxReportedForce;

}  // namespace

ForceLine force_line(const StaticsProblem& pb) {
  ForceLine line;
  const Vec2 p_A = pb.contacts[0].point_W, p_B = pb.contacts[1].point_W, G = pb.com_W;
  const Vec2 w = -pb.weight_W;  // the support the two contacts must give together
  const Vec2 d = p_B - p_A;
  // Squared, without a square root: the test runs for every pose.
  const double reach2 = std::max((p_A - G).squaredNorm(), (p_B - G).squaredNorm());
  if ((d.x() == 0 && d.y() == 0) || d.squaredNorm() <= kOnePoint * kOnePoint * reach2) {
    line.u = Vec2::Zero();
    if (cross(p_A - G, w) == 0) {
      line.kind = ParticularKind::coincident;
      line.particular = std::array<Vec2, 2>{0.5 * w, w - 0.5 * w};
    } else {
      line.kind = ParticularKind::none;
    }
    return line;
  }
  const double len = d.norm();
  line.u = d / len;
  const double dw = cross(d, w);
  // The lever rule's forces are at most W²·ℓ/|d × w|: for a link within kOnePoint of gravity's
  // line (relative to ℓ) that bound passes 10⁶·W, so the link is taken as on that line.
  if (dw * dw > kOnePoint * kOnePoint * reach2 * w.squaredNorm()) {
    // Lever rule: both forces along w, shares from the moment about the other contact.
    const double alpha = cross(p_B - G, w) / dw;
    const Vec2 F_A = alpha * w;
    line.kind = ParticularKind::vertical;
    line.particular = std::array<Vec2, 2>{F_A, w - F_A};
    return line;
  }
  // The link is parallel to gravity, or nearly: the moment about p_A fixes F_B's component across
  // the link (for any link); split the along-link component evenly (the least-norm pair).
  const Vec2 v = perp(line.u);
  const double beta_B = cross(G - p_A, w) / len;
  const double along = 0.5 * w.dot(line.u);
  const Vec2 F_B = beta_B * v + along * line.u;
  line.kind = ParticularKind::min_norm;
  line.particular = std::array<Vec2, 2>{w - F_B, F_B};
  return line;
}

std::array<Vec2, 2> forces_at(const ForceLine& line, double lambda) {
  const auto& p = *line.particular;
  return {p[0] + lambda * line.u, p[1] - lambda * line.u};
}

namespace statics_detail {

LambdaConstraints lambda_constraints(const StaticsProblem& pb, const ForceLine& line,
                                     const std::array<double, 2>& coefficient) {
  LambdaConstraints cs;
  cs.coefficient = coefficient;
  const auto& F0 = *line.particular;
  for (int i = 0; i < 2; ++i) {
    const FrictionContact& fc = pb.contacts[i];
    cs.lock[i] = self_locking_mu(fc);
    cs.one_normal[i] = fc.n_cw_W == fc.n_ccw_W;
    const double sigma = i == 0 ? 1.0 : -1.0;  // F_i = F_i⁰ + σ·λ·u
    const double c = coefficient[i];
    const Vec2 n1 = fc.n_cw_W, n2 = fc.n_ccw_W, t1 = tangent_of(n1), t2 = tangent_of(n2);
    const Vec2 m = n1 + n2;
    // Clockwise edge: k·c·N₁ − f₁ ≥ 0 (the edge n₁ rotated by −atan(k·c), scaled by 1/cos).
    cs.c[cs.n++] = {-sigma * t1.dot(line.u), sigma * c * n1.dot(line.u), -t1.dot(F0[i]),
                    c * n1.dot(F0[i]), i};
    // Counter-clockwise edge: k·c·N₂ + f₂ ≥ 0.
    cs.c[cs.n++] = {sigma * t2.dot(line.u), sigma * c * n2.dot(line.u), t2.dot(F0[i]),
                    c * n2.dot(F0[i]), i};
    // Pointedness: the force is on the sector's side (binding only for a ray, at zero friction).
    cs.c[cs.n++] = {sigma * m.dot(line.u), 0.0, m.dot(F0[i]), 0.0, i};
  }
  return cs;
}

LambdaBounds evaluate(const LambdaConstraints& cs, double k) {
  LambdaBounds r;
  for (int j = 0; j < cs.n; ++j) {
    const LambdaConstraint& c = cs.c[j];
    if (!cs.active(c.contact, k)) continue;
    const double a = c.a(k), b = c.b(k);
    if (a > 0) {
      const double v = -b / a;
      if (v > r.lo || r.arg_lo < 0) r.lo = v, r.arg_lo = j;
    } else if (a < 0) {
      const double v = -b / a;
      if (v < r.hi || r.arg_hi < 0) r.hi = v, r.arg_hi = j;
    } else if (b < 0) {
      r.empty = true;
    }
  }
  if (r.lo > r.hi) r.empty = true;
  return r;
}

}  // namespace statics_detail

LambdaInterval statics_detail::lambda_interval(const LambdaConstraints& cs, double k) {
  LambdaInterval out;
  const auto b = evaluate(cs, k);
  if (b.empty) return out;
  out.empty = false;
  if (b.arg_lo >= 0) out.lo = b.lo;
  if (b.arg_hi >= 0) out.hi = b.hi;
  return out;
}

LambdaInterval lambda_interval(const StaticsProblem& pb, const ForceLine& line) {
  if (line.kind == ParticularKind::none || line.kind == ParticularKind::coincident) return {};
  return statics_detail::lambda_interval(
      statics_detail::lambda_constraints(pb, line, {pb.contacts[0].mu, pb.contacts[1].mu}), 1.0);
}

}  // namespace footing
