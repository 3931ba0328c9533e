// SPDX-License-Identifier: GPL-3.0-or-later
// Copyright (c) 2026 The FlowRep developers.
#ifndef CGAL_FLOWREP_INTERNAL_OPTIMIZER_REMOVAL_H
#define CGAL_FLOWREP_INTERNAL_OPTIMIZER_REMOVAL_H

/// \file internal/optimizer_removal.h
/// Removal evaluation of the simplification (§7.2.1): a flowline or composite
/// is removed, with its ends fixed, if every touched region keeps d_c < d_max;
/// and D(f) (§5.2.2) of a composite by a tentative removal.
/// Not part of the API.

#include <CGAL/FlowRep/internal/optimizer_composites.h>

#include <CGAL/assertions.h>
#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/iterator.h>
#include <CGAL/use.h>

#include <algorithm>
#include <cstddef>
#include <set>
#include <vector>

namespace CGAL {
namespace FlowRep {
namespace internal {

template <class PolygonMesh, class VertexPointMap, class GeomTraits>
class Optimizer_removal : public Optimizer_composites<PolygonMesh, VertexPointMap, GeomTraits>
{
  using Base = Optimizer_composites<PolygonMesh, VertexPointMap, GeomTraits>;

protected:
  using Base::curves_bounding;
  using Base::erase_curve;
  using Base::fix_bad_ends;
  using Base::m_ctx;
  using Base::m_dominance_requests;
  using Base::m_info;
  using Base::m_log;
  using Base::m_measures;
  using Base::m_mesh;
  using Base::m_net;
  using Base::m_open;
  using Base::m_options;

public:
  using typename Base::Measures;
  using typename Base::Merged_content;
  using typename Base::halfedge_descriptor;
  using typename Base::vertex_descriptor;
  using Base::affected_regions;
  using Base::begin;
  using Base::commit;
  using Base::curve;
  using Base::flowline_ends_at;
  using Base::known_to_exceed;
  using Base::max_error_prefetched;
  using Base::merged_contents;
  using Base::rollback;
  using Base::single_dominance_error;

  using Base::Base;

  /// With `true`, a removal is accepted only if it leaves no flowline end that
  /// would need fixing (no end moved, no flowlines joined): every other curve
  /// keeps its edge path. The d_max hierarchy coarsens with it on
  /// (doc/design_decisions.md, "d_max hierarchy").
  void set_removals_keep_paths(bool on) { m_removals_keep_paths = on; }
  /// See `set_removals_keep_paths()`.
  bool removals_keep_paths() const { return m_removals_keep_paths; }

  /// `true` if `set_removals_keep_paths()` is on and erasing alive flowline `w` would leave
  /// an end to fix: the edit of a removal (`leaves_no_end_to_fix()` after erasing `w`) would
  /// reject it, and `removal_fixes_no_end()` reads the same before the edit. The d_max
  /// hierarchy's removals (`try_remove()`, the parallel-pair clean-up) skip that edit.
  bool keeping_paths_rejects(std::size_t w) const
  {
    return m_removals_keep_paths && w < m_info.size() && m_info[w].alive && !removal_fixes_no_end(w);
  }

  /// Removes `members` and fixes the ends they leave; keeps it if every touched
  /// region stays below d_max. Fills `neighbours` with working ids whose cost may change.
  bool try_remove(const std::vector<std::size_t>& members, std::vector<std::size_t>* neighbours)
  {
    if(members.size() == 1 && keeping_paths_rejects(members.front())) {
      CGAL_assertion_code(const bool removed = remove_and_check(members, merged_contents(members), neighbours, nullptr);)
      CGAL_assertion(!removed);
      return false;
    }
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
    CGAL_assertion_code(if(!merged.empty() && !m_removals_keep_paths) predicted = &prediction;)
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

public:
  /// The flowlines (working ids, not among `members`) that removing `members` would
  /// leave with an end to fix: an open end at a vertex of a member where the other
  /// curves keep 1 or 2 network edges (what `fix_bad_ends()` would shorten or join).
  std::vector<std::size_t> flowlines_left_with_an_end_to_fix(const std::vector<std::size_t>& members) const
  {
    std::set<std::size_t> nets;
    for(std::size_t w : members)
      nets.insert(m_info[w].net);
    std::set<std::size_t> out;
    for(std::size_t w : members)
      for(vertex_descriptor v : curve(w).vertices) {
        std::size_t valence = 0; // network edges at v that a curve outside `members` keeps
        for(halfedge_descriptor h : CGAL::halfedges_around_target(v, m_mesh)) {
          const std::vector<std::size_t>& on = m_net.curves_on_edge(edge(h, m_mesh));
          valence += std::any_of(on.begin(), on.end(), [&nets](std::size_t id) { return nets.count(id) == 0; }) ? 1 : 0;
        }
        if(valence != 1 && valence != 2)
          continue;
        for(const auto& end : flowline_ends_at(v))
          if(nets.count(m_info[end.first].net) == 0)
            out.insert(end.first);
      }
    return std::vector<std::size_t>(out.begin(), out.end());
  }

protected:
  /// `true` if the curves erased since mark `mk` leave no valence 1 / 2 vertex
  /// with a flowline end (what `fix_bad_ends()` would edit).
  bool leaves_no_end_to_fix(std::size_t mk) const
  {
    for(std::size_t i = mk; i < m_log.size(); ++i)
      for(vertex_descriptor v : m_log[i].curve.vertices) {
        const std::size_t val = m_net.network_valence(v);
        if((val == 1 || val == 2) && !flowline_ends_at(v).empty())
          return false;
      }
    return true;
  }

  bool m_removals_keep_paths = false;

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
    if(m_removals_keep_paths ? !leaves_no_end_to_fix(mk) : !fix_bad_ends(mk)) {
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
};

} // namespace internal
} // namespace FlowRep
} // namespace CGAL

#endif // CGAL_FLOWREP_INTERNAL_OPTIMIZER_REMOVAL_H
