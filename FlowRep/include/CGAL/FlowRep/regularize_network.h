// SPDX-License-Identifier: GPL-3.0-or-later
// Copyright (c) 2026 The FlowRep developers.
#ifndef CGAL_FLOWREP_REGULARIZE_NETWORK_H
#define CGAL_FLOWREP_REGULARIZE_NETWORK_H

/// \file regularize_network.h
/// \ingroup PkgFlowRepRef
/// Stage 10 (thesis §4.5, doc/design_decisions.md, "Regularization and
/// re-alignment"): regularization of the curve geometry. Every curve gets a
/// polyline on the input surface, smoothed, with orthogonal crossings;
/// near-planar curves become planar and near-linear ones straight. The
/// edge-path network itself is not changed.

#include <CGAL/FlowRep/Curve_network.h>
#include <CGAL/FlowRep/internal/regularize_network_impl.h>

#include <cstddef>
#include <stdexcept>
#include <vector>

namespace CGAL {
namespace FlowRep {

/*!
  \ingroup PkgFlowRepRef
  Options of `regularize_network()`. Distances are in units of the mean edge
  length h of the mesh (`Mesh_context::mean_edge_length()`).
*/
struct Regularization_options
{
  /// Run the Gauss–Seidel smoother (§4.5). Default `true`.
  bool smooth = true;
  /// Maximum number of smoothing sweeps. Default 100.
  unsigned int max_iterations = 100;
  /// Step λ of a sweep: a point moves by λ × (its smoothing move), tangentially.
  /// Dimensionless, default 0.25 (the largest stable step of the fourth-order
  /// flow is 0.5), range (0, 1].
  double step = 0.25;
  /// Curvature-preserving smoothing: an interior point moves by its Laplacian
  /// *minus the mean Laplacian of its two curve neighbours* (a fourth-order
  /// flow; zero on curves of constant curvature). The thesis' plain rule
  /// (`false`: move towards the neighbours' average) is a discrete
  /// curve-shortening flow that slides closed loops towards geodesics (a torus
  /// parallel towards the equator) by about an edge length per 100 sweeps.
  /// Default `true`.
  bool curvature_preserving = true;
  /// Weight of the orthogonality pull on the curve vertices next to an X
  /// crossing (see `regularize_network()`), relative to the Laplacian target
  /// (weight 1). Dimensionless, default 1, 0 disables.
  double orthogonality_weight = 1.0;
  /// Stop smoothing when no vertex moved more than `tolerance` × h in a sweep. Default 1e-3.
  double tolerance = 1e-3;
  /// A smoothed vertex stays within `max_offset` × h of its mesh vertex (keeps
  /// the polyline next to its edge path, whatever the iteration count). Default 1.
  double max_offset = 1.0;
  /// Stair-stepped creases: a point inside a trim curve whose edge path
  /// zig-zags across a sharp crease (the crease line cuts a face next to it)
  /// moves onto the crease line, the intersection of the planes of the two
  /// sides, each straightened along a crease that curves (doc/design_decisions.md,
  /// "Stair-stepped creases in the regularization"), and where such a trim ends on the border, its end
  /// slides along the border towards the crease line (the border vertices it
  /// passes spread behind it); points where the path follows the crease,
  /// other trim ends and corners keep their positions, and so does every
  /// point where the two side planes turn by less than `crease_angle_deg`.
  /// Default `true`.
  bool fit_trim_creases = true;
  /// With `fit_trim_creases`: where the crease is rounded or beveled across
  /// the faces it cuts (a corner of a cut face off both side planes, whose
  /// intersection then lies off the surface), the point moves to the point of
  /// the surface nearest to that intersection in the cross-section through
  /// it, the side planes fitted over three vertex rings, where most faces
  /// there belong to a side and most of a side's faces lie on its plane
  /// (doc/design_decisions.md, "Rounded creases: the point of the surface
  /// nearest the flanks' line"). Default `true`.
  bool fit_rounded_trim_creases = true;
  /// See `fit_trim_creases`: the least turn between the two side planes, in
  /// degrees, for a point to move onto their intersection; the crease angle
  /// of the trim detector (`default_crease_angle_deg`, as
  /// `Trim_curve_options::dihedral_angle_deg` and `sharp_turn_deg`), so that
  /// the fit does not take the turn between the faces of a coarse smooth
  /// surface (22-36 degrees across a parallel of the jittered torus of the
  /// tests) for a crease. Default `default_crease_angle_deg` (45).
  double crease_angle_deg = default_crease_angle_deg;
  /// Replace near-planar flowlines by the intersection of their plane with the surface. Default `true`.
  bool make_planar = true;
  /// Near-planar: every point within `planarity_threshold` × h of the least-squares plane (§4.5). Default 0.5.
  double planarity_threshold = 0.5;
  /// Straighten near-linear open flowlines. Default `true`.
  bool straighten = true;
  /// Near-linear: every point within `linearity_threshold` × h of the least-squares line
  /// (§4.5); the straightened curve must also stay that close to the surface. Default 0.5.
  double linearity_threshold = 0.5;
  /// Maximum Gauss–Newton steps when moving a point onto plane ∩ surface. Default 50.
  unsigned int projection_iterations = 50;
  /// A planarized curve is accepted when all its points are within
  /// `planarity_tolerance` × h of its plane (and on the surface). Default 1e-4.
  double planarity_tolerance = 1e-4;
};

/// \ingroup PkgFlowRepRef
/// How a curve's regularized geometry was obtained.
enum class Regularized_shape
{
  TRIM,     ///< trim curve: its mesh vertex positions, but on the crease line where the path stair-steps across it (`fit_trim_creases`)
  SMOOTHED, ///< smoothed flowline (on the surface)
  PLANAR,   ///< near-planar flowline replaced by plane ∩ surface
  STRAIGHT  ///< near-linear open flowline replaced by straight segments (within `linearity_threshold` × h of the surface)
};

/// \ingroup PkgFlowRepRef
/// The regularized geometry of one curve.
template <class Point_3>
struct Regularized_curve
{
  Curve_kind kind = Curve_kind::FLOWLINE;            ///< kind of the network curve
  bool closed = false;                               ///< closed loop (first point not repeated)
  Regularized_shape shape = Regularized_shape::SMOOTHED; ///< how the geometry was obtained
  /// One point per vertex of the curve's edge path, in path order.
  std::vector<Point_3> points;
  /// Unit normal and offset of the plane n·x = d of a `PLANAR` curve (unset otherwise).
  double plane[4] = {0, 0, 0, 0};
};

/// \ingroup PkgFlowRepRef
/// Output of `regularize_network()`: a polyline per curve id.
template <class Point_3>
struct Regularized_network
{
  /// Indexed by curve id; ids that are not live curves of the network have no points.
  std::vector<Regularized_curve<Point_3>> curves;
  unsigned int iterations = 0;       ///< smoothing sweeps performed
  bool converged = false;            ///< the last sweep moved no point more than `tolerance` × h
  double last_max_displacement = 0;  ///< largest move of the last sweep, model units
  std::size_t planar_curves = 0;     ///< curves made planar
  std::size_t straight_curves = 0;   ///< curves straightened
  std::size_t rejected_planar = 0;   ///< near-planar curves whose plane ∩ surface could not be reached (left smoothed)

