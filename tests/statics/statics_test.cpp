// Statics (docs/model.md §4): cases derived by hand (docs/model.md §7, the seed's closed forms,
// every degenerate case) and an independent check on random problems: an exact LP (GLPK's rational
// simplex) over the face friction cones in the seed's own unknowns (N, f per face).
#include "footing/statics.hpp"

#include <glpk.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <numbers>
#include <optional>
#include <random>
#include <vector>

#include "footing/model.hpp"
#include "footing/pose.hpp"
#include "statics/detail.hpp"
#include "support/tolerances.hpp"

namespace footing {
namespace {

using test::kEquilibriumTol;

constexpr double kPi = std::numbers::pi;
constexpr double kDeg = kPi / 180.0;
constexpr double kInf = std::numeric_limits<double>::infinity();
/// A closed form derived by hand, evaluated in double, against the library: a few ulps of growth.
constexpr double kClosedFormTol = 1e-12;
/// Agreement with the exact LP, relative to the quantity's scale (N for forces, m for positions).
constexpr double kLpTol = 1e-9;
/// Relative step past an exact boundary at which the LP must see the other side.
constexpr double kProbe = 1e-9;
/// Absolute floor of that step (a friction factor or an angle near zero).
constexpr double kProbeFloor = 1e-12;
/// The friction a computed force F⁰ + λ·u may show on a frictionless contact: its rounding.
constexpr double kRoundingMu = 1e-12;

// ---------------------------------------------------------------------------------------------
// Building problems and poses by hand

/// A contact given the way a terrain gives it: its point and the normals of the faces it stands on.
struct TestContact {
  Vec2 p = Vec2::Zero();
  std::vector<Vec2> normals{Vec2::UnitY()};
  double mu = 0.5;
  Feature feature = Feature::A_tip;
};

struct TestProblem {
  std::array<TestContact, 2> c;
  Vec2 G = Vec2::Zero();
  Vec2 W = Vec2(0, -9.81);
};

Contact to_contact(const TestContact& tc) {
  Contact c;
  c.feature = tc.feature;
  c.point_W = tc.p;
  c.normal_count = static_cast<int>(tc.normals.size());
  c.normals_W = {tc.normals[0], tc.normals.back()};
  c.normal_W = (c.normals_W[0] + c.normals_W[1]).normalized();
  c.on_vertex = c.normal_count == 2;
  return c;
}

StaticsProblem to_problem(const TestProblem& tp) {
  StaticsProblem pb;
  for (int i = 0; i < 2; ++i) pb.contacts[i] = friction_contact(to_contact(tp.c[i]), tp.c[i].mu);
  pb.com_W = tp.G;
  pb.weight_W = tp.W;
  return pb;
}

TestContact single(Vec2 p, double normal_angle, double mu, Feature f = Feature::A_tip) {
  return {p, {unit(normal_angle)}, mu, f};
}
/// With the normal given exactly (unit(π/2) is not exactly vertical).
TestContact single(Vec2 p, const Vec2& n, double mu, Feature f = Feature::A_tip) {
  return {p, {n}, mu, f};
}

/// The seed's lever rule, written out: F_A⁰ = (0, m·g·(x_B − x_G)/(x_B − x_A)), F_B⁰ = −W − F_A⁰.
std::array<Vec2, 2> lever_rule(const TestProblem& tp) {
  const double mg = -tp.W.y();
  const double R_A = mg * (tp.c[1].p.x() - tp.G.x()) / (tp.c[1].p.x() - tp.c[0].p.x());
  return {Vec2(0, R_A), Vec2(0, mg - R_A)};
}

Contact tip_contact(Feature f, const Vec2& p, const Vec2& n) {
  Contact c;
  c.feature = f;
  c.point_W = p;
  c.normal_count = 1;
  c.normals_W = {n, n};
  c.normal_W = n;
  return c;
}

Model make_model(double Ls, double L1, double L2, double d, double mass, std::array<double, 2> mu) {
  ModelSpec spec;
  spec.robot.spine_length = Ls;
  spec.robot.leg_lengths = {L1, L2};
  spec.robot.com_offset = {0.0, d};
  spec.robot.mass = mass;
  spec.robot.mu_static = mu;
  spec.robot.mu_kinetic = {std::min(mu[0], 0.1), std::min(mu[1], 0.1)};
  spec.gravity = 9.81;
  return compile(spec);
}

double scale_of(double v, double unit) { return std::max(unit, std::abs(v)); }

// ---------------------------------------------------------------------------------------------
// The independent method: an exact LP over the face cones

enum class Objective { none, lambda, com_x };

struct LpResult {
  int status = GLP_UNDEF;  ///< GLP_OPT, GLP_NOFEAS or GLP_UNBND
  double value = 0;
};

/// Builds and solves, in exact rational arithmetic, an LP over the contact forces F_A, F_B (free
/// columns) and the face forces N_j·n_j + f_j·t_j (N_j ≥ 0, |f_j| ≤ μ·N_j) that make them up: a
/// vertex contact is the sum of its two faces. The moment is written on F_A and F_B, not on the
/// faces, so that a contact stays one point whatever the rounding of its coefficients.
class ExactLp {
  /// The least power of two that makes v·2^s an integer (0 for integers and zero).
  static int integral_shift(double v) {
    if (v == 0 || v == std::floor(v)) return 0;
    int e = 0;
    const double f = std::frexp(v, &e);  // v = f·2^e, f·2^53 an integer
    auto mant = static_cast<long long>(std::ldexp(std::abs(f), 53));
    int low = e - 53;
    while ((mant & 1) == 0) mant >>= 1, ++low;
    return std::max(0, -low);
  }

 public:
  ExactLp() : lp_(glp_create_prob()) {}
  ~ExactLp() { glp_delete_prob(lp_); }
  ExactLp(const ExactLp&) = delete;
  ExactLp& operator=(const ExactLp&) = delete;

  int col(int type, double lb = 0, double ub = 0) {
    const int j = glp_add_cols(lp_, 1);
    glp_set_col_bnds(lp_, j, type, lb, ub);
    return j;
  }
  int row(int type, double lb, double ub) {
    const int i = glp_add_rows(lp_, 1);
    glp_set_row_bnds(lp_, i, type, lb, ub);
    return i;
  }
  void put(int i, int j, double v) {
    if (v != 0) ia_.push_back(i), ja_.push_back(j), ar_.push_back(v);
  }
  /// Columns (F_x, F_y) for a force made of the contact's faces at coefficient mu.
  std::array<int, 2> contact_force(const TestContact& c, double mu) {
    const std::array<int, 2> F{col(GLP_FR), col(GLP_FR)};
    const int rx = row(GLP_FX, 0, 0), ry = row(GLP_FX, 0, 0);  // F − Σ face forces = 0
    put(rx, F[0], 1.0), put(ry, F[1], 1.0);
    for (const Vec2& n0 : c.normals) {
      const Vec2 n = n0.normalized(), t(n.y(), -n.x());
      const int N = col(GLP_LO), f = col(GLP_FR);
      put(rx, N, -n.x()), put(ry, N, -n.y()), put(rx, f, -t.x()), put(ry, f, -t.y());
      const int up = row(GLP_UP, 0, 0), lo = row(GLP_LO, 0, 0);  // f − μN ≤ 0 ≤ f + μN
      put(up, f, 1.0), put(up, N, -mu), put(lo, f, 1.0), put(lo, N, mu);
    }
    return F;
  }
  /// Solves; the objective must have been set. Returns the status and objective value.
  LpResult solve(bool maximize) {
    // glp_exact reads each non-integral double as a nearby "simple" fraction (within 1e-10
    // relative), but integral doubles exactly. Scaling every row, and the objective, by a power
    // of two that makes its entries integral is exact in binary and keeps the LP exactly the one
    // written here.
    const int m = glp_get_num_rows(lp_), n = glp_get_num_cols(lp_);
    std::vector<int> shift(m + 1, 0);
    for (std::size_t q = 1; q < ar_.size(); ++q)
      shift[ia_[q]] = std::max(shift[ia_[q]], integral_shift(ar_[q]));
    for (int i = 1; i <= m; ++i) {
      const int type = glp_get_row_type(lp_, i);
      const double lb = glp_get_row_lb(lp_, i), ub = glp_get_row_ub(lp_, i);
      if (type == GLP_LO || type == GLP_FX) shift[i] = std::max(shift[i], integral_shift(lb));
      if (type == GLP_UP) shift[i] = std::max(shift[i], integral_shift(ub));
      glp_set_row_bnds(lp_, i, type, std::ldexp(lb, shift[i]), std::ldexp(ub, shift[i]));
    }
    for (std::size_t q = 1; q < ar_.size(); ++q) ar_[q] = std::ldexp(ar_[q], shift[ia_[q]]);
    int obj_shift = 0;
    for (int j = 1; j <= n; ++j)
      obj_shift = std::max(obj_shift, integral_shift(glp_get_obj_coef(lp_, j)));
    for (int j = 1; j <= n; ++j)
      glp_set_obj_coef(lp_, j, std::ldexp(glp_get_obj_coef(lp_, j), obj_shift));

    glp_set_obj_dir(lp_, maximize ? GLP_MAX : GLP_MIN);
    glp_load_matrix(lp_, static_cast<int>(ia_.size()) - 1, ia_.data(), ja_.data(), ar_.data());
    glp_smcp parm;
    glp_init_smcp(&parm);
    parm.msg_lev = GLP_MSG_OFF;
    LpResult r;
    if (glp_exact(lp_, &parm) == 0) {
      r.status = glp_get_status(lp_);
      r.value = std::ldexp(glp_get_obj_val(lp_), -obj_shift);
    }
    return r;
  }
  glp_prob* get() { return lp_; }

