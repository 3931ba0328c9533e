// SPDX-License-Identifier: GPL-3.0-or-later
// Copyright (c) 2026 The FlowRep developers.
#ifndef CGAL_FLOWREP_IO_READ_MESH_H
#define CGAL_FLOWREP_IO_READ_MESH_H

/// \file read_mesh.h
/// \ingroup PkgFlowRepRef
/// Reading and validating the input polygon mesh (pipeline stage 0), and writing
/// a mesh losslessly.
///
/// Error reporting: `read_mesh()` never throws for bad input and never crashes; it returns a
/// `Mesh_read_result` whose `status` names the cause (one `Mesh_read_status` per cause) and
/// whose `message` says what and where (with the 1-based line for OBJ and OFF files).
/// On failure the mesh is empty; a half-read mesh is never returned.

#include <CGAL/FlowRep/internal/ascii_mesh_parser.h>
#include <CGAL/FlowRep/internal/ply_prescan.h>
#include <CGAL/FlowRep/internal/soup_topology.h>
#include <CGAL/FlowRep/internal/soup_weld.h>

#include <CGAL/IO/OFF.h>
#include <CGAL/IO/PLY.h>
#include <CGAL/Kernel_traits.h>
#include <CGAL/boost/graph/IO/polygon_mesh_io.h>
#include <CGAL/Polygon_mesh_processing/orient_polygon_soup.h>
#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>
#include <CGAL/Polygon_mesh_processing/repair_polygon_soup.h>
#include <CGAL/boost/graph/iterator.h>
#include <CGAL/boost/graph/properties.h>

#include <boost/graph/graph_traits.hpp>

#include <algorithm>
#include <array>
#include <cctype>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <exception>
#include <filesystem>
#include <fstream>
#include <map>
#include <string>
#include <system_error>
#include <utility>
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

inline std::string lower_extension(const std::string& path)
{
  std::string ext = std::filesystem::path(path).extension().string();
  if(!ext.empty() && ext[0] == '.')
    ext.erase(0, 1);
  for(char& c : ext)
    c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return ext;
}

inline Mesh_read_result& set_error(Mesh_read_result& r, const std::string& path, Mesh_read_status status,
                                   const std::string& what, std::size_t line = 0)
{
  r.status = status;
  r.line = line;
  r.message = path + ": " + what;
  return r;
}

// Collects what orient_polygon_soup() found (the visitor is copied, so it points to the record).
struct Orientation_record
{
  std::size_t reversed = 0;
  std::vector<std::array<std::size_t, 3> > non_manifold_edges;  // (i, j, number of faces)
  std::vector<std::pair<std::size_t, std::size_t> > non_manifold_vertices; // (v, number of fans)
  std::size_t duplicated = 0;
};

struct Recording_orientation_visitor : public CGAL::Polygon_mesh_processing::Default_orientation_visitor
{
  Orientation_record* record;
  explicit Recording_orientation_visitor(Orientation_record* r = nullptr) : record(r) {}
  void non_manifold_edge(std::size_t i, std::size_t j, std::size_t n)
  {
    // Reported once per incident face side; keep each edge once.
    const std::array<std::size_t, 3> e{{(std::min)(i, j), (std::max)(i, j), n}};
    if(std::find(record->non_manifold_edges.begin(), record->non_manifold_edges.end(), e) ==
       record->non_manifold_edges.end())
      record->non_manifold_edges.push_back(e);
  }
  void non_manifold_vertex(std::size_t v, std::size_t fans) { record->non_manifold_vertices.emplace_back(v, fans); }
  void duplicated_vertex(std::size_t, std::size_t) { ++record->duplicated; }
  void polygon_orientation_reversed(std::size_t) { ++record->reversed; }
};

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

