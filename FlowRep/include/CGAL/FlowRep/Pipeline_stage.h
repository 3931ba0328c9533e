// SPDX-License-Identifier: GPL-3.0-or-later
// Copyright (c) 2026 The FlowRep developers.
#ifndef CGAL_FLOWREP_PIPELINE_STAGE_H
#define CGAL_FLOWREP_PIPELINE_STAGE_H

/// \file Pipeline_stage.h
/// \ingroup PkgFlowRepRef
/// The stages of the pipeline (doc/manual.md), shared by `Curve_network_extractor`
/// and the per-phase statistics of its network optimization
/// (`Optimizer_phase_statistics::phase`), and their names.

namespace CGAL {
namespace FlowRep {

/*!
  \ingroup PkgFlowRepRef
  The stages of `Curve_network_extractor`, in order (the numbers of doc/manual.md
  in brackets). The stages from `NETWORK_INIT` on are the phases of the network
  optimization (thesis Algorithm 2); each of them adds one entry to
  `Network_optimizer_report::phases`.
*/
enum class Pipeline_stage
{
  CONTEXT,               ///< [0] normals, mean edge length, valences (`Mesh_context`)
  TRIM_CURVES,           ///< [1] boundaries and sharp features (`detect_trim_curves()`)
  FLOWLINES,             ///< [2–5] strands and reliable flowlines (`extract_flowlines()`)
  NETWORK_INIT,          ///< [6–7] network of the trim curves, regions and their d_c (§7.1.1)
  REFINEMENT,            ///< [8] dense descriptive network (§7.1.2–7.1.3)
  SIMPLIFICATION,        ///< [9] composites + greedy simplification (§7.2.1–7.2.2)
  LOCAL_OPTIMIZATION,    ///< [9] strand-neighbour swaps (§7.2.3)
  PARALLEL_PAIR_CLEANUP, ///< [9] close parallel pairs (§7.2.3)
  FINAL_SHORTENING,      ///< [9] final shortening (§7.2.3)
  DONE                   ///< everything ran
};

/// \ingroup PkgFlowRepRef
/// The `timings_s` key of a stage in `network.json` (doc/json_schema.md):
/// `context`, `trim_curves`, `flowlines`, `network_init`, `refinement`,
/// `simplification`, `local_optimization`, `parallel_pair_cleanup`,
/// `final_shortening`. The `optimizer.phases` entries of `network.json` use the
/// same names, except `initialization` for `NETWORK_INIT` (`phase_json_name()`).
inline const char* stage_name(Pipeline_stage s)
{
  switch(s) {
  case Pipeline_stage::CONTEXT: return "context";
  case Pipeline_stage::TRIM_CURVES: return "trim_curves";
  case Pipeline_stage::FLOWLINES: return "flowlines";
  case Pipeline_stage::NETWORK_INIT: return "network_init";
  case Pipeline_stage::REFINEMENT: return "refinement";
  case Pipeline_stage::SIMPLIFICATION: return "simplification";
  case Pipeline_stage::LOCAL_OPTIMIZATION: return "local_optimization";
  case Pipeline_stage::PARALLEL_PAIR_CLEANUP: return "parallel_pair_cleanup";
  case Pipeline_stage::FINAL_SHORTENING: return "final_shortening";
  case Pipeline_stage::DONE: return "done";
  }
  return "unknown";
}

} // namespace FlowRep
} // namespace CGAL

#endif // CGAL_FLOWREP_PIPELINE_STAGE_H
