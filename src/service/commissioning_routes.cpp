// Commissioning routes answered at once: calibration plans, instrument registration, compensation.
#include <nlohmann/json.hpp>

#include "hexaglide/invalid_input.hpp"
#include "hexaglide/io/commissioning_json.hpp"
#include "hexaglide/io/geometry_json.hpp"
#include "hexaglide/io/recording_csv.hpp"
#include "problem.hpp"
#include "request_body.hpp"
#include "routes.hpp"

namespace hexaglide::service {

void register_commissioning_routes(const RouteContext& c) {
  c.routes.add("POST", "/api/v1/plans", json_route(c.config.max_json_depth, [](const nlohmann::json& body) {
    const Geometry nominal = io::geometry_or_preset(body);
    const PlanOptions o = io::plan_options_from_json(body);
    // Answered synchronously: the work is capped (about a second at the caps).
    if (o.candidates > 2000) throw InvalidInput("/candidates", std::to_string(o.candidates), "at most 2000 over the API");
    if (o.max_stops > 1000) throw InvalidInput("/max_stops", std::to_string(o.max_stops), "at most 1000 over the API");
    const CalibrationPlan plan = plan_calibration(nominal, o);
    nlohmann::json out = io::plan_to_json(plan);
    out["program_csv"] = io::plan_program_csv(plan);
    out["library_version"] = HEXAGLIDE_VERSION;
    return out;
  }));
  c.routes.add("POST", "/api/v1/registrations", json_route(c.config.max_json_depth, [](const nlohmann::json& body) {
    const io::RegistrationRequest r = io::registration_request_from_json(body);
    const RegistrationResult result = register_instrument(r.nominal, r.recording, r.options);
    nlohmann::json out = io::registration_to_json(result);
    out["recording_csv"] = io::recording_to_csv(result.recording, "base-frame recording (hexaglide registration)");
    out["library_version"] = HEXAGLIDE_VERSION;
    return out;
  }));
  c.routes.add("POST", "/api/v1/compensations", json_route(c.config.max_json_depth, [](const nlohmann::json& body) {
    return io::compensation_response_to_json(io::compensation_request_from_json(body));
  }));
}

}  // namespace hexaglide::service
