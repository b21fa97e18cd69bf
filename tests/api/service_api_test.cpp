// The REST API against a real server on a free port: routes, bad input, jobs.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>

#include "api/test_server.hpp"

using hexaglide::test::TestServer;
using nlohmann::json;

namespace {

json prototype() {
  TestServer s;
  return s.get_json("/api/v1/presets/paper-prototype");
}

json small_study(int samples = 10, int seed = 3) {
  return {{"preset", "paper-prototype"},
          {"tolerances", {{"bar_length_mm", 0.2}, {"axis_position_mm", 0.1}}},
          {"workspace", {{"grid", {{"x_mm", {{"min", -30}, {"max", 30}, {"step", 30}}},
                                   {"y_mm", {{"min", -30}, {"max", 30}, {"step", 30}}},
                                   {"z_mm", {{"min", 278.256}, {"max", 278.256}}}}}}},
          {"samples_per_pose", samples},
          {"seed", seed}};
}

// A study that runs for many seconds: the paper grid with 200,000 samples per pose.
json long_study() {
  json r = small_study(200000);
  r["workspace"]["grid"]["x_mm"]["step"] = 5;
  return r;
}

void expect_problem(const httplib::Result& r, int status, const std::string& pointer = "") {
  ASSERT_TRUE(r) << "no response";
  EXPECT_EQ(r->status, status) << r->body;
  EXPECT_EQ(r->get_header_value("Content-Type"), "application/problem+json");
  const json body = json::parse(r->body);
  EXPECT_EQ(body["status"], status);
  EXPECT_TRUE(body.contains("title"));
  EXPECT_TRUE(body.contains("detail"));
  if (!pointer.empty()) {
    ASSERT_TRUE(body.contains("errors")) << r->body;
    EXPECT_EQ(body["errors"][0]["pointer"], pointer) << r->body;
  }
}

}  // namespace

TEST(ServiceApi, HealthVersionPresets) {
  TestServer s;
  EXPECT_EQ(s.get_json("/api/v1/health")["status"], "ok");
  EXPECT_EQ(s.get_json("/api/v1/version")["api_version"], "v1");
  const json presets = s.get_json("/api/v1/presets");
  EXPECT_EQ(presets["presets"][0]["name"], "paper-prototype");
  const json g = s.get_json("/api/v1/presets/paper-prototype");
  EXPECT_EQ(g["legs"].size(), 6u);
  EXPECT_DOUBLE_EQ(g["home"]["position_mm"][2].get<double>(), 278.256);
  expect_problem(s.client().Get("/api/v1/presets/nope"), 404);
  expect_problem(s.client().Get("/api/v1/no-such-route"), 404);
}

TEST(ServiceApi, GeometryValidation) {
  TestServer s;
  const json g = s.get_json("/api/v1/presets/paper-prototype");
  auto ok = s.post("/api/v1/geometries/validate", g);
  ASSERT_TRUE(ok);
  EXPECT_EQ(ok->status, 200) << ok->body;
  EXPECT_EQ(json::parse(ok->body)["valid"], true);
  json bad = g;
  bad["legs"][2]["bar_length_mm"] = -236.5;
  expect_problem(s.post("/api/v1/geometries/validate", bad), 422, "/legs/2/bar_length_mm");
  bad = g;
  bad["legs"][1]["axis"] = {0, 0, 0};
  expect_problem(s.post("/api/v1/geometries/validate", bad), 422, "/legs/1/axis");
}

