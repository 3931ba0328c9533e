// SPDX-License-Identifier: GPL-3.0-or-later
// Copyright (c) 2026 The FlowRep developers.
#ifndef CGAL_FLOWREP_REMESH_CURVATURE_ALIGNED_H
#define CGAL_FLOWREP_REMESH_CURVATURE_ALIGNED_H

/// \file remesh_curvature_aligned.h
/// \ingroup PkgFlowRepRef
/// Stage 0 of the pipeline for meshes whose edges do not follow the curvature:
/// a curvature-aligned quad-dominant remesh after Instant Meshes (Jakob,
/// Tarini, Panozzo, Sorkine-Hornung, "Instant Field-Aligned Meshes", SIGGRAPH
/// Asia 2015), with the orientation field pulled towards the principal
/// directions (doc/design_decisions.md, "Curvature-aligned remeshing").

#include <CGAL/FlowRep/Mesh_context.h>
#include <CGAL/FlowRep/compute_principal_curvatures.h>
#include <CGAL/FlowRep/detect_trim_curves.h>
#include <CGAL/FlowRep/internal/remesh_preparation.h>
#include <CGAL/FlowRep/internal/instant_field_extraction.h>
#include <CGAL/FlowRep/internal/instant_field_solver.h>

#include <CGAL/Named_function_parameters.h>
#include <CGAL/Polygon_mesh_processing/orient_polygon_soup.h>
#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>
#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/named_params_helper.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstddef>
#include <string>
#include <utility>
#include <vector>

