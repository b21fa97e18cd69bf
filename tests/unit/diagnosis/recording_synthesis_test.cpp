#include "hexaglide/diagnosis/recording_synthesis.hpp"

#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <set>
#include <sstream>

#include "hexaglide/invalid_input.hpp"
#include "hexaglide/io/recording_csv.hpp"
#include "hexaglide/study/paper_reference.hpp"
#include "hexaglide/units.hpp"

using namespace hexaglide;

namespace {

SynthesisOptions quiet(int stops) {
  SynthesisOptions o;
  o.stops = stops;
  o.position_noise_mm = 0.0;
  o.rotation_noise_rad = 0.0;
  return o;
}

std::string pointer_of(const SynthesisOptions& o) {
  try {
    synthesize_recording(paper_prototype(), o);
  } catch (const InvalidInput& e) {
    return e.pointer();
  }
  return "(no error)";
}

}  // namespace

TEST(RecordingSynthesis, SameSeedSameRecordingOtherSeedOther) {
  SynthesisOptions o;
  o.stops = 50;
  o.seed = 12;
  o.geometric_errors = paper_tolerances(StudySource::combined);
  o.effects.push_back({"lead_periodic", {2}, 0.01});
  const SynthesizedRecording a = synthesize_recording(paper_prototype(), o);
  const SynthesizedRecording b = synthesize_recording(paper_prototype(), o);
  for (int k = 0; k < 50; ++k) {
    EXPECT_EQ(a.recording.stops[k].q_mm, b.recording.stops[k].q_mm);
    EXPECT_EQ(a.recording.stops[k].measured_pose, b.recording.stops[k].measured_pose);
  }
  EXPECT_EQ(a.truth.geometry_delta, b.truth.geometry_delta);
  o.seed = 13;
  const SynthesizedRecording c = synthesize_recording(paper_prototype(), o);
  EXPECT_NE(a.recording.stops[0].q_mm, c.recording.stops[0].q_mm);
  EXPECT_NE(a.truth.geometry_delta, c.truth.geometry_delta);
}

TEST(RecordingSynthesis, PerfectMachineIsMeasuredWhereTheNominalModelSaysAndStopsStayInTheBox) {
  const Geometry g = paper_prototype();
  const SynthesizedRecording s = synthesize_recording(g, quiet(100));
  for (const RecordedStop& stop : s.recording.stops) {
    const Pose X = *forward_kinematics(g, stop.q_mm).pose;
    EXPECT_LT((X.components() - stop.measured_pose).cwiseAbs().maxCoeff(), 1e-9);
    EXPECT_LE(std::abs(X.position_B_mm.x()), 30.0 + 1e-9);
    EXPECT_LE(std::abs(X.position_B_mm.z() - g.home.position_B_mm.z()), 40.0 + 1e-9);
    EXPECT_LE(X.euler_rad().cwiseAbs().maxCoeff(), 3.0 * kRadPerDeg + 1e-9);
    EXPECT_TRUE(stop.full_pose_measured());
  }
  EXPECT_EQ(s.truth.geometry_delta, ParameterVector::Zero());
  ASSERT_EQ(s.recording.time_s.size(), 100u);
  for (int k = 1; k < 100; ++k) EXPECT_GT(s.recording.time_s[k], s.recording.time_s[k - 1]);
}

TEST(RecordingSynthesis, TruthDeltaReproducesTheDrawnGeometry) {
  SynthesisOptions o = quiet(5);
  o.geometric_errors = paper_tolerances(StudySource::combined);
  o.geometric_errors.joint_zero_offset_mm = 0.05;
  const SynthesizedRecording s = synthesize_recording(paper_prototype(), o);
  JointVector offset;
  const Geometry g = perturbed_geometry(paper_prototype(), s.truth.geometry_delta, &offset);
  for (int i = 0; i < kLegCount; ++i) {
    EXPECT_NEAR(g.legs[i].bar_length_mm, s.truth.geometry.legs[i].bar_length_mm, 1e-12);
    EXPECT_LT((g.legs[i].axis_B - s.truth.geometry.legs[i].axis_B).norm(), 1e-14);
    EXPECT_LE(std::abs(s.truth.geometry_delta[param::bar_length + i]), 0.2);
    EXPECT_LE(std::abs(offset[i]), 0.05);
  }
  EXPECT_GT(s.truth.geometry_delta.cwiseAbs().maxCoeff(), 0.01);
}

