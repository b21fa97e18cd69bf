// Rotation readings of the discovery dictionary: the platform's orientation, or the instrument's
// frame turning about its home point (which moves the measured positions through the lever arm
// too), following any signal the position dictionary reads, in any of its shapes — located by a
// cheap matched-filter pre-scan of the rotation residual (no fit per candidate).
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "hexaglide/diagnosis/physics_effects.hpp"

namespace hexaglide {

// The shape a rotation follows of its signal x (per stop):
//  linear  x;                       sign   sign(x) (0 within 1e-9);
//  tanh    tanh(x/c), c a width;    step   tanh((x − c)/w), c a centre, w the scan's width;
//  ramp    w·ln(1 + exp((x − c)/w)) (an onset at c);
//  sine    sin and cos of 2πx/c, c a period (two columns);
//  lag     lag(x, c) − its first value (a first-order lag of time constant c s; temperature).
enum class RotationShape { linear, sign, tanh, step, ramp, sine, lag };
const char* to_string(RotationShape shape);

struct RotationCandidate {
  std::string signal;  // pose_move_<axis>_<unit>, t_s, stop_index, temp_C, load_N, pose_<axis>_<unit>
  RotationShape shape = RotationShape::linear;
  double constant = 0.0;  // the shape's constant (see RotationShape); 0 where it has none
  double width = 0.0;     // step and ramp: the fixed width w
  double step = 0.0;      // the pre-scan grid's spacing of the constant (relative for tanh and sine)
  double statistic = 0.0;  // the pre-scan's T
  int columns = 1;
};

// The pre-scan (no fit). The signals: the last move of each commanded pose axis
// (pose_move_<axis>, the change from the previous stop, from home before the first) in the
// shapes linear, sign and tanh (c = 0.05 .. 1.6 × the move's RMS); time t_s (else the stop
// index) in sine (from 2 to min(100, stops/4) cycles per run, the periodogram's grid of a quarter of
// 1/span) and in step and ramp (onsets 5 % .. 95 % of the run, widths 1 % and 5 %); temp_C
// linear and lagged (the dictionary's time-constant grid); load_N and each commanded pose
// coordinate linear and in step (centres 10 % .. 90 % of the range, widths 5 % and 15 %). For each candidate
// basis B (de-meaned over the stops whose three rotation components are finite),
// T = Σ_c r_cᵀ B (BᵀB)⁻¹ Bᵀ r_c / var(r_c), c = rx, ry, rz of the geometry-calibrated training
// residual (var its own variance: no noise floor is needed, and a strong reading is only
// understated). A signal's best candidate is returned when T exceeds 45 (one column; χ²₃ tail
// below 1e-9) or 60 (two columns, χ²₆ below 1e-10), the `count` strongest signals, strongest first.
// Empty with fewer than 50 such stops or no rotation residual.
std::vector<RotationCandidate> rotation_candidates(const EffectSignals& signals, const Vector6& home, int count = 2);

// The per-stop values of a candidate's columns (one, two for a sine), for the dictionary's terms
// and the tests.
std::vector<std::vector<double>> rotation_basis(const EffectSignals& signals, const RotationCandidate& candidate,
                                                const Vector6& home);

// The dictionary's rotation families, appended to `out` (discovery_dictionary registers them with
// this one call): for each pre-scan candidate two terms, the fit telling them apart:
//  - platform_rotation_with_<signal>_<shape>: d(rx, ry, rz)_platform = (a, b, c)·f(x) (a sine: six
//    coefficients, sine and cosine of each), site platform;
//  - instrument_frame_rotation_with_<signal>_<shape>: the measured pose rotated about p_home by
//    w·f(x), d(rx, ry, rz) = w·f, dp = (w × (p − p_home))·f, site measurement.
// A shape's constant is scanned by the selection on ±2 of the pre-scan's grid steps about its value.
void add_rotation_families(const EffectSignals& signals, const Vector6& home,
                           std::vector<std::shared_ptr<const PhysicsEffect>>& out);

}  // namespace hexaglide
