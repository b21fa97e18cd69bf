#include "hexaglide/design/optimizer.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <functional>
#include <limits>
#include <nlopt.hpp>

#include "hexaglide/invalid_input.hpp"
#include "hexaglide/threads.hpp"
#include "detail/epigraph.hpp"
#include "detail/parallel_indices.hpp"
#include "detail/search_ledger.hpp"
#include "hexaglide/study/paper_reference.hpp"

namespace hexaglide {
namespace {

using Clock = std::chrono::steady_clock;
constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kFiniteDifferenceStep = 4e-6;  // of each variable's range (≈ cube root of ε)
constexpr double kConstraintTarget = 1e-7;      // the search aims this far inside every limit
// A local search that ends this close to feasible (SLSQP's linearization left 3e-5 with
// 43 variables) is polished: searched again from there, aiming further inside the limits.
constexpr double kPolishBelow = 1e-2;
constexpr int kPolishRounds = 3;
// The feasibility search (no feasible point found) stops once every row is this far inside.
constexpr double kFeasibilityLower = -0.01;
constexpr double kEpigraphUpper = 20.0;         // τ's upper bound (entries are soft-capped near 17)
// A sweep point's footprint limit moves from the main limit to its radius in steps of at most
// this fraction of the main limit. On the prototype's default request one local search from the
// main optimum straight to 1.5 or 2 × the limit found nothing better than its start; steps of a
// quarter reach the front the earlier warm start along the radii found (docs/performance.md).
constexpr double kParetoContinuationStep = 0.25;

std::uint64_t mix64(std::uint64_t z) {
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  return z ^ (z >> 31);
}

// Uniform in [0, 1) from (seed, start, coordinate): independent of everything else.
double start_coordinate(std::uint64_t seed, int start, int coordinate) {
  const std::uint64_t h = mix64(mix64(mix64(seed ^ 0x6f7074696d697a65ULL) + static_cast<std::uint64_t>(start)) +
                                static_cast<std::uint64_t>(coordinate));
  return static_cast<double>(h >> 11) * 0x1.0p-53;
}

using detail::soft_cap;

nlopt::algorithm nlopt_algorithm(SearchMethod m) {
  switch (m) {
    case SearchMethod::slsqp: return nlopt::LD_SLSQP;
    case SearchMethod::cobyla: return nlopt::LN_COBYLA;
  }
  return nlopt::LD_SLSQP;
}

const char* result_name(nlopt::result r) {
  switch (r) {
    case nlopt::SUCCESS: return "success";
    case nlopt::STOPVAL_REACHED: return "stopval_reached";
    case nlopt::FTOL_REACHED: return "ftol_reached";
    case nlopt::XTOL_REACHED: return "xtol_reached";
    case nlopt::MAXEVAL_REACHED: return "maxeval_reached";
    case nlopt::MAXTIME_REACHED: return "maxtime_reached";
    case nlopt::FAILURE: return "failure";
    case nlopt::INVALID_ARGS: return "invalid_args";
    case nlopt::OUT_OF_MEMORY: return "out_of_memory";
    case nlopt::ROUNDOFF_LIMITED: return "roundoff_limited";
    case nlopt::FORCED_STOP: return "forced_stop";
    default: return "unknown";
  }
}

// The ranges of the request's counts and budgets (the API's wording since the first release).
void require_integer_in(long long v, long long min, long long max, const char* pointer) {
  if (v < min || v > max) {
    throw InvalidInput(pointer, std::to_string(v),
                       "must be an integer from " + std::to_string(min) + " to " + std::to_string(max));
  }
}

// The violated enabled constraints of a candidate, worst (normalized) first, as
// "name: value against limit_name limit (where)"; `name` receives the worst one's name.
std::string violated_constraints_text(const DesignCriteria& c, std::string* name) {
  std::vector<std::pair<double, int>> violated;
  for (int k = 0; k < kConstraintKinds; ++k) {
    const ConstraintValue& v = c.constraints[k];
    if (!v.enabled || v.satisfied) continue;
    violated.push_back({v.violation / std::max(std::abs(v.limit), constraint_info(k).unit_scale), k});
  }
  std::stable_sort(violated.begin(), violated.end(), [](const auto& a, const auto& b) { return a.first > b.first; });
  std::string out;
  for (const auto& [normalized, k] : violated) {
    const ConstraintInfo& info = constraint_info(k);
    const ConstraintValue& v = c.constraints[k];
    if (name && out.empty()) *name = info.name;
    char buf[256];
    if (std::isnan(v.value)) {
      std::snprintf(buf, sizeof buf, "%s cannot be evaluated (%s)", info.name, v.where.c_str());
    } else {
      std::snprintf(buf, sizeof buf, "%s: %.6g against %s %.6g (%s)", info.name, v.value, info.limit_name, v.limit,
                    v.where.c_str());
    }
    out += (out.empty() ? "" : "; ") + std::string(buf);
  }
  return out;
}

using detail::Candidate;
using detail::SearchLedger;
using detail::SearchStops;
using detail::optimization_status;
using detail::stop_reason;

// The free variables scaled to [0, 1] by their bounds (y), the fixed ones held at their start.
class NormalizedVariables {
 public:
  explicit NormalizedVariables(const DesignSpace& space)
      : free_(space.free_indices()), base_(space.start_values()) {
    const int n = dimension();
    lo_.resize(n);
    range_.resize(n);
    for (int j = 0; j < n; ++j) {
      const DesignVariable& v = space.variables[free_[j]];
      lo_[j] = v.min;
      range_[j] = v.max - v.min;
    }
  }
  int dimension() const { return static_cast<int>(free_.size()); }
  // Every design variable for y (dimension() values; more are ignored).
  Eigen::VectorXd values(const double* y) const {
    Eigen::VectorXd v = base_;
    for (int j = 0; j < dimension(); ++j) v[free_[j]] = lo_[j] + y[j] * range_[j];
    return v;
  }
  // y of a design (clamped into the bounds).
  std::vector<double> normalized(const Eigen::VectorXd& values) const {
    std::vector<double> y(dimension());
    for (int j = 0; j < dimension(); ++j) {
      y[j] = std::clamp((values[free_[j]] - lo_[j]) / range_[j], 0.0, 1.0);
    }
    return y;
  }

