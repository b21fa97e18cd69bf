// Against a real server: every job kind's result size refused at POST by its io bound, and the
// work behind a request stopping when its client goes away.
// Eigen (through the io headers) before httplib.h: <resolv.h>, which httplib includes, defines a
// macro `_res` that breaks Eigen's headers.
#include "hexaglide/io/json_reader.hpp"
#include "hexaglide/io/optimizer_json.hpp"
#include "hexaglide/io/result_size.hpp"

#include <gtest/gtest.h>
#include <sys/resource.h>

#include <chrono>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <thread>

#include "api/raw_http.hpp"
#include "api/test_server.hpp"
#include "service/request_watch.hpp"

namespace hexaglide {
namespace {

using nlohmann::json;
using service::ServiceConfig;
using test::TestServer;

std::string slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

json grid(double half_mm, double step_mm) {
  return {{"grid",
           {{"x_mm", {{"min", -half_mm}, {"max", half_mm}, {"step", step_mm}}},
            {"y_mm", {{"min", -half_mm}, {"max", half_mm}, {"step", step_mm}}},
            {"z_mm", {{"min", 278.256}, {"max", 278.256}, {"step", 1}}}}}};
}

std::string bytes_text(double bytes) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.0f bytes", bytes);
  return buf;
}

// Issue 11, 5: the size known at POST, for every kind whose result grows with its request. The
// server's limit is set low (100 kB) so that small requests exceed it; the refusal names the
// field and the size io's bound computes, and no job is made.
TEST(ResultLimits, EveryJobKindIsRefusedAtPostWithTheComputedSize) {
  ServiceConfig config;
  config.max_result_bytes = 100000;
  TestServer s(config);
  const std::string csv = slurp(std::string(HEXAGLIDE_EXAMPLES_DIR) + "/recordings/recording-c.csv");
  const json budget = io::parse_json_text(slurp(std::string(HEXAGLIDE_EXAMPLES_DIR) + "/check/prototype-budget.json"));
  json many = json::array();
  for (int k = 0; k < 64; ++k) many.push_back({{"preset", "paper-prototype"}, {"name", "c" + std::to_string(k)}});
  const json two = json::array({{{"preset", "paper-prototype"}}, {{"preset", "paper-prototype"}, {"name", "b"}}});
  const json tolerances = {{"bar_length_mm", 0.2}, {"axis_position_mm", 0.1}};

  struct Case {
    std::string kind;
    json body;
    std::string pointer;
    double bound;
  };
  std::vector<Case> cases;
  {
    json b = {{"preset", "paper-prototype"}, {"tolerances", tolerances}, {"samples_per_pose", 1}, {"workspace", grid(20, 2)}};
    cases.push_back({"studies", b, "/workspace", io::study_result_size(io::study_request_from_json(b)).bytes});
  }
  {
    json b = {{"candidates", two}, {"tolerances", tolerances}, {"samples_per_pose", 1}, {"workspace", grid(20, 5)}};
    cases.push_back({"evaluations", b, "/candidates", io::evaluation_result_size(io::evaluation_request_from_json(b)).bytes});
  }
  for (const char* kind : {"deviation", "conditioning"}) {
    json b = {{"preset", "paper-prototype"}, {"kind", kind}, {"workspace", grid(30, 1)}};
    cases.push_back({"maps", b, "/workspace", io::map_result_size(io::map_request_from_json(b)).bytes});
  }
  {
    json b = {{"preset", "paper-prototype"}, {"search", {{"starts", 1}, {"max_evaluations", 10}}}};
    cases.push_back(
        {"optimizations", b, "/workspace", io::optimization_result_size(io::optimization_request_from_json(b)).bytes});
  }
  {
    json b = {{"preset", "paper-prototype"}, {"recording_csv", csv}};
    cases.push_back({"diagnoses", b, "/recording_csv", io::diagnosis_result_size(io::diagnosis_request_from_json(b)).bytes});
  }
  {
    json b = {{"budget", budget}, {"candidates", many}};
    cases.push_back({"checks", b, "/candidates", io::check_result_size(io::check_request_from_json(b)).bytes});
  }
  for (const Case& c : cases) {
    ASSERT_GT(c.bound, 100000.0) << c.kind << ": the case must exceed the test server's limit";
    auto r = s.post("/api/v1/" + c.kind, c.body);
    ASSERT_TRUE(r) << c.kind;
    EXPECT_EQ(r->status, 422) << c.kind << ": " << r->body;
    const json problem = json::parse(r->body);
    const json& e = problem["errors"][0];
    EXPECT_EQ(e["pointer"], c.pointer) << c.kind;
    EXPECT_EQ(e["value"], bytes_text(c.bound)) << c.kind << ": the size io's bound computes";
    EXPECT_NE(e["reason"].get<std::string>().find("100000 bytes"), std::string::npos) << e["reason"];
    EXPECT_EQ(s.get_json("/api/v1/" + c.kind)["jobs"].size(), 0u) << c.kind << ": no job made";
  }
}

// The same requests are accepted where the limit allows them (the bound refuses only what is large).
TEST(ResultLimits, RequestsUnderTheLimitAreAccepted) {
  TestServer s;  // 64 MB
  const json b = {{"preset", "paper-prototype"}, {"kind", "conditioning"}, {"workspace", grid(30, 1)}};
  auto r = s.post("/api/v1/maps", b);
  ASSERT_TRUE(r);
  EXPECT_EQ(r->status, 202) << r->body;
  const json done = s.wait_for_job(json::parse(r->body)["location"], 120);
  EXPECT_EQ(done["state"], "succeeded") << done.dump().substr(0, 400);
}

double cpu_s() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return u.ru_utime.tv_sec + u.ru_stime.tv_sec + 1e-6 * (u.ru_utime.tv_usec + u.ru_stime.tv_usec);
}

