# The Python extension hexaglide._hexaglide (pybind11): a shell over hexaglide::core and hexaglide::io.
# Built by setup.py (pip install --no-build-isolation .), which configures the root project with
# -DHEXAGLIDE_BUILD_PYTHON=ON and builds only this target.
find_package(pybind11 2.6 CONFIG REQUIRED)
# NO_EXTRAS: no link-time optimization (it made the link the slowest step), no stripping.
pybind11_add_module(_hexaglide NO_EXTRAS
  src/module.cpp
  src/geometry_bindings.cpp
  src/kinematics_bindings.cpp
  src/study_bindings.cpp
  src/design_bindings.cpp
  src/diagnosis_bindings.cpp
  src/commissioning_bindings.cpp
  src/motion_bindings.cpp
  src/check_bindings.cpp)
target_link_libraries(_hexaglide PRIVATE hexaglide::io)
