// SPDX-License-Identifier: GPL-3.0-or-later
// Principal curvatures (jet fitting) and trim curves on shapes with known answers.
#include <CGAL/FlowRep/Curve_network.h>
#include <CGAL/FlowRep/compute_principal_curvatures.h>
#include <CGAL/FlowRep/regularize_network.h>
#include <flowrep_shapes/generate_shapes.h>

#include <flowrep_shapes/test_shapes.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

namespace FR = CGAL::FlowRep;
using FR::shapes::Mesh;
using Kernel = FR::shapes::Kernel;

namespace {
const double pi = std::acos(-1.0);
}

// Torus: k2 = -1/r along the meridians, k1 = -cos v / (R + r cos v) along the
// parallels (outward normals, CGAL sign convention).
TEST(PrincipalCurvatures, TorusMatchesAnalytic)
{
  FR::shapes::Torus_parameters tp;
  const double R = tp.major_radius, r = tp.minor_radius;
  const Mesh mesh = FR::shapes::make_torus(tp);
  const auto pc = FR::compute_principal_curvatures(mesh);
  ASSERT_EQ(pc.size(), num_vertices(mesh));
  EXPECT_EQ(pc.number_of_invalid_vertices(), 0u);
  double worst_k1 = 0, worst_k2 = 0, worst_d1 = 0, worst_d2 = 0;
  for(auto v : vertices(mesh)) {
    const auto& p = mesh.point(v);
    const double u = std::atan2(p.y(), p.x());
    const double tv = std::atan2(p.z(), std::hypot(p.x(), p.y()) - R);
    const double k1 = -std::cos(tv) / (R + r * std::cos(tv)), k2 = -1 / r;
    worst_k1 = std::max(worst_k1, std::abs(pc.k1(v) - k1) * r); // relative to max |k| = 1/r
    worst_k2 = std::max(worst_k2, std::abs(pc.k2(v) - k2) / std::abs(k2));
    const Kernel::Vector_3 tu(-std::sin(u), std::cos(u), 0);
    const Kernel::Vector_3 tvv(-std::sin(tv) * std::cos(u), -std::sin(tv) * std::sin(u), std::cos(tv));
    worst_d1 = std::max(worst_d1, std::acos(std::min(1.0, std::abs(pc.d1(v) * tu))) * 180 / pi);
    worst_d2 = std::max(worst_d2, std::acos(std::min(1.0, std::abs(pc.d2(v) * tvv))) * 180 / pi);
  }
  std::printf("worst k1 %g k2 %g d1 %g d2 %g\n", worst_k1, worst_k2, worst_d1, worst_d2);
  EXPECT_LT(worst_k1, 0.03);
  EXPECT_LT(worst_k2, 0.03);
  EXPECT_LT(worst_d1, 2.0);
  EXPECT_LT(worst_d2, 2.0);
}

// CGAL's SVD and the (default) complete orthogonal decomposition solve the same
// least-squares systems: same minimum-norm solution.
TEST(PrincipalCurvatures, SolversAgree)
{
  FR::shapes::Torus_parameters tp;
  tp.meridians = 40;
  tp.parallels = 17;
  const Mesh mesh = FR::shapes::make_torus(tp);
  FR::Principal_curvature_options svd;
  svd.solver = FR::Jet_fitting_solver::SVD;
  const auto a = FR::compute_principal_curvatures(mesh);
  const auto b = FR::compute_principal_curvatures(mesh, svd);
  for(auto v : vertices(mesh)) {
    EXPECT_NEAR(a.k1(v), b.k1(v), 1e-9);
    EXPECT_NEAR(a.k2(v), b.k2(v), 1e-9);
    EXPECT_NEAR(a.b0(v), b.b0(v), 1e-7);
    EXPECT_NEAR(a.b3(v), b.b3(v), 1e-7);
    EXPECT_NEAR(std::abs(a.d1(v) * b.d1(v)), 1.0, 1e-9);
  }
}

// The next number of a xorshift sequence, in [-1, 1): the fitters' tests' scattered samples.
static double xorshift_uniform(std::uint64_t& state)
{
  state ^= state << 13;
  state ^= state >> 7;
  state ^= state << 17;
  return double(state >> 11) / double(1ull << 52) - 1.0;
}

// internal::Jet_fitter fills the least-squares matrix by running products
// instead of std::pow; on scattered patches of a quartic height field, in a
// tilted frame, it returns CGAL::Monge_via_jet_fitting's Monge form up to
// rounding: same origin, directions, curvatures and 3rd/4th-order coefficients.
TEST(PrincipalCurvatures, JetFitterMatchesCgalFitter)
{
  using SC = CGAL::Simple_cartesian<double>;
  using Solver = FR::internal::Eigen_cod_solver;
  CGAL::Monge_via_jet_fitting<SC, SC, Solver> cgal_fitter;
  FR::internal::Jet_fitter<Solver> fitter;
  std::uint64_t state = 12345;
  auto uniform = [&state]() { return xorshift_uniform(state); };
  const SC::Vector_3 ex(0.8, 0.6, 0), ey(-0.36, 0.48, 0.8), ez(0.48, -0.64, 0.6); // orthonormal
  for(int patch = 0; patch < 50; ++patch) {
    const double c[5] = {uniform(), uniform(), uniform(), 0.3 * uniform(), 0.3 * uniform()};
    const double scale = 0.05 + 0.5 * (uniform() + 1);
    std::vector<SC::Point_3> pts;
    for(int i = 0; i < 40; ++i) {
      const double x = scale * uniform(), y = scale * uniform();
      const double z = c[0] * x * x + c[1] * x * y + c[2] * y * y + c[3] * x * x * x * y + c[4] * y * y * y * y;
      pts.push_back(SC::Point_3(1, 2, 3) + x * ex + y * ey + z * ez);
    }
    const auto a = cgal_fitter(pts.begin(), pts.end(), 4, 4);
    const auto b = fitter(pts.begin(), pts.end(), 4, 4);
    ASSERT_EQ(a.coefficients().size(), b.coefficients().size());
    ASSERT_EQ(b.coefficients().size(), 11u);
    for(std::size_t k = 0; k < 11; ++k)
      EXPECT_NEAR(a.coefficients()[k], b.coefficients()[k], 1e-8 * (1 + std::abs(a.coefficients()[k])))
          << "patch " << patch << " coefficient " << k;
    EXPECT_LT(CGAL::squared_distance(a.origin(), b.origin()), 1e-20);
    EXPECT_NEAR(a.maximal_principal_direction() * b.maximal_principal_direction(), 1.0, 1e-9);
    EXPECT_NEAR(a.normal_direction() * b.normal_direction(), 1.0, 1e-9);
    EXPECT_NEAR(cgal_fitter.condition_number(), fitter.condition_number(),
                1e-6 * cgal_fitter.condition_number());
  }
}

// internal::Jet_fitter's Monge basis (its 2 x 2 matrices in plain doubles) is
// CGAL's compute_Monge_basis() bit for bit: on scattered patches of quadratic
// to quartic height fields in tilted frames, cubic and quartic jets, the two
// give the same origin, directions, normal and coefficients, compared with ==.
TEST(PrincipalCurvatures, JetFitterMongeBasisIsCgalsBitForBit)
{
  using SC = CGAL::Simple_cartesian<double>;
  using Solver = FR::internal::Eigen_cod_solver;
  FR::internal::Jet_fitter<Solver> fitter, reference;
  reference.cgal_monge_basis = true;
  std::uint64_t state = 987654321;
  auto uniform = [&state]() { return xorshift_uniform(state); };
  const SC::Vector_3 ex(0.8, 0.6, 0), ey(-0.36, 0.48, 0.8), ez(0.48, -0.64, 0.6); // orthonormal
  auto same = [](const SC::Vector_3& a, const SC::Vector_3& b) { return a.x() == b.x() && a.y() == b.y() && a.z() == b.z(); };
  for(int patch = 0; patch < 200; ++patch) {
    const double c[6] = {uniform(), uniform(), uniform(), 0.3 * uniform(), 0.3 * uniform(), 2 * uniform()};
    const double scale = 0.05 + 0.5 * (uniform() + 1);
    std::vector<SC::Point_3> pts;
    for(int i = 0; i < 30; ++i) {
      const double x = scale * uniform(), y = scale * uniform();
      const double z = c[5] * x + c[0] * x * x + c[1] * x * y + c[2] * y * y + c[3] * x * x * x * y + c[4] * y * y * y * y;
      pts.push_back(SC::Point_3(1, 2, 3) + x * ex + y * ey + z * ez);
    }
    const std::size_t degree = patch % 2 == 0 ? 3 : 4;
    const auto a = reference(pts.begin(), pts.end(), degree, degree);
    const auto b = fitter(pts.begin(), pts.end(), degree, degree);
    ASSERT_EQ(a.coefficients().size(), b.coefficients().size());
    for(std::size_t k = 0; k < a.coefficients().size(); ++k)
      EXPECT_EQ(a.coefficients()[k], b.coefficients()[k]) << "patch " << patch << " coefficient " << k;
    EXPECT_TRUE(a.origin() == b.origin()) << "patch " << patch;
    EXPECT_TRUE(same(a.maximal_principal_direction(), b.maximal_principal_direction())) << "patch " << patch;
    EXPECT_TRUE(same(a.minimal_principal_direction(), b.minimal_principal_direction())) << "patch " << patch;
    EXPECT_TRUE(same(a.normal_direction(), b.normal_direction())) << "patch " << patch;
  }
}

