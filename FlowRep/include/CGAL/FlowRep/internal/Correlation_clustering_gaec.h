// SPDX-License-Identifier: GPL-3.0-or-later
// Copyright (c) 2026 The FlowRep developers.
#ifndef CGAL_FLOWREP_INTERNAL_CORRELATION_CLUSTERING_GAEC_H
#define CGAL_FLOWREP_INTERNAL_CORRELATION_CLUSTERING_GAEC_H

/// \file internal/Correlation_clustering_gaec.h
/// Greedy additive edge contraction (GAEC) for correlation clustering
/// (DESIGN §3.1; Keuper et al. 2015, the thesis' reference [30]). Not part of the API.

#include <CGAL/FlowRep/internal/Correlation_clustering_graph.h>

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <queue>
#include <utility>
#include <vector>

namespace CGAL {
namespace FlowRep {
namespace internal {

/// Open-addressing map from a neighbouring cluster to the summed arc weight
/// (linear probing, backward-shift deletion, load factor <= 1/2). One per
/// cluster in GAEC: far fewer allocations and cache misses than
/// `std::unordered_map`, which matters because the adjacency of a long strand
/// grows to thousands of entries.
class Cluster_adjacency
{
public:
  static constexpr Cc_node empty_key = UINT32_MAX;
  struct Slot { Cc_node key; double value; };

  std::size_t size() const { return m_size; }

  void reserve(std::size_t n)
  {
    std::size_t capacity = 4;
    while(capacity < 2 * n) capacity *= 2;
    if(capacity > m_slots.size()) rehash(capacity);
  }

  /// The weight to `key`, or nullptr.
  double* find(Cc_node key)
  {
    if(m_slots.empty()) return nullptr;
    for(std::size_t i = home(key);; i = (i + 1) & m_mask) {
      if(m_slots[i].key == key) return &m_slots[i].value;
      if(m_slots[i].key == empty_key) return nullptr;
    }
  }

  /// The weight to `key`, inserted as 0 if absent.
  double& operator[](Cc_node key)
  {
    if(2 * (m_size + 1) > m_slots.size()) rehash((std::max)(std::size_t(4), 2 * m_slots.size()));
    std::size_t i = home(key);
    for(; m_slots[i].key != empty_key; i = (i + 1) & m_mask)
      if(m_slots[i].key == key) return m_slots[i].value;
    m_slots[i] = {key, 0.};
    ++m_size;
    return m_slots[i].value;
  }

  void erase(Cc_node key)
  {
    if(m_slots.empty()) return;
    std::size_t i = home(key);
    for(; m_slots[i].key != key; i = (i + 1) & m_mask)
      if(m_slots[i].key == empty_key) return;
    // Backward shift: pull later entries of the probe run into the hole.
    for(std::size_t j = (i + 1) & m_mask; m_slots[j].key != empty_key; j = (j + 1) & m_mask) {
      const std::size_t h = home(m_slots[j].key);
      if(((j - h) & m_mask) >= ((j - i) & m_mask)) {
        m_slots[i] = m_slots[j];
        i = j;
      }
    }
    m_slots[i].key = empty_key;
    --m_size;
  }

  template <class F>
  void for_each(F f) const
  {
    for(const Slot& s : m_slots)
      if(s.key != empty_key) f(s.key, s.value);
  }

  void release()
  {
    std::vector<Slot>().swap(m_slots);
    m_size = 0;
    m_mask = 0;
    m_shift = 0;
  }

private:
  std::size_t home(Cc_node key) const
  {
    return std::size_t((std::uint64_t(key) * 0x9E3779B97F4A7C15ull) >> m_shift); // Fibonacci hashing
  }

