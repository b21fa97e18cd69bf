#include "hexaglide/diagnosis/calibration.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "hexaglide/study/paper_reference.hpp"
#include "hexaglide/diagnosis/recording_synthesis.hpp"
#include "jacobian_check.hpp"
#include "hexaglide/units.hpp"

using namespace hexaglide;

namespace {

// A synthetic recording and everything a calibration problem refers to.
struct SyntheticCase {
  Geometry nominal = paper_prototype();
  SynthesizedRecording synthesized;
  std::vector<Pose> nominal_poses;
  EffectSignals signals;
  CalibrationProblem problem;
  std::vector<int> stops;

  explicit SyntheticCase(SynthesisOptions o, int threads = 1) {
    o.geometric_errors = paper_tolerances(StudySource::combined);
    synthesized = synthesize_recording(nominal, o);
    for (const RecordedStop& s : synthesized.recording.stops) nominal_poses.push_back(*forward_kinematics(nominal, s.q_mm).pose);
    signals = effect_signals(synthesized.recording, nominal, nominal_poses, o.screw_lead_mm);
    CalibrationOptions co;
    co.threads = threads;
    problem = make_calibration_problem(nominal, synthesized.recording, signals, co);
    problem.signals = &signals;
    for (int k = 1; k < o.stops; ++k) stops.push_back(k);  // stop 0: its direction of travel is unknown
  }
  SyntheticCase(const SyntheticCase&) = delete;
};

SynthesisOptions options(int stops, std::uint64_t seed, double noise_mm) {
  SynthesisOptions o;
  o.stops = stops;
  o.seed = seed;
  o.position_noise_mm = noise_mm;
  o.rotation_noise_rad = noise_mm / 100.0;
  return o;
}

}  // namespace

TEST(Calibration, ParameterNamesAndLegsFollowTheLayout) {
  EXPECT_EQ(geometric_parameter_name(2), "bar_length_mm");
  EXPECT_EQ(geometric_parameter_leg(2), 2);
  EXPECT_EQ(geometric_parameter_name(param::base_anchor + 3 * 4 + 2), "base_anchor_z_mm");
  EXPECT_EQ(geometric_parameter_leg(param::base_anchor + 3 * 4 + 2), 4);
  EXPECT_EQ(geometric_parameter_name(param::axis_tilt + 2 * 1 + 1), "axis_tilt_2_rad");
  EXPECT_EQ(geometric_parameter_name(param::platform_joint + 3 * 5), "platform_joint_x_mm");
  EXPECT_EQ(geometric_parameter_leg(param::platform_joint + 3 * 5), 5);
  EXPECT_EQ(geometric_parameter_name(param::joint_offset + 3), "joint_zero_offset_mm");
  const ParameterVector d = geometric_parameter_scales();
  EXPECT_EQ(d[0], 0.2);
  EXPECT_NEAR(d[param::axis_tilt], arcmin_to_rad(20.0), 1e-15);
}

TEST(Calibration, GeometryDeltaInvertsPerturbedGeometry) {
  ParameterVector theta;
  for (int i = 0; i < param::count; ++i) theta[i] = 1e-3 * std::sin(1.0 + i);
  JointVector offset;
  const Geometry g = perturbed_geometry(paper_prototype(), theta, &offset);
  // Rounding of the 236.5 mm bar length and the mm-sized anchors: ~1e-13.
  EXPECT_LT((geometry_delta_between(paper_prototype(), g, offset) - theta).cwiseAbs().maxCoeff(), 1e-12);
}

TEST(Calibration, JointZeroOffsetAndAnchorHeightCannotBeSeparatedOnVerticalAxes) {
  SyntheticCase s(options(200, 3, 0.005));
  const Identifiability& id = analyse_identifiability(s.problem, s.stops);
  EXPECT_EQ(id.identifiable_count, 54);
  ASSERT_EQ(id.unidentifiable.size(), 6u);
  for (int leg = 0; leg < kLegCount; ++leg) {
    const ParameterCombination& c = id.unidentifiable[leg];
    ASSERT_EQ(c.coefficients.size(), 2u) << c.description;
    EXPECT_EQ(c.coefficients[0].first, param::base_anchor + 3 * leg + 2);
    EXPECT_EQ(c.coefficients[1].first, param::joint_offset + leg);
    EXPECT_NEAR(c.coefficients[0].second, 1.0, 1e-9);
    EXPECT_NEAR(c.coefficients[1].second, -1.0, 1e-6);
    EXPECT_EQ(c.description, "leg " + std::to_string(leg + 1) + ": base_anchor_z_mm - joint_zero_offset_mm");
  }
  EXPECT_GT(id.condition_number, 1.0);
  EXPECT_LT(id.condition_number, 1e6);
  EXPECT_GT(id.observability_index, 0.0);
  EXPECT_EQ(id.basis.rows(), 60);
  EXPECT_EQ(id.basis.cols(), 54);
  EXPECT_LT((id.projection * id.basis - Eigen::MatrixXd::Identity(54, 54)).norm(), 1e-9);
}

