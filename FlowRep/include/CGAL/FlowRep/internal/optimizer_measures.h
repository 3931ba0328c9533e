// SPDX-License-Identifier: GPL-3.0-or-later
// Copyright (c) 2026 The FlowRep developers.
#ifndef CGAL_FLOWREP_INTERNAL_OPTIMIZER_MEASURES_H
#define CGAL_FLOWREP_INTERNAL_OPTIMIZER_MEASURES_H

/// \file internal/optimizer_measures.h
/// The measures `internal::Network_optimizer` evaluates on a `Curve_network`: d_c of a
/// region (cached), the restricted d_c of dominance (§5.2.2) and the path part
/// of projectivity (Eq. 5.3–5.5 without endiness). A thin layer over
/// `descriptiveness.h` and `flowline_costs.h`. Not part of the API.

#include <CGAL/FlowRep/Curve_network.h>
#include <CGAL/FlowRep/Mesh_context.h>
#include <CGAL/FlowRep/Network_optimizer_options.h>
#include <CGAL/FlowRep/descriptiveness.h>
#include <CGAL/FlowRep/flowline_costs.h>
#include <CGAL/FlowRep/internal/network_geometry.h>
#include <CGAL/FlowRep/internal/worker_pool.h>

#include <CGAL/assertions.h>

#include <boost/range/iterator_range.hpp>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <map>
#include <memory>
#include <optional>
#include <unordered_map>
#include <unordered_set>
#include <utility>
#include <vector>

namespace CGAL {
namespace FlowRep {
namespace internal {

/// What the optimizer's state reads: the options of stages 8–9 and d_max, whose one
/// home is `Curve_network_options::d_max` (the pipeline hands it over).
struct Optimizer_settings : Network_optimizer_options
{
  double d_max = 20.0; ///< degrees, Eq. 4.1

  Optimizer_settings() = default;
  Optimizer_settings(double dmax, const Network_optimizer_options& options)
      : Network_optimizer_options(options), d_max(dmax)
  {}
};

template <class PolygonMesh, class VertexPointMap, class GeomTraits>
class Optimizer_measures
{
  using GT = boost::graph_traits<PolygonMesh>;

public:
  using Context = Mesh_context<PolygonMesh, VertexPointMap, GeomTraits>;
  using Network = Curve_network<PolygonMesh, VertexPointMap, GeomTraits>;
  using vertex_descriptor = typename GT::vertex_descriptor;
  using halfedge_descriptor = typename GT::halfedge_descriptor;
  using face_descriptor = typename GT::face_descriptor;
  using Path = std::vector<vertex_descriptor>;
  /// A list of indices (region ids, edge indices, counts) in the caller's storage.
  using Index_range = boost::iterator_range<const std::size_t*>;

  /// `Index_range` of the whole of `v`.
  static Index_range index_range(const std::vector<std::size_t>& v) { return Index_range(v.data(), v.data() + v.size()); }

  Optimizer_measures(const Context& ctx, const Network& net, const Optimizer_settings& options)
      : m_ctx(ctx), m_net(net), m_options(options)
  {}

  void set_probes(std::vector<Path> paths, std::vector<bool> closed, std::vector<int> strands)
  {
    std::vector<Network_curve<PolygonMesh>> curves;
    for(std::size_t i = 0; i < paths.size(); ++i) {
      Network_curve<PolygonMesh> c;
      c.kind = Curve_kind::FLOWLINE;
      c.vertices = std::move(paths[i]);
      c.closed = closed[i];
      c.strand = strands[i] < 0 ? std::size_t(-1) : std::size_t(strands[i]);
      curves.push_back(std::move(c));
    }
    m_probes = std::make_unique<Flowline_probes<PolygonMesh>>(m_ctx, curves);
    m_by_stamp.clear();
    m_error_of_id.clear();
    m_by_content.clear();
    m_restricted.clear();
  }

