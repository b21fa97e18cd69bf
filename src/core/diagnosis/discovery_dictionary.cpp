#include "hexaglide/diagnosis/discovery_dictionary.hpp"
#include "hexaglide/diagnosis/grid_families.hpp"
#include "hexaglide/diagnosis/local_bases.hpp"
#include "hexaglide/diagnosis/measurement_lag_families.hpp"
#include "hexaglide/diagnosis/geometry_signal_families.hpp"
#include "hexaglide/diagnosis/rotation_families.hpp"
#include "hexaglide/diagnosis/signal_families.hpp"
#include "hexaglide/diagnosis/time_onset_families.hpp"

#include <Eigen/Cholesky>
#include <Eigen/Geometry>
#include <unsupported/Eigen/FFT>
#include <array>
#include <algorithm>
#include <cmath>
#include <complex>
#include <cstdio>
#include <limits>
#include "hexaglide/number_text.hpp"
#include "hexaglide/units.hpp"

namespace hexaglide {
namespace {

using hexaglide::kPi;

using JointBasis = std::function<void(const EffectSignals&, int stop, int leg, double* b)>;
using PoseBasis = std::function<void(const EffectSignals&, int stop, const ParameterJacobian&, double* a)>;

// One dictionary term: a form with its site, coefficients, basis and texts; with a nonlinear
// constant, `make` rebuilds the form at another value.
struct TermForm {
  std::string name;
  ModelSite site = ModelSite::leg;
  std::vector<std::string> coefficients;
  std::string signal_name, family, physics, formula, evidence;
  JointBasis joint;
  PoseBasis pose;
  std::function<double(const EffectSignals&, int, int)> signal;
  std::string constant_name;
  double constant = 0.0, constant_std = 0.0;
  bool log_scale = true;
  bool discrete = false;  // PhysicsEffect::constant_discrete
  std::vector<double> grid;
  double nominal = std::numeric_limits<double>::quiet_NaN();  // the value that needs no fit
  std::function<TermForm(double)> make;
  std::vector<int> legs;  // a pose-site term acting on these legs' dimensions only
  std::string rival;      // PhysicsEffect::rival_group
  // PhysicsEffect::reported_parameters (beta, row-major covariance); empty: the coefficients.
  std::function<std::vector<NamedValue>(const double*, const double*)> report;
};

class DictionaryEffect final : public PhysicsEffect {
 public:
  explicit DictionaryEffect(TermForm form) : f_(std::move(form)) {}
  const char* name() const override { return f_.name.c_str(); }
  bool library() const override { return false; }
  ModelSite site() const override { return f_.site; }
  int parameters_per_leg() const override { return static_cast<int>(f_.coefficients.size()); }
  bool applicable(const EffectSignals&, std::string*) const override { return true; }
  void basis(const EffectSignals& s, int stop, int leg, double* b) const override {
    if (f_.joint) f_.joint(s, stop, leg, b);
    else for (size_t k = 0; k < f_.coefficients.size(); ++k) b[k] = 0.0;
  }
  void pose_basis(const EffectSignals& s, int stop, const ParameterJacobian& J, double* a) const override {
    for (size_t k = 0; k < 6 * f_.coefficients.size(); ++k) a[k] = 0.0;
    if (f_.pose) f_.pose(s, stop, J, a);
  }
  bool reads_leg_forces() const override { return f_.family == "load"; }
  std::vector<std::string> coefficient_names(const EffectSignals&) const override { return f_.coefficients; }
  std::string signal_name(const EffectSignals&) const override { return f_.signal_name; }
  double signal(const EffectSignals& s, int stop, int leg) const override { return f_.signal(s, stop, leg); }
  std::string signal_family(const EffectSignals&) const override { return f_.family; }
  std::string physics(const EffectSignals&) const override { return f_.physics; }
  std::string evidence_phrase(const EffectSignals&, int leg) const override {
    return (leg >= 0 ? "leg " + std::to_string(leg + 1) + "'s joint residual " : std::string("the residual ")) + f_.evidence;
  }
  std::string formula(const EffectSignals&) const override { return f_.formula; }
  std::string constant_name() const override { return f_.constant_name; }
  double constant() const override { return f_.constant; }
  double constant_uncertainty() const override { return f_.constant_std; }
  bool constant_log_scale() const override { return f_.log_scale; }
  bool constant_discrete() const override { return f_.discrete; }
  std::vector<double> constant_grid(const EffectSignals&) const override { return f_.make ? f_.grid : std::vector<double>{}; }
  double nominal_constant(const EffectSignals&) const override { return f_.nominal; }
  std::vector<int> acting_legs() const override { return f_.legs; }
  std::string rival_group() const override { return f_.rival; }
  std::vector<NamedValue> reported_parameters(const EffectSignals& s, const double* beta,
                                              const double* covariance) const override {
    return f_.report ? f_.report(beta, covariance) : PhysicsEffect::reported_parameters(s, beta, covariance);
  }
  std::shared_ptr<const PhysicsEffect> with_constant(double value, double uncertainty) const override {
    if (!f_.make) return nullptr;
    TermForm g = f_.make(value);
    g.constant = value;
    g.constant_std = uncertainty;
    return std::make_shared<DictionaryEffect>(std::move(g));
  }

