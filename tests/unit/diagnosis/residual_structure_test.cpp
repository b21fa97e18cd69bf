#include "hexaglide/diagnosis/residual_structure.hpp"

#include <gtest/gtest.h>

#include <Eigen/Cholesky>

#include <cmath>
#include <functional>
#include <random>
#include "hexaglide/diagnosis/synthesis_effects.hpp"
#include "hexaglide/units.hpp"

using namespace hexaglide;

namespace {

using hexaglide::kPi;

// Signals of a random-stop run made here (no geometry): joints, history, time, a temperature.
struct Case {
  EffectSignals signals;
  std::vector<Vector3> position;
  std::vector<bool> position_valid;
  std::vector<JointVector> joint;
  std::vector<bool> joint_valid;
};

Case noise_case(int n, unsigned seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(-40.0, 40.0);
  std::normal_distribution<double> noise(0.0, 0.005);
  Recording rec;
  Case c;
  for (int k = 0; k < n; ++k) {
    RecordedStop s;
    for (int i = 0; i < 6; ++i) s.q_mm[i] = u(rng);
    rec.stops.push_back(s);
    c.signals.q_mm.push_back(s.q_mm);
    c.signals.time_s.push_back(6.0 * k);
    c.signals.temperature_C.push_back(20.0 + 4.0 * (1.0 - std::exp(-k / 300.0)));
    c.position.push_back(Vector3(noise(rng), noise(rng), noise(rng)));
    JointVector j;
    for (int i = 0; i < 6; ++i) j[i] = 1.5 * noise(rng);
    c.joint.push_back(j);
  }
  c.signals.covariates = {{"temp_C", c.signals.temperature_C}};
  c.signals.history = motion_history(rec);
  c.position_valid.assign(n, true);
  c.joint_valid.assign(n, true);
  return c;
}

ResidualStructure run(const Case& c) {
  return test_residual_structure(c.signals, c.position, c.position_valid, c.joint, c.joint_valid);
}

}  // namespace

TEST(ResidualStructure, ChiSquareTailMatchesTables) {
  EXPECT_NEAR(chi_square_tail_score(3.841459, 1.0), -std::log10(0.05), 1e-4);
  EXPECT_NEAR(chi_square_tail_score(9.487729, 4.0), -std::log10(0.05), 1e-4);
  EXPECT_NEAR(chi_square_tail_score(2.0 * 11.512925, 2.0), 5.0, 1e-4);  // 2 dof: p = exp(−x/2) = 1e-5
  EXPECT_NEAR(chi_square_tail_score(200.0, 2.0), 100.0 / std::log(10.0), 1e-6);  // far tail, no underflow
  EXPECT_EQ(chi_square_tail_score(0.0, 3.0), 0.0);
}

TEST(ResidualStructure, NoiseHasNoStructure) {
  for (unsigned seed : {1u, 2u, 3u, 4u, 5u}) {
    const ResidualStructure s = run(noise_case(1000, seed));
    EXPECT_FALSE(s.structure_found()) << "seed " << seed << ": " << s.tests.front().series << " ~ "
                                      << s.tests.front().signal << " score " << s.tests.front().score;
    EXPECT_GT(s.test_count, 100);
    EXPECT_GT(s.threshold_score, 4.0);
  }
}

TEST(ResidualStructure, FindsADirectionDependenceOnTheRightLeg) {
  Case c = noise_case(1000, 6);
  for (size_t k = 0; k < c.joint.size(); ++k) c.joint[k][2] += 0.006 * c.signals.history.direction[k][2];
  const ResidualStructure s = run(c);
  ASSERT_TRUE(s.structure_found());
  EXPECT_EQ(s.tests.front().series, "leg 3");
  EXPECT_EQ(s.tests.front().family, "direction");
  for (const StructureTest& t : s.significant()) EXPECT_EQ(t.leg, 2) << t.series << " ~ " << t.signal;
}

