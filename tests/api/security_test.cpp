// Issue 11 regressions, each against a real server on a free port: hostile paths, headers and
// bodies, trickled requests, result sizes, recordings, error texts and access control.
#include <arpa/inet.h>
#include <gtest/gtest.h>
#include <netinet/in.h>
#include <poll.h>
#include <sys/resource.h>
#include <sys/socket.h>
#include <unistd.h>

#include <fstream>
#include <set>
#include <sstream>

#include "api/raw_http.hpp"
#include "api/test_server.hpp"
#include "service/access_control.hpp"

using hexaglide::service::ServiceConfig;
using hexaglide::test::TestServer;
using hexaglide::test::connect_to;
using hexaglide::test::exchange;
using hexaglide::test::read_all;
using hexaglide::test::status_of;
using nlohmann::json;

namespace {

std::string body_of(const std::string& response) {
  const size_t at = response.find("\r\n\r\n");
  return at == std::string::npos ? "" : response.substr(at + 4);
}

std::string get(const std::string& target) {
  return "GET " + target + " HTTP/1.1\r\nHost: 127.0.0.1\r\nConnection: close\r\n\r\n";
}

std::string post(const std::string& target, const std::string& body, const std::string& type = "application/json",
                 const std::string& extra = "") {
  return "POST " + target + " HTTP/1.1\r\nHost: 127.0.0.1\r\nContent-Type: " + type +
         "\r\nContent-Length: " + std::to_string(body.size()) + "\r\n" + extra + "Connection: close\r\n\r\n" + body;
}

bool healthy(const TestServer& s) {
  auto r = s.client().Get("/api/v1/health");
  return r && r->status == 200;
}

double seconds_since(std::chrono::steady_clock::time_point t) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t).count();
}

const std::string kIk = R"({"preset":"paper-prototype","poses":[{"position_mm":[0,0,278.256]}]})";

}  // namespace

// 1. Invalid UTF-8 in the path used to abort the process from the 404's JSON body.
TEST(Security, InvalidUtf8InThePathIsA400AndTheServerLives) {
  TestServer s;
  for (const char* target : {"/%ff", "/%80", "/%c3%28", "/api/v1/studies/%ff", "/api/v1/presets/%ff", "/x?q=%fe"}) {
    const std::string r = exchange(s.port(), get(target));
    EXPECT_EQ(status_of(r), 400) << target << "\n" << r;
    EXPECT_NE(body_of(r).find("UTF-8"), std::string::npos) << r;
    EXPECT_NE(r.find("application/problem+json"), std::string::npos);
    EXPECT_NO_THROW(json::parse(body_of(r))) << r;
  }
  EXPECT_TRUE(healthy(s));
}

// 2. Invalid UTF-8 in a JSON string or in a header is a 400 that says where.
TEST(Security, InvalidUtf8InABodyOrAHeaderIsA400NamingWhere) {
  TestServer s;
  const std::string bad_string = R"({"preset":"paper-)" + std::string("\xff\xfe") + R"(","poses":[]})";
  const std::string r = exchange(s.port(), post("/api/v1/ik", bad_string));
  EXPECT_EQ(status_of(r), 400) << r;
  const json problem = json::parse(body_of(r));
  EXPECT_NE(problem["errors"][0]["reason"].get<std::string>().find("UTF-8"), std::string::npos) << problem;
  EXPECT_NE(problem["errors"][0]["reason"].get<std::string>().find("line 1, column 18"), std::string::npos) << problem;
  EXPECT_EQ(problem["errors"][0]["value"], "byte 17");

  const std::string header = exchange(s.port(), post("/api/v1/ik", kIk, "application/json\xc3\x28"));
  EXPECT_EQ(status_of(header), 400) << header;
  EXPECT_NE(body_of(header).find("header Content-Type is not valid UTF-8"), std::string::npos) << header;
  EXPECT_TRUE(healthy(s));
}

// 8. Error bodies are in our words, never the JSON library's exception text.
TEST(Security, MalformedJsonErrorsCarryNoLibraryText) {
  TestServer s;
  for (const std::string& body : {std::string("{\"preset\": "), std::string("{\"a\":1,}"), std::string("[1] x"),
                                  std::string("{\"a\":\"\x01\"}"), std::string("")}) {
    auto r = s.client().Post("/api/v1/ik", body, "application/json");
    ASSERT_TRUE(r);
    EXPECT_EQ(r->status, 400) << body;
    EXPECT_EQ(r->body.find("json.exception"), std::string::npos) << r->body;
    EXPECT_EQ(r->body.find("parse_error"), std::string::npos) << r->body;
    EXPECT_NE(r->body.find("line 1, column"), std::string::npos) << r->body;
  }
}

