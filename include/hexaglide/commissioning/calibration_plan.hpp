// Which poses to measure, in which order: a D-optimal calibration plan and its predicted accuracy.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "hexaglide/kinematics/geometric_parameters.hpp"
#include "hexaglide/kinematics/kinematics.hpp"

namespace hexaglide {

struct PlanInstrument {
  bool full_pose = false;            // false: positions only (a laser tracker); true: pose
  double position_noise_mm = 0.005;  // 1σ per coordinate
  double rotation_noise_rad = 5e-5;  // 1σ per Euler angle (full_pose only)
};

// Candidate poses: uniform in a box about home (x, y ± half_range_xy_mm, z ± half_range_z_mm,
// each Euler angle ± half_range_rotation_rad), kept only if the nominal IK reaches them within the
// joint strokes.
struct PlanWorkspace {
  double half_range_xy_mm = 30.0;
  double half_range_z_mm = 40.0;
  double half_range_rotation_rad = 0.0523598775598;
};

// Effects a plan can make identifiable: "backlash", "lead_scale", "lead_periodic", "thermal_growth"
// (drift with running time). Each is planned on all six legs.
struct PlanOptions {
  PlanInstrument instrument;
  PlanWorkspace workspace;
  std::vector<std::string> effects;
  int stops = 0;           // measured stops chosen (reference repeats come on top); 0: the smallest
                           // N reaching target_accuracy_mm
  double target_accuracy_mm = 0.0;  // predicted RMS per coordinate after calibration; 0: none
  int max_stops = 400;     // the largest N searched for the target
  int candidates = 600;    // candidate poses drawn
  int exchange_passes = 1; // Fedorov exchange passes after the greedy selection
  int reference_every = 12;  // a reference stop (home) every k measured stops, and first and last,
                             // when backlash or thermal_growth is planned; 0: none
  int order_trials = 24;   // orderings tried for backlash/thermal identifiability
  double screw_lead_mm = 10.0;
  // Noise draws (antithetic pairs) of the nonlinear part of the predicted covariance: the fit's
  // errors along weakly identified directions are large enough that the model's curvature moves
  // the best-determined ones beyond the linear prediction. 0: linear prediction only.
  int nonlinear_draws = 100;
  double speed_mm_per_s = 20.0;  // the planned time of a stop: slowest joint's move + dwell
  double dwell_s = 8.0;
  std::uint64_t seed = 1;
};

// Literature's observability indices of the scaled, noise-weighted identification Jacobian A
// (m rows, p columns, singular values σ_1 ≥ … ≥ σ_p): Borm and Menq's O1 = (σ_1···σ_p)^(1/p)/√m,
// the condition number σ_1/σ_p, the minimum singular value σ_p (O3), and Nahvi and
// Hollerbach's noise amplification index σ_p²/σ_1 (O4).
struct ObservabilityIndices {
  double product_index_O1 = 0.0;
  double condition_number = 0.0;
  double min_singular_value = 0.0;
  double noise_amplification_index = 0.0;
  double log_det_information = 0.0;  // ln det(AᵀA): the D-criterion
  int rows = 0, parameters = 0;
};

struct PlannedStop {
  int index = 0;                     // position in the program (0-based)
  bool reference = false;            // a repeated reference stop (home)
  int candidate = -1;                // which candidate pose (-1 for a reference)
  Pose target;                       // nominal target pose
  JointVector q_mm = JointVector::Zero();  // commanded joints (nominal IK)
  JointVector direction = JointVector::Zero();  // sign of each joint's move into the stop (±1)
  double t_s = 0.0;                  // planned time since the start
};

struct PlannedParameter {
  std::string name;  // e.g. "bar_length_mm", "dead_band_mm"
  int leg = 0;       // 0-based
  double sigma = 0.0;  // predicted 1σ (units of the name); for geometric parameters the
                       // identifiable part
};

struct CalibrationPlan {
  std::vector<PlannedStop> program;  // in execution order
  int measured_stops = 0;            // N (chosen candidates)
  int reference_stops = 0;
  int identifiable_geometric = 0;    // directions of the 60 geometric parameters the plan fits
  int candidate_count = 0;           // reachable candidates
  ObservabilityIndices indices;      // of the final ordered plan, all parameters
  std::vector<PlannedParameter> parameters;  // 60 geometric, then effect coefficients
  double predicted_accuracy_mm = 0.0;  // RMS per coordinate of the position error over the candidates
  // Predicted accuracy of the greedy plan of each size N = first_curve_stops, ... (geometry and
  // joint-position effects), for the smallest N reaching a target.
  int first_curve_stops = 0;
  std::vector<double> accuracy_curve_mm;
  bool target_reached = false;
  int smallest_stops_for_target = 0;  // 0 if not reached within max_stops
  std::vector<std::string> effects;
  JointVector forward_approaches = JointVector::Zero();  // per leg: stops reached moving towards +q
  JointVector reverse_approaches = JointVector::Zero();
};

// Chooses the stops (greedy D-optimal on the scaled identification Jacobian, then Fedorov
// exchange), orders them (the ordering among order_trials that maximises the D-criterion with the
// backlash and thermal columns, whose value depends on the order) and inserts reference stops.
// Scales: geometric tolerances (geometric_parameter_scales), dead band 0.02 mm, lead scale 5e-4,
// periodic 0.008 mm, thermal drift 0.005 mm/h; rows divided by the instrument noise.
// Throws InvalidInput: "/effects/<k>" unknown or not plannable (compliance), "/stops" fewer than
// the parameters need or more than the candidates, "/workspace" when fewer than 2 candidates are
// reachable (an unreachable plan), "/instrument/..." noise not positive, ranges negative.
CalibrationPlan plan_calibration(const Geometry& nominal, const PlanOptions& options);

// The prediction for any given program (e.g. a random plan of the same size): indices, 1σ,
// predicted accuracy over `evaluation` poses, with the identifiable subspace of the program itself.
// The covariance is the linear one (AᵀA)⁻¹ at the nominal plus the second moment of what the model's
// nonlinearity adds to the least-squares error, by options.nonlinear_draws noise draws (seeded by
// options.seed); the observability indices are those of the linear A.
struct PlanPrediction {
  ObservabilityIndices indices;
  std::vector<PlannedParameter> parameters;
  double predicted_accuracy_mm = 0.0;
  int identifiable_geometric = 0;
  // θ = basis·α for the identifiable geometric directions (60 × r) and α = projection·θ; the
  // covariance of α (r × r) and of the effect coefficients (in their units).
  Eigen::MatrixXd basis, projection, alpha_covariance;
};
PlanPrediction predict_plan(const Geometry& nominal, const PlanOptions& options, const std::vector<PlannedStop>& program,
                            const std::vector<Pose>& evaluation);

// The candidate poses plan_calibration draws (reachable ones only), for comparisons.
std::vector<Pose> plan_candidates(const Geometry& nominal, const PlanOptions& options);

// Fills direction and t_s of a program from its order (home first, homed from below).
void time_and_direction(std::vector<PlannedStop>& program, const PlanOptions& options);

}  // namespace hexaglide
