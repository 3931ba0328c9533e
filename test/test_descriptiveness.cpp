// SPDX-License-Identifier: GPL-3.0-or-later
// Cycle descriptiveness d_c, projectivity p_f and dominance d_f on shapes
// whose answers are known analytically.
#include <flowrep_shapes/test_shapes.h>

#include <CGAL/FlowRep/Curve_network.h>
#include <CGAL/FlowRep/Mesh_context.h>
#include <CGAL/FlowRep/descriptiveness.h>
#include <CGAL/FlowRep/flowline_costs.h>
#include <CGAL/FlowRep/IO/network_summary_json.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

using namespace flowrep_test;
using Context = FR::Mesh_context<Mesh>;
using Network = FR::Curve_network<Mesh>;
using Probes = FR::Flowline_probes<Mesh>;
using FR::Curve_kind;
using FR::Junction_type;

namespace {

constexpr std::size_t ARC_STRAND = 0, RULING_STRAND = 1;

/// Arc j (constant height) of a cylinder patch, from i0 to i1.
Curve cyl_arc(const Cylinder_patch& c, int j, int i0 = 0, int i1 = -1, Curve_kind k = Curve_kind::FLOWLINE)
{
  if(i1 < 0)
    i1 = c.nphi;
  Curve a = make_curve({}, k, false, ARC_STRAND);
  for(int i = i0; i <= i1; ++i)
    a.vertices.push_back(c.at(i, j));
  return a;
}

/// Ruling i (constant angle) of a cylinder patch, bottom to top.
Curve cyl_ruling(const Cylinder_patch& c, int i, Curve_kind k = Curve_kind::FLOWLINE)
{
  Curve r = make_curve({}, k, false, RULING_STRAND);
  for(int j = 0; j <= c.nz; ++j)
    r.vertices.push_back(c.at(i, j));
  return r;
}

/// The patch border as four trim curves.
void add_border_trims(Network& net, const Cylinder_patch& c)
{
  net.add_curve(cyl_arc(c, 0, 0, c.nphi, Curve_kind::TRIM));
  net.add_curve(cyl_arc(c, c.nz, 0, c.nphi, Curve_kind::TRIM));
  net.add_curve(cyl_ruling(c, 0, Curve_kind::TRIM));
  net.add_curve(cyl_ruling(c, c.nphi, Curve_kind::TRIM));
}

/// All interior arcs and rulings as probes.
std::vector<Curve> all_cylinder_probes(const Cylinder_patch& c)
{
  std::vector<Curve> ps;
  for(int j = 1; j < c.nz; ++j)
    ps.push_back(cyl_arc(c, j));
  for(int i = 1; i < c.nphi; ++i)
    ps.push_back(cyl_ruling(c, i));
  return ps;
}

double percentile_linear(std::vector<double> v, double p)
{
  std::sort(v.begin(), v.end());
  const double pos = p / 100.0 * double(v.size() - 1);
  const std::size_t lo = std::size_t(std::floor(pos));
  const std::size_t hi = std::min(lo + 1, v.size() - 1);
  return v[lo] + (v[hi] - v[lo]) * (pos - double(lo));
}

/// `v` moved by fewer than `steps` ulps (random count and direction) in each coordinate.
FR::internal::Vec3 ulps_away(FR::internal::Vec3 v, unsigned steps, std::mt19937& rng)
{
  for(double* c : {&v.x, &v.y, &v.z})
    for(int k = int(rng() % steps); k > 0; --k)
      *c = std::nextafter(*c, rng() % 2 ? 2.0 : -2.0);
  return v;
}

std::size_t only_region(const Network& net)
{
  EXPECT_EQ(net.number_of_regions(), 1u);
  return net.region_ids().front();
}

/// A 12 x 9 grid with the page x > 6 folded up by 90 degrees along the column
/// x = 6, whose vertices are moved by `inset` into the corner (0: an exact crease).
Grid folded_grid(double inset = 0.0)
{
  Grid g = make_grid(12, 9);
  for(int j = 0; j <= 9; ++j) {
    for(int i = 7; i <= 12; ++i)
      g.mesh.point(g.at(i, j)) = Point(6, j, i - 6);
    g.mesh.point(g.at(6, j)) = Point(6 - inset, j, inset);
  }
  return g;
}

/// The grid rows j0 <= j < j1, whole, as probes of one strand.
std::vector<Curve> row_probes(const Grid& g, int j0, int j1)
{
  std::vector<Curve> probes;
  for(int j = j0; j < j1; ++j)
    probes.push_back(make_curve(grid_row(g, j, 0, g.nx), Curve_kind::FLOWLINE, false, 0));
  return probes;
}

} // namespace

// ---------------------------------------------------------------- d_c

