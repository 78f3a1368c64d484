// The scenario parser's list of fields, as set_field reaches it: one key's value applied to a
// spec with the parser's own reader, so a typed setter and a file or --set give the same checks.
#pragma once

#include <string>

#include "footing/error.hpp"
#include "footing/model.hpp"

namespace footing::detail {

/// Applies `text`, a YAML scalar's text, to the scenario key `key` of `spec` (to foot `index`'s
/// value of a pair when index is 0 or 1, to the whole key when it is −1) as the parser applies a
/// value given for it, throwing its InputError (source `source`, line 0). Returns false, having
/// changed nothing, when there is no such key (or no such pair for an index).
bool apply_field(ModelSpec& spec, const std::string& key, int index, const std::string& text,
                 const std::string& source);

/// The scenario key nearest to `key`, for "did you mean" messages.
std::string nearest_field(const std::string& key);

/// Why an indexed key KEY[i] with i not 0 or 1 is refused when KEY is a pair; empty otherwise.
std::string pair_index_rule(const std::string& key);

/// The rule of a SpecError from compile() as the user reads it, for the key `at` it is reported
/// against and the text the user gave there (empty: none): an angle given in degrees quoted in
/// degrees, one in radians told so.
std::string compile_rule(const SpecError& e, const std::string& at, const std::string& given);

}  // namespace footing::detail
