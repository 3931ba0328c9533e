// SPDX-License-Identifier: GPL-3.0-or-later
// Copyright (c) 2026 The FlowRep developers.
#ifndef CGAL_FLOWREP_INTERNAL_OPTIMIZER_REFINEMENT_H
#define CGAL_FLOWREP_INTERNAL_OPTIMIZER_REFINEMENT_H

/// \file internal/optimizer_refinement.h
/// Refinement of the optimizer's network (§7.1.2): which candidate flowlines
/// span or split an uncovered region (with a topology test that avoids a flood
/// fill where it can), and the coarse-to-fine fallback for regions that no
/// candidate splits (doc/design_decisions.md, "Network optimizer").
/// Not part of the API.

#include <CGAL/FlowRep/internal/optimizer_extension.h>

#include <CGAL/assertions.h>
#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/iterator.h>

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <map>
#include <set>
#include <unordered_map>
#include <utility>
#include <vector>

namespace CGAL {
namespace FlowRep {
namespace internal {

template <class PolygonMesh, class VertexPointMap, class GeomTraits>
class Optimizer_refinement : public Optimizer_extension<PolygonMesh, VertexPointMap, GeomTraits>
{
  using Base = Optimizer_extension<PolygonMesh, VertexPointMap, GeomTraits>;

protected:
  using typename Base::GT;
  using Base::add_candidate_flowline;
  using Base::m_candidate_curve;
  using Base::m_candidate_tried;
  using Base::m_candidates;
  using Base::m_ctx;
  using Base::m_edge_candidate;
  using Base::m_info;
  using Base::m_mesh;
  using Base::m_net;
  using Base::m_options;
  using Base::m_vertices;
  using Base::set_path;
  using Base::shorten_refined;

public:
  using typename Base::Candidate;
  using typename Base::Context;
  using typename Base::Network;
  using typename Base::Path;
  using typename Base::edge_descriptor;
  using typename Base::face_descriptor;
  using typename Base::halfedge_descriptor;
  using typename Base::vertex_descriptor;
  using Base::curve;
  using Base::network;
  using Base::npos;
  using Base::options;
  using Base::region_error;

  Optimizer_refinement(const Context& ctx, Network& network, double d_max, const Network_optimizer_options& options)
      : Base(ctx, network, d_max, options), m_face_mask(ctx.number_of_faces(), 0), m_face_stamp(ctx.number_of_faces(), 0)
  {}

  /// One refinement round (§7.1.2): returns the number of candidates added.
  std::size_t refine_once(const std::vector<std::size_t>& uncovered)
  {
    std::map<std::size_t, std::pair<std::size_t, std::size_t>> additions; // candidate -> section
    std::vector<Fallback_region> fallback;
    for(std::size_t r : uncovered) {
      set_mask(r, 1);
      classify_region_topology(r);
      std::vector<std::size_t> cands = candidates_in_mask(r);
      std::vector<std::pair<std::size_t, std::pair<std::size_t, std::size_t>>> splitters, crossers;
      for(std::size_t c : cands) {
        Span s = span_in_mask(c, r);
        if(!s.crosses)
          continue;
        (s.splits ? splitters : crossers).push_back({c, {s.first, s.last}});
      }
      // doc/design_decisions.md, "Network optimizer": no splitter -> everything
      // that crosses or cuts a handle (coarse to fine, after the ordinary
      // additions, see add_coarse_to_fine())
      if(splitters.empty() && !crossers.empty() && m_options.coarse_to_fine_fallback) {
        fallback.push_back(Fallback_region{m_net.faces_of_region(r), std::move(crossers)});
        set_mask(r, 0);
        continue;
      }
      const auto& chosen = splitters.empty() ? crossers : splitters;
      for(const auto& cs : chosen) {
        auto it = additions.find(cs.first);
        if(it == additions.end())
          additions.emplace(cs.first, cs.second);
        else {
          it->second.first = (std::min)(it->second.first, cs.second.first);
          it->second.second = (std::max)(it->second.second, cs.second.second);
        }
      }
      set_mask(r, 0);
    }
    std::vector<std::size_t> added;
    for(const auto& a : additions)
      added.push_back(m_candidate_tried[a.first] ? regrow_refined(a.first, a.second) : add_refined(a.first, a.second));
    shorten_all_refined(added);
    std::size_t count = added.size();
    for(const Fallback_region& fr : fallback)
      count += add_coarse_to_fine(fr);
    return count;
  }

protected:
  struct Fallback_region
  {
    std::vector<face_descriptor> faces; // the region's faces when it was found uncovered
    std::vector<std::pair<std::size_t, std::pair<std::size_t, std::size_t>>> crossers; // candidate, section
  };
  struct Span
  {
    bool crosses = false; // has a boundary-to-boundary run (or a closed run) in the region
    bool splits = false;  // its runs split the region (§7.1.2)
    std::size_t first = 0, last = 0;
  };

