// Optimizations with a Pareto sweep split into the main search and one shard per footprint
// radius, and their result assembled.
#include <stdexcept>

#include "hexaglide/design/optimizer.hpp"
#include "hexaglide/enum_names.hpp"
#include "hexaglide/io/optimizer_json.hpp"
#include "job_kinds.hpp"

namespace hexaglide::service {

using nlohmann::json;

namespace {

OptimizationProgress optimization_progress(JobContext& context, double budget, const std::string& stage) {
  return [&context, budget, stage](long evaluations, double best_mm, bool feasible) {
    return context.report(std::min(0.99, evaluations / budget), stage + ": " + std::to_string(evaluations) + " evaluations",
                          json{{"evaluations", evaluations}, {"best_objective_mm", best_mm}, {"feasible", feasible}});
  };
}

Eigen::VectorXd read_values(const json& values) {
  Eigen::VectorXd v(static_cast<Eigen::Index>(values.size()));
  for (size_t k = 0; k < values.size(); ++k) v[static_cast<Eigen::Index>(k)] = values[k].get<double>();
  return v;
}

}  // namespace

JobFunction optimization_work(std::shared_ptr<const OptimizationRequest> request, bool with_sweep) {
  return [request, with_sweep](JobContext& context) -> json {
    context.report(0.0, "geometry search: starting");
    const OptimizationProgress progress =
        optimization_progress(context, static_cast<double>(request->search.max_evaluations), "geometry search");
    const OptimizationResult result = with_sweep ? optimize_geometry(*request, progress)
                                                 : optimize_geometry_without_sweep(*request, progress);
    if (context.stopping()) return nullptr;
    return io::optimization_result_to_json(*request, result);
  };
}

std::vector<std::string> split_pareto_sweep(const JobRecord& job, const std::string& main_result_json) {
  if (job.kind != "optimizations") return {};
  const json body = json::parse(job.request_json);
  const OptimizationRequest request = io::optimization_request_from_json(body);
  const json main = json::parse(main_result_json);
  const StopReason stop = parse_enum<StopReason>(main.at("stop_reason").get<std::string>(), "/stop_reason");
  if (!pareto_sweep_follows(request, !main.at("optimum").is_null(), stop)) return {};
  json optimum_values = json::array();
  for (const json& v : main.at("variables")) optimum_values.push_back(v.at("optimum"));
  // What is left of the request's wall-clock safety net after the main search.
  const double time_limit_s = std::max(1e-3, request.search.time_limit_s - main.at("wall_s").get<double>());
  std::vector<std::string> shards;
  for (size_t k = 0; k < request.pareto_footprint_radii_mm.size(); ++k) {
    shards.push_back(json{{"index", k},
                          {"optimum_values", optimum_values},
                          {"time_limit_s", time_limit_s},
                          {"request", body}}
                         .dump());
  }
  return shards;
}

JobFunction pareto_point_work(const JobRecord& shard) {
  const json body = json::parse(shard.request_json);
  auto request = std::make_shared<const OptimizationRequest>(io::optimization_request_from_json(body.at("request")));
  const int index = body.at("index").get<int>();
  const Eigen::VectorXd optimum = read_values(body.at("optimum_values"));
  const double time_limit_s = body.at("time_limit_s").get<double>();
  return [request, index, optimum, time_limit_s](JobContext& context) -> json {
    const double radius = pareto_radii(*request)[static_cast<size_t>(index)];
    const std::string stage = "Pareto point " + std::to_string(index + 1) + " of " +
                              std::to_string(request->pareto_footprint_radii_mm.size()) + " (footprint " +
                              json(radius).dump() + " mm)";
    context.report(0.0, stage);
    const ParetoPoint p = pareto_point(
        *request, optimum, index, time_limit_s,
        optimization_progress(context, static_cast<double>(request->pareto_max_evaluations_per_point), stage));
    if (context.stopping()) return nullptr;
    json values = json::array();
    for (Eigen::Index k = 0; k < p.values.size(); ++k) values.push_back(p.values[k]);
    return json{{"point", io::pareto_point_to_json(p)},
                {"feasible", p.feasible},
                {"objective_mm", p.feasible ? json(p.objective_mm) : json(nullptr)},
                {"values", values},
                {"search_stop", to_string(p.search_stop)}};
  };
}

json assemble_pareto_sweep(const JobRecord& parent, const std::vector<JobRecord>& shards) {
  const OptimizationRequest request = io::optimization_request_from_json(json::parse(parent.request_json));
  for (const JobRecord& shard : shards) {
    if (shard.state != "succeeded") throw std::runtime_error("shard " + shard.id + " is " + shard.state);
  }
  if (shards.size() != request.pareto_footprint_radii_mm.size() + 1) {
    throw std::runtime_error("job " + parent.id + " has " + std::to_string(shards.size()) + " shards, its sweep " +
                             std::to_string(request.pareto_footprint_radii_mm.size()) + " radii and the main search");
  }
  // Shard 0: the main search's result as the single process writes it before the sweep.
  json out = json::parse(inflate_text(shards[0].result_deflated, shards[0].result_bytes));
  std::vector<json> written;
  std::vector<ParetoPoint> points;
  for (size_t k = 1; k < shards.size(); ++k) {
    json part = json::parse(inflate_text(shards[k].result_deflated, shards[k].result_bytes));
    ParetoPoint p;  // what join_pareto_points decides on
    p.footprint_radius_mm = part.at("point").at("footprint_radius_mm").get<double>();
    p.evaluations = part.at("point").at("evaluations").get<long>();
    p.feasible = part.at("feasible").get<bool>();
    if (p.feasible) p.objective_mm = part.at("objective_mm").get<double>();
    p.values = read_values(part.at("values"));
    p.search_stop = parse_enum<StopReason>(part.at("search_stop").get<std::string>(), "/search_stop");
    points.push_back(std::move(p));
    written.push_back(std::move(part.at("point")));
  }
  const ParetoSweep sweep = join_pareto_points(request, std::move(points));
  json pareto = json::array();
  for (size_t k = 0; k < sweep.points.size(); ++k) {
    const ParetoPoint& p = sweep.points[k];
    pareto.push_back(p.design_from_footprint_radius_mm ? io::pareto_point_to_json(p) : std::move(written[k]));
  }
  const StopReason main_stop = parse_enum<StopReason>(out.at("stop_reason").get<std::string>(), "/stop_reason");
  out["pareto"] = std::move(pareto);
  out["evaluations"] = out.at("evaluations").get<long>() + sweep.evaluations;
  out["stop_reason"] = to_string(stop_reason_after_sweep(main_stop, sweep));
  return out;
}

}  // namespace hexaglide::service
