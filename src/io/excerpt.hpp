// Input quoted back in a message: on one line, and cut to a few dozen characters.
#pragma once

#include <cstddef>
#include <string>
#include <string_view>

namespace footing {

/// `text` with control characters written as escapes (\n, \t, \x01), cut after `max` bytes (at a
/// UTF-8 character's start) with an ellipsis: a message quoting input stays one short line.
std::string excerpt(std::string_view text, std::size_t max = 80);

}  // namespace footing
