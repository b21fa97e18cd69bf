// The Hexaglide's constant geometry: six legs (axis, bar, joints, stroke), home pose and IK branch.
#pragma once

#include <array>
#include <string>
#include <vector>

#include "hexaglide/enum_names.hpp"
#include "hexaglide/kinematics/pose.hpp"

namespace hexaglide {

constexpr int kLegCount = 6;

// One leg: a joint slides along a fixed line through base_anchor_B_mm with unit direction
// axis_B; the joint is at base_anchor + q·axis, where q (mm) is the joint travel. A bar of
// constant length links it to platform_joint_P_mm (in the platform frame P).
struct Leg {
  Vector3 base_anchor_B_mm = Vector3::Zero();  // S_i: the joint's position at q = 0
  Vector3 axis_B = Vector3::UnitZ();           // s_i: unit direction of positive travel
  Vector3 platform_joint_P_mm = Vector3::Zero();  // P_i
  double bar_length_mm = 0.0;                  // L_i
  double stroke_min_mm = -100.0;               // allowed joint travel q in [min, max]
  double stroke_max_mm = 100.0;
};

// Which root of the leg's quadratic the inverse kinematics takes.
enum class IkBranch {
  platform_above_joints,  // q = s·a − sqrt(disc): the joint lies below the platform (prototype)
  platform_below_joints,  // q = s·a + sqrt(disc)
};
template <>
struct EnumNames<IkBranch> {
  static constexpr EnumName<IkBranch> table[] = {
      {IkBranch::platform_above_joints, "platform_above_joints"},
      {IkBranch::platform_below_joints, "platform_below_joints"},
  };
  static constexpr const char* hint = "";
};

struct Geometry {
  std::string name;
  std::array<Leg, kLegCount> legs;
  Pose home;  // home pose; its z is the elevation
  IkBranch ik_branch = IkBranch::platform_above_joints;
};

// Checks a geometry a user supplied: finite numbers, unit axes, positive bar lengths, ordered
// strokes, no two coincident base anchors or platform joints, home reachable inside the stroke.
// Throws InvalidInput naming the field (JSON pointer as in the geometry JSON form) on failure.
void validate_geometry(const Geometry& geometry);

// Table 1 of the paper: bar length 236.5 mm, vertical axes, home z = 278.256 mm. The stroke
// limits are not in the paper; the preset assumes −100..+100 mm about home.
Geometry paper_prototype();

// The named presets, one row each: the list the API and the CLI offer and preset_geometry reads.
struct Preset {
  const char* name;
  const char* description;
  Geometry (*geometry)();
};
const std::vector<Preset>& presets();

// Preset by name ("paper-prototype"); throws InvalidInput("/preset", name, ...) if unknown.
Geometry preset_geometry(const std::string& preset_name);

// The mean distance of the platform joints from the platform origin (mm): the length that turns
// the angular columns of J_q_x into mm/mm for conditioning, and a rotation into a displacement.
double mean_platform_radius_mm(const Geometry& geometry);

}  // namespace hexaglide