// The engine selects the 90th percentile of each strand by a pseudo-angle and takes
// arc tangents only near the selected ranks: the result must be the percentile of the
// angle_deg() values bit for bit, on sets full of ties, near-ties (normals one ulp
// apart), zero angles, antiparallel normals and null normals, for every p.
TEST(CycleDescriptiveness, PercentileOfAnglesEqualsThePercentileOfTheArcTangents)
{
  using FR::internal::Angle_sample;
  using FR::internal::Vec3;
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-1, 1);
  auto random_unit = [&] { return Vec3(u(rng), u(rng), u(rng)).normalized(); };
  std::vector<double> scratch;
  std::size_t exact_ties = 0, near_ties = 0;
  for(int trial = 0; trial < 400; ++trial) {
    const std::size_t n = 1 + std::size_t(trial % 9 == 0 ? rng() % 3 : rng() % 200);
    std::vector<std::pair<Vec3, Vec3>> pairs;
    for(std::size_t i = 0; i < n; ++i) {
      const unsigned what = rng() % 10;
      if(what < 3 || pairs.empty()) { // a fresh pair
        pairs.emplace_back(random_unit(), random_unit());
      } else if(what < 5) { // the same pair again
        pairs.push_back(pairs[rng() % pairs.size()]);
        ++exact_ties;
      } else if(what < 7) { // a near-tie
        const auto& q = pairs[rng() % pairs.size()];
        pairs.emplace_back(q.first, ulps_away(q.second, 4, rng));
        ++near_ties;
      } else if(what == 7) { // no angle, or 180 degrees
        const Vec3 a = random_unit();
        pairs.emplace_back(a, rng() % 2 ? a : a * -1.0);
      } else if(what == 8) { // a null normal: 180 degrees
        pairs.emplace_back(random_unit(), Vec3());
      } else { // a tiny angle
        const Vec3 a = random_unit();
        pairs.emplace_back(a, (a + Vec3(u(rng), u(rng), u(rng)) * 1e-12).normalized());
      }
    }
    std::vector<double> degrees;
    std::vector<Angle_sample> samples;
    for(const auto& pr : pairs) {
      degrees.push_back(pr.second.is_null() ? 180.0 : FR::internal::angle_deg(pr.first, pr.second));
      samples.push_back(Angle_sample::between(pr.first, pr.second));
      ASSERT_EQ(samples.back().degrees(), degrees.back());
    }
    for(double p : {0.0, 10.0, 50.0, 90.0, 97.5, 100.0}) {
      std::vector<double> d = degrees;
      std::vector<Angle_sample> s = samples;
      const double expected = FR::internal::percentile(d, p);
      EXPECT_EQ(FR::internal::percentile_of_angles(s, p, scratch), expected) << "trial " << trial << ", p " << p;
    }
  }
  EXPECT_GT(exact_ties, 1000u);
  EXPECT_GT(near_ties, 1000u);
}

// Keys and arc tangents round differently: some pairs of normals a few ulps apart order
// one way by key and the other way in degrees. Next to the selected rank, such a pair
// decides the percentile, so the samples within the margin must be taken in degrees.
TEST(CycleDescriptiveness, PercentileOfAnglesResolvesKeysThatOrderDegreesTheOtherWay)
{
  using FR::internal::Angle_sample;
  using FR::internal::Vec3;
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(-1, 1);
  std::vector<double> scratch;
  std::size_t inversions = 0;
  for(int t = 0; t < 200000 && inversions < 50; ++t) {
    const Vec3 a = Vec3(u(rng), u(rng), u(rng)).normalized(), b = Vec3(u(rng), u(rng), u(rng)).normalized();
    const Vec3 c = ulps_away(b, 3, rng);
    Angle_sample p = Angle_sample::between(a, b), q = Angle_sample::between(a, c);
    if(p.key > q.key)
      std::swap(p, q);
    if(!(p.key < q.key && p.degrees() > q.degrees()))
      continue; // not inverted
    ++inversions;
    std::vector<Angle_sample> low = {p, p, q}; // by key the minimum is p's, in degrees q's
    EXPECT_EQ(FR::internal::percentile_of_angles(low, 0, scratch), q.degrees());
    std::vector<Angle_sample> high = {p, q, q}; // by key the maximum is q's, in degrees p's
    EXPECT_EQ(FR::internal::percentile_of_angles(high, 100, scratch), p.degrees());
  }
  EXPECT_GT(inversions, 10u); // about 1 in 200 near-ties here (glibc's atan2)
}

TEST(CycleDescriptiveness, PlanarPatchIsZero)
{
  const Grid g = make_grid(12, 9);
  const Context ctx(g.mesh);
  Network net(ctx);
  std::vector<Curve> probes;
  for(int j = 1; j < 9; ++j)
    probes.push_back(make_curve(grid_row(g, j, 0, 12), Curve_kind::FLOWLINE, false, 0));
  for(int i = 1; i < 12; ++i)
    probes.push_back(make_curve(grid_col(g, i, 0, 9), Curve_kind::FLOWLINE, false, 1));
  const Probes pr(ctx, probes);
  const auto d = FR::compute_cycle_descriptiveness(net, only_region(net), pr);
  EXPECT_EQ(d.interior_vertices, 11u * 8u);
  EXPECT_EQ(d.predicted_vertices, 11u * 8u);
  EXPECT_EQ(d.runs, 8u + 11u);
  EXPECT_FALSE(d.used_fallback);
  EXPECT_NEAR(d.error_deg, 0.0, 1e-9);
  EXPECT_EQ(d.strand_errors.size(), 2u);
  // Without any probe the fallback decides, and a plane is flat.
  const auto f = FR::compute_cycle_descriptiveness(net, only_region(net), Probes(ctx, std::vector<Curve>{}));
  EXPECT_TRUE(f.used_fallback);
  EXPECT_NEAR(f.error_deg, 0.0, 1e-9);
}

