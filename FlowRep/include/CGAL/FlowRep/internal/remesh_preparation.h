// SPDX-License-Identifier: GPL-3.0-or-later
// Copyright (c) 2026 The FlowRep developers.
#ifndef CGAL_FLOWREP_INTERNAL_REMESH_PREPARATION_H
#define CGAL_FLOWREP_INTERNAL_REMESH_PREPARATION_H

// The CGAL side of remesh_curvature_aligned(): input checks, the working mesh
// (triangulated, isotropically remeshed with creases and boundaries kept), the
// finest field level with its constraints and curvature pull, the projection
// of the extracted vertices onto the input, and the output mesh.

#include <CGAL/FlowRep/Mesh_context.h>
#include <CGAL/FlowRep/compute_principal_curvatures.h>
#include <CGAL/FlowRep/internal/instant_field_extraction.h>
#include <CGAL/FlowRep/internal/instant_field_solver.h>
#include <CGAL/FlowRep/internal/remesh_creases.h>
#include <CGAL/FlowRep/internal/remesh_curvature_pull.h>

#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/AABB_triangle_primitive.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/detect_features.h>
#include <CGAL/Polygon_mesh_processing/manifoldness.h>
#include <CGAL/Polygon_mesh_processing/measure.h>
#include <CGAL/Polygon_mesh_processing/orient_polygon_soup.h>
#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>
#include <CGAL/Polygon_mesh_processing/remesh.h>
#include <CGAL/Polygon_mesh_processing/repair.h>
#include <CGAL/Polygon_mesh_processing/repair_polygon_soup.h>
#include <CGAL/Polygon_mesh_processing/triangulate_faces.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/Surface_mesh_simplification/Policies/Edge_collapse/Bounded_normal_change_filter.h>
#include <CGAL/Surface_mesh_simplification/Policies/Edge_collapse/Edge_length_cost.h>
#include <CGAL/Surface_mesh_simplification/Policies/Edge_collapse/Edge_length_stop_predicate.h>
#include <CGAL/Surface_mesh_simplification/edge_collapse.h>
#include <CGAL/boost/graph/helpers.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <exception>
#include <iterator>
#include <memory>
#include <stdexcept>
#include <string>
#include <thread>
#include <utility>
#include <vector>

namespace CGAL {
namespace FlowRep {
namespace internal {

// What the steps of the remesher share.
struct Remesh_work
{
  using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
  using Mesh = CGAL::Surface_mesh<Kernel::Point_3>;
  using Triangle = Kernel::Triangle_3;
  using Primitive = CGAL::AABB_triangle_primitive<Kernel, std::vector<Triangle>::const_iterator>;
  using Tree = CGAL::AABB_tree<CGAL::AABB_traits<Kernel, Primitive>>;

