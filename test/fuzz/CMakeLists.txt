# SPDX-License-Identifier: GPL-3.0-or-later
# libFuzzer targets for the mesh readers (doc/reliability.md, "Fuzzing"), built only with
# -DFLOWREP_BUILD_FUZZERS=ON and Clang; cmake/fuzz.sh builds and runs them.
# One object library holds the CGAL-heavy code (one ~1 min compile); each fuzzer adds a
# one-line translation unit naming its file extension.
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "FLOWREP_BUILD_FUZZERS needs Clang (libFuzzer); configure with "
                      "-DCMAKE_CXX_COMPILER=clang++ (have ${CMAKE_CXX_COMPILER_ID}), or use cmake/fuzz.sh")
endif()

# -fsanitize=fuzzer: libFuzzer's main and coverage instrumentation. Without FLOWREP_SANITIZE
# the fuzzers still get ASan + UBSan (a fuzzer without them misses most memory errors).
set(_fuzz_flags -fsanitize=fuzzer)
if(NOT FLOWREP_SANITIZE)
  list(APPEND _fuzz_flags -fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer)
endif()

add_library(flowrep_fuzz_read_mesh OBJECT fuzz_read_mesh.cpp)
target_link_libraries(flowrep_fuzz_read_mesh PUBLIC FlowRep::FlowRep)
target_compile_options(flowrep_fuzz_read_mesh PUBLIC ${_fuzz_flags})
target_link_options(flowrep_fuzz_read_mesh PUBLIC ${_fuzz_flags})
flowrep_set_warnings(flowrep_fuzz_read_mesh)

add_custom_target(flowrep_fuzzers)
foreach(format obj off ply)
  add_executable(fuzz_read_${format} fuzz_format.cpp)
  target_compile_definitions(fuzz_read_${format} PRIVATE FLOWREP_FUZZ_FORMAT="${format}")
  target_link_libraries(fuzz_read_${format} PRIVATE flowrep_fuzz_read_mesh)
  add_dependencies(flowrep_fuzzers fuzz_read_${format})
endforeach()