  /// A region's d_c and whether the planarity fallback of §5.1 decided it
  /// (too few interior vertices predicted, or a strip region's planarity).
  struct Region_dc
  {
    double error_deg = 0;
    bool used_fallback = false;
  };

  /// d_c of region `r` (§5.1), cached by (id, stamp) and by content.
  double region_error(std::size_t r)
  {
    ensure_probes();
    const std::size_t stamp = m_net.region_stamp(r);
    if(const std::optional<double> cached = find_by_stamp(m_error_of_id, m_by_stamp, r, stamp))
      return *cached;
    const double d = view_error(Region_view<Network>(m_net, {r}), content_key(r));
    store_by_stamp(m_error_of_id, m_by_stamp, r, stamp, d);
    return d;
  }

  /// Whether the planarity fallback of §5.1 decided the d_c of region `r`.
  bool region_used_fallback(std::size_t r)
  {
    region_error(r);
    const auto it = m_by_content.find(content_key(r));
    return it != m_by_content.end() && it->second.used_fallback;
  }

  /// d_c of the region seen through `view` (§5.1), whose `content_key()` is `ck`; cached by content.
  double view_error(const Region_view<Network>& view, std::uint64_t ck)
  {
    auto jt = m_by_content.find(ck);
    if(jt != m_by_content.end())
      return jt->second.error_deg;
    return m_by_content.emplace(ck, compute_view_error(view)).first->second.error_deg;
  }

  /// The flowlines one dominance test removes (§5.2.2), prepared once for all
  /// the regions their removal merges: paths, a hash of each, a crossing test each.
  class Removed_flowlines
  {
  public:
    Removed_flowlines(const Context& ctx, const std::vector<Network_curve<PolygonMesh>>& removed)
    {
      for(const Network_curve<PolygonMesh>& f : removed) {
        m_hash.push_back(path_key(ctx, f.vertices, f.closed));
        m_tests.emplace_back(ctx, f.vertices, f.closed);
      }
    }

  private:
    friend class Optimizer_measures;
    std::vector<std::uint64_t> m_hash;
    std::vector<Crossing_test<PolygonMesh>> m_tests;
  };

  /// Restricted d_c of region `r` for the removed flowlines `removed` (§5.2.2):
  /// the maximum over them; falls back to the region's d_c when no flowline
  /// crossing them gives a prediction (doc/design_decisions.md, "Network model and
  /// measures").
  double restricted_region_error(std::size_t r, const Removed_flowlines& removed)
  {
    return restricted_view_error([&] { return Region_view<Network>(m_net, {r}); }, content_key(r), removed);
  }

  /// `restricted_region_error()` of the region that removing the flowline of
  /// `removed` (one flowline) would make from `group` (current region ids)
  /// merged across `freed` (the freed edges on its faces, sorted; `sides` as in
  /// `merged_content_key()`), evaluated without editing the network (a
  /// `Region_view`); same value and same cache entry as after the removal.
  /// (Freed edges of other merged regions need not be excluded: a vertex of
  /// this region at one of them lies on a kept curve that separates the two.)
  double merged_restricted_error(Index_range group, Index_range freed, Index_range sides,
                                 const Removed_flowlines& removed)
  {
    return restricted_view_error([&] { return merged_view(group, freed); }, merged_content_key(group, freed, sides),
                                 removed);
  }

  /// One merged region whose `merged_restricted_error()` is asked for
  /// (arguments as there; the lists are the caller's and outlive the request).
  struct Merged_request
  {
    Index_range group, freed, sides;
    const Removed_flowlines* removed;
  };

