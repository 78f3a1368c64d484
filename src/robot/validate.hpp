// Field checks shared by every compile step; each throws SpecError naming the field.
#pragma once

#include <string_view>

namespace footing::validate {

void finite(std::string_view field, double v);
void positive(std::string_view field, double v);
void non_negative(std::string_view field, double v);
/// lo < v < hi, else SpecError with `what` as the rule.
void in_open(std::string_view field, double v, double lo, double hi, std::string_view what);

}  // namespace footing::validate
