# SPDX-License-Identifier: GPL-3.0-or-later
# Google Benchmark programs (-DFLOWREP_BUILD_BENCHMARKS=ON). Numbers go to doc/benchmarks.md.
find_package(benchmark REQUIRED)
function(flowrep_add_benchmark name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE FlowRep::FlowRep benchmark::benchmark)
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/test)
  target_compile_definitions(${name} PRIVATE FLOWREP_DATA_DIR="${PROJECT_SOURCE_DIR}/data")
  flowrep_set_warnings(${name})
endfunction()
flowrep_add_benchmark(bench_correlation_clustering bench_correlation_clustering.cpp)
flowrep_add_benchmark(bench_descriptiveness bench_descriptiveness.cpp)
flowrep_add_benchmark(bench_regularize bench_regularize.cpp)