  /// `true` if `id` has a polyline.
  bool has_curve(std::size_t id) const { return id < curves.size() && !curves[id].points.empty(); }
  /// The polyline of curve `id` (precondition: `has_curve(id)`).
  const std::vector<Point_3>& polyline(std::size_t id) const { return curves[id].points; }
  /// All polylines indexed by curve id (empty for ids without a curve), the
  /// form the writers of `IO/write_network.h` and `IO/write_network_outputs.h` take.
  std::vector<std::vector<Point_3>> polylines() const
  {
    std::vector<std::vector<Point_3>> out;
    out.reserve(curves.size());
    for(const auto& c : curves)
      out.push_back(c.points);
    return out;
  }
};

/*!
  \ingroup PkgFlowRepRef

  Regularizes the geometry of `network` (thesis §4.5, doc/design_decisions.md,
  "Regularization and re-alignment").

  The points of the polylines are the network's mesh vertices; a mesh vertex
  used by several curves is one point shared by all of them, so the network
  stays connected. Trim curves, and every point on a trim curve, keep their
  positions, except that with `fit_trim_creases` the points of a trim whose
  edge path stair-steps across its crease move onto the crease line (step 0). Open-curve ends and junctions other than flowline crossings and
  flowline–flowline T's stay fixed too.

  0. *Stair-stepped creases* (`fit_trim_creases`): at a point inside one
     trim, off the mesh border, the faces near it are split by their normals
     into the two sides of the crease, each side is straightened along the
     crease by the bending of its face normals (a crease that curves along
     its line), and a plane is fitted robustly to each side's corners; if
     the planes turn by at least `crease_angle_deg`, no face near the point
     turns beyond them, each is flat against that turn, and their
     intersection line cuts a face near the point (corners on both sides of
     it) and every corner of such a face lies on a side plane (within the
     planes' scatter) and on no other trim, the point moves to
     its foot on the line (within 2 edge lengths of the trim, the line along
     the trim within 45°); where such a trim ends on the border (every other
     trim there a boundary), its end slides along the border (at most 2 edge
     lengths, not past a junction) to the point nearest the line, and the
     border points it passes are spread between it and the next one. Where
     a corner of such a face lies off both planes instead (a rounded or
     beveled crease cut through its faces), with `fit_rounded_trim_creases`
     the planes are fitted again over three vertex rings and the point moves
     to the point of the surface nearest their line in the cross-section
     through it. These points stay fixed for the steps below.
  1. *Smoothing* (Gauss–Seidel sweeps until no point moved more than
     `tolerance` × h, at most `max_iterations`):
     - a point inside a flowline (or the foot of a flowline–flowline T, which
       slides along the through curve) moves by λ × its Laplacian, the
       average of its two curve neighbours projected onto its tangent plane
       minus its position (§4.5); with `curvature_preserving` (default) minus
       the mean Laplacian of those neighbours, so that curves of constant
       curvature stay where they are; next to an X crossing, the move is
       averaged with the *orthogonality move* (weight `orthogonality_weight`)
       towards where the point would be if the four segments at the crossing
       were rotated about its normal to 90° spacing with the least total
       rotation;
     - an X crossing moves by λ towards the angle-equalising position of
       Zhou & Shimada (ref. [41] of the thesis, "An angle-based approach to
       two-dimensional mesh smoothing", 2000): the mean over its four
       neighbours N_j of the crossing rotated about N_j onto the bisector of
       the angle N_{j-1} N_j N_{j+1}, in the crossing's tangent plane;
     - every new position is clamped to `max_offset` × h from its mesh vertex
       and projected to the closest point of the input surface (AABB tree on a
       fan triangulation of the faces); tangent planes are those of the
       surface at the projected point (barycentric vertex normals).
  2. *Classification* on the smoothed geometry (§4.5): an open flowline of
     ≥ 3 points within `linearity_threshold` × h of its least-squares line is
     *near-linear*; any other flowline of ≥ 3 points within
     `planarity_threshold` × h of its least-squares plane is *near-planar*
     (the plane fit is constrained to pass through the curve's fixed points:
     through the one, or containing the line through the two farthest apart).
  3. *Planarization* of the near-planar curves: each point is moved onto
     plane ∩ surface by Gauss–Newton steps in the tangent plane of the
     closest surface triangle, each followed by a projection to the surface,
     so points stay *on* the surface (doc/design_decisions.md, "Regularization
     and re-alignment"; unlike a projection onto the plane); a point shared by
     two planar curves goes to the intersection of both planes with the surface.
     A curve whose points do not all reach its plane within
     `planarity_tolerance` × h, or move more than `planarity_threshold` × h
     (e.g. a plane tangent to the surface), is rejected and left smoothed, and
     the others are solved again.
  4. *Straightening* of the near-linear curves, after planarization so that
     shared points have their final positions: the curve becomes the straight
     segments between its *anchors* (its ends and the points it shares with
     other curves, which do not move), the other points keeping their
     arc-length fractions; rejected (left smoothed) if a point would leave the
     surface by more than `linearity_threshold` × h.

  \returns a polyline per curve id.
  \throws std::invalid_argument if `step` is not in (0, 1],
          `crease_angle_deg` not in [0, 180], or a threshold / tolerance is negative.
*/
template <class PolygonMesh, class VPM, class GT>
Regularized_network<typename Curve_network<PolygonMesh, VPM, GT>::Context::Point_3>
regularize_network(const Curve_network<PolygonMesh, VPM, GT>& network,
                   const Regularization_options& options = Regularization_options())
{
  if(!(options.step > 0 && options.step <= 1) || !(options.tolerance >= 0) ||
     !(options.max_offset >= 0) || !(options.planarity_threshold >= 0) || !(options.linearity_threshold >= 0) ||
     !(options.planarity_tolerance >= 0) || !(options.orthogonality_weight >= 0) ||
     !(options.crease_angle_deg >= 0 && options.crease_angle_deg <= 180))
    throw std::invalid_argument("regularize_network: invalid options");
  internal::Network_regularizer<Curve_network<PolygonMesh, VPM, GT>, Regularization_options,
                                Regularized_network<typename Curve_network<PolygonMesh, VPM, GT>::Context::Point_3>,
                                Regularized_shape>
      r(network, options);
  return r.run();
}

} // namespace FlowRep
} // namespace CGAL

#endif // CGAL_FLOWREP_REGULARIZE_NETWORK_H