  /// Computes the `merged_restricted_error()` of the `requests` that are not
  /// cached yet and the `region_error()` of the `regions` not cached yet, on up
  /// to `threads` threads, and caches them: the calls that follow return the
  /// same values as computed one at a time, without computing.
  void prefetch(const std::vector<Merged_request>& requests, const std::vector<std::size_t>& regions,
                unsigned threads)
  {
    ensure_probes();
    struct Job
    {
      Region_view<Network> view;
      std::uint64_t ck = 0, key = 0;
      const Removed_flowlines* removed = nullptr; // null: an ordinary d_c
      double value = 0;
      Region_dc plain;
      bool restricted_found = false;
    };
    std::vector<Job> jobs;
    std::unordered_set<std::uint64_t> queued_plain, queued_restricted; // content keys, restricted keys
    for(std::size_t r : regions) {
      if(find_by_stamp(m_error_of_id, m_by_stamp, r, m_net.region_stamp(r)))
        continue;
      const std::uint64_t ck = content_key(r);
      if(m_by_content.count(ck) || !queued_plain.insert(ck).second)
        continue;
      jobs.push_back(Job{Region_view<Network>(m_net, {r}), ck, 0, nullptr, 0, Region_dc(), false});
    }
    for(const Merged_request& q : requests) {
      const std::uint64_t ck = merged_content_key(q.group, q.freed, q.sides);
      const std::uint64_t key = restricted_key(ck, *q.removed);
      if(m_restricted.count(key) || !queued_restricted.insert(key).second)
        continue;
      jobs.push_back(Job{merged_view(q.group, q.freed), ck, key, q.removed, 0, Region_dc(), false});
    }
    if(jobs.size() < 2 || threads < 2) // not worth a thread
      return;
    m_prefetched += jobs.size();
    if(!m_pool || m_pool_threads != threads) {
      m_pool = std::make_unique<Worker_pool>(threads);
      m_pool_threads = threads;
    }
    m_pool->parallel_for(jobs.size(), [&](std::size_t i) {
      Job& j = jobs[i];
      if(j.removed == nullptr) {
        j.plain = compute_view_error(j.view);
        return;
      }
      j.restricted_found = compute_restricted(j.view, *j.removed, &j.value);
      if(!j.restricted_found && !m_by_content.count(j.ck)) // read only: no thread inserts before the join
        j.plain = compute_view_error(j.view);
    });
    for(Job& j : jobs) {
      if(j.removed == nullptr) {
        m_by_content.emplace(j.ck, j.plain);
        continue;
      }
      if(!j.restricted_found) {
        auto it = m_by_content.find(j.ck);
        j.value = (it != m_by_content.end() ? it->second : m_by_content.emplace(j.ck, j.plain).first->second).error_deg;
      }
      m_restricted.emplace(j.key, j.value);
    }
  }

  /// The sums behind `content_key()`: of the faces, of the network edges on
  /// them (once per face side), and the face count. Additive over regions.
  struct Content_sums
  {
    std::uint64_t faces = 0, edges = 0, count = 0;
    bool operator==(const Content_sums& o) const { return faces == o.faces && edges == o.edges && count == o.count; }
  };

  /// `Content_sums` of the region that merging `group` across `freed` would
  /// make (arguments as in `merged_restricted_error()`), from the cached sums
  /// of the regions of `group`.
  Content_sums merged_content_sums(Index_range group, Index_range freed, Index_range sides)
  {
    Content_sums c;
    for(std::size_t r : group) {
      const Content_sums cr = content_sums(r);
      c.faces += cr.faces;
      c.edges += cr.edges;
      c.count += cr.count;
    }
    for(std::size_t i = 0; i < freed.size(); ++i)
      c.edges -= sides[i] * edge_term(freed[i]);
    return c;
  }

  /// Records `c` as the sums of region `r` at its current stamp: the region a
  /// removal has just made from a merged group, whose `merged_content_sums()`
  /// were taken before the removal. `region_error(r)` then finds the region's
  /// d_c by content without summing over its faces.
  void set_content_sums(std::size_t r, const Content_sums& c)
  {
    const std::pair<std::size_t, std::size_t> sk(r, m_net.region_stamp(r));
    CGAL_assertion_code(m_sums.erase(sk);)
    CGAL_assertion_code(if(r < m_sums_of_id.size()) m_sums_of_id[r] = Stamped<Content_sums>();)
    CGAL_assertion(content_sums(r) == c); // the sums taken from the faces agree
    store_by_stamp(m_sums_of_id, m_sums, r, sk.second, c);
  }