  Mesh input;                  // the input, triangulated
  Mesh mesh;                   // the working mesh the fields live on
  std::vector<char> is_crease; // by edge index of `mesh`: crease or boundary edge
  // The trim detector's options when the creases come from its trims (null: the
  // dihedral angle of `crease_angle_deg`), and the input's trims (remesh_creases.h).
  const Trim_curve_options* trim_options = nullptr;
  Remesh_trims trims;
  std::size_t crease_edges = 0; // edges of `mesh` held as creases, boundaries not counted
  double input_mean_edge = 0;
  // The edge length of a regular face of the input's mean area (faces weighted by
  // their degree): sqrt(total area / sum over faces of the area of a regular face
  // of unit edge and the same degree).
  double input_face_edge = 0;
  double input_area = 0; // the input's surface area
  double diagonal = 0;
  std::vector<Triangle> surface; // the triangles the output is projected onto (collect_projection_surface)
  std::unique_ptr<Tree> tree;    // on `surface`
};

inline Eigen_vec3 to_vec3(const Remesh_work::Kernel::Point_3& p) { return Eigen_vec3(p.x(), p.y(), p.z()); }

// What is_polygon_soup_a_polygon_mesh() would say of the faces `polygons` of
// the valid polygon mesh `pm`, in linear time: a halfedge graph has manifold,
// consistently oriented edges by construction, so what it can still hold is a
// face through a vertex twice or a vertex pinched between several umbrellas.
template <class PolygonMesh>
bool is_manifold_halfedge_graph(const PolygonMesh& pm, const std::vector<std::vector<std::size_t>>& polygons)
{
  std::vector<std::size_t> sorted;
  for(const auto& polygon : polygons) {
    sorted.assign(polygon.begin(), polygon.end());
    std::sort(sorted.begin(), sorted.end());
    if(std::adjacent_find(sorted.begin(), sorted.end()) != sorted.end())
      return false;
  }
  // a halfedge into every umbrella of every pinched vertex
  std::vector<typename boost::graph_traits<PolygonMesh>::halfedge_descriptor> pinched;
  CGAL::Polygon_mesh_processing::non_manifold_vertices(pm, std::back_inserter(pinched));
  return pinched.empty();
}

// The trims of `copy`, the copy of `input` whose vertex of index i is the
// vertex of `input` of index i in `vim` (copy_and_check_input()), detected
// with `options`: the caller's trims of `input` (`pre.trim_curves`) if it has
// them, else those detected on `copy` with the caller's jet fit of `input`
// (`pre.curvatures`) if it has one, else with the detector's own fit of `copy`
// (Remeshing_precomputed; doc/design_decisions.md, "Remesh creases are the
// trim detector's").
template <class PolygonMesh, class VIM, class Precomputed>
Remesh_trims input_trims(const PolygonMesh& input, const VIM& vim, const Remesh_work::Mesh& copy,
                         const Trim_curve_options& options, const Precomputed& pre)
{
  using Curvatures = Principal_curvatures<Remesh_work::Mesh, typename Mesh_context<Remesh_work::Mesh>::Geom_traits>;
  using Vector = typename Curvatures::Vector_3;
  if(pre.trim_curves != nullptr)
    return remesh_trims_of(input, vim, *pre.trim_curves);
  if(pre.curvatures == nullptr || !options.ridges)
    return remesh_trims(copy, options, static_cast<const Curvatures*>(nullptr));
  const auto& given = *pre.curvatures;
  if(given.size() != num_vertices(input))
    throw std::invalid_argument("remesh_curvature_aligned: the precomputed curvatures are not those of the input");
  auto vec = [](const auto& d) { return Vector(CGAL::to_double(d.x()), CGAL::to_double(d.y()), CGAL::to_double(d.z())); };
  Curvatures fit(CGAL::get_initialized_vertex_index_map(copy), num_vertices(copy));
  for(auto v : vertices(input))
    if(given.is_valid(v))
      fit.set(get(vim, v), CGAL::to_double(given.k1(v)), CGAL::to_double(given.k2(v)), CGAL::to_double(given.b0(v)),
              CGAL::to_double(given.b3(v)), CGAL::to_double(given.P1(v)), CGAL::to_double(given.P2(v)),
              vec(given.d1(v)), vec(given.d2(v)), vec(given.normal(v)));
  return remesh_trims(copy, options, &fit);
}

// Copies `input` into `work.input` through a polygon soup, which also checks
// that it is a manifold polygon mesh; with `trims`, the trims of the copy
// (before it is triangulated, input_trims() with `pre`) go to `work.trims`.
// Returns 0 on success, 1 if empty, 2 if invalid.
template <class PolygonMesh, class VPM, class Precomputed>
int copy_and_check_input(const PolygonMesh& input, const VPM& vpm, const Trim_curve_options* trims,
                         const Precomputed& pre, Remesh_work& work, std::string& why)
{
  using Point = Remesh_work::Kernel::Point_3;
  if(faces(input).empty()) {
    why = "the input has no face";
    return 1;
  }
  if(!CGAL::is_valid_polygon_mesh(input)) {
    why = "the input is not a valid polygon mesh";
    return 2;
  }
  const auto vim = CGAL::get_initialized_vertex_index_map(input);
  std::vector<Point> points(num_vertices(input));
  for(auto v : vertices(input)) {
    const auto& p = get(vpm, v);
    const double x = CGAL::to_double(p.x()), y = CGAL::to_double(p.y()), z = CGAL::to_double(p.z());
    if(!std::isfinite(x) || !std::isfinite(y) || !std::isfinite(z)) {
      why = "the input has a vertex with a non-finite coordinate";
      return 2;
    }
    points[get(vim, v)] = Point(x, y, z);
  }
  std::vector<std::vector<std::size_t>> polygons;
  polygons.reserve(num_faces(input));
  for(auto f : faces(input)) {
    polygons.emplace_back();
    for(auto v : CGAL::vertices_around_face(halfedge(f, input), input))
      polygons.back().push_back(get(vim, v));
  }
  if(!is_manifold_halfedge_graph(input, polygons)) {
    why = "the input is not a manifold polygon mesh (non-manifold vertex or edge)";
    return 2;
  }
  CGAL::Polygon_mesh_processing::polygon_soup_to_polygon_mesh(points, polygons, work.input);
  work.trim_options = trims;
  if(trims != nullptr) // on the input's own polygons, as stage 1 would see them
    work.trims = input_trims(input, vim, work.input, *trims, pre);
  double total = 0; // the mean edge length of the input's own edges, before triangulation
  for(auto e : edges(work.input))
    total += std::sqrt(CGAL::squared_distance(work.input.point(source(e, work.input)),
                                              work.input.point(target(e, work.input))));
  work.input_mean_edge = total / double(num_edges(work.input));
  double unit_area = 0; // sum of the areas of regular faces of unit edge, one per input face
  for(const auto& polygon : polygons) {
    const double n = double(polygon.size());
    unit_area += n / (4 * std::tan(CGAL_PI / n));
  }
  if(!CGAL::Polygon_mesh_processing::triangulate_faces(work.input)) {
    why = "a face of the input could not be triangulated";
    return 2;
  }
  work.input_area = CGAL::to_double(CGAL::Polygon_mesh_processing::area(work.input));
  work.input_face_edge = std::sqrt(work.input_area / unit_area);
  const auto box = CGAL::bbox_3(points.begin(), points.end());
  work.diagonal = std::sqrt(CGAL::square(box.xmax() - box.xmin()) + CGAL::square(box.ymax() - box.ymin()) +
                            CGAL::square(box.zmax() - box.zmin()));
  if(!(work.input_mean_edge > 0)) {
    why = "the input has only zero-length edges";
    return 2;
  }
  return 0;
}

// A mesh of slivers: the edge length of a regular face of its mean face area
// is below half its mean edge length (long strips across the surface, as a
// quad remesher's degenerate output triangulated). The default target edge
// length and the sliver clean-up key on it (doc/design_decisions.md,
// "Curvature-aligned remeshing" and "Curvature-aligned remeshing: sliver inputs").
inline bool is_sliver_mesh(const Remesh_work& work)
{
  return work.input_face_edge > 0 && work.input_face_edge < 0.5 * work.input_mean_edge;
}

// The vertex placement of the sliver decimation: a vertex on a crease or
// boundary stays where it is or slides along its curve, a corner (end or
// junction of crease curves) stays, so the decimation keeps the creases.
template <class CreaseMap>
struct Crease_keeping_placement
{
  const Remesh_work::Mesh* mesh;
  CreaseMap crease;