  void set_mask(std::size_t r, char value)
  {
    for(face_descriptor f : m_net.faces_of_region(r))
      m_face_mask[m_ctx.index(f)] = value;
    m_topology_region = npos; // classify_region_topology() again for the new mask
  }

  bool in_mask(face_descriptor f) const { return f != GT::null_face() && m_face_mask[m_ctx.index(f)] != 0; }

  std::vector<std::size_t> candidates_in_mask(std::size_t r) const
  {
    std::set<std::size_t> cs;
    for(face_descriptor f : m_net.faces_of_region(r))
      for(halfedge_descriptor h : CGAL::halfedges_around_face(halfedge(f, m_mesh), m_mesh)) {
        const std::size_t c = m_edge_candidate[m_ctx.index(edge(h, m_mesh))];
        if(c != npos && (!m_candidate_tried[c] || regrowable(c)))
          cs.insert(c);
      }
    return std::vector<std::size_t>(cs.begin(), cs.end());
  }

  /// A tried candidate whose flowline is still in the network, open, and
  /// shorter than the candidate: §7.1.3 cut an end that spanned no uncovered
  /// region then, and an uncovered region may need it now (a region that later
  /// additions made a strip, doc/design_decisions.md, "Refinement regrows
  /// shortened ends").
  bool regrowable(std::size_t c) const
  {
    const std::size_t w = m_candidate_curve[c];
    if(w == npos || !m_info[w].alive || m_info[w].fixed || m_candidates[c].closed)
      return false;
    return m_info[w].begin > 0 || m_info[w].end + 1 < m_candidates[c].vertices.size();
  }

  /// Regrows the flowline of tried candidate `c` (`regrowable()`) over its
  /// spanning section [first, last] in the candidate's vertices, which is then
  /// protected as well (§7.1.3); its working id.
  std::size_t regrow_refined(std::size_t c, std::pair<std::size_t, std::size_t> section)
  {
    const std::size_t w = m_candidate_curve[c];
    const std::size_t b = (std::min)(m_info[w].begin, section.first);
    const std::size_t e = (std::max)(m_info[w].end, section.second);
    const Path& cv = m_candidates[c].vertices;
    m_info[w].keep_first = (std::min)(m_info[w].keep_first, section.first);
    m_info[w].keep_last = (std::max)(m_info[w].keep_last, section.second);
    set_path(w, Path(cv.begin() + std::ptrdiff_t(b), cv.begin() + std::ptrdiff_t(e) + 1), false);
    m_info[w].begin = b;
    m_info[w].end = e;
    return w;
  }

