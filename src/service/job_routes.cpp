#include <openssl/rand.h>
#include <zlib.h>

#include "hexaglide/invalid_input.hpp"
#include "hexaglide/io/candidate_evaluation_json.hpp"
#include "hexaglide/io/check_json.hpp"
#include "hexaglide/diagnosis/diagnosis.hpp"
#include "hexaglide/io/diagnosis_json.hpp"
#include "hexaglide/io/geometry_json.hpp"
#include "hexaglide/io/json_reader.hpp"
#include "hexaglide/io/motion_json.hpp"
#include "hexaglide/io/recording_csv.hpp"
#include "hexaglide/io/result_size.hpp"
#include "hexaglide/io/optimizer_json.hpp"
#include "hexaglide/design/optimizer.hpp"
#include "hexaglide/motion/path_deviation.hpp"
#include "hexaglide/motion/workspace_maps.hpp"
#include "hexaglide/io/study_json.hpp"
#include "job_kinds.hpp"
#include "job_runner.hpp"
#include "problem.hpp"
#include "request_body.hpp"
#include "routes.hpp"

namespace hexaglide::service {
namespace {

using nlohmann::json;

// 128 bits from the operating system's cryptographic generator: unguessable, unlike a seeded PRNG
// whose state can be recovered from the ids it has given out.
std::string new_job_id() {
  unsigned char bytes[16];
  if (RAND_bytes(bytes, sizeof bytes) != 1) throw std::runtime_error("no random bytes for a job id");
  static const char* hex = "0123456789abcdef";
  std::string id;
  for (unsigned char b : bytes) {
    id += hex[b >> 4];
    id += hex[b & 15];
  }
  return id;
}

// A validated request turned into work: its seed, the function that computes the result and the
// bound of the result's size from io/result_size.hpp (the service refuses at POST what would
// exceed its limit).
struct ParsedJob {
  std::uint64_t seed = 0;
  JobFunction work;
  io::ResultSize result_size;
};

using JobParser = std::function<ParsedJob(const json& body)>;

ParsedJob parse_study(const json& body) {
  auto request = std::make_shared<const io::StudyRequest>(io::study_request_from_json(body));
  return {request->options.seed, [request](JobContext& context) -> json {
            const int total = static_cast<int>(request->workspace.poses.size());
            context.report(0.0, "Monte Carlo study: pose 0 of " + std::to_string(total));
            const StudyResult study = run_tolerance_study(
                request->geometry, request->workspace, request->options, [&](int done, int n) {
                  return context.report(0.95 * done / n, "Monte Carlo study: pose " + std::to_string(done) + " of " +
                                                              std::to_string(n));
                });
            if (study.cancelled) return nullptr;
            context.report(0.95, "first-order propagation");
            const FirstOrderResult first_order =
                first_order_propagation(request->geometry, request->workspace, request->options.tolerances);
            return io::study_result_to_json(*request, study, &first_order);
          },
          io::study_result_size(*request)};
}

ParsedJob parse_evaluation(const json& body) {
  auto request = std::make_shared<const io::EvaluationRequest>(io::evaluation_request_from_json(body));
  return {request->options.seed, [request](JobContext& context) -> json {
            const size_t n = request->candidates.size();
            std::vector<CandidateEvaluation> evaluations;
            for (size_t k = 0; k < n; ++k) {
              const std::string stage = "candidate " + std::to_string(k + 1) + " of " + std::to_string(n) + " (" +
                                        request->names[k] + ")";
              if (!context.report(static_cast<double>(k) / n, stage + ": reachability")) return nullptr;
              evaluations.push_back(evaluate_candidate(
                  request->candidates[k], request->workspace, request->options, [&](int done, int total) {
                    return context.report((k + static_cast<double>(done) / total) / n,
                                          stage + ": Monte Carlo study, pose " + std::to_string(done) + " of " +
                                              std::to_string(total));
                  }));
              if (context.stopping()) return nullptr;
              context.report(static_cast<double>(k + 1) / n, stage + ": done",
                             io::best_candidate_to_json(*request, evaluations));
            }
            return io::evaluation_result_to_json(*request, evaluations);
          },
          io::evaluation_result_size(*request)};
}

ParsedJob parse_optimization(const json& body) {
  auto request = std::make_shared<const OptimizationRequest>(io::optimization_request_from_json(body));
  return {request->search.seed, optimization_work(request, true), io::optimization_result_size(*request)};
}

// The request is read and checked by io::diagnosis_request_from_json.
ParsedJob parse_diagnosis(const json& body) {
  io::DiagnosisRequest request = io::diagnosis_request_from_json(body);
  const io::ResultSize size = io::diagnosis_result_size(request);
  auto job = std::make_shared<const std::tuple<Geometry, Recording, DiagnosisOptions>>(
      std::move(request.nominal), std::move(request.recording), request.options);
  return {0, [job](JobContext& context) -> json {
            const auto& [geometry, rec, opts] = *job;
            const Diagnosis d = diagnose(rec, geometry, opts, [&](double fraction, const std::string& stage) {
              return context.report(fraction, stage);
            });
            if (context.stopping()) return nullptr;
            return io::diagnosis_to_json(d, geometry);
          },
          size};
}

ParsedJob parse_map(const json& body) {
  auto parsed = std::make_shared<const io::MapRequest>(io::map_request_from_json(body));
  return {0, [parsed](JobContext& context) -> json {
            auto request = std::make_unique<io::MapRequest>(*parsed);  // this run's copy holds the callback
            const std::string what = std::string(to_string(request->kind)) + " map: point ";
            const MapProgress progress = [&](int done, int total) {
              return context.report(static_cast<double>(done) / total,
                                    what + std::to_string(done) + " of " + std::to_string(total));
            };
            if (request->kind == io::MapKind::deviation) {
              request->deviation.progress = progress;
              const DeviationMap map = deviation_map(request->geometry, request->start, request->workspace, request->deviation);
              return map.cancelled ? json(nullptr) : io::deviation_map_to_json(*request, map);
            }
            request->conditioning.progress = progress;
            const ConditioningMap map = conditioning_map(request->geometry, request->workspace, request->conditioning);
            return map.cancelled ? json(nullptr) : io::conditioning_map_to_json(*request, map);
          },
          io::map_result_size(*parsed)};
}

// {"budget", "candidates", "calibrated_model"? | "recording_csv"?}: every candidate against the accuracy budget.
ParsedJob parse_check(const json& body) {
  auto request = std::make_shared<const io::CheckRequest>(io::check_request_from_json(body));
  return {request->budget.monte_carlo.seed, [request](JobContext& context) -> json {
            const size_t n = request->candidates.size();
            std::vector<CandidateCheck> checks;
            for (size_t k = 0; k < n; ++k) {
              const std::string stage = "candidate " + std::to_string(k + 1) + " of " + std::to_string(n) + " (" +
                                        request->names[k] + "): ";
              std::optional<PredictedAccuracy> predicted = request->predicted;
              if (request->recording) {
                if (!context.report(static_cast<double>(k) / n, stage + "diagnosing the recording")) return nullptr;
                const Diagnosis d = diagnose(*request->recording, request->candidates[k], DiagnosisOptions{});
                predicted = PredictedAccuracy{d.predicted_accuracy_mm, "diagnosis of recording_csv"};
              }
              checks.push_back(check_candidate(request->names[k], request->candidates[k], request->budget, predicted,
                                               [&](double fraction, const std::string& what) {
                                                 return context.report((k + fraction) / n, stage + what);
                                               }));
              if (checks.back().cancelled || context.stopping()) return nullptr;
            }
            return io::check_result_to_json(request->budget, checks);
          },
          io::check_result_size(*request)};
}

json status_json(const JobRecord& r, const std::optional<LiveJob>& live) {
  json out = {{"id", r.id},
              {"kind", r.kind},
              {"state", live ? live->state : r.state},
              {"location", "/api/v1/" + r.kind + "/" + r.id},
              {"created_at", r.created_at},
              {"updated_at", r.updated_at},
              {"input_hash", r.input_hash},
              {"seed", r.seed},
              {"library_version", HEXAGLIDE_VERSION}};
  if (live) {
    out["progress"] = {{"fraction", live->progress.fraction},
                       {"stage", live->progress.stage},
                       {"best_so_far", live->progress.best_so_far}};
  } else if (r.state == "succeeded") {
    out["progress"] = {{"fraction", 1.0}, {"stage", "done"}, {"best_so_far", nullptr}};
  }
  if (!r.result_json.empty()) {  // a record from before results were stored compressed
    json result = json::parse(r.result_json);
    result["input_hash"] = r.input_hash;
    out["result"] = std::move(result);
  }
  if (!r.error_json.empty()) out["error"] = json::parse(r.error_json);
  if (r.state == "interrupted") {
    out["detail"] = "the server stopped while this job was queued or running; resubmit the request to run it";
  }
  if (!r.request_json.empty()) out["request"] = json::parse(r.request_json);
  return out;
}

// The status, with the stored result streamed into it from its compressed form: a GET holds the
// compressed bytes and 64 KB buffers, never the whole result text or a parsed document.
void send_status_streaming_result(httplib::Response& res, const json& status, std::string deflated,
                                  std::uint64_t result_bytes) {
  struct State {
    std::string head;  // the status object without its closing brace, then "result":
    std::string deflated;
    z_stream z{};
    bool started = false, finished = false;
    std::vector<char> buffer = std::vector<char>(65536);
    ~State() {
      if (started) inflateEnd(&z);
    }
  };
  auto state = std::make_shared<State>();
  state->head = status.dump(-1, ' ', false, json::error_handler_t::replace);
  state->head.pop_back();
  state->head += state->head.size() > 1 ? ",\"result\":" : "\"result\":";
  state->deflated = std::move(deflated);
  const size_t total = state->head.size() + result_bytes + 1;
  res.set_content_provider(total, "application/json", [state, total](size_t offset, size_t, httplib::DataSink& sink) {
    State& st = *state;
    if (offset < st.head.size()) return sink.write(st.head.data() + offset, st.head.size() - offset);
    if (!st.started) {
      if (inflateInit(&st.z) != Z_OK) return false;
      st.started = true;
      st.z.next_in = reinterpret_cast<Bytef*>(st.deflated.data());
      st.z.avail_in = static_cast<uInt>(st.deflated.size());
    }
    if (!st.finished) {
      st.z.next_out = reinterpret_cast<Bytef*>(st.buffer.data());
      st.z.avail_out = static_cast<uInt>(st.buffer.size());
      const int rc = inflate(&st.z, Z_NO_FLUSH);
      if (rc != Z_OK && rc != Z_STREAM_END) return false;
      const size_t n = st.buffer.size() - st.z.avail_out;
      if (rc == Z_STREAM_END) st.finished = true;
      if (offset + n >= total) return false;  // the stored size is wrong: never overrun the length
      if (n > 0) return sink.write(st.buffer.data(), n);
      return true;
    }
    if (offset + 1 != total) return false;
    return sink.write("}", 1);
  });
}

void register_kind(const RouteContext& c, const std::string& kind, JobParser parse) {
  const std::string base = "/api/v1/" + kind;
  c.routes.add("POST", base, [&c, kind, parse](const httplib::Request& req, httplib::Response& res) {
    const std::optional<json> body = json_body(req, res, c.config.max_json_depth);
    if (!body) return;
    ParsedJob job;
    try {
      job = parse(*body);
      if (job.result_size.bytes > static_cast<double>(c.config.max_result_bytes)) {
        char size[64];
        std::snprintf(size, sizeof size, "%.0f", job.result_size.bytes);
        throw InvalidInput(job.result_size.pointer, std::string(size) + " bytes",
                           "the result would take up to " + std::string(size) + " bytes; this server keeps results up to " +
                               std::to_string(c.config.max_result_bytes) + " bytes (make " + job.result_size.pointer + " smaller)");
      }
    } catch (const InvalidInput& e) {
      send_invalid_input(req, res, e);
      return;
    }
    JobRecord record;
    record.id = new_job_id();
    record.kind = kind;
    record.owner = c.access.caller(req);
    record.request_json = body->dump();
    record.input_hash = sha256_hex(record.request_json);
    record.seed = job.seed;
    record.created_at = utc_now_rfc3339();
    // The stored result carries its request's hash, so that GET can stream it as it is.
    JobFunction work = [work = std::move(job.work), hash = record.input_hash](JobContext& context) -> json {
      json out = work(context);
      if (out.is_object()) out["input_hash"] = hash;
      return out;
    };
    if (!c.runner.submit(record, std::move(work))) {
      res.set_header("Retry-After", "10");
      send_problem(req, res, 503, "Job queue full",
                   "the server already holds " + std::to_string(c.runner.max_queued()) +
                       " queued jobs; retry after 10 s");
      return;
    }
    const std::string location = "/api/v1/" + kind + "/" + record.id;
    res.set_header("Location", location);
    send_json(res, {{"id", record.id}, {"state", "queued"}, {"location", location}, {"input_hash", record.input_hash},
                    {"seed", record.seed}},
              202);
  });

  c.routes.add("GET", base, [&c, kind](const httplib::Request& req, httplib::Response& res) {
    json jobs = json::array();
    for (const JobRecord& r : c.store.list(kind, c.access.caller(req), 100)) {
      const std::optional<LiveJob> live = c.runner.live(r.id);
      jobs.push_back({{"id", r.id},
                      {"state", live ? live->state : r.state},
                      {"location", "/api/v1/" + kind + "/" + r.id},
                      {"created_at", r.created_at},
                      {"updated_at", r.updated_at},
                      {"input_hash", r.input_hash},
                      {"seed", r.seed}});
    }
    send_json(res, {{"jobs", jobs}});
  });

  const std::string one = base + "/{id}";
  c.routes.add("GET", one, [&c, kind](const httplib::Request& req, httplib::Response& res) {
    const std::string id = req.matches[1];
    std::optional<JobRecord> record = c.store.get(id, kind);
    if (!record || record->owner != c.access.caller(req)) {
      send_problem(req, res, 404, "Not found", "no job " + id + " among " + kind);
      return;
    }
    std::optional<LiveJob> live;
    if (record->state == "queued" || record->state == "running") {
      live = c.runner.live(id);
      if (!live) record = c.store.get(id, kind);  // it finished between the two reads
    }
    if (!record->result_deflated.empty()) {
      std::string deflated = std::move(record->result_deflated);
      send_status_streaming_result(res, status_json(*record, live), std::move(deflated), record->result_bytes);
      return;
    }
    send_json(res, status_json(*record, live));
  });

  c.routes.add("DELETE", one, [&c, kind](const httplib::Request& req, httplib::Response& res) {
    const std::string id = req.matches[1];
    const std::optional<JobRecord> record = c.store.get(id, kind);
    if (!record || record->owner != c.access.caller(req)) {
      send_problem(req, res, 404, "Not found", "no job " + id + " among " + kind);
      return;
    }
    switch (c.runner.cancel(id)) {
      case JobRunner::Cancel::cancelled:
        send_json(res, {{"id", id}, {"state", "cancelled"}});
        return;
      case JobRunner::Cancel::cancelling:
        send_json(res, {{"id", id}, {"state", "cancelling"}}, 202);
        return;
      case JobRunner::Cancel::not_active: {
        const std::string state = c.store.get(id, kind).value_or(*record).state;  // it may just have finished
        send_problem(req, res, 409, "Job already finished", "job " + id + " is " + state + " and can no longer be cancelled");
        return;
      }
    }
  });
}

// Every job kind: its route and, for workers of a shared store, how a stored request becomes work.
const std::vector<std::pair<std::string, JobParser>>& job_kinds() {
  static const std::vector<std::pair<std::string, JobParser>> kinds = {
      {"studies", parse_study},         {"evaluations", parse_evaluation}, {"maps", parse_map},
      {"optimizations", parse_optimization}, {"diagnoses", parse_diagnosis},  {"checks", parse_check}};
  return kinds;
}

}  // namespace

void register_job_routes(const RouteContext& c) {
  for (const auto& [kind, parse] : job_kinds()) register_kind(c, kind, parse);
}

JobFunction stored_job_work(const JobRecord& record) {
  for (const auto& [kind, parse] : job_kinds()) {
    if (kind != record.kind) continue;
    JobFunction work = parse(json::parse(record.request_json)).work;
    return [work = std::move(work), hash = record.input_hash](JobContext& context) -> json {
      json out = work(context);
      if (out.is_object()) out["input_hash"] = hash;
      return out;
    };
  }
  throw std::invalid_argument("no job kind " + record.kind);
}

}  // namespace hexaglide::service
