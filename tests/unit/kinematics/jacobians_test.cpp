#include "hexaglide/kinematics/jacobians.hpp"

#include <Eigen/LU>
#include <Eigen/SVD>
#include <gtest/gtest.h>
#include <limits>

#include "jacobian_check.hpp"
#include "random_poses.hpp"

using namespace hexaglide;

namespace {

Geometry tilted_prototype() {
  Geometry g = paper_prototype();
  for (int i = 0; i < kLegCount; ++i) g.legs[i].axis_B = tilted_axis(Vector3::UnitZ(), 0.2, 1.0 * i);
  return g;
}

}  // namespace

TEST(Jacobians, JqxMatchesFiniteDifferencesOverRandomPoses) {
  for (const Geometry& g : {paper_prototype(), tilted_prototype()}) {
    for (const Pose& X : test::random_workspace_poses(g, 25, 21)) {
      const IkResult ik = inverse_kinematics(g, X, false);
      ASSERT_TRUE(ik.ok());
      auto q_of_twist = [&](const Eigen::VectorXd& twist) -> Eigen::VectorXd {
        Pose moved;
        moved.position_B_mm = X.position_B_mm + twist.head<3>();
        moved.R_BP = rotation_from_vector(twist.tail<3>()) * X.R_BP;
        return inverse_kinematics(g, moved, false).q_mm;
      };
      EXPECT_TRUE(test::matches_finite_differences(jacobian_q_x(g, X, ik.q_mm), q_of_twist, 1e-5, 1e-7, 1e-6));
    }
  }
}

TEST(Jacobians, JxParamsMatchesFiniteDifferencesOverRandomPoses) {
  for (const Geometry& g : {paper_prototype(), tilted_prototype()}) {
    for (const Pose& X : test::random_workspace_poses(g, 10, 22)) {
      const IkResult ik = inverse_kinematics(g, X, false);
      ASSERT_TRUE(ik.ok());
      ParameterJacobian J;
      ASSERT_TRUE(jacobian_x_params(g, X, ik.q_mm, J));
      const Vector6 nominal = X.components();
      auto pose_of_params = [&](const Eigen::VectorXd& delta) -> Eigen::VectorXd {
        JointVector offset_mm;
        const Geometry perturbed = perturbed_geometry(g, ParameterVector(delta), &offset_mm);
        const FkResult fk = forward_kinematics(perturbed, ik.q_mm + offset_mm, X);
        EXPECT_EQ(fk.status, FkStatus::converged);
        return fk.pose ? Eigen::VectorXd(fk.pose->components() - nominal) : Eigen::VectorXd::Zero(6);
      };
      EXPECT_TRUE(test::matches_finite_differences(J, pose_of_params, 1e-5, 1e-7, 1e-5));
    }
  }
}

TEST(Jacobians, SingleBarErrorMovesThePlatformLessThanThePapersPlanarModel) {
  // Paper eqs. (4)-(5) move the platform 1.606-1.700 mm for a 0.2 mm error of one bar, as if
  // the other five bars did not hold it. With all six bars the full FK gives about 0.64 mm; the
  // paper's ~1.6 mm mean arises from six bars erring together (Table 3).
  const Geometry g = paper_prototype();
  const JointVector q = inverse_kinematics(g, g.home).q_mm;
  ParameterJacobian J;
  ASSERT_TRUE(jacobian_x_params(g, g.home, q, J));
  for (int i = 0; i < kLegCount; ++i) {
    Geometry longer = g;
    longer.legs[i].bar_length_mm += 0.2;
    const FkResult fk = forward_kinematics(longer, q);
    ASSERT_TRUE(fk.pose);
    const double horizontal_mm = (fk.pose->position_B_mm - g.home.position_B_mm).head<2>().norm();
    EXPECT_GT(horizontal_mm, 0.5) << "leg " << i;
    EXPECT_LT(horizontal_mm, 0.8) << "leg " << i;
    const double predicted_mm = 0.2 * J.block<2, 1>(0, param::bar_length + i).norm();
    EXPECT_NEAR(predicted_mm / horizontal_mm, 1.0, 0.03) << "leg " << i;
  }
}

TEST(Jacobians, ConditioningAtHome) {
  const Geometry g = paper_prototype();
  const IkResult ik = inverse_kinematics(g, g.home);
  const Conditioning c = conditioning(g, g.home, ik.q_mm);
  // A joint error moves the platform horizontally about 3.2 times as far (one leg at a time);
  // a joint error vector up to 5.5 times its norm.
  EXPECT_GT(c.horizontal_amplification, 2.5);
  EXPECT_LT(c.horizontal_amplification, 4.0);
  EXPECT_GE(c.translational_gain, c.horizontal_amplification);
  EXPECT_GT(c.condition_number, 1.0);
  EXPECT_TRUE(std::isfinite(c.condition_number));
}

TEST(Jacobians, BarsFurtherFromVerticalAmplifyLess) {
  // The paper's recommendation. With vertical axes a pure vertical move changes nothing (the
  // joints follow), so shorten the bars instead: the same 28.7 mm horizontal offset then tilts
  // them further from vertical.
  const Geometry g = paper_prototype();
  Geometry short_bars = g;
  for (Leg& leg : short_bars.legs) leg.bar_length_mm = 120.0;
  const double p_mm = (g.legs[0].base_anchor_B_mm - g.legs[0].platform_joint_P_mm).head<2>().norm();
  short_bars.home.position_B_mm.z() = 43.5 + std::sqrt(120.0 * 120.0 - p_mm * p_mm);
  const double a_short =
      conditioning(short_bars, short_bars.home, inverse_kinematics(short_bars, short_bars.home).q_mm)
          .horizontal_amplification;
  const double a_home = conditioning(g, g.home, inverse_kinematics(g, g.home).q_mm).horizontal_amplification;
  EXPECT_LT(a_short, 0.7 * a_home);
}

