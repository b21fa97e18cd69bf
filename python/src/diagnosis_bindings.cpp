// Recordings (CSV), diagnose and synth: the CLI's calls, results as typed objects and arrays.
#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <nlohmann/json.hpp>
#include <tuple>

#include "bindings.hpp"
#include "hexaglide/commissioning/machine_simulation.hpp"
#include "hexaglide/diagnosis/diagnosis.hpp"
#include "hexaglide/diagnosis/recording_synthesis.hpp"
#include "hexaglide/io/diagnosis_json.hpp"
#include "hexaglide/io/json_reader.hpp"
#include "hexaglide/io/recording_csv.hpp"
#include "hexaglide/io/recording_synthesis_json.hpp"
#include "hexaglide/io/study_json.hpp"
#include "hexaglide/io/trace_assembly_json.hpp"
#include "hexaglide/study/paper_reference.hpp"

namespace hexaglide::python {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

struct DiagnosisRun {
  std::shared_ptr<const Recording> recording;
  Geometry nominal;
  Diagnosis diagnosis;
};

struct MachineRun {
  SimulatedMachine machine;
};

struct SynthesisRun {
  SynthesizedRecording synthesized;
  std::shared_ptr<const Recording> recording;
  std::string comment;
};

// A per-stop list of rows (or null) from the diagnosis JSON as an (n, width) array, NaN for null.
py::array_t<double> rows_from_json(const nlohmann::json& list, int width) {
  py::array_t<double> out = new_rows(static_cast<py::ssize_t>(list.size()), width, false);
  double* p = out.mutable_data();
  for (size_t k = 0; k < list.size(); ++k) {
    for (int j = 0; j < width; ++j) {
      const nlohmann::json& row = list[k];
      p[k * width + j] = row.is_array() && row[j].is_number() ? row[j].get<double>() : kNaN;
    }
  }
  return out;
}

const nlohmann::json& stage_of(const nlohmann::json& report, const std::string& stage) {
  if (stage != "baseline" && stage != "geometry" && stage != "final") {
    throw InvalidInput("stage", stage, "expected 'baseline', 'geometry' or 'final'");
  }
  return report.at(stage);
}

}  // namespace

