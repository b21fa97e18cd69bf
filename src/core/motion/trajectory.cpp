#include "hexaglide/motion/trajectory.hpp"

#include <Eigen/Geometry>
#include <cmath>
#include <cstdio>

#include "hexaglide/invalid_input.hpp"

namespace hexaglide {
namespace {

double smoothstep(double s) { return s * s * (3.0 - 2.0 * s); }

// The line pose at λ, with the relative rotation's log precomputed.
Pose pose_on_line(const Pose& X_start, const Pose& X_goal, const Vector3& rotation_vector_rad, double lambda) {
  if (lambda == 1.0) return X_goal;
  Pose X;
  X.position_B_mm = (1.0 - lambda) * X_start.position_B_mm + lambda * X_goal.position_B_mm;
  X.R_BP = X_start.R_BP * rotation_from_vector(lambda * rotation_vector_rad);
  return X;
}

Vector3 relative_rotation_vector_rad(const Pose& X_start, const Pose& X_goal) {
  const Eigen::AngleAxisd relative(Matrix3(X_start.R_BP.transpose() * X_goal.R_BP));
  return relative.angle() * relative.axis();
}

MotionFailure ik_failure(MotionStatus status, int sample, const IkFailure& failure) {
  MotionFailure f;
  f.status = status;
  f.sample = sample;
  f.ik_failure = failure;
  return f;
}

// IK at both ends of a move (sample 0 and sample options.steps); false, with path.failure set,
// if either is unreachable or beyond a stroke.
bool end_joints(const Geometry& geometry, const Pose& X_start, const Pose& X_goal, const MotionOptions& options,
                IkResult& start, IkResult& goal, MotionPath& path) {
  start = inverse_kinematics(geometry, X_start, options.check_stroke);
  if (!start.ok()) {
    path.failure = ik_failure(MotionStatus::start_unreachable, 0, *start.failure);
    return false;
  }
  goal = inverse_kinematics(geometry, X_goal, options.check_stroke);
  if (!goal.ok()) {
    path.failure = ik_failure(MotionStatus::goal_unreachable, options.steps, *goal.failure);
    return false;
  }
  return true;
}

}  // namespace

const char* to_string(JointBlend blend) { return enum_name(blend); }

const char* to_string(MoveSpace space) { return enum_name(space); }

const char* to_string(MotionStatus status) { return enum_name(status); }

std::string describe(const MotionFailure& failure, int steps) {
  char where[64];
  std::snprintf(where, sizeof where, "sample %d (s = %.6g)", failure.sample,
                steps > 0 ? static_cast<double>(failure.sample) / steps : 0.0);
  const std::string ik = failure.ik_failure ? describe(*failure.ik_failure) : std::string("IK failed");
  switch (failure.status) {
    case MotionStatus::ok: return "";
    case MotionStatus::start_unreachable: return "start pose unreachable: " + ik;
    case MotionStatus::goal_unreachable: return "goal pose unreachable: " + ik;
    case MotionStatus::pose_unreachable: return std::string("line pose at ") + where + " unreachable: " + ik;
    case MotionStatus::fk_failed: {
      char buf[160];
      std::snprintf(buf, sizeof buf, "FK did not converge at %s: %s, residual %.3g mm", where,
                    to_string(failure.fk_status), failure.fk_residual_mm);
      return buf;
    }
  }
  return "unknown failure";
}

void validate_motion_options(const MotionOptions& options, MoveSpace space) {
  if (options.steps < 1 || options.steps > kMaxMotionSteps) {
    throw InvalidInput("/steps", std::to_string(options.steps),
                       "steps must be an integer from 1 to " + std::to_string(kMaxMotionSteps));
  }
  if (space == MoveSpace::task && options.blend == JointBlend::equal_velocity) {
    throw InvalidInput("/blend", "equal_velocity",
                       "a task-space line has no per-joint timing; use linear or smoothstep");
  }
  validate_fk_options(options.fk);
}

void blended_joints(JointBlend blend, const JointVector& q0_mm, const JointVector& q1_mm, double s,
                    JointVector& q_mm) {
  if (s <= 0.0) {
    q_mm = q0_mm;
    return;
  }
  if (s >= 1.0) {
    q_mm = q1_mm;
    return;
  }
  switch (blend) {
    case JointBlend::linear:
    case JointBlend::smoothstep: {
      const double b = blend == JointBlend::linear ? s : smoothstep(s);
      for (int i = 0; i < kLegCount; ++i) q_mm[i] = (1.0 - b) * q0_mm[i] + b * q1_mm[i];
      return;
    }
    case JointBlend::equal_velocity: {
      double longest_mm = 0.0;
      for (int i = 0; i < kLegCount; ++i) longest_mm = std::max(longest_mm, std::abs(q1_mm[i] - q0_mm[i]));
      const double travelled_mm = s * longest_mm;
      for (int i = 0; i < kLegCount; ++i) {
        const double delta_mm = q1_mm[i] - q0_mm[i];
        q_mm[i] = travelled_mm >= std::abs(delta_mm) ? q1_mm[i] : q0_mm[i] + std::copysign(travelled_mm, delta_mm);
      }
      return;
    }
  }
}

Pose interpolated_pose(const Pose& X_start, const Pose& X_goal, double lambda) {
  return pose_on_line(X_start, X_goal, relative_rotation_vector_rad(X_start, X_goal), lambda);
}

MotionPath task_space_line(const Geometry& geometry, const Pose& X_start, const Pose& X_goal,
                           const MotionOptions& options) {
  validate_motion_options(options, MoveSpace::task);
  MotionPath path;
  const int steps = options.steps;
  IkResult start, goal;
  if (!end_joints(geometry, X_start, X_goal, options, start, goal, path)) return path;
  const Vector3 rotation_vector_rad = relative_rotation_vector_rad(X_start, X_goal);  // once, not per sample
  path.samples.reserve(steps + 1);
  for (int k = 0; k <= steps; ++k) {
    MotionSample sample;
    sample.time_fraction = static_cast<double>(k) / steps;
    if (k == 0) {
      sample.X_BP = X_start;
      sample.q_mm = start.q_mm;
    } else if (k == steps) {
      sample.X_BP = X_goal;
      sample.q_mm = goal.q_mm;
    } else {
      const double s = sample.time_fraction;
      const double lambda = options.blend == JointBlend::smoothstep ? smoothstep(s) : s;
      sample.X_BP = pose_on_line(X_start, X_goal, rotation_vector_rad, lambda);
      const IkResult ik = inverse_kinematics(geometry, sample.X_BP, options.check_stroke);
      if (!ik.ok()) {
        path.failure = ik_failure(MotionStatus::pose_unreachable, k, *ik.failure);
        return path;
      }
      sample.q_mm = ik.q_mm;
    }
    path.samples.push_back(sample);
  }
  return path;
}

void joint_space_move(const Geometry& geometry, const Pose& X_start, const JointVector& q0_mm,
                      const JointVector& q1_mm, const MotionOptions& options, MotionPath& path) {
  const int steps = options.steps;
  path.samples.clear();
  path.samples.reserve(steps + 1);
  path.failure.reset();
  MotionSample sample;
  sample.X_BP = X_start;
  sample.q_mm = q0_mm;
  path.samples.push_back(sample);
  Pose previous = X_start;
  for (int k = 1; k <= steps; ++k) {
    sample.time_fraction = static_cast<double>(k) / steps;
    blended_joints(options.blend, q0_mm, q1_mm, sample.time_fraction, sample.q_mm);
    // Continuation: the previous sample's pose extrapolated by its last step (the first step
    // starts from the start pose itself). The rotation step is re-applied as an exact rotation,
    // exp(vee of the skew part of R_c·R_pᵀ)·R_c: the product R_c·R_pᵀ·R_c would amplify rounding
    // off SO(3) about threefold per sample, and bar lengths alone cannot see a non-rotation.
    const Pose& current = path.samples.back().X_BP;
    Pose guess = current;
    if (k > 1) {
      guess.position_B_mm = 2.0 * current.position_B_mm - previous.position_B_mm;
      const Matrix3 step = current.R_BP * previous.R_BP.transpose();
      const Vector3 step_rad(0.5 * (step(2, 1) - step(1, 2)), 0.5 * (step(0, 2) - step(2, 0)),
                             0.5 * (step(1, 0) - step(0, 1)));
      guess.R_BP = rotation_from_vector(step_rad) * current.R_BP;
    }
    previous = current;
    const FkResult fk = forward_kinematics(geometry, sample.q_mm, guess, options.fk);
    if (fk.status != FkStatus::converged) {
      MotionFailure f;
      f.status = MotionStatus::fk_failed;
      f.sample = k;
      f.fk_status = fk.status;
      f.fk_residual_mm = fk.residual_mm;
      path.failure = f;
      return;
    }
    sample.X_BP = *fk.pose;
    sample.fk_iterations = fk.iterations;
    path.samples.push_back(sample);
  }
}

MotionPath joint_space_move(const Geometry& geometry, const Pose& X_start, const Pose& X_goal,
                            const MotionOptions& options) {
  validate_motion_options(options, MoveSpace::joint);
  MotionPath path;
  IkResult start, goal;
  if (!end_joints(geometry, X_start, X_goal, options, start, goal, path)) return path;
  joint_space_move(geometry, X_start, start.q_mm, goal.q_mm, options, path);
  return path;
}

MotionPath plan_move(const Geometry& geometry, const Pose& X_start, const Pose& X_goal, MoveSpace space,
                     const MotionOptions& options) {
  return space == MoveSpace::joint ? joint_space_move(geometry, X_start, X_goal, options)
                                   : task_space_line(geometry, X_start, X_goal, options);
}

}  // namespace hexaglide
