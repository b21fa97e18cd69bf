// `hexaglide check`: candidate geometries against an accuracy budget, as a CI gate (exit 0 pass, 1 broken, 2 bad
// input, 70 an internal error: main.cpp).
#include <cerrno>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <memory>
#include <nlohmann/json.hpp>
#include <unistd.h>

#include "arguments.hpp"
#include "commands.hpp"
#include "hexaglide/check/design_check.hpp"
#include "hexaglide/diagnosis/diagnosis.hpp"
#include "hexaglide/io/check_json.hpp"
#include "hexaglide/io/check_report.hpp"
#include "hexaglide/io/geometry_json.hpp"
#include "hexaglide/io/json_reader.hpp"
#include "hexaglide/io/recording_csv.hpp"

namespace hexaglide::cli {
namespace {

const char* kHelp =
    "usage: hexaglide check --budget FILE (--geometry FILE [--geometry FILE ...] | --preset NAME ...)\n"
    "                       [--junit FILE] [--json | --markdown] [--model FILE.json | --recording FILE.csv]\n"
    "\n"
    "Checks every candidate geometry against an accuracy budget (docs/check.md; schema AccuracyBudget\n"
    "in api/openapi.yaml): Monte Carlo horizontal and vertical deviation (max and quantiles), rotation,\n"
    "first-order worst-case bounds and amplification, condition number, reachability, stroke margin,\n"
    "ball-joint angles and bar clearance over the budget's workspace, and optionally the predicted\n"
    "accuracy of a calibrated model (--model, from hexaglide diagnose --save-model) or of a recording\n"
    "diagnosed against each candidate (--recording).\n"
    "\n"
    "Prints one line per candidate and limit (measured value, limit, margin, worst pose); --json prints\n"
    "the result as JSON instead, --markdown a table for a merge-request comment. --junit FILE also\n"
    "writes JUnit XML: one test case per candidate and limit, a failure giving the measured value, the\n"
    "limit, by how much it is broken and where in the workspace. Report files are opened before the\n"
    "check runs, so an unwritable path fails at once.\n"
    "\n"
    "Exit code: 0 every candidate meets every limit, 1 a limit is broken (or not measurable, e.g. an\n"
    "unreachable pose), 2 bad input (the budget's field as a JSON pointer, its value and the reason;\n"
    "a file that cannot be read or written), 70 the check could not run (an internal error: a bug, or\n"
    "the machine out of memory).\n";

// Opens a report file for writing now, so that a read-only mount fails before the check runs.
std::unique_ptr<std::ofstream> open_report(const std::string& path, const char* what) {
  auto out = std::make_unique<std::ofstream>(path, std::ios::binary | std::ios::trunc);
  if (!*out) {
    const int error = errno;
    throw UsageError{std::string("cannot write the ") + what + " '" + path + "': " + std::strerror(error) +
                     " (running as uid " + std::to_string(::getuid()) + ", gid " + std::to_string(::getgid()) +
                     "; make the directory writable for this user, e.g. docker run --user \"$(id -u):$(id -g)\")"};
  }
  return out;
}

}  // namespace

int check_command(const std::vector<std::string>& raw) {
  std::string budget_path, junit_path, model_path, recording_path;
  std::vector<std::string> geometry_paths, presets;
  bool json_out = false, markdown_out = false;
  for (size_t i = 0; i < raw.size(); ++i) {
    const std::string& a = raw[i];
    auto value = [&]() -> std::string {
      if (i + 1 >= raw.size()) throw UsageError{"option " + a + " needs a value"};
      return raw[++i];
    };
    if (a == "--help" || a == "-h") {
      std::fputs(kHelp, stdout);
      return 0;
    }
    if (a == "--budget") budget_path = value();
    else if (a == "--geometry") geometry_paths.push_back(value());
    else if (a == "--preset") presets.push_back(value());
    else if (a == "--junit") junit_path = value();
    else if (a == "--model") model_path = value();
    else if (a == "--recording") recording_path = value();
    else if (a == "--json") json_out = true;
    else if (a == "--markdown") markdown_out = true;
    else throw UsageError{"unknown option '" + a + "'"};
  }
  if (budget_path.empty()) throw UsageError{"--budget FILE is required"};
  if (geometry_paths.empty() && presets.empty()) throw UsageError{"give --geometry FILE or --preset NAME (one or more)"};
  if (json_out && markdown_out) throw UsageError{"give --json or --markdown, not both"};
  if (!model_path.empty() && !recording_path.empty()) throw UsageError{"give --model or --recording, not both"};

  const AccuracyBudget budget = io::accuracy_budget_from_json(io::parse_json_text(read_file(budget_path)));
  std::vector<std::string> names;
  std::vector<Geometry> candidates;
  for (const std::string& path : geometry_paths) {
    candidates.push_back(io::geometry_from_json(io::parse_json_text(read_file(path))));
    names.push_back(candidates.back().name.empty() ? path : candidates.back().name + " (" + path + ")");
  }
  for (const std::string& preset : presets) {
    candidates.push_back(preset_geometry(preset));
    names.push_back(preset);
  }
  std::optional<PredictedAccuracy> model;
  if (!model_path.empty()) {
    model = io::predicted_accuracy_from_model_json(io::parse_json_text(read_file(model_path)), "model " + model_path);
  }
  std::optional<Recording> recording;
  if (!recording_path.empty()) recording = io::recording_from_csv(read_file(recording_path));
  require_predicted_accuracy(budget, model.has_value() || recording.has_value());
  std::unique_ptr<std::ofstream> junit;
  if (!junit_path.empty()) junit = open_report(junit_path, "JUnit report");

  std::vector<CandidateCheck> checks;
  std::vector<double> seconds;
  for (size_t k = 0; k < candidates.size(); ++k) {
    const auto start = std::chrono::steady_clock::now();
    std::optional<PredictedAccuracy> predicted = model;
    if (recording) {
      const Diagnosis d = diagnose(*recording, candidates[k], DiagnosisOptions{});
      predicted = PredictedAccuracy{d.predicted_accuracy_mm, "diagnosis of recording " + recording_path};
    }
    checks.push_back(check_candidate(names[k], candidates[k], budget, predicted));
    seconds.push_back(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
  }
  if (junit) {
    *junit << io::check_junit_xml(budget, checks, seconds);
    junit->close();
    if (!*junit) throw UsageError{"writing the JUnit report '" + junit_path + "' failed"};
  }
  if (json_out) std::puts(io::check_result_to_json(budget, checks).dump(2).c_str());
  else if (markdown_out) std::fputs(io::check_markdown(budget, checks).c_str(), stdout);
  else std::fputs(io::check_text(budget, checks).c_str(), stdout);
  for (const CandidateCheck& c : checks) {
    if (!c.passed()) return 1;
  }
  return 0;
}

}  // namespace hexaglide::cli
