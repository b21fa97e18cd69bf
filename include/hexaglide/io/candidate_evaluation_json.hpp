// The JSON form of a candidate-geometry evaluation request and of its ranked result.
#pragma once

#include <nlohmann/json_fwd.hpp>
#include <string>
#include <vector>

#include "hexaglide/design/candidate_evaluation.hpp"
#include "hexaglide/io/study_json.hpp"

namespace hexaglide::io {

constexpr size_t kMaxCandidates = 4096;  // a campaign; shared stores split it into shards

struct EvaluationRequest {
  std::vector<std::string> names;
  std::vector<Geometry> candidates;
  Workspace workspace;
  StudyOptions options;
};

// {"candidates": [{"name"?, "preset" | "geometry"}, ...] (1..kMaxCandidates), "tolerances", "workspace",
//  "samples_per_pose", "seed", "z_reference", "threads"} — the study fields as in a study
// request. Throws InvalidInput (e.g. "/candidates/2/geometry/legs/0/bar_length_mm").
EvaluationRequest evaluation_request_from_json(const nlohmann::json& request);

// One candidate: reachability, conditioning, Monte Carlo and first-order summaries and the
// full study (as study_result_to_json) when it was evaluated.
nlohmann::json candidate_evaluation_to_json(const EvaluationRequest& request, size_t index,
                                            const CandidateEvaluation& evaluation);

// {"index", "name", "monte_carlo_max_horizontal_mm"} of the best candidate so far
// (best_candidate), or null if none was evaluated: a job's progress.
nlohmann::json best_candidate_to_json(const EvaluationRequest& request,
                                      const std::vector<CandidateEvaluation>& evaluations);

// {"ranking": [indices best first], "candidates": [...], "seed", "library_version", ...}.
nlohmann::json evaluation_result_to_json(const EvaluationRequest& request,
                                         const std::vector<CandidateEvaluation>& evaluations);

// The same from the candidates already written by candidate_evaluation_to_json (in index order,
// e.g. gathered from the shards of a job): ranked by rank_by_horizontal_error on the values they
// hold, so the result is the one evaluation_result_to_json writes.
nlohmann::json evaluation_result_from_candidates(const EvaluationRequest& request, nlohmann::json candidates);

}  // namespace hexaglide::io
