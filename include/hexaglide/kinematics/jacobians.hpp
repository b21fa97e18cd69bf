// Differential kinematics: J_q_x, the error Jacobian J_x_params, conditioning and amplification.
#pragma once

#include "hexaglide/kinematics/geometric_parameters.hpp"
#include "hexaglide/kinematics/kinematics.hpp"

namespace hexaglide {

using ParameterJacobian = Eigen::Matrix<double, 6, param::count>;

// J_q_x: joint rates (mm/s) from the platform twist (v_B in mm/s of the platform origin,
// omega_B in rad/s, both in the base frame): q̇ = J_q_x·[v; ω]. Row i is
// [u_iᵀ, (r_i × u_i)ᵀ] / (u_i·s_i), u_i the unit bar direction (joint → platform joint),
// r_i = R_BP·P_i. q_mm are the pose's joint travels (from inverse_kinematics).
Matrix6 jacobian_q_x(const Geometry& geometry, const Pose& X_BP, const JointVector& q_mm);

// J_x_params: first-order change of the pose components (x, y, z in mm; rx, ry, rz in rad,
// extrinsic Euler as Pose::components) per geometric parameter deviation (layout in
// geometric_parameters.hpp), with the commanded joints q_mm held fixed.
// Returns false if the constraint Jacobian is singular (then J is left unspecified).
bool jacobian_x_params(const Geometry& geometry, const Pose& X_BP, const JointVector& q_mm,
                       ParameterJacobian& J_x_params);

// The singular values of J_q_x with its angular columns divided by the mean platform radius
// (mm/mm in both halves), descending, and the one singularity rule every conditioning measure
// uses: J_q_x is singular when σmin ≤ kSingularRatio·σmax or an entry is not finite; then the
// condition number is +inf.
constexpr double kSingularRatio = 1e-12;
struct ScaledSpectrum {
  Vector6 singular_values = Vector6::Zero();
  bool singular = true;
  double condition_number = 0.0;  // σmax/σmin, +inf if singular
};
ScaledSpectrum scaled_spectrum(const Geometry& geometry, const Matrix6& J_q_x);

struct Conditioning {
  // Condition number (σmax/σmin) of J_q_x with its angular columns scaled by the mean
  // platform-joint radius, so that both halves are in mm/mm. Infinite at a singularity.
  double condition_number = 0.0;
  // Largest horizontal platform displacement per mm of a single joint error, max over legs:
  // max_i |(J_x_q)_{xy, i}| (mm/mm); 3.19 at the prototype's home (jacobians_test: 2.5-4).
  double horizontal_amplification = 0.0;
  // Largest platform displacement per mm of joint error vector (spectral norm of the
  // position rows of J_x_q, mm/mm).
  double translational_gain = 0.0;
};

Conditioning conditioning(const Geometry& geometry, const Pose& X_BP, const JointVector& q_mm);

}  // namespace hexaglide
