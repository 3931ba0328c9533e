// SPDX-License-Identifier: GPL-3.0-or-later
// Copyright (c) 2026 The FlowRep developers.
#ifndef CGAL_FLOWREP_INTERNAL_RELIABLE_FLOWLINES_H
#define CGAL_FLOWREP_INTERNAL_RELIABLE_FLOWLINES_H

/// \file internal/reliable_flowlines.h
/// Reliable flowline extraction (thesis §6.2.2): per reliable strand, join
/// initial flowlines at their shared ends into closed loops first (most
/// projectable first), then into the longest open paths that cannot be
/// extended (ties: most projectable). Not part of the API.

#include <CGAL/FlowRep/internal/flowline_mesh_data.h>
#include <CGAL/FlowRep/internal/flowline_paths.h>

#include <algorithm>
#include <cstddef>
#include <queue>
#include <set>
#include <tuple>
#include <utility>
#include <vector>

namespace CGAL {
namespace FlowRep {
namespace internal {
namespace flowlines { // names of the flowline extraction, apart from other stages' helpers

struct Reliable_extraction_parameters
{
  double max_join_angle = 45; // degrees between the end tangents of two joined flowlines
  double max_turn_angle = 45; // degrees between the joined mesh edges (waived at trim vertices)
  double tangent_window = 5;  // in mean edge lengths
};

/// Appends path `p` to `r` (forward or reversed), sharing `r`'s last vertex.
inline void append_piece(Edge_path& r, const Edge_path& p, bool fwd)
{
  if(fwd) {
    r.verts.insert(r.verts.end(), p.verts.begin() + (r.verts.empty() ? 0 : 1), p.verts.end());
    r.edges.insert(r.edges.end(), p.edges.begin(), p.edges.end());
  } else {
    r.verts.insert(r.verts.end(), p.verts.rbegin() + (r.verts.empty() ? 0 : 1), p.verts.rend());
    r.edges.insert(r.edges.end(), p.edges.rbegin(), p.edges.rend());
  }
}

/*
  Near-miss bridging (§6.2.2; doc/design_decisions.md, "Real meshes: flowlines
  through near-misses, no fragments, the d_max promise kept"): two open
  reliable flowlines of different strands whose ends meet at a non-trim vertex
  are one flowline cut by the strand clustering when their end edges continue
  each other there: opposite around a regular vertex, or turning by at most
  `max_turn_angle` with end tangents within `max_join_angle` at an irregular
  one. Such ends are joined, straightest pair first, each end at most once; a
  chain whose two free ends are joined comes back to itself and is a loop
  (a grid line around a shape cut into pieces of different strands). The
  joined flowline takes the strand of its longest piece.
*/
template <class MeshData>
std::vector<Edge_path> bridge_near_misses(const MeshData& d, std::vector<Edge_path> paths,
                                          const Reliable_extraction_parameters& prm)
{
  const std::size_t n = paths.size();
  const double window = prm.tangent_window * d.h;
  struct End { std::size_t v, path, side, edge; };
  std::vector<End> ends;
  for(std::size_t i = 0; i < n; ++i) {
    const Edge_path& p = paths[i];
    if(p.closed || p.edges.empty())
      continue;
    for(std::size_t s = 0; s < 2; ++s) {
      const std::size_t v = s == 0 ? p.verts.front() : p.verts.back();
      if(!d.vertex_is_trim[v])
        ends.push_back({v, i, s, s == 0 ? p.edges.front() : p.edges.back()});
    }
  }
  std::sort(ends.begin(), ends.end(), [](const End& a, const End& b) {
    return std::tie(a.v, a.path, a.side) < std::tie(b.v, b.path, b.side);
  });
  struct Join { double turn; std::size_t a, b; }; // indices into `ends`
  std::vector<Join> joins;
  for_each_pair_of_ends_at_a_vertex(ends, [&](std::size_t x, std::size_t y) {
    const End& a = ends[x];
    const End& b = ends[y];
    if(a.path == b.path || paths[a.path].strand == paths[b.path].strand)
      return; // same strand: the greedy extraction already chose
    const std::size_t v = a.v;
    const Vec3 da = d.direction_from(a.edge, v), db = d.direction_from(b.edge, v);
    const double turn = turn_angle_deg(da, db, d.normal[v]);
    if(turn > prm.max_turn_angle || angle_deg(-1.0 * da, db) > prm.max_turn_angle)
      return; // a bridge turns by at most max_turn_angle, in the tangent plane and in space
    if(d.vertex_is_regular[v]) {
      if(!continues_straight(d, v, a.edge, b.edge, prm.max_turn_angle))
        return;
    } else {
      const Vec3 ta = end_tangent(d, paths[a.path], a.side, window);
      const Vec3 tb = end_tangent(d, paths[b.path], b.side, window);
      if(turn_angle_deg(ta, tb, d.normal[v]) > prm.max_join_angle)
        return;
    }
    joins.push_back({turn, x, y});
  });
  std::sort(joins.begin(), joins.end(),
            [](const Join& a, const Join& b) { return std::tie(a.turn, a.a, a.b) < std::tie(b.turn, b.a, b.b); });
  // partner[2 * path + side]: the (path, side) end joined to it
  std::vector<std::size_t> partner(2 * n, fl_npos);
  for(const Join& jn : joins) {
    const End& a = ends[jn.a];
    const End& b = ends[jn.b];
    const std::size_t ka = 2 * a.path + a.side, kb = 2 * b.path + b.side;
    if(partner[ka] != fl_npos || partner[kb] != fl_npos)
      continue; // each end at most once; joining the two free ends of one chain closes it
    partner[ka] = kb;
    partner[kb] = ka;
  }
  std::vector<Edge_path> out;
  out.reserve(n);
  std::vector<char> done(n, 0);
  for(std::size_t i = 0; i < n; ++i) {
    if(done[i])
      continue;
    if(paths[i].closed || (partner[2 * i] == fl_npos && partner[2 * i + 1] == fl_npos)) {
      done[i] = 1;
      out.push_back(std::move(paths[i]));
      continue;
    }
    // walk to the chain's free front end (or once round a loop), then collect it front to back
    std::size_t cur = i, entry = 0; // entered through its front (side 0)
    bool loop = false;
    while(partner[2 * cur + entry] != fl_npos) {
      const std::size_t k = partner[2 * cur + entry];
      cur = k / 2;
      entry = 1 - k % 2;
      if(cur == i && entry == 0) {
        loop = true;
        break;
      }
    }
    Edge_path r;
    std::size_t best = 0, strand = paths[cur].strand;
    while(!done[cur]) {
      done[cur] = 1;
      const Edge_path& p = paths[cur];
      append_piece(r, p, entry == 0);
      if(p.edges.size() > best) {
        best = p.edges.size();
        strand = p.strand;
      }
      const std::size_t k = partner[2 * cur + (1 - entry)];
      if(k == fl_npos)
        break;
      cur = k / 2;
      entry = k % 2;
    }
    r.strand = strand;
    r.closed = loop;
    if(loop && r.verts.size() > 1 && r.verts.front() == r.verts.back())
      r.verts.pop_back(); // closed paths do not repeat their first vertex
    out.push_back(std::move(r));
  }
  return out;
}

/*
  The join graph of one strand labelling: the ends of the open initial
  flowlines (end 2i = front of flowline i, 2i+1 = back) and, for every end,
  the ends of the same strand at the same vertex that may continue it,
  straightest first.
*/
template <class MeshData>
class Flowline_joiner
{
public:
  Flowline_joiner(const MeshData& d, const std::vector<Edge_path>& initial, const std::vector<std::size_t>& strand,
                  const Reliable_extraction_parameters& prm, const Path_scorer& score)
      : m_d(d), m_initial(initial), m_strand(strand), m_prm(prm), m_score(score)
  {
    build_transitions();
  }

