// The result-size bounds of every job kind against the size of results actually written.
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "hexaglide/check/design_check.hpp"
#include "hexaglide/design/candidate_evaluation.hpp"
#include "hexaglide/diagnosis/diagnosis.hpp"
#include "hexaglide/io/json_reader.hpp"
#include "hexaglide/io/optimizer_json.hpp"
#include "hexaglide/io/result_size.hpp"
#include "hexaglide/motion/path_deviation.hpp"
#include "hexaglide/motion/workspace_maps.hpp"

namespace hexaglide::io {
namespace {

using nlohmann::json;

std::string slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

double written(const json& result) { return static_cast<double>(result.dump().size()); }

json grid(double half_mm, double step_mm) {
  return {{"grid",
           {{"x_mm", {{"min", -half_mm}, {"max", half_mm}, {"step", step_mm}}},
            {"y_mm", {{"min", -half_mm}, {"max", half_mm}, {"step", step_mm}}},
            {"z_mm", {{"min", 278.256}, {"max", 278.256}, {"step", 1}}}}}};
}

// The bound holds the written size and is not loose by more than `slack` (a bound 100 times
// the result would refuse requests the server could keep).
void expect_bound(const ResultSize& bound, double actual, double slack, const std::string& what) {
  EXPECT_GE(bound.bytes, actual) << what;
  EXPECT_LE(bound.bytes, slack * actual) << what << ": bound " << bound.bytes << " for " << actual << " bytes";
  EXPECT_FALSE(bound.pointer.empty()) << what;
}

TEST(ResultSize, StudyBoundHoldsTheWrittenResultAndGrowsWithThePoses) {
  for (const double step : {10.0, 2.5}) {
    const StudyRequest r = study_request_from_json({{"preset", "paper-prototype"},
                                                    {"tolerances", {{"bar_length_mm", 0.2}, {"axis_position_mm", 0.1}}},
                                                    {"samples_per_pose", 2},
                                                    {"workspace", grid(20, step)}});
    const StudyResult study = run_tolerance_study(r.geometry, r.workspace, r.options);
    const FirstOrderResult first = first_order_propagation(r.geometry, r.workspace, r.options.tolerances);
    const ResultSize bound = study_result_size(r);
    expect_bound(bound, written(study_result_to_json(r, study, &first)), step < 5 ? 3.0 : 6.0,
                 "study, " + std::to_string(r.workspace.poses.size()) + " poses");
    EXPECT_EQ(bound.pointer, "/workspace");
  }
}

TEST(ResultSize, EvaluationBoundHoldsEveryCandidateAndItsStudy) {
  const EvaluationRequest r = evaluation_request_from_json(
      {{"candidates", json::array({{{"preset", "paper-prototype"}, {"name", "a"}}, {{"preset", "paper-prototype"}}})},
       {"tolerances", {{"bar_length_mm", 0.2}}},
       {"samples_per_pose", 2},
       {"workspace", grid(20, 5)}});
  std::vector<CandidateEvaluation> evaluations;
  for (const Geometry& g : r.candidates) evaluations.push_back(evaluate_candidate(g, r.workspace, r.options));
  const ResultSize bound = evaluation_result_size(r);
  expect_bound(bound, written(evaluation_result_to_json(r, evaluations)), 4.0, "evaluation");
  EXPECT_EQ(bound.pointer, "/candidates");
}

TEST(ResultSize, MapBoundsHoldDeviationAndConditioningMaps) {
  for (const char* kind : {"deviation", "conditioning"}) {
    // 200 mm half width: the outer points fail (their failure entries are the larger ones)
    json body = {{"preset", "paper-prototype"}, {"kind", kind}, {"workspace", grid(200, 20)}};
    if (std::string(kind) == "deviation") body["steps"] = 5;
    const MapRequest r = map_request_from_json(body);
    json result;
    if (r.kind == MapKind::deviation) {
      const DeviationMap map = deviation_map(r.geometry, r.start, r.workspace, r.deviation);
      result = deviation_map_to_json(r, map);
      ASSERT_FALSE(result["by_blend"].empty());
      ASSERT_GT(result["by_blend"].begin().value()["failures"].size(), 0u) << "the case should include failures";
    } else {
      const ConditioningMap map = conditioning_map(r.geometry, r.workspace, r.conditioning);
      result = conditioning_map_to_json(r, map);
      ASSERT_GT(result["failures"].size(), 0u) << "the case should include failures";
    }
    const ResultSize bound = map_result_size(r);
    expect_bound(bound, written(result), 8.0, kind);
    EXPECT_EQ(bound.pointer, "/workspace");
  }
}

TEST(ResultSize, OptimizationBoundHoldsAShortSearch) {
  const OptimizationRequest r = optimization_request_from_json(
      {{"preset", "paper-prototype"},
       {"workspace", grid(10, 5)},
       {"search", {{"starts", 2}, {"max_evaluations", 300}}},
       {"study", {{"samples_per_pose", 2}}},
       {"pareto", {{"max_evaluations_per_point", 60}}}});
  const OptimizationResult result = optimize_geometry(r);
  const ResultSize bound = optimization_result_size(r);
  EXPECT_GE(bound.bytes, written(optimization_result_to_json(r, result)));
  // a full history (4096 points) is always allowed for: the bound stays under 2 MB here
  EXPECT_LE(bound.bytes, 2e6);
  // 1000 starts need their summaries (each at least its initial values: names and numbers)
  OptimizationRequest many = r;
  many.search.starts = 1000;
  EXPECT_EQ(optimization_result_size(many).pointer, "/search/starts");
  EXPECT_GT(optimization_result_size(many).bytes, bound.bytes + 998 * 500.0);
}

TEST(ResultSize, DiagnosisBoundHoldsTheExampleRecording) {
  const std::string csv = slurp(std::string(HEXAGLIDE_EXAMPLES_DIR) + "/recordings/recording-c.csv");
  ASSERT_FALSE(csv.empty());
  const DiagnosisRequest r = diagnosis_request_from_json({{"preset", "paper-prototype"}, {"recording_csv", csv}});
  const Diagnosis d = diagnose(r.recording, r.nominal, r.options);
  const ResultSize bound = diagnosis_result_size(r);
  expect_bound(bound, written(diagnosis_to_json(d, r.nominal)), 10.0, "diagnosis");
  EXPECT_EQ(bound.pointer, "/recording_csv");
  // the per-stop part: 20,000 stops (the recording's limit) stay under the server's 64 MB default
  DiagnosisRequest big = r;
  big.recording.stops.resize(20000, r.recording.stops.front());
  EXPECT_LT(diagnosis_result_size(big).bytes, 64.0 * (1 << 20));
  EXPECT_GT(diagnosis_result_size(big).bytes, 30 * diagnosis_result_size(r).bytes / 2);
}

TEST(ResultSize, CheckBoundHoldsEveryCandidateAndLimit) {
  json body = {{"budget", parse_json_text(slurp(std::string(HEXAGLIDE_EXAMPLES_DIR) + "/check/prototype-budget.json"))},
               {"candidates", json::array({{{"preset", "paper-prototype"}}, {{"preset", "paper-prototype"}, {"name", "b"}}})}};
  const CheckRequest r = check_request_from_json(body);
  std::vector<CandidateCheck> checks;
  for (size_t k = 0; k < r.candidates.size(); ++k) {
    checks.push_back(check_candidate(r.names[k], r.candidates[k], r.budget, r.predicted));
  }
  const ResultSize bound = check_result_size(r);
  expect_bound(bound, written(check_result_to_json(r.budget, checks)), 8.0, "check");
  EXPECT_EQ(bound.pointer, "/candidates");
}

}  // namespace
}  // namespace hexaglide::io
