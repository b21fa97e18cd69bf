// Inverse kinematics in closed form and forward kinematics by Newton's method.
#pragma once

#include <optional>
#include <string>

#include "hexaglide/enum_names.hpp"
#include "hexaglide/kinematics/geometry.hpp"

namespace hexaglide {

using JointVector = Eigen::Matrix<double, kLegCount, 1>;  // q_i, mm of travel along each axis

// Why an IK solution is missing. Exactly one of the two conditions is reported, for the first
// leg (0-based) that fails.
struct IkFailure {
  enum class Kind { unreachable, stroke_limit } kind;
  int leg = -1;
  // unreachable: the discriminant (s·a)² − |a|² + L² in mm², negative.
  // stroke_limit: the joint travel q in mm and the limit it passes.
  double discriminant_mm2 = 0.0;
  double q_mm = 0.0;
  double limit_mm = 0.0;
};
template <>
struct EnumNames<IkFailure::Kind> {
  static constexpr EnumName<IkFailure::Kind> table[] = {
      {IkFailure::Kind::unreachable, "unreachable"},
      {IkFailure::Kind::stroke_limit, "stroke_limit"},
  };
  static constexpr const char* hint = "";
};
const char* to_string(IkFailure::Kind kind);

// "leg 2 has discriminant -12.5 mm^2 < 0" or "leg 0 needs q = 120.3 mm, beyond the limit 100 mm".
std::string describe(const IkFailure& failure);

struct IkResult {
  JointVector q_mm = JointVector::Zero();
  std::optional<IkFailure> failure;  // empty when q_mm is a valid solution
  bool ok() const { return !failure.has_value(); }
};

// For each leg, a = p_B + R_BP·P_i − S_i and the joint q solves |a − q·s_i| = L_i:
// q = s·a ∓ sqrt((s·a)² − |a|² + L²) (the sign from geometry.ik_branch).
// check_stroke: also report a q outside [stroke_min_mm, stroke_max_mm].
IkResult inverse_kinematics(const Geometry& geometry, const Pose& X_BP, bool check_stroke = true);

// Joint travel for a pose when the caller knows it is reachable (no stroke check). Returns
// false (leaving q_mm partly written) if a discriminant is negative.
bool inverse_kinematics_unchecked(const Geometry& geometry, const Pose& X_BP, JointVector& q_mm);

// The joints J_i = S_i + q_i·s_i on the actuator axes (base frame, mm) for joint travels q_mm.
std::array<Vector3, kLegCount> joint_positions_B_mm(const Geometry& geometry, const JointVector& q_mm);
// The platform joints p + R_BP·P_i in the base frame (mm) at the pose X_BP.
std::array<Vector3, kLegCount> platform_joint_positions_B_mm(const Geometry& geometry, const Pose& X_BP);

struct FkOptions {
  int max_iterations = 30;
  double residual_tolerance_mm = 1e-12;  // max |bar length error| accepted as converged
  double singular_rcond = 1e-12;  // smallest elimination pivot ÷ largest |A_ij| below which FK stops
};

// Throws InvalidInput for max_iterations outside 1..1000 (/max_iterations) or a non-positive or
// non-finite residual tolerance (/residual_tolerance_mm) or rcond (/singular_rcond).
void validate_fk_options(const FkOptions& options);

// converged: residual within tolerance on the geometry's IK branch. max_iterations: not within
// tolerance after FkOptions::max_iterations steps. singular: the constraint Jacobian lost rank
// (or the iterate became non-finite). other_branch: converged, but onto the assembly mode the
// geometry's ik_branch excludes (a bar points the wrong way along its axis).
enum class FkStatus { converged, max_iterations, singular, other_branch };
template <>
struct EnumNames<FkStatus> {
  static constexpr EnumName<FkStatus> table[] = {
      {FkStatus::converged, "converged"},
      {FkStatus::max_iterations, "max_iterations"},
      {FkStatus::singular, "singular"},
      {FkStatus::other_branch, "other_branch"},
  };
  static constexpr const char* hint = "";
};
const char* to_string(FkStatus status);

struct FkResult {
  FkStatus status = FkStatus::max_iterations;
  int iterations = 0;
  double residual_mm = 0.0;  // max over legs of | |bar vector| − L_i | at the last iterate
  // Set only when status == converged: a non-converged iterate is never offered as a pose.
  std::optional<Pose> pose;
};

// Newton's method on the six bar-length residuals g_i = |J_i − (p + R·P_i)| − L_i, with the
// analytic Jacobian rows [u_iᵀ, (r_i × u_i)ᵀ] over the base-frame twist (δp, δθ), where
// u_i is the unit bar direction and r_i = R·P_i; rotation updates are R ← exp(δθ)·R.
// q_mm: joint travels; initial_guess: start pose (the geometry's home if empty).
FkResult forward_kinematics(const Geometry& geometry, const JointVector& q_mm,
                            const std::optional<Pose>& initial_guess = std::nullopt,
                            const FkOptions& options = {});

}  // namespace hexaglide
