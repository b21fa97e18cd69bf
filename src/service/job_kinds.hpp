// What a worker runs for each stored job: the work of its request, and the sharding of large
// candidate evaluations into parts that workers run in parallel.
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "job_runner.hpp"

namespace hexaglide::service {

// The work of a stored job, rebuilt from its kind and request as the POST handler builds it
// (job_routes.cpp); its result carries the request's input_hash. Throws InvalidInput for a bad
// request, std::invalid_argument for an unknown kind.
JobFunction stored_job_work(const JobRecord& record);

// An evaluation with more than shard_candidates candidates: the requests of its shards, each
// {"first_index", "request"} with a slice of the candidates (names made explicit). Else empty.
std::vector<std::string> split_evaluation(const JobRecord& job, int shard_candidates);
// A shard's work: its candidates evaluated, as the whole job would ({"candidates": [...]}).
JobFunction evaluation_shard_work(const JobRecord& shard);
// The evaluation's result from its shards' candidates: ranked and written as the single-process
// job writes it (the same bytes for the same seed).
nlohmann::json assemble_evaluation(const JobRecord& parent, const std::vector<JobRecord>& shards);

// All of the above, for JobWorkers.
JobKinds service_job_kinds();

struct ServiceConfig;
// The workers' options a service (or `hexaglide worker`) configuration asks for.
WorkerOptions worker_options(const ServiceConfig& config);

}  // namespace hexaglide::service
