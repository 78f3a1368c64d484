// Numbers in messages, as fmt's "{}" writes them, so that the core library needs no formatting
// library of its own and its messages read the same as those of the modules that use fmt.
#pragma once

#include <concepts>
#include <string>
#include <string_view>

namespace footing::numeric {

/// The shortest text that reads back as v, laid out as fmt's "{}" (and std::format's) does:
/// fixed notation for a decimal exponent in [-4, 16), else d.ddde±XX; "inf", "nan".
std::string shortest(double v);

/// v to `digits` significant digits, as "%.<digits>g" (and fmt's "{:.<digits>g}") writes it.
std::string general(double v, int digits);

/// The arguments' texts one after the other: doubles as shortest(), integers in decimal.
template <typename... Parts>
std::string text(const Parts&... parts) {
  std::string out;
  const auto append = [&out]<typename T>(const T& part) {
    if constexpr (std::floating_point<T>)
      out += shortest(part);
    else if constexpr (std::same_as<T, char>)
      out += part;
    else if constexpr (std::integral<T>)
      out += std::to_string(part);
    else
      out += std::string_view(part);
  };
  (append(parts), ...);
  return out;
}

}  // namespace footing::numeric
