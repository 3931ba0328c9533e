// SPDX-License-Identifier: GPL-3.0-or-later
// Copyright (c) 2026 The FlowRep developers.
#ifndef CGAL_FLOWREP_INTERNAL_OPTIMIZER_NETWORK_STATE_H
#define CGAL_FLOWREP_INTERNAL_OPTIMIZER_NETWORK_STATE_H

/// \file internal/Optimizer_network_state.h
/// The network editing machinery of `Network_optimizer`: stable working ids over
/// `Curve_network` curve ids, undoable edit transactions, the d_c cache, the
/// shortening rules of §7.1.3 / §7.2.1 / §7.2.3, composite chains (§7.2.2),
/// strand neighbours and parallel pairs (§7.2.3). Not part of the API.

#include <CGAL/FlowRep/Curve_network.h>
#include <CGAL/FlowRep/Mesh_context.h>
#include <CGAL/FlowRep/Network_optimizer_options.h>
#include <CGAL/FlowRep/internal/optimizer_measures.h>

#include <CGAL/assertions.h>
#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/iterator.h>
#include <CGAL/use.h>

#include <algorithm>
#include <array>
#include <tuple>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <map>
#include <memory>
#include <thread>
#include <set>
#include <unordered_map>
#include <utility>
#include <vector>

namespace CGAL {
namespace FlowRep {
namespace internal {

template <class PolygonMesh, class VertexPointMap, class GeomTraits>
class Optimizer_network_state
{
  using GT = boost::graph_traits<PolygonMesh>;

public:
  using Context = Mesh_context<PolygonMesh, VertexPointMap, GeomTraits>;
  using Network = Curve_network<PolygonMesh, VertexPointMap, GeomTraits>;
  using Measures = Optimizer_measures<PolygonMesh, VertexPointMap, GeomTraits>;
  using vertex_descriptor = typename GT::vertex_descriptor;
  using halfedge_descriptor = typename GT::halfedge_descriptor;
  using edge_descriptor = typename GT::edge_descriptor;
  using face_descriptor = typename GT::face_descriptor;
  using Path = std::vector<vertex_descriptor>;
  using Path_measures = Measures;
  static constexpr std::size_t npos = std::size_t(-1);

  struct Candidate
  {
    Path vertices;
    bool closed = false;
    int strand = -1;
  };

  Optimizer_network_state(const Context& ctx, Network& network, const Network_optimizer_options& options)
      : m_ctx(ctx), m_mesh(ctx.mesh()), m_net(network), m_options(options),
        m_h(double(ctx.mean_edge_length())),
        m_edge_candidate(ctx.number_of_edges(), npos),
        m_face_mask(ctx.number_of_faces(), 0),
        m_face_stamp(ctx.number_of_faces(), 0),
        m_faces(ctx.number_of_faces()),
        m_measures(ctx, network, m_options)
  {
    for(face_descriptor f : faces(m_mesh))
      m_faces[ctx.index(f)] = f;
    m_vertices.resize(ctx.number_of_vertices());
    for(vertex_descriptor v : vertices(m_mesh))
      m_vertices[ctx.index(v)] = v;
    // curves already in the network are kept fixed (treated like trims)
    for(std::size_t id : m_net.curve_ids())
      register_existing(id);
  }

  const Network_optimizer_options& options() const { return m_options; }
  const Network& network() const { return m_net; }
  const Context& context() const { return m_ctx; }

  // ------------------------------------------------------------------ input
  template <class Range>
  void add_candidate(const Range& vertices, bool closed, int strand)
  {
    Candidate c;
    c.vertices.assign(vertices.begin(), vertices.end());
    c.closed = closed;
    if(c.closed && c.vertices.size() > 1 && c.vertices.front() == c.vertices.back())
      c.vertices.pop_back();
    c.strand = strand;
    if(c.vertices.size() < (c.closed ? 3u : 2u))
      return;
    m_candidates.push_back(std::move(c));
  }

  void finish_candidates()
  {
    m_candidate_curve.assign(m_candidates.size(), npos);
    m_candidate_tried.assign(m_candidates.size(), 0);
    for(std::size_t c = 0; c < m_candidates.size(); ++c) {
      const Candidate& cand = m_candidates[c];
      for(std::size_t i = 0; i + 1 < cand.vertices.size() + (cand.closed ? 1 : 0); ++i) {
        const auto hb = halfedge(cand.vertices[i], cand.vertices[(i + 1) % cand.vertices.size()], m_mesh);
        if(hb.second)
          m_edge_candidate[m_ctx.index(edge(hb.first, m_mesh))] = c;
      }
    }
    std::vector<Path> probes;
    std::vector<bool> closed;
    std::vector<int> strands;
    for(const Candidate& c : m_candidates) {
      probes.push_back(c.vertices);
      closed.push_back(c.closed);
      strands.push_back(c.strand);
    }
    m_measures.set_probes(std::move(probes), std::move(closed), std::move(strands));
  }

  void add_trim(Path vertices, bool closed)
  {
    if(closed && vertices.size() > 1 && vertices.front() == vertices.back())
      vertices.pop_back();
    if(vertices.size() < (closed ? 3u : 2u))
      return;
    Network_curve<PolygonMesh> c;
    c.kind = Curve_kind::TRIM;
    c.vertices = std::move(vertices);
    c.closed = closed;
    Info info;
    info.fixed = true;
    add_curve(c, info);
  }

  // ------------------------------------------------------------------ curves
  std::size_t number_of_flowlines() const { return flowline_ids().size(); }
  std::size_t number_of_trims() const
  {
    std::size_t n = 0;
    for(std::size_t w = 0; w < m_info.size(); ++w)
      n += (m_info[w].alive && m_info[w].fixed) ? 1 : 0;
    return n;
  }
  std::size_t number_of_regions() const { return m_net.number_of_regions(); }

  /// Working ids of the live optimizable flowlines, increasing.
  std::vector<std::size_t> flowline_ids() const
  {
    std::vector<std::size_t> ids;
    for(std::size_t w = 0; w < m_info.size(); ++w)
      if(m_info[w].alive && !m_info[w].fixed)
        ids.push_back(w);
    return ids;
  }
  bool is_alive_flowline(std::size_t w) const { return w < m_info.size() && m_info[w].alive && !m_info[w].fixed; }
  const Network_curve<PolygonMesh>& curve(std::size_t w) const { return m_net.curve(m_info[w].net); }
  std::size_t network_id(std::size_t w) const { return m_info[w].net; }
  std::size_t working_id(std::size_t net_id) const { return m_working_of_net[net_id]; }
  std::size_t candidate_of(std::size_t w) const { return m_info[w].candidate; }
  const std::vector<Candidate>& candidates() const { return m_candidates; }

  // ------------------------------------------------------------------ regions
  double region_error(std::size_t r) { return m_measures.region_error(r); }

  std::vector<std::size_t> uncovered_regions()
  {
    std::vector<std::size_t> out;
    prefetch_costs({}, m_net.region_ids(), thread_count());
    for(std::size_t r : m_net.region_ids())
      if(!(region_error(r) < m_options.d_max))
        out.push_back(r);
    return out;
  }

  double max_region_error()
  {
    double m = 0;
    for(std::size_t r : m_net.region_ids())
      m = (std::max)(m, region_error(r));
    return m;
  }

  std::size_t region_of_face_index(std::size_t fi) const { return m_net.region_of(m_faces[fi]); }

  std::vector<Optimizer_region_note> regions_above(double limit)
  {
    std::vector<Optimizer_region_note> out;
    for(std::size_t r : m_net.region_ids()) {
      const double e = region_error(r);
      if(e < limit)
        continue;
      Optimizer_region_note n;
      n.representative_face = representative_face(r);
      n.faces = m_net.faces_of_region(r).size();
      n.error = e;
      out.push_back(n);
    }
    return out;
  }

  // ------------------------------------------------------------ transactions
  std::size_t mark() const { return m_log.size(); }

  /// Reverts the edits logged since `mk`: the network by `Curve_network::undo_to(net_mk)`
  /// (exactly, with the same curve and region ids, no flood fill), the working curves from the log.
  void rollback_to(std::size_t mk, std::size_t net_mk)
  {
    m_net.undo_to(net_mk);
    while(m_log.size() > mk) {
      const Op op = std::move(m_log.back());
      m_log.pop_back();
      Info& info = m_info[op.w];
      switch(op.type) {
      case Op::ADD: // the curve is gone again
        info.alive = false;
        if(info.candidate != npos && m_candidate_curve[info.candidate] == op.w)
          m_candidate_curve[info.candidate] = npos;
        break;
      case Op::REMOVE: // back, with its old network id (unless this transaction added it: gone again)
        CGAL_assertion(m_net.has_curve(info.net)
                           ? m_working_of_net[info.net] == op.w
                           : std::any_of(m_log.begin() + std::ptrdiff_t(mk), m_log.end(),
                                         [&op](const Op& o) { return o.type == Op::ADD && o.w == op.w; }));
        info.alive = true;
        if(info.candidate != npos)
          m_candidate_curve[info.candidate] = op.w;
        break;
      case Op::SET: break;
      }
      info.begin = op.info.begin;
      info.end = op.info.end;
      info.keep_first = op.info.keep_first;
      info.keep_last = op.info.keep_last;
    }
  }

