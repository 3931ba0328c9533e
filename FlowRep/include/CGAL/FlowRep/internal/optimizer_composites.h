// SPDX-License-Identifier: GPL-3.0-or-later
// Copyright (c) 2026 The FlowRep developers.
#ifndef CGAL_FLOWREP_INTERNAL_OPTIMIZER_COMPOSITES_H
#define CGAL_FLOWREP_INTERNAL_OPTIMIZER_COMPOSITES_H

/// \file internal/optimizer_composites.h
/// Composite flowlines (§7.2.2): chains of open flowlines meeting at shared
/// ends with obtuse tangents, their vertex paths and endiness, and the
/// projectivity, length and size the traits see of a flowline or a composite.
/// Not part of the API.

#include <CGAL/FlowRep/internal/optimizer_refinement.h>

#include <CGAL/assertions.h>
#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/iterator.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <map>
#include <set>
#include <tuple>
#include <utility>
#include <vector>

namespace CGAL {
namespace FlowRep {
namespace internal {

template <class PolygonMesh, class VertexPointMap, class GeomTraits>
class Optimizer_composites : public Optimizer_refinement<PolygonMesh, VertexPointMap, GeomTraits>
{
  using Base = Optimizer_refinement<PolygonMesh, VertexPointMap, GeomTraits>;

protected:
  using typename Base::Info;
  using Base::cosine;
  using Base::distance;
  using Base::end_tangent;
  using Base::m_ctx;
  using Base::m_info;
  using Base::m_measures;
  using Base::m_net;
  using Base::m_options;
  using Base::same_set;

public:
  using typename Base::Path;
  using typename Base::vertex_descriptor;
  using Base::curve;
  using Base::flowline_ids;

  using Base::Base;

  void set_composites_enabled(bool b) { m_composites_enabled = b; }

  /// §7.2.2: chains of open flowlines meeting at shared ends with obtuse tangents.
  void build_composites()
  {
    m_chains.clear();
    for(Info& i : m_info)
      i.interior_end[0] = i.interior_end[1] = false;
    if(!m_composites_enabled)
      return;
    // ends grouped by vertex
    std::map<std::size_t, std::vector<std::pair<std::size_t, int>>> ends;
    for(std::size_t w : flowline_ids()) {
      const auto& c = curve(w);
      if(c.closed)
        continue;
      ends[m_ctx.index(c.vertices.front())].push_back({w, 0});
      ends[m_ctx.index(c.vertices.back())].push_back({w, 1});
    }
    std::map<std::pair<std::size_t, int>, std::pair<std::size_t, int>> partner;
    const double min_cos = std::cos(m_options.composite_min_angle * 3.14159265358979323846 / 180.0);
    for(auto& kv : ends) {
      auto& list = kv.second;
      if(list.size() < 2)
        continue;
      std::vector<std::tuple<double, std::size_t, std::size_t>> pairs;
      for(std::size_t a = 0; a < list.size(); ++a)
        for(std::size_t b = a + 1; b < list.size(); ++b) {
          if(list[a].first == list[b].first)
            continue;
          const double c = cosine(end_tangent(list[a].first, list[a].second),
                                  end_tangent(list[b].first, list[b].second));
          if(c < min_cos)
            pairs.emplace_back(c, a, b);
        }
      std::sort(pairs.begin(), pairs.end());
      std::vector<char> used(list.size(), 0);
      for(const auto& p : pairs) {
        const std::size_t a = std::get<1>(p), b = std::get<2>(p);
        if(used[a] || used[b])
          continue;
        used[a] = used[b] = 1;
        partner[list[a]] = list[b];
        partner[list[b]] = list[a];
      }
    }
    std::set<std::size_t> visited;
    for(std::size_t w : flowline_ids()) {
      if(curve(w).closed || visited.count(w))
        continue;
      // walk back to a chain start
      std::size_t start = w;
      int start_free_side = 0; // the side of `start` that is the chain's outer end
      {
        std::size_t cur = w;
        int side = 0; // walk out of side 0
        std::set<std::size_t> seen{cur};
        while(true) {
          auto it = partner.find({cur, side});
          if(it == partner.end()) {
            start = cur;
            start_free_side = side;
            break;
          }
          cur = it->second.first;
          side = 1 - it->second.second;
          if(!seen.insert(cur).second) { // a cycle
            start = w;
            start_free_side = 0;
            break;
          }
        }
      }
      Chain ch;
      std::size_t cur = start;
      int in_side = start_free_side; // members are entered at in_side and left at 1-in_side
      while(true) {
        if(!visited.insert(cur).second) {
          ch.closed = ch.members.size() > 1;
          break;
        }
        ch.members.push_back(cur);
        ch.reversed.push_back(in_side == 1);
        auto it = partner.find({cur, 1 - in_side});
        if(it == partner.end())
          break;
        cur = it->second.first;
        in_side = it->second.second;
      }
      if(ch.members.size() > 1) {
        for(std::size_t k = 0; k < ch.members.size(); ++k) {
          const std::size_t m = ch.members[k];
          for(int s = 0; s < 2; ++s)
            if(partner.count({m, s}))
              m_info[m].interior_end[s] = true;
        }
        m_chains.push_back(ch);
      }
    }
  }

