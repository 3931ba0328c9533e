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

#include <CGAL/FlowRep/Mesh_context.h>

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

/// Thresholds of `crease_line_foot()`; lengths in units of `l`, the mean
/// length of the trim's edges at the vertex.
struct Crease_line_parameters
{
  double min_side_angle_deg = default_crease_angle_deg; // the two sides' planes (and seed normals) differ at least this much
  double side_share = 0.25;       // a face belongs to a side within this share of that angle of its normal
  std::size_t rings = 1;          // the faces of the vertices this many rings around the vertex count ...
  double reach = 2.0;             // ... if they lie within this x l of it
  double inlier = 0.1;            // a corner of a side face lies on the side plane within this x l
  double cut = 0.1;               // a face is cut when corners lie this x l (or 3 sigma) on both sides of the line
  double plane_tolerance = 0.05;  // the corners of a cut face lie within this x l (or 2 sigma) of a side plane
  double min_move = 0.05;         // feet closer to the vertex than this x l: the path is on the crease already
  double max_move = 2.0;          // ... farther than this x l: no fit
  double max_tangent_deg = 45;    // the crease line and the trim's direction agree within this
  double flat_share = 0.1;        // the faces on a side plane turn from it by at most this share of the crease's turn (RMS)
  double bending_spread = 0.25;   // a side's bending along the crease is fitted where its faces spread this x l along it (RMS)
  bool roundings = true;          // a crease rounded over its cut faces: the point of the surface nearest the line, ...
  std::size_t rounding_rings = 3; // ... its sides fitted over this many rings (`rings`) ...
  double rounding_reach = 4.0;    // ... within this x l (`reach`), ...
  double rounding_narrow_share = 0.15; // ... and, where they are not the flanks, again with this `side_share`;
  double rounding_on_plane = 0.5; // a rounding's sides: at least this share of their faces on their planes, ...
  double rounding_sided = 0.5;    // ... and at least this share of the faces near the vertex on a side
};

/// The plane n . y = d of one side of a crease and the scatter `sigma` (RMS
/// distance) of the corners that lie on it.
struct Side_plane
{
  Eigen::Vector3d n;
  double d = 0, sigma = 0;
  double residual(const Eigen::Vector3d& y) const { return n.dot(y) - d; }
};

/// How the faces of one side of a crease bend along it (a crease that curves
/// along its line, such as a parallel of a surface of revolution, bends its
/// sides with it): the side's normal `n` at the vertex, the rate `rate` at
/// which its faces' normals turn per unit of length along the crease, and the
/// normal curvature `k` = -rate . u along the crease direction `u`.
struct Side_bending
{
  Eigen::Vector3d n = Eigen::Vector3d::Zero(), rate = Eigen::Vector3d::Zero();
  double k = 0;
};

/*!
  The bending of one side from its faces' unit `normal`s at distances `t`
  along the crease from the vertex: `rate`, the least-squares slope of the
  normals over `t`, `n` the fitted normal at t = 0; none (zero `k`) with
  fewer than two faces or where the faces spread less than `min_spread`
  along the crease (their RMS distance from their mean `t`). On such a side
  the corner y at distance t lies k t^2 / 2 above the side's tangent plane,
  along `n` (a height field k t^2 / 2 has the normal slope -k u).
*/
inline Side_bending side_bending(const std::vector<Eigen::Vector3d>& normal, const std::vector<double>& t,
                                 const Eigen::Vector3d& u, double min_spread)
{
  Side_bending b;
  const std::size_t m = normal.size();
  if(m < 2)
    return b;
  double mean_t = 0;
  Eigen::Vector3d mean_n = Eigen::Vector3d::Zero();
  for(std::size_t i = 0; i < m; ++i) {
    mean_t += t[i];
    mean_n += normal[i];
  }
  mean_t /= double(m);
  mean_n /= double(m);
  double stt = 0;
  Eigen::Vector3d snt = Eigen::Vector3d::Zero();
  for(std::size_t i = 0; i < m; ++i) {
    stt += (t[i] - mean_t) * (t[i] - mean_t);
    snt += (t[i] - mean_t) * (normal[i] - mean_n);
  }
  if(!(stt > double(m) * min_spread * min_spread))
    return b;
  b.rate = snt / stt;
  b.n = (mean_n - mean_t * b.rate).normalized();
  b.k = -b.rate.dot(u);
  return b;
}

