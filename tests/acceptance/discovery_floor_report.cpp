// The noise floor and the verdict's signals over the burned and DEV blind cases (issue 12, round 3;
// not run by ctest, not built by default; tuned-on data, never blind):
//   build/tests/discovery_floor_report [dev] [sealed] [sealed2]   (default: all three sets)
//   HEXAGLIDE_DISCOVERY_CASES=substr narrows to the cases whose name contains substr;
//   HEXAGLIDE_FLOOR_VERBOSE=1 prints each run's noise-floor and verdict text;
//   HEXAGLIDE_CLI=path diagnoses with another build's CLI (e.g. main's, for a before/after).
// Per run: noise floor / true noise (position, rotation), the verdict, its first three signal
// families and the truth's; per case and set: floor / noise mean and max, clean seeds within 20 %,
// honest verdicts, and for unexplained runs whether a truth family is among the first three signals.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <set>
#include <string>
#include <vector>

#include "acceptance/discovery_proof_scoring.hpp"
#include "acceptance/discovery_sealed2_cases.hpp"
#include "acceptance/discovery_sealed_cases.hpp"

using namespace hexaglide::discovery;

namespace {

struct Tally {
  int runs = 0, honest = 0, clean = 0, clean_within = 0, unexplained = 0, named = 0;
  double floor_sum = 0.0, floor_max = 0.0, rot_sum = 0.0, rot_max = 0.0;
  int rot_n = 0;
  void add(const RunScore& s, bool named_right, bool clean_run) {
    ++runs;
    honest += s.honest ? 1 : 0;
    floor_sum += s.floor_over_noise;
    floor_max = std::max(floor_max, s.floor_over_noise);
    if (std::isfinite(s.rotation_floor_over_noise)) {
      rot_sum += s.rotation_floor_over_noise;
      rot_max = std::max(rot_max, s.rotation_floor_over_noise);
      ++rot_n;
    }
    if (clean_run) {
      ++clean;
      clean_within += std::abs(s.floor_over_noise - 1.0) <= 0.2 ? 1 : 0;
    }
    if (s.verdict == "unexplained") {
      ++unexplained;
      named += named_right ? 1 : 0;
    }
  }
  std::string row() const {
    char b[256];
    std::snprintf(b, sizeof b, "%.3f (%.3f) | %.3f (%.3f) | %s | %d/%d | %d/%d", floor_sum / std::max(1, runs), floor_max,
                  rot_n ? rot_sum / rot_n : NAN, rot_n ? rot_max : NAN,
                  clean ? (std::to_string(clean_within) + "/" + std::to_string(clean)).c_str() : "-", honest, runs, named,
                  unexplained);
    return b;
  }
};

}  // namespace

int main(int argc, char** argv) {
  std::vector<std::pair<std::string, const std::vector<DiscoveryCase>*>> sets;
  bool any = false;
  for (int a = 1; a < argc; ++a) {
    const std::string s = argv[a];
    if (s == "dev") sets.push_back({"DEV", &dev_cases()});
    else if (s == "sealed") sets.push_back({"SEALED", &sealed_cases()});
    else if (s == "sealed2") sets.push_back({"SEALED2", &sealed2_cases()});
    else {
      std::fprintf(stderr, "unknown set '%s' (dev, sealed, sealed2)\n", s.c_str());
      return 2;
    }
    any = true;
  }
  if (!any) sets = {{"DEV", &dev_cases()}, {"SEALED", &sealed_cases()}, {"SEALED2", &sealed2_cases()}};
  const char* filter = std::getenv("HEXAGLIDE_DISCOVERY_CASES");
  const char* cli_override = std::getenv("HEXAGLIDE_CLI");
  const std::string cli = cli_override && *cli_override ? cli_override : HEXAGLIDE_CLI_PATH;
  std::vector<std::string> rows;
  for (const auto& [set_name, cases] : sets) {
    Tally set_tally;
    for (const DiscoveryCase& c : *cases) {
      if (filter && *filter && c.name.find(filter) == std::string::npos) continue;
      Tally t;
      for (int seed = 1; seed <= c.seeds; ++seed) {
        const BlindRecording r = make_recording(c, seed);
        const json report = blind_diagnosis(r.csv, cli);
        const RunScore s = score_run(c.name, c.kind, seed, r.truth, report);
        std::set<std::string> truth_families;
        if (r.truth.contains("effects")) {
          for (const json& e : r.truth["effects"]) truth_families.insert(e.value("signal_family", ""));
        }
        std::string top;
        bool named = false;
        for (size_t k = 0; k < std::min<size_t>(3, s.signal_families.size()); ++k) {
          top += (k ? "," : "") + s.signal_families[k];
          named = named || truth_families.count(s.signal_families[k]) > 0;
        }
        std::string truth;
        for (const std::string& f : truth_families) truth += (truth.empty() ? "" : ",") + f;
        std::printf("%-8s %-28s seed %2d  floor %.3f  rot floor %.3f  final %.3f  rot final %.3f  %-11s top [%s] truth [%s]%s\n",
                    set_name.c_str(), c.name.c_str(), seed, s.floor_over_noise, s.rotation_floor_over_noise,
                    s.final_over_noise, s.final_deg_over_noise, s.verdict.c_str(), top.c_str(), truth.c_str(),
                    s.verdict == "unexplained" ? (named ? "  named" : "  NOT named") : "");
        if (std::getenv("HEXAGLIDE_FLOOR_VERBOSE") && report.contains("noise_floor")) {
          std::printf("      %s\n", report["noise_floor"].value("text", "").c_str());
          if (report.contains("verdict")) std::printf("      %s\n", report["verdict"].value("text", "").c_str());
        }
        std::fflush(stdout);
        t.add(s, named, c.kind == CaseKind::clean);
        set_tally.add(s, named, c.kind == CaseKind::clean);
      }
      rows.push_back("| " + set_name + " | " + c.name + " | " + t.row() + " |");
    }
    rows.push_back("| " + set_name + " | **all** | " + set_tally.row() + " |");
  }
  std::printf("\n| set | case | floor / noise, mean (max) | rotation floor / noise, mean (max) | clean within 20 %% | honest | unexplained: truth family in first 3 signals |\n");
  std::printf("| --- | --- | --- | --- | --- | --- | --- |\n");
  for (const std::string& r : rows) std::printf("%s\n", r.c_str());
  return 0;
}
