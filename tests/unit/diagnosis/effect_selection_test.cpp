#include "hexaglide/diagnosis/effect_selection.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <set>

#include "hexaglide/number_text.hpp"
#include "hexaglide/study/paper_reference.hpp"
#include "hexaglide/diagnosis/recording_synthesis.hpp"
#include "hexaglide/diagnosis/site_readings.hpp"

using namespace hexaglide;

namespace {

struct SelectionCase {
  Geometry nominal = paper_prototype();
  SynthesizedRecording synthesized;
  std::vector<Pose> poses;
  EffectSignals signals;
  CalibrationProblem problem;
  std::vector<int> training, heldout;
  CalibrationFit geometry;
  ModelEvaluation geometry_heldout;

  SelectionCase(std::vector<HiddenEffect> effects, std::uint64_t seed, int stops = 600,
                std::vector<ConcealedEffect> concealed = {}, bool record_temperature = true) {
    SynthesisOptions o;
    o.stops = stops;
    o.seed = seed;
    o.geometric_errors = paper_tolerances(StudySource::combined);
    o.effects = std::move(effects);
    o.concealed = std::move(concealed);
    o.record_temperature = record_temperature;
    synthesized = synthesize_recording(nominal, o);
    for (const RecordedStop& s : synthesized.recording.stops) poses.push_back(*forward_kinematics(nominal, s.q_mm).pose);
    signals = effect_signals(synthesized.recording, nominal, poses, 10.0);
    problem = make_calibration_problem(nominal, synthesized.recording, signals, {});
    for (int k = 0; k < stops; ++k) (k < stops * 7 / 10 ? training : heldout).push_back(k);
    analyse_identifiability(problem, training);
    geometry = fit_calibration(problem, {}, training);
    geometry_heldout = evaluate_model(problem, geometry.model, heldout);
    // As diagnose does: the load sharing from the calibrated geometry.
    const ModelEvaluation e = evaluate_model(problem, geometry.model, all());
    std::vector<JointVector> q;
    for (int k = 0; k < stops; ++k) q.push_back(model_joint_travel(geometry.model, signals, k));
    update_leg_forces(signals, perturbed_geometry(nominal, geometry.model.geometry_delta), e.predicted, q);
  }
  std::vector<int> all() const {
    std::vector<int> v = training;
    v.insert(v.end(), heldout.begin(), heldout.end());
    return v;
  }
  SelectionResult select(const SelectionOptions& options = {}) {
    return select_effects(problem, geometry, geometry_heldout, training, heldout, options);
  }
};

ModelEvaluation errors(std::vector<double> squared) {
  ModelEvaluation e;
  e.position_squared_error_mm2 = std::move(squared);
  return e;
}

}  // namespace

TEST(EffectSelection, NothingHiddenKeepsNothing) {
  SelectionCase run({}, 31);
  const SelectionResult r = run.select();
  EXPECT_TRUE(r.terms.empty());
  ASSERT_EQ(r.steps.size(), 1u);
  EXPECT_FALSE(r.steps[0].accepted);
  EXPECT_NE(r.steps[0].reason.find("information criterion"), std::string::npos) << r.steps[0].reason;
  EXPECT_EQ(r.heldout.position_rms_mm, run.geometry_heldout.position_rms_mm);
}

TEST(EffectSelection, FindsTheHiddenEffectOnItsLegsTogether) {
  SelectionCase run({{"thermal_growth", {4, 5}, 0.004}}, 3);
  const SelectionResult r = run.select();
  ASSERT_EQ(r.terms.size(), 2u);
  EXPECT_STREQ(r.terms[0].effect->name(), "thermal_growth");
  EXPECT_EQ(r.terms[0].leg, 4);
  EXPECT_EQ(r.terms[1].leg, 5);
  ASSERT_GE(r.steps.size(), 2u);
  EXPECT_TRUE(r.steps[0].accepted);
  EXPECT_EQ(r.steps[0].legs, (std::vector<int>{4, 5}));
  EXPECT_LT(r.steps[0].bic_change, -100.0);
  EXPECT_GT(r.steps[0].heldout_z, 3.0);
  EXPECT_LT(r.heldout.position_rms_mm, 0.5 * run.geometry_heldout.position_rms_mm);
  EXPECT_FALSE(r.steps.back().accepted);
}

TEST(EffectSelection, TwoEffectsAreFoundInTurn) {
  SelectionCase run({{"backlash", {0}, 0.02}, {"compliance", {3}, 4e-4}}, 5, 800);
  const SelectionResult r = run.select();
  ASSERT_EQ(r.terms.size(), 2u);
  std::set<std::string> names = {r.terms[0].effect->name(), r.terms[1].effect->name()};
  EXPECT_EQ(names, (std::set<std::string>{"backlash", "compliance"}));
  EXPECT_LT(r.heldout.position_rms_mm, 0.006);
}

TEST(EffectSelection, DemandingThresholdsRejectAndSayWhy) {
  SelectionCase run({{"lead_periodic", {2}, 0.008}}, 7);
  SelectionOptions strict;
  strict.min_heldout_improvement = 0.99;  // would need the held-out RMS to fall 100-fold
  const SelectionResult r = run.select(strict);
  EXPECT_TRUE(r.terms.empty());
  ASSERT_EQ(r.steps.size(), 1u);
  EXPECT_STREQ(r.steps[0].effect->name(), "lead_periodic");
  EXPECT_NE(r.steps[0].reason.find("held-out RMS falls by only"), std::string::npos) << r.steps[0].reason;
}

TEST(EffectSelection, OnlyRequestedAndApplicableEffectsAreCandidates) {
  SelectionCase run({{"backlash", {1}, 0.02}}, 9, 300);
  run.signals.load_N.clear();  // as if the recording had no load_N column
  SelectionOptions o;
  o.effects = {find_physics_effect("lead_scale"), find_physics_effect("compliance")};
  const SelectionResult r = run.select(o);
  EXPECT_TRUE(r.terms.empty());  // backlash is not a candidate
  ASSERT_EQ(r.skipped.size(), 1u);
  EXPECT_NE(r.skipped[0].find("compliance"), std::string::npos);
}

TEST(EffectSelection, HeldoutZIsThePairedStatistic) {
  EXPECT_EQ(heldout_improvement_z(errors({1.0}), errors({0.5})), 0.0);  // too few stops
  // d = {1, 3}: mean 2, sd sqrt(2), z = 2 / (sqrt(2)/sqrt(2)) = 2.
  EXPECT_NEAR(heldout_improvement_z(errors({2.0, 4.0}), errors({1.0, 1.0})), 2.0, 1e-12);
  EXPECT_LT(heldout_improvement_z(errors({1.0, 1.0, 1.0}), errors({2.0, 1.5, 2.5})), 0.0);
}

TEST(EffectSelection, PruningRemovesATermTheOthersMadeRedundant) {
  // Backlash on leg 1 is hidden; a model that also carries lead_scale on leg 4 (nothing there)
  // loses that term and keeps the backlash, with a step saying why.
  SelectionCase run({{"backlash", {0}, 0.02}}, 41);
  SelectionResult r;
  const PhysicsEffect* backlash = find_physics_effect("backlash");
  const PhysicsEffect* scale = find_physics_effect("lead_scale");
  r.terms = {{backlash, 0}, {scale, 3}};
  r.fit = fit_calibration(run.problem, r.terms, run.training, run.geometry.model);
  r.heldout = evaluate_model(run.problem, r.fit.model, run.heldout);
  prune_selection(run.problem, r, run.training, run.heldout, SelectionOptions{});
  ASSERT_EQ(r.terms.size(), 1u);
  EXPECT_EQ(r.terms[0].effect, backlash);
  ASSERT_EQ(r.steps.size(), 1u);
  EXPECT_EQ(r.steps[0].effect, scale);
  EXPECT_FALSE(r.steps[0].accepted);
  EXPECT_NE(r.steps[0].reason.find("removed"), std::string::npos) << r.steps[0].reason;
}

