// SPDX-License-Identifier: GPL-3.0-or-later
// Copyright (c) 2026 The FlowRep developers.
#ifndef CGAL_FLOWREP_INTERNAL_VERTEX_RINGS_H
#define CGAL_FLOWREP_INTERNAL_VERTEX_RINGS_H

/// \file vertex_rings.h
/// Face-based vertex neighbourhoods (k-rings) on a polygon mesh, stored as a
/// compressed adjacency so that many threads can collect rings without touching
/// the mesh. CGAL's Ridges_3 example has a k-ring collector, but it is not
/// installed with the library (doc/design_decisions.md, "Trim curves"), hence this
/// one.

#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/iterator.h>

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <vector>

namespace CGAL {
namespace FlowRep {
namespace internal {

/// Vertex adjacency "shares a face with" (on a triangle mesh this is the usual
/// one-ring; on a quad mesh it also contains the diagonal vertices of the quads),
/// in compressed-row form, neighbours sorted by index (deterministic rings).
struct Face_adjacency
{
  std::vector<std::size_t> offsets;   // size nv + 1
  std::vector<std::size_t> neighbours;

  std::size_t size() const { return offsets.empty() ? 0 : offsets.size() - 1; }
  const std::size_t* begin(std::size_t v) const { return neighbours.data() + offsets[v]; }
  const std::size_t* end(std::size_t v) const { return neighbours.data() + offsets[v + 1]; }

  /// `vindex(v)` must return a dense index in [0, nv) for every vertex.
  template <class PolygonMesh, class VertexIndex>
  static Face_adjacency build(const PolygonMesh& pm, std::size_t nv, VertexIndex vindex)
  {
    std::vector<std::vector<std::size_t>> lists(nv);
    std::vector<std::size_t> face_vertices;
    for(auto f : faces(pm)) {
      face_vertices.clear();
      for(auto v : CGAL::vertices_around_face(halfedge(f, pm), pm))
        face_vertices.push_back(vindex(v));
      for(std::size_t a : face_vertices)
        for(std::size_t b : face_vertices)
          if(a != b)
            lists[a].push_back(b);
    }
    Face_adjacency adj;
    adj.offsets.assign(nv + 1, 0);
    for(std::size_t v = 0; v < nv; ++v) {
      std::sort(lists[v].begin(), lists[v].end());
      lists[v].erase(std::unique(lists[v].begin(), lists[v].end()), lists[v].end());
      adj.offsets[v + 1] = adj.offsets[v] + lists[v].size();
    }
    adj.neighbours.reserve(adj.offsets[nv]);
    for(std::size_t v = 0; v < nv; ++v)
      adj.neighbours.insert(adj.neighbours.end(), lists[v].begin(), lists[v].end());
    return adj;
  }
};

/// Collects whole face rings around a vertex, growing them until enough
/// neighbours are gathered. One collector per thread (it owns scratch memory).
class Ring_collector
{
public:
  explicit Ring_collector(const Face_adjacency& adj) : m_adj(adj), m_stamp(adj.size(), 0) {}

  /// Fills `out` with `v` followed by the vertices of rings 1, 2, ... (BFS order)
  /// until at least `min_neighbours` neighbours (not counting `v`) and at least
  /// `min_rings` rings are collected, or `max_rings` rings have been added, or
  /// the component is exhausted. Returns the number of rings collected.
  std::size_t collect(std::size_t v, std::size_t min_neighbours, std::size_t min_rings,
                      std::size_t max_rings, std::vector<std::size_t>& out)
  {
    if(++m_current == 0) { // stamp wrap-around: reset
      std::fill(m_stamp.begin(), m_stamp.end(), 0);
      m_current = 1;
    }
    out.clear();
    out.push_back(v);
    m_stamp[v] = m_current;
    std::size_t ring_begin = 0, rings = 0;
    while(rings < max_rings && (out.size() - 1 < min_neighbours || rings < min_rings)) {
      const std::size_t ring_end = out.size();
      for(std::size_t i = ring_begin; i < ring_end; ++i)
        for(const std::size_t* n = m_adj.begin(out[i]); n != m_adj.end(out[i]); ++n)
          if(m_stamp[*n] != m_current) {
            m_stamp[*n] = m_current;
            out.push_back(*n);
          }
      if(out.size() == ring_end)
        break; // component exhausted
      ring_begin = ring_end;
      ++rings;
    }
    return rings;
  }

private:
  const Face_adjacency& m_adj;
  std::vector<std::uint32_t> m_stamp;
  std::uint32_t m_current = 0;
};

} // namespace internal
} // namespace FlowRep
} // namespace CGAL

#endif // CGAL_FLOWREP_INTERNAL_VERTEX_RINGS_H
