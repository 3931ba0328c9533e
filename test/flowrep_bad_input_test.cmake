# SPDX-License-Identifier: GPL-3.0-or-later
# The bad-input matrix of doc/reliability.md: every row runs the flowrep program on one bad
# (or awkward) input and checks its exit code and a substring of what it prints. Keep the
# rows in the same order as the table in doc/reliability.md.
# The 1M-face row is flowrep_face_budget_test.cmake (its own ctest). Helpers: flowrep_rows.cmake.
# Usage: cmake -DFLOWREP=<path to flowrep> -DWORK_DIR=<scratch dir> -P flowrep_bad_input_test.cmake
cmake_minimum_required(VERSION 3.19)
include("${CMAKE_CURRENT_LIST_DIR}/flowrep_rows.cmake")  # row(), json_equal(), write()
flowrep_script_arguments(FLOWREP WORK_DIR)

set(quad "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\n")
set(cube_v "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nv 0 0 1\nv 1 0 1\nv 1 1 1\nv 0 1 1\n")
set(cube_f "f 1 4 3 2\nf 5 6 7 8\nf 1 2 6 5\nf 2 3 7 6\nf 3 4 8 7\nf 4 1 5 8\n")

# ---------------------------------------------------------------- files that are not meshes
row(missing 1 ERR "FILE_NOT_FOUND: no_such_mesh.obj: no such file" no_such_mesh.obj)
file(MAKE_DIRECTORY "${WORK_DIR}/a_directory.obj")
row(directory 1 ERR "FILE_UNREADABLE: a_directory.obj: is a directory" a_directory.obj)
write(empty.obj "")
row(empty_obj 1 ERR "EMPTY_MESH: empty.obj: the file has no faces (0 vertices)" empty.obj)
write(empty.off "")
row(empty_off 1 ERR "PARSE_ERROR: empty.off: line 1: empty file, expected an OFF header" empty.off)
write(empty.ply "")
row(empty_ply 1 ERR "PARSE_ERROR: empty.ply: not a valid PLY polygon file" empty.ply)
write(vertices_only.obj "${quad}")
row(no_faces 1 ERR "EMPTY_MESH: vertices_only.obj: the file has no faces (4 vertices)" vertices_only.obj)
# Binary garbage: the flowrep executable itself, under each extension.
foreach(ext obj off ply)
  configure_file("${FLOWREP}" "${WORK_DIR}/garbage.${ext}" COPYONLY)
endforeach()
row(garbage_obj 1 ERR "PARSE_ERROR: garbage.obj: line 1: unknown OBJ statement" garbage.obj)
row(garbage_off 1 ERR "PARSE_ERROR: garbage.off: line 1: expected an OFF header" garbage.off)
row(garbage_ply 1 ERR "PARSE_ERROR: garbage.ply: not a valid PLY polygon file" garbage.ply)
write(mesh.stl "solid x\nendsolid x\n")
row(unsupported_extension 1 ERR "UNKNOWN_FORMAT: mesh.stl: unknown format '.stl' (supported: .obj, .off, .ply)" mesh.stl)
write(no_extension "${quad}f 1 2 3 4\n")
row(no_extension 1 ERR "UNKNOWN_FORMAT: no_extension: no file extension" no_extension)
write(truncated.off "OFF\n4 1 0\n0 0 0\n1 0 0\n")
row(truncated 1 ERR "PARSE_ERROR: truncated.off: line 4: unexpected end of file after 2 of 4 vertices" truncated.off)
write(bad_index.obj "${quad}f 1 2 3 5\n")
row(index_out_of_range 1 ERR "PARSE_ERROR: bad_index.obj: line 5: face index 5 exceeds the vertex count 4" bad_index.obj)

