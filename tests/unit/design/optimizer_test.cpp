#include "hexaglide/design/optimizer.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <algorithm>
#include <fstream>
#include <sstream>

#include "hexaglide/invalid_input.hpp"
#include "hexaglide/io/json_reader.hpp"
#include "hexaglide/io/optimizer_json.hpp"
#include "hexaglide/study/paper_reference.hpp"
#include "hexaglide/units.hpp"

using namespace hexaglide;

namespace {

// The paper set-up on a 5 × 5 grid (±30 mm, step 15) without the sweep: fast enough to run often.
OptimizationRequest small_request() {
  OptimizationRequest r = default_optimization_request(paper_prototype());
  WorkspaceGrid grid = paper_grid(0.0);
  grid.x.step_mm = grid.y.step_mm = 15.0;
  r.workspace_offsets = workspace_from_grid(grid);
  r.constraints = default_design_constraints(r.space, r.workspace_offsets, r.tolerances);
  r.constraints[ConstraintKind::footprint].limit = 120.0;
  r.pareto_footprint_radii_mm.clear();
  r.search.starts = 3;
  r.search.max_evaluations = 4000;
  r.study_samples_per_pose = 20;
  return r;
}

void free_only(OptimizationRequest& r, const std::vector<std::string>& names) {
  for (DesignVariable& v : r.space.variables) v.free = std::find(names.begin(), names.end(), v.name) != names.end();
}

double objective_at(const OptimizationRequest& r, int variable, double value, bool* feasible = nullptr) {
  Eigen::VectorXd v = r.space.start_values();
  v[variable] = value;
  const Geometry g = design_geometry(r.space, v);
  const DesignCriteria c =
      evaluate_design(g, workspace_about_home(g, r.workspace_offsets), r.tolerances, r.objective, r.constraints);
  if (feasible) *feasible = c.feasible();
  return c.objective;
}

std::string slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// The tolerance realization at the vertex of the tolerance set that maximizes the first-order
// horizontal deviation at pose X (direction found on 7200 directions), as parameter deviations.
ParameterVector worst_horizontal_vertex(const Geometry& g, const Pose& X, const Tolerances& t) {
  const JointVector q = inverse_kinematics(g, X).q_mm;
  ParameterJacobian J;
  EXPECT_TRUE(jacobian_x_params(g, X, q, J));
  const double psi = arcmin_to_rad(t.axis_orientation_arcmin);
  auto support = [&](const Eigen::Vector2d& u, ParameterVector* delta) {
    double h = 0.0;
    for (int k = 0; k < param::count; ++k) {
      const bool tilt = k >= param::axis_tilt && k < param::platform_joint;
      if (tilt) continue;
      const double tol = k < param::base_anchor ? t.bar_length_mm
                         : k < param::axis_tilt ? t.axis_position_mm
                         : k < param::joint_offset ? t.platform_joint_mm
                                                   : t.joint_zero_offset_mm;
      const double c = u.x() * J(0, k) + u.y() * J(1, k);
      h += tol * std::abs(c);
      if (delta) (*delta)[k] = c >= 0 ? tol : -tol;
    }
    for (int i = 0; i < kLegCount; ++i) {
      const int a = param::axis_tilt + 2 * i;
      const Eigen::Vector2d w(u.x() * J(0, a) + u.y() * J(1, a), u.x() * J(0, a + 1) + u.y() * J(1, a + 1));
      h += psi * w.norm();
      if (delta && w.norm() > 0) delta->segment<2>(a) = std::tan(psi) * w / w.norm();
    }
    return h;
  };
  Eigen::Vector2d best_u(1, 0);
  double best = -1;
  for (int d = 0; d < 7200; ++d) {
    const Eigen::Vector2d u(std::cos(kPi * d / 7200), std::sin(kPi * d / 7200));
    const double h = support(u, nullptr);
    if (h > best) {
      best = h;
      best_u = u;
    }
  }
  ParameterVector delta = ParameterVector::Zero();
  support(best_u, &delta);
  return delta;
}

}  // namespace