  /// Runs the greedy extraction; every initial flowline ends up in exactly one result path.
  std::vector<Edge_path> extract()
  {
    const std::size_t n = m_initial.size();
    m_used.assign(n, 0);
    m_stamp.assign(n, 0);
    std::vector<Edge_path> out;
    // Closed initial flowlines are reliable loops as they are.
    for(std::size_t i = 0; i < n; ++i)
      if(m_initial[i].closed) {
        m_used[i] = 1;
        out.push_back(concatenate({{i, true}}, true));
      }
    greedy(out, true);  // closed loops first
    greedy(out, false); // then the longest open paths
    return bridge_near_misses(m_d, std::move(out), m_prm);
  }

private:
  using Step = std::pair<std::size_t, bool>; // (initial flowline, traversed forward)

  void build_transitions()
  {
    const std::size_t n = m_initial.size();
    const double window = m_prm.tangent_window * m_d.h;
    m_end_vertex.assign(2 * n, fl_npos);
    m_end_tangent.assign(2 * n, Vec3{0, 0, 0});
    m_end_edge.assign(2 * n, Vec3{0, 0, 0});
    std::vector<std::size_t> order;
    for(std::size_t i = 0; i < n; ++i) {
      const Edge_path& p = m_initial[i];
      if(p.closed)
        continue;
      for(std::size_t s = 0; s < 2; ++s) {
        const std::size_t end = 2 * i + s;
        const std::size_t v = s == 0 ? p.verts.front() : p.verts.back();
        m_end_vertex[end] = v;
        m_end_tangent[end] = end_tangent(m_d, p, s, window);
        m_end_edge[end] = m_d.direction_from(s == 0 ? p.edges.front() : p.edges.back(), v);
        order.push_back(end);
      }
    }
    std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
      return std::make_tuple(m_strand[a / 2], m_end_vertex[a], a) < std::make_tuple(m_strand[b / 2], m_end_vertex[b], b);
    });
    m_offset.assign(2 * n + 1, 0);
    std::vector<std::vector<std::pair<double, std::size_t>>> lists(2 * n);
    for(std::size_t i = 0; i < order.size();) {
      std::size_t j = i;
      while(j < order.size() && m_strand[order[j] / 2] == m_strand[order[i] / 2] &&
            m_end_vertex[order[j]] == m_end_vertex[order[i]])
        ++j;
      const std::size_t v = m_end_vertex[order[i]];
      for(std::size_t x = i; x < j; ++x)
        for(std::size_t y = i; y < j; ++y) {
          if(x == y)
            continue;
          const std::size_t a = order[x], b = order[y];
          const double tangent = turn_angle_deg(m_end_tangent[a], m_end_tangent[b], m_d.normal[v]);
          if(tangent > m_prm.max_join_angle)
            continue;
          const double turn = turn_angle_deg(m_end_edge[a], m_end_edge[b], m_d.normal[v]);
          if(!m_d.vertex_is_trim[v] && turn > m_prm.max_turn_angle)
            continue;
          lists[a].emplace_back(tangent + 1e-3 * turn, b);
        }
      i = j;
    }
    for(std::size_t a = 0; a < 2 * n; ++a) {
      std::sort(lists[a].begin(), lists[a].end());
      m_offset[a + 1] = m_offset[a] + lists[a].size();
      for(const auto& [c, b] : lists[a])
        m_next.push_back(b);
    }
  }