  // 0 off the creases, 1 on a crease curve, 2 at a corner.
  int kind(Remesh_work::Mesh::Vertex_index v) const
  {
    std::size_t count = 0;
    for(auto h : CGAL::halfedges_around_source(v, *mesh))
      count += get(crease, mesh->edge(h));
    return count == 0 ? 0 : count == 2 ? 1 : 2;
  }

  template <class Profile>
  boost::optional<typename Profile::Point> operator()(const Profile& profile) const
  {
    using Result = boost::optional<typename Profile::Point>;
    const int k0 = kind(profile.v0()), k1 = kind(profile.v1());
    const bool along = get(crease, mesh->edge(profile.v0_v1())); // both ends on that crease curve
    const int limit = along ? 2 : 1; // what an end must reach to hold its place
    if(k0 >= limit && k1 >= limit)
      return Result();
    if(k0 >= limit)
      return Result(profile.p0());
    if(k1 >= limit)
      return Result(profile.p1());
    return Result(CGAL::midpoint(profile.p0(), profile.p1()));
  }
};

// Decimation of a sliver mesh before its isotropic remeshing: its edges, shortest
// first, are collapsed until none is shorter than `min_length` (Edge_length_cost
// and stop predicate of CGAL::Surface_mesh_simplification), no face normal
// turning by more than 90 degrees, creases kept (Crease_keeping_placement).
// The isotropic remeshing of the strips themselves would first split their long
// edges into columns of needles around the strip corners, whose collapses cost
// time in their valence and whose projections onto the slivers in the strip
// length (doc/design_decisions.md, "Curvature-aligned remeshing: sliver inputs").
template <class CreaseMap>
void decimate_slivers(Remesh_work::Mesh& m, CreaseMap crease, double min_length)
{
  namespace SMS = CGAL::Surface_mesh_simplification;
  SMS::Edge_length_stop_predicate<double> stop(min_length);
  SMS::edge_collapse(m, stop,
                     CGAL::parameters::get_cost(SMS::Edge_length_cost<Remesh_work::Mesh>())
                         .get_placement(Crease_keeping_placement<CreaseMap>{&m, crease})
                         .filter(SMS::Bounded_normal_change_filter<>()));
  m.collect_garbage();
}

// The triangles the output is projected onto: those of the input, or, on a
// sliver mesh, those of the working mesh. Near the ends of a strip mesh's
// slivers (the fans where thousands of them meet) every closest-point query
// on the input visits thousands of triangles; the working mesh lies on the
// input to within its chord error, far below the output's (doc/design_decisions.md,
// "Curvature-aligned remeshing: sliver inputs").
inline void collect_projection_surface(const Remesh_work::Mesh& m, std::vector<Remesh_work::Triangle>& out)
{
  out.clear();
  out.reserve(num_faces(m));
  for(auto f : faces(m)) {
    const auto h = m.halfedge(f);
    out.emplace_back(m.point(m.source(h)), m.point(m.target(h)), m.point(m.target(m.next(h))));
  }
}

// The AABB tree of the projection surface, the triangles of `m` (collect_projection_surface).
inline void build_projection_tree(Remesh_work& work, const Remesh_work::Mesh& m)
{
  collect_projection_surface(m, work.surface);
  work.tree = std::make_unique<Remesh_work::Tree>(work.surface.begin(), work.surface.end());
  work.tree->build();
  work.tree->accelerate_distance_queries(); // built now: the parallel projections only read the tree
}

// Instant Meshes subdivides its input until no edge is longer than half the
// lattice spacing (Jakob et al. 2015, its front ends), so that every lattice
// point has an input vertex near it. The isotropic clean-up keeps edges up to
// 4/3 of `working_edge_ratio` x target, longer than the spacing: along a
// crease, whose vertices round their lattice origins along the crease only,
// two consecutive crease vertices more than a spacing apart can round to
// lattice points two apart, and the lattice point between them, on the crease,
// has no cluster: the faces beside it cut the crease off. The crease and
// boundary edges are split (at their middles, the split edges staying creases)
// until shorter than the target, which closes that gap with the fewest new
// vertices (doc/design_decisions.md, "Crease edges within the lattice spacing").
template <class CreaseMap>
void split_long_crease_edges(Remesh_work::Mesh& m, CreaseMap crease, double target)
{
  std::vector<Remesh_work::Mesh::Edge_index> held;
  for(auto e : edges(m))
    if(get(crease, e))
      held.push_back(e);
  CGAL::Polygon_mesh_processing::split_long_edges(held, target, m,
                                                 CGAL::parameters::edge_is_constrained_map(crease));
}

// The crease and boundary edges of the working mesh whose ends' lattice origins
// (the solved position field `L`, spacing s) are two or more lattice steps
// apart: the lattice point between them has no vertex, so no cluster (§7).
// Shorter than s (split_long_crease_edges()) is not enough: the two ends round
// in their own lattices, whose phases differ by a few hundredths of s, so ends
// 0.98 s apart can straddle a lattice point (doc/design_decisions.md, "Crease
// edges within the lattice spacing").
inline std::vector<Remesh_work::Mesh::Edge_index> skipped_crease_edges(const Remesh_work& work, const Field_level& L,
                                                                       double s)
{
  const auto& m = work.mesh;
  std::vector<Remesh_work::Mesh::Edge_index> skipped;
  for(auto e : edges(m)) {
    if(!work.is_crease[e.idx()])
      continue;
    const Position_match match =
        match_lattice_points(L, std::uint32_t(source(e, m).idx()), std::uint32_t(target(e, m).idx()), s);
    if((match.index0 - match.index1).cwiseAbs().sum() >= 2)
      skipped.push_back(e);
  }
  return skipped;
}

// Splits the crease edges `skipped` at their middles (the halves staying creases,
// the faces beside them triangulated), so that the lattice point they skipped gets
// a vertex; updates `is_crease` and `crease_edges`. The surface is unchanged.
inline void split_skipped_crease_edges(Remesh_work& work, const std::vector<Remesh_work::Mesh::Edge_index>& skipped)
{
  using Mesh = Remesh_work::Mesh;
  Mesh& m = work.mesh;
  auto crease = m.add_property_map<Mesh::Edge_index, bool>("e:flowrep_skipped_crease", false).first;
  for(auto e : edges(m))
    put(crease, e, work.is_crease[e.idx()] != 0);
  for(auto e : skipped) {
    const double length = std::sqrt(CGAL::squared_distance(m.point(source(e, m)), m.point(target(e, m))));
    CGAL::Polygon_mesh_processing::split_long_edges(std::vector<Mesh::Edge_index>{e}, 0.75 * length, m,
                                                   CGAL::parameters::edge_is_constrained_map(crease));
  }
  work.is_crease.assign(num_edges(m), 0);
  work.crease_edges = 0;
  for(auto e : edges(m)) {
    work.is_crease[e.idx()] = get(crease, e) || m.is_border(e);
    work.crease_edges += get(crease, e) && !m.is_border(e);
  }
  m.remove_property_map(crease);
}

// The working mesh: the triangulated input, isotropically remeshed at
// `working_edge_ratio` x target with creases and boundaries as constraints
// (split and collapsed along themselves only), and the AABB tree of the input.
template <class Options>
bool prepare_working_mesh(Remesh_work& work, double target, const Options& options, std::string& why)
{
  namespace PMP = CGAL::Polygon_mesh_processing;
  using Mesh = Remesh_work::Mesh;
  if(!(target > 0) || !std::isfinite(target)) {
    why = "the target edge length must be positive";
    return false;
  }
  work.mesh = work.input;
  // The projection surface of a mesh that is not made of slivers is the input's,
  // so its tree is built on a second thread while the (sequential) crease
  // detection and isotropic remeshing run; the tree is the same either way.
  const bool tree_on_input = !is_sliver_mesh(work);
  std::exception_ptr tree_error;
  std::thread tree_builder;
  auto build_input_tree = [&work, &tree_error] {
    try {
      build_projection_tree(work, work.input);
    } catch(...) {
      tree_error = std::current_exception();
    }
  };
  if(tree_on_input && resolve_thread_count(options.threads) > 1)
    tree_builder = std::thread(build_input_tree);
  else if(tree_on_input)
    build_input_tree();
  struct Joiner // the builder is joined however the remeshing ends
  {
    std::thread& t;
    ~Joiner()
    {
      if(t.joinable())
        t.join();
    }
  };
  auto crease = work.mesh.add_property_map<Mesh::Edge_index, bool>("e:flowrep_remesh_crease", false).first;
  {
    Joiner joiner{tree_builder};
    if(work.trim_options != nullptr)
      mark_trim_creases(work.mesh, work.trims, options.crease_angle_deg, trim_crease_rings, crease);
    else if(options.crease_angle_deg < 180)
      PMP::detect_sharp_edges(work.mesh, options.crease_angle_deg, crease);
    for(auto e : edges(work.mesh))
      if(work.mesh.is_border(e))
        put(crease, e, true);
    const double working_length = target * options.working_edge_ratio;
    if(!tree_on_input) {
      decimate_slivers(work.mesh, crease, working_length * 4.0 / 5.0);
      // the decimation merges edges: the creases and boundaries again, on the decimated mesh
      for(auto e : edges(work.mesh))
        put(crease, e, work.mesh.is_border(e));
      if(work.trim_options != nullptr) // the sharp edges along the input's trims
        mark_decimated_trim_creases(work.mesh, std::vector<Mesh::Point>(work.input.points().begin(), work.input.points().end()),
                                    work.trims, options.crease_angle_deg, 0.05 * working_length, crease);
      else if(options.crease_angle_deg < 180)
        PMP::detect_sharp_edges(work.mesh, options.crease_angle_deg, crease);
      for(auto e : edges(work.mesh))
        if(work.mesh.is_border(e))
          put(crease, e, true);
    }
    PMP::isotropic_remeshing(faces(work.mesh), working_length, work.mesh,
                             CGAL::parameters::number_of_iterations(options.cleanup_iterations)
                                 .edge_is_constrained_map(crease)
                                 .protect_constraints(false));
    split_long_crease_edges(work.mesh, crease, target);
  }
  if(tree_error)
    std::rethrow_exception(tree_error);
  work.mesh.collect_garbage();
  work.is_crease.assign(num_edges(work.mesh), 0);
  work.crease_edges = 0;
  for(auto e : edges(work.mesh)) {
    work.is_crease[e.idx()] = get(crease, e) || work.mesh.is_border(e);
    work.crease_edges += get(crease, e) && !work.mesh.is_border(e);
  }
  work.mesh.remove_property_map(crease);
  if(num_faces(work.mesh) == 0) {
    why = "the isotropic remeshing left no face";
    return false;
  }
  if(!tree_on_input)
    build_projection_tree(work, work.mesh);
  return true;
}

// Constraint of a working-mesh vertex from its crease edges: two make a line
// (direction from one crease neighbour to the other), one or more than two a
// corner (end or junction of crease curves).
inline void vertex_constraint(const Remesh_work& work, Remesh_work::Mesh::Vertex_index v, const Eigen_vec3& n,
                              Field_constraint& kind, Eigen_vec3& dir)
{
  const auto& m = work.mesh;
  std::vector<Eigen_vec3> ends;
  for(auto h : CGAL::halfedges_around_source(v, m))
    if(work.is_crease[m.edge(h).idx()])
      ends.push_back(to_vec3(m.point(target(h, m))));
  kind = Field_constraint::FREE;
  if(ends.empty())
    return;
  const Eigen_vec3 p = to_vec3(m.point(v));
  kind = ends.size() == 2 ? Field_constraint::LINE : Field_constraint::CORNER;
  dir = tangent_unit(ends.size() == 2 ? Eigen_vec3(ends[1] - ends[0]) : Eigen_vec3(ends[0] - p), n, any_tangent(n));
}

// The curvature pull of every vertex of the working mesh from its jet fit
// (doc/design_decisions.md, "Curvature pull from smoothed curvature tensors"):
// the traceless curvature tensor (k1 - k2) / 2 (d1 d1^T - d2 d2^T) and the
// curvature scale |k1| + |k2|, averaged `passes` times over the one-ring (not
// across crease edges, not from constrained vertices, whose fits straddle a
// crease), then the principal direction of the average in the tangent plane and
// its anisotropy |k1 - k2| / max(|k1| + |k2|, floor_curvature), and in
// `curvature` its largest principal curvature magnitude, (|k1| + |k2| +
// |k1 - k2|) / 2 of the average. Noisy directions of a nearly umbilic part
// cancel in the average, so their anisotropy drops; a consistent one keeps both.
template <class Curvatures>
void smoothed_curvature_pull(const Remesh_work& work, const Curvatures& curvatures, const Field_level& L, int passes,
                             double floor_curvature, std::vector<Eigen_vec3>& dir, std::vector<double>& anisotropy,
                             std::vector<double>& curvature, Worker_pool& pool)
{
  using Mesh = Remesh_work::Mesh;
  const Mesh& m = work.mesh;
  const std::size_t n = num_vertices(m);
  std::vector<Eigen::Matrix3d> T(n, Eigen::Matrix3d::Zero());
  std::vector<double> S(n, 0.0);
  std::vector<char> valid(n, 0);
  for(auto v : vertices(m)) {
    const std::size_t i = v.idx();
    if(!curvatures.is_valid(v))
      continue;
    const auto& a = curvatures.d1(v);
    const auto& b = curvatures.d2(v);
    const Eigen_vec3 d1(a.x(), a.y(), a.z()), d2(b.x(), b.y(), b.z());
    const double k1 = curvatures.k1(v), k2 = curvatures.k2(v);
    T[i] = 0.5 * (k1 - k2) * (d1 * d1.transpose() - d2 * d2.transpose());
    S[i] = std::abs(k1) + std::abs(k2);
    valid[i] = 1;
  }
  for(int pass = 0; pass < passes; ++pass) {
    std::vector<Eigen::Matrix3d> T2 = T;
    std::vector<double> S2 = S;
    // each vertex reads the last pass only: the vertices in parallel
    parallel_chunks(pool, n, [&](std::size_t i) {
      const Mesh::Vertex_index v(static_cast<std::uint32_t>(i));
      if(L.constraint[i] != Field_constraint::FREE && !valid[i])
        return;
      double count = valid[i] ? 1.0 : 0.0;
      for(auto h : CGAL::halfedges_around_source(v, m)) {
        const std::size_t j = target(h, m).idx();
        if(work.is_crease[m.edge(h).idx()] || !valid[j] || L.constraint[j] != Field_constraint::FREE)
          continue;
        T2[i] += T[j];
        S2[i] += S[j];
        count += 1;
      }
      if(count > 0) {
        T2[i] /= count;
        S2[i] /= count;
      }
    });
    T = std::move(T2);
    S = std::move(S2);
  }
  dir.assign(n, Eigen_vec3::Zero());
  anisotropy.assign(n, 0.0);
  curvature.assign(n, 0.0);
  parallel_chunks(pool, n, [&](std::size_t i) {
    if(!valid[i])
      return;
    const Eigen_vec3 x = any_tangent(L.N[i]), y = L.N[i].cross(x);
    const double mxx = x.dot(T[i] * x), myy = y.dot(T[i] * y), mxy = x.dot(T[i] * y);
    const double theta = 0.5 * std::atan2(2 * mxy, mxx - myy);
    dir[i] = std::cos(theta) * x + std::sin(theta) * y;
    const double difference = std::sqrt(CGAL::square(mxx - myy) + 4 * mxy * mxy);
    anisotropy[i] = difference / std::max(S[i], floor_curvature);
    curvature[i] = 0.5 * (S[i] + difference);
  });
}

// The finest level of the hierarchy: the working mesh's vertices, normals,
// areas (a third of the incident triangles), edges, constraints, and the
// curvature pull d1 with weight curvature_pull x min(1, anisotropy /
// anisotropy_saturation) (smoothed_curvature_pull()).
template <class Options>
void make_finest_level(const Remesh_work& work, const Options& options, Field_level& L, std::vector<char>& on_border,
                       Worker_pool& pool)
{
  using Mesh = Remesh_work::Mesh;
  const Mesh& m = work.mesh;
  const Mesh_context<Mesh> ctx(m);
  const auto curvatures = compute_principal_curvatures(ctx, options.curvature);
  const std::size_t n = num_vertices(m);
  L.V.resize(n);
  L.N.resize(n);
  L.A.assign(n, 0.0);
  L.constraint.assign(n, Field_constraint::FREE);
  L.constraint_dir.assign(n, Eigen_vec3::Zero());
  L.pull_dir.assign(n, Eigen_vec3::Zero());
  L.pull_weight.assign(n, 0.0);
  on_border.assign(n, 0);
  const double floor_curvature = options.anisotropy_floor / work.diagonal;
  for(auto v : vertices(m)) {
    const std::size_t i = v.idx();
    const auto& nv = ctx.vertex_normal(v);
    L.V[i] = to_vec3(m.point(v));
    L.N[i] = tangent_unit(Eigen_vec3(nv.x(), nv.y(), nv.z()), Eigen_vec3::Zero(), Eigen_vec3(0, 0, 1));
    on_border[i] = m.is_border(v);
    vertex_constraint(work, v, L.N[i], L.constraint[i], L.constraint_dir[i]);
  }
  std::vector<Eigen_vec3> dir;
  std::vector<double> anisotropy, curvature;
  smoothed_curvature_pull(work, curvatures, L, options.curvature_smoothing, floor_curvature, dir, anisotropy, curvature,
                          pool);
  const double saturation = options.anisotropy_saturation;
  const std::vector<char> near = options.flat_one_ring_release
                                     ? near_sub_lattice_curvature(work.mesh, work.is_crease, curvatures, options.curvature.min_rings +
                                                                                     std::size_t(std::max(0, options.curvature_smoothing)))
                                     : std::vector<char>(n, 0);
  for(std::size_t i = 0; i < n; ++i) {
    if(anisotropy[i] == 0 && dir[i].squaredNorm() == 0)
      continue;
    L.pull_dir[i] = tangent_unit(dir[i], L.N[i], any_tangent(L.N[i]));
    const double a = saturation > 0 ? std::min(1.0, anisotropy[i] / saturation) : anisotropy[i];
    const double share = near[i] ? one_ring_pull_share(m, Mesh::Vertex_index(std::uint32_t(i)), L.N[i], curvature[i])
                             : 1.0;
    L.pull_weight[i] = options.curvature_pull * a * share;
  }
  for(auto f : faces(m)) {
    const auto h = halfedge(f, m);
    const double a = std::sqrt(CGAL::squared_area(m.point(source(h, m)), m.point(target(h, m)),
                                                  m.point(target(next(h, m), m)))) / 3.0;
    for(auto v : CGAL::vertices_around_face(h, m))
      L.A[v.idx()] += a;
  }
  std::vector<std::pair<std::uint32_t, std::uint32_t>> edge_list;
  for(auto e : edges(m))
    edge_list.emplace_back(std::uint32_t(source(e, m).idx()), std::uint32_t(target(e, m).idx()));
  build_adjacency(n, edge_list, L);
}

// Closest point to p on the crease edges around working vertex `anchor`.
inline Eigen_vec3 project_onto_crease(const Remesh_work& work, std::uint32_t anchor, const Eigen_vec3& p)
{
  const auto& m = work.mesh;
  const Remesh_work::Mesh::Vertex_index v(anchor);
  const Eigen_vec3 a = to_vec3(m.point(v));
  Eigen_vec3 best = a;
  double best_d = (p - a).squaredNorm();
  for(auto h : CGAL::halfedges_around_source(v, m)) {
    if(!work.is_crease[m.edge(h).idx()])
      continue;
    const Eigen_vec3 b = to_vec3(m.point(target(h, m)));
    const double t = std::clamp((p - a).dot(b - a) / std::max((b - a).squaredNorm(), 1e-300), 0.0, 1.0);
    const Eigen_vec3 x = a + t * (b - a);
    if((p - x).squaredNorm() < best_d) {
      best_d = (p - x).squaredNorm();
      best = x;
    }
  }
  return best;
}

// One extracted vertex onto the input: crease and boundary vertices onto their
// curve, corners stay, the others to the closest point of the input.
inline Eigen_vec3 project_vertex(const Remesh_work& work, const Field_level& L, const Extracted_mesh& out, std::size_t c,
                           const Eigen_vec3& p)
{
  if(out.constraint[c] == Field_constraint::CORNER)
    return L.V[out.anchor[c]];
  if(out.constraint[c] == Field_constraint::LINE)
    return project_onto_crease(work, out.anchor[c], p);
  return to_vec3(work.tree->closest_point(Remesh_work::Kernel::Point_3(p.x(), p.y(), p.z())));
}

inline void project_onto_input(const Remesh_work& work, const Field_level& L, Extracted_mesh& out, Worker_pool& pool)
{
  parallel_chunks(pool, out.points.size(), [&](std::size_t c) { out.points[c] = project_vertex(work, L, out, c, out.points[c]); });
}

// Tangential relaxation of the extracted mesh (half-way towards the mean of
// the neighbours, then projected back): evens out the noise of the cluster
// means. Vertices on a constraint curve average only their neighbours on a
// constraint, so they slide along it.
inline void relax_extracted_mesh(const Remesh_work& work, const Field_level& L, Extracted_mesh& out, int iterations,
                                 Worker_pool& pool)
{
  const std::size_t n = out.points.size();
  std::vector<std::vector<std::size_t>> nbrs(n);
  for(const auto& f : out.faces)
    for(std::size_t k = 0; k < f.size(); ++k) {
      nbrs[f[k]].push_back(f[(k + 1) % f.size()]);
      nbrs[f[(k + 1) % f.size()]].push_back(f[k]);
    }
  for(auto& r : nbrs) {
    std::sort(r.begin(), r.end());
    r.erase(std::unique(r.begin(), r.end()), r.end());
  }
  for(int it = 0; it < iterations; ++it) {
    std::vector<Eigen_vec3> next = out.points;
    parallel_chunks(pool, n, [&](std::size_t c) {
      if(out.constraint[c] == Field_constraint::CORNER)
        return;
      Eigen_vec3 sum = Eigen_vec3::Zero();
      double count = 0;
      for(std::size_t d : nbrs[c])
        if(out.constraint[c] == Field_constraint::FREE || out.constraint[d] != Field_constraint::FREE) {
          sum += out.points[d];
          count += 1;
        }
      if(count > 0)
        next[c] = project_vertex(work, L, out, c, 0.5 * (out.points[c] + sum / count));
    });
    out.points = std::move(next);
  }
}

// Output vertices that the projection put at one point are one vertex: two
// clusters on a crease whose projections clamp to the same crease vertex (at a
// corner, or at the end of a short crease piece) would otherwise give an edge
// of zero length, a valid polygon mesh with degenerate faces that CGAL's
// triangulate_faces() crashes on (doc/design_decisions.md, "Coincident
// vertices of the remeshed mesh"). The ends of every face edge shorter than
// 1e-9 of the mean face edge are merged (to the lower index), repeated corners
// are dropped from the faces, and faces left with fewer than three corners go.
// Returns the number of merged vertices.
inline std::size_t merge_coincident_corners(const std::vector<Eigen_vec3>& points,
                                            std::vector<std::vector<std::size_t>>& polygons)
{
  double total = 0;
  std::size_t count = 0;
  for(const auto& f : polygons)
    for(std::size_t k = 0; k < f.size(); ++k) {
      total += (points[f[k]] - points[f[(k + 1) % f.size()]]).norm();
      ++count;
    }
  if(count == 0)
    return 0;
  const double tiny = 1e-9 * total / double(count);
  Union_find<> clusters(points.size()); // the lower index is the root
  auto root = [&](std::size_t i) { return std::size_t(clusters.find(std::uint32_t(i))); };
  std::size_t merged = 0;
  for(const auto& f : polygons)
    for(std::size_t k = 0; k < f.size(); ++k) {
      const std::size_t a = root(f[k]), b = root(f[(k + 1) % f.size()]);
      if(a != b && (points[a] - points[b]).norm() <= tiny) {
        clusters.unite(std::uint32_t(a), std::uint32_t(b));
        ++merged;
      }
    }
  if(merged == 0)
    return 0;
  std::vector<std::vector<std::size_t>> kept;
  for(const auto& f : polygons) {
    std::vector<std::size_t> g;
    for(std::size_t v : f)
      if(g.empty() || g.back() != root(v))
        g.push_back(root(v));
    while(g.size() > 1 && g.front() == g.back())
      g.pop_back();
    if(g.size() >= 3)
      kept.push_back(std::move(g));
  }
  polygons = std::move(kept);
  return merged;
}

// The output mesh from the extracted faces; vertices that no face uses are
// dropped. Fails, with a reason, unless the faces make a valid manifold mesh.
template <class PolygonMesh>
bool soup_to_mesh(const Extracted_mesh& ex, PolygonMesh& out, std::string& why)
{
  namespace PMP = CGAL::Polygon_mesh_processing;
  using Point = typename boost::property_traits<
      typename boost::property_map<PolygonMesh, CGAL::vertex_point_t>::type>::value_type;
  std::vector<Point> points;
  points.reserve(ex.points.size());
  for(const Eigen_vec3& p : ex.points)
    points.emplace_back(p.x(), p.y(), p.z());
  std::vector<std::vector<std::size_t>> polygons = ex.faces;
  merge_coincident_corners(ex.points, polygons);
  if(polygons.empty()) {
    why = "the extraction produced no face (is the target edge length too large for the input?)";
    return false;
  }
  // orient_polygon_soup() splits non-manifold vertices and keeps our orientation
  // otherwise; on a soup that is a polygon mesh already (no oriented edge twice,
  // no singular vertex: the usual extraction) it changes nothing, so it runs only
  // when the first check fails.
  if(!PMP::is_polygon_soup_a_polygon_mesh(polygons)) {
    PMP::orient_polygon_soup(points, polygons);
    if(!PMP::is_polygon_soup_a_polygon_mesh(polygons)) {
      why = "the extracted faces do not form a manifold polygon mesh";
      return false;
    }
  }
  // Unused points leave the soup before the mesh is built, so that the mesh's
  // vertex indices are contiguous (a Surface_mesh keeps removed vertices as garbage).
  PMP::remove_isolated_points_in_polygon_soup(points, polygons);
  PMP::polygon_soup_to_polygon_mesh(points, polygons, out);
  if(!CGAL::is_valid_polygon_mesh(out)) {
    why = "the extracted mesh is not a valid polygon mesh";
    return false;
  }
  return true;
}

} // namespace internal
} // namespace FlowRep
} // namespace CGAL

#endif // CGAL_FLOWREP_INTERNAL_REMESH_PREPARATION_H