TEST(Jacobians, JxqIsTheInverseOfJqx) {
  const Geometry g = paper_prototype();
  for (const Pose& X : test::random_workspace_poses(g, 10, 23)) {
    const IkResult ik = inverse_kinematics(g, X, false);
    const Matrix6 J_q_x = jacobian_q_x(g, X, ik.q_mm);
    // A joint-space step mapped back through FK reproduces the twist J_q_x⁻¹·δq.
    JointVector dq;
    dq << 1e-6, -2e-6, 0.5e-6, 1.5e-6, -1e-6, 0.2e-6;
    const FkResult fk = forward_kinematics(g, ik.q_mm + dq, X);
    ASSERT_TRUE(fk.pose);
    const Vector6 predicted = J_q_x.inverse() * dq;
    EXPECT_LT((fk.pose->position_B_mm - X.position_B_mm - predicted.head<3>()).norm(), 1e-10);
  }
}

TEST(Jacobians, JqxMatchesFiniteDifferencesAtIdentityHomeAndNearTheReachLimit) {
  // Near the reach limit q_i = s·a ± sqrt(disc) with disc → 0: central differences lose digits
  // to the square root's curvature and to rounding (≈ eps·L² / (2·sqrt(disc)·h)). So these poses
  // stop 1e-4 of the way short of the limit (not property_poses' 1e-6), where J_q_x is still
  // more than 10× worse conditioned than at home and differences with h = 1e-6 are accurate to
  // ~1e-6 mm/mm.
  const Geometry g = paper_prototype();
  std::vector<Pose> poses = {test::identity_pose(g), g.home};
  for (const Vector3& d : {Vector3(1.0, 0.0, 0.0), Vector3(-0.5, 0.8, 0.0), Vector3(0.3, -1.0, -0.2)}) {
    poses.push_back(test::near_reach_limit_pose(g, d, 0.0, 1.0 - 1e-4));
  }
  const double home_kappa = conditioning(g, g.home, inverse_kinematics(g, g.home).q_mm).condition_number;
  for (size_t k = 0; k < poses.size(); ++k) {
    const Pose& X = poses[k];
    const IkResult ik = inverse_kinematics(g, X, false);
    ASSERT_TRUE(ik.ok()) << "pose " << k;
    if (k >= 2) {
      EXPECT_GT(conditioning(g, X, ik.q_mm).condition_number, 10.0 * home_kappa) << "pose " << k;
    }
    auto q_of_twist = [&](const Eigen::VectorXd& twist) -> Eigen::VectorXd {
      Pose moved;
      moved.position_B_mm = X.position_B_mm + twist.head<3>();
      moved.R_BP = rotation_from_vector(twist.tail<3>()) * X.R_BP;
      return inverse_kinematics(g, moved, false).q_mm;
    };
    const double h = k >= 2 ? 1e-6 : 1e-5;
    EXPECT_TRUE(test::matches_finite_differences(jacobian_q_x(g, X, ik.q_mm), q_of_twist, h, 1e-6, 1e-5))
        << "pose " << k;
  }
}

TEST(Jacobians, OneSingularityRuleForEveryConditioningMeasure) {
  const Geometry g = paper_prototype();
  const IkResult home = inverse_kinematics(g, g.home);
  ASSERT_TRUE(home.ok());
  const Matrix6 J = jacobian_q_x(g, g.home, home.q_mm);
  const ScaledSpectrum s = scaled_spectrum(g, J);
  EXPECT_FALSE(s.singular);
  EXPECT_NEAR(s.condition_number, s.singular_values[0] / s.singular_values[5], 1e-12 * s.condition_number);
  EXPECT_EQ(conditioning(g, g.home, home.q_mm).condition_number, s.condition_number);
  // A rank-deficient J_q_x (two equal rows), a non-finite one and one whose σmin is below
  // kSingularRatio·σmax are singular: κ = +inf.
  Matrix6 rank5 = J;
  rank5.row(1) = rank5.row(0);
  EXPECT_TRUE(scaled_spectrum(g, rank5).singular);
  EXPECT_EQ(scaled_spectrum(g, rank5).condition_number, std::numeric_limits<double>::infinity());
  Matrix6 nan = J;
  nan(2, 3) = std::numeric_limits<double>::quiet_NaN();
  EXPECT_TRUE(scaled_spectrum(g, nan).singular);
  Matrix6 nearly = J;
  nearly.row(1) = nearly.row(0) + 1e-14 * nearly.row(1);
  EXPECT_TRUE(scaled_spectrum(g, nearly).singular);
  // The angular columns are scaled by the mean platform radius.
  const double r_mm = mean_platform_radius_mm(g);
  EXPECT_NEAR(r_mm, 97.0823, 1e-4);  // Table 1's joints lie 97.0819..97.0825 mm from the platform origin
  Matrix6 scaled = J;
  scaled.rightCols<3>() /= r_mm;
  const Eigen::JacobiSVD<Matrix6> svd(scaled);
  EXPECT_NEAR(s.singular_values[0], svd.singularValues()[0], 1e-12 * s.singular_values[0]);
}
