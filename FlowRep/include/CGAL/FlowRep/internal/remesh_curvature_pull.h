// SPDX-License-Identifier: GPL-3.0-or-later
// Copyright (c) 2026 The FlowRep developers.
#ifndef CGAL_FLOWREP_INTERNAL_REMESH_CURVATURE_PULL_H
#define CGAL_FLOWREP_INTERNAL_REMESH_CURVATURE_PULL_H

// The release of the curvature pull of remesh_curvature_aligned() where a
// vertex's one-ring is flat beside a curvature sharper than the lattice
// (option `flat_one_ring_release`; doc/design_decisions.md, "No curvature pull
// where the one-ring is flat"). The pull itself: remesh_preparation.h,
// make_finest_level().

#include <CGAL/FlowRep/internal/instant_field_math.h>

#include <CGAL/boost/graph/iterator.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <utility>
#include <vector>

namespace CGAL {
namespace FlowRep {
namespace internal {

// The point of vertex `v` of `m` as an Eigen vector.
template <class Mesh>
Eigen_vec3 point_vec3(const Mesh& m, typename Mesh::Vertex_index v)
{
  const auto& p = m.point(v);
  return Eigen_vec3(p.x(), p.y(), p.z());
}

// Mean length of the edges of vertex `v` of the working mesh `m` (0 for an isolated vertex).
template <class Mesh>
double mean_edge_length_at(const Mesh& m, typename Mesh::Vertex_index v)
{
  double length = 0;
  std::size_t edges = 0;
  for(auto h : CGAL::halfedges_around_target(v, m)) {
    length += (point_vec3(m, source(h, m)) - point_vec3(m, v)).norm();
    ++edges;
  }
  return edges == 0 ? 0.0 : length / double(edges);
}

// Whether vertex `v` of `m` ends a crease edge (`is_crease`, by edge index).
template <class Mesh>
bool on_crease(const Mesh& m, const std::vector<char>& is_crease, typename Mesh::Vertex_index v)
{
  for(auto h : CGAL::halfedges_around_target(v, m))
    if(is_crease[m.edge(h).idx()])
      return true;
  return false;
}

// The vertices whose curvature fit (over `rings` rings, then smoothed over
// `passes` more) may reach a curvature sharper than the lattice follows: a
// vertex off the creases `is_crease` (by edge index) whose own fit has a
// principal curvature κ with κ ℓ >= 0.4 (ℓ its mean edge length; a curvature
// radius below 2.5 working edges, 2 lattice spacings: a bevel's ring), and
// every vertex within rings + passes rings of one, not across creases. A crease
// vertex is no seed: its fit straddles the crease, whose turn the lattice
// follows as a constraint (doc/design_decisions.md, "No curvature pull where
// the one-ring is flat").
template <class Mesh, class Curvatures>
std::vector<char> near_sub_lattice_curvature(const Mesh& m, const std::vector<char>& is_crease,
                                             const Curvatures& curvatures, std::size_t rings)
{
  std::vector<char> near(num_vertices(m), 0);
  for(auto v : vertices(m)) {
    if(!curvatures.is_valid(v) || on_crease(m, is_crease, v))
      continue;
    const double kappa = (std::max)(std::abs(double(curvatures.k1(v))), std::abs(double(curvatures.k2(v))));
    near[v.idx()] = kappa * mean_edge_length_at(m, v) >= 0.4;
  }
  for(std::size_t r = 0; r < rings; ++r) {
    std::vector<char> grown = near;
    for(auto e : edges(m)) {
      if(is_crease[e.idx()])
        continue;
      const std::size_t a = source(halfedge(e, m), m).idx(), b = target(halfedge(e, m), m).idx();
      grown[a] |= near[b];
      grown[b] |= near[a];
    }
    near = std::move(grown);
  }
  return near;
}

// The share of the curvature pull that vertex `v` of the working mesh keeps (same
// section): min(1, θ / (κ ℓ / 2)), θ the largest angle between the normal `n` of
// `v` and its faces' normals, ℓ its mean edge length, κ its largest smoothed
// principal curvature (`smoothed_curvature_pull()`'s `curvature`). On a smooth
// surface a face normal is about κ ℓ / 2 off the vertex normal (share 1); a
// vertex whose faces are coplanar got its curvature from the fit's farther rings
// (a flat cap beside a bevel) and keeps none: the smoothing decides there.
template <class Mesh>
double one_ring_pull_share(const Mesh& m, typename Mesh::Vertex_index v, const Eigen_vec3& n, double kappa)
{
  if(!(kappa > 0))
    return 1.0;
  double theta = 0;
  const Eigen_vec3 p = point_vec3(m, v);
  for(auto h : CGAL::halfedges_around_target(v, m)) {
    if(m.is_border(h))
      continue;
    const Eigen_vec3 a = point_vec3(m, source(h, m)), b = point_vec3(m, target(m.next(h), m));
    const Eigen_vec3 fn = (p - a).cross(b - p); // the face a, v, b
    if(fn.squaredNorm() > 0)
      theta = (std::max)(theta, std::acos(std::clamp(fn.normalized().dot(n), -1.0, 1.0)));
  }
  const double length = mean_edge_length_at(m, v);
  if(!(length > 0))
    return 1.0;
  return (std::min)(1.0, theta / (0.5 * kappa * length));
}

} // namespace internal
} // namespace FlowRep
} // namespace CGAL

#endif // CGAL_FLOWREP_INTERNAL_REMESH_CURVATURE_PULL_H