// A fit needs (d+1)(d+2)/2 points: on a component that small every vertex is
// invalid (and has zero curvature), whatever the rings.
TEST(PrincipalCurvatures, TooFewPointsAreInvalid)
{
  Mesh mesh;
  auto a = mesh.add_vertex(Kernel::Point_3(0, 0, 0)), b = mesh.add_vertex(Kernel::Point_3(1, 0, 0)),
       c = mesh.add_vertex(Kernel::Point_3(1, 1, 0.2)), d = mesh.add_vertex(Kernel::Point_3(0, 1, 0));
  mesh.add_face(a, b, c, d);
  const auto pc = FR::compute_principal_curvatures(mesh);
  EXPECT_EQ(pc.number_of_invalid_vertices(), 4u);
  EXPECT_EQ(pc.k1(a), 0.0);
  FR::Principal_curvature_options bad;
  bad.monge_degree = 5;
  EXPECT_THROW(FR::compute_principal_curvatures(mesh, bad), std::invalid_argument);
}

// Tangential jitter of 5 % of an edge moves the fitted curvature little.
TEST(PrincipalCurvatures, JitteredTorusStaysClose)
{
  FR::shapes::Torus_parameters tp;
  const double R = tp.major_radius, r = tp.minor_radius;
  FR::shapes::Perturbation jitter;
  jitter.jitter = 0.05;
  const Mesh mesh = FR::shapes::make_shape("torus", 1.0, jitter).mesh; // the default torus, on-surface jitter
  const auto pc = FR::compute_principal_curvatures(mesh);
  double worst = 0;
  for(auto v : vertices(mesh)) {
    const auto& p = mesh.point(v);
    const double tv = std::atan2(p.z(), std::hypot(p.x(), p.y()) - R);
    worst = std::max(worst, std::abs(pc.k1(v) + std::cos(tv) / (R + r * std::cos(tv))) * r);
    worst = std::max(worst, std::abs(pc.k2(v) + 1 / r) * r);
  }
  EXPECT_LT(worst, 0.10);
}

TEST(PrincipalCurvatures, ThreadCountInvariance)
{
  FR::shapes::Torus_parameters tp;
  tp.meridians = 40;
  tp.parallels = 17;
  const Mesh mesh = FR::shapes::make_torus(tp);
  FR::Principal_curvature_options o1;
  o1.threads = 1;
  const auto ref = FR::compute_principal_curvatures(mesh, o1);
  for(unsigned t : {2u, 3u, 7u}) {
    FR::Principal_curvature_options o;
    o.threads = t;
    const auto pc = FR::compute_principal_curvatures(mesh, o);
    EXPECT_TRUE(pc.k1_values() == ref.k1_values()) << t;
    EXPECT_TRUE(pc.k2_values() == ref.k2_values()) << t;
    EXPECT_TRUE(pc.b0_values() == ref.b0_values()) << t;
    EXPECT_TRUE(pc.b3_values() == ref.b3_values()) << t;
    EXPECT_TRUE(pc.P1_values() == ref.P1_values()) << t;
    EXPECT_TRUE(pc.P2_values() == ref.P2_values()) << t;
    EXPECT_TRUE(pc.d1_values() == ref.d1_values()) << t;
    EXPECT_TRUE(pc.d2_values() == ref.d2_values()) << t;
  }
}

// ---------------------------------------------------------------- trim curves
#include <CGAL/FlowRep/detect_trim_curves.h>
#include <CGAL/FlowRep/IO/read_mesh.h>
#include <CGAL/FlowRep/IO/write_trim_curves_obj.h>

#include <CGAL/Polygon_mesh_processing/orientation.h>
#include <CGAL/boost/graph/Euler_operations.h>

#include <map>
#include <sstream>
#include <string>

namespace {

using Curves = std::vector<FR::Trim_curve<Mesh>>;

struct Summary
{
  std::size_t boundary = 0, crease = 0, ridge = 0, closed = 0;
  std::size_t total() const { return boundary + crease + ridge; }
};

Summary summarize(const Curves& curves)
{
  Summary s;
  for(const auto& c : curves) {
    s.boundary += c.source == FR::Trim_source::BOUNDARY;
    s.crease += c.source == FR::Trim_source::CREASE;
    s.ridge += c.source == FR::Trim_source::RIDGE;
    s.closed += c.closed;
  }
  return s;
}

// Structural invariants every output must satisfy.
void check_well_formed(const Mesh& mesh, const Curves& curves)
{
  for(const auto& c : curves) {
    ASSERT_GE(c.vertices.size(), 2u);
    ASSERT_EQ(c.halfedges.size(), c.closed ? c.vertices.size() : c.vertices.size() - 1);
    if(c.closed) {
      EXPECT_NE(c.vertices.front(), c.vertices.back());
    }
    for(std::size_t i = 0; i < c.halfedges.size(); ++i) {
      EXPECT_EQ(mesh.source(c.halfedges[i]), c.vertices[i]);
      EXPECT_EQ(mesh.target(c.halfedges[i]), c.vertices[(i + 1) % c.vertices.size()]);
      if(c.source == FR::Trim_source::BOUNDARY) {
        EXPECT_FALSE(mesh.is_border(c.halfedges[i]));
      }
    }
  }
  // No edge in two curves.
  std::map<std::size_t, int> uses;
  for(const auto& c : curves)
    for(auto h : c.halfedges)
      EXPECT_EQ(++uses[std::size_t(mesh.edge(h))], 1);
  // Curves are split exactly at corners (trim degree != 2), and no trim with a
  // free end is shorter than the default 5 edges (only loops and curves
  // linking two trims may be shorter).
  std::map<std::size_t, int> degree;
  for(const auto& c : curves)
    for(auto h : c.halfedges) {
      ++degree[std::size_t(mesh.source(h))];
      ++degree[std::size_t(mesh.target(h))];
    }
  for(const auto& c : curves) {
    for(std::size_t i = 1; i + 1 < c.vertices.size(); ++i)
      EXPECT_EQ(degree[std::size_t(c.vertices[i])], 2);
    if(!c.closed && c.source != FR::Trim_source::BOUNDARY &&
       (degree[std::size_t(c.vertices.front())] == 1 || degree[std::size_t(c.vertices.back())] == 1)) {
      EXPECT_GE(c.halfedges.size(), 5u);
    }
  }
}

Curves run(const Mesh& mesh, FR::Trim_curve_statistics* st = nullptr,
           const FR::Trim_curve_options& opt = FR::Trim_curve_options())
{
  const FR::Mesh_context<Mesh> ctx(mesh);
  FR::Trim_curve_statistics local;
  Curves c = FR::detect_trim_curves(ctx, opt, st ? st : &local);
  const FR::Trim_curve_statistics& s = st ? *st : local;
  std::printf("  boundary %zu crease %zu (unsharp %zu; bands %zu, strips %zu, curved %zu) ridges %zu strong %zu max %.3f snapped %zu (unsharp %zu) dup %zu "
              "absorbed %zu gaps %zu spurs %zu -> %zu curves:",
              s.boundary_edges, s.crease_edges, s.unsharp_crease_edges, s.band_edges, s.band_strip_edges, s.curved_band_edges, s.ridge_lines, s.strong_ridge_lines,
              s.max_ridge_measure, s.snapped_ridge_edges, s.unsharp_ridge_edges, s.duplicate_ridge_edges,
              s.absorbed_crease_edges, s.gaps_closed, s.spur_edges_removed, c.size());
  for(const auto& cc : c)
    std::printf(" %s%s%zu", FR::trim_source_name(cc.source), cc.closed ? "*" : "-", cc.halfedges.size());
  std::printf("\n");
  check_well_formed(mesh, c);
  return c;
}

Mesh perturbed(const trim_test::Polygon_soup& soup)
{
  Mesh mesh = trim_test::to_mesh(soup);
  FR::shapes::Perturbation p;
  p.jitter = 0.05;
  p.triangle_fraction = 0.10;
  FR::shapes::perturb_mesh(mesh, p);
  return mesh;
}

} // namespace

// -------------- the generated shapes (doc/design_decisions.md, "Test shapes")

