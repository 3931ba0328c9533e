// SPDX-License-Identifier: GPL-3.0-or-later
// Copyright (c) 2026 The FlowRep developers.
#ifndef CGAL_FLOWREP_IO_MESH_SUMMARY_H
#define CGAL_FLOWREP_IO_MESH_SUMMARY_H

/// \file mesh_summary.h
/// \ingroup PkgFlowRepRef
/// Counts that describe an input mesh (printed by `flowrep` and written to the
/// `input` object of `network.json`, doc/json_schema.md).

#include <CGAL/FlowRep/Mesh_context.h>

#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/iterator.h>

#include <boost/graph/graph_traits.hpp>

#include <cstddef>
#include <map>
#include <set>

namespace CGAL {
namespace FlowRep {

/// \ingroup PkgFlowRepRef
/// Size and structure of a polygon mesh.
struct Mesh_summary
{
  std::size_t vertices = 0;            ///< number of vertices
  std::size_t edges = 0;               ///< number of edges
  std::size_t faces = 0;               ///< number of faces
  std::map<std::size_t, std::size_t> faces_by_degree;  ///< face degree (3, 4, ...) -> number of faces
  std::size_t boundary_edges = 0;      ///< edges with one incident face
  std::size_t boundary_loops = 0;      ///< cycles of border halfedges (holes / open boundaries)
  std::size_t irregular_vertices = 0;  ///< interior valence != 4 or boundary valence != 3 (§6.1.2)
  double mean_edge_length = 0;         ///< mean edge length h, in model units
  double bbox_diagonal = 0;            ///< bounding-box diagonal, in model units

  /// Number of faces of degree `d` (0 if none).
  std::size_t faces_of_degree(std::size_t d) const
  {
    const auto it = faces_by_degree.find(d);
    return it == faces_by_degree.end() ? 0 : it->second;
  }
};

/// \ingroup PkgFlowRepRef
/// Summarises the mesh of `context` (valence, regularity and mean edge length come from it).
template <class PolygonMesh, class VertexPointMap, class GeomTraits>
Mesh_summary summarize_mesh(const Mesh_context<PolygonMesh, VertexPointMap, GeomTraits>& context)
{
  using GT = boost::graph_traits<PolygonMesh>;
  const PolygonMesh& pm = context.mesh();
  Mesh_summary s;
  s.vertices = static_cast<std::size_t>(num_vertices(pm));
  s.edges = static_cast<std::size_t>(num_edges(pm));
  s.faces = static_cast<std::size_t>(num_faces(pm));
  for(typename GT::face_descriptor f : faces(pm))
  {
    std::size_t d = 0;
    for(typename GT::halfedge_descriptor h : CGAL::halfedges_around_face(halfedge(f, pm), pm))
    {
      (void)h;
      ++d;
    }
    ++s.faces_by_degree[d];
  }
  for(typename GT::vertex_descriptor v : vertices(pm))
    if(!context.is_regular(v))
      ++s.irregular_vertices;
  std::set<typename GT::halfedge_descriptor> visited;
  for(typename GT::halfedge_descriptor h : halfedges(pm))
  {
    if(!CGAL::is_border(h, pm))
      continue;
    ++s.boundary_edges;
    if(!visited.insert(h).second)
      continue;
    ++s.boundary_loops;
    for(typename GT::halfedge_descriptor g : CGAL::halfedges_around_face(h, pm))
      visited.insert(g);
  }
  s.mean_edge_length = CGAL::to_double(context.mean_edge_length());
  s.bbox_diagonal = CGAL::to_double(context.bbox_diagonal());
  return s;
}

/// \ingroup PkgFlowRepRef
/// Summarises `pm` (builds a temporary `Mesh_context`).
template <class PolygonMesh>
Mesh_summary summarize_mesh(const PolygonMesh& pm)
{
  return summarize_mesh(Mesh_context<PolygonMesh>(pm));
}

} // namespace FlowRep
} // namespace CGAL

#endif // CGAL_FLOWREP_IO_MESH_SUMMARY_H
