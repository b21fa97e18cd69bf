// A number as text in a printf format ("%.2f um"): the one formatter of report sentences.
#pragma once

#include <cstdio>
#include <string>
#include <utility>

namespace hexaglide {

// `format` holds one floating-point conversion (and any literal text); the result is cut at 127
// characters.
inline std::string format_number(const char* format, double v) {
  char buf[128];
  std::snprintf(buf, sizeof buf, format, v);
  return buf;
}

// A named quantity as a reader says it: ("centre_mm", 26.48) → "centre 26.48 mm",
// ("time_constant_s", 1800) → "time constant 1800 s"; a name without a unit suffix keeps its name
// ("order", 3) → "order 3". Four significant digits.
inline std::string quantity_text(const std::string& name, double value) {
  static const std::pair<const char*, const char*> kUnits[] = {
      {"_mm", "mm"}, {"_um", "µm"}, {"_deg", "°"}, {"_rad", "rad"}, {"_s", "s"}, {"_K", "K"}, {"_N", "N"}, {"_ppm", "ppm"}};
  std::string base = name, unit;
  for (const auto& [suffix, symbol] : kUnits) {
    const std::string tail = suffix;
    if (name.size() > tail.size() && name.compare(name.size() - tail.size(), tail.size(), tail) == 0) {
      base = name.substr(0, name.size() - tail.size());
      unit = symbol;
      break;
    }
  }
  for (char& c : base) c = c == '_' ? ' ' : c;
  return base + " " + format_number("%.4g", value) + (unit.empty() ? "" : (unit == "°" ? "" : " ") + unit);
}

}  // namespace hexaglide
