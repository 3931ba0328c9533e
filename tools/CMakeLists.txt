# SPDX-License-Identifier: GPL-3.0-or-later
# The programs built on the package: the command-line tool `flowrep` and three
# programs around it (make_shapes, compare_networks, evaluate_shapes). Only these
# need CLI11; none includes FlowRep's internal/ headers.
find_package(CLI11 REQUIRED)

# flowrep_add_tool(<name> <sources>...): a program linked to FlowRep and the test shapes,
# compiled with -O2 in Release builds (cmake/FlowRepOptimization.cmake) except `flowrep` and
# `remesh`, the remesher's benchmark, which keep the build type's flags as the benchmarks do.
function(flowrep_add_tool name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE FlowRep::FlowRep)
  flowrep_set_warnings(${name})
  if(NOT name STREQUAL "flowrep" AND NOT name STREQUAL "remesh")
    flowrep_use_quick_optimization(${name})
  endif()
endfunction()

# The command-line program (doc/manual.md, "The flowrep command line").
flowrep_add_tool(flowrep flowrep.cpp)
target_link_libraries(flowrep PRIVATE CLI11::CLI11)

# The generated test shapes as OBJ files (data/README.md).
flowrep_add_tool(make_shapes make_shapes.cpp)
target_link_libraries(make_shapes PRIVATE FlowRep::shapes)

# The reconstruction error of every generated shape's network.
flowrep_add_tool(evaluate_shapes evaluate_shapes.cpp)
target_link_libraries(evaluate_shapes PRIVATE FlowRep::shapes)
if(FLOWREP_BUILD_TESTS)   # every generated shape gets a reconstruction error
  add_test(NAME tool_evaluate_shapes COMMAND evaluate_shapes 0.75)
  set_tests_properties(tool_evaluate_shapes PROPERTIES LABELS tool TIMEOUT 120
    FAIL_REGULAR_EXPRESSION "n/a|error")
endif()

# Peers side by side: FlowRep, CGAL VSA with FlowRep's region count, ridges-only.
flowrep_add_tool(compare_networks compare_networks.cpp)
target_link_libraries(compare_networks PRIVATE CLI11::CLI11 FlowRep::shapes)
if(FLOWREP_BUILD_TESTS)   # JSON rows of all methods, finite errors, VSA at FlowRep's region count, bad usage
  add_test(NAME tool_compare_networks
           COMMAND ${CMAKE_COMMAND} -DCOMPARE=$<TARGET_FILE:compare_networks>
                   -DMESH=${PROJECT_SOURCE_DIR}/data/capped_cylinder.obj -DTARGET_FACES=2000
                   -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/compare_networks_test
                   -P ${PROJECT_SOURCE_DIR}/test/compare_networks_test.cmake)
  set_tests_properties(tool_compare_networks PROPERTIES LABELS tool TIMEOUT 300)
endif()

# Curvature-aligned quad-dominant remeshing of a mesh or of a non-aligned generated shape
# (doc/benchmarks.md, "Curvature-aligned remeshing").
flowrep_add_tool(remesh remesh.cpp)
target_link_libraries(remesh PRIVATE FlowRep::shapes)
