// SPDX-License-Identifier: GPL-3.0-or-later
// Copyright (c) 2026 The FlowRep developers.
#ifndef CGAL_FLOWREP_INTERNAL_CORRELATION_CLUSTERING_GAEC_H
#define CGAL_FLOWREP_INTERNAL_CORRELATION_CLUSTERING_GAEC_H

/// \file internal/Correlation_clustering_gaec.h
/// Greedy additive edge contraction (GAEC) for correlation clustering
/// (DESIGN §3.1; Keuper et al. 2015, the thesis' reference [30]). Not part of the API.

#include <CGAL/FlowRep/internal/Correlation_clustering_graph.h>

#include <cstddef>
#include <queue>
#include <unordered_map>
#include <utility>
#include <vector>

namespace CGAL {
namespace FlowRep {
namespace internal {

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
  using Adjacency = std::unordered_map<Cc_node, double>;
  std::vector<Adjacency> adjacency(n);
  std::vector<Cc_node> parent(n);
  std::vector<char> active(n, 1);
  std::vector<Gaec_entry> initial;

  for(Cc_node v = 0; v < n; ++v) {
    parent[v] = v;
    adjacency[v].reserve(g.degree(v));
    for(std::size_t k = g.offset[v]; k < g.offset[v + 1]; ++k) {
      adjacency[v].emplace(g.neighbor[k], g.weight[k]);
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
    auto it = adjacency[top.a].find(top.b);
    if(it == adjacency[top.a].end() || it->second != top.w) continue; // stale

    // The survivor keeps the larger adjacency (ties: smaller index).
    Cc_node s = top.a, r = top.b;
    if(adjacency[r].size() > adjacency[s].size()) std::swap(s, r);
    adjacency[s].erase(r);
    adjacency[r].erase(s);
    for(const auto& [c, w] : adjacency[r]) {
      adjacency[c].erase(r);
      double& sum = adjacency[s][c];
      sum += w;
      adjacency[c][s] = sum;
      if(sum > 0)
        heap.push({sum, (std::min)(s, c), (std::max)(s, c)});
    }
    Adjacency().swap(adjacency[r]);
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
