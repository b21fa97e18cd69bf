// Responses in time that start at an onset inside the recording: the pre-scan over (t0, τ) and
// the onset families found by the diagnosis with their constants and 1σ.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "hexaglide/diagnosis/diagnosis.hpp"
#include "hexaglide/diagnosis/recording_synthesis.hpp"
#include "hexaglide/diagnosis/time_onset_families.hpp"
#include "hexaglide/study/paper_reference.hpp"

using namespace hexaglide;

namespace {

// Signals of 700 stops, 10 s apart, whose geometry residual is 4 µm noise plus `size` mm along
// `direction` times the shape from t0.
EffectSignals residual_with(OnsetShape shape, double t0_s, double tau_s, double size_mm, std::uint64_t seed) {
  EffectSignals s;
  const int n = 700;
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> noise(0.0, 0.004);
  const Vector3 direction = Vector3(0.3, -0.2, 1.0).normalized();
  for (int k = 0; k < n; ++k) {
    s.q_mm.push_back(JointVector::Zero());
    s.time_s.push_back(10.0 * k);
    Vector6 g = Vector6::Constant(std::numeric_limits<double>::quiet_NaN());
    const double r = onset_response(shape, s.time_s.back(), t0_s, tau_s, 3600.0);
    for (int c = 0; c < 3; ++c) g[c] = noise(rng) + size_mm * r * direction[c];
    s.geometry_residual.push_back(g);
  }
  return s;
}

void expect_scan_finds(OnsetShape shape, double t0_s, double tau_s, double size_mm) {
  const std::vector<OnsetCandidate> found = onset_candidates(residual_with(shape, t0_s, tau_s, size_mm, 7));
  ASSERT_EQ(found.size(), 1u) << to_string(shape);
  EXPECT_EQ(found[0].shape, shape) << to_string(found[0].shape);
  // Within the reach of the selection's t0 grid (±12 steps of 1/200 of the 6990 s run), which
  // places the onset: the pre-scan locates it beside the from-start reading it is made orthogonal to.
  EXPECT_NEAR(found[0].onset, t0_s, 12.0 * 6990.0 / 200.0);
  if (tau_s > 0.0) {
    EXPECT_GT(found[0].time_constant, tau_s / 2.1);
    EXPECT_LT(found[0].time_constant, tau_s * 2.1);
  }
  EXPECT_GT(found[0].excess, 25.0);
}

SynthesizedRecording concealing(const ConcealedEffect& e, std::uint64_t seed, int stops = 700) {
  SynthesisOptions o;
  o.stops = stops;
  o.seed = seed;
  o.geometric_errors = paper_tolerances(StudySource::combined);
  o.concealed = {e};
  return synthesize_recording(paper_prototype(), o);
}

SignalFactor factor(SignalForm form, double centre, double time_constant = 0.0) {
  SignalFactor f;
  f.signal = "t_s";
  f.form = form;
  // A step's onset is its threshold; the other forms start at their centre.
  if (form == SignalForm::step) f.threshold = centre;
  else f.centre = centre;
  f.time_constant = time_constant;
  return f;
}

const EffectFinding* onset_finding(const Diagnosis& d, const std::string& shape) {
  for (const EffectFinding& f : d.findings) {
    if (f.effect.find(shape + "_after_onset") != std::string::npos) return &f;
  }
  return nullptr;
}

const NamedValue* constant_named(const EffectFinding& f, const std::string& name) {
  for (const NamedValue& c : f.constants) {
    if (c.name == name) return &c;
  }
  return nullptr;
}

// The diagnosis of a concealed onset: the onset family of `shape` is found at `site`, alone, with
// t0 (and τ) within 2σ (each is within 1σ only about two times in three), and the verdict is explained.
void expect_found(const ConcealedEffect& e, std::uint64_t seed, const std::string& shape, ModelSite site, double t0_s,
                  double tau_s) {
  const Diagnosis d = diagnose(concealing(e, seed).recording, paper_prototype());
  const EffectFinding* f = onset_finding(d, shape);
  std::string found;
  for (const EffectFinding& g : d.findings) found += " " + g.effect;
  ASSERT_NE(f, nullptr) << "found:" << found << "; " << d.verdict.text;
  EXPECT_EQ(f->site, site) << f->effect;
  EXPECT_FALSE(f->library);
  EXPECT_EQ(d.findings.size(), 1u) << found;
  EXPECT_TRUE(d.verdict.explained) << d.verdict.text;
  const NamedValue* t0 = constant_named(*f, "onset_s");
  ASSERT_NE(t0, nullptr);
  EXPECT_LE(std::abs(t0->value - t0_s), 2.0 * t0->uncertainty) << t0->value << " ± " << t0->uncertainty;
  if (tau_s > 0.0) {
    const NamedValue* tau = constant_named(*f, "time_constant_s");
    ASSERT_NE(tau, nullptr);
    EXPECT_LE(std::abs(tau->value - tau_s), 2.0 * tau->uncertainty) << tau->value << " ± " << tau->uncertainty;
  }
  EXPECT_NE(f->physics.find("at t ≈"), std::string::npos) << f->physics;
}

}  // namespace

