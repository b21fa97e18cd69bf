// The missing-physics library: effects at every site of the model the nominal kinematics leaves out.
#pragma once

#include <cstdint>
#include <cstring>
#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include "hexaglide/diagnosis/recording.hpp"
#include "hexaglide/kinematics/jacobians.hpp"

namespace hexaglide {

// Per-stop series an effect derives from the signals (a lagged temperature, a time response),
// computed once per key and kept with the signals; thread-safe. A copy starts empty.
class SeriesCache {
 public:
  SeriesCache() = default;
  SeriesCache(const SeriesCache&) {}
  SeriesCache& operator=(const SeriesCache&) {
    std::lock_guard<std::mutex> lock(mutex_);
    series_.clear();
    return *this;
  }
  // The key of a series that depends on one real constant: the name and the constant's exact bits
  // in hexadecimal (built on every basis call, so no decimal formatting).
  static std::string key(const char* name, double value) {
    std::uint64_t bits = 0;
    std::memcpy(&bits, &value, sizeof bits);
    std::string text(name);
    text.push_back(' ');
    for (int shift = 60; shift >= 0; shift -= 4) text.push_back("0123456789abcdef"[(bits >> shift) & 0xFu]);
    return text;
  }
  const std::vector<double>& get(const std::string& key, const std::function<std::vector<double>()>& make) const {
    std::lock_guard<std::mutex> lock(mutex_);
    auto it = series_.find(key);
    if (it == series_.end()) it = series_.emplace(key, make()).first;
    return it->second;
  }

 private:
  mutable std::mutex mutex_;
  mutable std::map<std::string, std::vector<double>> series_;
};

// First-order response: the low-pass of x with time constant tau_s over the stops' times.
std::vector<double> first_order_lag(const std::vector<double>& x, const std::vector<double>& time_s, double tau_s);

// A local basis or usage response found by the matched-filter pre-scan of the residual
// (local_basis_candidates, local_bases.hpp).
struct LocalBasisCandidate {
  // Per leg: "travel" (a leg's q_mm), "travel_since_reversal", "accumulated_travel", "usage" (a
  // response to the accumulated travel); one per stop: "time" (t_s, else the stop index),
  // "mean_travel" (the six legs' mean q), "load_N", "temp_C", "pose_x" .. "pose_rz" (commanded).
  std::string signal;
  // "step" (tanh), "ramp" (softplus), "bump" (Gaussian), "saturating" (1 − exp(−x/centre)); usage:
  // "level", "direction".
  std::string shape;
  int leg = -1;        // the leg whose signal it is; −1: every leg alike (the all-legs reading)
  double centre = 0.0;  // in the signal's unit (mm, N, °C, rad, s, stop); usage, saturating: the constant
  double width = 0.0;   // in the signal's unit; 0 for usage and saturating
  double score = 0.0;   // the matched-filter statistic over the noise floor's variance (χ²-like)
  double lag_s = 0.0;   // temp_C: the first-order lag (s) of the temperature it runs along; 0 none
};

// The signals of one recording that effects read, computed once (index: stop, then leg).
struct EffectSignals {
  std::vector<JointVector> q_mm;  // commanded joint travel
  MotionHistory history;
  std::vector<double> time_s;         // the t_s column; empty if absent
  std::vector<double> temperature_C;  // the temp_C column; empty if absent
  std::vector<double> load_N;         // the load_N column; empty if absent
  // Axial force (N) each actuator carries per newton of load_N: the load is a downward force on
  // the platform origin, and the actuator forces τ balance it through the statics of the legs,
  // J_q_xᵀ·τ = (0, 0, 1 N, 0, 0, 0), with J_q_x of the geometry and poses last given to
  // update_leg_forces (the load sharing is sensitive to the geometry: use the calibrated one).
  std::vector<JointVector> force_per_load;
  double screw_lead_mm = 10.0;
  std::vector<Pose> nominal_poses;     // FK of the nominal geometry at the commanded joints
  std::vector<Covariate> covariates;   // every covariate column of the recording
  // Periods (mm) the joint residuals repeat with, found by the periodogram of each leg's residual
  // after geometric calibration (the candidates lead_periodic scans besides screw_lead_mm).
  std::vector<double> candidate_periods_mm;
  // Periods (s) the position residual repeats with in time, found by the periodogram of the
  // geometry-calibrated residual against t_s (residual_time_periods, discovery_dictionary.hpp):
  // the periods the dictionary's periodic-in-time terms scan.
  std::vector<double> candidate_periods_s;
  // Stops (0-based, the first of the new level) where the position residual most likely steps
  // once in stop order, found by the cumulative sums of the geometry-calibrated residual
  // (residual_change_points, discovery_dictionary.hpp): the breaks the dictionary's step terms scan.
  std::vector<int> candidate_break_stops;
  // The geometry-calibrated pose residual (measured − predicted: x, y, z mm, rx, ry, rz rad) on
  // the training stops, NaN where a component was not measured, the prediction failed or the stop
  // is held out: the pose-site scans of the discovery dictionary read it (residual_pose_periods,
  // residual_pose_products, discovery_dictionary.hpp). Empty: no pose-site scan.
  std::vector<Vector6> geometry_residual;
  // Where a local basis (a smooth step, ramp or bump along a leg's travel or in time) and a usage
  // response (to the accumulated travel) stand out of the geometry-calibrated position residual
  // (local_basis_candidates, local_bases.hpp): the local and usage families of the dictionary are
  // made only for these, and scan their constant around them.
  std::vector<LocalBasisCandidate> candidate_local_bases;
  SeriesCache cache;