TEST(Optimizer, RecoversTheOneVariableOptimumFoundByGoldenSection) {
  // Constructed case: only the base radius is free and the footprint is off. On [150, 200] mm the
  // worst-case horizontal deviation is unimodal (it falls from the prototype's radius to about
  // 178 mm, then rises); golden-section search gives the optimum independently.
  OptimizationRequest r = small_request();
  free_only(r, {"base_radius_mm"});
  const int k = find_variable(r.space, "base_radius_mm");
  r.space.variables[k].min = 60.0;
  r.space.variables[k].max = 200.0;
  r.constraints[ConstraintKind::footprint].enabled = false;
  double a = 150.0, b = 200.0;
  const double phi = (std::sqrt(5.0) - 1) / 2;
  double c = b - phi * (b - a), d = a + phi * (b - a);
  double fc = objective_at(r, k, c), fd = objective_at(r, k, d);
  for (int it = 0; it < 80; ++it) {
    if (fc < fd) {
      b = d, d = c, fd = fc, c = b - phi * (b - a), fc = objective_at(r, k, c);
    } else {
      a = c, c = d, fc = fd, d = a + phi * (b - a), fd = objective_at(r, k, d);
    }
  }
  const double x_known = 0.5 * (a + b);
  bool feasible = false;
  const double f_known = objective_at(r, k, x_known, &feasible);
  ASSERT_TRUE(feasible);
  ASSERT_GT(x_known, 160.0);
  ASSERT_LT(x_known, 195.0);  // interior, not a bound

  const OptimizationResult res = optimize_geometry(r);
  ASSERT_EQ(res.status, OptimizationStatus::optimized) << res.message;
  ASSERT_TRUE(res.optimum);
  RecordProperty("known_radius_mm", std::to_string(x_known));
  RecordProperty("found_radius_mm", std::to_string(res.optimum->values[k]));
  EXPECT_NEAR(res.optimum->values[k], x_known, 1e-3);  // measured: 1e-6 mm
  EXPECT_NEAR(res.optimum->criteria.objective, f_known, 1e-6 * f_known);
  EXPECT_TRUE(res.optimum->criteria.feasible());
}

TEST(Optimizer, RecoversAnOptimumOnAnActiveConstraint) {
  // With the footprint at 120 mm the same objective still falls as the radius grows (checked
  // here), so the optimum is the footprint limit itself.
  OptimizationRequest r = small_request();
  free_only(r, {"base_radius_mm"});
  const int k = find_variable(r.space, "base_radius_mm");
  for (double x = 116.0; x < 120.0; x += 0.5) ASSERT_GT(objective_at(r, k, x), objective_at(r, k, x + 0.5));
  const OptimizationResult res = optimize_geometry(r);
  ASSERT_TRUE(res.optimum) << res.message;
  EXPECT_NEAR(res.optimum->values[k], 120.0, 1e-3);
  const ConstraintValue& fp = res.optimum->criteria.constraints[static_cast<int>(ConstraintKind::footprint)];
  EXPECT_TRUE(fp.active);
  EXPECT_TRUE(fp.satisfied);
}

