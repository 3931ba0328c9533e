// SPDX-License-Identifier: GPL-3.0-or-later
// Copyright (c) 2026 The FlowRep developers.
#ifndef CGAL_FLOWREP_INTERNAL_MERGE_RIDGES_H
#define CGAL_FLOWREP_INTERNAL_MERGE_RIDGES_H

/// \file merge_ridges.h
/// Adds snapped ridge paths to the trim edges found by the dihedral test, so
/// that one feature found by both becomes one trim curve (doc/design_decisions.md,
/// "Trim curves").

#include <CGAL/FlowRep/internal/trim_edge_graph.h>
#include <CGAL/FlowRep/internal/vertex_rings.h>

#include <algorithm>
#include <cstddef>
#include <iterator>
#include <vector>

namespace CGAL {
namespace FlowRep {
namespace internal {

struct Ridge_merge_parameters
{
  std::size_t duplicate_rings = 1;     // the neighbourhood of a crease, in face rings
  std::size_t duplicate_min_edges = 3; // shorter runs near a crease are kept (they meet it)
  bool near_boundary = true;           // the duplicate rule also applies along boundaries
  double absorb_share = 0.8;           // see merge_ridge_paths()
  signed char boundary = 0, crease = 1, ridge = 2;
};

struct Ridge_merge_counts
{
  std::size_t snapped_edges = 0;          // distinct edges on the snapped paths
  std::size_t duplicate_edges = 0;        // dropped as a crease (or boundary) found twice
  std::size_t absorbed_crease_edges = 0;  // crease fragments replaced by a ridge path
};

// Marks the vertices within `rings` face rings of the seeds.
inline void grow_zone(const Face_adjacency& adj, const std::vector<unsigned char>& seed, std::size_t rings,
                      std::vector<unsigned char>& zone)
{
  zone.assign(seed.size(), 0);
  Ring_collector collector(adj);
  std::vector<std::size_t> ring;
  for(std::size_t v = 0; v < seed.size(); ++v)
    if(seed[v]) {
      collector.collect(v, 0, rings, rings, ring);
      for(std::size_t w : ring)
        zone[w] = 1;
    }
}

/*
  `paths`: vertex paths of the snapped strong ridge lines. Two ways a feature is
  seen twice:
  - A true crease: the dihedral test finds every edge, Ridges_3 adds zig-zag
    fragments within one ring of it. A path whose edges lie mostly (share >=
    absorb_share) near one crease chain is such a duplicate; its runs of at least
    `duplicate_min_edges` edges near a crease (or boundary) are dropped, shorter
    runs are kept (there a ridge meets a crease); edges that already are trim
    edges end a run.
  - A smeared crease whose dihedral angles hover around the threshold: the
    dihedral test finds fragments, Ridges_3 one long line. A path that no single
    crease chain covers absorbs the crease chains lying (share >= absorb_share)
    within one ring of it: they are removed and the path stands for the feature.
*/
template <class Graph>
Ridge_merge_counts merge_ridge_paths(const Graph& g, const Face_adjacency& adj, std::vector<signed char>& source,
                                     const std::vector<std::vector<std::size_t>>& paths,
                                     const Ridge_merge_parameters& p)
{
  Ridge_merge_counts counts;
  const std::size_t nv = g.number_of_vertices(), ne = g.number_of_edges();
  std::vector<std::vector<std::size_t>> path_edges(paths.size());
  std::vector<unsigned char> snapped(ne, 0);
  for(std::size_t i = 0; i < paths.size(); ++i)
    for(std::size_t k = 1; k < paths[i].size(); ++k) {
      const std::size_t e = g.edge_between(paths[i][k - 1], paths[i][k]);
      path_edges[i].push_back(e); // npos cannot happen: consecutive path vertices share an edge
      if(e != Graph::npos)
        snapped[e] = 1;
    }
  for(std::size_t e = 0; e < ne; ++e)
    counts.snapped_edges += snapped[e];

  auto crease_zone = [&](bool with_boundary, std::vector<unsigned char>& zone) {
    std::vector<unsigned char> seed(nv, 0);
    for(std::size_t e = 0; e < ne; ++e)
      if(source[e] == p.crease || (with_boundary && source[e] == p.boundary))
        seed[g.eu[e]] = seed[g.ev[e]] = 1;
    grow_zone(adj, seed, p.duplicate_rings, zone);
  };
  auto share_in = [&](const std::vector<std::size_t>& edges, const std::vector<unsigned char>& zone) {
    std::size_t in = 0, all = 0;
    for(std::size_t e : edges)
      if(e != Graph::npos) {
        ++all;
        in += (zone[g.eu[e]] && zone[g.ev[e]]) ? 1 : 0;
      }
    return all == 0 ? 0.0 : double(in) / double(all);
  };

  // Absorption of crease fragments by long ridge paths. For every crease chain,
  // the vertices of its neighbourhood know the chain.
  std::vector<unsigned char> near;
  std::vector<signed char> crease_only(ne, no_trim);
  for(std::size_t e = 0; e < ne; ++e)
    if(source[e] == p.crease)
      crease_only[e] = p.crease;
  const std::vector<Edge_chain> chains = chain_trim_edges(g, crease_only);
  std::vector<std::vector<std::size_t>> near_chains(nv);
  {
    Ring_collector collector(adj);
    std::vector<std::size_t> ring;
    for(std::size_t c = 0; c < chains.size(); ++c)
      for(std::size_t v : chains[c].vertices) {
        collector.collect(v, 0, p.duplicate_rings, p.duplicate_rings, ring);
        for(std::size_t w : ring)
          if(near_chains[w].empty() || near_chains[w].back() != c)
            near_chains[w].push_back(c);
      }
    for(auto& l : near_chains) {
      std::sort(l.begin(), l.end());
      l.erase(std::unique(l.begin(), l.end()), l.end());
    }
  }
  std::vector<unsigned char> absorbed(chains.size(), 0), zone, seed(nv, 0);
  std::vector<std::size_t> cover(chains.size(), 0), common;
  for(std::size_t i = 0; i < paths.size(); ++i) {
    // The share of the path running along its most-covering crease chain.
    std::fill(cover.begin(), cover.end(), 0);
    std::size_t all = 0;
    for(std::size_t e : path_edges[i]) {
      if(e == Graph::npos)
        continue;
      ++all;
      common.clear();
      std::set_intersection(near_chains[g.eu[e]].begin(), near_chains[g.eu[e]].end(), near_chains[g.ev[e]].begin(),
                            near_chains[g.ev[e]].end(), std::back_inserter(common));
      for(std::size_t c : common)
        ++cover[c];
    }
    const std::size_t best = cover.empty() ? 0 : *std::max_element(cover.begin(), cover.end());
    if(all == 0 || double(best) >= p.absorb_share * double(all))
      continue; // one crease covers this path: the path is the duplicate
    std::fill(seed.begin(), seed.end(), 0);
    for(std::size_t v : paths[i])
      seed[v] = 1;
    grow_zone(adj, seed, p.duplicate_rings, zone);
    for(std::size_t c = 0; c < chains.size(); ++c)
      if(!absorbed[c] && cover[c] > 0 && share_in(chains[c].edges, zone) >= p.absorb_share)
        absorbed[c] = 1;
  }
  for(std::size_t c = 0; c < chains.size(); ++c)
    if(absorbed[c])
      for(std::size_t e : chains[c].edges) {
        source[e] = no_trim;
        ++counts.absorbed_crease_edges;
      }

  // Duplicate runs along the remaining creases (and boundaries).
  crease_zone(p.near_boundary, near);
  std::vector<unsigned char> duplicate(ne, 0);
  for(std::size_t i = 0; i < paths.size(); ++i) {
    std::vector<std::size_t> run;
    auto flush = [&]() {
      if(run.size() >= p.duplicate_min_edges)
        for(std::size_t e : run)
          duplicate[e] = 1;
      run.clear();
    };
    for(std::size_t e : path_edges[i]) {
      if(e == Graph::npos || source[e] != no_trim) {
        flush();
        continue;
      }
      if(near[g.eu[e]] && near[g.ev[e]])
        run.push_back(e);
      else
        flush();
    }
    flush();
  }
  for(std::size_t e = 0; e < ne; ++e) {
    if(!snapped[e] || source[e] != no_trim)
      continue;
    if(duplicate[e])
      ++counts.duplicate_edges;
    else
      source[e] = p.ridge;
  }
  return counts;
}

} // namespace internal
} // namespace FlowRep
} // namespace CGAL

#endif // CGAL_FLOWREP_INTERNAL_MERGE_RIDGES_H
