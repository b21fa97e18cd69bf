// RFC 9457 problem details (application/problem+json) for every error the service returns.
#pragma once

#include <httplib.h>
#include <string>

namespace hexaglide {
class InvalidInput;
}

namespace hexaglide::service {

// Writes {"type", "title", "status", "detail", "instance"} with the given status.
void send_problem(const httplib::Request& req, httplib::Response& res, int status, const std::string& title,
                  const std::string& detail);

// 422 (or `status`) with "errors": [{"pointer", "value", "reason"}] for a user's bad input.
void send_invalid_input(const httplib::Request& req, httplib::Response& res, const InvalidInput& error,
                        int status = 422);

}  // namespace hexaglide::service
