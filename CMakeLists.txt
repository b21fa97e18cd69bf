cmake_minimum_required(VERSION 3.22)
project(hexaglide VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()
set(CMAKE_CXX_FLAGS_RELEASE "-O3 -DNDEBUG")

option(HEXAGLIDE_BUILD_TESTS "Build the GoogleTest suites" ON)
option(HEXAGLIDE_BUILD_BENCH "Build the Google Benchmark programs" ON)

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(Threads REQUIRED)
# Debian ships two NLopt configs (C and C++); take the C++ one: the runtime image has libnlopt-cxx0.
find_package(NLopt REQUIRED CONFIG HINTS /usr/lib/${CMAKE_LIBRARY_ARCHITECTURE}/cmake/nlopt_cxx)

add_compile_options(-Wall -Wextra -Wpedantic)
# Rebuilds of an unchanged file come from ccache where it is installed (scripts/install-deps.sh).
find_program(HEXAGLIDE_CCACHE ccache)
if(HEXAGLIDE_CCACHE AND NOT CMAKE_CXX_COMPILER_LAUNCHER)
  set(CMAKE_CXX_COMPILER_LAUNCHER ${HEXAGLIDE_CCACHE})
endif()

# hexaglide::core: the maths. No JSON, no HTTP, no files.
add_library(hexaglide_core
  src/core/invalid_input.cpp
  src/core/kinematics/pose.cpp
  src/core/kinematics/geometry.cpp
  src/core/kinematics/kinematics.cpp
  src/core/kinematics/geometric_parameters.cpp
  src/core/kinematics/jacobians.cpp
  src/core/kinematics/workspace.cpp
  src/core/study/tolerance_study.cpp
  src/core/study/first_order.cpp
  src/core/study/paper_reference.cpp
  src/core/design/candidate_evaluation.cpp
  src/core/design/design_space.cpp
  src/core/design/design_criteria.cpp
  src/core/design/optimizer.cpp
  src/core/motion/trajectory.cpp
  src/core/motion/path_deviation.cpp
  src/core/motion/spiral_search.cpp
  src/core/motion/workspace_maps.cpp
  src/core/diagnosis/recording.cpp
  src/core/diagnosis/physics_effects.cpp
  src/core/diagnosis/calibration.cpp
  src/core/diagnosis/residual_analysis.cpp
  src/core/diagnosis/effect_selection.cpp
  src/core/diagnosis/site_readings.cpp
  src/core/diagnosis/finding_sites.cpp
  src/core/diagnosis/diagnosis.cpp
  src/core/diagnosis/noise_floor.cpp
  src/core/diagnosis/residual_structure.cpp
  src/core/diagnosis/row_alignment.cpp
  src/core/diagnosis/discovery_dictionary.cpp
  src/core/diagnosis/discovery_local_families.cpp
  src/core/diagnosis/discovery_time_families.cpp
  src/core/diagnosis/discovery_lag_families.cpp
  src/core/diagnosis/discovery_rotation_families.cpp
  src/core/diagnosis/discovery_geometry_families.cpp
  src/core/diagnosis/discovery_grid_families.cpp
  src/core/diagnosis/signal_families.cpp
  src/core/diagnosis/synthesis_effects.cpp
  src/core/diagnosis/recording_synthesis.cpp
  # commissioning (issue 13)
  src/core/commissioning/machine_simulation.cpp
  src/core/commissioning/calibration_plan.cpp
  src/core/commissioning/compensation.cpp
  src/core/commissioning/instrument_registration.cpp
  src/core/check/accuracy_budget.cpp
  src/core/check/design_check.cpp
  src/core/diagnosis/trace_assembly.cpp
  src/core/diagnosis/trace_synthesis.cpp)
target_include_directories(hexaglide_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include
  PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src/core)
target_link_libraries(hexaglide_core PUBLIC Eigen3::Eigen Threads::Threads)
target_link_libraries(hexaglide_core PRIVATE NLopt::nlopt_cxx)
target_compile_definitions(hexaglide_core PUBLIC HEXAGLIDE_VERSION="${PROJECT_VERSION}")
add_library(hexaglide::core ALIAS hexaglide_core)

# hexaglide::io: JSON mapping of the public types, with validation.
add_library(hexaglide_io
  src/io/json_reader.cpp
  src/io/utf8.cpp
  src/io/geometry_json.cpp
  src/io/study_json.cpp
  src/io/kinematics_json.cpp
  src/io/candidate_evaluation_json.cpp
  src/io/optimizer_json.cpp
  src/io/motion_json.cpp
  src/io/recording_csv.cpp
  src/io/recording_synthesis_json.cpp
  src/io/diagnosis_json.cpp
  # commissioning (issue 13)
  src/io/controller_exports.cpp
  src/io/commissioning_json.cpp
  src/io/check_json.cpp
  src/io/check_report.cpp
  src/io/trace_csv.cpp
  src/io/trace_assembly_json.cpp
  src/io/result_size.cpp)  # result-size bounds at POST (issue 11)
target_link_libraries(hexaglide_io PUBLIC hexaglide::core nlohmann_json::nlohmann_json)
add_library(hexaglide::io ALIAS hexaglide_io)
# The Python extension links core and io into a shared object: position-independent code. Set for
# every build, so that setup.py builds the extension in the main build directory from its objects.
set_target_properties(hexaglide_core hexaglide_io PROPERTIES POSITION_INDEPENDENT_CODE ON)
option(HEXAGLIDE_BUILD_PYTHON "Build the Python extension (python/; setup.py turns it on)" OFF)
if(HEXAGLIDE_BUILD_PYTHON)
  add_subdirectory(python)
endif()

# hexaglide::service: the HTTP shell over core and io (cpp-httplib, SQLite).
find_package(PkgConfig REQUIRED)
pkg_check_modules(HTTPLIB REQUIRED IMPORTED_TARGET cpp-httplib)
find_package(SQLite3 REQUIRED)
find_package(OpenSSL REQUIRED)
add_library(hexaglide_service
  src/service/service.cpp
  src/service/problem.cpp
  src/service/request_body.cpp
  src/service/sql_job_store.cpp
  src/service/sqlite_job_store.cpp
  src/service/postgres_job_store.cpp
  src/service/evaluation_shards.cpp
  src/service/pareto_shards.cpp
  src/service/job_runner.cpp
  src/service/kinematics_routes.cpp
  src/service/job_routes.cpp
  src/service/motion_routes.cpp
  src/service/request_reader.cpp
  src/service/request_watch.cpp
  src/service/fronted_server.cpp
  src/service/access_control.cpp
  src/service/commissioning_routes.cpp
  src/service/recording_routes.cpp
  src/service/static_assets.cpp)
find_package(ZLIB REQUIRED)
pkg_check_modules(LIBPQ REQUIRED IMPORTED_TARGET libpq)  # the shared job store (issue 16)
target_link_libraries(hexaglide_service PUBLIC hexaglide::io PkgConfig::HTTPLIB SQLite::SQLite3 OpenSSL::Crypto ZLIB::ZLIB
                      PkgConfig::LIBPQ)
add_library(hexaglide::service ALIAS hexaglide_service)

add_executable(hexaglide
  src/cli/main.cpp
  src/cli/serve_command.cpp
  src/cli/health_command.cpp
  src/cli/arguments.cpp
  src/cli/study_command.cpp
  src/cli/pose_commands.cpp
  src/cli/geometry_command.cpp
  src/cli/optimize_command.cpp
  src/cli/motion_command.cpp
  src/cli/diagnose_command.cpp
  src/cli/synth_command.cpp
  src/cli/commissioning_commands.cpp
  src/cli/check_command.cpp
  src/cli/recording_command.cpp
  src/cli/synth_traces.cpp
  src/cli/worker_command.cpp)
target_link_libraries(hexaglide PRIVATE hexaglide::io hexaglide::service)

if(HEXAGLIDE_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(HEXAGLIDE_BUILD_BENCH)
  add_subdirectory(bench)
endif()

add_executable(example_single_pose examples/cpp/single_pose.cpp)
target_link_libraries(example_single_pose PRIVATE hexaglide::core)

install(TARGETS hexaglide RUNTIME DESTINATION bin)
install(DIRECTORY web/ DESTINATION web)
install(FILES api/openapi.yaml DESTINATION api)
