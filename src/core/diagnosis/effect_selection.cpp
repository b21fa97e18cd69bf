#include "hexaglide/diagnosis/effect_selection.hpp"

#include <Eigen/Cholesky>
#include <Eigen/QR>
#include <cmath>
#include <algorithm>
#include <cstdio>
#include <limits>
#include <unordered_map>

#include "hexaglide/diagnosis/site_readings.hpp"
#include "hexaglide/number_text.hpp"

namespace hexaglide {
namespace {

struct Screening {
  const PhysicsEffect* effect = nullptr;
  std::shared_ptr<const PhysicsEffect> owned;  // set when the effect was made at a fitted constant
  const PhysicsEffect* family = nullptr;       // the candidate it was made from
  std::vector<int> legs;
  double bic_change = std::numeric_limits<double>::infinity();
};

// The residual and Jacobian of a fit with its rows split into position (mm) and rotation (rad)
// groups, and the orthonormal basis of the Jacobian's range.
struct Linearization {
  Eigen::MatrixXd Q;
  Eigen::VectorXd r;  // weighted residual with its component in range(J) removed
  std::vector<bool> rotation_row;
  double w_rot = 1.0;
};

Linearization linearize(const CalibrationProblem& problem, const CalibrationFit& fit) {
  Linearization l;
  const Eigen::Index n = fit.weighted_jacobian.rows();
  const Eigen::HouseholderQR<Eigen::MatrixXd> qr(fit.weighted_jacobian);
  l.Q = qr.householderQ() * Eigen::MatrixXd::Identity(n, fit.weighted_jacobian.cols());
  l.r = fit.weighted_residual - l.Q * (l.Q.transpose() * fit.weighted_residual);
  l.rotation_row.resize(n);
  for (Eigen::Index row = 0; row < n; ++row) l.rotation_row[row] = fit.rows[row].second >= 3;
  l.w_rot = problem.options.rotation_weight_mm_per_rad;
  return l;
}

// The best set of legs for one effect by the linearised BIC change. With C the effect's columns
// for all six legs projected off range(J), the fit of a leg set S is β = (C_SᵀC_S)⁻¹C_Sᵀr and
// each group's new residual sum follows from the groups' Gram matrices.
Screening screen_effect(const CalibrationProblem& problem, const CalibrationFit& fit, const Linearization& l,
                        const PhysicsEffect* effect, double min_bic_decrease) {
  const Eigen::Index n = l.r.size();
  const int k = effect->parameters_per_leg();
  const int m = k * kLegCount;
  std::unordered_map<int, int> index_of_stop;
  for (size_t j = 0; j < fit.stops.size(); ++j) index_of_stop[fit.stops[j]] = static_cast<int>(j);
  const bool per_leg = effect->site() == ModelSite::leg;
  const int m_used = per_leg ? m : k;
  Eigen::MatrixXd C(n, m_used);
  int last_stop = -1;
  std::vector<Eigen::Matrix<double, 6, Eigen::Dynamic>> columns(per_leg ? kLegCount : 1);
  for (Eigen::Index row = 0; row < n; ++row) {
    const auto [stop, c] = fit.rows[row];
    const double w = c < 3 ? 1.0 : l.w_rot;
    if (stop != last_stop) {
      const ParameterJacobian& J = fit.J_x_params[index_of_stop[stop]];
      for (size_t leg = 0; leg < columns.size(); ++leg) {
        columns[leg] = term_pose_columns({effect, per_leg ? static_cast<int>(leg) : -1}, *problem.signals, stop, J);
      }
      last_stop = stop;
    }
    for (size_t leg = 0; leg < columns.size(); ++leg) {
      for (int q = 0; q < k; ++q) C(row, static_cast<int>(leg) * k + q) = w * columns[leg](c, q);
    }
  }
  C -= l.Q * (l.Q.transpose() * C);
  const int mm = m_used;
  Eigen::MatrixXd G_p = Eigen::MatrixXd::Zero(mm, mm), G_r = Eigen::MatrixXd::Zero(mm, mm);
  Eigen::VectorXd b_p = Eigen::VectorXd::Zero(mm), b_r = Eigen::VectorXd::Zero(mm);
  double rss_p = 0.0, rss_r = 0.0;
  const double inv_w2 = 1.0 / (l.w_rot * l.w_rot);
  for (Eigen::Index row = 0; row < n; ++row) {
    const auto c_row = C.row(row);
    if (l.rotation_row[row]) {
      G_r.noalias() += inv_w2 * c_row.transpose() * c_row;
      b_r += inv_w2 * l.r[row] * c_row.transpose();
      rss_r += inv_w2 * l.r[row] * l.r[row];
    } else {
      G_p.noalias() += c_row.transpose() * c_row;
      b_p += l.r[row] * c_row.transpose();
      rss_p += l.r[row] * l.r[row];
    }
  }
  const Eigen::MatrixXd G = G_p + G_r / inv_w2;  // weighted Gram matrix
  const Eigen::VectorXd g = b_p + b_r / inv_w2;
  const double bic_now =
      information_criterion(rss_p, fit.position_residuals, rss_r, fit.rotation_residuals, fit.parameter_count);
  const int legs_screened = per_leg ? kLegCount : 1;
  std::vector<double> change_of(1 << legs_screened, std::numeric_limits<double>::infinity());
  change_of[0] = 0.0;
  for (int mask = 1; mask < (1 << legs_screened); ++mask) {
    std::vector<int> columns;
    for (int leg = 0; leg < legs_screened; ++leg) {
      if (!(mask & (1 << leg))) continue;
      for (int q = 0; q < k; ++q) columns.push_back(leg * k + q);
    }
    const int s = static_cast<int>(columns.size());
    Eigen::MatrixXd G_s(s, s), Gp_s(s, s), Gr_s(s, s);
    Eigen::VectorXd g_s(s), bp_s(s), br_s(s);
    for (int i = 0; i < s; ++i) {
      g_s[i] = g[columns[i]];
      bp_s[i] = b_p[columns[i]];
      br_s[i] = b_r[columns[i]];
      for (int j = 0; j < s; ++j) {
        G_s(i, j) = G(columns[i], columns[j]);
        Gp_s(i, j) = G_p(columns[i], columns[j]);
        Gr_s(i, j) = G_r(columns[i], columns[j]);
      }
    }
    if (!(G_s.trace() > 0.0)) continue;
    const Eigen::VectorXd beta = G_s.ldlt().solve(g_s);
    const double new_p = std::max(0.0, rss_p - 2.0 * beta.dot(bp_s) + beta.dot(Gp_s * beta));
    const double new_r = std::max(0.0, rss_r - 2.0 * beta.dot(br_s) + beta.dot(Gr_s * beta));
    change_of[mask] = information_criterion(new_p, fit.position_residuals, new_r, fit.rotation_residuals,
                                            fit.parameter_count + s) -
                      bic_now;
  }
  // The best set in which every leg earns its place: leaving any one out would raise the BIC by
  // at least min_bic_decrease (otherwise a spurious leg rides along with a real one).
  Screening best{effect, nullptr, effect, {}};
  if (!per_leg) {
    best.bic_change = change_of[1];
    return best;
  }
  int best_mask = 0;
  for (int mask = 1; mask < (1 << kLegCount); ++mask) {
    bool every_leg_needed = true;
    for (int leg = 0; leg < kLegCount && every_leg_needed; ++leg) {
      if (mask & (1 << leg)) every_leg_needed = change_of[mask] - change_of[mask & ~(1 << leg)] <= -min_bic_decrease;
    }
    if (every_leg_needed && change_of[mask] < best.bic_change) {
      best.bic_change = change_of[mask];
      best_mask = mask;
    }
  }
  if (best_mask == 0) {  // nothing qualifies: report the best single leg
    for (int leg = 0; leg < kLegCount; ++leg) {
      if (change_of[1 << leg] < best.bic_change) {
        best.bic_change = change_of[1 << leg];
        best_mask = 1 << leg;
      }
    }
  }
  for (int leg = 0; leg < kLegCount; ++leg) {
    if (best_mask & (1 << leg)) best.legs.push_back(leg);
  }
  return best;
}

// An effect with a nonlinear constant: the grid of PhysicsEffect::constant_grid screened, the best
// value refined by golden section on the screening BIC (±half the distance to its grid neighbours;
// ±0.5 % for a linear-scale constant), and its 1σ from the curvature there (a BIC change of 1
// corresponds to Δχ² = 1, so σ² = 2 / BIC'').
Screening screen_first_constant(const CalibrationProblem& problem, const CalibrationFit& fit, const Linearization& l,
                                const PhysicsEffect* family, double min_bic_decrease) {
  const std::vector<double> grid = family->constant_grid(*problem.signals);
  if (grid.empty()) return screen_effect(problem, fit, l, family, min_bic_decrease);
  auto at = [&](double v) {
    std::shared_ptr<const PhysicsEffect> e = family->with_constant(v, 0.0);
    Screening s = screen_effect(problem, fit, l, e.get(), min_bic_decrease);
    s.owned = e;
    s.family = family;
    return s;
  };
  std::vector<double> sorted = grid;
  std::sort(sorted.begin(), sorted.end());
  // A value other than the nominal one is one more fitted parameter: ln(n) more in the BIC.
  const double nominal = family->nominal_constant(*problem.signals);
  const double penalty = std::log(std::max<double>(2.0, static_cast<double>(l.r.size())));
  auto is_nominal = [&](double v) { return std::isfinite(nominal) && std::abs(v - nominal) <= 1e-9 * std::max(1.0, std::abs(nominal)); };
  Screening best;
  size_t best_index = 0;
  std::vector<double> profile(sorted.size());
  for (size_t i = 0; i < sorted.size(); ++i) {
    Screening s = is_nominal(sorted[i]) ? screen_effect(problem, fit, l, family, min_bic_decrease) : at(sorted[i]);
    if (!is_nominal(sorted[i])) s.bic_change += penalty;
    profile[i] = s.bic_change;
    if (s.bic_change < best.bic_change) {
      best = std::move(s);
      best_index = i;
    }
  }
  if (!best.effect) return best;
  const double v0 = sorted[best_index];
  if (family->constant_discrete()) {
    // A discrete constant (a break stop): not refined; its 1σ the half-width of the contiguous
    // grid values whose BIC is within 1 of the best (Δχ² = 1), at least half a grid step.
    double step = std::numeric_limits<double>::infinity();
    if (best_index > 0) step = std::min(step, v0 - sorted[best_index - 1]);
    if (best_index + 1 < sorted.size()) step = std::min(step, sorted[best_index + 1] - v0);
    double width = std::isfinite(step) ? 0.5 * step : 0.0;
    for (size_t i = best_index; i-- > 0 && profile[i] - profile[best_index] <= 1.0;) width = std::max(width, v0 - sorted[i]);
    for (size_t i = best_index + 1; i < sorted.size() && profile[i] - profile[best_index] <= 1.0; ++i) {
      width = std::max(width, sorted[i] - v0);
    }
    best.owned = family->with_constant(v0, width);
    best.effect = best.owned.get();
    best.family = family;
    return best;
  }
  if (is_nominal(v0) || !(v0 > 0.0)) return best;  // the nominal form (or the linear one) is not refined
  const bool log_scale = family->constant_log_scale();
  double lo, hi;
  if (log_scale) {
    const double below = best_index > 0 && sorted[best_index - 1] > 0.0 ? sorted[best_index - 1] : v0 / 2.0;
    const double above = best_index + 1 < sorted.size() ? sorted[best_index + 1] : v0 * 2.0;
    lo = std::log(v0) - 0.5 * (std::log(v0) - std::log(below));
    hi = std::log(v0) + 0.5 * (std::log(above) - std::log(v0));
  } else {
    lo = v0 * 0.995;
    hi = v0 * 1.005;
  }
  auto value_of = [&](double x) { return log_scale ? std::exp(x) : x; };
  auto bic = [&](double x) { return at(value_of(x)).bic_change; };
  const double g = 0.6180339887498949;
  double a = lo, b = hi, c = b - g * (b - a), d = a + g * (b - a), fc = bic(c), fd = bic(d);
  for (int it = 0; it < 14; ++it) {
    if (fc < fd) {
      b = d;
      d = c;
      fd = fc;
      c = b - g * (b - a);
      fc = bic(c);
    } else {
      a = c;
      c = d;
      fc = fd;
      d = a + g * (b - a);
      fd = bic(d);
    }
  }
  const double x = 0.5 * (a + b);
  const double v = value_of(x);
  Screening refined = at(v);
  refined.bic_change += penalty;
  if (!(refined.bic_change < best.bic_change)) refined = best;
  const double v_best = refined.owned ? refined.owned->constant() : v0;
  // Curvature in the constant's own units.
  const double h = std::max(1e-9, 1e-3 * v_best);
  const double f0 = refined.bic_change - penalty, fp = at(v_best + h).bic_change, fm = at(v_best - h).bic_change;
  const double curvature = (fp - 2.0 * f0 + fm) / (h * h);
  const double sigma = curvature > 0.0 ? std::sqrt(2.0 / curvature) : std::numeric_limits<double>::quiet_NaN();
  refined.owned = family->with_constant(v_best, sigma);
  refined.effect = refined.owned.get();
  refined.family = family;
  return refined;
}

// A form with a second constant (PhysicsEffect::second_constant_grid): the first scanned at the
// second's value, the second then scanned on its grid at the best first (its 1σ from the profile
// as for a discrete constant: the half-width of the contiguous grid values within 1 of the best
// BIC, at least half a grid step), and the first scanned again at the best second.
Screening screen_family(const CalibrationProblem& problem, const CalibrationFit& fit, const Linearization& l,
                        const PhysicsEffect* family, double min_bic_decrease) {
  std::vector<double> widths = family->second_constant_grid(*problem.signals);
  Screening first = screen_first_constant(problem, fit, l, family, min_bic_decrease);
  if (widths.empty() || !first.effect) return first;
  // The second constant is one more fitted parameter: ln(n) more in the BIC, as for the first.
  first.bic_change += std::log(std::max<double>(2.0, static_cast<double>(l.r.size())));
  std::sort(widths.begin(), widths.end());
  std::vector<double> profile(widths.size(), std::numeric_limits<double>::infinity());
  size_t best_index = 0;
  for (size_t i = 0; i < widths.size(); ++i) {
    const std::shared_ptr<const PhysicsEffect> e = first.effect->with_second_constant(widths[i], 0.0);
    if (!e) return first;
    profile[i] = screen_effect(problem, fit, l, e.get(), min_bic_decrease).bic_change;
    if (profile[i] < profile[best_index]) best_index = i;
  }
  const double w0 = widths[best_index];
  double step = std::numeric_limits<double>::infinity();
  if (best_index > 0) step = std::min(step, w0 - widths[best_index - 1]);
  if (best_index + 1 < widths.size()) step = std::min(step, widths[best_index + 1] - w0);
  double width = std::isfinite(step) ? 0.5 * step : 0.0;
  for (size_t i = best_index; i-- > 0 && profile[i] - profile[best_index] <= 1.0;) width = std::max(width, w0 - widths[i]);
  for (size_t i = best_index + 1; i < widths.size() && profile[i] - profile[best_index] <= 1.0; ++i) {
    width = std::max(width, widths[i] - w0);
  }
  const std::shared_ptr<const PhysicsEffect> at_width = family->with_second_constant(w0, width);
  if (!at_width) return first;
  Screening again = screen_first_constant(problem, fit, l, at_width.get(), min_bic_decrease);
  if (again.effect) again.bic_change += std::log(std::max<double>(2.0, static_cast<double>(l.r.size())));
  if (!again.effect || !(again.bic_change <= first.bic_change)) return first;
  again.family = family;
  if (!again.owned) {
    again.owned = at_width;
    again.effect = at_width.get();
  }
  return again;
}

}  // namespace

std::vector<const PhysicsEffect*> distinct_effects(const std::vector<EffectTerm>& terms) {
  std::vector<const PhysicsEffect*> effects;
  for (const EffectTerm& t : terms) {
    if (std::find(effects.begin(), effects.end(), t.effect) == effects.end()) effects.push_back(t.effect);
  }
  return effects;
}

std::string candidate_text(const PhysicsEffect* effect, const std::vector<int>& legs) {
  std::string text = effect->name();
  if (!effect->constant_name().empty() && effect->constant() > 0.0) {
    text += " (" + quantity_text(effect->constant_name(), effect->constant()) + ")";
  }
  if (effect->site() != ModelSite::leg) {
    const std::vector<int> acting = effect->acting_legs();
    for (size_t k = 0; k < acting.size(); ++k) text += (k ? "," : " of leg ") + std::to_string(acting[k] + 1);
    return text + " [" + to_string(effect->site()) + "]";
  }
  text += std::string(" on leg") + (legs.size() > 1 ? "s " : " ");
  for (size_t k = 0; k < legs.size(); ++k) text += (k ? "," : "") + std::to_string(legs[k] + 1);
  return text;
}

namespace {

// The per-stop error a held-out stop is judged by: position and rotation together when the
// evaluation has them, else the position alone.
const std::vector<double>& judged_errors(const ModelEvaluation& e) {
  return e.weighted_squared_error_mm2.size() == e.position_squared_error_mm2.size() && !e.weighted_squared_error_mm2.empty()
             ? e.weighted_squared_error_mm2
             : e.position_squared_error_mm2;
}

double judged_rms(const ModelEvaluation& e) { return e.weighted_rms_mm > 0.0 ? e.weighted_rms_mm : e.position_rms_mm; }

}  // namespace

double heldout_paired_z(const std::vector<double>& b, const std::vector<double>& a) {
  const size_t m = std::min(b.size(), a.size());
  if (m < 2) return 0.0;
  double mean = 0.0;
  for (size_t j = 0; j < m; ++j) mean += b[j] - a[j];
  mean /= m;
  double var = 0.0;
  for (size_t j = 0; j < m; ++j) {
    const double d = b[j] - a[j] - mean;
    var += d * d;
  }
  var /= (m - 1);
  if (!(var > 0.0)) return mean > 0.0 ? std::numeric_limits<double>::infinity() : 0.0;
  return mean / std::sqrt(var / m);
}

double heldout_improvement_z(const ModelEvaluation& before, const ModelEvaluation& after) {
  return heldout_paired_z(judged_errors(before), judged_errors(after));
}

namespace {

// `with` earns its place against `without`: significantly better on the paired held-out errors
// (rival_min_heldout_z) and by min_heldout_improvement of the RMS.
bool earns_its_place(const ModelEvaluation& without, const ModelEvaluation& with, const SelectionOptions& options) {
  return heldout_improvement_z(without, with) >= options.rival_min_heldout_z &&
         1.0 - judged_rms(with) / std::max(1e-300, judged_rms(without)) >= options.min_heldout_improvement;
}

}  // namespace

int signal_told(const ModelEvaluation& library, double library_training_bic, const ModelEvaluation& other,
                double other_training_bic, const SelectionOptions& options) {
  // The site decision's rule between two readings of equal counts: a tie unless one is better by
  // rival_min_heldout_z on the paired errors and by more than kSignalTieRelative of the RMS.
  constexpr double kSignalTieRelative = 0.005;
  const SiteDecision d = decide_site({{judged_errors(library), 1, ModelSite::leg, 0.0}, {judged_errors(other), 1, ModelSite::leg, 0.0}},
                                     options.rival_min_heldout_z, kSignalTieRelative);
  if (d.tie || d.winner < 0) return 0;
  // The training stops must not say the opposite: a winner whose training criterion is higher by
  // min_bic_decrease is a conflict of the evidence, a tie.
  const double winner_bic = d.winner == 1 ? other_training_bic : library_training_bic;
  const double loser_bic = d.winner == 1 ? library_training_bic : other_training_bic;
  if (winner_bic > loser_bic + options.min_bic_decrease) return 0;
  return d.winner == 1 ? 1 : -1;
}

namespace {

double rms_of(const std::vector<double>& squared_error) {
  if (squared_error.empty()) return std::numeric_limits<double>::infinity();
  double sum = 0.0;
  for (double e : squared_error) sum += e;
  return std::sqrt(sum / static_cast<double>(squared_error.size()));
}

}  // namespace

SiteDecision decide_site(const std::vector<ReadingScore>& readings, double min_z, double min_relative) {
  SiteDecision d;
  if (readings.empty()) return d;
  std::vector<double> rms(readings.size());
  int best = 0;
  for (size_t i = 0; i < readings.size(); ++i) {
    rms[i] = rms_of(readings[i].heldout_squared_error);
    if (rms[i] < rms[best]) best = static_cast<int>(i);
  }
  // Tied with b: neither predicts the held-out stops significantly better than the other.
  auto tied = [&](int a, int b) {
    if (rms[a] <= (1.0 + min_relative) * rms[b] && rms[b] <= (1.0 + min_relative) * rms[a]) return true;
    const double z = heldout_paired_z(readings[a].heldout_squared_error, readings[b].heldout_squared_error);
    return std::abs(z) < min_z;
  };
  d.winner = best;
  for (int i = 0; i < static_cast<int>(readings.size()); ++i) {
    if (i == best || !tied(i, best)) continue;
    const ReadingScore& r = readings[i];
    const ReadingScore& w = readings[d.winner];
    if (r.parameters != w.parameters) {
      if (r.parameters < w.parameters) d.winner = i;
    } else if (r.training_bic != w.training_bic) {
      if (r.training_bic < w.training_bic) d.winner = i;
    } else if (rms[i] < rms[d.winner]) {
      d.winner = i;
    }
  }
  for (int i = 0; i < static_cast<int>(readings.size()); ++i) {
    if (i == d.winner) continue;
    if (d.runner_up < 0 || rms[i] < rms[d.runner_up]) d.runner_up = i;
  }
  if (d.runner_up < 0) return d;
  d.z = heldout_paired_z(readings[d.runner_up].heldout_squared_error, readings[d.winner].heldout_squared_error);
  d.tie = tied(d.winner, d.runner_up);
  d.sites_distinguishable = !(d.tie && readings[d.winner].site != readings[d.runner_up].site);
  return d;
}

namespace {

// An effect's terms appended to a model's: one per leg at the leg site, one for the whole effect
// at every other site.
void append_effect_terms(std::vector<EffectTerm>& terms, const PhysicsEffect* effect, const std::vector<int>& legs) {
  if (effect->site() == ModelSite::leg) {
    for (int leg : legs) terms.push_back({effect, leg});
  } else {
    terms.push_back({effect, -1});
  }
}

// The selection's rounds (select_effects), from the model `result` holds, over `usable`; `taken`:
// the families already in the model (never screened again). Returns the number of terms' effects
// accepted.
int selection_rounds(CalibrationProblem& problem, SelectionResult& result, const std::vector<const PhysicsEffect*>& usable,
                     std::vector<const PhysicsEffect*> taken, const std::vector<int>& training,
                     const std::vector<int>& heldout, const SelectionOptions& options, int rounds,
                     const SelectionProgress& progress) {
  int added = 0;
  for (int round = 0; round < rounds; ++round) {
    if (progress && !progress(static_cast<double>(round) / options.max_effects, "selecting effects")) {
      result.cancelled = true;
      return added;
    }
    const Linearization l = linearize(problem, result.fit);
    Screening best, best_library, best_discovered;
    std::vector<Screening> screened;
    for (const PhysicsEffect* e : usable) {
      if (std::find(taken.begin(), taken.end(), e) != taken.end()) continue;
      Screening s = screen_family(problem, result.fit, l, e, options.min_bic_decrease);
      if (!s.effect) continue;
      Screening& slot = e->library() ? best_library : best_discovered;
      if (s.bic_change < slot.bic_change) slot = s;
      screened.push_back(std::move(s));
    }
    if (best_library.effect &&
        !(best_discovered.effect && best_discovered.bic_change < best_library.bic_change - options.library_preference)) {
      best = best_library;
    } else {
      best = best_discovered;
    }
    if (!best.effect) break;
    // The order candidates are tried in: the preferred best, then the others by screening BIC.
    std::vector<const Screening*> order = {nullptr};
    for (const Screening& s : screened) {
      if (s.family == best.family) order[0] = &s;
      else order.push_back(&s);
    }
    if (!order[0]) break;
    std::sort(order.begin() + 1, order.end(), [](const Screening* a, const Screening* b) { return a->bic_change < b->bic_change; });
    bool accepted = false;
    for (int attempt = 0; attempt < std::max(1, options.candidates_per_round) && attempt < static_cast<int>(order.size());
         ++attempt) {
      const Screening& tried = *order[attempt];
      if (attempt > 0 && !(tried.bic_change <= -options.min_bic_decrease)) break;
      const Screening* runner = nullptr;
      for (const Screening& s : screened) {
        if (s.family == tried.family) continue;
        if (!runner || s.bic_change < runner->bic_change) runner = &s;
      }
      SelectionStep step;
      step.effect = tried.effect;
      step.legs = tried.legs;
      if (tried.owned) result.owned.push_back(tried.owned);
      step.runner_up_bic_change = std::numeric_limits<double>::quiet_NaN();
      if (runner) {
        step.runner_up = runner->effect;
        step.runner_up_legs = runner->legs;
        step.runner_up_bic_change = runner->bic_change;
        if (runner->owned) result.owned.push_back(runner->owned);
      }
      step.screening_bic_change = tried.bic_change;
      if (best_discovered.effect) step.discovered_rival = best_discovered.family;
      step.heldout_rms_before_mm = result.heldout.position_rms_mm;
      if (!(tried.bic_change <= -options.min_bic_decrease)) {
        step.bic_change = std::numeric_limits<double>::quiet_NaN();  // not refitted
        step.heldout_z = std::numeric_limits<double>::quiet_NaN();
        step.reason = "no candidate lowers the information criterion by " + format_number("%g", options.min_bic_decrease) +
                      " (best: " + candidate_text(tried.effect, tried.legs) + ", " +
                      format_number("%+.1f", tried.bic_change) + ")";
        step.heldout_rms_after_mm = step.heldout_rms_before_mm;
        result.steps.push_back(step);
        break;
      }
      std::vector<EffectTerm> terms = result.terms;
      append_effect_terms(terms, tried.effect, tried.legs);
      CalibrationFit fit = fit_calibration(problem, terms, training, result.fit.model);
      const ModelEvaluation evaluation = evaluate_model(problem, fit.model, heldout);
      step.bic_change = fit.information_criterion - result.fit.information_criterion;
      step.heldout_rms_after_mm = evaluation.position_rms_mm;
      step.heldout_z = heldout_improvement_z(result.heldout, evaluation);
      const double improvement = 1.0 - judged_rms(evaluation) / std::max(1e-300, judged_rms(result.heldout));
      if (!(step.bic_change <= -options.min_bic_decrease)) {
        step.reason = candidate_text(tried.effect, tried.legs) + ": the refitted information criterion falls by only " +
                      format_number("%.1f", -step.bic_change);
      } else if (!(step.heldout_z >= options.min_heldout_z)) {
        step.reason = candidate_text(tried.effect, tried.legs) +
                      ": the held-out error does not fall significantly (z = " + format_number("%.2f", step.heldout_z) + ")";
      } else if (!(improvement >= options.min_heldout_improvement)) {
        step.reason = candidate_text(tried.effect, tried.legs) + ": the held-out RMS falls by only " +
                      format_number("%.2f %%", 100.0 * improvement);
      } else {
        step.accepted = true;
        step.reason = candidate_text(tried.effect, tried.legs) + ": BIC " + format_number("%+.1f", step.bic_change) +
                      ", held-out RMS " + format_number("%.2f", 1000.0 * step.heldout_rms_before_mm) + " -> " +
                      format_number("%.2f um", 1000.0 * step.heldout_rms_after_mm) + " (z = " +
                      format_number("%.1f", step.heldout_z) + ")";
      }
      result.steps.push_back(step);
      if (!step.accepted) continue;
      result.terms = std::move(terms);
      result.fit = std::move(fit);
      result.heldout = evaluation;
      taken.push_back(tried.family);
      accepted = true;
      ++added;
      break;
    }
    if (!accepted) break;
  }
  return added;
}

}  // namespace

SelectionResult select_effects(CalibrationProblem& problem, const CalibrationFit& start,
                               const ModelEvaluation& start_heldout, const std::vector<int>& training,
                               const std::vector<int>& heldout, const SelectionOptions& options,
                               const SelectionProgress& progress) {
  SelectionResult result;
  result.fit = start;
  result.heldout = start_heldout;
  const std::vector<const PhysicsEffect*>& effects =
      options.effects.empty() ? physics_effect_library() : options.effects;
  std::vector<const PhysicsEffect*> usable;
  for (const PhysicsEffect* e : effects) {
    std::string why;
    if (e->applicable(*problem.signals, &why)) usable.push_back(e);
    else result.skipped.push_back(std::string(e->name()) + ": " + why);
  }
  for (const auto& e : options.discovered) {
    if (e->applicable(*problem.signals)) usable.push_back(e.get());
  }
  selection_rounds(problem, result, usable, {}, training, heldout, options, options.max_effects, progress);
  return result;
}

int redecide_kept_constants(CalibrationProblem& problem, SelectionResult& selection,
                            const std::vector<std::shared_ptr<const PhysicsEffect>>& dictionary,
                            const std::vector<int>& training, const std::vector<int>& heldout,
                            const SelectionOptions& options, const ResidualScan& rescan) {
  int replaced = 0;
  for (const PhysicsEffect* kept : distinct_effects(selection.terms)) {
    if (kept->constant_count() == 0) continue;
    // Its family: the library's effect of that name, else the new dictionary's candidate of it.
    const PhysicsEffect* family = nullptr;
    for (const PhysicsEffect* e : options.effects.empty() ? physics_effect_library() : options.effects) {
      if (!family && std::string(e->name()) == kept->name()) family = e;
    }
    for (const auto& e : dictionary) {
      if (!family && std::string(e->name()) == kept->name()) family = e.get();
    }
    if (!family || !family->applicable(*problem.signals)) continue;
    std::vector<EffectTerm> without;
    std::vector<int> former_legs;
    for (const EffectTerm& t : selection.terms) {
      if (t.effect != kept) without.push_back(t);
      else if (t.leg >= 0) former_legs.push_back(t.leg);
    }
    const CalibrationFit base = fit_calibration(problem, without, training, selection.fit.model);
    if (rescan) rescan(base.model);
    const Screening screened = screen_family(problem, base, linearize(problem, base), family, options.min_bic_decrease);
    if (!screened.effect) continue;
    std::vector<EffectTerm> terms = without;
    append_effect_terms(terms, screened.effect, screened.legs);
    CalibrationFit fit = fit_calibration(problem, terms, training, selection.fit.model);
    const ModelEvaluation evaluation = evaluate_model(problem, fit.model, heldout);
    const double bic_change = fit.information_criterion - selection.fit.information_criterion;
    if (!(bic_change <= -options.min_bic_decrease) || !(judged_rms(evaluation) < judged_rms(selection.heldout))) continue;
    SelectionStep step;
    step.effect = screened.effect;
    step.legs = screened.legs;
    step.screening_bic_change = screened.bic_change;
    step.runner_up = kept;
    step.runner_up_legs = former_legs;
    step.runner_up_bic_change = std::numeric_limits<double>::quiet_NaN();
    step.bic_change = bic_change;
    step.heldout_rms_before_mm = selection.heldout.position_rms_mm;
    step.heldout_rms_after_mm = evaluation.position_rms_mm;
    step.heldout_z = heldout_improvement_z(selection.heldout, evaluation);
    step.accepted = true;
    step.reason = candidate_text(kept, former_legs) + ": decided again with the other terms in the model, " +
                  candidate_text(screened.effect, screened.legs) + " (training BIC " + format_number("%+.1f", bic_change) +
                  ", held-out RMS " + format_number("%.3f", 1000.0 * judged_rms(selection.heldout)) + " -> " +
                  format_number("%.3f um", 1000.0 * judged_rms(evaluation)) + ", position and rotation weighted)";
    if (screened.owned) selection.owned.push_back(screened.owned);
    selection.steps.push_back(step);
    selection.terms = std::move(terms);
    selection.fit = std::move(fit);
    selection.heldout = evaluation;
    ++replaced;
  }
  if (rescan) rescan(selection.fit.model);
  return replaced;
}

int extend_selection(CalibrationProblem& problem, SelectionResult& selection,
                     const std::vector<std::shared_ptr<const PhysicsEffect>>& dictionary,
                     const std::vector<int>& training, const std::vector<int>& heldout,
                     const SelectionOptions& options) {
  const int rounds = options.max_effects - static_cast<int>(distinct_effects(selection.terms).size());
  if (rounds <= 0) return 0;
  std::vector<std::string> kept_names;
  for (const PhysicsEffect* e : distinct_effects(selection.terms)) kept_names.emplace_back(e->name());
  auto kept = [&kept_names](const PhysicsEffect* e) {
    return std::find(kept_names.begin(), kept_names.end(), std::string(e->name())) != kept_names.end();
  };
  std::vector<const PhysicsEffect*> usable;
  for (const PhysicsEffect* e : options.effects.empty() ? physics_effect_library() : options.effects) {
    if (!kept(e) && e->applicable(*problem.signals)) usable.push_back(e);
  }
  for (const auto& e : dictionary) {
    if (!kept(e.get()) && e->applicable(*problem.signals)) usable.push_back(e.get());
  }
  return selection_rounds(problem, selection, usable, {}, training, heldout, options, rounds, nullptr);
}

namespace {

struct Reading {
  std::vector<EffectTerm> terms;
  CalibrationFit fit;
  ModelEvaluation heldout;
  const PhysicsEffect* effect = nullptr;
  std::vector<int> legs;
  int coefficients = 0;
  double departure = 0.0;  // squared norm of the calibrated geometry's deviations
  std::shared_ptr<const PhysicsEffect> owned;
  // A response read at another site (site_readings): it can show that the sites are not told
  // apart, never take the finding (on vertical axes a translation read at the legs, the platform or
  // the instrument is one field, and a series fitted to the source is no evidence of a site).
  bool witness = false;
  // A lone library effect's response read along another signal of its leg (leg_signal_readings):
  // it takes the finding only by predicting the held-out stops significantly better; a tie is
  // reported as a tie, never decided by the parameter count.
  bool signal_reading = false;
};

bool same_family(const PhysicsEffect* a, const PhysicsEffect* b) {
  return std::string(a->name()) == b->name() && a->acting_legs() == b->acting_legs();
}

// Readings whose held-out RMS is within this fraction of each other are tied whatever the paired z.
constexpr double kTieRelative = 0.005;

ReadingScore score_of(const Reading& r) {
  return {judged_errors(r.heldout), r.coefficients, r.effect->site(), r.fit.information_criterion};
}

// Neither reading predicts the held-out stops significantly better than the other.
bool tied_readings(const Reading& a, const Reading& b, const SelectionOptions& options) {
  const SiteDecision d = decide_site({score_of(a), score_of(b)}, options.rival_min_heldout_z, kTieRelative);
  return d.tie;
}

// The winner is not significantly better than the other reading (within kTieRelative of its RMS,
// or below rival_min_heldout_z on the paired held-out errors).
bool winner_not_better(const Reading& winner, const Reading& other, const SelectionOptions& options) {
  return judged_rms(other.heldout) <= (1.0 + kTieRelative) * judged_rms(winner.heldout) ||
         heldout_improvement_z(other.heldout, winner.heldout) < options.rival_min_heldout_z;
}

// The runner-up of a decision among `own` and its rival `readings`: the kept one when it lost, else
// the rival that predicts best; a witness at another site that the winner does not beat
// significantly takes that place (the site is not told).
const Reading* runner_up_of(const std::vector<Reading>& readings, const Reading& own, const Reading* winner,
                            const SelectionOptions& options) {
  const Reading* runner = nullptr;
  if (winner != &own) runner = &own;
  else {
    for (const Reading& r : readings) {
      if (!runner || judged_rms(r.heldout) < judged_rms(runner->heldout)) runner = &r;
    }
  }
  auto not_worse = [&](const Reading& other) { return winner_not_better(*winner, other, options); };
  for (const Reading& r : readings) {
    if (!r.witness || r.effect->site() == winner->effect->site() || !not_worse(r)) continue;
    if (!(runner->witness && runner->effect->site() != winner->effect->site() && not_worse(*runner)) ||
        judged_rms(r.heldout) < judged_rms(runner->heldout)) {
      runner = &r;
    }
  }
  return runner;
}

std::string indistinguishable_sites_text(ModelSite kept, ModelSite other) {
  return std::string("the sites are not distinguishable in this recording: the ") + to_string(other) +
         " reading predicts the held-out stops at least as well as this " + to_string(kept) +
         " reading (not significantly worse on the paired held-out errors), so the site of this finding is not claimed";
}

}  // namespace

std::vector<RivalReading> decide_rival_readings(CalibrationProblem& problem, SelectionResult& selection,
                                                const std::vector<const PhysicsEffect*>& candidates,
                                                const std::vector<int>& training, const std::vector<int>& heldout,
                                                const SelectionOptions& options) {
  std::vector<RivalReading> out;
  const std::vector<const PhysicsEffect*> kept = distinct_effects(selection.terms);
  for (const PhysicsEffect* effect : kept) {
    const std::string group = effect->rival_group();
    const bool per_leg = effect->site() == ModelSite::leg;
    // A discovered term at a shared site is weighed against its signal's readings at the other
    // sites whatever its group.
    if (group.empty() && !per_leg && effect->library()) continue;
    bool present = false;
    for (const EffectTerm& t : selection.terms) present = present || t.effect == effect;
    if (!present) continue;
    std::vector<EffectTerm> base;
    Reading own;
    own.effect = effect;
    for (const EffectTerm& t : selection.terms) {
      if (t.effect != effect) base.push_back(t);
      else {
        if (t.leg >= 0) own.legs.push_back(t.leg);
        own.coefficients += effect->parameters_per_leg();
      }
    }
    own.terms = selection.terms;
    own.fit = selection.fit;
    own.heldout = selection.heldout;
    own.departure = selection.fit.model.geometry_delta.squaredNorm();
    std::vector<Reading> readings;
    const CalibrationFit base_fit = fit_calibration(problem, base, training, selection.fit.model);
    const Linearization l = linearize(problem, base_fit);
    std::vector<Screening> rivals;
    // A library effect is also weighed against the best discovered candidate of the round that
    // kept it, whatever its group (the label rule).
    const PhysicsEffect* round_rival = nullptr;
    if (effect->library()) {
      for (const SelectionStep& st : selection.steps) {
        if (st.accepted && st.effect == effect) round_rival = st.discovered_rival;
      }
    }
    for (const PhysicsEffect* c : candidates) {
      // The same effect is screened again for its legs (chosen in its round, before the terms
      // kept after it explained their part: a leg can ride along with the true one).
      const bool same = same_family(c, effect);
      const bool in_group = !group.empty() && c->rival_group() == group;
      // A discovered term is weighed against every reading of its signal at another site (the
      // same signal family: a temperature read at the legs, the platform or the instrument).
      const bool other_site = !effect->library() && c->site() != effect->site() &&
                              c->signal_family(*problem.signals) == effect->signal_family(*problem.signals);
      if (same ? !per_leg : !(in_group || other_site || (round_rival && c == round_rival))) continue;
      bool in_model = false;
      for (const EffectTerm& t : base) in_model = in_model || same_family(t.effect, c);
      if (in_model) continue;
      Screening s = screen_family(problem, base_fit, l, c, options.min_bic_decrease);
      if (same && s.legs == own.legs) continue;
      if (s.effect && s.bic_change <= -options.min_bic_decrease) rivals.push_back(std::move(s));
    }
    // The best-screened rivals are refitted (kMaxRivals; the others explain less of the residual
    // at the linearisation already).
    constexpr size_t kMaxRivals = 4;
    std::sort(rivals.begin(), rivals.end(), [](const Screening& a, const Screening& b) { return a.bic_change < b.bic_change; });
    if (rivals.size() > kMaxRivals) rivals.resize(kMaxRivals);
    for (const Screening& s : rivals) {
      Reading r;
      r.effect = s.effect;
      r.owned = s.owned;
      r.terms = base;
      if (s.effect->site() == ModelSite::leg) {
        for (int leg : s.legs) r.terms.push_back({s.effect, leg});
        r.legs = s.legs;
        r.coefficients = s.effect->parameters_per_leg() * static_cast<int>(s.legs.size());
      } else {
        r.terms.push_back({s.effect, -1});
        r.coefficients = s.effect->parameters_per_leg();
      }
      r.fit = fit_calibration(problem, r.terms, training, base_fit.model);
      r.heldout = evaluate_model(problem, r.fit.model, heldout);
      r.departure = r.fit.model.geometry_delta.squaredNorm();
      readings.push_back(std::move(r));
    }
    // A library effect on one leg: its response read along every other signal of that leg that
    // is correlated with it (the leg's usage against running time), refitted in its place.
    if (effect->library() && per_leg && own.legs.size() == 1) {
      for (const std::shared_ptr<const PhysicsEffect>& e : leg_signal_readings(*effect, own.legs[0], *problem.signals)) {
        Reading r;
        r.effect = e.get();
        r.owned = e;
        r.terms = base;
        r.terms.push_back({e.get(), own.legs[0]});
        r.legs = own.legs;
        r.coefficients = e->parameters_per_leg();
        r.signal_reading = true;
        r.fit = fit_calibration(problem, r.terms, training, base_fit.model);
        r.heldout = evaluate_model(problem, r.fit.model, heldout);
        r.departure = r.fit.model.geometry_delta.squaredNorm();
        readings.push_back(std::move(r));
      }
    }
    // A discovered term's fitted response read at the other sites (site_readings): the same
    // series at the legs, the instrument and the bars, as witnesses (Reading::witness). Its
    // coefficient count includes the source's, which shaped the series.
    if (!effect->library() && !per_leg) {
      for (size_t t = 0; t < selection.fit.model.terms.size(); ++t) {
        if (selection.fit.model.terms[t].effect != effect) continue;
        const double* beta = selection.fit.model.coefficients.data() + selection.fit.model.first_coefficient(t);
        for (const std::shared_ptr<const PhysicsEffect>& e : site_readings(*effect, beta, *problem.signals)) {
          Reading r;
          r.effect = e.get();
          r.owned = e;
          r.terms = base;
          r.terms.push_back({e.get(), -1});
          r.coefficients = e->parameters_per_leg() + e->constant_count();
          r.witness = true;
          r.fit = fit_calibration(problem, r.terms, training, base_fit.model);
          r.heldout = evaluate_model(problem, r.fit.model, heldout);
          r.departure = r.fit.model.geometry_delta.squaredNorm();
          readings.push_back(std::move(r));
        }
        break;
      }
      // Its signal read at another site (signal_site_readings): the best screened one refitted.
      std::vector<std::shared_ptr<const PhysicsEffect>> signal_readings = signal_site_readings(*effect, *problem.signals);
      Screening best_signal;
      std::shared_ptr<const PhysicsEffect> best_signal_owned;
      for (const std::shared_ptr<const PhysicsEffect>& e : signal_readings) {
        Screening sc = screen_effect(problem, base_fit, l, e.get(), options.min_bic_decrease);
        if (sc.bic_change <= -options.min_bic_decrease && sc.bic_change < best_signal.bic_change) {
          best_signal = sc;
          best_signal_owned = e;
        }
      }
      if (best_signal_owned) {
        Reading r;
        r.effect = best_signal_owned.get();
        r.owned = best_signal_owned;
        r.terms = base;
        r.terms.push_back({r.effect, -1});
        r.coefficients = r.effect->parameters_per_leg();
        r.fit = fit_calibration(problem, r.terms, training, base_fit.model);
        r.heldout = evaluate_model(problem, r.fit.model, heldout);
        r.departure = r.fit.model.geometry_delta.squaredNorm();
        readings.push_back(std::move(r));
      }
    }
    if (readings.empty()) continue;
    const Reading* winner = &own;
    // Parameters of a reading: its coefficients and the constants its form was chosen with.
    auto parameters = [](const Reading& r) { return r.coefficients + r.effect->constant_count(); };
    bool label_tie = false;
    auto tie_break = [](const Reading& a, const Reading& b) {  // a preferred over b among tied ones
      if (a.coefficients != b.coefficients) return a.coefficients < b.coefficients;
      return a.departure < b.departure;
    };
    if (effect->library()) {
      // The same library effect on other legs: the generic rule. A discovered rival: only if it
      // predicts the held-out stops significantly better than the library reading.
      for (const Reading& r : readings) {
        if (!same_family(r.effect, effect)) continue;
        const double a = judged_rms(r.heldout), b = judged_rms(winner->heldout);
        if (a < b / 1.005 || (a <= 1.005 * b && tie_break(r, *winner))) winner = &r;
      }
      const Reading* library_reading = winner;
      for (const Reading& r : readings) {
        if (r.effect->library() || r.signal_reading) continue;
        const double z = heldout_improvement_z(library_reading->heldout, r.heldout);
        const double improvement = 1.0 - judged_rms(r.heldout) / std::max(1e-300, judged_rms(library_reading->heldout));
        if (z >= options.rival_min_heldout_z && improvement >= options.min_heldout_improvement &&
            judged_rms(r.heldout) < judged_rms(winner->heldout)) {
          winner = &r;
          label_tie = false;
        }
      }
      // Along another signal of the leg (leg_signal_readings): the better by more than the paired
      // uncertainty (signal_told) takes the finding, whichever it is.
      if (winner == library_reading) {
        for (const Reading& r : readings) {
          if (r.signal_reading && signal_told(library_reading->heldout, library_reading->fit.information_criterion, r.heldout,
                                             r.fit.information_criterion, options) > 0 &&
              judged_rms(r.heldout) < judged_rms(winner->heldout)) {
            winner = &r;
          }
        }
      }
      if (winner == library_reading) {
        // As well on the held-out stops, reading another signal, with no more parameters at the
        // same site or fewer at another: the discovered reading. (One of the library effect's own
        // signal family is the same physics in another form, a 10 mm screw's second harmonic for a
        // 5 mm lead; at another site an equal count leaves the site question to significance, a
        // lagged temperature and a time response alike: the library name stays.)
        const std::string family = effect->signal_family(*problem.signals);
        for (const Reading& r : readings) {
          if (r.effect->library() || r.signal_reading || r.effect->signal_family(*problem.signals) == family) continue;
          const bool same_site = r.effect->site() == effect->site();
          const bool fewer = same_site ? parameters(r) <= parameters(*library_reading)
                                       : parameters(r) < parameters(*library_reading);
          const bool as_well = judged_rms(r.heldout) <= 1.005 * judged_rms(library_reading->heldout);
          if (as_well && fewer &&
              (winner == library_reading || judged_rms(r.heldout) < judged_rms(winner->heldout))) {
            winner = &r;
            label_tie = true;
          }
        }
      }
    } else {
      // The general site decision (decide_site): the best held-out RMS, readings it does not beat
      // significantly (paired z) tied with it, the fewest coefficients among the tied.
      std::vector<const Reading*> all = {&own};
      for (const Reading& r : readings) {
        if (!r.witness) all.push_back(&r);
      }
      std::vector<ReadingScore> scores;
      for (const Reading* r : all) scores.push_back(score_of(*r));
      const SiteDecision sd = decide_site(scores, options.rival_min_heldout_z, kTieRelative);
      winner = all[sd.winner];
      // A library label is not claimed on the wider tie: a library rival takes a discovered
      // term's place only within kTieRelative of the best (the label rule of round 6), the paired
      // tie deciding between discovered readings (the site question).
      if (winner->effect->library()) winner = all[decide_site(scores, 0.0, kTieRelative).winner];
      // Equal coefficients among the tied: the smaller geometric correction, as before.
      for (const Reading* r : all) {
        if (r != winner && r->coefficients == winner->coefficients && tied_readings(*r, *winner, options) &&
            r->departure < winner->departure && judged_rms(r->heldout) <= (1.0 + kTieRelative) * judged_rms(winner->heldout)) {
          winner = r;
        }
      }
    }
    // The runner-up: the kept one when it lost, else the rival that predicts best.
    const Reading* runner = runner_up_of(readings, own, winner, options);
    // The library label kept while a reading along another signal of its leg is not predicted
    // significantly worse: the signal is not told, and that reading is the runner-up.
    const Reading* signal_tie = nullptr;
    if (winner->effect->library()) {
      for (const Reading& r : readings) {
        if (r.signal_reading && signal_told(winner->heldout, winner->fit.information_criterion, r.heldout, r.fit.information_criterion,
                                             options) == 0 &&
            (!signal_tie || judged_rms(r.heldout) < judged_rms(signal_tie->heldout))) {
          signal_tie = &r;
        }
      }
      if (signal_tie) runner = signal_tie;
    }
    const double z = heldout_improvement_z(runner->heldout, winner->heldout);
    std::string evidence =
        "refitted in each other's place (" + (!group.empty() ? group : per_leg ? std::string("leg set") : std::string("site")) +
        " readings): held-out RMS " +
        format_number("%.3f um", 1000.0 * judged_rms(winner->heldout)) + " with this reading against " +
        format_number("%.3f um", 1000.0 * judged_rms(runner->heldout)) +
        " with the runner-up (position and rotation weighted together; paired z = " + format_number("%.2f", z) +
        "), " + std::to_string(winner->coefficients) + " against " + std::to_string(runner->coefficients) +
        " coefficients; training BIC " + format_number("%.1f", winner->fit.information_criterion) + " against " +
        format_number("%.1f", runner->fit.information_criterion);
    if (effect->library() && winner != &own && !winner->effect->library() && label_tie) {
      evidence += "; the library effect is the runner-up: this discovered reading explains the held-out stops as "
                  "well with no more parameters (" + std::to_string(parameters(*winner)) + " against " +
                  std::to_string(parameters(*runner)) + ", coefficients and constants), so the library label is not "
                  "claimed";
    } else if (effect->library() && winner != &own && winner->signal_reading) {
      evidence += "; the library effect is the runner-up: this reading along another signal of the leg (" +
                  winner->effect->signal_name(*problem.signals) + " against " + effect->signal_name(*problem.signals) +
                  ") predicts the held-out stops better by more than " + format_number("%.1f", options.rival_min_heldout_z) +
                  " paired standard errors and 0.5 % of the RMS, and the training stops agree";
    } else if (effect->library() && winner != &own && !winner->effect->library()) {
      evidence += "; the library effect is the runner-up: this discovered reading (a richer form of the same "
                  "physics, or another site) predicts the held-out stops significantly better";
    } else if (effect->library() && winner != &own) {
      evidence += "; the same effect screened again with the other terms in the model: these legs predict the "
                  "held-out stops as well or better with " +
                  std::string(winner->coefficients < own.coefficients ? "fewer coefficients" : "a better fit");
    } else if (effect->library()) {
      evidence += "; the library effect is kept: no rival predicts the held-out stops significantly better";
    } else if (tied_readings(*winner, *runner, options)) {
      evidence += "; the held-out stops cannot tell them apart, so the reading with " +
                  std::string(winner->coefficients != runner->coefficients ? "fewer coefficients"
                                                                           : "the smaller geometric correction") +
                  " is kept (RMS of the calibrated geometry's deviations " +
                  format_number("%.4f", std::sqrt(winner->departure / param::count)) + " against " +
                  format_number("%.4f", std::sqrt(runner->departure / param::count)) + ", mm and rad)";
    }
    if (signal_tie) {
      evidence += "; a tie between signals: " + candidate_text(signal_tie->effect, signal_tie->legs) + " (" +
                  signal_tie->effect->signal_name(*problem.signals) + ") is not told apart from this reading (held-out paired z = " +
                  format_number("%.2f", z) + ", RMS " + format_number("%.3f um", 1000.0 * judged_rms(signal_tie->heldout)) +
                  "; training BIC " + format_number("%.1f", signal_tie->fit.information_criterion) + " against " +
                  format_number("%.1f", winner->fit.information_criterion) + "; told apart only by " +
                  format_number("%.1f", options.rival_min_heldout_z) +
                  " paired standard errors and 0.5 % of the RMS, the training stops agreeing within " +
                  format_number("%.0f", options.min_bic_decrease) + "), so this recording cannot tell " +
                  winner->effect->signal_name(*problem.signals) + " from " +
                  signal_tie->effect->signal_name(*problem.signals) + " on this leg; the library reading is named, "
                  "not proven";
    }
    const bool distinguishable =
        !(winner_not_better(*winner, *runner, options) && winner->effect->site() != runner->effect->site());
    if (!distinguishable) evidence += "; " + indistinguishable_sites_text(winner->effect->site(), runner->effect->site());
    if (runner->owned) selection.owned.push_back(runner->owned);
    if (winner != &own) {
      if (winner->owned) selection.owned.push_back(winner->owned);
      selection.terms = winner->terms;
      selection.fit = winner->fit;
      selection.heldout = winner->heldout;
    }
    out.push_back({winner->effect, candidate_text(runner->effect, runner->legs), evidence, distinguishable, runner->effect->site()});
  }
  return out;
}

void prune_selection(CalibrationProblem& problem, SelectionResult& selection, const std::vector<int>& training,
                     const std::vector<int>& heldout, const SelectionOptions& options) {
  for (;;) {
    const std::vector<const PhysicsEffect*> kept = distinct_effects(selection.terms);
    if (kept.size() < 2) return;
    // The kept effect whose removal costs least in the training BIC.
    const PhysicsEffect* weakest = nullptr;
    double weakest_rise = std::numeric_limits<double>::infinity();
    CalibrationFit weakest_fit;
    std::vector<EffectTerm> weakest_terms;
    for (const PhysicsEffect* e : kept) {
      std::vector<EffectTerm> terms;
      for (const EffectTerm& t : selection.terms) {
        if (t.effect != e) terms.push_back(t);
      }
      CalibrationFit fit = fit_calibration(problem, terms, training, selection.fit.model);
      const double rise = fit.information_criterion - selection.fit.information_criterion;
      if (rise < weakest_rise) {
        weakest_rise = rise;
        weakest = e;
        weakest_fit = std::move(fit);
        weakest_terms = std::move(terms);
      }
    }
    const ModelEvaluation without = evaluate_model(problem, weakest_fit.model, heldout);
    const bool earns_bic = weakest_rise >= options.min_bic_decrease;
    const bool earns_heldout = judged_rms(without) > judged_rms(selection.heldout);
    if (earns_bic && earns_heldout) return;
    std::vector<int> legs;
    for (const EffectTerm& t : selection.terms) {
      if (t.effect == weakest && t.leg >= 0) legs.push_back(t.leg);
    }
    SelectionStep step;
    step.effect = weakest;
    step.legs = legs;
    step.screening_bic_change = std::numeric_limits<double>::quiet_NaN();
    step.runner_up_bic_change = std::numeric_limits<double>::quiet_NaN();
    step.bic_change = weakest_rise;  // the removal's change of the training BIC
    step.heldout_rms_before_mm = selection.heldout.position_rms_mm;
    step.heldout_rms_after_mm = without.position_rms_mm;
    step.heldout_z = heldout_improvement_z(selection.heldout, without);
    step.reason = candidate_text(weakest, legs) + ": removed after the later terms: without it the training BIC " +
                  (earns_bic ? "rises by " + format_number("%.1f", weakest_rise)
                             : "changes by only " + format_number("%+.1f", weakest_rise)) +
                  " and the held-out RMS is " + format_number("%.3f", 1000.0 * judged_rms(without)) + " against " +
                  format_number("%.3f um", 1000.0 * judged_rms(selection.heldout)) + " (position and rotation weighted)";
    selection.steps.push_back(step);
    selection.terms = std::move(weakest_terms);
    selection.fit = std::move(weakest_fit);
    selection.heldout = without;
  }
}

namespace {

// The offset of each term's coefficients in CalibratedModel::coefficients.
std::vector<int> coefficient_offsets(const std::vector<EffectTerm>& terms) {
  std::vector<int> offsets;
  int at = 0;
  for (const EffectTerm& t : terms) {
    offsets.push_back(at);
    at += t.effect->parameters_per_leg();
  }
  return offsets;
}

// A per-leg effect's coefficients on its legs are alike: for each of its parameters one sign on
// every leg and a spread (standard deviation over the legs) of at most kSharedMaxSpread of the
// mean's magnitude.
constexpr double kSharedMaxSpread = 0.5;
constexpr int kSharedMinLegs = 4;
// A library per-leg effect on this many legs or more is also weighed against the shared readings
// of its signal family (decide_shared_readings' family rule).
constexpr int kLabelMinLegs = 2;

bool alike_on_legs(const CalibrationFit& fit, const PhysicsEffect* effect) {
  const std::vector<EffectTerm>& terms = fit.model.terms;
  const std::vector<int> offsets = coefficient_offsets(terms);
  const int k = effect->parameters_per_leg();
  for (int q = 0; q < k; ++q) {
    std::vector<double> values;
    for (size_t i = 0; i < terms.size(); ++i) {
      if (terms[i].effect == effect && offsets[i] + q < fit.model.coefficients.size()) {
        values.push_back(fit.model.coefficients[offsets[i] + q]);
      }
    }
    if (static_cast<int>(values.size()) < kSharedMinLegs) return false;
    double mean = 0.0;
    for (double v : values) mean += v;
    mean /= static_cast<double>(values.size());
    double var = 0.0;
    for (double v : values) {
      if (v * mean <= 0.0) return false;
      var += (v - mean) * (v - mean);
    }
    var /= static_cast<double>(values.size() - 1);
    if (!(std::sqrt(var) <= kSharedMaxSpread * std::abs(mean))) return false;
  }
  return true;
}

// The physical implausibility of a reading's own terms (those whose effect is not among `base`'s),
// PhysicsEffect::implausibility of each at its fitted coefficients; empty when every one is plausible.
std::string reading_implausibility(const CalibrationProblem& problem, const Reading& r, const std::vector<EffectTerm>& base) {
  const std::vector<EffectTerm>& terms = r.fit.model.terms;
  const std::vector<int> offsets = coefficient_offsets(terms);
  for (size_t i = 0; i < terms.size(); ++i) {
    bool in_base = false;
    for (const EffectTerm& b : base) in_base = in_base || b.effect == terms[i].effect;
    if (in_base) continue;
    const int k = terms[i].effect->parameters_per_leg();
    if (offsets[i] + k > static_cast<int>(r.fit.model.coefficients.size())) continue;
    const std::string why = terms[i].effect->implausibility(*problem.signals, r.fit.model.coefficients.data() + offsets[i]);
    if (!why.empty()) return why + (terms[i].leg >= 0 ? " on leg " + std::to_string(terms[i].leg + 1) : "");
  }
  return "";
}

}  // namespace

std::vector<RivalReading> decide_shared_readings(CalibrationProblem& problem, SelectionResult& selection,
                                                 const std::vector<const PhysicsEffect*>& candidates,
                                                 const std::vector<int>& training, const std::vector<int>& heldout,
                                                 const SelectionOptions& options) {
  std::vector<RivalReading> out;
  const std::vector<const PhysicsEffect*> kept = distinct_effects(selection.terms);
  for (const PhysicsEffect* effect : kept) {
    if (effect->site() != ModelSite::leg) continue;
    // Alike coefficients on most legs: every shared reading competes (fewer coefficients win a
    // tie). Otherwise, on two legs or more: the shared readings of the effect's own signal family
    // (the same signal read at one shared site) compete by the site decision's rule. A discovered
    // per-leg term competes only by the alike rule, against its own basis with one set of
    // coefficients shared by the legs (at every joint, or at every bar's length: the geometric
    // explanation).
    const bool discovered = !effect->library();
    const bool alike = alike_on_legs(selection.fit, effect);
    if (discovered && !alike) continue;
    int on_legs = 0;
    for (const EffectTerm& t : selection.terms) on_legs += t.effect == effect ? 1 : 0;
    if (!alike && on_legs < kLabelMinLegs) continue;
    const std::string own_family = effect->signal_family(*problem.signals);
    // The parameters a reading counts beyond the base: coefficients (the alike rule), plus each
    // effect's constants once (the family rule, as the site decision counts them).
    auto extra_parameters = [&](const PhysicsEffect* e, int terms) {
      return e->parameters_per_leg() * terms + (alike ? 0 : e->constant_count());
    };
    Reading own;
    own.effect = effect;
    std::vector<EffectTerm> base;
    for (const EffectTerm& t : selection.terms) {
      if (t.effect != effect) base.push_back(t);
      else {
        own.legs.push_back(t.leg);
        own.coefficients += effect->parameters_per_leg();
      }
    }
    if (!alike) own.coefficients += effect->constant_count();
    own.terms = selection.terms;
    own.fit = selection.fit;
    own.heldout = selection.heldout;
    // The library form to put back on one leg: the candidate of the kept effect's family.
    const PhysicsEffect* family = nullptr;
    for (const PhysicsEffect* c : candidates) {
      if (!discovered && same_family(c, effect)) family = c;
    }
    const CalibrationFit base_fit = fit_calibration(problem, base, training, selection.fit.model);
    const Linearization l = linearize(problem, base_fit);
    // The shared readings (a common, geometric, platform or measurement site), screened in the
    // kept effect's place.
    std::vector<Screening> shared;
    for (const PhysicsEffect* c : candidates) {
      if (discovered || c->site() == ModelSite::leg) continue;
      bool in_model = false;
      for (const EffectTerm& t : base) in_model = in_model || same_family(t.effect, c);
      if (in_model) continue;
      if (!alike && c->signal_family(*problem.signals) != own_family) continue;
      Screening s = screen_family(problem, base_fit, l, c, options.min_bic_decrease);
      if (s.effect && s.bic_change <= -options.min_bic_decrease) shared.push_back(std::move(s));
    }
    if (discovered) {
      for (const std::shared_ptr<const PhysicsEffect>& e : leg_basis_shared_readings(*effect, *problem.signals)) {
        Screening s = screen_effect(problem, base_fit, l, e.get(), options.min_bic_decrease);
        if (!s.effect || !(s.bic_change <= -options.min_bic_decrease)) continue;
        s.effect = e.get();
        s.owned = e;
        shared.push_back(std::move(s));
      }
    }
    constexpr size_t kMaxShared = 3;
    std::sort(shared.begin(), shared.end(), [](const Screening& a, const Screening& b) { return a.bic_change < b.bic_change; });
    if (shared.size() > kMaxShared) shared.resize(kMaxShared);
    if (!alike) {
      // The family rule: the library effect's own series read at the shared sites, beside the
      // dictionary's shared candidates of its family.
      for (const std::shared_ptr<const PhysicsEffect>& e : leg_response_site_readings(*effect, own.legs, *problem.signals)) {
        Screening s = screen_effect(problem, base_fit, l, e.get(), options.min_bic_decrease);
        if (!s.effect || !(s.bic_change <= -options.min_bic_decrease)) continue;
        s.effect = e.get();
        s.owned = e;
        shared.push_back(std::move(s));
      }
    }
    std::vector<Reading> readings;
    readings.reserve(2 * shared.size());
    for (const Screening& s : shared) {
      Reading a;
      a.effect = s.effect;
      a.owned = s.owned;
      a.terms = base;
      a.terms.push_back({s.effect, -1});
      a.coefficients = extra_parameters(s.effect, 1);
      a.fit = fit_calibration(problem, a.terms, training, base_fit.model);
      a.heldout = evaluate_model(problem, a.fit.model, heldout);
      // The library effect screened again with the shared reading in the model: one leg's
      // library effect plus a shared reading.
      if (family) {
        const Linearization la = linearize(problem, a.fit);
        Screening own_again = screen_family(problem, a.fit, la, family, options.min_bic_decrease);
        if (own_again.effect && own_again.bic_change <= -options.min_bic_decrease && !own_again.legs.empty() &&
            own_again.legs.size() < own.legs.size()) {
          Reading b;
          b.effect = own_again.effect;
          b.owned = own_again.owned;
          b.legs = own_again.legs;
          b.terms = a.terms;
          for (int leg : own_again.legs) b.terms.push_back({own_again.effect, leg});
          b.coefficients = a.coefficients + extra_parameters(own_again.effect, static_cast<int>(own_again.legs.size()));
          b.fit = fit_calibration(problem, b.terms, training, a.fit.model);
          b.heldout = evaluate_model(problem, b.fit.model, heldout);
          b.departure = b.fit.model.geometry_delta.squaredNorm();
          if (!alike) {
            // The family rule: the library effect on its fewer legs must earn its place beside the
            // shared reading, and the shared reading beside it (the library effect on those legs
            // alone, refitted): else the pair is no reading of one shared signal.
            std::vector<EffectTerm> alone = base;
            for (int leg : own_again.legs) alone.push_back({own_again.effect, leg});
            const CalibrationFit alone_fit = fit_calibration(problem, alone, training, base_fit.model);
            const ModelEvaluation alone_heldout = evaluate_model(problem, alone_fit.model, heldout);
            if (!earns_its_place(a.heldout, b.heldout, options) || !earns_its_place(alone_heldout, b.heldout, options)) {
              if (b.owned) selection.owned.push_back(b.owned);
              a.departure = a.fit.model.geometry_delta.squaredNorm();
              readings.push_back(std::move(a));
              continue;
            }
          }
          // Both readings compete (their owned effects go into selection.owned below).
          readings.push_back(std::move(a));
          readings.back().departure = readings.back().fit.model.geometry_delta.squaredNorm();
          readings.push_back(std::move(b));
          continue;
        }
      }
      a.departure = a.fit.model.geometry_delta.squaredNorm();
      readings.push_back(std::move(a));
    }
    if (readings.empty()) continue;
    // The library reading on every leg stays unless a rival predicts the held-out stops
    // significantly better, or as well (within 0.5 %) with fewer coefficients: alike coefficients
    // on every leg are one shared effect unless the held-out stops say otherwise.
    const Reading* winner = &own;
    bool family_tie = false;
    std::string implausible_own;
    int site_runner = -1;  // the site decision's runner-up (0: the kept reading), for a discovered term
    if (!alike || discovered) {
      // The family rule (and a discovered term's shared readings): the site decision among the
      // kept reading and its rivals (the lowest held-out RMS; among readings tied with it the fewer
      // parameters, then the lower training criterion) picks the reading; a tie with its runner-up
      // is reported as a tie.
      std::vector<ReadingScore> scores{score_of(own)};
      for (const Reading& r : readings) scores.push_back(score_of(r));
      const SiteDecision d = decide_site(scores, options.rival_min_heldout_z, kTieRelative);
      if (d.winner > 0) winner = &readings[static_cast<size_t>(d.winner - 1)];
      family_tie = d.tie;
      if (discovered) site_runner = d.runner_up;
      // A library reading physically implausible at its fitted coefficients (a screw shrinking as
      // it warms) does not keep its name by the tie rule: the plausible rival with the lowest
      // held-out RMS among those tied with it, or better, takes the finding.
      if (winner == &own && !discovered) {
        implausible_own = reading_implausibility(problem, own, base);
        if (!implausible_own.empty()) {
          for (const Reading& r : readings) {
            if (!(tied_readings(r, own, options) || earns_its_place(own.heldout, r.heldout, options))) continue;
            if (!reading_implausibility(problem, r, base).empty()) continue;
            if (winner == &own || judged_rms(r.heldout) < judged_rms(winner->heldout)) winner = &r;
          }
        }
      }
    }
    for (const Reading& r : readings) {
      if (!alike || discovered) break;
      const double rms = judged_rms(r.heldout);
      const bool better = earns_its_place(own.heldout, r.heldout, options);
      // As well: not significantly worse on the paired held-out errors (a tie is a tie).
      const bool as_well_fewer = tied_readings(r, own, options) && r.coefficients < own.coefficients;
      if (!(better || as_well_fewer)) continue;
      const double w = judged_rms(winner->heldout);
      if (winner == &own || rms < w / 1.005 || (rms <= 1.005 * w && r.coefficients < winner->coefficients)) winner = &r;
    }
    const Reading* runner = runner_up_of(readings, own, winner, options);
    if (site_runner >= 0) runner = site_runner == 0 ? &own : &readings[static_cast<size_t>(site_runner - 1)];
    const double z = heldout_improvement_z(runner->heldout, winner->heldout);
    std::string evidence =
        (discovered ? "alike coefficients of " + candidate_text(effect, own.legs) +
                          " weighed against its basis with one set of coefficients shared by the legs, at every joint and at every "
                          "bar's length (the geometric explanation)"
         : alike ? "alike coefficients of " + candidate_text(effect, own.legs) +
                     " weighed against shared readings (common, geometric, platform, measurement) and one leg's library effect "
                     "with a shared reading"
               : candidate_text(effect, own.legs) + " weighed against the shared readings of its signal family (" + own_family +
                     ") and the library effect on fewer legs with a shared reading") +
        ", refitted on the training stops: held-out RMS " +
        format_number("%.3f um", 1000.0 * judged_rms(winner->heldout)) + " with this reading against " +
        format_number("%.3f um", 1000.0 * judged_rms(runner->heldout)) + " with the runner-up (paired z = " +
        format_number("%.2f", z) + "), " + std::to_string(winner->coefficients) + " against " +
        std::to_string(runner->coefficients) + (alike ? " coefficients" : " parameters (coefficients and constants)");
    if (family_tie && winner != &own && !implausible_own.empty()) {
      evidence += "; a tie with the library reading, whose fitted coefficients are implausible (" + implausible_own +
                  "): the plausible shared reading takes the finding";
    } else if (family_tie && discovered) {
      evidence += winner == &own ? "; a tie with the shared reading: the per-leg terms stay, not proven"
                                 : "; a tie with the runner-up, decided by the site decision's rule (parameters, then the "
                                   "training information criterion)";
    } else if (family_tie) {
      evidence += winner == &own ? "; a tie with the shared reading: the library name stays, not proven"
                                 : "; a tie with the library reading, decided by the site decision's rule (parameters, then "
                                   "the training information criterion)";
    }
    const bool distinguishable = !(tied_readings(*winner, *runner, options) && winner->effect->site() != runner->effect->site());
    if (!distinguishable) evidence += "; " + indistinguishable_sites_text(winner->effect->site(), runner->effect->site());
    for (const Reading& r : readings) {
      if (r.owned) selection.owned.push_back(r.owned);
    }
    const std::string runner_text = runner == &own ? candidate_text(effect, own.legs)
                                                   : (runner->effect->site() == ModelSite::leg
                                                          ? candidate_text(runner->effect, runner->legs)
                                                          : candidate_text(runner->effect, {}));
    if (winner != &own) {
      selection.terms = winner->terms;
      selection.fit = winner->fit;
      selection.heldout = winner->heldout;
      // Every effect of the winning reading not in the base gets the note.
      for (const EffectTerm& t : winner->terms) {
        bool in_base = false;
        for (const EffectTerm& b : base) in_base = in_base || b.effect == t.effect;
        bool noted = false;
        for (const RivalReading& o : out) noted = noted || o.kept == t.effect;
        if (!in_base && !noted) out.push_back({t.effect, runner_text, evidence, distinguishable, runner->effect->site()});
      }
    } else if (alike || family_tie) {
      // (The family rule notes only a tie: a library effect its family's shared readings do not
      // approach keeps the note of its earlier decisions.)
      out.push_back({effect, runner_text,
                     evidence + (discovered ? "; the per-leg terms are kept" : "; the library effect is kept on these legs"),
                     distinguishable,
                     runner->effect->site()});
    }
  }
  return out;
}

namespace {

// The library per-leg effect (not in `base`) that screens best at `fit`, lowering the BIC by
// min_bic_decrease; none: an empty Screening.
Screening best_library_leg_effect(const CalibrationProblem& problem, const CalibrationFit& fit, const Linearization& l,
                                  const std::vector<const PhysicsEffect*>& candidates, const std::vector<EffectTerm>& base,
                                  const SelectionOptions& options) {
  Screening best;
  for (const PhysicsEffect* c : candidates) {
    if (!c->library() || c->site() != ModelSite::leg) continue;
    bool in_model = false;
    for (const EffectTerm& t : base) in_model = in_model || same_family(t.effect, c);
    if (in_model) continue;
    Screening lib = screen_family(problem, fit, l, c, options.min_bic_decrease);
    if (lib.effect && !lib.legs.empty() && lib.bic_change <= -options.min_bic_decrease && lib.bic_change < best.bic_change) {
      best = std::move(lib);
    }
  }
  return best;
}

}  // namespace

std::vector<RivalReading> decide_leg_terms_as_one_reading(CalibrationProblem& problem, SelectionResult& selection,
                                                           const std::vector<const PhysicsEffect*>& candidates,
                                                           const std::vector<int>& training, const std::vector<int>& heldout,
                                                           const SelectionOptions& options) {
  std::vector<RivalReading> out;
  // The discovered per-leg terms of the model and the legs they act on.
  std::vector<const PhysicsEffect*> leg_terms;
  std::vector<int> legs;
  std::vector<EffectTerm> base;
  for (const EffectTerm& t : selection.terms) {
    if (t.effect->library() || t.effect->site() != ModelSite::leg || t.leg < 0) {
      base.push_back(t);
      continue;
    }
    if (std::find(leg_terms.begin(), leg_terms.end(), t.effect) == leg_terms.end()) leg_terms.push_back(t.effect);
    if (std::find(legs.begin(), legs.end(), t.leg) == legs.end()) legs.push_back(t.leg);
  }
  if (leg_terms.empty() || legs.size() < 2) return out;
  std::sort(legs.begin(), legs.end());
  // Parameters of a set of terms: each term's coefficients, each effect's constants once.
  auto parameters_of = [](const std::vector<EffectTerm>& terms, const std::vector<EffectTerm>& without) {
    int n = 0;
    std::vector<const PhysicsEffect*> seen;
    for (const EffectTerm& t : terms) {
      bool in_without = false;
      for (const EffectTerm& w : without) in_without = in_without || (w.effect == t.effect && w.leg == t.leg);
      if (in_without) continue;
      n += t.effect->parameters_per_leg();
      if (std::find(seen.begin(), seen.end(), t.effect) == seen.end()) {
        seen.push_back(t.effect);
        n += t.effect->constant_count();
      }
    }
    return n;
  };
  Reading own;
  own.effect = leg_terms.front();
  own.legs = legs;
  own.terms = selection.terms;
  own.fit = selection.fit;
  own.heldout = selection.heldout;
  own.coefficients = parameters_of(own.terms, base);
  const CalibrationFit base_fit = fit_calibration(problem, base, training, selection.fit.model);
  const Linearization l = linearize(problem, base_fit);
  std::vector<Screening> shared;
  for (const PhysicsEffect* c : candidates) {
    if (c->site() == ModelSite::leg) continue;
    bool in_model = false;
    for (const EffectTerm& t : base) in_model = in_model || same_family(t.effect, c);
    if (in_model) continue;
    Screening sc = screen_family(problem, base_fit, l, c, options.min_bic_decrease);
    if (sc.effect && sc.bic_change <= -options.min_bic_decrease) shared.push_back(std::move(sc));
  }
  // The three best of distinct forms (one per name: a family's centres and widths are one form).
  constexpr size_t kMaxShared = 3;
  std::sort(shared.begin(), shared.end(), [](const Screening& a, const Screening& b) { return a.bic_change < b.bic_change; });
  {
    std::vector<Screening> distinct;
    for (Screening& sc : shared) {
      bool named = false;
      for (const Screening& d : distinct) named = named || std::string(d.effect->name()) == sc.effect->name();
      if (!named && distinct.size() < kMaxShared) distinct.push_back(std::move(sc));
    }
    shared = std::move(distinct);
  }
  std::vector<Reading> readings;
  readings.reserve(2 * shared.size());
  for (const Screening& sc : shared) {
    Reading a;
    a.effect = sc.effect;
    a.owned = sc.owned;
    a.terms = base;
    a.terms.push_back({sc.effect, -1});
    a.fit = fit_calibration(problem, a.terms, training, base_fit.model);
    a.heldout = evaluate_model(problem, a.fit.model, heldout);
    a.coefficients = parameters_of(a.terms, base);
    // A library per-leg effect screened beside the shared reading (the leg terms may have read a
    // library effect on their legs together with the shared one).
    const Linearization la = linearize(problem, a.fit);
    Screening best_library = best_library_leg_effect(problem, a.fit, la, candidates, base, options);
    if (best_library.effect) {
      Reading b;
      b.effect = best_library.effect;
      b.owned = best_library.owned;
      b.legs = best_library.legs;
      b.terms = a.terms;
      for (int leg : best_library.legs) b.terms.push_back({best_library.effect, leg});
      b.fit = fit_calibration(problem, b.terms, training, a.fit.model);
      b.heldout = evaluate_model(problem, b.fit.model, heldout);
      b.coefficients = parameters_of(b.terms, base);
      // The library effect comes in only where it earns its place beside the shared reading.
      const bool earns = earns_its_place(a.heldout, b.heldout, options);
      readings.push_back(std::move(a));
      if (earns) readings.push_back(std::move(b));
      else if (b.owned) selection.owned.push_back(b.owned);
      continue;
    }
    readings.push_back(std::move(a));
  }
  if (readings.empty()) return out;
  // The leg terms stay unless a shared reading (with or without a library effect beside it)
  // predicts the held-out stops significantly better, or as well (decide_site's tie) with fewer
  // parameters.
  const Reading* winner = &own;
  for (const Reading& r : readings) {
    const bool better = earns_its_place(own.heldout, r.heldout, options);
    const bool as_well_fewer = tied_readings(r, own, options) && r.coefficients < own.coefficients;
    if (!(better || as_well_fewer)) continue;
    const double rms = judged_rms(r.heldout), w = judged_rms(winner->heldout);
    if (winner == &own || rms < w / (1.0 + kTieRelative) || (rms <= (1.0 + kTieRelative) * w && r.coefficients < winner->coefficients)) {
      winner = &r;
    }
  }
  for (const Reading& r : readings) {
    if (r.owned) selection.owned.push_back(r.owned);
  }
  if (winner == &own) return out;
  std::string own_text;
  for (const PhysicsEffect* e : leg_terms) {
    std::vector<int> on;
    for (const EffectTerm& t : selection.terms) {
      if (t.effect == e) on.push_back(t.leg);
    }
    own_text += (own_text.empty() ? "" : " + ") + candidate_text(e, on);
  }
  const double z = heldout_improvement_z(own.heldout, winner->heldout);
  const std::string evidence =
      "the discovered per-leg terms " + own_text + " (on " + std::to_string(legs.size()) +
      " legs) weighed against one shared reading with a library effect screened beside it, refitted on the training "
      "stops: held-out RMS " + format_number("%.3f um", 1000.0 * judged_rms(winner->heldout)) + " with this reading against " +
      format_number("%.3f um", 1000.0 * judged_rms(own.heldout)) + " with the per-leg terms (paired z = " +
      format_number("%.2f", z) + "), " + std::to_string(winner->coefficients) + " against " +
      std::to_string(own.coefficients) + " parameters (coefficients and constants)";
  selection.terms = winner->terms;
  selection.fit = winner->fit;
  selection.heldout = winner->heldout;
  for (const EffectTerm& t : winner->terms) {
    bool in_base = false;
    for (const EffectTerm& b : base) in_base = in_base || b.effect == t.effect;
    bool noted = false;
    for (const RivalReading& o : out) noted = noted || o.kept == t.effect;
    if (!in_base && !noted) out.push_back({t.effect, own_text, evidence, true, ModelSite::leg});
  }
  return out;
}

namespace {

// The legs of `legs` on which a discovered term of `terms` acts (its own leg or its acting legs).
std::vector<int> legs_behind_discovered(const std::vector<EffectTerm>& terms, const PhysicsEffect* effect,
                                        const std::vector<int>& legs) {
  std::vector<int> behind;
  for (int leg : legs) {
    bool acted = false;
    for (const EffectTerm& t : terms) {
      if (t.effect == effect || t.effect->library()) continue;
      const std::vector<int> acting = t.effect->acting_legs();
      acted = acted || t.leg == leg || std::find(acting.begin(), acting.end(), leg) != acting.end();
    }
    if (acted) behind.push_back(leg);
  }
  return behind;
}

SelectionStep label_step(const PhysicsEffect* effect, const std::vector<int>& legs, const CalibrationFit& fit_before,
                         const ModelEvaluation& before, const CalibrationFit& fit_after, const ModelEvaluation& after) {
  SelectionStep step;
  step.effect = effect;
  step.legs = legs;
  step.screening_bic_change = std::numeric_limits<double>::quiet_NaN();
  step.runner_up_bic_change = std::numeric_limits<double>::quiet_NaN();
  step.bic_change = fit_after.information_criterion - fit_before.information_criterion;
  step.heldout_rms_before_mm = before.position_rms_mm;
  step.heldout_rms_after_mm = after.position_rms_mm;
  step.heldout_z = heldout_improvement_z(before, after);
  return step;
}

// A discovered reading of `legs` (a per-leg form on exactly those legs, or a form at another site
// acting on some of them only) screened in the model `base` (fitted: base_fit), taking the place of
// a library reading (held-out evaluation own, own_parameters coefficients and constants) unless the
// library reading predicts the held-out stops significantly better than it (rival_min_heldout_z
// and min_heldout_improvement, beyond kTieRelative) or it needs more parameters; or it predicts
// them significantly better. The best such (lowest held-out RMS) of the four best screened; none:
// effect is nullptr.
struct LabelRival {
  const PhysicsEffect* effect = nullptr;
  std::shared_ptr<const PhysicsEffect> owned;
  std::vector<EffectTerm> terms;
  CalibrationFit fit;
  ModelEvaluation heldout;
};

LabelRival discovered_rival_in_place(CalibrationProblem& problem, const std::vector<const PhysicsEffect*>& candidates,
                                     const std::vector<EffectTerm>& base, const CalibrationFit& without_fit,
                                     const std::vector<int>& legs, const ModelEvaluation& own, int own_parameters,
                                     const std::vector<int>& training, const std::vector<int>& heldout,
                                     const SelectionOptions& options) {
  const ModelEvaluation& selection_heldout = own;
  const Linearization l = linearize(problem, without_fit);
  std::vector<Screening> rivals;
  for (const PhysicsEffect* c : candidates) {
    if (c->library()) continue;
    bool in_model = false;
    for (const EffectTerm& t : base) in_model = in_model || same_family(t.effect, c);
    if (in_model) continue;
    if (c->site() != ModelSite::leg) {
      const std::vector<int> acting = c->acting_legs();
      bool on_its_legs = !acting.empty();
      for (int a : acting) on_its_legs = on_its_legs && std::find(legs.begin(), legs.end(), a) != legs.end();
      if (!on_its_legs) continue;
    }
    Screening s = screen_family(problem, without_fit, l, c, options.min_bic_decrease);
    if (!s.effect || s.bic_change > -options.min_bic_decrease) continue;
    if (c->site() == ModelSite::leg && s.legs != legs) continue;
    rivals.push_back(std::move(s));
  }
  constexpr size_t kMaxRivals = 4;
  std::sort(rivals.begin(), rivals.end(), [](const Screening& a, const Screening& b) { return a.bic_change < b.bic_change; });
  if (rivals.size() > kMaxRivals) rivals.resize(kMaxRivals);
  const double own_rms = judged_rms(selection_heldout);
  LabelRival best;
  double best_rms = std::numeric_limits<double>::infinity();
  for (const Screening& s : rivals) {
    std::vector<EffectTerm> terms = base;
    append_effect_terms(terms, s.effect, s.legs);
    const int rival_legs = s.effect->site() == ModelSite::leg ? static_cast<int>(s.legs.size()) : 1;
    CalibrationFit fit = fit_calibration(problem, terms, training, without_fit.model);
    ModelEvaluation ev = evaluate_model(problem, fit.model, heldout);
    const int parameters = s.effect->parameters_per_leg() * rival_legs + s.effect->constant_count();
    const double rms = judged_rms(ev);
    // Beside a discovered term a tie is no evidence for the library label: it keeps the place only
    // by predicting the held-out stops significantly better (or where the rival needs more).
    const bool library_better = earns_its_place(ev, selection_heldout, options) && rms > (1.0 + kTieRelative) * own_rms;
    const bool takes = (!library_better && parameters <= own_parameters) || earns_its_place(selection_heldout, ev, options);
    if (takes && rms < best_rms) {
      best_rms = rms;
      best.effect = s.effect;
      best.owned = s.owned;
      best.terms = std::move(terms);
      best.fit = std::move(fit);
      best.heldout = std::move(ev);
    }
  }
  return best;
}

}  // namespace

std::vector<SelectionStep> drop_library_effects_behind_discovered(CalibrationProblem& problem, SelectionResult& selection,
                                                                  const std::vector<const PhysicsEffect*>& candidates,
                                                                  const std::vector<int>& training,
                                                                  const std::vector<int>& heldout,
                                                                  const SelectionOptions& options) {
  std::vector<SelectionStep> dropped;
  const std::vector<const PhysicsEffect*> kept = distinct_effects(selection.terms);
  for (const PhysicsEffect* effect : kept) {
    if (!effect->library() || effect->site() != ModelSite::leg) continue;
    auto legs_of = [&]() {
      std::vector<int> legs;
      for (const EffectTerm& t : selection.terms) {
        if (t.effect == effect) legs.push_back(t.leg);
      }
      return legs;
    };
    std::vector<int> legs = legs_of();
    if (legs.empty()) continue;
    // 1. A library effect on several legs: each leg a discovered term already acts on is weighed
    // on its own. The effect on the legs without that leg's coefficient is refitted; the leg's
    // coefficient stays only if the model with it predicts the held-out stops significantly
    // better (the selection's set of legs is a choice like any other: a leg's coefficient can be
    // the label on a discovered term's form error rather than the library physics).
    if (legs.size() > 1) {
      for (int leg : legs_behind_discovered(selection.terms, effect, legs)) {
        if (legs_of().size() <= 1) break;
        std::vector<EffectTerm> terms;
        for (const EffectTerm& t : selection.terms) {
          if (!(t.effect == effect && t.leg == leg)) terms.push_back(t);
        }
        const CalibrationFit fit = fit_calibration(problem, terms, training, selection.fit.model);
        const ModelEvaluation ev = evaluate_model(problem, fit.model, heldout);
        if (earns_its_place(ev, selection.heldout, options)) {
          // It earns its place against the model without it: a discovered reading of that leg alone,
          // with no more parameters than the leg's coefficients, is weighed in its place as in 2.
          LabelRival rival = discovered_rival_in_place(problem, candidates, terms, fit, {leg}, selection.heldout,
                                                       effect->parameters_per_leg(), training, heldout, options);
          if (!rival.effect) continue;
          if (rival.owned) selection.owned.push_back(rival.owned);
          SelectionStep step = label_step(effect, {leg}, selection.fit, selection.heldout, rival.fit, rival.heldout);
          step.discovered_rival = rival.effect;
          step.runner_up = effect;
          step.runner_up_legs = legs_of();
          step.reason = candidate_text(effect, legs_of()) + ": leg " + std::to_string(leg + 1) + " replaced by " +
                        candidate_text(rival.effect, rival.effect->site() == ModelSite::leg ? std::vector<int>{leg}
                                                                                            : std::vector<int>{}) +
                        ", a discovered reading of that leg beside the discovered term already there, which the "
                        "library coefficient does not predict the held-out stops significantly better than (held-out RMS " +
                        format_number("%.3f", 1000.0 * judged_rms(rival.heldout)) + " against " +
                        format_number("%.3f um", 1000.0 * judged_rms(selection.heldout)) + ", paired z = " +
                        format_number("%.2f", heldout_improvement_z(rival.heldout, selection.heldout)) +
                        "); the library effect on its former legs is its runner-up";
          selection.steps.push_back(step);
          dropped.push_back(step);
          selection.terms = std::move(rival.terms);
          selection.fit = std::move(rival.fit);
          selection.heldout = std::move(rival.heldout);
          continue;
        }
        SelectionStep step = label_step(effect, {leg}, selection.fit, selection.heldout, fit, ev);
        step.runner_up = effect;  // the effect on its former legs
        step.runner_up_legs = legs_of();
        step.reason = candidate_text(effect, legs_of()) + ": leg " + std::to_string(leg + 1) +
                      " removed, a discovered term in the model already acts on it and the model with that leg's "
                      "library coefficient does not predict the held-out stops significantly better than the model "
                      "without it (held-out RMS " +
                      format_number("%.3f", 1000.0 * judged_rms(selection.heldout)) + " against " +
                      format_number("%.3f um", 1000.0 * judged_rms(ev)) + ", paired z = " +
                      format_number("%.2f", heldout_improvement_z(ev, selection.heldout)) + ")";
        selection.steps.push_back(step);
        dropped.push_back(step);
        selection.terms = terms;
        selection.fit = fit;
        selection.heldout = ev;
      }
      legs = legs_of();
    }
    // 2. The effect on its remaining legs, when a discovered term acts on one of them.
    std::vector<EffectTerm> base;
    for (const EffectTerm& t : selection.terms) {
      if (t.effect != effect) base.push_back(t);
    }
    if (legs_behind_discovered(selection.terms, effect, legs).empty()) continue;
    const CalibrationFit without_fit = fit_calibration(problem, base, training, selection.fit.model);
    const ModelEvaluation without = evaluate_model(problem, without_fit.model, heldout);
    const double z = heldout_improvement_z(without, selection.heldout);
    if (earns_its_place(without, selection.heldout, options)) {
      // It earns its place against the model without it; a discovered reading of its legs (a
      // per-leg form on the same legs, or a form at another site acting on those legs only),
      // screened in its place, takes the place unless the library effect predicts the held-out
      // stops significantly better than it (or the rival needs more parameters): beside a term
      // already outside the library, a tie is not evidence for the library label. The library
      // effect becomes the runner-up.
      LabelRival rival = discovered_rival_in_place(problem, candidates, base, without_fit, legs, selection.heldout,
                                                   effect->parameters_per_leg() * static_cast<int>(legs.size()) +
                                                       effect->constant_count(),
                                                   training, heldout, options);
      if (!rival.effect) continue;
      if (rival.owned) selection.owned.push_back(rival.owned);
      const double best_rms = judged_rms(rival.heldout), own_rms = judged_rms(selection.heldout);
      const PhysicsEffect* best_effect = rival.effect;
      const CalibrationFit& best_fit = rival.fit;
      const ModelEvaluation& best_heldout = rival.heldout;
      SelectionStep step = label_step(effect, legs, selection.fit, selection.heldout, best_fit, best_heldout);
      step.discovered_rival = best_effect;
      step.runner_up = effect;
      step.runner_up_legs = legs;
      step.reason = candidate_text(effect, legs) + ": replaced by " +
                    candidate_text(best_effect, best_effect->site() == ModelSite::leg ? legs : std::vector<int>{}) +
                    ", a discovered reading of the same legs beside the discovered term already there, which the "
                    "library effect does not predict the held-out stops significantly better than (held-out RMS " +
                    format_number("%.3f", 1000.0 * best_rms) + " against " + format_number("%.3f um", 1000.0 * own_rms) +
                    ", paired z = " + format_number("%.2f", heldout_improvement_z(best_heldout, selection.heldout)) +
                    "); the library effect is its runner-up";
      selection.steps.push_back(step);
      dropped.push_back(step);
      selection.terms = std::move(rival.terms);
      selection.fit = std::move(rival.fit);
      selection.heldout = std::move(rival.heldout);
      continue;
    }
    SelectionStep step = label_step(effect, legs, selection.fit, selection.heldout, without_fit, without);
    step.heldout_z = z;
    step.reason = candidate_text(effect, legs) +
                  ": removed, a discovered term in the model already acts on its leg and the library label does not "
                  "predict the held-out stops significantly better than the model without it (held-out RMS " +
                  format_number("%.3f", 1000.0 * judged_rms(selection.heldout)) + " against " +
                  format_number("%.3f um", 1000.0 * judged_rms(without)) + ", paired z = " + format_number("%.2f", z) + ")";
    selection.steps.push_back(step);
    dropped.push_back(step);
    selection.terms = base;
    selection.fit = without_fit;
    selection.heldout = without;
  }
  return dropped;
}


namespace {

// One unit the final joint pass judges: an effect on one leg (a per-leg effect's coefficient on
// that leg) or a whole effect at another site (leg -1).
struct PassUnit {
  const PhysicsEffect* effect = nullptr;
  int leg = -1;
};

std::vector<EffectTerm> terms_without(const std::vector<EffectTerm>& terms, const PassUnit& u) {
  std::vector<EffectTerm> out;
  for (const EffectTerm& t : terms) {
    if (!(t.effect == u.effect && (u.leg < 0 || t.leg == u.leg))) out.push_back(t);
  }
  return out;
}

std::vector<int> legs_of_effect(const std::vector<EffectTerm>& terms, const PhysicsEffect* effect) {
  std::vector<int> legs;
  for (const EffectTerm& t : terms) {
    if (t.effect == effect && t.leg >= 0) legs.push_back(t.leg);
  }
  std::sort(legs.begin(), legs.end());
  return legs;
}

// The selection's own rule for a term (select_effects): `with` against `without`, the training
// BIC lower by min_bic_decrease, the held-out error lower by min_heldout_z paired standard errors
// and the held-out RMS by min_heldout_improvement.
bool earns_by_selection_rule(const CalibrationFit& without_fit, const ModelEvaluation& without, const CalibrationFit& with_fit,
                             const ModelEvaluation& with, const SelectionOptions& options) {
  return with_fit.information_criterion - without_fit.information_criterion <= -options.min_bic_decrease &&
         heldout_improvement_z(without, with) >= options.min_heldout_z &&
         1.0 - judged_rms(with) / std::max(1e-300, judged_rms(without)) >= options.min_heldout_improvement;
}

bool acts_on_leg(const EffectTerm& t, int leg) {
  if (t.leg == leg) return true;
  const std::vector<int> acting = t.effect->acting_legs();
  return std::find(acting.begin(), acting.end(), leg) != acting.end();
}

// A discovered term of `terms` acts on the leg.
bool discovered_on_leg(const std::vector<EffectTerm>& terms, int leg) {
  for (const EffectTerm& t : terms) {
    if (!t.effect->library() && acts_on_leg(t, leg)) return true;
  }
  return false;
}

struct PassModel {
  std::vector<EffectTerm> terms;
  CalibrationFit fit;
  ModelEvaluation heldout;
  std::vector<std::shared_ptr<const PhysicsEffect>> owned;  // effects made at a fitted constant
  const PhysicsEffect* rescreened = nullptr;  // a discovered term screened again, or a reading in the unit's place
  bool in_place = false;                       // rescreened is a reading made in the unit's place
};

}  // namespace

std::vector<SelectionStep> final_joint_pass(CalibrationProblem& problem, SelectionResult& selection,
                                            const std::vector<const PhysicsEffect*>& candidates,
                                            const std::vector<int>& training, const std::vector<int>& heldout,
                                            const SelectionOptions& options) {
  std::vector<SelectionStep> steps;
  auto has_discovered = [&]() {
    for (const EffectTerm& t : selection.terms) {
      if (!t.effect->library()) return true;
    }
    return false;
  };
  if (!has_discovered()) return steps;
  auto adopt = [&](PassModel&& m) {
    for (auto& e : m.owned) selection.owned.push_back(std::move(e));
    selection.terms = std::move(m.terms);
    selection.fit = std::move(m.fit);
    selection.heldout = std::move(m.heldout);
  };
  // The model without a unit. For a library effect's leg where a discovered term acts, that term
  // is also screened again for its constant and legs in the model without the leg (its constant
  // was chosen beside the library coefficient, or before it): the reading with the lower training
  // BIC is the model without the unit.
  auto model_without = [&](const PassUnit& u) {
    PassModel m;
    m.terms = terms_without(selection.terms, u);
    m.fit = fit_calibration(problem, m.terms, training, selection.fit.model);
    m.heldout = evaluate_model(problem, m.fit.model, heldout);
    if (!u.effect->library() || u.leg < 0) return m;
    for (const PhysicsEffect* d : distinct_effects(m.terms)) {
      if (d->library() || d->constant_count() == 0) continue;
      bool on_leg = false;
      for (const EffectTerm& t : m.terms) on_leg = on_leg || (t.effect == d && acts_on_leg(t, u.leg));
      if (!on_leg) continue;
      const PhysicsEffect* family = nullptr;
      for (const PhysicsEffect* c : candidates) {
        if (!c->library() && same_family(c, d)) family = c;
      }
      if (!family) continue;
      PassUnit whole{d, -1};
      const std::vector<EffectTerm> base = terms_without(m.terms, whole);
      const CalibrationFit base_fit = fit_calibration(problem, base, training, m.fit.model);
      const Linearization l = linearize(problem, base_fit);
      Screening s = screen_family(problem, base_fit, l, family, options.min_bic_decrease);
      if (!s.effect || !(s.bic_change <= -options.min_bic_decrease)) continue;
      std::vector<EffectTerm> terms = base;
      append_effect_terms(terms, s.effect, s.legs);
      CalibrationFit fit = fit_calibration(problem, terms, training, base_fit.model);
      if (!(fit.information_criterion < m.fit.information_criterion)) continue;
      m.heldout = evaluate_model(problem, fit.model, heldout);
      m.terms = std::move(terms);
      m.fit = std::move(fit);
      if (s.owned) m.owned.push_back(s.owned);
      m.rescreened = s.effect;
    }
    return m;
  };
  auto units_of = [&](bool library) {
    std::vector<PassUnit> units;
    for (const EffectTerm& t : selection.terms) {
      if (t.effect->library() != library) continue;
      if (t.effect->site() == ModelSite::leg) units.push_back({t.effect, t.leg});
      else if (std::none_of(units.begin(), units.end(), [&](const PassUnit& u) { return u.effect == t.effect; })) {
        units.push_back({t.effect, -1});
      }
    }
    return units;
  };
  // Backward elimination over the units of one kind: the unit that earns least (the smallest rise
  // of the training BIC without it) among those that do not earn their place is removed, until
  // every one earns it. Returns whether anything was removed.
  auto eliminate = [&](bool library) {
    bool removed_any = false;
    for (;;) {
      const std::vector<PassUnit> units = units_of(library);
      bool found = false;
      PassUnit weakest;
      PassModel weakest_model;
      double weakest_rise = std::numeric_limits<double>::infinity();
      for (const PassUnit& u : units) {
        PassModel m = model_without(u);
        if (earns_by_selection_rule(m.fit, m.heldout, selection.fit, selection.heldout, options)) {
          // It earns its place against the model without it. On a leg a discovered term already
          // acts on, the leg's residual is out of the library's reach in part: a discovered
          // reading of that leg in its place takes it when the library coefficient does not earn
          // its place against that reading by the same rule and the held-out stops prefer the
          // reading (its RMS lower), the training stops not saying the opposite (its BIC not
          // higher by min_bic_decrease).
          if (!library || u.leg < 0 || !discovered_on_leg(m.terms, u.leg)) continue;
          LabelRival r = discovered_rival_in_place(problem, candidates, m.terms, m.fit, {u.leg}, selection.heldout,
                                                   std::numeric_limits<int>::max(), training, heldout, options);
          if (!r.effect || earns_by_selection_rule(r.fit, r.heldout, selection.fit, selection.heldout, options) ||
              !(judged_rms(r.heldout) < judged_rms(selection.heldout)) ||
              r.fit.information_criterion > selection.fit.information_criterion + options.min_bic_decrease) {
            continue;
          }
          m.terms = std::move(r.terms);
          m.fit = std::move(r.fit);
          m.heldout = std::move(r.heldout);
          if (r.owned) m.owned.push_back(r.owned);
          m.rescreened = r.effect;
          m.in_place = true;
        }
        const double rise = m.fit.information_criterion - selection.fit.information_criterion;
        if (!found || rise < weakest_rise) {
          found = true;
          weakest = u;
          weakest_rise = rise;
          weakest_model = std::move(m);
        }
      }
      if (!found) return removed_any;
      const std::vector<int> former_legs = legs_of_effect(selection.terms, weakest.effect);
      SelectionStep step = label_step(weakest.effect, weakest.leg >= 0 ? std::vector<int>{weakest.leg} : std::vector<int>{},
                                      selection.fit, selection.heldout, weakest_model.fit, weakest_model.heldout);
      step.runner_up = weakest.effect;
      step.runner_up_legs = former_legs;
      // The reading that takes the leg's residual (discovered_rival): a discovered reading made in
      // its place or screened again without it; else, for an effect removed whole, a discovered
      // term acting on the leg. None: the effect on its other legs keeps it.
      const bool effect_stays = std::any_of(weakest_model.terms.begin(), weakest_model.terms.end(),
                                            [&](const EffectTerm& t) { return t.effect == weakest.effect; });
      if (library) {
        step.discovered_rival = weakest_model.rescreened;
        for (const EffectTerm& t : effect_stays ? std::vector<EffectTerm>{} : weakest_model.terms) {
          if (!step.discovered_rival && !t.effect->library() && weakest.leg >= 0 && acts_on_leg(t, weakest.leg)) {
            step.discovered_rival = t.effect;
          }
        }
      }
      const double z = heldout_improvement_z(weakest_model.heldout, selection.heldout);
      step.reason = candidate_text(weakest.effect, former_legs) + ": " +
                    (weakest.leg >= 0 && former_legs.size() > 1 ? "leg " + std::to_string(weakest.leg + 1) + " removed"
                                                                 : std::string("removed")) +
                    " in the final joint pass: with every other term of the final model present" +
                    (weakest_model.rescreened
                         ? " (" + candidate_text(weakest_model.rescreened, legs_of_effect(weakest_model.terms, weakest_model.rescreened)) +
                               (weakest_model.in_place ? " read in its place, a discovered reading of that leg the held-out stops prefer)"
                                                       : " screened again without it)")
                         : std::string()) +
                    " it does not earn its place by the selection's rule (training BIC " +
                    format_number("%+.1f", -weakest_rise) + " with it, held-out RMS " +
                    format_number("%.3f", 1000.0 * judged_rms(selection.heldout)) + " against " +
                    format_number("%.3f um", 1000.0 * judged_rms(weakest_model.heldout)) + " without, paired z = " +
                    format_number("%.2f", z) + ")";
      selection.steps.push_back(step);
      steps.push_back(step);
      adopt(std::move(weakest_model));
      removed_any = true;
    }
  };
  // A library per-leg effect's legs screened again with every other term present (the selection's
  // screening, every leg needed by min_bic_decrease); a leg the screening adds is added only if
  // the model with it earns it by the selection's rule, the best screened first.
  auto extend = [&]() {
    bool added_any = false;
    for (const PhysicsEffect* e : distinct_effects(selection.terms)) {
      if (!e->library() || e->site() != ModelSite::leg) continue;
      const std::vector<int> legs = legs_of_effect(selection.terms, e);
      const std::vector<EffectTerm> base = terms_without(selection.terms, {e, -1});
      const CalibrationFit base_fit = fit_calibration(problem, base, training, selection.fit.model);
      const Linearization l = linearize(problem, base_fit);
      const Screening s = screen_effect(problem, base_fit, l, e, options.min_bic_decrease);
      if (!(s.bic_change <= -options.min_bic_decrease)) continue;
      for (int leg : s.legs) {
        if (std::find(legs.begin(), legs.end(), leg) != legs.end()) continue;
        std::vector<EffectTerm> terms = selection.terms;
        terms.push_back({e, leg});
        CalibrationFit fit = fit_calibration(problem, terms, training, selection.fit.model);
        ModelEvaluation ev = evaluate_model(problem, fit.model, heldout);
        if (!earns_by_selection_rule(selection.fit, selection.heldout, fit, ev, options)) continue;
        // A step after the selection (accepted stays false, as for the pruning's): the finding's
        // runner-up from its selection round is not replaced by this one's.
        SelectionStep step = label_step(e, {leg}, selection.fit, selection.heldout, fit, ev);
        step.runner_up = e;
        step.runner_up_legs = legs_of_effect(selection.terms, e);
        step.reason = candidate_text(e, step.runner_up_legs) + ": leg " + std::to_string(leg + 1) +
                      " added in the final joint pass: screened again with every other term of the final model present, "
                      "it earns its place by the selection's rule (training BIC " +
                      format_number("%+.1f", step.bic_change) + ", held-out RMS " +
                      format_number("%.3f", 1000.0 * judged_rms(selection.heldout)) + " -> " +
                      format_number("%.3f um", 1000.0 * judged_rms(ev)) + ", paired z = " +
                      format_number("%.2f", step.heldout_z) + ")";
        selection.steps.push_back(step);
        steps.push_back(step);
        selection.terms = std::move(terms);
        selection.fit = std::move(fit);
        selection.heldout = std::move(ev);
        added_any = true;
      }
    }
    return added_any;
  };
  constexpr int kMaxPasses = 3;
  for (int pass = 0; pass < kMaxPasses && has_discovered(); ++pass) {
    bool changed = eliminate(true);
    changed = extend() || changed;
    changed = eliminate(false) || changed;
    if (!changed) break;
  }
  return steps;
}

}  // namespace hexaglide
