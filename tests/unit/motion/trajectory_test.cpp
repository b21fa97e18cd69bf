// Tests of hexaglide/trajectory.hpp: task-space lines by IK, joint-space moves by FK with
// continuation, the three blends, and failures as values.
#include "hexaglide/motion/trajectory.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "hexaglide/invalid_input.hpp"
#include "random_poses.hpp"
#include "hexaglide/units.hpp"

using namespace hexaglide;

namespace {

Pose offset_pose(const Geometry& g, const Vector3& d_mm, const Vector3& euler_deg = Vector3::Zero()) {
  return Pose::from_euler(g.home.position_B_mm + d_mm, euler_deg * kRadPerDeg);
}

double rotation_angle(const Matrix3& R_a, const Matrix3& R_b) {
  const Matrix3 R = R_a.transpose() * R_b;
  return std::atan2(0.5 * Vector3(R(2, 1) - R(1, 2), R(0, 2) - R(2, 0), R(1, 0) - R(0, 1)).norm(),
                    0.5 * (R.trace() - 1.0));
}

}  // namespace

TEST(TaskSpaceLine, JointsReproduceTheLineTo1e9Millimetres) {
  const Geometry g = paper_prototype();
  const auto starts = test::random_workspace_poses(g, 8, 11);
  const auto goals = test::random_workspace_poses(g, 8, 12);
  MotionOptions options;
  options.steps = 25;
  for (size_t n = 0; n < starts.size(); ++n) {
    const MotionPath path = task_space_line(g, starts[n], goals[n], options);
    ASSERT_TRUE(path.ok()) << describe(*path.failure, options.steps);
    ASSERT_EQ(path.samples.size(), 26u);
    for (const MotionSample& s : path.samples) {
      // The joints alone, solved by FK from home, must land on the line at λ = s.
      const FkResult fk = forward_kinematics(g, s.q_mm);
      ASSERT_EQ(fk.status, FkStatus::converged);
      const Pose expected = interpolated_pose(starts[n], goals[n], s.time_fraction);
      EXPECT_LT((fk.pose->position_B_mm - expected.position_B_mm).norm(), 1e-9) << "move " << n << " s " << s.time_fraction;
      EXPECT_LT(rotation_angle(fk.pose->R_BP, expected.R_BP), 1e-11);
    }
  }
}

TEST(TaskSpaceLine, SmoothstepTimesTheLineParameter) {
  const Geometry g = paper_prototype();
  const Pose a = offset_pose(g, {-10, 5, 0}), b = offset_pose(g, {20, -5, 3});
  MotionOptions options;
  options.steps = 10;
  options.blend = JointBlend::smoothstep;
  const MotionPath path = task_space_line(g, a, b, options);
  ASSERT_TRUE(path.ok());
  for (const MotionSample& s : path.samples) {
    const double t = s.time_fraction, lambda = 3 * t * t - 2 * t * t * t;
    EXPECT_LT((s.X_BP.position_B_mm - ((1 - lambda) * a.position_B_mm + lambda * b.position_B_mm)).norm(), 1e-12);
  }
}

TEST(TaskSpaceLine, AnIntermediatePoseBeyondTheStrokeIsAValue) {
  // Along x at fixed z the joint of leg 2 reaches its lowest travel near x = −5.3 mm (where its
  // platform joint passes closest to the axis); a stroke limit between that and the end values
  // lets both ends pass but not the line's middle, while a joint-space move stays inside.
  Geometry g = paper_prototype();
  const Pose a = offset_pose(g, {-20, 0, 0}), b = offset_pose(g, {20, 0, 0}), mid = offset_pose(g, {-5.272, 0, 0});
  const double q_end = std::min(inverse_kinematics(g, a).q_mm[2], inverse_kinematics(g, b).q_mm[2]);
  const double q_mid = inverse_kinematics(g, mid).q_mm[2];
  ASSERT_LT(q_mid, q_end - 0.1);
  g.legs[2].stroke_min_mm = 0.5 * (q_mid + q_end);
  MotionOptions options;
  options.steps = 40;
  const MotionPath line = task_space_line(g, a, b, options);
  ASSERT_FALSE(line.ok());
  EXPECT_EQ(line.failure->status, MotionStatus::pose_unreachable);
  ASSERT_TRUE(line.failure->ik_failure.has_value());
  EXPECT_EQ(line.failure->ik_failure->leg, 2);
  EXPECT_EQ(line.samples.size(), static_cast<size_t>(line.failure->sample));  // the samples before it
  // ik_failure->leg is the index 2; sentences number legs from 1, so it reads "leg 3".
  EXPECT_NE(describe(*line.failure, options.steps).find("leg 3"), std::string::npos);
  EXPECT_TRUE(joint_space_move(g, a, b, options).ok());
}

