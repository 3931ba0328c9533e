# SPDX-License-Identifier: GPL-3.0-or-later
# The 1M-face row of the bad-input matrix (doc/reliability.md, "The face budget"): a
# 1000 x 1000 quad grid (1M faces, 1M vertices, 36 MB of OBJ), generated here so that nothing
# big is committed, must be refused by flowrep's default --max-faces (500000) with exit 1 and
# the out-of-budget message, right after parsing: within MAX_SECONDS of CPU time and an
# address space of MAX_MEMORY_MB (prlimit --cpu --as, when prlimit is there), i.e. before the
# mesh is built and the pipeline starts. Its own ctest (label `budget`, not `sanitize`):
# under ASan the parse alone takes much longer and the address-space limit does not apply.
# Usage: cmake -DFLOWREP=<path to flowrep> -DWORK_DIR=<scratch dir>
#              [-DMAX_SECONDS=20] [-DMAX_MEMORY_MB=1024] -P flowrep_face_budget_test.cmake
cmake_minimum_required(VERSION 3.19)
include("${CMAKE_CURRENT_LIST_DIR}/flowrep_rows.cmake")  # row()
flowrep_script_arguments(FLOWREP WORK_DIR)
if(NOT MAX_SECONDS)
  set(MAX_SECONDS 20)
endif()
if(NOT MAX_MEMORY_MB)
  set(MAX_MEMORY_MB 1024)
endif()

# write_grid(<file> <n>): an n x n grid of unit quads in the plane z = 0, written row by row
# with relative (negative) OBJ indices, so that every row of faces is the same text (n = 1000
# takes about 1 s). Vertex (i, k) is "v i k 0"; the quad of cell (i-1..i, k-1..k) lists,
# counted back from the last vertex written: (i-1, k-1), (i, k-1), (i, k), (i-1, k).
function(write_grid file n)
  math(EXPR nv "${n} + 1")
  set(vertex_row "")
  foreach(i RANGE 0 ${n})
    string(APPEND vertex_row "v ${i} @ 0\n")
  endforeach()
  set(face_row "")
  foreach(i RANGE 1 ${n})
    math(EXPR a "2 * ${nv} - ${i} + 1")
    math(EXPR b "2 * ${nv} - ${i}")
    math(EXPR c "${nv} - ${i}")
    math(EXPR d "${nv} - ${i} + 1")
    string(APPEND face_row "f -${a} -${b} -${c} -${d}\n")
  endforeach()
  string(REPLACE "@" "0" r "${vertex_row}")
  file(WRITE "${WORK_DIR}/${file}" "${r}")
  foreach(k RANGE 1 ${n})
    string(REPLACE "@" "${k}" r "${vertex_row}")
    file(APPEND "${WORK_DIR}/${file}" "${r}${face_row}")
  endforeach()
endfunction()

# The generator on a 3 x 3 grid: a valid open quad grid, accepted within its budget and refused
# above it, so the 1M-face refusal below is the budget's, not a defect of the generated file.
write_grid(grid_9.obj 3)
row(grid_9_within_budget 0 OUT "faces              9" grid_9.obj --max-faces 9)
json_equal(grid_9_within_budget 16 input vertices)
json_equal(grid_9_within_budget 1 input boundary_loops)
json_equal(grid_9_within_budget OFF input repaired)
row(grid_9_over_budget 1 ERR "out of budget: the mesh has 9 faces, more than --max-faces 8" grid_9.obj --max-faces 8)

write_grid(grid_1M.obj 1000)
# The row itself, under limits of CPU time and address space when prlimit is there (a CPU
# limit, not a wall-clock one, so that a loaded machine does not fail the row); otherwise the
# wall-clock time is checked.
find_program(PRLIMIT prlimit)
set(command_args grid_1M.obj)
if(PRLIMIT)
  math(EXPR bytes "${MAX_MEMORY_MB} * 1024 * 1024")
  set(command_args "--as=${bytes}" "--cpu=${MAX_SECONDS}" "${FLOWREP}" grid_1M.obj)
  set(FLOWREP "${PRLIMIT}")  # row() runs ${FLOWREP} <args>
else()
  message(STATUS "face budget: no prlimit: the memory bound is not checked, the time bound is wall-clock")
endif()
string(TIMESTAMP t0 "%s")
row(one_million_faces 1 ERR
    "out of budget: the mesh has 1000000 faces, more than --max-faces 500000; raise --max-faces to process it anyway"
    ${command_args})
string(TIMESTAMP t1 "%s")
math(EXPR seconds "${t1} - ${t0}")
message(STATUS "face budget: the 1M-face mesh was refused in ${seconds} s wall "
               "(limits: ${MAX_SECONDS} s CPU, ${MAX_MEMORY_MB} MB address space)")
if(NOT PRLIMIT AND seconds GREATER MAX_SECONDS)
  set(failures "${failures}\n[one_million_faces] took ${seconds} s to refuse (limit ${MAX_SECONDS} s)")
endif()
file(REMOVE "${WORK_DIR}/grid_1M.obj")

flowrep_rows_finish("face budget")
