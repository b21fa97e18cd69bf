#include "hexaglide/io/commissioning_json.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>

#include "hexaglide/diagnosis/calibration.hpp"
#include "hexaglide/invalid_input.hpp"
#include "hexaglide/io/controller_exports.hpp"
#include "hexaglide/io/diagnosis_json.hpp"
#include "hexaglide/io/geometry_json.hpp"
#include "hexaglide/io/json_reader.hpp"
#include "hexaglide/units.hpp"

namespace hexaglide::io {
namespace {

using hexaglide::kDegPerRad;

json number(double v) { return std::isfinite(v) ? json(v) : json(nullptr); }
json vec(const JointVector& v) { return std::vector<double>(v.data(), v.data() + kLegCount); }
json vec3(const Vector3& v) { return {v.x(), v.y(), v.z()}; }

std::string fmt(const char* format, double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, format, v);
  return buf;
}

std::vector<std::string> split_csv_line(const std::string& line) {
  std::vector<std::string> cells;
  std::string cell;
  std::stringstream in(line);
  while (std::getline(in, cell, ',')) {
    while (!cell.empty() && (cell.back() == '\r' || cell.back() == ' ')) cell.pop_back();
    while (!cell.empty() && cell.front() == ' ') cell.erase(cell.begin());
    cells.push_back(cell);
  }
  if (!line.empty() && line.back() == ',') cells.push_back("");
  return cells;
}

bool parse_number(const std::string& text, double& v) {
  if (text.empty()) return false;
  char* end = nullptr;
  v = std::strtod(text.c_str(), &end);
  return end && *end == '\0' && std::isfinite(v);
}

}  // namespace

PlanOptions plan_options_from_json(const json& r, const std::string& pointer,
                                   std::initializer_list<const char*> allowed_extra) {
  require_object(r, pointer);
  static const std::vector<const char*> fields = {
      "instrument", "workspace", "effects", "stops", "target_accuracy_mm", "max_stops", "candidates",
      "exchange_passes", "reference_every", "order_trials", "nonlinear_draws", "screw_lead_mm", "speed_mm_per_s",
      "dwell_s", "seed"};
  for (auto it = r.begin(); it != r.end(); ++it) {
    bool ok = false;
    for (const char* f : fields) ok = ok || it.key() == f;
    for (const char* f : allowed_extra) ok = ok || it.key() == f;
    if (!ok) throw InvalidInput(child(pointer, it.key()), it.key(), "unknown field");
  }
  PlanOptions o;
  if (r.contains("instrument")) {
    const std::string p = child(pointer, "instrument");
    const json& in = require_object(r["instrument"], p);
    reject_unknown_fields(in, {"kind", "position_noise_mm", "rotation_noise_deg"}, p);
    if (in.contains("kind")) {
      const std::string kind = read_string(in["kind"], child(p, "kind"));
      if (kind != "position" && kind != "pose") {
        throw InvalidInput(child(p, "kind"), kind, "'position' (a laser tracker) or 'pose' (full pose)");
      }
      o.instrument.full_pose = kind == "pose";
    }
    if (in.contains("position_noise_mm")) {
      o.instrument.position_noise_mm = read_number(in["position_noise_mm"], child(p, "position_noise_mm"));
    }
    if (in.contains("rotation_noise_deg")) {
      o.instrument.rotation_noise_rad = read_number(in["rotation_noise_deg"], child(p, "rotation_noise_deg")) / kDegPerRad;
    }
  }
  if (r.contains("workspace")) {
    const std::string p = child(pointer, "workspace");
    const json& w = require_object(r["workspace"], p);
    reject_unknown_fields(w, {"half_range_xy_mm", "half_range_z_mm", "half_range_rotation_deg"}, p);
    if (w.contains("half_range_xy_mm")) o.workspace.half_range_xy_mm = read_number(w["half_range_xy_mm"], child(p, "half_range_xy_mm"));
    if (w.contains("half_range_z_mm")) o.workspace.half_range_z_mm = read_number(w["half_range_z_mm"], child(p, "half_range_z_mm"));
    if (w.contains("half_range_rotation_deg")) {
      o.workspace.half_range_rotation_rad = read_number(w["half_range_rotation_deg"], child(p, "half_range_rotation_deg")) / kDegPerRad;
    }
  }
  if (r.contains("effects")) {
    const std::string p = child(pointer, "effects");
    const json& e = require_array(r["effects"], p);
    for (size_t k = 0; k < e.size(); ++k) o.effects.push_back(read_string(e[k], child(p, k)));
  }
  auto integer = [&](const char* key, int& target) {
    if (r.contains(key)) {
      const long long v = read_integer(r[key], child(pointer, key));
      if (v < -1000000 || v > 1000000) throw InvalidInput(child(pointer, key), std::to_string(v), "out of range");
      target = static_cast<int>(v);
    }
  };
  auto real = [&](const char* key, double& target) {
    if (r.contains(key)) target = read_number(r[key], child(pointer, key));
  };
  integer("stops", o.stops);
  integer("max_stops", o.max_stops);
  integer("candidates", o.candidates);
  integer("exchange_passes", o.exchange_passes);
  integer("reference_every", o.reference_every);
  integer("order_trials", o.order_trials);
  integer("nonlinear_draws", o.nonlinear_draws);
  real("target_accuracy_mm", o.target_accuracy_mm);
  real("screw_lead_mm", o.screw_lead_mm);
  real("speed_mm_per_s", o.speed_mm_per_s);
  real("dwell_s", o.dwell_s);
  if (r.contains("seed")) {
    const long long s = read_integer(r["seed"], child(pointer, "seed"));
    if (s < 0) throw InvalidInput(child(pointer, "seed"), std::to_string(s), "must be >= 0");
    o.seed = static_cast<std::uint64_t>(s);
  }
  // Pointers of the core's checks are relative to the request; they already name these fields.
  return o;
}

