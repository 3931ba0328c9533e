// SPDX-License-Identifier: GPL-3.0-or-later
// Copyright (c) 2026 The FlowRep developers.
#ifndef CGAL_FLOWREP_INTERNAL_FLOWLINE_PROJECTIVITY_H
#define CGAL_FLOWREP_INTERNAL_FLOWLINE_PROJECTIVITY_H

/// \file internal/flowline_projectivity.h
/// Flowline projectivity p_f (thesis §5.2.1, Eqs. 5.3–5.5, with DESIGN §3.9
/// and §3.10) on a bare vertex sequence. The flowline extraction uses it to
/// rank alternatives (§6.2.2, "most projectable first") before the network
/// measures (`flowline_costs.h`) exist; it implements the same definitions so
/// that the two can be unified. Not part of the API.

#include <CGAL/FlowRep/internal/flowline_mesh_data.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <vector>

namespace CGAL {
namespace FlowRep {
namespace internal {
namespace flowlines { // names of the flowline extraction, apart from other stages' helpers

struct Projectivity_parameters
{
  std::size_t k = 5;           // half window (§5.2.1)
  double geodesicity_cap = 15; // G_m in degrees (Eq. 5.4)
  double dmax = 20;            // d_max in degrees (Eq. 5.5 weight d_max / G_m)
  double endiness_trim = 30;   // open end at a flowline-trim T-junction (DESIGN §3.10)
  double endiness_other = 60;  // any other open end
  double collinear_sine = 1e-3; // triplets with sin(angle) below this define no plane (DESIGN §3.9)
};

struct Planarity_geodesicity
{
  double planarity = 0;   // P(f), Eq. 5.3, degrees
  double geodesicity = 0; // G(f), Eq. 5.4, degrees
};

/// Unit normal of the plane through a, b, c; false if the triplet is (nearly) collinear.
inline bool triplet_plane(const Vec3& a, const Vec3& b, const Vec3& c, double collinear_sine, Vec3& n)
{
  const Vec3 u = b - a, w = c - a;
  const Vec3 x = cross(u, w);
  const double lx = norm(x), lu = norm(u), lw = norm(w);
  if(!(lx > collinear_sine * lu * lw) || !(lx > 0))
    return false;
  n = (1.0 / lx) * x;
  return true;
}

/*
  P(f) and G(f) of the vertex sequence (points[i], normals[i]), i in [0, n).
  Windows v_i .. v_{i+2k}: planes through (v_i, v_{i+j}, v_{i+2k}), j in [1, 2k-1];
  P_i = mean angle between the side planes (j != k) and the central plane
  (DESIGN §3.9: the mean over the 2k-2 side planes, collinear ones skipped);
  G_i = min(angle between n(v_{i+k}) and the central plane, G_m).
  An open sequence with fewer than 2k+1 vertices uses one window with the
  largest k that fits; a closed one wraps around. Fewer than 3 vertices: 0.
*/
template <class PointAt, class NormalAt>
Planarity_geodesicity planarity_and_geodesicity(std::size_t n, bool closed, PointAt point_at, NormalAt normal_at,
                                                const Projectivity_parameters& prm)
{
  Planarity_geodesicity r;
  if(n < 3)
    return r;
  std::size_t k = prm.k;
  if(2 * k + 1 > n)
    k = (n - 1) / 2;
  if(k < 1)
    return r;
  const std::size_t windows = closed ? n : n - 2 * k;
  double sum_p = 0, sum_g = 0;
  for(std::size_t i = 0; i < windows; ++i) {
    auto at = [&](std::size_t t) { return closed ? (i + t) % n : i + t; };
    const Vec3& a = point_at(at(0));
    const Vec3& c = point_at(at(2 * k));
    Vec3 nk;
    if(!triplet_plane(a, point_at(at(k)), c, prm.collinear_sine, nk))
      continue; // a window with no valid central plane contributes 0 (DESIGN §3.9)
    double p = 0;
    std::size_t valid = 0;
    for(std::size_t j = 1; j <= 2 * k - 1; ++j) {
      if(j == k)
        continue;
      Vec3 nj;
      if(!triplet_plane(a, point_at(at(j)), c, prm.collinear_sine, nj))
        continue;
      const double t = rad_to_deg(std::acos((std::min)(1.0, std::abs(dot(nj, nk)))));
      p += t;
      ++valid;
    }
    if(valid > 0)
      sum_p += p / double(valid);
    const Vec3 nv = normalized(normal_at(at(k)));
    const double g = rad_to_deg(std::asin((std::min)(1.0, std::abs(dot(nv, nk)))));
    sum_g += (std::min)(g, prm.geodesicity_cap);
  }
  r.planarity = sum_p / double(windows);
  r.geodesicity = sum_g / double(windows);
  return r;
}

/// p_f = P + (d_max / G_m) G + E_1 + E_2 (Eq. 5.5).
inline double projectivity_cost(const Planarity_geodesicity& pg, double e1, double e2, const Projectivity_parameters& prm)
{
  return pg.planarity + prm.dmax / prm.geodesicity_cap * pg.geodesicity + e1 + e2;
}

/// p_f of a vertex path on the flattened mesh; the endiness of an open end is
/// E_trim when the end vertex is a trim vertex, E_other otherwise (DESIGN §3.10).
template <class MeshData>
double path_projectivity(const MeshData& d, const std::vector<std::size_t>& verts, bool closed,
                         const Projectivity_parameters& prm)
{
  const auto pg = planarity_and_geodesicity(
      verts.size(), closed, [&](std::size_t i) -> const Vec3& { return d.point[verts[i]]; },
      [&](std::size_t i) -> const Vec3& { return d.normal[verts[i]]; }, prm);
  double e1 = 0, e2 = 0;
  if(!closed && !verts.empty()) {
    e1 = d.vertex_is_trim[verts.front()] ? prm.endiness_trim : prm.endiness_other;
    e2 = d.vertex_is_trim[verts.back()] ? prm.endiness_trim : prm.endiness_other;
  }
  return projectivity_cost(pg, e1, e2, prm);
}

} // namespace flowlines
} // namespace internal
} // namespace FlowRep
} // namespace CGAL

#endif // CGAL_FLOWREP_INTERNAL_FLOWLINE_PROJECTIVITY_H
