find_package(GTest REQUIRED)
include(GoogleTest)

# One executable per module test file (tests/unit/<module>_test.cpp), so that editing one module
# rebuilds and reruns only its test.
function(hexaglide_unit_test name)
  add_executable(${name} unit/${name}.cpp)
  target_link_libraries(${name} PRIVATE hexaglide::io GTest::gtest GTest::gtest_main)
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_compile_definitions(${name} PRIVATE
    HEXAGLIDE_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data"
    HEXAGLIDE_CLI_PATH="$<TARGET_FILE:hexaglide>")
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60)
endfunction()

foreach(name
    pose_test
    geometry_test
    kinematics_test
    jacobians_test
    workspace_test
    tolerance_study_test
    first_order_test
    paper_reproduction_test
    json_reader_test
    geometry_json_test
    study_json_test
    design_space_test
    design_criteria_test
    optimizer_test
    optimization_json_test
    cli_test
    trajectory_test
    path_deviation_test
    spiral_search_test
    workspace_maps_test
    motion_json_test
    motion_command_test
    recording_test
    physics_effects_test
    calibration_test
    residual_analysis_test
    effect_selection_test
    diagnosis_test
    recording_synthesis_test
    recording_csv_test
    diagnosis_json_test
    diagnosis_proof_test
    diagnose_command_test)
  hexaglide_unit_test(${name})
endforeach()
add_dependencies(diagnose_command_test hexaglide)
add_dependencies(cli_test hexaglide)
add_dependencies(motion_command_test hexaglide)

# The examples must keep working: each runs and exits 0.
set(examples ${PROJECT_SOURCE_DIR}/examples)
add_test(NAME example.cpp_single_pose COMMAND example_single_pose)
add_test(NAME example.study_request COMMAND hexaglide study --request ${examples}/study-request.json --json)
add_test(NAME example.pose_list_study COMMAND hexaglide study --request ${examples}/pose-list-study.json)
add_test(NAME example.prototype_geometry COMMAND hexaglide geometry --geometry ${examples}/paper-prototype.geometry.json)
add_test(NAME example.tilted_geometry COMMAND hexaglide study --geometry ${examples}/tilted-axes.geometry.json --source combined --samples 20)
add_test(NAME example.recording_diagnosis COMMAND hexaglide diagnose --recording ${examples}/recordings/recording-c.csv)
add_test(NAME example.optimization_acceptance COMMAND hexaglide optimize --request ${examples}/optimization/acceptance.json)

# API tests: a real server on a free port (in-process, or the CLI as a child process).
function(hexaglide_api_test name)
  add_executable(${name} api/${name}.cpp)
  target_link_libraries(${name} PRIVATE hexaglide::service GTest::gtest GTest::gtest_main)
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/src)
  target_compile_definitions(${name} PRIVATE
    HEXAGLIDE_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data"
    HEXAGLIDE_OPENAPI_PATH="${PROJECT_SOURCE_DIR}/api/openapi.yaml"
    HEXAGLIDE_EXAMPLES_DIR="${PROJECT_SOURCE_DIR}/examples"
    HEXAGLIDE_CLI_PATH="$<TARGET_FILE:hexaglide>")
  add_dependencies(${name} hexaglide)
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES RUN_SERIAL TRUE)
endfunction()

hexaglide_api_test(service_api_test)
hexaglide_api_test(hardening_test)
hexaglide_api_test(restart_test)
hexaglide_api_test(openapi_routes_test)