json plan_to_json(const CalibrationPlan& plan) {
  json params = json::array();
  for (const PlannedParameter& p : plan.parameters) {
    params.push_back({{"leg", p.leg + 1}, {"parameter", p.name}, {"sigma", number(p.sigma)}});
  }
  json program = json::array();
  for (const PlannedStop& s : plan.program) {
    program.push_back({{"stop", s.index + 1},
                       {"role", s.reference ? "reference" : "measure"},
                       {"t_s", s.t_s},
                       {"q_mm", vec(s.q_mm)},
                       {"target", pose_to_json(s.target)},
                       {"direction", vec(s.direction)}});
  }
  const ObservabilityIndices& i = plan.indices;
  return {{"measured_stops", plan.measured_stops},
          {"reference_stops", plan.reference_stops},
          {"candidate_count", plan.candidate_count},
          {"identifiable_geometric", plan.identifiable_geometric},
          {"effects", plan.effects},
          {"indices",
           {{"product_index_O1", number(i.product_index_O1)},
            {"condition_number", number(i.condition_number)},
            {"min_singular_value", number(i.min_singular_value)},
            {"noise_amplification_index", number(i.noise_amplification_index)},
            {"log_det_information", number(i.log_det_information)},
            {"rows", i.rows},
            {"parameters", i.parameters}}},
          {"predicted_accuracy_mm", number(plan.predicted_accuracy_mm)},
          {"target", {{"reached", plan.target_reached}, {"smallest_stops", plan.smallest_stops_for_target}}},
          {"accuracy_curve", {{"first_stops", plan.first_curve_stops}, {"accuracy_mm", plan.accuracy_curve_mm}}},
          {"approaches", {{"forward", vec(plan.forward_approaches)}, {"reverse", vec(plan.reverse_approaches)}}},
          {"parameters", params},
          {"program", program}};
}

std::string plan_program_csv(const CalibrationPlan& plan) {
  std::string out = "# hexaglide calibration plan: " + std::to_string(plan.measured_stops) + " measured stops, " +
                    std::to_string(plan.reference_stops) + " reference stops; predicted accuracy " +
                    fmt("%.5f", plan.predicted_accuracy_mm) + " mm RMS per coordinate\n";
  out += "stop,role,t_s,q1_mm,q2_mm,q3_mm,q4_mm,q5_mm,q6_mm,target_x_mm,target_y_mm,target_z_mm,target_rx_deg,"
         "target_ry_deg,target_rz_deg\n";
  for (const PlannedStop& s : plan.program) {
    out += std::to_string(s.index + 1) + "," + (s.reference ? "reference" : "measure") + "," + fmt("%.1f", s.t_s);
    for (int i = 0; i < kLegCount; ++i) out += "," + fmt("%.6f", s.q_mm[i]);
    const Vector6 c = s.target.components();
    for (int j = 0; j < 3; ++j) out += "," + fmt("%.6f", c[j]);
    for (int j = 3; j < 6; ++j) out += "," + fmt("%.7f", c[j] * kDegPerRad);
    out += "\n";
  }
  return out;
}

