// Diagnosis of effects the library does not assume: untold constants, other sites, discovery.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <map>

#include "hexaglide/diagnosis/diagnosis.hpp"
#include "hexaglide/diagnosis/discovery_dictionary.hpp"
#include "hexaglide/diagnosis/local_bases.hpp"
#include "hexaglide/diagnosis/recording_synthesis.hpp"
#include "hexaglide/study/paper_reference.hpp"

using namespace hexaglide;

namespace {

SynthesizedRecording machine(std::vector<HiddenEffect> effects, std::uint64_t seed, double lead_mm = 10.0) {
  SynthesisOptions o;
  o.stops = 800;
  o.seed = seed;
  o.geometric_errors = paper_tolerances(StudySource::combined);
  o.effects = std::move(effects);
  o.screw_lead_mm = lead_mm;
  return synthesize_recording(paper_prototype(), o);
}

bool any_library_finding(const Diagnosis& d) {
  for (const EffectFinding& f : d.findings) {
    if (f.library || find_physics_effect(f.effect)) return true;
  }
  return false;
}

bool names_family(const Diagnosis& d, const std::string& family) {
  for (size_t k = 0; k < d.verdict.signals.size() && k < 3; ++k) {
    if (d.verdict.signals[k].family == family) return true;
  }
  return false;
}

}  // namespace

TEST(Discovery, CleanRecordingIsExplainedAtTheNoiseFloor) {
  const SynthesizedRecording m = machine({}, 21);
  const Diagnosis d = diagnose(m.recording, paper_prototype());
  EXPECT_TRUE(d.findings.empty());
  EXPECT_TRUE(d.verdict.explained) << d.verdict.text;
  EXPECT_NE(d.verdict.text.find("explains the recording"), std::string::npos);
  EXPECT_EQ(d.noise_floor.method, "difference");
  EXPECT_NEAR(d.noise_floor.position_mm, 0.005, 0.001);
  EXPECT_FALSE(d.final_structure.structure_found());
  EXPECT_GT(d.dictionary_size, 10);
}

TEST(Discovery, DeclaredNoiseIsTheFloor) {
  const SynthesizedRecording m = machine({}, 22);
  DiagnosisOptions o;
  o.measurement_noise_mm = 0.005;
  const Diagnosis d = diagnose(m.recording, paper_prototype(), o);
  EXPECT_EQ(d.noise_floor.method, "declared");
  EXPECT_EQ(d.noise_floor.position_mm, 0.005);
  EXPECT_TRUE(d.verdict.explained) << d.verdict.text;
}

TEST(Discovery, FindsAScrewLeadItWasNotTold) {
  // The machine's screws have a 5 mm lead; the diagnosis is told nothing (it assumes 10 mm).
  const SynthesizedRecording m = machine({{"lead_periodic", {1}, 0.008}}, 23, 5.0);
  const Diagnosis d = diagnose(m.recording, paper_prototype());
  ASSERT_EQ(d.findings.size(), 1u) << d.verdict.text;
  const EffectFinding& f = d.findings[0];
  EXPECT_EQ(f.effect, "lead_periodic");
  EXPECT_TRUE(f.library);
  EXPECT_EQ(f.legs, std::vector<int>{1});
  EXPECT_NEAR(f.size, 0.008, 0.0016);
  ASSERT_EQ(f.constants.size(), 1u);
  EXPECT_EQ(f.constants[0].name, "lead_mm");
  EXPECT_NEAR(f.constants[0].value, 5.0, 0.01);
  EXPECT_GT(f.constants[0].uncertainty, 0.0);
  EXPECT_LT(f.constants[0].uncertainty, 0.01);
  EXPECT_LT(d.heldout_rms_mm.final_model, 1.5 * 0.005);
  EXPECT_TRUE(d.verdict.explained) << d.verdict.text;
}

TEST(Discovery, DiscoversAnInstrumentThatSettlesInTime) {
  // Out of the library, at the measurement site: the instrument's z reading creeps by 25 um with
  // a 20 min time constant. Added to the recording here, outside the synthesizer and the estimator.
  SynthesizedRecording m = machine({}, 24);
  for (size_t k = 0; k < m.recording.stops.size(); ++k) {
    const double t = m.recording.time_s[k] - m.recording.time_s[0];
    m.recording.stops[k].measured_pose[kZ] += 0.025 * (1.0 - std::exp(-t / 1200.0));
  }
  const Diagnosis d = diagnose(m.recording, paper_prototype());
  EXPECT_FALSE(any_library_finding(d)) << d.findings[0].effect;
  ASSERT_FALSE(d.findings.empty()) << d.verdict.text;
  EXPECT_FALSE(d.findings[0].library);
  EXPECT_FALSE(d.findings[0].formula.empty());
  EXPECT_FALSE(d.findings[0].runner_up.empty());
  EXPECT_LT(d.heldout_rms_mm.final_model, 1.5 * 0.005);
  EXPECT_TRUE(d.verdict.explained) << d.verdict.text;
}

TEST(Discovery, AnEffectNoTermCanModelIsCalledUnexplainedWithItsSignal) {
  // A round dent in the height at one place of the platform's x and y (a guide plate dented 8 mm
  // from home in x, 5 mm in y), 80 um deep, 12 mm wide: no library effect and no dictionary term
  // has this form (a bump along x or along y, harmonics of the pose and pose quadratics follow it
  // only in part). Until round 5 this test used a 24 mm ripple of x, which the pose harmonics now
  // model (ASineOfThePositionInTheInstrumentFrame...); until round 7 a dent along x alone, which
  // the bump along the pose now models (ADentAlongThePlatformsXIsABumpAlongThePoseX).
  SynthesizedRecording m = machine({}, 25);
  const Vector3 home = paper_prototype().home.position_B_mm;
  for (RecordedStop& s : m.recording.stops) {
    const double dx = (s.measured_pose[kX] - home.x() - 8.0) / 12.0, dy = (s.measured_pose[kY] - home.y() - 5.0) / 12.0;
    s.measured_pose[kZ] += 0.080 * std::exp(-(dx * dx + dy * dy));
  }
  const Diagnosis d = diagnose(m.recording, paper_prototype());
  EXPECT_FALSE(any_library_finding(d));
  EXPECT_GT(d.heldout_rms_mm.final_model, 1.5 * 0.005);
  EXPECT_FALSE(d.verdict.explained);
  EXPECT_EQ(d.verdict.text.find("explains the recording"), std::string::npos);
  EXPECT_TRUE(names_family(d, "pose")) << d.verdict.text;
  // A floor estimated from random stops absorbs part of what the model leaves (their neighbours
  // are far apart); with the instrument's noise declared, the excess is sized.
  DiagnosisOptions o;
  o.measurement_noise_mm = 0.005;
  const Diagnosis declared = diagnose(m.recording, paper_prototype(), o);
  EXPECT_FALSE(declared.verdict.explained);
  EXPECT_GT(declared.verdict.excess_rms_mm, 0.005) << declared.verdict.text;
  EXPECT_GT(declared.verdict.heldout_to_floor, 1.5);
}