TEST(EffectSelection, ALibraryEffectOnAnExtraLegIsReadAgainOnItsOwnLegs) {
  // Backlash on leg 2 only; the kept model has it on legs 2 and 5. Screened again with the rest of
  // the model, leg 2 alone predicts as well with fewer coefficients and is kept; the reading on
  // two legs is the runner-up.
  SelectionCase run({{"backlash", {1}, 0.02}}, 42);
  const PhysicsEffect* backlash = find_physics_effect("backlash");
  SelectionResult r;
  r.terms = {{backlash, 1}, {backlash, 4}};
  r.fit = fit_calibration(run.problem, r.terms, run.training, run.geometry.model);
  r.heldout = evaluate_model(run.problem, r.fit.model, run.heldout);
  const std::vector<RivalReading> decided =
      decide_rival_readings(run.problem, r, physics_effect_library(), run.training, run.heldout, SelectionOptions{});
  ASSERT_EQ(r.terms.size(), 1u);
  EXPECT_EQ(r.terms[0].effect, backlash);
  EXPECT_EQ(r.terms[0].leg, 1);
  ASSERT_EQ(decided.size(), 1u);
  EXPECT_EQ(decided[0].kept, backlash);
  EXPECT_EQ(decided[0].runner_up, "backlash on legs 2,5");
}

namespace {

// A discovered reading of a screw's travel error: c·q (the lead_scale form under another name),
// with `extra` more coefficients (c_k·(q/45 mm)^(k+2), k < extra) to make it a richer form.
// It reports itself as a reading of `family` (the library's lead_scale reads "joint").
class DiscoveredTravelReading final : public PhysicsEffect {
 public:
  explicit DiscoveredTravelReading(int extra, std::string family = "usage") : extra_(extra), family_(std::move(family)) {}
  std::string signal_family(const EffectSignals&) const override { return family_; }
  const char* name() const override { return extra_ == 0 ? "travel_in_proportion" : "travel_polynomial"; }
  bool library() const override { return false; }
  int parameters_per_leg() const override { return 1 + extra_; }
  bool applicable(const EffectSignals&, std::string*) const override { return true; }
  void basis(const EffectSignals& s, int stop, int leg, double* b) const override {
    const double q = s.q_mm[stop][leg];
    b[0] = q;
    for (int k = 0; k < extra_; ++k) b[1 + k] = std::pow(q / 45.0, k + 2);
  }
  std::vector<std::string> coefficient_names(const EffectSignals&) const override {
    std::vector<std::string> names = {"scale_mm_per_mm"};
    for (int k = 0; k < extra_; ++k) names.push_back("c" + std::to_string(k + 2) + "_mm");
    return names;
  }
  std::string signal_name(const EffectSignals&) const override { return "q_mm"; }
  double signal(const EffectSignals& s, int stop, int leg) const override { return s.q_mm[stop][leg]; }
  std::string physics(const EffectSignals&) const override { return "a travel error"; }
  std::string evidence_phrase(const EffectSignals&, int) const override { return "grows with the travel"; }

 private:
  int extra_;
  std::string family_;
};

// The kept model: lead_scale on leg 1, kept in a round whose best discovered candidate was `rival`.
SelectionResult kept_lead_scale(SelectionCase& run, const PhysicsEffect* rival) {
  const PhysicsEffect* scale = find_physics_effect("lead_scale");
  SelectionResult r;
  r.terms = {{scale, 0}};
  r.fit = fit_calibration(run.problem, r.terms, run.training, run.geometry.model);
  r.heldout = evaluate_model(run.problem, r.fit.model, run.heldout);
  SelectionStep step;
  step.effect = scale;
  step.legs = {0};
  step.accepted = true;
  step.discovered_rival = rival;
  r.steps.push_back(step);
  return r;
}

}  // namespace

TEST(EffectSelection, ALibraryLabelIsNotClaimedWhereADiscoveredReadingIsAsGoodWithNoMoreParameters) {
  // The residual is c·q on leg 1; a discovered reading of another signal family whose values are
  // the same (one coefficient, no constant) predicts the held-out stops exactly as well: the
  // library label gives way.
  SelectionCase run({{"lead_scale", {0}, 4e-4}}, 43);
  const DiscoveredTravelReading rival(0);
  SelectionResult r = kept_lead_scale(run, &rival);
  std::vector<const PhysicsEffect*> candidates = physics_effect_library();
  candidates.push_back(&rival);
  const std::vector<RivalReading> decided =
      decide_rival_readings(run.problem, r, candidates, run.training, run.heldout, SelectionOptions{});
  ASSERT_EQ(decided.size(), 1u);
  EXPECT_EQ(decided[0].kept, &rival);
  EXPECT_EQ(decided[0].runner_up, "lead_scale on leg 1");
  EXPECT_NE(decided[0].evidence.find("no more parameters"), std::string::npos) << decided[0].evidence;
  ASSERT_EQ(r.terms.size(), 1u);
  EXPECT_EQ(r.terms[0].effect, &rival);
}

TEST(EffectSelection, ATrueLibraryEffectKeepsItsLabelAgainstARicherReadingThatTies) {
  // The same residual against a discovered reading with two more coefficients: as good on the
  // held-out stops, not better, with more parameters: lead_scale keeps the finding.
  SelectionCase run({{"lead_scale", {0}, 4e-4}}, 43);
  const DiscoveredTravelReading rival(2);
  SelectionResult r = kept_lead_scale(run, &rival);
  std::vector<const PhysicsEffect*> candidates = physics_effect_library();
  candidates.push_back(&rival);
  const std::vector<RivalReading> decided =
      decide_rival_readings(run.problem, r, candidates, run.training, run.heldout, SelectionOptions{});
  ASSERT_EQ(decided.size(), 1u);
  EXPECT_EQ(decided[0].kept, find_physics_effect("lead_scale"));
  EXPECT_EQ(decided[0].runner_up, "travel_polynomial on leg 1");
  ASSERT_EQ(r.terms.size(), 1u);
  EXPECT_EQ(r.terms[0].effect, find_physics_effect("lead_scale"));
}

TEST(EffectSelection, ALibraryLabelStaysAgainstATieOfItsOwnSignalFamily) {
  // The same tie, the discovered reading of the library effect's own family ("joint"): the same
  // physics in another form, not significantly better: lead_scale keeps the finding.
  SelectionCase run({{"lead_scale", {0}, 4e-4}}, 43);
  const DiscoveredTravelReading rival(0, "joint");
  SelectionResult r = kept_lead_scale(run, &rival);
  std::vector<const PhysicsEffect*> candidates = physics_effect_library();
  candidates.push_back(&rival);
  const std::vector<RivalReading> decided =
      decide_rival_readings(run.problem, r, candidates, run.training, run.heldout, SelectionOptions{});
  ASSERT_EQ(decided.size(), 1u);
  EXPECT_EQ(decided[0].kept, find_physics_effect("lead_scale"));
}

namespace {

// A discovered reading of c·q on every leg with one common coefficient (site all_legs).
class DiscoveredCommonTravel final : public PhysicsEffect {
 public:
  const char* name() const override { return "common_travel_in_proportion"; }
  bool library() const override { return false; }
  ModelSite site() const override { return ModelSite::all_legs; }
  int parameters_per_leg() const override { return 1; }
  bool applicable(const EffectSignals&, std::string*) const override { return true; }
  void basis(const EffectSignals& s, int stop, int leg, double* b) const override { b[0] = s.q_mm[stop][leg]; }
  std::vector<std::string> coefficient_names(const EffectSignals&) const override { return {"scale_mm_per_mm"}; }
  std::string signal_name(const EffectSignals&) const override { return "q_mm"; }
  double signal(const EffectSignals& s, int stop, int leg) const override { return s.q_mm[stop][leg]; }
  std::string physics(const EffectSignals&) const override { return "a common travel error"; }
  std::string evidence_phrase(const EffectSignals&, int) const override { return "grows with every leg's travel"; }
};

SelectionResult kept_on_legs(SelectionCase& run, std::vector<EffectTerm> terms) {
  SelectionResult r;
  r.terms = std::move(terms);
  r.fit = fit_calibration(run.problem, r.terms, run.training, run.geometry.model);
  r.heldout = evaluate_model(run.problem, r.fit.model, run.heldout);
  return r;
}

}  // namespace

