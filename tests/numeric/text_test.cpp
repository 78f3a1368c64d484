// Numbers in the core library's messages (src/numeric/text.*) against fmt, which the rest of
// footing writes with: the same text for every kind of double, random bit patterns included.
#include "numeric/text.hpp"

#include <fmt/format.h>
#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>
#include <random>
#include <string>
#include <vector>

namespace footing::numeric {
namespace {

std::vector<double> doubles() {
  std::vector<double> v = {0.0,
                           -0.0,
                           1.0,
                           -1.0,
                           0.1,
                           0.12,
                           20.0,
                           1e15,
                           1e16,
                           123456789012345678.0,
                           1e-4,
                           1e-5,
                           0.00012345,
                           1.5e-300,
                           std::numeric_limits<double>::max(),
                           std::numeric_limits<double>::min(),
                           std::numeric_limits<double>::denorm_min(),
                           std::numeric_limits<double>::infinity(),
                           -std::numeric_limits<double>::infinity(),
                           std::numeric_limits<double>::quiet_NaN(),
                           -std::numeric_limits<double>::quiet_NaN()};
  std::mt19937_64 rng(7);
  std::uniform_int_distribution<int> exponent(-22, 22);
  std::uniform_int_distribution<long> mantissa(-999999, 999999);
  for (int i = 0; i < 20000; ++i) {
    v.push_back(std::bit_cast<double>(rng()));  // every exponent and digit count
    // Decimals as scenarios write them, at every place of the decimal point.
    v.push_back(static_cast<double>(mantissa(rng)) * std::pow(10.0, exponent(rng)));
  }
  return v;
}

TEST(Text, ShortestIsFmtsDefaultForEveryDouble) {
  for (double x : doubles())
    EXPECT_EQ(shortest(x), fmt::format("{}", x)) << std::bit_cast<std::uint64_t>(x);
}

TEST(Text, GeneralIsFmtsGeneralWithPrecision) {
  for (double x : doubles()) {
    EXPECT_EQ(general(x, 12), fmt::format("{:.12g}", x)) << std::bit_cast<std::uint64_t>(x);
    EXPECT_EQ(general(x, 3), fmt::format("{:.3g}", x)) << std::bit_cast<std::uint64_t>(x);
  }
}

TEST(Text, JoinsTextsIntegersAndDoubles) {
  const std::string field = "leg_max";
  EXPECT_EQ(text("robot.", field, "[", 1, "] = ", 0.25, ", ", std::size_t{3}, " point(s)"),
            fmt::format("robot.{}[{}] = {}, {} point(s)", field, 1, 0.25, std::size_t{3}));
  EXPECT_EQ(text(-7L, std::string_view(" m"), 1e-7, '!'), fmt::format("{} m{}{}", -7L, 1e-7, '!'));
}

}  // namespace
}  // namespace footing::numeric
