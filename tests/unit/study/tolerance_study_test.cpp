#include "hexaglide/study/tolerance_study.hpp"

#include <gtest/gtest.h>

#include "hexaglide/invalid_input.hpp"
#include "hexaglide/study/paper_reference.hpp"
#include "hexaglide/units.hpp"

using namespace hexaglide;

namespace {

Workspace small_grid() {
  WorkspaceGrid grid = paper_grid(278.256);
  grid.x = {-30.0, 30.0, 15.0};
  grid.y = {-30.0, 30.0, 15.0};
  return workspace_from_grid(grid);  // 25 poses
}

StudyOptions options_for(StudySource source, int samples = 20) {
  StudyOptions o;
  o.tolerances = paper_tolerances(source);
  o.samples_per_pose = samples;
  o.seed = 42;
  return o;
}

void expect_identical(const StudyResult& a, const StudyResult& b) {
  ASSERT_EQ(a.poses.size(), b.poses.size());
  for (size_t k = 0; k < a.poses.size(); ++k) {
    EXPECT_EQ(a.poses[k].max_abs_deviation, b.poses[k].max_abs_deviation) << "pose " << k;
    EXPECT_EQ(a.poses[k].worst_sample, b.poses[k].worst_sample);
  }
  for (int j = 0; j < 6; ++j) {
    EXPECT_EQ(a.statistics[j].mean, b.statistics[j].mean);
    EXPECT_EQ(a.statistics[j].max, b.statistics[j].max);
  }
}

}  // namespace

TEST(ToleranceStudy, SameSeedSameNumbersWhateverTheThreadCount) {
  const Geometry g = paper_prototype();
  const Workspace ws = small_grid();
  StudyOptions o = options_for(StudySource::combined);
  o.threads = 1;
  const StudyResult one = run_tolerance_study(g, ws, o);
  o.threads = 2;
  const StudyResult two = run_tolerance_study(g, ws, o);
  o.threads = 7;
  const StudyResult seven = run_tolerance_study(g, ws, o);
  expect_identical(one, two);
  expect_identical(one, seven);
  EXPECT_GT(one.statistics[0].mean, 0.5);
}

TEST(ToleranceStudy, DifferentSeedsGiveDifferentSamples) {
  const Geometry g = paper_prototype();
  StudyOptions o = options_for(StudySource::bar_length);
  const StudyResult a = run_tolerance_study(g, small_grid(), o);
  o.seed = 43;
  const StudyResult b = run_tolerance_study(g, small_grid(), o);
  EXPECT_NE(a.statistics[0].mean, b.statistics[0].mean);
}

TEST(ToleranceStudy, ZeroTolerancesGiveZeroDeviation) {
  StudyOptions o;
  o.samples_per_pose = 3;
  const StudyResult r = run_tolerance_study(paper_prototype(), small_grid(), o);
  for (int j = 0; j < 6; ++j) EXPECT_LT(r.statistics[j].max, 1e-10) << "component " << j;
  EXPECT_EQ(r.total_failed_samples, 0);
}

TEST(ToleranceStudy, WorstSampleIsReproducibleFromTheSeed) {
  const Geometry g = paper_prototype();
  const Workspace ws = small_grid();
  const StudyOptions o = options_for(StudySource::combined);
  const StudyResult r = run_tolerance_study(g, ws, o);
  const int k = 7;
  const PoseStudy& p = r.poses[k];
  ASSERT_GE(p.worst_sample, 0);
  const Geometry worst = sampled_geometry(g, o.tolerances, o.seed, k, p.worst_sample);
  const FkResult fk = forward_kinematics(worst, inverse_kinematics(g, ws.poses[k]).q_mm, ws.poses[k]);
  ASSERT_TRUE(fk.pose);
  const Vector6 deviation = fk.pose->components() - ws.poses[k].components();
  EXPECT_LT((deviation - p.worst_sample_deviation).norm(), 1e-12);
  EXPECT_NEAR(deviation.head<2>().norm(), p.worst_sample_deviation.head<2>().norm(), 1e-12);
  EXPECT_LE(std::abs(deviation[0]), p.max_abs_deviation[0]);
}

