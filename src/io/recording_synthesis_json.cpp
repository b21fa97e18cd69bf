#include "hexaglide/io/recording_synthesis_json.hpp"

#include <nlohmann/json.hpp>

#include "hexaglide/invalid_input.hpp"
#include "hexaglide/io/diagnosis_json.hpp"
#include "hexaglide/io/json_reader.hpp"
#include "hexaglide/units.hpp"

namespace hexaglide::io {
namespace {

using hexaglide::kDegPerRad;

json legs_json(const std::vector<int>& legs) {
  json out = json::array();
  for (int leg : legs) out.push_back(leg + 1);
  return out;
}

SignalFactor factor_from_json(const json& value, const std::string& pointer) {
  require_object(value, pointer);
  reject_unknown_fields(value, {"signal", "form", "period", "phase_deg", "time_constant", "threshold", "scale", "centre"},
                        pointer);
  SignalFactor f;
  f.signal = read_string(require_field(value, "signal", pointer), child(pointer, "signal"));
  if (value.contains("form")) {
    f.form = signal_form_from_string(read_string(value["form"], child(pointer, "form")), child(pointer, "form"));
  }
  if (value.contains("period")) f.period = read_number(value["period"], child(pointer, "period"));
  if (value.contains("phase_deg")) {
    const json& phase = value["phase_deg"];
    if (phase.is_string()) {
      if (phase.get<std::string>() != "random") {
        throw InvalidInput(child(pointer, "phase_deg"), excerpt(phase), "expected a number of degrees or \"random\"");
      }
      f.draw_phase = true;
    } else {
      f.phase_rad = read_number(phase, child(pointer, "phase_deg")) / kDegPerRad;
    }
  }
  if (value.contains("time_constant")) {
    f.time_constant = read_number(value["time_constant"], child(pointer, "time_constant"));
  }
  if (value.contains("threshold")) f.threshold = read_number(value["threshold"], child(pointer, "threshold"));
  if (value.contains("scale")) f.scale = read_number(value["scale"], child(pointer, "scale"));
  if (value.contains("centre")) f.centre = read_number(value["centre"], child(pointer, "centre"));
  return f;
}

ConcealedEffect effect_from_json(const json& value, const std::string& pointer) {
  require_object(value, pointer);
  reject_unknown_fields(value, {"effect", "library", "site", "target", "legs", "size", "size_unit", "signal_family",
                                "constants", "factors"},
                        pointer);
  ConcealedEffect e;
  e.effect = read_string(require_field(value, "effect", pointer), child(pointer, "effect"));
  if (value.contains("library")) {
    if (!value["library"].is_boolean()) {
      throw InvalidInput(child(pointer, "library"), excerpt(value["library"]), "expected true or false");
    }
    e.library = value["library"].get<bool>();
  }
  e.site = synthesis_site_from_string(read_string(require_field(value, "site", pointer), child(pointer, "site")),
                                   child(pointer, "site"));
  if (value.contains("target")) e.target = read_string(value["target"], child(pointer, "target"));
  if (value.contains("legs")) {
    const json& legs = require_array(value["legs"], child(pointer, "legs"));
    for (size_t k = 0; k < legs.size(); ++k) {
      const long long leg = read_integer(legs[k], child(child(pointer, "legs"), k));
      if (leg < 1 || leg > kLegCount) {
        throw InvalidInput(child(child(pointer, "legs"), k), std::to_string(leg), "legs are numbered 1 to 6");
      }
      e.legs.push_back(static_cast<int>(leg) - 1);
    }
  }
  e.size = read_number(require_field(value, "size", pointer), child(pointer, "size"));
  if (value.contains("size_unit")) e.size_unit = read_string(value["size_unit"], child(pointer, "size_unit"));
  if (value.contains("signal_family")) {
    e.signal_family = read_string(value["signal_family"], child(pointer, "signal_family"));
  }
  if (value.contains("constants")) {
    const json& constants = require_object(value["constants"], child(pointer, "constants"));
    for (auto it = constants.begin(); it != constants.end(); ++it) {
      e.constants.emplace_back(it.key(), read_number(it.value(), child(child(pointer, "constants"), it.key())));
    }
  }
  if (value.contains("factors")) {
    const json& factors = require_array(value["factors"], child(pointer, "factors"));
    for (size_t k = 0; k < factors.size(); ++k) {
      e.factors.push_back(factor_from_json(factors[k], child(child(pointer, "factors"), k)));
    }
  }
  validate_concealed_effect(e, pointer);
  return e;
}

json factor_to_json(const SignalFactor& f, const JointVector* phases_rad, bool per_leg) {
  json out = {{"signal", f.signal}, {"form", to_string(f.form)}};
  if (f.form == SignalForm::sine || f.form == SignalForm::cosine) {
    out["period"] = f.period;
    if (phases_rad && f.draw_phase && per_leg) {
      json phases = json::array();
      for (int i = 0; i < kLegCount; ++i) phases.push_back((*phases_rad)[i] * kDegPerRad);
      out["phase_deg"] = phases;
    } else {
      out["phase_deg"] = (phases_rad ? (*phases_rad)[0] : f.phase_rad) * kDegPerRad;
    }
  }
  if (f.form == SignalForm::saturating || f.form == SignalForm::decay || f.form == SignalForm::lag) {
    out["time_constant"] = f.time_constant;
  }
  if (f.form == SignalForm::step) out["threshold"] = f.threshold;
  if (f.form == SignalForm::tanh || f.form == SignalForm::gaussian) out["scale"] = f.scale;
  if (f.centre != 0.0) out["centre"] = f.centre;
  return out;
}

json concealed_to_json(const ConcealedEffect& e, const std::vector<JointVector>* phases) {
  json constants = json::object();
  for (const auto& [name, v] : e.constants) constants[name] = v;
  json factors = json::array();
  const bool per_leg = e.site == SynthesisSite::leg || e.site == SynthesisSite::geometry;
  for (size_t k = 0; k < e.factors.size(); ++k) {
    factors.push_back(factor_to_json(e.factors[k], phases && k < phases->size() ? &(*phases)[k] : nullptr, per_leg));
  }
  const std::string family = signal_family_of(e);
  return {{"effect", e.effect},   {"library", e.library},       {"site", to_string(e.site)},
          {"target", e.target},   {"legs", legs_json(e.legs)},  {"size", e.size},
          {"size_unit", e.size_unit}, {"constants", constants}, {"signal_family", family},
          {"factors", factors}};
}

}  // namespace

std::vector<ConcealedEffect> concealed_effects_from_json(const json& value, const std::string& pointer) {
  std::string p = pointer;
  const json* list = &value;
  if (value.is_object()) {
    reject_unknown_fields(value, {"concealed"}, pointer);
    list = &require_field(value, "concealed", pointer);
    p = child(pointer, "concealed");
  }
  require_array(*list, p);
  std::vector<ConcealedEffect> out;
  for (size_t k = 0; k < list->size(); ++k) out.push_back(effect_from_json((*list)[k], child(p, k)));
  return out;
}

json concealed_effect_to_json(const ConcealedEffect& effect) { return concealed_to_json(effect, nullptr); }

json synthesis_truth_document(const SynthesisTruth& truth) {
  const SynthesisOptions& o = truth.options;
  json out = synthesis_truth_to_json(truth);
  out["noise_mm"] = o.position_noise_mm;
  out["noise_deg"] = o.rotation_noise_rad * kDegPerRad;
  json& effects = out["effects"];
  for (size_t k = 0; k < truth.effects.size() && k < effects.size(); ++k) {
    const HiddenEffect& h = truth.effects[k];
    json& e = effects[k];
    e["library"] = true;
    e["site"] = "leg";
    json constants = json::object();
    std::string family = "joint";
    if (h.effect == "backlash") family = "direction";
    if (h.effect == "lead_periodic") {
      family = "screw_phase";
      constants["period_mm"] = o.screw_lead_mm;
    }
    if (h.effect == "thermal_growth") family = o.record_temperature ? "temperature" : "time";
    if (h.effect == "compliance") family = "load";
    e["constants"] = constants;
    e["signal_family"] = family;
  }
  for (size_t k = 0; k < truth.concealed.size(); ++k) {
    effects.push_back(concealed_to_json(truth.concealed[k],
                                        k < truth.concealed_phase_rad.size() ? &truth.concealed_phase_rad[k] : nullptr));
  }
  return out;
}

}  // namespace hexaglide::io
