#include "hexaglide/io/motion_json.hpp"

#include <cmath>

#include "hexaglide/invalid_input.hpp"
#include "hexaglide/threads.hpp"
#include "hexaglide/io/geometry_json.hpp"
#include "hexaglide/io/json_reader.hpp"
#include "hexaglide/io/kinematics_json.hpp"
#include "hexaglide/io/study_json.hpp"
#include "hexaglide/units.hpp"

namespace hexaglide::io {
namespace {

json vec(const Vector3& v) { return json::array({v.x(), v.y(), v.z()}); }
json joints(const JointVector& q) { return std::vector<double>(q.data(), q.data() + kLegCount); }
json finite_or_null(double v) { return std::isfinite(v) ? json(v) : json(nullptr); }

bool read_flag(const json& request, const char* key, bool fallback) {
  if (!request.contains(key)) return fallback;
  const json& v = request[key];
  if (!v.is_boolean()) throw InvalidInput(child("", key), excerpt(v), "must be true or false");
  return v.get<bool>();
}

int read_bounded_integer(const json& request, const char* key, int fallback, int min, int max) {
  if (!request.contains(key)) return fallback;
  const long long n = read_integer(request[key], child("", key));
  if (n < min || n > max) {
    throw InvalidInput(child("", key), std::to_string(n),
                       "must be an integer from " + std::to_string(min) + " to " + std::to_string(max));
  }
  return static_cast<int>(n);
}

Pose pose_or_home(const json& request, const char* key, const Geometry& geometry) {
  return request.contains(key) ? pose_from_json(request[key], child("", key)) : geometry.home;
}

json failure_to_json(const MotionFailure& f) {
  json out = {{"sample", f.sample}};
  if (f.ik_failure) {
    IkResult ik;
    ik.failure = f.ik_failure;
    out["ik"] = ik_result_to_json(ik)["failure"];
  } else {
    out["fk_status"] = to_string(f.fk_status);
    out["residual_mm"] = finite_or_null(f.fk_residual_mm);
  }
  return out;
}

json sample_to_json(const MotionSample& s) {
  return {{"time_fraction", s.time_fraction},
          {"q_mm", joints(s.q_mm)},
          {"position_mm", vec(s.X_BP.position_B_mm)},
          {"rotation_deg", vec(s.X_BP.euler_rad() * kDegPerRad)},
          {"fk_iterations", s.fk_iterations}};
}

void echo_positions(const Workspace& workspace, json& out) {
  json positions = json::array(), rotations = json::array();
  for (const Pose& X : workspace.poses) {
    positions.push_back(vec(X.position_B_mm));
    rotations.push_back(vec(X.euler_rad() * kDegPerRad));
  }
  out["positions_mm"] = std::move(positions);
  out["rotations_deg"] = std::move(rotations);
}

}  // namespace

JointBlend joint_blend_from_string(const std::string& text, const std::string& pointer) {
  return parse_enum<JointBlend>(text, pointer);
}

MoveSpace move_space_from_string(const std::string& text, const std::string& pointer) {
  return parse_enum<MoveSpace>(text, pointer);
}

SpiralTurn spiral_turn_from_string(const std::string& text, const std::string& pointer) {
  return parse_enum<SpiralTurn>(text, pointer);
}

SpiralStart spiral_start_from_string(const std::string& text, const std::string& pointer) {
  return parse_enum<SpiralStart>(text, pointer);
}

MapKind map_kind_from_string(const std::string& text, const std::string& pointer) {
  return parse_enum<MapKind>(text, pointer);
}

const char* to_string(MapKind kind) { return enum_name(kind); }

json path_deviation_to_json(const PathDeviation& d) {
  return {{"max_mm", d.max_mm},
          {"vector_mm", vec(d.vector_B_mm)},
          {"sample", d.sample},
          {"time_fraction", d.time_fraction},
          {"segment_fraction", d.segment_fraction},
          {"position_mm", vec(d.position_B_mm)},
          {"max_horizontal_mm", d.max_horizontal_mm},
          {"max_vertical_mm", d.max_vertical_mm},
          {"max_rotation_deg", d.max_rotation_rad * kDegPerRad}};
}

namespace {
// A move's "blend", steps (under steps_key), "check_stroke" and "max_iterations".
void read_motion_options(const json& request, const char* steps_key, int default_steps, MotionOptions& o) {
  if (request.contains("blend")) o.blend = joint_blend_from_string(read_string(request["blend"], "/blend"), "/blend");
  o.steps = read_bounded_integer(request, steps_key, default_steps, 1, kMaxMotionSteps);
  o.check_stroke = read_flag(request, "check_stroke", true);
  o.fk.max_iterations = read_bounded_integer(request, "max_iterations", o.fk.max_iterations, 1, 1000);
}
}  // namespace

// ---- One move --------------------------------------------------------------------------------

MotionRequest motion_request_from_json(const json& request) {
  require_object(request, "");
  reject_unknown_fields(request, {"preset", "geometry", "start", "goal", "space", "blend", "steps", "check_stroke",
                                  "max_iterations"}, "");
  MotionRequest r;
  r.geometry = geometry_or_preset(request);
  r.start = pose_or_home(request, "start", r.geometry);
  r.goal = pose_from_json(require_field(request, "goal", ""), "/goal");
  if (request.contains("space")) r.space = move_space_from_string(read_string(request["space"], "/space"), "/space");
  read_motion_options(request, "steps", 50, r.options);
  validate_motion_options(r.options, r.space);  // pointers /steps, /blend, /max_iterations
  return r;
}

json motion_result_to_json(const MotionRequest& request, const MoveEvaluation& evaluation) {
  const MotionPath& path = evaluation.path;
  json out = {{"library_version", HEXAGLIDE_VERSION},
              {"geometry_name", request.geometry.name},
              {"space", to_string(request.space)},
              {"blend", to_string(request.options.blend)},
              {"steps", request.options.steps},
              {"start", pose_to_json(request.start)},
              {"goal", pose_to_json(request.goal)},
              {"status", to_string(path.ok() ? MotionStatus::ok : path.failure->status)}};
  if (!path.ok()) {
    out["reason"] = describe(*path.failure, request.options.steps);
    out["failure"] = failure_to_json(*path.failure);
  }
  json samples = json::array();
  for (const MotionSample& s : path.samples) {
    json entry = sample_to_json(s);
    entry["deviation_mm"] =
        vec(deviation_from_segment(s.X_BP.position_B_mm, request.start.position_B_mm, request.goal.position_B_mm));
    samples.push_back(std::move(entry));
  }
  out["samples"] = std::move(samples);
  if (evaluation.deviation) out["deviation"] = path_deviation_to_json(*evaluation.deviation);
  return out;
}

// ---- Spiral search ---------------------------------------------------------------------------

SpiralRequest spiral_request_from_json(const json& request) {
  require_object(request, "");
  reject_unknown_fields(request, {"preset", "geometry", "center", "step_mm", "max_radius_mm", "direction",
                                  "start_direction", "yaw_deg", "blend", "steps_per_leg", "check_stroke",
                                  "max_iterations"}, "");
  SpiralRequest r;
  r.geometry = geometry_or_preset(request);
  r.center = pose_or_home(request, "center", r.geometry);
  SpiralOptions& o = r.options;
  o.step_mm = read_number(require_field(request, "step_mm", ""), "/step_mm");
  o.max_radius_mm = read_number(require_field(request, "max_radius_mm", ""), "/max_radius_mm");
  if (request.contains("direction")) {
    o.turn = spiral_turn_from_string(read_string(request["direction"], "/direction"), "/direction");
  }
  if (request.contains("start_direction")) {
    o.start = spiral_start_from_string(read_string(request["start_direction"], "/start_direction"), "/start_direction");
  }
  if (request.contains("yaw_deg")) o.yaw_rad = read_number(request["yaw_deg"], "/yaw_deg") / kDegPerRad;
  read_motion_options(request, "steps_per_leg", 20, o.motion);
  validate_spiral_options(o);  // pointers /step_mm, /max_radius_mm, /steps_per_leg
  return r;
}

json spiral_result_to_json(const SpiralRequest& request, const SpiralResult& result) {
  const SpiralOptions& o = request.options;
  json out = {{"library_version", HEXAGLIDE_VERSION},
              {"geometry_name", request.geometry.name},
              {"center", pose_to_json(request.center)},
              {"step_mm", o.step_mm},
              {"max_radius_mm", o.max_radius_mm},
              {"direction", to_string(o.turn)},
              {"start_direction", to_string(o.start)},
              {"yaw_deg", o.yaw_rad * kDegPerRad},
              {"blend", to_string(o.motion.blend)},
              {"steps_per_leg", o.motion.steps},
              {"status", to_string(result.ok() ? MotionStatus::ok : result.failure->status)}};
  if (!result.ok()) {
    out["reason"] = (result.failure->status == MotionStatus::goal_unreachable
                         ? "corner " + std::to_string(result.failed_leg + 1) + ": "
                         : std::string(result.failure->status == MotionStatus::fk_failed
                                           ? "leg " + std::to_string(result.failed_leg + 1) + ": "
                                           : "")) +
                    describe(*result.failure, o.motion.steps);
    out["failed_leg"] = result.failed_leg;
    out["failure"] = failure_to_json(*result.failure);
  }
  json corners = json::array();
  for (const Vector3& c : result.corners_B_mm) corners.push_back(vec(c));
  out["corners_mm"] = std::move(corners);
  json legs = json::array();
  for (size_t k = 0; k < result.legs.size(); ++k) {
    const SpiralLeg& leg = result.legs[k];
    const Vector3& from = result.corners_B_mm[k];
    const Vector3& to = result.corners_B_mm[k + 1];
    json samples = json::array();
    for (const MotionSample& s : leg.path.samples) samples.push_back(sample_to_json(s));
    legs.push_back({{"leg", k},
                    {"from_mm", vec(from)},
                    {"to_mm", vec(to)},
                    {"length_mm", (to - from).norm()},
                    {"deviation", path_deviation_to_json(leg.deviation)},
                    {"samples", std::move(samples)}});
  }
  out["legs"] = std::move(legs);
  if (result.worst_leg >= 0) {
    json worst = path_deviation_to_json(result.worst);
    worst["leg"] = result.worst_leg;
    out["max_deviation"] = std::move(worst);
  } else {
    out["max_deviation"] = nullptr;
  }
  return out;
}

// ---- Workspace maps --------------------------------------------------------------------------

MapRequest map_request_from_json(const json& request) {
  require_object(request, "");
  reject_unknown_fields(request, {"preset", "geometry", "kind", "workspace", "check_stroke", "threads", "start",
                                  "blends", "steps", "max_iterations"}, "");
  MapRequest r;
  r.geometry = geometry_or_preset(request);
  r.kind = map_kind_from_string(read_string(require_field(request, "kind", ""), "/kind"), "/kind");
  if (r.kind == MapKind::conditioning) {
    for (const char* key : {"start", "blends", "steps", "max_iterations"}) {
      if (request.contains(key)) {
        throw InvalidInput(child("", key), excerpt(request[key]), "only a deviation map takes this field");
      }
    }
  }
  r.workspace = workspace_from_json(require_field(request, "workspace", ""), "/workspace");
  const bool check_stroke = read_flag(request, "check_stroke", true);
  const int threads = request.contains("threads") ? read_int(request["threads"], "/threads") : 0;
  validate_threads(threads, "/threads");
  r.conditioning.check_stroke = r.deviation.check_stroke = check_stroke;
  r.conditioning.threads = r.deviation.threads = threads;
  if (r.kind == MapKind::deviation) {
    r.start = pose_or_home(request, "start", r.geometry);
    if (request.contains("blends")) {
      const json& list = require_array(request["blends"], "/blends");
      r.deviation.blends.clear();
      for (size_t k = 0; k < list.size(); ++k) {
        const std::string pointer = child("/blends", k);
        r.deviation.blends.push_back(joint_blend_from_string(read_string(list[k], pointer), pointer));
      }
    }
    r.deviation.steps = read_bounded_integer(request, "steps", 50, 1, kMaxMotionSteps);
    r.deviation.fk.max_iterations = read_bounded_integer(request, "max_iterations", r.deviation.fk.max_iterations, 1, 1000);
    validate_deviation_map_options(r.deviation, r.workspace.poses.size());  // /blends, /workspace
  }
  return r;
}

json deviation_map_to_json(const MapRequest& request, const DeviationMap& map) {
  json out = {{"library_version", HEXAGLIDE_VERSION},
              {"geometry_name", request.geometry.name},
              {"kind", "deviation"},
              {"start", pose_to_json(request.start)},
              {"steps", request.deviation.steps},
              {"grid_shape", json::array({map.nx, map.ny, map.nz})}};
  if (map.start_failure) {
    out["status"] = "start_unreachable";
    out["reason"] = "start pose unreachable: " + describe(*map.start_failure);
  } else if (map.cancelled) {
    out["status"] = "cancelled";
    out["reason"] = "cancelled before every goal was computed";
  } else {
    out["status"] = "ok";
  }
  echo_positions(request.workspace, out);
  json by_blend = json::object();
  if (!map.start_failure && !map.cancelled) {
    for (size_t b = 0; b < map.blends.size(); ++b) {
      const std::vector<DeviationMapPoint>& points = map.points[b];
      const DeviationSummary& s = map.summaries[b];
      json max_mm = json::array(), vector_mm = json::array(), horizontal = json::array(), vertical = json::array(),
           rotation = json::array(), fraction = json::array(), sample = json::array(), failures = json::array();
      for (size_t g = 0; g < points.size(); ++g) {
        const DeviationMapPoint& p = points[g];
        if (!p.ok()) {
          for (json* column : {&max_mm, &vector_mm, &horizontal, &vertical, &rotation, &fraction, &sample}) {
            column->push_back(nullptr);
          }
          failures.push_back({{"index", g},
                              {"status", to_string(p.failure->status)},
                              {"reason", describe(*p.failure, request.deviation.steps)}});
          continue;
        }
        const PathDeviation& d = p.deviation;
        max_mm.push_back(d.max_mm);
        vector_mm.push_back(vec(d.vector_B_mm));
        horizontal.push_back(d.max_horizontal_mm);
        vertical.push_back(d.max_vertical_mm);
        rotation.push_back(d.max_rotation_rad * kDegPerRad);
        fraction.push_back(d.time_fraction);
        sample.push_back(d.sample);
      }
      json summary = {{"ok_points", s.ok_points},
                      {"failed_points", s.failed_points},
                      {"max_mm", s.max_mm},
                      {"max_index", s.max_index},
                      {"max_goal_mm", s.max_index >= 0 ? vec(request.workspace.poses[s.max_index].position_B_mm)
                                                        : json(nullptr)},
                      {"mean_mm", s.mean_mm},
                      {"max_horizontal_mm", s.max_horizontal_mm},
                      {"max_vertical_mm", s.max_vertical_mm}};
      by_blend[to_string(map.blends[b])] = {{"summary", std::move(summary)},
                                            {"max_mm", std::move(max_mm)},
                                            {"vector_mm", std::move(vector_mm)},
                                            {"max_horizontal_mm", std::move(horizontal)},
                                            {"max_vertical_mm", std::move(vertical)},
                                            {"max_rotation_deg", std::move(rotation)},
                                            {"time_fraction", std::move(fraction)},
                                            {"sample", std::move(sample)},
                                            {"failures", std::move(failures)}};
    }
  }
  out["by_blend"] = std::move(by_blend);
  return out;
}

json conditioning_map_to_json(const MapRequest& request, const ConditioningMap& map) {
  json out = {{"library_version", HEXAGLIDE_VERSION},
              {"geometry_name", request.geometry.name},
              {"kind", "conditioning"},
              {"status", map.cancelled ? "cancelled" : "ok"},
              {"grid_shape", json::array({map.nx, map.ny, map.nz})}};
  echo_positions(request.workspace, out);
  if (map.cancelled) return out;
  out["reachable_points"] = map.reachable_points;
  out["global_conditioning_index"] = map.global_conditioning_index;
  json fields = json::object(), statistics = json::object();
  for (const MotionQualityField& f : kMotionQualityFields) {
    json column = json::array();
    for (const ConditioningMapPoint& p : map.points) column.push_back(p.ok() ? finite_or_null(p.quality.*f.member) : json(nullptr));
    fields[f.name] = std::move(column);
    const FieldRange range = field_range(map, f.member);
    statistics[f.name] = {{"min", finite_or_null(range.min)},
                          {"max", finite_or_null(range.max)},
                          {"mean", finite_or_null(range.mean)},
                          {"min_index", range.min_index},
                          {"max_index", range.max_index}};
  }
  out["fields"] = std::move(fields);
  out["statistics"] = std::move(statistics);
  json failures = json::array();
  for (size_t k = 0; k < map.points.size(); ++k) {
    const ConditioningMapPoint& p = map.points[k];
    if (p.ok()) continue;
    IkResult ik;
    ik.failure = p.failure;
    failures.push_back({{"index", k}, {"reason", describe(*p.failure)}, {"ik", ik_result_to_json(ik)["failure"]}});
  }
  out["failures"] = std::move(failures);
  return out;
}

}  // namespace hexaglide::io
