# SPDX-License-Identifier: GPL-3.0-or-later
# flowrep_add_example(<name> <sources>...): an example program linked to FlowRep.
function(flowrep_add_example name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE FlowRep::FlowRep)
  flowrep_set_warnings(${name})
endfunction()
flowrep_add_example(make_shapes make_shapes.cpp)