TEST(Blend, EndsAreExactForEveryBlend) {
  JointVector q0, q1, q;
  q0 << 0.1, -0.2, 0.3, 1.0 / 3.0, -7.77, 12.0;
  q1 << -5.0, 0.7, 2.0 / 3.0, 0.1, 3.3, -1e-3;
  for (JointBlend b : {JointBlend::linear, JointBlend::smoothstep, JointBlend::equal_velocity}) {
    blended_joints(b, q0, q1, 0.0, q);
    for (int i = 0; i < kLegCount; ++i) EXPECT_EQ(q[i], q0[i]) << to_string(b);
    blended_joints(b, q0, q1, 1.0, q);
    for (int i = 0; i < kLegCount; ++i) EXPECT_EQ(q[i], q1[i]) << to_string(b);
  }
}

TEST(Blend, EqualVelocityRunsEveryJointAtTheSameSpeedUntilItArrives) {
  JointVector q0, q1, q;
  q0 << 0, 0, 0, 0, 0, 0;
  q1 << 4, -2, 1, -4, 0, 3;  // longest travel 4 mm
  blended_joints(JointBlend::equal_velocity, q0, q1, 0.25, q);  // 1 mm travelled
  JointVector expected;
  expected << 1, -1, 1, -1, 0, 1;
  EXPECT_LT((q - expected).norm(), 1e-15);
  blended_joints(JointBlend::equal_velocity, q0, q1, 0.5, q);  // 2 mm: joints 1, 2 have arrived
  expected << 2, -2, 1, -2, 0, 2;
  EXPECT_LT((q - expected).norm(), 1e-15);
  blended_joints(JointBlend::smoothstep, q0, q1, 0.5, q);
  EXPECT_LT((q - 0.5 * q1).norm(), 1e-15);
}

TEST(JointSpaceMove, EqualVelocityEndsExactlyAtTheGoalJoints) {
  const Geometry g = paper_prototype();
  const auto goals = test::random_workspace_poses(g, 6, 5);
  MotionOptions options;
  options.blend = JointBlend::equal_velocity;
  options.steps = 37;
  for (const Pose& goal : goals) {
    const MotionPath path = joint_space_move(g, g.home, goal, options);
    ASSERT_TRUE(path.ok()) << describe(*path.failure, options.steps);
    const JointVector q_goal = inverse_kinematics(g, goal).q_mm;
    const JointVector q_start = inverse_kinematics(g, g.home).q_mm;
    for (int i = 0; i < kLegCount; ++i) EXPECT_EQ(path.samples.back().q_mm[i], q_goal[i]);
    // Same speed: per step, every joint still moving advances by the same |Δq|.
    const double speed = (q_goal - q_start).cwiseAbs().maxCoeff() / options.steps;
    for (int k = 1; k <= options.steps; ++k) {
      for (int i = 0; i < kLegCount; ++i) {
        const double step = std::abs(path.samples[k].q_mm[i] - path.samples[k - 1].q_mm[i]);
        const bool arrived_before = std::abs(path.samples[k - 1].q_mm[i] - q_goal[i]) == 0.0;
        if (arrived_before) {
          EXPECT_EQ(step, 0.0);
        } else {
          EXPECT_LE(step, speed * (1 + 1e-9));
          if (path.samples[k].q_mm[i] != q_goal[i]) {  // still moving: a full step
            EXPECT_NEAR(step, speed, 1e-9 * speed);
          }
        }
      }
    }
    EXPECT_LT((path.samples.back().X_BP.position_B_mm - goal.position_B_mm).norm(), 1e-9);
  }
}

