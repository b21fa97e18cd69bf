// check: candidate geometries against an accuracy budget (the CLI's calls), reports as text.
#include <chrono>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "bindings.hpp"
#include "hexaglide/check/design_check.hpp"
#include "hexaglide/diagnosis/diagnosis.hpp"
#include "hexaglide/io/check_json.hpp"
#include "hexaglide/io/check_report.hpp"
#include "hexaglide/io/json_reader.hpp"

namespace hexaglide::python {

namespace {

struct CheckRun {
  AccuracyBudget budget;
  std::vector<CandidateCheck> checks;
  std::vector<double> seconds;
};

}  // namespace

void register_check(py::module_& m) {
  py::class_<CheckRun, std::shared_ptr<CheckRun>>(
      m, "CheckResult",
      "Candidate geometries checked against an accuracy budget (`hexaglide check`): per candidate and\n"
      "limit the measured value (the limit's unit), the margin and the verdict.")
      .def_property_readonly("passed", [](const CheckRun& r) {
        for (const CandidateCheck& c : r.checks) {
          if (!c.passed()) return false;
        }
        return true;
      }, "True when every candidate passes every limit (the CLI's exit code 0).")
      .def_property_readonly("cancelled", [](const CheckRun& r) {
        for (const CandidateCheck& c : r.checks) {
          if (c.cancelled) return true;
        }
        return false;
      })
      .def_property_readonly("candidates", [](const CheckRun& r) {
        return to_python(io::check_result_to_json(r.budget, r.checks)["candidates"]);
      }, "[{'name', 'passed', 'failed_limits', 'unreachable_poses', 'limits': [{'name', 'quantity', 'unit',\n"
         "'limit', 'measured', 'margin', 'passed', 'where', 'pose', ...}]}] as in to_json().")
      .def("to_json", [](const CheckRun& r) { return io::check_result_to_json(r.budget, r.checks).dump(2); },
           "The check JSON, as `hexaglide check --json` prints it.")
      .def("to_dict", [](const CheckRun& r) { return to_python(io::check_result_to_json(r.budget, r.checks)); })
      .def("markdown", [](const CheckRun& r) { return io::check_markdown(r.budget, r.checks); },
           "The summary table for a merge-request comment, as `hexaglide check --markdown` prints it.")
      .def("text", [](const CheckRun& r) { return io::check_text(r.budget, r.checks); },
           "The plain-text report `hexaglide check` prints.")
      .def("junit_xml", [](const CheckRun& r) { return io::check_junit_xml(r.budget, r.checks, r.seconds); },
           "JUnit XML (one test case per candidate and limit), as `--junit FILE` writes it (times differ).");

  m.def(
      "_check",
      [](const std::string& budget_text, const std::vector<std::pair<std::string, PyGeometry>>& candidates,
         const py::object& model_text, const std::string& model_source, const py::object& recording,
         const std::string& recording_source, const py::object& progress) {
        auto run = std::make_shared<CheckRun>();
        run->budget = io::accuracy_budget_from_json(io::parse_json_text(budget_text));
        std::optional<PredictedAccuracy> model;
        if (!model_text.is_none()) {
          model = io::predicted_accuracy_from_model_json(io::parse_json_text(model_text.cast<std::string>()),
                                                         model_source);
        }
        std::shared_ptr<const Recording> rec;
        if (!recording.is_none()) rec = recording.cast<PyRecording>().recording;
        require_predicted_accuracy(run->budget, model.has_value() || rec != nullptr);
        ProgressBridge bridge(progress);
        {
          py::gil_scoped_release release;
          for (size_t k = 0; k < candidates.size(); ++k) {
            const auto start = std::chrono::steady_clock::now();
            const Geometry& g = *candidates[k].second.geometry;
            std::optional<PredictedAccuracy> predicted = model;
            if (rec) {
              const Diagnosis d = diagnose(*rec, g, DiagnosisOptions{});
              predicted = PredictedAccuracy{d.predicted_accuracy_mm, recording_source};
            }
            const int index = static_cast<int>(k), count = static_cast<int>(candidates.size());
            run->checks.push_back(check_candidate(candidates[k].first, g, run->budget, predicted,
                                                  [&bridge, index, count](double fraction, const std::string& stage) {
                                                    return bridge(index, count, fraction, stage);
                                                  }));
            run->seconds.push_back(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
            if (run->checks.back().cancelled) break;
          }
        }
        bridge.rethrow_if_failed();
        return run;
      },
      py::arg("budget_text"), py::arg("candidates"), py::arg("model_text"), py::arg("model_source"),
      py::arg("recording"), py::arg("recording_source"), py::arg("progress"));
}

}  // namespace hexaglide::python
