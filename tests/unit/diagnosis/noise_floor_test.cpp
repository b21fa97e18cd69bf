#include "hexaglide/diagnosis/noise_floor.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <stdexcept>

#include "hexaglide/invalid_input.hpp"
#include "hexaglide/units.hpp"

using namespace hexaglide;

namespace {

// Residuals made here, independently of any fit: a smooth function of q plus Gaussian noise.
struct Series {
  std::vector<JointVector> q;
  std::vector<double> t;
  std::vector<Vector3> r;
  std::vector<bool> valid;
};

Series random_stops(int n, double sigma, unsigned seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(-40.0, 40.0);
  std::normal_distribution<double> noise(0.0, sigma);
  Series s;
  for (int k = 0; k < n; ++k) {
    JointVector q;
    for (int i = 0; i < 6; ++i) q[i] = u(rng);
    s.q.push_back(q);
    s.t.push_back(10.0 * k);
    s.r.push_back(Vector3(noise(rng), noise(rng), noise(rng)));
    s.valid.push_back(true);
  }
  return s;
}

}  // namespace

TEST(NoiseFloor, DifferenceEstimateOfPureNoiseIsTheNoise) {
  for (unsigned seed : {1u, 2u, 3u}) {
    const Series s = random_stops(1000, 0.005, seed);
    int used = 0;
    const double sigma = difference_noise_estimate(s.q, s.t, s.r, s.valid, 4, &used);
    EXPECT_EQ(used, 1000);
    EXPECT_NEAR(sigma, 0.005, 0.0005) << "seed " << seed;
  }
}

TEST(NoiseFloor, DifferencesBetweenNeighbouringStopsRemoveASmoothSignal) {
  // A slow sweep (stops 0.2 mm apart): a 50 um signal smooth in q and t barely changes between
  // neighbours, so the estimate stays at the 5 um noise; the plain residual RMS would not.
  std::mt19937_64 rng(7);
  std::normal_distribution<double> noise(0.0, 0.005);
  Series s;
  for (int k = 0; k < 800; ++k) {
    JointVector q = JointVector::Constant(-40.0 + 0.1 * k);
    q[1] = 20.0 * std::sin(0.01 * k);
    s.q.push_back(q);
    s.t.push_back(5.0 * k);
    const double smooth = 0.05 * std::sin(q[0] / 8.0);
    s.r.push_back(Vector3(smooth + noise(rng), -smooth + noise(rng), 0.5 * smooth + noise(rng)));
    s.valid.push_back(true);
  }
  const double sigma = difference_noise_estimate(s.q, s.t, s.r, s.valid, 4);
  EXPECT_NEAR(sigma, 0.005, 0.0008);
  double rms = 0.0;
  for (const Vector3& r : s.r) rms += r.squaredNorm() / 3.0;
  EXPECT_GT(std::sqrt(rms / s.r.size()), 4 * 0.005);  // the signal is there
}