namespace {

namespace S = FR::shapes;

// Expected trim curves of each generated shape: `sharp` closed non-boundary
// loops (creases, or the beveled creases for which Ridges_3 is needed) and
// `boundary` loops, nothing else.
struct Expected
{
  const char* name;
  std::size_t sharp;
  std::size_t boundary;
};

const Expected expected[] = {
    {"torus", 0, 0},         {"capped_cylinder", 2, 0}, {"vase", 1, 1},          {"spheroid", 0, 0},
    {"rounded_box", 0, 0},   {"cylinder_band", 0, 2},   {"hyperboloid_band", 0, 2}, {"beveled_crease", 2, 0},
};

// 0: clean; 1: 5 % tangential jitter + 10 % of the quads split into triangles;
// 2: the same plus 6 singular pairs; 3: 10 % jitter; 4: 20 % of the quads
// split; 5: 10 % jitter and 20 % split (the perturbations under which the
// trims must not change, doc/design_decisions.md "Trims at the mesh's resolution").
S::Perturbation variant_perturbation(int variant)
{
  S::Perturbation p;
  if(variant == 1 || variant == 2) {
    p.jitter = 0.05;
    p.triangle_fraction = 0.10;
  }
  if(variant == 2)
    p.singular_pairs = 6;
  if(variant == 3 || variant == 5)
    p.jitter = 0.10;
  if(variant == 4 || variant == 5)
    p.triangle_fraction = 0.20;
  return p;
}

class Generated : public ::testing::TestWithParam<std::tuple<Expected, int>>
{};

std::string generated_name(const ::testing::TestParamInfo<std::tuple<Expected, int>>& info)
{
  return std::string(std::get<0>(info.param).name) + "_v" + std::to_string(std::get<1>(info.param));
}

} // namespace

void check_expected(const Expected& ex, int variant, double scale, std::uint32_t seed)
{
  S::Perturbation pert = variant_perturbation(variant);
  pert.seed = seed;
  S::Generated_shape shape = S::make_shape(ex.name, scale, pert);
  const Mesh& mesh = shape.mesh;
  std::printf("%s variant %d scale %.2f seed %u: %zu V %zu F\n", ex.name, variant, scale, unsigned(seed), std::size_t(num_vertices(mesh)), std::size_t(num_faces(mesh)));
  const Curves curves = run(mesh);
  const Summary s = summarize(curves);
  EXPECT_EQ(s.boundary, ex.boundary);
  EXPECT_EQ(s.crease + s.ridge, ex.sharp);
  EXPECT_EQ(s.closed, s.total()) << "every expected trim curve is a loop";

  // Ground truth: every border and crease edge is covered; a beveled crease is
  // followed within one ring of its middle line.
  const auto feature = S::edge_feature_map(shape.mesh);
  const auto mask = FR::trim_edge_mask(mesh, curves);
  std::size_t missed = 0, bevel = 0;
  for(auto e : edges(mesh)) {
    const S::Edge_feature f = feature[e];
    if((f == S::Edge_feature::BORDER || f == S::Edge_feature::CREASE) && !mask[std::size_t(e)])
      ++missed;
    bevel += f == S::Edge_feature::BEVEL;
  }
  EXPECT_EQ(missed, 0u);
  // Place: every trim vertex within one face ring of a labelled feature edge
  // (crease, bevel or border); cover: every bevel edge has a trim vertex
  // within one face ring.
  std::vector<char> near_feature(num_vertices(mesh), 0), trim_vertex(num_vertices(mesh), 0);
  for(auto e : edges(mesh))
    if(feature[e] != S::Edge_feature::SMOOTH)
      for(auto h : {halfedge(e, mesh), opposite(halfedge(e, mesh), mesh)})
        if(!is_border(h, mesh))
          for(auto v : CGAL::vertices_around_face(h, mesh))
            near_feature[std::size_t(v)] = 1;
  std::size_t off = 0;
  for(const auto& c : curves)
    for(auto v : c.vertices) {
      off += !near_feature[std::size_t(v)];
      trim_vertex[std::size_t(v)] = 1;
    }
  EXPECT_EQ(off, 0u) << "trim vertices away from the features";
  std::size_t uncovered = 0;
  for(auto e : edges(mesh)) {
    if(feature[e] != S::Edge_feature::BEVEL)
      continue;
    bool seen = false;
    for(auto h : {halfedge(e, mesh), opposite(halfedge(e, mesh), mesh)})
      for(auto v : CGAL::vertices_around_face(h, mesh))
        seen = seen || trim_vertex[std::size_t(v)];
    uncovered += !seen;
  }
  EXPECT_EQ(uncovered, 0u) << "bevel edges of " << bevel << " with no trim vertex within one ring";
}

TEST_P(Generated, ExpectedTrimCurves)
{
  check_expected(std::get<0>(GetParam()), std::get<1>(GetParam()), 1.0, 1);
}

// Other resolutions and random seeds of the perturbed variant.
class Generated_sweep : public ::testing::TestWithParam<Expected>
{};

TEST_P(Generated_sweep, OtherResolutionsAndSeeds)
{
  for(double scale : {0.75, 1.5}) {
    check_expected(GetParam(), 0, scale, 1);
    for(std::uint32_t seed : {2u, 3u})
      check_expected(GetParam(), 5, scale, seed);
  }
}

// The perturbation tests above cover every shape of the generator.
TEST(TrimCurves, EveryGeneratedShapeHasItsExpectedTrims)
{
  for(const std::string& name : S::shape_names())
    EXPECT_TRUE(std::any_of(std::begin(expected), std::end(expected),
                            [&](const Expected& e) { return name == e.name; }))
        << name << " has no expected trims";
}

INSTANTIATE_TEST_SUITE_P(Shapes, Generated,
                         ::testing::Combine(::testing::ValuesIn(expected), ::testing::Values(0, 1, 2, 3, 4, 5)),
                         generated_name);
INSTANTIATE_TEST_SUITE_P(Shapes, Generated_sweep, ::testing::ValuesIn(expected),
                         [](const ::testing::TestParamInfo<Expected>& info) { return std::string(info.param.name); });

// A sheet bent by `bend` kinks: the same trims whichever side its normals face
// (variants 2, 3: reversed; the crease is convex one way, concave the other).
TEST(TrimCurves, BentSheets)
{
  for(int bend : {1, 2, 4, 5}) {
    for(int variant = 0; variant < 4; ++variant) {
      const auto soup = trim_test::bent_sheet(bend);
      Mesh mesh = variant % 2 == 0 ? trim_test::to_mesh(soup) : perturbed(soup);
      if(variant >= 2)
        CGAL::Polygon_mesh_processing::reverse_face_orientations(mesh);
      std::printf("bend %d variant %d\n", bend, variant);
      const Summary s = summarize(run(mesh));
      if(bend <= 2) {  // a crease, or one beveled over two rows: sharp
        EXPECT_EQ(s.crease + s.ridge, 1u) << "bend " << bend << " variant " << variant;
        EXPECT_EQ(s.boundary, 2u) << "bend " << bend << " variant " << variant;
      } else {  // a rounding over >= 4 rows: smooth
        EXPECT_EQ(s.crease + s.ridge, 0u) << "bend " << bend << " variant " << variant;
        EXPECT_EQ(s.boundary, 1u) << "bend " << bend << " variant " << variant;
      }
    }
  }
}

// A bevel over two rows (two 44-degree kinks, a crest line for Ridges_3)
// between flanks that curve the same way by `flank_deg` per row: with flat or
// nearly flat flanks a soft crease, between flanks curving by 8 degrees per
// row (24 over three rows: a band of 88 degrees is not 6 times that) a smooth
// feature, although the band test alone passes it (44 per row against 8 beside)
// (doc/design_decisions.md, "Soft creases need flat flanks").
trim_test::Polygon_soup curved_flank_bevel(double flank_deg, int rows = 8, int nx = 24, double h = 0.1)
{
  std::vector<std::array<double, 2>> pr{{{0, 0}}};
  double dir = 0;
  auto step = [&]() { pr.push_back({{pr.back()[0] + h * std::cos(dir), pr.back()[1] + h * std::sin(dir)}}); };
  const double kink = 44 * pi / 180; // below the dihedral threshold: no edge is a crease
  for(int k = 0; k < rows; ++k) {
    step();
    if(k + 1 < rows)
      dir += flank_deg * pi / 180;
  }
  dir += kink;
  step();
  dir += kink;
  for(int k = 0; k < rows; ++k) {
    step();
    dir += flank_deg * pi / 180;
  }
  return trim_test::sheet(pr, nx * h, nx);
}

TEST(TrimCurves, SoftCreaseNeedsFlatFlanks)
{
  for(double flank_deg : {0.0, 2.0, 8.0}) {
    const Mesh mesh = trim_test::to_mesh(curved_flank_bevel(flank_deg));
    std::printf("bevel between flanks curving by %.0f degrees per row\n", flank_deg);
    const Summary s = summarize(run(mesh));
    EXPECT_EQ(s.crease + s.ridge, flank_deg < 5 ? 1u : 0u) << flank_deg;
    FR::Trim_curve_options no_flank_test;
    no_flank_test.sharp_flank_contrast = 0;
    const Summary without = summarize(run(mesh, nullptr, no_flank_test));
    EXPECT_EQ(without.crease + without.ridge, 1u) << flank_deg; // a band crease, and a crest line
  }
}

