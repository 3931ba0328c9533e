// SPDX-License-Identifier: GPL-3.0-or-later
// Copyright (c) 2026 The FlowRep developers.
#ifndef CGAL_FLOWREP_TRIM_CURVE_OPTIONS_H
#define CGAL_FLOWREP_TRIM_CURVE_OPTIONS_H

/// \file Trim_curve_options.h
/// \ingroup PkgFlowRepRef
/// The types of `detect_trim_curves()` (stage 1 of the pipeline, thesis
/// §7.1.1): a trim curve, its options and its statistics.

#include <CGAL/FlowRep/Mesh_context.h>
#include <CGAL/FlowRep/compute_principal_curvatures.h>

#include <boost/graph/graph_traits.hpp>

#include <cstddef>
#include <vector>

namespace CGAL {
namespace FlowRep {

/// \ingroup PkgFlowRepRef
/// What made an edge a trim edge.
enum class Trim_source
{
  BOUNDARY, ///< an open boundary of the mesh
  CREASE,   ///< a sharp dihedral angle
  RIDGE     ///< a strong crest line of `CGAL::Ridge_approximation`, snapped to mesh edges
};

/*!
  \ingroup PkgFlowRepRef
  A trim curve: an ordered path of mesh edges.

  `halfedges[i]` runs from `vertices[i]` to `vertices[i + 1]` (to `vertices[0]`
  for the last one of a closed curve), so a closed curve has as many halfedges
  as vertices and an open one has one fewer. A closed curve repeats no vertex
  (`vertices.front() != vertices.back()`); when a loop passes through a corner
  (a vertex with more than two trim edges) it starts there.

  Boundary curves are oriented so that their halfedges are *not* border
  halfedges (the surface is to their left).
*/
template <class PolygonMesh>
struct Trim_curve
{
  /// The vertices in order; a closed curve does not repeat its first vertex.
  std::vector<typename boost::graph_traits<PolygonMesh>::vertex_descriptor> vertices;
  /// `halfedges[i]`: from `vertices[i]` to `vertices[i + 1]` (mod n if closed).
  std::vector<typename boost::graph_traits<PolygonMesh>::halfedge_descriptor> halfedges;
  /// Whether the curve is a loop.
  bool closed = false;
  /// The source of the majority of the curve's edges (ties: boundary, then crease, then ridge).
  Trim_source source = Trim_source::CREASE;
};

/*!
  \ingroup PkgFlowRepRef
  Options of `detect_trim_curves()`. Lengths are in units of the mean edge
  length `h` of the mesh; angles in degrees. The defaults are the values of
  doc/design_decisions.md, "Trim curves".
*/
struct Trim_curve_options
{
  /// Border edges are trim edges. Default `true`.
  bool boundaries = true;
  /// Edges whose dihedral angle deviates from flat by more than
  /// `dihedral_angle_deg` are trim edges. Default `true`.
  bool creases = true;
  /// Crease threshold: angle between the two face normals, in degrees (an edge
  /// is a crease when the angle is larger). Default `default_crease_angle_deg` (45).
  double dihedral_angle_deg = default_crease_angle_deg;
  /// Strong crest lines of Ridges_3 (snapped to mesh edges) are trim edges. Default `true`.
  bool ridges = true;
  /// A crest line is strong when its strength / length x `h` (its mean
  /// principal curvature in units of 1/h) is at least this. Default 0.6:
  /// a 90° turn spread over 2 edge rows measures about 0.79 (sharp), over
  /// 4 rows about 0.39 (smooth). Dimensionless.
  double ridge_strength_threshold = 0.6;
  /// A crest line needs at least this many points. Default 2.
  std::size_t min_ridge_points = 2;
  /// The snapping search stays within this many face rings of the edges a crest
  /// line crosses. Default 2.
  std::size_t snap_corridor_rings = 2;
  /// Spacing of the waypoints along a crest line between which shortest paths
  /// are computed, in units of `h`. Default 4.
  double snap_waypoint_spacing = 4;
  /// A run of at least `duplicate_min_edges` consecutive snapped ridge edges
  /// whose endpoints all lie within `duplicate_rings` face rings of a crease
  /// vertex is that crease found twice and is dropped (before corners are
  /// found). Default 1.
  std::size_t duplicate_rings = 1;
  /// See `duplicate_rings`. Shorter runs are where a ridge meets the crease
  /// (or a boundary) and are kept; short leftovers of a duplicate are removed
  /// as spurs afterwards. Default 3.
  std::size_t duplicate_min_edges = 3;
  /// Smeared creases: a snapped ridge path of which no single crease chain
  /// covers this share (edges within `duplicate_rings` of the chain) takes the
  /// place of the crease chains lying (by this share at least) within
  /// `duplicate_rings` of it, since a crease whose dihedral angles hover around
  /// the threshold is found in fragments while Ridges_3 finds it whole. A path
  /// covered by one crease chain is the duplicate instead (see
  /// `duplicate_rings`). Default 0.8.
  double crease_absorb_share = 0.8;
  /// The duplicate rule of `duplicate_rings` and `duplicate_min_edges` also
  /// applies along boundaries (a crest line hugging a border comes from the
  /// one-sided jet fit there, it is not a feature of its own). Default `true`.
  bool drop_ridges_near_boundary = true;
  /// Sharp at the mesh's resolution (doc/design_decisions.md, "Trims at the
  /// mesh's resolution"): a dihedral crease or a snapped crest line is kept
  /// only where, across a band of at most two edge rows, the surface normal
  /// turns by at least `sharp_turn_deg` and the turn per row is at least
  /// `sharp_contrast` times the largest turn of the row beside the band on
  /// either side (sampled along straightest walks across the candidate). This
  /// keeps creases and two-row bevels and rejects roundings over four or more
  /// rows and smooth features of high curvature (ears, legs, horns). Default `true`.
  bool sharp_at_resolution = true;
  /// Creases split over two edge rows (doc/design_decisions.md, "Creases
  /// split over two edge rows"): with `sharp_at_resolution`, an edge below
  /// `dihedral_angle_deg` but of at least `band_min_row_deg` whose turn
  /// together with a parallel row one face row away reaches
  /// `dihedral_angle_deg` is a crease candidate too when the parallel row
  /// turns less (one row per band, so that the crease is one path), and
  /// where the kept row switches the rung between the two rows joins them;
  /// it must pass the sharpness test, and, like a soft crease, lie between
  /// flat flanks (`sharp_flank_contrast`). Default `true` (QuadriFlow's vase:
  /// the shoulder crease one loop instead of a 17-edge piece; a bevel spread
  /// over three or four rows along stretches is joined through them by
  /// `band_strip_max_edges`; doc/design_decisions.md, "Creases split over two
  /// edge rows").
  bool crease_bands = true;
  /// See `crease_bands`: the smallest dihedral angle of an edge of a band, in
  /// degrees. Default 15 (a third of the crease angle: QuadriFlow splits the
  /// generated vase's 60-degree shoulder into rows of 20 to 37 degrees).
  double band_min_row_deg = 15;
  /// See `crease_bands`: a path of at most this many band candidates that the
  /// sharpness test drops between two free ends of the creases it keeps is
  /// kept when across every vertex of it a strip of up to three rows turns by
  /// `sharp_turn_deg` between flanks flat by `sharp_flank_contrast` (a crease
  /// that the mesh spreads over three or four rows along a stretch;
  /// doc/design_decisions.md, "Crease strips of up to three rows"). 0: never.
  /// Default 32 (the longest such stretch of QuadriFlow's beveled crease has
  /// 22 edges of the rim's 82).
  std::size_t band_strip_max_edges = 32;
  /// See `sharp_at_resolution`: the turn of the normal across the band, in
  /// degrees. Default `default_crease_angle_deg` (45).
  double sharp_turn_deg = default_crease_angle_deg;
  /// See `sharp_at_resolution`: band turn per row over the largest turn beside
  /// it. A uniform curvature gives 1, a 90° rounding over four rows 2, a
  /// crease or a two-row bevel between flat parts gives infinity. Default 3.
  double sharp_contrast = 3;
  /// Soft creases (doc/design_decisions.md, "Soft creases need flat flanks"):
  /// a snapped crest line, whose turn is spread over rows with no kink, is
  /// kept only along runs where the median, over their vertices, of the
  /// band's turn over the largest turn across a flank on either side (three
  /// rows, from two rows past the band) is at least this: a designed bevel
  /// lies between surfaces much flatter than itself, a smooth feature (spot's
  /// neck and the bases of its horns) between curved ones. Dihedral creases
  /// are kinks of the mesh and are not subject to it. 0: no such test.
  /// Default 10.
  double sharp_flank_contrast = 10;
  /// See `sharp_at_resolution`: a row of the cross-section is as wide as the
  /// candidate's edges there, but not narrower than this, in units of `h`
  /// (faces of tiny edges, as at the ends of a mesh of rulings, have normals
  /// too noisy to compare one by one). Default 0.25.
  double sharp_min_row = 0.25;
  /// Along a candidate, stretches of at most this many edges that fail the
  /// test between edges that pass are kept (the test is made along the
  /// crease, not edge by edge). Default 2.
  std::size_t sharp_max_gap = 2;
  /// Open chains with a free end and fewer edges than this are spurs and are
  /// dropped (boundary edges never are): no trim is shorter unless it closes a
  /// loop or links two trims. Chains shorter than 3 edges made only of snapped
  /// ridge edges are dropped whatever their ends. Default 5.
  std::size_t min_spur_edges = 5;
  /// Isolated kinks (doc/design_decisions.md, "Isolated kinks are not
  /// trims"): a crease or crest trim that touches no other trim and no
  /// boundary (both its ends are free) and has fewer edges than this is
  /// dropped, and so is a loop of trim edges that are the sides of one face (a
  /// face folded against its neighbours). A crease that fades out at both ends
  /// within a few rows between curved flanks is where the mesh kinks a smooth
  /// feature (QuadriFlow's spot: 5 to 10 edges at the leg and neck junctions),
  /// not a feature line; an open one between flat flanks (its median flank
  /// contrast, see `sharp_flank_contrast`, at least that threshold) is a piece
  /// of a crease found in pieces and stays. 0: no such test. Default 12.
  std::size_t min_isolated_edges = 12;
  /// Gaps of at most `gap_max_edges` edges are closed: between two free ends
  /// when the gap continues both pieces, and between a free end and a trim
  /// curve straight ahead of it (a T-junction missed by a gap). Default `true`.
  bool close_gaps = true;
  /// The longest gap closed, in edges. Default 2.
  std::size_t gap_max_edges = 2;
  /// Gaps are counted in edges of the trim they continue: no gap edge is
  /// longer than this times the trim edge at the free end (the oloid's long
  /// rulings between the short edges of its creases are no gap). Default 3.
  double gap_max_edge_ratio = 3;
  /// Collinearity of a gap: the maximum turn, in degrees, at every vertex of
  /// the gap path (its ends included). Default 30.
  double gap_max_turn_deg = 30;
  /// Stair-stepped creases (doc/design_decisions.md, "Stair-stepped creases"):
  /// a gap may also zig-zag as long as it keeps to the corridor of the trim it
  /// continues, whose direction is taken over this many of its edges. 0: gaps
  /// are straight. Default 4.
  std::size_t gap_corridor_span = 4;
  /// See `gap_corridor_span`: the half-width of the corridor, in mean edge
  /// lengths of the trim's last `gap_corridor_span` edges. Default 0.75.
  double gap_corridor_width = 0.75;
  /// Folded faces (doc/design_decisions.md, "Stair-stepped creases"): where
  /// the crease forks around one face into two chains joining the same two
  /// corners (a crease through two opposite corners of a face folds it along
  /// its diagonal, and both paths around it carry the crease), the chain of
  /// the smaller mean dihedral angle is dropped, so the crease is one trim.
  /// Default `true`.
  bool unfold_faces = true;
  /// Row notches (doc/design_decisions.md, "A row switch and back is a
  /// notch"): where a trim leaves its edge row through a rung, runs at most
  /// this many edges along the parallel row and comes back through a second
  /// rung, around a strip of quads that turns less from the surface beyond
  /// the row it runs on than from that beyond the row it left, it takes the
  /// strip's other side instead. 0: never. Default 4: on QuadriFlow's beveled
  /// crease its top rim's trim comes within 0.61 edge lengths of the crease
  /// ring (1.27 with 0), and no other corpus or bundled network changes.
  std::size_t notch_max_edges = 4;
  /// Jet fitting (degrees 4 / 4 by default) and its thread count, used by the
  /// overloads that compute the curvatures themselves.
  Principal_curvature_options curvature;
};

/// \ingroup PkgFlowRepRef
/// Counters filled by `detect_trim_curves()` when asked (for diagnostics and tests).
struct Trim_curve_statistics
{
  std::size_t boundary_edges = 0;         ///< border edges
  std::size_t crease_edges = 0;           ///< dihedral creases, after their own spurs were dropped
  std::size_t ridge_lines = 0;            ///< crest lines found by Ridges_3
  std::size_t strong_ridge_lines = 0;     ///< ... of which strong enough
  double max_ridge_measure = 0;           ///< largest strength / length x h over all crest lines with enough points
  std::size_t snapped_ridge_edges = 0;    ///< distinct edges of the snapped strong lines
  std::size_t duplicate_ridge_edges = 0;  ///< ... dropped as a crease (or boundary) found twice
  std::size_t absorbed_crease_edges = 0;  ///< crease fragments replaced by a ridge path (smeared creases)
  std::size_t band_edges = 0;              ///< crease candidates of two-row bands (`Trim_curve_options::crease_bands`)
  std::size_t band_rungs = 0;               ///< ... of which rungs joining the two rows where the kept row switches
  std::size_t band_strip_edges = 0;        ///< ... unsharp, kept as stretches of crease strips (`Trim_curve_options::band_strip_max_edges`)
  std::size_t curved_band_edges = 0;       ///< ... sharp, dropped between curved flanks (`Trim_curve_options::sharp_flank_contrast`)
  std::size_t unsharp_crease_edges = 0;   ///< dihedral crease edges that failed the sharpness test
  std::size_t unsharp_ridge_edges = 0;    ///< snapped ridge edges that failed it (or the flank test of soft creases)
  std::size_t gaps_closed = 0;            ///< gaps closed
  std::size_t spur_edges_removed = 0;     ///< edges of dropped spurs
  std::size_t unfolded_edges = 0;         ///< edges of the weaker chain around a folded face, dropped (`unfold_faces`)
  std::size_t notch_rungs_removed = 0;    ///< rungs of row notches taken out, 2 per notch (`notch_max_edges`)
  std::size_t isolated_edges_removed = 0; ///< edges of dropped isolated kinks (see `Trim_curve_options::min_isolated_edges`)
  std::size_t invalid_curvature_vertices = 0; ///< vertices where jet fitting failed
  bool ridges_ok = true;                  ///< false if no safe input for Ridges_3 could be made (no ridges then)
};

} // namespace FlowRep
} // namespace CGAL

#endif // CGAL_FLOWREP_TRIM_CURVE_OPTIONS_H
