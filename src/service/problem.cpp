#include "problem.hpp"

#include <cctype>
#include <nlohmann/json.hpp>

#include "hexaglide/invalid_input.hpp"

namespace hexaglide::service {
namespace {

std::string slug(const std::string& title) {
  std::string s;
  for (char c : title) s += std::isalnum(static_cast<unsigned char>(c)) ? static_cast<char>(std::tolower(c)) : '-';
  return s;
}

void send(httplib::Response& res, int status, const nlohmann::json& body) {
  res.status = status;
  res.set_content(body.dump(), "application/problem+json");
}

}  // namespace

void send_problem(const httplib::Request& req, httplib::Response& res, int status, const std::string& title,
                  const std::string& detail) {
  send(res, status,
       {{"type", "/problems/" + slug(title)}, {"title", title}, {"status", status}, {"detail", detail},
        {"instance", req.path}});
}

void send_invalid_input(const httplib::Request& req, httplib::Response& res, const InvalidInput& error, int status) {
  const std::string where = error.pointer().empty() ? "the document" : error.pointer();
  send(res, status,
       {{"type", "/problems/invalid-input"},
        {"title", "Invalid input"},
        {"status", status},
        {"detail", where + ": " + error.reason() + " (got " + error.value() + ")"},
        {"instance", req.path},
        {"errors", nlohmann::json::array({{{"pointer", error.pointer()},
                                           {"value", error.value()},
                                           {"reason", error.reason()}}})}});
}

}  // namespace hexaglide::service
