// `hexaglide diagnose`: a recording against the simulation — residuals, calibration, missing physics.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <nlohmann/json.hpp>

#include "arguments.hpp"
#include "commands.hpp"
#include "hexaglide/diagnosis/diagnosis.hpp"
#include "hexaglide/io/diagnosis_json.hpp"
#include "hexaglide/io/recording_csv.hpp"
#include "hexaglide/units.hpp"

namespace hexaglide::cli {
namespace {

const char* kHelp =
    "usage: hexaglide diagnose --recording FILE.csv [--preset paper-prototype | --geometry FILE] [--json]\n"
    "                          [--heldout-fraction F] [--screw-lead-mm L] [--measurement-noise-mm S]\n"
    "                          [--save-model FILE.json]\n"
    "                          [--threads N]\n"
    "\n"
    "Compares a recording (../shared/formats/recording.md: commanded joints and measured poses, in\n"
    "execution order) with the simulation of the nominal geometry, given nothing else:\n"
    "  1. baseline: FK of the commanded joints; residual per component, per leg (through J_q_x), its\n"
    "     correlation with time, joints, direction of travel, travel since reversal, screw phase and\n"
    "     covariates, and a map over the workspace;\n"
    "  2. geometric calibration of bar lengths, axis positions and tilts, platform joints and joint\n"
    "     zeros over the directions the data can separate (the others are listed, not fitted);\n"
    "  3. missing physics: backlash, lead_scale, lead_periodic, thermal_growth (temp_C or time),\n"
    "     compliance (load_N), selected forward and kept only if the held-out stops (the last\n"
    "     --heldout-fraction, default 0.3) and the information criterion (BIC) both say so;\n"
    "  4. the findings: effect, legs, parameters with 1-sigma uncertainty, evidence, physics, and the\n"
    "     held-out RMS per coordinate of the nominal, geometry-only and final models.\n"
    "--json prints the report as JSON; --save-model writes the calibrated model (geometry, joint\n"
    "zeros, effects) as JSON for commanding corrected joints. --screw-lead-mm: the lead\n"
    "lead_periodic repeats with (default 10). --threads 0 (default 1) uses all cores; results do\n"
    "not depend on it. --measurement-noise-mm: the instrument's 1-sigma noise per coordinate (else\n"
    "estimated from repeated stops or from differences between neighbouring stops). The verdict says\n"
    "the model explains the recording only when the held-out RMS is within 1.25 times the noise\n"
    "floor and no signal predicts what remains; otherwise it reports the unexplained residual.\n"
    "Exit code 2 with line and column for a malformed recording.\n";

double um(double mm) { return 1000.0 * mm; }

void print_analysis(const char* title, const ResidualAnalysis& a, bool rotation) {
  std::printf("%s\n", title);
  std::printf("   position RMS %.4f mm per coordinate, largest |dp| %.4f mm over %d stops\n",
              a.statistics.position_rms_mm, a.statistics.position_max_mm, a.statistics.stops);
  std::printf("   RMS  x %.4f  y %.4f  z %.4f mm", a.statistics.rms[0], a.statistics.rms[1], a.statistics.rms[2]);
  if (rotation) {
    std::printf("   rx %.5f  ry %.5f  rz %.5f deg", a.statistics.rms[3] * kDegPerRad, a.statistics.rms[4] * kDegPerRad,
                a.statistics.rms[5] * kDegPerRad);
  }
  std::printf("\n");
  bool any_joint = false;
  for (bool v : a.joint_residual_valid) any_joint = any_joint || v;
  if (any_joint) {
    std::printf("   equivalent joint error RMS (J_q_x):");
    for (int i = 0; i < kLegCount; ++i) std::printf("  leg %d %.1f", i + 1, um(a.leg_rms_mm[i]));
    std::printf(" um\n");
    std::vector<SignalCorrelation> c = a.correlations;
    std::sort(c.begin(), c.end(), [](const SignalCorrelation& x, const SignalCorrelation& y) {
      return std::abs(x.correlation) > std::abs(y.correlation);
    });
    std::printf("   strongest signals:");
    for (size_t k = 0; k < std::min<size_t>(4, c.size()); ++k) {
      std::printf("%s leg %d ~ %s (r = %.2f)", k ? "," : "", c[k].leg + 1, c[k].signal.c_str(), c[k].correlation);
    }
    std::printf("\n");
  }
}

void print_structure(const char* title, const ResidualStructure& s) {
  const std::vector<StructureTest> significant = s.significant();
  if (significant.empty()) {
    std::printf("%s none (%d tests, threshold -log10 p > %.1f)\n", title, s.test_count, s.threshold_score);
    return;
  }
  std::printf("%s\n", title);
  for (size_t k = 0; k < std::min<size_t>(5, significant.size()); ++k) {
    const StructureTest& t = significant[k];
    std::printf("     %s ~ %s (%s): -log10 p = %.1f, effect size %.2f\n", t.series.c_str(), t.signal.c_str(),
                t.family.c_str(), t.score, t.effect_size);
  }
}

void print_map(const ResidualMap& m) {
  std::printf("   residual map (RMS um per coordinate; rows y, columns x; '.' no stops):\n");
  std::printf("   %9s", "y \\ x");
  for (int ix = 0; ix < m.nx; ++ix) std::printf(" %7.1f", m.cells[ix].x_mm);
  std::printf("\n");
  for (int iy = m.ny - 1; iy >= 0; --iy) {
    std::printf("   %9.1f", m.cells[iy * m.nx].y_mm);
    for (int ix = 0; ix < m.nx; ++ix) {
      const WorkspaceMapCell& c = m.cells[iy * m.nx + ix];
      if (c.stops == 0) std::printf(" %7s", ".");
      else std::printf(" %7.1f", um(c.position_rms_mm));
    }
    std::printf("\n");
  }
}

void print_report(const std::string& path, const Geometry& nominal, const Recording& rec, const Diagnosis& d) {
  std::printf("Recording %s: %d stops (%d training, %d held out, in time order)%s", path.c_str(), d.stops,
              d.training_stops, d.heldout_stops, d.rotation_measured ? ", rotation measured" : ", position only");
  if (!rec.covariates.empty()) {
    std::printf(", covariates");
    for (const Covariate& c : rec.covariates) std::printf(" %s", c.name.c_str());
  }
  std::printf("\nNominal geometry: %s\n\n", nominal.name.c_str());
  print_analysis("1. Baseline: nominal geometry at the commanded joints", d.baseline, d.rotation_measured);
  print_map(d.baseline.map);

  const Identifiability& id = d.identifiability;
  std::printf("\n2. Geometric calibration: %d of %d parameters identifiable (condition number %.3g, "
              "observability index %.3g)\n",
              id.identifiable_count, id.parameter_count, id.condition_number, id.observability_index);
  for (const ParameterCombination& c : id.unidentifiable) {
    std::printf("   not separable (moves no measurement, not fitted): %s\n", c.description.c_str());
  }
  std::vector<int> order(param::count);
  for (int i = 0; i < param::count; ++i) order[i] = i;
  const ParameterVector scales = geometric_parameter_scales();
  std::sort(order.begin(), order.end(), [&](int a, int b) {
    return std::abs(d.model.geometry_delta[a] / scales[a]) > std::abs(d.model.geometry_delta[b] / scales[b]);
  });
  std::printf("   largest deviations from nominal (relative to their tolerance):\n");
  for (int k = 0; k < 6; ++k) {
    const int i = order[k];
    std::printf("     leg %d %-22s %+.5f +- %.5f\n", geometric_parameter_leg(i) + 1, geometric_parameter_name(i).c_str(),
                d.model.geometry_delta[i], d.geometry_std[i]);
  }
  print_analysis("   after geometric calibration:", d.geometry, d.rotation_measured);

  std::printf("   noise floor: %s\n", d.noise_floor.text.c_str());
  print_structure("   structure left after geometric calibration:", d.geometry_structure);

  std::printf("\n3. Missing physics:");
  if (d.findings.empty()) std::printf(" none kept.\n");
  else std::printf("\n");
  for (const EffectFinding& f : d.findings) {
    std::printf("   %s", f.effect.c_str());
    if (!f.legs.empty()) {
      std::printf(" on leg%s", f.legs.size() > 1 ? "s" : "");
      for (size_t l = 0; l < f.legs.size(); ++l) std::printf("%s %d", l ? "," : "", f.legs[l] + 1);
    }
    std::printf(" (%s, site %s)\n     formula: %s\n", f.library ? "library" : "discovered", to_string(f.site),
                f.formula.c_str());
    for (const NamedValue& c : f.constants) std::printf("     constant: %s %.6g +- %.2g\n", c.name.c_str(), c.value, c.uncertainty);
    for (size_t l = 0; l < f.parameters.size(); ++l) {
      if (l < f.legs.size()) std::printf("     leg %d:", f.legs[l] + 1);
      else std::printf("     coefficients:");
      for (const NamedValue& v : f.parameters[l]) std::printf("  %s %.6g +- %.2g", v.name.c_str(), v.value, v.uncertainty);
      std::printf("\n");
    }
    std::printf("     evidence: %s\n     physics: %s\n", f.evidence.c_str(), f.physics.c_str());
    std::printf("     runner-up: %s (%s)\n", f.runner_up.c_str(), f.runner_up_evidence.c_str());
    if (!f.site_distinguishable) {
      std::printf("     site: not distinguishable in this recording (%s or %s: this reading does not predict the "
                  "held-out stops significantly better than the other)\n", to_string(f.site), to_string(f.tied_site));
    }
    if (!f.implausibility.empty()) std::printf("     IMPLAUSIBLE: %s\n", f.implausibility.c_str());
    if (!f.common_effect_note.empty()) std::printf("     note: %s\n", f.common_effect_note.c_str());
  }
  std::printf("   selection:\n");
  for (const SelectionStep& s : d.selection) {
    std::printf("     %s %s\n", s.accepted ? "kept   " : "stopped", s.reason.c_str());
  }
  for (const std::string& s : d.skipped_effects) std::printf("     not applicable: %s\n", s.c_str());
  print_analysis("   after geometry and effects:", d.final_model, d.rotation_measured);
  print_structure("   structure left in the final residual:", d.final_structure);

  std::printf("\n4. Held-out RMS per coordinate (last %d stops, fitted without them):\n", d.heldout_stops);
  std::printf("   nominal %.4f mm   geometry %.4f mm   final %.4f mm\n", d.heldout_rms_mm.nominal,
              d.heldout_rms_mm.geometry, d.heldout_rms_mm.final_model);
  if (d.rotation_measured) {
    std::printf("   rotation: nominal %.5f deg   geometry %.5f deg   final %.5f deg per component\n",
                d.heldout_rms_deg.nominal, d.heldout_rms_deg.geometry, d.heldout_rms_deg.final_model);
  }
  std::printf("   the calibrated model predicts an accuracy of %.4f mm per coordinate\n", d.predicted_accuracy_mm);
  std::printf("\n5. Verdict: %s\n   %s\n", d.verdict.explained ? "explained" : "unexplained residual",
              d.verdict.text.c_str());
}

}  // namespace

int diagnose_command(const std::vector<std::string>& raw) {
  const Arguments args(raw,
                       {"--recording", "--preset", "--geometry", "--heldout-fraction", "--screw-lead-mm",
                        "--save-model", "--threads", "--measurement-noise-mm"},
                       {"--json", "--help"});
  if (print_help_if_asked(args, kHelp)) return 0;
  if (!args.has("--recording")) throw UsageError{"--recording FILE.csv is required"};
  const Geometry nominal = load_geometry(args);
  const std::string path = args.get("--recording");
  const Recording recording = io::recording_from_csv(read_file(path));
  DiagnosisOptions options;
  if (args.has("--heldout-fraction")) options.heldout_fraction = args.get_numbers("--heldout-fraction", 1)[0];
  if (args.has("--screw-lead-mm")) options.screw_lead_mm = args.get_numbers("--screw-lead-mm", 1)[0];
  if (args.has("--measurement-noise-mm")) {
    options.measurement_noise_mm = args.get_numbers("--measurement-noise-mm", 1)[0];
  }
  options.calibration.threads = threads_option(args, 1);
  const Diagnosis d = diagnose(recording, nominal, options);
  if (args.has("--save-model")) {
    std::ofstream out(args.get("--save-model"), std::ios::binary);
    out << io::calibrated_model_to_json(d, nominal).dump(2) << "\n";
    if (!out) throw UsageError{"cannot write file '" + args.get("--save-model") + "'"};
  }
  if (args.has("--json")) std::puts(io::diagnosis_to_json(d, nominal).dump(2).c_str());
  else print_report(path, nominal, recording, d);
  return 0;
}

}  // namespace hexaglide::cli
