# SPDX-License-Identifier: GPL-3.0-or-later
# flowrep_add_example(<name> <sources>...): an example program linked to FlowRep,
# compiled with -O2 in Release builds (cmake/FlowRepOptimization.cmake) except `flowrep`.
function(flowrep_add_example name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE FlowRep::FlowRep)
  flowrep_set_warnings(${name})
  if(NOT name STREQUAL "flowrep")
    flowrep_use_quick_optimization(${name})
  endif()
endfunction()

flowrep_add_example(mesh_context_example mesh_context_example.cpp)
if(FLOWREP_BUILD_TESTS)   # the README example runs and finds the regular torus
  add_test(NAME example_mesh_context COMMAND mesh_context_example)
  set_tests_properties(example_mesh_context PROPERTIES LABELS example
    PASS_REGULAR_EXPRESSION "^768 quads, mean edge length [0-9.]+, bbox diagonal [0-9.]+, 0 irregular vertices")
endif()

flowrep_add_example(one_call_example one_call_example.cpp)
if(FLOWREP_BUILD_TESTS)   # the README one-call example: a network on the bundled torus, every d_c < d_max
  add_test(NAME example_one_call COMMAND one_call_example ${PROJECT_SOURCE_DIR}/data/torus.obj)
  set_tests_properties(example_one_call PROPERTIES LABELS example TIMEOUT 120
    PASS_REGULAR_EXPRESSION "^[1-9][0-9]* curves, [1-9][0-9]* regions, max d_c [0-9.e+-]+ deg < d_max 20")
endif()

flowrep_add_example(readme_example readme_example.cpp)
if(FLOWREP_BUILD_TESTS)   # README's 10-line example: runs on the bundled torus, and README shows this very file
  add_test(NAME example_readme COMMAND readme_example ${PROJECT_SOURCE_DIR}/data/torus.obj)
  set_tests_properties(example_readme PROPERTIES LABELS example TIMEOUT 120) # exit code 0: max d_c < d_max
  add_test(NAME readme_example_in_sync
           COMMAND ${CMAKE_COMMAND} -DREADME=${PROJECT_SOURCE_DIR}/README.md
                   -DEXAMPLE=${CMAKE_CURRENT_SOURCE_DIR}/readme_example.cpp
                   -P ${PROJECT_SOURCE_DIR}/cmake/check_readme_example.cmake)
  set_tests_properties(readme_example_in_sync PROPERTIES LABELS example)
endif()