TEST(ResidualStructure, FindsAnUntoldScrewPeriod) {
  Case c = noise_case(1000, 7);
  for (size_t k = 0; k < c.joint.size(); ++k) c.joint[k][1] += 0.006 * std::sin(2 * kPi * c.signals.q_mm[k][1] / 5.0 + 1.0);
  const ResidualStructure s = run(c);
  ASSERT_TRUE(s.structure_found());
  EXPECT_EQ(s.tests.front().series, "leg 2");
  EXPECT_EQ(s.tests.front().family, "screw_phase");
  EXPECT_NEAR(s.tests.front().period_mm, 5.0, 0.02);
}

TEST(ResidualStructure, FindsASaturatingWarmUpInTheResidualPositions) {
  Case c = noise_case(1000, 8);
  for (size_t k = 0; k < c.position.size(); ++k) c.position[k].z() += 0.004 * (1.0 - std::exp(-double(k) / 150.0));
  const ResidualStructure s = run(c);
  ASSERT_TRUE(s.structure_found()) << s.tests.front().series << " ~ " << s.tests.front().signal << " score "
                                   << s.tests.front().score << ", threshold " << s.threshold_score;
  EXPECT_EQ(s.tests.front().series, "z");
  const std::string f = s.tests.front().family;
  EXPECT_TRUE(f == "time" || f == "temperature" || f == "order") << f;
}

TEST(ResidualStructure, StrongestPeriodRecoversThePeriod) {
  std::mt19937_64 rng(9);
  std::uniform_real_distribution<double> u(-40.0, 40.0);
  std::normal_distribution<double> noise(0.0, 1.0);
  std::vector<double> q, y;
  for (int k = 0; k < 800; ++k) {
    q.push_back(u(rng));
    y.push_back(1.0 * std::cos(2 * kPi * q.back() / 7.3) + noise(rng));
  }
  const PeriodPeak p = strongest_period(q, y, std::vector<bool>(q.size(), true), 1.5, 60.0);
  // Standard error of the period for amplitude A, noise σ, n stops uniform over a span L:
  // σ_f = sqrt(2/n)·σ/(2π·A·L/sqrt(12)) = 3.5e-4 /mm, σ_P = P²·σ_f = 0.018 mm; 3σ:
  EXPECT_NEAR(p.period_mm, 7.3, 0.055);
  EXPECT_GT(p.score, 10.0);
  EXPECT_GT(p.frequencies_scanned, 100);
}

