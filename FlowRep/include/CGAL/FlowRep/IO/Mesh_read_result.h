// SPDX-License-Identifier: GPL-3.0-or-later
// Copyright (c) 2026 The FlowRep developers.
#ifndef CGAL_FLOWREP_IO_MESH_READ_RESULT_H
#define CGAL_FLOWREP_IO_MESH_READ_RESULT_H

/// \file Mesh_read_result.h
/// \ingroup PkgFlowRepRef
/// What `read_mesh()` (IO/read_mesh.h) reports and the repair policy it follows: one
/// `Mesh_read_status` per cause of failure, the warnings of a usable mesh, the options
/// (`Mesh_read_options`) and the result with its repair counts (`Mesh_read_result`).

#include <algorithm>
#include <cstddef>
#include <string>
#include <vector>

namespace CGAL {
namespace FlowRep {

/// \ingroup PkgFlowRepRef
/// Why `read_mesh()` rejected a file. Exactly one code per cause.
enum class Mesh_read_status
{
  OK = 0,                  ///< the mesh was read (possibly with warnings, possibly repaired)
  FILE_NOT_FOUND,          ///< the path does not exist
  FILE_UNREADABLE,         ///< the path exists but cannot be opened for reading (directory, permissions)
  UNKNOWN_FORMAT,          ///< the extension is not `.obj`, `.off` or `.ply` (case-insensitive)
  PARSE_ERROR,             ///< malformed content, or a face index that names no vertex
  EMPTY_MESH,              ///< the file holds no face
  NON_FINITE_COORDINATES,  ///< a vertex coordinate is NaN or infinite
  DEGENERATE_FACE,         ///< a face has < 3 vertices, repeats a vertex, has two vertices at one position, has zero area, or is too large or small to measure in double precision (coincident vertices are first welded, see `Mesh_read_options::weld_tolerance`; this is the error when that repair is off or would change too many faces)
  NON_MANIFOLD,            ///< a non-manifold edge or vertex (and `split_non_manifold` is off), or not a polygon mesh even after repair, or `repair` is off and the faces are not a consistently oriented manifold mesh
  NON_ORIENTABLE,          ///< the surface is non-orientable (e.g. a Möbius strip), and `split_non_manifold` is off
  NO_QUADS,                ///< no face has 4 vertices, and `require_quads` is on
  TOO_MANY_FACES           ///< the file has more faces than `Mesh_read_options::max_faces`
};

/// \ingroup PkgFlowRepRef
/// The enumerator name of `status`, e.g. `"PARSE_ERROR"`.
inline const char* to_string(Mesh_read_status status)
{
  switch(status)
  {
    case Mesh_read_status::OK: return "OK";
    case Mesh_read_status::FILE_NOT_FOUND: return "FILE_NOT_FOUND";
    case Mesh_read_status::FILE_UNREADABLE: return "FILE_UNREADABLE";
    case Mesh_read_status::UNKNOWN_FORMAT: return "UNKNOWN_FORMAT";
    case Mesh_read_status::PARSE_ERROR: return "PARSE_ERROR";
    case Mesh_read_status::EMPTY_MESH: return "EMPTY_MESH";
    case Mesh_read_status::NON_FINITE_COORDINATES: return "NON_FINITE_COORDINATES";
    case Mesh_read_status::DEGENERATE_FACE: return "DEGENERATE_FACE";
    case Mesh_read_status::NON_MANIFOLD: return "NON_MANIFOLD";
    case Mesh_read_status::NON_ORIENTABLE: return "NON_ORIENTABLE";
    case Mesh_read_status::NO_QUADS: return "NO_QUADS";
    case Mesh_read_status::TOO_MANY_FACES: return "TOO_MANY_FACES";
  }
  return "UNKNOWN";
}

/// \ingroup PkgFlowRepRef
/// Something `read_mesh()` noticed or changed while still returning a usable mesh.
enum class Mesh_read_warning_code
{
  NO_QUADS,                   ///< no face has 4 vertices and `require_quads` is off: FlowRep expects a quad-dominant mesh, and continues
  ISOLATED_VERTICES_REMOVED,  ///< vertices used by no face were dropped (vertex ids shift)
  DUPLICATE_VERTICES_MERGED,  ///< distinct vertices at exactly the same position were merged (repair)
  DUPLICATE_FACES_REMOVED,    ///< faces on the same vertex set were kept once (repair)
  ORIENTATION_REPAIRED,       ///< some faces were reversed to orient the mesh consistently (repair)
  COINCIDENT_VERTICES_WELDED, ///< coincident vertices of degenerate faces were merged, the faces that collapsed removed (repair, `Mesh_read_options::weld_tolerance`)
  COINCIDENT_VERTICES_KEPT,   ///< faces nearly collapse through coincident vertices, but welding them would change more than `Mesh_read_options::max_weld_changed_fraction` of the faces, and none is rejected as it is: kept unchanged
  NON_MANIFOLD_SPLIT          ///< vertices were duplicated to cut non-manifold edges / vertices apart, or a non-orientable surface open (repair, only with `split_non_manifold`)
};

/// \ingroup PkgFlowRepRef
/// The enumerator name of `code`, e.g. `"NO_QUADS"`.
inline const char* to_string(Mesh_read_warning_code code)
{
  switch(code)
  {
    case Mesh_read_warning_code::NO_QUADS: return "NO_QUADS";
    case Mesh_read_warning_code::ISOLATED_VERTICES_REMOVED: return "ISOLATED_VERTICES_REMOVED";
    case Mesh_read_warning_code::DUPLICATE_VERTICES_MERGED: return "DUPLICATE_VERTICES_MERGED";
    case Mesh_read_warning_code::DUPLICATE_FACES_REMOVED: return "DUPLICATE_FACES_REMOVED";
    case Mesh_read_warning_code::ORIENTATION_REPAIRED: return "ORIENTATION_REPAIRED";
    case Mesh_read_warning_code::COINCIDENT_VERTICES_WELDED: return "COINCIDENT_VERTICES_WELDED";
    case Mesh_read_warning_code::COINCIDENT_VERTICES_KEPT: return "COINCIDENT_VERTICES_KEPT";
    case Mesh_read_warning_code::NON_MANIFOLD_SPLIT: return "NON_MANIFOLD_SPLIT";
  }
  return "UNKNOWN";
}

/// \ingroup PkgFlowRepRef
/// A warning with its human-readable explanation.
struct Mesh_read_warning
{
  Mesh_read_warning_code code;  ///< what happened
  std::string message;          ///< one sentence, with counts
};

/// \ingroup PkgFlowRepRef
/// Repair policy of `read_mesh()` (see doc/design_decisions.md, "Mesh input").
struct Mesh_read_options
{
  /// Type `bool`, default `true`. When the soup is not a valid polygon mesh (or has duplicate
  /// vertices), try CGAL's soup repair and `orient_polygon_soup()`; when `false` such a file is
  /// rejected with `Mesh_read_status::NON_MANIFOLD`.
  bool repair = true;
  /// Type `bool`, default `true`. Merge distinct vertices with bit-identical coordinates
  /// (welds seams of files written face by face). Only with `repair`.
  bool merge_duplicate_vertices = true;
  /// Type `double`, in median edge lengths, default `1e-4`. Two vertices of one face
  /// closer than this many median edge lengths of the file, and of the face, coincide. Where coincident vertices make a
  /// face degenerate (two at exactly one position, or the face collapses when they are
  /// merged: remeshers written with 6 significant digits leave such faces), they are merged,
  /// the faces that collapse are removed, and the warning `COINCIDENT_VERTICES_WELDED` gives
  /// the counts (doc/design_decisions.md, "Coincident vertices"). A face with a short edge
  /// that stays a proper polygon is left alone. `0` turns this off (such faces are then
  /// rejected with `DEGENERATE_FACE`). Only with `repair`.
  double weld_tolerance = 1e-4;
  /// Type `double`, fraction of the file's faces, default `0.01`. When welding coincident
  /// vertices would remove faces or take vertices from more than this share of the faces,
  /// nothing is welded and the file is rejected with `DEGENERATE_FACE`, naming the first
  /// degenerate face and the share: so much damage is no longer a writer's rounding.
  double max_weld_changed_fraction = 0.01;
  /// Type `bool`, default `false`. Accept the repair `orient_polygon_soup()` makes at a
  /// non-manifold edge or vertex, or on a non-orientable surface (a Möbius strip): it
  /// duplicates the vertices there, so the surface is cut open along them (warning
  /// `NON_MANIFOLD_SPLIT`). When `false` (the default), such a file is rejected with
  /// `Mesh_read_status::NON_MANIFOLD` (naming the first non-manifold edge or vertex by its
  /// file vertex indices and lines, with the counts) or `Mesh_read_status::NON_ORIENTABLE`
  /// (naming an edge where the orientation conflicts). Only with `repair`.
  bool split_non_manifold = false;
  /// Type `bool`, default `true`. Reject a mesh in which no face has 4 vertices with
  /// `Mesh_read_status::NO_QUADS`: FlowRep reads its curves off the edges of a
  /// quad-dominant, curvature-aligned mesh, and on an all-triangle mesh it has no
  /// flowlines to find. When `false`, such a mesh is read with the warning `NO_QUADS`
  /// (`compute_curve_network()` itself accepts any valid mesh).
  bool require_quads = true;
  /// Type `std::size_t`, faces, default `0` (no limit). When positive, a file with more
  /// faces is rejected with `Mesh_read_status::TOO_MANY_FACES` right after it is parsed,
  /// before the mesh is validated, repaired or built.
  std::size_t max_faces = 0;
  /// Type `double`, unitless, default `1e-12`. A face is degenerate (zero area) when the norm
  /// of its vector area is at most this fraction of the square of its longest edge.
  double degenerate_area_tolerance = 1e-12;
};

/// \ingroup PkgFlowRepRef
/// What `read_mesh()` did. `ok()` tells whether the mesh can be used.
struct Mesh_read_result
{
  Mesh_read_status status = Mesh_read_status::OK;  ///< the cause of failure, `OK` on success
  std::string message;           ///< empty on success; otherwise "<path>: <what>" (with "line N: " when known)
  std::size_t line = 0;          ///< 1-based line of the offending input in OBJ/OFF files, 0 when unknown
  std::string format;            ///< "obj", "off" or "ply" once the extension is recognised
  std::size_t file_vertices = 0; ///< vertices in the file
  std::size_t file_faces = 0;    ///< faces in the file
  std::vector<Mesh_read_warning> warnings;  ///< usable-but-noteworthy findings, in the order found

