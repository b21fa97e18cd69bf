#include "hexaglide/io/diagnosis_json.hpp"

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "hexaglide/invalid_input.hpp"
#include "hexaglide/io/recording_csv.hpp"
#include "hexaglide/study/paper_reference.hpp"

using namespace hexaglide;
using nlohmann::json;

namespace {

struct Diagnosed {
  SynthesizedRecording machine;
  Diagnosis diagnosis;
};

const Diagnosed& diagnosed() {
  static const Diagnosed d = [] {
    SynthesisOptions o;
    o.stops = 400;
    o.seed = 17;
    o.geometric_errors = paper_tolerances(StudySource::combined);
    o.effects = {{"lead_periodic", {0, 3}, 0.008}};
    Diagnosed r;
    r.machine = synthesize_recording(paper_prototype(), o);
    r.diagnosis = diagnose(r.machine.recording, paper_prototype());
    return r;
  }();
  return d;
}

std::string pointer_of(const json& model) {
  try {
    io::calibrated_model_from_json(model, paper_prototype());
  } catch (const InvalidInput& e) {
    return e.pointer();
  }
  return "(no error)";
}

}  // namespace

TEST(DiagnosisJson, HasTheFieldsTheIssueNames) {
  const json j = io::diagnosis_to_json(diagnosed().diagnosis, paper_prototype());
  ASSERT_TRUE(j["baseline"]["rms_mm"].is_number());
  EXPECT_GT(j["baseline"]["rms_mm"].get<double>(), 0.05);
  ASSERT_EQ(j["findings"].size(), 1u);
  const json& f = j["findings"][0];
  EXPECT_EQ(f["effect"], "lead_periodic");
  EXPECT_EQ(f["legs"], json::array({1, 4}));  // 1-based
  ASSERT_TRUE(f["parameters"].is_object());
  EXPECT_EQ(f["parameters"]["amplitude_mm"].size(), 2u);
  EXPECT_NEAR(f["parameters"]["amplitude_mm"][0].get<double>(), 0.008, 0.0016);
  EXPECT_EQ(f["uncertainty"]["phase_deg"].size(), 2u);
  EXPECT_GT(f["uncertainty"]["amplitude_mm"][1].get<double>(), 0.0);
  EXPECT_EQ(f["size_parameter"], "amplitude_mm");
  EXPECT_TRUE(f["evidence"].is_string());
  EXPECT_NE(f["evidence"].get<std::string>().find("leg 1"), std::string::npos);
  EXPECT_TRUE(f["physics"].is_string());
  EXPECT_EQ(f["signal"], "q_mod_lead_mm");
  EXPECT_GT(f["heldout_rms_mm"]["without"].get<double>(), f["heldout_rms_mm"]["with"].get<double>());
  ASSERT_EQ(f["series"].size(), 2u);
  EXPECT_EQ(f["series"][0]["residual_before_mm"].size(), 400u);
  for (const char* k : {"nominal", "geometry", "final"}) ASSERT_TRUE(j["heldout_rms_mm"][k].is_number()) << k;
  EXPECT_LT(j["heldout_rms_mm"]["final"].get<double>(), j["heldout_rms_mm"]["geometry"].get<double>());
  EXPECT_EQ(j["identifiability"]["identifiable_count"], 54);
  EXPECT_EQ(j["identifiability"]["unidentifiable"].size(), 6u);
  EXPECT_EQ(j["identifiability"]["unidentifiable"][2]["combination"], "leg 3: base_anchor_z_mm - joint_zero_offset_mm");
  EXPECT_EQ(j["identifiability"]["singular_values"].size(), 60u);
  EXPECT_EQ(j["calibration"]["parameters"].size(), 60u);
  EXPECT_EQ(j["calibration"]["parameters"][0]["parameter"], "bar_length_mm");
  EXPECT_EQ(j["calibration"]["parameters"][0]["leg"], 1);
  EXPECT_GE(j["selection"].size(), 2u);
  EXPECT_EQ(j["selection"][0]["accepted"], true);
  EXPECT_EQ(j["final"]["legs"].size(), 6u);
  EXPECT_EQ(j["baseline"]["per_stop"]["position_residual_mm"].size(), 400u);
  EXPECT_EQ(j["baseline"]["map"]["cells"].size(), 36u);
  EXPECT_EQ(j["calibrated_model"]["effects"].size(), 2u);
  EXPECT_NO_THROW(j.dump());
}

