// The paper's stochastic tolerance study: sample geometries, solve FK, record pose deviations.
#pragma once

#include <cstdint>
#include <functional>
#include <vector>

#include "hexaglide/enum_names.hpp"
#include "hexaglide/kinematics/kinematics.hpp"
#include "hexaglide/kinematics/workspace.hpp"

namespace hexaglide {

// Half-widths of the manufacturing tolerances. Zero disables a source.
struct Tolerances {
  double bar_length_mm = 0.0;            // L_i ~ U(L − t, L + t), per bar
  double axis_position_mm = 0.0;         // each S_i coordinate ~ + U(−t, t)
  double axis_orientation_arcmin = 0.0;  // tilt ψ ~ U(0, t), azimuth φ ~ U(0, 360°)
  double platform_joint_mm = 0.0;        // extension: each P_i coordinate ~ + U(−t, t)
  double joint_zero_offset_mm = 0.0;     // extension: each joint zero ~ + U(−t, t)
};

enum class ZReference {
  nominal,       // |z − z_nominal| (correct)
  first_sample,  // |z − z of sample 0 at the pose|: the authors' notebook quirk
};
template <>
struct EnumNames<ZReference> {
  static constexpr EnumName<ZReference> table[] = {
      {ZReference::nominal, "nominal"},
      {ZReference::first_sample, "first_sample"},
  };
  static constexpr const char* hint = "";
};
const char* to_string(ZReference reference);

struct StudyOptions {
  Tolerances tolerances;
  int samples_per_pose = 100;
  std::uint64_t seed = 1;
  ZReference z_reference = ZReference::nominal;
  int threads = 0;  // 0: all cores. Results do not depend on it.
  FkOptions fk;
  bool keep_sample_deviations = false;  // fill PoseStudy::sample_deviations (for quantiles)
  // The per-pose quantile of |deviation| reported beside the maximum, and the confidence of its
  // two-sided distribution-free interval; both in (0, 1).
  double quantile = 0.95;
  double quantile_confidence = 0.95;
};

// Statistics of one component's field over the poses: max, mean and sample standard deviation
// (N − 1 in the denominator), as the paper's Tables 3–6.
struct FieldStatistics {
  double max = 0.0;
  double mean = 0.0;
  double s = 0.0;
};

struct PoseStudy {
  Pose nominal;
  // Max over samples of |deviation| per component: x, y, z in mm, rx, ry, rz in rad.
  Vector6 max_abs_deviation = Vector6::Zero();
  int worst_sample = -1;  // sample with the largest horizontal deviation sqrt(dx² + dy²)
  Vector6 worst_sample_deviation = Vector6::Zero();  // signed, same units
  int failed_samples = 0;  // samples whose FK did not converge (excluded from the maxima)
  // With StudyOptions::keep_sample_deviations: every converged sample's signed deviation, in
  // sample order (same units as max_abs_deviation); empty otherwise.
  std::vector<Vector6> sample_deviations;
  // Over the converged samples, per component (units as max_abs_deviation): the mean of
  // |deviation|, the StudyOptions::quantile of |deviation| (nearest rank) and the order statistics
  // that bound it with StudyOptions::quantile_confidence (quantile_confidence_ranks); a bound is
  // NaN when the samples are too few for it, all are NaN when no sample converged.
  Vector6 mean_abs_deviation = Vector6::Zero();
  Vector6 quantile_abs_deviation = Vector6::Zero();
  Vector6 quantile_low = Vector6::Zero();
  Vector6 quantile_high = Vector6::Zero();
};

// 1-based ranks (ascending) of the order statistics X_(low) ≤ X_(high) of n i.i.d. samples that
// enclose the `quantile` (in (0, 1)) with probability at least `confidence` whatever the
// distribution, each side missing with at most (1 − confidence)/2: low is the largest r with
// P(Binomial(n, quantile) < r) ≤ (1 − c)/2, high the smallest r with P(Binomial(n, quantile) ≥ r)
// ≤ (1 − c)/2. A side is 0 when n samples are too few for it (e.g. high for n < 72 at 0.95/0.95).
struct QuantileRanks {
  long long low = 0;
  long long high = 0;
};
QuantileRanks quantile_confidence_ranks(long long n, double quantile, double confidence);

struct StudyResult {
  std::vector<PoseStudy> poses;  // in workspace order
  std::array<FieldStatistics, 6> statistics;  // per component, units as max_abs_deviation
  int total_failed_samples = 0;
  bool cancelled = false;
};

constexpr long long kMaxStudySamplesPerPose = 1000000;

// Throws InvalidInput(pointer, samples, ...) unless 1 ≤ samples ≤ kMaxStudySamplesPerPose (a
// long long, so that a surface checks its value before narrowing it).
void validate_samples_per_pose(long long samples, const std::string& pointer);

// Throws InvalidInput for options out of range: samples per pose 1..1e6 (/samples_per_pose),
// quantile and its confidence in (0, 1) (/quantile, /quantile_confidence),
// tolerances (validate_tolerances), threads (validate_threads, /threads).
void validate_study_options(const StudyOptions& options);

// Progress callback: (poses done, poses total). Returning false cancels the study; the result
// then has cancelled = true and statistics over the poses finished so far are not computed.
using StudyProgress = std::function<bool(int, int)>;

// For every workspace pose: commanded joints q from the nominal geometry's IK, then for each
// sample a geometry drawn from the tolerances (independent random stream per pose and sample
// index, derived from the seed) and its FK at q started from the nominal pose.
// Throws InvalidInput for bad options (samples outside 1..1e6, negative tolerances) or if a
// workspace pose is not reachable by the nominal geometry (pointer /workspace/poses/<k>).
StudyResult run_tolerance_study(const Geometry& geometry, const Workspace& workspace,
                                const StudyOptions& options,
                                const StudyProgress& progress = nullptr);

// The geometry of sample `sample_index` at pose `pose_index` (for reproducing a worst sample).
Geometry sampled_geometry(const Geometry& nominal, const Tolerances& tolerances,
                          std::uint64_t seed, int pose_index, int sample_index,
                          JointVector* joint_offset_mm = nullptr);

FieldStatistics field_statistics(const std::vector<double>& values);

// The nominal geometry's IK at every workspace pose, stroke included. Throws InvalidInput
// ("/workspace/poses/<k>") naming the first pose that is unreachable or outside the stroke.
std::vector<JointVector> commanded_joints(const Geometry& geometry, const Workspace& workspace);

// Throws InvalidInput ("/tolerances/<field>") for a negative or non-finite tolerance.
void validate_tolerances(const Tolerances& tolerances);

}  // namespace hexaglide