TEST(JointSpaceMove, ContinuationStaysOnTheRotationGroupAndMatchesFreshFk) {
  // A long, finely sampled move: every pose must be a true rotation and the one FK finds from home.
  const Geometry g = paper_prototype();
  const Pose goal = offset_pose(g, {30, 20, -8}, {2, -1, 3});
  MotionOptions options;
  options.steps = 2000;
  const MotionPath path = joint_space_move(g, g.home, goal, options);
  ASSERT_TRUE(path.ok()) << describe(*path.failure, options.steps);
  for (size_t k = 0; k < path.samples.size(); k += 50) {
    const MotionSample& s = path.samples[k];
    EXPECT_LT((s.X_BP.R_BP.transpose() * s.X_BP.R_BP - Matrix3::Identity()).norm(), 1e-12) << k;
    const FkResult fresh = forward_kinematics(g, s.q_mm);
    ASSERT_EQ(fresh.status, FkStatus::converged);
    EXPECT_LT((fresh.pose->position_B_mm - s.X_BP.position_B_mm).norm(), 1e-9) << k;
  }
  EXPECT_LT((path.samples.back().X_BP.position_B_mm - goal.position_B_mm).norm(), 1e-9);
}

TEST(JointSpaceMove, ContinuationNeedsFewNewtonSteps) {
  const Geometry g = paper_prototype();
  MotionOptions options;
  const MotionPath path = joint_space_move(g, g.home, offset_pose(g, {30, 30, 0}), options);
  ASSERT_TRUE(path.ok());
  int iterations = 0;
  for (const MotionSample& s : path.samples) iterations += s.fk_iterations;
  EXPECT_LE(iterations, 3 * options.steps);  // ~2 per sample; from home it takes 3-4
}

TEST(JointSpaceMove, UnreachableStartOrGoalIsAValueNamingTheLeg) {
  const Geometry g = paper_prototype();
  const Pose far = offset_pose(g, {0, 0, 300});
  MotionOptions options;
  const MotionPath to_far = joint_space_move(g, g.home, far, options);
  ASSERT_FALSE(to_far.ok());
  EXPECT_EQ(to_far.failure->status, MotionStatus::goal_unreachable);
  ASSERT_TRUE(to_far.failure->ik_failure.has_value());
  EXPECT_TRUE(to_far.samples.empty());
  EXPECT_NE(describe(*to_far.failure, options.steps).find("goal pose unreachable: leg"), std::string::npos);
  const MotionPath from_far = plan_move(g, far, g.home, MoveSpace::task, options);
  ASSERT_FALSE(from_far.ok());
  EXPECT_EQ(from_far.failure->status, MotionStatus::start_unreachable);
}

TEST(JointSpaceMove, FkFailureIsAValueWithItsSample) {
  const Geometry g = paper_prototype();
  MotionOptions options;
  options.fk.max_iterations = 1;  // continuation needs ~2 steps: the first sample fails
  const MotionPath path = joint_space_move(g, g.home, offset_pose(g, {30, 0, 0}), options);
  ASSERT_FALSE(path.ok());
  EXPECT_EQ(path.failure->status, MotionStatus::fk_failed);
  EXPECT_EQ(path.failure->fk_status, FkStatus::max_iterations);
  EXPECT_GE(path.failure->sample, 1);
  EXPECT_EQ(path.samples.size(), static_cast<size_t>(path.failure->sample));
  EXPECT_NE(describe(*path.failure, options.steps).find("max_iterations"), std::string::npos);
}

TEST(MotionOptions, BadOptionsNameTheField) {
  const Geometry g = paper_prototype();
  const Pose goal = offset_pose(g, {1, 0, 0});
  auto pointer_of = [&](MotionOptions o, MoveSpace space) -> std::string {
    try {
      plan_move(g, g.home, goal, space, o);
    } catch (const InvalidInput& e) {
      return e.pointer();
    }
    return "no exception";
  };
  MotionOptions o;
  o.steps = 0;
  EXPECT_EQ(pointer_of(o, MoveSpace::joint), "/steps");
  o.steps = kMaxMotionSteps + 1;
  EXPECT_EQ(pointer_of(o, MoveSpace::task), "/steps");
  o = MotionOptions{};
  o.blend = JointBlend::equal_velocity;
  EXPECT_EQ(pointer_of(o, MoveSpace::task), "/blend");
  EXPECT_EQ(pointer_of(o, MoveSpace::joint), "no exception");
  o = MotionOptions{};
  o.fk.max_iterations = 0;
  EXPECT_EQ(pointer_of(o, MoveSpace::joint), "/max_iterations");
  o = MotionOptions{};
  o.fk.residual_tolerance_mm = NAN;
  EXPECT_EQ(pointer_of(o, MoveSpace::joint), "/residual_tolerance_mm");
}
