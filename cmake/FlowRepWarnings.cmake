# SPDX-License-Identifier: GPL-3.0-or-later
# flowrep_set_warnings(<target>): the warning flags we build our own programs with.
function(flowrep_set_warnings target)
  if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
    target_compile_options(${target} PRIVATE -Wall -Wextra -Wno-unused-parameter)
  endif()
endfunction()
