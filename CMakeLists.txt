# SPDX-License-Identifier: GPL-3.0-or-later
cmake_minimum_required(VERSION 3.16)
project(FlowRep VERSION 0.1.0 LANGUAGES CXX
        DESCRIPTION "Descriptive curve networks from curvature-aligned quad meshes (Gori et al. 2017)")

# A Debug build runs jet fitting ~20x slower: default to Release
# (doc/design_decisions.md, "Package layout and build").
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(FLOWREP_BUILD_TOOLS      "Build the flowrep tool and the programs of tools/" ON)
option(FLOWREP_BUILD_EXAMPLES   "Build the example programs of examples/"          ON)
option(FLOWREP_BUILD_TESTS      "Build the GoogleTest suite"                      ON)
option(FLOWREP_BUILD_DOC        "Build the Doxygen HTML reference"                OFF)
option(FLOWREP_BUILD_BENCHMARKS "Build the Google Benchmark programs"             OFF)
option(FLOWREP_BUILD_FUZZERS    "Build the libFuzzer targets (Clang only; cmake/fuzz.sh)" OFF)
set(FLOWREP_SANITIZE "" CACHE STRING "Sanitizers to enable, e.g. address,undefined")

find_program(CCACHE_PROGRAM ccache)
if(CCACHE_PROGRAM AND NOT CMAKE_CXX_COMPILER_LAUNCHER)
  set(CMAKE_CXX_COMPILER_LAUNCHER "${CCACHE_PROGRAM}")
endif()

list(APPEND CMAKE_MODULE_PATH "${CMAKE_CURRENT_SOURCE_DIR}/cmake")
include(FlowRepDependencies)   # CGAL, Eigen3 (+ CGAL_Eigen3_support), Boost.Graph, nlohmann_json, Threads
include(GNUInstallDirs)
include(FlowRepWarnings)       # flowrep_set_warnings(target)
include(FlowRepOptimization)   # flowrep_use_quick_optimization(target): -O2 for tests and examples

# ---------------------------------------------------------------- the package
add_library(FlowRep INTERFACE)
add_library(FlowRep::FlowRep ALIAS FlowRep)
include(FlowRepViewerAssets)   # <CGAL/FlowRep/IO/internal/viewer_assets.h>, generated
target_include_directories(FlowRep INTERFACE
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/FlowRep/include>
  $<BUILD_INTERFACE:${FLOWREP_GENERATED_INCLUDE_DIR}>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(FlowRep INTERFACE CGAL::CGAL CGAL::Eigen3_support Boost::graph
                      nlohmann_json::nlohmann_json Threads::Threads)
target_compile_features(FlowRep INTERFACE cxx_std_17)
set_target_properties(FlowRep PROPERTIES EXPORT_NAME FlowRep)

# Sanitizers (doc/reliability.md): e.g. -DFLOWREP_SANITIZE=address,undefined.
# Build-tree only: the flags reach our tests, tools and examples, never the installed package.
if(FLOWREP_SANITIZE)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
    message(FATAL_ERROR "FLOWREP_SANITIZE needs GCC or Clang (have ${CMAKE_CXX_COMPILER_ID})")
  endif()
  string(REPLACE ";" "," _flowrep_sanitizers "${FLOWREP_SANITIZE}")
  set(_flowrep_sanitize_flags -fsanitize=${_flowrep_sanitizers} -fno-omit-frame-pointer)
  if(_flowrep_sanitizers MATCHES "undefined")
    list(APPEND _flowrep_sanitize_flags -fno-sanitize-recover=undefined)  # UB fails the test
  endif()
  target_compile_options(FlowRep INTERFACE "$<BUILD_INTERFACE:${_flowrep_sanitize_flags}>")
  # Bounds-checked std::vector::operator[] etc.: cheap, and catches what ASan's
  # redzones miss inside a vector's capacity.
  target_compile_definitions(FlowRep INTERFACE $<BUILD_INTERFACE:_GLIBCXX_ASSERTIONS>)
  target_link_options(FlowRep INTERFACE $<BUILD_INTERFACE:-fsanitize=${_flowrep_sanitizers}>)
  message(STATUS "FlowRep: sanitizers ${_flowrep_sanitizers}")
endif()

include(FlowRepInstall)

# ---------------------------------------------------------------- consumers
if(FLOWREP_BUILD_TESTS)
  enable_testing()   # before tools/ and examples/: they register smoke tests of their own
endif()
# FlowRep::shapes, the test shapes of the tests, benchmarks and tools (not installed).
if(FLOWREP_BUILD_TESTS OR FLOWREP_BUILD_TOOLS OR FLOWREP_BUILD_BENCHMARKS)
  add_subdirectory(shapes)
endif()
if(FLOWREP_BUILD_TOOLS)
  add_subdirectory(tools)
endif()
if(FLOWREP_BUILD_EXAMPLES)
  add_subdirectory(examples)
endif()
if(FLOWREP_BUILD_TESTS)
  add_subdirectory(test)
endif()
if(FLOWREP_BUILD_FUZZERS)
  add_subdirectory(test/fuzz)   # doc/reliability.md, "Fuzzing"
endif()
if(FLOWREP_BUILD_DOC)
  add_subdirectory(doc)
endif()
