// put_shortest against std::to_chars, the layout it promises to write: random bit patterns (every
// magnitude), short decimals and their neighbours, powers of two and ten, and the values where
// the fixed and scientific forms trade places.
#include "io/shortest_text.hpp"

#include <gtest/gtest.h>

#include <bit>
#include <charconv>
#include <cmath>
#include <limits>
#include <random>
#include <string>
#include <string_view>

namespace {

using footing::io::kShortestMax;
using footing::io::kShortestRoom;
using footing::io::put_shortest;

// The two texts of v, or "" when they agree (only finite values are written).
std::string mismatch(double v) {
  char want[64], got[kShortestRoom];
  const std::string_view a(want,
                           static_cast<std::size_t>(std::to_chars(want, want + 64, v).ptr - want));
  const char* end = put_shortest(v, got);
  const std::string_view b(got, static_cast<std::size_t>(end - got));
  if (a == b && b.size() <= static_cast<std::size_t>(kShortestMax)) return "";
  return std::string(a) + " written as " + std::string(b);
}

TEST(ShortestText, RandomBitPatternsAsToChars) {
  std::mt19937_64 rng(20261222);
  int checked = 0;
  for (int i = 0; i < 2'000'000; ++i) {
    const double v = std::bit_cast<double>(rng());
    if (!std::isfinite(v)) continue;
    ++checked;
    ASSERT_EQ(mismatch(v), "") << std::hexfloat << v;
  }
  EXPECT_GT(checked, 1'990'000);
}

TEST(ShortestText, ShortDecimalsAndTheirNeighboursAsToChars) {
  std::mt19937_64 rng(7);
  std::uniform_int_distribution<long> mantissa(1, 99'999'999);
  std::uniform_int_distribution<int> digits(0, 7), exponent(-30, 30);
  for (int i = 0; i < 300'000; ++i) {
    const double v =
        static_cast<double>(mantissa(rng) % static_cast<long>(std::pow(10, digits(rng) + 1))) *
        std::pow(10.0, exponent(rng));
    for (const double w : {v, -v, std::nextafter(v, 0.0), std::nextafter(v, HUGE_VAL)})
      ASSERT_EQ(mismatch(w), "") << std::hexfloat << w;
  }
}

TEST(ShortestText, PowersAndLayoutEdgesAsToChars) {
  for (int e = std::numeric_limits<double>::min_exponent - 53;
       e < std::numeric_limits<double>::max_exponent; ++e)
    for (const double v : {std::ldexp(1.0, e), std::nextafter(std::ldexp(1.0, e), 0.0)})
      ASSERT_EQ(mismatch(v), "") << std::hexfloat << v;
  for (int e = -324; e <= 308; ++e)
    for (int m = 1; m < 1000; m += 7)
      ASSERT_EQ(mismatch(m * std::pow(10.0, e)), "") << m << "e" << e;
  // Where 0.000ddd and d.dde-05 trade places, and the integers (to_chars's own layout).
  for (const double v : {0.001,
                         0.0001,
                         0.00012,
                         0.00001,
                         0.000012,
                         0.0000123,
                         0.5,
                         1.5,
                         0.0,
                         -0.0,
                         1.0,
                         123456789.0,
                         1e15,
                         1e16,
                         1e17,
                         1.2345678901234567e20,
                         1e22,
                         1e23,
                         5e-324,
                         std::numeric_limits<double>::max(),
                         -std::numeric_limits<double>::min()})
    EXPECT_EQ(mismatch(v), "") << v;
}

}  // namespace
