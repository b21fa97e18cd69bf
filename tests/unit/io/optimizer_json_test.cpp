#include "hexaglide/io/optimizer_json.hpp"

#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "hexaglide/invalid_input.hpp"
#include "hexaglide/io/geometry_json.hpp"
#include "hexaglide/io/json_reader.hpp"
#include "hexaglide/study/paper_reference.hpp"

using namespace hexaglide;
using nlohmann::json;

namespace {

std::string acceptance_path() {
  return std::string(HEXAGLIDE_TEST_DATA_DIR) + "/../../examples/optimization/acceptance.json";
}

json acceptance() {
  std::ifstream in(acceptance_path(), std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return io::parse_json_text(s.str());
}

// The pointer and reason of the InvalidInput the request raises ("(no error)" if none).
std::pair<std::string, std::string> refusal(const json& request) {
  try {
    io::optimization_request_from_json(request);
  } catch (const InvalidInput& e) {
    return {e.pointer(), e.reason()};
  }
  return {"(no error)", ""};
}

json minimal() { return {{"preset", "paper-prototype"}}; }

}  // namespace

TEST(OptimizationJson, TheAcceptanceExampleIsTheDefaultRequestWithTheIssuesFootprint) {
  const OptimizationRequest r = io::optimization_request_from_json(acceptance());
  // What bench/optimizer_bench.cpp builds in C++.
  OptimizationRequest expected = default_optimization_request(paper_prototype());
  expected.constraints[ConstraintKind::footprint].limit = 120.0;
  expected.pareto_footprint_radii_mm = {120, 150, 180, 240};
  expected.search.time_limit_s = 30.0;
  EXPECT_EQ(r.space.parameterization, Parameterization::symmetric);
  ASSERT_EQ(r.space.variables.size(), expected.space.variables.size());
  for (size_t k = 0; k < r.space.variables.size(); ++k) {
    EXPECT_EQ(r.space.variables[k].name, expected.space.variables[k].name);
    EXPECT_EQ(r.space.variables[k].free, expected.space.variables[k].free);
    EXPECT_EQ(r.space.variables[k].min, expected.space.variables[k].min);
    EXPECT_EQ(r.space.variables[k].max, expected.space.variables[k].max);
  }
  EXPECT_EQ(r.workspace_offsets.poses.size(), 169u);
  for (size_t k = 0; k < 169; ++k) {
    EXPECT_EQ(r.workspace_offsets.poses[k].position_B_mm, expected.workspace_offsets.poses[k].position_B_mm);
  }
  EXPECT_EQ(r.tolerances.bar_length_mm, 0.2);
  EXPECT_EQ(r.tolerances.axis_position_mm, 0.1);
  EXPECT_EQ(r.tolerances.axis_orientation_arcmin, 20.0);
  for (int k = 0; k < kConstraintKinds; ++k) {
    EXPECT_EQ(r.constraints.settings[k].enabled, expected.constraints.settings[k].enabled) << k;
    EXPECT_EQ(r.constraints.settings[k].limit, expected.constraints.settings[k].limit) << constraint_info(k).name;
  }
  EXPECT_EQ(r.constraints[ConstraintKind::platform_size].limit, 40.0);
  EXPECT_EQ(r.pareto_footprint_radii_mm, expected.pareto_footprint_radii_mm);
  EXPECT_EQ(r.search.method, expected.search.method);
  EXPECT_EQ(r.search.starts, expected.search.starts);
  EXPECT_EQ(r.search.max_evaluations, expected.search.max_evaluations);
  EXPECT_EQ(r.search.time_limit_s, 30.0);
  EXPECT_EQ(r.study_samples_per_pose, 100);
}

TEST(OptimizationJson, DefaultsWhenOnlyThePresetIsGiven) {
  const OptimizationRequest r = io::optimization_request_from_json(minimal());
  EXPECT_EQ(r.space.free_count(), 6);
  EXPECT_EQ(r.tolerances.axis_orientation_arcmin, 20.0);
  EXPECT_EQ(r.workspace_offsets.poses.size(), 169u);
  EXPECT_EQ(r.workspace_offsets.poses.front().position_B_mm, Vector3(-30, -30, 0));  // offsets about home
  EXPECT_EQ(r.objective.kind, ObjectiveKind::first_order);
  EXPECT_EQ(r.search.method, SearchMethod::slsqp);
  const double footprint = r.constraints[ConstraintKind::footprint].limit;
  EXPECT_NEAR(footprint, 114.62, 0.01);
  EXPECT_EQ(r.pareto_footprint_radii_mm, (std::vector<double>{footprint, 1.25 * footprint, 1.5 * footprint, 2 * footprint}));
}

TEST(OptimizationJson, VariablesConstraintsAndOptionsAreRead) {
  json j = minimal();
  j["design_space"] = {{"parameterization", "symmetric"},
                       {"variables",
                        {{"base_height_mm", {{"free", true}, {"max_change", 20}}},
                         {"bar_length_mm", {{"min", 150}, {"max", 300}}},
                         {"home_elevation_mm", {{"free", false}}}}}};
  j["constraints"] = {{"bar_clearance", {{"enabled", false}}}, {"reach", {{"min_bar_angle_deg", 15}}}};
  j["objective"] = {{"kind", "monte_carlo"}, {"vertical_weight", 0.5}, {"samples_per_pose", 8}, {"seed", 3}};
  j["search"] = {{"method", "cobyla"}, {"starts", 2}, {"seed", 9}, {"max_evaluations", 500}, {"threads", 1}};
  j["study"] = {{"samples_per_pose", 10}, {"seed", 4}};
  j["pareto"] = {{"footprint_radii_mm", json::array()}};
  const OptimizationRequest r = io::optimization_request_from_json(j);
  const DesignVariable& h = r.space.variables[find_variable(r.space, "base_height_mm")];
  EXPECT_TRUE(h.free);
  EXPECT_DOUBLE_EQ(h.min, 23.5);
  EXPECT_DOUBLE_EQ(h.max, 63.5);
  const DesignVariable& L = r.space.variables[find_variable(r.space, "bar_length_mm")];
  EXPECT_EQ(L.min, 150.0);
  EXPECT_EQ(L.max, 300.0);
  EXPECT_FALSE(r.space.variables[find_variable(r.space, "home_elevation_mm")].free);
  EXPECT_FALSE(r.constraints[ConstraintKind::bar_clearance].enabled);
  EXPECT_EQ(r.constraints[ConstraintKind::reach].limit, 15.0);
  EXPECT_EQ(r.objective.kind, ObjectiveKind::monte_carlo);
  EXPECT_EQ(r.objective.vertical_weight, 0.5);
  EXPECT_EQ(r.objective.monte_carlo_samples_per_pose, 8);
  EXPECT_EQ(r.objective.monte_carlo_seed, 3u);
  EXPECT_EQ(r.search.method, SearchMethod::cobyla);
  EXPECT_EQ(r.search.starts, 2);
  EXPECT_EQ(r.search.seed, 9u);
  EXPECT_EQ(r.search.max_evaluations, 500);
  EXPECT_EQ(r.study_samples_per_pose, 10);
  EXPECT_EQ(r.study_seed, 4u);
  EXPECT_TRUE(r.pareto_footprint_radii_mm.empty());
}

TEST(OptimizationJson, FreeGroupsSetAllLegsAndPerLegNamesOverride) {
  json j = minimal();
  j["design_space"] = {{"parameterization", "free"},
                       {"variables",
                        {{"base_anchor_z_mm", {{"free", false}}},
                         {"leg3.base_anchor_z_mm", {{"free", true}, {"min", 0}, {"max", 80}}},
                         {"bar_length_mm", {{"max_change", 10}}}}}};
  const OptimizationRequest r = io::optimization_request_from_json(j);
  for (int i = 0; i < kLegCount; ++i) {
    const std::string leg = "leg" + std::to_string(i) + ".";
    const DesignVariable& z = r.space.variables[find_variable(r.space, leg + "base_anchor_z_mm")];
    EXPECT_EQ(z.free, i == 3) << i;
    const DesignVariable& L = r.space.variables[find_variable(r.space, leg + "bar_length_mm")];
    EXPECT_DOUBLE_EQ(L.min, 226.5);
    EXPECT_DOUBLE_EQ(L.max, 246.5);
  }
  EXPECT_EQ(r.space.variables[find_variable(r.space, "leg3.base_anchor_z_mm")].max, 80.0);
  EXPECT_EQ(r.space.free_count(), 43 - 5);
}

TEST(OptimizationJson, BadFieldsAreRefusedWithTheirPointer) {
  struct Case {
    json patch;  // merged into the minimal request
    std::string pointer;
    std::string reason_part;
  };
  const std::vector<Case> cases = {
      {{{"colour", 1}}, "/colour", "unknown field"},
      {{{"design_space", {{"parameterization", "spiral"}}}}, "/design_space/parameterization", "symmetric or free"},
      {{{"design_space", {{"variables", {{"base_radius", {{"free", true}}}}}}}},
       "/design_space/variables/base_radius", "unknown design variable"},
      {{{"design_space", {{"variables", {{"bar_length_mm", {{"min", 300}, {"max", 200}}}}}}}},
       "/design_space/variables/bar_length_mm", "min < max"},
      // a group's bounds (free parameterization) are refused at the group's pointer, by the core's rule
      {{{"design_space", {{"parameterization", "free"}, {"variables", {{"bar_length_mm", {{"min", 300}, {"max", 200}}}}}}}},
       "/design_space/variables/bar_length_mm", "min < max"},
      {{{"design_space", {{"variables", {{"bar_length_mm", {{"min", 100}, {"max_change", 5}}}}}}}},
       "/design_space/variables/bar_length_mm/max_change", "not both"},
      {{{"design_space", {{"variables", {{"bar_length_mm", {{"free", "yes"}}}}}}}},
       "/design_space/variables/bar_length_mm/free", "true or false"},
      {{{"design_space", {{"variables", {{"bar_length_mm", {{"step", 1}}}}}}}},
       "/design_space/variables/bar_length_mm/step", "unknown field"},
      {{{"constraints", {{"collision", {{"enabled", true}}}}}}, "/constraints/collision", "unknown constraint"},
      {{{"constraints", {{"footprint", {{"max_mm", 100}}}}}}, "/constraints/footprint/max_mm", "unknown field"},
      {{{"constraints", {{"ball_joint", {{"max_angle_deg", -5}}}}}}, "/constraints/ball_joint/max_angle_deg",
       "negative"},
      {{{"constraints", {{"condition_number", {{"max", 0}}}}}}, "/constraints/condition_number/max", "positive"},
      {{{"constraints", {{"reach", {{"enabled", 1}}}}}}, "/constraints/reach/enabled", "true or false"},
      {{{"objective", {{"kind", "exact"}}}}, "/objective/kind", "first_order or monte_carlo"},
      {{{"objective", {{"horizontal_weight", -1}}}}, "/objective/horizontal_weight", ">= 0"},
      {{{"objective", {{"horizontal_weight", 0}}}}, "/objective", "at least one"},
      {{{"objective", {{"samples_per_pose", 0}}}}, "/objective/samples_per_pose", "from 1"},
      {{{"objective", {{"kind", "monte_carlo"}, {"samples_per_pose", 1000}}}}, "/objective/samples_per_pose",
       "at most 100000"},
      {{{"search", {{"method", "mma"}}}}, "/search/method", "slsqp or cobyla"},
      {{{"search", {{"starts", 0}}}}, "/search/starts", "from 1"},
      {{{"search", {{"max_evaluations", 1e12}}}}, "/search/max_evaluations", "from 1"},
      {{{"search", {{"time_limit_s", -1}}}}, "/search/time_limit_s", "time limit"},
      {{{"search", {{"relative_tolerance", 2}}}}, "/search/relative_tolerance", "(0, 1)"},
      {{{"search", {{"seed", -1}}}}, "/search/seed", "from 0"},
      {{{"study", {{"samples_per_pose", 1.5}}}}, "/study/samples_per_pose", "integer"},
      {{{"study", {{"samples_per_pose", 20000}}}}, "/study/samples_per_pose", "at most 2000000"},
      {{{"pareto", {{"footprint_radii_mm", {100, "x"}}}}}, "/pareto/footprint_radii_mm/1", "number"},
      {{{"pareto", {{"footprint_radii_mm", {100, -1}}}}}, "/pareto/footprint_radii_mm/1", "positive"},
      {{{"tolerances", {{"bar_length_mm", -0.1}}}}, "/tolerances/bar_length_mm", ">= 0"},
      {{{"workspace", {{"grid", {{"x_mm", {{"min", 1}, {"max", 0}, {"step", 1}}}}}}}}, "/workspace/grid/y_mm",
       "missing"},
  };
  for (const Case& c : cases) {
    json j = minimal();
    j.merge_patch(c.patch);
    const auto [pointer, reason] = refusal(j);
    EXPECT_EQ(pointer, c.pointer) << c.patch.dump();
    EXPECT_NE(reason.find(c.reason_part), std::string::npos) << c.patch.dump() << ": " << reason;
  }
  EXPECT_EQ(refusal({{"design_space", {{"parameterization", "free"}}}}).first, "/preset");  // no geometry
}

TEST(OptimizationJson, AnAsymmetricGeometryNeedsTheFreeParameterization) {
  json geometry = io::geometry_to_json(paper_prototype());
  geometry["legs"][2]["base_anchor_mm"][1] = -90.0;
  EXPECT_EQ(refusal({{"geometry", geometry}}).first, "/design_space/parameterization");
  EXPECT_EQ(refusal({{"geometry", geometry}, {"design_space", {{"parameterization", "free"}}}}).first, "(no error)");
}

TEST(OptimizationJson, TheResultCarriesLoadableGeometriesAndTheTables) {
  json j = minimal();
  j["workspace"] = {{"grid",
                     {{"x_mm", {{"min", -30}, {"max", 30}, {"step", 30}}},
                      {"y_mm", {{"min", -30}, {"max", 30}, {"step", 30}}},
                      {"z_mm", {{"min", 0}, {"max", 0}}}}}};
  j["constraints"] = {{"footprint", {{"max_radius_mm", 120}}}};
  j["search"] = {{"starts", 2}, {"max_evaluations", 1200}};
  j["study"] = {{"samples_per_pose", 10}};
  j["pareto"] = {{"footprint_radii_mm", {120, 150}}, {"max_evaluations_per_point", 200}};
  const OptimizationRequest r = io::optimization_request_from_json(j);
  const OptimizationResult res = optimize_geometry(r);
  ASSERT_TRUE(res.optimum);
  const json out = io::optimization_result_to_json(r, res);
  EXPECT_EQ(out["status"], "optimized");
  EXPECT_EQ(out["parameterization"], "symmetric");
  EXPECT_EQ(out["evaluations"], res.evaluations);
  // The optimized geometry loads as a geometry and is the optimum.
  const Geometry g = io::geometry_from_json(out["optimum"]["geometry"]);
  for (int i = 0; i < kLegCount; ++i) {
    EXPECT_EQ(g.legs[i].base_anchor_B_mm, res.optimum->geometry.legs[i].base_anchor_B_mm);
    EXPECT_EQ(g.legs[i].bar_length_mm, res.optimum->geometry.legs[i].bar_length_mm);
  }
  EXPECT_EQ(out["variables"].size(), 7u);
  EXPECT_EQ(out["variables"][0]["name"], "base_radius_mm");
  EXPECT_EQ(out["variables"][0]["optimum"], res.optimum->values[0]);
  EXPECT_EQ(out["optimum"]["values"]["bar_length_mm"], res.optimum->values[5]);
  ASSERT_EQ(out["optimum"]["constraints"].size(), 10u);
  const json& fp = out["optimum"]["constraints"][6];
  EXPECT_EQ(fp["name"], "footprint");
  EXPECT_EQ(fp["limit_name"], "max_radius_mm");
  EXPECT_EQ(fp["limit"], 120.0);
  EXPECT_TRUE(fp["satisfied"].get<bool>());
  size_t active = 0;
  for (const ConstraintValue& c : res.optimum->criteria.constraints) active += c.enabled && c.active ? 1 : 0;
  EXPECT_EQ(out["optimum"]["active_constraints"].size(), active);
  // The paper's table layout, start and optimum side by side.
  ASSERT_EQ(out["comparison"]["table"].size(), 6u);
  EXPECT_EQ(out["comparison"]["table"][0]["component"], "dx_mm");
  EXPECT_DOUBLE_EQ(out["comparison"]["table"][0]["start"]["max"].get<double>(), res.start.study.statistics[0].max);
  EXPECT_DOUBLE_EQ(out["comparison"]["table"][5]["optimum"]["mean"].get<double>(),
                   res.optimum->study.statistics[5].mean * hexaglide::kDegPerRad);
  EXPECT_DOUBLE_EQ(out["comparison"]["monte_carlo_max_horizontal_mm"]["improvement"].get<double>(),
                   res.start.monte_carlo_max_horizontal_mm / res.optimum->monte_carlo_max_horizontal_mm);
  EXPECT_EQ(out["optimum"]["monte_carlo"]["study"]["poses"].size(), 9u);
  EXPECT_EQ(out["starts"].size(), 2u);
  EXPECT_EQ(out["history"].size(), res.history.size());
  ASSERT_EQ(out["pareto"].size(), 2u);
  EXPECT_EQ(out["pareto"][1]["footprint_radius_mm"], 150.0);
  if (out["pareto"][1]["feasible"].get<bool>()) {
    EXPECT_NO_THROW(io::geometry_from_json(out["pareto"][1]["geometry"]));
  }
  // Infinite values (the best feasible objective before any) are null, so the text is valid JSON.
  EXPECT_NO_THROW(json::parse(out.dump()));
}
