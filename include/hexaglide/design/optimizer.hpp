// Geometry optimization (NLopt): the design with the least worst-case pose error under the tolerances.
#pragma once

#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "hexaglide/enum_names.hpp"
#include "hexaglide/design/design_criteria.hpp"
#include "hexaglide/design/design_space.hpp"
#include "hexaglide/study/first_order.hpp"

namespace hexaglide {

// The search minimizes the objective's maximum over the workspace in epigraph form: over the
// free variables (each scaled to [0, 1] by its bounds) and an extra variable τ,
//   minimize τ  subject to  f_e(x)/f_0 ≤ τ for every objective entry e (pose, or pose and sample),
//                           g_c(x) ≤ −1e-7 for every entry of every enabled constraint,
// with f_0 the start's objective (entries beyond 10 are soft-capped, 10 + ln(v − 9), to stay
// finite). This is the exact minimax problem with smooth functions (no smoothed max), so SLSQP
// applies. Gradients are central differences, step 4e-6 of each variable's range (about ε^⅓),
// evaluated in parallel. A local search whose last iterate is feasible only up to a small
// violation (< 1e-2; SLSQP's linearization) is polished: searched again from that iterate aiming
// further inside the limits (4 × the violation, at least 1e-5), up to 3 times.
// (NLopt's MMA and CCSAQ are not offered: their dual subproblem has one variable per constraint
// entry, about 8000 here, and one iteration took over a second.)
enum class SearchMethod {
  slsqp,   // NLOPT_LD_SLSQP (default)
  cobyla,  // NLOPT_LN_COBYLA, derivative-free
};
template <>
struct EnumNames<SearchMethod> {
  static constexpr EnumName<SearchMethod> table[] = {
      {SearchMethod::slsqp, "slsqp"},
      {SearchMethod::cobyla, "cobyla"},
  };
  static constexpr const char* hint = "";
};
const char* to_string(SearchMethod method);

constexpr int kStartCandidates = 24;

struct SearchOptions {
  SearchMethod method = SearchMethod::slsqp;
  // Multi-start: local searches from the start geometry (clamped into the bounds) and from
  // starts − 1 random points in the bounds; the best feasible result wins. Each random start is
  // the best of kStartCandidates points drawn uniformly from `seed` (feasible ones by objective,
  // then the others by worst violation), so that no local search begins where the workspace
  // cannot even be reached.
  int starts = 8;
  std::uint64_t seed = 1;  // the random starts, and nlopt::srand in the calling thread
  // Budget in candidate evaluations (evaluate_design calls, finite differences included), shared
  // evenly by the starts (unused shares carry over to the next start).
  long max_evaluations = 20000;
  // Wall-clock safety net for the whole call (search, Pareto sweep, studies). The result is
  // identical for the same request and seed whatever the thread count, unless this limit stops it.
  double time_limit_s = 120.0;
  double relative_tolerance = 1e-6;  // ftol_rel and xtol_rel of each local search
  int threads = 0;                   // 0: all cores
};

struct OptimizationRequest {
  DesignSpace space;            // includes the start geometry
  Workspace workspace_offsets;  // poses about the home, see workspace_about_home
  Tolerances tolerances;
  ObjectiveOptions objective;
  DesignConstraints constraints;
  SearchOptions search;
  // The Monte Carlo studies of the start and the optimum (and each Pareto point).
  int study_samples_per_pose = 100;
  std::uint64_t study_seed = 1;
  // Trade-off sweep: with the footprint limit set to each radius, a search from the main optimum
  // (pareto_point), ascending; joined by join_pareto_points. Empty: no sweep.
  std::vector<double> pareto_footprint_radii_mm;
  long pareto_max_evaluations_per_point = 2000;
};

// The paper-prototype set-up: symmetric design space from `start`, the paper's combined ISO
// 2768-f tolerances, the x, y ±30 mm grid in 5 mm steps about home (169 poses), first-order
// horizontal objective, default constraints, footprint sweep at 1, 1.25, 1.5 and 2 × the
// footprint limit.
OptimizationRequest default_optimization_request(const Geometry& start);

// Throws InvalidInput for a bad request (design space, constraints, tolerances, options; the
// pointers are those of the JSON form in io/optimization_json.hpp).
void validate_optimization_request(const OptimizationRequest& request);

// One geometry judged: criteria and, if every workspace pose is reachable, the Monte Carlo study
// of the request's tolerances with its first-order propagation.
struct DesignReport {
  Geometry geometry;
  Eigen::VectorXd values;  // every design variable, units as their names
  DesignCriteria criteria;
  bool studied = false;
  StudyResult study;
  FirstOrderResult first_order;
  double monte_carlo_max_horizontal_mm = 0.0;  // max over poses of the worst sample's |(dx, dy)|
};

struct ConvergencePoint {
  long evaluations = 0;  // candidate evaluations so far
  int start = 0;         // which local search: index into OptimizationResult::starts
  double objective_mm = 0.0;    // at this iterate (inf if not computable)
  double worst_violation = 0.0;  // normalized, ≤ 1e-6: feasible
  double best_feasible_objective_mm = 0.0;  // so far; inf before the first feasible point
};

struct StartSummary {
  // "start_geometry", "random"; when no start found a feasible point, "feasibility_search" (the
  // largest violation minimized from the least infeasible candidate) and, if that succeeded,
  // "after_feasibility_search" (a local search from its feasible point).
  std::string origin;
  Eigen::VectorXd initial_values;  // every design variable
  std::string nlopt_result;        // "xtol_reached", "maxeval_reached", "roundoff_limited", ...
  long evaluations = 0;
  // At the point NLopt returned, evaluated again (NLopt may return an infeasible point or not
  // the best one it saw and still report success).
  double returned_objective_mm = 0.0;
  double returned_worst_violation = 0.0;
  bool returned_feasible = false;
  // The best feasible point this start visited (inf if none).
  double best_feasible_objective_mm = 0.0;
};

enum class OptimizationStatus {
  optimized,   // `optimum` is the best feasible design found
  infeasible,  // no feasible design found: no optimum, `message` names the worst violation
  cancelled,   // the progress callback returned false; `optimum` is the best feasible so far, if any
};
// completed: every start ran to its own stopping test. evaluation_budget: at least one local
// search was cut short by its share of the budget. time_limit, cancelled: the search was stopped.
enum class StopReason { completed, evaluation_budget, time_limit, cancelled };
template <>
struct EnumNames<OptimizationStatus> {
  static constexpr EnumName<OptimizationStatus> table[] = {
      {OptimizationStatus::optimized, "optimized"},
      {OptimizationStatus::infeasible, "infeasible"},
      {OptimizationStatus::cancelled, "cancelled"},
  };
  static constexpr const char* hint = "";
};
template <>
struct EnumNames<StopReason> {
  static constexpr EnumName<StopReason> table[] = {
      {StopReason::completed, "completed"},
      {StopReason::evaluation_budget, "evaluation_budget"},
      {StopReason::time_limit, "time_limit"},
      {StopReason::cancelled, "cancelled"},
  };
  static constexpr const char* hint = "";
};
const char* to_string(OptimizationStatus status);
const char* to_string(StopReason reason);

struct ParetoPoint {
  double footprint_radius_mm = 0.0;  // the limit
  bool feasible = false;
  double objective_mm = 0.0;
  double monte_carlo_max_horizontal_mm = 0.0;  // 0 if not studied
  double base_radius_mm = 0.0;                 // largest anchor radius used
  std::vector<std::string> active_constraints;
  long evaluations = 0;              // of this point's own search
  std::optional<Geometry> geometry;  // present when feasible
  Eigen::VectorXd values;            // the design's variables (empty when none was found)
  // Set by join_pareto_points when this point's own search found no design as good as a smaller
  // radius's: that radius, whose design the point holds instead (a larger footprint admits it).
  std::optional<double> design_from_footprint_radius_mm;
  // time_limit or cancelled: this point's search was stopped; else completed.
  StopReason search_stop = StopReason::completed;
};

struct OptimizationResult {
  OptimizationStatus status = OptimizationStatus::infeasible;
  StopReason stop_reason = StopReason::completed;
  std::string message;
  DesignReport start;
  std::optional<DesignReport> optimum;
  // Status infeasible: the least infeasible candidate's worst normalized violation and the
  // constraint it is in (message lists every violated one). Otherwise the optimum's worst
  // (≤ 1e-6; negative: the smallest margin) and "".
  double worst_violation = 0.0;
  std::string worst_constraint;
  long evaluations = 0;
  double wall_s = 0.0;  // not reproducible; everything else is
  std::vector<StartSummary> starts;
  std::vector<ConvergencePoint> history;  // every NLopt iterate, thinned by 2 whenever it passes 4096
  std::vector<ParetoPoint> pareto;
};

// Progress: (candidate evaluations so far, best objective in mm — of the best feasible point, or
// of the least infeasible one while none is feasible —, whether a feasible point was found).
// Returning false cancels the search.
using OptimizationProgress = std::function<bool(long, double, bool)>;

// Validates the request (throws InvalidInput), then searches. Numerical outcomes are values:
// an infeasible design space gives status infeasible and no optimum, never an exception.
// It is the three parts below run in turn: optimize_geometry_without_sweep, then (if
// pareto_sweep_follows) pareto_point for each radius, ascending, until one is stopped, then
// join_pareto_points. Each point depends only on the request, the main optimum and its index, so
// the points can be computed apart (in other processes) and joined into the same result.
OptimizationResult optimize_geometry(const OptimizationRequest& request,
                                     const OptimizationProgress& progress = nullptr);

// The main search alone: starts, feasibility phases, the start's and the optimum's reports.
// `pareto` is empty, `evaluations` and `stop_reason` are the main search's.
OptimizationResult optimize_geometry_without_sweep(const OptimizationRequest& request,
                                                   const OptimizationProgress& progress = nullptr);

// The sweep's radii in the order of the result's points: request.pareto_footprint_radii_mm, ascending.
std::vector<double> pareto_radii(const OptimizationRequest& request);

// Whether the sweep follows a main search that ended with `main_stop`: there are radii, an
// optimum, and the search was neither cancelled nor out of time.
bool pareto_sweep_follows(const OptimizationRequest& request, bool has_optimum, StopReason main_stop);

// Point `index` of the sweep (radius pareto_radii(request)[index]): a continuation from
// `optimum_values` (every design variable of the main optimum): the footprint limit moves from
// the request's limit to the radius in equal steps of at most a quarter of that limit, each step
// one local search from the previous step's best feasible design, at most
// request.pareto_max_evaluations_per_point evaluations in all; then the last step's best
// feasible design reported (criteria under the radius, Monte Carlo study). A radius equal to the
// request's footprint limit takes the optimum itself (no search, 0 evaluations). NLopt is
// seeded from (search.seed, index). time_limit_s: this point's wall-clock safety net (search_stop
// time_limit when it passes); progress as optimize_geometry's, evaluations counted from 0.
// Throws InvalidInput for a bad request or index.
ParetoPoint pareto_point(const OptimizationRequest& request, const Eigen::VectorXd& optimum_values, int index,
                         double time_limit_s, const OptimizationProgress& progress = nullptr);

// The sweep's points (in radius order, as pareto_point made them, possibly fewer than the radii)
// joined, with a monotone repair: a point whose design is infeasible or worse than a smaller
// radius's best takes that design, reported again under its own limit (its evaluations and
// search_stop stay its own; design_from_footprint_radius_mm names the radius). Only the
// repaired points are rebuilt; the others are returned as given (they need only
// footprint_radius_mm, feasible, objective_mm and values for the decision).
struct ParetoSweep {
  std::vector<ParetoPoint> points;
  long evaluations = 0;  // the points' searches, in all
  bool cancelled = false, timed_out = false;  // a point's search was stopped
};
ParetoSweep join_pareto_points(const OptimizationRequest& request, std::vector<ParetoPoint> points);

// The result's stop reason once the sweep has run: cancelled if a point was, else the main
// search's unless it completed, else time_limit if a point ran out of time.
StopReason stop_reason_after_sweep(StopReason main_stop, const ParetoSweep& sweep);

}  // namespace hexaglide
