// The check that a sealed set's hidden effects are really in their recordings, without running any
// diagnosis: each effect's own signature (the case minus the same seed without that one effect:
// same stops, same noise draws) against the noise, what of it no geometric calibration can absorb,
// and the CSV's silence about it. Used by the sealed sets' `--check-synthesis`.
#pragma once

#include <vector>

#include "acceptance/discovery_cases.hpp"

namespace hexaglide::discovery {

// One effect's signature in units of the recording's noise (position_noise_mm, rotation_noise_rad;
// the rotation only when the recording has rotation columns).
struct Signature {
  double rms = 0.0;    // the larger of the position's RMS per coordinate / noise_mm and the rotation's / noise_rad
  double worst = 0.0;  // the largest |difference| of one component at one stop / its noise
  // The RMS (as `rms`) of what no geometric calibration can absorb, to first order: the difference
  // with its least-squares fit by the 60 geometric parameters (J_x_params at the nominal, noise-weighted)
  // removed. Kinematics only; nothing of the diagnosis is run.
  double beyond_geometry = 0.0;
};

// The signature of what `with` has and `without` lacks (both the same seed and stops).
Signature signature_over_noise(const SynthesisOptions& with, const SynthesisOptions& without);

// The thresholds: a hidden effect stands above 1.5 × the noise, and above 1.2 × the noise beyond
// the geometry's reach, so that a method that finds nothing keeps at least 1.56 × the noise
// (√(1 + 1.2²)) and cannot pass as discovered.
constexpr double kSignatureOverNoise = 1.5;
constexpr double kBeyondGeometryOverNoise = 1.2;

// Every hidden effect of every seed of `cases`: present, beyond the geometry and not named in the CSV.
// Prints one line per effect and seed and a last line; returns 0 when all pass, 1 otherwise.
int check_synthesis(const std::vector<DiscoveryCase>& cases);

}  // namespace hexaglide::discovery
