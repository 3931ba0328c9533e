// SPDX-License-Identifier: GPL-3.0-or-later
// Copyright (c) 2026 The FlowRep developers.
#ifndef CGAL_FLOWREP_IO_READ_MESH_H
#define CGAL_FLOWREP_IO_READ_MESH_H

/// \file read_mesh.h
/// \ingroup PkgFlowRepRef
/// Reading and validating the input polygon mesh (pipeline stage 0), and writing
/// a mesh losslessly. The statuses, warnings, options and result are in
/// IO/Mesh_read_result.h, the repair of the soup in internal/soup_repair.h.
///
/// Error reporting: `read_mesh()` never throws for bad input and never crashes; it returns a
/// `Mesh_read_result` whose `status` names the cause (one `Mesh_read_status` per cause) and
/// whose `message` says what and where (with the 1-based line for OBJ and OFF files).
/// On failure the mesh is empty; a half-read mesh is never returned.

#include <CGAL/FlowRep/IO/Mesh_read_result.h>
#include <CGAL/FlowRep/internal/ascii_mesh_parser.h>
#include <CGAL/FlowRep/internal/ply_prescan.h>
#include <CGAL/FlowRep/internal/soup_repair.h>
#include <CGAL/FlowRep/internal/soup_topology.h>
#include <CGAL/FlowRep/internal/soup_weld.h>

#include <CGAL/IO/OFF.h>
#include <CGAL/IO/PLY.h>
#include <CGAL/Kernel_traits.h>
#include <CGAL/boost/graph/IO/polygon_mesh_io.h>
#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>
#include <CGAL/boost/graph/iterator.h>
#include <CGAL/boost/graph/properties.h>

#include <boost/graph/graph_traits.hpp>

#include <array>
#include <cctype>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <exception>
#include <filesystem>
#include <fstream>
#include <string>
#include <system_error>
#include <utility>
#include <vector>

namespace CGAL {
namespace FlowRep {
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