TrackerRecording tracker_recording_from_csv(const std::string& text) {
  TrackerRecording rec;
  std::istringstream in(text);
  std::string line;
  int number_of_line = 0;
  std::vector<std::string> header;
  int header_line = 0;
  while (std::getline(in, line)) {
    ++number_of_line;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.empty()) continue;
    if (line[0] == '#') {
      if (header.empty()) {
        std::string body = line.substr(1);
        while (!body.empty() && body.front() == ' ') body.erase(body.begin());
        if (body.rfind("frame:", 0) == 0) {
          std::string frame = body.substr(6);
          while (!frame.empty() && frame.front() == ' ') frame.erase(frame.begin());
          while (!frame.empty() && frame.back() == ' ') frame.pop_back();
          if (frame != "tracker" && frame != "base") {
            throw InvalidInput("line " + std::to_string(number_of_line), frame,
                               "the frame line says 'frame: tracker' or 'frame: base'");
          }
          rec.tracker_frame = frame == "tracker";
        }
      }
      continue;
    }
    header = split_csv_line(line);
    header_line = number_of_line;
    break;
  }
  if (header.empty()) throw InvalidInput("line 1", "", "no header line");
  auto where = [&](int l, size_t column) {
    return "line " + std::to_string(l) + ", column " +
           (column < header.size() && !header[column].empty() ? header[column] : std::to_string(column + 1));
  };
  std::map<std::string, int> index;
  for (size_t c = 0; c < header.size(); ++c) {
    if (header[c].empty()) throw InvalidInput(where(header_line, c), "", "empty column name");
    if (!index.emplace(header[c], static_cast<int>(c)).second) {
      throw InvalidInput(where(header_line, c), header[c], "duplicate column");
    }
  }
  int q_col[kLegCount];
  for (int i = 0; i < kLegCount; ++i) {
    const std::string name = "q" + std::to_string(i + 1) + "_mm";
    if (!index.count(name)) throw InvalidInput(where(header_line, header.size()), name, "missing required column");
    q_col[i] = index[name];
  }
  std::vector<std::array<int, 3>> reflector_cols;
  for (int k = 1; k <= kMaxReflectors; ++k) {
    const std::string p = "reflector" + std::to_string(k) + "_";
    const bool any = index.count(p + "x_mm") || index.count(p + "y_mm") || index.count(p + "z_mm");
    if (!any) break;
    std::array<int, 3> cols;
    const char* axes[3] = {"x_mm", "y_mm", "z_mm"};
    for (int a = 0; a < 3; ++a) {
      if (!index.count(p + axes[a])) {
        throw InvalidInput(where(header_line, header.size()), p + axes[a], "a reflector needs its x, y and z columns");
      }
      cols[a] = index[p + axes[a]];
    }
    reflector_cols.push_back(cols);
  }
  if (reflector_cols.empty()) {
    throw InvalidInput(where(header_line, header.size()), "reflector1_x_mm",
                       "missing required column (a tracker recording has reflector1_x_mm, _y_mm, _z_mm)");
  }
  if (index.count("x_mm")) {
    throw InvalidInput(where(header_line, static_cast<size_t>(index["x_mm"])), "x_mm",
                       "a tracker recording gives reflector columns, not the platform pose");
  }
  rec.reflector_count = static_cast<int>(reflector_cols.size());
  const int t_col = index.count("t_s") ? index["t_s"] : -1;
  std::vector<int> covariate_cols;
  for (size_t c = 0; c < header.size(); ++c) {
    const std::string& h = header[c];
    bool known = h == "t_s" || h.rfind("reflector", 0) == 0;
    for (int i = 0; i < kLegCount; ++i) known = known || static_cast<int>(c) == q_col[i];
    if (h.rfind("reflector", 0) == 0) {
      bool listed = false;
      for (const auto& cols : reflector_cols) listed = listed || cols[0] == static_cast<int>(c) ||
                                                       cols[1] == static_cast<int>(c) || cols[2] == static_cast<int>(c);
      if (!listed) throw InvalidInput(where(header_line, c), h, "reflector columns are reflector1.. in order, x/y/z_mm");
    }
    if (!known) {
      covariate_cols.push_back(static_cast<int>(c));
      rec.covariates.push_back({h, {}});
    }
  }
  while (std::getline(in, line)) {
    ++number_of_line;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.empty() || line[0] == '#') continue;
    const std::vector<std::string> cells = split_csv_line(line);
    if (cells.size() != header.size()) {
      throw InvalidInput(where(number_of_line, std::min(cells.size(), header.size())), std::to_string(cells.size()) + " cells",
                         "expected " + std::to_string(header.size()) + " cells");
    }
    auto value = [&](int c) {
      double v;
      if (!parse_number(cells[c], v)) throw InvalidInput(where(number_of_line, c), cells[c], "not a finite number");
      return v;
    };
    TrackerStop s;
    s.line = number_of_line;
    for (int i = 0; i < kLegCount; ++i) s.q_mm[i] = value(q_col[i]);
    for (const auto& cols : reflector_cols) {
      const int empty = cells[cols[0]].empty() + cells[cols[1]].empty() + cells[cols[2]].empty();
      if (empty == 3) {
        s.reflector_mm.push_back(std::nullopt);
      } else if (empty == 0) {
        s.reflector_mm.push_back(Vector3(value(cols[0]), value(cols[1]), value(cols[2])));
      } else {
        for (int c : cols) {
          if (cells[c].empty()) throw InvalidInput(where(number_of_line, c), "", "a reflector is measured in x, y and z or not at all");
        }
      }
    }
    if (t_col >= 0) {
      const double t = value(t_col);
      if (!rec.time_s.empty() && t < rec.time_s.back()) throw InvalidInput(where(number_of_line, t_col), cells[t_col], "t_s decreases");
      rec.time_s.push_back(t);
    }
    for (size_t k = 0; k < covariate_cols.size(); ++k) rec.covariates[k].values.push_back(value(covariate_cols[k]));
    rec.stops.push_back(s);
  }
  return rec;
}

