# SPDX-License-Identifier: GPL-3.0-or-later
# Optimization level of the test executables and of the example programs other
# than `flowrep` in Release builds. Every one of them instantiates CGAL-heavy
# templates, most the whole pipeline; with GCC 12, -O2 compiles such a
# translation unit 15-26 % faster than CMake's Release -O3
# (one_call_example.cpp: 175 s -> 129 s) and runs it within a few percent
# (doc/design_decisions.md, "Package layout and build"). `flowrep` itself and the benchmarks
# keep the build type's flags. Set FLOWREP_QUICK_OPTIMIZATION to an empty string
# to build everything with them.
set(FLOWREP_QUICK_OPTIMIZATION "-O2" CACHE STRING
    "Optimization flag of the tests, tools and examples (not flowrep) in Release builds; empty: -O3 as the rest")

# flowrep_use_quick_optimization(<target>)
function(flowrep_use_quick_optimization target)
  if(FLOWREP_QUICK_OPTIMIZATION AND CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
    # after CMAKE_CXX_FLAGS_RELEASE on the command line: the last -O wins
    target_compile_options(${target} PRIVATE $<$<CONFIG:Release>:${FLOWREP_QUICK_OPTIMIZATION}>)
  endif()
endfunction()