  std::vector<std::vector<std::size_t>> composites() const
  {
    std::vector<std::vector<std::size_t>> out;
    for(const Chain& c : m_chains)
      out.push_back(c.members);
    return out;
  }

  double projectivity(const std::vector<std::size_t>& members)
  {
    bool closed = false;
    std::vector<std::pair<std::size_t, int>> outer;
    const Path p = chain_path(members, &closed, &outer);
    double e = 0;
    if(!closed)
      for(const auto& end : outer)
        e += endiness(end.first, end.second, members.size() > 1);
    return m_measures.path_projectivity(p, closed) + e;
  }

  double length(const std::vector<std::size_t>& members) const
  {
    double l = 0;
    for(std::size_t w : members) {
      const auto& c = curve(w);
      const std::size_t n = c.vertices.size();
      for(std::size_t i = 0; i + 1 < n + (c.closed ? 1 : 0); ++i)
        l += distance(c.vertices[i], c.vertices[(i + 1) % n]);
    }
    return l;
  }
  std::size_t number_of_vertices(const std::vector<std::size_t>& members) const
  {
    std::size_t n = 0;
    for(std::size_t w : members)
      n += curve(w).vertices.size();
    return members.empty() ? 0 : n - (members.size() - 1);
  }
  bool is_closed_chain(const std::vector<std::size_t>& members) const
  {
    if(members.size() == 1)
      return curve(members[0]).closed;
    for(const Chain& ch : m_chains)
      if(same_set(ch.members, members))
        return ch.closed;
    return false;
  }

protected:
  struct Chain
  {
    std::vector<std::size_t> members;
    std::vector<bool> reversed;
    bool closed = false;
  };

  /// The vertex path of a chain of members (a single curve, or a composite).
  Path chain_path(const std::vector<std::size_t>& members, bool* closed,
                  std::vector<std::pair<std::size_t, int>>* outer) const
  {
    if(members.size() == 1) {
      const auto& c = curve(members[0]);
      *closed = c.closed;
      outer->push_back({members[0], 0});
      outer->push_back({members[0], 1});
      return c.vertices;
    }
    for(const Chain& ch : m_chains) {
      if(!same_set(ch.members, members))
        continue;
      Path p;
      for(std::size_t k = 0; k < ch.members.size(); ++k) {
        Path q = curve(ch.members[k]).vertices;
        if(ch.reversed[k])
          std::reverse(q.begin(), q.end());
        p.insert(p.end(), p.empty() ? q.begin() : q.begin() + 1, q.end());
      }
      *closed = ch.closed;
      if(ch.closed && p.size() > 1 && p.front() == p.back())
        p.pop_back();
      outer->push_back({ch.members.front(), ch.reversed.front() ? 1 : 0});
      outer->push_back({ch.members.back(), ch.reversed.back() ? 0 : 1});
      return p;
    }
    // not a current chain: treat as separate curves
    Path p;
    *closed = false;
    for(std::size_t w : members) {
      const auto& c = curve(w);
      p.insert(p.end(), c.vertices.begin(), c.vertices.end());
      outer->push_back({w, 0});
      outer->push_back({w, 1});
    }
    return p;
  }

  /// doc/design_decisions.md, "Network model and measures": 30 at a flowline–trim
  /// T, 60 for other open ends, 0 inside a composite.
  double endiness(std::size_t w, int side, bool outer_of_composite) const
  {
    if(!outer_of_composite && m_info[w].interior_end[side])
      return 0;
    const auto& c = curve(w);
    const vertex_descriptor v = side == 0 ? c.vertices.front() : c.vertices.back();
    return m_net.trim_passes_through(v) ? 30.0 : 60.0;
  }

  std::vector<Chain> m_chains;
  bool m_composites_enabled = false;
};

} // namespace internal
} // namespace FlowRep
} // namespace CGAL

#endif // CGAL_FLOWREP_INTERNAL_OPTIMIZER_COMPOSITES_H
