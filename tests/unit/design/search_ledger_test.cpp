// The geometry search's NLopt-free parts: the ledger, the stop decision, the central differences.
#include "detail/search_ledger.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

using namespace hexaglide;
using detail::SearchLedger;
using detail::SearchStops;

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

DesignCriteria criteria(double objective_mm, double worst_violation) {
  DesignCriteria c;
  c.computable = std::isfinite(objective_mm);
  c.objective = objective_mm;
  c.worst_violation = worst_violation;
  return c;
}

Eigen::VectorXd point(double v) { return Eigen::VectorXd::Constant(2, v); }

}  // namespace

TEST(SearchLedger, KeepsTheBestFeasibleAndTheLeastInfeasible) {
  SearchLedger ledger;
  EXPECT_EQ(ledger.best_so_far_mm(), kInf);
  ledger.record(point(1), criteria(3.0, 0.5), 1);   // infeasible
  EXPECT_FALSE(ledger.best_feasible());
  EXPECT_EQ(ledger.best_so_far_mm(), 3.0);          // the least infeasible one's while none is feasible
  ledger.record(point(2), criteria(1.0, 0.2), 2);   // less infeasible
  ledger.record(point(3), criteria(2.0, -0.1), 3);  // feasible
  ledger.record(point(4), criteria(2.5, -0.3), 4);  // feasible, worse
  ledger.record(point(5), criteria(0.5, 0.9), 5);   // infeasible, more violated
  ASSERT_TRUE(ledger.best_feasible());
  EXPECT_EQ(ledger.best_feasible()->values[0], 3);
  ASSERT_TRUE(ledger.least_infeasible());
  EXPECT_EQ(ledger.least_infeasible()->values[0], 2);
  EXPECT_EQ(ledger.best_so_far_mm(), 2.0);
  ledger.reset_best();
  EXPECT_FALSE(ledger.best_feasible());
  EXPECT_FALSE(ledger.least_infeasible());
}

TEST(SearchLedger, StartBestIsPerStartAndHistoryNamesTheStart) {
  SearchLedger ledger;
  ledger.begin_start(0);
  ledger.record(point(1), criteria(2.0, -1), 1);
  EXPECT_EQ(ledger.start_best(), 2.0);
  ledger.begin_start(1);
  EXPECT_EQ(ledger.start_best(), kInf);
  ledger.record(point(2), criteria(3.0, -1), 2);
  EXPECT_EQ(ledger.start_best(), 3.0);
  ASSERT_EQ(ledger.history().size(), 2u);
  EXPECT_EQ(ledger.history()[0].start, 0);
  EXPECT_EQ(ledger.history()[1].start, 1);
  EXPECT_EQ(ledger.history()[1].best_feasible_objective_mm, 2.0);  // the best overall so far
  ledger.record_history(false);
  ledger.record(point(3), criteria(1.0, -1), 3);
  EXPECT_EQ(ledger.history().size(), 2u);
  EXPECT_EQ(ledger.best_feasible()->criteria.objective, 1.0);  // still recorded as a candidate
}

TEST(SearchLedger, HistoryIsThinnedByHalvesAtItsLimit) {
  SearchLedger ledger(8);
  for (long k = 1; k <= 100; ++k) ledger.record(point(0), criteria(static_cast<double>(k), 1.0), k);
  const auto& h = ledger.history();
  EXPECT_LT(h.size(), 8u);
  EXPECT_GE(h.size(), 3u);
  for (size_t k = 1; k < h.size(); ++k) EXPECT_GT(h[k].evaluations, h[k - 1].evaluations);
  // evenly strided after thinning: every kept point is a multiple of the final stride
  const long stride = h[1].evaluations - h[0].evaluations;
  for (const ConvergencePoint& p : h) EXPECT_EQ(p.evaluations % stride, 0) << p.evaluations;
}

TEST(SearchStops, StopReasonIsTheFirstOfCancelledTimeBudget) {
  SearchStops s;
  EXPECT_EQ(detail::stop_reason(s), StopReason::completed);
  s.budget_exhausted = true;
  EXPECT_EQ(detail::stop_reason(s), StopReason::evaluation_budget);
  s.timed_out_in_search = true;
  EXPECT_EQ(detail::stop_reason(s), StopReason::time_limit);
  s.cancelled_in_search = true;
  EXPECT_EQ(detail::stop_reason(s), StopReason::cancelled);
}

TEST(SearchStops, StatusIsCancelledOnlyWhenTheSearchItselfWasCancelled) {
  SearchStops s;
  EXPECT_EQ(detail::optimization_status(s, true), OptimizationStatus::optimized);
  EXPECT_EQ(detail::optimization_status(s, false), OptimizationStatus::infeasible);
  s.cancelled_in_search = true;
  EXPECT_EQ(detail::optimization_status(s, true), OptimizationStatus::cancelled);
  EXPECT_EQ(detail::optimization_status(s, false), OptimizationStatus::cancelled);
}

// f(y) = (y0² + 3·y0·y1, sin y1, y1³): central differences against the analytic Jacobian, with
// τ (y[2]) held and the rows computed on several workers.
TEST(CentralDifferences, MatchTheAnalyticJacobian) {
  const double y[3] = {0.3, -0.7, 5.0};
  const double h = 1e-5;
  std::vector<std::vector<double>> plus, minus;
  detail::central_difference_rows(
      y, 2, 3, h, 3,
      [](const std::vector<double>& yy, double* row) {
        EXPECT_EQ(yy.size(), 3u);
        EXPECT_EQ(yy[2], 5.0);
        row[0] = yy[0] * yy[0] + 3 * yy[0] * yy[1];
        row[1] = std::sin(yy[1]);
        row[2] = yy[1] * yy[1] * yy[1];
        return true;
      },
      plus, minus);
  ASSERT_EQ(plus.size(), 2u);
  const double J[3][2] = {{2 * y[0] + 3 * y[1], 3 * y[0]}, {0.0, std::cos(y[1])}, {0.0, 3 * y[1] * y[1]}};
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 2; ++j) {
      EXPECT_NEAR((plus[j][i] - minus[j][i]) / (2 * h), J[i][j], 1e-8) << i << "," << j;
    }
  }
}

TEST(CentralDifferences, ASideWithAnotherRowCountIsZero) {
  const double y[2] = {0.5, 0.0};
  std::vector<std::vector<double>> plus, minus;
  detail::central_difference_rows(
      y, 1, 2, 0.1, 1,
      [](const std::vector<double>& yy, double* row) {
        if (yy[0] > 0.5) return false;
        row[0] = row[1] = 7.0;
        return true;
      },
      plus, minus);
  EXPECT_EQ(plus[0], (std::vector<double>{0.0, 0.0}));
  EXPECT_EQ(minus[0], (std::vector<double>{7.0, 7.0}));
}
