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
    cli_test)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/unit/${name}.cpp)
    hexaglide_unit_test(${name})
  endif()
endforeach()
