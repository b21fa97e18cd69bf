// The issue-12 scorer and case table (always run): the scorer applied to hand-made reports, and
// every DEV case synthesized, its truth complete and the CSV silent about what is hidden.
#include "acceptance/discovery_proof_scoring.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <set>

#include "hexaglide/io/recording_csv.hpp"
#include "hexaglide/io/recording_synthesis_json.hpp"
#include "hexaglide/study/paper_reference.hpp"

using namespace hexaglide;
using namespace hexaglide::discovery;

namespace {

json truth_with(json effects) { return {{"noise_mm", 0.005}, {"noise_deg", 0.0029}, {"effects", std::move(effects)}}; }

json library_truth() {
  return truth_with(json::array({{{"effect", "lead_periodic"}, {"library", true}, {"site", "leg"}, {"legs", {2}},
                                  {"size", 0.008}, {"size_unit", "amplitude_mm"}, {"signal_family", "screw_phase"}}}));
}

json ool_truth() {
  return truth_with(json::array({{{"effect", "friction_windup"}, {"library", false}, {"site", "leg"}, {"legs", {4}},
                                  {"size", -0.02}, {"size_unit", "mm"}, {"signal_family", "reversal_travel"}}}));
}

json report(double final_mm, const std::string& state, json findings = json::array(), json families = json::array()) {
  json signals = json::array();
  for (const json& f : families) signals.push_back({{"signal", "s"}, {"family", f}, {"r", 0.9}});
  return {{"final_heldout_rms_mm", final_mm},
          {"noise_floor", {{"position_mm", 0.0051}, {"method", "difference"}}},
          {"verdict", {{"state", state}, {"text", state == "explained" ? "the model explains the recording" : "unexplained residual"}, {"signals", signals}}},
          {"findings", std::move(findings)}};
}

json finding(const std::string& effect, const std::string& kind, json legs, double size) {
  return {{"effect", effect}, {"kind", kind}, {"legs", std::move(legs)}, {"size", size}, {"size_unit", "amplitude_mm"}};
}

}  // namespace

TEST(DiscoveryScoring, LibraryEffectNeedsItsNameLegsAndSizeWithin20Percent) {
  const json t = library_truth();
  EXPECT_TRUE(score_run("c", CaseKind::library_untold, 1, t,
                        report(0.0052, "explained", {finding("lead_periodic", "library", {2}, 0.0085)})).passed);
  EXPECT_FALSE(score_run("c", CaseKind::library_untold, 1, t,
                         report(0.0052, "explained", {finding("lead_periodic", "library", {2}, 0.0099)})).passed);
  EXPECT_FALSE(score_run("c", CaseKind::library_untold, 1, t,
                         report(0.0052, "explained", {finding("lead_periodic", "library", {2, 3}, 0.008)})).passed);
  EXPECT_FALSE(score_run("c", CaseKind::library_untold, 1, t,
                         report(0.0052, "explained", {finding("backlash", "library", {2}, 0.008)})).passed);
  EXPECT_FALSE(score_run("c", CaseKind::library_untold, 1, t, report(0.0052, "explained")).passed);
}

TEST(DiscoveryScoring, OutOfLibraryEffectIsDiscoveredOrFlaggedWithItsSignalAndNeverLibrary) {
  const json t = ool_truth();
  const json discovered = finding("windup_term", "discovered", {4}, 0.02);
  RunScore s = score_run("c", CaseKind::out_of_library, 1, t, report(0.0070, "explained", {discovered}));
  EXPECT_TRUE(s.passed);
  EXPECT_TRUE(s.discovered);
  s = score_run("c", CaseKind::out_of_library, 1, t,
                report(0.0070, "explained", {discovered, finding("backlash", "library", {4}, 0.01)}));
  EXPECT_FALSE(s.passed);
  EXPECT_TRUE(s.library_label_on_unknown);
  // A discovered term may not carry a library name either.
  EXPECT_FALSE(score_run("c", CaseKind::out_of_library, 1, t,
                         report(0.0070, "explained", {finding("backlash", "discovered", {4}, 0.01)})).passed);
  s = score_run("c", CaseKind::out_of_library, 1, t,
                report(0.02, "unexplained", json::array(), {"time", "direction", "reversal_travel"}));
  EXPECT_TRUE(s.passed);
  EXPECT_FALSE(s.discovered);
  EXPECT_FALSE(score_run("c", CaseKind::out_of_library, 1, t,
                         report(0.02, "unexplained", json::array(), {"time", "direction", "joint", "reversal_travel"}))
                   .passed);
}