 private:
  std::vector<int> free_;
  Eigen::VectorXd base_, lo_, range_;
};

// ---- NLopt plumbing: nothing about designs, criteria or budgets ----------------------------------

// What the constraint rows say after filling them: carry on, stop because the evaluation budget is
// spent (NLopt's result then reads maxeval_reached), or stop for another reason (forced_stop).
enum class RowsVerdict { go_on, budget_reached, stop };
using EpigraphRows =
    std::function<RowsVerdict(unsigned count, double* result, unsigned dim, const double* x, double* grad)>;

struct NloptSettings {
  SearchMethod method = SearchMethod::slsqp;
  double tau_lower = 0.0, tau_upper = 1.0;
  std::size_t rows = 0;          // the constraint vector's size
  double row_tolerance = 0.0;    // each row ≤ this counts as satisfied
  double relative_tolerance = 1e-6;
  int max_calls = 1;             // NLopt's own evaluation count (a backstop)
  double max_time_s = 1.0;
};

// min τ over (y, τ) in [0, 1]^n × [tau_lower, tau_upper] subject to rows(y, τ) ≤ row_tolerance,
// from y (n + 1 values, τ last), which receives the point NLopt returns. Returns NLopt's result
// as its name ("xtol_reached", "maxeval_reached", "forced_stop", "roundoff_limited", "failure").
std::string minimize_epigraph(const NloptSettings& s, std::vector<double>& y, const EpigraphRows& rows) {
  const unsigned n = static_cast<unsigned>(y.size()) - 1;
  nlopt::opt opt(nlopt_algorithm(s.method), n + 1);
  std::vector<double> lower(n + 1, 0.0), upper(n + 1, 1.0);
  lower[n] = s.tau_lower;
  upper[n] = s.tau_upper;
  opt.set_lower_bounds(lower);
  opt.set_upper_bounds(upper);
  opt.set_min_objective(
      [](unsigned dim, const double* x, double* grad, void*) {
        if (grad) {
          std::fill(grad, grad + dim, 0.0);
          grad[dim - 1] = 1.0;
        }
        return x[dim - 1];
      },
      nullptr);
  struct Callback {
    const EpigraphRows* rows;
    nlopt::opt* opt;
    bool budget_reached = false;
  } callback{&rows, &opt};
  opt.add_inequality_mconstraint(
      [](unsigned count, double* result, unsigned dim, const double* x, double* grad, void* data) {
        Callback& c = *static_cast<Callback*>(data);
        const RowsVerdict verdict = (*c.rows)(count, result, dim, x, grad);
        if (verdict == RowsVerdict::budget_reached) c.budget_reached = true;
        if (verdict != RowsVerdict::go_on) c.opt->force_stop();
      },
      &callback, std::vector<double>(s.rows, s.row_tolerance));
  opt.set_ftol_rel(s.relative_tolerance);
  opt.set_xtol_rel(s.relative_tolerance);
  opt.set_maxeval(s.max_calls);
  opt.set_maxtime(s.max_time_s);
  if (s.method == SearchMethod::cobyla) {  // derivative-free: its first simplex
    std::vector<double> step(n + 1, 0.05);
    step[n] = std::max(0.05, 0.1 * y[n]);
    opt.set_initial_step(step);
  }
  double f = 0.0;
  try {
    return result_name(opt.optimize(y, f));
  } catch (const nlopt::forced_stop&) {
    return callback.budget_reached ? "maxeval_reached" : "forced_stop";
  } catch (const nlopt::roundoff_limited&) {
    return "roundoff_limited";
  } catch (const std::bad_alloc&) {
    throw;
  } catch (const std::exception&) {
    return "failure";
  }
}

// ---- The search: evaluations, their budget and the ledger -------------------------------------

// Evaluates designs for the request (counting every evaluation against the budget, offering each
// visited one to the ledger and the progress callback) and runs local searches of the epigraph
// form (detail/epigraph.hpp) through minimize_epigraph, with central-difference gradients.
class Search {
 public:
  Search(const OptimizationRequest& request, const DesignConstraints& constraints, const OptimizationProgress& progress,
         Clock::time_point deadline, int threads)
      : request_(request),
        progress_(progress),
        deadline_(deadline),
        threads_(threads),
        constraints_(constraints),
        variables_(request.space) {}

