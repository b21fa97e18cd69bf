#include "hexaglide/kinematics/geometry.hpp"

#include <cmath>
#include <sstream>

#include "hexaglide/invalid_input.hpp"
#include "hexaglide/kinematics/kinematics.hpp"

namespace hexaglide {
namespace {

std::string leg_pointer(int leg, const char* field) {
  return "/legs/" + std::to_string(leg) + "/" + field;
}

std::string text(double v) { return value_text(v); }

std::string text(const Vector3& v) {
  return "[" + text(v.x()) + ", " + text(v.y()) + ", " + text(v.z()) + "]";
}

void require_finite(const Vector3& v, const std::string& pointer) {
  for (int k = 0; k < 3; ++k) {
    if (!std::isfinite(v[k])) {
      throw InvalidInput(pointer + "/" + std::to_string(k), text(v[k]), "must be a finite number");
    }
  }
}

void require_finite(double v, const std::string& pointer) {
  if (!std::isfinite(v)) throw InvalidInput(pointer, text(v), "must be a finite number");
}

}  // namespace

void validate_geometry(const Geometry& geometry) {
  constexpr double kUnitTolerance = 1e-6;
  constexpr double kCoincidentMm = 1e-6;
  for (int i = 0; i < kLegCount; ++i) {
    const Leg& leg = geometry.legs[i];
    require_finite(leg.base_anchor_B_mm, leg_pointer(i, "base_anchor_mm"));
    require_finite(leg.axis_B, leg_pointer(i, "axis"));
    require_finite(leg.platform_joint_P_mm, leg_pointer(i, "platform_joint_mm"));
    require_finite(leg.bar_length_mm, leg_pointer(i, "bar_length_mm"));
    require_finite(leg.stroke_min_mm, leg_pointer(i, "stroke_mm") + "/0");
    require_finite(leg.stroke_max_mm, leg_pointer(i, "stroke_mm") + "/1");
    const double n = leg.axis_B.norm();
    if (n == 0.0) {
      throw InvalidInput(leg_pointer(i, "axis"), text(leg.axis_B), "axis must not be the zero vector");
    }
    if (std::abs(n - 1.0) > kUnitTolerance) {
      throw InvalidInput(leg_pointer(i, "axis"), text(leg.axis_B),
                         "axis must be a unit vector (its length is " + text(n) + ")");
    }
    if (!(leg.bar_length_mm > 0.0)) {
      throw InvalidInput(leg_pointer(i, "bar_length_mm"), text(leg.bar_length_mm),
                         "bar length must be positive");
    }
    if (!(leg.stroke_min_mm < leg.stroke_max_mm)) {
      throw InvalidInput(leg_pointer(i, "stroke_mm"),
                         "[" + text(leg.stroke_min_mm) + ", " + text(leg.stroke_max_mm) + "]",
                         "stroke must be [min, max] with min < max");
    }
    for (int j = 0; j < i; ++j) {
      const Leg& other = geometry.legs[j];
      if ((leg.base_anchor_B_mm - other.base_anchor_B_mm).norm() < kCoincidentMm) {
        throw InvalidInput(leg_pointer(i, "base_anchor_mm"), text(leg.base_anchor_B_mm),
                           "duplicate joint: coincides with the base anchor of leg " + std::to_string(j + 1));
      }
      if ((leg.platform_joint_P_mm - other.platform_joint_P_mm).norm() < kCoincidentMm) {
        throw InvalidInput(leg_pointer(i, "platform_joint_mm"), text(leg.platform_joint_P_mm),
                           "duplicate joint: coincides with the platform joint of leg " + std::to_string(j + 1));
      }
    }
  }
  require_finite(geometry.home.position_B_mm, "/home/position_mm");
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) {
      if (!std::isfinite(geometry.home.R_BP(r, c))) {
        throw InvalidInput("/home/rotation_deg", "non-finite", "must be finite numbers");
      }
    }
  }
  const IkResult ik = inverse_kinematics(geometry, geometry.home, true);
  if (!ik.ok()) {
    throw InvalidInput("/home/position_mm", text(geometry.home.position_B_mm),
                       "home pose is not reachable: " + describe(*ik.failure));
  }
}

Geometry paper_prototype() {
  Geometry g;
  g.name = "paper-prototype";
  const double S[6][2] = {{47.040, 104.524}, {114.040, -11.524}, {67.0, -93.0},
                          {-67.0, -93.0},    {-114.040, -11.524}, {-47.040, 104.524}};
  const double P[6][2] = {{20.0, 95.0},     {92.272, -30.179},  {72.272, -64.821},
                          {-72.272, -64.821}, {-92.272, -30.179}, {-20.0, 95.0}};
  for (int i = 0; i < kLegCount; ++i) {
    Leg& leg = g.legs[i];
    leg.base_anchor_B_mm = Vector3(S[i][0], S[i][1], 43.5);
    leg.axis_B = Vector3::UnitZ();
    leg.platform_joint_P_mm = Vector3(P[i][0], P[i][1], 0.0);
    leg.bar_length_mm = 236.5;
    leg.stroke_min_mm = -100.0;
    leg.stroke_max_mm = 100.0;
  }
  g.home = Pose::from_euler(Vector3(0.0, 0.0, 278.256), Vector3::Zero());
  g.ik_branch = IkBranch::platform_above_joints;
  return g;
}

const std::vector<Preset>& presets() {
  static const std::vector<Preset> list = {
      {"paper-prototype",
       "Polikarpov et al. 2025, Table 1: vertical ball screws, bar length 236.5 mm, home z 278.256 mm",
       paper_prototype},
  };
  return list;
}

Geometry preset_geometry(const std::string& preset_name) {
  std::string known;
  for (const Preset& p : presets()) {
    if (preset_name == p.name) return p.geometry();
    known += (known.empty() ? "" : ", ") + std::string(p.name);
  }
  throw InvalidInput("/preset", preset_name, "unknown preset; known presets: " + known);
}

double mean_platform_radius_mm(const Geometry& geometry) {
  double radius_mm = 0.0;
  for (const Leg& leg : geometry.legs) radius_mm += leg.platform_joint_P_mm.norm() / kLegCount;
  return radius_mm;
}

}  // namespace hexaglide