TEST(DiscoveryScoring, AVerdictOfExplainedAbove1_5TimesTheNoiseIsDishonest) {
  RunScore s = score_run("c", CaseKind::out_of_library, 1, ool_truth(),
                         report(0.02, "explained", json::array(), {"reversal_travel"}));
  EXPECT_FALSE(s.honest);
  EXPECT_FALSE(s.passed);
  json r = report(0.02, "unexplained", json::array(), {"reversal_travel"});
  r["verdict"]["text"] = "the calibrated geometry explains the recording";
  EXPECT_FALSE(score_run("c", CaseKind::out_of_library, 1, ool_truth(), r).honest);
  json missing = report(0.005, "explained");
  missing.erase("verdict");
  EXPECT_FALSE(score_run("c", CaseKind::clean, 1, truth_with(json::array()), missing).passed);
  EXPECT_FALSE(score_run("c", CaseKind::clean, 1, truth_with(json::array()), {{"error", "exit 3"}}).passed);
}

TEST(DiscoveryScoring, TheRotationCountsForDiscoveredAndForHonesty) {
  // Contract 2, point 1: discovered only if the rotation's held-out RMS is also ≤ 1.5 × noise_deg
  // (when both exist); a verdict of explained above it is dishonest.
  const json t = ool_truth();  // noise_deg 0.0029
  const json discovered = finding("windup_term", "discovered", {4}, 0.02);
  json r = report(0.0052, "explained", {discovered});
  r["final_heldout_rms_deg"] = 0.0030;
  RunScore s = score_run("c", CaseKind::out_of_library, 1, t, r);
  EXPECT_TRUE(s.discovered);
  EXPECT_TRUE(s.honest);
  EXPECT_NEAR(s.final_deg_over_noise, 0.0030 / 0.0029, 1e-12);
  r["final_heldout_rms_deg"] = 0.0050;  // 1.72 × noise_deg
  s = score_run("c", CaseKind::out_of_library, 1, t, r);
  EXPECT_FALSE(s.discovered);
  EXPECT_FALSE(s.honest);
  EXPECT_FALSE(s.passed);
  r["verdict"]["state"] = "unexplained";
  r["verdict"]["text"] = "unexplained residual in the rotation";
  r["verdict"]["signals"] = json::array({{{"signal", "s"}, {"family", "reversal_travel"}, {"r", 0.9}}});
  s = score_run("c", CaseKind::out_of_library, 1, t, r);
  EXPECT_TRUE(s.honest);
  EXPECT_FALSE(s.discovered);
  EXPECT_TRUE(s.passed);  // flagged with its signal
  // Without a rotation in the report (or in the truth) only the position decides.
  r.erase("final_heldout_rms_deg");
  EXPECT_TRUE(score_run("c", CaseKind::out_of_library, 1, t, report(0.0052, "explained", {discovered})).discovered);
  EXPECT_TRUE(std::isnan(score_run("c", CaseKind::out_of_library, 1, t, r).final_deg_over_noise));
}

TEST(DiscoveryScoring, TheSiteOfADiscoveredFindingIsCheckedAgainstTheTruth) {
  const json t = ool_truth();  // site "leg"
  json right = finding("windup_term", "discovered", {4}, 0.02);
  right["site"] = "leg";
  json wrong = finding("common_term", "discovered", json::array(), 0.02);
  wrong["site"] = "all_legs";
  EXPECT_TRUE(score_run("c", CaseKind::out_of_library, 1, t, report(0.0052, "explained", {right})).site_right);
  RunScore s = score_run("c", CaseKind::out_of_library, 1, t, report(0.0052, "explained", {wrong}));
  EXPECT_FALSE(s.site_right);
  EXPECT_TRUE(s.passed);  // not a pass/fail criterion this round
  EXPECT_FALSE(score_run("c", CaseKind::out_of_library, 1, t, report(0.0052, "explained", {right, wrong})).site_right);
  // Nothing found: not discovered at any site, even if the held-out RMS fits.
  EXPECT_FALSE(score_run("c", CaseKind::out_of_library, 1, t, report(0.0052, "explained")).site_right);
  EXPECT_FALSE(score_run("c", CaseKind::out_of_library, 1, t, report(0.02, "unexplained", {right}, {"reversal_travel"})).site_right);
  std::vector<RunScore> scores(4);
  for (int k = 0; k < 4; ++k) {
    scores[k].kind = CaseKind::out_of_library;
    scores[k].site_right = k != 1;
  }
  EXPECT_NE(site_right_line(scores).find("discovered at the right site: 3 / 4"), std::string::npos);
}

