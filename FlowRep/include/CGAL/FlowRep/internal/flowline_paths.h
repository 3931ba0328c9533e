// SPDX-License-Identifier: GPL-3.0-or-later
// Copyright (c) 2026 The FlowRep developers.
#ifndef CGAL_FLOWREP_INTERNAL_FLOWLINE_PATHS_H
#define CGAL_FLOWREP_INTERNAL_FLOWLINE_PATHS_H

/// \file internal/flowline_paths.h
/// Edge paths on the flattened mesh: tracing the initial (conservative)
/// flowlines of a strand labelling (thesis §6.1.2, doc/design_decisions.md,
/// "Flowline extraction"), splitting spirals (doc/design_decisions.md, "Flowline
/// extraction"), end tangents and crossings (doc/design_decisions.md, "Network
/// model and measures") for the flowline affinity graph. Not part of the API.

#include <CGAL/FlowRep/internal/flowline_mesh_data.h>
#include <algorithm>
#include <cstddef>
#include <functional>
#include <vector>

namespace CGAL {
namespace FlowRep {
namespace internal {
namespace flowlines { // names of the flowline extraction, apart from other stages' helpers

/// Projectivity cost p_f (Eq. 5.5) of a vertex path given by vertex indices
/// (open or closed), used to rank alternatives ("most projectable first").
using Path_scorer = std::function<double(const std::vector<std::size_t>& verts, bool closed)>;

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
  (doc/design_decisions.md, "Flowline extraction"): v is regular and not a trim
  vertex, the two edges are opposite in the cyclic order (interior valence 4: two
  positions apart; border valence 3: the two border edges), and they turn by at
  most `max_turn` degrees in the tangent plane (which keeps every flowline free
  of sharp turns).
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

/*
  Spiral detection and splitting (doc/design_decisions.md, "Flowline extraction",
  §6.2.2).

  Opposite edges of quads with the same label form chains across the strand
  (each edge has at most two quads, so the chains are paths or cycles).
  Position k of a flowline "has completed a turn" when a chain of c opposite
  steps leads from its edge e_k to an earlier edge e_j of the same piece such
  that
   - the flowline runs through e_j in the direction the chain transports
     from e_k (it came back beside itself going the same way: a closed planar
     loop over two poles meets its own edges running the other way), or in
     either direction when e_j is the opposite side of one of e_k's quads
     (c = 1, "directly parallel": a flowline that loops round and crosses
     itself comes back beside its own first edges the other way) and k - j > 2,
     and
   - c < k - j: the flowline travelled further than the chain, so it is the
     flowline that winds, not the chain (on a helical grid the straight
     rulings are linked to their next edge by a chain once around the
     cylinder, c = around > 1 = k - j).
  Chains are followed for at most `chain_limit` steps.
*/
template <class MeshData>
class Spiral_splitter
{
public:
  Spiral_splitter(const MeshData& d, const std::vector<std::size_t>& label, std::size_t chain_limit,
                  std::size_t phase_candidates, const Path_scorer& score)
      : m_d(d), m_chain_limit(chain_limit), m_phase_candidates(phase_candidates), m_score(score),
        m_opp(2 * d.ne, Link{fl_npos, false}), m_pos(d.ne, 0), m_stamp(d.ne, 0)
  {
    for(const auto& op : d.opposite_pairs) {
      if(label[op.a] == fl_npos || label[op.a] != label[op.b])
        continue;
      add_link(op.a, op.b, op.same);
      add_link(op.b, op.a, op.same);
    }
  }

