// SPDX-License-Identifier: GPL-3.0-or-later
// Copyright (c) 2026 The FlowRep developers.
#ifndef CGAL_FLOWREP_INTERNAL_FRAGMENT_CLEANUP_H
#define CGAL_FLOWREP_INTERNAL_FRAGMENT_CLEANUP_H

/// \file internal/fragment_cleanup.h
/// The fragment clean-up after the final shortening (design_decisions "No
/// fragments"): open network flowlines shorter than a few edges describe
/// nothing a user can see, so each is removed when the removal, with the
/// shortening of the ends it leaves (§7.2.1), keeps every region below d_max,
/// and extended to the next curves when it has to stay.
/// Not part of the API.

#include <cstddef>
#include <utility>
#include <vector>

namespace CGAL {
namespace FlowRep {
namespace internal {

/// Removes the open flowlines of `state` with fewer than `min_edges` mesh edges
/// whose removal keeps d_max (`State::try_remove()`), shortest first, until none
/// can go. Returns the number removed.
template <class State>
std::size_t remove_short_flowlines(State& state, std::size_t min_edges)
{
  std::size_t removed = 0;
  for(bool changed = true; changed;) {
    changed = false;
    for(std::size_t edges = 1; edges < min_edges && !changed; ++edges)
      for(std::size_t w : state.flowline_ids()) {
        if(!state.is_alive_flowline(w) || state.is_closed_chain({w}) || state.number_of_vertices({w}) != edges + 1)
          continue;
        std::vector<std::size_t> neighbours;
        if(state.try_remove({w}, &neighbours)) {
          ++removed;
          changed = true; // removals re-path other flowlines: start again from the shortest
          break;
        }
      }
  }
  return removed;
}

/// `true` if open flowline `w` is shorter than `min_edges` edges or ends at a
/// joint of network valence 2 (two curve ends meeting, nothing crossing).
template <class State>
bool is_fragment_or_joint(const State& state, std::size_t w, std::size_t min_edges)
{
  if(!state.is_alive_flowline(w) || state.is_closed_chain({w}))
    return false;
  const auto& p = state.curve(w).vertices;
  return p.size() < min_edges + 1 || state.network().network_valence(p.front()) == 2
         || state.network().network_valence(p.back()) == 2;
}

/// design_decisions "Fragments grow to the next curve": each open flowline
/// that is still shorter than `min_edges` edges, or that ends at a valence-2
/// joint, is extended along its candidate to the next curves
/// (`State::extend_to_curves()`) where d_max allows. Returns the number extended.
template <class State>
std::size_t extend_fragments(State& state, std::size_t min_edges)
{
  std::size_t extended = 0;
  const std::vector<std::size_t> ids = state.flowline_ids();
  for(std::size_t w : ids)
    if(is_fragment_or_joint(state, w, min_edges) && state.extend_to_curves(w, min_edges))
      ++extended;
  return extended;
}

/// design_decisions "Fragments grow to the next curve": the close parallel
/// pairs (§7.2.3) left after the clean-up are tried once more, each flowline
/// removed with the ends it leaves extended to the next curve instead of cut
/// back (`State::remove_extending_ends()`), the shorter one first, while d_max
/// holds. Returns the number removed.
template <class State>
std::size_t thin_parallel_pairs(State& state)
{
  std::size_t removed = 0;
  for(bool changed = true; changed;) {
    changed = false;
    for(const auto& pr : state.parallel_pairs()) {
      if(!state.is_alive_flowline(pr.first) || !state.is_alive_flowline(pr.second))
        continue;
      std::size_t a = pr.first, b = pr.second;
      if(state.curve(b).vertices.size() < state.curve(a).vertices.size())
        std::swap(a, b);
      if(state.remove_extending_ends(a) || state.remove_extending_ends(b)) {
        ++removed;
        changed = true;
      }
    }
  }
  return removed;
}

/// The fragment clean-up (design_decisions "No fragments"): removes the short
/// open flowlines that d_max lets go, extends the ones it keeps (and the ends
/// left at valence-2 joints) to the next curves, then removes again what the
/// extensions made redundant. Returns the number of flowlines removed.
template <class State>
std::size_t remove_fragments(State& state, std::size_t min_edges)
{
  std::size_t removed = thin_parallel_pairs(state);
  removed += remove_short_flowlines(state, min_edges);
  if(extend_fragments(state, min_edges) > 0)
    removed += remove_short_flowlines(state, min_edges);
  return removed;
}

} // namespace internal
} // namespace FlowRep
} // namespace CGAL

#endif // CGAL_FLOWREP_INTERNAL_FRAGMENT_CLEANUP_H
