// Internal: what the geometry search has seen (best points, history) and why it stopped, free of NLopt.
#pragma once

#include <Eigen/Core>
#include <algorithm>
#include <cstddef>
#include <limits>
#include <optional>
#include <utility>
#include <vector>

#include "detail/parallel_indices.hpp"
#include "hexaglide/design/optimizer.hpp"

namespace hexaglide::detail {

struct Candidate {
  Eigen::VectorXd values;  // every design variable
  DesignCriteria criteria;
};

// The best feasible and the least infeasible candidate offered (overall and, for the start
// summaries, the best objective of the current start) and the convergence history, thinned by
// halves whenever it reaches history_limit points. No NLopt, no evaluation: the search offers it
// points.
class SearchLedger {
 public:
  static constexpr std::size_t kHistoryLimit = 4096;
  explicit SearchLedger(std::size_t history_limit = kHistoryLimit) : history_limit_(history_limit) {}

  const std::optional<Candidate>& best_feasible() const { return best_feasible_; }
  const std::optional<Candidate>& least_infeasible() const { return least_infeasible_; }
  std::vector<ConvergencePoint>& history() { return history_; }
  double start_best() const { return start_best_; }
  void reset_best() {
    best_feasible_.reset();
    least_infeasible_.reset();
  }
  void begin_start(int index) {
    start_best_ = kInf;
    start_index_ = index;
  }
  void set_start_index(int index) { start_index_ = index; }
  void record_history(bool on) { record_history_ = on; }

  // One visited candidate, after `evaluations` evaluations in all.
  void record(const Eigen::VectorXd& values, const DesignCriteria& c, long evaluations) {
    if (c.feasible()) {
      if (!best_feasible_ || c.objective < best_feasible_->criteria.objective) best_feasible_ = Candidate{values, c};
      start_best_ = std::min(start_best_, c.objective);
    } else if (!least_infeasible_ || c.worst_violation < least_infeasible_->criteria.worst_violation) {
      least_infeasible_ = Candidate{values, c};
    }
    if (record_history_ && ++history_counter_ % history_stride_ == 0) {
      history_.push_back({evaluations, start_index_, c.objective, c.worst_violation,
                          best_feasible_ ? best_feasible_->criteria.objective : kInf});
      if (history_.size() >= history_limit_) {
        std::vector<ConvergencePoint> kept;
        for (std::size_t k = 1; k < history_.size(); k += 2) kept.push_back(history_[k]);
        history_ = std::move(kept);
        history_stride_ *= 2;
      }
    }
  }
  // The progress report's figure: the best feasible objective, else the least infeasible one's.
  double best_so_far_mm() const {
    return best_feasible_ ? best_feasible_->criteria.objective
                          : (least_infeasible_ ? least_infeasible_->criteria.objective : kInf);
  }

 private:
  static constexpr double kInf = std::numeric_limits<double>::infinity();
  std::size_t history_limit_;
  std::optional<Candidate> best_feasible_;
  std::optional<Candidate> least_infeasible_;
  double start_best_ = kInf;
  std::vector<ConvergencePoint> history_;
  long history_counter_ = 0;
  long history_stride_ = 1;
  int start_index_ = 0;
  bool record_history_ = true;
};

// What stopped the main search, gathered by the phases; the status and the stop reason are
// decided from it in one place each (optimization_status, stop_reason; the sweep's part in
// stop_reason_after_sweep, optimizer.hpp).
struct SearchStops {
  bool cancelled_in_search = false;   // the progress callback returned false
  bool timed_out_in_search = false;   // the time limit passed
  bool budget_exhausted = false;      // a local search was cut short by its share, or none was left
};

// cancelled (during the search) first; then whether a feasible design was found.
inline OptimizationStatus optimization_status(const SearchStops& s, bool feasible_found) {
  if (s.cancelled_in_search) return OptimizationStatus::cancelled;
  return feasible_found ? OptimizationStatus::optimized : OptimizationStatus::infeasible;
}

// The first of: cancelled, out of time, out of evaluations in a start; else completed.
inline StopReason stop_reason(const SearchStops& s) {
  if (s.cancelled_in_search) return StopReason::cancelled;
  if (s.timed_out_in_search) return StopReason::time_limit;
  if (s.budget_exhausted) return StopReason::evaluation_budget;
  return StopReason::completed;
}

// Central differences of a vector function of y (n variables; y[n], τ, is held), each side on a
// worker: plus[j], minus[j] receive rows(y ± step·e_j) (count values). rows(yy, out) returns
// false where the function has another row count there; that side is then zero.
template <class Rows>
void central_difference_rows(const double* y, int n, std::size_t count, double step, int workers, Rows&& rows,
                             std::vector<std::vector<double>>& plus, std::vector<std::vector<double>>& minus) {
  plus.assign(n, std::vector<double>(count));
  minus.assign(n, std::vector<double>(count));
  for_each_index(2 * n, workers, 1, [&](int p, int) {
    const int j = p / 2;
    std::vector<double>& row = p % 2 == 0 ? plus[j] : minus[j];
    std::vector<double> yy(y, y + n + 1);
    yy[j] += (p % 2 == 0 ? 1.0 : -1.0) * step;
    if (!rows(yy, row.data())) std::fill(row.begin(), row.end(), 0.0);
  });
}

}  // namespace hexaglide::detail
