// SPDX-License-Identifier: GPL-3.0-or-later
// Copyright (c) 2026 The FlowRep developers.
#ifndef CGAL_FLOWREP_INTERNAL_OPTIMIZER_STATE_CORE_H
#define CGAL_FLOWREP_INTERNAL_OPTIMIZER_STATE_CORE_H

/// \file internal/optimizer_state_core.h
/// The shared core of the optimizer's network state: the candidate
/// flowlines, the working ids of the curves over `Curve_network` ids, the
/// measures and the region errors (d_c, §5.1), and the geometry queries every
/// job of the optimizer uses. The jobs are layered on it, one header each (see
/// `internal/Optimizer_network_state.h`). Not part of the API.

#include <CGAL/FlowRep/Curve_network.h>
#include <CGAL/FlowRep/Mesh_context.h>
#include <CGAL/FlowRep/Network_optimizer_options.h>
#include <CGAL/FlowRep/internal/optimizer_measures.h>
#include <CGAL/FlowRep/internal/worker_pool.h>

#include <CGAL/assertions.h>
#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/iterator.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <set>
#include <utility>
#include <vector>

namespace CGAL {
namespace FlowRep {
namespace internal {

template <class PolygonMesh, class VertexPointMap, class GeomTraits>
class Optimizer_state_core
{
protected:
  using GT = boost::graph_traits<PolygonMesh>;

public:
  using Context = Mesh_context<PolygonMesh, VertexPointMap, GeomTraits>;
  using Network = Curve_network<PolygonMesh, VertexPointMap, GeomTraits>;
  using Measures = Optimizer_measures<PolygonMesh, VertexPointMap, GeomTraits>;
  using vertex_descriptor = typename GT::vertex_descriptor;
  using halfedge_descriptor = typename GT::halfedge_descriptor;
  using edge_descriptor = typename GT::edge_descriptor;
  using face_descriptor = typename GT::face_descriptor;
  using Path = std::vector<vertex_descriptor>;
  using Path_measures = Measures;
  static constexpr std::size_t npos = std::size_t(-1);

  struct Candidate
  {
    Path vertices;
    bool closed = false;
    int strand = -1;
  };

  Optimizer_state_core(const Context& ctx, Network& network, double d_max, const Network_optimizer_options& options)
      : m_ctx(ctx), m_mesh(ctx.mesh()), m_net(network), m_options(d_max, options),
        m_h(double(ctx.mean_edge_length())),
        m_edge_candidate(ctx.number_of_edges(), npos),
        m_faces(ctx.number_of_faces()),
        m_measures(ctx, network, m_options)
  {
    for(face_descriptor f : faces(m_mesh))
      m_faces[ctx.index(f)] = f;
    m_vertices.resize(ctx.number_of_vertices());
    for(vertex_descriptor v : vertices(m_mesh))
      m_vertices[ctx.index(v)] = v;
    // curves already in the network are kept fixed (treated like trims)
    for(std::size_t id : m_net.curve_ids())
      register_existing(id);
  }

  const Optimizer_settings& options() const { return m_options; }
  /// Changes d_max (the d_max hierarchy coarsens the network level by level;
  /// doc/design_decisions.md, "d_max hierarchy"). Cached d_c values stay valid.
  void set_d_max(double d_max)
  {
    m_options.d_max = d_max;
    m_measures.forget_d_max_dependent_values();
  }
  const Network& network() const { return m_net; }
  const Context& context() const { return m_ctx; }

  /*!
    The d_max hierarchy built top-down (doc/design_decisions.md, "d_max hierarchy"):
    makes every live flowline fixed (never removed, shortened or moved again, like a
    trim) and lets refinement try again the candidates that have no live curve (the
    ones the simplification removed). Returns the working ids it locked.
  */
  std::vector<std::size_t> lock_flowlines()
  {
    const std::vector<std::size_t> ids = flowline_ids();
    for(std::size_t w : ids)
      m_info[w].fixed = true;
    for(std::size_t c = 0; c < m_candidates.size(); ++c) {
      const std::size_t w = m_candidate_curve[c];
      if(w == npos || w >= m_info.size() || !m_info[w].alive)
        m_candidate_tried[c] = 0;
    }
    return ids;
  }

