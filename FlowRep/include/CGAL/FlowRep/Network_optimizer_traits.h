// SPDX-License-Identifier: GPL-3.0-or-later
// Copyright (c) 2026 The FlowRep developers.
#ifndef CGAL_FLOWREP_NETWORK_OPTIMIZER_TRAITS_H
#define CGAL_FLOWREP_NETWORK_OPTIMIZER_TRAITS_H

/// \file Network_optimizer_traits.h
/// \ingroup PkgFlowRepRef
/// The `NetworkOptimizerTraits` concept and its three shipped models (thesis
/// Eq. 4.1, Fig. 9.2).

#include <type_traits>
#include <utility>

namespace CGAL {
namespace FlowRep {

// The concept NetworkOptimizerTraits (the requirements on a model, the measures it
// may read) is documented on its own page: doc/Concepts/NetworkOptimizerTraits.h.

/*!
  \ingroup PkgFlowRepRef
  The thesis' network cost: cost(f) = p_f + d_f (Eq. 4.1, 5.5, 5.6).
  The default model of `NetworkOptimizerTraits`.
  \cgalModels{NetworkOptimizerTraits}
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
  \cgalModels{NetworkOptimizerTraits}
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
  \cgalModels{NetworkOptimizerTraits}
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
