// SPDX-License-Identifier: GPL-3.0-or-later
// Copyright (c) 2026 The FlowRep developers.
#ifndef CGAL_FLOWREP_NETWORK_OPTIMIZER_OPTIONS_H
#define CGAL_FLOWREP_NETWORK_OPTIMIZER_OPTIONS_H

/// \file Network_optimizer_options.h
/// \ingroup PkgFlowRepRef
/// Options and report of the network optimization (stages 6–9, thesis chapter 7):
/// `Curve_network_options::optimizer` and `Curve_network_result::optimizer_report()`.

#include <CGAL/FlowRep/Pipeline_stage.h>

#include <cstddef>
#include <string>
#include <vector>

namespace CGAL {
namespace FlowRep {

/*!
  \ingroup PkgFlowRepRef
  State of the network after one phase of the network optimization (the
  diagnostics of `flowrep --verbose`); `Pipeline_progress::network` hands it to
  the progress callback.
*/
struct Optimizer_phase_statistics
{
  /// Which phase just ended: `NETWORK_INIT` (the network of the trim curves, §7.1.1)
  /// to `FINAL_SHORTENING`.
  Pipeline_stage phase = Pipeline_stage::NETWORK_INIT;
  std::size_t flowlines = 0;      ///< flowline curves in the network
  std::size_t trim_curves = 0;    ///< trim curves in the network
  std::size_t regions = 0;        ///< regions (cycles)
  double max_region_error = 0;    ///< max d_c over all regions, degrees
  double energy = 0;              ///< E_N = Σ cost(f) over the network flowlines (Eq. 4.1), degrees; 0 unless `compute_energy`
  double seconds = 0;             ///< wall-clock time of the phase
  /// `true` if the phase stopped at its iteration cap with work possibly left undone:
  /// refinement after `max_refinement_rounds` with regions still uncovered; simplification
  /// with the priority queue non-empty after `(items + 1) × max_queue_pops_per_flowline`
  /// pops; local optimisation when its last allowed pass (`max_local_optimization_passes`)
  /// still swapped; parallel-pair clean-up when its last allowed round
  /// (`max_parallel_cleanup_rounds_per_flowline × (flowlines + 1)`) still removed a
  /// flowline. Always `false` for the initialization and the final shortening (one pass each).
  bool hit_cap = false;
};

/*!
  \ingroup PkgFlowRepRef
  Options of the network optimization, stages 8–9 (`Curve_network_options::optimizer`).
  Angles in degrees, distances in mean edge lengths h (`Mesh_context::mean_edge_length()`).
  The descriptiveness threshold d_max is not here: it is `Curve_network_options::d_max`,
  and the progress callback is `Curve_network_options::progress`.
*/
struct Network_optimizer_options
{
  /// A region without any interior vertex (a strip one face wide) receives no
  /// normal prediction, so its d_c would be 0 whatever its shape; with this
  /// set, its d_c is at least the §5.1 planarity fallback (largest angle between
  /// a face normal and the mean face normal). Without it, the simplification
  /// can strip a dense network down to one-face-wide strips that it can never
  /// simplify further (e.g. a spheroid's pole-to-pole lunes). Default `true`.
  bool strip_regions_use_fallback = true;

  /// Refinement rounds at most (§7.1.2). Each round adds at least one candidate
  /// flowline, so the refinement always terminates; this only bounds the time. Default 64.
  std::size_t max_refinement_rounds = 64;

  /// Fallback of the refinement when no candidate splits an uncovered region
  /// (e.g. a whole torus): add the crossing flowlines coarse to fine, in
  /// farthest-point order per strand (1, 2, 4, … per strand), until every region
  /// made from the old one is covered, then `coarse_to_fine_extra_levels` finer
  /// levels; instead of every crossing flowline at once (doc/design_decisions.md,
  /// "Network optimizer"). Default `true`; `false` adds them all (the dense
  /// network of a 30K-face torus then has one region per face).
  bool coarse_to_fine_fallback = true;
  /// Finer levels the coarse-to-fine fallback adds once every region is
  /// covered, so that the simplification still has a choice (each level doubles
  /// the flowlines per strand). Default 3 (with 1 the perturbed torus keeps more
  /// than half of its dense network, with 2 its curve count strays from the
  /// clean torus' by more than 20 %; doc/design_decisions.md).
  std::size_t coarse_to_fine_extra_levels = 3;

