#include "hexaglide/io/kinematics_json.hpp"

#include "hexaglide/invalid_input.hpp"
#include "hexaglide/io/geometry_json.hpp"
#include "hexaglide/io/json_reader.hpp"

namespace hexaglide::io {
namespace {

bool read_flag(const json& request, const char* key, bool fallback) {
  if (!request.contains(key)) return fallback;
  const json& v = request[key];
  if (!v.is_boolean()) throw InvalidInput(child("", key), excerpt(v), "must be true or false");
  return v.get<bool>();
}

const json& require_batch(const json& request, const char* key) {
  const json& list = require_array(require_field(request, key, ""), child("", key));
  if (list.empty() || list.size() > kMaxBatchSize) {
    throw InvalidInput(child("", key), std::to_string(list.size()) + " entries",
                       "must hold 1 to " + std::to_string(kMaxBatchSize) + " entries");
  }
  return list;
}

}  // namespace

IkRequest ik_request_from_json(const json& request) {
  require_object(request, "");
  reject_unknown_fields(request, {"preset", "geometry", "poses", "check_stroke", "include_conditioning"}, "");
  IkRequest r;
  r.geometry = geometry_or_preset(request);
  const json& poses = require_batch(request, "poses");
  r.poses.reserve(poses.size());
  for (size_t k = 0; k < poses.size(); ++k) r.poses.push_back(pose_from_json(poses[k], child("/poses", k)));
  r.check_stroke = read_flag(request, "check_stroke", true);
  r.include_conditioning = read_flag(request, "include_conditioning", false);
  return r;
}

FkRequest fk_request_from_json(const json& request) {
  require_object(request, "");
  reject_unknown_fields(request, {"preset", "geometry", "joints_mm", "initial_pose", "max_iterations",
                                  "include_conditioning"}, "");
  FkRequest r;
  r.geometry = geometry_or_preset(request);
  const json& joints = require_batch(request, "joints_mm");
  r.q_mm.reserve(joints.size());
  for (size_t k = 0; k < joints.size(); ++k) {
    const std::string p = child("/joints_mm", k);
    const json& q = require_array(joints[k], p, kLegCount);
    JointVector v;
    for (int i = 0; i < kLegCount; ++i) v[i] = read_number(q[i], child(p, i));
    r.q_mm.push_back(v);
  }
  if (request.contains("initial_pose")) r.initial_pose = pose_from_json(request["initial_pose"], "/initial_pose");
  if (request.contains("max_iterations")) {
    r.options.max_iterations = read_int(request["max_iterations"], "/max_iterations");
  }
  validate_fk_options(r.options);
  r.include_conditioning = read_flag(request, "include_conditioning", false);
  return r;
}

json ik_result_to_json(const IkResult& result) {
  if (result.ok()) {
    return {{"reachable", true}, {"q_mm", std::vector<double>(result.q_mm.data(), result.q_mm.data() + kLegCount)}};
  }
  const IkFailure& f = *result.failure;
  json failure = {{"kind", to_string(f.kind)},
                  {"leg", f.leg},
                  {"message", describe(f)}};
  if (f.kind == IkFailure::Kind::unreachable) {
    failure["discriminant_mm2"] = f.discriminant_mm2;
  } else {
    failure["q_mm"] = f.q_mm;
    failure["limit_mm"] = f.limit_mm;
  }
  return {{"reachable", false}, {"failure", failure}};
}

json fk_result_to_json(const FkResult& result) {
  json out = {{"status", to_string(result.status)},
              {"iterations", result.iterations},
              {"residual_mm", result.residual_mm}};
  if (result.pose) out["pose"] = pose_to_json(*result.pose);
  return out;
}

json conditioning_to_json(const Conditioning& c) {
  return {{"condition_number", c.condition_number},
          {"horizontal_amplification", c.horizontal_amplification},
          {"translational_gain", c.translational_gain}};
}

json geometry_validation_to_json(const Geometry& g) {
  const IkResult home = inverse_kinematics(g, g.home);
  json joints = json::array(), platform_joints = json::array();
  for (const Vector3& p : joint_positions_B_mm(g, home.q_mm)) joints.push_back({p.x(), p.y(), p.z()});
  for (const Vector3& p : platform_joint_positions_B_mm(g, g.home)) platform_joints.push_back({p.x(), p.y(), p.z()});
  return {{"valid", true},
          {"geometry", geometry_to_json(g)},
          {"home_q_mm", ik_result_to_json(home)["q_mm"]},
          {"home_joints_B_mm", joints},
          {"home_platform_joints_B_mm", platform_joints},
          {"home_conditioning", conditioning_to_json(conditioning(g, g.home, home.q_mm))}};
}

}  // namespace hexaglide::io
