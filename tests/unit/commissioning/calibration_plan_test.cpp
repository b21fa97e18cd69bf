#include "hexaglide/commissioning/calibration_plan.hpp"

#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <cmath>
#include <cstdio>
#include <random>

#include "hexaglide/invalid_input.hpp"
#include "hexaglide/kinematics/jacobians.hpp"
#include "hexaglide/kinematics/geometry.hpp"

namespace hexaglide {
namespace {

PlanOptions small_plan() {
  PlanOptions o;
  o.candidates = 200;
  o.stops = 30;
  return o;
}

std::string pointer_of(const Geometry& g, const PlanOptions& o) {
  try {
    plan_calibration(g, o);
  } catch (const InvalidInput& e) {
    return e.pointer();
  }
  return "(accepted)";
}

TEST(CalibrationPlan, ChoosesReachableStopsAndReportsTheIndices) {
  const Geometry g = paper_prototype();
  const CalibrationPlan plan = plan_calibration(g, small_plan());
  ASSERT_EQ(plan.measured_stops, 30);
  EXPECT_EQ(plan.reference_stops, 0);  // no order-dependent effect planned
  ASSERT_EQ(plan.program.size(), 30u);
  for (const PlannedStop& s : plan.program) {
    const IkResult ik = inverse_kinematics(g, s.target, true);
    ASSERT_TRUE(ik.ok());
    EXPECT_LT((ik.q_mm - s.q_mm).cwiseAbs().maxCoeff(), 1e-12);
  }
  // Position only: the six anchor-z/zero pairs and the platform frame orientation are not seen.
  EXPECT_EQ(plan.identifiable_geometric, 51);
  EXPECT_GT(plan.indices.product_index_O1, 0.0);
  EXPECT_GT(plan.indices.condition_number, 1.0);
  EXPECT_NEAR(plan.indices.noise_amplification_index,
              plan.indices.min_singular_value * plan.indices.min_singular_value /
                  (plan.indices.min_singular_value * plan.indices.condition_number),
              1e-9 * plan.indices.noise_amplification_index);
  ASSERT_EQ(plan.parameters.size(), 60u);
  EXPECT_GT(plan.predicted_accuracy_mm, 0.0);
  EXPECT_LT(plan.predicted_accuracy_mm, 0.005);  // below the noise: many stops per parameter
}

TEST(CalibrationPlan, DOptimalBeatsRandomPlansOfTheSameSize) {
  const Geometry g = paper_prototype();
  const PlanOptions o = small_plan();
  const CalibrationPlan plan = plan_calibration(g, o);
  const std::vector<Pose> candidates = plan_candidates(g, o);
  std::mt19937_64 rng(3);
  double worse = 0;
  for (int trial = 0; trial < 5; ++trial) {
    std::vector<int> index(candidates.size());
    for (size_t k = 0; k < index.size(); ++k) index[k] = static_cast<int>(k);
    std::shuffle(index.begin(), index.end(), rng);
    std::vector<PlannedStop> random_program;
    for (int k = 0; k < o.stops; ++k) {
      PlannedStop s;
      s.target = candidates[index[k]];
      s.q_mm = inverse_kinematics(g, s.target, true).q_mm;
      random_program.push_back(s);
    }
    time_and_direction(random_program, o);
    const PlanPrediction random = predict_plan(g, o, random_program, candidates);
    EXPECT_GT(plan.indices.log_det_information, random.indices.log_det_information);
    worse += random.predicted_accuracy_mm > plan.predicted_accuracy_mm;
  }
  EXPECT_EQ(worse, 5);
}

TEST(CalibrationPlan, OrderMakesBacklashAndThermalIdentifiable) {
  const Geometry g = paper_prototype();
  PlanOptions o = small_plan();
  o.stops = 48;
  o.effects = {"backlash", "thermal_growth", "lead_scale"};
  const CalibrationPlan plan = plan_calibration(g, o);
  EXPECT_EQ(plan.measured_stops, 48);
  EXPECT_EQ(plan.reference_stops, 5);  // first, after 12, 24, 36, last
  for (int i = 0; i < kLegCount; ++i) {
    EXPECT_GE(plan.forward_approaches[i], 5) << i;
    EXPECT_GE(plan.reverse_approaches[i], 5) << i;
  }
  for (size_t k = 1; k < plan.program.size(); ++k) EXPECT_GT(plan.program[k].t_s, plan.program[k - 1].t_s);
  EXPECT_TRUE(plan.program.front().reference);
  EXPECT_TRUE(plan.program.back().reference);
  ASSERT_EQ(plan.parameters.size(), 60u + 18u);
  for (size_t k = 60; k < plan.parameters.size(); ++k) {
    EXPECT_GT(plan.parameters[k].sigma, 0.0);
    EXPECT_TRUE(std::isfinite(plan.parameters[k].sigma));
  }
  // Backlash is identified to a fraction of a 20 µm dead band.
  EXPECT_LT(plan.parameters[60].sigma, 0.005);
}

TEST(CalibrationPlan, SmallestNumberOfStopsForATarget) {
  const Geometry g = paper_prototype();
  PlanOptions o = small_plan();
  o.stops = 0;
  o.target_accuracy_mm = 0.002;
  o.max_stops = 150;
  const CalibrationPlan plan = plan_calibration(g, o);
  ASSERT_FALSE(plan.accuracy_curve_mm.empty());
  ASSERT_TRUE(plan.target_reached) << "first " << plan.first_curve_stops << ": " << plan.accuracy_curve_mm.front()
                                   << " mm, last " << plan.accuracy_curve_mm.back() << " mm";
  EXPECT_EQ(plan.measured_stops, plan.smallest_stops_for_target);
  const int at = plan.smallest_stops_for_target - plan.first_curve_stops;
  ASSERT_GE(at, 0);
  EXPECT_LE(plan.accuracy_curve_mm[at], o.target_accuracy_mm);
  if (at > 0) {
    EXPECT_GT(plan.accuracy_curve_mm[at - 1], o.target_accuracy_mm);
  }
  // An unreachable target is a value, not an error.
  o.target_accuracy_mm = 1e-6;
  o.max_stops = 40;
  const CalibrationPlan hopeless = plan_calibration(g, o);
  EXPECT_FALSE(hopeless.target_reached);
  EXPECT_EQ(hopeless.smallest_stops_for_target, 0);
}

TEST(CalibrationPlan, BadInputNamesTheField) {
  const Geometry g = paper_prototype();
  PlanOptions o = small_plan();
  o.effects = {"wobble"};
  EXPECT_EQ(pointer_of(g, o), "/effects/0");
  o.effects = {"compliance"};
  EXPECT_EQ(pointer_of(g, o), "/effects/0");
  o = small_plan();
  o.stops = 5;
  EXPECT_EQ(pointer_of(g, o), "/stops");
  o = small_plan();
  o.workspace.half_range_z_mm = 5000;
  o.workspace.half_range_xy_mm = 5000;
  EXPECT_EQ(pointer_of(g, o), "/workspace");
  o = small_plan();
  o.instrument.position_noise_mm = 0;
  EXPECT_EQ(pointer_of(g, o), "/instrument/position_noise_mm");
  o = small_plan();
  o.stops = 0;
  EXPECT_EQ(pointer_of(g, o), "/stops");
  o = small_plan();
  o.nonlinear_draws = -1;
  EXPECT_EQ(pointer_of(g, o), "/nonlinear_draws");
}

TEST(CalibrationPlan, NonlinearPartWidensOnlyTheCovarianceAndIsReproducible) {
  // Position-only: the weakest directions err by tens of tolerances, and through the model's
  // curvature they move the best-determined ones well beyond their linear σ.
  const Geometry g = paper_prototype();
  const PlanOptions o = small_plan();
  const CalibrationPlan plan = plan_calibration(g, o);
  const std::vector<Pose> candidates = plan_candidates(g, o);
  PlanOptions linear = o;
  linear.nonlinear_draws = 0;
  const PlanPrediction lin = predict_plan(g, linear, plan.program, candidates);
  const PlanPrediction full = predict_plan(g, o, plan.program, candidates);
  const PlanPrediction again = predict_plan(g, o, plan.program, candidates);
  EXPECT_EQ(full.alpha_covariance, again.alpha_covariance);  // seeded
  EXPECT_EQ(full.predicted_accuracy_mm, lin.predicted_accuracy_mm);  // the pose accuracy is first order
  EXPECT_NEAR(full.predicted_accuracy_mm, plan.predicted_accuracy_mm, 1e-12);
  ASSERT_EQ(full.parameters.size(), plan.parameters.size());
  for (size_t k = 0; k < full.parameters.size(); ++k) EXPECT_EQ(full.parameters[k].sigma, plan.parameters[k].sigma);
  // In the eigenbasis of the linear covariance: the largest directions stay (they are linear), the
  // smallest grow by more than the Monte Carlo could by chance.
  const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> es(lin.alpha_covariance);
  double smallest_growth = 0.0, largest_growth = 0.0;
  const Eigen::Index r = es.eigenvalues().size();
  for (Eigen::Index j = 0; j < 2; ++j) {
    const Eigen::VectorXd v = es.eigenvectors().col(j);
    smallest_growth = std::max(smallest_growth, v.dot(full.alpha_covariance * v) / es.eigenvalues()[j]);
  }
  const Eigen::VectorXd top = es.eigenvectors().col(r - 1);
  largest_growth = top.dot(full.alpha_covariance * top) / es.eigenvalues()[r - 1];
  EXPECT_GT(smallest_growth, 3.0);
  EXPECT_NEAR(largest_growth, 1.0, 0.05);
  std::printf("best-determined direction's variance x%.1f, weakest's x%.3f\n", smallest_growth, largest_growth);
}

TEST(CalibrationPlan, FullPoseInstrumentSeesMoreDirections) {
  const Geometry g = paper_prototype();
  PlanOptions o = small_plan();
  o.instrument.full_pose = true;
  const CalibrationPlan plan = plan_calibration(g, o);
  EXPECT_EQ(plan.identifiable_geometric, 54);
}

}  // namespace
}  // namespace hexaglide