TEST(ToleranceStudy, SamplesFollowThePapersDistributions) {
  const Geometry g = paper_prototype();
  Tolerances t = paper_tolerances(StudySource::combined);
  double max_bar = 0, max_anchor = 0, max_tilt = 0, mean_bar = 0;
  const int n = 2000;
  for (int s = 0; s < n; ++s) {
    const Geometry x = sampled_geometry(g, t, 5, 0, s);
    for (int i = 0; i < kLegCount; ++i) {
      const double dL = x.legs[i].bar_length_mm - 236.5;
      max_bar = std::max(max_bar, std::abs(dL));
      mean_bar += dL / (n * kLegCount);
      max_anchor = std::max(max_anchor, (x.legs[i].base_anchor_B_mm - g.legs[i].base_anchor_B_mm).cwiseAbs().maxCoeff());
      max_tilt = std::max(max_tilt, std::acos(std::min(1.0, x.legs[i].axis_B.z())));
      EXPECT_NEAR(x.legs[i].axis_B.norm(), 1.0, 1e-14);
    }
  }
  EXPECT_LE(max_bar, 0.2);
  EXPECT_GT(max_bar, 0.199);
  EXPECT_NEAR(mean_bar, 0.0, 0.005);
  EXPECT_LE(max_anchor, 0.1);
  EXPECT_GT(max_anchor, 0.099);
  const double twenty_arcmin = arcmin_to_rad(20.0);
  EXPECT_LE(max_tilt, twenty_arcmin * (1 + 1e-9));
  EXPECT_GT(max_tilt, 0.99 * twenty_arcmin);
}

TEST(ToleranceStudy, EachSourceSeesTheSameDrawsAloneAndCombined) {
  const Geometry g = paper_prototype();
  const Geometry alone = sampled_geometry(g, paper_tolerances(StudySource::bar_length), 9, 3, 4);
  const Geometry combined = sampled_geometry(g, paper_tolerances(StudySource::combined), 9, 3, 4);
  for (int i = 0; i < kLegCount; ++i) {
    EXPECT_EQ(alone.legs[i].bar_length_mm, combined.legs[i].bar_length_mm);
    EXPECT_EQ(alone.legs[i].base_anchor_B_mm, g.legs[i].base_anchor_B_mm);
    EXPECT_NE(combined.legs[i].base_anchor_B_mm, g.legs[i].base_anchor_B_mm);
  }
}

TEST(ToleranceStudy, FirstSampleReferenceIsTheAuthorsQuirk) {
  const Geometry g = paper_prototype();
  StudyOptions o = options_for(StudySource::bar_length, 50);
  const StudyResult nominal = run_tolerance_study(g, small_grid(), o);
  o.z_reference = ZReference::first_sample;
  const StudyResult quirk = run_tolerance_study(g, small_grid(), o);
  // x, y and the angles do not depend on the z reference; dz does, and is larger on average
  // (paper_tables.json: about 0.26 against 0.21 mm for bar length).
  for (int j : {0, 1, 3, 4, 5}) EXPECT_EQ(nominal.statistics[j].mean, quirk.statistics[j].mean);
  EXPECT_GT(quirk.statistics[2].mean, 1.1 * nominal.statistics[2].mean);
}

TEST(ToleranceStudy, ExtensionsPerturbThePose) {
  const Geometry g = paper_prototype();
  StudyOptions o;
  o.samples_per_pose = 20;
  o.tolerances.platform_joint_mm = 0.05;
  const StudyResult joints = run_tolerance_study(g, small_grid(), o);
  EXPECT_GT(joints.statistics[0].mean, 0.1);
  o.tolerances = Tolerances{};
  o.tolerances.joint_zero_offset_mm = 0.05;
  const StudyResult offsets = run_tolerance_study(g, small_grid(), o);
  EXPECT_GT(offsets.statistics[0].mean, 0.1);
  EXPECT_GT(offsets.statistics[2].mean, 0.01);
}

