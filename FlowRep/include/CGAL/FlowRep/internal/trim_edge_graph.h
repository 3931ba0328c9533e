// SPDX-License-Identifier: GPL-3.0-or-later
// Copyright (c) 2026 The FlowRep developers.
#ifndef CGAL_FLOWREP_INTERNAL_TRIM_EDGE_GRAPH_H
#define CGAL_FLOWREP_INTERNAL_TRIM_EDGE_GRAPH_H

/// \file trim_edge_graph.h
/// The edge graph of a polygon mesh in index form, and the combinatorial part of
/// trim-curve detection (§7.1.1, doc/design_decisions.md, "Trim curves" and
/// "Trims at the mesh's resolution"): chaining a set of trim edges into curves
/// split at corners, dropping spurs, closing short gaps.

#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/iterator.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <limits>
#include <utility>
#include <vector>

namespace CGAL {
namespace FlowRep {
namespace internal {

/// No trim source on this edge (the values >= 0 are `Trim_source` values).
constexpr signed char no_trim = -1;

/// Mesh edges by dense index, with endpoints, lengths and sorted vertex incidences.
template <class PolygonMesh>
struct Edge_graph
{
  using GT = boost::graph_traits<PolygonMesh>;
  using vertex_descriptor = typename GT::vertex_descriptor;
  using halfedge_descriptor = typename GT::halfedge_descriptor;
  using Incidence = std::pair<std::size_t, std::size_t>; // (neighbour vertex, edge)

  std::vector<vertex_descriptor> vertex;      // by vertex index
  std::vector<std::array<double, 3>> point;   // by vertex index
  std::vector<std::size_t> eu, ev;            // halfedge(e) runs eu -> ev
  std::vector<halfedge_descriptor> he;        // halfedge(e)
  std::vector<double> length;
  std::vector<unsigned char> border;          // border edge
  std::vector<std::size_t> offsets;           // incidences of vertex v: [offsets[v], offsets[v+1])
  std::vector<Incidence> incidences;          // sorted by neighbour index

  std::size_t number_of_vertices() const { return vertex.size(); }
  std::size_t number_of_edges() const { return eu.size(); }
  const Incidence* begin(std::size_t v) const { return incidences.data() + offsets[v]; }
  const Incidence* end(std::size_t v) const { return incidences.data() + offsets[v + 1]; }
  std::size_t other(std::size_t e, std::size_t v) const { return eu[e] == v ? ev[e] : eu[e]; }

  /// Edge between vertex indices `a` and `b`, or `npos`.
  std::size_t edge_between(std::size_t a, std::size_t b) const
  {
    const Incidence* lo = std::lower_bound(begin(a), end(a), Incidence(b, 0));
    return (lo != end(a) && lo->first == b) ? lo->second : npos;
  }
  /// Halfedge from vertex index `a` to its neighbour `b` along edge `e`.
  halfedge_descriptor halfedge_from(std::size_t e, std::size_t a, const PolygonMesh& pm) const
  {
    return eu[e] == a ? he[e] : opposite(he[e], pm);
  }
  double squared_distance(std::size_t a, std::size_t b) const
  {
    double s = 0;
    for(int c = 0; c < 3; ++c)
      s += (point[a][c] - point[b][c]) * (point[a][c] - point[b][c]);
    return s;
  }

  static constexpr std::size_t npos = (std::numeric_limits<std::size_t>::max)();

