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
//  - step:        1 from stop b on, b from residual_change_points of the residual's projection on
//                 the last move's direction (d̂_k·r_k: a mean shift there is a change of the lag),
//                 scanned by the selection at b + {0, ±1, ±2, ±3, ±5, ±8, ±12}.
// Each form: pose_measured(k) = pose(k) + c·m(k)·(pose(k−1) − pose(k)), one coefficient c, site
// measurement, rival group "move" (weighed against measurement_lag and common_move_into_stop).
// Nothing is made without commanded poses; a form whose signal the recording lacks is not made.
void add_measurement_lag_families(const EffectSignals& signals, std::vector<std::shared_ptr<const PhysicsEffect>>& out);

// The change points of the geometry-calibrated training residual projected on the last move's
// direction (translation): the stops (first of the new level) where the lag most likely steps.
std::vector<int> lag_change_points(const EffectSignals& signals, int count = 1);

}  // namespace hexaglide