  void rehash(std::size_t capacity)
  {
    std::vector<Slot> old;
    old.swap(m_slots);
    m_slots.assign(capacity, Slot{empty_key, 0.});
    m_mask = capacity - 1;
    m_shift = 64;
    for(std::size_t c = capacity; c > 1; c /= 2) --m_shift;
    m_size = 0;
    for(const Slot& s : old)
      if(s.key != empty_key) {
        std::size_t i = home(s.key);
        while(m_slots[i].key != empty_key) i = (i + 1) & m_mask;
        m_slots[i] = s;
        ++m_size;
      }
  }

  std::vector<Slot> m_slots;
  std::size_t m_size = 0, m_mask = 0;
  unsigned m_shift = 64;
};

/// A candidate contraction in the max-heap; entries go stale when a cluster
/// is merged away or the arc weight changes, and are skipped when popped.
struct Gaec_entry
{
  double w;
  Cc_node a, b; // a < b
};

/// Heap order: heavier arcs first; equal weights by (a, b) ascending, so the
/// contraction sequence is a function of the input alone.
struct Gaec_entry_less
{
  bool operator()(const Gaec_entry& x, const Gaec_entry& y) const
  {
    if(x.w != y.w) return x.w < y.w;
    if(x.a != y.a) return x.a > y.a;
    return x.b > y.b;
  }
};

/// GAEC: repeatedly contracts the heaviest positive arc of the cluster graph,
/// merging the adjacency of the cluster with fewer neighbours into the other
/// one and summing parallel arcs, until no positive arc is left.
/// Returns a label per node (the id of the surviving representative node).
inline std::vector<Cc_node> greedy_additive_edge_contraction(const Weighted_csr_graph& g)
{
  const std::size_t n = g.number_of_nodes;
  std::vector<Cluster_adjacency> adjacency(n);
  std::vector<Cc_node> parent(n);
  std::vector<char> active(n, 1);
  std::vector<Gaec_entry> initial;

  for(Cc_node v = 0; v < n; ++v) {
    parent[v] = v;
    adjacency[v].reserve(g.degree(v));
    for(std::size_t k = g.offset[v]; k < g.offset[v + 1]; ++k) {
      adjacency[v][g.neighbor[k]] = g.weight[k];
      if(g.neighbor[k] > v && g.weight[k] > 0)
        initial.push_back({g.weight[k], v, g.neighbor[k]});
    }
  }
  std::priority_queue<Gaec_entry, std::vector<Gaec_entry>, Gaec_entry_less>
    heap(Gaec_entry_less(), std::move(initial));

  while(!heap.empty()) {
    const Gaec_entry top = heap.top();
    heap.pop();
    if(!active[top.a] || !active[top.b]) continue;
    const double* w_ab = adjacency[top.a].find(top.b);
    if(w_ab == nullptr || *w_ab != top.w) continue; // stale

    // The survivor keeps the larger adjacency (ties: smaller index).
    Cc_node s = top.a, r = top.b;
    if(adjacency[r].size() > adjacency[s].size()) std::swap(s, r);
    adjacency[s].erase(r);
    adjacency[r].erase(s);
    adjacency[s].reserve(adjacency[s].size() + adjacency[r].size());
    adjacency[r].for_each([&](Cc_node c, double w) {
      adjacency[c].erase(r);
      double& sum = adjacency[s][c];
      sum += w;
      adjacency[c][s] = sum;
      if(sum > 0)
        heap.push({sum, (std::min)(s, c), (std::max)(s, c)});
    });
    adjacency[r].release();
    active[r] = 0;
    parent[r] = s;
  }

  // Path-compressed find: every merged node points (transitively) to an active root.
  std::vector<Cc_node> label(n);
  for(Cc_node v = 0; v < n; ++v) {
    Cc_node root = v;
    while(parent[root] != root) root = parent[root];
    for(Cc_node x = v; parent[x] != root && x != root;) {
      const Cc_node next = parent[x];
      parent[x] = root;
      x = next;
    }
    label[v] = root;
  }
  return label;
}

} // namespace internal
} // namespace FlowRep
} // namespace CGAL

#endif // CGAL_FLOWREP_INTERNAL_CORRELATION_CLUSTERING_GAEC_H