  int stop_count() const { return static_cast<int>(q_mm.size()); }
};

// nominal_poses: the nominal geometry's FK of every stop's commanded joints (for the statics).
EffectSignals effect_signals(const Recording& recording, const Geometry& nominal,
                             const std::vector<Pose>& nominal_poses, double screw_lead_mm);

// Recomputes force_per_load (if the recording has load_N) from the statics of `geometry` at each
// stop's pose and joint travel (mm). A stop whose pose is singular gets zero force.
void update_leg_forces(EffectSignals& signals, const Geometry& geometry, const std::vector<Pose>& poses,
                       const std::vector<JointVector>& q_mm);

struct NamedValue {
  std::string name;  // with its unit, e.g. "dead_band_mm"
  double value = 0.0;
  double uncertainty = 0.0;  // one standard deviation
};

// Where in the chain commanded joints → actuators → geometry → platform pose → measurement an
// effect acts.
enum class ModelSite {
  leg,          // one leg's joint travel (a term per leg)
  all_legs,     // every leg's joint travel with one common set of coefficients
  geometry,     // a dimension of the geometry changing with a signal
  platform,     // the platform pose itself
  measurement,  // the instrument: its frame, timing, alignment with the commanded rows
};
const char* to_string(ModelSite site);

// One effect, linear in a few coefficients β once its nonlinear constant (if any) is fixed.
//  - Joint sites (leg, all_legs): a correction of the joint travel, δq_leg(stop) = Σ_k β_k·b_k(stop, leg);
//    the machine's joint sits at S + (q + δq_offset + δq)·s. A leg-site term is one leg's; an
//    all-legs term applies the same β to every leg's basis.
//  - Pose sites (geometry, platform, measurement): a change of the predicted measurement,
//    δ(x, y, z mm, rx, ry, rz rad) = Σ_k β_k·a_k(stop), a_k written by pose_basis (to first order
//    in β; a geometry term's a_k is J_x_params times the direction of the dimension it changes).
// A form with a nonlinear constant (a screw lead, a time constant) scans it: constant_grid gives
// the values to try, with_constant makes the effect at one value (the fit refines the best and
// reports it with its uncertainty). Adding an effect is one subclass registered in one place
// (the library below, or the discovery dictionary).
class PhysicsEffect {
 public:
  virtual ~PhysicsEffect() = default;
  // The library name, or for a discovered term a descriptive name (never a library name).
  virtual const char* name() const = 0;
  virtual bool library() const { return true; }
  virtual ModelSite site() const { return ModelSite::leg; }
  // Coefficients of one term (per leg for a leg-site effect).
  virtual int parameters_per_leg() const = 0;
  // False (and why_not set) when the recording lacks a signal the effect reads.
  virtual bool applicable(const EffectSignals& signals, std::string* why_not = nullptr) const = 0;
  // Joint sites: writes parameters_per_leg() values b_k(stop, leg).
  virtual void basis(const EffectSignals& signals, int stop, int leg, double* b) const = 0;
  // Pose sites: writes the 6 × parameters_per_leg() matrix a (column-major) at the stop, given the
  // predicted pose's parameter Jacobian. Default: zeros.
  virtual void pose_basis(const EffectSignals& signals, int stop, const ParameterJacobian& J_x_params, double* a) const;
  // The effect reads EffectSignals::force_per_load (so the statics are refreshed with the fit).
  virtual bool reads_leg_forces() const { return false; }
  // Names (with units) of the coefficients β_k.
  virtual std::vector<std::string> coefficient_names(const EffectSignals& signals) const = 0;
  // The parameters as reported, the first being the effect's size, with one-sigma uncertainties
  // from the coefficients' covariance (row-major k × k). Default: the coefficients themselves.
  virtual std::vector<NamedValue> reported_parameters(const EffectSignals& signals, const double* beta,
                                                      const double* covariance) const;
  // The signal a plot of the leg's residual is drawn against, and its name with unit.
  virtual std::string signal_name(const EffectSignals& signals) const = 0;
  virtual double signal(const EffectSignals& signals, int stop, int leg) const = 0;
  // The family of that signal ("time", "joint", "direction", ... as in residual_structure.hpp).
  virtual std::string signal_family(const EffectSignals& signals) const;
  // What the nominal model assumed and what is really happening, in one sentence.
  virtual std::string physics(const EffectSignals& signals) const = 0;
  // How the residual of leg `leg` (0-based; −1 for a term that is not per leg) shows the effect.
  virtual std::string evidence_phrase(const EffectSignals& signals, int leg) const = 0;
  // The correction as a formula, e.g. "dq = -b/2 * direction".
  virtual std::string formula(const EffectSignals& signals) const;
  // Its nonlinear constant: name with unit (empty: none), value and 1σ (0 until fitted).
  virtual std::string constant_name() const { return ""; }
  // How many nonlinear constants the form was chosen with (its scanned constant and any other
  // picked on a grid, such as a local basis's width): counted with the coefficients when a
  // library effect and a discovered reading are compared at equal parameters.
  virtual int constant_count() const { return (constant_name().empty() ? 0 : 1) + (second_constant_name().empty() ? 0 : 1); }
  virtual double constant() const { return 0.0; }
  virtual double constant_uncertainty() const { return 0.0; }
  virtual bool constant_log_scale() const { return false; }
  // The constant takes discrete values only (a stop index): its grid is scanned without
  // refinement and its 1σ is read from the profile of the screening BIC over the grid.
  virtual bool constant_discrete() const { return false; }
  virtual std::vector<double> constant_grid(const EffectSignals&) const { return {}; }
  // The value that needs no fit (the declared lead; 0 for the linear form), NaN if none: any other
  // value counts as one more fitted parameter in the information criterion.
  virtual double nominal_constant(const EffectSignals&) const;
  virtual std::shared_ptr<const PhysicsEffect> with_constant(double value, double uncertainty) const;
  // A second nonlinear constant (a local basis's width; empty name: none), scanned on its grid
  // at the best first constant, then the first scanned again at the best second (coordinate
  // descent, screen_family); with_second_constant keeps the first constant and its grid.
  virtual std::string second_constant_name() const { return ""; }
  virtual double second_constant() const { return 0.0; }
  virtual double second_constant_uncertainty() const { return 0.0; }
  virtual std::vector<double> second_constant_grid(const EffectSignals&) const { return {}; }
  virtual std::shared_ptr<const PhysicsEffect> with_second_constant(double, double) const { return nullptr; }
  // Physically implausible fitted coefficients (a negative dead band, a screw shrinking as it warms):
  // the reason, else empty. beta: this term's coefficients.
  virtual std::string implausibility(const EffectSignals& signals, const double* beta) const;
  // A pose-site term that changes a dimension of some legs only (one bar's length): those legs
  // (0-based), reported as the finding's legs. Default: none.
  virtual std::vector<int> acting_legs() const { return {}; }
  // Rival readings of one residual share a group ("travel P2": a per-leg travel polynomial, one
  // common to all legs and a dimension of the geometry changing with the travel; "direction";
  // "time"; "scale"); decide_rival_readings (effect_selection.hpp) weighs a kept term against the
  // others of its group on the held-out stops. Empty: none.
  virtual std::string rival_group() const { return ""; }
};

// backlash, lead_scale, lead_periodic, thermal_growth, compliance (in this order).
const std::vector<const PhysicsEffect*>& physics_effect_library();
// The effect called `name`, or nullptr.
const PhysicsEffect* find_physics_effect(const std::string& name);
// The library effect `name` at a value of its nonlinear constant (lead_periodic: lead_mm;
// thermal_growth: time_constant_s, 0 for the linear form), or nullptr.
std::shared_ptr<const PhysicsEffect> library_effect_with_constant(const std::string& name, double value,
                                                                  double uncertainty = 0.0);

}  // namespace hexaglide
