#include "hexaglide/diagnosis/synthesis_effects.hpp"

#include <algorithm>
#include <cmath>
#include <set>

#include "hexaglide/diagnosis/signal_families.hpp"
#include "hexaglide/invalid_input.hpp"
#include "hexaglide/units.hpp"

namespace hexaglide {
namespace {

using hexaglide::kPi;

std::string text(double v) { return std::to_string(v); }

bool is_one_of(const std::string& name, const std::vector<std::string>& names) {
  return std::find(names.begin(), names.end(), name) != names.end();
}

std::string joined(const std::vector<std::string>& names) {
  std::string t;
  for (size_t k = 0; k < names.size(); ++k) t += (k ? ", " : "") + names[k];
  return t;
}

double form_value(const SignalFactor& f, double signal, double phase_rad, double* lag_state, double dt_s) {
  const double s = signal - f.centre;
  switch (f.form) {
    case SignalForm::linear: return s;
    case SignalForm::square: return s * s;
    case SignalForm::cube: return s * s * s;
    case SignalForm::abs: return std::abs(s);
    case SignalForm::sign: return s > 0.0 ? 1.0 : (s < 0.0 ? -1.0 : 0.0);
    case SignalForm::sine: return std::sin(2.0 * kPi * s / f.period + phase_rad);
    case SignalForm::cosine: return std::cos(2.0 * kPi * s / f.period + phase_rad);
    case SignalForm::saturating: return 1.0 - std::exp(-s / f.time_constant);
    case SignalForm::decay: return std::exp(-s / f.time_constant);
    case SignalForm::lag: {
      // Exact for a signal held constant over the interval since the previous stop.
      *lag_state += (s - *lag_state) * (1.0 - std::exp(-dt_s / f.time_constant));
      return *lag_state;
    }
    case SignalForm::step: return s >= f.threshold ? 1.0 : 0.0;
    case SignalForm::tanh: return std::tanh(s / f.scale);
    case SignalForm::gaussian: return std::exp(-(s / f.scale) * (s / f.scale));
  }
  return 0.0;
}

}  // namespace

const char* to_string(SynthesisSite site) {
  switch (site) {
    case SynthesisSite::leg: return "leg";
    case SynthesisSite::all_legs: return "all_legs";
    case SynthesisSite::geometry: return "geometry";
    case SynthesisSite::platform: return "platform";
    case SynthesisSite::measurement: return "measurement";
  }
  return "unknown";
}

SynthesisSite synthesis_site_from_string(const std::string& name, const std::string& pointer) {
  for (SynthesisSite s : {SynthesisSite::leg, SynthesisSite::all_legs, SynthesisSite::geometry, SynthesisSite::platform,
                       SynthesisSite::measurement}) {
    if (name == to_string(s)) return s;
  }
  throw InvalidInput(pointer, name, "unknown site; known: leg, all_legs, geometry, platform, measurement");
}

const char* to_string(SignalForm form) {
  switch (form) {
    case SignalForm::linear: return "linear";
    case SignalForm::square: return "square";
    case SignalForm::cube: return "cube";
    case SignalForm::abs: return "abs";
    case SignalForm::sign: return "sign";
    case SignalForm::sine: return "sine";
    case SignalForm::cosine: return "cosine";
    case SignalForm::saturating: return "saturating";
    case SignalForm::decay: return "decay";
    case SignalForm::lag: return "lag";
    case SignalForm::step: return "step";
    case SignalForm::tanh: return "tanh";
    case SignalForm::gaussian: return "gaussian";
  }
  return "unknown";
}

SignalForm signal_form_from_string(const std::string& name, const std::string& pointer) {
  for (int k = 0; k <= static_cast<int>(SignalForm::gaussian); ++k) {
    if (name == to_string(static_cast<SignalForm>(k))) return static_cast<SignalForm>(k);
  }
  throw InvalidInput(pointer, name,
                     "unknown form; known: linear, square, cube, abs, sign, sine, cosine, saturating, decay, lag, "
                     "step, tanh, gaussian");
}

const std::vector<std::string>& synthesis_signal_names() {
  static const std::vector<std::string> names = {
      "t_s",         "t_h",         "stop_index", "temperature_rise_K", "load_N",       "q_mm",
      "direction",   "reversal_travel_mm",        "move_mm",            "velocity_mm_per_s",
      "accumulated_travel_mm",     "pose_x_mm",  "pose_y_mm",          "pose_z_mm",    "pose_rx_rad",
      "pose_ry_rad", "pose_rz_rad", "pose_move_x_mm", "pose_move_y_mm", "pose_move_z_mm", "pose_move_rx_rad",
      "pose_move_ry_rad", "pose_move_rz_rad", "one"};
  return names;
}

std::string signal_family_of(const std::string& signal) {
  // The one rule of signal families (signal_families.hpp); "one" (a constant) has none.
  return signal == "one" ? std::string() : signal_family(signal);
}

std::string signal_family_of(const ConcealedEffect& e) {
  if (!e.signal_family.empty()) return e.signal_family;
  if (e.factors.empty()) {
    if (e.target == "row_shift") return "order";
    if (e.target == "timing_lag") return "velocity";
    return "pose";
  }
  const SignalFactor& f = e.factors.front();
  if (f.signal == "q_mm" && (f.form == SignalForm::sine || f.form == SignalForm::cosine)) return "screw_phase";
  return signal_family_of(f.signal);
}

double synthesis_signal(const StopSignals& s, const std::string& signal, int leg) {
  if (signal == "t_s") return s.t_s;
  if (signal == "t_h") return s.t_s / 3600.0;
  if (signal == "stop_index") return s.stop_index;
  if (signal == "temperature_rise_K") return s.temperature_rise_K;
  if (signal == "load_N") return s.load_N;
  if (signal == "q_mm") return s.q_mm[leg];
  if (signal == "direction") return s.direction[leg];
  if (signal == "reversal_travel_mm") return s.reversal_travel_mm[leg];
  if (signal == "move_mm") return s.move_mm[leg];
  if (signal == "velocity_mm_per_s") return s.velocity_mm_per_s[leg];
  if (signal == "accumulated_travel_mm") return s.accumulated_travel_mm[leg];
  static const std::vector<std::string> pose = {"pose_x_mm",   "pose_y_mm",   "pose_z_mm",
                                                "pose_rx_rad", "pose_ry_rad", "pose_rz_rad"};
  static const std::vector<std::string> pose_move = {"pose_move_x_mm",   "pose_move_y_mm",   "pose_move_z_mm",
                                                     "pose_move_rx_rad", "pose_move_ry_rad", "pose_move_rz_rad"};
  for (int j = 0; j < 6; ++j) {
    if (signal == pose[j]) return s.pose_offset[j];
    if (signal == pose_move[j]) return s.pose_move[j];
  }
  return 1.0;  // "one"
}

const std::vector<std::string>& effect_targets(SynthesisSite site) {
  static const std::vector<std::string> joint = {"joint_mm"};
  static const std::vector<std::string> geometry = {
      "bar_length_mm",      "base_radial_mm",      "base_tangential_mm",  "base_anchor_x_mm",    "base_anchor_y_mm",   "base_anchor_z_mm",
      "platform_radial_mm", "platform_joint_x_mm", "platform_joint_y_mm", "platform_joint_z_mm"};
  static const std::vector<std::string> platform = {"x_mm", "y_mm", "z_mm", "rx_rad", "ry_rad", "rz_rad"};
  static const std::vector<std::string> measurement = {
      "frame_x_mm",  "frame_y_mm",  "frame_z_mm",  "frame_rx_rad", "frame_ry_rad",
      "frame_rz_rad", "frame_scale", "timing_lag", "row_shift"};
  switch (site) {
    case SynthesisSite::leg:
    case SynthesisSite::all_legs: return joint;
    case SynthesisSite::geometry: return geometry;
    case SynthesisSite::platform: return platform;
    case SynthesisSite::measurement: return measurement;
  }
  return joint;
}

void validate_concealed_effect(const ConcealedEffect& e, const std::string& pointer) {
  if (e.effect.empty()) throw InvalidInput(pointer + "/effect", "\"\"", "an effect needs a name");
  const std::vector<std::string>& targets = effect_targets(e.site);
  if (!is_one_of(e.target, targets)) {
    throw InvalidInput(pointer + "/target", e.target,
                       std::string("unknown target for site ") + to_string(e.site) + "; known: " + joined(targets));
  }
  if (e.site == SynthesisSite::leg && e.legs.empty()) {
    throw InvalidInput(pointer + "/legs", "[]", "an effect at the leg site needs at least one leg");
  }
  if ((e.site == SynthesisSite::all_legs || e.site == SynthesisSite::platform || e.site == SynthesisSite::measurement) &&
      !e.legs.empty()) {
    throw InvalidInput(pointer + "/legs", std::to_string(e.legs[0] + 1),
                       std::string("an effect at the ") + to_string(e.site) + " site acts on no particular leg");
  }
  std::set<int> legs;
  for (size_t k = 0; k < e.legs.size(); ++k) {
    if (e.legs[k] < 0 || e.legs[k] >= kLegCount || !legs.insert(e.legs[k]).second) {
      throw InvalidInput(pointer + "/legs/" + std::to_string(k), std::to_string(e.legs[k] + 1),
                         "legs must be distinct and between 1 and 6");
    }
  }
  if (!std::isfinite(e.size)) throw InvalidInput(pointer + "/size", text(e.size), "must be a finite number");
  if (!e.signal_family.empty()) {
    static const std::vector<std::string> families = {"time", "joint", "direction", "reversal_travel",
                                                      "screw_phase", "temperature", "load", "pose",
                                                      "order", "velocity"};
    if (!is_one_of(e.signal_family, families)) {
      throw InvalidInput(pointer + "/signal_family", e.signal_family, "unknown family; known: " + joined(families));
    }
  }
  for (size_t c = 0; c < e.constants.size(); ++c) {
    if (!std::isfinite(e.constants[c].second)) {
      throw InvalidInput(pointer + "/constants/" + e.constants[c].first, text(e.constants[c].second),
                         "must be a finite number");
    }
  }
  static const std::vector<std::string> per_leg = {"q_mm",    "direction",         "reversal_travel_mm",
                                                    "move_mm", "velocity_mm_per_s", "accumulated_travel_mm"};
  for (size_t k = 0; k < e.factors.size(); ++k) {
    const SignalFactor& f = e.factors[k];
    const std::string p = pointer + "/factors/" + std::to_string(k);
    if (!is_one_of(f.signal, synthesis_signal_names())) {
      throw InvalidInput(p + "/signal", f.signal, "unknown signal; known: " + joined(synthesis_signal_names()));
    }
    if ((e.site == SynthesisSite::platform || e.site == SynthesisSite::measurement) && is_one_of(f.signal, per_leg)) {
      throw InvalidInput(p + "/signal", f.signal,
                         std::string("a signal of one leg cannot drive an effect at the ") + to_string(e.site) +
                             " site");
    }
    if ((f.form == SignalForm::sine || f.form == SignalForm::cosine) && !(f.period > 0.0 && std::isfinite(f.period))) {
      throw InvalidInput(p + "/period", text(f.period), "a periodic form needs a positive period");
    }
    if ((f.form == SignalForm::saturating || f.form == SignalForm::decay || f.form == SignalForm::lag) &&
        !(f.time_constant > 0.0 && std::isfinite(f.time_constant))) {
      throw InvalidInput(p + "/time_constant", text(f.time_constant), "this form needs a positive time constant");
    }
    if ((f.form == SignalForm::tanh || f.form == SignalForm::gaussian) && !(f.scale > 0.0 && std::isfinite(f.scale))) {
      throw InvalidInput(p + "/scale", text(f.scale), std::string(to_string(f.form)) + " needs a positive scale");
    }
    // A constant the form does not use would be ignored: say so rather than conceal something else.
    const bool periodic = f.form == SignalForm::sine || f.form == SignalForm::cosine;
    const bool timed = f.form == SignalForm::saturating || f.form == SignalForm::decay || f.form == SignalForm::lag;
    if (!periodic && f.period != 0.0) {
      throw InvalidInput(p + "/period", text(f.period), std::string("not used by the ") + to_string(f.form) + " form");
    }
    if (!periodic && (f.phase_rad != 0.0 || f.draw_phase)) {
      throw InvalidInput(p + "/phase_deg", f.draw_phase ? "random" : text(f.phase_rad),
                         std::string("not used by the ") + to_string(f.form) + " form");
    }
    if (!timed && f.time_constant != 0.0) {
      throw InvalidInput(p + "/time_constant", text(f.time_constant),
                         std::string("not used by the ") + to_string(f.form) + " form");
    }
    if (f.form != SignalForm::step && f.threshold != 0.0) {
      throw InvalidInput(p + "/threshold", text(f.threshold), std::string("not used by the ") + to_string(f.form) + " form");
    }
    if (f.form != SignalForm::tanh && f.form != SignalForm::gaussian && f.scale != 1.0) {
      throw InvalidInput(p + "/scale", text(f.scale), std::string("not used by the ") + to_string(f.form) + " form");
    }
    if (!std::isfinite(f.centre)) throw InvalidInput(p + "/centre", text(f.centre), "must be a finite number");
    if (!std::isfinite(f.phase_rad) || !std::isfinite(f.threshold)) {
      throw InvalidInput(p + "/phase_deg", text(f.phase_rad), "must be a finite number");
    }
  }
}

ConcealedEffectRun::ConcealedEffectRun(const ConcealedEffect& effect, std::vector<JointVector> phases_rad)
    : effect_(&effect), phases_rad_(std::move(phases_rad)), lag_state_(effect.factors.size(), JointVector::Zero()) {
  phases_rad_.resize(effect.factors.size(), JointVector::Zero());
}

JointVector ConcealedEffectRun::value(const StopSignals& s) {
  JointVector v = JointVector::Constant(effect_->size);
  for (size_t k = 0; k < effect_->factors.size(); ++k) {
    const SignalFactor& f = effect_->factors[k];
    for (int i = 0; i < kLegCount; ++i) {
      v[i] *= form_value(f, synthesis_signal(s, f.signal, i), phases_rad_[k][i], &lag_state_[k][i], s.dt_s);
    }
  }
  return v;
}

}  // namespace hexaglide