namespace CGAL {
namespace FlowRep {

/// \ingroup PkgFlowRepRef
/// Which edges of the input `remesh_curvature_aligned()` holds as creases
/// (boundaries always are).
enum class Remesh_crease_source
{
  /// The trim curves of `detect_trim_curves()` on the input, with
  /// `Curvature_aligned_remeshing_options::trim_curves` (the default): the
  /// features FlowRep's stage 1 keeps, not the isolated kinks it rejects: the
  /// edges of its crease trims, and the sharp edges (`crease_angle_deg`)
  /// connected through sharp edges to a vertex within two rings of a trim.
  TRIM_CURVES,
  /// The edges whose dihedral angle exceeds
  /// `Curvature_aligned_remeshing_options::crease_angle_deg`
  /// (`CGAL::Polygon_mesh_processing::detect_sharp_edges`).
  SHARP_EDGES
};

/*!
  \ingroup PkgFlowRepRef
  Options of `remesh_curvature_aligned()`. Lengths are in model units.
*/
struct Curvature_aligned_remeshing_options
{
  /// Type `double`, default 0: edge length of the output (the lattice spacing
  /// of the position field); 0 means the mean edge length of the input, or, on
  /// a mesh of slivers (where the edge length of a regular face of the input's
  /// mean face area is below half the mean edge length), that shorter length,
  /// so that the output keeps about the input's number of faces
  /// (doc/design_decisions.md, "Curvature-aligned remeshing").
  double target_edge_length = 0;
  /// Type `std::size_t`, default 0: when `target_edge_length` is 0, the number
  /// of faces the output should have, about: the lattice spacing is then
  /// sqrt(A / N), A the input's area, so that N quads of that edge cover it
  /// (a remesher's usual face target, e.g. QuadriFlow's); 0 means the default
  /// spacing above (doc/design_decisions.md, "Curvature-aligned remeshing:
  /// the default resolution").
  std::size_t target_face_count = 0;
  /// Type `double`, default 0.8: the input is first remeshed isotropically
  /// (`CGAL::Polygon_mesh_processing::isotropic_remeshing`) at this fraction of
  /// the target edge length; the fields live on that mesh (see
  /// doc/design_decisions.md, "Curvature-aligned remeshing", for the value).
  double working_edge_ratio = 0.8;
  /// Type `unsigned`, default 3: iterations of the isotropic remeshing.
  unsigned cleanup_iterations = 3;
  /// Type `Remesh_crease_source`, default `TRIM_CURVES`: the creases, hard
  /// constraints of the isotropic clean-up and of both fields like the
  /// boundaries, are the sharp features of the input that its trims
  /// (`trim_curves`) pass (`TRIM_CURVES`), or all its sharp edges (`SHARP_EDGES`)
  /// (doc/design_decisions.md, "Remesh creases are the trim detector's").
  Remesh_crease_source crease_source = Remesh_crease_source::TRIM_CURVES;
  /// The trim detector's options with `crease_source` `TRIM_CURVES`: the
  /// defaults of stage 1 (`Curve_network_options::trim_curves`). Setting
  /// `creases` and `ridges` off leaves the boundaries only.
  Trim_curve_options trim_curves;
  /// Type `double`, default 40: edges whose dihedral angle exceeds this (in
  /// degrees) are sharp (`CGAL::Polygon_mesh_processing::detect_sharp_edges`):
  /// creases with `crease_source` `SHARP_EDGES`; with `TRIM_CURVES`, those
  /// connected through sharp edges to a trim (on a mesh of slivers, whose
  /// decimation merges edges, to a vertex of the decimated mesh on a trim of the
  /// input); 180: no sharp edge.
  double crease_angle_deg = 40;
  /// Type `double`, default 1: strength of the pull of the orientation field
  /// towards the principal direction. At a vertex of anisotropy a (see
  /// `anisotropy_floor`) the pull weighs `curvature_pull` x min(1, a /
  /// `anisotropy_saturation`) times as much as all its neighbours together. 0
  /// gives the plain smooth field of Instant Meshes.
  double curvature_pull = 1;
  /// Type `double`, default 0.3: the anisotropy at and above which the pull has
  /// its full strength; 0 makes the pull proportional to the anisotropy
  /// (doc/design_decisions.md, "Curvature pull from smoothed curvature tensors").
  double anisotropy_saturation = 0.3;
  /// Type `bool`, default `true`: within `curvature.min_rings` +
  /// `curvature_smoothing` rings of a vertex off the creases whose own fit has
  /// a curvature κ with κ ℓ >= 0.4 (ℓ its mean edge length), the pull of a vertex is scaled
  /// by min(1, θ / (κ' ℓ / 2)), θ the largest angle between its normal and its
  /// faces' normals, κ' its largest smoothed principal curvature: a vertex
  /// whose faces are coplanar (a flat cap beside a bevel, whose curvature the
  /// fit takes from its farther rings) is left to the smoothing; `false` keeps
  /// the pull everywhere (doc/design_decisions.md, "No curvature pull where the
  /// one-ring is flat").
  bool flat_one_ring_release = true;
  /// Type `int`, default 2: passes of one-ring averaging of the jet-fitted
  /// curvature tensors (not across creases) before the principal direction and
  /// the anisotropy of the pull are taken from them; 0 uses each vertex's own fit.
  int curvature_smoothing = 2;
  /// Type `double`, default 1: the anisotropy of a vertex is
  /// |k1 - k2| / max(|k1| + |k2|, `anisotropy_floor` / D), D the bounding-box
  /// diagonal, so that it is near 1 on cylinder-like parts, near 0 at umbilics
  /// and on flat parts (whose fitted curvatures are noise).
  double anisotropy_floor = 1;
  /// Type `int`, default 10: Gauss-Seidel sweeps of the orientation field per hierarchy level.
  int orientation_iterations = 10;
  /// Type `int`, default 10: Gauss-Seidel sweeps of the position field per hierarchy level.
  int position_iterations = 10;
  /// Type `std::size_t`, default 5: extracted faces with more sides are split,
  /// into quads along their shortest free diagonals where possible.
  std::size_t max_face_degree = 5;
  /// Type `int`, default 2: tangential relaxation sweeps of the extracted vertices
  /// (each moves half-way to the mean of its neighbours and is projected back).
  int relaxation_iterations = 2;
  /// Type `unsigned`, default 0: threads of the field sweeps and of the
  /// projection onto the input; 0 means all cores. The output does not depend on it.
  unsigned threads = 0;
  /// The jet fit of the principal directions on the working mesh; default a
  /// cubic jet (`jet_degree` = `monge_degree` = 3) over at least two rings
  /// (`min_rings` = 2): smoother directions than the quartic one-ring fit, at
  /// less cost (doc/design_decisions.md, "Curvature-aligned remeshing: extraction clean-up and defaults").
  Principal_curvature_options curvature = default_curvature();

