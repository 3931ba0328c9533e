# SPDX-License-Identifier: GPL-3.0-or-later
# Each CGAL-heavy translation unit costs ~50 s and 2.5 GB to compile
# (doc/design_decisions.md, "Package layout and build"): keep the number of test
# executables small and group related tests.
find_package(GTest REQUIRED)
include(GoogleTest)

# Tests that also run in the sanitizer tree (doc/reliability.md): the SANITIZE
# keyword labels them `sanitize` and adds them to the target flowrep_sanitize_tests,
# which is all that cmake/setup.sh builds there. Mark an executable SANITIZE when it
# runs in a few seconds on small meshes (ASan+UBSan cost 2-3x). A test that runs a
# program (e.g. flowrep) under sanitizers needs LABELS sanitize and
#   add_dependencies(flowrep_sanitize_tests <program>)
add_custom_target(flowrep_sanitize_tests)

# flowrep_add_test(<name> <sources>... [SANITIZE]): a GoogleTest executable registered with ctest.
function(flowrep_add_test name)
  cmake_parse_arguments(PARSE_ARGV 1 arg "SANITIZE" "" "")
  add_executable(${name} ${arg_UNPARSED_ARGUMENTS})
  target_link_libraries(${name} PRIVATE FlowRep::FlowRep FlowRep::shapes GTest::gtest GTest::gtest_main)
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_compile_definitions(${name} PRIVATE
    FLOWREP_DATA_DIR="${PROJECT_SOURCE_DIR}/data"
    FLOWREP_TEST_DIR="${CMAKE_CURRENT_SOURCE_DIR}"
    FLOWREP_BINARY_DIR="${PROJECT_BINARY_DIR}")
  flowrep_set_warnings(${name})
  flowrep_use_quick_optimization(${name}) # -O2 in Release (cmake/FlowRepOptimization.cmake)
  if(FLOWREP_SANITIZE)   # default ASAN_OPTIONS / UBSAN_OPTIONS, compiled in
    target_sources(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/sanitizer_options.cpp)
  endif()
  set(properties)
  if(arg_SANITIZE)
    set(properties PROPERTIES LABELS sanitize)   # one label: a list would not survive discovery
    add_dependencies(flowrep_sanitize_tests ${name})
  endif()
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 120 ${properties})
endfunction()

flowrep_add_test(test_package test_package.cpp SANITIZE)
flowrep_add_test(test_mesh_context test_mesh_context.cpp SANITIZE)
flowrep_add_test(test_correlation_clustering test_correlation_clustering.cpp SANITIZE)
flowrep_add_test(test_trim_curves test_trim_curves.cpp)
flowrep_add_test(test_generate_shapes test_generate_shapes.cpp SANITIZE)
flowrep_add_test(test_extract_flowlines test_extract_flowlines.cpp SANITIZE)
flowrep_add_test(test_curve_network test_curve_network.cpp test_descriptiveness.cpp SANITIZE)
flowrep_add_test(test_io test_io.cpp SANITIZE)
flowrep_add_test(test_network_optimizer test_network_optimizer.cpp)
flowrep_add_test(test_compute_curve_network test_compute_curve_network.cpp)
flowrep_add_test(test_remesh test_remesh.cpp)
find_package(nlohmann_json 3 REQUIRED)
target_link_libraries(test_io PRIVATE GTest::gmock nlohmann_json::nlohmann_json)
target_link_libraries(test_curve_network PRIVATE nlohmann_json::nlohmann_json)
flowrep_add_test(test_outputs test_outputs.cpp SANITIZE)
target_link_libraries(test_outputs PRIVATE nlohmann_json::nlohmann_json)
flowrep_add_test(test_regularize test_regularize.cpp SANITIZE)
flowrep_add_test(test_evaluate_network test_evaluate_network.cpp SANITIZE)

