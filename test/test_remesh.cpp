// SPDX-License-Identifier: GPL-3.0-or-later
// Copyright (c) 2026 The FlowRep developers.
// Tests of remesh_curvature_aligned(): validity, quad share, fidelity
// (two-sided Hausdorff distance) and alignment with the analytic principal
// directions on generated shapes made non-aligned (triangulated, then
// isotropically remeshed), the bundled meshes, and bad inputs.

#include <CGAL/FlowRep/compute_principal_curvatures.h>
#include <flowrep_shapes/generate_shapes.h>
#include <CGAL/FlowRep/remesh_curvature_aligned.h>
#include <CGAL/FlowRep/compute_curve_network.h>
#include <CGAL/FlowRep/prepare_input.h>
#include <CGAL/FlowRep/regularize_network.h>
#include <CGAL/FlowRep/internal/surface_projection.h>

#include <CGAL/boost/graph/IO/polygon_mesh_io.h>
#include <CGAL/Polygon_mesh_processing/border.h>
#include <CGAL/Polygon_mesh_processing/detect_features.h>
#include <CGAL/Polygon_mesh_processing/distance.h>
#include <CGAL/Polygon_mesh_processing/remesh.h>
#include <CGAL/Polygon_mesh_processing/triangulate_faces.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <initializer_list>
#include <iterator>
#include <limits>
#include <stdexcept>
#include <utility>
#include <string>
#include <vector>

