// SPDX-License-Identifier: GPL-3.0-or-later
// Copyright (c) 2026 The FlowRep developers.
#ifndef CGAL_FLOWREP_DESCRIPTIVENESS_H
#define CGAL_FLOWREP_DESCRIPTIVENESS_H

/// \file descriptiveness.h
/// \ingroup PkgFlowRepRef
/// Cycle descriptiveness d_c (thesis §5.1; doc/design_decisions.md, "Network
/// model and measures") of the regions of a `Curve_network`, and its restricted
/// variant used for dominance (§5.2.2).

#include <CGAL/FlowRep/Curve_network.h>
#include <CGAL/FlowRep/Network_summary.h>
#include <CGAL/FlowRep/internal/descriptiveness_impl.h>
#include <CGAL/FlowRep/internal/network_geometry.h>
#include <CGAL/FlowRep/internal/region_view.h>

#include <algorithm>
#include <cstddef>
#include <utility>
#include <vector>

namespace CGAL {
namespace FlowRep {

/*!
  \ingroup PkgFlowRepRef
  Settings of the cycle descriptiveness d_c (§5.1). All angles in degrees.
*/
struct Descriptiveness_options
{
  /// Percentile of the per-vertex errors taken per strand (§5.1). Unit: percent; default 90.
  double percentile = 90.0;
  /// The planarity fallback is used when the share of the region's interior
  /// vertices that got no prediction is strictly greater than this (§5.1:
  /// "more than a third"). Unitless; default 1/3.
  double fallback_unpredicted_fraction = 1.0 / 3.0;
  /// d_c of a region without any boundary vertex (a whole closed surface,
  /// doc/design_decisions.md, "Network model and measures"). Unit: degrees;
  /// default 180.
  double no_boundary_error_deg = 180.0;
  /// Weigh face normals by face area in the region-restricted vertex normals and
  /// in the fallback's mean normal. The thesis takes a plain mean. Default `false`.
  bool area_weighted_normals = false;
  /// Where a probe run ends on a crease (a trim curve that is not on the mesh
  /// border), take Eq. 5.1's end normal one row in, at the run's first interior
  /// vertex (the mean of its region faces), instead of from the region's faces
  /// at the crease vertex: on a mesh whose faces cut through a crease those faces
  /// straddle it (doc/design_decisions.md, "End normals at a crease, one row
  /// in"). `false` is the thesis' "normals at the cycle intersections"
  /// everywhere. Default `true`.
  bool crease_end_normals_inside = true;
};

/*!
  \ingroup PkgFlowRepRef
  The result of a d_c evaluation, with the bookkeeping behind it.
*/
struct Descriptiveness_result
{
  double error_deg = 0;          ///< d_c, degrees
  bool has_boundary = true;      ///< `false`: the region has no boundary vertex, d_c = `no_boundary_error_deg`
  bool used_fallback = false;    ///< the planarity fallback decided d_c (§5.1)
  double fallback_error_deg = 0; ///< the fallback's value, when it was used
  std::size_t interior_vertices = 0;  ///< region vertices on no network edge and not on the mesh border
  std::size_t boundary_vertices = 0;  ///< region vertices on a network edge or the mesh border
  std::size_t predicted_vertices = 0; ///< interior vertices with at least one prediction
  std::size_t predictions = 0;        ///< number of (vertex, run) predictions
  std::size_t runs = 0;               ///< boundary-to-boundary probe runs used
  /// (strand key, percentile error) per strand; see `Flowline_probes::strand_key()`.
  std::vector<std::pair<std::size_t, double>> strand_errors;
};

/*!
  \ingroup PkgFlowRepRef

  The probe flowlines of d_c (doc/design_decisions.md, "Network model and
  measures"): all reliable flowlines, in the network or not, as vertex paths with
  strand ids, indexed by vertex so that a region finds the probes through its
  interior in time proportional to its size. Build it once per set of reliable
  flowlines and reuse it for every region. Keeps copies of the paths; independent
  of any `Curve_network`.
*/
template <class PolygonMesh>
class Flowline_probes
{
public:
  /// A probe flowline as given to the constructor.
  using Curve = Network_curve<PolygonMesh>;
  /// Vertex of the mesh.
  using vertex_descriptor = typename boost::graph_traits<PolygonMesh>::vertex_descriptor;
  /// Face of the mesh.
  using face_descriptor = typename boost::graph_traits<PolygonMesh>::face_descriptor;

