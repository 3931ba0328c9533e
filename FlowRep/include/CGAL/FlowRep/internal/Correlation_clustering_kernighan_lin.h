// SPDX-License-Identifier: GPL-3.0-or-later
// Copyright (c) 2026 The FlowRep developers.
#ifndef CGAL_FLOWREP_INTERNAL_CORRELATION_CLUSTERING_KERNIGHAN_LIN_H
#define CGAL_FLOWREP_INTERNAL_CORRELATION_CLUSTERING_KERNIGHAN_LIN_H

/// \file internal/Correlation_clustering_kernighan_lin.h
/// Kernighan–Lin with joins (KLj) refinement of a clustering
/// (doc/design_decisions.md, "Correlation clustering"; Keuper et al., ICCV
/// 2015). Not part of the API.

#include <CGAL/FlowRep/internal/Correlation_clustering_graph.h>

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <utility>
#include <vector>

namespace CGAL {
namespace FlowRep {
namespace internal {

/// One refinement pass after another on a labelling of a `Weighted_csr_graph`
/// (objective: maximise Σ c_e over arcs inside clusters, §6).
///
/// An outer iteration (`iterate()`):
/// 1. for every pair (A, B) of adjacent clusters of which at least one changed
///    in the previous iteration, in increasing (A, B) order: starting from the
///    nodes on the A–B boundary, move nodes one at a time between A and B, each
///    time the unmoved node of largest gain (ties: smaller index), even when
///    the gain is negative (tentative moves); keep the best prefix of the move
///    sequence, or join A and B whole if that gains more, or roll everything
///    back if nothing gains;
/// 2. for every cluster that changed in the previous iteration: the same, with
///    B a new empty cluster (splitting off a new cluster).
///
/// A tentative sequence stops after `max_moves_without_improvement` moves
/// that did not raise the best prefix (KL's full sweep would make every pair
/// cost O(|A| + |B|) on long strands).
class Kernighan_lin_with_joins
{
public:
  /// `label`: dense cluster ids 0..k-1.
  Kernighan_lin_with_joins(const Weighted_csr_graph& g, std::vector<Cc_node> label,
                           std::size_t max_moves_without_improvement)
    : m_g(g), m_label(std::move(label)), m_max_stall(max_moves_without_improvement)
  {
    const std::size_t n = m_g.number_of_nodes;
    Cc_node k = 0;
    for(Cc_node c : m_label) k = (std::max)(k, Cc_node(c + 1));
    m_members.resize(k);
    m_position.resize(n);
    for(Cc_node v = 0; v < n; ++v) {
      m_position[v] = Cc_node(m_members[m_label[v]].size());
      m_members[m_label[v]].push_back(v);
    }
    m_changed.assign(k, 1);
    m_gain.assign(n, 0.);
    m_candidate_stamp.assign(n, 0);
    m_moved_stamp.assign(n, 0);
    m_epsilon = 1e-10 * m_g.max_abs_weight;
  }

  const std::vector<Cc_node>& labels() const { return m_label; }

  /// One outer iteration; returns true if some move, join or split was kept.
  bool iterate()
  {
    const Cc_node k = Cc_node(m_members.size());
    m_modified.assign(k, 0);
    m_changed_next.assign(k, 0);
    const bool pairs_improved = refine_adjacent_pairs(boundary_triples());
    const bool splits_improved = split_changed_clusters(k);
    compact();
    return pairs_improved || splits_improved;
  }

private:
  struct Pair_node { Cc_node a, b, v; }; // v is on the boundary of clusters a < b

  // The (a, b, v) triples of the pairs of adjacent clusters of which one
  // changed in the previous iteration, sorted by (a, b, v), without repeats.
  // Listed by v (each node for each of its cut arcs), then two stable counting
  // sorts, by b and then by a: linear in the number of cut arcs.
  std::vector<Pair_node> boundary_triples() const
  {
    const std::size_t k = m_members.size();
    std::vector<Pair_node> by_v;
    for(Cc_node v = 0; v < m_g.number_of_nodes; ++v)
      for(std::size_t i = m_g.offset[v]; i < m_g.offset[v + 1]; ++i) {
        const Cc_node lv = m_label[v], lx = m_label[m_g.neighbor[i]];
        if(lv == lx || !(m_changed[lv] || m_changed[lx])) continue;
        by_v.push_back({(std::min)(lv, lx), (std::max)(lv, lx), v});
      }
    std::vector<Pair_node> by_b(by_v.size()), boundary(by_v.size());
    const auto counting_sort = [k](const std::vector<Pair_node>& in, std::vector<Pair_node>& out, auto key) {
      std::vector<std::size_t> start(k + 1, 0);
      for(const Pair_node& p : in) ++start[std::size_t(key(p)) + 1];
      for(std::size_t c = 0; c < k; ++c) start[c + 1] += start[c];
      for(const Pair_node& p : in) out[start[std::size_t(key(p))]++] = p;
    };
    counting_sort(by_v, by_b, [](const Pair_node& p) { return p.b; });
    counting_sort(by_b, boundary, [](const Pair_node& p) { return p.a; });
    boundary.erase(std::unique(boundary.begin(), boundary.end(),
                               [](const Pair_node& p, const Pair_node& q) {
                                 return p.a == q.a && p.b == q.b && p.v == q.v;
                               }),
                   boundary.end());
    return boundary;
  }

