#include "hexaglide/io/candidate_evaluation_json.hpp"

#include "hexaglide/invalid_input.hpp"
#include "hexaglide/io/geometry_json.hpp"
#include "hexaglide/io/json_reader.hpp"

namespace hexaglide::io {

EvaluationRequest evaluation_request_from_json(const json& request) {
  require_object(request, "");
  reject_unknown_fields(request, {"candidates", "tolerances", "workspace", "samples_per_pose", "seed",
                                  "z_reference", "threads"}, "");
  NamedGeometries list = named_geometries_from_json(require_field(request, "candidates", ""), "/candidates", kMaxCandidates);
  EvaluationRequest r;
  r.names = std::move(list.names);
  r.candidates = std::move(list.geometries);
  // The study fields share the study request's reader: give it a preset placeholder.
  json study = request;
  study.erase("candidates");
  study["preset"] = "paper-prototype";
  // Reachability is each candidate's own result, not a request error.
  const StudyRequest s = study_request_from_json(study, false);
  r.workspace = s.workspace;
  r.options = s.options;
  return r;
}

json candidate_evaluation_to_json(const EvaluationRequest& request, size_t index, const CandidateEvaluation& e) {
  json out = {{"index", index},
              {"name", request.names[index]},
              {"geometry", geometry_to_json(request.candidates[index])},
              {"reachable", e.reach.all_reachable()},
              {"unreachable_poses", e.reach.unreachable_poses},
              {"evaluated", e.evaluated}};
  if (!e.reach.all_reachable()) {
    out["first_unreachable_pose"] = e.reach.first_unreachable_pose;
    out["first_failure"] = e.reach.first_failure;
    return out;
  }
  out["min_stroke_margin_mm"] = e.reach.min_stroke_margin_mm;
  if (!e.evaluated) return out;
  StudyRequest study{request.candidates[index], request.workspace, request.options};
  out["max_condition_number"] = e.max_condition_number;
  out["max_joint_error_amplification"] = e.max_joint_error_amplification;
  out["monte_carlo_max_horizontal_mm"] = e.monte_carlo_max_horizontal_mm;
  out["first_order_max_horizontal_mm"] = e.first_order_max_horizontal_mm;
  out["study"] = study_result_to_json(study, e.study, &e.first_order);
  return out;
}

json best_candidate_to_json(const EvaluationRequest& request, const std::vector<CandidateEvaluation>& evaluations) {
  const int k = best_candidate(evaluations);
  if (k < 0) return nullptr;
  return {{"index", k},
          {"name", request.names[k]},
          {"monte_carlo_max_horizontal_mm", evaluations[k].monte_carlo_max_horizontal_mm}};
}

json evaluation_result_to_json(const EvaluationRequest& request, const std::vector<CandidateEvaluation>& evaluations) {
  json candidates = json::array();
  for (size_t k = 0; k < evaluations.size(); ++k) {
    candidates.push_back(candidate_evaluation_to_json(request, k, evaluations[k]));
  }
  return evaluation_result_from_candidates(request, std::move(candidates));
}

json evaluation_result_from_candidates(const EvaluationRequest& request, json candidates) {
  // What the ranking reads of each candidate; the numbers round-trip through JSON exactly.
  std::vector<CandidateEvaluation> summary(candidates.size());
  for (size_t k = 0; k < candidates.size(); ++k) {
    const json& c = candidates[k];
    summary[k].evaluated = c.at("evaluated").get<bool>();
    if (summary[k].evaluated) {
      summary[k].monte_carlo_max_horizontal_mm = c.at("monte_carlo_max_horizontal_mm").get<double>();
      summary[k].first_order_max_horizontal_mm = c.at("first_order_max_horizontal_mm").get<double>();
    }
  }
  const std::vector<int> ranking = rank_by_horizontal_error(summary);
  for (size_t r = 0; r < ranking.size(); ++r) {
    candidates[ranking[r]]["rank"] = summary[ranking[r]].evaluated ? json(r + 1) : json(nullptr);
  }
  return {{"library_version", HEXAGLIDE_VERSION},
          {"seed", request.options.seed},
          {"samples_per_pose", request.options.samples_per_pose},
          {"z_reference", to_string(request.options.z_reference)},
          {"tolerances", tolerances_to_json(request.options.tolerances)},
          {"ranking", ranking},
          {"ranked_by", "monte_carlo_max_horizontal_mm"},
          {"candidates", std::move(candidates)}};
}

}  // namespace hexaglide::io