  int dimension() const { return variables_.dimension(); }
  long evaluations() const { return evaluations_; }
  bool stopped() const { return cancelled_ || timed_out_; }
  bool cancelled() const { return cancelled_; }
  bool timed_out() const { return timed_out_; }
  const std::optional<Candidate>& best_feasible() const { return ledger_.best_feasible(); }
  const std::optional<Candidate>& least_infeasible() const { return ledger_.least_infeasible(); }
  std::vector<ConvergencePoint>& history() { return ledger_.history(); }
  void set_objective_scale(double s) { form_.objective_scale = s; }
  double start_best() const { return ledger_.start_best(); }
  void begin_start(int index) { ledger_.begin_start(index); }
  void record_history(bool on) { ledger_.record_history(on); }

  Eigen::VectorXd values(const double* y) const { return variables_.values(y); }
  std::vector<double> normalized(const Eigen::VectorXd& values) const { return variables_.normalized(values); }

  DesignCriteria evaluate(const Eigen::VectorXd& values) const {
    const Geometry g = design_geometry(request_.space, values);
    return evaluate_design(g, workspace_about_home(g, request_.workspace_offsets), request_.tolerances,
                           request_.objective, constraints_);
  }

  // The search's problem in epigraph form: minimize τ, or (feasibility) the largest violation.
  void set_feasibility(bool on) {
    form_.feasibility = on;
    form_.tau_lower = on ? kFeasibilityLower : 0.0;
  }

  struct LocalResult {
    std::string nlopt_result;
    Eigen::VectorXd returned;  // what NLopt returned: its best point by its own bookkeeping
    Eigen::VectorXd last;      // the last iterate, with its criteria
    DesignCriteria last_criteria;
    bool budget_hit = false;
  };

  // One local search from `initial` (all variables) with at most `budget` evaluations.
  // target: how far inside every limit (normalized) the search aims.
  LocalResult local_search(const Eigen::VectorXd& initial, long budget, int start_index,
                           double target = kConstraintTarget) {
    form_.target = target;
    ledger_.set_start_index(start_index);
    const int n = dimension();
    const bool gradient = request_.search.method != SearchMethod::cobyla;
    const long per_call = gradient ? 1 + 2L * n : 1;
    budget_end_ = evaluations_ + budget;
    LocalResult out;
    std::vector<double> y = normalized(initial);
    y.push_back(0.0);
    const Eigen::VectorXd x0 = values(y.data());
    ++evaluations_;
    const DesignCriteria c0 = evaluate(x0);
    last_values_ = x0;
    last_criteria_ = c0;
    offer(x0, c0);
    y[n] = form_.tau_of(c0);
    rows_ = form_.rows(c0);
    if (stopped() || budget < 1 + per_call) {
      out.nlopt_result = stopped() ? "forced_stop" : "maxeval_reached";
      out.budget_hit = !stopped();
      out.returned = x0;
      return out;
    }
    NloptSettings settings;
    settings.method = request_.search.method;
    settings.tau_lower = form_.tau_lower;
    settings.tau_upper = form_.tau_upper;
    settings.rows = rows_;
    settings.row_tolerance = std::max(0.0, kFeasibilityTolerance - target);
    settings.relative_tolerance = request_.search.relative_tolerance;
    // The budget is enforced in constraint_rows (exactly); NLopt's own count is a backstop.
    settings.max_calls = static_cast<int>(std::min(1000000000L, budget / per_call + 10));
    settings.max_time_s = std::max(1e-3, std::chrono::duration<double>(deadline_ - Clock::now()).count());
    out.nlopt_result = minimize_epigraph(settings, y, [this](unsigned count, double* result, unsigned dim,
                                                             const double* x, double* grad) {
      return constraint_rows(count, result, dim, x, grad);
    });
    if (out.nlopt_result == "maxeval_reached") out.budget_hit = true;
    out.returned = values(y.data());
    out.last = last_values_;
    out.last_criteria = last_criteria_;
    return out;
  }

  // Evaluates a point again (one NLopt returned, a random start), counts and offers it.
  DesignCriteria revisit(const Eigen::VectorXd& values) {
    ++evaluations_;
    DesignCriteria c = evaluate(values);
    offer(values, c);
    return c;
  }

 private:
  // Counts, records and offers one candidate the search visited (not the finite differences).
  void offer(const Eigen::VectorXd& values, const DesignCriteria& c) {
    ledger_.record(values, c, evaluations_);
    if (progress_ && !cancelled_) {
      if (!progress_(evaluations_, ledger_.best_so_far_mm(), ledger_.best_feasible().has_value())) cancelled_ = true;
    }
    if (Clock::now() >= deadline_) timed_out_ = true;
  }

