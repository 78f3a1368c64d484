#include "footing/robot.hpp"

#include <algorithm>
#include <cmath>

#include "footing/error.hpp"
#include "footing/model.hpp"
#include "numeric/text.hpp"
#include "robot/validate.hpp"

namespace footing {

SpecError::SpecError(std::string field, std::string value, std::string rule)
    : std::runtime_error(numeric::text(field, " = ", value, ": ", rule)),
      field_(std::move(field)),
      value_(std::move(value)),
      rule_(std::move(rule)) {}

namespace validate {

void finite(std::string_view field, double v) {
  if (!std::isfinite(v))
    throw SpecError(std::string(field), numeric::shortest(v), "must be a finite number");
}
void positive(std::string_view field, double v) {
  finite(field, v);
  if (!(v > 0)) throw SpecError(std::string(field), numeric::shortest(v), "must be > 0");
}
void non_negative(std::string_view field, double v) {
  finite(field, v);
  if (!(v >= 0)) throw SpecError(std::string(field), numeric::shortest(v), "must be >= 0");
}
void in_open(std::string_view field, double v, double lo, double hi, std::string_view what) {
  finite(field, v);
  if (!(v > lo && v < hi))
    throw SpecError(std::string(field), numeric::shortest(v), std::string(what));
}

}  // namespace validate

Robot compile(const RobotSpec& s) {
  using namespace validate;
  positive("robot.spine_length", s.spine_length);
  positive("robot.mass", s.mass);
  for (int i = 0; i < 2; ++i) {
    const auto idx = [&](std::string_view f) { return numeric::text("robot.", f, "[", i, "]"); };
    // The field's name is formatted only for a value that breaks its rule: a planner compiles a
    // robot per pair of leg lengths it tries.
    const auto check = [&](auto rule, bool holds, std::string_view f, double v) {
      if (!holds) rule(idx(f), v);
    };
    const auto is_positive = [](double v) { return std::isfinite(v) && v > 0; };
    const auto is_non_negative = [](double v) { return std::isfinite(v) && v >= 0; };
    check(positive, is_positive(s.leg_min[i]), "leg_min", s.leg_min[i]);
    check(positive, is_positive(s.leg_max[i]), "leg_max", s.leg_max[i]);
    if (s.leg_max[i] < s.leg_min[i])
      throw SpecError(idx("leg_max"), numeric::shortest(s.leg_max[i]),
                      numeric::text("must be >= robot.leg_min[", i, "] = ", s.leg_min[i]));
    check(positive, is_positive(s.leg_lengths[i]), "leg_lengths", s.leg_lengths[i]);
    if (s.leg_lengths[i] < s.leg_min[i] || s.leg_lengths[i] > s.leg_max[i])
      throw SpecError(idx("leg_lengths"), numeric::shortest(s.leg_lengths[i]),
                      numeric::text("must be within the leg's limits [", s.leg_min[i], ", ",
                                    s.leg_max[i], "]"));
    check(non_negative, is_non_negative(s.mu_static[i]), "friction.static", s.mu_static[i]);
    check(non_negative, is_non_negative(s.mu_kinetic[i]), "friction.kinetic", s.mu_kinetic[i]);
    if (s.mu_kinetic[i] > s.mu_static[i])
      throw SpecError(idx("friction.kinetic"), numeric::shortest(s.mu_kinetic[i]),
                      numeric::text("must be <= the static coefficient ", s.mu_static[i]));
    check(finite, std::isfinite(s.com_offset[i]), "com_offset", s.com_offset[i]);
  }
  if (s.inertia) non_negative("robot.inertia", *s.inertia);

  Robot r;
  r.spec_ = s;
  r.spine_length_ = s.spine_length;
  r.mass_ = s.mass;
  r.inertia_ = s.inertia ? *s.inertia : s.mass * s.spine_length * s.spine_length / 12.0;
  r.leg_lengths_ = s.leg_lengths;
  r.mu_static_ = s.mu_static;
  r.mu_kinetic_ = s.mu_kinetic;
  r.com_B_ = Vec2(s.com_offset[0], s.com_offset[1]);
  const double dl = s.leg_lengths[1] - s.leg_lengths[0];
  r.tip_distance_ = std::hypot(s.spine_length, dl);
  r.link_angle_ = std::atan2(-dl, s.spine_length);
  const Vec2 a = r.tip_B(kFootA);
  auto& f = r.from_tip_A_;
  f.hip_A = r.hip_B(kFootA) - a, f.hip_B = r.hip_B(kFootB) - a, f.tip_B = r.tip_B(kFootB) - a,
  f.com = r.com_B() - a;
  f.angle = {angle_of(f.hip_A), angle_of(f.hip_B), angle_of(f.tip_B)};
  f.distance = {f.hip_A.norm(), f.hip_B.norm(), f.tip_B.norm()};
  const std::array<Segment, 3> segments = {Segment{Vec2::Zero(), f.hip_A},
                                           Segment{f.hip_A, f.hip_B}, Segment{f.hip_B, f.tip_B}};
  for (int k = 0; k < 3; ++k) {
    f.reach[k] = {distance(segments[k], Vec2::Zero()),
                  std::max(segments[k].a.norm(), segments[k].b.norm())};
    // A segment off the pivot spans under a half-turn of polar angles, between its ends'; leg A
    // runs from the pivot, all of it at hip A's angle.
    const Vec2 u = (k == 0 ? segments[k].b : segments[k].a).normalized(),
               v = segments[k].b.normalized();
    const Vec2 mid = (u + v).normalized();
    f.directions[k] = {mid, u.dot(mid), std::abs(cross(u, mid))};
    const Vec2 along = segments[k].b - segments[k].a;
    f.line_length[k] = along.norm();
    f.line_direction[k] = along / f.line_length[k];
    f.line_angle[k] = angle_of(f.line_direction[k]);
    f.line_offset[k] = perp(f.line_direction[k]).dot(segments[k].a);
  }
  return r;
}

Model compile(const ModelSpec& spec) {
  validate::positive("gravity", spec.gravity);
  Model m{compile(spec.robot), compile(spec.terrain), spec.gravity};
  return m;
}

}  // namespace footing
