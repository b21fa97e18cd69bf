// Geometry readings of the discovery dictionary: one leg's geometric parameter (a column of the
// calibration Jacobian) moving with one of that leg's signals — its direction of travel, the
// saturating travel since its last reversal, the temperature, its axial force, time or its
// accumulated travel — located by a cheap matched-filter pre-scan of the geometry-calibrated
// position residual against the column × signal products (no fit per candidate).
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "hexaglide/diagnosis/physics_effects.hpp"

namespace hexaglide {

// A leg's geometric dimension the family moves: the base anchor radially or tangentially (in the
// base plane; along the axis it would be the joint's own travel, a joint-site reading), the axis
// tilt (t1, t2) and the platform joint (x, y, z in the platform frame). The bar length is not
// moved: it shifts the platform as the leg's joint does, scaled by the bar's cosine to the axis,
// and the held-out stops cannot tell the two apart (discovery_dictionary.cpp, round 3).
enum class GeometryDimension { base_radial, base_tangential, axis_tilt_1, axis_tilt_2, platform_x, platform_y, platform_z };
const char* to_string(GeometryDimension dimension);
// The dimension's direction in the geometric parameter space θ (geometric_parameters.hpp): the
// base anchor's unit radial or tangential vector in the base plane, one axis-tilt angle, or one
// platform-joint coordinate of the leg.
ParameterVector geometry_dimension_direction(const Geometry& geometry, int leg, GeometryDimension dimension);

// The leg's signal x it follows:
//  direction        the sign of the leg's last move (±1, 0 before it first moves);
//  reversal_travel  direction·(1 − exp(−s/s0)), s the travel since the last reversal, s0 a constant;
//  temperature      temp_C − its first value;
//  load             the leg's axial force (N), force_per_load·load_N;
//  time             (t − t0)/h;
//  usage            the leg's accumulated travel Σ|Δq| from the first stop, in m.
enum class GeometrySignal { direction, reversal_travel, temperature, load, time, usage };
const char* to_string(GeometrySignal signal);

struct GeometryCandidate {
  int leg = 0;  // 0-based
  GeometryDimension dimension = GeometryDimension::base_radial;
  GeometrySignal signal = GeometrySignal::direction;
  double constant = 0.0;   // reversal_travel: s0 (mm); 0 otherwise
  double statistic = 0.0;  // the pre-scan's T
};

// The pre-scan. For every leg, dimension and signal the recording has (reversal_travel at
// s0 = 1, 3 and 10 mm, the best kept): c_k the position part of the nominal geometry's J_x_params
// at stop k times the dimension's direction in the parameter space, j_k that of the leg's joint
// zero offset (the leg's joint moving along its axis), x_k the signal less its mean over the stops
// whose geometry-calibrated position residual r_k is finite (the mean is a static deviation, which
// the calibration has already taken); a_k = (c_k − α·j_k)·x_k, α the least-squares share of
// j_k·x_k in c_k·x_k, so that what a joint-site reading of the same leg and signal (a backlash, a
// lost motion, a thermal growth, a compliance) explains does not count; T = (Σ a_k·r_k)² /
// (σ² Σ |a_k|²), σ² the residual's variance per component. Kept: T above 30 (χ²₁ tail 4e-8, a
// false alarm below 2e-5 over the ≈ 300 tests), the `count` strongest, strongest first. Empty
// with fewer than 50 such stops or no residual.
std::vector<GeometryCandidate> geometry_signal_candidates(const EffectSignals& signals, const Geometry& nominal,
                                                          int count = 3);

// The family's term for one candidate: site geometry, one coefficient (the dimension's change per
// unit of the signal), δpose = J_x_params·d·x(stop) with d the dimension's direction; its leg
// is the finding's leg. reversal_travel scans s0 on the lost-motion grid.
std::shared_ptr<const PhysicsEffect> geometry_signal_effect(const EffectSignals& signals, const Geometry& nominal,
                                                            const GeometryCandidate& candidate);

// The dictionary's geometry-signal family, appended to `out` (discovery_dictionary registers it
// with this one call): one term per pre-scan candidate.
void add_geometry_signal_families(const EffectSignals& signals, const Geometry& nominal,
                                  std::vector<std::shared_ptr<const PhysicsEffect>>& out);

}  // namespace hexaglide
