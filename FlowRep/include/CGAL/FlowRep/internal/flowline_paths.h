// SPDX-License-Identifier: GPL-3.0-or-later
// Copyright (c) 2026 The FlowRep developers.
#ifndef CGAL_FLOWREP_INTERNAL_FLOWLINE_PATHS_H
#define CGAL_FLOWREP_INTERNAL_FLOWLINE_PATHS_H

/// \file internal/flowline_paths.h
/// Edge paths on the flattened mesh: tracing the initial (conservative)
/// flowlines of a strand labelling (thesis §6.1.2, DESIGN §3.4), splitting
/// spirals (DESIGN §3.5), end tangents and crossings (DESIGN §3.6) for the
/// flowline affinity graph. Not part of the API.

#include <CGAL/FlowRep/internal/flowline_mesh_data.h>
#include <CGAL/FlowRep/internal/flowline_projectivity.h>

#include <algorithm>
#include <cstddef>
#include <vector>

namespace CGAL {
namespace FlowRep {
namespace internal {

/// A flowline as indices: open paths have |edges| = |verts| - 1; closed ones
/// have |edges| = |verts| and edges[k] joins verts[k] and verts[(k+1) % n].
struct Edge_path
{
  std::vector<std::size_t> verts;
  std::vector<std::size_t> edges;
  bool closed = false;
  std::size_t strand = fl_npos;
};

/// Edges of the mesh leaving vertex v, in cyclic order.
template <class MeshData>
inline std::pair<const std::size_t*, const std::size_t*> edges_around(const MeshData& d, std::size_t v)
{
  return {d.around.data() + d.around_offset[v], d.around.data() + d.around_offset[v + 1]};
}

/*
  Whether a strand continues straight through vertex v along edges a and b
  (DESIGN §3.4): v is regular and not a trim vertex, the two edges are opposite
  in the cyclic order (interior valence 4: two positions apart; border
  valence 3: the two border edges), and they turn by at most `max_turn` degrees
  in the tangent plane (which keeps every flowline free of sharp turns).
*/
template <class MeshData>
bool continues_straight(const MeshData& d, std::size_t v, std::size_t a, std::size_t b, double max_turn)
{
  if(!d.vertex_is_regular[v] || d.vertex_is_trim[v])
    return false;
  if(d.vertex_is_border[v]) {
    if(!d.edge_is_border[a] || !d.edge_is_border[b])
      return false;
  } else {
    const std::size_t pa = d.position_around(v, a), pb = d.position_around(v, b);
    const std::size_t diff = pa > pb ? pa - pb : pb - pa;
    if(diff != 2)
      return false;
  }
  return turn_angle_deg(d.direction_from(a, v), d.direction_from(b, v), d.normal[v]) <= max_turn;
}

/*
  Initial flowlines of an edge labelling (§6.1.2): every labelled edge
  (label != fl_npos) lies in exactly one path; paths of one label are joined
  only through vertices where the label continues straight, and end
  everywhere else (irregular vertices, trim vertices, branchings, turns).
*/
template <class MeshData>
std::vector<Edge_path> trace_strand_paths(const MeshData& d, const std::vector<std::size_t>& label, double max_turn)
{
  // link[2e + s]: the edge continuing e through its endpoint s (0 = source, 1 = target).
  std::vector<std::size_t> link(2 * d.ne, fl_npos);
  std::vector<std::size_t> here;
  for(std::size_t v = 0; v < d.nv; ++v) {
    if(!d.vertex_is_regular[v] || d.vertex_is_trim[v])
      continue;
    here.clear();
    auto [b, e] = edges_around(d, v);
    for(const std::size_t* it = b; it != e; ++it)
      if(label[*it] != fl_npos)
        here.push_back(*it);
    for(std::size_t i = 0; i < here.size(); ++i) {
      std::size_t partner = fl_npos, count = 0;
      for(std::size_t j = 0; j < here.size(); ++j)
        if(j != i && label[here[j]] == label[here[i]]) {
          partner = here[j];
          ++count;
        }
      if(count != 1 || !continues_straight(d, v, here[i], partner, max_turn))
        continue;
      const std::size_t s = d.edge_vertices[here[i]][0] == v ? 0 : 1;
      link[2 * here[i] + s] = partner;
    }
  }
  std::vector<Edge_path> paths;
  std::vector<char> visited(d.ne, 0);
  auto trace = [&](std::size_t e0, std::size_t start_vertex) {
    Edge_path p;
    p.strand = label[e0];
    p.verts.push_back(start_vertex);
    std::size_t e = e0, v = start_vertex;
    while(true) {
      visited[e] = 1;
      p.edges.push_back(e);
      const std::size_t w = d.other_end(e, v);
      const std::size_t s = d.edge_vertices[e][0] == w ? 0 : 1;
      const std::size_t next = link[2 * e + s];
      if(next == e0 && w == start_vertex) { // back at the start: a closed loop
        p.closed = true;
        break;
      }
      p.verts.push_back(w);
      if(next == fl_npos || visited[next])
        break;
      e = next;
      v = w;
    }
    paths.push_back(std::move(p));
  };
  // Open chains first (from an edge end without continuation), then the loops.
  for(std::size_t e = 0; e < d.ne; ++e) {
    if(label[e] == fl_npos || visited[e])
      continue;
    for(std::size_t s = 0; s < 2 && !visited[e]; ++s)
      if(link[2 * e + s] == fl_npos)
        trace(e, d.edge_vertices[e][s]);
  }
  for(std::size_t e = 0; e < d.ne; ++e)
    if(label[e] != fl_npos && !visited[e])
      trace(e, d.edge_vertices[e][0]);
  return paths;
}

/// Classes of edges that are quad-opposite directly or through a chain of
/// opposite edges with the same label (DESIGN §3.5); class id = smallest edge index.
template <class MeshData>
std::vector<std::size_t> opposite_classes(const MeshData& d, const std::vector<std::size_t>& label)
{
  Union_find uf(d.ne);
  for(const auto& op : d.opposite_pairs)
    if(label[op.a] != fl_npos && label[op.a] == label[op.b])
      uf.unite(op.a, op.b);
  std::vector<std::size_t> cls(d.ne);
  for(std::size_t e = 0; e < d.ne; ++e)
    cls[e] = uf.find(e);
  return cls;
}

/// Cuts of `edges` (from position `from`) into maximal pieces without two
/// edges of one opposite class: returns the piece start positions (first = from).
inline std::vector<std::size_t> greedy_spiral_cuts(const std::vector<std::size_t>& edges, std::size_t from,
                                                   const std::vector<std::size_t>& cls,
                                                   std::vector<std::size_t>& stamp, std::size_t& stamp_id)
{
  std::vector<std::size_t> starts{from};
  ++stamp_id;
  for(std::size_t k = from; k < edges.size(); ++k) {
    const std::size_t c = cls[edges[k]];
    if(stamp[c] == stamp_id) {
      starts.push_back(k);
      ++stamp_id;
    }
    stamp[c] = stamp_id;
  }
  return starts;
}

/*
  Splits a spiral (DESIGN §3.5, §6.2.2): a path is cut where an edge becomes
  (chain-)opposite to an earlier edge of the same piece, i.e. where it has
  completed a turn but not yet become parallel to itself. Among up to
  `phase_candidates` choices of the first cut (open paths) or of the point
  where a closed loop is opened, the one with the smallest total projectivity
  cost of the pieces wins (ties: the earliest candidate). Paths that do not
  spiral are returned unchanged. `splits` counts the pieces added.
*/
template <class MeshData>
std::vector<Edge_path> split_spiral(const MeshData& d, const Edge_path& p, const std::vector<std::size_t>& cls,
                                    std::size_t phase_candidates, const Projectivity_parameters& prm,
                                    std::vector<std::size_t>& stamp, std::size_t& stamp_id, std::size_t& splits)
{
  const std::size_t m = p.edges.size();
  // Does it spiral at all? First repeat position from the start.
  const std::vector<std::size_t> greedy = greedy_spiral_cuts(p.edges, 0, cls, stamp, stamp_id);
  if(greedy.size() == 1)
    return {p};
  const std::size_t first_cut = greedy[1]; // length of the longest non-spiralling prefix

  // Rotated copy of a closed loop, opened at vertex position s.
  auto opened = [&](std::size_t s) {
    Edge_path q;
    q.strand = p.strand;
    q.closed = false;
    for(std::size_t k = 0; k < m; ++k) {
      q.edges.push_back(p.edges[(s + k) % m]);
      q.verts.push_back(p.verts[(s + k) % m]);
    }
    q.verts.push_back(p.verts[s % m]);
    return q;
  };
  auto pieces_of = [&](const Edge_path& q, const std::vector<std::size_t>& starts) {
    std::vector<Edge_path> out;
    for(std::size_t i = 0; i < starts.size(); ++i) {
      const std::size_t a = starts[i], b = i + 1 < starts.size() ? starts[i + 1] : q.edges.size();
      if(b <= a)
        continue;
      Edge_path r;
      r.strand = q.strand;
      r.edges.assign(q.edges.begin() + std::ptrdiff_t(a), q.edges.begin() + std::ptrdiff_t(b));
      r.verts.assign(q.verts.begin() + std::ptrdiff_t(a), q.verts.begin() + std::ptrdiff_t(b) + 1);
      out.push_back(std::move(r));
    }
    return out;
  };
  auto cost_of = [&](const std::vector<Edge_path>& pieces) {
    double c = 0;
    for(const Edge_path& r : pieces)
      c += path_projectivity(d, r.verts, false, prm);
    return c;
  };

  const std::size_t nc = (std::max<std::size_t>)(1, (std::min)(phase_candidates, first_cut));
  std::vector<Edge_path> best;
  double best_cost = 0;
  for(std::size_t c = 0; c < nc; ++c) {
    std::vector<Edge_path> pieces;
    if(p.closed) {
      const std::size_t s = c * first_cut / nc; // where the loop is opened, in [0, first_cut)
      const Edge_path q = opened(s);
      pieces = pieces_of(q, greedy_spiral_cuts(q.edges, 0, cls, stamp, stamp_id));
    } else {
      const std::size_t t = first_cut - c * (first_cut - 1) / (nc > 1 ? nc - 1 : 1); // first cut in [1, first_cut]
      std::vector<std::size_t> starts = greedy_spiral_cuts(p.edges, t, cls, stamp, stamp_id);
      starts.insert(starts.begin(), 0);
      pieces = pieces_of(p, starts);
    }
    const double cost = cost_of(pieces);
    if(best.empty() || cost < best_cost) {
      best = std::move(pieces);
      best_cost = cost;
    }
  }
  splits += best.size() - 1;
  return best;
}

/// Unit chord from the end vertex of an open path (side 0 = front, 1 = back) to
/// the point at arc length `window` along it (the whole path if shorter): the
/// flowline tangent "averaged over a neighbourhood" of §6.2.1.
template <class MeshData>
Vec3 end_tangent(const MeshData& d, const Edge_path& p, std::size_t side, double window)
{
  const std::size_t n = p.verts.size();
  auto vert = [&](std::size_t k) { return side == 0 ? p.verts[k] : p.verts[n - 1 - k]; };
  const Vec3& o = d.point[vert(0)];
  double acc = 0;
  Vec3 target = d.point[vert(n - 1)];
  for(std::size_t k = 1; k < n; ++k) {
    const Vec3& a = d.point[vert(k - 1)];
    const Vec3& b = d.point[vert(k)];
    const double l = norm(b - a);
    if(acc + l >= window && l > 0) {
      target = a + ((window - acc) / l) * (b - a);
      break;
    }
    acc += l;
  }
  Vec3 t = target - o;
  if(!(norm(t) > 1e-12 * (d.h > 0 ? d.h : 1.0))) { // degenerate (path folds back onto its end): first edge
    const std::size_t e = side == 0 ? p.edges.front() : p.edges.back();
    t = d.direction_from(e, vert(0));
  }
  return normalized(t);
}

/// The two edges of path p at its vertex position k (k interior, or any k if closed).
inline std::pair<std::size_t, std::size_t> edges_at(const Edge_path& p, std::size_t k)
{
  const std::size_t m = p.edges.size();
  const std::size_t before = k == 0 ? p.edges[m - 1] : p.edges[k - 1];
  return {before, p.edges[k % m]};
}

/*
  Pairs (f, g), f < g, of paths that cross (DESIGN §3.6): both pass through a
  vertex v as interior vertices and their edges interleave in the cyclic order
  around v. Each pair is listed once, sorted.
*/
template <class MeshData>
std::vector<std::pair<std::size_t, std::size_t>> crossing_pairs(const MeshData& d, const std::vector<Edge_path>& paths)
{
  struct Pass { std::size_t v, path, a, b; };
  std::vector<Pass> passes;
  for(std::size_t i = 0; i < paths.size(); ++i) {
    const Edge_path& p = paths[i];
    const std::size_t n = p.verts.size();
    const std::size_t first = p.closed ? 0 : 1, last = p.closed ? n : (n >= 1 ? n - 1 : 0);
    for(std::size_t k = first; k < last; ++k) {
      const std::size_t v = p.verts[k];
      const auto [e1, e2] = edges_at(p, k);
      std::size_t a = d.position_around(v, e1), b = d.position_around(v, e2);
      if(a > b)
        std::swap(a, b);
      passes.push_back({v, i, a, b});
    }
  }
  std::sort(passes.begin(), passes.end(),
            [](const Pass& x, const Pass& y) { return x.v != y.v ? x.v < y.v : x.path < y.path; });
  std::vector<std::pair<std::size_t, std::size_t>> out;
  for(std::size_t i = 0; i < passes.size();) {
    std::size_t j = i;
    while(j < passes.size() && passes[j].v == passes[i].v)
      ++j;
    for(std::size_t x = i; x < j; ++x)
      for(std::size_t y = x + 1; y < j; ++y) {
        const Pass& p = passes[x];
        const Pass& q = passes[y];
        if(p.path == q.path)
          continue;
        const bool in1 = p.a < q.a && q.a < p.b, in2 = p.a < q.b && q.b < p.b;
        if(in1 != in2)
          out.emplace_back((std::min)(p.path, q.path), (std::max)(p.path, q.path));
      }
    i = j;
  }
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
  return out;
}

} // namespace internal
} // namespace FlowRep
} // namespace CGAL

#endif // CGAL_FLOWREP_INTERNAL_FLOWLINE_PATHS_H