TEST(ToleranceStudy, ProgressAndCancel) {
  const Geometry g = paper_prototype();
  StudyOptions o = options_for(StudySource::bar_length, 5);
  int calls = 0, last_done = 0;
  const StudyResult full = run_tolerance_study(g, small_grid(), o, [&](int done, int total) {
    ++calls;
    last_done = std::max(last_done, done);
    EXPECT_EQ(total, 25);
    return true;
  });
  EXPECT_EQ(calls, 25);
  EXPECT_EQ(last_done, 25);
  EXPECT_FALSE(full.cancelled);
  o.threads = 1;
  const StudyResult cancelled = run_tolerance_study(g, small_grid(), o, [](int done, int) { return done < 3; });
  EXPECT_TRUE(cancelled.cancelled);
}

TEST(ToleranceStudy, BadOptionsNameTheField) {
  const Geometry g = paper_prototype();
  auto pointer_of = [&](const StudyOptions& o, const Workspace& ws) -> std::string {
    try {
      run_tolerance_study(g, ws, o);
    } catch (const InvalidInput& e) {
      return e.pointer();
    }
    return "accepted";
  };
  StudyOptions o = options_for(StudySource::bar_length, 0);
  EXPECT_EQ(pointer_of(o, small_grid()), "/samples_per_pose");
  o.samples_per_pose = 1000001;
  EXPECT_EQ(pointer_of(o, small_grid()), "/samples_per_pose");
  o = options_for(StudySource::bar_length, 2);
  o.tolerances.axis_position_mm = -0.1;
  EXPECT_EQ(pointer_of(o, small_grid()), "/tolerances/axis_position_mm");
  o = options_for(StudySource::bar_length, 2);
  o.tolerances.bar_length_mm = INFINITY;
  EXPECT_EQ(pointer_of(o, small_grid()), "/tolerances/bar_length_mm");
  o = options_for(StudySource::bar_length, 2);
  Pose far = g.home;
  far.position_B_mm.x() = 300.0;
  EXPECT_EQ(pointer_of(o, workspace_from_poses({g.home, far})), "/workspace/poses/1");
}

TEST(FieldStatistics, MaxMeanAndSampleStandardDeviation) {
  const FieldStatistics s = field_statistics({1.0, 2.0, 3.0, 4.0});
  EXPECT_DOUBLE_EQ(s.max, 4.0);
  EXPECT_DOUBLE_EQ(s.mean, 2.5);
  EXPECT_NEAR(s.s, 1.2909944487358056, 1e-15);  // N − 1 denominator
}

// Issue 14: the per-pose mean and quantile of |deviation| beside the maximum.
TEST(QuantileConfidenceRanks, MatchTheBinomialTailsAndCoverage) {
  // Against the binomial tails summed term by term: each side is the extreme rank that keeps its
  // tail within (1 - 0.95) / 2.
  auto tail_below = [](long long n, double p, long long r) {  // P(Bin(n, p) < r)
    double sum = 0.0;
    for (long long j = 0; j < r; ++j) {
      sum += std::exp(std::lgamma(n + 1.0) - std::lgamma(j + 1.0) - std::lgamma(n - j + 1.0) + j * std::log(p) +
                      (n - j) * std::log1p(-p));
    }
    return sum;
  };
  for (long long n : {20LL, 59LL, 100LL, 300LL, 1000LL}) {
    for (double p : {0.5, 0.9, 0.95, 0.99}) {
      const QuantileRanks r = quantile_confidence_ranks(n, p, 0.95);
      if (r.low > 0) {
        EXPECT_LE(tail_below(n, p, r.low), 0.025 + 1e-12) << n << " " << p;
        if (r.low < n) {
          EXPECT_GT(tail_below(n, p, r.low + 1), 0.025) << n << " " << p;  // the largest such rank
        }
      } else {
        EXPECT_GT(tail_below(n, p, 1), 0.025);
      }
      if (r.high > 0) {
        EXPECT_LE(1.0 - tail_below(n, p, r.high), 0.025 + 1e-12) << n << " " << p;
        if (r.high > 1) {
          EXPECT_GT(1.0 - tail_below(n, p, r.high - 1), 0.025) << n << " " << p;  // the smallest
        }
        EXPECT_LE(r.low, r.high);
      } else {
        EXPECT_GT(std::pow(p, static_cast<double>(n)), 0.025) << n << " " << p;  // even X_(n) is not enough
      }
    }
  }
  // Too few samples for an upper bound of the 0.95 quantile at 95 %: p^n > 0.025 below n = 72.
  EXPECT_EQ(quantile_confidence_ranks(71, 0.95, 0.95).high, 0);
  EXPECT_GT(quantile_confidence_ranks(72, 0.95, 0.95).high, 0);
}