# ---------------------------------------------------------------- bad coordinates and faces
write(nan.obj "v 0 0 0\nv 1 nan 0\nv 0 1 0\nf 1 2 3\n")
row(nan 1 ERR "NON_FINITE_COORDINATES: nan.obj: line 2: vertex 1 has a non-finite coordinate 'nan'" nan.obj)
write(inf.off "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 -inf\n3 0 1 2\n")
row(inf 1 ERR "NON_FINITE_COORDINATES: inf.off: line 5: vertex 2 has a non-finite coordinate '-inf'" inf.off)
write(overflow.obj "v 0 0 0\nv 1e999 0 0\nv 0 1 0\nf 1 2 3\n")
row(overflow 1 ERR "NON_FINITE_COORDINATES: overflow.obj: line 2: vertex 1 has a non-finite coordinate '1e999'" overflow.obj)
write(huge.obj "v 0 0 0\nv 1e200 0 0\nv 0 1e200 0\nf 1 2 3\n")
row(huge_coordinates 1 ERR "DEGENERATE_FACE: huge.obj: face 0 (line 4) cannot be measured in double precision (its squared edge lengths overflow" huge.obj)
write(tiny.obj "v 0 0 0\nv 1e-200 0 0\nv 0 1e-200 0\nf 1 2 3\n")
row(tiny_coordinates 1 ERR "cannot be measured in double precision (its squared edge lengths underflow to 0" tiny.obj)
write(zero_area.obj "v 0 0 0\nv 1 0 0\nv 2 0 0\nf 1 2 3\n")
row(zero_area 1 ERR "DEGENERATE_FACE: zero_area.obj: face 0 (line 4) has zero area" zero_area.obj)
write(repeated.obj "${quad}f 1 2 2 3\n")
row(repeated_vertex 1 ERR "DEGENERATE_FACE: repeated.obj: face 0 (line 5) uses vertex 1 twice" repeated.obj)
write(coincident.obj "${quad}v 1 0 0\nf 1 2 5 3\n")
row(coincident_vertices 1 ERR "face 0 (line 6) has vertices 1 and 4 at the same position; 1 faces are degenerate through coincident vertices, and merging them would change 1 of 1 faces (100 %), more than the 1 % the reader repairs" coincident.obj)
write(two_gon.obj "${quad}f 1 2\n")
row(two_vertex_face 1 ERR "DEGENERATE_FACE: two_gon.obj: face 0 (line 5) has only 2 vertices" two_gon.obj)

# ---------------------------------------------------------------- repaired, with a warning (exit 0)
# Duplicated vertices: two quads sharing an edge by position only (a seam).
write(seam.obj "${quad}v 1 0 0\nv 2 0 0\nv 2 1 0\nv 1 1 0\nf 1 2 3 4\nf 5 6 7 8\n")
row(duplicated_vertices 0 ERR "2 vertices at the position of another vertex were merged into it" seam.obj)
json_equal(duplicated_vertices 6 input vertices)
json_equal(duplicated_vertices ON input repaired)
# Inconsistent orientation: a cube with one face reversed.
write(flipped.obj "${cube_v}f 1 4 3 2\nf 5 6 7 8\nf 1 2 6 5\nf 2 3 7 6\nf 3 4 8 7\nf 4 8 5 1\n")
row(inconsistent_orientation 0 ERR "1 faces were reversed to orient the mesh consistently" flipped.obj)
json_equal(inconsistent_orientation 0 input boundary_loops)
# Isolated vertices: dropped, vertex ids then refer to repaired_mesh.obj.
write(isolated.obj "v 9 9 9\n${quad}v 5 5 5\nf 2 3 4 5\n")
row(isolated_vertices 0 ERR "2 vertices used by no face were removed" isolated.obj)
json_equal(isolated_vertices 4 input vertices)
json_equal(isolated_vertices OFF input vertex_ids_match_file)

# Coincident vertices as a remesher written with 6 digits leaves them: a 20 x 20 quad grid
# whose quad (10, 10) collapsed (its corner B exactly onto A, C 1e-5 from D). The weld
# removes that quad (its neighbour across AB, with A twice, is degenerate too) and its
# neighbours across AB and CD become triangles: 3 of 400 faces
# changed, under the 1 % the reader repairs. The vertex ids then index repaired_mesh.obj.
set(grid "")
foreach(j RANGE 20)
  foreach(i RANGE 20)
    if(i EQUAL 11 AND j EQUAL 10)
      string(APPEND grid "v 10 10 0\n")
    elseif(i EQUAL 11 AND j EQUAL 11)
      string(APPEND grid "v 10.00001 11 0\n")
    else()
      string(APPEND grid "v ${i} ${j} 0\n")
    endif()
  endforeach()
endforeach()
foreach(j RANGE 19)
  foreach(i RANGE 19)
    math(EXPR a "${j} * 21 + ${i} + 1")
    math(EXPR b "${a} + 1")
    math(EXPR c "${a} + 22")
    math(EXPR d "${a} + 21")
    string(APPEND grid "f ${a} ${b} ${c} ${d}\n")
  endforeach()