TEST(EffectSelection, ALibraryEffectWithAlikeCoefficientsOnEveryLegCollapsesIntoASharedReading) {
  // The same c·q on all six legs, kept as lead_scale on legs 1-6: one common coefficient predicts
  // the held-out stops as well with 1 coefficient instead of 6, so the shared reading takes the
  // finding and the per-leg library reading is its runner-up.
  SelectionCase run({{"lead_scale", {0, 1, 2, 3, 4, 5}, 4e-4}}, 44);
  const PhysicsEffect* scale = find_physics_effect("lead_scale");
  SelectionResult r = kept_on_legs(run, {{scale, 0}, {scale, 1}, {scale, 2}, {scale, 3}, {scale, 4}, {scale, 5}});
  const DiscoveredCommonTravel common;
  std::vector<const PhysicsEffect*> candidates = physics_effect_library();
  candidates.push_back(&common);
  const std::vector<RivalReading> decided =
      decide_shared_readings(run.problem, r, candidates, run.training, run.heldout, SelectionOptions{});
  ASSERT_EQ(decided.size(), 1u);
  EXPECT_EQ(decided[0].kept, &common);
  EXPECT_EQ(decided[0].runner_up, "lead_scale on legs 1,2,3,4,5,6");
  ASSERT_EQ(r.terms.size(), 1u);
  EXPECT_EQ(r.terms[0].effect, &common);
}

TEST(EffectSelection, ALibraryEffectWithUnlikeCoefficientsIsNotCollapsed) {
  // lead_scale hidden on legs 1 and 2 only, kept on legs 1-4: the coefficients of legs 3 and 4
  // are near zero, not alike the others: not one shared signal, nothing is decided.
  SelectionCase run({{"lead_scale", {0, 1}, 4e-4}}, 45);
  const PhysicsEffect* scale = find_physics_effect("lead_scale");
  SelectionResult r = kept_on_legs(run, {{scale, 0}, {scale, 1}, {scale, 2}, {scale, 3}});
  const DiscoveredCommonTravel common;
  std::vector<const PhysicsEffect*> candidates = physics_effect_library();
  candidates.push_back(&common);
  const std::vector<RivalReading> decided =
      decide_shared_readings(run.problem, r, candidates, run.training, run.heldout, SelectionOptions{});
  EXPECT_TRUE(decided.empty());
  EXPECT_EQ(r.terms.size(), 4u);
}

TEST(EffectSelection, ALibraryEffectBesideADiscoveredTermOnItsLegMustEarnItsPlace) {
  // c·q on leg 1, held by a discovered reading there; lead_scale on the same leg adds nothing on
  // the held-out stops and is removed, with a step saying why.
  SelectionCase run({{"lead_scale", {0}, 4e-4}}, 46);
  const PhysicsEffect* scale = find_physics_effect("lead_scale");
  const DiscoveredTravelReading discovered(0);
  SelectionResult r = kept_on_legs(run, {{&discovered, 0}, {scale, 0}});
  std::vector<const PhysicsEffect*> candidates = physics_effect_library();
  candidates.push_back(&discovered);
  const std::vector<SelectionStep> dropped =
      drop_library_effects_behind_discovered(run.problem, r, candidates, run.training, run.heldout, SelectionOptions{});
  ASSERT_EQ(dropped.size(), 1u);
  EXPECT_EQ(dropped[0].effect, scale);
  EXPECT_NE(dropped[0].reason.find("removed"), std::string::npos) << dropped[0].reason;
  ASSERT_EQ(r.terms.size(), 1u);
  EXPECT_EQ(r.terms[0].effect, &discovered);
}

TEST(EffectSelection, ALibraryEffectOnAnotherLegThanTheDiscoveredTermsStays) {
  // lead_scale hidden on leg 1, a discovered term on leg 4 only: the rule does not apply.
  SelectionCase run({{"lead_scale", {0}, 4e-4}}, 47);
  const PhysicsEffect* scale = find_physics_effect("lead_scale");
  const DiscoveredTravelReading discovered(0);
  SelectionResult r = kept_on_legs(run, {{&discovered, 3}, {scale, 0}});
  const std::vector<SelectionStep> dropped = drop_library_effects_behind_discovered(
      run.problem, r, physics_effect_library(), run.training, run.heldout, SelectionOptions{});
  EXPECT_TRUE(dropped.empty());
  EXPECT_EQ(r.terms.size(), 2u);
}

namespace {

// A discovered form with the basis of a library effect (the same physics found by the dictionary).
class DiscoveredCopy final : public PhysicsEffect {
 public:
  explicit DiscoveredCopy(const PhysicsEffect* of) : of_(of) {}
  const char* name() const override { return "discovered_copy"; }
  bool library() const override { return false; }
  int parameters_per_leg() const override { return of_->parameters_per_leg(); }
  bool applicable(const EffectSignals& s, std::string* why) const override { return of_->applicable(s, why); }
  void basis(const EffectSignals& s, int stop, int leg, double* b) const override { of_->basis(s, stop, leg, b); }
  std::vector<std::string> coefficient_names(const EffectSignals& s) const override { return of_->coefficient_names(s); }
  std::string signal_name(const EffectSignals& s) const override { return of_->signal_name(s); }
  double signal(const EffectSignals& s, int stop, int leg) const override { return of_->signal(s, stop, leg); }
  std::string physics(const EffectSignals& s) const override { return of_->physics(s); }
  std::string evidence_phrase(const EffectSignals& s, int leg) const override { return of_->evidence_phrase(s, leg); }

 private:
  const PhysicsEffect* of_;
};

}  // namespace

TEST(EffectSelection, ALegOfALibraryEffectThatADiscoveredTermExplainsIsDroppedTheOtherLegStays) {
  // c·q hidden on legs 1 and 2; the discovered reading holds leg 2 and lead_scale is kept on legs
  // 1 and 2: leg 2's library coefficient adds nothing on the held-out stops and is removed (one
  // step naming leg 2), leg 1's stays (no discovered term acts there).
  SelectionCase run({{"lead_scale", {0, 1}, 4e-4}}, 48);
  const PhysicsEffect* scale = find_physics_effect("lead_scale");
  const DiscoveredTravelReading discovered(0);
  SelectionResult r = kept_on_legs(run, {{&discovered, 1}, {scale, 0}, {scale, 1}});
  std::vector<const PhysicsEffect*> candidates = physics_effect_library();
  candidates.push_back(&discovered);
  const std::vector<SelectionStep> dropped =
      drop_library_effects_behind_discovered(run.problem, r, candidates, run.training, run.heldout, SelectionOptions{});
  ASSERT_EQ(dropped.size(), 1u);
  EXPECT_EQ(dropped[0].effect, scale);
  EXPECT_EQ(dropped[0].legs, std::vector<int>({1}));
  EXPECT_NE(dropped[0].reason.find("leg 2 removed"), std::string::npos) << dropped[0].reason;
  ASSERT_EQ(r.terms.size(), 2u);
  std::set<std::pair<const PhysicsEffect*, int>> terms;
  for (const EffectTerm& t : r.terms) terms.insert({t.effect, t.leg});
  EXPECT_EQ(terms.count({scale, 0}), 1u);
  EXPECT_EQ(terms.count({&discovered, 1}), 1u);
}

TEST(EffectSelection, ALibraryEffectThatEarnsItsPlaceBesideADiscoveredTermStays) {
  // c·q read by a discovered term on leg 1 and a real backlash on the same leg: the library
  // backlash predicts the held-out stops significantly better than the model without it and no
  // discovered reading of its leg ties it: it stays.
  SelectionCase run({{"lead_scale", {0}, 4e-4}, {"backlash", {0}, 0.02}}, 49);
  const PhysicsEffect* backlash = find_physics_effect("backlash");
  const DiscoveredTravelReading discovered(0);
  SelectionResult r = kept_on_legs(run, {{&discovered, 0}, {backlash, 0}});
  std::vector<const PhysicsEffect*> candidates = physics_effect_library();
  candidates.push_back(&discovered);
  const std::vector<SelectionStep> dropped =
      drop_library_effects_behind_discovered(run.problem, r, candidates, run.training, run.heldout, SelectionOptions{});
  EXPECT_TRUE(dropped.empty());
  ASSERT_EQ(r.terms.size(), 2u);
  EXPECT_EQ(r.terms[1].effect, backlash);
}

