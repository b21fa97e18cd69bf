#include "hexaglide/io/diagnosis_json.hpp"

#include <cmath>
#include <nlohmann/json.hpp>

#include "hexaglide/invalid_input.hpp"
#include "hexaglide/io/geometry_json.hpp"
#include "hexaglide/io/json_reader.hpp"
#include "hexaglide/io/recording_csv.hpp"
#include "hexaglide/units.hpp"

namespace hexaglide::io {
namespace {


// A finite number, or null (JSON has no NaN or infinity).
json number(double v) { return std::isfinite(v) ? json(v) : json(nullptr); }

json components(const Vector6& v) {
  json out = json::object();
  for (int c = 0; c < 6; ++c) out[kPoseComponentNames[c]] = number(c < 3 ? v[c] : v[c] * kDegPerRad);
  return out;
}

json analysis_to_json(const ResidualAnalysis& a, const DiagnosisJsonOptions& options) {
  json legs = json::array();
  for (int i = 0; i < kLegCount; ++i) {
    legs.push_back({{"leg", i + 1}, {"rms_mm", number(a.leg_rms_mm[i])}, {"max_abs_mm", number(a.leg_max_abs_mm[i])}});
  }
  json correlations = json::array();
  for (const SignalCorrelation& c : a.correlations) {
    correlations.push_back({{"leg", c.leg + 1}, {"signal", c.signal}, {"r", number(c.correlation)}});
  }
  json cells = json::array();
  for (const WorkspaceMapCell& c : a.map.cells) {
    cells.push_back({{"x_mm", c.x_mm}, {"y_mm", c.y_mm}, {"stops", c.stops}, {"rms_mm", number(c.position_rms_mm)}});
  }
  json out = {{"rms_mm", number(a.statistics.position_rms_mm)},
              {"max_mm", number(a.statistics.position_max_mm)},
              {"stops", a.statistics.stops},
              {"components", {{"rms", components(a.statistics.rms)}, {"max_abs", components(a.statistics.max_abs)}}},
              {"legs", legs},
              {"correlations", correlations},
              {"map",
               {{"nx", a.map.nx},
                {"ny", a.map.ny},
                {"x_range_mm", {a.map.x_min_mm, a.map.x_max_mm}},
                {"y_range_mm", {a.map.y_min_mm, a.map.y_max_mm}},
                {"cells", cells}}}};
  if (options.include_per_stop) {
    json joint = json::array();
    for (size_t j = 0; j < a.joint_residual_mm.size(); ++j) {
      if (!a.joint_residual_valid[j]) {
        joint.push_back(nullptr);
        continue;
      }
      json q = json::array();
      for (int i = 0; i < kLegCount; ++i) q.push_back(number(a.joint_residual_mm[j][i]));
      joint.push_back(q);
    }
    json pose = json::array();
    for (size_t j = 0; j < a.pose_residual.size(); ++j) {
      if (!a.prediction_ok[j]) {
        pose.push_back(nullptr);
        continue;
      }
      pose.push_back({number(a.pose_residual[j][0]), number(a.pose_residual[j][1]), number(a.pose_residual[j][2])});
    }
    out["per_stop"] = {{"position_residual_mm", pose}, {"joint_residual_mm", joint}};
  }
  return out;
}

json legs_json(const std::vector<int>& legs) {
  json out = json::array();
  for (int leg : legs) out.push_back(leg + 1);
  return out;
}

json parameter_entry(int index, double value, double uncertainty) {
  return {{"leg", geometric_parameter_leg(index) + 1},
          {"parameter", geometric_parameter_name(index)},
          {"value", number(value)},
          {"uncertainty", number(uncertainty)}};
}

json structure_test_json(const StructureTest& t) {
  json out = {{"series", t.series}, {"signal", t.signal}, {"family", t.family}, {"score", number(t.score)},
              {"effect_size", number(t.effect_size)}};
  out["leg"] = t.leg >= 0 ? json(t.leg + 1) : json(nullptr);
  if (t.period_mm > 0.0) out["period_mm"] = number(t.period_mm);
  if (t.period_s > 0.0) out["period_s"] = number(t.period_s);
  if (t.scanned > 1) out["scanned"] = t.scanned;
  return out;
}

// The significant tests (at most `limit`), else the strongest three.
json structure_json(const ResidualStructure& s, size_t limit = 12) {
  json tests = json::array();
  const std::vector<StructureTest> significant = s.significant();
  const std::vector<StructureTest>& pool = significant.empty() ? s.tests : significant;
  for (size_t k = 0; k < pool.size() && k < (significant.empty() ? 3 : limit); ++k) tests.push_back(structure_test_json(pool[k]));
  return {{"structure_found", s.structure_found()},
          {"test_count", s.test_count},
          {"threshold_score", number(s.threshold_score)},
          {"tests", tests}};
}

json series_values(const std::vector<double>& v, const std::vector<bool>& valid) {
  json out = json::array();
  for (size_t k = 0; k < v.size(); ++k) out.push_back(valid[k] ? number(v[k]) : json(nullptr));
  return out;
}

}  // namespace

json calibrated_model_to_json(const Diagnosis& d, const Geometry& nominal) {
  (void)nominal;
  json offsets = json::array();
  for (int i = 0; i < kLegCount; ++i) offsets.push_back(d.model.geometry_delta[param::joint_offset + i]);
  json effects = json::array();
  for (size_t t = 0; t < d.model.terms.size(); ++t) {
    const EffectTerm& term = d.model.terms[t];
    const int first = d.model.first_coefficient(t);
    json values = json::array(), names = json::array();
    for (int q = 0; q < term.effect->parameters_per_leg(); ++q) {
      values.push_back(d.model.coefficients[first + q]);
      names.push_back(first + q < static_cast<int>(d.coefficient_names.size()) ? d.coefficient_names[first + q] : "");
    }
    json entry = {{"effect", term.effect->name()},
                  {"leg", term.leg >= 0 ? json(term.leg + 1) : json(nullptr)},
                  {"coefficients", values},
                  {"coefficient_names", names}};
    if (!term.effect->library()) {
      entry["kind"] = "discovered";
      entry["site"] = to_string(term.effect->site());
      entry["formula"] = term.effect->formula(EffectSignals{});
    }
    if (!term.effect->constant_name().empty() && term.effect->constant() > 0.0) {
      entry["constant"] = {{"name", term.effect->constant_name()}, {"value", term.effect->constant()}};
    }
    effects.push_back(entry);
  }
  return {{"geometry", geometry_to_json(d.calibrated_geometry)},
          {"joint_zero_offset_mm", offsets},
          {"screw_lead_mm", d.screw_lead_mm},
          {"effects", effects},
          {"predicted_accuracy_mm", number(d.predicted_accuracy_mm)},
          {"commanding",
           "q = IK(geometry, pose) - joint_zero_offset_mm - sum of the effects' joint corrections "
           "(coefficients in the order of each effect's basis)"}};
}

CalibratedModel calibrated_model_from_json(const json& value, const Geometry& nominal, const std::string& pointer) {
  require_object(value, pointer);
  reject_unknown_fields(value, {"geometry", "joint_zero_offset_mm", "screw_lead_mm", "effects", "predicted_accuracy_mm",
                                "commanding"},
                        pointer);
  const Geometry geometry = geometry_from_json(require_field(value, "geometry", pointer), child(pointer, "geometry"));
  const std::string offsets_pointer = child(pointer, "joint_zero_offset_mm");
  const json& offsets = require_array(require_field(value, "joint_zero_offset_mm", pointer), offsets_pointer, kLegCount);
  JointVector offset_mm;
  for (int i = 0; i < kLegCount; ++i) offset_mm[i] = read_number(offsets[i], child(offsets_pointer, i));
  CalibratedModel model;
  model.geometry_delta = geometry_delta_between(nominal, geometry, offset_mm);
  std::vector<double> coefficients;
  if (value.contains("effects")) {
    const std::string effects_pointer = child(pointer, "effects");
    const json& effects = require_array(value["effects"], effects_pointer);
    for (size_t e = 0; e < effects.size(); ++e) {
      const std::string ep = child(effects_pointer, e);
      require_object(effects[e], ep);
      reject_unknown_fields(effects[e], {"effect", "leg", "coefficients", "coefficient_names", "kind", "site", "formula",
                                         "constant"},
                            ep);
      // A discovered term is a correction of this recording's signals, not a joint command: it is
      // reported with the model but not read back.
      if (effects[e].contains("kind") && effects[e]["kind"] == "discovered") continue;
      const std::string name = read_string(require_field(effects[e], "effect", ep), child(ep, "effect"));
      const PhysicsEffect* effect = find_physics_effect(name);
      if (!effect) throw InvalidInput(child(ep, "effect"), name, "unknown effect");
      if (effects[e].contains("constant")) {
        const std::string cp = child(ep, "constant");
        require_object(effects[e]["constant"], cp);
        const double v = read_number(require_field(effects[e]["constant"], "value", cp), child(cp, "value"));
        if (!(v > 0.0)) throw InvalidInput(child(cp, "value"), std::to_string(v), "must be positive");
        std::shared_ptr<const PhysicsEffect> made = library_effect_with_constant(name, v);
        if (!made) throw InvalidInput(cp, name, "this effect has no constant");
        model.owned.push_back(made);
        effect = made.get();
      }
      const long long leg = read_integer(require_field(effects[e], "leg", ep), child(ep, "leg"));
      if (leg < 1 || leg > kLegCount) throw InvalidInput(child(ep, "leg"), std::to_string(leg), "legs are 1 to 6");
      const int k = effect->parameters_per_leg();
      const json& c = require_array(require_field(effects[e], "coefficients", ep), child(ep, "coefficients"), k);
      for (int q = 0; q < k; ++q) coefficients.push_back(read_number(c[q], child(child(ep, "coefficients"), q)));
      model.terms.push_back({effect, static_cast<int>(leg - 1)});
    }
  }
  model.coefficients = Eigen::Map<const Eigen::VectorXd>(coefficients.data(), coefficients.size());
  return model;
}

json diagnosis_to_json(const Diagnosis& d, const Geometry& nominal, const DiagnosisJsonOptions& options) {
  json out = {{"library_version", HEXAGLIDE_VERSION},
              {"stops", d.stops},
              {"training_stops", d.training_stops},
              {"heldout_stops", d.heldout_stops},
              {"rotation_measured", d.rotation_measured},
              {"rotation_weight_mm_per_rad", number(d.rotation_weight_mm_per_rad)},
              {"screw_lead_mm", d.screw_lead_mm},
              {"cancelled", d.cancelled}};
  out["baseline"] = analysis_to_json(d.baseline, options);
  out["heldout_rms_mm"] = {{"nominal", number(d.heldout_rms_mm.nominal)},
                           {"geometry", number(d.heldout_rms_mm.geometry)},
                           {"final", number(d.heldout_rms_mm.final_model)}};
  if (d.rotation_measured) {
    out["heldout_rms_deg"] = {{"nominal", number(d.heldout_rms_deg.nominal)},
                              {"geometry", number(d.heldout_rms_deg.geometry)},
                              {"final", number(d.heldout_rms_deg.final_model)}};
  }
  if (d.cancelled) return out;
  out["geometry"] = analysis_to_json(d.geometry, options);
  out["final"] = analysis_to_json(d.final_model, options);
  out["baseline"]["structure"] = structure_json(d.baseline_structure);
  out["geometry"]["structure"] = structure_json(d.geometry_structure);
  out["final"]["structure"] = structure_json(d.final_structure);
  {
    const NoiseFloor& f = d.noise_floor;
    out["noise_floor"] = {{"position_mm", number(f.position_mm)},
                          {"method", f.method},
                          {"estimates",
                           {{"declared", number(f.declared_mm)},
                            {"repeated_stops", number(f.repeated_stops_mm)},
                            {"difference", number(f.difference_mm)},
                            {"difference_final", number(f.difference_final_mm)}}},
                          {"repeated_groups", f.repeated_groups},
                          {"repeated_dof", f.repeated_dof},
                          {"difference_stops", f.difference_stops},
                          {"difference_pairing", f.difference_pairing},
                          {"difference_standard_error_mm", number(f.difference_standard_error_mm)},
                          {"difference_bias_bound_mm", number(f.difference_bias_bound_mm)},
                          {"difference_may_be_inflated", f.difference_may_be_inflated},
                          {"text", f.text}};
    json pairings = json::array();
    for (const DifferenceCandidate& c : f.difference_candidates) {
      pairings.push_back({{"pairing", c.pairing}, {"mm", number(c.sigma)}, {"standard_error_mm", number(c.standard_error)},
                          {"pseudo_residuals", c.pseudo_residuals}, {"bias_bound_mm", number(c.bias_bound)}});
    }
    out["noise_floor"]["difference_pairings"] = pairings;
    if (d.rotation_measured) {
      out["noise_floor"]["rotation_deg"] = number(f.rotation_deg);
      out["noise_floor"]["rotation_method"] = f.rotation_method;
      out["noise_floor"]["rotation_estimates"] = {{"repeated_stops", number(f.rotation_repeated_stops_deg)},
                                                  {"difference", number(f.rotation_difference_deg)},
                                                  {"difference_final", number(f.rotation_difference_final_deg)}};
      out["noise_floor"]["rotation_difference_pairing"] = f.rotation_difference_pairing;
      out["noise_floor"]["rotation_difference_standard_error_deg"] = number(f.rotation_difference_standard_error_deg);
    }
    const DiagnosisVerdict& v = d.verdict;
    json signals = json::array();
    for (const StructureTest& t : v.signals) {
      json entry = structure_test_json(t);
      entry["r"] = number(t.effect_size);
      signals.push_back(entry);
    }
    out["verdict"] = {{"state", v.explained ? "explained" : "unexplained"},
                      {"text", v.text},
                      {"heldout_to_floor", number(v.heldout_to_floor)},
                      {"excess_rms_mm", number(v.excess_rms_mm)},
                      {"legs", legs_json(v.legs)},
                      {"signals", signals},
                      {"location", v.location}};
    out["final_heldout_rms_mm"] = number(d.heldout_rms_mm.final_model);
    if (d.rotation_measured) {
      out["final_heldout_rms_deg"] = number(d.heldout_rms_deg.final_model);
      out["verdict"]["rotation_heldout_to_floor"] = number(v.rotation_heldout_to_floor);
      out["verdict"]["excess_rms_deg"] = number(v.excess_rms_deg);
    }
  }

  const Identifiability& id = d.identifiability;
  json singular = json::array();
  for (Eigen::Index k = 0; k < id.singular_values.size(); ++k) singular.push_back(number(id.singular_values[k]));
  json unidentifiable = json::array();
  for (const ParameterCombination& c : id.unidentifiable) {
    json coefficients = json::array();
    for (const auto& [index, coefficient] : c.coefficients) {
      coefficients.push_back({{"leg", geometric_parameter_leg(index) + 1},
                              {"parameter", geometric_parameter_name(index)},
                              {"coefficient", coefficient}});
    }
    unidentifiable.push_back({{"combination", c.description}, {"coefficients", coefficients}});
  }
  out["identifiability"] = {{"parameter_count", id.parameter_count},
                            {"identifiable_count", id.identifiable_count},
                            {"condition_number", number(id.condition_number)},
                            {"observability_index", number(id.observability_index)},
                            {"singular_values", singular},
                            {"unidentifiable", unidentifiable},
                            {"note",
                             "singular values of the Jacobian of the measurements (rotations weighted by "
                             "rotation_weight_mm_per_rad) with each parameter scaled by its tolerance; "
                             "each unidentifiable combination moves no measurement and is not fitted"}};
  json parameters = json::array();
  for (int i = 0; i < param::count; ++i) parameters.push_back(parameter_entry(i, d.model.geometry_delta[i], d.geometry_std[i]));
  out["calibration"] = {{"parameters", parameters},
                        {"residual_sigma_mm", number(d.residual_sigma_mm)},
                        {"note",
                         "deviations from the nominal geometry (mm, rad), fitted on every stop with the kept "
                         "effects; uncertainties are 1 sigma within the identifiable directions"}};

  json findings = json::array();
  for (const EffectFinding& f : d.findings) {
    json values = json::object(), uncertainty = json::object();
    for (size_t l = 0; l < f.parameters.size(); ++l) {
      for (const NamedValue& v : f.parameters[l]) {
        values[v.name].push_back(number(v.value));
        uncertainty[v.name].push_back(number(v.uncertainty));
      }
    }
    json correlation = json::array();
    for (double r : f.evidence_correlation) correlation.push_back(number(r));
    json constants = json::object();
    for (const NamedValue& c : f.constants) constants[c.name] = {{"value", number(c.value)}, {"uncertainty", number(c.uncertainty)}};
    json finding = {{"effect", f.effect},
                    {"kind", f.library ? "library" : "discovered"},
                    {"site", to_string(f.site)},
                    {"formula", f.formula},
                    {"size", number(f.size)},
                    {"size_unit", f.size_unit},
                    {"constants", constants},
                    {"signal_family", f.signal_family},
                    {"runner_up", {{"explanation", f.runner_up}, {"evidence", f.runner_up_evidence}}},
                    {"site_distinguishable", f.site_distinguishable},
                    {"tied_site", f.site_distinguishable ? json(nullptr) : json(to_string(f.tied_site))},
                    {"plausible", f.implausibility.empty()},
                    {"implausibility", f.implausibility},
                    {"common_effect_note", f.common_effect_note},
                    {"legs", legs_json(f.legs)},
                    {"parameters", values},
                    {"uncertainty", uncertainty},
                    {"size_parameter", f.parameters.empty() ? "" : f.parameters.front().front().name},
                    {"evidence", f.evidence},
                    {"physics", f.physics},
                    {"signal", f.signal_name},
                    {"evidence_correlation", correlation},
                    {"heldout_rms_mm", {{"without", number(f.heldout_rms_without_mm)}, {"with", number(f.heldout_rms_with_mm)}}}};
    if (options.include_per_stop) {
      json series = json::array();
            for (const FindingSeries& s : f.series) {
        series.push_back({{"leg", s.leg >= 0 ? json(s.leg + 1) : json(nullptr)},
                          {"component", s.component >= 0 ? json(kPoseComponentNames[s.component]) : json(nullptr)},
                          {"signal", series_values(s.signal, std::vector<bool>(s.signal.size(), true))},
                          {"residual_before_mm", series_values(s.residual_before_mm, s.valid)},
                          {"residual_after_mm", series_values(s.residual_after_mm, s.valid)}});
      }
      finding["series"] = series;
    }
    findings.push_back(finding);
  }
  out["findings"] = findings;
  json selection = json::array();
  for (const SelectionStep& s : d.selection) {
    selection.push_back({{"effect", s.effect ? s.effect->name() : ""},
                         {"kind", s.effect && !s.effect->library() ? "discovered" : "library"},
                         {"site", s.effect ? to_string(s.effect->site()) : "leg"},
                         {"candidate", s.effect ? candidate_text(s.effect, s.legs) : ""},
                         {"runner_up", s.runner_up ? candidate_text(s.runner_up, s.runner_up_legs) : ""},
                         {"runner_up_bic_change", number(s.runner_up_bic_change)},
                         {"legs", legs_json(s.legs)},
                         {"screening_bic_change", number(s.screening_bic_change)},
                         {"bic_change", number(s.bic_change)},
                         {"heldout_rms_before_mm", number(s.heldout_rms_before_mm)},
                         {"heldout_rms_after_mm", number(s.heldout_rms_after_mm)},
                         {"heldout_z", number(s.heldout_z)},
                         {"accepted", s.accepted},
                         {"reason", s.reason}});
  }
  out["selection"] = selection;
  out["skipped_effects"] = d.skipped_effects;
  out["dictionary_size"] = d.dictionary_size;
  out["calibrated_model"] = calibrated_model_to_json(d, nominal);
  return out;
}

DiagnosisRequest diagnosis_request_from_json(const json& body) {
  require_object(body, "");
  reject_unknown_fields(body, {"preset", "geometry", "recording_csv", "heldout_fraction", "screw_lead_mm",
                               "measurement_noise_mm"},
                        "");
  DiagnosisRequest request;
  request.nominal = geometry_or_preset(body);
  const std::string csv = read_string(require_field(body, "recording_csv", ""), "/recording_csv");
  try {
    request.recording = recording_from_csv(csv);
    validate_recording(request.recording);  // the stop count and column lengths, at POST rather than in the job
  } catch (const InvalidInput& e) {
    throw InvalidInput("/recording_csv", e.value(), e.pointer() + ": " + e.reason());
  }
  DiagnosisOptions& options = request.options;
  if (body.contains("heldout_fraction")) options.heldout_fraction = read_number(body["heldout_fraction"], "/heldout_fraction");
  if (body.contains("screw_lead_mm")) options.screw_lead_mm = read_number(body["screw_lead_mm"], "/screw_lead_mm");
  if (body.contains("measurement_noise_mm")) {
    options.measurement_noise_mm = read_number(body["measurement_noise_mm"], "/measurement_noise_mm");
  }
  validate_diagnosis_options(options);
  return request;
}

json synthesis_truth_to_json(const SynthesisTruth& truth) {
  const SynthesisOptions& o = truth.options;
  const ParameterVector& t = truth.geometry_delta;
  json bars = json::array(), anchors = json::array(), tilts = json::array(), joints = json::array(),
       offsets = json::array();
  for (int i = 0; i < kLegCount; ++i) {
    bars.push_back(t[param::bar_length + i]);
    anchors.push_back({t[param::base_anchor + 3 * i], t[param::base_anchor + 3 * i + 1], t[param::base_anchor + 3 * i + 2]});
    tilts.push_back({t[param::axis_tilt + 2 * i], t[param::axis_tilt + 2 * i + 1]});
    joints.push_back({t[param::platform_joint + 3 * i], t[param::platform_joint + 3 * i + 1],
                      t[param::platform_joint + 3 * i + 2]});
    offsets.push_back(t[param::joint_offset + i]);
  }
  json effects = json::array();
  for (const HiddenEffect& h : truth.effects) {
    const char* unit = h.effect == "backlash"         ? "dead_band_mm"
                       : h.effect == "lead_scale"     ? "scale_error_mm_per_mm"
                       : h.effect == "lead_periodic"  ? "amplitude_mm"
                       : h.effect == "thermal_growth" ? (o.record_temperature ? "growth_mm_per_K" : "growth_mm_per_h")
                                                      : "compliance_mm_per_N";
    json e = {{"effect", h.effect}, {"legs", legs_json(h.legs)}, {"size", h.size}, {"size_unit", unit}};
    if (h.effect == "lead_periodic") {
      json phases = json::array();
      for (int leg : h.legs) phases.push_back(truth.periodic_phase_rad[leg] * kDegPerRad);
      e["phase_deg"] = phases;
    }
    effects.push_back(e);
  }
  const Tolerances& tol = o.geometric_errors;
  return {{"library_version", HEXAGLIDE_VERSION},
          {"seed", o.seed},
          {"stops", o.stops},
          {"pattern", to_string(o.pattern)},
          {"noise", {{"position_mm", o.position_noise_mm}, {"rotation_deg", o.rotation_noise_rad * kDegPerRad}}},
          {"screw_lead_mm", o.screw_lead_mm},
          {"recorded", {{"rotation", o.record_rotation}, {"temperature", o.record_temperature}, {"load", o.record_load}}},
          {"geometric_errors",
           {{"tolerances",
             {{"bar_length_mm", tol.bar_length_mm},
              {"axis_position_mm", tol.axis_position_mm},
              {"axis_orientation_arcmin", tol.axis_orientation_arcmin},
              {"platform_joint_mm", tol.platform_joint_mm},
              {"joint_zero_offset_mm", tol.joint_zero_offset_mm}}},
            {"bar_length_mm", bars},
            {"base_anchor_mm", anchors},
            {"axis_tilt_rad", tilts},
            {"platform_joint_mm", joints},
            {"joint_zero_offset_mm", offsets}}},
          {"geometry", geometry_to_json(truth.geometry)},
          {"effects", effects}};
}

}  // namespace hexaglide::io
