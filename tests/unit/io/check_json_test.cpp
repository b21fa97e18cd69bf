// Budget and check-request JSON, the result JSON, and the reports: JUnit XML (validated against the
// Jenkins JUnit schema with xmllint), Markdown and text.
#include "hexaglide/io/check_json.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <nlohmann/json.hpp>

#include "cli_runner.hpp"
#include "hexaglide/invalid_input.hpp"
#include "hexaglide/io/check_report.hpp"
#include "hexaglide/io/json_reader.hpp"
#include "invalid_input_check.hpp"

namespace hexaglide {
namespace {

using nlohmann::json;

const std::string kSchema = std::string(HEXAGLIDE_TEST_DATA_DIR) + "/jenkins-junit.xsd";

json budget_json() {
  return json::parse(R"({
    "name": "unit <budget> & \"quotes\"",
    "tolerances": {"bar_length_mm": 0.2, "axis_position_mm": 0.1, "axis_orientation_arcmin": 20},
    "workspace": {"grid": {"x_mm": {"min": -10, "max": 10, "step": 10}, "y_mm": {"min": 0, "max": 0},
                           "z_mm": {"min": 0, "max": 0}}},
    "workspace_origin": "home",
    "monte_carlo": {"samples_per_pose": 299, "seed": 2, "confidence": 0.95},
    "limits": [
      {"name": "horizontal max", "quantity": "monte_carlo_horizontal_max", "max_mm": 0.1},
      {"name": "horizontal p99", "quantity": "monte_carlo_horizontal_quantile", "quantile": 0.99, "max_mm": 50},
      {"name": "stroke margin", "quantity": "stroke_margin", "min_mm": 0},
      {"name": "bars <apart>", "quantity": "bar_clearance", "min_mm": 5, "description": "10 mm bars"}
    ]})");
}

int xmllint_schema(const std::string& xml_path) {
  const std::string command = "xmllint --noout --schema '" + kSchema + "' '" + xml_path + "' 2>'" + xml_path + ".err'";
  const int status = std::system(command.c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

TEST(AccuracyBudgetJson, ReadsEveryField) {
  const AccuracyBudget b = io::accuracy_budget_from_json(budget_json());
  EXPECT_EQ(b.name, "unit <budget> & \"quotes\"");
  EXPECT_EQ(b.workspace.poses.size(), 3u);
  EXPECT_EQ(b.workspace_origin, WorkspaceOrigin::home);
  EXPECT_EQ(b.monte_carlo.samples_per_pose, 299);
  EXPECT_EQ(b.monte_carlo.seed, 2u);
  ASSERT_EQ(b.limits.size(), 4u);
  EXPECT_EQ(b.limits[1].quantity, LimitQuantity::monte_carlo_horizontal_quantile);
  EXPECT_DOUBLE_EQ(b.limits[1].quantile, 0.99);
  EXPECT_DOUBLE_EQ(b.limits[3].limit, 5.0);
  // Round trip through the JSON form.
  const AccuracyBudget again = io::accuracy_budget_from_json(io::accuracy_budget_to_json(b));
  EXPECT_EQ(again.limits.size(), b.limits.size());
  EXPECT_EQ(again.workspace.poses.size(), b.workspace.poses.size());
}

TEST(AccuracyBudgetJson, MoreThan1e9FkSolvesPerCandidateIsRefusedAtSamplesPerPose) {
  json b = budget_json();
  b["workspace"]["grid"]["x_mm"] = {{"min", -50}, {"max", 50}, {"step", 1}};  // 101 × 100 = 10100 poses
  b["workspace"]["grid"]["y_mm"] = {{"min", 0}, {"max", 99}, {"step", 1}};
  b["monte_carlo"]["samples_per_pose"] = 99000;  // 999,900,000 FK solves: accepted
  EXPECT_EQ(io::accuracy_budget_from_json(b).workspace.poses.size(), 10100u);
  b["monte_carlo"]["samples_per_pose"] = 100000;
  const InvalidInput e = test::expect_invalid([&] { io::accuracy_budget_from_json(b); });
  EXPECT_EQ(e.pointer(), "/monte_carlo/samples_per_pose");
  EXPECT_EQ(e.value(), "100000");
  EXPECT_EQ(e.reason(), "poses x samples = 1010000000 FK solves; a check (per candidate) may hold at most 1e9");
}

TEST(AccuracyBudgetJson, ExampleBudgetsParse) {
  for (const char* name : {"prototype-budget.json", "prototype-0.1mm-budget.json"}) {
    const std::string path = std::string(HEXAGLIDE_EXAMPLES_DIR) + "/check/" + name;
    EXPECT_NO_THROW(io::accuracy_budget_from_json(io::parse_json_text(test::slurp(path)))) << path;
  }
}

TEST(AccuracyBudgetJson, BadInputNamesFieldValueAndReason) {
  struct Case {
    const char* patch;  // a JSON merge patch applied to the good budget
    const char* pointer;
    const char* value;
  };
  const Case cases[] = {
      {R"({"limits": [{"name": "x", "quantity": "horizontal", "max_mm": 1}]})", "/limits/0/quantity", "horizontal"},
      {R"({"limits": [{"name": "x", "quantity": "monte_carlo_horizontal_max"}]})", "/limits/0/max_mm", "missing"},
      {R"({"limits": [{"name": "x", "quantity": "monte_carlo_horizontal_max", "max_deg": 1}]})", "/limits/0/max_deg", ""},
      {R"({"limits": [{"name": "x", "quantity": "monte_carlo_horizontal_max", "max_mm": "1"}]})", "/limits/0/max_mm", "1"},
      {R"({"limits": [{"name": "x", "quantity": "monte_carlo_horizontal_max", "max_mm": -2}]})", "/limits/0/max_mm", "-2"},
      {R"({"limits": [{"name": "x", "quantity": "monte_carlo_vertical_quantile", "max_mm": 1}]})", "/limits/0/quantile", "missing"},
      {R"({"limits": [{"quantity": "monte_carlo_horizontal_max", "max_mm": 1}]})", "/limits/0/name", ""},
      {R"({"limits": []})", "/limits", "[]"},
      {R"({"monte_carlo": {"samples_per_pose": 100}})", "/monte_carlo/samples_per_pose", "100"},
      {R"({"monte_carlo": {"samples": 100}})", "/monte_carlo/samples", ""},
      // the ranges are the core's (validate_accuracy_budget, validate_threads), after the type
      {R"({"monte_carlo": {"samples_per_pose": 100001}})", "/monte_carlo/samples_per_pose", "100001"},
      {R"({"monte_carlo": {"threads": 1025}})", "/monte_carlo/threads", "1025"},
      {R"({"monte_carlo": {"threads": 4294967296}})", "/monte_carlo/threads", "4294967296"},
      {R"({"monte_carlo": {"confidence": 1.5}})", "/monte_carlo/confidence", "1.5"},
      {R"({"workspace_origin": "platform"})", "/workspace_origin", "platform"},
      {R"({"tolerances": {"bar_length_mm": -1}})", "/tolerances/bar_length_mm", "-1"},
      {R"({"workspace": {"grid": null, "poses": []}})", "/workspace/poses", ""},
      {R"({"limit": []})", "/limit", ""},
  };
  for (const Case& c : cases) {
    json b = budget_json();
    b.merge_patch(json::parse(c.patch));
    const InvalidInput e = test::expect_invalid([&] { io::accuracy_budget_from_json(b); });
    EXPECT_EQ(e.pointer(), c.pointer) << c.patch << ": " << e.reason();
    if (*c.value) {
      EXPECT_TRUE(test::contains(e.value(), c.value)) << c.patch << ": value " << e.value();
    }
    EXPECT_FALSE(e.reason().empty()) << c.patch;
  }
}

TEST(CheckRequestJson, PrefixesThePointersOfTheBudget) {
  json request = {{"budget", budget_json()}, {"candidates", json::array({{{"preset", "paper-prototype"}}})}};
  request["budget"]["limits"][2]["min_mm"] = "zero";
  const InvalidInput e = test::expect_invalid([&] { io::check_request_from_json(request); });
  EXPECT_EQ(e.pointer(), "/budget/limits/2/min_mm");
  request["budget"] = budget_json();
  request["candidates"] = json::array({{{"preset", "paper-prototype"}}, {{"preset", "nope"}}});
  EXPECT_EQ(test::expect_invalid([&] { io::check_request_from_json(request); }).pointer(), "/candidates/1/preset");
  request["candidates"] = json::array();
  EXPECT_EQ(test::expect_invalid([&] { io::check_request_from_json(request); }).pointer(), "/candidates");
  request["candidates"] = json::array({{{"name", "mine"}, {"preset", "paper-prototype"}}});
  request["budget"]["limits"].push_back({{"name", "model"}, {"quantity", "predicted_accuracy"}, {"max_mm", 0.05}});
  EXPECT_EQ(test::expect_invalid([&] { io::check_request_from_json(request); }).pointer(), "/budget/limits/4/quantity");
  request["calibrated_model"] = {{"predicted_accuracy_mm", -1}};
  EXPECT_EQ(test::expect_invalid([&] { io::check_request_from_json(request); }).pointer(),
            "/calibrated_model/predicted_accuracy_mm");
  request["calibrated_model"] = {{"predicted_accuracy_mm", 0.02}};
  const io::CheckRequest r = io::check_request_from_json(request);
  EXPECT_EQ(r.names[0], "mine");
  ASSERT_TRUE(r.predicted.has_value());
  EXPECT_DOUBLE_EQ(r.predicted->accuracy_mm, 0.02);
}

class CheckReports : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    budget_ = new AccuracyBudget(io::accuracy_budget_from_json(budget_json()));
    checks_ = new std::vector<CandidateCheck>;
    const Geometry g = preset_geometry("paper-prototype");
    checks_->push_back(check_candidate("prototype & <friends>", g, *budget_));
    Geometry moved = g;
    moved.name = "unreachable";
    // An unreachable candidate: bars far too short for the workspace.
    for (Leg& leg : moved.legs) leg.bar_length_mm *= 0.2;
    checks_->push_back(check_candidate("short bars", moved, *budget_));
  }
  static void TearDownTestSuite() {
    delete budget_;
    delete checks_;
  }
  static AccuracyBudget* budget_;
  static std::vector<CandidateCheck>* checks_;
};
AccuracyBudget* CheckReports::budget_ = nullptr;
std::vector<CandidateCheck>* CheckReports::checks_ = nullptr;

TEST_F(CheckReports, VerdictsAreAsExpected) {
  const CandidateCheck& p = (*checks_)[0];
  EXPECT_FALSE(p.limits[0].passed);  // 0.1 mm horizontal max
  EXPECT_TRUE(p.limits[1].passed);
  EXPECT_TRUE(p.limits[2].passed);
  EXPECT_EQ(p.failed_limits(), 1);
  EXPECT_GT((*checks_)[1].unreachable_poses, 0);
}

TEST_F(CheckReports, JunitValidatesAgainstTheJenkinsSchema) {
  const std::string xml = io::check_junit_xml(*budget_, *checks_, {0.5, 0.25});
  const std::string path = test::temp_path("report.xml");
  test::write_file(path, xml);
  EXPECT_EQ(xmllint_schema(path), 0) << test::slurp(path + ".err") << "\n" << xml;
  // One test case per candidate and limit; failures counted.
  size_t cases = 0;
  for (size_t at = xml.find("<testcase "); at != std::string::npos; at = xml.find("<testcase ", at + 1)) ++cases;
  EXPECT_EQ(cases, 2 * budget_->limits.size());
  const int failures = (*checks_)[0].failed_limits() + (*checks_)[1].failed_limits();
  EXPECT_TRUE(test::contains(xml, "tests=\"8\" failures=\"" + std::to_string(failures) + "\"")) << xml;
  EXPECT_TRUE(test::contains(xml, "prototype &amp; &lt;friends&gt;"));
}

TEST_F(CheckReports, SchemaValidationCanFail) {
  // The same check on a document the schema refuses (a testsuite without its required tests count).
  const std::string path = test::temp_path("bad-report.xml");
  test::write_file(path, "<?xml version=\"1.0\"?>\n<testsuites><testsuite name=\"x\"><testcase name=\"y\"/></testsuite></testsuites>\n");
  EXPECT_NE(xmllint_schema(path), 0);
}

TEST_F(CheckReports, JunitFailureGivesMeasuredLimitMarginAndWhere) {
  const std::string xml = io::check_junit_xml(*budget_, *checks_, {});
  const CandidateCheck& p = (*checks_)[0];
  const LimitCheck& l = p.limits[0];
  const std::string sentence = io::limit_sentence(*budget_, p, l);
  EXPECT_TRUE(test::contains(sentence, "measured ")) << sentence;
  EXPECT_TRUE(test::contains(sentence, "limit <= 0.1 mm")) << sentence;
  EXPECT_TRUE(test::contains(sentence, "broken by ")) << sentence;
  EXPECT_TRUE(test::contains(sentence, "pose " + std::to_string(l.pose_index) + " (position ")) << sentence;
  EXPECT_TRUE(test::contains(sentence, "sample ")) << sentence;
  EXPECT_TRUE(test::contains(xml, "<failure type=\"limit_broken\" message=\"horizontal max: measured "));
  // Broken by exactly measured − limit.
  char by[64];
  std::snprintf(by, sizeof by, "broken by %.6g mm", l.measured - 0.1);
  EXPECT_TRUE(test::contains(sentence, by)) << sentence << " / " << by;
  // The unreachable candidate's study limits are failures saying why.
  EXPECT_TRUE(test::contains(xml, "not_measurable"));
  EXPECT_TRUE(test::contains(xml, "unreachable"));
}

TEST_F(CheckReports, MarkdownHasOneRowPerCandidateAndLimit) {
  const std::string md = io::check_markdown(*budget_, *checks_);
  EXPECT_TRUE(test::contains(md, "**Failed**: 2 of 2 candidates")) << md;
  EXPECT_TRUE(test::contains(md, "| candidate | limit | measured | limit | margin | worst pose | result |"));
  size_t rows = 0;
  for (size_t at = md.find("\n| "); at != std::string::npos; at = md.find("\n| ", at + 1)) ++rows;
  EXPECT_EQ(rows, 2 + 2 * budget_->limits.size());  // header, separator, one row per candidate and limit
  EXPECT_TRUE(test::contains(md, "**FAIL**"));
  EXPECT_TRUE(test::contains(md, "(position "));
  EXPECT_FALSE(test::contains(md, "\n\n|  |"));
}

TEST_F(CheckReports, ResultJsonWritesNullForUndefinedValues) {
  const json out = io::check_result_to_json(*budget_, *checks_);
  EXPECT_FALSE(out["passed"].get<bool>());
  const json& first = out["candidates"][0]["limits"][0];
  EXPECT_EQ(first["quantity"], "monte_carlo_horizontal_max");
  EXPECT_EQ(first["unit"], "mm");
  EXPECT_EQ(first["bound"], "upper");
  EXPECT_FALSE(first["passed"].get<bool>());
  EXPECT_TRUE(first["pose"]["position_mm"].is_array());
  EXPECT_NEAR(first["margin"].get<double>(), 0.1 - first["measured"].get<double>(), 1e-15);
  const json& undefined = out["candidates"][1]["limits"][0];
  EXPECT_TRUE(undefined["measured"].is_null());
  EXPECT_TRUE(undefined["margin"].is_null());
  EXPECT_FALSE(undefined["detail"].get<std::string>().empty());
  EXPECT_EQ(out["candidates"][0]["limits"][1]["samples"], 299);
}

}  // namespace
}  // namespace hexaglide
