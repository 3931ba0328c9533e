# SPDX-License-Identifier: GPL-3.0-or-later
# End-to-end test of the flowrep program (exit codes and network.json).
# Usage: cmake -DFLOWREP=<path to flowrep> -DWORK_DIR=<scratch dir> -P flowrep_cli_test.cmake
cmake_minimum_required(VERSION 3.19)  # string(JSON)
include("${CMAKE_CURRENT_LIST_DIR}/flowrep_rows.cmake")
flowrep_script_arguments(FLOWREP WORK_DIR)

# run(<expected exit code> <name> args...): runs flowrep in WORK_DIR, keeps stdout/stderr in
# OUT_<name> / ERR_<name>.
function(run expected name)
  execute_process(COMMAND "${FLOWREP}" ${ARGN} WORKING_DIRECTORY "${WORK_DIR}"
                  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc STREQUAL "${expected}")
    message(FATAL_ERROR "[${name}] flowrep ${ARGN}: exit code ${rc}, expected ${expected}\nstdout:\n${out}\nstderr:\n${err}")
  endif()
  set(OUT_${name} "${out}" PARENT_SCOPE)
  set(ERR_${name} "${err}" PARENT_SCOPE)
endfunction()

function(expect_contains name text what)
  string(FIND "${text}" "${what}" pos)
  if(pos EQUAL -1)
    message(FATAL_ERROR "[${name}] expected to find '${what}' in:\n${text}")
  endif()
endfunction()

function(expect_json_equal name json expected)
  string(JSON value ERROR_VARIABLE error GET "${json}" ${ARGN})
  if(error OR NOT value STREQUAL "${expected}")
    message(FATAL_ERROR "[${name}] JSON ${ARGN} = '${value}' (${error}), expected '${expected}'")
  endif()
endfunction()

# A 2x1 strip of quads plus a triangle.
file(WRITE "${WORK_DIR}/strip.obj"
  "v 0 0 0\nv 1 0 0\nv 2 0 0\nv 0 1 0\nv 1 1 0\nv 2 1 0\nv 3 0.5 0\n"
  "f 1 2 5 4\nf 2 3 6 5\nf 3 7 6\n")

# 0: explicit output directory
run(0 explicit strip.obj -o explicit_out --dmax 15)
expect_contains(explicit "${OUT_explicit}" "vertices           7")
expect_contains(explicit "${OUT_explicit}" "4-gons 2")
set(json_file "${WORK_DIR}/explicit_out/network.json")
if(NOT EXISTS "${json_file}")
  message(FATAL_ERROR "[explicit] ${json_file} was not written")
endif()
file(READ "${json_file}" json)
string(JSON ignored ERROR_VARIABLE parse_error TYPE "${json}")
if(parse_error)
  message(FATAL_ERROR "[explicit] network.json does not parse: ${parse_error}")
endif()
expect_json_equal(explicit "${json}" 1 schema_version)
expect_json_equal(explicit "${json}" strip.obj input path)
expect_json_equal(explicit "${json}" 7 input vertices)
expect_json_equal(explicit "${json}" 3 input faces)
expect_json_equal(explicit "${json}" 2 input faces_by_degree 4)
expect_json_equal(explicit "${json}" 1 input faces_by_degree 3)
expect_json_equal(explicit "${json}" 1 input boundary_loops)
expect_json_equal(explicit "${json}" 3 input irregular_vertices)
expect_json_equal(explicit "${json}" OFF input repaired)
expect_json_equal(explicit "${json}" 15.0 options dmax_deg)
# the strip's one boundary loop is the only trim curve; nothing to describe beyond it
expect_json_equal(explicit "${json}" 1 summary curves)
expect_json_equal(explicit "${json}" 1 summary trim_curves)
expect_json_equal(explicit "${json}" 0 summary flowlines)
expect_json_equal(explicit "${json}" 0 summary junctions x_crossings)
expect_json_equal(explicit "${json}" trim curves 0 kind)
expect_json_equal(explicit "${json}" ON curves 0 closed)
string(JSON n_curves LENGTH "${json}" curves)
string(JSON n_regions LENGTH "${json}" regions)
string(JSON n_loop LENGTH "${json}" curves 0 vertices)
if(NOT n_curves EQUAL 1 OR NOT n_regions EQUAL 1 OR NOT n_loop EQUAL 7)
  message(FATAL_ERROR "[explicit] expected 1 curve of 7 vertices and 1 region, got ${n_curves}, ${n_loop}, ${n_regions}")