// A valley z = -s(y) v(x) on a quad grid of unit spacing: a 90-degree kink at
// x = 0 along |y| <= `half_length` that fades out over 6 rows beyond (s goes
// smoothly from 1 to 0), far from the border, between curved flanks (v(x) =
// |x| - x^2 / 8 up to |x| = 4, then flat: they turn by about 7 degrees per row)
// or flat ones (v(x) = |x|). Sharp at the mesh's resolution where it runs, so
// without the isolated-kink rule every one gives a crease trim. A short one
// between curved flanks (QuadriFlow's spot kinks its leg and neck junctions
// so, over 5 to 10 edges) is a kink of a smooth feature; a long one is a
// feature line that fades, and a short one between flat flanks a piece of a
// crease (doc/design_decisions.md, "Isolated kinks are not trims").
Mesh fading_valley(int half_length, bool flat_flanks)
{
  const int nx = flat_flanks ? 4 : 8, fade = 6, ny = half_length + fade + 4;
  trim_test::Polygon_soup soup;
  for(int j = -ny; j <= ny; ++j) {
    const double t = double(std::abs(j) - half_length) / fade;
    const double s = t <= 0 ? 1.0 : (t >= 1 ? 0.0 : 0.5 * (1 + std::cos(pi * t)));
    for(int i = -nx; i <= nx; ++i) {
      const double x = std::abs(i);
      const double v = flat_flanks ? x : (x <= 4 ? x - x * x / 8 : 2.0);
      soup.points.push_back(Kernel::Point_3(i, j, -s * v));
    }
  }
  const std::size_t w = std::size_t(2 * nx + 1);
  for(std::size_t j = 0; j + 1 < std::size_t(2 * ny + 1); ++j)
    for(std::size_t i = 0; i + 1 < w; ++i) {
      const std::size_t q = j * w + i;
      soup.faces.push_back({q, q + 1, q + w + 1, q + w});
    }
  return trim_test::to_mesh(soup);
}

TEST(TrimCurves, ShortIsolatedKinkIsNoTrim)
{
  FR::Trim_curve_options no_kink_test;
  no_kink_test.min_isolated_edges = 0;
  struct Case { int half_length; bool flat_flanks; std::size_t trims; };
  // 8 edges between curved flanks: a kink; 18 edges: a crease that fades;
  // 8 edges between flat flanks: a piece of a crease.
  for(const Case& k : {Case{2, false, 0}, Case{7, false, 1}, Case{2, true, 1}}) {
    const Mesh mesh = fading_valley(k.half_length, k.flat_flanks);
    std::printf("valley of half-length %d, %s flanks\n", k.half_length, k.flat_flanks ? "flat" : "curved");
    FR::Trim_curve_statistics st;
    const Summary s = summarize(run(mesh, &st));
    EXPECT_EQ(s.boundary, 1u) << k.half_length;
    EXPECT_EQ(s.crease + s.ridge, k.trims) << k.half_length << " " << k.flat_flanks;
    EXPECT_EQ(st.isolated_edges_removed > 0, k.trims == 0) << k.half_length << " " << k.flat_flanks;
    const Summary without = summarize(run(mesh, nullptr, no_kink_test));
    EXPECT_EQ(without.crease + without.ridge, 1u) << k.half_length << " " << k.flat_flanks;
  }
}

// Real quad meshes made by others. Spot is smooth and closed: its ears, horns
// and muzzle are strongly curved but round at the mesh's resolution, so no
// trim. The oloid (convex hull of two circles) is smooth except along its two
// circular arcs, a crease whose angle fades towards the arcs' ends: exactly
// two trims, one per arc.
TEST(TrimCurves, RealMeshes)
{
  for(const char* file : {"spot_quadrangulated.obj", "oloid1024_quad.obj"}) {
    Mesh mesh;
    const auto r = FR::read_mesh(std::string(FLOWREP_DATA_DIR) + "/real/" + file, mesh);
    ASSERT_TRUE(r.ok()) << r.message;
    std::printf("%s: %zu V %zu F\n", file, std::size_t(num_vertices(mesh)), std::size_t(num_faces(mesh)));
    const Curves curves = run(mesh);
    const Summary sm = summarize(curves);
    EXPECT_EQ(sm.boundary, 0u);
    if(std::string(file).find("oloid") != std::string::npos) {
      // The two arcs, one open trim each, although the mesh is made of slivers
      // (edge lengths 2e-5 to 1.7) whose curvature fits are noise, and a
      // single ruling joins the ends of the two arcs (no gap: 500 times as
      // long as the crease edges there).
      EXPECT_EQ(sm.crease + sm.ridge, 2u);
      EXPECT_EQ(sm.total(), 2u);
      EXPECT_EQ(sm.closed, 0u);
      // Each trim stays on one arc: the circles lie in the planes z = 0 and x = 0.
      for(const auto& c : curves) {
        std::size_t in_z0 = 0, in_x0 = 0;
        for(auto v : c.vertices) {
          in_z0 += std::abs(mesh.point(v).z()) < 1e-6;
          in_x0 += std::abs(mesh.point(v).x()) < 1e-6;
        }
        EXPECT_TRUE(in_z0 == c.vertices.size() || in_x0 == c.vertices.size())
            << in_z0 << " and " << in_x0 << " of " << c.vertices.size() << " vertices on the two arcs";
      }
      const FR::Mesh_context<Mesh> ctx(mesh);
      const auto mask = FR::trim_edge_mask(mesh, curves);
      std::size_t sharp = 0, covered = 0;
      for(auto e : edges(mesh)) {
        const auto& n1 = ctx.face_normal(face(halfedge(e, mesh), mesh));
        const auto& n2 = ctx.face_normal(face(opposite(halfedge(e, mesh), mesh), mesh));
        if(n1 * n2 < 0.5) { // more than 60 degrees
          ++sharp;
          covered += mask[std::size_t(e)];
        }
      }
      EXPECT_GT(sharp, 700u);
      EXPECT_GE(double(covered), 0.95 * double(sharp));
    } else {
      // 22 trims before the sharpness test, 3 crests (the neck, the base of
      // each horn) before the flank test of soft creases (doc/design_decisions.md,
      // "Soft creases need flat flanks"), none now.
      EXPECT_EQ(sm.total(), 0u);
    }
  }
}

// Spot's neck and horn bases are crests whose turn (55-100 degrees within
// three rows) passes the band test, but the head, neck and horns beside them
// turn by a third of that or more within three rows: no trim
// (doc/design_decisions.md, "Soft creases need flat flanks"); without the
// flank test the three crests come back.
TEST(TrimCurves, SpotHasNoTrim)
{
  Mesh mesh;
  const auto r = FR::read_mesh(std::string(FLOWREP_DATA_DIR) + "/real/spot_quadrangulated.obj", mesh);
  ASSERT_TRUE(r.ok()) << r.message;
  EXPECT_EQ(summarize(run(mesh)).total(), 0u);
  FR::Trim_curve_options no_flank_test;
  no_flank_test.sharp_flank_contrast = 0;
  const Summary without = summarize(run(mesh, nullptr, no_flank_test));
  EXPECT_EQ(without.crease + without.ridge, 3u); // as crease bands (their rows turn by 15-45 degrees)
  EXPECT_EQ(without.total(), 3u);
}

// QuadriFlow's spot has kinks at its legs and neck, dihedral creases of 9 and
// 10 edges between curved flanks, that the isolated-kink rule drops
// (doc/design_decisions.md, "Isolated kinks are not trims"). Two-row bands
// beside them link them to fragments of 1 and 2 edges into open trims of 13
// and 15 edges; the rule counts a chain without its band edges and the
// fragments only they link (doc/design_decisions.md, "Creases split over two
// edge rows"), so the bands prolong no kink: no trim, as without them.
TEST(TrimCurves, BandsProlongNoIsolatedKink)
{
  Mesh mesh;
  const auto r = FR::read_mesh(std::string(FLOWREP_DATA_DIR) + "/real/spot_quadriflow.obj", mesh);
  ASSERT_TRUE(r.ok()) << r.message;
  FR::Trim_curve_options bands;
  bands.crease_bands = true;
  FR::Trim_curve_statistics st;
  EXPECT_EQ(summarize(run(mesh, &st, bands)).total(), 0u);
  EXPECT_GT(st.band_edges, 0u);
  EXPECT_GT(st.isolated_edges_removed, 0u);
  EXPECT_EQ(summarize(run(mesh)).total(), 0u); // without the bands (the default)
}

// A 90° roof crease (z = -|x|; z = -slope |x| turns the normal by 2 atan(slope))
// under a quad grid rotated by `degrees` about the z axis: for 0 < degrees < 90
// the edges stair-step across the crease.
// Adds the trims `curves` to `net`; returns the id of the last one that is no
// boundary (0 if none).
std::size_t add_trims(FR::Curve_network<Mesh>& net, const Curves& curves)
{
  std::size_t id = 0;
  for(const auto& c : curves) {
    FR::Curve_network<Mesh>::Curve nc;
    nc.kind = FR::Curve_kind::TRIM;
    nc.vertices = c.vertices;
    nc.closed = c.closed;
    const std::size_t k = net.add_curve(nc);
    if(c.source != FR::Trim_source::BOUNDARY)
      id = k;
  }
  return id;
}

Mesh rotated_roof(double degrees, int n = 24, double slope = 1)
{
  const double a = degrees * pi / 180.0, c = std::cos(a), s = std::sin(a);
  trim_test::Polygon_soup soup;
  for(int j = 0; j <= n; ++j)
    for(int i = 0; i <= n; ++i) {
      const double u = i - 0.5 * n, v = j - 0.5 * n;
      const double x = c * u - s * v, y = s * u + c * v;
      soup.points.push_back(Kernel::Point_3(x, y, -slope * std::abs(x)));
    }
  for(int j = 0; j < n; ++j)
    for(int i = 0; i < n; ++i) {
      const std::size_t q = std::size_t(j * (n + 1) + i);
      soup.faces.push_back({q, q + 1, q + std::size_t(n) + 2, q + std::size_t(n) + 1});
    }
  return trim_test::to_mesh(soup);
}

