// SPDX-License-Identifier: GPL-3.0-or-later
// Copyright (c) 2026 The FlowRep developers.
#ifndef CGAL_FLOWREP_INTERNAL_OPTIMIZER_NETWORK_STATE_H
#define CGAL_FLOWREP_INTERNAL_OPTIMIZER_NETWORK_STATE_H

/// \file internal/Optimizer_network_state.h
/// The network editing machinery of `Network_optimizer`: stable working ids over
/// `Curve_network` curve ids, undoable edit transactions, the d_c cache, the
/// shortening rules of §7.1.3 / §7.2.1 / §7.2.3, composite chains (§7.2.2),
/// strand neighbours and parallel pairs (§7.2.3). Not part of the API.

#include <CGAL/FlowRep/internal/optimizer_local_moves.h>

namespace CGAL {
namespace FlowRep {
namespace internal {

/*
  The state `Network_optimizer` edits, one layer per job, each in its own
  header and each built on the ones below it (a layer calls only down):

  1. `Optimizer_state_core`: the candidates, the working curves over the
     network's curve ids, the measures and region errors, geometry queries;
  2. `Optimizer_removal_cache`: what removing one flowline would make, cached
     per network state (kept across a rollback by the layer above);
  3. `Optimizer_edit_log`: curve edits, logged in nested transactions;
  4. `Optimizer_shortening`: end shortening (§7.1.3, §7.2.1, §7.2.3);
  5. `Optimizer_extension`: ends grown straight on to the next curve, for the
     fragment clean-up (design_decisions "Fragments grow to the next curve");
  6. `Optimizer_refinement`: the dense network (§7.1.2);
  7. `Optimizer_composites`: composite flowlines and what the traits see (§7.2.2);
  8. `Optimizer_removal`: the removals of the simplification (§7.2.1);
  9. `Optimizer_local_moves`: swaps and the parallel-pair clean-up (§7.2.3).

  The layers are one object (plain inheritance, no virtual function), so a
  call across layers costs what a member call did in one class.
*/
template <class PolygonMesh, class VertexPointMap, class GeomTraits>
class Optimizer_network_state : public Optimizer_local_moves<PolygonMesh, VertexPointMap, GeomTraits>
{
  using Base = Optimizer_local_moves<PolygonMesh, VertexPointMap, GeomTraits>;

public:
  using Base::Base;
};

} // namespace internal
} // namespace FlowRep
} // namespace CGAL

#endif // CGAL_FLOWREP_INTERNAL_OPTIMIZER_NETWORK_STATE_H