  void commit()
  {
    if(m_open.empty())
      return;
    m_open.pop_back();
    m_net_open.pop_back();
    if(m_open.empty()) {
      m_log.clear();
      m_net.end_undo();
      m_saved_prepared.clear();
    }
  }
  void rollback()
  {
    if(m_open.empty())
      return;
    const std::size_t mk = m_open.back(), net_mk = m_net_open.back();
    m_open.pop_back();
    m_net_open.pop_back();
    rollback_to(mk, net_mk);
    if(m_open.empty()) {
      m_log.clear();
      m_net.end_undo();
      // the network is exactly as at begin(): what was prepared for it holds again
      m_prepared = std::move(m_saved_prepared);
      m_saved_prepared.clear();
      m_prepared_operation = m_net.operation_count();
    }
  }
  void begin()
  {
    if(m_open.empty()) { // keep prepared_removal()'s cache for a rollback (an empty one if stale)
      if(m_prepared_operation == m_net.operation_count())
        m_saved_prepared = std::move(m_prepared);
      m_prepared.clear();
      m_prepared_operation = npos;
    }
    m_open.push_back(mark());
    m_net_open.push_back(m_net.begin_undo());
  }

  /// Regions touched by the edits since `mk` (faces beside changed edges).
  std::vector<std::size_t> affected_regions(std::size_t mk) const
  {
    std::set<std::size_t> rs;
    for(std::size_t i = mk; i < m_log.size(); ++i) {
      const Op& op = m_log[i];
      add_path_regions(op.curve.vertices, op.curve.closed, rs);
      if(m_info[op.w].alive) {
        const auto& c = m_net.curve(m_info[op.w].net);
        add_path_regions(c.vertices, c.closed, rs);
      }
    }
    rs.erase(Network::null_region);
    return std::vector<std::size_t>(rs.begin(), rs.end());
  }

  /// `max_error_of()`, the uncached d_c computed on `Network_optimizer_options::threads` threads first.
  double max_error_prefetched(const std::vector<std::size_t>& regions)
  {
    prefetch_costs({}, regions, thread_count());
    return max_error_of(regions);
  }

  /// `Network_optimizer_options::threads`, 0 resolved to the hardware's.
  unsigned thread_count() const
  {
    if(m_options.threads > 0)
      return m_options.threads;
    const unsigned hw = std::thread::hardware_concurrency();
    return hw > 0 ? hw : 2u;
  }

  double max_error_of(const std::vector<std::size_t>& regions)
  {
    double m = 0;
    for(std::size_t r : regions)
      m = (std::max)(m, region_error(r));
    return m;
  }

  // ------------------------------------------------------------ refinement
  /// One refinement round (§7.1.2): returns the number of candidates added.
  std::size_t refine_once(const std::vector<std::size_t>& uncovered)
  {
    std::map<std::size_t, std::pair<std::size_t, std::size_t>> additions; // candidate -> section
    std::vector<Fallback_region> fallback;
    for(std::size_t r : uncovered) {
      set_mask(r, 1);
      classify_region_topology(r);
      std::vector<std::size_t> cands = candidates_in_mask(r);
      std::vector<std::pair<std::size_t, std::pair<std::size_t, std::size_t>>> splitters, crossers;
      for(std::size_t c : cands) {
        Span s = span_in_mask(c, r);
        if(!s.crosses)
          continue;
        (s.splits ? splitters : crossers).push_back({c, {s.first, s.last}});
      }
      // doc/design_decisions.md, "Network optimizer": no splitter -> everything
      // that crosses or cuts a handle (coarse to fine, after the ordinary
      // additions, see add_coarse_to_fine())
      if(splitters.empty() && !crossers.empty() && m_options.coarse_to_fine_fallback) {
        fallback.push_back(Fallback_region{m_net.faces_of_region(r), std::move(crossers)});
        set_mask(r, 0);
        continue;
      }
      const auto& chosen = splitters.empty() ? crossers : splitters;
      for(const auto& cs : chosen) {
        auto it = additions.find(cs.first);
        if(it == additions.end())
          additions.emplace(cs.first, cs.second);
        else {
          it->second.first = (std::min)(it->second.first, cs.second.first);
          it->second.second = (std::max)(it->second.second, cs.second.second);
        }
      }
      set_mask(r, 0);
    }
    std::vector<std::size_t> added;
    for(const auto& a : additions)
      added.push_back(add_refined(a.first, a.second));
    shorten_all_refined(added);
    std::size_t count = added.size();
    for(const Fallback_region& fr : fallback)
      count += add_coarse_to_fine(fr);
    return count;
  }

  // ------------------------------------------------------------ simplification
  /// Removes `members` and fixes the ends they leave; keeps it if every touched
  /// region stays below d_max. Fills `neighbours` with working ids whose cost may change.
  bool try_remove(const std::vector<std::size_t>& members, std::vector<std::size_t>* neighbours)
  {
    const std::vector<Merged_content> merged = merged_contents(members);
    // A removal that fixes no end makes exactly the merged groups: if the d_c of
    // one of them is known (cached by content) to reach d_max, the edit below
    // would read that value and roll back. Same answer without the edit.
    if(known_to_exceed(merged) && removal_fixes_no_end(members.front())) {
      CGAL_assertion_code(const bool predicted = true;)
      CGAL_assertion_code(const bool removed = remove_and_check(members, merged, neighbours, &predicted);)
      CGAL_assertion(!removed);
      return false;
    }
    // (debug builds check the prediction on every removal of one flowline)
    const bool* predicted = nullptr;
    CGAL_assertion_code(const bool prediction = !merged.empty() && removal_fixes_no_end(members.front());)
    CGAL_assertion_code(if(!merged.empty()) predicted = &prediction;)
    return remove_and_check(members, merged, neighbours, predicted);
  }

  /// D(f) of §5.2.2 for the union of `members`: a single flowline by a virtual
  /// merge (`single_dominance_error()`), a composite by removing it tentatively.
  double dominance_error(const std::vector<std::size_t>& members)
  {
    ++m_dominance_requests;
    if(members.size() == 1 && m_info[members[0]].alive)
      return single_dominance_error(members[0]);
    return removal_dominance_error(members);
  }

  /// D(f) of §5.2.2 for the union of `members` by removing them tentatively
  /// (and rolling back): the reference `single_dominance_error()` must match.
  double removal_dominance_error(const std::vector<std::size_t>& members)
  {
    begin();
    const std::size_t mk = m_open.back();
    std::vector<Network_curve<PolygonMesh>> removed;
    for(std::size_t w : members)
      if(m_info[w].alive) {
        removed.push_back(curve(w));
        erase_curve(w);
      }
    double d = 0;
    const typename Measures::Removed_flowlines prepared(m_ctx, removed);
    for(std::size_t r : affected_regions(mk))
      d = (std::max)(d, m_measures.restricted_region_error(r, prepared));
    rollback();
    return d;
  }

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
    friend class Optimizer_network_state;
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

  /// `true` if erasing alive flowline `w` leaves nothing for `fix_bad_ends()` to
  /// do: no vertex of `w` where the network valence becomes 1 or 2 and an open
  /// flowline that is not fixed ends (its first pass, evaluated before the edit).
  bool removal_fixes_no_end(std::size_t w) const
  {
    const std::size_t net = m_info[w].net;
    for(vertex_descriptor v : curve(w).vertices) {
      std::size_t valence = 0; // network edges at v that another curve keeps
      for(halfedge_descriptor h : CGAL::halfedges_around_target(v, m_mesh)) {
        const std::vector<std::size_t>& on = m_net.curves_on_edge(edge(h, m_mesh));
        valence += std::any_of(on.begin(), on.end(), [net](std::size_t id) { return id != net; }) ? 1 : 0;
      }
      if(valence == 0 || valence >= 3)
        continue;
      if(!flowline_ends_at(v, net).empty())
        return false;
    }
    return true;
  }