TEST(RecordingSynthesis, BacklashShiftsTheRealJointAgainstItsDirectionOfTravel) {
  SynthesisOptions o = quiet(60);
  o.effects.push_back({"backlash", {3}, 0.02});
  const Geometry g = paper_prototype();
  const SynthesizedRecording s = synthesize_recording(g, o);
  JointVector previous = JointVector::Zero();
  double direction = 1.0;  // homed from below
  for (const RecordedStop& stop : s.recording.stops) {
    if (std::abs(stop.q_mm[3] - previous[3]) > 1e-9) direction = stop.q_mm[3] > previous[3] ? 1.0 : -1.0;
    previous = stop.q_mm;
    const Pose X = Pose::from_euler(stop.measured_pose.head<3>(), stop.measured_pose.tail<3>());
    const JointVector real = inverse_kinematics(g, X, false).q_mm;
    EXPECT_NEAR(real[3] - stop.q_mm[3], -0.01 * direction, 1e-9);
    EXPECT_NEAR(real[0] - stop.q_mm[0], 0.0, 1e-9);
  }
}

TEST(RecordingSynthesis, CovariatesAndRotationFollowTheOptions) {
  SynthesisOptions o = quiet(300);
  const SynthesizedRecording s = synthesize_recording(paper_prototype(), o);
  const Covariate* temperature = s.recording.covariate("temp_C");
  const Covariate* load = s.recording.covariate("load_N");
  ASSERT_TRUE(temperature && load);
  EXPECT_NEAR(temperature->values.front(), 20.0, 0.5);
  // Warm-up towards +4 K with a time constant of an hour (300 stops: ~55 min).
  const double t_end_s = s.recording.time_s.back();
  EXPECT_NEAR(temperature->values.back() - 20.0, 4.0 * (1.0 - std::exp(-t_end_s / 3600.0)), 0.4);
  for (double l : load->values) EXPECT_TRUE(l >= 0.0 && l <= 250.0);
  o.record_temperature = o.record_load = o.record_rotation = false;
  const SynthesizedRecording bare = synthesize_recording(paper_prototype(), o);
  EXPECT_TRUE(bare.recording.covariates.empty());
  EXPECT_FALSE(bare.recording.stops[4].measured[kRx]);
  EXPECT_TRUE(bare.recording.stops[4].position_measured());
}

TEST(RecordingSynthesis, PatternsVisitTheirStops) {
  SynthesisOptions o = quiet(50);
  o.pattern = TrajectoryPattern::back_and_forth;
  const Geometry g = paper_prototype();
  const SynthesizedRecording b = synthesize_recording(g, o);
  for (int k = 0; k < 8; ++k) {  // the second sweep retraces the first backwards
    EXPECT_LT((b.recording.stops[8 + k].q_mm - b.recording.stops[7 - k].q_mm).norm(), 1e-9) << k;
  }
  o.pattern = TrajectoryPattern::grid;
  const SynthesizedRecording grid = synthesize_recording(g, o);
  std::set<long> xs, ys;
  for (int k = 0; k < 25; ++k) {
    const Vector3 p = forward_kinematics(g, grid.recording.stops[k].q_mm).pose->position_B_mm;
    xs.insert(std::lround(p.x()));
    ys.insert(std::lround(p.y()));
  }
  EXPECT_EQ(xs.size(), 5u);
  EXPECT_EQ(ys.size(), 5u);
  EXPECT_EQ(trajectory_pattern_from_string("grid", "/pattern"), TrajectoryPattern::grid);
  EXPECT_STREQ(to_string(TrajectoryPattern::random_stops), "random_stops");
  EXPECT_THROW(trajectory_pattern_from_string("spiral", "/pattern"), InvalidInput);
}