  // Step 1: a bipartition update (moves or join) for every listed pair, in order.
  bool refine_adjacent_pairs(const std::vector<Pair_node>& boundary)
  {
    bool improved = false;
    std::vector<Cc_node> candidates;
    for(std::size_t i = 0; i < boundary.size();) {
      const Cc_node a = boundary[i].a, b = boundary[i].b;
      std::size_t j = i;
      while(j < boundary.size() && boundary[j].a == a && boundary[j].b == b) ++j;
      if(!m_members[a].empty() && !m_members[b].empty()) {
        candidates.clear();
        if(m_modified[a] || m_modified[b]) // labels moved since the list was made
          collect_boundary(a, b, candidates);
        else
          for(std::size_t t = i; t < j; ++t) candidates.push_back(boundary[t].v);
        improved |= update_bipartition(a, b, candidates, true);
      }
      i = j;
    }
    return improved;
  }

  // Step 2: try to split a new cluster off each of the first k clusters that changed.
  bool split_changed_clusters(Cc_node k)
  {
    bool improved = false;
    std::vector<Cc_node> candidates;
    for(Cc_node a = 0; a < k; ++a) {
      if(!m_changed[a] || m_members[a].size() < 2) continue;
      const Cc_node b = Cc_node(m_members.size());
      m_members.emplace_back();
      m_modified.push_back(0);
      m_changed_next.push_back(0);
      candidates = m_members[a];
      improved |= update_bipartition(a, b, candidates, false);
      if(m_members[b].empty()) {
        m_members.pop_back();
        m_modified.pop_back();
        m_changed_next.pop_back();
      }
    }
    return improved;
  }

  struct Entry { double gain; Cc_node v; };
  struct Entry_less
  {
    bool operator()(const Entry& x, const Entry& y) const
    {
      if(x.gain != y.gain) return x.gain < y.gain;
      return x.v > y.v;
    }
  };

  // All nodes of a or b with an arc to the other cluster.
  void collect_boundary(Cc_node a, Cc_node b, std::vector<Cc_node>& out) const
  {
    const Cc_node small = m_members[a].size() <= m_members[b].size() ? a : b;
    const Cc_node other = small == a ? b : a;
    for(Cc_node v : m_members[small]) {
      bool on_boundary = false;
      for(std::size_t i = m_g.offset[v]; i < m_g.offset[v + 1]; ++i)
        if(m_label[m_g.neighbor[i]] == other) {
          on_boundary = true;
          out.push_back(m_g.neighbor[i]);
        }
      if(on_boundary) out.push_back(v);
    }
  }

  // Gain of moving v from its cluster to the other one of {a, b}:
  // w(v, other) - w(v, own).
  double gain_of(Cc_node v, Cc_node a, Cc_node b, double* to_other = nullptr) const
  {
    const Cc_node own = m_label[v], other = own == a ? b : a;
    double w_own = 0, w_other = 0;
    for(std::size_t i = m_g.offset[v]; i < m_g.offset[v + 1]; ++i) {
      const Cc_node l = m_label[m_g.neighbor[i]];
      if(l == own) w_own += m_g.weight[i];
      else if(l == other) w_other += m_g.weight[i];
    }
    if(to_other) *to_other = w_other;
    return w_other - w_own;
  }

  void move(Cc_node v, Cc_node to)
  {
    std::vector<Cc_node>& src = m_members[m_label[v]];
    const Cc_node p = m_position[v], last = src.back();
    src[p] = last;
    m_position[last] = p;
    src.pop_back();
    m_position[v] = Cc_node(m_members[to].size());
    m_members[to].push_back(v);
    m_label[v] = to;
  }

  void next_stamp()
  {
    if(++m_stamp == 0) { // wrapped: forget all marks
      std::fill(m_candidate_stamp.begin(), m_candidate_stamp.end(), 0u);
      std::fill(m_moved_stamp.begin(), m_moved_stamp.end(), 0u);
      m_stamp = 1;
    }
  }

  void mark_changed(Cc_node a)
  {
    m_modified[a] = 1;
    m_changed_next[a] = 1;
  }