  /// `ctx` is a `Mesh_context` of `pm` (dense indices, points).
  template <class Context>
  static Edge_graph build(const PolygonMesh& pm, const Context& ctx)
  {
    Edge_graph g;
    const std::size_t nv = ctx.number_of_vertices(), ne = ctx.number_of_edges();
    g.vertex.resize(nv);
    g.point.resize(nv);
    for(vertex_descriptor v : vertices(pm)) {
      const std::size_t i = ctx.index(v);
      g.vertex[i] = v;
      const auto& p = ctx.point(v);
      g.point[i] = {{CGAL::to_double(p.x()), CGAL::to_double(p.y()), CGAL::to_double(p.z())}};
    }
    g.eu.resize(ne);
    g.ev.resize(ne);
    g.he.resize(ne);
    g.length.resize(ne);
    g.border.resize(ne);
    std::vector<std::size_t> degree(nv, 0);
    for(auto e : edges(pm)) {
      const std::size_t i = ctx.index(e);
      const halfedge_descriptor h = halfedge(e, pm);
      g.he[i] = h;
      g.eu[i] = ctx.index(source(h, pm));
      g.ev[i] = ctx.index(target(h, pm));
      g.length[i] = std::sqrt(g.squared_distance(g.eu[i], g.ev[i]));
      g.border[i] = ctx.is_border(e) ? 1 : 0;
      ++degree[g.eu[i]];
      ++degree[g.ev[i]];
    }
    g.offsets.assign(nv + 1, 0);
    for(std::size_t v = 0; v < nv; ++v)
      g.offsets[v + 1] = g.offsets[v] + degree[v];
    g.incidences.resize(g.offsets[nv]);
    std::vector<std::size_t> fill(g.offsets.begin(), g.offsets.end() - 1);
    for(std::size_t e = 0; e < ne; ++e) {
      g.incidences[fill[g.eu[e]]++] = Incidence(g.ev[e], e);
      g.incidences[fill[g.ev[e]]++] = Incidence(g.eu[e], e);
    }
    for(std::size_t v = 0; v < nv; ++v)
      std::sort(g.incidences.begin() + std::ptrdiff_t(g.offsets[v]), g.incidences.begin() + std::ptrdiff_t(g.offsets[v + 1]));
    return g;
  }
};

/// A chain of trim edges between two corners, or a loop.
struct Edge_chain
{
  std::vector<std::size_t> vertices; // closed: first != last
  std::vector<std::size_t> edges;    // edges[i] joins vertices[i] and vertices[i+1 (mod n if closed)]
  bool closed = false;
};

/// Number of trim edges at every vertex.
template <class Graph>
std::vector<std::size_t> trim_degrees(const Graph& g, const std::vector<signed char>& source)
{
  std::vector<std::size_t> deg(g.number_of_vertices(), 0);
  for(std::size_t e = 0; e < g.number_of_edges(); ++e)
    if(source[e] != no_trim) {
      ++deg[g.eu[e]];
      ++deg[g.ev[e]];
    }
  return deg;
}

/// Chains the trim edges (`source[e] != no_trim`) into maximal paths whose
/// interior vertices have exactly two trim edges; corners are the vertices with
/// another number of trim edges (doc/design_decisions.md, "Trim curves"). A path
/// that returns to its start is closed. Deterministic: corners and edges are
/// visited by index.
template <class Graph>
std::vector<Edge_chain> chain_trim_edges(const Graph& g, const std::vector<signed char>& source)
{
  const std::vector<std::size_t> deg = trim_degrees(g, source);
  std::vector<unsigned char> visited(g.number_of_edges(), 0);
  std::vector<Edge_chain> chains;

  auto walk = [&](std::size_t start, std::size_t first_edge) {
    Edge_chain c;
    c.vertices.push_back(start);
    std::size_t cur = start, e = first_edge;
    for(;;) {
      visited[e] = 1;
      const std::size_t w = g.other(e, cur);
      c.edges.push_back(e);
      if(w == start) {
        c.closed = true;
        break;
      }
      c.vertices.push_back(w);
      if(deg[w] != 2)
        break;
      std::size_t next = Graph::npos;
      for(auto it = g.begin(w); it != g.end(w); ++it)
        if(it->second != e && source[it->second] != no_trim)
          next = it->second;
      if(next == Graph::npos || visited[next])
        break;
      cur = w;
      e = next;
    }
    chains.push_back(std::move(c));
  };

  for(std::size_t v = 0; v < g.number_of_vertices(); ++v) {
    if(deg[v] == 2 || deg[v] == 0)
      continue;
    for(auto it = g.begin(v); it != g.end(v); ++it)
      if(source[it->second] != no_trim && !visited[it->second])
        walk(v, it->second);
  }
  for(std::size_t e = 0; e < g.number_of_edges(); ++e) // loops without corners
    if(source[e] != no_trim && !visited[e])
      walk((std::min)(g.eu[e], g.ev[e]), e);
  return chains;
}

/// Removes open chains of fewer than `min_edges` edges that have a free end (a
/// vertex with one trim edge), and chains of fewer than `weak_min_edges`
/// (default: `min_edges`) edges made only of `weak_source` edges (snapped
/// ridges) whatever their ends, repeatedly,
/// since removing a spur can turn a corner into an ordinary vertex. Edges whose
/// source is `protected_source` (the boundary) are never removed. Returns the
/// number of removed edges.
template <class Graph>
std::size_t remove_spurs(const Graph& g, std::vector<signed char>& source, std::size_t min_edges,
                         signed char protected_source, signed char weak_source = no_trim,
                         std::size_t weak_min_edges = 0)
{
  if(weak_min_edges == 0)
    weak_min_edges = min_edges;
  std::size_t removed = 0;
  for(bool changed = true; changed;) {
    changed = false;
    const std::vector<std::size_t> deg = trim_degrees(g, source);
    for(const Edge_chain& c : chain_trim_edges(g, source)) {
      if(c.closed || c.edges.size() >= (std::max)(min_edges, weak_min_edges))
        continue;
      const bool weak = weak_source != no_trim && c.edges.size() < weak_min_edges &&
                        std::all_of(c.edges.begin(), c.edges.end(), [&](std::size_t e) { return source[e] == weak_source; });
      if(!weak && (c.edges.size() >= min_edges || (deg[c.vertices.front()] != 1 && deg[c.vertices.back()] != 1)))
        continue;
      for(std::size_t e : c.edges)
        if(source[e] != protected_source) {
          source[e] = no_trim;
          ++removed;
          changed = true;
        }
    }
  }
  return removed;
}

/// Folded faces (doc/design_decisions.md, "Stair-stepped creases"): where a
/// crease runs through two opposite corners of a face, the face is folded
/// along its diagonal, the paths on either side of it both carry the crease
/// and the crease forks around the face into two chains joining the same two
/// corners. Of such a pair, lying on the boundary of one face, the weaker
/// chain (smaller mean `strength` of its edges; ties: the one holding the
/// larger edge index) is removed, so that the crease chains through; a chain
/// with a `protected_source` edge (the border) is never removed. `faces`: the
/// vertex indices of each face, in order around it. Returns the number of
/// removed edges.
template <class Graph>
std::size_t unfold_faces(const Graph& g, std::vector<signed char>& source,
                         const std::vector<std::vector<std::size_t>>& faces, const std::vector<double>& strength,
                         signed char protected_source)
{
  std::vector<std::size_t> deg = trim_degrees(g, source);
  std::size_t removed = 0;
  std::vector<std::size_t> edges, corners;
  for(const std::vector<std::size_t>& f : faces) {
    const std::size_t k = f.size();
    edges.clear();
    corners.clear();
    for(std::size_t i = 0; i < k; ++i) {
      const std::size_t e = g.edge_between(f[i], f[(i + 1) % k]);
      if(e == Graph::npos || source[e] == no_trim)
        break;
      edges.push_back(e); // edges[i] joins f[i] and f[i + 1]
      if(deg[f[i]] != 2)
        corners.push_back(i);
    }
    // Every edge a trim edge, so a chain through a vertex of degree 2 stays
    // on the face: with exactly two corners the face holds two chains.
    if(edges.size() != k || corners.size() != 2)
      continue;
    std::vector<std::size_t> arc[2];
    for(std::size_t i = corners[0]; i != corners[1]; ++i)
      arc[0].push_back(edges[i]);
    for(std::size_t i = corners[1]; i != corners[0] + k; ++i)
      arc[1].push_back(edges[i % k]);
    double mean[2];
    bool kept[2];
    for(int a = 0; a < 2; ++a) {
      double sum = 0;
      kept[a] = false;
      for(std::size_t e : arc[a]) {
        sum += strength[e];
        kept[a] = kept[a] || source[e] == protected_source;
      }
      mean[a] = sum / double(arc[a].size());
    }
    const auto largest = [](const std::vector<std::size_t>& x) { return *std::max_element(x.begin(), x.end()); };
    int weak = mean[0] != mean[1] ? (mean[0] < mean[1] ? 0 : 1) : (largest(arc[0]) > largest(arc[1]) ? 0 : 1);
    if(kept[weak])
      weak = 1 - weak;
    if(kept[weak])
      continue;
    for(std::size_t e : arc[weak]) {
      source[e] = no_trim;
      --deg[g.eu[e]];
      --deg[g.ev[e]];
      ++removed;
    }
  }
  return removed;
}

/// Where a trim runs at its free end: the line through the centroid of its
/// last `span` + 1 vertices (fewer if the chain ends or meets a corner first),
/// along the unit vector from the mean of the two oldest of them to the mean
/// of the two newest, and the mean length of their edges. On a chain that
/// stair-steps across a crease two consecutive vertices lie on either side of
/// it, so the zig-zag averages out.
struct Trim_end_line
{
  std::array<double, 3> origin{{0, 0, 0}}, tangent{{0, 0, 0}};
  double mean_length = 0;
};

template <class Graph>
Trim_end_line trim_end_line(const Graph& g, const std::vector<signed char>& source,
                            const std::vector<std::size_t>& deg, std::size_t a, std::size_t span)
{
  std::vector<std::size_t> chain(1, a);
  std::size_t cur = a, prev_edge = Graph::npos;
  double length = 0;
  while(chain.size() <= span) {
    std::size_t next = Graph::npos, e_next = Graph::npos;
    for(auto it = g.begin(cur); it != g.end(cur); ++it)
      if(source[it->second] != no_trim && it->second != prev_edge) {
        next = it->first;
        e_next = it->second;
      }
    if(next == Graph::npos || next == a)
      break;
    length += g.length[e_next];
    chain.push_back(next);
    cur = next;
    prev_edge = e_next;
    if(deg[cur] != 2)
      break;
  }
  Trim_end_line line;
  const std::size_t n = chain.size();
  if(n < 2)
    return line;
  line.mean_length = length / double(n - 1);
  const std::size_t pair = n >= 4 ? 2 : 1; // vertices averaged at each end
  double norm = 0;
  for(int c = 0; c < 3; ++c) {
    double newer = 0, older = 0, all = 0;
    for(std::size_t k = 0; k < pair; ++k) {
      newer += g.point[chain[k]][c];
      older += g.point[chain[n - 1 - k]][c];
    }
    for(std::size_t v : chain)
      all += g.point[v][c];
    line.origin[c] = all / double(n);
    line.tangent[c] = (newer - older) / double(pair);
    norm += line.tangent[c] * line.tangent[c];
  }
  norm = std::sqrt(norm);
  for(int c = 0; c < 3; ++c)
    line.tangent[c] = norm > 0 ? line.tangent[c] / norm : 0;
  return line;
}

/// Closes gaps of at most `max_edges` edges. From a free end (a vertex with
/// one trim edge), a path of non-trim edges through vertices of no trim edge
/// reaches either another free end, turning by at most `max_turn_deg` at every
/// vertex (both ends included), or a vertex of another trim curve, turning by
/// at most that much at every vertex but the last (a T-junction missed by a
/// gap). End-to-end gaps win over T gaps, then shorter gaps, then the
/// straightest; ties by index. A gap is counted in edges of the trim it
/// continues: no gap edge is longer than `max_edge_ratio` times the trim edge
/// at the free end (on a mesh of long rulings between short crease edges, one
/// ruling is not a gap of one edge). Returns the number of closed gaps. The
/// gap edges take the source `gap_source(s1, s2)` of the two pieces.
///
/// A trim that stair-steps across a crease (mesh edges oblique to it) turns
/// by up to 90° at every vertex, and so does the gap that continues it. So a
/// gap is also closed when it stays in the trim's corridor
/// (doc/design_decisions.md, "Stair-stepped creases"): with the line of
/// `trim_end_line()` over `corridor_span` edges and its direction `t`, every
/// gap vertex lies ahead of the previous one (by at least a quarter of the
/// step along `t`) and within `corridor_width` times the trim's mean edge
/// length of that line, and the gap advances along `t` by at most
/// `max_edges` + 1/2 of those edges (so it may have up to twice as many
/// edges as a straight one); end to end, the far piece runs towards the
/// free end (its own tangent within `max_turn_deg` of `-t`) and the free end
/// lies within its corridor. `corridor_span` 0: no corridor gaps.
template <class Graph, class GapSource>
std::size_t close_gaps(const Graph& g, std::vector<signed char>& source, std::size_t max_edges, double max_turn_deg,
                       GapSource gap_source, double max_edge_ratio = 3, std::size_t corridor_span = 0,
                       double corridor_width = 0.75)
{
  std::vector<std::size_t> deg = trim_degrees(g, source);
  const double cos_max = std::cos(max_turn_deg * std::acos(-1.0) / 180.0);
  auto direction = [&](std::size_t a, std::size_t b) { // unit vector a -> b
    std::array<double, 3> d;
    double n = 0;
    for(int c = 0; c < 3; ++c) {
      d[c] = g.point[b][c] - g.point[a][c];
      n += d[c] * d[c];
    }
    n = std::sqrt(n);
    for(int c = 0; c < 3; ++c)
      d[c] = n > 0 ? d[c] / n : 0;
    return d;
  };
  auto dot = [](const std::array<double, 3>& a, const std::array<double, 3>& b) {
    return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
  };
  // The trim neighbour and trim edge of a free end.
  auto free_end = [&](std::size_t v, std::size_t& nb, std::size_t& te) {
    for(auto it = g.begin(v); it != g.end(v); ++it)
      if(source[it->second] != no_trim) {
        nb = it->first;
        te = it->second;
      }
  };
  struct Gap
  {
    int kind = -1; // 1: end to end, 0: T
    double score = -2;
    std::vector<std::size_t> vertices, edges;
    std::size_t target_edge = Graph::npos; // a trim edge at the far end (names its source)
  };
  auto better = [](const Gap& x, const Gap& y) {
    if(x.kind != y.kind)
      return x.kind > y.kind;
    if(x.edges.size() != y.edges.size())
      return x.edges.size() < y.edges.size();
    return x.score > y.score;
  };
  std::size_t closed = 0;
  std::vector<std::size_t> path_v, path_e;
  // Distance of `w` from `line`, and its abscissa along the line from the free end `a`.
  auto offset = [&](const Trim_end_line& line, std::size_t a, std::size_t w, double& along) {
    std::array<double, 3> d, da;
    for(int c = 0; c < 3; ++c) {
      d[c] = g.point[w][c] - line.origin[c];
      da[c] = g.point[w][c] - g.point[a][c];
    }
    const double x = dot(d, line.tangent);
    along = dot(da, line.tangent);
    return std::sqrt((std::max)(0.0, dot(d, d) - x * x));
  };
  for(std::size_t a = 0; a < g.number_of_vertices(); ++a) {
    if(deg[a] != 1)
      continue;
    std::size_t na = 0, ea = 0;
    free_end(a, na, ea);
    const Trim_end_line la = corridor_span > 0 ? trim_end_line(g, source, deg, a, corridor_span) : Trim_end_line();
    double width_a = la.mean_length;
    // A zig-zag gap is measured along the crease: it advances by at most
    // `max_edges` + 1/2 of the trim's edges (in at most twice as many edges).
    const double corridor_reach = (double(max_edges) + 0.5) * width_a;
    width_a *= corridor_width;
    // Whether a gap ending at the free end `b` continues the corridor of `a` end to end.
    auto corridor_meets = [&](std::size_t b) {
      double along = 0;
      const Trim_end_line lb = trim_end_line(g, source, deg, b, corridor_span);
      return -dot(la.tangent, lb.tangent) >= cos_max && offset(lb, b, a, along) <= corridor_width * lb.mean_length &&
             along > 0;
    };
    Gap best;
    // Depth-first over the gap paths from a; `in` is the direction arriving at
    // the current vertex, `score` the smallest cosine of a turn so far (-2 once
    // the path has turned too much), `in_corridor` whether it keeps to a's corridor.
    path_v.assign(1, a);
    path_e.clear();
    auto extend = [&](auto&& self, const std::array<double, 3>& in, double score, bool in_corridor,
                      double last_along) -> void {
      const std::size_t u = path_v.back();
      for(auto it = g.begin(u); it != g.end(u); ++it) {
        const std::size_t w = it->first;
        if(source[it->second] != no_trim || std::find(path_v.begin(), path_v.end(), w) != path_v.end() ||
           g.length[it->second] > max_edge_ratio * g.length[ea])
          continue;
        const std::array<double, 3> d = direction(u, w);
        double s = (std::min)(score, dot(in, d));
        if(s < cos_max)
          s = -2;
        double along = 0;
        const bool corridor = in_corridor && offset(la, a, w, along) <= width_a &&
                              along - last_along >= 0.25 * g.length[it->second] && along <= corridor_reach;
        if(s < cos_max && !corridor)
          continue;
        path_v.push_back(w);
        path_e.push_back(it->second);
        if(deg[w] > 0) { // reached a trim vertex: a candidate gap
          Gap c;
          c.score = s;
          c.kind = 0;
          bool ok = corridor;
          if(deg[w] == 1) {
            std::size_t nb = 0;
            free_end(w, nb, c.target_edge);
            c.score = s < cos_max ? -2 : (std::min)(s, dot(d, direction(w, nb)));
            c.kind = 1;
            ok = corridor && corridor_meets(w);
          } else {
            for(auto jt = g.begin(w); jt != g.end(w); ++jt) // any trim edge at w names its source
              if(source[jt->second] != no_trim)
                c.target_edge = jt->second;
          }
          if(c.score >= cos_max || ok) {
            c.vertices = path_v;
            c.edges = path_e;
            if(best.kind < 0 || better(c, best))
              best = std::move(c);
          }
        } else if(path_e.size() < (corridor ? 2 * max_edges : max_edges)) {
          self(self, d, s, corridor, along);
        }
        path_v.pop_back();
        path_e.pop_back();
      }
    };
    if(max_edges > 0)
      extend(extend, direction(na, a), 1.0, corridor_span > 0 && width_a > 0, 0.0);
    if(best.kind < 0)
      continue;
    const signed char s = gap_source(source[ea], source[best.target_edge]);
    for(std::size_t e : best.edges)
      source[e] = s;
    for(std::size_t k = 0; k < best.vertices.size(); ++k)
      deg[best.vertices[k]] += (k == 0 || k + 1 == best.vertices.size()) ? 1 : 2;
    ++closed;
  }
  return closed;
}

} // namespace internal
} // namespace FlowRep
} // namespace CGAL

#endif // CGAL_FLOWREP_INTERNAL_TRIM_EDGE_GRAPH_H