// 3. Parsing is linear: 400,000 empty objects (1.2 MB) took 38 s of CPU with the parse callback.
TEST(Security, ManySmallValuesParseInLinearTime) {
  TestServer s;
  std::string body = "[";
  for (int i = 0; i < 400000; ++i) body += i ? ",{}" : "{}";
  body += "]";
  const auto start = std::chrono::steady_clock::now();
  auto r = s.client().Post("/api/v1/ik", body, "application/json");
  const double took_s = seconds_since(start);
  ASSERT_TRUE(r);
  EXPECT_EQ(r->status, 422) << r->body;  // parsed, then refused as not an object
  EXPECT_LT(took_s, 5.0);
  std::printf("400,000 empty objects (%zu bytes): answered in %.3f s\n", body.size(), took_s);
}

// 3. The work behind a request stops when its client goes away (here: mid-parse of a large body).
TEST(Security, WorkStopsWhenTheWorkTimeLimitPasses) {
  ServiceConfig config;
  config.work_time_limit_s = 0.001;
  TestServer s(config);
  std::string body = "[";
  for (int i = 0; i < 400000; ++i) body += i ? ",{}" : "{}";
  body += "]";
  auto r = s.client().Post("/api/v1/ik", body, "application/json");
  ASSERT_TRUE(r);
  EXPECT_EQ(r->status, 503) << r->body;
  EXPECT_NE(r->body.find("Request abandoned"), std::string::npos);
}

// 4. Trickled requests hold a buffer, not a thread; their address can keep only a few open.
TEST(Security, HealthAnswersWithinOneSecondWhileManyRequestsTrickle) {
  rlimit files{};
  getrlimit(RLIMIT_NOFILE, &files);
  if (files.rlim_cur < 2048 && files.rlim_max >= 2048) {
    files.rlim_cur = 2048;
    setrlimit(RLIMIT_NOFILE, &files);
  }
  ServiceConfig config;
  config.http_threads = 4;
  TestServer s(config);
  constexpr int kTricklers = 300;
  std::vector<int> fds;
  for (int i = 0; i < kTricklers; ++i) {
    const int fd = connect_to(s.port());
    if (fd < 0) break;
    send(fd, "G", 1, MSG_NOSIGNAL);
    fds.push_back(fd);
  }
  ASSERT_EQ(fds.size(), static_cast<size_t>(kTricklers));
  std::this_thread::sleep_for(std::chrono::milliseconds(300));
  for (int round = 0; round < 3; ++round) {
    for (int fd : fds) send(fd, "E", 1, MSG_NOSIGNAL | MSG_DONTWAIT);  // one more byte each
    const auto start = std::chrono::steady_clock::now();
    httplib::Client c = s.client();
    c.set_connection_timeout(1, 0);
    c.set_read_timeout(1, 0);
    auto r = c.Get("/api/v1/health");
    const double took_s = seconds_since(start);
    ASSERT_TRUE(r) << "round " << round;
    EXPECT_EQ(r->status, 200);
    EXPECT_LT(took_s, 1.0) << "round " << round;
  }
  // The server holds at most its per-address share of them; the rest, once more than a second
  // old, were told 429 and closed (after a lingering second in which their bytes are dropped).
  std::this_thread::sleep_for(std::chrono::milliseconds(2500));
  EXPECT_LE(s.connections_held(), config.max_unfinished_per_client + 2);
  int told = 0;
  for (int fd : fds) {
    const std::string r = read_all(fd, 0);
    if (status_of(r) == 429) ++told;
    close(fd);
  }
  EXPECT_GE(told, kTricklers - static_cast<int>(config.max_unfinished_per_client) - 2);
}

