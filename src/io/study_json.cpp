#include "hexaglide/io/study_json.hpp"

#include <cmath>

#include "hexaglide/check/accuracy_budget.hpp"
#include "hexaglide/invalid_input.hpp"
#include "hexaglide/io/geometry_json.hpp"
#include "hexaglide/io/json_reader.hpp"
#include "hexaglide/study/paper_reference.hpp"
#include "hexaglide/units.hpp"

namespace hexaglide::io {
namespace {

GridAxis grid_axis_from_json(const json& value, const std::string& pointer) {
  require_object(value, pointer);
  reject_unknown_fields(value, {"min", "max", "step"}, pointer);
  GridAxis axis;
  axis.min_mm = read_number(require_field(value, "min", pointer), child(pointer, "min"));
  axis.max_mm = read_number(require_field(value, "max", pointer), child(pointer, "max"));
  axis.step_mm = value.contains("step") ? read_number(value["step"], child(pointer, "step")) : 1.0;
  if (!value.contains("step") && axis.max_mm != axis.min_mm) {
    throw InvalidInput(child(pointer, "step"), "missing", "step is required when max differs from min");
  }
  return axis;
}

}  // namespace

void require_reachable(const Geometry& geometry, const Workspace& workspace, const json& workspace_json) {
  try {
    commanded_joints(geometry, workspace);
  } catch (const InvalidInput& e) {
    if (!workspace_json.contains("grid")) throw;  // the pointer names the pose in the list
    // A grid pose has no pointer of its own: name the grid and the pose's position.
    throw InvalidInput("/workspace/grid", e.value(), e.reason());
  }
}

Tolerances tolerances_from_json(const json& value, const std::string& pointer) {
  require_object(value, pointer);
  reject_unknown_fields(value, {"bar_length_mm", "axis_position_mm", "axis_orientation_arcmin",
                                "platform_joint_mm", "joint_zero_offset_mm"}, pointer);
  Tolerances t;
  auto read = [&](const char* key, double& out) {
    if (value.contains(key)) out = read_number(value[key], child(pointer, key));
  };
  read("bar_length_mm", t.bar_length_mm);
  read("axis_position_mm", t.axis_position_mm);
  read("axis_orientation_arcmin", t.axis_orientation_arcmin);
  read("platform_joint_mm", t.platform_joint_mm);
  read("joint_zero_offset_mm", t.joint_zero_offset_mm);
  validate_tolerances(t);  // its pointers are /tolerances/<field>
  return t;
}

json tolerances_to_json(const Tolerances& t) {
  return {{"bar_length_mm", t.bar_length_mm},
          {"axis_position_mm", t.axis_position_mm},
          {"axis_orientation_arcmin", t.axis_orientation_arcmin},
          {"platform_joint_mm", t.platform_joint_mm},
          {"joint_zero_offset_mm", t.joint_zero_offset_mm}};
}

Workspace workspace_from_json(const json& value, const std::string& pointer) {
  require_object(value, pointer);
  reject_unknown_fields(value, {"grid", "poses"}, pointer);
  if (value.contains("grid") == value.contains("poses")) {
    throw InvalidInput(pointer, excerpt(value), "give exactly one of grid and poses");
  }
  if (value.contains("grid")) {
    const std::string gp = child(pointer, "grid");
    const json& g = require_object(value["grid"], gp);
    reject_unknown_fields(g, {"x_mm", "y_mm", "z_mm", "rotation_deg"}, gp);
    WorkspaceGrid grid;
    grid.x = grid_axis_from_json(require_field(g, "x_mm", gp), child(gp, "x_mm"));
    grid.y = grid_axis_from_json(require_field(g, "y_mm", gp), child(gp, "y_mm"));
    grid.z = grid_axis_from_json(require_field(g, "z_mm", gp), child(gp, "z_mm"));
    if (g.contains("rotation_deg")) {
      grid.rotation_rad = read_vector3(g["rotation_deg"], child(gp, "rotation_deg")) / kDegPerRad;
    }
    return workspace_from_grid(grid);
  }
  const std::string pp = child(pointer, "poses");
  const json& list = require_array(value["poses"], pp);
  if (list.size() > static_cast<size_t>(kMaxWorkspacePoses)) {
    throw InvalidInput(pp, std::to_string(list.size()) + " poses",
                       "more than " + std::to_string(kMaxWorkspacePoses) + " poses");
  }
  std::vector<Pose> poses;
  poses.reserve(list.size());
  for (size_t k = 0; k < list.size(); ++k) poses.push_back(pose_from_json(list[k], child(pp, k)));
  return workspace_from_poses(std::move(poses));
}

void require_study_size(size_t poses, int samples_per_pose, const std::string& samples_pointer,
                        const std::string& scope) {
  const double solves = static_cast<double>(poses) * samples_per_pose;
  if (solves > kMaxStudySolves) {
    throw InvalidInput(samples_pointer, std::to_string(samples_per_pose),
                       "poses x samples = " + std::to_string(static_cast<long long>(solves)) + " FK solves; " + scope +
                           " may hold at most 1e9");
  }
}

StudyRequest study_request_from_json(const json& request, bool check_reachability) {
  require_object(request, "");
  reject_unknown_fields(request, {"preset", "geometry", "tolerances", "workspace", "samples_per_pose", "seed",
                                  "z_reference", "threads"}, "");
  StudyRequest r;
  r.geometry = geometry_or_preset(request);
  r.options.tolerances = tolerances_from_json(require_field(request, "tolerances", ""), "/tolerances");
  r.workspace = workspace_from_json(require_field(request, "workspace", ""), "/workspace");
  if (request.contains("samples_per_pose")) {
    r.options.samples_per_pose = read_int(request["samples_per_pose"], "/samples_per_pose");
  }
  if (request.contains("seed")) r.options.seed = read_seed(request["seed"], "/seed");
  if (request.contains("z_reference")) {
    r.options.z_reference = parse_enum<ZReference>(read_string(request["z_reference"], "/z_reference"), "/z_reference");
  }
  if (request.contains("threads")) {
    r.options.threads = read_int(request["threads"], "/threads");
  }
  validate_study_options(r.options);
  require_study_size(r.workspace.poses.size(), r.options.samples_per_pose, "/samples_per_pose", "a study");
  if (check_reachability) require_reachable(r.geometry, r.workspace, request["workspace"]);
  return r;
}

json components_to_json(const Vector6& d) {
  json out = json::object();
  for (int j = 0; j < 6; ++j) out[kDeviationComponentNames[j]] = d[j] * component_interface_scale(j);
  return out;
}

// As components_to_json, with null for a component that is not a finite number.
json components_or_null_to_json(const Vector6& d) {
  json out = components_to_json(d);
  for (auto& [key, value] : out.items()) {
    if (!std::isfinite(value.get<double>())) value = nullptr;
  }
  return out;
}

json statistics_to_json(const std::array<FieldStatistics, 6>& statistics) {
  json out = json::object();
  for (int j = 0; j < 6; ++j) {
    const double k = component_interface_scale(j);
    out[kDeviationComponentNames[j]] = {{"max", statistics[j].max * k}, {"mean", statistics[j].mean * k},
                               {"s", statistics[j].s * k}};
  }
  return out;
}

json study_result_to_json(const StudyRequest& request, const StudyResult& result,
                          const FirstOrderResult* first_order) {
  json poses = json::array();
  for (size_t k = 0; k < result.poses.size(); ++k) {
    const PoseStudy& p = result.poses[k];
    json entry = pose_to_json(p.nominal);
    entry["max_abs_deviation"] = components_to_json(p.max_abs_deviation);
    // Mean and quantile of |deviation| over the samples (issue 14); NaN bounds are written as null.
    entry["mean_abs_deviation"] = components_to_json(p.mean_abs_deviation);
    entry["quantile_abs_deviation"] = {{"estimate", components_to_json(p.quantile_abs_deviation)},
                                       {"low", components_or_null_to_json(p.quantile_low)},
                                       {"high", components_or_null_to_json(p.quantile_high)}};
    entry["worst_sample"] = p.worst_sample;
    entry["worst_sample_deviation"] = components_to_json(p.worst_sample_deviation);
    entry["failed_samples"] = p.failed_samples;
    if (first_order) {
      const FirstOrderPose& f = first_order->poses[k];
      entry["first_order"] = {{"worst_case", components_to_json(f.worst_case)},
                              {"rms", components_to_json(f.rms)},
                              {"worst_case_horizontal_mm", f.worst_case_horizontal_mm},
                              {"horizontal_amplification", f.horizontal_amplification},
                              {"singular", f.singular}};
    }
    poses.push_back(entry);
  }
  json out = {
      {"library_version", HEXAGLIDE_VERSION},
      {"geometry_name", request.geometry.name},
      {"seed", request.options.seed},
      {"samples_per_pose", request.options.samples_per_pose},
      {"z_reference", to_string(request.options.z_reference)},
      {"tolerances", tolerances_to_json(request.options.tolerances)},
      {"grid_shape", json::array({request.workspace.nx, request.workspace.ny, request.workspace.nz})},
      {"statistics", statistics_to_json(result.statistics)},
      {"failed_samples", result.total_failed_samples},
      // What the per-pose maps' quantile is, and how many samples make the per-pose maximum an
      // upper bound of that quantile with that confidence (Wilks: 1 − q^n ≥ c).
      {"sampling", {{"quantile", request.options.quantile},
                    {"confidence", request.options.quantile_confidence},
                    {"samples_for_max_to_bound_quantile",
                     required_quantile_samples(request.options.quantile, request.options.quantile_confidence)}}},
      {"cancelled", result.cancelled},
      {"poses", poses}};
  if (first_order) {
    const FieldStatistics& a = first_order->horizontal_amplification_statistics;
    out["first_order"] = {{"worst_case_statistics", statistics_to_json(first_order->worst_case_statistics)},
                          {"horizontal_amplification", {{"max", a.max}, {"mean", a.mean}, {"s", a.s}}}};
  }
  return out;
}

json paper_tables_to_json() {
  json tables = json::object();
  for (StudySource source : kStudySources) {
    const PaperTable& t = paper_table(source);
    json table = {{"title", t.title}, {"tolerances", tolerances_to_json(paper_tolerances(source))}};
    for (int j = 0; j < 6; ++j) {
      table[kDeviationComponentNames[j]] = {
          {"max", t.statistics[j].max}, {"mean", t.statistics[j].mean}, {"s", t.statistics[j].s}};
    }
    tables[to_string(source)] = table;
  }
  const Geometry prototype = paper_prototype();
  const WorkspaceGrid grid = paper_grid(prototype.home.position_B_mm.z());
  auto axis = [](const GridAxis& a) { return json{{"min", a.min_mm}, {"max", a.max_mm}, {"step", a.step_mm}}; };
  return {{"source", "Polikarpov, Mehmood, Deuse: Application-Oriented Analysis of Hexaglide Pose Accuracy "
                     "in Through-Hole Assembly of Electronic Components. Actuators 2025, 14, 446"},
          {"preset", prototype.name},
          {"samples_per_pose", kPaperSamplesPerPose},
          {"z_reference", to_string(kPaperZReference)},
          {"workspace", {{"grid", {{"x_mm", axis(grid.x)}, {"y_mm", axis(grid.y)}, {"z_mm", axis(grid.z)}}}}},
          {"tables", tables}};
}

}  // namespace hexaglide::io
