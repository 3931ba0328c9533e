// SPDX-License-Identifier: GPL-3.0-or-later
// Copyright (c) 2026 The FlowRep developers.
#ifndef CGAL_FLOWREP_INTERNAL_INSTANT_FIELD_MATH_H
#define CGAL_FLOWREP_INTERNAL_INSTANT_FIELD_MATH_H

// The local operators of the extrinsic 4-RoSy orientation field and 4-PoSy
// position field of Jakob, Tarini, Panozzo, Sorkine-Hornung, "Instant
// Field-Aligned Meshes" (SIGGRAPH Asia 2015), written from the paper:
//  - §4 (orientation): two tangent directions q_i, q_j are compared through the
//    four rotations of each by multiples of 90 degrees about its own normal;
//    the extrinsic variant keeps the pair (R^a q_i, R^b q_j) of largest dot
//    product. For 4-RoSy only two candidates per side are needed (q and n x q,
//    the others being their negatives).
//  - §5 (position): each vertex carries the origin o_i of a local square
//    lattice of spacing s spanned by (q_i, n_i x q_i); two lattices are
//    compared at the point closest to both tangent planes, where the nearest
//    lattice points of each side are matched.

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <array>
#include <cmath>
#include <limits>
#include <utility>

namespace CGAL {
namespace FlowRep {
namespace internal {

using Eigen_vec3 = Eigen::Vector3d;

// Projects v onto the tangent plane of unit normal n and normalises it; keeps
// `fallback` when the projection vanishes.
inline Eigen_vec3 tangent_unit(const Eigen_vec3& v, const Eigen_vec3& n, const Eigen_vec3& fallback)
{
  Eigen_vec3 t = v - n * n.dot(v);
  const double len = t.norm();
  return len > 1e-20 ? Eigen_vec3(t / len) : fallback;
}

// Any unit tangent vector at normal n (deterministic).
inline Eigen_vec3 any_tangent(const Eigen_vec3& n)
{
  const Eigen_vec3 axis = std::abs(n.x()) < 0.9 ? Eigen_vec3(1, 0, 0) : Eigen_vec3(0, 1, 0);
  return tangent_unit(axis, n, Eigen_vec3(0, 0, 1));
}

// §4, extrinsic 4-RoSy compatibility: the representatives of the two
// 4-direction fields (q0 about n0, q1 about n1) that are closest.
// compat_orientation_4() with the rotated representatives t0 = n0 x q0 and
// t1 = n1 x q1 given (the orientation sweeps keep n x q of every vertex).
inline std::pair<Eigen_vec3, Eigen_vec3> compat_orientation_4_at(const Eigen_vec3& q0, const Eigen_vec3& t0,
                                                                 const Eigen_vec3& q1, const Eigen_vec3& t1)
{
  // the first pair (a, b) of largest |dot| in the order (q0, q1), (q0, t1),
  // (t0, q1), (t0, t1); one index k = 2 a + b, chosen by conditional moves
  const double d[4] = {q0.dot(q1), q0.dot(t1), t0.dot(q1), t0.dot(t1)};
  double best = -1;
  int bk = 0;
  for(int k = 0; k < 4; ++k) {
    const double a = std::abs(d[k]);
    bk = a > best ? k : bk;
    best = a > best ? a : best;
  }
  const Eigen_vec3& a = (bk >> 1) ? t0 : q0;
  const Eigen_vec3& b = (bk & 1) ? t1 : q1;
  return {a, b * (d[bk] < 0 ? -1.0 : 1.0)};
}

inline std::pair<Eigen_vec3, Eigen_vec3> compat_orientation_4(const Eigen_vec3& q0, const Eigen_vec3& n0, const Eigen_vec3& q1, const Eigen_vec3& n1)
{
  return compat_orientation_4_at(q0, n0.cross(q0), q1, n1.cross(q1));
}

// Angle in [0, 45] degrees between two 4-direction fields (after matching).
inline double rosy4_angle_deg(const Eigen_vec3& q0, const Eigen_vec3& n0, const Eigen_vec3& q1, const Eigen_vec3& n1)
{
  const auto m = compat_orientation_4(q0, n0, q1, n1);
  const double c = std::min(1.0, std::abs(m.first.dot(m.second)));
  return std::acos(c) * 180.0 / std::acos(-1.0);
}

// §5: the point closest (in the least-squares sense) to both tangent planes,
// near the midpoint of the two vertices.
inline Eigen_vec3 middle_point(const Eigen_vec3& p0, const Eigen_vec3& n0, const Eigen_vec3& p1, const Eigen_vec3& n1)
{
  const double n0p0 = n0.dot(p0), n0p1 = n0.dot(p1), n1p0 = n1.dot(p0), n1p1 = n1.dot(p1), n0n1 = n0.dot(n1);
  const double denom = 1.0 / (1.0 - n0n1 * n0n1 + 1e-4);
  const double l0 = 2 * (n0p1 - n0p0 - n0n1 * (n1p0 - n1p1)) * denom;
  const double l1 = 2 * (n1p0 - n1p1 - n0n1 * (n0p1 - n0p0)) * denom;
  return 0.5 * (p0 + p1) - 0.25 * (n0 * l0 + n1 * l1);
}

// Integer lattice coordinates of point p in the lattice (origin o, axes q and
// n x q, spacing s): floor (round = false) or nearest (round = true).
inline Eigen::Vector2i lattice_index(const Eigen_vec3& o, const Eigen_vec3& q, const Eigen_vec3& n, const Eigen_vec3& p, double inv_s,
                                     bool round)
{
  const Eigen_vec3 t = n.cross(q), d = p - o;
  const double u = q.dot(d) * inv_s, v = t.dot(d) * inv_s;
  return round ? Eigen::Vector2i(int(std::lround(u)), int(std::lround(v)))
               : Eigen::Vector2i(int(std::floor(u)), int(std::floor(v)));
}

inline Eigen_vec3 lattice_point(const Eigen_vec3& o, const Eigen_vec3& q, const Eigen_vec3& n, const Eigen::Vector2i& index, double s)
{
  return o + q * (index.x() * s) + n.cross(q) * (index.y() * s);
}

// §5, position_round_4: the lattice point of (o, q, n) nearest p.
inline Eigen_vec3 position_round_4(const Eigen_vec3& o, const Eigen_vec3& q, const Eigen_vec3& n, const Eigen_vec3& p, double s)
{
  return lattice_point(o, q, n, lattice_index(o, q, n, p, 1.0 / s, true), s);
}

// The matched lattice points of two neighbouring vertices (§5, extrinsic
// 4-PoSy compatibility): at the middle point m, the four lattice points around
// m of each side (floor, floor + 1 on both axes) are tried and the closest pair
// is kept. Returns their lattice indices relative to o0 (frame q0) and o1
// (frame q1); `error` receives their squared distance.
struct Position_match
{
  Eigen::Vector2i index0, index1;
  Eigen_vec3 point0, point1;
  double error = 0;
};

// compat_position_4() with the middle point `m` of the two vertices and the
// second lattice axes t0 = n0 x q0, t1 = n1 x q1 given: the smoothing sweeps
// take m from a table (it depends on the fixed points and normals only) and
// the axes from the orientation field, which no longer changes; the same
// arithmetic, so the same result.
inline Position_match compat_position_4_at(const Eigen_vec3& m, const Eigen_vec3& q0, const Eigen_vec3& t0,
                                           const Eigen_vec3& o0, const Eigen_vec3& q1, const Eigen_vec3& t1,
                                           const Eigen_vec3& o1, double s)
{
  const double inv_s = 1.0 / s;
  const Eigen_vec3 d0 = m - o0, d1 = m - o1;
  const Eigen::Vector2i f0(int(std::floor(q0.dot(d0) * inv_s)), int(std::floor(t0.dot(d0) * inv_s)));
  const Eigen::Vector2i f1(int(std::floor(q1.dot(d1) * inv_s)), int(std::floor(t1.dot(d1) * inv_s)));
  const Eigen_vec3 base0 = o0 + q0 * (f0.x() * s) + t0 * (f0.y() * s);
  const Eigen_vec3 base1 = o1 + q1 * (f1.x() * s) + t1 * (f1.y() * s);
  const Eigen_vec3 qs0 = q0 * s, ts0 = t0 * s, qs1 = q1 * s, ts1 = t1 * s;
  const std::array<Eigen_vec3, 4> x0{{base0, base0 + qs0, base0 + ts0, base0 + qs0 + ts0}};
  const std::array<Eigen_vec3, 4> x1{{base1, base1 + qs1, base1 + ts1, base1 + qs1 + ts1}};
  // the first pair of least distance, (a, b) in lexicographic order; one
  // index k = 4 a + b so that the choice compiles to conditional moves (the
  // outcome of each comparison is random, a branch on it mispredicted)
  double best = std::numeric_limits<double>::infinity();
  int bk = 0;
  for(int k = 0; k < 16; ++k) {
    const double e = (x0[k >> 2] - x1[k & 3]).squaredNorm();
    bk = e < best ? k : bk;
    best = e < best ? e : best;
  }
  const int ba = bk >> 2, bb = bk & 3;
  Position_match r;
  r.index0 = f0 + Eigen::Vector2i(ba & 1, ba >> 1);
  r.index1 = f1 + Eigen::Vector2i(bb & 1, bb >> 1);
  r.point0 = x0[ba];
  r.point1 = x1[bb];
  r.error = best;
  return r;
}

inline Position_match compat_position_4(const Eigen_vec3& p0, const Eigen_vec3& n0, const Eigen_vec3& q0, const Eigen_vec3& o0, const Eigen_vec3& p1,
                                        const Eigen_vec3& n1, const Eigen_vec3& q1, const Eigen_vec3& o1, double s)
{
  return compat_position_4_at(middle_point(p0, n0, p1, n1), q0, n0.cross(q0), o0, q1, n1.cross(q1), o1, s);
}

} // namespace internal
} // namespace FlowRep
} // namespace CGAL

#endif // CGAL_FLOWREP_INTERNAL_INSTANT_FIELD_MATH_H
