// `hexaglide recording assemble`: a controller trace and an instrument trace joined into a recording.
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "arguments.hpp"
#include "commands.hpp"
#include "hexaglide/diagnosis/trace_assembly.hpp"
#include "hexaglide/invalid_input.hpp"
#include "hexaglide/io/recording_csv.hpp"
#include "hexaglide/io/trace_assembly_json.hpp"
#include "hexaglide/io/trace_csv.hpp"

namespace hexaglide::cli {
namespace {

const char* kHelp =
    "usage: hexaglide recording assemble --joints FILE --measurements FILE --out FILE.csv [--report FILE.json]\n"
    "          [--format auto|halsampler|csv] [--period-s 0.001] [--columns q1_mm,...,q6_mm[,NAME|-]...]\n"
    "          [--joint-columns ROLE=NAME,...] [--joint-time-scale-s S]\n"
    "          [--measurement-columns ROLE=NAME,...] [--measurement-time-scale-s S] [--min-quality Q]\n"
    "          [--covariates FILE] [--covariates-clock joints|measurements]\n"
    "          [--still-tolerance-mm 0.002] [--min-dwell-s 1] [--clock offset_and_drift|offset|shared]\n"
    "          [--max-clock-offset-s S] [--min-settle-s S] [--settle-band-sigma 5] [--end-guard-s S]\n"
    "          [--min-samples 5] [--min-valid-fraction 0.5] [--max-spread-mm S] [--max-creep-mm S] [--json]\n"
    "\n"
    "Joins the controller's joint trace and the instrument's pose trace (each on its own clock) into a\n"
    "recording of one row per stop (docs/recording-assembly.md):\n"
    "  --joints: LinuxCNC halsampler output (one line per sample, pins in the order of --columns, with or\n"
    "    without -t sample numbers; time = sample number x --period-s) or a CSV with a header (t_s,\n"
    "    q1_mm..q6_mm; --joint-columns maps them to other names, e.g. t_s=time,q1_mm=joint0; other\n"
    "    columns are channels averaged per stop, e.g. load_N). --format auto tells them apart.\n"
    "  --measurements: a tracker CSV: t_s, x_mm, y_mm, z_mm, optional rx_deg, ry_deg, rz_deg, quality\n"
    "    (bad below --min-quality, default 0.5), valid (0 = bad); empty or nan cells mark a dropout.\n"
    "  --covariates: a log with t_s and columns such as temp_C, on the joints' clock unless\n"
    "    --covariates-clock measurements; interpolated at each stop.\n"
    "A stop: every joint within +-still-tolerance-mm for at least --min-dwell-s. The clocks are aligned on\n"
    "the motion onsets (controller = offset + (1 + drift) x instrument); each stop's measurement is the\n"
    "mean of the valid samples after settling; stops with dropouts, too few samples, or a spread or\n"
    "creep beyond the thresholds (default: relative to the typical stop) are rejected with the reason.\n"
    "--out: the recording CSV (t_s, q, pose, dwell_s, n_samples, *_sd_*, covariates); --report: JSON\n"
    "of what was done. Exit code 2 with file, line and reason for bad input.\n";

std::string read_text(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InvalidInput(path, "", std::string("cannot read the file: ") + std::strerror(errno));
  std::ostringstream s;
  s << in.rdbuf();
  if (in.bad()) throw InvalidInput(path, "", "cannot read the file");
  return s.str();
}

void write_text(const std::string& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary);
  out << text;
  if (!out) throw UsageError{"cannot write file '" + path + "'"};
}

double number(const Arguments& args, const char* name, double fallback) {
  return args.has(name) ? args.get_numbers(name, 1)[0] : fallback;
}

int assemble(const std::vector<std::string>& raw) {
  const Arguments args(raw,
                       {"--joints", "--measurements", "--out", "--report", "--format", "--period-s", "--columns",
                        "--joint-columns", "--joint-time-scale-s", "--measurement-columns",
                        "--measurement-time-scale-s", "--min-quality", "--covariates", "--covariates-clock",
                        "--still-tolerance-mm", "--min-dwell-s", "--clock", "--max-clock-offset-s", "--min-settle-s",
                        "--settle-band-sigma", "--end-guard-s", "--min-samples", "--min-valid-fraction",
                        "--max-spread-mm", "--max-creep-mm"},
                       {"--json", "--help"});
  if (print_help_if_asked(args, kHelp)) return 0;
  for (const char* required : {"--joints", "--measurements", "--out"}) {
    if (!args.has(required)) throw UsageError{std::string(required) + " FILE is required"};
  }
  io::HalsamplerLayout hal;
  hal.period_s = number(args, "--period-s", hal.period_s);
  if (args.has("--columns")) hal.columns = io::column_list_from_string(args.get("--columns"));
  io::CsvLayout csv;
  if (args.has("--joint-columns")) csv.columns = io::column_mapping_from_string(args.get("--joint-columns"), "--joint-columns");
  csv.time_scale_s = number(args, "--joint-time-scale-s", 1.0);
  io::InstrumentLayout inst;
  if (args.has("--measurement-columns")) {
    inst.columns = io::column_mapping_from_string(args.get("--measurement-columns"), "--measurement-columns");
  }
  inst.time_scale_s = number(args, "--measurement-time-scale-s", 1.0);
  inst.min_quality = number(args, "--min-quality", inst.min_quality);
  AssemblyOptions o;
  o.still_tolerance_mm = number(args, "--still-tolerance-mm", o.still_tolerance_mm);
  o.min_dwell_s = number(args, "--min-dwell-s", o.min_dwell_s);
  if (args.has("--clock")) o.clock = clock_model_from_string(args.get("--clock"), "--clock");
  o.max_clock_offset_s = number(args, "--max-clock-offset-s", o.max_clock_offset_s);
  o.min_settle_s = number(args, "--min-settle-s", o.min_settle_s);
  o.settle_band_sigma = number(args, "--settle-band-sigma", o.settle_band_sigma);
  o.end_guard_s = number(args, "--end-guard-s", o.end_guard_s);
  o.min_samples = static_cast<int>(args.get_integer("--min-samples", o.min_samples, 2, 1000000));
  o.min_valid_fraction = number(args, "--min-valid-fraction", o.min_valid_fraction);
  o.max_spread_mm = number(args, "--max-spread-mm", o.max_spread_mm);
  o.max_creep_mm = number(args, "--max-creep-mm", o.max_creep_mm);
  validate_assembly_options(o);
  const std::string covariates_clock = args.get("--covariates-clock", "joints");
  if (covariates_clock != "joints" && covariates_clock != "measurements") {
    throw UsageError{"--covariates-clock " + covariates_clock + ": expected joints or measurements"};
  }

  const std::string joints_path = args.get("--joints"), measurements_path = args.get("--measurements");
  const JointTrace joints =
      io::joint_trace_from_text(read_text(joints_path), joints_path,
                                io::joint_trace_format_from_string(args.get("--format", "auto"), "--format"), hal, csv);
  const InstrumentTrace measurements =
      io::instrument_trace_from_csv(read_text(measurements_path), measurements_path, inst);
  std::vector<CovariateLog> logs;
  if (args.has("--covariates")) {
    logs.push_back(io::covariate_log_from_csv(read_text(args.get("--covariates")), args.get("--covariates"),
                                              covariates_clock == "measurements"));
  }
  const AssembledRecording a = assemble_recording(joints, measurements, logs, o);
  const AssemblyReport& r = a.report;
  const std::string comment = "assembled by hexaglide recording assemble from " + joints_path + " and " +
                              measurements_path + ": " + std::to_string(r.accepted) + " of " +
                              std::to_string(r.stops.size()) + " stops";
  write_text(args.get("--out"), io::recording_to_csv(a.recording, comment));
  const nlohmann::json report = io::assembly_report_to_json(r);
  if (args.has("--report")) write_text(args.get("--report"), report.dump(2) + "\n");
  if (args.has("--json")) {
    std::printf("%s\n", io::assembly_report_to_json(r, false).dump(2).c_str());
    return 0;
  }
  std::printf("joints: %s, %d samples every %.6g s; measurements: %s, %d samples every %.6g s (%d marked bad)\n",
              joints_path.c_str(), r.joint_samples, r.joint_period_s, measurements_path.c_str(), r.instrument_samples,
              r.instrument_period_s, r.instrument_bad_samples);
  std::printf("stops: %zu found, %d accepted, %d rejected\n", r.stops.size(), r.accepted, r.rejected);
  for (const AssembledStop& s : r.stops) {
    if (!s.accepted) std::printf("  stop %d (%.3f .. %.3f s): %s\n", s.index + 1, s.start_s, s.end_s, s.reason.c_str());
  }
  std::printf("clock (%s): controller = %.6f s (+- %.6f) + (1 + %.3f ppm (+- %.3f)) x instrument; %d onsets used "
              "(%d rejected), residual %.3f ms%s\n",
              to_string(r.clock.model), r.clock.offset_s, r.clock.offset_sigma_s, r.clock.drift * 1e6,
              r.clock.drift_sigma * 1e6, r.clock.onsets_used, r.clock.onsets_rejected, r.clock.residual_rms_s * 1e3,
              r.clock.ambiguous ? " (AMBIGUOUS: another alignment matched almost as many onsets)" : "");
  std::printf("settling: median %.3f s, max %.3f s; per-stop spread (noise) %.4f mm per coordinate\n",
              r.settle_median_s, r.settle_max_s, r.instrument_noise_mm);
  std::printf("wrote %d stops to %s%s\n", r.accepted, args.get("--out").c_str(),
              args.has("--report") ? (", report to " + args.get("--report")).c_str() : "");
  return 0;
}

}  // namespace

int recording_command(const std::vector<std::string>& args) {
  if (args.empty() || args[0] == "--help") {
    std::fputs(kHelp, args.empty() ? stderr : stdout);
    return args.empty() ? 2 : 0;
  }
  if (args[0] != "assemble") throw UsageError{"unknown recording subcommand '" + args[0] + "'; known: assemble"};
  return assemble(std::vector<std::string>(args.begin() + 1, args.end()));
}

}  // namespace hexaglide::cli
