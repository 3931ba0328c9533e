// SPDX-License-Identifier: GPL-3.0-or-later
// Copyright (c) 2026 The FlowRep developers.
#ifndef CGAL_FLOWREP_INTERNAL_TRIM_CREASE_LINE_H
#define CGAL_FLOWREP_INTERNAL_TRIM_CREASE_LINE_H

// The crease line at a vertex of a trim curve whose edge path stair-steps
// across its crease (§4.5 regularization of trims; doc/design_decisions.md,
// "Stair-stepped creases in the regularization"): the faces around the vertex
// fall into two sides of nearly constant normal and the faces the crease cuts
// through (their corners lie on both sides, so their normal lies between);
// the crease line is the intersection of the two side planes, and the point
// of the trim's polyline is the vertex's foot on that line.

#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/iterator.h>

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <type_traits>
#include <vector>

namespace CGAL {
namespace FlowRep {
namespace internal {

/// Thresholds of `crease_line_foot()`.
struct Crease_line_parameters
{
  double min_side_angle_deg = 20; // the two sides' normals differ at least this much
  double side_share = 0.25;       // a face belongs to a side within this share of that angle of its normal
  double min_move = 0.05;         // feet closer to the vertex than this x h: the path is on the crease already
  double max_move = 2.0;          // ... farther than this x h: no fit
  double max_tangent_deg = 45;    // the crease line and the trim's direction agree within this
  double border_share = 0.9;      // a trim end on the border slides along at most this share of a border edge
  double plane_tolerance = 0.05;  // the corners of a cut face lie within this x h of a side plane
};

/*!
  The crease line near vertex `v` of a trim whose direction there is
  `tangent`: `foot`, the point of the line nearest to `v`, and its unit
  `direction`; `false` where the trim's edges follow the crease (no face near
  `v` is cut by it), where no two sides can be told apart, where a corner of
  a cut face lies off both side planes (a rounding, not a crease), or where
  the line runs across the trim.

  The faces are those with a corner in the closed one-ring of `v`; the two
  sides start from the two faces of most different normals and are refined by
  a few 2-means steps on the normals (a face whose normal is farther from both
  side normals than `p.side_share` of their angle is cut by the crease and
  belongs to neither); each side's plane has its mean normal and the
  median offset of its faces' corners.
*/
template <class Context>
bool crease_line(const Context& ctx, typename Context::vertex_descriptor v, const Eigen::Vector3d& tangent, double h,
                 const Crease_line_parameters& p, Eigen::Vector3d& foot, Eigen::Vector3d& direction)
{
  const auto& pm = ctx.mesh();
  using face_descriptor = typename boost::graph_traits<typename std::decay<decltype(pm)>::type>::face_descriptor;
  auto eig_p = [&](typename Context::vertex_descriptor u) {
    const auto& q = ctx.point(u);
    return Eigen::Vector3d(CGAL::to_double(q.x()), CGAL::to_double(q.y()), CGAL::to_double(q.z()));
  };
  const Eigen::Vector3d x = eig_p(v);
  // Faces with a corner in the closed one-ring, each once; which of them touch v.
  std::vector<face_descriptor> faces_near;
  auto add_faces_of = [&](typename Context::vertex_descriptor u) {
    for(face_descriptor f : CGAL::faces_around_target(halfedge(u, pm), pm))
      if(f != boost::graph_traits<typename std::decay<decltype(pm)>::type>::null_face() &&
         std::find(faces_near.begin(), faces_near.end(), f) == faces_near.end())
        faces_near.push_back(f);
  };
  add_faces_of(v);
  for(auto u : CGAL::vertices_around_target(halfedge(v, pm), pm))
    add_faces_of(u);
  const std::size_t nf = faces_near.size();
  std::vector<Eigen::Vector3d> normal(nf);
  for(std::size_t i = 0; i < nf; ++i) {
    const auto& n = ctx.face_normal(faces_near[i]);
    normal[i] = Eigen::Vector3d(CGAL::to_double(n.x()), CGAL::to_double(n.y()), CGAL::to_double(n.z()));
  }
  // Seeds: the two faces of most different normals.
  double lowest = 2;
  std::size_t a = 0, b = 0;
  for(std::size_t i = 0; i < nf; ++i)
    for(std::size_t j = i + 1; j < nf; ++j)
      if(normal[i].dot(normal[j]) < lowest) {
        lowest = normal[i].dot(normal[j]);
        a = i;
        b = j;
      }
  const double deg = 180.0 / std::acos(-1.0);
  auto angle = [deg](const Eigen::Vector3d& m, const Eigen::Vector3d& n) {
    return std::acos((std::max)(-1.0, (std::min)(1.0, m.dot(n)))) * deg;
  };
  if(nf < 2 || angle(normal[a], normal[b]) < p.min_side_angle_deg)
    return false;
  Eigen::Vector3d side_normal[2] = {normal[a], normal[b]};
  std::vector<int> side(nf, -1);
  for(int iteration = 0; iteration < 5; ++iteration) {
    const double limit = p.side_share * angle(side_normal[0], side_normal[1]);
    Eigen::Vector3d sum[2] = {Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero()};
    for(std::size_t i = 0; i < nf; ++i) {
      const double a0 = angle(normal[i], side_normal[0]), a1 = angle(normal[i], side_normal[1]);
      side[i] = (std::min)(a0, a1) > limit ? -1 : (a0 <= a1 ? 0 : 1);
      if(side[i] >= 0)
        sum[side[i]] += normal[i];
    }
    if(sum[0].norm() == 0 || sum[1].norm() == 0)
      return false;
    side_normal[0] = sum[0].normalized();
    side_normal[1] = sum[1].normalized();
  }
  if(angle(side_normal[0], side_normal[1]) < p.min_side_angle_deg)
    return false;
  // The crease runs along the path's edges unless it cuts a face near v.
  if(std::find(side.begin(), side.end(), -1) == side.end())
    return false;
  // Side planes n_s . y = d_s, d_s the median over the corners of the side's
  // faces (a face of a side with one corner across the crease does not move it).
  double d[2];
  for(int s = 0; s < 2; ++s) {
    std::vector<double> offsets;
    for(std::size_t i = 0; i < nf; ++i)
      if(side[i] == s)
        for(auto u : CGAL::vertices_around_face(halfedge(faces_near[i], pm), pm))
          offsets.push_back(side_normal[s].dot(eig_p(u)));
    std::nth_element(offsets.begin(), offsets.begin() + std::ptrdiff_t(offsets.size() / 2), offsets.end());
    d[s] = offsets[offsets.size() / 2];
  }
  // A sharp crease: every corner of a cut face lies on one of the side
  // planes (a rounding or a bevel has corners between them, and its side
  // planes meet off the surface).
  for(std::size_t i = 0; i < nf; ++i)
    if(side[i] < 0)
      for(auto u : CGAL::vertices_around_face(halfedge(faces_near[i], pm), pm)) {
        const Eigen::Vector3d q = eig_p(u);
        if((std::min)(std::abs(side_normal[0].dot(q) - d[0]), std::abs(side_normal[1].dot(q) - d[1])) >
           p.plane_tolerance * h)
          return false;
      }
  direction = side_normal[0].cross(side_normal[1]).normalized();
  if(std::abs(direction.dot(tangent.normalized())) < std::cos(p.max_tangent_deg / deg))
    return false;
  // The point of the line nearest to x: x + alpha n0 + beta n1 on both planes.
  Eigen::Matrix2d m;
  m << 1, side_normal[0].dot(side_normal[1]), side_normal[0].dot(side_normal[1]), 1;
  const Eigen::Vector2d rhs(d[0] - side_normal[0].dot(x), d[1] - side_normal[1].dot(x));
  const Eigen::Vector2d ab = m.inverse() * rhs;
  foot = x + ab[0] * side_normal[0] + ab[1] * side_normal[1];
  return true;
}

/// The foot of `v` on its crease line (see `crease_line()`), if it is at least
/// `p.min_move` and at most `p.max_move` x `h` away from `v`.
template <class Context>
bool crease_line_foot(const Context& ctx, typename Context::vertex_descriptor v, const Eigen::Vector3d& tangent,
                      double h, const Crease_line_parameters& p, Eigen::Vector3d& foot)
{
  Eigen::Vector3d y, direction;
  if(!crease_line(ctx, v, tangent, h, p, y, direction))
    return false;
  const auto& q = ctx.point(v);
  const double move = (y - Eigen::Vector3d(CGAL::to_double(q.x()), CGAL::to_double(q.y()), CGAL::to_double(q.z()))).norm();
  if(!(move >= p.min_move * h) || move > p.max_move * h)
    return false;
  foot = y;
  return true;
}

/// Where a crease trim ends at border vertex `v`: the point of the border
/// edges at `v` (up to `p.border_share` of each, so that the border keeps its
/// order) nearest to the crease line, if it is at least `p.min_move` x `h`
/// nearer to the line than `v`.
template <class Context>
bool crease_end_on_border(const Context& ctx, typename Context::vertex_descriptor v, const Eigen::Vector3d& tangent,
                          double h, const Crease_line_parameters& p, Eigen::Vector3d& end)
{
  Eigen::Vector3d y, u;
  if(!crease_line(ctx, v, tangent, h, p, y, u))
    return false;
  const auto& pm = ctx.mesh();
  auto eig_p = [&](typename Context::vertex_descriptor w) {
    const auto& q = ctx.point(w);
    return Eigen::Vector3d(CGAL::to_double(q.x()), CGAL::to_double(q.y()), CGAL::to_double(q.z()));
  };
  auto off_line = [&](const Eigen::Vector3d& z) {
    const Eigen::Vector3d r = z - y;
    return (r - r.dot(u) * u).norm();
  };
  const Eigen::Vector3d x = eig_p(v);
  double best = off_line(x);
  const double start = best;
  for(auto hd : CGAL::halfedges_around_source(v, pm)) {
    if(!CGAL::is_border_edge(hd, pm))
      continue;
    const Eigen::Vector3d e = (eig_p(target(hd, pm)) - x) * p.border_share;
    const Eigen::Vector3d pe = e - e.dot(u) * u, r = x - y, pr = r - r.dot(u) * u;
    if(pe.squaredNorm() == 0)
      continue;
    const double s = (std::max)(0.0, (std::min)(1.0, -pr.dot(pe) / pe.squaredNorm()));
    const Eigen::Vector3d z = x + s * e;
    if(off_line(z) < best) {
      best = off_line(z);
      end = z;
    }
  }
  return start - best >= p.min_move * h;
}

} // namespace internal
} // namespace FlowRep
} // namespace CGAL

#endif // CGAL_FLOWREP_INTERNAL_TRIM_CREASE_LINE_H
