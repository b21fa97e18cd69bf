#include "hexaglide/study/tolerance_study.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <string>

#include "hexaglide/kinematics/geometric_parameters.hpp"
#include "hexaglide/invalid_input.hpp"
#include "hexaglide/threads.hpp"
#include "detail/parallel_indices.hpp"
#include "detail/splitmix_stream.hpp"
#include "hexaglide/units.hpp"

namespace hexaglide {
const char* to_string(ZReference reference) { return enum_name(reference); }

void validate_samples_per_pose(long long samples, const std::string& pointer) {
  if (samples < 1 || samples > kMaxStudySamplesPerPose) {
    throw InvalidInput(pointer, std::to_string(samples),
                       "samples per pose must be between 1 and " + std::to_string(kMaxStudySamplesPerPose));
  }
}

void validate_study_options(const StudyOptions& options) {
  validate_samples_per_pose(options.samples_per_pose, "/samples_per_pose");
  validate_tolerances(options.tolerances);
  validate_threads(options.threads, "/threads");
  for (const auto& [pointer, value] : {std::pair<const char*, double>{"/quantile", options.quantile},
                                       std::pair<const char*, double>{"/quantile_confidence", options.quantile_confidence}}) {
    if (!(value > 0.0 && value < 1.0)) {
      throw InvalidInput(pointer, std::to_string(value), "must lie strictly between 0 and 1");
    }
  }
}

QuantileRanks quantile_confidence_ranks(long long n, double quantile, double confidence) {
  QuantileRanks ranks;
  if (n < 1) return ranks;
  const double alpha_half = 0.5 * (1.0 - confidence);
  const double lp = std::log(quantile), lq = std::log1p(-quantile);
  const double lgn = std::lgamma(static_cast<double>(n) + 1.0);
  auto pmf = [&](long long j) {
    return std::exp(lgn - std::lgamma(static_cast<double>(j) + 1.0) - std::lgamma(static_cast<double>(n - j) + 1.0) +
                    static_cast<double>(j) * lp + static_cast<double>(n - j) * lq);
  };
  // low: the largest r in 1..n with F(r − 1) = P(Bin < r) ≤ α/2 (F accumulated upwards).
  double below = 0.0;  // F(r − 1)
  for (long long r = 1; r <= n; ++r) {
    below += pmf(r - 1);
    if (below > alpha_half) break;
    ranks.low = r;
  }
  // high: the smallest r in 1..n with P(Bin ≥ r) ≤ α/2 (the upper tail accumulated downwards).
  double above = 0.0;  // P(Bin ≥ r)
  for (long long r = n; r >= 1; --r) {
    above += pmf(r);
    if (above > alpha_half) break;
    ranks.high = r;
  }
  return ranks;
}

void validate_tolerances(const Tolerances& t) {
  const std::pair<const char*, double> fields[] = {
      {"/tolerances/bar_length_mm", t.bar_length_mm},
      {"/tolerances/axis_position_mm", t.axis_position_mm},
      {"/tolerances/axis_orientation_arcmin", t.axis_orientation_arcmin},
      {"/tolerances/platform_joint_mm", t.platform_joint_mm},
      {"/tolerances/joint_zero_offset_mm", t.joint_zero_offset_mm}};
  for (const auto& [pointer, value] : fields) {
    if (!std::isfinite(value) || value < 0.0) {
      throw InvalidInput(pointer, value_text(value), "tolerance must be a finite number >= 0");
    }
  }
  if (t.axis_orientation_arcmin > 90.0 * 60.0) {
    throw InvalidInput("/tolerances/axis_orientation_arcmin", value_text(t.axis_orientation_arcmin),
                       "axis cone half-angle must not exceed 5400 arcmin (90 deg)");
  }
}

std::vector<JointVector> commanded_joints(const Geometry& geometry, const Workspace& workspace) {
  std::vector<JointVector> q_mm(workspace.poses.size());
  for (size_t k = 0; k < workspace.poses.size(); ++k) {
    const IkResult ik = inverse_kinematics(geometry, workspace.poses[k], true);
    if (!ik.ok()) {
      const Vector3& p = workspace.poses[k].position_B_mm;
      char where[120];
      std::snprintf(where, sizeof where, "position_mm [%.6g, %.6g, %.6g]", p.x(), p.y(), p.z());
      throw InvalidInput("/workspace/poses/" + std::to_string(k), where,
                         "pose is not reachable by the nominal geometry: " + describe(*ik.failure));
    }
    q_mm[k] = ik.q_mm;
  }
  return q_mm;
}

Geometry sampled_geometry(const Geometry& nominal, const Tolerances& t, std::uint64_t seed,
                          int pose_index, int sample_index, JointVector* joint_offset_mm) {
  detail::SplitMixStream rng(seed, {static_cast<std::uint64_t>(pose_index), static_cast<std::uint64_t>(sample_index)});
  Geometry g = nominal;
  const double psi_max_rad = arcmin_to_rad(t.axis_orientation_arcmin);
  // Every variate is drawn whether or not its source is enabled, so that a source's sample is
  // the same in a single-source study and in the combined one (common random numbers).
  for (int i = 0; i < kLegCount; ++i) {
    Leg& leg = g.legs[i];
    leg.bar_length_mm += rng.symmetric(t.bar_length_mm);
    for (int k = 0; k < 3; ++k) leg.base_anchor_B_mm[k] += rng.symmetric(t.axis_position_mm);
    const double psi_rad = psi_max_rad * rng.uniform();
    const double phi_rad = 2.0 * kPi * rng.uniform();
    if (psi_max_rad > 0.0) leg.axis_B = tilted_axis(nominal.legs[i].axis_B, psi_rad, phi_rad);
    for (int k = 0; k < 3; ++k) leg.platform_joint_P_mm[k] += rng.symmetric(t.platform_joint_mm);
    const double offset_mm = rng.symmetric(t.joint_zero_offset_mm);
    if (joint_offset_mm) (*joint_offset_mm)[i] = offset_mm;
  }
  return g;
}

FieldStatistics field_statistics(const std::vector<double>& values) {
  FieldStatistics s;
  if (values.empty()) return s;
  double sum = 0.0;
  s.max = values.front();
  for (double v : values) {
    sum += v;
    s.max = std::max(s.max, v);
  }
  s.mean = sum / static_cast<double>(values.size());
  if (values.size() > 1) {
    double ss = 0.0;
    for (double v : values) ss += (v - s.mean) * (v - s.mean);
    s.s = std::sqrt(ss / static_cast<double>(values.size() - 1));
  }
  return s;
}

namespace {

// The mean, quantile and quantile interval of |deviation| per component (PoseStudy's fields).
void summarize_samples(std::vector<Vector6>& abs_deviations, const StudyOptions& options, PoseStudy& out) {
  const long long n = static_cast<long long>(abs_deviations.size());
  const double nan = std::numeric_limits<double>::quiet_NaN();
  if (n == 0) {
    out.mean_abs_deviation = out.quantile_abs_deviation = out.quantile_low = out.quantile_high = Vector6::Constant(nan);
    return;
  }
  const QuantileRanks ranks = quantile_confidence_ranks(n, options.quantile, options.quantile_confidence);
  long long estimate = static_cast<long long>(std::ceil(options.quantile * static_cast<double>(n) - 1e-9));
  estimate = std::clamp(estimate, 1LL, n);
  std::vector<double> values(static_cast<size_t>(n));
  auto order_statistic = [&](long long rank) {  // 1-based, ascending
    std::nth_element(values.begin(), values.begin() + (rank - 1), values.end());
    return values[static_cast<size_t>(rank - 1)];
  };
  for (int j = 0; j < 6; ++j) {
    double sum = 0.0;
    for (long long i = 0; i < n; ++i) {
      values[static_cast<size_t>(i)] = abs_deviations[static_cast<size_t>(i)][j];
      sum += values[static_cast<size_t>(i)];
    }
    out.mean_abs_deviation[j] = sum / static_cast<double>(n);
    out.quantile_abs_deviation[j] = order_statistic(estimate);
    out.quantile_low[j] = ranks.low > 0 ? order_statistic(ranks.low) : nan;
    out.quantile_high[j] = ranks.high > 0 ? order_statistic(ranks.high) : nan;
  }
}

}  // namespace

StudyResult run_tolerance_study(const Geometry& geometry, const Workspace& workspace,
                                const StudyOptions& options, const StudyProgress& progress) {
  validate_study_options(options);
  const int pose_count = static_cast<int>(workspace.poses.size());
  const std::vector<JointVector> commanded_q_mm = commanded_joints(geometry, workspace);

  StudyResult result;
  result.poses.resize(pose_count);
  const int samples = options.samples_per_pose;
  const bool offsets = options.tolerances.joint_zero_offset_mm > 0.0;
  auto study_pose = [&](int k) {
    PoseStudy& out = result.poses[k];
    out.nominal = workspace.poses[k];
    const Vector6 nominal_components = out.nominal.components();
    double z_reference_mm = nominal_components[2];
    bool have_reference = options.z_reference == ZReference::nominal;
    double worst_horizontal = -1.0;
    JointVector offset_mm = JointVector::Zero();
    std::vector<Vector6> abs_deviations;  // of the converged samples, for the mean and the quantile
    abs_deviations.reserve(static_cast<size_t>(samples));
    for (int n = 0; n < samples; ++n) {
      const Geometry sample = sampled_geometry(geometry, options.tolerances, options.seed, k, n, &offset_mm);
      const JointVector q_mm = offsets ? JointVector(commanded_q_mm[k] + offset_mm) : commanded_q_mm[k];
      const FkResult fk = forward_kinematics(sample, q_mm, out.nominal, options.fk);
      if (fk.status != FkStatus::converged) {
        ++out.failed_samples;
        continue;
      }
      const Vector6 actual = fk.pose->components();
      if (!have_reference) {  // the authors' quirk: z against the pose's first sample
        z_reference_mm = actual[2];
        have_reference = true;
      }
      Vector6 deviation = actual - nominal_components;
      deviation[2] = actual[2] - z_reference_mm;
      out.max_abs_deviation = out.max_abs_deviation.cwiseMax(deviation.cwiseAbs());
      if (options.keep_sample_deviations) out.sample_deviations.push_back(deviation);
      abs_deviations.push_back(deviation.cwiseAbs());
      const double horizontal = deviation.head<2>().norm();
      if (horizontal > worst_horizontal) {
        worst_horizontal = horizontal;
        out.worst_sample = n;
        out.worst_sample_deviation = deviation;
      }
    }
    summarize_samples(abs_deviations, options, out);
  };

  const int threads = detail::worker_count(options.threads, pose_count);
  result.cancelled = !detail::for_each_index(pose_count, threads, 1, [&](int k, int) { study_pose(k); }, progress);
  if (result.cancelled) return result;
  std::vector<double> field(pose_count);
  for (int j = 0; j < 6; ++j) {
    for (int k = 0; k < pose_count; ++k) field[k] = result.poses[k].max_abs_deviation[j];
    result.statistics[j] = field_statistics(field);
  }
  for (const PoseStudy& p : result.poses) result.total_failed_samples += p.failed_samples;
  return result;
}

}  // namespace hexaglide
