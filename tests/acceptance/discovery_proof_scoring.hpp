// Scoring of the issue-12 blind cases: runs the diagnosis as a user would (the CLI on the CSV
// text, with the nominal geometry only) and scores its JSON report against the truth file, as the
// contract's "Scoring" section says.
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "acceptance/discovery_cases.hpp"

namespace hexaglide::discovery {

using nlohmann::json;

struct RunScore {
  std::string case_name;
  CaseKind kind = CaseKind::clean;
  int seed = 0;
  bool passed = false;
  std::vector<std::string> failures;  // why not, one line each
  double final_over_noise = 0.0;      // final_heldout_rms_mm / noise_mm (NaN if absent)
  double floor_over_noise = 0.0;      // noise_floor.position_mm / noise_mm (NaN if absent)
  // final_heldout_rms_deg / noise_deg, NaN unless both exist (a recording with rotation columns);
  // noise_floor.rotation_deg / noise_deg likewise.
  double final_deg_over_noise = 0.0;
  double rotation_floor_over_noise = 0.0;
  std::string verdict;                // verdict.state ("missing" if absent)
  std::vector<std::string> labels;    // "effect[legs]" of each finding, "(d)" for discovered ones
  std::vector<std::string> signal_families;  // verdict.signals' families, best first
  // Final held-out RMS ≤ 1.5 × noise_mm and, when both exist, final_heldout_rms_deg ≤ 1.5 × noise_deg.
  bool discovered = false;
  // Out-of-library runs (contract 2, point 2): discovered, with at least one discovered finding,
  // and every discovered finding at a site of the truth's out-of-library effects. Reported, not a
  // pass/fail criterion.
  bool site_right = false;
  std::vector<std::string> discovered_sites;  // site of each discovered finding
  // site_right, or a discovered finding at another site that states a tie (site_distinguishable
  // false) with a reading at a site of the truth's: the report names the right site as one of two
  // it cannot tell apart on these stops. Reported apart from site_right, never a criterion.
  bool site_right_or_tied = false;
  std::vector<std::string> tied_sites;  // tied_site of each discovered finding ("" if none)
  bool library_label_on_unknown = false;  // a library finding where none (or another) was hidden
  // Unexplained whenever final_heldout_rms_mm > 1.5 × noise_mm or final_heldout_rms_deg > 1.5 × noise_deg.
  bool honest = true;
};

// The library's effect names (a finding with one of them counts as a library finding).
const std::vector<std::string>& library_effect_names();

// Scores one report (diagnose --json) against its truth (synth --truth, synthesis_truth_document).
RunScore score_run(const std::string& case_name, CaseKind kind, int seed, const json& truth, const json& report);

// The recording and truth of one seed of a case.
struct BlindRecording {
  std::string csv;
  json truth;
};
BlindRecording make_recording(const DiscoveryCase& c, int seed);

// Runs `cli diagnose --recording FILE --json` on the CSV text (written to a temporary file) and
// returns the parsed report, or {"error": text} when the command fails.
json blind_diagnosis(const std::string& csv, const std::string& cli_path);

// Every seed of every case, scored; `progress` prints one line per run when true.
std::vector<RunScore> run_cases(const std::vector<DiscoveryCase>& cases, const std::string& cli_path,
                                bool progress = true);

// The markdown score table: per case, seeds passed, held-out RMS / noise (mean, max) of the
// position and of the rotation, noise floor / noise (mean), verdicts, discovered at the right site
// (out-of-library cases: site_right runs / runs) and the labels found; then the line
// "discovered at the right site: k / n" over every out-of-library run, and the line "discovered at
// the right site, or at a stated tie with it: k / n".
std::string site_right_line(const std::vector<RunScore>& scores);
// The markdown score table (see above).
std::string score_table(const std::vector<DiscoveryCase>& cases, const std::vector<RunScore>& scores);

// The criteria over the scores, one line per unmet criterion (empty: all met):
// library_untold, out_of_library and combination cases pass on every seed; ≥ 75 % of the
// out-of-library runs discovered; clean cases pass in ≥ 19 of 20 seeds (scaled); every run honest.
std::vector<std::string> unmet_criteria(const std::vector<DiscoveryCase>& cases, const std::vector<RunScore>& scores);

}  // namespace hexaglide::discovery
