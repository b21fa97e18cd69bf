#include "hexaglide/diagnosis/physics_effects.hpp"

#include <Eigen/LU>
#include <cmath>
#include <cstdio>
#include <limits>

#include "hexaglide/number_text.hpp"
#include "hexaglide/kinematics/jacobians.hpp"
#include "hexaglide/units.hpp"

namespace hexaglide {
namespace {

std::string leg_name(int leg) { return "leg " + std::to_string(leg + 1); }

class Backlash final : public PhysicsEffect {
 public:
  const char* name() const override { return "backlash"; }
  std::string rival_group() const override { return "direction"; }
  int parameters_per_leg() const override { return 1; }
  bool applicable(const EffectSignals&, std::string*) const override { return true; }
  // The carriage lags the screw by half the dead band on the side it was last driven from.
  void basis(const EffectSignals& s, int stop, int leg, double* b) const override {
    b[0] = -0.5 * s.history.direction[stop][leg];
  }
  std::vector<std::string> coefficient_names(const EffectSignals&) const override { return {"dead_band_mm"}; }
  std::string signal_name(const EffectSignals&) const override { return "direction_of_travel"; }
  double signal(const EffectSignals& s, int stop, int leg) const override { return s.history.direction[stop][leg]; }
  std::string physics(const EffectSignals&) const override {
    return "The nominal model assumes the nut follows the screw exactly; a dead band between screw, nut "
           "and coupling lets the carriage lag half of it behind the commanded position on the side it "
           "was last driven from, so the joint error flips sign with the direction of travel.";
  }
  std::string evidence_phrase(const EffectSignals&, int leg) const override {
    return leg_name(leg) + "'s joint residual flips sign with its direction of travel";
  }
  std::string signal_family(const EffectSignals&) const override { return "direction"; }
  std::string formula(const EffectSignals&) const override { return "dq_i = -dead_band_mm/2 * direction_i"; }
  std::string implausibility(const EffectSignals&, const double* beta) const override {
    return beta[0] < 0.0 ? "a negative dead band (the carriage would lead the screw)" : "";
  }
};

class LeadScale final : public PhysicsEffect {
 public:
  const char* name() const override { return "lead_scale"; }
  std::string rival_group() const override { return "scale"; }
  int parameters_per_leg() const override { return 1; }
  bool applicable(const EffectSignals&, std::string*) const override { return true; }
  void basis(const EffectSignals& s, int stop, int leg, double* b) const override { b[0] = s.q_mm[stop][leg]; }
  std::vector<std::string> coefficient_names(const EffectSignals&) const override {
    return {"scale_error_mm_per_mm"};
  }
  std::string signal_name(const EffectSignals&) const override { return "q_mm"; }
  double signal(const EffectSignals& s, int stop, int leg) const override { return s.q_mm[stop][leg]; }
  std::string physics(const EffectSignals&) const override {
    return "The nominal model assumes each screw advances exactly its nominal lead per turn; a cumulative "
           "lead error makes the real travel longer or shorter than commanded in proportion to the "
           "distance from home.";
  }
  std::string evidence_phrase(const EffectSignals&, int leg) const override {
    return leg_name(leg) + "'s joint residual grows in proportion to its travel from home";
  }
  std::string signal_family(const EffectSignals&) const override { return "joint"; }
  std::string formula(const EffectSignals&) const override { return "dq_i = scale_error * q_i"; }
  std::string implausibility(const EffectSignals&, const double* beta) const override {
    return std::abs(beta[0]) > 5e-3 ? "a lead error above 0.5 % (no ground or rolled screw is that far off)" : "";
  }
};

class LeadPeriodic final : public PhysicsEffect {
 public:
  // lead_mm 0: the recording's declared screw_lead_mm.
  explicit LeadPeriodic(double lead_mm = 0.0, double lead_std_mm = 0.0) : lead_mm_(lead_mm), lead_std_mm_(lead_std_mm) {}
  const char* name() const override { return "lead_periodic"; }
  int parameters_per_leg() const override { return 2; }
  bool applicable(const EffectSignals& s, std::string* why_not) const override {
    if (lead(s) > 0.0) return true;
    if (why_not) *why_not = "the screw lead is not known";
    return false;
  }
  // δq = a·sin(2πq/λ) + c·cos(2πq/λ) = A·sin(2πq/λ + φ).
  void basis(const EffectSignals& s, int stop, int leg, double* b) const override {
    const double angle = 2.0 * kPi * s.q_mm[stop][leg] / lead(s);
    b[0] = std::sin(angle);
    b[1] = std::cos(angle);
  }
  std::vector<std::string> coefficient_names(const EffectSignals&) const override {
    return {"sine_mm", "cosine_mm"};
  }
  std::vector<NamedValue> reported_parameters(const EffectSignals&, const double* beta,
                                              const double* cov) const override {
    const double a = beta[0], c = beta[1];
    const double A = std::hypot(a, c);
    // Delta method: gradients of A and φ = atan2(c, a) with respect to (a, c).
    const double gA[2] = {A > 0 ? a / A : 0.0, A > 0 ? c / A : 0.0};
    const double gP[2] = {A > 0 ? -c / (A * A) : 0.0, A > 0 ? a / (A * A) : 0.0};
    auto variance = [cov](const double* g) {
      return g[0] * g[0] * cov[0] + 2.0 * g[0] * g[1] * cov[1] + g[1] * g[1] * cov[3];
    };
    return {{"amplitude_mm", A, std::sqrt(std::max(0.0, variance(gA)))},
            {"phase_deg", std::atan2(c, a) * kDegPerRad, std::sqrt(std::max(0.0, variance(gP))) * kDegPerRad}};
  }
  std::string signal_name(const EffectSignals&) const override { return "q_mod_lead_mm"; }
  double signal(const EffectSignals& s, int stop, int leg) const override {
    const double r = std::fmod(s.q_mm[stop][leg], lead(s));
    return r < 0.0 ? r + lead(s) : r;
  }
  std::string physics(const EffectSignals& s) const override {
    std::string text = "The nominal model assumes a perfectly uniform screw; thread-form error and screw wobble make "
                       "the nut advance unevenly within each turn, an error that repeats with the screw lead (" +
                       format_number("%.4g", lead(s)) + " mm";
    if (lead_mm_ > 0.0 && std::abs(lead_mm_ - s.screw_lead_mm) > 3.0 * lead_std_mm_ + 1e-3 * s.screw_lead_mm) {
      text += ", found from the residual; the model was told " + format_number("%g", s.screw_lead_mm) + " mm";
    }
    return text + ").";
  }
  std::string evidence_phrase(const EffectSignals& s, int leg) const override {
    return leg_name(leg) + "'s joint residual repeats with its screw position modulo the " +
           format_number("%.4g", lead(s)) + " mm lead";
  }
  std::string signal_family(const EffectSignals&) const override { return "screw_phase"; }
  std::string formula(const EffectSignals& s) const override {
    return "dq_i = A_i * sin(2*pi*q_i/" + format_number("%.4g", lead(s)) + " mm + phase_i)";
  }
  std::string constant_name() const override { return "lead_mm"; }
  double constant() const override { return lead_mm_; }
  double constant_uncertainty() const override { return lead_std_mm_; }
  std::vector<double> constant_grid(const EffectSignals& s) const override {
    std::vector<double> grid = {s.screw_lead_mm};
    for (double p : s.candidate_periods_mm) {
      bool near = false;
      for (double g : grid) near = near || std::abs(p - g) < 0.002 * g;
      if (!near) grid.push_back(p);
    }
    return grid;
  }
  std::shared_ptr<const PhysicsEffect> with_constant(double value, double uncertainty) const override {
    return std::make_shared<LeadPeriodic>(value, uncertainty);
  }
  double nominal_constant(const EffectSignals& s) const override { return s.screw_lead_mm; }