// 2.6 million empty objects, 8 MB: long to parse (the server's whole payload limit).
std::string huge_body() {
  std::string body = "[";
  body.reserve(8u << 20);
  while (body.size() + 4 < (8u << 20) - 16) body += body.size() > 1 ? ",{}" : "{}";
  body += "]";
  return body;
}

std::string post_head(size_t length) {
  return "POST /api/v1/ik HTTP/1.1\r\nHost: 127.0.0.1\r\nContent-Type: application/json\r\nContent-Length: " +
         std::to_string(length) + "\r\n\r\n";
}

// A connection that has sent all of `request` (-1 if it could not).
int connect_and_send(int port, const std::string& request) {
  const int fd = test::connect_to(port);
  if (fd < 0) return -1;
  for (size_t sent = 0; sent < request.size();) {
    const ssize_t n = send(fd, request.data() + sent, request.size() - sent, MSG_NOSIGNAL);
    if (n <= 0) {
      close(fd);
      return -1;
    }
    sent += static_cast<size_t>(n);
  }
  return fd;
}

bool health_answers_within(int port, double seconds) {
  const auto start = std::chrono::steady_clock::now();
  const std::string r =
      test::exchange(port, "GET /api/v1/health HTTP/1.1\r\nHost: 127.0.0.1\r\nConnection: close\r\n\r\n",
                     static_cast<int>(seconds * 1000));
  const double took = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return test::status_of(r) == 200 && took < seconds;
}

// Issue 11, 3: a complete 8 MB body whose client half-closes right after sending it. The parse
// notices within a few thousand values that the client went away, stops (503 "Request
// abandoned", the counter of abandoned requests moves) instead of parsing the rest.
TEST(ClientDisconnect, ParsingStopsWhenTheClientHalfClosesAfterItsBody) {
  TestServer s;
  const std::string body = huge_body();
  const auto before = service::abandoned_requests();
  const int fd = connect_and_send(s.port(), post_head(body.size()) + body);
  ASSERT_GE(fd, 0);
  shutdown(fd, SHUT_WR);  // gone, as far as the server can tell; its answer can still be read
  const std::string response = test::read_all(fd, 30000);
  close(fd);
  EXPECT_EQ(test::status_of(response), 503) << response.substr(0, 300);
  EXPECT_NE(response.find("Request abandoned"), std::string::npos) << response.substr(0, 300);
  EXPECT_EQ(service::abandoned_requests().client_gone, before.client_gone + 1);
  EXPECT_EQ(service::abandoned_requests().deadline_passed, before.deadline_passed);
  EXPECT_TRUE(health_answers_within(s.port(), 1.0));
}

// The same body with the connection closed outright: nobody reads an answer, the counter shows
// that the parse stopped, and the handler thread is free again (health answers).
TEST(ClientDisconnect, ParsingStopsWhenTheClientClosesAfterItsBody) {
  TestServer s;
  const std::string body = huge_body();
  const auto before = service::abandoned_requests();
  const int fd = connect_and_send(s.port(), post_head(body.size()) + body);
  ASSERT_GE(fd, 0);
  close(fd);
  const auto start = std::chrono::steady_clock::now();
  while (service::abandoned_requests().client_gone == before.client_gone &&
         std::chrono::steady_clock::now() - start < std::chrono::seconds(30)) {
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  EXPECT_EQ(service::abandoned_requests().client_gone, before.client_gone + 1);
  EXPECT_TRUE(health_answers_within(s.port(), 1.0));
}

// A huge body sent slowly and then abandoned mid-body: the reader holds the connection while
// bytes arrive (no handler thread), drops it once the socket closes, and the process goes quiet.
TEST(ClientDisconnect, SlowHugeBodyIsReleasedWhenTheSocketCloses) {
  TestServer s;
  const int fd = test::connect_to(s.port());
  ASSERT_GE(fd, 0);
  const std::string head = post_head(8000000);
  ASSERT_EQ(send(fd, head.data(), head.size(), MSG_NOSIGNAL), static_cast<ssize_t>(head.size()));
  const std::string chunk(4096, ' ');
  for (int k = 0; k < 40; ++k) {  // 160 kB over ~0.4 s of the 8 MB announced
    ASSERT_EQ(send(fd, chunk.data(), chunk.size(), MSG_NOSIGNAL), static_cast<ssize_t>(chunk.size()));
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  EXPECT_EQ(s.connections_held(), 1u);
  EXPECT_TRUE(health_answers_within(s.port(), 1.0)) << "a slow body holds no handler thread";
  close(fd);
  const auto start = std::chrono::steady_clock::now();
  while (s.connections_held() != 0 && std::chrono::steady_clock::now() - start < std::chrono::seconds(5)) {
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  EXPECT_EQ(s.connections_held(), 0u) << "the connection and its buffer are released";
  // Quiet afterwards: under 0.3 s of CPU in the next second (nothing keeps parsing or spinning).
  const double cpu_before = cpu_s();
  std::this_thread::sleep_for(std::chrono::seconds(1));
  EXPECT_LT(cpu_s() - cpu_before, 0.3);
  EXPECT_TRUE(health_answers_within(s.port(), 1.0));
}

}  // namespace
}  // namespace hexaglide
