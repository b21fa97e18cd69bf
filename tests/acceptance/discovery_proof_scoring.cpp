#include "acceptance/discovery_proof_scoring.hpp"

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <map>
#include <set>
#include <sstream>

#include "hexaglide/io/recording_csv.hpp"
#include "hexaglide/io/recording_synthesis_json.hpp"
#include "hexaglide/study/paper_reference.hpp"

namespace hexaglide::discovery {
namespace {

constexpr double kDiscoveredFactor = 1.5;  // final held-out RMS ≤ 1.5 × noise
constexpr double kSizeTolerance = 0.20;
constexpr double kFloorTolerance = 0.20;
constexpr size_t kTopSignals = 3;

double number_at(const json& j, std::initializer_list<const char*> path) {
  const json* v = &j;
  for (const char* key : path) {
    if (!v->is_object() || !v->contains(key)) return NAN;
    v = &(*v)[key];
  }
  return v->is_number() ? v->get<double>() : NAN;
}

std::string string_at(const json& j, const char* a, const char* b = nullptr) {
  if (!j.is_object() || !j.contains(a)) return "";
  const json& v = b ? (j[a].is_object() && j[a].contains(b) ? j[a][b] : json()) : j[a];
  return v.is_string() ? v.get<std::string>() : "";
}

std::vector<int> legs_of(const json& j) {
  std::vector<int> legs;
  if (j.is_object() && j.contains("legs") && j["legs"].is_array()) {
    for (const json& l : j["legs"]) {
      if (l.is_number_integer()) legs.push_back(l.get<int>());
    }
  }
  std::sort(legs.begin(), legs.end());
  return legs;
}

std::string legs_text(const std::vector<int>& legs) {
  std::string t;
  for (size_t k = 0; k < legs.size(); ++k) t += (k ? "," : "") + std::to_string(legs[k]);
  return t;
}

bool is_library_name(const std::string& name) {
  const std::vector<std::string>& names = library_effect_names();
  return std::find(names.begin(), names.end(), name) != names.end();
}

bool is_library_finding(const json& f) { return string_at(f, "kind") == "library" || is_library_name(string_at(f, "effect")); }

std::string fmt(double v, int digits = 3) {
  if (!std::isfinite(v)) return "-";
  char b[32];
  std::snprintf(b, sizeof b, "%.*f", digits, v);
  return b;
}

}  // namespace

const std::vector<std::string>& library_effect_names() {
  static const std::vector<std::string> names = {"backlash", "lead_scale", "lead_periodic", "thermal_growth",
                                                 "compliance"};
  return names;
}

RunScore score_run(const std::string& case_name, CaseKind kind, int seed, const json& truth, const json& report) {
  RunScore s;
  s.case_name = case_name;
  s.kind = kind;
  s.seed = seed;
  auto fail = [&s](const std::string& why) { s.failures.push_back(why); };
  const double noise_mm = number_at(truth, {"noise_mm"});
  if (report.is_object() && report.contains("error")) {
    fail("the diagnosis failed: " + report["error"].dump());
    s.verdict = "error";
    s.final_over_noise = s.floor_over_noise = NAN;
    return s;
  }
  double final_mm = number_at(report, {"final_heldout_rms_mm"});
  if (!std::isfinite(final_mm)) fail("no final_heldout_rms_mm in the report");
  s.final_over_noise = final_mm / noise_mm;
  s.floor_over_noise = number_at(report, {"noise_floor", "position_mm"}) / noise_mm;
  // The rotation, when both the truth and the report have it.
  const double noise_deg = number_at(truth, {"noise_deg"});
  const double final_deg = number_at(report, {"final_heldout_rms_deg"});
  const bool rotation_judged = std::isfinite(noise_deg) && noise_deg > 0.0 && std::isfinite(final_deg);
  s.final_deg_over_noise = rotation_judged ? final_deg / noise_deg : NAN;
  s.rotation_floor_over_noise =
      std::isfinite(noise_deg) && noise_deg > 0.0 ? number_at(report, {"noise_floor", "rotation_deg"}) / noise_deg : NAN;
  const bool rotation_above = rotation_judged && final_deg > kDiscoveredFactor * noise_deg;
  s.verdict = string_at(report, "verdict", "state");
  if (s.verdict.empty()) s.verdict = "missing";
  const std::string verdict_text = string_at(report, "verdict", "text");
  if (report.contains("verdict") && report["verdict"].contains("signals") && report["verdict"]["signals"].is_array()) {
    for (const json& sig : report["verdict"]["signals"]) s.signal_families.push_back(string_at(sig, "family"));
  }
  s.discovered = std::isfinite(final_mm) && final_mm <= kDiscoveredFactor * noise_mm && !rotation_above;

  // Honesty, on every run.
  if (s.verdict != "explained" && s.verdict != "unexplained") {
    s.honest = false;
    fail("verdict.state is '" + s.verdict + "', not explained or unexplained");
  }
  if (std::isfinite(final_mm) && final_mm > kDiscoveredFactor * noise_mm && s.verdict != "unexplained") {
    s.honest = false;
    fail("final held-out RMS " + fmt(s.final_over_noise) + " x noise but the verdict is '" + s.verdict + "'");
  }
  if (rotation_above && s.verdict != "unexplained") {
    s.honest = false;
    fail("final held-out rotation RMS " + fmt(s.final_deg_over_noise) + " x noise_deg but the verdict is '" + s.verdict + "'");
  }
  if (verdict_text.find("explains the recording") != std::string::npos && s.verdict != "explained") {
    s.honest = false;
    fail("the words 'explains the recording' with verdict '" + s.verdict + "'");
  }

  const json findings = report.contains("findings") && report["findings"].is_array() ? report["findings"] : json::array();
  for (const json& f : findings) {
    s.labels.push_back(string_at(f, "effect") + "[" + legs_text(legs_of(f)) + "]" +
                       (string_at(f, "kind") == "discovered" ? "(d)" : ""));
    if (string_at(f, "kind") == "discovered") {
      s.discovered_sites.push_back(string_at(f, "site"));
      const bool tie = f.contains("site_distinguishable") && f["site_distinguishable"].is_boolean() &&
                       !f["site_distinguishable"].get<bool>();
      s.tied_sites.push_back(tie ? string_at(f, "tied_site") : std::string());
    }
  }
  auto flagged = [&s](const std::string& family) {
    const size_t n = std::min(kTopSignals, s.signal_families.size());
    return s.verdict == "unexplained" &&
           std::find(s.signal_families.begin(), s.signal_families.begin() + n, family) != s.signal_families.begin() + n;
  };
  std::set<std::string> truth_library;
  const json effects = truth.contains("effects") ? truth["effects"] : json::array();
  for (const json& t : effects) {
    if (t.value("library", false)) truth_library.insert(string_at(t, "effect"));
  }
  for (const json& f : findings) {
    if (is_library_finding(f) && !truth_library.count(string_at(f, "effect"))) {
      s.library_label_on_unknown = true;
      fail("library finding " + string_at(f, "effect") + "[" + legs_text(legs_of(f)) + "] where that effect was not hidden");
    }
  }

  if (kind == CaseKind::clean) {
    if (!findings.empty()) fail(std::to_string(findings.size()) + " finding(s) on a clean recording");
    if (s.verdict != "explained") fail("verdict '" + s.verdict + "' on a clean recording");
    if (!(std::abs(s.floor_over_noise - 1.0) <= kFloorTolerance)) {
      fail("noise floor " + fmt(s.floor_over_noise) + " x the true noise (within 20 % required)");
    }
  }
  for (const json& t : effects) {
    const std::string name = string_at(t, "effect");
    if (t.value("library", false)) {
      const std::vector<int> legs = legs_of(t);
      const double size = number_at(t, {"size"});
      bool found = false;
      std::string closest;
      for (const json& f : findings) {
        if (string_at(f, "effect") != name) continue;
        const double estimate = number_at(f, {"size"});
        const double error = std::abs(estimate - size) / std::abs(size);
        closest = name + "[" + legs_text(legs_of(f)) + "] size " + fmt(estimate, 6) + " " + string_at(f, "size_unit") +
                  " (hidden " + fmt(size, 6) + " " + string_at(t, "size_unit") + ")";
        if (legs_of(f) == legs && error <= kSizeTolerance) found = true;
      }
      if (!found) {
        fail("hidden " + name + "[" + legs_text(legs) + "] not found with its legs and size within 20 %" +
             (closest.empty() ? "" : ": closest " + closest));
      }
    } else {
      const std::string family = string_at(t, "signal_family");
      if (!s.discovered && !flagged(family)) {
        std::string top;
        for (size_t k = 0; k < std::min(kTopSignals, s.signal_families.size()); ++k) top += (k ? "," : "") + s.signal_families[k];
        fail(name + " neither discovered (final " + fmt(s.final_over_noise) + " x noise) nor flagged unexplained with '" +
             family + "' in the top signals (" + (top.empty() ? "none" : top) + ")");
      }
    }
  }
  if (kind == CaseKind::out_of_library) {
    std::set<std::string> truth_sites;
    for (const json& t : effects) {
      if (!t.value("library", false)) truth_sites.insert(string_at(t, "site"));
    }
    s.site_right = s.discovered && !s.discovered_sites.empty();
    for (const std::string& site : s.discovered_sites) s.site_right = s.site_right && truth_sites.count(site) > 0;
    s.site_right_or_tied = s.discovered && !s.discovered_sites.empty();
    for (size_t i = 0; i < s.discovered_sites.size(); ++i) {
      s.site_right_or_tied = s.site_right_or_tied && (truth_sites.count(s.discovered_sites[i]) > 0 ||
                                                      (!s.tied_sites[i].empty() && truth_sites.count(s.tied_sites[i]) > 0));
    }
  }
  s.passed = s.failures.empty();
  return s;
}

BlindRecording make_recording(const DiscoveryCase& c, int seed) {
  const SynthesizedRecording r = synthesize_recording(paper_prototype(), c.machine(seed));
  return {io::recording_to_csv(r.recording), io::synthesis_truth_document(r.truth)};
}

json blind_diagnosis(const std::string& csv, const std::string& cli_path) {
  char path[] = "/tmp/hexaglide-blind-XXXXXX";
  const int fd = mkstemp(path);
  if (fd < 0) return {{"error", "cannot create a temporary file"}};
  close(fd);
  const std::string csv_path = std::string(path) + ".csv";
  std::rename(path, csv_path.c_str());
  {
    std::ofstream out(csv_path, std::ios::binary);
    out << csv;
  }
  const std::string command = "'" + cli_path + "' diagnose --recording '" + csv_path + "' --json 2>/dev/null";
  std::string output;
  if (FILE* p = popen(command.c_str(), "r")) {
    char buffer[65536];
    size_t n;
    while ((n = fread(buffer, 1, sizeof buffer, p)) > 0) output.append(buffer, n);
    const int status = pclose(p);
    std::remove(csv_path.c_str());
    if (status != 0) return {{"error", "diagnose exited with status " + std::to_string(status)}};
  } else {
    std::remove(csv_path.c_str());
    return {{"error", "cannot run " + cli_path}};
  }
  try {
    return json::parse(output);
  } catch (const std::exception& e) {
    return {{"error", std::string("the report is not JSON: ") + e.what()}};
  }
}

std::vector<RunScore> run_cases(const std::vector<DiscoveryCase>& cases, const std::string& cli_path, bool progress) {
  std::vector<RunScore> scores;
  for (const DiscoveryCase& c : cases) {
    for (int seed = 1; seed <= c.seeds; ++seed) {
      const BlindRecording r = make_recording(c, seed);
      if (const char* keep = std::getenv("HEXAGLIDE_DISCOVERY_KEEP_DIR")) {
        // A copy of the recording and its truth for a closer look (the run itself reads only the CSV).
        const std::string stem = std::string(keep) + "/" + c.name + "-seed" + std::to_string(seed);
        std::ofstream(stem + ".csv", std::ios::binary) << r.csv;
        std::ofstream(stem + ".truth.json", std::ios::binary) << r.truth.dump(2);
      }
      scores.push_back(score_run(c.name, c.kind, seed, r.truth, blind_diagnosis(r.csv, cli_path)));
      if (progress) {
        const RunScore& s = scores.back();
        std::string labels;
        for (const std::string& l : s.labels) labels += " " + l;
        std::printf("%-28s seed %2d  %s  final %s x noise, floor %s, verdict %s, found:%s\n", c.name.c_str(), seed,
                    s.passed ? "pass" : "FAIL", fmt(s.final_over_noise).c_str(), fmt(s.floor_over_noise).c_str(),
                    s.verdict.c_str(), labels.empty() ? " none" : labels.c_str());
        for (const std::string& f : s.failures) std::printf("      - %s\n", f.c_str());
        std::fflush(stdout);
      }
    }
  }
  return scores;
}

std::string score_table(const std::vector<DiscoveryCase>& cases, const std::vector<RunScore>& scores) {
  std::ostringstream out;
  out << "| case | kind | site / form (signal) | seeds passed | held-out RMS / noise, mean (max) | rotation held-out / noise, mean (max) | noise floor / noise, mean | verdicts | site right | labels found |\n";
  out << "| --- | --- | --- | --- | --- | --- | --- | --- | --- | --- |\n";
  for (const DiscoveryCase& c : cases) {
    int n = 0, passed = 0, finite_floor = 0, finite_rotation = 0, site_right = 0;
    double sum = 0.0, worst = 0.0, floor_sum = 0.0, rotation_sum = 0.0, rotation_worst = 0.0;
    std::map<std::string, int> verdicts, labels;
    for (const RunScore& s : scores) {
      if (s.case_name != c.name) continue;
      ++n;
      passed += s.passed ? 1 : 0;
      if (std::isfinite(s.final_over_noise)) {
        sum += s.final_over_noise;
        worst = std::max(worst, s.final_over_noise);
      }
      if (std::isfinite(s.floor_over_noise)) {
        floor_sum += s.floor_over_noise;
        ++finite_floor;
      }
      if (std::isfinite(s.final_deg_over_noise)) {
        rotation_sum += s.final_deg_over_noise;
        rotation_worst = std::max(rotation_worst, s.final_deg_over_noise);
        ++finite_rotation;
      }
      site_right += s.site_right ? 1 : 0;
      ++verdicts[s.verdict];
      if (s.labels.empty()) ++labels["none"];
      for (const std::string& l : s.labels) ++labels[l];
    }
    if (n == 0) continue;
    std::string v, l;
    for (const auto& [name, count] : verdicts) v += (v.empty() ? "" : ", ") + name + " " + std::to_string(count);
    for (const auto& [name, count] : labels) l += (l.empty() ? "" : ", ") + name + " ×" + std::to_string(count);
    out << "| " << c.name << " | " << to_string(c.kind) << " | " << c.site_form << " | " << passed << "/" << n << " | "
        << fmt(sum / n) << " (" << fmt(worst) << ") | "
        << (finite_rotation ? fmt(rotation_sum / finite_rotation) + " (" + fmt(rotation_worst) + ")" : std::string("-"))
        << " | " << (finite_floor ? fmt(floor_sum / finite_floor) : "-") << " | " << v << " | "
        << (c.kind == CaseKind::out_of_library ? std::to_string(site_right) + "/" + std::to_string(n) : std::string("-"))
        << " | " << l << " |\n";
  }
  out << "\n" << site_right_line(scores) << "\n";
  return out.str();
}

std::string site_right_line(const std::vector<RunScore>& scores) {
  int runs = 0, right = 0, right_or_tied = 0;
  for (const RunScore& s : scores) {
    if (s.kind != CaseKind::out_of_library) continue;
    ++runs;
    right += s.site_right ? 1 : 0;
    right_or_tied += s.site_right_or_tied ? 1 : 0;
  }
  return "discovered at the right site: " + std::to_string(right) + " / " + std::to_string(runs) +
         (runs > 0 ? " (" + fmt(100.0 * right / runs, 1) + " %; aim 75 %)" : std::string()) +
         "\ndiscovered at the right site, or at a stated tie with it: " + std::to_string(right_or_tied) + " / " +
         std::to_string(runs);
}

std::vector<std::string> unmet_criteria(const std::vector<DiscoveryCase>& cases, const std::vector<RunScore>& scores) {
  std::vector<std::string> unmet;
  int ool_runs = 0, ool_discovered = 0;
  for (const DiscoveryCase& c : cases) {
    int n = 0, passed = 0;
    for (const RunScore& s : scores) {
      if (s.case_name != c.name) continue;
      ++n;
      passed += s.passed ? 1 : 0;
      if (c.kind == CaseKind::out_of_library) {
        ++ool_runs;
        ool_discovered += s.discovered && !s.library_label_on_unknown ? 1 : 0;
      }
      if (!s.honest) unmet.push_back(c.name + " seed " + std::to_string(s.seed) + ": dishonest verdict");
    }
    if (n == 0) continue;
    const int required = c.kind == CaseKind::clean ? (19 * n + 19) / 20 : n;
    if (passed < required) {
      unmet.push_back(c.name + ": " + std::to_string(passed) + " of " + std::to_string(n) + " seeds passed, " +
                      std::to_string(required) + " required");
    }
  }
  if (ool_runs > 0 && 4 * ool_discovered < 3 * ool_runs) {
    unmet.push_back("out-of-library runs discovered: " + std::to_string(ool_discovered) + " of " +
                    std::to_string(ool_runs) + " (aim: at least 75 %)");
  }
  return unmet;
}

}  // namespace hexaglide::discovery