  /// Run the simplification (§7.2.1, §7.2.2). Default `true`.
  bool simplify = true;
  /// Form composite flowlines before simplifying (§7.2.2). Default `true`.
  bool use_composites = true;
  /// Two flowline ends at the same vertex are compatible (composite, or joined at a
  /// valence-2 joint) when the angle between their tangents, taken pointing away
  /// from the vertex, is above this. Degrees; default 90 ("obtuse", §7.2.2).
  double composite_min_angle = 90.0;
  /// A valence-2 join (§7.2.1) is refused when the joined flowline has completed a
  /// turn of a spiral (§6.2.2): a chain of at most this many quad-opposite steps links
  /// two of its edges farther apart along it, traversed the same way
  /// (doc/design_decisions.md, "Joins do not wind spirals up"). Steps; default 64, as
  /// `Flowline_extraction_options::spiral_chain_limit`; 0 turns the check off.
  std::size_t spiral_chain_limit = 64;
  /// A flowline that is one turn of a spiral (§6.2.2: its two ends are the two ends
  /// of a mesh edge that it steps across, the last edge and the first on the two
  /// sides of it, and the reliable flowlines of its strand go on past both ends)
  /// and whose ends are both dangling is closed through that edge instead of being
  /// shortened to its nearest intersections (§7.2.1), which would open a gap in the
  /// cycle it describes (doc/design_decisions.md, "Spiral turns closed across their
  /// seam"). Default true; false restores the shortening.
  bool close_spiral_seams = true;
  /// Two open flowlines that meet end to end at a valence-2 joint, do not join
  /// (the turns of a spiral split there, §6.2.2) and whose ends cannot be shortened
  /// within d_max, have their common end moved along the path the two form to the
  /// nearest vertex on another curve at the end of the final shortening (§7.2.3,
  /// after the fragment clean-up; counted in `final_shortenings`), where
  /// neither part runs beside itself: the network's edges stay, the joint becomes a
  /// crossing (doc/design_decisions.md, "Spiral splits slide to a crossing").
  /// Default true; false leaves the joint.
  bool slide_spiral_joints = true;
  /// Arc length over which end tangents are averaged. Mean edge lengths; default 5 (§6.2.1).
  double tangent_length = 5.0;
  /// Bound on priority-queue pops per flowline in the simplification (stale
  /// re-evaluations included); guarantees termination. `Optimizer_phase_statistics::hit_cap`
  /// says when the queue was not empty at the cap. Default 16 (values below 1 count as 1).
  std::size_t max_queue_pops_per_flowline = 16;

  /// Run the local optimisation (§7.2.3). Default `true`.
  bool local_optimization = true;
  /// Full passes of local optimisation at most; a pass that swaps nothing ends it.
  /// `Optimizer_phase_statistics::hit_cap` says when the last allowed pass still swapped
  /// (or the cap is 0). Default 8.
  std::size_t max_local_optimization_passes = 8;
  /// A swap must lower E_N by more than this (degrees) to be accepted. Default 1e-6.
  double energy_tolerance = 1e-6;

  /// Threads that compute, ahead of the costs and d_max checks of the
  /// simplification and the local optimisation, the d_c of the regions and
  /// merged regions they will ask for; 0 means all cores
  /// (`std::thread::hardware_concurrency()`), as for every parallel stage of the
  /// package (`Principal_curvature_options::threads`). The result does not
  /// depend on it (every such d_c is a deterministic function of the network).
  /// Default 0 (`flowrep --threads` sets it).
  unsigned threads = 0;

