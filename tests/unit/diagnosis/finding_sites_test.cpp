#include "hexaglide/diagnosis/finding_sites.hpp"

#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include <string>

#include "hexaglide/diagnosis/recording_synthesis.hpp"
#include "hexaglide/diagnosis/site_readings.hpp"
#include "hexaglide/study/paper_reference.hpp"

using namespace hexaglide;

namespace {

// A discovered reading at the instrument: its y reading offset by c * load / 250 N.
class FrameYWithLoad final : public PhysicsEffect {
 public:
  const char* name() const override { return "test_frame_y_with_load"; }
  bool library() const override { return false; }
  ModelSite site() const override { return ModelSite::measurement; }
  int parameters_per_leg() const override { return 1; }
  bool applicable(const EffectSignals&, std::string*) const override { return true; }
  void basis(const EffectSignals&, int, int, double* b) const override { b[0] = 0.0; }
  void pose_basis(const EffectSignals& s, int stop, const ParameterJacobian&, double* a) const override {
    for (int k = 0; k < 6; ++k) a[k] = 0.0;
    a[1] = s.load_N[stop] / 250.0;
  }
  std::vector<std::string> coefficient_names(const EffectSignals&) const override { return {"frame_y_mm"}; }
  std::string signal_name(const EffectSignals&) const override { return "load_N"; }
  double signal(const EffectSignals& s, int stop, int) const override { return s.load_N[stop]; }
  std::string signal_family(const EffectSignals&) const override { return "load"; }
  std::string physics(const EffectSignals&) const override { return "test"; }
  std::string evidence_phrase(const EffectSignals&, int) const override { return "test"; }
};

// A recording whose platform is displaced along its own y axis in proportion to the load
// (0.15 mm at 250 N), the platform turning by up to ±rotation_rad about each axis; the
// instrument-frame reading of the load kept, as a selection would have kept it.
struct PlatformYCase {
  Geometry nominal = paper_prototype();
  SynthesizedRecording synthesized;
  EffectSignals signals;
  CalibrationProblem problem;
  std::vector<int> training, heldout;
  FrameYWithLoad source;
  SelectionResult selection;

  explicit PlatformYCase(double rotation_rad, int stops = 500) {
    SynthesisOptions o;
    o.stops = stops;
    o.seed = 7;
    o.half_range_rotation_rad = rotation_rad;
    ConcealedEffect e;
    e.effect = "platform_y_with_load";
    e.site = SynthesisSite::platform;
    e.target = "y_mm";
    e.size = 0.15 / 250.0;
    SignalFactor f;
    f.signal = "load_N";
    e.factors = {f};
    o.concealed = {e};
    synthesized = synthesize_recording(nominal, o);
    std::vector<Pose> poses;
    for (const RecordedStop& s : synthesized.recording.stops) poses.push_back(*forward_kinematics(nominal, s.q_mm).pose);
    signals = effect_signals(synthesized.recording, nominal, poses, 10.0);
    problem = make_calibration_problem(nominal, synthesized.recording, signals, {});
    for (int k = 0; k < stops; ++k) (k < stops * 7 / 10 ? training : heldout).push_back(k);
    analyse_identifiability(problem, training);
    const CalibrationFit geometry = fit_calibration(problem, {}, training);
    selection.terms = {{&source, -1}};
    selection.fit = fit_calibration(problem, selection.terms, training, geometry.model);
    selection.heldout = evaluate_model(problem, selection.fit.model, heldout);
  }
};

}  // namespace

TEST(FindingSites, ThePlatformReadingWinsOverTheInstrumentFrameWhenThePlatformTurnsEnoughToTellThem) {
  // Turning by up to ±0.15 rad, the platform's y axis leans by up to 0.15: 20 µm of the 0.15 mm
  // displacement leave the base y axis, which the frame-y reading cannot follow.
  PlatformYCase run(0.15);
  const std::vector<RivalReading> decided = decide_finding_sites(run.problem, run.selection, run.training, run.heldout, {});
  ASSERT_EQ(decided.size(), 1u);
  ASSERT_EQ(run.selection.terms.size(), 1u);
  const PhysicsEffect* kept = run.selection.terms[0].effect;
  EXPECT_NE(kept, &run.source);
  EXPECT_EQ(decided[0].kept, kept);
  EXPECT_EQ(kept->site(), ModelSite::platform) << decided[0].evidence;
  EXPECT_EQ(std::string(kept->name()), "test_frame_y_with_load_read_at_platform_y") << decided[0].evidence;
  EXPECT_TRUE(decided[0].site_distinguishable) << decided[0].evidence;
  EXPECT_NE(decided[0].evidence.find("test_frame_y_with_load"), std::string::npos) << decided[0].evidence;
  EXPECT_NE(decided[0].tied_site, ModelSite::measurement);
}