TEST(CycleDescriptiveness, CylinderPatchMatchesAnalyticNlerpError)
{
  for(double theta : {60.0, 90.0, 150.0}) {
    const int nphi = int(theta / 0.25); // 0.25 degree per face column: the region-restricted
                                        // boundary normals lean 0.125° inwards
    const int nz = 8;
    const Cylinder_patch c = make_indexed_cylinder_patch(nphi, nz, theta, 1.0, 0.5);
    const Context ctx(c.mesh);
    Network net(ctx);
    add_border_trims(net, c);
    const Probes pr(ctx, all_cylinder_probes(c));
    const auto d = FR::compute_cycle_descriptiveness(net, only_region(net), pr);
    ASSERT_FALSE(d.used_fallback);
    EXPECT_EQ(d.predicted_vertices, d.interior_vertices);

    // Analytic: along an arc, nlerp between the normals at phi = 0 and theta
    // with weight t = phi / theta points at psi = atan2(t sin θ, 1 - t + t cos θ);
    // along a ruling the normal is constant (error 0). One sample per interior vertex.
    const double th = theta * pi / 180.0;
    std::vector<double> arc_errors;
    for(int j = 1; j < nz; ++j)
      for(int i = 1; i < nphi; ++i) {
        const double t = double(i) / nphi;
        const double psi = std::atan2(t * std::sin(th), 1 - t + t * std::cos(th));
        arc_errors.push_back(std::abs(psi - t * th) * 180.0 / pi);
      }
    const double expected = percentile_linear(arc_errors, 90.0);
    EXPECT_GT(expected, 0.5) << "theta " << theta; // the check is not vacuous
    EXPECT_NEAR(d.error_deg, expected, 0.5) << "theta " << theta;
    // Per strand: the rulings predict exactly.
    for(const auto& se : d.strand_errors) {
      if(se.first == RULING_STRAND) {
        EXPECT_NEAR(se.second, 0.0, 1e-6);
      }
    }
  }
}

TEST(CycleDescriptiveness, FallbackFiresExactlyAboveOneThird)
{
  // 45° patch, 10 x 6 faces: 9 interior rulings with 5 interior vertices each.
  const Cylinder_patch c = make_indexed_cylinder_patch(10, 6, 45.0);
  const Context ctx(c.mesh);
  Network net(ctx);
  add_border_trims(net, c);
  const std::size_t r = only_region(net);
  for(int k = 0; k <= 9; ++k) {
    std::vector<Curve> probes;
    for(int i = 1; i <= k; ++i)
      probes.push_back(cyl_ruling(c, i));
    const auto d = FR::compute_cycle_descriptiveness(net, r, Probes(ctx, probes));
    ASSERT_EQ(d.interior_vertices, 45u);
    ASSERT_EQ(d.predicted_vertices, std::size_t(5 * k));
    const std::size_t unpredicted = 45 - std::size_t(5 * k);
    const bool expect_fallback = 3 * unpredicted > 45;
    EXPECT_EQ(d.used_fallback, expect_fallback) << k << " rulings";
    if(expect_fallback) // face normals at (i + 1/2) 4.5°, mean at 22.5°
      EXPECT_NEAR(d.error_deg, 22.5 - 2.25, 1e-6);
    else // rulings predict the constant normal exactly
      EXPECT_NEAR(d.error_deg, 0.0, 1e-6);
  }
}

TEST(CycleDescriptiveness, ClosedSurfaceWithoutBoundaryIsUncovered)
{
  FR::shapes::Torus_parameters tp;
  tp.meridians = 12;
  tp.parallels = 6;
  const Mesh mesh = FR::shapes::make_torus(tp);
  const Context ctx(mesh);
  Network net(ctx);
  std::vector<Curve> probes;
  for(int i = 0; i < 12; ++i)
    probes.push_back(torus_meridian(tp, i));
  const Probes pr(ctx, probes);
  const auto d = FR::compute_cycle_descriptiveness(net, only_region(net), pr);
  EXPECT_FALSE(d.has_boundary);
  EXPECT_DOUBLE_EQ(d.error_deg, 180.0);
  // With one meridian cut, parallels run from the cut around back to it: a large
  // but finite error, no longer "no boundary".
  net.add_curve(torus_meridian(tp, 0));
  std::vector<Curve> parallels;
  for(int j = 0; j < 6; ++j)
    parallels.push_back(torus_parallel(tp, j));
  const auto e = FR::compute_cycle_descriptiveness(net, only_region(net), Probes(ctx, parallels));
  EXPECT_TRUE(e.has_boundary);
  EXPECT_EQ(e.runs, 6u);
  EXPECT_GT(e.error_deg, 90.0);
  EXPECT_DOUBLE_EQ(FR::cycle_descriptiveness(net, only_region(net), parallels), e.error_deg);
}