TEST(Discovery, AProductOfTwoPoseHarmonicsIsNeverCalledExplainedAboveTheNoise) {
  // An "egg-crate" in the height: z reads 30 um·sin(2πx/P)·sin(2πy/P) more (a guide plate's
  // waviness in both directions). It changes faster than random stops' neighbours in the pose are
  // apart, so it inflates the floor (to about 1.9 × the noise), and no term of the dictionary is a
  // product of two harmonics, so about 2 × the noise remains. The verdict may say "explained" only
  // within 1.5 × the true noise: the held-out nearest-neighbour test of the pose pairs at 3 and 1
  // neighbours must see it. (Before it, all nine were called explained.)
  const double x_home = paper_prototype().home.position_B_mm.x();
  const double y_home = paper_prototype().home.position_B_mm.y();
  for (std::uint64_t seed : {61u, 62u, 63u}) {
    for (const double period_mm : {8.0, 12.0, 20.0}) {
      SynthesizedRecording m = machine({}, seed);
      for (RecordedStop& st : m.recording.stops) {
        st.measured_pose[kZ] += 0.030 * std::sin(2.0 * kPi * (st.measured_pose[kX] - x_home) / period_mm) *
                                std::sin(2.0 * kPi * (st.measured_pose[kY] - y_home) / period_mm);
      }
      const Diagnosis d = diagnose(m.recording, paper_prototype());
      if (d.heldout_rms_mm.final_model > 1.5 * 0.005) {
        EXPECT_FALSE(d.verdict.explained) << "seed " << seed << ", " << period_mm << " mm: " << d.verdict.text;
        EXPECT_TRUE(names_family(d, "pose")) << "seed " << seed << ", " << period_mm << " mm: " << d.verdict.text;
      }
    }
  }
}

TEST(Discovery, ARotationOnlyPlatformErrorIsJudgedByTheRotationAndDiscovered) {
  // The platform turns about y under the load (no position change): the rotation residual
  // carries it, so the verdict must read it and the selection must be able to keep a term for it.
  SynthesisOptions o;
  o.stops = 600;
  o.seed = 5;
  o.geometric_errors = paper_tolerances(StudySource::combined);
  ConcealedEffect e;
  e.effect = "platform_tilt_under_load";
  e.site = SynthesisSite::platform;
  e.target = "ry_rad";
  e.size = 1e-6;  // rad per N: 250 µrad at 250 N, 5 × the rotation noise
  e.size_unit = "rad_per_N";
  SignalFactor load;
  load.signal = "load_N";
  e.factors = {load};
  o.concealed = {e};
  const SynthesizedRecording r = synthesize_recording(paper_prototype(), o);
  DiagnosisOptions without_discovery;
  without_discovery.discover = false;
  const Diagnosis blind = diagnose(r.recording, paper_prototype(), without_discovery);
  // Without a term for it, the residual is unexplained, and the rotation series says why (a floor
  // estimated from random stops absorbs part of it, so the structure test decides).
  EXPECT_FALSE(blind.verdict.explained) << blind.verdict.text;
  bool rotation_signal = false;
  for (const StructureTest& t : blind.verdict.signals) rotation_signal = rotation_signal || (t.component >= 3 && t.family == "load");
  EXPECT_TRUE(rotation_signal) << blind.verdict.text;
  const Diagnosis d = diagnose(r.recording, paper_prototype());
  ASSERT_FALSE(d.findings.empty());
  EXPECT_EQ(d.findings.front().site, ModelSite::platform);
  EXPECT_FALSE(d.findings.front().library);
  EXPECT_LT(d.heldout_rms_deg.final_model, 1.25 * o.rotation_noise_rad * 180.0 / 3.14159265358979);
  EXPECT_TRUE(d.verdict.explained) << d.verdict.text;
}

TEST(Discovery, ShiftedRowsAreRealignedAndReportedAtTheMeasurementSite) {
  SynthesisOptions o;
  o.stops = 400;
  o.seed = 2;
  o.geometric_errors = paper_tolerances(StudySource::combined);
  ConcealedEffect e;
  e.effect = "row_shift";
  e.site = SynthesisSite::measurement;
  e.target = "row_shift";
  e.size = 1.0;
  SignalFactor step;
  step.signal = "stop_index";
  step.form = SignalForm::step;
  step.threshold = 150.0;
  e.factors = {step};
  o.concealed = {e};
  const Diagnosis d = diagnose(synthesize_recording(paper_prototype(), o).recording, paper_prototype());
  ASSERT_TRUE(d.row_shift.found) << d.row_shift.text;
  EXPECT_EQ(d.row_shift.shift_rows, 1);
  EXPECT_EQ(d.row_shift.from_stop, 150);
  ASSERT_FALSE(d.findings.empty());
  EXPECT_EQ(d.findings.front().effect, "row_misalignment");
  EXPECT_EQ(d.findings.front().site, ModelSite::measurement);
  EXPECT_LT(d.heldout_rms_mm.final_model, 1.25 * o.position_noise_mm);
}

namespace {

// A recording of 600 random stops hiding one concealed effect (5 µm, 5e-5 rad noise).
SynthesizedRecording concealing(const ConcealedEffect& e, std::uint64_t seed) {
  SynthesisOptions o;
  o.stops = 600;
  o.seed = seed;
  o.geometric_errors = paper_tolerances(StudySource::combined);
  o.concealed = {e};
  return synthesize_recording(paper_prototype(), o);
}

SignalFactor signal_factor(const std::string& signal, SignalForm form = SignalForm::linear) {
  SignalFactor f;
  f.signal = signal;
  f.form = form;
  return f;
}

// Every finding discovered (none a library effect) and at `site`, and the fit at the noise.
void expect_discovered_at(const Diagnosis& d, ModelSite site) {
  ASSERT_FALSE(d.findings.empty()) << d.verdict.text;
  for (const EffectFinding& f : d.findings) {
    EXPECT_FALSE(f.library) << f.effect;
    EXPECT_EQ(f.site, site) << f.effect << " at " << to_string(f.site);
    EXPECT_FALSE(f.runner_up.empty()) << f.effect;
  }
  EXPECT_LT(d.heldout_rms_mm.final_model, 1.5 * 0.005) << d.verdict.text;
}

}  // namespace

