// SPDX-License-Identifier: GPL-3.0-or-later
// Copyright (c) 2026 The FlowRep developers.
#ifndef CGAL_FLOWREP_INTERNAL_CORRELATION_CLUSTERING_GAEC_H
#define CGAL_FLOWREP_INTERNAL_CORRELATION_CLUSTERING_GAEC_H

/// \file internal/Correlation_clustering_gaec.h
/// Greedy additive edge contraction (GAEC) for correlation clustering
/// (doc/design_decisions.md, "Correlation clustering"; Keuper et al., ICCV
/// 2015). Not part of the API.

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
  void reserve_arena(std::size_t slots)
  {
    m_keys.reserve(slots);
    m_values.reserve(slots);
  }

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
    const Cc_node* keys = m_keys.data() + b.begin;
    for(std::size_t i = home(key, b);; i = (i + 1) & mask) {
      if(keys[i] == key) return m_values.data() + b.begin + i;
      if(keys[i] == empty_key) return nullptr;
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
    Cc_node* keys = m_keys.data() + b.begin;
    double* values = m_values.data() + b.begin;
    std::size_t i = home(key, b);
    for(; keys[i] != empty_key; i = (i + 1) & mask)
      if(keys[i] == key) return values[i] += delta;
    keys[i] = key;
    values[i] = delta;
    ++b.size;
    if(inserted) *inserted = true;
    return delta;
  }

  void erase(Cc_node c, Cc_node key)
  {
    Block& b = m_blocks[c];
    if(b.log2_capacity == 0) return;
    const std::size_t mask = (std::size_t(1) << b.log2_capacity) - 1;
    Cc_node* keys = m_keys.data() + b.begin;
    double* values = m_values.data() + b.begin;
    std::size_t i = home(key, b);
    for(; keys[i] != key; i = (i + 1) & mask)
      if(keys[i] == empty_key) return;
    // Backward shift: pull later entries of the probe run into the hole.
    for(std::size_t j = (i + 1) & mask; keys[j] != empty_key; j = (j + 1) & mask) {
      const std::size_t h = home(keys[j], b);
      if(((j - h) & mask) >= ((j - i) & mask)) {
        keys[i] = keys[j];
        values[i] = values[j];
        i = j;
      }
    }
    keys[i] = empty_key;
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
      const Cc_node key = m_keys[i]; // by index: f may reallocate the arena
      if(key != empty_key) f(key, m_values[i]);
    }
  }

  /// Frees the table of `c` for reuse.
  void release(Cc_node c)
  {
    Block& b = m_blocks[c];
    if(b.log2_capacity != 0) m_free[b.log2_capacity].push_back(b.begin);
    b = Block();
  }

private:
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

  // Keys and weights in separate arrays: probing reads keys only (16 per cache line).
  std::size_t allocate_block(unsigned log2)
  {
    const std::size_t capacity = std::size_t(1) << log2;
    if(log2 >= m_free.size()) m_free.resize(log2 + 1);
    if(m_free[log2].empty()) {
      const std::size_t begin = m_keys.size();
      m_keys.resize(begin + capacity, empty_key);
      m_values.resize(begin + capacity);
      return begin;
    }
    const std::size_t begin = m_free[log2].back();
    m_free[log2].pop_back();
    std::fill_n(m_keys.begin() + std::ptrdiff_t(begin), capacity, empty_key);
    return begin;
  }

  void regrow(Cc_node c, unsigned log2)
  {
    const Block old = m_blocks[c];
    Block b;
    b.begin = allocate_block(log2);
    b.log2_capacity = log2;
    const std::size_t mask = (std::size_t(1) << log2) - 1;
    if(old.log2_capacity != 0) {
      for(std::size_t k = old.begin; k < old.begin + (std::size_t(1) << old.log2_capacity); ++k) {
        if(m_keys[k] == empty_key) continue;
        std::size_t i = home(m_keys[k], b);
        while(m_keys[b.begin + i] != empty_key) i = (i + 1) & mask;
        m_keys[b.begin + i] = m_keys[k];
        m_values[b.begin + i] = m_values[k];
        ++b.size;
      }
      m_free[old.log2_capacity].push_back(old.begin);
    }
    m_blocks[c] = b;
  }

  std::vector<Cc_node> m_keys;
  std::vector<double> m_values;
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
  // The arcs of the input in decreasing order, then a heap for summed arcs:
  // the next contraction candidate is the larger of the two heads. (Most
  // candidates are input arcs: a sorted scan is much cheaper than heap pops.)
  const Gaec_entry_less less;
  std::sort(initial.begin(), initial.end(), [&less](const Gaec_entry& x, const Gaec_entry& y) {
    return less(y, x);
  });
  std::priority_queue<Gaec_entry, std::vector<Gaec_entry>, Gaec_entry_less> heap;

  const auto find = [&parent](Cc_node x) {
    while(parent[x] != x) {
      parent[x] = parent[parent[x]]; // path halving
      x = parent[x];
    }
    return x;
  };

  std::size_t next_initial = 0;
  while(next_initial < initial.size() || !heap.empty()) {
    Gaec_entry top;
    if(heap.empty() || (next_initial < initial.size() && !less(initial[next_initial], heap.top())))
      top = initial[next_initial++];
    else {
      top = heap.top();
      heap.pop();
    }
    Cc_node s = find(top.a), r = find(top.b);
    if(s == r) continue;
    const double* w_sr = adjacency.find(s, r);
    if(w_sr == nullptr || *w_sr != top.w) continue; // stale

    // The survivor keeps the larger adjacency (ties: the first end of the entry).
    if(adjacency.size(r) > adjacency.size(s)) std::swap(s, r);
    adjacency.erase(s, r);
    adjacency.erase(r, s);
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