 private:
  double lead(const EffectSignals& s) const { return lead_mm_ > 0.0 ? lead_mm_ : s.screw_lead_mm; }
  double lead_mm_;
  double lead_std_mm_;
};

}  // namespace

std::vector<double> first_order_lag(const std::vector<double>& x, const std::vector<double>& time_s, double tau_s) {
  std::vector<double> out(x.size());
  if (x.empty()) return out;
  out[0] = x[0];
  for (size_t k = 1; k < x.size(); ++k) {
    const double dt = std::max(0.0, time_s[k] - time_s[k - 1]);
    out[k] = out[k - 1] + (1.0 - std::exp(-dt / tau_s)) * (x[k] - out[k - 1]);
  }
  return out;
}

namespace {

class ThermalGrowth final : public PhysicsEffect {
 public:
  // time_constant_s 0: the linear form (the temperature rise, else running time). Otherwise the
  // first-order response: to temp_C (the screw lags the sensor) or, without it, to time (a
  // warm-up that saturates, 1 − exp(−t/τ)).
  explicit ThermalGrowth(double time_constant_s = 0.0, double std_s = 0.0) : tau_s_(time_constant_s), tau_std_s_(std_s) {}
  const char* name() const override { return "thermal_growth"; }
  std::string rival_group() const override { return "time"; }
  int parameters_per_leg() const override { return 1; }
  bool applicable(const EffectSignals& s, std::string* why_not) const override {
    if (!s.temperature_C.empty() || !s.time_s.empty()) {
      if (tau_s_ > 0.0 && s.time_s.empty()) {
        if (why_not) *why_not = "a time constant needs the t_s column";
        return false;
      }
      return true;
    }
    if (why_not) *why_not = "the recording has neither a temp_C nor a t_s column";
    return false;
  }
  void basis(const EffectSignals& s, int stop, int, double* b) const override { b[0] = response(s)[stop]; }
  std::vector<std::string> coefficient_names(const EffectSignals& s) const override {
    if (!s.temperature_C.empty()) return {"growth_mm_per_K"};
    return {tau_s_ > 0.0 ? "growth_mm" : "growth_mm_per_h"};
  }
  std::string signal_name(const EffectSignals& s) const override {
    return s.temperature_C.empty() ? "t_s" : "temp_C";
  }
  double signal(const EffectSignals& s, int stop, int) const override {
    return s.temperature_C.empty() ? s.time_s[stop] : s.temperature_C[stop];
  }
  std::string signal_family(const EffectSignals& s) const override {
    return s.temperature_C.empty() ? "time" : "temperature";
  }
  std::string physics(const EffectSignals& s) const override {
    std::string text = "The nominal model assumes the screws keep their length; drive, bearings and "
                       "surroundings warm the screw, which expands and shifts the nut's position ";
    if (!s.temperature_C.empty()) {
      text += tau_s_ > 0.0 ? "following the temperature (temp_C) with a lag of " + format_number("%.3g", tau_s_ / 60.0) + " min."
                           : "in proportion to the temperature rise (temp_C).";
    } else {
      text += tau_s_ > 0.0 ? "as the machine warms up, approaching its final length with a time constant of " +
                                 format_number("%.3g", tau_s_ / 60.0) + " min (no temperature was recorded)."
                           : "steadily with running time (no temperature was recorded).";
    }
    return text;
  }
  std::string evidence_phrase(const EffectSignals& s, int leg) const override {
    return leg_name(leg) + "'s joint residual drifts with " +
           (s.temperature_C.empty() ? std::string("time (t_s)") : std::string("the temperature (temp_C)"));
  }
  std::string formula(const EffectSignals& s) const override {
    const std::string tau = format_number("%.4g", tau_s_);
    if (!s.temperature_C.empty()) {
      return tau_s_ > 0.0 ? "dq_i = g_i * (lag(temp_C, " + tau + " s) - lag(temp_C)_0)" : "dq_i = g_i * (temp_C - temp_C_0)";
    }
    return tau_s_ > 0.0 ? "dq_i = g_i * (1 - exp(-(t - t0)/" + tau + " s))" : "dq_i = g_i * (t - t0)/h";
  }
  std::string constant_name() const override { return "time_constant_s"; }
  double constant() const override { return tau_s_; }
  double constant_uncertainty() const override { return tau_std_s_; }
  bool constant_log_scale() const override { return true; }
  std::vector<double> constant_grid(const EffectSignals& s) const override {
    if (s.time_s.size() < 2) return {};
    const double span = s.time_s.back() - s.time_s.front();
    if (!(span > 0.0)) return {};
    std::vector<double> grid = {0.0};
    for (double f : {0.03, 0.06, 0.12, 0.25, 0.5, 1.0, 2.0}) grid.push_back(f * span);
    return grid;
  }
  std::shared_ptr<const PhysicsEffect> with_constant(double value, double uncertainty) const override {
    return std::make_shared<ThermalGrowth>(value, uncertainty);
  }
  double nominal_constant(const EffectSignals&) const override { return 0.0; }
  std::string implausibility(const EffectSignals&, const double* beta) const override {
    return beta[0] < 0.0 ? "the screw would shrink as it warms (steel grows about 11.5 um per m and K)" : "";
  }