  /// The default of `curvature`.
  static Principal_curvature_options default_curvature()
  {
    Principal_curvature_options o;
    o.jet_degree = o.monge_degree = 3;
    o.min_rings = 2;
    return o;
  }
};

/// \ingroup PkgFlowRepRef
/// Outcome of `remesh_curvature_aligned()`.
enum class Remeshing_status
{
  SUCCESS,          ///< the output is a valid polygon mesh
  EMPTY_INPUT,      ///< the input has no face
  INVALID_INPUT,    ///< not a valid polygon mesh, non-manifold, or non-finite coordinates
  EXTRACTION_FAILED ///< the extracted faces do not form a valid polygon mesh (the output is untouched)
};

/// \ingroup PkgFlowRepRef
/// What `remesh_curvature_aligned()` did.
struct Curvature_aligned_remeshing_result
{
  Remeshing_status status = Remeshing_status::SUCCESS; ///< see `Remeshing_status`
  std::string message;                                 ///< why it failed (empty on success)
  double target_edge_length = 0;                       ///< the lattice spacing used
  std::size_t working_vertices = 0;                    ///< vertices of the mesh the fields live on
  /// Edges of that mesh held as creases (`Curvature_aligned_remeshing_options::crease_source`), boundaries not counted.
  std::size_t crease_edges = 0;
  std::size_t hierarchy_levels = 0;                    ///< levels of the multiresolution hierarchy
  std::size_t faces = 0;                               ///< faces of the output
  std::size_t quads = 0;                               ///< quadrilaterals among them
  std::size_t triangles = 0;                           ///< triangles among them
  std::size_t irregular_vertices = 0; ///< interior vertices of valence != 4, border vertices of valence != 3
  std::size_t border_edges = 0;       ///< boundary edges of the output
  double seconds = 0;                 ///< wall-clock time of the call
  double seconds_preparation = 0;     ///< of which: checks, isotropic remeshing, AABB tree
  double seconds_fields = 0;          ///< of which: curvature, hierarchy, both fields
  double seconds_extraction = 0;      ///< of which: extraction, projection, output mesh
  /// Share of quadrilaterals among the faces, in [0, 1].
  double quad_share() const { return faces == 0 ? 0.0 : double(quads) / double(faces); }
  /// `true` when `status` is `SUCCESS`.
  bool ok() const { return status == Remeshing_status::SUCCESS; }
};

/*!
  \ingroup PkgFlowRepRef
  What a caller of `remesh_curvature_aligned()` may already have computed on
  its input, handed over so that the remesher does not compute it again (the
  named parameter `CGAL::parameters::remeshing_precomputed()`); both
  are optional (null: the remesher computes what it needs itself) and only
  read when `Curvature_aligned_remeshing_options::crease_source` is
  `TRIM_CURVES`. They must outlive the call.

  The remesher detects the trims on its copy of the input, whose vertex of
  index i is the input's of index i and whose faces are the input's in their
  order; for a `CGAL::Surface_mesh` built from a polygon soup (as
  `read_mesh()` builds it) the copy has the input's halfedge layout, so the
  input's trims and jet fit are the copy's, bit for bit (doc/design_decisions.md,
  "Remesh creases are the trim detector's").
*/
template <class PolygonMesh, class GeomTraits = typename Mesh_context<PolygonMesh>::Geom_traits>
struct Remeshing_precomputed
{
  /// The jet fit of the input (`compute_principal_curvatures()`, one entry per
  /// vertex) with options equal to `Curvature_aligned_remeshing_options::trim_curves.curvature`
  /// up to `threads` (`same_jet_fit()`), e.g. the one `prepare_input()` measured
  /// the alignment with; the trim detector takes it instead of fitting (read
  /// when `trim_curves.ridges` is set and `trim_curves` below is null).
  const Principal_curvatures<PolygonMesh, GeomTraits>* curvatures = nullptr;
  /// The trim curves of the input (`detect_trim_curves()` with
  /// `Curvature_aligned_remeshing_options::trim_curves`), e.g. those of stage 1
  /// of a network computed on it; they replace the remesher's detection.
  const std::vector<Trim_curve<PolygonMesh>>* trim_curves = nullptr;
};

namespace internal {

// The tag of the named parameter `CGAL::parameters::remeshing_precomputed()`.
// CGAL 5.5's `Named_function_parameters` takes its chaining members from CGAL's
// own list of tags, so a FlowRep tag has the free function (below) only, and
// its two-argument form to join the others.
enum remeshing_precomputed_t { remeshing_precomputed };

} // namespace internal
} // namespace FlowRep

namespace parameters {

/*!
  \ingroup PkgFlowRepRef
  The named parameter `remeshing_precomputed` of `CGAL::FlowRep::remesh_curvature_aligned()`:
  what is known of the input already (`CGAL::FlowRep::Remeshing_precomputed`). The
  struct is copied; what its pointers point to must outlive the call.
*/
template <class PolygonMesh, class GeomTraits>
Named_function_parameters<FlowRep::Remeshing_precomputed<PolygonMesh, GeomTraits>,
                          FlowRep::internal::remeshing_precomputed_t>
remeshing_precomputed(const FlowRep::Remeshing_precomputed<PolygonMesh, GeomTraits>& known)
{
  return Named_function_parameters<FlowRep::Remeshing_precomputed<PolygonMesh, GeomTraits>,
                                   FlowRep::internal::remeshing_precomputed_t>(known);
}

/*!
  \ingroup PkgFlowRepRef
  `remeshing_precomputed(known)` joined to the named parameters `np`, e.g.
  `remeshing_precomputed(known, CGAL::parameters::vertex_point_map(vpm))`.
*/
template <class PolygonMesh, class GeomTraits, class T, class Tag, class Base>
Named_function_parameters<FlowRep::Remeshing_precomputed<PolygonMesh, GeomTraits>,
                          FlowRep::internal::remeshing_precomputed_t, Named_function_parameters<T, Tag, Base>>
remeshing_precomputed(const FlowRep::Remeshing_precomputed<PolygonMesh, GeomTraits>& known,
                      const Named_function_parameters<T, Tag, Base>& np)
{
  return Named_function_parameters<FlowRep::Remeshing_precomputed<PolygonMesh, GeomTraits>,
                                   FlowRep::internal::remeshing_precomputed_t,
                                   Named_function_parameters<T, Tag, Base>>(known, np);
}

} // namespace parameters

namespace FlowRep {
namespace internal {

// Face and vertex counts of the output (Curvature_aligned_remeshing_result).
template <class Mesh>
void count_remeshed_elements(const Mesh& m, Curvature_aligned_remeshing_result& r)
{
  r.faces = r.quads = r.triangles = r.irregular_vertices = r.border_edges = 0;
  for(auto e : edges(m))
    r.border_edges += CGAL::is_border(e, m);
  for(auto f : faces(m)) {
    const std::size_t d = CGAL::halfedges_around_face(halfedge(f, m), m).size();
    ++r.faces;
    r.quads += d == 4;
    r.triangles += d == 3;
  }
  for(auto v : vertices(m)) {
    const std::size_t valence = CGAL::degree(v, m);
    r.irregular_vertices += CGAL::is_border(v, m) ? valence != 3 : valence != 4;
  }
}

// For every vertex of the working mesh: the sum of the unit directions of its
// border halfedges (zero off the boundary), which tells the extraction the walk
// around a hole from a face beside it (select_faces()).
inline std::vector<Eigen_vec3> border_directions(const Remesh_work::Mesh& m)
{
  std::vector<Eigen_vec3> dir(num_vertices(m), Eigen_vec3::Zero());
  for(auto h : halfedges(m)) {
    if(!m.is_border(h))
      continue;
    const Eigen_vec3 d = to_vec3(m.point(target(h, m))) - to_vec3(m.point(source(h, m)));
    const double len = d.norm();
    if(!(len > 0))
      continue;
    dir[source(h, m).idx()] += d / len;
    dir[target(h, m).idx()] += d / len;
  }
  return dir;
}

// The lattice spacing when the caller gives none: sqrt(area / N) for a face target
// N (N quads of edge h cover the area N h^2); else the input's mean edge length,
// unless its faces are slivers (a strip mesh whose long edges would give a handful
// of faces), then the edge length of a regular face of its mean face area
// (doc/design_decisions.md, "Curvature-aligned remeshing" and "Curvature-aligned
// remeshing: the default resolution").
inline double default_target_edge_length(const Remesh_work& work, std::size_t target_face_count)
{
  if(target_face_count > 0)
    return std::sqrt(work.input_area / double(target_face_count));
  return is_sliver_mesh(work) ? work.input_face_edge : work.input_mean_edge;
}

} // namespace internal

/*!
  \ingroup PkgFlowRepRef

  Remeshes the manifold polygon mesh `input` into a quad-dominant mesh whose
  edges follow the principal curvature directions where the curvature is
  anisotropic, written to `output` (which is cleared first; it is left
  untouched when the call fails).

  The steps (Jakob et al. 2015; doc/design_decisions.md, "Curvature-aligned remeshing"):
  -# the input is triangulated and isotropically remeshed at
     `working_edge_ratio` times the target edge length, creases
     (`crease_source`: by default the edges of the input's trim curves,
     `detect_trim_curves()`) and boundaries kept;
  -# principal directions by jet fitting (`compute_principal_curvatures()`);
  -# a 4-RoSy orientation field, smoothed extrinsically (§4) on a
     multiresolution hierarchy (§6), pulled towards the principal directions
     in proportion to the anisotropy, held along creases and boundaries;
  -# a 4-PoSy position field of spacing `target_edge_length` (§5), whose
     lattice origins stay on creases and boundaries;
  -# the graph extraction (§7): edges whose lattice offset is zero are
     collapsed, unit offsets become edges, and the faces are the face walks of
     that graph;
  -# the new vertices are projected onto the input surface (an `AABB_tree`)
     or onto the crease they belong to.

  The result does not depend on a thread count (`threads`,
  `curvature.threads`): the jet fits are independent, the field sweeps are
  Gauss-Seidel by colour classes, and the projections are independent.

  The named parameter `remeshing_precomputed` hands over the input's jet fit or
  trim curves if the caller has them (`Remeshing_precomputed`); the remesh is
  the same as without.

  \tparam PolygonMesh a model of `MutableFaceGraph` (e.g. `CGAL::Surface_mesh`);
          `output` is written through its internal vertex point map.

  \cgalNamedParamsBegin
    \cgalParamNBegin{vertex_point_map}
      \cgalParamDescription{a property map associating points to the vertices of `input`}
      \cgalParamDefault{`boost::get(CGAL::vertex_point, input)`}
    \cgalParamNEnd
    \cgalParamNBegin{remeshing_precomputed}
      \cgalParamDescription{what is known of `input` already, a `Remeshing_precomputed<PolygonMesh>`
        (`CGAL::parameters::remeshing_precomputed()`)}
      \cgalParamDefault{nothing: the remesher computes what it needs}
    \cgalParamNEnd
  \cgalNamedParamsEnd
*/
template <class PolygonMesh, class NamedParameters = parameters::Default_named_parameters>
Curvature_aligned_remeshing_result
remesh_curvature_aligned(const PolygonMesh& input, PolygonMesh& output,
                         const Curvature_aligned_remeshing_options& options = Curvature_aligned_remeshing_options(),
                         const NamedParameters& np = parameters::default_values())
{
  using VPM = typename CGAL::GetVertexPointMap<PolygonMesh, NamedParameters>::const_type;
  using parameters::choose_parameter;
  using parameters::get_parameter;
  const auto start = std::chrono::steady_clock::now();
  auto since = [](std::chrono::steady_clock::time_point t) {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - t).count();
  };
  const VPM vpm = choose_parameter(get_parameter(np, internal_np::vertex_point), get_const_property_map(vertex_point, input));
  const Remeshing_precomputed<PolygonMesh> precomputed =
      choose_parameter(get_parameter(np, internal::remeshing_precomputed), Remeshing_precomputed<PolygonMesh>());