TEST(RecordingSynthesis, BadOptionsNameTheirField) {
  SynthesisOptions o = quiet(10);
  o.stops = 0;
  EXPECT_EQ(pointer_of(o), "/stops");
  o = quiet(10);
  o.effects = {{"friction", {0}, 1.0}};
  EXPECT_EQ(pointer_of(o), "/effects/0/effect");
  o.effects = {{"backlash", {0, 6}, 0.01}};
  EXPECT_EQ(pointer_of(o), "/effects/0/legs/1");
  o.effects = {{"backlash", {2, 2}, 0.01}};
  EXPECT_EQ(pointer_of(o), "/effects/0/legs/1");
  o.effects = {{"backlash", {}, 0.01}};
  EXPECT_EQ(pointer_of(o), "/effects/0/legs");
  o.effects = {{"backlash", {1}, 0.01}, {"backlash", {2}, 0.01}};
  EXPECT_EQ(pointer_of(o), "/effects/1/effect");
  o.effects = {{"backlash", {1}, NAN}};
  EXPECT_EQ(pointer_of(o), "/effects/0/size");
  o = quiet(10);
  o.position_noise_mm = -1.0;
  EXPECT_EQ(pointer_of(o), "/position_noise_mm");
  o = quiet(10);
  o.screw_lead_mm = 0.0;
  EXPECT_EQ(pointer_of(o), "/screw_lead_mm");
}

// ---- Concealed effects (issue 12): each building block's signature, on a perfect machine
// measured without noise, so that the measured pose shows the effect alone.

namespace {

constexpr double kTwoPi = 2.0 * 3.14159265358979323846;

ConcealedEffect concealed_effect(const std::string& name, SynthesisSite site, const std::string& target,
                                 std::vector<int> legs, double size, std::vector<SignalFactor> factors) {
  ConcealedEffect e;
  e.effect = name;
  e.site = site;
  e.target = target;
  e.legs = std::move(legs);
  e.size = size;
  e.factors = std::move(factors);
  return e;
}

SignalFactor signal_factor(const std::string& signal, SignalForm form = SignalForm::linear, double constant = 0.0) {
  SignalFactor f;
  f.signal = signal;
  f.form = form;
  // The constant goes where the form reads it (a constant the form does not use is an error).
  if (form == SignalForm::sine || form == SignalForm::cosine) f.period = constant;
  else if (form == SignalForm::saturating || form == SignalForm::decay || form == SignalForm::lag) f.time_constant = constant;
  else if (form == SignalForm::step) f.threshold = constant;
  return f;
}

// The real joints' departure from the commanded ones: IK of the measured pose minus q.
JointVector joint_error(const Geometry& g, const RecordedStop& stop) {
  const Pose X = Pose::from_euler(stop.measured_pose.head<3>(), stop.measured_pose.tail<3>());
  return inverse_kinematics(g, X, false).q_mm - stop.q_mm;
}

double true_temperature_rise_K(double t_s) {
  return 4.0 * (1.0 - std::exp(-t_s / 3600.0)) + 0.3 * std::sin(kTwoPi * t_s / 1700.0);
}

Vector3 fk_position(const Geometry& g, const JointVector& q) { return forward_kinematics(g, q).pose->position_B_mm; }

}  // namespace

TEST(RecordingSynthesis, LegSiteMovesTheListedJointsBySizeTimesItsFactors) {
  SynthesisOptions o = quiet(120);
  SignalFactor windup = signal_factor("reversal_travel_mm", SignalForm::saturating, 20.0);
  o.concealed = {concealed_effect("q_squared", SynthesisSite::leg, "joint_mm", {1}, 2e-5, {signal_factor("q_mm", SignalForm::square)}),
                 concealed_effect("windup", SynthesisSite::leg, "joint_mm", {4}, -0.02, {signal_factor("direction"), windup})};
  const Geometry g = paper_prototype();
  const SynthesizedRecording s = synthesize_recording(g, o);
  JointVector previous = JointVector::Zero(), reversal = JointVector::Zero(), direction = JointVector::Ones();
  double largest_windup = 0.0;
  for (const RecordedStop& stop : s.recording.stops) {
    for (int i = 0; i < kLegCount; ++i) {
      const double move = stop.q_mm[i] - previous[i];
      if (std::abs(move) > 1e-9) {
        const double sign = move > 0.0 ? 1.0 : -1.0;
        if (sign != direction[i]) reversal[i] = previous[i];
        direction[i] = sign;
      }
    }
    previous = stop.q_mm;
    const JointVector e = joint_error(g, stop);
    EXPECT_NEAR(e[1], 2e-5 * stop.q_mm[1] * stop.q_mm[1], 1e-9);
    const double expected = -0.02 * direction[4] * (1.0 - std::exp(-std::abs(stop.q_mm[4] - reversal[4]) / 20.0));
    EXPECT_NEAR(e[4], expected, 1e-9);
    largest_windup = std::max(largest_windup, std::abs(expected));
    for (int i : {0, 2, 3, 5}) EXPECT_NEAR(e[i], 0.0, 1e-9);
  }
  EXPECT_GT(largest_windup, 0.01);  // the effect is really there, not only the formula
}