  /// `true` when the mesh differs from the file's faces in file vertex order: isolated
  /// vertices removed, vertices merged or split, faces removed or reversed.
  bool repaired = false;
  /// `true` when mesh vertex i is file vertex i for every i (doc/json_schema.md). Reversing
  /// faces keeps it `true`; removing, merging or splitting vertices makes it `false`.
  bool vertex_ids_match_file = true;
  /// For every mesh vertex, in `vertices(mesh)` order, the 0-based index of the file vertex
  /// it comes from (after merging: the first file vertex at that position; after splitting:
  /// the vertex that was split). Identity when `vertex_ids_match_file`.
  std::vector<std::size_t> file_vertex_index;

  std::size_t removed_isolated_vertices = 0;  ///< vertices used by no face, dropped
  std::size_t merged_vertices = 0;            ///< vertices removed by merging duplicates
  std::size_t welded_vertices = 0;            ///< coincident vertices merged into another (`weld_tolerance`)
  std::size_t removed_collapsed_faces = 0;    ///< faces removed because welding collapsed them
  std::size_t welded_faces = 0;               ///< faces kept with fewer vertices after welding
  std::size_t removed_duplicate_faces = 0;    ///< duplicate faces removed
  std::size_t reversed_faces = 0;             ///< faces whose orientation was reversed
  std::size_t non_manifold_edges = 0;         ///< non-manifold edges found by the orientation step
  std::size_t non_manifold_vertices = 0;      ///< non-manifold vertices found by the orientation step
  std::size_t split_vertices = 0;             ///< vertex copies added to cut them apart

