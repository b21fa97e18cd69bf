#include "hexaglide/io/check_json.hpp"

#include <cmath>

#include "hexaglide/invalid_input.hpp"
#include "hexaglide/io/geometry_json.hpp"
#include "hexaglide/io/json_reader.hpp"
#include "hexaglide/io/recording_csv.hpp"
#include "hexaglide/io/study_json.hpp"

namespace hexaglide::io {
namespace {

json number_or_null(double v) { return std::isfinite(v) ? json(v) : json(nullptr); }

Limit limit_from_json(const json& value, const std::string& pointer) {
  require_object(value, pointer);
  Limit limit;
  limit.name = read_string(require_field(value, "name", pointer), child(pointer, "name"));
  const std::string quantity = read_string(require_field(value, "quantity", pointer), child(pointer, "quantity"));
  if (!limit_quantity_from_name(quantity, &limit.quantity)) {
    std::string known;
    for (int k = 0; k < kLimitQuantities; ++k) known += std::string(k ? ", " : "") + limit_quantity_info(k).name;
    throw InvalidInput(child(pointer, "quantity"), quantity, "unknown quantity; expected one of " + known);
  }
  const LimitQuantityInfo& info = limit_quantity_info(limit.quantity);
  if (is_quantile(limit.quantity)) {
    reject_unknown_fields(value, {"name", "quantity", "description", "quantile", info.limit_key}, pointer);
    limit.quantile = read_number(require_field(value, "quantile", pointer), child(pointer, "quantile"));
  } else {
    reject_unknown_fields(value, {"name", "quantity", "description", info.limit_key}, pointer);
  }
  if (value.contains("description")) read_string(value["description"], child(pointer, "description"));
  if (!value.contains(info.limit_key)) {
    throw InvalidInput(child(pointer, info.limit_key), "missing",
                       std::string("a ") + info.name + " limit is given as " + info.limit_key + " (" + info.unit + ")");
  }
  limit.limit = read_number(value[info.limit_key], child(pointer, info.limit_key));
  return limit;
}

AccuracyBudget budget_from_root(const json& value) {
  require_object(value, "");
  reject_unknown_fields(value, {"name", "description", "tolerances", "workspace", "workspace_origin", "monte_carlo",
                                "limits"}, "");
  AccuracyBudget b;
  if (value.contains("name")) b.name = read_string(value["name"], "/name");
  if (value.contains("description")) read_string(value["description"], "/description");
  b.tolerances = tolerances_from_json(require_field(value, "tolerances", ""), "/tolerances");
  b.workspace = workspace_from_json(require_field(value, "workspace", ""), "/workspace");
  if (value.contains("workspace_origin")) {
    const std::string o = read_string(value["workspace_origin"], "/workspace_origin");
    if (o == "base") b.workspace_origin = WorkspaceOrigin::base;
    else if (o == "home") b.workspace_origin = WorkspaceOrigin::home;
    else throw InvalidInput("/workspace_origin", o, "expected base (poses in the base frame) or home (offsets from home)");
  }
  if (value.contains("monte_carlo")) {
    const json& mc = require_object(value["monte_carlo"], "/monte_carlo");
    reject_unknown_fields(mc, {"samples_per_pose", "seed", "confidence", "threads"}, "/monte_carlo");
    // The ranges are validate_accuracy_budget's (below); here only the type.
    if (mc.contains("samples_per_pose")) {
      b.monte_carlo.samples_per_pose = read_int(mc["samples_per_pose"], "/monte_carlo/samples_per_pose");
    }
    if (mc.contains("seed")) b.monte_carlo.seed = read_seed(mc["seed"], "/monte_carlo/seed");
    if (mc.contains("confidence")) b.monte_carlo.confidence = read_number(mc["confidence"], "/monte_carlo/confidence");
    if (mc.contains("threads")) b.monte_carlo.threads = read_int(mc["threads"], "/monte_carlo/threads");
  }
  const json& limits = require_array(require_field(value, "limits", ""), "/limits");
  for (size_t k = 0; k < limits.size(); ++k) b.limits.push_back(limit_from_json(limits[k], child("/limits", k)));
  require_study_size(b.workspace.poses.size(), b.monte_carlo.samples_per_pose, "/monte_carlo/samples_per_pose",
                     "a check (per candidate)");
  validate_accuracy_budget(b);
  return b;
}

json pose_json(const Workspace& ws, int index) {
  if (index < 0 || index >= static_cast<int>(ws.poses.size())) return nullptr;
  json p = pose_to_json(ws.poses[static_cast<size_t>(index)]);
  p["index"] = index;
  return p;
}

}  // namespace

AccuracyBudget accuracy_budget_from_json(const json& value, const std::string& pointer) {
  try {
    return budget_from_root(value);
  } catch (const InvalidInput& e) {
    if (pointer.empty()) throw;
    throw InvalidInput(pointer + e.pointer(), e.value(), e.reason());
  }
}

json accuracy_budget_to_json(const AccuracyBudget& b) {
  json limits = json::array();
  for (const Limit& l : b.limits) {
    const LimitQuantityInfo& info = limit_quantity_info(l.quantity);
    json entry = {{"name", l.name}, {"quantity", info.name}, {info.limit_key, l.limit}};
    if (is_quantile(l.quantity)) entry["quantile"] = l.quantile;
    limits.push_back(entry);
  }
  json poses = json::array();
  for (const Pose& p : b.workspace.poses) poses.push_back(pose_to_json(p));
  return {{"name", b.name},
          {"tolerances", tolerances_to_json(b.tolerances)},
          {"workspace", {{"poses", poses}}},
          {"workspace_origin", b.workspace_origin == WorkspaceOrigin::home ? "home" : "base"},
          {"monte_carlo",
           {{"samples_per_pose", b.monte_carlo.samples_per_pose},
            {"seed", b.monte_carlo.seed},
            {"confidence", b.monte_carlo.confidence},
            {"threads", b.monte_carlo.threads}}},
          {"limits", limits}};
}

PredictedAccuracy predicted_accuracy_from_model_json(const json& model, const std::string& source,
                                                     const std::string& pointer) {
  require_object(model, pointer);
  const std::string p = child(pointer, "predicted_accuracy_mm");
  const double a = read_number(require_field(model, "predicted_accuracy_mm", pointer), p);
  if (!(a >= 0.0)) throw InvalidInput(p, value_text(a), "a predicted accuracy is a non-negative RMS in mm");
  if (model.contains("geometry")) geometry_from_json(model["geometry"], child(pointer, "geometry"));
  return {a, source};
}

CheckRequest check_request_from_json(const json& request) {
  require_object(request, "");
  reject_unknown_fields(request, {"budget", "candidates", "calibrated_model", "recording_csv"}, "");
  CheckRequest r;
  r.budget = accuracy_budget_from_json(require_field(request, "budget", ""), "/budget");
  NamedGeometries list =
      named_geometries_from_json(require_field(request, "candidates", ""), "/candidates", kMaxCheckCandidates);
  r.names = std::move(list.names);
  r.candidates = std::move(list.geometries);
  if (request.contains("calibrated_model")) {
    r.predicted = predicted_accuracy_from_model_json(request["calibrated_model"], "calibrated model in the request",
                                                     "/calibrated_model");
  }
  if (request.contains("recording_csv")) {
    if (r.predicted) throw InvalidInput("/recording_csv", "given", "give calibrated_model or recording_csv, not both");
    const std::string csv = read_string(request["recording_csv"], "/recording_csv");
    try {
      r.recording = recording_from_csv(csv);
    } catch (const InvalidInput& e) {
      // The CSV reader's value may be empty (a missing column): then show the text's start.
      throw InvalidInput("/recording_csv", e.value().empty() ? excerpt(json(csv.substr(0, 60))) : e.value(),
                         e.pointer() + ": " + e.reason());
    }
  }
  try {
    require_predicted_accuracy(r.budget, r.predicted.has_value() || r.recording.has_value());
  } catch (const InvalidInput& e) {
    throw InvalidInput("/budget" + e.pointer(), e.value(),
                       e.reason() + " (give calibrated_model or recording_csv in the request)");
  }
  return r;
}

json check_result_to_json(const AccuracyBudget& b, const std::vector<CandidateCheck>& checks) {
  json candidates = json::array();
  bool all = true;
  for (const CandidateCheck& c : checks) {
    json limits = json::array();
    for (const LimitCheck& l : c.limits) {
      const Limit& limit = b.limits[static_cast<size_t>(l.limit_index)];
      const LimitQuantityInfo& info = limit_quantity_info(limit.quantity);
      json entry = {{"name", limit.name},
                    {"quantity", info.name},
                    {"unit", info.unit},
                    {"bound", info.upper ? "upper" : "lower"},
                    {"limit", limit.limit},
                    {"limit_key", info.limit_key},
                    {"measured", number_or_null(l.measured)},
                    {"margin", number_or_null(l.margin)},
                    {"passed", l.passed},
                    {"where", l.where},
                    {"pose", pose_json(c.workspace, l.pose_index)},
                    {"at_home", l.at_home},
                    {"detail", l.detail}};
      if (is_quantile(limit.quantity)) {
        entry["quantile"] = limit.quantile;
        entry["quantile_estimate"] = number_or_null(l.samples > 0 ? l.quantile_estimate : NAN);
        entry["samples"] = l.samples;
      }
      limits.push_back(entry);
    }
    all = all && c.passed();
    candidates.push_back({{"name", c.name},
                          {"passed", c.passed()},
                          {"failed_limits", c.failed_limits()},
                          {"unreachable_poses", c.unreachable_poses},
                          {"limits", limits}});
  }
  return {{"library_version", HEXAGLIDE_VERSION},
          {"budget",
           {{"name", b.name},
            {"seed", b.monte_carlo.seed},
            {"samples_per_pose", b.monte_carlo.samples_per_pose},
            {"confidence", b.monte_carlo.confidence},
            {"workspace_origin", b.workspace_origin == WorkspaceOrigin::home ? "home" : "base"},
            {"poses", b.workspace.poses.size()},
            {"tolerances", tolerances_to_json(b.tolerances)}}},
          {"passed", all},
          {"candidates", candidates}};
}

}  // namespace hexaglide::io