// Checks finiteness, index ranges and face degeneracy (everything but topology).
template <typename Point>
bool validate_soup(const std::vector<Point>& points, const std::vector<std::vector<std::size_t> >& faces,
                   const std::vector<std::size_t>& point_lines, const std::vector<std::size_t>& face_lines,
                   const Mesh_read_options& options, const std::string& path, Mesh_read_result& r)
{
  auto line_of = [](std::size_t i, const std::vector<std::size_t>& lines) -> std::size_t {
    return i < lines.size() ? lines[i] : 0;
  };
  if(faces.empty())
  {
    set_error(r, path, Mesh_read_status::EMPTY_MESH,
              "the file has no faces (" + std::to_string(points.size()) + " vertices)");
    return false;
  }
  for(std::size_t i = 0; i < points.size(); ++i)
  {
    const std::array<double, 3> c = to_double_array(points[i]);
    if(!std::isfinite(c[0]) || !std::isfinite(c[1]) || !std::isfinite(c[2]))
    {
      set_error(r, path, Mesh_read_status::NON_FINITE_COORDINATES,
                "vertex " + std::to_string(i) + " has a non-finite coordinate", line_of(i, point_lines));
      return false;
    }
  }
  for(std::size_t f = 0; f < faces.size(); ++f)
  {
    const std::vector<std::size_t>& face = faces[f];
    const std::size_t line = line_of(f, face_lines);
    const std::string label = face_label(f, face_lines);
    for(std::size_t v : face)
      if(v >= points.size())
      {
        set_error(r, path, Mesh_read_status::PARSE_ERROR,
                  label + " references vertex " + std::to_string(v) + " but there are only " +
                  std::to_string(points.size()) + " vertices", line);
        return false;
      }
    if(face.size() < 3)
    {
      set_error(r, path, Mesh_read_status::DEGENERATE_FACE,
                label + " has only " + std::to_string(face.size()) + " vertices", line);
      return false;
    }
    for(std::size_t a = 0; a < face.size(); ++a)
      for(std::size_t b = a + 1; b < face.size(); ++b)
      {
        if(face[a] == face[b])
        {
          set_error(r, path, Mesh_read_status::DEGENERATE_FACE,
                    label + " uses vertex " + std::to_string(face[a]) + " twice", line);
          return false;
        }
        if(points[face[a]] == points[face[b]])
        {
          set_error(r, path, Mesh_read_status::DEGENERATE_FACE,
                    label + " has vertices " + std::to_string(face[a]) + " and " + std::to_string(face[b]) +
                    " at the same position", line);
          return false;
        }
      }
    // Vector area against the longest edge squared (internal/soup_weld.h).
    const Face_measure measure = measure_face(points, face);
    const double area_norm = measure.area_norm, longest2 = measure.longest2;
    // The vertices are distinct, so a squared edge length of 0 or infinity is an underflow or
    // overflow of double precision, not a zero-area face: say so.
    if(!std::isfinite(area_norm) || !std::isfinite(longest2) || longest2 == 0)
    {
      set_error(r, path, Mesh_read_status::DEGENERATE_FACE,
                label + " cannot be measured in double precision (its squared edge lengths " +
                (longest2 == 0 ? "underflow to 0: edges are shorter than about 1e-162)"
                               : "overflow: edges are longer than about 1e154)"), line);
      return false;
    }
    if(!(area_norm > options.degenerate_area_tolerance * longest2))
    {
      set_error(r, path, Mesh_read_status::DEGENERATE_FACE, label + " has zero area", line);
      return false;
    }
  }
  return true;
}

inline void warn(Mesh_read_result& r, Mesh_read_warning_code code, const std::string& message)
{
  r.warnings.push_back(Mesh_read_warning{code, message});
}