  /// Indexes `flowlines` (a range of `Network_curve<PolygonMesh>`) on the mesh of `ctx` (a `Mesh_context`).
  template <class Context, class CurveRange>
  Flowline_probes(const Context& ctx, const CurveRange& flowlines)
  {
    for(const auto& c : flowlines) {
      if(c.vertices.empty())
        continue;
      m_paths.push_back(c.vertices);
      m_closed.push_back(c.closed && c.vertices.size() >= 3);
      m_strand.push_back(c.strand);
      // Cumulative arc length; a closed path also stores the closing edge's end.
      std::vector<double> arc(1, 0.0);
      const std::size_t n = c.vertices.size();
      const std::size_t ne = m_closed.back() ? n : n - 1;
      for(std::size_t i = 0; i < ne; ++i) {
        const auto a = internal::Vec3::from(ctx.point(c.vertices[i]));
        const auto b = internal::Vec3::from(ctx.point(c.vertices[(i + 1) % n]));
        arc.push_back(arc.back() + (b - a).norm());
      }
      m_arc.push_back(std::move(arc));
    }
    // CSR index: vertex -> (probe, position).
    const std::size_t nv = ctx.number_of_vertices();
    m_offset.assign(nv + 1, 0);
    for(const auto& path : m_paths)
      for(vertex_descriptor v : path)
        ++m_offset[ctx.index(v) + 1];
    for(std::size_t i = 0; i < nv; ++i)
      m_offset[i + 1] += m_offset[i];
    m_occ.resize(m_offset[nv]);
    m_first.assign(1, 0);
    for(const auto& path : m_paths)
      m_first.push_back(m_first.back() + path.size());
    std::vector<std::size_t> fill(m_offset.begin(), m_offset.end() - 1);
    for(std::size_t p = 0; p < m_paths.size(); ++p)
      for(std::size_t i = 0; i < m_paths[p].size(); ++i)
        m_occ[fill[ctx.index(m_paths[p][i])]++] = std::make_pair(p, i);
    // vertex normals over all faces, plain and area-weighted (§5.1): the two
    // sums of internal::mean_face_normal() in one pass over the stars, which
    // are kept (the faces around each vertex, in the order of the circulator)
    for(int w = 0; w < 2; ++w)
      m_normal[w].resize(nv);
    const auto all = [](const auto&) { return true; };
    m_star_first.assign(nv + 1, 0);
    for(vertex_descriptor v : vertices(ctx.mesh()))
      internal::for_each_face_normal(ctx, v, all, [&](const internal::Vec3&, auto) { ++m_star_first[ctx.index(v) + 1]; });
    for(std::size_t i = 0; i < nv; ++i)
      m_star_first[i + 1] += m_star_first[i];
    m_star_face.resize(m_star_first[nv]);
    for(vertex_descriptor v : vertices(ctx.mesh())) {
      internal::Vec3 plain, weighted;
      std::size_t k = m_star_first[ctx.index(v)];
      internal::for_each_face_normal(ctx, v, all, [&](const internal::Vec3& n, face_descriptor f) {
        plain += n;
        weighted += n * CGAL::to_double(ctx.face_area(f));
        m_star_face[k++] = f;
      });
      m_normal[0][ctx.index(v)] = plain.normalized();
      m_normal[1][ctx.index(v)] = weighted.normalized();
    }
    // the same normals in probe order, so that a run reads them one after the other
    for(int w = 0; w < 2; ++w) {
      m_position_normal[w].reserve(m_first.back());
      for(const auto& path : m_paths)
        for(vertex_descriptor v : path)
          m_position_normal[w].push_back(m_normal[w][ctx.index(v)]);
    }
  }

