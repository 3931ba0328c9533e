// SPDX-License-Identifier: GPL-3.0-or-later
// Copyright (c) 2026 The FlowRep developers.
#ifndef CGAL_FLOWREP_INTERNAL_CORRELATION_CLUSTERING_GRAPH_H
#define CGAL_FLOWREP_INTERNAL_CORRELATION_CLUSTERING_GRAPH_H

/// \file internal/Correlation_clustering_graph.h
/// Compressed adjacency (CSR) of a weighted undirected graph, the working
/// representation of the correlation-clustering solver. Not part of the API.

#include <boost/graph/graph_traits.hpp>
#include <boost/graph/properties.hpp>
#include <boost/property_map/property_map.hpp>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace CGAL {
namespace FlowRep {
namespace internal {

/// Node index type of the solver (a mesh edge graph has far fewer than 2^32 nodes).
using Cc_node = std::uint32_t;

/// Symmetric CSR adjacency: the neighbours of node `v` are
/// `neighbor[offset[v] .. offset[v+1])` with weights `weight[...]`, sorted by
/// neighbour index, parallel arcs summed, no self-loops.
struct Weighted_csr_graph
{
  std::size_t number_of_nodes = 0;
  std::vector<std::size_t> offset;   // size n+1
  std::vector<Cc_node> neighbor;     // size 2m
  std::vector<double> weight;        // size 2m
  double max_abs_weight = 0;

  std::size_t number_of_arcs() const { return neighbor.size() / 2; }
  std::size_t degree(Cc_node v) const { return offset[v + 1] - offset[v]; }
};

/// Builds the CSR of `g` (each edge listed by `edges(g)` is one arc).
/// The result does not depend on the order in which `edges(g)` lists the
/// edges nor on their orientation: the weights of parallel arcs are sorted
/// before they are summed, so even the rounding is order-independent.
/// \throws std::invalid_argument if a weight is not finite or a vertex index
///         is out of range.
template <class Graph, class WeightMap>
Weighted_csr_graph make_weighted_csr_graph(const Graph& g, WeightMap weight_map)
{
  Weighted_csr_graph csr;
  const std::size_t n = static_cast<std::size_t>(num_vertices(g));
  if(n >= static_cast<std::size_t>(UINT32_MAX))
    throw std::invalid_argument("correlation_clustering: too many nodes");
  csr.number_of_nodes = n;
  auto vertex_index = get(boost::vertex_index, g);

  // Two passes over edges(g): count, then fill each node's row (counting
  // sort, no temporary arc list); then sort each row by (target, weight),
  // a total order on the data independent of the input order, and sum
  // parallel arcs while compacting the rows in place.
  std::vector<std::size_t> start(n + 1, 0);
  for(auto [e, e_end] = edges(g); e != e_end; ++e) {
    const std::size_t s = static_cast<std::size_t>(get(vertex_index, source(*e, g)));
    const std::size_t t = static_cast<std::size_t>(get(vertex_index, target(*e, g)));
    if(s >= n || t >= n)
      throw std::invalid_argument("correlation_clustering: vertex index out of range");
    if(!std::isfinite(static_cast<double>(get(weight_map, *e))))
      throw std::invalid_argument("correlation_clustering: arc weight is not finite");
    if(s == t) continue; // self-loops never cross a cut: ignored
    ++start[s + 1];
    ++start[t + 1];
  }
  for(std::size_t v = 0; v < n; ++v) start[v + 1] += start[v];
  csr.neighbor.resize(start[n]);
  csr.weight.resize(start[n]);
  {
    std::vector<std::size_t> fill(start.begin(), start.end() - 1);
    for(auto [e, e_end] = edges(g); e != e_end; ++e) {
      const std::size_t s = static_cast<std::size_t>(get(vertex_index, source(*e, g)));
      const std::size_t t = static_cast<std::size_t>(get(vertex_index, target(*e, g)));
      if(s == t) continue;
      const double w = static_cast<double>(get(weight_map, *e));
      csr.neighbor[fill[s]] = Cc_node(t);
      csr.weight[fill[s]++] = w;
      csr.neighbor[fill[t]] = Cc_node(s);
      csr.weight[fill[t]++] = w;
    }
  }

  csr.offset.assign(n + 1, 0);
  std::vector<std::pair<Cc_node, double>> row;
  std::size_t out = 0;
  for(std::size_t v = 0; v < n; ++v) {
    row.clear();
    for(std::size_t k = start[v]; k < start[v + 1]; ++k) row.emplace_back(csr.neighbor[k], csr.weight[k]);
    std::sort(row.begin(), row.end()); // by (target, weight)
    csr.offset[v] = out;
    for(std::size_t i = 0; i < row.size();) {
      const Cc_node to = row[i].first;
      double sum = 0;
      for(; i < row.size() && row[i].first == to; ++i) sum += row[i].second;
      csr.neighbor[out] = to; // out <= start[v]: never overwrites an unread row
      csr.weight[out++] = sum;
      csr.max_abs_weight = (std::max)(csr.max_abs_weight, std::abs(sum));
    }
  }
  csr.neighbor.resize(out);
  csr.weight.resize(out);
  csr.offset[n] = out;
  return csr;
}

/// Σ c_e over arcs whose ends carry the same label (each arc counted once).
inline double csr_objective(const Weighted_csr_graph& g, const std::vector<Cc_node>& label)
{
  double sum = 0;
  for(Cc_node v = 0; v < g.number_of_nodes; ++v)
    for(std::size_t k = g.offset[v]; k < g.offset[v + 1]; ++k)
      if(g.neighbor[k] > v && label[g.neighbor[k]] == label[v])
        sum += g.weight[k];
  return sum;
}

/// Splits every cluster into its connected components (through arcs of any
/// weight; this leaves the objective unchanged) and renumbers the clusters
/// densely, in order of each cluster's smallest node index.
/// Returns the number of clusters.
inline std::size_t make_clusters_connected_and_dense(const Weighted_csr_graph& g,
                                                     std::vector<Cc_node>& label)
{
  const std::size_t n = g.number_of_nodes;
  const Cc_node unset = UINT32_MAX;
  std::vector<Cc_node> out(n, unset);
  std::vector<Cc_node> stack;
  Cc_node next = 0;
  for(Cc_node s = 0; s < n; ++s) {
    if(out[s] != unset) continue;
    out[s] = next;
    stack.push_back(s);
    while(!stack.empty()) {
      const Cc_node v = stack.back();
      stack.pop_back();
      for(std::size_t k = g.offset[v]; k < g.offset[v + 1]; ++k) {
        const Cc_node x = g.neighbor[k];
        if(out[x] == unset && label[x] == label[v]) {
          out[x] = next;
          stack.push_back(x);
        }
      }
    }
    ++next;
  }
  label.swap(out);
  return next;
}

} // namespace internal
} // namespace FlowRep
} // namespace CGAL

#endif // CGAL_FLOWREP_INTERNAL_CORRELATION_CLUSTERING_GRAPH_H
