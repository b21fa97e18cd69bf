// Eigen (through json_reader.hpp) before httplib.h: <resolv.h>, which httplib includes,
// defines a macro `_res` that breaks Eigen's headers.
#include "hexaglide/invalid_input.hpp"
#include "hexaglide/io/json_reader.hpp"

#include <cctype>
#include <openssl/evp.h>

#include "problem.hpp"
#include "request_body.hpp"
#include "request_watch.hpp"

namespace hexaglide::service {

std::optional<nlohmann::json> json_body(const httplib::Request& req, httplib::Response& res, int max_depth) {
  const std::string type = req.get_header_value("Content-Type");
  std::string media = type.substr(0, type.find(';'));
  while (!media.empty() && media.back() == ' ') media.pop_back();
  for (char& ch : media) ch = static_cast<char>(std::tolower(static_cast<unsigned char>(ch)));
  if (media != "application/json") {
    send_problem(req, res, 415, "Unsupported media type",
                 "send the request body as application/json (got '" + type + "')");
    return std::nullopt;
  }
  try {
    return io::parse_json_text(req.body, max_depth, request_still_wanted);
  } catch (const InvalidInput& e) {
    send_invalid_input(req, res, e, 400);
    return std::nullopt;
  }
}

httplib::Server::Handler json_route(int max_depth, JsonAnswer answer) {
  return [max_depth, answer = std::move(answer)](const httplib::Request& req, httplib::Response& res) {
    const std::optional<nlohmann::json> body = json_body(req, res, max_depth);
    if (!body) return;
    try {
      send_json(res, answer(*body));
    } catch (const InvalidInput& e) {
      send_invalid_input(req, res, e);
    }
  };
}

void send_json(httplib::Response& res, const nlohmann::json& body, int status) {
  res.status = status;
  res.set_content(body.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace), "application/json");
}

std::string sha256_hex(const std::string& text) {
  unsigned char digest[EVP_MAX_MD_SIZE];
  unsigned int length = 0;
  EVP_Digest(text.data(), text.size(), digest, &length, EVP_sha256(), nullptr);
  static const char* hex = "0123456789abcdef";
  std::string out;
  for (unsigned int i = 0; i < length; ++i) {
    out += hex[digest[i] >> 4];
    out += hex[digest[i] & 15];
  }
  return out;
}

}  // namespace hexaglide::service