TEST(RecordingSynthesis, PeriodicPhasesAreDrawnPerLegAndWrittenToTheTruth) {
  SynthesisOptions o = quiet(80);
  SignalFactor sine = signal_factor("q_mm", SignalForm::sine, 5.0);
  sine.draw_phase = true;
  o.concealed = {concealed_effect("lead_periodic", SynthesisSite::leg, "joint_mm", {0, 3}, 0.008, {sine})};
  const Geometry g = paper_prototype();
  const SynthesizedRecording s = synthesize_recording(g, o);
  ASSERT_EQ(s.truth.concealed_phase_rad.size(), 1u);
  const JointVector phase = s.truth.concealed_phase_rad[0][0];
  EXPECT_GT(std::abs(phase[0] - phase[3]), 1e-3);
  for (const RecordedStop& stop : s.recording.stops) {
    const JointVector e = joint_error(g, stop);
    EXPECT_NEAR(e[0], 0.008 * std::sin(kTwoPi * stop.q_mm[0] / 5.0 + phase[0]), 1e-9);
    EXPECT_NEAR(e[3], 0.008 * std::sin(kTwoPi * stop.q_mm[3] / 5.0 + phase[3]), 1e-9);
    EXPECT_NEAR(e[1], 0.0, 1e-9);
  }
  o.seed = 2;
  EXPECT_NE(synthesize_recording(g, o).truth.concealed_phase_rad[0][0], phase);
}

TEST(RecordingSynthesis, AllLegsSiteSharesOneCoefficientOverEachLegsOwnSignal) {
  SynthesisOptions o = quiet(60);
  o.concealed = {concealed_effect("servo_lag", SynthesisSite::all_legs, "joint_mm", {}, -0.0015,
                                  {signal_factor("velocity_mm_per_s")})};
  const Geometry g = paper_prototype();
  const SynthesizedRecording s = synthesize_recording(g, o);
  JointVector previous = JointVector::Zero();
  for (const RecordedStop& stop : s.recording.stops) {
    const JointVector move = stop.q_mm - previous;
    previous = stop.q_mm;
    const JointVector velocity = 20.0 * move / move.cwiseAbs().maxCoeff();  // 20 mm/s on the longest move
    const JointVector e = joint_error(g, stop);
    for (int i = 0; i < kLegCount; ++i) EXPECT_NEAR(e[i], -0.0015 * velocity[i], 1e-9);
  }
}

TEST(RecordingSynthesis, TimeFormsFollowTheClockAndTheTrueTemperature) {
  SynthesisOptions o = quiet(200);
  o.concealed = {concealed_effect("warmup", SynthesisSite::leg, "joint_mm", {2}, 0.02,
                                  {signal_factor("t_s", SignalForm::saturating, 1200.0)}),
                 concealed_effect("lagging", SynthesisSite::leg, "joint_mm", {5}, 0.005,
                                  {signal_factor("temperature_rise_K", SignalForm::lag, 900.0)})};
  const Geometry g = paper_prototype();
  const SynthesizedRecording s = synthesize_recording(g, o);
  double lag = 0.0, t_previous = 0.0;
  for (size_t k = 0; k < s.recording.stops.size(); ++k) {
    const double t = s.recording.time_s[k];
    lag += (true_temperature_rise_K(t) - lag) * (1.0 - std::exp(-(t - t_previous) / 900.0));
    t_previous = t;
    const JointVector e = joint_error(g, s.recording.stops[k]);
    EXPECT_NEAR(e[2], 0.02 * (1.0 - std::exp(-t / 1200.0)), 1e-9);
    EXPECT_NEAR(e[5], 0.005 * lag, 1e-9);
  }
  // The lagged temperature trails the recorded one during the warm-up.
  const double t_end = s.recording.time_s.back();
  EXPECT_LT(lag, true_temperature_rise_K(t_end));
  EXPECT_GT(lag, 0.5);
}

