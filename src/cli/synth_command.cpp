// `hexaglide synth`: a synthetic recording of a machine with hidden geometric errors and effects.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "arguments.hpp"
#include "commands.hpp"
#include "hexaglide/io/diagnosis_json.hpp"
#include "hexaglide/io/json_reader.hpp"
#include "hexaglide/io/recording_csv.hpp"
#include "hexaglide/io/recording_synthesis_json.hpp"
#include "hexaglide/study/paper_reference.hpp"
#include "hexaglide/diagnosis/recording_synthesis.hpp"
#include "hexaglide/units.hpp"

namespace hexaglide::cli {
namespace {

const char* kHelp =
    "usage: hexaglide synth --out FILE.csv [--truth FILE.json] [--effect NAME --legs L1,L2,... --size X]\n"
    "                       [--seed S] [--stops N] [--pattern random_stops|back_and_forth|grid]\n"
    "                       [--geometric-errors iso2768-f|none] [--joint-zero-tolerance-mm T]\n"
    "                       [--noise-mm S] [--rotation-noise-deg S] [--no-rotation] [--no-temperature]\n"
    "                       [--no-load] [--screw-lead-mm L] [--preset NAME | --geometry FILE]\n"
    "                       [--effect-spec FILE.json]\n"
    "\n"
    "Writes a recording (../shared/formats/recording.md) of a simulated machine: its geometry drawn\n"
    "from the tolerances (--geometric-errors iso2768-f, the default: bar length +-0.2 mm, axis\n"
    "position +-0.1 mm per coordinate, axis cone 20 arcmin; plus joint zeros +-T if given), the\n"
    "stops of the pattern commanded through the nominal IK (x, y within +-30 mm and z within +-40 mm\n"
    "of home, rotations within +-3 deg), the hidden effect acting on the real joints, and Gaussian\n"
    "measurement noise (--noise-mm 0.005 per coordinate, --rotation-noise-deg 0.00286 per angle).\n"
    "Columns: t_s, q1_mm..q6_mm, x_mm, y_mm, z_mm, rx_deg, ry_deg, rz_deg (unless --no-rotation),\n"
    "temp_C (a warm-up of about 4 K; unless --no-temperature), load_N (0..250 N downward on the\n"
    "platform per stop; unless --no-load). The CSV says nothing of what is hidden; --truth writes\n"
    "it apart (geometric errors, effect, legs, size, lead_periodic phases).\n"
    "\n"
    "--effect: backlash (--size: dead band, mm), lead_scale (lead scale error, mm/mm),\n"
    "  lead_periodic (amplitude, mm; period --screw-lead-mm, default 10; phases drawn per leg),\n"
    "  thermal_growth (mm per K of temperature rise; mm per hour without temperature),\n"
    "  compliance (mm of drive deflection per N of axial force), or none (the default).\n"
    "--legs: 1-based. --seed (default 1) fixes everything drawn; --stops default 1000.\n"
    "--effect-spec: effects composed of generic parts, at any site of the model, on top of --effect:\n"
    "  {\"concealed\": [{\"effect\": NAME, \"library\": false, \"site\": leg|all_legs|geometry|platform|\n"
    "  measurement, \"target\": ..., \"legs\": [1-based], \"size\": X, \"size_unit\", \"signal_family\",\n"
    "  \"constants\": {...}, \"factors\": [{\"signal\", \"form\", \"period\", \"phase_deg\" (or \"random\"),\n"
    "  \"time_constant\", \"threshold\", \"scale\", \"centre\"}]}]}: the value size * product of form(signal - centre)\n"
    "  moves the target (docs/diagnosis.md, \"Concealed effects\"). --truth then lists them with their site.\n"
    "--traces PREFIX also writes the raw traces of the same machine for `hexaglide recording assemble`:\n"
    "  PREFIX.joints.hal (halsampler -t, pins q1_mm..q6_mm[,load_N], --joint-rate-hz 1000),\n"
    "  PREFIX.measurements.csv (tracker, --instrument-rate-hz 100, its clock --clock-offset-s -37.25 and\n"
    "  --clock-drift-ppm 40 from the controller's), PREFIX.temperature.csv and PREFIX.traces.truth.json.\n";

std::vector<int> legs_from(const std::string& text) {
  std::vector<int> legs;
  std::stringstream in(text);
  std::string item;
  while (std::getline(in, item, ',')) {
    if (item.size() != 1 || item[0] < '1' || item[0] > '6') {
      throw UsageError{"--legs " + text + ": expected comma-separated legs from 1 to 6"};
    }
    legs.push_back(item[0] - '1');
  }
  if (legs.empty()) throw UsageError{"--legs " + text + ": expected at least one leg"};
  return legs;
}

double non_negative(const Arguments& args, const char* name, double fallback) {
  if (!args.has(name)) return fallback;
  const double v = args.get_numbers(name, 1)[0];
  if (v < 0.0) throw UsageError{std::string(name) + " " + args.get(name) + ": expected a number >= 0"};
  return v;
}

void write_file(const std::string& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary);
  out << text;
  if (!out) throw UsageError{"cannot write file '" + path + "'"};
}

}  // namespace

