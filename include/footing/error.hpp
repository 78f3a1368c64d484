// Misuse is an error: bad user input throws SpecError naming the field, the value and the rule.
#pragma once

#include <stdexcept>
#include <string>

namespace footing {

/// A value in a spec that compile() rejects. `field` is the dotted path (robot.mass),
/// `value` the offending value as text, `rule` what is allowed.
class SpecError : public std::runtime_error {
 public:
  SpecError(std::string field, std::string value, std::string rule);
  const std::string& field() const { return field_; }
  const std::string& value() const { return value_; }
  const std::string& rule() const { return rule_; }

 private:
  std::string field_, value_, rule_;
};

}  // namespace footing