// 4. The deadline is for the whole request: a byte every 200 ms does not extend it.
TEST(Security, WholeRequestDeadlineIsNotExtendedByTrickledBytes) {
  ServiceConfig config;
  config.read_timeout_s = 1;
  TestServer s(config);
  const int fd = connect_to(s.port());
  ASSERT_GE(fd, 0);
  const std::string request = "GET /api/v1/health HTTP/1.1\r\nHost: 127.0.0.1\r\nX-Slow: aaaaaaaaaaaaaaaaaaaaaaaaaaaaaa";
  const auto start = std::chrono::steady_clock::now();
  std::string response;
  for (size_t i = 0; i < request.size(); ++i) {
    if (send(fd, &request[i], 1, MSG_NOSIGNAL) <= 0) break;
    response += read_all(fd, 200);
    if (!response.empty()) break;
  }
  const double took_s = seconds_since(start);
  close(fd);
  EXPECT_EQ(status_of(response), 408) << response;
  EXPECT_LT(took_s, 2.5);
}

// 4, 6. Header count and size limits: 431 before the headers are even complete.
TEST(Security, TooManyOrTooLargeHeadersAre431) {
  TestServer s;
  std::string many = "GET /api/v1/health HTTP/1.1\r\nHost: 127.0.0.1\r\n";
  for (int i = 0; i < 200; ++i) many += "X-H" + std::to_string(i) + ": v\r\n";
  many += "\r\n";
  const std::string r = exchange(s.port(), many);
  EXPECT_EQ(status_of(r), 431) << r;
  const std::string huge = "GET /api/v1/health HTTP/1.1\r\nHost: 127.0.0.1\r\nX-Big: " + std::string(20000, 'a') +
                           "\r\n\r\n";
  EXPECT_EQ(status_of(exchange(s.port(), huge)), 431);
  // 200,000 headers streamed at the server are cut off after the first ~100, without buffering them.
  const int fd = connect_to(s.port());
  std::string flood = "GET / HTTP/1.1\r\nHost: 127.0.0.1\r\n";
  for (int i = 0; i < 20000; ++i) flood += "A: b\r\n";
  send(fd, flood.data(), flood.size(), MSG_NOSIGNAL);
  EXPECT_EQ(status_of(read_all(fd)), 431);
  close(fd);
  EXPECT_TRUE(healthy(s));
}

// 6. Two Content-Length headers were accepted (the first won): a request-smuggling risk.
TEST(Security, DuplicateContentLengthIsRefused) {
  TestServer s;
  const std::string r = exchange(s.port(), "POST /api/v1/ik HTTP/1.1\r\nHost: 127.0.0.1\r\nContent-Type: application/json\r\n"
                                           "Content-Length: " + std::to_string(kIk.size()) + "\r\nContent-Length: 5\r\n"
                                           "Connection: close\r\n\r\n" + kIk);
  EXPECT_EQ(status_of(r), 400) << r;
  EXPECT_NE(body_of(r).find("Content-Length given 2 times"), std::string::npos) << r;
}

// Pipelined requests on one connection are each answered, in order.
TEST(Security, PipelinedRequestsAreAnsweredInOrder) {
  TestServer s;
  const std::string two = "GET /api/v1/version HTTP/1.1\r\nHost: 127.0.0.1\r\n\r\n" + get("/api/v1/health");
  const std::string r = exchange(s.port(), two);
  const size_t first = r.find("library_version"), second = r.find("\"status\":\"ok\"");
  EXPECT_NE(first, std::string::npos) << r;
  EXPECT_NE(second, std::string::npos) << r;
  EXPECT_LT(first, second);
}

// 5. A 395-byte request for a 250,000-pose grid made a 247 MB result: refused at POST with its size.
TEST(Security, OversizedResultIsRefusedAtPostWithItsSize) {
  TestServer s;
  const json request = {{"preset", "paper-prototype"},
                        {"tolerances", {{"bar_length_mm", 0.2}, {"axis_position_mm", 0.1}}},
                        {"samples_per_pose", 1},
                        {"workspace",
                         {{"grid",
                           {{"x_mm", {{"min", -25}, {"max", 24.9}, {"step", 0.1}}},
                            {"y_mm", {{"min", -25}, {"max", 24.9}, {"step", 0.1}}},
                            {"z_mm", {{"min", 278.256}, {"max", 278.256}, {"step", 1}}}}}}}};
  auto r = s.post("/api/v1/studies", request);
  ASSERT_TRUE(r);
  EXPECT_EQ(r->status, 422) << r->body;
  const json problem = json::parse(r->body);
  EXPECT_EQ(problem["errors"][0]["pointer"], "/workspace");
  EXPECT_NE(problem["errors"][0]["reason"].get<std::string>().find("bytes"), std::string::npos);
  EXPECT_EQ(s.get_json("/api/v1/studies")["jobs"].size(), 0u);
}

