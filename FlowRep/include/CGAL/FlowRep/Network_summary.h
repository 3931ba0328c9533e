// SPDX-License-Identifier: GPL-3.0-or-later
// Copyright (c) 2026 The FlowRep developers.
#ifndef CGAL_FLOWREP_NETWORK_SUMMARY_H
#define CGAL_FLOWREP_NETWORK_SUMMARY_H

/// \file Network_summary.h
/// \ingroup PkgFlowRepRef
/// Plain-struct counts of a `Curve_network` (thesis §4.1: curves, junctions,
/// regions), as written in the `summary` and `regions` of `network.json`;
/// `summarize_network()` (descriptiveness.h) adds each region's d_c.

#include <CGAL/FlowRep/Curve_network.h>

#include <cstddef>
#include <vector>

namespace CGAL {
namespace FlowRep {

/*!
  \ingroup PkgFlowRepRef
  Junction counts by type, named like the `summary.junctions` object of
  `network.json` (doc/json_schema.md).
*/
struct Junction_counts
{
  std::size_t x_crossings = 0;         ///< `Junction_type::X_CROSSING`
  std::size_t x_flowline_trim = 0;     ///< `Junction_type::X_FLOWLINE_TRIM`
  std::size_t t_flowline_trim = 0;     ///< `Junction_type::T_FLOWLINE_TRIM`
  std::size_t t_flowline_flowline = 0; ///< `Junction_type::T_FLOWLINE_FLOWLINE`
  std::size_t valence2 = 0;            ///< `Junction_type::VALENCE2`
  std::size_t dangling = 0;            ///< `Junction_type::DANGLING`
  std::size_t other = 0;               ///< `Junction_type::OTHER`

  /// The counter of type `t`.
  std::size_t& operator[](Junction_type t) { return *slot(this, t); }
  /// The counter of type `t`.
  std::size_t operator[](Junction_type t) const { return *slot(this, t); }
  /// Sum over all types.
  std::size_t total() const
  {
    return x_crossings + x_flowline_trim + t_flowline_trim + t_flowline_flowline + valence2 + dangling + other;
  }

private:
  template <class Self>
  static auto slot(Self* self, Junction_type t) -> decltype(&self->other)
  {
    switch(t) {
      case Junction_type::X_CROSSING: return &self->x_crossings;
      case Junction_type::X_FLOWLINE_TRIM: return &self->x_flowline_trim;
      case Junction_type::T_FLOWLINE_TRIM: return &self->t_flowline_trim;
      case Junction_type::T_FLOWLINE_FLOWLINE: return &self->t_flowline_flowline;
      case Junction_type::VALENCE2: return &self->valence2;
      case Junction_type::DANGLING: return &self->dangling;
      default: return &self->other;
    }
  }
};

/// \ingroup PkgFlowRepRef
/// One region in a `Network_summary` (the `regions` array of `network.json`).
struct Region_summary
{
  std::size_t id = 0;          ///< region id in the `Curve_network`
  std::size_t faces = 0;       ///< number of faces
  double error_deg = 0;        ///< d_c, degrees (0 when not evaluated)
  bool used_fallback = false;  ///< d_c came from the planarity fallback (§5.1)
};

/*!
  \ingroup PkgFlowRepRef
  Plain-struct summary of a network for `network.json` (doc/json_schema.md):
  curve counts by kind, closed loops, junction counts by type, valence
  histogram, and the per-region and maximum d_c. Filled by
  `summarize_network_topology()` (no d_c) or `summarize_network()` (in
  `descriptiveness.h`).
*/
struct Network_summary
{
  std::size_t curves = 0;              ///< all curves
  std::size_t trim_curves = 0;         ///< curves of kind TRIM
  std::size_t flowlines = 0;           ///< curves of kind FLOWLINE
  std::size_t closed_curves = 0;       ///< closed loops of either kind
  std::size_t closed_trim_curves = 0;  ///< closed trim loops
  std::size_t closed_flowlines = 0;    ///< closed flowline loops
  std::size_t network_edges = 0;       ///< distinct mesh edges used by the network
  Junction_counts junctions;           ///< junctions by type
  /// Junctions by valence: `valence_histogram[k]` = number of junctions with k network edges.
  std::vector<std::size_t> valence_histogram;
  std::vector<Region_summary> regions; ///< every region, increasing id
  double max_region_error_deg = 0;     ///< max d_c over the regions, degrees
  bool errors_evaluated = false;       ///< `true` if the d_c values were computed
};

/// \ingroup PkgFlowRepRef
/// Counts of `network` without d_c (region errors left at 0).
template <class PolygonMesh, class VPM, class GT>
Network_summary summarize_network_topology(const Curve_network<PolygonMesh, VPM, GT>& network)
{
  Network_summary s;
  for(std::size_t id : network.curve_ids()) {
    const auto& c = network.curve(id);
    ++s.curves;
    const bool trim = c.kind == Curve_kind::TRIM;
    ++(trim ? s.trim_curves : s.flowlines);
    if(c.closed) {
      ++s.closed_curves;
      ++(trim ? s.closed_trim_curves : s.closed_flowlines);
    }
  }
  for(auto e : edges(network.mesh()))
    if(network.is_network_edge(e))
      ++s.network_edges;
  for(const auto& j : network.junctions()) {
    ++s.junctions[j.type];
    if(s.valence_histogram.size() <= j.valence)
      s.valence_histogram.resize(j.valence + 1, 0);
    ++s.valence_histogram[j.valence];
  }
  for(std::size_t r : network.region_ids()) {
    Region_summary rs;
    rs.id = r;
    rs.faces = network.faces_of_region(r).size();
    s.regions.push_back(rs);
  }
  return s;
}

} // namespace FlowRep
} // namespace CGAL

#endif // CGAL_FLOWREP_NETWORK_SUMMARY_H