  // ------------------------------------------------------------------ input
  template <class Range>
  void add_candidate(const Range& vertices, bool closed, int strand)
  {
    Candidate c;
    c.vertices.assign(vertices.begin(), vertices.end());
    c.closed = closed;
    if(c.closed && c.vertices.size() > 1 && c.vertices.front() == c.vertices.back())
      c.vertices.pop_back();
    c.strand = strand;
    if(c.vertices.size() < (c.closed ? 3u : 2u))
      return;
    m_candidates.push_back(std::move(c));
  }

  void finish_candidates()
  {
    m_candidate_curve.assign(m_candidates.size(), npos);
    m_candidate_tried.assign(m_candidates.size(), 0);
    for(std::size_t c = 0; c < m_candidates.size(); ++c) {
      const Candidate& cand = m_candidates[c];
      for(std::size_t i = 0; i + 1 < cand.vertices.size() + (cand.closed ? 1 : 0); ++i) {
        const auto hb = halfedge(cand.vertices[i], cand.vertices[(i + 1) % cand.vertices.size()], m_mesh);
        if(hb.second)
          m_edge_candidate[m_ctx.index(edge(hb.first, m_mesh))] = c;
      }
    }
    std::vector<Path> probes;
    std::vector<bool> closed;
    std::vector<int> strands;
    for(const Candidate& c : m_candidates) {
      probes.push_back(c.vertices);
      closed.push_back(c.closed);
      strands.push_back(c.strand);
    }
    m_measures.set_probes(std::move(probes), std::move(closed), std::move(strands));
  }

  // ------------------------------------------------------------------ curves
  std::size_t number_of_flowlines() const { return flowline_ids().size(); }
  std::size_t number_of_trims() const
  {
    std::size_t n = 0;
    for(std::size_t w = 0; w < m_info.size(); ++w)
      n += (m_info[w].alive && m_info[w].fixed) ? 1 : 0;
    return n;
  }
  std::size_t number_of_regions() const { return m_net.number_of_regions(); }

  /// Working ids of the live optimizable flowlines, increasing.
  std::vector<std::size_t> flowline_ids() const
  {
    std::vector<std::size_t> ids;
    for(std::size_t w = 0; w < m_info.size(); ++w)
      if(m_info[w].alive && !m_info[w].fixed)
        ids.push_back(w);
    return ids;
  }
  bool is_alive_flowline(std::size_t w) const { return w < m_info.size() && m_info[w].alive && !m_info[w].fixed; }
  const Network_curve<PolygonMesh>& curve(std::size_t w) const { return m_net.curve(m_info[w].net); }
  std::size_t network_id(std::size_t w) const { return m_info[w].net; }
  std::size_t working_id(std::size_t net_id) const { return m_working_of_net[net_id]; }
  std::size_t candidate_of(std::size_t w) const { return m_info[w].candidate; }
  const std::vector<Candidate>& candidates() const { return m_candidates; }

  // ------------------------------------------------------------------ regions
  double region_error(std::size_t r) { return m_measures.region_error(r); }
  bool region_used_fallback(std::size_t r) { return m_measures.region_used_fallback(r); }

  std::vector<std::size_t> uncovered_regions()
  {
    std::vector<std::size_t> out;
    prefetch_region_errors(m_net.region_ids());
    for(std::size_t r : m_net.region_ids())
      if(!(region_error(r) < m_options.d_max))
        out.push_back(r);
    return out;
  }

  double max_region_error()
  {
    double m = 0;
    for(std::size_t r : m_net.region_ids())
      m = (std::max)(m, region_error(r));
    return m;
  }

  std::size_t region_of_face_index(std::size_t fi) const { return m_net.region_of(m_faces[fi]); }