TEST(RecordingSynthesis, GeometrySiteMovesTheBaseAnchorsRadiallyWithTemperature) {
  SynthesisOptions o = quiet(300);  // ~50 min: ~2.5 K of the warm-up
  o.concealed = {concealed_effect("base_expansion", SynthesisSite::geometry, "base_radial_mm", {}, 0.010,
                                  {signal_factor("temperature_rise_K")})};
  const Geometry g = paper_prototype();
  const SynthesizedRecording s = synthesize_recording(g, o);
  Vector3 centre = Vector3::Zero();
  for (const Leg& leg : g.legs) centre += leg.base_anchor_B_mm / kLegCount;
  double largest = 0.0;
  for (size_t k = 0; k < s.recording.stops.size(); ++k) {
    Geometry grown = g;
    for (Leg& leg : grown.legs) {
      Vector3 out = leg.base_anchor_B_mm - centre;
      out.z() = 0.0;
      leg.base_anchor_B_mm += 0.010 * true_temperature_rise_K(s.recording.time_s[k]) * out.normalized();
    }
    const Vector3 expected = fk_position(grown, s.recording.stops[k].q_mm);
    EXPECT_LT((s.recording.stops[k].measured_pose.head<3>() - expected).norm(), 1e-9);
    largest = std::max(largest, (expected - fk_position(g, s.recording.stops[k].q_mm)).norm());
  }
  EXPECT_GT(largest, 0.005);
}

TEST(RecordingSynthesis, PlatformSiteTurnsThePlatformAboutItsOwnAxis) {
  SynthesisOptions o = quiet(40);
  o.concealed = {concealed_effect("twist", SynthesisSite::platform, "rz_rad", {}, 8e-7, {signal_factor("load_N")})};
  const Geometry g = paper_prototype();
  const SynthesizedRecording s = synthesize_recording(g, o);
  const Covariate* load = s.recording.covariate("load_N");
  ASSERT_TRUE(load);
  for (size_t k = 0; k < s.recording.stops.size(); ++k) {
    const Pose X = *forward_kinematics(g, s.recording.stops[k].q_mm).pose;
    const Vector6 m = s.recording.stops[k].measured_pose;
    const Matrix3 R_measured = Pose::from_euler(m.head<3>(), m.tail<3>()).R_BP;
    const Matrix3 R_twist = X.R_BP.transpose() * R_measured;  // in the platform frame
    EXPECT_NEAR(std::atan2(R_twist(1, 0), R_twist(0, 0)), 8e-7 * load->values[k], 1e-9);
    EXPECT_LT((m.head<3>() - X.position_B_mm).norm(), 1e-9);
  }
}

TEST(RecordingSynthesis, MeasurementSiteOffsetsScalesLagsAndShiftsTheReadings) {
  const Geometry g = paper_prototype();
  const Vector3 home = g.home.position_B_mm;
  SynthesisOptions o = quiet(300);
  SignalFactor from_250 = signal_factor("stop_index", SignalForm::step, 250.0);
  o.concealed = {concealed_effect("drift", SynthesisSite::measurement, "frame_x_mm", {}, 0.025, {signal_factor("t_h")})};
  const SynthesizedRecording drift = synthesize_recording(g, o);
  o.concealed = {concealed_effect("scale", SynthesisSite::measurement, "frame_scale", {}, 5e-4, {})};
  const SynthesizedRecording scale = synthesize_recording(g, o);
  o.concealed = {concealed_effect("lag", SynthesisSite::measurement, "timing_lag", {}, 0.001, {})};
  const SynthesizedRecording lag = synthesize_recording(g, o);
  o.concealed = {concealed_effect("shift", SynthesisSite::measurement, "row_shift", {}, 1.0, {from_250})};
  const SynthesizedRecording shift = synthesize_recording(g, o);
  const SynthesizedRecording clean = synthesize_recording(g, quiet(300));
  for (size_t k = 0; k < 300; ++k) {
    const JointVector& q = clean.recording.stops[k].q_mm;
    const Vector3 p = fk_position(g, q);
    const Vector3 p_previous = k == 0 ? home : fk_position(g, clean.recording.stops[k - 1].q_mm);
    const Vector3 expected_drift = p + Vector3(0.025 * drift.recording.time_s[k] / 3600.0, 0.0, 0.0);
    EXPECT_LT((drift.recording.stops[k].measured_pose.head<3>() - expected_drift).norm(), 1e-9);
    EXPECT_LT((scale.recording.stops[k].measured_pose.head<3>() - (home + (1.0 + 5e-4) * (p - home))).norm(), 1e-9);
    EXPECT_LT((lag.recording.stops[k].measured_pose.head<3>() - (p + 0.001 * (p_previous - p))).norm(), 1e-9);
    const size_t source = k >= 250 ? k - 1 : k;
    EXPECT_LT((shift.recording.stops[k].measured_pose - clean.recording.stops[source].measured_pose).norm(), 1e-9) << k;
    EXPECT_EQ(shift.recording.stops[k].q_mm, q);
  }
  EXPECT_GT(0.025 * drift.recording.time_s.back() / 3600.0, 0.02);
}