TEST(EffectSelection, ALibraryEffectTiedWithADiscoveredReadingBesideADiscoveredTermIsItsRunnerUp) {
  // As above, with a discovered form of the same basis among the candidates: it predicts the
  // held-out stops as well (a tie), so beside a discovered term the library label is not claimed:
  // the discovered form takes the place and the step names the library effect as the runner-up.
  SelectionCase run({{"lead_scale", {0}, 4e-4}, {"backlash", {0}, 0.02}}, 49);
  const PhysicsEffect* backlash = find_physics_effect("backlash");
  const DiscoveredTravelReading discovered(0);
  const DiscoveredCopy copy(backlash);
  SelectionResult r = kept_on_legs(run, {{&discovered, 0}, {backlash, 0}});
  std::vector<const PhysicsEffect*> candidates = physics_effect_library();
  candidates.push_back(&discovered);
  candidates.push_back(&copy);
  const std::vector<SelectionStep> dropped =
      drop_library_effects_behind_discovered(run.problem, r, candidates, run.training, run.heldout, SelectionOptions{});
  ASSERT_EQ(dropped.size(), 1u);
  EXPECT_EQ(dropped[0].effect, backlash);
  EXPECT_EQ(dropped[0].discovered_rival, &copy);
  EXPECT_NE(dropped[0].reason.find("runner-up"), std::string::npos) << dropped[0].reason;
  ASSERT_EQ(r.terms.size(), 2u);
  EXPECT_EQ(r.terms[1].effect, &copy);
}

namespace {

// Per-stop squared errors: a base level with a reproducible spread, scaled.
std::vector<double> errors(double level, double spread, std::uint64_t seed, int stops = 200) {
  std::vector<double> out(stops);
  std::uint64_t x = seed * 6364136223846793005ULL + 1442695040888963407ULL;
  for (int j = 0; j < stops; ++j) {
    x = x * 6364136223846793005ULL + 1442695040888963407ULL;
    const double u = static_cast<double>(x >> 11) / 9007199254740992.0;  // [0, 1)
    out[j] = level * (1.0 + spread * (u - 0.5));
  }
  return out;
}

}  // namespace

TEST(SiteDecision, AClearWinnerWinsAndTheRunnerUpIsReported) {
  // The all-legs reading predicts every held-out stop 20 % better than the measurement reading.
  const std::vector<double> good = errors(1.0, 0.5, 1);
  std::vector<double> worse = good;
  for (double& e : worse) e *= 1.2;
  const SiteDecision d = decide_site({{worse, 1, ModelSite::measurement}, {good, 3, ModelSite::all_legs}}, 2.0, 0.005);
  EXPECT_EQ(d.winner, 1);  // significantly better although it has more coefficients
  EXPECT_EQ(d.runner_up, 0);
  EXPECT_FALSE(d.tie);
  EXPECT_TRUE(d.sites_distinguishable);
  EXPECT_GT(d.z, 2.0);
}

TEST(SiteDecision, ATieIsCalledATieAndFewerCoefficientsWin) {
  // Two readings whose per-stop errors differ by noise only (independent spreads about one level):
  // the lower RMS is not significantly lower, so the one with fewer coefficients is reported and
  // the sites are said to be indistinguishable.
  const std::vector<double> a = errors(1.0, 0.6, 2), b = errors(1.0, 0.6, 3);
  const SiteDecision d = decide_site({{a, 3, ModelSite::platform}, {b, 1, ModelSite::all_legs}}, 2.0, 0.005);
  EXPECT_EQ(d.winner, 1);
  EXPECT_EQ(d.runner_up, 0);
  EXPECT_TRUE(d.tie);
  EXPECT_FALSE(d.sites_distinguishable);
  EXPECT_LT(std::abs(d.z), 2.0);
  // The same tie at one site is a tie but not a site question.
  const SiteDecision same = decide_site({{a, 3, ModelSite::leg}, {b, 1, ModelSite::leg}}, 2.0, 0.005);
  EXPECT_TRUE(same.tie);
  EXPECT_TRUE(same.sites_distinguishable);
}

TEST(SiteDecision, TheRunnerUpIsTheBestOtherReading) {
  const std::vector<double> best = errors(1.0, 0.2, 4);
  std::vector<double> second = best, third = best;
  for (double& e : second) e *= 1.3;
  for (double& e : third) e *= 1.8;
  const SiteDecision d = decide_site(
      {{third, 1, ModelSite::geometry}, {best, 2, ModelSite::measurement}, {second, 1, ModelSite::platform}}, 2.0, 0.005);
  EXPECT_EQ(d.winner, 1);
  EXPECT_EQ(d.runner_up, 2);
  EXPECT_FALSE(d.tie);
  // A single reading has no runner-up.
  const SiteDecision one = decide_site({{best, 2, ModelSite::measurement}}, 2.0, 0.005);
  EXPECT_EQ(one.winner, 0);
  EXPECT_EQ(one.runner_up, -1);
  EXPECT_TRUE(one.sites_distinguishable);
}

TEST(SiteDecision, AtEqualCountsATieGoesToTheLowerTrainingCriterion) {
  const std::vector<double> a = errors(1.0, 0.6, 5), b = errors(1.0, 0.6, 6);
  const SiteDecision d =
      decide_site({{a, 1, ModelSite::all_legs, -100.0}, {b, 1, ModelSite::geometry, -130.0}}, 2.0, 0.005);
  EXPECT_TRUE(d.tie);
  EXPECT_EQ(d.winner, 1);
  EXPECT_FALSE(d.sites_distinguishable);
  const SiteDecision swapped =
      decide_site({{a, 1, ModelSite::all_legs, -130.0}, {b, 1, ModelSite::geometry, -100.0}}, 2.0, 0.005);
  EXPECT_EQ(swapped.winner, 0);
}

// A candidate's constant reads as a quantity ("lead 25 mm"), never as a raw key ("lead_mm 25"):
// the text reaches the report, the JSON and the page as it is.
TEST(EffectSelection, ACandidatesConstantReadsAsAQuantityWithItsUnit) {
  const auto lead = library_effect_with_constant("lead_periodic", 25.0, 0.1);
  ASSERT_NE(lead, nullptr);
  const std::string text = candidate_text(lead.get(), {1, 4});
  EXPECT_NE(text.find("(lead 25 mm)"), std::string::npos) << text;
  EXPECT_EQ(text.find("lead_mm"), std::string::npos) << text;
  EXPECT_EQ(quantity_text("time_constant_s", 1800.0), "time constant 1800 s");
  EXPECT_EQ(quantity_text("centre_mm", 26.4812), "centre 26.48 mm");
  EXPECT_EQ(quantity_text("phase_deg", 43.3), "phase 43.3°");
  EXPECT_EQ(quantity_text("order", 3.0), "order 3");
}

namespace {

// One leg's joint drifting in proportion to `signal` (a synthesis signal: "accumulated_travel_mm",
// "t_h"), `size` per unit of it, on a recording without temp_C.
SelectionCase drifting_leg(const std::string& signal, double size, int leg, std::uint64_t seed) {
  ConcealedEffect c;
  c.effect = "joint_drift";
  c.site = SynthesisSite::leg;
  c.target = "joint_mm";
  c.legs = {leg};
  c.size = size;
  c.size_unit = "mm_per_unit";
  SignalFactor f;
  f.signal = signal;
  c.factors = {f};
  return SelectionCase({}, seed, 600, {c}, false);
}

// The kept model: the library's linear thermal growth in time on one leg.
SelectionResult kept_time_drift(SelectionCase& run, int leg) {
  const PhysicsEffect* growth = find_physics_effect("thermal_growth");
  SelectionResult r;
  r.terms = {{growth, leg}};
  r.fit = fit_calibration(run.problem, r.terms, run.training, run.geometry.model);
  r.heldout = evaluate_model(run.problem, r.fit.model, run.heldout);
  SelectionStep step;
  step.effect = growth;
  step.legs = {leg};
  step.accepted = true;
  r.steps.push_back(step);
  return r;
}

}  // namespace