TEST(DiagnosisJson, PerStopArraysAreOptional) {
  io::DiagnosisJsonOptions o;
  o.include_per_stop = false;
  const json j = io::diagnosis_to_json(diagnosed().diagnosis, paper_prototype(), o);
  EXPECT_FALSE(j["baseline"].contains("per_stop"));
  EXPECT_FALSE(j["findings"][0].contains("series"));
  // What remains does not grow with the stops: far smaller than the full report of 400 stops.
  EXPECT_LT(3 * j.dump().size(), io::diagnosis_to_json(diagnosed().diagnosis, paper_prototype()).dump().size());
}

TEST(DiagnosisJson, CalibratedModelRoundTrips) {
  const Diagnosis& d = diagnosed().diagnosis;
  const json j = io::calibrated_model_to_json(d, paper_prototype());
  EXPECT_EQ(j["effects"][0]["coefficient_names"], json::array({"sine_mm", "cosine_mm"}));
  EXPECT_EQ(j["joint_zero_offset_mm"].size(), 6u);
  const CalibratedModel back = io::calibrated_model_from_json(json::parse(j.dump()), paper_prototype());
  EXPECT_LT((back.geometry_delta - d.model.geometry_delta).cwiseAbs().maxCoeff(), 1e-12);
  ASSERT_EQ(back.terms.size(), d.model.terms.size());
  for (size_t t = 0; t < back.terms.size(); ++t) {
    EXPECT_EQ(back.terms[t].effect, d.model.terms[t].effect);
    EXPECT_EQ(back.terms[t].leg, d.model.terms[t].leg);
  }
  EXPECT_EQ(back.coefficients, d.model.coefficients);
  json bad = j;
  bad["effects"][0]["effect"] = "friction";
  EXPECT_EQ(pointer_of(bad), "/effects/0/effect");
  bad = j;
  bad["effects"][1]["leg"] = 7;
  EXPECT_EQ(pointer_of(bad), "/effects/1/leg");
  bad = j;
  bad["effects"][0]["coefficients"] = json::array({1.0});
  EXPECT_EQ(pointer_of(bad), "/effects/0/coefficients");
  bad = j;
  bad["extra"] = 1;
  EXPECT_EQ(pointer_of(bad), "/extra");
}

TEST(DiagnosisJson, TruthFileSaysWhatWasHidden) {
  const json t = io::synthesis_truth_to_json(diagnosed().machine.truth);
  EXPECT_EQ(t["seed"], 17);
  EXPECT_EQ(t["stops"], 400);
  EXPECT_EQ(t["pattern"], "random_stops");
  ASSERT_EQ(t["effects"].size(), 1u);
  EXPECT_EQ(t["effects"][0]["effect"], "lead_periodic");
  EXPECT_EQ(t["effects"][0]["legs"], json::array({1, 4}));
  EXPECT_EQ(t["effects"][0]["size"], 0.008);
  EXPECT_EQ(t["effects"][0]["size_unit"], "amplitude_mm");
  EXPECT_EQ(t["effects"][0]["phase_deg"].size(), 2u);
  EXPECT_EQ(t["geometric_errors"]["bar_length_mm"].size(), 6u);
  EXPECT_EQ(t["geometric_errors"]["axis_tilt_rad"][0].size(), 2u);
  EXPECT_EQ(t["geometric_errors"]["tolerances"]["bar_length_mm"], 0.2);
  EXPECT_EQ(t["noise"]["position_mm"], 0.005);
  EXPECT_EQ(t["geometry"]["legs"].size(), 6u);
}