 private:
  TermForm f_;
};

// The per-stop time response a thermal or drift form follows: the temperature rise (lagged by
// tau_s when tau_s > 0), else (t − t0)/h, or 1 − exp(−(t − t0)/τ) with a time constant.
const std::vector<double>& time_response(const EffectSignals& s, double tau_s, bool time_only = false) {
  return s.cache.get(SeriesCache::key(time_only ? "dictionary time response" : "dictionary response", tau_s), [&] {
    const size_t n = s.q_mm.size();
    std::vector<double> out(n, 0.0);
    if (!s.temperature_C.empty() && !time_only) {
      const std::vector<double> T = tau_s > 0.0 && !s.time_s.empty() ? first_order_lag(s.temperature_C, s.time_s, tau_s)
                                                                     : s.temperature_C;
      for (size_t k = 0; k < n; ++k) out[k] = T[k] - T[0];
    } else if (!s.time_s.empty()) {
      for (size_t k = 0; k < n; ++k) {
        const double t = s.time_s[k] - s.time_s[0];
        out[k] = tau_s > 0.0 ? 1.0 - std::exp(-t / tau_s) : t / 3600.0;
      }
    }
    return out;
  });
}

std::string response_text(const EffectSignals& s, double tau_s, bool time_only = false) {
  if (!s.temperature_C.empty() && !time_only) {
    return tau_s > 0.0 ? "lag(temp_C, " + format_number("%.4g", tau_s) + " s) - its first value" : "(temp_C - temp_C_0)";
  }
  return tau_s > 0.0 ? "(1 - exp(-(t - t0)/" + format_number("%.4g", tau_s) + " s))" : "(t - t0)/h";
}

std::string response_unit(const EffectSignals& s, double tau_s, bool time_only = false) {
  if (!s.temperature_C.empty() && !time_only) return "_per_K";
  return tau_s > 0.0 ? "" : "_per_h";
}

std::vector<double> time_constant_grid(const EffectSignals& s) {
  if (s.time_s.size() < 2) return {};
  const double span = s.time_s.back() - s.time_s.front();
  if (!(span > 0.0)) return {};
  std::vector<double> grid = {0.0};
  for (double f : {0.03, 0.06, 0.12, 0.25, 0.5, 1.0, 2.0}) grid.push_back(f * span);
  return grid;
}

struct Scales {
  JointVector q_mid = JointVector::Zero(), q_half = JointVector::Ones();
};

Scales travel_scales(const EffectSignals& s) {
  Scales c;
  for (int i = 0; i < kLegCount; ++i) {
    double lo = 1e300, hi = -1e300;
    for (const JointVector& q : s.q_mm) {
      lo = std::min(lo, q[i]);
      hi = std::max(hi, q[i]);
    }
    c.q_mid[i] = 0.5 * (lo + hi);
    c.q_half[i] = std::max(1e-6, 0.5 * (hi - lo));
  }
  return c;
}

double leg_force(const EffectSignals& s, int stop, int leg) {
  return s.load_N.empty() ? 0.0 : s.force_per_load[stop][leg] * s.load_N[stop];
}

TermForm thermal_common(double tau, const EffectSignals& s0) {
  TermForm f;
  f.name = "common_thermal_growth";
  f.site = ModelSite::all_legs;
  f.rival = "time";
  f.coefficients = {"growth_mm" + response_unit(s0, tau)};
  f.signal_name = s0.temperature_C.empty() ? "t_s" : "temp_C";
  f.family = s0.temperature_C.empty() ? "time" : "temperature";
  f.formula = "dq_i = g * " + response_text(s0, tau) + " for every leg i";
  f.physics = "Every actuator lengthens by the same amount as the machine warms: one common thermal growth (the "
              "screws, nut housings or the frame that carries them), not a per-leg effect.";
  f.evidence = "drifts the same way on every leg with " + f.signal_name;
  f.joint = [tau](const EffectSignals& s, int stop, int, double* b) { b[0] = time_response(s, tau)[stop]; };
  f.signal = [](const EffectSignals& s, int stop, int) {
    return s.temperature_C.empty() ? s.time_s[stop] : s.temperature_C[stop];
  };
  f.constant_name = "time_constant_s";
  f.grid = time_constant_grid(s0);
  f.nominal = 0.0;
  return f;
}

// A dimension of the geometry following the temperature (time_only false, where the recording has
// temp_C) or a warm-up in time; `leg` ≥ 0: that leg's bar only (single_bar_growth).
TermForm dimension_growth(const std::string& name, double tau, const EffectSignals& s0, const Geometry& g,
                          bool time_only = false, int leg = -1) {
  TermForm f;
  f.name = name;
  f.site = ModelSite::geometry;
  const bool by_time = s0.temperature_C.empty() || time_only;
  f.coefficients = {"growth_mm" + response_unit(s0, tau, time_only)};
  f.signal_name = by_time ? "t_s" : "temp_C";
  f.family = by_time ? "time" : "temperature";
  if (leg >= 0) f.legs = {leg};
  f.constant_name = "time_constant_s";
  f.grid = time_constant_grid(s0);
  f.nominal = 0.0;
  std::vector<Vector3> direction(kLegCount);
  int first = param::bar_length;
  std::string what;
  if (leg >= 0) {
    what = "the bar (fixed-length link) of leg " + std::to_string(leg + 1) + " lengthens";
  } else if (name == "bar_growth" || name == "bar_warmup") {
    what = "every bar (fixed-length link) lengthens";
  } else if (name == "base_radius_growth" || name == "base_radius_warmup") {
    what = "the base expands: every axis moves radially outwards from the centre";
    first = param::base_anchor;
    for (int i = 0; i < kLegCount; ++i) {
      Vector3 r = g.legs[i].base_anchor_B_mm;
      r.z() = 0.0;
      direction[i] = r.norm() > 0.0 ? Vector3(r / r.norm()) : Vector3::Zero();
    }
  } else {
    what = "the platform expands: every platform joint moves radially outwards from its centre";
    first = param::platform_joint;
    for (int i = 0; i < kLegCount; ++i) {
      Vector3 r = g.legs[i].platform_joint_P_mm;
      r.z() = 0.0;
      direction[i] = r.norm() > 0.0 ? Vector3(r / r.norm()) : Vector3::Zero();
    }
  }
  f.formula = name + ": d(dimension) = g * " + response_text(s0, tau, time_only) + " (" + what + ")";
  f.physics = "A dimension of the geometry changes during the run: " + what + " with " +
              (by_time ? std::string(tau > 0.0 ? "a warm-up that saturates in time" : "running time")
                       : std::string("the temperature")) +
              ", which moves the platform although every joint is where it was commanded.";
  f.evidence = "follows " + f.signal_name + " through the geometry's Jacobian";
  const bool bars = leg >= 0 || name == "bar_growth" || name == "bar_warmup";
  f.pose = [tau, first, direction, bars, time_only, leg](const EffectSignals& s, int stop, const ParameterJacobian& J,
                                                        double* a) {
    const double x = time_response(s, tau, time_only)[stop];
    Eigen::Map<Vector6> col(a);
    for (int i = 0; i < kLegCount; ++i) {
      if (leg >= 0 && i != leg) continue;
      if (bars) col += J.col(first + i) * x;
      else for (int c = 0; c < 3; ++c) col += J.col(first + 3 * i + c) * (direction[i][c] * x);
    }
  };
  f.signal = [by_time](const EffectSignals& s, int stop, int) { return by_time ? s.time_s[stop] : s.temperature_C[stop]; };
  if (!s0.time_s.empty()) {
    const EffectSignals* sp = &s0;
    const Geometry geometry = g;
    f.make = [sp, geometry, name, time_only, leg](double t) { return dimension_growth(name, t, *sp, geometry, time_only, leg); };
  }
  return f;
}

// The platform's orientation changing with a signal: d(rx, ry, rz) = Σ coefficients × signal.
TermForm rotation_drift(double tau, const EffectSignals& s0) {
  TermForm f;
  f.name = "platform_rotation_drift";
  f.site = ModelSite::platform;
  const std::string unit = tau > 0.0 ? "_rad" : "_rad_per_h";
  f.coefficients = {"rx" + unit, "ry" + unit, "rz" + unit};
  f.signal_name = "t_s";
  f.family = "time";
  f.formula = "d(rx, ry, rz)_platform = (a, b, c) * " + response_text(s0, tau, true);
  f.physics = "The platform's orientation creeps during the run (a joint or a support warming unevenly tilts it), "
              "while its position follows the legs.";
  f.evidence = "turns with time the same way everywhere in the workspace";
  f.pose = [tau](const EffectSignals& s, int stop, const ParameterJacobian&, double* a) {
    const double x = time_response(s, tau, true)[stop];
    for (int c = 0; c < 3; ++c) a[6 * c + 3 + c] = x;
  };
  f.signal = [](const EffectSignals& s, int stop, int) { return s.time_s[stop]; };
  f.constant_name = "time_constant_s";
  f.grid = time_constant_grid(s0);
  f.nominal = 0.0;
  const EffectSignals* sp = &s0;
  f.make = [sp](double t) { return rotation_drift(t, *sp); };
  return f;
}

TermForm instrument_drift(double tau, const EffectSignals& s0) {
  TermForm f;
  f.name = "instrument_drift";
  f.site = ModelSite::measurement;
  f.rival = "time";
  const std::string unit = s0.time_s.empty() ? "" : (tau > 0.0 ? "" : "_per_h");
  f.coefficients = {"drift_x_mm" + unit, "drift_y_mm" + unit, "drift_z_mm" + unit};
  f.signal_name = "t_s";
  f.family = "time";
  f.formula = "d(x, y, z)_measured = (a, b, c) * " +
              (tau > 0.0 ? "(1 - exp(-(t - t0)/" + format_number("%.4g", tau) + " s))" : std::string("(t - t0)/h"));
  f.physics = "The instrument's reading drifts during the run (its frame creeps as it warms), so the measured "
              "position moves although the platform does not.";
  f.evidence = "drifts with time in the same direction everywhere in the workspace";
  f.pose = [tau](const EffectSignals& s, int stop, const ParameterJacobian&, double* a) {
    const double t = s.time_s[stop] - s.time_s[0];
    const double x = tau > 0.0 ? 1.0 - std::exp(-t / tau) : t / 3600.0;
    for (int c = 0; c < 3; ++c) a[6 * c + c] = x;
  };
  f.signal = [](const EffectSignals& s, int stop, int) { return s.time_s[stop]; };
  f.constant_name = "time_constant_s";
  f.grid = time_constant_grid(s0);
  f.grid.erase(std::remove(f.grid.begin(), f.grid.end(), 0.0), f.grid.end());
  f.grid.insert(f.grid.begin(), 0.0);
  f.nominal = 0.0;
  return f;
}

// The instrument's frame turning about the home point as it warms: every measured pose rotated by
// ω·response(t), so its orientation and (through the lever arm p − p_home) its position move.
TermForm instrument_rotation_drift(double tau, const EffectSignals& s0, const Vector3& home) {
  TermForm f;
  f.name = "instrument_rotation_drift";
  f.site = ModelSite::measurement;
  const std::string unit = tau > 0.0 ? "_rad" : "_rad_per_h";
  f.coefficients = {"wx" + unit, "wy" + unit, "wz" + unit};
  f.signal_name = "t_s";
  f.family = "time";
  f.formula = "pose_measured = R(w * " + response_text(s0, tau, true) + ") about p_home applied to the pose: "
              "d(rx, ry, rz) = w * r(t), dp = (w x (p - p_home)) * r(t)";
  f.physics = "The instrument's frame turns during the run (its stand or mount warming): every reading is rotated "
              "about the instrument's reference, its orientation and, through the lever arm, its position.";
  f.evidence = "turns with time, the position moving with the distance from home";
  f.pose = [tau, home](const EffectSignals& s, int stop, const ParameterJacobian&, double* a) {
    const double x = time_response(s, tau, true)[stop];
    const Vector3 r = s.nominal_poses[stop].position_B_mm - home;
    for (int c = 0; c < 3; ++c) {
      const Vector3 axis = Vector3::Unit(c);
      const Vector3 dp = axis.cross(r) * x;
      for (int k = 0; k < 3; ++k) a[6 * c + k] = dp[k];
      a[6 * c + 3 + c] = x;
    }
  };
  f.signal = [](const EffectSignals& s, int stop, int) { return s.time_s[stop]; };
  f.constant_name = "time_constant_s";
  f.grid = time_constant_grid(s0);
  f.nominal = 0.0;
  const EffectSignals* sp = &s0;
  f.make = [sp, home](double t) { return instrument_rotation_drift(t, *sp, home); };
  return f;
}

TermForm lost_motion(double s0_mm) {
  TermForm f;
  f.name = "lost_motion_saturating";
  f.coefficients = {"lost_motion_mm"};
  f.signal_name = "travel_since_reversal_mm";
  f.family = "reversal_travel";
  f.formula = "dq_i = -c_i/2 * direction_i * (1 - exp(-s_i/" + format_number("%.4g", s0_mm) + " mm)), s_i travel since reversal";
  f.physics = "After each reversal the carriage falls behind gradually rather than by a fixed dead band: friction "
              "winds up the screw, nut and coupling elastically over the first millimetres of travel.";
  f.evidence = "builds up over the travel since the last reversal";
  f.joint = [s0_mm](const EffectSignals& s, int stop, int leg, double* b) {
    b[0] = -0.5 * s.history.direction[stop][leg] * (1.0 - std::exp(-s.history.travel_since_reversal_mm[stop][leg] / s0_mm));
  };
  f.signal = [](const EffectSignals& s, int stop, int leg) { return s.history.travel_since_reversal_mm[stop][leg]; };
  f.constant_name = "windup_travel_mm";
  f.grid = {0.3, 1.0, 3.0, 10.0, 30.0};
  f.make = [](double v) { return lost_motion(v); };
  return f;
}

// Legendre polynomial P_order(u) of the travel normalised to -1..1.
double legendre(int order, double u) {
  switch (order) {
    case 0: return 1.0;
    case 1: return u;
    case 2: return 0.5 * (3.0 * u * u - 1.0);
    case 3: return 0.5 * (5.0 * u * u * u - 3.0 * u);
    default: return 0.125 * (35.0 * u * u * u * u - 30.0 * u * u + 3.0);
  }
}

// The scales a term common to all legs reads: every leg's travel from its joint zero over one
// length, the largest |q| of any leg, so that one coefficient means the same form of the absolute
// travel on every leg (each leg's own range would mix lower orders into it differently per leg).
Scales common_scales(const Scales& sc) {
  double q_max = 1e-6;
  for (int i = 0; i < kLegCount; ++i) q_max = std::max({q_max, std::abs(sc.q_mid[i] - sc.q_half[i]), std::abs(sc.q_mid[i] + sc.q_half[i])});
  Scales c;
  c.q_mid.setZero();
  c.q_half.setConstant(q_max);
  return c;
}

double normalised_travel(const Scales& sc, const EffectSignals& s, int stop, int leg) {
  return (s.q_mm[stop][leg] - sc.q_mid[leg]) / sc.q_half[leg];
}

// Family: direction × P0..P_order of the travel, per leg or common to all legs: a dead band
// (lost motion at reversal) whose size depends on where along the screw the reversal happens.
TermForm dead_band_along_travel(const Scales& sc, int order, bool common) {
  TermForm f;
  f.name = std::string(common ? "common_" : "") + "dead_band_along_travel" + (order > 2 ? "_P" + std::to_string(order) : "");
  f.site = common ? ModelSite::all_legs : ModelSite::leg;
  f.coefficients = {"dead_band_mm"};
  for (int k = 1; k <= order; ++k) f.coefficients.push_back("dead_band_P" + std::to_string(k) + "_mm");
  f.signal_name = "direction";
  f.family = "direction";
  f.formula = "dq_i = -direction_i/2 * (b0";
  for (int k = 1; k <= order; ++k) f.formula += " + b" + std::to_string(k) + "*P" + std::to_string(k) + "(u_i)";
  f.formula += ")" + std::string(common ? ", the same b for every leg" : "") +
               (common ? " (u_i = q_i/" + format_number("%.4g", sc.q_half[0]) + " mm, P_k Legendre polynomials)"
                       : std::string(" (u_i the travel normalised to -1..1, P_k Legendre polynomials)"));
  f.physics = std::string(common ? "Every drive" : "The drive") +
              " loses motion at each reversal by an amount that depends on where along the screw it reverses (a nut "
              "worn where the machine works most, a preload or guide friction that changes along the travel): a dead "
              "band that is a function of position, not one constant.";
  f.evidence = "jumps with the direction of travel by an amount that changes along the travel";
  f.joint = [sc, order](const EffectSignals& sig, int stop, int leg, double* b) {
    const double d = sig.history.direction[stop][leg];
    const double u = normalised_travel(sc, sig, stop, leg);
    for (int k = 0; k <= order; ++k) b[k] = -0.5 * d * legendre(k, u);
  };
  f.signal = [](const EffectSignals& sig, int stop, int leg) { return sig.history.direction[stop][leg]; };
  f.rival = "direction";
  return f;
}

// Family: a dimension of one leg (or of every leg alike) changing with that leg's travel, the
// polynomial P_order of its normalised travel: a bowed rail (the base anchor moving radially or
// tangentially as the carriage runs), a bar whose effective length changes along the travel.
TermForm dimension_along_travel(const std::string& dimension, int order, int leg, const Scales& sc, const Geometry& g) {
  TermForm f;
  const std::string p = "P" + std::to_string(order);
  f.name = dimension + "_with_travel_" + p;
  f.site = ModelSite::geometry;
  f.coefficients = {dimension == "bar_length" ? "length_change_mm" : "displacement_mm"};
  f.signal_name = "q_mm";
  f.family = "joint";
  if (leg >= 0) f.legs = {leg};
  const std::string whose = leg >= 0 ? "leg " + std::to_string(leg + 1) + "'s" : "every leg's";
  std::string what;
  int first = param::bar_length;
  std::vector<Vector3> direction(kLegCount, Vector3::Zero());
  if (dimension == "bar_length") {
    what = whose + " bar (fixed-length link) changes its length";
  } else {
    first = param::base_anchor;
    const bool radial = dimension == "base_radial";
    what = whose + " base anchor moves " + (radial ? "radially" : "tangentially") +
           " (its guide is not straight: the axis bows" + (radial ? " towards or away from the centre)" : " sideways)");
    for (int i = 0; i < kLegCount; ++i) {
      Vector3 r = g.legs[i].base_anchor_B_mm;
      r.z() = 0.0;
      if (r.norm() > 0.0) r /= r.norm();
      direction[i] = radial ? r : Vector3(Vector3::UnitZ().cross(r));
    }
  }
  f.formula = dimension + "_i = d * " + p + "(u_i), " +
              (leg >= 0 ? "u_i leg i's travel normalised to -1..1 (leg " + std::to_string(leg + 1) + ")"
                        : "u_i = q_i/" + format_number("%.4g", sc.q_half[0]) + " mm (one d for every leg)");
  f.physics = "A dimension of the geometry changes as the carriage runs along its axis: " + what + " as " + p +
              " of the travel, which moves the platform although the joint is where it was commanded.";
  f.evidence = "follows " + p + " of the travel through the geometry's Jacobian";
  const bool bar = dimension == "bar_length";
  f.pose = [sc, order, leg, first, direction, bar](const EffectSignals& sig, int stop, const ParameterJacobian& J, double* a) {
    Eigen::Map<Vector6> col(a);
    for (int i = 0; i < kLegCount; ++i) {
      if (leg >= 0 && i != leg) continue;
      const double x = legendre(order, normalised_travel(sc, sig, stop, i));
      if (bar) col += J.col(first + i) * x;
      else for (int c = 0; c < 3; ++c) col += J.col(first + 3 * i + c) * (direction[i][c] * x);
    }
  };
  f.signal = [leg](const EffectSignals& sig, int stop, int l) { return sig.q_mm[stop][leg >= 0 ? leg : std::max(0, l)]; };
  f.rival = order == 1 ? "scale" : "travel " + p;  // a dimension linear in the travel rivals the scales
  return f;
}

const char* const kPoseComponent[6] = {"x", "y", "z", "rx", "ry", "rz"};
const char* const kPoseUnit[6] = {"mm", "mm", "mm", "rad", "rad", "rad"};

// The sign of each component of the commanded pose's last move (from the previous stop; from home
// before the first), 0 below 1 nm / 1 nrad.
Vector6 pose_move_sign(const EffectSignals& s, int stop, const Vector6& home) {
  const Vector6 before = stop > 0 ? s.nominal_poses[stop - 1].components() : home;
  const Vector6 d = s.nominal_poses[stop].components() - before;
  Vector6 out;
  for (int c = 0; c < 6; ++c) out[c] = d[c] > 1e-9 ? 1.0 : (d[c] < -1e-9 ? -1.0 : 0.0);
  return out;
}

// Family: the platform pose displaced, component by component, against the direction of the
// platform's own last move (play in its joints).
TermForm platform_play(const Vector6& home) {
  TermForm f;
  f.name = "platform_play_with_move_direction";
  f.site = ModelSite::platform;
  for (int c = 0; c < 6; ++c) f.coefficients.push_back(std::string(kPoseComponent[c]) + "_play_" + kPoseUnit[c]);
  f.signal_name = "pose_move_sign";
  f.family = signal_family(f.signal_name);  // the last move's family (signal_families.hpp)
  f.formula = "d(pose_c)_platform = a_c * sign(commanded pose_c(k) - pose_c(k-1)) for c = x, y, z, rx, ry, rz";
  f.physics = "The platform sits off by a fixed amount against the direction of its own last move, component by "
              "component: play (clearance) in its joints that the platform takes up as it moves, which no leg's "
              "direction of travel produces.";
  f.evidence = "jumps with the sign of the platform's last commanded move";
  f.pose = [home](const EffectSignals& sig, int stop, const ParameterJacobian&, double* a) {
    const Vector6 d = pose_move_sign(sig, stop, home);
    for (int c = 0; c < 6; ++c) a[6 * c + c] = d[c];
  };
  f.signal = [home](const EffectSignals& sig, int stop, int) { return pose_move_sign(sig, stop, home)[5]; };
  return f;
}

// Family: one pose component of the platform, a quadratic of the commanded position relative to
// home (x², y², z², xy, xz, yz).
TermForm platform_pose_quadratic(int component, const Vector3& home) {
  TermForm f;
  const std::string c = kPoseComponent[component];
  f.name = "platform_" + c + "_pose_quadratic";
  f.site = ModelSite::platform;
  for (const char* m : {"x2", "y2", "z2", "xy", "xz", "yz"}) f.coefficients.push_back(c + "_per_" + m + "_" + kPoseUnit[component] + "_per_mm2");
  f.signal_name = "x_mm";
  f.family = "pose";
  f.formula = "d" + c + "_platform = a*x^2 + b*y^2 + c*z^2 + d*x*y + e*x*z + f*y*z (x, y, z the commanded position relative to home)";
  f.physics = "The platform's " + c + " error curves with its position in the workspace (a guide that is not "
              "straight, a platform that dishes or twists as it reaches out), which no link length or joint "
              "position can produce.";
  f.evidence = "curves with the position of the platform";
  f.pose = [component, home](const EffectSignals& sig, int stop, const ParameterJacobian&, double* a) {
    const Vector3 p = sig.nominal_poses[stop].position_B_mm - home;
    const double m[6] = {p.x() * p.x(), p.y() * p.y(), p.z() * p.z(), p.x() * p.y(), p.x() * p.z(), p.y() * p.z()};
    for (int k = 0; k < 6; ++k) a[6 * k + component] = m[k];
  };
  f.signal = [](const EffectSignals& sig, int stop, int) { return sig.nominal_poses[stop].position_B_mm.x(); };
  return f;
}

// Family: the instrument's frame moving periodically in time (a cycle of the instrument or the
// hall), the period scanned among those the periodogram of the residual found.
TermForm instrument_periodic(double period_s, const EffectSignals& s0) {
  TermForm f;
  f.name = "instrument_periodic_in_time";
  f.site = ModelSite::measurement;
  for (const char* w : {"sine", "cosine"}) {
    for (int c = 0; c < 3; ++c) f.coefficients.push_back(std::string(w) + "_" + kPoseComponent[c] + "_mm");
  }
  f.signal_name = "t_s";
  f.family = "time";
  f.formula = "d(x, y, z)_measured = A sin(2*pi*(t - t0)/T) + B cos(2*pi*(t - t0)/T), T = " + format_number("%.5g", period_s) + " s";
  f.physics = "The instrument's reading rises and falls on a cycle in time (its stand breathing with the hall's "
              "air-conditioning, a periodic disturbance of the instrument), the same everywhere in the workspace.";
  f.evidence = "repeats in time with a period of " + format_number("%.4g", period_s) + " s";
  f.pose = [period_s](const EffectSignals& sig, int stop, const ParameterJacobian&, double* a) {
    const double w = 2.0 * kPi * (sig.time_s[stop] - sig.time_s[0]) / period_s;
    for (int c = 0; c < 3; ++c) {
      a[6 * c + c] = std::sin(w);
      a[6 * (3 + c) + c] = std::cos(w);
    }
  };
  f.signal = [](const EffectSignals& sig, int stop, int) { return sig.time_s[stop]; };
  f.constant_name = "period_s";
  f.constant = period_s;
  for (double p : s0.candidate_periods_s) {
    for (double r : {0.98, 1.0, 1.02}) f.grid.push_back(p * r);
  }
  const EffectSignals* sp = &s0;
  f.make = [sp](double t) { return instrument_periodic(t, *sp); };
  return f;
}
}  // namespace

namespace {

// The break stops a step term scans: each candidate break ±4 stops, within 1..n − 1.
std::vector<double> break_stop_grid(const EffectSignals& s) {
  std::vector<double> grid;
  const int n = s.stop_count();
  for (int b : s.candidate_break_stops) {
    for (int k = b - 4; k <= b + 4; ++k) {
      if (k >= 1 && k <= n - 1) grid.push_back(k);
    }
  }
  std::sort(grid.begin(), grid.end());
  grid.erase(std::unique(grid.begin(), grid.end()), grid.end());
  return grid;
}

// A change point: a step once in stop order, from stop `from_stop` (0-based) on. At the leg site,
// one leg's joint (a coupling that slips once); at the measurement site, the instrument's x, y, z
// zero (a tracker beam broken and re-acquired).
TermForm step_in_order(ModelSite site, int from_stop, const EffectSignals& s0) {
  TermForm f;
  f.site = site;
  f.signal_name = "stop_index";
  f.family = "order";
  f.rival = "step";
  const std::string at = std::to_string(from_stop + 1);
  if (site == ModelSite::leg) {
    f.name = "leg_step_in_order";
    f.coefficients = {"step_mm"};
    f.formula = "dq_i = c_i for stops from " + at + " on (1-based), 0 before";
    f.physics = "The leg's joint reading jumps once during the run and keeps the offset (a motor coupling or a "
                "clamp that slipped once, an encoder that lost counts): a step in stop order, not a drift.";
    f.evidence = "steps once, at stop " + at + ", and keeps the new level";
    f.joint = [from_stop](const EffectSignals&, int stop, int, double* b) { b[0] = stop >= from_stop ? 1.0 : 0.0; };
  } else {
    f.name = "instrument_frame_step";
    f.coefficients = {"step_x_mm", "step_y_mm", "step_z_mm"};
    f.formula = "d(x, y, z)_measured = (a, b, c) for stops from " + at + " on (1-based), 0 before";
    f.physics = "The instrument's zero jumps once during the run and keeps the offset (a tracker whose beam was "
                "broken and re-acquired, an instrument moved or re-homed): every later reading is shifted alike, "
                "wherever the platform is.";
    f.evidence = "steps once, at stop " + at + ", by the same vector everywhere in the workspace";
    f.pose = [from_stop](const EffectSignals&, int stop, const ParameterJacobian&, double* a) {
      const double x = stop >= from_stop ? 1.0 : 0.0;
      for (int c = 0; c < 3; ++c) a[6 * c + c] = x;
    };
  }
  f.signal = [](const EffectSignals&, int stop, int) { return static_cast<double>(stop); };
  f.constant_name = "break_stop";
  f.constant = from_stop;
  f.log_scale = false;
  f.discrete = true;
  f.grid = break_stop_grid(s0);
  const EffectSignals* sp = &s0;
  f.make = [site, sp](double v) { return step_in_order(site, static_cast<int>(std::lround(v)), *sp); };
  return f;
}

// A base signal of the joint sites that products are made of: its value at (stop, leg), at a
// time constant where it is a time response.
struct JointSignal {
  std::string name, family, text;
  std::function<double(const EffectSignals&, int, int, double)> value;
  bool timed = false;  // a time response: exp(−(t − t0)/τ), τ scanned (τ = 0: (t − t0)/h)
};

std::vector<JointSignal> joint_signals(const EffectSignals& s, const Scales& sc) {
  std::vector<JointSignal> out;
  if (!s.history.direction.empty()) {
    out.push_back({"direction", "direction", "direction_i",
                   [](const EffectSignals& g, int stop, int leg, double) { return g.history.direction[stop][leg]; }});
  }
  if (!s.load_N.empty()) {
    out.push_back({"load_N", "load", "load_N", [](const EffectSignals& g, int stop, int, double) { return g.load_N[stop]; }});
  }
  if (!s.time_s.empty()) {
    // A factor that fades with time (a cold start wearing off): exp(−(t − t0)/τ); τ = 0: (t − t0)/h.
    JointSignal t{"t_s", "time", "r(t)", [](const EffectSignals& g, int stop, int, double tau) {
                    const double r = time_response(g, tau, true)[stop];
                    return tau > 0.0 ? 1.0 - r : r;
                  }};
    t.timed = true;
    out.push_back(t);
  }
  for (int k = 1; k <= 2; ++k) {
    out.push_back({"q_mm", "joint", "P" + std::to_string(k) + "(u_i)", [sc, k](const EffectSignals& g, int stop, int leg, double) {
                     return legendre(k, normalised_travel(sc, g, stop, leg));
                   }});
  }
  return out;
}

// The product of two base signals at the leg site (one coefficient per leg) or common to all
// legs; a timed factor's τ is the form's constant.
TermForm signal_product(const JointSignal& a, const JointSignal& b, bool common, double tau, const EffectSignals& s0) {
  TermForm f;
  const std::string factor_b = b.name == "q_mm" ? b.text.substr(0, 2) + "_of_travel" : b.name;
  f.name = std::string(common ? "common_" : "") + a.name + "_times_" + factor_b;
  f.site = common ? ModelSite::all_legs : ModelSite::leg;
  const bool timed = a.timed || b.timed;
  // The coefficient's unit: mm per unit of the dimensioned factors (load_N; time at τ = 0).
  std::string unit = "coefficient_mm";
  for (const JointSignal* x : {&a, &b}) {
    if (x->name == "load_N") unit += "_per_N";
    if (x->timed && !(tau > 0.0)) unit += "_per_h";
  }
  f.coefficients = {unit};
  f.signal_name = a.name;
  f.family = a.family;
  const std::string r = timed ? (tau > 0.0 ? "exp(-(t - t0)/" + format_number("%.4g", tau) + " s)" : "(t - t0)/h") : "";
  auto text = [&](const JointSignal& x) { return x.timed ? r : x.text; };
  f.formula = "dq_i = c" + std::string(common ? "" : "_i") + " * " + text(a) + " * " + text(b) +
              (common ? " for every leg i" : "") + " (u_i the travel normalised to -1..1, P_k Legendre polynomials)";
  f.physics = "An effect that is the product of two signals, " + a.name + " and " + b.name +
              (common ? ", alike on every leg" : "") +
              " (one signal scales the other's effect: a friction wind-up that grows with the load or fades as the "
              "machine warms, a compliance that changes along the travel): a generated product of the base signals, "
              "not a form of the library.";
  f.evidence = "follows " + a.name + " times " + b.name;
  f.joint = [a, b, tau](const EffectSignals& g, int stop, int leg, double* out) {
    out[0] = a.value(g, stop, leg, tau) * b.value(g, stop, leg, tau);
  };
  f.signal = [a](const EffectSignals& g, int stop, int leg) { return a.value(g, stop, leg, 0.0); };
  if (a.family == "direction") f.rival = "direction";
  if (timed) {
    f.constant_name = "time_constant_s";
    f.grid = time_constant_grid(s0);
    f.nominal = 0.0;
    const EffectSignals* sp = &s0;
    f.make = [a, b, common, sp](double v) { return signal_product(a, b, common, v, *sp); };
  }
  return f;
}

}  // namespace

std::vector<int> residual_change_points(const std::vector<Vector3>& residual_mm, const std::vector<bool>& valid,
                                        int count) {
  std::vector<int> index;
  std::vector<Vector3> r;
  for (size_t k = 0; k < residual_mm.size() && k < valid.size(); ++k) {
    if (!valid[k] || !residual_mm[k].allFinite()) continue;
    index.push_back(static_cast<int>(k));
    r.push_back(residual_mm[k]);
  }
  const int m = static_cast<int>(r.size());
  if (m < 30 || count <= 0) return {};
  Vector3 mean = Vector3::Zero();
  for (const Vector3& v : r) mean += v;
  mean /= m;
  // statistic[k]: a shift between valid stops k − 1 and k.
  std::vector<double> statistic(m, 0.0);
  Vector3 S = Vector3::Zero();
  for (int k = 1; k < m; ++k) {
    S += r[k - 1] - mean;
    statistic[k] = S.squaredNorm() * m / (static_cast<double>(k) * (m - k));
  }
  const int margin = std::max(5, m / 50), apart = std::max(1, m / 10);
  std::vector<int> breaks;
  std::vector<bool> taken(m, false);
  for (int j = 0; j < count; ++j) {
    int best = -1;
    for (int k = margin; k <= m - margin; ++k) {
      if (!taken[k] && (best < 0 || statistic[k] > statistic[best])) best = k;
    }
    if (best < 0) break;
    breaks.push_back(index[best]);
    for (int k = std::max(0, best - apart); k <= std::min(m - 1, best + apart); ++k) taken[k] = true;
  }
  return breaks;
}

// ---- Issue 12, round 5: the pose sites, scanned (harmonics of the pose, products with the pose) ----
namespace {

const char* const kPoseSignal[6] = {"x_mm", "y_mm", "z_mm", "rx_rad", "ry_rad", "rz_rad"};

// Component c (x, y, z mm; rx, ry, rz rad) of a stop's commanded pose.
double pose_component(const EffectSignals& s, int stop, int c) {
  const Pose& p = s.nominal_poses[stop];
  return c < 3 ? p.position_B_mm[c] : p.euler_rad()[c - 3];
}

// The least-squares power of a sine and cosine of 2π·ν·u in y (y already free of its mean and
// trend in u; uc: u centred, uc2 = Σ uc²): the columns' mean and trend are removed, then
// z = bᵀG⁻¹b / var with G their Gram matrix and b their products with y.
double harmonic_power(const std::vector<double>& u, const std::vector<double>& uc, double uc2,
                      const std::vector<double>& y, double nu, double var) {
  const size_t m = u.size();
  std::vector<double> sv(m), cv(m);
  double ms = 0.0, mc = 0.0, su = 0.0, cu = 0.0, bs = 0.0, bc = 0.0;
  for (size_t k = 0; k < m; ++k) {
    const double a = 2.0 * kPi * nu * u[k];
    sv[k] = std::sin(a);
    cv[k] = std::cos(a);
    ms += sv[k];
    mc += cv[k];
    su += sv[k] * uc[k];
    cu += cv[k] * uc[k];
    bs += sv[k] * y[k];
    bc += cv[k] * y[k];
  }
  ms /= m;
  mc /= m;
  su = uc2 > 0.0 ? su / uc2 : 0.0;
  cu = uc2 > 0.0 ? cu / uc2 : 0.0;
  double gss = 0.0, gcc = 0.0, gsc = 0.0;
  for (size_t k = 0; k < m; ++k) {
    const double s = sv[k] - ms - su * uc[k], c = cv[k] - mc - cu * uc[k];
    gss += s * s;
    gcc += c * c;
    gsc += s * c;
  }
  const double det = gss * gcc - gsc * gsc;
  if (!(det > 1e-12 * gss * gcc) || !(var > 0.0)) return 0.0;
  return (gcc * bs * bs - 2.0 * gsc * bs * bc + gss * bc * bc) / det / var;
}

// The commanded pose components relative to home at every stop.
std::vector<Vector6> commanded_offsets(const EffectSignals& s, const Vector6& home) {
  std::vector<Vector6> p(s.nominal_poses.size());
  for (size_t k = 0; k < p.size(); ++k) p[k] = s.nominal_poses[k].components() - home;
  return p;
}

// A harmonic of the pose: residual component `target` follows A sin + B cos of 2π·(c − c_home)/P,
// c the commanded pose component `driver`; at the measurement for a position target (the
// instrument's reading), at the platform for a rotation (the platform's and the instrument's
// position offsets are the same columns of the model; a rotation at the measurement is the
// instrument's frame turning about home, which moves the position too). `step`: the relative
// spacing of the period grid the selection scans about P (a quarter of the periodogram's
// resolution).
TermForm pose_harmonic(int driver, int target, double period, double step, const Vector6& home) {
  TermForm f;
  const bool instrument = target < 3;
  const std::string t = kPoseComponent[target], c = kPoseComponent[driver], unit = kPoseUnit[driver];
  f.name = std::string(instrument ? "instrument_" : "platform_") + t + "_periodic_in_" + c;
  f.site = instrument ? ModelSite::measurement : ModelSite::platform;
  f.coefficients = {"sine_" + t + "_" + kPoseUnit[target], "cosine_" + t + "_" + kPoseUnit[target]};
  f.signal_name = kPoseSignal[driver];
  f.family = "pose";
  f.formula = "d" + t + (instrument ? "_measured" : "_platform") + " = A sin(2*pi*(" + c + " - " + c + "_home)/P) + B cos(2*pi*(" +
              c + " - " + c + "_home)/P), P = " + format_number("%.5g", period) + " " + unit + " (" + c + " commanded)";
  f.physics = instrument
                  ? "The instrument's " + t + " reading repeats with the platform's " + c + " every " +
                        format_number("%.4g", period) + " " + unit +
                        ", the same at any time: a cyclic error of the measurement (a laser tracker's distance meter "
                        "or an interferometer's periodic non-linearity, tied to its optics or its scale's pitch), "
                        "which no dimension of the machine produces."
                  : "The platform's " + t + " orientation repeats with its " + c + " every " + format_number("%.4g", period) +
                        " " + unit +
                        ": a periodic error along the motion (a ball joint or a bar with a periodic form error, a "
                        "guide's waviness), which no link length produces.";
  f.evidence = "repeats with the commanded " + c + " every " + format_number("%.4g", period) + " " + unit;
  f.pose = [driver, target, period, home](const EffectSignals& sig, int stop, const ParameterJacobian&, double* a) {
    const double w = 2.0 * kPi * (pose_component(sig, stop, driver) - home[driver]) / period;
    a[target] = std::sin(w);
    a[6 + target] = std::cos(w);
  };
  f.signal = [driver](const EffectSignals& sig, int stop, int) { return pose_component(sig, stop, driver); };
  // Reported as amplitude and phase, A sin w + B cos w = R sin(w + φ), 1σ by the delta method.
  const std::string target_unit = kPoseUnit[target];
  f.report = [target_unit](const double* beta, const double* cov) {
    const double a = beta[0], b = beta[1], R = std::hypot(a, b);
    const double gR[2] = {R > 0.0 ? a / R : 0.0, R > 0.0 ? b / R : 0.0};
    const double gP[2] = {R > 0.0 ? -b / (R * R) : 0.0, R > 0.0 ? a / (R * R) : 0.0};
    auto sd = [cov](const double* g) {
      return std::sqrt(std::max(0.0, g[0] * g[0] * cov[0] + 2.0 * g[0] * g[1] * cov[1] + g[1] * g[1] * cov[3]));
    };
    return std::vector<NamedValue>{{"amplitude_" + target_unit, R, sd(gR)},
                                   {"phase_deg", std::atan2(b, a) * kDegPerRad, sd(gP) * kDegPerRad},
                                   {"sine_" + target_unit, a, std::sqrt(std::max(0.0, cov[0]))},
                                   {"cosine_" + target_unit, b, std::sqrt(std::max(0.0, cov[3]))}};
  };
  f.constant_name = std::string("period_") + unit;
  f.constant = period;
  f.grid = {period * (1.0 - step), period, period * (1.0 + step)};
  f.make = [driver, target, step, home](double v) { return pose_harmonic(driver, target, v, step, home); };
  return f;
}

// The second factor of a pose product at a stop (its time constant where it is a response).
double product_factor(const EffectSignals& s, const std::string& factor, double tau, int stop, const Vector6& home) {
  if (factor == "load_N") return s.load_N[stop];
  if (factor == "temp_C") return time_response(s, tau, false)[stop];
  if (factor == "t_s") return time_response(s, tau, true)[stop];
  const int b = factor.back() - '0';  // "pose:<k>"
  return pose_component(s, stop, b) - home[b];
}

// A product with the pose: residual component `target` = c · (a − a_home) · factor, one
// coefficient; at the platform for a rotation, a load or a second pose component, at the
// measurement for a position with the temperature or time (the instrument's scale or alignment
// changing as it warms).
TermForm pose_product(const PoseProduct& p, double tau, const EffectSignals& s0, const Vector6& home) {
  TermForm f;
  const std::string t = kPoseComponent[p.target], a = kPoseComponent[p.pose_factor];
  const bool pose_pair = p.factor.rfind("pose:", 0) == 0;
  const int b = pose_pair ? p.factor.back() - '0' : -1;
  const bool timed = p.factor == "temp_C" || p.factor == "t_s";
  const bool instrument = p.target < 3 && timed;
  const std::string factor_name = pose_pair ? std::string(kPoseComponent[b]) : p.factor;
  f.name = std::string(instrument ? "instrument_" : "platform_") + t + "_with_" + a + "_times_" + factor_name;
  f.site = instrument ? ModelSite::measurement : ModelSite::platform;
  std::string unit = std::string(kPoseUnit[p.pose_factor]);
  if (p.factor == "load_N") unit += "_N";
  else if (p.factor == "temp_C") unit += "_K";
  else if (p.factor == "t_s" && !(tau > 0.0)) unit += "_h";
  else if (pose_pair) unit += std::string("_") + kPoseUnit[b];
  f.coefficients = {t + "_" + kPoseUnit[p.target] + "_per_" + unit};
  std::string text;
  if (pose_pair) text = "(" + factor_name + " - " + factor_name + "_home)";
  else if (p.factor == "load_N") text = "load_N";
  else text = response_text(s0, tau, p.factor == "t_s");
  f.formula = "d" + t + (instrument ? "_measured" : "_platform") + " = c * (" + a + " - " + a + "_home) * " + text +
              " (the commanded pose)";
  f.family = pose_pair ? "pose" : p.factor == "load_N" ? "load" : p.factor == "temp_C" ? "temperature" : "time";
  f.signal_name = pose_pair ? std::string(kPoseSignal[b]) : p.factor;
  if (pose_pair) {
    f.physics = "The platform's " + t + " error depends on two components of its pose together, " + a + " times " +
                factor_name + ": a tilt acting through a lever arm (an Abbe offset), a joint whose error depends on "
                "the orientation as well as the position; a product of the pose that no pose quadratic of the "
                "position spans.";
  } else if (p.factor == "load_N") {
    f.physics = "The platform's " + t + " error grows with the payload and with its " + a +
                " together: the load's moment about the joints, or the plate's bending, changes with the pose. "
                "Neither the load alone nor the pose alone gives it.";
  } else {
    const std::string when = p.factor == "temp_C" ? "the temperature rises" : "time goes on";
    f.physics = instrument ? "The instrument's " + t + " reading changes with the platform's " + a + " as " + when +
                                 ": a scale or alignment of the instrument that drifts (the air's refractive index along "
                                 "the beam, its stand warming), a product of the pose and " + p.factor + "."
                           : "The platform's " + t + " orientation changes with its " + a + " as " + when +
                                 ": a joint or support warming unevenly tilts the platform more the further it reaches, "
                                 "a product of the pose and " + p.factor + ".";
  }
  f.evidence = "follows the commanded " + a + " times " + factor_name;
  const PoseProduct q = p;
  f.pose = [q, tau, home](const EffectSignals& sig, int stop, const ParameterJacobian&, double* col) {
    col[q.target] = (pose_component(sig, stop, q.pose_factor) - home[q.pose_factor]) *
                    product_factor(sig, q.factor, tau, stop, home);
  };
  f.signal = [q, b](const EffectSignals& sig, int stop, int) {
    if (b >= 0) return pose_component(sig, stop, b);
    if (q.factor == "load_N") return sig.load_N[stop];
    return q.factor == "temp_C" ? sig.temperature_C[stop] : sig.time_s[stop];
  };
  if (timed) {
    f.constant_name = "time_constant_s";
    f.grid = time_constant_grid(s0);
    f.nominal = 0.0;
    const EffectSignals* sp = &s0;
    f.make = [q, sp, home](double v) { return pose_product(q, v, *sp, home); };
  }
  return f;
}

// The pose-site terms the scans of the geometry-calibrated training residual call for.
void append_pose_site_terms(const EffectSignals& s, const Geometry& nominal,
                            std::vector<std::shared_ptr<const PhysicsEffect>>& out) {
  const int n = s.stop_count();
  if (static_cast<int>(s.geometry_residual.size()) != n || static_cast<int>(s.nominal_poses.size()) != n) return;
  const Vector6 home = nominal.home.components();
  std::vector<Vector6> commanded(n);
  for (int k = 0; k < n; ++k) commanded[k] = s.nominal_poses[k].components();
  for (const PosePeriod& p : residual_pose_periods(commanded, s.geometry_residual)) {
    double lo = std::numeric_limits<double>::infinity(), hi = -lo;
    for (int k = 0; k < n; ++k) {
      if (!std::isfinite(s.geometry_residual[k][p.target])) continue;
      lo = std::min(lo, commanded[k][p.driver]);
      hi = std::max(hi, commanded[k][p.driver]);
    }
    const double step = std::clamp(0.25 * p.period / std::max(1e-300, hi - lo), 0.005, 0.1);
    out.push_back(std::make_shared<DictionaryEffect>(pose_harmonic(p.driver, p.target, p.period, step, home)));
  }
  for (const PoseProduct& p : residual_pose_products(s, home)) {
    out.push_back(std::make_shared<DictionaryEffect>(pose_product(p, 0.0, s, home)));
  }
}

// The upper-tail χ² quantile with 1 degree of freedom: z with erfc(sqrt(z/2)) = p.
double chi2_1_quantile_upper(double p) {
  double lo = 0.0, hi = 400.0;
  for (int it = 0; it < 80; ++it) {
    const double mid = 0.5 * (lo + hi);
    if (std::erfc(std::sqrt(0.5 * mid)) > p) lo = mid;
    else hi = mid;
  }
  return 0.5 * (lo + hi);
}

}  // namespace

std::vector<PosePeriod> residual_pose_periods(const std::vector<Vector6>& commanded_pose,
                                              const std::vector<Vector6>& residual, int count, double alpha) {
  const size_t n = std::min(commanded_pose.size(), residual.size());
  if (count <= 0 || n < 20) return {};
  constexpr int kOversampling = 4;  // frequency step: a quarter of 1/span
  constexpr double kMaxCycles = 8192.0;
  // Residual components with the same finite stops share the driver's values and sampling.
  struct Group {
    std::vector<size_t> stops;
    std::vector<int> targets;
  };
  std::vector<Group> groups;
  for (int t = 0; t < 6; ++t) {
    std::vector<size_t> stops;
    for (size_t k = 0; k < n; ++k) {
      if (std::isfinite(residual[k][t]) && commanded_pose[k].allFinite()) stops.push_back(k);
    }
    if (stops.size() < 20) continue;
    auto it = std::find_if(groups.begin(), groups.end(), [&](const Group& g) { return g.stops == stops; });
    if (it == groups.end()) groups.push_back({std::move(stops), {t}});
    else it->targets.push_back(t);
  }
  bool rotation = false;
  for (const Group& g : groups) {
    for (int t : g.targets) rotation = rotation || t >= 3;
  }
  struct Scan {
    int driver = 0, target = 0, j_lo = 0, j_hi = 0;
    double span = 0.0, var = 0.0, uc2 = 0.0;
    std::vector<double> u, uc, y;
  };
  std::vector<Scan> scans;
  double independent = 0.0;
  for (int d = 0; d < (rotation ? 6 : 3); ++d) {
    for (const Group& g : groups) {
      const size_t m = g.stops.size();
      std::vector<double> u(m);
      for (size_t i = 0; i < m; ++i) u[i] = commanded_pose[g.stops[i]][d];
      std::vector<double> sorted = u;
      std::sort(sorted.begin(), sorted.end());
      const double lo = sorted.front(), span = sorted.back() - sorted.front();
      if (!(span > 1e-9 * std::max(1.0, std::abs(sorted.back())))) continue;
      // The Nyquist frequency of the pose sampling: half the distinct values per span.
      int distinct = 1;
      for (size_t k = 1; k < m; ++k) distinct += sorted[k] - sorted[k - 1] > 1e-9 * span ? 1 : 0;
      const int j_hi = static_cast<int>(std::floor(kOversampling * std::min(kMaxCycles, 0.5 * (distinct - 1))));
      if (j_hi <= kOversampling + 1) continue;
      double mu = 0.0;
      for (double& v : u) {
        v -= lo;
        mu += v;
      }
      mu /= m;
      std::vector<double> uc(m);
      double uc2 = 0.0;
      for (size_t i = 0; i < m; ++i) {
        uc[i] = u[i] - mu;
        uc2 += uc[i] * uc[i];
      }
      for (int t : g.targets) {
        Scan sc;
        sc.driver = d;
        sc.target = t;
        sc.span = span;
        sc.j_lo = kOversampling;
        sc.j_hi = j_hi;
        sc.u = u;
        sc.uc = uc;
        sc.uc2 = uc2;
        // Mean and linear trend in c removed.
        sc.y.resize(m);
        double my = 0.0, suy = 0.0;
        for (size_t i = 0; i < m; ++i) my += residual[g.stops[i]][t];
        my /= m;
        for (size_t i = 0; i < m; ++i) suy += uc[i] * (residual[g.stops[i]][t] - my);
        const double slope = uc2 > 0.0 ? suy / uc2 : 0.0;
        double ss = 0.0;
        for (size_t i = 0; i < m; ++i) {
          sc.y[i] = residual[g.stops[i]][t] - my - slope * uc[i];
          ss += sc.y[i] * sc.y[i];
        }
        sc.var = ss / std::max<double>(1.0, static_cast<double>(m) - 2.0);
        if (!(sc.var > 0.0)) continue;
        independent += static_cast<double>(sc.j_hi - sc.j_lo) / kOversampling;
        scans.push_back(std::move(sc));
      }
    }
  }
  if (scans.empty()) return {};
  const double gate = 2.0 * std::log(std::max(1.0, independent) / alpha);
  std::vector<PosePeriod> found;
  Eigen::FFT<double> fft;
  std::vector<double> grid;
  fft.SetFlag(Eigen::FFT<double>::HalfSpectrum);
  std::vector<std::complex<double>> spectrum;
  std::vector<double> attenuation;
  int attenuation_L = 0;
  for (const Scan& sc : scans) {
    const size_t m = sc.u.size();
    // The sums Σ y·exp(−2πiνu) at ν_j = j/(4·span) by one FFT: y spread linearly onto a grid of L
    // nodes over [0, 4·span) (the data fill its first quarter), the spreading's attenuation
    // sinc²(j/L) of the sums divided out (j/L ≤ 0.4: what folds back from above L/2 is attenuated
    // at least 8 times more than what it lands on).
    int L = 64;
    while (L < 2.5 * sc.j_hi) L *= 2;
    if (static_cast<int>(attenuation.size()) != sc.j_hi + 1 || attenuation_L != L) {
      attenuation.assign(sc.j_hi + 1, 1.0);
      attenuation_L = L;
      for (int j = 1; j <= sc.j_hi; ++j) {
        const double x = kPi * j / L, sinc = std::sin(x) / x;
        attenuation[j] = sinc * sinc * sinc * sinc;
      }
    }
    const double h = kOversampling * sc.span / L;
    grid.assign(L, 0.0);
    for (size_t k = 0; k < m; ++k) {
      const double x = sc.u[k] / h;
      const int i = std::min(L - 1, static_cast<int>(std::floor(x)));
      const double w = x - i;
      grid[i] += (1.0 - w) * sc.y[k];
      if (i + 1 < L) grid[i + 1] += w * sc.y[k];
    }
    fft.fwd(spectrum, grid);
    const double norm = 0.5 * static_cast<double>(m) * sc.var;
    std::vector<double> z(sc.j_hi + 1, 0.0);
    for (int j = sc.j_lo; j <= sc.j_hi; ++j) z[j] = std::norm(spectrum[j]) / (norm * attenuation[j]);
    std::vector<std::pair<double, int>> peaks;
    for (int j = sc.j_lo + 1; j < sc.j_hi; ++j) {  // interior maxima only: a period shows as a peak
      if (z[j] >= 0.8 * gate && z[j] >= z[j - 1] && z[j] > z[j + 1]) peaks.push_back({z[j], j});
    }
    std::sort(peaks.begin(), peaks.end(), [](const auto& a, const auto& b) { return a.first > b.first; });
    if (peaks.size() > 2) peaks.resize(2);
    for (const auto& peak : peaks) {
      // Golden section on the exact least-squares power between the neighbouring grid frequencies.
      const int j = peak.second;
      auto exact = [&](double nu) { return harmonic_power(sc.u, sc.uc, sc.uc2, sc.y, nu, sc.var); };
      const double g = 0.6180339887498949, step = 1.0 / (kOversampling * sc.span);
      double a = (j - 1) * step, b = (j + 1) * step, c = b - g * (b - a), d = a + g * (b - a);
      double fc = exact(c), fd = exact(d);
      for (int it = 0; it < 16; ++it) {
        if (fc > fd) {
          b = d;
          d = c;
          fd = fc;
          c = b - g * (b - a);
          fc = exact(c);
        } else {
          a = c;
          c = d;
          fc = fd;
          d = a + g * (b - a);
          fd = exact(d);
        }
      }
      const double nu = 0.5 * (a + b), score = exact(nu);
      if (score >= gate && nu > 0.0) found.push_back({sc.driver, sc.target, 1.0 / nu, score});
    }
  }
  std::sort(found.begin(), found.end(), [](const PosePeriod& a, const PosePeriod& b) { return a.score > b.score; });
  if (static_cast<int>(found.size()) > count) found.resize(count);
  return found;
}

std::vector<PoseProduct> residual_pose_products(const EffectSignals& s, const Vector6& home, int count, double alpha) {
  const int n = s.stop_count();
  const std::vector<Vector6>& r = s.geometry_residual;
  if (count <= 0 || static_cast<int>(r.size()) != n || static_cast<int>(s.nominal_poses.size()) != n) return {};
  const std::vector<Vector6> p = commanded_offsets(s, home);
  // The second factors: the load, the temperature's and time's responses at every other time
  // constant of the grid the selection scans (0, 0.06, 0.25 and 1 × the span: the pre-screen
  // flags a product, the selection fits its constant), and the pose components.
  struct Factor {
    std::string name;
    double tau = 0.0;
    std::vector<double> v;
  };
  std::vector<Factor> second;
  if (!s.load_N.empty()) second.push_back({"load_N", 0.0, s.load_N});
  const std::vector<double> grid = time_constant_grid(s);
  std::vector<double> taus;
  for (size_t i = 0; i < grid.size(); i += 2) taus.push_back(grid[i]);
  if (!s.temperature_C.empty() && !s.time_s.empty()) {
    for (double tau : taus) second.push_back({"temp_C", tau, time_response(s, tau, false)});
  }
  if (!s.time_s.empty()) {
    for (double tau : taus) second.push_back({"t_s", tau, time_response(s, tau, true)});
  }
  for (int b = 0; b < 6; ++b) {
    std::vector<double> v(n);
    for (int k = 0; k < n; ++k) v[k] = p[k][b];
    second.push_back({"pose:" + std::to_string(b), 0.0, std::move(v)});
  }
  // Residual components with the same finite stops are screened together.
  struct Group {
    std::vector<int> stops, targets;
  };
  std::vector<Group> groups;
  for (int t = 0; t < 6; ++t) {
    std::vector<int> stops;
    for (int k = 0; k < n; ++k) {
      if (std::isfinite(r[k][t])) stops.push_back(k);
    }
    if (stops.size() < 20) continue;
    auto it = std::find_if(groups.begin(), groups.end(), [&](const Group& g) { return g.stops == stops; });
    if (it == groups.end()) groups.push_back({std::move(stops), {t}});
    else it->targets.push_back(t);
  }
  auto skipped = [](int a, const Factor& f) {
    if (f.name.rfind("pose:", 0) != 0) return false;
    const int b = f.name.back() - '0';
    return b < a || (a < 3 && b < 3);  // each pair once; pairs of positions: the pose quadratics
  };
  int tests = 0;
  for (const Group& g : groups) {
    for (int a = 0; a < 6; ++a) {
      for (const Factor& f : second) tests += skipped(a, f) ? 0 : static_cast<int>(g.targets.size());
    }
  }
  if (tests == 0) return {};
  const double gate = chi2_1_quantile_upper(alpha / tests);
  std::vector<PoseProduct> kept;
  for (const Group& g : groups) {
    const int m = static_cast<int>(g.stops.size());
    const int targets = static_cast<int>(g.targets.size());
    std::vector<double> y(static_cast<size_t>(m) * targets), yy(targets, 0.0);
    for (int j = 0; j < targets; ++j) {
      for (int i = 0; i < m; ++i) {
        y[j * m + i] = r[g.stops[i]][g.targets[j]];
        yy[j] += y[j * m + i] * y[j * m + i];
      }
    }
    for (int a = 0; a < 6; ++a) {
      for (const Factor& f : second) {
        if (skipped(a, f)) continue;
        const bool square = f.name == "pose:" + std::to_string(a);
        // Columns 1, a, (b), g = a·b; the partial F of g beyond the others.
        const int cols = square ? 3 : 4;
        Eigen::Matrix4d G = Eigen::Matrix4d::Zero();
        Eigen::Matrix<double, 4, Eigen::Dynamic> h = Eigen::Matrix<double, 4, Eigen::Dynamic>::Zero(4, targets);
        for (int i = 0; i < m; ++i) {
          const int k = g.stops[i];
          const double va = p[k][a], vb = f.v[k];
          const Eigen::Vector4d x = square ? Eigen::Vector4d(1.0, va, va * vb, 0.0) : Eigen::Vector4d(1.0, va, vb, va * vb);
          G.noalias() += x * x.transpose();
          for (int j = 0; j < targets; ++j) h.col(j) += x * y[j * m + i];
        }
        if (m <= cols + 1) continue;
        // Scaled to a unit diagonal (the factors' units differ by orders of magnitude).
        std::array<double, 4> scale{};
        bool degenerate = false;
        for (int i = 0; i < cols; ++i) {
          degenerate = degenerate || !(G(i, i) > 0.0);
          scale[i] = degenerate ? 0.0 : 1.0 / std::sqrt(G(i, i));
        }
        if (degenerate) continue;
        Eigen::MatrixXd Gs(cols, cols);
        for (int i = 0; i < cols; ++i) {
          for (int j = 0; j < cols; ++j) Gs(i, j) = scale[i] * G(i, j) * scale[j];
        }
        const Eigen::LDLT<Eigen::MatrixXd> main_fit(Gs.topLeftCorner(cols - 1, cols - 1)), full_fit(Gs);
        if (main_fit.info() != Eigen::Success || full_fit.info() != Eigen::Success ||
            !(main_fit.vectorD().minCoeff() > 1e-10) || !(full_fit.vectorD().minCoeff() > 1e-10)) {
          continue;
        }
        for (int j = 0; j < targets; ++j) {
          Eigen::VectorXd hs(cols);
          for (int i = 0; i < cols; ++i) hs[i] = scale[i] * h(i, j);
          const double rss_main = yy[j] - hs.head(cols - 1).dot(main_fit.solve(hs.head(cols - 1)));
          const double rss_full = yy[j] - hs.dot(full_fit.solve(hs));
          if (!(rss_full > 0.0)) continue;
          const double F = (rss_main - rss_full) / (rss_full / (m - cols));
          if (!(F > gate)) continue;
          const int t = g.targets[j];
          auto same = [&](const PoseProduct& q) { return q.target == t && q.pose_factor == a && q.factor == f.name; };
          auto it = std::find_if(kept.begin(), kept.end(), same);
          if (it == kept.end()) kept.push_back({t, a, f.name, f.tau, F});
          else if (F > it->score) *it = {t, a, f.name, f.tau, F};
        }
      }
    }
  }
  std::sort(kept.begin(), kept.end(), [](const PoseProduct& a, const PoseProduct& b) { return a.score > b.score; });
  if (static_cast<int>(kept.size()) > count) kept.resize(count);
  return kept;
}
// ---- end of issue 12, round 5: the pose sites ----

std::vector<std::shared_ptr<const PhysicsEffect>> discovery_dictionary(const EffectSignals& s, const Geometry& nominal) {
  std::vector<std::shared_ptr<const PhysicsEffect>> out;
  auto add = [&](TermForm f) { out.push_back(std::make_shared<DictionaryEffect>(std::move(f))); };
  const Scales sc = travel_scales(s), common_sc = common_scales(sc);
  const bool has_time = !s.time_s.empty(), has_temp = !s.temperature_C.empty(), has_load = !s.load_N.empty();
  const double lead = s.screw_lead_mm;

  // Leg site.
  for (int order : {2, 3}) {
    TermForm f;
    f.name = order == 2 ? "travel_quadratic" : "travel_cubic";
    f.coefficients = {order == 2 ? "quadratic_mm" : "cubic_mm"};
    f.signal_name = "q_mm";
    f.family = "joint";
    f.formula = order == 2 ? "dq_i = c_i * P2(u_i), u_i = (q_i - " + format_number("%.4g", sc.q_mid[0]) + ")/" + format_number("%.4g", sc.q_half[0]) + ", P2 = (3u^2 - 1)/2"
                           : "dq_i = c_i * P3(u_i), P3 = (5u^3 - 3u)/2 (u the travel normalised to -1..1)";
    f.physics = order == 2 ? "The travel error is not proportional to the travel: it grows quadratically along the "
                             "screw (a lead error that changes along the screw, a bent screw or a misaligned guide)."
                           : "The travel error has an S-shaped (cubic) profile along the screw: a lead error that "
                             "changes sign along the screw.";
    f.evidence = order == 2 ? "curves quadratically with its travel" : "follows an S-shaped curve of its travel";
    f.joint = [sc, order](const EffectSignals& sig, int stop, int leg, double* b) {
      const double u = (sig.q_mm[stop][leg] - sc.q_mid[leg]) / sc.q_half[leg];
      b[0] = order == 2 ? 0.5 * (3.0 * u * u - 1.0) : 0.5 * (5.0 * u * u * u - 3.0 * u);
    };
    f.signal = [](const EffectSignals& sig, int stop, int leg) { return sig.q_mm[stop][leg]; };
    f.rival = order == 2 ? "travel P2" : "travel P3";
    add(f);
  }
  // Direction × a polynomial of the travel: a dead band that depends on position (P0..P2).
  if (!s.history.direction.empty()) {
    add(dead_band_along_travel(sc, 2, false));
    add(dead_band_along_travel(common_sc, 2, true));
  }
  add(lost_motion(1.0));
  {
    TermForm f;
    f.name = "following_error";
    f.coefficients = {"fraction_of_move"};
    f.signal_name = "move_mm";
    f.family = "velocity";
    f.formula = "dq_i(k) = c_i * (q_i(k) - q_i(k-1))";
    f.physics = "The joint has not settled where it was commanded when the pose is measured: it stops short of "
                "(or overshoots) its target by a fraction of the last move, a following error of the drive.";
    f.evidence = "is proportional to the last move of the joint";
    f.joint = [](const EffectSignals& sig, int stop, int leg, double* b) {
      b[0] = stop > 0 ? sig.q_mm[stop][leg] - sig.q_mm[stop - 1][leg] : 0.0;
    };
    f.signal = [](const EffectSignals& sig, int stop, int leg) {
      return stop > 0 ? sig.q_mm[stop][leg] - sig.q_mm[stop - 1][leg] : 0.0;
    };
    add(f);
  }
  if (has_load) {
    TermForm f;
    f.name = "compliance_along_travel";
    f.coefficients = {"compliance_gradient_mm_per_N"};
    f.signal_name = "leg_force_N";
    f.family = "load";
    f.formula = "dq_i = -c_i * tau_i(load_N) * u_i (u_i the travel normalised to -1..1)";
    f.physics = "The drive's stiffness changes with the nut's position on the screw (the free screw length "
                "between nut and bearing), so the deflection under load grows along the travel.";
    f.evidence = "follows the axial force times the travel";
    f.joint = [sc](const EffectSignals& sig, int stop, int leg, double* b) {
      const double u = (sig.q_mm[stop][leg] - sc.q_mid[leg]) / sc.q_half[leg];
      b[0] = -leg_force(sig, stop, leg) * u;
    };
    f.signal = [](const EffectSignals& sig, int stop, int leg) { return leg_force(sig, stop, leg); };
    add(f);
  }
  if (lead > 0.0) {
    TermForm f;
    f.name = "screw_second_harmonic";
    f.coefficients = {"sine_mm", "cosine_mm"};
    f.signal_name = "q_mod_lead_mm";
    f.family = "screw_phase";
    f.formula = "dq_i = a_i sin(4*pi*q_i/" + format_number("%.4g", lead) + " mm) + b_i cos(4*pi*q_i/" + format_number("%.4g", lead) + " mm)";
    f.physics = "An error that repeats twice per screw turn (an oval nut or an eccentric coupling), at half the "
                "declared lead.";
    f.evidence = "repeats twice per turn of its screw";
    f.joint = [lead](const EffectSignals& sig, int stop, int leg, double* b) {
      const double a = 4.0 * kPi * sig.q_mm[stop][leg] / lead;
      b[0] = std::sin(a);
      b[1] = std::cos(a);
    };
    f.signal = [lead](const EffectSignals& sig, int stop, int leg) {
      const double r = std::fmod(sig.q_mm[stop][leg], lead);
      return r < 0.0 ? r + lead : r;
    };
    add(f);
  }
  if (has_temp || has_time) {
    TermForm f;
    f.name = "thermal_along_travel";
    f.coefficients = {has_temp ? "expansion_per_K" : "expansion_per_h"};
    f.signal_name = has_temp ? "temp_C" : "t_s";
    f.family = has_temp ? "temperature" : "time";
    f.formula = "dq_i = c_i * " + response_text(s, 0.0) + " * q_i";
    f.physics = "The screw expands along its length as it warms, so the error grows with both the temperature "
                "rise and the nut's distance from the fixed bearing.";
    f.evidence = "grows with the temperature rise times its travel";
    f.joint = [](const EffectSignals& sig, int stop, int leg, double* b) {
      b[0] = time_response(sig, 0.0)[stop] * sig.q_mm[stop][leg];
    };
    f.signal = [has_temp](const EffectSignals& sig, int stop, int) {
      return has_temp ? sig.temperature_C[stop] : sig.time_s[stop];
    };
    add(f);
  }

  // Products of two base signals (direction, the payload load_N, a time response, P1 and P2 of
  // the travel), per leg and common to all legs. Products a family above already spans are not
  // made: direction × P1, P2 (dead_band_along_travel), load × P1 (compliance_along_travel reads
  // the leg force × the travel),
  // time × P1 (thermal_along_travel with thermal_growth), P1 × P2 (the travel polynomials).
  {
    const std::vector<JointSignal> base = joint_signals(s, sc);
    const std::vector<JointSignal> common_base = joint_signals(s, common_sc);
    auto spanned = [](const JointSignal& a, const JointSignal& b) {
      if (b.name != "q_mm") return false;
      if (a.name == "q_mm") return true;
      return a.name == "direction" || b.text.rfind("P1", 0) == 0;
    };
    for (size_t i = 0; i < base.size(); ++i) {
      for (size_t j = i + 1; j < base.size(); ++j) {
        if (spanned(base[i], base[j])) continue;
        add(signal_product(base[i], base[j], false, 0.0, s));
        add(signal_product(common_base[i], common_base[j], true, 0.0, s));
      }
    }
  }

  // All legs as one.
  if (has_temp || has_time) {
    TermForm f = thermal_common(0.0, s);
    if (has_time) {
      const EffectSignals* sp = &s;
      f.make = [sp](double tau) { return thermal_common(tau, *sp); };
    }
    add(f);
  }
  {
    // The joints' speed during the last move: the recording has no move times, so the move is
    // taken as coordinated, its longest axis at the drives' speed limit v_max: v_i = v_max·m_i /
    // max_j |m_j| (m the last move). The lag times v_max is the coefficient.
    TermForm f;
    f.name = "common_servo_lag";
    f.site = ModelSite::all_legs;
    f.coefficients = {"lag_times_speed_limit_mm"};
    f.signal_name = "relative_velocity";
    f.family = "velocity";
    f.formula = "dq_i(k) = c * m_i(k) / max_j |m_j(k)| for every leg i (m the last move: the speed of a coordinated "
                "move relative to its fastest axis; c = servo lag x speed limit)";
    f.physics = "Every drive trails its command by the same time: the joints have not quite arrived when the pose is "
                "measured, by a distance proportional to the speed of the last move (a servo lag common to all axes).";
    f.evidence = "follows the speed of the last move, equally on every leg";
    auto velocity = [](const EffectSignals& sig, int stop, int leg) {
      if (stop == 0) return 0.0;
      const JointVector m = sig.q_mm[stop] - sig.q_mm[stop - 1];
      const double longest = m.cwiseAbs().maxCoeff();
      return longest > 1e-9 ? m[leg] / longest : 0.0;
    };
    f.joint = [velocity](const EffectSignals& sig, int stop, int leg, double* b) { b[0] = velocity(sig, stop, leg); };
    f.signal = velocity;
    add(f);
  }
  {
    TermForm f;
    f.name = "common_lead_scale";
    f.site = ModelSite::all_legs;
    f.coefficients = {"scale_error_mm_per_mm"};
    f.signal_name = "q_mm";
    f.family = "joint";
    f.formula = "dq_i = c * q_i for every leg i";
    f.physics = "Every screw's travel is off by the same proportion (screws from one batch, or a drive setting such "
                "as steps per mm that is common to all axes).";
    f.evidence = "grows in proportion to the travel, equally on every leg";
    f.joint = [](const EffectSignals& sig, int stop, int leg, double* b) { b[0] = sig.q_mm[stop][leg]; };
    f.signal = [](const EffectSignals& sig, int stop, int leg) { return sig.q_mm[stop][leg]; };
    f.rival = "scale";
    add(f);
  }
  {
    TermForm f;
    f.name = "common_travel_quadratic";
    f.site = ModelSite::all_legs;
    f.coefficients = {"quadratic_mm"};
    f.signal_name = "q_mm";
    f.family = "joint";
    f.formula = "dq_i = c * P2(q_i/" + format_number("%.4g", common_sc.q_half[0]) + " mm) for every leg i";
    f.physics = "Every actuator's travel error curves the same way along its stroke (a common guide or screw form error).";
    f.evidence = "curves with the travel, equally on every leg";
    f.joint = [common_sc](const EffectSignals& sig, int stop, int leg, double* b) {
      const double u = normalised_travel(common_sc, sig, stop, leg);
      b[0] = 0.5 * (3.0 * u * u - 1.0);
    };
    f.signal = [](const EffectSignals& sig, int stop, int leg) { return sig.q_mm[stop][leg]; };
    f.rival = "travel P2";
    add(f);
  }
  {
    TermForm f;
    f.name = "common_travel_cubic";
    f.site = ModelSite::all_legs;
    f.coefficients = {"cubic_mm"};
    f.signal_name = "q_mm";
    f.family = "joint";
    f.formula = "dq_i = c * P3(q_i/" + format_number("%.4g", common_sc.q_half[0]) + " mm) for every leg i (P3 = (5u^3 - 3u)/2)";
    f.physics = "Every actuator's travel error has the same S-shaped profile along its stroke (screws from one batch "
                "sharing a cumulative lead deviation).";
    f.evidence = "follows an S-shaped curve of the travel, equally on every leg";
    f.joint = [common_sc](const EffectSignals& sig, int stop, int leg, double* b) {
      b[0] = legendre(3, normalised_travel(common_sc, sig, stop, leg));
    };
    f.signal = [](const EffectSignals& sig, int stop, int leg) { return sig.q_mm[stop][leg]; };
    f.rival = "travel P3";
    add(f);
  }
  if (has_load) {
    TermForm f;
    f.name = "common_compliance";
    f.site = ModelSite::all_legs;
    f.coefficients = {"compliance_mm_per_N"};
    f.signal_name = "leg_force_N";
    f.family = "load";
    f.formula = "dq_i = -c * tau_i(load_N) for every leg i";
    f.physics = "Every drive yields by the same compliance under its axial force (identical drives).";
    f.evidence = "follows the axial force the load puts on every leg with one compliance";
    f.joint = [](const EffectSignals& sig, int stop, int leg, double* b) { b[0] = -leg_force(sig, stop, leg); };
    f.signal = [](const EffectSignals& sig, int stop, int leg) { return leg_force(sig, stop, leg); };
    add(f);
  }

  // Geometry: a dimension that follows the temperature or a time response.
  if (has_temp || has_time) {
    for (const char* name : {"bar_growth", "base_radius_growth", "platform_radius_growth"}) {
      add(dimension_growth(name, 0.0, s, nominal));
    }
  }

  if (has_time) {
    // A warm-up in time even where temp_C exists (a part that warms on its own, not with the
    // machine's sensor): every bar, the base and the platform radius, and each single bar.
    if (has_temp) {
      for (const char* name : {"bar_warmup", "base_radius_warmup", "platform_radius_warmup"}) {
        add(dimension_growth(name, 0.0, s, nominal, true));
      }
    }
    for (int leg = 0; leg < kLegCount; ++leg) add(dimension_growth("single_bar_growth", 0.0, s, nominal, true, leg));
  }
  // A dimension changing with the travel: per leg, and alike on every leg (-1). A radial or
  // tangential anchor move linear in the travel is an axis tilt, which the geometry already has.
  // A bar length changing with the travel is not made: it moves the platform as the leg's own
  // travel error does, scaled by the cosine between bar and axis, and the held-out stops cannot
  // tell the two apart (DEV, round 3: the bar reading took screw_progressive_lead's q² in 3 of 5
  // seeds, a tie decided by the geometric correction).
  for (int leg = -1; leg < kLegCount; ++leg) {
    const Scales& scales = leg < 0 ? common_sc : sc;
    add(dimension_along_travel("base_radial", 2, leg, scales, nominal));
    add(dimension_along_travel("base_tangential", 2, leg, scales, nominal));
  }

  // Platform.
  if (has_load) {
    TermForm f;
    f.name = "platform_rotation_under_load";
    f.site = ModelSite::platform;
    f.coefficients = {"rx_rad_per_N", "ry_rad_per_N", "rz_rad_per_N"};
    f.signal_name = "load_N";
    f.family = "load";
    f.formula = "d(rx, ry, rz)_platform = (a, b, c) * load_N";
    f.physics = "The platform turns under the load (it twists or tilts on its joints or bends), in proportion to the "
                "load, while the legs keep their lengths.";
    f.evidence = "turns with the load on the platform, the same at every pose";
    f.pose = [](const EffectSignals& sig, int stop, const ParameterJacobian&, double* a) {
      const double load = sig.load_N[stop];
      for (int c = 0; c < 3; ++c) a[6 * c + 3 + c] = load;
    };
    f.signal = [](const EffectSignals& sig, int stop, int) { return sig.load_N[stop]; };
    add(f);
  }
  if (static_cast<int>(s.nominal_poses.size()) == s.stop_count()) {
    TermForm f;
    f.name = "platform_rotation_with_pose";
    f.site = ModelSite::platform;
    f.coefficients = {"rx_rad_per_mm_x", "ry_rad_per_mm_x", "rz_rad_per_mm_x",
                      "rx_rad_per_mm_y", "ry_rad_per_mm_y", "rz_rad_per_mm_y"};
    f.signal_name = "x_mm";
    f.family = "pose";
    f.formula = "d(rx, ry, rz)_platform = A * (x, y) (x, y the commanded position relative to home)";
    f.physics = "The platform's orientation error changes along its horizontal reach (a guide or joint that twists "
                "the platform as it moves out), which no link length produces.";
    f.evidence = "turns with the horizontal position of the platform";
    const Vector3 home = nominal.home.position_B_mm;
    f.pose = [home](const EffectSignals& sig, int stop, const ParameterJacobian&, double* a) {
      const Vector3 p = sig.nominal_poses[stop].position_B_mm - home;
      for (int c = 0; c < 3; ++c) {
        a[6 * c + 3 + c] = p.x();
        a[6 * (3 + c) + 3 + c] = p.y();
      }
    };
    f.signal = [](const EffectSignals& sig, int stop, int) { return sig.nominal_poses[stop].position_B_mm.x(); };
    add(f);
  }
  if (has_time) add(rotation_drift(0.0, s));
  if (has_load) {
    TermForm f;
    f.name = "platform_sag_under_load";
    f.site = ModelSite::platform;
    f.coefficients = {"sag_z_mm_per_N", "tilt_rx_rad_per_N", "tilt_ry_rad_per_N"};
    f.signal_name = "load_N";
    f.family = "load";
    f.formula = "d(z, rx, ry)_platform = (a, b, c) * load_N";
    f.physics = "The platform itself bends under the load: its measured point sags and tilts in proportion to the "
                "load while the legs keep their lengths.";
    f.evidence = "follows the load on the platform, the same at every pose";
    f.pose = [](const EffectSignals& sig, int stop, const ParameterJacobian&, double* a) {
      const double load = sig.load_N[stop];
      a[0 * 6 + 2] = load;
      a[1 * 6 + 3] = load;
      a[2 * 6 + 4] = load;
    };
    f.signal = [](const EffectSignals& sig, int stop, int) { return sig.load_N[stop]; };
    add(f);
  }
  if (static_cast<int>(s.nominal_poses.size()) == s.stop_count()) {
    for (int c = 0; c < 6; ++c) add(platform_pose_quadratic(c, nominal.home.position_B_mm));
    add(platform_play(nominal.home.components()));
  }

  // Measurement.
  if (has_time) {
    TermForm f = instrument_drift(0.0, s);
    const EffectSignals* sp = &s;
    f.make = [sp](double tau) { return instrument_drift(tau, *sp); };
    add(f);
  }
  if (has_time && !s.candidate_periods_s.empty()) add(instrument_periodic(s.candidate_periods_s.front(), s));
  if (has_time && static_cast<int>(s.nominal_poses.size()) == s.stop_count()) {
    add(instrument_rotation_drift(0.0, s, nominal.home.position_B_mm));
  }
  if (static_cast<int>(s.nominal_poses.size()) == s.stop_count()) {
    TermForm f;
    f.name = "instrument_scale";
    f.site = ModelSite::measurement;
    f.coefficients = {"scale_error_mm_per_mm"};
    f.signal_name = "distance_from_home_mm";
    f.family = "pose";
    f.formula = "p_measured = p + s * (p - p_home) (one length scale of the instrument)";
    f.physics = "The instrument's length scale is off (an uncompensated refractive index or a wrong scale "
                "setting): every measured position is stretched about the instrument's reference, in every "
                "direction, including components the screws cannot produce.";
    f.evidence = "grows in proportion to the distance from home, in every direction";
    const Vector3 home = nominal.home.position_B_mm;
    f.pose = [home](const EffectSignals& sig, int stop, const ParameterJacobian&, double* a) {
      const Vector3 p = sig.nominal_poses[stop].position_B_mm - home;
      for (int c = 0; c < 3; ++c) a[c] = p[c];
    };
    f.signal = [home](const EffectSignals& sig, int stop, int) { return (sig.nominal_poses[stop].position_B_mm - home).norm(); };
    f.rival = "scale";
    add(f);
  }
  // Change points: a step once in stop order, at the leg and the measurement site.
  if (!s.candidate_break_stops.empty()) {
    const int b = s.candidate_break_stops.front();
    add(step_in_order(ModelSite::leg, b, s));
    add(step_in_order(ModelSite::measurement, b, s));
  }
  if (static_cast<int>(s.nominal_poses.size()) == s.stop_count()) {
    TermForm f;
    f.name = "measurement_lag";
    f.site = ModelSite::measurement;
    f.coefficients = {"fraction_of_previous_stop"};
    f.signal_name = "stop_index";
    f.family = "order";
    f.formula = "pose_measured(k) = pose(k) + c * (pose(k-1) - pose(k))";
    f.physics = "The instrument's reading is taken before the platform has settled, or is averaged over the move: "
                "it holds a fraction of the previous stop's pose.";
    f.evidence = "points back towards the previous stop";
    f.pose = [](const EffectSignals& sig, int stop, const ParameterJacobian&, double* a) {
      if (stop == 0) return;
      const Vector6 d = sig.nominal_poses[stop - 1].components() - sig.nominal_poses[stop].components();
      for (int c = 0; c < 6; ++c) a[c] = d[c];
    };
    f.signal = [](const EffectSignals&, int stop, int) { return static_cast<double>(stop); };
    f.rival = "move";  // weighed against common_move_into_stop, the joint-space reading
    add(f);
  }
  // Issue 12, round 5: harmonics of the pose and products with the pose, where the scans see them.
  append_pose_site_terms(s, nominal, out);
  // Local bases and usage responses (local_bases.hpp).
  add_local_families(s, out);
  // Responses in time that start at an onset inside the recording (time_onset_families.hpp).
  add_time_onset_families(s, out);
  // The measurement lag whose part changes with a signal (measurement_lag_families.hpp).
  add_measurement_lag_families(s, out);
  // The rotation, of the platform or the instrument's frame, along every signal (rotation_families.hpp).
  add_rotation_families(s, nominal.home.components(), out);
  // One leg's geometric dimension moving with one of its signals (geometry_signal_families.hpp).
  add_geometry_signal_families(s, nominal, out);
  // Every (target, signal, shape) cell no family above spans, by one generic pre-scan (grid_families.hpp).
  add_grid_families(s, nominal, out);
  return out;
}

std::vector<double> dictionary_time_constant_grid(const EffectSignals& signals) { return time_constant_grid(signals); }

std::vector<double> residual_time_periods(const std::vector<double>& time_s, const std::vector<Vector3>& residual_mm,
                                          const std::vector<bool>& valid, int count) {
  std::vector<double> t;
  std::vector<Vector3> r;
  for (size_t k = 0; k < time_s.size() && k < residual_mm.size() && k < valid.size(); ++k) {
    if (!valid[k] || !std::isfinite(time_s[k])) continue;
    t.push_back(time_s[k]);
    r.push_back(residual_mm[k]);
  }
  const size_t m = t.size();
  if (m < 20 || count <= 0) return {};
  const double t0 = *std::min_element(t.begin(), t.end()), span = *std::max_element(t.begin(), t.end()) - t0;
  if (!(span > 0.0)) return {};
  // Mean and linear trend removed per component (a drift would swamp the low frequencies).
  double st = 0.0, stt = 0.0;
  for (double& v : t) {
    v -= t0;
    st += v;
    stt += v * v;
  }
  const double tm = st / m, var_t = stt / m - tm * tm;
  for (int c = 0; c < 3; ++c) {
    double sr = 0.0, str = 0.0;
    for (size_t k = 0; k < m; ++k) {
      sr += r[k][c];
      str += t[k] * r[k][c];
    }
    const double rm = sr / m, slope = var_t > 0.0 ? (str / m - tm * rm) / var_t : 0.0;
    for (size_t k = 0; k < m; ++k) r[k][c] -= rm + slope * (t[k] - tm);
  }
  std::vector<double> dt;
  for (size_t k = 1; k < m; ++k) dt.push_back(std::abs(t[k] - t[k - 1]));
  std::nth_element(dt.begin(), dt.begin() + dt.size() / 2, dt.end());
  const double median_dt = std::max(1e-9, dt[dt.size() / 2]);
  // At least one full cycle in the run, at most the Nyquist frequency of the typical spacing;
  // frequency step a quarter of the resolution 1/span.
  const double f_lo = 1.0 / span, f_hi = 0.5 / median_dt, df = 0.25 / span;
  const int steps = std::min(20000, static_cast<int>((f_hi - f_lo) / df) + 1);
  if (steps < 3) return {};
  std::vector<double> power(steps);
  for (int i = 0; i < steps; ++i) {
    const double w = 2.0 * kPi * (f_lo + i * df);
    Vector3 a = Vector3::Zero(), b = Vector3::Zero();
    for (size_t k = 0; k < m; ++k) {
      const double sn = std::sin(w * t[k]), cs = std::cos(w * t[k]);
      a += r[k] * sn;
      b += r[k] * cs;
    }
    power[i] = a.squaredNorm() + b.squaredNorm();
  }
  std::vector<int> peaks;
  for (int i = 0; i < steps; ++i) {
    const bool left = i == 0 || power[i] >= power[i - 1], right = i + 1 == steps || power[i] >= power[i + 1];
    if (left && right) peaks.push_back(i);
  }
  std::sort(peaks.begin(), peaks.end(), [&](int a, int b) { return power[a] > power[b]; });
  std::vector<double> periods;
  for (size_t j = 0; j < peaks.size() && static_cast<int>(periods.size()) < count; ++j) {
    periods.push_back(1.0 / (f_lo + peaks[j] * df));
  }
  return periods;
}

}  // namespace hexaglide
