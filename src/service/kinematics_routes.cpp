#include <fstream>
#include <sstream>

#include "hexaglide/invalid_input.hpp"
#include "hexaglide/io/geometry_json.hpp"
#include "hexaglide/io/json_reader.hpp"
#include "hexaglide/io/kinematics_json.hpp"
#include "hexaglide/io/study_json.hpp"
#include "job_runner.hpp"
#include "problem.hpp"
#include "request_body.hpp"
#include "request_watch.hpp"
#include "routes.hpp"

namespace hexaglide::service {
namespace {

using nlohmann::json;

// One result per item, answer(item); stops (RequestAbandoned) once the request is no longer wanted.
template <class Items, class Answer>
json batch_results(const Items& items, Answer answer) {
  json results = json::array();
  for (const auto& item : items) {
    if (results.size() % 256 == 255 && !request_still_wanted()) throw io::RequestAbandoned();
    results.push_back(answer(item));
  }
  return {{"results", std::move(results)}};
}

}  // namespace

void register_kinematics_routes(const RouteContext& c) {
  RouteTable& routes = c.routes;
  routes.add("GET", "/api/v1/health", [&c](const httplib::Request&, httplib::Response& res) {
    send_json(res, {{"status", "ok"}, {"queued_jobs", c.runner.queued()}, {"max_queued_jobs", c.runner.max_queued()}});
  });

  routes.add("GET", "/api/v1/version", [](const httplib::Request&, httplib::Response& res) {
    send_json(res, {{"library_version", HEXAGLIDE_VERSION}, {"api_version", "v1"}});
  });

  routes.add("GET", "/api/v1/presets", [](const httplib::Request&, httplib::Response& res) {
    send_json(res, io::presets_to_json());
  });

  routes.add("GET", "/api/v1/presets/{name}", [](const httplib::Request& req, httplib::Response& res) {
    try {
      send_json(res, io::geometry_to_json(preset_geometry(req.matches[1])));
    } catch (const InvalidInput& e) {
      send_problem(req, res, 404, "Not found", e.reason());
    }
  });

  const int depth = c.config.max_json_depth;
  routes.add("POST", "/api/v1/geometries/validate", json_route(depth, [](const json& body) {
               return io::geometry_validation_to_json(io::geometry_from_json(body));
             }));

  routes.add("POST", "/api/v1/ik", json_route(depth, [](const json& body) {
               const io::IkRequest r = io::ik_request_from_json(body);
               return batch_results(r.poses, [&r](const Pose& X) {
                 const IkResult ik = inverse_kinematics(r.geometry, X, r.check_stroke);
                 json out = io::ik_result_to_json(ik);
                 if (r.include_conditioning && ik.ok()) {
                   out["conditioning"] = io::conditioning_to_json(conditioning(r.geometry, X, ik.q_mm));
                 }
                 return out;
               });
             }));

  routes.add("POST", "/api/v1/fk", json_route(depth, [](const json& body) {
               const io::FkRequest r = io::fk_request_from_json(body);
               return batch_results(r.q_mm, [&r](const JointVector& q) {
                 const FkResult fk = forward_kinematics(r.geometry, q, r.initial_pose, r.options);
                 json out = io::fk_result_to_json(fk);
                 if (r.include_conditioning && fk.pose) {
                   out["conditioning"] = io::conditioning_to_json(conditioning(r.geometry, *fk.pose, q));
                 }
                 return out;
               });
             }));

  routes.add("GET", "/api/v1/reference/paper-tables", [](const httplib::Request&, httplib::Response& res) {
    send_json(res, io::paper_tables_to_json());
  });

  if (!c.config.openapi_path.empty()) {
    routes.add("GET", "/api/v1/openapi.yaml", [&c](const httplib::Request& req, httplib::Response& res) {
      std::ifstream in(c.config.openapi_path);
      if (!in) {
        send_problem(req, res, 404, "Not found", "the OpenAPI document is not installed with this server");
        return;
      }
      std::ostringstream text;
      text << in.rdbuf();
      res.set_content(text.str(), "application/yaml");
    });
  }
}

}  // namespace hexaglide::service
