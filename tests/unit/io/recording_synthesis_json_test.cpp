#include "hexaglide/io/recording_synthesis_json.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <nlohmann/json.hpp>

#include "hexaglide/invalid_input.hpp"
#include "hexaglide/io/json_reader.hpp"
#include "hexaglide/study/paper_reference.hpp"

using namespace hexaglide;
using nlohmann::json;

namespace {

const char* kSpec = R"({"concealed": [
  {"effect": "lead_periodic", "library": true, "site": "leg", "legs": [2, 5], "size": 0.008,
   "size_unit": "amplitude_mm", "constants": {"period_mm": 5},
   "factors": [{"signal": "q_mm", "form": "sine", "period": 5, "phase_deg": "random"}]},
  {"effect": "instrument_drift_x", "site": "measurement", "target": "frame_x_mm", "size": 0.025,
   "size_unit": "mm_per_h", "factors": [{"signal": "t_h"}]}]})";

std::string pointer_of(const std::string& text) {
  try {
    io::concealed_effects_from_json(json::parse(text));
  } catch (const InvalidInput& e) {
    return e.pointer();
  }
  return "(no error)";
}

}  // namespace

TEST(RecordingSynthesisJson, ReadsAnEffectSpec) {
  const std::vector<ConcealedEffect> e = io::concealed_effects_from_json(json::parse(kSpec));
  ASSERT_EQ(e.size(), 2u);
  EXPECT_EQ(e[0].effect, "lead_periodic");
  EXPECT_TRUE(e[0].library);
  EXPECT_EQ(e[0].site, SynthesisSite::leg);
  EXPECT_EQ(e[0].legs, (std::vector<int>{1, 4}));
  ASSERT_EQ(e[0].factors.size(), 1u);
  EXPECT_EQ(e[0].factors[0].form, SignalForm::sine);
  EXPECT_TRUE(e[0].factors[0].draw_phase);
  EXPECT_EQ(e[0].factors[0].period, 5.0);
  EXPECT_EQ(e[0].constants.at(0).first, "period_mm");
  EXPECT_EQ(e[1].site, SynthesisSite::measurement);
  EXPECT_EQ(e[1].target, "frame_x_mm");
  EXPECT_FALSE(e[1].library);
  // A bare array is the same spec.
  EXPECT_EQ(io::concealed_effects_from_json(json::parse(kSpec)["concealed"]).size(), 2u);
}

TEST(RecordingSynthesisJson, ReadsAndWritesTheCentreOfAForm) {
  const std::vector<ConcealedEffect> e = io::concealed_effects_from_json(json::parse(R"([{"effect": "x",
      "site": "leg", "legs": [1], "size": 1, "factors": [{"signal": "q_mm", "form": "gaussian", "scale": 12,
      "centre": -4}]}])"));
  ASSERT_EQ(e.size(), 1u);
  EXPECT_EQ(e[0].factors[0].form, SignalForm::gaussian);
  EXPECT_EQ(e[0].factors[0].scale, 12.0);
  EXPECT_EQ(e[0].factors[0].centre, -4.0);
  const json out = io::concealed_effect_to_json(e[0]);
  EXPECT_EQ(out["factors"][0]["centre"], -4.0);
  EXPECT_EQ(out["factors"][0]["scale"], 12.0);
  EXPECT_EQ(pointer_of(R"([{"effect": "x", "site": "leg", "legs": [1], "size": 1,
            "factors": [{"signal": "q_mm", "centre": "middle"}]}])"), "/0/factors/0/centre");
}

TEST(RecordingSynthesisJson, BadSpecsNameTheField) {
  EXPECT_EQ(pointer_of(R"({"concealed": [{"effect": "x", "site": "hip", "size": 1}]})"), "/concealed/0/site");
  EXPECT_EQ(pointer_of(R"({"concealed": [{"effect": "x", "site": "leg", "legs": [7], "size": 1}]})"),
            "/concealed/0/legs/0");
  EXPECT_EQ(pointer_of(R"({"concealed": [{"effect": "x", "site": "leg", "legs": [1]}]})"), "/concealed/0/size");
  EXPECT_EQ(pointer_of(R"({"concealed": [{"effect": "x", "site": "leg", "legs": [1], "size": 1, "sise": 2}]})"),
            "/concealed/0/sise");
  EXPECT_EQ(pointer_of(R"({"concealed": [{"effect": "x", "site": "leg", "legs": [1], "size": 1,
            "factors": [{"signal": "q_mm", "form": "sine", "period": 5, "phase_deg": "any"}]}]})"),
            "/concealed/0/factors/0/phase_deg");
  EXPECT_EQ(pointer_of(R"({"concealed": [{"effect": "x", "site": "leg", "legs": [1], "size": 1,
            "factors": [{"signal": "speed"}]}]})"),
            "/concealed/0/factors/0/signal");
  EXPECT_EQ(pointer_of(R"({"effects": []})"), "/effects");
}

TEST(RecordingSynthesisJson, TruthDocumentHasTheContractFieldsForEveryEffect) {
  SynthesisOptions o;
  o.stops = 30;
  o.seed = 4;
  o.effects = {{"backlash", {2}, 0.02}};
  o.concealed = io::concealed_effects_from_json(json::parse(kSpec));
  const SynthesizedRecording s = synthesize_recording(paper_prototype(), o);
  const json t = io::synthesis_truth_document(s.truth);
  EXPECT_EQ(t["noise_mm"], 0.005);
  EXPECT_NEAR(t["noise_deg"].get<double>(), 5e-5 * 180.0 / 3.14159265358979323846, 1e-12);
  ASSERT_EQ(t["effects"].size(), 3u);
  for (const json& e : t["effects"]) {
    for (const char* key : {"effect", "library", "site", "legs", "size", "size_unit", "constants", "signal_family"}) {
      EXPECT_TRUE(e.contains(key)) << e["effect"] << " lacks " << key;
    }
  }
  EXPECT_EQ(t["effects"][0]["effect"], "backlash");
  EXPECT_EQ(t["effects"][0]["library"], true);
  EXPECT_EQ(t["effects"][0]["legs"], json::array({3}));
  EXPECT_EQ(t["effects"][0]["signal_family"], "direction");
  const json& lead = t["effects"][1];
  EXPECT_EQ(lead["signal_family"], "screw_phase");
  EXPECT_EQ(lead["site"], "leg");
  EXPECT_EQ(lead["legs"], json::array({2, 5}));
  EXPECT_EQ(lead["constants"]["period_mm"], 5.0);
  ASSERT_EQ(lead["factors"][0]["phase_deg"].size(), 6u);  // the drawn phase of each leg
  EXPECT_NEAR(lead["factors"][0]["phase_deg"][1].get<double>(),
              s.truth.concealed_phase_rad[0][0][1] * 180.0 / 3.14159265358979323846, 1e-9);
  const json& drift = t["effects"][2];
  EXPECT_EQ(drift["site"], "measurement");
  EXPECT_EQ(drift["legs"], json::array());
  EXPECT_EQ(drift["signal_family"], "time");  // from its signal t_h
  EXPECT_EQ(drift["library"], false);
}