/*!
  The plane of one side from the corners `q` of its faces, robust to the
  corners of faces that reach across the crease: of the faces' own planes
  (`normal`, through their centroid `centre`) the one with the least
  truncated squared distance of the corners (inliers within `tau`), then
  three least-squares refits to the inliers. `false` with fewer than three.
*/
inline bool fit_side_plane(const std::vector<Eigen::Vector3d>& q, const std::vector<Eigen::Vector3d>& normal,
                           const std::vector<Eigen::Vector3d>& centre, double tau, Side_plane& plane)
{
  double best = -1;
  for(std::size_t f = 0; f < normal.size(); ++f) {
    double score = 0;
    for(const auto& y : q) {
      const double r = normal[f].dot(y - centre[f]);
      score += (std::min)(r * r, tau * tau);
    }
    if(best < 0 || score < best) {
      best = score;
      plane.n = normal[f];
      plane.d = normal[f].dot(centre[f]);
    }
  }
  const Eigen::Vector3d orientation = plane.n;
  for(int refit = 0; refit < 4; ++refit) {
    std::vector<Eigen::Vector3d> in;
    for(const auto& y : q)
      if(std::abs(plane.residual(y)) <= tau)
        in.push_back(y);
    if(in.size() < 3)
      return false;
    Eigen::Vector3d c = Eigen::Vector3d::Zero();
    for(const auto& y : in)
      c += y;
    c /= double(in.size());
    if(refit == 3) { // the scatter of the inliers about the final plane
      double sum = 0;
      for(const auto& y : in)
        sum += plane.residual(y) * plane.residual(y);
      plane.sigma = std::sqrt(sum / double(in.size()));
      return true;
    }
    Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();
    for(const auto& y : in)
      cov += (y - c) * (y - c).transpose();
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es(cov);
    Eigen::Vector3d n = es.eigenvectors().col(0);
    if(n.dot(orientation) < 0)
      n = -n;
    plane.n = n.normalized();
    plane.d = plane.n.dot(c);
  }
  return true;
}

/*!
  The point of the polygons (each fanned into triangles from its first
  corner, as the regularizer's surface is) that lies in the plane through
  `x` normal to `u` and nearest to `c`, a point of that plane: `q`; `false`
  where no polygon meets the plane.
*/
inline bool nearest_on_section(const std::vector<std::vector<Eigen::Vector3d>>& polygons, const Eigen::Vector3d& x,
                               const Eigen::Vector3d& u, const Eigen::Vector3d& c, Eigen::Vector3d& q)
{
  double best = -1;
  Eigen::Vector3d found = c;
  for(const auto& poly : polygons)
    for(std::size_t k = 1; k + 1 < poly.size(); ++k) {
      const Eigen::Vector3d t[3] = {poly[0], poly[k], poly[k + 1]};
      double s[3];
      for(int i = 0; i < 3; ++i)
        s[i] = (t[i] - x).dot(u);
      // The triangle's section: the points of its edges where s changes sign.
      std::vector<Eigen::Vector3d> ends;
      for(int i = 0; i < 3; ++i) {
        const int j = (i + 1) % 3;
        if(s[i] == 0)
          ends.push_back(t[i]);
        else if((s[i] < 0) != (s[j] < 0) && s[j] != 0)
          ends.push_back(t[i] + (s[i] / (s[i] - s[j])) * (t[j] - t[i]));
      }
      if(ends.empty())
        continue;
      const Eigen::Vector3d a = ends.front(), e = ends.back() - a;
      const double e2 = e.squaredNorm();
      const double w = e2 > 0 ? (std::max)(0.0, (std::min)(1.0, (c - a).dot(e) / e2)) : 0.0;
      const Eigen::Vector3d y = a + w * e;
      const double d = (y - c).squaredNorm();
      if(best < 0 || d < best) {
        best = d;
        found = y;
      }
    }
  if(best < 0)
    return false;
  q = found;
  return true;
}