TEST(CycleDescriptiveness, RunsMustReachTheBoundaryAtBothEnds)
{
  const Cylinder_patch c = make_indexed_cylinder_patch(10, 6, 45.0);
  const Context ctx(c.mesh);
  Network net(ctx);
  add_border_trims(net, c);
  // Probes that stop inside the region predict nothing.
  std::vector<Curve> probes;
  for(int i = 1; i < 10; ++i) {
    Curve r = cyl_ruling(c, i);
    r.vertices.pop_back();
    probes.push_back(r);
  }
  const auto d = FR::compute_cycle_descriptiveness(net, only_region(net), Probes(ctx, probes));
  EXPECT_EQ(d.predicted_vertices, 0u);
  EXPECT_EQ(d.runs, 0u);
  EXPECT_TRUE(d.used_fallback);
}

// A sheet folded by 90 degrees along a column, with a trim along the fold that
// stops one edge short of the border at both ends: the trim is a slit, both
// flat pages are one region, and each row probe between the trim's two end rows
// runs from the border to the fold on either page. The normal at the fold end
// of a run is the page's own, the side from which the run meets the cycle
// (Eq. 5.1; doc/design_decisions.md, "The run's side of a slit"), so the flat
// pages are predicted exactly; the mean over both pages (45 degrees off either)
// gave d_c 37 degrees. (At the trim's two end vertices the region surrounds the
// vertex: the runs of rows 1 and 8 would end there with the mean.)
TEST(CycleDescriptiveness, RunsEndingAtASlitTakeTheNormalOfTheirSide)
{
  const Grid g = folded_grid();
  const Context ctx(g.mesh);
  Network net(ctx);
  net.add_curve(make_curve(grid_col(g, 6, 1, 8), Curve_kind::TRIM));
  const auto d = FR::compute_cycle_descriptiveness(net, only_region(net), Probes(ctx, row_probes(g, 2, 8)));
  EXPECT_EQ(d.interior_vertices, 11u * 8u - 8u);
  EXPECT_EQ(d.predicted_vertices, 6u * 10u);
  EXPECT_EQ(d.runs, 12u);
  EXPECT_FALSE(d.used_fallback);
  EXPECT_NEAR(d.error_deg, 0.0, 1e-9);
  // The rows' ends at the fold (the trim's vertices) seen from a region around
  // the whole slit: every face of the vertex, the mean of the two pages.
  const FR::internal::Region_view<Network> view(net, {only_region(net)});
  const auto fold = FR::internal::region_vertex_normal(ctx, view, g.at(6, 4), false);
  const auto page = FR::internal::region_vertex_normal(ctx, view, g.at(3, 4), false);
  EXPECT_NEAR(FR::internal::angle_deg(fold, page), 45.0, 1e-9);
}

// A crease trim whose mesh cuts it through faces (as remeshers such as QuadriFlow
// do): the page x > 6 folded up, and the fold's vertices moved by `inset` into
// the 90-degree corner, so that the faces on both sides of the trim straddle it.
// Rows from the flat page's border to the trim predict its interior normals.
// Taken at the trim vertex (the thesis' "normals at the cycle intersections"),
// the run's end normal is the straddling faces' tilt, and every prediction leans
// towards it; taken one row in (Descriptiveness_options::crease_end_normals_inside)
// it is the normal the last interior vertex really has.
namespace {
double flat_page_dc_beside_a_straddled_crease(double inset, bool crease_end_normals_inside)
{
  const Grid g = folded_grid(inset);
  const Context ctx(g.mesh);
  Network net(ctx);
  net.add_curve(make_curve(grid_col(g, 6, 0, 9), Curve_kind::TRIM));
  EXPECT_EQ(net.number_of_regions(), 2u);
  const std::size_t flat = net.region_of(face(halfedge(g.at(1, 1), g.mesh), g.mesh)); // x < 6
  FR::Descriptiveness_options opt;
  opt.crease_end_normals_inside = crease_end_normals_inside;
  const auto d = FR::compute_cycle_descriptiveness(net, flat, Probes(ctx, row_probes(g, 1, 9)), opt);
  EXPECT_FALSE(d.used_fallback);
  EXPECT_EQ(d.predicted_vertices, 5u * 8u);
  return d.error_deg;
}
} // namespace