TEST(NoiseFloor, RepeatedStopsGiveThePooledScatter) {
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> u(-30.0, 30.0);
  std::normal_distribution<double> noise(0.0, 0.004);
  Recording rec;
  for (int g = 0; g < 60; ++g) {
    JointVector q;
    for (int i = 0; i < 6; ++i) q[i] = u(rng);
    for (int rep = 0; rep < 3; ++rep) {
      RecordedStop s;
      s.q_mm = q;
      // Each group is approached by the same move (a different stop first), so the direction matches.
      s.measured_pose.head<3>() = Vector3(q[0] * 0.1 + noise(rng), q[1] + noise(rng), 300.0 + noise(rng));
      RecordedStop away;
      away.q_mm = q - JointVector::Constant(5.0);
      away.measured_pose.head<3>() = Vector3(noise(rng), noise(rng), 300.0 + noise(rng));
      rec.stops.push_back(away);
      rec.stops.push_back(s);
    }
  }
  const MotionHistory h = motion_history(rec);
  int groups = 0, dof = 0;
  const double sigma = repeated_stops_noise_estimate(rec, h, 1e-4, &groups, &dof);
  // Every target is reached from below (direction +1 on every leg): 60 groups of 3. The "away"
  // stops of a group repeat too when approached the same way (reps 2 and 3, from the target).
  EXPECT_GE(groups, 120);
  EXPECT_GE(dof, 60 * 3 * 2 + 60 * 3);
  EXPECT_NEAR(sigma, 0.004, 0.0004);
  // Different directions of travel are not the same stop: with the direction ignored (a joint
  // that only ever moves up) the groups would merge; here they do not.
  Recording one_way;
  for (int k = 0; k < 4; ++k) {
    RecordedStop s;
    s.q_mm = JointVector::Constant(k % 2 == 0 ? 0.0 : 1.0);
    s.measured_pose.head<3>() = Vector3(0, 0, k < 2 ? 0.0 : 1.0);
    one_way.stops.push_back(s);
  }
  int g2 = 0, d2 = 0;
  repeated_stops_noise_estimate(one_way, motion_history(one_way), 1e-4, &g2, &d2);
  EXPECT_EQ(g2, 1);  // stops 1 and 3 (q = 1, reached from below); stop 0 (no move yet) and 2 (from above) differ
  EXPECT_EQ(d2, 3);
}

TEST(NoiseFloor, DeclaredNoiseIsUsedAndTheOthersReported) {
  const Series s = random_stops(300, 0.005, 4);
  Recording rec;
  for (size_t k = 0; k < s.q.size(); ++k) {
    RecordedStop stop;
    stop.q_mm = s.q[k];
    rec.stops.push_back(stop);
  }
  const MotionHistory h = motion_history(rec);
  NoiseFloorOptions o;
  o.declared_position_mm = 0.002;
  const NoiseFloor f = estimate_noise_floor(rec, h, s.r, s.valid, o);
  EXPECT_EQ(f.method, "declared");
  EXPECT_EQ(f.position_mm, 0.002);
  EXPECT_NEAR(f.difference_mm, 0.005, 0.001);
  EXPECT_TRUE(std::isnan(f.repeated_stops_mm));
  EXPECT_NE(f.text.find("declared"), std::string::npos);
  o.declared_position_mm = 0.0;
  const NoiseFloor g = estimate_noise_floor(rec, h, s.r, s.valid, o);
  EXPECT_EQ(g.method, "difference");
  EXPECT_EQ(g.position_mm, g.difference_mm);
  o.declared_position_mm = -1.0;
  try {
    estimate_noise_floor(rec, h, s.r, s.valid, o);
    FAIL() << "negative noise accepted";
  } catch (const InvalidInput& e) {
    EXPECT_EQ(e.pointer(), "/measurement_noise_mm");
  }
}

TEST(NoiseFloor, RotationFloorIsEstimatedFromTheRotationResidualInDegrees) {
  const double sigma_rad = 5e-5;
  const Series s = random_stops(800, sigma_rad, 11);  // the "residual" here is the rotation residual (rad)
  Recording recording;
  recording.time_s = s.t;
  for (const JointVector& q : s.q) {
    RecordedStop stop;
    stop.q_mm = q;
    recording.stops.push_back(stop);
  }
  const MotionHistory history = motion_history(recording);
  NoiseFloor floor;
  estimate_rotation_noise_floor(floor, recording, history, s.r, s.valid);
  EXPECT_EQ(floor.rotation_method, "difference");
  EXPECT_NEAR(floor.rotation_deg / (sigma_rad * 180.0 / 3.14159265358979), 1.0, 0.1);
  // The final model's residual can only lower a difference floor.
  std::vector<Vector3> doubled = s.r;
  for (Vector3& r : doubled) r *= 2.0;
  const double before = floor.rotation_deg;
  refine_rotation_noise_floor(floor, recording, history, doubled, s.valid);
  EXPECT_EQ(floor.rotation_deg, before);
  EXPECT_NEAR(floor.rotation_difference_final_deg, 2.0 * before, 0.2 * before);
  // No rotation measured: no rotation floor.
  NoiseFloor none;
  estimate_rotation_noise_floor(none, recording, history, s.r, std::vector<bool>(s.r.size(), false));
  EXPECT_TRUE(std::isnan(none.rotation_deg));
  EXPECT_TRUE(none.rotation_method.empty());
}