 private:
  glp_prob* lp_;
  std::vector<int> ia_{0}, ja_{0};
  std::vector<double> ar_{0};
};

/// Equilibrium of the two contacts under weight W at coefficients mu. Objective: none
/// (feasibility), λ along u from the test's lever rule, or the CoM's x (then free; the moment row
/// balances it).
LpResult exact_lp(const TestProblem& tp, std::array<double, 2> mu, const Vec2& W, Objective obj,
                  bool maximize) {
  ExactLp lp;
  const auto F_A = lp.contact_force(tp.c[0], mu[0]);
  const auto F_B = lp.contact_force(tp.c[1], mu[1]);
  const Vec2 w = -W;
  const int fx = lp.row(GLP_FX, w.x(), w.x()), fy = lp.row(GLP_FX, w.y(), w.y());
  lp.put(fx, F_A[0], 1.0), lp.put(fx, F_B[0], 1.0), lp.put(fy, F_A[1], 1.0),
      lp.put(fy, F_B[1], 1.0);
  // Moment: about G, or, with the CoM's x free, about the origin: Σ p × F + (x, G_y) × W = 0.
  const bool free_x = obj == Objective::com_x;
  const Vec2 o = free_x ? Vec2::Zero() : tp.G;
  const int m = lp.row(GLP_FX, free_x ? tp.G.y() * W.x() : 0.0, free_x ? tp.G.y() * W.x() : 0.0);
  for (int i = 0; i < 2; ++i) {
    const Vec2 r = tp.c[i].p - o;
    const auto& F = i == 0 ? F_A : F_B;
    lp.put(m, F[0], -r.y()), lp.put(m, F[1], r.x());
  }
  double offset = 0;
  if (free_x) {
    const int x = lp.col(GLP_FR);
    lp.put(m, x, W.y());
    glp_set_obj_coef(lp.get(), x, 1.0);
  } else if (obj == Objective::lambda) {
    const Vec2 u = (tp.c[1].p - tp.c[0].p).normalized();
    glp_set_obj_coef(lp.get(), F_A[0], u.x());
    glp_set_obj_coef(lp.get(), F_A[1], u.y());
    offset = u.dot(lever_rule(tp)[0]);
  }
  LpResult r = lp.solve(maximize);
  r.value -= offset;
  return r;
}

bool lp_feasible(const TestProblem& tp, std::array<double, 2> mu, const Vec2& W) {
  return exact_lp(tp, mu, W, Objective::none, false).status == GLP_OPT;
}

/// Whether a contact's faces can make up the force F at coefficient mu.
bool lp_force_admissible(const TestContact& c, double mu, const Vec2& F) {
  ExactLp lp;
  const auto cols = lp.contact_force(c, mu);
  // As rows, not column bounds, so that the exact scaling applies to the values too.
  const int rx = lp.row(GLP_FX, F.x(), F.x()), ry = lp.row(GLP_FX, F.y(), F.y());
  lp.put(rx, cols[0], 1.0), lp.put(ry, cols[1], 1.0);
  return lp.solve(false).status == GLP_OPT;
}

std::array<double, 2> mus(const TestProblem& tp) { return {tp.c[0].mu, tp.c[1].mu}; }

std::array<double, 2> scaled(std::array<double, 2> base, double k) {
  return {k * base[0], k * base[1]};
}

// ---------------------------------------------------------------------------------------------
// Cones

TEST(StaticsCone, OneNormalIsTheNormalTurnedByAtanMu) {
  const double a = 70 * kDeg, mu = 0.4;
  const ContactCone c = contact_cone(to_contact(single({0, 0}, a, mu)), mu);
  EXPECT_EQ(c.shape, ConeShape::pointed);
  EXPECT_NEAR(angle_of(c.lo), a - std::atan(mu), kClosedFormTol);
  EXPECT_NEAR(angle_of(c.hi), a + std::atan(mu), kClosedFormTol);
  EXPECT_NEAR(c.lo.norm(), 1.0, kClosedFormTol);
  EXPECT_NEAR(c.opening, 2 * std::atan(mu), kClosedFormTol);
  // |f| ≤ μN: a force at exactly μ·N on either side is in, slightly more is out.
  const Vec2 n = unit(a), t(n.y(), -n.x());
  EXPECT_TRUE(contains(c, n + 0.99 * mu * t));
  EXPECT_TRUE(contains(c, n - 0.99 * mu * t));
  EXPECT_FALSE(contains(c, n + 1.01 * mu * t));
  EXPECT_FALSE(contains(c, n - 1.01 * mu * t));
  EXPECT_FALSE(contains(c, -n));
}

TEST(StaticsCone, ZeroFrictionIsOneRayNotALine) {
  const Vec2 n = unit(100 * kDeg);
  const ContactCone c = contact_cone(to_contact(single({0, 0}, 100 * kDeg, 0)), 0.0);
  EXPECT_EQ(c.opening, 0.0);
  EXPECT_TRUE(contains(c, 3.0 * c.lo));
  EXPECT_FALSE(contains(c, -3.0 * c.lo));  // the opposite ray satisfies both edge tests
  EXPECT_NEAR((c.lo - n).norm(), 0.0, kClosedFormTol);
}

TEST(StaticsCone, VertexIsTheHullOfBothFaces) {
  // A concave corner: floor (normal up) and a wall on the left (normal +x), given in either order.
  for (bool swap : {false, true}) {
    TestContact tc{{0, 0}, {Vec2::UnitY(), Vec2::UnitX()}, 0.3};
    if (swap) std::swap(tc.normals[0], tc.normals[1]);
    const ContactCone c = contact_cone(to_contact(tc), 0.3);
    EXPECT_EQ(c.shape, ConeShape::pointed);
    EXPECT_NEAR(angle_of(c.lo), -std::atan(0.3), kClosedFormTol);
    EXPECT_NEAR(angle_of(c.hi), kPi / 2 + std::atan(0.3), kClosedFormTol);
    EXPECT_NEAR(c.opening, kPi / 2 + 2 * std::atan(0.3), kClosedFormTol);
    EXPECT_TRUE(contains(c, Vec2(1, 1)));  // between the faces: neither face alone holds it
  }
}

TEST(StaticsCone, VertexTurnsHalfPlaneThenPlane) {
  // A V of faces at ±75°: normals at 15° and 165°, δ = 150°: self-locking above cot 75°.
  TestContact tc{{0, 0}, {unit(15 * kDeg), unit(165 * kDeg)}, 0.0};
  const FrictionContact fc = friction_contact(to_contact(tc), 0.0);
  const double lock = 1 / std::tan(75 * kDeg);
  EXPECT_NEAR(self_locking_mu(fc), lock, kClosedFormTol);
  FrictionContact at = fc;
  at.mu = self_locking_mu(fc);
  const ContactCone half = contact_cone(at);
  EXPECT_EQ(half.shape, ConeShape::half_plane);
  EXPECT_NEAR(angle_of(half.lo), 0.0, 1e-12);  // 15° − atan(cot 75°) = 0
  EXPECT_TRUE(contains(half, Vec2(-1, 1e-3)));
  EXPECT_FALSE(contains(half, Vec2(-1, -1e-3)));
  at.mu = 1.01 * lock;
  const ContactCone all = contact_cone(at);
  EXPECT_EQ(all.shape, ConeShape::plane);
  EXPECT_TRUE(contains(all, Vec2(0.1, -1)));  // a jammed foot holds a pull
  // The friction a pulling force needs there is the self-locking coefficient (an infimum).
  EXPECT_NEAR(*required_mu(fc, Vec2(0, -1)), lock, kClosedFormTol);
  // One normal: no friction lets it pull.
  EXPECT_FALSE(
      required_mu(friction_contact(to_contact(single({0, 0}, kPi / 2, 0)), 0), Vec2(0.1, -1)));
}

TEST(StaticsCone, RequiredMuIsTheTangentOfTheMissingAngle) {
  const TestContact one = single({0, 0}, 80 * kDeg, 0.0);
  const FrictionContact f1 = friction_contact(to_contact(one), 0.0);
  const Vec2 n = unit(80 * kDeg), t(n.y(), -n.x());
  EXPECT_NEAR(*required_mu(f1, 2 * n + 0.7 * t), 0.35, kClosedFormTol);
  EXPECT_NEAR(*required_mu(f1, 2 * n - 0.7 * t), 0.35, kClosedFormTol);
  EXPECT_EQ(*required_mu(f1, Vec2::Zero()), 0.0);
  // A vertex with normals at 60° and 120°: a force at 130° is 10° outside.
  const FrictionContact fv =
      friction_contact(to_contact({{0, 0}, {unit(120 * kDeg), unit(60 * kDeg)}, 0.0}), 0.0);
  EXPECT_NEAR(*required_mu(fv, unit(130 * kDeg)), std::tan(10 * kDeg), kClosedFormTol);
  EXPECT_NEAR(*required_mu(fv, unit(45 * kDeg)), std::tan(15 * kDeg), kClosedFormTol);
  EXPECT_EQ(*required_mu(fv, unit(90 * kDeg)), 0.0);
}

// ---------------------------------------------------------------------------------------------
// docs/model.md §7 and the seed's closed forms, through the stage on hand-built poses

struct SlopeCase {
  double theta, Ls, h, d, mu;
};

/// Both tips on slope(θ), spine parallel to it (equal legs), facing uphill, foot A at the origin.
std::pair<Model, Pose> slope_pose(const SlopeCase& s, std::array<double, 2> mu) {
  Model model = make_model(s.Ls, s.h, s.h, s.d, 2.0, mu);
  Pose pose = placed_pose(model.robot, {0, 0}, s.theta);
  const Vec2 n(-std::sin(s.theta), std::cos(s.theta));
  pose.contacts = {tip_contact(Feature::A_tip, pose.feet_W[0], n),
                   tip_contact(Feature::B_tip, pose.feet_W[1], n)};
  return {model, pose};
}

TEST(StaticsModel, SlopeNeedsTanThetaAndSplitsTheLoadByTheLeverRule) {
  const SlopeCase s{15 * kDeg, 0.30, 0.08, 0.0, 0.6};
  auto [model, pose] = slope_pose(s, {s.mu, s.mu});
  const Statics st = statics(model, pose);
  const double mg = model.weight(), c = std::cos(s.theta), sn = std::sin(s.theta);
  ASSERT_NEAR(pose.feet_W[1].y(), pose.feet_W[1].x() * std::tan(s.theta), kClosedFormTol);

  // Vertical solution: N = mg·(cos θ/2 ± (h/Ls)·sin θ), the downhill foot (A) carrying more.
  ASSERT_TRUE(st.vertical_defined);
  const Vec2 n(-sn, c);
  const double N_A = n.dot((*st.particular)[0]), N_B = n.dot((*st.particular)[1]);
  EXPECT_NEAR(N_A, mg * (c / 2 + s.h / s.Ls * sn), kClosedFormTol * mg);
  EXPECT_NEAR(N_B, mg * (c / 2 - s.h / s.Ls * sn), kClosedFormTol * mg);
  // The seed's §1.2 writes both moment equations with one angle, giving N_A = N_B: not so.
  EXPECT_GT(N_A - N_B, 0.1 * mg * s.h / s.Ls * sn);
  EXPECT_NEAR(N_A + N_B, mg * c, kClosedFormTol * mg);
  // N_i = R_i·cos θ with R_A = mg·(x_B − x_G)/(x_B − x_A).
  const double x_A = pose.feet_W[0].x(), x_B = pose.feet_W[1].x(), x_G = pose.com_W.x();
  const double R_A = mg * (x_B - x_G) / (x_B - x_A), R_B = mg - R_A;
  EXPECT_NEAR(N_A, R_A * c, kClosedFormTol * mg);
  EXPECT_NEAR(N_B, R_B * c, kClosedFormTol * mg);
  EXPECT_NEAR(*st.vertical_mu_required, std::tan(s.theta), kClosedFormTol);

  // μ* = tan θ, reached only with both forces vertical: λ = 0.
  EXPECT_FALSE(st.per_foot);
  ASSERT_TRUE(st.mu_star_factor);
  EXPECT_NEAR(*st.mu_star_factor, std::tan(s.theta), kClosedFormTol);
  EXPECT_NEAR((*st.mu_star)[0], std::tan(s.theta), kClosedFormTol);
  EXPECT_TRUE(st.mu_star_attained);
  EXPECT_NEAR(*st.lambda_at_mu_star, 0.0, kClosedFormTol * mg);

  // λ interval by hand: f_A = R_A·sin θ + λ, f_B = R_B·sin θ − λ, N unchanged (u ⟂ n).
  ASSERT_TRUE(st.feasible);
  EXPECT_NEAR(*st.lambda_lo, std::max(-R_A * (s.mu * c + sn), R_B * (sn - s.mu * c)),
              kClosedFormTol * mg);
  EXPECT_NEAR(*st.lambda_hi, std::min(R_A * (s.mu * c - sn), R_B * (sn + s.mu * c)),
              kClosedFormTol * mg);

  // Support interval [x_A, x_B] (both cones hold the vertical), margin to the nearer foot.
  ASSERT_TRUE(st.support_interval);
  EXPECT_NEAR(*st.support_interval->lo, x_A, kClosedFormTol);
  EXPECT_NEAR(*st.support_interval->hi, x_B, kClosedFormTol);
  EXPECT_NEAR(*st.margin, std::min(x_G - x_A, x_B - x_G), kClosedFormTol);

  // Leg loads of the vertical μ* forces (0, R): axial R·cos β, lateral R·sin β, hip moment R·h·sin
  // β.
  ASSERT_TRUE(st.legs);
  EXPECT_NEAR((*st.legs)[0].axial, R_A * c, kClosedFormTol * mg);
  EXPECT_NEAR((*st.legs)[0].lateral, R_A * sn, kClosedFormTol * mg);
  EXPECT_NEAR((*st.legs)[0].hip_moment, R_A * s.h * sn, kClosedFormTol * mg);
  EXPECT_NEAR((*st.legs)[1].axial, R_B * c, kClosedFormTol * mg);
  EXPECT_NEAR((*st.legs)[1].hip_moment, R_B * s.h * sn, kClosedFormTol * mg);

  // Critical tilt (docs/model.md §4.7): up = atan μ − θ, down = atan μ + θ.
  ASSERT_TRUE(st.critical_tilt_up && st.critical_tilt_down);
  EXPECT_NEAR(*st.critical_tilt_up, std::atan(s.mu) - s.theta, kClosedFormTol);
  EXPECT_NEAR(*st.critical_tilt_down, std::atan(s.mu) + s.theta, kClosedFormTol);
}

TEST(StaticsModel, SlopeCriticalTiltAgreesWithTheLpJustInsideAndOutside) {
  for (const SlopeCase s :
       {SlopeCase{10 * kDeg, 0.3, 0.05, 0.0, 0.6}, SlopeCase{25 * kDeg, 0.3, 0.04, 0.01, 1.0},
        SlopeCase{5 * kDeg, 0.4, 0.1, -0.02, 0.3}}) {
    auto [model, pose] = slope_pose(s, {s.mu, s.mu});
    const Statics st = statics(model, pose);
    ASSERT_TRUE(st.critical_tilt_up && st.critical_tilt_down);
    EXPECT_NEAR(*st.critical_tilt_up, std::atan(s.mu) - s.theta, kClosedFormTol);
    EXPECT_NEAR(*st.critical_tilt_down, std::atan(s.mu) + s.theta, kClosedFormTol);
    TestProblem tp;
    for (int i = 0; i < 2; ++i)
      tp.c[i] = {pose.contacts[i].point_W, {pose.contacts[i].normals_W[0]}, s.mu};
    tp.G = pose.com_W;
    tp.W = Vec2(0, -model.weight());
    // Turning the terrain counter-clockwise by φ is turning gravity clockwise by φ.
    const double up = *st.critical_tilt_up, down = *st.critical_tilt_down;
    EXPECT_TRUE(lp_feasible(tp, {s.mu, s.mu}, rotate(tp.W, -(up - kProbe))));
    EXPECT_FALSE(lp_feasible(tp, {s.mu, s.mu}, rotate(tp.W, -(up + kProbe))));
    EXPECT_TRUE(lp_feasible(tp, {s.mu, s.mu}, rotate(tp.W, down - kProbe)));
    EXPECT_FALSE(lp_feasible(tp, {s.mu, s.mu}, rotate(tp.W, down + kProbe)));
  }
}

TEST(StaticsModel, SlopeWithTheCoMOutsideTheFeetHasNoMuStar) {
  // A tall CoM on a steep slope: x_G falls behind foot A.
  const SlopeCase s{35 * kDeg, 0.30, 0.08, 0.30, 0.9};
  auto [model, pose] = slope_pose(s, {s.mu, s.mu});
  ASSERT_LT(pose.com_W.x(), pose.feet_W[0].x());
  const Statics st = statics(model, pose);
  EXPECT_FALSE(st.mu_star_factor);
  EXPECT_FALSE(st.mu_star);
  EXPECT_FALSE(st.lambda_at_mu_star);
  EXPECT_FALSE(st.legs);
  EXPECT_FALSE(st.feasible);
  EXPECT_TRUE(st.interval_empty);
  EXPECT_FALSE(st.lambda_lo || st.lambda_hi);
  EXPECT_FALSE(st.critical_tilt_up || st.critical_tilt_down);
  // The vertical solution has foot B pulling: its required friction does not exist.
  EXPECT_FALSE(st.vertical_contact_mu[1]);
  EXPECT_FALSE(st.vertical_mu_required);
  // The feet still support any CoM between them (μ ≥ tan θ): the margin is x_G − x_A < 0.
  ASSERT_TRUE(st.support_interval);
  EXPECT_NEAR(*st.margin, pose.com_W.x() - pose.feet_W[0].x(), kClosedFormTol);
}

TEST(StaticsModel, PerFootFrictionScalesBothCoefficients) {
  // Slope, μ = (0.3, 0.6): the feasible λ meet when k·(R_A·μ_A + R_B·μ_B)·cos θ = mg·sin θ.
  const SlopeCase s{20 * kDeg, 0.30, 0.08, 0.0, 0.0};
  const std::array<double, 2> mu{0.3, 0.6};
  auto [model, pose] = slope_pose(s, mu);
  const Statics st = statics(model, pose);
  const double mg = model.weight(), c = std::cos(s.theta), sn = std::sin(s.theta);
  const double x_A = pose.feet_W[0].x(), x_B = pose.feet_W[1].x(), x_G = pose.com_W.x();
  const double R_A = mg * (x_B - x_G) / (x_B - x_A), R_B = mg - R_A;
  const double k = mg * std::tan(s.theta) / (R_A * mu[0] + R_B * mu[1]);
  EXPECT_TRUE(st.per_foot);
  ASSERT_TRUE(st.mu_star_factor);
  EXPECT_NEAR(*st.mu_star_factor, k, kClosedFormTol);
  EXPECT_NEAR((*st.mu_star)[0], k * mu[0], kClosedFormTol);
  EXPECT_NEAR((*st.mu_star)[1], k * mu[1], kClosedFormTol);
  EXPECT_NEAR(*st.lambda_at_mu_star, R_A * (k * mu[0] * c - sn), kClosedFormTol * mg);
  // Options override the robot's coefficients; equal ones make μ* a plain coefficient again.
  const Statics eq =
      statics(model, pose, StaticsOptions{.mu = std::array<double, 2>{0.5, 0.5}, .parts = {}});
  EXPECT_FALSE(eq.per_foot);
  EXPECT_NEAR(*eq.mu_star_factor, std::tan(s.theta), kClosedFormTol);
}

/// Two tips at (∓a, y0) on faces with normals n_A, n_B; spine level, equal legs, G on the axis.
Statics symmetric_pose(const Vec2& n_A, const Vec2& n_B, double d, double mu,
                       Model* model_out = nullptr) {
  const double Ls = 0.3, h = 0.1;
  Model model = make_model(Ls, h, h, d, 1.5, {mu, mu});
  Pose pose = placed_pose(model.robot, {-Ls / 2, 0.2}, 0.0);
  // Mirror-exact points, so that the frictionless equilibrium is one exact λ.
  pose.contacts = {tip_contact(Feature::A_tip, {-Ls / 2, 0.2}, n_A),
                   tip_contact(Feature::B_tip, {Ls / 2, 0.2}, n_B)};
  pose.com_W = {0.0, 0.2 + h + d};
  if (model_out) *model_out = model;
  return statics(model, pose);
}

TEST(StaticsModel, SymmetricValleyNeedsNoFrictionButTheVerticalSolutionNeedsTanTheta) {
  for (double theta : {30 * kDeg, 10 * kDeg, 55 * kDeg}) {
    Model model;
    const Statics st = symmetric_pose({std::sin(theta), std::cos(theta)},
                                      {-std::sin(theta), std::cos(theta)}, 0.05, 0.0, &model);
    const double mg = model.weight();
    EXPECT_NEAR(*st.vertical_mu_required, std::tan(theta),
                kClosedFormTol);  // the seed's §1.13 answer
    ASSERT_TRUE(st.mu_star_factor);
    EXPECT_EQ(*st.mu_star_factor, 0.0);
    EXPECT_TRUE(st.mu_star_attained);
    // Frictionless forces along the normals: F_A = (mg/2)·(tan θ, 1), a squeeze λ = (mg/2)·tan θ.
    EXPECT_NEAR(*st.lambda_at_mu_star, mg / 2 * std::tan(theta), kClosedFormTol * mg);
    EXPECT_NEAR((*st.mu_star_forces)[0].x(), mg / 2 * std::tan(theta), kClosedFormTol * mg);
    EXPECT_NEAR((*st.mu_star_forces)[1].y(), mg / 2, kClosedFormTol * mg);
    // At μ = 0 that is the only equilibrium: a point interval.
    EXPECT_TRUE(st.feasible);
    EXPECT_NEAR(*st.lambda_lo, *st.lambda_hi, kClosedFormTol * mg);
  }
}

TEST(StaticsModel, SymmetricRidgeNeedsNoFriction) {
  const double theta = 25 * kDeg;
  Model model;
  const Statics st = symmetric_pose({-std::sin(theta), std::cos(theta)},
                                    {std::sin(theta), std::cos(theta)}, -0.02, 0.4, &model);
  const double mg = model.weight();
  ASSERT_TRUE(st.mu_star_factor);
  EXPECT_EQ(*st.mu_star_factor, 0.0);
  // Along the normals the feet are pulled together: λ = −(mg/2)·tan θ.
  EXPECT_NEAR(*st.lambda_at_mu_star, -mg / 2 * std::tan(theta), kClosedFormTol * mg);
  EXPECT_NEAR(*st.vertical_mu_required, std::tan(theta), kClosedFormTol);
}

TEST(StaticsSeed, ClosedFormsOfSection113WithTheNormalSignCorrected) {
  // The seed's §1.13: foot 1 on a face with t̂1 = (cos(π − θ1), sin(π − θ1)), foot 2 on one with
  // t̂2 = (cos θ2, sin θ2). Its n̂1 = (−sin(π − θ1), cos(π − θ1)) = (−sin θ1, −cos θ1) points into
  // the terrain; the outward normal is (sin θ1, cos θ1), and the seed's closed forms then read
  // N_A = mg(x_B − x_G)cos θ1/(x_B − x_A), f1 = mg(x_B − x_G)sin θ1/(x_B − x_A) (along t̂1),
  // N_B = mg(x_G − x_A)cos θ2/(x_B − x_A), f2 = mg(x_G − x_A)sin θ2/(x_B − x_A) (along t̂2).
  const double mg = 2.0 * 9.81;
  struct Case {
    double th1, th2, x_A, y_A, x_B, y_B, x_G, y_G;
  };
  for (const Case k : {Case{30 * kDeg, 30 * kDeg, -0.15, 0.0, 0.15, 0.0, 0.0, 0.2},
                       Case{20 * kDeg, 45 * kDeg, -0.1, 0.05, 0.2, 0.12, 0.03, 0.3},
                       Case{60 * kDeg, -15 * kDeg, 0.0, 0.0, 0.3, -0.05, 0.2, 0.1}}) {
    const Vec2 t1(std::cos(kPi - k.th1), std::sin(kPi - k.th1)),
        t2(std::cos(k.th2), std::sin(k.th2));
    const Vec2 n1(std::sin(k.th1), std::cos(k.th1)), n2(-std::sin(k.th2), std::cos(k.th2));
    TestProblem tp;
    tp.c[0] = {{k.x_A, k.y_A}, {n1}, 0.5};
    tp.c[1] = {{k.x_B, k.y_B}, {n2}, 0.5};
    tp.G = {k.x_G, k.y_G};
    tp.W = {0, -mg};
    const StaticsProblem pb = to_problem(tp);
    const ForceLine line = force_line(pb);
    ASSERT_EQ(line.kind, ParticularKind::vertical);
    const auto& F = *line.particular;
    const double dx = k.x_B - k.x_A;
    EXPECT_NEAR(n1.dot(F[0]), mg * (k.x_B - k.x_G) * std::cos(k.th1) / dx, kClosedFormTol * mg);
    EXPECT_NEAR(t1.dot(F[0]), mg * (k.x_B - k.x_G) * std::sin(k.th1) / dx, kClosedFormTol * mg);
    EXPECT_NEAR(n2.dot(F[1]), mg * (k.x_G - k.x_A) * std::cos(k.th2) / dx, kClosedFormTol * mg);
    EXPECT_NEAR(t2.dot(F[1]), mg * (k.x_G - k.x_A) * std::sin(k.th2) / dx, kClosedFormTol * mg);
    // The seed's N_A as printed, gm(X_B − X_COM)cos θ1/(X_A − X_B), has the opposite sign.
    const double seed_N_A = mg * (k.x_B - k.x_G) * std::cos(k.th1) / (k.x_A - k.x_B);
    EXPECT_NEAR(n1.dot(F[0]), -seed_N_A, kClosedFormTol * mg);
    EXPECT_LT(equilibrium_residual(pb, F), kEquilibriumTol);
  }
}

// ---------------------------------------------------------------------------------------------
// Degenerate cases, by hand

TEST(StaticsDegenerate, FeetOnOneVerticalUseTheLeastNormSolution) {
  // p_A = (0, 0) on a floor, p_B = (0, 0.5) against a wall on its right, G = (0.1, 0.3).
  const double mg = 9.81;
  TestProblem tp;
  tp.c[0] = single({0, 0}, Vec2::UnitY(), 0.3);
  tp.c[1] = single({0, 0.5}, -Vec2::UnitX(), 0.3, Feature::B_leg);
  tp.G = {0.1, 0.3};
  tp.W = {0, -mg};
  const StaticsProblem pb = to_problem(tp);
  const ForceLine line = force_line(pb);
  ASSERT_EQ(line.kind, ParticularKind::min_norm);
  // Moment about A fixes F_B·(−1, 0) = 0.1·mg/0.5; the vertical load is split evenly.
  EXPECT_NEAR((*line.particular)[1].x(), -0.2 * mg, kClosedFormTol * mg);
  EXPECT_NEAR((*line.particular)[1].y(), 0.5 * mg, kClosedFormTol * mg);
  EXPECT_NEAR((*line.particular)[0].x(), 0.2 * mg, kClosedFormTol * mg);
  EXPECT_LT(equilibrium_residual(pb, *line.particular), kEquilibriumTol);
  // A: |0.2·mg| ≤ μ·(0.5·mg + λ); B: |0.5·mg − λ| ≤ μ·0.2·mg. They meet when
  // 0.2/μ − 0.5 ≤ 0.5 + 0.2·μ: μ² + 5μ − 1 ≥ 0.
  const MuStar ms = mu_star(pb, line);
  const double mu_star_hand = (std::sqrt(29.0) - 5) / 2;
  ASSERT_TRUE(ms.factor);
  EXPECT_NEAR(*ms.factor, mu_star_hand, kClosedFormTol);
  EXPECT_NEAR(*ms.lambda, mg * (0.5 + 0.2 * mu_star_hand), kClosedFormTol * mg);
  const LambdaInterval li = lambda_interval(pb, line);
  ASSERT_FALSE(li.empty);
  EXPECT_NEAR(*li.lo, mg * std::max(0.2 / 0.3 - 0.5, 0.5 - 0.2 * 0.3), kClosedFormTol * mg);
  EXPECT_NEAR(*li.hi, mg * (0.5 + 0.2 * 0.3), kClosedFormTol * mg);
  // In the stage: λ from this solution, and no vertical solution to report.
  Model model = make_model(0.3, 0.1, 0.1, 0.0, 1.0, {0.3, 0.3});
  Pose pose = placed_pose(model.robot, {0, 0}, 0.0);
  pose.contacts = {to_contact(tp.c[0]), to_contact(tp.c[1])};
  pose.com_W = tp.G;
  const Statics st = statics(model, pose);
  EXPECT_FALSE(st.vertical_defined);
  EXPECT_EQ(st.particular_kind, ParticularKind::min_norm);
  EXPECT_FALSE(st.vertical_mu_required);
  EXPECT_NEAR(*st.mu_star_factor, mu_star_hand, kClosedFormTol);
}

TEST(StaticsDegenerate, ANormalPointingDown) {
  // Foot A under a ceiling (normal (0, −1)), foot B on the floor 1 m ahead, at the same height.
  const double mg = 9.81;
  TestProblem tp;
  tp.c[0] = single({0, 0}, -Vec2::UnitY(), 0.5);
  tp.c[1] = single({1, 0}, Vec2::UnitY(), 0.5);
  tp.W = {0, -mg};
  // CoM beyond B: the lever rule has A pushing down, along its normal: no friction needed.
  tp.G = {1.5, 0.3};
  StaticsProblem pb = to_problem(tp);
  ForceLine line = force_line(pb);
  EXPECT_NEAR((*line.particular)[0].y(), -0.5 * mg, kClosedFormTol * mg);
  EXPECT_NEAR(*required_mu(pb.contacts[0], (*line.particular)[0]), 0.0, kClosedFormTol);
  MuStar ms = mu_star(pb, line);
  ASSERT_TRUE(ms.factor);
  EXPECT_EQ(*ms.factor, 0.0);
  EXPECT_NEAR(*ms.lambda, 0.0, kClosedFormTol * mg);
  // CoM between the feet: A's normal force would pull, and with both contacts at one height no
  // friction creates a moment to help: no μ* at all.
  tp.G = {0.5, 0.3};
  pb = to_problem(tp);
  line = force_line(pb);
  EXPECT_FALSE(required_mu(pb.contacts[0], (*line.particular)[0]));
  ms = mu_star(pb, line);
  EXPECT_FALSE(ms.factor);
  EXPECT_FALSE(in_equilibrium(pb, line));
}

TEST(StaticsDegenerate, ZeroFriction) {
  const double mg = 9.81;
  TestProblem tp;
  tp.c[0] = single({0, 0}, Vec2::UnitY(), 0.0);
  tp.c[1] = single({0.4, 0}, Vec2::UnitY(), 0.0);
  tp.G = {0.1, 0.2};
  tp.W = {0, -mg};
  // Flat ground: vertical forces only, λ = 0 exactly, support [x_A, x_B].
  StaticsProblem pb = to_problem(tp);
  ForceLine line = force_line(pb);
  LambdaInterval li = lambda_interval(pb, line);
  ASSERT_FALSE(li.empty);
  EXPECT_EQ(*li.lo, 0.0);
  EXPECT_EQ(*li.hi, 0.0);
  const SupportInterval si = support_interval(pb);
  ASSERT_FALSE(si.empty);
  EXPECT_NEAR(*si.lo, 0.0, kClosedFormTol);
  EXPECT_NEAR(*si.hi, 0.4, kClosedFormTol);
  EXPECT_EQ(*mu_star(pb, line).factor, 0.0);
  // Frictionless tilt: any rotation slides it.
  const CriticalTilt ct = critical_tilt(pb);
  EXPECT_TRUE(ct.in_equilibrium);
  EXPECT_EQ(*ct.up, 0.0);
  EXPECT_EQ(*ct.down, 0.0);
  // Frictionless slope: nothing at all.
  tp.c[0] = single({0, 0}, kPi / 2 + 0.2, 0.0);
  tp.c[1] = single({0.4, 0.4 * std::tan(0.2)}, kPi / 2 + 0.2, 0.0);
  pb = to_problem(tp);
  line = force_line(pb);
  EXPECT_TRUE(lambda_interval(pb, line).empty);
  EXPECT_TRUE(support_interval(pb).empty);
  EXPECT_FALSE(critical_tilt(pb).in_equilibrium);
  EXPECT_NEAR(*mu_star(pb, line).factor, std::tan(0.2), kClosedFormTol);
}

TEST(StaticsDegenerate, CoincidentContactPoints) {
  const double mg = 9.81;
  TestProblem tp;
  tp.c[0] = single({0, 0}, 60 * kDeg, 0.2);
  tp.c[1] = single({0, 0}, 120 * kDeg, 0.2, Feature::B_leg);
  tp.W = {0, -mg};
  // On the gravity line: frictionless normals meet the weight, N = mg/(2·cos 30°) each.
  tp.G = {0, 0.25};
  StaticsProblem pb = to_problem(tp);
  ForceLine line = force_line(pb);
  EXPECT_EQ(line.kind, ParticularKind::coincident);
  EXPECT_EQ(line.u, Vec2::Zero());
  EXPECT_TRUE(lambda_interval(pb, line).empty);
  EXPECT_TRUE(in_equilibrium(pb, line));
  MuStar ms = mu_star(pb, line);
  ASSERT_TRUE(ms.factor && ms.forces);
  EXPECT_EQ(*ms.factor, 0.0);
  EXPECT_FALSE(ms.lambda);
  const double N = mg / (2 * std::cos(30 * kDeg));
  EXPECT_NEAR(((*ms.forces)[0] - N * unit(60 * kDeg)).norm(), 0.0, kClosedFormTol * mg);
  EXPECT_NEAR(((*ms.forces)[1] - N * unit(120 * kDeg)).norm(), 0.0, kClosedFormTol * mg);
  EXPECT_LT(equilibrium_residual(pb, *ms.forces), kEquilibriumTol);
  SupportInterval si = support_interval(pb);
  ASSERT_FALSE(si.empty);
  EXPECT_EQ(*si.lo, 0.0);
  EXPECT_EQ(*si.hi, 0.0);
  // Both faces tilted the same way by 30°: μ* = tan 30°.
  tp.c[1] = single({0, 0}, 60 * kDeg, 0.2);
  pb = to_problem(tp);
  ms = mu_star(pb, force_line(pb));
  EXPECT_NEAR(*ms.factor, std::tan(30 * kDeg), kClosedFormTol);
  EXPECT_LT(equilibrium_residual(pb, *ms.forces), kEquilibriumTol);
  // Off the gravity line: no force pair balances the moment.
  tp.G = {0.1, 0.25};
  pb = to_problem(tp);
  line = force_line(pb);
  EXPECT_EQ(line.kind, ParticularKind::none);
  EXPECT_FALSE(line.particular);
  EXPECT_FALSE(mu_star(pb, line).factor);
  EXPECT_FALSE(in_equilibrium(pb, line));
  EXPECT_FALSE(critical_tilt(pb).in_equilibrium);
  // The support interval is the point itself, when the cones hold the weight there: at μ = 0.2
  // two faces tilted by 30° do not, at μ = 0.7 they do.
  si = support_interval(pb);
  EXPECT_TRUE(si.empty);
  tp.c[0].mu = tp.c[1].mu = 0.7;
  pb = to_problem(tp);
  si = support_interval(pb);
  ASSERT_FALSE(si.empty);
  EXPECT_EQ(*si.lo, 0.0);
  EXPECT_NEAR(*support_margin(si, 0.1), -0.1, kClosedFormTol);
}

// Two contacts δ apart hold G's moment with forces of about W·ℓ/δ. However close they come, every
// force solution reported balances to 10⁻⁹ of W: below 10⁻⁶ of ℓ they are one point (no lever:
// with G off the weight's line through them, nothing holds), above it the lever rule's forces.
TEST(StaticsDegenerate, ContactsTooCloseToBalanceInDoublesAreOnePoint) {
  const double mg = 9.81;
  TestProblem tp;
  tp.W = {0, -mg};
  tp.G = {0.1, 0.25};
  const double ell = std::hypot(0.1, 0.25);  // G's distance from the contacts
  int one_point = 0, lever = 0;
  for (double delta = 1e-13; delta < 0.05; delta *= 3) {
    // Foot A on the floor, the second contact δ to its left on a face tilted by 20°: the vertical
    // solution's shares are about ℓ/δ.
    tp.c[0] = single({0, 0}, kPi / 2, 0.9);
    tp.c[1] = single({-delta, 0}, kPi / 2 + 20 * kDeg, 0.9, Feature::A_leg);
    const StaticsProblem pb = to_problem(tp);
    const ForceLine line = force_line(pb);
    const MuStar ms = mu_star(pb, line);
    if (line.kind == ParticularKind::vertical) {
      EXPECT_LE(equilibrium_residual(pb, *line.particular), kEquilibriumTol) << delta;
    }
    if (ms.forces) {
      EXPECT_LE(equilibrium_residual(pb, *ms.forces), kEquilibriumTol) << delta;
    }
    const bool near = delta <= 1e-6 * ell;
    EXPECT_EQ(line.kind, near ? ParticularKind::none : ParticularKind::vertical) << delta;
    ++(near ? one_point : lever);
  }
  EXPECT_GT(one_point, 5);
  EXPECT_GT(lever, 5);
}

// A leg wedged in a crack: two walls facing each other, the second contact h above foot A and δ
// beside it, so the link is within δ/h of gravity's line and the lever rule's shares grow as ℓ/δ.
// Every force solution reported balances to 10⁻⁹ of W however small δ: to 10⁻⁶ of ℓ (G's larger
// distance from the contacts) the link counts as vertical (min_norm: no vertical solution, the
// along-link components split evenly), beyond it the lever rule. μ*, the wedge's friction, does
// not jump where the particular solution changes kind.
TEST(StaticsDegenerate, ALinkTooNearlyVerticalForTheLeverRuleHasNoVerticalSolution) {
  const double mg = 9.81, h = 0.01;
  TestProblem tp;
  tp.W = {0, -mg};
  tp.G = {0.125, 0.19};
  const double reach = std::hypot(0.125, 0.19);  // from foot A, the farther contact
  const double edge = 1e-6 * reach;
  std::vector<double> deltas = {edge * (1 - 1e-9), edge * (1 + 1e-9)};
  for (double delta = 1e-13; delta < 0.05 * h; delta *= 3) deltas.push_back(delta);
  std::sort(deltas.begin(), deltas.end());
  int vertical = 0, lever = 0;
  std::optional<double> last_mu;
  double last_delta = 0;
  for (const double delta : deltas) {
    tp.c[0] = single({0, 0}, 0.0, 1.0);                      // a wall facing +x
    tp.c[1] = single({delta, h}, kPi, 1.0, Feature::A_leg);  // the other facing −x
    const StaticsProblem pb = to_problem(tp);
    const ForceLine line = force_line(pb);
    const MuStar ms = mu_star(pb, line);
    ASSERT_TRUE(line.particular) << delta;
    EXPECT_LE(equilibrium_residual(pb, *line.particular), kEquilibriumTol) << delta;
    ASSERT_TRUE(ms.forces && ms.factor) << delta;
    EXPECT_LE(equilibrium_residual(pb, *ms.forces), kEquilibriumTol) << delta;
    const bool near = delta <= edge;
    EXPECT_EQ(line.kind, near ? ParticularKind::min_norm : ParticularKind::vertical) << delta;
    if (near) {
      const auto& F = *line.particular;
      EXPECT_NEAR(F[0].dot(line.u), F[1].dot(line.u), 1e-12 * mg) << delta;
    }
    ++(near ? vertical : lever);
    // μ* moves by about δ/h as δ grows: no jump where the kind changes.
    if (last_mu) {
      EXPECT_NEAR(*ms.factor, *last_mu, 10 * (delta - last_delta) / h + 1e-10) << delta;
    }
    last_mu = ms.factor;
    last_delta = delta;
  }
  EXPECT_GT(vertical, 5);
  EXPECT_GT(lever, 5);
}

// A leg lying along a sinusoid, touching it at its tip and 0.44 mm up its side, the two normals
// 8.5e-6 rad apart (a pose found by the property tests). The link runs along both faces, so the
// lever rule's pulling foot is lifted only by a squeeze of about N/(ε/2), and μ* is about 2/ε.
// With G 0.19 m beyond the tip the squeeze is 1e8·W; moving G toward the tip shrinks it. μ* and
// its least squeeze are reported wherever G is; its forces only up to 10⁶·W, beyond which doubles
// could not show them in equilibrium to 10⁻⁹ of W.
TEST(StaticsDegenerate, ForcesBeyondAMillionWeightsAreNotReported) {
  const double mg = 9.81;
  const Vec2 tip(-0.000244140625, -0.00016417051437597318);
  const Vec2 far_G(0.189039811, 0.054799328);
  TestProblem tp;
  tp.W = {0, -mg};
  tp.c[0] = single(tip, Vec2(-0.5580076678214105, 0.8298357925833943), 1.0);
  tp.c[1] = single({0.00012207023763201106, 8.208571028872023e-05},
                   Vec2(-0.5580147380831438, 0.8298310382734552), 1.0, Feature::A_leg);
  int shown = 0, not_shown = 0;
  for (double t = 1.0; t > 1e-4; t /= 2) {
    tp.G = tip + t * (far_G - tip);
    const StaticsProblem pb = to_problem(tp);
    const ForceLine line = force_line(pb);
    ASSERT_EQ(line.kind, ParticularKind::vertical) << t;
    const MuStar ms = mu_star(pb, line);
    ASSERT_TRUE(ms.factor && ms.lambda && ms.attained) << t;
    if (t == 1.0) {  // the squeeze's own closed form: μ* ≈ 2/ε, ε the angle between the normals
      const double eps = std::acos(tp.c[0].normals[0].dot(tp.c[1].normals[0]));
      EXPECT_NEAR(*ms.factor, 2 / eps, 0.01 * 2 / eps);
    }
    const std::array<Vec2, 2> at = forces_at(line, *ms.lambda);  // what would be shown
    const double largest = std::max(at[0].norm(), at[1].norm());
    if (ms.forces) {
      ++shown;
      EXPECT_LE(largest, 1e6 * mg) << t;
      EXPECT_LE(equilibrium_residual(pb, *ms.forces), kEquilibriumTol) << t;
    } else {
      ++not_shown;
      EXPECT_GT(largest, 1e6 * mg) << t;
    }
  }
  EXPECT_GT(shown, 2);
  EXPECT_GT(not_shown, 2);
}

// Foot A in the corner where a disc meets the ground, leg A standing against the disc: the disc's
// tangent at its foot is vertical, so with leg B shorter the nose comes down on leg A itself at
// β = 0 (B's tip is still 2 cm above the ground, the next disc a metre away). The second contact
// is foot A's own point (docs/model.md §8): equilibrium only with G above it.
TEST(StaticsDegenerate, LegATangentToADiscAtItsOwnFootHasNoLever) {
  for (const double along : {0.0, -0.15}) {  // G at x = 0.1 (off the point), at x = −0.05 (on it)
    ModelSpec spec;
    spec.robot.spine_length = 0.30;
    spec.robot.leg_lengths = {0.12, 0.10};
    spec.robot.com_offset = {along, 0.0};
    spec.terrain = CylindersSpec{0.05, 1.0, {}};
    const Model model = compile(spec);
    Workspace ws;
    const Pose pose = rest_pose(model, ws, -0.05);
    ASSERT_EQ(pose.status, PoseStatus::ok);
    EXPECT_EQ(pose.pitch, 0.0);
    EXPECT_EQ(pose.contacts[1].feature, Feature::A_leg);
    ASSERT_EQ(pose.contacts[1].point_W, pose.contacts[0].point_W);
    EXPECT_NEAR(pose.com_W.x(), 0.1 + along, kClosedFormTol);
    const Statics st = statics(model, pose);
    EXPECT_FALSE(st.vertical_defined);
    EXPECT_FALSE(st.vertical_mu_required);
    if (along == 0.0) {
      EXPECT_EQ(st.particular_kind, ParticularKind::none);
      EXPECT_FALSE(st.feasible);
      EXPECT_FALSE(st.mu_star);
      EXPECT_FALSE(st.mu_star_forces);
      EXPECT_NE(one_point_note(st.particular_kind).find("misses"), std::string_view::npos);
    } else {
      // The weight's line through the corner, whose cone holds the weight frictionless.
      EXPECT_EQ(st.particular_kind, ParticularKind::coincident);
      EXPECT_TRUE(st.feasible);
      ASSERT_TRUE(st.mu_star && st.mu_star_forces);
      EXPECT_EQ((*st.mu_star)[0], 0.0);
      EXPECT_LT(equilibrium_residual(statics_problem(model, pose, st.mu), *st.mu_star_forces),
                kEquilibriumTol);
      EXPECT_NE(one_point_note(st.particular_kind).find("passes"), std::string_view::npos);
    }
  }
  EXPECT_TRUE(one_point_note(ParticularKind::vertical).empty());
  EXPECT_TRUE(one_point_note(ParticularKind::min_norm).empty());
}

TEST(StaticsDegenerate, CornerContacts) {
  // Foot A in a concave corner (floor, wall on its left), foot B on the floor, same height.
  const double mg = 9.81, mu = 0.25;
  TestProblem tp;
  tp.c[0] = {{0, 0}, {Vec2::UnitY(), Vec2::UnitX()}, mu};
  tp.c[1] = single({0.5, 0}, Vec2::UnitY(), mu, Feature::B_tip);
  tp.G = {0.2, 0.3};
  tp.W = {0, -mg};
  const StaticsProblem pb = to_problem(tp);
  const ForceLine line = force_line(pb);
  const double R_A = mg * 0.3 / 0.5, R_B = mg - R_A;
  // F_A = (λ, R_A) is in the corner's hull iff λ ≥ −μ·R_A; F_B = (−λ, R_B) iff |λ| ≤ μ·R_B.
  const LambdaInterval li = lambda_interval(pb, line);
  ASSERT_FALSE(li.empty);
  EXPECT_NEAR(*li.lo, std::max(-mu * R_A, -mu * R_B), kClosedFormTol * mg);
  EXPECT_NEAR(*li.hi, mu * R_B, kClosedFormTol * mg);
  // μ* = 0: vertical forces, the corner holding A on its floor face.
  const MuStar ms = mu_star(pb, line);
  EXPECT_EQ(*ms.factor, 0.0);
  EXPECT_NEAR(*ms.lambda, 0.0, kClosedFormTol * mg);
  EXPECT_EQ(*required_mu(pb.contacts[0], Vec2(0.3, 1)), 0.0);
  // A wider box: both feet in corners with walls outside them: any squeeze λ ≥ 0 at μ = 0.
  TestProblem box = tp;
  box.c[1] = {{0.5, 0}, {Vec2::UnitY(), -Vec2::UnitX()}, 0.0};
  box.c[0].mu = 0.0;
  const StaticsProblem pbox = to_problem(box);
  const LambdaInterval lb = lambda_interval(pbox, force_line(pbox));
  ASSERT_FALSE(lb.empty);
  EXPECT_EQ(*lb.lo, 0.0);
  EXPECT_FALSE(lb.hi);  // unbounded: the walls take any squeeze
  const MuStar mb = mu_star(pbox, force_line(pbox));
  EXPECT_EQ(*mb.factor, 0.0);
  EXPECT_EQ(*mb.lambda, 0.0);  // the least squeeze
  // Support interval of the box: the CoM may be anywhere between the feet (and no further).
  const SupportInterval sb = support_interval(pbox);
  EXPECT_NEAR(*sb.lo, 0.0, kClosedFormTol);
  EXPECT_NEAR(*sb.hi, 0.5, kClosedFormTol);
}

TEST(StaticsDegenerate, WedgedBetweenWallsNeedsUnboundedSqueeze) {
  // Both feet against facing vertical walls at one height: friction carries the weight, so the
  // squeeze must grow as μ falls: λ ≥ max(R_A, R_B)/μ, open above; μ* = 0 is never reached.
  const double mg = 9.81, mu = 0.4;
  TestProblem tp;
  tp.c[0] = single({0, 0}, Vec2::UnitX(), mu);
  tp.c[1] = single({0.5, 0}, -Vec2::UnitX(), mu, Feature::B_tip);
  tp.G = {0.1, 0.2};
  tp.W = {0, -mg};
  const StaticsProblem pb = to_problem(tp);
  const ForceLine line = force_line(pb);
  const double R_A = mg * 0.4 / 0.5, R_B = mg - R_A;
  const LambdaInterval li = lambda_interval(pb, line);
  ASSERT_FALSE(li.empty);
  EXPECT_NEAR(*li.lo, std::max(R_A, R_B) / mu, kClosedFormTol * mg);
  EXPECT_FALSE(li.hi);
  const MuStar ms = mu_star(pb, line);
  ASSERT_TRUE(ms.factor);
  EXPECT_EQ(*ms.factor, 0.0);
  EXPECT_FALSE(ms.attained);
  EXPECT_FALSE(ms.lambda);
  EXPECT_FALSE(ms.forces);
  // With enough squeeze friction makes any moment: the CoM may be anywhere.
  const SupportInterval si = support_interval(pb);
  ASSERT_FALSE(si.empty);
  EXPECT_FALSE(si.lo || si.hi);
  EXPECT_EQ(*support_margin(si, 0.1), kInf);
  // The LP agrees: feasible at any small μ, not at μ = 0.
  EXPECT_TRUE(lp_feasible(tp, {1e-6, 1e-6}, tp.W));
  EXPECT_FALSE(lp_feasible(tp, {0.0, 0.0}, tp.W));
}

TEST(StaticsDegenerate, SelfLockingVertexCarriesAnything) {
  // Foot A jammed in a V with faces at ±80° (normals at 10° and 170°); B on the floor.
  const double mg = 9.81;
  TestProblem tp;
  tp.c[0] = {{0, 0}, {unit(10 * kDeg), unit(170 * kDeg)}, 0.3};
  tp.c[1] = single({0.5, 0}, kPi / 2, 0.3, Feature::B_tip);
  tp.G = {0.8, 0.2};  // beyond B: A must pull down
  tp.W = {0, -mg};
  const StaticsProblem pb = to_problem(tp);
  ASSERT_EQ(contact_cone(pb.contacts[0]).shape, ConeShape::plane);  // 0.3 > cot 80° = 0.176
  const ForceLine line = force_line(pb);
  const double R_B = mg * 0.8 / 0.5;
  const LambdaInterval li = lambda_interval(pb, line);
  ASSERT_FALSE(li.empty);  // only B constrains: |λ| ≤ μ·R_B
  EXPECT_NEAR(*li.lo, -0.3 * R_B, kClosedFormTol * mg);
  EXPECT_NEAR(*li.hi, 0.3 * R_B, kClosedFormTol * mg);
  // μ* is where A turns self-locking, cot 80°: just above it A holds the pull, at it A cannot.
  const MuStar ms = mu_star(pb, line);
  ASSERT_TRUE(ms.factor);
  EXPECT_NEAR(*ms.factor, 1 / std::tan(80 * kDeg), kClosedFormTol);
  EXPECT_FALSE(ms.attained);
  EXPECT_TRUE(lp_feasible(tp, scaled({1, 1}, *ms.factor * (1 + kProbe)), tp.W));
  EXPECT_FALSE(lp_feasible(tp, scaled({1, 1}, *ms.factor * (1 - kProbe)), tp.W));
}

TEST(StaticsDegenerate, AtTheSelfLockingFactorAVertexHoldsOnlyItsHalfPlane) {
  // The V above, its faces at ±(90° − a) for a from 5° to 15°: A turns self-locking at μ_A = tan a,
  // just as its cone's edges turn parallel to the line of equilibria, so several events of μ*'s
  // scan are one, computed to rounding. At μ* itself A's cone is exactly the upper half-plane,
  // which cannot pull down: μ* is not attained, whichever way those events round. With equal
  // coefficients the factor is μ; with B's coefficient 1.5 times A's, the factor scales them.
  const double mg = 9.81;
  int n = 0;
  for (const double ratio : {1.0, 1.5}) {
    for (double a = 5 * kDeg; a <= 15 * kDeg; a += 0.0137 * kDeg, ++n) {
      TestProblem tp;
      tp.c[0] = {{0, 0}, {unit(a), unit(kPi - a)}, 0.3};
      tp.c[1] = single({0.5, 0}, kPi / 2, 0.3 * ratio, Feature::B_tip);
      tp.G = {0.8, 0.2};
      tp.W = {0, -mg};
      const StaticsProblem pb = to_problem(tp);
      const MuStar ms = mu_star(pb, force_line(pb));
      ASSERT_TRUE(ms.factor) << a / kDeg;
      EXPECT_NEAR(ms.mu->at(0), std::tan(a), kClosedFormTol) << a / kDeg << " ratio " << ratio;
      EXPECT_FALSE(ms.attained) << a / kDeg << " ratio " << ratio;
      EXPECT_FALSE(ms.forces) << a / kDeg << " ratio " << ratio;
    }
  }
  EXPECT_GT(n, 1400);
}

TEST(StaticsLegs, FeaturesSayWhichLegCarriesTheForce) {
  Model model = make_model(0.3, 0.1, 0.1, 0.0, 1.0, {0.5, 0.5});
  Pose pose = placed_pose(model.robot, {0, 0}, 0.0);
  const double mg = model.weight();
  // Foot A on the floor, the spine's middle resting on a step edge at the CoM's x.
  pose.contacts = {tip_contact(Feature::A_tip, pose.feet_W[0], Vec2::UnitY()),
                   tip_contact(Feature::spine, Vec2(0.1, 0.1), Vec2::UnitY())};
  pose.com_W = Vec2(0.05, 0.12);
  Statics st = statics(model, pose);
  ASSERT_TRUE(st.legs);
  // Vertical forces (μ* = 0): R_A = mg·(0.1 − 0.05)/0.1; leg B touches nothing.
  EXPECT_NEAR((*st.legs)[0].axial, mg * 0.5, kClosedFormTol * mg);
  EXPECT_NEAR((*st.legs)[0].lateral, 0.0, kClosedFormTol * mg);
  EXPECT_NEAR((*st.legs)[0].hip_moment, 0.0, kClosedFormTol * mg);
  EXPECT_EQ((*st.legs)[1].axial, 0.0);
  EXPECT_EQ((*st.legs)[1].hip_moment, 0.0);
  // Leg A's side touching as the second contact: leg A carries both forces, leg B nothing.
  pose.contacts[1] = tip_contact(Feature::A_leg, Vec2(0.1, 0.1), Vec2::UnitY());
  st = statics(model, pose);
  EXPECT_NEAR((*st.legs)[0].axial, mg, kClosedFormTol * mg);
  // Hip moment of the side force (0, mg/2) at (0.1, 0.1) about H1 = (0, 0.1): 0.1·mg/2.
  EXPECT_NEAR((*st.legs)[0].hip_moment, 0.1 * mg / 2, kClosedFormTol * mg);
  EXPECT_EQ((*st.legs)[1].axial, 0.0);
  // A lateral load by hand: pitch 90° makes x_b = world y, y_b = −world x.
  const LegLoad l = leg_load(Vec2(3, 4), Vec2(1, 0), Vec2(0, 0), kPi / 2);
  EXPECT_NEAR(l.lateral, 4.0, kClosedFormTol);
  EXPECT_NEAR(l.axial, -3.0, kClosedFormTol);
  EXPECT_NEAR(l.hip_moment, 4.0, kClosedFormTol);
  EXPECT_EQ(leg_of(Feature::spine), std::nullopt);
  EXPECT_EQ(*leg_of(Feature::B_leg), kFootB);
}

TEST(StaticsModel, RejectsMisuse) {
  Model model = make_model(0.3, 0.1, 0.1, 0.0, 1.0, {0.5, 0.5});
  Pose pose;
  EXPECT_THROW((void)statics(model, pose), std::invalid_argument);
  pose = placed_pose(model.robot, {0, 0}, 0.0);
  pose.contacts = {tip_contact(Feature::A_tip, pose.feet_W[0], Vec2::UnitY()),
                   tip_contact(Feature::B_tip, pose.feet_W[1], Vec2::UnitY())};
  EXPECT_THROW((void)statics(model, pose,
                             StaticsOptions{.mu = std::array<double, 2>{-0.1, 0.5}, .parts = {}}),
               std::invalid_argument);
  EXPECT_NO_THROW((void)statics(model, pose));
}

// ---------------------------------------------------------------------------------------------
// Random problems against the exact LP

double uniform(std::mt19937_64& rng, double a, double b) {
  return std::uniform_real_distribution<double>(a, b)(rng);
}

TestContact random_contact(std::mt19937_64& rng, const Vec2& p) {
  TestContact tc;
  tc.p = p;
  const double kind = uniform(rng, 0, 1);
  if (kind < 0.6) {
    tc.normals = {unit(kPi / 2 + uniform(rng, -1.3, 1.3))};
  } else if (kind < 0.95) {
    const double mid = kPi / 2 + uniform(rng, -0.8, 0.8), delta = uniform(rng, 0.15, 2.7);
    tc.normals = {unit(mid - delta / 2), unit(mid + delta / 2)};
    if (uniform(rng, 0, 1) < 0.5) std::swap(tc.normals[0], tc.normals[1]);
  } else {
    tc.normals = {unit(-kPi / 2 + uniform(rng, -1.0, 1.0))};  // pointing down
  }
  return tc;
}

TestProblem random_problem(std::mt19937_64& rng) {
  TestProblem tp;
  const Vec2 p_A(uniform(rng, -1, 1), uniform(rng, -0.5, 0.5));
  const Vec2 p_B = p_A + uniform(rng, 0.15, 1.0) * unit(uniform(rng, -1.0, 1.0));
  tp.c[0] = random_contact(rng, p_A);
  tp.c[1] = random_contact(rng, p_B);
  tp.c[1].feature = Feature::B_tip;
  tp.G = p_A + uniform(rng, -0.3, 1.3) * (p_B - p_A) + Vec2(0, uniform(rng, -0.2, 0.6));
  tp.W = Vec2(0, -9.81 * uniform(rng, 0.5, 3.0));
  const auto mu = [&] { return uniform(rng, 0, 1) < 0.1 ? 0.0 : uniform(rng, 0.05, 1.2); };
  tp.c[0].mu = mu();
  tp.c[1].mu = uniform(rng, 0, 1) < 0.35 ? mu() : tp.c[0].mu;
  return tp;
}

/// The LP's λ interval at the given coefficients: empty, or ends with ±∞ where unbounded.
struct LpInterval {
  bool empty = true;
  double lo = -kInf, hi = kInf;
};
LpInterval lp_interval(const TestProblem& tp, std::array<double, 2> mu) {
  LpInterval r;
  const LpResult lo = exact_lp(tp, mu, tp.W, Objective::lambda, false);
  if (lo.status == GLP_NOFEAS) return r;
  r.empty = false;
  if (lo.status == GLP_OPT) r.lo = lo.value;
  const LpResult hi = exact_lp(tp, mu, tp.W, Objective::lambda, true);
  if (hi.status == GLP_OPT) r.hi = hi.value;
  return r;
}

void expect_end(const std::optional<double>& lib, double lp, double unit, const char* what,
                int trial) {
  if (std::isinf(lp)) {
    EXPECT_FALSE(lib) << what << " should be open, trial " << trial;
  } else {
    ASSERT_TRUE(lib) << what << " should be " << lp << ", trial " << trial;
    EXPECT_NEAR(*lib, lp, kLpTol * scale_of(lp, unit)) << what << ", trial " << trial;
  }
}

/// The random problems both LP tests run over (the same ones).
constexpr int kRandomTrials = 10000;
constexpr std::uint64_t kRandomSeed = 20240611;

TEST(StaticsRandom, LambdaIntervalAndMuStarAgreeWithAnExactLp) {
  std::mt19937_64 rng(kRandomSeed);
  int feasible = 0, infeasible = 0, no_mu_star = 0, mu_star_zero = 0, unattained = 0,
      open_interval = 0, vertex = 0, self_locking = 0;
  constexpr int kTrials = kRandomTrials;
  for (int trial = 0; trial < kTrials; ++trial) {
    const TestProblem tp = random_problem(rng);
    const StaticsProblem pb = to_problem(tp);
    const ForceLine line = force_line(pb);
    ASSERT_EQ(line.kind, ParticularKind::vertical);
    const double mg = -tp.W.y();
    vertex += tp.c[0].normals.size() + tp.c[1].normals.size() > 2;
    for (int i = 0; i < 2; ++i)
      self_locking += contact_cone(pb.contacts[i]).shape == ConeShape::plane;

    // The vertical solution is the seed's lever rule.
    const auto lever = lever_rule(tp);
    for (int i = 0; i < 2; ++i)
      EXPECT_NEAR(((*line.particular)[i] - lever[i]).norm(), 0.0, kLpTol * mg);
    EXPECT_LT(equilibrium_residual(pb, *line.particular), kEquilibriumTol);

    // λ interval at the configured friction.
    const LambdaInterval li = lambda_interval(pb, line);
    const LpInterval lpi = lp_interval(tp, mus(tp));
    ASSERT_EQ(li.empty, lpi.empty) << "trial " << trial;
    EXPECT_EQ(in_equilibrium(pb, line), !lpi.empty);
    if (!li.empty) {
      ++feasible;
      open_interval += !li.lo || !li.hi;
      expect_end(li.lo, lpi.lo, mg, "lambda_lo", trial);
      expect_end(li.hi, lpi.hi, mg, "lambda_hi", trial);
      for (const auto& end : {li.lo, li.hi})
        if (end) {
          EXPECT_LT(equilibrium_residual(pb, forces_at(line, *end)), kEquilibriumTol);
        }
    } else {
      ++infeasible;
    }

    // μ*: the LP is feasible just above it and infeasible just below.
    const MuStar ms = mu_star(pb, line);
    const std::array<double, 2> base =
        tp.c[0].mu == tp.c[1].mu ? std::array<double, 2>{1, 1} : mus(tp);
    if (!ms.factor) {
      ++no_mu_star;
      EXPECT_FALSE(lp_feasible(tp, scaled(base, 1e6), tp.W)) << "trial " << trial;
      EXPECT_TRUE(li.empty);
    } else {
      const double k = *ms.factor;
      mu_star_zero += k == 0;
      const double above = k * (1 + kProbe) + kProbeFloor, below = k * (1 - kProbe) - kProbeFloor;
      EXPECT_TRUE(lp_feasible(tp, scaled(base, above), tp.W)) << "mu* " << k << " trial " << trial;
      if (below >= 0) {
        EXPECT_FALSE(lp_feasible(tp, scaled(base, below), tp.W))
            << "mu* " << k << " trial " << trial;
      }
      // Equilibrium at the configured friction exactly when its factor is at least μ*.
      const double configured = tp.c[0].mu == tp.c[1].mu ? tp.c[0].mu : 1.0;
      if (k < configured * (1 - kProbe) - kProbeFloor) {
        EXPECT_FALSE(li.empty) << "trial " << trial;
      }
      if (k > configured * (1 + kProbe) + kProbeFloor) {
        EXPECT_TRUE(li.empty) << "trial " << trial;
      }
      unattained += !ms.attained;
      if (ms.attained) {
        ASSERT_TRUE(ms.lambda && ms.forces);
        EXPECT_LT(equilibrium_residual(pb, *ms.forces), kEquilibriumTol);
        for (int i = 0; i < 2; ++i) {
          // A frictionless contact's cone does not widen with k: allow it the rounding of F⁰ + λ·u.
          const double mu_i = std::max(base[i] * above, kRoundingMu);
          EXPECT_TRUE(lp_force_admissible(tp.c[i], mu_i, (*ms.forces)[i])) << "trial " << trial;
        }
        // The least squeeze: at μ* = 0 the LP's own interval there, clamped to 0; above zero the
        // interval just above μ* shrinks to the one point.
        const LpInterval at0 = k == 0 ? lp_interval(tp, {0.0, 0.0}) : LpInterval{};
        const LpInterval at = at0.empty ? lp_interval(tp, scaled(base, above)) : at0;
        if (!at0.empty) {
          EXPECT_NEAR(*ms.lambda, std::clamp(0.0, at.lo, at.hi), kLpTol * scale_of(*ms.lambda, mg))
              << trial;
        } else {
          ASSERT_FALSE(at.empty);
          EXPECT_GE(*ms.lambda, at.lo - kLpTol * scale_of(at.lo, mg)) << "trial " << trial;
          EXPECT_LE(*ms.lambda, at.hi + kLpTol * scale_of(at.hi, mg)) << "trial " << trial;
        }
      }
    }
  }
  // Every branch is exercised.
  for (const auto& [key, n] : {std::pair{"feasible", feasible},
                               {"infeasible", infeasible},
                               {"no_mu_star", no_mu_star},
                               {"mu_star_zero", mu_star_zero},
                               {"unattained", unattained},
                               {"open_interval", open_interval},
                               {"vertex", vertex},
                               {"self_locking", self_locking}})
    RecordProperty(key, n);
  EXPECT_GT(feasible, kTrials / 10);
  EXPECT_GT(infeasible, kTrials / 10);
  EXPECT_GT(no_mu_star, kTrials / 50);
  EXPECT_GT(mu_star_zero, kTrials / 100);
  EXPECT_GT(unattained, kTrials / 1000);
  EXPECT_GT(open_interval, kTrials / 200);
  EXPECT_GT(vertex, kTrials / 5);
  EXPECT_GT(self_locking, kTrials / 100);
}

TEST(StaticsRandom, SupportIntervalAndCriticalTiltAgreeWithAnExactLp) {
  std::mt19937_64 rng(kRandomSeed);
  int tilt_edges = 0, tilt_null = 0, open_support = 0, supported = 0;
  constexpr int kTrials = kRandomTrials;
  for (int trial = 0; trial < kTrials; ++trial) {
    const TestProblem tp = random_problem(rng);
    const StaticsProblem pb = to_problem(tp);
    const LambdaInterval li = lambda_interval(pb, force_line(pb));

    // Support interval: the LP's least and greatest x_G.
    const SupportInterval si = support_interval(pb);
    const LpResult xlo = exact_lp(tp, mus(tp), tp.W, Objective::com_x, false);
    ASSERT_EQ(si.empty, xlo.status == GLP_NOFEAS) << "trial " << trial;
    if (!si.empty) {
      const LpResult xhi = exact_lp(tp, mus(tp), tp.W, Objective::com_x, true);
      ++supported;
      open_support += !si.lo || !si.hi;
      expect_end(si.lo, xlo.status == GLP_UNBND ? -kInf : xlo.value, 1.0, "support lo", trial);
      expect_end(si.hi, xhi.status == GLP_UNBND ? kInf : xhi.value, 1.0, "support hi", trial);
      const auto margin = support_margin(si, tp.G.x());
      EXPECT_EQ(*margin >= 0, !li.empty) << "trial " << trial;
    }

    // Critical tilt: just inside each edge the LP is feasible, just outside it is not; a null edge
    // stays feasible up to π/2 (feasible directions form a convex cone, so in between too).
    const CriticalTilt ct = critical_tilt(pb);
    EXPECT_EQ(ct.in_equilibrium, !li.empty) << "trial " << trial;
    if (ct.in_equilibrium) {
      for (int side = 0; side < 2; ++side) {
        const auto& edge = side == 0 ? ct.up : ct.down;
        const double sign = side == 0 ? -1.0 : 1.0;  // up turns gravity clockwise
        if (!edge) {
          ++tilt_null;
          EXPECT_TRUE(lp_feasible(tp, mus(tp), rotate(tp.W, sign * kPi / 2))) << "trial " << trial;
          continue;
        }
        ++tilt_edges;
        const double in = *edge * (1 - kProbe) - kProbeFloor,
                     out = *edge * (1 + kProbe) + kProbeFloor;
        if (in > 0) {
          EXPECT_TRUE(lp_feasible(tp, mus(tp), rotate(tp.W, sign * in))) << "trial " << trial;
        }
        EXPECT_FALSE(lp_feasible(tp, mus(tp), rotate(tp.W, sign * out))) << "trial " << trial;
      }
    }
  }
  // Every branch is exercised.
  for (const auto& [key, n] : {std::pair{"supported", supported},
                               {"open_support", open_support},
                               {"tilt_edges", tilt_edges},
                               {"tilt_null", tilt_null}})
    RecordProperty(key, n);
  EXPECT_GT(supported, kTrials / 5);
  EXPECT_GT(tilt_edges, kTrials / 10);
  EXPECT_GT(tilt_null, kTrials / 200);
  EXPECT_GT(open_support, kTrials / 200);
}

TEST(StaticsRandom, MoreFrictionNeverLosesEquilibrium) {
  std::mt19937_64 rng(7);
  for (int trial = 0; trial < 10000; ++trial) {
    TestProblem tp = random_problem(rng);
    const std::array<double, 2> base = {uniform(rng, 0.2, 1.0), uniform(rng, 0.2, 1.0)};
    LambdaInterval prev;
    std::optional<SupportInterval> prev_support;
    for (double k : {0.0, 0.05, 0.1, 0.2, 0.4, 0.8, 1.6, 3.2, 10.0}) {
      tp.c[0].mu = k * base[0], tp.c[1].mu = k * base[1];
      const StaticsProblem pb = to_problem(tp);
      const LambdaInterval li = lambda_interval(pb, force_line(pb));
      if (!prev.empty) {
        ASSERT_FALSE(li.empty) << "trial " << trial << " k " << k;
        // The interval only widens (within rounding of its ends).
        const double mg = -tp.W.y();
        if (prev.lo) {
          EXPECT_TRUE(!li.lo || *li.lo <= *prev.lo + kLpTol * scale_of(*prev.lo, mg)) << trial;
        } else {
          EXPECT_FALSE(li.lo) << trial;
        }
        if (prev.hi) {
          EXPECT_TRUE(!li.hi || *li.hi >= *prev.hi - kLpTol * scale_of(*prev.hi, mg)) << trial;
        } else {
          EXPECT_FALSE(li.hi) << trial;
        }
      }
      const SupportInterval si = support_interval(pb);
      if (prev_support) {
        ASSERT_FALSE(si.empty);
        if (prev_support->lo) {
          EXPECT_TRUE(!si.lo || *si.lo <= *prev_support->lo + kLpTol);
        }
        if (prev_support->hi) {
          EXPECT_TRUE(!si.hi || *si.hi >= *prev_support->hi - kLpTol);
        }
      }
      if (!si.empty) prev_support = si;
      prev = li;
    }
  }
}

// μ* decided two ways: the crossing of the two contacts' required coefficients along the line, in
// closed form for contacts on one face each, and the scan of the factor's events, for any cones.
// Where the crossing decides, both give the same μ*, λ and forces.
TEST(StaticsRandom, MuStarCrossingAgreesWithTheEventScan) {
  std::mt19937_64 rng(kRandomSeed + 1);
  int decided = 0, one_face = 0;
  for (int trial = 0; trial < kRandomTrials; ++trial) {
    const TestProblem tp = random_problem(rng);
    const StaticsProblem pb = to_problem(tp);
    const ForceLine line = force_line(pb);
    const auto cs = statics_detail::lambda_constraints(pb, line, statics_detail::mu_star_base(pb));
    if (!cs.one_normal[0] || !cs.one_normal[1]) continue;
    ++one_face;
    const auto crossing = statics_detail::mu_star_crossing(line, cs);
    if (!crossing) continue;
    ++decided;
    const MuStar scan = statics_detail::mu_star_scan(line, cs);
    ASSERT_TRUE(scan.factor && crossing->factor) << "trial " << trial;
    EXPECT_NEAR(*crossing->factor, *scan.factor, kLpTol * scale_of(*scan.factor, 1.0))
        << "trial " << trial;
    ASSERT_EQ(crossing->attained, scan.attained) << "trial " << trial;
    const double mg = -tp.W.y();
    EXPECT_NEAR(*crossing->lambda, *scan.lambda, kLpTol * scale_of(*scan.lambda, mg))
        << "trial " << trial;
    EXPECT_LT(equilibrium_residual(pb, *crossing->forces), kEquilibriumTol) << "trial " << trial;
  }
  RecordProperty("one_face", one_face);
  RecordProperty("decided", decided);
  // Most problems on two faces are decided in closed form.
  EXPECT_GT(decided, one_face / 2);
}

// The support interval of two pointed cones decided two ways: from the vertices of the polygon of
// balancing pairs in closed form, and by double description. Both give the same ends. Every other
// problem has both contacts on one face, as on a slope: the two cones' edges are parallel.
TEST(StaticsRandom, SupportIntervalOfPointedConesAgreesWithTheRays) {
  std::mt19937_64 rng(kRandomSeed + 2);
  int pointed = 0, open = 0, empty = 0;
  for (int trial = 0; trial < kRandomTrials; ++trial) {
    TestProblem tp = random_problem(rng);
    if (trial % 2) tp.c[1].normals = tp.c[0].normals, tp.c[1].mu = tp.c[0].mu;
    const StaticsProblem pb = to_problem(tp);
    const auto cones = statics_detail::cones_of(pb);
    if (cones[0].shape != ConeShape::pointed || cones[1].shape != ConeShape::pointed) continue;
    ++pointed;
    const auto closed = statics_detail::support_interval_pointed(pb, cones);
    const SupportInterval rays = statics_detail::support_interval_rays(pb, cones);
    ASSERT_EQ(closed.empty, rays.empty) << "trial " << trial;
    empty += rays.empty;
    open += !rays.empty && (!rays.lo || !rays.hi);
    for (const auto& [got, want] : {std::pair{closed.lo, rays.lo}, std::pair{closed.hi, rays.hi}}) {
      ASSERT_EQ(got.has_value(), want.has_value()) << "trial " << trial;
      if (want) {
        EXPECT_NEAR(*got, *want, kLpTol * scale_of(*want, 1.0)) << "trial " << trial;
      }
    }
  }
  RecordProperty("pointed", pointed);
  RecordProperty("open", open);
  RecordProperty("empty", empty);
  EXPECT_GT(pointed, kRandomTrials / 2);
  EXPECT_GT(open, pointed / 100);
  EXPECT_GT(empty, pointed / 100);
}

}  // namespace
}  // namespace footing
