// The JSON form of a tolerance study request and of its result (study + first-order).
#pragma once

#include <nlohmann/json_fwd.hpp>

#include "hexaglide/study/first_order.hpp"
#include "hexaglide/study/tolerance_study.hpp"

namespace hexaglide::io {

struct StudyRequest {
  Geometry geometry;
  Workspace workspace;
  StudyOptions options;
};

// {"preset": "paper-prototype"} or {"geometry": {...}},
// "tolerances": {"bar_length_mm", "axis_position_mm", "axis_orientation_arcmin",
//                "platform_joint_mm", "joint_zero_offset_mm"} (absent: 0),
// "workspace": {"grid": {"x_mm"|"y_mm"|"z_mm": {"min", "max", "step"}, "rotation_deg": [..]}}
//           or {"poses": [{"position_mm": [..], "rotation_deg": [..]}, ...]},
// "samples_per_pose" (default 100), "seed" (default 1), "z_reference" ("nominal" default,
// or "first_sample"), "threads" (default 0: all cores). Throws InvalidInput, also when poses ×
// samples exceeds kMaxStudySolves or (check_reachability) a workspace pose is unreachable or
// beyond a stroke.
StudyRequest study_request_from_json(const nlohmann::json& request, bool check_reachability = true);

// The largest Monte Carlo a request may ask for: poses × samples per pose FK solves (for a check, per
// candidate). One rule for the study and the check requests: require_study_size.
constexpr double kMaxStudySolves = 1e9;

// Throws InvalidInput(samples_pointer, samples_per_pose, "poses x samples = N FK solves; <scope> may
// hold at most 1e9") when poses × samples_per_pose exceeds kMaxStudySolves; scope names the request
// ("a study", "a check (per candidate)").
void require_study_size(size_t poses, int samples_per_pose, const std::string& samples_pointer,
                        const std::string& scope);

// Throws InvalidInput if the nominal geometry cannot reach a workspace pose: pointer
// "/workspace/poses/<k>" for a pose list, "/workspace/grid" (value: the position) for a grid.
void require_reachable(const Geometry& geometry, const Workspace& workspace, const nlohmann::json& workspace_json);

Tolerances tolerances_from_json(const nlohmann::json& value, const std::string& pointer);
nlohmann::json tolerances_to_json(const Tolerances& tolerances);
Workspace workspace_from_json(const nlohmann::json& value, const std::string& pointer);

// A 6-component deviation as {"dx_mm", "dy_mm", "dz_mm", "rx_deg", "ry_deg", "rz_deg"}
// (input in mm and rad, as the core returns it).
nlohmann::json components_to_json(const Vector6& deviation_mm_rad);
nlohmann::json statistics_to_json(const std::array<FieldStatistics, 6>& statistics_mm_rad);

// Everything needed to reproduce and read the study: options echoed, statistics, per-pose
// fields, worst samples, and the first-order bounds when `first_order` is given.
nlohmann::json study_result_to_json(const StudyRequest& request, const StudyResult& result,
                                    const FirstOrderResult* first_order);

// The paper's Tables 3–6 with their set-up (preset, samples per pose, z reference, grid and the
// tolerances of each source): the body of GET /reference/paper-tables.
nlohmann::json paper_tables_to_json();

}  // namespace hexaglide::io