  /// The topology of the masked region `r` when it is simple enough for
  /// span_in_mask() to decide "splits" without a flood fill: the surface S of
  /// its faces glued across the edges that are neither network nor mesh-border
  /// edges (cut open along the network, so a vertex where the network pinches
  /// the region counts once per fan of faces around it) has Euler
  /// characteristic χ = V - E + F = 2 - 2g - b. χ = 2: a closed sphere, where a
  /// simple closed loop splits (Jordan curve theorem); χ = 1: a disk, where a
  /// simple path of interior edges from boundary to boundary splits as well.
  /// Sets `m_region_topology`.
  void classify_region_topology(std::size_t r)
  {
    m_topology_region = r;
    m_region_topology = Region_topology::OTHER;
    const auto& fs = m_net.faces_of_region(r);
    if(fs.empty())
      return;
    auto glued = [&](halfedge_descriptor h) { // faces on both sides of h belong to S and meet there
      return !m_net.is_network_edge(edge(h, m_mesh)) && in_mask(face(opposite(h, m_mesh), m_mesh));
    };
    // E: an edge inside S once, a boundary side of S once per side; V: per
    // vertex, one per corner that starts a fan (its incoming edge not glued),
    // or 1 if its faces close up around it
    long glued_sides = 0, cut_sides = 0, fan_starts = 0, closed_vertices = 0;
    ++m_stamp;
    if(m_vertex_stamp.size() != m_ctx.number_of_vertices())
      m_vertex_stamp.assign(m_ctx.number_of_vertices(), 0);
    for(face_descriptor f : fs)
      for(halfedge_descriptor h : CGAL::halfedges_around_face(halfedge(f, m_mesh), m_mesh)) {
        if(glued(h))
          ++glued_sides;
        else {
          ++cut_sides;
          ++fan_starts; // the corner of f at target(h) starts a fan
        }
        std::size_t& st = m_vertex_stamp[m_ctx.index(target(h, m_mesh))];
        if(st != m_stamp) {
          st = m_stamp;
          closed_vertices += is_closed_fan(target(h, m_mesh)) ? 1 : 0;
        }
      }
    const long chi = (fan_starts + closed_vertices) - (glued_sides / 2 + cut_sides) + long(fs.size());
    if(chi == 2)
      m_region_topology = Region_topology::SPHERE;
    else if(chi == 1)
      m_region_topology = Region_topology::DISK;
    else if(cut_sides == 0 && chi <= 0 && 2 - chi <= 64 && build_homology_test(r, std::size_t(2 - chi)))
      m_region_topology = Region_topology::CLOSED; // genus (2 - chi) / 2 >= 1, no boundary
  }