TEST(FindingSites, ATieIsReportedWhenThePlatformDoesNotTurn) {
  // Without rotation the platform's y axis is the base's: the two readings are one field.
  PlatformYCase run(0.0);
  const std::vector<RivalReading> decided = decide_finding_sites(run.problem, run.selection, run.training, run.heldout, {});
  ASSERT_EQ(decided.size(), 1u);
  // The kept reading stays (no reading has fewer parameters), and the site is not claimed.
  ASSERT_EQ(run.selection.terms.size(), 1u);
  EXPECT_EQ(run.selection.terms[0].effect, &run.source);
  EXPECT_EQ(decided[0].kept, &run.source);
  EXPECT_FALSE(decided[0].site_distinguishable);
  EXPECT_NE(decided[0].tied_site, ModelSite::measurement);
  EXPECT_NE(decided[0].evidence.find("indistinguishable on these stops"), std::string::npos) << decided[0].evidence;
}

TEST(FindingSites, AResponseIsReadAtEverySiteThatCanCarryIt) {
  EffectSignals s;
  for (int k = 0; k < 5; ++k) {
    s.q_mm.push_back(JointVector::Constant(k));
    s.nominal_poses.push_back(Pose{});
  }
  const FrameYWithLoad source;
  const std::vector<double> g = {0.0, 0.25, 0.5, 0.75, 1.0};
  const auto readings = every_site_readings(source, {}, g, 0, s);
  // 6 legs, all legs, 6 platform axes, 3 instrument frame axes and every bar's length.
  ASSERT_EQ(readings.size(), 6u + 1u + 6u + 3u + 1u);
  int leg = 0, platform = 0, measurement = 0, geometry = 0, all_legs = 0;
  for (const auto& r : readings) {
    EXPECT_EQ(r->parameters_per_leg(), 1);
    EXPECT_EQ(r->constant_count(), 0);
    switch (r->site()) {
      case ModelSite::leg: ++leg; break;
      case ModelSite::all_legs: ++all_legs; break;
      case ModelSite::platform: ++platform; break;
      case ModelSite::measurement: ++measurement; break;
      case ModelSite::geometry: ++geometry; break;
    }
  }
  EXPECT_EQ(leg, 6);
  EXPECT_EQ(all_legs, 1);
  EXPECT_EQ(platform, 6);
  EXPECT_EQ(measurement, 3);
  EXPECT_EQ(geometry, 1);
  // A per-leg source on legs 2 and 5 is read at those legs' bar and platform joint, and its
  // shaping constants are counted.
  const auto on_legs = every_site_readings(source, {1, 4}, g, 2, s);
  int dims = 0;
  for (const auto& r : on_legs) {
    EXPECT_EQ(r->constant_count(), 2);
    if (r->site() == ModelSite::geometry) {
      ++dims;
      ASSERT_EQ(r->acting_legs().size(), 1u);
      EXPECT_TRUE(r->acting_legs()[0] == 1 || r->acting_legs()[0] == 4);
    }
  }
  EXPECT_EQ(dims, 8);
  // A platform axis reading moves the pose along the platform's own axis.
  Pose turned;
  turned.R_BP = Eigen::AngleAxisd(0.5, Vector3::UnitX()).toRotationMatrix();
  s.nominal_poses[4] = turned;
  for (const auto& r : readings) {
    if (std::string(r->name()) != "test_frame_y_with_load_read_at_platform_y") continue;
    Vector6 a;
    r->pose_basis(s, 4, ParameterJacobian::Zero(), a.data());
    EXPECT_NEAR(a[1], std::cos(0.5), 1e-12);
    EXPECT_NEAR(a[2], std::sin(0.5), 1e-12);
  }
}
