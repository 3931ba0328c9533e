// SPDX-License-Identifier: GPL-3.0-or-later
// Copyright (c) 2026 The FlowRep developers.
#ifndef CGAL_FLOWREP_INTERNAL_EXACT_FAST_AABB_TRAITS_H
#define CGAL_FLOWREP_INTERNAL_EXACT_FAST_AABB_TRAITS_H

/// \file exact_fast_aabb_traits.h
/// `CGAL::AABB_traits` with three of its tests answered sooner, and the tree's answers
/// the same as CGAL's (doc/design_decisions.md, "Exact shortcuts in the AABB trees"):
/// - a ray against a triangle: Epick has no static filter for it, so every test runs in
///   interval arithmetic; here the (statically filtered, exact) orientations of the ray's
///   line against the triangle's edges reject the triangles the line misses first;
/// - a ray against a node's box: a box only prunes the search, so a test that never says
///   "misses" of a box the ray meets does: a slab test in doubles on the box widened by
///   a trillionth of its coordinates, far above the rounding (CGAL's static filter fails
///   on most boxes a ray from a surface point meets, and its interval test is slow);
/// - the closest-point search's sphere against a node's box when the sphere's radius is 0
///   (the query point is on a triangle, as the points of a curve on the mesh are): CGAL's
///   static filter gives up below a radius of 1e-293 and every box then takes the interval
///   path; a radius of 0 asks whether the centre is in the closed box, which double
///   comparisons answer exactly.

#include <CGAL/AABB_traits.h>
#include <CGAL/Bbox_3.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>

namespace CGAL {
namespace FlowRep {
namespace internal {

/// `CGAL::AABB_traits<K, Primitive>` whose ray-triangle and zero-radius sphere-box tests
/// return what CGAL's return, faster. `Primitive::Datum` must be `K::Triangle_3`.
template <class K, class Primitive>
class Exact_fast_aabb_traits : public CGAL::AABB_traits<K, Primitive>
{
  using Base = CGAL::AABB_traits<K, Primitive>;
  using Point = typename K::Point_3;
  using Ray = typename K::Ray_3;
  using Triangle = typename K::Triangle_3;

public:
  using Bounding_box = typename Base::Bounding_box;

  /// Whether a query meets a box or a primitive.
  class Do_intersect
  {
  public:
    explicit Do_intersect(const Base& traits) : m_base(traits.do_intersect_object()) {}

    template <class Query, class Object>
    bool operator()(const Query& q, const Object& o) const
    {
      return m_base(q, o);
    }

    bool operator()(const Ray& r, const Bounding_box& bb) const
    {
      const Point& s = r.source();
      const Point q = r.second_point();
      double t0 = 0, t1 = std::numeric_limits<double>::infinity();
      for(int i = 0; i < 3; ++i) {
        const double p = CGAL::to_double(s[i]), d = CGAL::to_double(q[i]) - p; // 0 only when q[i] == p
        const double lo = bb.min(i), hi = bb.max(i);
        const double m = 1e-12 * (std::abs(lo) + std::abs(hi) + std::abs(p) + std::abs(CGAL::to_double(q[i]))) + 1e-300;
        if(d == 0) {
          if(p < lo - m || p > hi + m)
            return false;
          continue;
        }
        double ta = (lo - m - p) / d, tb = (hi + m - p) / d;
        if(ta > tb)
          std::swap(ta, tb);
        t0 = (std::max)(t0, ta);
        t1 = (std::min)(t1, tb);
        if(t0 > t1)
          return false;
      }
      return true; // or a NaN: the search goes on into the box
    }

    bool operator()(const Ray& r, const Primitive& pr) const
    {
      const Triangle& t = pr.datum();
      const Point& s = r.source();
      const Point q = r.second_point();
      const auto orientation = K().orientation_3_object();
      // the sides of the line sq of the edges ab, bc, ca: two opposite ones and the line,
      // hence the ray, passes by the triangle (exact signs: Epick filters them statically)
      const CGAL::Orientation o0 = orientation(s, q, t.vertex(0), t.vertex(1));
      const CGAL::Orientation o1 = orientation(s, q, t.vertex(1), t.vertex(2));
      if(o0 * o1 < 0)
        return false;
      const CGAL::Orientation o2 = orientation(s, q, t.vertex(2), t.vertex(0));
      if(o0 * o2 < 0 || o1 * o2 < 0)
        return false;
      return K().do_intersect_3_object()(r, t);
    }

  private:
    typename Base::Do_intersect m_base;
  };

  /// Whether a node's box may hold a point at most as far from the query as `bound`.
  class Compare_distance
  {
  public:
    template <class Query, class Object, class Bound>
    CGAL::Comparison_result operator()(const Query& p, const Object& o, const Bound& bound) const
    {
      return typename Base::Compare_distance()(p, o, bound);
    }

    CGAL::Comparison_result operator()(const Point& p, const Bounding_box& bb, const Point& bound) const
    {
      // CGAL's test: the sphere around p through bound meets bb (a closed box). Its radius
      // is the double K computes; 0 asks whether p is in bb.
      if(K().compute_squared_distance_3_object()(p, bound) == 0)
        return bb.xmin() <= p.x() && p.x() <= bb.xmax() && bb.ymin() <= p.y() && p.y() <= bb.ymax() &&
                       bb.zmin() <= p.z() && p.z() <= bb.zmax()
                   ? CGAL::SMALLER
                   : CGAL::LARGER;
      return typename Base::Compare_distance()(p, bb, bound);
    }
  };

  Do_intersect do_intersect_object() const { return Do_intersect(*this); }
  Compare_distance compare_distance_object() const { return Compare_distance(); }
};

} // namespace internal
} // namespace FlowRep
} // namespace CGAL

#endif // CGAL_FLOWREP_INTERNAL_EXACT_FAST_AABB_TRAITS_H