  // The epigraph rows at (y, τ) and, with grad, their Jacobian from central differences.
  RowsVerdict constraint_rows(unsigned count, double* result, unsigned dim, const double* y, double* grad) {
    const int n = dimension();
    if (count != rows_ || static_cast<int>(dim) != n + 1) {
      std::fill(result, result + count, soft_cap(1000.0));
      return RowsVerdict::stop;
    }
    const Eigen::VectorXd x = values(y);
    ++evaluations_;
    const DesignCriteria c = evaluate(x);
    form_.fill(c, y[n], result);
    if (grad) {
      std::vector<std::vector<double>> plus, minus;
      detail::central_difference_rows(
          y, n, count, kFiniteDifferenceStep, detail::worker_count(threads_, 2 * n),
          [&](const std::vector<double>& yy, double* row) {
            const DesignCriteria cp = evaluate(values(yy.data()));
            if (form_.rows(cp) != count) return false;
            form_.fill(cp, y[n], row);
            return true;
          },
          plus, minus);
      evaluations_ += 2 * n;
      form_.jacobian(count, form_.tau_rows(c), plus, minus, kFiniteDifferenceStep, grad);
    }
    last_values_ = x;
    last_criteria_ = c;
    offer(x, c);
    const long per_call = grad ? 1 + 2L * n : 1;
    if (evaluations_ + per_call > budget_end_) return RowsVerdict::budget_reached;
    if (stopped()) return RowsVerdict::stop;
    return RowsVerdict::go_on;
  }

