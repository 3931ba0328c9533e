// SPDX-License-Identifier: GPL-3.0-or-later
// Copyright (c) 2026 The FlowRep developers.
#ifndef CGAL_FLOWREP_FLOWLINE_COSTS_H
#define CGAL_FLOWREP_FLOWLINE_COSTS_H

/// \file flowline_costs.h
/// \ingroup PkgFlowRepRef
/// The flowline cost p_f + d_f of thesis §5.2: projectivity (planarity,
/// geodesicity, endiness; Eqs. 5.3-5.5) and dominance (Eq. 5.6).

#include <CGAL/FlowRep/Curve_network.h>
#include <CGAL/FlowRep/descriptiveness.h>
#include <CGAL/FlowRep/internal/descriptiveness_impl.h>
#include <CGAL/FlowRep/internal/network_geometry.h>
#include <CGAL/FlowRep/internal/region_view.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <vector>

namespace CGAL {
namespace FlowRep {

/*!
  \ingroup PkgFlowRepRef
  Settings of the flowline projectivity p_f (§5.2.1; doc/design_decisions.md,
  "Network model and measures"). All angles in degrees.
*/
struct Projectivity_options
{
  /// Half-width k of the sliding window v_i .. v_{i+2k} (§5.2.1). Unit: vertices; default 5.
  std::size_t k = 5;
  /// Geodesicity cap G_m (Eq. 5.4). Unit: degrees; default 15.
  double geodesicity_cap_deg = 15.0;
  /// Descriptiveness threshold d_max; geodesicity is weighed by d_max / G_m (Eq. 5.5). Unit: degrees; default 20.
  double dmax_deg = 20.0;
  /// Endiness of an open end that terminates on a trim curve passing through it
  /// (flowline-trim T-junction, §5.2.1). Unit: degrees; default 30.
  double trim_t_endiness = 30.0;
  /// Endiness of every other open end (dangling, valence 2, flowline T, ...). Unit: degrees; default 60.
  double other_endiness = 60.0;
  /// A vertex triplet (a, b, c) whose middle vertex lies closer to the chord ac
  /// than tan(tolerance) × min(|ab|, |bc|) is (nearly) collinear and defines no
  /// plane (doc/design_decisions.md, "Network model and measures"). Unit:
  /// degrees; default 1.
  double collinearity_tolerance_deg = 1.0;
};

/// \ingroup PkgFlowRepRef
/// Planarity P(f) (Eq. 5.3) and geodesicity G(f) (Eq. 5.4) of a vertex path.
struct Planarity_geodesicity
{
  double planarity_deg = 0;   ///< P(f), degrees, in [0, 90]
  double geodesicity_deg = 0; ///< G(f), degrees, in [0, G_m]
  std::size_t windows = 0;    ///< number of sliding windows |s|
  std::size_t k = 0;          ///< window half-width actually used
};

/*!
  \ingroup PkgFlowRepRef
  Planarity and geodesicity of the vertex path `path` (closed: wraps around)
  on the mesh of `ctx` (a `Mesh_context`; its vertex normals are the surface normals).

  Windows v_i .. v_{i+2k}: every start i of an open path with at least 2k+1
  vertices, every vertex of a closed one (k reduced to (n-1)/2 if needed); an
  open path with fewer vertices uses one window from its first vertex with the
  largest k that fits; fewer than 3 vertices give P = G = 0
  (doc/design_decisions.md, "Network model and measures"). In a window, plane j
  passes through v_i, v_{i+j}, v_{i+2k} (j in [1, 2k-1]); nearly collinear
  triplets define no plane and are skipped. P_i is the mean angle between the
  side planes' normals and the central plane's normal (mean over the valid side
  planes: the 1/(k-1) of Eq. 5.3 is a typo for 1/(2k-2), doc/design_decisions.md,
  "Network model and measures"); G_i = min(angle between the surface normal at
  v_{i+k} and the central plane, G_m). A window whose central plane is undefined
  (a straight stretch) contributes P_i = G_i = 0. P(f) and G(f) are the means
  over all windows (Eqs. 5.3, 5.4).
*/
template <class Context>
Planarity_geodesicity planarity_and_geodesicity(const Context& ctx,
                                                const std::vector<typename Context::vertex_descriptor>& path,
                                                bool closed,
                                                const Projectivity_options& options = Projectivity_options())
{
  using internal::Vec3;
  Planarity_geodesicity out;
  const std::size_t n = path.size();
  if(n < 3)
    return out;
  closed = closed && n >= 3;
  std::size_t kk = options.k, starts = 0;
  if(closed) {
    kk = (std::min)(kk, (n - 1) / 2);
    starts = n;
  } else if(n >= 2 * kk + 1) {
    starts = n - 2 * kk;
  } else {
    kk = (n - 1) / 2;
    starts = 1;
  }
  if(kk == 0)
    return out;
  out.k = kk;
  out.windows = starts;
  const double tol = std::tan(options.collinearity_tolerance_deg * 3.14159265358979323846 / 180.0);
  auto P = [&](std::size_t i) { return Vec3::from(ctx.point(path[i % n])); };
  // Unit normal of the plane through a, b, c, or null when (nearly) collinear.
  auto plane = [&](const Vec3& a, const Vec3& b, const Vec3& c) {
    const Vec3 ac = c - a;
    const double lac = ac.norm();
    if(lac <= 0)
      return Vec3();
    const double dist = (b - a).cross(ac).norm() / lac;
    if(dist <= tol * (std::min)((b - a).norm(), (c - b).norm()))
      return Vec3();
    return (b - a).cross(ac).normalized();
  };
  double sum_p = 0, sum_g = 0;
  for(std::size_t i = 0; i < starts; ++i) {
    const Vec3 a = P(i), c = P(i + 2 * kk);
    const Vec3 nk = plane(a, P(i + kk), c);
    if(nk.is_null())
      continue; // straight stretch: planar and geodesic
    double s = 0;
    std::size_t m = 0;
    for(std::size_t j = 1; j < 2 * kk; ++j) {
      if(j == kk)
        continue;
      const Vec3 nj = plane(a, P(i + j), c);
      if(nj.is_null())
        continue;
      s += internal::unoriented_angle_deg(nj, nk);
      ++m;
    }
    if(m > 0)
      sum_p += s / double(m);
    // Eq. 5.4: angle between the surface normal and the central plane.
    const Vec3 ns = Vec3::from(ctx.vertex_normal(path[(i + kk) % n])).normalized();
    if(!ns.is_null()) {
      const double to_plane = internal::rad_to_deg(std::asin((std::min)(1.0, std::abs(ns.dot(nk)))));
      sum_g += (std::min)(to_plane, options.geodesicity_cap_deg);
    }
  }
  out.planarity_deg = sum_p / double(starts);
  out.geodesicity_deg = sum_g / double(starts);
  return out;
}

/*!
  \ingroup PkgFlowRepRef
  Endiness of an open flowline end at a junction of type `t` (§5.2.1;
  doc/design_decisions.md, "Network model and measures"): `trim_t_endiness` (30)
  at a flowline-trim T-junction, `other_endiness` (60) otherwise.
*/
inline double endiness_of_junction(Junction_type t, const Projectivity_options& options = Projectivity_options())
{
  return t == Junction_type::T_FLOWLINE_TRIM ? options.trim_t_endiness : options.other_endiness;
}

/// \ingroup PkgFlowRepRef
/// Which ends of a flowline are interior to a composite flowline (§7.2.2): their endiness is 0.
struct Composite_ends
{
  bool first = false; ///< the end at `vertices.front()`
  bool last = false;  ///< the end at `vertices.back()`
};

/*!
  \ingroup PkgFlowRepRef
  Endiness E of end `end` (0: first vertex, 1: last vertex) of curve `id` of
  `network` (doc/design_decisions.md, "Network model and measures"): 0 for a
  closed curve; otherwise `trim_t_endiness` (30) when a trim curve passes through
  the end vertex (the end terminates on a trim curve: a `T_FLOWLINE_TRIM`
  junction in the plain case) and `other_endiness` (60) for every other end. Ends
  interior to a composite flowline are the caller's business (`Composite_ends`).
*/
template <class PolygonMesh, class VPM, class GT>
double end_endiness(const Curve_network<PolygonMesh, VPM, GT>& network,
                    std::size_t id,
                    int end,
                    const Projectivity_options& options = Projectivity_options())
{
  const auto& c = network.curve(id);
  if(c.closed || c.vertices.empty())
    return 0;
  const auto v = end == 0 ? c.vertices.front() : c.vertices.back();
  return network.trim_passes_through(v) ? options.trim_t_endiness : options.other_endiness;
}

/// \ingroup PkgFlowRepRef
/// The terms of the flowline projectivity p_f (Eq. 5.5). Degrees.
struct Projectivity
{
  double planarity_deg = 0;           ///< P(f) (Eq. 5.3)
  double geodesicity_deg = 0;         ///< G(f) (Eq. 5.4), unweighted
  double endiness_first = 0;          ///< E_1(f)
  double endiness_last = 0;           ///< E_2(f)
  double value_deg = 0;               ///< p_f = P + (d_max / G_m) G + E_1 + E_2
};

/*!
  \ingroup PkgFlowRepRef
  p_f of a vertex path with given end costs (e.g. a candidate not yet in a
  network): p_f = P(f) + (d_max/G_m)·G(f) + E_1(f) + E_2(f) (Eq. 5.5).
*/
template <class Context>
Projectivity path_projectivity(const Context& ctx,
                               const std::vector<typename Context::vertex_descriptor>& path,
                               bool closed,
                               double endiness_first,
                               double endiness_last,
                               const Projectivity_options& options = Projectivity_options())
{
  const Planarity_geodesicity pg = planarity_and_geodesicity(ctx, path, closed, options);
  Projectivity p;
  p.planarity_deg = pg.planarity_deg;
  p.geodesicity_deg = pg.geodesicity_deg;
  p.endiness_first = closed ? 0 : endiness_first;
  p.endiness_last = closed ? 0 : endiness_last;
  p.value_deg = p.planarity_deg + options.dmax_deg / options.geodesicity_cap_deg * p.geodesicity_deg +
                p.endiness_first + p.endiness_last; // Eq. 5.5
  return p;
}

/*!
  \ingroup PkgFlowRepRef
  p_f of curve `id` of `network` (Eq. 5.5), the endiness of each end taken
  from the network (`end_endiness()`), or 0 for ends flagged in `composite`.
*/
template <class PolygonMesh, class VPM, class GT>
Projectivity flowline_projectivity(const Curve_network<PolygonMesh, VPM, GT>& network,
                                   std::size_t id,
                                   const Projectivity_options& options = Projectivity_options(),
                                   const Composite_ends& composite = Composite_ends())
{
  const auto& c = network.curve(id);
  const double e1 = composite.first ? 0.0 : end_endiness(network, id, 0, options);
  const double e2 = composite.last ? 0.0 : end_endiness(network, id, 1, options);
  return path_projectivity(network.context(), c.vertices, c.closed, e1, e2, options);
}

/*!
  \ingroup PkgFlowRepRef
  Settings of the flowline dominance d_f (§5.2.2).
*/
struct Dominance_options
{
  /// Settings of the (restricted) d_c evaluations.
  Descriptiveness_options descriptiveness;
  /// The constant of Eq. 5.6, d_f = offset - D(f). Unit: degrees; default 360.
  double offset_deg = 360.0;
};

/// \ingroup PkgFlowRepRef
/// D(f) and d_f of one flowline.
struct Dominance_result
{
  double dominance_deg = 0;   ///< D(f): the largest restricted d_c of the merged regions, degrees
  double cost_deg = 360;      ///< d_f = 360 - D(f) (Eq. 5.6), degrees
  std::size_t merged_regions = 0;   ///< regions that removing f would create
  std::size_t fallback_regions = 0; ///< of those, how many had no crossing prediction (ordinary d_c used)
  std::vector<double> region_errors_deg; ///< the error of each merged region
};

/*!
  \ingroup PkgFlowRepRef
  Dominance of network curve `id` (§5.2.2): without modifying the network,
  forms the regions that removing it would create (the regions on both sides
  of the edges used by no other curve, merged across them), evaluates in each
  the restricted d_c (`restricted_cycle_descriptiveness()`: predictions only
  along probe runs crossing the curve), or, when no crossing run gives a
  prediction there, the merged region's ordinary d_c (doc/design_decisions.md,
  "Network model and measures"). D(f) = the maximum; d_f = 360 - D(f) (Eq. 5.6).
  A curve all of whose edges are shared with other curves creates no region: D(f)
  = 0.
*/
template <class PolygonMesh, class VPM, class GT>
Dominance_result flowline_dominance(const Curve_network<PolygonMesh, VPM, GT>& network,
                                    std::size_t id,
                                    const Flowline_probes<PolygonMesh>& probes,
                                    const Dominance_options& options = Dominance_options())
{
  using Net = Curve_network<PolygonMesh, VPM, GT>;
  const auto& ctx = network.context();
  Dominance_result out;
  std::vector<std::size_t> freed;
  std::vector<std::vector<std::size_t>> groups;
  internal::regions_merged_by_removal(network, id, freed, groups);
  const auto& c = network.curve(id);
  const internal::Crossing_test<PolygonMesh> crossing(ctx, c.vertices, c.closed);
  for(const auto& g : groups) {
    const internal::Region_view<Net> view(network, g, freed);
    internal::Dc_raw r = internal::compute_descriptiveness_impl(network, view, probes, options.descriptiveness, &crossing);
    // Fall back to the merged region's ordinary d_c (doc/design_decisions.md,
    // "Network model and measures").
    if(r.predictions == 0) {
      r = internal::compute_descriptiveness_impl(network, view, probes, options.descriptiveness,
                                                 static_cast<const internal::Crossing_test<PolygonMesh>*>(nullptr));
      ++out.fallback_regions;
    }
    out.region_errors_deg.push_back(r.error_deg);
    out.dominance_deg = (std::max)(out.dominance_deg, r.error_deg);
  }
  out.merged_regions = groups.size();
  out.cost_deg = options.offset_deg - out.dominance_deg; // Eq. 5.6
  return out;
}

} // namespace FlowRep
} // namespace CGAL

#endif // CGAL_FLOWREP_FLOWLINE_COSTS_H
