// SPDX-License-Identifier: GPL-3.0-or-later
// Copyright (c) 2026 The FlowRep developers.
#ifndef CGAL_FLOWREP_INTERNAL_OPTIMIZER_REMOVAL_CACHE_H
#define CGAL_FLOWREP_INTERNAL_OPTIMIZER_REMOVAL_CACHE_H

/// \file internal/optimizer_removal_cache.h
/// What removing one flowline would make, computed without editing the
/// network and cached per network state: the merged regions (`Merged_groups`),
/// their content sums, the dominance error D(f) of §5.2.2 of a single flowline,
/// and the d_c computed ahead on several threads. Not part of the API.

#include <CGAL/FlowRep/internal/optimizer_state_core.h>
#include <CGAL/FlowRep/internal/union_find.h>

#include <CGAL/assertions.h>
#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/iterator.h>

#include <algorithm>
#include <array>
#include <cstddef>
#include <memory>
#include <unordered_map>
#include <utility>
#include <vector>

namespace CGAL {
namespace FlowRep {
namespace internal {

template <class PolygonMesh, class VertexPointMap, class GeomTraits>
class Optimizer_removal_cache : public Optimizer_state_core<PolygonMesh, VertexPointMap, GeomTraits>
{
  using Base = Optimizer_state_core<PolygonMesh, VertexPointMap, GeomTraits>;

protected:
  using Base::m_ctx;
  using Base::m_info;
  using Base::m_measures;
  using Base::m_mesh;
  using Base::m_net;
  using Base::m_options;

public:
  using typename Base::Measures;
  using typename Base::Network;
  using typename Base::edge_descriptor;
  using typename Base::face_descriptor;
  using Base::curve;
  using Base::npos;

  using Base::Base;

  /// D(f) of §5.2.2 for flowline `w` without editing the network: the regions
  /// beside its edges, merged across the edges no other curve uses, each seen
  /// through a `Region_view`. The same regions, values and cache entries as
  /// removing `w` and evaluating `affected_regions()`, minus the two floods of
  /// the removal and its rollback (and the network stays untouched, so that
  /// evaluating costs never changes region or curve ids).
  double single_dominance_error(std::size_t w)
  {
    const Prepared_removal& p = prepared_removal(w);
    double d = 0;
    for(std::size_t g = 0; g < p.groups.size(); ++g)
      d = (std::max)(d, m_measures.merged_restricted_error(p.groups.regions(g), p.groups.edges(g),
                                                           p.groups.sides(g), *p.removed));
    return d;
  }

  /// Computes ahead, on `threads` threads, what `single_dominance_error()` of
  /// the alive flowlines `ws` and `region_error()` of `regions` will ask the
  /// measures for (only what is not cached): the same values, sooner.
  /// Flowline dominance is only computed ahead once the traits have asked for
  /// one (`Projectivity_only_traits` never do).
  void prefetch_costs(const std::vector<std::size_t>& ws, const std::vector<std::size_t>& regions, unsigned threads)
  {
    if(threads < 2)
      return;
    // (the requests point into m_prepared's entries: an unordered_map keeps them
    // in place while prepared_removal() adds more, and nothing edits the network here)
    std::vector<typename Measures::Merged_request> requests;
    for(std::size_t w : ws) {
      if(m_dominance_requests == 0 || w >= m_info.size() || !m_info[w].alive)
        continue;
      const Prepared_removal& p = prepared_removal(w);
      for(std::size_t g = 0; g < p.groups.size(); ++g)
        requests.push_back({p.groups.regions(g), p.groups.edges(g), p.groups.sides(g), p.removed.get()});
    }
    m_measures.prefetch(requests, regions, threads);
  }

  /// Number of d_c that `prefetch_costs()` computed ahead so far.
  std::size_t prefetched_evaluations() const { return m_measures.prefetched(); }

  /*
    The regions that removing one flowline would make (`merged_groups()`),
    stored flat (a flowline of the dense network has hundreds of them): group
    g's current regions, the freed edges inside it and the number of its
    faces beside each.
  */
  class Merged_groups
  {
  public:
    using Range = typename Measures::Index_range;

    std::size_t size() const { return m_region_begin.size() - 1; }
    Range regions(std::size_t g) const { return part(m_regions, m_region_begin, g); }
    Range edges(std::size_t g) const { return part(m_edges, m_edge_begin, g); }
    Range sides(std::size_t g) const { return part(m_sides, m_edge_begin, g); }

