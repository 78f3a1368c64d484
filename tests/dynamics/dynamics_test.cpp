// Dynamics (docs/model.md §5). Every expectation is derived here, independently of src/:
//  - closed forms for sliding on a slope (docs/model.md §7, derived again in the tests below);
//  - the terrain's height and derivatives evaluated from its spec (the Fourier coefficients of the
//    zig-zag derived in closed form here and checked against quadrature);
//  - an independent Newton–Euler model in maximal coordinates (G, β and both normal forces as
//    unknowns, the contact constraints as second derivatives of φ(P) = P_y − h(P_x) at the tips),
//    with velocities from φ̇ = 0 and no use of the library's derivatives;
//  - an independent simulation: that model integrated by fixed-step RK4 in maximal coordinates,
//    events bisected, stick/slide decided by a statics written here;
//  - invariants: energy conservation without friction, time reversal, independence of I_G.
#include "footing/dynamics.hpp"

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <algorithm>
#include <array>
#include <boost/math/quadrature/gauss_kronrod.hpp>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <numbers>
#include <optional>
#include <random>
#include <sstream>
#include <string>
#include <utility>
#include <variant>
#include <vector>

#include "footing/model.hpp"
#include "footing/pose.hpp"
#include "support/tolerances.hpp"

namespace footing {

// Readable enums in failure messages.
void PrintTo(EventKind k, std::ostream* os) { *os << to_string(k); }
void PrintTo(SimulationStatus s, std::ostream* os) { *os << to_string(s); }

namespace {

using test::kAngleTol;
using test::kGeometryTol;

constexpr double kPi = std::numbers::pi;
constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double deg(double d) { return d * kPi / 180.0; }

// q̈ and the normal forces against an independent computation, relative to max(|value|, scale)
// with scale g for q̈ and m·g for forces (the tolerance docs/model.md sets for forces).
constexpr double kDynamicsTol = 1e-9;
// Frictionless T + V drift over 10 s, relative to |E(0)| with datum y = 0 (docs/model.md §7, §8).
constexpr double kEnergyDriftTol = 1e-8;
// A sampled energy against ½·M·v² + m·g·y_G recomputed here at the sample's (q, v), relative to
// |E|: both are evaluations of the same closed form, so only rounding separates them.
constexpr double kEnergyFieldTol = 1e-9;
// Event times against the independent RK4 simulation, s (the acceptance list).
constexpr double kEventTimeTol = 1e-6;
// Event times against a closed form, s: docs/model.md §5 locates events to 1e-9 s.
constexpr double kEventExactTol = 1e-9;
// The RK4 reference must agree with itself at steps dt and dt/2 this well, s and m: with a
// global error ∝ dt⁴ the difference bounds the finer run's error, so the reference is at least
// 100 times more accurate than kEventTimeTol.
constexpr double kReferenceSelfTol = 1e-8;
// RK4 steps of the reference, s.
constexpr double kReferenceStep = 1e-3;
// Positions over a long run (10 s, ~10³ adaptive steps at the default rtol 1e-10), relative to the
// distance travelled: returning by time reversal, and against the reference's final state.
constexpr double kTrajectoryTol = 1e-7;
// Random states whose maximal-coordinate system is worse conditioned than this, or whose branch
// is near its end (|β′|·L_AB above kBranchEndLimit, where the one-coordinate system amplifies
// rounding like β′²), are not compared; they are counted and must stay rare.
constexpr double kConditionLimit = 1e6;
constexpr double kBranchEndLimit = 20.0;

// Random counts are multiplied by FOOTING_TEST_SCALE (default 1; e.g. 0.2 under sanitizers).
double test_scale() {
  const char* s = std::getenv("FOOTING_TEST_SCALE");
  const double v = s ? std::atof(s) : 1.0;
  return v > 0 ? v : 1.0;
}

// ---------------------------------------------------------------------------------------------
// The terrain, evaluated here from its spec: h, h′, h″.

struct RefJet {
  double h = 0, dh = 0, d2h = 0;
};

// The Fourier coefficients of zigzag(θ, r, d), derived here. The triangle t·(r − |x − r|) on
// [0, 2r] (t = tan θ), with u = x − r and k = nω, ω = 2π/T:
//   ∫ tri·cos(k x) dx = cos(kr)·∫_{−r}^{r} t(r − |u|)cos(ku) du − sin(kr)·∫ t(r − |u|)sin(ku) du
//                     = cos(kr)·2t·(1 − cos kr)/k²      (the odd integrand vanishes),
//   ∫ tri·sin(k x) dx = sin(kr)·2t·(1 − cos kr)/k²,
// times 2/T for a_n, b_n; the mean a_0 is the triangle's area r²t over T. The test
// FourierCoefficientsMatchQuadrature checks these numbers against quadrature of the zig-zag.
struct RefFourier {
  std::vector<double> a, b;
  double omega = 0;
};
RefFourier ref_fourier(const ZigzagFourierSpec& f) {
  const double r = f.half_base, T = 2 * r + f.gap, t = std::tan(f.angle);
  RefFourier s;
  s.omega = 2 * kPi / T;
  s.a.assign(f.harmonics + 1, 0.0);
  s.b.assign(f.harmonics + 1, 0.0);
  s.a[0] = r * r * t / T;
  for (int n = 1; n <= f.harmonics; ++n) {
    const double k = s.omega * n, c = (2 / T) * 2 * t * (1 - std::cos(k * r)) / (k * k);
    s.a[n] = c * std::cos(k * r);
    s.b[n] = c * std::sin(k * r);
  }
  return s;
}

class RefTerrain {
 public:
  explicit RefTerrain(const TerrainSpec& spec) : spec_(spec) {
    if (const auto* f = std::get_if<ZigzagFourierSpec>(&spec)) fourier_ = ref_fourier(*f);
  }
  RefJet operator()(double x) const {
    if (std::holds_alternative<FlatSpec>(spec_)) return {};
    if (const auto* s = std::get_if<SlopeSpec>(&spec_)) {
      const double m = std::tan(s->angle);
      return {m * x, m, 0.0};
    }
    if (const auto* s = std::get_if<SinusoidSpec>(&spec_)) {
      const double w = 2 * kPi / s->period, u = w * x + s->phase;
      return {s->amplitude * std::sin(u) + s->offset, s->amplitude * w * std::cos(u),
              -s->amplitude * w * w * std::sin(u)};
    }
    if (std::holds_alternative<ZigzagFourierSpec>(spec_)) {
      RefJet j{fourier_.a[0], 0.0, 0.0};
      for (std::size_t n = 1; n < fourier_.a.size(); ++n) {
        const double k = fourier_.omega * static_cast<double>(n), c = std::cos(k * x),
                     s = std::sin(k * x);
        j.h += fourier_.a[n] * c + fourier_.b[n] * s;
        j.dh += k * (fourier_.b[n] * c - fourier_.a[n] * s);
        j.d2h -= k * k * (fourier_.a[n] * c + fourier_.b[n] * s);
      }
      return j;
    }
    ADD_FAILURE() << "RefTerrain: only smooth graph terrains";
    return {};
  }
  static Vec2 tangent(const RefJet& j) { return Vec2(1.0, j.dh) / std::hypot(1.0, j.dh); }
  static Vec2 normal(const RefJet& j) { return Vec2(-j.dh, 1.0) / std::hypot(1.0, j.dh); }