TEST(Calibration, WithoutRotationThePlatformFrameOrientationIsNotIdentifiable) {
  SynthesisOptions o = options(200, 3, 0.005);
  o.record_rotation = false;
  SyntheticCase s(o);
  const Identifiability& id = analyse_identifiability(s.problem, s.stops);
  EXPECT_EQ(id.identifiable_count, 51);
  ASSERT_EQ(id.unidentifiable.size(), 9u);
  for (size_t k = 6; k < 9; ++k) {
    EXPECT_EQ(id.unidentifiable[k].description.rfind("platform frame orientation", 0), 0u) << id.unidentifiable[k].description;
    for (const auto& [index, coefficient] : id.unidentifiable[k].coefficients) {
      EXPECT_GE(index, param::platform_joint) << id.unidentifiable[k].description;
      EXPECT_LT(index, param::joint_offset) << id.unidentifiable[k].description;
    }
  }
}

TEST(Calibration, NoiseFreeRecordingIsReproducedExactly) {
  SyntheticCase s(options(150, 5, 0.0));
  analyse_identifiability(s.problem, s.stops);
  const CalibrationFit fit = fit_calibration(s.problem, {}, s.stops);
  EXPECT_TRUE(fit.converged);
  EXPECT_EQ(fit.failed_stops, 0);
  EXPECT_LT(std::sqrt(fit.rss_position_mm2 / fit.position_residuals), 1e-8);
  // Identifiable quantities match the truth: bar lengths, tilts, and where each joint sits at
  // q = 0 (anchor plus zero offset along the axis; not the two apart).
  const ParameterVector& truth = s.synthesized.truth.geometry_delta;
  const ParameterVector& fitted = fit.model.geometry_delta;
  JointVector fitted_zero;
  const Geometry g = perturbed_geometry(s.nominal, fitted, &fitted_zero);
  const Geometry& t = s.synthesized.truth.geometry;
  for (int i = 0; i < kLegCount; ++i) {
    EXPECT_NEAR(fitted[param::bar_length + i], truth[param::bar_length + i], 1e-7) << "leg " << i;
    const Vector3 joint_fitted = g.legs[i].base_anchor_B_mm + fitted_zero[i] * g.legs[i].axis_B;
    const Vector3 joint_true = t.legs[i].base_anchor_B_mm + truth[param::joint_offset + i] * t.legs[i].axis_B;
    EXPECT_LT((joint_fitted - joint_true).norm(), 1e-7) << "leg " << i;
    EXPECT_NEAR(fitted[param::axis_tilt + 2 * i], truth[param::axis_tilt + 2 * i], 1e-8);
    EXPECT_LT((g.legs[i].platform_joint_P_mm - t.legs[i].platform_joint_P_mm).norm(), 1e-7);
  }
}

TEST(Calibration, EffectCoefficientsAreRecoveredWithHonestUncertainty) {
  SynthesisOptions o = options(400, 8, 0.005);
  o.effects.push_back({"backlash", {1}, 0.02});
  SyntheticCase s(o);
  analyse_identifiability(s.problem, s.stops);
  const CalibrationFit fit = fit_calibration(s.problem, {{find_physics_effect("backlash"), 1}}, s.stops);
  ASSERT_EQ(fit.model.coefficients.size(), 1);
  const double sigma = std::sqrt(fit.coefficient_covariance(0, 0));
  EXPECT_GT(sigma, 1e-5);
  EXPECT_LT(sigma, 1e-3);
  EXPECT_LT(std::abs(fit.model.coefficients[0] - 0.02), 4.0 * sigma);
  EXPECT_NEAR(fit.residual_sigma_mm, 0.005, 0.001);
  EXPECT_EQ(fit.parameter_count, 55);
  // The free coefficient lowers BIC against the geometry alone.
  const CalibrationFit geometry_only = fit_calibration(s.problem, {}, s.stops);
  EXPECT_LT(fit.information_criterion, geometry_only.information_criterion - 100.0);
}