TEST(EffectSelection, SignalToldIsThePairedDecisionBetweenTwoSignals) {
  // Readings along two signals of one leg: the better by rival_min_heldout_z paired standard
  // errors and 0.5 % of the RMS wins either way, anything less is a tie.
  std::vector<double> library(100), better(100), tied(100);
  for (int k = 0; k < 100; ++k) {
    library[k] = 1.0 + 0.1 * (k % 7);
    better[k] = library[k] - 0.2 - 0.01 * (k % 3);     // better at every stop
    tied[k] = library[k] + (k % 2 ? 0.05 : -0.05);  // better at half the stops, worse at the others
  }
  const SelectionOptions o;
  EXPECT_EQ(signal_told(errors(library), 0.0, errors(better), 0.0, o), 1);
  EXPECT_EQ(signal_told(errors(better), 0.0, errors(library), 0.0, o), -1);
  EXPECT_EQ(signal_told(errors(library), 0.0, errors(tied), 0.0, o), 0);
  // Better at every stop, by 0.2 % of the RMS only: a tie however large its paired z.
  std::vector<double> slightly(100);
  for (int k = 0; k < 100; ++k) slightly[k] = library[k] * 0.996;
  EXPECT_GT(heldout_paired_z(library, slightly), 10.0);
  EXPECT_EQ(signal_told(errors(library), 0.0, errors(slightly), 0.0, o), 0);
  // Better on the held-out stops, worse on the training stops by more than min_bic_decrease: the
  // evidence conflicts, a tie; within it, the held-out stops decide.
  EXPECT_EQ(signal_told(errors(library), -100.0, errors(better), -100.0 + o.min_bic_decrease + 1.0, o), 0);
  EXPECT_EQ(signal_told(errors(library), -100.0, errors(better), -100.0 + o.min_bic_decrease - 1.0, o), 1);
  EXPECT_EQ(signal_told(errors(better), -100.0 + o.min_bic_decrease + 1.0, errors(library), -100.0, o), 0);
}

TEST(EffectSelection, AReadingAlongTheLegsUsageTakesTheFindingFromALibraryTimeDrift) {
  // The joint of leg 3 drifts with its accumulated travel (20 um per metre run), read by the
  // library's linear thermal growth in time: the reading along the accumulated travel predicts the
  // held-out stops better by more than the paired uncertainty and takes the finding.
  SelectionCase run = drifting_leg("accumulated_travel_mm", -2e-5, 2, 71);
  SelectionResult r = kept_time_drift(run, 2);
  const std::vector<RivalReading> decided =
      decide_rival_readings(run.problem, r, physics_effect_library(), run.training, run.heldout, SelectionOptions{});
  ASSERT_EQ(decided.size(), 1u);
  EXPECT_EQ(std::string(decided[0].kept->name()), "leg_drift_with_accumulated_travel_mm") << decided[0].evidence;
  EXPECT_FALSE(decided[0].kept->library());
  EXPECT_EQ(decided[0].runner_up, "thermal_growth on leg 3");
  ASSERT_EQ(r.terms.size(), 1u);
  EXPECT_EQ(r.terms[0].effect, decided[0].kept);
  EXPECT_EQ(r.terms[0].leg, 2);
}

TEST(EffectSelection, ALibraryTimeDriftThatEarnsItsPlaceAgainstTheLegsUsageStays) {
  // The joint of leg 3 drifts with time (the library's thermal growth without temp_C): time
  // predicts the held-out stops better than the leg's accumulated travel, the label stays and no
  // tie is reported.
  SelectionCase run = drifting_leg("t_h", 0.02, 2, 72);
  SelectionResult r = kept_time_drift(run, 2);
  const std::vector<RivalReading> decided =
      decide_rival_readings(run.problem, r, physics_effect_library(), run.training, run.heldout, SelectionOptions{});
  ASSERT_EQ(decided.size(), 1u);
  EXPECT_EQ(decided[0].kept, find_physics_effect("thermal_growth")) << decided[0].evidence;
  EXPECT_EQ(decided[0].evidence.find("tie between signals"), std::string::npos) << decided[0].evidence;
  ASSERT_EQ(r.terms.size(), 1u);
  EXPECT_EQ(r.terms[0].effect, find_physics_effect("thermal_growth"));
}

TEST(EffectSelection, ALibraryTimeDriftTheLegsUsageReadsAsWellIsCalledATie) {
  // A small drift of leg 3 in time: the reading along the accumulated travel predicts the held-out
  // stops better by 3.2 paired standard errors but by 0.1 % of the RMS (at this seed), which the
  // stops of a drift too small to tell do by chance. The library name stays, and the evidence says
  // that the signals are not told apart, the reading along the accumulated travel its runner-up.
  SelectionCase run = drifting_leg("t_h", 0.002, 2, 71);
  SelectionResult r = kept_time_drift(run, 2);
  const std::vector<RivalReading> decided =
      decide_rival_readings(run.problem, r, physics_effect_library(), run.training, run.heldout, SelectionOptions{});
  ASSERT_EQ(decided.size(), 1u);
  EXPECT_EQ(decided[0].kept, find_physics_effect("thermal_growth"));
  EXPECT_NE(decided[0].evidence.find("tie between signals"), std::string::npos) << decided[0].evidence;
  EXPECT_EQ(decided[0].runner_up, "leg_drift_with_accumulated_travel_mm on leg 3");
}


namespace {

// A discovered per-leg reading of a drift in time: dq_i = c_i * t (h).
class DiscoveredLegDrift final : public PhysicsEffect {
 public:
  const char* name() const override { return "leg_drift_in_time"; }
  bool library() const override { return false; }
  int parameters_per_leg() const override { return 1; }
  bool applicable(const EffectSignals&, std::string*) const override { return true; }
  void basis(const EffectSignals& s, int stop, int, double* b) const override { b[0] = (s.time_s[stop] - s.time_s[0]) / 3600.0; }
  std::vector<std::string> coefficient_names(const EffectSignals&) const override { return {"drift_mm_per_h"}; }
  std::string signal_name(const EffectSignals&) const override { return "t_s"; }
  double signal(const EffectSignals& s, int stop, int) const override { return s.time_s[stop]; }
  std::string signal_family(const EffectSignals&) const override { return "time"; }
  std::string physics(const EffectSignals&) const override { return "a leg drifting in time"; }
  std::string evidence_phrase(const EffectSignals&, int) const override { return "drifts in time"; }
};

// A discovered reading of the instrument's frame drifting in time: d(x, y, z) = (a, b, c) * t (h).
class DiscoveredFrameDrift final : public PhysicsEffect {
 public:
  const char* name() const override { return "frame_drift_in_time"; }
  bool library() const override { return false; }
  ModelSite site() const override { return ModelSite::measurement; }
  int parameters_per_leg() const override { return 3; }
  bool applicable(const EffectSignals&, std::string*) const override { return true; }
  void basis(const EffectSignals&, int, int, double* b) const override { b[0] = b[1] = b[2] = 0.0; }
  void pose_basis(const EffectSignals& s, int stop, const ParameterJacobian&, double* a) const override {
    for (int k = 0; k < 18; ++k) a[k] = 0.0;
    for (int c = 0; c < 3; ++c) a[6 * c + c] = (s.time_s[stop] - s.time_s[0]) / 3600.0;
  }
  std::vector<std::string> coefficient_names(const EffectSignals&) const override {
    return {"frame_x_mm_per_h", "frame_y_mm_per_h", "frame_z_mm_per_h"};
  }
  std::string signal_name(const EffectSignals&) const override { return "t_s"; }
  double signal(const EffectSignals& s, int stop, int) const override { return s.time_s[stop]; }
  std::string signal_family(const EffectSignals&) const override { return "time"; }
  std::string physics(const EffectSignals&) const override { return "the instrument's frame drifting in time"; }
  std::string evidence_phrase(const EffectSignals&, int) const override { return "the frame drifts in time"; }
};

ConcealedEffect drift_in_time(SynthesisSite site, const std::string& target, std::vector<int> legs, double size) {
  ConcealedEffect c;
  c.effect = "drift";
  c.site = site;
  c.target = target;
  c.legs = std::move(legs);
  c.size = size;
  c.size_unit = "mm_per_h";
  SignalFactor f;
  f.signal = "t_h";
  c.factors = {f};
  return c;
}

}  // namespace

