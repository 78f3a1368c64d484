// The planar helpers (include/footing/geometry.hpp): polar_angle against std::atan2, its
// conventions at zeros and infinities, and the angles built on it; sin_cos (src/numeric) against
// long double's sinl and cosl (11 more bits), over its reduction's quadrants and their edges, small
// and large angles, and its fallback beyond kFastTrigLimit.
#include "footing/geometry.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <random>

#include "numeric/sin_cos.hpp"

namespace footing {
namespace {

using numeric::kFastTrigLimit;
using numeric::sin_cos;
using numeric::SinCos;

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
    const double y = std::ldexp(mantissa(rng), exponent(rng)),
                 x = std::ldexp(mantissa(rng), exponent(rng));
    const double want = std::atan2(y, x), got = polar_angle(y, x);
    ASSERT_LE(std::abs(got - want), kUlps * ulp(want)) << "y = " << y << ", x = " << x;
  }
}

TEST(PolarAngle, KeepsAtan2sConventionsOnTheAxesAndAtInfinity) {
  // On the axes and the diagonals the result is the correctly rounded angle itself.
  const double cases[][2] = {{0.0, 1.0},   {-0.0, 1.0},    {0.0, -1.0},  {-0.0, -1.0}, {1.0, 0.0},
                             {-1.0, 0.0},  {1.0, -0.0},    {0.0, 0.0},   {-0.0, 0.0},  {0.0, -0.0},
                             {-0.0, -0.0}, {1.0, 1.0},     {-2.0, -2.0}, {kInf, 1.0},  {1.0, -kInf},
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

// sin_cos: units in the last place of the exact value as a double (1.6 seen over 10⁷ angles).
constexpr double kTrigUlps = 2.0;

// |got − exact| in units of the last place of exact rounded to a double (the least normal's
// where it is smaller, so that zeros compare absolutely).
double trig_ulps(double got, long double exact) {
  const double e = static_cast<double>(exact);
  const double ulp =
      std::max(std::nextafter(std::abs(e), std::numeric_limits<double>::infinity()) - std::abs(e),
               std::numeric_limits<double>::denorm_min());
  return static_cast<double>(std::abs(static_cast<long double>(got) - exact)) / ulp;
}

void expect_close(double u) {
  const SinCos sc = sin_cos(u);
  const long double lu = u;  // the double u exactly
  EXPECT_LE(trig_ulps(sc.sin, std::sin(lu)), kTrigUlps) << "sin at u = " << u;
  EXPECT_LE(trig_ulps(sc.cos, std::cos(lu)), kTrigUlps) << "cos at u = " << u;
}

TEST(SinCos, WithinTwoUlpsOfLongDoubleOverManyAngles) {
  std::mt19937_64 rng(20261217);
  for (const double range : {1e-3, 1.0, 4.0, 50.0, 3e3, kFastTrigLimit}) {
    std::uniform_real_distribution<double> pick(-range, range);
    for (int i = 0; i < 20000; ++i) expect_close(pick(rng));
  }
}

TEST(SinCos, QuadrantEdgesAndMultiplesOfHalfPi) {
  // Where the reduction switches quadrant, and near k·π/2, where r is tiny and the cancellation
  // in u − k·π/2 would show a reduction that is not exact.
  constexpr double kHalfPi = std::numbers::pi / 2;
  for (int k = -2000; k <= 2000; ++k)
    for (const double off : {0.0, 1e-12, -1e-12, kHalfPi / 2, -kHalfPi / 2}) {
      const double u = k * kHalfPi + off;
      for (double v = u, n = 0; n < 3; ++n, v = std::nextafter(v, 1e300)) expect_close(v);
    }
  // Large k: still exact near a multiple.
  expect_close(60000 * kHalfPi);
  expect_close(63661 * kHalfPi);
}

TEST(SinCos, SmallAnglesZeroAndTheFallback) {
  for (const double u : {0.0, -0.0, 1e-300, 5e-324, 1e-8, -3e-5}) expect_close(u);
  EXPECT_EQ(sin_cos(0.0).sin, 0.0);
  EXPECT_EQ(sin_cos(0.0).cos, 1.0);
  // Beyond the limit, and non-finite: the library's own results.
  for (const double u : {kFastTrigLimit * 1.5, -1e9, 1e300}) {
    EXPECT_EQ(sin_cos(u).sin, std::sin(u));
    EXPECT_EQ(sin_cos(u).cos, std::cos(u));
  }
  EXPECT_TRUE(std::isnan(sin_cos(std::numeric_limits<double>::quiet_NaN()).sin));
  EXPECT_TRUE(std::isnan(sin_cos(std::numeric_limits<double>::infinity()).cos));
}

TEST(SinCos, SineSquaredPlusCosineSquaredIsOne) {
  // An invariant the terrains' jets rely on: h′ and h‴ come from the same cosine as h from the
  // sine.
  for (double u = -20; u <= 20; u += 0.0137) {
    const SinCos sc = sin_cos(u);
    EXPECT_NEAR(sc.sin * sc.sin + sc.cos * sc.cos, 1.0, 4 * std::numeric_limits<double>::epsilon())
        << u;
  }
}

}  // namespace
}  // namespace footing
