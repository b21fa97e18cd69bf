// move, spiral and the workspace maps: the motion requests through the io readers, results as arrays.
#include <cmath>
#include <limits>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "bindings.hpp"
#include "hexaglide/io/json_reader.hpp"
#include "hexaglide/io/motion_json.hpp"

namespace hexaglide::python {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

struct SampleArrays {
  py::array_t<double> time_fraction, q_mm, poses_mm_deg;
  py::array_t<std::int32_t> fk_iterations;
};

struct MoveRun {
  io::MotionRequest request;
  MoveEvaluation evaluation;
  SampleArrays samples;  // built once, after the move
};

struct SpiralRun {
  io::SpiralRequest request;
  SpiralResult result;
};

struct DeviationMapRun {
  io::MapRequest request;
  DeviationMap map;
};

struct ConditioningMapRun {
  io::MapRequest request;
  ConditioningMap map;
};

py::array_t<double> values(size_t n) { return py::array_t<double>(static_cast<py::ssize_t>(n)); }

// Per-sample arrays of a list of motion samples (all legs of a spiral concatenated).

SampleArrays sample_arrays(const std::vector<const MotionSample*>& samples) {
  const py::ssize_t n = static_cast<py::ssize_t>(samples.size());
  SampleArrays a{values(samples.size()), new_rows(n, kLegCount, false), new_rows(n, 6, false),
                 py::array_t<std::int32_t>(n)};
  for (py::ssize_t k = 0; k < n; ++k) {
    const MotionSample& s = *samples[k];
    a.time_fraction.mutable_data()[k] = s.time_fraction;
    for (int i = 0; i < kLegCount; ++i) a.q_mm.mutable_data()[kLegCount * k + i] = s.q_mm[i];
    pose_to_mm_deg(s.X_BP, a.poses_mm_deg.mutable_data() + 6 * k);
    a.fk_iterations.mutable_data()[k] = s.fk_iterations;
  }
  return a;
}

std::vector<const MotionSample*> samples_of(const MotionPath& path) {
  std::vector<const MotionSample*> out;
  for (const MotionSample& s : path.samples) out.push_back(&s);
  return out;
}

py::dict sample_dict(const SampleArrays& a) {
  py::dict d;
  d["time_fraction"] = a.time_fraction;
  d["q_mm"] = a.q_mm;
  d["poses_mm_deg"] = a.poses_mm_deg;
  d["fk_iterations"] = a.fk_iterations;
  return d;
}

py::object deviation_dict(const PathDeviation& d) { return to_python(io::path_deviation_to_json(d)); }

// A per-goal (or per-point) field as an (n,) array, NaN where the point has no value.
template <class Points, class Field>
py::array_t<double> field_array(const Points& points, Field field) {
  py::array_t<double> out = values(points.size());
  for (size_t k = 0; k < points.size(); ++k) out.mutable_data()[k] = points[k].ok() ? field(points[k]) : kNaN;
  return out;
}

template <class Points>
py::array_t<bool> ok_array(const Points& points) {
  py::array_t<bool> out(static_cast<py::ssize_t>(points.size()));
  for (size_t k = 0; k < points.size(); ++k) out.mutable_data()[k] = points[k].ok();
  return out;
}

py::array_t<double> positions_of(const Workspace& ws) {
  py::array_t<double> out = new_rows(static_cast<py::ssize_t>(ws.poses.size()), 6, false);
  for (size_t k = 0; k < ws.poses.size(); ++k) pose_to_mm_deg(ws.poses[k], out.mutable_data() + 6 * k);
  return out;
}

py::tuple grid_shape(int nx, int ny, int nz) { return py::make_tuple(nx, ny, nz); }

}  // namespace

