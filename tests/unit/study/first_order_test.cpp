#include "hexaglide/study/first_order.hpp"

#include <gtest/gtest.h>

#include "hexaglide/study/paper_reference.hpp"

using namespace hexaglide;

namespace {

// Second-order effects: the single-bar model of the paper gives 1.700 mm for −0.2 mm and
// 1.606 mm for +0.2 mm, i.e. ±3 % around the linear 1.653 mm. The Monte Carlo maxima may
// exceed the first-order interval bound by at most this much.
constexpr double kNonlinearityMargin = 0.05;

}  // namespace

TEST(FirstOrder, WorstCaseBoundsTheMonteCarloMaxima) {
  const Geometry g = paper_prototype();
  WorkspaceGrid grid = paper_grid(g.home.position_B_mm.z());
  grid.x.step_mm = grid.y.step_mm = 10.0;  // 49 poses
  const Workspace ws = workspace_from_grid(grid);
  for (StudySource source : kStudySources) {
    StudyOptions o;
    o.tolerances = paper_tolerances(source);
    o.samples_per_pose = 200;
    const StudyResult mc = run_tolerance_study(g, ws, o);
    const FirstOrderResult fo = first_order_propagation(g, ws, o.tolerances);
    double worst_ratio = 0.0;
    for (size_t k = 0; k < ws.poses.size(); ++k) {
      for (int j = 0; j < 6; ++j) {
        worst_ratio = std::max(worst_ratio, mc.poses[k].max_abs_deviation[j] / fo.poses[k].worst_case[j]);
      }
      worst_ratio = std::max(worst_ratio, mc.poses[k].worst_sample_deviation.head<2>().norm() /
                                              fo.poses[k].worst_case_horizontal_mm);
    }
    EXPECT_LE(worst_ratio, 1.0 + kNonlinearityMargin) << to_string(source);
    // And the bound is not vacuous: the sampled maxima reach a good part of it.
    EXPECT_GT(worst_ratio, 0.5) << to_string(source);
  }
}

TEST(FirstOrder, TheBoundIsAttainedAtTheWorstVertexUpToTheMargin) {
  // For bar length and axis position the linear worst case is attained at the box vertex
  // t·sign(J_jk); solving FK exactly there measures the nonlinearity directly.
  const Geometry g = paper_prototype();
  WorkspaceGrid grid = paper_grid(g.home.position_B_mm.z());
  grid.x.step_mm = grid.y.step_mm = 15.0;  // 25 poses
  const Workspace ws = workspace_from_grid(grid);
  double lowest = 2.0, highest = 0.0;
  for (StudySource source : {StudySource::bar_length, StudySource::axis_position}) {
    const Tolerances t = paper_tolerances(source);
    const FirstOrderResult fo = first_order_propagation(g, ws, t);
    for (size_t k = 0; k < ws.poses.size(); ++k) {
      const Pose& X = ws.poses[k];
      const JointVector q = inverse_kinematics(g, X).q_mm;
      ParameterJacobian J;
      ASSERT_TRUE(jacobian_x_params(g, X, q, J));
      for (int j = 0; j < 6; ++j) {
        ParameterVector delta = ParameterVector::Zero();
        for (int i = 0; i < kLegCount; ++i) {
          delta[param::bar_length + i] = t.bar_length_mm * (J(j, param::bar_length + i) > 0 ? 1 : -1);
          for (int c = 0; c < 3; ++c) {
            const int n = param::base_anchor + 3 * i + c;
            delta[n] = t.axis_position_mm * (J(j, n) > 0 ? 1 : -1);
          }
        }
        const FkResult fk = forward_kinematics(perturbed_geometry(g, delta), q, X);
        ASSERT_TRUE(fk.pose);
        const double ratio = (fk.pose->components()[j] - X.components()[j]) / fo.poses[k].worst_case[j];
        lowest = std::min(lowest, ratio);
        highest = std::max(highest, ratio);
      }
    }
  }
  RecordProperty("vertex_ratio_min", std::to_string(lowest));
  RecordProperty("vertex_ratio_max", std::to_string(highest));
  // Measured on the paper grid: the exact deviation at the worst vertex is 0.943 to 1.011 times
  // the linear bound. Above 1 is what the margin covers; below 1 the bound is conservative, and
  // by no more than 10 % (it is not vacuous).
  EXPECT_GT(lowest, 0.90);
  EXPECT_LT(highest, 1.0 + kNonlinearityMargin);
}