// 5. Results are stored compressed and streamed back; the stored result is what GET returns.
TEST(Security, ResultIsStreamedFromItsCompressedForm) {
  TestServer s;
  const json request = {{"preset", "paper-prototype"},
                        {"tolerances", {{"bar_length_mm", 0.2}, {"axis_position_mm", 0.1}}},
                        {"samples_per_pose", 2},
                        {"workspace",
                         {{"grid",
                           {{"x_mm", {{"min", -5}, {"max", 5}, {"step", 1}}},
                            {"y_mm", {{"min", -5}, {"max", 5}, {"step", 1}}},
                            {"z_mm", {{"min", 278.256}, {"max", 278.256}, {"step", 1}}}}}}}};
  auto r = s.post("/api/v1/studies", request);
  ASSERT_TRUE(r);
  ASSERT_EQ(r->status, 202) << r->body;
  const std::string location = r->get_header_value("Location");
  const json status = s.wait_for_job(location);
  ASSERT_EQ(status["state"], "succeeded") << status;
  EXPECT_EQ(status["result"]["poses"].size(), 121u);
  EXPECT_EQ(status["result"]["input_hash"], status["input_hash"]);
  EXPECT_EQ(status["request"]["samples_per_pose"], 2);
  auto raw = s.client().Get(location.c_str());
  ASSERT_TRUE(raw);
  EXPECT_EQ(raw->get_header_value("Content-Length"), std::to_string(raw->body.size()));
}

// 7. A recording with more stops than a diagnosis takes is refused at POST, not inside the job.
TEST(Security, TooLongRecordingIsRefusedAtPost) {
  TestServer s;
  std::ifstream in(std::string(HEXAGLIDE_EXAMPLES_DIR) + "/recordings/recording-a.csv");
  ASSERT_TRUE(in) << "examples/recordings/recording-a.csv";
  std::string header, line;
  std::vector<std::string> rows;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#' || line.rfind("t_s", 0) == 0) header += line + "\n";
    else rows.push_back(line.substr(line.find(',')));  // without its time
  }
  ASSERT_FALSE(rows.empty());
  std::string csv = header;
  for (int k = 0; k < 20001; ++k) csv += std::to_string(k + 1) + rows[k % rows.size()] + "\n";
  auto r = s.post("/api/v1/diagnoses", {{"preset", "paper-prototype"}, {"recording_csv", csv}});
  ASSERT_TRUE(r);
  EXPECT_EQ(r->status, 422) << r->body.substr(0, 400);
  EXPECT_NE(r->body.find("20001"), std::string::npos) << r->body.substr(0, 400);
  EXPECT_NE(r->body.find("/recording_csv"), std::string::npos);
}

// 9. Tokens: required on /api/ (health aside) when configured; each caller sees only its jobs.
TEST(Security, BearerTokensGuardTheApiAndSeparateCallers) {
  ServiceConfig config;
  config.api_tokens = {"alice-token-0123456789", "bob-token-0123456789ab"};
  TestServer s(config);
  EXPECT_TRUE(healthy(s));  // probes need no token
  auto anonymous = s.client().Get("/api/v1/studies");
  ASSERT_TRUE(anonymous);
  EXPECT_EQ(anonymous->status, 401);
  EXPECT_EQ(anonymous->get_header_value("WWW-Authenticate"), "Bearer");
  httplib::Client wrong = s.client();
  wrong.set_bearer_token_auth("not-a-token-of-this-server");
  EXPECT_EQ(wrong.Get("/api/v1/version")->status, 401);

  httplib::Client alice = s.client(), bob = s.client();
  alice.set_bearer_token_auth("alice-token-0123456789");
  bob.set_bearer_token_auth("bob-token-0123456789ab");
  const json request = {{"preset", "paper-prototype"},
                        {"tolerances", {{"bar_length_mm", 0.2}, {"axis_position_mm", 0.1}}},
                        {"samples_per_pose", 2},
                        {"workspace", {{"poses", json::array({{{"position_mm", {0, 0, 278.256}}}})}}}};
  auto posted = alice.Post("/api/v1/studies", request.dump(), "application/json");
  ASSERT_TRUE(posted);
  ASSERT_EQ(posted->status, 202) << posted->body;
  const std::string id = json::parse(posted->body)["id"];
  EXPECT_EQ(id.size(), 32u);
  const std::string location = posted->get_header_value("Location");
  EXPECT_EQ(json::parse(alice.Get("/api/v1/studies")->body)["jobs"].size(), 1u);
  EXPECT_EQ(json::parse(bob.Get("/api/v1/studies")->body)["jobs"].size(), 0u);
  EXPECT_EQ(bob.Get(location.c_str())->status, 404);
  EXPECT_EQ(bob.Delete(location.c_str())->status, 404);
  EXPECT_EQ(alice.Get(location.c_str())->status, 200);
}

