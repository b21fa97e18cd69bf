// The commissioning routes against a real server on a free port.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "hexaglide/io/geometry_json.hpp"
#include "test_server.hpp"

namespace {

using nlohmann::json;
using hexaglide::test::TestServer;

void expect_problem(const httplib::Result& r, int status, const std::string& pointer) {
  ASSERT_TRUE(r);
  EXPECT_EQ(r->status, status) << r->body;
  const json body = json::parse(r->body);
  ASSERT_TRUE(body.contains("errors")) << r->body;
  EXPECT_EQ(body["errors"][0]["pointer"], pointer) << r->body;
}

json calibrated_model() {
  json geometry = hexaglide::io::geometry_to_json(hexaglide::paper_prototype());
  geometry["legs"][2]["bar_length_mm"] = geometry["legs"][2]["bar_length_mm"].get<double>() + 0.05;
  return {{"geometry", geometry},
          {"joint_zero_offset_mm", {0.01, 0, 0, 0, -0.02, 0}},
          {"screw_lead_mm", 10},
          {"effects", {{{"effect", "backlash"}, {"leg", 2}, {"coefficients", {0.02}}, {"coefficient_names", {"dead_band_mm"}}},
                       {{"effect", "compliance"}, {"leg", 4}, {"coefficients", {4e-7}}, {"coefficient_names", {"compliance_mm_per_N"}}}}}};
}

TEST(CommissioningApi, PlanAnswersWithIndicesProgramAndCsv) {
  TestServer s;
  auto r = s.post("/api/v1/plans", {{"preset", "paper-prototype"}, {"stops", 30}, {"candidates", 150}, {"effects", {"backlash"}}});
  ASSERT_TRUE(r);
  ASSERT_EQ(r->status, 200) << r->body;
  const json plan = json::parse(r->body);
  EXPECT_EQ(plan["measured_stops"], 30);
  EXPECT_GT(plan["reference_stops"].get<int>(), 0);
  EXPECT_GT(plan["indices"]["product_index_O1"].get<double>(), 0.0);
  EXPECT_NE(plan["program_csv"].get<std::string>().find("stop,role,t_s,q1_mm"), std::string::npos);
  expect_problem(s.post("/api/v1/plans", {{"preset", "paper-prototype"}, {"stops", 3}, {"candidates", 100}}), 422, "/stops");
  expect_problem(s.post("/api/v1/plans", {{"preset", "paper-prototype"}, {"stops", 30}, {"effects", {"wobble"}}}), 422,
                 "/effects/0");
  expect_problem(s.post("/api/v1/plans", {{"preset", "paper-prototype"}, {"stops", 30}, {"candidates", 100},
                                          {"workspace", {{"half_range_xy_mm", 4000}, {"half_range_z_mm", 4000}}}}),
                 422, "/workspace");
  expect_problem(s.post("/api/v1/plans", {{"preset", "paper-prototype"}, {"stops", 30}, {"nonlinear_draws", 20000}}), 422,
                 "/nonlinear_draws");
  expect_problem(s.post("/api/v1/plans", {{"preset", "paper-prototype"}, {"stops", 30}, {"nonlinear_draws", 1.5}}), 422,
                 "/nonlinear_draws");
}

TEST(CommissioningApi, CompensationWritesTablesAndCommands) {
  TestServer s;
  auto r = s.post("/api/v1/compensations",
                  {{"preset", "paper-prototype"},
                   {"calibrated_model", calibrated_model()},
                   {"poses", {{{"position_mm", {1, 2, 280}}}, {{"position_mm", {-3, 0, 270}}}}},
                   {"rows", 51},
                   {"formats", {"linuxcnc_type0", "sinumerik", "twincat"}}});
  ASSERT_TRUE(r);
  ASSERT_EQ(r->status, 200) << r->body;
  const json out = json::parse(r->body);
  ASSERT_EQ(out["commands"].size(), 2u);
  EXPECT_TRUE(out["commands"][0]["error"].is_null());
  EXPECT_EQ(out["export"]["tables"][1]["rows"], 51);
  EXPECT_NEAR(out["export"]["tables"][1]["dead_band_mm"].get<double>(), 0.02, 1e-9);
  EXPECT_EQ(out["export"]["pose_dependent"].size(), 1u);
  EXPECT_EQ(out["export"]["files"].size(), 7u + 1u + 6u);  // 6 comp files + ini, one mpf, 6 lists
  json too_many = {{"preset", "paper-prototype"}, {"calibrated_model", calibrated_model()}, {"rows", 300}};
  expect_problem(s.post("/api/v1/compensations", too_many), 422, "/rows");
  json foreign = calibrated_model();
  foreign["geometry"]["legs"][0]["base_anchor_mm"][0] = foreign["geometry"]["legs"][0]["base_anchor_mm"][0].get<double>() + 8.0;
  expect_problem(s.post("/api/v1/compensations", {{"preset", "paper-prototype"}, {"calibrated_model", foreign}}), 422,
                 "/calibrated_model/geometry");
  expect_problem(s.post("/api/v1/compensations",
                        {{"preset", "paper-prototype"}, {"calibrated_model", calibrated_model()}, {"formats", {"fanuc"}}}),
                 422, "/formats/0");
}

TEST(CommissioningApi, RegistrationRefusesABadTrackerCsv) {
  TestServer s;
  expect_problem(s.post("/api/v1/registrations", {{"preset", "paper-prototype"}, {"tracker_csv", "q1_mm,q2_mm\n1,2\n"}}), 422,
                 "line 1, column 3");
  expect_problem(s.post("/api/v1/registrations", {{"preset", "paper-prototype"}}), 422, "/tracker_csv");
}

}  // namespace