// The crease is one trim from border to border (so it splits the border loop
// in two), and its regularized polyline (§4.5) follows the crease line (x = 0,
// z = 0) within half a mean edge length, with the default regularization
// options (`fit_trim_creases` on; `false` here turns it off).
void check_roof_crease(double degrees, bool fit_trim_creases = true, double slope = 1,
                       const FR::Trim_curve_options& options = FR::Trim_curve_options())
{
  {
    const Mesh mesh = rotated_roof(degrees, 24, slope);
    std::printf("roof rotated by %.0f degrees\n", degrees);
    const Curves curves = run(mesh, nullptr, options);
    const Summary sm = summarize(curves);
    EXPECT_EQ(sm.boundary, 2u) << degrees;
    ASSERT_EQ(sm.crease + sm.ridge, 1u) << degrees;
    const FR::Mesh_context<Mesh> ctx(mesh);
    FR::Curve_network<Mesh> net(ctx);
    const std::size_t id = add_trims(net, curves);
    FR::Regularization_options without_fit;
    without_fit.fit_trim_creases = false;
    const auto reg = fit_trim_creases ? FR::regularize_network(net) : FR::regularize_network(net, without_fit);
    const double h = ctx.mean_edge_length();
    double worst = 0, ymin = 1e9, ymax = -1e9;
    for(const auto& p : reg.polyline(id)) {
      worst = (std::max)(worst, std::sqrt(p.x() * p.x() + p.z() * p.z()));
      ymin = (std::min)(ymin, p.y());
      ymax = (std::max)(ymax, p.y());
    }
    std::printf("  regularized crease: %zu points, worst distance %.3f h, y in [%.1f, %.1f]\n",
                reg.polyline(id).size(), worst / h, ymin, ymax);
    if(fit_trim_creases) {
      EXPECT_LE(worst, 0.5 * h) << degrees;
    } else { // the edge path itself strays farther
      EXPECT_GT(worst, 0.5 * h) << degrees;
    }
    // The crease is covered: from near one border of the sheet to near the other.
    const double half = 12 / std::max(std::cos(degrees * pi / 180), std::sin(degrees * pi / 180)); // the crease's half length
    EXPECT_LE(ymin, -half + 3) << degrees;
    EXPECT_GE(ymax, half - 3) << degrees;
    // The border keeps its order and its place where the crease's ends slid
    // along it: every boundary segment runs the way of its mesh edge, and
    // every point lies on the sheet's border (|u| or |v| = 12 in grid
    // coordinates).
    const double a = degrees * pi / 180;
    for(std::size_t k = 0; k < net.number_of_curves(); ++k) {
      if(k == id)
        continue;
      const auto& vs = net.curve(k).vertices;
      const auto& pl = reg.polyline(k);
      ASSERT_EQ(pl.size(), vs.size());
      for(std::size_t i = 0; i + 1 < pl.size(); ++i)
        EXPECT_GT((pl[i + 1] - pl[i]) * (mesh.point(vs[i + 1]) - mesh.point(vs[i])), 0) << degrees << " " << i;
      for(const auto& q : pl) {
        const double u = std::cos(a) * q.x() + std::sin(a) * q.y(), v = -std::sin(a) * q.x() + std::cos(a) * q.y();
        EXPECT_NEAR((std::max)(std::abs(u), std::abs(v)), 12.0, 1e-9) << degrees;
      }
    }
  }
}

TEST(TrimCurves, AlignedRoofCreaseIsFollowed)
{
  check_roof_crease(0);
}

// On a grid whose edges zig-zag across the crease (rotated by 20° and 30°)
// the trim's edge path strays up to 1.5 edge lengths from the crease (at 20°
// it runs along a grid line into the border); the crease-line fit of the
// regularization (doc/design_decisions.md, "Stair-stepped creases in the
// regularization") brings its polyline within half an edge length; with the
// fit off, the same check fails.
TEST(TrimCurves, StairSteppedCreaseIsFollowed)
{
  for(double degrees : {20.0, 30.0}) {
    check_roof_crease(degrees);
    check_roof_crease(degrees, false);
  }
}

// Where the trims' edge paths follow their creases (the generated shapes:
// sharp rims, a vase's shoulder, a crease beveled over two rows whose flank
// planes meet off the surface), also jittered by 10 % of the edge length, the
// crease-line fit moves no point: every regularized trim point is its mesh
// vertex.
TEST(TrimCurves, CreaseLineFitKeepsAlignedTrims)
{
  for(const char* name : {"capped_cylinder", "vase", "beveled_crease"}) {
    for(double jitter : {0.0, 0.1}) { // feature vertices move along their crease
      S::Perturbation pert;
      pert.jitter = jitter;
      const Mesh mesh = S::make_shape(name, 1.0, pert).mesh;
      const FR::Mesh_context<Mesh> ctx(mesh);
      const Curves curves = FR::detect_trim_curves(ctx);
      FR::Curve_network<Mesh> net(ctx);
      for(const auto& c : curves) {
        FR::Curve_network<Mesh>::Curve nc;
        nc.kind = FR::Curve_kind::TRIM;
        nc.vertices = c.vertices;
        nc.closed = c.closed;
        net.add_curve(nc);
      }
      ASSERT_GE(net.number_of_curves(), 2u) << name;
      const auto reg = FR::regularize_network(net);
      std::size_t points = 0;
      for(std::size_t k = 0; k < net.number_of_curves(); ++k)
        for(std::size_t i = 0; i < net.curve(k).vertices.size(); ++i, ++points)
          EXPECT_EQ(reg.polyline(k)[i], mesh.point(net.curve(k).vertices[i])) << name << " curve " << k << " point " << i;
      EXPECT_GT(points, 100u) << name;
    }
  }
}

// At 45° the crease runs through the grid's vertices and the diagonals of the
// faces it folds; every edge of a folded face turns by 45°, so where both
// two-edge paths around one pass the dihedral test the crease forks around
// it. The weaker path goes (`unfold_faces`, doc/design_decisions.md,
// "Stair-stepped creases"): one trim, which the crease-line fit brings onto
// the line, its ends slid along the border towards the sheet's corners (which the
// line passes through); without the unfolding the crease is in pieces.
TEST(TrimCurves, StairSteppedCreaseIsFollowedAt45Degrees)
{
  check_roof_crease(45.0);
  FR::Trim_curve_options folded;
  folded.unfold_faces = false;
  const Summary pieces = summarize(run(rotated_roof(45.0), nullptr, folded));
  EXPECT_GT(pieces.crease + pieces.ridge, 1u);
}

// The pieces of a crease that stair-steps across the grid are joined through
// zig-zag gaps that keep to its corridor (doc/design_decisions.md,
// "Stair-stepped creases"). On the roof under a grid rotated by 30°, the
// straight gaps alone leave three pieces and a border loop that no trim
// reaches; with the corridor gaps it is one trim from border to border, which
// splits the border loop in two, and away from the border its vertices stay
// within the zig-zag's amplitude of the crease line (the edge path nearest to
// it: about 0.75 h).
TEST(TrimCurves, StairSteppedRoofPiecesAreJoined)
{
  const double degrees = 30;
  const Mesh mesh = rotated_roof(degrees);
  const Curves curves = run(mesh);
  const Summary sm = summarize(curves);
  EXPECT_EQ(sm.boundary, 2u);
  ASSERT_EQ(sm.crease + sm.ridge, 1u);
  const double h = FR::Mesh_context<Mesh>(mesh).mean_edge_length();
  const double a = degrees * pi / 180, c = std::cos(a), s = std::sin(a);
  std::size_t inner = 0;
  for(const auto& t : curves) {
    if(t.source == FR::Trim_source::BOUNDARY)
      continue;
    for(auto v : t.vertices) {
      const auto& p = mesh.point(v);
      const double u = c * p.x() + s * p.y(), w = -s * p.x() + c * p.y(); // grid coordinates
      if(12 - (std::max)(std::abs(u), std::abs(w)) < 2 * h)
        continue; // near the border of the sheet
      ++inner;
      EXPECT_LE(std::hypot(p.x(), p.z()), 0.9 * h) << "vertex at y = " << p.y();
    }
  }
  EXPECT_GE(inner, 15u); // a good part of the crease (37 vertices) is checked
  FR::Trim_curve_options straight;
  straight.gap_corridor_span = 0;
  straight.crease_bands = false; // the rows beside the steps would fill them in
  std::printf("straight gaps only\n");
  const Summary st = summarize(run(mesh, nullptr, straight));
  EXPECT_GT(st.crease + st.ridge, 1u);
  EXPECT_EQ(st.boundary, 1u);
}

