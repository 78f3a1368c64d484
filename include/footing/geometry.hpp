// Small planar value types and free functions shared by every module.
// Notation (docs/notation.md): suffix _W for world-frame quantities, _B for body frame.
#pragma once

#include <Eigen/Core>
#include <array>
#include <cmath>
#include <numbers>

namespace footing {

/// A point or vector in the plane, metres (or newtons, for forces).
using Vec2 = Eigen::Vector2d;

/// z-component of the planar cross product a × b.
inline double cross(const Vec2& a, const Vec2& b) { return a.x() * b.y() - a.y() * b.x(); }

/// a rotated counter-clockwise by 90°.
inline Vec2 perp(const Vec2& a) { return {-a.y(), a.x()}; }

/// The unit vector at angle `angle` (rad) from world x, counter-clockwise.
inline Vec2 unit(double angle) { return {std::cos(angle), std::sin(angle)}; }

/// a rotated counter-clockwise by `angle` (rad).
inline Vec2 rotate(const Vec2& a, double angle) {
  const double c = std::cos(angle), s = std::sin(angle);
  return {c * a.x() - s * a.y(), s * a.x() + c * a.y()};
}

/// atan2(y, x), rad, as one arctangent of a ratio in [−1, 1] plus a multiple of π/2: here that
/// is about twice as fast as std::atan2 and agrees with it to an ulp or two. Non-finite and
/// zero arguments go to std::atan2, whose conventions (signed zeros, ±π) it keeps.
inline double polar_angle(double y, double x) {
  constexpr double pi = std::numbers::pi, half_pi = pi / 2;
  const double ax = std::abs(x), ay = std::abs(y);
  if (!(ax < HUGE_VAL && ay < HUGE_VAL) || (ax == 0 && ay == 0)) return std::atan2(y, x);
  if (ay <= ax) {
    const double t = std::atan(y / x);
    if (x > 0) return t;
    return std::signbit(y) ? t - pi : t + pi;
  }
  return (y > 0 ? half_pi : -half_pi) - std::atan(x / y);
}

/// A rotation by a fixed angle, its cosine and sine computed once for many vectors.
struct Rotation {
  double c = 1.0, s = 0.0;
  explicit Rotation(double angle) : c(std::cos(angle)), s(std::sin(angle)) {}
  /// The rotation taking unit vector `from` to unit vector `to`, without trigonometry.
  static Rotation between(const Vec2& from, const Vec2& to) {
    return {from.dot(to), cross(from, to)};
  }
  Vec2 operator()(const Vec2& a) const { return {c * a.x() - s * a.y(), s * a.x() + c * a.y()}; }
  Vec2 inverse(const Vec2& a) const { return {c * a.x() + s * a.y(), -s * a.x() + c * a.y()}; }
  double angle() const { return polar_angle(s, c); }

 private:
  Rotation(double cosine, double sine) : c(cosine), s(sine) {}
};

/// Angle of a vector, rad, in (−π, π].
inline double angle_of(const Vec2& a) { return polar_angle(a.y(), a.x()); }

/// The angle that turns direction a onto direction b, rad, in (−π, π]: one arctangent.
inline double angle_between(const Vec2& a, const Vec2& b) {
  return polar_angle(cross(a, b), a.dot(b));
}

/// `angle` moved by a multiple of 2π into [centre − π, centre + π).
inline double wrap_near(double angle, double centre) {
  // A product, not a quotient: the turn count differs only where the angle is a half-turn from
  // the centre to rounding, where either end of the range is as good.
  constexpr double two_pi = 2.0 * std::numbers::pi, turns_per_rad = 1.0 / two_pi;
  return angle - two_pi * std::floor((angle - centre + std::numbers::pi) * turns_per_rad);
}

/// A straight segment from a to b.
struct Segment {
  Vec2 a, b;
};

/// Closest point to p on segment s.
inline Vec2 closest_point(const Segment& s, const Vec2& p) {
  const Vec2 d = s.b - s.a;
  const double len2 = d.squaredNorm();
  if (len2 == 0.0) return s.a;
  double t = (p - s.a).dot(d) / len2;
  t = t < 0.0 ? 0.0 : (t > 1.0 ? 1.0 : t);
  return s.a + t * d;
}

/// Euclidean distance between point p and segment s.
inline double distance(const Segment& s, const Vec2& p) { return (closest_point(s, p) - p).norm(); }

}  // namespace footing