# End-to-end test of the flowrep program: exit codes 0/1/2 and network.json.
if(TARGET flowrep)
  add_test(NAME flowrep_cli
           COMMAND ${CMAKE_COMMAND} -DFLOWREP=$<TARGET_FILE:flowrep>
                   -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/flowrep_cli
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/flowrep_cli_test.cmake)
  set_tests_properties(flowrep_cli PROPERTIES LABELS sanitize TIMEOUT 120)
  add_dependencies(flowrep_sanitize_tests flowrep)
  # The bad-input matrix of doc/reliability.md: one row per bad input, exit code + message.
  add_test(NAME flowrep_bad_input
           COMMAND ${CMAKE_COMMAND} -DFLOWREP=$<TARGET_FILE:flowrep>
                   -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/flowrep_bad_input
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/flowrep_bad_input_test.cmake)
  set_tests_properties(flowrep_bad_input PROPERTIES LABELS sanitize TIMEOUT 300)
  # Its 1M-face row (a generated 36 MB grid, refused by the default --max-faces): not labelled
  # `sanitize`, since the parse is many times slower under ASan.
  add_test(NAME flowrep_face_budget
           COMMAND ${CMAKE_COMMAND} -DFLOWREP=$<TARGET_FILE:flowrep>
                   -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/flowrep_face_budget
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/flowrep_face_budget_test.cmake)
  set_tests_properties(flowrep_face_budget PROPERTIES LABELS budget TIMEOUT 120)
  # Determinism: identical network.json (timings excluded) across runs and --threads.
  add_test(NAME flowrep_determinism
           COMMAND ${CMAKE_COMMAND} -DFLOWREP=$<TARGET_FILE:flowrep> -DDATA_DIR=${PROJECT_SOURCE_DIR}/data
                   -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/flowrep_determinism
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/flowrep_determinism_test.cmake)
  set_tests_properties(flowrep_determinism PROPERTIES LABELS determinism TIMEOUT 600)
  # The remesh step (--remesh): triangles remeshed by default, the other paths, alignment_deg,
  # a failed remesh, determinism of remeshed_mesh.obj. Not `sanitize` (not run under ASan).
  add_test(NAME flowrep_remesh
           COMMAND ${CMAKE_COMMAND} -DFLOWREP=$<TARGET_FILE:flowrep> -DDATA_DIR=${PROJECT_SOURCE_DIR}/data
                   -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/flowrep_remesh
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/flowrep_remesh_test.cmake)
  set_tests_properties(flowrep_remesh PROPERTIES LABELS remesh TIMEOUT 300)
  # The pipeline suite script (test/benchmark/run_pipeline_suite.py) in its smoke-test mode:
  # one ~2K-face shape and one perturbed variant, tables into a scratch file; --strict fails
  # on any failed run or an empty table.
  find_package(Python3 COMPONENTS Interpreter)
  if(Python3_Interpreter_FOUND AND TARGET make_shapes)
    add_test(NAME pipeline_suite_tiny
             COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/benchmark/run_pipeline_suite.py --tiny --strict
                     --flowrep $<TARGET_FILE:flowrep> --make-shapes $<TARGET_FILE:make_shapes>
                     --doc ${CMAKE_CURRENT_BINARY_DIR}/pipeline_suite_tiny.md)
    set_tests_properties(pipeline_suite_tiny PROPERTIES LABELS benchmark TIMEOUT 120)
  endif()
  # flowrep --dmax-levels: bad level lists exit 2; network_dmax<L>.json per level, nested,
  # d_c below each level, importance_deg; network.json the level of --dmax.
  if(Python3_Interpreter_FOUND)
    add_test(NAME flowrep_dmax_levels
             COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/flowrep_dmax_levels_test.py
                     --flowrep $<TARGET_FILE:flowrep> --data ${PROJECT_SOURCE_DIR}/data
                     --work ${CMAKE_CURRENT_BINARY_DIR}/flowrep_dmax_levels)
    set_tests_properties(flowrep_dmax_levels PROPERTIES LABELS cli TIMEOUT 300)
  endif()
  # network.obj and regions.obj (+ regions.mtl) through Blender's own OBJ importers: every
  # curve segment, every region face and colour. Skipped (exit code 77) without `blender`.
  if(Python3_Interpreter_FOUND)
    add_test(NAME blender_import
             COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/blender_import_test.py
                     --flowrep $<TARGET_FILE:flowrep> --mesh ${PROJECT_SOURCE_DIR}/data/vase.obj
                     --work ${CMAKE_CURRENT_BINARY_DIR}/blender_import)
    set_tests_properties(blender_import PROPERTIES LABELS viewer TIMEOUT 300 SKIP_RETURN_CODE 77)
  endif()
  # network.html in headless Chromium (software WebGL) on two bundled meshes: the title names
  # the level of #dmax= and its curve count, the screenshot has shading and curve pixels, no
  # JavaScript error; a damaged copy of the page must fail. Skipped (exit code 77) without
  # `chromium`. viewer_browser_corrupt runs it on damaged pages: it must fail (WILL_FAIL).
  if(Python3_Interpreter_FOUND)
    set(_viewer_browser_args ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/viewer_browser_test.py
                             --flowrep $<TARGET_FILE:flowrep> --data ${PROJECT_SOURCE_DIR}/data)
    add_test(NAME viewer_browser
             COMMAND ${_viewer_browser_args} --work ${CMAKE_CURRENT_BINARY_DIR}/viewer_browser
                     --meshes vase spheroid --screenshot-copy ${CMAKE_CURRENT_BINARY_DIR}/viewer_vase.png)
    set_tests_properties(viewer_browser PROPERTIES LABELS browser TIMEOUT 600 SKIP_RETURN_CODE 77)
    add_test(NAME viewer_browser_corrupt
             COMMAND ${_viewer_browser_args} --work ${CMAKE_CURRENT_BINARY_DIR}/viewer_browser_corrupt
                     --meshes vase --corrupt)
    set_tests_properties(viewer_browser_corrupt PROPERTIES LABELS browser TIMEOUT 300 SKIP_RETURN_CODE 77
                         WILL_FAIL TRUE)
  endif()
  # The before/after script of doc/benchmarks.md (test/benchmark/compare_builds.py): flowrep
  # against itself on a bundled mesh, alternately; fails if a run fails or the networks differ.
  if(Python3_Interpreter_FOUND)
    add_test(NAME compare_builds_smoke
             COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/benchmark/compare_builds.py
                     --mesh ${PROJECT_SOURCE_DIR}/data/real/oloid1024_quad.obj --reps 1
                     a=$<TARGET_FILE:flowrep> b=$<TARGET_FILE:flowrep>)
    set_tests_properties(compare_builds_smoke PROPERTIES LABELS benchmark TIMEOUT 120)
  endif()