namespace {

namespace FR = CGAL::FlowRep;
namespace PMP = CGAL::Polygon_mesh_processing;
using Mesh = FR::shapes::Mesh;
using Kernel = FR::shapes::Kernel;

const double pi = std::acos(-1.0);

double mean_edge_length(const Mesh& m)
{
  double total = 0;
  for(auto e : edges(m))
    total += std::sqrt(CGAL::squared_distance(m.point(source(e, m)), m.point(target(e, m))));
  return total / double(num_edges(m));
}

double bbox_diagonal(const Mesh& m)
{
  const CGAL::Bbox_3 b = PMP::bbox(m);
  return std::sqrt(CGAL::square(b.xmax() - b.xmin()) + CGAL::square(b.ymax() - b.ymin()) +
                   CGAL::square(b.zmax() - b.zmin()));
}

// Shape (a) of the alignment target: the generated mesh triangulated, then
// isotropically remeshed at its mean edge length, so that no edge follows a
// principal direction any more. As for the corpus' isotropic meshes
// (data/real/README.md), creases above 40 degrees and the border are kept as
// constrained polylines: the input keeps its sharp creases, as a CAD export does.
Mesh non_aligned(const FR::shapes::Generated_shape& shape)
{
  Mesh m = shape.mesh;
  PMP::triangulate_faces(m);
  auto sharp = m.add_property_map<Mesh::Edge_index, bool>("e:sharp", false).first;
  PMP::detect_sharp_edges(m, 40.0, sharp);
  for(auto e : edges(m))
    if(m.is_border(e))
      sharp[e] = true;
  PMP::isotropic_remeshing(faces(m), mean_edge_length(shape.mesh), m,
                           CGAL::parameters::number_of_iterations(3).edge_is_constrained_map(sharp));
  m.remove_property_map(sharp);
  m.collect_garbage();
  return m;
}

double quad_share(const Mesh& m)
{
  std::size_t quads = 0;
  for(auto f : faces(m))
    quads += CGAL::halfedges_around_face(halfedge(f, m), m).size() == 4;
  return double(quads) / double(std::max<std::size_t>(1, num_faces(m)));
}

// Two-sided Hausdorff distance, in % of the bounding-box diagonal of `a`.
double hausdorff_percent(const Mesh& a, const Mesh& b)
{
  Mesh ta = a, tb = b;
  PMP::triangulate_faces(ta);
  PMP::triangulate_faces(tb);
  const double d = std::max(PMP::approximate_Hausdorff_distance<CGAL::Sequential_tag>(
                                ta, tb, CGAL::parameters::number_of_points_per_area_unit(4000)),
                            PMP::approximate_Hausdorff_distance<CGAL::Sequential_tag>(
                                tb, ta, CGAL::parameters::number_of_points_per_area_unit(4000)));
  return 100.0 * d / bbox_diagonal(a);
}

// Anisotropy-weighted mean angle (degrees, in [0, 45]) between the edges of `m`
// and the analytic principal directions at their midpoints; the weight of an
// edge is the mean jet-fitted anisotropy |k1 - k2| / max(|k1| + |k2|, 1/D) of its
// ends. Edges whose foot point has no principal directions are skipped.
double analytic_alignment_deg(const Mesh& m, const FR::shapes::Generated_shape& shape)
{
  const auto curv = FR::compute_principal_curvatures(m);
  const double floor_k = 1.0 / bbox_diagonal(m);
  auto anisotropy = [&](Mesh::Vertex_index v) {
    const double k1 = curv.k1(v), k2 = curv.k2(v);
    return curv.is_valid(v) ? std::abs(k1 - k2) / std::max(std::abs(k1) + std::abs(k2), floor_k) : 0.0;
  };
  double sum = 0, weights = 0;
  for(auto e : edges(m)) {
    const auto a = source(e, m), b = target(e, m);
    const Kernel::Point_3 mid = CGAL::midpoint(m.point(a), m.point(b));
    const FR::shapes::Principal_directions pd = shape.principal_directions(mid);
    if(!pd.defined)
      continue;
    const Kernel::Vector_3 d = m.point(b) - m.point(a);
    const double angle = std::atan2(std::abs(d * pd.d2), std::abs(d * pd.d1)) * 180.0 / pi;
    const double w = 0.5 * (anisotropy(a) + anisotropy(b));
    sum += w * std::min(angle, 90.0 - angle);
    weights += w;
  }
  return weights > 0 ? sum / weights : 0.0;
}

// The crease edges of `m` (dihedral angle above 40 degrees, as for non_aligned()).
std::vector<std::pair<Kernel::Point_3, Kernel::Point_3>> crease_segments(const Mesh& m)
{
  Mesh copy = m;
  auto sharp = copy.add_property_map<Mesh::Edge_index, bool>("e:sharp", false).first;
  PMP::detect_sharp_edges(copy, 40.0, sharp);
  std::vector<std::pair<Kernel::Point_3, Kernel::Point_3>> segments;
  for(auto e : edges(copy))
    if(sharp[e])
      segments.emplace_back(copy.point(source(e, copy)), copy.point(target(e, copy)));
  return segments;
}

// Crease fidelity: the largest distance from a sample of an input crease edge
// (its ends and three inner points) to the nearest crease edge of the output,
// over the mean edge length of the output; -1 when the input has no crease.
double crease_fidelity(const Mesh& input, const Mesh& output)
{
  const auto in = crease_segments(input), out = crease_segments(output);
  if(in.empty())
    return -1;
  double worst = 0;
  for(const auto& seg : in)
    for(int k = 0; k <= 4; ++k) {
      const Kernel::Point_3 p = seg.first + (seg.second - seg.first) * (k / 4.0);
      double best = std::numeric_limits<double>::infinity();
      for(const auto& o : out)
        best = std::min(best, CGAL::squared_distance(p, Kernel::Segment_3(o.first, o.second)));
      worst = std::max(worst, best);
    }
  return std::sqrt(worst) / mean_edge_length(output);
}

struct Measured
{
  FR::Curvature_aligned_remeshing_result result;
  double hausdorff_percent = 0, alignment_deg = 0, input_alignment_deg = 0;
  double crease_fidelity = -1; // in output mean edge lengths, -1 without creases
};

// `crease_reference`: the mesh whose creases the output must keep (the input
// if null).
Measured remesh_and_measure(const FR::shapes::Generated_shape& shape, const Mesh& input, Mesh& output,
                            const FR::Curvature_aligned_remeshing_options& options = {},
                            const Mesh* crease_reference = nullptr)
{
  Measured r;
  r.result = FR::remesh_curvature_aligned(input, output, options);
  if(!r.result.ok())
    return r;
  r.hausdorff_percent = hausdorff_percent(input, output);
  r.alignment_deg = analytic_alignment_deg(output, shape);
  r.input_alignment_deg = analytic_alignment_deg(input, shape);
  r.crease_fidelity = crease_fidelity(crease_reference != nullptr ? *crease_reference : input, output);
  std::printf("[remesh] %-16s in %6zu faces (align %5.2f deg) -> %6zu faces, quads %5.1f %%, tri %zu, irregular %zu, "
              "align %5.2f deg, Hausdorff %.3f %%, crease %.3f h, %.3f s\n",
              shape.name.c_str(), std::size_t(num_faces(input)), r.input_alignment_deg, r.result.faces,
              100 * r.result.quad_share(), r.result.triangles, r.result.irregular_vertices, r.alignment_deg,
              r.hausdorff_percent, r.crease_fidelity, r.result.seconds);
  return r;
}

class Remesh_shape : public ::testing::TestWithParam<std::string>
{};

// The targets of the remeshing stage (doc/benchmarks.md, "Curvature-aligned
// remeshing"): at least 95 % quads, a two-sided Hausdorff distance of at most
// 0.2 % of the diagonal, and an anisotropy-weighted alignment with the
// analytic principal directions of at most 3 degrees.
void expect_targets(const Measured& m, const Mesh& output)
{
  EXPECT_TRUE(CGAL::is_valid_polygon_mesh(output));
  EXPECT_GE(m.result.quad_share(), 0.95);
  EXPECT_LE(m.hausdorff_percent, 0.2);
  EXPECT_LE(m.alignment_deg, 3.0);
  EXPECT_LE(m.crease_fidelity, 0.25); // -1 without creases
}

void expect_remeshing_targets(const std::string& name)
{
  const FR::shapes::Generated_shape shape = FR::shapes::make_shape(name);
  const Mesh input = non_aligned(shape);
  Mesh output;
  const Measured m = remesh_and_measure(shape, input, output);
  ASSERT_TRUE(m.result.ok()) << m.result.message;
  EXPECT_EQ(m.result.border_edges == 0, shape.closed);
  expect_targets(m, output);
}

// The generated shapes that meet every target today, made non-aligned (and,
// where the input has creases, the crease fidelity: every crease sample within
// a quarter of the mean edge length of a crease edge of the output).
TEST_P(Remesh_shape, MeetsTheTargets) { expect_remeshing_targets(GetParam()); }

INSTANTIATE_TEST_SUITE_P(Shapes, Remesh_shape,
                         ::testing::Values("rounded_box", "cylinder_band", "hyperboloid_band", "torus",
                                           "capped_cylinder", "vase", "spheroid"));

// The shape that does not meet them yet: the beveled crease (Hausdorff
// distance, 0.23 %: the 22.5 degree side rings of its two-row bevel are below
// the crease angle and narrower than an output edge, so output faces cut
// across them). The same targets, to enable when the remesher reaches them.
class Remesh_shape_pending : public Remesh_shape
{};

TEST_P(Remesh_shape_pending, DISABLED_MeetsTheTargets) { expect_remeshing_targets(GetParam()); }

INSTANTIATE_TEST_SUITE_P(Shapes, Remesh_shape_pending, ::testing::Values("beveled_crease"));

// The beveled crease as Blender's voxel remesher and QuadriFlow resampled it
// (data/real/): the 45 degree middle line of each bevel still turns within
// about one row of their edges, but runs through their faces (the voxel mesh
// chamfers it, QuadriFlow stair-steps across it), so no edge carries the crease
// angle along most of it and the remesher's crease constraints
// (detect_sharp_edges) come in pieces or not at all. The target: every sample
// of the generated mesh's creases within a quarter of the mean edge length of
// a crease edge of the remeshed mesh (doc/design_decisions.md, "Creases through
// faces of the beveled crease's resamplings"). To enable when the remesher
// recovers creases that run through faces.
TEST(Remesh, DISABLED_CreasesThroughFacesAreKept)
{
  const Mesh generated = FR::shapes::make_shape("beveled_crease").mesh;
  for(const char* name : {"beveled_crease_voxel.obj", "beveled_crease_quadriflow.obj"}) {
    Mesh input, output;
    ASSERT_TRUE(CGAL::IO::read_polygon_mesh(std::string(FLOWREP_DATA_DIR) + "/real/" + name, input));
    const auto r = FR::remesh_curvature_aligned(input, output);
    ASSERT_TRUE(r.ok()) << name << ": " << r.message;
    const double fidelity = crease_fidelity(generated, output);
    std::printf("[remesh] %-30s crease edges in %zu, out %zu; generated crease within %.3f h of the output's, "
                "Hausdorff %.3f %%\n",
                name, crease_segments(input).size(), crease_segments(output).size(), fidelity,
                hausdorff_percent(input, output));
    EXPECT_LE(fidelity, 0.25) << name;
  }
}

// Two output vertices that the crease projection puts at one point are one
// vertex (doc/design_decisions.md, "Coincident vertices of the remeshed mesh"):
// with creases from 30 degrees the voxel beveled crease's stair-steps become
// many short crease pieces, and four faces had two corners at the same point
// (an edge of length 0, on which PMP::triangulate_faces() crashed).
TEST(Remesh, NoEdgeOfLengthZero)
{
  Mesh input, output;
  ASSERT_TRUE(CGAL::IO::read_polygon_mesh(std::string(FLOWREP_DATA_DIR) + "/real/beveled_crease_quadriflow.obj", input));
  FR::Curvature_aligned_remeshing_options options;
  options.crease_source = FR::Remesh_crease_source::SHARP_EDGES;
  options.crease_angle_deg = 30;
  const auto r = FR::remesh_curvature_aligned(input, output, options);
  ASSERT_TRUE(r.ok()) << r.message;
  const double tiny = 1e-9 * mean_edge_length(output);
  std::size_t zero = 0;
  for(auto e : edges(output))
    zero += std::sqrt(CGAL::squared_distance(output.point(source(e, output)), output.point(target(e, output)))) <= tiny;
  EXPECT_EQ(zero, 0u);
  Mesh triangles = output;
  EXPECT_TRUE(PMP::triangulate_faces(triangles));
  EXPECT_TRUE(CGAL::is_valid_polygon_mesh(triangles));
}

// The remesher's creases are the trim detector's (doc/design_decisions.md,
// "Remesh creases are the trim detector's"). QuadriFlow's spot kinks its smooth
// surface at the horns, the chin and the leg junctions: runs of a few edges
// above 40 degrees, which the trim detector rejects as isolated kinks
// (doc/design_decisions.md, "Isolated kinks are not trims"). Held as creases
// (the sharp edges of `SHARP_EDGES`, the default before) they left triangles
// and pentagons along them in the remesh; now none is a constraint. Real
// creases stay constraints and are kept: the rims of the capped cylinder as
// Blender's decimation and CGAL's isotropic remeshing resampled it, and the
// beveled crease's middle ring in the isotropic resampling, which the trim
// detector finds as ridge trims (data/real/): every sample of the generated
// mesh's creases within a quarter of the mean edge length of a crease edge of
// the output.
TEST(Remesh, IsolatedKinksAreNoCreasesRealCreasesAre)
{
  Mesh spot, output;
  ASSERT_TRUE(CGAL::IO::read_polygon_mesh(std::string(FLOWREP_DATA_DIR) + "/real/spot_quadriflow.obj", spot));
  FR::Curvature_aligned_remeshing_options sharp_edges;
  sharp_edges.crease_source = FR::Remesh_crease_source::SHARP_EDGES;
  const auto by_angle = FR::remesh_curvature_aligned(spot, output, sharp_edges);
  ASSERT_TRUE(by_angle.ok()) << by_angle.message;
  const auto by_trims = FR::remesh_curvature_aligned(spot, output);
  ASSERT_TRUE(by_trims.ok()) << by_trims.message;
  std::printf("[remesh] spot_quadriflow: crease edges %zu (sharp edges) -> %zu (trims), irregular vertices %zu -> %zu, "
              "triangles %zu -> %zu\n",
              by_angle.crease_edges, by_trims.crease_edges, by_angle.irregular_vertices, by_trims.irregular_vertices,
              by_angle.triangles, by_trims.triangles);
  EXPECT_GT(by_angle.crease_edges, 0u); // the kinks are sharp edges
  EXPECT_EQ(by_trims.crease_edges, 0u); // but no trims
  EXPECT_LT(by_trims.irregular_vertices, by_angle.irregular_vertices);
  // Nor with the two-row crease bands, which link two of the kinks to
  // fragments beside them (doc/design_decisions.md, "Creases split over two
  // edge rows": 34 crease edges when the links made the kinks longer).
  FR::Curvature_aligned_remeshing_options bands;
  bands.trim_curves.crease_bands = true;
  const auto by_band_trims = FR::remesh_curvature_aligned(spot, output, bands);
  ASSERT_TRUE(by_band_trims.ok()) << by_band_trims.message;
  EXPECT_EQ(by_band_trims.crease_edges, 0u);

  for(const char* shape : {"capped_cylinder_decimated", "capped_cylinder_isotropic", "beveled_crease_isotropic"}) {
    const std::string name = std::string(shape) + ".obj";
    const Mesh generated = FR::shapes::make_shape(name.substr(0, name.rfind('_'))).mesh;
    Mesh input, remeshed;
    ASSERT_TRUE(CGAL::IO::read_polygon_mesh(std::string(FLOWREP_DATA_DIR) + "/real/" + name, input));
    const auto r = FR::remesh_curvature_aligned(input, remeshed);
    ASSERT_TRUE(r.ok()) << name << ": " << r.message;
    const double fidelity = crease_fidelity(generated, remeshed);
    std::printf("[remesh] %-30s crease edges %zu, generated creases within %.3f h of the output's, Hausdorff %.3f %%\n",
                name.c_str(), r.crease_edges, fidelity, hausdorff_percent(input, remeshed));
    EXPECT_GT(r.crease_edges, 0u) << name;
    EXPECT_LE(fidelity, 0.25) << name;
  }
}

// Every generated shape, made non-aligned, gives a valid quad-dominant mesh,
// closed where the shape is, and better aligned than its input. QuadriFlow's
// quads of the same shape (data/real/NAME_quadriflow.obj) are measured beside
// it for doc/benchmarks.md (QuadriFlow's smooth field is better aligned than
// ours on the developable bands, worse on the torus and the spheroid).
TEST(Remesh, EveryShapeGivesAValidQuadDominantMeshBetterAligned)
{
  for(const std::string& name : FR::shapes::shape_names()) {
    const FR::shapes::Generated_shape shape = FR::shapes::make_shape(name);
    const Mesh input = non_aligned(shape);
    Mesh output;
    const Measured m = remesh_and_measure(shape, input, output);
    ASSERT_TRUE(m.result.ok()) << name << ": " << m.result.message;
    EXPECT_TRUE(CGAL::is_valid_polygon_mesh(output)) << name;
    EXPECT_EQ(m.result.border_edges == 0, shape.closed) << name;
    EXPECT_GT(m.result.quad_share(), 0.5) << name; // quad-dominant
    EXPECT_LT(m.alignment_deg, m.input_alignment_deg) << name;
    Mesh quadriflow;
    if(!CGAL::IO::read_polygon_mesh(std::string(FLOWREP_DATA_DIR) + "/real/" + name + "_quadriflow.obj", quadriflow))
      continue; // not every generated shape has one
    const double qf = analytic_alignment_deg(quadriflow, shape);
    std::printf("[remesh] %-16s QuadriFlow %zu faces, quads %5.1f %%, align %5.2f deg (ours %5.2f deg)\n",
                name.c_str(), std::size_t(num_faces(quadriflow)), 100 * quad_share(quadriflow), qf, m.alignment_deg);
  }
}

// Shapes (b) and (c) of the alignment target: the generated shapes as real
// tools resample them (data/real/SHAPE_quadriflow.obj, SHAPE_decimated.obj and
// SHAPE_voxel.obj: Blender's QuadriFlow, decimation and voxel remesher, made
// once by data/real/make_corpus.sh), remeshed with the defaults. The same
// targets as for shape (a), the crease fidelity measured against the creases
// of the generated mesh (the resampled input may have lost them).
void expect_targets_on_resampling(const std::string& file)
{
  const std::string shape_name = file.substr(0, file.rfind('_'));
  const FR::shapes::Generated_shape shape = FR::shapes::make_shape(shape_name);
  Mesh input, output;
  ASSERT_TRUE(CGAL::IO::read_polygon_mesh(std::string(FLOWREP_DATA_DIR) + "/real/" + file + ".obj", input));
  const Measured m = remesh_and_measure(shape, input, output, {}, &shape.mesh);
  ASSERT_TRUE(m.result.ok()) << file << ": " << m.result.message;
  expect_targets(m, output);
}

class Remesh_resampling : public ::testing::TestWithParam<std::string>
{};

// The resamplings that meet every target today.
TEST_P(Remesh_resampling, MeetsTheTargets) { expect_targets_on_resampling(GetParam()); }

INSTANTIATE_TEST_SUITE_P(Tools, Remesh_resampling,
                         ::testing::Values("torus_voxel", "spheroid_voxel",
                                           "rounded_box_quadriflow", "rounded_box_voxel",
                                           "capped_cylinder_quadriflow", "capped_cylinder_decimated",
                                           "cylinder_band_quadriflow", "cylinder_band_decimated",
                                           "hyperboloid_band_quadriflow", "hyperboloid_band_decimated"));

// The resamplings that miss a target (doc/benchmarks.md, "Curvature-aligned
// remeshing", the tools' resamplings). Quads: QuadriFlow's torus (94.998 %),
// spheroid (94.4 %) and vase (94.9 %), and the decimated torus, spheroid and vase (92.6 to
// 93.9 %), which are remeshed at their own mean edge length, a third of the
// generated mesh's faces (the torus and the spheroid are then also 3.71 and
// 3.48 degrees off; with as many quads as they have triangles,
// `target_face_count`, they pass 95 %: doc/design_decisions.md,
// "Curvature-aligned remeshing: the default resolution"). Hausdorff distance:
// where QuadriFlow or the voxel remesher rounded or stair-stepped a crease, the
// remesh keeps only what the trim detector finds of it (QuadriFlow's vase 0.33 %
// and 2.9 edge lengths from its shoulder crease, its beveled crease 0.63 % and
// 3.9; the voxel capped cylinder 0.49 % and 0.64, the voxel beveled crease 0.30 %
// and 40.6), and the decimated vase, rounded box and beveled crease (0.27, 0.32
// and 0.62 %). To
// enable as the remesher reaches them.
class Remesh_resampling_pending : public Remesh_resampling
{};

TEST_P(Remesh_resampling_pending, DISABLED_MeetsTheTargets) { expect_targets_on_resampling(GetParam()); }

INSTANTIATE_TEST_SUITE_P(Tools, Remesh_resampling_pending,
                         ::testing::Values("torus_quadriflow", "torus_decimated", "spheroid_decimated", "spheroid_quadriflow",
                                           "vase_quadriflow", "vase_decimated", "rounded_box_decimated",
                                           "capped_cylinder_voxel", "beveled_crease_quadriflow",
                                           "beveled_crease_decimated", "beveled_crease_voxel"));

// The output does not depend on the thread count (of the jet fit, and of the
// field sweeps and projections): the same points, bit for bit, and the same faces.
// The same vertices, bit for bit, and the same faces in the same order.
void expect_same_mesh(const Mesh& a, const Mesh& b)
{
  ASSERT_EQ(num_vertices(a), num_vertices(b));
  ASSERT_EQ(num_faces(a), num_faces(b));
  for(auto v : vertices(a))
    ASSERT_EQ(a.point(v), b.point(v));
  for(auto f : faces(a)) {
    auto va = CGAL::vertices_around_face(halfedge(f, a), a);
    auto vb = CGAL::vertices_around_face(halfedge(f, b), b);
    ASSERT_TRUE(std::equal(va.begin(), va.end(), vb.begin(), vb.end()));
  }
}

TEST(Remesh, SameOutputForAnyThreadCount)
{
  const Mesh input = non_aligned(FR::shapes::make_shape("rounded_box", 0.75));
  FR::Curvature_aligned_remeshing_options one, two;
  one.curvature.threads = one.threads = 1;
  two.curvature.threads = two.threads = 2;
  Mesh a, b;
  ASSERT_TRUE(FR::remesh_curvature_aligned(input, a, one).ok());
  ASSERT_TRUE(FR::remesh_curvature_aligned(input, b, two).ok());
  expect_same_mesh(a, b);
}

// What a caller hands over of the input (Remeshing_precomputed: its jet fit, as
// prepare_input() has it, or its trims, as stage 1 of a network on it has them)
// gives the remesh the remesher makes without, bit for bit: QuadriFlow's
// beveled crease (data/real/beveled_crease_quadriflow.obj: crease and ridge
// trims, remeshed after its network). And what is handed over is what the
// remesher uses: no trim at all leaves the creases unheld.
TEST(Remesh, PrecomputedInputGivesTheSameRemesh)
{
  Mesh input;
  ASSERT_TRUE(CGAL::IO::read_polygon_mesh(std::string(FLOWREP_DATA_DIR) + "/real/beveled_crease_quadriflow.obj", input));
  const FR::Curvature_aligned_remeshing_options options;
  const FR::Mesh_context<Mesh> ctx(input);
  const auto fit = FR::compute_principal_curvatures(ctx, options.trim_curves.curvature);
  const auto trims = FR::detect_trim_curves(ctx, fit, options.trim_curves);
  ASSERT_FALSE(trims.empty());
  FR::Remeshing_precomputed<Mesh> with_fit, with_trims, with_none;
  with_fit.curvatures = &fit;
  with_trims.trim_curves = &trims;
  const std::vector<FR::Trim_curve<Mesh>> no_trims;
  with_none.trim_curves = &no_trims;
  Mesh own, from_fit, from_trims, from_none;
  const auto r = FR::remesh_curvature_aligned(input, own, options);
  ASSERT_TRUE(r.ok()) << r.message;
  EXPECT_GT(r.crease_edges, 0u);
  ASSERT_TRUE(FR::remesh_curvature_aligned(input, from_fit, options, CGAL::parameters::remeshing_precomputed(with_fit)).ok());
  expect_same_mesh(own, from_fit);
  const auto t = FR::remesh_curvature_aligned(
      input, from_trims, options,
      CGAL::parameters::remeshing_precomputed(with_trims, CGAL::parameters::vertex_point_map(get(CGAL::vertex_point, input))));
  ASSERT_TRUE(t.ok());
  EXPECT_EQ(t.crease_edges, r.crease_edges);
  expect_same_mesh(own, from_trims);
  const auto n = FR::remesh_curvature_aligned(input, from_none, options, CGAL::parameters::remeshing_precomputed(with_none));
  ASSERT_TRUE(n.ok());
  EXPECT_EQ(n.crease_edges, 0u);
  // (a fit of another mesh is refused)
  const FR::Principal_curvatures<Mesh, FR::Mesh_context<Mesh>::Geom_traits> other(
      CGAL::get_initialized_vertex_index_map(input), 3);
  FR::Remeshing_precomputed<Mesh> wrong;
  wrong.curvatures = &other;
  Mesh unused;
  EXPECT_THROW(FR::remesh_curvature_aligned(input, unused, options, CGAL::parameters::remeshing_precomputed(wrong)),
               std::invalid_argument);
}

// The target edge length sets the resolution: twice the length, about a quarter of the faces.
TEST(Remesh, TargetEdgeLengthSetsTheResolution)
{
  const FR::shapes::Generated_shape shape = FR::shapes::make_shape("torus");
  const Mesh input = non_aligned(shape);
  Mesh fine, coarse;
  const auto rf = FR::remesh_curvature_aligned(input, fine);
  FR::Curvature_aligned_remeshing_options options;
  options.target_edge_length = 2 * rf.target_edge_length;
  const auto rc = FR::remesh_curvature_aligned(input, coarse, options);
  ASSERT_TRUE(rf.ok() && rc.ok());
  EXPECT_NEAR(rf.target_edge_length, mean_edge_length(input), 1e-12);
  const double ratio = double(rc.faces) / double(rf.faces);
  EXPECT_GT(ratio, 0.18);
  EXPECT_LT(ratio, 0.35);
  EXPECT_NEAR(mean_edge_length(coarse) / mean_edge_length(fine), 2.0, 0.3);
}

// A face target N gives about N faces, whatever the input's own edges: on the
// decimated torus (3072 long-edged triangles, whose mean edge length gives about
// 1200 quads) and on the generated torus's quads, N = 1500, 3072 and 6000 give
// N faces within 10 %; the spacing is sqrt(area / N); an explicit edge length wins.
TEST(Remesh, TargetFaceCountSetsTheResolution)
{
  Mesh decimated;
  ASSERT_TRUE(CGAL::IO::read_polygon_mesh(std::string(FLOWREP_DATA_DIR) + "/real/torus_decimated.obj", decimated));
  const Mesh quads = FR::shapes::make_shape("torus").mesh;
  for(const Mesh* input : std::initializer_list<const Mesh*>{&decimated, &quads}) {
    Mesh triangles = *input;
    PMP::triangulate_faces(triangles);
    const double area = CGAL::to_double(PMP::area(triangles));
    for(std::size_t n : {1500u, 3072u, 6000u}) {
      FR::Curvature_aligned_remeshing_options options;
      options.target_face_count = n;
      Mesh output;
      const auto r = FR::remesh_curvature_aligned(*input, output, options);
      ASSERT_TRUE(r.ok()) << r.message;
      EXPECT_NEAR(r.target_edge_length, std::sqrt(area / double(n)), 1e-9 * r.target_edge_length);
      EXPECT_NEAR(double(r.faces) / double(n), 1.0, 0.1) << n << " faces asked, " << r.faces << " made";
    }
  }
  FR::Curvature_aligned_remeshing_options both;
  both.target_face_count = 6000;
  both.target_edge_length = 0.2;
  Mesh output;
  EXPECT_EQ(FR::remesh_curvature_aligned(decimated, output, both).target_edge_length, 0.2);
}

// A quad mesh (polygon input, triangulated inside), a real scanned-like mesh,
// and a mesh of slivers (QuadriFlow's oloid: strips 1.73 long and 0.006 wide
// meeting in fans; doc/design_decisions.md, "Curvature-aligned remeshing: sliver inputs").
TEST(Remesh, BundledMeshes)
{
  for(const char* name : {"torus.obj", "real/spot_quadrangulated.obj", "real/oloid_quadriflow.obj"}) {
    Mesh input, output;
    ASSERT_TRUE(CGAL::IO::read_polygon_mesh(std::string(FLOWREP_DATA_DIR) + "/" + name, input));
    const auto r = FR::remesh_curvature_aligned(input, output);
    ASSERT_TRUE(r.ok()) << name << ": " << r.message;
    const double hd = hausdorff_percent(input, output);
    std::printf("[remesh] %-16s in %6zu faces -> %6zu faces, quads %5.1f %%, Hausdorff %.3f %%, %.3f s\n", name,
                std::size_t(num_faces(input)), r.faces, 100 * r.quad_share(), hd, r.seconds);
    EXPECT_TRUE(CGAL::is_valid_polygon_mesh(output)) << name;
    EXPECT_EQ(r.border_edges, 0u) << name;
    EXPECT_GE(r.quad_share(), 0.80) << name;
    if(std::string(name) != "real/spot_quadrangulated.obj") { // smooth or developable: the fidelity target
      EXPECT_LE(hd, 0.2) << name;
    }
  }
}

// An open mesh whose hole ends a tube (the vase's mouth, on Blender's decimated
// triangles): the vertex normals around the mouth point away from its axis and
// cancel, so only the input's border halfedges tell the walk around the hole from
// a face; the output keeps one open boundary of about the mouth's length (2 pi r
// over the lattice spacing) and stays close to the input (a cap over the mouth
// would be about r, 13 % of the diagonal, away).
TEST(Remesh, HoleAtTheEndOfATubeStaysOpen)
{
  Mesh input, output;
  ASSERT_TRUE(CGAL::IO::read_polygon_mesh(std::string(FLOWREP_DATA_DIR) + "/real/vase_decimated.obj", input));
  const auto r = FR::remesh_curvature_aligned(input, output);
  ASSERT_TRUE(r.ok()) << r.message;
  double mouth = 0; // the input's boundary length
  for(auto h : halfedges(input))
    if(input.is_border(h))
      mouth += std::sqrt(CGAL::squared_distance(input.point(source(h, input)), input.point(target(h, input))));
  const double expected_edges = mouth / r.target_edge_length;
  EXPECT_GT(double(r.border_edges), 0.7 * expected_edges);
  EXPECT_LT(double(r.border_edges), 1.3 * expected_edges);
  std::vector<Mesh::Halfedge_index> loops;
  CGAL::Polygon_mesh_processing::extract_boundary_cycles(output, std::back_inserter(loops));
  EXPECT_EQ(loops.size(), 1u);
  EXPECT_LT(hausdorff_percent(input, output), 1.0);
}

// Distance from `p` to the nearest boundary edge of `m` (infinity if it has none).
double distance_to_border(const Mesh& m, const Kernel::Point_3& p)
{
  double best = std::numeric_limits<double>::infinity();
  for(auto h : halfedges(m))
    if(m.is_border(h))
      best = std::min(best, std::sqrt(CGAL::squared_distance(
                                p, Kernel::Segment_3(m.point(source(h, m)), m.point(target(h, m))))));
  return best;
}

// The boundary of an open mesh remeshed at a face target: every border vertex of
// the output on the input's boundary (within a tenth of a spacing: the chords of
// the working mesh), about as many border edges as lattice steps fit along it (its
// length over the spacing, within 5 %: the lattice stretches a little along a
// boundary; a lattice point lost makes the boundary detour through the next row),
// and the output close to the input.
void expect_open_boundary_kept(const std::string& file, std::size_t faces, double max_hausdorff_percent)
{
  Mesh input, output;
  ASSERT_TRUE(CGAL::IO::read_polygon_mesh(std::string(FLOWREP_DATA_DIR) + "/real/" + file + ".obj", input));
  FR::Curvature_aligned_remeshing_options options;
  options.target_face_count = faces;
  const auto r = FR::remesh_curvature_aligned(input, output, options);
  ASSERT_TRUE(r.ok()) << r.message;
  double length = 0;
  for(auto h : halfedges(input))
    if(input.is_border(h))
      length += std::sqrt(CGAL::squared_distance(input.point(source(h, input)), input.point(target(h, input))));
  const double steps = length / r.target_edge_length;
  EXPECT_NEAR(double(r.border_edges) / steps, 1.0, 0.05) << file << " " << faces;
  double off_border = 0;
  for(auto h : halfedges(output))
    if(output.is_border(h))
      off_border = std::max(off_border, distance_to_border(input, output.point(target(h, output))));
  EXPECT_LE(off_border, 0.1 * r.target_edge_length) << file << " " << faces;
  const double hd = hausdorff_percent(input, output);
  std::printf("[remesh] %-26s %4zu faces asked: %4zu made, %3zu border edges for %.2f spacings, border %.3f h "
              "from the input's, Hausdorff %.3f %%\n",
              file.c_str(), faces, r.faces, r.border_edges, steps, off_border / r.target_edge_length, hd);
  EXPECT_LE(hd, max_hausdorff_percent) << file << " " << faces;
}

// The decimated vase at 1473 faces (`flowrep --remesh-faces 1473`, spacing
// 0.0988): its mouth's working edges are 0.98 spacings long, and two of them,
// whose lattices differ in phase by 0.03 spacing, rounded their origins to
// lattice points two apart, so the mouth's lattice point between them had no
// vertex, the two faces beside it were missing and the boundary ran through the
// next row (35 border edges, 1.4 spacings below the mouth, 3.7 % of the diagonal
// away). The edge is split and the fields solved again (skipped_crease_edges()):
// 32 border edges on the mouth, 0.20 % like the spacings around it.
TEST(Remesh, CoarseVaseKeepsEveryLatticePointOfItsMouth)
{
  expect_open_boundary_kept("vase_decimated", 1473, 0.3);
}

// The same on the decimated cylinder band at 550 faces (spacing 0.131): a lattice
// point of a rim lost the same way made 104 border edges for 96 spacings, 1.3
// spacings off the rim and 5.3 % of the diagonal away; 94 on the rims and 0.14 %
// once its edge is split (the stage's fidelity target, 0.2 %).
TEST(Remesh, CoarseOpenBandKeepsEveryLatticePointOfItsRims)
{
  expect_open_boundary_kept("cylinder_band_decimated", 550, 0.2);
}

// Bad inputs: a clear status and message, and the output left as it was.// Bad inputs: a clear status and message, and the output left as it was.
TEST(Remesh, BadInputsFailWithAReason)
{
  Mesh sentinel;
  sentinel.add_vertex(Kernel::Point_3(1, 2, 3));
  auto expect_failure = [&](const Mesh& input, FR::Remeshing_status status) {
    Mesh output = sentinel;
    const auto r = FR::remesh_curvature_aligned(input, output);
    EXPECT_EQ(r.status, status);
    EXPECT_FALSE(r.message.empty());
    EXPECT_EQ(num_vertices(output), 1u);
    EXPECT_EQ(num_faces(output), 0u);
  };
  expect_failure(Mesh(), FR::Remeshing_status::EMPTY_INPUT);

  Mesh nan_mesh = FR::shapes::make_shape("torus", 0.75).mesh;
  nan_mesh.point(*vertices(nan_mesh).begin()) = Kernel::Point_3(std::nan(""), 0, 0);
  expect_failure(nan_mesh, FR::Remeshing_status::INVALID_INPUT);

  Mesh pinched; // two triangles sharing only a vertex: a non-manifold vertex
  const auto o = pinched.add_vertex(Kernel::Point_3(0, 0, 0));
  const auto a = pinched.add_vertex(Kernel::Point_3(1, 0, 0)), b = pinched.add_vertex(Kernel::Point_3(0, 1, 0));
  const auto c = pinched.add_vertex(Kernel::Point_3(-1, 0, 0)), d = pinched.add_vertex(Kernel::Point_3(0, -1, 0));
  pinched.add_face(o, a, b);
  pinched.add_face(o, c, d);
  ASSERT_EQ(num_faces(pinched), 2u);
  expect_failure(pinched, FR::Remeshing_status::INVALID_INPUT);

  FR::Curvature_aligned_remeshing_options huge; // a lattice far coarser than the shape
  huge.target_edge_length = 100;
  Mesh output = sentinel;
  const auto r = FR::remesh_curvature_aligned(FR::shapes::make_shape("torus", 0.75).mesh, output, huge);
  if(!r.ok()) {
    EXPECT_EQ(r.status, FR::Remeshing_status::EXTRACTION_FAILED);
    EXPECT_EQ(num_vertices(output), 1u);
  } else
    EXPECT_TRUE(CGAL::is_valid_polygon_mesh(output));
}

// prepare_input() (the remesh step of the pipeline): the generator's aligned
// quads are kept under AUTO, their non-aligned triangles are remeshed, NEVER and
// ALWAYS do what they say, and a failed remesh leaves the output untouched.
TEST(Prepare_input, RemeshesWhatIsNotAlignedQuads)
{
  const FR::shapes::Generated_shape shape = FR::shapes::make_shape("torus");
  Mesh remeshed;
  const FR::Input_preparation_result kept = FR::prepare_input(shape.mesh, remeshed);
  ASSERT_TRUE(kept.ok()) << kept.message;
  EXPECT_FALSE(kept.remeshed) << kept.reason;
  EXPECT_EQ(kept.quad_share, 1.0);
  EXPECT_LT(kept.alignment_deg, 3.0);
  EXPECT_TRUE(remeshed.is_empty());

  const Mesh triangles = non_aligned(shape);
  const FR::Input_preparation_result done = FR::prepare_input(triangles, remeshed);
  ASSERT_TRUE(done.ok()) << done.message;
  EXPECT_TRUE(done.remeshed);
  EXPECT_EQ(done.quad_share, 0.0);
  EXPECT_GT(done.alignment_deg, 15.0);
  EXPECT_LT(done.alignment_deg_after, 0.5 * done.alignment_deg);
  EXPECT_GT(done.remeshing.quad_share(), 0.85);
  EXPECT_EQ(std::size_t(num_faces(remeshed)), done.remeshing.faces);
  EXPECT_GT(done.hausdorff_percent_diag, 0.0);
  EXPECT_LT(done.hausdorff_percent_diag, 1.0);

  FR::Input_preparation_options never, always;
  never.remesh = FR::Remesh_policy::NEVER;
  always.remesh = FR::Remesh_policy::ALWAYS;
  Mesh untouched;
  EXPECT_FALSE(FR::prepare_input(triangles, untouched, never).remeshed);
  EXPECT_TRUE(untouched.is_empty());
  const FR::Input_preparation_result forced = FR::prepare_input(shape.mesh, untouched, always);
  ASSERT_TRUE(forced.ok()) << forced.message;
  EXPECT_TRUE(forced.remeshed);
  EXPECT_FALSE(untouched.is_empty());

  // A tetrahedron with the lattice as long as its edges: the remesh is refused
  // (too far from the input) and the output keeps what it held.
  Mesh tetrahedron;
  const auto a = tetrahedron.add_vertex({0, 0, 0}), b = tetrahedron.add_vertex({1, 0, 0}),
             c = tetrahedron.add_vertex({0, 1, 0}), d = tetrahedron.add_vertex({0, 0, 1});
  tetrahedron.add_face(a, c, b);
  tetrahedron.add_face(a, b, d);
  tetrahedron.add_face(b, c, d);
  tetrahedron.add_face(a, d, c);
  const std::size_t before = num_faces(untouched);
  const FR::Input_preparation_result failed = FR::prepare_input(tetrahedron, untouched);
  EXPECT_TRUE(failed.remeshed);
  EXPECT_FALSE(failed.ok());
  EXPECT_NE(failed.message.find("from the input"), std::string::npos) << failed.message;
  EXPECT_EQ(std::size_t(num_faces(untouched)), before);
}

// The second criterion of AUTO (remesh_after_network()): QuadriFlow's quads of the
// generated torus pass the measures (all quads, 10 degrees off the principal
// directions, under the 17.5 threshold) and are kept, but their network has no
// flowline and one region of d_c >= d_max: every straight grid line of that mesh
// runs into one of its 20 irregular vertices, so no reliable flowline closes and,
// without trims, none can cross a region. Remeshed, the network meets the promise
// with the aligned torus' 8 closed flowlines (within the invariance target's +-1).
// Crane's aligned oloid (17 degrees) is kept, its network meets the promise, and
// the second criterion leaves it alone; so does NEVER.
TEST(Prepare_input, RemeshesAfterTheNetworkBreaksTheDmaxPromise)
{
  auto network = [](const Mesh& m, FR::Curve_network_result<Mesh>& result) {
    FR::compute_curve_network(m, result);
    return result.optimizer_report().regions_above_threshold.size();
  };
  Mesh quadriflow;
  ASSERT_TRUE(CGAL::IO::read_polygon_mesh(std::string(FLOWREP_DATA_DIR) + "/real/torus_quadriflow.obj", quadriflow));
  Mesh remeshed;
  const FR::Input_preparation_result kept = FR::prepare_input(quadriflow, remeshed);
  ASSERT_TRUE(kept.ok()) << kept.message;
  EXPECT_FALSE(kept.remeshed) << kept.reason;
  FR::Curve_network_result<Mesh> raw;
  const std::size_t raw_above = network(quadriflow, raw);
  EXPECT_GE(raw_above, 1u);
  EXPECT_EQ(raw.network().number_of_curves(), 0u);

  FR::Input_preparation_options never;
  never.remesh = FR::Remesh_policy::NEVER;
  EXPECT_FALSE(FR::remesh_after_network(quadriflow, remeshed, kept, raw_above, never).remeshed);
  EXPECT_TRUE(remeshed.is_empty());

  const FR::Input_preparation_result again = FR::remesh_after_network(quadriflow, remeshed, kept, raw_above);
  ASSERT_TRUE(again.ok()) << again.message;
  ASSERT_TRUE(again.remeshed);
  EXPECT_EQ(again.regions_above_dmax_before, raw_above);
  EXPECT_NE(again.reason.find("d_c >= d_max"), std::string::npos) << again.reason;
  EXPECT_EQ(std::size_t(num_faces(remeshed)), again.remeshing.faces);
  EXPECT_LT(again.alignment_deg_after, again.alignment_deg);
  FR::Curve_network_result<Mesh> fixed;
  EXPECT_EQ(network(remeshed, fixed), 0u);
  EXPECT_GE(fixed.network().number_of_curves(), 7u);
  EXPECT_LE(fixed.network().number_of_curves(), 9u);

  Mesh oloid, untouched;
  ASSERT_TRUE(CGAL::IO::read_polygon_mesh(std::string(FLOWREP_DATA_DIR) + "/real/oloid1024_quad.obj", oloid));
  const FR::Input_preparation_result aligned = FR::prepare_input(oloid, untouched);
  ASSERT_TRUE(aligned.ok()) << aligned.message;
  EXPECT_FALSE(aligned.remeshed) << aligned.reason;
  FR::Curve_network_result<Mesh> oloid_network;
  const std::size_t oloid_above = network(oloid, oloid_network);
  EXPECT_EQ(oloid_above, 0u);
  EXPECT_FALSE(FR::remesh_after_network(oloid, untouched, aligned, oloid_above).remeshed);
  EXPECT_TRUE(untouched.is_empty());

  // a mesh that prepare_input() remeshed already is not remeshed (and run) again
  Mesh twice;
  EXPECT_FALSE(FR::remesh_after_network(quadriflow, twice, again, 1).remeshed);
  EXPECT_TRUE(twice.is_empty());
}

// The whole chain on remeshed triangles: the network of the remeshed torus has
// flowlines and every region below d_max (11 curves where the aligned torus has
// 8: the invariance target is the remesher's, doc/benchmarks.md), and its
// regularized polylines, computed on the remeshed surface, lie on the input
// surface once projected; before the projection they are measurably off it.
TEST(Prepare_input, PolylinesLieOnTheInputSurface)
{
  const FR::shapes::Generated_shape shape = FR::shapes::make_shape("torus");
  const Mesh input = non_aligned(shape);
  Mesh remeshed;
  const FR::Input_preparation_result prep = FR::prepare_input(input, remeshed);
  ASSERT_TRUE(prep.ok() && prep.remeshed) << prep.message;
  FR::Curve_network_result<Mesh> result;
  FR::compute_curve_network(remeshed, result);
  const std::size_t flowlines = result.network().number_of_curves();
  EXPECT_GE(flowlines, 4u); // a torus needs at least two loops each way
  EXPECT_TRUE(result.optimizer_report().regions_above_threshold.empty());
  EXPECT_LT(result.max_region_error(), result.d_max());
  std::vector<std::vector<Kernel::Point_3>> polylines = FR::regularize_network(result.network()).polylines();
  const FR::internal::Surface_projector<Kernel> on_input(input, get(CGAL::vertex_point, input));
  auto farthest = [&] {
    double d = 0;
    std::size_t points = 0;
    for(const auto& line : polylines)
      for(const auto& p : line) {
        d = std::max(d, on_input.distance(p));
        ++points;
      }
    EXPECT_GT(points, 100u);
    return d;
  };
  const double diagonal = bbox_diagonal(input);
  const double before = farthest();
  FR::project_onto_surface(input, polylines);
  const double after = farthest();
  std::printf("[prepare_input] %zu curves; polylines from the input surface: %.2e of the diagonal before the "
              "projection, %.2e after\n", flowlines, before / diagonal, after / diagonal);
  EXPECT_GT(before, 1e-5 * diagonal);
  EXPECT_LT(after, 1e-9 * diagonal);
}

} // namespace

