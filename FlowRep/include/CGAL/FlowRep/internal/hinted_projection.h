// SPDX-License-Identifier: GPL-3.0-or-later
// Copyright (c) 2026 The FlowRep developers.
#ifndef CGAL_FLOWREP_INTERNAL_HINTED_PROJECTION_H
#define CGAL_FLOWREP_INTERNAL_HINTED_PROJECTION_H

/// \file hinted_projection.h
/// CGAL's closest-point search from a hint, `AABB_tree::closest_point_and_primitive(p,
/// hint)`, with the same answer bit for bit and fewer boxes and triangles visited
/// (doc/design_decisions.md, "Projection hints"). For the trees of triangles whose
/// primitive id dereferences to the triangle (`CGAL::AABB_triangle_primitive` on a
/// vector): the regularizer's surface projections and the drawing's hidden-line feet.

#include <CGAL/Bbox_3.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>

namespace CGAL {
namespace FlowRep {
namespace internal {

/// The slack of `Hinted_projection` for `tree` (1e-12 of its largest coordinate; 0 for an
/// empty tree): a property of the tree, computed once by the owner of the tree and passed
/// to every search (precondition of a search: the tree has not changed since).
template <class Tree>
double hinted_projection_slack(const Tree& tree)
{
  if(tree.empty())
    return 0;
  const CGAL::Bbox_3 box = tree.bbox();
  double slack = 0;
  for(int i = 0; i < 3; ++i)
    slack = (std::max)(slack, (std::max)(std::abs(box.min(i)), std::abs(box.max(i))));
  return slack * 1e-12;
}

// The traversal of CGAL's search (AABB_traversal_traits.h, Projection_traits): the leaves
// in the tree's order, each replacing the held point when its projection is at most as
// far and another point, so the last of tied triangles wins; a box is entered when the
// sphere through the held point meets it. Here the held point and its triangle change by
// the same rule from the same hint, so the answer is CGAL's (it depends only on the
// triangles whose projection is the closest), but the boxes are tested against a sphere
// through the nearest point seen so far, the projection onto the hint's triangle
// included: at least as far as the closest point, so no box of a triangle holding it is
// skipped. Its radius is widened by `slack` (1e-12 of the largest coordinate, far above
// the rounding of a projected point, which may lie a rounding error off its triangle's
// box), so that the box tests may run in doubles and the box of a tied triangle is
// entered too. Once the held point is the query point itself (a point on the surface),
// the search stops: no triangle is closer, and one as close projects to that same point,
// which never replaces it, so CGAL's search keeps it too; a hint at the query point is
// the answer at once.
template <class Tree>
class Hinted_projection
{
  using Traits = typename Tree::AABB_traits;
  using Point_3 = typename Traits::Point_3;
  using Primitive = typename Traits::Primitive;
  using Point_and_primitive_id = typename Tree::Point_and_primitive_id;

public:
  /// `slack`: `hinted_projection_slack(tree)`.
  Hinted_projection(const Point_3& p, const Point_and_primitive_id& hint, const Tree& tree, double slack)
      : m_held(hint), m_traits(tree.traits()), m_slack(slack), m_query(p), m_done(m_traits.equal_3_object()(hint.first, p))
  {
    if(m_done)
      return;
    const Point_3 on_triangle = typename Traits::Geom_traits().construct_projected_point_3_object()(*hint.second, p);
    m_radius = widened((std::min)(squared_distance(p, hint.first), squared_distance(p, on_triangle)));
  }

  bool go_further() const { return !m_done; }

  void intersection(const Point_3& p, const Primitive& primitive)
  {
    if(m_done)
      return;
    // A triangle whose box is beyond the radius cannot hold the closest point: CGAL's
    // search may hold its projection a while, but replaces it by the closest point's.
    if(!within_radius(p, primitive.datum().bbox()) || plane_beyond_radius(p, primitive.datum()))
      return;
    ++m_projected;
    const Point_3 q = m_traits.closest_point_object()(p, primitive, m_held.first);
    if(!m_traits.equal_3_object()(q, m_held.first)) {
      m_held = Point_and_primitive_id(q, primitive.id());
      m_radius = (std::min)(m_radius, widened(squared_distance(p, q)));
      m_done = m_traits.equal_3_object()(q, m_query);
    }
  }

