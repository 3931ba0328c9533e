// SPDX-License-Identifier: GPL-3.0-or-later
// Copyright (c) 2026 The FlowRep developers.
#ifndef CGAL_FLOWREP_PREPARE_INPUT_H
#define CGAL_FLOWREP_PREPARE_INPUT_H

/// \file prepare_input.h
/// \ingroup PkgFlowRepRef
/// Before stage 1: decides whether a mesh is fit for FlowRep as it is (a
/// curvature-aligned, quad-dominant mesh, thesis §3.1) or must first be remeshed
/// with `remesh_curvature_aligned()`, and does it (doc/design_decisions.md,
/// "When the input is remeshed"); `remesh_after_network()` remeshes a mesh kept
/// as it is whose network broke the d_max promise (doc/design_decisions.md,
/// "Remeshing after the network"). `project_onto_surface()` brings curves
/// computed on the remeshed mesh back onto the input surface.

#include <CGAL/FlowRep/Mesh_context.h>
#include <CGAL/FlowRep/compute_principal_curvatures.h>
#include <CGAL/FlowRep/internal/surface_projection.h>
#include <CGAL/FlowRep/remesh_curvature_aligned.h>

#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>
#include <CGAL/boost/graph/helpers.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstddef>
#include <cstdio>
#include <exception>
#include <optional>
#include <string>
#include <thread>
#include <utility>
#include <vector>

