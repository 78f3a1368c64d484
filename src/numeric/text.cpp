#include "numeric/text.hpp"

#include <charconv>
#include <cmath>
#include <cstdio>
#include <string>

namespace footing::numeric {

std::string shortest(double v) {
  if (std::isnan(v)) return std::signbit(v) ? "-nan" : "nan";
  // Shortest round-trip digits d.ddd and the decimal exponent, then fmt's layout of them.
  char buf[32];
  const auto end = std::to_chars(buf, buf + sizeof buf, v, std::chars_format::scientific).ptr;
  std::string_view sci(buf, static_cast<std::size_t>(end - buf));
  if (std::isinf(v)) return std::string(sci);
  std::string out;
  if (sci.front() == '-') {
    out += '-';
    sci.remove_prefix(1);
  }
  const auto e = sci.find('e');
  std::string digits(sci.substr(0, e));
  if (digits.size() > 1) digits.erase(1, 1);  // the decimal point
  int exp = 0;
  const auto exp_text = sci.substr(e + (sci[e + 1] == '+' ? 2 : 1));
  std::from_chars(exp_text.data(), exp_text.data() + exp_text.size(), exp);
  const int n = static_cast<int>(digits.size());
  if (exp < -4 || exp >= 16) {
    out += digits.front();
    if (n > 1) out.append(".").append(digits, 1);
    return out += sci.substr(e);  // e±XX, two digits at least, as fmt writes it
  }
  if (exp < 0) return out.append("0.").append(static_cast<std::size_t>(-exp - 1), '0') += digits;
  if (exp + 1 >= n) return out.append(digits).append(static_cast<std::size_t>(exp + 1 - n), '0');
  return out.append(digits, 0, static_cast<std::size_t>(exp + 1))
      .append(".")
      .append(digits, static_cast<std::size_t>(exp + 1));
}

std::string general(double v, int digits) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*g", digits, v);
  return buf;
}

}  // namespace footing::numeric