TEST(Discovery, TimePeriodsOfAResidualAreFoundByThePeriodogram) {
  std::vector<double> t;
  std::vector<Vector3> r;
  std::uint64_t z = 7;
  auto noise = [&z] {
    z = z * 6364136223846793005ULL + 1442695040888963407ULL;
    return (static_cast<double>(z >> 11) / 9007199254740992.0 - 0.5) * 0.01;
  };
  for (int k = 0; k < 500; ++k) {
    t.push_back(21.6 * k + 3.0 * std::sin(0.37 * k));  // uneven spacing
    r.push_back(Vector3(noise(), noise(), 0.02 * std::sin(2.0 * 3.14159265358979 * t.back() / 1300.0 + 0.4) + noise()));
  }
  const std::vector<double> periods = residual_time_periods(t, r, std::vector<bool>(t.size(), true), 2);
  ASSERT_EQ(periods.size(), 2u);
  EXPECT_NEAR(periods[0], 1300.0, 0.02 * 1300.0);
  EXPECT_TRUE(residual_time_periods(t, r, std::vector<bool>(t.size(), false)).empty());
}

TEST(Discovery, ADeadBandThatChangesAlongTheTravelIsNotCalledBacklash) {
  // Leg 3's lost motion at reversal grows linearly along its travel (36 µm at +45 mm, 0 at the
  // other end): a form of the direction family the library's constant backlash does not have.
  ConcealedEffect e;
  e.effect = "dead_band_growing_along_the_travel";
  e.site = SynthesisSite::leg;
  e.legs = {2};
  e.size = -4e-4;
  SignalFactor q = signal_factor("q_mm");
  q.centre = -45.0;
  e.factors = {signal_factor("direction"), q};
  const Diagnosis d = diagnose(concealing(e, 31).recording, paper_prototype());
  expect_discovered_at(d, ModelSite::leg);
  ASSERT_FALSE(d.findings.empty());
  EXPECT_EQ(d.findings.front().signal_family, "direction");
  EXPECT_EQ(d.findings.front().legs, std::vector<int>{2});
}

TEST(Discovery, APlatformPlayAgainstItsOwnMoveIsFoundAtThePlatform) {
  // The platform sits 15 µm against the direction of its last x move (play in its joints).
  ConcealedEffect e;
  e.effect = "platform_x_play";
  e.site = SynthesisSite::platform;
  e.target = "x_mm";
  e.size = -0.015;
  e.factors = {signal_factor("pose_move_x_mm", SignalForm::sign)};
  expect_discovered_at(diagnose(concealing(e, 32).recording, paper_prototype()), ModelSite::platform);
}

TEST(Discovery, AnInstrumentCycleInTimeIsFoundWithItsPeriod) {
  // The instrument's y reading swings by ±20 µm on a 20-minute cycle.
  ConcealedEffect e;
  e.effect = "instrument_cycle";
  e.site = SynthesisSite::measurement;
  e.target = "frame_y_mm";
  e.size = 0.020;
  SignalFactor s = signal_factor("t_s", SignalForm::sine);
  s.period = 1200.0;
  s.phase_rad = 1.0;
  e.factors = {s};
  const Diagnosis d = diagnose(concealing(e, 33).recording, paper_prototype());
  expect_discovered_at(d, ModelSite::measurement);
  ASSERT_FALSE(d.findings.empty());
  ASSERT_EQ(d.findings.front().constants.size(), 1u);
  EXPECT_EQ(d.findings.front().constants[0].name, "period_s");
  EXPECT_NEAR(d.findings.front().constants[0].value, 1200.0, 12.0);
}

TEST(Discovery, ATangentiallyBowedRailIsReadAsGeometryNotAsTheLegsTravel) {
  // Leg 5's guide bows sideways: its base anchor moves tangentially by 9e-5 mm/mm² · q². A
  // per-leg travel polynomial is the rival reading; the held-out stops decide.
  ConcealedEffect e;
  e.effect = "sideways_bowed_rail";
  e.site = SynthesisSite::geometry;
  e.target = "base_tangential_mm";
  e.legs = {4};
  e.size = 9e-5;
  e.factors = {signal_factor("q_mm", SignalForm::square)};
  const Diagnosis d = diagnose(concealing(e, 34).recording, paper_prototype());
  expect_discovered_at(d, ModelSite::geometry);
}

TEST(Discovery, OneCubicOfEveryScrewIsOneCommonTerm) {
  ConcealedEffect e;
  e.effect = "common_cubic_lead";
  e.site = SynthesisSite::all_legs;
  e.size = 3e-7;
  e.factors = {signal_factor("q_mm", SignalForm::cube)};
  expect_discovered_at(diagnose(concealing(e, 35).recording, paper_prototype()), ModelSite::all_legs);
}

TEST(Discovery, ChangePointsOfAResidualAreFoundByCumulativeSums) {
  std::vector<Vector3> r;
  std::uint64_t z = 11;
  auto noise = [&z] {
    z = z * 6364136223846793005ULL + 1442695040888963407ULL;
    return (static_cast<double>(z >> 11) / 9007199254740992.0 - 0.5) * 0.01;
  };
  for (int k = 0; k < 600; ++k) r.push_back(Vector3(noise() + (k >= 217 ? 0.006 : 0.0), noise(), noise()));
  std::vector<bool> valid(r.size(), true);
  valid[100] = false;  // a stop left out does not shift the reported index
  const std::vector<int> breaks = residual_change_points(r, valid, 2);
  ASSERT_EQ(breaks.size(), 2u);
  EXPECT_NEAR(breaks[0], 217, 3);
  EXPECT_GE(std::abs(breaks[1] - breaks[0]), 59);  // the second at least n/10 stops away
  EXPECT_TRUE(residual_change_points(r, std::vector<bool>(r.size(), false)).empty());
}

TEST(Discovery, AnInstrumentZeroThatJumpsOnceIsFoundAtTheMeasurementWithItsBreakStop) {
  // The instrument's z zero jumps by 25 µm from stop 330 (0-based) on.
  ConcealedEffect e;
  e.effect = "instrument_zero_jump";
  e.site = SynthesisSite::measurement;
  e.target = "frame_z_mm";
  e.size = 0.025;
  SignalFactor s = signal_factor("stop_index", SignalForm::step);
  s.threshold = 330.0;
  e.factors = {s};
  const Diagnosis d = diagnose(concealing(e, 35).recording, paper_prototype());
  expect_discovered_at(d, ModelSite::measurement);
  ASSERT_FALSE(d.findings.empty());
  ASSERT_EQ(d.findings.front().constants.size(), 1u);
  EXPECT_EQ(d.findings.front().constants[0].name, "break_stop");
  EXPECT_NEAR(d.findings.front().constants[0].value, 330.0, 2.0);
  EXPECT_GT(d.findings.front().constants[0].uncertainty, 0.0);
  EXPECT_LT(d.findings.front().constants[0].uncertainty, 5.0);
}