// Reads the file into a soup; false (with r set) on failure.
template <typename Point>
bool read_soup(const std::string& path, const std::string& ext, std::vector<Point>& points,
               std::vector<std::vector<std::size_t> >& faces, std::vector<std::size_t>& point_lines,
               std::vector<std::size_t>& face_lines, Mesh_read_result& r)
{
  if(ext == "obj" || ext == "off")
  {
    std::ifstream in(path, std::ios::binary);
    Ascii_soup soup = (ext == "obj") ? parse_obj(in) : parse_off(in);
    if(in.bad())
    {
      set_error(r, path, Mesh_read_status::FILE_UNREADABLE, "read error");
      return false;
    }
    if(soup.status != Ascii_parse_status::OK)
    {
      set_error(r, path,
                soup.status == Ascii_parse_status::NON_FINITE_COORDINATES ? Mesh_read_status::NON_FINITE_COORDINATES
                                                                           : Mesh_read_status::PARSE_ERROR,
                soup.message, soup.line);
      return false;
    }
    points.reserve(soup.points.size());
    for(const std::array<double, 3>& c : soup.points)
      points.push_back(Point(c[0], c[1], c[2]));
    faces = std::move(soup.faces);
    point_lines = std::move(soup.point_lines);
    face_lines = std::move(soup.face_lines);
    return true;
  }
  // PLY (ASCII or binary): a structural pass first (internal/ply_prescan.h: CGAL's reader
  // has undefined behaviour on some malformed headers and trusts list counts), then CGAL's
  // reader; it gives no line numbers.
  {
    std::ifstream in(path, std::ios::binary);
    std::error_code ec;
    const std::uintmax_t size = std::filesystem::file_size(path, ec);
    std::string what;
    std::size_t line = 0;
    if(ec || !prescan_ply(in, static_cast<std::size_t>(size), what, line))
    {
      set_error(r, path, Mesh_read_status::PARSE_ERROR, ec ? "cannot determine the file size" : what, line);
      return false;
    }
  }
  if(!CGAL::IO::read_PLY(path, points, faces, CGAL::parameters::verbose(false)))
  {
    set_error(r, path, Mesh_read_status::PARSE_ERROR, "not a valid PLY polygon file");
    return false;
  }
  return true;
}

// Removes vertices used by no face, keeping file order; fills r.file_vertex_index.
template <typename Point>
void remove_isolated_vertices(std::vector<Point>& points, std::vector<std::vector<std::size_t> >& faces,
                              Mesh_read_result& r)
{
  std::vector<char> used(points.size(), 0);
  for(const auto& face : faces)
    for(std::size_t v : face)
      used[v] = 1;
  std::vector<std::size_t> new_index(points.size(), 0);
  std::vector<Point> kept;
  kept.reserve(points.size());
  r.file_vertex_index.clear();
  for(std::size_t i = 0; i < points.size(); ++i)
    if(used[i])
    {
      new_index[i] = kept.size();
      kept.push_back(points[i]);
      r.file_vertex_index.push_back(i);
    }
  // The vertices welded into another one are unused now, but were not isolated in the file.
  r.removed_isolated_vertices = points.size() - kept.size() - r.welded_vertices;
  if(kept.size() == points.size())
    return;
  for(auto& face : faces)
    for(std::size_t& v : face)
      v = new_index[v];
  points.swap(kept);
  if(r.removed_isolated_vertices > 0)
    warn(r, Mesh_read_warning_code::ISOLATED_VERTICES_REMOVED,
         std::to_string(r.removed_isolated_vertices) + " vertices used by no face were removed");
}