TEST(ServiceApi, BatchedIkAndFkRoundTrip) {
  TestServer s;
  json poses = json::array();
  for (int k = 0; k < 50; ++k) {
    poses.push_back({{"position_mm", {-25.0 + k, 10.0 - 0.3 * k, 275.0 + 0.1 * k}}, {"rotation_deg", {0.5, -0.2, 0.02 * k}}});
  }
  poses.push_back({{"position_mm", {400, 0, 278}}});
  auto ik = s.post("/api/v1/ik", {{"preset", "paper-prototype"}, {"poses", poses}, {"include_conditioning", true}});
  ASSERT_TRUE(ik);
  ASSERT_EQ(ik->status, 200) << ik->body;
  const json results = json::parse(ik->body)["results"];
  ASSERT_EQ(results.size(), 51u);
  EXPECT_EQ(results[50]["reachable"], false);
  EXPECT_EQ(results[50]["failure"]["kind"], "unreachable");
  EXPECT_LT(results[50]["failure"]["discriminant_mm2"].get<double>(), 0.0);
  json joints = json::array();
  for (int k = 0; k < 50; ++k) {
    ASSERT_EQ(results[k]["reachable"], true);
    EXPECT_GT(results[k]["conditioning"]["condition_number"].get<double>(), 1.0);
    joints.push_back(results[k]["q_mm"]);
  }
  auto fk = s.post("/api/v1/fk", {{"preset", "paper-prototype"}, {"joints_mm", joints}});
  ASSERT_TRUE(fk);
  ASSERT_EQ(fk->status, 200) << fk->body;
  const json poses_back = json::parse(fk->body)["results"];
  for (int k = 0; k < 50; ++k) {
    ASSERT_EQ(poses_back[k]["status"], "converged");
    for (int c = 0; c < 3; ++c) {
      EXPECT_NEAR(poses_back[k]["pose"]["position_mm"][c].get<double>(), poses[k]["position_mm"][c].get<double>(), 1e-9);
      EXPECT_NEAR(poses_back[k]["pose"]["rotation_deg"][c].get<double>(), poses[k]["rotation_deg"][c].get<double>(), 1e-9);
    }
  }
  expect_problem(s.post("/api/v1/fk", {{"preset", "paper-prototype"}, {"joints_mm", {{1, 2, 3}}}}), 422, "/joints_mm/0");
  expect_problem(s.post("/api/v1/ik", {{"preset", "paper-prototype"}, {"poses", json::array()}}), 422, "/poses");
}

TEST(ServiceApi, MediaTypeIsCaseInsensitive) {
  TestServer s;
  auto r = s.client().Post("/api/v1/ik", R"({"preset":"paper-prototype","poses":[{"position_mm":[0,0,278.256]}]})",
                           "Application/JSON; charset=utf-8");
  ASSERT_TRUE(r);
  EXPECT_EQ(r->status, 200) << r->body;
}

TEST(ServiceApi, NonConvergedFkIsReportedWithoutAPose) {
  TestServer s;
  auto fk = s.post("/api/v1/fk", {{"preset", "paper-prototype"}, {"joints_mm", {{5, -3, 2, 7, -1, 4}}}, {"max_iterations", 1}});
  ASSERT_TRUE(fk);
  const json r = json::parse(fk->body)["results"][0];
  EXPECT_EQ(r["status"], "max_iterations");
  EXPECT_FALSE(r.contains("pose"));
  EXPECT_GT(r["residual_mm"].get<double>(), 0.0);
}

TEST(ServiceApi, StudyJobRunsAndEchoesSeedVersionAndHash) {
  TestServer s;
  auto posted = s.post("/api/v1/studies", small_study());
  ASSERT_TRUE(posted);
  ASSERT_EQ(posted->status, 202) << posted->body;
  const std::string location = posted->get_header_value("Location");
  ASSERT_EQ(location.rfind("/api/v1/studies/", 0), 0u) << location;
  const json accepted = json::parse(posted->body);
  const json done = s.wait_for_job(location);
  ASSERT_EQ(done["state"], "succeeded") << done.dump();
  EXPECT_EQ(done["progress"]["fraction"], 1.0);
  const json& result = done["result"];
  EXPECT_EQ(result["seed"], 3);
  EXPECT_EQ(result["library_version"], done["library_version"]);
  EXPECT_EQ(result["input_hash"], accepted["input_hash"]);
  EXPECT_EQ(result["poses"].size(), 9u);
  EXPECT_GT(result["statistics"]["dx_mm"]["mean"].get<double>(), 0.5);
  EXPECT_EQ(done["request"], small_study());
  // The same input gives the same hash and the same numbers.
  auto again = s.post("/api/v1/studies", small_study());
  const json second = s.wait_for_job(again->get_header_value("Location"));
  EXPECT_EQ(second["input_hash"], accepted["input_hash"]);
  EXPECT_EQ(second["result"]["statistics"], result["statistics"]);
  // Listed, newest first.
  const json list = s.get_json("/api/v1/studies");
  ASSERT_EQ(list["jobs"].size(), 2u);
  EXPECT_EQ(list["jobs"][1]["location"], location);
}