  /*
    Z/2 homology of the closed masked region `r` (no boundary, genus g >= 1,
    `generators` = 2g expected; false if the decomposition finds otherwise) by
    a tree-cotree decomposition: a spanning tree C of the dual graph, a spanning
    tree T of the edges not in C; the 2g edges in neither each close one dual
    cycle (the edge and the path between its two faces in C). A simple closed
    loop L splits the region iff L = ∂X for a set of faces X, iff L crosses
    every one of these dual cycles an even number of times (the conditions on
    the edges of C hold by construction, those on T follow from the vertex
    stars). Edge i of `m_homology_mask` has bit k set when it is on dual cycle k.
  */
  bool build_homology_test(std::size_t r, std::size_t generators)
  {
    m_homology_mask.clear();
    const auto& fs = m_net.faces_of_region(r);
    const std::size_t nf = m_ctx.number_of_faces(), ne = m_ctx.number_of_edges(), nv = m_ctx.number_of_vertices();
    // C: breadth-first over the faces; parent halfedge (in the child face) and depth
    std::vector<halfedge_descriptor> up(nf, GT::null_halfedge());
    std::vector<std::size_t> depth(nf, npos);
    std::vector<char> in_cotree(ne, 0);
    std::vector<face_descriptor> queue(1, fs.front());
    depth[m_ctx.index(fs.front())] = 0;
    for(std::size_t q = 0; q < queue.size(); ++q)
      for(halfedge_descriptor h : CGAL::halfedges_around_face(halfedge(queue[q], m_mesh), m_mesh)) {
        const face_descriptor o = face(opposite(h, m_mesh), m_mesh);
        if(depth[m_ctx.index(o)] != npos)
          continue;
        depth[m_ctx.index(o)] = depth[m_ctx.index(queue[q])] + 1;
        up[m_ctx.index(o)] = opposite(h, m_mesh);
        in_cotree[m_ctx.index(edge(h, m_mesh))] = 1;
        queue.push_back(o);
      }
    if(queue.size() != fs.size())
      return false;
    // T: breadth-first over the vertices through edges not in C
    std::vector<char> seen(nv, 0), in_tree(ne, 0);
    std::vector<vertex_descriptor> vq(1, target(halfedge(fs.front(), m_mesh), m_mesh));
    seen[m_ctx.index(vq.front())] = 1;
    for(std::size_t q = 0; q < vq.size(); ++q)
      for(halfedge_descriptor h : CGAL::halfedges_around_target(vq[q], m_mesh)) {
        const std::size_t e = m_ctx.index(edge(h, m_mesh));
        const vertex_descriptor u = source(h, m_mesh);
        if(in_cotree[e] || seen[m_ctx.index(u)])
          continue;
        seen[m_ctx.index(u)] = 1;
        in_tree[e] = 1;
        vq.push_back(u);
      }
    // the leftover edges (each met from both its faces) and their dual cycles
    std::vector<char> left_over(ne, 0);
    std::size_t k = 0;
    for(face_descriptor f : fs)
      for(halfedge_descriptor h : CGAL::halfedges_around_face(halfedge(f, m_mesh), m_mesh)) {
        const std::size_t e = m_ctx.index(edge(h, m_mesh));
        if(in_cotree[e] || in_tree[e] || left_over[e])
          continue;
        left_over[e] = 1;
        if(k == 64)
          return false;
        const std::uint64_t bit = std::uint64_t(1) << k++;
        m_homology_mask[e] ^= bit;
        face_descriptor a = face(h, m_mesh), b = face(opposite(h, m_mesh), m_mesh);
        auto climb = [&](face_descriptor& x) {
          const halfedge_descriptor p = up[m_ctx.index(x)];
          m_homology_mask[m_ctx.index(edge(p, m_mesh))] ^= bit;
          x = face(opposite(p, m_mesh), m_mesh);
        };
        while(depth[m_ctx.index(a)] > depth[m_ctx.index(b)])
          climb(a);
        while(depth[m_ctx.index(b)] > depth[m_ctx.index(a)])
          climb(b);
        while(a != b) {
          climb(a);
          climb(b);
        }
      }
    return k == generators; // 2g = 2 - chi
  }

  /// For a simple closed loop in a CLOSED region: does it split it? (see build_homology_test())
  bool closed_loop_splits(const std::vector<edge_descriptor>& loop) const
  {
    std::uint64_t parity = 0;
    for(edge_descriptor e : loop) {
      auto it = m_homology_mask.find(m_ctx.index(e));
      if(it != m_homology_mask.end())
        parity ^= it->second;
    }
    return parity == 0;
  }

  /// `true` if every face around `v` is masked and every edge around it glued:
  /// `v` is an interior vertex of S, one fan without a start.
  bool is_closed_fan(vertex_descriptor v) const
  {
    for(halfedge_descriptor h : CGAL::halfedges_around_target(v, m_mesh))
      if(is_border(h, m_mesh) || !in_mask(face(h, m_mesh)) || m_net.is_network_edge(edge(h, m_mesh)) ||
         !in_mask(face(opposite(h, m_mesh), m_mesh)))
        return false;
    return true;
  }

