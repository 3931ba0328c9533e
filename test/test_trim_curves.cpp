// SPDX-License-Identifier: GPL-3.0-or-later
// Principal curvatures (jet fitting) and trim curves on shapes with known answers.
#include <CGAL/FlowRep/compute_principal_curvatures.h>
#include <CGAL/FlowRep/generate_shapes.h>

#include "trim_test_shapes.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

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
  const Mesh mesh = trim_test::jitter(FR::shapes::make_torus(tp), 0.05);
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
#include <CGAL/FlowRep/IO/write_trim_curves_obj.h>

#include <map>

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
}

Curves run(const Mesh& mesh, FR::Trim_curve_statistics* st = nullptr,
           const FR::Trim_curve_options& opt = FR::Trim_curve_options())
{
  const FR::Mesh_context<Mesh> ctx(mesh);
  FR::Trim_curve_statistics local;
  Curves c = FR::detect_trim_curves(ctx, opt, st ? st : &local);
  const FR::Trim_curve_statistics& s = st ? *st : local;
  std::printf("  boundary %zu crease %zu ridges %zu strong %zu max %.3f snapped %zu dup %zu absorbed %zu gaps %zu spurs %zu -> %zu curves:",
              s.boundary_edges, s.crease_edges, s.ridge_lines, s.strong_ridge_lines, s.max_ridge_measure,
              s.snapped_ridge_edges, s.duplicate_ridge_edges, s.absorbed_crease_edges, s.gaps_closed, s.spur_edges_removed, c.size());
  for(const auto& cc : c)
    std::printf(" %s%s%zu", FR::trim_source_name(cc.source), cc.closed ? "*" : "-", cc.halfedges.size());
  std::printf("\n");
  check_well_formed(mesh, c);
  return c;
}

Mesh perturbed(const trim_test::Polygon_soup& soup)
{
  return trim_test::jitter(trim_test::to_mesh(trim_test::split_quads(soup, 0.10)), 0.05);
}

} // namespace

TEST(TrimCurves, CappedCylinderHasTwoRimLoops)
{
  for(int variant = 0; variant < 2; ++variant) {
    const auto soup = trim_test::capped_cylinder();
    const Mesh mesh = variant == 0 ? trim_test::to_mesh(soup) : perturbed(soup);
    const Curves curves = run(mesh);
    ASSERT_EQ(curves.size(), 2u) << "variant " << variant;
    // Rim edges: both faces' normals differ by 90 degrees.
    const FR::Mesh_context<Mesh> ctx(mesh);
    std::size_t rim = 0;
    for(auto e : edges(mesh)) {
      const auto n1 = ctx.face_normal(face(halfedge(e, mesh), mesh));
      const auto n2 = ctx.face_normal(face(opposite(halfedge(e, mesh), mesh), mesh));
      rim += std::abs(n1 * n2) < 0.5;
    }
    const auto mask = FR::trim_edge_mask(mesh, curves);
    std::size_t covered = 0;
    for(auto e : edges(mesh)) {
      const auto n1 = ctx.face_normal(face(halfedge(e, mesh), mesh));
      const auto n2 = ctx.face_normal(face(opposite(halfedge(e, mesh), mesh), mesh));
      if(std::abs(n1 * n2) < 0.5)
        covered += mask[std::size_t(e)];
    }
    EXPECT_EQ(rim, 2u * 48u);
    EXPECT_EQ(covered, rim) << "variant " << variant;
    for(const auto& c : curves) {
      EXPECT_TRUE(c.closed);
      EXPECT_EQ(c.vertices.size(), 48u);
    }
  }
}

TEST(TrimCurves, VaseHasCreaseAndBoundaryLoops)
{
  for(int variant = 0; variant < 2; ++variant) {
    const auto soup = trim_test::vase();
    const Mesh mesh = variant == 0 ? trim_test::to_mesh(soup) : perturbed(soup);
    const Summary s = summarize(run(mesh));
    EXPECT_EQ(s.boundary, 2u) << "variant " << variant;
    EXPECT_EQ(s.crease + s.ridge, 1u) << "variant " << variant;
    EXPECT_EQ(s.closed, 3u) << "variant " << variant;
  }
}

TEST(TrimCurves, TorusHasNone)
{
  FR::shapes::Torus_parameters tp;
  const Mesh mesh = FR::shapes::make_torus(tp);
  EXPECT_EQ(run(mesh).size(), 0u);
}

TEST(TrimCurves, CylinderBandHasTwoBoundaryLoops)
{
  for(int variant = 0; variant < 2; ++variant) {
    const auto soup = trim_test::cylinder_band();
    const Mesh mesh = variant == 0 ? trim_test::to_mesh(soup) : perturbed(soup);
    const Summary s = summarize(run(mesh));
    EXPECT_EQ(s.boundary, 2u) << "variant " << variant;
    EXPECT_EQ(s.total(), 2u) << "variant " << variant;
    EXPECT_EQ(s.closed, 2u) << "variant " << variant;
  }
}

TEST(TrimCurves, BentSheets)
{
  for(int bend : {1, 2, 4, 5}) {
    for(int variant = 0; variant < 2; ++variant) {
      const auto soup = trim_test::bent_sheet(bend);
      const Mesh mesh = variant == 0 ? trim_test::to_mesh(soup) : perturbed(soup);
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