  /// The d_c cached for the region whose `Content_sums` are `c` (e.g. the
  /// `merged_content_sums()` of a removal not made yet), or null.
  const double* cached_error(const Content_sums& c) const
  {
    const auto it = m_by_content.find(finish(c));
    return it == m_by_content.end() ? nullptr : &it->second.error_deg;
  }

  /// Number of d_c computed by `prefetch()` so far.
  std::size_t prefetched() const { return m_prefetched; }

  /// §5.1 fallback: the largest angle between a face normal of region `r` and their mean, degrees.
  double planarity_error(const Region_view<Network>& view) const
  {
    const Vec3 mean = summed_face_normals(m_ctx, view, false);
    if(mean.is_null())
      return 180.0;
    double m = 0;
    view.for_each_face([&](face_descriptor f) {
      const Vec3 n = Vec3::from(m_ctx.face_normal(f));
      if(!n.is_null())
        m = (std::max)(m, angle_deg(n, mean));
    });
    return m;
  }

  /// P(f) + (d_max / G_m) · G(f) of a vertex path (Eq. 5.3–5.5 without endiness,
  /// computed by `planarity_and_geodesicity()` of flowline_costs.h). Cached by
  /// the path: the costs of a flowline's neighbours are re-evaluated after every
  /// edit next to them, and most of those paths have not changed.
  double path_projectivity(const Path& p, bool closed)
  {
    const std::uint64_t key = path_key(m_ctx, p, closed);
    auto it = m_projectivity.find(key);
    if(it != m_projectivity.end())
      return it->second;
    Projectivity_options po;
    po.dmax_deg = m_options.d_max;
    const Planarity_geodesicity pg = planarity_and_geodesicity(m_ctx, p, closed, po);
    const double value = pg.planarity_deg + po.dmax_deg / po.geodesicity_cap_deg * pg.geodesicity_deg; // Eq. 5.5
    m_projectivity.emplace(key, value);
    return value;
  }

  /// Forgets the values that depend on d_max (the projectivity weighs G(f) by
  /// d_max / G_m, Eq. 5.5): called when the hierarchy changes d_max.
  void forget_d_max_dependent_values() { m_projectivity.clear(); }

private:
  void ensure_probes()
  {
    if(!m_probes)
      m_probes = std::make_unique<Flowline_probes<PolygonMesh>>(m_ctx, std::vector<Network_curve<PolygonMesh>>());
  }

  /// The restricted d_c (§5.2.2) of the region seen through `make_view()` (a
  /// `Region_view`, made on a cache miss only), whose `content_key()` is `ck`:
  /// the maximum over the removed flowlines, the region's d_c when none gives
  /// a prediction (doc/design_decisions.md, "Network model and measures"). Cached
  /// by the region's content and the removed paths: a flowline's dominance is
  /// re-evaluated after every change next to it, but most of its merged regions
  /// are the same as last time.
  template <class MakeView>
  double restricted_view_error(const MakeView& make_view, std::uint64_t ck, const Removed_flowlines& removed)
  {
    ensure_probes();
    const std::uint64_t key = restricted_key(ck, removed);
    auto it = m_restricted.find(key);
    if(it != m_restricted.end())
      return it->second;
    const Region_view<Network> view = make_view();
    double d = 0;
    const double out = compute_restricted(view, removed, &d) ? d : view_error(view, ck);
    m_restricted.emplace(key, out);
    return out;
  }

  static std::uint64_t restricted_key(std::uint64_t ck, const Removed_flowlines& removed)
  {
    std::uint64_t key = ck;
    for(std::uint64_t ph : removed.m_hash)
      key = mix(key + ph);
    return key;
  }

