# SPDX-License-Identifier: GPL-3.0-or-later
# The dependencies of FlowRep::FlowRep. Also included by the installed
# FlowRepConfig.cmake (with find_dependency semantics there).
include(CMakeFindDependencyMacro)
find_dependency(CGAL)
find_dependency(Eigen3 3.3 NO_MODULE)
# Must come after Eigen3, or CGAL::Eigen3_support silently does not exist (DESIGN §8).
include(CGAL_Eigen3_support)
if(NOT TARGET CGAL::Eigen3_support)
  message(FATAL_ERROR "FlowRep: CGAL::Eigen3_support is missing (is libeigen3-dev installed?)")
endif()
find_dependency(Boost 1.66 COMPONENTS graph)
set(THREADS_PREFER_PTHREAD_FLAG ON)
find_dependency(Threads)
