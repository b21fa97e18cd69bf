find_package(GTest REQUIRED)
include(GoogleTest)

# One executable per module test file (tests/unit/<concept>/<module>_test.cpp, acceptance tests in
# tests/acceptance/), so that editing one module rebuilds and reruns only its test.
function(hexaglide_unit_test path)
  get_filename_component(name ${path} NAME)
  add_executable(${name} ${path}.cpp)
  target_link_libraries(${name} PRIVATE hexaglide::io GTest::gtest GTest::gtest_main)
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_compile_definitions(${name} PRIVATE
    HEXAGLIDE_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data"
    HEXAGLIDE_CLI_PATH="$<TARGET_FILE:hexaglide>")
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60)
endfunction()

foreach(path
    unit/kinematics/pose_test
    unit/kinematics/geometry_test
    unit/kinematics/kinematics_test
    unit/kinematics/jacobians_test
    unit/kinematics/workspace_test
    unit/study/tolerance_study_test
    unit/study/first_order_test
    unit/study/parallel_indices_test
    acceptance/paper_reproduction_test
    unit/io/json_reader_test
    unit/io/geometry_json_test
    unit/io/study_json_test
    unit/design/design_space_test
    unit/design/design_criteria_test
    unit/design/optimizer_test
    unit/io/optimizer_json_test
    unit/cli/cli_test
    unit/motion/trajectory_test
    unit/motion/path_deviation_test
    unit/motion/spiral_search_test
    unit/motion/workspace_maps_test
    unit/io/motion_json_test
    unit/cli/motion_command_test
    unit/diagnosis/recording_test
    unit/diagnosis/physics_effects_test
    unit/diagnosis/calibration_test
    unit/diagnosis/residual_analysis_test
    unit/diagnosis/effect_selection_test
    unit/diagnosis/site_readings_test
    unit/diagnosis/finding_sites_test
    unit/diagnosis/diagnosis_test
    unit/diagnosis/recording_synthesis_test
    unit/diagnosis/noise_floor_test
    unit/diagnosis/residual_structure_test
    unit/diagnosis/discovery_test
    unit/diagnosis/time_onset_test
    unit/diagnosis/measurement_lag_test
    unit/diagnosis/rotation_families_test
    unit/diagnosis/geometry_signal_families_test
    unit/diagnosis/grid_families_test
    unit/diagnosis/row_alignment_test
    unit/io/recording_csv_test
    unit/io/diagnosis_json_test
    acceptance/diagnosis_proof_test
    unit/design/candidate_evaluation_test
    unit/io/kinematics_json_test
    unit/io/candidate_evaluation_json_test
    unit/design/epigraph_test
    unit/cli/diagnose_command_test
    # commissioning (issue 13)
    unit/commissioning/machine_simulation_test
    unit/commissioning/calibration_plan_test
    unit/commissioning/compensation_test
    unit/commissioning/instrument_registration_test
    unit/io/controller_exports_test
    unit/io/commissioning_json_test
    acceptance/commissioning_closed_loop_test
    acceptance/calibration_plan_proof_test
    unit/cli/commissioning_command_test)
  hexaglide_unit_test(${path})
endforeach()
target_include_directories(epigraph_test PRIVATE ${PROJECT_SOURCE_DIR}/src/core)  # an internal header
target_include_directories(parallel_indices_test PRIVATE ${PROJECT_SOURCE_DIR}/src/core)  # an internal header
# Recording assembly from raw traces (issue 18).
foreach(path
    unit/diagnosis/trace_assembly_test
    unit/diagnosis/trace_synthesis_test
    unit/io/trace_csv_test
    unit/cli/recording_command_test
    acceptance/trace_assembly_proof_test)
  hexaglide_unit_test(${path})
endforeach()
add_dependencies(recording_command_test hexaglide)
add_dependencies(diagnose_command_test hexaglide)
add_dependencies(cli_test hexaglide)
add_dependencies(motion_command_test hexaglide)
add_dependencies(commissioning_command_test hexaglide)

