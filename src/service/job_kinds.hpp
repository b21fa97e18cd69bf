// What a worker runs for each stored job: the work of its request, and the sharding of large
// candidate evaluations and of Pareto sweeps into parts that workers run in parallel.
#pragma once

#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "job_runner.hpp"

namespace hexaglide {
struct OptimizationRequest;  // design/optimizer.hpp (not included: Eigen must not follow httplib's resolv.h)
}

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

// An optimization's work (its progress as the job's): the whole optimize_geometry, or without
// the Pareto sweep (the main search a sharded sweep starts from).
JobFunction optimization_work(std::shared_ptr<const OptimizationRequest> request, bool with_sweep);
// An optimization whose main search (its result JSON, as optimization_work without the sweep
// writes it) is to be followed by a sweep: one shard request per radius, each
// {"index", "optimum_values", "time_limit_s" (what the main search left), "request"}. Else empty.
std::vector<std::string> split_pareto_sweep(const JobRecord& job, const std::string& main_result_json);
// A sweep shard's work: pareto_point for its index, as {"point": PARETO_POINT, "feasible",
// "objective_mm", "values", "search_stop"}.
JobFunction pareto_point_work(const JobRecord& shard);
// The optimization's result from its shards (0: the main search, then the points in radius
// order), joined by join_pareto_points: the same bytes as optimize_geometry's result for the same
// seed, apart from wall_s.
nlohmann::json assemble_pareto_sweep(const JobRecord& parent, const std::vector<JobRecord>& shards);

// All of the above, for JobWorkers.
JobKinds service_job_kinds();

struct ServiceConfig;
// The workers' options a service (or `hexaglide worker`) configuration asks for.
WorkerOptions worker_options(const ServiceConfig& config);

}  // namespace hexaglide::service
