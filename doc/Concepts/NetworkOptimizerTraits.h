// SPDX-License-Identifier: GPL-3.0-or-later
// Copyright (c) 2026 The FlowRep developers.
//
// Documentation only (read by Doxygen, never compiled): the concept page of
// NetworkOptimizerTraits, in the style of CGAL's doc/<Package>/Concepts/.

/*!
  \ingroup PkgFlowRepConcepts
  \headerfile NetworkOptimizerTraits.h CGAL/FlowRep/Network_optimizer_traits.h
  \cgalConcept

  The concept `NetworkOptimizerTraits` supplies the flowline cost that the
  network optimization (stages 8–9) minimises (the summand of the network energy
  \f$E_N = \sum_{f \in N} \mathrm{cost}(f)\f$, thesis Eq. 4.1), and may veto
  individual removals. It is the `OptimizerTraits` template argument of
  CGAL::FlowRep::compute_curve_network() and
  CGAL::FlowRep::Curve_network_extractor.

  The optimizer never hands the traits its internal state. It passes a
  <em>flowline measures</em> object `m` (of an internal type; a model takes it as
  a template parameter and uses only the expressions below) describing one network
  flowline, or one composite flowline (§7.2.2), in the current network. `m` offers:

  | expression              | value                                                                  |
  |-------------------------|------------------------------------------------------------------------|
  | `m.projectivity()`      | \f$p_f\f$, Eq. 5.5 (planarity + \f$d_{max}/G_m\f$ · geodesicity + endiness), degrees |
  | `m.dominance()`         | \f$d_f = 360 - D(f)\f$, Eq. 5.6, degrees (computed lazily: costs a tentative removal) |
  | `m.dominance_error()`   | \f$D(f)\f$, the largest restricted \f$d_c\f$ of the regions removing \f$f\f$ creates, degrees |
  | `m.length()`            | length of the flowline, in mesh units                                   |
  | `m.number_of_vertices()`| number of vertices of its edge path                                     |
  | `m.is_closed()`         | `true` for a closed loop                                                |
  | `m.is_composite()`      | `true` for a composite flowline of several network curves               |
  | `m.d_max()`             | the descriptiveness threshold \f$d_{max}\f$ (`Curve_network_options::d_max`), degrees |

  Only the measures a model actually calls are computed, so a traits class
  that ignores dominance never pays for the tentative removals it needs.
  Whatever the model, the optimizer keeps the descriptiveness constraint
  \f$\max_c d_c < d_{max}\f$: the traits decide which admissible network is
  cheapest, never whether a region may exceed \f$d_{max}\f$.

  The manual explains the measures (\ref manual_what) and how to pass a
  traits class (\ref manual_cpp_traits).

  \cgalHasModel CGAL::FlowRep::Descriptive_network_traits (the default, \f$p_f + d_f\f$)
  \cgalHasModel CGAL::FlowRep::Projectivity_only_traits (\f$p_f\f$, thesis Fig. 9.2b)
  \cgalHasModel CGAL::FlowRep::Dominance_only_traits (\f$d_f\f$, thesis Fig. 9.2c)

  A custom model, `Length_penalizing_traits` (the thesis cost plus a penalty
  proportional to the flowline length), run against the default and checked
  to give a different network that still meets \f$d_{max}\f$ (the ctest
  `example_custom_traits`):

  \cgalExample{custom_traits_example.cpp}
*/
class NetworkOptimizerTraits
{
public:
  /*!
    The cost of the flowline `m` describes, any real value. The optimizer
    removes the flowline of *largest* cost first (§7.2.1) and accepts a local
    swap (§7.2.3) when the cost sum decreases; only the order of the costs
    matters for the simplification.
  */
  template <class FlowlineMeasures>
  double cost(const FlowlineMeasures& m) const;

  /*!
    Optional. Returns `false` to keep a flowline that the descriptiveness
    constraint would allow to be removed. When a model has no
    `allow_removal()`, every removal is allowed.
  */
  template <class FlowlineMeasures>
  bool allow_removal(const FlowlineMeasures& m) const;
};
