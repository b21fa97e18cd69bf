// Registration of the /api/v1 routes on the HTTP server.
#pragma once

#include <httplib.h>

#include "service.hpp"

namespace hexaglide::service {

struct RouteContext {
  const ServiceConfig& config;
  JobStore& store;
  JobRunner& runner;
};

// health, version, presets, geometry validation, batched IK and FK, the OpenAPI document.
void register_kinematics_routes(httplib::Server& server, const RouteContext& context);
// studies and evaluations: POST (202 + Location), GET one or the list, DELETE to cancel.
void register_job_routes(httplib::Server& server, const RouteContext& context);

}  // namespace hexaglide::service