// A 60° roof crease under a grid rotated by 30°: the faces it crosses split
// its turn between two parallel edge rows of 20 to 40 degrees, no edge reaches
// the crease angle (QuadriFlow's vase shoulder), and Ridges_3 finds no strong
// crest line. Together the two rows turn by 60 degrees within two rows between
// flat flanks: a two-row band (doc/design_decisions.md, "Creases split over
// two edge rows"), one trim from border to border whose regularized polyline
// follows the crease line within half an edge length. Without the band test
// there is no trim but the border.
TEST(TrimCurves, TwoRowCreaseIsOneTrim)
{
  const double slope = std::tan(30 * pi / 180), degrees = 30;
  FR::Trim_curve_options with_bands;
  with_bands.crease_bands = true;
  check_roof_crease(degrees, true, slope, with_bands);
  const Mesh mesh = rotated_roof(degrees, 24, slope);
  FR::Trim_curve_options no_ridges = with_bands;
  no_ridges.ridges = false;
  std::printf("roof of 60 degrees rotated by 30 degrees, no ridges\n");
  FR::Trim_curve_statistics st;
  const Summary bands = summarize(run(mesh, &st, no_ridges));
  EXPECT_EQ(bands.crease, 1u);
  EXPECT_EQ(bands.boundary, 2u);
  EXPECT_GT(st.band_edges, 0u);
  FR::Trim_curve_options no_bands; // the default
  no_bands.crease_bands = false;
  std::printf("roof of 60 degrees rotated by 30 degrees, no band test\n");
  const Summary without = summarize(run(mesh, nullptr, no_bands));
  EXPECT_EQ(without.crease + without.ridge, 0u);
  EXPECT_EQ(without.boundary, 1u);
}

// An n x n grid of unit quads centred at the origin, its vertex of column i
// and ordinate y at height z(i, y).
template <class Height>
Mesh height_grid(int n, const Height& z)
{
  trim_test::Polygon_soup soup;
  for(int j = 0; j <= n; ++j)
    for(int i = 0; i <= n; ++i) {
      const double x = i - 0.5 * n, y = j - 0.5 * n;
      soup.points.push_back(Kernel::Point_3(x, y, z(i, y)));
    }
  for(int j = 0; j < n; ++j)
    for(int i = 0; i < n; ++i) {
      const std::size_t q = std::size_t(j * (n + 1) + i);
      soup.faces.push_back({q, q + 1, q + std::size_t(n) + 2, q + std::size_t(n) + 1});
    }
  return trim_test::to_mesh(soup);
}

// A 60° crease split over two parallel edge rows (y = 0 and y = 1) whose
// stronger row switches halfway along it: left of the middle the row y = 0
// turns by 35° and y = 1 by 25°, right of it the other way round. The kept
// rows (one per band) end at the two ends of a rung, an edge across the
// crease that no stair-step gap takes (it turns by 90° and does not advance
// along the crease); joined through it (doc/design_decisions.md, "Creases
// split over two edge rows") the crease is one trim from border to border.
// Without the rung it is two trims, each with a free end at the switch.
Mesh switching_band(int n = 24)
{
  const double t = std::tan(60 * pi / 180);
  return height_grid(n, [&](int i, double y) {
    const double lower = std::tan((i < n / 2 ? 35 : 25) * pi / 180); // the slope between the two rows
    return y <= 0 ? 0 : y <= 1 ? lower * y : lower + t * (y - 1);
  });
}

TEST(TrimCurves, BandRowSwitchIsJoinedThroughItsRung)
{
  const Mesh mesh = switching_band();
  FR::Trim_curve_options bands;
  bands.crease_bands = true;
  FR::Trim_curve_statistics st;
  const Curves curves = run(mesh, &st, bands);
  const Summary sm = summarize(curves);
  EXPECT_EQ(sm.boundary, 2u); // the crease splits the border loop
  ASSERT_EQ(sm.crease + sm.ridge, 1u);
  EXPECT_GE(st.band_rungs, 1u);
  for(const auto& c : curves)
    if(c.source != FR::Trim_source::BOUNDARY) {
      EXPECT_FALSE(c.closed);
      EXPECT_GE(c.halfedges.size(), 25u); // 24 along the crease and the rung
      for(auto v : {c.vertices.front(), c.vertices.back()})
        EXPECT_TRUE(mesh.is_border(v)) << "the trim ends at a free end, not at the border";
    }
}

// A 60-degree crease over two rows, y = 0 (35 degrees) and y = 1 (25), except
// along columns [lo, hi), where the turn spreads over three: y = -1 turns by 8
// degrees, y = 0 by 25 and y = 1 by 27. There the stronger row of the band is
// y = 1, and the kept rows leave y = 0 through a rung and come back through
// another around a strip of quads: a notch. Half the turn is reached near
// y = 0 there too, and the strip turns less from the surface beyond y = 1 (27
// degrees) than from that beyond y = 0 (33): the trim takes the strip's side
// on y = 0 (`notch_max_edges`, doc/design_decisions.md, "A row switch and back
// is a notch"), one straight trim of 24 edges, border to border. Without it
// the trim has the two rungs and the strip's edges on y = 1.
Mesh notched_band(int n, int lo, int hi)
{
  const double t = std::tan(60 * pi / 180);
  return height_grid(n, [&](int i, double y) {
    const bool notch = i >= lo && i < hi;
    const double s0 = std::tan((notch ? 8 : 0) * pi / 180), s1 = std::tan((notch ? 33 : 35) * pi / 180);
    return y <= -1 ? 0 : y <= 0 ? s0 * (y + 1) : y <= 1 ? s0 + s1 * y : s0 + s1 + t * (y - 1);
  });
}

TEST(TrimCurves, RowSwitchAndBackIsFlattened)
{
  const int n = 24;
  const Mesh mesh = notched_band(n, 11, 14);
  for(std::size_t notch_max : {std::size_t(4), std::size_t(0)}) {
    FR::Trim_curve_options options;
    options.notch_max_edges = notch_max;
    FR::Trim_curve_statistics st;
    const Curves curves = run(mesh, &st, options);
    const Summary sm = summarize(curves);
    ASSERT_EQ(sm.crease + sm.ridge, 1u);
    for(const auto& c : curves) {
      if(c.source == FR::Trim_source::BOUNDARY)
        continue;
      double off_row = 0; // the largest |y| of a trim vertex
      for(auto v : c.vertices)
        off_row = (std::max)(off_row, std::abs(mesh.point(v).y()));
      std::printf("  notch_max_edges %zu: %zu edges, %zu rungs taken out, largest |y| %.2f\n", notch_max,
                  c.halfedges.size(), st.notch_rungs_removed, off_row);
      for(auto v : {c.vertices.front(), c.vertices.back()})
        EXPECT_TRUE(mesh.is_border(v));
      if(notch_max > 0) {
        EXPECT_EQ(c.halfedges.size(), std::size_t(n));
        EXPECT_EQ(st.notch_rungs_removed, 2u);
        EXPECT_EQ(off_row, 0.0);
      } else {
        EXPECT_GE(c.halfedges.size(), std::size_t(n) + 2); // the notch: two rungs
        EXPECT_EQ(off_row, 1.0);
      }
    }
  }
}

// A vase's shoulder that the mesh splits over two rows (QuadriFlow's vase): a
// tube of radius 1 that turns at z = 0 by 60° into a cone, its vertex rows
// parallel to the crease but none on it: the wall's last row lies d0 below
// the crease, the cone's first row d1 from it along the cone, d0 + d1 = 1.5 s
// (s = 2 pi / sectors, the rows' spacing), so the two rows of the band turn
// by 19° to 41°. d0 varies around the axis, so the nearer row, which turns
// more and is the one the band keeps, switches four times, each time through
// a rung.
Mesh banded_shoulder(int sectors = 64)
{
  const double al = 60 * pi / 180, s = 2 * pi / sectors;
  const int rows = 5; // vertex rows on each side of the band
  trim_test::Polygon_soup soup;
  for(int j = 0; j < 2 * rows; ++j) // wall rows from the bottom (j < rows), then cone rows
    for(int i = 0; i < sectors; ++i) {
      const double phi = 2 * pi * i / sectors;
      const double d0 = s * (0.75 + 0.25 * std::sin(2 * phi + 0.3)), d1 = 1.5 * s - d0;
      const double t = d1 + (j - rows) * s; // cone rows: the distance along the cone
      const double r = j < rows ? 1.0 : 1 - t * std::sin(al), z = j < rows ? -d0 - (rows - 1 - j) * s : t * std::cos(al);
      soup.points.push_back(Kernel::Point_3(r * std::cos(phi), r * std::sin(phi), z));
    }
  for(int j = 0; j + 1 < 2 * rows; ++j)
    for(int i = 0; i < sectors; ++i) {
      const std::size_t a = std::size_t(j * sectors + i), b = std::size_t(j * sectors + (i + 1) % sectors);
      soup.faces.push_back({a, b, b + std::size_t(sectors), a + std::size_t(sectors)});
    }
  return trim_test::to_mesh(soup);
}