TEST(EffectSelection, PerLegTermsOfAFrameDriftGiveWayToTheFrameAndTheLibraryEffectReadInsideThem) {
  // The instrument's frame drifts along y (20 um per hour) and leg 2's screw grows with the
  // temperature: a per-leg drift in time on every leg reads both. One frame reading with the
  // library thermal growth on leg 2 beside it predicts the held-out stops as well or better with
  // fewer parameters and takes their place.
  SelectionCase run({{"thermal_growth", {1}, 0.004}}, 45, 600,
                    {drift_in_time(SynthesisSite::measurement, "frame_y_mm", {}, 0.02)});
  const DiscoveredLegDrift per_leg;
  const DiscoveredFrameDrift frame;
  SelectionResult r = kept_on_legs(run, {{&per_leg, 0}, {&per_leg, 1}, {&per_leg, 2}, {&per_leg, 3}, {&per_leg, 4}, {&per_leg, 5}});
  std::vector<const PhysicsEffect*> candidates = physics_effect_library();
  candidates.push_back(&per_leg);
  candidates.push_back(&frame);
  const std::vector<RivalReading> decided =
      decide_leg_terms_as_one_reading(run.problem, r, candidates, run.training, run.heldout, SelectionOptions{});
  ASSERT_FALSE(decided.empty());
  std::set<std::pair<std::string, int>> terms;
  for (const EffectTerm& t : r.terms) terms.insert({t.effect->name(), t.leg});
  const std::set<std::pair<std::string, int>> expected = {{"frame_drift_in_time", -1}, {"thermal_growth", 1}};
  EXPECT_EQ(terms, expected) << decided[0].evidence;
  for (const RivalReading& d : decided) EXPECT_NE(d.runner_up.find("leg_drift_in_time on legs 1,2,3,4,5,6"), std::string::npos);
}

TEST(EffectSelection, PerLegTermsThatNoSharedReadingExplainsStay) {
  // Legs 1 and 4 drift in time on their own: no shared reading predicts the held-out stops as
  // well, and the per-leg terms stay.
  SelectionCase run({}, 45, 600,
                    {drift_in_time(SynthesisSite::leg, "joint_mm", {0}, 0.02), drift_in_time(SynthesisSite::leg, "joint_mm", {3}, -0.015)});
  const DiscoveredLegDrift per_leg;
  const DiscoveredFrameDrift frame;
  SelectionResult r = kept_on_legs(run, {{&per_leg, 0}, {&per_leg, 3}});
  std::vector<const PhysicsEffect*> candidates = physics_effect_library();
  candidates.push_back(&per_leg);
  candidates.push_back(&frame);
  const std::vector<RivalReading> decided =
      decide_leg_terms_as_one_reading(run.problem, r, candidates, run.training, run.heldout, SelectionOptions{});
  EXPECT_TRUE(decided.empty());
  ASSERT_EQ(r.terms.size(), 2u);
  EXPECT_EQ(r.terms[0].effect, &per_leg);
  EXPECT_EQ(r.terms[1].effect, &per_leg);
}

namespace {

// The instrument's frame moving along x in proportion to the temperature rise (the floor under
// tracker and machine growing with the hall): d x_measured = size * (T - 20 C).
ConcealedEffect frame_with_temperature(double size_mm_per_K) {
  ConcealedEffect c;
  c.effect = "frame_with_temperature";
  c.site = SynthesisSite::measurement;
  c.target = "frame_x_mm";
  c.size = size_mm_per_K;
  c.size_unit = "mm_per_K";
  SignalFactor f;
  f.signal = "temperature_rise_K";
  c.factors = {f};
  return c;
}

}  // namespace

TEST(EffectSelection, ALibraryEffectOnSeveralLegsGivesWayToTheSharedReadingOfItsSignal) {
  // The frame moves along x with the temperature; the selection read it as thermal_growth on legs
  // 2, 5 and 6. The same series read at the instrument (the family rule of decide_shared_readings)
  // predicts the held-out stops better and takes the finding; the library effect is its runner-up.
  SelectionCase run({}, 46, 600, {frame_with_temperature(0.010)});
  const PhysicsEffect* thermal = find_physics_effect("thermal_growth");
  ASSERT_NE(thermal, nullptr);
  SelectionResult r = kept_on_legs(run, {{thermal, 1}, {thermal, 4}, {thermal, 5}});
  const std::vector<RivalReading> decided =
      decide_shared_readings(run.problem, r, physics_effect_library(), run.training, run.heldout, SelectionOptions{});
  ASSERT_EQ(decided.size(), 1u);
  EXPECT_EQ(std::string(decided[0].kept->name()), "thermal_growth_at_measurement") << decided[0].evidence;
  EXPECT_EQ(decided[0].runner_up, "thermal_growth on legs 2,5,6");
  ASSERT_EQ(r.terms.size(), 1u);
  EXPECT_EQ(r.terms[0].effect->site(), ModelSite::measurement);
  EXPECT_FALSE(r.terms[0].effect->library());
}

TEST(EffectSelection, ATrueLibraryEffectOnTwoLegsKeepsItsLabelAgainstTheSharedReadings) {
  // Legs 1 and 4 grow with the temperature: the shared readings of the temperature (the series at
  // the instrument, every leg, the bars) predict the held-out stops worse, and the label stays.
  SelectionCase run({{"thermal_growth", {0, 3}, 0.004}}, 47);
  const PhysicsEffect* thermal = find_physics_effect("thermal_growth");
  SelectionResult r = kept_on_legs(run, {{thermal, 0}, {thermal, 3}});
  const std::vector<RivalReading> decided =
      decide_shared_readings(run.problem, r, physics_effect_library(), run.training, run.heldout, SelectionOptions{});
  for (const RivalReading& d : decided) EXPECT_EQ(d.kept, thermal) << d.evidence;
  ASSERT_EQ(r.terms.size(), 2u);
  EXPECT_EQ(r.terms[0].effect, thermal);
  EXPECT_EQ(r.terms[1].effect, thermal);
}

TEST(EffectSelection, ALibraryBacklashOnTwoLegsHasNoSharedSeriesAndStays) {
  // Backlash follows each leg's own direction of travel: no one series to read at a shared site,
  // and no shared candidate of its family in the library: nothing is decided.
  SelectionCase run({{"backlash", {1, 4}, 0.006}}, 48);
  const PhysicsEffect* backlash = find_physics_effect("backlash");
  SelectionResult r = kept_on_legs(run, {{backlash, 1}, {backlash, 4}});
  EXPECT_TRUE(leg_response_site_readings(*backlash, {1, 4}, run.signals).empty());
  const std::vector<RivalReading> decided =
      decide_shared_readings(run.problem, r, physics_effect_library(), run.training, run.heldout, SelectionOptions{});
  EXPECT_TRUE(decided.empty());
  EXPECT_EQ(r.terms.size(), 2u);
}

