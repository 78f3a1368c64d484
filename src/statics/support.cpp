// The CoM support interval and the critical tilt (docs/model.md §4.4 and §4.7), both from the cone
// of force pairs in the two contact cones, described by its rays (double description).
#include <algorithm>
#include <cmath>
#include <numbers>

#include "statics/detail.hpp"

namespace footing {

using statics_detail::kInf;
using statics_detail::PlanarHull;
using statics_detail::RaySet;

namespace statics_detail {

int generators(const ContactCone& cone, Vec2* out) {
  switch (cone.shape) {
    case ConeShape::plane:
      out[0] = Vec2::UnitX(), out[1] = Vec2::UnitY();
      out[2] = -Vec2::UnitX(), out[3] = -Vec2::UnitY();
      return 4;
    case ConeShape::half_plane:
      out[0] = cone.lo, out[1] = -cone.lo, out[2] = perp(cone.lo);
      return 3;
    case ConeShape::pointed:
      break;
  }
  out[0] = cone.lo;
  if (cone.hi == cone.lo) return 1;
  out[1] = cone.hi;
  return 2;
}

PlanarHull planar_hull(const Vec2* v, int n) {
  // Decided by the signs of cross products, with no angles and no sorting: the hull is not the
  // plane exactly when some generator v_i has every other one on its counter-clockwise side
  // (cross ≥ 0), and then v_i is its clockwise edge.
  PlanarHull h;
  const auto is_zero = [](const Vec2& x) { return x.x() == 0 && x.y() == 0; };
  int lo = -1;
  bool any = false;
  for (int i = 0; i < n && lo < 0; ++i) {
    if (is_zero(v[i])) continue;
    any = true;
    bool edge = true;
    for (int j = 0; j < n && edge; ++j) edge = cross(v[i], v[j]) >= 0;
    if (edge) lo = i;
  }
  if (!any) return h;
  if (lo < 0) {
    h.kind = PlanarHull::Kind::plane;
    return h;
  }
  // Within the closed half-plane left of v_lo: a generator opposite to it makes the hull a line or
  // a half-plane; otherwise the most counter-clockwise generator is the other edge.
  int hi = lo, opposite = -1;
  bool inside = false;  // some generator strictly left of v_lo
  for (int j = 0; j < n; ++j) {
    if (is_zero(v[j])) continue;
    const double c = cross(v[lo], v[j]);
    if (c == 0 && v[lo].dot(v[j]) < 0) opposite = j;
    if (c > 0) inside = true;
    if (cross(v[hi], v[j]) > 0) hi = j;
  }
  h.lo = v[lo].normalized();
  if (opposite >= 0) {
    h.hi = v[opposite].normalized();
    h.kind = inside ? PlanarHull::Kind::half_plane : PlanarHull::Kind::line;
  } else {
    h.hi = v[hi].normalized();
    h.kind = PlanarHull::Kind::pointed;
  }
  return h;
}

bool contains(const PlanarHull& h, const Vec2& w) {
  switch (h.kind) {
    case PlanarHull::Kind::zero:
      return w.x() == 0 && w.y() == 0;
    case PlanarHull::Kind::pointed:
      return cross(h.lo, w) >= 0 && cross(w, h.hi) >= 0 && (h.lo + h.hi).dot(w) >= 0;
    case PlanarHull::Kind::line:
      return cross(h.lo, w) == 0;
    case PlanarHull::Kind::half_plane:
      return cross(h.lo, w) >= 0;
    case PlanarHull::Kind::plane:
      return true;
  }
  return false;
}

}  // namespace statics_detail

namespace {

/// Rays of C_A × C_B as vectors (F_A, F_B, 0, ...) in R^D.
template <int D>
void product_rays(const std::array<ContactCone, 2>& cones, RaySet<D>& rays) {
  rays.n = 0;
  for (int i = 0; i < 2; ++i) {
    std::array<Vec2, 4> g;
    const int m = statics_detail::generators(cones[i], g.data());
    for (int j = 0; j < m; ++j) {
      std::array<double, D> r{};
      r[2 * i] = g[j].x(), r[2 * i + 1] = g[j].y();
      rays.push(r);
    }
  }
}

/// Which signs the functional F ↦ g·F takes on a cone (besides 0 at its apex).
struct Signs {
  bool negative = false, positive = false;
};
Signs signs_on(const ContactCone& cone, const Vec2& g) {
  switch (cone.shape) {
    case ConeShape::plane: {
      const bool any = g.x() != 0 || g.y() != 0;
      return {any, any};
    }
    case ConeShape::half_plane: {
      const Vec2 m = perp(cone.lo);  // inner normal
      if (cross(g, m) != 0) return {true, true};
      const double s = g.dot(m);
      return {s<0, s> 0};
    }
    case ConeShape::pointed:
      break;
  }
  const double a = g.dot(cone.lo), b = g.dot(cone.hi);
  return {a < 0 || b<0, a> 0 || b > 0};
}

/// The contact whose cone is the whole plane, −1 if none (the first if both are).
int plane_contact(const std::array<ContactCone, 2>& cones) {
  for (int i = 0; i < 2; ++i)
    if (cones[i].shape == ConeShape::plane) return i;
  return -1;
}

}  // namespace

std::array<ContactCone, 2> statics_detail::cones_of(const StaticsProblem& pb) {
  return {statics_detail::cone_edges(pb.contacts[0]), statics_detail::cone_edges(pb.contacts[1])};
}

SupportInterval support_interval(const StaticsProblem& pb) {
  return statics_detail::support_interval(pb, statics_detail::cones_of(pb));
}

namespace {

/// The axis across gravity along which the support interval is measured.
Vec2 gravity_axis(const StaticsProblem& pb) {
  const Vec2 w_hat = (-pb.weight_W).normalized();
  return {w_hat.y(), -w_hat.x()};
}

/// The CoM offsets, from G along the axis, that the balancing pairs of two cones hold: the
/// moment about G of a pair summing to w, over |w|. The offset is affine in the pair, so its
/// extremes are at the vertices of the polygon of pairs, or unbounded along a recession
/// direction on which it grows.
struct Offsets {
  double lo = kInf, hi = -kInf;
  bool open_lo = false, open_hi = false, any = false;
  void take(double s) { lo = std::min(lo, s), hi = std::max(hi, s), any = true; }
  void recede(double moment) {
    if (moment > 0)
      open_hi = true;
    else if (moment < 0)
      open_lo = true;
  }
  SupportInterval interval(const Vec2& axis, double s_G) const {
    SupportInterval out;
    out.axis_W = axis;
    if (!any) return out;
    out.empty = false;
    if (!open_lo) out.lo = s_G + lo;
    if (!open_hi) out.hi = s_G + hi;
    return out;
  }
};

/// Two pointed cones: the pairs are F_A in P = C_A ∩ (w − C_B), F_B = w − F_A. P's vertices are
/// where two of its edges' lines meet that are not parallel: F_A = 0 where w ∈ C_B, F_A = w where
/// w ∈ C_A, and the crossings of C_A's edges with those of w − C_B (parallel ones, as on one face,
/// cross nowhere or overlap between vertices of those kinds). Its recession directions are
/// spanned by the edges of either cone that lie in C_A ∩ −C_B.
Offsets pointed_offsets(const StaticsProblem& pb, const std::array<ContactCone, 2>& cones) {
  const Vec2 w = -pb.weight_W;
  const double wn = w.norm();
  const Vec2 r_A = pb.contacts[0].point_W - pb.com_W, r_B = pb.contacts[1].point_W - pb.com_W;
  std::array<Vec2, 4> ga, gb;
  const int na = statics_detail::generators(cones[0], ga.data());
  const int nb = statics_detail::generators(cones[1], gb.data());
  const PlanarHull C_A{PlanarHull::Kind::pointed, cones[0].lo, cones[0].hi};
  const PlanarHull C_B{PlanarHull::Kind::pointed, cones[1].lo, cones[1].hi};
  const auto offset = [&](const Vec2& F_A) {
    return (cross(r_A, F_A) + cross(r_B, Vec2(w - F_A))) / wn;
  };
  Offsets o;
  if (statics_detail::contains(C_B, w)) o.take(offset(Vec2::Zero()));
  if (statics_detail::contains(C_A, w)) o.take(offset(w));
  constexpr double kParallel = 1e-12;  // unit edges this close to parallel: crossings at 1e12·|w|
  for (int i = 0; i < na; ++i)
    for (int j = 0; j < nb; ++j) {
      // α·a + β·b = w with α, β ≥ 0: F_A = α·a on C_A's edge and on w − C_B's.
      const Vec2 &a = ga[i], &b = gb[j];
      const double c = cross(a, b);
      if (std::abs(c) <= kParallel) continue;
      const double alpha = cross(w, b) / c, beta = cross(a, w) / c;
      if (alpha >= 0 && beta >= 0) o.take(offset(alpha * a));
    }
  const Vec2 arm = r_A - r_B;  // the offset's rate along a recession direction d is arm × d / |w|
  for (int i = 0; i < na; ++i)
    if (statics_detail::contains(C_B, -ga[i])) o.recede(cross(arm, ga[i]));
  for (int j = 0; j < nb; ++j)
    if (statics_detail::contains(C_A, -gb[j])) o.recede(-cross(arm, gb[j]));
  return o;
}

/// Any cones, by double description: (F_A, F_B, t) with F_A ∈ C_A, F_B ∈ C_B, t ≥ 0 and
/// F_A + F_B = t·w; rays with t > 0 are the vertices of the polygon of balancing pairs (scaled
/// by t), rays with t = 0 its recession rays.
Offsets ray_offsets(const StaticsProblem& pb, const std::array<ContactCone, 2>& cones) {
  const Vec2 w = -pb.weight_W;
  const double wn = w.norm();
  const Vec2 r_A = pb.contacts[0].point_W - pb.com_W, r_B = pb.contacts[1].point_W - pb.com_W;
  RaySet<5> q0, q1, q2;
  product_rays(cones, q0);
  q0.push({0, 0, 0, 0, 1});
  statics_detail::cut<5>(q0, {1, 0, 1, 0, -w.x()}, q1);
  statics_detail::cut<5>(q1, {0, 1, 0, 1, -w.y()}, q2);
  Offsets o;
  for (int j = 0; j < q2.n; ++j) {
    const auto& r = q2.r[j];
    const double moment = cross(r_A, Vec2(r[0], r[1])) + cross(r_B, Vec2(r[2], r[3]));
    if (r[4] > 0)
      o.take(moment / (r[4] * wn));
    else
      o.recede(moment);
  }
  return o;
}

}  // namespace

SupportInterval statics_detail::support_interval(const StaticsProblem& pb,
                                                 const std::array<ContactCone, 2>& cones) {
  SupportInterval out;
  out.axis_W = gravity_axis(pb);
  const double s_G = pb.com_W.dot(out.axis_W);

  if (pb.contacts[0].point_W == pb.contacts[1].point_W) {
    // One point: the gravity line must pass through it, with −W in the sum of the cones.
    StaticsProblem on_line = pb;
    on_line.com_W = pb.contacts[0].point_W;
    if (!in_equilibrium(on_line, force_line(on_line))) return out;
    out.empty = false;
    out.lo = out.hi = pb.contacts[0].point_W.dot(out.axis_W);
    return out;
  }

  // A self-locking contact i takes any force: the other contact j must balance the moment about
  // p_i alone, (p_j − p_i) × F_j = |w|·(s_G − s_i), with F_j anywhere in its cone.
  if (const int i = plane_contact(cones); i >= 0) {
    const int j = 1 - i;
    const double s_i = pb.contacts[i].point_W.dot(out.axis_W);
    const Signs v = signs_on(cones[j], perp(pb.contacts[j].point_W - pb.contacts[i].point_W));
    out.empty = false;
    if (!v.negative) out.lo = s_i;
    if (!v.positive) out.hi = s_i;
    return out;
  }

  const bool pointed = cones[0].shape == ConeShape::pointed && cones[1].shape == ConeShape::pointed;
  return (pointed ? pointed_offsets(pb, cones) : ray_offsets(pb, cones)).interval(out.axis_W, s_G);
}

SupportInterval statics_detail::support_interval_pointed(const StaticsProblem& pb,
                                                         const std::array<ContactCone, 2>& cones) {
  const Vec2 axis = gravity_axis(pb);
  return pointed_offsets(pb, cones).interval(axis, pb.com_W.dot(axis));
}

SupportInterval statics_detail::support_interval_rays(const StaticsProblem& pb,
                                                      const std::array<ContactCone, 2>& cones) {
  const Vec2 axis = gravity_axis(pb);
  return ray_offsets(pb, cones).interval(axis, pb.com_W.dot(axis));
}

std::optional<double> support_margin(const SupportInterval& in, double s) {
  if (in.empty) return std::nullopt;
  double m = kInf;
  if (in.lo) m = std::min(m, s - *in.lo);
  if (in.hi) m = std::min(m, *in.hi - s);
  return m;
}

CriticalTilt critical_tilt(const StaticsProblem& pb) {
  return statics_detail::critical_tilt(pb, statics_detail::cones_of(pb));
}

CriticalTilt statics_detail::critical_tilt(const StaticsProblem& pb,
                                           const std::array<ContactCone, 2>& cones) {
  CriticalTilt out;
  const Vec2 r_A = pb.contacts[0].point_W - pb.com_W, r_B = pb.contacts[1].point_W - pb.com_W;
  // K = {F_A + F_B : F_A ∈ C_A, F_B ∈ C_B, zero moment about G}: the support directions −ĝ for
  // which equilibrium exists, a convex cone (the conditions are linear and homogeneous).
  PlanarHull K;
  if (const int i = plane_contact(cones); i >= 0) {
    // Contact i takes any force: w − F_j there balances the moment iff r_i × w = (p_i − p_j) × F_j
    // for some F_j in the other cone. K is the plane, a half-plane bounded by the line G p_i, or
    // that line.
    const int j = 1 - i;
    const Vec2 r_i = i == 0 ? r_A : r_B;
    const Signs v = signs_on(cones[j], perp(pb.contacts[i].point_W - pb.contacts[j].point_W));
    if ((r_i.x() == 0 && r_i.y() == 0) || (v.negative && v.positive)) {
      K.kind = PlanarHull::Kind::plane;
    } else {
      K.lo = (v.positive || !v.negative ? r_i : Vec2(-r_i)).normalized();
      K.hi = -K.lo;
      K.kind = v.positive || v.negative ? PlanarHull::Kind::half_plane : PlanarHull::Kind::line;
    }
  } else {
    // The cut of C_A × C_B by the hyperplane of zero moment, summed to F_A + F_B: spanned by the
    // generators of either cone with no moment about G, and by each pair of opposite moments
    // combined to none, m_p·g_q − m_q·g_p (double description, in the plane of the sums).
    std::array<Vec2, 8> gens;
    std::array<double, 8> moment;
    int n = 0;
    for (int c = 0; c < 2; ++c) {
      const int m = statics_detail::generators(cones[c], gens.data() + n);
      for (int j = 0; j < m; ++j, ++n) moment[n] = cross(c == 0 ? r_A : r_B, gens[n]);
    }
    std::array<Vec2, 24> sums;
    int ns = 0;
    for (int p = 0; p < n; ++p) {
      if (moment[p] == 0) sums[ns++] = gens[p];
      if (!(moment[p] > 0)) continue;
      for (int q = 0; q < n; ++q)
        if (moment[q] < 0) sums[ns++] = moment[p] * gens[q] - moment[q] * gens[p];
    }
    K = statics_detail::planar_hull(sums.data(), ns);
  }

  const Vec2 w0 = (-pb.weight_W).normalized();
  constexpr double half_pi = std::numbers::pi / 2;
  using Kind = PlanarHull::Kind;
  switch (K.kind) {
    case Kind::zero:
      return out;
    case Kind::plane:
      out.in_equilibrium = true;
      return out;
    case Kind::line:
      if (cross(K.lo, w0) != 0) return out;
      out.in_equilibrium = true, out.down = 0.0, out.up = 0.0;
      return out;
    case Kind::pointed:
    case Kind::half_plane:
      break;
  }
  if (!statics_detail::contains(K, w0)) return out;
  out.in_equilibrium = true;
  // Turning the terrain counter-clockwise turns −ĝ clockwise, towards K's clockwise edge lo. Both
  // crosses are ≥ 0 inside K; max keeps a −0 from turning an angle of π into −π.
  const double to_lo = polar_angle(std::max(0.0, cross(K.lo, w0)), K.lo.dot(w0));
  const double to_hi = polar_angle(std::max(0.0, cross(w0, K.hi)), w0.dot(K.hi));
  if (to_lo < half_pi) out.up = to_lo;
  if (to_hi < half_pi) out.down = to_hi;
  return out;
}

}  // namespace footing
