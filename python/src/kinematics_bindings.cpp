// ik, fk, Jacobians and conditioning over (n, 6) arrays: the core's per-pose calls in a C++ loop.
#include <cmath>
#include <limits>
#include <nlohmann/json.hpp>
#include <vector>

#include "bindings.hpp"
#include "hexaglide/io/kinematics_json.hpp"
#include "hexaglide/kinematics/jacobians.hpp"

namespace hexaglide::python {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

const char* const kPoseArgument = "poses_mm_deg";
const char* const kJointArgument = "joints_mm";

// IkBatch.status codes.
constexpr std::int8_t kIkOk = 0, kIkUnreachable = 1, kIkStrokeLimit = 2;

// Rows per progress report (and signal check) of a batch.
constexpr py::ssize_t kProgressChunk = 4096;

// IkBatch.status of a row not computed (the batch was cancelled); FkBatch uses the next code
// after FkStatus's.
constexpr std::int8_t kIkNotComputed = 3;
constexpr std::int8_t kFkNotComputed = 4;

struct IkBatch {
  std::vector<IkResult> results;  // the rows computed (all unless cancelled)
  bool single = false;
  bool cancelled = false;
  py::array_t<double> q_mm, discriminant_mm2, failure_q_mm, limit_mm;
  py::array_t<bool> ok;
  py::array_t<std::int8_t> status;
  py::array_t<std::int32_t> failure_leg;
};

struct FkBatch {
  std::vector<FkResult> results;  // the rows computed (all unless cancelled)
  bool single = false;
  bool cancelled = false;
  py::array_t<double> poses_mm_deg, residual_mm;
  py::array_t<bool> converged;
  py::array_t<std::int8_t> status;
  py::array_t<std::int32_t> iterations;
};

IkBatch ik_batch(const PyGeometry& g, const py::handle& poses, bool check_stroke, const py::object& progress) {
  const Rows in = rows_of(poses, kPoseArgument, 6);
  IkBatch b;
  b.single = in.single;
  b.q_mm = new_rows(in.n, kLegCount, in.single);
  b.discriminant_mm2 = new_values<double>(in.n, in.single);
  b.failure_q_mm = new_values<double>(in.n, in.single);
  b.limit_mm = new_values<double>(in.n, in.single);
  b.ok = new_values<bool>(in.n, in.single);
  b.status = new_values<std::int8_t>(in.n, in.single);
  b.failure_leg = new_values<std::int32_t>(in.n, in.single);
  double* q = b.q_mm.mutable_data();
  double* disc = b.discriminant_mm2.mutable_data();
  double* fq = b.failure_q_mm.mutable_data();
  double* lim = b.limit_mm.mutable_data();
  bool* ok = b.ok.mutable_data();
  std::int8_t* status = b.status.mutable_data();
  std::int32_t* leg = b.failure_leg.mutable_data();
  b.results.resize(static_cast<size_t>(in.n));
  ProgressBridge bridge(progress);
  py::ssize_t done = in.n;
  {
    py::gil_scoped_release release;
    for (py::ssize_t k = 0; k < in.n; ++k) {
      if (k > 0 && k % kProgressChunk == 0 && !bridge(k, in.n)) {
        done = k;
        break;
      }
      const IkResult r = inverse_kinematics(*g.geometry, pose_from_mm_deg(in.data + 6 * k), check_stroke);
      ok[k] = r.ok();
      disc[k] = fq[k] = lim[k] = kNaN;
      leg[k] = -1;
      status[k] = kIkOk;
      for (int i = 0; i < kLegCount; ++i) q[kLegCount * k + i] = r.ok() ? r.q_mm[i] : kNaN;
      if (r.failure) {
        leg[k] = r.failure->leg;
        if (r.failure->kind == IkFailure::Kind::unreachable) {
          status[k] = kIkUnreachable;
          disc[k] = r.failure->discriminant_mm2;
        } else {
          status[k] = kIkStrokeLimit;
          fq[k] = r.failure->q_mm;
          lim[k] = r.failure->limit_mm;
        }
      }
      b.results[static_cast<size_t>(k)] = r;
    }
    if (done == in.n && in.n > kProgressChunk) bridge(in.n, in.n);  // the last report
  }
  bridge.rethrow_if_failed();
  if (done < in.n) {
    b.cancelled = true;
    b.results.resize(static_cast<size_t>(done));
    for (py::ssize_t k = done; k < in.n; ++k) {
      ok[k] = false;
      status[k] = kIkNotComputed;
      leg[k] = -1;
      disc[k] = fq[k] = lim[k] = kNaN;
      for (int i = 0; i < kLegCount; ++i) q[kLegCount * k + i] = kNaN;
    }
  }
  return b;
}

// FkOptions and the start pose through the batch FK request's reader (the API's rules and
// pointers: "/max_iterations", "/initial_pose/..."), when the caller gave any.
io::FkRequest fk_options(const py::object& initial_pose, const py::object& max_iterations) {
  io::FkRequest r;
  if (initial_pose.is_none() && max_iterations.is_none()) return r;
  nlohmann::json request = {{"preset", "paper-prototype"}, {"joints_mm", {{0, 0, 0, 0, 0, 0}}}};
  if (!initial_pose.is_none()) {
    const Rows p = rows_of(initial_pose, "initial_pose_mm_deg", 6);
    if (!p.single) throw InvalidInput("initial_pose_mm_deg", "several rows", "expected one pose, shape (6,)");
    request["initial_pose"] = {{"position_mm", {p.data[0], p.data[1], p.data[2]}},
                               {"rotation_deg", {p.data[3], p.data[4], p.data[5]}}};
  }
  if (!max_iterations.is_none()) {
    // A float or a string goes to the reader as it is, which names what it expected.
    if (py::isinstance<py::int_>(max_iterations)) request["max_iterations"] = max_iterations.cast<long long>();
    else if (py::isinstance<py::float_>(max_iterations)) request["max_iterations"] = max_iterations.cast<double>();
    else request["max_iterations"] = py::str(max_iterations).cast<std::string>();
  }
  return io::fk_request_from_json(request);
}

FkBatch fk_batch(const PyGeometry& g, const py::handle& joints, const py::object& initial_pose,
                 const py::object& max_iterations, const py::object& progress) {
  const Rows in = rows_of(joints, kJointArgument, kLegCount);
  const io::FkRequest options = fk_options(initial_pose, max_iterations);
  FkBatch b;
  b.single = in.single;
  b.poses_mm_deg = new_rows(in.n, 6, in.single);
  b.residual_mm = new_values<double>(in.n, in.single);
  b.converged = new_values<bool>(in.n, in.single);
  b.status = new_values<std::int8_t>(in.n, in.single);
  b.iterations = new_values<std::int32_t>(in.n, in.single);
  double* pose = b.poses_mm_deg.mutable_data();
  double* residual = b.residual_mm.mutable_data();
  bool* converged = b.converged.mutable_data();
  std::int8_t* status = b.status.mutable_data();
  std::int32_t* iterations = b.iterations.mutable_data();
  b.results.resize(static_cast<size_t>(in.n));
  ProgressBridge bridge(progress);
  py::ssize_t done = in.n;
  {
    py::gil_scoped_release release;
    for (py::ssize_t k = 0; k < in.n; ++k) {
      if (k > 0 && k % kProgressChunk == 0 && !bridge(k, in.n)) {
        done = k;
        break;
      }
      const JointVector q_mm = Eigen::Map<const JointVector>(in.data + kLegCount * k);
      const FkResult r = forward_kinematics(*g.geometry, q_mm, options.initial_pose, options.options);
      status[k] = static_cast<std::int8_t>(r.status);
      converged[k] = r.pose.has_value();
      iterations[k] = r.iterations;
      residual[k] = r.residual_mm;
      if (r.pose) pose_to_mm_deg(*r.pose, pose + 6 * k);
      else for (int j = 0; j < 6; ++j) pose[6 * k + j] = kNaN;
      b.results[static_cast<size_t>(k)] = r;
    }
    if (done == in.n && in.n > kProgressChunk) bridge(in.n, in.n);  // the last report
  }
  bridge.rethrow_if_failed();
  if (done < in.n) {
    b.cancelled = true;
    b.results.resize(static_cast<size_t>(done));
    for (py::ssize_t k = done; k < in.n; ++k) {
      status[k] = kFkNotComputed;
      converged[k] = false;
      iterations[k] = 0;
      residual[k] = kNaN;
      for (int j = 0; j < 6; ++j) pose[6 * k + j] = kNaN;
    }
  }
  return b;
}

// J_q_x (6 × 6) or J_x_params (6 × 60) per pose, NaN where the pose is out of reach (or the
// constraint Jacobian is singular).
template <int Columns, class Compute>
py::array_t<double> jacobians(const PyGeometry& g, const py::handle& poses, Compute compute) {
  const Rows in = rows_of(poses, kPoseArgument, 6);
  py::array_t<double> out = new_matrices(in.n, 6, Columns, in.single);
  double* J = out.mutable_data();
  ProgressBridge signals{py::none()};  // no callback: Ctrl-C stops the batch and is raised
  {
    py::gil_scoped_release release;
    Eigen::Matrix<double, 6, Columns> M;
    for (py::ssize_t k = 0; k < in.n; ++k) {
      if (k > 0 && k % kProgressChunk == 0 && !signals(k, in.n)) break;
      const Pose X_BP = pose_from_mm_deg(in.data + 6 * k);
      JointVector q_mm;
      const bool ok = inverse_kinematics_unchecked(*g.geometry, X_BP, q_mm) && compute(X_BP, q_mm, M);
      for (int r = 0; r < 6; ++r) {
        for (int c = 0; c < Columns; ++c) J[(k * 6 + r) * Columns + c] = ok ? M(r, c) : kNaN;
      }
    }
  }
  signals.rethrow_if_failed();
  return out;
}

py::dict conditioning_batch(const PyGeometry& g, const py::handle& poses) {
  const Rows in = rows_of(poses, kPoseArgument, 6);
  py::array_t<double> cond = new_values<double>(in.n, in.single), amp = new_values<double>(in.n, in.single),
                      gain = new_values<double>(in.n, in.single);
  double *c = cond.mutable_data(), *a = amp.mutable_data(), *t = gain.mutable_data();
  ProgressBridge signals{py::none()};  // no callback: Ctrl-C stops the batch and is raised
  {
    py::gil_scoped_release release;
    for (py::ssize_t k = 0; k < in.n; ++k) {
      if (k > 0 && k % kProgressChunk == 0 && !signals(k, in.n)) break;
      const Pose X_BP = pose_from_mm_deg(in.data + 6 * k);
      JointVector q_mm;
      c[k] = a[k] = t[k] = kNaN;
      if (!inverse_kinematics_unchecked(*g.geometry, X_BP, q_mm)) continue;
      const Conditioning r = conditioning(*g.geometry, X_BP, q_mm);
      c[k] = r.condition_number;
      a[k] = r.horizontal_amplification;
      t[k] = r.translational_gain;
    }
  }
  signals.rethrow_if_failed();
  py::dict d;
  d["condition_number"] = cond;
  d["horizontal_amplification"] = amp;
  d["translational_gain"] = gain;
  return d;
}

py::tuple fk_status_names() {
  py::list names;
  for (FkStatus s : {FkStatus::converged, FkStatus::max_iterations, FkStatus::singular, FkStatus::other_branch}) {
    names.append(to_string(s));
  }
  names.append("not_computed");
  return py::tuple(names);
}

}  // namespace