  const OptimizationRequest& request_;
  const OptimizationProgress& progress_;
  Clock::time_point deadline_;
  int threads_;
  DesignConstraints constraints_;
  NormalizedVariables variables_;
  detail::EpigraphForm form_{false, 1.0, kConstraintTarget, 0.0, kEpigraphUpper};
  long evaluations_ = 0;
  long budget_end_ = 0;
  bool cancelled_ = false;
  bool timed_out_ = false;
  SearchLedger ledger_;
  Eigen::VectorXd last_values_;
  DesignCriteria last_criteria_;
  std::size_t rows_ = 0;
};

// `geometry`: the start geometry itself for the start (the parameterization rebuilds it only
// within kSymmetryToleranceMm), else the design's.
DesignReport report(const OptimizationRequest& request, const Eigen::VectorXd& values, const DesignConstraints& c,
                    int threads, const Geometry* geometry = nullptr) {
  DesignReport r;
  r.values = values;
  r.geometry = geometry ? *geometry : design_geometry(request.space, values);
  const Workspace ws = workspace_about_home(r.geometry, request.workspace_offsets);
  r.criteria = evaluate_design(r.geometry, ws, request.tolerances, request.objective, c);
  if (!r.criteria.computable) return r;
  StudyOptions o;
  o.tolerances = request.tolerances;
  o.samples_per_pose = request.study_samples_per_pose;
  o.seed = request.study_seed;
  o.threads = threads;
  try {
    r.study = run_tolerance_study(r.geometry, ws, o);
    r.first_order = first_order_propagation(r.geometry, ws, request.tolerances);
  } catch (const InvalidInput&) {
    return r;  // a pose beyond a stroke: the criteria say which
  }
  r.studied = true;
  for (const PoseStudy& p : r.study.poses) {
    r.monte_carlo_max_horizontal_mm =
        std::max(r.monte_carlo_max_horizontal_mm, p.worst_sample_deviation.head<2>().norm());
  }
  return r;
}

std::vector<std::string> active_constraints(const DesignCriteria& c) {
  std::vector<std::string> out;
  for (int k = 0; k < kConstraintKinds; ++k) {
    if (c.constraints[k].enabled && c.constraints[k].active) out.push_back(constraint_info(k).name);
  }
  return out;
}

// ---- The phases of optimize_geometry -----------------------------------------------------------

// One call's shared state: the request, the search, the result being filled and what stopped it.
struct Run {
  const OptimizationRequest& request;
  Search& search;
  OptimizationResult& result;
  int threads;
  SearchStops stops;
};

// Every start, the feasibility phases included, ends the same way: one summary.
void finish_start(Run& run, const char* origin, const Eigen::VectorXd& initial, const Search::LocalResult& local,
                  long before, const DesignCriteria& back) {
  StartSummary summary;
  summary.origin = origin;
  summary.initial_values = initial;
  summary.nlopt_result = local.nlopt_result;
  summary.evaluations = run.search.evaluations() - before;
  summary.returned_objective_mm = back.objective;
  summary.returned_worst_violation = back.worst_violation;
  summary.returned_feasible = back.feasible();
  summary.best_feasible_objective_mm = run.search.start_best();
  run.result.starts.push_back(summary);
  if (local.budget_hit) run.stops.budget_exhausted = true;
}

// Random start s: the best of kStartCandidates points drawn in the bounds (feasible ones by
// objective, then computable ones by worst violation); they count against the start's share.
Eigen::VectorXd random_start(Run& run, int s) {
  const OptimizationRequest& request = run.request;
  const std::vector<int> free = request.space.free_indices();
  const int n = run.search.dimension();
  Eigen::VectorXd initial = request.space.start_values();
  std::optional<DesignCriteria> chosen;
  for (int attempt = 0; attempt < kStartCandidates && !run.search.stopped(); ++attempt) {
    Eigen::VectorXd x = request.space.start_values();
    for (int j = 0; j < n; ++j) {
      const DesignVariable& v = request.space.variables[free[j]];
      x[free[j]] = v.min + start_coordinate(request.search.seed, s * kStartCandidates + attempt, j) * (v.max - v.min);
    }
    const DesignCriteria c = run.search.revisit(x);
    const bool better =
        !chosen || (c.feasible() != chosen->feasible()
                        ? c.feasible()
                        : c.feasible() ? c.objective < chosen->objective
                                       : (c.computable != chosen->computable ? c.computable
                                                                             : c.worst_violation < chosen->worst_violation));
    if (better) {
      chosen = c;
      initial = x;
    }
  }
  return initial;
}

// Polish: SLSQP's last iterate is often the optimum up to a small violation (and NLopt may then
// return an earlier point it counted feasible); search again from it, aiming deeper inside the
// limits, while that promises a better feasible point than this start has.
void polish(Run& run, Search::LocalResult& local, DesignCriteria& back, long share, long before, int s) {
  Search& search = run.search;
  const int n = search.dimension();
  for (int round = 0; round < kPolishRounds && !search.stopped(); ++round) {
    const DesignCriteria& last = local.last_criteria;
    if (last.feasible() || !last.computable || !(last.worst_violation < kPolishBelow)) break;
    if (!(last.objective < search.start_best())) break;
    const long left = share - (search.evaluations() - before);
    if (left < 2 + 2L * n) break;
    const double target = std::max(1e-5, 4.0 * last.worst_violation);
    const Search::LocalResult again = search.local_search(local.last, left, s, target);
    local.returned = again.returned;
    local.last = again.last;
    local.last_criteria = again.last_criteria;
    local.nlopt_result = again.nlopt_result;
    local.budget_hit = local.budget_hit || again.budget_hit;
    back = search.revisit(local.returned);
  }
}

// Multi-start: the start geometry, then seeded random points in the bounds, each with its share
// of the evaluation budget.
void run_starts(Run& run) {
  Search& search = run.search;
  const SearchOptions& options = run.request.search;
  const Eigen::VectorXd start_values = run.request.space.start_values();
  // The start geometry's point first: whether it is feasible decides whether a share is held back.
  search.revisit(search.values(search.normalized(start_values).data()));
  for (int s = 0; s < options.starts && !search.stopped(); ++s) {
    const long remaining = options.max_evaluations - search.evaluations();
    if (remaining <= 0) {
      run.stops.budget_exhausted = true;
      break;
    }
    // While nothing feasible has been found, one share is held back for the feasibility search.
    const long share = remaining / (options.starts - s + (search.best_feasible() ? 0 : 1));
    const long before = search.evaluations();
    search.begin_start(s);
    const Eigen::VectorXd initial = s > 0 ? random_start(run, s) : start_values;
    const long spent = search.evaluations() - before;
    Search::LocalResult local = search.local_search(initial, std::max(0L, share - spent), s);
    DesignCriteria back = search.revisit(local.returned);
    polish(run, local, back, share, before, s);
    finish_start(run, s == 0 ? "start_geometry" : "random", initial, local, before, back);
  }
}

// No feasible point: minimize the largest violation from the least infeasible candidate. If that
// reaches feasibility, one more local search starts there; else its end point is the least
// infeasible design.
void run_feasibility_search(Run& run) {
  Search& search = run.search;
  const int n = search.dimension();
  for (int phase = 0; phase < 2 && (phase == 0) != search.best_feasible().has_value() && !search.stopped(); ++phase) {
    const std::optional<Candidate>& from = phase == 0 ? search.least_infeasible() : search.best_feasible();
    const long remaining = run.request.search.max_evaluations - search.evaluations();
    if (!from || remaining < 2 + 2L * n) break;
    const Eigen::VectorXd initial = from->values;
    const long before = search.evaluations();
    const int index = static_cast<int>(run.result.starts.size());
    search.begin_start(index);
    search.set_feasibility(phase == 0);
    const Search::LocalResult local = search.local_search(initial, remaining, index);
    search.set_feasibility(false);
    const DesignCriteria back = search.revisit(local.returned);
    finish_start(run, phase == 0 ? "feasibility_search" : "after_feasibility_search", initial, local, before, back);
  }
}

// The optimum's report and message, or the message naming what the least infeasible design violates.
void report_outcome(Run& run, double start_objective) {
  OptimizationResult& result = run.result;
  Search& search = run.search;
  result.status = optimization_status(run.stops, search.best_feasible().has_value());
  if (search.best_feasible()) {
    result.optimum = report(run.request, search.best_feasible()->values, run.request.constraints, run.threads);
    result.worst_violation = result.optimum->criteria.worst_violation;
    result.worst_constraint = "";  // none violated
    char buf[200];
    std::snprintf(buf, sizeof buf, "best feasible design: objective %.4g mm (start %.4g mm) after %ld search evaluations",
                  result.optimum->criteria.objective, start_objective, result.evaluations);
    result.message = buf;
    return;
  }
  const std::optional<Candidate>& li = search.least_infeasible();
  const std::string detail = li ? violated_constraints_text(li->criteria, &result.worst_constraint) : "";
  result.worst_violation = li ? li->criteria.worst_violation : kInf;
  const long searched = std::count_if(result.starts.begin(), result.starts.end(),
                                      [](const StartSummary& st) { return st.origin.rfind("feasibility", 0) != 0; });
  result.message = "no feasible design found in " + std::to_string(result.evaluations) + " evaluations from " +
                   std::to_string(searched) + " starts" +
                   (static_cast<size_t>(searched) < result.starts.size() ? " and a feasibility search" : "");
  if (!detail.empty()) result.message += "; the least infeasible candidate violates " + detail;
  else if (li && !li->criteria.computable) result.message += "; no candidate could reach the whole workspace";
}

// The objective's scale of the epigraph form (detail/epigraph.hpp): the start's objective.
double objective_scale(double start_objective) {
  return std::isfinite(start_objective) && start_objective > 0.0 ? start_objective : 1.0;
}

Clock::time_point deadline_after(Clock::time_point t0, double seconds) {
  return t0 + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(seconds));
}

// A sweep point's fields from its design's report under the point's constraints.
void fill_point(ParetoPoint& point, const DesignReport& r) {
  point.feasible = r.criteria.feasible();
  point.objective_mm = r.criteria.objective;
  point.monte_carlo_max_horizontal_mm = r.monte_carlo_max_horizontal_mm;
  point.base_radius_mm = 0.0;
  for (const Leg& leg : r.geometry.legs) {
    point.base_radius_mm = std::max(point.base_radius_mm, leg.base_anchor_B_mm.head<2>().norm());
  }
  point.active_constraints = active_constraints(r.criteria);
  point.geometry = r.geometry;
  point.values = r.values;
}

DesignConstraints point_constraints(const OptimizationRequest& request, double radius_mm) {
  DesignConstraints c = request.constraints;
  c[ConstraintKind::footprint] = {true, radius_mm};
  return c;
}

}  // namespace