  /// The pieces of p (p itself if it does not spiral); `splits` counts the added pieces.
  std::vector<Edge_path> split(const Edge_path& p, std::size_t& splits)
  {
    const std::size_t m = p.edges.size();
    std::vector<char> fwd = traversal(p);
    // On a closed loop the distance along the flowline is the cyclic one (a
    // loop's last edge is next to its first).
    const std::size_t first_cut = first_turn(p.edges, fwd, 0, p.closed ? m : 0);
    if(first_cut >= m)
      return {p};

    auto opened = [&](std::size_t s) { // a closed loop opened at vertex position s
      Edge_path q;
      q.strand = p.strand;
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
    // Try several phases (where the first piece ends, or where a loop is
    // opened); keep the most projectable set of pieces (ties: the first).
    const std::size_t nc = (std::max<std::size_t>)(1, (std::min)(m_phase_candidates, first_cut));
    std::vector<Edge_path> best;
    double best_cost = 0;
    for(std::size_t c = 0; c < nc; ++c) {
      std::vector<std::size_t> starts;
      std::vector<Edge_path> pieces;
      if(p.closed) {
        const Edge_path q = opened(c * first_cut / nc); // opened in [0, first_cut)
        pieces = pieces_of(q, greedy_cuts(q.edges, traversal(q), 0));
      } else {
        const std::size_t t = first_cut - c * (first_cut - 1) / (nc > 1 ? nc - 1 : 1); // first cut in [1, first_cut]
        starts = greedy_cuts(p.edges, fwd, t);
        starts.insert(starts.begin(), 0);
        pieces = pieces_of(p, starts);
      }
      double cost = 0;
      for(const Edge_path& r : pieces)
        cost += m_score(r.verts, false);
      if(best.empty() || cost < best_cost) {
        best = std::move(pieces);
        best_cost = cost;
      }
    }
    splits += best.size() - 1;
    return best;
  }

private:
  struct Link { std::size_t to; bool same; };

  void add_link(std::size_t a, std::size_t b, bool same)
  {
    for(std::size_t s = 0; s < 2; ++s)
      if(m_opp[2 * a + s].to == fl_npos) {
        m_opp[2 * a + s] = Link{b, same};
        return;
      }
  }

  // Whether path p runs through each of its edges along the edge's canonical direction.
  std::vector<char> traversal(const Edge_path& p) const
  {
    std::vector<char> fwd(p.edges.size());
    for(std::size_t k = 0; k < p.edges.size(); ++k)
      fwd[k] = m_d.edge_vertices[p.edges[k]][0] == p.verts[k] ? 1 : 0;
    return fwd;
  }

  // Smallest k > from at which the piece starting at `from` has completed a
  // turn; edges.size() if none. `cyclic` is the loop length for a closed
  // loop seen as a whole, 0 for open pieces.
  std::size_t first_turn(const std::vector<std::size_t>& edges, const std::vector<char>& fwd, std::size_t from,
                         std::size_t cyclic = 0)
  {
    ++m_stamp_id;
    for(std::size_t k = from; k < edges.size(); ++k) {
      if(k > from && turned(edges, fwd, from, k, cyclic))
        return k;
      m_stamp[edges[k]] = m_stamp_id;
      m_pos[edges[k]] = k;
    }
    return edges.size();
  }

  bool turned(const std::vector<std::size_t>& edges, const std::vector<char>& fwd, std::size_t from, std::size_t k,
              std::size_t cyclic) const
  {
    const std::size_t ek = edges[k];
    const std::size_t depth = (std::min)(k - from, m_chain_limit);
    for(std::size_t s = 0; s < 2; ++s) {
      Link l = m_opp[2 * ek + s];
      std::size_t prev = ek;
      bool orient = fwd[k] != 0; // transported direction, relative to the current edge's canonical one
      for(std::size_t c = 1; c < depth && l.to != fl_npos && l.to != ek; ++c) {
        const std::size_t x = l.to;
        orient = l.same ? orient : !orient;
        if(m_stamp[x] == m_stamp_id) {
          const std::size_t j = m_pos[x];
          const std::size_t along = cyclic > 0 ? (std::min)(k - j, cyclic - (k - j)) : k - j;
          // Indirectly parallel (c > 1): only in the transported direction (a
          // planar loop over two poles meets its own edges running the other
          // way). Directly parallel (c = 1, opposite sides of one quad): in
          // either direction, as §6.2.2 has it; more than two edges along (two
          // is a path around one quad's corner).
          if(j < k && along > c && ((fwd[j] != 0) == orient || (c == 1 && along > 2)))
            return true;
        }
        const Link& a = m_opp[2 * x];
        const Link& b = m_opp[2 * x + 1];
        const Link next = a.to != prev ? a : b;
        if(next.to == prev) // dead end (the only neighbour is where we came from)
          break;
        prev = x;
        l = next;
      }
    }
    return false;
  }

  std::vector<std::size_t> greedy_cuts(const std::vector<std::size_t>& edges, const std::vector<char>& fwd,
                                       std::size_t from)
  {
    std::vector<std::size_t> starts{from};
    while(true) {
      const std::size_t k = first_turn(edges, fwd, starts.back());
      if(k >= edges.size())
        return starts;
      starts.push_back(k);
    }
  }

  const MeshData& m_d;
  std::size_t m_chain_limit, m_phase_candidates;
  const Path_scorer& m_score;
  std::vector<Link> m_opp;
  std::vector<std::size_t> m_pos, m_stamp;
  std::size_t m_stamp_id = 0;
};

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
  Pairs (f, g), f < g, of paths that cross (doc/design_decisions.md, "Network
  model and measures"): both pass through a vertex v as interior vertices and
  their edges interleave in the cyclic order around v. Each pair is listed once,
  sorted.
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

} // namespace flowlines
// Calls f(x, y) for every pair x < y of indices into `ends` (sorted by their vertex
// `v`) of two path ends at the same vertex: the candidate joints of the near-miss
// bridging and the shared-end arcs of the flowline affinity graph (thesis §6.1.2).
template <class End, class F>
void for_each_pair_of_ends_at_a_vertex(const std::vector<End>& ends, F f)
{
  for(std::size_t i = 0; i < ends.size();) {
    std::size_t j = i;
    while(j < ends.size() && ends[j].v == ends[i].v)
      ++j;
    for(std::size_t x = i; x < j; ++x)
      for(std::size_t y = x + 1; y < j; ++y)
        f(x, y);
    i = j;
  }
}

} // namespace internal
} // namespace FlowRep
} // namespace CGAL

#endif // CGAL_FLOWREP_INTERNAL_FLOWLINE_PATHS_H
