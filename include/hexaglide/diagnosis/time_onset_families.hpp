// Responses in time that start at an onset t0 inside the recording (a spindle, a cooling pump, a
// heater switched on; a drive enabled after a pause; a door opened): the discovery dictionary's
// onset families, located by a matched-filter pre-scan over (t0, τ) and made at every site.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "hexaglide/diagnosis/physics_effects.hpp"

namespace hexaglide {

// The shapes of a response that starts at t0 (x the time in s, else the stop index; 0 before t0):
//  rise  1 − exp(−(x − t0)/τ)  (something switched on and warms to a new level),
//  decay exp(−(x − t0)/τ)      (a jump at t0 that relaxes back: a disturbance that recovers),
//  step  1                     (a change that stays: τ → 0 of the rise),
//  ramp  (x − t0)/h (time; per 100 stops in stop order)  (a drift that starts: τ → ∞).
enum class OnsetShape { rise, decay, step, ramp };
const char* to_string(OnsetShape shape);
// The value of the shape at x (0 for x ≤ t0); x, t0 and tau in one unit; ramp_unit the ramp's
// unit of x (3600 s, or 100 stops).
double onset_response(OnsetShape shape, double x, double t0, double tau, double ramp_unit);

struct OnsetCandidate {
  OnsetShape shape = OnsetShape::rise;
  double onset = 0.0;          // t0, in s (else stops)
  double time_constant = 0.0;  // τ, in s (else stops); 0 for step and ramp
  double score = 0.0;          // the matched-filter statistic (χ²-like, over the residual's own noise)
  double excess = 0.0;         // score minus the best from-start reading's, less the extra constant's penalty
  double onset_std = 0.0, time_constant_std = 0.0;  // 1σ from the profile of T, the other constant free
};

// The matched-filter pre-scan (no fit) of the geometry-calibrated training residual
// (EffectSignals::geometry_residual, x, y, z): T = Σ_comp (Σ_k b̃_k·r_k,comp)² / (Σ_k b̃_k²·σ̂²), b̃ the
// shape de-meaned over the stops whose x, y, z are all finite, σ̂² the smaller of the residual's
// variance per component and half the mean squared difference of successive stops (both only
// grow with structure the scan does not model). Grid: t0 at 60 points from 3 % to 90 % of the run,
// τ at {0.02, 0.04, 0.08, 0.15, 0.3, 0.6} of the run. A shape's best grid point is a candidate when
// T exceeds the best from-start reading (linear in time, 1 − exp(−(x − x_first)/τ) at the
// dictionary's τ grid, the temperature rise where the recording has temp_C) by 25 plus ln(3m) for
// each constant it has more than the from-start reading (m stops); the step also beats the
// change point's step (EffectSignals::candidate_break_stops) by that gate. At most the best shape
// is returned (the best by excess). Empty with fewer than 50 usable stops.
std::vector<OnsetCandidate> onset_candidates(const EffectSignals& signals);

// The onset families of the best candidate, appended to `out` (discovery_dictionary registers
// them with this one call), each with t0 and τ scanned by the selection (τ the first constant,
// golden-section refined on a log scale with its 1σ from the curvature; t0 the second, on ±6
// steps of 1/200 of the run around the pre-scan's, 1σ from the profile; step and ramp scan t0 only):
//  - leg:         <shape>_after_onset: dq_i = c_i·r(x) (one leg's joint, e.g. a drive re-enabled);
//  - all_legs:    common_<shape>_after_onset: dq_i = c·r(x) for every leg i;
//  - geometry:    bar_<shape>_after_onset: every bar lengthens by c·r(x);
//  - platform:    platform_<c>_<shape>_after_onset for each pose component c, along the platform's
//                 own axis for x, y, z (R_BP of the commanded pose), about it for rx, ry, rz;
//  - measurement: instrument_<shape>_after_onset: d(x, y, z)_measured = (a, b, c)·r(x).
// Nothing is added without a candidate (onset_candidates).
void add_time_onset_families(const EffectSignals& signals, std::vector<std::shared_ptr<const PhysicsEffect>>& out);

}  // namespace hexaglide