/*!
  The crease line near vertex `v` of a trim whose direction there is
  `tangent` and whose edges at `v` have mean length `l`: `foot`, the point of
  the line nearest to `v`, and its unit `direction`; `false` where the trim's
  edges follow the crease (no face near `v` is cut by it), where no two sides
  can be told apart, where a corner of a cut face lies off both side planes
  (a rounding or a bevel, whose side planes meet off the surface), where a
  corner of a cut face lies on another trim (`on_other_trim(u)`: a bevel one
  face row wide, each of whose two kinks is a trim of its own), or where the
  line runs across the trim.

  The faces are those of `v` and of its one-ring neighbours within
  `p.reach` x `l` (long edges of an anisotropic mesh reach other creases);
  they fall into two sides by a few 2-means steps on their normals, seeded by
  the two most different ones (a face whose normal is farther from both side
  normals than `p.side_share` of their angle belongs to neither); each side's
  plane is fitted robustly to its faces' corners (`fit_side_plane()`). A face
  is cut by the line where its corners lie on both sides of it, beyond the
  scatter of the side planes; its corners must then lie on the side planes
  as closely as the sides' own corners do.

  With `rounding`, the other way round: some corner of a cut face must lie
  off both side planes (a rounding, or a bevel whose rows the mesh cuts
  through its faces), and `foot` is then the point of the surface nearest
  to the line in the cross-section through `v`, its crease on the surface
  (the middle of a symmetric rounding, the middle kink of a bevel).
*/
template <class Context, class Other_trim>
bool crease_line_fit(const Context& ctx, typename Context::vertex_descriptor v, const Eigen::Vector3d& tangent,
                     double l, const Crease_line_parameters& p, bool rounding, const Other_trim& on_other_trim,
                     Eigen::Vector3d& foot, Eigen::Vector3d& direction)
{
  const auto& pm = ctx.mesh();
  using Mesh = typename std::decay<decltype(pm)>::type;
  using face_descriptor = typename boost::graph_traits<Mesh>::face_descriptor;
  auto eig_p = [&](typename Context::vertex_descriptor u) {
    const auto& q = ctx.point(u);
    return Eigen::Vector3d(CGAL::to_double(q.x()), CGAL::to_double(q.y()), CGAL::to_double(q.z()));
  };
  const Eigen::Vector3d x = eig_p(v);
  if(!(l > 0))
    return false;
  std::vector<face_descriptor> faces_near;
  auto add_faces_of = [&](typename Context::vertex_descriptor u) {
    for(face_descriptor f : CGAL::faces_around_target(halfedge(u, pm), pm))
      if(f != boost::graph_traits<Mesh>::null_face() &&
         std::find(faces_near.begin(), faces_near.end(), f) == faces_near.end())
        faces_near.push_back(f);
  };
  // The vertices `p.rings` rings around v within `p.reach` x l, ring by ring.
  std::vector<typename Context::vertex_descriptor> near{v};
  add_faces_of(v);
  for(std::size_t ring = 0, begin = 0; ring < p.rings; ++ring) {
    const std::size_t end = near.size();
    for(std::size_t k = begin; k < end; ++k)
      for(auto u : CGAL::vertices_around_target(halfedge(near[k], pm), pm))
        if((eig_p(u) - x).norm() <= p.reach * l && std::find(near.begin(), near.end(), u) == near.end()) {
          near.push_back(u);
          add_faces_of(u);
        }
    begin = end;
  }
  const std::size_t nf = faces_near.size();
  std::vector<Eigen::Vector3d> normal(nf), centre(nf);
  for(std::size_t i = 0; i < nf; ++i) {
    const auto& n = ctx.face_normal(faces_near[i]);
    normal[i] = Eigen::Vector3d(CGAL::to_double(n.x()), CGAL::to_double(n.y()), CGAL::to_double(n.z()));
    centre[i] = Eigen::Vector3d::Zero();
    double k = 0;
    for(auto u : CGAL::vertices_around_face(halfedge(faces_near[i], pm), pm)) {
      centre[i] += eig_p(u);
      ++k;
    }
    centre[i] /= k;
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
  // A crease that curves along its line bends its sides with it
  // (`side_bending()`): each side is straightened along the crease before
  // its plane is fitted and tested, its corners lowered by k t^2 / 2 and its
  // normals turned back by rate x t, t being the distance from v along the
  // crease; at v (t = 0) nothing changes, and on flat sides k and rate are 0.
  const Eigen::Vector3d along = side_normal[0].cross(side_normal[1]).normalized();
  auto along_of = [&](const Eigen::Vector3d& y) { return (y - x).dot(along); };
  Side_bending bend[2];
  for(int s = 0; s < 2; ++s) {
    std::vector<Eigen::Vector3d> ns;
    std::vector<double> ts;
    for(std::size_t i = 0; i < nf; ++i)
      if(side[i] == s) {
        ns.push_back(normal[i]);
        ts.push_back(along_of(centre[i]));
      }
    bend[s] = side_bending(ns, ts, along, p.bending_spread * l);
  }
  auto straight = [&](int s, const Eigen::Vector3d& y) {
    if(bend[s].k == 0)
      return y;
    const double t = along_of(y);
    return Eigen::Vector3d(y - 0.5 * bend[s].k * t * t * bend[s].n);
  };
  auto straight_normal = [&](int s, std::size_t i) {
    if(bend[s].rate == Eigen::Vector3d::Zero())
      return normal[i];
    return Eigen::Vector3d((normal[i] - along_of(centre[i]) * bend[s].rate).normalized());
  };
  // The two side planes.
  Side_plane plane[2];
  for(int s = 0; s < 2; ++s) {
    std::vector<Eigen::Vector3d> q, ns, cs;
    for(std::size_t i = 0; i < nf; ++i)
      if(side[i] == s) {
        ns.push_back(straight_normal(s, i));
        cs.push_back(straight(s, centre[i]));
        for(auto u : CGAL::vertices_around_face(halfedge(faces_near[i], pm), pm)) {
          const Eigen::Vector3d y = straight(s, eig_p(u));
          if(std::find(q.begin(), q.end(), y) == q.end())
            q.push_back(y);
        }
      }
    if(!fit_side_plane(q, ns, cs, p.inlier * l, plane[s]))
      return false;
  }
  const double turn = angle(plane[0].n, plane[1].n);
  if(turn < p.min_side_angle_deg)
    return false;
  // A rounding's turn is narrow: most faces near v belong to a side (on a
  // coarse smooth surface the normals spread evenly, and most lie between).
  if(rounding) {
    const double sided = double(std::count_if(side.begin(), side.end(), [](int s) { return s >= 0; }));
    if(sided < p.rounding_sided * double(nf))
      return false;
  }
  // The sides are the crease's flanks, the extremes of the surface near v: no
  // face turns from a side plane by more than the turn and `p.side_share` of
  // it (beside a bevel two rows wide the sides found are a bevel row and a
  // flank, and the other flank lies beyond them).
  for(std::size_t i = 0; i < nf; ++i)
    for(int s = 0; s < 2; ++s)
      if(angle(normal[i], plane[s].n) > (1 + p.side_share) * turn)
        return false;
  // A sharp crease turns across the line, not on its sides: the faces of a
  // side that lie on its plane (every corner within the inlier distance) have
  // normals within a small share of the turn of it, in RMS (a coarse smooth
  // surface turns as much on each side as between the sides).
  for(int s = 0; s < 2; ++s) {
    double sum = 0;
    int count = 0, members = 0;
    for(std::size_t i = 0; i < nf; ++i) {
      if(side[i] != s)
        continue;
      ++members;
      bool on_plane = true;
      for(auto u : CGAL::vertices_around_face(halfedge(faces_near[i], pm), pm))
        on_plane = on_plane && std::abs(plane[s].residual(straight(s, eig_p(u)))) <= p.inlier * l;
      if(on_plane) {
        const double a_i = angle(straight_normal(s, i), plane[s].n);
        sum += a_i * a_i;
        ++count;
      }
    }
    if(count == 0 || std::sqrt(sum / count) > p.flat_share * turn)
      return false;
    // A rounding's flanks are flat: most of a side's faces lie on its plane
    // (on a smooth surface, such as a coarse torus, few do beyond the point).
    if(rounding && double(count) < p.rounding_on_plane * double(members))
      return false;
  }
  // Across the line: the difference of the distances to the two planes,
  // scaled to a length (positive on side 1's part, negative on side 0's);
  // the distance to a side's plane is that of the straightened corner.
  auto residual = [&](int s, const Eigen::Vector3d& y) { return plane[s].residual(straight(s, y)); };
  const double sigma = (std::max)(plane[0].sigma, plane[1].sigma);
  const double across_scale = (plane[0].n - plane[1].n).norm();
  const double cut = (std::max)(p.cut * l, 3 * sigma), tolerance = (std::max)(p.plane_tolerance * l, 2 * sigma);
  bool any_cut = false, rounded = false;
  for(std::size_t i = 0; i < nf; ++i) {
    double lo = 0, hi = 0;
    for(auto u : CGAL::vertices_around_face(halfedge(faces_near[i], pm), pm)) {
      const Eigen::Vector3d y = eig_p(u);
      const double s = (residual(0, y) - residual(1, y)) / across_scale;
      lo = (std::min)(lo, s);
      hi = (std::max)(hi, s);
    }
    if(lo >= -cut || hi <= cut)
      continue; // not cut by the line
    any_cut = true;
    // A sharp crease: every corner of a cut face lies on a side plane, and
    // on no other trim; a corner off both planes: a rounding.
    for(auto u : CGAL::vertices_around_face(halfedge(faces_near[i], pm), pm)) {
      if(on_other_trim(u))
        return false;
      const Eigen::Vector3d y = eig_p(u);
      rounded = rounded || (std::min)(std::abs(residual(0, y)), std::abs(residual(1, y))) > tolerance;
    }
  }
  if(!any_cut || rounded != rounding)
    return false; // the crease runs along the path's edges, or it is not the kind looked for
  direction = plane[0].n.cross(plane[1].n).normalized();
  if(std::abs(direction.dot(tangent.normalized())) < std::cos(p.max_tangent_deg / deg))
    return false;
  // The point of the line nearest to x: x + alpha n0 + beta n1 on both planes.
  const double c01 = plane[0].n.dot(plane[1].n);
  Eigen::Matrix2d m;
  m << 1, c01, c01, 1;
  const Eigen::Vector2d rhs(-plane[0].residual(x), -plane[1].residual(x));
  const Eigen::Vector2d ab = m.inverse() * rhs;
  foot = x + ab[0] * plane[0].n + ab[1] * plane[1].n;
  if(!rounded)
    return true;
  // A rounding (or a bevel the mesh cuts through its faces) meets the line
  // off the surface: its crease is where the surface comes nearest to the
  // line, in the cross-section through x (`nearest_on_section()`).
  std::vector<std::vector<Eigen::Vector3d>> polygons;
  for(face_descriptor f : faces_near) {
    polygons.emplace_back();
    for(auto u : CGAL::vertices_around_face(halfedge(f, pm), pm))
      polygons.back().push_back(eig_p(u));
  }
  return nearest_on_section(polygons, x, direction, foot, foot);
}

/// The crease line at `v` (`crease_line_fit()`), a sharp one over the
/// faces near `v` or else, with `p.roundings`, a rounded one over the faces
/// `p.rounding_rings` rings around it (a rounding two rows wide holds no
/// flank face within one ring of its middle).
template <class Context, class Other_trim>
bool crease_line(const Context& ctx, typename Context::vertex_descriptor v, const Eigen::Vector3d& tangent, double l,
                 const Crease_line_parameters& p, const Other_trim& on_other_trim, Eigen::Vector3d& foot,
                 Eigen::Vector3d& direction)
{
  if(crease_line_fit(ctx, v, tangent, l, p, false, on_other_trim, foot, direction))
    return true;
  if(!p.roundings)
    return false;
  Crease_line_parameters wide = p;
  wide.rings = p.rounding_rings;
  wide.reach = p.rounding_reach;
  if(crease_line_fit(ctx, v, tangent, l, wide, true, on_other_trim, foot, direction))
    return true;
  wide.side_share = p.rounding_narrow_share;
  return crease_line_fit(ctx, v, tangent, l, wide, true, on_other_trim, foot, direction);
}

/// The foot of `v` on its crease line (see `crease_line()`), if it is at least
/// `p.min_move` and at most `p.max_move` x `l` away from `v`.
template <class Context, class Other_trim>
bool crease_line_foot(const Context& ctx, typename Context::vertex_descriptor v, const Eigen::Vector3d& tangent,
                      double l, const Crease_line_parameters& p, const Other_trim& on_other_trim, Eigen::Vector3d& foot)
{
  Eigen::Vector3d y, direction;
  if(!crease_line(ctx, v, tangent, l, p, on_other_trim, y, direction))
    return false;
  const auto& q = ctx.point(v);
  const double move = (y - Eigen::Vector3d(CGAL::to_double(q.x()), CGAL::to_double(q.y()), CGAL::to_double(q.z()))).norm();
  if(!(move >= p.min_move * l) || move > p.max_move * l)
    return false;
  foot = y;
  return true;
}

/*!
  Where a crease trim whose crease line passes through `y` with direction
  `u` ends at border vertex `v`: the point `end` of the border nearest to the
  line, walking along the border from `v` either way for at most
  `p.max_move` x `l`, if it is at least `p.min_move` x `l` nearer to the line
  than `v`. `passed` are the border vertices between `v` and `end`, in order,
  followed by the vertex that ends the border edge holding `end`: the caller
  spreads the passed ones between `end` and that vertex, so that the border
  keeps its order. `end` stays short of the vertex ending its edge, and
  past `v` off the vertex starting it, by `1 - border_share` of the edge
  (a passed vertex keeps a place between them), and the walk does not pass a vertex for
  which `blocked(w)` holds (a junction: it keeps its place).
*/
template <class Context, class Blocked>
bool crease_end_on_border(const Context& ctx, typename Context::vertex_descriptor v, const Eigen::Vector3d& y,
                          const Eigen::Vector3d& u, double l, const Crease_line_parameters& p, double border_share,
                          const Blocked& blocked, Eigen::Vector3d& end,
                          std::vector<typename Context::vertex_descriptor>& passed)
{
  const auto& pm = ctx.mesh();
  using Mesh = typename std::decay<decltype(pm)>::type;
  using vertex_descriptor = typename Context::vertex_descriptor;
  using halfedge_descriptor = typename boost::graph_traits<Mesh>::halfedge_descriptor;
  auto eig_p = [&](vertex_descriptor w) {
    const auto& q = ctx.point(w);
    return Eigen::Vector3d(CGAL::to_double(q.x()), CGAL::to_double(q.y()), CGAL::to_double(q.z()));
  };
  auto off_line = [&](const Eigen::Vector3d& z) {
    const Eigen::Vector3d r = z - y;
    return (r - r.dot(u) * u).norm();
  };
  const Eigen::Vector3d x = eig_p(v);
  const double start = off_line(x);
  double best = start;
  for(int way = 0; way < 2; ++way) {
    // The border halfedge leaving v (forward) or entering it (backward).
    halfedge_descriptor h = boost::graph_traits<Mesh>::null_halfedge();
    for(halfedge_descriptor hd : CGAL::halfedges_around_target(halfedge(v, pm), pm)) {
      const halfedge_descriptor b = way == 0 ? opposite(hd, pm) : hd; // b: source v (way 0), target v (way 1)
      if(CGAL::is_border(b, pm))
        h = b;
    }
    if(h == boost::graph_traits<Mesh>::null_halfedge())
      continue;
    std::vector<vertex_descriptor> walked;
    double length = 0;
    vertex_descriptor a = v;
    while(length < p.max_move * l) {
      const vertex_descriptor b = way == 0 ? target(h, pm) : source(h, pm);
      if(b == v)
        break;
      const bool stop = blocked(b);
      const Eigen::Vector3d pa = eig_p(a), e = eig_p(b) - pa;
      const Eigen::Vector3d pe = e - e.dot(u) * u, r = pa - y, pr = r - r.dot(u) * u;
      if(pe.squaredNorm() > 0) {
        // Past v, the end keeps off the vertex it passed as well.
        const double low = a == v ? 0.0 : 1 - border_share;
        double s = (std::max)(low, (std::min)(border_share, -pr.dot(pe) / pe.squaredNorm()));
        s = (std::min)(s, (p.max_move * l - length) / e.norm()); // within reach of v
        if(s < low)
          break;
        const Eigen::Vector3d z = pa + (std::max)(0.0, s) * e;
        if(off_line(z) < best - 1e-12 * l) {
          best = off_line(z);
          end = z;
          passed = walked;
          passed.push_back(b);
        }
      }
      if(stop)
        break;
      length += (eig_p(b) - pa).norm();
      walked.push_back(b);
      a = b;
      h = way == 0 ? next(h, pm) : prev(h, pm);
    }
  }
  return start - best >= p.min_move * l;
}

} // namespace internal
} // namespace FlowRep
} // namespace CGAL

#endif // CGAL_FLOWREP_INTERNAL_TRIM_CREASE_LINE_H
