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
flowrep_add_test(test_network_optimizer test_network_optimizer.cpp)
flowrep_add_test(test_compute_curve_network test_compute_curve_network.cpp)
flowrep_add_test(test_correlation_clustering test_correlation_clustering.cpp)
flowrep_add_test(test_trim_curves test_trim_curves.cpp)
flowrep_add_test(test_curve_network test_curve_network.cpp test_descriptiveness.cpp)

if(FLOWREP_BUILD_BENCHMARKS)
  add_subdirectory(benchmark)
endif()