TEST(TimeOnset, ShapesAreZeroBeforeTheOnset) {
  for (OnsetShape s : {OnsetShape::rise, OnsetShape::decay, OnsetShape::step, OnsetShape::ramp}) {
    EXPECT_EQ(onset_response(s, 99.0, 100.0, 50.0, 3600.0), 0.0) << to_string(s);
  }
  EXPECT_NEAR(onset_response(OnsetShape::rise, 150.0, 100.0, 50.0, 3600.0), 1.0 - std::exp(-1.0), 1e-12);
  EXPECT_NEAR(onset_response(OnsetShape::decay, 150.0, 100.0, 50.0, 3600.0), std::exp(-1.0), 1e-12);
  EXPECT_EQ(onset_response(OnsetShape::step, 150.0, 100.0, 50.0, 3600.0), 1.0);
  EXPECT_NEAR(onset_response(OnsetShape::ramp, 1900.0, 100.0, 50.0, 3600.0), 0.5, 1e-12);
}

TEST(TimeOnset, ThePreScanFindsARiseFromItsOnset) { expect_scan_finds(OnsetShape::rise, 2500.0, 900.0, 0.012); }
TEST(TimeOnset, ThePreScanFindsADecayFromItsOnset) { expect_scan_finds(OnsetShape::decay, 3000.0, 700.0, 0.015); }
TEST(TimeOnset, ThePreScanFindsAStepAtItsOnset) { expect_scan_finds(OnsetShape::step, 4000.0, 0.0, 0.008); }
TEST(TimeOnset, ThePreScanFindsARampFromItsOnset) { expect_scan_finds(OnsetShape::ramp, 3500.0, 0.0, 0.010); }

TEST(TimeOnset, ThePreScanFindsNothingInNoiseNorInAResponseFromTheFirstStop) {
  for (std::uint64_t seed : {1u, 2u, 3u, 4u, 5u}) {
    EXPECT_TRUE(onset_candidates(residual_with(OnsetShape::rise, 0.0, 900.0, 0.0, seed)).empty()) << seed;
    // A warm-up from the first stop is the dictionary's from-start reading, not an onset.
    EXPECT_TRUE(onset_candidates(residual_with(OnsetShape::rise, -1.0, 1500.0, 0.020, seed)).empty()) << seed;
  }
}

TEST(TimeOnset, AWarmUpOfThePlatformFromASwitchOnIsFoundWithItsOnsetAndTimeConstant) {
  // A spindle on the platform switched on at t = 2000 s: its z grows by 25 µm, τ = 1200 s.
  ConcealedEffect e;
  e.effect = "spindle_warms_after_switch_on";
  e.site = SynthesisSite::platform;
  e.target = "z_mm";
  e.size = 0.025;
  e.factors = {factor(SignalForm::step, 2000.0), factor(SignalForm::saturating, 2000.0, 1200.0)};
  expect_found(e, 61, "rise", ModelSite::platform, 2000.0, 1200.0);
}

TEST(TimeOnset, AJumpThatRelaxesBackIsFoundAsADecayFromItsOnset) {
  // The instrument's stand is knocked at t = 3000 s: its frame jumps 30 µm in x and relaxes, τ = 3000 s.
  // A transient must still show in the held-out stops (the last 30 % in time) to be kept: 20 µm
  // with τ = 2500 s is found by the pre-scan and screened best, but its held-out z is 2.7 (< 3).
  ConcealedEffect e;
  e.effect = "instrument_knocked_and_relaxing";
  e.site = SynthesisSite::measurement;
  e.target = "frame_x_mm";
  e.size = 0.030;
  e.factors = {factor(SignalForm::step, 3000.0), factor(SignalForm::decay, 3000.0, 3000.0)};
  expect_found(e, 62, "decay", ModelSite::measurement, 3000.0, 3000.0);
}

TEST(TimeOnset, AStepOfThePlatformsTiltAtAnOnsetIsFound) {
  // A fixture on the platform is knocked at t = 2500 s: the platform sits tilted by 60 µrad about its
  // own x from then on. (A step of every joint is read as instrument_frame_step, the change point's
  // x, y, z step: on vertical axes both move the platform's z alike, and their fits tie.)
  ConcealedEffect e;
  e.effect = "fixture_knocked";
  e.site = SynthesisSite::platform;
  e.target = "rx_rad";
  e.size = 6e-5;
  e.factors = {factor(SignalForm::step, 2500.0)};
  expect_found(e, 63, "step", ModelSite::platform, 2500.0, 0.0);
}

TEST(TimeOnset, ADriftOfOneLegFromAnOnsetIsFoundAsARamp) {
  // Leg 3's motor enabled at t = 3000 s after a pause: its screw grows by 30 µm per hour from then on.
  ConcealedEffect e;
  e.effect = "screw_drifts_after_enable";
  e.site = SynthesisSite::leg;
  e.legs = {2};
  e.target = "joint_mm";
  e.size = 0.030 / 3600.0;
  SignalFactor t = factor(SignalForm::linear, 3000.0);
  e.factors = {factor(SignalForm::step, 3000.0), t};
  expect_found(e, 64, "ramp", ModelSite::leg, 3000.0, 0.0);
}