  /// `true` when the mesh was read (status `OK`).
  bool ok() const { return status == Mesh_read_status::OK; }
  /// `true` when a warning with `code` was issued.
  bool has_warning(Mesh_read_warning_code code) const
  {
    return std::any_of(warnings.begin(), warnings.end(),
                       [code](const Mesh_read_warning& w) { return w.code == code; });
  }
};

namespace internal {

// The result's reporting, shared by the reading (IO/read_mesh.h) and the repair
// (internal/soup_repair.h): a failure with its cause and "<path>: <what>", ...
inline Mesh_read_result& set_error(Mesh_read_result& r, const std::string& path, Mesh_read_status status,
                                   const std::string& what, std::size_t line = 0)
{
  r.status = status;
  r.line = line;
  r.message = path + ": " + what;
  return r;
}

// ... and a warning of a usable mesh.
inline void warn(Mesh_read_result& r, Mesh_read_warning_code code, const std::string& message)
{
  r.warnings.push_back(Mesh_read_warning{code, message});
}

// "face 12 (line 40)" or "face 12".
inline std::string face_label(std::size_t f, const std::vector<std::size_t>& face_lines)
{
  std::string s = "face " + std::to_string(f);
  if(f < face_lines.size())
    s += " (line " + std::to_string(face_lines[f]) + ")";
  return s;
}

// "vertex 3 (line 5)" or "vertex 3".
inline std::string vertex_label(std::size_t v, const std::vector<std::size_t>& point_lines)
{
  std::string s = "vertex " + std::to_string(v);
  if(v < point_lines.size())
    s += " (line " + std::to_string(point_lines[v]) + ")";
  return s;
}

} // namespace internal
} // namespace FlowRep
} // namespace CGAL

#endif // CGAL_FLOWREP_IO_MESH_READ_RESULT_H
