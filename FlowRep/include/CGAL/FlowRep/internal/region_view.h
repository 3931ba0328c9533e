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

} // namespace internal
} // namespace FlowRep
} // namespace CGAL

#endif // CGAL_FLOWREP_INTERNAL_REGION_VIEW_H