# The command-line program (DESIGN §6): CLI11 for the options, nlohmann/json for network.json.
find_package(CLI11 REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
flowrep_add_example(flowrep flowrep.cpp)
target_link_libraries(flowrep PRIVATE CLI11::CLI11 nlohmann_json::nlohmann_json)

flowrep_add_example(make_shapes make_shapes.cpp)

# The output files (OBJ, JSON, PLY, SVG) of a hand-made network on the torus.
flowrep_add_example(network_outputs_example network_outputs_example.cpp)
target_link_libraries(network_outputs_example PRIVATE nlohmann_json::nlohmann_json)
if(FLOWREP_BUILD_TESTS)
  add_test(NAME example_network_outputs
           COMMAND network_outputs_example ${CMAKE_CURRENT_BINARY_DIR}/network_outputs_example_out)
  set_tests_properties(example_network_outputs PROPERTIES LABELS example
    PASS_REGULAR_EXPRESSION "wrote .*network.json")
endif()
flowrep_add_example(evaluate_shapes evaluate_shapes.cpp)
if(FLOWREP_BUILD_TESTS)   # every generated shape gets a reconstruction error (issue 9)
  add_test(NAME example_evaluate_shapes COMMAND evaluate_shapes 0.75)
  set_tests_properties(example_evaluate_shapes PROPERTIES LABELS example TIMEOUT 120
    FAIL_REGULAR_EXPRESSION "n/a|error")
endif()

# Peers side by side (issue 9 part 2): FlowRep, CGAL VSA with FlowRep's region count, ridges-only.
flowrep_add_example(compare_networks compare_networks.cpp)
target_link_libraries(compare_networks PRIVATE CLI11::CLI11 nlohmann_json::nlohmann_json)
if(FLOWREP_BUILD_TESTS)   # JSON rows of all methods, finite errors, VSA at FlowRep's region count, bad usage
  add_test(NAME example_compare_networks
           COMMAND ${CMAKE_COMMAND} -DCOMPARE=$<TARGET_FILE:compare_networks>
                   -DMESH=${PROJECT_SOURCE_DIR}/data/capped_cylinder.obj -DTARGET_FACES=2000
                   -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/compare_networks_test
                   -P ${PROJECT_SOURCE_DIR}/test/compare_networks_test.cmake)
  set_tests_properties(example_compare_networks PROPERTIES LABELS example TIMEOUT 300)
endif()

# Step by step with Curve_network_extractor: prints each stage and checks the invariants
# between them (issue 11); `--figures DIR` also draws the manual's pipeline figures (doc/).
flowrep_add_example(step_by_step_example step_by_step_example.cpp)
if(FLOWREP_BUILD_TESTS)
  add_test(NAME example_step_by_step COMMAND step_by_step_example ${PROJECT_SOURCE_DIR}/data/vase.obj
           --figures ${CMAKE_CURRENT_BINARY_DIR})
  set_tests_properties(example_step_by_step PROPERTIES LABELS example TIMEOUT 120
    PASS_REGULAR_EXPRESSION "PASS: every stage invariant holds" FAIL_REGULAR_EXPRESSION "FAILED")
endif()

# A custom NetworkOptimizerTraits model (length-penalising cost): differs from the default, meets d_max.
flowrep_add_example(custom_traits_example custom_traits_example.cpp)
if(FLOWREP_BUILD_TESTS)
  add_test(NAME example_custom_traits COMMAND custom_traits_example ${PROJECT_SOURCE_DIR}/data/vase.obj)
  set_tests_properties(example_custom_traits PROPERTIES LABELS example TIMEOUT 120
    PASS_REGULAR_EXPRESSION "PASS: custom traits network differs and meets d_max" FAIL_REGULAR_EXPRESSION "FAILED")
endif()

# Trim curves only (stage 1), written as OBJ polylines: the sharp rims of the capped
# cylinder (dihedral creases) and of the beveled one (ridges), two loops each.
flowrep_add_example(trim_curves_example trim_curves_example.cpp)
if(FLOWREP_BUILD_TESTS)
  foreach(shape capped_cylinder beveled_crease)
    add_test(NAME example_trim_curves_${shape}
             COMMAND trim_curves_example ${PROJECT_SOURCE_DIR}/data/${shape}.obj --expect 2
                     -o ${CMAKE_CURRENT_BINARY_DIR}/trims_${shape}.obj)
    set_tests_properties(example_trim_curves_${shape} PROPERTIES LABELS example TIMEOUT 120
      PASS_REGULAR_EXPRESSION "PASS: 2 trim curves" FAIL_REGULAR_EXPRESSION "FAILED")
  endforeach()
endif()

# Using a computed network: walking curves / junctions / regions, drawing, reconstruction.
flowrep_add_example(using_network_example using_network_example.cpp)
if(FLOWREP_BUILD_TESTS)
  add_test(NAME example_using_network COMMAND using_network_example ${PROJECT_SOURCE_DIR}/data/vase.obj
           ${CMAKE_CURRENT_BINARY_DIR}/using_network_out)
  set_tests_properties(example_using_network PROPERTIES LABELS example TIMEOUT 120
    PASS_REGULAR_EXPRESSION "PASS: network walked, drawn and reconstructed" FAIL_REGULAR_EXPRESSION "FAILED")
endif()

# Curvature-aligned quad-dominant remeshing of a mesh or of a non-aligned generated shape.
flowrep_add_example(remesh_example remesh_example.cpp)