// Welds the coincident vertices of degenerate faces (internal/soup_weld.h). False when
// that would change more than the allowed share of the faces and some of them are
// rejected by the validation as they are: nothing is changed, and `refusal` receives the
// explanation to append to the validation's message.
template <typename Point>
bool weld_soup(const std::vector<Point>& points, std::vector<std::vector<std::size_t> >& faces,
               std::vector<std::size_t>& face_lines, const Mesh_read_options& options, Mesh_read_result& r,
               std::string& refusal)
{
  if(!options.repair || !(options.weld_tolerance > 0))
    return true;
  const std::size_t file_faces = faces.size();
  const Weld_report weld = weld_coincident_vertices(points, faces, face_lines, options.weld_tolerance,
                                                    options.max_weld_changed_fraction,
                                                    options.degenerate_area_tolerance);
  const auto percent = [](double x) { return short_number(100.0 * x) + " %"; };
  const std::string share = std::to_string(weld.changed_faces()) + " of " + std::to_string(file_faces) + " faces (" +
                            percent(double(weld.changed_faces()) / double(file_faces)) + "), more than ";
  if(weld.refused)
  {
    refusal = "; " + std::to_string(weld.defect_faces) + " faces are degenerate through coincident vertices, and "
              "merging them would change " + share + "the " + percent(options.max_weld_changed_fraction) +
              " the reader repairs";
    return false;
  }
  if(weld.kept)
  {
    warn(r, Mesh_read_warning_code::COINCIDENT_VERTICES_KEPT,
         std::to_string(weld.defect_faces) + " faces nearly collapse (vertices closer than " +
         short_number(options.weld_tolerance) + " median edge lengths) and were kept as they are: welding them "
         "would change " + share + percent(options.max_weld_changed_fraction));
    return true;
  }
  r.welded_vertices = weld.welded_vertices;
  r.removed_collapsed_faces = weld.removed_faces;
  r.welded_faces = weld.reduced_faces;
  if(weld.defect_faces > 0)
    warn(r, Mesh_read_warning_code::COINCIDENT_VERTICES_WELDED,
         std::to_string(weld.welded_vertices) + " coincident vertices (closer than " +
         short_number(options.weld_tolerance) + " median edge lengths) of " + std::to_string(weld.defect_faces) +
         " degenerate faces were merged: " + std::to_string(weld.removed_faces) + " faces that collapsed were removed, " +
         std::to_string(weld.reduced_faces) + " faces lost a vertex");
  return true;
}

template <typename Point>
bool has_duplicate_points(const std::vector<Point>& points)
{
  std::vector<std::array<double, 3> > c;
  c.reserve(points.size());
  for(const Point& p : points)
    c.push_back(to_double_array(p));
  std::sort(c.begin(), c.end());
  return std::adjacent_find(c.begin(), c.end()) != c.end();
}