void register_diagnosis(py::module_& m) {
  py::class_<PyRecording>(m, "Recording",
                          "A measured recording (../shared/formats/recording.md): commanded joints and\n"
                          "measured platform poses per stop, in execution order. Immutable.")
      .def_static(
          "from_csv",
          [](const std::string& text) {
            return PyRecording{std::make_shared<const Recording>(io::recording_from_csv(text))};
          },
          py::arg("text"),
          "Reads CSV text. Raises InvalidInput whose pointer is 'line N, column NAME'.")
      .def("to_csv",
           [](const PyRecording& r, const std::string& comment) { return io::recording_to_csv(*r.recording, comment); },
           py::arg("comment") = "", "The recording as CSV text (comment lines first, '# ' prefixed).")
      .def("__len__", [](const PyRecording& r) { return r.recording->stops.size(); })
      .def_property_readonly(
          "q_mm",
          [](const PyRecording& r) {
            const auto& stops = r.recording->stops;
            py::array_t<double> out = new_rows(static_cast<py::ssize_t>(stops.size()), kLegCount, false);
            for (size_t k = 0; k < stops.size(); ++k) {
              for (int i = 0; i < kLegCount; ++i) out.mutable_data()[k * kLegCount + i] = stops[k].q_mm[i];
            }
            return out;
          },
          "(n, 6) commanded joint travel per stop, mm.")
      .def_property_readonly(
          "measured_pose_mm_deg",
          [](const PyRecording& r) {
            const auto& stops = r.recording->stops;
            py::array_t<double> out = new_rows(static_cast<py::ssize_t>(stops.size()), 6, false);
            for (size_t k = 0; k < stops.size(); ++k) {
              for (int j = 0; j < 6; ++j) {
                const double v = stops[k].measured_pose[j];
                out.mutable_data()[k * 6 + j] = !stops[k].measured[j] ? kNaN : j < 3 ? v : v * kDegPerRad;
              }
            }
            return out;
          },
          "(n, 6) measured pose per stop: x, y, z (mm, platform origin in B), rx, ry, rz (deg);\n"
          "NaN where a component was not measured.")
      .def_property_readonly(
          "time_s",
          [](const PyRecording& r) -> py::object {
            if (!r.recording->has_time()) return py::none();
            return py::array_t<double>(static_cast<py::ssize_t>(r.recording->time_s.size()), r.recording->time_s.data());
          },
          "(n,) seconds since the start, or None if not recorded.")
      .def_property_readonly(
          "covariates",
          [](const PyRecording& r) {
            py::dict d;
            for (const Covariate& c : r.recording->covariates) {
              d[py::str(c.name)] = py::array_t<double>(static_cast<py::ssize_t>(c.values.size()), c.values.data());
            }
            return d;
          },
          "{name: (n,) array} of the other numeric columns (temp_C, load_N, ...).");

  py::class_<DiagnosisRun, std::shared_ptr<DiagnosisRun>>(
      m, "Diagnosis",
      "A recording diagnosed against the nominal geometry: residuals located, geometry calibrated,\n"
      "missing physics named. Everything is in to_json() / to_dict() (io::diagnosis_to_json, the\n"
      "same as `hexaglide diagnose --json`); lengths mm, angles deg, legs 1-based there.")
      .def_property_readonly("stops", [](const DiagnosisRun& r) { return r.diagnosis.stops; })
      .def_property_readonly("training_stops", [](const DiagnosisRun& r) { return r.diagnosis.training_stops; })
      .def_property_readonly("heldout_stops", [](const DiagnosisRun& r) { return r.diagnosis.heldout_stops; })
      .def_property_readonly("cancelled", [](const DiagnosisRun& r) { return r.diagnosis.cancelled; })
      .def_property_readonly("predicted_accuracy_mm", [](const DiagnosisRun& r) { return r.diagnosis.predicted_accuracy_mm; },
                             "The calibrated model's held-out RMS per coordinate, mm.")
      .def_property_readonly(
          "heldout_rms_mm",
          [](const DiagnosisRun& r) { return to_python(io::diagnosis_to_json(r.diagnosis, r.nominal)["heldout_rms_mm"]); },
          "{'nominal', 'geometry', 'final'}: RMS per coordinate of the held-out stops' position residual, mm.")
      .def_property_readonly(
          "findings",
          [](const DiagnosisRun& r) {
            return to_python(io::diagnosis_to_json(r.diagnosis, r.nominal, {false})["findings"]);
          },
          "The kept effects: [{'effect', 'legs' (1-based), 'parameters', 'uncertainty', ...}].")
      .def_property_readonly("calibrated_geometry", [](const DiagnosisRun& r) { return wrap(r.diagnosis.calibrated_geometry); })
      .def(
          "position_residual_mm",
          [](const DiagnosisRun& r, const std::string& stage) {
            const nlohmann::json report = io::diagnosis_to_json(r.diagnosis, r.nominal);
            return rows_from_json(stage_of(report, stage)["per_stop"]["position_residual_mm"], 3);
          },
          py::arg("stage") = "baseline",
          "(n, 3) measured − predicted platform position per stop (mm, base frame B) of the stage's\n"
          "model: 'baseline' (nominal geometry), 'geometry' (calibrated) or 'final' (with effects);\n"
          "NaN where not measured or the prediction did not converge.")
      .def(
          "joint_residual_mm",
          [](const DiagnosisRun& r, const std::string& stage) {
            const nlohmann::json report = io::diagnosis_to_json(r.diagnosis, r.nominal);
            return rows_from_json(stage_of(report, stage)["per_stop"]["joint_residual_mm"], kLegCount);
          },
          py::arg("stage") = "baseline",
          "(n, 6) the pose residual mapped to the joints through J_q_x (mm per leg); NaN where invalid.")
      .def(
          "to_json",
          [](const DiagnosisRun& r, bool include_per_stop) {
            return io::diagnosis_to_json(r.diagnosis, r.nominal, {include_per_stop}).dump(2);
          },
          py::arg("include_per_stop") = true, "The report, as `hexaglide diagnose --json` prints it.")
      .def(
          "to_dict",
          [](const DiagnosisRun& r, bool include_per_stop) {
            return to_python(io::diagnosis_to_json(r.diagnosis, r.nominal, {include_per_stop}));
          },
          py::arg("include_per_stop") = true)
      .def(
          "calibrated_model_json",
          [](const DiagnosisRun& r) { return io::calibrated_model_to_json(r.diagnosis, r.nominal).dump(2); },
          "The calibrated model (as `hexaglide diagnose --save-model FILE` writes it).");

  m.def(
      "_diagnose",
      [](const PyRecording& recording, const PyGeometry& nominal, const py::object& heldout_fraction,
         const py::object& screw_lead_mm, int threads, const py::object& progress) {
        auto run = std::make_shared<DiagnosisRun>();
        run->recording = recording.recording;
        run->nominal = *nominal.geometry;
        DiagnosisOptions options;
        if (!heldout_fraction.is_none()) options.heldout_fraction = heldout_fraction.cast<double>();
        if (!screw_lead_mm.is_none()) options.screw_lead_mm = screw_lead_mm.cast<double>();
        options.calibration.threads = threads;
        ProgressBridge bridge(progress);
        {
          py::gil_scoped_release release;
          run->diagnosis = diagnose(*run->recording, run->nominal, options,
                                    [&bridge](double fraction, const std::string& stage) { return bridge(fraction, stage); });
        }
        bridge.rethrow_if_failed();
        return run;
      },
      py::arg("recording"), py::arg("geometry"), py::arg("heldout_fraction"), py::arg("screw_lead_mm"),
      py::arg("threads"), py::arg("progress"));

  m.def(
      "_assemble",
      [](const std::string& body_text) {
        const nlohmann::json body = io::parse_json_text(body_text);
        nlohmann::json out;
        {
          py::gil_scoped_release release;
          out = io::assemble_recording_from_json(body);
        }
        const std::string csv = out["recording_csv"].get<std::string>();
        return py::make_tuple(csv, out["report"].dump(2),
                              PyRecording{std::make_shared<const Recording>(io::recording_from_csv(csv))});
      },
      py::arg("body_text"),
      "Internal: POST /api/v1/recordings/assemble's reader and assembly; (recording CSV, report JSON, Recording).");

  py::class_<MachineRun, std::shared_ptr<MachineRun>>(
      m, "SimulatedMachine",
      "The real machine behind a synthesized recording (Synthesis.machine()), able to run any motor\n"
      "commands: its real geometry, joint zeros, backlash, lead errors and drift with running time,\n"
      "simulated on their own (not by the diagnosis' effect classes). The check of a compensation.")
      .def_property_readonly("geometry", [](const MachineRun& r) { return wrap(r.machine.geometry); },
                             "The real geometry (joint zeros apart).")
      .def(
          "run",
          [](const MachineRun& r, const py::handle& commands, long long seed, bool record_rotation) {
            const Rows in = rows_of(commands, "motor_commands_mm", kLegCount);
            if (seed < 0) throw InvalidInput("seed", std::to_string(seed), "must be >= 0");
            std::vector<JointVector> q(static_cast<size_t>(in.n));
            for (py::ssize_t k = 0; k < in.n; ++k) q[static_cast<size_t>(k)] = Eigen::Map<const JointVector>(in.data + kLegCount * k);
            MachineRunOptions o;
            o.seed = static_cast<std::uint64_t>(seed);
            o.record_rotation = record_rotation;
            Recording recording;
            {
              py::gil_scoped_release release;
              recording = run_machine(r.machine, q, o);
            }
            return PyRecording{std::make_shared<const Recording>(std::move(recording))};
          },
          py::arg("motor_commands_mm"), py::arg("seed") = 1, py::arg("record_rotation") = true,
          "Runs (n, 6) motor commands (mm) in order from home and measures each stop (5 µm per coordinate,\n"
          "5e-5 rad per angle, 20 mm/s, 8 s dwell: the core's MachineRunOptions defaults): a Recording\n"
          "whose q_mm are the commands. Raises InvalidInput('/commands/<k>') when the real machine\n"
          "cannot assemble at a command. Releases the GIL.");

  py::class_<SynthesisRun, std::shared_ptr<SynthesisRun>>(
      m, "Synthesis",
      "A synthetic recording and its hidden truth (`hexaglide synth`).")
      .def_property_readonly("recording", [](const SynthesisRun& r) { return PyRecording{r.recording}; })
      .def_property_readonly("cancelled", [](const SynthesisRun& r) { return r.synthesized.cancelled; },
                             "True if the progress callback stopped it: the recording holds the stops done.")
      .def_property_readonly("real_geometry", [](const SynthesisRun& r) { return wrap(r.synthesized.truth.geometry); },
                             "The simulated machine's real geometry (part of the truth).")
      .def("to_csv", [](const SynthesisRun& r) { return io::recording_to_csv(*r.recording, r.comment); },
           "The recording CSV, byte for byte what `hexaglide synth --out FILE` writes.")
      .def("to_json", [](const SynthesisRun& r) { return io::synthesis_truth_document(r.synthesized.truth).dump(2); },
           "The truth JSON, as `hexaglide synth --truth FILE` writes it.")
      .def("to_dict", [](const SynthesisRun& r) { return to_python(io::synthesis_truth_document(r.synthesized.truth)); })
      .def(
          "machine",
          [](const SynthesisRun& r) {
            auto run = std::make_shared<MachineRun>();
            run->machine = simulated_machine(r.synthesized.truth);
            return run;
          },
          "The simulated real machine (SimulatedMachine). Raises InvalidInput('/effects/<k>/effect') for\n"
          "compliance (it needs the load statics this simulator does not model); thermal_growth sizes are\n"
          "read as mm per hour of running time.");

  m.def(
      "_synth",
      [](const PyGeometry& nominal, const std::vector<std::tuple<std::string, std::vector<int>, double>>& effects,
         const std::string& geometric_errors_text, double joint_zero_tolerance_mm, long long seed, long long stops,
         const std::string& pattern, const py::object& noise_mm, const py::object& rotation_noise_deg,
         bool record_rotation, bool record_temperature, bool record_load, const py::object& screw_lead_mm,
         const py::object& progress) {
        SynthesisOptions o;
        if (seed < 0) throw InvalidInput("seed", std::to_string(seed), "must be >= 0");
        o.seed = static_cast<std::uint64_t>(seed);
        // The range (1..1e6) is the core's check; this only keeps the value inside an int.
        o.stops = static_cast<int>(std::clamp<long long>(stops, -1, 1LL << 30));
        o.pattern = trajectory_pattern_from_string(pattern, "pattern");
        if (geometric_errors_text == "iso2768-f") {
          o.geometric_errors = paper_tolerances(StudySource::combined);
        } else if (geometric_errors_text != "none") {
          o.geometric_errors = io::tolerances_from_json(io::parse_json_text(geometric_errors_text), "/geometric_errors");
        }
        o.geometric_errors.joint_zero_offset_mm = joint_zero_tolerance_mm;
        if (!noise_mm.is_none()) o.position_noise_mm = noise_mm.cast<double>();
        if (!rotation_noise_deg.is_none()) o.rotation_noise_rad = rotation_noise_deg.cast<double>() * kRadPerDeg;
        o.record_rotation = record_rotation;
        o.record_temperature = record_temperature;
        o.record_load = record_load;
        if (!screw_lead_mm.is_none()) o.screw_lead_mm = screw_lead_mm.cast<double>();
        for (const auto& [name, legs_1_based, size] : effects) {
          HiddenEffect h{name, {}, size};
          for (int leg : legs_1_based) h.legs.push_back(leg - 1);
          o.effects.push_back(std::move(h));
        }
        auto run = std::make_shared<SynthesisRun>();
        ProgressBridge bridge(progress);
        {
          py::gil_scoped_release release;
          // The core reports every stop; Python hears about every 1/200 of them (and the last).
          run->synthesized = synthesize_recording(*nominal.geometry, o, [&bridge](int done, int total) {
            const int stride = std::max(1, total / 200);
            return (done % stride != 0 && done != total) || bridge(done, total);
          });
        }
        bridge.rethrow_if_failed();
        run->recording = std::make_shared<const Recording>(run->synthesized.recording);
        run->comment = "synthetic Hexaglide recording: hexaglide synth, " + nominal.geometry->name + ", seed " +
                       std::to_string(o.seed) + ", pattern " + to_string(o.pattern) + ", " + std::to_string(o.stops) +
                       " stops";
        return run;
      },
      py::arg("geometry"), py::arg("effects"), py::arg("geometric_errors"), py::arg("joint_zero_tolerance_mm"),
      py::arg("seed"), py::arg("stops"), py::arg("pattern"), py::arg("noise_mm"), py::arg("rotation_noise_deg"),
      py::arg("record_rotation"), py::arg("record_temperature"), py::arg("record_load"), py::arg("screw_lead_mm"),
      py::arg("progress"));
}

}  // namespace hexaglide::python