  /// The ends at `v` of open flowlines that are not fixed (working id, 0 = first
  /// vertex, 1 = last), ignoring network curve `skip`: what `fix_bad_ends()` fixes.
  std::vector<std::pair<std::size_t, int>> flowline_ends_at(vertex_descriptor v, std::size_t skip = npos) const
  {
    std::vector<std::pair<std::size_t, int>> ends;
    for(const auto& vi : m_net.visits(v)) {
      const std::size_t w = m_working_of_net[vi.curve];
      const auto& c = m_net.curve(vi.curve);
      if(vi.curve == skip || c.closed || m_info[w].fixed)
        continue;
      if(vi.position == 0)
        ends.push_back({w, 0});
      if(vi.position + 1 == c.vertices.size())
        ends.push_back({w, 1});
    }
    return ends;
  }

  /// `try_remove()` by editing: removes, fixes the ends, checks d_max, commits
  /// or rolls back. `fixes_no_end` (may be null): what `removal_fixes_no_end()`
  /// predicted for this removal, checked against the edit.
  bool remove_and_check(const std::vector<std::size_t>& members, const std::vector<Merged_content>& merged,
                        std::vector<std::size_t>* neighbours, const bool* fixes_no_end)
  {
    CGAL_USE(fixes_no_end);
    begin();
    const std::size_t mk = m_open.back();
    for(std::size_t w : members)
      if(m_info[w].alive)
        erase_curve(w);
    if(!fix_bad_ends(mk)) {
      CGAL_assertion(fixes_no_end == nullptr || !*fixes_no_end);
      rollback();
      return false;
    }
    CGAL_assertion(fixes_no_end == nullptr || *fixes_no_end == (m_log.size() == mk + 1));
    if(m_log.size() == mk + 1) // the removal alone: its new regions are the merged groups
      for(const Merged_content& mc : merged)
        m_measures.set_content_sums(m_net.region_of(mc.face), mc.sums);
    const std::vector<std::size_t> regions = affected_regions(mk);
    if(!(max_error_prefetched(regions) < m_options.d_max)) {
      rollback();
      return false;
    }
    if(neighbours != nullptr) {
      *neighbours = curves_bounding(regions);
      for(std::size_t i = mk; i < m_log.size(); ++i)
        neighbours->push_back(m_log[i].w);
    }
    commit();
    return true;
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
    std::vector<std::size_t> parent(regions.size());
    for(std::size_t i = 0; i < parent.size(); ++i)
      parent[i] = i;
    auto find = [&](std::size_t x) {
      while(parent[x] != x)
        x = parent[x] = parent[parent[x]];
      return x;
    };
    std::vector<std::array<std::size_t, 3>> freed; // (edge index, position of a region beside it, faces beside it)
    freed.reserve(sides.size());
    for(const Side& sd : sides) {
      if(!sd.freed)
        continue;
      freed.push_back({sd.edge, pos(sd.a != Network::null_region ? sd.a : sd.b),
                       std::size_t(sd.a != Network::null_region) + std::size_t(sd.b != Network::null_region)});
      if(sd.a != Network::null_region && sd.b != Network::null_region)
        parent[find(pos(sd.a))] = find(pos(sd.b));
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

  // ------------------------------------------------------------ composites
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

  // ------------------------------------------------------------ local optimisation
  /// The immediate left and right neighbours of `w` in its strand (§7.2.3):
  /// candidates across quads from its edges, not in the network.
  std::vector<std::size_t> strand_neighbours(std::size_t w) const
  {
    const auto& c = curve(w);
    std::map<std::size_t, std::size_t> count[2];
    const std::size_t n = c.vertices.size();
    for(std::size_t i = 0; i + 1 < n + (c.closed ? 1 : 0); ++i) {
      const auto hb = halfedge(c.vertices[i], c.vertices[(i + 1) % n], m_mesh);
      if(!hb.second)
        continue;
      const halfedge_descriptor hs[2] = {hb.first, opposite(hb.first, m_mesh)};
      for(int side = 0; side < 2; ++side) {
        const halfedge_descriptor h = hs[side];
        if(is_border(h, m_mesh) || CGAL::halfedges_around_face(h, m_mesh).size() != 4)
          continue;
        const std::size_t o = m_edge_candidate[m_ctx.index(edge(next(next(h, m_mesh), m_mesh), m_mesh))];
        if(o == npos || o == m_info[w].candidate || m_candidate_curve[o] != npos)
          continue;
        if(int(c.strand) != m_candidates[o].strand && c.strand != std::size_t(-1))
          continue;
        ++count[side][o];
      }
    }
    std::vector<std::size_t> out;
    for(int side = 0; side < 2; ++side) {
      std::size_t best = npos, bc = 0;
      for(const auto& kv : count[side])
        if(kv.second > bc) {
          bc = kv.second;
          best = kv.first;
        }
      if(best != npos && std::find(out.begin(), out.end(), best) == out.end())
        out.push_back(best);
    }
    return out;
  }

  /// Opens a transaction replacing `w` by candidate `cand`; true (transaction left
  /// open: commit() or rollback()) if the result keeps d_max and has no bad end.
  bool begin_swap(std::size_t w, std::size_t cand, std::size_t* added)
  {
    begin();
    const std::size_t mk = m_open.back();
    const Candidate& cd = m_candidates[cand];
    // protected section: the part of `cand` beside `w`
    std::set<std::size_t> wv;
    for(vertex_descriptor v : curve(w).vertices)
      wv.insert(m_ctx.index(v));
    std::size_t lo = npos, hi = 0;
    for(std::size_t i = 0; i < cd.vertices.size(); ++i)
      for(halfedge_descriptor h : CGAL::halfedges_around_target(cd.vertices[i], m_mesh))
        if(wv.count(m_ctx.index(source(h, m_mesh)))) {
          lo = (std::min)(lo, i);
          hi = (std::max)(hi, i);
        }
    if(lo == npos || lo == hi || uses_network_edge(cd, w)) {
      rollback();
      return false;
    }
    erase_curve(w);
    const std::size_t nw = add_candidate(cand, {lo, hi}); // a swap does not mark `cand` tried
    if(!cd.closed)
      for(int pass = 0; pass < 4 && shorten_refined(nw); ++pass) {
      }
    if(!fix_bad_ends(mk) || !m_info[nw].alive || !(max_error_prefetched(affected_regions(mk)) < m_options.d_max)) {
      rollback();
      return false;
    }
    *added = nw;
    return true;
  }

  /// Working ids of the optimizable flowlines whose cost the edits of the open
  /// transaction(s) may change: those bounding a touched region (in the current
  /// network) and those edited (added, removed, re-pathed). A flowline bounding a
  /// touched region before the edits and still alive bounds one after them too
  /// (its faces stay connected to a face beside a changed edge), so the set is
  /// complete for both networks (Eq. 4.1 delta of a swap, §7.2.3).
  std::vector<std::size_t> flowlines_affected_by_open_edits() const
  {
    const std::size_t mk = m_open.empty() ? m_log.size() : m_open.front();
    std::set<std::size_t> ws;
    for(std::size_t w : curves_bounding(affected_regions(mk)))
      if(w < m_info.size() && !m_info[w].fixed)
        ws.insert(w);
    for(std::size_t i = mk; i < m_log.size(); ++i)
      if(!m_info[m_log[i].w].fixed)
        ws.insert(m_log[i].w);
    return std::vector<std::size_t>(ws.begin(), ws.end());
  }

  // ------------------------------------------------------------ parallel pairs
  std::vector<std::pair<std::size_t, std::size_t>> parallel_pairs() const
  {
    const double d = m_options.parallel_pair_distance * m_h;
    const double d2 = d * d;
    std::vector<std::size_t> ids = flowline_ids();
    std::vector<std::array<double, 6>> box;
    for(std::size_t w : ids) {
      std::array<double, 6> b = {1e300, 1e300, 1e300, -1e300, -1e300, -1e300};
      for(vertex_descriptor v : curve(w).vertices) {
        const auto p = m_ctx.point(v);
        for(int k = 0; k < 3; ++k) {
          b[k] = (std::min)(b[k], CGAL::to_double(p[k]) - d);
          b[k + 3] = (std::max)(b[k + 3], CGAL::to_double(p[k]) + d);
        }
      }
      box.push_back(b);
    }
    std::vector<std::pair<std::size_t, std::size_t>> out;
    for(std::size_t a = 0; a < ids.size(); ++a)
      for(std::size_t b = a + 1; b < ids.size(); ++b) {
        bool overlap = true;
        for(int k = 0; k < 3; ++k)
          overlap = overlap && box[a][k] <= box[b][k + 3] && box[b][k] <= box[a][k + 3];
        if(!overlap)
          continue;
        const Path& pa = curve(ids[a]).vertices;
        const Path& pb = curve(ids[b]).vertices;
        const Path& s = pa.size() <= pb.size() ? pa : pb;
        const Path& l = pa.size() <= pb.size() ? pb : pa;
        std::size_t close = 0;
        for(vertex_descriptor v : s) {
          double best = 1e300;
          for(vertex_descriptor u : l)
            best = (std::min)(best, squared_distance(v, u));
          close += (best <= d2 && best > 0) ? 1 : 0;
        }
        if(2 * close >= s.size())
          out.emplace_back(ids[a], ids[b]);
      }
    return out;
  }

  /// Error before / after removing `w` (with end fixing), without keeping the
  /// removal. False if the removal leaves an end that shortening cannot fix
  /// (`open_cleanup_removal()`).
  bool evaluate_removal(std::size_t w, double* before, double* after)
  {
    *before = max_error_of(regions_beside(w));
    const std::size_t mk = mark();
    const bool ok = open_cleanup_removal(w);
    *after = ok ? max_error_of(affected_regions(mk)) : 0;
    rollback();
    return ok;
  }

  /// Removes `w` if the max error of the touched regions stays below `factor` × before
  /// (or below d_max) and no unfixable end is left.
  bool remove_relaxed(std::size_t w, double factor, std::vector<std::size_t>* faces_out)
  {
    const double before = max_error_of(regions_beside(w));
    const std::size_t mk = mark();
    if(!open_cleanup_removal(w)) {
      rollback();
      return false;
    }
    const std::vector<std::size_t> regions = affected_regions(mk);
    const double after = max_error_of(regions);
    // below d_max, or a rise by less than `factor` that stays below factor × d_max
    // (regions already at d_max before, e.g. left uncovered, must not grow further)
    const bool ok = after < m_options.d_max || (after < factor * before && after < factor * m_options.d_max);
    if(!ok) {
      rollback();
      return false;
    }
    for(std::size_t r : regions)
      faces_out->push_back(representative_face(r));
    commit();
    return true;
  }

  // ------------------------------------------------------------ final shortening
  /// §7.2.3: bad ends to the nearest intersection; flowline–flowline T ends back to
  /// the nearest trim crossing; each only if d_max still holds. Returns moves made.
  std::size_t shorten_ends_toward_trims()
  {
    std::size_t moves = 0;
    for(std::size_t w : flowline_ids())
      for(int side = 0; side < 2; ++side) {
        if(!m_info[w].alive || curve(w).closed)
          break;
        const Path& p = curve(w).vertices;
        const std::size_t n = p.size();
        const vertex_descriptor v = side == 0 ? p.front() : p.back();
        if(m_net.trim_passes_through(v))
          continue;
        // nearest trim crossing from this end, inward
        std::size_t cut = npos;
        for(std::size_t k = 1; k + 1 < n; ++k) {
          const std::size_t i = side == 0 ? k : n - 1 - k;
          if(m_net.trim_passes_through(p[i])) {
            cut = i;
            break;
          }
        }
        const bool bad = m_net.network_valence(v) <= 2;
        if(cut == npos && !bad)
          continue;
        begin();
        const std::size_t mk = m_open.back();
        if(cut != npos) {
          Path q = side == 0 ? Path(p.begin() + std::ptrdiff_t(cut), p.end())
                             : Path(p.begin(), p.begin() + std::ptrdiff_t(cut) + 1);
          set_path(w, q, false);
        } else {
          shorten_to_intersection(w, side); // a valence 1 / 2 end left over
        }
        if(!fix_bad_ends(mk) || !(max_error_of(affected_regions(mk)) < m_options.d_max)) {
          rollback();
          continue;
        }
        const bool changed = m_log.size() > mk;
        commit();
        moves += changed ? 1 : 0;
      }
    return moves;
  }

private:
  struct Info
  {
    bool alive = false;
    bool fixed = false;                 // trim or pre-existing curve: never edited
    std::size_t net = npos;             // current Curve_network id
    std::size_t candidate = npos;       // source candidate flowline
    std::size_t begin = 0, end = 0;     // current range in the candidate's vertices (open)
    std::size_t keep_first = 0, keep_last = 0; // §7.1.3 protected (spanning) section
    bool interior_end[2] = {false, false};     // §7.2.2 end interior to a composite
  };
  struct Op
  {
    enum Type { ADD, REMOVE, SET } type;
    std::size_t w;
    Network_curve<PolygonMesh> curve; // REMOVE: the removed curve; SET: the old path
    Info info;
  };
  struct Chain
  {
    std::vector<std::size_t> members;
    std::vector<bool> reversed;
    bool closed = false;
  };
  struct Fallback_region
  {
    std::vector<face_descriptor> faces; // the region's faces when it was found uncovered
    std::vector<std::pair<std::size_t, std::pair<std::size_t, std::size_t>>> crossers; // candidate, section
  };
  struct Span
  {
    bool crosses = false; // has a boundary-to-boundary run (or a closed run) in the region
    bool splits = false;  // its runs split the region (§7.1.2)
    std::size_t first = 0, last = 0;
  };

  // --------------------------------------------------------- raw curve edits
  void register_existing(std::size_t id)
  {
    Info info;
    info.alive = true;
    info.fixed = true;
    info.net = id;
    m_info.push_back(info);
    set_working(id, m_info.size() - 1);
  }

  void set_working(std::size_t net, std::size_t w)
  {
    if(m_working_of_net.size() <= net)
      m_working_of_net.resize(net + 1, npos);
    m_working_of_net[net] = w;
  }

  std::size_t add_curve(const Network_curve<PolygonMesh>& c, Info info)
  {
    info.alive = true;
    info.net = m_net.add_curve(c);
    m_info.push_back(info);
    const std::size_t w = m_info.size() - 1;
    set_working(info.net, w);
    if(info.candidate != npos)
      m_candidate_curve[info.candidate] = w;
    log(Op{Op::ADD, w, Network_curve<PolygonMesh>(), info});
    return w;
  }

  void erase_curve(std::size_t w)
  {
    Info& info = m_info[w];
    Network_curve<PolygonMesh> old = m_net.curve(info.net);
    m_net.remove_curve(info.net);
    info.alive = false;
    if(info.candidate != npos && m_candidate_curve[info.candidate] == w)
      m_candidate_curve[info.candidate] = npos;
    log(Op{Op::REMOVE, w, std::move(old), info});
  }

  void set_path(std::size_t w, const Path& p, bool closed)
  {
    Info& info = m_info[w];
    Network_curve<PolygonMesh> old = m_net.curve(info.net);
    const Info old_info = info;
    // keep the candidate range in sync (open curves cut from their candidate)
    if(info.candidate != npos && !closed && !old.closed && !p.empty()) {
      const Path& cv = m_candidates[info.candidate].vertices;
      for(std::size_t i = info.begin; i <= info.end && i < cv.size(); ++i)
        if(cv[i] == p.front() && i + p.size() - 1 <= info.end && cv[i + p.size() - 1] == p.back()) {
          const std::size_t b = i, e = i + p.size() - 1;
          info.begin = b;
          info.end = e;
          break;
        }
    }
    m_net.set_curve_vertices(info.net, p, closed);
    log(Op{Op::SET, w, std::move(old), old_info});
  }

  void log(Op op)
  {
    if(!m_open.empty())
      m_log.push_back(std::move(op));
  }

  // --------------------------------------------------------- shortening
  /// §7.1.3 for a freshly added open flowline: each excess end is cut back to
  /// the trim crossing nearest its current end, else kept if it ends on a
  /// curve, else cut to the nearest curve crossing; never into the spanning section.
  bool shorten_refined(std::size_t w)
  {
    Info& info = m_info[w];
    if(info.candidate == npos)
      return false;
    const Path& cv = m_candidates[info.candidate].vertices;
    const std::size_t b = cut_index(w, info.begin, info.keep_first, +1);
    const std::size_t e = cut_index(w, info.end, info.keep_last, -1);
    if(b == info.begin && e == info.end)
      return false;
    if(e <= b)
      return false;
    set_path(w, Path(cv.begin() + std::ptrdiff_t(b), cv.begin() + std::ptrdiff_t(e) + 1), false);
    m_info[w].begin = b;
    m_info[w].end = e;
    return true;
  }

  std::size_t cut_index(std::size_t w, std::size_t from, std::size_t keep, int dir) const
  {
    const Path& cv = m_candidates[m_info[w].candidate].vertices;
    if((dir > 0 && from >= keep) || (dir < 0 && from <= keep))
      return from;
    for(std::size_t i = from;; i = std::size_t(std::ptrdiff_t(i) + dir)) {
      if(trim_at(cv[i], w))
        return i;
      if(i == keep)
        break;
    }
    if(on_other_curve(cv[from], w))
      return from;
    for(std::size_t i = from;; i = std::size_t(std::ptrdiff_t(i) + dir)) {
      if(on_other_curve(cv[i], w))
        return i;
      if(i == keep)
        break;
    }
    return keep;
  }

  bool trim_at(vertex_descriptor v, std::size_t w) const
  {
    for(const auto& vi : m_net.visits(v))
      if(m_working_of_net[vi.curve] != w && m_net.curve(vi.curve).kind == Curve_kind::TRIM)
        return true;
    return false;
  }

  bool on_other_curve(vertex_descriptor v, std::size_t w) const
  {
    for(const auto& vi : m_net.visits(v))
      if(m_working_of_net[vi.curve] != w)
        return true;
    return false;
  }

  /// §7.2.3 parallel-pair clean-up: opens a transaction removing `w` with end
  /// fixing (commit() or rollback() it). False if that leaves a valence 1 / 2 end
  /// that shortening cannot fix: a bad end left after fixing, an end of a fixed
  /// curve (trim) that the removal turns into a valence 1 / 2 joint, or a flowline
  /// that the fixing would delete whole (no intersection left to shorten it back
  /// to: the clean-up removes one flowline of a pair, never a cascade).
  bool open_cleanup_removal(std::size_t w)
  {
    begin();
    const std::size_t mk = m_open.back();
    std::vector<std::pair<vertex_descriptor, std::size_t>> valence;
    for(vertex_descriptor v : curve(w).vertices)
      valence.push_back({v, m_net.network_valence(v)});
    erase_curve(w);
    const std::size_t deleted = m_deleted_by_shortening;
    if(!fix_bad_ends(mk) || m_deleted_by_shortening != deleted)
      return false;
    for(const auto& vv : valence) {
      const std::size_t now = m_net.network_valence(vv.first);
      if(now == 0 || now >= 3 || vv.second <= 2)
        continue;
      for(const auto& vi : m_net.visits(vv.first)) {
        const auto& c = m_net.curve(vi.curve);
        if(m_info[m_working_of_net[vi.curve]].fixed && !c.closed &&
           (vi.position == 0 || vi.position + 1 == c.vertices.size()))
          return false; // a trim end now at a valence 1 / 2 joint
      }
    }
    return true;
  }

  /// §7.2.1: after edits since `mk`, shorten every flowline end at a valence 1 or 2
  /// joint back to its nearest network intersection (joining two compatible ends
  /// at a valence-2 joint into one curve instead). False if a bad end remains.
  bool fix_bad_ends(std::size_t mk)
  {
    const std::size_t cap = 4 * (m_info.size() + 4);
    for(std::size_t it = 0; it < cap; ++it) {
      // vertices touched since mk
      std::set<vertex_descriptor> touched;
      for(std::size_t i = mk; i < m_log.size(); ++i) {
        for(vertex_descriptor v : m_log[i].curve.vertices)
          touched.insert(v);
        if(m_info[m_log[i].w].alive) {
          const auto& c = curve(m_log[i].w);
          if(!c.closed && !c.vertices.empty()) {
            touched.insert(c.vertices.front());
            touched.insert(c.vertices.back());
          }
        }
      }
      bool changed = false, bad = false;
      for(vertex_descriptor v : touched) {
        const std::size_t val = m_net.network_valence(v);
        if(val == 0 || val >= 3)
          continue;
        const std::vector<std::pair<std::size_t, int>> ends = flowline_ends_at(v);
        if(ends.empty())
          continue; // only trims here: not ours to fix
        if(val == 2 && ends.size() == 2 && try_join(ends[0], ends[1])) {
          changed = true;
          break;
        }
        if(!shorten_to_intersection(ends[0].first, ends[0].second))
          bad = true;
        changed = true;
        break;
      }
      if(!changed)
        return !bad;
    }
    return false;
  }

  /// Cuts end `side` of `w` back to its nearest vertex on another curve (or
  /// removes `w` if it has none). Always changes the network.
  bool shorten_to_intersection(std::size_t w, int side)
  {
    const Path p = curve(w).vertices;
    const std::size_t n = p.size();
    for(std::size_t k = 1; k < n; ++k) {
      const std::size_t i = side == 0 ? k : n - 1 - k;
      if(on_other_curve(p[i], w)) {
        if(k + 1 == n) // the whole curve lies between two intersections? keep >= 1 edge
          break;
        Path q = side == 0 ? Path(p.begin() + std::ptrdiff_t(i), p.end())
                           : Path(p.begin(), p.begin() + std::ptrdiff_t(i) + 1);
        set_path(w, q, false);
        return true;
      }
    }
    erase_curve(w);
    ++m_deleted_by_shortening;
    return true;
  }

  /// Joins two flowline ends meeting at a valence-2 joint when their tangents are compatible.
  bool try_join(std::pair<std::size_t, int> a, std::pair<std::size_t, int> b)
  {
    const double min_cos = std::cos(m_options.composite_min_angle * 3.14159265358979323846 / 180.0);
    if(!(cosine(end_tangent(a.first, a.second), end_tangent(b.first, b.second)) < min_cos))
      return false;
    if(a.first == b.first) { // both ends of one curve: close it
      Path p = curve(a.first).vertices;
      if(p.size() < 4)
        return false;
      p.pop_back();
      set_path(a.first, p, true);
      return true;
    }
    Path pa = curve(a.first).vertices, pb = curve(b.first).vertices;
    if(a.second == 0)
      std::reverse(pa.begin(), pa.end()); // pa now ends at the joint
    if(b.second == 1)
      std::reverse(pb.begin(), pb.end()); // pb now starts at the joint
    pa.insert(pa.end(), pb.begin() + 1, pb.end());
    erase_curve(b.first);
    m_info[a.first].candidate = m_info[a.first].candidate; // keeps its own candidate
    set_path(a.first, pa, false);
    return true;
  }

  /// `true` if candidate `cd` uses an edge of a network curve other than `w`.
  bool uses_network_edge(const Candidate& cd, std::size_t w) const
  {
    const std::size_t n = cd.vertices.size();
    for(std::size_t i = 0; i + 1 < n + (cd.closed ? 1 : 0); ++i) {
      const auto hb = halfedge(cd.vertices[i], cd.vertices[(i + 1) % n], m_mesh);
      if(!hb.second)
        continue;
      for(std::size_t id : m_net.curves_on_edge(edge(hb.first, m_mesh)))
        if(m_working_of_net[id] != w)
          return true;
    }
    return false;
  }

  // --------------------------------------------------------- refinement helpers
  void set_mask(std::size_t r, char value)
  {
    for(face_descriptor f : m_net.faces_of_region(r))
      m_face_mask[m_ctx.index(f)] = value;
    m_topology_region = npos; // classify_region_topology() again for the new mask
  }

  bool in_mask(face_descriptor f) const { return f != GT::null_face() && m_face_mask[m_ctx.index(f)] != 0; }

  std::vector<std::size_t> candidates_in_mask(std::size_t r) const
  {
    std::set<std::size_t> cs;
    for(face_descriptor f : m_net.faces_of_region(r))
      for(halfedge_descriptor h : CGAL::halfedges_around_face(halfedge(f, m_mesh), m_mesh)) {
        const std::size_t c = m_edge_candidate[m_ctx.index(edge(h, m_mesh))];
        if(c != npos && !m_candidate_tried[c])
          cs.insert(c);
      }
    return std::vector<std::size_t>(cs.begin(), cs.end());
  }

  /// The topology of the masked region `r` when it is simple enough for
  /// span_in_mask() to decide "splits" without a flood fill: the surface S of
  /// its faces glued across the edges that are neither network nor mesh-border
  /// edges (cut open along the network, so a vertex where the network pinches
  /// the region counts once per fan of faces around it) has Euler
  /// characteristic χ = V - E + F = 2 - 2g - b. χ = 2: a closed sphere, where a
  /// simple closed loop splits (Jordan curve theorem); χ = 1: a disk, where a
  /// simple path of interior edges from boundary to boundary splits as well.
  /// Sets `m_region_topology`.
  void classify_region_topology(std::size_t r)
  {
    m_topology_region = r;
    m_region_topology = Region_topology::OTHER;
    const auto& fs = m_net.faces_of_region(r);
    if(fs.empty())
      return;
    auto glued = [&](halfedge_descriptor h) { // faces on both sides of h belong to S and meet there
      return !m_net.is_network_edge(edge(h, m_mesh)) && in_mask(face(opposite(h, m_mesh), m_mesh));
    };
    // E: an edge inside S once, a boundary side of S once per side; V: per
    // vertex, one per corner that starts a fan (its incoming edge not glued),
    // or 1 if its faces close up around it
    long glued_sides = 0, cut_sides = 0, fan_starts = 0, closed_vertices = 0;
    ++m_stamp;
    if(m_vertex_stamp.size() != m_ctx.number_of_vertices())
      m_vertex_stamp.assign(m_ctx.number_of_vertices(), 0);
    for(face_descriptor f : fs)
      for(halfedge_descriptor h : CGAL::halfedges_around_face(halfedge(f, m_mesh), m_mesh)) {
        if(glued(h))
          ++glued_sides;
        else {
          ++cut_sides;
          ++fan_starts; // the corner of f at target(h) starts a fan
        }
        std::size_t& st = m_vertex_stamp[m_ctx.index(target(h, m_mesh))];
        if(st != m_stamp) {
          st = m_stamp;
          closed_vertices += is_closed_fan(target(h, m_mesh)) ? 1 : 0;
        }
      }
    const long chi = (fan_starts + closed_vertices) - (glued_sides / 2 + cut_sides) + long(fs.size());
    if(chi == 2)
      m_region_topology = Region_topology::SPHERE;
    else if(chi == 1)
      m_region_topology = Region_topology::DISK;
    else if(cut_sides == 0 && chi <= 0 && 2 - chi <= 64 && build_homology_test(r, std::size_t(2 - chi)))
      m_region_topology = Region_topology::CLOSED; // genus (2 - chi) / 2 >= 1, no boundary
  }

  /*
    Z/2 homology of the closed masked region `r` (no boundary, genus g >= 1,
    `generators` = 2g expected; false if the decomposition finds otherwise) by
    a tree-cotree decomposition: a spanning tree C of the dual graph, a spanning
    tree T of the edges not in C; the 2g edges in neither each close one dual
    cycle (the edge and the path between its two faces in C). A simple closed
    loop L splits the region iff L = ∂X for a set of faces X, iff L crosses
    every one of these dual cycles an even number of times (the conditions on
    the edges of C hold by construction, those on T follow from the vertex
    stars). Edge i of `m_homology_mask` has bit k set when it is on dual cycle k.
  */
  bool build_homology_test(std::size_t r, std::size_t generators)
  {
    m_homology_mask.clear();
    const auto& fs = m_net.faces_of_region(r);
    const std::size_t nf = m_ctx.number_of_faces(), ne = m_ctx.number_of_edges(), nv = m_ctx.number_of_vertices();
    // C: breadth-first over the faces; parent halfedge (in the child face) and depth
    std::vector<halfedge_descriptor> up(nf, GT::null_halfedge());
    std::vector<std::size_t> depth(nf, npos);
    std::vector<char> in_cotree(ne, 0);
    std::vector<face_descriptor> queue(1, fs.front());
    depth[m_ctx.index(fs.front())] = 0;
    for(std::size_t q = 0; q < queue.size(); ++q)
      for(halfedge_descriptor h : CGAL::halfedges_around_face(halfedge(queue[q], m_mesh), m_mesh)) {
        const face_descriptor o = face(opposite(h, m_mesh), m_mesh);
        if(depth[m_ctx.index(o)] != npos)
          continue;
        depth[m_ctx.index(o)] = depth[m_ctx.index(queue[q])] + 1;
        up[m_ctx.index(o)] = opposite(h, m_mesh);
        in_cotree[m_ctx.index(edge(h, m_mesh))] = 1;
        queue.push_back(o);
      }
    if(queue.size() != fs.size())
      return false;
    // T: breadth-first over the vertices through edges not in C
    std::vector<char> seen(nv, 0), in_tree(ne, 0);
    std::vector<vertex_descriptor> vq(1, target(halfedge(fs.front(), m_mesh), m_mesh));
    seen[m_ctx.index(vq.front())] = 1;
    for(std::size_t q = 0; q < vq.size(); ++q)
      for(halfedge_descriptor h : CGAL::halfedges_around_target(vq[q], m_mesh)) {
        const std::size_t e = m_ctx.index(edge(h, m_mesh));
        const vertex_descriptor u = source(h, m_mesh);
        if(in_cotree[e] || seen[m_ctx.index(u)])
          continue;
        seen[m_ctx.index(u)] = 1;
        in_tree[e] = 1;
        vq.push_back(u);
      }
    // the leftover edges (each met from both its faces) and their dual cycles
    std::vector<char> left_over(ne, 0);
    std::size_t k = 0;
    for(face_descriptor f : fs)
      for(halfedge_descriptor h : CGAL::halfedges_around_face(halfedge(f, m_mesh), m_mesh)) {
        const std::size_t e = m_ctx.index(edge(h, m_mesh));
        if(in_cotree[e] || in_tree[e] || left_over[e])
          continue;
        left_over[e] = 1;
        if(k == 64)
          return false;
        const std::uint64_t bit = std::uint64_t(1) << k++;
        m_homology_mask[e] ^= bit;
        face_descriptor a = face(h, m_mesh), b = face(opposite(h, m_mesh), m_mesh);
        auto climb = [&](face_descriptor& x) {
          const halfedge_descriptor p = up[m_ctx.index(x)];
          m_homology_mask[m_ctx.index(edge(p, m_mesh))] ^= bit;
          x = face(opposite(p, m_mesh), m_mesh);
        };
        while(depth[m_ctx.index(a)] > depth[m_ctx.index(b)])
          climb(a);
        while(depth[m_ctx.index(b)] > depth[m_ctx.index(a)])
          climb(b);
        while(a != b) {
          climb(a);
          climb(b);
        }
      }
    return k == generators; // 2g = 2 - chi
  }

  /// For a simple closed loop in a CLOSED region: does it split it? (see build_homology_test())
  bool closed_loop_splits(const std::vector<edge_descriptor>& loop) const
  {
    std::uint64_t parity = 0;
    for(edge_descriptor e : loop) {
      auto it = m_homology_mask.find(m_ctx.index(e));
      if(it != m_homology_mask.end())
        parity ^= it->second;
    }
    return parity == 0;
  }

  /// `true` if every face around `v` is masked and every edge around it glued:
  /// `v` is an interior vertex of S, one fan without a start.
  bool is_closed_fan(vertex_descriptor v) const
  {
    for(halfedge_descriptor h : CGAL::halfedges_around_target(v, m_mesh))
      if(is_border(h, m_mesh) || !in_mask(face(h, m_mesh)) || m_net.is_network_edge(edge(h, m_mesh)) ||
         !in_mask(face(opposite(h, m_mesh), m_mesh)))
        return false;
    return true;
  }

  /// Runs of candidate `c` inside the masked region `r` and whether they split it.
  Span span_in_mask(std::size_t c, std::size_t r)
  {
    const Candidate& cd = m_candidates[c];
    const std::size_t n = cd.vertices.size();
    const std::size_t ne = cd.closed ? n : n - 1;
    std::vector<char> inside(ne, 0);
    std::vector<edge_descriptor> es(ne);
    std::size_t count = 0;
    for(std::size_t i = 0; i < ne; ++i) {
      const auto hb = halfedge(cd.vertices[i], cd.vertices[(i + 1) % n], m_mesh);
      if(!hb.second)
        continue;
      es[i] = edge(hb.first, m_mesh);
      if(m_net.is_network_edge(es[i]))
        continue;
      if(in_mask(face(hb.first, m_mesh)) && in_mask(face(opposite(hb.first, m_mesh), m_mesh))) {
        inside[i] = 1;
        ++count;
      }
    }
    Span s;
    if(count == 0)
      return s;
    std::vector<edge_descriptor> blocked;
    if(cd.closed && count == ne) { // a closed run: cuts a handle or splits
      s.crosses = true;
      s.first = 0;
      s.last = n - 1;
      for(std::size_t i = 0; i < ne; ++i)
        blocked.push_back(es[i]);
      const Region_topology topology = topology_of(r);
      if((topology == Region_topology::SPHERE || topology == Region_topology::DISK) && is_simple(cd.vertices)) {
        s.splits = true; // a simple closed loop in a sphere or a disk
        CGAL_assertion(splits_region(r, blocked));
        return s;
      }
      if(topology == Region_topology::CLOSED && is_simple(cd.vertices)) {
        s.splits = closed_loop_splits(blocked); // on a closed surface of genus >= 1: by Z/2 homology
        CGAL_assertion(s.splits == splits_region(r, blocked));
        return s;
      }
    } else {
      // maximal runs [a, b] of inside edges (open indexing; a closed candidate's
      // run through the seam is split there, which only narrows the hull)
      std::size_t first = npos, last = 0;
      for(std::size_t i = 0; i < ne;) {
        if(!inside[i]) {
          ++i;
          continue;
        }
        std::size_t j = i;
        while(j + 1 < ne && inside[j + 1])
          ++j;
        const vertex_descriptor va = cd.vertices[i];
        const vertex_descriptor vb = cd.vertices[(j + 1) % n];
        if(m_net.is_network_vertex(va) && m_net.is_network_vertex(vb)) {
          first = (std::min)(first, i);
          last = (std::max)(last, j + 1);
          for(std::size_t k = i; k <= j; ++k)
            blocked.push_back(es[k]);
        }
        i = j + 1;
      }
      if(first == npos)
        return s;
      s.crosses = true;
      s.first = first;
      s.last = (std::min)(last, n - 1);
      if(cd.closed) { // closed candidates are added whole
        s.first = 0;
        s.last = n - 1;
      }
      if(topology_of(r) == Region_topology::DISK && is_simple(cd.vertices)) {
        s.splits = true; // a simple path from boundary to boundary through a disk
        CGAL_assertion(splits_region(r, blocked));
        return s;
      }
    }
    s.splits = splits_region(r, blocked);
    return s;
  }

  /// Adds candidate `c` whole as a flowline, its spanning section [first, last]
  /// protected (§7.1.3); its working id. Shared by refinement and the swap of the
  /// local optimisation (§7.2.3); does not mark `c` tried.
  std::size_t add_candidate(std::size_t c, std::pair<std::size_t, std::size_t> section)
  {
    const Candidate& cand = m_candidates[c];
    Network_curve<PolygonMesh> nc;
    nc.kind = Curve_kind::FLOWLINE;
    nc.vertices = cand.vertices;
    nc.closed = cand.closed;
    nc.strand = cand.strand < 0 ? std::size_t(-1) : std::size_t(cand.strand);
    Info info;
    info.candidate = c;
    info.begin = 0;
    info.end = cand.vertices.size() - 1;
    info.keep_first = section.first;
    info.keep_last = section.second;
    return add_curve(nc, info);
  }

  /// Adds candidate `c` whole, its spanning section [first, last] protected (§7.1.3),
  /// and marks it tried.
  std::size_t add_refined(std::size_t c, std::pair<std::size_t, std::size_t> section)
  {
    m_candidate_tried[c] = 1;
    return add_candidate(c, section);
  }

  /// §7.1.3: shortens the excess ends of `added`; repeats while anything moves (only shrinks).
  void shorten_all_refined(const std::vector<std::size_t>& added)
  {
    for(int pass = 0; pass < 8; ++pass) {
      bool moved = false;
      for(std::size_t w : added)
        if(m_info[w].alive && !curve(w).closed)
          moved = shorten_refined(w) || moved;
      if(!moved)
        break;
    }
  }

  /// `true` if every current region holding a face of `faces` has d_c < d_max.
  bool faces_covered(const std::vector<face_descriptor>& faces)
  {
    std::set<std::size_t> rs;
    for(face_descriptor f : faces)
      rs.insert(m_net.region_of(f));
    rs.erase(Network::null_region);
    for(std::size_t r : rs)
      if(!(region_error(r) < m_options.d_max))
        return false;
    return true;
  }

  /// Farthest-point order of the crossers of one strand: each next one is the
  /// crosser farthest (in edge hops over the mesh) from those before it; ties
  /// go to the lower candidate index. Returns indices into `cs`.
  std::vector<std::size_t> farthest_point_order(const std::vector<std::size_t>& cs)
  {
    const std::size_t nv = m_ctx.number_of_vertices();
    const std::size_t inf = std::numeric_limits<std::size_t>::max();
    if(m_hop.size() != nv)
      m_hop.assign(nv, inf);
    // vertex -> crossers through it (CSR)
    std::vector<std::pair<std::size_t, std::size_t>> vc;
    for(std::size_t k = 0; k < cs.size(); ++k)
      for(vertex_descriptor v : m_candidates[cs[k]].vertices)
        vc.emplace_back(m_ctx.index(v), k);
    std::sort(vc.begin(), vc.end());
    std::vector<std::size_t> cand_dist(cs.size(), inf), order;
    std::vector<char> taken(cs.size(), 0);
    std::vector<std::size_t> touched, frontier, next_frontier;
    auto crossers_at = [&](std::size_t vi) {
      auto lo = std::lower_bound(vc.begin(), vc.end(), std::make_pair(vi, std::size_t(0)));
      auto hi = lo;
      while(hi != vc.end() && hi->first == vi)
        ++hi;
      return std::make_pair(lo, hi);
    };
    std::size_t pick = 0; // lowest candidate index first
    for(std::size_t k = 1; k < cs.size(); ++k)
      if(cs[k] < cs[pick])
        pick = k;
    while(order.size() < cs.size()) {
      order.push_back(pick);
      taken[pick] = 1;
      // pruned BFS from the picked crosser: hop distances only decrease
      frontier.clear();
      for(vertex_descriptor v : m_candidates[cs[pick]].vertices) {
        const std::size_t vi = m_ctx.index(v);
        if(m_hop[vi] != 0) {
          if(m_hop[vi] == inf)
            touched.push_back(vi);
          m_hop[vi] = 0;
          frontier.push_back(vi);
        }
      }
      for(std::size_t d = 0; !frontier.empty(); ++d) {
        next_frontier.clear();
        for(std::size_t vi : frontier) {
          const auto range = crossers_at(vi);
          for(auto it = range.first; it != range.second; ++it)
            cand_dist[it->second] = (std::min)(cand_dist[it->second], d);
          for(halfedge_descriptor h : CGAL::halfedges_around_target(m_vertices[vi], m_mesh)) {
            const std::size_t u = m_ctx.index(source(h, m_mesh));
            if(m_hop[u] <= d + 1)
              continue;
            if(m_hop[u] == inf)
              touched.push_back(u);
            m_hop[u] = d + 1;
            next_frontier.push_back(u);
          }
        }
        frontier.swap(next_frontier);
      }
      std::size_t best = npos;
      for(std::size_t k = 0; k < cs.size(); ++k)
        if(!taken[k] && (best == npos || cand_dist[k] > cand_dist[best] ||
                         (cand_dist[k] == cand_dist[best] && cs[k] < cs[best])))
          best = k;
      if(best == npos)
        break;
      pick = best;
    }
    for(std::size_t vi : touched)
      m_hop[vi] = inf;
    return order;
  }

  /// Coarse-to-fine fallback (doc/design_decisions.md, "Network optimizer"): the
  /// crossers of a region no candidate splits are added level by level, level k
  /// holding the first 2^k of each strand in farthest-point order, until every
  /// region made from the old one is covered; then one more level, so that the
  /// simplification still has a choice. At the last level every crosser is in, as
  /// without this rule.
  std::size_t add_coarse_to_fine(const Fallback_region& fr)
  {
    std::map<int, std::vector<std::size_t>> by_strand; // strand -> indices into fr.crossers
    for(std::size_t k = 0; k < fr.crossers.size(); ++k)
      by_strand[m_candidates[fr.crossers[k].first].strand].push_back(k);
    std::vector<std::pair<std::size_t, std::size_t>> ranked; // (level, crosser index)
    std::size_t top = 0;
    for(const auto& kv : by_strand) {
      std::vector<std::size_t> cs;
      for(std::size_t k : kv.second)
        cs.push_back(fr.crossers[k].first);
      const std::vector<std::size_t> order = farthest_point_order(cs);
      for(std::size_t rank = 0; rank < order.size(); ++rank) {
        std::size_t level = 0;
        while((std::size_t(1) << level) <= rank)
          ++level;
        ranked.emplace_back(level, kv.second[order[rank]]);
        top = (std::max)(top, level);
      }
    }
    std::sort(ranked.begin(), ranked.end());
    std::size_t count = 0, pos = 0;
    long extra = -1; // levels still to add once covered
    for(std::size_t level = 0; level <= top && extra != 0; ++level) {
      std::vector<std::size_t> added;
      for(; pos < ranked.size() && ranked[pos].first == level; ++pos) {
        const auto& cs = fr.crossers[ranked[pos].second];
        if(m_candidate_tried[cs.first] || m_candidate_curve[cs.first] != npos)
          continue;
        added.push_back(add_refined(cs.first, cs.second));
      }
      shorten_all_refined(added);
      count += added.size();
      if(extra > 0)
        --extra;
      else if(extra < 0 && faces_covered(fr.faces))
        extra = long(m_options.coarse_to_fine_extra_levels);
    }
    return count;
  }

  /// `true` if no vertex repeats in `p`.
  bool is_simple(const Path& p)
  {
    ++m_stamp;
    if(m_vertex_stamp.size() != m_ctx.number_of_vertices())
      m_vertex_stamp.assign(m_ctx.number_of_vertices(), 0);
    for(vertex_descriptor v : p) {
      std::size_t& st = m_vertex_stamp[m_ctx.index(v)];
      if(st == m_stamp)
        return false;
      st = m_stamp;
    }
    return true;
  }

  /// Whether blocking `extra` edges disconnects the masked region `r`.
  bool splits_region(std::size_t r, const std::vector<edge_descriptor>& extra)
  {
    const auto& fs = m_net.faces_of_region(r);
    if(fs.empty())
      return false;
    ++m_stamp;
    if(m_edge_stamp.size() != m_ctx.number_of_edges())
      m_edge_stamp.assign(m_ctx.number_of_edges(), 0);
    for(edge_descriptor e : extra)
      m_edge_stamp[m_ctx.index(e)] = m_stamp;
    std::vector<face_descriptor> stack(1, fs.front());
    m_face_stamp[m_ctx.index(fs.front())] = m_stamp;
    std::size_t reached = 1;
    while(!stack.empty()) {
      const face_descriptor g = stack.back();
      stack.pop_back();
      for(halfedge_descriptor h : CGAL::halfedges_around_face(halfedge(g, m_mesh), m_mesh)) {
        const edge_descriptor e = edge(h, m_mesh);
        if(m_net.is_network_edge(e) || m_edge_stamp[m_ctx.index(e)] == m_stamp)
          continue;
        const face_descriptor o = face(opposite(h, m_mesh), m_mesh);
        if(!in_mask(o) || m_face_stamp[m_ctx.index(o)] == m_stamp)
          continue;
        m_face_stamp[m_ctx.index(o)] = m_stamp;
        ++reached;
        stack.push_back(o);
      }
    }
    return reached < fs.size();
  }

  // --------------------------------------------------------- misc geometry
  void add_path_regions(const Path& p, bool closed, std::set<std::size_t>& rs) const
  {
    const std::size_t n = p.size();
    if(n < 2)
      return;
    for(std::size_t i = 0; i + 1 < n + (closed ? 1 : 0); ++i) {
      const auto hb = halfedge(p[i], p[(i + 1) % n], m_mesh);
      if(!hb.second)
        continue;
      rs.insert(m_net.region_of(face(hb.first, m_mesh)));
      rs.insert(m_net.region_of(face(opposite(hb.first, m_mesh), m_mesh)));
    }
  }

  std::vector<std::size_t> regions_beside(std::size_t w) const
  {
    std::set<std::size_t> rs;
    add_path_regions(curve(w).vertices, curve(w).closed, rs);
    rs.erase(Network::null_region);
    return std::vector<std::size_t>(rs.begin(), rs.end());
  }

  /// Working ids of the curves with an edge on a face of `regions`, increasing:
  /// found from the regions' faces, or from the curves' edges when the network
  /// has fewer edges than the regions have faces (the same set: an edge is on
  /// a face of a region iff one of its two faces is in the region).
  std::vector<std::size_t> curves_bounding(const std::vector<std::size_t>& regions) const
  {
    std::size_t faces = 0, edges = 0;
    for(std::size_t r : regions)
      faces += m_net.faces_of_region(r).size();
    const std::vector<std::size_t> ids = m_net.curve_ids();
    for(std::size_t id : ids)
      edges += m_net.curve_edges(id).size();
    std::set<std::size_t> ws;
    if(edges < faces) {
      auto in_regions = [&](face_descriptor f) {
        const std::size_t r = m_net.region_of(f);
        return r != Network::null_region && std::find(regions.begin(), regions.end(), r) != regions.end();
      };
      for(std::size_t id : ids)
        for(edge_descriptor e : m_net.curve_edges(id))
          if(in_regions(face(halfedge(e, m_mesh), m_mesh)) || in_regions(face(opposite(halfedge(e, m_mesh), m_mesh), m_mesh))) {
            ws.insert(m_working_of_net[id]);
            break;
          }
    } else {
      for(std::size_t r : regions)
        for(face_descriptor f : m_net.faces_of_region(r))
          for(halfedge_descriptor h : CGAL::halfedges_around_face(halfedge(f, m_mesh), m_mesh))
            for(std::size_t id : m_net.curves_on_edge(edge(h, m_mesh)))
              ws.insert(m_working_of_net[id]);
    }
    return std::vector<std::size_t>(ws.begin(), ws.end());
  }

  std::size_t representative_face(std::size_t r) const
  {
    std::size_t m = npos;
    for(face_descriptor f : m_net.faces_of_region(r))
      m = (std::min)(m, m_ctx.index(f));
    return m;
  }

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

  /// Tangent at end `side` of `w`, pointing into the curve, averaged over tangent_length · h.
  std::array<double, 3> end_tangent(std::size_t w, int side) const
  {
    const Path& p = curve(w).vertices;
    const std::size_t n = p.size();
    const vertex_descriptor v0 = side == 0 ? p.front() : p.back();
    const double reach = m_options.tangent_length * m_h;
    double acc = 0;
    vertex_descriptor far = v0;
    for(std::size_t k = 1; k < n; ++k) {
      const vertex_descriptor a = side == 0 ? p[k - 1] : p[n - k];
      const vertex_descriptor b = side == 0 ? p[k] : p[n - 1 - k];
      acc += distance(a, b);
      far = b;
      if(acc >= reach)
        break;
    }
    const auto a = m_ctx.point(v0), b = m_ctx.point(far);
    return {CGAL::to_double(b.x() - a.x()), CGAL::to_double(b.y() - a.y()), CGAL::to_double(b.z() - a.z())};
  }

  static double cosine(const std::array<double, 3>& a, const std::array<double, 3>& b)
  {
    const double la = std::sqrt(a[0] * a[0] + a[1] * a[1] + a[2] * a[2]);
    const double lb = std::sqrt(b[0] * b[0] + b[1] * b[1] + b[2] * b[2]);
    if(!(la > 0) || !(lb > 0))
      return 1;
    return (a[0] * b[0] + a[1] * b[1] + a[2] * b[2]) / (la * lb);
  }

  double squared_distance(vertex_descriptor u, vertex_descriptor v) const
  {
    const auto a = m_ctx.point(u), b = m_ctx.point(v);
    const double dx = CGAL::to_double(a.x() - b.x()), dy = CGAL::to_double(a.y() - b.y()),
                 dz = CGAL::to_double(a.z() - b.z());
    return dx * dx + dy * dy + dz * dz;
  }
  double distance(vertex_descriptor u, vertex_descriptor v) const { return std::sqrt(squared_distance(u, v)); }

  static bool same_set(std::vector<std::size_t> a, std::vector<std::size_t> b)
  {
    std::sort(a.begin(), a.end());
    std::sort(b.begin(), b.end());
    return a == b;
  }

  const Context& m_ctx;
  const PolygonMesh& m_mesh;
  Network& m_net;
  Network_optimizer_options m_options;
  double m_h;
  std::vector<Candidate> m_candidates;
  std::vector<std::size_t> m_edge_candidate;
  std::vector<std::size_t> m_candidate_curve;
  std::vector<char> m_candidate_tried;
  std::vector<Info> m_info;
  std::vector<std::size_t> m_working_of_net;
  std::vector<Op> m_log;
  std::vector<std::size_t> m_open;     // log position of each open transaction
  std::vector<std::size_t> m_net_open; // and its Curve_network::begin_undo() position
  std::vector<char> m_face_mask;
  std::vector<std::size_t> m_face_stamp;
  std::vector<std::size_t> m_edge_stamp;
  std::size_t m_stamp = 0;
  std::vector<std::size_t> m_vertex_stamp;
  enum class Region_topology
  {
    SPHERE,
    DISK,
    CLOSED, // no boundary, genus >= 1: m_homology_mask is set
    OTHER
  };
  std::unordered_map<std::size_t, std::uint64_t> m_homology_mask; // edge index -> dual cycles through it
  std::size_t m_dominance_requests = 0; // dominance_error() calls so far (prefetch_costs())
  std::unordered_map<std::size_t, Prepared_removal> m_prepared; // prepared_removal(), by working id
  std::size_t m_prepared_operation = npos;                      // the network operation count it is valid for
  std::unordered_map<std::size_t, Prepared_removal> m_saved_prepared; // m_prepared at the outermost begin(), if valid
  std::size_t m_topology_region = npos; // classify_region_topology(): the region classified last
  Region_topology m_region_topology = Region_topology::OTHER;
  /// What `classify_region_topology()` found for `r`; OTHER if `r` was not the region classified last.
  Region_topology topology_of(std::size_t r) const
  {
    return m_topology_region == r ? m_region_topology : Region_topology::OTHER;
  }
  std::vector<std::size_t> m_hop; // farthest_point_order() scratch, all max when idle
  std::vector<face_descriptor> m_faces;
  std::vector<vertex_descriptor> m_vertices;
  std::vector<Chain> m_chains;
  bool m_composites_enabled = false;
  std::size_t m_deleted_by_shortening = 0; // flowlines shorten_to_intersection() deleted whole
  Measures m_measures;
};

} // namespace internal
} // namespace FlowRep
} // namespace CGAL

#endif // CGAL_FLOWREP_INTERNAL_OPTIMIZER_NETWORK_STATE_H