  /// Extends from end `exit` (the end we leave the path through) with the
  /// straightest unused continuation; returns true if `close_to` is reachable
  /// (a closed loop), leaving the appended steps in `steps`.
  bool walk(std::size_t exit, std::size_t close_to, std::vector<Step>& steps)
  {
    while(true) {
      std::size_t chosen = fl_npos;
      for(std::size_t k = m_offset[exit]; k < m_offset[exit + 1]; ++k) {
        const std::size_t b = m_next[k];
        if(b == close_to)
          return true;
        if(chosen == fl_npos && !m_used[b / 2] && m_stamp[b / 2] != m_walk)
          chosen = b;
      }
      if(chosen == fl_npos)
        return false;
      m_stamp[chosen / 2] = m_walk;
      steps.emplace_back(chosen / 2, chosen % 2 == 0);
      exit = chosen ^ 1;
    }
  }

  Edge_path concatenate(const std::vector<Step>& steps, bool closed) const
  {
    Edge_path r;
    r.closed = closed;
    r.strand = m_strand[steps.front().first];
    for(const auto& [i, fwd] : steps) {
      const Edge_path& p = m_initial[i];
      append_piece(r, p, fwd);
    }
    if(closed && r.verts.size() > 1 && r.verts.front() == r.verts.back())
      r.verts.pop_back(); // closed paths do not repeat their first vertex
    return r;
  }