// Repair path: merge duplicates, orient, split non-manifold simplices (CGAL PMP).
template <typename Point>
bool repair_soup(std::vector<Point>& points, std::vector<std::vector<std::size_t> >& faces, bool merge_points,
                 const std::vector<std::size_t>& point_lines, const Mesh_read_options& options,
                 const std::string& path, Mesh_read_result& r)
{
  namespace PMP = CGAL::Polygon_mesh_processing;
  // Position -> first (lowest) file vertex there, to trace every repaired vertex back to the file.
  std::map<std::array<double, 3>, std::size_t> file_vertex_at;
  for(std::size_t i = 0; i < points.size(); ++i)
    file_vertex_at.emplace(to_double_array(points[i]), r.file_vertex_index[i]);

  if(merge_points)
  {
    r.merged_vertices = PMP::merge_duplicate_points_in_polygon_soup(points, faces);
    if(r.merged_vertices > 0)
      warn(r, Mesh_read_warning_code::DUPLICATE_VERTICES_MERGED,
           std::to_string(r.merged_vertices) + " vertices at the position of another vertex were merged into it");
  }
  r.removed_duplicate_faces = PMP::merge_duplicate_polygons_in_polygon_soup(points, faces);
  if(r.removed_duplicate_faces > 0)
    warn(r, Mesh_read_warning_code::DUPLICATE_FACES_REMOVED,
         std::to_string(r.removed_duplicate_faces) + " duplicate faces were removed");

  std::pair<std::size_t, std::size_t> conflict_edge(0, 0);
  const std::size_t orientation_conflicts =
      options.split_non_manifold ? 0 : count_orientation_conflicts(faces, conflict_edge);

  Orientation_record record;
  const std::vector<Point> points_before_split = points;
  PMP::orient_polygon_soup(points, faces, CGAL::parameters::visitor(Recording_orientation_visitor(&record)));
  r.reversed_faces = record.reversed;
  r.non_manifold_edges = record.non_manifold_edges.size();
  r.non_manifold_vertices = record.non_manifold_vertices.size();
  r.split_vertices = record.duplicated;

  auto file_id = [&](std::size_t soup_id) {
    return file_vertex_at.at(to_double_array(points_before_split[soup_id]));
  };
  auto line_of = [&](std::size_t file_vertex) -> std::size_t {
    return file_vertex < point_lines.size() ? point_lines[file_vertex] : 0;
  };
  // "vertices 0 and 1 (lines 1 and 2)" or "vertices 0 and 1".
  auto edge_label = [&](std::size_t i, std::size_t j) {
    std::size_t a = file_id(i), b = file_id(j);
    if(a > b)
      std::swap(a, b);
    std::string s = "vertices " + std::to_string(a) + " and " + std::to_string(b);
    if(line_of(a) > 0 && line_of(b) > 0)
      s += " (lines " + std::to_string(line_of(a)) + " and " + std::to_string(line_of(b)) + ")";
    return s;
  };
  if(record.duplicated > 0 && !options.split_non_manifold)
  {
    const std::string counts = "; " + std::to_string(r.non_manifold_edges) + " non-manifold edges and " +
                               std::to_string(r.non_manifold_vertices) + " non-manifold vertices in all";
    if(!record.non_manifold_edges.empty())
    {
      const auto& e = record.non_manifold_edges.front();
      set_error(r, path, Mesh_read_status::NON_MANIFOLD,
                "non-manifold: the edge between " + edge_label(e[0], e[1]) + " has " + std::to_string(e[2]) +
                " faces" + counts, line_of((std::min)(file_id(e[0]), file_id(e[1]))));
    }
    else if(orientation_conflicts > 0)
    {
      // The non-manifold vertices orient_polygon_soup() reports then come from cutting the
      // surface open: not named.
      set_error(r, path, Mesh_read_status::NON_ORIENTABLE,
                "non-orientable: the faces cannot be oriented consistently (a Moebius strip or a "
                "surface containing one); orienting them conflicts at the edge between " +
                edge_label(conflict_edge.first, conflict_edge.second) + " (" + std::to_string(orientation_conflicts) +
                " conflicting edges)", line_of((std::min)(file_id(conflict_edge.first), file_id(conflict_edge.second))));
    }
    else if(!record.non_manifold_vertices.empty())
    {
      const auto& v = record.non_manifold_vertices.front();
      set_error(r, path, Mesh_read_status::NON_MANIFOLD,
                "non-manifold: " + vertex_label(file_id(v.first), point_lines) + " joins " +
                std::to_string(v.second) + " separate fans of faces" + counts, line_of(file_id(v.first)));
    }
    else
      set_error(r, path, Mesh_read_status::NON_MANIFOLD,
                "non-manifold: orienting the faces had to cut the surface apart" + counts);
    return false;
  }
  if(!internal::is_polygon_mesh_soup(faces))
  {
    set_error(r, path, Mesh_read_status::NON_MANIFOLD,
              "non-manifold: the faces do not form a manifold polygon mesh even after repair");
    return false;
  }
  if(r.reversed_faces > 0)
    warn(r, Mesh_read_warning_code::ORIENTATION_REPAIRED,
         std::to_string(r.reversed_faces) + " faces were reversed to orient the mesh consistently");
  if(r.split_vertices > 0)
    warn(r, Mesh_read_warning_code::NON_MANIFOLD_SPLIT,
         std::to_string(r.non_manifold_edges) + " non-manifold edges and " +
         std::to_string(r.non_manifold_vertices) + " non-manifold vertices were cut apart by adding " +
         std::to_string(r.split_vertices) + " vertex copies");

  r.file_vertex_index.clear();
  for(const Point& p : points)
    r.file_vertex_index.push_back(file_vertex_at.at(to_double_array(p)));
  return true;
}

} // namespace internal