  /// Runs of candidate `c` inside the masked region `r` and whether they split it.
  Span span_in_mask(std::size_t c, std::size_t r)
  {
    const Candidate& cd = m_candidates[c];
    const std::size_t n = cd.vertices.size();
    const std::size_t ne = cd.closed ? n : n - 1;
    std::vector<char> inside(ne, 0);
    std::vector<edge_descriptor> es(ne);
    std::size_t count = 0;
    for(std::size_t i = 0; i < ne; ++i) {
      const auto hb = halfedge(cd.vertices[i], cd.vertices[(i + 1) % n], m_mesh);
      if(!hb.second)
        continue;
      es[i] = edge(hb.first, m_mesh);
      if(m_net.is_network_edge(es[i]))
        continue;
      if(in_mask(face(hb.first, m_mesh)) && in_mask(face(opposite(hb.first, m_mesh), m_mesh))) {
        inside[i] = 1;
        ++count;
      }
    }
    Span s;
    if(count == 0)
      return s;
    std::vector<edge_descriptor> blocked;
    if(cd.closed && count == ne) { // a closed run: cuts a handle or splits
      s.crosses = true;
      s.first = 0;
      s.last = n - 1;
      for(std::size_t i = 0; i < ne; ++i)
        blocked.push_back(es[i]);
      const Region_topology topology = topology_of(r);
      if((topology == Region_topology::SPHERE || topology == Region_topology::DISK) && is_simple(cd.vertices)) {
        s.splits = true; // a simple closed loop in a sphere or a disk
        CGAL_assertion(splits_region(r, blocked));
        return s;
      }
      if(topology == Region_topology::CLOSED && is_simple(cd.vertices)) {
        s.splits = closed_loop_splits(blocked); // on a closed surface of genus >= 1: by Z/2 homology
        CGAL_assertion(s.splits == splits_region(r, blocked));
        return s;
      }
    } else {
      // maximal runs [a, b] of inside edges (open indexing; a closed candidate's
      // run through the seam is split there, which only narrows the hull)
      std::size_t first = npos, last = 0;
      for(std::size_t i = 0; i < ne;) {
        if(!inside[i]) {
          ++i;
          continue;
        }
        std::size_t j = i;
        while(j + 1 < ne && inside[j + 1])
          ++j;
        const vertex_descriptor va = cd.vertices[i];
        const vertex_descriptor vb = cd.vertices[(j + 1) % n];
        if(m_net.is_network_vertex(va) && m_net.is_network_vertex(vb)) {
          first = (std::min)(first, i);
          last = (std::max)(last, j + 1);
          for(std::size_t k = i; k <= j; ++k)
            blocked.push_back(es[k]);
        }
        i = j + 1;
      }
      if(first == npos)
        return s;
      s.crosses = true;
      s.first = first;
      s.last = (std::min)(last, n - 1);
      if(cd.closed) { // closed candidates are added whole
        s.first = 0;
        s.last = n - 1;
      }
      if(topology_of(r) == Region_topology::DISK && is_simple(cd.vertices)) {
        s.splits = true; // a simple path from boundary to boundary through a disk
        CGAL_assertion(splits_region(r, blocked));
        return s;
      }
    }
    s.splits = splits_region(r, blocked);
    return s;
  }

  /// Adds candidate `c` whole, its spanning section [first, last] protected (§7.1.3),
  /// and marks it tried.
  std::size_t add_refined(std::size_t c, std::pair<std::size_t, std::size_t> section)
  {
    m_candidate_tried[c] = 1;
    return add_candidate_flowline(c, section);
  }

  /// §7.1.3: shortens the excess ends of `added`; repeats while anything moves (only shrinks).
  void shorten_all_refined(const std::vector<std::size_t>& added)
  {
    for(int pass = 0; pass < 8; ++pass) {
      bool moved = false;
      for(std::size_t w : added)
        if(m_info[w].alive && !curve(w).closed)
          moved = shorten_refined(w) || moved;
      if(!moved)
        break;
    }
  }

  /// `true` if every current region holding a face of `faces` has d_c < d_max.
  bool faces_covered(const std::vector<face_descriptor>& faces)
  {
    std::set<std::size_t> rs;
    for(face_descriptor f : faces)
      rs.insert(m_net.region_of(f));
    rs.erase(Network::null_region);
    for(std::size_t r : rs)
      if(!(region_error(r) < m_options.d_max))
        return false;
    return true;
  }