TEST(RecordingSynthesis, GaussianFormIsABumpAboutItsCentreAndEveryFormReadsTheSignalFromItsCentre) {
  // Leg 2: size · exp(−((t − 1500 s)/400 s)²), a bump in time; leg 5: size · (q − 10 mm).
  SynthesisOptions o = quiet(200);
  SignalFactor bump = signal_factor("t_s", SignalForm::gaussian);
  bump.centre = 1500.0;
  bump.scale = 400.0;
  SignalFactor shifted = signal_factor("q_mm");
  shifted.centre = 10.0;
  o.concealed = {concealed_effect("bump", SynthesisSite::leg, "joint_mm", {2}, 0.01, {bump}),
                 concealed_effect("shifted", SynthesisSite::leg, "joint_mm", {5}, 2e-4, {shifted})};
  const Geometry g = paper_prototype();
  const SynthesizedRecording s = synthesize_recording(g, o);
  double near_centre = 0.0, far = 0.0;
  for (size_t k = 0; k < s.recording.stops.size(); ++k) {
    const RecordedStop& stop = s.recording.stops[k];
    const double u = (s.recording.time_s[k] - 1500.0) / 400.0;
    const JointVector e = joint_error(g, stop);
    EXPECT_NEAR(e[2], 0.01 * std::exp(-u * u), 1e-9);
    EXPECT_NEAR(e[5], 2e-4 * (stop.q_mm[5] - 10.0), 1e-9);
    for (int i : {0, 1, 3, 4}) EXPECT_NEAR(e[i], 0.0, 1e-9);
    double& slot = std::abs(u) < 0.3 ? near_centre : far;
    slot = std::max(slot, std::abs(e[2]));
  }
  EXPECT_GT(near_centre, 0.009);  // the bump is visited, and it is a bump
  EXPECT_LT(far, near_centre);
}

TEST(RecordingSynthesis, PoseMoveSignalsAreTheCommandedPoseChangeIntoTheStop) {
  // The instrument's y reading shifted by c times the commanded z move into the stop.
  SynthesisOptions o = quiet(60);
  o.concealed = {concealed_effect("cross_talk", SynthesisSite::measurement, "frame_y_mm", {}, 1e-3,
                                  {signal_factor("pose_move_z_mm")})};
  const Geometry g = paper_prototype();
  const SynthesizedRecording s = synthesize_recording(g, o);
  Vector6 previous = g.home.components();
  double largest = 0.0;
  for (const RecordedStop& stop : s.recording.stops) {
    const Pose X = *forward_kinematics(g, stop.q_mm).pose;
    const double move_z = X.components()[2] - previous[2];
    previous = X.components();
    const Vector3 expected = X.position_B_mm + Vector3(0.0, 1e-3 * move_z, 0.0);
    EXPECT_LT((stop.measured_pose.head<3>() - expected).norm(), 1e-9);
    largest = std::max(largest, std::abs(1e-3 * move_z));
  }
  EXPECT_GT(largest, 0.02);
}