  template <class Node>
  bool do_intersect(const Point_3& p, const Node& node) const
  {
    return !m_done && within_radius(p, node.bbox());
  }

  const Point_and_primitive_id& result() const { return m_held; }
  /// The triangles projected so far.
  std::size_t projected() const { return m_projected; }

private:
  // Whether the box may hold a point within the radius: a box only prunes the search, so
  // the squared distance in doubles will do, its rounding far below the slack.
  bool within_radius(const Point_3& p, const CGAL::Bbox_3& box) const
  {
    double d = 0;
    for(int i = 0; i < 3; ++i) {
      const double x = CGAL::to_double(p[i]);
      const double gap = x < box.min(i) ? box.min(i) - x : (x > box.max(i) ? x - box.max(i) : 0.0);
      d += gap * gap;
    }
    return d <= m_radius;
  }

  // Whether the plane of triangle abc is provably farther from `p` than the radius r,
  // hence the triangle too. In doubles, n = (b - a) x (c - a) is off by about 10 units in
  // the last place (ulp) of |b - a| |c - a|, and s = n . (p - a) by about 10 ulp of that
  // times |p - a|: s > |n| r holds exactly when it holds in doubles with 64 ulp of
  // |b - a| |c - a| (|p - a| + r) to spare. (A degenerate or needle-thin triangle,
  // |n| below 1e-6 |b - a| |c - a|, is never skipped here: its box alone decides.)
  bool plane_beyond_radius(const Point_3& p, const typename Primitive::Datum& t) const
  {
    double a[3], u[3], v[3], w[3];
    for(int i = 0; i < 3; ++i) {
      a[i] = CGAL::to_double(t[0][i]);
      u[i] = CGAL::to_double(t[1][i]) - a[i];
      v[i] = CGAL::to_double(t[2][i]) - a[i];
      w[i] = CGAL::to_double(p[i]) - a[i];
    }
    const double n[3] = {u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0]};
    const double nn = n[0] * n[0] + n[1] * n[1] + n[2] * n[2];
    const double uv = std::sqrt((u[0] * u[0] + u[1] * u[1] + u[2] * u[2]) * (v[0] * v[0] + v[1] * v[1] + v[2] * v[2]));
    if(!(nn > 1e-12 * uv * uv))
      return false;
    const double s = std::abs(n[0] * w[0] + n[1] * w[1] + n[2] * w[2]);
    const double pw = std::sqrt(w[0] * w[0] + w[1] * w[1] + w[2] * w[2]);
    const double r = std::sqrt(m_radius);
    const double err = 64 * std::numeric_limits<double>::epsilon() * uv * (pw + r);
    return s > std::sqrt(nn) * r * (1 + 1e-9) + err;
  }

  static double squared_distance(const Point_3& p, const Point_3& q)
  {
    return CGAL::to_double(typename Traits::Geom_traits().compute_squared_distance_3_object()(p, q));
  }

  double widened(double squared) const
  {
    const double r = std::sqrt(squared) * (1 + 1e-12) + m_slack;
    return r * r;
  }

  Point_and_primitive_id m_held;
  const Traits& m_traits;
  double m_slack;
  Point_3 m_query;
  bool m_done;         // the held point is the query point
  double m_radius = 0; // squared
  std::size_t m_projected = 0;
};

/// `tree.closest_point_and_primitive(p, hint)`, the same answer, sooner (`Hinted_projection`);
/// `slack`: `hinted_projection_slack(tree)`.
template <class Tree>
typename Tree::Point_and_primitive_id hinted_closest_point(const Tree& tree, const typename Tree::Point& p,
                                                           const typename Tree::Point_and_primitive_id& hint,
                                                           double slack)
{
  Hinted_projection<Tree> search(p, hint, tree, slack);
  tree.traversal(p, search);
  return search.result();
}

} // namespace internal
} // namespace FlowRep
} // namespace CGAL

#endif // CGAL_FLOWREP_INTERNAL_HINTED_PROJECTION_H