// The jet fit prepare_input() and remesh_after_network() hand on (so that stage 1
// need not fit again) is the fit of the mesh the pipeline runs on, value for value,
// and the trims computed from it are those stage 1 computes with its own fit; the
// Hausdorff samples that max_sample_distance() skips (certainly nearer than the
// maximum so far) leave the maximum as measuring every sample gives it, bit for bit.
namespace {

template <class Curvatures>
void expect_same_fit(const Mesh& m, const Curvatures& given)
{
  const FR::Mesh_context<Mesh> ctx(m);
  const auto fresh = FR::compute_principal_curvatures(ctx);
  ASSERT_EQ(given.size(), fresh.size());
  ASSERT_EQ(given.size(), std::size_t(num_vertices(m)));
  std::size_t valid = 0;
  for(auto v : vertices(m)) {
    ASSERT_EQ(given.is_valid(v), fresh.is_valid(v));
    valid += fresh.is_valid(v);
    EXPECT_EQ(given.k1(v), fresh.k1(v));
    EXPECT_EQ(given.k2(v), fresh.k2(v));
    EXPECT_EQ(given.b0(v), fresh.b0(v));
    EXPECT_EQ(given.d1(v), fresh.d1(v));
  }
  EXPECT_GT(valid, std::size_t(num_vertices(m)) / 2);
}

template <class Trims>
std::vector<std::vector<std::size_t>> trim_vertex_ids(const Trims& trims)
{
  std::vector<std::vector<std::size_t>> out;
  for(const auto& t : trims) {
    out.emplace_back();
    for(auto v : t.vertices)
      out.back().push_back(std::size_t(v));
  }
  return out;
}

} // namespace