TEST(RecordingSynthesis, GeometrySiteMovesTheBaseAnchorsTangentially) {
  // Every anchor turned about the anchors' centroid (z × radial) by c·ΔT.
  SynthesisOptions o = quiet(120);
  o.concealed = {concealed_effect("turn", SynthesisSite::geometry, "base_tangential_mm", {}, 0.01,
                                  {signal_factor("temperature_rise_K")})};
  const Geometry g = paper_prototype();
  const SynthesizedRecording s = synthesize_recording(g, o);
  Vector3 centre = Vector3::Zero();
  for (const Leg& leg : g.legs) centre += leg.base_anchor_B_mm / kLegCount;
  double largest = 0.0;
  for (size_t k = 0; k < s.recording.stops.size(); ++k) {
    Geometry turned = g;
    for (Leg& leg : turned.legs) {
      Vector3 out = leg.base_anchor_B_mm - centre;
      out.z() = 0.0;
      leg.base_anchor_B_mm += 0.01 * true_temperature_rise_K(s.recording.time_s[k]) * Vector3::UnitZ().cross(out.normalized());
    }
    const Vector3 expected = fk_position(turned, s.recording.stops[k].q_mm);
    EXPECT_LT((s.recording.stops[k].measured_pose.head<3>() - expected).norm(), 1e-9);
    largest = std::max(largest, (expected - fk_position(g, s.recording.stops[k].q_mm)).norm());
  }
  EXPECT_GT(largest, 0.002);
}

TEST(RecordingSynthesis, WithoutConcealedEffectsTheExampleRecordingsAreReproducedExactly) {
  // examples/recordings/recording-d.csv and -e.csv were written by the synthesizer before the
  // concealed effects existed (scripts/make-example-recordings.sh): same options, same numbers.
  struct Example {
    const char* file;
    std::uint64_t seed;
    HiddenEffect effect;
  };
  for (const Example& x : {Example{"recording-d.csv", 104, {"compliance", {0, 5}, 0.0004}},
                           Example{"recording-e.csv", 105, {"thermal_growth", {3}, 0.004}}}) {
    SynthesisOptions o;
    o.stops = 600;
    o.seed = x.seed;
    o.geometric_errors = paper_tolerances(StudySource::combined);
    o.effects = {x.effect};
    const std::string regenerated = io::recording_to_csv(synthesize_recording(paper_prototype(), o).recording);
    std::ifstream in(std::string(HEXAGLIDE_TEST_DATA_DIR) + "/../../examples/recordings/" + x.file);
    ASSERT_TRUE(in) << x.file;
    std::stringstream text;
    text << in.rdbuf();
    auto data_lines = [](const std::string& t) {
      std::string out, line;
      std::stringstream s(t);
      while (std::getline(s, line)) {
        if (!line.empty() && line[0] != '#') out += line + "\n";
      }
      return out;
    };
    EXPECT_EQ(data_lines(regenerated), data_lines(text.str())) << x.file;
  }
}

