// The plan's promise checked on synthesized machines: realized calibration errors match the
// predicted ones, and a D-optimal plan beats a random plan of the same size.
#include <gtest/gtest.h>

#include <Eigen/Cholesky>
#include <cmath>
#include <cstdio>
#include <random>

#include "hexaglide/commissioning/calibration_plan.hpp"
#include "hexaglide/commissioning/machine_simulation.hpp"
#include "hexaglide/diagnosis/calibration.hpp"
#include "hexaglide/study/paper_reference.hpp"

namespace hexaglide {
namespace {

struct Realized {
  double accuracy_mm = 0.0;  // RMS per coordinate over the evaluation poses, fitted vs real machine
  double chi2_per_dof = 0.0;  // identifiable part of the parameter error against the predicted covariance
  bool converged = false;
  int identifiable = 0;
};

// Runs a program on the machine, fits the geometry on it (as the diagnosis' calibration does) and
// compares with the truth.
Realized realize(const Geometry& nominal, const SynthesisTruth& truth, const std::vector<PlannedStop>& program,
                 const PlanPrediction& prediction, const std::vector<Pose>& evaluation, std::uint64_t seed) {
  std::vector<JointVector> q;
  for (const PlannedStop& s : program) q.push_back(s.q_mm);
  MachineRunOptions run;
  run.record_rotation = false;
  run.seed = seed;
  const Recording rec = run_machine(simulated_machine(truth), q, run);
  std::vector<Pose> nominal_poses;
  for (const RecordedStop& s : rec.stops) nominal_poses.push_back(*forward_kinematics(nominal, s.q_mm).pose);
  const EffectSignals signals = effect_signals(rec, nominal, nominal_poses, 10.0);
  CalibrationOptions options;
  options.rotation_weight_mm_per_rad = 0.0;
  CalibrationProblem problem = make_calibration_problem(nominal, rec, signals, options);
  std::vector<int> stops(rec.stops.size());
  for (size_t k = 0; k < stops.size(); ++k) stops[k] = static_cast<int>(k);
  analyse_identifiability(problem, stops);
  const CalibrationFit fit = fit_calibration(problem, {}, stops);

  Realized out;
  out.converged = fit.converged;
  out.identifiable = problem.identifiability.identifiable_count;
  JointVector off_fit, off_true;
  const Geometry fitted = perturbed_geometry(nominal, fit.model.geometry_delta, &off_fit);
  perturbed_geometry(nominal, truth.geometry_delta, &off_true);
  double sum = 0.0;
  int n = 0;
  for (const Pose& X : evaluation) {
    const JointVector qe = inverse_kinematics(nominal, X, false).q_mm;
    const FkResult a = forward_kinematics(fitted, qe + off_fit, X);
    const FkResult b = forward_kinematics(truth.geometry, qe + off_true, X);
    if (a.status != FkStatus::converged || b.status != FkStatus::converged) continue;
    sum += (a.pose->position_B_mm - b.pose->position_B_mm).squaredNorm();
    ++n;
  }
  out.accuracy_mm = std::sqrt(sum / (3.0 * n));
  const Eigen::VectorXd alpha_error = prediction.projection * (fit.model.geometry_delta - truth.geometry_delta);
  out.chi2_per_dof = alpha_error.dot(prediction.alpha_covariance.ldlt().solve(alpha_error)) / alpha_error.size();
  return out;
}

TEST(CalibrationPlanProof, RealizedErrorsMatchThePredictionAndBeatRandomPlans) {
  const Geometry nominal = paper_prototype();
  PlanOptions o;
  o.candidates = 400;
  o.stops = 40;
  const CalibrationPlan plan = plan_calibration(nominal, o);
  const std::vector<Pose> candidates = plan_candidates(nominal, o);
  const PlanPrediction planned = predict_plan(nominal, o, plan.program, candidates);
  EXPECT_NEAR(planned.predicted_accuracy_mm, plan.predicted_accuracy_mm, 1e-12);

  const int seeds = 20;
  double d_sq = 0, r_sq = 0, r_pred_sq = 0, d_chi2 = 0, r_chi2 = 0;
  std::mt19937_64 rng(11);
  for (int seed = 1; seed <= seeds; ++seed) {
    SynthesisOptions so;
    so.stops = 60;
    so.geometric_errors = paper_tolerances(StudySource::combined);
    so.seed = static_cast<std::uint64_t>(seed);
    const SynthesisTruth truth = synthesize_recording(nominal, so).truth;
    std::vector<int> index(candidates.size());
    for (size_t k = 0; k < index.size(); ++k) index[k] = static_cast<int>(k);
    std::shuffle(index.begin(), index.end(), rng);
    std::vector<PlannedStop> random_program;
    for (int k = 0; k < o.stops; ++k) {
      PlannedStop s;
      s.target = candidates[index[k]];
      s.q_mm = inverse_kinematics(nominal, s.target, true).q_mm;
      random_program.push_back(s);
    }
    time_and_direction(random_program, o);
    const PlanPrediction random_prediction = predict_plan(nominal, o, random_program, candidates);
    const Realized d = realize(nominal, truth, plan.program, planned, candidates, 100 + seed);
    const Realized r = realize(nominal, truth, random_program, random_prediction, candidates, 200 + seed);
    std::printf("seed %d: fits converged %d %d, identifiable %d %d\n", seed, d.converged, r.converged, d.identifiable, r.identifiable);
    std::printf("seed %d: D-optimal realized %.5f mm (predicted %.5f), chi2/dof %.2f; random realized %.5f mm "
                "(predicted %.5f), chi2/dof %.2f\n",
                seed, d.accuracy_mm, plan.predicted_accuracy_mm, d.chi2_per_dof, r.accuracy_mm,
                random_prediction.predicted_accuracy_mm, r.chi2_per_dof);
    d_sq += d.accuracy_mm * d.accuracy_mm;
    r_sq += r.accuracy_mm * r.accuracy_mm;
    r_pred_sq += random_prediction.predicted_accuracy_mm * random_prediction.predicted_accuracy_mm;
    d_chi2 += d.chi2_per_dof;
    r_chi2 += r.chi2_per_dof;
  }
  const double d_rms = std::sqrt(d_sq / seeds), r_rms = std::sqrt(r_sq / seeds), r_pred = std::sqrt(r_pred_sq / seeds);
  std::printf("N = %d, %d machines: D-optimal realized %.5f mm vs predicted %.5f (ratio %.2f), mean chi2/dof %.2f; "
              "random realized %.5f mm vs predicted %.5f (ratio %.2f), mean chi2/dof %.2f; random / D-optimal "
              "realized %.2f, predicted %.2f\n",
              o.stops, seeds, d_rms, plan.predicted_accuracy_mm, d_rms / plan.predicted_accuracy_mm, d_chi2 / seeds,
              r_rms, r_pred, r_rms / r_pred, r_chi2 / seeds, r_rms / d_rms, r_pred / plan.predicted_accuracy_mm);
  EXPECT_GT(d_rms / plan.predicted_accuracy_mm, 0.7);
  EXPECT_LT(d_rms / plan.predicted_accuracy_mm, 1.4);
  // The parameter errors against the predicted covariance (the linear one plus its nonlinear part,
  // PlanOptions::nonlinear_draws): χ²/dof over 20 machines × 51 identifiable directions has a
  // standard deviation of sqrt(2/1020) = 0.044 when the prediction is right. With the linear
  // prediction alone it was 1.86 (D-optimal) and 3.33 (random); now 1.04 and 1.12
  // (docs/commissioning.md).
  EXPECT_NEAR(d_chi2 / seeds, 1.0, 0.2);
  EXPECT_NEAR(r_chi2 / seeds, 1.0, 0.3);
  EXPECT_GT(r_rms, d_rms);
}

}  // namespace
}  // namespace hexaglide
