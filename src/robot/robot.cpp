#include "footing/robot.hpp"

#include <algorithm>
#include <cmath>
#include <optional>
#include <string>
#include <type_traits>
#include <variant>

#include "footing/error.hpp"
#include "footing/model.hpp"
#include "numeric/text.hpp"
#include "robot/validate.hpp"

namespace footing {
namespace {

// Limits that keep one pose's work bounded (docs/cli.md, "Limits").
constexpr double kComOffsetSizes = 10;                   // |com_offset| per component, robot sizes
constexpr double kPeriodsWithinReach = 1e4;              // terrain periods across ±reach of foot A
constexpr double kGravityMin = 1e-6, kGravityMax = 1e6;  // m/s²

}  // namespace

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

std::array<double, 2> kinetic_friction(const RobotSpec& s) {
  std::array<double, 2> mu_k{};
  for (int i = 0; i < 2; ++i)
    mu_k[i] = s.mu_kinetic[i].value_or(std::min(kDefaultMuKinetic, s.mu_static[i]));
  return mu_k;
}

Robot compile(const RobotSpec& s) {
  using namespace validate;
  const std::array<double, 2> mu_k = kinetic_friction(s);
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
    check(non_negative, is_non_negative(mu_k[i]), "friction.kinetic", mu_k[i]);
    if (mu_k[i] > s.mu_static[i])
      throw SpecError(idx("friction.kinetic"), numeric::shortest(mu_k[i]),
                      numeric::text("must be <= the static coefficient ", s.mu_static[i]));
    check(finite, std::isfinite(s.com_offset[i]), "com_offset", s.com_offset[i]);
  }
  if (s.inertia) non_negative("robot.inertia", *s.inertia);
  // A centre of mass lies within the hull of the robot's mass: far beyond the robot it is a typo,
  // and the drawings, which frame it, would span that far.
  const double size = s.spine_length + std::max(s.leg_lengths[0], s.leg_lengths[1]);
  for (int i = 0; i < 2; ++i)
    if (std::abs(s.com_offset[i]) > kComOffsetSizes * size)
      throw SpecError(
          numeric::text("robot.com_offset[", i, "]"), numeric::shortest(s.com_offset[i]),
          numeric::text("must be within ", kComOffsetSizes,
                        " times the robot's size (spine_length + the longer leg = ", size,
                        " m) of the spine's middle"));

  Robot r;
  r.spec_ = s;
  r.spine_length_ = s.spine_length;
  r.mass_ = s.mass;
  r.inertia_ = s.inertia ? *s.inertia : s.mass * s.spine_length * s.spine_length / 12.0;
  r.leg_lengths_ = s.leg_lengths;
  r.mu_static_ = s.mu_static;
  r.mu_kinetic_ = mu_k;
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

namespace {

// The farthest of the hips, tip B and G from foot A, m.
double reach_of(const Robot& r) {
  const auto& rho = r.from_tip_A().distance;
  return std::max({rho[0], rho[1], rho[2], r.from_tip_A().com.norm()});
}

// The terrain's detail across the robot's reach, which bounds the work of one pose (the terrain
// detail limit of docs/cli.md): the periods of a periodic terrain within ±reach of foot A, and
// for the Fourier zig-zag those of its highest harmonic. Refused on the terrain's key when the
// terrain is too fine even for the default robot, on the robot's longest dimension otherwise.
void check_detail_within_reach(const Robot& r, const TerrainSpec& spec) {
  const double reach = reach_of(r);
  struct Period {
    std::string field;
    double value, length;
    std::string what;
  };
  const std::optional<Period> p = std::visit(
      [](const auto& t) -> std::optional<Period> {
        using T = std::decay_t<decltype(t)>;
        if constexpr (std::is_same_v<T, ZigzagSpec>)
          return Period{"terrain.half_base", t.half_base, 2 * t.half_base + t.gap,
                        "its period 2·half_base + gap"};
        else if constexpr (std::is_same_v<T, ZigzagFourierSpec>)
          return Period{"terrain.harmonics", static_cast<double>(t.harmonics),
                        (2 * t.half_base + t.gap) / t.harmonics,
                        "the period of its highest harmonic (2·half_base + gap)/harmonics"};
        else if constexpr (std::is_same_v<T, SinusoidSpec>)
          return Period{"terrain.period", t.period, t.period, "its period"};
        else if constexpr (std::is_same_v<T, CylindersSpec>)
          return t.discs.empty() ? std::optional<Period>(Period{"terrain.radius", t.radius,
                                                                2 * t.radius + t.gap,
                                                                "its period 2·radius + gap"})
                                 : std::nullopt;
        else
          return std::nullopt;
      },
      spec);
  if (!p) return;
  const double periods = 2 * reach / p->length;
  if (periods <= kPeriodsWithinReach) return;
  static const double default_reach = reach_of(compile(RobotSpec{}));
  if (2 * default_reach / p->length > kPeriodsWithinReach)
    throw SpecError(
        p->field, numeric::shortest(p->value),
        numeric::text("the terrain repeats ", numeric::general(periods, 3),
                      " times across the robot's reach (2 × ", numeric::general(reach, 6),
                      " m) at ", p->what, " = ", numeric::general(p->length, 6), " m; at most ",
                      kPeriodsWithinReach, " (the terrain detail limit, docs/cli.md)"));
  // The robot's dimension that sets most of its reach names the key.
  const RobotSpec& s = r.spec();
  std::string field = "robot.spine_length";
  double value = s.spine_length;
  for (int i = 0; i < 2; ++i) {
    if (s.leg_lengths[i] > std::abs(value))
      field = numeric::text("robot.leg_lengths[", i, "]"), value = s.leg_lengths[i];
    if (std::abs(s.com_offset[i]) > std::abs(value))
      field = numeric::text("robot.com_offset[", i, "]"), value = s.com_offset[i];
  }
  throw SpecError(
      field, numeric::shortest(value),
      numeric::text("the robot's reach from foot A (2 × ", numeric::general(reach, 6),
                    " m, set by robot.spine_length, robot.leg_lengths and robot.com_offset) "
                    "spans ",
                    numeric::general(periods, 3), " periods of the terrain (", p->field, ": ",
                    p->what, " = ", numeric::general(p->length, 6), " m); at most ",
                    kPeriodsWithinReach, " (the terrain detail limit, docs/cli.md)"));
}

}  // namespace

Model compile(const ModelSpec& spec) {
  validate::positive("gravity", spec.gravity);
  // A normal number far from both ends of the doubles: the weight, its moments and the drawings'
  // scales stay finite and non-zero.
  if (!(spec.gravity >= kGravityMin && spec.gravity <= kGravityMax))
    throw SpecError("gravity", numeric::shortest(spec.gravity),
                    numeric::text("must be in [", kGravityMin, ", ", kGravityMax, "] m/s²"));
  Model m{compile(spec.robot), compile(spec.terrain), spec.gravity};
  check_detail_within_reach(m.robot, spec.terrain);
  return m;
}

}  // namespace footing