TEST(Optimizer, AcceptanceExampleHalvesTheMonteCarloMaximumWithAllConstraintsHolding) {
  // examples/optimization/acceptance.json, the full search (its time is measured in
  // bench/optimizer_bench.cpp and docs/performance.md, not here).
  const std::string path = std::string(HEXAGLIDE_TEST_DATA_DIR) + "/../../examples/optimization/acceptance.json";
  OptimizationRequest r = io::optimization_request_from_json(io::parse_json_text(slurp(path)));
  // The example's 30 s is its wall-clock safety net; here the evaluation budget alone ends the
  // search, so that a loaded machine cannot cut it short.
  r.search.time_limit_s = 86400.0;
  const OptimizationResult res = optimize_geometry(r);
  ASSERT_EQ(res.status, OptimizationStatus::optimized) << res.message;
  EXPECT_NE(res.stop_reason, StopReason::time_limit);
  ASSERT_TRUE(res.optimum);
  const DesignReport& o = *res.optimum;
  ASSERT_TRUE(res.start.studied);
  ASSERT_TRUE(o.studied);
  EXPECT_TRUE(o.criteria.feasible());
  for (int k = 0; k < kConstraintKinds; ++k) {
    const ConstraintValue& c = o.criteria.constraints[k];
    EXPECT_TRUE(c.enabled) << constraint_info(k).name;  // the defaults: all on
    EXPECT_TRUE(c.satisfied) << constraint_info(k).name << " " << c.value << " vs " << c.limit;
  }
  EXPECT_NO_THROW(validate_geometry(o.geometry));
  EXPECT_EQ(o.study.total_failed_samples, 0);

  const double start_mc = res.start.monte_carlo_max_horizontal_mm, opt_mc = o.monte_carlo_max_horizontal_mm;
  RecordProperty("start_monte_carlo_max_horizontal_mm", std::to_string(start_mc));
  RecordProperty("optimum_monte_carlo_max_horizontal_mm", std::to_string(opt_mc));
  RecordProperty("optimum_first_order_mm", std::to_string(o.criteria.objective));
  RecordProperty("evaluations", std::to_string(res.evaluations));
  EXPECT_GT(start_mc, 2.4);  // the prototype: about 2.6 mm (issue 5)
  EXPECT_LT(start_mc, 3.0);
  EXPECT_LE(opt_mc, start_mc / 2.0);  // the acceptance criterion

  // The Monte Carlo check against the first-order objective. Upper: the Monte Carlo maxima may
  // exceed the linear bound by second-order effects only, at most 5 % (first_order_test).
  // Lower: 100 samples of a 30-dimensional tolerance box rarely come near its worst vertex;
  // measured 0.55 at the optimum and 0.66 at the prototype.
  EXPECT_LE(opt_mc, 1.05 * o.criteria.objective);
  EXPECT_GE(opt_mc, 0.45 * o.criteria.objective);
  // And the first-order objective is attained: at the worst pose's worst tolerance vertex the
  // exact FK deviates by the first-order amount within the same 5 %.
  const Workspace ws = workspace_about_home(o.geometry, r.workspace_offsets);
  size_t worst = 0;
  for (size_t k = 0; k < o.criteria.objective_entries.size(); ++k) {
    if (o.criteria.objective_entries[k] > o.criteria.objective_entries[worst]) worst = k;
  }
  const Pose& X = ws.poses[worst];
  const ParameterVector delta = worst_horizontal_vertex(o.geometry, X, r.tolerances);
  const FkResult fk = forward_kinematics(perturbed_geometry(o.geometry, delta), inverse_kinematics(o.geometry, X).q_mm, X);
  ASSERT_TRUE(fk.pose);
  const double exact_mm = (fk.pose->position_B_mm - X.position_B_mm).head<2>().norm();
  RecordProperty("exact_at_worst_vertex_mm", std::to_string(exact_mm));
  EXPECT_NEAR(exact_mm / o.criteria.objective, 1.0, 0.05);

  // The sweep: never worse with a larger footprint, and its first point is the optimum.
  ASSERT_EQ(res.pareto.size(), 4u);
  EXPECT_DOUBLE_EQ(res.pareto[0].objective_mm, o.criteria.objective);
  for (size_t k = 0; k < res.pareto.size(); ++k) {
    EXPECT_TRUE(res.pareto[k].feasible) << k;
    EXPECT_LE(res.pareto[k].base_radius_mm, res.pareto[k].footprint_radius_mm * (1 + 1e-6));
    if (k > 0) {
      EXPECT_LE(res.pareto[k].objective_mm, res.pareto[k - 1].objective_mm * (1 + 1e-9)) << k;
    }
  }
  EXPECT_FALSE(res.history.empty());
  EXPECT_EQ(res.starts.size(), 8u);
}