  /// Farthest-point order of the crossers of one strand: each next one is the
  /// crosser farthest (in edge hops over the mesh) from those before it; ties
  /// go to the lower candidate index. Returns indices into `cs`.
  std::vector<std::size_t> farthest_point_order(const std::vector<std::size_t>& cs)
  {
    const std::size_t nv = m_ctx.number_of_vertices();
    const std::size_t inf = std::numeric_limits<std::size_t>::max();
    if(m_hop.size() != nv)
      m_hop.assign(nv, inf);
    // vertex -> crossers through it (CSR)
    std::vector<std::pair<std::size_t, std::size_t>> vc;
    for(std::size_t k = 0; k < cs.size(); ++k)
      for(vertex_descriptor v : m_candidates[cs[k]].vertices)
        vc.emplace_back(m_ctx.index(v), k);
    std::sort(vc.begin(), vc.end());
    std::vector<std::size_t> cand_dist(cs.size(), inf), order;
    std::vector<char> taken(cs.size(), 0);
    std::vector<std::size_t> touched, frontier, next_frontier;
    auto crossers_at = [&](std::size_t vi) {
      auto lo = std::lower_bound(vc.begin(), vc.end(), std::make_pair(vi, std::size_t(0)));
      auto hi = lo;
      while(hi != vc.end() && hi->first == vi)
        ++hi;
      return std::make_pair(lo, hi);
    };
    std::size_t pick = 0; // lowest candidate index first
    for(std::size_t k = 1; k < cs.size(); ++k)
      if(cs[k] < cs[pick])
        pick = k;
    while(order.size() < cs.size()) {
      order.push_back(pick);
      taken[pick] = 1;
      // pruned BFS from the picked crosser: hop distances only decrease
      frontier.clear();
      for(vertex_descriptor v : m_candidates[cs[pick]].vertices) {
        const std::size_t vi = m_ctx.index(v);
        if(m_hop[vi] != 0) {
          if(m_hop[vi] == inf)
            touched.push_back(vi);
          m_hop[vi] = 0;
          frontier.push_back(vi);
        }
      }
      for(std::size_t d = 0; !frontier.empty(); ++d) {
        next_frontier.clear();
        for(std::size_t vi : frontier) {
          const auto range = crossers_at(vi);
          for(auto it = range.first; it != range.second; ++it)
            cand_dist[it->second] = (std::min)(cand_dist[it->second], d);
          for(halfedge_descriptor h : CGAL::halfedges_around_target(m_vertices[vi], m_mesh)) {
            const std::size_t u = m_ctx.index(source(h, m_mesh));
            if(m_hop[u] <= d + 1)
              continue;
            if(m_hop[u] == inf)
              touched.push_back(u);
            m_hop[u] = d + 1;
            next_frontier.push_back(u);
          }
        }
        frontier.swap(next_frontier);
      }
      std::size_t best = npos;
      for(std::size_t k = 0; k < cs.size(); ++k)
        if(!taken[k] && (best == npos || cand_dist[k] > cand_dist[best] ||
                         (cand_dist[k] == cand_dist[best] && cs[k] < cs[best])))
          best = k;
      if(best == npos)
        break;
      pick = best;
    }
    for(std::size_t vi : touched)
      m_hop[vi] = inf;
    return order;
  }

  /// Coarse-to-fine fallback (doc/design_decisions.md, "Network optimizer"): the
  /// crossers of a region no candidate splits are added level by level, level k
  /// holding the first 2^k of each strand in farthest-point order, until every
  /// region made from the old one is covered; then one more level, so that the
  /// simplification still has a choice. At the last level every crosser is in, as
  /// without this rule.
  std::size_t add_coarse_to_fine(const Fallback_region& fr)
  {
    std::map<int, std::vector<std::size_t>> by_strand; // strand -> indices into fr.crossers
    for(std::size_t k = 0; k < fr.crossers.size(); ++k)
      by_strand[m_candidates[fr.crossers[k].first].strand].push_back(k);
    std::vector<std::pair<std::size_t, std::size_t>> ranked; // (level, crosser index)
    std::size_t top = 0;
    for(const auto& kv : by_strand) {
      std::vector<std::size_t> cs;
      for(std::size_t k : kv.second)
        cs.push_back(fr.crossers[k].first);
      const std::vector<std::size_t> order = farthest_point_order(cs);
      for(std::size_t rank = 0; rank < order.size(); ++rank) {
        std::size_t level = 0;
        while((std::size_t(1) << level) <= rank)
          ++level;
        ranked.emplace_back(level, kv.second[order[rank]]);
        top = (std::max)(top, level);
      }
    }
    std::sort(ranked.begin(), ranked.end());
    std::size_t count = 0, pos = 0;
    long extra = -1; // levels still to add once covered
    for(std::size_t level = 0; level <= top && extra != 0; ++level) {
      std::vector<std::size_t> added;
      for(; pos < ranked.size() && ranked[pos].first == level; ++pos) {
        const auto& cs = fr.crossers[ranked[pos].second];
        if(m_candidate_tried[cs.first] || m_candidate_curve[cs.first] != npos)
          continue;
        added.push_back(add_refined(cs.first, cs.second));
      }
      shorten_all_refined(added);
      count += added.size();
      if(extra > 0)
        --extra;
      else if(extra < 0 && faces_covered(fr.faces))
        extra = long(m_options.coarse_to_fine_extra_levels);
    }
    return count;
  }

