#include "access_control.hpp"

#include <cctype>
#include <cerrno>
#include <cstring>
#include <httplib.h>
#include <cstdlib>
#include <fstream>
#include <openssl/crypto.h>
#include <stdexcept>

#include "request_body.hpp"

namespace hexaglide::service {
namespace {

std::string lower(std::string s) {
  for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

// "example.org:8080" → "example.org", "[::1]:80" → "::1".
std::string host_name(const std::string& header) {
  if (!header.empty() && header[0] == '[') {
    const size_t close = header.find(']');
    return lower(header.substr(1, close == std::string::npos ? std::string::npos : close - 1));
  }
  return lower(header.substr(0, header.find(':')));
}

std::string bearer_token(const httplib::Request& req) {
  const std::string value = req.get_header_value("Authorization");
  if (value.size() < 7 || lower(value.substr(0, 7)) != "bearer ") return "";
  size_t b = 7;
  while (b < value.size() && value[b] == ' ') ++b;
  return value.substr(b);
}

}  // namespace

bool is_loopback_host(const std::string& host) {
  return host == "localhost" || host == "::1" || host == "[::1]" || host.rfind("127.", 0) == 0;
}

AccessControl::AccessControl(std::vector<std::string> tokens, std::vector<std::string> allowed_hosts,
                             const std::string& bind_host) {
  for (const std::string& t : tokens) token_hashes_.push_back(sha256_hex(t));
  if (!is_loopback_host(bind_host) && token_hashes_.empty()) {
    throw std::runtime_error("serving on " + bind_host +
                             " (not a loopback address) needs an API token: set HEXAGLIDE_API_TOKEN, "
                             "HEXAGLIDE_API_TOKEN_FILE or --token-file");
  }
  for (std::string& h : allowed_hosts) {
    h = lower(h);
    if (h == "*") any_host_ = true;
    else allowed_hosts_.push_back(h.size() > 2 && h.front() == '[' && h.back() == ']' ? h.substr(1, h.size() - 2) : h);
  }
  if (allowed_hosts.empty()) {
    if (is_loopback_host(bind_host)) allowed_hosts_ = {"localhost", "127.0.0.1", "::1"};
    else any_host_ = true;
  }
}

std::optional<AccessRefusal> AccessControl::check(const httplib::Request& req) const {
  if (!any_host_) {
    const std::string host = host_name(req.get_header_value("Host"));
    bool allowed = false;
    for (const std::string& h : allowed_hosts_) allowed = allowed || h == host;
    if (!allowed) {
      return AccessRefusal{400, "Host not allowed",
                           "this server answers to the Host names it was configured with (--allowed-hosts); "
                           "the request's Host header names another"};
    }
  }
  if (token_hashes_.empty() || req.path.rfind("/api/", 0) != 0 || req.path == "/api/v1/health") {
    return std::nullopt;
  }
  const std::string token = bearer_token(req);
  if (!token.empty()) {
    const std::string hash = sha256_hex(token);
    for (const std::string& h : token_hashes_) {
      if (CRYPTO_memcmp(h.data(), hash.data(), h.size()) == 0) return std::nullopt;
    }
  }
  return AccessRefusal{401, "Unauthorized",
                       token.empty() ? "send the API token as 'Authorization: Bearer <token>'"
                                     : "the bearer token is not one of this server's API tokens"};
}

std::string AccessControl::caller(const httplib::Request& req) const {
  if (token_hashes_.empty()) return "local";
  return "token:" + sha256_hex(bearer_token(req)).substr(0, 16);
}

std::vector<std::string> load_api_tokens(const std::string& path) {
  std::string file = path;
  if (file.empty()) {
    if (const char* f = std::getenv("HEXAGLIDE_API_TOKEN_FILE"); f && *f) file = f;
  }
  std::vector<std::string> tokens;
  if (!file.empty()) {
    errno = 0;
    std::ifstream in(file);
    if (!in) {
      // The reason (no such file, permission denied) is what an operator needs to fix a mount.
      const int reason = errno;
      throw std::runtime_error("cannot read the API token file " + file +
                               (reason != 0 ? std::string(": ") + std::strerror(reason) : std::string()));
    }
    std::string line;
    while (std::getline(in, line)) {
      while (!line.empty() && std::isspace(static_cast<unsigned char>(line.back()))) line.pop_back();
      size_t b = 0;
      while (b < line.size() && std::isspace(static_cast<unsigned char>(line[b]))) ++b;
      line = line.substr(b);
      if (line.empty() || line[0] == '#') continue;
      tokens.push_back(line);
    }
  } else if (const char* t = std::getenv("HEXAGLIDE_API_TOKEN"); t && *t) {
    tokens.emplace_back(t);
  }
  for (const std::string& t : tokens) {
    if (t.size() < 16) throw std::runtime_error("an API token must have at least 16 characters");
    for (unsigned char c : t) {
      if (c <= 0x20 || c >= 0x7f) throw std::runtime_error("an API token must be printable ASCII without spaces");
    }
  }
  return tokens;
}

}  // namespace hexaglide::service
