#include "hexaglide/diagnosis/finding_sites.hpp"

#include <Eigen/QR>
#include <algorithm>
#include <cmath>
#include <memory>
#include <string>
#include <unordered_map>

#include "hexaglide/diagnosis/site_readings.hpp"
#include "hexaglide/number_text.hpp"

namespace hexaglide {
namespace {

// Readings whose held-out RMS is within this fraction of each other are tied whatever the paired z
// (as in the other site decisions).
constexpr double kTieRelative = 0.005;

struct SiteCandidate {
  std::shared_ptr<const PhysicsEffect> effect;
  int leg = -1;  // the term's leg for a leg-site reading
  double explained = 0.0;  // weighted residual sum of squares it explains at the linearisation
  std::vector<EffectTerm> terms;
  CalibrationFit fit;
  ModelEvaluation heldout;
  int parameters = 0;
};

double rms_of(const ModelEvaluation& e) { return e.weighted_rms_mm > 0.0 ? e.weighted_rms_mm : e.position_rms_mm; }

const std::vector<double>& errors_of(const ModelEvaluation& e) {
  return e.weighted_rms_mm > 0.0 ? e.weighted_squared_error_mm2 : e.position_squared_error_mm2;
}

// The residual sum each one-coefficient reading explains at the fit's linearisation: its weighted
// pose column projected off the range of the fit's Jacobian, (c·r)² / (c·c).
void screen(const CalibrationProblem& problem, const CalibrationFit& fit, std::vector<SiteCandidate>& candidates) {
  const Eigen::Index n = fit.weighted_jacobian.rows();
  if (n == 0 || fit.weighted_residual.size() != n) return;
  const Eigen::HouseholderQR<Eigen::MatrixXd> qr(fit.weighted_jacobian);
  const Eigen::MatrixXd Q = qr.householderQ() * Eigen::MatrixXd::Identity(n, fit.weighted_jacobian.cols());
  const Eigen::VectorXd r = fit.weighted_residual - Q * (Q.transpose() * fit.weighted_residual);
  std::unordered_map<int, int> index_of_stop;
  for (size_t j = 0; j < fit.stops.size(); ++j) index_of_stop[fit.stops[j]] = static_cast<int>(j);
  const double w_rot = problem.options.rotation_weight_mm_per_rad;
  Eigen::MatrixXd C(n, static_cast<Eigen::Index>(candidates.size()));
  int last_stop = -1;
  std::vector<Eigen::Matrix<double, 6, Eigen::Dynamic>> columns(candidates.size());
  for (Eigen::Index row = 0; row < n; ++row) {
    const auto [stop, c] = fit.rows[row];
    if (stop != last_stop) {
      const ParameterJacobian& J = fit.J_x_params[index_of_stop[stop]];
      for (size_t i = 0; i < candidates.size(); ++i) {
        columns[i] = term_pose_columns({candidates[i].effect.get(), candidates[i].leg}, *problem.signals, stop, J);
      }
      last_stop = stop;
    }
    const double w = c < 3 ? 1.0 : w_rot;
    for (size_t i = 0; i < candidates.size(); ++i) C(row, static_cast<Eigen::Index>(i)) = w * columns[i](c, 0);
  }
  C -= Q * (Q.transpose() * C);
  for (size_t i = 0; i < candidates.size(); ++i) {
    const double cc = C.col(static_cast<Eigen::Index>(i)).squaredNorm();
    const double cr = C.col(static_cast<Eigen::Index>(i)).dot(r);
    candidates[i].explained = cc > 0.0 ? cr * cr / cc : 0.0;
  }
}

std::string reading_text(const PhysicsEffect* effect, const std::vector<int>& legs) { return candidate_text(effect, legs); }

}  // namespace

std::vector<RivalReading> decide_finding_sites(CalibrationProblem& problem, SelectionResult& selection,
                                               const std::vector<int>& training, const std::vector<int>& heldout,
                                               const SelectionOptions& options) {
  std::vector<RivalReading> out;
  const EffectSignals& signals = *problem.signals;
  for (const PhysicsEffect* effect : distinct_effects(selection.terms)) {
    if (effect->library() || effect->site() == ModelSite::geometry) continue;
    // The term's legs and fitted coefficients.
    std::vector<int> legs;
    std::vector<const double*> beta;
    const CalibratedModel& model = selection.fit.model;
    for (size_t t = 0; t < model.terms.size(); ++t) {
      if (model.terms[t].effect != effect) continue;
      if (effect->site() == ModelSite::leg) legs.push_back(model.terms[t].leg);
      beta.push_back(model.coefficients.data() + model.first_coefficient(t));
      if (effect->site() != ModelSite::leg) break;
    }
    const std::vector<double> g = term_response_series(*effect, legs, beta, signals);
    if (g.empty()) continue;
    const int k = effect->parameters_per_leg();
    const int shaped = effect->constant_count() + (k - 1);
    const int own_parameters = k * static_cast<int>(std::max<size_t>(1, legs.size())) + effect->constant_count();
    std::vector<EffectTerm> base;
    for (const EffectTerm& t : selection.terms) {
      if (t.effect != effect) base.push_back(t);
    }
    std::vector<SiteCandidate> candidates;
    for (const std::shared_ptr<const PhysicsEffect>& e : every_site_readings(*effect, legs, g, shaped, signals)) {
      SiteCandidate c;
      c.effect = e;
      if (e->site() == ModelSite::leg) {
        for (int leg = 0; leg < kLegCount; ++leg) {
          double b = 0.0;
          for (int stop = 0; stop < signals.stop_count() && b == 0.0; ++stop) e->basis(signals, stop, leg, &b);
          if (b != 0.0) c.leg = leg;
        }
        if (c.leg < 0) continue;
      }
      candidates.push_back(std::move(c));
    }
    if (candidates.empty()) continue;
    const CalibrationFit base_fit = fit_calibration(problem, base, training, selection.fit.model);
    screen(problem, base_fit, candidates);
    std::sort(candidates.begin(), candidates.end(),
              [](const SiteCandidate& a, const SiteCandidate& b) { return a.explained > b.explained; });
    if (candidates.size() > static_cast<size_t>(kMaxSiteReadings)) candidates.resize(kMaxSiteReadings);
    std::vector<ReadingScore> scores{{errors_of(selection.heldout), own_parameters, effect->site(),
                                      selection.fit.information_criterion}};
    for (SiteCandidate& c : candidates) {
      c.terms = base;
      c.terms.push_back({c.effect.get(), c.leg});
      c.fit = fit_calibration(problem, c.terms, training, base_fit.model);
      c.heldout = evaluate_model(problem, c.fit.model, heldout);
      c.parameters = 1 + shaped;
      scores.push_back({errors_of(c.heldout), c.parameters, c.effect->site(), c.fit.information_criterion});
    }
    int winner = decide_site(scores, options.rival_min_heldout_z, kTieRelative).winner;
    // At equal parameters among tied readings the kept term stays (its site was chosen first).
    auto tied = [&](int a, int b) {
      const double rms_a = a == 0 ? rms_of(selection.heldout) : rms_of(candidates[a - 1].heldout);
      const double rms_b = b == 0 ? rms_of(selection.heldout) : rms_of(candidates[b - 1].heldout);
      if (rms_a <= (1.0 + kTieRelative) * rms_b && rms_b <= (1.0 + kTieRelative) * rms_a) return true;
      return std::abs(heldout_paired_z(scores[a].heldout_squared_error, scores[b].heldout_squared_error)) <
             options.rival_min_heldout_z;
    };
    if (winner != 0 && tied(0, winner) && own_parameters <= scores[winner].parameters) winner = 0;
    // Among readings tied with the winner at its parameter count, one at the kept term's own site
    // (its leg read on one leg rather than that leg's platform joint along the axis, one field on
    // vertical axes): the site was chosen first and the stops do not move it.
    if (winner != 0 && scores[winner].site != effect->site()) {
      int same_site = -1;
      for (int i = 1; i < static_cast<int>(scores.size()); ++i) {
        if (scores[i].site != effect->site() || scores[i].parameters != scores[winner].parameters || !tied(i, winner)) continue;
        if (same_site < 0 || rms_of(candidates[i - 1].heldout) < rms_of(candidates[same_site - 1].heldout)) same_site = i;
      }
      if (same_site > 0) winner = same_site;
    }
    auto text_of = [&](int i) {
      if (i == 0) return reading_text(effect, legs);
      return reading_text(candidates[i - 1].effect.get(), candidates[i - 1].leg >= 0 ? std::vector<int>{candidates[i - 1].leg}
                                                                                      : std::vector<int>{});
    };
    auto rms_at = [&](int i) { return i == 0 ? rms_of(selection.heldout) : rms_of(candidates[i - 1].heldout); };
    // The runner-up: the best other reading at another site than the winner's (else the best other).
    int runner = -1;
    for (int i = 0; i < static_cast<int>(scores.size()); ++i) {
      if (i == winner) continue;
      const bool other_site = scores[i].site != scores[winner].site;
      const bool runner_other = runner >= 0 && scores[runner].site != scores[winner].site;
      if (runner < 0 || (other_site && !runner_other) || (other_site == runner_other && rms_at(i) < rms_at(runner))) runner = i;
    }
    if (runner < 0) continue;
    const bool tie = tied(winner, runner) && scores[runner].site != scores[winner].site;
    if (winner == 0 && !tie) continue;
    std::string table;
    for (int i = 0; i < static_cast<int>(scores.size()); ++i) {
      if (i == winner) continue;
      table += (table.empty() ? "" : "; ") + text_of(i) + " " + format_number("%.3f um", 1000.0 * rms_at(i)) + " (" +
               std::to_string(scores[i].parameters) + " parameters, paired z = " +
               format_number("%.2f", heldout_paired_z(scores[i].heldout_squared_error, scores[winner].heldout_squared_error)) + ")";
    }
    std::string evidence = "its response refitted at every other site (the best " + std::to_string(candidates.size()) +
                           " screened of the legs, all legs, the platform axes, the instrument frame axes and the geometry): "
                           "held-out RMS " +
                           format_number("%.3f um", 1000.0 * rms_at(winner)) + " with this reading (" +
                           std::to_string(scores[winner].parameters) + " parameters) against " + table;
    RivalReading note;
    note.runner_up = text_of(runner);
    if (tie) {
      evidence += "; indistinguishable on these stops: the " + std::string(to_string(scores[runner].site)) +
                  " reading is not predicted significantly worse, so the site of this finding is not claimed";
      note.site_distinguishable = false;
      note.tied_site = scores[runner].site;
    }
    note.evidence = evidence;
    if (winner != 0) {
      SiteCandidate& w = candidates[winner - 1];
      note.kept = w.effect.get();
      selection.owned.push_back(w.effect);
      selection.terms = w.terms;
      selection.fit = std::move(w.fit);
      selection.heldout = std::move(w.heldout);
    } else {
      note.kept = effect;
    }
    out.push_back(std::move(note));
  }
  return out;
}

}  // namespace hexaglide
