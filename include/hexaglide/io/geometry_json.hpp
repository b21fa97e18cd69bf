// The JSON form of Geometry and Pose (units in the field names), with validation.
#pragma once

#include <nlohmann/json_fwd.hpp>
#include <string>

#include "hexaglide/kinematics/geometry.hpp"

namespace hexaglide::io {

// {"name": "...", "ik_branch": "platform_above_joints" | "platform_below_joints",
//  "home": {"position_mm": [x, y, z], "rotation_deg": [rx, ry, rz]},
//  "legs": [6 × {"base_anchor_mm": [..], "axis": [..], "platform_joint_mm": [..],
//                "bar_length_mm": L, "stroke_mm": [min, max]}]}
nlohmann::json geometry_to_json(const Geometry& geometry);

// {"presets": [{"name", "description"}, ...]}: the core's preset list.
nlohmann::json presets_to_json();

// Reads and validates (validate_geometry). `pointer` prefixes every error pointer, e.g.
// "/geometry" inside a study request. Throws InvalidInput.
Geometry geometry_from_json(const nlohmann::json& value, const std::string& pointer = "");

// {"position_mm": [x, y, z], "rotation_deg": [rx, ry, rz]}; rotation_deg defaults to zero.
nlohmann::json pose_to_json(const Pose& X_BP);
Pose pose_from_json(const nlohmann::json& value, const std::string& pointer);

// A request's geometry: {"preset": "name"} or {"geometry": {...}}, exactly one of them.
Geometry geometry_or_preset(const nlohmann::json& request, const std::string& pointer = "");

// A request's candidate list at `pointer`: [{"name"?, "preset" | "geometry"}, ...], 1 to
// max_count entries; a candidate without a name is named after its geometry, else "candidate k".
struct NamedGeometries {
  std::vector<std::string> names;
  std::vector<Geometry> geometries;
};
NamedGeometries named_geometries_from_json(const nlohmann::json& list, const std::string& pointer, size_t max_count);

}  // namespace hexaglide::io
