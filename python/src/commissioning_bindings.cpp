// plan, register and compensate: the commissioning requests through the io readers, results as arrays.
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "bindings.hpp"
#include "hexaglide/commissioning/calibration_plan.hpp"
#include "hexaglide/commissioning/compensation.hpp"
#include "hexaglide/commissioning/instrument_registration.hpp"
#include "hexaglide/io/commissioning_json.hpp"
#include "hexaglide/io/controller_exports.hpp"
#include "hexaglide/io/geometry_json.hpp"
#include "hexaglide/io/json_reader.hpp"
#include "hexaglide/io/recording_csv.hpp"

namespace hexaglide::python {

namespace {

struct PlanRun {
  Geometry nominal;
  PlanOptions options;
  CalibrationPlan plan;
};

struct PredictionRun {
  PlanPrediction prediction;
};

py::dict indices_dict(const ObservabilityIndices& i) {
  py::dict d;
  d["product_index_O1"] = i.product_index_O1;
  d["condition_number"] = i.condition_number;
  d["min_singular_value"] = i.min_singular_value;
  d["noise_amplification_index"] = i.noise_amplification_index;
  d["log_det_information"] = i.log_det_information;
  d["rows"] = i.rows;
  d["parameters"] = i.parameters;
  return d;
}

struct RegistrationRun {
  RegistrationResult result;
  std::shared_ptr<const Recording> recording;
};

struct CompensationRun {
  io::CompensationRequest request;
  std::vector<CompensatedCommand> commands;
  CompensationExport exported;
  bool with_export = false;  // formats were asked for: to_json() has "export" (as the CLI's --export)
};

// One (6,) row per entry of a list of joint vectors / poses.
template <class List, class Row>
py::array_t<double> stacked(const List& list, int width, Row row) {
  py::array_t<double> out = new_rows(static_cast<py::ssize_t>(list.size()), width, false);
  double* p = out.mutable_data();
  for (size_t k = 0; k < list.size(); ++k) row(list[k], p + width * k);
  return out;
}

void joints_row(const JointVector& q, double* row) {
  for (int i = 0; i < kLegCount; ++i) row[i] = q[i];
}

py::array_t<double> joint_row(const JointVector& q) {
  py::array_t<double> out = new_rows(1, kLegCount, true);
  joints_row(q, out.mutable_data());
  return out;
}

nlohmann::json cli_compensation_json(const CompensationRun& r) {
  nlohmann::json out = nlohmann::json::object();
  if (!r.request.poses.empty()) out["commands"] = io::compensated_commands_to_json(r.commands);
  if (r.with_export) out["export"] = io::compensation_export_to_json(r.exported, r.request.formats, "/formats");
  return out;
}

}  // namespace

void register_commissioning(py::module_& m) {
  // ---- plan ------------------------------------------------------------------------------------
  py::class_<PlanRun, std::shared_ptr<PlanRun>>(
      m, "CalibrationPlan",
      "A D-optimal calibration plan (`hexaglide plan`): which poses to measure, in which order, and\n"
      "the accuracy the calibration is predicted to reach. Program arrays have one row per planned\n"
      "stop in execution order (reference stops at home included). Poses: x, y, z of the platform\n"
      "origin in the base frame B (mm), rx, ry, rz (deg), R_BP = Rz·Ry·Rx.")
      .def_property_readonly("measured_stops", [](const PlanRun& r) { return r.plan.measured_stops; },
                             "N: the stops chosen from the candidates (reference stops come on top).")
      .def_property_readonly("reference_stops", [](const PlanRun& r) { return r.plan.reference_stops; })
      .def_property_readonly("candidate_count", [](const PlanRun& r) { return r.plan.candidate_count; },
                             "Candidate poses reachable within the joint strokes.")
      .def_property_readonly("identifiable_geometric", [](const PlanRun& r) { return r.plan.identifiable_geometric; },
                             "Directions of the 60 geometric parameters the plan can fit.")
      .def_property_readonly("predicted_accuracy_mm", [](const PlanRun& r) { return r.plan.predicted_accuracy_mm; },
                             "Predicted RMS per coordinate of the position error after calibration, mm.")
      .def_property_readonly("target_reached", [](const PlanRun& r) { return r.plan.target_reached; })
      .def_property_readonly("smallest_stops_for_target", [](const PlanRun& r) { return r.plan.smallest_stops_for_target; },
                             "The smallest N reaching target_accuracy_mm (0 if not reached within max_stops).")
      .def_property_readonly("effects", [](const PlanRun& r) { return r.plan.effects; })
      .def_property_readonly(
          "indices", [](const PlanRun& r) { return to_python(io::plan_to_json(r.plan)["indices"]); },
          "Observability indices of the ordered plan: {'product_index_O1', 'condition_number',\n"
          "'min_singular_value', 'noise_amplification_index', 'log_det_information', 'rows', 'parameters'}.")
      .def_property_readonly(
          "accuracy_curve_mm",
          [](const PlanRun& r) {
            return py::array_t<double>(static_cast<py::ssize_t>(r.plan.accuracy_curve_mm.size()),
                                       r.plan.accuracy_curve_mm.data());
          },
          "Predicted accuracy (mm) of the greedy plan of N = first_curve_stops, first_curve_stops + 1, ...")
      .def_property_readonly("first_curve_stops", [](const PlanRun& r) { return r.plan.first_curve_stops; })
      .def_property_readonly(
          "program_q_mm",
          [](const PlanRun& r) { return stacked(r.plan.program, kLegCount, [](const PlannedStop& s, double* row) { joints_row(s.q_mm, row); }); },
          "(n, 6) commanded joint travel per stop (nominal IK), mm.")
      .def_property_readonly(
          "program_targets_mm_deg",
          [](const PlanRun& r) { return stacked(r.plan.program, 6, [](const PlannedStop& s, double* row) { pose_to_mm_deg(s.target, row); }); },
          "(n, 6) nominal target pose per stop (x, y, z mm in B; rx, ry, rz deg).")
      .def_property_readonly(
          "program_direction",
          [](const PlanRun& r) { return stacked(r.plan.program, kLegCount, [](const PlannedStop& s, double* row) { joints_row(s.direction, row); }); },
          "(n, 6) sign (±1) of each joint's move into the stop.")
      .def_property_readonly(
          "program_t_s",
          [](const PlanRun& r) {
            py::array_t<double> out(static_cast<py::ssize_t>(r.plan.program.size()));
            for (size_t k = 0; k < r.plan.program.size(); ++k) out.mutable_data()[k] = r.plan.program[k].t_s;
            return out;
          },
          "(n,) planned time of each stop since the start, s.")
      .def_property_readonly(
          "program_reference",
          [](const PlanRun& r) {
            py::array_t<bool> out(static_cast<py::ssize_t>(r.plan.program.size()));
            for (size_t k = 0; k < r.plan.program.size(); ++k) out.mutable_data()[k] = r.plan.program[k].reference;
            return out;
          },
          "(n,) bool: a repeated reference stop at home (else a measured candidate).")
      .def_property_readonly(
          "parameters", [](const PlanRun& r) { return to_python(io::plan_to_json(r.plan)["parameters"]); },
          "[{'leg' (1-based), 'parameter', 'sigma'}]: predicted 1-sigma of the 60 geometric parameters\n"
          "(identifiable part; mm, rad) and of the planned effects' coefficients (units of the name).")
      .def("to_json", [](const PlanRun& r) { return io::plan_to_json(r.plan).dump(2); },
           "The plan JSON, as `hexaglide plan --json` prints it (io::plan_to_json).")
      .def("to_dict", [](const PlanRun& r) { return to_python(io::plan_to_json(r.plan)); })
      .def("program_csv", [](const PlanRun& r) { return io::plan_program_csv(r.plan); },
           "The move program CSV, byte for byte what `hexaglide plan --out FILE` writes.");

  m.def(
      "_plan",
      [](const std::string& request_text) {
        const nlohmann::json request = io::parse_json_text(request_text);
        auto run = std::make_shared<PlanRun>();
        run->options = io::plan_options_from_json(request);
        run->nominal = io::geometry_or_preset(request);
        {
          py::gil_scoped_release release;
          run->plan = plan_calibration(run->nominal, run->options);
        }
        return run;
      },
      py::arg("request_text"));

  py::class_<PredictionRun, std::shared_ptr<PredictionRun>>(
      m, "PlanPrediction",
      "What a given measurement program (e.g. a random one, to compare with plan()) predicts:\n"
      "observability indices, 1-sigma per parameter and the accuracy after calibration.")
      .def_property_readonly("indices", [](const PredictionRun& r) { return indices_dict(r.prediction.indices); },
                             "As CalibrationPlan.indices.")
      .def_property_readonly("predicted_accuracy_mm", [](const PredictionRun& r) { return r.prediction.predicted_accuracy_mm; },
                             "Predicted RMS per coordinate of the position error over the plan's candidates, mm.")
      .def_property_readonly("identifiable_geometric", [](const PredictionRun& r) { return r.prediction.identifiable_geometric; })
      .def_property_readonly(
          "parameters",
          [](const PredictionRun& r) {
            py::list out;
            for (const PlannedParameter& p : r.prediction.parameters) {
              py::dict d;
              d["leg"] = p.leg + 1;
              d["parameter"] = p.name;
              d["sigma"] = p.sigma;
              out.append(d);
            }
            return out;
          },
          "[{'leg' (1-based), 'parameter', 'sigma'}] as CalibrationPlan.parameters.");

  m.def(
      "_predict_plan",
      [](const std::string& request_text, const py::handle& targets, const py::object& reference) {
        const nlohmann::json request = io::parse_json_text(request_text);
        const PlanOptions options = io::plan_options_from_json(request);
        const Geometry nominal = io::geometry_or_preset(request);
        const Rows in = rows_of(targets, "targets_mm_deg", 6);
        std::vector<bool> is_reference(static_cast<size_t>(in.n), false);
        if (!reference.is_none()) {
          const std::vector<bool> mask = reference.cast<std::vector<bool>>();
          if (mask.size() != is_reference.size()) {
            throw InvalidInput("reference", std::to_string(mask.size()) + " entries",
                               "expected one per target (" + std::to_string(in.n) + ")");
          }
          is_reference = mask;
        }
        std::vector<PlannedStop> program(static_cast<size_t>(in.n));
        for (py::ssize_t k = 0; k < in.n; ++k) {
          PlannedStop& s = program[static_cast<size_t>(k)];
          s.target = pose_from_mm_deg(in.data + 6 * k);
          s.reference = is_reference[static_cast<size_t>(k)];
          const IkResult ik = inverse_kinematics(nominal, s.target, true);
          if (!ik.ok()) throw InvalidInput("targets_mm_deg/" + std::to_string(k), describe(*ik.failure), "not a reachable stop");
          s.q_mm = ik.q_mm;
        }
        auto run = std::make_shared<PredictionRun>();
        {
          py::gil_scoped_release release;
          time_and_direction(program, options);
          run->prediction = predict_plan(nominal, options, program, plan_candidates(nominal, options));
        }
        return run;
      },
      py::arg("request_text"), py::arg("targets"), py::arg("reference"));

  // ---- register --------------------------------------------------------------------------------
  py::class_<RegistrationRun, std::shared_ptr<RegistrationRun>>(
      m, "Registration",
      "A laser tracker registered to the machine (`hexaglide register`): the tracker frame T in the\n"
      "base frame B (p_B = R_BT·m_T + p_BT), the reflector offsets on the platform (frame P), the\n"
      "geometry fitted jointly, and the base-frame recording for diagnose().")
      .def_property_readonly(
          "tracker_to_base_mm_deg",
          [](const RegistrationRun& r) {
            py::array_t<double> out = new_rows(1, 6, true);
            pose_to_mm_deg(r.result.X_BT, out.mutable_data());
            return out;
          },
          "(6,) X_BT: p_BT x, y, z (mm, in B), then R_BT as rx, ry, rz (deg, R = Rz·Ry·Rx).")
      .def_property_readonly(
          "tracker_to_base_sigma",
          [](const RegistrationRun& r) {
            py::array_t<double> out = new_rows(1, 6, true);
            for (int j = 0; j < 6; ++j) out.mutable_data()[j] = j < 3 ? r.result.X_BT_sigma[j] : r.result.X_BT_sigma[j] * kDegPerRad;
            return out;
          },
          "(6,) 1-sigma of X_BT: x, y, z (mm), rotations about B's x, y, z (deg).")
      .def_property_readonly(
          "reflectors_P_mm",
          [](const RegistrationRun& r) {
            return stacked(r.result.reflector_P_mm, 3, [](const Vector3& v, double* row) {
              for (int j = 0; j < 3; ++j) row[j] = v[j];
            });
          },
          "(k, 3) reflector positions on the platform, frame P, mm.")
      .def_property_readonly(
          "reflectors_sigma_mm",
          [](const RegistrationRun& r) {
            return stacked(r.result.reflector_sigma_mm, 3, [](const Vector3& v, double* row) {
              for (int j = 0; j < 3; ++j) row[j] = v[j];
            });
          },
          "(k, 3) their 1-sigma per coordinate, mm.")
      .def_property_readonly(
          "geometry_delta",
          [](const RegistrationRun& r) {
            return py::array_t<double>(param::count, r.result.geometry_delta.data());
          },
          "(60,) geometric parameter deviations fitted jointly (columns: parameter_names(); mm, rad);\n"
          "zero if fit_geometry was False.")
      .def_property_readonly("identifiable_count", [](const RegistrationRun& r) { return r.result.identifiable_count; })
      .def_property_readonly("unidentifiable_count", [](const RegistrationRun& r) { return r.result.unidentifiable_count; })
      .def_property_readonly("residual_sigma_mm", [](const RegistrationRun& r) { return r.result.residual_sigma_mm; },
                             "Robust sigma per coordinate of the inlier residuals, mm.")
      .def_property_readonly("inlier_rms_mm", [](const RegistrationRun& r) { return r.result.inlier_rms_mm; })
      .def_property_readonly("measurements", [](const RegistrationRun& r) { return r.result.measurements; })
      .def_property_readonly("iterations", [](const RegistrationRun& r) { return r.result.iterations; })
      .def_property_readonly("converged", [](const RegistrationRun& r) { return r.result.converged; })
      .def_property_readonly(
          "rejected", [](const RegistrationRun& r) { return to_python(io::registration_to_json(r.result)["rejected"]); },
          "[{'stop' (1-based), 'reflector' (1-based), 'line', 'residual_mm'}]: the measurements given no weight.")
      .def_property_readonly("recording", [](const RegistrationRun& r) { return PyRecording{r.recording}; },
                             "The base-frame Recording of the platform origin (for diagnose()).")
      .def("to_json", [](const RegistrationRun& r) { return io::registration_to_json(r.result).dump(2); },
           "The registration JSON, as `hexaglide register --json` prints it.")
      .def("to_dict", [](const RegistrationRun& r) { return to_python(io::registration_to_json(r.result)); });

  m.def(
      "_register",
      [](const std::string& request_text) {
        const io::RegistrationRequest request = io::registration_request_from_json(io::parse_json_text(request_text));
        auto run = std::make_shared<RegistrationRun>();
        {
          py::gil_scoped_release release;
          run->result = register_instrument(request.nominal, request.recording, request.options);
        }
        run->recording = std::make_shared<const Recording>(run->result.recording);
        return run;
      },
      py::arg("request_text"));

  // ---- compensate ------------------------------------------------------------------------------
  py::class_<CompensationRun, std::shared_ptr<CompensationRun>>(
      m, "Compensation",
      "Corrections from a calibrated model (`hexaglide compensate`): corrected joint commands for\n"
      "poses visited in order, and the per-joint compensation tables and controller exports.\n"
      "Joint values in mm; poses as x, y, z (mm, in B), rx, ry, rz (deg).")
      .def_property_readonly(
          "targets_mm_deg",
          [](const CompensationRun& r) { return stacked(r.commands, 6, [](const CompensatedCommand& c, double* row) { pose_to_mm_deg(c.target, row); }); },
          "(n, 6) the poses asked for.")
      .def_property_readonly(
          "nominal_q_mm",
          [](const CompensationRun& r) {
            return stacked(r.commands, kLegCount, [](const CompensatedCommand& c, double* row) { joints_row(c.nominal_q_mm, row); });
          },
          "(n, 6) IK of the nominal geometry, mm.")
      .def_property_readonly(
          "q_mm",
          [](const CompensationRun& r) {
            return stacked(r.commands, kLegCount, [](const CompensatedCommand& c, double* row) { joints_row(c.corrected_q_mm, row); });
          },
          "(n, 6) the corrected joint commands for the real machine, mm.")
      .def_property_readonly(
          "direction",
          [](const CompensationRun& r) {
            return stacked(r.commands, kLegCount, [](const CompensatedCommand& c, double* row) { joints_row(c.direction, row); });
          },
          "(n, 6) direction of travel (±1) each joint used.")
      .def_property_readonly(
          "ok",
          [](const CompensationRun& r) {
            py::array_t<bool> out(static_cast<py::ssize_t>(r.commands.size()));
            for (size_t k = 0; k < r.commands.size(); ++k) out.mutable_data()[k] = !r.commands[k].failure;
            return out;
          },
          "(n,) bool: False where the pose is unreachable or beyond a stroke (see errors).")
      .def_property_readonly(
          "errors",
          [](const CompensationRun& r) {
            py::list out;
            for (const CompensatedCommand& c : r.commands) {
              if (c.failure) out.append(describe(*c.failure));
              else out.append(py::none());
            }
            return out;
          },
          "Per pose: None, or the core's sentence why no command exists.")
      .def_property_readonly("formats", [](const CompensationRun& r) { return r.request.formats; })
      .def_property_readonly(
          "table_nominal_mm",
          [](const CompensationRun& r) {
            const auto& t = r.exported.tables;
            return stacked(t, static_cast<int>(t[0].nominal_mm.size()), [](const JointCompensationTable& j, double* row) {
              std::copy(j.nominal_mm.begin(), j.nominal_mm.end(), row);
            });
          },
          "(6, rows) commanded (nominal) joint positions of each joint's table, ascending, mm.")
      .def_property_readonly(
          "table_forward_trim_mm",
          [](const CompensationRun& r) {
            const auto& t = r.exported.tables;
            return stacked(t, static_cast<int>(t[0].nominal_mm.size()), [](const JointCompensationTable& j, double* row) {
              std::copy(j.forward_trim_mm.begin(), j.forward_trim_mm.end(), row);
            });
          },
          "(6, rows) trim added to the motor command while the joint travels towards +q, mm.")
      .def_property_readonly(
          "table_reverse_trim_mm",
          [](const CompensationRun& r) {
            const auto& t = r.exported.tables;
            return stacked(t, static_cast<int>(t[0].nominal_mm.size()), [](const JointCompensationTable& j, double* row) {
              std::copy(j.reverse_trim_mm.begin(), j.reverse_trim_mm.end(), row);
            });
          },
          "(6, rows) trim while it travels towards −q, mm.")
      .def_property_readonly(
          "table_interpolation_error_mm",
          [](const CompensationRun& r) {
            py::array_t<double> out(kLegCount);
            for (int i = 0; i < kLegCount; ++i) out.mutable_data()[i] = r.exported.tables[i].interpolation_error_mm;
            return out;
          },
          "(6,) largest |interpolated − exact| trim at the grid midpoints, mm.")
      .def_property_readonly("joint_zero_offset_mm", [](const CompensationRun& r) { return joint_row(r.exported.joint_zero_offset_mm); },
                             "(6,) joint zero offsets of the model (they are in the tables), mm.")
      .def_property_readonly("calibrated_geometry", [](const CompensationRun& r) { return wrap(r.exported.calibrated); },
                             "The calibrated geometry without the joint zeros.")
      .def_property_readonly("pose_dependent", [](const CompensationRun& r) { return r.exported.split.pose_dependent; },
                             "Terms no per-joint table can hold (compliance), one sentence each.")
      .def_property_readonly(
          "files",
          [](const CompensationRun& r) {
            py::dict d;
            const nlohmann::json e = io::compensation_export_to_json(r.exported, r.request.formats, "/formats");
            for (const nlohmann::json& f : e["files"]) d[py::str(f["file_name"].get<std::string>())] = f["text"].get<std::string>();
            return d;
          },
          "{file name: text} of the asked formats' export files (what `--export F --out-dir DIR` writes).")
      .def("to_json", [](const CompensationRun& r) { return cli_compensation_json(r).dump(2); },
           "{'commands'?, 'export'?} as `hexaglide compensate ... --json` prints it ('commands' when poses\n"
           "were given, 'export' when formats were).")
      .def("to_dict", [](const CompensationRun& r) { return to_python(cli_compensation_json(r)); })
      .def("commands_csv", [](const CompensationRun& r) { return io::compensated_commands_csv(r.commands); },
           "The commands as CSV, as `hexaglide compensate --poses FILE` prints them.");

  m.def(
      "_compensate",
      [](const std::string& request_text, const py::object& poses, bool with_export) {
        nlohmann::json request = io::parse_json_text(request_text);
        if (!poses.is_none()) {
          // The array becomes the request's pose list, read (and limited) by the API's reader.
          const Rows p = rows_of(poses, "poses_mm_deg", 6);
          nlohmann::json list = nlohmann::json::array();
          for (py::ssize_t k = 0; k < p.n; ++k) {
            const double* row = p.data + 6 * k;
            list.push_back({{"position_mm", {row[0], row[1], row[2]}}, {"rotation_deg", {row[3], row[4], row[5]}}});
          }
          if (request.is_object()) request["poses"] = std::move(list);
        }
        auto run = std::make_shared<CompensationRun>();
        run->request = io::compensation_request_from_json(request);
        run->with_export = with_export;
        {
          py::gil_scoped_release release;
          if (!run->request.poses.empty()) {
            run->commands = compensate_poses(run->request.nominal, run->request.model.model, run->request.poses,
                                             run->request.context);
          }
          run->exported = compensation_export(run->request.nominal, run->request.model.model, run->request.tables,
                                              run->request.reference_temperature_C);
        }
        return run;
      },
      py::arg("request_text"), py::arg("poses"), py::arg("with_export"));
  m.def(
      "export_formats",
      []() {
        py::list out;
        for (const io::ControllerExportFormat& f : io::controller_export_formats()) {
          py::dict d;
          d["name"] = f.name;
          d["description"] = f.description;
          d["manual_section"] = f.manual_section;
          out.append(d);
        }
        return out;
      },
      "The controller export formats compensate() can write: [{'name', 'description', 'manual_section'}].");
}

}  // namespace hexaglide::python
