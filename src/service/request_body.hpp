// Reading a request's JSON body, or answering with the problem that says why it cannot be read.
#pragma once

#include <functional>
#include <httplib.h>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>

namespace hexaglide::service {

// 415 unless Content-Type is application/json; 400 for malformed JSON, invalid UTF-8 or nesting
// deeper than max_depth. Parsing stops (io::RequestAbandoned) when the request is no longer
// wanted (request_watch.hpp). Returns the document, or nullopt after writing the problem to res.
std::optional<nlohmann::json> json_body(const httplib::Request& req, httplib::Response& res, int max_depth);

void send_json(httplib::Response& res, const nlohmann::json& body, int status = 200);

// The handler of a route answered at once: the JSON body (json_body), then answer(body) sent as
// 200, or the problem of the InvalidInput it throws (send_invalid_input).
using JsonAnswer = std::function<nlohmann::json(const nlohmann::json& body)>;
httplib::Server::Handler json_route(int max_depth, JsonAnswer answer);

// SHA-256 of text, lowercase hex.
std::string sha256_hex(const std::string& text);

}  // namespace hexaglide::service
