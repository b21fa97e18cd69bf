#include "hexaglide/kinematics/kinematics.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

#include "hexaglide/invalid_input.hpp"
#include "detail/bar_constraints.hpp"

namespace hexaglide {

namespace {

// Discriminant (mm²) of leg i's quadratic |a − q·s|² = L² and, if it is non-negative, its root q.
double leg_joint_travel(const Leg& leg, const Pose& X_BP, double branch_sign, double& q_mm) {
  const Vector3 a = X_BP.position_B_mm + X_BP.R_BP * leg.platform_joint_P_mm - leg.base_anchor_B_mm;
  const double sa = leg.axis_B.dot(a);
  const double disc = sa * sa - a.squaredNorm() + leg.bar_length_mm * leg.bar_length_mm;
  if (disc >= 0.0) q_mm = sa + branch_sign * std::sqrt(disc);
  return disc;
}

double branch_sign(const Geometry& geometry) {
  return geometry.ik_branch == IkBranch::platform_above_joints ? -1.0 : 1.0;
}

// Solves A·x = b by Gaussian elimination with partial pivoting (the FK's hot path; about three
// times faster than Eigen's PartialPivLU at this size). Returns false if a pivot falls below
// rcond_min times the largest |A_ij|, i.e. the bar constraints are (nearly) singular.
bool solve_6x6(const Matrix6& A, const Vector6& b, double rcond_min, Vector6& x) {
  double m[6][7];
  double scale = 0.0;
  for (int r = 0; r < 6; ++r) {
    for (int c = 0; c < 6; ++c) {
      m[r][c] = A(r, c);
      scale = std::max(scale, std::abs(m[r][c]));
    }
    m[r][6] = b[r];
  }
  const double threshold = rcond_min * scale;
  for (int c = 0; c < 6; ++c) {
    int pivot = c;
    for (int r = c + 1; r < 6; ++r) {
      if (std::abs(m[r][c]) > std::abs(m[pivot][c])) pivot = r;
    }
    if (!(std::abs(m[pivot][c]) > threshold)) return false;
    if (pivot != c) {
      for (int k = c; k < 7; ++k) std::swap(m[c][k], m[pivot][k]);
    }
    const double inv = 1.0 / m[c][c];
    for (int r = c + 1; r < 6; ++r) {
      const double f = m[r][c] * inv;
      for (int k = c + 1; k < 7; ++k) m[r][k] -= f * m[c][k];
    }
  }
  for (int r = 5; r >= 0; --r) {
    double v = m[r][6];
    for (int k = r + 1; k < 6; ++k) v -= m[r][k] * x[k];
    x[r] = v / m[r][r];
  }
  return true;
}

}  // namespace

bool inverse_kinematics_unchecked(const Geometry& geometry, const Pose& X_BP, JointVector& q_mm) {
  const double sign = branch_sign(geometry);
  for (int i = 0; i < kLegCount; ++i) {
    if (!(leg_joint_travel(geometry.legs[i], X_BP, sign, q_mm[i]) >= 0.0)) return false;
  }
  return true;
}

IkResult inverse_kinematics(const Geometry& geometry, const Pose& X_BP, bool check_stroke) {
  IkResult result;
  const double sign = branch_sign(geometry);
  for (int i = 0; i < kLegCount; ++i) {
    const double disc = leg_joint_travel(geometry.legs[i], X_BP, sign, result.q_mm[i]);
    if (!(disc >= 0.0)) {
      IkFailure f{IkFailure::Kind::unreachable, i};
      f.discriminant_mm2 = disc;
      result.failure = f;
      return result;
    }
  }
  if (check_stroke) {
    for (int i = 0; i < kLegCount; ++i) {
      const Leg& leg = geometry.legs[i];
      const double q = result.q_mm[i];
      if (q < leg.stroke_min_mm || q > leg.stroke_max_mm) {
        IkFailure f{IkFailure::Kind::stroke_limit, i};
        f.q_mm = q;
        f.limit_mm = q < leg.stroke_min_mm ? leg.stroke_min_mm : leg.stroke_max_mm;
        result.failure = f;
        return result;
      }
    }
  }
  return result;
}

std::string describe(const IkFailure& failure) {
  // Legs are numbered 1 to 6 in every sentence, as in the page's table and the paper.
  char buf[160];
  if (failure.kind == IkFailure::Kind::unreachable) {
    std::snprintf(buf, sizeof buf, "leg %d has discriminant %.6g mm^2 < 0 (bar too short to reach)",
                  failure.leg + 1, failure.discriminant_mm2);
  } else {
    std::snprintf(buf, sizeof buf, "leg %d needs q = %.6g mm, beyond the stroke limit %.6g mm",
                  failure.leg + 1, failure.q_mm, failure.limit_mm);
  }
  return buf;
}

void validate_fk_options(const FkOptions& options) {
  if (options.max_iterations < 1 || options.max_iterations > 1000) {
    throw InvalidInput("/max_iterations", std::to_string(options.max_iterations), "must be 1 to 1000");
  }
  if (!std::isfinite(options.residual_tolerance_mm) || !(options.residual_tolerance_mm > 0.0)) {
    throw InvalidInput("/residual_tolerance_mm", value_text(options.residual_tolerance_mm),
                       "must be a positive finite number");
  }
  if (!std::isfinite(options.singular_rcond) || !(options.singular_rcond > 0.0)) {
    throw InvalidInput("/singular_rcond", value_text(options.singular_rcond), "must be a positive finite number");
  }
}

const char* to_string(FkStatus status) { return enum_name(status); }

const char* to_string(IkFailure::Kind kind) { return enum_name(kind); }

FkResult forward_kinematics(const Geometry& geometry, const JointVector& q_mm,
                            const std::optional<Pose>& initial_guess, const FkOptions& options) {
  FkResult result;
  Vector3 joint_B_mm[kLegCount];
  detail::joint_positions(geometry, q_mm, joint_B_mm);
  Pose X = initial_guess ? *initial_guess : geometry.home;
  // The bar residuals cannot tell a rotation from a slightly skewed matrix: start from a true
  // rotation, or Newton "converges" to a non-rotation that fits the bars.
  if ((X.R_BP.transpose() * X.R_BP - Matrix3::Identity()).cwiseAbs().maxCoeff() > 1e-12) {
    X.R_BP = Eigen::Quaterniond(X.R_BP).normalized().toRotationMatrix();
  }
  detail::BarConstraints c;
  for (int iteration = 0;; ++iteration) {
    detail::evaluate_bar_residuals(geometry, joint_B_mm, X.position_B_mm, X.R_BP, c);
    result.iterations = iteration;
    result.residual_mm = c.residual_mm;
    if (!std::isfinite(c.residual_mm)) {
      result.status = FkStatus::singular;
      return result;
    }
    if (c.residual_mm <= options.residual_tolerance_mm) break;
    if (iteration >= options.max_iterations) {
      result.status = FkStatus::max_iterations;
      return result;
    }
    detail::fill_constraint_jacobian(c);
    Vector6 step;
    if (!solve_6x6(c.A, -c.g_mm, options.singular_rcond, step)) {
      result.status = FkStatus::singular;
      return result;
    }
    X.position_B_mm += step.head<3>();
    X.R_BP = rotation_from_vector(step.tail<3>()) * X.R_BP;
  }
  // Newton may converge onto the other assembly mode from a far initial guess.
  const double sign = -branch_sign(geometry);
  for (int i = 0; i < kLegCount; ++i) {
    if (sign * c.d_B[i].dot(geometry.legs[i].axis_B) < 0.0) {
      result.status = FkStatus::other_branch;
      return result;
    }
  }
  result.status = FkStatus::converged;
  result.pose = X;
  return result;
}

std::array<Vector3, kLegCount> joint_positions_B_mm(const Geometry& geometry, const JointVector& q_mm) {
  std::array<Vector3, kLegCount> out;
  for (int i = 0; i < kLegCount; ++i) {
    const Leg& leg = geometry.legs[i];
    out[i] = leg.base_anchor_B_mm + q_mm[i] * leg.axis_B;
  }
  return out;
}

std::array<Vector3, kLegCount> platform_joint_positions_B_mm(const Geometry& geometry, const Pose& X_BP) {
  std::array<Vector3, kLegCount> out;
  for (int i = 0; i < kLegCount; ++i) out[i] = X_BP.position_B_mm + X_BP.R_BP * geometry.legs[i].platform_joint_P_mm;
  return out;
}

}  // namespace hexaglide
