// The discovery dictionary: candidate terms beyond the library, at every site of the model.
#pragma once

#include <memory>
#include <vector>

#include "hexaglide/diagnosis/physics_effects.hpp"

namespace hexaglide {

// Candidate terms for one recording (their scales come from its signals; the geometry terms'
// directions from the nominal geometry), each a PhysicsEffect with library() false and a name no
// library effect has. Most are generated as families, (site target) × (signal basis), each
// member with its formula, site and physics reading from the family's template:
//  leg:         travel_quadratic, travel_cubic (Legendre P2, P3 of the normalised travel);
//               dead_band_along_travel (direction × P0..P2 of the travel);
//               lost_motion_saturating (−c/2·direction·(1 − exp(−s/s0)), s travel since reversal,
//               s0 scanned), following_error (c·last move), compliance_along_travel (load force ×
//               normalised travel), screw_second_harmonic (sin, cos of 4πq/lead),
//               thermal_along_travel (temperature rise, else time, × q);
//  products:    <a>_times_<b> per leg and common_<a>_times_<b> for all legs, generated from the
//               base signals direction, load_N, a time response (exp(−(t − t0)/τ), τ scanned;
//               τ = 0: (t − t0)/h) and P1, P2 of the normalised travel, pairwise, except the
//               pairs a family here already spans (direction × P1, P2; load × P1; time × P1;
//               P1 × P2);
//  all_legs:    common_thermal_growth (first-order time constant scanned), common_lead_scale,
//               common_travel_quadratic, common_travel_cubic, common_dead_band_along_travel,
//               common_servo_lag, common_compliance;
//  geometry:    bar_growth, base_radius_growth, platform_radius_growth (following the temperature,
//               else a time response, τ scanned), their *_warmup forms in time, single_bar_growth;
//               {bar_length × P1, P2; base_radial × P2; base_tangential × P2} of the travel
//               (`<dimension>_with_travel_P<k>`), per leg and alike on every leg;
//  platform:    platform_<c>_pose_quadratic for every component c (six monomials of the commanded
//               position), platform_play_with_move_direction (each component × the sign of the
//               platform's last commanded move of that component), platform_sag_under_load,
//               platform_rotation_under_load, platform_rotation_with_pose, platform_rotation_drift;
//  measurement: instrument_drift (x, y, z following a time response, its constant scanned),
//               instrument_periodic_in_time (sine and cosine of time at the periods of
//               EffectSignals::candidate_periods_s, the period refined), instrument_rotation_drift,
//               instrument_scale, measurement_lag;
//  change points (a step once in stop order, the break stop scanned around
//               EffectSignals::candidate_break_stops and reported with its 1σ): leg_step_in_order
//               (one leg's joint reads a constant more from the break on: a coupling that slips),
//               instrument_frame_step (the instrument's x, y, z zero jumps at the break: a tracker
//               beam re-acquired).
//  pose sites, scanned (round 5; made only where the geometry-calibrated training residual,
//               EffectSignals::geometry_residual, shows them): <site>_<t>_periodic_in_<c>, sine and
//               cosine of 2π·c/P for one residual component t (x, y, z at the measurement: an
//               instrument's cyclic error; rx, ry, rz at the platform: a joint's, a bar's or a
//               guide's periodic error) against one commanded pose component c, P from
//               residual_pose_periods and refined by the selection with its 1σ;
//               <site>_<t>_with_<a>_times_<b>, one coefficient: a commanded pose component a
//               times load_N, the temperature response or a time response (τ scanned), or times
//               another pose component b where no pose quadratic spans the pair (either of them a
//               rotation), kept by a pre-screen (residual_pose_products) on the same residual.
// Rival readings of one residual share a PhysicsEffect::rival_group ("travel P2", "travel P3",
// "direction", "time", "scale"), which decide_rival_readings weighs on the held-out stops.
// Local bases (steps, ramps, bumps along the travel or in time) and usage responses (to the
// accumulated travel) are added by add_local_families (local_bases.hpp).
// Responses in time that start at an onset inside the recording (a rise, a decay, a step or a ramp
// from t0, at every site) are added by add_time_onset_families (time_onset_families.hpp).
// The measurement lag whose part changes with a signal (the temperature and its lags, the load,
// time, each covariate, a step from one stop on) is added by add_measurement_lag_families
// (measurement_lag_families.hpp).
// One leg's geometric dimension (base anchor radial or tangential, axis tilt, platform joint x, y,
// z) moving with one of that leg's signals (its direction, the saturating travel since reversal,
// the temperature, its axial force, time, its accumulated travel), for the strongest candidates of
// a matched-filter pre-scan, is added by add_geometry_signal_families (geometry_signal_families.hpp).
// Terms whose signals the recording lacks are not made.
std::vector<std::shared_ptr<const PhysicsEffect>> discovery_dictionary(const EffectSignals& signals,
                                                                        const Geometry& nominal);

// The time constants (s) the dictionary's thermal and warm-up forms scan: 0 (no lag, the
// nominal form) and 3, 6, 12, 25, 50, 100 and 200 % of the recording's time span; empty without t_s.
std::vector<double> dictionary_time_constant_grid(const EffectSignals& signals);

// The `count` strongest periods (s) of a position residual in time: a periodogram (the squared
// sine and cosine sums of x, y, z, after each component's mean and linear trend are removed) from
// one cycle per run to the Nyquist frequency of the median stop spacing, in steps of a quarter of
// 1/span; its highest local maxima. Stops with valid false are left out. Empty with fewer than 20
// stops or no time span. The dictionary's periodic-in-time terms scan these periods
// (EffectSignals::candidate_periods_s).
std::vector<double> residual_time_periods(const std::vector<double>& time_s, const std::vector<Vector3>& residual_mm,
                                          const std::vector<bool>& valid, int count = 3);

// The `count` stops (0-based, the first stop of the new level) where a position residual most
// likely steps once in stop order: the statistic Σ_c S_c(k)²·n/(k·(n − k)) of the cumulative sums
// S_c(k) of each component's deviation from its mean over the first k valid stops (the likelihood
// ratio of one mean shift at k under equal noise), its highest maxima at least n/10 stops apart,
// at least max(5, n/50) stops from either end. Empty with fewer than 30 valid stops.
std::vector<int> residual_change_points(const std::vector<Vector3>& residual_mm, const std::vector<bool>& valid,
                                        int count = 2);

// One periodic reading of a pose-site residual: residual component `target` (0..5: x, y, z mm,
// rx, ry, rz rad) repeating with commanded pose component `driver` (same numbering) at
// `period` (the driver's unit, mm or rad).
struct PosePeriod {
  int driver = 0;
  int target = 0;
  double period = 0.0;
  double score = 0.0;  // the least-squares power z of the sine and cosine at the peak (χ² with 2 dof under noise)
};

// The periodogram of the pose sites. For every commanded pose component c that varies (x, y, z;
// rx, ry, rz when the residual has a measured rotation) and every residual component t with at
// least 20 finite values (NaN: not measured, or not a training stop): t's residual, its mean and
// linear trend in c removed, against c, from one cycle over c's span to the Nyquist frequency of
// the pose sampling (half the distinct values of c per span, at most 8192 cycles), in steps of a
// quarter of 1/span. The sums are computed on a uniform grid of c (the residual spread linearly
// onto its two nearest nodes) by one FFT per (c, t); each local maximum within 0.8 of the gate is
// refined by golden section on the exact sums and judged by its least-squares power z = bᵀG⁻¹b/σ²
// (sine and cosine with the mean and trend, σ² the detrended residual's variance). Kept: z above
// 2·ln(T/alpha), T the number of independent frequencies of all (c, t) pairs (a false alarm rate
// of alpha per recording on pure noise); at most two peaks per (c, t), the `count` strongest.
// commanded_pose: each stop's commanded pose components (Pose::components()); residual: the
// pose residual per stop (measured − predicted), NaN where not to be used.
std::vector<PosePeriod> residual_pose_periods(const std::vector<Vector6>& commanded_pose,
                                              const std::vector<Vector6>& residual, int count = 3,
                                              double alpha = 0.01);

// One product a pre-screen keeps: residual component `target` following pose component
// `pose_factor` (relative to home) times a second factor: "load_N", "temp_C" (its rise, lagged by
// time_constant_s when > 0), "t_s" ((t − t0)/h, or 1 − exp(−(t − t0)/τ)), or a pose component
// "pose:<k>" (k = 0..5).
struct PoseProduct {
  int target = 0;
  int pose_factor = 0;
  std::string factor;
  double time_constant_s = 0.0;
  double score = 0.0;  // the partial F of the product beyond [1, both factors] (χ² with 1 dof under noise)
};

// The products of the pose sites worth screening: for every residual component t of
// signals.geometry_residual with at least 20 finite values and every product g = a·b (a a
// commanded pose component relative to `home`, b load_N, the temperature response, the time
// response — at every other time constant of the grid the selection scans: 0, 0.06, 0.25 and 1 ×
// the run's span — or another pose component where either is a rotation), the partial F of g in
// the least-squares fit of t's residual on
// [1, a, b, g]. Kept: F above the χ²₁ quantile of alpha/T (T the number of tests), the best time
// constant of each (t, a, b), the `count` strongest.
std::vector<PoseProduct> residual_pose_products(const EffectSignals& signals, const Vector6& home, int count = 4,
                                                double alpha = 0.01);

}  // namespace hexaglide
