// The planar helpers (include/footing/geometry.hpp): polar_angle against std::atan2, its
// conventions at zeros and infinities, and the angles built on it.
#include "footing/geometry.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>
#include <random>

namespace footing {
namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kInf = std::numeric_limits<double>::infinity();
// polar_angle rounds twice (the ratio, then ±π or π/2 added) where atan2 rounds once.
constexpr double kUlps = 2.0;

double ulp(double x) { return std::nextafter(std::abs(x), kInf) - std::abs(x); }

TEST(PolarAngle, AgreesWithAtan2ToTwoUlpsInEveryOctant) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> mantissa(-1.0, 1.0);
  std::uniform_int_distribution<int> exponent(-30, 30);
  for (int i = 0; i < 200000; ++i) {
    const double y = std::ldexp(mantissa(rng), exponent(rng)), x = std::ldexp(mantissa(rng), exponent(rng));
    const double want = std::atan2(y, x), got = polar_angle(y, x);
    ASSERT_LE(std::abs(got - want), kUlps * ulp(want)) << "y = " << y << ", x = " << x;
  }
}

TEST(PolarAngle, KeepsAtan2sConventionsOnTheAxesAndAtInfinity) {
  // On the axes and the diagonals the result is the correctly rounded angle itself.
  const double cases[][2] = {{0.0, 1.0},  {-0.0, 1.0}, {0.0, -1.0}, {-0.0, -1.0}, {1.0, 0.0},
                             {-1.0, 0.0}, {1.0, -0.0}, {0.0, 0.0},  {-0.0, 0.0}, {0.0, -0.0},
                             {-0.0, -0.0}, {1.0, 1.0}, {-2.0, -2.0}, {kInf, 1.0}, {1.0, -kInf},
                             {kInf, kInf}, {-kInf, -kInf}, {3.0, kInf}};
  for (const auto& [y, x] : cases) {
    const double want = std::atan2(y, x), got = polar_angle(y, x);
    EXPECT_EQ(got, want) << "y = " << y << ", x = " << x;
    EXPECT_EQ(std::signbit(got), std::signbit(want)) << "y = " << y << ", x = " << x;
  }
  EXPECT_TRUE(std::isnan(polar_angle(std::nan(""), 1.0)));
  EXPECT_TRUE(std::isnan(polar_angle(1.0, std::nan(""))));
}

TEST(PolarAngle, AnglesOfTurnedVectorsAreTheTurns) {
  // angle_between(a, R(θ)a) = θ and Rotation(θ).angle() = θ for θ in (−π, π), to rounding.
  constexpr double kTurnTol = 2e-15;  // rad, four ulps of π: the turned vector is rounded too
  const Vec2 a(0.6, -0.8);
  for (int k = -99; k <= 99; ++k) {
    const double theta = kPi * k / 100.0;
    EXPECT_NEAR(angle_between(a, Rotation(theta)(a)), theta, kTurnTol) << theta;
    EXPECT_NEAR(Rotation(theta).angle(), theta, kTurnTol) << theta;
    EXPECT_NEAR(angle_of(unit(theta)), theta, kTurnTol) << theta;
  }
}

}  // namespace
}  // namespace footing