endforeach()
write(welded.obj "${grid}")
row(coincident_vertices_welded 0 ERR "2 coincident vertices (closer than 0.0001 median edge lengths) of 2 degenerate faces were merged: 1 faces that collapsed were removed, 2 faces lost a vertex" welded.obj)
json_equal(coincident_vertices_welded 399 input faces)
json_equal(coincident_vertices_welded 439 input vertices)
json_equal(coincident_vertices_welded ON input repaired)
json_equal(coincident_vertices_welded repaired_mesh.obj input repaired_mesh)
json_equal(coincident_vertices_welded 2 input repair welded_vertices)
json_equal(coincident_vertices_welded 1 input repair removed_collapsed_faces)
# A multi-line OFF face (libigl and MeshLab read them): the quad wrapped over two lines.
write(wrapped.off "OFF\n4 1 0\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n4 0 1\n2 3\n")
row(off_face_over_two_lines 0 OUT "4-gons 1" wrapped.off)

# ---------------------------------------------------------------- rejected unless --repair-non-manifold
set(cut_hint "; --repair-non-manifold cuts the surface apart there instead")
# Non-manifold edge: three triangles on one edge (a fin).
write(fin.obj "v 0 0 0\nv 1 0 0\nv 0.5 1 0\nv 0.5 -1 0\nv 0.5 0 1\nf 1 2 3\nf 2 1 4\nf 1 2 5\n")
row(non_manifold_edge 1 ERR "NON_MANIFOLD: fin.obj: non-manifold: the edge between vertices 0 and 1 (lines 1 and 2) has 3 faces; 1 non-manifold edges and 2 non-manifold vertices in all${cut_hint}" fin.obj)
row(non_manifold_edge_repaired 0 ERR "1 non-manifold edges and 2 non-manifold vertices were cut apart by adding 4 vertex copies" fin.obj --repair-non-manifold --allow-triangles)
json_equal(non_manifold_edge_repaired repaired_mesh.obj input repaired_mesh)
json_equal(non_manifold_edge_repaired ON options repair_non_manifold)
# Non-manifold vertex: two quads touching at one corner (a bowtie).
write(bowtie.obj "${quad}v 2 1 0\nv 2 2 0\nv 1 2 0\nf 1 2 3 4\nf 3 5 6 7\n")
row(non_manifold_vertex 1 ERR "NON_MANIFOLD: bowtie.obj: non-manifold: vertex 2 (line 3) joins 2 separate fans of faces; 0 non-manifold edges and 1 non-manifold vertices in all${cut_hint}" bowtie.obj)
row(non_manifold_vertex_repaired 0 ERR "0 non-manifold edges and 1 non-manifold vertices were cut apart by adding 1 vertex copies" bowtie.obj --repair-non-manifold)
json_equal(non_manifold_vertex_repaired 8 input vertices)
# Non-orientable: a Moebius strip of 6 quads; with the opt-in it is cut open to orient it.
string(CONCAT moebius "v 1.3 0 0\nv 0.6299 1.091 0.15\nv -0.575 0.9959 0.2598\nv -1 0 0.3\nv -0.425 -0.7361 0.2598\n"
      "v 0.3701 -0.641 0.15\nv 0.7 0 0\nv 0.3701 0.641 -0.15\nv -0.425 0.7361 -0.2598\nv -1 0 -0.3\n"
      "v -0.575 -0.9959 -0.2598\nv 0.6299 -1.091 -0.15\n"
      "f 1 2 8 7\nf 2 3 9 8\nf 3 4 10 9\nf 4 5 11 10\nf 5 6 12 11\nf 6 7 1 12\n")
write(moebius.obj "${moebius}")
row(non_orientable 1 ERR "NON_ORIENTABLE: moebius.obj: non-orientable: the faces cannot be oriented consistently (a Moebius strip or a surface containing one); orienting them conflicts at the edge between vertices" moebius.obj)
string(FIND "${ERR_non_orientable}" "(1 conflicting edges)${cut_hint}" pos)
if(pos EQUAL -1)
  set(failures "${failures}\n[non_orientable] no '(1 conflicting edges)${cut_hint}' in:\n${ERR_non_orientable}")
endif()
row(non_orientable_repaired 0 ERR "were cut apart" moebius.obj --repair-non-manifold)