 private:
  TerrainSpec spec_;
  RefFourier fourier_;
};

// ---------------------------------------------------------------------------------------------
// The robot as a rigid body, from its spec (docs/model.md §1): body-frame points relative to tip A.

struct RefBody {
  Vec2 tip_B = Vec2::Zero(), com = Vec2::Zero();  // B − A and G − A, body frame
  double mass = 0, inertia = 0, gravity = 0;
  std::array<double, 2> mu_k{}, mu_s{};
};
RefBody ref_body(const ModelSpec& spec) {
  const RobotSpec& r = spec.robot;
  const Vec2 A(-r.spine_length / 2, -r.leg_lengths[0]), B(r.spine_length / 2, -r.leg_lengths[1]);
  const Vec2 G(r.com_offset[0], r.com_offset[1]);
  RefBody b;
  b.tip_B = B - A;
  b.com = G - A;
  b.mass = r.mass;
  b.inertia = r.inertia.value();  // every spec in this file sets I_G explicitly
  b.gravity = spec.gravity;
  b.mu_k = kinetic_friction(r);
  b.mu_s = r.mu_static;
  return b;
}

// The pose at (q, β): A on the terrain at x = q, the body rotated by β.
struct RefPose {
  double q = 0, pitch = 0;
  Vec2 p_A, p_B, com, w, g;  // w = p_B − p_A, g = G − p_A
  RefJet jA, jB;
  double F = 0, F_beta = 0;  // F = h(q) + w_y − h(q + w_x) and ∂F/∂β = w_x + h′(x_B)·w_y
};
RefPose ref_pose(const RefBody& b, const RefTerrain& h, double q, double pitch) {
  RefPose p;
  p.q = q;
  p.pitch = pitch;
  p.jA = h(q);
  p.p_A = Vec2(q, p.jA.h);
  p.w = rotate(b.tip_B, pitch);
  p.g = rotate(b.com, pitch);
  p.p_B = p.p_A + p.w;
  p.com = p.p_A + p.g;
  p.jB = h(p.p_B.x());
  p.F = p.p_B.y() - p.jB.h;
  // dw/dβ = perp(w): ∂F/∂β = w_x − h′(x_B)·(−w_y).
  p.F_beta = p.w.x() + p.jB.dh * p.w.y();
  return p;
}
// Newton's method on F(q, ·) = 0 from a nearby pitch; nullopt when it does not converge.
std::optional<RefPose> ref_solve(const RefBody& b, const RefTerrain& h, double q, double guess) {
  double beta = guess;
  for (int it = 0; it < 60; ++it) {
    const RefPose p = ref_pose(b, h, q, beta);
    const double step = p.F / p.F_beta;
    if (!std::isfinite(step)) return std::nullopt;
    beta -= step;
    if (std::abs(step) < 1e-15) return ref_pose(b, h, q, beta);
  }
  const RefPose p = ref_pose(b, h, q, beta);
  if (std::abs(p.F) < 1e-14) return p;
  return std::nullopt;
}

// ---------------------------------------------------------------------------------------------
// Newton–Euler in maximal coordinates. Unknowns z = (ẍ_G, ÿ_G, β̈, N_A, N_B):
//   m·G̈ = N_A·d_A + N_B·d_B + (0, −m·g),        d_i = n_i − μ_k,i·s_i·t_i,
//   I_G·β̈ = N_A·(r_A × d_A) + N_B·(r_B × d_B),   r_i = p_i − G,
// and for each tip P (a point of the body) the second derivative of φ(P) = P_y − h(P_x) = 0:
//   P̈ = G̈ + β̈·perp(r) − β̇²·r,   φ̈ = P̈_y − h′·P̈_x − h″·Ṗ_x² = 0, i.e.
//   (ÿ_G − h′·ẍ_G) + β̈·(r_x + h′·r_y) = β̇²·(r_y − h′·r_x) + h″·Ṗ_x².

struct BodyState {  // maximal coordinates
  Vec2 com = Vec2::Zero(), dcom = Vec2::Zero();
  double pitch = 0, omega = 0;
};

// The tips of the body in maximal state s: positions, velocities and the terrain below them.
struct TipKinematics {
  std::array<Vec2, 2> r, tip, dtip;  // r_i = p_i − G
  std::array<RefJet, 2> jet;
};
TipKinematics tip_kinematics(const RefBody& b, const RefTerrain& h, const BodyState& s) {
  TipKinematics k;
  k.r = {rotate(-b.com, s.pitch), rotate(b.tip_B - b.com, s.pitch)};
  for (int i = 0; i < 2; ++i) {
    k.tip[i] = s.com + k.r[i];
    k.dtip[i] = s.dcom + s.omega * perp(k.r[i]);
    k.jet[i] = h(k.tip[i].x());
  }
  return k;
}
// The slip sign of each tip: the sign of its velocity along the terrain tangent.
std::array<int, 2> ref_slip(const TipKinematics& k) {
  std::array<int, 2> s{};
  for (int i = 0; i < 2; ++i) {
    const double u = RefTerrain::tangent(k.jet[i]).dot(k.dtip[i]);
    s[i] = u > 0 ? 1 : (u < 0 ? -1 : 0);
  }
  return s;
}

struct NewtonEuler {
  Vec2 acc = Vec2::Zero();  // G̈
  double alpha = 0;         // β̈
  std::array<double, 2> N{};
  double qdd = 0;   // ẍ of tip A
  double cond = 0;  // condition number of the row-scaled 5×5 matrix (with_condition)
};

NewtonEuler newton_euler(const RefBody& b, const RefTerrain& h, const BodyState& s,
                         std::array<int, 2> slip, bool with_condition = false) {
  const TipKinematics k = tip_kinematics(b, h, s);
  Eigen::Matrix<double, 5, 5> M = Eigen::Matrix<double, 5, 5>::Zero();
  Eigen::Matrix<double, 5, 1> rhs = Eigen::Matrix<double, 5, 1>::Zero();
  M(0, 0) = M(1, 1) = b.mass;
  M(2, 2) = b.inertia;
  rhs(1) = -b.mass * b.gravity;
  for (int i = 0; i < 2; ++i) {
    const Vec2 r = k.r[i];
    const RefJet& j = k.jet[i];
    const Vec2 d = RefTerrain::normal(j) - b.mu_k[i] * slip[i] * RefTerrain::tangent(j);
    M(0, 3 + i) = -d.x();
    M(1, 3 + i) = -d.y();
    M(2, 3 + i) = -cross(r, d);
    M(3 + i, 0) = -j.dh;
    M(3 + i, 1) = 1.0;
    M(3 + i, 2) = r.x() + j.dh * r.y();
    rhs(3 + i) = s.omega * s.omega * (r.y() - j.dh * r.x()) + j.d2h * k.dtip[i].x() * k.dtip[i].x();
  }
  const Eigen::Matrix<double, 5, 1> z = M.fullPivLu().solve(rhs);
  NewtonEuler out;
  if (with_condition) {
    Eigen::Matrix<double, 5, 5> S = M;
    for (int row = 0; row < 5; ++row) S.row(row) /= S.row(row).norm();
    // The 1-norm condition number ‖S‖₁·‖S⁻¹‖₁.
    const Eigen::Matrix<double, 5, 5> inverse = S.fullPivLu().inverse();
    out.cond =
        S.cwiseAbs().colwise().sum().maxCoeff() * inverse.cwiseAbs().colwise().sum().maxCoeff();
  }
  out.acc = Vec2(z(0), z(1));
  out.alpha = z(2);
  out.N = {z(3), z(4)};
  out.qdd = (out.acc + out.alpha * perp(k.r[0]) - s.omega * s.omega * k.r[0]).x();
  return out;
}

// The maximal state of the robot at (q, β) moving with q̇ = v: β̇ from φ̇_B = 0 with tip A's
// velocity v·(1, h′(q)) (φ̇_A = 0): β̇·(w_x + h′_B·w_y) = v·(h′_B − h′_A).
struct RefVelocity {
  double omega;  // β̇ per unit q̇: β′
  Vec2 dcom;     // G′
  Vec2 dtip_B;   // p_B′
};
RefVelocity ref_velocity(const RefPose& p) {
  RefVelocity v;
  v.omega = (p.jB.dh - p.jA.dh) / p.F_beta;
  const Vec2 dA(1.0, p.jA.dh);
  v.dcom = dA + v.omega * perp(p.g);
  v.dtip_B = dA + v.omega * perp(p.w);
  return v;
}
BodyState body_state(const RefPose& p, double v) {
  const RefVelocity d = ref_velocity(p);
  return {p.com, d.dcom * v, p.pitch, d.omega * v};
}
// M(q) = m·|G′|² + I_G·β′²: ½·M·v² is the kinetic energy of the body moving with q̇ = v.
double ref_generalized_mass(const RefBody& b, const RefPose& p) {
  const RefVelocity d = ref_velocity(p);
  return b.mass * d.dcom.squaredNorm() + b.inertia * d.omega * d.omega;
}
double ref_energy(const RefBody& b, const RefPose& p, double v) {
  return 0.5 * ref_generalized_mass(b, p) * v * v + b.mass * b.gravity * p.com.y();
}
// β″ and G″ from φ̈_B = 0 at q̇ = 1, q̈ = 0: tip A accelerates by (0, h″_A), tip B by
// (0, h″_A) + β″·perp(w) − β′²·w, and φ̈_B = P̈_y − h′_B·P̈_x − h″_B·x_B′² = 0 is linear in β″
// with coefficient perp(w)_y − h′_B·perp(w)_x = ∂F/∂β.
struct RefSecond {
  double d2pitch;
  Vec2 d2com;
};
RefSecond ref_second(const RefPose& p) {
  const RefVelocity d = ref_velocity(p);
  const Vec2 ddA(0.0, p.jA.d2h);
  const Vec2 rest = ddA - d.omega * d.omega * p.w;
  const double xB1 = d.dtip_B.x();
  const double b2 = -(rest.y() - p.jB.dh * rest.x() - p.jB.d2h * xB1 * xB1) / p.F_beta;
  return {b2, ddA + b2 * perp(p.g) - d.omega * d.omega * p.g};
}

// ---------------------------------------------------------------------------------------------
// Statics at rest, written here: F_A = F_A⁰ + λ·u, F_B = F_B⁰ − λ·u with the lever-rule
// particular solution; each cone condition N ≥ 0, |f| ≤ μ·N is c + k·λ ≥ 0, so the feasible λ
// form an interval.

struct RefStatics {
  bool feasible = false;
  double lo = -kInf, hi = kInf;  // the λ interval
  std::array<Vec2, 2> F0, u2;    // F_i(λ) = F0[i] + λ·u2[i]
};
RefStatics ref_statics(const RefBody& b, const std::array<Vec2, 2>& tip, const Vec2& com,
                       const std::array<RefJet, 2>& jet, std::array<double, 2> mu) {
  RefStatics s;
  const double mg = b.mass * b.gravity, dx = tip[1].x() - tip[0].x();
  const Vec2 u = (tip[1] - tip[0]).normalized();
  s.F0 = {Vec2(0.0, mg * (tip[1].x() - com.x()) / dx), Vec2(0.0, mg * (com.x() - tip[0].x()) / dx)};
  s.u2 = {u, -u};
  for (int i = 0; i < 2; ++i) {
    const Vec2 n = RefTerrain::normal(jet[i]), t = RefTerrain::tangent(jet[i]);
    for (const Vec2& row : {n, Vec2(mu[i] * n - t), Vec2(mu[i] * n + t)}) {
      const double c = row.dot(s.F0[i]), k = row.dot(s.u2[i]);
      if (k > 0)
        s.lo = std::max(s.lo, -c / k);
      else if (k < 0)
        s.hi = std::min(s.hi, -c / k);
      else if (c < 0)
        s.lo = kInf;
    }
  }
  s.feasible = s.lo <= s.hi;
  return s;
}
// μ* (one coefficient for both feet) by bisection on feasibility, and the force pair at μ*.
struct RefMuStar {
  double mu;
  std::array<Vec2, 2> F;
};
RefMuStar ref_mu_star(const RefBody& b, const std::array<Vec2, 2>& tip, const Vec2& com,
                      const std::array<RefJet, 2>& jet) {
  double lo = 0, hi = 10;
  for (int it = 0; it < 200 && hi - lo > 1e-15; ++it) {
    const double mid = 0.5 * (lo + hi);
    (ref_statics(b, tip, com, jet, {mid, mid}).feasible ? hi : lo) = mid;
  }
  const RefStatics s = ref_statics(b, tip, com, jet, {hi, hi});
  const double lambda = 0.5 * (s.lo + s.hi);
  return {hi, {s.F0[0] + lambda * s.u2[0], s.F0[1] + lambda * s.u2[1]}};
}

// ---------------------------------------------------------------------------------------------
// An independent simulation: the Newton–Euler system above integrated in maximal coordinates
// (G, β, Ġ, β̇) by classical RK4 at a fixed step, events found by bisection on a single RK4 step
// from the last accepted state. Maximal coordinates stay regular where q = x_A does not (at the
// end of B's branch, where β′ → ∞), so the event functions cross zero transversally there.

using State6 = Eigen::Matrix<double, 6, 1>;
State6 pack(const BodyState& s) {
  State6 y;
  y << s.com.x(), s.com.y(), s.pitch, s.dcom.x(), s.dcom.y(), s.omega;
  return y;
}
BodyState unpack(const State6& y) { return {Vec2(y(0), y(1)), Vec2(y(3), y(4)), y(2), y(5)}; }

enum RefEvent { kRefStop = 0, kRefLiftA, kRefLiftB, kRefJump, kRefEventCount, kRefNone = -1 };

struct RefSim {
  const RefBody& body;
  const RefTerrain& terrain;
  std::array<int, 2> slip{};

  State6 rate(const State6& y) const {
    const BodyState s = unpack(y);
    const NewtonEuler ne = newton_euler(body, terrain, s, slip);
    State6 d;
    d << s.dcom.x(), s.dcom.y(), s.omega, ne.acc.x(), ne.acc.y(), ne.alpha;
    return d;
  }
  State6 rk4(const State6& y, double dt) const {
    const State6 k1 = rate(y), k2 = rate(y + 0.5 * dt * k1), k3 = rate(y + 0.5 * dt * k2),
                 k4 = rate(y + dt * k3);
    return y + dt / 6 * (k1 + 2 * k2 + 2 * k3 + k4);
  }
  // The event functions: q̇ (tip A's x velocity), N_A, N_B, ∂F/∂β.
  std::array<double, kRefEventCount> events(const State6& y) const {
    const BodyState s = unpack(y);
    const TipKinematics k = tip_kinematics(body, terrain, s);
    const NewtonEuler ne = newton_euler(body, terrain, s, slip);
    const Vec2 w = k.tip[1] - k.tip[0];
    return {k.dtip[0].x(), ne.N[0], ne.N[1], w.x() + k.jet[1].dh * w.y()};
  }

