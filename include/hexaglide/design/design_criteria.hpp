// How a geometry optimization judges one candidate geometry: its objective and its named constraints.
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "hexaglide/enum_names.hpp"
#include "hexaglide/design/design_space.hpp"
#include "hexaglide/kinematics/jacobians.hpp"
#include "hexaglide/study/tolerance_study.hpp"

namespace hexaglide {

// First-order worst cases of one pose over the tolerance set (box tolerances and axis cones as in
// first_order_pose). horizontal_mm is max |(dx, dy)| over the tolerance set, exactly: each leg's
// two tilt columns of J_x_params are parallel, so the set's image in the (dx, dy) plane is a
// zonotope, and the answer is its farthest vertex (generators sorted by direction). It lies
// between first_order_pose's sampled maximum and its upper bound, and is smooth in the geometry
// wherever the farthest vertex is unique, which a finite-difference gradient needs.
struct WorstCaseDeviation {
  double horizontal_mm = 0.0;
  double vertical_mm = 0.0;  // Σ_k |J_zk|·t_k + cone terms, as first_order_pose's worst_case[2]
  double yaw_rad = 0.0;      // the same for rz
};
WorstCaseDeviation worst_case_deviation(const ParameterJacobian& J_x_params, const Tolerances& tolerances);

enum class ObjectiveKind {
  first_order,  // per pose: w_h·horizontal_mm + w_v·vertical_mm + w_yaw·yaw_deg (worst cases above)
  monte_carlo,  // per pose and sample: w_h·|(dx, dy)| + w_v·|dz| + w_yaw·|rz| (deg) of the FK of
                // sampled_geometry(candidate, tolerances, seed, pose, sample): a fixed sample set
                // (common random numbers), so the objective is deterministic
};
template <>
struct EnumNames<ObjectiveKind> {
  static constexpr EnumName<ObjectiveKind> table[] = {
      {ObjectiveKind::first_order, "first_order"},
      {ObjectiveKind::monte_carlo, "monte_carlo"},
  };
  static constexpr const char* hint = "";
};
const char* to_string(ObjectiveKind kind);

// The objective is the maximum of the weighted deviation over the workspace poses (and samples),
// in mm (the yaw weight converts degrees to mm).
struct ObjectiveOptions {
  ObjectiveKind kind = ObjectiveKind::first_order;
  double horizontal_weight = 1.0;
  double vertical_weight = 0.0;
  double yaw_weight_mm_per_deg = 0.0;
  int monte_carlo_samples_per_pose = 16;  // 1..1000
  std::uint64_t monte_carlo_seed = 1;
};

// What an objective sees at one regular workspace pose: the candidate, the pose and its commanded
// joints, the first-order worst cases there, the tolerances and the options.
struct ObjectivePose {
  const Geometry& geometry;
  const Pose& X_BP;
  int pose_index;
  const JointVector& q_mm;
  const WorstCaseDeviation& worst_case;
  const Tolerances& tolerances;
  const ObjectiveOptions& options;
};

// The extension point for objectives: one class per ObjectiveKind (and one row in the table in
// design_criteria.cpp). The objective of a candidate is the maximum of its entries over the
// workspace poses, in mm.
class Objective {
 public:
  virtual ~Objective() = default;
  virtual int entries_per_pose(const ObjectiveOptions& options) const = 0;
  // Writes entries_per_pose values (mm) for the pose; leaves +inf and returns false where one
  // cannot be computed (the candidate is then not computable).
  virtual bool pose_entries(const ObjectivePose& pose, double* entries) const = 0;
};
const Objective& objective_for(ObjectiveKind kind);

// Each constraint has one limit, in the unit its limit name gives; "value" is the candidate's
// worst case over the workspace poses (with the home pose added for reach and stroke), legs and
// pairs.
enum class ConstraintKind {
  reach,                   // min over poses, legs of the bar's angle to the plane ⊥ its axis ≥ min_bar_angle_deg
                           // (0° is the reach limit, where the IK discriminant vanishes; negative: unreachable)
  stroke,                  // min distance of the joint travel q to either stroke end ≥ margin_mm
  ball_joint,              // max swivel of a bar at either ball joint from its home direction (in B at the
                           // base joint, in P at the platform joint) ≤ max_angle_deg
  bar_clearance,           // min distance between two bars' centre lines (segments joint → platform joint)
                           // ≥ bar_diameter_mm
  condition_number,        // max of conditioning().condition_number ≤ max
  vertical_deviation,      // max first-order worst-case |dz| ≤ max_mm
  footprint,               // max horizontal distance of a base anchor S_i from the base z axis ≤ max_radius_mm
  platform_size,           // min horizontal distance of a platform joint P_i from the platform z axis ≥ min_radius_mm
  actuator_spacing,        // min distance between two actuator axes (segments over the strokes) ≥ min_mm
  platform_joint_spacing,  // min distance between two platform joints ≥ min_mm
};
constexpr int kConstraintKinds = 10;

// The constraints' names and limits; each kind's row in design_criteria.cpp also holds its
// defaults, its rule and the entries it contributes (the one place a new constraint is added).
struct ConstraintInfo {
  ConstraintKind kind;
  const char* name;         // "reach", "stroke", ... (as the enumerators)
  const char* limit_name;   // "min_bar_angle_deg", "margin_mm", ...
  bool upper;               // true: value ≤ limit; false: value ≥ limit
  double unit_scale;        // violations are normalized by max(|limit|, unit_scale)
};
const ConstraintInfo& constraint_info(ConstraintKind kind);
const ConstraintInfo& constraint_info(int kind_index);

struct ConstraintSetting {
  bool enabled = true;
  double limit = 0.0;
};

struct DesignConstraints {
  std::array<ConstraintSetting, kConstraintKinds> settings;
  ConstraintSetting& operator[](ConstraintKind k) { return settings[static_cast<int>(k)]; }
  const ConstraintSetting& operator[](ConstraintKind k) const { return settings[static_cast<int>(k)]; }
};

// Defaults a designer would accept: reach 10°, stroke margin 0 mm, ball joint 25°, bar diameter
// 10 mm, condition number 2 × the start geometry's (at least 10), vertical deviation the start
// geometry's (not worse than the start), footprint the start geometry's largest anchor radius,
// platform size 40 mm, actuator spacing 60 mm (NEMA 23 motors are 57 mm wide), platform joint
// spacing 20 mm. The start-relative ones need the start geometry to reach the workspace; if it
// does not, they fall back to condition number 100 and vertical deviation 1 mm.
DesignConstraints default_design_constraints(const Geometry& start, const Workspace& workspace_about_home,
                                             const Tolerances& tolerances);

// The same for a design space: for both its start geometry and that geometry's rebuild from the
// start values (they differ within kSymmetryToleranceMm), each start-relative limit the looser of
// the two, so that the search's first point is feasible whenever the start geometry is.
DesignConstraints default_design_constraints(const DesignSpace& space, const Workspace& workspace_about_home,
                                             const Tolerances& tolerances);

// Throws InvalidInput("/constraints/<name>/<limit_name>", ...) for a non-finite limit, a
// negative one, or a zero upper limit (reach and stroke margin may be zero or negative).
void validate_design_constraints(const DesignConstraints& constraints);

// The workspace poses placed about the geometry's home: each position is home position + the
// pose's position (an offset, mm, base frame); the rotation is the pose's own.
Workspace workspace_about_home(const Geometry& geometry, const Workspace& offsets);

struct ConstraintValue {
  ConstraintKind kind = ConstraintKind::reach;
  bool enabled = true;
  double value = 0.0;      // the worst case, in the limit's unit; NaN if not computable (see where)
  double limit = 0.0;
  double violation = 0.0;  // beyond the limit, in its unit: value − limit (upper) or limit − value
  bool satisfied = true;   // violation ≤ kFeasibilityTolerance × scale
  bool active = false;     // satisfied and |violation| ≤ kActiveTolerance × scale
  std::string where;       // "pose 12, leg 3", "legs 0 and 5 at pose 4", "legs 2 and 3"
  // The workspace pose of the worst case (the pose count for the home pose); −1 when the
  // constraint is not per pose or its value is undefined.
  int pose = -1;
};

// Normalized violations at most this are satisfied (feasibility), and within this of the limit
// a constraint counts as active.
constexpr double kFeasibilityTolerance = 1e-6;
constexpr double kActiveTolerance = 1e-3;

struct DesignCriteria {
  // Every pose reachable, every Jacobian regular (and, monte_carlo, every sample's FK converged):
  // then the objective and all constraint values are defined.
  bool computable = false;
  double objective = 0.0;  // mm; +inf if not computable
  // First-order worst cases, max over the poses (whatever the objective kind).
  double max_horizontal_mm = 0.0;
  double max_vertical_mm = 0.0;
  double max_yaw_rad = 0.0;
  // Per pose (first_order) or pose-major per pose and sample (monte_carlo), mm; +inf where not
  // computable. The objective is their maximum.
  std::vector<double> objective_entries;
  // Every enabled constraint per pose, leg and pair, as violation ÷ scale (> 0: violated), capped
  // softly above 10 so that the optimizer sees finite numbers; undefined ones are 10 + ln(991).
  // Its size depends only on the workspace and which constraints are enabled.
  std::vector<double> constraint_entries;
  std::array<ConstraintValue, kConstraintKinds> constraints;
  double worst_violation = 0.0;  // max over the enabled constraints of violation ÷ scale
  bool feasible() const { return computable && worst_violation <= kFeasibilityTolerance; }
};

// Evaluates a candidate over the workspace (absolute poses, e.g. from workspace_about_home).
// Never throws for a bad candidate: unreachable poses and singular Jacobians are reported through
// `computable`, the reach values and the capped entries.
DesignCriteria evaluate_design(const Geometry& geometry, const Workspace& workspace, const Tolerances& tolerances,
                               const ObjectiveOptions& objective_options, const DesignConstraints& constraints);

}  // namespace hexaglide
