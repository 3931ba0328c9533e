// SPDX-License-Identifier: GPL-3.0-or-later
// Copyright (c) 2026 The FlowRep developers.
#ifndef CGAL_FLOWREP_INTERNAL_FLOWLINE_AFFINITY_H
#define CGAL_FLOWREP_INTERNAL_FLOWLINE_AFFINITY_H

/// \file internal/flowline_affinity.h
/// The two affinity graphs of the flowline extraction (thesis Algorithm 1):
/// G1 on mesh edges (Eqs. 6.1, 6.2) and G2 on initial flowlines (Eq. 6.1 on
/// end tangents, crossings, Eq. 6.3). Not part of the API.

#include <CGAL/FlowRep/internal/flowline_mesh_data.h>
#include <CGAL/FlowRep/internal/flowline_paths.h>

#include <boost/graph/adjacency_list.hpp>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <tuple>
#include <vector>

namespace CGAL {
namespace FlowRep {
namespace internal {
namespace flowlines { // names of the flowline extraction, apart from other stages' helpers

/// Bundled arc property of the affinity graphs (thesis §6.1.1, §6.2.1).
struct Affinity_arc
{
  double weight = 0;
};

/// Undirected affinity graph; node i of G1 is the i-th non-trim edge, node i of G2 the i-th initial flowline.
using Affinity_graph =
    boost::adjacency_list<boost::vecS, boost::vecS, boost::undirectedS, boost::no_property, Affinity_arc>;

struct Affinity_weights
{
  double w_n = -5, sigma1 = 5, sigma2 = 15; // Eq. 6.1
  double w_p = 0.05, sigma3 = 5;            // Eq. 6.2 (sigma3 also in Eq. 6.3)
  double sigma1_flowline = 7.5;             // Eq. 6.1 on flowline end tangents (§6.2.1)
  double crossing_weight = -25;             // §6.2.1
  double tangent_window = 5;                // in mean edge lengths (§6.2.1)
};

/// Eq. 6.1: exp(-(α/σ1)²) if α ≤ 45°, w_n exp(-((90-α)/σ2)²) otherwise; α in degrees, in [0°, 90°].
inline double shared_vertex_weight(double alpha, double sigma1, double sigma2, double w_n)
{
  return alpha <= 45 ? std::exp(-(alpha / sigma1) * (alpha / sigma1))
                     : w_n * std::exp(-((90 - alpha) / sigma2) * ((90 - alpha) / sigma2));
}

/// Eq. 6.2: w_p exp(-(α/σ3)²).
inline double opposite_edge_weight(double alpha, double w_p, double sigma3)
{
  return w_p * std::exp(-(alpha / sigma3) * (alpha / sigma3));
}

/// Arcs (u, v, w) with u < v; parallel arcs are summed (in a fixed order, so
/// the sums do not depend on how the list was produced).
struct Arc_list
{
  std::vector<std::tuple<std::size_t, std::size_t, double>> arcs;
  void add(std::size_t u, std::size_t v, double w)
  {
    if(u == v)
      return;
    if(u > v)
      std::swap(u, v);
    arcs.emplace_back(u, v, w);
  }
  Affinity_graph build(std::size_t n)
  {
    std::sort(arcs.begin(), arcs.end());
    Affinity_graph g(n);
    for(std::size_t i = 0; i < arcs.size();) {
      std::size_t j = i;
      double w = 0;
      for(; j < arcs.size() && std::get<0>(arcs[j]) == std::get<0>(arcs[i]) &&
            std::get<1>(arcs[j]) == std::get<1>(arcs[i]);
          ++j)
        w += std::get<2>(arcs[j]);
      if(w != 0)
        add_edge(std::get<0>(arcs[i]), std::get<1>(arcs[i]), Affinity_arc{w}, g);
      i = j;
    }
    return g;
  }
};

/*
  G1 (§6.1.1): one node per non-trim edge (node_of_edge / edge_of_node give
  the correspondence). Arcs between edges sharing a vertex (Eq. 6.1, unsigned
  directions projected to the tangent plane of the shared vertex) and between
  opposite edges of quads (Eq. 6.2, angle in the quad's plane).
*/
template <class MeshData>
Affinity_graph build_edge_graph(const MeshData& d, const Affinity_weights& w, std::vector<std::size_t>& node_of_edge,
                                std::vector<std::size_t>& edge_of_node)
{
  node_of_edge.assign(d.ne, fl_npos);
  edge_of_node.clear();
  for(std::size_t e = 0; e < d.ne; ++e)
    if(!d.edge_is_trim[e]) {
      node_of_edge[e] = edge_of_node.size();
      edge_of_node.push_back(e);
    }
  Arc_list arcs;
  arcs.arcs.reserve(4 * d.ne);
  std::vector<std::size_t> here;
  for(std::size_t v = 0; v < d.nv; ++v) {
    here.clear();
    auto [b, e] = edges_around(d, v);
    for(const std::size_t* it = b; it != e; ++it)
      if(!d.edge_is_trim[*it])
        here.push_back(*it);
    for(std::size_t i = 0; i < here.size(); ++i)
      for(std::size_t j = i + 1; j < here.size(); ++j) {
        const double alpha =
            unsigned_angle_in_plane_deg(d.edge_direction[here[i]], d.edge_direction[here[j]], d.normal[v]);
        arcs.add(node_of_edge[here[i]], node_of_edge[here[j]],
                 shared_vertex_weight(alpha, w.sigma1, w.sigma2, w.w_n)); // Eq. 6.1
      }
  }
  for(const auto& op : d.opposite_pairs)
    if(!d.edge_is_trim[op.a] && !d.edge_is_trim[op.b])
      arcs.add(node_of_edge[op.a], node_of_edge[op.b], opposite_edge_weight(op.angle, w.w_p, w.sigma3)); // Eq. 6.2
  return arcs.build(edge_of_node.size());
}

/*
  G2 (§6.2.1): one node per initial flowline.
  - Shared end vertices: Eq. 6.1 with σ1 = sigma1_flowline on the unsigned
    angle between the end tangents (chords over tangent_window · h, projected
    to the tangent plane); summed over both ends when two ends are shared.
  - Crossing flowlines (doc/design_decisions.md, "Network model and measures"):
    crossing_weight, once per pair.
  - Opposite edges in common quads: Eq. 6.3, (2/l) Σ exp(-(α/σ3)²), with l the
    edge count of the shorter flowline and the sum over its edges that have
    an opposite edge in the other one (the best such opposite edge;
    doc/design_decisions.md, "Flowline extraction").
*/
template <class MeshData>
Affinity_graph build_flowline_graph(const MeshData& d, const std::vector<Edge_path>& paths, const Affinity_weights& w)
{
  Arc_list arcs;
  const double window = w.tangent_window * d.h;
  // Shared ends.
  struct End { std::size_t v, path; Vec3 t; };
  std::vector<End> ends;
  for(std::size_t i = 0; i < paths.size(); ++i) {
    if(paths[i].closed)
      continue;
    ends.push_back({paths[i].verts.front(), i, end_tangent(d, paths[i], 0, window)});
    ends.push_back({paths[i].verts.back(), i, end_tangent(d, paths[i], 1, window)});
  }
  std::stable_sort(ends.begin(), ends.end(), [](const End& a, const End& b) { return a.v < b.v; });
  for_each_pair_of_ends_at_a_vertex(ends, [&](std::size_t x, std::size_t y) {
    if(ends[x].path == ends[y].path)
      return;
    const double alpha = unsigned_angle_in_plane_deg(ends[x].t, ends[y].t, d.normal[ends[x].v]);
    arcs.add(ends[x].path, ends[y].path, shared_vertex_weight(alpha, w.sigma1_flowline, w.sigma2, w.w_n));
  });
  // Crossings.
  for(const auto& [f, g] : crossing_pairs(d, paths))
    arcs.add(f, g, w.crossing_weight);
  // Parallel flowlines, Eq. 6.3.
  std::vector<std::size_t> path_of_edge(d.ne, fl_npos);
  for(std::size_t i = 0; i < paths.size(); ++i)
    for(std::size_t e : paths[i].edges)
      path_of_edge[e] = i;
  struct Term { std::size_t f, g, e; double t; };
  std::vector<Term> terms;
  for(const auto& op : d.opposite_pairs) {
    const std::size_t fa = path_of_edge[op.a], fb = path_of_edge[op.b];
    if(fa == fl_npos || fb == fl_npos || fa == fb)
      continue;
    const double t = std::exp(-(op.angle / w.sigma3) * (op.angle / w.sigma3));
    terms.push_back({fa, fb, op.a, t});
    terms.push_back({fb, fa, op.b, t});
  }
  std::sort(terms.begin(), terms.end(), [](const Term& a, const Term& b) {
    return std::tie(a.f, a.g, a.e, a.t) < std::tie(b.f, b.g, b.e, b.t);
  });
  auto shorter = [&](std::size_t f, std::size_t g) {
    const std::size_t lf = paths[f].edges.size(), lg = paths[g].edges.size();
    return lf < lg || (lf == lg && f < g);
  };
  for(std::size_t i = 0; i < terms.size();) {
    std::size_t j = i;
    double sum = 0;
    while(j < terms.size() && terms[j].f == terms[i].f && terms[j].g == terms[i].g) {
      std::size_t k = j;
      double best = 0;
      while(k < terms.size() && terms[k].f == terms[j].f && terms[k].g == terms[j].g && terms[k].e == terms[j].e)
        best = (std::max)(best, terms[k++].t);
      sum += best;
      j = k;
    }
    const std::size_t f = terms[i].f, g = terms[i].g;
    if(shorter(f, g)) // the sum runs over the edges of the shorter flowline
      arcs.add(f, g, 2.0 / double(paths[f].edges.size()) * sum);
    i = j;
  }
  return arcs.build(paths.size());
}

} // namespace flowlines
} // namespace internal
} // namespace FlowRep
} // namespace CGAL

#endif // CGAL_FLOWREP_INTERNAL_FLOWLINE_AFFINITY_H