namespace {

// A discovered reading of a leg's residual growing with the square of the time: c·(t/1 h)².
class DiscoveredTimeSquare final : public PhysicsEffect {
 public:
  const char* name() const override { return "time_square"; }
  bool library() const override { return false; }
  int parameters_per_leg() const override { return 1; }
  bool applicable(const EffectSignals& s, std::string* why) const override {
    if (s.time_s.empty() && why) *why = "no t_s column";
    return !s.time_s.empty();
  }
  void basis(const EffectSignals& s, int stop, int, double* b) const override {
    const double t_h = s.time_s[stop] / 3600.0;
    b[0] = t_h * t_h;
  }
  std::vector<std::string> coefficient_names(const EffectSignals&) const override { return {"c_mm_per_h2"}; }
  std::string signal_name(const EffectSignals&) const override { return "t_s"; }
  double signal(const EffectSignals& s, int stop, int) const override { return s.time_s[stop]; }
  std::string physics(const EffectSignals&) const override { return "a growth with the square of the time"; }
  std::string evidence_phrase(const EffectSignals&, int) const override { return "grows with the square of the time"; }
};

// The joint travel error on `leg`, c·(t/1 h)², hidden as an out-of-library effect.
ConcealedEffect time_square_on(int leg, double size_mm) {
  ConcealedEffect e;
  e.effect = "time_square";
  e.site = SynthesisSite::leg;
  e.legs = {leg};
  e.size = size_mm;
  e.size_unit = "mm";
  e.factors = {{"t_h", SignalForm::square}};
  return e;
}

double mean_coefficient(const SelectionResult& r, const PhysicsEffect* effect) {
  double sum = 0.0;
  int count = 0;
  for (size_t t = 0; t < r.terms.size(); ++t) {
    if (r.terms[t].effect != effect) continue;
    sum += r.fit.model.coefficients[r.fit.model.first_coefficient(t)];
    ++count;
  }
  return count ? sum / count : std::numeric_limits<double>::quiet_NaN();
}

}  // namespace

TEST(EffectSelection, FinalJointPassDropsALegALibraryEffectOwesToADiscoveredTermAndCorrectsItsSize) {
  // thermal_growth hidden on leg 1; on leg 6 a travel error (read by a discovered term) and a
  // growth with the square of the time, which thermal_growth on leg 6 reads in part. Kept as
  // thermal_growth on legs 1 and 6 beside the discovered travel term, the library effect's size
  // (the mean over its legs) is far from the truth. The final pass reads leg 6's remaining
  // residual with the discovered time-square form in thermal_growth's place, and thermal_growth
  // is left on leg 1 with its size refitted.
  constexpr double kGrowth = 0.004;
  SelectionCase run({{"thermal_growth", {0}, kGrowth}, {"lead_scale", {5}, 4e-4}}, 50, 600, {time_square_on(5, 0.004)});
  const PhysicsEffect* thermal = find_physics_effect("thermal_growth");
  const DiscoveredTravelReading travel(0);
  const DiscoveredTimeSquare square;
  SelectionResult r = kept_on_legs(run, {{&travel, 5}, {thermal, 0}, {thermal, 5}});
  const double size_before = mean_coefficient(r, thermal);
  std::vector<const PhysicsEffect*> candidates = physics_effect_library();
  candidates.push_back(&travel);
  candidates.push_back(&square);
  const std::vector<SelectionStep> steps =
      final_joint_pass(run.problem, r, candidates, run.training, run.heldout, SelectionOptions{});
  ASSERT_FALSE(steps.empty());
  EXPECT_EQ(steps[0].effect, thermal);
  EXPECT_EQ(steps[0].legs, std::vector<int>({5}));
  EXPECT_NE(steps[0].reason.find("leg 6 removed in the final joint pass"), std::string::npos) << steps[0].reason;
  std::set<std::pair<std::string, int>> terms;
  for (const EffectTerm& t : r.terms) terms.insert({t.effect->name(), t.leg});
  EXPECT_EQ(terms, (std::set<std::pair<std::string, int>>{{"thermal_growth", 0}, {"travel_in_proportion", 5}, {"time_square", 5}}));
  const double size_after = mean_coefficient(r, thermal);
  EXPECT_GT(std::abs(size_before - kGrowth), 0.2 * kGrowth) << size_before;
  EXPECT_LT(std::abs(size_after - kGrowth), 0.1 * kGrowth) << size_after;
}

TEST(EffectSelection, FinalJointPassKeepsATrueTwoLegLibraryEffectBesideADiscoveredTerm) {
  // thermal_growth hidden on legs 1 and 6 and a travel error on leg 6 read by a discovered term:
  // both of the library effect's legs earn their place by the selection's rule, and no discovered
  // reading of leg 6 (the time-square form among the candidates) predicts the held-out stops
  // better in its place: the model is left as it is.
  constexpr double kGrowth = 0.004;
  SelectionCase run({{"thermal_growth", {0, 5}, kGrowth}, {"lead_scale", {5}, 4e-4}}, 51);
  const PhysicsEffect* thermal = find_physics_effect("thermal_growth");
  const DiscoveredTravelReading travel(0);
  const DiscoveredTimeSquare square;
  SelectionResult r = kept_on_legs(run, {{&travel, 5}, {thermal, 0}, {thermal, 5}});
  std::vector<const PhysicsEffect*> candidates = physics_effect_library();
  candidates.push_back(&travel);
  candidates.push_back(&square);
  const std::vector<SelectionStep> steps =
      final_joint_pass(run.problem, r, candidates, run.training, run.heldout, SelectionOptions{});
  EXPECT_TRUE(steps.empty()) << (steps.empty() ? "" : steps[0].reason);
  ASSERT_EQ(r.terms.size(), 3u);
  EXPECT_LT(std::abs(mean_coefficient(r, thermal) - kGrowth), 0.1 * kGrowth);
}

TEST(EffectSelection, FinalJointPassLeavesAModelWithoutDiscoveredTermsAlone) {
  // Only library effects: the selection decided their legs with every term it knew of; the pass
  // does not run (not even for a leg that would not earn its place).
  SelectionCase run({{"thermal_growth", {0}, 0.004}}, 52);
  const PhysicsEffect* thermal = find_physics_effect("thermal_growth");
  SelectionResult r = kept_on_legs(run, {{thermal, 0}, {thermal, 3}});
  const std::vector<SelectionStep> steps =
      final_joint_pass(run.problem, r, physics_effect_library(), run.training, run.heldout, SelectionOptions{});
  EXPECT_TRUE(steps.empty());
  EXPECT_EQ(r.terms.size(), 2u);
}

namespace {

// A discovered per-leg reading of c_i·q_i (one coefficient on each leg, each leg its own travel).
class DiscoveredLegTravel final : public PhysicsEffect {
 public:
  const char* name() const override { return "leg_travel_in_proportion"; }
  bool library() const override { return false; }
  int parameters_per_leg() const override { return 1; }
  bool applicable(const EffectSignals&, std::string*) const override { return true; }
  void basis(const EffectSignals& s, int stop, int leg, double* b) const override { b[0] = s.q_mm[stop][leg]; }
  std::vector<std::string> coefficient_names(const EffectSignals&) const override { return {"scale_mm_per_mm"}; }
  std::string signal_name(const EffectSignals&) const override { return "q_mm"; }
  double signal(const EffectSignals& s, int stop, int leg) const override { return s.q_mm[stop][leg]; }
  std::string physics(const EffectSignals&) const override { return "a travel error of one leg"; }
  std::string evidence_phrase(const EffectSignals&, int) const override { return "grows with the leg's travel"; }
};

}  // namespace