  /// Number of probe flowlines.
  std::size_t size() const { return m_paths.size(); }
  /// Vertex path of probe `p`.
  const std::vector<vertex_descriptor>& path(std::size_t p) const { return m_paths[p]; }
  /// `true` if probe `p` is a closed loop.
  bool closed(std::size_t p) const { return m_closed[p] != 0; }
  /// Strand id of probe `p` as given (-1 = none).
  std::size_t strand(std::size_t p) const { return m_strand[p]; }
  /// Key used to group predictions per strand: the strand id, or, for a probe
  /// without strand, a key of its own (`~p`), so that it forms a strand by itself.
  std::size_t strand_key(std::size_t p) const { return m_strand[p] == std::size_t(-1) ? ~p : m_strand[p]; }

  /// Arc length from vertex 0 to position `k` of probe `p`; for closed probes
  /// `k` may be any integer (positions are taken modulo the length, turns add the perimeter).
  double arc(std::size_t p, long long k) const
  {
    const auto& a = m_arc[p];
    if(!closed(p))
      return a[std::size_t(k)];
    const long long n = (long long)m_paths[p].size();
    long long turns = 0;
    const std::size_t r = internal::wrap_position(k, n, &turns); // k = turns · n + r
    return a[r] + double(turns) * a.back();
  }

  /// A range of (probe, position) pairs.
  struct Occurrence_range
  {
    const std::pair<std::size_t, std::size_t>* first; ///< first (probe, position) pair
    const std::pair<std::size_t, std::size_t>* last;  ///< past the last pair
    /// Start of the range.
    const std::pair<std::size_t, std::size_t>* begin() const { return first; }
    /// End of the range.
    const std::pair<std::size_t, std::size_t>* end() const { return last; }
    /// Number of pairs.
    std::size_t size() const { return std::size_t(last - first); }
  };

  /// The (probe, position) pairs at the vertex of index `vertex_index`.
  Occurrence_range occurrences(std::size_t vertex_index) const
  {
    const auto* base = m_occ.data();
    return Occurrence_range{base + m_offset[vertex_index], base + m_offset[vertex_index + 1]};
  }

  /// Normal of the vertex of index `vertex_index`: the normalized mean of the
  /// normals of all its faces, weighted by face area if `area_weighted`. The
  /// region-restricted normal of §5.1 of any vertex interior to a region.
  const internal::Vec3& vertex_normal(std::size_t vertex_index, bool area_weighted) const
  {
    return m_normal[area_weighted ? 1 : 0][vertex_index];
  }

  /// The normal of the vertex of index `vertex_index` restricted to the faces
  /// that `view` contains (§5.1: "that belong to the region"), normalized:
  /// `internal::region_vertex_normal()` bit for bit, with the faces around the
  /// vertex read from the stars stored here instead of a circulator. `ctx` is
  /// the context the probes were built on.
  template <class Context, class View>
  internal::Vec3 region_vertex_normal(const Context& ctx, const View& view, std::size_t vertex_index,
                                      bool area_weighted) const
  {
    internal::Vec3 s;
    for(std::size_t k = m_star_first[vertex_index]; k < m_star_first[vertex_index + 1]; ++k) {
      const face_descriptor f = m_star_face[k];
      if(view.contains(f)) {
        const internal::Vec3 n = internal::Vec3::from(ctx.face_normal(f));
        s += area_weighted ? n * CGAL::to_double(ctx.face_area(f)) : n;
      }
    }
    return s.normalized();
  }

  /// `vertex_normal()` of the vertex at position `position` of probe `p`
  /// (stored in probe order: a walk along a probe reads consecutive normals).
  const internal::Vec3& position_normal(std::size_t p, std::size_t position, bool area_weighted) const
  {
    return m_position_normal[area_weighted ? 1 : 0][m_first[p] + position];
  }

