// First-order tolerance propagation through J_x_params: worst-case and RMS pose deviations.
#pragma once

#include <vector>

#include "hexaglide/kinematics/jacobians.hpp"
#include "hexaglide/study/tolerance_study.hpp"

namespace hexaglide {

struct FirstOrderPose {
  // Interval bound per component: Σ_k |J_jk|·t_k over box tolerances, plus ψ·|(J_j,t1, J_j,t2)|
  // per axis cone. x, y, z in mm, rx, ry, rz in rad.
  Vector6 worst_case = Vector6::Zero();
  // RMS per component for the study's distributions (U(−t, t): t²/3; cone tilt: ψ²/6 per axis).
  Vector6 rms = Vector6::Zero();
  // Worst-case horizontal deviation max |(dx, dy)| over the tolerance set (mm), exact up to a
  // factor 1 + 3e-6 (the support function is evaluated on 720 directions and bounded above).
  double worst_case_horizontal_mm = 0.0;
  // worst_case_horizontal_mm ÷ the largest enabled length tolerance (mm/mm); 0 if none.
  double horizontal_amplification = 0.0;
  bool singular = false;
};

struct FirstOrderResult {
  std::vector<FirstOrderPose> poses;
  std::array<FieldStatistics, 6> worst_case_statistics;
  FieldStatistics horizontal_amplification_statistics;
  // The progress hook returned false: the poses after the last one reported are left zero and
  // the statistics are not computed.
  bool cancelled = false;
};

// Throws InvalidInput as run_tolerance_study for unreachable poses or negative tolerances.
// progress (optional) is called after each pose with (poses done, total), from the calling
// thread; returning false cancels (result.cancelled). Without it, or while it returns true, the
// result is the same.
FirstOrderResult first_order_propagation(const Geometry& geometry, const Workspace& workspace,
                                         const Tolerances& tolerances, const StudyProgress& progress = nullptr);

FirstOrderPose first_order_pose(const ParameterJacobian& J_x_params, const Tolerances& tolerances);

}  // namespace hexaglide