TEST(Optimizer, TheSameSeedGivesTheSameResultWhateverTheThreadCount) {
  OptimizationRequest r = small_request();
  r.search.max_evaluations = 2500;
  r.search.threads = 1;
  const OptimizationResult a = optimize_geometry(r);
  r.search.threads = 2;
  const OptimizationResult b = optimize_geometry(r);
  ASSERT_TRUE(a.optimum && b.optimum);
  EXPECT_EQ(a.optimum->values, b.optimum->values);
  EXPECT_EQ(a.optimum->criteria.objective, b.optimum->criteria.objective);
  EXPECT_EQ(a.optimum->monte_carlo_max_horizontal_mm, b.optimum->monte_carlo_max_horizontal_mm);
  EXPECT_EQ(a.evaluations, b.evaluations);
  ASSERT_EQ(a.history.size(), b.history.size());
  for (size_t k = 0; k < a.history.size(); ++k) {
    EXPECT_EQ(a.history[k].evaluations, b.history[k].evaluations);
    EXPECT_EQ(a.history[k].objective_mm, b.history[k].objective_mm);
  }
  ASSERT_EQ(a.starts.size(), 3u);
  for (size_t s = 0; s < a.starts.size(); ++s) {
    EXPECT_EQ(a.starts[s].initial_values, b.starts[s].initial_values);
    EXPECT_EQ(a.starts[s].nlopt_result, b.starts[s].nlopt_result);
  }
  // Another seed draws other random starts (the first start is the geometry either way).
  r.search.seed = 2;
  const OptimizationResult c = optimize_geometry(r);
  EXPECT_EQ(c.starts[0].initial_values, a.starts[0].initial_values);
  EXPECT_NE(c.starts[1].initial_values, a.starts[1].initial_values);
}

// The sweep's points computed apart (here in reverse order, each from the main optimum alone, as
// the service's shards do) and joined give optimize_geometry's result, byte for byte but wall_s.
TEST(Optimizer, TheSweepIsTheSameWhenItsRadiiAreComputedApart) {
  OptimizationRequest r = small_request();
  r.search.max_evaluations = 1500;
  r.pareto_footprint_radii_mm = {150.0, 100.0, 120.0, 240.0};
  r.pareto_max_evaluations_per_point = 400;
  const OptimizationResult whole = optimize_geometry(r);
  ASSERT_TRUE(whole.optimum);
  ASSERT_EQ(whole.stop_reason, StopReason::completed);
  ASSERT_EQ(whole.pareto.size(), 4u);

  OptimizationResult apart = optimize_geometry_without_sweep(r);
  ASSERT_TRUE(apart.optimum);
  EXPECT_TRUE(apart.pareto.empty());
  ASSERT_TRUE(pareto_sweep_follows(r, true, apart.stop_reason));
  EXPECT_EQ(pareto_radii(r), (std::vector<double>{100.0, 120.0, 150.0, 240.0}));
  std::vector<ParetoPoint> points(4);
  for (int k = 3; k >= 0; --k) points[k] = pareto_point(r, apart.optimum->values, k, 3600.0);
  EXPECT_EQ(points[1].evaluations, 0);  // the main footprint limit: the optimum itself
  EXPECT_EQ(points[1].values, apart.optimum->values);
  EXPECT_GT(points[0].evaluations, 0);
  const ParetoSweep sweep = join_pareto_points(r, points);
  apart.pareto = sweep.points;
  apart.evaluations += sweep.evaluations;
  apart.stop_reason = stop_reason_after_sweep(apart.stop_reason, sweep);
  apart.wall_s = whole.wall_s;
  EXPECT_EQ(io::optimization_result_to_json(r, apart).dump(), io::optimization_result_to_json(r, whole).dump());
  long sweep_evaluations = 0;
  for (const ParetoPoint& p : whole.pareto) sweep_evaluations += p.evaluations;
  EXPECT_EQ(whole.evaluations, apart.evaluations);
  EXPECT_GT(sweep_evaluations, 0);

  // Monotone after the join: a larger footprint is never worse (it admits the smaller's design).
  for (size_t k = 1; k < whole.pareto.size(); ++k) {
    ASSERT_TRUE(whole.pareto[k].feasible) << k;
    EXPECT_LE(whole.pareto[k].objective_mm, whole.pareto[k - 1].objective_mm) << k;
  }
}

