// The measurement read early by a part of the last move, where that part changes with a signal:
// the discovery dictionary's modulated measurement-lag families (the reading is taken before the
// machine has settled, and how far it has still to go follows the temperature, the load, the
// running time, or changes once from one stop on).
#pragma once

#include <memory>
#include <vector>

#include "hexaglide/diagnosis/physics_effects.hpp"

namespace hexaglide {

// The per-stop modulation of the last move a modulated lag reads:
//  - temperature: lag(temp_C, τ) − its first value (τ = 0: temp_C − temp_C_0), τ scanned by the
//    selection on the dictionary's time-constant grid (0 and 3 %–200 % of the run);
//  - load:        load_N;
//  - time:        (t − t0)/h (else, without t_s, the stop index / 100: "order");
//  - covariate:   each further covariate column, minus its first value;
//  - time shape:  decay exp(−x/τ) or saturating rise 1 − exp(−x/τ), x = t − t0 (else the stop
//                 index), made only where the pre-scan lag_time_shape_candidate finds one, τ
//                 scanned by the selection at {0.4 .. 2.5} × the pre-scan's (log scale);
//  - step:        1 from stop b on, b from residual_change_points of the residual's projection on
//                 the last move's direction (d̂_k·r_k: a mean shift there is a change of the lag),
//                 scanned by the selection at b + {0, ±1, ±2, ±3, ±5, ±8, ±12}.
// Each form: pose_measured(k) = pose(k) + c·m(k)·(pose(k−1) − pose(k)), one coefficient c, site
// measurement, rival group "move" (weighed against measurement_lag and common_move_into_stop).
// Nothing is made without commanded poses; a form whose signal the recording lacks is not made.
void add_measurement_lag_families(const EffectSignals& signals, std::vector<std::shared_ptr<const PhysicsEffect>>& out);

// The time shapes of a lag's part (decay: largest at the start and dying away, the machine warming
// in; rise: growing to a level), their value at x ≥ 0 with time constant τ (x's unit).
enum class LagTimeShape { decay, rise };
double lag_time_shape(LagTimeShape shape, double x, double tau);
// x per stop: t − t0 where the recording has a finite t_s at every stop, else the stop index.
std::vector<double> lag_shape_abscissa(const EffectSignals& signals);

// The pre-scan (no fit) of the time shapes: the matched-filter statistic
// T = (Σ_k b_k·r_k)²/(σ̂²·Σ_k |b_k|²) of b_k = m(x_k)·(p(k−1) − p(k)) (the last move's translation)
// against the geometry-calibrated training residual r (x, y, z), σ̂² half the mean squared
// difference of successive stops, for each shape at τ ∈ {0.02, 0.04, 0.08, 0.15, 0.3, 0.6, 1.2} ×
// the run; the best is found when T ≥ 25 and T exceeds the constant and the linear-in-time parts'
// (m = 1, m = x) by more than ln(3·7) (its scanned constant).
struct LagShapeCandidate {
  bool found = false;
  LagTimeShape shape = LagTimeShape::decay;
  double time_constant = 0.0;  // τ, x's unit
  double score = 0.0, reference_score = 0.0, excess = 0.0;
};
LagShapeCandidate lag_time_shape_candidate(const EffectSignals& signals);

// The change points of the geometry-calibrated training residual projected on the last move's
// direction (translation): the stops (first of the new level) where the lag most likely steps.
std::vector<int> lag_change_points(const EffectSignals& signals, int count = 1);

}  // namespace hexaglide
