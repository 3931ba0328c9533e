// SPDX-License-Identifier: GPL-3.0-or-later
// Copyright (c) 2026 The FlowRep developers.
#ifndef CGAL_FLOWREP_INTERNAL_SOUP_REPAIR_H
#define CGAL_FLOWREP_INTERNAL_SOUP_REPAIR_H

/// \file soup_repair.h
/// The repair of the polygon soup `CGAL::FlowRep::read_mesh()` has read and validated
/// (doc/design_decisions.md, "Mesh input"): the weld of coincident vertices and the
/// removal of the faces that collapse (internal/soup_weld.h), the removal of isolated
/// vertices, and CGAL's merge of duplicate vertices and faces, orientation and split of
/// non-manifold simplices, each traced back to the file's vertices and reported in the
/// `Mesh_read_result`. Not part of the API.

#include <CGAL/FlowRep/IO/Mesh_read_result.h>
#include <CGAL/FlowRep/internal/soup_topology.h>
#include <CGAL/FlowRep/internal/soup_weld.h>

#include <CGAL/Polygon_mesh_processing/orient_polygon_soup.h>
#include <CGAL/Polygon_mesh_processing/repair_polygon_soup.h>

#include <algorithm>
#include <array>
#include <cstddef>
#include <map>
#include <string>
#include <utility>
#include <vector>

namespace CGAL {
namespace FlowRep {
namespace internal {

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
} // namespace FlowRep
} // namespace CGAL

#endif // CGAL_FLOWREP_INTERNAL_SOUP_REPAIR_H
