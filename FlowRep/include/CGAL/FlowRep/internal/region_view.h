// SPDX-License-Identifier: GPL-3.0-or-later
// Copyright (c) 2026 The FlowRep developers.
#ifndef CGAL_FLOWREP_INTERNAL_REGION_VIEW_H
#define CGAL_FLOWREP_INTERNAL_REGION_VIEW_H

/// \file region_view.h
/// A region of a `Curve_network`, possibly "as if" some edges were not network
/// edges (the merged region that removing a flowline would create, §5.2.2).
/// Not part of the public API.

#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/iterator.h>

#include <algorithm>
#include <cstddef>
#include <map>
#include <vector>

namespace CGAL {
namespace FlowRep {
namespace internal {

/*
  The union of the network regions `regions` (sorted ids), with the edges whose
  indices are in `excluded_edges` (sorted) treated as non-network edges. With a
  single region and no excluded edge this is just that region.
*/
template <class Network>
class Region_view
{
public:
  using vertex_descriptor = typename Network::vertex_descriptor;
  using face_descriptor = typename Network::face_descriptor;
  using halfedge_descriptor = typename Network::halfedge_descriptor;
  using edge_descriptor = typename Network::edge_descriptor;

  Region_view(const Network& net, std::vector<std::size_t> regions, std::vector<std::size_t> excluded_edges = {})
      : m_net(net), m_regions(std::move(regions)), m_excluded(std::move(excluded_edges))
  {
    std::sort(m_regions.begin(), m_regions.end());
    std::sort(m_excluded.begin(), m_excluded.end());
  }

  const Network& network() const { return m_net; }

  bool contains(face_descriptor f) const
  {
    const std::size_t r = m_net.region_of(f);
    return r != Network::null_region && std::binary_search(m_regions.begin(), m_regions.end(), r);
  }

  bool is_excluded(edge_descriptor e) const
  {
    return !m_excluded.empty() &&
           std::binary_search(m_excluded.begin(), m_excluded.end(), m_net.context().index(e));
  }

  /// `true` if `v` lies on a network edge that is not excluded.
  bool on_network(vertex_descriptor v) const
  {
    if(!m_net.is_network_vertex(v))
      return false;
    if(m_excluded.empty())
      return true;
    const auto& pm = m_net.mesh();
    for(halfedge_descriptor h : CGAL::halfedges_around_target(v, pm)) {
      const edge_descriptor e = edge(h, pm);
      if(m_net.is_network_edge(e) && !is_excluded(e))
        return true;
    }
    return false;
  }

  /// `true` if `e` is a network edge that is not excluded: the view's regions end there.
  bool is_cut(edge_descriptor e) const { return m_net.is_network_edge(e) && !is_excluded(e); }

  /// Calls `fn(f)` for every face of the view.
  template <class Fn>
  void for_each_face(Fn fn) const
  {
    for(std::size_t r : m_regions)
      for(face_descriptor f : m_net.faces_of_region(r))
        fn(f);
  }

  std::size_t number_of_faces() const
  {
    std::size_t n = 0;
    for(std::size_t r : m_regions)
      n += m_net.faces_of_region(r).size();
    return n;
  }

private:
  const Network& m_net;
  std::vector<std::size_t> m_regions;
  std::vector<std::size_t> m_excluded;
};

/*
  What removing curve `id` would do, without doing it: the indices of the edges
  only `id` uses (they stop being network edges), and the groups of current
  region ids that merge across them (each group sorted; groups ordered by
  their smallest id). A region on one side only of such an edge (slit, mesh
  border) forms or joins a group too: its boundary changes.
*/
template <class Network>
void regions_merged_by_removal(const Network& network,
                               std::size_t id,
                               std::vector<std::size_t>& freed_edges,
                               std::vector<std::vector<std::size_t>>& groups)
{
  const auto& ctx = network.context();
  const auto& pm = network.mesh();
  freed_edges.clear();
  groups.clear();
  std::map<std::size_t, std::size_t> parent; // union-find over region ids
  auto find = [&](std::size_t r) {
    while(parent[r] != r)
      r = parent[r] = parent[parent[r]];
    return r;
  };
  for(const auto e : network.curve_edges(id)) {
    const auto& users = network.curves_on_edge(e);
    if(!std::all_of(users.begin(), users.end(), [id](std::size_t c) { return c == id; }))
      continue;
    freed_edges.push_back(ctx.index(e));
    const auto h = halfedge(e, pm);
    const std::size_t a = network.region_of(face(h, pm));
    const std::size_t b = network.region_of(face(opposite(h, pm), pm));
    for(std::size_t r : {a, b})
      if(r != Network::null_region && !parent.count(r))
        parent[r] = r;
    if(a != Network::null_region && b != Network::null_region)
      parent[find(a)] = find(b);
  }
  std::map<std::size_t, std::vector<std::size_t>> by_root;
  for(const auto& kv : parent)
    by_root[find(kv.first)].push_back(kv.first);
  for(auto& kv : by_root)
    groups.push_back(std::move(kv.second));
  std::sort(groups.begin(), groups.end());
  std::sort(freed_edges.begin(), freed_edges.end());
  freed_edges.erase(std::unique(freed_edges.begin(), freed_edges.end()), freed_edges.end());
}

} // namespace internal
} // namespace FlowRep
} // namespace CGAL

#endif // CGAL_FLOWREP_INTERNAL_REGION_VIEW_H
