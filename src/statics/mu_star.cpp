// μ* (docs/model.md §4.2): the least friction factor at which equilibrium exists.
//
// At factor k each cone constraint is a half-line in λ whose end moves with k, and the feasible set
// only grows with k. Feasibility can change only where two ends meet (a quadratic in k), where an
// end passes through infinity (a cone edge turns parallel to u: linear in k), where a constraint
// with no λ in it changes sign, or where a vertex contact turns self-locking. Between consecutive
// such events it is decided once; μ* is the event that opens the first feasible stretch, and the
// solution at μ* is the limit of the feasible interval there.
#include <algorithm>
#include <cmath>

#include "numeric/roots.hpp"
#include "statics/detail.hpp"

namespace footing {

using statics_detail::kInf;
using statics_detail::LambdaBounds;
using statics_detail::LambdaConstraints;

namespace {

/// The largest coefficient μ* can be: larger requirements come only from geometry degenerate to
/// rounding (a link tangent to both contact faces to within 1e-12 rad), and mean no μ*.
constexpr double kMaxResolvedMu = 1e12;

/// The μ* solution at λ, unless a force exceeds kMaxReportedForce weights (a squeeze that large
/// comes from faces nearly along the link): μ* and λ stand, the forces could not be shown in
/// equilibrium to 10⁻⁹ of W.
std::optional<std::array<Vec2, 2>> reported_forces(const ForceLine& line, double lambda) {
  const auto& p = *line.particular;
  const double limit2 = statics_detail::kMaxReportedForce * statics_detail::kMaxReportedForce *
                        (p[0] + p[1]).squaredNorm();
  const std::array<Vec2, 2> F = forces_at(line, lambda);
  if (F[0].squaredNorm() > limit2 || F[1].squaredNorm() > limit2) return std::nullopt;
  return F;
}

/// The factor at which a contact of coefficient `coefficient` turns self-locking: the largest
/// whose product with the coefficient does not exceed `lock`, the test LambdaConstraints::active
/// makes. At it the contact still constrains (its cone is exactly the half-plane), as in exact
/// arithmetic, and at every factor above it does not. lock / coefficient alone can round to
/// either side of that edge, and μ* can sit on it.
double lock_factor(double lock, double coefficient) {
  double k = lock / coefficient;
  if (!std::isfinite(k)) return k;
  while (k * coefficient > lock) k = std::nextafter(k, 0.0);
  while (std::nextafter(k, kInf) * coefficient <= lock) k = std::nextafter(k, kInf);
  return k;
}

/// The test point of the stretch (left, right) between consecutive events: any interior point
/// decides it; one within a unit of `left` keeps the constraints well apart. The stretch past the
/// last event is tested no further than the largest resolved factor. Two events one unit in the
/// last place apart (one event computed two ways) have no point between them: then the right one
/// is tested, so that what changes at the left one (a vertex turning self-locking) shows.
double test_point(double left, double right, double k_max) {
  if (right < kInf) {
    const double t = left + std::min(0.5 * (right - left), 1 + left);
    return t > left ? t : right;
  }
  return std::min(2 * left + 1, k_max);
}

/// Candidate factors: the positive, finite event values.
struct Candidates {
  std::array<double, 96> k;  // the first n are set
  int n = 0;
  double k_max = kInf;  ///< events beyond it are not resolved
  void add(double v) {
    if (v > 0 && v < k_max && n < static_cast<int>(k.size())) k[n++] = v;
  }
  /// Roots of d2·k² + d1·k + d0, and the extremum where two nearby roots may merge by rounding.
  void add_quadratic(double d2, double d1, double d0) {
    // No sign change among the coefficients: no positive root, nor a positive extremum.
    if ((d2 >= 0 && d1 >= 0 && d0 >= 0) || (d2 <= 0 && d1 <= 0 && d0 <= 0)) return;
    if (d2 == 0) {
      if (d1 != 0) add(-d0 / d1);
      return;
    }
    add(-d1 / (2 * d2));
    std::array<double, 2> roots;
    for (int i = 0, m = numeric::quadratic_roots(d2, d1, d0, roots); i < m; ++i) add(roots[i]);
  }
  void sort_unique() {
    std::sort(k.begin(), k.begin() + n);
    n = static_cast<int>(std::unique(k.begin(), k.begin() + n) - k.begin());
  }
};

double least_squeeze(double lo, double hi) {
  if (lo > hi) return 0.5 * (lo + hi);  // a single point, split by rounding
  return std::clamp(0.0, lo, hi);
}

/// The cone of contact i at factor k.
ContactCone cone_at(const StaticsProblem& pb, int i, double coefficient) {
  FrictionContact fc = pb.contacts[i];
  fc.mu = coefficient;
  return statics_detail::cone_edges(fc);
}

statics_detail::PlanarHull sum_hull(const StaticsProblem& pb, const std::array<double, 2>& base,
                                    double k, std::array<Vec2, 8>& gens, std::array<int, 8>& owner,
                                    int& n) {
  n = 0;
  for (int i = 0; i < 2; ++i) {
    const int m = statics_detail::generators(cone_at(pb, i, k * base[i]), gens.data() + n);
    for (int j = 0; j < m; ++j) owner[n++] = i;
  }
  return statics_detail::planar_hull(gens.data(), n);
}

/// Coincident contact points on the gravity line: equilibrium is −W in the sum of the two cones.
MuStar coincident_mu_star(const StaticsProblem& pb, MuStar out) {
  const Vec2 w = -pb.weight_W;
  const auto& base = out.base;
  // The cone edges, unnormalised and affine in k: e(k) = e0 + k·e1.
  std::array<Vec2, 4> e0, e1;
  for (int i = 0; i < 2; ++i) {
    const FrictionContact& c = pb.contacts[i];
    e0[2 * i] = c.n_cw_W, e1[2 * i] = -base[i] * perp(c.n_cw_W);
    e0[2 * i + 1] = c.n_ccw_W, e1[2 * i + 1] = base[i] * perp(c.n_ccw_W);
  }
  Candidates cand;
  cand.k_max = kMaxResolvedMu / std::max(base[0], base[1]);
  for (int i = 0; i < 2; ++i)
    if (base[i] > 0) cand.add(lock_factor(self_locking_mu(pb.contacts[i]), base[i]));
  for (int j = 0; j < 4; ++j) {
    // Edge j turns parallel to w; edges j and l turn parallel (the hull changes its edges).
    if (const double c1 = cross(e1[j], w); c1 != 0) cand.add(-cross(e0[j], w) / c1);
    for (int l = j + 1; l < 4; ++l)
      cand.add_quadratic(cross(e1[j], e1[l]), cross(e0[j], e1[l]) + cross(e1[j], e0[l]),
                         cross(e0[j], e0[l]));
  }
  cand.sort_unique();

  std::array<Vec2, 8> gens;
  std::array<int, 8> owner;
  int ng = 0;
  const auto member = [&](double k) {
    return statics_detail::contains(sum_hull(pb, base, k, gens, owner, ng), w);
  };
  double k_star = -1, k_test = 0;
  if (member(0.0)) {
    k_star = 0;
  } else {
    for (int j = 0; j <= cand.n; ++j) {
      const double left = j == 0 ? 0.0 : cand.k[j - 1];
      const double test = test_point(left, j < cand.n ? cand.k[j] : kInf, cand.k_max);
      if (member(test)) {
        k_star = left, k_test = test;
        break;
      }
    }
  }
  if (k_star < 0) return out;
  out.factor = k_star;
  out.mu = std::array<double, 2>{k_star * base[0], k_star * base[1]};
  // Continuous entry through an edge is attained; a jump of the hull to the plane is attained
  // only if −W is already in the closed hull at μ*.
  const bool jump = k_star > 0 && sum_hull(pb, base, k_test, gens, owner, ng).kind ==
                                      statics_detail::PlanarHull::Kind::plane;
  const auto hull_star = sum_hull(pb, base, k_star, gens, owner, ng);
  out.attained = !jump || statics_detail::contains(hull_star, w);
  if (!out.attained) return out;
  // Split −W over the generators at μ*: the pair (or single generator) that holds it most firmly.
  double best = -kInf;
  Vec2 F_A = Vec2::Zero();
  const double wn = w.norm();
  for (int a = 0; a < ng; ++a) {
    const Vec2& g = gens[a];
    if (g.dot(w) > 0) {
      const double score = -std::abs(cross(g, w)) / (g.norm() * wn);
      if (score > best)
        best = score, F_A = owner[a] == 0 ? Vec2(g.dot(w) / g.squaredNorm() * g) : Vec2::Zero();
    }
    for (int b = a + 1; b < ng; ++b) {
      const Vec2& h = gens[b];
      const double gh = cross(g, h);
      if (gh == 0) continue;
      const double ca = cross(w, h) / gh, cb = cross(g, w) / gh;
      const double score = std::min(ca * g.norm(), cb * h.norm()) / wn;
      if (score > best) {
        best = score;
        F_A = Vec2::Zero();
        if (owner[a] == 0) F_A += std::max(ca, 0.0) * g;
        if (owner[b] == 0) F_A += std::max(cb, 0.0) * h;
      }
    }
  }
  out.forces = std::array<Vec2, 2>{F_A, w - F_A};
  return out;
}

}  // namespace

std::array<double, 2> statics_detail::mu_star_base(const StaticsProblem& pb) {
  const double mu_A = pb.contacts[0].mu, mu_B = pb.contacts[1].mu;
  return mu_A == mu_B ? std::array<double, 2>{1.0, 1.0} : std::array<double, 2>{mu_A, mu_B};
}

double statics_detail::configured_factor(const StaticsProblem& pb) {
  const double mu_A = pb.contacts[0].mu;
  return mu_A == pb.contacts[1].mu ? mu_A : 1.0;
}

MuStar mu_star(const StaticsProblem& pb, const ForceLine& line) {
  MuStar out;
  out.base = statics_detail::mu_star_base(pb);
  if (line.kind == ParticularKind::none) return out;
  if (line.kind == ParticularKind::coincident) return coincident_mu_star(pb, out);
  return statics_detail::mu_star(line, statics_detail::lambda_constraints(pb, line, out.base));
}

namespace {

/// The events of the constraints, sorted: where feasibility can change as the factor grows.
Candidates events(const LambdaConstraints& cs) {
  const auto& base = cs.coefficient;
  Candidates cand;
  cand.k_max = kMaxResolvedMu / std::max(base[0], base[1]);
  for (int i = 0; i < 2; ++i)
    if (base[i] > 0) cand.add(lock_factor(cs.lock[i], base[i]));
  for (int j = 0; j < cs.n; ++j) {
    const auto& c = cs.c[j];
    if (c.a1 != 0) cand.add(-c.a0 / c.a1);
    if (c.b1 != 0) cand.add(-c.b0 / c.b1);
    for (int l = j + 1; l < cs.n; ++l) {
      const auto& d = cs.c[l];
      // The two ends coincide where a_j·b_l − a_l·b_j = 0.
      cand.add_quadratic(c.a1 * d.b1 - d.a1 * c.b1,
                         c.a0 * d.b1 + c.a1 * d.b0 - d.a0 * c.b1 - d.a1 * c.b0,
                         c.a0 * d.b0 - d.a0 * c.b0);
    }
  }
  cand.sort_unique();
  return cand;
}

/// μ* = 0 where equilibrium needs no friction: λ the least squeeze there.
std::optional<MuStar> frictionless(const ForceLine& line, const LambdaConstraints& cs) {
  const LambdaBounds b0 = statics_detail::evaluate(cs, 0.0);
  if (b0.empty) return std::nullopt;
  MuStar out;
  out.base = cs.coefficient;
  out.factor = 0.0;
  out.mu = std::array<double, 2>{0.0, 0.0};
  out.attained = true;
  out.lambda = least_squeeze(b0.lo, b0.hi);
  out.forces = reported_forces(line, *out.lambda);
  return out;
}

/// A function a·λ + b.
struct Affine {
  double a = 0, b = 0;
  double operator()(double lambda) const { return a * lambda + b; }
};

/// Two contacts on one face each, with no equilibrium at zero friction. Contact i holds at factor
/// k where |T_i(λ)| ≤ k·A_i(λ): T_i is its force's tangential component and A_i its normal one
/// times its coefficient, both affine in λ (its edges' constraints read ±T_i + k·A_i ≥ 0). So μ*
/// is the least over λ, where both A_i > 0, of max_i |T_i|/A_i. Each ratio is strictly monotone on
/// either side of its zero (T_i/A_i is a Möbius map, unless T_i ∝ A_i), so the larger one is least
/// where the two cross, T_0·A_1 = ±T_1·A_0: a quadratic. That is the least overall when the larger
/// ratio rises towards both ends of λ's range: at an end where some A_i vanishes (T_i does not:
/// they are not proportional) it is unbounded; at infinity ratio i tends to |T_i′|/A_i′, which
/// must lie above. Where anything is left undecided the scan decides.
std::optional<MuStar> crossing(const ForceLine& line, const LambdaConstraints& cs) {
  if (cs.n != 6 || !cs.one_normal[0] || !cs.one_normal[1]) return std::nullopt;
  std::array<Affine, 2> T, A;
  double from = -kInf, to = kInf;  // where both A_i > 0
  for (int i = 0; i < 2; ++i) {
    const auto& c = cs.c[3 * i + 1];  // the counter-clockwise edge: T_i + k·A_i ≥ 0
    T[i] = {c.a0, c.b0};
    A[i] = {c.a1, c.b1};
    const double ta = T[i].a * A[i].b, at = T[i].b * A[i].a;
    if (std::abs(ta - at) <= 1e-12 * (std::abs(ta) + std::abs(at)))
      return std::nullopt;  // T_i ∝ A_i
    if (A[i].a > 0)
      from = std::max(from, -A[i].b / A[i].a);
    else if (A[i].a < 0)
      to = std::min(to, -A[i].b / A[i].a);
    else if (A[i].b <= 0)
      return std::nullopt;
  }
  if (!(from < to)) return std::nullopt;
  double best = kInf, best_lambda = 0;
  for (const double s : {1.0, -1.0}) {
    const double d2 = T[0].a * A[1].a - s * T[1].a * A[0].a;
    const double d1 = T[0].a * A[1].b + T[0].b * A[1].a - s * (T[1].a * A[0].b + T[1].b * A[0].a);
    const double d0 = T[0].b * A[1].b - s * T[1].b * A[0].b;
    std::array<double, 2> roots{};
    int n = 0;
    if (d2 != 0)
      n = numeric::quadratic_roots(d2, d1, d0, roots);
    else if (d1 != 0)
      roots[0] = -d0 / d1, n = 1;
    for (int j = 0; j < n; ++j) {
      const double l = roots[j], a0 = A[0](l), a1 = A[1](l);
      if (!(l > from && l < to && a0 > 0 && a1 > 0)) continue;
      const double k = std::max(std::abs(T[0](l)) / a0, std::abs(T[1](l)) / a1);
      if (k < best) best = k, best_lambda = l;
    }
  }
  const double k_max = kMaxResolvedMu / std::max(cs.coefficient[0], cs.coefficient[1]);
  if (!(best > 0 && best < k_max)) return std::nullopt;
  // The limits at infinity, where λ's range reaches it.
  const auto limit = [&](double sign) {
    double m = 0;
    for (int i = 0; i < 2; ++i)
      m = std::max(m, sign * A[i].a > 0 ? std::abs(T[i].a / A[i].a) : kInf);
    return m;
  };
  constexpr double kClear = 1e-9;  // relative: the crossing below the limits by more than rounding
  if ((to == kInf && !(best < limit(1.0) * (1 - kClear))) ||
      (from == -kInf && !(best < limit(-1.0) * (1 - kClear))))
    return std::nullopt;
  MuStar out;
  out.base = cs.coefficient;
  out.factor = best;
  out.mu = std::array<double, 2>{best * cs.coefficient[0], best * cs.coefficient[1]};
  out.attained = true;
  out.lambda = best_lambda;
  out.forces = reported_forces(line, best_lambda);
  return out;
}

/// The scan of the factor's events, with no equilibrium at zero friction.
MuStar events_scan(const ForceLine& line, const LambdaConstraints& cs) {
  MuStar out;
  out.base = cs.coefficient;
  double k_star = -1;
  double lo = -kInf, hi = kInf;
  {
    const Candidates cand = events(cs);
    for (int j = 0; j <= cand.n; ++j) {
      const double left = j == 0 ? 0.0 : cand.k[j - 1];
      const double test = test_point(left, j < cand.n ? cand.k[j] : kInf, cand.k_max);
      const LambdaBounds bt = statics_detail::evaluate(cs, test);
      if (bt.empty) continue;
      k_star = left;
      bool jump = false;
      for (int i = 0; i < 2; ++i) jump |= cs.active(i, left) && !cs.active(i, test);
      if (jump) {
        // A vertex turned self-locking just above μ*: equilibrium at μ* itself needs its
        // half-plane.
        const LambdaBounds bs = statics_detail::evaluate(cs, left);
        out.attained = !bs.empty;
        lo = bs.lo, hi = bs.hi;
        break;
      }
      // The limit of the feasible interval as k decreases to μ*: the ends that bind just above.
      out.attained = true;
      const auto is_own_pole = [&](const statics_detail::LambdaConstraint& c) {
        return c.a1 != 0 && -c.a0 / c.a1 == left;
      };
      if (bt.arg_lo >= 0) {
        const auto& c = cs.c[bt.arg_lo];
        const double a = c.a(left);
        if (a > 0 && !is_own_pole(c))
          lo = -c.b(left) / a;
        else
          out.attained = false;  // the lower end comes down from +∞: unbounded squeeze
      }
      if (bt.arg_hi >= 0) {
        const auto& c = cs.c[bt.arg_hi];
        const double a = c.a(left);
        if (a < 0 && !is_own_pole(c))
          hi = -c.b(left) / a;
        else
          out.attained = false;
      }
      break;
    }
  }
  if (k_star < 0) return out;
  out.factor = k_star;
  out.mu = std::array<double, 2>{k_star * out.base[0], k_star * out.base[1]};
  if (!out.attained) return out;
  out.lambda = least_squeeze(lo, hi);
  out.forces = reported_forces(line, *out.lambda);
  return out;
}

}  // namespace

MuStar statics_detail::mu_star(const ForceLine& line, const LambdaConstraints& cs) {
  if (auto m = frictionless(line, cs)) return *m;
  if (auto m = crossing(line, cs)) return *m;
  return events_scan(line, cs);
}

MuStar statics_detail::mu_star_scan(const ForceLine& line, const LambdaConstraints& cs) {
  if (auto m = frictionless(line, cs)) return *m;
  return events_scan(line, cs);
}

std::optional<MuStar> statics_detail::mu_star_crossing(const ForceLine& line,
                                                       const LambdaConstraints& cs) {
  if (auto m = frictionless(line, cs)) return m;
  return crossing(line, cs);
}

bool in_equilibrium(const StaticsProblem& pb, const ForceLine& line) {
  if (line.kind == ParticularKind::none) return false;
  if (line.kind == ParticularKind::coincident) {
    std::array<Vec2, 8> gens;
    std::array<int, 8> owner;
    int n = 0;
    const auto hull = sum_hull(pb, {pb.contacts[0].mu, pb.contacts[1].mu}, 1.0, gens, owner, n);
    return statics_detail::contains(hull, -pb.weight_W);
  }
  return !lambda_interval(pb, line).empty;
}

}  // namespace footing
