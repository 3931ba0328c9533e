// SPDX-License-Identifier: GPL-3.0-or-later
// Copyright (c) 2026 The FlowRep developers.
#ifndef CGAL_FLOWREP_INTERNAL_SURFACE_PROJECTION_H
#define CGAL_FLOWREP_INTERNAL_SURFACE_PROJECTION_H

// Closest-point projection onto a polygon mesh through an AABB tree on a
// triangulated copy of its faces (fan triangulation; n-gons are split from
// their first vertex). Used by regularize_network.h (§4.5) and
// realign_to_curvature.h (§9.4.1) to keep moved positions on the *input*
// surface: the copy is taken at construction, so later edits of the mesh
// do not change the target surface.
//
// The tree's own search hint (a kd-tree of one sample point per triangle) is
// built on the first query that comes without a hint; the regularizer gives
// every query one (a mesh vertex and one of its triangles, or an earlier
// hit), so it never pays for that kd-tree.

#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/AABB_triangle_primitive.h>
#include <CGAL/Kernel/global_functions.h>
#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/iterator.h>
#include <CGAL/boost/graph/named_params_helper.h>
#include <CGAL/FlowRep/internal/hinted_projection.h>

#include <array>
#include <cmath>
#include <cstddef>
#include <vector>

namespace CGAL {
namespace FlowRep {
namespace internal {

template <class GeomTraits>
class Surface_projector
{
public:
  using Point_3 = typename GeomTraits::Point_3;
  using Vector_3 = typename GeomTraits::Vector_3;
  using Triangle_3 = typename GeomTraits::Triangle_3;

  struct Hit
  {
    Point_3 point;        // closest point on the triangulated surface
    std::size_t triangle; // index of the triangle it lies in
    Vector_3 face_normal; // unit normal of that triangle (exact local geometry)
    Vector_3 normal;      // unit vertex normals interpolated barycentrically (smooth)
  };

  template <class PolygonMesh, class VertexPointMap>
  Surface_projector(const PolygonMesh& pm, VertexPointMap vpm)
  {
    using GTr = boost::graph_traits<PolygonMesh>;
    const auto vim = CGAL::get_initialized_vertex_index_map(pm);
    std::vector<Vector_3> vn(static_cast<std::size_t>(num_vertices(pm)), Vector_3(0, 0, 0));
    for(typename GTr::face_descriptor f : faces(pm)) {
      std::vector<typename GTr::vertex_descriptor> vs;
      for(typename GTr::halfedge_descriptor h : CGAL::halfedges_around_face(halfedge(f, pm), pm))
        vs.push_back(target(h, pm));
      if(vs.size() < 3)
        continue;
      // Newell vector: area-weighted face normal for the vertex normals.
      double nx = 0, ny = 0, nz = 0;
      for(std::size_t i = 0; i < vs.size(); ++i) {
        const Point_3& p = get(vpm, vs[i]);
        const Point_3& q = get(vpm, vs[(i + 1) % vs.size()]);
        nx += (CGAL::to_double(p.y()) - CGAL::to_double(q.y())) * (CGAL::to_double(p.z()) + CGAL::to_double(q.z()));
        ny += (CGAL::to_double(p.z()) - CGAL::to_double(q.z())) * (CGAL::to_double(p.x()) + CGAL::to_double(q.x()));
        nz += (CGAL::to_double(p.x()) - CGAL::to_double(q.x())) * (CGAL::to_double(p.y()) + CGAL::to_double(q.y()));
      }
      const Vector_3 newell(nx, ny, nz);
      for(auto v : vs)
        vn[get(vim, v)] = vn[get(vim, v)] + newell;
      for(std::size_t i = 1; i + 1 < vs.size(); ++i) {
        m_triangles.emplace_back(get(vpm, vs[0]), get(vpm, vs[i]), get(vpm, vs[i + 1]));
        m_corners.push_back({get(vim, vs[0]), get(vim, vs[i]), get(vim, vs[i + 1])});
      }
    }
    m_triangle_at_vertex.assign(vn.size(), none);
    for(std::size_t t = m_corners.size(); t-- > 0;) // the first triangle of each vertex
      for(std::size_t c : m_corners[t])
        m_triangle_at_vertex[c] = t;
    m_vertex_normals.reserve(vn.size());
    for(const Vector_3& n : vn)
      m_vertex_normals.push_back(unit(n));
    m_face_normals.reserve(m_triangles.size());
    for(const Triangle_3& t : m_triangles)
      m_face_normals.push_back(unit(CGAL::cross_product(t[1] - t[0], t[2] - t[0])));
    m_tree.insert(m_triangles.begin(), m_triangles.end());
    if(!m_triangles.empty()) {
      m_tree.build();
      m_slack = hinted_projection_slack(m_tree);
    }
  }

  /// No triangle (`triangle_at_vertex()` of a vertex on no face).
  static constexpr std::size_t none = std::size_t(-1);

  Surface_projector(const Surface_projector&) = delete;
  Surface_projector& operator=(const Surface_projector&) = delete;

  bool empty() const { return m_triangles.empty(); }

  /// Closest point of the surface with its triangle and normals (precondition: `!empty()`).
  Hit closest(const Point_3& p) const { return make_hit(m_tree.closest_point_and_primitive(p)); }