  private:
    friend class Optimizer_removal_cache;
    static Range part(const std::vector<std::size_t>& v, const std::vector<std::size_t>& begin, std::size_t g)
    {
      return Range(v.data() + begin[g], v.data() + begin[g + 1]);
    }
    std::vector<std::size_t> m_regions, m_edges, m_sides;
    std::vector<std::size_t> m_region_begin{0}, m_edge_begin{0}; // group g: [begin[g], begin[g + 1])
  };

  /// What `single_dominance_error(w)` needs: `merged_groups(w)` and the
  /// prepared crossing tests of `w`.
  struct Prepared_removal
  {
    Merged_groups groups;
    std::shared_ptr<const typename Measures::Removed_flowlines> removed;
  };

  /// `Prepared_removal` of alive flowline `w`, computed once per network state
  /// (the cache is dropped when the network changes): `prefetch_costs()` and
  /// the `single_dominance_error()` that follows share it.
  const Prepared_removal& prepared_removal(std::size_t w)
  {
    if(m_prepared_operation != m_net.operation_count()) {
      m_prepared.clear();
      m_prepared_operation = m_net.operation_count();
    }
    auto it = m_prepared.find(w);
    if(it != m_prepared.end())
      return it->second;
    Prepared_removal p;
    p.groups = merged_groups(w);
    p.removed = std::make_shared<const typename Measures::Removed_flowlines>(
        m_ctx, std::vector<Network_curve<PolygonMesh>>{curve(w)});
    return m_prepared.emplace(w, std::move(p)).first->second;
  }

  /// A region that removing one flowline would make: one of its faces, and the
  /// content sums it will have (`Optimizer_measures::merged_content_sums()`).
  struct Merged_content
  {
    face_descriptor face;
    typename Measures::Content_sums sums;
  };

  /// `Merged_content` of every region that removing `members` would make, taken
  /// before the removal; empty unless `members` is one alive flowline.
  std::vector<Merged_content> merged_contents(const std::vector<std::size_t>& members)
  {
    std::vector<Merged_content> out;
    if(members.size() != 1 || !m_info[members[0]].alive)
      return out;
    const Merged_groups& groups = prepared_removal(members[0]).groups;
    for(std::size_t g = 0; g < groups.size(); ++g)
      if(!m_net.faces_of_region(groups.regions(g).front()).empty())
        out.push_back({m_net.faces_of_region(groups.regions(g).front()).front(),
                       m_measures.merged_content_sums(groups.regions(g), groups.edges(g), groups.sides(g))});
    return out;
  }

  /// `true` if the d_c cached for one of the regions of `merged` is not below d_max.
  bool known_to_exceed(const std::vector<Merged_content>& merged) const
  {
    for(const Merged_content& mc : merged) {
      const double* d = m_measures.cached_error(mc.sums);
      if(d != nullptr && !(*d < m_options.d_max))
        return true;
    }
    return false;
  }

