// Sampled moves between two poses: task-space straight lines (by IK) and joint-space moves (by FK).
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "hexaglide/enum_names.hpp"
#include "hexaglide/kinematics/kinematics.hpp"

namespace hexaglide {

// How the joints run from q0 to q1 over the move's time fraction s ∈ [0, 1]:
//   linear:         q(s) = (1 − s)·q0 + s·q1 (every joint arrives at s = 1)
//   smoothstep:     the same with s replaced by b(s) = 3s² − 2s³ (zero velocity at both ends)
//   equal_velocity: every joint runs at the same speed, D = max_i |q1_i − q0_i| per unit s, and
//                   stops when it arrives: q_i(s) = q0_i + sign(Δq_i)·min(s·D, |Δq_i|), and exactly
//                   q1_i once s·D ≥ |Δq_i|. The joint with the longest travel sets the duration.
// For a task-space line, linear and smoothstep are the time scaling of the line parameter;
// equal_velocity has no meaning there.
enum class JointBlend { linear, smoothstep, equal_velocity };
template <>
struct EnumNames<JointBlend> {
  static constexpr EnumName<JointBlend> table[] = {
      {JointBlend::linear, "linear"},
      {JointBlend::smoothstep, "smoothstep"},
      {JointBlend::equal_velocity, "equal_velocity"},
  };
  static constexpr const char* hint = "";
};
const char* to_string(JointBlend blend);  // "linear", "smoothstep", "equal_velocity"

// joint: interpolate the joints (what a point-to-point controller does), platform path by FK.
// task:  interpolate the pose along the straight segment and the rotation geodesic, joints by IK.
enum class MoveSpace { joint, task };
template <>
struct EnumNames<MoveSpace> {
  static constexpr EnumName<MoveSpace> table[] = {
      {MoveSpace::joint, "joint"},
      {MoveSpace::task, "task"},
  };
  static constexpr const char* hint = "(joint: joint-interpolated move; task: straight line by IK)";
};
const char* to_string(MoveSpace space);  // "joint", "task"

constexpr int kMaxMotionSteps = 100000;

struct MotionOptions {
  int steps = 50;  // intervals, 1..kMaxMotionSteps: samples at s = k/steps, k = 0..steps
  JointBlend blend = JointBlend::linear;
  // Joint moves: start and goal must lie inside the stroke (every intermediate joint vector of
  // the three blends then does too: each lies between q0 and q1 joint by joint). Task-space
  // lines: every sample.
  bool check_stroke = true;
  FkOptions fk;
};

struct MotionSample {
  double time_fraction = 0.0;  // s = k/steps
  JointVector q_mm = JointVector::Zero();
  Pose X_BP;
  int fk_iterations = 0;  // Newton steps of this sample's FK (0 for IK samples and the start)
};

enum class MotionStatus {
  ok,
  start_unreachable,  // IK of the start pose failed (ik_failure says which leg, by how much)
  goal_unreachable,   // IK of the goal pose failed
  pose_unreachable,   // task-space line: IK of an intermediate sample failed
  fk_failed,          // joint move: FK of a sample did not converge (fk_status, residual)
};
template <>
struct EnumNames<MotionStatus> {
  static constexpr EnumName<MotionStatus> table[] = {
      {MotionStatus::ok, "ok"},
      {MotionStatus::start_unreachable, "start_unreachable"},
      {MotionStatus::goal_unreachable, "goal_unreachable"},
      {MotionStatus::pose_unreachable, "pose_unreachable"},
      {MotionStatus::fk_failed, "fk_failed"},
  };
  static constexpr const char* hint = "";
};
const char* to_string(MotionStatus status);  // the enumerator's name

struct MotionFailure {
  MotionStatus status = MotionStatus::start_unreachable;
  int sample = -1;  // index k of the failing sample (0 for the start, steps for the goal)
  std::optional<IkFailure> ik_failure;  // the *_unreachable statuses
  FkStatus fk_status = FkStatus::converged;  // fk_failed: why Newton stopped
  double fk_residual_mm = 0.0;
};

// "goal pose unreachable: leg 2 needs q = 120.3 mm, beyond the stroke limit 100 mm" or
// "FK did not converge at sample 17 (s = 0.34): max_iterations, residual 3.1e-05 mm".
std::string describe(const MotionFailure& failure, int steps);

struct MotionPath {
  // All steps + 1 samples if ok; otherwise the samples before the one that failed.
  std::vector<MotionSample> samples;
  std::optional<MotionFailure> failure;
  bool ok() const { return !failure.has_value(); }
};

// Throws InvalidInput for steps outside 1..kMaxMotionSteps ("/steps"), FK max_iterations outside
// 1..1000 ("/max_iterations"), non-positive or non-finite FK tolerances, and (task-space lines)
// the equal_velocity blend ("/blend").
void validate_motion_options(const MotionOptions& options, MoveSpace space);

// The joint vector at time fraction s ∈ [0, 1] of a move q0 → q1 (definition above). Exact at
// the ends: q0 at s = 0 and q1 at s = 1, bit for bit.
void blended_joints(JointBlend blend, const JointVector& q0_mm, const JointVector& q1_mm, double s,
                    JointVector& q_mm);

// The pose at line parameter λ ∈ [0, 1] between X_start and X_goal: position
// (1 − λ)·p_start + λ·p_goal (mm, base frame), rotation R_start·exp(λ·log(R_startᵀ·R_goal)).
Pose interpolated_pose(const Pose& X_start, const Pose& X_goal, double lambda);

// Task-space straight line X_start → X_goal sampled at steps + 1 time fractions s (λ = s, or
// 3s² − 2s³ for smoothstep), joints by closed-form IK. A failure is returned as a value (start,
// goal, then intermediate samples are checked, in that order); throws only for bad options.
MotionPath task_space_line(const Geometry& geometry, const Pose& X_start, const Pose& X_goal,
                           const MotionOptions& options);

// Joint-space move: q0 = IK(X_start), q1 = IK(X_goal), joints blended over steps + 1 samples and
// each sample's platform pose solved by FK from the previous sample's pose, extrapolated
// linearly (continuation). Failures are values; throws only for bad options.
MotionPath joint_space_move(const Geometry& geometry, const Pose& X_start, const Pose& X_goal,
                            const MotionOptions& options);

// The same from known joints: X_start must be the pose of q0_mm (it becomes sample 0 without an
// FK solve). Reuses path's storage, so that a caller looping over many moves does not allocate.
// Options are not validated here (callers validate once).
void joint_space_move(const Geometry& geometry, const Pose& X_start, const JointVector& q0_mm,
                      const JointVector& q1_mm, const MotionOptions& options, MotionPath& path);

// task_space_line or joint_space_move, by space.
MotionPath plan_move(const Geometry& geometry, const Pose& X_start, const Pose& X_goal, MoveSpace space,
                     const MotionOptions& options);

}  // namespace hexaglide
