# SPDX-License-Identifier: GPL-3.0-or-later
# FlowRep::shapes: the test shapes (shape generator and the tests' small meshes),
# header-only, used by the tests, the benchmarks and the tools. Not installed:
# it is test support, not part of the package.
add_library(flowrep_shapes INTERFACE)
add_library(FlowRep::shapes ALIAS flowrep_shapes)
target_include_directories(flowrep_shapes INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(flowrep_shapes INTERFACE FlowRep::FlowRep)