TEST(Security, AnUnreadableTokenFileIsNamedWithTheReason) {
  const std::filesystem::path dir = hexaglide::test::fresh_temp_dir("hexaglide-token-file");
  const std::string missing = (dir / "api-tokens").string();
  try {
    hexaglide::service::load_api_tokens(missing);
    ADD_FAILURE() << "a missing token file was accepted";
  } catch (const std::runtime_error& e) {
    EXPECT_EQ(std::string(e.what()), "cannot read the API token file " + missing + ": No such file or directory");
  }
  std::ofstream(missing) << "# one token per line\n  carol-token-0123456789  \n";
  EXPECT_EQ(hexaglide::service::load_api_tokens(missing), std::vector<std::string>{"carol-token-0123456789"});
  std::filesystem::remove_all(dir);
}

TEST(Security, NonLoopbackHostNeedsAToken) {
  ServiceConfig config;
  config.host = "0.0.0.0";
  config.data_dir = hexaglide::test::fresh_temp_dir("hexaglide-token").string();
  EXPECT_THROW(hexaglide::service::Service{config}, std::runtime_error);
  std::filesystem::remove_all(config.data_dir);
}

TEST(Security, HostHeaderMustBeAnAllowedHost) {
  TestServer s;  // loopback default: localhost, 127.0.0.1, ::1
  EXPECT_EQ(status_of(exchange(s.port(), "GET /api/v1/health HTTP/1.1\r\nHost: evil.example\r\nConnection: close\r\n\r\n")), 400);
  EXPECT_EQ(status_of(exchange(s.port(), "GET /api/v1/health HTTP/1.1\r\nHost: localhost:8080\r\nConnection: close\r\n\r\n")), 200);
  ServiceConfig config;
  config.allowed_hosts = {"design.example"};
  TestServer named(config);
  EXPECT_EQ(status_of(exchange(named.port(), "GET /api/v1/health HTTP/1.1\r\nHost: design.example\r\nConnection: close\r\n\r\n")), 200);
  EXPECT_EQ(status_of(exchange(named.port(), get("/api/v1/health"))), 400);
}

TEST(Security, JobIdsAreUnguessable) {
  TestServer s;
  const json request = {{"preset", "paper-prototype"},
                        {"tolerances", {{"bar_length_mm", 0.2}, {"axis_position_mm", 0.1}}},
                        {"samples_per_pose", 1},
                        {"workspace", {{"poses", json::array({{{"position_mm", {0, 0, 278.256}}}})}}}};
  std::set<std::string> ids;
  for (int i = 0; i < 4; ++i) {
    auto r = s.post("/api/v1/studies", request);
    ASSERT_TRUE(r);
    ASSERT_EQ(r->status, 202);
    const std::string id = json::parse(r->body)["id"];
    EXPECT_EQ(id.find_first_not_of("0123456789abcdef"), std::string::npos);
    EXPECT_EQ(id.size(), 32u);
    ids.insert(id);
  }
  EXPECT_EQ(ids.size(), 4u);
}

// The in-process entry the HTTP fuzz target drives gives the same answers as a socket.
TEST(Security, ServeBytesRoutesLikeASocket) {
  ServiceConfig config;
  config.data_dir = hexaglide::test::fresh_temp_dir("hexaglide-bytes").string();
  hexaglide::service::Service service(config);
  EXPECT_EQ(status_of(service.serve_bytes(get("/api/v1/health"))), 200);
  EXPECT_EQ(status_of(service.serve_bytes(get("/%ff"))), 400);
  EXPECT_EQ(status_of(service.serve_bytes(get("/nowhere"))), 404);
  EXPECT_EQ(status_of(service.serve_bytes(post("/api/v1/ik", kIk))), 200);
  EXPECT_EQ(status_of(service.serve_bytes("GET / HTTP/1.1\r\n")), 408);
  std::filesystem::remove_all(config.data_dir);
}