namespace {

// Random stops with their pairing signals made here: joints, time, each leg's direction of
// travel (the sign of its last move) and the signs of a commanded pose move drawn independently.
struct Stops {
  DifferenceSignals signals;
  std::vector<Vector3> r;
  std::vector<bool> valid;
};

Stops random_stops_with_history(int n, double sigma, unsigned seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(-40.0, 40.0);
  std::normal_distribution<double> noise(0.0, sigma);
  Stops s;
  Recording rec;
  for (int k = 0; k < n; ++k) {
    RecordedStop stop;
    for (int i = 0; i < 6; ++i) stop.q_mm[i] = u(rng);
    rec.stops.push_back(stop);
    s.signals.q_mm.push_back(stop.q_mm);
    s.signals.time_s.push_back(9.0 * k);
    Vector6 sign;
    for (int c = 0; c < 6; ++c) sign[c] = u(rng) > 0.0 ? 1.0 : -1.0;
    s.signals.pose_move_sign.push_back(sign);
    s.r.push_back(Vector3(noise(rng), noise(rng), noise(rng)));
    s.valid.push_back(true);
  }
  s.signals.direction = motion_history(rec).direction;
  return s;
}

const DifferenceCandidate& pairing(const DifferenceEstimate& e, const std::string& name) {
  for (const DifferenceCandidate& c : e.candidates) {
    if (c.pairing == name) return c;
  }
  throw std::runtime_error("no pairing " + name);
}

}  // namespace

TEST(NoiseFloor, EveryPairingEstimatesPureNoiseAndTheSmallestIsAFewPercentLow) {
  double sum = 0.0;
  const int seeds = 10;
  for (unsigned seed = 1; seed <= seeds; ++seed) {
    const Stops s = random_stops_with_history(500, 0.005, 100 + seed);
    const DifferenceEstimate e = robust_difference_noise_estimate(s.signals, s.r, s.valid);
    // time, six legs' travel, leg directions, pose move signs, joint and time, all signals
    ASSERT_EQ(e.candidates.size(), 11u);
    for (const DifferenceCandidate& c : e.candidates) {
      EXPECT_GE(c.pseudo_residuals, 300) << c.pairing;
      // Each pairing alone is unbiased: within 4 of its standard errors (0.80·σ·sqrt(2/(3N))).
      EXPECT_NEAR(c.sigma, 0.005, 4.0 * c.standard_error) << c.pairing << " seed " << seed;
      EXPECT_NEAR(c.standard_error / c.sigma, 0.80 * std::sqrt(2.0 / (3.0 * c.pseudo_residuals)), 1e-3);
    }
    EXPECT_GE(e.consistent.size(), 9u) << "on pure noise the pairings agree";
    // No signal predicts pure noise: the all-signal pairing's bias bound is a small fraction of σ
    // (a slope passes its 3-standard-error gate by chance among the ~25 signals now and then).
    EXPECT_LT(pairing(e, "all_signals").bias_bound, 0.1 * 0.005) << "seed " << seed;
    sum += e.sigma / 0.005;
  }
  // The smallest of eleven correlated estimates: low by a few per cent on average, never by 20 %.
  EXPECT_GT(sum / seeds, 0.93);
  EXPECT_LT(sum / seeds, 1.0);
}