# Issue 12 blind proof. Always: the synthesizer's concealed effects, the scorer and the case table.
# The DEV blind criteria (ctest -L discovery_dev) are registered with -DHEXAGLIDE_DISCOVERY_DEV=ON
# once the estimator's method is merged; the SEALED sets' diagnoses are never registered: the
# coordinator runs build/tests/discovery_sealed{,2,3,4,5,6,7,8,9,10}_scores once each, at the end (ctest runs only
# SEALED3's to SEALED10's --check-synthesis, which diagnose nothing).
option(HEXAGLIDE_DISCOVERY_DEV "register the issue-12 DEV blind test (ctest label discovery_dev)" OFF)
add_library(discovery_proof_support STATIC acceptance/discovery_cases.cpp acceptance/discovery_proof_scoring.cpp
  acceptance/discovery_synthesis_check.cpp acceptance/discovery_sealed_main.cpp)
target_link_libraries(discovery_proof_support PUBLIC hexaglide::io)
target_include_directories(discovery_proof_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
hexaglide_unit_test(unit/io/recording_synthesis_json_test)
hexaglide_unit_test(acceptance/discovery_proof_scoring_test)
target_link_libraries(discovery_proof_scoring_test PRIVATE discovery_proof_support)
add_executable(discovery_proof_test acceptance/discovery_proof_test.cpp)
target_link_libraries(discovery_proof_test PRIVATE discovery_proof_support GTest::gtest GTest::gtest_main)
target_compile_definitions(discovery_proof_test PRIVATE HEXAGLIDE_CLI_PATH="$<TARGET_FILE:hexaglide>")
add_dependencies(discovery_proof_test hexaglide)
if(HEXAGLIDE_DISCOVERY_DEV)
  add_test(NAME discovery_dev COMMAND discovery_proof_test)
  set_tests_properties(discovery_dev PROPERTIES LABELS discovery_dev TIMEOUT 900 RUN_SERIAL TRUE)
endif()
# An executable that diagnoses cases with the CLI: discovery_scores(NAME [EXCLUDE_FROM_ALL] SOURCES...).
function(discovery_scores name)
  cmake_parse_arguments(arg "EXCLUDE_FROM_ALL" "" "" ${ARGN})
  if(arg_EXCLUDE_FROM_ALL)
    add_executable(${name} EXCLUDE_FROM_ALL ${arg_UNPARSED_ARGUMENTS})
  else()
    add_executable(${name} ${arg_UNPARSED_ARGUMENTS})
  endif()
  target_link_libraries(${name} PRIVATE discovery_proof_support)
  target_compile_definitions(${name} PRIVATE HEXAGLIDE_CLI_PATH="$<TARGET_FILE:hexaglide>")
  add_dependencies(${name} hexaglide)
endfunction()
# A sealed set's --check-synthesis in ctest (no diagnosis): a fixture builds the target first, as it
# is not in the default build.
function(discovery_check_synthesis_test set)
  add_test(NAME discovery_${set}_build COMMAND ${CMAKE_COMMAND} --build ${CMAKE_BINARY_DIR} --target discovery_${set}_scores)
  set_tests_properties(discovery_${set}_build PROPERTIES FIXTURES_SETUP discovery_${set} TIMEOUT 600)
  add_test(NAME discovery_${set}_check_synthesis COMMAND discovery_${set}_scores --check-synthesis)
  set_tests_properties(discovery_${set}_check_synthesis PROPERTIES FIXTURES_REQUIRED discovery_${set} TIMEOUT 300)
endfunction()
discovery_scores(discovery_sealed_scores acceptance/discovery_sealed_scores.cpp acceptance/discovery_sealed_cases.cpp)
# The second SEALED set (issue 12, round 2): built only when asked for (never by default, never in ctest);
# the coordinator runs build/tests/discovery_sealed2_scores once, after the merge.
discovery_scores(discovery_sealed2_scores EXCLUDE_FROM_ALL acceptance/discovery_sealed2_scores.cpp
  acceptance/discovery_sealed2_cases.cpp)
# The noise floor and the verdict's signals over DEV, SEALED and SEALED2 (issue 12, round 3; tuned-on
# data, not blind): built only when asked for, never in ctest.
discovery_scores(discovery_floor_report EXCLUDE_FROM_ALL acceptance/discovery_floor_report.cpp
  acceptance/discovery_sealed_cases.cpp acceptance/discovery_sealed2_cases.cpp)

# The third SEALED set (issue 12, round 3): built only when asked for; the coordinator runs
# build/tests/discovery_sealed3_scores once, after the merge. ctest runs only its --check-synthesis.
discovery_scores(discovery_sealed3_scores EXCLUDE_FROM_ALL acceptance/discovery_sealed3_scores.cpp
  acceptance/discovery_sealed3_cases.cpp)
discovery_check_synthesis_test(sealed3)
# The fourth SEALED set (issue 12, round 4): as the third, built only when asked for; the coordinator
# runs build/tests/discovery_sealed4_scores once, after the merge; ctest runs only its --check-synthesis.
discovery_scores(discovery_sealed4_scores EXCLUDE_FROM_ALL acceptance/discovery_sealed4_scores.cpp
  acceptance/discovery_sealed4_cases.cpp)
discovery_check_synthesis_test(sealed4)
# The fifth SEALED set (issue 12, round 5): as the fourth, built only when asked for; the coordinator
# runs build/tests/discovery_sealed5_scores once, after the merge; ctest runs only its --check-synthesis.
discovery_scores(discovery_sealed5_scores EXCLUDE_FROM_ALL acceptance/discovery_sealed5_scores.cpp
  acceptance/discovery_sealed5_cases.cpp)
discovery_check_synthesis_test(sealed5)
# The sixth SEALED set (issue 12, round 7): as the fifth, built only when asked for; the coordinator
# runs build/tests/discovery_sealed6_scores once, after the merge; ctest runs only its --check-synthesis.
discovery_scores(discovery_sealed6_scores EXCLUDE_FROM_ALL acceptance/discovery_sealed6_scores.cpp
  acceptance/discovery_sealed6_cases.cpp)
discovery_check_synthesis_test(sealed6)
# The seventh SEALED set (issue 12, round 8): as the sixth, built only when asked for; the coordinator
# runs build/tests/discovery_sealed7_scores once, after the merge; ctest runs only its --check-synthesis.
discovery_scores(discovery_sealed7_scores EXCLUDE_FROM_ALL acceptance/discovery_sealed7_scores.cpp
  acceptance/discovery_sealed7_cases.cpp)
discovery_check_synthesis_test(sealed7)
# The eighth SEALED set (issue 12, round 9): as the seventh, built only when asked for; the coordinator
# runs build/tests/discovery_sealed8_scores once, after the merge; ctest runs only its --check-synthesis.
discovery_scores(discovery_sealed8_scores EXCLUDE_FROM_ALL acceptance/discovery_sealed8_scores.cpp
  acceptance/discovery_sealed8_cases.cpp)
discovery_check_synthesis_test(sealed8)
# The ninth SEALED set (issue 12, round 11): as the eighth, built only when asked for; the coordinator
# runs build/tests/discovery_sealed9_scores once, after the merge; ctest runs only its --check-synthesis.
discovery_scores(discovery_sealed9_scores EXCLUDE_FROM_ALL acceptance/discovery_sealed9_scores.cpp
  acceptance/discovery_sealed9_cases.cpp)
discovery_check_synthesis_test(sealed9)
# The tenth SEALED set (issue 12, round 13): as the ninth, built only when asked for; the coordinator
# runs build/tests/discovery_sealed10_scores once, after the merge; ctest runs only its --check-synthesis.
discovery_scores(discovery_sealed10_scores EXCLUDE_FROM_ALL acceptance/discovery_sealed10_scores.cpp
  acceptance/discovery_sealed10_cases.cpp)
discovery_check_synthesis_test(sealed10)

# The combination STRESS set (issue 12, round 13; development data): 60 two- and three-effect cases
# drawn from every out-of-library and library-untold case of DEV and SEALED..SEALED9. Built only when
# asked for; ctest runs only its --check-synthesis.
discovery_scores(discovery_combination_stress_scores EXCLUDE_FROM_ALL acceptance/discovery_combination_stress_scores.cpp
  acceptance/discovery_combination_stress.cpp acceptance/discovery_sealed_cases.cpp acceptance/discovery_sealed2_cases.cpp
  acceptance/discovery_sealed3_cases.cpp acceptance/discovery_sealed4_cases.cpp acceptance/discovery_sealed5_cases.cpp
  acceptance/discovery_sealed6_cases.cpp acceptance/discovery_sealed7_cases.cpp acceptance/discovery_sealed8_cases.cpp
  acceptance/discovery_sealed9_cases.cpp)
discovery_check_synthesis_test(combination_stress)
hexaglide_unit_test(acceptance/discovery_combination_stress_test)
target_sources(discovery_combination_stress_test PRIVATE acceptance/discovery_combination_stress.cpp
  acceptance/discovery_sealed_cases.cpp acceptance/discovery_sealed2_cases.cpp acceptance/discovery_sealed3_cases.cpp
  acceptance/discovery_sealed4_cases.cpp acceptance/discovery_sealed5_cases.cpp acceptance/discovery_sealed6_cases.cpp
  acceptance/discovery_sealed7_cases.cpp acceptance/discovery_sealed8_cases.cpp acceptance/discovery_sealed9_cases.cpp)
target_link_libraries(discovery_combination_stress_test PRIVATE discovery_proof_support)
add_test(NAME example.synth_effect_spec COMMAND hexaglide synth --stops 200 --effect-spec
  ${PROJECT_SOURCE_DIR}/examples/recordings/concealed-effects.spec.json --out ${CMAKE_CURRENT_BINARY_DIR}/concealed.csv
  --truth ${CMAKE_CURRENT_BINARY_DIR}/concealed.truth.json)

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
hexaglide_api_test(security_test)
hexaglide_api_test(commissioning_api_test)  # issue 13
hexaglide_api_test(static_assets_test)  # issue 14: the page's files

# Design checks against an accuracy budget (issue 17): core, io, CLI, API, the examples.
foreach(path unit/check/accuracy_budget_test unit/check/design_check_test unit/io/check_json_test
             unit/cli/check_command_test)
  hexaglide_unit_test(${path})
endforeach()
add_dependencies(check_command_test hexaglide)
target_compile_definitions(check_json_test PRIVATE HEXAGLIDE_EXAMPLES_DIR="${PROJECT_SOURCE_DIR}/examples")
target_compile_definitions(check_command_test PRIVATE HEXAGLIDE_EXAMPLES_DIR="${PROJECT_SOURCE_DIR}/examples")
hexaglide_api_test(check_api_test)
add_test(NAME example.check_prototype_passes
  COMMAND hexaglide check --budget ${examples}/check/prototype-budget.json --preset paper-prototype)
# Exit code 1 exactly (a broken limit), not 2 (bad input), and the report says by how much.
add_test(NAME example.check_0p1mm_fails
  COMMAND sh -c "\"$0\" check --budget \"$1\" --preset paper-prototype > \"$2\"; rc=$?; grep 'broken by' \"$2\" && test $rc -eq 1"
          $<TARGET_FILE:hexaglide> ${examples}/check/prototype-0.1mm-budget.json ${CMAKE_CURRENT_BINARY_DIR}/check-0p1mm.txt)
hexaglide_api_test(recording_api_test)
# Shared job store, workers and shards (issue 16); tests/scale/run.sh runs job_store_test against PostgreSQL too.
hexaglide_api_test(job_store_test)
hexaglide_api_test(shared_jobs_test)
# A worker or an API-only replica without a shared store is a usage error (exit 2), not a silent no-op.
add_test(NAME cli.worker_needs_a_shared_store
  COMMAND sh -c "\"$0\" worker --job-store sqlite 2>&1 | grep -q 'postgresql://' && { \"$0\" worker --job-store sqlite; test $? -eq 2; }"
          $<TARGET_FILE:hexaglide>)
add_test(NAME cli.serve_no_worker_needs_a_shared_store
  COMMAND sh -c "timeout 10 \"$0\" serve --port 0 --no-worker 2>&1 | grep -q no-worker && { timeout 10 \"$0\" serve --port 0 --no-worker; test $? -eq 2; }"
          $<TARGET_FILE:hexaglide>)

# Issue 10/11 leftovers (service): enum tables, result-size bounds, client disconnects.
hexaglide_unit_test(unit/io/enum_names_test)
hexaglide_unit_test(unit/io/result_size_test)
target_compile_definitions(result_size_test PRIVATE HEXAGLIDE_EXAMPLES_DIR="${PROJECT_SOURCE_DIR}/examples")
hexaglide_api_test(request_limits_test)
hexaglide_unit_test(unit/design/search_ledger_test)
target_include_directories(search_ledger_test PRIVATE ${PROJECT_SOURCE_DIR}/src/core)  # an internal header