void register_motion(py::module_& m) {
  // ---- one move --------------------------------------------------------------------------------
  py::class_<MoveRun, std::shared_ptr<MoveRun>>(
      m, "Move",
      "One sampled move (`hexaglide motion`): a joint-space move (joints blended, platform pose by FK)\n"
      "or a task-space straight line (pose interpolated, joints by IK). Per-sample arrays in sample\n"
      "order; a failed move holds the samples before the failure. Poses: x, y, z of the platform\n"
      "origin in B (mm), rx, ry, rz (deg), R_BP = Rz·Ry·Rx.")
      .def_property_readonly("status", [](const MoveRun& r) {
        return std::string(to_string(r.evaluation.path.ok() ? MotionStatus::ok : r.evaluation.path.failure->status));
      }, "'ok', 'start_unreachable', 'goal_unreachable', 'pose_unreachable' or 'fk_failed'.")
      .def_property_readonly("ok", [](const MoveRun& r) { return r.evaluation.path.ok(); })
      .def_property_readonly("reason", [](const MoveRun& r) -> py::object {
        if (r.evaluation.path.ok()) return py::none();
        return py::str(describe(*r.evaluation.path.failure, r.request.options.steps));
      }, "The core's sentence why the move failed, or None.")
      .def_property_readonly("time_fraction", [](const MoveRun& r) { return r.samples.time_fraction; },
                             "(n,) s = k/steps of each sample.")
      .def_property_readonly("q_mm", [](const MoveRun& r) { return r.samples.q_mm; },
                             "(n, 6) joint travel per sample, mm.")
      .def_property_readonly("poses_mm_deg", [](const MoveRun& r) { return r.samples.poses_mm_deg; },
                             "(n, 6) platform pose per sample (x, y, z mm in B; rx, ry, rz deg).")
      .def_property_readonly("fk_iterations", [](const MoveRun& r) { return r.samples.fk_iterations; },
                             "(n,) Newton steps of each sample's FK (0 for IK samples and the start).")
      .def_property_readonly(
          "deviation_mm",
          [](const MoveRun& r) {
            const auto& samples = r.evaluation.path.samples;
            py::array_t<double> out = new_rows(static_cast<py::ssize_t>(samples.size()), 3, false);
            for (size_t k = 0; k < samples.size(); ++k) {
              const Vector3 d = deviation_from_segment(samples[k].X_BP.position_B_mm, r.request.start.position_B_mm,
                                                       r.request.goal.position_B_mm);
              for (int j = 0; j < 3; ++j) out.mutable_data()[3 * k + j] = d[j];
            }
            return out;
          },
          "(n, 3) each sample's deviation vector from the straight start-goal segment (mm, in B).")
      .def_property_readonly("deviation", [](const MoveRun& r) -> py::object {
        if (!r.evaluation.deviation) return py::none();
        return deviation_dict(*r.evaluation.deviation);
      }, "The largest deviation from the straight line: {'max_mm', 'vector_mm', 'sample', 'time_fraction',\n"
         "'segment_fraction', 'position_mm', 'max_horizontal_mm', 'max_vertical_mm', 'max_rotation_deg'};\n"
         "None if the move failed.")
      .def("to_json", [](const MoveRun& r) { return io::motion_result_to_json(r.request, r.evaluation).dump(2); },
           "The move JSON, as `hexaglide motion --request FILE --json` prints it (the CLI adds 'wall_ms').")
      .def("to_dict", [](const MoveRun& r) { return to_python(io::motion_result_to_json(r.request, r.evaluation)); });

  m.def(
      "_move",
      [](const std::string& request_text) {
        auto run = std::make_shared<MoveRun>();
        run->request = io::motion_request_from_json(io::parse_json_text(request_text));
        {
          py::gil_scoped_release release;
          const io::MotionRequest& q = run->request;
          run->evaluation = evaluate_move(q.geometry, q.start, q.goal, q.space, q.options);
        }
        run->samples = sample_arrays(samples_of(run->evaluation.path));
        return run;
      },
      py::arg("request_text"));

  // ---- spiral search ---------------------------------------------------------------------------
  py::class_<SpiralRun, std::shared_ptr<SpiralRun>>(
      m, "Spiral",
      "A rectangular spiral search executed as joint-space moves between its corners (`hexaglide\n"
      "spiral`). Samples of all legs are concatenated (sample_leg says which leg); positions in B, mm.")
      .def_property_readonly("status", [](const SpiralRun& r) {
        return std::string(to_string(r.result.ok() ? MotionStatus::ok : r.result.failure->status));
      })
      .def_property_readonly("ok", [](const SpiralRun& r) { return r.result.ok(); })
      .def_property_readonly("reason", [](const SpiralRun& r) -> py::object {
        if (r.result.ok()) return py::none();
        return py::str(describe(*r.result.failure, r.request.options.motion.steps));
      })
      .def_property_readonly("failed_leg", [](const SpiralRun& r) { return r.result.failed_leg; }, "-1 if every leg ran.")
      .def_property_readonly(
          "corners_mm",
          [](const SpiralRun& r) {
            const auto& c = r.result.corners_B_mm;
            py::array_t<double> out = new_rows(static_cast<py::ssize_t>(c.size()), 3, false);
            for (size_t k = 0; k < c.size(); ++k) {
              for (int j = 0; j < 3; ++j) out.mutable_data()[3 * k + j] = c[k][j];
            }
            return out;
          },
          "(m, 3) the ideal spiral's corners in B (mm), the center first.")
      .def_property_readonly(
          "leg_max_deviation_mm",
          [](const SpiralRun& r) {
            py::array_t<double> out = values(r.result.legs.size());
            for (size_t k = 0; k < r.result.legs.size(); ++k) out.mutable_data()[k] = r.result.legs[k].deviation.max_mm;
            return out;
          },
          "(legs,) each executed leg's largest deviation from its ideal segment, mm.")
      .def_property_readonly("worst_leg", [](const SpiralRun& r) { return r.result.worst_leg; })
      .def_property_readonly("worst", [](const SpiralRun& r) -> py::object {
        if (r.result.worst_leg < 0) return py::none();
        return deviation_dict(r.result.worst);
      }, "The largest deviation from the ideal spiral over all legs (as Move.deviation), or None.")
      .def_property_readonly(
          "samples",
          [](const SpiralRun& r) {
            std::vector<const MotionSample*> all;
            std::vector<std::int32_t> leg;
            for (size_t k = 0; k < r.result.legs.size(); ++k) {
              for (const MotionSample& s : r.result.legs[k].path.samples) {
                all.push_back(&s);
                leg.push_back(static_cast<std::int32_t>(k));
              }
            }
            py::dict d = sample_dict(sample_arrays(all));
            d["leg"] = py::array_t<std::int32_t>(static_cast<py::ssize_t>(leg.size()), leg.data());
            return d;
          },
          "{'leg' (N,), 'time_fraction' (N,), 'q_mm' (N, 6), 'poses_mm_deg' (N, 6), 'fk_iterations' (N,)}:\n"
          "every sample of every executed leg (each leg starts at its first corner).")
      .def("to_json", [](const SpiralRun& r) { return io::spiral_result_to_json(r.request, r.result).dump(2); },
           "The spiral JSON, as `hexaglide spiral --request FILE --json` prints it (the CLI adds 'wall_ms').")
      .def("to_dict", [](const SpiralRun& r) { return to_python(io::spiral_result_to_json(r.request, r.result)); });

  m.def(
      "_spiral",
      [](const std::string& request_text) {
        auto run = std::make_shared<SpiralRun>();
        run->request = io::spiral_request_from_json(io::parse_json_text(request_text));
        {
          py::gil_scoped_release release;
          run->result = spiral_search(run->request.geometry, run->request.center, run->request.options);
        }
        return run;
      },
      py::arg("request_text"));

  // ---- workspace maps --------------------------------------------------------------------------
  py::class_<DeviationMapRun, std::shared_ptr<DeviationMapRun>>(
      m, "DeviationMap",
      "For every goal of a workspace and every blend: the joint-space move from the start and its\n"
      "largest deviation from the straight line (`hexaglide map --kind deviation`). Per-goal arrays\n"
      "are (blends, n) in workspace order (a grid: x fastest; see grid_shape and as_grid), NaN where\n"
      "the move failed.")
      .def_property_readonly("status", [](const DeviationMapRun& r) {
        return std::string(r.map.start_failure ? "start_unreachable" : r.map.cancelled ? "cancelled" : "ok");
      }, "'ok', 'start_unreachable' or 'cancelled'.")
      .def_property_readonly("cancelled", [](const DeviationMapRun& r) { return r.map.cancelled; })
      .def_property_readonly("grid_shape", [](const DeviationMapRun& r) {
        return grid_shape(r.request.workspace.nx, r.request.workspace.ny, r.request.workspace.nz);
      }, "(nx, ny, nz) of the goals (x fastest).")
      .def_property_readonly("goals_mm_deg", [](const DeviationMapRun& r) { return positions_of(r.request.workspace); },
                             "(n, 6) the goal poses (x, y, z mm in B; rx, ry, rz deg).")
      .def_property_readonly("blends", [](const DeviationMapRun& r) {
        std::vector<std::string> out;
        for (JointBlend b : r.map.blends) out.push_back(to_string(b));
        return out;
      })
      .def(
          "field",
          [](const DeviationMapRun& r, const std::string& name) {
            const size_t n = r.request.workspace.poses.size(), b = r.map.points.size();
            const bool vector = name == "vector_mm";
            double (*value)(const PathDeviation&) = nullptr;
            if (name == "max_mm") value = [](const PathDeviation& d) { return d.max_mm; };
            else if (name == "max_horizontal_mm") value = [](const PathDeviation& d) { return d.max_horizontal_mm; };
            else if (name == "max_vertical_mm") value = [](const PathDeviation& d) { return d.max_vertical_mm; };
            else if (name == "max_rotation_deg") value = [](const PathDeviation& d) { return d.max_rotation_rad * kDegPerRad; };
            else if (name == "time_fraction") value = [](const PathDeviation& d) { return d.time_fraction; };
            else if (name == "segment_fraction") value = [](const PathDeviation& d) { return d.segment_fraction; };
            else if (!vector) {
              throw InvalidInput("name", name, "expected 'max_mm', 'vector_mm', 'max_horizontal_mm', "
                                 "'max_vertical_mm', 'max_rotation_deg', 'time_fraction' or 'segment_fraction'");
            }
            std::vector<py::ssize_t> shape{static_cast<py::ssize_t>(b), static_cast<py::ssize_t>(n)};
            if (vector) shape.push_back(3);
            py::array_t<double> out(shape);
            double* p = out.mutable_data();
            for (size_t i = 0; i < b; ++i) {
              for (size_t k = 0; k < n; ++k) {
                const DeviationMapPoint& point = r.map.points[i][k];
                if (vector) {
                  for (int j = 0; j < 3; ++j) p[(i * n + k) * 3 + j] = point.ok() ? point.deviation.vector_B_mm[j] : kNaN;
                } else {
                  p[i * n + k] = point.ok() ? value(point.deviation) : kNaN;
                }
              }
            }
            return out;
          },
          py::arg("name") = "max_mm",
          "A per-goal field as a (blends, n) array ((blends, n, 3) for 'vector_mm', in B): 'max_mm',\n"
          "'vector_mm', 'max_horizontal_mm', 'max_vertical_mm' (mm), 'max_rotation_deg', 'time_fraction',\n"
          "'segment_fraction'; NaN where the move failed.")
      .def_property_readonly(
          "ok",
          [](const DeviationMapRun& r) {
            const size_t n = r.request.workspace.poses.size(), b = r.map.points.size();
            py::array_t<bool> out(std::vector<py::ssize_t>{(py::ssize_t)b, (py::ssize_t)n});
            for (size_t i = 0; i < b; ++i) {
              for (size_t k = 0; k < n; ++k) out.mutable_data()[i * n + k] = r.map.points[i][k].ok();
            }
            return out;
          },
          "(blends, n) bool: the move to the goal ran.")
      .def_property_readonly("summaries", [](const DeviationMapRun& r) -> py::object {
        const nlohmann::json j = io::deviation_map_to_json(r.request, r.map);
        py::dict d;
        if (!j.contains("by_blend")) return std::move(d);
        for (auto it = j["by_blend"].begin(); it != j["by_blend"].end(); ++it) d[py::str(it.key())] = to_python((*it)["summary"]);
        return std::move(d);
      }, "{blend: {'ok_points', 'failed_points', 'max_mm', 'max_index', 'max_goal_mm', 'mean_mm', ...}}.")
      .def("to_json", [](const DeviationMapRun& r) { return io::deviation_map_to_json(r.request, r.map).dump(2); },
           "The map JSON, as `hexaglide map --request FILE --json` prints it (the CLI adds 'wall_ms').")
      .def("to_dict", [](const DeviationMapRun& r) { return to_python(io::deviation_map_to_json(r.request, r.map)); });

  py::class_<ConditioningMapRun, std::shared_ptr<ConditioningMapRun>>(
      m, "ConditioningMap",
      "Local motion quality at every pose of a workspace (`hexaglide map --kind conditioning`):\n"
      "per-point (n,) arrays in workspace order (a grid: x fastest), NaN where unreachable.")
      .def_property_readonly("status", [](const ConditioningMapRun& r) { return std::string(r.map.cancelled ? "cancelled" : "ok"); })
      .def_property_readonly("cancelled", [](const ConditioningMapRun& r) { return r.map.cancelled; })
      .def_property_readonly("grid_shape", [](const ConditioningMapRun& r) { return grid_shape(r.map.nx, r.map.ny, r.map.nz); })
      .def_property_readonly("poses_mm_deg", [](const ConditioningMapRun& r) { return positions_of(r.request.workspace); })
      .def_property_readonly("reachable", [](const ConditioningMapRun& r) { return ok_array(r.map.points); }, "(n,) bool.")
      .def_property_readonly("reachable_points", [](const ConditioningMapRun& r) { return r.map.reachable_points; })
      .def_property_readonly("global_conditioning_index", [](const ConditioningMapRun& r) { return r.map.global_conditioning_index; },
                             "Mean of 1/condition number over the reachable points (Gosselin and Angeles' GCI).")
      .def_property_readonly(
          "fields",
          [](const ConditioningMapRun& r) {
            py::dict d;
            for (const MotionQualityField& f : kMotionQualityFields) {
              d[f.name] = field_array(r.map.points, [&f](const ConditioningMapPoint& p) { return p.quality.*(f.member); });
            }
            return d;
          },
          "{name: (n,) array}: condition_number, inverse_condition_number, manipulability,\n"
          "horizontal_amplification, vertical_amplification, horizontal_worst_case, vertical_worst_case\n"
          "(mm/mm), nonlinearity_index (1/mm), curvature_per_mm (1/mm); see docs/method.md.")
      .def_property_readonly("statistics", [](const ConditioningMapRun& r) {
        return to_python(io::conditioning_map_to_json(r.request, r.map)["statistics"]);
      }, "{field: {'min', 'max', 'mean', 'min_index', 'max_index'}} over the reachable points.")
      .def("to_json", [](const ConditioningMapRun& r) { return io::conditioning_map_to_json(r.request, r.map).dump(2); },
           "The map JSON, as `hexaglide map --request FILE --json` prints it (the CLI adds 'wall_ms').")
      .def("to_dict", [](const ConditioningMapRun& r) { return to_python(io::conditioning_map_to_json(r.request, r.map)); });

  m.def(
      "_map",
      [](const std::string& request_text, const py::object& progress) -> py::object {
        io::MapRequest request = io::map_request_from_json(io::parse_json_text(request_text));
        ProgressBridge bridge(progress);
        auto hook = [&bridge](int done, int total) { return bridge(done, total); };
        if (request.kind == io::MapKind::deviation) {
          auto run = std::make_shared<DeviationMapRun>();
          run->request = std::move(request);
          run->request.deviation.progress = hook;
          {
            py::gil_scoped_release release;
            run->map = deviation_map(run->request.geometry, run->request.start, run->request.workspace, run->request.deviation);
          }
          run->request.deviation.progress = nullptr;
          bridge.rethrow_if_failed();
          return py::cast(run);
        }
        auto run = std::make_shared<ConditioningMapRun>();
        run->request = std::move(request);
        run->request.conditioning.progress = hook;
        {
          py::gil_scoped_release release;
          run->map = conditioning_map(run->request.geometry, run->request.workspace, run->request.conditioning);
        }
        run->request.conditioning.progress = nullptr;
        bridge.rethrow_if_failed();
        return py::cast(run);
      },
      py::arg("request_text"), py::arg("progress"));
}

}  // namespace hexaglide::python
