#include "hexaglide/invalid_input.hpp"

#include <cstdio>
#include <utility>

namespace hexaglide {

InvalidInput::InvalidInput(std::string pointer, std::string value, std::string reason)
    : std::runtime_error(pointer + ": " + reason + " (got " + value + ")"),
      pointer_(std::move(pointer)),
      value_(std::move(value)),
      reason_(std::move(reason)) {}

std::string value_text(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}

}  // namespace hexaglide