json registration_to_json(const RegistrationResult& r) {
  json reflectors = json::array();
  for (size_t j = 0; j < r.reflector_P_mm.size(); ++j) {
    reflectors.push_back({{"position_P_mm", vec3(r.reflector_P_mm[j])}, {"sigma_mm", vec3(r.reflector_sigma_mm[j])}});
  }
  json rejected = json::array();
  for (const RejectedMeasurement& m : r.rejected) {
    rejected.push_back({{"stop", m.stop + 1}, {"reflector", m.reflector + 1}, {"line", m.line}, {"residual_mm", m.residual_mm}});
  }
  json geometry = json::array();
  for (int k = 0; k < param::count; ++k) {
    if (r.geometry_delta[k] != 0.0) {
      geometry.push_back({{"leg", geometric_parameter_leg(k) + 1}, {"parameter", geometric_parameter_name(k)},
                          {"value", r.geometry_delta[k]}});
    }
  }
  json tracker = pose_to_json(r.X_BT);
  tracker["sigma"] = {{"position_mm", {r.X_BT_sigma[0], r.X_BT_sigma[1], r.X_BT_sigma[2]}},
                      {"rotation_deg", {r.X_BT_sigma[3] * kDegPerRad, r.X_BT_sigma[4] * kDegPerRad, r.X_BT_sigma[5] * kDegPerRad}}};
  return {{"tracker_to_base", tracker},
          {"reflectors", reflectors},
          {"identifiable_count", r.identifiable_count},
          {"unidentifiable_count", r.unidentifiable_count},
          {"residual_sigma_mm", r.residual_sigma_mm},
          {"inlier_rms_mm", r.inlier_rms_mm},
          {"measurements", r.measurements},
          {"rejected", rejected},
          {"iterations", r.iterations},
          {"converged", r.converged},
          {"geometry_delta", geometry}};
}