  /// The regions beside flowline `w` grouped as removing it would merge them
  /// (across the edges no other curve uses), computed without editing the network.
  Merged_groups merged_groups(std::size_t w) const
  {
    const Network_curve<PolygonMesh>& c = curve(w);
    const std::size_t id = m_info[w].net;
    const std::size_t n = c.vertices.size();
    // per edge of c: the regions beside it, and whether only c uses it
    struct Side
    {
      std::size_t a, b, edge;
      bool freed;
    };
    std::vector<Side> sides;
    std::vector<std::size_t> regions; // the regions beside c, sorted: union-find over their positions
    sides.reserve(n);
    regions.reserve(2 * n);
    std::size_t last_a = Network::null_region, last_b = Network::null_region; // a run of edges shares its regions
    for(std::size_t i = 0; i + 1 < n + (c.closed ? 1 : 0); ++i) {
      const auto hb = halfedge(c.vertices[i], c.vertices[(i + 1) % n], m_mesh);
      if(!hb.second)
        continue;
      const std::size_t a = m_net.region_of(face(hb.first, m_mesh));
      const std::size_t b = m_net.region_of(face(opposite(hb.first, m_mesh), m_mesh));
      if(a != Network::null_region && a != last_a)
        regions.push_back(a);
      if(b != Network::null_region && b != last_b)
        regions.push_back(b);
      last_a = a;
      last_b = b;
      const edge_descriptor e = edge(hb.first, m_mesh);
      const auto& users = m_net.curves_on_edge(e);
      const bool freed = std::all_of(users.begin(), users.end(), [id](std::size_t u) { return u == id; });
      sides.push_back({a, b, m_ctx.index(e), freed}); // not freed: still a network edge after the removal
    }
    std::sort(regions.begin(), regions.end());
    regions.erase(std::unique(regions.begin(), regions.end()), regions.end());
    auto pos = [&](std::size_t r) {
      return std::size_t(std::lower_bound(regions.begin(), regions.end(), r) - regions.begin());
    };
    Union_find<std::size_t> joined(regions.size()); // regions joined across a freed edge
    auto find = [&](std::size_t x) { return joined.find(x); };
    std::vector<std::array<std::size_t, 3>> freed; // (edge index, position of a region beside it, faces beside it)
    freed.reserve(sides.size());
    for(const Side& sd : sides) {
      if(!sd.freed)
        continue;
      freed.push_back({sd.edge, pos(sd.a != Network::null_region ? sd.a : sd.b),
                       std::size_t(sd.a != Network::null_region) + std::size_t(sd.b != Network::null_region)});
      if(sd.a != Network::null_region && sd.b != Network::null_region)
        joined.unite(pos(sd.a), pos(sd.b));
    }
    std::sort(freed.begin(), freed.end());
    freed.erase(std::unique(freed.begin(), freed.end(), [](const auto& x, const auto& y) { return x[0] == y[0]; }),
                freed.end());
    // one group per union-find root, in the order of their smallest region
    // (sizes counted first, then filled in place: one allocation per list)
    std::vector<std::size_t> group_of(regions.size(), npos), region_count, freed_count;
    for(std::size_t i = 0; i < regions.size(); ++i) {
      const std::size_t root = find(i);
      if(group_of[root] == npos) {
        group_of[root] = region_count.size();
        region_count.push_back(0);
        freed_count.push_back(0);
      }
      ++region_count[group_of[root]];
    }
    for(const auto& fe : freed)
      ++freed_count[group_of[find(fe[1])]];
    Merged_groups out;
    const std::size_t groups = region_count.size();
    out.m_region_begin.resize(groups + 1, 0);
    out.m_edge_begin.resize(groups + 1, 0);
    for(std::size_t g = 0; g < groups; ++g) {
      out.m_region_begin[g + 1] = out.m_region_begin[g] + region_count[g];
      out.m_edge_begin[g + 1] = out.m_edge_begin[g] + freed_count[g];
    }
    out.m_regions.resize(regions.size());
    out.m_edges.resize(freed.size());
    out.m_sides.resize(freed.size());
    std::vector<std::size_t> next_region(out.m_region_begin.begin(), out.m_region_begin.end() - 1);
    std::vector<std::size_t> next_edge(out.m_edge_begin.begin(), out.m_edge_begin.end() - 1);
    for(std::size_t i = 0; i < regions.size(); ++i)
      out.m_regions[next_region[group_of[find(i)]]++] = regions[i];
    for(const auto& fe : freed) {
      const std::size_t k = next_edge[group_of[find(fe[1])]]++;
      out.m_edges[k] = fe[0];
      out.m_sides[k] = fe[2];
    }
    return out;
  }

protected:
  /// The outermost `begin()`: keeps what `prepared_removal()` prepared for the
  /// network as it is (nothing if that is stale) for a rollback, and starts empty.
  void save_prepared_removals()
  {
    if(m_prepared_operation == m_net.operation_count())
      m_saved_prepared = std::move(m_prepared);
    m_prepared.clear();
    m_prepared_operation = npos;
  }

  /// The outermost `rollback()`: the network is exactly as at `begin()`, so
  /// what was prepared for it holds again.
  void restore_prepared_removals()
  {
    m_prepared = std::move(m_saved_prepared);
    m_saved_prepared.clear();
    m_prepared_operation = m_net.operation_count();
  }

  /// The outermost `commit()`: the saved preparations are stale.
  void drop_saved_prepared_removals() { m_saved_prepared.clear(); }

  std::size_t m_dominance_requests = 0; // dominance_error() calls so far (prefetch_costs())
  std::unordered_map<std::size_t, Prepared_removal> m_prepared; // prepared_removal(), by working id
  std::size_t m_prepared_operation = npos;                      // the network operation count it is valid for
  std::unordered_map<std::size_t, Prepared_removal> m_saved_prepared; // m_prepared at the outermost begin(), if valid
};

} // namespace internal
} // namespace FlowRep
} // namespace CGAL

#endif // CGAL_FLOWREP_INTERNAL_OPTIMIZER_REMOVAL_CACHE_H
