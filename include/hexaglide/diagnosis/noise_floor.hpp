// The measurement noise floor of a recording, estimated without the fit it is used to judge.
#pragma once

#include <limits>
#include <string>
#include <vector>

#include "hexaglide/diagnosis/recording.hpp"

namespace hexaglide {

// What a stop may share with the stops it is differenced with: each pairing below keeps the
// neighbours alike in some of these, so that the structure that depends on them cancels.
struct DifferenceSignals {
  std::vector<JointVector> q_mm;       // commanded joint travel per stop
  std::vector<double> time_s;          // per stop; empty if the recording has no time
  std::vector<JointVector> direction;  // per leg the sign of the last move (MotionHistory); empty: unknown
  // The sign of each component of the commanded pose's change into the stop (x, y, z, rx, ry, rz;
  // +1, −1, 0 for the first stop or no change); empty: unknown.
  std::vector<Vector6> pose_move_sign;
  // The commanded pose's components per stop (x, y, z mm, rx, ry, rz rad); empty: unknown.
  std::vector<Vector6> pose;
  // The commanded pose's last move into each stop, pose(k − 1) − pose(k) (0 for the first stop);
  // empty: unknown.
  std::vector<Vector6> last_move;
  // Every covariate column (load_N, temp_C, ...), each with a value per stop.
  std::vector<Covariate> covariates;
};

// The pairing signals of a recording: joints, time, directions of travel, and the signs of the
// commanded pose moves from nominal_poses (the commanded joints' FK; empty: not used).
DifferenceSignals difference_signals(const Recording& recording, const MotionHistory& history,
                                     const std::vector<Vector6>& nominal_pose_components = {});

// One difference estimate: a pairing of the stops and the σ it gives.
struct DifferenceCandidate {
  // "time" (each stop with the stops before and after it in time), "leg<i>_travel" (with the
  // stops next to it in leg i's travel among those that reached their position moving the same
  // way on leg i), "leg_directions" (the nearest stop in joint travel and time among those with
  // the same direction of travel on every leg), "pose_move_signs" (likewise among those whose
  // commanded pose moved with the same signs), "joint_and_time" (the mean of the 4 nearest
  // stops in joint travel and time: the estimator of issue 12 round 1), "all_signals" (the
  // nearest stop in a standardised space of every recorded signal at once — joints, time, each
  // leg's direction, the pose-move signs, every covariate — with each signal's distance weighted
  // by how much a pair's disagreement on it inflates the pair's difference: see
  // robust_difference_noise_estimate), "pose_<c>" (with the stops before and after it in the
  // commanded pose component c: structure of that component alone cancels, however fast it
  // varies along the others — a cyclic error of the instrument's distance meter along x),
  // "covariate_<name>" (likewise along one covariate), "last_move" (each stop against a local
  // least-squares fit over its neighbours in time — in stop order without time — on a constant,
  // the commanded last move's components and each of them times the time from the stop, the fit's
  // residual at the stop scaled by 1/sqrt(1 − h), h its leverage: a reading that keeps a part of
  // the last move, even one that changes smoothly with time, cancels; pairs near in joint space
  // and time still differ in their last move, so every other pairing keeps it).
  std::string pairing;
  double sigma = std::numeric_limits<double>::quiet_NaN();  // 1σ per component, the residual's units
  double standard_error = std::numeric_limits<double>::quiet_NaN();
  int pseudo_residuals = 0;  // stops that got a pseudo-residual
  // "all_signals" only (NaN otherwise): how much structure the pairs' remaining disagreement on
  // the signals can have added to sigma (the residual's units): sigma − sqrt(sigma² − b²), b² the
  // mean over the pairs of Σ_j β_j·Δ_j² (see robust_difference_noise_estimate). A floor this much
  // lower is as consistent with the recording as sigma itself.
  double bias_bound = std::numeric_limits<double>::quiet_NaN();
  // "all_signals" only: the signals in the order of their weights, the heaviest first, with the
  // weight (relative to a signal that does not predict the difference: 1).
  std::vector<std::pair<std::string, double>> signal_weights;
  // What a difference estimator cannot see is structure that varies as fast as its pairs are far
  // apart; what it can see is whether its estimate grows with the spacing. The orderings (time,
  // leg travel, pose, covariate): the same pseudo-residuals with the second neighbours either side
  // (twice the spacing; under noise the same σ, under a smooth effect the interpolation error
  // grows 16-fold) and spacing_z = (that σ − sigma)/hypot of their standard errors. The last-move
  // pairing likewise with twice the window. The all-signal pairing: spacing_z = bias_bound /
  // standard_error. NaN for the other pairings.
  double sigma_double_spacing = std::numeric_limits<double>::quiet_NaN();
  double spacing_z = std::numeric_limits<double>::quiet_NaN();
};

struct DifferenceEstimate {
  double sigma = std::numeric_limits<double>::quiet_NaN();  // NaN if no pairing was well determined
  double standard_error = std::numeric_limits<double>::quiet_NaN();
  std::string pairing;  // the smallest well-determined pairing, which gave sigma
  // The bias bound of the all-signal pairing (DifferenceCandidate::bias_bound; NaN without it).
  double bias_bound = std::numeric_limits<double>::quiet_NaN();
  // The well-determined pairings within consistent_z standard errors of the smallest, the smallest
  // first: every pairing on a recording without structure, the ones that cancel it on one with.
  std::vector<std::string> consistent;
  // The smallest pairing's spacing_z, and whether it exceeds DifferenceOptions::inflated_z: its
  // pairs are far enough apart for the structure to differ between them, so the floor may be
  // inflated by structure (the verdict cannot be "explained" on it).
  double spacing_z = std::numeric_limits<double>::quiet_NaN();
  bool may_be_inflated = false;
  int stops = 0;  // pseudo-residuals of the smallest pairing
  std::vector<DifferenceCandidate> candidates;
};

struct DifferenceOptions {
  // A pairing is well determined when it gives at least this many pseudo-residuals.
  int min_pseudo_residuals = 60;
  // Pairings within this many standard errors of their difference from the smallest are
  // reported as consistent with it.
  double consistent_z = 2.0;
  // The floor may be inflated when the smallest pairing's spacing_z exceeds this (one-sided; a
  // false alarm on pure noise about once in a thousand recordings).
  double inflated_z = 3.0;
};

struct NoiseFloorOptions {
  // The instrument's declared 1σ per position coordinate (mm); 0: not declared.
  double declared_position_mm = 0.0;
  // Repeated stops (the same commanded joints within this, mm) give a floor when their pooled
  // degrees of freedom reach min_repeated_dof.
  double repeat_tolerance_mm = 1e-4;
  int min_repeated_dof = 30;
  DifferenceOptions difference;
};

// Robust difference estimate of the noise (per component of `residual`, pooled over its three):
// every pairing of DifferenceCandidate is formed; each gives σ² from its pseudo-residuals e (the
// residual minus the linear interpolation of its two neighbours along the pairing's ordering, as
// Gasser, Sroka & Jennings-Steinmetz, or minus one neighbour or the mean of k, each scaled to unit
// variance under pure noise) as the 10 %-trimmed mean of e² over the trimmed mean of χ²₁ (0.623),
// and a standard error 0.80·σ·sqrt(2/(3N)) (the trimmed mean's asymptotic variance, doubled for the
// overlap of neighbouring pseudo-residuals). Structure that a pairing does not cancel can only
// inflate its estimate, so the floor is the smallest well-determined one (on a recording without
// structure the smallest of up to nineteen correlated estimates: a few per cent low). Under a smooth effect
// f of the pairing's signal, a three-point pseudo-residual keeps (h₋·h₊/2)·f''/sqrt(a² + b² + 1) of
// it (h: the spacings to the two neighbours), so σ² grows by about the mean square of that.
// The general principle behind the pairings: an effect that is a function f of the recorded
// signals cancels in a difference only where the pair agrees on the signals f depends on; for a
// smooth f the pair's half squared difference keeps about Σ_j (∂f/∂s_j)²·Δs_j²/2. The all-signal
// pairing measures that directly: it pairs each stop with its nearest in a standardised space of
// every signal (uniform weights), regresses the pairs' e² on their squared disagreements Δ_j²
// (an empirical variogram: β_j estimates (∂f/∂s_j)²/2 and the intercept σ²), weights each signal
// by 1 + 50·max(0, β_j)/intercept and pairs again; a residual that depends on load is then paired
// on load, one that depends on direction × load on both. b² = mean over the final pairs of
// Σ_j max(0, β_j)·Δ_j² (refitted on them) bounds what the pairing leaves of f.
DifferenceEstimate robust_difference_noise_estimate(const DifferenceSignals& signals, const std::vector<Vector3>& residual,
                                                    const std::vector<bool>& valid, const DifferenceOptions& options = {});

// How each estimate was obtained; NaN where an estimator had nothing to work on.
struct NoiseFloor {
  double position_mm = 0.0;  // the floor used: 1σ per position coordinate
  std::string method;        // "declared", "repeated_stops" or "difference"
  double declared_mm = 0.0;        // NaN if not declared
  double repeated_stops_mm = 0.0;  // pooled within-group σ of repeated stops; NaN if too few
  int repeated_groups = 0;
  int repeated_dof = 0;
  double difference_mm = 0.0;  // robust difference estimate; NaN if it could not be formed
  int difference_stops = 0;
  std::string difference_pairing;  // the pairing that gave difference_mm (DifferenceEstimate::pairing)
  double difference_standard_error_mm = std::numeric_limits<double>::quiet_NaN();
  // How much structure the all-signal pairing may have left in its estimate (mm; NaN without it).
  double difference_bias_bound_mm = std::numeric_limits<double>::quiet_NaN();
  // The floor's pairing grows with its spacing (DifferenceEstimate::may_be_inflated), with z; only
  // with the difference method.
  bool difference_may_be_inflated = false;
  double difference_spacing_z = std::numeric_limits<double>::quiet_NaN();
  std::vector<DifferenceCandidate> difference_candidates;  // every pairing, on the geometry-only residual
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
  std::string rotation_difference_pairing;
  double rotation_difference_standard_error_deg = std::numeric_limits<double>::quiet_NaN();
  double rotation_difference_final_deg = std::numeric_limits<double>::quiet_NaN();
};

// The classic nearest-neighbour estimate (issue 12, round 1; the pairing "joint_and_time" of
// robust_difference_noise_estimate): with r the position residual against a smooth model, each
// stop's pseudo-residual is e = (r − mean(r over its k nearest stops in the metric
// |Δq|²/L_q² + (Δt/L_t)², L: the spans))/sqrt(1 + 1/k), σ² from e² as above (trimmed mean), pooled
// over x, y, z. `residual` is per stop (x, y, z mm), `valid` where the position was measured and
// the prediction converged; NaN with fewer than k + 2 valid stops.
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
// they have min_repeated_dof, else the robust difference estimate on the pairing signals of the
// recording (nominal_pose_components: the commanded poses, for the pose-move signs; may be empty).
// Throws InvalidInput ("/measurement_noise_mm") for a negative or non-finite declared noise.
NoiseFloor estimate_noise_floor(const Recording& recording, const MotionHistory& history,
                                const std::vector<Vector3>& smooth_model_residual, const std::vector<bool>& valid,
                                const NoiseFloorOptions& options = {},
                                const std::vector<Vector6>& nominal_pose_components = {});

// With the difference method, the floor becomes the smaller of the estimates on the geometry-only
// and on the final model's residual (structure a model leaves can only inflate a difference
// estimate, never lower it); the text says which.
void refine_noise_floor(NoiseFloor& floor, const Recording& recording, const MotionHistory& history,
                        const std::vector<Vector3>& final_residual, const std::vector<bool>& valid,
                        const NoiseFloorOptions& options = {}, const std::vector<Vector6>& nominal_pose_components = {});

// The rotation floor (NoiseFloor::rotation_*) from the rotation residual (rx, ry, rz rad) of the
// geometry-only model, `valid` where the rotation was measured and the prediction converged.
void estimate_rotation_noise_floor(NoiseFloor& floor, const Recording& recording, const MotionHistory& history,
                                   const std::vector<Vector3>& rotation_residual_rad, const std::vector<bool>& valid,
                                   const NoiseFloorOptions& options = {},
                                   const std::vector<Vector6>& nominal_pose_components = {});
// As refine_noise_floor, for the rotation floor with the final model's rotation residual (rad).
void refine_rotation_noise_floor(NoiseFloor& floor, const Recording& recording, const MotionHistory& history,
                                 const std::vector<Vector3>& final_rotation_residual_rad, const std::vector<bool>& valid,
                                 const NoiseFloorOptions& options = {},
                                 const std::vector<Vector6>& nominal_pose_components = {});

// The one rule for a declared noise: finite and ≥ 0 (0: not declared).
void validate_measurement_noise(double measurement_noise_mm, const std::string& pointer = "/measurement_noise_mm");

}  // namespace hexaglide