// The repair: a point whose own search found nothing feasible takes the best smaller radius's
// design, reported under its own limit; a point better than every smaller one keeps its own.
TEST(Optimizer, TheSweepsRepairGivesALargerFootprintTheSmallersDesign) {
  OptimizationRequest r = small_request();
  r.search.max_evaluations = 1500;
  r.pareto_footprint_radii_mm = {120.0, 150.0, 240.0};
  r.pareto_max_evaluations_per_point = 300;
  const OptimizationResult main = optimize_geometry_without_sweep(r);
  ASSERT_TRUE(main.optimum);
  std::vector<ParetoPoint> points;
  for (int k = 0; k < 3; ++k) points.push_back(pareto_point(r, main.optimum->values, k, 3600.0));
  ASSERT_TRUE(points[0].feasible);
  ParetoPoint lost = points[1];  // as if its search had found no feasible design
  lost.feasible = false;
  lost.objective_mm = 0.0;
  lost.values.resize(0);
  lost.geometry.reset();
  const ParetoSweep sweep = join_pareto_points(r, {points[0], lost, points[2]});
  const ParetoPoint& repaired = sweep.points[1];
  EXPECT_TRUE(repaired.feasible);
  ASSERT_TRUE(repaired.design_from_footprint_radius_mm);
  EXPECT_EQ(*repaired.design_from_footprint_radius_mm, 120.0);
  EXPECT_EQ(repaired.values, points[0].values);
  EXPECT_EQ(repaired.objective_mm, points[0].objective_mm);
  EXPECT_EQ(repaired.footprint_radius_mm, 150.0);
  EXPECT_EQ(repaired.evaluations, points[1].evaluations);  // its own search's, spent all the same
  // Under the 150 mm limit the 120 mm design's footprint is no longer active.
  EXPECT_EQ(std::count(repaired.active_constraints.begin(), repaired.active_constraints.end(), "footprint"), 0);
  EXPECT_FALSE(sweep.points[0].design_from_footprint_radius_mm);
  if (points[2].objective_mm < points[0].objective_mm) {
    EXPECT_FALSE(sweep.points[2].design_from_footprint_radius_mm);
    EXPECT_EQ(sweep.points[2].values, points[2].values);
  } else {
    EXPECT_EQ(sweep.points[2].design_from_footprint_radius_mm, std::optional<double>(120.0));
  }
  EXPECT_EQ(sweep.evaluations, points[0].evaluations + points[1].evaluations + points[2].evaluations);
}

TEST(Optimizer, TheStopReasonAfterTheSweep) {
  ParetoSweep sweep;
  EXPECT_EQ(stop_reason_after_sweep(StopReason::completed, sweep), StopReason::completed);
  EXPECT_EQ(stop_reason_after_sweep(StopReason::evaluation_budget, sweep), StopReason::evaluation_budget);
  sweep.timed_out = true;  // a point ran out of time: says less than a start's exhausted budget
  EXPECT_EQ(stop_reason_after_sweep(StopReason::completed, sweep), StopReason::time_limit);
  EXPECT_EQ(stop_reason_after_sweep(StopReason::evaluation_budget, sweep), StopReason::evaluation_budget);
  sweep.cancelled = true;
  EXPECT_EQ(stop_reason_after_sweep(StopReason::evaluation_budget, sweep), StopReason::cancelled);
}

