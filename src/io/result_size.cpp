#include "hexaglide/io/result_size.hpp"

#include <algorithm>

namespace hexaglide::io {
namespace {

constexpr double kNumber = kResultNumberBytes;
// The fields every result opens with (library version, seed, tolerances, statistics, ...).
constexpr double kHeaderBytes = 8192;
// A geometry as geometry_to_json writes it: 6 legs of 12 numbers, home, strokes and their keys.
constexpr double kGeometryBytes = 6 * (12 * kNumber + 160) + 20 * kNumber + 600;
// One pose of a study: the pose (6), max_abs_deviation, worst_sample_deviation, first-order
// worst_case and rms, mean_abs_deviation and the quantile estimate with its low and high bounds
// (6 each), 5 more scalars, and the keys (~650 bytes).
constexpr double kStudyPoseBytes = 59 * kNumber + 650;

double study_bytes(size_t poses) { return kHeaderBytes + static_cast<double>(poses) * kStudyPoseBytes; }

double text_bytes(const std::string& s) { return 2.0 * static_cast<double>(s.size()) + 2; }  // escapes at most double

}  // namespace

ResultSize study_result_size(const StudyRequest& request) {
  return {study_bytes(request.workspace.poses.size()) + text_bytes(request.geometry.name), "/workspace"};
}

ResultSize evaluation_result_size(const EvaluationRequest& request) {
  double bytes = kHeaderBytes;
  for (size_t k = 0; k < request.candidates.size(); ++k) {
    // index, name, geometry, reach (a failure text of ~300 bytes), criteria, rank, the study
    bytes += 1024 + text_bytes(request.names[k]) + 2 * text_bytes(request.candidates[k].name) + kGeometryBytes +
             study_bytes(request.workspace.poses.size());
  }
  return {bytes, request.candidates.size() > 1 ? "/candidates" : "/workspace"};
}

ResultSize map_result_size(const MapRequest& request) {
  const double points = static_cast<double>(request.workspace.poses.size());
  const double echo = 6 * kNumber + 8;  // positions_mm and rotations_deg
  double per_point = 0.0;
  if (request.kind == MapKind::deviation) {
    // per blend: 10 numbers, or 7 nulls and a failure entry (index, status, reason of ~250 bytes)
    const double blends = static_cast<double>(std::max<size_t>(1, request.deviation.blends.size()));
    per_point = blends * std::max(10 * kNumber, 7 * 5 + 400.0);
  } else {
    // one number per field, or nulls and a failure entry (index, reason, the IK failure ~400 bytes)
    const double fields = static_cast<double>(std::size(kMotionQualityFields));
    per_point = std::max(fields * kNumber, fields * 5 + 600.0);
  }
  return {kHeaderBytes + text_bytes(request.geometry.name) + points * (echo + per_point), "/workspace"};
}

ResultSize optimization_result_size(const OptimizationRequest& request) {
  const double variables = static_cast<double>(request.space.variables.size());
  const double poses = static_cast<double>(request.workspace_offsets.poses.size());
  // A design: geometry, values (name and number each), criteria with every constraint's entry
  // (its where text ~200 bytes), and its Monte Carlo study over the workspace.
  const double constraints = kConstraintKinds * (6 * kNumber + 300);
  const double design = kGeometryBytes + variables * (kNumber + 40) + constraints + 1024 +
                        study_bytes(request.workspace_offsets.poses.size()) + text_bytes(request.space.start.name);
  const double starts = static_cast<double>(request.search.starts) + 2;  // + the feasibility phases
  const double start_bytes = variables * (kNumber + 40) + 5 * kNumber + 300;
  const double history = 4096 * (5 * kNumber + 120);  // thinned by halves beyond 4096 points
  const double pareto = static_cast<double>(request.pareto_footprint_radii_mm.size()) *
                        (kGeometryBytes + 7 * kNumber + kConstraintKinds * 24 + 340);  // + design_from_footprint_radius_mm
  const double variable_table = variables * (4 * kNumber + 120);
  // the message names every violated constraint with its where text
  const double bytes = kHeaderBytes + 4096 + variable_table + 2 * design + starts * start_bytes + history + pareto;
  // what grows with the request: the workspace (the studies) unless the starts dominate
  const bool by_starts = starts * start_bytes > 2 * poses * kStudyPoseBytes;
  return {bytes, by_starts ? "/search/starts" : "/workspace"};
}

ResultSize diagnosis_result_size(const DiagnosisRequest& request) {
  const double stops = static_cast<double>(request.recording.stops.size());
  const double findings = static_cast<double>(std::max(0, request.options.selection.max_effects));
  // per stop: three analyses (baseline, geometry, final) of 9 residuals (3 position, 6 joint);
  // per finding and leg: signal, residual before and after
  const double per_stop = 3 * 9 * kNumber + findings * kLegCount * 3 * kNumber;
  // analyses' summaries and maps, identifiability, parameters, findings' and selection texts,
  // the calibrated model, the dictionary's skipped effects
  const double fixed = kHeaderBytes + 3 * 32768 + findings * 16384 + 65536 + 2 * kGeometryBytes;
  return {fixed + stops * per_stop, "/recording_csv"};
}

ResultSize check_result_size(const CheckRequest& request) {
  double limit_bytes = 0.0;
  for (const Limit& l : request.budget.limits) {
    // name, quantity, unit, bounds, measured, margin, where and detail texts, the pose (6 numbers)
    limit_bytes += 1600 + 12 * kNumber + text_bytes(l.name);
  }
  double bytes = kHeaderBytes + text_bytes(request.budget.name);
  for (size_t k = 0; k < request.candidates.size(); ++k) bytes += 512 + text_bytes(request.names[k]) + limit_bytes;
  return {bytes, request.candidates.size() > 1 ? "/candidates" : "/budget/limits"};
}

}  // namespace hexaglide::io