  Curvature_aligned_remeshing_result result;
  auto fail = [&](Remeshing_status status, std::string why) {
    result.status = status;
    result.message = "remesh_curvature_aligned: " + std::move(why);
    result.seconds = since(start);
    return result;
  };

  internal::Remesh_work work;
  std::string why;
  const Trim_curve_options* trims =
      options.crease_source == Remesh_crease_source::TRIM_CURVES ? &options.trim_curves : nullptr;
  const int input_code = internal::copy_and_check_input(input, vpm, trims, precomputed, work, why);
  if(input_code != 0)
    return fail(input_code == 1 ? Remeshing_status::EMPTY_INPUT : Remeshing_status::INVALID_INPUT, why);
  result.target_edge_length = options.target_edge_length > 0
                                  ? options.target_edge_length
                                  : default_target_edge_length(work, options.target_face_count);
  if(!internal::prepare_working_mesh(work, result.target_edge_length, options, why))
    return fail(Remeshing_status::INVALID_INPUT, why);
  result.seconds_preparation = since(start);
  const auto fields_start = std::chrono::steady_clock::now();

  // The fields, solved again (a few rounds at most) after splitting the crease
  // and boundary edges whose ends round to lattice points two apart, so that
  // no lattice point of a crease is left without a vertex (skipped_crease_edges()).
  std::vector<internal::Field_level> levels;
  std::vector<char> on_border;
  internal::Worker_pool pool(internal::resolve_thread_count(options.threads));
  for(int round = 0;; ++round) {
    levels.assign(1, internal::Field_level());
    internal::make_finest_level(work, options, levels[0], on_border, pool);
    internal::build_hierarchy(levels, 64);
    internal::solve_orientation_field(levels, options.orientation_iterations, pool);
    internal::solve_position_field(levels, options.position_iterations, result.target_edge_length, pool);
    if(round == 3)
      break;
    const auto skipped = internal::skipped_crease_edges(work, levels[0], result.target_edge_length);
    if(skipped.empty())
      break;
    internal::split_skipped_crease_edges(work, skipped);
  }
  const std::vector<internal::Eigen_vec3> border_dir = internal::border_directions(work.mesh);
  result.working_vertices = num_vertices(work.mesh);
  result.crease_edges = work.crease_edges;
  result.hierarchy_levels = levels.size();