  std::vector<Optimizer_region_note> regions_above(double limit)
  {
    std::vector<Optimizer_region_note> out;
    for(std::size_t r : m_net.region_ids()) {
      const double e = region_error(r);
      if(e < limit)
        continue;
      Optimizer_region_note n;
      n.representative_face = representative_face(r);
      n.faces = m_net.faces_of_region(r).size();
      n.error = e;
      out.push_back(n);
    }
    return out;
  }

  /// `max_error_of()`, the uncached d_c computed on `Network_optimizer_options::threads` threads first.
  double max_error_prefetched(const std::vector<std::size_t>& regions)
  {
    prefetch_region_errors(regions);
    return max_error_of(regions);
  }

  /// `Network_optimizer_options::threads`, 0 resolved to the hardware's.
  unsigned thread_count() const { return resolve_thread_count(m_options.threads); }

  double max_error_of(const std::vector<std::size_t>& regions)
  {
    double m = 0;
    for(std::size_t r : regions)
      m = (std::max)(m, region_error(r));
    return m;
  }

protected:
  struct Info
  {
    bool alive = false;
    bool fixed = false;                 // trim or pre-existing curve: never edited
    std::size_t net = npos;             // current Curve_network id
    std::size_t candidate = npos;       // source candidate flowline
    std::size_t begin = 0, end = 0;     // current range in the candidate's vertices (open)
    std::size_t keep_first = 0, keep_last = 0; // §7.1.3 protected (spanning) section
    bool interior_end[2] = {false, false};     // §7.2.2 end interior to a composite
  };

  void register_existing(std::size_t id)
  {
    Info info;
    info.alive = true;
    info.fixed = true;
    info.net = id;
    m_info.push_back(info);
    set_working(id, m_info.size() - 1);
  }

  void set_working(std::size_t net, std::size_t w)
  {
    if(m_working_of_net.size() <= net)
      m_working_of_net.resize(net + 1, npos);
    m_working_of_net[net] = w;
  }

  /// Computes ahead, on `thread_count()` threads, the d_c of `regions` that
  /// `region_error()` will ask for (only what is not cached): the same values, sooner.
  void prefetch_region_errors(const std::vector<std::size_t>& regions)
  {
    const unsigned threads = thread_count();
    if(threads < 2)
      return;
    m_measures.prefetch({}, regions, threads);
  }

  // --------------------------------------------------------- geometry
  void add_path_regions(const Path& p, bool closed, std::set<std::size_t>& rs) const
  {
    const std::size_t n = p.size();
    if(n < 2)
      return;
    for(std::size_t i = 0; i + 1 < n + (closed ? 1 : 0); ++i) {
      const auto hb = halfedge(p[i], p[(i + 1) % n], m_mesh);
      if(!hb.second)
        continue;
      rs.insert(m_net.region_of(face(hb.first, m_mesh)));
      rs.insert(m_net.region_of(face(opposite(hb.first, m_mesh), m_mesh)));
    }
  }

  std::vector<std::size_t> regions_beside(std::size_t w) const
  {
    std::set<std::size_t> rs;
    add_path_regions(curve(w).vertices, curve(w).closed, rs);
    rs.erase(Network::null_region);
    return std::vector<std::size_t>(rs.begin(), rs.end());
  }

  /// Working ids of the curves with an edge on a face of `regions`, increasing:
  /// found from the regions' faces, or from the curves' edges when the network
  /// has fewer edges than the regions have faces (the same set: an edge is on
  /// a face of a region iff one of its two faces is in the region).
  std::vector<std::size_t> curves_bounding(const std::vector<std::size_t>& regions) const
  {
    std::size_t faces = 0, edges = 0;
    for(std::size_t r : regions)
      faces += m_net.faces_of_region(r).size();
    const std::vector<std::size_t> ids = m_net.curve_ids();
    for(std::size_t id : ids)
      edges += m_net.curve_edges(id).size();
    std::set<std::size_t> ws;
    if(edges < faces) {
      auto in_regions = [&](face_descriptor f) {
        const std::size_t r = m_net.region_of(f);
        return r != Network::null_region && std::find(regions.begin(), regions.end(), r) != regions.end();
      };
      for(std::size_t id : ids)
        for(edge_descriptor e : m_net.curve_edges(id))
          if(in_regions(face(halfedge(e, m_mesh), m_mesh)) || in_regions(face(opposite(halfedge(e, m_mesh), m_mesh), m_mesh))) {
            ws.insert(m_working_of_net[id]);
            break;
          }
    } else {
      for(std::size_t r : regions)
        for(face_descriptor f : m_net.faces_of_region(r))
          for(halfedge_descriptor h : CGAL::halfedges_around_face(halfedge(f, m_mesh), m_mesh))
            for(std::size_t id : m_net.curves_on_edge(edge(h, m_mesh)))
              ws.insert(m_working_of_net[id]);
    }
    return std::vector<std::size_t>(ws.begin(), ws.end());
  }

