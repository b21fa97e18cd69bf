// Recording assembly answered at once (its size is capped by the service's payload limit).
#include "hexaglide/invalid_input.hpp"
#include "hexaglide/io/trace_assembly_json.hpp"
#include "problem.hpp"
#include "request_body.hpp"
#include "routes.hpp"

namespace hexaglide::service {

void register_recording_routes(const RouteContext& c) {
  c.routes.add("POST", "/api/v1/recordings/assemble", json_route(c.config.max_json_depth, [](const nlohmann::json& body) {
                 return io::assemble_recording_from_json(body);
               }));
}

}  // namespace hexaglide::service
