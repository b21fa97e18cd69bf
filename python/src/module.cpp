// The extension module hexaglide._hexaglide: registration and the shared conversion helpers.
#include <cmath>
#include <cstdio>
#include <string>

#include "bindings.hpp"

namespace hexaglide::python {

namespace {

std::string shape_text(const py::array& a) {
  std::string s = "shape (";
  for (py::ssize_t k = 0; k < a.ndim(); ++k) s += (k ? ", " : "") + std::to_string(a.shape(k));
  return s + (a.ndim() == 1 ? ",)" : ")");
}

// The class object, owned by the module (kept alive for the translator).
PyObject* invalid_input_type = nullptr;

}  // namespace

Rows rows_of(const py::handle& object, const char* name, int width) {
  Rows r;
  r.array = InputArray::ensure(object);
  if (!r.array) {
    PyErr_Clear();
    throw InvalidInput(name, py::repr(object).cast<std::string>().substr(0, 80), "expected an array of numbers");
  }
  const std::string w = std::to_string(width);
  if (r.array.ndim() == 1 && r.array.shape(0) == width) {
    r.single = true;
    r.n = 1;
  } else if (r.array.ndim() == 2 && r.array.shape(1) == width) {
    r.n = r.array.shape(0);
  } else {
    throw InvalidInput(name, shape_text(r.array), "expected shape (n, " + w + ") or (" + w + ",)");
  }
  r.data = r.array.data();
  for (py::ssize_t i = 0; i < r.n * width; ++i) {
    if (!std::isfinite(r.data[i])) {
      const std::string pointer = std::string(name) + (r.single ? "" : "/" + std::to_string(i / width)) + "/" +
                                  std::to_string(i % width);
      throw InvalidInput(pointer, value_text(r.data[i]), "must be a finite number");
    }
  }
  return r;
}

py::array_t<double> new_rows(py::ssize_t n, int width, bool single) {
  if (single) return py::array_t<double>(std::vector<py::ssize_t>{width});
  return py::array_t<double>(std::vector<py::ssize_t>{n, width});
}

py::array_t<double> new_matrices(py::ssize_t n, int rows, int columns, bool single) {
  if (single) return py::array_t<double>(std::vector<py::ssize_t>{rows, columns});
  return py::array_t<double>(std::vector<py::ssize_t>{n, rows, columns});
}

Pose pose_from_mm_deg(const double* row) {
  return Pose::from_euler(Vector3(row[0], row[1], row[2]),
                          Vector3(row[3], row[4], row[5]) * kRadPerDeg);
}

void pose_to_mm_deg(const Pose& X_BP, double* row) {
  const Vector6 c = X_BP.components();
  for (int j = 0; j < 6; ++j) row[j] = j < 3 ? c[j] : c[j] * kDegPerRad;
}

py::object to_python(const nlohmann::json& value) {
  return py::module_::import("json").attr("loads")(value.dump());
}

void register_invalid_input(py::module_& m) {
  static py::exception<InvalidInput> type(m, "InvalidInput", PyExc_ValueError);
  type.doc() =
      "Bad input from the caller: the field (``pointer``, a JSON pointer into the request, or the\n"
      "argument name and index for arrays), the offending ``value`` as text and the ``reason``.\n"
      "The same check and message as the CLI (exit code 2) and the HTTP API (422).";
  type.attr("pointer") = py::none();
  type.attr("value") = py::none();
  type.attr("reason") = py::none();
  invalid_input_type = type.ptr();
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const InvalidInput& e) {
      py::object instance = py::reinterpret_borrow<py::object>(invalid_input_type)(py::str(e.what()));
      instance.attr("pointer") = e.pointer();
      instance.attr("value") = e.value();
      instance.attr("reason") = e.reason();
      PyErr_SetObject(invalid_input_type, instance.ptr());
    }
  });
}

}  // namespace hexaglide::python

PYBIND11_MODULE(_hexaglide, m) {
  using namespace hexaglide::python;
  m.doc() =
      "Hexaglide kinematics, tolerance studies, geometry optimization and recording diagnosis:\n"
      "the C++ library's entry points (the ones the CLI calls) with NumPy arrays in and out.\n"
      "Frames: base B (fixed, z up), platform P; a pose is the platform origin in B and\n"
      "R_BP = Rz(rz)·Ry(ry)·Rx(rx). Lengths in mm, angles in degrees unless a name says rad.";
  m.attr("__version__") = HEXAGLIDE_VERSION;
  register_invalid_input(m);
  register_geometry(m);
  register_kinematics(m);
  register_study(m);
  register_design(m);
  register_diagnosis(m);
  register_commissioning(m);
  register_motion(m);
  register_check(m);
}