TEST(ServiceApi, StudyRequestErrorsNameTheField) {
  TestServer s;
  json bad = small_study();
  bad["samples_per_pose"] = 0;
  expect_problem(s.post("/api/v1/studies", bad), 422, "/samples_per_pose");
  bad = small_study();
  bad["workspace"]["grid"]["x_mm"]["step"] = 0;
  expect_problem(s.post("/api/v1/studies", bad), 422, "/workspace/grid/x_mm/step");
  bad = small_study();
  bad.erase("preset");
  bad["geometry"] = prototype();
  bad["geometry"]["legs"][0]["bar_length_mm"] = -1;
  expect_problem(s.post("/api/v1/studies", bad), 422, "/geometry/legs/0/bar_length_mm");
  bad = small_study();
  bad["workspace"]["grid"]["x_mm"] = {{"min", 0}, {"max", 300}, {"step", 300}};
  expect_problem(s.post("/api/v1/studies", bad), 422, "/workspace/grid");  // unreachable: refused at once
  EXPECT_EQ(s.get_json("/api/v1/studies")["jobs"].size(), 0u);  // nothing was queued
}

TEST(ServiceApi, ProgressAndCancel) {
  TestServer s;
  auto posted = s.post("/api/v1/studies", long_study());
  ASSERT_EQ(posted->status, 202);
  const std::string location = posted->get_header_value("Location");
  json status;
  for (int i = 0; i < 500; ++i) {
    status = s.get_json(location);
    if (status["state"] == "running" && status["progress"]["fraction"].get<double>() > 0.0) break;
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  ASSERT_EQ(status["state"], "running") << status.dump();
  EXPECT_NE(status["progress"]["stage"].get<std::string>().find("Monte Carlo study: pose"), std::string::npos);
  auto cancel = s.client().Delete(location.c_str());
  ASSERT_TRUE(cancel);
  EXPECT_EQ(cancel->status, 202);
  const json end = s.wait_for_job(location, 30);
  EXPECT_EQ(end["state"], "cancelled");
  EXPECT_FALSE(end.contains("result"));
  expect_problem(s.client().Delete(location.c_str()), 409);
  expect_problem(s.client().Delete("/api/v1/studies/0123456789abcdef0123456789abcdef"), 404);
}

TEST(ServiceApi, FullQueueAnswers503WithRetryAfter) {
  hexaglide::service::ServiceConfig config;
  config.max_queued_jobs = 1;
  TestServer s(config);
  auto first = s.post("/api/v1/studies", long_study());  // runs
  ASSERT_EQ(first->status, 202);
  for (int i = 0; i < 200 && s.get_json(first->get_header_value("Location"))["state"] != "running"; ++i) {
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  auto second = s.post("/api/v1/studies", long_study());  // waits in the queue
  ASSERT_EQ(second->status, 202);
  auto third = s.post("/api/v1/studies", small_study());
  expect_problem(third, 503);
  EXPECT_FALSE(third->get_header_value("Retry-After").empty());
  // A queued job cancels at once.
  auto cancel = s.client().Delete(second->get_header_value("Location").c_str());
  EXPECT_EQ(cancel->status, 200);
  EXPECT_EQ(s.get_json(second->get_header_value("Location"))["state"], "cancelled");
  s.client().Delete(first->get_header_value("Location").c_str());
}

TEST(ServiceApi, EvaluationsRankUnreachableCandidatesLast) {
  TestServer s;
  json shorter = prototype();
  shorter["name"] = "short bars";
  const double p = 28.668;
  for (auto& leg : shorter["legs"]) leg["bar_length_mm"] = 100.0;
  shorter["home"]["position_mm"][2] = 43.5 + std::sqrt(100.0 * 100.0 - p * p);
  // Bars of 100 mm would need q = +139 mm (stroke ±100 mm) to reach z = 278 mm.
  json request = small_study();
  request.erase("preset");
  request["workspace"] = {{"poses", {{{"position_mm", {0, 0, 278.256}}}, {{"position_mm", {10, 10, 278.256}}}}}};
  request["candidates"] = {{{"name", "prototype"}, {"preset", "paper-prototype"}},
                           {{"name", "too short"}, {"geometry", shorter}}};
  auto posted = s.post("/api/v1/evaluations", request);
  ASSERT_TRUE(posted);
  ASSERT_EQ(posted->status, 202) << posted->body;
  const json done = s.wait_for_job(posted->get_header_value("Location"));
  ASSERT_EQ(done["state"], "succeeded") << done.dump();
  const json& r = done["result"];
  EXPECT_EQ(r["ranking"], json::array({0, 1}));
  EXPECT_EQ(r["candidates"][1]["reachable"], false);
  EXPECT_GT(r["candidates"][1]["unreachable_poses"].get<int>(), 0);
  EXPECT_EQ(r["candidates"][0]["rank"], 1);
  EXPECT_GT(r["candidates"][0]["monte_carlo_max_horizontal_mm"].get<double>(), 0.5);
  EXPECT_EQ(done["progress"]["fraction"], 1.0);
}

TEST(ServiceApi, EvaluationsPreferBarsFurtherFromVertical) {
  // Two candidates on the same workspace: the prototype, and one with its base anchors moved
  // 40 mm outward (bars further from vertical, same home). The latter must rank first.
  TestServer s;
  json wider = prototype();
  for (auto& leg : wider["legs"]) {
    const double x = leg["base_anchor_mm"][0], y = leg["base_anchor_mm"][1];
    const double r = std::hypot(x, y);
    leg["base_anchor_mm"][0] = x * (r + 40) / r;
    leg["base_anchor_mm"][1] = y * (r + 40) / r;
  }
  json request = small_study();
  request.erase("preset");
  request["candidates"] = {{{"name", "prototype"}, {"preset", "paper-prototype"}}, {{"name", "wider base"}, {"geometry", wider}}};
  auto posted = s.post("/api/v1/evaluations", request);
  ASSERT_EQ(posted->status, 202) << posted->body;
  const json done = s.wait_for_job(posted->get_header_value("Location"));
  ASSERT_EQ(done["state"], "succeeded") << done.dump();
  const json& c = done["result"]["candidates"];
  EXPECT_EQ(done["result"]["ranking"][0], 1) << c[0]["monte_carlo_max_horizontal_mm"] << " vs "
                                              << c[1]["monte_carlo_max_horizontal_mm"];
  EXPECT_LT(c[1]["first_order_max_horizontal_mm"].get<double>(), c[0]["first_order_max_horizontal_mm"].get<double>());
}

TEST(ServiceApi, StaticPageIsServedAtRoot) {
  hexaglide::service::ServiceConfig config;
  const auto web = hexaglide::test::fresh_temp_dir("hexaglide-web");
  std::ofstream(web / "index.html") << "<!doctype html><title>t</title>hello";
  config.web_dir = web.string();
  {
    TestServer s(config);
    auto r = s.client().Get("/");
    ASSERT_TRUE(r);
    EXPECT_EQ(r->status, 200);
    EXPECT_NE(r->body.find("hello"), std::string::npos);
  }
  std::filesystem::remove_all(web);
}
