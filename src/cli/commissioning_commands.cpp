// `hexaglide plan`, `hexaglide register`, `hexaglide compensate`: commissioning a built machine.
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "arguments.hpp"
#include "commands.hpp"
#include "hexaglide/commissioning/calibration_plan.hpp"
#include "hexaglide/commissioning/compensation.hpp"
#include "hexaglide/commissioning/instrument_registration.hpp"
#include "hexaglide/io/commissioning_json.hpp"
#include "hexaglide/io/controller_exports.hpp"
#include "hexaglide/io/geometry_json.hpp"
#include "hexaglide/io/json_reader.hpp"
#include "hexaglide/io/recording_csv.hpp"
#include "hexaglide/units.hpp"

namespace hexaglide::cli {
namespace {

using hexaglide::kRadPerDeg;

const char* kPlanHelp =
    "usage: hexaglide plan [--stops N | --target-accuracy-mm A [--max-stops M]] [--instrument position|pose]\n"
    "                      [--noise-mm S] [--rotation-noise-deg S] [--effects backlash,lead_scale,...]\n"
    "                      [--half-range-xy-mm X] [--half-range-z-mm Z] [--half-range-rotation-deg R]\n"
    "                      [--candidates C] [--reference-every K] [--seed S] [--request FILE.json]\n"
    "                      [--preset NAME | --geometry FILE] [--out PROGRAM.csv] [--json]\n"
    "\n"
    "Chooses N stops from candidate poses (reachable within the joint strokes) by D-optimal design on\n"
    "the scaled identification Jacobian (greedy, then Fedorov exchange) and orders them so that the\n"
    "planned effects are identifiable (both approach directions per joint, reference stops at home\n"
    "spread in time for backlash and thermal_growth). Reports the observability indices (O1,\n"
    "condition number, minimum singular value, noise amplification index), the predicted 1-sigma of\n"
    "every parameter and the predicted position accuracy after calibration (RMS per coordinate over\n"
    "the candidates); with --target-accuracy-mm, the smallest N reaching it. --out writes the move\n"
    "program (commanded joints) as CSV. --request reads the JSON form (docs/commissioning.md).\n";

const char* kRegisterHelp =
    "usage: hexaglide register --tracker FILE.csv --out BASE.csv [--json] [--no-geometry]\n"
    "                          [--loss huber|cauchy] [--reject-sigma K] [--reflector-guess-mm X,Y,Z]\n"
    "                          [--preset NAME | --geometry FILE]\n"
    "\n"
    "Reads a tracker recording (reflector<k>_x_mm.. columns in the tracker frame, docs/commissioning.md),\n"
    "fits the tracker-to-base transform and the reflector offsets on the platform jointly with the\n"
    "geometric parameters (robust loss; measurements beyond --reject-sigma robust sigma are rejected\n"
    "and listed), and writes the base-frame recording of the platform origin for `hexaglide diagnose`.\n";

const char* kCompensateHelp =
    "usage: hexaglide compensate --model MODEL.json [--pose X,Y,Z [--rotation-deg RX,RY,RZ] | --poses FILE.csv]\n"
    "                            [--direction 1|-1] [--temperature-rise-K T] [--running-time-h H] [--load-N F]\n"
    "                            [--export FORMAT,... | --export all] [--out-dir DIR] [--rows N]\n"
    "                            [--reference-temperature-C T] [--preset NAME | --geometry FILE] [--json]\n"
    "\n"
    "From a calibrated model (a diagnosis report or its calibrated_model, `diagnose --save-model`):\n"
    "the corrected joint commands for a pose or a CSV of poses (x_mm, y_mm, z_mm, rx_deg, ry_deg,\n"
    "rz_deg, visited in order), by the model with all its terms; and the controller exports: per-joint\n"
    "tables over each slider's stroke (--rows, at most 256) for linuxcnc_type0, linuxcnc_type1,\n"
    "sinumerik, twincat and csv, the thermal terms (plc_thermal), the calibrated geometry\n"
    "(geometry_json) and kinematics parameter lines (kinematics_parameters). Terms no table can hold\n"
    "(compliance) are listed and left to this command.\n";

void write_text(const std::string& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary);
  if (!out || !(out << text)) throw UsageError{"cannot write " + path};
}

}  // namespace

