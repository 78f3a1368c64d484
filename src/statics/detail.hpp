// Shared internals of the statics stage: the λ constraints of the cones, the cone generators and
// the double-description cut used for the support interval and the critical tilt.
#pragma once

#include <array>
#include <limits>

#include "footing/statics.hpp"

namespace footing::statics_detail {

inline constexpr double kInf = std::numeric_limits<double>::infinity();

/// The largest force, in weights, that is reported: doubles add forces to about 10⁻¹⁶ of them, so
/// beyond 10⁶·W a force pair could not be shown in equilibrium to 10⁻⁹ of W.
inline constexpr double kMaxReportedForce = 1e6;

/// Unit tangent of a normal: the normal rotated clockwise (docs/notation.md).
inline Vec2 tangent_of(const Vec2& n) { return {n.y(), -n.x()}; }

/// One cone constraint on λ at friction factor k: (a0 + a1·k)·λ + (b0 + b1·k) ≥ 0.
struct LambdaConstraint {
  double a0 = 0, a1 = 0, b0 = 0, b1 = 0;
  int contact = 0;
  double a(double k) const { return a0 + a1 * k; }
  double b(double k) const { return b0 + b1 * k; }
};

/// The constraints of both contacts on the line of equilibria, as functions of the factor k that
/// scales coefficient[i] (contact i's coefficient is k·coefficient[i]). Contact i's constraints
/// hold while k·coefficient[i] ≤ lock[i]; above, its cone is the plane and it constrains nothing.
struct LambdaConstraints {
  std::array<LambdaConstraint, 6> c{};
  int n = 0;
  std::array<double, 2> coefficient{};
  std::array<double, 2> lock{};      ///< self_locking_mu of each contact
  std::array<bool, 2> one_normal{};  ///< contact i on one face: its cone turns about one normal
  bool active(int contact, double k) const { return !(k * coefficient[contact] > lock[contact]); }
};

LambdaConstraints lambda_constraints(const StaticsProblem& problem, const ForceLine& line,
                                     const std::array<double, 2>& coefficient);

/// The coefficients μ*'s factor scales (MuStar::base): (1, 1) when the contacts' coefficients are
/// equal, else the coefficients themselves. The configured friction is then the factor
/// configured_factor: each constraint reads the same numbers as with the coefficients at factor 1.
std::array<double, 2> mu_star_base(const StaticsProblem& problem);
double configured_factor(const StaticsProblem& problem);

/// μ* and the λ interval from constraints built once with mu_star_base, for a line of equilibria
/// (kind vertical or min_norm).
MuStar mu_star(const ForceLine& line, const LambdaConstraints& cs);
/// The two ways mu_star decides: the scan of the factor's events, for any cones; and, for two
/// contacts on one face each, the crossing of their required coefficients along the line, in
/// closed form (nullopt where it cannot decide alone: the scan then does).
MuStar mu_star_scan(const ForceLine& line, const LambdaConstraints& cs);
std::optional<MuStar> mu_star_crossing(const ForceLine& line, const LambdaConstraints& cs);
LambdaInterval lambda_interval(const LambdaConstraints& cs, double k);

/// The λ set of the constraints at factor k, with the constraints that bind each end (−1: none).
struct LambdaBounds {
  bool empty = false;
  double lo = -kInf, hi = kInf;
  int arg_lo = -1, arg_hi = -1;
};
LambdaBounds evaluate(const LambdaConstraints& cs, double k);

/// The cone of a contact at its own coefficient, without its opening angle (which needs
/// trigonometry and serves display only): what every computation of the stage uses.
ContactCone cone_edges(const FrictionContact& contact);

/// The cones of both contacts of a problem, built once for the support interval and the tilt.
std::array<ContactCone, 2> cones_of(const StaticsProblem& problem);

SupportInterval support_interval(const StaticsProblem& problem,
                                 const std::array<ContactCone, 2>& cones);
CriticalTilt critical_tilt(const StaticsProblem& problem, const std::array<ContactCone, 2>& cones);
/// The two ways support_interval decides the general case (no self-locking contact, two points):
/// for two pointed cones, from the vertices of the polygon of balancing pairs in closed form; for
/// any cones, by double description.
SupportInterval support_interval_pointed(const StaticsProblem& problem,
                                         const std::array<ContactCone, 2>& cones);
SupportInterval support_interval_rays(const StaticsProblem& problem,
                                      const std::array<ContactCone, 2>& cones);

/// The load of a leg for a spine along x_b (the unit vector at the pitch), computed once per pose.
LegLoad leg_load(const Vec2& force_W, const Vec2& point_W, const Vec2& hip_W, const Vec2& x_b);

/// Generators of a cone: its two edges (one for a ray), or three for a half-plane, four for the
/// plane, written from `out` on (room for four: callers collect both cones' in one array, with no
/// copy). Returns how many were written.
int generators(const ContactCone& cone, Vec2* out);

/// The cone spanned by a finite set of planar vectors.
struct PlanarHull {
  enum class Kind { zero, pointed, line, half_plane, plane } kind = Kind::zero;
  Vec2 lo = Vec2::Zero(),
       hi = Vec2::Zero();  ///< pointed / half_plane: edges, lo to hi counter-clockwise
};
PlanarHull planar_hull(const Vec2* v, int n);
/// Membership of w in the hull, decided on the given numbers.
bool contains(const PlanarHull& hull, const Vec2& w);

/// A set of rays of a polyhedral cone in R^D, fixed capacity (no allocation). The rays are left
/// uninitialised: only the first n are ever read, and clearing the capacity dominated the cost.
template <int D>
struct RaySet {
  static constexpr int kCapacity = 128;
  std::array<std::array<double, D>, kCapacity> r;
  int n = 0;
  void push(const std::array<double, D>& v) {
    if (n < kCapacity) r[n++] = v;
  }
};

/// The intersection of cone(in) with the hyperplane h·x = 0, as rays (double description: the rays
/// on the hyperplane, and each positive ray combined with each negative one).
template <int D>
void cut(const RaySet<D>& in, const std::array<double, D>& h, RaySet<D>& out) {
  std::array<double, RaySet<D>::kCapacity> hv;               // h·r for the first in.n rays
  std::array<int, RaySet<D>::kCapacity> positive, negative;  // the rays on each side, in order
  int np = 0, nn = 0;
  out.n = 0;
  for (int i = 0; i < in.n; ++i) {
    double s = 0;
    for (int d = 0; d < D; ++d) s += h[d] * in.r[i][d];
    hv[i] = s;
    if (s == 0) out.push(in.r[i]);
    if (s > 0) positive[np++] = i;
    if (s < 0) negative[nn++] = i;
  }
  for (int a = 0; a < np; ++a) {
    const int i = positive[a];
    for (int b = 0; b < nn; ++b) {
      const int j = negative[b];
      std::array<double, D> z;
      for (int d = 0; d < D; ++d) z[d] = hv[i] * in.r[j][d] - hv[j] * in.r[i][d];
      out.push(z);
    }
  }
}

}  // namespace footing::statics_detail