TEST(NoiseFloor, ADeadBandThatChangesAlongOneScrewDoesNotInflateTheFloor) {
  // dir·15 um·exp(−(q/20 mm)²) on leg 4, seen along a fixed direction of the position residual:
  // it does not cancel between stops near in joint space (their directions differ), and it
  // cancels along leg 4's travel among stops reached moving the same way.
  Stops s = random_stops_with_history(500, 0.005, 21);
  const Vector3 along = Vector3(0.6, -0.3, 0.75).normalized();
  for (size_t k = 0; k < s.r.size(); ++k) {
    const double q = s.signals.q_mm[k][3];
    s.r[k] += along * 0.015 * s.signals.direction[k][3] * std::exp(-std::pow(q / 20.0, 2));
  }
  const DifferenceEstimate e = robust_difference_noise_estimate(s.signals, s.r, s.valid);
  EXPECT_GT(pairing(e, "joint_and_time").sigma, 1.3 * 0.005);  // the classic estimate is fooled
  EXPECT_GT(pairing(e, "time").sigma, 1.3 * 0.005);
  EXPECT_EQ(e.pairing, "leg4_travel");
  EXPECT_LT(e.sigma, 1.1 * 0.005);
  EXPECT_GT(e.sigma, 0.9 * 0.005);
}

TEST(NoiseFloor, ATrackerMovingOnACycleInTimeDoesNotInflateTheFloor) {
  // The instrument frame rising and falling by 24 um on a 15-minute cycle (stops 9 s apart).
  Stops s = random_stops_with_history(500, 0.005, 22);
  for (size_t k = 0; k < s.r.size(); ++k) s.r[k].z() += 0.024 * std::sin(2.0 * kPi * s.signals.time_s[k] / 900.0 + 0.4);
  const DifferenceEstimate e = robust_difference_noise_estimate(s.signals, s.r, s.valid);
  EXPECT_GT(pairing(e, "joint_and_time").sigma, 1.5 * 0.005);
  EXPECT_EQ(e.pairing, "time");
  EXPECT_LT(e.sigma, 1.1 * 0.005);
}

TEST(NoiseFloor, APlayFollowingTheSignOfThePoseMoveDoesNotInflateTheFloor) {
  Stops s = random_stops_with_history(500, 0.005, 23);
  for (size_t k = 0; k < s.r.size(); ++k) s.r[k] += Vector3(0.0, 0.012, 0.004) * s.signals.pose_move_sign[k][5];
  const DifferenceEstimate e = robust_difference_noise_estimate(s.signals, s.r, s.valid);
  EXPECT_GT(pairing(e, "joint_and_time").sigma, 1.3 * 0.005);
  EXPECT_EQ(e.pairing, "pose_move_signs");
  EXPECT_LT(e.sigma, 1.1 * 0.005);
}

