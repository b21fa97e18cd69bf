// `hexaglide check`: exit codes 0 / 1 / 2 / 70, the JUnit file (schema-valid), --json, --markdown, unwritable reports.
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <sys/wait.h>

#include <nlohmann/json.hpp>

#include "cli_runner.hpp"
#include "invalid_input_check.hpp"

namespace hexaglide {
namespace {

using test::contains;
using test::describe;
using test::run_cli;

const std::string kExamples = std::string(HEXAGLIDE_EXAMPLES_DIR) + "/check/";
const std::string kPass = kExamples + "prototype-budget.json";
const std::string kFail = kExamples + "prototype-0.1mm-budget.json";
const std::string kSchema = std::string(HEXAGLIDE_TEST_DATA_DIR) + "/jenkins-junit.xsd";

int xmllint_schema(const std::string& path) {
  const int status = std::system(("xmllint --noout --schema '" + kSchema + "' '" + path + "' 2>/dev/null").c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

// A small budget (4 poses, 60 samples) so that the failing and invalid cases run in a blink.
std::string small_budget(const std::string& limits, int samples = 60) {
  const std::string path = test::temp_path("budget.json");
  test::write_file(path, R"({"name": "small", "tolerances": {"bar_length_mm": 0.2, "axis_orientation_arcmin": 20},
    "workspace": {"grid": {"x_mm": {"min": -20, "max": 20, "step": 40}, "y_mm": {"min": -20, "max": 20, "step": 40},
                           "z_mm": {"min": 0, "max": 0}}},
    "workspace_origin": "home", "monte_carlo": {"samples_per_pose": )" + std::to_string(samples) + R"(},
    "limits": )" + limits + "}");
  return path;
}

TEST(CheckCommand, PrototypeBudgetPassesWithExitZeroAndASchemaValidReport) {
  const std::string report = test::temp_path("report.xml");
  const auto r = run_cli("check --budget " + kPass + " --preset paper-prototype --junit " + report);
  EXPECT_EQ(r.exit_code, 0) << describe(r);
  EXPECT_TRUE(contains(r.out, "paper-prototype: PASS")) << r.out;
  EXPECT_TRUE(contains(r.out, "All 1 candidates pass.")) << r.out;
  EXPECT_EQ(xmllint_schema(report), 0) << test::slurp(report);
  const std::string xml = test::slurp(report);
  EXPECT_TRUE(contains(xml, "failures=\"0\"")) << xml;
  EXPECT_FALSE(contains(xml, "<failure"));
}

TEST(CheckCommand, TenthOfAMillimetreBudgetFailsWithExitOneAndSaysByHowMuch) {
  const std::string report = test::temp_path("report.xml");
  const auto r = run_cli("check --budget " + kFail + " --geometry " + std::string(HEXAGLIDE_EXAMPLES_DIR) +
                         "/paper-prototype.geometry.json --junit " + report);
  EXPECT_EQ(r.exit_code, 1) << describe(r);
  EXPECT_TRUE(contains(r.out, ": FAIL")) << r.out;
  EXPECT_TRUE(contains(r.out, "limit <= 0.1 mm: broken by ")) << r.out;
  EXPECT_EQ(xmllint_schema(report), 0);
  const std::string xml = test::slurp(report);
  EXPECT_TRUE(contains(xml, "<failure type=\"limit_broken\"")) << xml;
  EXPECT_TRUE(contains(xml, "broken by")) << xml;
  EXPECT_TRUE(contains(xml, "(position ")) << xml;  // where in the workspace
}

TEST(CheckCommand, JsonAndMarkdown) {
  const std::string budget = small_budget(R"([{"name": "h", "quantity": "monte_carlo_horizontal_max", "max_mm": 0.1},
      {"name": "kappa", "quantity": "condition_number", "max": 1000}])");
  const auto j = run_cli("check --budget " + budget + " --preset paper-prototype --json");
  ASSERT_EQ(j.exit_code, 1) << describe(j);
  const nlohmann::json out = nlohmann::json::parse(j.out);
  EXPECT_FALSE(out["passed"].get<bool>());
  EXPECT_EQ(out["candidates"][0]["limits"].size(), 2u);
  EXPECT_FALSE(out["candidates"][0]["limits"][0]["passed"].get<bool>());
  EXPECT_TRUE(out["candidates"][0]["limits"][1]["passed"].get<bool>());
  const auto m = run_cli("check --budget " + budget + " --preset paper-prototype --preset paper-prototype --markdown");
  ASSERT_EQ(m.exit_code, 1) << describe(m);
  EXPECT_TRUE(contains(m.out, "| candidate | limit | measured | limit | margin | worst pose | result |")) << m.out;
  EXPECT_TRUE(contains(m.out, "**Failed**: 2 of 2 candidates")) << m.out;
  EXPECT_TRUE(contains(m.out, "**FAIL**")) << m.out;
}

TEST(CheckCommand, InvalidBudgetExitsTwoNamingFieldValueAndReason) {
  const std::string budget = small_budget(R"([{"name": "h", "quantity": "monte_carlo_horizontal_max", "max_mm": -1}])");
  const auto r = run_cli("check --budget " + budget + " --preset paper-prototype");
  EXPECT_EQ(r.exit_code, 2) << describe(r);
  EXPECT_TRUE(contains(r.err, "'/limits/0/max_mm'")) << r.err;
  EXPECT_TRUE(contains(r.err, "value: -1")) << r.err;
  EXPECT_TRUE(contains(r.err, "must not be negative")) << r.err;
  const std::string typo = small_budget(R"([{"name": "h", "quantity": "monte_carlo_horizontal", "max_mm": 1}])");
  const auto t = run_cli("check --budget " + typo + " --preset paper-prototype");
  EXPECT_EQ(t.exit_code, 2) << describe(t);
  EXPECT_TRUE(contains(t.err, "'/limits/0/quantity'")) << t.err;
  const auto notjson = run_cli("check --budget " + std::string(HEXAGLIDE_EXAMPLES_DIR) +
                               "/recordings/recording-a.csv --preset paper-prototype");
  EXPECT_EQ(notjson.exit_code, 2) << describe(notjson);
  EXPECT_TRUE(contains(notjson.err, "not valid JSON")) << notjson.err;
}

TEST(CheckCommand, TooFewSamplesForTheQuantileAreRefusedWithTheNeededCount) {
  const std::string budget = small_budget(
      R"([{"name": "h p99", "quantity": "monte_carlo_horizontal_quantile", "quantile": 0.99, "max_mm": 3}])", 100);
  const auto r = run_cli("check --budget " + budget + " --preset paper-prototype");
  EXPECT_EQ(r.exit_code, 2) << describe(r);
  EXPECT_TRUE(contains(r.err, "'/monte_carlo/samples_per_pose'")) << r.err;
  EXPECT_TRUE(contains(r.err, "at least 299 samples per pose")) << r.err;
}

TEST(CheckCommand, BadCandidateAndUsageExitTwo) {
  const std::string budget = small_budget(R"([{"name": "h", "quantity": "monte_carlo_horizontal_max", "max_mm": 5}])");
  const std::string geometry = test::temp_path("geometry.json");
  test::write_file(geometry, R"({"legs": []})");
  const auto g = run_cli("check --budget " + budget + " --geometry " + geometry);
  EXPECT_EQ(g.exit_code, 2) << describe(g);
  EXPECT_TRUE(contains(g.err, "invalid input at '/")) << g.err;
  EXPECT_EQ(run_cli("check --budget " + budget).exit_code, 2);
  EXPECT_EQ(run_cli("check --preset paper-prototype").exit_code, 2);
  EXPECT_EQ(run_cli("check --budget " + budget + " --preset nope").exit_code, 2);
  EXPECT_EQ(run_cli("check --budget " + budget + " --preset paper-prototype --json --markdown").exit_code, 2);
  const auto model = run_cli("check --budget " +
                             small_budget(R"([{"name": "m", "quantity": "predicted_accuracy", "max_mm": 0.05}])") +
                             " --preset paper-prototype");
  EXPECT_EQ(model.exit_code, 2) << describe(model);
  EXPECT_TRUE(contains(model.err, "'/limits/0/quantity'")) << model.err;
}

// A check that cannot run is not a verdict on the design: an internal error (here the machine out of
// memory: 169 poses x 100000 samples under a 100 MB address-space limit) exits 70, never 1, on one
// thread and on several (an exception on a worker thread reaches the caller, it does not abort).
TEST(CheckCommand, AnInternalErrorExitsSeventyNotOne) {
  for (const char* threads : {"1", "3"}) {
    SCOPED_TRACE(std::string("threads ") + threads);
    nlohmann::json budget = nlohmann::json::parse(test::slurp(kPass));
    budget["monte_carlo"]["samples_per_pose"] = 100000;
    budget["monte_carlo"]["threads"] = std::stoi(threads);
    const std::string path = test::temp_path("budget.json");
    test::write_file(path, budget.dump());
    const auto r = run_cli("check --budget " + path + " --preset paper-prototype", "ulimit -v 100000; ");
    EXPECT_EQ(r.exit_code, 70) << describe(r);
    EXPECT_TRUE(contains(r.err, "internal error")) << r.err;
  }
}

TEST(CheckCommand, PredictedAccuracyFromACalibratedModelFile) {
  const std::string budget = small_budget(R"([{"name": "m", "quantity": "predicted_accuracy", "max_mm": 0.05}])");
  const std::string model = test::temp_path("model.json");
  test::write_file(model, R"({"predicted_accuracy_mm": 0.031})");
  const auto pass = run_cli("check --budget " + budget + " --preset paper-prototype --model " + model);
  EXPECT_EQ(pass.exit_code, 0) << describe(pass);
  EXPECT_TRUE(contains(pass.out, "measured 0.031 mm")) << pass.out;
  test::write_file(model, R"({"predicted_accuracy_mm": 0.08})");
  EXPECT_EQ(run_cli("check --budget " + budget + " --preset paper-prototype --model " + model).exit_code, 1);
}

TEST(CheckCommand, PredictedAccuracyOfARecordingDiagnosedAgainstTheCandidate) {
  const std::string recording = std::string(HEXAGLIDE_EXAMPLES_DIR) + "/recordings/recording-c.csv";
  const auto pass = run_cli("check --budget " +
                            small_budget(R"([{"name": "m", "quantity": "predicted_accuracy", "max_mm": 0.05}])") +
                            " --preset paper-prototype --recording " + recording + " --json");
  ASSERT_EQ(pass.exit_code, 0) << describe(pass);
  const nlohmann::json out = nlohmann::json::parse(pass.out);
  const double measured = out["candidates"][0]["limits"][0]["measured"].get<double>();
  EXPECT_GT(measured, 0.0);
  EXPECT_LT(measured, 0.05);
  EXPECT_TRUE(contains(out["candidates"][0]["limits"][0]["detail"].get<std::string>(), "diagnosis of recording"));
  const auto fail = run_cli("check --budget " +
                            small_budget(R"([{"name": "m", "quantity": "predicted_accuracy", "max_mm": 0.0001}])") +
                            " --preset paper-prototype --recording " + recording);
  EXPECT_EQ(fail.exit_code, 1) << describe(fail);
}

TEST(CheckCommand, UnwritableReportFailsBeforeTheCheckWithExitTwo) {
  const std::string budget = small_budget(R"([{"name": "h", "quantity": "monte_carlo_horizontal_max", "max_mm": 5}])");
  const auto r = run_cli("check --budget " + budget + " --preset paper-prototype --junit /nonexistent-dir/report.xml");
  EXPECT_EQ(r.exit_code, 2) << describe(r);
  EXPECT_TRUE(contains(r.err, "cannot write the JUnit report '/nonexistent-dir/report.xml'")) << r.err;
  EXPECT_TRUE(contains(r.err, "running as uid")) << r.err;
  EXPECT_TRUE(r.out.empty()) << r.out;  // no check was run
}

}  // namespace
}  // namespace hexaglide