TEST(CycleDescriptiveness, CreaseEndNormalsAreTakenOneRowIn)
{
  // an exact crease: the same answer (0) either way
  EXPECT_NEAR(flat_page_dc_beside_a_straddled_crease(0.0, false), 0.0, 1e-9);
  EXPECT_NEAR(flat_page_dc_beside_a_straddled_crease(0.0, true), 0.0, 1e-9);
  // straddled by 0.3 of an edge: the faces at the trim tilt by atan(0.3 / 0.7) = 23.2 degrees
  const double at_trim = flat_page_dc_beside_a_straddled_crease(0.3, false);
  const double inside = flat_page_dc_beside_a_straddled_crease(0.3, true);
  EXPECT_GT(at_trim, 10.0);
  EXPECT_LT(inside, 0.6 * at_trim);
}

// ---------------------------------------------------------------- projectivity

TEST(Projectivity, PlanarAndStraightCurves)
{
  const Grid g = make_grid(20, 20);
  const Context ctx(g.mesh);
  // A straight row: every triplet is collinear.
  const auto row = FR::planarity_and_geodesicity(ctx, grid_row(g, 7, 0, 20), false);
  EXPECT_EQ(row.windows, 11u);
  EXPECT_DOUBLE_EQ(row.planarity_deg, 0.0);
  EXPECT_DOUBLE_EQ(row.geodesicity_deg, 0.0);
  // A staircase in the plane: planar (P = 0); its planes are the grid plane,
  // which contains no surface normal: G = G_m wherever the central plane exists.
  std::vector<V> stairs;
  for(int k = 0; k < 10; ++k) {
    stairs.push_back(g.at(k, k));
    stairs.push_back(g.at(k + 1, k));
  }
  const auto st = FR::planarity_and_geodesicity(ctx, stairs, false);
  EXPECT_NEAR(st.planarity_deg, 0.0, 1e-9);
  // A helix on a cylinder is not planar.
  const Cylinder_patch c = make_indexed_cylinder_patch(40, 40, 360.0 - 9.0, 1.0, 2.0);
  const Context cctx(c.mesh);
  std::vector<V> helix;
  for(int k = 0; k <= 39; ++k)
    helix.push_back(c.at(k, k)), helix.push_back(c.at(k + 1, k));
  EXPECT_GT(FR::planarity_and_geodesicity(cctx, helix, false).planarity_deg, 1.0);
  // Short paths: fewer than 3 vertices give 0; 3 vertices use k = 1 (no side plane).
  EXPECT_EQ(FR::planarity_and_geodesicity(ctx, {g.at(0, 0), g.at(1, 0)}, false).windows, 0u);
  const auto three = FR::planarity_and_geodesicity(ctx, {g.at(0, 0), g.at(1, 0), g.at(1, 1)}, false);
  EXPECT_EQ(three.k, 1u);
  EXPECT_DOUBLE_EQ(three.planarity_deg, 0.0);
}

TEST(Projectivity, GeodesicityOnTheSphere)
{
  const Sphere s = make_sphere(48, 24);
  const Context ctx(s.mesh);
  // Equator (ring 12) and a meridian great circle through both poles.
  std::vector<V> equator;
  for(int l = 0; l < 48; ++l)
    equator.push_back(s.at(l, 12));
  std::vector<V> meridian{s.north()};
  for(int j = 1; j < 24; ++j)
    meridian.push_back(s.at(0, j));
  meridian.push_back(s.south());
  for(int j = 23; j >= 1; --j)
    meridian.push_back(s.at(24, j));
  for(const auto* gc : {&equator, &meridian}) {
    const auto pg = FR::planarity_and_geodesicity(ctx, *gc, true);
    EXPECT_EQ(pg.windows, gc->size());
    EXPECT_NEAR(pg.geodesicity_deg, 0.0, 1e-6);
    EXPECT_NEAR(pg.planarity_deg, 0.0, 1e-6);
  }
  // Small circles near the pole: planar, and their plane is far from the
  // normal (90° - colatitude > G_m), so G = G_m exactly.
  for(int j : {1, 2, 4}) {
    std::vector<V> ring;
    for(int l = 0; l < 48; ++l)
      ring.push_back(s.at(l, j));
    const auto pg = FR::planarity_and_geodesicity(ctx, ring, true);
    EXPECT_NEAR(pg.planarity_deg, 0.0, 1e-6);
    EXPECT_NEAR(pg.geodesicity_deg, 15.0, 1e-9);
    // Eq. 5.5 for a closed loop: p_f = P + (d_max / G_m) G = 20.
    const auto p = FR::path_projectivity(ctx, ring, true, 60, 60);
    EXPECT_NEAR(p.value_deg, 20.0, 1e-6);
    EXPECT_EQ(p.endiness_first + p.endiness_last, 0.0);
  }
  // A ring at colatitude 82.5° is 7.5° from geodesic: below the cap.
  std::vector<V> ring;
  for(int l = 0; l < 48; ++l)
    ring.push_back(s.at(l, 11));
  EXPECT_NEAR(FR::planarity_and_geodesicity(ctx, ring, true).geodesicity_deg, 7.5, 0.05);
}