TEST(DiagnosisJson, VerdictNoiseFloorAndFindingKinds) {
  const json j = io::diagnosis_to_json(diagnosed().diagnosis, paper_prototype(), {false});
  ASSERT_TRUE(j.contains("verdict"));
  const std::string state = j["verdict"]["state"];
  EXPECT_TRUE(state == "explained" || state == "unexplained");
  const std::string text = j["verdict"]["text"];
  EXPECT_EQ(text.find("explains the recording") != std::string::npos, state == "explained");
  EXPECT_GT(j["noise_floor"]["position_mm"].get<double>(), 0.0);
  EXPECT_TRUE(j["noise_floor"]["estimates"].contains("difference"));
  EXPECT_EQ(j["noise_floor"]["difference_may_be_inflated"].get<bool>(),
            diagnosed().diagnosis.noise_floor.difference_may_be_inflated);
  EXPECT_EQ(j["final_heldout_rms_mm"], j["heldout_rms_mm"]["final"]);
  ASSERT_FALSE(j["findings"].empty());
  for (const json& f : j["findings"]) {
    EXPECT_TRUE(f["kind"] == "library" || f["kind"] == "discovered");
    EXPECT_TRUE(f.contains("site") && f.contains("formula") && f.contains("size") && f.contains("runner_up"));
  }
  EXPECT_TRUE(j["final"]["structure"].contains("structure_found"));
}

TEST(DiagnosisJson, SaysWhenTheDifferenceFloorMayBeInflated) {
  for (bool inflated : {false, true}) {
    Diagnosis d = diagnosed().diagnosis;
    d.noise_floor.method = "difference";
    d.noise_floor.difference_may_be_inflated = inflated;
    const json j = io::diagnosis_to_json(d, paper_prototype(), {false});
    EXPECT_EQ(j["noise_floor"]["difference_may_be_inflated"].get<bool>(), inflated);
  }
}

TEST(DiagnosisJson, RequestIsReadAndCheckedByTheOneRule) {
  const std::string csv = io::recording_to_csv(diagnosed().machine.recording);
  const json ok = {{"preset", "paper-prototype"}, {"recording_csv", csv}, {"measurement_noise_mm", 0.005},
                   {"heldout_fraction", 0.25}, {"screw_lead_mm", 5}};
  const io::DiagnosisRequest r = io::diagnosis_request_from_json(ok);
  EXPECT_EQ(r.options.measurement_noise_mm, 0.005);
  EXPECT_EQ(r.options.heldout_fraction, 0.25);
  EXPECT_EQ(r.options.screw_lead_mm, 5.0);
  EXPECT_EQ(r.recording.stops.size(), diagnosed().machine.recording.stops.size());
  auto pointer = [&](const std::string& field, const json& value) {
    json body = ok;
    body[field] = value;
    try {
      io::diagnosis_request_from_json(body);
    } catch (const InvalidInput& e) {
      return e.pointer();
    }
    return std::string("(no error)");
  };
  EXPECT_EQ(pointer("heldout_fraction", 0.6), "/heldout_fraction");
  EXPECT_EQ(pointer("heldout_fraction", 0.05), "/heldout_fraction");
  EXPECT_EQ(pointer("measurement_noise_mm", -0.001), "/measurement_noise_mm");
  EXPECT_EQ(pointer("screw_lead_mm", 0), "/screw_lead_mm");
  EXPECT_EQ(pointer("unknown_field", 1), "/unknown_field");
  EXPECT_EQ(pointer("recording_csv", "q1_mm\n1\n"), "/recording_csv");
  // The CLI and the core use the same rule.
  DiagnosisOptions o;
  o.heldout_fraction = 0.6;
  EXPECT_THROW(validate_diagnosis_options(o), InvalidInput);
  o.heldout_fraction = kMaxHeldoutFraction;
  EXPECT_NO_THROW(validate_diagnosis_options(o));
}
