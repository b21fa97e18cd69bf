// Large candidate evaluations split into shards of candidates, and their result assembled.
#include <stdexcept>

#include "hexaglide/design/candidate_evaluation.hpp"
#include "hexaglide/io/candidate_evaluation_json.hpp"
#include "hexaglide/io/optimizer_json.hpp"
#include "job_kinds.hpp"

namespace hexaglide::service {

using nlohmann::json;

std::vector<std::string> split_evaluation(const JobRecord& job, int shard_candidates) {
  if (job.kind != "evaluations" || shard_candidates < 1) return {};
  const json request = json::parse(job.request_json);
  if (!request.contains("candidates") || !request["candidates"].is_array() ||
      request["candidates"].size() <= static_cast<size_t>(shard_candidates)) {
    return {};
  }
  // The names a candidate gets by default depend on its index: each shard gets them written out.
  const io::EvaluationRequest parsed = io::evaluation_request_from_json(request);
  const json& candidates = request["candidates"];
  std::vector<std::string> shards;
  for (size_t first = 0; first < candidates.size(); first += static_cast<size_t>(shard_candidates)) {
    json part = request;
    part["candidates"] = json::array();
    for (size_t k = first; k < std::min(candidates.size(), first + static_cast<size_t>(shard_candidates)); ++k) {
      json c = candidates[k];
      c["name"] = parsed.names[k];
      part["candidates"].push_back(std::move(c));
    }
    shards.push_back(json{{"first_index", first}, {"request", std::move(part)}}.dump());
  }
  return shards;
}

JobFunction evaluation_shard_work(const JobRecord& shard) {
  const json body = json::parse(shard.request_json);
  const size_t first = body.at("first_index").get<size_t>();
  auto request = std::make_shared<const io::EvaluationRequest>(io::evaluation_request_from_json(body.at("request")));
  return [request, first](JobContext& context) -> json {
    const size_t n = request->candidates.size();
    json candidates = json::array();
    for (size_t k = 0; k < n; ++k) {
      const std::string stage = "candidate " + std::to_string(first + k + 1) + " (" + request->names[k] + ")";
      if (!context.report(static_cast<double>(k) / n, stage)) return nullptr;
      const CandidateEvaluation e = evaluate_candidate(
          request->candidates[k], request->workspace, request->options,
          [&](int done, int total) { return context.report((k + static_cast<double>(done) / total) / n, stage); });
      if (context.stopping()) return nullptr;
      json c = io::candidate_evaluation_to_json(*request, k, e);
      c["index"] = first + k;
      candidates.push_back(std::move(c));
    }
    return json{{"candidates", std::move(candidates)}};
  };
}

json assemble_evaluation(const JobRecord& parent, const std::vector<JobRecord>& shards) {
  const io::EvaluationRequest request = io::evaluation_request_from_json(json::parse(parent.request_json));
  json candidates = json::array();
  for (const JobRecord& shard : shards) {
    if (shard.state != "succeeded") throw std::runtime_error("shard " + shard.id + " is " + shard.state);
    json part = json::parse(inflate_text(shard.result_deflated, shard.result_bytes));
    for (json& c : part.at("candidates")) candidates.push_back(std::move(c));
  }
  if (candidates.size() != request.candidates.size()) {
    throw std::runtime_error("the shards of job " + parent.id + " hold " + std::to_string(candidates.size()) +
                             " candidates, the request " + std::to_string(request.candidates.size()));
  }
  json out = io::evaluation_result_from_candidates(request, std::move(candidates));
  out["input_hash"] = parent.input_hash;
  return out;
}

JobKinds service_job_kinds() {
  JobKinds kinds;
  kinds.work = [](const JobRecord& record) -> JobFunction {
    if (record.kind == "evaluation-shards") return evaluation_shard_work(record);
    if (record.kind == "optimization-shards") return pareto_point_work(record);
    if (record.kind == "optimizations") {
      // The main search; its sweep follows in shards (split_pareto_sweep).
      auto request = std::make_shared<const OptimizationRequest>(
          io::optimization_request_from_json(json::parse(record.request_json)));
      return [work = optimization_work(request, false), hash = record.input_hash](JobContext& context) -> json {
        json out = work(context);
        if (out.is_object()) out["input_hash"] = hash;
        return out;
      };
    }
    return stored_job_work(record);
  };
  kinds.split = split_evaluation;
  kinds.split_after = split_pareto_sweep;
  kinds.assemble = [](const JobRecord& parent, const std::vector<JobRecord>& shards) {
    return parent.kind == "optimizations" ? assemble_pareto_sweep(parent, shards) : assemble_evaluation(parent, shards);
  };
  kinds.shard_kind = [](const std::string& parent_kind) {
    return parent_kind == "optimizations" ? "optimization-shards" : "evaluation-shards";
  };
  return kinds;
}

}  // namespace hexaglide::service
