// SPDX-License-Identifier: GPL-3.0-or-later
// Copyright (c) 2026 The FlowRep developers.
#ifndef CGAL_FLOWREP_INTERNAL_FRAGMENT_CLEANUP_H
#define CGAL_FLOWREP_INTERNAL_FRAGMENT_CLEANUP_H

/// \file internal/fragment_cleanup.h
/// The fragment clean-up after the final shortening (design_decisions "No
/// fragments"): open network flowlines shorter than a few edges describe
/// nothing a user can see, so each is removed when the removal, with the
/// shortening of the ends it leaves (§7.2.1), keeps every region below d_max.
/// Not part of the API.

#include <cstddef>
#include <vector>

namespace CGAL {
namespace FlowRep {
namespace internal {

/// Removes the open flowlines of `state` with fewer than `min_edges` mesh edges
/// whose removal keeps d_max (`State::try_remove()`), shortest first, until none
/// can go. Returns the number removed.
template <class State>
std::size_t remove_fragments(State& state, std::size_t min_edges)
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

} // namespace internal
} // namespace FlowRep
} // namespace CGAL

#endif // CGAL_FLOWREP_INTERNAL_FRAGMENT_CLEANUP_H