int plan_command(const std::vector<std::string>& args) {
  const Arguments a(args,
                    {"--stops", "--target-accuracy-mm", "--max-stops", "--instrument", "--noise-mm",
                     "--rotation-noise-deg", "--effects", "--half-range-xy-mm", "--half-range-z-mm",
                     "--half-range-rotation-deg", "--candidates", "--reference-every", "--seed", "--request",
                     "--preset", "--geometry", "--out"},
                    {"--json", "--help"});
  if (print_help_if_asked(a, kPlanHelp)) return 0;
  Geometry nominal;
  PlanOptions o;
  if (a.has("--request")) {
    const nlohmann::json request = io::parse_json_text(read_file(a.get("--request")));
    o = io::plan_options_from_json(request);
    nominal = request.contains("geometry") || request.contains("preset") ? io::geometry_or_preset(request) : load_geometry(a);
  } else {
    nominal = load_geometry(a);
  }
  if (a.has("--stops")) o.stops = static_cast<int>(a.get_integer("--stops", 0, 0, 5000));
  if (a.has("--target-accuracy-mm")) o.target_accuracy_mm = a.get_numbers("--target-accuracy-mm", 1)[0];
  if (a.has("--max-stops")) o.max_stops = static_cast<int>(a.get_integer("--max-stops", 400, 1, 5000));
  if (a.has("--instrument")) {
    const std::string kind = a.get("--instrument");
    if (kind != "position" && kind != "pose") throw UsageError{"--instrument " + kind + ": position or pose"};
    o.instrument.full_pose = kind == "pose";
  }
  if (a.has("--noise-mm")) o.instrument.position_noise_mm = a.get_numbers("--noise-mm", 1)[0];
  if (a.has("--rotation-noise-deg")) o.instrument.rotation_noise_rad = a.get_numbers("--rotation-noise-deg", 1)[0] * kRadPerDeg;
  if (a.has("--effects")) {
    o.effects.clear();
    std::stringstream in(a.get("--effects"));
    std::string item;
    while (std::getline(in, item, ',')) o.effects.push_back(item);
  }
  if (a.has("--half-range-xy-mm")) o.workspace.half_range_xy_mm = a.get_numbers("--half-range-xy-mm", 1)[0];
  if (a.has("--half-range-z-mm")) o.workspace.half_range_z_mm = a.get_numbers("--half-range-z-mm", 1)[0];
  if (a.has("--half-range-rotation-deg")) {
    o.workspace.half_range_rotation_rad = a.get_numbers("--half-range-rotation-deg", 1)[0] * kRadPerDeg;
  }
  if (a.has("--candidates")) o.candidates = static_cast<int>(a.get_integer("--candidates", 600, 2, 20000));
  if (a.has("--reference-every")) o.reference_every = static_cast<int>(a.get_integer("--reference-every", 12, 0, 100000));
  if (a.has("--seed")) o.seed = static_cast<std::uint64_t>(a.get_integer("--seed", 1, 0, 1LL << 62));
  if (o.stops == 0 && o.target_accuracy_mm == 0.0 && !a.has("--request")) o.stops = 60;
  const CalibrationPlan plan = plan_calibration(nominal, o);
  if (a.has("--out")) write_text(a.get("--out"), io::plan_program_csv(plan));
  if (a.has("--json")) {
    std::printf("%s\n", io::plan_to_json(plan).dump(2).c_str());
    return 0;
  }
  std::printf("Calibration plan for %s: %d measured stops + %d reference stops (of %d reachable candidates)\n",
              nominal.name.c_str(), plan.measured_stops, plan.reference_stops, plan.candidate_count);
  std::printf("instrument: %s, noise %.4f mm%s\n", o.instrument.full_pose ? "full pose" : "position only",
              o.instrument.position_noise_mm, o.instrument.full_pose ? " and rotation" : "");
  std::printf("identifiable geometric directions: %d of 60; parameters %d, measured components %d\n",
              plan.identifiable_geometric, plan.indices.parameters, plan.indices.rows);
  std::printf("observability: O1 %.4g, condition number %.4g, min singular value %.4g, noise amplification %.4g\n",
              plan.indices.product_index_O1, plan.indices.condition_number, plan.indices.min_singular_value,
              plan.indices.noise_amplification_index);
  std::printf("predicted position accuracy after calibration: %.5f mm RMS per coordinate\n", plan.predicted_accuracy_mm);
  if (o.target_accuracy_mm > 0.0) {
    if (plan.target_reached) {
      std::printf("target %.5f mm: reached with %d stops\n", o.target_accuracy_mm, plan.smallest_stops_for_target);
    } else {
      std::printf("target %.5f mm: NOT reached within %d stops\n", o.target_accuracy_mm, o.max_stops);
    }
  }
  std::printf("approaches per joint (forward/reverse):");
  for (int i = 0; i < kLegCount; ++i) std::printf(" %d/%d", (int)plan.forward_approaches[i], (int)plan.reverse_approaches[i]);
  std::printf("\npredicted 1-sigma of the effect coefficients (--json for all parameters):\n");
  for (size_t k = param::count; k < plan.parameters.size(); ++k) {
    std::printf("   leg %d %-34s %.3g\n", plan.parameters[k].leg + 1, plan.parameters[k].name.c_str(), plan.parameters[k].sigma);
  }
  if (a.has("--out")) std::printf("move program: %s\n", a.get("--out").c_str());
  return 0;
}