// The band of `banded_shoulder()` is one closed trim whose edge path runs
// along the nearer row and crosses the band at the rungs, up to 0.75 s off
// the crease circle. The crease-line fit (doc/design_decisions.md,
// "Stair-stepped creases in the regularization") brings its regularized
// polyline, through the rungs too, within half a mean edge length of the
// circle; its sides bend along the crease (a tube's wall and a cone), which
// side planes fitted over the neighbourhood of a point do not model without
// straightening them along the crease. With the fit off the check fails.
TEST(TrimCurves, CurvedTwoRowCreaseIsFollowedThroughItsRungs)
{
  const Mesh mesh = banded_shoulder();
  FR::Trim_curve_statistics st;
  const Curves curves = run(mesh, &st);
  const Summary sm = summarize(curves);
  EXPECT_EQ(sm.boundary, 2u);
  ASSERT_EQ(sm.crease + sm.ridge, 1u);
  EXPECT_GE(st.band_rungs, 4u);
  const FR::Mesh_context<Mesh> ctx(mesh);
  FR::Curve_network<Mesh> net(ctx);
  const std::size_t id = add_trims(net, curves);
  ASSERT_TRUE(net.curve(id).closed);
  const double h = ctx.mean_edge_length();
  auto off_circle = [](const Kernel::Point_3& p) { return std::hypot(std::hypot(p.x(), p.y()) - 1, p.z()); };
  for(bool fit : {true, false}) {
    FR::Regularization_options options;
    options.fit_trim_creases = fit;
    const auto reg = FR::regularize_network(net, options);
    const auto& pl = reg.polyline(id);
    double worst = 0, sum = 0;
    for(std::size_t i = 0; i < pl.size(); ++i) {
      sum += off_circle(pl[i]);
      for(int k = 0; k <= 4; ++k) // along the segment to the next point
        worst = (std::max)(worst, off_circle(pl[i] + (k / 4.0) * (pl[(i + 1) % pl.size()] - pl[i])));
    }
    std::printf("  fit %d: %zu points, worst distance %.3f h, mean %.3f h\n", int(fit), pl.size(), worst / h,
                sum / double(pl.size()) / h);
    if(fit) {
      EXPECT_LE(worst, 0.5 * h);
    } else {
      EXPECT_GT(worst, 0.5 * h); // the edge path itself strays farther
    }
  }
}

// A 90-degree roof beveled over two strips of width b either side of its
// crease line (x = 0, z = 0): 22.5, 45 and 22.5 degrees at x = -b, 0, b (the
// generated beveled crease's profile, data/beveled_crease.obj), under a grid
// rotated by `degrees`, so that the grid's edges stair-step across the three
// kinks and cut the bevel through its faces.
Mesh beveled_roof(double degrees, double b, int n = 24)
{
  const double a = degrees * pi / 180.0, c = std::cos(a), s = std::sin(a), t = std::tan(22.5 * pi / 180);
  trim_test::Polygon_soup soup;
  for(int j = 0; j <= n; ++j)
    for(int i = 0; i <= n; ++i) {
      const double u = i - 0.5 * n, v = j - 0.5 * n;
      const double x = c * u - s * v, y = s * u + c * v, ax = std::abs(x);
      soup.points.push_back(Kernel::Point_3(x, y, ax <= b ? -t * ax : -t * b - (ax - b)));
    }
  for(int j = 0; j < n; ++j)
    for(int i = 0; i < n; ++i) {
      const std::size_t q = std::size_t(j * (n + 1) + i);
      soup.faces.push_back({q, q + 1, q + std::size_t(n) + 2, q + std::size_t(n) + 1});
    }
  return trim_test::to_mesh(soup);
}

// The beveled roof's crease, cut through its faces by a grid rotated by 30°
// (QuadriFlow's beveled crease, "A row switch and back is a notch"): the
// trim's edge path stair-steps across the bevel, and the faces it cuts have
// corners off both flank planes, which meet off the surface, above the
// crease line; the sharp crease-line fit moves no point there. The rounded
// fit (`fit_rounded_trim_creases`, doc/design_decisions.md, "Rounded
// creases: the point of the surface nearest the flanks' line") places each
// point where the surface comes nearest to the flanks' line across the
// crease, and the regularized polyline, away from the sheet's border, lies
// within half a mean edge length of the crease line, on the surface; with
// the rounded fit off it does not.
TEST(TrimCurves, BeveledCreaseCutThroughFacesIsFollowed)
{
  const double degrees = 30, b = 1.0;
  const Mesh mesh = beveled_roof(degrees, b);
  const Curves curves = run(mesh);
  const Summary sm = summarize(curves);
  ASSERT_EQ(sm.crease + sm.ridge, 1u);
  const FR::Mesh_context<Mesh> ctx(mesh);
  FR::Curve_network<Mesh> net(ctx);
  const std::size_t id = add_trims(net, curves);
  const double h = ctx.mean_edge_length(), a = degrees * pi / 180;
  auto inner = [&](const Kernel::Point_3& p) { // off the border of the sheet by 2 h
    const double u = std::cos(a) * p.x() + std::sin(a) * p.y(), v = -std::sin(a) * p.x() + std::cos(a) * p.y();
    return 12 - (std::max)(std::abs(u), std::abs(v)) >= 2 * h;
  };
  for(bool rounded : {true, false}) {
    FR::Regularization_options options;
    options.fit_rounded_trim_creases = rounded;
    const auto reg = FR::regularize_network(net, options);
    double worst = 0, sum = 0, off_surface = 0;
    std::size_t count = 0;
    for(const auto& p : reg.polyline(id)) {
      if(!inner(p))
        continue;
      const double d = std::hypot(p.x(), p.z());
      worst = (std::max)(worst, d);
      sum += d;
      ++count;
      // On the mesh's surface: its faces fanned from their first corner.
      double nearest = 1e300;
      for(auto f : mesh.faces()) {
        std::vector<Kernel::Point_3> c;
        for(auto w : CGAL::vertices_around_face(mesh.halfedge(f), mesh))
          c.push_back(mesh.point(w));
        for(std::size_t k = 1; k + 1 < c.size(); ++k)
          nearest = (std::min)(nearest, CGAL::squared_distance(p, Kernel::Triangle_3(c[0], c[k], c[k + 1])));
      }
      off_surface = (std::max)(off_surface, std::sqrt(nearest));
    }
    std::printf("  rounded fit %d: %zu inner points, worst distance %.3f h, mean %.3f h, off the surface %.2g h\n",
                int(rounded), count, worst / h, sum / double(count) / h, off_surface / h);
    EXPECT_GE(count, 15u);
    if(rounded) {
      EXPECT_LE(worst, 0.5 * h);
      EXPECT_LE(off_surface, 1e-6 * h);
    } else {
      EXPECT_GT(worst, 0.5 * h); // the edge path and the sharp fit stray farther
    }
  }
}

// QuadriFlow's remesh of the beveled crease (data/real/beveled_crease_quadriflow.obj)
// cuts each 45-degree crease of the bevel (22.5, 45 and 22.5 degrees over three
// rows in data/beveled_crease.obj) through its faces: along stretches of the rims
// the cross-section turns by about 90 degrees over four rows (13, 31, 34, 11), its
// middle two by 65 between shoulders of 11 to 14, so the sharpness test (a turn
// per row three times that beside it) drops a third of each rim and the crease
// falls into six pieces. Across those stretches a strip of up to three rows still
// turns by the crease angle between flat flanks, and the sharp pieces on either
// side carry them (doc/design_decisions.md, "Crease strips of up to three rows"):
// each rim is one closed trim, nine in ten of its vertices within 0.75 edge
// lengths of the reference's 45-degree ring and all within a face row (1.5).
// Without the strips (band_strip_max_edges 0) the rims stay in six pieces.
TEST(TrimCurves, CreaseStripsCloseQuadriflowBevel)
{
  Mesh mesh;
  const auto r = FR::read_mesh(std::string(FLOWREP_DATA_DIR) + "/real/beveled_crease_quadriflow.obj", mesh);
  ASSERT_TRUE(r.ok()) << r.message;
  const FR::Mesh_context<Mesh> ctx(mesh);
  const double h = ctx.mean_edge_length();
  FR::Trim_curve_statistics st;
  const Curves curves = run(mesh, &st);
  EXPECT_GT(st.band_strip_edges, 0u);
  ASSERT_EQ(curves.size(), 2u);
  const double ring = 0.9624; // radius and |z| of the reference's 45-degree rings
  for(const auto& c : curves) {
    EXPECT_TRUE(c.closed);
    EXPECT_GE(c.halfedges.size(), 70u); // about 75 edges round a rim
    double worst = 0;
    std::size_t near = 0;
    for(auto v : c.vertices) {
      const auto& p = mesh.point(v);
      const double d = std::hypot(std::hypot(p.x(), p.y()) - ring, std::abs(p.z()) - ring);
      worst = (std::max)(worst, d);
      near += d <= 0.75 * h;
    }
    // On the kept row of the band: where QuadriFlow's rows dip across the ring (the top rim
    // near 335 degrees of azimuth) the only candidate path runs a face row below it.
    EXPECT_LE(worst, 1.5 * h) << "a trim vertex " << worst / h << " h from the crease ring";
    EXPECT_GE(double(near), 0.9 * double(c.vertices.size()));
  }
  FR::Trim_curve_options no_strips;
  no_strips.band_strip_max_edges = 0;
  const Summary pieces = summarize(run(mesh, nullptr, no_strips));
  EXPECT_GT(pieces.crease + pieces.ridge, 2u);
}

