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
  // The pose translations the terms are made at: the platform's own axis that reads it best
  // (0–2: x, y, z), and the instrument frame's best reading (0–2: one axis alone; 3: x, y, z
  // together); −1: none (no commanded poses).
  int platform_axis = -1, instrument_axis = -1;
};

// The matched-filter pre-scan (no fit) of the geometry-calibrated training residual
// (EffectSignals::geometry_residual; x, y, z, and rx, ry, rz where measured, scaled to the
// position's noise): T = Σ_comp (Σ_k b̃_k·r_k,comp)² / (Σ_k b̃_k²·σ̂²), b̃ the shape de-meaned over the
// stops whose x, y, z are finite and made orthogonal to the best from-start reading (linear in
// time; 1 − exp(−(x − x_first)/τ) at 17 τ from 0.02 to 2 × the run; the temperature where the
// recording has temp_C; a bump in time where the local pre-scan placed one), so T is what the onset
// adds to that reading; σ̂² the smaller of the
// residual's variance and half the mean squared difference of successive stops (both only grow
// with structure the scan does not model). Grid ("the run": the training stops' span): t0 at 60
// points from 3 % to 90 % of the run, τ at {0.02, 0.04, 0.08, 0.15, 0.3, 0.6} of the run; the best shape (by T less ln(3m) per constant:
// 2 for rise and decay, 1 for step and ramp) must clear 25, and is then refined on a finer grid of
// (t0, τ) together (t0 ± 2 steps in sixths, τ × 2^(±6/4) in quarters), each constant's 1σ the
// half-width where T, maximised over the other, stays within 1 of its best (Δχ² = 1). At most
// one candidate. Empty with fewer than 50 usable stops.
std::vector<OnsetCandidate> onset_candidates(const EffectSignals& signals);

// The onset families of the best candidate, appended to `out` (discovery_dictionary registers
// them with this one call), t0 and τ scanned again by the selection: τ the first constant (its
// grid 0.4–2.5 × the pre-scan's, golden-section refined on a log scale, 1σ from the curvature);
// t0 the second, on offsets {0, ±1, ±2, ±3, ±5, ±8, ±12} × 1/200 of the run around the pre-scan's
// (step and ramp: t0 only, the midpoints between successive stops within ±3 of those steps and the
// outer offsets), 1σ from the profile; each 1σ at least the pre-scan's (the selection's profile of
// one constant holds the other fixed). Sites:
//  - leg:         <shape>_after_onset: dq_i = c_i·r(x) (one leg's joint, e.g. a drive re-enabled);
//  - all_legs:    common_<shape>_after_onset: dq_i = c·r(x) for every leg i;
//  - geometry:    bar_<shape>_after_onset: every bar lengthens by c·r(x);
//  - platform:    platform_<c>_<shape>_after_onset, along the platform's own axis c (R_BP of the
//                 commanded pose) for the one of x, y, z the pre-scan reads it best at
//                 (OnsetCandidate::platform_axis), and about rx, ry, rz where the residual has rotations;
//  - measurement: instrument_<c>_<shape>_after_onset (one axis of the instrument frame alone) or
//                 instrument_<shape>_after_onset (d(x, y, z)_measured = (a, b, c)·r(x)), whichever the
//                 pre-scan reads it best at (OnsetCandidate::instrument_axis).
// A step is made only where it has a signature of its own, the bars and the platform's rotations: at
// the leg and of the instrument frame it is the change points' (leg_step_in_order,
// instrument_frame_step, discovery_dictionary.hpp), and a step of every joint or of the platform's
// x, y, z moves the measured point as the instrument frame's does. Nothing is added without a
// candidate.
void add_time_onset_families(const EffectSignals& signals, std::vector<std::shared_ptr<const PhysicsEffect>>& out);

}  // namespace hexaglide
