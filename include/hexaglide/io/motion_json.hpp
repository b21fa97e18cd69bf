// The JSON form of motion, spiral-search and workspace-map requests and of their results.
#pragma once

#include <nlohmann/json_fwd.hpp>

#include "hexaglide/enum_names.hpp"
#include "hexaglide/motion/path_deviation.hpp"
#include "hexaglide/motion/spiral_search.hpp"
#include "hexaglide/motion/workspace_maps.hpp"

namespace hexaglide::io {

// Poses are {"position_mm": [x, y, z], "rotation_deg": [rx, ry, rz]} (rotation optional, zero)
// as in geometry_json.hpp; "preset" | "geometry" as in every request. Every reader validates
// every field, rejects unknown ones and throws InvalidInput naming the JSON pointer.
// Non-finite result values (e.g. κ at a singularity) are written as null.

// ---- One move --------------------------------------------------------------------------------
// Request:
//   {"preset": "paper-prototype" | "geometry": {...},
//    "start": pose (default: the geometry's home), "goal": pose (required),
//    "space": "joint" (default) | "task",
//    "blend": "linear" (default) | "smoothstep" | "equal_velocity" (joint only),
//    "steps": 50 (1..100000), "check_stroke": true, "max_iterations": 30 (1..1000)}
// Result:
//   {"library_version", "geometry_name", "space", "blend", "steps", "start": pose, "goal": pose,
//    "status": "ok" | "start_unreachable" | "goal_unreachable" | "pose_unreachable" | "fk_failed",
//    "reason": "..." and "failure": {"sample": k, "ik": {"kind", "leg", "message", ...} |
//                                    "fk_status": "...", "residual_mm": r}   (only when not ok),
//    "samples": [{"time_fraction": s, "q_mm": [6], "position_mm": [3], "rotation_deg": [3],
//                 "deviation_mm": [3] (from the start–goal segment), "fk_iterations": n}, ...]
//               (all steps + 1 when ok, else those before the failure),
//    "deviation": deviation (only when ok)}
// where deviation = {"max_mm", "vector_mm": [3], "sample", "time_fraction", "segment_fraction",
//                    "position_mm": [3], "max_horizontal_mm", "max_vertical_mm", "max_rotation_deg"}.
// A route: r = motion_request_from_json(body);
//          motion_result_to_json(r, evaluate_move(r.geometry, r.start, r.goal, r.space, r.options)).
struct MotionRequest {
  Geometry geometry;
  Pose start;
  Pose goal;
  MoveSpace space = MoveSpace::joint;
  MotionOptions options;
};
MotionRequest motion_request_from_json(const nlohmann::json& request);
nlohmann::json motion_result_to_json(const MotionRequest& request, const MoveEvaluation& evaluation);

// ---- Spiral search ---------------------------------------------------------------------------
// Request:
//   {"preset" | "geometry", "center": pose (default: home),
//    "step_mm": 1 (> 0, required), "max_radius_mm": 5 (≥ step_mm, required),
//    "direction": "ccw" (default) | "cw", "start_direction": "+x" (default) | "+y" | "-x" | "-y"
//    (axes of the spiral frame), "yaw_deg": 0 (spiral frame about B's z),
//    "blend": "linear" (default) | "smoothstep" | "equal_velocity", "steps_per_leg": 20
//    (1..100000), "check_stroke": true, "max_iterations": 30}
//   At most 10000 legs and 1e6 samples (legs × (steps_per_leg + 1)).
// Result:
//   {"library_version", "geometry_name", "center": pose, "step_mm", "max_radius_mm", "direction",
//    "start_direction", "yaw_deg", "blend", "steps_per_leg",
//    "status": as a move's, "reason", "failed_leg", "failure" (only when not ok),
//    "corners_mm": [[x, y, z], ...] (the ideal spiral, center first),
//    "legs": [{"leg": k, "from_mm": [3], "to_mm": [3], "length_mm", "deviation": deviation,
//              "samples": [{"time_fraction", "q_mm", "position_mm", "rotation_deg",
//                           "fk_iterations"}, ...]}, ...],
//    "max_deviation": deviation + {"leg": k}, or null if no leg ran}
// A route: r = spiral_request_from_json(body);
//          spiral_result_to_json(r, spiral_search(r.geometry, r.center, r.options)).
struct SpiralRequest {
  Geometry geometry;
  Pose center;
  SpiralOptions options;
};
SpiralRequest spiral_request_from_json(const nlohmann::json& request);
nlohmann::json spiral_result_to_json(const SpiralRequest& request, const SpiralResult& result);

// ---- Workspace maps --------------------------------------------------------------------------
// Request:
//   {"preset" | "geometry", "kind": "deviation" | "conditioning" (required),
//    "workspace": {"grid": {...}} | {"poses": [...]} (as a study's; ≤ 1e6 points; required):
//                 the goals (deviation) or the evaluated poses (conditioning),
//    "check_stroke": true, "threads": 0 (0..1024; 0: all cores; results do not depend on it),
//    deviation only: "start": pose (default: home),
//                    "blends": ["linear", "smoothstep", "equal_velocity"] (default: all three),
//                    "steps": 50, "max_iterations": 30}
//   Deviation maps hold at most 1e6 moves (goals × blends) and 1e8 FK solves (× steps).
// Deviation result:
//   {"library_version", "geometry_name", "kind": "deviation", "status": "ok" |
//    "start_unreachable" | "cancelled", "reason" (if not ok), "start": pose, "steps",
//    "grid_shape": [nx, ny, nz] (x fastest), "positions_mm": [[3], ...], "rotations_deg": [[3], ...],
//    "by_blend": {"<blend>": {"summary": {"ok_points", "failed_points", "max_mm", "max_index",
//                                         "max_goal_mm": [3] | null, "mean_mm",
//                                         "max_horizontal_mm", "max_vertical_mm"},
//                             per goal, null where the move failed: "max_mm": [..],
//                             "vector_mm": [[3], ..], "max_horizontal_mm": [..],
//                             "max_vertical_mm": [..], "max_rotation_deg": [..],
//                             "time_fraction": [..], "sample": [..],
//                             "failures": [{"index", "status", "reason"}, ...]}, ...}}
// Conditioning result:
//   {"library_version", "geometry_name", "kind": "conditioning", "status": "ok" | "cancelled",
//    "grid_shape", "positions_mm", "rotations_deg", "reachable_points",
//    "global_conditioning_index",
//    "fields": {"condition_number", "inverse_condition_number", "manipulability",
//               "horizontal_amplification", "vertical_amplification", "horizontal_worst_case",
//               "vertical_worst_case", "nonlinearity_index", "curvature_per_mm"}: each a list
//               per point, null where unreachable or non-finite,
//    "statistics": {"<field>": {"min", "max", "mean", "min_index", "max_index"}, ...},
//    "failures": [{"index", "reason", "ik": {...}}, ...]}
// A route: r = map_request_from_json(body); then by r.kind
//   deviation_map_to_json(r, deviation_map(r.geometry, r.start, r.workspace, r.deviation)) or
//   conditioning_map_to_json(r, conditioning_map(r.geometry, r.workspace, r.conditioning));
// set r.deviation.progress / r.conditioning.progress for a job's progress and cancellation.
enum class MapKind { deviation, conditioning };
}  // namespace hexaglide::io