// The one-pass scan of several series gives each series the peak its own scan gives, to the bit,
// and that peak is the best of a direct sine–cosine regression (sin and cos per stop) on the grid.
TEST(ResidualStructure, OnePassPeriodogramOfSeveralSeriesMatchesEachSeriesOwnScan) {
  std::mt19937_64 rng(19);
  std::uniform_real_distribution<double> u(-40.0, 40.0);
  std::normal_distribution<double> noise(0.0, 1.0);
  const int n = 500;
  std::vector<double> q(n);
  std::vector<std::vector<double>> y(6, std::vector<double>(n));
  std::vector<bool> valid(n, true);
  for (int k = 0; k < n; ++k) {
    q[k] = u(rng);
    valid[k] = k % 17 != 3;
    for (int s = 0; s < 6; ++s) y[s][k] = (s % 2 ? 0.0 : 0.5) * std::sin(2 * kPi * q[k] / (4.0 + s) + s) + noise(rng);
  }
  std::vector<const std::vector<double>*> ys;
  for (const auto& v : y) ys.push_back(&v);
  const std::vector<PeriodPeak> together = strongest_periods(q, ys, valid, 1.5, 60.0);
  ASSERT_EQ(together.size(), 6u);
  for (int s = 0; s < 6; ++s) {
    const PeriodPeak alone = strongest_period(q, y[s], valid, 1.5, 60.0);
    EXPECT_EQ(together[s].period_mm, alone.period_mm) << s;
    EXPECT_EQ(together[s].score, alone.score) << s;
    EXPECT_EQ(together[s].effect_size, alone.effect_size) << s;
    EXPECT_EQ(together[s].frequencies_scanned, alone.frequencies_scanned) << s;
  }
  for (int s : {0, 2, 4}) EXPECT_NEAR(together[s].period_mm, 4.0 + s, 0.05) << s;
  // Direct reference for series 0: the regression's R² at the grid's best frequency by a 3 × 3
  // solve with sin and cos evaluated per stop; the scan's refined peak is at least as good.
  double lo = 1e300, hi = -1e300;
  for (int k = 0; k < n; ++k) {
    if (valid[k]) lo = std::min(lo, q[k]), hi = std::max(hi, q[k]);
  }
  const double df = 1.0 / (4.0 * (hi - lo));
  double best_r2 = 0.0;
  for (double f = 1.0 / 60.0; f <= 1.0 / 1.5; f += df) {
    Eigen::Matrix3d M = Eigen::Matrix3d::Zero();
    Eigen::Vector3d b = Eigen::Vector3d::Zero();
    double sy = 0.0, syy = 0.0;
    int m = 0;
    for (int k = 0; k < n; ++k) {
      if (!valid[k]) continue;
      const Eigen::Vector3d x(1.0, std::sin(2 * kPi * f * q[k]), std::cos(2 * kPi * f * q[k]));
      M += x * x.transpose();
      b += x * y[0][k];
      sy += y[0][k];
      syy += y[0][k] * y[0][k];
      ++m;
    }
    const double sst = syy - sy * sy / m;
    best_r2 = std::max(best_r2, (M.ldlt().solve(b).dot(b) - sy * sy / m) / sst);
  }
  EXPECT_GE(together[0].effect_size, std::sqrt(best_r2) - 1e-9);
  EXPECT_LE(together[0].effect_size, std::sqrt(best_r2) + 0.02);
}

namespace {

// noise_case with commanded poses (drawn independently of the joints here, so that a pose
// signal and a joint signal are not confounded) and a load column.
Case case_with_poses(int n, unsigned seed) {
  Case c = noise_case(n, seed);
  std::mt19937_64 rng(seed + 1000);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::vector<double> load;
  for (int k = 0; k < n; ++k) {
    c.signals.nominal_poses.push_back(Pose::from_euler(Vector3(30.0 * u(rng), 30.0 * u(rng), 300.0 + 40.0 * u(rng)),
                                                       Vector3(0.05 * u(rng), 0.05 * u(rng), 0.05 * u(rng))));
    load.push_back(100.0 + 100.0 * u(rng));
  }
  c.signals.load_N = load;
  c.signals.covariates.push_back({"load_N", load});
  c.signals.force_per_load.assign(n, JointVector::Constant(1.0 / 6.0));
  return c;
}

double move_of(const Case& c, int k, int leg) { return k > 0 ? c.signals.q_mm[k][leg] - c.signals.q_mm[k - 1][leg] : 0.0; }

double pose_move_sign(const Case& c, int k, int component) {
  if (k == 0) return 0.0;
  const double d = c.signals.nominal_poses[k].components()[component] - c.signals.nominal_poses[k - 1].components()[component];
  return d > 0.0 ? 1.0 : -1.0;
}

}  // namespace