TEST(Projectivity, EndinessPerJunctionType)
{
  EXPECT_EQ(FR::endiness_of_junction(Junction_type::T_FLOWLINE_TRIM), 30.0);
  for(auto t : {Junction_type::T_FLOWLINE_FLOWLINE, Junction_type::DANGLING, Junction_type::VALENCE2,
                Junction_type::X_CROSSING, Junction_type::OTHER})
    EXPECT_EQ(FR::endiness_of_junction(t), 60.0);

  const Grid g = make_grid(10, 10);
  const Context ctx(g.mesh);
  Network net(ctx);
  const std::size_t trim = net.add_curve(make_curve(grid_row(g, 2, 0, 10), Curve_kind::TRIM));
  const std::size_t ft = net.add_curve(make_curve(grid_col(g, 3, 2, 8)));     // T on the trim at (3,2); dangling at (3,8)
  const std::size_t ff = net.add_curve(make_curve(grid_row(g, 5, 3, 7)));     // T on ft at (3,5); dangling at (7,5)
  const std::size_t v2 = net.add_curve(make_curve(grid_col(g, 7, 5, 8)));     // valence 2 with ff at (7,5)
  ASSERT_EQ(net.junction_at(g.at(3, 2)).type, Junction_type::T_FLOWLINE_TRIM);
  ASSERT_EQ(net.junction_at(g.at(3, 8)).type, Junction_type::DANGLING);
  ASSERT_EQ(net.junction_at(g.at(3, 5)).type, Junction_type::T_FLOWLINE_FLOWLINE);
  ASSERT_EQ(net.junction_at(g.at(7, 5)).type, Junction_type::VALENCE2);
  EXPECT_EQ(FR::end_endiness(net, ft, 0), 30.0);
  EXPECT_EQ(FR::end_endiness(net, ft, 1), 60.0);
  EXPECT_EQ(FR::end_endiness(net, ff, 0), 60.0);
  EXPECT_EQ(FR::end_endiness(net, ff, 1), 60.0);
  EXPECT_EQ(FR::end_endiness(net, v2, 0), 60.0);
  const auto p = FR::flowline_projectivity(net, ft);
  EXPECT_DOUBLE_EQ(p.value_deg, 30.0 + 60.0); // a straight column: P = G = 0
  EXPECT_DOUBLE_EQ(FR::flowline_projectivity(net, ft, {}, FR::Composite_ends{false, true}).value_deg, 30.0);
  EXPECT_EQ(FR::end_endiness(net, trim, 0), 60.0); // (the trim's own ends are dangling)

  // Closed loops have no endiness.
  FR::shapes::Torus_parameters tp;
  tp.meridians = 12;
  tp.parallels = 6;
  const Mesh torus = FR::shapes::make_torus(tp);
  const Context tctx(torus);
  Network tnet(tctx);
  const std::size_t m = tnet.add_curve(torus_meridian(tp, 0));
  EXPECT_EQ(FR::end_endiness(tnet, m, 0), 0.0);
  EXPECT_EQ(FR::flowline_projectivity(tnet, m).endiness_first, 0.0);

  // Two flowline pieces ending on a trim from opposite sides terminate on it: 30 each.
  Network xnet(ctx);
  xnet.add_curve(make_curve(grid_row(g, 5, 0, 10), Curve_kind::TRIM));
  const std::size_t a = xnet.add_curve(make_curve(grid_col(g, 5, 1, 5)));
  xnet.add_curve(make_curve(grid_col(g, 5, 9, 5)));
  ASSERT_EQ(xnet.junction_at(g.at(5, 5)).type, Junction_type::X_FLOWLINE_TRIM);
  EXPECT_EQ(FR::end_endiness(xnet, a, 1), 30.0);
}

// ---------------------------------------------------------------- dominance