const char* to_string(SearchMethod m) { return enum_name(m); }

const char* to_string(OptimizationStatus s) { return enum_name(s); }

const char* to_string(StopReason r) { return enum_name(r); }

OptimizationRequest default_optimization_request(const Geometry& start) {
  OptimizationRequest r;
  r.space = default_design_space(start, Parameterization::symmetric);
  r.tolerances = paper_tolerances(StudySource::combined);
  WorkspaceGrid grid = paper_grid(0.0);
  r.workspace_offsets = workspace_from_grid(grid);
  r.constraints = default_design_constraints(r.space, r.workspace_offsets, r.tolerances);
  const double footprint_mm = r.constraints[ConstraintKind::footprint].limit;
  r.pareto_footprint_radii_mm = {footprint_mm, 1.25 * footprint_mm, 1.5 * footprint_mm, 2.0 * footprint_mm};
  return r;
}

void validate_optimization_request(const OptimizationRequest& r) {
  validate_design_space(r.space);
  validate_design_constraints(r.constraints);
  validate_tolerances(r.tolerances);
  if (r.workspace_offsets.poses.empty()) throw InvalidInput("/workspace", "no poses", "the workspace is empty");
  constexpr long kMaxOptimizationPoses = 10000;
  if (static_cast<long>(r.workspace_offsets.poses.size()) > kMaxOptimizationPoses) {
    throw InvalidInput("/workspace", std::to_string(r.workspace_offsets.poses.size()) + " poses",
                       "an optimization's workspace may hold at most 10000 poses");
  }
  const ObjectiveOptions& o = r.objective;
  const std::pair<const char*, double> weights[] = {{"/objective/horizontal_weight", o.horizontal_weight},
                                                    {"/objective/vertical_weight", o.vertical_weight},
                                                    {"/objective/yaw_weight_mm_per_deg", o.yaw_weight_mm_per_deg}};
  for (const auto& [pointer, w] : weights) {
    if (!std::isfinite(w) || w < 0.0) throw InvalidInput(pointer, value_text(w), "weight must be a finite number >= 0");
  }
  if (!(o.horizontal_weight + o.vertical_weight + o.yaw_weight_mm_per_deg > 0.0)) {
    throw InvalidInput("/objective", "all weights zero", "at least one objective weight must be positive");
  }
  require_integer_in(o.monte_carlo_samples_per_pose, 1, 1000, "/objective/samples_per_pose");
  constexpr double kMaxSamplesPerEvaluation = 100000;  // FK solves: about 0.1 s per candidate
  if (o.kind == ObjectiveKind::monte_carlo &&
      static_cast<double>(o.monte_carlo_samples_per_pose) * r.workspace_offsets.poses.size() > kMaxSamplesPerEvaluation) {
    throw InvalidInput("/objective/samples_per_pose", std::to_string(o.monte_carlo_samples_per_pose),
                       "poses x samples per pose may be at most 100000 for the Monte Carlo objective (" +
                           std::to_string(r.workspace_offsets.poses.size()) + " poses)");
  }
  const SearchOptions& s = r.search;
  require_integer_in(s.starts, 1, 1000, "/search/starts");
  require_integer_in(s.max_evaluations, 1, 100000000, "/search/max_evaluations");
  if (!(s.time_limit_s > 0.0) || !(s.time_limit_s <= 86400.0)) {
    throw InvalidInput("/search/time_limit_s", value_text(s.time_limit_s), "time limit must be in (0, 86400] s");
  }
  if (!(s.relative_tolerance > 0.0) || !(s.relative_tolerance < 1.0)) {
    throw InvalidInput("/search/relative_tolerance", value_text(s.relative_tolerance),
                       "relative tolerance must be in (0, 1)");
  }
  validate_threads(s.threads, "/search/threads");
  require_integer_in(r.study_samples_per_pose, 1, 100000, "/study/samples_per_pose");
  if (static_cast<double>(r.study_samples_per_pose) * r.workspace_offsets.poses.size() > 2e6) {
    throw InvalidInput("/study/samples_per_pose", std::to_string(r.study_samples_per_pose),
                       "poses x samples per pose may be at most 2000000 for the result's studies (" +
                           std::to_string(r.workspace_offsets.poses.size()) + " poses)");
  }
  if (r.pareto_footprint_radii_mm.size() > 20) {
    throw InvalidInput("/pareto/footprint_radii_mm", std::to_string(r.pareto_footprint_radii_mm.size()) + " radii",
                       "at most 20 footprint radii");
  }
  for (size_t k = 0; k < r.pareto_footprint_radii_mm.size(); ++k) {
    const double v = r.pareto_footprint_radii_mm[k];
    if (!std::isfinite(v) || !(v > 0.0)) {
      throw InvalidInput("/pareto/footprint_radii_mm/" + std::to_string(k), value_text(v),
                         "footprint radius must be a positive finite number");
    }
  }
  require_integer_in(r.pareto_max_evaluations_per_point, 1, 100000000, "/pareto/max_evaluations_per_point");
}

