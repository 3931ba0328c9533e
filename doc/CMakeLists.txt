# SPDX-License-Identifier: GPL-3.0-or-later
# The Doxygen reference (-DFLOWREP_BUILD_DOC=ON): target `doc`, part of `all`,
# writes <build>/doc/html/index.html. With tests on, the ctest doc_warnings
# re-runs Doxygen and fails on any warning (undocumented public entity, bad \ref, ...).
find_package(Doxygen REQUIRED)

set(FLOWREP_DOC_WARN_AS_ERROR "NO" CACHE STRING
    "Doxygen WARN_AS_ERROR for the doc target: NO, YES or FAIL_ON_WARNINGS")
set_property(CACHE FLOWREP_DOC_WARN_AS_ERROR PROPERTY STRINGS NO YES FAIL_ON_WARNINGS)

set(FLOWREP_DOC_OUTPUT_DIR ${CMAKE_CURRENT_BINARY_DIR})
configure_file(Doxyfile.in ${CMAKE_CURRENT_BINARY_DIR}/Doxyfile @ONLY)

file(GLOB_RECURSE flowrep_doc_inputs CONFIGURE_DEPENDS
     ${PROJECT_SOURCE_DIR}/FlowRep/include/*.h ${CMAKE_CURRENT_SOURCE_DIR}/*.md
     ${CMAKE_CURRENT_SOURCE_DIR}/PackageDescription.txt ${PROJECT_SOURCE_DIR}/examples/*.cpp)
add_custom_command(
  OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/html/index.html
  COMMAND Doxygen::doxygen ${CMAKE_CURRENT_BINARY_DIR}/Doxyfile
  DEPENDS ${CMAKE_CURRENT_BINARY_DIR}/Doxyfile ${flowrep_doc_inputs}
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