TEST(Optimizer, AnInfeasibleDesignSpaceGetsAStatusAndNoOptimum) {
  // Six actuator axes 60 mm apart cannot fit inside a 30 mm footprint (at most 30 mm apart).
  OptimizationRequest r = small_request();
  r.constraints[ConstraintKind::footprint].limit = 30.0;
  r.search.max_evaluations = 1500;
  r.pareto_footprint_radii_mm = {30.0, 40.0};
  const OptimizationResult res = optimize_geometry(r);
  EXPECT_EQ(res.status, OptimizationStatus::infeasible);
  EXPECT_FALSE(res.optimum);
  EXPECT_TRUE(res.pareto.empty());
  EXPECT_GT(res.worst_violation, kFeasibilityTolerance);
  EXPECT_FALSE(res.worst_constraint.empty());
  EXPECT_NE(res.message.find("no feasible design found"), std::string::npos) << res.message;
  EXPECT_NE(res.message.find(res.worst_constraint), std::string::npos) << res.message;
  for (const StartSummary& s : res.starts) EXPECT_FALSE(s.returned_feasible);
  // After the starts, the largest violation was minimized: the least infeasible design
  // balances the conflicting limits.
  ASSERT_EQ(res.starts.size(), 4u);
  EXPECT_EQ(res.starts[0].origin, "start_geometry");
  EXPECT_EQ(res.starts[1].origin, "random");
  EXPECT_EQ(res.starts[3].origin, "feasibility_search");
  EXPECT_NE(res.message.find("and a feasibility search"), std::string::npos) << res.message;
  EXPECT_NE(res.message.find("actuator_spacing"), std::string::npos) << res.message;
  EXPECT_NE(res.message.find("footprint"), std::string::npos) << res.message;
  // The result JSON says so too, with a null optimum.
  const nlohmann::json j = io::optimization_result_to_json(r, res);
  EXPECT_EQ(j["status"], "infeasible");
  EXPECT_TRUE(j["optimum"].is_null());
  EXPECT_TRUE(j["variables"][0]["optimum"].is_null());
}

TEST(Optimizer, TheProgressCallbackSeesProgressAndCancels) {
  OptimizationRequest r = small_request();
  long calls = 0, last = 0;
  bool monotone = true;
  const OptimizationResult res = optimize_geometry(r, [&](long evaluations, double, bool) {
    monotone = monotone && evaluations > last;
    last = evaluations;
    return ++calls < 5;
  });
  EXPECT_TRUE(monotone);
  EXPECT_EQ(calls, 5);
  EXPECT_EQ(res.status, OptimizationStatus::cancelled);
  EXPECT_EQ(res.stop_reason, StopReason::cancelled);
  EXPECT_LE(res.evaluations, 5 * (1 + 2 * 6));
  EXPECT_TRUE(res.pareto.empty());
  // The best feasible point so far, if any, is offered (and is feasible).
  if (res.optimum) {
    EXPECT_TRUE(res.optimum->criteria.feasible());
  }
}

TEST(Optimizer, TheEvaluationBudgetIsRespected) {
  OptimizationRequest r = small_request();
  r.search.starts = 1;
  r.search.max_evaluations = 100;
  const OptimizationResult res = optimize_geometry(r);
  EXPECT_EQ(res.stop_reason, StopReason::evaluation_budget);
  EXPECT_LE(res.evaluations, 100 + 1);  // + the re-evaluation of the returned point
  EXPECT_GE(res.evaluations, 100 - (1 + 2 * 6));
  EXPECT_EQ(res.starts[0].nlopt_result, "maxeval_reached");
  ASSERT_TRUE(res.optimum);
  EXPECT_LT(res.optimum->criteria.objective, res.start.criteria.objective);
}

