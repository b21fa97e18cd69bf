#include "hexaglide/io/commissioning_json.hpp"

#include <gtest/gtest.h>

#include <functional>
#include <nlohmann/json.hpp>

#include "hexaglide/invalid_input.hpp"
#include "hexaglide/kinematics/geometry.hpp"

namespace hexaglide::io {
namespace {

std::string error_pointer(const std::function<void()>& f) {
  try {
    f();
  } catch (const InvalidInput& e) {
    return e.pointer();
  }
  return "(accepted)";
}

TEST(CommissioningJson, TrackerCsvReadsReflectorsFrameAndGaps) {
  const std::string text =
      "# a tracker run\n# frame: tracker\n"
      "t_s,q1_mm,q2_mm,q3_mm,q4_mm,q5_mm,q6_mm,reflector1_x_mm,reflector1_y_mm,reflector1_z_mm,"
      "reflector2_x_mm,reflector2_y_mm,reflector2_z_mm,temp_C\n"
      "0,1,2,3,4,5,6,100.5,200,300,1,2,3,20.1\n"
      "5,1,2,3,4,5,6,,,,1,2,3,20.2\n";
  const TrackerRecording r = tracker_recording_from_csv(text);
  EXPECT_TRUE(r.tracker_frame);
  EXPECT_EQ(r.reflector_count, 2);
  ASSERT_EQ(r.stops.size(), 2u);
  EXPECT_DOUBLE_EQ(r.stops[0].reflector_mm[0]->x(), 100.5);
  EXPECT_FALSE(r.stops[1].reflector_mm[0]);
  EXPECT_EQ(r.stops[1].line, 5);
  ASSERT_EQ(r.covariates.size(), 1u);
  EXPECT_EQ(r.covariates[0].name, "temp_C");
  EXPECT_FALSE(tracker_recording_from_csv("# frame: base\nq1_mm,q2_mm,q3_mm,q4_mm,q5_mm,q6_mm,reflector1_x_mm,"
                                          "reflector1_y_mm,reflector1_z_mm\n0,0,0,0,0,0,1,2,3\n")
                   .tracker_frame);
}

TEST(CommissioningJson, TrackerCsvErrorsNameLineAndColumn) {
  const std::string head = "q1_mm,q2_mm,q3_mm,q4_mm,q5_mm,q6_mm,reflector1_x_mm,reflector1_y_mm,reflector1_z_mm\n";
  EXPECT_EQ(error_pointer([&] { tracker_recording_from_csv(head + "0,0,0,0,0,0,1,,3\n"); }), "line 2, column reflector1_y_mm");
  EXPECT_EQ(error_pointer([&] { tracker_recording_from_csv(head + "0,0,x,0,0,0,1,2,3\n"); }), "line 2, column q3_mm");
  EXPECT_EQ(error_pointer([&] { tracker_recording_from_csv("# frame: laser\n" + head); }), "line 1");
  EXPECT_NE(error_pointer([&] { tracker_recording_from_csv("q1_mm,q2_mm,q3_mm,q4_mm,q5_mm,q6_mm\n0,0,0,0,0,0\n"); }),
            "(accepted)");
}

TEST(CommissioningJson, PlanOptionsReadUnitsAndRefuseUnknownFields) {
  const PlanOptions o = plan_options_from_json(nlohmann::json::parse(
      R"({"instrument": {"kind": "pose", "position_noise_mm": 0.01, "rotation_noise_deg": 0.001},
          "workspace": {"half_range_rotation_deg": 2}, "effects": ["backlash"], "stops": 50, "seed": 4})"));
  EXPECT_TRUE(o.instrument.full_pose);
  EXPECT_DOUBLE_EQ(o.instrument.position_noise_mm, 0.01);
  EXPECT_NEAR(o.workspace.half_range_rotation_rad, 2.0 * 3.14159265358979 / 180.0, 1e-12);
  EXPECT_EQ(o.stops, 50);
  EXPECT_EQ(o.seed, 4u);
  EXPECT_EQ(error_pointer([] { plan_options_from_json(nlohmann::json::parse(R"({"stop": 5})")); }), "/stop");
  EXPECT_EQ(error_pointer([] { plan_options_from_json(nlohmann::json::parse(R"({"instrument": {"kind": "laser"}})")); }),
            "/instrument/kind");
}

TEST(CommissioningJson, PlanOptionsReadNonlinearDrawsAndThePlanRefusesABadCount) {
  EXPECT_EQ(plan_options_from_json(nlohmann::json::object()).nonlinear_draws, PlanOptions().nonlinear_draws);
  EXPECT_EQ(plan_options_from_json(nlohmann::json::parse(R"({"nonlinear_draws": 0})")).nonlinear_draws, 0);
  EXPECT_EQ(plan_options_from_json(nlohmann::json::parse(R"({"nonlinear_draws": 250})")).nonlinear_draws, 250);
  EXPECT_EQ(error_pointer([] { plan_options_from_json(nlohmann::json::parse(R"({"nonlinear_draws": 2.5})")); }),
            "/nonlinear_draws");
  EXPECT_EQ(error_pointer([] { plan_options_from_json(nlohmann::json::parse(R"({"nonlinear_draws": "100"})")); }),
            "/nonlinear_draws");
  // The count's range is the core's rule; its error names the request's field.
  EXPECT_EQ(error_pointer([] {
              plan_calibration(paper_prototype(), plan_options_from_json(nlohmann::json::parse(R"({"nonlinear_draws": -1})")));
            }),
            "/nonlinear_draws");
  // And the count reaches the plan: without draws the parameters' σ are the linear ones, with draws the
  // nonlinear part widens them (a position-only instrument, whose weak directions make the model's
  // curvature count).
  auto sigmas = [](int draws) {
    const nlohmann::json request = {{"stops", 30}, {"candidates", 200}, {"nonlinear_draws", draws}};
    std::vector<double> s;
    for (const PlannedParameter& p : plan_calibration(paper_prototype(), plan_options_from_json(request)).parameters) {
      s.push_back(p.sigma);
    }
    return s;
  };
  EXPECT_NE(sigmas(0), sigmas(20));
}

TEST(CommissioningJson, PosesCsv) {
  const std::vector<Pose> p = poses_from_csv("x_mm,y_mm,z_mm,rz_deg\n1,2,280,90\n");
  ASSERT_EQ(p.size(), 1u);
  EXPECT_NEAR(p[0].euler_rad().z(), 3.14159265358979 / 2, 1e-12);
  EXPECT_EQ(error_pointer([] { poses_from_csv("x_mm,y_mm\n1,2\n"); }), "line 1");
  EXPECT_EQ(error_pointer([] { poses_from_csv("x_mm,y_mm,z_mm\n1,nan,3\n"); }), "line 2, column y_mm");
}

}  // namespace
}  // namespace hexaglide::io
