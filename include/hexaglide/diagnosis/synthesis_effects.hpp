// Concealed effects of the recording synthesizer, composed of generic parts: a site of the model, a
// target there, and a value size · Π_k form_k(signal_k) evaluated at every stop.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "hexaglide/kinematics/kinematics.hpp"

namespace hexaglide {

// Where in the chain commanded joints → actuators → geometry → platform pose → measurement an
// effect acts.
enum class SynthesisSite {
  leg,          // the real joint of each listed leg moves by the value (mm), each leg its own signal/phase
  all_legs,     // every joint moves by the value computed with one common coefficient (and phase)
  geometry,     // a dimension of the listed legs (all six when none listed) changes by the value
  platform,     // the platform frame is displaced by the value, along/about its own axes
  measurement,  // the instrument: its frame, scale, timing, or the alignment of its rows
};
const char* to_string(SynthesisSite site);
// Throws InvalidInput(pointer, name, ...) for an unknown name.
SynthesisSite synthesis_site_from_string(const std::string& name, const std::string& pointer);

// Shaping functions f(s) of a signal s (each reads s − centre; centre 0 unless given).
enum class SignalForm {
  linear,      // s
  square,      // s²
  cube,        // s³
  abs,         // |s|
  sign,        // sign(s) (0 at 0)
  sine,        // sin(2π·s/period + phase)
  cosine,      // cos(2π·s/period + phase)
  saturating,  // 1 − exp(−s/time_constant)  (a first-order step response in s)
  decay,       // exp(−s/time_constant)
  lag,         // first-order low-pass of s in time: dy/dt = (s − y)/time_constant (s); y = 0 at t = 0
  step,        // 1 where s ≥ threshold, else 0
  tanh,        // tanh(s/scale)
  gaussian,    // exp(−(s/scale)²): a bump of half-width `scale` about the centre
};
const char* to_string(SignalForm form);
SignalForm signal_form_from_string(const std::string& name, const std::string& pointer);

struct SignalFactor {
  std::string signal = "one";  // one of synthesis_signal_names()
  SignalForm form = SignalForm::linear;
  double period = 0.0;         // sine, cosine: in the signal's unit
  double phase_rad = 0.0;      // sine, cosine
  bool draw_phase = false;     // sine, cosine: draw the phase from the seed (per leg at the leg site)
  double time_constant = 0.0;  // saturating, decay: in the signal's unit; lag: seconds
  double threshold = 0.0;      // step
  double scale = 1.0;          // tanh, gaussian
  double centre = 0.0;         // every form: f(s − centre), in the signal's unit
};

// One concealed effect. Its value at a stop (and leg) is size · Π factors; what the value moves
// depends on the site's target:
//   leg, all_legs: "joint_mm" (mm along the actuator axis);
//   geometry: "bar_length_mm", "base_radial_mm" (anchor moved away from the anchors' centroid in
//     x, y), "base_tangential_mm" (anchor moved about that centroid: z × radial, counter-clockwise
//     seen from above), "base_anchor_{x,y,z}_mm", "platform_radial_mm" (platform joint moved away from the
//     platform origin in x, y), "platform_joint_{x,y,z}_mm";
//   platform: "{x,y,z}_mm" (along the platform's axes), "{rx,ry,rz}_rad" (about them);
//   measurement: "frame_{x,y,z}_mm" (instrument frame offset in B), "frame_{rx,ry,rz}_rad"
//     (instrument rotated about the home point), "frame_scale" (p − home scaled by 1 + value),
//     "timing_lag" (the reading is taken `value` of the last move early: p + value·(p_prev − p)),
//     "row_shift" (the row holds the reading of the stop round(value) rows earlier).
struct ConcealedEffect {
  std::string effect;          // the truth's name (a library name when `library`)
  bool library = false;        // a library effect with constants the tool is not told
  SynthesisSite site = SynthesisSite::leg;
  std::string target = "joint_mm";
  std::vector<int> legs;       // 0-based; leg: required; geometry: empty = all six; others: empty
  double size = 0.0;
  std::string size_unit;       // as the truth reports it, e.g. "amplitude_mm"
  std::string signal_family;   // the signal that predicts it (empty: from the first factor's signal)
  std::vector<std::pair<std::string, double>> constants;  // the untold constants, for the truth
  std::vector<SignalFactor> factors;
};

// What the synthesizer knows of the machine at a stop, the signals the factors read.
struct StopSignals {
  int stop_index = 0;
  double t_s = 0.0;                 // time since the recording began
  double dt_s = 0.0;                // since the previous stop (since 0 for the first)
  double temperature_rise_K = 0.0;  // the machine's true temperature minus 20 °C
  double load_N = 0.0;
  JointVector q_mm = JointVector::Zero();                  // commanded joints
  JointVector direction = JointVector::Ones();             // +1 / −1, homed from below
  JointVector reversal_travel_mm = JointVector::Zero();    // |q − q at the last reversal|
  JointVector move_mm = JointVector::Zero();               // q − previous q
  JointVector velocity_mm_per_s = JointVector::Zero();     // move / move time
  JointVector accumulated_travel_mm = JointVector::Zero(); // Σ |move| since the start
  Vector6 pose_offset = Vector6::Zero();  // commanded pose − home (x, y, z mm; rx, ry, rz rad)
  Vector6 pose_move = Vector6::Zero();    // commanded pose − the previous stop's (home before the first)
};

// t_s, t_h, stop_index, temperature_rise_K, load_N, q_mm, direction, reversal_travel_mm, move_mm,
// velocity_mm_per_s, accumulated_travel_mm, pose_{x,y,z}_mm, pose_{rx,ry,rz}_rad,
// pose_move_{x,y,z}_mm, pose_move_{rx,ry,rz}_rad, one.
const std::vector<std::string>& synthesis_signal_names();
// The contract's signal family of a signal name ("time", "joint", ...).
std::string signal_family_of(const std::string& signal);
// The effect's signal family: its own when set, else its first factor's (a periodic form of q_mm is
// "screw_phase"; no factor: "order" for a row shift, "velocity" for a timing lag, else "pose").
std::string signal_family_of(const ConcealedEffect& effect);
// The signal's value at the stop for leg `leg` (0-based; legless signals ignore it).
double synthesis_signal(const StopSignals& s, const std::string& signal, int leg);
// The targets of a site (as listed above).
const std::vector<std::string>& effect_targets(SynthesisSite site);

// Throws InvalidInput(pointer + "/...", value, reason) for an unknown signal, form, target, bad
// legs, a non-positive period or time constant, a non-finite size.
void validate_concealed_effect(const ConcealedEffect& effect, const std::string& pointer);

// The running value of one effect: call value() once per stop, in execution order (lag filters
// keep their state). phases_rad: per factor, the phase per leg (drawn or given).
class ConcealedEffectRun {
 public:
  ConcealedEffectRun(const ConcealedEffect& effect, std::vector<JointVector> phases_rad);
  // The value per leg at this stop (legless signals give the same value on every leg).
  JointVector value(const StopSignals& s);

 private:
  const ConcealedEffect* effect_;
  std::vector<JointVector> phases_rad_;
  std::vector<JointVector> lag_state_;
};

}  // namespace hexaglide
