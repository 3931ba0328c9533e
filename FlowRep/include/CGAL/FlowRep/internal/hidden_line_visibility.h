// SPDX-License-Identifier: GPL-3.0-or-later
// Copyright (c) 2026 The FlowRep developers.
#ifndef CGAL_FLOWREP_INTERNAL_HIDDEN_LINE_VISIBILITY_H
#define CGAL_FLOWREP_INTERNAL_HIDDEN_LINE_VISIBILITY_H

// The hidden-line test of the line drawings (IO/render_svg.h, pipeline stage
// 11): whether a point of a curve is seen from the viewer, by a ray against
// an AABB tree of the mesh's fan-triangulated faces, its candidates read from
// a grid of the view plane (view_ray_grid.h).

#include <CGAL/FlowRep/internal/exact_fast_aabb_traits.h>
#include <CGAL/FlowRep/internal/hinted_projection.h>
#include <CGAL/FlowRep/internal/view_ray_grid.h>

#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/AABB_triangle_primitive.h>
#include <CGAL/boost/graph/iterator.h>

#include <array>
#include <cstddef>
#include <vector>

namespace CGAL {
namespace FlowRep {
namespace internal {

template <class Point>
std::array<double, 3> to_array(const Point& p)
{
  return {{CGAL::to_double(p.x()), CGAL::to_double(p.y()), CGAL::to_double(p.z())}};
}

/// Hidden-line test against the mesh: AABB tree of its fan-triangulated faces.
/// A point is visible when the ray towards the eye from just above its foot
/// (its closest surface point) hits nothing. The closest-point search starts
/// from a `Hint` (a mesh vertex, then the previous foot: the points of one
/// curve come in order); the tree's own kd-tree hint is built only for a
/// query without one.
template <class Context>
class Visibility_tester
{
  using K = typename Context::Geom_traits;
  using Triangle = typename K::Triangle_3;
  using Point = typename K::Point_3;
  using Iterator = typename std::vector<Triangle>::const_iterator;
  using Primitive = CGAL::AABB_triangle_primitive<K, Iterator>;
  // exact_fast_aabb_traits.h: CGAL's answers, sooner (the tests of a point on the mesh)
  using Tree = CGAL::AABB_tree<Exact_fast_aabb_traits<K, Primitive>>;
  using Point_and_primitive_id = typename Tree::Point_and_primitive_id;

public:
  /// Where a closest-point search starts: a point of a triangle of the tree.
  struct Hint
  {
    Point point;
    Iterator triangle;
    bool valid = false;
  };

  Visibility_tester(const Context& ctx, const std::array<double, 3>& eye, double offset, bool enabled)
      : m_ctx(ctx), m_eye(eye[0], eye[1], eye[2]), m_offset(offset), m_enabled(enabled)
  {
    if(!enabled)
      return;
    const auto& mesh = ctx.mesh();
    std::vector<std::size_t> first_triangle(ctx.number_of_vertices(), none);
    for(auto f : faces(mesh)) {
      std::vector<Point> ps;
      std::vector<std::size_t> vs;
      for(auto v : CGAL::vertices_around_face(halfedge(f, mesh), mesh)) {
        const auto p = to_array(ctx.point(v));
        ps.emplace_back(p[0], p[1], p[2]);
        vs.push_back(ctx.index(v));
      }
      for(std::size_t i = 1; i + 1 < ps.size(); ++i) {
        Triangle t(ps[0], ps[i], ps[i + 1]);
        if(t.is_degenerate())
          continue;
        for(std::size_t c : {vs[0], vs[i], vs[i + 1]})
          if(first_triangle[c] == none)
            first_triangle[c] = m_triangles.size();
        m_triangles.push_back(t);
      }
    }
    m_triangle_at_vertex = std::move(first_triangle);
    m_tree.insert(m_triangles.begin(), m_triangles.end());
    m_tree.build();
    m_enabled = !m_triangles.empty();
    if(!m_enabled)
      return;
    m_slack = hinted_projection_slack(m_tree);
    m_grid = view_ray_grid_of(m_triangles, eye, offset);
  }

  /// A hint at mesh vertex `v` (invalid if `v` is on no triangle).
  Hint hint_at(typename Context::vertex_descriptor v) const
  {
    Hint h;
    const std::size_t i = m_ctx.index(v);
    if(!m_enabled || i >= m_triangle_at_vertex.size() || m_triangle_at_vertex[i] == none)
      return h;
    const auto p = to_array(m_ctx.point(v));
    h.point = Point(p[0], p[1], p[2]);
    h.triangle = m_triangles.begin() + std::ptrdiff_t(m_triangle_at_vertex[i]);
    h.valid = true;
    return h;
  }

  /// Whether `p` is visible; the search starts from `hint`, which becomes p's foot.
  bool visible(const std::array<double, 3>& p, Hint& hint) const
  {
    if(!m_enabled)
      return true;
    const Point q(p[0], p[1], p[2]);
    const Point_and_primitive_id pp = hint.valid
                                          ? hinted_closest_point(m_tree, q, Point_and_primitive_id(hint.point, hint.triangle), m_slack)
                                          : m_tree.closest_point_and_primitive(q);
    hint.point = pp.first;
    hint.triangle = pp.second;
    hint.valid = true;
    const Point start = pp.first + m_offset * m_eye;
    const typename K::Ray_3 ray(start, m_eye);
    if(!m_grid.answers_for(to_array(start)))
      return !m_tree.do_intersect(ray);
    // the tree's answer: its exact test on candidates that include every triangle hit
    const auto hits = m_tree.traits().do_intersect_object();
    return !m_grid.any(to_array(start), [&](std::size_t t) { return hits(ray, Primitive(m_triangles.begin() + std::ptrdiff_t(t))); });
  }

private:
  static constexpr std::size_t none = std::size_t(-1);
  const Context& m_ctx;
  typename K::Vector_3 m_eye;
  double m_offset;
  bool m_enabled;
  std::vector<Triangle> m_triangles;
  std::vector<std::size_t> m_triangle_at_vertex; // by vertex index: its first non-degenerate triangle
  Tree m_tree;
  double m_slack = 0; // hinted_projection_slack(m_tree)
  View_ray_grid m_grid; // the candidates of the rays (its triangle t: m_triangles[t])
};

} // namespace internal
} // namespace FlowRep
} // namespace CGAL

#endif // CGAL_FLOWREP_INTERNAL_HIDDEN_LINE_VISIBILITY_H