# ---------------------------------------------------------------- no quads: under --remesh never rejected
# unless --allow-triangles (by default they are remeshed: flowrep_remesh_test.cmake)
set(quad_hint "FlowRep needs a quad-dominant mesh whose edges follow the principal curvature directions (a curvature-aligned quad mesh); without --remesh never it is remeshed, --allow-triangles processes it as it is")
write(triangle.obj "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n")
row(single_triangle 1 ERR "NO_QUADS: triangle.obj: the mesh has no quads (1 faces, none with 4 vertices): ${quad_hint}" triangle.obj --remesh never)
write(tetrahedron.off "OFF\n4 4 0\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n3 0 2 1\n3 0 1 3\n3 1 2 3\n3 0 3 2\n")
row(no_quads 1 ERR "NO_QUADS: tetrahedron.off: the mesh has no quads (4 faces, none with 4 vertices): ${quad_hint}" tetrahedron.off --remesh never)
row(no_quads_allowed 0 ERR "the mesh has no quads (4 faces, none with 4 vertices): FlowRep expects a quad-dominant mesh; continuing" tetrahedron.off --allow-triangles)
json_equal(no_quads_allowed 4 input faces_by_degree 3)
json_equal(no_quads_allowed 0 input boundary_loops)
# A closed all-triangle mesh with no quad grid at all (an icosahedron): rejected; with
# --allow-triangles a network whose every region meets d_max or is reported (never a silent
# wrong network).
write(icosahedron.obj "v -1 1.618034 0\nv 1 1.618034 0\nv -1 -1.618034 0\nv 1 -1.618034 0\nv 0 -1 1.618034\nv 0 1 1.618034\nv 0 -1 -1.618034\nv 0 1 -1.618034\nv 1.618034 0 -1\nv 1.618034 0 1\nv -1.618034 0 -1\nv -1.618034 0 1\nf 1 12 6\nf 1 6 2\nf 1 2 8\nf 1 8 11\nf 1 11 12\nf 2 6 10\nf 6 12 5\nf 12 11 3\nf 11 8 7\nf 8 2 9\nf 4 10 5\nf 4 5 3\nf 4 3 7\nf 4 7 9\nf 4 9 10\nf 5 10 6\nf 3 5 12\nf 7 3 11\nf 9 7 8\nf 10 9 2\n")
row(icosahedron 1 ERR "NO_QUADS: icosahedron.obj: the mesh has no quads (20 faces, none with 4 vertices): ${quad_hint}" icosahedron.obj --remesh never)
row(icosahedron_allowed 0 ERR "the mesh has no quads (20 faces, none with 4 vertices)" icosahedron.obj --allow-triangles)
json_equal(icosahedron_allowed 0 optimizer regions_above_dmax)
json_equal(icosahedron_allowed ON optimizer refinement_complete)

# ---------------------------------------------------------------- valid but unusual (exit 0)
write(single_quad.obj "${quad}f 1 2 3 4\n")
row(single_quad 0 OUT "4-gons 1" single_quad.obj)
# Several connected components: a closed cube and a separate open quad; each is read whole.
write(components.obj "${cube_v}${cube_f}v 3 0 0\nv 4 0 0\nv 4 1 0\nv 3 1 0\nf 9 10 11 12\n")
row(components 0 OUT "boundary loops     1" components.obj)
json_equal(components 12 input vertices)
json_equal(components 7 input faces)
json_equal(components OFF input repaired)
# ... and each is processed: the cube's 12 crease edges and the quad's boundary loop are trims,
# the cube's 6 faces and the quad are the 7 regions.
json_equal(components 13 summary trim_curves)
json_equal(components 1 summary closed_trim_curves)
json_equal(components 7 summary regions)

# ---------------------------------------------------------------- budget (--max-faces)
write(cube.obj "${cube_v}${cube_f}")
row(over_budget 1 ERR "out of budget: the mesh has 6 faces, more than --max-faces 5; raise --max-faces" cube.obj --max-faces 5)
row(within_budget 0 OUT "faces              6" cube.obj --max-faces 6)
row(budget_zero 2 ERR "--max-faces" cube.obj --max-faces 0)
row(budget_not_a_number 2 ERR "--max-faces" cube.obj --max-faces many)
# The 1M-face row is flowrep_face_budget_test.cmake (its own ctest, not run under the sanitizers).

# ---------------------------------------------------------------- output that cannot be written
write(a_file "")
execute_process(COMMAND "${FLOWREP}" cube.obj -o a_file/sub WORKING_DIRECTORY "${WORK_DIR}"
                RESULT_VARIABLE rc ERROR_VARIABLE err OUTPUT_QUIET)
math(EXPR rows "${rows} + 1")
string(FIND "${err}" "flowrep: error: cannot create a_file/sub" pos)
if(NOT rc EQUAL 3 OR pos EQUAL -1)
  set(failures "${failures}\n[output_not_writable] exit ${rc} (expected 3), stderr:\n${err}")
endif()

flowrep_rows_finish("bad-input matrix")