// --traces: the raw controller and instrument traces of the machine (synth_traces.cpp).
int synth_traces(const Arguments& args, const Geometry& nominal, const SynthesisOptions& options);

int synth_command(const std::vector<std::string>& raw) {
  const Arguments args(raw,
                       {"--out", "--truth", "--effect", "--legs", "--size", "--seed", "--stops", "--pattern",
                        "--geometric-errors", "--joint-zero-tolerance-mm", "--noise-mm", "--rotation-noise-deg",
                        "--screw-lead-mm", "--preset", "--geometry", "--effect-spec",
                        "--traces", "--joint-rate-hz", "--instrument-rate-hz", "--clock-offset-s", "--clock-drift-ppm"},
                       {"--no-rotation", "--no-temperature", "--no-load", "--help"});
  if (print_help_if_asked(args, kHelp)) return 0;
  if (!args.has("--out")) throw UsageError{"--out FILE.csv is required"};
  const Geometry nominal = load_geometry(args);
  SynthesisOptions o;
  o.seed = static_cast<std::uint64_t>(args.get_integer("--seed", 1, 0, 9007199254740992LL));
  o.stops = static_cast<int>(args.get_integer("--stops", 1000, 1, 1000000));
  o.pattern = trajectory_pattern_from_string(args.get("--pattern", "random_stops"), "--pattern");
  const std::string errors = args.get("--geometric-errors", "iso2768-f");
  if (errors == "iso2768-f") o.geometric_errors = paper_tolerances(StudySource::combined);
  else if (errors != "none") throw UsageError{"--geometric-errors " + errors + ": expected iso2768-f or none"};
  o.geometric_errors.joint_zero_offset_mm = non_negative(args, "--joint-zero-tolerance-mm", 0.0);
  o.position_noise_mm = non_negative(args, "--noise-mm", o.position_noise_mm);
  o.rotation_noise_rad = non_negative(args, "--rotation-noise-deg", o.rotation_noise_rad / kRadPerDeg) * kRadPerDeg;
  o.record_rotation = !args.has("--no-rotation");
  o.record_temperature = !args.has("--no-temperature");
  o.record_load = !args.has("--no-load");
  if (args.has("--screw-lead-mm")) o.screw_lead_mm = args.get_numbers("--screw-lead-mm", 1)[0];
  const std::string effect = args.get("--effect", "none");
  if (effect != "none") {
    const std::vector<std::string>& known = synthesized_library_effects();
    if (std::find(known.begin(), known.end(), effect) == known.end()) {
      throw UsageError{"--effect " + effect +
                       ": expected backlash, lead_scale, lead_periodic, thermal_growth, compliance or none"};
    }
    if (!args.has("--legs") || !args.has("--size")) throw UsageError{"--effect needs --legs and --size"};
    o.effects.push_back({effect, legs_from(args.get("--legs")), args.get_numbers("--size", 1)[0]});
  } else if (args.has("--legs") || args.has("--size")) {
    throw UsageError{"--legs and --size need --effect"};
  }
  if (args.has("--effect-spec")) {
    std::ifstream in(args.get("--effect-spec"), std::ios::binary);
    if (!in) throw UsageError{"cannot read file '" + args.get("--effect-spec") + "'"};
    std::stringstream text;
    text << in.rdbuf();
    o.concealed = io::concealed_effects_from_json(io::parse_json_text(text.str()));
  }
  if (args.has("--traces")) return synth_traces(args, nominal, o);  // raw traces (synth_traces.cpp)
  const SynthesizedRecording s = synthesize_recording(nominal, o);
  const std::string comment = "synthetic Hexaglide recording: hexaglide synth, " + nominal.name + ", seed " +
                              std::to_string(o.seed) + ", pattern " + to_string(o.pattern) + ", " +
                              std::to_string(o.stops) + " stops";
  write_file(args.get("--out"), io::recording_to_csv(s.recording, comment));
  if (args.has("--truth")) write_file(args.get("--truth"), io::synthesis_truth_document(s.truth).dump(2) + "\n");
  std::printf("wrote %d stops to %s%s\n", o.stops, args.get("--out").c_str(),
              args.has("--truth") ? (", truth to " + args.get("--truth")).c_str() : "");
  return 0;
}

}  // namespace hexaglide::cli