TEST(Discovery, AJointThatSlipsOnceIsFoundOnItsLeg) {
  // Leg 4's coupling slips once at t = 3000 s: from then on its joint reads 12 µm more.
  ConcealedEffect e;
  e.effect = "coupling_slips_once";
  e.site = SynthesisSite::leg;
  e.legs = {3};
  e.size = 0.012;
  SignalFactor s = signal_factor("t_s", SignalForm::step);
  s.threshold = 3000.0;
  e.factors = {s};
  const Diagnosis d = diagnose(concealing(e, 36).recording, paper_prototype());
  expect_discovered_at(d, ModelSite::leg);
  ASSERT_FALSE(d.findings.empty());
  EXPECT_EQ(d.findings.front().effect, "leg_step_in_order");
  EXPECT_EQ(d.findings.front().legs, std::vector<int>{3});
}

TEST(Discovery, AProductOfDirectionAndLoadIsFoundAsAGeneratedProductNotAsBacklash) {
  // Leg 2 winds up against its motion in proportion to the payload: −5e-5 mm/N · direction · load_N
  // (friction that grows with the load; none without a payload). Not the library's backlash.
  ConcealedEffect e;
  e.effect = "friction_growing_with_load";
  e.site = SynthesisSite::leg;
  e.legs = {1};
  e.size = -5e-5;
  e.factors = {signal_factor("direction"), signal_factor("load_N")};
  const Diagnosis d = diagnose(concealing(e, 37).recording, paper_prototype());
  expect_discovered_at(d, ModelSite::leg);
  ASSERT_FALSE(d.findings.empty());
  EXPECT_EQ(d.findings.front().effect, "direction_times_load_N");
  EXPECT_EQ(d.findings.front().legs, std::vector<int>{1});
}

// Issue 12, round 5: harmonics of the pose and products with the pose.
namespace {

// n stops drawn uniformly in home ± (30 mm, 30 mm, 40 mm, 3°, 3°, 3°), a payload of 0..250 N, a
// stop every 6 s, a warm-up of 4 K; the residual is `effect` of the commanded offset from home,
// the load and the time, plus Gaussian noise (noise_mm in position, 5e-5 rad in rotation).
EffectSignals pose_signals(std::uint64_t seed, int n, double noise_mm,
                           const std::function<Vector6(const Vector6&, double, double)>& effect) {
  std::uint64_t z = seed * 0x9E3779B97F4A7C15ULL + 1;
  auto uniform = [&z] {
    z = z * 6364136223846793005ULL + 1442695040888963407ULL;
    return static_cast<double>(z >> 11) / 9007199254740992.0;
  };
  auto gauss = [&] { return std::sqrt(-2.0 * std::log(1.0 - uniform())) * std::cos(2.0 * kPi * uniform()); };
  const Pose home = paper_prototype().home;
  const Vector6 half = (Vector6() << 30.0, 30.0, 40.0, 0.0523598775598, 0.0523598775598, 0.0523598775598).finished();
  EffectSignals s;
  for (int k = 0; k < n; ++k) {
    Vector6 offset;
    for (int c = 0; c < 6; ++c) offset[c] = (2.0 * uniform() - 1.0) * half[c];
    const Vector6 pose = home.components() + offset;
    s.nominal_poses.push_back(Pose::from_euler(pose.head<3>(), pose.tail<3>()));
    s.q_mm.push_back(JointVector::Zero());
    s.time_s.push_back(6.0 * k);
    s.temperature_C.push_back(20.0 + 4.0 * (1.0 - std::exp(-6.0 * k / 1800.0)));
    s.load_N.push_back(250.0 * uniform());
    Vector6 r = effect(offset, s.load_N.back(), s.time_s.back());
    for (int c = 0; c < 6; ++c) r[c] += (c < 3 ? noise_mm : 5e-5) * gauss();
    s.geometry_residual.push_back(r);
  }
  return s;
}

std::vector<Vector6> commanded(const EffectSignals& s) {
  std::vector<Vector6> p;
  for (const Pose& x : s.nominal_poses) p.push_back(x.components());
  return p;
}

Vector6 nothing(const Vector6&, double, double) { return Vector6::Zero(); }

}  // namespace

TEST(Discovery, PosePeriodsOfAResidualAreFoundByThePeriodogram) {
  // x reads 12 µm · sin(2π·x/25 mm + 0.7) more (3 µm noise); z's residual is pure noise.
  const EffectSignals s = pose_signals(41, 600, 0.003, [](const Vector6& p, double, double) {
    Vector6 r = Vector6::Zero();
    r[0] = 0.012 * std::sin(2.0 * kPi * p[0] / 25.0 + 0.7);
    return r;
  });
  const std::vector<PosePeriod> periods = residual_pose_periods(commanded(s), s.geometry_residual);
  ASSERT_FALSE(periods.empty());
  EXPECT_EQ(periods[0].driver, 0);
  EXPECT_EQ(periods[0].target, 0);
  EXPECT_NEAR(periods[0].period, 25.0, 0.25);
  for (const PosePeriod& p : periods) EXPECT_EQ(p.target, 0) << "a period in component " << p.target;
  // Unmeasured everywhere: nothing to scan.
  std::vector<Vector6> unmeasured(s.geometry_residual.size(), Vector6::Constant(std::nan("")));
  EXPECT_TRUE(residual_pose_periods(commanded(s), unmeasured).empty());
}

TEST(Discovery, PureNoiseGivesNoPosePeriodAndNoPoseProduct) {
  // The scans' gates hold a false alarm rate of 1 % per recording each: on 20 recordings of pure
  // noise, at most one may raise a candidate.
  int periods = 0, products = 0;
  for (std::uint64_t seed = 1; seed <= 20; ++seed) {
    const EffectSignals s = pose_signals(100 + seed, 500, 0.005, nothing);
    periods += residual_pose_periods(commanded(s), s.geometry_residual).empty() ? 0 : 1;
    products += residual_pose_products(s, paper_prototype().home.components()).empty() ? 0 : 1;
  }
  EXPECT_LE(periods, 1);
  EXPECT_LE(products, 1);
}