OptimizationResult optimize_geometry_without_sweep(const OptimizationRequest& request,
                                                   const OptimizationProgress& progress) {
  validate_optimization_request(request);
  nlopt::srand(request.search.seed);
  const Clock::time_point t0 = Clock::now();
  const int threads = detail::thread_count(request.search.threads);

  OptimizationResult result;
  Search search(request, request.constraints, progress, deadline_after(t0, request.search.time_limit_s), threads);
  result.start = report(request, request.space.start_values(), request.constraints, threads, &request.space.start);
  const double start_objective = result.start.criteria.objective;
  search.set_objective_scale(objective_scale(start_objective));

  Run run{request, search, result, threads, {}};
  run_starts(run);
  run_feasibility_search(run);
  result.evaluations = search.evaluations();
  run.stops.cancelled_in_search = search.cancelled();
  run.stops.timed_out_in_search = search.timed_out();
  report_outcome(run, start_objective);
  result.stop_reason = stop_reason(run.stops);  // the one place it is decided
  result.history = std::move(search.history());
  result.wall_s = std::chrono::duration<double>(Clock::now() - t0).count();
  return result;
}

std::vector<double> pareto_radii(const OptimizationRequest& request) {
  std::vector<double> radii = request.pareto_footprint_radii_mm;
  std::sort(radii.begin(), radii.end());
  return radii;
}

bool pareto_sweep_follows(const OptimizationRequest& request, bool has_optimum, StopReason main_stop) {
  return has_optimum && !request.pareto_footprint_radii_mm.empty() && main_stop != StopReason::cancelled &&
         main_stop != StopReason::time_limit;
}

