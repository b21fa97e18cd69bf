// What the Python extension's binding files share: array conversion, errors, progress callbacks.
#pragma once

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <utility>

#include "hexaglide/invalid_input.hpp"
#include "hexaglide/diagnosis/recording.hpp"
#include "hexaglide/kinematics/geometry.hpp"
#include "hexaglide/units.hpp"

namespace hexaglide::python {

namespace py = pybind11;

// Degrees at the Python interface, radians in the core (the CLI converts the same way).
using hexaglide::kDegPerRad;
using hexaglide::kRadPerDeg;

// A C-contiguous float64 view of the caller's array: no copy when the caller passes a C-contiguous
// float64 array, one copy (NumPy's conversion) otherwise.
using InputArray = py::array_t<double, py::array::c_style | py::array::forcecast>;

// Rows of `width` values from an array of shape (n, width) or (width,) (then single is true).
struct Rows {
  InputArray array;  // holds the caller's buffer alive
  const double* data = nullptr;
  py::ssize_t n = 0;
  bool single = false;
};

// Throws InvalidInput(name, "shape (..)", ...) for another shape and InvalidInput
// ("name/<row>/<column>", value, "must be a finite number") for NaN or infinity.
Rows rows_of(const py::handle& object, const char* name, int width);

// A new float64 array of shape (n, width), or (width,) when single; also (n, a, b) / (a, b).
py::array_t<double> new_rows(py::ssize_t n, int width, bool single);
py::array_t<double> new_matrices(py::ssize_t n, int rows, int columns, bool single);
// A new 1-D array of n entries (a 0-d array when single).
template <class T>
py::array_t<T> new_values(py::ssize_t n, bool single) {
  if (single) return py::array_t<T>(std::vector<py::ssize_t>{});
  return py::array_t<T>(std::vector<py::ssize_t>{n});
}

// (x, y, z mm, rx, ry, rz deg) ⇄ Pose.
Pose pose_from_mm_deg(const double* row);
void pose_to_mm_deg(const Pose& X_BP, double* row);

// nlohmann::json ⇄ Python objects (through the json module: dicts, lists, numbers, strings).
py::object to_python(const nlohmann::json& value);

// A user-input error raised in Python as hexaglide.InvalidInput (a ValueError) with the
// attributes pointer, value and reason.
void register_invalid_input(py::module_& m);

// Bridges a core progress hook to a Python callable: each call takes the GIL, checks for a
// pending signal (Ctrl-C in a notebook cancels), then calls the callable; a False return cancels,
// None or True continue. An exception in the callable (or a signal) cancels too and is raised
// again by rethrow_if_failed() once the core has returned. Safe to call from core worker threads.
class ProgressBridge {
 public:
  explicit ProgressBridge(py::object callback) : callback_(std::move(callback)) {}

  template <class... Args>
  bool operator()(Args&&... args) {
    py::gil_scoped_acquire gil;
    if (failed_) return false;
    try {
      if (PyErr_CheckSignals() != 0) throw py::error_already_set();
      if (callback_.is_none()) return true;
      const py::object answer = callback_(std::forward<Args>(args)...);
      return answer.is_none() || py::bool_(answer);
    } catch (py::error_already_set& e) {
      error_ = std::make_shared<py::error_already_set>(std::move(e));
      failed_ = true;
      return false;
    }
  }

  // With the GIL held: raises the callable's exception, if it raised one.
  void rethrow_if_failed() {
    if (error_) {
      std::shared_ptr<py::error_already_set> e = std::move(error_);
      throw *e;
    }
  }

 private:
  py::object callback_;
  bool failed_ = false;
  std::shared_ptr<py::error_already_set> error_;
};

// The Python Geometry object (immutable: a constant value, shared by reference).
struct PyGeometry {
  std::shared_ptr<const Geometry> geometry;
};
PyGeometry wrap(Geometry geometry);

// The Python Recording object (immutable).
struct PyRecording {
  std::shared_ptr<const Recording> recording;
};

void register_geometry(py::module_& m);
void register_kinematics(py::module_& m);
void register_study(py::module_& m);
void register_design(py::module_& m);
void register_diagnosis(py::module_& m);
void register_commissioning(py::module_& m);
void register_motion(py::module_& m);
void register_check(py::module_& m);

}  // namespace hexaglide::python