TEST(ToleranceStudy, MeanAndQuantileOfEachPoseAreThoseOfItsSamples) {
  StudyOptions o = options_for(StudySource::combined, 120);
  o.keep_sample_deviations = true;
  o.quantile = 0.9;
  const Workspace w = small_grid();
  const StudyResult r = run_tolerance_study(paper_prototype(), w, o);
  for (const PoseStudy& p : r.poses) {
    const size_t n = p.sample_deviations.size();
    ASSERT_EQ(n, 120u);
    const QuantileRanks ranks = quantile_confidence_ranks(static_cast<long long>(n), 0.9, 0.95);
    ASSERT_GT(ranks.low, 0);
    ASSERT_GT(ranks.high, 0);
    for (int j = 0; j < 6; ++j) {
      std::vector<double> v;
      for (const Vector6& d : p.sample_deviations) v.push_back(std::abs(d[j]));
      std::sort(v.begin(), v.end());
      double mean = 0.0;
      for (double x : v) mean += x / static_cast<double>(n);
      EXPECT_NEAR(p.mean_abs_deviation[j], mean, 1e-12 * (1 + mean));
      EXPECT_EQ(p.quantile_abs_deviation[j], v[107]);  // ceil(0.9 · 120) = 108th
      EXPECT_EQ(p.quantile_low[j], v[ranks.low - 1]);
      EXPECT_EQ(p.quantile_high[j], v[ranks.high - 1]);
      EXPECT_LE(p.quantile_low[j], p.quantile_abs_deviation[j]);
      EXPECT_LE(p.quantile_abs_deviation[j], p.quantile_high[j]);
      EXPECT_LE(p.quantile_high[j], p.max_abs_deviation[j]);
      EXPECT_LE(p.mean_abs_deviation[j], p.max_abs_deviation[j]);
    }
  }
}

TEST(ToleranceStudy, QuantileIntervalCoversTheTrueQuantileAtItsConfidence) {
  // The pose's true 0.95 quantile of |dx| from 20,000 samples; then 60 seeds of 100 samples:
  // the 95 % interval must cover it in about 95 % of them (binomial: at least 50 of 60).
  WorkspaceGrid grid = paper_grid(278.256);
  grid.x = {10.0, 10.0, 1.0};
  grid.y = {-5.0, -5.0, 1.0};
  const Workspace one = workspace_from_grid(grid);
  StudyOptions big = options_for(StudySource::bar_length, 20000);
  big.seed = 1000;
  const double truth = run_tolerance_study(paper_prototype(), one, big).poses[0].quantile_abs_deviation[0];
  int covered = 0;
  for (int seed = 1; seed <= 60; ++seed) {
    StudyOptions o = options_for(StudySource::bar_length, 100);
    o.seed = static_cast<std::uint64_t>(seed);
    const PoseStudy p = run_tolerance_study(paper_prototype(), one, o).poses[0];
    if (p.quantile_low[0] <= truth && truth <= p.quantile_high[0]) ++covered;
  }
  EXPECT_GE(covered, 50);
}

TEST(ToleranceStudy, QuantileOptionsAreValidated) {
  StudyOptions o = options_for(StudySource::combined);
  o.quantile = 1.0;
  try {
    validate_study_options(o);
    FAIL();
  } catch (const InvalidInput& e) {
    EXPECT_EQ(e.pointer(), "/quantile");
  }
  o.quantile = 0.95;
  o.quantile_confidence = 0.0;
  EXPECT_THROW(validate_study_options(o), InvalidInput);
}