  result.seconds_fields = since(fields_start);
  const auto extraction_start = std::chrono::steady_clock::now();
  internal::Extracted_mesh extracted =
      internal::extract_lattice_mesh(levels[0], result.target_edge_length, on_border, border_dir,
                                     options.max_face_degree, pool);
  internal::project_onto_input(work, levels[0], extracted, pool);
  internal::relax_extracted_mesh(work, levels[0], extracted, options.relaxation_iterations, pool);

  PolygonMesh remeshed;
  if(!internal::soup_to_mesh(extracted, remeshed, why))
    return fail(Remeshing_status::EXTRACTION_FAILED, why);
  output = std::move(remeshed);
  internal::count_remeshed_elements(output, result);
  result.seconds_extraction = since(extraction_start);
  result.seconds = since(start);
  return result;
}

/*!
  \ingroup PkgFlowRepRef

  How far the edges of `pm` are from the principal directions: the mean, over
  the ends of every edge, of the angle (in degrees, in [0, 45]) between the edge
  (projected into the tangent plane) and the nearer principal direction,
  weighted by the anisotropy |k1 - k2| / max(|k1| + |k2|, 1 / D) of that end
  (D the bounding-box diagonal), with the curvatures of
  `compute_principal_curvatures(ctx, options)`. About 22.5 for edges unrelated
  to the curvature, 0 for a mesh gridded by its lines of curvature; 0 when no
  vertex is anisotropic.
*/
template <class PolygonMesh, class VertexPointMap, class GeomTraits>
double curvature_alignment_deg(const Mesh_context<PolygonMesh, VertexPointMap, GeomTraits>& ctx,
                               const Principal_curvature_options& options = Principal_curvature_options())
{
  return curvature_alignment_deg(ctx, compute_principal_curvatures(ctx, options));
}

/*!
  \ingroup PkgFlowRepRef
  Same as above, with the curvatures of `ctx`'s mesh already fitted (e.g. by
  `compute_principal_curvatures(ctx)`, one entry per vertex).
*/
template <class PolygonMesh, class VertexPointMap, class GeomTraits>
double curvature_alignment_deg(
    const Mesh_context<PolygonMesh, VertexPointMap, GeomTraits>& ctx,
    const Principal_curvatures<PolygonMesh, typename Mesh_context<PolygonMesh, VertexPointMap, GeomTraits>::Geom_traits>&
        curvatures)
{
  const PolygonMesh& pm = ctx.mesh();
  const double floor_curvature = 1.0 / CGAL::to_double(ctx.bbox_diagonal());
  const double to_deg = 180.0 / std::acos(-1.0);
  double sum = 0, weights = 0;
  for(auto h : halfedges(pm)) {
    const auto v = source(h, pm);
    if(!curvatures.is_valid(v))
      continue;
    const double k1 = CGAL::to_double(curvatures.k1(v)), k2 = CGAL::to_double(curvatures.k2(v));
    const double w = std::abs(k1 - k2) / (std::max)(std::abs(k1) + std::abs(k2), floor_curvature);
    const auto d = ctx.point(target(h, pm)) - ctx.point(v);
    const double x = std::abs(CGAL::to_double(d * curvatures.d1(v))), y = std::abs(CGAL::to_double(d * curvatures.d2(v)));
    if(!(x + y > 0))
      continue;
    const double angle = std::atan2(y, x) * to_deg;
    sum += w * (std::min)(angle, 90.0 - angle);
    weights += w;
  }
  return weights > 0 ? sum / weights : 0.0;
}

} // namespace FlowRep
} // namespace CGAL

#endif // CGAL_FLOWREP_REMESH_CURVATURE_ALIGNED_H