TEST(RecordingSynthesis, BadConcealedEffectsNameTheirField) {
  SynthesisOptions o = quiet(10);
  ConcealedEffect e = concealed_effect("x", SynthesisSite::leg, "joint_mm", {1}, 0.01, {signal_factor("q_mm")});
  o.concealed = {e};
  EXPECT_EQ(pointer_of(o), "(no error)");
  o.concealed[0].factors[0].signal = "humidity";
  EXPECT_EQ(pointer_of(o), "/concealed/0/factors/0/signal");
  o.concealed = {e};
  o.concealed[0].target = "bar_length_mm";
  EXPECT_EQ(pointer_of(o), "/concealed/0/target");
  o.concealed = {e};
  o.concealed[0].legs = {};
  EXPECT_EQ(pointer_of(o), "/concealed/0/legs");
  o.concealed = {e};
  o.concealed[0].legs = {1, 1};
  EXPECT_EQ(pointer_of(o), "/concealed/0/legs/1");
  o.concealed = {concealed_effect("p", SynthesisSite::platform, "z_mm", {2}, 0.01, {})};
  EXPECT_EQ(pointer_of(o), "/concealed/0/legs");
  o.concealed = {concealed_effect("p", SynthesisSite::platform, "z_mm", {}, 0.01, {signal_factor("q_mm")})};
  EXPECT_EQ(pointer_of(o), "/concealed/0/factors/0/signal");
  o.concealed = {concealed_effect("s", SynthesisSite::leg, "joint_mm", {0}, 0.01, {signal_factor("q_mm", SignalForm::sine, 0.0)})};
  EXPECT_EQ(pointer_of(o), "/concealed/0/factors/0/period");
  o.concealed = {concealed_effect("s", SynthesisSite::leg, "joint_mm", {0}, 0.01, {signal_factor("t_s", SignalForm::lag, -1.0)})};
  EXPECT_EQ(pointer_of(o), "/concealed/0/factors/0/time_constant");
  o.concealed = {concealed_effect("s", SynthesisSite::leg, "joint_mm", {0}, NAN, {})};
  EXPECT_EQ(pointer_of(o), "/concealed/0/size");
  o.concealed = {concealed_effect("s", SynthesisSite::leg, "joint_mm", {0}, 0.01, {signal_factor("q_mm", SignalForm::gaussian)})};
  o.concealed[0].factors[0].scale = 0.0;
  EXPECT_EQ(pointer_of(o), "/concealed/0/factors/0/scale");
  o.concealed[0].factors[0].scale = 5.0;
  o.concealed[0].factors[0].centre = INFINITY;
  EXPECT_EQ(pointer_of(o), "/concealed/0/factors/0/centre");
  o.concealed[0].factors[0].centre = 0.0;
  o.concealed[0].factors[0].time_constant = 12.0;  // a gaussian's width is its scale
  EXPECT_EQ(pointer_of(o), "/concealed/0/factors/0/time_constant");
  o.concealed = {concealed_effect("s", SynthesisSite::leg, "joint_mm", {0}, 0.01, {signal_factor("q_mm", SignalForm::step, 3.0)})};
  o.concealed[0].factors[0].period = 10.0;
  EXPECT_EQ(pointer_of(o), "/concealed/0/factors/0/period");
  o.concealed = {concealed_effect("s", SynthesisSite::leg, "joint_mm", {0}, 0.01, {signal_factor("q_mm", SignalForm::linear)})};
  o.concealed[0].factors[0].threshold = 3.0;
  EXPECT_EQ(pointer_of(o), "/concealed/0/factors/0/threshold");
  o.concealed[0].factors[0].threshold = 0.0;
  o.concealed[0].factors[0].scale = 2.0;
  EXPECT_EQ(pointer_of(o), "/concealed/0/factors/0/scale");
  o.concealed[0].factors[0].scale = 1.0;
  o.concealed[0].factors[0].draw_phase = true;
  EXPECT_EQ(pointer_of(o), "/concealed/0/factors/0/phase_deg");
  o.concealed = {concealed_effect("p", SynthesisSite::measurement, "frame_x_mm", {}, 0.01, {signal_factor("pose_move_x_mm")})};
  EXPECT_EQ(pointer_of(o), "(no error)");  // a pose signal of no particular leg
  EXPECT_EQ(signal_family_of("pose_move_rz_rad"), "velocity");
  EXPECT_THROW(synthesis_site_from_string("frame", "/site"), InvalidInput);
  EXPECT_THROW(signal_form_from_string("exp", "/form"), InvalidInput);
}

TEST(RecordingSynthesis, ProgressIsReportedPerStopAndFalseKeepsTheStopsDone) {
  SynthesisOptions o;
  o.stops = 40;
  const SynthesizedRecording plain = synthesize_recording(paper_prototype(), o);
  int calls = 0;
  const SynthesizedRecording hooked = synthesize_recording(paper_prototype(), o, [&](int done, int total) {
    EXPECT_EQ(total, 40);
    EXPECT_EQ(done, ++calls);
    return true;
  });
  EXPECT_EQ(calls, 40);
  EXPECT_FALSE(hooked.cancelled);
  EXPECT_EQ(io::recording_to_csv(hooked.recording), io::recording_to_csv(plain.recording));
  const SynthesizedRecording stopped =
      synthesize_recording(paper_prototype(), o, [](int done, int) { return done < 12; });
  EXPECT_TRUE(stopped.cancelled);
  ASSERT_EQ(stopped.recording.stops.size(), 12u);
  ASSERT_EQ(stopped.recording.time_s.size(), 12u);
  for (const Covariate& c : stopped.recording.covariates) EXPECT_EQ(c.values.size(), 12u);
  for (size_t k = 0; k < 12; ++k) {
    EXPECT_EQ(stopped.recording.stops[k].q_mm, plain.recording.stops[k].q_mm);
    EXPECT_EQ(stopped.recording.stops[k].measured_pose, plain.recording.stops[k].measured_pose);
  }
}
