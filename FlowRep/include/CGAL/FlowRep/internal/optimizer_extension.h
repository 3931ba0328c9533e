// SPDX-License-Identifier: GPL-3.0-or-later
// Copyright (c) 2026 The FlowRep developers.
#ifndef CGAL_FLOWREP_INTERNAL_OPTIMIZER_EXTENSION_H
#define CGAL_FLOWREP_INTERNAL_OPTIMIZER_EXTENSION_H

/// \file internal/optimizer_extension.h
/// Extension of flowline ends straight on to the next curve, for the fragment
/// clean-up (internal/fragment_cleanup.h; doc/design_decisions.md, "Fragments grow
/// to the next curve"): a short flowline grows at its ends until it meets curves at
/// joints of valence 3 or more, and the ends a removal leaves dangling grow to the
/// next curve instead of being cut back (§7.2.1). Not part of the API.

#include <CGAL/FlowRep/internal/optimizer_shortening.h>

#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/iterator.h>

#include <boost/graph/graph_traits.hpp>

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
class Optimizer_extension : public Optimizer_shortening<PolygonMesh, VertexPointMap, GeomTraits>
{
  using Base = Optimizer_shortening<PolygonMesh, VertexPointMap, GeomTraits>;

protected:
  using typename Base::Info;
  using Base::beside_itself;
  using Base::cosine;
  using Base::erase_curve;
  using Base::fix_bad_ends;
  using Base::is_quad;
  using Base::m_candidates;
  using Base::m_ctx;
  using Base::m_info;
  using Base::m_mesh;
  using Base::m_net;
  using Base::m_open;
  using Base::m_options;
  using Base::set_path;

public:
  using typename Base::Path;
  using typename Base::halfedge_descriptor;
  using typename Base::vertex_descriptor;
  using Base::affected_regions;
  using Base::begin;
  using Base::commit;
  using Base::curve;
  using Base::flowline_ends_at;
  using Base::max_error_of;
  using Base::npos;
  using Base::rollback;

  using Base::Base;

  /*!
    design_decisions "Fragments grow to the next curve": lengthens the open
    flowline `w` past one or both ends along its flow direction (its own
    candidate while that goes on, §6.2; then straight on through the quad
    mesh, `straight_on()`), each end to a later crossing with another curve, so
    that it has at least `min_edges` edges and each end meets a curve at a
    joint of valence 3 or more. The shortest such extension that keeps d_max
    (and leaves no bad end, §7.2.1) is kept; at most `max_crossings` crossings
    are passed per end. Returns `true` if `w` was extended.
  */
  bool extend_to_curves(std::size_t w, std::size_t min_edges, std::size_t max_crossings = 3)
  {
    if(w >= m_info.size() || !m_info[w].alive || m_info[w].fixed || curve(w).closed)
      return false;
    const Path p = curve(w).vertices;
    if(p.size() < 2)
      return false;
    std::set<vertex_descriptor> used(p.begin(), p.end());
    const Extension head = trace_outward(w, 0, max_crossings, used);
    const Extension tail = trace_outward(w, 1, max_crossings, used);
    std::vector<std::pair<std::size_t, std::size_t>> options; // vertices taken from head, from tail
    for(std::size_t i = 0; i < head.stops.size(); ++i)
      for(std::size_t j = 0; j < tail.stops.size(); ++j)
        if((i > 0 || j > 0) && p.size() - 1 + head.stops[i] + tail.stops[j] >= min_edges)
          options.push_back({head.stops[i], tail.stops[j]});
    std::stable_sort(options.begin(), options.end(),
                     [](const auto& x, const auto& y) { return x.first + x.second < y.first + y.second; });
    for(const auto& [nb, ne] : options) {
      Path q(head.vertices.rend() - std::ptrdiff_t(nb), head.vertices.rend());
      q.insert(q.end(), p.begin(), p.end());
      q.insert(q.end(), tail.vertices.begin(), tail.vertices.begin() + std::ptrdiff_t(ne));
      if(beside_itself(q))
        continue; // it would wind a split spiral up again (§6.2.2)
      begin();
      const std::size_t mk = m_open.back();
      set_path(w, q, false);
      const bool ok = fix_bad_ends(mk) && m_info[w].alive && ends_on_junctions(w)
                      && max_error_of(affected_regions(mk)) < m_options.d_max;
      if(ok) {
        commit();
        return true;
      }
      rollback();
    }
    return false;
  }

