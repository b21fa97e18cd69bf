// Test support: compare an analytic Jacobian with central finite differences of a function.
#pragma once

#include <Eigen/Core>
#include <functional>
#include <gtest/gtest.h>
#include <string>

namespace hexaglide::test {

// f maps a perturbation δ (size n) to an output (size m); J is its analytic Jacobian at δ = 0.
// Each column is checked with step h: |J_col − (f(h·e) − f(−h·e)) / 2h| ≤ abs_tol + rel_tol·|J_col|.
inline ::testing::AssertionResult matches_finite_differences(
    const Eigen::MatrixXd& J, const std::function<Eigen::VectorXd(const Eigen::VectorXd&)>& f, double h,
    double abs_tol, double rel_tol) {
  const Eigen::Index n = J.cols();
  for (Eigen::Index k = 0; k < n; ++k) {
    Eigen::VectorXd e = Eigen::VectorXd::Zero(n);
    e[k] = h;
    const Eigen::VectorXd numeric = (f(e) - f(-e)) / (2.0 * h);
    const double error = (numeric - J.col(k)).norm();
    if (error > abs_tol + rel_tol * J.col(k).norm()) {
      return ::testing::AssertionFailure() << "column " << k << ": analytic " << J.col(k).transpose()
                                           << " vs numeric " << numeric.transpose() << " (error " << error << ")";
    }
  }
  return ::testing::AssertionSuccess();
}

}  // namespace hexaglide::test
