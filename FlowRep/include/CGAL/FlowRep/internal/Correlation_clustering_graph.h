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

  // Bucket the half-arcs by source (counting sort), then sort each row by
  // (target, weight): a total order on the data, independent of input order.
  struct Half_arc { Cc_node to; double w; };
  std::vector<std::size_t> start(n + 1, 0);
  std::vector<std::pair<Cc_node, Half_arc>> arcs;
  arcs.reserve(static_cast<std::size_t>(num_edges(g)));
  for(auto [e, e_end] = edges(g); e != e_end; ++e) {
    const std::size_t s = static_cast<std::size_t>(get(vertex_index, source(*e, g)));
    const std::size_t t = static_cast<std::size_t>(get(vertex_index, target(*e, g)));
    const double w = static_cast<double>(get(weight_map, *e));
    if(s >= n || t >= n)
      throw std::invalid_argument("correlation_clustering: vertex index out of range");
    if(!std::isfinite(w))
      throw std::invalid_argument("correlation_clustering: arc weight is not finite");
    if(s == t) continue; // self-loops never cross a cut: ignored
    arcs.push_back({Cc_node(s), {Cc_node(t), w}});
    ++start[s + 1];
    ++start[t + 1];
  }
  for(std::size_t v = 0; v < n; ++v) start[v + 1] += start[v];
  std::vector<Half_arc> half(start[n]);
  {
    std::vector<std::size_t> fill(start.begin(), start.end() - 1);
    for(const auto& [s, arc] : arcs) {
      half[fill[s]++] = arc;
      half[fill[arc.to]++] = {s, arc.w};
    }
  }
  std::vector<std::pair<Cc_node, Half_arc>>().swap(arcs);

  csr.offset.assign(n + 1, 0);
  csr.neighbor.reserve(half.size());
  csr.weight.reserve(half.size());
  for(std::size_t v = 0; v < n; ++v) {
    csr.offset[v] = csr.neighbor.size();
    const auto row = half.begin() + std::ptrdiff_t(start[v]), row_end = half.begin() + std::ptrdiff_t(start[v + 1]);
    std::sort(row, row_end, [](const Half_arc& a, const Half_arc& b) {
      return a.to != b.to ? a.to < b.to : a.w < b.w;
    });
    for(auto i = row; i != row_end;) {
      const Cc_node to = i->to;
      double sum = 0;
      for(; i != row_end && i->to == to; ++i) sum += i->w;
      csr.neighbor.push_back(to);
      csr.weight.push_back(sum);
      csr.max_abs_weight = (std::max)(csr.max_abs_weight, std::abs(sum));
    }
  }
  csr.offset[n] = csr.neighbor.size();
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