endif()

# find_package(FlowRep) from a separate project (test/consumer/): install the package
# component of this build tree into a scratch prefix, then configure, build and run
# the consumer against it. Needs nothing built here, only configured.
set(_consumer_prefix ${CMAKE_CURRENT_BINARY_DIR}/consumer/prefix)
add_test(NAME find_package_install
  COMMAND ${CMAKE_COMMAND} -DSTEP=install -DBUILD_DIR=${PROJECT_BINARY_DIR}
          -DPREFIX=${_consumer_prefix} -P ${CMAKE_CURRENT_SOURCE_DIR}/consumer/run_consumer_test.cmake)
add_test(NAME find_package_consumer
  COMMAND ${CMAKE_COMMAND} -DSTEP=consumer -DPREFIX=${_consumer_prefix}
          -DSOURCE_DIR=${CMAKE_CURRENT_SOURCE_DIR}/consumer
          -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/consumer/build
          -DGENERATOR=${CMAKE_GENERATOR} -DCXX_COMPILER=${CMAKE_CXX_COMPILER}
          -DLAUNCHER=${CMAKE_CXX_COMPILER_LAUNCHER} -DVERSION=${PROJECT_VERSION}
          -P ${CMAKE_CURRENT_SOURCE_DIR}/consumer/run_consumer_test.cmake)
set_tests_properties(find_package_install PROPERTIES
  FIXTURES_SETUP flowrep_installed LABELS find_package TIMEOUT 60)
set_tests_properties(find_package_consumer PROPERTIES
  FIXTURES_REQUIRED flowrep_installed LABELS find_package TIMEOUT 900)   # one CGAL translation unit, compiled while other tests run

if(FLOWREP_BUILD_BENCHMARKS)
  add_subdirectory(benchmark)
endif()

add_subdirectory(corpus)   # the real-mesh corpus of data/real/: corpus_tool and the corpus ctests