TEST(NoiseFloor, TheBiasUnderASmoothEffectIsTheMeanSquareOfItsInterpolationError) {
  // A smooth effect of time sampled coarsely (a 20 um sine with a period of 10 stops): the
  // three-point pseudo-residual keeps b_k = (f(t_{k−1}) + f(t_{k+1}))/2 − f(t_k), scaled by
  // 1/sqrt(1.5), = A·sin(ωt_k)·(cos(ωh) − 1)/sqrt(1.5) at equal spacing h. For pure noise
  // plus b the trimmed mean of e² is, to first order in b²/σ², (σ² + mean b²)·(the trimmed χ²₁
  // mean) — the estimate's bias is sqrt(σ² + mean b²) − σ (here b reaches 0.62 σ, where the
  // first order is good to 0.5 %).
  const double sigma = 0.005, amplitude = 0.020, h = 9.0, period = 10.0 * h;
  Stops s = random_stops_with_history(3000, sigma, 24);
  const double w = 2.0 * kPi / period;
  double mean_b2 = 0.0;
  for (size_t k = 0; k < s.r.size(); ++k) {
    const double t = s.signals.time_s[k];
    s.r[k] += Vector3::Constant(amplitude * std::sin(w * t));  // on every component
    const double b = amplitude * std::sin(w * t) * (std::cos(w * h) - 1.0) / std::sqrt(1.5);
    mean_b2 += b * b / s.r.size();
  }
  const DifferenceEstimate e = robust_difference_noise_estimate(s.signals, s.r, s.valid);
  const DifferenceCandidate& time = pairing(e, "time");
  const double predicted = std::sqrt(sigma * sigma + mean_b2);
  EXPECT_GT(predicted, 1.08 * sigma);  // the bias is there to be measured (about 9 %)
  EXPECT_NEAR(time.sigma, predicted, 3.0 * time.standard_error + 0.01 * predicted);
  // And it vanishes as the sampling gets finer: a period of 100 stops leaves < 0.1 %.
  Stops fine = random_stops_with_history(3000, sigma, 24);
  for (size_t k = 0; k < fine.r.size(); ++k) {
    fine.r[k] += Vector3::Constant(amplitude * std::sin(w / 10.0 * fine.signals.time_s[k]));
  }
  const DifferenceCandidate& fine_time = pairing(robust_difference_noise_estimate(fine.signals, fine.r, fine.valid), "time");
  EXPECT_NEAR(fine_time.sigma, sigma, 3.0 * fine_time.standard_error);
}

TEST(NoiseFloor, TooFewStopsGiveNoEstimateAndNoPairingIsTrustedBelowItsMinimum) {
  const Stops s = random_stops_with_history(5, 0.005, 25);
  EXPECT_TRUE(std::isnan(robust_difference_noise_estimate(s.signals, s.r, s.valid).sigma));
  const Stops m = random_stops_with_history(100, 0.005, 26);
  DifferenceOptions o;
  o.min_pseudo_residuals = 1000;
  const DifferenceEstimate e = robust_difference_noise_estimate(m.signals, m.r, m.valid, o);
  EXPECT_TRUE(std::isnan(e.sigma));
  EXPECT_FALSE(e.candidates.empty());  // the pairings are still reported
}

namespace {

// A load per stop (N), drawn here: a payload changed at every stop, 0–250 N.
std::vector<double> random_loads(int n, unsigned seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 250.0);
  std::vector<double> load(n);
  for (double& l : load) l = u(rng);
  return load;
}

}  // namespace

TEST(NoiseFloor, AFrictionGrowingWithTheLoadOnOneLegIsPairedOnDirectionAndLoad) {
  // −c·direction·load on leg 3 (c = 1.2e-4 mm/N: 30 um at 250 N), seen along a fixed direction of
  // the position residual, after a constant backlash took its mean out: c·dir·(load − mean). No
  // pairing of round 3 agrees on the load, so each keeps part of it; pairing on all signals at
  // once, weighted by what predicts the difference, does.
  for (unsigned seed : {31u, 32u, 33u}) {
    Stops s = random_stops_with_history(400, 0.006, seed);
    const std::vector<double> load = random_loads(400, seed + 100);
    s.signals.covariates = {{"load_N", load}};
    double mean = 0.0;
    for (double l : load) mean += l / load.size();
    const Vector3 along = Vector3(0.5, 0.4, -0.77).normalized();
    for (size_t k = 0; k < s.r.size(); ++k) s.r[k] += along * -1.2e-4 * s.signals.direction[k][2] * (load[k] - mean);
    const DifferenceEstimate e = robust_difference_noise_estimate(s.signals, s.r, s.valid);
    for (const DifferenceCandidate& c : e.candidates) {
      if (c.pairing != "all_signals") {
        EXPECT_GT(c.sigma, 1.2 * 0.006) << c.pairing << " seed " << seed;
      }
    }
    EXPECT_EQ(e.pairing, "all_signals") << "seed " << seed;
    EXPECT_LT(e.sigma, 1.2 * 0.006) << "seed " << seed;
    EXPECT_GT(e.sigma, 0.85 * 0.006) << "seed " << seed;
    const DifferenceCandidate& all = pairing(e, "all_signals");
    // The pairs were made to agree on the load: it weighs more than a signal that does not
    // predict the difference (weight 1).
    bool load_weighted = false;
    for (const auto& [name, weight] : all.signal_weights) load_weighted = load_weighted || (name == "load_N" && weight > 2.0);
    EXPECT_TRUE(load_weighted) << "seed " << seed;
    // The bias bound covers what the floor keeps of the effect.
    EXPECT_GE(all.bias_bound, 0.0);
    EXPECT_GE(all.bias_bound, all.sigma - 0.006 - 2.0 * all.standard_error)
        << "seed " << seed;
  }
}

