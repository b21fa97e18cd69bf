#include "hexaglide/study/tolerance_study.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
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
      const double horizontal = deviation.head<2>().norm();
      if (horizontal > worst_horizontal) {
        worst_horizontal = horizontal;
        out.worst_sample = n;
        out.worst_sample_deviation = deviation;
      }
    }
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