 private:
  const std::vector<double>& response(const EffectSignals& s) const {
    return s.cache.get(SeriesCache::key("thermal_growth", tau_s_), [&] {
      const size_t n = s.q_mm.size();
      std::vector<double> out(n, 0.0);
      if (!s.temperature_C.empty()) {
        const std::vector<double> T = tau_s_ > 0.0 ? first_order_lag(s.temperature_C, s.time_s, tau_s_) : s.temperature_C;
        for (size_t k = 0; k < n; ++k) out[k] = T[k] - T[0];
      } else if (!s.time_s.empty()) {
        for (size_t k = 0; k < n; ++k) {
          const double t = s.time_s[k] - s.time_s[0];
          out[k] = tau_s_ > 0.0 ? 1.0 - std::exp(-t / tau_s_) : t / 3600.0;
        }
      }
      return out;
    });
  }
  double tau_s_;
  double tau_std_s_;
};

class Compliance final : public PhysicsEffect {
 public:
  const char* name() const override { return "compliance"; }
  int parameters_per_leg() const override { return 1; }
  bool applicable(const EffectSignals& s, std::string* why_not) const override {
    if (!s.load_N.empty()) return true;
    if (why_not) *why_not = "the recording has no load_N column";
    return false;
  }
  // The drive shortens by compliance × its axial force τ (τ > 0 pushes towards +q).
  void basis(const EffectSignals& s, int stop, int leg, double* b) const override {
    b[0] = -s.force_per_load[stop][leg] * s.load_N[stop];
  }
  std::vector<std::string> coefficient_names(const EffectSignals&) const override {
    return {"compliance_mm_per_N"};
  }
  std::string signal_name(const EffectSignals&) const override { return "leg_force_N"; }
  double signal(const EffectSignals& s, int stop, int leg) const override {
    return s.force_per_load[stop][leg] * s.load_N[stop];
  }
  std::string physics(const EffectSignals&) const override {
    return "The nominal model assumes rigid legs; the load on the platform (load_N) puts each drive under "
           "the axial force the statics of the legs assign it, and screw, nut and bearings yield "
           "elastically in proportion to that force.";
  }
  std::string evidence_phrase(const EffectSignals&, int leg) const override {
    return leg_name(leg) + "'s joint residual follows the axial force the load puts on it";
  }
  bool reads_leg_forces() const override { return true; }
  std::string signal_family(const EffectSignals&) const override { return "load"; }
  std::string formula(const EffectSignals&) const override { return "dq_i = -compliance_i * tau_i(load_N)"; }
  std::string implausibility(const EffectSignals&, const double* beta) const override {
    return beta[0] < 0.0 ? "a negative compliance (the drive would lengthen against its load)" : "";
  }
};

}  // namespace

const char* to_string(ModelSite site) {
  switch (site) {
    case ModelSite::leg: return "leg";
    case ModelSite::all_legs: return "all_legs";
    case ModelSite::geometry: return "geometry";
    case ModelSite::platform: return "platform";
    case ModelSite::measurement: return "measurement";
  }
  return "leg";
}

void PhysicsEffect::pose_basis(const EffectSignals&, int, const ParameterJacobian&, double* a) const {
  for (int k = 0; k < 6 * parameters_per_leg(); ++k) a[k] = 0.0;
}

std::string PhysicsEffect::signal_family(const EffectSignals&) const { return "joint"; }

std::string PhysicsEffect::formula(const EffectSignals&) const { return name(); }

std::shared_ptr<const PhysicsEffect> PhysicsEffect::with_constant(double, double) const { return nullptr; }

double PhysicsEffect::nominal_constant(const EffectSignals&) const { return std::numeric_limits<double>::quiet_NaN(); }

std::string PhysicsEffect::implausibility(const EffectSignals&, const double*) const { return ""; }

std::vector<NamedValue> PhysicsEffect::reported_parameters(const EffectSignals& signals, const double* beta,
                                                           const double* covariance) const {
  const std::vector<std::string> names = coefficient_names(signals);
  const int k = parameters_per_leg();
  std::vector<NamedValue> out;
  for (int j = 0; j < k; ++j) {
    out.push_back({names[j], beta[j], std::sqrt(std::max(0.0, covariance[j * k + j]))});
  }
  return out;
}

EffectSignals effect_signals(const Recording& recording, const Geometry& nominal,
                             const std::vector<Pose>& nominal_poses, double screw_lead_mm) {
  EffectSignals s;
  const size_t n = recording.stops.size();
  s.q_mm.reserve(n);
  for (const RecordedStop& stop : recording.stops) s.q_mm.push_back(stop.q_mm);
  s.history = motion_history(recording);
  s.time_s = recording.time_s;
  if (const Covariate* t = recording.covariate("temp_C")) s.temperature_C = t->values;
  if (const Covariate* l = recording.covariate("load_N")) s.load_N = l->values;
  s.screw_lead_mm = screw_lead_mm;
  s.nominal_poses = nominal_poses;
  s.covariates = recording.covariates;
  update_leg_forces(s, nominal, nominal_poses, s.q_mm);
  return s;
}

void update_leg_forces(EffectSignals& s, const Geometry& geometry, const std::vector<Pose>& poses,
                       const std::vector<JointVector>& q_mm) {
  const size_t n = s.q_mm.size();
  s.force_per_load.assign(n, JointVector::Zero());
  if (s.load_N.empty()) return;
  Vector6 support = Vector6::Zero();
  support[2] = 1.0;
  for (size_t k = 0; k < n && k < poses.size() && k < q_mm.size(); ++k) {
    const Matrix6 J_q_x = jacobian_q_x(geometry, poses[k], q_mm[k]);
    const Eigen::FullPivLU<Matrix6> lu(J_q_x.transpose());
    if (lu.isInvertible()) s.force_per_load[k] = lu.solve(support);
  }
}

const std::vector<const PhysicsEffect*>& physics_effect_library() {
  static const Backlash backlash;
  static const LeadScale lead_scale;
  static const LeadPeriodic lead_periodic;
  static const ThermalGrowth thermal_growth;
  static const Compliance compliance;
  static const std::vector<const PhysicsEffect*> library = {&backlash, &lead_scale, &lead_periodic,
                                                            &thermal_growth, &compliance};
  return library;
}

std::shared_ptr<const PhysicsEffect> library_effect_with_constant(const std::string& name, double value,
                                                                  double uncertainty) {
  const PhysicsEffect* e = find_physics_effect(name);
  return e ? e->with_constant(value, uncertainty) : nullptr;
}

const PhysicsEffect* find_physics_effect(const std::string& name) {
  for (const PhysicsEffect* e : physics_effect_library()) {
    if (name == e->name()) return e;
  }
  return nullptr;
}

}  // namespace hexaglide
