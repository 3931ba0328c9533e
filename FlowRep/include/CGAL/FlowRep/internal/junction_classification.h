// SPDX-License-Identifier: GPL-3.0-or-later
// Copyright (c) 2026 The FlowRep developers.
#ifndef CGAL_FLOWREP_INTERNAL_JUNCTION_CLASSIFICATION_H
#define CGAL_FLOWREP_INTERNAL_JUNCTION_CLASSIFICATION_H

/// \file internal/junction_classification.h
/// The junction types of `Curve_network::junction_at()` (thesis §4.1): T and X
/// junctions from the visits of the curves through a vertex and the cyclic
/// order of its network edges. Not part of the API.

#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/iterator.h>

#include <algorithm>
#include <cstddef>
#include <utility>
#include <vector>

namespace CGAL {
namespace FlowRep {
namespace internal {

/// `Curve_network::junction_at(v)` of `net` (a `Curve_network`), read through its public interface.
template <class Network>
typename Network::Junction classify_junction(const Network& net, typename Network::vertex_descriptor v)
{
  using Junction = typename Network::Junction;
  using Curve = typename Network::Curve;
  using Visit = typename Network::Visit;
  using vertex_descriptor = typename Network::vertex_descriptor;
  using halfedge_descriptor = typename Network::halfedge_descriptor;
  using Type = decltype(std::declval<Junction>().type); // Junction_type
  using Kind = decltype(std::declval<Curve>().kind);    // Curve_kind
  Junction j;
  j.vertex = v;
  j.valence = net.network_valence(v);
  j.type = Type::OTHER;
  if(!net.is_junction(v))
    return j;
  if(j.valence == 1) {
    j.type = Type::DANGLING;
    return j;
  }
  if(j.valence == 2) {
    j.type = Type::VALENCE2;
    return j;
  }
  if(j.valence != 3 && j.valence != 4)
    return j;

  // Incidences: (neighbour vertex, curve, through-pair id or -1 for an end).
  struct Inc
  {
    vertex_descriptor nb;
    std::size_t curve;
    int line;
  };
  std::vector<Inc> incs;
  int lines = 0;
  for(const Visit& vi : net.visits(v)) {
    const Curve& c = net.curve(vi.curve);
    const std::size_t n = c.vertices.size();
    const bool end_first = !c.closed && vi.position == 0;
    const bool end_last = !c.closed && vi.position + 1 == n;
    if(!end_first && !end_last) {
      const std::size_t prev = vi.position == 0 ? n - 1 : vi.position - 1;
      const std::size_t nxt = vi.position + 1 == n ? 0 : vi.position + 1;
      incs.push_back(Inc{c.vertices[prev], vi.curve, lines});
      incs.push_back(Inc{c.vertices[nxt], vi.curve, lines});
      ++lines;
    } else {
      if(n < 2)
        continue;
      if(end_first)
        incs.push_back(Inc{c.vertices[1], vi.curve, -1});
      if(end_last)
        incs.push_back(Inc{c.vertices[n - 2], vi.curve, -1});
    }
  }
  if(incs.size() != j.valence)
    return j; // shared edges: OTHER
  {
    std::vector<vertex_descriptor> nbs;
    for(const Inc& i : incs)
      nbs.push_back(i.nb);
    std::sort(nbs.begin(), nbs.end());
    if(std::adjacent_find(nbs.begin(), nbs.end()) != nbs.end())
      return j; // two incidences on the same edge: OTHER
  }
  if(j.valence == 3) {
    if(lines != 1)
      return j;
    const Inc* end = nullptr;
    const Inc* thru = nullptr;
    for(const Inc& i : incs)
      (i.line < 0 ? end : thru) = &i;
    if(end == nullptr || thru == nullptr || net.curve(end->curve).kind != Kind::FLOWLINE)
      return j;
    j.type = net.curve(thru->curve).kind == Kind::TRIM ? Type::T_FLOWLINE_TRIM
                                                    : Type::T_FLOWLINE_FLOWLINE;
    return j;
  }
  // valence 4: cyclic positions of the four network neighbours.
  std::vector<vertex_descriptor> ring;
  for(halfedge_descriptor h : CGAL::halfedges_around_target(v, net.mesh()))
    ring.push_back(source(h, net.mesh()));
  auto pos = [&](vertex_descriptor u) {
    std::size_t p = 0;
    for(vertex_descriptor w : ring) {
      if(w == u)
        return p;
      bool net = false;
      for(const Inc& i : incs)
        net = net || i.nb == w;
      if(net)
        ++p;
    }
    return p;
  };
  int slot[4] = {-1, -1, -1, -1};
  for(std::size_t k = 0; k < incs.size(); ++k)
    slot[pos(incs[k].nb) % 4] = int(k);
  // Lines connect opposite slots (0,2) and (1,3).
  Kind line_kind[2];
  for(int a = 0; a < 2; ++a) {
    const Inc& p = incs[std::size_t(slot[a])];
    const Inc& q = incs[std::size_t(slot[a + 2])];
    const bool through_line = p.line >= 0 && p.line == q.line;
    const bool end_line = p.line < 0 && q.line < 0 && net.curve(p.curve).kind == net.curve(q.curve).kind;
    if(!through_line && !end_line)
      return j;
    line_kind[a] = net.curve(p.curve).kind;
  }
  if(line_kind[0] == Kind::FLOWLINE && line_kind[1] == Kind::FLOWLINE)
    j.type = Type::X_CROSSING;
  else if(line_kind[0] != line_kind[1])
    j.type = Type::X_FLOWLINE_TRIM;
  return j;
}

} // namespace internal
} // namespace FlowRep
} // namespace CGAL

#endif // CGAL_FLOWREP_INTERNAL_JUNCTION_CLASSIFICATION_H
