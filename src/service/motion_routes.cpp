// Moves and spiral searches answered at once (their size is capped by the request parsers).
#include "hexaglide/invalid_input.hpp"
#include "hexaglide/io/motion_json.hpp"
#include "hexaglide/motion/path_deviation.hpp"
#include "hexaglide/motion/spiral_search.hpp"
#include "problem.hpp"
#include "request_body.hpp"
#include "routes.hpp"

namespace hexaglide::service {

void register_motion_routes(const RouteContext& c) {
  c.routes.add("POST", "/api/v1/motions", json_route(c.config.max_json_depth, [](const nlohmann::json& body) {
                 const io::MotionRequest r = io::motion_request_from_json(body);
                 return io::motion_result_to_json(r, evaluate_move(r.geometry, r.start, r.goal, r.space, r.options));
               }));
  c.routes.add("POST", "/api/v1/motions/spirals", json_route(c.config.max_json_depth, [](const nlohmann::json& body) {
                 const io::SpiralRequest r = io::spiral_request_from_json(body);
                 return io::spiral_result_to_json(r, spiral_search(r.geometry, r.center, r.options));
               }));
}

}  // namespace hexaglide::service
