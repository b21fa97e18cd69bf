#include "hexaglide/io/optimizer_json.hpp"

#include <cmath>

#include "hexaglide/invalid_input.hpp"
#include "hexaglide/io/geometry_json.hpp"
#include "hexaglide/io/json_reader.hpp"
#include "hexaglide/io/study_json.hpp"
#include "hexaglide/study/paper_reference.hpp"
#include "hexaglide/units.hpp"

namespace hexaglide::io {
namespace {

bool read_bool(const json& value, const std::string& pointer) {
  if (!value.is_boolean()) {
    throw InvalidInput(pointer, excerpt(value), std::string("must be true or false, not ") + value.type_name());
  }
  return value.get<bool>();
}

long long read_integer_in(const json& value, const std::string& pointer, long long min, long long max) {
  const long long v = read_integer(value, pointer);
  if (v < min || v > max) {
    throw InvalidInput(pointer, std::to_string(v),
                       "must be an integer from " + std::to_string(min) + " to " + std::to_string(max));
  }
  return v;
}

// The optimizer's seeds: exact in a JSON number (0 to 2^53).
std::uint64_t read_exact_seed(const json& value, const std::string& pointer) {
  return static_cast<std::uint64_t>(read_integer_in(value, pointer, 0, 9007199254740992LL));
}

json number_or_null(double v) { return std::isfinite(v) ? json(v) : json(nullptr); }

void apply_variable_spec(DesignVariable& v, const json& spec, const std::string& pointer) {
  require_object(spec, pointer);
  reject_unknown_fields(spec, {"free", "min", "max", "max_change"}, pointer);
  if (spec.contains("free")) v.free = read_bool(spec["free"], child(pointer, "free"));
  const bool has_bounds = spec.contains("min") || spec.contains("max");
  if (has_bounds && spec.contains("max_change")) {
    throw InvalidInput(child(pointer, "max_change"), excerpt(spec["max_change"]),
                       "give min and max, or max_change, not both");
  }
  if (spec.contains("min")) v.min = read_number(spec["min"], child(pointer, "min"));
  if (spec.contains("max")) v.max = read_number(spec["max"], child(pointer, "max"));
  if (spec.contains("max_change")) {
    const double d = read_number(spec["max_change"], child(pointer, "max_change"));
    if (!(d > 0.0)) throw InvalidInput(child(pointer, "max_change"), excerpt(spec["max_change"]), "must be positive");
    v.min = v.start - d;
    v.max = v.start + d;
  }
  // The core's rule, at the pointer of the spec that set the bounds (a group's, for a group).
  validate_variable_bounds(v, pointer);
}

DesignSpace design_space_from_json(const json& value, const Geometry& start, const std::string& pointer) {
  require_object(value, pointer);
  reject_unknown_fields(value, {"parameterization", "variables"}, pointer);
  Parameterization p = Parameterization::symmetric;
  if (value.contains("parameterization")) {
    const std::string pp = child(pointer, "parameterization");
    p = parse_enum<Parameterization>(read_string(value["parameterization"], pp), pp);
  }
  DesignSpace space = default_design_space(start, p);
  if (!value.contains("variables")) return space;
  const std::string vp = child(pointer, "variables");
  const json& vars = require_object(value["variables"], vp);
  // Groups (free: a name without its leg prefix) first, then single variables.
  for (int pass = 0; pass < 2; ++pass) {
    for (auto it = vars.begin(); it != vars.end(); ++it) {
      const int index = find_variable(space, it.key());
      if (pass == 1 && index >= 0) apply_variable_spec(space.variables[index], it.value(), child(vp, it.key()));
      if (pass == 0 && index < 0) {
        int matched = 0;
        if (p == Parameterization::free) {
          for (DesignVariable& v : space.variables) {
            const size_t dot = v.name.find('.');
            if (dot != std::string::npos && v.name.compare(0, 3, "leg") == 0 && v.name.substr(dot + 1) == it.key()) {
              apply_variable_spec(v, it.value(), child(vp, it.key()));
              ++matched;
            }
          }
        }
        if (matched == 0) {
          std::string list;
          for (const DesignVariable& v : space.variables) {
            if (p == Parameterization::free && v.name.rfind("leg", 0) == 0 && v.name.compare(0, 5, "leg0.") != 0) continue;
            list += (list.empty() ? "" : ", ") + v.name;
          }
          throw InvalidInput(child(vp, it.key()), excerpt(it.value()),
                             std::string("unknown design variable of the ") + to_string(p) +
                                 " parameterization; known: " + list + (p == Parameterization::free ? ", ... (legs 0-5)" : ""));
        }
      }
    }
  }
  return space;
}

ObjectiveOptions objective_from_json(const json& value, const std::string& pointer) {
  require_object(value, pointer);
  reject_unknown_fields(value, {"kind", "horizontal_weight", "vertical_weight", "yaw_weight_mm_per_deg",
                                "samples_per_pose", "seed"}, pointer);
  ObjectiveOptions o;
  if (value.contains("kind")) {
    o.kind = parse_enum<ObjectiveKind>(read_string(value["kind"], child(pointer, "kind")), child(pointer, "kind"));
  }
  auto weight = [&](const char* key, double& out) {
    if (!value.contains(key)) return;
    out = read_number(value[key], child(pointer, key));  // the range is validate_optimization_request's
  };
  weight("horizontal_weight", o.horizontal_weight);
  weight("vertical_weight", o.vertical_weight);
  weight("yaw_weight_mm_per_deg", o.yaw_weight_mm_per_deg);
  if (value.contains("samples_per_pose")) {
    o.monte_carlo_samples_per_pose =
        read_int(value["samples_per_pose"], child(pointer, "samples_per_pose"));
  }
  if (value.contains("seed")) o.monte_carlo_seed = read_exact_seed(value["seed"], child(pointer, "seed"));
  return o;
}

void constraints_from_json(const json& value, const std::string& pointer, DesignConstraints& c) {
  require_object(value, pointer);
  for (auto it = value.begin(); it != value.end(); ++it) {
    int kind = -1;
    for (int k = 0; k < kConstraintKinds; ++k) {
      if (it.key() == constraint_info(k).name) kind = k;
    }
    const std::string cp = child(pointer, it.key());
    if (kind < 0) {
      std::string list;
      for (int k = 0; k < kConstraintKinds; ++k) list += (k ? ", " : "") + std::string(constraint_info(k).name);
      throw InvalidInput(cp, excerpt(it.value()), "unknown constraint; known: " + list);
    }
    const ConstraintInfo& info = constraint_info(kind);
    const json& spec = require_object(it.value(), cp);
    reject_unknown_fields(spec, {"enabled", info.limit_name}, cp);
    if (spec.contains("enabled")) c.settings[kind].enabled = read_bool(spec["enabled"], child(cp, "enabled"));
    if (spec.contains(info.limit_name)) {
      c.settings[kind].limit = read_number(spec[info.limit_name], child(cp, info.limit_name));
    }
  }
}

void search_from_json(const json& value, const std::string& pointer, SearchOptions& s) {
  require_object(value, pointer);
  reject_unknown_fields(value, {"method", "starts", "seed", "max_evaluations", "time_limit_s", "relative_tolerance",
                                "threads"}, pointer);
  if (value.contains("method")) {
    s.method = parse_enum<SearchMethod>(read_string(value["method"], child(pointer, "method")), child(pointer, "method"));
  }
  if (value.contains("starts")) s.starts = read_int(value["starts"], child(pointer, "starts"));
  if (value.contains("seed")) s.seed = read_exact_seed(value["seed"], child(pointer, "seed"));
  if (value.contains("max_evaluations")) {
    s.max_evaluations = read_integer(value["max_evaluations"], child(pointer, "max_evaluations"));
  }
  if (value.contains("time_limit_s")) s.time_limit_s = read_number(value["time_limit_s"], child(pointer, "time_limit_s"));
  if (value.contains("relative_tolerance")) {
    s.relative_tolerance = read_number(value["relative_tolerance"], child(pointer, "relative_tolerance"));
  }
  if (value.contains("threads")) s.threads = read_int(value["threads"], child(pointer, "threads"));
}

json values_json(const DesignSpace& space, const Eigen::VectorXd& values) {
  json out = json::object();
  for (size_t k = 0; k < space.variables.size(); ++k) out[space.variables[k].name] = values[k];
  return out;
}

json objective_json(const ObjectiveOptions& o) {
  json out = {{"kind", to_string(o.kind)},
              {"horizontal_weight", o.horizontal_weight},
              {"vertical_weight", o.vertical_weight},
              {"yaw_weight_mm_per_deg", o.yaw_weight_mm_per_deg}};
  if (o.kind == ObjectiveKind::monte_carlo) {
    out["samples_per_pose"] = o.monte_carlo_samples_per_pose;
    out["seed"] = o.monte_carlo_seed;
  }
  return out;
}

json criteria_constraints_json(const DesignCriteria& c) {
  json out = json::array();
  for (int k = 0; k < kConstraintKinds; ++k) {
    const ConstraintValue& v = c.constraints[k];
    const ConstraintInfo& info = constraint_info(k);
    out.push_back({{"name", info.name},
                   {"enabled", v.enabled},
                   {"limit_name", info.limit_name},
                   {"limit", v.limit},
                   {"value", number_or_null(v.value)},
                   {"violation", number_or_null(v.violation)},
                   {"satisfied", v.satisfied},
                   {"active", v.active},
                   {"where", v.where}});
  }
  return out;
}

json design_json(const OptimizationRequest& request, const DesignReport& d) {
  json active = json::array();
  for (int k = 0; k < kConstraintKinds; ++k) {
    if (d.criteria.constraints[k].enabled && d.criteria.constraints[k].active) active.push_back(constraint_info(k).name);
  }
  json out = {{"geometry", geometry_to_json(d.geometry)},
              {"values", values_json(request.space, d.values)},
              {"computable", d.criteria.computable},
              {"feasible", d.criteria.feasible()},
              {"objective_mm", number_or_null(d.criteria.objective)},
              {"worst_violation", number_or_null(d.criteria.worst_violation)},
              {"first_order",
               {{"max_horizontal_mm", d.criteria.max_horizontal_mm},
                {"max_vertical_mm", d.criteria.max_vertical_mm},
                {"max_yaw_deg", d.criteria.max_yaw_rad * kDegPerRad}}},
              {"constraints", criteria_constraints_json(d.criteria)},
              {"active_constraints", active},
              {"monte_carlo", nullptr}};
  if (d.studied) {
    StudyRequest sr;
    sr.geometry = d.geometry;
    sr.workspace = workspace_about_home(d.geometry, request.workspace_offsets);
    sr.options.tolerances = request.tolerances;
    sr.options.samples_per_pose = request.study_samples_per_pose;
    sr.options.seed = request.study_seed;
    out["monte_carlo"] = {{"max_horizontal_mm", d.monte_carlo_max_horizontal_mm},
                          {"study", study_result_to_json(sr, d.study, &d.first_order)}};
  }
  return out;
}

json statistics_or_null(const DesignReport* d, int component) {
  if (!d || !d->studied) return nullptr;
  const double k = component_interface_scale(component);
  const FieldStatistics& s = d->study.statistics[component];
  return {{"max", s.max * k}, {"mean", s.mean * k}, {"s", s.s * k}};
}

}  // namespace

OptimizationRequest optimization_request_from_json(const json& request) {
  require_object(request, "");
  reject_unknown_fields(request, {"preset", "geometry", "design_space", "tolerances", "workspace", "objective",
                                  "constraints", "search", "study", "pareto"}, "");
  const Geometry start = geometry_or_preset(request);
  OptimizationRequest r;
  if (request.contains("design_space")) {
    r.space = design_space_from_json(request["design_space"], start, "/design_space");
  } else {
    r.space = default_design_space(start, Parameterization::symmetric);
  }
  r.tolerances = request.contains("tolerances") ? tolerances_from_json(request["tolerances"], "/tolerances")
                                                : paper_tolerances(StudySource::combined);
  if (request.contains("workspace")) {
    r.workspace_offsets = workspace_from_json(request["workspace"], "/workspace");
  } else {
    r.workspace_offsets = workspace_from_grid(paper_grid(0.0));
  }
  if (request.contains("objective")) r.objective = objective_from_json(request["objective"], "/objective");
  r.constraints = default_design_constraints(r.space, r.workspace_offsets, r.tolerances);
  if (request.contains("constraints")) constraints_from_json(request["constraints"], "/constraints", r.constraints);
  if (request.contains("search")) search_from_json(request["search"], "/search", r.search);
  if (request.contains("study")) {
    const json& s = require_object(request["study"], "/study");
    reject_unknown_fields(s, {"samples_per_pose", "seed"}, "/study");
    if (s.contains("samples_per_pose")) {
      r.study_samples_per_pose =
          read_int(s["samples_per_pose"], "/study/samples_per_pose");
    }
    if (s.contains("seed")) r.study_seed = read_exact_seed(s["seed"], "/study/seed");
  }
  const double footprint_mm = r.constraints[ConstraintKind::footprint].limit;
  r.pareto_footprint_radii_mm = {footprint_mm, 1.25 * footprint_mm, 1.5 * footprint_mm, 2.0 * footprint_mm};
  if (request.contains("pareto")) {
    const json& p = require_object(request["pareto"], "/pareto");
    reject_unknown_fields(p, {"footprint_radii_mm", "max_evaluations_per_point"}, "/pareto");
    if (p.contains("footprint_radii_mm")) {
      const json& radii = require_array(p["footprint_radii_mm"], "/pareto/footprint_radii_mm");
      r.pareto_footprint_radii_mm.clear();
      for (size_t k = 0; k < radii.size() && k <= 20; ++k) {
        r.pareto_footprint_radii_mm.push_back(read_number(radii[k], child("/pareto/footprint_radii_mm", k)));
      }
    }
    if (p.contains("max_evaluations_per_point")) {
      r.pareto_max_evaluations_per_point =
          read_integer(p["max_evaluations_per_point"], "/pareto/max_evaluations_per_point");
    }
  }
  validate_optimization_request(r);
  return r;
}

json pareto_point_to_json(const ParetoPoint& p) {
  json active = json::array();
  for (const std::string& a : p.active_constraints) active.push_back(a);
  return {{"footprint_radius_mm", p.footprint_radius_mm},
          {"feasible", p.feasible},
          {"objective_mm", p.feasible ? number_or_null(p.objective_mm) : json(nullptr)},
          {"monte_carlo_max_horizontal_mm",
           p.feasible && p.monte_carlo_max_horizontal_mm > 0.0 ? json(p.monte_carlo_max_horizontal_mm) : json(nullptr)},
          {"base_radius_mm", p.feasible ? json(p.base_radius_mm) : json(nullptr)},
          {"active_constraints", active},
          {"evaluations", p.evaluations},
          {"design_from_footprint_radius_mm",
           p.design_from_footprint_radius_mm ? json(*p.design_from_footprint_radius_mm) : json(nullptr)},
          {"geometry", p.geometry ? geometry_to_json(*p.geometry) : json(nullptr)}};
}

json optimization_result_to_json(const OptimizationRequest& request, const OptimizationResult& result) {
  const DesignReport* optimum = result.optimum ? &*result.optimum : nullptr;
  json variables = json::array();
  for (size_t k = 0; k < request.space.variables.size(); ++k) {
    const DesignVariable& v = request.space.variables[k];
    variables.push_back({{"name", v.name},
                         {"free", v.free},
                         {"min", v.min},
                         {"max", v.max},
                         {"start", v.start},
                         {"optimum", optimum ? json(optimum->values[k]) : json(nullptr)}});
  }
  json table = json::array();
  for (int j = 0; j < 6; ++j) {
    table.push_back({{"component", kDeviationComponentNames[j]},
                     {"start", statistics_or_null(&result.start, j)},
                     {"optimum", statistics_or_null(optimum, j)}});
  }
  const bool both_studied = result.start.studied && optimum && optimum->studied;
  json comparison = {
      {"objective_mm",
       {{"start", number_or_null(result.start.criteria.objective)},
        {"optimum", optimum ? number_or_null(optimum->criteria.objective) : json(nullptr)}}},
      {"monte_carlo_max_horizontal_mm",
       {{"start", result.start.studied ? json(result.start.monte_carlo_max_horizontal_mm) : json(nullptr)},
        {"optimum", optimum && optimum->studied ? json(optimum->monte_carlo_max_horizontal_mm) : json(nullptr)},
        {"improvement", both_studied && optimum->monte_carlo_max_horizontal_mm > 0.0
                            ? json(result.start.monte_carlo_max_horizontal_mm / optimum->monte_carlo_max_horizontal_mm)
                            : json(nullptr)}}},
      {"table", table}};
  json starts = json::array();
  for (const StartSummary& s : result.starts) {
    starts.push_back({{"origin", s.origin},
                      {"initial_values", values_json(request.space, s.initial_values)},
                      {"nlopt_result", s.nlopt_result},
                      {"evaluations", s.evaluations},
                      {"returned_objective_mm", number_or_null(s.returned_objective_mm)},
                      {"returned_worst_violation", number_or_null(s.returned_worst_violation)},
                      {"returned_feasible", s.returned_feasible},
                      {"best_feasible_objective_mm", number_or_null(s.best_feasible_objective_mm)}});
  }
  json history = json::array();
  for (const ConvergencePoint& p : result.history) {
    history.push_back({{"evaluations", p.evaluations},
                       {"start", p.start},
                       {"objective_mm", number_or_null(p.objective_mm)},
                       {"worst_violation", number_or_null(p.worst_violation)},
                       {"best_feasible_objective_mm", number_or_null(p.best_feasible_objective_mm)}});
  }
  json pareto = json::array();
  for (const ParetoPoint& p : result.pareto) pareto.push_back(pareto_point_to_json(p));
  return {{"library_version", HEXAGLIDE_VERSION},
          {"status", to_string(result.status)},
          {"stop_reason", to_string(result.stop_reason)},
          {"message", result.message},
          {"evaluations", result.evaluations},
          {"wall_s", result.wall_s},
          {"worst_violation", number_or_null(result.worst_violation)},
          {"worst_constraint", result.worst_constraint},
          {"parameterization", to_string(request.space.parameterization)},
          {"method", to_string(request.search.method)},
          {"seed", request.search.seed},
          {"objective", objective_json(request.objective)},
          {"tolerances", tolerances_to_json(request.tolerances)},
          {"variables", variables},
          {"start", design_json(request, result.start)},
          {"optimum", optimum ? design_json(request, *optimum) : json(nullptr)},
          {"comparison", comparison},
          {"starts", starts},
          {"history", history},
          {"pareto", pareto}};
}

}  // namespace hexaglide::io