ModelFromJson calibrated_model_from_any_json(const json& value, const Geometry& nominal, const std::string& pointer) {
  require_object(value, pointer);
  const bool report = value.contains("calibrated_model");
  const json& m = report ? value["calibrated_model"] : value;
  const std::string p = report ? child(pointer, "calibrated_model") : pointer;
  ModelFromJson out;
  out.model = calibrated_model_from_json(m, nominal, p);
  if (m.contains("screw_lead_mm")) out.screw_lead_mm = read_number(m["screw_lead_mm"], child(p, "screw_lead_mm"));
  if (m.contains("effects") && m["effects"].is_array()) {
    for (const json& e : m["effects"]) {
      if (e.value("effect", "") == "thermal_growth" && e.contains("coefficient_names") && e["coefficient_names"].is_array() &&
          !e["coefficient_names"].empty() && e["coefficient_names"][0] == "growth_mm_per_h") {
        out.thermal_per_kelvin = false;
      }
    }
  }
  try {
    validate_model_for_geometry(nominal, out.model);
  } catch (const InvalidInput& e) {
    throw InvalidInput(child(p, "geometry"), e.value(), e.reason());
  }
  return out;
}

std::vector<Pose> poses_from_csv(const std::string& text) {
  std::istringstream in(text);
  std::string line;
  int n = 0;
  std::vector<std::string> header;
  std::vector<Pose> poses;
  int col[6] = {-1, -1, -1, -1, -1, -1};
  const char* names[6] = {"x_mm", "y_mm", "z_mm", "rx_deg", "ry_deg", "rz_deg"};
  while (std::getline(in, line)) {
    ++n;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.empty() || line[0] == '#') continue;
    const std::vector<std::string> cells = split_csv_line(line);
    if (header.empty()) {
      header = cells;
      for (size_t c = 0; c < cells.size(); ++c) {
        for (int j = 0; j < 6; ++j) {
          if (cells[c] == names[j]) col[j] = static_cast<int>(c);
        }
      }
      for (int j = 0; j < 3; ++j) {
        if (col[j] < 0) throw InvalidInput("line " + std::to_string(n), names[j], "missing required column");
      }
      continue;
    }
    if (cells.size() != header.size()) {
      throw InvalidInput("line " + std::to_string(n), std::to_string(cells.size()) + " cells",
                         "expected " + std::to_string(header.size()) + " cells");
    }
    double c[6] = {0, 0, 0, 0, 0, 0};
    for (int j = 0; j < 6; ++j) {
      if (col[j] < 0) continue;
      if (!parse_number(cells[col[j]], c[j])) {
        throw InvalidInput("line " + std::to_string(n) + ", column " + names[j], cells[col[j]], "not a finite number");
      }
    }
    poses.push_back(Pose::from_euler(Vector3(c[0], c[1], c[2]), Vector3(c[3], c[4], c[5]) / kDegPerRad));
  }
  if (poses.empty()) throw InvalidInput("line " + std::to_string(n + 1), "", "no poses");
  if (poses.size() > 100000) throw InvalidInput("/poses", std::to_string(poses.size()), "at most 100000 poses");
  return poses;
}

json compensated_commands_to_json(const std::vector<CompensatedCommand>& commands) {
  json out = json::array();
  for (const CompensatedCommand& c : commands) {
    out.push_back({{"target", pose_to_json(c.target)},
                   {"nominal_q_mm", vec(c.nominal_q_mm)},
                   {"q_mm", c.failure ? json(nullptr) : vec(c.corrected_q_mm)},
                   {"direction", vec(c.direction)},
                   {"error", c.failure ? json(describe(*c.failure)) : json(nullptr)}});
  }
  return out;
}