TEST(Dominance, MiddleRulingOfThreeOnAHalfCylinder)
{
  // Half cylinder (180°), 72 x 12 faces; rulings at 45°, 90°, 135°; one arc at mid height.
  const Cylinder_patch c = make_indexed_cylinder_patch(72, 12, 180.0);
  const Context ctx(c.mesh);
  Network net(ctx);
  add_border_trims(net, c);
  const std::size_t r1 = net.add_curve(cyl_ruling(c, 18));
  const std::size_t r2 = net.add_curve(cyl_ruling(c, 36));
  const std::size_t r3 = net.add_curve(cyl_ruling(c, 54));
  const std::size_t arc = net.add_curve(cyl_arc(c, 6));
  ASSERT_EQ(net.number_of_regions(), 8u);
  const Probes pr(ctx, all_cylinder_probes(c));

  // Restricted error around the middle ruling while it is in the network.
  double before = 0;
  std::size_t touching = 0;
  for(std::size_t r : net.region_ids()) {
    const auto d = FR::restricted_cycle_descriptiveness(net, r, pr, net.curve(r2));
    if(d.predictions == 0)
      continue;
    ++touching;
    before = std::max(before, d.error_deg);
  }
  EXPECT_EQ(touching, 4u); // the four regions on both sides of it

  const auto dom_mid = FR::flowline_dominance(net, r2, pr);
  EXPECT_EQ(dom_mid.merged_regions, 2u);
  EXPECT_EQ(dom_mid.fallback_regions, 0u);
  EXPECT_GT(dom_mid.dominance_deg, before + 1.0); // removing it raises the restricted error
  EXPECT_NEAR(dom_mid.cost_deg, 360.0 - dom_mid.dominance_deg, 1e-12);

  // The arc: its crossing probes are rulings, which predict exactly: removing it changes nothing.
  const auto dom_arc = FR::flowline_dominance(net, arc, pr);
  EXPECT_EQ(dom_arc.merged_regions, 4u);
  EXPECT_LT(dom_arc.dominance_deg, 1e-6);
  EXPECT_LT(dom_mid.cost_deg, dom_arc.cost_deg);
  // Outer rulings: merging 45° strips into 90° ones as well.
  EXPECT_NEAR(FR::flowline_dominance(net, r1, pr).dominance_deg, dom_mid.dominance_deg, 0.3);
  EXPECT_NEAR(FR::flowline_dominance(net, r3, pr).dominance_deg, dom_mid.dominance_deg, 0.3);

  // The virtual merged regions agree with actually removing the ruling.
  const auto predicted = FR::descriptiveness_after_removal(net, r2, pr);
  ASSERT_EQ(predicted.size(), 2u);
  net.remove_curve(r2);
  ASSERT_EQ(net.changed_regions().size(), 2u);
  std::vector<double> expected_dc, actual_dc;
  for(const auto& d : predicted)
    expected_dc.push_back(d.error_deg);
  for(std::size_t r : net.changed_regions())
    actual_dc.push_back(FR::cycle_descriptiveness(net, r, pr));
  std::sort(expected_dc.begin(), expected_dc.end());
  std::sort(actual_dc.begin(), actual_dc.end());
  EXPECT_EQ(expected_dc, actual_dc);
  ASSERT_EQ(net.number_of_regions(), 6u);
  double after = 0;
  for(std::size_t r : net.region_ids()) {
    const auto d = FR::restricted_cycle_descriptiveness(net, r, pr, cyl_ruling(c, 36));
    if(d.predictions > 0)
      after = std::max(after, d.error_deg);
  }
  EXPECT_NEAR(after, dom_mid.dominance_deg, 1e-9);
  // A flowline without crossing probes falls back to the ordinary d_c of the merged region.
  const Probes rulings_only(ctx, std::vector<Curve>{cyl_ruling(c, 9), cyl_ruling(c, 27)});
  const auto dom_fb = FR::flowline_dominance(net, r1, rulings_only);
  EXPECT_EQ(dom_fb.fallback_regions, dom_fb.merged_regions);
  EXPECT_GT(dom_fb.dominance_deg, 10.0); // the planarity fallback of a 90° strip
}