  /// Number of (probe, position) pairs over all probes.
  std::size_t number_of_occurrences() const { return m_first.back(); }
  /// A number in [0, `number_of_occurrences()`) unique to position `position` of probe `p`.
  std::size_t occurrence_id(std::size_t p, std::size_t position) const { return m_first[p] + position; }

private:
  std::vector<std::vector<vertex_descriptor>> m_paths;
  std::vector<char> m_closed;
  std::vector<std::size_t> m_strand;
  std::vector<std::vector<double>> m_arc;
  std::vector<std::size_t> m_offset;
  std::vector<std::pair<std::size_t, std::size_t>> m_occ;
  std::vector<std::size_t> m_first; // occurrence_id of position 0 of each probe, then the total
  std::vector<internal::Vec3> m_normal[2]; // by vertex index: plain, area-weighted
  std::vector<internal::Vec3> m_position_normal[2]; // by occurrence id: plain, area-weighted
  std::vector<std::size_t> m_star_first;            // CSR by vertex index into m_star_face
  std::vector<face_descriptor> m_star_face;         // the faces around each vertex
};

namespace internal {
inline Descriptiveness_result to_result(const Dc_raw& r)
{
  Descriptiveness_result o;
  o.error_deg = r.error_deg;
  o.has_boundary = r.has_boundary;
  o.used_fallback = r.used_fallback;
  o.fallback_error_deg = r.fallback_error_deg;
  o.interior_vertices = r.interior_vertices;
  o.boundary_vertices = r.boundary_vertices;
  o.predicted_vertices = r.predicted_vertices;
  o.predictions = r.predictions;
  o.runs = r.runs;
  o.strand_errors = r.strand_errors;
  return o;
}

} // namespace internal

/*!
  \ingroup PkgFlowRepRef
  Cycle descriptiveness of region `region` of `network` with all details
  (§5.1; doc/design_decisions.md, "Network model and measures"):
  - every maximal run of a probe flowline through the region's interior
    vertices that starts and ends at boundary vertices predicts the normal of
    each of its vertices by arc-length linear interpolation of the
    region-restricted normals n1, n2 at its two ends:
    n_p ∝ (d2·n1 + d1·n2)/(d1 + d2) (Eq. 5.1 with the weights of
    doc/design_decisions.md, "Network model and measures");
  - the error at a vertex is the angle between n_p and the region-restricted
    vertex normal (mean of the normals of its faces in the region, Eq. 5.2);
  - d_c is the maximum over strands of the per-strand 90th percentile;
  - if more than a third of the interior vertices got no prediction, d_c is the
    largest angle between a face normal and the region's mean face normal;
  - a region without boundary vertex has d_c = 180°.

  Interior vertices: region vertices on no network edge and not on the mesh
  border; all their faces are in the region. Boundary vertices: the others.
*/
template <class PolygonMesh, class VPM, class GT>
Descriptiveness_result compute_cycle_descriptiveness(const Curve_network<PolygonMesh, VPM, GT>& network,
                                                     std::size_t region,
                                                     const Flowline_probes<PolygonMesh>& probes,
                                                     const Descriptiveness_options& options = Descriptiveness_options())
{
  using Net = Curve_network<PolygonMesh, VPM, GT>;
  const internal::Region_view<Net> view(network, {region});
  return internal::to_result(internal::compute_descriptiveness_impl(
      network, view, probes, options, static_cast<const internal::Crossing_test<PolygonMesh>*>(nullptr)));
}

/*!
  \ingroup PkgFlowRepRef
  d_c of region `region` in degrees; see `compute_cycle_descriptiveness()`.
*/
template <class PolygonMesh, class VPM, class GT>
double cycle_descriptiveness(const Curve_network<PolygonMesh, VPM, GT>& network,
                             std::size_t region,
                             const Flowline_probes<PolygonMesh>& probes,
                             const Descriptiveness_options& options = Descriptiveness_options())
{
  return compute_cycle_descriptiveness(network, region, probes, options).error_deg;
}

/*!
  \ingroup PkgFlowRepRef
  Convenience overload taking the probe flowlines as a range of
  `Network_curve<PolygonMesh>` (indexes them on every call: prefer the
  `Flowline_probes` overload when evaluating many regions).
*/
template <class PolygonMesh, class VPM, class GT>
double cycle_descriptiveness(const Curve_network<PolygonMesh, VPM, GT>& network,
                             std::size_t region,
                             const std::vector<Network_curve<PolygonMesh>>& probe_flowlines,
                             const Descriptiveness_options& options = Descriptiveness_options())
{
  const Flowline_probes<PolygonMesh> probes(network.context(), probe_flowlines);
  return cycle_descriptiveness(network, region, probes, options);
}

/*!
  \ingroup PkgFlowRepRef
  The restricted d_c of §5.2.2: like `compute_cycle_descriptiveness()`, but
  only the runs that cross flowline `f` (doc/design_decisions.md, "Network model
  and measures": at a vertex of the run or at one of its two boundary ends, both
  pass through and their edges interleave) give predictions, and no planarity
  fallback is applied. When `predictions == 0` in the result, no crossing flowline
  gave a prediction and the caller falls back (doc/design_decisions.md, "Network
  model and measures"). `f` need not be in the network.
*/
template <class PolygonMesh, class VPM, class GT>
Descriptiveness_result restricted_cycle_descriptiveness(const Curve_network<PolygonMesh, VPM, GT>& network,
                                                        std::size_t region,
                                                        const Flowline_probes<PolygonMesh>& probes,
                                                        const Network_curve<PolygonMesh>& f,
                                                        const Descriptiveness_options& options = Descriptiveness_options())
{
  using Net = Curve_network<PolygonMesh, VPM, GT>;
  const internal::Region_view<Net> view(network, {region});
  const internal::Crossing_test<PolygonMesh> crossing(network.context(), f.vertices, f.closed);
  return internal::to_result(internal::compute_descriptiveness_impl(network, view, probes, options, &crossing));
}

/*!
  \ingroup PkgFlowRepRef
  The ordinary d_c of each region that removing curve `id` would create, without
  modifying the network (for the optimizer's "may f be removed?" test, §7.2.1):
  the regions on both sides of the edges only `id` uses, merged across them.
  One result per merged region; empty when every edge of `id` is shared with
  another curve (removing it changes no region).
*/
template <class PolygonMesh, class VPM, class GT>
std::vector<Descriptiveness_result> descriptiveness_after_removal(const Curve_network<PolygonMesh, VPM, GT>& network,
                                                                  std::size_t id,
                                                                  const Flowline_probes<PolygonMesh>& probes,
                                                                  const Descriptiveness_options& options = Descriptiveness_options())
{
  using Net = Curve_network<PolygonMesh, VPM, GT>;
  std::vector<std::size_t> freed;
  std::vector<std::vector<std::size_t>> groups;
  internal::regions_merged_by_removal(network, id, freed, groups);
  std::vector<Descriptiveness_result> out;
  for(const auto& g : groups) {
    const internal::Region_view<Net> view(network, g, freed);
    out.push_back(internal::to_result(internal::compute_descriptiveness_impl(
        network, view, probes, options, static_cast<const internal::Crossing_test<PolygonMesh>*>(nullptr))));
  }
  return out;
}

/*!
  \ingroup PkgFlowRepRef
  Full `Network_summary` of `network`: the counts of
  `summarize_network_topology()` plus d_c of every region (with `probes`) and
  their maximum.
*/
template <class PolygonMesh, class VPM, class GT>
Network_summary summarize_network(const Curve_network<PolygonMesh, VPM, GT>& network,
                                  const Flowline_probes<PolygonMesh>& probes,
                                  const Descriptiveness_options& options = Descriptiveness_options())
{
  Network_summary s = summarize_network_topology(network);
  s.errors_evaluated = true;
  for(Region_summary& rs : s.regions) {
    const Descriptiveness_result d = compute_cycle_descriptiveness(network, rs.id, probes, options);
    rs.error_deg = d.error_deg;
    rs.used_fallback = d.used_fallback;
    s.max_region_error_deg = (std::max)(s.max_region_error_deg, d.error_deg);
  }
  return s;
}

} // namespace FlowRep
} // namespace CGAL

#endif // CGAL_FLOWREP_DESCRIPTIVENESS_H