namespace hexaglide {
template <>
struct EnumNames<io::MapKind> {
  static constexpr EnumName<io::MapKind> table[] = {
      {io::MapKind::deviation, "deviation"},
      {io::MapKind::conditioning, "conditioning"},
  };
  static constexpr const char* hint = "";
};
}  // namespace hexaglide

namespace hexaglide::io {
const char* to_string(MapKind kind);

struct MapRequest {
  Geometry geometry;
  MapKind kind = MapKind::deviation;
  Workspace workspace;
  Pose start;  // deviation maps
  DeviationMapOptions deviation;
  ConditioningMapOptions conditioning;
};
MapRequest map_request_from_json(const nlohmann::json& request);
nlohmann::json deviation_map_to_json(const MapRequest& request, const DeviationMap& map);
nlohmann::json conditioning_map_to_json(const MapRequest& request, const ConditioningMap& map);

// Names used by the readers (and the CLI): throw InvalidInput(pointer, text, ...) if unknown.
JointBlend joint_blend_from_string(const std::string& text, const std::string& pointer);
MoveSpace move_space_from_string(const std::string& text, const std::string& pointer);
SpiralTurn spiral_turn_from_string(const std::string& text, const std::string& pointer);
SpiralStart spiral_start_from_string(const std::string& text, const std::string& pointer);
MapKind map_kind_from_string(const std::string& text, const std::string& pointer);

nlohmann::json path_deviation_to_json(const PathDeviation& deviation);

}  // namespace hexaglide::io
