// The sine and cosine of one angle together, for the analytic terrains' jets (src/terrain): a
// numeric kernel of the library's, not part of its interface.
#pragma once

#include <array>
#include <cmath>

namespace footing::numeric {

/// The sine and cosine of one angle, together, for the analytic terrains' jets, whose angles (ω·x)
/// are large and cross quadrants at random along a search: there it takes about 0.6 of the
/// library's time. Within about 1.6 units in the last place (tested against long double's sinl
/// and cosl); beyond |u| ≤ kFastTrigLimit, and for NaN or infinity, std::sin and std::cos. Small
/// angles (pitches) cost the library less, so rotations keep std::cos and std::sin.
struct SinCos {
  double sin, cos;
};

/// Beyond this |u| the reduction below would lose exactness (k·kHalfPi1 must be exact: |k| < 2²⁰).
inline constexpr double kFastTrigLimit = 1e5;

inline SinCos sin_cos(double u) {
  if (!(std::abs(u) <= kFastTrigLimit)) return {std::sin(u), std::cos(u)};
  // u = k·π/2 + r, |r| ≤ π/4: π/2 split in three (Cody and Waite), the first two parts with 33
  // significant bits so that k times them is exact. u − k·π/2₁ is exact; the rounding of the
  // second subtraction is kept (Knuth's two-sum) and added back with the third part, so r is
  // within about half an ulp, near multiples of π/2 too, where r is tiny.
  constexpr double kTwoOverPi = 0x1.45f306dc9c883p-1;
  constexpr double kHalfPi1 = 0x1.921fb544p+0, kHalfPi2 = 0x1.0b4611a6p-34,
                   kHalfPi3 = 0x1.3198a2e037073p-69;
  constexpr double kShifter = 0x1.8p52;  // adding and subtracting it rounds to the nearest integer
  const double k = (u * kTwoOverPi + kShifter) - kShifter;
  const double t1 = u - k * kHalfPi1, p2 = -k * kHalfPi2;
  const double t2 = t1 + p2, back = t2 - t1;
  const double lost = (t1 - (t2 - back)) + (p2 - back);
  const double r = t2 + (lost - k * kHalfPi3);
  // Taylor's series to r¹⁷ and r¹⁸: on |r| ≤ π/4 the first terms left out are below 1e-19.
  constexpr auto f = [] {
    std::array<double, 19> inv{1.0};
    double factorial = 1;  // n! is exact in a double up to 22!, so 1/n! is rounded once
    for (int n = 1; n < 19; ++n) {
      factorial *= n;
      inv[n] = 1 / factorial;
    }
    return inv;
  }();
  // Estrin's scheme: the powers of z and the pairs of terms are independent products, so the
  // evaluation waits on four multiplications in turn, not on eight as by Horner's rule.
  const double z = r * r, z2 = z * z, z4 = z2 * z2;
  const double ps = ((-f[3] + z * f[5]) + z2 * (-f[7] + z * f[9])) +
                    z4 * ((-f[11] + z * f[13]) + z2 * (-f[15] + z * f[17]));
  const double pc = ((f[4] - z * f[6]) + z2 * (f[8] - z * f[10])) +
                    z4 * ((f[12] - z * f[14]) + z2 * (f[16] - z * f[18]));
  const double s = r + r * z * ps;
  const double c = (1 - 0.5 * z) + z * z * pc;
  switch (static_cast<long>(k) & 3) {
    case 0:
      return {s, c};
    case 1:
      return {c, -s};
    case 2:
      return {-s, -c};
    default:
      return {-c, s};
  }
}

}  // namespace footing::numeric
