# SPDX-License-Identifier: GPL-3.0-or-later
# The dependencies of FlowRep::FlowRep, in one place for two callers:
#  - the top-level CMakeLists.txt (building FlowRep itself): every dependency is
#    REQUIRED, so a missing one stops the configure with CMake's own message;
#  - the installed FlowRepConfig.cmake (a consumer's find_package(FlowRep)):
#    find_dependency() forwards the consumer's QUIET / REQUIRED and, when a
#    dependency is missing, sets FlowRep_FOUND to FALSE with a message and returns.
# (find_dependency() alone is wrong for the first caller: outside a package config
# it is neither REQUIRED nor loud, and the build later fails on a missing target.)
if(DEFINED CMAKE_FIND_PACKAGE_NAME)   # set by find_package() while it reads a config file
  include(CMakeFindDependencyMacro)
  macro(_flowrep_find_dependency)
    find_dependency(${ARGN})
  endmacro()
else()
  macro(_flowrep_find_dependency)
    find_package(${ARGN} REQUIRED)
  endmacro()
endif()

_flowrep_find_dependency(CGAL)
_flowrep_find_dependency(Eigen3 3.3 NO_MODULE)
# Must come after Eigen3, or CGAL::Eigen3_support silently does not exist
# (doc/design_decisions.md, "Package layout and build"). CGAL's config put its module
# directory on CMAKE_MODULE_PATH.
include(CGAL_Eigen3_support)
if(NOT TARGET CGAL::Eigen3_support)
  if(DEFINED CMAKE_FIND_PACKAGE_NAME)
    set(${CMAKE_FIND_PACKAGE_NAME}_NOT_FOUND_MESSAGE
        "FlowRep: CGAL::Eigen3_support is missing (is libeigen3-dev installed?)")
    set(${CMAKE_FIND_PACKAGE_NAME}_FOUND FALSE)
    return()
  endif()
  message(FATAL_ERROR "FlowRep: CGAL::Eigen3_support is missing (is libeigen3-dev installed?)")
endif()
_flowrep_find_dependency(Boost 1.66 COMPONENTS graph)
# The JSON writer and reader of network.json (IO/write_network.h, IO/network_summary_json.h).
_flowrep_find_dependency(nlohmann_json 3)
set(THREADS_PREFER_PTHREAD_FLAG ON)
_flowrep_find_dependency(Threads)