TEST(Prepare_input, HandsOnTheJetFitOfTheMeshToUse)
{
  // kept: the fit of the input; stage 1 gives the same trims with it as without (the
  // beveled crease has two: data/beveled_crease.obj)
  const FR::shapes::Generated_shape shape = FR::shapes::make_shape("beveled_crease");
  Mesh remeshed;
  FR::Prepared_curvatures<Mesh> kept_fit;
  const FR::Input_preparation_result kept = FR::prepare_input(shape.mesh, remeshed, {}, &kept_fit);
  ASSERT_TRUE(kept.ok() && !kept.remeshed) << kept.reason;
  ASSERT_TRUE(kept_fit.has_value());
  expect_same_fit(shape.mesh, *kept_fit);
  FR::Curve_network_extractor<Mesh> own(shape.mesh), handed(shape.mesh);
  handed.set_principal_curvatures(&*kept_fit);
  const auto own_trims = trim_vertex_ids(own.detect_trim_curves());
  EXPECT_FALSE(own_trims.empty());
  EXPECT_EQ(trim_vertex_ids(handed.detect_trim_curves()), own_trims);
  // (stage 1 reads what it is handed: a fit of another mesh is refused)
  const FR::Principal_curvatures<Mesh, FR::Mesh_context<Mesh>::Geom_traits> other(
      CGAL::get_initialized_vertex_index_map(shape.mesh), 3);
  FR::Curve_network_extractor<Mesh> wrong(shape.mesh);
  wrong.set_principal_curvatures(&other);
  EXPECT_THROW(wrong.detect_trim_curves(), std::invalid_argument);

  // remeshed: the fit of the remeshed mesh, not of the input
  const Mesh triangles = non_aligned(FR::shapes::make_shape("torus"));
  FR::Prepared_curvatures<Mesh> done_fit;
  const FR::Input_preparation_result done = FR::prepare_input(triangles, remeshed, {}, &done_fit);
  ASSERT_TRUE(done.ok() && done.remeshed) << done.message;
  ASSERT_TRUE(done_fit.has_value());
  EXPECT_NE(done_fit->size(), std::size_t(num_vertices(triangles)));
  expect_same_fit(remeshed, *done_fit);

  // the second criterion: the fit of what it remeshed
  Mesh quadriflow, again_mesh;
  ASSERT_TRUE(CGAL::IO::read_polygon_mesh(std::string(FLOWREP_DATA_DIR) + "/real/torus_quadriflow.obj", quadriflow));
  const FR::Input_preparation_result as_is = FR::prepare_input(quadriflow, again_mesh);
  ASSERT_TRUE(as_is.ok() && !as_is.remeshed) << as_is.reason;
  FR::Prepared_curvatures<Mesh> again_fit;
  const FR::Input_preparation_result again = FR::remesh_after_network(quadriflow, again_mesh, as_is, 1, {}, &again_fit);
  ASSERT_TRUE(again.ok() && again.remeshed) << again.message;
  ASSERT_TRUE(again_fit.has_value());
  expect_same_fit(again_mesh, *again_fit);

  // the measured distance: every sample against the skipping maximum, both ways
  using GT = FR::Mesh_context<Mesh>::Geom_traits;
  const FR::Mesh_context<Mesh> in_ctx(triangles), out_ctx(remeshed);
  const FR::internal::Surface_projector<GT> on_input(triangles, get(CGAL::vertex_point, triangles));
  const FR::internal::Surface_projector<GT> on_output(remeshed, get(CGAL::vertex_point, remeshed));
  auto every_sample = [](const Mesh& from, const FR::internal::Surface_projector<GT>& to) {
    double d = 0;
    for(auto v : vertices(from))
      d = (std::max)(d, to.distance(from.point(v)));
    for(auto f : faces(from)) {
      double x = 0, y = 0, z = 0, n = 0;
      for(auto v : CGAL::vertices_around_face(halfedge(f, from), from)) {
        x += from.point(v).x();
        y += from.point(v).y();
        z += from.point(v).z();
        ++n;
      }
      d = (std::max)(d, to.distance(Kernel::Point_3(x / n, y / n, z / n)));
    }
    return d;
  };
  const double forth = every_sample(triangles, on_output), back = every_sample(remeshed, on_input);
  EXPECT_GT(forth, 0.0);
  EXPECT_GT(back, 0.0);
  EXPECT_EQ(FR::internal::max_sample_distance(in_ctx, on_output), forth);
  EXPECT_EQ(FR::internal::max_sample_distance(out_ctx, on_input), back);
  EXPECT_EQ(100 * (std::max)(forth, back) / CGAL::to_double(in_ctx.bbox_diagonal()), done.hausdorff_percent_diag);
}