  /*!
    design_decisions "Fragments grow to the next curve": removes open or closed
    flowline `w`; each flowline end it leaves at a joint of valence 1 or 2 is
    extended straight on to the next curve (`trace_outward()`) where it can be,
    the others are shortened (§7.2.1). Kept if every touched region stays
    below d_max; returns whether it was.
  */
  bool remove_extending_ends(std::size_t w)
  {
    if(w >= m_info.size() || !m_info[w].alive || m_info[w].fixed)
      return false;
    begin();
    const std::size_t mk = m_open.back();
    const Path old = curve(w).vertices;
    erase_curve(w);
    for(vertex_descriptor v : old) {
      if(m_net.network_valence(v) == 0 || m_net.network_valence(v) >= 3)
        continue;
      for(const auto& end : flowline_ends_at(v)) {
        if(!m_info[end.first].alive || curve(end.first).vertices.size() < 2)
          continue;
        const Path& p = curve(end.first).vertices;
        if((end.second == 0 ? p.front() : p.back()) != v)
          continue;
        std::set<vertex_descriptor> used(p.begin(), p.end());
        const Extension ext = trace_outward(end.first, end.second, 1, used);
        if(ext.stops.size() < 2)
          continue;
        Path q = p;
        if(end.second == 0)
          q.insert(q.begin(), ext.vertices.rend() - std::ptrdiff_t(ext.stops[1]), ext.vertices.rend());
        else
          q.insert(q.end(), ext.vertices.begin(), ext.vertices.begin() + std::ptrdiff_t(ext.stops[1]));
        if(beside_itself(q))
          continue; // a spiral wound up again (§6.2.2): the end is shortened instead
        set_path(end.first, q, false);
      }
    }
    if(fix_bad_ends(mk) && max_error_of(affected_regions(mk)) < m_options.d_max) {
      commit();
      return true;
    }
    rollback();
    return false;
  }

protected:
  /// The vertices beyond one end of a flowline, outward, and the numbers of
  /// them that end on another curve (0 first: the end where it is).
  struct Extension
  {
    Path vertices;
    std::vector<std::size_t> stops{0};
  };

  /// Traces end `side` (0 first, 1 last) of `w` outward: along its candidate
  /// while the path follows it, then `straight_on()`; up to `max_crossings`
  /// vertices on other curves, never through a vertex of `used` (extended
  /// with the vertices taken) nor along an edge a curve holds.
  Extension trace_outward(std::size_t w, int side, std::size_t max_crossings, std::set<vertex_descriptor>& used) const
  {
    Extension ext;
    const Path& p = curve(w).vertices;
    vertex_descriptor prev = side == 0 ? p[1] : p[p.size() - 2];
    vertex_descriptor cur = side == 0 ? p.front() : p.back();
    const std::size_t cap = 8 * (max_crossings + 1) + p.size();
    while(ext.stops.size() <= max_crossings && ext.vertices.size() < cap) {
      vertex_descriptor next = candidate_next(w, side, ext.vertices.size());
      if(next == boost::graph_traits<PolygonMesh>::null_vertex())
        next = straight_on(prev, cur);
      if(next == boost::graph_traits<PolygonMesh>::null_vertex() || used.count(next) > 0)
        break;
      const auto h = halfedge(cur, next, m_mesh);
      if(!h.second || !m_net.curves_on_edge(edge(h.first, m_mesh)).empty())
        break;
      ext.vertices.push_back(next);
      used.insert(next);
      prev = cur;
      cur = next;
      if(m_net.is_network_vertex(cur))
        ext.stops.push_back(ext.vertices.size());
    }
    return ext;
  }