TEST(EffectSelection, ADiscoveredPerLegTermWithAlikeCoefficientsOnEveryLegCollapsesIntoOneCommonEffect) {
  // The same c·q_i on all six legs, kept as a discovered per-leg term on legs 1-6: its basis with
  // one coefficient shared by the legs predicts the held-out stops as well with 1 coefficient
  // instead of 6 and takes the finding. On vertical axes the joints' c·q_i and the bars' lengths
  // changing by c·q_i (the geometric explanation) are nearly one field: this recording does not
  // tell them apart, and the finding says so, naming the other as its runner-up.
  SelectionCase run({{"lead_scale", {0, 1, 2, 3, 4, 5}, 4e-4}}, 44);
  const DiscoveredLegTravel per_leg;
  SelectionResult r = kept_on_legs(run, {{&per_leg, 0}, {&per_leg, 1}, {&per_leg, 2}, {&per_leg, 3}, {&per_leg, 4}, {&per_leg, 5}});
  const std::vector<RivalReading> decided =
      decide_shared_readings(run.problem, r, physics_effect_library(), run.training, run.heldout, SelectionOptions{});
  ASSERT_EQ(decided.size(), 1u);
  const std::set<std::string> shared{"common_leg_travel_in_proportion", "leg_travel_in_proportion_read_at_bar_lengths"};
  EXPECT_EQ(shared.count(decided[0].kept->name()), 1u) << decided[0].evidence;
  EXPECT_NE(decided[0].runner_up.find(decided[0].kept->site() == ModelSite::all_legs ? "read_at_bar_lengths" : "common_"),
            std::string::npos)
      << decided[0].runner_up;
  EXPECT_FALSE(decided[0].site_distinguishable);
  EXPECT_NE(decided[0].evidence.find("1 against 1 coefficients"), std::string::npos) << decided[0].evidence;
  ASSERT_EQ(r.terms.size(), 1u);
  EXPECT_EQ(r.terms[0].leg, -1);
  EXPECT_NE(r.terms[0].effect->site(), ModelSite::leg);
}

TEST(EffectSelection, ADiscoveredPerLegTermWithUnlikeCoefficientsIsNotCollapsed) {
  // c·q hidden on legs 1 and 2 only, the discovered term kept on legs 1-4: not alike, nothing is
  // decided (a discovered term is weighed only by the alike rule).
  SelectionCase run({{"lead_scale", {0, 1}, 4e-4}}, 45);
  const DiscoveredLegTravel per_leg;
  SelectionResult r = kept_on_legs(run, {{&per_leg, 0}, {&per_leg, 1}, {&per_leg, 2}, {&per_leg, 3}});
  const std::vector<RivalReading> decided =
      decide_shared_readings(run.problem, r, physics_effect_library(), run.training, run.heldout, SelectionOptions{});
  EXPECT_TRUE(decided.empty());
  EXPECT_EQ(r.terms.size(), 4u);
}

TEST(EffectSelection, AnImplausibleLibraryReadingDoesNotKeepItsNameByTheTieRule) {
  // The frame moves along x with the temperature (2 um/K), kept as thermal_growth on legs 1 and 6:
  // leg 1's screw would shrink as it warms. The frame's reading ties with it on the held-out stops
  // with one parameter more, which the tie rule alone would give to the library effect; an
  // implausible library reading does not keep its name that way, and the plausible shared reading
  // takes the finding, the library effect its runner-up.
  SelectionCase run({}, 46, 600, {frame_with_temperature(0.002)});
  const PhysicsEffect* thermal = find_physics_effect("thermal_growth");
  SelectionResult r = kept_on_legs(run, {{thermal, 0}, {thermal, 5}});
  ASSERT_LT(r.fit.model.coefficients[0], 0.0);
  ASSERT_FALSE(thermal->implausibility(run.signals, r.fit.model.coefficients.data()).empty());
  const std::vector<RivalReading> decided =
      decide_shared_readings(run.problem, r, physics_effect_library(), run.training, run.heldout, SelectionOptions{});
  ASSERT_EQ(decided.size(), 1u);
  EXPECT_EQ(std::string(decided[0].kept->name()), "thermal_growth_at_measurement") << decided[0].evidence;
  EXPECT_EQ(decided[0].runner_up, "thermal_growth on legs 1,6");
  EXPECT_NE(decided[0].evidence.find("a tie with the library reading, whose fitted coefficients are implausible"),
            std::string::npos)
      << decided[0].evidence;
  ASSERT_EQ(r.terms.size(), 1u);
  EXPECT_EQ(r.terms[0].effect->site(), ModelSite::measurement);
}

// Round 13: the selection's rounds go on from a settled model (extend_selection).
TEST(EffectSelection, ExtendingASettledModelAddsTheEffectItStillLacks) {
  SelectionCase run({{"backlash", {0}, 0.02}, {"compliance", {3}, 4e-4}}, 5, 800);
  SelectionOptions one;
  one.max_effects = 1;
  SelectionResult r = run.select(one);
  ASSERT_EQ(distinct_effects(r.terms).size(), 1u);
  const std::string first = distinct_effects(r.terms).front()->name();
  const double before = r.heldout.position_rms_mm;
  SelectionOptions two;
  two.max_effects = 2;
  EXPECT_EQ(extend_selection(run.problem, r, {}, run.training, run.heldout, two), 1);
  const std::vector<const PhysicsEffect*> kept = distinct_effects(r.terms);
  ASSERT_EQ(kept.size(), 2u);
  EXPECT_EQ(kept.front()->name(), first);  // the kept effect is not screened again
  std::set<std::string> names = {kept[0]->name(), kept[1]->name()};
  EXPECT_EQ(names, (std::set<std::string>{"backlash", "compliance"}));
  EXPECT_LT(r.heldout.position_rms_mm, 0.8 * before);
  // No round left: nothing more is tried.
  const size_t steps = r.steps.size();
  EXPECT_EQ(extend_selection(run.problem, r, {}, run.training, run.heldout, two), 0);
  EXPECT_EQ(r.steps.size(), steps);
}

// Round 13: a kept effect's constant is decided again once the others exist (redecide_kept_constants).
SelectionResult kept_lead_at(SelectionCase& run, double lead_mm, std::vector<int> legs) {
  const std::shared_ptr<const PhysicsEffect> lead = find_physics_effect("lead_periodic")->with_constant(lead_mm, 0.0);
  SelectionResult r;
  r.owned.push_back(lead);
  for (int leg : legs) r.terms.push_back({lead.get(), leg});
  r.fit = fit_calibration(run.problem, r.terms, run.training, run.geometry.model);
  r.heldout = evaluate_model(run.problem, r.fit.model, run.heldout);
  return r;
}

TEST(EffectSelection, AKeptConstantChosenWrongIsDecidedAgainOnItsLegs) {
  SelectionCase run({{"lead_periodic", {2}, 0.008}}, 41, 700);
  SelectionResult r = kept_lead_at(run, 10.6, {2, 4});  // 6 % long, on an extra leg
  const double before = r.heldout.position_rms_mm;
  int scans = 0;
  EXPECT_EQ(redecide_kept_constants(run.problem, r, {}, run.training, run.heldout, SelectionOptions{},
                                    [&scans](const CalibratedModel&) { ++scans; }),
            1);
  EXPECT_EQ(scans, 2);  // the model without it, then the final model
  ASSERT_EQ(distinct_effects(r.terms).size(), 1u);
  EXPECT_STREQ(r.terms.front().effect->name(), "lead_periodic");
  // At the declared lead the library effect itself (its constant the nominal one) is the reading.
  const PhysicsEffect* lead = r.terms.front().effect;
  EXPECT_NEAR(lead->constant() > 0.0 ? lead->constant() : lead->nominal_constant(run.signals), 10.0, 0.1);
  std::vector<int> legs;
  for (const EffectTerm& t : r.terms) legs.push_back(t.leg);
  EXPECT_EQ(legs, (std::vector<int>{2}));
  EXPECT_LT(r.heldout.position_rms_mm, 0.8 * before);
  ASSERT_FALSE(r.steps.empty());
  EXPECT_TRUE(r.steps.back().accepted);
  EXPECT_NE(r.steps.back().reason.find("decided again"), std::string::npos) << r.steps.back().reason;
}

TEST(EffectSelection, AKeptConstantChosenRightStays) {
  SelectionCase run({{"lead_periodic", {2}, 0.008}}, 41, 700);
  SelectionResult r = kept_lead_at(run, 10.0, {2});
  const PhysicsEffect* kept = r.terms.front().effect;
  EXPECT_EQ(redecide_kept_constants(run.problem, r, {}, run.training, run.heldout, SelectionOptions{}), 0);
  ASSERT_EQ(r.terms.size(), 1u);
  EXPECT_EQ(r.terms.front().effect, kept);
  EXPECT_TRUE(r.steps.empty());
}
