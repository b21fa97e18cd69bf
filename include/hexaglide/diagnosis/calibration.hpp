// Geometric calibration from a recording, jointly with physics effects: identifiability and fit.
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

#include "hexaglide/kinematics/geometric_parameters.hpp"
#include "hexaglide/diagnosis/physics_effects.hpp"

namespace hexaglide {

// One physics effect acting on one leg (0-based; −1 for an effect whose site is not one leg):
// a term of a calibrated model.
struct EffectTerm {
  const PhysicsEffect* effect = nullptr;
  int leg = 0;
};

// The change of the predicted measurement (x, y, z mm, rx, ry, rz rad) per coefficient of a term
// at a stop, to first order: joint sites through J_x_q (the joint-offset columns of J_x_params),
// pose sites through PhysicsEffect::pose_basis. 6 × parameters_per_leg().
Eigen::Matrix<double, 6, Eigen::Dynamic> term_pose_columns(const EffectTerm& term, const EffectSignals& signals,
                                                            int stop, const ParameterJacobian& J_x_params);

// A model of the real machine: geometric deviations θ from the nominal geometry plus effect terms
// with their coefficients β (concatenated in term order, each term's parameters_per_leg()).
struct CalibratedModel {
  ParameterVector geometry_delta = ParameterVector::Zero();
  std::vector<EffectTerm> terms;
  Eigen::VectorXd coefficients;
  // Effects made for this model (a fitted constant, a discovered term) that terms point to.
  std::vector<std::shared_ptr<const PhysicsEffect>> owned;