TEST(Discovery, AProductOfThePoseAndTheLoadPassesThePreScreen) {
  // The platform's rx grows with the payload times its x reach: 4e-8 rad/(mm·N) (3e-4 rad at
  // 30 mm and 250 N).
  const EffectSignals s = pose_signals(42, 500, 0.005, [](const Vector6& p, double load, double) {
    Vector6 r = Vector6::Zero();
    r[3] = 4e-8 * p[0] * load;
    return r;
  });
  const std::vector<PoseProduct> kept = residual_pose_products(s, paper_prototype().home.components());
  ASSERT_FALSE(kept.empty());
  EXPECT_EQ(kept[0].target, 3);
  EXPECT_EQ(kept[0].pose_factor, 0);
  EXPECT_EQ(kept[0].factor, "load_N");
}

TEST(Discovery, ASineOfThePositionInTheInstrumentFrameIsFoundWithItsPeriodAndAmplitude) {
  // The instrument's x reads 15 µm · sin(2π·x/18 mm + φ) more (a distance meter's cyclic error),
  // φ drawn per seed. Over 8 seeds: found at the measurement site as a harmonic of x, amplitude
  // within 20 %, period within 3σ every time and within 1σ in at least 4 of 8 (68 % expected).
  int within_one_sigma = 0;
  for (std::uint64_t seed = 1; seed <= 8; ++seed) {
    ConcealedEffect e;
    e.effect = "tracker_cyclic_error";
    e.site = SynthesisSite::measurement;
    e.target = "frame_x_mm";
    e.size = 0.015;
    SignalFactor f = signal_factor("pose_x_mm", SignalForm::sine);
    f.period = 18.0;
    f.draw_phase = true;
    e.factors = {f};
    const Diagnosis d = diagnose(concealing(e, 50 + seed).recording, paper_prototype());
    expect_discovered_at(d, ModelSite::measurement);
    ASSERT_EQ(d.findings.size(), 1u) << "seed " << seed << ": " << d.verdict.text;
    const EffectFinding& found = d.findings[0];
    EXPECT_EQ(found.effect, "instrument_x_periodic_in_x");
    ASSERT_EQ(found.constants.size(), 1u);
    EXPECT_EQ(found.constants[0].name, "period_mm");
    const double sigma = found.constants[0].uncertainty;
    ASSERT_GT(sigma, 0.0);
    EXPECT_LT(std::abs(found.constants[0].value - 18.0), 3.0 * sigma) << "seed " << seed << ": " << found.constants[0].value << " ± " << sigma;
    within_one_sigma += std::abs(found.constants[0].value - 18.0) <= sigma ? 1 : 0;
    ASSERT_FALSE(found.parameters.empty());
    EXPECT_EQ(found.parameters[0][0].name, "amplitude_mm");
    EXPECT_NEAR(found.parameters[0][0].value, 0.015, 0.003) << "seed " << seed;
  }
  EXPECT_GE(within_one_sigma, 4);
}

TEST(Discovery, ARotationGrowingWithTheLoadAndTheReachIsAProductAtThePlatform) {
  // The platform's rx grows with the payload times its x reach, 4e-8 rad/(mm·N): a product of the
  // pose and the load, which neither gives alone.
  ConcealedEffect e;
  e.effect = "payload_moment_with_reach";
  e.site = SynthesisSite::platform;
  e.target = "rx_rad";
  e.size = 4e-8;
  e.factors = {signal_factor("pose_x_mm"), signal_factor("load_N")};
  const Diagnosis d = diagnose(concealing(e, 43).recording, paper_prototype());
  expect_discovered_at(d, ModelSite::platform);
  ASSERT_EQ(d.findings.size(), 1u) << d.verdict.text;
  EXPECT_EQ(d.findings[0].effect, "platform_rx_with_x_times_load_N");
  EXPECT_NEAR(d.findings[0].size, 4e-8, 0.8e-8);
  EXPECT_LT(d.heldout_rms_deg.final_model, 1.5 * kDegPerRad * 5e-5) << d.verdict.text;
}

namespace {

const EffectFinding* finding_named(const Diagnosis& d, const std::string& name) {
  for (const EffectFinding& f : d.findings) {
    if (f.effect == name) return &f;
  }
  return nullptr;
}

}  // namespace

TEST(Discovery, AStepInTheLeadAlongOneScrewIsFoundWithItsLocation) {
  // Leg 2's screw was reground around q = 10 mm: its travel error steps by 2 × 12 µm there,
  // 12 µm·tanh((q − 10 mm)/6 mm). A local basis, not a library lead error.
  ConcealedEffect e;
  e.effect = "screw_reground_section";
  e.site = SynthesisSite::leg;
  e.legs = {1};
  e.size = 0.012;
  SignalFactor q = signal_factor("q_mm", SignalForm::tanh);
  q.scale = 6.0;
  q.centre = 10.0;
  e.factors = {q};
  const Diagnosis d = diagnose(concealing(e, 41).recording, paper_prototype());
  expect_discovered_at(d, ModelSite::leg);
  const EffectFinding* f = finding_named(d, "travel_step_local");
  ASSERT_NE(f, nullptr) << d.verdict.text;
  EXPECT_EQ(f->legs, std::vector<int>{1});
  ASSERT_EQ(f->constants.size(), 2u);
  EXPECT_EQ(f->constants[0].name, "centre_mm");
  EXPECT_EQ(f->constants[1].name, "width_mm");
  EXPECT_GT(f->constants[1].value, 3.0);
  EXPECT_LT(f->constants[1].value, 12.0);
  EXPECT_GT(f->constants[0].uncertainty, 0.0);
  EXPECT_LE(std::abs(f->constants[0].value - 10.0), f->constants[0].uncertainty)
      << f->constants[0].value << " ± " << f->constants[0].uncertainty;
}

TEST(Discovery, AResponseToTheAccumulatedTravelIsFoundAsAUsageResponse) {
  // Leg 5's screw heats with its own use: 9.2e-5 × (q + 130 mm) × (1 − exp(−A/6 m)), A the leg's
  // accumulated travel; no temperature sensor sees it.
  ConcealedEffect e;
  e.effect = "screw_heating_with_use";
  e.site = SynthesisSite::leg;
  e.legs = {4};
  e.size = 9.2e-5;
  SignalFactor q = signal_factor("q_mm");
  q.centre = -130.0;
  SignalFactor a = signal_factor("accumulated_travel_mm", SignalForm::saturating);
  a.time_constant = 6000.0;
  e.factors = {q, a};
  const Diagnosis d = diagnose(concealing(e, 42).recording, paper_prototype());
  expect_discovered_at(d, ModelSite::leg);
  const EffectFinding* f = finding_named(d, "usage_response");
  ASSERT_NE(f, nullptr) << d.verdict.text;
  EXPECT_EQ(f->legs, std::vector<int>{4});
  ASSERT_EQ(f->constants.size(), 1u);
  EXPECT_EQ(f->constants[0].name, "travel_constant_mm");
  EXPECT_GT(f->constants[0].value, 3000.0);
  EXPECT_LT(f->constants[0].value, 12000.0);
}