  // The uncached computations; they only read, so several threads may run them
  // at once (the d_c engine has per-thread scratch memory).

  /// d_c of the region seen through `view`, with the strip rule.
  Region_dc compute_view_error(const Region_view<Network>& view) const
  {
    const Dc_raw res = compute_descriptiveness_impl(m_net, view, *m_probes, descriptiveness_options(),
                                                    static_cast<const Crossing_test<PolygonMesh>*>(nullptr));
    Region_dc d{res.error_deg, res.used_fallback};
    // A region without interior vertex (a strip one face wide) gets no
    // prediction at all and would count as perfectly described: judge it by
    // the planarity fallback of §5.1 instead (doc/design_decisions.md).
    if(res.has_boundary && res.interior_vertices == 0 && m_options.strip_regions_use_fallback) {
      const double planarity = planarity_error(view);
      if(planarity > d.error_deg)
        d = Region_dc{planarity, true};
    }
    return d;
  }

  /// The maximum restricted d_c over the flowlines of `removed` in `*d`; false
  /// if no run crossing them gives a prediction (then the caller falls back).
  bool compute_restricted(const Region_view<Network>& view, const Removed_flowlines& removed, double* d) const
  {
    bool any = false;
    for(const Crossing_test<PolygonMesh>& crossing : removed.m_tests) {
      const Dc_raw res = compute_descriptiveness_impl(m_net, view, *m_probes, descriptiveness_options(), &crossing,
                                                      Dc_vertex_scope::RUNS_ONLY);
      if(res.predictions > 0) {
        any = true;
        *d = (std::max)(*d, res.error_deg);
      }
    }
    return any;
  }

  Descriptiveness_options descriptiveness_options() const { return Descriptiveness_options(); }

  /// The `Region_view` of `group` merged across `freed` (it copies both lists).
  Region_view<Network> merged_view(Index_range group, Index_range freed) const
  {
    return Region_view<Network>(m_net, std::vector<std::size_t>(group.begin(), group.end()),
                                std::vector<std::size_t>(freed.begin(), freed.end()));
  }

  static std::uint64_t mix(std::uint64_t x)
  {
    x += 0x9e3779b97f4a7c15ULL;
    x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ULL;
    x = (x ^ (x >> 27)) * 0x94d049bb133111ebULL;
    return x ^ (x >> 31);
  }

  /// Hash of a vertex path and its closedness (the key of the caches by path).
  static std::uint64_t path_key(const Context& ctx, const Path& p, bool closed)
  {
    std::uint64_t key = closed ? 0x51ed27u : 0x2545f4u;
    for(vertex_descriptor v : p)
      key = mix(key ^ std::uint64_t(ctx.index(v)));
    return key;
  }

  static std::uint64_t edge_term(std::size_t edge_index) { return mix(edge_index * 7919u + 13u); }
  static std::uint64_t finish(const Content_sums& c) { return mix(c.faces ^ mix(c.edges + c.count)); }

  /// `Content_sums` of region `r`, cached by (id, stamp): the by-id table
  /// first (one array access), then the map of every (id, stamp) seen.
  Content_sums content_sums(std::size_t r)
  {
    const std::size_t stamp = m_net.region_stamp(r);
    if(const std::optional<Content_sums> cached = find_by_stamp(m_sums_of_id, m_sums, r, stamp))
      return *cached;
    Content_sums c;
    const auto& fs = m_net.faces_of_region(r);
    for(face_descriptor f : fs) {
      c.faces += mix(m_ctx.index(f));
      for(halfedge_descriptor hd : CGAL::halfedges_around_face(halfedge(f, m_ctx.mesh()), m_ctx.mesh()))
        if(m_net.is_network_edge(edge(hd, m_ctx.mesh())))
          c.edges += edge_term(m_ctx.index(edge(hd, m_ctx.mesh())));
    }
    c.count = fs.size();
    store_by_stamp(m_sums_of_id, m_sums, r, stamp, c);
    return c;
  }

