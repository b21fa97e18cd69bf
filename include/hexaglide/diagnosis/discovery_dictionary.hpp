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
// Rival readings of one residual share a PhysicsEffect::rival_group ("travel P2", "travel P3",
// "direction", "time", "scale"), which decide_rival_readings weighs on the held-out stops.
// Local bases (steps, ramps, bumps along the travel or in time) and usage responses (to the
// accumulated travel) are added by add_local_families (local_bases.hpp).
// Terms whose signals the recording lacks are not made.
std::vector<std::shared_ptr<const PhysicsEffect>> discovery_dictionary(const EffectSignals& signals,
                                                                        const Geometry& nominal);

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

}  // namespace hexaglide
