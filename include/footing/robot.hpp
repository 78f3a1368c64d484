// The robot (docs/model.md §1): a rigid spine with two telescoping legs mounted perpendicular to
// it.
#pragma once

#include <array>
#include <optional>
#include <utility>

#include "footing/geometry.hpp"

namespace footing {

/// Index of a foot: A is the rear foot (leg 1), B the front foot (leg 2).
enum Foot : int { kFootA = 0, kFootB = 1 };

/// Editable description of the robot, SI units. Validated by compile().
struct RobotSpec {
  double spine_length = 0.30;                     ///< Ls, m, hip H1 to hip H2
  std::array<double, 2> leg_lengths{0.10, 0.12};  ///< L1 (foot A), L2 (foot B), m
  std::array<double, 2> leg_min{0.01, 0.01};      ///< shortest leg length per leg, m
  std::array<double, 2> leg_max{1.0, 1.0};        ///< longest leg length per leg, m
  double mass = 1.0;                              ///< m, kg
  std::array<double, 2> com_offset{
      0.0, 0.0};                  ///< G in the body frame: along x_b, along y_b (the seed's d), m
  std::optional<double> inertia;  ///< I_G about G, kg·m²; default m·Ls²/12
  std::array<double, 2> mu_static{0.6, 0.6};  ///< static friction coefficient per foot
  /// Kinetic friction coefficient per foot; a foot without one: min(kDefaultMuKinetic, its μ_s).
  std::array<std::optional<double>, 2> mu_kinetic{};
};

/// The kinetic friction coefficient of a foot whose spec gives none, where its μ_s is no smaller.
inline constexpr double kDefaultMuKinetic = 0.5;

/// The kinetic coefficients compile() takes from `spec`: each foot's own, or where it has none
/// min(kDefaultMuKinetic, its μ_s) (so that μ_k ≤ μ_s).
std::array<double, 2> kinetic_friction(const RobotSpec& spec);

/// A validated, immutable robot. Body frame: origin at the spine's middle, x_b towards the nose,
/// y_b the spine normal away from the feet (docs/model.md §1).
class Robot {
 public:
  double spine_length() const { return spine_length_; }
  double leg_length(Foot f) const { return leg_lengths_[f]; }
  double mass() const { return mass_; }
  double inertia() const { return inertia_; }
  double mu_static(Foot f) const { return mu_static_[f]; }
  double mu_kinetic(Foot f) const { return mu_kinetic_[f]; }
  /// True when both feet have the same static coefficient (reported as one number).
  bool uniform_friction() const { return mu_static_[0] == mu_static_[1]; }

  /// Body-frame points (m).
  Vec2 hip_B(Foot f) const { return {f == kFootA ? -spine_length_ / 2 : spine_length_ / 2, 0.0}; }
  Vec2 tip_B(Foot f) const { return hip_B(f) - Vec2(0.0, leg_lengths_[f]); }
  Vec2 com_B() const { return com_B_; }

  /// L_AB: the fixed distance between the two tips, m.
  double tip_distance() const { return tip_distance_; }
  /// γ: body-frame angle of the virtual link A→B, rad; its world angle is β + γ.
  double link_angle() const { return link_angle_; }

  /// Hip A, hip B, tip B and the CoM seen from tip A, the pivot of every rest pose, in the body
  /// frame (m), with the polar angles of the first three (rad): fixed, so computed once.
  struct FromTipA {
    Vec2 hip_A, hip_B, tip_B, com;
    std::array<double, 3> angle;     ///< of hip_A (π/2: the legs stand square), hip_B, tip_B
    std::array<double, 3> distance;  ///< of hip_A, hip_B and tip_B from tip A, m
    /// The least and greatest distance from tip A of the points of leg A, the spine and leg B.
    std::array<std::pair<double, double>, 3> reach;
    /// The polar angles of the points of leg A, the spine and leg B: within the turn
    /// (cos_half, sin_half), under a quarter, of the unit direction mid.
    struct Directions {
      Vec2 mid;
      double cos_half, sin_half;
    };
    std::array<Directions, 3> directions;
    /// Each segment's polar angle as a line, from its first point to its second: leg A up from
    /// tip A, the spine towards the nose, leg B down to its tip.
    std::array<double, 3> line_angle;
    /// Each segment's unit direction along that line, its length, m, and the line's signed
    /// offset from tip A along the direction turned a quarter-turn counter-clockwise, m.
    std::array<Vec2, 3> line_direction;
    std::array<double, 3> line_length, line_offset;
  };
  const FromTipA& from_tip_A() const { return from_tip_A_; }

  const RobotSpec& spec() const { return spec_; }

 private:
  friend Robot compile(const RobotSpec&);
  RobotSpec spec_;
  double spine_length_ = 0, mass_ = 0, inertia_ = 0, tip_distance_ = 0, link_angle_ = 0;
  std::array<double, 2> leg_lengths_{}, mu_static_{}, mu_kinetic_{};
  Vec2 com_B_ = Vec2::Zero();
  FromTipA from_tip_A_{};
};

/// Validates every field (throws SpecError naming it) and returns the immutable robot.
Robot compile(const RobotSpec& spec);

}  // namespace footing