// Each family's own residual, about 1.5 times the noise: the best ranked test must be of that
// family (the ranking: −log10 p corrected for the frequencies a periodogram scanned).
TEST(ResidualStructure, EachFamilyIsNamedFirstByTheSignalThatMadeTheResidual) {
  struct Made {
    std::string family;
    std::function<void(Case&, int k)> add;
  };
  const std::vector<Made> made = {
      {"time", [](Case& c, int k) { c.position[k].z() += 0.008 * std::sin(2 * kPi * c.signals.time_s[k] / 900.0 + 0.3); }},
      {"joint", [](Case& c, int k) { c.joint[k][3] += 0.012 * (std::pow(c.signals.q_mm[k][3] / 40.0, 2) - 1.0 / 3.0); }},
      // A dead band that changes along the screw, mean by direction removed (a library backlash
      // already fitted): neither direction nor travel alone predicts it, together they do.
      {"direction",
       [](Case& c, int k) {
         const double q = c.signals.q_mm[k][2];
         c.joint[k][2] += 0.012 * c.signals.history.direction[k][2] * (std::exp(-std::pow(q / 20.0, 2)) - 0.44);
       }},
      // A play following the sign of the commanded rz move: the last move's family (signal_family).
      {"velocity", [](Case& c, int k) { c.position[k].y() += 0.008 * pose_move_sign(c, k, 5); }},
      {"reversal_travel",
       [](Case& c, int k) {
         c.joint[k][4] += 0.012 * (std::exp(-c.signals.history.travel_since_reversal_mm[k][4] / 8.0) - 0.3);
       }},
      {"screw_phase", [](Case& c, int k) { c.joint[k][1] += 0.010 * std::sin(2 * kPi * c.signals.q_mm[k][1] / 5.0 + 1.0); }},
      {"velocity", [](Case& c, int k) { c.joint[k][0] += 0.0004 * move_of(c, k, 0); }},
      {"pose",
       [](Case& c, int k) {
         const double x = c.signals.nominal_poses[k].position_B_mm.x();
         c.position[k].z() += 0.010 * (std::pow(x / 30.0, 2) - 1.0 / 3.0);
       }},
      {"load", [](Case& c, int k) { c.position[k].z() += 0.00008 * (c.signals.load_N[k] - 100.0); }},
  };
  for (size_t m = 0; m < made.size(); ++m) {
    Case c = case_with_poses(1000, 40 + static_cast<unsigned>(m));
    for (int k = 0; k < 1000; ++k) made[m].add(c, k);
    const ResidualStructure s = run(c);
    ASSERT_TRUE(s.structure_found()) << made[m].family;
    const std::vector<StructureTest> sig = s.significant();
    ASSERT_FALSE(sig.empty());
    EXPECT_EQ(sig.front().family, made[m].family)
        << "case " << m << ": first " << sig.front().series << " ~ " << sig.front().signal << " ("
        << sig.front().family << ", " << sig.front().score << ")";
  }
}

TEST(ResidualStructure, ATimeCycleIsFoundByThePeriodogramInTimeWithItsPeriod) {
  Case c = case_with_poses(1000, 60);
  for (int k = 0; k < 1000; ++k) c.position[k].z() += 0.008 * std::sin(2 * kPi * c.signals.time_s[k] / 900.0 + 0.3);
  const ResidualStructure s = run(c);
  const StructureTest* found = nullptr;
  for (const StructureTest& t : s.tests) {
    if (t.series == "z" && t.family == "time" && t.period_s > 0.0) {
      found = &t;
      break;
    }
  }
  ASSERT_NE(found, nullptr);
  EXPECT_NEAR(found->period_s, 900.0, 10.0);
  EXPECT_GT(found->scanned, 100);
  EXPECT_NEAR(found->ranking_score(), found->score - std::log10(found->scanned), 1e-9);
}

namespace {

// A load per stop (N): a payload changed between blocks of 7 stops, 0–250 N.
std::vector<double> block_loads(int n, unsigned seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 250.0);
  std::vector<double> load(n);
  double value = 0.0;
  for (int k = 0; k < n; ++k) {
    if (k % 7 == 0) value = u(rng);
    load[k] = value;
  }
  return load;
}

Pose random_pose(std::mt19937_64& rng) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const Vector3 p(10 * u(rng), 10 * u(rng), 300 + 5 * u(rng));
  const Vector3 e(0.02 * u(rng), 0.02 * u(rng), 0.02 * u(rng));
  return Pose::from_euler(p, e);
}