TEST(NoiseFloor, AStepInTimeIsCancelledByPairingsInTime) {
  // A coupling that slips once: every stop after the slip is 25 um off along one direction.
  Stops s = random_stops_with_history(400, 0.006, 34);
  const Vector3 along = Vector3(0.2, -0.9, 0.4).normalized();
  for (size_t k = 0; k < s.r.size(); ++k) {
    if (s.signals.time_s[k] > 0.4 * s.signals.time_s.back()) s.r[k] += along * 0.025;
  }
  const DifferenceEstimate e = robust_difference_noise_estimate(s.signals, s.r, s.valid);
  EXPECT_GT(pairing(e, "leg_directions").sigma, 1.3 * 0.006);
  EXPECT_LT(e.sigma, 1.1 * 0.006);
  EXPECT_LT(pairing(e, "all_signals").sigma, 1.2 * 0.006);
}

TEST(NoiseFloor, AnInteractionOfTwoPoseMoveSignsIsPairedOnBoth) {
  Stops s = random_stops_with_history(400, 0.006, 35);
  for (size_t k = 0; k < s.r.size(); ++k) {
    s.r[k] += Vector3(0.0, 0.010, -0.006) * s.signals.pose_move_sign[k][0] * s.signals.pose_move_sign[k][4];
  }
  const DifferenceEstimate e = robust_difference_noise_estimate(s.signals, s.r, s.valid);
  EXPECT_GT(pairing(e, "joint_and_time").sigma, 1.3 * 0.006);
  EXPECT_LT(pairing(e, "all_signals").sigma, 1.15 * 0.006);
  EXPECT_LT(e.sigma, 1.1 * 0.006);
}

namespace {

// random_stops_with_history with commanded poses drawn independently of the joints (x, y, z
// ±60 mm, rotations ±0.05 rad) and a load column uniform in 0–250 N.
Stops random_stops_with_poses(int n, double sigma, unsigned seed) {
  Stops s = random_stops_with_history(n, sigma, seed);
  std::mt19937_64 rng(seed + 1000);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  Covariate load{"load_N", {}};
  for (int k = 0; k < n; ++k) {
    Vector6 p;
    for (int c = 0; c < 6; ++c) p[c] = (c < 3 ? 60.0 : 0.05) * u(rng);
    s.signals.pose.push_back(p);
    load.values.push_back(125.0 * (1.0 + u(rng)));
  }
  s.signals.covariates.push_back(std::move(load));
  return s;
}

}  // namespace

TEST(NoiseFloor, PairingsAlongThePoseAndTheCovariatesEstimatePureNoise) {
  double sum = 0.0;
  const int seeds = 10;
  for (unsigned seed = 1; seed <= seeds; ++seed) {
    const Stops s = random_stops_with_poses(500, 0.005, 300 + seed);
    const DifferenceEstimate e = robust_difference_noise_estimate(s.signals, s.r, s.valid);
    // the eleven of before, six pose components, one covariate
    ASSERT_EQ(e.candidates.size(), 18u);
    for (const DifferenceCandidate& c : e.candidates) {
      EXPECT_NEAR(c.sigma, 0.005, 4.0 * c.standard_error) << c.pairing << " seed " << seed;
    }
    sum += e.sigma / 0.005;
  }
  // The smallest of eighteen correlated estimates: a few per cent low, never by 20 %.
  EXPECT_GT(sum / seeds, 0.9);
  EXPECT_LT(sum / seeds, 1.0);
}

