# SPDX-License-Identifier: GPL-3.0-or-later
# The Doxygen reference (-DFLOWREP_BUILD_DOC=ON): target `doc`, part of `all`,
# writes <build>/doc/html/index.html after drawing the manual's figures (below).
# With tests on, the ctest doc_warnings re-runs Doxygen and fails on any warning
# (undocumented public entity, bad \ref, missing image, ...).
find_package(Doxygen REQUIRED)

set(FLOWREP_DOC_WARN_AS_ERROR "NO" CACHE STRING
    "Doxygen WARN_AS_ERROR for the doc target: NO, YES or FAIL_ON_WARNINGS")
set_property(CACHE FLOWREP_DOC_WARN_AS_ERROR PROPERTY STRINGS NO YES FAIL_ON_WARNINGS)

set(FLOWREP_DOC_OUTPUT_DIR ${CMAKE_CURRENT_BINARY_DIR})
# The manual's pipeline figures are drawn by the package itself, at doc build
# time: step_by_step_example --figures on the generated vase (data/vase.obj,
# written by make_shapes), one SVG per stage; Doxygen's IMAGE_PATH points here.
set(FLOWREP_DOC_FIGURES_DIR ${CMAKE_CURRENT_BINARY_DIR}/figures)
set(FLOWREP_DOC_GALLERY ${FLOWREP_DOC_FIGURES_DIR}/corpus_gallery.md) # the manual's corpus gallery (below)
configure_file(Doxyfile.in ${CMAKE_CURRENT_BINARY_DIR}/Doxyfile @ONLY)

if(NOT TARGET step_by_step_example)
  message(FATAL_ERROR "FLOWREP_BUILD_DOC needs FLOWREP_BUILD_EXAMPLES=ON: the manual's figures are drawn by "
                      "examples/step_by_step_example")
endif()
set(flowrep_doc_figures)
foreach(fig stage1_trims stage2_flowlines stage3_dense stage4_simplified stage5_final stage6_regions)
  list(APPEND flowrep_doc_figures ${FLOWREP_DOC_FIGURES_DIR}/${fig}.svg)
endforeach()
add_custom_command(
  OUTPUT ${flowrep_doc_figures}
  COMMAND ${CMAKE_COMMAND} -E make_directory ${FLOWREP_DOC_FIGURES_DIR}
  COMMAND step_by_step_example ${PROJECT_SOURCE_DIR}/data/vase.obj --figures ${FLOWREP_DOC_FIGURES_DIR}
  DEPENDS step_by_step_example ${PROJECT_SOURCE_DIR}/data/vase.obj
  COMMENT "Manual figures: step_by_step_example --figures ${FLOWREP_DOC_FIGURES_DIR}"
  VERBATIM)

# The manual's "Real meshes" gallery: one picture per corpus mesh with its measured counts,
# drawn by the flowrep program at doc build time (test/corpus/check_corpus.py --gallery;
# about half a minute), so that the pictures are always those of this code.
find_package(Python3 COMPONENTS Interpreter REQUIRED)
if(NOT TARGET flowrep)
  message(FATAL_ERROR "FLOWREP_BUILD_DOC needs FLOWREP_BUILD_TOOLS=ON: the manual's corpus gallery is drawn by "
                      "tools/flowrep")
endif()
file(GLOB flowrep_corpus_meshes CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/data/real/*.obj)
add_custom_command(
  OUTPUT ${FLOWREP_DOC_GALLERY}
  COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/test/corpus/check_corpus.py --flowrep $<TARGET_FILE:flowrep>
          --expectations none --work ${CMAKE_CURRENT_BINARY_DIR}/corpus_runs --markdown ${CMAKE_CURRENT_BINARY_DIR}/corpus_runs.md
          --gallery ${FLOWREP_DOC_FIGURES_DIR}
  DEPENDS flowrep ${PROJECT_SOURCE_DIR}/test/corpus/check_corpus.py ${flowrep_corpus_meshes}
  COMMENT "Manual corpus gallery: check_corpus.py --gallery ${FLOWREP_DOC_FIGURES_DIR}"
  VERBATIM)
list(APPEND flowrep_doc_figures ${FLOWREP_DOC_GALLERY})
add_custom_target(doc_figures DEPENDS ${flowrep_doc_figures})

file(GLOB_RECURSE flowrep_doc_inputs CONFIGURE_DEPENDS
     ${PROJECT_SOURCE_DIR}/FlowRep/include/*.h ${CMAKE_CURRENT_SOURCE_DIR}/*.md
     ${CMAKE_CURRENT_SOURCE_DIR}/PackageDescription.txt ${PROJECT_SOURCE_DIR}/examples/*.cpp)
add_custom_command(
  OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/html/index.html
  COMMAND Doxygen::doxygen ${CMAKE_CURRENT_BINARY_DIR}/Doxyfile
  DEPENDS ${CMAKE_CURRENT_BINARY_DIR}/Doxyfile ${flowrep_doc_inputs} ${flowrep_doc_figures}
  WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}
  COMMENT "Doxygen: ${CMAKE_CURRENT_BINARY_DIR}/html/index.html"
  VERBATIM)
add_custom_target(doc ALL DEPENDS ${CMAKE_CURRENT_BINARY_DIR}/html/index.html)

if(FLOWREP_BUILD_TESTS)
  # Same configuration, its own output directory (no race with `doc`), strict warnings.
  file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/Doxyfile.check
       "@INCLUDE = ${CMAKE_CURRENT_BINARY_DIR}/Doxyfile\n"
       "OUTPUT_DIRECTORY = ${CMAKE_CURRENT_BINARY_DIR}/check\n"
       "WARN_AS_ERROR = FAIL_ON_WARNINGS\n")
  add_test(NAME doc_warnings COMMAND ${DOXYGEN_EXECUTABLE} ${CMAKE_CURRENT_BINARY_DIR}/Doxyfile.check
           WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
  set_tests_properties(doc_warnings PROPERTIES LABELS doc TIMEOUT 120)
endif()
