# SPDX-License-Identifier: GPL-3.0-or-later
# Helpers of the cmake -P test scripts: flowrep_script_arguments() for all of them, and row(),
# json_equal(), write() and flowrep_rows_finish() for the scripts that run flowrep row by row
# (flowrep_bad_input_test.cmake, flowrep_face_budget_test.cmake, flowrep_cli_test.cmake).
# include() this, then call flowrep_script_arguments(). A script that uses row() ends with
# flowrep_rows_finish().
cmake_minimum_required(VERSION 3.19)  # string(JSON)

# flowrep_script_arguments(<variable>...): fails unless every -D<variable>=... is given (one
# of them WORK_DIR), then empties WORK_DIR.
function(flowrep_script_arguments)
  set(usage "pass")
  set(missing FALSE)
  foreach(variable ${ARGN})
    string(APPEND usage " -D${variable}=...")
    if(NOT ${variable})
      set(missing TRUE)
    endif()
  endforeach()
  if(missing)
    message(FATAL_ERROR "${usage}")
  endif()
  file(REMOVE_RECURSE "${WORK_DIR}")
  file(MAKE_DIRECTORY "${WORK_DIR}")
endfunction()

set(failures "")
set(rows 0)

# row(<name> <exit code> <stream: OUT|ERR> <expected substring> <flowrep args>...):
# runs flowrep in WORK_DIR with output to out_<name>/ and checks exit code and message.
# A failed row is recorded and the next one still runs; the script fails at the end.
function(row name expected stream substring)
  math(EXPR n "${rows} + 1")
  set(rows ${n} PARENT_SCOPE)
  execute_process(COMMAND "${FLOWREP}" ${ARGN} -o "out_${name}" WORKING_DIRECTORY "${WORK_DIR}"
                  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err TIMEOUT 60)
  set(text "${err}")
  if(stream STREQUAL "OUT")
    set(text "${out}")
  endif()
  string(FIND "${text}" "${substring}" pos)
  if(NOT rc STREQUAL "${expected}" OR pos EQUAL -1)
    string(REPLACE ";" " " args "${ARGN}")
    set(failures "${failures}\n[${name}] flowrep ${args}: exit ${rc} (expected ${expected}), std${stream} should contain '${substring}'\nstdout:\n${out}\nstderr:\n${err}" PARENT_SCOPE)
    return()
  endif()
  # A rejected input writes nothing; an accepted one writes network.json.
  if(expected STREQUAL "0" AND NOT EXISTS "${WORK_DIR}/out_${name}/network.json")
    set(failures "${failures}\n[${name}] exit 0 but out_${name}/network.json missing" PARENT_SCOPE)
  elseif(NOT expected STREQUAL "0" AND EXISTS "${WORK_DIR}/out_${name}/network.json")
    set(failures "${failures}\n[${name}] exit ${rc} but out_${name}/network.json was written" PARENT_SCOPE)
  endif()
  set(OUT_${name} "${out}" PARENT_SCOPE)
  set(ERR_${name} "${err}" PARENT_SCOPE)
endfunction()

# json_equal(<name> <expected> <json path>...): a value of out_<name>/network.json.
function(json_equal name expected)
  set(file "${WORK_DIR}/out_${name}/network.json")
  if(NOT EXISTS "${file}")
    return()  # already reported by row()
  endif()
  file(READ "${file}" json)
  string(JSON value ERROR_VARIABLE error GET "${json}" ${ARGN})
  if(error OR NOT value STREQUAL "${expected}")
    set(failures "${failures}\n[${name}] network.json ${ARGN} = '${value}' (${error}), expected '${expected}'"
        PARENT_SCOPE)
  endif()
endfunction()

macro(write name content)
  file(WRITE "${WORK_DIR}/${name}" "${content}")
endmacro()

# flowrep_rows_finish(<what>): fails with every recorded failure, or reports the row count.
macro(flowrep_rows_finish what)
  if(failures)
    message(FATAL_ERROR "${what}: failures${failures}")
  endif()
  message(STATUS "${what}: all ${rows} rows passed")
endmacro()