TEST(NoiseFloor, AFastCycleOfOnePoseComponentIsCancelledAlongThatComponent) {
  // A tracker's distance-meter cyclic error: x reads 12 um·sin(2π·x/25 mm) too far. Stops far
  // apart in the pose (500 over ±60 mm in six components) are no nearer in x than ~10 mm, where
  // the cycle has turned by a large fraction: every pairing in joints, time or all the signals
  // at once keeps most of it; sorted along x, neighbours are 0.24 mm apart and it cancels.
  for (unsigned seed : {41u, 42u, 43u}) {
    Stops s = random_stops_with_poses(500, 0.003, seed);
    for (size_t k = 0; k < s.r.size(); ++k) s.r[k].x() += 0.012 * std::sin(2.0 * kPi * s.signals.pose[k][0] / 25.0 + 0.7);
    const DifferenceEstimate e = robust_difference_noise_estimate(s.signals, s.r, s.valid);
    EXPECT_GT(pairing(e, "joint_and_time").sigma, 1.5 * 0.003) << seed;
    EXPECT_GT(pairing(e, "time").sigma, 1.5 * 0.003) << seed;
    EXPECT_EQ(e.pairing, "pose_x") << seed;
    EXPECT_LT(e.sigma, 1.1 * 0.003) << seed;
    EXPECT_GT(e.sigma, 0.9 * 0.003) << seed;
  }
}

// Pure noise: no floor is flagged as possibly inflated (the spacing test's false alarms are rare).
TEST(NoiseFloor, PureNoiseFloorIsNotFlaggedAsInflated) {
  int flagged = 0;
  for (unsigned seed = 1; seed <= 30; ++seed) {
    const Stops s = random_stops_with_poses(500, 0.005, 500 + seed);
    const DifferenceEstimate e = robust_difference_noise_estimate(s.signals, s.r, s.valid);
    flagged += e.may_be_inflated ? 1 : 0;
  }
  EXPECT_LE(flagged, 1);
}

// What a difference estimator can see of the structure it keeps: its growth with the spacing. A
// cycle in time of 10 stops' period (the instrument's stand swaying): the time pairing is the
// smallest (every other pairing keeps it whole) but keeps part of it, and with the second
// neighbours (twice the spacing) it keeps more: the floor is flagged. Where the cycle is as fast
// as the pairs' spacing, nothing can tell it from noise (the two spacings keep it alike).
TEST(NoiseFloor, AFloorWhosePairingGrowsWithItsSpacingIsFlaggedAsPossiblyInflated) {
  for (unsigned seed : {51u, 52u, 53u}) {
    Stops s = random_stops_with_poses(500, 0.004, seed);
    for (size_t k = 0; k < s.r.size(); ++k) {
      s.r[k] += Vector3(0.015, -0.015, 0.015) * std::sin(2.0 * kPi * s.signals.time_s[k] / 90.0);
    }
    const DifferenceEstimate e = robust_difference_noise_estimate(s.signals, s.r, s.valid);
    EXPECT_EQ(e.pairing, "time") << seed;
    EXPECT_GT(e.sigma, 1.03 * 0.004) << seed;  // kept: about 1.05 × the noise (1.08 before trimming)
    EXPECT_TRUE(e.may_be_inflated) << seed << " " << e.pairing << " z " << e.spacing_z;
    EXPECT_GT(pairing(e, "time").sigma_double_spacing, e.sigma) << seed;
  }
}

