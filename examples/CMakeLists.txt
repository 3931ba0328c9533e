# SPDX-License-Identifier: GPL-3.0-or-later
# Minimal examples a user copies: each needs FlowRep::FlowRep only (no CLI11, no
# test support) and reads a bundled mesh. The programs (flowrep, make_shapes, ...)
# are in tools/.
# flowrep_add_example(<name> <sources>...): an example program linked to FlowRep,
# compiled with -O2 in Release builds (cmake/FlowRepOptimization.cmake).
function(flowrep_add_example name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE FlowRep::FlowRep)
  flowrep_set_warnings(${name})
  flowrep_use_quick_optimization(${name})
endfunction()

flowrep_add_example(mesh_context_example mesh_context_example.cpp)
if(FLOWREP_BUILD_TESTS)   # stage 0 on the bundled torus: 96 x 32 regular quads
  add_test(NAME example_mesh_context COMMAND mesh_context_example ${PROJECT_SOURCE_DIR}/data/torus.obj)
  set_tests_properties(example_mesh_context PROPERTIES LABELS example
    PASS_REGULAR_EXPRESSION "^3072 quads, mean edge length [0-9.]+, bbox diagonal [0-9.]+, 0 irregular vertices")
endif()

# One call with the default options; README shows this very file.
flowrep_add_example(one_call_example one_call_example.cpp)
if(FLOWREP_BUILD_TESTS)   # a network on the bundled torus; exit code 0: every d_c < d_max
  add_test(NAME example_one_call COMMAND one_call_example ${PROJECT_SOURCE_DIR}/data/torus.obj)
  set_tests_properties(example_one_call PROPERTIES LABELS example TIMEOUT 120)
  add_test(NAME readme_example_in_sync
           COMMAND ${CMAKE_COMMAND} -DREADME=${PROJECT_SOURCE_DIR}/README.md
                   -DEXAMPLE=${CMAKE_CURRENT_SOURCE_DIR}/one_call_example.cpp
                   -P ${PROJECT_SOURCE_DIR}/cmake/check_readme_example.cmake)
  set_tests_properties(readme_example_in_sync PROPERTIES LABELS example)
endif()

# Step by step with Curve_network_extractor: prints each stage and checks the invariants
# between them; `--figures DIR` also draws the manual's pipeline figures (doc/).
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
