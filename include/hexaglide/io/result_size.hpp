// Upper bounds of every job kind's JSON result, known from its request before any work is done.
#pragma once

#include <string>

#include "hexaglide/design/optimizer.hpp"
#include "hexaglide/io/candidate_evaluation_json.hpp"
#include "hexaglide/io/check_json.hpp"
#include "hexaglide/io/diagnosis_json.hpp"
#include "hexaglide/io/motion_json.hpp"
#include "hexaglide/io/study_json.hpp"

namespace hexaglide::io {

// The result's size bound in bytes of JSON text (as the writers in this folder write it, compact)
// and the request field it grows with (a JSON pointer), so that a server can refuse at POST
// what would exceed its limit and say why. Each bound counts every number at its widest
// (kResultNumberBytes) and every key and text the writer adds; a test holds each bound against
// the written size of real results.
struct ResultSize {
  double bytes = 0.0;
  std::string pointer;  // "/workspace", "/candidates", "/recording_csv", ...
};

// Bytes of one number at its widest ("-1.2345678901234567e-308,").
constexpr double kResultNumberBytes = 25;

// study_result_to_json with first-order propagation: grows with the workspace's poses.
ResultSize study_result_size(const StudyRequest& request);
// evaluation_result_to_json: every candidate's geometry and study; grows with candidates × poses.
ResultSize evaluation_result_size(const EvaluationRequest& request);
// deviation_map_to_json (per point and blend) or conditioning_map_to_json (per point and field);
// grows with the workspace's points.
ResultSize map_result_size(const MapRequest& request);
// optimization_result_to_json: the start's and the optimum's studies (workspace poses), one
// summary per start (search starts, two feasibility phases), the thinned history, the Pareto points.
ResultSize optimization_result_size(const OptimizationRequest& request);
// diagnosis_to_json with per-stop data: three residual analyses per stop and, for each of at most
// SelectionOptions::max_effects findings, one series per leg; grows with the recording's stops.
ResultSize diagnosis_result_size(const DiagnosisRequest& request);
// check_result_to_json: one entry per candidate and limit; grows with candidates × limits.
ResultSize check_result_size(const CheckRequest& request);

}  // namespace hexaglide::io