namespace {

// random_stops_with_poses with the commanded last move into each stop (pose(k − 1) − pose(k)).
Stops random_stops_with_last_moves(int n, double sigma, unsigned seed) {
  Stops s = random_stops_with_poses(n, sigma, seed);
  s.signals.last_move.assign(n, Vector6::Zero());
  for (int k = 1; k < n; ++k) s.signals.last_move[k] = s.signals.pose[k - 1] - s.signals.pose[k];
  return s;
}

}  // namespace

// The last-move pairing is a fit's residual scaled by its leverage: unbiased on pure noise, and the
// floor with it no lower than without it by more than a few per cent.
TEST(NoiseFloor, TheLastMovePairingEstimatesPureNoise) {
  double sum = 0.0;
  const int seeds = 10;
  for (unsigned seed = 1; seed <= seeds; ++seed) {
    const Stops s = random_stops_with_last_moves(500, 0.005, 700 + seed);
    const DifferenceEstimate e = robust_difference_noise_estimate(s.signals, s.r, s.valid);
    ASSERT_EQ(e.candidates.size(), 19u);  // the eighteen of before and the last move
    const DifferenceCandidate& c = pairing(e, "last_move");
    EXPECT_EQ(c.pseudo_residuals, 500);
    EXPECT_NEAR(c.sigma, 0.005, 4.0 * c.standard_error) << "seed " << seed;
    sum += e.sigma / 0.005;
  }
  EXPECT_GT(sum / seeds, 0.9);
  EXPECT_LT(sum / seeds, 1.0);
}

// A reading taken before the machine settled: it keeps 0.12 % of the last move, the part decaying
// with the running time (τ = 1800 s over a run of 5000 s). Pairs near in joints, time or any signal
// still differ in their last move by tens of mm (60 µm of reading at the start): every other pairing
// keeps it; fitted on the last move around each stop in time, it cancels.
TEST(NoiseFloor, AReadingThatKeepsAPartOfTheLastMoveIsCancelledByTheLastMovePairing) {
  for (unsigned seed : {61u, 62u, 63u}) {
    Stops s = random_stops_with_last_moves(500, 0.003, seed);
    for (size_t k = 0; k < s.r.size(); ++k) {
      s.r[k] += 1.2e-3 * std::exp(-s.signals.time_s[k] / 1800.0) * s.signals.last_move[k].head<3>();
    }
    const DifferenceEstimate e = robust_difference_noise_estimate(s.signals, s.r, s.valid);
    for (const DifferenceCandidate& c : e.candidates) {
      if (c.pairing != "last_move") {
        EXPECT_GT(c.sigma, 1.3 * 0.003) << c.pairing << " seed " << seed;
      }
    }
    EXPECT_EQ(e.pairing, "last_move") << seed;
    EXPECT_LT(e.sigma, 1.1 * 0.003) << seed;
    EXPECT_GT(e.sigma, 0.9 * 0.003) << seed;
    EXPECT_FALSE(e.may_be_inflated) << seed << " z " << e.spacing_z;
  }
}

// Where the part of the last move turns within the fit's window (a cycle of 200 stops; the window
// 85 stops), no pairing cancels it: the last-move fit keeps more of it over twice the window, and the floor is
// flagged as possibly inflated.
TEST(NoiseFloor, ALastMoveReadingThatTurnsWithinTheWindowFlagsTheFloor) {
  for (unsigned seed : {71u, 72u, 73u}) {
    Stops s = random_stops_with_last_moves(500, 0.003, seed);
    for (size_t k = 0; k < s.r.size(); ++k) {
      const double gain = 1.2e-3 * (1.0 + std::sin(2.0 * kPi * s.signals.time_s[k] / 2000.0));
      s.r[k] += gain * s.signals.last_move[k].head<3>();
    }
    const DifferenceEstimate e = robust_difference_noise_estimate(s.signals, s.r, s.valid);
    EXPECT_GT(e.sigma, 1.3 * 0.003) << seed;
    EXPECT_TRUE(e.may_be_inflated) << seed << " " << e.pairing << " z " << e.spacing_z;
  }
}