// The optimizer's restricted d_c classifies only the vertices the crossing runs
// reach (Dc_vertex_scope::RUNS_ONLY); it must give the predictions and the
// error of the whole-region classification bit for bit, for every flowline of
// a network and every region and merged region (closed loops on a torus with
// a bump, open rulings on a half cylinder). Interior vertices' precomputed
// normals equal their region-restricted normals.
TEST(Dominance, OnDemandVerticesMatchWholeRegion)
{
  using FR::internal::Dc_vertex_scope;
  auto compare_all = [](const Network& net, const Probes& pr, std::size_t* compared) {
    const FR::Descriptiveness_options opt;
    for(std::size_t id : net.curve_ids()) {
      const auto& c = net.curve(id);
      if(c.kind != Curve_kind::FLOWLINE)
        continue;
      const FR::internal::Crossing_test<Mesh> crossing(net.context(), c.vertices, c.closed);
      std::vector<FR::internal::Region_view<Network>> views;
      for(std::size_t r : net.region_ids())
        views.emplace_back(net, std::vector<std::size_t>{r});
      std::vector<std::size_t> freed;
      std::vector<std::vector<std::size_t>> groups;
      FR::internal::regions_merged_by_removal(net, id, freed, groups);
      for(const auto& g : groups)
        views.emplace_back(net, g, freed);
      for(const auto& view : views) {
        const auto a = FR::internal::compute_descriptiveness_impl(net, view, pr, opt, &crossing,
                                                                  Dc_vertex_scope::WHOLE_REGION);
        const auto b = FR::internal::compute_descriptiveness_impl(net, view, pr, opt, &crossing,
                                                                  Dc_vertex_scope::RUNS_ONLY);
        EXPECT_EQ(a.error_deg, b.error_deg);
        EXPECT_EQ(a.predictions, b.predictions);
        EXPECT_EQ(a.runs, b.runs);
        EXPECT_EQ(a.predicted_vertices, b.predicted_vertices);
        EXPECT_EQ(a.strand_errors, b.strand_errors);
        *compared += a.predictions > 0 ? 1 : 0;
        // the run ends' normals: the stars stored in the probes give the circulator's bits
        view.for_each_face([&](auto f) {
          for(auto v : CGAL::vertices_around_face(halfedge(f, net.mesh()), net.mesh()))
            for(bool aw : {false, true}) {
              const auto n = FR::internal::region_vertex_normal(net.context(), view, v, aw);
              const auto m = pr.region_vertex_normal(net.context(), view, net.context().index(v), aw);
              ASSERT_TRUE(n.x == m.x && n.y == m.y && n.z == m.z);
            }
        });
      }
    }
    for(std::size_t r : net.region_ids()) { // interior vertices: precomputed normal = region-restricted one
      const FR::internal::Region_view<Network> view(net, {r});
      view.for_each_face([&](auto f) {
        for(auto v : CGAL::vertices_around_face(halfedge(f, net.mesh()), net.mesh()))
          if(!view.on_network(v) && !net.context().is_border(v))
            for(bool aw : {false, true}) {
              const auto n = FR::internal::region_vertex_normal(net.context(), view, v, aw);
              const auto& m = pr.vertex_normal(net.context().index(v), aw);
              ASSERT_TRUE(n.x == m.x && n.y == m.y && n.z == m.z);
            }
      });
    }
  };

  FR::shapes::Torus_parameters tp;
  tp.meridians = 48;
  tp.parallels = 24;
  Mesh torus = FR::shapes::make_torus(tp);
  for(auto v : vertices(torus)) { // a bump, so that predictions err
    auto p = torus.point(v);
    const double bump = 0.1 * std::exp(-4 * ((p.x() - 1) * (p.x() - 1) + p.y() * p.y()));
    torus.point(v) = Point(p.x() * (1 + bump), p.y() * (1 + bump), p.z() * (1 + bump));
  }
  const Context tctx(torus);
  Network tnet(tctx);
  for(int i : {0, 13, 30})
    tnet.add_curve(torus_meridian(tp, i));
  for(int j : {0, 9})
    tnet.add_curve(torus_parallel(tp, j));
  std::vector<Curve> tprobes;
  for(int i = 0; i < tp.meridians; ++i)
    tprobes.push_back(torus_meridian(tp, i));
  for(int j = 0; j < tp.parallels; ++j)
    tprobes.push_back(torus_parallel(tp, j));
  const Probes tpr(tctx, tprobes);
  std::size_t compared = 0;
  compare_all(tnet, tpr, &compared);
  EXPECT_GE(compared, 10u);

  const Cylinder_patch c = make_indexed_cylinder_patch(72, 12, 180.0);
  const Context cctx(c.mesh);
  Network cnet(cctx);
  add_border_trims(cnet, c);
  for(int i : {18, 36, 54})
    cnet.add_curve(cyl_ruling(c, i));
  cnet.add_curve(cyl_arc(c, 6, 10, 60)); // an arc with dangling ends
  const Probes cpr(cctx, all_cylinder_probes(c));
  std::size_t ccompared = 0;
  compare_all(cnet, cpr, &ccompared);
  EXPECT_GE(ccompared, 6u);
}

TEST(NetworkSummary, RegionErrorsAndMaximum)
{
  const Cylinder_patch c = make_indexed_cylinder_patch(36, 6, 90.0);
  const Context ctx(c.mesh);
  Network net(ctx);
  add_border_trims(net, c);
  net.add_curve(cyl_ruling(c, 18));
  const Probes pr(ctx, all_cylinder_probes(c));
  const auto s = FR::summarize_network(net, pr);
  EXPECT_TRUE(s.errors_evaluated);
  ASSERT_EQ(s.regions.size(), 2u);
  EXPECT_EQ(s.trim_curves, 4u);
  EXPECT_EQ(s.flowlines, 1u);
  EXPECT_EQ(s.junctions.t_flowline_trim, 2u);
  EXPECT_EQ(s.junctions.valence2, 4u); // the patch corners: two trim ends meeting
  double mx = 0;
  for(const auto& r : s.regions) {
    EXPECT_EQ(r.faces, 18u * 6u);
    EXPECT_NEAR(r.error_deg, FR::cycle_descriptiveness(net, r.id, pr), 1e-12);
    mx = std::max(mx, r.error_deg);
  }
  EXPECT_DOUBLE_EQ(s.max_region_error_deg, mx);
  EXPECT_GT(mx, 0.1);

  const nlohmann::json j = s;
  EXPECT_EQ(j.at("curves").get<int>(), 5);
  EXPECT_EQ(j.at("trim_curves").get<int>(), 4);
  EXPECT_EQ(j.at("flowlines").get<int>(), 1);
  EXPECT_DOUBLE_EQ(j.at("max_region_error_deg").get<double>(), mx);
  for(const char* key : {"x_crossings", "x_flowline_trim", "t_flowline_trim", "t_flowline_flowline", "valence2",
                         "dangling", "other"})
    EXPECT_TRUE(j.at("junctions").contains(key)) << key;
  EXPECT_EQ(j.at("junctions").at("t_flowline_trim").get<int>(), 2);
  const nlohmann::json regions = FR::regions_to_json(s);
  ASSERT_EQ(regions.size(), 2u);
  EXPECT_EQ(regions[0].at("faces").get<int>(), 108);
  EXPECT_TRUE(regions[0].contains("error_deg"));
}
