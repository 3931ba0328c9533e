// SPDX-License-Identifier: GPL-3.0-or-later
// Copyright (c) 2026 The FlowRep developers.
#ifndef CGAL_FLOWREP_INTERNAL_SOUP_TOPOLOGY_H
#define CGAL_FLOWREP_INTERNAL_SOUP_TOPOLOGY_H

// is_polygon_mesh_soup(): the answer of
// CGAL::Polygon_mesh_processing::is_polygon_soup_a_polygon_mesh() (same
// definition, checked against it in test_io) with a few flat arrays and one
// small sort per vertex (the corners around it), instead of a std::set of all
// oriented edges and a std::map of edge lists per vertex.

#include <algorithm>
#include <cstddef>
#include <utility>
#include <vector>

namespace CGAL {
namespace FlowRep {
namespace internal {

/// Whether polygon `p` lists a vertex twice (`scratch`: reused storage).
inline bool has_repeated_vertex(const std::vector<std::size_t>& p, std::vector<std::size_t>& scratch)
{
  if(p.size() <= 8) {
    for(std::size_t i = 0; i < p.size(); ++i)
      for(std::size_t j = i + 1; j < p.size(); ++j)
        if(p[i] == p[j])
          return true;
    return false;
  }
  scratch.assign(p.begin(), p.end());
  std::sort(scratch.begin(), scratch.end());
  return std::adjacent_find(scratch.begin(), scratch.end()) != scratch.end();
}

/*
  `true` if the polygons (vertex indices) form a polygon mesh: every polygon
  has at least 3 vertices, none twice; no oriented edge (u, v) is in two
  polygons (so an edge has at most two polygons, and then opposite
  orientations); and every vertex is manifold: walking around it from one of
  its polygons through the edges they share reaches all of them (one fan,
  open or closed). An empty soup is a mesh; vertices in no polygon are ignored.
*/
inline bool is_polygon_mesh_soup(const std::vector<std::vector<std::size_t>>& polygons)
{
  std::size_t corners = 0, nv = 0;
  std::vector<std::size_t> sorted;
  for(const std::vector<std::size_t>& p : polygons) {
    if(p.size() < 3 || has_repeated_vertex(p, sorted))
      return false;
    corners += p.size();
    for(std::size_t v : p)
      nv = (std::max)(nv, v + 1);
  }
  // The corners of each vertex (CSR): the polygon's previous and next vertex.
  std::vector<std::size_t> start(nv + 1, 0);
  for(const std::vector<std::size_t>& p : polygons)
    for(std::size_t v : p)
      ++start[v + 1];
  for(std::size_t v = 0; v < nv; ++v)
    start[v + 1] += start[v];
  struct Corner
  {
    std::size_t prev, next;
  };
  std::vector<Corner> corner(corners);
  std::vector<std::size_t> fill(start.begin(), start.end() - 1);
  for(const std::vector<std::size_t>& p : polygons) {
    const std::size_t k = p.size();
    for(std::size_t i = 0; i < k; ++i)
      corner[fill[p[i]]++] = {p[(i + k - 1) % k], p[(i + 1) % k]};
  }
  // Around each vertex: corner j follows corner i when i's next vertex is j's
  // previous one (they share the edge from v to it). With the oriented edges
  // at v unique, the corners form paths and cycles; one fan means one of them.
  std::vector<std::pair<std::size_t, std::size_t>> by_prev, by_next; // (vertex, corner)
  for(std::size_t v = 0; v < nv; ++v) {
    const std::size_t b = start[v], e = start[v + 1];
    if(b == e)
      continue; // in no polygon
    by_prev.clear();
    by_next.clear();
    for(std::size_t i = b; i < e; ++i) {
      by_prev.emplace_back(corner[i].prev, i);
      by_next.emplace_back(corner[i].next, i);
    }
    std::sort(by_prev.begin(), by_prev.end());
    std::sort(by_next.begin(), by_next.end());
    // the corners are of distinct polygons: a repeat is an oriented edge in two of them
    const auto same_vertex = [](const auto& x, const auto& y) { return x.first == y.first; };
    if(std::adjacent_find(by_prev.begin(), by_prev.end(), same_vertex) != by_prev.end() ||
       std::adjacent_find(by_next.begin(), by_next.end(), same_vertex) != by_next.end())
      return false;
    const auto find = [](const std::vector<std::pair<std::size_t, std::size_t>>& list, std::size_t u) {
      const auto it = std::lower_bound(list.begin(), list.end(), std::make_pair(u, std::size_t(0)));
      return it != list.end() && it->first == u ? it->second : std::size_t(-1);
    };
    std::size_t first = b; // a corner without predecessor if any: an open fan starts there
    for(std::size_t i = b; i < e; ++i)
      if(find(by_next, corner[i].prev) == std::size_t(-1)) {
        first = i;
        break;
      }
    const std::size_t k = e - b;
    std::size_t seen = 1;
    for(std::size_t i = find(by_prev, corner[first].next); i != std::size_t(-1) && i != first && seen <= k;
        i = find(by_prev, corner[i].next))
      ++seen;
    if(seen != k)
      return false;
  }
  return true;
}

} // namespace internal
} // namespace FlowRep
} // namespace CGAL

#endif // CGAL_FLOWREP_INTERNAL_SOUP_TOPOLOGY_H
