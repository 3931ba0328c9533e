# SPDX-License-Identifier: GPL-3.0-or-later
# Each CGAL-heavy translation unit costs ~50 s and 2.5 GB to compile (DESIGN §8):
# keep the number of test executables small and group related tests.
find_package(GTest REQUIRED)
include(GoogleTest)

# flowrep_add_test(<name> <sources>...): a GoogleTest executable registered with ctest.
function(flowrep_add_test name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE FlowRep::FlowRep GTest::gtest GTest::gtest_main)
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_compile_definitions(${name} PRIVATE
    FLOWREP_DATA_DIR="${PROJECT_SOURCE_DIR}/data"
    FLOWREP_TEST_DIR="${CMAKE_CURRENT_SOURCE_DIR}"
    FLOWREP_BINARY_DIR="${PROJECT_BINARY_DIR}")
  flowrep_set_warnings(${name})
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 120)
endfunction()

flowrep_add_test(test_package test_package.cpp)
flowrep_add_test(test_mesh_context test_mesh_context.cpp)
flowrep_add_test(test_io test_io.cpp)
find_package(nlohmann_json 3 REQUIRED)
target_link_libraries(test_io PRIVATE GTest::gmock nlohmann_json::nlohmann_json)

# End-to-end test of the flowrep program: exit codes 0/1/2 and network.json.
if(TARGET flowrep)
  add_test(NAME flowrep_cli
           COMMAND ${CMAKE_COMMAND} -DFLOWREP=$<TARGET_FILE:flowrep>
                   -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/flowrep_cli
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/flowrep_cli_test.cmake)
endif()

if(FLOWREP_BUILD_BENCHMARKS)
  add_subdirectory(benchmark)
endif()