  /// `closest(p)`, with the search started from `near`, a point of triangle
  /// `near_triangle` (e.g. an earlier hit of a point that has moved a little):
  /// instead of the tree's own hint (a nearest-neighbour search among sample
  /// points), the traversal starts with the sphere through `near`. The same
  /// closest point; where several triangles share it (an edge or a vertex) the
  /// triangle reported may be another of them, and the interpolated normal then
  /// differs by rounding only (doc/design_decisions.md, "Projection hints").
  ///
  /// The answer is that of CGAL's `AABB_tree::closest_point_and_primitive(p, hint)` with
  /// the hint (near, near_triangle), the search pruned sooner (hinted_projection.h).
  Hit closest(const Point_3& p, const Point_3& near, std::size_t near_triangle) const
  {
    return make_hit(hinted_closest_point(
        m_tree, p, typename Tree::Point_and_primitive_id(near, m_triangles.begin() + std::ptrdiff_t(near_triangle)),
        m_slack));
  }

  /// A triangle with the mesh vertex of index `vertex` as a corner (the index of
  /// `CGAL::get_initialized_vertex_index_map()` of the mesh, as in
  /// `Mesh_context::index()`), or `none`: with the vertex's point, a hint.
  std::size_t triangle_at_vertex(std::size_t vertex) const
  {
    return vertex < m_triangle_at_vertex.size() ? m_triangle_at_vertex[vertex] : none;
  }

  Point_3 project(const Point_3& p) const { return m_tree.closest_point(p); }

  double distance(const Point_3& p) const { return std::sqrt(CGAL::to_double(m_tree.squared_distance(p))); }

  /// `distance(p)`, the same value (the same search from the same hint), and in
  /// `triangle` the index of the triangle of the closest point.
  double distance(const Point_3& p, std::size_t& triangle) const
  {
    const auto hit = m_tree.closest_point_and_primitive(p);
    triangle = std::size_t(hit.second - m_triangles.begin());
    return std::sqrt(CGAL::to_double(typename Tree::AABB_traits().squared_distance_object()(p, hit.first)));
  }

  /// Distance from `p` to triangle `triangle` alone: at least `distance(p)`, up to rounding.
  double distance_to_triangle(const Point_3& p, std::size_t triangle) const
  {
    return std::sqrt(CGAL::to_double(CGAL::squared_distance(p, m_triangles[triangle])));
  }

  /// `distance(p)`, the search started from `near`, a point of triangle `near_triangle`.
  double distance(const Point_3& p, const Point_3& near, std::size_t near_triangle) const
  {
    return std::sqrt(CGAL::to_double(CGAL::squared_distance(p, closest(p, near, near_triangle).point)));
  }

  static Vector_3 unit(const Vector_3& v)
  {
    const double l = std::sqrt(CGAL::to_double(v.squared_length()));
    return l > 0 ? v / l : Vector_3(0, 0, 0);
  }

private:
  template <class PointAndPrimitive>
  Hit make_hit(const PointAndPrimitive& pp) const
  {
    Hit hit;
    hit.point = pp.first;
    hit.triangle = static_cast<std::size_t>(pp.second - m_triangles.begin());
    hit.face_normal = m_face_normals[hit.triangle];
    // Barycentric interpolation of the corner normals.
    const Triangle_3& t = m_triangles[hit.triangle];
    const Vector_3 e1 = t[1] - t[0], e2 = t[2] - t[0], d = hit.point - t[0];
    const double d11 = CGAL::to_double(e1 * e1), d12 = CGAL::to_double(e1 * e2), d22 = CGAL::to_double(e2 * e2);
    const double d1 = CGAL::to_double(d * e1), d2 = CGAL::to_double(d * e2);
    const double den = d11 * d22 - d12 * d12;
    double b1 = 0, b2 = 0;
    if(den > 0) {
      b1 = (d22 * d1 - d12 * d2) / den;
      b2 = (d11 * d2 - d12 * d1) / den;
    }
    const auto& c = m_corners[hit.triangle];
    const Vector_3 n = (1 - b1 - b2) * m_vertex_normals[c[0]] + b1 * m_vertex_normals[c[1]] + b2 * m_vertex_normals[c[2]];
    hit.normal = unit(n);
    if(hit.normal == Vector_3(0, 0, 0))
      hit.normal = hit.face_normal;
    return hit;
  }

  using Iterator = typename std::vector<Triangle_3>::const_iterator;
  using Primitive = CGAL::AABB_triangle_primitive<GeomTraits, Iterator>;
  using Tree = CGAL::AABB_tree<CGAL::AABB_traits<GeomTraits, Primitive>>;

  std::vector<Triangle_3> m_triangles;
  std::vector<std::array<std::size_t, 3>> m_corners;
  std::vector<Vector_3> m_face_normals;
  std::vector<Vector_3> m_vertex_normals;
  std::vector<std::size_t> m_triangle_at_vertex; // by vertex index; none on no face
  Tree m_tree;
  double m_slack = 0; // hinted_projection_slack(m_tree)
};

} // namespace internal
} // namespace FlowRep
} // namespace CGAL

#endif // CGAL_FLOWREP_INTERNAL_SURFACE_PROJECTION_H