void register_kinematics(py::module_& m) {
  py::class_<IkBatch>(m, "IkBatch",
                      "Inverse kinematics of a batch of poses. Arrays have one entry (row) per pose,\n"
                      "or are scalars / (6,) when a single pose of shape (6,) was given.")
      .def_readonly("q_mm", &IkBatch::q_mm, "(n, 6) joint travel along each axis from q = 0, mm; NaN where not ok.")
      .def_readonly("ok", &IkBatch::ok, "(n,) bool: a valid solution (reachable and, if checked, inside the strokes).")
      .def_readonly("status", &IkBatch::status, "(n,) int8: index into IkBatch.status_names.")
      .def_readonly("failure_leg", &IkBatch::failure_leg, "(n,) int32: the first failing leg, 0-based; -1 if ok.")
      .def_readonly("discriminant_mm2", &IkBatch::discriminant_mm2,
                    "(n,) the negative discriminant (s·a)² − |a|² + L² of an unreachable leg, mm²; NaN otherwise.")
      .def_readonly("failure_q_mm", &IkBatch::failure_q_mm,
                    "(n,) the joint travel beyond a stroke limit, mm; NaN otherwise.")
      .def_readonly("limit_mm", &IkBatch::limit_mm, "(n,) the stroke limit passed, mm; NaN otherwise.")
      .def_property_readonly_static("status_names",
                                    [](py::object) { return py::make_tuple("ok", "unreachable", "stroke_limit", "not_computed"); })
      .def_readonly("cancelled", &IkBatch::cancelled,
                    "True if the progress callback (or Ctrl-C) stopped the batch; rows not computed have\n"
                    "status 'not_computed' and NaN, and to_json() lists only the rows computed.")
      .def("__len__", [](const IkBatch& b) { return b.results.size(); })
      .def(
          "describe",
          [](const IkBatch& b, size_t k) {
            if (k >= b.results.size()) throw py::index_error("pose index out of range");
            return b.results[k].failure ? describe(*b.results[k].failure) : std::string("ok");
          },
          py::arg("index"), "The core's sentence for pose `index`: 'leg 2 has discriminant ... < 0', or 'ok'.")
      .def(
          "to_json",
          [](const IkBatch& b) {
            nlohmann::json results = nlohmann::json::array();
            for (const IkResult& r : b.results) results.push_back(io::ik_result_to_json(r));
            return nlohmann::json{{"results", std::move(results)}}.dump(2);
          },
          "{'results': [...]} as the HTTP API's POST /api/v1/ik returns (io::ik_result_to_json per pose).");

  py::class_<FkBatch>(m, "FkBatch",
                      "Forward kinematics of a batch of joint vectors (Newton's method). A pose is\n"
                      "offered only where it converged; elsewhere the row is NaN and status says why.")
      .def_readonly("poses_mm_deg", &FkBatch::poses_mm_deg,
                    "(n, 6): x, y, z of the platform origin in B (mm), rx, ry, rz (deg), R_BP = Rz·Ry·Rx; NaN unless converged.")
      .def_readonly("converged", &FkBatch::converged, "(n,) bool.")
      .def_readonly("status", &FkBatch::status, "(n,) int8: index into FkBatch.status_names.")
      .def_readonly("iterations", &FkBatch::iterations, "(n,) int32: Newton steps taken.")
      .def_readonly("residual_mm", &FkBatch::residual_mm,
                    "(n,) max over legs of | |bar vector| − L_i | at the last iterate, mm.")
      .def_property_readonly_static("status_names", [](py::object) { return fk_status_names(); })
      .def_readonly("cancelled", &FkBatch::cancelled,
                    "True if the progress callback (or Ctrl-C) stopped the batch; rows not computed have\n"
                    "status 'not_computed' and NaN, and to_json() lists only the rows computed.")
      .def("__len__", [](const FkBatch& b) { return b.results.size(); })
      .def(
          "to_json",
          [](const FkBatch& b) {
            nlohmann::json results = nlohmann::json::array();
            for (const FkResult& r : b.results) results.push_back(io::fk_result_to_json(r));
            return nlohmann::json{{"results", std::move(results)}}.dump(2);
          },
          "{'results': [...]} as the HTTP API's POST /api/v1/fk returns (io::fk_result_to_json per vector).");

  m.def("ik", &ik_batch, py::arg("geometry"), py::arg("poses_mm_deg"), py::arg("check_stroke") = true,
        py::arg("progress") = py::none(),
        "Inverse kinematics in closed form of each pose.\n\n"
        "poses_mm_deg: (n, 6) or (6,) array: x, y, z of the platform origin in the base frame B\n"
        "  (mm), rx, ry, rz (degrees), R_BP = Rz(rz)·Ry(ry)·Rx(rx). Any float64 C-contiguous array\n"
        "  is read in place; other arrays are converted once.\n"
        "check_stroke: also fail poses whose joint travel leaves [stroke_min, stroke_max].\n"
        "Returns an IkBatch (q_mm, ok, status, failure_leg, ...). Raises InvalidInput for a wrong\n"
        "shape or a non-finite entry ('poses_mm_deg/<row>/<column>'). Releases the GIL.\n"
        "progress(rows_done, rows_total), called every 4096 rows of a longer batch (and at its end),\n"
        "may return False to cancel (IkBatch.cancelled); Ctrl-C cancels too and is raised.");
  m.def("fk", &fk_batch, py::arg("geometry"), py::arg("joints_mm"), py::arg("initial_pose_mm_deg") = py::none(),
        py::arg("max_iterations") = py::none(), py::arg("progress") = py::none(),
        "Forward kinematics of each joint vector by Newton's method (analytic Jacobian).\n\n"
        "joints_mm: (n, 6) or (6,) array of joint travels q_i along each axis, mm.\n"
        "initial_pose_mm_deg: start pose (6,) as in ik (default: the geometry's home).\n"
        "max_iterations: 1..1000 (default 30), checked by the API's FK request reader.\n"
        "Returns an FkBatch (poses_mm_deg, converged, status, iterations, residual_mm).\n"
        "Raises InvalidInput for bad arguments. Releases the GIL.\n"
        "progress(rows_done, rows_total), called every 4096 rows of a longer batch (and at its end),\n"
        "may return False to cancel (FkBatch.cancelled); Ctrl-C cancels too and is raised.");
  m.def(
      "jacobian_q_x",
      [](const PyGeometry& g, const py::handle& poses) {
        return jacobians<6>(g, poses, [&](const Pose& X_BP, const JointVector& q_mm, Matrix6& J) {
          J = jacobian_q_x(*g.geometry, X_BP, q_mm);
          return true;
        });
      },
      py::arg("geometry"), py::arg("poses_mm_deg"),
      "J_q_x per pose, (n, 6, 6) (or (6, 6) for one pose): joint rates (mm/s) from the platform\n"
      "twist [v_B (mm/s of the platform origin), omega_B (rad/s)], both in the base frame B;\n"
      "q̇ = J_q_x·[v; ω]. Columns 3..5 are per rad. NaN where the pose is out of reach.");
  m.def(
      "jacobian_x_params",
      [](const PyGeometry& g, const py::handle& poses) {
        return jacobians<param::count>(g, poses, [&](const Pose& X_BP, const JointVector& q_mm, ParameterJacobian& J) {
          return jacobian_x_params(*g.geometry, X_BP, q_mm, J);
        });
      },
      py::arg("geometry"), py::arg("poses_mm_deg"),
      "J_x_params per pose, (n, 6, 60) (or (6, 60)): first-order change of the pose components\n"
      "(rows x, y, z in mm; rx, ry, rz in rad, extrinsic Euler) per geometric parameter deviation\n"
      "(columns: parameter_names(); mm, tilts in rad) with the commanded joints held fixed.\n"
      "NaN where the pose is out of reach or the constraint Jacobian is singular.");
  m.def("conditioning", &conditioning_batch, py::arg("geometry"), py::arg("poses_mm_deg"),
        "Per pose: 'condition_number' of J_q_x (angular columns scaled by the mean platform-joint\n"
        "radius), 'horizontal_amplification' (largest horizontal platform displacement per mm of\n"
        "one joint error, mm/mm) and 'translational_gain' (mm/mm); NaN where out of reach.");
}

}  // namespace hexaglide::python
