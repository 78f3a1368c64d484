// Stage `dynamics` (docs/model.md §5): the pose along B's branch with exact derivatives (the one
// kinematics, pose/kinematics.hpp), the 3×3 Newton–Euler system while sliding, and the checks of
// a simulation's settings. The hybrid simulation itself is in simulation.cpp.
#include "footing/dynamics.hpp"

#include <Eigen/Dense>
#include <cmath>

#include "footing/error.hpp"
#include "numeric/text.hpp"
#include "pose/kinematics.hpp"

namespace footing {
namespace {

constexpr double kMaxSteps = 1e9;    // steps of max_step up to t_end, at most
constexpr double kMaxSamples = 1e7;  // samples up to t_end, at most

Vec2 tangent_of(const Jet& j) { return Vec2(1.0, j.dh).normalized(); }

void finite_positive(const char* field, double v) {
  if (!(std::isfinite(v) && v > 0))
    throw SpecError(field, numeric::shortest(v), "must be a finite number > 0");
}
void finite_non_negative(const char* field, double v) {
  if (!(std::isfinite(v) && v >= 0))
    throw SpecError(field, numeric::shortest(v), "must be a finite number >= 0");
}
void finite_number(const char* field, double v) {
  if (!std::isfinite(v)) throw SpecError(field, numeric::shortest(v), "must be a finite number");
}

}  // namespace

std::optional<Kinematics> branch_kinematics(const Model& m, double q, double pitch_guess,
                                            std::vector<Piece>& scratch) {
  const Robot& r = m.robot;
  const auto tip = kinematics::tip_B_on_terrain(*m.terrain, r, q, pitch_guess, scratch);
  if (!tip) return std::nullopt;
  const Vec2 g = rotate(r.com_B() - r.tip_B(kFootA), tip->pitch);
  const kinematics::Partials F = kinematics::point_on_curve(tip->jet_A, tip->jet_B, tip->w);
  const PoseDerivatives d = kinematics::along_q(tip->jet_A, F, g, tip->w);
  Kinematics k;
  k.q = q;
  k.pitch = tip->pitch;
  k.p_A = {q, tip->jet_A.h};
  k.p_B = k.p_A + tip->w;
  k.com = k.p_A + g;
  k.t_A = tangent_of(tip->jet_A);
  k.t_B = tangent_of(tip->jet_B);
  k.n_A = perp(k.t_A);
  k.n_B = perp(k.t_B);
  k.F_beta = F.b;
  k.dpitch = d.dpitch;
  k.d2pitch = d.d2pitch;
  k.dp_A = d.dfoot_A;
  k.dcom = d.dcom;
  k.d2com = d.d2com;
  k.dp_B = d.dcontact_B;
  return k;
}

std::optional<Kinematics> branch_kinematics(const Model& m, double q, double pitch_guess) {
  std::vector<Piece> scratch;
  return branch_kinematics(m, q, pitch_guess, scratch);
}

double generalized_mass(const Model& m, const Kinematics& k) {
  return m.robot.mass() * k.dcom.squaredNorm() + m.robot.inertia() * k.dpitch * k.dpitch;
}

std::array<int, 2> slip_signs(const Kinematics& k, double v) {
  const auto sgn = [](double x) { return x > 0 ? 1 : (x < 0 ? -1 : 0); };
  return {sgn(k.t_A.dot(k.dp_A) * v), sgn(k.t_B.dot(k.dp_B) * v)};
}

Sliding sliding_dynamics(const Model& m, const Kinematics& k, double v, std::array<int, 2> slip) {
  const Robot& r = m.robot;
  const double mass = r.mass(), I = r.inertia();
  const Vec2 d_A = k.n_A - r.mu_kinetic(kFootA) * slip[0] * k.t_A;
  const Vec2 d_B = k.n_B - r.mu_kinetic(kFootB) * slip[1] * k.t_B;
  const Vec2 rA = k.p_A - k.com, rB = k.p_B - k.com;
  Eigen::Matrix3d A;
  A << mass * k.dcom.x(), -d_A.x(), -d_B.x(), mass * k.dcom.y(), -d_A.y(), -d_B.y(), I * k.dpitch,
      -cross(rA, d_A), -cross(rB, d_B);
  const Eigen::Vector3d b(-mass * k.d2com.x() * v * v, -m.weight() - mass * k.d2com.y() * v * v,
                          -I * k.d2pitch * v * v);
  Sliding s;
  const Eigen::FullPivLU<Eigen::Matrix3d> lu(A);
  if (!lu.isInvertible()) return s;
  const Eigen::Vector3d x = lu.solve(b);
  s.qdd = x[0];
  s.normal = {x[1], x[2]};
  s.solvable = std::isfinite(x[0]) && std::isfinite(x[1]) && std::isfinite(x[2]);
  return s;
}

std::string_view to_string(EventKind k) {
  switch (k) {
    case EventKind::stop:
      return "stop";
    case EventKind::stick:
      return "stick";
    case EventKind::slide:
      return "slide";
    case EventKind::lift_off:
      return "lift_off";
    case EventKind::jump:
      return "jump";
    case EventKind::vertex:
      return "vertex";
    case EventKind::terrain_end:
      return "terrain_end";
    case EventKind::painleve:
      return "painleve";
    case EventKind::end_time:
      return "end_time";
  }
  return "?";
}

std::string_view to_string(SimulationStatus s) {
  switch (s) {
    case SimulationStatus::completed:
      return "completed";
    case SimulationStatus::lift_off:
      return "lift_off";
    case SimulationStatus::jump:
      return "jump";
    case SimulationStatus::vertex:
      return "vertex";
    case SimulationStatus::terrain_end:
      return "terrain_end";
    case SimulationStatus::painleve:
      return "painleve";
    case SimulationStatus::too_many_stops:
      return "too_many_stops";
    case SimulationStatus::no_pose:
      return "no_pose";
  }
  return "?";
}

void DynamicsOptions::validate() const {
  finite_positive("dynamics.rtol", rtol);
  finite_positive("dynamics.atol", atol);
  finite_positive("dynamics.max_step", max_step);
  finite_positive("dynamics.event_tol", event_tol);
  if (!(max_stops >= 0))
    throw SpecError("dynamics.max_stops", numeric::text(max_stops), "must be >= 0");
}

void validate_simulation(double q0, double v0, double t_end, double sample_every,
                         const DynamicsOptions& o) {
  o.validate();
  finite_number("q0", q0);
  finite_number("v0", v0);  // NaN would read as at rest
  finite_non_negative("t_end", t_end);
  finite_non_negative("sample_every", sample_every);
  // Beyond these a run would not end in reasonable time or memory; with t_end + max_step ==
  // t_end it would not move at all.
  if (t_end / o.max_step > kMaxSteps)
    throw SpecError(
        "t_end", numeric::shortest(t_end),
        numeric::text("must be <= ", numeric::general(kMaxSteps * o.max_step, 6), " s: at most ",
                      numeric::general(kMaxSteps, 6),
                      " steps of dynamics.max_step = ", numeric::general(o.max_step, 6), " s"));
  if (sample_every > 0 && t_end / sample_every > kMaxSamples)
    throw SpecError("sample_every", numeric::shortest(sample_every),
                    numeric::text("must be 0 or >= ", numeric::general(t_end / kMaxSamples, 6),
                                  " s: at most ", numeric::general(kMaxSamples, 6),
                                  " samples up to t_end = ", numeric::general(t_end, 6), " s"));
}

}  // namespace footing
