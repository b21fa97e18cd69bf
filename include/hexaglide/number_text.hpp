// A number as text in a printf format ("%.2f um"): the one formatter of report sentences.
#pragma once

#include <cstdio>
#include <string>

namespace hexaglide {

// `format` holds one floating-point conversion (and any literal text); the result is cut at 127
// characters.
inline std::string format_number(const char* format, double v) {
  char buf[128];
  std::snprintf(buf, sizeof buf, format, v);
  return buf;
}

}  // namespace hexaglide