int register_command(const std::vector<std::string>& args) {
  const Arguments a(args, {"--tracker", "--out", "--loss", "--reject-sigma", "--reflector-guess-mm", "--preset", "--geometry"},
                    {"--json", "--no-geometry", "--help"});
  if (print_help_if_asked(a, kRegisterHelp)) return 0;
  if (!a.has("--tracker")) throw UsageError{"--tracker FILE.csv is required"};
  if (!a.has("--out")) throw UsageError{"--out BASE.csv is required"};
  const Geometry nominal = load_geometry(a);
  const TrackerRecording rec = io::tracker_recording_from_csv(read_file(a.get("--tracker")));
  RegistrationOptions o;
  o.fit_geometry = !a.has("--no-geometry");
  if (a.has("--loss")) {
    const std::string loss = a.get("--loss");
    if (loss != "huber" && loss != "cauchy") throw UsageError{"--loss " + loss + ": huber or cauchy"};
    o.loss = loss == "huber" ? RobustLoss::huber : RobustLoss::cauchy;
  }
  if (a.has("--reject-sigma")) o.reject_sigma = a.get_numbers("--reject-sigma", 1)[0];
  if (a.has("--reflector-guess-mm")) {
    const std::vector<double> v = a.get_numbers("--reflector-guess-mm", 3);
    o.reflector_guess_P_mm.assign(rec.reflector_count, Vector3(v[0], v[1], v[2]));
  }
  const RegistrationResult r = register_instrument(nominal, rec, o);
  write_text(a.get("--out"), io::recording_to_csv(r.recording, "base-frame recording registered from " + a.get("--tracker")));
  if (a.has("--json")) {
    std::printf("%s\n", io::registration_to_json(r).dump(2).c_str());
    return 0;
  }
  const Vector3 p = r.X_BT.position_B_mm, e = r.X_BT.euler_rad() / kRadPerDeg;
  std::printf("tracker frame in B: position %.4f %.4f %.4f mm (1 sigma %.4f %.4f %.4f), rotation %.5f %.5f %.5f deg\n",
              p.x(), p.y(), p.z(), r.X_BT_sigma[0], r.X_BT_sigma[1], r.X_BT_sigma[2], e.x(), e.y(), e.z());
  for (size_t j = 0; j < r.reflector_P_mm.size(); ++j) {
    std::printf("reflector %zu on the platform: %.4f %.4f %.4f mm (1 sigma %.4f %.4f %.4f)\n", j + 1,
                r.reflector_P_mm[j].x(), r.reflector_P_mm[j].y(), r.reflector_P_mm[j].z(), r.reflector_sigma_mm[j].x(),
                r.reflector_sigma_mm[j].y(), r.reflector_sigma_mm[j].z());
  }
  std::printf("robust sigma %.4f mm, inlier RMS %.4f mm, %d measurements, %zu rejected%s\n", r.residual_sigma_mm,
              r.inlier_rms_mm, r.measurements, r.rejected.size(), r.converged ? "" : " (NOT converged)");
  for (const RejectedMeasurement& m : r.rejected) {
    std::printf("   rejected: stop %d (line %d), reflector %d, residual %.4f mm\n", m.stop + 1, m.line, m.reflector + 1,
                m.residual_mm);
  }
  std::printf("base-frame recording: %s\n", a.get("--out").c_str());
  return 0;
}