// The sign of each commanded pose component's move, as the structure test forms it.
double move_sign(const EffectSignals& s, int k, int c) {
  if (k == 0) return 0.0;
  const double d = s.nominal_poses[k].components()[c] - s.nominal_poses[k - 1].components()[c];
  return d > 1e-9 ? 1.0 : (d < -1e-9 ? -1.0 : 0.0);
}

}  // namespace

TEST(ResidualStructure, NoiseHasNoStructureWithALoadAndPosesToInteractWith) {
  for (unsigned seed : {41u, 42u, 43u, 44u, 45u}) {
    Case c = noise_case(600, seed);
    c.signals.covariates.push_back({"load_N", block_loads(600, seed)});
    std::mt19937_64 rng(seed);
    for (int k = 0; k < 600; ++k) c.signals.nominal_poses.push_back(random_pose(rng));
    const ResidualStructure s = run(c);
    EXPECT_FALSE(s.structure_found()) << "seed " << seed << ": " << s.tests.front().series << " ~ "
                                      << s.tests.front().signal << " score " << s.tests.front().score;
  }
}

TEST(ResidualStructure, FindsAFrictionThatGrowsWithTheLoadByDirectionOnTheRightLeg) {
  // c·dir·(load − mean load) on leg 4: what a constant backlash leaves of a friction that grows
  // with the load. Neither the direction nor the load predicts it alone.
  Case c = noise_case(600, 46);
  const std::vector<double> load = block_loads(600, 46);
  c.signals.covariates.push_back({"load_N", load});
  double mean = 0.0;
  for (double l : load) mean += l / load.size();
  for (size_t k = 0; k < c.joint.size(); ++k) c.joint[k][3] += 6e-5 * c.signals.history.direction[k][3] * (load[k] - mean);
  const ResidualStructure s = run(c);
  ASSERT_TRUE(s.structure_found());
  EXPECT_EQ(s.tests.front().series, "leg 4");
  EXPECT_EQ(s.tests.front().signal, "direction_x_load_N");
  for (const StructureTest& t : s.significant()) {
    if (t.leg >= 0) {
      EXPECT_EQ(t.leg, 3) << t.series << " ~ " << t.signal;
    }
  }
}

TEST(ResidualStructure, FindsAnInteractionOfTwoPoseMoveSigns) {
  Case c = noise_case(600, 47);
  std::mt19937_64 rng(47);
  for (int k = 0; k < 600; ++k) c.signals.nominal_poses.push_back(random_pose(rng));
  for (int k = 0; k < 600; ++k) c.position[k].y() += 0.008 * move_sign(c.signals, k, 0) * move_sign(c.signals, k, 4);
  const ResidualStructure s = run(c);
  ASSERT_TRUE(s.structure_found());
  EXPECT_EQ(s.tests.front().series, "y");
  EXPECT_EQ(s.tests.front().signal, "pose_move_sign_x_x_pose_move_sign_ry");
}

TEST(ResidualStructure, FindsAStepInTime) {
  Case c = noise_case(600, 48);
  for (int k = 300; k < 600; ++k) c.joint[k][1] += 0.006;
  const ResidualStructure s = run(c);
  ASSERT_TRUE(s.structure_found());
  EXPECT_EQ(s.tests.front().series, "leg 2");
  EXPECT_EQ(s.tests.front().family, "time");
}

namespace {

const StructureTest* find_test(const ResidualStructure& r, const std::string& series, const std::string& signal) {
  for (const StructureTest& t : r.tests) {
    if (t.series == series && t.signal == signal) return &t;
  }
  return nullptr;
}

}  // namespace

