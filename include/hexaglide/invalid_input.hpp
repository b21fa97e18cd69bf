// The user-input error: which field (JSON pointer), which value, and why it was refused.
#pragma once

#include <stdexcept>
#include <string>

namespace hexaglide {

// Thrown for bad input from a user (never for internal invariants, which are asserts).
// `pointer` is an RFC 6901 JSON pointer into the submitted document ("/legs/2/bar_length_mm"),
// `value` the offending value as text, `reason` a sentence saying what was expected.
class InvalidInput : public std::runtime_error {
 public:
  InvalidInput(std::string pointer, std::string value, std::string reason);

  const std::string& pointer() const noexcept { return pointer_; }
  const std::string& value() const noexcept { return value_; }
  const std::string& reason() const noexcept { return reason_; }

 private:
  std::string pointer_;
  std::string value_;
  std::string reason_;
};

// A number as text that reads back to the same double ("%.17g"): the `value` of an error.
std::string value_text(double v);

}  // namespace hexaglide