std::string compensated_commands_csv(const std::vector<CompensatedCommand>& commands) {
  std::string out = "x_mm,y_mm,z_mm,rx_deg,ry_deg,rz_deg,q1_mm,q2_mm,q3_mm,q4_mm,q5_mm,q6_mm,nominal_q1_mm,"
                    "nominal_q2_mm,nominal_q3_mm,nominal_q4_mm,nominal_q5_mm,nominal_q6_mm,status\n";
  for (const CompensatedCommand& c : commands) {
    const Vector6 x = c.target.components();
    for (int j = 0; j < 6; ++j) out += fmt(j < 3 ? "%.6f" : "%.7f", j < 3 ? x[j] : x[j] * kDegPerRad) + ",";
    for (int i = 0; i < kLegCount; ++i) out += (c.failure ? std::string() : fmt("%.6f", c.corrected_q_mm[i])) + ",";
    for (int i = 0; i < kLegCount; ++i) out += fmt("%.6f", c.nominal_q_mm[i]) + ",";
    out += c.failure ? "\"" + describe(*c.failure) + "\"" : std::string("ok");
    out += "\n";
  }
  return out;
}

json compensation_export_to_json(const CompensationExport& c, const std::vector<std::string>& formats,
                                 const std::string& formats_pointer) {
  json tables = json::array();
  for (const JointCompensationTable& t : c.tables) {
    double max_trim = 0.0, dead_band = 0.0;
    for (size_t k = 0; k < t.nominal_mm.size(); ++k) {
      max_trim = std::max({max_trim, std::abs(t.forward_trim_mm[k]), std::abs(t.reverse_trim_mm[k])});
      dead_band += (t.forward_trim_mm[k] - t.reverse_trim_mm[k]) / t.nominal_mm.size();
    }
    tables.push_back({{"leg", t.leg + 1},
                      {"rows", t.nominal_mm.size()},
                      {"step_mm", t.step_mm},
                      {"nominal_range_mm", {t.nominal_mm.front(), t.nominal_mm.back()}},
                      {"max_abs_trim_mm", max_trim},
                      {"dead_band_mm", dead_band},
                      {"interpolation_error_mm", t.interpolation_error_mm}});
  }
  json thermal = json::array();
  for (const ThermalTerm& t : c.split.thermal) {
    thermal.push_back({{"leg", t.leg + 1},
                       {"slope", -t.growth},
                       {"unit", t.per_kelvin ? "mm_per_K" : "mm_per_h"},
                       {"offset_mm", t.per_kelvin ? t.growth * c.reference_temperature_C : 0.0}});
  }
  json files = json::array();
  for (size_t k = 0; k < formats.size(); ++k) {
    const ControllerExportFormat& f = controller_export_format(formats[k], child(formats_pointer, k));
    for (const ExportFile& file : f.write(c, {})) {
      files.push_back({{"format", f.name}, {"manual_section", f.manual_section}, {"file_name", file.file_name}, {"text", file.text}});
    }
  }
  return {{"tables", tables},
          {"thermal", thermal},
          {"pose_dependent", c.split.pose_dependent},
          {"joint_zero_offset_mm", vec(c.joint_zero_offset_mm)},
          {"reference_temperature_C", c.reference_temperature_C},
          {"calibrated_geometry", geometry_to_json(c.calibrated)},
          {"files", files}};
}

}  // namespace hexaglide::io