// A fast cycle of one pose component (a tracker's distance-meter error: 8 um with a 7 mm period
// of x over ±30 mm): eight quantile bins of x average it away, the nearest neighbours along x
// (held-out half predicted from the other) follow it, and name x.
TEST(ResidualStructure, AFastCycleOfAPoseComponentIsFoundByItsNearestNeighboursAlongIt) {
  for (unsigned seed : {61u, 62u, 63u}) {
    Case c = case_with_poses(600, seed);
    for (int k = 0; k < 600; ++k) {
      c.position[k].x() += 0.008 * std::sin(2 * kPi * c.signals.nominal_poses[k].components()[0] / 7.0 + 0.4);
    }
    const ResidualStructure r = run(c);
    ASSERT_TRUE(r.structure_found()) << seed;
    const StructureTest* binned = find_test(r, "x", "x_mm");
    const StructureTest* knn = find_test(r, "x", "knn_x_mm");
    ASSERT_TRUE(binned && knn);
    EXPECT_LT(binned->score, r.threshold_score) << seed;
    EXPECT_GT(knn->score, r.threshold_score + 5.0) << seed;
    const std::vector<StructureTest> sig = r.significant();
    ASSERT_FALSE(sig.empty());
    EXPECT_EQ(sig.front().family, "pose") << seed;
    EXPECT_EQ(sig.front().series, "x") << seed;
  }
}

// c·x·(load − mean): neither x nor the load predicts it alone (each main effect is zero), the
// cells of x's bins × the load's bins do, beyond both main effects, and the test names the load.
TEST(ResidualStructure, AnInteractionOfAPoseComponentAndACovariateIsFoundByTheirCells) {
  for (unsigned seed : {71u, 72u, 73u}) {
    Case c = case_with_poses(600, seed);
    for (int k = 0; k < 600; ++k) {
      const double x = c.signals.nominal_poses[k].components()[0] / 30.0;
      c.position[k].z() += 0.012 * x * (c.signals.load_N[k] - 100.0) / 100.0;
    }
    const ResidualStructure r = run(c);
    ASSERT_TRUE(r.structure_found()) << seed;
    const StructureTest* x_alone = find_test(r, "z", "x_mm");
    const StructureTest* load_alone = find_test(r, "z", "load_N");
    const StructureTest* both = find_test(r, "z", "x_mm_x_load_N");
    ASSERT_TRUE(x_alone && load_alone && both);
    EXPECT_LT(x_alone->score, r.threshold_score) << seed;
    EXPECT_LT(load_alone->score, r.threshold_score) << seed;
    EXPECT_GT(both->score, r.threshold_score + 5.0) << seed;
    EXPECT_EQ(both->family, "load");
  }
}

// Pure noise with poses and a load: none of the nearest-neighbour or continuous-interaction
// tests is significant (their p-values are exact under noise: the judged half is independent of
// the prediction made from the other).
TEST(ResidualStructure, NearestNeighbourAndContinuousInteractionTestsAreQuietOnNoise) {
  int false_alarms = 0, knn_tests = 0;
  double knn_max = 0.0;
  for (unsigned seed = 80; seed < 90; ++seed) {
    const ResidualStructure r = run(case_with_poses(500, seed));
    for (const StructureTest& t : r.tests) {
      const bool knn = t.signal.rfind("knn_", 0) == 0;
      const bool continuous_pair = t.signal.find("_mm_x_") != std::string::npos;
      if (!knn && !continuous_pair) continue;
      knn_tests += knn ? 1 : 0;
      if (knn) knn_max = std::max(knn_max, t.score);
      false_alarms += t.score > r.threshold_score ? 1 : 0;
    }
  }
  EXPECT_GT(knn_tests, 1000);
  EXPECT_EQ(false_alarms, 0);
  // The largest of ~2,000 exact p-values: about −log10(1/2000) = 3.3, rarely above 5.
  EXPECT_LT(knn_max, 5.5);
}