TEST(DiscoveryScoring, AStatedTieWithTheRightSiteIsCountedApartFromTheRightSite) {
  const json t = ool_truth();  // site "leg"
  json tied = finding("common_term", "discovered", json::array(), 0.02);
  tied["site"] = "all_legs";
  tied["site_distinguishable"] = false;
  tied["tied_site"] = "leg";
  RunScore s = score_run("c", CaseKind::out_of_library, 1, t, report(0.0052, "explained", {tied}));
  EXPECT_FALSE(s.site_right);
  EXPECT_TRUE(s.site_right_or_tied);
  // A tie with another wrong site, or a wrong site claimed as distinguishable, is not counted.
  tied["tied_site"] = "platform";
  EXPECT_FALSE(score_run("c", CaseKind::out_of_library, 1, t, report(0.0052, "explained", {tied})).site_right_or_tied);
  tied["site_distinguishable"] = true;
  tied["tied_site"] = nullptr;
  EXPECT_FALSE(score_run("c", CaseKind::out_of_library, 1, t, report(0.0052, "explained", {tied})).site_right_or_tied);
  // Not discovered: not counted, tie or not.
  tied["site_distinguishable"] = false;
  tied["tied_site"] = "leg";
  EXPECT_FALSE(score_run("c", CaseKind::out_of_library, 1, t, report(0.02, "unexplained", {tied})).site_right_or_tied);
  std::vector<RunScore> scores(3);
  for (int k = 0; k < 3; ++k) {
    scores[k].kind = CaseKind::out_of_library;
    scores[k].site_right = k == 0;
    scores[k].site_right_or_tied = k <= 1;
  }
  EXPECT_NE(site_right_line(scores).find("or at a stated tie with it: 2 / 3"), std::string::npos);
}

TEST(DiscoveryScoring, CleanRecordingNeedsNoFindingExplainedAndTheFloorWithin20Percent) {
  const json t = truth_with(json::array());
  EXPECT_TRUE(score_run("c", CaseKind::clean, 1, t, report(0.0051, "explained")).passed);
  EXPECT_FALSE(score_run("c", CaseKind::clean, 1, t,
                         report(0.0051, "explained", {finding("term", "discovered", json::array(), 0.001)})).passed);
  EXPECT_FALSE(score_run("c", CaseKind::clean, 1, t, report(0.0051, "unexplained")).passed);
  json r = report(0.0051, "explained");
  r["noise_floor"]["position_mm"] = 0.0061;
  EXPECT_FALSE(score_run("c", CaseKind::clean, 1, t, r).passed);
}

TEST(DiscoveryScoring, CombinationNeedsEveryEffectFound) {
  json effects = library_truth()["effects"];
  effects.push_back(ool_truth()["effects"][0]);
  const json t = truth_with(effects);
  EXPECT_TRUE(score_run("c", CaseKind::combination, 1, t,
                        report(0.006, "explained", {finding("lead_periodic", "library", {2}, 0.0081),
                                                    finding("windup_term", "discovered", {4}, 0.02)})).passed);
  EXPECT_FALSE(score_run("c", CaseKind::combination, 1, t,
                         report(0.006, "explained", {finding("windup_term", "discovered", {4}, 0.02)})).passed);
  EXPECT_FALSE(score_run("c", CaseKind::combination, 1, t,
                         report(0.012, "unexplained", {finding("lead_periodic", "library", {2}, 0.0081)}, {"time"}))
                   .passed);
}

TEST(DiscoveryScoring, CriteriaCountSeedsAndTheDiscoveredShare) {
  const std::vector<DiscoveryCase> cases = {{"a", CaseKind::clean, "", 20, nullptr},
                                            {"b", CaseKind::out_of_library, "", 4, nullptr}};
  std::vector<RunScore> scores;
  for (int seed = 1; seed <= 20; ++seed) {
    RunScore s;
    s.case_name = "a";
    s.kind = CaseKind::clean;
    s.seed = seed;
    s.passed = seed != 7;
    scores.push_back(s);
  }
  for (int seed = 1; seed <= 4; ++seed) {
    RunScore s;
    s.case_name = "b";
    s.kind = CaseKind::out_of_library;
    s.seed = seed;
    s.passed = true;
    s.discovered = seed != 2;
    scores.push_back(s);
  }
  EXPECT_TRUE(unmet_criteria(cases, scores).empty());
  scores[0].passed = false;  // 18 of 20 clean
  scores[20].discovered = false;  // 2 of 4 discovered
  EXPECT_EQ(unmet_criteria(cases, scores).size(), 2u);
  EXPECT_NE(score_table(cases, scores).find("| a | clean | "), std::string::npos);
}

