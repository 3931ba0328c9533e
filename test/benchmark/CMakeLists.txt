# SPDX-License-Identifier: GPL-3.0-or-later
# Google Benchmark programs (-DFLOWREP_BUILD_BENCHMARKS=ON). Numbers go to doc/benchmarks.md.
find_package(benchmark REQUIRED)
function(flowrep_add_benchmark name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE FlowRep::FlowRep FlowRep::shapes benchmark::benchmark)
  target_compile_definitions(${name} PRIVATE FLOWREP_DATA_DIR="${PROJECT_SOURCE_DIR}/data")
  flowrep_set_warnings(${name})
endfunction()
flowrep_add_benchmark(bench_correlation_clustering bench_correlation_clustering.cpp)
flowrep_add_benchmark(bench_descriptiveness bench_descriptiveness.cpp)
flowrep_add_benchmark(bench_trim_curves bench_trim_curves.cpp)
flowrep_add_benchmark(bench_extract_flowlines bench_extract_flowlines.cpp)
flowrep_add_benchmark(bench_compute_curve_network bench_compute_curve_network.cpp)
flowrep_add_benchmark(bench_regularize bench_regularize.cpp)

# The pipeline suite and robustness table (doc/benchmarks.md, "Pipeline suite"):
# run_pipeline_suite.py runs flowrep once per mesh, each run in its own process, and
# rewrites the generated blocks of doc/benchmarks.md. ~15 min (benchmark_suite),
# ~3 min (benchmark_suite_quick: 8K and 32K faces only).
find_package(Python3 COMPONENTS Interpreter)
if(Python3_Interpreter_FOUND AND TARGET flowrep AND TARGET make_shapes)
  set(_flowrep_suite ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/run_pipeline_suite.py
      --flowrep $<TARGET_FILE:flowrep> --make-shapes $<TARGET_FILE:make_shapes>)
  add_custom_target(benchmark_suite COMMAND ${_flowrep_suite}
    DEPENDS flowrep make_shapes WORKING_DIRECTORY ${PROJECT_SOURCE_DIR} USES_TERMINAL
    COMMENT "Pipeline suite: rewriting the generated tables of doc/benchmarks.md")
  add_custom_target(benchmark_suite_quick COMMAND ${_flowrep_suite} --quick
    DEPENDS flowrep make_shapes WORKING_DIRECTORY ${PROJECT_SOURCE_DIR} USES_TERMINAL
    COMMENT "Pipeline suite (8K and 32K faces): rewriting the generated tables of doc/benchmarks.md")
endif()