  int coefficient_count() const;
  int first_coefficient(size_t term) const;  // index of the term's first coefficient
};

// The joint travel (mm) the model says the machine really has at a stop:
// q_commanded + δq_zero_offset + Σ_terms δq_effect (terms at joint sites).
JointVector model_joint_travel(const CalibratedModel& model, const EffectSignals& signals, int stop);

// Typical sizes of the geometric parameters (bar 0.2 mm, anchor 0.1 mm, axis tilt 20 arcmin in
// rad, platform joint 0.1 mm, joint zero 0.1 mm): the Jacobian's columns are scaled by them, so
// that singular values compare deviations of a tolerance's size with each other.
ParameterVector geometric_parameter_scales();
// "bar_length_mm", "base_anchor_z_mm", "axis_tilt_1_rad", "platform_joint_x_mm",
// "joint_zero_offset_mm", ... for parameter index 0..59 (without the leg), and its 0-based leg.
std::string geometric_parameter_name(int index);
int geometric_parameter_leg(int index);

// θ such that perturbed_geometry(nominal, θ) reproduces `real` (axis tilts from the directions:
// t = (s_real·e) / (s_real·s_nominal)), with the joint zero offsets (mm) in its last six entries.
ParameterVector geometry_delta_between(const Geometry& nominal, const Geometry& real,
                                       const JointVector& joint_offset_mm);

struct CalibrationOptions {
  // Rotation residuals (rad) are multiplied by this to weigh them against position residuals (mm):
  // σ_position / σ_rotation of the instrument.
  double rotation_weight_mm_per_rad = 100.0;
  // A direction of the scaled parameter space whose singular value is below this fraction of the
  // largest one cannot be separated by the data; it is reported and not fitted.
  double relative_singular_threshold = 1e-6;
  int max_iterations = 30;
  int threads = 1;  // 0: all cores. Results do not depend on it.
  FkOptions fk;
};

// A combination of geometric parameters that moves no measurement (to first order): changing the
// parameters by the coefficients together leaves every measured stop where it was.
struct ParameterCombination {
  std::vector<std::pair<int, double>> coefficients;  // (parameter index, coefficient)
  std::string description;  // e.g. "leg 2: base_anchor_z_mm - joint_zero_offset_mm"
};

struct Identifiability {
  int parameter_count = param::count;
  int identifiable_count = 0;
  // Singular values of the weighted, scaled Jacobian (mm of measurement change per tolerance-sized
  // parameter change, summed over the stops), descending, all 60.
  Eigen::VectorXd singular_values;
  double condition_number = 0.0;     // σ_max / σ_min over the identifiable directions
  double observability_index = 0.0;  // (σ_1···σ_r)^(1/r) / sqrt(residual count) (Borm and Menq's O1)
  // θ = basis·α with α the identifiable coordinates (60 × r), and α = projection·θ (r × 60).
  Eigen::MatrixXd basis;
  Eigen::MatrixXd projection;
  std::vector<ParameterCombination> unidentifiable;
};

// Everything a fit of one recording reads. warm_start holds, per stop, the FK's initial guess
// (diagnose: the commanded pose). Fits never overwrite it with a model's solution: a trial model far
// off (one LM rejects, a candidate screened) can have its FK solution on another assembly branch,
// and every later model's FK seeded there converges to that branch, predicting the stop millimetres
// off. Seeded at the commanded pose, FK finds the branch the machine is on.
struct CalibrationProblem {
  const Geometry* nominal = nullptr;
  const Recording* recording = nullptr;
  const EffectSignals* signals = nullptr;
  CalibrationOptions options;
  Identifiability identifiability;  // set by analyse_identifiability (empty basis: all 60 fitted)
  std::vector<Pose> warm_start;
};

CalibrationProblem make_calibration_problem(const Geometry& nominal, const Recording& recording,
                                            const EffectSignals& signals, const CalibrationOptions& options);

// The model's prediction of the given stops: FK of model_joint_travel on the model's geometry.
struct ModelEvaluation {
  std::vector<int> stops;
  std::vector<Pose> predicted;  // per entry of stops (the warm start where FK failed)
  std::vector<Vector6> residual;  // measured − predicted (rotations wrapped to ±π); unmeasured: 0
  std::vector<bool> ok;           // FK converged
  std::vector<double> position_squared_error_mm2;  // dx² + dy² + dz² per stop (0 if not measured)
  // drx² + dry² + drz² per stop (rad², 0 if not measured), and the position and rotation error
  // together, dx² + dy² + dz² + w²·(drx² + dry² + drz²) with w the problem's rotation weight
  // (mm/rad): the error the selection judges held-out stops by.
  std::vector<double> rotation_squared_error_rad2;
  std::vector<double> weighted_squared_error_mm2;
  int failed = 0;
  int position_stops = 0;
  double position_rms_mm = 0.0;  // RMS per coordinate over stops whose position was measured
  int rotation_coordinates = 0;
  double rotation_rms_rad = 0.0;  // RMS per rotation component over the measured ones (0 if none)
  double weighted_rms_mm = 0.0;   // RMS per coordinate of the weighted error above
};

ModelEvaluation evaluate_model(CalibrationProblem& problem, const CalibratedModel& model,
                               const std::vector<int>& stops);

// SVD of the scaled, weighted Jacobian of the measurements over `stops` at the given model
// (usually the nominal). Stores the result in problem.identifiability and returns it.
const Identifiability& analyse_identifiability(CalibrationProblem& problem, const std::vector<int>& stops,
                                               const CalibratedModel& at = {});

struct CalibrationFit {
  CalibratedModel model;
  bool converged = false;
  int iterations = 0;
  int failed_stops = 0;  // stops whose FK did not converge at the solution (left out)
  double rss_position_mm2 = 0.0;
  double rss_rotation_rad2 = 0.0;
  int position_residuals = 0;
  int rotation_residuals = 0;
  int parameter_count = 0;  // identifiable geometric directions + effect coefficients
  // BIC = n_p·ln(RSS_p/n_p) + n_r·ln(RSS_r/n_r) + k·ln(n_p + n_r) (position and rotation
  // residuals as two groups, each with its own variance).
  double information_criterion = 0.0;
  double residual_sigma_mm = 0.0;  // sqrt(weighted RSS / (n − k))
  ParameterVector geometry_std = ParameterVector::Zero();  // 1σ, within the identifiable subspace
  Eigen::MatrixXd coefficient_covariance;                  // of model.coefficients
  // The weighted Jacobian (∂prediction/∂[α; β]) and weighted residual at the solution, the
  // (stop, component) of every row, and per stop ∂pose/∂q (the joint-offset columns of
  // J_x_params): what a candidate term's columns are built from.
  Eigen::MatrixXd weighted_jacobian;
  Eigen::VectorXd weighted_residual;
  std::vector<std::pair<int, int>> rows;
  std::vector<int> stops;
  std::vector<Matrix6> J_x_q;  // per entry of stops
  std::vector<ParameterJacobian> J_x_params;  // per entry of stops (zero where FK failed)
};

// Levenberg–Marquardt on the measured pose components of `stops` over the identifiable geometric
// directions and the coefficients of `terms`, from `start` (its θ projected onto the identifiable
// subspace; coefficients of terms not in start begin at 0).
CalibrationFit fit_calibration(CalibrationProblem& problem, const std::vector<EffectTerm>& terms,
                               const std::vector<int>& stops, const CalibratedModel& start = {});

// BIC as in CalibrationFit from the residual sums.
double information_criterion(double rss_position_mm2, int position_residuals, double rss_rotation_rad2,
                             int rotation_residuals, int parameter_count);

}  // namespace hexaglide
