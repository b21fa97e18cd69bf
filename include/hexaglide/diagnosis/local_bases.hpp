// Local bases and usage responses of the discovery dictionary: a smooth step, ramp or bump along a
// signal (a leg's travel, time), located and sized by a scan, and a first-order response to the
// accumulated travel (a screw or nut heating, a preload wearing in, with use).
#pragma once

#include <memory>
#include <vector>

#include "hexaglide/diagnosis/physics_effects.hpp"

namespace hexaglide {

// The matched-filter pre-scan (cheap: no fit). For each shape s(x; c, w) on a grid of centres c
// (25 or 40, from 5 % to 95 % of the signal's range) and widths w (3 fractions of the range), the
// statistic T = Σ_comp (Σ_k b̃_k·r_k,comp)² / (Σ_k b̃_k²·σ²), b̃ the shape de-meaned over the valid
// stops, r the geometry-calibrated position residual, σ the noise floor (per component, mm):
//  - travel, per leg i (x = q_i): shapes step tanh((x − c)/w), ramp w·ln(1 + exp((x − c)/w)); the
//    all-legs reading sums T over the six legs on one grid of absolute travel;
//  - time (x = t_s, else the stop index): bump exp(−((x − c)/w)²), at the measurement;
//  - usage (x = A_i, the leg's accumulated travel Σ|Δq_i| up to the stop; all legs: the mean of
//    the six): level 1 − exp(−A/s0) and direction × (1 − exp(−A/s0)), s0 ∈ A_end × {0.05 .. 1.5}.
// A candidate is returned (its best grid point) when T exceeds the score of the same signal's
// global reading by the gate (25 per leg or in time, about a 3-component χ² at 1e-5; 45 for the
// six-leg sum, χ²₁₈ at 2e-4); the global readings: travel, the leg's direction of travel; time,
// linear and three saturating responses; usage level, the linear accumulated travel; usage
// direction, the plain direction. The dictionary makes its terms only then. Empty with fewer
// than 50 valid stops, no positive σ, or a residual RMS within 1.06 × σ.
std::vector<LocalBasisCandidate> local_basis_candidates(const EffectSignals& signals,
                                                        const std::vector<Vector3>& residual_mm,
                                                        const std::vector<bool>& valid, double sigma_mm);

// The dictionary's local and usage families for EffectSignals::candidate_local_bases, appended to
// `out` (discovery_dictionary registers them with this one call):
//  - leg:         travel_step_local / travel_ramp_local (one leg's travel error steps or bends
//                 over part of the screw; centre_mm scanned as a discrete constant ±5 grid steps of
//                 1/80 of the travel around the pre-scan's, width_mm as the second constant on
//                 0.5–2 × the pre-scan's, at most 0.2 of the range, each with its 1σ from the
//                 profile), usage_response (c0 + c1·u_i)·(1 − exp(−A_i/s0)) and
//                 direction_times_usage (−c/2·direction_i·(1 − exp(−A_i/s0))), s0 scanned;
//  - all_legs:    common_travel_step_local / common_travel_ramp_local, common_usage_response and
//                 common_direction_times_usage (A the mean accumulated travel of the six legs),
//                 common_move_into_stop (dq_i = c·(q_i(k) − q_i(k − 1)) on every leg: the drives
//                 short of their target by a fraction of the move, rival "move" of measurement_lag);
//  - measurement: instrument_bump_in_time (d(x, y, z) = (a, b, c)·exp(−((t − c)/w)²): an event
//                 that comes and goes, centre_s (±5 steps of 1/80 of the span) and width_s scanned).
void add_local_families(const EffectSignals& signals, std::vector<std::shared_ptr<const PhysicsEffect>>& out);

// Σ|Δq_i| from the first stop up to stop k, per leg (mm).
std::vector<JointVector> accumulated_travel_mm(const EffectSignals& signals);

}  // namespace hexaglide
