// SPDX-License-Identifier: GPL-3.0-or-later
// Copyright (c) 2026 The FlowRep developers.
#ifndef CGAL_FLOWREP_EVALUATE_NETWORK_H
#define CGAL_FLOWREP_EVALUATE_NETWORK_H

/// \file evaluate_network.h
/// \ingroup PkgFlowRepRef
/// Reconstruction of the surface from a curve network (thesis §8.4,
/// doc/design_decisions.md, "Evaluation"): keep the network's vertices (and the
/// border) fixed, fair every other vertex with `Polygon_mesh_processing::fair`,
/// and measure how far the reconstruction is from the input surface in percent
/// of the bounding-box diagonal.

#include <CGAL/FlowRep/Curve_network.h>

#include <CGAL/AABB_face_graph_triangle_primitive.h>
#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/Polygon_mesh_processing/bbox.h>
#include <CGAL/Polygon_mesh_processing/fair.h>
#include <CGAL/Polygon_mesh_processing/triangulate_faces.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/iterator.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <exception>
#include <string>
#include <vector>

namespace CGAL {
namespace FlowRep {

/// \ingroup PkgFlowRepRef
/// Which vertices the reconstruction keeps at their input positions.
enum class Reconstruction_variant
{
  /// The network's vertices (and the border, see `Reconstruction_options::fix_border`):
  /// the surface interpolates the curves' positions only.
  POSITIONS,
  /// The network's vertices and their one-ring (edge neighbours in the input
  /// mesh): the ring pins the tangent plane along the curves, a stand-in for
  /// surfacing methods that infer normals along the curves (the thesis' [36]).
  POSITIONS_AND_NORMALS
};

/// \ingroup PkgFlowRepRef
/// The `network.json` name of a variant: `positions` or `positions_and_normals`.
inline const char* to_string(Reconstruction_variant v)
{
  return v == Reconstruction_variant::POSITIONS ? "positions" : "positions_and_normals";
}

/*!
  \ingroup PkgFlowRepRef
  Options of `reconstruct_from_network()` and `evaluate_network()`.
*/
struct Reconstruction_options
{
  /// Which vertices stay fixed. Default: `Reconstruction_variant::POSITIONS`
  /// (ignored by `evaluate_network()`, which runs both variants).
  Reconstruction_variant variant = Reconstruction_variant::POSITIONS;
  /// Keep the border vertices (open boundaries) fixed as well, as
  /// doc/design_decisions.md, "Evaluation" asks. Default: `true`.
  bool fix_border = true;
  /// Continuity of the faired surface, passed to `Polygon_mesh_processing::fair`
  /// as `fairing_continuity`: 0 (harmonic, C0), 1 (biharmonic, C1) or 2
  /// (triharmonic, C2). Unitless; default: 1 (biharmonic).
  unsigned int fairing_continuity = 1;
};

/*!
  \ingroup PkgFlowRepRef
  The outcome of one reconstruction. Distances are from every vertex of the
  reconstructed mesh (fixed vertices contribute 0) to the triangulated input
  surface, in percent of the input's bounding-box diagonal.
*/
struct Reconstruction_result
{
  bool success = false;            ///< `false`: not evaluable or fairing failed; see `message`
  std::string message;             ///< why it failed (empty on success)
  Reconstruction_variant variant = Reconstruction_variant::POSITIONS; ///< the variant run
  std::size_t fixed_vertices = 0;  ///< vertices kept at their input positions
  std::size_t faired_vertices = 0; ///< vertices moved by the fairing
  double rms_percent = 0;          ///< RMS distance over all vertices, % of the bbox diagonal
  double max_percent = 0;          ///< maximum distance, % of the bbox diagonal
  double rms_faired_percent = 0;   ///< RMS distance over the faired vertices only, % of the bbox diagonal
  double bbox_diagonal = 0;        ///< bounding-box diagonal of the input, model units
};

/// \ingroup PkgFlowRepRef
/// Both variants of `evaluate_network()`.
struct Network_evaluation
{
  Reconstruction_result positions;             ///< `Reconstruction_variant::POSITIONS`
  Reconstruction_result positions_and_normals; ///< `Reconstruction_variant::POSITIONS_AND_NORMALS`
};

/// \ingroup PkgFlowRepRef
/// The triangle mesh a reconstruction is computed on (and can be returned as).
template <class Point_3>
using Reconstruction_mesh = CGAL::Surface_mesh<Point_3>;

namespace internal {

// A triangulated copy of the network's mesh; vertex i of the copy is the
// vertex of context index i. Returns false (with `why`) if the copy fails.
template <class Network, class Point_3>
bool triangulated_copy(const Network& net, Reconstruction_mesh<Point_3>& tm, std::string& why)
{
  using Tri = Reconstruction_mesh<Point_3>;
  const auto& ctx = net.context();
  const auto& mesh = net.mesh();
  std::vector<Point_3> pts(ctx.number_of_vertices());
  for(auto v : vertices(mesh))
    pts[ctx.index(v)] = ctx.point(v);
  tm.clear();
  for(const Point_3& p : pts)
    tm.add_vertex(p);
  std::vector<typename Tri::Vertex_index> fv;
  for(auto f : faces(mesh)) {
    fv.clear();
    for(auto v : CGAL::vertices_around_face(halfedge(f, mesh), mesh))
      fv.push_back(typename Tri::Vertex_index(static_cast<typename Tri::size_type>(ctx.index(v))));
    if(tm.add_face(fv) == Tri::null_face()) {
      why = "the mesh could not be copied (non-manifold face)";
      return false;
    }
  }
  if(!CGAL::Polygon_mesh_processing::triangulate_faces(tm)) {
    why = "the mesh could not be triangulated";
    return false;
  }
  return true;
}

} // namespace internal

/*!
  \ingroup PkgFlowRepRef
  Reconstructs the surface from `net` (thesis §8.4, doc/design_decisions.md,
  "Evaluation") and measures its distance to the input.

  A triangulated copy of the mesh is made; the vertices chosen by
  `options.variant` (and the border vertices if `options.fix_border`) keep
  their positions, every other vertex is moved by
  `Polygon_mesh_processing::fair` (one linear solve over all free vertices;
  its result does not depend on their initial positions). The distance of each
  reconstructed vertex to the triangulated input (AABB tree) gives
  `rms_percent` and `max_percent`.

  Never throws for a bad network: the result has `success == false` and a
  `message` when nothing is fixed, when a connected set of free vertices touches
  no fixed vertex (a closed part of the mesh without curves: the fairing has no
  boundary condition there), when `options.fairing_continuity` > 2, when the copy or the solve fails, or when the
  solve yields non-finite positions. If no vertex is free the result is a
  success with zero error.

  \tparam Network a `Curve_network`.
  \param net the network; its mesh (through `net.context()`) is the input surface.
  \param options which vertices stay fixed and the fairing continuity.
  \param reconstruction if not null, receives the reconstructed triangle mesh
         (vertex i is the vertex of context index i).
*/
template <class Network>
Reconstruction_result
reconstruct_from_network(const Network& net, const Reconstruction_options& options = Reconstruction_options(),
                         Reconstruction_mesh<typename Network::Context::Point_3>* reconstruction = nullptr)
{
  using Point_3 = typename Network::Context::Point_3;
  using Tri = Reconstruction_mesh<Point_3>;
  using K = typename CGAL::Kernel_traits<Point_3>::Kernel;
  using TV = typename Tri::Vertex_index;
  namespace PMP = CGAL::Polygon_mesh_processing;

  Reconstruction_result r;
  r.variant = options.variant;
  const auto& ctx = net.context();
  const auto& mesh = net.mesh();
  const std::size_t nv = ctx.number_of_vertices();

  if(options.fairing_continuity > 2) {
    r.message = "fairing_continuity must be 0, 1 or 2";
    return r;
  }
  try {
    Tri tm;
    if(!internal::triangulated_copy(net, tm, r.message))
      return r;
    const Tri input = tm; // the reference surface

    // The fixed set (doc/design_decisions.md, "Evaluation").
    std::vector<char> fixed(nv, 0);
    for(std::size_t id : net.curve_ids())
      for(auto v : net.curve(id).vertices)
        fixed[ctx.index(v)] = 1;
    if(options.variant == Reconstruction_variant::POSITIONS_AND_NORMALS) {
      const std::vector<char> on_network = fixed;
      for(auto v : vertices(mesh))
        if(on_network[ctx.index(v)])
          for(auto w : CGAL::vertices_around_target(halfedge(v, mesh), mesh))
            fixed[ctx.index(w)] = 1;
    }
    if(options.fix_border)
      for(auto v : vertices(mesh))
        if(ctx.is_border(v))
          fixed[ctx.index(v)] = 1;

    std::vector<TV> free_vertices;
    for(std::size_t i = 0; i < nv; ++i)
      if(!fixed[i])
        free_vertices.push_back(TV(static_cast<typename Tri::size_type>(i)));
    r.faired_vertices = free_vertices.size();
    r.fixed_vertices = nv - free_vertices.size();
    if(r.fixed_vertices == 0) {
      r.message = "not evaluable: no vertex is fixed (the network has no curve and the mesh no border)";
      return r;
    }

    // Every connected set of free vertices needs a fixed neighbour, or the
    // fairing system is singular there (PMP::fair does not always detect it).
    std::vector<char> seen(nv, 0);
    std::vector<TV> stack;
    for(TV s : free_vertices) {
      if(seen[std::size_t(s)])
        continue;
      bool touches_fixed = false;
      std::size_t size = 0;
      stack.assign(1, s);
      seen[std::size_t(s)] = 1;
      while(!stack.empty()) {
        TV v = stack.back();
        stack.pop_back();
        ++size;
        for(TV w : CGAL::vertices_around_target(tm.halfedge(v), tm)) {
          if(fixed[std::size_t(w)])
            touches_fixed = true;
          else if(!seen[std::size_t(w)]) {
            seen[std::size_t(w)] = 1;
            stack.push_back(w);
          }
        }
      }
      if(!touches_fixed) {
        r.message = "not evaluable: " + std::to_string(size) +
                    " connected free vertices touch no fixed vertex (a closed part of the mesh without curves)";
        return r;
      }
    }

    if(!free_vertices.empty()) {
      if(!PMP::fair(tm, free_vertices, CGAL::parameters::fairing_continuity(options.fairing_continuity))) {
        r.message = "fairing failed (the linear system could not be solved)";
        return r;
      }
      for(TV v : free_vertices) {
        const Point_3& p = tm.point(v);
        if(!(std::isfinite(CGAL::to_double(p.x())) && std::isfinite(CGAL::to_double(p.y())) &&
             std::isfinite(CGAL::to_double(p.z())))) {
          r.message = "fairing failed (non-finite positions)";
          return r;
        }
      }
    }

    // Distances to the input surface.
    using Primitive = CGAL::AABB_face_graph_triangle_primitive<Tri>;
    using Tree = CGAL::AABB_tree<CGAL::AABB_traits<K, Primitive>>;
    Tree tree(faces(input).first, faces(input).second, input);
    tree.accelerate_distance_queries();
    const CGAL::Bbox_3 box = PMP::bbox(input);
    r.bbox_diagonal = std::sqrt(CGAL::square(box.xmax() - box.xmin()) + CGAL::square(box.ymax() - box.ymin()) +
                                CGAL::square(box.zmax() - box.zmin()));
    double sum_all = 0, sum_free = 0, max_d = 0;
    for(TV v : tm.vertices()) {
      const double d2 = fixed[std::size_t(v)] ? 0.0 : CGAL::to_double(tree.squared_distance(tm.point(v)));
      sum_all += d2;
      if(!fixed[std::size_t(v)])
        sum_free += d2;
      max_d = (std::max)(max_d, std::sqrt(d2));
    }
    const double scale = r.bbox_diagonal > 0 ? 100.0 / r.bbox_diagonal : 0.0;
    r.rms_percent = nv > 0 ? std::sqrt(sum_all / double(nv)) * scale : 0.0;
    r.rms_faired_percent = free_vertices.empty() ? 0.0 : std::sqrt(sum_free / double(free_vertices.size())) * scale;
    r.max_percent = max_d * scale;
    r.success = true;
    if(reconstruction != nullptr)
      *reconstruction = std::move(tm);
  } catch(const std::exception& e) {
    r.success = false;
    r.message = std::string("reconstruction failed: ") + e.what();
  }
  return r;
}

/*!
  \ingroup PkgFlowRepRef
  Runs `reconstruct_from_network()` for both variants (`options.variant` is
  ignored). Never throws for a bad network; see the two results' `success`.
  \tparam Network a `Curve_network`.
  \param net the network; its mesh is the input surface.
  \param options border handling and fairing continuity.
*/
template <class Network>
Network_evaluation evaluate_network(const Network& net,
                                    const Reconstruction_options& options = Reconstruction_options())
{
  Network_evaluation e;
  Reconstruction_options o = options;
  o.variant = Reconstruction_variant::POSITIONS;
  e.positions = reconstruct_from_network(net, o);
  o.variant = Reconstruction_variant::POSITIONS_AND_NORMALS;
  e.positions_and_normals = reconstruct_from_network(net, o);
  return e;
}

} // namespace FlowRep
} // namespace CGAL

#endif // CGAL_FLOWREP_EVALUATE_NETWORK_H