  // Improves the bipartition of a ∪ b (b may be empty: a split) starting from
  // `candidates`; returns true if the labelling changed.
  bool update_bipartition(Cc_node a, Cc_node b, const std::vector<Cc_node>& candidates,
                          bool may_join)
  {
    next_stamp();
    m_heap.clear();
    double join_gain = 0; // w(A, B): exact, `candidates` holds every A–B boundary node
    for(Cc_node v : candidates) {
      if(m_candidate_stamp[v] == m_stamp || (m_label[v] != a && m_label[v] != b)) continue;
      m_candidate_stamp[v] = m_stamp;
      double to_other = 0;
      m_gain[v] = gain_of(v, a, b, &to_other);
      if(m_label[v] == a) join_gain += to_other;
      m_heap.push_back({m_gain[v], v});
    }
    std::make_heap(m_heap.begin(), m_heap.end(), Entry_less());

    m_moves.clear();
    double cumulative = 0, best = 0;
    std::size_t best_length = 0, stall = 0;
    while(!m_heap.empty()) {
      std::pop_heap(m_heap.begin(), m_heap.end(), Entry_less());
      const Entry top = m_heap.back();
      m_heap.pop_back();
      const Cc_node v = top.v;
      if(m_moved_stamp[v] == m_stamp || top.gain != m_gain[v]) continue; // stale
      const Cc_node from = m_label[v], to = from == a ? b : a;
      move(v, to);
      m_moved_stamp[v] = m_stamp;
      m_moves.push_back(v);
      cumulative += top.gain;
      if(cumulative > best + m_epsilon) {
        best = cumulative;
        best_length = m_moves.size();
        stall = 0;
      } else if(++stall > m_max_stall) {
        break;
      }
      for(std::size_t i = m_g.offset[v]; i < m_g.offset[v + 1]; ++i) {
        const Cc_node x = m_g.neighbor[i];
        const Cc_node lx = m_label[x];
        if(m_moved_stamp[x] == m_stamp || (lx != a && lx != b)) continue;
        if(m_candidate_stamp[x] != m_stamp) {
          m_candidate_stamp[x] = m_stamp;
          m_gain[x] = gain_of(x, a, b);
        } else {
          // v left x's cluster (x's gain rises) or joined it (x's gain falls).
          m_gain[x] += lx == from ? 2 * m_g.weight[i] : -2 * m_g.weight[i];
        }
        m_heap.push_back({m_gain[x], x});
        std::push_heap(m_heap.begin(), m_heap.end(), Entry_less());
      }
    }

    if(may_join && join_gain > m_epsilon && join_gain > best) {
      roll_back(a, b, 0);
      const Cc_node keep = m_members[a].size() >= m_members[b].size() ? a : b;
      const Cc_node gone = keep == a ? b : a;
      const std::vector<Cc_node> nodes = m_members[gone];
      for(Cc_node v : nodes) move(v, keep);
      mark_changed(a);
      mark_changed(b);
      return true;
    }
    roll_back(a, b, best_length);
    if(best_length == 0) return false;
    mark_changed(a);
    mark_changed(b);
    return true;
  }

  // Undoes the moves after the first `keep` ones.
  void roll_back(Cc_node a, Cc_node b, std::size_t keep)
  {
    while(m_moves.size() > keep) {
      const Cc_node v = m_moves.back();
      m_moves.pop_back();
      move(v, m_label[v] == a ? b : a);
    }
  }

  // Drops empty clusters, renumbering the others in increasing id order.
  void compact()
  {
    const Cc_node k = Cc_node(m_members.size());
    std::vector<Cc_node> new_id(k, std::numeric_limits<Cc_node>::max());
    Cc_node next = 0;
    std::vector<char> changed;
    for(Cc_node c = 0; c < k; ++c) {
      if(m_members[c].empty()) continue;
      new_id[c] = next;
      if(next != c) m_members[next] = std::move(m_members[c]);
      changed.push_back(m_changed_next[c]);
      ++next;
    }
    m_members.resize(next);
    for(Cc_node& l : m_label) l = new_id[l];
    m_changed.swap(changed);
  }

  const Weighted_csr_graph& m_g;
  std::vector<Cc_node> m_label;
  std::vector<std::vector<Cc_node>> m_members;
  std::vector<Cc_node> m_position;   // index of v in m_members[m_label[v]]
  std::vector<char> m_changed;       // per cluster: changed in the previous iteration
  std::vector<char> m_changed_next;  // per cluster: changed in this iteration
  std::vector<char> m_modified;      // per cluster: labels moved in this iteration
  std::vector<double> m_gain;
  std::vector<std::uint32_t> m_candidate_stamp, m_moved_stamp;
  std::uint32_t m_stamp = 0;
  std::vector<Entry> m_heap;
  std::vector<Cc_node> m_moves;
  std::size_t m_max_stall;
  double m_epsilon = 0;
};

} // namespace internal
} // namespace FlowRep
} // namespace CGAL

#endif // CGAL_FLOWREP_INTERNAL_CORRELATION_CLUSTERING_KERNIGHAN_LIN_H