// A reading that holds a part of the last move which grows with the temperature (or appears
// from one stop on): the best test of the residual's family of that signal is the last move ×
// that signal, and the verdict's families (one per family, best first) name it, not only the
// pose-move signs' "direction".
TEST(ResidualStructure, APartOfTheLastMoveThatChangesWithASignalIsNamedByThatSignal) {
  struct Made {
    std::string family, partner;
    std::function<double(const Case&, int k)> part;
  };
  const std::vector<Made> made = {
      {"temperature", "temp_C", [](const Case& c, int k) { return 5e-4 * (c.signals.temperature_C[k] - c.signals.temperature_C[0]); }},
      {"order", "stop_index", [](const Case&, int k) { return k >= 250 ? 1.2e-3 : 0.0; }}};
  for (const Made& m : made) {
    for (unsigned seed : {91u, 92u, 93u}) {
      Case c = case_with_poses(600, seed);
      for (int k = 1; k < 600; ++k) {
        const Vector3 d = c.signals.nominal_poses[k - 1].position_B_mm - c.signals.nominal_poses[k].position_B_mm;
        c.position[k] += m.part(c, k) * d;
      }
      const ResidualStructure r = run(c);
      ASSERT_TRUE(r.structure_found()) << m.family << " " << seed;
      bool named = false;
      for (const StructureTest& t : r.significant()) {
        if (t.family != m.family) continue;
        named = true;
        EXPECT_EQ(t.signal.rfind("last_move_", 0), 0u) << m.family << " " << seed << ": " << t.series << " ~ " << t.signal;
        EXPECT_NE(t.signal.find("_x_" + m.partner), std::string::npos) << t.signal;
        break;
      }
      EXPECT_TRUE(named) << m.family << " " << seed << ": best " << r.tests.front().signal << " (" << r.tests.front().family << ")";
    }
  }
}

// Pure noise with poses, time and covariates: no last-move interaction is significant.
TEST(ResidualStructure, LastMoveInteractionsAreQuietOnNoise) {
  int tests = 0, false_alarms = 0;
  for (unsigned seed = 94; seed < 100; ++seed) {
    const ResidualStructure r = run(case_with_poses(500, seed));
    for (const StructureTest& t : r.tests) {
      if (t.signal.rfind("last_move_", 0) != 0) continue;
      ++tests;
      false_alarms += t.score > r.threshold_score ? 1 : 0;
    }
  }
  EXPECT_GT(tests, 100);
  EXPECT_EQ(false_alarms, 0);
}

// A rotation residual following the last move of the pose (its sign or its size through a tanh)
// is named by the rotation series' tests with the last move's signal and family, the family
// the synthesizer gives pose_move_* (one rule: signal_family).
TEST(ResidualStructure, ARotationFollowingTheLastPoseMoveIsNamedByTheMove) {
  for (int shape = 0; shape < 2; ++shape) {
    Case c = case_with_poses(800, 70 + shape);
    std::mt19937_64 rng(90 + shape);
    std::normal_distribution<double> noise(0.0, 1e-4);
    std::vector<Vector3> rotation(800);
    for (int k = 0; k < 800; ++k) {
      const double dx = k > 0 ? c.signals.nominal_poses[k].position_B_mm.x() - c.signals.nominal_poses[k - 1].position_B_mm.x()
                              : 0.0;
      const double f = shape == 0 ? std::tanh(dx / 10.0) : pose_move_sign(c, k, 0);
      rotation[k] = Vector3(noise(rng), 2e-4 * f + noise(rng), noise(rng));
    }
    const std::vector<bool> valid(800, true);
    const ResidualStructure s = test_residual_structure(c.signals, c.position, c.position_valid, c.joint,
                                                        c.joint_valid, {}, &rotation, &valid);
    ASSERT_TRUE(s.structure_found());
    const std::vector<StructureTest> sig = s.significant();
    ASSERT_FALSE(sig.empty());
    EXPECT_EQ(sig.front().series, "ry");
    EXPECT_EQ(sig.front().family, "velocity") << sig.front().signal;
    EXPECT_EQ(sig.front().family, signal_family_of("pose_move_x_mm"));
    EXPECT_EQ(sig.front().signal.rfind("pose_move_", 0), 0u) << sig.front().signal;
  }
}