endif()
# the optimizer object (doc/json_schema.md): one entry per phase, no cap reached here
expect_json_equal(explicit "${json}" OFF optimizer hit_cap)
expect_json_equal(explicit "${json}" ON optimizer refinement_complete)
string(JSON n_phases LENGTH "${json}" optimizer phases)
if(NOT n_phases EQUAL 6)
  message(FATAL_ERROR "[explicit] expected 6 optimizer phases, got ${n_phases}")
endif()
expect_json_equal(explicit "${json}" initialization optimizer phases 0 phase)
expect_json_equal(explicit "${json}" final_shortening optimizer phases 5 phase)
foreach(i RANGE 5)
  expect_json_equal(explicit "${json}" OFF optimizer phases ${i} hit_cap)
  string(JSON has_seconds ERROR_VARIABLE no_seconds GET "${json}" optimizer phases ${i} seconds)
  if(NOT no_seconds)
    message(FATAL_ERROR "[explicit] optimizer phase ${i} has timings (network.json must not depend on them)")
  endif()
endforeach()
foreach(f network.obj regions.ply network.svg network.html)
  if(NOT EXISTS "${WORK_DIR}/explicit_out/${f}")
    message(FATAL_ERROR "[explicit] ${f} was not written")
  endif()
endforeach()

# 0: the debug dumps, an extra view, raw geometry
run(0 extras strip.obj -o extras_out --dump-trims --dump-flowlines --view 30,20 --no-regularize -q)
foreach(f trims.obj flowlines.obj network_az30_el20.svg)
  if(NOT EXISTS "${WORK_DIR}/extras_out/${f}")
    file(GLOB written "${WORK_DIR}/extras_out/*")
    message(FATAL_ERROR "[extras] ${f} was not written; got ${written}")
  endif()
endforeach()
file(READ "${WORK_DIR}/extras_out/network.json" json)
expect_json_equal(extras "${json}" OFF options regularize)
# 0: --no-html skips network.html (and only it)
run(0 no_html strip.obj -o no_html_out --no-html -q)
if(EXISTS "${WORK_DIR}/no_html_out/network.html" OR NOT EXISTS "${WORK_DIR}/no_html_out/network.svg")
  message(FATAL_ERROR "[no_html] expected network.svg and no network.html")
endif()
# 0: --evaluate adds the reconstruction errors of both variants
run(0 evaluate strip.obj -o evaluate_out --evaluate -q)
file(READ "${WORK_DIR}/evaluate_out/network.json" json)
string(JSON has_positions ERROR_VARIABLE no_positions GET "${json}" reconstruction positions success)
string(JSON has_normals ERROR_VARIABLE no_normals GET "${json}" reconstruction positions_and_normals success)
if(no_positions OR no_normals)
  message(FATAL_ERROR "[evaluate] reconstruction keys missing: ${no_positions} ${no_normals}")
endif()

# 0: --verbose prints one line per optimizer phase, without the cap note when no cap is hit
run(0 verbose strip.obj -o verbose_out --verbose)
expect_contains(verbose "${ERR_verbose}${OUT_verbose}" "local_optimization: 0 flowlines")
string(FIND "${ERR_verbose}${OUT_verbose}" "iteration cap" cap_pos)
if(NOT cap_pos EQUAL -1)
  message(FATAL_ERROR "[verbose] no cap is hit on the strip, yet:\n${ERR_verbose}")