  struct Hit {
    RefEvent kind = kRefNone;
    double t = 0;
    State6 y;
  };
  // From (t0, y0) until t_end or the first sign change of an event function.
  Hit run(double t0, const State6& y0, double t_end, double dt) const {
    State6 y = y0;
    double t = t0;
    auto g0 = events(y);
    // An event function that starts at zero (q̇ at a restart) is judged from the first step.
    bool first = true;
    while (t < t_end) {
      const double h = std::min(dt, t_end - t);
      const State6 y1 = rk4(y, h);
      const auto g1 = events(y1);
      if (first) {
        for (int e = 0; e < kRefEventCount; ++e)
          if (g0[e] == 0) g0[e] = g1[e];
        first = false;
      }
      // Bisect every function that changed sign in the step; the earliest root is the event.
      std::array<double, kRefEventCount> root;
      root.fill(kInf);
      int first_root = kRefNone;
      for (int e = 0; e < kRefEventCount; ++e) {
        if ((g0[e] > 0) == (g1[e] > 0)) continue;
        double lo = 0, hi = h;
        while (hi - lo > 1e-14) {
          const double mid = 0.5 * (lo + hi);
          (((events(rk4(y, mid))[e] > 0) == (g0[e] > 0)) ? lo : hi) = mid;
        }
        root[e] = hi;
        if (first_root == kRefNone || hi < root[first_root]) first_root = e;
      }
      // At the end of B's branch q̇ vanishes with ∂F/∂β (F_q·q̇ + F_β·β̇ = 0): a jump, not a stop.
      if (first_root == kRefStop && root[kRefJump] - root[kRefStop] < 1e-9) first_root = kRefJump;
      if (first_root != kRefNone)
        return {static_cast<RefEvent>(first_root), t + root[first_root], rk4(y, root[first_root])};
      y = y1;
      t += h;
      g0 = g1;
    }
    return {kRefNone, t, y};
  }
};

// The reference's account of a motion, in the library's event words.
struct RefRecord {
  std::vector<std::pair<EventKind, double>> events;
  std::vector<State6> stops;  // the state at each stop
  State6 final;               // the state at the end (at the last event)
};
// The slip signs for starting to slide in direction dir (±1) from rest: tip A moves along
// (1, h′_A)·dir, tip B along p_B′·dir.
std::array<int, 2> slip_from_rest(const RefPose& p, int dir) {
  const RefVelocity d = ref_velocity(p);
  const double uB = RefTerrain::tangent(p.jB).dot(d.dtip_B);
  return {dir, uB > 0 ? dir : -dir};
}
// The pose (positions) of a maximal state, as (q, β).
RefPose pose_of(const RefBody& b, const RefTerrain& h, const State6& y) {
  const BodyState s = unpack(y);
  const TipKinematics k = tip_kinematics(b, h, s);
  return ref_pose(b, h, k.tip[0].x(), s.pitch);
}
// Stick or slide at rest (docs/model.md §5): stays when statics with μ_s finds equilibrium, else
// slides in the direction whose sliding solution is consistent (q̈ in that direction). 0: sticks.
int rest_decision(const RefBody& b, const RefTerrain& h, const RefPose& p) {
  if (ref_statics(b, {p.p_A, p.p_B}, p.com, {p.jA, p.jB}, b.mu_s).feasible) return 0;
  int dir = 0, consistent = 0;
  for (int d : {1, -1}) {
    const NewtonEuler ne = newton_euler(b, h, body_state(p, 0.0), slip_from_rest(p, d));
    if (ne.qdd * d > 0) dir = d, ++consistent;
  }
  EXPECT_EQ(consistent, 1) << "the reference finds no unique sliding direction at q = " << p.q;
  return dir;
}
RefRecord ref_simulate(const RefBody& b, const RefTerrain& h, const RefPose& start, double v0,
                       double t_end, double dt) {
  RefRecord rec;
  State6 y = pack(body_state(start, v0));
  double t = 0;
  int dir = v0 > 0 ? 1 : (v0 < 0 ? -1 : 0);
  std::array<int, 2> slip{};
  if (dir == 0) {
    dir = rest_decision(b, h, start);
    if (dir == 0) {
      rec.events = {{EventKind::stick, 0.0}, {EventKind::end_time, t_end}};
      rec.final = y;
      return rec;
    }
    rec.events.push_back({EventKind::slide, 0.0});
    slip = slip_from_rest(start, dir);
  } else {
    slip = ref_slip(tip_kinematics(b, h, unpack(y)));
  }
  for (;;) {
    const RefSim sim{b, h, slip};
    const RefSim::Hit hit = sim.run(t, y, t_end, dt);
    t = hit.t;
    y = hit.y;
    switch (hit.kind) {
      case kRefNone:
        rec.events.push_back({EventKind::end_time, t});
        rec.final = y;
        return rec;
      case kRefLiftA:
      case kRefLiftB:
        rec.events.push_back({EventKind::lift_off, t});
        rec.final = y;
        return rec;
      case kRefJump:
        rec.events.push_back({EventKind::jump, t});
        rec.final = y;
        return rec;
      default:
        break;
    }
    rec.events.push_back({EventKind::stop, t});
    y.tail<3>().setZero();  // at rest: the one degree of freedom has q̇ = 0
    rec.stops.push_back(y);
    const RefPose p = pose_of(b, h, y);
    dir = rest_decision(b, h, p);
    if (dir == 0) {
      rec.events.push_back({EventKind::stick, t});
      rec.events.push_back({EventKind::end_time, t_end});
      rec.final = y;
      return rec;
    }
    rec.events.push_back({EventKind::slide, t});
    slip = slip_from_rest(p, dir);
  }
}

// ---------------------------------------------------------------------------------------------
// Scenarios and reading simulations.

ModelSpec make_spec(TerrainSpec terrain, double spine, std::array<double, 2> legs, double mass,
                    double inertia, Vec2 com, std::array<double, 2> mu_k,
                    std::array<double, 2> mu_s) {
  ModelSpec s;
  s.terrain = std::move(terrain);
  s.robot.spine_length = spine;
  s.robot.leg_lengths = legs;
  s.robot.mass = mass;
  s.robot.inertia = inertia;
  s.robot.com_offset = {com.x(), com.y()};
  s.robot.mu_kinetic = {mu_k[0], mu_k[1]};
  s.robot.mu_static = mu_s;
  s.gravity = 9.81;
  return s;
}

std::string describe(const Simulation& sim) {
  std::ostringstream os;
  os << "status " << to_string(sim.status) << " (" << sim.message << "), events:";
  os.precision(12);
  for (const SimulationEvent& e : sim.events) os << " " << to_string(e.kind) << "@" << e.t;
  return os.str();
}
std::string describe(const RefRecord& rec) {
  std::ostringstream os;
  os << "reference events:";
  os.precision(12);
  for (const auto& [kind, t] : rec.events) os << " " << to_string(kind) << "@" << t;
  return os.str();
}

// The library's events in the reference's words. Two reports carry no information the reference
// gives: a stop at t = 0 when the robot starts at rest, and a stop at the instant of a jump (at
// the end of B's branch q̇ vanishes with ∂F/∂β, see RefSim::run).
std::vector<std::pair<EventKind, double>> comparable_events(const Simulation& sim) {
  std::vector<std::pair<EventKind, double>> out;
  for (std::size_t i = 0; i < sim.events.size(); ++i) {
    const SimulationEvent& e = sim.events[i];
    if (e.kind == EventKind::stop && e.t == 0.0) continue;
    if (e.kind == EventKind::stop && i + 1 < sim.events.size() &&
        sim.events[i + 1].kind == EventKind::jump &&
        std::abs(sim.events[i + 1].t - e.t) <= kEventTimeTol)
      continue;
    out.emplace_back(e.kind, e.t);
  }
  return out;
}

// Records a number in the test's XML/JSON output (how close a comparison came).
void record(const std::string& key, double value) {
  std::ostringstream os;
  os.precision(3);
  os << value;
  ::testing::Test::RecordProperty(key, os.str());
}

// Runs the reference at kReferenceStep and half of it, checks that the two agree (the stated
// accuracy of the independent method) and returns the finer run.
RefRecord reference_run(const RefBody& b, const RefTerrain& h, const RefPose& start, double v0,
                        double t_end) {
  const RefRecord coarse = ref_simulate(b, h, start, v0, t_end, kReferenceStep);
  const RefRecord fine = ref_simulate(b, h, start, v0, t_end, kReferenceStep / 2);
  EXPECT_EQ(coarse.events.size(), fine.events.size()) << describe(coarse) << "\n" << describe(fine);
  double worst = 0;
  for (std::size_t i = 0; i < std::min(coarse.events.size(), fine.events.size()); ++i) {
    EXPECT_EQ(coarse.events[i].first, fine.events[i].first) << i;
    EXPECT_NEAR(coarse.events[i].second, fine.events[i].second, kReferenceSelfTol) << i;
    worst = std::max(worst, std::abs(coarse.events[i].second - fine.events[i].second));
  }
  record("reference_self_difference_s", worst);
  EXPECT_NEAR(pose_of(b, h, coarse.final).q, pose_of(b, h, fine.final).q, kReferenceSelfTol);
  return fine;
}

// The library's events must be the reference's, kind by kind, at the same times.
void expect_same_events(const Simulation& sim, const RefRecord& ref) {
  const auto lib = comparable_events(sim);
  ASSERT_EQ(lib.size(), ref.events.size()) << describe(sim) << "\n" << describe(ref);
  double worst = 0;
  for (std::size_t i = 0; i < lib.size(); ++i) {
    EXPECT_EQ(lib[i].first, ref.events[i].first) << "event " << i << "\n"
                                                 << describe(sim) << "\n"
                                                 << describe(ref);
    EXPECT_NEAR(lib[i].second, ref.events[i].second, kEventTimeTol)
        << "event " << i << " " << to_string(lib[i].first);
    worst = std::max(worst, std::abs(lib[i].second - ref.events[i].second));
  }
  record("event_time_error_s", worst);
}

// The reference pose at the library's rest pose for q0 (B's tip the second contact).
RefPose start_pose(const Model& model, const RefBody& b, const RefTerrain& h, double q0) {
  Workspace ws;
  const Pose pose = rest_pose(model, ws, q0);
  EXPECT_EQ(pose.status, PoseStatus::ok) << "q0 = " << q0;
  EXPECT_EQ(pose.contacts[1].feature, Feature::B_tip) << "q0 = " << q0;
  EXPECT_FALSE(pose.body_contact) << "q0 = " << q0;
  const auto p = ref_solve(b, h, q0, pose.pitch);
  EXPECT_TRUE(p.has_value()) << "q0 = " << q0;
  if (!p) return ref_pose(b, h, q0, pose.pitch);
  EXPECT_NEAR(p->pitch, pose.pitch, kAngleTol)
      << "the rest pose is not on B's branch at q0 = " << q0;
  return *p;
}

// ---------------------------------------------------------------------------------------------
// The reference terrain: the zig-zag's Fourier coefficients against quadrature.

TEST(DynamicsReference, FourierCoefficientsMatchQuadratureOfTheZigzag) {
  using boost::math::quadrature::gauss_kronrod;
  for (const ZigzagFourierSpec& f :
       {ZigzagFourierSpec{deg(10), 0.15, 0.10, 6}, ZigzagFourierSpec{deg(30), 0.10, 0.0, 9},
        ZigzagFourierSpec{deg(25), 0.05, 0.20, 12}}) {
    const RefFourier s = ref_fourier(f);
    const double r = f.half_base, T = 2 * r + f.gap, t = std::tan(f.angle);
    // The zig-zag on one period; the gap [2r, T] is at height 0 and adds nothing.
    const auto zig = [&](double x) { return x <= r ? t * x : t * (2 * r - x); };
    for (int n = 0; n <= f.harmonics; ++n) {
      const double k = s.omega * n;
      double ic = 0, is = 0;
      for (const auto& [lo, hi] : {std::pair{0.0, r}, std::pair{r, 2 * r}}) {
        ic += gauss_kronrod<double, 61>::integrate(
            [&](double x) { return zig(x) * std::cos(k * x); }, lo, hi);
        is += gauss_kronrod<double, 61>::integrate(
            [&](double x) { return zig(x) * std::sin(k * x); }, lo, hi);
      }
      EXPECT_NEAR(s.a[n], (n == 0 ? 1.0 : 2.0) / T * ic, 1e-14 * r * t) << "n = " << n;
      EXPECT_NEAR(s.b[n], 2.0 / T * is, 1e-14 * r * t) << "n = " << n;
    }
  }
}

// ---------------------------------------------------------------------------------------------
// 1. Sliding down slope(θ), facing uphill, equal legs L, G = (c, d) in the body frame.
//
// The spine is parallel to the slope (β = θ) and the body translates (β′ = β″ = 0). Downhill is
// −t; each tip slides along −t and feels friction +μ_k·N_i·t. Along t and n:
//   m·a = μ_k·(N_A + N_B) − m·g·sin θ,   0 = N_A + N_B − m·g·cos θ
//   ⇒ a = −g·(sin θ − μ_k·cos θ), and q = x_A moves cos θ per metre of slope: q̈ = a·cos θ.
// Moments about G (no rotation), with e = L + d the height of G above the feet's line; in (t, n)
// the tips are at (−Ls/2 − c, −e) and (Ls/2 − c, −e) from G and the forces are (μ_k·N_i, N_i):
//   N_A·(−Ls/2 − c + μ_k·e) + N_B·(Ls/2 − c + μ_k·e) = 0
//   ⇒ N_B = m·g·cos θ·(Ls/2 + c − μ_k·e)/Ls,   N_A = m·g·cos θ·(Ls/2 − c + μ_k·e)/Ls.
// For c = 0 that is docs/model.md §7's N_B = (m·g·cos θ/2)·(1 − 2·μ_k·e/Ls). I_G appears nowhere.

struct SlopeSliding {
  double qdd;
  std::array<double, 2> N;
};
SlopeSliding slope_sliding(double theta, double mu, double g, double m, double Ls, double e,
                           double c) {
  const double N = m * g * std::cos(theta);
  return {-g * (std::sin(theta) - mu * std::cos(theta)) * std::cos(theta),
          {N * (Ls / 2 - c + mu * e) / Ls, N * (Ls / 2 + c - mu * e) / Ls}};
}

void expect_relative(double got, double want, double scale, double tol, const std::string& what) {
  EXPECT_NEAR(got, want, tol * std::max(std::abs(want), scale)) << what;
}

TEST(SlopeSliding, AccelerationAndNormalForcesMatchTheClosedFormForAnyInertia) {
  const double Ls = 0.3, m = 1.7, g = 9.81, q = 0.3;
  struct Geometry {
    double L, d, c;
  };
  int cases = 0;
  for (const double theta : {deg(10), deg(20), deg(30)})
    for (const double mu : {0.0, 0.1, 0.3}) {
      if (mu >= std::tan(theta)) continue;
      for (const Geometry& geo :
           {Geometry{0.10, 0.0, 0.0}, Geometry{0.12, 0.03, 0.02}, Geometry{0.20, -0.05, -0.03}})
        for (const double inertia : {0.0, 1e-3, m * Ls * Ls / 12, 0.05}) {
          const ModelSpec spec = make_spec(SlopeSpec{theta}, Ls, {geo.L, geo.L}, m, inertia,
                                           {geo.c, geo.d}, {mu, mu}, {mu + 0.1, mu + 0.1});
          const Model model = compile(spec);
          const SlopeSliding want = slope_sliding(theta, mu, g, m, Ls, geo.L + geo.d, geo.c);
          std::ostringstream what;
          what << "θ = " << theta << ", μ_k = " << mu << ", L = " << geo.L << ", d = " << geo.d
               << ", c = " << geo.c << ", I_G = " << inertia;
          SCOPED_TRACE(what.str());
          ASSERT_GT(want.N[1], 0.0);  // the cases keep both feet pressing

          Workspace ws;
          const Pose pose = rest_pose(model, ws, q);
          EXPECT_NEAR(pose.pitch, theta,
                      kAngleTol);  // equal legs: the spine is parallel to the slope
          const auto k = branch_kinematics(model, q, theta);
          ASSERT_TRUE(k.has_value());
          EXPECT_NEAR(k->pitch, theta, kAngleTol);
          EXPECT_NEAR(k->dpitch, 0.0, kAngleTol);
          const RefBody b = ref_body(spec);
          const RefTerrain h(spec.terrain);
          for (const double v : {-0.4, -2.0}) {
            const std::array<int, 2> slip = slip_signs(*k, v);
            EXPECT_EQ(slip, (std::array<int, 2>{-1, -1})) << "both tips slide downhill, along −t";
            const Sliding s = sliding_dynamics(model, *k, v, {-1, -1});
            EXPECT_TRUE(s.solvable);
            expect_relative(s.qdd, want.qdd, g, kDynamicsTol, "q̈");
            expect_relative(s.normal[0], want.N[0], m * g, kDynamicsTol, "N_A");
            expect_relative(s.normal[1], want.N[1], m * g, kDynamicsTol, "N_B");
            // The reference model must reproduce the same closed form.
            const NewtonEuler ne =
                newton_euler(b, h, body_state(ref_pose(b, h, q, theta), v), {-1, -1});
            expect_relative(ne.qdd, want.qdd, g, kDynamicsTol, "reference q̈");
            expect_relative(ne.N[0], want.N[0], m * g, kDynamicsTol, "reference N_A");
            expect_relative(ne.N[1], want.N[1], m * g, kDynamicsTol, "reference N_B");
            expect_relative(ne.alpha, 0.0, g, kDynamicsTol, "reference β̈");
          }
          ++cases;
        }
    }
  EXPECT_GE(cases, 60);
}

// q(t) = q0 + v0·t + ½·q̈·t² while the robot keeps sliding down (v stays negative); the sampled
// normal forces are the constant closed-form ones, and the energy is ½·M·v² + m·g·y_G with
// M = m/cos²θ (G moves (1, tan θ) per unit q, β′ = 0) and y_G = q·tan θ + (Ls/2 + c)·sin θ + e·cos
// θ.
TEST(SlopeSliding, SimulationFollowsTheConstantAcceleration) {
  const double theta = deg(20), mu = 0.2, Ls = 0.3, L = 0.1, d = 0.02, m = 1.3, g = 9.81;
  const double q0 = 0.5, v0 = -0.3, t_end = 1.0;
  for (const double inertia : {0.0, m * Ls * Ls / 12}) {
    SCOPED_TRACE("I_G = " + std::to_string(inertia));
    const ModelSpec spec =
        make_spec(SlopeSpec{theta}, Ls, {L, L}, m, inertia, {0.0, d}, {mu, mu}, {0.25, 0.25});
    const Model model = compile(spec);
    const SlopeSliding want = slope_sliding(theta, mu, g, m, Ls, L + d, 0.0);
    ASSERT_LT(v0 + want.qdd * t_end, 0.0);
    const Simulation sim = simulate(model, q0, v0, t_end, 0.1);
    EXPECT_EQ(sim.status, SimulationStatus::completed) << describe(sim);
    ASSERT_EQ(sim.events.size(), 1u) << describe(sim);
    EXPECT_EQ(sim.events[0].kind, EventKind::end_time);
    EXPECT_NEAR(sim.events[0].t, t_end, kEventExactTol);
    ASSERT_GE(sim.samples.size(), 11u);
    for (const SimulationSample& s : sim.samples) {
      const double q = q0 + v0 * s.t + 0.5 * want.qdd * s.t * s.t, v = v0 + want.qdd * s.t;
      EXPECT_NEAR(s.q, q, kDynamicsTol * std::max(1.0, std::abs(q))) << "t = " << s.t;
      EXPECT_NEAR(s.v, v, kDynamicsTol * std::max(1.0, std::abs(v))) << "t = " << s.t;
      expect_relative(s.normal_forces[0], want.N[0], m * g, kDynamicsTol,
                      "N_A at t = " + std::to_string(s.t));
      expect_relative(s.normal_forces[1], want.N[1], m * g, kDynamicsTol,
                      "N_B at t = " + std::to_string(s.t));
      const double yG =
          s.q * std::tan(theta) + (Ls / 2) * std::sin(theta) + (L + d) * std::cos(theta);
      const double E = 0.5 * m / (std::cos(theta) * std::cos(theta)) * s.v * s.v + m * g * yG;
      EXPECT_NEAR(s.energy, E, kEnergyFieldTol * std::abs(E)) << "t = " << s.t;
      EXPECT_FALSE(s.stuck);
    }
  }
}

// With μ_k·e > Ls/2 the sliding solution has N_B < 0 from the start: foot B lifts at once, an
// event (docs/model.md §7), not a sliding motion. Here θ = 35°, μ_k = 0.5 < tan θ = 0.70, e = 0.35,
// μ_k·e = 0.175 > Ls/2 = 0.15. At rest there is no equilibrium either: x_G − x_A =
// (Ls/2)·cos θ − e·sin θ < 0 puts G behind foot A, so no friction holds the robot; sliding
// downhill is the one direction whose q̈ agrees with it, and that motion has N_B < 0 at once, so
// from rest too foot B lifts at t = 0: the same answer as when already sliding. The sliding
// system is regular (no Painlevé case): it just asks foot B to pull.
ModelSpec lifting_slope() {
  const double Ls = 0.3, m = 1.0;
  return make_spec(SlopeSpec{deg(35)}, Ls, {0.35, 0.35}, m, m * Ls * Ls / 12, {0.0, 0.0},
                   {0.5, 0.5}, {0.6, 0.6});
}

void expect_lift_off_at_start(const Simulation& sim) {
  EXPECT_EQ(sim.status, SimulationStatus::lift_off) << describe(sim);
  ASSERT_FALSE(sim.events.empty());
  EXPECT_EQ(sim.events.back().kind, EventKind::lift_off) << describe(sim);
  EXPECT_NEAR(sim.events.back().t, 0.0, kEventExactTol) << describe(sim);
  for (const SimulationEvent& e : sim.events) {
    EXPECT_NE(e.kind, EventKind::stick) << describe(sim);
    EXPECT_NE(e.kind, EventKind::painleve) << describe(sim);
  }
}

TEST(SlopeSliding, FootBLiftsAtOnceWhenTheFrictionMomentExceedsHalfTheSpine) {
  const ModelSpec spec = lifting_slope();
  const double theta = deg(35), mu = 0.5, Ls = 0.3, L = 0.35, m = 1.0, g = 9.81, q0 = 0.2;
  const Model model = compile(spec);
  const SlopeSliding want = slope_sliding(theta, mu, g, m, Ls, L, 0.0);
  ASSERT_LT(want.N[1], 0.0);

  // The sliding system still has its solution: the closed form, with N_B < 0.
  const auto k = branch_kinematics(model, q0, theta);
  ASSERT_TRUE(k.has_value());
  const Sliding s = sliding_dynamics(model, *k, -0.2, {-1, -1});
  EXPECT_TRUE(s.solvable);
  expect_relative(s.qdd, want.qdd, g, kDynamicsTol, "q̈");
  expect_relative(s.normal[0], want.N[0], m * g, kDynamicsTol, "N_A");
  expect_relative(s.normal[1], want.N[1], m * g, kDynamicsTol, "N_B");

  expect_lift_off_at_start(simulate(model, q0, -0.2, 1.0, 0.1));
}

TEST(SlopeRest, FootBLiftsAtOnceFromRestWhenTheOnlyConsistentSlideNeedsItToPull) {
  const ModelSpec spec = lifting_slope();
  const double theta = deg(35), Ls = 0.3, L = 0.35, q0 = 0.2;
  ASSERT_LT((Ls / 2) * std::cos(theta) - L * std::sin(theta), 0.0);  // G behind foot A
  const Model model = compile(spec);
  const auto k = branch_kinematics(model, q0, theta);
  ASSERT_TRUE(k.has_value());
  // Downhill q̈ < 0 agrees with the direction; uphill (friction now pointing down the slope)
  // q̈ = −g·(sin θ + μ_k·cos θ)·cos θ < 0 does not.
  EXPECT_LT(sliding_dynamics(model, *k, 0.0, {-1, -1}).qdd, 0.0);
  EXPECT_LT(sliding_dynamics(model, *k, 0.0, {1, 1}).qdd, 0.0);
  expect_lift_off_at_start(simulate(model, q0, 0.0, 1.0, 0.1));
}

// ---------------------------------------------------------------------------------------------
// 2. At rest on slope(θ): the static test with μ_s.
//
// Both tips on one line: equilibrium needs both forces within atan μ_s of the normal while their
// sum is vertical, so μ* = tan θ (docs/model.md §7) and the μ* solution is the vertical one:
// N_i = R_i·cos θ with the lever rule R_A = m·g·(x_B − x_G)/(x_B − x_A). With equal legs L,
// G = (0, d), e = L + d: x_B − x_A = Ls·cos θ, x_G − x_A = (Ls/2)·cos θ − e·sin θ, so
// N_A = m·g·(cos θ/2 + (e/Ls)·sin θ), N_B = m·g·(cos θ/2 − (e/Ls)·sin θ).

TEST(SlopeRest, SticksWhenStaticFrictionHolds) {
  const double theta = deg(20), Ls = 0.3, L = 0.1, d = 0.02, e = L + d, m = 1.2, g = 9.81, q0 = 0.5,
               t_end = 2.0;
  const ModelSpec spec = make_spec(SlopeSpec{theta}, Ls, {L, L}, m, m * Ls * Ls / 12, {0.0, d},
                                   {0.3, 0.3}, {0.4, 0.4});
  ASSERT_GE(spec.robot.mu_static[0], std::tan(theta));
  const Model model = compile(spec);
  const Simulation sim = simulate(model, q0, 0.0, t_end, 0.25);
  EXPECT_EQ(sim.status, SimulationStatus::completed) << describe(sim);
  const auto events = comparable_events(sim);
  ASSERT_EQ(events.size(), 2u) << describe(sim);
  EXPECT_EQ(events[0].first, EventKind::stick);
  EXPECT_EQ(events[0].second, 0.0);
  EXPECT_EQ(events[1].first, EventKind::end_time);
  EXPECT_NEAR(events[1].second, t_end, kEventExactTol);
  ASSERT_GE(sim.samples.size(), 9u);
  EXPECT_NEAR(sim.samples.back().t, t_end, kEventExactTol);
  const double NA = m * g * (std::cos(theta) / 2 + (e / Ls) * std::sin(theta));
  const double NB = m * g * (std::cos(theta) / 2 - (e / Ls) * std::sin(theta));
  const double yG = q0 * std::tan(theta) + (Ls / 2) * std::sin(theta) + e * std::cos(theta);
  for (const SimulationSample& s : sim.samples) {
    EXPECT_TRUE(s.stuck) << "t = " << s.t;
    EXPECT_NEAR(s.q, q0, kGeometryTol) << "t = " << s.t;
    EXPECT_EQ(s.v, 0.0) << "t = " << s.t;
    expect_relative(s.normal_forces[0], NA, m * g, kDynamicsTol, "N_A (μ* solution)");
    expect_relative(s.normal_forces[1], NB, m * g, kDynamicsTol, "N_B (μ* solution)");
    EXPECT_NEAR(s.energy, m * g * yG, kEnergyFieldTol * m * g * yG);
  }
}

// μ_s < tan θ: no equilibrium, the robot starts down the slope (−x facing uphill) and from then
// on follows q0 + ½·q̈·t² with q̈ of test 1 at μ_k.
TEST(SlopeRest, SlidesDownhillWhenStaticFrictionFails) {
  const double theta = deg(20), Ls = 0.3, L = 0.1, d = 0.02, m = 1.2, g = 9.81, q0 = 0.5,
               t_end = 1.0;
  const double mu_k = 0.2;
  const ModelSpec spec = make_spec(SlopeSpec{theta}, Ls, {L, L}, m, m * Ls * Ls / 12, {0.0, d},
                                   {mu_k, mu_k}, {0.3, 0.3});
  ASSERT_LT(spec.robot.mu_static[0], std::tan(theta));
  const Model model = compile(spec);
  const SlopeSliding want = slope_sliding(theta, mu_k, g, m, Ls, L + d, 0.0);
  const Simulation sim = simulate(model, q0, 0.0, t_end, 0.1);
  EXPECT_EQ(sim.status, SimulationStatus::completed) << describe(sim);
  const auto events = comparable_events(sim);
  ASSERT_EQ(events.size(), 2u) << describe(sim);
  EXPECT_EQ(events[0].first, EventKind::slide);
  EXPECT_EQ(events[0].second, 0.0);
  EXPECT_EQ(events[1].first, EventKind::end_time);
  double previous = q0, previous_t = 0.0;
  for (const SimulationSample& s : sim.samples) {
    if (s.t == previous_t) continue;  // t = 0, or an event sample repeating a grid time
    previous_t = s.t;
    EXPECT_FALSE(s.stuck) << "t = " << s.t;
    EXPECT_LT(s.q, previous) << "t = " << s.t;
    EXPECT_LT(s.v, 0.0) << "t = " << s.t;
    previous = s.q;
    const double q = q0 + 0.5 * want.qdd * s.t * s.t;
    EXPECT_NEAR(s.q, q, kDynamicsTol * std::max(1.0, std::abs(q))) << "t = " << s.t;
    EXPECT_NEAR(s.v, want.qdd * s.t, kDynamicsTol) << "t = " << s.t;
  }
}

// ---------------------------------------------------------------------------------------------
// Samples (test 6, and used by the motion tests): the times are the multiples of sample_every up
// to the last event plus every event time; each sample's energy is ½·M·v² + m·g·y_G with M and
// y_G computed here at the sample's q (the pitch by Newton on F = 0 from the previous sample's);
// each sample's normal forces are the reference's: Newton–Euler while moving, the μ* solution of
// the statics written here while stuck. Returns the reference energies, one per sample.

std::vector<double> check_samples(const ModelSpec& spec, const Simulation& sim,
                                  const RefPose& start, double v0, double sample_every) {
  const RefBody b = ref_body(spec);
  const RefTerrain h(spec.terrain);
  const double mg = b.mass * b.gravity,
               scale = std::hypot(spec.robot.spine_length,
                                  spec.robot.leg_lengths[1] - spec.robot.leg_lengths[0]);
  std::vector<double> energies;
  EXPECT_FALSE(sim.samples.empty());
  EXPECT_FALSE(sim.events.empty());
  if (sim.samples.empty() || sim.events.empty()) return energies;
  EXPECT_EQ(sim.samples.front().t, 0.0);
  EXPECT_EQ(sim.samples.front().q, start.q);
  EXPECT_EQ(sim.samples.front().v, v0);
  const double t_last = sim.events.back().t;
  const auto has_time = [&](double t) {
    return std::any_of(sim.samples.begin(), sim.samples.end(), [&](const SimulationSample& s) {
      return std::abs(s.t - t) <= kEventExactTol;
    });
  };
  for (long k = 0; static_cast<double>(k) * sample_every <= t_last + kEventExactTol; ++k)
    EXPECT_TRUE(has_time(static_cast<double>(k) * sample_every))
        << "no sample at t = " << static_cast<double>(k) * sample_every;
  for (const SimulationEvent& e : sim.events)
    EXPECT_TRUE(has_time(e.t)) << "no sample at the " << to_string(e.kind) << " event, t = " << e.t;

  double pitch = start.pitch, previous_t = 0.0;
  int reported = 0;
  for (const SimulationSample& s : sim.samples) {
    EXPECT_GE(s.t, previous_t) << "samples out of order";
    EXPECT_LE(s.t, t_last + kEventExactTol);
    previous_t = s.t;
    const double grid = std::round(s.t / sample_every) * sample_every;
    const bool at_event = std::any_of(
        sim.events.begin(), sim.events.end(),
        [&](const SimulationEvent& e) { return std::abs(e.t - s.t) <= kEventExactTol; });
    EXPECT_TRUE(std::abs(s.t - grid) <= kEventExactTol || at_event)
        << "t = " << s.t << " is neither on the grid nor an event";

    const auto p = ref_solve(b, h, s.q, pitch);
    EXPECT_TRUE(p.has_value()) << "t = " << s.t;
    if (!p) break;
    pitch = p->pitch;
    const double E = ref_energy(b, *p, s.v);
    energies.push_back(E);
    EXPECT_NEAR(s.energy, E, kEnergyFieldTol * (std::abs(E) + mg * scale)) << "t = " << s.t;

    std::array<double, 2> N{};
    if (s.stuck) {
      EXPECT_EQ(s.v, 0.0) << "t = " << s.t;
      const RefMuStar ms = ref_mu_star(b, {p->p_A, p->p_B}, p->com, {p->jA, p->jB});
      N = {RefTerrain::normal(p->jA).dot(ms.F[0]), RefTerrain::normal(p->jB).dot(ms.F[1])};
    } else if (std::abs(s.v) > 1e-9) {
      const BodyState state = body_state(*p, s.v);
      N = newton_euler(b, h, state, ref_slip(tip_kinematics(b, h, state))).N;
    } else {
      continue;  // at a stop (v = 0, not stuck) the slip is that of the motion before or after it
    }
    for (int i = 0; i < 2; ++i)
      if (std::abs(s.normal_forces[i] - N[i]) > kDynamicsTol * std::max(std::abs(N[i]), mg) &&
          reported++ < 10)
        ADD_FAILURE() << "t = " << s.t << (s.stuck ? " (stuck)" : "") << ": N"
                      << "AB"[i] << " = " << s.normal_forces[i] << ", reference " << N[i];
  }
  return energies;
}

// ---------------------------------------------------------------------------------------------
// 3. Frictionless motion: T + V is constant (docs/model.md §7: to 1e-8 relative over 10 s), the
// motion is the reference's, and running time backwards from the end returns to the start.
//
// The scenarios were chosen with the reference: on the gentle sinusoid (the seed's §2.3,
// h = A·sin(2πx/T) + A/2, slopes below 0.13) and on the Fourier zig-zag (θ = 10°, 4 harmonics) the
// robot keeps moving forward for 10 s (q̇ stays above 0.27 m/s), both feet press (N above 3 N),
// B's branch stays far from its end (∂F/∂β ≈ 0.3 m) and the rest pose stays B's tip on this
// branch, so the only event is the end of the time.

struct Motion {
  ModelSpec spec;
  double q0, v0, t_end, sample_every;
};

ModelSpec frictionless(TerrainSpec terrain) {
  return make_spec(std::move(terrain), 0.3, {0.10, 0.12}, 1.0, 0.0075, {0.0, 0.0}, {0.0, 0.0},
                   {0.0, 0.0});
}

void expect_conservative_motion(const Motion& m, bool only_end_time) {
  const Model model = compile(m.spec);
  const RefBody b = ref_body(m.spec);
  const RefTerrain h(m.spec.terrain);
  const RefPose start = start_pose(model, b, h, m.q0);
  const Simulation sim = simulate(model, m.q0, m.v0, m.t_end, m.sample_every);
  EXPECT_EQ(sim.status, SimulationStatus::completed) << describe(sim);
  if (only_end_time) {
    ASSERT_EQ(sim.events.size(), 1u) << describe(sim);
    EXPECT_EQ(sim.events[0].kind, EventKind::end_time);
  }
  for (const SimulationEvent& e : sim.events)
    EXPECT_TRUE(e.kind == EventKind::end_time || e.kind == EventKind::stop ||
                e.kind == EventKind::slide)
        << describe(sim);
  ASSERT_FALSE(sim.samples.empty());
  EXPECT_NEAR(sim.samples.back().t, m.t_end, kEventExactTol);

  // Energy: the library's field and the energy recomputed here from (q, v).
  const std::vector<double> E = check_samples(m.spec, sim, start, m.v0, m.sample_every);
  const double E0 = ref_energy(b, start, m.v0);
  double drift = 0, drift_field = 0;
  for (double e : E) drift = std::max(drift, std::abs(e - E0) / std::abs(E0));
  for (const SimulationSample& s : sim.samples)
    drift_field = std::max(drift_field, std::abs(s.energy - E0) / std::abs(E0));
  EXPECT_LE(drift, kEnergyDriftTol) << "T + V recomputed from the samples' (q, v)";
  EXPECT_LE(drift_field, kEnergyDriftTol) << "the samples' energy field";

  // The motion is the reference's.
  const RefRecord ref = reference_run(b, h, start, m.v0, m.t_end);
  expect_same_events(sim, ref);
  const double q_end = sim.samples.back().q, travelled = std::abs(q_end - m.q0) + 1.0;
  EXPECT_NEAR(q_end, pose_of(b, h, ref.final).q, kTrajectoryTol * travelled);
  record("final_q_error_m", std::abs(q_end - pose_of(b, h, ref.final).q));
  record("energy_drift", drift);

  // Time reversal: from (q_end, −v_end) for the same time back to (q0, −v0).
  const double v_end = sim.samples.back().v;
  const Simulation back = simulate(model, q_end, -v_end, m.t_end, m.sample_every);
  EXPECT_EQ(back.status, SimulationStatus::completed) << describe(back);
  ASSERT_FALSE(back.samples.empty());
  EXPECT_NEAR(back.samples.back().t, m.t_end, kEventExactTol);
  EXPECT_NEAR(back.samples.back().q, m.q0, kTrajectoryTol * travelled) << describe(back);
  double v_max = 0;
  for (const SimulationSample& s : sim.samples) v_max = std::max(v_max, std::abs(s.v));
  EXPECT_NEAR(back.samples.back().v, -m.v0, kTrajectoryTol * v_max) << describe(back);
  record("reversal_q_error_m", std::abs(back.samples.back().q - m.q0));
  record("reversal_v_error_m_per_s", std::abs(back.samples.back().v + m.v0));
}

TEST(FrictionlessMotion, EnergyIsConservedOnTheSeedsSinusoid) {
  expect_conservative_motion(
      {frictionless(SinusoidSpec{0.01, 0.5, 0.0, 0.005}), 0.0, 0.4, 10.0, 0.05}, true);
}

TEST(FrictionlessMotion, EnergyIsConservedOnTheFourierZigzag) {
  expect_conservative_motion(
      {frictionless(ZigzagFourierSpec{deg(10), 0.15, 0.10, 4}), 0.0, 0.6, 10.0, 0.05}, true);
}

// A robot rocking in a valley of the sinusoid (A = 0.03, T = 0.4): it turns round every ~0.64 s,
// each turn a stop followed by a slide (μ_s = 0 holds nothing); the reference gives those times.
TEST(FrictionlessMotion, EnergyIsConservedThroughTurningPointsInAValley) {
  expect_conservative_motion(
      {frictionless(SinusoidSpec{0.03, 0.4, 0.0, 0.015}), 0.225, 0.2, 10.0, 0.05}, false);
}

// ---------------------------------------------------------------------------------------------
// 4. The one-coordinate system against Newton–Euler in maximal coordinates on random states.
//
// For each state: a random terrain (slope, sinusoid or Fourier zig-zag), robot (lengths, mass,
// I_G including 0, CoM offset, μ_k per foot), q, v and slip signs. The pitch is the rest pose's;
// everything else is computed here: the positions from the body frame, β′ from φ̇_B = 0, β″ and G″
// from φ̈_B = 0, and (q̈, N_A, N_B) from the 5×5 Newton–Euler system. The branch's positions and
// derivatives, M(q), the slip signs and the sliding solution must all agree.

TEST(SlidingDynamics, MatchesNewtonEulerInMaximalCoordinatesOnRandomStates) {
  std::mt19937_64 rng(0x5eed2);
  const auto U = [&](double lo, double hi) {
    return std::uniform_real_distribution<double>(lo, hi)(rng);
  };
  const auto I = [&](int lo, int hi) { return std::uniform_int_distribution<int>(lo, hi)(rng); };
  const int wanted = std::max(100, static_cast<int>(1000 * test_scale()));
  int compared = 0, no_branch_pose = 0, ill_conditioned = 0, near_branch_end = 0, opposite_slip = 0,
      reported = 0;
  const auto check = [&](const char* what, double got, double want, double scale,
                         const std::string& state) {
    if (std::abs(got - want) <= kDynamicsTol * std::max(std::abs(want), scale)) return;
    if (reported++ < 12)
      ADD_FAILURE() << what << ": got " << got << ", reference " << want << "\n" << state;
  };
  const auto check_vec = [&](const char* what, const Vec2& got, const Vec2& want, double tol,
                             const std::string& state) {
    if ((got - want).norm() <= tol) return;
    if (reported++ < 12)
      ADD_FAILURE() << what << ": got (" << got.x() << ", " << got.y() << "), reference ("
                    << want.x() << ", " << want.y() << ")\n"
                    << state;
  };
  Workspace ws;
  for (int attempt = 0; compared < wanted && attempt < 30 * wanted; ++attempt) {
    TerrainSpec terrain;
    std::ostringstream os;
    os.precision(17);
    switch (I(0, 3)) {
      case 0: {
        const SlopeSpec s{U(deg(-30), deg(30))};
        terrain = s;
        os << "slope(" << s.angle << ")";
        break;
      }
      case 1:
      case 2: {
        // Gentle ones, and steep ones (slopes up to 3) where tip B can move against tip A.
        const bool steep = I(0, 1) == 1;
        const SinusoidSpec s{steep ? U(0.04, 0.12) : U(0.005, 0.04),
                             steep ? U(0.25, 0.5) : U(0.2, 1.0), U(-kPi, kPi), U(-0.05, 0.05)};
        terrain = s;
        os << "sinusoid(" << s.amplitude << ", " << s.period << ", " << s.phase << ", " << s.offset
           << ")";
        break;
      }
      default: {
        const ZigzagFourierSpec s{U(deg(5), deg(35)), U(0.05, 0.2), U(0.0, 0.15), I(1, 10)};
        terrain = s;
        os << "zigzag_fourier(" << s.angle << ", " << s.half_base << ", " << s.gap << ", "
           << s.harmonics << ")";
      }
    }
    const double Ls = U(0.15, 0.5), m = U(0.3, 5.0);
    const double inertia = I(0, 4) == 0 ? 0.0 : U(0.0, m * Ls * Ls / 6);
    const std::array<double, 2> mu_k{U(0.0, 0.8), U(0.0, 0.8)};
    const ModelSpec spec =
        make_spec(terrain, Ls, {U(0.05, 0.3), U(0.05, 0.3)}, m, inertia,
                  {U(-0.2, 0.2) * Ls, U(-0.05, 0.15)}, mu_k, {mu_k[0] + 0.1, mu_k[1] + 0.1});
    const double q = U(-1.0, 1.0), v = U(-1.0, 1.0);
    const std::array<int, 2> slip{I(-1, 1), I(-1, 1)};
    os << ", Ls " << Ls << ", legs " << spec.robot.leg_lengths[0] << " "
       << spec.robot.leg_lengths[1] << ", m " << m << ", I_G " << inertia << ", com "
       << spec.robot.com_offset[0] << " " << spec.robot.com_offset[1] << ", μ_k " << mu_k[0] << " "
       << mu_k[1] << ", q " << q << ", v " << v << ", slip " << slip[0] << " " << slip[1];
    const std::string state = os.str();

    const Model model = compile(spec);
    const Pose pose = rest_pose(model, ws, q);
    if (pose.status != PoseStatus::ok || pose.contacts[1].feature != Feature::B_tip ||
        pose.body_contact || pose.contacts[1].on_vertex) {
      ++no_branch_pose;
      continue;
    }
    const auto k = branch_kinematics(model, q, pose.pitch);
    if (!k) {
      if (reported++ < 12)
        ADD_FAILURE() << "branch_kinematics found no pose at the rest pose\n" << state;
      continue;
    }
    const RefBody b = ref_body(spec);
    const RefTerrain h(spec.terrain);
    const RefPose p = ref_pose(b, h, q, k->pitch);
    const RefVelocity d = ref_velocity(p);
    const RefSecond dd = ref_second(p);
    const double L_AB = p.w.norm(), g = b.gravity, mg = m * g;

    // Positions and first and second derivatives of the branch.
    check("pitch", k->pitch, pose.pitch, 1.0, state);
    check("F on the reference terrain (m)", p.F, 0.0, 0.1, state);
    check_vec("p_A", k->p_A, p.p_A, kGeometryTol, state);
    check_vec("p_B", k->p_B, p.p_B, kGeometryTol, state);
    check_vec("G", k->com, p.com, kGeometryTol, state);
    check_vec("n_A", k->n_A, RefTerrain::normal(p.jA), kGeometryTol, state);
    check_vec("n_B", k->n_B, RefTerrain::normal(p.jB), kGeometryTol, state);
    check_vec("t_A", k->t_A, RefTerrain::tangent(p.jA), kGeometryTol, state);
    check_vec("t_B", k->t_B, RefTerrain::tangent(p.jB), kGeometryTol, state);
    check("∂F/∂β", k->F_beta, p.F_beta, L_AB, state);
    check("β′", k->dpitch, d.omega, 1.0 / L_AB, state);
    check("β″", k->d2pitch, dd.d2pitch, 1.0 / (L_AB * L_AB), state);
    check_vec("G′", k->dcom, d.dcom, kDynamicsTol * std::max(1.0, d.dcom.norm()), state);
    check_vec("G″", k->d2com, dd.d2com, kDynamicsTol * std::max(1.0 / L_AB, dd.d2com.norm()),
              state);
    check_vec("p_A′", k->dp_A, Vec2(1.0, p.jA.dh), kDynamicsTol * std::max(1.0, std::abs(p.jA.dh)),
              state);
    check_vec("p_B′", k->dp_B, d.dtip_B, kDynamicsTol * std::max(1.0, d.dtip_B.norm()), state);
    check("M(q)", generalized_mass(model, *k), ref_generalized_mass(b, p), m, state);

    // The one-coordinate system amplifies rounding like β′² near the end of the branch.
    if (std::abs(d.omega) * L_AB > kBranchEndLimit) {
      ++near_branch_end;
      continue;
    }
    const BodyState body = body_state(p, v);
    const NewtonEuler ne = newton_euler(b, h, body, slip, true);
    if (ne.cond > kConditionLimit) {
      ++ill_conditioned;
      continue;
    }
    const std::array<int, 2> ref_signs = ref_slip(tip_kinematics(b, h, body));
    if (ref_signs[0] != ref_signs[1]) ++opposite_slip;
    if (slip_signs(*k, v) != ref_signs && reported++ < 12)
      ADD_FAILURE() << "slip signs (" << slip_signs(*k, v)[0] << ", " << slip_signs(*k, v)[1]
                    << "), reference (" << ref_signs[0] << ", " << ref_signs[1] << ")\n"
                    << state;
    const Sliding s = sliding_dynamics(model, *k, v, slip);
    if (!s.solvable && reported++ < 12)
      ADD_FAILURE() << "not solvable, condition " << ne.cond << "\n" << state;
    check("q̈", s.qdd, ne.qdd, g, state);
    check("N_A", s.normal[0], ne.N[0], mg, state);
    check("N_B", s.normal[1], ne.N[1], mg, state);
    ++compared;
  }
  EXPECT_EQ(reported, 0) << "mismatches (the first 12 are shown)";
  EXPECT_GE(compared, wanted) << "rest poses off B's branch: " << no_branch_pose;
  EXPECT_LE(ill_conditioned + near_branch_end, compared / 20)
      << "ill-conditioned " << ill_conditioned << ", near the branch end " << near_branch_end;
  RecordProperty("compared", compared);
  RecordProperty("opposite_slip", opposite_slip);
  RecordProperty("skipped_off_branch", no_branch_pose);
  RecordProperty("skipped_ill_conditioned", ill_conditioned);
  RecordProperty("skipped_near_branch_end", near_branch_end);
}

// The tips can slide opposite ways: x_B′ = (w·p_A′)/(w·(1, h′_B)) < 0 when foot A moves away
// from B. Rare in random states (the property above records how often), so here is one: the steep
// sinusoid A = 0.12, T = 0.3 with Ls = 0.2, L1 = 0.05, L2 = 0.2 at q = 0.0345, where the reference
// gives x_B′ ≈ −0.48. Each tip's friction must follow its own slip.
TEST(SlidingDynamics, EachTipsFrictionFollowsItsOwnSlipWhenTheTipsMoveOppositeWays) {
  const ModelSpec spec = make_spec(SinusoidSpec{0.12, 0.3, 0.0, 0.06}, 0.2, {0.05, 0.20}, 1.0, 0.01,
                                   {0.0, 0.0}, {0.3, 0.4}, {0.5, 0.5});
  const double q = 0.0345;
  const Model model = compile(spec);
  const RefBody b = ref_body(spec);
  const RefTerrain h(spec.terrain);
  const RefPose p = start_pose(model, b, h, q);
  const RefVelocity d = ref_velocity(p);
  ASSERT_LT(d.dtip_B.x(), -0.1);
  const auto k = branch_kinematics(model, q, p.pitch);
  ASSERT_TRUE(k.has_value());
  for (const double v : {0.5, -0.5}) {
    const BodyState body = body_state(p, v);
    const std::array<int, 2> slip = ref_slip(tip_kinematics(b, h, body));
    EXPECT_EQ(slip[0], v > 0 ? 1 : -1);
    EXPECT_EQ(slip[1], v > 0 ? -1 : 1);
    EXPECT_EQ(slip_signs(*k, v), slip) << "v = " << v;
    const Sliding s = sliding_dynamics(model, *k, v, slip);
    const NewtonEuler ne = newton_euler(b, h, body, slip);
    expect_relative(s.qdd, ne.qdd, b.gravity, kDynamicsTol, "q̈");
    expect_relative(s.normal[0], ne.N[0], b.mass * b.gravity, kDynamicsTol, "N_A");
    expect_relative(s.normal[1], ne.N[1], b.mass * b.gravity, kDynamicsTol, "N_B");
  }
}

// ---------------------------------------------------------------------------------------------
// 5. Events against the independent simulation (RK4 in maximal coordinates at 1e-3 s and 5e-4 s,
// agreeing to kReferenceSelfTol) and against closed forms.

// A robot rocking in a valley of the sinusoid with friction (μ_k = μ_s = 0.03): every swing ends
// in a stop; at each stop the reference's statics decides: slide back, until the last stop, where
// μ* is below μ_s and it sticks. The decisions are not close calls: μ* differs from μ_s by more
// than 10% at every stop.
Motion damped_valley() {
  return {make_spec(SinusoidSpec{0.03, 0.4, 0.0, 0.015}, 0.3, {0.10, 0.12}, 1.0, 0.0075, {0.0, 0.0},
                    {0.03, 0.03}, {0.03, 0.03}),
          0.225, 0.2, 5.0, 0.05};
}

TEST(Events, StopsSlidesAndSticksInADampedValleyAtTheReferenceTimes) {
  const Motion m = damped_valley();
  const Model model = compile(m.spec);
  const RefBody b = ref_body(m.spec);
  const RefTerrain h(m.spec.terrain);
  const RefPose start = start_pose(model, b, h, m.q0);
  const RefRecord ref = reference_run(b, h, start, m.v0, m.t_end);
  ASSERT_GE(ref.stops.size(), 3u) << describe(ref);
  ASSERT_EQ(ref.events[ref.events.size() - 2].first, EventKind::stick) << describe(ref);
  for (const State6& y : ref.stops) {
    const RefPose p = pose_of(b, h, y);
    const double mu = ref_mu_star(b, {p.p_A, p.p_B}, p.com, {p.jA, p.jB}).mu;
    EXPECT_GT(std::abs(mu - b.mu_s[0]), 0.1 * b.mu_s[0]) << "a close call at q = " << p.q;
  }

  const Simulation sim = simulate(model, m.q0, m.v0, m.t_end, m.sample_every);
  EXPECT_EQ(sim.status, SimulationStatus::completed) << describe(sim);
  expect_same_events(sim, ref);
  // Stuck from the last stop on, at the reference's place.
  const double t_stick = ref.events[ref.events.size() - 2].second,
               q_stick = pose_of(b, h, ref.final).q;
  for (const SimulationSample& s : sim.samples)
    if (s.t > t_stick + kEventTimeTol) {
      EXPECT_TRUE(s.stuck) << "t = " << s.t;
      EXPECT_EQ(s.v, 0.0) << "t = " << s.t;
      EXPECT_NEAR(s.q, q_stick, kTrajectoryTol) << "t = " << s.t;
    }
}

// Fast over a crest of the seed's sinusoid (A = 0.02, T = 0.5, μ_k = 0.1) at 2.6 m/s: foot A's
// normal force falls to zero near the crest (v²·curvature of the path exceeds what gravity holds).
TEST(Events, LiftOffOverACrestAtTheReferenceTime) {
  const ModelSpec spec = make_spec(SinusoidSpec{0.02, 0.5, 0.0, 0.01}, 0.3, {0.10, 0.12}, 1.0,
                                   0.0075, {0.0, 0.0}, {0.1, 0.1}, {0.2, 0.2});
  const double q0 = 0.3, v0 = 2.6, t_end = 1.0;
  const Model model = compile(spec);
  const RefBody b = ref_body(spec);
  const RefTerrain h(spec.terrain);
  const RefPose start = start_pose(model, b, h, q0);
  const RefRecord ref = reference_run(b, h, start, v0, t_end);
  ASSERT_EQ(ref.events.size(), 1u) << describe(ref);
  ASSERT_EQ(ref.events[0].first, EventKind::lift_off) << describe(ref);
  ASSERT_GT(ref.events[0].second, 0.05);

  const Simulation sim = simulate(model, q0, v0, t_end, 0.01);
  EXPECT_EQ(sim.status, SimulationStatus::lift_off) << describe(sim);
  expect_same_events(sim, ref);
  ASSERT_FALSE(sim.samples.empty());
  const SimulationSample& last = sim.samples.back();
  EXPECT_NEAR(last.t, ref.events[0].second, kEventTimeTol);
  EXPECT_NEAR(std::min(last.normal_forces[0], last.normal_forces[1]), 0.0,
              1e-6 * b.mass * b.gravity)
      << "a foot's normal force is zero at lift-off";
  check_samples(spec, sim, start, v0, 0.01);
}

// The steep sinusoid on which B's branch ends while sliding from rest at q0 = 0.105.
ModelSpec branch_end_spec() {
  return make_spec(SinusoidSpec{0.12, 0.3, 0.0, 0.06}, 0.2, {0.10, 0.20}, 1.0, 0.01, {0.0, 0.0},
                   {0.0, 0.0}, {0.0, 0.0});
}

// The end of B's branch. On the steep sinusoid A = 0.12, T = 0.3 (slopes up to 2.5) with
// Ls = 0.2, L1 = 0.1, L2 = 0.2, the rest pose near q = 0.1 is a fold of F(q, β) = 0: on the branch
// through q0 = 0.105 the circle of radius L_AB about A becomes tangent to the terrain at B
// (∂F/∂β → 0) as q decreases to ≈ 0.1005, where the rest pose jumps to β ≈ −0.66 (B drops to the
// far side). Frictionless and released at rest, the robot slides that way (V falls towards the
// fold) and reaches it in finite time. In maximal coordinates the motion passes the fold
// smoothly, so the reference finds the time where ∂F/∂β changes sign; q̇ vanishes at the same
// instant (F_q·q̇ + F_β·β̇ = 0).
TEST(Events, JumpAtTheEndOfBsBranchAtTheReferenceTime) {
  const ModelSpec spec = branch_end_spec();
  const double q0 = 0.105, t_end = 1.0;
  const Model model = compile(spec);
  const RefBody b = ref_body(spec);
  const RefTerrain h(spec.terrain);
  const RefPose start = start_pose(model, b, h, q0);
  // The fold: the rest pose's pitch jumps between q = 0.100 and the fold (the branch ends).
  Workspace ws;
  const Pose beyond = rest_pose(model, ws, 0.100);
  ASSERT_EQ(beyond.status, PoseStatus::ok);
  EXPECT_LT(beyond.pitch, start.pitch - 0.5);

  const RefRecord ref = reference_run(b, h, start, 0.0, t_end);
  ASSERT_EQ(ref.events.size(), 2u) << describe(ref);
  ASSERT_EQ(ref.events[0].first, EventKind::slide);
  ASSERT_EQ(ref.events[1].first, EventKind::jump) << describe(ref);

  const Simulation sim = simulate(model, q0, 0.0, t_end, 0.01);
  EXPECT_EQ(sim.status, SimulationStatus::jump) << describe(sim);
  expect_same_events(sim, ref);
  ASSERT_FALSE(sim.samples.empty());
  EXPECT_NEAR(sim.samples.back().q, pose_of(b, h, ref.final).q, 1e-6);
  // To 1e-9 s (docs/model.md §5) against the reference at steps of 0.25 and 0.125 ms, whose
  // difference (RK4: error ∝ dt⁴) bounds the finer one's error.
  const double t4 = ref_simulate(b, h, start, 0.0, t_end, kReferenceStep / 4).events[1].second;
  const double t8 = ref_simulate(b, h, start, 0.0, t_end, kReferenceStep / 8).events[1].second;
  ASSERT_NEAR(t4, t8, 0.01 * kEventExactTol);
  ASSERT_EQ(sim.events.back().kind, EventKind::jump);
  EXPECT_NEAR(sim.events.back().t, t8, kEventExactTol);
  record("jump_time_error_s", std::abs(sim.events.back().t - t8));
  // The jump is sampled at the fold: q̇ = 0 there, and T + V is still the start's (frictionless).
  EXPECT_EQ(sim.samples.back().t, sim.events.back().t);
  EXPECT_NEAR(sim.samples.back().v, 0.0, 1e-9);
  EXPECT_NEAR(sim.samples.back().energy, sim.samples.front().energy,
              kEnergyDriftTol * std::abs(sim.samples.front().energy));
}

// The same fold with loose tolerances and steps up to 0.2 s: a step whose stages pass the end of
// B's branch is taken again in halves, so the jump is still found near the reference time, not at
// the start of the long step that crossed it (0.19 s here).
TEST(Events, AJumpInsideALongStepIsLocatedNotReportedAtTheStepsStart) {
  constexpr double kLooseEventTol = 1e-3;  // s: the integration error at rtol = atol = 1e-5
  const ModelSpec spec = branch_end_spec();
  const double q0 = 0.105;
  const Model model = compile(spec);
  const RefBody b = ref_body(spec);
  const RefTerrain h(spec.terrain);
  const RefRecord ref = reference_run(b, h, start_pose(model, b, h, q0), 0.0, 1.0);
  ASSERT_EQ(ref.events.size(), 2u) << describe(ref);
  ASSERT_EQ(ref.events[1].first, EventKind::jump) << describe(ref);
  DynamicsOptions loose;
  loose.rtol = loose.atol = 1e-5;
  loose.max_step = 0.2;
  const Simulation sim = simulate(model, q0, 0.0, 1.0, 0.01, loose);
  EXPECT_EQ(sim.status, SimulationStatus::jump) << describe(sim);
  ASSERT_FALSE(sim.events.empty());
  EXPECT_EQ(sim.events.back().kind, EventKind::jump);
  EXPECT_NEAR(sim.events.back().t, ref.events[1].second, kLooseEventTol);
}

// A tip reaches a kink of a polyline slope. While both tips are on the face of angle θ the motion
// is test 1's: q(t) = q0 + v0·t + ½·a·t², a = ∓g·(sin θ ± μ_k·cos θ)·cos θ (friction opposes the
// motion: the upper signs sliding down, the lower ones sliding up).
//  - Down into a concave kink at x = 0 (face below it flat): foot A, the rear and lower foot,
//    reaches x = 0 first, at the root t* of q0 + v0·t + ½·a·t² = 0.
//  - Up onto a convex kink at x = 0 (flat above): foot B reaches it first, when
//    x_B = q + Ls·cos θ = 0 (equal legs: p_B − p_A = Ls·(cos θ, sin θ)).
// t* is the smaller positive root, written as 2c/(−v0 + √(v0² − 2·a·c)) for ½·a·t² + v0·t + c = 0
// with v0 < 0, or by symmetry for v0 > 0.
double first_root(double a, double v0, double c) {
  // ½·a·t² + v0·t + c = 0 with c and v0 of opposite signs: the root where the motion first
  // covers the distance −c.
  const double disc = v0 * v0 - 2 * a * c;
  EXPECT_GE(disc, 0.0);
  return v0 < 0 ? 2 * c / (-v0 + std::sqrt(disc)) : -2 * c / (v0 + std::sqrt(disc));
}

TEST(Events, VertexWhenATipReachesAPolylineKink) {
  const double theta = deg(25), mu = 0.2, Ls = 0.3, L = 0.1, m = 1.0, g = 9.81, t = std::tan(theta);
  struct Case {
    const char* name;
    std::vector<Vec2> points;
    double q0, v0, a, c;  // c: the distance term of the root equation
  };
  const double a_down = -g * (std::sin(theta) - mu * std::cos(theta)) * std::cos(theta);
  const double a_up = -g * (std::sin(theta) + mu * std::cos(theta)) * std::cos(theta);
  for (const Case& cs : {Case{"A down into a concave kink",
                              {{-3.0, 0.0}, {0.0, 0.0}, {3.0, 3.0 * t}},
                              0.5,
                              -0.2,
                              a_down,
                              0.5},
                         Case{"B up onto a convex kink",
                              {{-3.0, -3.0 * t}, {0.0, 0.0}, {3.0, 0.0}},
                              -0.5,
                              2.0,
                              a_up,
                              -0.5 + Ls * std::cos(theta)}}) {
    SCOPED_TRACE(cs.name);
    const ModelSpec spec = make_spec(PolylineSpec{cs.points}, Ls, {L, L}, m, m * Ls * Ls / 12,
                                     {0.0, 0.0}, {mu, mu}, {0.3, 0.3});
    const Model model = compile(spec);
    Workspace ws;
    const Pose pose = rest_pose(model, ws, cs.q0);
    ASSERT_EQ(pose.status, PoseStatus::ok);
    EXPECT_NEAR(pose.pitch, theta, kAngleTol);
    const double t_star = first_root(cs.a, cs.v0, cs.c);
    ASSERT_GT(t_star, 0.0);
    ASSERT_LT(t_star, 1.0);
    ASSERT_GT(cs.v0 * (cs.v0 + cs.a * t_star), 0.0) << "still moving the same way at the kink";

    const Simulation sim = simulate(model, cs.q0, cs.v0, 1.0, 0.05);
    EXPECT_EQ(sim.status, SimulationStatus::vertex) << describe(sim);
    ASSERT_FALSE(sim.events.empty());
    EXPECT_EQ(sim.events.back().kind, EventKind::vertex) << describe(sim);
    EXPECT_NEAR(sim.events.back().t, t_star, kEventExactTol) << describe(sim);
    EXPECT_EQ(sim.events.size(), 1u) << describe(sim);
    for (const SimulationSample& s : sim.samples) {
      const double q = cs.q0 + cs.v0 * s.t + 0.5 * cs.a * s.t * s.t;
      EXPECT_NEAR(s.q, q, kDynamicsTol * std::max(1.0, std::abs(q))) << "t = " << s.t;
    }
  }
}

// Frictionless at a constant speed v0 on the treads of examples/step.yaml, both tips level and
// L_AB apart: a tip reaches the step's face or an end of the terrain at a closed-form time. Past
// any of them the branch has no pitch, so each must be reported as what it is, not as B's jump.
TEST(Events, ATipReachingAStepOrTheTerrainsEndOnAFlatTreadIsNoJump) {
  const ModelSpec spec =
      make_spec(PolylineSpec{{{-1.0, 0.0}, {0.2, 0.0}, {0.2, 0.05}, {1.0, 0.05}}}, 0.30,
                {0.10, 0.10}, 1.0, 0.0075, {0.0, 0.0}, {0.0, 0.0}, {0.0, 0.0});
  const Model model = compile(spec);
  const double L = 0.30;  // equal legs: L_AB = Ls
  struct Case {
    double q0, v0;
    SimulationStatus status;
    double distance;  // travelled by foot A until the event
  };
  for (const Case& c : {Case{0.3, 2.0, SimulationStatus::terrain_end, 1.0 - L - 0.3},
                        Case{-0.5, -2.0, SimulationStatus::terrain_end, 0.5},
                        Case{-0.7, 2.0, SimulationStatus::vertex, 0.2 - L + 0.7},
                        Case{0.6, -2.0, SimulationStatus::vertex, 0.4}}) {
    const Simulation sim = simulate(model, c.q0, c.v0, 1.0, 0.05);
    SCOPED_TRACE(describe(sim));
    EXPECT_EQ(sim.status, c.status);
    ASSERT_FALSE(sim.events.empty());
    EXPECT_NEAR(sim.events.back().t, c.distance / std::abs(c.v0), kEventExactTol);
  }
}

// ---------------------------------------------------------------------------------------------
// 6. Samples of a motion with many events: the damped valley (stops, slides, a stick).

TEST(Samples, EveryIntervalAndEveryEventWithTheEnergyAndNormalForcesOfTheReference) {
  const Motion m = damped_valley();
  const Model model = compile(m.spec);
  const RefBody b = ref_body(m.spec);
  const RefTerrain h(m.spec.terrain);
  const RefPose start = start_pose(model, b, h, m.q0);
  const Simulation sim = simulate(model, m.q0, m.v0, m.t_end, m.sample_every);
  ASSERT_GE(sim.events.size(), 4u) << describe(sim);
  const std::vector<double> E = check_samples(m.spec, sim, start, m.v0, m.sample_every);
  // Friction only takes energy away.
  for (std::size_t i = 1; i < E.size(); ++i)
    EXPECT_LE(E[i], E[i - 1] + kEnergyDriftTol * std::abs(E[0])) << "sample " << i;
  // A sample at another interval: the grid follows sample_every.
  const Simulation coarse = simulate(model, m.q0, m.v0, m.t_end, 0.3);
  check_samples(m.spec, coarse, start, m.v0, 0.3);
}

}  // namespace
}  // namespace footing