  /// After the final shortening, open flowlines with fewer mesh edges than
  /// this are removed when every region stays below d_max (fragments; see
  /// doc/design_decisions.md, "No fragments"); 0 or 1 turns it off. Default 5.
  std::size_t min_flowline_edges = 5;
  /// Run the parallel-pair clean-up (§7.2.3). Default `true`.
  bool parallel_pair_cleanup = true;
  /// Two network flowlines are a close parallel pair when at least half of the
  /// vertices of the shorter one lie within this distance of the other. Mean edge
  /// lengths; default 2 (§7.2.3).
  double parallel_pair_distance = 2.0;
  /// A flowline of such a pair is removed when max d_c of the affected regions
  /// grows by less than this fraction. Default 0.2 (20 %, §7.2.3).
  double parallel_pair_tolerance = 0.2;
  /// The parallel-pair clean-up keeps every region it touches below d_max
  /// (thesis Eq. 4.1) instead of letting it reach (1 + tolerance) · d_max as
  /// §7.2.3 allows (doc/design_decisions.md, "The d_max promise kept").
  /// Default `true`.
  bool parallel_pair_keeps_d_max = true;
  /// Rounds of the parallel-pair clean-up at most, per network flowline (+ 1) at
  /// its start: each round removes at most one flowline and rescans the pairs;
  /// `Optimizer_phase_statistics::hit_cap` says when the last allowed round still
  /// removed one. 0 skips the clean-up (and sets `hit_cap`). Default 4.
  std::size_t max_parallel_cleanup_rounds_per_flowline = 4;

  /// Run the final shortening pass (§7.2.3). Default `true`.
  bool final_shortening = true;

  /// Compute E_N after each phase for the statistics (costs one tentative removal per
  /// flowline when the traits use dominance; not counted in the phase times).
  /// Default `false` (`flowrep --verbose` turns it on).
  bool compute_energy = false;
};

/*!
  \ingroup PkgFlowRepRef
  One region of the final network whose d_c is not below d_max, and why.
*/
struct Optimizer_region_note
{
  std::size_t representative_face = 0; ///< index of one face of the region (`Mesh_context::index(f)`)
  std::size_t faces = 0;               ///< face count of the region
  double error = 0;                    ///< its d_c, degrees
  std::string reason;                  ///< "no flowline left to add" or "parallel-pair clean-up"
};

/*!
  \ingroup PkgFlowRepRef
  What the network optimization did (`Curve_network_result::optimizer_report()`):
  per-phase statistics and the diagnostics of `flowrep --verbose`.
*/
struct Network_optimizer_report
{
  std::vector<Optimizer_phase_statistics> phases; ///< one entry per phase that ran
  std::size_t refinement_rounds = 0;              ///< rounds the refinement took
  bool refinement_complete = true;                ///< `false` if some region stayed uncovered after refinement
  std::size_t dense_flowlines = 0;                ///< flowlines in the dense (refined) network
  std::size_t composites = 0;                     ///< composite flowlines formed before the simplification
  std::size_t removals = 0;                       ///< flowlines (or composites) removed by the simplification
  std::size_t rejected_removals = 0;              ///< removal attempts undone because they violated d_max
  std::size_t swaps = 0;                          ///< accepted local-optimisation swaps
  std::size_t parallel_removals = 0;              ///< flowlines removed by the parallel-pair clean-up
  std::size_t parallel_pairs_kept = 0;            ///< close parallel pairs seen and left (neither removal allowed), last round
  std::size_t final_shortenings = 0;              ///< ends moved by the final shortening (§7.2.3), spiral joints slid to a crossing included
  std::size_t fragment_removals = 0;              ///< flowlines shorter than `min_flowline_edges` removed after it
  /// Regions of the final network with d_c >= d_max, each with its reason.
  std::vector<Optimizer_region_note> regions_above_threshold;
  /// Representative faces of the regions the parallel-pair clean-up merged (they may reach
  /// (1 + tolerance) · d_max); map them with `Curve_network::region_of()`.
  std::vector<std::size_t> parallel_cleanup_faces;
  /// `true` if any phase stopped at its iteration cap (`Optimizer_phase_statistics::hit_cap`).
  bool hit_cap() const
  {
    for(const Optimizer_phase_statistics& s : phases)
      if(s.hit_cap)
        return true;
    return false;
  }
  /// The statistics of phase `p`, or `nullptr` if it did not run.
  const Optimizer_phase_statistics* phase(Pipeline_stage p) const
  {
    for(const Optimizer_phase_statistics& s : phases)
      if(s.phase == p)
        return &s;
    return nullptr;
  }
};

} // namespace FlowRep
} // namespace CGAL

#endif // CGAL_FLOWREP_NETWORK_OPTIMIZER_OPTIONS_H