  struct Candidate
  {
    double key1, key2; // loops: (cost, 0); open paths: (-edges, cost)
    std::size_t seed;
    std::vector<Step> steps;
    bool closed;
  };
  struct Worse
  {
    bool operator()(const Candidate& a, const Candidate& b) const
    {
      return std::tie(a.key1, a.key2, a.seed) > std::tie(b.key1, b.key2, b.seed);
    }
  };

  bool all_unused(const std::vector<Step>& steps) const
  {
    for(const auto& s : steps)
      if(m_used[s.first])
        return false;
    return true;
  }

  // Which initial flowlines a candidate uses, independent of where it was
  // seeded and of its direction (loops: also of the rotation), so that a
  // candidate waiting in the queue is not scored and queued again.
  static std::vector<std::size_t> signature(const std::vector<Step>& steps, bool closed)
  {
    std::vector<std::size_t> a;
    for(const auto& st : steps)
      a.push_back(st.first);
    std::vector<std::size_t> b(a.rbegin(), a.rend());
    if(closed) {
      std::rotate(a.begin(), std::min_element(a.begin(), a.end()), a.end());
      std::rotate(b.begin(), std::min_element(b.begin(), b.end()), b.end());
    }
    return (std::min)(a, b);
  }

  // A loop through seed end `seed` (seed = 2i + s: flowline i entered through
  // end s). A loop already in `pending` is not returned again.
  bool loop_from(std::size_t seed, Candidate& c, std::set<std::vector<std::size_t>>& pending)
  {
    const std::size_t i = seed / 2;
    if(m_used[i] || m_initial[i].closed)
      return false;
    ++m_walk;
    m_stamp[i] = m_walk;
    c.steps.assign(1, Step(i, seed % 2 == 0));
    if(!walk(seed ^ 1, seed, c.steps))
      return false;
    c.closed = true;
    c.seed = seed;
    return pending.insert(signature(c.steps, true)).second;
  }

  // The maximal open path through flowline `seed`, extended at both ends.
  // A path already in `pending` is not returned again.
  bool path_from(std::size_t seed, Candidate& c, std::set<std::vector<std::size_t>>& pending)
  {
    if(m_used[seed] || m_initial[seed].closed)
      return false;
    ++m_walk;
    m_stamp[seed] = m_walk;
    std::vector<Step> back, fwd{Step(seed, true)};
    walk(2 * seed + 1, fl_npos, fwd);
    walk(2 * seed, fl_npos, back);
    c.steps.clear();
    for(auto it = back.rbegin(); it != back.rend(); ++it)
      c.steps.emplace_back(it->first, !it->second);
    c.steps.insert(c.steps.end(), fwd.begin(), fwd.end());
    // A path whose two ends may continue each other is a loop after all.
    const std::size_t first_end = 2 * c.steps.front().first + (c.steps.front().second ? 0 : 1);
    const std::size_t last_end = 2 * c.steps.back().first + (c.steps.back().second ? 1 : 0);
    c.closed = false;
    for(std::size_t k = m_offset[last_end]; k < m_offset[last_end + 1]; ++k)
      if(m_next[k] == first_end)
        c.closed = true;
    c.seed = seed;
    return pending.insert(signature(c.steps, c.closed)).second;
  }

