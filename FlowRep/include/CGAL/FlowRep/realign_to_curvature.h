// SPDX-License-Identifier: GPL-3.0-or-later
// Copyright (c) 2026 The FlowRep developers.
#ifndef CGAL_FLOWREP_REALIGN_TO_CURVATURE_H
#define CGAL_FLOWREP_REALIGN_TO_CURVATURE_H

/// \file realign_to_curvature.h
/// \ingroup PkgFlowRepRef
/// Stage 1b (thesis §9.4.1, doc/design_decisions.md, "Regularization and
/// re-alignment"): optional curvature re-alignment of the mesh vertices, so that
/// face angles approach 90° or 180°.

#include <CGAL/FlowRep/internal/surface_projection.h>

#include <CGAL/Kernel/global_functions.h>
#include <CGAL/Kernel_traits.h>
#include <CGAL/Origin.h>
#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/iterator.h>
#include <CGAL/boost/graph/named_params_helper.h>
#include <CGAL/boost/graph/properties.h>

#include <boost/property_map/property_map.hpp>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <stdexcept>
#include <vector>

namespace CGAL {
namespace FlowRep {

/*!
  \ingroup PkgFlowRepRef
  Options of `realign_to_curvature()`.
*/
struct Realignment_options
{
  /// Step λ scaling ω (Eq. 9.2) per face and iteration (doc/design_decisions.md,
  /// "Regularization and re-alignment"). Dimensionless, default 0.1, useful
  /// range (0, 0.5].
  double step = 0.1;
  /// Maximum number of sweeps over the vertices. Default 100.
  unsigned int max_iterations = 100;
  /// Stop when no vertex moved more than `tolerance` × h in a sweep
  /// (h: mean edge length of the input). Dimensionless, default 1e-4.
  double tolerance = 1e-4;
  /// Vertices with more incident edges than this stay fixed (§9.4.1: "valence 4 or less").
  /// Default 4.
  std::size_t max_valence = 4;
  /// Also keep mesh-border vertices fixed (they are trim vertices; moving them
  /// would pull the boundary off its line). Default `true`.
  bool fix_border = true;
  /// Only faces with exactly this many vertices contribute (default 4: quads;
  /// a triangle's or pentagon's angles have no 90° / 180° target). 0 = all faces.
  std::size_t face_degree = 4;
};

/*!
  \ingroup PkgFlowRepRef
  What `realign_to_curvature()` did.
*/
struct Realignment_result
{
  unsigned int iterations = 0;     ///< sweeps performed
  bool converged = false;          ///< the last sweep moved no vertex more than `tolerance` × h
  std::size_t movable_vertices = 0; ///< vertices that were allowed to move
  double last_max_displacement = 0; ///< largest move of the last sweep, model units
  double max_total_displacement = 0; ///< largest distance of a vertex from its input position, model units
};

namespace internal {

// Angle at b in the corner (a, b, c), radians.
template <class Point_3>
double corner_angle(const Point_3& a, const Point_3& b, const Point_3& c)
{
  const auto u = a - b, w = c - b;
  const double lu = std::sqrt(CGAL::to_double(u.squared_length()));
  const double lw = std::sqrt(CGAL::to_double(w.squared_length()));
  if(lu <= 0 || lw <= 0)
    return 0.5 * std::acos(-1.0);
  const double cs = std::max(-1.0, std::min(1.0, CGAL::to_double(u * w) / (lu * lw)));
  return std::acos(cs);
}

} // namespace internal

/*!
  \ingroup PkgFlowRepRef

  Curvature re-alignment (thesis §9.4.1). For each movable vertex v and each
  incident face f (with `face_degree` vertices), α is the angle of f at v and
  ω = α − 90° if α < 135°, else α − 180° (Eq. 9.1), in radians
  (doc/design_decisions.md, "Regularization and re-alignment"); v moves by
  λ ω (v − center(f)) (Eq. 9.2; center = vertex centroid of f), the faces of v being
  processed one after the other (Gauss–Seidel). After all faces of v, v is
  projected to the closest point of the *input* surface (AABB tree on a
  triangulated copy taken before the first move). Vertices of valence >
  `max_valence`, the vertices in `fixed_vertices` (trim vertices) and, by
  default, border vertices never move.

  Positions are written through `vpm`, so anything computed from them before
  (a `Mesh_context`, curvatures) must be recomputed afterwards.

  \tparam PolygonMesh a model of `FaceListGraph`.
  \tparam VertexRange a range of vertex descriptors.
  \tparam VertexPointMap a readable and writable property map from vertices to points.
  \throws std::invalid_argument if `options.step` is not positive or `options.tolerance` is negative.
*/
template <class PolygonMesh, class VertexRange, class VertexPointMap>
Realignment_result realign_to_curvature(PolygonMesh& pm,
                                        const VertexRange& fixed_vertices,
                                        VertexPointMap vpm,
                                        const Realignment_options& options = Realignment_options())
{
  using GTr = boost::graph_traits<PolygonMesh>;
  using vertex_descriptor = typename GTr::vertex_descriptor;
  using halfedge_descriptor = typename GTr::halfedge_descriptor;
  using Point_3 = typename boost::property_traits<VertexPointMap>::value_type;
  using K = typename CGAL::Kernel_traits<Point_3>::Kernel;
  using Vector_3 = typename K::Vector_3;

  if(!(options.step > 0) || !(options.tolerance >= 0))
    throw std::invalid_argument("realign_to_curvature: step must be > 0 and tolerance >= 0");

  Realignment_result result;
  if(faces(pm).empty())
    return result;
  const auto vim = CGAL::get_initialized_vertex_index_map(pm);
  const std::size_t nv = static_cast<std::size_t>(num_vertices(pm));
  std::vector<char> fixed(nv, 0);
  for(vertex_descriptor v : fixed_vertices)
    fixed[get(vim, v)] = 1;

  double total = 0;
  std::size_t ne = 0;
  for(auto e : edges(pm)) {
    const halfedge_descriptor h = halfedge(e, pm);
    total += std::sqrt(CGAL::to_double(CGAL::squared_distance(get(vpm, source(h, pm)), get(vpm, target(h, pm)))));
    ++ne;
  }
  const double h_mean = ne == 0 ? 0.0 : total / double(ne);

  std::vector<vertex_descriptor> movable;
  std::vector<Point_3> original(nv);
  for(vertex_descriptor v : vertices(pm)) {
    original[get(vim, v)] = get(vpm, v);
    if(fixed[get(vim, v)] || halfedge(v, pm) == GTr::null_halfedge())
      continue;
    std::size_t val = 0;
    bool border = false;
    for(halfedge_descriptor h : CGAL::halfedges_around_target(v, pm)) {
      ++val;
      border = border || CGAL::is_border_edge(h, pm);
    }
    if(val > options.max_valence || (border && options.fix_border))
      continue;
    movable.push_back(v);
  }
  result.movable_vertices = movable.size();
  if(movable.empty()) {
    result.converged = true;
    return result;
  }

  const internal::Surface_projector<K> surface(pm, vpm); // the input surface
  const double pi = std::acos(-1.0);
  for(unsigned int it = 0; it < options.max_iterations; ++it) {
    double max_move = 0;
    for(vertex_descriptor v : movable) {
      const Point_3 start = get(vpm, v);
      Point_3 p = start;
      for(halfedge_descriptor h : CGAL::halfedges_around_target(v, pm)) {
        if(CGAL::is_border(h, pm))
          continue;
        std::vector<Point_3> corners;
        for(halfedge_descriptor g : CGAL::halfedges_around_face(h, pm))
          corners.push_back(target(g, pm) == v ? p : get(vpm, target(g, pm)));
        const std::size_t deg = corners.size();
        if(deg < 3 || (options.face_degree != 0 && deg != options.face_degree))
          continue;
        // halfedges_around_face(h) starts at h, whose target is v: corners[0] is v.
        const double alpha = internal::corner_angle(corners[deg - 1], corners[0], corners[1]);
        const double omega = alpha < 0.75 * pi ? alpha - 0.5 * pi : alpha - pi; // Eq. 9.1, radians
        Vector_3 c(0, 0, 0);
        for(const Point_3& q : corners)
          c = c + (q - CGAL::ORIGIN);
        const Point_3 center = CGAL::ORIGIN + c / double(deg);
        p = p + options.step * omega * (p - center); // Eq. 9.2, scaled by λ
      }
      p = surface.project(p);
      put(vpm, v, p);
      max_move = std::max(max_move, std::sqrt(CGAL::to_double(CGAL::squared_distance(p, start))));
    }
    result.iterations = it + 1;
    result.last_max_displacement = max_move;
    if(max_move <= options.tolerance * h_mean) {
      result.converged = true;
      break;
    }
  }
  for(vertex_descriptor v : movable)
    result.max_total_displacement =
        std::max(result.max_total_displacement,
                 std::sqrt(CGAL::to_double(CGAL::squared_distance(get(vpm, v), original[get(vim, v)]))));
  return result;
}

/// \ingroup PkgFlowRepRef
/// `realign_to_curvature()` with the mesh's internal vertex point map.
template <class PolygonMesh, class VertexRange>
Realignment_result realign_to_curvature(PolygonMesh& pm,
                                        const VertexRange& fixed_vertices,
                                        const Realignment_options& options = Realignment_options())
{
  return realign_to_curvature(pm, fixed_vertices, get(CGAL::vertex_point, pm), options);
}

} // namespace FlowRep
} // namespace CGAL

#endif // CGAL_FLOWREP_REALIGN_TO_CURVATURE_H