namespace CGAL {
namespace FlowRep {

/// \ingroup PkgFlowRepRef
/// When `prepare_input()` remeshes (`flowrep --remesh`).
enum class Remesh_policy
{
  AUTO,   ///< when the mesh has too few quads or its edges do not follow the curvature (the default)
  ALWAYS, ///< every mesh
  NEVER   ///< no mesh: the input is used as it is
};

/// \ingroup PkgFlowRepRef
/// The command-line spelling of `p`: `auto`, `always` or `never`.
inline const char* to_string(Remesh_policy p)
{
  switch(p) {
  case Remesh_policy::AUTO: return "auto";
  case Remesh_policy::ALWAYS: return "always";
  case Remesh_policy::NEVER: return "never";
  }
  return "unknown";
}

/*!
  \ingroup PkgFlowRepRef
  Options of `prepare_input()`.
*/
struct Input_preparation_options
{
  /// Type `Remesh_policy`, default `AUTO`.
  Remesh_policy remesh = Remesh_policy::AUTO;
  /// Type `double`, default 0.5: `AUTO` remeshes a mesh whose share of
  /// quadrilaterals among its faces is below this.
  double min_quad_share = 0.5;
  /// Type `double`, degrees, default 17.5: `AUTO` remeshes a mesh whose
  /// `curvature_alignment_deg()` exceeds this. The generated curvature-aligned
  /// meshes measure below 2.5, Crane's quad meshes of spot and the oloid 14.6 to 17;
  /// quad meshes from cross-field remeshers range from 0.5 (where their field happens
  /// to follow the curvature) to 19 (doc/evaluation.md, "Input alignment";
  /// doc/design_decisions.md, "When the input is remeshed").
  double max_alignment_deg = 17.5;
  /// Type `double`, % of the bounding-box diagonal, default 2: a remeshed mesh
  /// farther than this from the input (`hausdorff_percent_diag`) is refused as a
  /// failed remesh, e.g. a tetrahedron collapsed by a lattice spacing as long as its edges.
  double max_hausdorff_percent = 2.0;
  /// Type `bool`, default `true`: under `AUTO`, a mesh kept as it is whose
  /// network then breaks the d_max promise (a region with d_c >= d_max, Eq. 4.1)
  /// is remeshed and its network computed again (`remesh_after_network()`;
  /// doc/design_decisions.md, "Remeshing after the network").
  bool remesh_when_network_fails = true;
  /// The jet fit of the alignment measure (the same as stage 1's by default).
  Principal_curvature_options curvature;
  /// The remesher's options (target edge length, crease angle, ...).
  Curvature_aligned_remeshing_options remeshing;
};

/// \ingroup PkgFlowRepRef
/// What `prepare_input()` measured and did.
struct Input_preparation_result
{
  bool remeshed = false;     ///< `true` when the output mesh is the one to use
  std::string reason;        ///< why it was (or was not) remeshed, one sentence
  double quad_share = 0;     ///< share of quadrilaterals among the input's faces, in [0, 1]
  double alignment_deg = 0;  ///< `curvature_alignment_deg()` of the input
  /// The remesher's report (`status`, counts, times); meaningful when it ran.
  Curvature_aligned_remeshing_result remeshing;
  double alignment_deg_after = 0; ///< `curvature_alignment_deg()` of the remeshed mesh
  /// Two-sided distance between the input and the remeshed surfaces, in % of the
  /// input's bounding-box diagonal: the largest distance of a sample (every vertex and
  /// face centroid) of either mesh to the other surface.
  double hausdorff_percent_diag = 0;
  double seconds = 0; ///< wall-clock time of the call (measure and remesh)
  /// Regions with d_c >= d_max in the network of the mesh as it is, when
  /// `remesh_after_network()` remeshed because of them; 0 otherwise.
  std::size_t regions_above_dmax_before = 0;
  /// Why the remesh failed (the remesher's message, or the distance to the input
  /// above `max_hausdorff_percent`); empty on success.
  std::string message;
  /// `false` when the remesh failed; `remeshed` is then left untouched.
  bool ok() const { return message.empty(); }
};

/// \ingroup PkgFlowRepRef
/// The jet fit (`compute_principal_curvatures()` with `Input_preparation_options::curvature`)
/// that `prepare_input()` and `remesh_after_network()` make for the alignment measure,
/// handed on so that stage 1 need not fit the same mesh again (empty: none).
template <class PolygonMesh>
using Prepared_curvatures =
    std::optional<Principal_curvatures<PolygonMesh, typename Mesh_context<PolygonMesh>::Geom_traits>>;

namespace internal {

template <class PolygonMesh>
double quad_share(const PolygonMesh& pm)
{
  std::size_t quads = 0, all = 0;
  for(auto f : faces(pm)) {
    ++all;
    quads += CGAL::halfedges_around_face(halfedge(f, pm), pm).size() == 4;
  }
  return all == 0 ? 0.0 : double(quads) / double(all);
}

// Largest distance of the vertices and face centroids of `from` to the surface of `to`.
// A sample nearer to the triangle of the last measured closest point than the largest
// distance so far is nearer to the surface too, so it cannot change the maximum and is
// not measured (one point-triangle distance instead of a tree search); the margins (a
// billionth of the distance and of the diagonal) are far above the rounding of either
// distance, so the result is the same, bit for bit, as measuring every sample.
template <class PolygonMesh, class VPM, class GT>
double max_sample_distance(const Mesh_context<PolygonMesh, VPM, GT>& from,
                           const Surface_projector<typename Mesh_context<PolygonMesh, VPM, GT>::Geom_traits>& to)
{
  using Point = typename Mesh_context<PolygonMesh, VPM, GT>::Point_3;
  const PolygonMesh& pm = from.mesh();
  const double slack = 1e-9 * CGAL::to_double(from.bbox_diagonal());
  double d = 0;
  std::size_t last = 0; // triangle of the last measured closest point
  bool measured = false;
  auto sample = [&](const Point& p) {
    if(measured && to.distance_to_triangle(p, last) < d * (1 - 1e-9) - slack)
      return;
    d = (std::max)(d, to.distance(p, last));
    measured = true;
  };
  for(auto v : vertices(pm))
    sample(from.point(v));
  for(auto f : faces(pm)) {
    double x = 0, y = 0, z = 0;
    std::size_t n = 0;
    for(auto h : CGAL::halfedges_around_face(halfedge(f, pm), pm)) {
      const Point& p = from.point(target(h, pm));
      x += CGAL::to_double(p.x());
      y += CGAL::to_double(p.y());
      z += CGAL::to_double(p.z());
      ++n;
    }
    sample(Point(x / double(n), y / double(n), z / double(n)));
  }
  return d;
}

// Remeshes `ctx`'s mesh into `remeshed` and measures the result into `r`
// (alignment after, two-sided distance); sets `r.message` and leaves `remeshed`
// as it was when the remesher fails or its surface is farther than
// `max_hausdorff_percent` from the input. On success `curvatures` (if given)
// receives the jet fit of `remeshed` that the alignment was measured with.
// `precomputed`: what the remesher may take instead of computing it on the input.
template <class PolygonMesh>
void remesh_and_check(const Mesh_context<PolygonMesh>& ctx, PolygonMesh& remeshed,
                      const Input_preparation_options& options, Input_preparation_result& r,
                      Prepared_curvatures<PolygonMesh>* curvatures,
                      const Remeshing_precomputed<PolygonMesh>& precomputed)
{
  const PolygonMesh& input = ctx.mesh();
  PolygonMesh out;
  r.remeshing = remesh_curvature_aligned(input, out, options.remeshing, parameters::remeshing_precomputed(precomputed));
  if(!r.remeshing.ok()) {
    r.message = r.remeshing.message;
    return;
  }
  const Mesh_context<PolygonMesh> out_ctx(out);
  // The distance of the output's samples to the input (its own tree) is measured
  // on a second thread while this one fits the output's jets and measures the
  // other way; each side is computed as it would be alone, so the result is the
  // same for every thread count.
  using GT = typename Mesh_context<PolygonMesh>::Geom_traits;
  double to_input = 0;
  std::exception_ptr to_input_error;
  auto measure_to_input = [&] {
    try {
      const Surface_projector<GT> on_input(input, get(CGAL::vertex_point, input));
      to_input = max_sample_distance(out_ctx, on_input);
    } catch(...) {
      to_input_error = std::current_exception();
    }
  };
  std::thread to_input_thread;
  if(resolve_thread_count(options.curvature.threads) > 1)
    to_input_thread = std::thread(measure_to_input);
  else
    measure_to_input();
  struct Joiner // joined however this function ends
  {
    std::thread& t;
    ~Joiner()
    {
      if(t.joinable())
        t.join();
    }
  } joiner{to_input_thread};
  auto out_curvatures = compute_principal_curvatures(out_ctx, options.curvature);
  r.alignment_deg_after = curvature_alignment_deg(out_ctx, out_curvatures);
  const Surface_projector<GT> on_output(out, get(CGAL::vertex_point, out));
  const double to_output = max_sample_distance(ctx, on_output);
  if(to_input_thread.joinable())
    to_input_thread.join();
  if(to_input_error)
    std::rethrow_exception(to_input_error);
  const double d = (std::max)(to_output, to_input);
  r.hausdorff_percent_diag = 100 * d / CGAL::to_double(ctx.bbox_diagonal());
  if(!(r.hausdorff_percent_diag <= options.max_hausdorff_percent)) {
    char buffer[256];
    std::snprintf(buffer, sizeof buffer,
                  "the remeshed surface is %.3g %% of the diagonal from the input, more than %.3g %% (%zu faces; "
                  "the input may be too coarse for the target edge length %.3g)",
                  r.hausdorff_percent_diag, options.max_hausdorff_percent, r.remeshing.faces,
                  r.remeshing.target_edge_length);
    r.message = buffer;
    return;
  }
  remeshed = std::move(out);
  if(curvatures != nullptr) // indexed by vertex index: the same after the move
    curvatures->emplace(std::move(out_curvatures));
}

} // namespace internal

/*!
  \ingroup PkgFlowRepRef

  Makes `input` fit for FlowRep: measures its share of quads and how far its
  edges are from the principal directions (`curvature_alignment_deg()`), and,
  as `options.remesh` says, remeshes it into `remeshed` with
  `remesh_curvature_aligned()` (`AUTO`: when the quad share is below
  `min_quad_share` or the alignment above `max_alignment_deg`).

  The pipeline then runs on `result.remeshed ? remeshed : input`. `remeshed` is
  written only when the remesher ran and succeeded; on a failure
  (`!result.ok()`, the reason in `result.message`: the remesher failed, or its
  mesh is farther than `max_hausdorff_percent` from the input) it is left as it
  was: never a partial mesh.

  `curvatures` (if given) receives the jet fit of the mesh the pipeline is to
  run on, made for the alignment measure: of `remeshed` when it was remeshed
  (`result.remeshed && result.ok()`), of `input` otherwise; with the same
  `Principal_curvature_options` (`same_jet_fit()`) stage 1 may take it
  (`compute_curve_network_hierarchy()`). The remesher's trim detector takes the
  same fit of `input` when it is made with the same options
  (`Curvature_aligned_remeshing_options::trim_curves.curvature`, `same_jet_fit()`).

  \code
  Mesh input, remeshed;              // input read with read_mesh()
  auto prep = prepare_input(input, remeshed);
  if(!prep.ok()) { std::cerr << prep.message; return 1; }
  const Mesh& mesh = prep.remeshed ? remeshed : input;
  Curve_network_result<Mesh> result;
  compute_curve_network(mesh, result);
  // curves on `mesh`; project_onto_surface(input, polylines) puts them on the input
  \endcode

  \tparam PolygonMesh a model of `MutableFaceGraph` (e.g. `CGAL::Surface_mesh`)
          with its internal vertex point map.
*/
template <class PolygonMesh>
Input_preparation_result prepare_input(const PolygonMesh& input, PolygonMesh& remeshed,
                                       const Input_preparation_options& options = Input_preparation_options(),
                                       Prepared_curvatures<PolygonMesh>* curvatures = nullptr)
{
  const auto start = std::chrono::steady_clock::now();
  Input_preparation_result r;
  const Mesh_context<PolygonMesh> ctx(input);
  r.quad_share = internal::quad_share(input);
  auto input_curvatures = compute_principal_curvatures(ctx, options.curvature);
  r.alignment_deg = curvature_alignment_deg(ctx, input_curvatures);
  char buffer[160];
  switch(options.remesh) {
  case Remesh_policy::NEVER:
    r.reason = "--remesh never";
    break;
  case Remesh_policy::ALWAYS:
    r.remeshed = true;
    r.reason = "--remesh always";
    break;
  case Remesh_policy::AUTO:
    if(r.quad_share < options.min_quad_share) {
      r.remeshed = true;
      std::snprintf(buffer, sizeof buffer, "%.1f %% quads, fewer than %.0f %%", 100 * r.quad_share,
                    100 * options.min_quad_share);
    } else if(r.alignment_deg > options.max_alignment_deg) {
      r.remeshed = true;
      std::snprintf(buffer, sizeof buffer, "edges %.2f deg off the principal directions, more than %.2f deg",
                    r.alignment_deg, options.max_alignment_deg);
    } else {
      std::snprintf(buffer, sizeof buffer, "%.1f %% quads, edges %.2f deg off the principal directions (at most %.2f)",
                    100 * r.quad_share, r.alignment_deg, options.max_alignment_deg);
    }
    r.reason = buffer;
    break;
  }
  if(r.remeshed) {
    // the remesher's trim detector takes the fit of the alignment measure when it is the same fit
    Remeshing_precomputed<PolygonMesh> precomputed;
    if(same_jet_fit(options.curvature, options.remeshing.trim_curves.curvature))
      precomputed.curvatures = &input_curvatures;
    internal::remesh_and_check(ctx, remeshed, options, r, curvatures, precomputed);
  }
  if(curvatures != nullptr && !(r.remeshed && r.ok()))
    curvatures->emplace(std::move(input_curvatures));
  r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return r;
}

/// \ingroup PkgFlowRepRef
/// Sets `r.regions_above_dmax_before` to `regions_above_dmax` and `r.reason` to
/// the sentence of `remesh_after_network()` for it, `prepare` being what that
/// call was given: for a remesh made before that number was known (with any
/// other nonzero number; the remesh does not depend on it), e.g. `flowrep`'s,
/// started beside the optimizer of the network on the mesh as it is
/// (doc/design_decisions.md, "Remeshing beside the first network").
inline void set_regions_above_dmax_before(Input_preparation_result& r, const Input_preparation_result& prepare,
                                          std::size_t regions_above_dmax)
{
  r.regions_above_dmax_before = regions_above_dmax;
  char buffer[200];
  std::snprintf(buffer, sizeof buffer,
                "the network of the mesh as it is left %zu region(s) with d_c >= d_max (%s)", regions_above_dmax,
                prepare.reason.c_str());
  r.reason = buffer;
}

/*!
  \ingroup PkgFlowRepRef

  The second, result-based criterion of `AUTO` (doc/design_decisions.md,
  "Remeshing after the network"): `prepare` is what `prepare_input()` returned
  for `input`, and `regions_above_dmax` the number of regions whose d_c stayed
  at or above d_max (Eq. 4.1) in the network computed on `input` as it is. When
  the policy is `AUTO`, `remesh_when_network_fails` is set, `input` was kept
  (`!prepare.remeshed`, `prepare.ok()`) and that number is not 0, the mesh is
  remeshed into `remeshed` as `prepare_input()` would, with `reason` saying why,
  and the network is to be computed again on `remeshed`. Otherwise nothing is
  done and the result is `prepare` with `remeshed` false, also when `prepare`
  itself had remeshed: `remeshed` says whether this call remeshed. When it
  remeshed successfully, `curvatures` (if given) receives the jet fit of
  `remeshed`, as in `prepare_input()`. `precomputed` hands the remesher what
  is known of `input` already (`Remeshing_precomputed`), e.g. the trim curves
  of stage 1 of that network when its `Curve_network_options::trim_curves` are
  `options.remeshing.trim_curves`; the remesh is the same as without.

  The measures of `prepare_input()` (quad share, alignment) cannot tell a quad
  mesh whose cross field only nearly follows the curvature from one that follows
  it: QuadriFlow's torus measures 10 degrees, its rounded box 2 degrees, Crane's
  spot 15; their networks can: the first two have no flowline at all.
*/
template <class PolygonMesh>
Input_preparation_result remesh_after_network(const PolygonMesh& input, PolygonMesh& remeshed,
                                              const Input_preparation_result& prepare,
                                              std::size_t regions_above_dmax,
                                              const Input_preparation_options& options = Input_preparation_options(),
                                              Prepared_curvatures<PolygonMesh>* curvatures = nullptr,
                                              const Remeshing_precomputed<PolygonMesh>& precomputed =
                                                  Remeshing_precomputed<PolygonMesh>())
{
  Input_preparation_result r = prepare;
  if(options.remesh != Remesh_policy::AUTO || !options.remesh_when_network_fails || prepare.remeshed ||
     !prepare.ok() || regions_above_dmax == 0)
  {
    r.remeshed = false; // nothing done here, also when `prepare` had remeshed already
    return r;
  }
  const auto start = std::chrono::steady_clock::now();
  r.remeshed = true;
  set_regions_above_dmax_before(r, prepare, regions_above_dmax);
  const Mesh_context<PolygonMesh> ctx(input);
  internal::remesh_and_check(ctx, remeshed, options, r, curvatures, precomputed);
  r.seconds = prepare.seconds + std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return r;
}

/*!
  \ingroup PkgFlowRepRef
  Moves every point of `polylines` to the closest point of the surface of
  `surface` (an `AABB_tree` on its faces, fanned into triangles): curves
  computed on the remeshed mesh of `prepare_input()` then lie on the input.
*/
template <class PolygonMesh, class Point>
void project_onto_surface(const PolygonMesh& surface, std::vector<std::vector<Point>>& polylines)
{
  using GT = typename Mesh_context<PolygonMesh>::Geom_traits;
  const internal::Surface_projector<GT> projector(surface, get(CGAL::vertex_point, surface));
  if(projector.empty())
    return;
  for(std::vector<Point>& line : polylines)
    for(Point& p : line)
      p = projector.project(p);
}

} // namespace FlowRep
} // namespace CGAL

#endif // CGAL_FLOWREP_PREPARE_INPUT_H