TEST(TrimCurves, ThreadCountInvariance)
{
  S::Perturbation pert = variant_perturbation(1);
  const Mesh mesh = S::make_shape("beveled_crease", 1.0, pert).mesh;
  const FR::Mesh_context<Mesh> ctx(mesh);
  FR::Trim_curve_options o1, o2;
  o1.curvature.threads = 1;
  o2.curvature.threads = 2;
  const Curves a = FR::detect_trim_curves(ctx, o1), b = FR::detect_trim_curves(ctx, o2);
  ASSERT_EQ(a.size(), b.size());
  for(std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i].vertices, b[i].vertices);
    EXPECT_EQ(a[i].halfedges, b[i].halfedges);
    EXPECT_EQ(a[i].closed, b[i].closed);
    EXPECT_EQ(a[i].source, b[i].source);
  }
}

// The named-parameter overload reads the points from `vertex_point_map`: a
// rigidly moved copy of the positions gives the same curves.
TEST(TrimCurves, VertexPointMapNamedParameter)
{
  Mesh mesh = S::make_capped_cylinder();
  auto moved = mesh.add_property_map<Mesh::Vertex_index, Kernel::Point_3>("v:moved").first;
  for(auto v : vertices(mesh)) {
    const auto& p = mesh.point(v);
    moved[v] = Kernel::Point_3(p.z() + 5, p.x() - 2, p.y()); // a rotation and a translation
  }
  const Curves a = FR::detect_trim_curves(mesh);
  const Curves b = FR::detect_trim_curves(mesh, FR::Trim_curve_options(), CGAL::parameters::vertex_point_map(moved));
  ASSERT_EQ(a.size(), 2u);
  ASSERT_EQ(a.size(), b.size());
  for(std::size_t i = 0; i < a.size(); ++i)
    EXPECT_EQ(a[i].vertices, b[i].vertices);
  // Points read from the map, not from the mesh: raising the two caps into
  // shallow cones (10 degrees) makes the rims 80-degree creases.
  auto dipped = mesh.add_property_map<Mesh::Vertex_index, Kernel::Point_3>("v:dipped").first;
  for(auto v : vertices(mesh)) {
    const auto& p = mesh.point(v);
    const double rho = std::hypot(p.x(), p.y());
    const double dz = std::abs(p.z()) > 0.999 ? (1 - rho) * std::tan(10 * pi / 180) : 0;
    dipped[v] = Kernel::Point_3(p.x(), p.y(), p.z() > 0 ? p.z() + dz : p.z() - dz); // convex cones
  }
  EXPECT_EQ(FR::detect_trim_curves(mesh, FR::Trim_curve_options(), CGAL::parameters::vertex_point_map(dipped)).size(), 2u);
  FR::Trim_curve_options high;
  high.dihedral_angle_deg = 85; // the dipped rims (80 degrees) fall below it, the original ones (90) do not
  high.ridges = false;
  EXPECT_EQ(FR::detect_trim_curves(mesh, high).size(), 2u);
  EXPECT_EQ(FR::detect_trim_curves(mesh, high, CGAL::parameters::vertex_point_map(dipped)).size(), 0u);
}

// n-gons and a zero-area face go through the triangulated copy too (CDT for the
// n-gons, a fan for the face the triangulator refuses): ridges still run.
TEST(TrimCurves, PolygonsAndDegenerateFaces)
{
  Mesh band = S::make_cylinder_band();
  // Join every other pair of neighbouring quads of each row into a hexagon.
  std::vector<Mesh::Halfedge_index> joins;
  std::vector<char> used(num_faces(band), 0);
  for(auto e : edges(band)) {
    const auto h = halfedge(e, band);
    if(is_border_edge(h, band))
      continue;
    const auto f = face(h, band), g = face(opposite(h, band), band);
    const auto& p = band.point(source(h, band));
    const auto& q = band.point(target(h, band));
    if(std::abs(p.z() - q.z()) < 1e-9 || used[std::size_t(f)] || used[std::size_t(g)])
      continue; // only vertical edges, each face once
    used[std::size_t(f)] = used[std::size_t(g)] = 1;
    joins.push_back(h);
  }
  for(auto h : joins)
    CGAL::Euler::join_face(h, band);
  band.collect_garbage();
  std::size_t hexagons = 0;
  for(auto f : faces(band))
    hexagons += band.degree(f) == 6;
  EXPECT_GT(hexagons, 500u);
  FR::Trim_curve_statistics st;
  const Summary s = summarize(run(band, &st));
  EXPECT_TRUE(st.ridges_ok);
  EXPECT_GT(st.ridge_lines, 0u);
  EXPECT_EQ(s.boundary, 2u);
  EXPECT_EQ(s.total(), 2u);

  // A quad squashed onto a segment (zero area) in the middle of a flat sheet.
  trim_test::Polygon_soup sheet = trim_test::sheet({{{0, 0}}, {{0.1, 0}}, {{0.2, 0}}, {{0.3, 0}}, {{0.4, 0}}, {{0.5, 0}}}, 0.5, 5);
  Mesh flat = trim_test::to_mesh(sheet);
  const auto f0 = *std::next(faces(flat).begin(), 12);
  std::vector<Mesh::Vertex_index> quad;
  for(auto v : CGAL::vertices_around_face(halfedge(f0, flat), flat))
    quad.push_back(v);
  const auto a = flat.point(quad[0]), c = flat.point(quad[2]);
  flat.point(quad[1]) = CGAL::midpoint(a, c);
  flat.point(quad[3]) = CGAL::midpoint(a, c);
  const Summary fs = summarize(run(flat, &st));
  EXPECT_TRUE(st.ridges_ok);
  EXPECT_EQ(fs.boundary, 1u);
}

TEST(TrimCurves, CurvaturesOfAnotherMeshAreRefused)
{
  const Mesh vase = S::make_vase(), cylinder = S::make_capped_cylinder();
  const FR::Mesh_context<Mesh> ctx(vase), other(cylinder);
  const auto pc = FR::compute_principal_curvatures(other);
  EXPECT_THROW(FR::detect_trim_curves(ctx, pc), std::invalid_argument);
  FR::Trim_curve_options no_ridges;
  no_ridges.ridges = false; // then the curvatures are not read
  EXPECT_EQ(FR::detect_trim_curves(ctx, pc, no_ridges).size(), 2u);
}

TEST(TrimCurves, OptionsSwitchSourcesOff)
{
  const Mesh vase = S::make_vase();
  FR::Trim_curve_options o;
  o.creases = false;
  o.ridges = false;
  const Summary only_boundary = summarize(run(vase, nullptr, o));
  EXPECT_EQ(only_boundary.boundary, 1u);
  EXPECT_EQ(only_boundary.total(), 1u);
  o.boundaries = false;
  EXPECT_EQ(run(vase, nullptr, o).size(), 0u);
  // A threshold above the vase's 60 degree shoulder loses the crease (the
  // ridge detector alone does not see a single-row crease on this clean mesh).
  FR::Trim_curve_options high;
  high.dihedral_angle_deg = 70;
  EXPECT_EQ(summarize(run(vase, nullptr, high)).crease, 0u);
}

TEST(TrimCurves, EdgeMaskAndObjWriter)
{
  const Mesh mesh = S::make_vase();
  const Curves curves = FR::detect_trim_curves(mesh);
  ASSERT_EQ(curves.size(), 2u);
  const auto mask = FR::trim_edge_mask(mesh, curves);
  ASSERT_EQ(mask.size(), std::size_t(num_edges(mesh)));
  EXPECT_EQ(std::size_t(std::count(mask.begin(), mask.end(), true)), curves[0].halfedges.size() + curves[1].halfedges.size());

  std::ostringstream os;
  ASSERT_TRUE(FR::write_trim_curves_obj(os, mesh, curves));
  std::istringstream is(os.str());
  std::string line;
  std::size_t objects = 0, vertices_written = 0, lines = 0;
  std::vector<std::vector<std::size_t>> polylines;
  while(std::getline(is, line)) {
    std::istringstream ls(line);
    std::string tag;
    ls >> tag;
    if(tag == "o") {
      std::string name;
      ls >> name;
      EXPECT_EQ(name, "trim_" + std::to_string(objects));
      ++objects;
    } else if(tag == "v") {
      double x, y, z;
      EXPECT_TRUE(bool(ls >> x >> y >> z));
      ++vertices_written;
    } else if(tag == "l") {
      ++lines;
      polylines.emplace_back();
      std::size_t k;
      while(ls >> k)
        polylines.back().push_back(k);
    }
  }
  EXPECT_EQ(objects, 2u);
  EXPECT_EQ(lines, 2u);
  EXPECT_EQ(vertices_written, curves[0].vertices.size() + curves[1].vertices.size());
  for(std::size_t i = 0; i < 2; ++i) {
    ASSERT_EQ(polylines[i].size(), curves[i].vertices.size() + 1); // closed: first index repeated
    EXPECT_EQ(polylines[i].front(), polylines[i].back());
  }
  EXPECT_NE(os.str().find("# trim_0 "), std::string::npos);
  const std::string path = std::string(FLOWREP_BINARY_DIR) + "/test_trim_curves_vase.obj";
  EXPECT_TRUE(FR::write_trim_curves_obj(path, mesh, curves));
  EXPECT_FALSE(FR::write_trim_curves_obj(std::string("/nonexistent-dir/x.obj"), mesh, curves));
}