namespace hexaglide::io {

CompensationRequest compensation_request_from_json(const json& r) {
  require_object(r, "");
  reject_unknown_fields(r, {"preset", "geometry", "calibrated_model", "diagnosis", "poses", "context", "rows",
                            "reference_temperature_C", "formats"},
                        "");
  CompensationRequest out;
  out.nominal = geometry_or_preset(r);
  if (r.contains("calibrated_model") == r.contains("diagnosis")) {
    throw InvalidInput("/calibrated_model", "", "give exactly one of calibrated_model and diagnosis");
  }
  out.model = r.contains("diagnosis") ? calibrated_model_from_any_json(r["diagnosis"], out.nominal, "/diagnosis")
                                      : calibrated_model_from_any_json(r["calibrated_model"], out.nominal, "/calibrated_model");
  out.context.screw_lead_mm = out.tables.screw_lead_mm = out.model.screw_lead_mm;
  out.context.thermal_per_kelvin = out.tables.thermal_per_kelvin = out.model.thermal_per_kelvin;
  if (r.contains("poses")) {
    const json& poses = require_array(r["poses"], "/poses");
    if (poses.size() > 100000) throw InvalidInput("/poses", std::to_string(poses.size()) + " poses", "at most 100000 poses");
    for (size_t k = 0; k < poses.size(); ++k) out.poses.push_back(pose_from_json(poses[k], child("/poses", k)));
  }
  if (r.contains("context")) {
    const json& c = require_object(r["context"], "/context");
    reject_unknown_fields(c, {"direction_of_travel", "temperature_rise_K", "running_time_h", "load_N"}, "/context");
    if (c.contains("direction_of_travel")) {
      const long long d = read_integer(c["direction_of_travel"], "/context/direction_of_travel");
      if (d != 1 && d != -1) throw InvalidInput("/context/direction_of_travel", std::to_string(d), "must be 1 or -1");
      out.context.direction_of_travel = static_cast<int>(d);
    }
    if (c.contains("temperature_rise_K")) out.context.temperature_rise_K = read_number(c["temperature_rise_K"], "/context/temperature_rise_K");
    if (c.contains("running_time_h")) out.context.running_time_h = read_number(c["running_time_h"], "/context/running_time_h");
    if (c.contains("load_N")) out.context.load_N = read_number(c["load_N"], "/context/load_N");
  }
  if (r.contains("rows")) {
    const long long rows = read_integer(r["rows"], "/rows");
    if (rows < 2 || rows > kMaxCompensationRows) {
      throw InvalidInput("/rows", std::to_string(rows),
                         "a compensation table has 2 to " + std::to_string(kMaxCompensationRows) + " rows");
    }
    out.tables.rows = static_cast<int>(rows);
  }
  if (r.contains("reference_temperature_C")) {
    out.reference_temperature_C = read_number(r["reference_temperature_C"], "/reference_temperature_C");
  }
  if (r.contains("formats")) {
    const json& f = require_array(r["formats"], "/formats");
    for (size_t k = 0; k < f.size(); ++k) {
      out.formats.push_back(read_string(f[k], child("/formats", k)));
      controller_export_format(out.formats.back(), child("/formats", k));
    }
  }
  return out;
}

json compensation_response_to_json(const CompensationRequest& r) {
  json out = {{"library_version", HEXAGLIDE_VERSION}};
  if (!r.poses.empty()) out["commands"] = compensated_commands_to_json(compensate_poses(r.nominal, r.model.model, r.poses, r.context));
  const CompensationExport e = compensation_export(r.nominal, r.model.model, r.tables, r.reference_temperature_C);
  out["export"] = compensation_export_to_json(e, r.formats, "/formats");
  return out;
}

RegistrationRequest registration_request_from_json(const json& r) {
  require_object(r, "");
  reject_unknown_fields(r, {"preset", "geometry", "tracker_csv", "fit_geometry", "loss", "loss_scale", "reject_sigma",
                            "reflector_guess_P_mm"},
                        "");
  RegistrationRequest out;
  out.nominal = geometry_or_preset(r);
  out.recording = tracker_recording_from_csv(read_string(require_field(r, "tracker_csv", ""), "/tracker_csv"));
  if (out.recording.stops.size() > 20000) {
    throw InvalidInput("/tracker_csv", std::to_string(out.recording.stops.size()) + " stops", "at most 20000 stops");
  }
  if (r.contains("fit_geometry")) {
    if (!r["fit_geometry"].is_boolean()) throw InvalidInput("/fit_geometry", excerpt(r["fit_geometry"]), "must be true or false");
    out.options.fit_geometry = r["fit_geometry"].get<bool>();
  }
  if (r.contains("loss")) {
    const std::string loss = read_string(r["loss"], "/loss");
    if (loss != "huber" && loss != "cauchy") throw InvalidInput("/loss", loss, "huber or cauchy");
    out.options.loss = loss == "huber" ? RobustLoss::huber : RobustLoss::cauchy;
  }
  if (r.contains("loss_scale")) out.options.loss_scale = read_number(r["loss_scale"], "/loss_scale");
  if (r.contains("reject_sigma")) out.options.reject_sigma = read_number(r["reject_sigma"], "/reject_sigma");
  if (r.contains("reflector_guess_P_mm")) {
    const json& g = require_array(r["reflector_guess_P_mm"], "/reflector_guess_P_mm");
    for (size_t k = 0; k < g.size(); ++k) out.options.reflector_guess_P_mm.push_back(read_vector3(g[k], child("/reflector_guess_P_mm", k)));
  }
  return out;
}

}  // namespace hexaglide::io