TEST(FirstOrder, RmsMatchesSampledRmsAtHome) {
  const Geometry g = paper_prototype();
  const Tolerances t = paper_tolerances(StudySource::combined);
  const JointVector q = inverse_kinematics(g, g.home).q_mm;
  Vector6 sum_sq = Vector6::Zero();
  const int n = 4000;
  for (int s = 0; s < n; ++s) {
    const FkResult fk = forward_kinematics(sampled_geometry(g, t, 77, 0, s), q, g.home);
    ASSERT_TRUE(fk.pose);
    const Vector6 d = fk.pose->components() - g.home.components();
    sum_sq += d.cwiseProduct(d) / n;
  }
  const FirstOrderResult fo = first_order_propagation(g, workspace_from_poses({g.home}), t);
  for (int j = 0; j < 6; ++j) {
    // 4000 samples: the sampled RMS has a relative standard error of about 1.5 %.
    EXPECT_NEAR(std::sqrt(sum_sq[j]) / fo.poses[0].rms[j], 1.0, 0.06) << "component " << j;
  }
}

TEST(FirstOrder, HorizontalWorstCaseIsExactOnAVertexEnumeration) {
  const Geometry g = paper_prototype();
  Pose X = g.home;
  X.position_B_mm += Vector3(20.0, -10.0, 0.0);
  ParameterJacobian J;
  ASSERT_TRUE(jacobian_x_params(g, X, inverse_kinematics(g, X).q_mm, J));
  Tolerances t;
  t.bar_length_mm = 0.2;
  double brute = 0.0;
  for (int mask = 0; mask < 64; ++mask) {
    Eigen::Vector2d h = Eigen::Vector2d::Zero();
    for (int i = 0; i < 6; ++i) h += ((mask >> i) & 1 ? 0.2 : -0.2) * J.block<2, 1>(0, param::bar_length + i);
    brute = std::max(brute, h.norm());
  }
  const FirstOrderPose p = first_order_pose(J, t);
  EXPECT_GE(p.worst_case_horizontal_mm, brute);
  EXPECT_LE(p.worst_case_horizontal_mm, brute * (1.0 + 3e-6));
  EXPECT_NEAR(p.horizontal_amplification, p.worst_case_horizontal_mm / 0.2, 1e-12);
}

TEST(FirstOrder, ZeroTolerancesGiveZeroBounds) {
  const Geometry g = paper_prototype();
  const FirstOrderResult fo = first_order_propagation(g, workspace_from_poses({g.home}), Tolerances{});
  EXPECT_EQ(fo.poses[0].worst_case.norm(), 0.0);
  EXPECT_EQ(fo.poses[0].horizontal_amplification, 0.0);
}

TEST(FirstOrder, ProgressIsReportedPerPoseAndFalseCancelsWithoutChangingTheResultOtherwise) {
  const Geometry g = paper_prototype();
  WorkspaceGrid grid = paper_grid(g.home.position_B_mm.z());
  grid.x.step_mm = grid.y.step_mm = 15.0;  // 25 poses
  const Workspace ws = workspace_from_grid(grid);
  const Tolerances t = paper_tolerances(StudySource::combined);
  const FirstOrderResult plain = first_order_propagation(g, ws, t);
  std::vector<int> seen;
  const FirstOrderResult hooked = first_order_propagation(g, ws, t, [&](int done, int total) {
    EXPECT_EQ(total, 25);
    seen.push_back(done);
    return true;
  });
  ASSERT_EQ(seen.size(), 25u);
  for (int k = 0; k < 25; ++k) EXPECT_EQ(seen[k], k + 1);
  EXPECT_FALSE(hooked.cancelled);
  for (size_t k = 0; k < ws.poses.size(); ++k) {
    EXPECT_EQ(hooked.poses[k].worst_case, plain.poses[k].worst_case);
    EXPECT_EQ(hooked.poses[k].worst_case_horizontal_mm, plain.poses[k].worst_case_horizontal_mm);
  }
  EXPECT_EQ(hooked.worst_case_statistics[0].max, plain.worst_case_statistics[0].max);
  int calls = 0;
  const FirstOrderResult stopped = first_order_propagation(g, ws, t, [&](int done, int) {
    ++calls;
    return done < 5;
  });
  EXPECT_TRUE(stopped.cancelled);
  EXPECT_EQ(calls, 5);
  EXPECT_EQ(stopped.poses[4].worst_case, plain.poses[4].worst_case);
  EXPECT_EQ(stopped.poses[5].worst_case, Vector6::Zero());
}
