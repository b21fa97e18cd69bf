// Synthetic recordings: a machine with drawn geometric errors and hidden effects, measured noisily.
#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "hexaglide/kinematics/geometric_parameters.hpp"
#include "hexaglide/diagnosis/recording.hpp"
#include "hexaglide/diagnosis/synthesis_effects.hpp"
#include "hexaglide/study/tolerance_study.hpp"

namespace hexaglide {

enum class TrajectoryPattern {
  random_stops,    // every stop drawn uniformly in the box around home
  back_and_forth,  // sweeps along random segments, out and back, twice each
  grid,            // a 5 × 5 × 3 grid in serpentine order, each pass at a newly drawn rotation
};
const char* to_string(TrajectoryPattern pattern);
// Throws InvalidInput(pointer, name, ...) for an unknown name.
TrajectoryPattern trajectory_pattern_from_string(const std::string& name, const std::string& pointer);

// An effect hidden in the machine. size: backlash — dead band, mm; lead_scale — lead scale error,
// mm/mm; lead_periodic — amplitude, mm (a phase per leg is drawn from the seed); thermal_growth —
// mm per K of temperature rise (mm per hour of running time when no temperature is recorded);
// compliance — mm of drive deflection per N of axial force.
// The library effects the synthesizer simulates (its own code, not the diagnosis' effect classes).
const std::vector<std::string>& synthesized_library_effects();

struct HiddenEffect {
  std::string effect;
  std::vector<int> legs;  // 0-based
  double size = 0.0;
};

struct SynthesisOptions {
  int stops = 1000;
  TrajectoryPattern pattern = TrajectoryPattern::random_stops;
  Tolerances geometric_errors;  // half-widths as in the tolerance study (ISO 2768-f: paper_tolerances)
  std::vector<HiddenEffect> effects;
  // Effects composed of generic parts (synthesis_effects.hpp), at any site, on top of `effects`.
  std::vector<ConcealedEffect> concealed;
  double position_noise_mm = 0.005;    // standard deviation per coordinate
  double rotation_noise_rad = 5e-5;    // standard deviation per Euler angle
  bool record_rotation = true;         // write rx_deg, ry_deg, rz_deg
  bool record_temperature = true;      // write temp_C (a warm-up of about 4 K)
  bool record_load = true;             // write load_N (a downward load of 0..250 N per stop)
  double screw_lead_mm = 10.0;
  double half_range_xy_mm = 30.0;       // stops within home ± this in x and y
  double half_range_z_mm = 40.0;        // and in z (most of a calibration run's value is in z)
  double half_range_rotation_rad = 0.0523598775598;  // ±3° per Euler angle
  std::uint64_t seed = 1;
};

// The hidden truth, to be kept apart from the recording.
struct SynthesisTruth {
  Geometry geometry;  // the machine's real geometry
  ParameterVector geometry_delta = ParameterVector::Zero();  // θ of the real geometry (joint zeros included)
  std::vector<HiddenEffect> effects;
  JointVector periodic_phase_rad = JointVector::Zero();  // lead_periodic: δq = A·sin(2πq/lead + phase)
  std::vector<ConcealedEffect> concealed;
  // Per concealed effect, per factor: the phase per leg (rad) of periodic forms, drawn or given.
  std::vector<std::vector<JointVector>> concealed_phase_rad;
  SynthesisOptions options;
};

struct SynthesizedRecording {
  Recording recording;
  SynthesisTruth truth;
  bool cancelled = false;  // the progress hook stopped it: the recording holds the stops done
};

// Draws the real geometry from options.geometric_errors, the stops from the pattern (commanded
// joints: the nominal IK of each target pose), runs the hidden effects on the real joints, solves
// the real platform pose by FK and adds Gaussian measurement noise. Concealed effects act at their
// site: on the joints before FK, on the stop's geometry used by FK, on the platform pose after it,
// or on the instrument's reading before the noise. The same seed gives the same recording (and
// options without concealed effects give the recordings they gave before those existed).
// Throws InvalidInput ("/effects/0/legs/1", "/concealed/0/factors/1/signal", "/stops", ...).
SynthesizedRecording synthesize_recording(const Geometry& nominal, const SynthesisOptions& options);

// The same with a progress hook, called after each stop with (stops done, total) from the calling
// thread; returning false cancels: the result has cancelled = true and the stops done so far.
// While it returns true the result is the one without the hook.
using SynthesisProgress = std::function<bool(int, int)>;
SynthesizedRecording synthesize_recording(const Geometry& nominal, const SynthesisOptions& options,
                                          const SynthesisProgress& progress);

}  // namespace hexaglide
