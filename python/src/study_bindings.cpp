// study and paper_study: tolerance study requests through the io reader, results as arrays.
#include <chrono>
#include <memory>
#include <nlohmann/json.hpp>

#include "bindings.hpp"
#include "hexaglide/io/geometry_json.hpp"
#include "hexaglide/io/json_reader.hpp"
#include "hexaglide/io/study_json.hpp"
#include "hexaglide/study/paper_reference.hpp"

namespace hexaglide::python {

namespace {

constexpr const char* kRows[6] = {"dx_mm", "dy_mm", "dz_mm", "rx_deg", "ry_deg", "rz_deg"};

struct StudyRun {
  io::StudyRequest request;
  StudyResult study;
  std::optional<FirstOrderResult> first_order;
  bool first_order_cancelled = false;  // the progress callback stopped the first-order part
  double wall_s = 0.0;
};

// (n, 6) array of a per-pose Vector6 in mm and rad, returned in mm and degrees.
template <class Poses, class Field>
py::array_t<double> mm_deg_rows(const Poses& poses, Field field) {
  py::array_t<double> out = new_rows(static_cast<py::ssize_t>(poses.size()), 6, false);
  double* p = out.mutable_data();
  for (size_t k = 0; k < poses.size(); ++k) {
    const Vector6 v = field(poses[k]);
    for (int j = 0; j < 6; ++j) p[6 * k + j] = j < 3 ? v[j] : v[j] * kDegPerRad;
  }
  return out;
}

template <class T, class Poses, class Field>
py::array_t<T> per_pose(const Poses& poses, Field field) {
  py::array_t<T> out(std::vector<py::ssize_t>{static_cast<py::ssize_t>(poses.size())});
  for (size_t k = 0; k < poses.size(); ++k) out.mutable_data()[k] = static_cast<T>(field(poses[k]));
  return out;
}

std::shared_ptr<StudyRun> run_study(io::StudyRequest request, bool first_order, const py::object& progress) {
  auto run = std::make_shared<StudyRun>();
  run->request = std::move(request);
  ProgressBridge bridge(progress);
  {
    py::gil_scoped_release release;
    const auto t0 = std::chrono::steady_clock::now();
    run->study = run_tolerance_study(run->request.geometry, run->request.workspace, run->request.options,
                                     [&bridge](int done, int total) { return bridge(done, total); });
    run->wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    if (first_order && !run->study.cancelled) {
      // The same callable reports the first-order poses (done, total) after the Monte Carlo ones.
      FirstOrderResult f = first_order_propagation(run->request.geometry, run->request.workspace,
                                                   run->request.options.tolerances,
                                                   [&bridge](int done, int total) { return bridge(done, total); });
      if (f.cancelled) run->first_order_cancelled = true;
      else run->first_order = std::move(f);
    }
  }
  bridge.rethrow_if_failed();
  return run;
}

py::dict paper_table_dict(StudySource source) {
  const PaperTable& t = paper_table(source);
  py::dict d;
  d["title"] = t.title;
  for (int j = 0; j < 6; ++j) {
    py::dict row;
    row["max"] = t.statistics[j].max;
    row["mean"] = t.statistics[j].mean;
    row["s"] = t.statistics[j].s;
    d[kRows[j]] = row;
  }
  return d;
}

// The paper's set-up as a study request (the CLI's `hexaglide study --source S`): the 13 × 13
// grid at the home height, the source's ISO 2768-f tolerances.
nlohmann::json paper_request(const PyGeometry& g, StudySource source) {
  const WorkspaceGrid grid = paper_grid(g.geometry->home.position_B_mm.z());
  auto axis = [](const GridAxis& a) { return nlohmann::json{{"min", a.min_mm}, {"max", a.max_mm}, {"step", a.step_mm}}; };
  const Vector3 r = grid.rotation_rad * kDegPerRad;
  return {{"geometry", io::geometry_to_json(*g.geometry)},
          {"tolerances", io::tolerances_to_json(paper_tolerances(source))},
          {"workspace",
           {{"grid", {{"x_mm", axis(grid.x)}, {"y_mm", axis(grid.y)}, {"z_mm", axis(grid.z)},
                      {"rotation_deg", {r.x(), r.y(), r.z()}}}}}}};
}

}  // namespace

void register_study(py::module_& m) {
  py::class_<StudyRun, std::shared_ptr<StudyRun>>(
      m, "StudyResult",
      "A Monte Carlo tolerance study (and its first-order bounds). Per-pose arrays are in workspace\n"
      "order (a grid: x fastest, then y, then z; see grid_shape and as_grid). Deviations are of the\n"
      "platform pose in the base frame B: dx, dy, dz in mm, rx, ry, rz in degrees.")
      .def_property_readonly("grid_shape", [](const StudyRun& r) {
        return py::make_tuple(r.request.workspace.nx, r.request.workspace.ny, r.request.workspace.nz);
      }, "(nx, ny, nz) for a grid workspace, (n, 1, 1) for a pose list.")
      .def_property_readonly("nominal_poses_mm_deg", [](const StudyRun& r) {
        return mm_deg_rows(r.study.poses, [](const PoseStudy& p) { return p.nominal.components(); });
      }, "(n, 6): the workspace poses (x, y, z mm in B; rx, ry, rz deg).")
      .def_property_readonly("max_abs_deviation_mm_deg", [](const StudyRun& r) {
        return mm_deg_rows(r.study.poses, [](const PoseStudy& p) { return p.max_abs_deviation; });
      }, "(n, 6): per pose, the max over samples of |deviation| per component (mm, deg).")
      .def_property_readonly("worst_sample_deviation_mm_deg", [](const StudyRun& r) {
        return mm_deg_rows(r.study.poses, [](const PoseStudy& p) { return p.worst_sample_deviation; });
      }, "(n, 6): signed deviation of the sample with the largest horizontal deviation (mm, deg).")
      .def_property_readonly("worst_sample", [](const StudyRun& r) {
        return per_pose<std::int32_t>(r.study.poses, [](const PoseStudy& p) { return p.worst_sample; });
      }, "(n,) index of that sample (-1 if none converged).")
      .def_property_readonly("failed_samples", [](const StudyRun& r) {
        return per_pose<std::int32_t>(r.study.poses, [](const PoseStudy& p) { return p.failed_samples; });
      }, "(n,) samples whose FK did not converge (excluded from the maxima).")
      .def_property_readonly("statistics", [](const StudyRun& r) {
        return to_python(io::statistics_to_json(r.study.statistics));
      }, "{'dx_mm': {'max', 'mean', 's'}, ..., 'rz_deg': {...}}: the paper's Tables 3-6 statistics\n"
         "of each component's per-pose field (s with N − 1).")
      .def_property_readonly("total_failed_samples", [](const StudyRun& r) { return r.study.total_failed_samples; })
      .def_property_readonly("cancelled", [](const StudyRun& r) { return r.study.cancelled || r.first_order_cancelled; },
                             "True if the progress callback stopped the study: in the Monte Carlo part (statistics\n"
                             "then not computed) or in the first-order part (first-order arrays then None).")
      .def_property_readonly("wall_s", [](const StudyRun& r) { return r.wall_s; },
                             "Wall time of the Monte Carlo study in the core, s (not reproducible).")
      .def_property_readonly("samples_per_pose", [](const StudyRun& r) { return r.request.options.samples_per_pose; })
      .def_property_readonly("seed", [](const StudyRun& r) { return r.request.options.seed; })
      .def_property_readonly("first_order_worst_case_mm_deg", [](const StudyRun& r) -> py::object {
        if (!r.first_order) return py::none();
        return mm_deg_rows(r.first_order->poses, [](const FirstOrderPose& p) { return p.worst_case; });
      }, "(n, 6) first-order interval bound per component (mm, deg), or None.")
      .def_property_readonly("first_order_rms_mm_deg", [](const StudyRun& r) -> py::object {
        if (!r.first_order) return py::none();
        return mm_deg_rows(r.first_order->poses, [](const FirstOrderPose& p) { return p.rms; });
      }, "(n, 6) first-order RMS per component for the study's distributions (mm, deg), or None.")
      .def_property_readonly("worst_case_horizontal_mm", [](const StudyRun& r) -> py::object {
        if (!r.first_order) return py::none();
        return per_pose<double>(r.first_order->poses, [](const FirstOrderPose& p) { return p.worst_case_horizontal_mm; });
      }, "(n,) first-order worst-case horizontal deviation |(dx, dy)| over the tolerance set, mm, or None.")
      .def_property_readonly("horizontal_amplification", [](const StudyRun& r) -> py::object {
        if (!r.first_order) return py::none();
        return per_pose<double>(r.first_order->poses, [](const FirstOrderPose& p) { return p.horizontal_amplification; });
      }, "(n,) worst-case horizontal deviation per mm of the largest length tolerance (mm/mm), or None.")
      .def("to_json", [](const StudyRun& r) {
        return io::study_result_to_json(r.request, r.study, r.first_order ? &*r.first_order : nullptr).dump(2);
      }, "The study result JSON (io::study_result_to_json), as `hexaglide study --request FILE --json`\n"
         "prints it (the CLI adds 'wall_ms').")
      .def("to_dict", [](const StudyRun& r) {
        return to_python(io::study_result_to_json(r.request, r.study, r.first_order ? &*r.first_order : nullptr));
      });

  m.def(
      "_study",
      [](const std::string& request_text, bool first_order, const py::object& progress) {
        return run_study(io::study_request_from_json(io::parse_json_text(request_text)), first_order, progress);
      },
      py::arg("request_text"), py::arg("first_order"), py::arg("progress"));
  m.def(
      "_paper_study_request",
      [](const PyGeometry& g, const std::string& source) {
        return paper_request(g, study_source_from_string(source, "source")).dump();
      },
      py::arg("geometry"), py::arg("source"));
  m.def(
      "paper_table", [](const std::string& source) { return paper_table_dict(study_source_from_string(source, "source")); },
      py::arg("source"),
      "The paper's published table for a source ('bar_length' Table 3, 'axis_position' 4,\n"
      "'axis_orientation' 5, 'combined' 6): {'title', 'dx_mm': {'max', 'mean', 's'}, ...} in mm and deg.");
  m.def(
      "paper_tolerances",
      [](const std::string& source) {
        return to_python(io::tolerances_to_json(paper_tolerances(study_source_from_string(source, "source"))));
      },
      py::arg("source"), "The ISO 2768-f tolerances of a paper source as a study request's 'tolerances' object.");
  m.attr("STUDY_SOURCES") = py::make_tuple(to_string(StudySource::bar_length), to_string(StudySource::axis_position),
                                           to_string(StudySource::axis_orientation), to_string(StudySource::combined));
}

}  // namespace hexaglide::python
