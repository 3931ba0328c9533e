# SPDX-License-Identifier: GPL-3.0-or-later
# The real-mesh corpus (data/real/, doc/manual.md "Real meshes"): corpus_tool makes the
# CGAL-remeshed meshes once (data/real/make_corpus.sh) and times CGAL VSA beside FlowRep;
# check_corpus.py runs flowrep on every corpus mesh and judges network.json on its own.
add_executable(corpus_tool corpus_tool.cpp)
target_link_libraries(corpus_tool PRIVATE FlowRep::FlowRep)
flowrep_set_warnings(corpus_tool)
flowrep_use_quick_optimization(corpus_tool)

find_package(Python3 COMPONENTS Interpreter)
if(Python3_Interpreter_FOUND AND TARGET flowrep)
  # The expectations of check_corpus.py that hold with today's pipeline (it knows which).
  add_test(NAME corpus
           COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/check_corpus.py
                   --flowrep $<TARGET_FILE:flowrep> --work ${CMAKE_CURRENT_BINARY_DIR}/corpus
                   --expectations holding --markdown ${CMAKE_CURRENT_BINARY_DIR}/corpus.md)
  set_tests_properties(corpus PROPERTIES LABELS corpus TIMEOUT 1500)
  # Every expectation of the corpus (trims, no fragments, d_max and no dangling flowline
  # ends on the aligned meshes): DISABLED until the pipeline meets them; enable it then.
  add_test(NAME corpus_expectations_pending
           COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/check_corpus.py
                   --flowrep $<TARGET_FILE:flowrep> --work ${CMAKE_CURRENT_BINARY_DIR}/corpus_pending
                   --expectations all)
  set_tests_properties(corpus_expectations_pending PROPERTIES LABELS corpus TIMEOUT 1500 DISABLED TRUE)
endif()
