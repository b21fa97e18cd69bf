// The measurement noise floor of a recording, estimated without the fit it is used to judge.
#pragma once

#include <limits>
#include <string>
#include <vector>

#include "hexaglide/diagnosis/recording.hpp"

namespace hexaglide {

struct NoiseFloorOptions {
  // The instrument's declared 1σ per position coordinate (mm); 0: not declared.
  double declared_position_mm = 0.0;
  // Neighbours of each stop in the difference estimator (nearest in joint travel and time).
  int neighbours = 4;
  // Repeated stops (the same commanded joints within this, mm) give a floor when their pooled
  // degrees of freedom reach min_repeated_dof.
  double repeat_tolerance_mm = 1e-4;
  int min_repeated_dof = 30;
};

// How each estimate was obtained; NaN where an estimator had nothing to work on.
struct NoiseFloor {
  double position_mm = 0.0;  // the floor used: 1σ per position coordinate
  std::string method;        // "declared", "repeated_stops" or "difference"
  double declared_mm = 0.0;        // NaN if not declared
  double repeated_stops_mm = 0.0;  // pooled within-group σ of repeated stops; NaN if too few
  int repeated_groups = 0;
  int repeated_dof = 0;
  double difference_mm = 0.0;  // pseudo-residual estimate; NaN if it could not be formed
  int difference_stops = 0;
  // The same estimate on the final model's residual (NaN until set by refine_noise_floor).
  double difference_final_mm = std::numeric_limits<double>::quiet_NaN();
  std::string text;  // one sentence: the floor and how it was obtained
  // The rotation floor, 1σ per rotation component (deg), where the recording measured rotations
  // (NaN otherwise): repeated stops if they have min_repeated_dof, else the difference estimate on
  // the geometry-only rotation residual, lowered by the final model's as for the position.
  double rotation_deg = std::numeric_limits<double>::quiet_NaN();
  std::string rotation_method;  // "repeated_stops" or "difference" (empty: not measured)
  double rotation_repeated_stops_deg = std::numeric_limits<double>::quiet_NaN();
  double rotation_difference_deg = std::numeric_limits<double>::quiet_NaN();
  double rotation_difference_final_deg = std::numeric_limits<double>::quiet_NaN();
};

// Difference-based estimate (Gasser–Sen–Jennings pseudo-residuals on nearest neighbours): with
// r the position residual of the recording against a smooth model (the geometric calibration:
// what remains is noise plus whatever smooth function of joint travel and time the model misses),
// each stop's pseudo-residual is e = r − mean(r over its k nearest stops in the metric
// |Δq|²/L_q² + (Δt/L_t)²) (L: the spans), and σ² = median(e²) / (0.4549·(1 + 1/k)) per
// coordinate, pooled over x, y, z (the median keeps it from chasing local structure). The
// residual must come from a model whose prediction is smooth in q and t; `residual` is per
// stop (x, y, z mm), `valid` where the position was measured and the prediction converged.
double difference_noise_estimate(const std::vector<JointVector>& q_mm, const std::vector<double>& time_s,
                                 const std::vector<Vector3>& residual, const std::vector<bool>& valid,
                                 int neighbours, int* used = nullptr);

// Pooled within-group standard deviation of the measured positions of stops that repeat the
// same commanded joints (within tolerance_mm) and the same direction of travel per leg;
// NaN with no repeats. groups/dof: how many groups and pooled degrees of freedom.
// first_component: 0 for the position (mm), 3 for the rotation (rad) components.
double repeated_stops_noise_estimate(const Recording& recording, const MotionHistory& history,
                                     double tolerance_mm, int* groups = nullptr, int* dof = nullptr,
                                     int first_component = 0);

// Every estimate, and the floor chosen from them: declared if declared, else repeated stops if
// they have min_repeated_dof, else the difference estimate. Throws InvalidInput
// ("/measurement_noise_mm") for a negative or non-finite declared noise.
NoiseFloor estimate_noise_floor(const Recording& recording, const MotionHistory& history,
                                const std::vector<Vector3>& smooth_model_residual, const std::vector<bool>& valid,
                                const NoiseFloorOptions& options = {});

// With the difference method, the floor becomes the smaller of the estimates on the geometry-only
// and on the final model's residual (structure a model leaves can only inflate a difference
// estimate, never lower it); the text says which.
void refine_noise_floor(NoiseFloor& floor, const Recording& recording, const std::vector<Vector3>& final_residual,
                        const std::vector<bool>& valid, const NoiseFloorOptions& options = {});

// The rotation floor (NoiseFloor::rotation_*) from the rotation residual (rx, ry, rz rad) of the
// geometry-only model, `valid` where the rotation was measured and the prediction converged.
void estimate_rotation_noise_floor(NoiseFloor& floor, const Recording& recording, const MotionHistory& history,
                                   const std::vector<Vector3>& rotation_residual_rad, const std::vector<bool>& valid,
                                   const NoiseFloorOptions& options = {});
// As refine_noise_floor, for the rotation floor with the final model's rotation residual (rad).
void refine_rotation_noise_floor(NoiseFloor& floor, const Recording& recording,
                                 const std::vector<Vector3>& final_rotation_residual_rad, const std::vector<bool>& valid,
                                 const NoiseFloorOptions& options = {});

// The one rule for a declared noise: finite and ≥ 0 (0: not declared).
void validate_measurement_noise(double measurement_noise_mm, const std::string& pointer = "/measurement_noise_mm");

}  // namespace hexaglide
