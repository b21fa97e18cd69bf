#include "hexaglide/study/first_order.hpp"

#include <algorithm>
#include <cmath>

#include "hexaglide/units.hpp"

namespace hexaglide {
namespace {

constexpr int kDirections = 720;  // over [0, π): the support function is even

}  // namespace

FirstOrderPose first_order_pose(const ParameterJacobian& J, const Tolerances& t) {
  FirstOrderPose out;
  const double psi_rad = arcmin_to_rad(t.axis_orientation_arcmin);
  // Box half-widths per parameter; the axis tilts are cones, handled per leg below.
  ParameterVector box = ParameterVector::Zero();
  box.segment<6>(param::bar_length).setConstant(t.bar_length_mm);
  box.segment<18>(param::base_anchor).setConstant(t.axis_position_mm);
  box.segment<18>(param::platform_joint).setConstant(t.platform_joint_mm);
  box.segment<6>(param::joint_offset).setConstant(t.joint_zero_offset_mm);
  for (int j = 0; j < 6; ++j) {
    double worst = 0.0, variance = 0.0;
    for (int k = 0; k < param::count; ++k) {
      worst += std::abs(J(j, k)) * box[k];
      variance += J(j, k) * J(j, k) * box[k] * box[k] / 3.0;
    }
    for (int i = 0; i < kLegCount; ++i) {
      const double a = J(j, param::axis_tilt + 2 * i), b = J(j, param::axis_tilt + 2 * i + 1);
      worst += psi_rad * std::hypot(a, b);
      variance += (a * a + b * b) * psi_rad * psi_rad / 6.0;
    }
    out.worst_case[j] = worst;
    out.rms[j] = std::sqrt(variance);
  }
  // max |(dx, dy)| over the tolerance set = max over unit u of its support function
  // h(u) = Σ_k t_k |u·c_k| + Σ_i ψ |M_iᵀ u|; sampled at spacing Δ, max h ≤ max_sampled / cos(Δ/2).
  double best = 0.0;
  for (int d = 0; d < kDirections; ++d) {
    const double angle = kPi * d / kDirections;
    const double ux = std::cos(angle), uy = std::sin(angle);
    double h = 0.0;
    for (int k = 0; k < param::count; ++k) h += box[k] * std::abs(ux * J(0, k) + uy * J(1, k));
    for (int i = 0; i < kLegCount; ++i) {
      const int a = param::axis_tilt + 2 * i;
      h += psi_rad * std::hypot(ux * J(0, a) + uy * J(1, a), ux * J(0, a + 1) + uy * J(1, a + 1));
    }
    best = std::max(best, h);
  }
  out.worst_case_horizontal_mm = best / std::cos(0.5 * kPi / kDirections);
  const double length_tolerance_mm =
      std::max({t.bar_length_mm, t.axis_position_mm, t.platform_joint_mm, t.joint_zero_offset_mm});
  out.horizontal_amplification =
      length_tolerance_mm > 0.0 ? out.worst_case_horizontal_mm / length_tolerance_mm : 0.0;
  return out;
}

FirstOrderResult first_order_propagation(const Geometry& geometry, const Workspace& workspace,
                                         const Tolerances& tolerances, const StudyProgress& progress) {
  validate_tolerances(tolerances);
  const std::vector<JointVector> q_mm = commanded_joints(geometry, workspace);
  FirstOrderResult result;
  const int n = static_cast<int>(workspace.poses.size());
  result.poses.resize(n);
  std::vector<double> amplification(n);
  std::array<std::vector<double>, 6> fields;
  for (auto& f : fields) f.resize(n);
  for (int k = 0; k < n; ++k) {
    const Pose& X = workspace.poses[k];
    ParameterJacobian J;
    if (!jacobian_x_params(geometry, X, q_mm[k], J)) {
      result.poses[k].singular = true;
    } else {
      result.poses[k] = first_order_pose(J, tolerances);
      amplification[k] = result.poses[k].horizontal_amplification;
      for (int j = 0; j < 6; ++j) fields[j][k] = result.poses[k].worst_case[j];
    }
    if (progress && !progress(k + 1, n)) {
      result.cancelled = true;
      return result;
    }
  }
  for (int j = 0; j < 6; ++j) result.worst_case_statistics[j] = field_statistics(fields[j]);
  result.horizontal_amplification_statistics = field_statistics(amplification);
  return result;
}

}  // namespace hexaglide