int compensate_command(const std::vector<std::string>& args) {
  const Arguments a(args,
                    {"--model", "--pose", "--rotation-deg", "--poses", "--direction", "--temperature-rise-K",
                     "--running-time-h", "--load-N", "--export", "--out-dir", "--rows", "--reference-temperature-C",
                     "--preset", "--geometry"},
                    {"--json", "--help"});
  if (print_help_if_asked(a, kCompensateHelp)) return 0;
  if (!a.has("--model")) throw UsageError{"--model MODEL.json is required"};
  const Geometry nominal = load_geometry(a);
  const io::ModelFromJson m =
      io::calibrated_model_from_any_json(io::parse_json_text(read_file(a.get("--model"))), nominal, "");
  nlohmann::json out = nlohmann::json::object();
  std::vector<Pose> poses;
  if (a.has("--pose")) {
    const std::vector<double> p = a.get_numbers("--pose", 3);
    Vector3 r = Vector3::Zero();
    if (a.has("--rotation-deg")) {
      const std::vector<double> v = a.get_numbers("--rotation-deg", 3);
      r = Vector3(v[0], v[1], v[2]) * kRadPerDeg;
    }
    poses.push_back(Pose::from_euler(Vector3(p[0], p[1], p[2]), r));
  } else if (a.has("--poses")) {
    poses = io::poses_from_csv(read_file(a.get("--poses")));
  }
  if (!poses.empty()) {
    CommandContext c;
    c.screw_lead_mm = m.screw_lead_mm;
    c.thermal_per_kelvin = m.thermal_per_kelvin;
    if (a.has("--direction")) c.direction_of_travel = static_cast<int>(a.get_integer("--direction", 1, -1, 1));
    if (a.has("--temperature-rise-K")) c.temperature_rise_K = a.get_numbers("--temperature-rise-K", 1)[0];
    if (a.has("--running-time-h")) c.running_time_h = a.get_numbers("--running-time-h", 1)[0];
    if (a.has("--load-N")) c.load_N = a.get_numbers("--load-N", 1)[0];
    const std::vector<CompensatedCommand> commands = compensate_poses(nominal, m.model, poses, c);
    if (a.has("--json")) out["commands"] = io::compensated_commands_to_json(commands);
    else std::fputs(io::compensated_commands_csv(commands).c_str(), stdout);
  }
  if (a.has("--export")) {
    std::vector<std::string> formats;
    if (a.get("--export") == "all") {
      for (const io::ControllerExportFormat& f : io::controller_export_formats()) formats.push_back(f.name);
    } else {
      std::stringstream in(a.get("--export"));
      std::string item;
      while (std::getline(in, item, ',')) formats.push_back(item);
    }
    CompensationTableOptions t;
    t.screw_lead_mm = m.screw_lead_mm;
    t.thermal_per_kelvin = m.thermal_per_kelvin;
    if (a.has("--rows")) t.rows = static_cast<int>(a.get_integer("--rows", 201, -1000000, 1000000));
    const double reference = a.has("--reference-temperature-C") ? a.get_numbers("--reference-temperature-C", 1)[0] : 20.0;
    const CompensationExport e = compensation_export(nominal, m.model, t, reference);
    const nlohmann::json exported = io::compensation_export_to_json(e, formats, "/formats");
    const std::string dir = a.get("--out-dir", ".");
    std::filesystem::create_directories(dir);
    for (const nlohmann::json& f : exported["files"]) {
      write_text((std::filesystem::path(dir) / f["file_name"].get<std::string>()).string(), f["text"].get<std::string>());
    }
    if (a.has("--json")) {
      out["export"] = exported;
    } else {
      for (const nlohmann::json& f : exported["files"]) {
        std::printf("wrote %s (%s)\n", (std::filesystem::path(dir) / f["file_name"].get<std::string>()).string().c_str(),
                    f["format"].get<std::string>().c_str());
      }
      for (const std::string& s : e.split.pose_dependent) std::printf("not in any table (use compensate): %s\n", s.c_str());
    }
  }
  if (poses.empty() && !a.has("--export")) throw UsageError{"give --pose, --poses or --export"};
  if (a.has("--json")) std::printf("%s\n", out.dump(2).c_str());
  return 0;
}

}  // namespace hexaglide::cli
