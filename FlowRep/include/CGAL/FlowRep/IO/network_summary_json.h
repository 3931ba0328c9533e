// SPDX-License-Identifier: GPL-3.0-or-later
// Copyright (c) 2026 The FlowRep developers.
#ifndef CGAL_FLOWREP_IO_NETWORK_SUMMARY_JSON_H
#define CGAL_FLOWREP_IO_NETWORK_SUMMARY_JSON_H

/// \file network_summary_json.h
/// \ingroup PkgFlowRepRef
/// nlohmann::json conversions of `Network_summary` with the key names of
/// `network.json` (doc/json_schema.md). The only FlowRep header that needs
/// nlohmann-json.

#include <CGAL/FlowRep/Curve_network.h>
#include <CGAL/FlowRep/Network_summary.h>
#include <CGAL/FlowRep/Network_optimizer_options.h>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cstddef>
#include <utility>
#include <vector>

namespace CGAL {
namespace FlowRep {

/// \ingroup PkgFlowRepRef
/// `{"x_crossings": n, "x_flowline_trim": n, "t_flowline_trim": n,
/// "t_flowline_flowline": n, "valence2": n, "dangling": n, "other": n}`.
inline void to_json(nlohmann::json& j, const Junction_counts& c)
{
  j = nlohmann::json::object();
  for(std::size_t t = 0; t < number_of_junction_types; ++t)
    j[to_string(Junction_type(t))] = c[Junction_type(t)];
}

/// \ingroup PkgFlowRepRef
/// One entry of the `regions` array: `{"id", "faces", "error_deg", "fallback"}`.
inline void to_json(nlohmann::json& j, const Region_summary& r)
{
  j = nlohmann::json{{"id", r.id}, {"faces", r.faces}, {"error_deg", r.error_deg}, {"fallback", r.used_fallback}};
}

/*!
  \ingroup PkgFlowRepRef
  The `summary` object of `network.json`: the required keys `curves`,
  `trim_curves`, `flowlines`, `max_region_error_deg`, `junctions`, plus
  `closed_curves`, `closed_trim_curves`, `closed_flowlines`, `network_edges`,
  `regions` (the count) and `valence_histogram`. The per-region list goes
  into the top-level `regions` array: use `regions_to_json()`.
*/
inline void to_json(nlohmann::json& j, const Network_summary& s)
{
  j = nlohmann::json{{"curves", s.curves},
                     {"trim_curves", s.trim_curves},
                     {"flowlines", s.flowlines},
                     {"closed_curves", s.closed_curves},
                     {"closed_trim_curves", s.closed_trim_curves},
                     {"closed_flowlines", s.closed_flowlines},
                     {"network_edges", s.network_edges},
                     {"regions", s.regions.size()},
                     {"max_region_error_deg", s.max_region_error_deg},
                     {"junctions", s.junctions},
                     {"valence_histogram", s.valence_histogram}};
}

/// \ingroup PkgFlowRepRef
/// The top-level `regions` array of `network.json` (doc/json_schema.md).
inline nlohmann::json regions_to_json(const Network_summary& s)
{
  nlohmann::json a = nlohmann::json::array();
  for(const Region_summary& r : s.regions)
    a.push_back(r);
  return a;
}

/// \ingroup PkgFlowRepRef
/// The `phase` of an `optimizer.phases` entry of `network.json` (\ref json_schema):
/// `stage_name(s)`, except `initialization` for `Pipeline_stage::NETWORK_INIT` (the
/// name of the optimizer's first phase, §7.1.1, which the file has always used).
inline const char* phase_json_name(Pipeline_stage s)
{
  return s == Pipeline_stage::NETWORK_INIT ? "initialization" : stage_name(s);
}

/*!
  \ingroup PkgFlowRepRef
  The `optimizer` object of `network.json` (\ref json_schema): what
  the network optimization did, without timings or E_N (so the file stays identical
  across runs and `--verbose`): `dense_flowlines`, `refinement_complete`,
  `regions_above_dmax`, `refinement_rounds`, `composites`, `removals`, `swaps`,
  `parallel_removals`, `final_shortenings`, `fragment_removals`, `hit_cap` (any phase stopped at its
  iteration cap) and `phases`, one `{phase, flowlines, regions, hit_cap}` per phase run.
*/
inline nlohmann::ordered_json optimizer_report_to_json(const Network_optimizer_report& r)
{
  nlohmann::ordered_json phases = nlohmann::ordered_json::array();
  for(const Optimizer_phase_statistics& s : r.phases)
    phases.push_back({{"phase", phase_json_name(s.phase)},
                      {"flowlines", s.flowlines},
                      {"regions", s.regions},
                      {"hit_cap", s.hit_cap}});
  return {{"dense_flowlines", r.dense_flowlines},
          {"refinement_complete", r.refinement_complete},
          {"regions_above_dmax", r.regions_above_threshold.size()},
          {"refinement_rounds", r.refinement_rounds},
          {"composites", r.composites},
          {"removals", r.removals},
          {"swaps", r.swaps},
          {"parallel_removals", r.parallel_removals},
          {"final_shortenings", r.final_shortenings},
          {"fragment_removals", r.fragment_removals},
          {"hit_cap", r.hit_cap()},
          {"phases", phases}};
}

/*!
  \ingroup PkgFlowRepRef
  The `regions_above_dmax` array of `network.json` (\ref json_schema): one
  `{id, faces, d_c_deg, reason}` per region of the final network whose d_c is
  not below d_max (`Network_optimizer_report::regions_above_threshold`), with
  its region id in `network`, by increasing id. Empty when the promise of
  Eq. 4.1 is kept.
*/
template <class Network>
nlohmann::ordered_json regions_above_dmax_to_json(const Network_optimizer_report& r, const Network& network)
{
  std::vector<std::pair<std::size_t, const Optimizer_region_note*>> rows;
  for(const Optimizer_region_note& n : r.regions_above_threshold)
    for(auto f : faces(network.mesh()))
      if(network.context().index(f) == n.representative_face) {
        rows.emplace_back(network.region_of(f), &n);
        break;
      }
  std::sort(rows.begin(), rows.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
  nlohmann::ordered_json a = nlohmann::ordered_json::array();
  for(const auto& [id, n] : rows)
    a.push_back({{"id", id}, {"faces", n->faces}, {"d_c_deg", n->error}, {"reason", n->reason}});
  return a;
}

} // namespace FlowRep
} // namespace CGAL

#endif // CGAL_FLOWREP_IO_NETWORK_SUMMARY_JSON_H