  // Priority keys: loops by p_f; open paths by length (mesh edges), then p_f.
  void score(Candidate& c, bool loop_stage) const
  {
    const Edge_path p = concatenate(c.steps, c.closed);
    const double pf = m_score(p.verts, c.closed);
    c.key1 = loop_stage ? pf : -double(p.edges.size());
    c.key2 = loop_stage ? 0 : pf;
  }

  void commit(const Candidate& c, std::vector<Edge_path>& out)
  {
    for(const auto& s : c.steps)
      m_used[s.first] = 1;
    out.push_back(concatenate(c.steps, c.closed));
  }

  /*
    Lazy greedy over the candidates found from every seed. A first-pass
    candidate that shares no initial flowline with any other one is
    committed at once (its rank changes nothing, so it is not scored); the
    others are committed best first. A candidate that lost a flowline to a
    better one is walked again from each of its still unused flowlines.
  */
  void greedy(std::vector<Edge_path>& out, bool loop_stage)
  {
    const std::size_t seeds = loop_stage ? 2 * m_initial.size() : m_initial.size();
    auto from = [&](std::size_t seed, Candidate& c, std::set<std::vector<std::size_t>>& pending) {
      return loop_stage ? loop_from(seed, c, pending) : path_from(seed, c, pending);
    };
    std::set<std::vector<std::size_t>> pending;
    std::vector<Candidate> first;
    for(std::size_t seed = 0; seed < seeds; ++seed) {
      Candidate c;
      if(from(seed, c, pending))
        first.push_back(std::move(c));
    }
    std::vector<std::size_t> holders(m_initial.size(), 0);
    for(const Candidate& c : first)
      for(const auto& st : c.steps)
        ++holders[st.first];
    std::priority_queue<Candidate, std::vector<Candidate>, Worse> queue;
    for(Candidate& c : first) {
      const bool alone =
          std::all_of(c.steps.begin(), c.steps.end(), [&](const Step& st) { return holders[st.first] == 1; });
      if(alone) {
        pending.erase(signature(c.steps, c.closed));
        commit(c, out);
      } else {
        score(c, loop_stage);
        queue.push(std::move(c));
      }
    }
    while(!queue.empty()) {
      Candidate c = queue.top();
      queue.pop();
      pending.erase(signature(c.steps, c.closed));
      if(all_unused(c.steps)) {
        commit(c, out);
        continue;
      }
      for(const auto& st : c.steps)
        for(std::size_t side = 0; side < (loop_stage ? 2u : 1u); ++side) {
          Candidate again;
          if(from(loop_stage ? 2 * st.first + side : st.first, again, pending)) {
            score(again, loop_stage);
            queue.push(std::move(again));
          }
        }
    }
  }

  const MeshData& m_d;
  const std::vector<Edge_path>& m_initial;
  const std::vector<std::size_t>& m_strand; // reliable strand of each initial flowline
  Reliable_extraction_parameters m_prm;
  const Path_scorer& m_score;
  std::vector<std::size_t> m_end_vertex;
  std::vector<Vec3> m_end_tangent, m_end_edge;
  std::vector<std::size_t> m_offset, m_next; // CSR of allowed continuations per end
  std::vector<char> m_used;
  std::vector<std::size_t> m_stamp;
  std::size_t m_walk = 0;
};

} // namespace flowlines
} // namespace internal
} // namespace FlowRep
} // namespace CGAL

#endif // CGAL_FLOWREP_INTERNAL_RELIABLE_FLOWLINES_H
