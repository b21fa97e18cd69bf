// Local bases and usage responses of the discovery dictionary: a smooth step, ramp, bump or
// saturating response along a signal (each leg's travel, travel since reversal and accumulated
// travel; the legs' mean travel, load, temperature, pose; time), at each target the signal acts on,
// located and sized by a scan, and a first-order response to the accumulated travel (a screw or
// nut heating, a preload wearing in, with use).
#pragma once

#include <memory>
#include <vector>

#include "hexaglide/diagnosis/physics_effects.hpp"

namespace hexaglide {

// The matched-filter pre-scan (cheap: no fit). For each shape s(x; c, w) on a grid of centres c
// (from 5 % to 95 % of the signal's range: 20, or as dense as the width where it is narrower than
// their spacing; 40 in time) and widths w (2.5, 6 and 15 % of the range; a bump 1, 2.5 and 6 %;
// in time 2, 5, 12 %),
// the statistic T = Σ_comp (Σ_k b̃_k·r_k,comp)² / (Σ_k b̃_k²·σ²), b̃ the shape de-meaned over the
// valid stops, r the geometry-calibrated position residual, σ the noise floor (per component, mm).
// Shapes: step tanh((x − c)/w), ramp w·ln(1 + exp((x − c)/w)), bump exp(−((x − c)/w)²), and where
// the signal starts at a natural zero a saturating response 1 − exp(−x/c), c ∈ x_end × {0.05 .. 1.5}.
//  - per-leg signals x_i: the travel q_i (step, ramp, bump: each shape its own candidate), the
//    travel since the leg's last reversal (and its saturating response), the accumulated travel
//    A_i = Σ|Δq_i| (the best shape of each); per leg, and all legs as one (T summed over the six
//    legs on one grid of the signal's value);
//  - recording-wide signals (one value per stop): the legs' mean travel, load_N (and its saturating
//    response), temp_C and its first-order lags at 0.06 and 0.25 of the span, each commanded pose
//    coordinate (x, y, z, rx, ry, rz): the best shape of each, the three strongest over all;
//    one statistic for every target (one leg, all legs, the platform's rotation, the instrument's
//    frame): the dictionary makes the term at each and the fit tells them apart;
//  - time (x = t_s, else the stop index): bump (widths 2, 5, 12 and 20 % of the run), one
//    statistic for every target as for a recording-wide signal;
//  - usage (x = A_i; all legs: the mean of the six): level 1 − exp(−A/s0) and direction ×
//    (1 − exp(−A/s0)), s0 ∈ A_end × {0.05 .. 1.5}.
// A candidate is returned (its best grid point) when T exceeds the score of the same signal's
// global reading by the gate (25 per leg, per recording-wide signal or in time, about a
// 3-component χ² at 1e-5; 45 for the six-leg sum, χ²₁₈ at 2e-4). The grid point of a bump in time,
// of a bump along a recording-wide signal and of a step or a ramp along a pose coordinate (a
// signal no library effect reads) is then refined on a finer grid about it (centres a quarter of
// the grid's spacing apart, ±4 of them; widths in eighth octaves, ±4); along the legs' signals
// the grid point stays.
// Of the recording-wide signals, the strongest one's other shapes pass too,
// each that beats the gate on its own (the geometry-calibrated residual has lost the part of a
// step that is linear in its signal, and a bump beside the step can then outscore it here; the
// fit, with the geometry free, tells them apart). The global readings: travel, the
// leg's direction of travel; travel since reversal, the direction, its linear form and the lost
// motion (direction × saturating in it); accumulated travel, the direction, its linear form and
// time's; a recording-wide signal, its linear and quadratic forms; time, linear and three
// saturating responses; usage level, the linear accumulated travel; usage direction, the plain
// direction. The dictionary makes its terms only then. Empty with fewer than 50 valid stops, no
// positive σ, or a residual RMS within 1.06 × σ.
std::vector<LocalBasisCandidate> local_basis_candidates(const EffectSignals& signals,
                                                        const std::vector<Vector3>& residual_mm,
                                                        const std::vector<bool>& valid, double sigma_mm);

// The dictionary's local and usage families for EffectSignals::candidate_local_bases, appended to
// `out` (discovery_dictionary registers them with this one call). A local shape's centre (a
// saturating response's constant) is its scanned discrete constant, ±5 grid steps around the
// pre-scan's (a step 1/80 of the signal's range, at most a third of the width; a constant × 0.4 ..
// 2.5), its width the second constant on 0.5–2 × the pre-scan's (quarter octaves; in time about
// 25 % steps), at most 0.2 of the range (a bump along a signal other than time 0.12), each with
// its 1σ from the profile:
//  - leg:         travel_{step,ramp,bump}_local (one leg's travel error steps, bends or rises and
//                 falls over part of the screw), reversal_travel_{step,ramp,bump}_local and
//                 reversal_travel_saturating (along the travel since reversal),
//                 usage_{step,ramp,bump}_local (along the accumulated travel), usage_response
//                 (c0 + c1·u_i)·(1 − exp(−A_i/s0)), direction_times_usage
//                 (−c/2·direction_i·(1 − exp(−A_i/s0))), s0 scanned; leg_<signal>_<shape>_local
//                 for a recording-wide signal (mean_travel, load, temperature, pose_x .. pose_rz);
//  - all_legs:    common_ of each of those (one coefficient, every leg its own signal or the
//                 recording-wide one), common_usage_response, common_direction_times_usage (A the
//                 mean accumulated travel of the six legs), common_move_into_stop (dq_i = c·(q_i(k)
//                 − q_i(k − 1)) on every leg: the drives short of their target by a fraction of the
//                 move, rival "move" of measurement_lag);
//  - platform:    platform_rotation_<signal>_<shape>_local (d(rx, ry, rz) = (a, b, c)·shape), where
//                 the recording has rotations;
//  - measurement: instrument_<signal>_<shape>_local (d(x, y, z) = (a, b, c)·shape);
//                 instrument_bump_in_time (d(x, y, z) = (a, b, c)·exp(−((t − c)/w)²): an event
//                 that comes and goes, centre_s (±5 steps of 1/80 of the span) and width_s scanned),
//                 and instrument_<x|y|z>_bump_in_time (one coefficient) where the geometry-calibrated
//                 residual reads the bump along that axis alone (the other two adding less than
//                 ln(3m) each to its statistic, as the onsets in time decide);
//  - the bump in time at the other targets (round 9): leg_time_bump_local (one leg's drive warmed
//                 for a while: sun, a draught), platform_rotation_time_bump_local (where the
//                 recording has rotations), with the same centre and width grids (not all legs
//                 alike: on the fixed vertical axes that is the instrument's z bump).
// (A saturating response's name ends in _saturating, not _local.)
void add_local_families(const EffectSignals& signals, std::vector<std::shared_ptr<const PhysicsEffect>>& out);

// Σ|Δq_i| from the first stop up to stop k, per leg (mm).
std::vector<JointVector> accumulated_travel_mm(const EffectSignals& signals);

}  // namespace hexaglide
