#include "hexaglide/io/geometry_json.hpp"

#include <cmath>

#include "hexaglide/invalid_input.hpp"
#include "hexaglide/io/json_reader.hpp"
#include "hexaglide/units.hpp"

namespace hexaglide::io {
namespace {

json vec(const Vector3& v) { return json::array({v.x(), v.y(), v.z()}); }

}  // namespace

json pose_to_json(const Pose& X_BP) {
  return {{"position_mm", vec(X_BP.position_B_mm)}, {"rotation_deg", vec(X_BP.euler_rad() * kDegPerRad)}};
}

Pose pose_from_json(const json& value, const std::string& pointer) {
  require_object(value, pointer);
  reject_unknown_fields(value, {"position_mm", "rotation_deg"}, pointer);
  const Vector3 p = read_vector3(require_field(value, "position_mm", pointer), child(pointer, "position_mm"));
  Vector3 r = Vector3::Zero();
  if (value.contains("rotation_deg")) r = read_vector3(value["rotation_deg"], child(pointer, "rotation_deg"));
  return Pose::from_euler(p, r / kDegPerRad);
}

json geometry_to_json(const Geometry& g) {
  json legs = json::array();
  for (const Leg& leg : g.legs) {
    legs.push_back({{"base_anchor_mm", vec(leg.base_anchor_B_mm)},
                    {"axis", vec(leg.axis_B)},
                    {"platform_joint_mm", vec(leg.platform_joint_P_mm)},
                    {"bar_length_mm", leg.bar_length_mm},
                    {"stroke_mm", json::array({leg.stroke_min_mm, leg.stroke_max_mm})}});
  }
  return {{"name", g.name},
          {"ik_branch", enum_name(g.ik_branch)},
          {"home", pose_to_json(g.home)},
          {"legs", legs}};
}

Geometry geometry_from_json(const json& value, const std::string& pointer) {
  require_object(value, pointer);
  reject_unknown_fields(value, {"name", "ik_branch", "home", "legs"}, pointer);
  Geometry g;
  if (value.contains("name")) g.name = read_string(value["name"], child(pointer, "name"));
  if (value.contains("ik_branch")) {
    const std::string p = child(pointer, "ik_branch");
    g.ik_branch = parse_enum<IkBranch>(read_string(value["ik_branch"], p), p);
  }
  g.home = pose_from_json(require_field(value, "home", pointer), child(pointer, "home"));
  const std::string legs_pointer = child(pointer, "legs");
  const json& legs = require_array(require_field(value, "legs", pointer), legs_pointer, kLegCount);
  for (int i = 0; i < kLegCount; ++i) {
    const std::string lp = child(legs_pointer, i);
    const json& l = require_object(legs[i], lp);
    reject_unknown_fields(l, {"base_anchor_mm", "axis", "platform_joint_mm", "bar_length_mm", "stroke_mm"}, lp);
    Leg& leg = g.legs[i];
    leg.base_anchor_B_mm = read_vector3(require_field(l, "base_anchor_mm", lp), child(lp, "base_anchor_mm"));
    leg.axis_B = read_vector3(require_field(l, "axis", lp), child(lp, "axis"));
    leg.platform_joint_P_mm = read_vector3(require_field(l, "platform_joint_mm", lp), child(lp, "platform_joint_mm"));
    leg.bar_length_mm = read_number(require_field(l, "bar_length_mm", lp), child(lp, "bar_length_mm"));
    const std::string sp = child(lp, "stroke_mm");
    const json& stroke = require_array(require_field(l, "stroke_mm", lp), sp, 2);
    leg.stroke_min_mm = read_number(stroke[0], child(sp, 0));
    leg.stroke_max_mm = read_number(stroke[1], child(sp, 1));
  }
  try {
    validate_geometry(g);
  } catch (const InvalidInput& e) {  // core pointers are relative to the geometry document
    throw InvalidInput(pointer + e.pointer(), e.value(), e.reason());
  }
  return g;
}

Geometry geometry_or_preset(const json& request, const std::string& pointer) {
  const bool has_preset = request.contains("preset"), has_geometry = request.contains("geometry");
  if (has_preset == has_geometry) {
    throw InvalidInput(has_preset ? child(pointer, "geometry") : child(pointer, "preset"),
                       has_preset ? "both given" : "missing", "give exactly one of preset and geometry");
  }
  if (has_preset) {
    try {
      return preset_geometry(read_string(request["preset"], child(pointer, "preset")));
    } catch (const InvalidInput& e) {
      throw InvalidInput(child(pointer, "preset"), e.value(), e.reason());
    }
  }
  return geometry_from_json(request["geometry"], child(pointer, "geometry"));
}

NamedGeometries named_geometries_from_json(const json& value, const std::string& pointer, size_t max_count) {
  const json& list = require_array(value, pointer);
  if (list.empty() || list.size() > max_count) {
    throw InvalidInput(pointer, std::to_string(list.size()) + " candidates",
                       "must hold 1 to " + std::to_string(max_count) + " candidates");
  }
  NamedGeometries out;
  for (size_t k = 0; k < list.size(); ++k) {
    const std::string p = child(pointer, k);
    const json& c = require_object(list[k], p);
    reject_unknown_fields(c, {"name", "preset", "geometry"}, p);
    out.geometries.push_back(geometry_or_preset(c, p));
    out.names.push_back(c.contains("name") ? read_string(c["name"], child(p, "name"))
                                           : (out.geometries.back().name.empty() ? "candidate " + std::to_string(k)
                                                                                 : out.geometries.back().name));
  }
  return out;
}

json presets_to_json() {
  json list = json::array();
  for (const Preset& p : presets()) list.push_back({{"name", p.name}, {"description", p.description}});
  return {{"presets", list}};
}

}  // namespace hexaglide::io