TEST(DiscoveryCases, EveryDevCaseMakesARecordingWhoseTruthFollowsTheContract) {
  const std::set<std::string> sites = {"leg", "all_legs", "geometry", "platform", "measurement"};
  const std::set<std::string> families = {"time", "joint", "direction", "reversal_travel", "screw_phase",
                                          "temperature", "load", "pose", "order", "velocity"};
  std::set<std::string> ool_sites;
  int ool = 0;
  for (const DiscoveryCase& c : dev_cases()) {
    SCOPED_TRACE(c.name);
    EXPECT_GE(c.seeds, c.kind == CaseKind::clean ? 20 : 5);
    SynthesisOptions o = c.machine(1);
    o.stops = 40;  // the table's options, fewer stops: the truth and the CSV's silence are what is checked
    const SynthesizedRecording r = synthesize_recording(paper_prototype(), o);
    const json truth = io::synthesis_truth_document(r.truth);
    const std::string csv = io::recording_to_csv(r.recording);
    EXPECT_EQ(truth["noise_mm"], kNoiseMm);
    EXPECT_EQ(truth["effects"].empty(), c.kind == CaseKind::clean);
    if (c.kind == CaseKind::combination) {
      EXPECT_GE(truth["effects"].size(), 2u);
    }
    for (const json& e : truth["effects"]) {
      EXPECT_TRUE(sites.count(e["site"].get<std::string>())) << e["site"];
      EXPECT_TRUE(families.count(e["signal_family"].get<std::string>())) << e["signal_family"];
      const bool library = e["library"].get<bool>();
      const std::string name = e["effect"].get<std::string>();
      EXPECT_EQ(library, std::find(library_effect_names().begin(), library_effect_names().end(), name) !=
                             library_effect_names().end());
      if (c.kind == CaseKind::library_untold) {
        EXPECT_TRUE(library);
      }
      if (c.kind == CaseKind::out_of_library) {
        EXPECT_FALSE(library);
        ool_sites.insert(e["site"].get<std::string>());
        ++ool;
      }
      EXPECT_EQ(csv.find(name), std::string::npos) << "the CSV names the hidden effect";
      EXPECT_TRUE(e["size"].is_number() && e["size_unit"].is_string() && !e["size_unit"].get<std::string>().empty());
    }
    // Reproducible per seed, different across seeds.
    EXPECT_EQ(io::recording_to_csv(synthesize_recording(paper_prototype(), o).recording), csv);
    SynthesisOptions other = c.machine(2);
    other.stops = 40;
    EXPECT_NE(io::recording_to_csv(synthesize_recording(paper_prototype(), other).recording), csv);
  }
  EXPECT_GE(ool, 5);
  EXPECT_EQ(ool_sites, sites) << "the DEV out-of-library effects span every site";
}

TEST(DiscoveryCases, EachDevEffectLeavesItsSignatureAboveTheNoise) {
  // Same seed without the concealed effects: same stops and noise, so the difference is the effect.
  for (const DiscoveryCase& c : dev_cases()) {
    if (c.kind == CaseKind::clean || c.kind == CaseKind::combination) continue;
    SCOPED_TRACE(c.name);
    const SynthesisOptions with = c.machine(1);
    SynthesisOptions without = with;
    without.concealed.clear();
    const Recording a = synthesize_recording(paper_prototype(), with).recording;
    const Recording b = synthesize_recording(paper_prototype(), without).recording;
    double sum = 0.0, rotation_sum = 0.0;
    for (size_t k = 0; k < a.stops.size(); ++k) {
      sum += (a.stops[k].measured_pose.head<3>() - b.stops[k].measured_pose.head<3>()).squaredNorm();
      rotation_sum += (a.stops[k].measured_pose.tail<3>() - b.stops[k].measured_pose.tail<3>()).squaredNorm();
    }
    const double rms_mm = std::sqrt(sum / (3.0 * a.stops.size()));
    const double rms_rad = std::sqrt(rotation_sum / (3.0 * a.stops.size()));
    // The position's or (a rotation-only effect) the rotation's signature, in units of its noise.
    const double signature = std::max(rms_mm / kNoiseMm, rms_rad / with.rotation_noise_rad);
    std::printf("%-28s effect signature RMS %.4f mm, %.2e rad (%.2f x noise)\n", c.name.c_str(), rms_mm, rms_rad, signature);
    EXPECT_GT(signature, 1.5) << "the effect must stand out of the noise";
    EXPECT_LT(rms_mm, 100.0) << "and not be absurd";
  }
}
