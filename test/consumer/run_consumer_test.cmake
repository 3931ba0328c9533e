# SPDX-License-Identifier: GPL-3.0-or-later
# Proof that find_package(FlowRep) works from a separate project.
# Two ctest steps share one fixture (see test/CMakeLists.txt):
#   cmake -DSTEP=install  -DBUILD_DIR=<FlowRep build> -DPREFIX=<dir> -P run_consumer_test.cmake
#   cmake -DSTEP=consumer -DPREFIX=<dir> -DSOURCE_DIR=<test/consumer> -DWORK_DIR=<dir>
#         -DGENERATOR=<gen> -DCXX_COMPILER=<c++> [-DLAUNCHER=<ccache>] -DVERSION=<x.y.z>
#         -P run_consumer_test.cmake
cmake_minimum_required(VERSION 3.16)

function(run)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE out)
  if(NOT rc EQUAL 0)
    string(REPLACE ";" " " cmd "${ARGN}")
    message(FATAL_ERROR "failed (${rc}): ${cmd}\n${out}")
  endif()
  set(run_output "${out}" PARENT_SCOPE)
endfunction()

if(STEP STREQUAL "install")
  # Only the package component: no program of the build tree needs to be built.
  file(REMOVE_RECURSE "${PREFIX}")
  run(${CMAKE_COMMAND} --install "${BUILD_DIR}" --prefix "${PREFIX}" --component FlowRep_Development)
  foreach(f include/CGAL/FlowRep.h include/CGAL/FlowRep/Mesh_context.h)
    if(NOT EXISTS "${PREFIX}/${f}")
      message(FATAL_ERROR "not installed: ${PREFIX}/${f}")
    endif()
  endforeach()
  # The test shapes (FlowRep::shapes) are test support, not part of the package.
  file(GLOB_RECURSE shapes "${PREFIX}/*generate_shapes.h" "${PREFIX}/*shape_profile.h")
  if(shapes)
    message(FATAL_ERROR "test support installed: ${shapes}")
  endif()
  file(GLOB_RECURSE config "${PREFIX}/*/FlowRepConfig.cmake")
  if(NOT config)
    message(FATAL_ERROR "no FlowRepConfig.cmake under ${PREFIX}")
  endif()
  message(STATUS "installed FlowRep into ${PREFIX} (${config})")

elseif(STEP STREQUAL "consumer")
  file(REMOVE_RECURSE "${WORK_DIR}")   # a fresh configure proves find_package from scratch
  set(args -S "${SOURCE_DIR}" -B "${WORK_DIR}" -G "${GENERATOR}"
           -DCMAKE_BUILD_TYPE=Release -DCMAKE_CXX_COMPILER=${CXX_COMPILER}
           -DCMAKE_PREFIX_PATH=${PREFIX} -DFLOWREP_EXPECTED_VERSION=${VERSION}
           -DCMAKE_FIND_USE_PACKAGE_REGISTRY=OFF)
  if(LAUNCHER)
    list(APPEND args -DCMAKE_CXX_COMPILER_LAUNCHER=${LAUNCHER})
  endif()
  run(${CMAKE_COMMAND} ${args})
  # The package must come from the fresh install, not from the source or build tree.
  file(STRINGS "${WORK_DIR}/CMakeCache.txt" dir REGEX "^FlowRep_DIR:")
  string(REGEX REPLACE "^FlowRep_DIR:[A-Z]+=" "" dir "${dir}")
  get_filename_component(dir "${dir}" REALPATH)
  get_filename_component(prefix "${PREFIX}" REALPATH)
  string(FIND "${dir}" "${prefix}/" at)
  if(NOT at EQUAL 0)
    message(FATAL_ERROR "FlowRep_DIR is ${dir}, not under the install prefix ${prefix}")
  endif()
  run(${CMAKE_COMMAND} --build "${WORK_DIR}" --config Release)
  find_program(exe flowrep_consumer PATHS "${WORK_DIR}" "${WORK_DIR}/Release" NO_DEFAULT_PATH)
  if(NOT exe)
    message(FATAL_ERROR "flowrep_consumer was not built in ${WORK_DIR}")
  endif()
  run("${exe}")
  message("${run_output}")
  if(NOT run_output MATCHES "FlowRep ${VERSION}\n.*mean edge length: 1\nnetwork.json schema_version: 1\n")
    message(FATAL_ERROR "unexpected output of ${exe}")
  endif()

else()
  message(FATAL_ERROR "STEP must be install or consumer, not '${STEP}'")
endif()