  std::size_t representative_face(std::size_t r) const
  {
    std::size_t m = npos;
    for(face_descriptor f : m_net.faces_of_region(r))
      m = (std::min)(m, m_ctx.index(f));
    return m;
  }

  /// Tangent at end `side` of `w`, pointing into the curve, averaged over tangent_length · h.
  std::array<double, 3> end_tangent(std::size_t w, int side) const
  {
    const Path& p = curve(w).vertices;
    const std::size_t n = p.size();
    const vertex_descriptor v0 = side == 0 ? p.front() : p.back();
    const double reach = m_options.tangent_length * m_h;
    double acc = 0;
    vertex_descriptor far = v0;
    for(std::size_t k = 1; k < n; ++k) {
      const vertex_descriptor a = side == 0 ? p[k - 1] : p[n - k];
      const vertex_descriptor b = side == 0 ? p[k] : p[n - 1 - k];
      acc += distance(a, b);
      far = b;
      if(acc >= reach)
        break;
    }
    const auto a = m_ctx.point(v0), b = m_ctx.point(far);
    return {CGAL::to_double(b.x() - a.x()), CGAL::to_double(b.y() - a.y()), CGAL::to_double(b.z() - a.z())};
  }

  static double cosine(const std::array<double, 3>& a, const std::array<double, 3>& b)
  {
    const double la = std::sqrt(a[0] * a[0] + a[1] * a[1] + a[2] * a[2]);
    const double lb = std::sqrt(b[0] * b[0] + b[1] * b[1] + b[2] * b[2]);
    if(!(la > 0) || !(lb > 0))
      return 1;
    return (a[0] * b[0] + a[1] * b[1] + a[2] * b[2]) / (la * lb);
  }

  double squared_distance(vertex_descriptor u, vertex_descriptor v) const
  {
    const auto a = m_ctx.point(u), b = m_ctx.point(v);
    const double dx = CGAL::to_double(a.x() - b.x()), dy = CGAL::to_double(a.y() - b.y()),
                 dz = CGAL::to_double(a.z() - b.z());
    return dx * dx + dy * dy + dz * dz;
  }
  double distance(vertex_descriptor u, vertex_descriptor v) const { return std::sqrt(squared_distance(u, v)); }

  static bool same_set(std::vector<std::size_t> a, std::vector<std::size_t> b)
  {
    std::sort(a.begin(), a.end());
    std::sort(b.begin(), b.end());
    return a == b;
  }

  const Context& m_ctx;
  const PolygonMesh& m_mesh;
  Network& m_net;
  Optimizer_settings m_options;
  double m_h;
  std::vector<Candidate> m_candidates;
  std::vector<std::size_t> m_edge_candidate;
  std::vector<std::size_t> m_candidate_curve;
  std::vector<char> m_candidate_tried;
  std::vector<Info> m_info;
  std::vector<std::size_t> m_working_of_net;
  std::vector<face_descriptor> m_faces;
  std::vector<vertex_descriptor> m_vertices;
  Measures m_measures;
};

} // namespace internal
} // namespace FlowRep
} // namespace CGAL

#endif // CGAL_FLOWREP_INTERNAL_OPTIMIZER_STATE_CORE_H
