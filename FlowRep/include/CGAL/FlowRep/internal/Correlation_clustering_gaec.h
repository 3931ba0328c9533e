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

/// The adjacency of every cluster during GAEC: for each cluster an
/// open-addressing hash table (linear probing, backward-shift deletion, load
/// factor <= 3/4) from neighbouring cluster to summed arc weight. All tables
/// live in one arena, in node order at the start (neighbouring nodes'
/// tables are neighbours in memory), and freed blocks are recycled by size
/// class: no allocation per cluster, few cache misses and page faults, which
/// is what GAEC's run time is made of on large edge graphs.
class Cluster_adjacency_pool
{
public:
  static constexpr Cc_node empty_key = UINT32_MAX;

  explicit Cluster_adjacency_pool(std::size_t number_of_clusters) : m_blocks(number_of_clusters) {}

  std::size_t size(Cc_node c) const { return m_blocks[c].size; }

  /// Reserves arena room for `slots` slots (avoids moving the arena while it grows).
  void reserve_arena(std::size_t slots) { m_slots.reserve(slots); }

  /// Gives `c` room for `n` entries (call in increasing c for a compact start).
  void reserve(Cc_node c, std::size_t n)
  {
    unsigned log2 = 2;
    while((std::size_t(3) << log2) < 4 * n) ++log2; // capacity 2^log2 >= 4n/3
    if(log2 > m_blocks[c].log2_capacity) regrow(c, log2);
  }

  /// The weight to `key`, or nullptr (valid until the next insertion).
  const double* find(Cc_node c, Cc_node key) const
  {
    const Block& b = m_blocks[c];
    if(b.log2_capacity == 0) return nullptr;
    const std::size_t mask = (std::size_t(1) << b.log2_capacity) - 1;
    for(std::size_t i = home(key, b);; i = (i + 1) & mask) {
      const Slot& s = m_slots[b.begin + i];
      if(s.key == key) return &s.value;
      if(s.key == empty_key) return nullptr;
    }
  }

  /// Adds `delta` to the weight to `key` (inserting it at 0 first if absent,
  /// which `*inserted` tells); returns the new weight.
  double add(Cc_node c, Cc_node key, double delta, bool* inserted = nullptr)
  {
    if(inserted) *inserted = false;
    if(4 * (m_blocks[c].size + 1) > 3 * capacity(c))
      regrow(c, (std::max)(2u, m_blocks[c].log2_capacity + 1));
    Block& b = m_blocks[c];
    const std::size_t mask = (std::size_t(1) << b.log2_capacity) - 1;
    std::size_t i = home(key, b);
    for(; m_slots[b.begin + i].key != empty_key; i = (i + 1) & mask)
      if(m_slots[b.begin + i].key == key) return m_slots[b.begin + i].value += delta;
    m_slots[b.begin + i] = {key, delta};
    ++b.size;
    if(inserted) *inserted = true;
    return delta;
  }

  void erase(Cc_node c, Cc_node key)
  {
    Block& b = m_blocks[c];
    if(b.log2_capacity == 0) return;
    const std::size_t mask = (std::size_t(1) << b.log2_capacity) - 1;
    Slot* t = m_slots.data() + b.begin;
    std::size_t i = home(key, b);
    for(; t[i].key != key; i = (i + 1) & mask)
      if(t[i].key == empty_key) return;
    // Backward shift: pull later entries of the probe run into the hole.
    for(std::size_t j = (i + 1) & mask; t[j].key != empty_key; j = (j + 1) & mask) {
      const std::size_t h = home(t[j].key, b);
      if(((j - h) & mask) >= ((j - i) & mask)) {
        t[i] = t[j];
        i = j;
      }
    }
    t[i].key = empty_key;
    --b.size;
  }

  /// Calls f(neighbour, weight) for each entry of `c`; f may modify other
  /// clusters' tables (not the table of `c`).
  template <class F>
  void for_each(Cc_node c, F f) const
  {
    const Block b = m_blocks[c];
    if(b.log2_capacity == 0) return;
    const std::size_t end = b.begin + (std::size_t(1) << b.log2_capacity);
    for(std::size_t i = b.begin; i < end; ++i) {
      const Slot s = m_slots[i]; // by value: f may reallocate the arena
      if(s.key != empty_key) f(s.key, s.value);
    }
  }

  /// Frees the table of `c` for reuse.
  void release(Cc_node c)
  {
    Block& b = m_blocks[c];
    if(b.log2_capacity != 0) free_block(b.begin, b.log2_capacity);
    b = Block();
  }

private:
  struct Slot { Cc_node key = empty_key; double value = 0; };
  struct Block { std::size_t begin = 0; std::uint32_t size = 0; unsigned log2_capacity = 0; };

  std::size_t capacity(Cc_node c) const
  {
    return m_blocks[c].log2_capacity == 0 ? 0 : std::size_t(1) << m_blocks[c].log2_capacity;
  }