TEST(Calibration, FitJacobianMatchesFiniteDifferences) {
  SynthesisOptions o = options(40, 9, 0.005);
  o.effects.push_back({"lead_periodic", {3}, 0.01});
  SyntheticCase s(o);
  analyse_identifiability(s.problem, s.stops);
  const std::vector<EffectTerm> terms = {{find_physics_effect("lead_periodic"), 3}, {find_physics_effect("backlash"), 0}};
  const CalibrationFit fit = fit_calibration(s.problem, terms, s.stops);
  const Eigen::MatrixXd& B = s.problem.identifiability.basis;
  const int n_alpha = static_cast<int>(B.cols());
  const double w_rot = s.problem.options.rotation_weight_mm_per_rad;
  // Weighted prediction at the rows of the fit, for a step δ in [α; β].
  auto prediction = [&](const Eigen::VectorXd& delta) {
    CalibratedModel m = fit.model;
    m.geometry_delta += B * delta.head(n_alpha);
    m.coefficients += delta.tail(m.coefficients.size());
    const ModelEvaluation e = evaluate_model(s.problem, m, s.stops);
    Eigen::VectorXd out(fit.rows.size());
    for (size_t row = 0; row < fit.rows.size(); ++row) {
      const auto [stop, c] = fit.rows[row];
      const int j = stop - s.stops.front();
      const double w = c < 3 ? 1.0 : w_rot;
      out[row] = -w * e.residual[j][c];  // prediction = measured − residual
    }
    return out;
  };
  // Step 1e-4 tolerance units (FK converges to 1e-12 mm, so smaller steps drown in its noise).
  EXPECT_TRUE(test::matches_finite_differences(fit.weighted_jacobian, prediction, 1e-4, 1e-8, 1e-6));
}

TEST(Calibration, AFitLeavesEveryStopsFkSeedWhereItWas) {
  // The seeds are the FK's initial guesses; a fit (its trial models included) and an evaluation of
  // a model far off leave them as they were, so that no model's FK starts from another model's
  // solution (which can sit on another assembly branch).
  SyntheticCase s(options(120, 7, 0.005));
  const std::vector<Pose> seeds = s.problem.warm_start;
  const CalibrationFit fit = fit_calibration(s.problem, {}, s.stops);
  CalibratedModel far = fit.model;
  for (int i = 0; i < kLegCount; ++i) far.geometry_delta[param::bar_length + i] += 20.0 * (i % 2 ? 1.0 : -1.0);
  (void)evaluate_model(s.problem, far, s.stops);
  ASSERT_EQ(s.problem.warm_start.size(), seeds.size());
  for (size_t k = 0; k < seeds.size(); ++k) {
    EXPECT_EQ(s.problem.warm_start[k].position_B_mm, seeds[k].position_B_mm) << "stop " << k;
  }
  // And the fit's evaluation is the same before and after the far model's.
  const ModelEvaluation again = evaluate_model(s.problem, fit.model, s.stops);
  SyntheticCase fresh(options(120, 7, 0.005));
  const ModelEvaluation first = evaluate_model(fresh.problem, fit.model, fresh.stops);
  EXPECT_NEAR(again.position_rms_mm, first.position_rms_mm, 1e-12);
}

TEST(Calibration, ResultsDoNotDependOnTheThreadCount) {
  SynthesisOptions o = options(300, 10, 0.005);
  o.effects.push_back({"compliance", {4}, 4e-4});
  SyntheticCase one(o, 1), two(o, 2);
  analyse_identifiability(one.problem, one.stops);
  analyse_identifiability(two.problem, two.stops);
  const std::vector<EffectTerm> terms = {{find_physics_effect("compliance"), 4}};
  const CalibrationFit a = fit_calibration(one.problem, terms, one.stops);
  const CalibrationFit b = fit_calibration(two.problem, terms, two.stops);
  EXPECT_EQ(a.model.coefficients[0], b.model.coefficients[0]);
  EXPECT_EQ(a.model.geometry_delta, b.model.geometry_delta);
  EXPECT_EQ(a.information_criterion, b.information_criterion);
}

TEST(Calibration, InformationCriterionIsTwoGroupGaussianBic) {
  const double bic = information_criterion(2.0, 100, 3e-6, 50, 7);
  EXPECT_NEAR(bic, 100 * std::log(0.02) + 50 * std::log(6e-8) + 7 * std::log(150.0), 1e-9);
  EXPECT_NEAR(information_criterion(2.0, 100, 0.0, 0, 7), 100 * std::log(0.02) + 7 * std::log(100.0), 1e-9);
}

TEST(Calibration, ModelJointTravelAddsZeroOffsetAndEffects) {
  SyntheticCase s(options(3, 1, 0.0));
  CalibratedModel m;
  m.geometry_delta[param::joint_offset + 2] = 0.05;
  m.terms = {{find_physics_effect("lead_scale"), 2}};
  m.coefficients = Eigen::VectorXd::Constant(1, 1e-3);
  const JointVector q = model_joint_travel(m, s.signals, 1);
  const JointVector q_cmd = s.synthesized.recording.stops[1].q_mm;
  EXPECT_NEAR(q[2], q_cmd[2] + 0.05 + 1e-3 * q_cmd[2], 1e-15);
  EXPECT_EQ(q[1], q_cmd[1]);
  EXPECT_EQ(m.coefficient_count(), 1);
}