TEST(Discovery, ABumpInTimeOfTheInstrumentIsFoundWithItsCentre) {
  // The instrument leans 30 µm along y for about half an hour around t = 4000 s: read along its y
  // alone (round 9: one coefficient, where a two-leg bump in time had two).
  ConcealedEffect e;
  e.effect = "instrument_leans_for_a_while";
  e.site = SynthesisSite::measurement;
  e.target = "frame_y_mm";
  e.size = 0.030;
  SignalFactor t = signal_factor("t_s", SignalForm::gaussian);
  t.scale = 900.0;
  t.centre = 4000.0;
  e.factors = {t};
  const Diagnosis d = diagnose(concealing(e, 43).recording, paper_prototype());
  expect_discovered_at(d, ModelSite::measurement);
  const EffectFinding* f = finding_named(d, "instrument_y_bump_in_time");
  ASSERT_NE(f, nullptr) << d.verdict.text;
  ASSERT_EQ(f->constants.size(), 2u);
  EXPECT_EQ(f->constants[1].name, "width_s");
  EXPECT_LE(std::abs(f->constants[0].value - 4000.0), f->constants[0].uncertainty)
      << f->constants[0].value << " ± " << f->constants[0].uncertainty;
}

TEST(Discovery, ThePreScanFindsAStepAlongOneLegsTravelAndNothingInNoise) {
  // The position residual steps with leg 3's travel at q = −5 mm (a 10 µm shift in x, 4 µm noise).
  SynthesisOptions o;
  o.stops = 500;
  o.seed = 44;
  const SynthesizedRecording m = synthesize_recording(paper_prototype(), o);
  EffectSignals s;
  for (const RecordedStop& stop : m.recording.stops) s.q_mm.push_back(stop.q_mm);
  std::uint64_t z = 11;
  auto noise = [&z] {
    z = z * 6364136223846793005ULL + 1442695040888963407ULL;
    return (static_cast<double>(z >> 11) / 9007199254740992.0 - 0.5) * 0.004 * std::sqrt(12.0);
  };
  std::vector<Vector3> r, pure;
  for (const JointVector& q : s.q_mm) {
    pure.push_back(Vector3(noise(), noise(), noise()));
    r.push_back(pure.back() + Vector3(0.010 * std::tanh((q[2] + 5.0) / 3.0), 0.0, 0.0));
  }
  const std::vector<bool> valid(r.size(), true);
  const std::vector<LocalBasisCandidate> found = local_basis_candidates(s, r, valid, 0.004);
  const LocalBasisCandidate* step = nullptr;
  for (const LocalBasisCandidate& c : found) {
    if (c.signal == "travel" && c.shape == "step" && c.leg >= 0) step = &c;
  }
  ASSERT_NE(step, nullptr);
  EXPECT_EQ(step->leg, 2);
  EXPECT_NEAR(step->centre, -5.0, 5.0);
  EXPECT_GT(step->score, 25.0);
  EXPECT_TRUE(local_basis_candidates(s, pure, valid, 0.004).empty());
}

namespace {

// Issue 12, round 7: every local shape along every signal. A 500-stop recording's signals with
// a load, a temperature and commanded poses drawn at random (the pre-scan reads the signals
// only, not their consistency), and a 4 µm noise.
struct ScanFixture {
  EffectSignals s;
  std::vector<Vector3> noise;
  std::vector<bool> valid;
  ScanFixture() {
    SynthesisOptions o;
    o.stops = 500;
    o.seed = 45;
    const SynthesizedRecording m = synthesize_recording(paper_prototype(), o);
    for (const RecordedStop& stop : m.recording.stops) s.q_mm.push_back(stop.q_mm);
    s.history = motion_history(m.recording);
    s.time_s = m.recording.time_s;
    std::uint64_t z = 13;
    auto uniform = [&z] {
      z = z * 6364136223846793005ULL + 1442695040888963407ULL;
      return static_cast<double>(z >> 11) / 9007199254740992.0;
    };
    const int n = s.stop_count();
    for (int k = 0; k < n; ++k) {
      s.load_N.push_back(200.0 * uniform());
      s.temperature_C.push_back(20.0 + 4.0 * k / n + 0.02 * uniform());
      s.nominal_poses.push_back(Pose::from_euler(Vector3(100.0 * uniform() - 50.0, 100.0 * uniform() - 50.0,
                                                         60.0 * uniform() - 30.0),
                                                 Vector3(0.1 * uniform() - 0.05, 0.1 * uniform() - 0.05, 0.0)));
      const double a = 0.004 * std::sqrt(12.0);
      noise.push_back(Vector3((uniform() - 0.5) * a, (uniform() - 0.5) * a, (uniform() - 0.5) * a));
    }
    valid.assign(n, true);
  }
};

double shape_value(const std::string& shape, double x, double c, double w) {
  const double u = (x - c) / w;
  if (shape == "step") return std::tanh(u);
  if (shape == "ramp") return w * std::log1p(std::exp(u));
  if (shape == "bump") return std::exp(-u * u);
  return 1.0 - std::exp(-x / c);
}

}  // namespace

