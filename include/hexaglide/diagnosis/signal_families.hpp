// The one rule that names the family of a signal: which kind of cause a residual that follows it
// points to (time, temperature, load, the pose, the last move, ...). The recording synthesizer
// labels its signals with it, and the estimator's residual-structure tests and rotation families
// name theirs with it, so that both speak of one vocabulary.
#pragma once

#include <string>

namespace hexaglide {

// The family of a signal, by its name (the synthesizer's or the estimator's):
//  - "time":            t_s, t_h;
//  - "order":           stop_index;
//  - "temperature":     temperature_rise_K, temp_C and any name containing "temp";
//  - "load":            load_N and any name containing "load" or "force";
//  - "joint":           q_mm, qN_mm, accumulated_travel_mm;
//  - "direction":       direction, direction_of_travel (a leg's sense of travel, which it keeps
//                       until it reverses: a backlash's signal);
//  - "reversal_travel": reversal_travel_mm;
//  - "velocity":        the last move: move_mm, velocity_mm_per_s, and the last move of each pose
//                       axis, pose_move_<axis>[_unit], its sign pose_move_sign_<axis> included
//                       (the sign and the size of one move are two shapes of one signal, so they
//                       belong to one family: a user told "velocity" looks at how the platform came
//                       into the stop, whichever shape the reading took);
//  - "pose":            pose_<axis>_<unit> and the commanded pose's own names (x_mm .. rz_deg);
//  - "covariate":       any other name.
std::string signal_family(const std::string& signal_name);

}  // namespace hexaglide
