// Input quoted back in a message: on one line, and cut to a few dozen characters.
#include "io/excerpt.hpp"

#include <fmt/format.h>

namespace footing {

std::string excerpt(std::string_view text, std::size_t max) {
  bool cut = false;
  if (text.size() > max) {
    std::size_t end = max;
    // Back to the start of a UTF-8 character: continuation bytes are 10xxxxxx.
    while (end > 0 && (static_cast<unsigned char>(text[end]) & 0xC0) == 0x80) --end;
    text = text.substr(0, end);
    cut = true;
  }
  std::string out;
  out.reserve(text.size() + 4);
  for (const char c : text) {
    const auto u = static_cast<unsigned char>(c);
    if (c == '\n')
      out += "\\n";
    else if (c == '\r')
      out += "\\r";
    else if (c == '\t')
      out += "\\t";
    else if (u < 0x20 || u == 0x7F)
      out += fmt::format("\\x{:02x}", u);
    else
      out += c;
  }
  if (cut) out += "…";
  return out;
}

}  // namespace footing