TEST(Discovery, ThePreScanFindsEveryShapeAlongEverySignalAtItsCentreAndWidth) {
  const ScanFixture fx;
  const EffectSignals& s = fx.s;
  const int n = s.stop_count();
  EXPECT_TRUE(local_basis_candidates(s, fx.noise, fx.valid, 0.004).empty());
  // Each signal's value at (stop, leg): leg ≥ 0 a per-leg signal of that leg.
  struct Signal {
    std::string name;
    int leg;
    std::function<double(int)> x;
  };
  std::vector<JointVector> used = accumulated_travel_mm(s);
  const std::vector<Signal> signals = {
      {"travel", 2, [&](int k) { return s.q_mm[k][2]; }},
      {"travel_since_reversal", 4, [&](int k) { return s.history.travel_since_reversal_mm[k][4]; }},
      {"accumulated_travel", 1, [&](int k) { return used[k][1]; }},
      {"mean_travel", -1, [&](int k) { return s.q_mm[k].mean(); }},
      {"load_N", -1, [&](int k) { return s.load_N[k]; }},
      {"temp_C", -1, [&](int k) { return s.temperature_C[k]; }},
      {"pose_x", -1, [&](int k) { return s.nominal_poses[k].components()[0]; }},
      {"pose_rx", -1, [&](int k) { return s.nominal_poses[k].components()[3]; }},
  };
  auto leg_value = [&](const std::string& name, int k, int leg) {
    return name == "travel" ? s.q_mm[k][leg]
           : name == "travel_since_reversal" ? s.history.travel_since_reversal_mm[k][leg] : used[k][leg];
  };
  for (const Signal& sig : signals) {
    // The scan's range: over every leg for a per-leg signal (one grid of its value).
    double lo = 1e300, hi = -1e300;
    for (int k = 0; k < n; ++k) {
      for (int leg = 0; leg < (sig.leg < 0 ? 1 : kLegCount); ++leg) {
        const double v = sig.leg < 0 ? sig.x(k) : leg_value(sig.name, k, leg);
        lo = std::min(lo, v);
        hi = std::max(hi, v);
      }
    }
    const double range = hi - lo;
    std::vector<std::string> shapes = {"step", "ramp", "bump"};
    if (sig.name == "travel_since_reversal" || sig.name == "load_N") shapes.push_back("saturating");
    for (const std::string& shape : shapes) {
      SCOPED_TRACE(sig.name + " " + shape);
      // Off the scan's grid of centres (5 % .. 95 % of the range in 19 steps), on its width 0.06;
      // a saturating response's constant 0.15 of the signal's end (its grid 0.05, 0.15, 0.5, 1.5).
      const bool sat = shape == "saturating";
      const double c = sat ? 0.15 * hi : lo + 0.43 * range, w = 0.06 * range;
      const double size_mm = shape == "ramp" ? 0.012 / (0.3 * range) : 0.014;
      std::vector<Vector3> r = fx.noise;
      for (int k = 0; k < n; ++k) r[k] += size_mm * shape_value(shape, sig.x(k), c, w) * Vector3(0.8, -0.5, 0.33);
      const std::vector<LocalBasisCandidate> found = local_basis_candidates(s, r, fx.valid, 0.004);
      const LocalBasisCandidate* hit = nullptr;
      for (const LocalBasisCandidate& f : found) {
        // (Every leg's accumulated travel grows about alike with time: the fit, not this
        // filter, tells which leg it is.)
        const bool any_leg = sig.leg < 0 || sig.name == "accumulated_travel";
        if (f.signal == sig.name && f.shape == shape && f.lag_s == 0.0 && (any_leg || f.leg == sig.leg)) hit = &f;
      }
      std::string listed;
      for (const LocalBasisCandidate& f : found) listed += f.signal + " " + f.shape + " " + std::to_string(f.leg) + "; ";
      ASSERT_NE(hit, nullptr) << listed;
      if (sat) {
        EXPECT_NEAR(hit->centre, c, 1e-6 * c);
      } else if (shape == "ramp") {
        // A ramp's knee spans its width, which trades with its centre: the centre within one
        // step of the scan's grid and the width (the fit scans the width about the scan's).
        EXPECT_LE(std::abs(hit->centre - c), 0.9 * range / 19.0 + w) << hit->centre << " vs " << c;
      } else {
        // Within one step of the scan's grid, at the width of the scan nearest the truth; where
        // the pre-scan refines its point (round 9: a bump along a recording-wide signal, a step
        // along a pose coordinate), at the refined grid's best, which the noise moves off the
        // truth's width (8 to 23 % in this fixture, on ±41 % of reach).
        EXPECT_LE(std::abs(hit->centre - c), 0.9 * range / 19.0) << hit->centre << " vs " << c;
        const bool refined = sig.leg < 0 && (shape == "bump" || sig.name.rfind("pose_", 0) == 0);
        if (refined) {
          EXPECT_NEAR(hit->width, w, 0.3 * w);
        } else {
          EXPECT_NEAR(hit->width, w, 1e-6 * w);
        }
      }
      EXPECT_GT(hit->score, 25.0);
    }
  }
}

TEST(Discovery, ARecordingWideShapeIsOfferedAtEveryTargetTheSignalActsOn) {
  ScanFixture fx;
  EffectSignals& s = fx.s;
  s.geometry_residual.assign(s.stop_count(), Vector6::Zero());  // rotations measured
  LocalBasisCandidate c;
  c.signal = "load_N";
  c.shape = "saturating";
  c.centre = 30.0;
  s.candidate_local_bases = {c};
  std::vector<std::shared_ptr<const PhysicsEffect>> terms;
  add_local_families(s, terms);
  std::map<std::string, ModelSite> made;
  for (const auto& t : terms) made[t->name()] = t->site();
  EXPECT_EQ(made.at("leg_load_saturating"), ModelSite::leg);
  EXPECT_EQ(made.at("common_load_saturating"), ModelSite::all_legs);
  EXPECT_EQ(made.at("platform_rotation_load_saturating"), ModelSite::platform);
  EXPECT_EQ(made.at("instrument_load_saturating"), ModelSite::measurement);
  // The basis is the shape of the signal at each stop, on every leg alike at the all-legs site.
  for (const auto& t : terms) {
    if (std::string(t->name()) != "common_load_saturating") continue;
    double b = 0.0;
    t->basis(s, 7, 3, &b);
    EXPECT_NEAR(b, 1.0 - std::exp(-s.load_N[7] / 30.0), 1e-12);
    ASSERT_EQ(t->constant_grid(s).size(), 7u);
    EXPECT_NEAR(t->constant(), 30.0, 1e-12);
  }
}

TEST(Discovery, ABumpAlongTheTravelOfEveryLegIsFoundAtAllLegsWithItsCentre) {
  // Every screw carries the same local lead error: 14 µm over ±10 mm around q = −20 mm.
  ConcealedEffect e;
  e.effect = "batch_local_lead_error";
  e.site = SynthesisSite::all_legs;
  e.target = "joint_mm";
  e.size = 0.014;
  SignalFactor q = signal_factor("q_mm", SignalForm::gaussian);
  q.scale = 10.0;
  q.centre = -20.0;
  e.factors = {q};
  const Diagnosis d = diagnose(concealing(e, 46).recording, paper_prototype());
  expect_discovered_at(d, ModelSite::all_legs);
  const EffectFinding* f = finding_named(d, "common_travel_bump_local");
  ASSERT_NE(f, nullptr) << d.verdict.text;
  ASSERT_EQ(f->constants.size(), 2u);
  EXPECT_LE(std::abs(f->constants[0].value - -20.0), f->constants[0].uncertainty)
      << f->constants[0].value << " ± " << f->constants[0].uncertainty;
  EXPECT_LE(std::abs(f->constants[1].value - 10.0), f->constants[1].uncertainty)
      << f->constants[1].value << " ± " << f->constants[1].uncertainty;
}