  static std::size_t home(Cc_node key, const Block& b)
  {
    // Fibonacci hashing: the top log2_capacity bits of key * 2^64/phi.
    return std::size_t((std::uint64_t(key) * 0x9E3779B97F4A7C15ull) >> (64 - b.log2_capacity));
  }

  std::size_t allocate_block(unsigned log2)
  {
    if(log2 >= m_free.size()) m_free.resize(log2 + 1);
    if(m_free[log2].empty()) { // fresh slots are constructed empty
      const std::size_t begin = m_slots.size();
      m_slots.resize(begin + (std::size_t(1) << log2));
      return begin;
    }
    const std::size_t begin = m_free[log2].back();
    m_free[log2].pop_back();
    std::fill_n(m_slots.begin() + std::ptrdiff_t(begin), std::size_t(1) << log2, Slot());
    return begin;
  }

  void free_block(std::size_t begin, unsigned log2) { m_free[log2].push_back(begin); }

  void regrow(Cc_node c, unsigned log2)
  {
    const Block old = m_blocks[c];
    Block b;
    b.begin = allocate_block(log2);
    b.log2_capacity = log2;
    const std::size_t mask = (std::size_t(1) << log2) - 1;
    if(old.log2_capacity != 0) {
      for(std::size_t k = 0; k < (std::size_t(1) << old.log2_capacity); ++k) {
        const Slot s = m_slots[old.begin + k];
        if(s.key == empty_key) continue;
        std::size_t i = home(s.key, b);
        while(m_slots[b.begin + i].key != empty_key) i = (i + 1) & mask;
        m_slots[b.begin + i] = s;
        ++b.size;
      }
      free_block(old.begin, old.log2_capacity);
    }
    m_blocks[c] = b;
  }

  std::vector<Slot> m_slots;
  std::vector<Block> m_blocks;
  std::vector<std::vector<std::size_t>> m_free; // free blocks by log2 capacity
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
///
/// Heap entries name arcs by any two nodes of the two clusters: an entry is
/// resolved through the union–find when popped, and is current if the
/// clusters differ and their arc still has the entry's weight. So an arc
/// that only changes its end cluster in a contraction (no parallel arc to
/// sum) keeps its entry; only summed arcs are pushed again.
/// Returns a label per node (the surviving representative node).
inline std::vector<Cc_node> greedy_additive_edge_contraction(const Weighted_csr_graph& g)
{
  const std::size_t n = g.number_of_nodes;
  Cluster_adjacency_pool adjacency(n);
  std::vector<Cc_node> parent(n);
  std::vector<Gaec_entry> initial;

  adjacency.reserve_arena(3 * g.neighbor.size() + 64);
  for(Cc_node v = 0; v < n; ++v) {
    parent[v] = v;
    adjacency.reserve(v, g.degree(v));
    for(std::size_t k = g.offset[v]; k < g.offset[v + 1]; ++k) {
      adjacency.add(v, g.neighbor[k], g.weight[k]);
      if(g.neighbor[k] > v && g.weight[k] > 0)
        initial.push_back({g.weight[k], v, g.neighbor[k]});
    }
  }
  std::priority_queue<Gaec_entry, std::vector<Gaec_entry>, Gaec_entry_less>
    heap(Gaec_entry_less(), std::move(initial));

  const auto find = [&parent](Cc_node x) {
    while(parent[x] != x) {
      parent[x] = parent[parent[x]]; // path halving
      x = parent[x];
    }
    return x;
  };

  while(!heap.empty()) {
    const Gaec_entry top = heap.top();
    heap.pop();
    Cc_node s = find(top.a), r = find(top.b);
    if(s == r) continue;
    const double* w_sr = adjacency.find(s, r);
    if(w_sr == nullptr || *w_sr != top.w) continue; // stale

    // The survivor keeps the larger adjacency (ties: the first end of the entry).
    if(adjacency.size(r) > adjacency.size(s)) std::swap(s, r);
    adjacency.erase(s, r);
    adjacency.erase(r, s);
    adjacency.reserve(s, adjacency.size(s) + adjacency.size(r));
    adjacency.for_each(r, [&](Cc_node c, double w) {
      adjacency.erase(c, r);
      bool is_new = false;
      const double sum = adjacency.add(s, c, w, &is_new);
      adjacency.add(c, s, w); // same sum: w(c,s) == w(s,c) before, both gain w
      if(!is_new && sum > 0) // a summed arc: its old entries are stale now
        heap.push({sum, (std::min)(s, c), (std::max)(s, c)});
    });
    adjacency.release(r);
    parent[r] = s;
  }

  std::vector<Cc_node> label(n);
  for(Cc_node v = 0; v < n; ++v) label[v] = find(v);
  return label;
}

} // namespace internal
} // namespace FlowRep
} // namespace CGAL

#endif // CGAL_FLOWREP_INTERNAL_CORRELATION_CLUSTERING_GAEC_H
