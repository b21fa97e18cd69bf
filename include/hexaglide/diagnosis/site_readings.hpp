// The readings of one fitted response at the other sites of the chain (the site decision's rivals).
#pragma once

#include <memory>
#include <vector>

#include "hexaglide/diagnosis/physics_effects.hpp"

namespace hexaglide {

// A kept term's fitted response read at another site. The response is the term's correction at
// every stop with its fitted coefficients beta, reduced to one series g(stop) (normalised to
// max |g| = 1): for an all-legs term, its joint correction (the same on every leg, else there is
// no single series and nothing is returned); for a platform or measurement term, its position
// correction along the direction it moves most (the principal direction over the stops). The
// readings, each one coefficient per direction it acts along:
//  - all_legs:    dq_i = c * g on every leg (on vertical axes a z translation of the platform);
//  - measurement: d(x, y, z)_measured = (a, b, c) * g (the instrument's frame moving);
//  - geometry:    every bar's length changes by c * g (unlike a translation at tilted poses).
// The source's own site is left out; a geometry source is not read elsewhere (its response
// depends on the pose Jacobian). The series came from the source's coefficients, so a reading
// counts them as its constants (PhysicsEffect::constant_count). The site decision uses these
// readings as witnesses only: one the kept reading does not beat significantly shows that the
// recording cannot tell the sites apart; it never takes the finding.
std::vector<std::shared_ptr<const PhysicsEffect>> site_readings(const PhysicsEffect& source, const double* beta,
                                                                const EffectSignals& signals);

// The readings of a pose-family term's signal at the geometry: every bar's length changing with one
// pose component (x, y, z, rx, ry, rz, each centred on its mean over the stops; one coefficient,
// no constant). A dimension of every leg that follows the pose (a joint whose axes do not meet,
// leaning the bars as the platform turns) against a platform or instrument reading of the pose.
// Empty unless the source reads the pose (signal family "pose") at a site other than the geometry.
std::vector<std::shared_ptr<const PhysicsEffect>> signal_site_readings(const PhysicsEffect& source, const EffectSignals& signals);

// The readings of a per-leg effect's own basis series at the shared sites (all legs, the
// measurement, the geometry; as site_readings reads a response there), when it is one series on
// every leg of `legs` (a one-coefficient effect whose basis does not depend on the leg, such as a
// screw's thermal growth along the temperature or time): the same signal read at one shared site
// instead of leg by leg. The series is normalised to max |g| = 1 and shaped by the source's
// constants only (its constant count; the coefficients are the reading's own). Empty for a source
// not at the leg site, with more than one coefficient per leg, on fewer than two legs, or whose
// basis differs between the legs (a backlash follows each leg's own direction of travel).
std::vector<std::shared_ptr<const PhysicsEffect>> leg_response_site_readings(const PhysicsEffect& source,
                                                                             const std::vector<int>& legs,
                                                                             const EffectSignals& signals);

// The readings of a per-leg effect's basis with one set of coefficients shared by every leg, each
// leg along its own signal (identical per-leg coefficients collapsed into one common effect):
//  - all_legs: dq_i = sum_q c_q * b_q(stop, i) on every leg i (b the source's basis);
//  - geometry: every bar i's length changes by sum_q c_q * b_q(stop, i) (the geometric explanation).
// The source's constants shaped the basis (counted as each reading's constants). Empty for a
// source not at the leg site, with more than eight coefficients per leg, or for fewer than two
// stops. The readings keep a pointer to the source: it must outlive them.
std::vector<std::shared_ptr<const PhysicsEffect>> leg_basis_shared_readings(const PhysicsEffect& source,
                                                                            const EffectSignals& signals);

// The readings of a per-leg effect's response on one leg along the other signals of that leg: the
// joint of leg `leg` (0-based) drifting in proportion to one signal from its value at the first
// stop, dq = c * (x(stop) - x(first stop)), one coefficient, no constant. The signals: the leg's
// accumulated travel (sum of |moves|, mm), the running time (t_s), the temperature (temp_C) and the
// load (load_N), where recorded; each is kept only when its series is correlated with the source's
// response on that leg (|Pearson r| >= min_abs_correlation over the stops) and is not the source's
// own signal (PhysicsEffect::signal_name). A library effect along time and a leg's usage both grow with the stops: these are the
// readings the held-out stops must tell apart. Empty for a source not at the leg site.
std::vector<std::shared_ptr<const PhysicsEffect>> leg_signal_readings(const PhysicsEffect& source, int leg,
                                                                      const EffectSignals& signals,
                                                                      double min_abs_correlation = 0.5);

// The scalar response of a kept term, the series every site reading below is refitted with: the
// term's correction at every stop with its fitted coefficients (beta: one pointer per entry of
// `legs` for a leg-site term, else one), reduced to one series: at the joints the correction of
// the leg it is largest on (all legs: leg 1's, the same on every leg); at the platform or the
// instrument the position correction along the direction it moves most (as site_readings). The
// series is normalised to max |g| = 1; empty for a geometry term (its response needs the pose
// Jacobian), a term with no correction, or mismatched inputs.
std::vector<double> term_response_series(const PhysicsEffect& source, const std::vector<int>& legs,
                                         const std::vector<const double*>& beta, const EffectSignals& signals);

// The same series g read at every site that can carry it, one coefficient each:
//  - leg i (i = 1..6): dq_i = c * g on that leg alone;
//  - all legs: dq_i = c * g on every leg;
//  - platform axis x, y, z: the platform displaced by c * g along its own axis (R_BP's column at the
//    commanded pose, as a platform error acts); rx, ry, rz: turned by c * g about that axis;
//  - instrument frame x, y, z: the reading offset by c * g along the base axis;
//  - geometry: for the source's legs (`legs`, or its acting_legs()), each leg's bar length and its
//    platform joint's x, y, z (in the platform frame) changing by c * g; for a term on no legs, every
//    bar's length alike (every platform joint moved alike along a platform axis is the platform
//    displaced along it, the same field to first order: the platform reading stands for it).
// The source's own reading is left out where it is the same field (its own single leg, all legs
// for an all-legs source). `shaped_parameters`: how many of the source's parameters shaped g (its
// constants, and its coefficients beyond one when g is their fitted combination): counted as
// each reading's constants (PhysicsEffect::constant_count), so a reading's parameters are its one
// coefficient plus these.
std::vector<std::shared_ptr<const PhysicsEffect>> every_site_readings(const PhysicsEffect& source, const std::vector<int>& legs,
                                                                      const std::vector<double>& g, int shaped_parameters,
                                                                      const EffectSignals& signals);

}  // namespace hexaglide
