// SPDX-License-Identifier: GPL-3.0-or-later
// Copyright (c) 2026 The FlowRep developers.
#ifndef CGAL_FLOWREP_INTERNAL_REMESH_CREASES_H
#define CGAL_FLOWREP_INTERNAL_REMESH_CREASES_H

// The crease constraints of remesh_curvature_aligned(): the edges of the trim
// curves that stage 1 would find on the input (detect_trim_curves(), §7.1.1),
// so that the remesh keeps what FlowRep calls a feature and nothing else
// (doc/design_decisions.md, "Remesh creases are the trim detector's").

#include <CGAL/FlowRep/Mesh_context.h>
#include <CGAL/FlowRep/detect_trim_curves.h>

#include <CGAL/AABB_segment_primitive.h>
#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/Polygon_mesh_processing/detect_features.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/iterator.h>

#include <cstddef>
#include <cstdint>
#include <utility>
#include <vector>

namespace CGAL {
namespace FlowRep {
namespace internal {

// The trim curves of the input as the remesher takes them: the edges of its
// crease and boundary trims, and of its ridge trims (snapped crest lines, whose
// paths need not run along the sharp edges they follow), as pairs of vertex
// indices. An index of the mesh the trims were detected on is the index of the
// same vertex in any mesh made from it by adding edges (its triangulation).
struct Remesh_trims
{
  std::vector<std::pair<std::uint32_t, std::uint32_t>> edges, ridge_edges;
};

// The rings of mark_trim_creases() around a trim: as far as the snapping of a
// crest line reaches (`Trim_curve_options::snap_corridor_rings`, 2).
constexpr std::size_t trim_crease_rings = 2;

// The edges of `curves`, trim curves of `pm`, as pairs of indices of `vim`.
template <class PolygonMesh, class VertexIndexMap>
Remesh_trims remesh_trims_of(const PolygonMesh& pm, const VertexIndexMap& vim,
                             const std::vector<Trim_curve<PolygonMesh>>& curves)
{
  Remesh_trims trims;
  for(const auto& curve : curves)
    for(auto h : curve.halfedges)
      (curve.source == Trim_source::RIDGE ? trims.ridge_edges : trims.edges)
          .emplace_back(std::uint32_t(get(vim, source(h, pm))), std::uint32_t(get(vim, target(h, pm))));
  return trims;
}

// The trims of `m` (detect_trim_curves() with `options`); with `curvatures`
// (the jet fit of `m` with `options.curvature`, one entry per vertex) the
// detector takes that fit instead of making its own.
template <class Point, class Curvatures>
Remesh_trims remesh_trims(const CGAL::Surface_mesh<Point>& m, const Trim_curve_options& options,
                          const Curvatures* curvatures)
{
  const Mesh_context<CGAL::Surface_mesh<Point>> ctx(m);
  return remesh_trims_of(m, CGAL::get_initialized_vertex_index_map(m),
                         curvatures != nullptr && options.ridges ? detect_trim_curves(ctx, *curvatures, options)
                                                                 : detect_trim_curves(ctx, options));
}

// Marks in `crease` the edges of `m` whose dihedral angle exceeds
// `sharp_angle_deg` (if below 180) and that are connected, through sharp edges,
// to a vertex of `seed`: a sharp feature that a trim passes is held along all
// its sharp edges, an isolated kink that no trim passes is not (doc/design_decisions.md,
// "Remesh creases are the trim detector's").
template <class Point, class CreaseMap>
void mark_sharp_edges_from(CGAL::Surface_mesh<Point>& m, const std::vector<char>& seed, double sharp_angle_deg,
                           CreaseMap crease)
{
  using Mesh = CGAL::Surface_mesh<Point>;
  using Vertex = typename Mesh::Vertex_index;
  if(!(sharp_angle_deg < 180))
    return;
  auto sharp = m.template add_property_map<typename Mesh::Edge_index, bool>("e:flowrep_remesh_sharp", false).first;
  CGAL::Polygon_mesh_processing::detect_sharp_edges(m, sharp_angle_deg, sharp);
  std::vector<char> reached(num_vertices(m), 0);
  std::vector<Vertex> stack;
  for(auto v : vertices(m))
    if(v.idx() < seed.size() && seed[v.idx()]) {
      reached[v.idx()] = 1;
      stack.push_back(v);
    }
  while(!stack.empty()) {
    const Vertex v = stack.back();
    stack.pop_back();
    for(auto h : CGAL::halfedges_around_source(v, m)) {
      if(!get(sharp, m.edge(h)))
        continue;
      put(crease, m.edge(h), true);
      if(!reached[m.target(h).idx()]) {
        reached[m.target(h).idx()] = 1;
        stack.push_back(m.target(h));
      }
    }
  }
  m.remove_property_map(sharp);
}

// Marks the creases of `trims` in `crease`: the edges of `m` between the vertex
// pairs of its crease and boundary trims (a pair that is no edge of `m` is
// ignored), and the sharp edges (`sharp_angle_deg`) connected to a vertex
// within `rings` vertex rings of a trim (mark_sharp_edges_from()): the whole
// of a crease the detector found in parts, and the sharp edges a ridge trim
// follows a row beside.
template <class Point, class CreaseMap>
void mark_trim_creases(CGAL::Surface_mesh<Point>& m, const Remesh_trims& trims, double sharp_angle_deg,
                       std::size_t rings, CreaseMap crease)
{
  using Mesh = CGAL::Surface_mesh<Point>;
  using Vertex = typename Mesh::Vertex_index;
  std::vector<char> near(num_vertices(m), 0);
  std::vector<Vertex> front;
  for(const auto* list : {&trims.edges, &trims.ridge_edges})
    for(const auto& [a, b] : *list) {
      if(list == &trims.edges) {
        const auto h = m.halfedge(Vertex(a), Vertex(b));
        if(h != Mesh::null_halfedge())
          put(crease, m.edge(h), true);
      }
      for(std::uint32_t v : {a, b})
        if(v < near.size() && !near[v]) {
          near[v] = 1;
          front.push_back(Vertex(v));
        }
    }
  for(std::size_t ring = 0; ring < rings; ++ring) {
    std::vector<Vertex> next;
    for(Vertex v : front)
      for(auto h : CGAL::halfedges_around_source(v, m))
        if(!near[m.target(h).idx()]) {
          near[m.target(h).idx()] = 1;
          next.push_back(m.target(h));
        }
    front = std::move(next);
  }
  mark_sharp_edges_from(m, near, sharp_angle_deg, crease);
}

// The creases of a decimation `m` of the mesh `trims` were detected on (its
// points `points`; "Curvature-aligned remeshing: sliver inputs"), whose
// collapses merge edges and move vertices along the creases: the sharp edges
// (`sharp_angle_deg`) connected to a vertex within `tolerance` of a trim edge
// (of any source) (mark_sharp_edges_from()).
template <class Point, class CreaseMap>
void mark_decimated_trim_creases(CGAL::Surface_mesh<Point>& m, const std::vector<Point>& points,
                                 const Remesh_trims& trims, double sharp_angle_deg, double tolerance,
                                 CreaseMap crease)
{
  using Kernel = typename CGAL::Kernel_traits<Point>::Kernel;
  using Segment = typename Kernel::Segment_3;
  using Primitive = CGAL::AABB_segment_primitive<Kernel, typename std::vector<Segment>::const_iterator>;
  using Tree = CGAL::AABB_tree<CGAL::AABB_traits<Kernel, Primitive>>;
  std::vector<Segment> segments;
  for(const auto* list : {&trims.edges, &trims.ridge_edges})
    for(const auto& [a, b] : *list)
      if(a < points.size() && b < points.size())
        segments.emplace_back(points[a], points[b]);
  if(segments.empty())
    return;
  Tree tree(segments.begin(), segments.end());
  tree.accelerate_distance_queries();
  std::vector<char> on_trim(num_vertices(m), 0);
  for(auto v : vertices(m))
    on_trim[v.idx()] = CGAL::squared_distance(tree.closest_point(m.point(v)), m.point(v)) <= tolerance * tolerance;
  mark_sharp_edges_from(m, on_trim, sharp_angle_deg, crease);
}

} // namespace internal
} // namespace FlowRep
} // namespace CGAL

#endif // CGAL_FLOWREP_INTERNAL_REMESH_CREASES_H