  /// The vertex `k` + 1 steps beyond end `side` of `w` on its candidate, if
  /// the path of `w` is its candidate's range [begin, end] and the candidate
  /// goes on that far; else the null vertex.
  vertex_descriptor candidate_next(std::size_t w, int side, std::size_t k) const
  {
    const Info& info = m_info[w];
    if(info.candidate == npos)
      return boost::graph_traits<PolygonMesh>::null_vertex();
    const Path& p = curve(w).vertices;
    const Path& cv = m_candidates[info.candidate].vertices;
    if(info.end >= cv.size() || p.size() != info.end - info.begin + 1
       || !std::equal(p.begin(), p.end(), cv.begin() + std::ptrdiff_t(info.begin)))
      return boost::graph_traits<PolygonMesh>::null_vertex();
    if(side == 0)
      return info.begin >= k + 1 ? cv[info.begin - k - 1] : boost::graph_traits<PolygonMesh>::null_vertex();
    return info.end + k + 1 < cv.size() ? cv[info.end + k + 1] : boost::graph_traits<PolygonMesh>::null_vertex();
  }

  /// The edge path on from `u` -> `v` that goes straight through `v`: at an
  /// interior vertex of four quads the opposite edge (the quad grid's line);
  /// elsewhere the edge not beside the incoming one that turns least, if it
  /// turns by less than 45 degrees (at a vertex of valence 3, either other
  /// edge, by less than 70 degrees); else the null vertex.
  vertex_descriptor straight_on(vertex_descriptor u, vertex_descriptor v) const
  {
    const auto hv = halfedge(u, v, m_mesh);
    if(!hv.second)
      return boost::graph_traits<PolygonMesh>::null_vertex();
    std::vector<halfedge_descriptor> out; // out of v, in rotation order from v -> u
    bool quads = true;
    for(halfedge_descriptor o = opposite(hv.first, m_mesh);;) {
      out.push_back(o);
      if(!is_quad(o) || !is_quad(opposite(o, m_mesh)))
        quads = false;
      o = next(opposite(o, m_mesh), m_mesh);
      if(o == out.front() || out.size() > 64)
        break;
    }
    if(out.size() == 4 && quads)
      return target(out[2], m_mesh);
    vertex_descriptor best = boost::graph_traits<PolygonMesh>::null_vertex();
    double best_cos = std::cos(45.0 * 3.14159265358979323846 / 180.0);
    const auto a = m_ctx.point(u), b = m_ctx.point(v);
    const std::array<double, 3> din{CGAL::to_double(b.x() - a.x()), CGAL::to_double(b.y() - a.y()),
                                    CGAL::to_double(b.z() - a.z())};
    // not the incoming edge nor its neighbours; at a vertex of valence 3 (a
    // singularity of the quad grid) no edge goes on straight: the least turn, below 70 degrees
    const bool singular = out.size() == 3;
    if(singular)
      best_cos = std::cos(70.0 * 3.14159265358979323846 / 180.0);
    for(std::size_t k = singular ? 1 : 2; k + (singular ? 0 : 1) < out.size(); ++k) {
      const auto c = m_ctx.point(target(out[k], m_mesh));
      const std::array<double, 3> dout{CGAL::to_double(c.x() - b.x()), CGAL::to_double(c.y() - b.y()),
                                       CGAL::to_double(c.z() - b.z())};
      const double cs = cosine(din, dout);
      if(cs > best_cos) {
        best_cos = cs;
        best = target(out[k], m_mesh);
      }
    }
    return best;
  }

  /// Both ends of open `w` meet other curves at joints of network valence 3 or more.
  bool ends_on_junctions(std::size_t w) const
  {
    const Path& p = curve(w).vertices;
    return m_net.network_valence(p.front()) >= 3 && m_net.network_valence(p.back()) >= 3;
  }
};

} // namespace internal
} // namespace FlowRep
} // namespace CGAL

#endif // CGAL_FLOWREP_INTERNAL_OPTIMIZER_EXTENSION_H
