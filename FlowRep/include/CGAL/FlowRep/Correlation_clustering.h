// SPDX-License-Identifier: GPL-3.0-or-later
// Copyright (c) 2026 The FlowRep developers.
#ifndef CGAL_FLOWREP_CORRELATION_CLUSTERING_H
#define CGAL_FLOWREP_CORRELATION_CLUSTERING_H

/// \file Correlation_clustering.h
/// \ingroup PkgFlowRepRef
/// A generic correlation-clustering solver on Boost.Graph: greedy additive
/// edge contraction followed by Kernighan–Lin with joins (thesis §6,
/// doc/design_decisions.md, "Correlation clustering"). Depends on Boost.Graph and
/// the standard library only.

#include <CGAL/FlowRep/internal/Correlation_clustering_gaec.h>
#include <CGAL/FlowRep/internal/Correlation_clustering_graph.h>
#include <CGAL/FlowRep/internal/Correlation_clustering_kernighan_lin.h>

#include <chrono>
#include <cmath>
#include <cstddef>
#include <stdexcept>
#include <vector>

namespace CGAL {
namespace FlowRep {

/// \ingroup PkgFlowRepRef
/// Options of `correlation_clustering()`.
struct Correlation_clustering_options
{
  /// Run greedy additive edge contraction (GAEC) first. Type `bool`, default `true`.
  /// If `false`, the refinement starts from singletons (every node its own cluster).
  bool run_gaec = true;
  /// Refine with Kernighan–Lin with joins (KLj). Type `bool`, default `true`.
  bool run_kernighan_lin = true;
  /// At most this many outer KLj iterations (each visits every pair of adjacent
  /// clusters of which one changed in the previous iteration). Type `std::size_t`,
  /// unit: iterations, default 100. 0 is the same as `run_kernighan_lin = false`.
  std::size_t max_kernighan_lin_iterations = 100;
};

/// \ingroup PkgFlowRepRef
/// What `correlation_clustering()` did.
struct Correlation_clustering_statistics
{
  /// Objective Σ c_e over arcs inside clusters after GAEC (of the singletons,
  /// i.e. 0, when GAEC is not run).
  double objective_after_gaec = 0;
  /// Objective after the KLj refinement (equals `objective_after_gaec` when it is not run).
  double objective_after_kernighan_lin = 0;
  /// Objective after each KLj outer iteration, in order.
  std::vector<double> objective_per_kl_iteration;
  /// Number of KLj outer iterations run.
  std::size_t kernighan_lin_iterations = 0;
  /// `true` if KLj stopped at `max_kernighan_lin_iterations` while still improving.
  bool hit_iteration_cap = false;
  /// Wall-clock time of GAEC (including building the solver's adjacency), in seconds.
  double seconds_gaec = 0;
  /// Wall-clock time of the KLj refinement, in seconds.
  double seconds_kernighan_lin = 0;
};

/// \ingroup PkgFlowRepRef
/// The clustering computed by `correlation_clustering()`.
struct Correlation_clustering_result
{
  /// The cluster of each node, indexed by `vertex_index` 0..n-1. Cluster ids are
  /// dense, 0..k-1, numbered in increasing order of each cluster's smallest node index.
  /// Every cluster is connected through arcs of the graph.
  std::vector<std::size_t> cluster;
  /// k, the number of clusters.
  std::size_t number_of_clusters = 0;
  /// Σ c_e over the arcs whose two ends are in the same cluster (the value maximised).
  double objective = 0;
  /// Objective values, iteration counts and timings of the two passes.
  Correlation_clustering_statistics statistics;
};

namespace internal {

// Builds the public result from solver labels; renumbers and splits into connected parts.
inline Correlation_clustering_result make_correlation_clustering_result(
  const Weighted_csr_graph& g, std::vector<Cc_node> label)
{
  Correlation_clustering_result result;
  result.number_of_clusters = make_clusters_connected_and_dense(g, label);
  result.cluster.assign(label.begin(), label.end());
  result.objective = csr_objective(g, label);
  return result;
}

} // namespace internal

/// \ingroup PkgFlowRepRef
/// Correlation clustering: finds a partition of the nodes of `g` that
/// (approximately) maximises Σ_e c_e Y_e, where c_e is the weight of arc e and
/// Y_e = 1 if both ends of e are in the same cluster, 0 otherwise (thesis §6;
/// the problem is NP-hard; this is the heuristic pair fixed by
/// doc/design_decisions.md, "Correlation clustering" for the thesis' "method of
/// [30]": GAEC and KLj as in Keuper et al., "Efficient decomposition of image and
/// mesh graphs by lifted multicuts", ICCV 2015).
///
/// 1. **GAEC** (greedy additive edge contraction): repeatedly contracts the
///    heaviest positive arc of the cluster graph, the cluster with fewer
///    neighbours being merged into the other one and parallel arcs summed;
///    stops when no positive arc is left. The input arcs are sorted once by
///    weight, arcs created by summing go to a max-heap with lazy deletion,
///    clusters are tracked by a union–find; O(m log n) hash-table operations.
/// 2. **Kernighan–Lin with joins**: for each pair of adjacent clusters, moves
///    boundary nodes between them by best gain, with tentative moves and a
///    best-prefix rollback, or joins the two clusters whole if that gains
///    more; then tries to split a new cluster off each cluster the same way.
///    A tentative move sequence ends after 16 moves that did not improve its
///    best prefix (a full KL sweep costs O(|A| + |B|) per pair).
///    Repeats (only around clusters that changed) until an iteration does not
///    improve the objective, or `max_kernighan_lin_iterations` is reached.
///    The refinement never lowers the objective.
///
/// The result is deterministic and depends only on the graph (node indices and
/// summed arc weights): ties are broken by node index, no hash-map iteration
/// order is ever observed, and parallel arcs are summed in a canonical order,
/// so the order in which the edges were inserted does not matter. Finally every
/// cluster is split into its connected parts (which leaves the objective unchanged).
///
/// \tparam Graph a model of `VertexListGraph` and `EdgeListGraph` with an
///         internal `vertex_index` property map onto 0..n-1, e.g.
///         `boost::adjacency_list<vecS, vecS, undirectedS, ...>`. Every edge that
///         `edges(g)` lists is one arc (so list each undirected arc once).
/// \tparam WeightMap a readable property map from edge descriptors to a value
///         convertible to `double` (e.g. `get(&Arc::weight, g)`).
/// \param g the graph; parallel arcs are summed, self-loops ignored.
/// \param weight the arc weights c_e (positive: the ends like to be together).
/// \param options which passes to run and the iteration cap.
/// \returns the clustering with its objective and statistics. Memory: about
///         100 bytes per arc on top of the input graph (measured on mesh edge graphs).
/// \throws std::invalid_argument if a weight is NaN or infinite, a vertex index
///         is out of range, or there are 2^32 - 1 nodes or more.
template <class Graph, class WeightMap>
Correlation_clustering_result correlation_clustering(const Graph& g, WeightMap weight,
                                                     const Correlation_clustering_options& options = {})
{
  using Clock = std::chrono::steady_clock;
  const auto seconds_since = [](Clock::time_point t0) {
    return std::chrono::duration<double>(Clock::now() - t0).count();
  };

  auto t0 = Clock::now();
  const internal::Weighted_csr_graph csr = internal::make_weighted_csr_graph(g, weight);
  const std::size_t n = csr.number_of_nodes;
  std::vector<internal::Cc_node> label(n);
  if(options.run_gaec)
    label = internal::greedy_additive_edge_contraction(csr);
  else
    for(std::size_t v = 0; v < n; ++v) label[v] = internal::Cc_node(v);
  internal::make_clusters_connected_and_dense(csr, label);
  Correlation_clustering_statistics stats;
  stats.objective_after_gaec = internal::csr_objective(csr, label);
  stats.seconds_gaec = seconds_since(t0);

  t0 = Clock::now();
  double objective = stats.objective_after_gaec;
  if(options.run_kernighan_lin && options.max_kernighan_lin_iterations > 0 && n > 1) {
    // Tentative moves per sequence without a better prefix (internal bound, see
    // internal::Kernighan_lin_with_joins).
    const std::size_t max_moves_without_improvement = 16;
    internal::Kernighan_lin_with_joins kl(csr, label, max_moves_without_improvement);
    const double epsilon = 1e-10 * csr.max_abs_weight;
    for(std::size_t it = 0; it < options.max_kernighan_lin_iterations; ++it) {
      const bool changed = kl.iterate();
      const double value = internal::csr_objective(csr, kl.labels());
      ++stats.kernighan_lin_iterations;
      // Guard against rounding in the incremental gains: never accept a worse labelling.
      if(value < objective) {
        stats.objective_per_kl_iteration.push_back(objective);
        break;
      }
      stats.objective_per_kl_iteration.push_back(value);
      const bool improved = changed && value > objective + epsilon;
      objective = value;
      label = kl.labels();
      if(!improved) break;
      if(it + 1 == options.max_kernighan_lin_iterations) stats.hit_iteration_cap = true;
    }
  }
  stats.seconds_kernighan_lin = seconds_since(t0);

  Correlation_clustering_result result =
    internal::make_correlation_clustering_result(csr, std::move(label));
  stats.objective_after_kernighan_lin = result.objective;
  result.statistics = std::move(stats);
  return result;
}

/// \ingroup PkgFlowRepRef
/// The correlation-clustering objective Σ c_e Y_e of a given labelling:
/// the sum of the weights of the arcs whose two ends carry the same label
/// (parallel arcs summed, self-loops ignored, as in `correlation_clustering()`).
/// \param g, weight as in `correlation_clustering()`.
/// \param cluster a label per node (by `vertex_index`); labels need not be dense.
/// \returns Σ c_e over the arcs whose ends have equal labels.
/// \throws std::invalid_argument if `cluster.size() != num_vertices(g)` or as
///         `correlation_clustering()`.
template <class Graph, class WeightMap>
double correlation_clustering_objective(const Graph& g, WeightMap weight,
                                        const std::vector<std::size_t>& cluster)
{
  const std::size_t n = static_cast<std::size_t>(num_vertices(g));
  if(cluster.size() != n)
    throw std::invalid_argument("correlation_clustering_objective: one label per node needed");
  auto vertex_index = get(boost::vertex_index, g);
  double sum = 0;
  for(auto [e, e_end] = edges(g); e != e_end; ++e) {
    const std::size_t s = static_cast<std::size_t>(get(vertex_index, source(*e, g)));
    const std::size_t t = static_cast<std::size_t>(get(vertex_index, target(*e, g)));
    if(s >= n || t >= n)
      throw std::invalid_argument("correlation_clustering_objective: vertex index out of range");
    const double w = static_cast<double>(get(weight, *e));
    if(!std::isfinite(w))
      throw std::invalid_argument("correlation_clustering_objective: arc weight is not finite");
    if(s != t && cluster[s] == cluster[t]) sum += w;
  }
  return sum;
}

} // namespace FlowRep
} // namespace CGAL

#endif // CGAL_FLOWREP_CORRELATION_CLUSTERING_H
