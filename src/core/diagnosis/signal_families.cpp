#include "hexaglide/diagnosis/signal_families.hpp"

#include <cctype>

namespace hexaglide {
namespace {

bool starts_with(const std::string& s, const char* prefix) { return s.rfind(prefix, 0) == 0; }

}  // namespace

std::string signal_family(const std::string& signal_name) {
  const std::string& s = signal_name;
  if (s == "t_s" || s == "t_h") return "time";
  if (s == "stop_index") return "order";
  if (s == "move_mm" || s == "velocity_mm_per_s" || starts_with(s, "pose_move_")) return "velocity";
  if (s == "direction" || s == "direction_of_travel") return "direction";
  if (s == "reversal_travel_mm") return "reversal_travel";
  if (s == "q_mm" || s == "accumulated_travel_mm") return "joint";
  if (s.size() == 5 && s[0] == 'q' && std::isdigit(static_cast<unsigned char>(s[1])) && s.compare(2, 3, "_mm") == 0) {
    return "joint";
  }
  if (starts_with(s, "pose_")) return "pose";
  for (const char* p : {"x_mm", "y_mm", "z_mm", "rx_deg", "ry_deg", "rz_deg", "rx_rad", "ry_rad", "rz_rad"}) {
    if (s == p) return "pose";
  }
  std::string lower = s;
  for (char& c : lower) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  if (lower.find("temp") != std::string::npos) return "temperature";
  if (lower.find("load") != std::string::npos || lower.find("force") != std::string::npos) return "load";
  return "covariate";
}

}  // namespace hexaglide