endif()

# 2: a malformed view
run(2 bad_view strip.obj -o bad_view_out --view 30)

# 0: default output directory out/<mesh name>, quiet prints nothing
run(0 default strip.obj --quiet)
if(NOT EXISTS "${WORK_DIR}/out/strip/network.json")
  message(FATAL_ERROR "[default] out/strip/network.json was not written")
endif()
if(NOT OUT_default STREQUAL "")
  message(FATAL_ERROR "[default] --quiet printed:\n${OUT_default}")
endif()

# 1: a non-manifold mesh (a fin: 3 faces on an edge) is rejected by default, naming the opt-in
file(WRITE "${WORK_DIR}/fin.obj"
  "v 0 0 0\nv 1 0 0\nv 0.5 1 0\nv 0.5 -1 0\nv 0.5 0 1\nf 1 2 3\nf 2 1 4\nf 1 2 5\n")
run(1 non_manifold fin.obj -o fin_rejected)
expect_contains(non_manifold "${ERR_non_manifold}" "flowrep: error: NON_MANIFOLD: fin.obj: non-manifold: the edge")
expect_contains(non_manifold "${ERR_non_manifold}" "--repair-non-manifold")
if(EXISTS "${WORK_DIR}/fin_rejected")
  message(FATAL_ERROR "[non_manifold] no output may be written for a rejected mesh")
endif()
# 1: all triangles (the fin is) is the next objection once the cut is allowed
run(1 fin_no_quads fin.obj -o fin_rejected --repair-non-manifold --remesh never)
expect_contains(fin_no_quads "${ERR_fin_no_quads}" "NO_QUADS")
expect_contains(fin_no_quads "${ERR_fin_no_quads}" "--allow-triangles")
# 0: with both opt-ins the repaired mesh is written beside network.json
run(0 repaired fin.obj -o fin_out --repair-non-manifold --allow-triangles)
expect_contains(repaired "${ERR_repaired}" "non-manifold edges")
expect_contains(repaired "${ERR_repaired}" "no quads")
file(READ "${WORK_DIR}/fin_out/network.json" json)
expect_json_equal(repaired "${json}" ON input repaired)
expect_json_equal(repaired "${json}" OFF input vertex_ids_match_file)
expect_json_equal(repaired "${json}" repaired_mesh.obj input repaired_mesh)
if(NOT EXISTS "${WORK_DIR}/fin_out/repaired_mesh.obj")
  message(FATAL_ERROR "[repaired] repaired_mesh.obj was not written")
endif()

# 1: bad input
run(1 missing no_such_mesh.obj)
expect_contains(missing "${ERR_missing}" "FILE_NOT_FOUND")
file(WRITE "${WORK_DIR}/degenerate.obj" "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 2\n")
run(1 degenerate degenerate.obj)
expect_contains(degenerate "${ERR_degenerate}" "DEGENERATE_FACE")
if(EXISTS "${WORK_DIR}/out/degenerate")
  message(FATAL_ERROR "[degenerate] no output may be written for a rejected mesh")
endif()

# 2: bad usage
run(2 bad_option strip.obj --no-such-option)
run(2 no_input)
run(2 bad_dmax strip.obj --dmax abc)
run(2 dmax_range strip.obj --dmax 0)
run(2 quiet_verbose strip.obj --quiet --verbose)

# 0: --help and --version
run(0 help --help)
expect_contains(help "${OUT_help}" "--dmax")
expect_contains(help "${OUT_help}" "Exit codes")
expect_contains(help "${OUT_help}" "--repair-non-manifold")
expect_contains(help "${OUT_help}" "--allow-triangles")
expect_contains(help "${OUT_help}" "default 500000")
run(0 version --version)
expect_contains(version "${OUT_version}" "flowrep 0.1.0")

message(STATUS "flowrep CLI: all checks passed")