TEST(Discovery, ADentAlongThePlatformsXIsABumpAlongThePoseX) {
  // A narrow dent in the height along the platform's x position (a guide dented 8 mm from home),
  // 80 um deep, 3 mm wide: until round 7 nothing modelled it; now a bump along the pose x.
  SynthesizedRecording m = machine({}, 25);
  const double x_home = paper_prototype().home.position_B_mm.x();
  for (RecordedStop& s : m.recording.stops) {
    s.measured_pose[kZ] += 0.080 * std::exp(-std::pow((s.measured_pose[kX] - x_home - 8.0) / 3.0, 2));
  }
  const Diagnosis d = diagnose(m.recording, paper_prototype());
  EXPECT_FALSE(any_library_finding(d));
  EXPECT_LT(d.heldout_rms_mm.final_model, 1.5 * 0.005) << d.verdict.text;
  // A shift of z alone: at the instrument's frame (x, y, z) or all legs alike (one coefficient; on
  // this machine every joint raised alike lifts the platform in z), the same columns of the model.
  std::string names;
  const EffectFinding* f = nullptr;
  for (const EffectFinding& g : d.findings) {
    names += g.effect + " at " + to_string(g.site) + "; ";
    if (g.effect == "instrument_pose_x_bump_local" || g.effect == "common_pose_x_bump_local") f = &g;
  }
  ASSERT_NE(f, nullptr) << names;
  EXPECT_EQ(d.findings.size(), 1u) << names;
  ASSERT_EQ(f->constants.size(), 2u);
  // The commanded x (the pose coordinate) of the dent's centre.
  const double x_centre = x_home + 8.0;
  EXPECT_LE(std::abs(f->constants[0].value - x_centre), std::max(f->constants[0].uncertainty, 0.5))
      << f->constants[0].value << " ± " << f->constants[0].uncertainty;
}

// Round 9: a local shape along the signal that acts, at the target it acts on, is preferred to a
// half-right reading of it (the same shape along a signal that follows it, or another shape along
// the same signal), and the right reading is not displaced by the new ones.
namespace {

SynthesizedRecording concealing_over(const ConcealedEffect& e, std::uint64_t seed, int stops) {
  SynthesisOptions o;
  o.stops = stops;
  o.seed = seed;
  o.geometric_errors = paper_tolerances(StudySource::combined);
  if (!e.effect.empty()) o.concealed = {e};  // none: the same run without it (its time span, its travel)
  return synthesize_recording(paper_prototype(), o);
}

double run_span_s(const Recording& r) { return r.time_s.back() - r.time_s.front(); }

std::string found_names(const Diagnosis& d) {
  std::string text;
  for (const EffectFinding& f : d.findings) text += " " + f.effect;
  return text;
}

}  // namespace

TEST(Discovery, ABumpInTimeOnOneLegIsReadInTimeNotAlongItsAccumulatedTravel) {
  // Sun falls on leg 4's drive for a while: 14 µm·exp(−((t − c)/w)²), c at 45 % of the run, w 17 %
  // of it. Its accumulated travel grows with time, so a bump along it fits most of this (the
  // half-right reading of round 8); the bump in time at the leg fits all of it.
  const double span = run_span_s(concealing_over(ConcealedEffect{}, 45, 800).recording);
  ConcealedEffect e;
  e.effect = "sunlight_on_one_drive";
  e.site = SynthesisSite::leg;
  e.legs = {3};
  e.size = 0.014;
  SignalFactor t = signal_factor("t_s", SignalForm::gaussian);
  t.centre = 0.45 * span;
  t.scale = 0.17 * span;
  e.factors = {t};
  const Diagnosis d = diagnose(concealing_over(e, 45, 800).recording, paper_prototype());
  expect_discovered_at(d, ModelSite::leg);
  const EffectFinding* f = finding_named(d, "leg_time_bump_local");
  ASSERT_NE(f, nullptr) << d.verdict.text;
  EXPECT_EQ(f->legs, std::vector<int>{3});
  EXPECT_EQ(finding_named(d, "usage_bump_local"), nullptr) << d.verdict.text;
  ASSERT_EQ(f->constants.size(), 2u);
  EXPECT_EQ(f->constants[0].name, "centre_s");
  EXPECT_LE(std::abs(f->constants[0].value - t.centre), 2.0 * f->constants[0].uncertainty)
      << f->constants[0].value << " ± " << f->constants[0].uncertainty;
  EXPECT_NEAR(f->constants[1].value, t.scale, 0.25 * t.scale);
}

TEST(Discovery, AStepAlongAPoseComponentIsReadAsAStepNotTheBumpBesideIt) {
  // A chip in the reflector's nest: y moves by ±16 µm with the sign of the platform's rx. The
  // geometry calibration takes the part of the step that is linear in rx, and on what is left a
  // bump beside zero outscores the step in the pre-scan; the step is passed to the fit as well.
  ConcealedEffect e;
  e.effect = "chip_in_reflector_nest";
  e.site = SynthesisSite::platform;
  e.target = "y_mm";
  e.size = 0.016;
  e.factors = {signal_factor("pose_rx_rad", SignalForm::sign)};
  const Diagnosis d = diagnose(concealing_over(e, 47, 900).recording, paper_prototype());
  ASSERT_FALSE(d.findings.empty()) << d.verdict.text;
  bool step = false;
  for (const EffectFinding& f : d.findings) {
    EXPECT_FALSE(f.library) << f.effect;
    EXPECT_EQ(f.effect.find("pose_rx_bump_local"), std::string::npos) << f.effect;
    step = step || f.effect.find("pose_rx_step_local") != std::string::npos;
  }
  EXPECT_TRUE(step) << d.verdict.text;
  EXPECT_LT(d.heldout_rms_mm.final_model, 1.1 * 0.005) << d.verdict.text;
}

TEST(Discovery, ABumpAlongAPoseComponentStaysABump) {
  // The reverse: the instrument reads 20 µm more in y where the platform's rx is near 0.01 rad
  // (a bump of width 0.006 rad); the step along rx passed beside it must not take its place.
  ConcealedEffect e;
  e.effect = "reflector_glint_at_one_tilt";
  e.site = SynthesisSite::measurement;
  e.target = "frame_y_mm";
  e.size = 0.020;
  SignalFactor rx = signal_factor("pose_rx_rad", SignalForm::gaussian);
  rx.centre = 0.01;
  rx.scale = 0.006;
  e.factors = {rx};
  const Diagnosis d = diagnose(concealing_over(e, 48, 900).recording, paper_prototype());
  ASSERT_FALSE(d.findings.empty()) << d.verdict.text;
  bool bump = false;
  for (const EffectFinding& f : d.findings) {
    EXPECT_EQ(f.effect.find("pose_rx_step_local"), std::string::npos) << f.effect;
    bump = bump || f.effect.find("pose_rx_bump_local") != std::string::npos;
  }
  EXPECT_TRUE(bump) << d.verdict.text;
}
