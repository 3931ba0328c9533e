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

// Orientability of the soup (§ "Mesh input" in doc/design_decisions.md): faces sharing a
// manifold edge (exactly two face sides) must traverse it in opposite directions. Propagates
// a flip bit per face over such edges (a parity 2-colouring, as orient_polygon_soup() does)
// and returns the number of edges where the bits conflict; `first` receives one of them.
// Edges with one or more than two face sides are not used (they are boundary or non-manifold).
inline std::size_t count_orientation_conflicts(const std::vector<std::vector<std::size_t> >& faces,
                                               std::pair<std::size_t, std::size_t>& first)
{
  // (min, max, face, forward) per face side, sorted so that the sides of an edge are adjacent.
  struct Side { std::size_t a, b, face; bool forward; };
  std::vector<Side> sides;
  for(std::size_t f = 0; f < faces.size(); ++f)
    for(std::size_t k = 0; k < faces[f].size(); ++k)
    {
      const std::size_t i = faces[f][k], j = faces[f][(k + 1) % faces[f].size()];
      sides.push_back(Side{(std::min)(i, j), (std::max)(i, j), f, i < j});
    }
  std::sort(sides.begin(), sides.end(), [](const Side& x, const Side& y) {
    return x.a != y.a ? x.a < y.a : x.b != y.b ? x.b < y.b : x.face < y.face;
  });
  // Adjacency over manifold edges: (face, other face, same direction?) in both directions.
  std::vector<std::vector<std::pair<std::size_t, bool> > > adjacent(faces.size());
  std::vector<std::pair<std::size_t, std::size_t> > edge_of;  // parallel to the pairs pushed
  std::vector<std::vector<std::size_t> > edge_index(faces.size());
  for(std::size_t s = 0; s < sides.size();)
  {
    std::size_t e = s;
    while(e < sides.size() && sides[e].a == sides[s].a && sides[e].b == sides[s].b)
      ++e;
    if(e - s == 2 && sides[s].face != sides[s + 1].face)
    {
      const bool same = sides[s].forward == sides[s + 1].forward;  // must then flip one face
      adjacent[sides[s].face].emplace_back(sides[s + 1].face, same);
      adjacent[sides[s + 1].face].emplace_back(sides[s].face, same);
      edge_index[sides[s].face].push_back(edge_of.size());
      edge_index[sides[s + 1].face].push_back(edge_of.size());
      edge_of.emplace_back(sides[s].a, sides[s].b);
    }
    s = e;
  }
  std::vector<signed char> flip(faces.size(), -1);
  std::vector<char> conflict(edge_of.size(), 0);
  std::size_t conflicts = 0;
  std::vector<std::size_t> stack;
  for(std::size_t f0 = 0; f0 < faces.size(); ++f0)
  {
    if(flip[f0] >= 0)
      continue;
    flip[f0] = 0;
    stack.push_back(f0);
    while(!stack.empty())
    {
      const std::size_t f = stack.back();
      stack.pop_back();
      for(std::size_t k = 0; k < adjacent[f].size(); ++k)
      {
        const std::size_t g = adjacent[f][k].first;
        const signed char want = static_cast<signed char>(flip[f] ^ (adjacent[f][k].second ? 1 : 0));
        if(flip[g] < 0)
        {
          flip[g] = want;
          stack.push_back(g);
        }
        else if(flip[g] != want && !conflict[edge_index[f][k]])
        {
          conflict[edge_index[f][k]] = 1;
          if(conflicts++ == 0)
            first = edge_of[edge_index[f][k]];
        }
      }
    }
  }
  return conflicts;
}

} // namespace internal
} // namespace FlowRep
} // namespace CGAL

#endif // CGAL_FLOWREP_INTERNAL_SOUP_TOPOLOGY_H