  /// `true` if no vertex repeats in `p`.
  bool is_simple(const Path& p)
  {
    ++m_stamp;
    if(m_vertex_stamp.size() != m_ctx.number_of_vertices())
      m_vertex_stamp.assign(m_ctx.number_of_vertices(), 0);
    for(vertex_descriptor v : p) {
      std::size_t& st = m_vertex_stamp[m_ctx.index(v)];
      if(st == m_stamp)
        return false;
      st = m_stamp;
    }
    return true;
  }

  /// Whether blocking `extra` edges disconnects the masked region `r`.
  bool splits_region(std::size_t r, const std::vector<edge_descriptor>& extra)
  {
    const auto& fs = m_net.faces_of_region(r);
    if(fs.empty())
      return false;
    ++m_stamp;
    if(m_edge_stamp.size() != m_ctx.number_of_edges())
      m_edge_stamp.assign(m_ctx.number_of_edges(), 0);
    for(edge_descriptor e : extra)
      m_edge_stamp[m_ctx.index(e)] = m_stamp;
    std::vector<face_descriptor> stack(1, fs.front());
    m_face_stamp[m_ctx.index(fs.front())] = m_stamp;
    std::size_t reached = 1;
    while(!stack.empty()) {
      const face_descriptor g = stack.back();
      stack.pop_back();
      for(halfedge_descriptor h : CGAL::halfedges_around_face(halfedge(g, m_mesh), m_mesh)) {
        const edge_descriptor e = edge(h, m_mesh);
        if(m_net.is_network_edge(e) || m_edge_stamp[m_ctx.index(e)] == m_stamp)
          continue;
        const face_descriptor o = face(opposite(h, m_mesh), m_mesh);
        if(!in_mask(o) || m_face_stamp[m_ctx.index(o)] == m_stamp)
          continue;
        m_face_stamp[m_ctx.index(o)] = m_stamp;
        ++reached;
        stack.push_back(o);
      }
    }
    return reached < fs.size();
  }

  enum class Region_topology
  {
    SPHERE,
    DISK,
    CLOSED, // no boundary, genus >= 1: m_homology_mask is set
    OTHER
  };
  /// What `classify_region_topology()` found for `r`; OTHER if `r` was not the region classified last.
  Region_topology topology_of(std::size_t r) const
  {
    return m_topology_region == r ? m_region_topology : Region_topology::OTHER;
  }

  std::vector<char> m_face_mask;
  std::vector<std::size_t> m_face_stamp;
  std::vector<std::size_t> m_edge_stamp;
  std::size_t m_stamp = 0;
  std::vector<std::size_t> m_vertex_stamp;
  std::unordered_map<std::size_t, std::uint64_t> m_homology_mask; // edge index -> dual cycles through it
  std::size_t m_topology_region = npos; // classify_region_topology(): the region classified last
  Region_topology m_region_topology = Region_topology::OTHER;
  std::vector<std::size_t> m_hop; // farthest_point_order() scratch, all max when idle
};

} // namespace internal
} // namespace FlowRep
} // namespace CGAL

#endif // CGAL_FLOWREP_INTERNAL_OPTIMIZER_REFINEMENT_H