  /*
    A value cached for a region id at one stamp, the last one looked up or
    computed: the by-id tables in front of the maps by (id, stamp). A lookup in
    a map of a few hundred thousand entries misses the caches; the stamp of
    an id seldom goes back (only by an undo), so the table almost always answers.
  */
  template <class T>
  struct Stamped
  {
    std::size_t stamp = std::size_t(-1); // no stamp: Curve_network stamps count operations
    T value{};
  };

  template <class T>
  static void remember(std::vector<Stamped<T>>& table, std::size_t r, const Stamped<T>& s)
  {
    if(r >= table.size())
      table.resize(r + 1); // (geometric growth of the capacity)
    table[r] = s;
  }

  /// The value cached for region `r` at `stamp` (its current one), if any:
  /// the by-id `table` first, then `map`, the map of every (id, stamp) seen.
  template <class T, class Map>
  static std::optional<T> find_by_stamp(std::vector<Stamped<T>>& table, const Map& map, std::size_t r,
                                        std::size_t stamp)
  {
    if(r < table.size() && table[r].stamp == stamp)
      return table[r].value;
    const auto it = map.find(std::make_pair(r, stamp));
    if(it == map.end())
      return std::nullopt;
    remember(table, r, Stamped<T>{stamp, it->second});
    return it->second;
  }

  /// Caches `value` for region `r` at `stamp` in `map` and in the by-id `table`.
  template <class T, class Map>
  static void store_by_stamp(std::vector<Stamped<T>>& table, Map& map, std::size_t r, std::size_t stamp,
                             const T& value)
  {
    map[std::make_pair(r, stamp)] = value;
    remember(table, r, Stamped<T>{stamp, value});
  }

  /// Order-independent hash of the region's faces and of the network edges on them.
  std::uint64_t content_key(std::size_t r) { return finish(content_sums(r)); }

  /// `content_key()` of the region that merging `group` across the edges
  /// `freed` (no longer network edges; `sides[i]` faces of `group` beside
  /// `freed[i]`) would make: equal to the key of that region once it exists.
  std::uint64_t merged_content_key(Index_range group, Index_range freed, Index_range sides)
  {
    return finish(merged_content_sums(group, freed, sides));
  }

  const Context& m_ctx;
  const Network& m_net;
  const Optimizer_settings& m_options;
  std::unique_ptr<Flowline_probes<PolygonMesh>> m_probes;
  struct Id_stamp_hash
  {
    std::size_t operator()(const std::pair<std::size_t, std::size_t>& k) const
    {
      return std::size_t(mix(std::uint64_t(k.first) * 0x9e3779b97f4a7c15ULL + std::uint64_t(k.second)));
    }
  };
  std::unordered_map<std::pair<std::size_t, std::size_t>, double, Id_stamp_hash> m_by_stamp; // (region, stamp)
  std::unordered_map<std::uint64_t, Region_dc> m_by_content;
  std::unordered_map<std::uint64_t, double> m_restricted;
  std::unordered_map<std::uint64_t, double> m_projectivity; // path hash -> path_projectivity()
  std::unordered_map<std::pair<std::size_t, std::size_t>, Content_sums, Id_stamp_hash> m_sums; // (region, stamp)
  std::vector<Stamped<Content_sums>> m_sums_of_id; // by region id: m_sums' entry at the stamp seen last
  std::vector<Stamped<double>> m_error_of_id;       // by region id: m_by_stamp's entry at the stamp seen last
  std::size_t m_prefetched = 0;
  std::unique_ptr<Worker_pool> m_pool; // prefetch()'s threads, started on its first parallel call
  unsigned m_pool_threads = 0;         // the thread count m_pool was asked for
};

} // namespace internal
} // namespace FlowRep
} // namespace CGAL

#endif // CGAL_FLOWREP_INTERNAL_OPTIMIZER_MEASURES_H