TEST(Optimizer, CobylaAlsoFindsAFeasibleImprovement) {
  OptimizationRequest r = small_request();
  r.search.method = SearchMethod::cobyla;
  r.search.starts = 1;
  r.search.max_evaluations = 1500;
  const OptimizationResult res = optimize_geometry(r);
  ASSERT_TRUE(res.optimum) << res.message;
  EXPECT_TRUE(res.optimum->criteria.feasible());
  EXPECT_LT(res.optimum->criteria.objective, 0.5 * res.start.criteria.objective);
}

TEST(Optimizer, TheMonteCarloObjectiveIsMinimizedWithCommonRandomNumbers) {
  OptimizationRequest r = small_request();
  WorkspaceGrid grid = paper_grid(0.0);
  grid.x.step_mm = grid.y.step_mm = 30.0;  // 9 poses
  r.workspace_offsets = workspace_from_grid(grid);
  r.objective.kind = ObjectiveKind::monte_carlo;
  r.objective.monte_carlo_samples_per_pose = 4;
  r.search.starts = 1;
  r.search.max_evaluations = 1500;
  const OptimizationResult res = optimize_geometry(r);
  ASSERT_TRUE(res.optimum) << res.message;
  EXPECT_TRUE(res.optimum->criteria.feasible());
  EXPECT_EQ(res.optimum->criteria.objective_entries.size(), 36u);
  EXPECT_LT(res.optimum->criteria.objective, 0.5 * res.start.criteria.objective);
  // The objective is the maximum over the fixed sample set, so it is reproducible.
  const Geometry& g = res.optimum->geometry;
  EXPECT_EQ(evaluate_design(g, workspace_about_home(g, r.workspace_offsets), r.tolerances, r.objective, r.constraints)
                .objective,
            res.optimum->criteria.objective);
}

TEST(Optimizer, TheFreeParameterizationImprovesAndStaysFeasible) {
  OptimizationRequest r = small_request();
  r.space = default_design_space(paper_prototype(), Parameterization::free);
  WorkspaceGrid grid = paper_grid(0.0);
  grid.x.step_mm = grid.y.step_mm = 30.0;  // 9 poses: 43 variables need ~100 gradients
  r.workspace_offsets = workspace_from_grid(grid);
  r.constraints = default_design_constraints(r.space, r.workspace_offsets, r.tolerances);
  r.constraints[ConstraintKind::footprint].limit = 120.0;
  r.search.starts = 1;
  r.search.max_evaluations = 12000;
  const OptimizationResult res = optimize_geometry(r);
  ASSERT_TRUE(res.optimum) << res.message;
  EXPECT_TRUE(res.optimum->criteria.feasible());
  EXPECT_LT(res.optimum->criteria.objective, 0.5 * res.start.criteria.objective);
  EXPECT_NO_THROW(validate_geometry(res.optimum->geometry));
}

TEST(Optimizer, BadRequestsAreRefusedWithTheirPointer) {
  auto pointer = [](const OptimizationRequest& r) {
    try {
      optimize_geometry(r);
    } catch (const InvalidInput& e) {
      return e.pointer();
    }
    return std::string("(no error)");
  };
  OptimizationRequest r = small_request();
  r.search.starts = 0;
  EXPECT_EQ(pointer(r), "/search/starts");
  r = small_request();
  r.constraints[ConstraintKind::ball_joint].limit = -3;
  EXPECT_EQ(pointer(r), "/constraints/ball_joint/max_angle_deg");
  r = small_request();
  r.objective.horizontal_weight = 0;
  EXPECT_EQ(pointer(r), "/objective");
  r = small_request();
  for (DesignVariable& v : r.space.variables) v.free = false;
  EXPECT_EQ(pointer(r), "/design_space/variables");
  r = small_request();
  r.pareto_footprint_radii_mm = {100, -1};
  EXPECT_EQ(pointer(r), "/pareto/footprint_radii_mm/1");
}
