// SPDX-License-Identifier: GPL-3.0-or-later
// Copyright (c) 2026 The FlowRep developers.
#ifndef CGAL_FLOWREP_NETWORK_OPTIMIZER_TRAITS_H
#define CGAL_FLOWREP_NETWORK_OPTIMIZER_TRAITS_H

/// \file Network_optimizer_traits.h
/// \ingroup PkgFlowRepRef
/// The `NetworkOptimizerTraits` concept and its three shipped models (DESIGN §2,
/// thesis Eq. 4.1, Fig. 9.2).

#include <type_traits>
#include <utility>

namespace CGAL {
namespace FlowRep {

/*!
  \ingroup PkgFlowRepConcepts
  \cgalConcept

  The concept `NetworkOptimizerTraits` supplies the flowline cost that
  `Network_optimizer` minimises (the summand of the network energy
  E_N = Σ_f cost(f), thesis Eq. 4.1), and may veto individual removals.

  The optimizer never hands the traits its internal state. It passes a
  *flowline measures* object `m` (of the optimizer's type
  `Network_optimizer::Flowline_measures`) describing one network flowline, or
  one composite flowline (§7.2.2), in the current network. `m` offers:

  | expression              | value                                                                  |
  |-------------------------|------------------------------------------------------------------------|
  | `m.projectivity()`      | p_f, Eq. 5.5 (planarity + d_max/G_m · geodesicity + endiness), degrees   |
  | `m.dominance()`         | d_f = 360 − D(f), Eq. 5.6, degrees (computed lazily: costs a tentative removal) |
  | `m.dominance_error()`   | D(f), the largest restricted d_c of the regions removing f creates, degrees |
  | `m.length()`            | length of the flowline, in mesh units                                   |
  | `m.number_of_vertices()`| number of vertices of its edge path                                     |
  | `m.is_closed()`         | `true` for a closed loop                                                |
  | `m.is_composite()`      | `true` for a composite flowline of several network curves               |
  | `m.d_max()`             | the descriptiveness threshold d_max, degrees                            |

  Requirements:
  - `double cost(const FlowlineMeasures& m) const` — the cost of the flowline.
    The optimizer removes the flowline of *largest* cost first (§7.2.1) and
    accepts a local swap (§7.2.3) when the cost sum decreases. Any real value
    is allowed; only its order matters for the simplification.
  - optional: `bool allow_removal(const FlowlineMeasures& m) const` — return
    `false` to keep a flowline that the descriptiveness constraint would allow
    to be removed. When absent, every removal is allowed.

  Only the measures a model actually calls are computed, so a traits class
  that ignores dominance never pays for the tentative removals it needs.

  \cgalHasModel `CGAL::FlowRep::Descriptive_network_traits` (the default, p_f + d_f)
  \cgalHasModel `CGAL::FlowRep::Projectivity_only_traits` (p_f, thesis Fig. 9.2b)
  \cgalHasModel `CGAL::FlowRep::Dominance_only_traits` (d_f, thesis Fig. 9.2c)
*/

/*!
  \ingroup PkgFlowRepRef
  The thesis' network cost: cost(f) = p_f + d_f (Eq. 4.1, 5.5, 5.6).
  The default model of `NetworkOptimizerTraits`.
*/
struct Descriptive_network_traits
{
  /// p_f + d_f, in degrees.
  template <class FlowlineMeasures>
  double cost(const FlowlineMeasures& m) const
  {
    return m.projectivity() + m.dominance();
  }
};

/*!
  \ingroup PkgFlowRepRef
  Ablation model (thesis Fig. 9.2b): cost(f) = p_f only. Networks satisfy the
  same d_c constraint but prefer planar, geodesic, well-connected flowlines.
*/
struct Projectivity_only_traits
{
  /// p_f, in degrees.
  template <class FlowlineMeasures>
  double cost(const FlowlineMeasures& m) const
  {
    return m.projectivity();
  }
};

/*!
  \ingroup PkgFlowRepRef
  Ablation model (thesis Fig. 9.2c): cost(f) = d_f only. Networks satisfy the
  same d_c constraint but keep the flowlines whose removal would hurt the
  description most, whatever their shape.
*/
struct Dominance_only_traits
{
  /// d_f, in degrees.
  template <class FlowlineMeasures>
  double cost(const FlowlineMeasures& m) const
  {
    return m.dominance();
  }
};

namespace internal {

template <class Traits, class Measures, class = void>
struct Has_allow_removal : std::false_type
{};

template <class Traits, class Measures>
struct Has_allow_removal<Traits, Measures,
                         std::void_t<decltype(std::declval<const Traits&>().allow_removal(
                             std::declval<const Measures&>()))>> : std::true_type
{};

/// Calls `traits.allow_removal(m)` when the traits class has it, `true` otherwise.
template <class Traits, class Measures>
bool traits_allow_removal(const Traits& traits, const Measures& m)
{
  if constexpr(Has_allow_removal<Traits, Measures>::value)
    return static_cast<bool>(traits.allow_removal(m));
  else
    return true;
}

} // namespace internal

} // namespace FlowRep
} // namespace CGAL

#endif // CGAL_FLOWREP_NETWORK_OPTIMIZER_TRAITS_H
