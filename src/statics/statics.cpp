// Stage `statics`: the problem of a pose, leg loads, residuals and the report (docs/model.md §4,
// §8).
#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "statics/detail.hpp"

namespace footing {

StaticsProblem statics_problem(const Model& model, const Pose& pose, std::array<double, 2> mu) {
  if (pose.status != PoseStatus::ok)
    throw std::invalid_argument("statics: the pose has no contacts (" + describe(pose) + ")");
  for (int i = 0; i < 2; ++i)
    if (!(mu[i] >= 0) || !std::isfinite(mu[i]))
      throw std::invalid_argument("statics: friction coefficient mu[" + std::to_string(i) +
                                  "] = " + std::to_string(mu[i]) + " must be a finite number >= 0");
  StaticsProblem pb;
  for (int i = 0; i < 2; ++i) pb.contacts[i] = friction_contact(pose.contacts[i], mu[i]);
  pb.com_W = pose.com_W;
  pb.weight_W = Vec2(0.0, -model.weight());
  return pb;
}

double equilibrium_residual(const StaticsProblem& pb, const std::array<Vec2, 2>& F) {
  const Vec2 r_A = pb.contacts[0].point_W - pb.com_W, r_B = pb.contacts[1].point_W - pb.com_W;
  const double W = pb.weight_W.norm();
  double ell = std::max({r_A.norm(), r_B.norm(), (r_B - r_A).norm()});
  if (ell == 0) ell = 1.0;
  const double force = (F[0] + F[1] + pb.weight_W).norm() / W;
  const double moment = std::abs(cross(r_A, F[0]) + cross(r_B, F[1])) / (W * ell);
  return std::max(force, moment);
}

LegLoad statics_detail::leg_load(const Vec2& F, const Vec2& p, const Vec2& H, const Vec2& x_b) {
  const Vec2 y_b = perp(x_b);
  return {F.dot(y_b), F.dot(x_b), cross(p - H, F)};
}

LegLoad leg_load(const Vec2& F, const Vec2& p, const Vec2& H, double pitch) {
  return statics_detail::leg_load(F, p, H, unit(pitch));
}

std::optional<Foot> leg_of(Feature f) {
  switch (f) {
    case Feature::A_tip:
    case Feature::A_leg:
      return kFootA;
    case Feature::B_tip:
    case Feature::B_leg:
      return kFootB;
    case Feature::spine:
      return std::nullopt;
  }
  return std::nullopt;
}

std::string_view one_point_note(ParticularKind kind) {
  switch (kind) {
    case ParticularKind::coincident:
      return "the second contact is foot A's own point: no contact force has a lever about it; "
             "the weight's line passes through it";
    case ParticularKind::none:
      return "the second contact is foot A's own point: no contact force has a lever about it "
             "and the weight's line misses it, so no friction holds";
    case ParticularKind::vertical:
    case ParticularKind::min_norm:
      break;
  }
  return {};
}

std::string_view no_vertical_requirement(const Statics& s) {
  if (!s.vertical_defined)
    return "there is no vertical solution: the two contacts share an x (to 10⁻⁶ of their distance "
           "from G)";
  if (!s.vertical_mu_required)
    return "no friction holds the vertical solution: a foot would have to pull, or has no normal "
           "force";
  return {};
}

Statics statics(const Model& model, const Pose& pose, const StaticsOptions& options) {
  Statics s;
  s.mu = options.mu
             ? *options.mu
             : std::array<double, 2>{model.robot.mu_static(kFootA), model.robot.mu_static(kFootB)};
  const StaticsProblem pb = statics_problem(model, pose, s.mu);
  s.per_foot = s.mu[0] != s.mu[1];

  const ForceLine line = force_line(pb);
  s.particular_kind = line.kind;
  s.u = line.u;
  s.particular = line.particular;
  s.vertical_defined = line.kind == ParticularKind::vertical;
  if (s.vertical_defined) {
    for (int i = 0; i < 2; ++i)
      s.vertical_contact_mu[i] = required_mu(pb.contacts[i], (*line.particular)[i]);
    if (s.vertical_contact_mu[0] && s.vertical_contact_mu[1])
      s.vertical_mu_required = std::max(*s.vertical_contact_mu[0], *s.vertical_contact_mu[1]);
  }

  // Leg loads read the μ* solution and the critical tilt reads feasibility: each asks for its
  // input too.
  const StaticsParts& want = options.parts;
  const bool want_mu_star = want.mu_star || want.leg_loads;
  const bool want_interval = want.lambda_interval || want.critical_tilt;

  // μ* and the λ interval read the same cone constraints: built once.
  const bool has_line =
      line.kind == ParticularKind::vertical || line.kind == ParticularKind::min_norm;
  const auto cs =
      has_line && (want_mu_star || want_interval)
          ? statics_detail::lambda_constraints(pb, line, statics_detail::mu_star_base(pb))
          : statics_detail::LambdaConstraints{};
  if (want_mu_star) {
    const MuStar ms = has_line ? statics_detail::mu_star(line, cs) : mu_star(pb, line);
    s.mu_star_factor = ms.factor;
    s.mu_star = ms.mu;
    s.mu_star_attained = ms.attained;
    s.lambda_at_mu_star = ms.lambda;
    s.mu_star_forces = ms.forces;
  }

  if (want_interval) {
    const LambdaInterval li =
        has_line ? statics_detail::lambda_interval(cs, statics_detail::configured_factor(pb))
                 : LambdaInterval{};
    s.interval_empty = li.empty;
    s.lambda_lo = li.lo;
    s.lambda_hi = li.hi;
    s.feasible = line.kind == ParticularKind::coincident ? in_equilibrium(pb, line) : !li.empty;
  }

  const bool want_cones = want.support || (want.critical_tilt && s.feasible);
  const std::array<ContactCone, 2> cones =
      want_cones ? statics_detail::cones_of(pb) : std::array<ContactCone, 2>{};
  if (want.support) {
    const SupportInterval si = statics_detail::support_interval(pb, cones);
    if (!si.empty) s.support_interval = si;
    s.margin = support_margin(si, pb.com_W.dot(si.axis_W));
  }

  if (want.leg_loads && s.mu_star_forces) {
    std::array<LegLoad, 2> legs{};
    // The body's x axis, along the spine from hip A to hip B: unit(pitch) without trigonometry.
    const Vec2 x_b = (pose.hips_W[kFootB] - pose.hips_W[kFootA]).normalized();
    for (int i = 0; i < 2; ++i) {
      const auto leg = leg_of(pose.contacts[i].feature);
      if (!leg) continue;  // the spine carries its force itself
      const LegLoad l = statics_detail::leg_load((*s.mu_star_forces)[i], pose.contacts[i].point_W,
                                                 pose.hips_W[*leg], x_b);
      legs[*leg].axial += l.axial, legs[*leg].lateral += l.lateral,
          legs[*leg].hip_moment += l.hip_moment;
    }
    s.legs = legs;
  }

  if (want.critical_tilt && s.feasible) {
    const CriticalTilt tilt = statics_detail::critical_tilt(pb, cones);
    // At the edge of equilibrium the two exact tests may disagree by rounding: no room either way.
    s.critical_tilt_down = tilt.in_equilibrium ? tilt.down : std::optional<double>(0.0);
    s.critical_tilt_up = tilt.in_equilibrium ? tilt.up : std::optional<double>(0.0);
  }
  return s;
}

}  // namespace footing