/// \ingroup PkgFlowRepRef
/// Reads an OBJ, OFF or PLY polygon mesh (chosen by the extension, case-insensitive) into
/// `mesh`, keeping quads and n-gons as they are.
///
/// Steps: the file is read as a polygon soup (own strict parser for ASCII OBJ and OFF, giving
/// line numbers, and for binary OFF; CGAL's reader for PLY); a file with more than
/// `options.max_faces` faces is rejected (`TOO_MANY_FACES`); with `options.repair`, the
/// coincident vertices of degenerate faces are welded and the faces that collapse removed
/// (`options.weld_tolerance`), unless that changes more than `options.max_weld_changed_fraction`
/// of the faces (`DEGENERATE_FACE`); coordinates, face indices and face shapes are validated;
/// vertices used by no face are dropped. If the soup is a valid polygon
/// mesh (the test of `is_polygon_soup_a_polygon_mesh()`) and has no duplicate vertices, the mesh is built
/// directly. Otherwise, if `options.repair`, duplicate vertices and faces are merged and
/// `orient_polygon_soup()` orients the faces; a non-manifold edge or vertex (`NON_MANIFOLD`) or a
/// non-orientable surface (`NON_ORIENTABLE`) is rejected, unless `options.split_non_manifold`
/// accepts the cuts that make it a manifold oriented mesh; the result is checked again, and if
/// it still is no polygon mesh, the file is rejected. Last, a mesh without any quad is rejected
/// (`NO_QUADS`) unless `options.require_quads` is off. What was changed is in the result
/// (`repaired`, `vertex_ids_match_file`, `file_vertex_index`, `warnings`).
///
/// \tparam PolygonMesh a model of `MutableFaceGraph`, default constructible and move
///         assignable, with an internal `vertex_point` property, e.g.
///         `CGAL::Surface_mesh<CGAL::Epick::Point_3>`.
/// \param path the file to read
/// \param mesh receives the mesh; it is replaced (emptied first), and empty on failure
/// \param options the repair policy
/// \return the status (`ok()`), an error message and the repair report. No exception is
///         thrown for bad input (only `std::bad_alloc` when a valid mesh does not fit in memory).
template <typename PolygonMesh>
Mesh_read_result read_mesh(const std::string& path, PolygonMesh& mesh,
                           const Mesh_read_options& options = Mesh_read_options())
{
  typedef typename boost::property_map<PolygonMesh, CGAL::vertex_point_t>::type Vertex_point_map;
  typedef typename boost::property_traits<Vertex_point_map>::value_type Point;

  mesh = PolygonMesh();
  Mesh_read_result r;

  std::error_code ec;
  const std::filesystem::path fs_path(path);
  if(!std::filesystem::exists(fs_path, ec))
    return internal::set_error(r, path, Mesh_read_status::FILE_NOT_FOUND, "no such file");
  if(std::filesystem::is_directory(fs_path, ec))
    return internal::set_error(r, path, Mesh_read_status::FILE_UNREADABLE, "is a directory, not a file");
  {
    std::ifstream probe(path, std::ios::binary);
    if(!probe)
      return internal::set_error(r, path, Mesh_read_status::FILE_UNREADABLE, "cannot be opened for reading");
  }

  const std::string ext = internal::lower_extension(path);
  if(ext != "obj" && ext != "off" && ext != "ply")
    return internal::set_error(r, path, Mesh_read_status::UNKNOWN_FORMAT,
                               (ext.empty() ? std::string("no file extension") : "unknown format '." + ext + "'") +
                               " (supported: .obj, .off, .ply)");
  r.format = ext;

  std::vector<Point> points;
  std::vector<std::vector<std::size_t> > faces;
  std::vector<std::size_t> point_lines, face_lines;
  try
  {
    if(!internal::read_soup(path, ext, points, faces, point_lines, face_lines, r))
      return r;
  }
  catch(const std::exception& e)  // e.g. a PLY header announcing more elements than fit in memory
  {
    return internal::set_error(r, path, Mesh_read_status::PARSE_ERROR, std::string("the reader failed: ") + e.what());
  }
  r.file_vertices = points.size();
  r.file_faces = faces.size();
  if(options.max_faces > 0 && faces.size() > options.max_faces)
    return internal::set_error(r, path, Mesh_read_status::TOO_MANY_FACES,
                               "the file has " + std::to_string(faces.size()) + " faces, more than the budget of " +
                               std::to_string(options.max_faces) + " faces");
  std::string weld_refusal;
  const bool welded_or_clean = internal::weld_soup(points, faces, face_lines, options, r, weld_refusal);
  if(!internal::validate_soup(points, faces, point_lines, face_lines, options, path, r))
  {
    r.message += weld_refusal;  // why the weld did not repair it, if it tried
    return r;
  }
  if(!welded_or_clean)  // cannot happen: the weld refuses only faces the validation rejects
    return internal::set_error(r, path, Mesh_read_status::DEGENERATE_FACE, "degenerate faces" + weld_refusal);

  internal::remove_isolated_vertices(points, faces, r);

  namespace PMP = CGAL::Polygon_mesh_processing;
  const bool merge = options.repair && options.merge_duplicate_vertices && internal::has_duplicate_points(points);
  const bool welded = r.welded_vertices > 0 || r.removed_collapsed_faces > 0;
  if(merge || welded || !internal::is_polygon_mesh_soup(faces))
  {
    if(!options.repair)
      return internal::set_error(r, path, Mesh_read_status::NON_MANIFOLD,
                                 "non-manifold: the faces do not form a manifold, consistently oriented polygon "
                                 "mesh, and repair is disabled");
    if(!internal::repair_soup(points, faces, merge, point_lines, options, path, r))
      return r;
  }

  std::size_t quads = 0;
  for(const std::vector<std::size_t>& face : faces)
    quads += face.size() == 4 ? 1 : 0;
  const std::string no_quads = "the mesh has no quads (" + std::to_string(faces.size()) + " faces, none with 4 vertices)";
  if(quads == 0 && options.require_quads)
    return internal::set_error(r, path, Mesh_read_status::NO_QUADS,
                               no_quads + ": FlowRep needs a quad-dominant mesh whose edges follow the principal "
                               "curvature directions (a curvature-aligned quad mesh)");

  PolygonMesh built;
  PMP::polygon_soup_to_polygon_mesh(points, faces, built);
  mesh = std::move(built);

  r.repaired = r.removed_isolated_vertices > 0 || r.merged_vertices > 0 || r.removed_duplicate_faces > 0 ||
               r.reversed_faces > 0 || r.split_vertices > 0 || welded;
  r.vertex_ids_match_file = r.file_vertex_index.size() == r.file_vertices;
  for(std::size_t i = 0; r.vertex_ids_match_file && i < r.file_vertex_index.size(); ++i)
    r.vertex_ids_match_file = r.file_vertex_index[i] == i;

  if(quads == 0)
    internal::warn(r, Mesh_read_warning_code::NO_QUADS, no_quads + ": FlowRep expects a quad-dominant mesh; continuing");
  return r;
}

