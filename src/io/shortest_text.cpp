#include "io/shortest_text.hpp"

#include <fmt/format.h>

#include <bit>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstring>

namespace footing::io {
namespace {

// "00" … "99": two digits a division.
constexpr char kPairs[] =
    "00010203040506070809101112131415161718192021222324252627282930313233343536373839"
    "40414243444546474849505152535455565758596061626364656667686970717273747576777879"
    "8081828384858687888990919293949596979899";

// The 8 decimal digits of x < 10⁸ into p[0, 8).
void put_8_digits(std::uint32_t x, char* p) {
  const std::uint32_t hi = x / 10000, lo = x % 10000;
  std::memcpy(p, kPairs + 2 * (hi / 100), 2);
  std::memcpy(p + 2, kPairs + 2 * (hi % 100), 2);
  std::memcpy(p + 4, kPairs + 2 * (lo / 100), 2);
  std::memcpy(p + 6, kPairs + 2 * (lo % 100), 2);
}

// The 17 digits of s < 10¹⁷, leading zeros included, into p[0, 17).
void put_17_digits(std::uint64_t s, char* p) {
  const auto hi = static_cast<std::uint32_t>(s / 100000000),
             lo = static_cast<std::uint32_t>(s % 100000000);
  p[0] = static_cast<char>('0' + hi / 100000000);
  put_8_digits(hi % 100000000, p + 1);
  put_8_digits(lo, p + 9);
}

// Decimal digits of 0 < s < 10¹⁷ (Dragonbox's significands of a double have at most 17).
int digit_count(std::uint64_t s) {
  static constexpr std::uint64_t kPow10[] = {1,
                                             10,
                                             100,
                                             1000,
                                             10000,
                                             100000,
                                             1000000,
                                             10000000,
                                             100000000,
                                             1000000000,
                                             10000000000,
                                             100000000000,
                                             1000000000000,
                                             10000000000000,
                                             100000000000000,
                                             1000000000000000,
                                             10000000000000000,
                                             100000000000000000};
  // log10(2) ≈ 1233/4096: the count from the bit width, one too many at most.
  const int t = (static_cast<int>(std::bit_width(s)) * 1233) >> 12;
  return t + (s >= kPow10[t]);
}

}  // namespace

char* put_shortest(double v, char* p) {
  // Dragonbox (fmt's) gives the shortest digits s and exponent e with v = s·10^e; a value whose
  // shortest form is an integer (e ≥ 0, zero among them) takes std::to_chars's own layout.
  const auto d = fmt::detail::dragonbox::to_decimal(std::abs(v));
  if (v == 0 || d.exponent >= 0) return std::to_chars(p, p + kShortestMax, v).ptr;
  if (std::signbit(v)) *p++ = '-';
  const int n = digit_count(d.significand);
  const int x = n - 1 + d.exponent;  // the scientific exponent
  // Fixed: d.ddd (x ≥ 0, n + 1 characters) or 0.000ddd (n + 1 − x). Scientific: d[.ddd]e±XX[X].
  const int fixed = x >= 0 ? n + 1 : n + 1 - x;
  const int sci = n + (n > 1) + 2 + (x <= -100 || x >= 100 ? 3 : 2);
  // The digits, then room for copies of a fixed 16 or 17 bytes (whole registers, no loop).
  char all[17 + 32];
  put_17_digits(d.significand, all);
  const char* digits = all + 17 - n;
  if (fixed <= sci) {
    if (x >= 0) {  // n > x + 1 (e < 0): a digit after the point
      std::memcpy(p, digits, 16);
      p[x + 1] = '.';
      std::memcpy(p + x + 2, digits + x + 1, 16);
    } else {  // x ≥ −5, or the scientific form would be shorter
      std::memcpy(p, "0.00000", 8);
      std::memcpy(p + 1 - x, digits, 17);
    }
    return p + fixed;
  }
  p[0] = digits[0];
  p[1] = '.';
  std::memcpy(p + 2, digits + 1, 16);
  p += n > 1 ? n + 1 : 1;
  *p++ = 'e';
  *p++ = x < 0 ? '-' : '+';
  unsigned ax = static_cast<unsigned>(x < 0 ? -x : x);
  if (ax >= 100) {
    *p++ = static_cast<char>('0' + ax / 100);
    ax %= 100;
  }
  std::memcpy(p, kPairs + 2 * ax, 2);
  return p + 2;
}

}  // namespace footing::io