ParetoPoint pareto_point(const OptimizationRequest& request, const Eigen::VectorXd& optimum_values, int index,
                         double time_limit_s, const OptimizationProgress& progress) {
  validate_optimization_request(request);
  const std::vector<double> radii = pareto_radii(request);
  if (index < 0 || static_cast<size_t>(index) >= radii.size()) {
    throw InvalidInput("/pareto/footprint_radii_mm", std::to_string(index),
                       "no sweep point " + std::to_string(index) + " among " + std::to_string(radii.size()) + " radii");
  }
  if (optimum_values.size() != static_cast<Eigen::Index>(request.space.variables.size())) {
    throw InvalidInput("/pareto", std::to_string(optimum_values.size()) + " values",
                       "the optimum must give every one of the " + std::to_string(request.space.variables.size()) +
                           " design variables");
  }
  // Its own stream: the point's result does not depend on what ran before it in this thread.
  nlopt::srand(mix64(mix64(request.search.seed ^ 0x70617265746f5377ULL) + static_cast<std::uint64_t>(index)));
  const Clock::time_point t0 = Clock::now();
  const int threads = detail::thread_count(request.search.threads);
  const double radius = radii[index];
  const DesignConstraints c = point_constraints(request, radius);
  ParetoPoint point;
  point.footprint_radius_mm = radius;
  std::optional<Eigen::VectorXd> best;
  const ConstraintSetting main_footprint = request.constraints[ConstraintKind::footprint];
  if (main_footprint.enabled && std::abs(main_footprint.limit - radius) <= 1e-9 * radius) {
    best = optimum_values;
  } else {
    // Continuation: the limit moves from the main one to the radius in steps of at most
    // kParetoContinuationStep of the main limit, each a local search from the previous step's best
    // feasible design with its share of the point's budget (unused shares carry over).
    const Clock::time_point deadline = deadline_after(t0, std::max(1e-3, time_limit_s));
    const Geometry& start = request.space.start;
    const double scale = objective_scale(evaluate_design(start, workspace_about_home(start, request.workspace_offsets),
                                                         request.tolerances, request.objective, request.constraints)
                                             .objective);
    const double main_mm = main_footprint.limit;
    const int steps = std::max(1, static_cast<int>(std::ceil(std::abs(radius - main_mm) /
                                                             (kParetoContinuationStep * main_mm) - 1e-9)));
    Eigen::VectorXd from = optimum_values;
    for (int step = 1; step <= steps; ++step) {
      const double step_mm = step == steps ? radius : main_mm + (radius - main_mm) * step / steps;
      const OptimizationProgress step_progress = [&, before = point.evaluations](long e, double best_mm, bool feasible) {
        return !progress || progress(before + e, best_mm, feasible);
      };
      Search search(request, point_constraints(request, step_mm), step_progress, deadline, threads);
      search.set_objective_scale(scale);
      search.record_history(false);
      const long share = (request.pareto_max_evaluations_per_point - point.evaluations) / (steps - step + 1);
      search.local_search(from, share, -1);
      point.evaluations += search.evaluations();
      best.reset();
      if (search.best_feasible()) {
        best = search.best_feasible()->values;
        from = *best;
      }
      if (search.cancelled()) point.search_stop = StopReason::cancelled;
      else if (search.timed_out()) point.search_stop = StopReason::time_limit;
      if (point.search_stop != StopReason::completed) break;
    }
  }
  if (best) fill_point(point, report(request, *best, c, threads));
  return point;
}

ParetoSweep join_pareto_points(const OptimizationRequest& request, std::vector<ParetoPoint> points) {
  const int threads = detail::thread_count(request.search.threads);
  ParetoSweep sweep;
  // The best feasible design so far (ascending radius): a larger footprint admits it.
  std::optional<size_t> best;
  for (size_t k = 0; k < points.size(); ++k) {
    ParetoPoint& p = points[k];
    sweep.evaluations += p.evaluations;
    sweep.cancelled = sweep.cancelled || p.search_stop == StopReason::cancelled;
    sweep.timed_out = sweep.timed_out || p.search_stop == StopReason::time_limit;
    if (best && (!p.feasible || points[*best].objective_mm < p.objective_mm)) {
      const ParetoPoint& from = points[*best];
      const DesignReport r = report(request, from.values, point_constraints(request, p.footprint_radius_mm), threads);
      if (r.criteria.feasible() && (!p.feasible || r.criteria.objective < p.objective_mm)) {
        fill_point(p, r);
        p.design_from_footprint_radius_mm =
            from.design_from_footprint_radius_mm ? from.design_from_footprint_radius_mm : from.footprint_radius_mm;
      }
    }
    if (p.feasible && (!best || p.objective_mm < points[*best].objective_mm)) best = k;
  }
  sweep.points = std::move(points);
  return sweep;
}

StopReason stop_reason_after_sweep(StopReason main_stop, const ParetoSweep& sweep) {
  if (sweep.cancelled) return StopReason::cancelled;
  if (main_stop != StopReason::completed) return main_stop;
  if (sweep.timed_out) return StopReason::time_limit;
  return StopReason::completed;
}

OptimizationResult optimize_geometry(const OptimizationRequest& request, const OptimizationProgress& progress) {
  const Clock::time_point t0 = Clock::now();
  OptimizationResult result = optimize_geometry_without_sweep(request, progress);
  if (!pareto_sweep_follows(request, result.optimum.has_value(), result.stop_reason)) return result;
  std::vector<ParetoPoint> points;
  const size_t radii = request.pareto_footprint_radii_mm.size();
  long before = result.evaluations;  // progress counts on from the main search
  const OptimizationProgress point_progress = [&](long evaluations, double best_mm, bool feasible) {
    return !progress || progress(before + evaluations, best_mm, feasible);
  };
  for (size_t k = 0; k < radii; ++k) {
    const double left_s = request.search.time_limit_s - std::chrono::duration<double>(Clock::now() - t0).count();
    points.push_back(pareto_point(request, result.optimum->values, static_cast<int>(k), left_s, point_progress));
    before += points.back().evaluations;
    if (points.back().search_stop != StopReason::completed) break;
  }
  ParetoSweep sweep = join_pareto_points(request, std::move(points));
  result.pareto = std::move(sweep.points);
  result.evaluations += sweep.evaluations;
  result.stop_reason = stop_reason_after_sweep(result.stop_reason, sweep);
  result.wall_s = std::chrono::duration<double>(Clock::now() - t0).count();
  return result;
}

}  // namespace hexaglide
