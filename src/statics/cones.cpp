// Contact cones (docs/model.md §4): a normal sector widened by atan μ on each side.
#include <algorithm>
#include <cmath>
#include <numbers>

#include "statics/detail.hpp"

namespace footing {

using statics_detail::kInf;

FrictionContact friction_contact(const Contact& contact, double mu) {
  FrictionContact fc;
  fc.point_W = contact.point_W;
  fc.mu = mu;
  const Vec2 n1 = contact.normals_W[0].normalized();
  if (contact.normal_count < 2) {
    fc.n_cw_W = fc.n_ccw_W = n1;
    return fc;
  }
  const Vec2 n2 = contact.normals_W[1].normalized();
  const double s = cross(n1, n2);
  if (s > 0) {
    fc.n_cw_W = n1, fc.n_ccw_W = n2;
  } else if (s < 0) {
    fc.n_cw_W = n2, fc.n_ccw_W = n1;
  } else if (n1.dot(n2) > 0) {
    fc.n_cw_W = fc.n_ccw_W = n1;
  } else {
    // Opposite normals: the sector is a half-plane; take the one that holds world up (solid below).
    const bool n1_first =
        cross(n1, Vec2::UnitY()) > 0 || (cross(n1, Vec2::UnitY()) == 0 && n1.y() < 0);
    fc.n_cw_W = n1_first ? n1 : n2;
    fc.n_ccw_W = n1_first ? n2 : n1;
  }
  return fc;
}

double self_locking_mu(const FrictionContact& c) {
  const double co = c.n_cw_W.dot(c.n_ccw_W), si = cross(c.n_cw_W, c.n_ccw_W);
  if (si <= 0 && co > 0) return kInf;  // one normal: never the plane
  // cot(δ/2) in the form that keeps its precision on each side of δ = π/2.
  return co >= 0 ? (1 + co) / si : si / (1 - co);
}

namespace statics_detail {

ContactCone cone_edges(const FrictionContact& c) {
  ContactCone cone;
  // Turning by ±atan μ: cos = 1/√(1 + μ²), sin = μ/√(1 + μ²), with no trigonometry.
  const bool vertical_edges = std::isinf(c.mu);  // atan ∞ = π/2
  const double cos_phi = vertical_edges ? 0.0 : 1 / std::sqrt(1 + c.mu * c.mu);
  const double sin_phi = vertical_edges ? 1.0 : c.mu * cos_phi;
  const auto turn = [&](const Vec2& n, double sign) -> Vec2 {
    return {cos_phi * n.x() - sign * sin_phi * n.y(), sign * sin_phi * n.x() + cos_phi * n.y()};
  };
  cone.lo = turn(c.n_cw_W, -1);
  cone.hi = turn(c.n_ccw_W, 1);
  // The same comparison as the λ constraints use, so that both agree on the shape.
  const double lock = self_locking_mu(c);
  if (c.mu > lock) {
    cone.shape = ConeShape::plane;
  } else if (c.mu == lock) {
    cone.shape = ConeShape::half_plane;
    cone.hi = -cone.lo;
  }
  return cone;
}

}  // namespace statics_detail

ContactCone contact_cone(const FrictionContact& c) {
  ContactCone cone = statics_detail::cone_edges(c);
  const double delta =
      polar_angle(std::max(0.0, cross(c.n_cw_W, c.n_ccw_W)), c.n_cw_W.dot(c.n_ccw_W));
  cone.opening = delta + 2 * std::atan(c.mu);
  return cone;
}

ContactCone contact_cone(const Contact& contact, double mu) {
  return contact_cone(friction_contact(contact, mu));
}

bool contains(const ContactCone& cone, const Vec2& f) {
  switch (cone.shape) {
    case ConeShape::plane:
      return true;
    case ConeShape::half_plane:
      return cross(cone.lo, f) >= 0;
    case ConeShape::pointed:
      break;
  }
  // The two edge half-planes, and the bisector's half-plane for a single ray (opening 0).
  return cross(cone.lo, f) >= 0 && cross(f, cone.hi) >= 0 && (cone.lo + cone.hi).dot(f) >= 0;
}

std::optional<double> required_mu(const FrictionContact& c, const Vec2& f) {
  if (f.x() == 0 && f.y() == 0) return 0.0;
  const Vec2 t1 = statics_detail::tangent_of(c.n_cw_W), t2 = statics_detail::tangent_of(c.n_ccw_W);
  const double n1 = c.n_cw_W.dot(f), f1 = t1.dot(f);   // f1 > 0: clockwise of the sector's cw end
  const double n2 = c.n_ccw_W.dot(f), f2 = t2.dot(f);  // f2 < 0: counter-clockwise of its ccw end
  const double lock = self_locking_mu(c);
  if (lock == kInf) {  // one normal: |f|/N
    if (!(n1 > 0)) return std::nullopt;
    return std::abs(f1) / n1;
  }
  if (f1 <= 0 && f2 >= 0 && (c.n_cw_W + c.n_ccw_W).dot(f) >= 0) return 0.0;  // inside the sector
  // Outside: the angle to the nearer end of the sector, measured from that end's normal.
  const double a1 = polar_angle(f1, n1), a2 = polar_angle(-f2, n2);  // > 0 outside that end
  const double tan_psi =
      (a1 > 0 && (a2 <= 0 || a1 <= a2)) ? (n1 > 0 ? f1 / n1 : kInf) : (n2 > 0 ? -f2 / n2 : kInf);
  return std::min(tan_psi, lock);
}

}  // namespace footing