/// \ingroup PkgFlowRepRef
/// Options of `write_mesh()`.
struct Mesh_write_options
{
  /// Type `int`, default `17`: significant digits of ASCII coordinates (17 round-trips doubles exactly).
  int stream_precision = 17;
  /// Type `bool`, default `false`: write binary PLY instead of ASCII PLY (`.ply` only).
  bool binary_ply = false;
};

/// \ingroup PkgFlowRepRef
/// Writes `mesh` as OBJ, OFF or PLY (by the extension, case-insensitive), keeping n-gons,
/// with `stream_precision(17)` so that `read_mesh()` gets the same coordinates back.
/// \return `false` for an unknown extension or when the file cannot be written.
template <typename PolygonMesh>
bool write_mesh(const std::string& path, const PolygonMesh& mesh,
                const Mesh_write_options& options = Mesh_write_options())
{
  const std::string ext = internal::lower_extension(path);
  const auto np = CGAL::parameters::stream_precision(options.stream_precision);
  if(ext == "obj" || ext == "off")
  {
    std::ofstream out(path);
    if(!out)
      return false;
    const bool ok = (ext == "obj") ? CGAL::IO::write_OBJ(out, mesh, np) : CGAL::IO::write_OFF(out, mesh, np);
    out.close();
    return ok && !out.fail();
  }
  if(ext == "ply")
  {
    std::ofstream out(path, std::ios::binary);
    if(!out)
      return false;
    const bool ok = CGAL::IO::write_PLY(out, mesh, np.use_binary_mode(options.binary_ply));
    out.close();
    return ok && !out.fail();
  }
  return false;
}

} // namespace FlowRep
} // namespace CGAL

#endif // CGAL_FLOWREP_IO_READ_MESH_H
