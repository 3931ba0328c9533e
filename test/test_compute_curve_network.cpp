// SPDX-License-Identifier: GPL-3.0-or-later
// The whole pipeline (compute_curve_network, Curve_network_extractor) on the
// generated shapes: the d_c constraint checked from the network itself, junction
// hygiene, the shape-specific expectations, resolution control,
// simplification ratio, and genericity (Polyhedron_3, custom vertex point map).
#include <CGAL/FlowRep/compute_curve_network.h>
#include <CGAL/FlowRep/compute_curve_network_hierarchy.h>
#include <CGAL/FlowRep/descriptiveness.h>
#include <flowrep_shapes/generate_shapes.h>
#include <flowrep_shapes/test_shapes.h>
#include <CGAL/FlowRep/IO/network_summary_json.h>
#include <CGAL/FlowRep/IO/render_svg.h>
#include <CGAL/FlowRep/IO/read_mesh.h>
#include <CGAL/FlowRep/prepare_input.h>

#include <CGAL/Polyhedron_3.h>
#include <CGAL/Polyhedron_items_with_id_3.h>
#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/copy_face_graph.h>
#include <CGAL/boost/graph/graph_traits_Polyhedron_3.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <set>
#include <string>
#include <utility>
#include <vector>

namespace FR = CGAL::FlowRep;
using FR::shapes::Mesh;
using Result = FR::Curve_network_result<Mesh>;

namespace {

bool debug() { return std::getenv("FLOWREP_DEBUG") != nullptr; }

// Whether two edges of path `vs`, more than two steps apart, are opposite sides of a quad
// of `mesh`: the path runs beside itself, a spiral past its full turn (§6.2.2).
bool runs_beside_itself(const Mesh& mesh, const std::vector<Mesh::Vertex_index>& vs)
{
  std::map<Mesh::Edge_index, std::size_t> pos;
  for(std::size_t k = 0; k + 1 < vs.size(); ++k) {
    const auto h = halfedge(vs[k], vs[k + 1], mesh);
    if(h.second)
      pos.emplace(edge(h.first, mesh), k);
  }
  for(const auto& [e, k] : pos)
    for(auto h : {halfedge(e, mesh), opposite(halfedge(e, mesh), mesh)}) {
      if(is_border(h, mesh) || mesh.degree(face(h, mesh)) != 4)
        continue;
      const auto it = pos.find(edge(next(next(h, mesh), mesh), mesh));
      if(it != pos.end() && (it->second > k ? it->second - k : k - it->second) > 2)
        return true;
    }
  return false;
}

// §5.1 planarity fallback of region `r`: the largest angle between a face normal
// and the mean of the region's unit face normals, degrees.
template <class R, class Net>
double strip_planarity(const R& res, const Net& net, std::size_t r)
{
  double mx = 0, my = 0, mz = 0;
  std::vector<std::array<double, 3>> ns;
  for(auto f : net.faces_of_region(r)) {
    const auto n = res.context().face_normal(f);
    const double l = std::sqrt(CGAL::to_double(n.squared_length()));
    if(l == 0)
      continue;
    ns.push_back({CGAL::to_double(n.x()) / l, CGAL::to_double(n.y()) / l, CGAL::to_double(n.z()) / l});
    mx += ns.back()[0];
    my += ns.back()[1];
    mz += ns.back()[2];
  }
  const double ml = std::sqrt(mx * mx + my * my + mz * mz);
  if(ml == 0)
    return 180.0;
  double worst = 0;
  for(const auto& n : ns) {
    const double c = (std::max)(-1.0, (std::min)(1.0, (n[0] * mx + n[1] * my + n[2] * mz) / ml));
    worst = (std::max)(worst, std::acos(c) * 180.0 / 3.14159265358979323846);
  }
  return worst;
}

// The result's reliable flowlines as the probes of d_c (§5.1).
template <class R>
auto reliable_probes(const R& res)
{
  using PM = std::decay_t<decltype(res.context().mesh())>;
  std::vector<FR::Network_curve<PM>> probes;
  for(const auto& f : res.flowlines().reliable_flowlines) {
    FR::Network_curve<PM> c;
    c.vertices = f.vertices;
    c.closed = f.closed;
    c.strand = f.strand;
    probes.push_back(c);
  }
  return FR::Flowline_probes<PM>(res.context(), probes);
}

// The largest d_c over the regions of `net` as the pipeline measures it (with the
// strip rule), with the result's reliable flowlines as probes.
template <class R, class Net>
double max_error_of_network(const R& res, const Net& net)
{
  const auto pr = reliable_probes(res);
  double m = 0;
  for(std::size_t r : net.region_ids()) {
    const FR::Descriptiveness_result d = FR::compute_cycle_descriptiveness(net, r, pr);
    m = (std::max)(m, d.error_deg);
    // the pipeline's strip rule (Network_optimizer_options::strip_regions_use_fallback):
    // a region without interior vertex is judged by the planarity fallback of §5.1
    if(d.has_boundary && d.interior_vertices == 0)
      m = (std::max)(m, strip_planarity(res, net, r));
  }
  return m;
}

template <class R>
double max_error_from_network(const R& res)
{
  return max_error_of_network(res, res.network());
}

template <class Net>
std::map<FR::Junction_type, std::size_t> junction_counts(const Net& net)
{
  std::map<FR::Junction_type, std::size_t> c;
  for(const auto& j : net.junctions())
    ++c[j.type];
  return c;
}

template <class Net>
std::size_t count_kind(const Net& net, FR::Curve_kind k)
{
  std::size_t n = 0;
  for(std::size_t id : net.curve_ids())
    n += net.curve(id).kind == k ? 1 : 0;
  return n;
}

struct Shape_run
{
  std::size_t trims = 0, flowlines = 0, dense = 0, regions = 0;
  double max_error = 0;
  std::map<FR::Junction_type, std::size_t> junctions;
  bool all_closed = true;
};

std::size_t jc(const Shape_run& r, FR::Junction_type t)
{
  const auto it = r.junctions.find(t);
  return it == r.junctions.end() ? 0u : it->second;
}

Shape_run run_shape(const Mesh& mesh, double dmax, const std::string& label)
{
  FR::Curve_network_options op;
  op.d_max = dmax;
  Result res;
  FR::compute_curve_network(mesh, res, op);
  Shape_run r;
  r.trims = count_kind(res.network(), FR::Curve_kind::TRIM);
  r.flowlines = count_kind(res.network(), FR::Curve_kind::FLOWLINE);
  r.dense = res.optimizer_report().dense_flowlines;
  r.regions = res.network().number_of_regions();
  r.max_error = max_error_from_network(res);
  // the result's own region table: one entry per region, never below the fresh d_c
  EXPECT_EQ(res.region_errors().size(), res.network().number_of_regions()) << label;
  EXPECT_GE(res.max_region_error() + 1e-9, r.max_error) << label;
  r.junctions = junction_counts(res.network());
  for(std::size_t id : res.network().curve_ids())
    r.all_closed = r.all_closed && res.network().curve(id).closed;
  // regions above d_max are only allowed where the parallel-pair clean-up merged
  for(const auto& note : res.optimizer_report().regions_above_threshold) {
    EXPECT_EQ(note.reason, "parallel-pair clean-up") << label;
    EXPECT_LT(note.error, (1.0 + op.optimizer.parallel_pair_tolerance) * dmax) << label;
  }
  if(res.optimizer_report().regions_above_threshold.empty()) {
    EXPECT_LT(r.max_error, dmax) << label;
    EXPECT_LT(res.max_region_error(), dmax) << label;
  }
  if(debug()) {
    std::printf("%s dmax %g: trims %zu flowlines %zu (dense %zu, reliable %zu) regions %zu maxerr %.2f | T_ff %zu "
                "dangling %zu val2 %zu X %zu | %.3f s\n",
                label.c_str(), dmax, r.trims, r.flowlines, r.dense, res.flowlines().reliable_flowlines.size(),
                r.regions, r.max_error, r.junctions[FR::Junction_type::T_FLOWLINE_FLOWLINE],
                r.junctions[FR::Junction_type::DANGLING], r.junctions[FR::Junction_type::VALENCE2],
                r.junctions[FR::Junction_type::X_CROSSING], res.timings().total);
    for(const auto& s : res.timings().stages)
      std::printf("   %s %.3f\n", s.first.c_str(), s.second);
    for(const auto& ph : res.optimizer_report().phases)
      std::printf("   phase %s: flowlines %zu regions %zu maxerr %.2f E %.1f\n", FR::stage_name(ph.phase), ph.flowlines,
                  ph.regions, ph.max_region_error, ph.energy);
    for(std::size_t id : res.network().curve_ids()) {
      const auto& c = res.network().curve(id);
      double zmin = 1e9, zmax = -1e9;
      for(auto v : c.vertices) {
        zmin = (std::min)(zmin, res.context().point(v).z());
        zmax = (std::max)(zmax, res.context().point(v).z());
      }
      std::printf("   curve %zu %s %s n=%zu strand=%zu z=[%.2f,%.2f]\n", id, FR::to_string(c.kind),
                  c.closed ? "closed" : "open", c.vertices.size(), c.strand, zmin, zmax);
    }
    for(std::size_t rg : res.network().region_ids())
      std::printf("   region %zu faces %zu\n", rg, res.network().faces_of_region(rg).size());
  }
  EXPECT_EQ(r.junctions[FR::Junction_type::DANGLING], 0u) << label;
  EXPECT_EQ(r.junctions[FR::Junction_type::VALENCE2], 0u) << label;
  if(r.dense > 4) {
    EXPECT_LE(2 * r.flowlines, r.dense) << label;
  }
  return r;
}

} // namespace

TEST(ComputeCurveNetwork, CleanTorus)
{
  const auto shape = FR::shapes::make_shape("torus", 0.75);
  const Shape_run r = run_shape(shape.mesh, 20.0, "torus");
  EXPECT_EQ(r.trims, 0u);
  EXPECT_TRUE(r.all_closed);
  EXPECT_LE(r.flowlines, 16u);
  EXPECT_GE(r.flowlines, 2u);
  for(const auto& kv : r.junctions) {
    if(kv.second > 0) {
      EXPECT_EQ(kv.first, FR::Junction_type::X_CROSSING) << kv.second;
    }
  }
}

TEST(ComputeCurveNetwork, CappedCylinderKeepsTheRims)
{
  const auto shape = FR::shapes::make_shape("capped_cylinder", 0.75);
  const Shape_run r = run_shape(shape.mesh, 20.0, "capped_cylinder");
  EXPECT_EQ(r.trims, 2u);
  EXPECT_EQ(jc(r, FR::Junction_type::T_FLOWLINE_FLOWLINE), 0u);
}

TEST(ComputeCurveNetwork, SpheroidResolutionControl)
{
  const auto shape = FR::shapes::make_shape("spheroid", 0.5);
  const Shape_run r10 = run_shape(shape.mesh, 10.0, "spheroid");
  const Shape_run r20 = run_shape(shape.mesh, 20.0, "spheroid");
  const Shape_run r30 = run_shape(shape.mesh, 30.0, "spheroid");
  RecordProperty("flowlines_10", int(r10.flowlines));
  RecordProperty("flowlines_20", int(r20.flowlines));
  RecordProperty("flowlines_30", int(r30.flowlines));
  EXPECT_LE(r30.flowlines, r10.flowlines);
  EXPECT_EQ(jc(r20, FR::Junction_type::T_FLOWLINE_FLOWLINE), 0u);
}

// network.svg's hidden-line tests run on Svg_options::threads workers (the silhouette and
// each curve apart): the drawing is the same string for 1, 2 and 3 threads, on a capped
// cylinder seen from low (its rims and flowlines are partly hidden).
TEST(ComputeCurveNetwork, SvgDrawingDoesNotDependOnThreads)
{
  const auto shape = FR::shapes::make_shape("capped_cylinder", 0.75);
  FR::Curve_network_options op;
  Result res;
  FR::compute_curve_network(shape.mesh, res, op);
  FR::Svg_options o;
  o.view.elevation_deg = 10;
  o.threads = 1;
  const std::string one = FR::render_network_svg(res.network(), o);
  std::size_t paths = 0;
  for(std::size_t at = one.find("<path id=\""); at != std::string::npos; at = one.find("<path id=\"", at + 1))
    ++paths;
  EXPECT_LE(paths, res.network().curve_ids().size());
  EXPECT_GE(paths, 2u); // at least the two rims, partly hidden
  for(unsigned threads : {2u, 3u}) {
    o.threads = threads;
    EXPECT_EQ(FR::render_network_svg(res.network(), o), one) << threads << " threads";
  }
}

// Region_error::used_fallback says which regions the §5.1 planarity fallback judged:
// the same regions as a fresh d_c with the result's reliable flowlines as probes (plus
// the strip regions, which the pipeline judges by planarity). The rounded box's flat
// faces are such regions on data/rounded_box.obj (few of their vertices lie on a run of
// a crossing flowline).
TEST(ComputeCurveNetwork, RegionErrorsReportThePlanarityFallback)
{
  Mesh mesh;
  ASSERT_TRUE(FR::read_mesh(std::string(FLOWREP_DATA_DIR) + "/rounded_box.obj", mesh).ok());
  Result res;
  FR::compute_curve_network(mesh, res, FR::Curve_network_options());
  const auto pr = reliable_probes(res);
  std::size_t fallback_regions = 0;
  ASSERT_EQ(res.region_errors().size(), res.network().number_of_regions());
  for(const FR::Region_error& re : res.region_errors()) {
    const FR::Descriptiveness_result d = FR::compute_cycle_descriptiveness(res.network(), re.region, pr);
    const bool strip = d.has_boundary && d.interior_vertices == 0;
    if(!strip) {
      EXPECT_EQ(re.used_fallback, d.used_fallback) << "region " << re.region;
    }
    if(d.used_fallback) {
      EXPECT_NEAR(re.error_deg, d.fallback_error_deg, 1e-9) << "region " << re.region;
    }
    fallback_regions += re.used_fallback ? 1 : 0;
  }
  EXPECT_GE(fallback_regions, 4u); // flat sides of the box
}

TEST(ComputeCurveNetwork, RoundedBoxHasNoTrimAndNoCurveDeepInAFlatFace)
{
  const auto shape = FR::shapes::make_shape("rounded_box", 0.6);
  FR::Curve_network_options op;
  Result res;
  FR::compute_curve_network(shape.mesh, res, op);
  const Shape_run r = run_shape(shape.mesh, 20.0, "rounded_box");
  EXPECT_EQ(r.trims, 0u);
  EXPECT_GE(r.flowlines, 1u);
  // flat face x = +-hx: |y| <= hy - rad and |z| <= hz - rad (likewise for y, z);
  // depth inside the face = distance to the nearest edge of the flat part
  const FR::shapes::Rounded_box_parameters bp;
  const double half[3] = {bp.half_x, bp.half_y, bp.half_z};
  const double h = res.context().mean_edge_length();
  double deepest = 0;
  for(std::size_t id : res.network().curve_ids())
    for(auto v : res.network().curve(id).vertices) {
      const auto& p = res.context().point(v);
      const double c[3] = {p.x(), p.y(), p.z()};
      for(int a = 0; a < 3; ++a) {
        if(std::abs(std::abs(c[a]) - half[a]) > 1e-6)
          continue; // not on the flat face normal to axis a
        double depth = 1e9;
        for(int b = 0; b < 3; ++b)
          if(b != a)
            depth = (std::min)(depth, (half[b] - bp.radius) - std::abs(c[b]));
        deepest = (std::max)(deepest, depth);
      }
    }
  RecordProperty("deepest_in_flat_face_h", int(std::lround(100 * deepest / h)));
  EXPECT_LE(deepest, 2.0 * h + 1e-9);
}

TEST(ComputeCurveNetwork, PerturbedVariantsKeepTheCurveCounts)
{
  for(const std::string name : {"torus", "spheroid", "capped_cylinder"}) {
    const double scale = name == "torus" ? 0.75 : (name == "spheroid" ? 0.5 : 0.75);
    const auto clean = FR::shapes::make_shape(name, scale);
    const Shape_run c = run_shape(clean.mesh, 20.0, name + " clean");
    FR::shapes::Perturbation pj;
    pj.jitter = 0.15;
    FR::shapes::Perturbation pt;
    pt.triangle_fraction = 0.05;
    for(const auto& pert : {pj, pt}) {
      const auto shape = FR::shapes::make_shape(name, scale, pert);
      const Shape_run r = run_shape(shape.mesh, 20.0, name + " perturbed");
      const double tol = (std::max)(1.0, 0.2 * double(c.flowlines + c.trims));
      EXPECT_LE(std::abs(double(r.flowlines + r.trims) - double(c.flowlines + c.trims)), tol)
          << name << " jitter " << pert.jitter << " triangles " << pert.triangle_fraction << ": "
          << r.flowlines + r.trims << " vs " << c.flowlines + c.trims;
      EXPECT_EQ(r.trims, c.trims) << name;
    }
  }
}

class OtherShapes : public ::testing::TestWithParam<const char*>
{};

// The generic guarantees on the remaining generated shapes: d_c below d_max (or
// listed), no dangling end, no valence-2 joint, simplification at least halves.
TEST_P(OtherShapes, ConstraintAndJunctionHygiene)
{
  const auto shape = FR::shapes::make_shape(GetParam(), 0.75);
  const Shape_run r = run_shape(shape.mesh, 20.0, GetParam());
  EXPECT_GE(r.trims + r.flowlines, 1u);
  if(!shape.closed) {
    EXPECT_GE(r.trims, shape.border_loops); // every boundary loop is a trim curve
  }
}

INSTANTIATE_TEST_SUITE_P(ComputeCurveNetwork, OtherShapes,
                         ::testing::Values("vase", "cylinder_band", "hyperboloid_band", "beveled_crease"));

TEST(ComputeCurveNetwork, ExtractorStepByStepMatchesOneCall)
{
  const auto shape = FR::shapes::make_shape("torus", 0.75);
  FR::Curve_network_options op;
  FR::Curve_network_extractor<Mesh> ex(shape.mesh, op);
  std::vector<std::string> seen;
  ex.refine();
  const std::size_t dense = ex.network().number_of_curves();
  EXPECT_EQ(ex.next_stage(), FR::Pipeline_stage::SIMPLIFICATION);
  const Result res = ex.release_result();
  EXPECT_EQ(res.optimizer_report().dense_flowlines, dense);
  EXPECT_EQ(res.timings().stages.size(), 9u);
  EXPECT_GT(res.timings().total, 0.0);

  Result one;
  FR::compute_curve_network(shape.mesh, one, op);
  EXPECT_EQ(one.network().number_of_curves(), res.network().number_of_curves());
  EXPECT_EQ(one.network().number_of_regions(), res.network().number_of_regions());
}

TEST(ComputeCurveNetwork, ProgressCallbackSeesEveryStage)
{
  const auto shape = FR::shapes::make_shape("torus", 0.75);
  FR::Curve_network_options op;
  std::vector<FR::Pipeline_stage> stages;
  std::vector<FR::Optimizer_phase_statistics> phases; // what the one callback hands over
  op.progress = [&](const FR::Pipeline_progress& p) {
    stages.push_back(p.stage);
    if(p.stage >= FR::Pipeline_stage::NETWORK_INIT)
      phases.push_back(p.network);
    else
      EXPECT_EQ(p.network.regions, 0u) << FR::stage_name(p.stage); // no network yet
  };
  Result res;
  FR::compute_curve_network(shape.mesh, res, op);
  ASSERT_EQ(stages.size(), 9u);
  EXPECT_EQ(stages.front(), FR::Pipeline_stage::CONTEXT);
  EXPECT_EQ(stages.back(), FR::Pipeline_stage::FINAL_SHORTENING);
  // every optimizer phase reaches the pipeline's callback with its statistics, the
  // same as the report's, and the phase is the stage that just ended
  const auto& rep = res.optimizer_report();
  ASSERT_EQ(phases.size(), 6u);
  ASSERT_EQ(rep.phases.size(), 6u);
  for(std::size_t i = 0; i < phases.size(); ++i) {
    EXPECT_EQ(phases[i].phase, stages[3 + i]);
    EXPECT_EQ(phases[i].phase, rep.phases[i].phase);
    EXPECT_EQ(phases[i].flowlines, rep.phases[i].flowlines);
    EXPECT_EQ(phases[i].trim_curves, rep.phases[i].trim_curves);
    EXPECT_EQ(phases[i].regions, rep.phases[i].regions);
    EXPECT_EQ(phases[i].max_region_error, rep.phases[i].max_region_error);
    EXPECT_EQ(phases[i].hit_cap, rep.phases[i].hit_cap);
  }
  EXPECT_GT(phases.back().regions, 0u);
  EXPECT_EQ(phases.back().flowlines, res.network().number_of_curves() - phases.back().trim_curves);
  // network.json names the phases as it always has: "initialization" for NETWORK_INIT
  const std::vector<std::string> names{"initialization", "refinement", "simplification",
                                       "local_optimization", "parallel_pair_cleanup", "final_shortening"};
  const auto j = FR::optimizer_report_to_json(rep);
  ASSERT_EQ(j.at("phases").size(), names.size());
  for(std::size_t i = 0; i < names.size(); ++i)
    EXPECT_EQ(j.at("phases")[i].at("phase").get<std::string>(), names[i]);
}

TEST(ComputeCurveNetwork, GenericOverPolyhedronAndCustomPointMap)
{
  const auto shape = FR::shapes::make_shape("capped_cylinder", 0.75);
  Result plain;
  FR::compute_curve_network(shape.mesh, plain, FR::Curve_network_options());

  using Poly = CGAL::Polyhedron_3<FR::shapes::Kernel, CGAL::Polyhedron_items_with_id_3>;
  Poly poly;
  CGAL::copy_face_graph(shape.mesh, poly);
  CGAL::set_halfedgeds_items_id(poly); // index maps of a const Polyhedron_3 need initialized ids
  FR::Curve_network_result<Poly> pres;
  FR::compute_curve_network(poly, pres, FR::Curve_network_options());
  EXPECT_EQ(pres.network().number_of_curves(), plain.network().number_of_curves());
  EXPECT_EQ(pres.network().number_of_regions(), plain.network().number_of_regions());

  // a custom vertex point map: the same positions in a separate property
  Mesh copy = shape.mesh;
  auto pm = copy.add_property_map<Mesh::Vertex_index, FR::shapes::Kernel::Point_3>("v:my_points").first;
  for(auto v : vertices(copy))
    pm[v] = copy.point(v);
  using VPM = decltype(pm);
  FR::Curve_network_result<Mesh, VPM> cres;
  FR::compute_curve_network(copy, cres, FR::Curve_network_options(), CGAL::parameters::vertex_point_map(pm));
  EXPECT_EQ(cres.network().number_of_curves(), plain.network().number_of_curves());
  EXPECT_EQ(cres.network().number_of_regions(), plain.network().number_of_regions());
  std::vector<std::size_t> a, b;
  for(std::size_t id : plain.network().curve_ids())
    a.push_back(plain.network().curve(id).vertices.size());
  for(std::size_t id : cres.network().curve_ids())
    b.push_back(cres.network().curve(id).vertices.size());
  EXPECT_EQ(a, b);
}

// A spiral on a strip as a remesher leaves it (§6.2.2, "Mesh artifacts can result
// in spiraling flowlines"): the helical grid of the flowline tests with every
// sixth column of quads cut into two triangles, so a quarter of its vertices are
// irregular (valence 5 or 3) and the opposite-edge chains between turns break at
// every triangle. Every flowline of the extraction still winds at most once
// (no edge (k, k+1) with (k+around, k+around+1) in the same flowline), and so
// does every flowline of the network.
TEST(ComputeCurveNetwork, SpiralOnAnIrregularStripIsSplitIntoTurns)
{
  const int around = 24, turns = 8;
  const Mesh grid = flowline_test::make_helical_grid(around, turns, 1.0).mesh;
  Mesh mesh;
  for(auto v : vertices(grid))
    mesh.add_vertex(grid.point(v));
  auto V = [](int k) { return Mesh::Vertex_index(static_cast<Mesh::size_type>(k)); };
  const int N = int(num_vertices(grid));
  std::size_t irregular = 0;
  for(int k = 0; k + around + 1 < N; ++k) {
    if(k % 6 == 0) {
      mesh.add_face(V(k), V(k + 1), V(k + 1 + around));
      mesh.add_face(V(k), V(k + 1 + around), V(k + around));
    } else {
      mesh.add_face(V(k), V(k + 1), V(k + 1 + around), V(k + around));
    }
  }
  for(auto v : vertices(mesh))
    irregular += !mesh.is_border(v) && mesh.degree(v) != 4 ? 1 : 0;
  ASSERT_GT(irregular, std::size_t(turns * around / 6));
  auto winds = [&](const std::vector<Mesh::Vertex_index>& vs) {
    std::set<std::pair<std::size_t, std::size_t>> es;
    for(std::size_t k = 0; k + 1 < vs.size(); ++k)
      es.insert(std::minmax(std::size_t(vs[k]), std::size_t(vs[k + 1])));
    for(const auto& e : es)
      if(e.second == e.first + 1 && es.count({e.first + std::size_t(around), e.second + std::size_t(around)}))
        return true;
    return false;
  };
  const FR::Mesh_context<Mesh> ctx(mesh);
  const auto fl = FR::extract_flowlines(ctx, std::vector<bool>(num_edges(mesh), false));
  EXPECT_GT(fl.statistics.initial_spiral_splits + fl.statistics.reliable_spiral_splits, 0u);
  std::size_t helix_edges = 0;
  for(const auto& f : fl.reliable_flowlines) {
    EXPECT_FALSE(winds(f.vertices)) << "a reliable flowline of " << f.vertices.size() << " vertices winds twice";
    for(std::size_t k = 0; k + 1 < f.vertices.size(); ++k)
      helix_edges += std::size_t(f.vertices[k + 1]) == std::size_t(f.vertices[k]) + 1 ||
                     std::size_t(f.vertices[k]) == std::size_t(f.vertices[k + 1]) + 1;
  }
  EXPECT_GE(helix_edges, std::size_t((turns - 1) * around)); // the helix is there, in pieces
  Result res;
  FR::compute_curve_network(mesh, res);
  for(std::size_t id : res.network().curve_ids())
    EXPECT_FALSE(winds(res.network().curve(id).vertices)) << "network curve " << id << " winds twice";
}

TEST(ComputeCurveNetwork, RejectsAnEmptyMesh)
{
  const Mesh empty;
  Result res;
  EXPECT_THROW(FR::compute_curve_network(empty, res), std::invalid_argument);
}

// §7.2.3 / Eq. 4.1: a swap is kept only when E_N of the whole network drops, so E_N
// (recomputed from scratch over every flowline after each phase) does not rise over
// the local optimisation; and the swaps really happen on some generated shapes.
TEST(ComputeCurveNetwork, SwapsNeverRaiseTheNetworkEnergy)
{
  std::size_t shapes_with_swaps = 0;
  const std::pair<const char*, double> shapes[] = {
      {"spheroid", 0.5}, {"vase", 0.5}, {"hyperboloid_band", 0.5}, {"torus", 0.75}}; // 0.5 is too coarse for the torus
  for(const auto& [name, scale] : shapes) {
    const auto shape = FR::shapes::make_shape(name, scale);
    FR::Curve_network_options op;
    op.optimizer.compute_energy = true;
    Result res;
    FR::compute_curve_network(shape.mesh, res, op);
    const auto& rep = res.optimizer_report();
    const auto* simp = rep.phase(FR::Pipeline_stage::SIMPLIFICATION);
    const auto* local = rep.phase(FR::Pipeline_stage::LOCAL_OPTIMIZATION);
    ASSERT_NE(simp, nullptr);
    ASSERT_NE(local, nullptr);
    if(debug())
      std::printf("%s: swaps %zu E_N %.3f -> %.3f\n", name, rep.swaps, simp->energy, local->energy);
    EXPECT_LE(local->energy, simp->energy + 1e-6) << name;
    if(rep.swaps > 0) {
      ++shapes_with_swaps;
      EXPECT_LT(local->energy, simp->energy) << name;
    } else {
      EXPECT_NEAR(local->energy, simp->energy, 1e-9) << name;
    }
    EXPECT_LT(max_error_from_network(res), op.d_max * 1.2) << name;
  }
  EXPECT_GE(shapes_with_swaps, 1u);
}

// Issue 10 part 5: a cap reached inside the one-call API shows up in the report and
// in the `optimizer` object flowrep writes to network.json, and the network still
// meets the constraint; with the default caps nothing is flagged.
TEST(ComputeCurveNetwork, OptimizerCapIsReportedAndWrittenToJson)
{
  const auto shape = FR::shapes::make_shape("spheroid", 0.5);
  auto phase_flag_in_json = [](const nlohmann::ordered_json& j, FR::Pipeline_stage p) {
    for(const auto& e : j.at("phases"))
      if(e.at("phase").get<std::string>() == FR::phase_json_name(p))
        return e.at("hit_cap").get<bool>();
    return false;
  };
  for(bool capped : {false, true}) {
    FR::Curve_network_options op;
    if(capped)
      op.optimizer.max_queue_pops_per_flowline = 1;
    Result res;
    FR::compute_curve_network(shape.mesh, res, op);
    const auto& rep = res.optimizer_report();
    const auto* simp = rep.phase(FR::Pipeline_stage::SIMPLIFICATION);
    ASSERT_NE(simp, nullptr);
    const auto j = FR::optimizer_report_to_json(rep);
    EXPECT_EQ(simp->hit_cap, capped);
    EXPECT_EQ(rep.hit_cap(), capped);
    EXPECT_EQ(j.at("hit_cap").get<bool>(), capped);
    EXPECT_EQ(phase_flag_in_json(j, FR::Pipeline_stage::SIMPLIFICATION), capped);
    EXPECT_EQ(j.at("phases").size(), rep.phases.size());
    EXPECT_EQ(j.at("dense_flowlines").get<std::size_t>(), rep.dense_flowlines);
    EXPECT_EQ(j.at("removals").get<std::size_t>(), rep.removals);
    EXPECT_FALSE(j.contains("seconds"));
    for(const auto& e : j.at("phases"))
      EXPECT_FALSE(e.contains("seconds") || e.contains("energy") || e.contains("max_region_error"));
    EXPECT_LT(max_error_from_network(res), op.d_max * (1.0 + op.optimizer.parallel_pair_tolerance));
  }
}

// Real curvature-aligned quad meshes made by others (data/README.md): the
// d_max promise of Eq. 4.1 is kept, and the only open flowlines shorter than
// 5 edges are ones whose removal would break it (design_decisions "No
// fragments"); no dangling flowline end, no valence-2 joint (design_decisions
// "Fragments grow to the next curve": spot's short flowlines end at its
// irregular vertices, where two of them met end to end at 4 valence-2 joints).
TEST(ComputeCurveNetwork, RealAlignedMeshesKeepDmaxWithoutFragments)
{
  for(const char* name : {"spot_quadrangulated", "oloid1024_quad"}) {
    Mesh mesh;
    ASSERT_TRUE(FR::read_mesh(std::string(FLOWREP_DATA_DIR) + "/real/" + name + ".obj", mesh).ok()) << name;
    const FR::Curve_network_options op; // defaults: spot, smooth everywhere, gets no trim
    const bool spot = std::string(name) == "spot_quadrangulated";
    Result res;
    FR::compute_curve_network(mesh, res, op);
    if(spot) {
      EXPECT_TRUE(res.trim_curves().empty()) << name;
    }
    EXPECT_TRUE(res.optimizer_report().regions_above_threshold.empty()) << name;
    EXPECT_LT(res.max_region_error(), op.d_max) << name;
    EXPECT_LT(max_error_from_network(res), op.d_max) << name;
    const auto jcs = junction_counts(res.network());
    const auto count = [&](FR::Junction_type t) { return jcs.count(t) ? jcs.at(t) : std::size_t(0); };
    EXPECT_EQ(count(FR::Junction_type::VALENCE2), 0u) << name;
    std::size_t flowlines = 0, fragments = 0;
    for(std::size_t id : res.network().curve_ids()) {
      const auto& c = res.network().curve(id);
      if(c.kind != FR::Curve_kind::FLOWLINE)
        continue;
      ++flowlines;
      // no flowline end dangles: each open end meets another curve
      if(!c.closed) {
        for(auto v : {c.vertices.front(), c.vertices.back()}) {
          EXPECT_GE(res.network().network_valence(v), 2u) << name << " flowline " << id;
        }
      }
      if(c.closed || c.number_of_edges() >= op.optimizer.min_flowline_edges)
        continue;
      ++fragments;
      auto without = res.network();
      without.remove_curve(id);
      EXPECT_GE(max_error_of_network(res, without), op.d_max) << name << ": fragment " << id << " is not needed";
    }
    if(spot) { // the oloid's two creases alone keep its one region below d_max: no flowline there
      EXPECT_GT(flowlines, 0u);
      EXPECT_EQ(fragments, 0u); // spot's flowlines run through its irregular vertices
    }
  }
}

// No network flowline runs beside itself (two of its edges, more than two steps
// apart, on opposite sides of one quad: a spiral past its full turn, §6.2.2). The
// extraction cuts spirals where they complete a turn; the clean-up's extensions of
// flowline ends must not wind them up again (doc/design_decisions.md, "Extensions do
// not wind spirals up"). QuadriFlow's rounded box, remeshed as `flowrep` does, had a
// loop of 26 vertices extended into 100, its first four edges beside its last four.
TEST(ComputeCurveNetwork, ExtensionsDoNotWindSpiralsUp)
{
  Mesh input, mesh;
  ASSERT_TRUE(FR::read_mesh(std::string(FLOWREP_DATA_DIR) + "/real/rounded_box_quadriflow.obj", input).ok());
  FR::Input_preparation_options prep_options;
  prep_options.remesh = FR::Remesh_policy::ALWAYS; // what --remesh auto does after the first network
  const FR::Input_preparation_result prep = FR::prepare_input(input, mesh, prep_options);
  ASSERT_TRUE(prep.ok() && prep.remeshed) << prep.message;
  Result res;
  FR::compute_curve_network(mesh, res);
  std::size_t flowlines = 0;
  for(std::size_t id : res.network().curve_ids()) {
    const auto& c = res.network().curve(id);
    if(c.kind != FR::Curve_kind::FLOWLINE)
      continue;
    ++flowlines;
    EXPECT_FALSE(runs_beside_itself(mesh, c.vertices)) << "flowline " << id << " of " << c.vertices.size()
                                            << " vertices runs beside itself";
  }
  EXPECT_GE(flowlines, 5u); // the box's loops are there
  EXPECT_LT(res.max_region_error(), 20.0);
}

// The remeshed decimated spheroid has its meridians shifted in azimuth at each pole;
// the clean-up's valence-2 joins wound the turns of such a meridian (§6.2.2) into one
// curve 2.4 meridians long, which left 2 curves where the aligned spheroid has 4
// (before the change: 2). A join
// that completes a turn is refused now (doc/design_decisions.md, "Joins do not wind
// spirals up"): the invariance target (curves within +-1 of the aligned mesh's, every
// region below d_max) holds.
TEST(ComputeCurveNetwork, JoinsDoNotWindSpiralsUp)
{
  Mesh input, mesh, aligned;
  FR::Mesh_read_options triangles;
  triangles.require_quads = false; // the remesh makes the quads, as with `flowrep --remesh auto`
  ASSERT_TRUE(FR::read_mesh(std::string(FLOWREP_DATA_DIR) + "/real/spheroid_decimated.obj", input, triangles).ok());
  ASSERT_TRUE(FR::read_mesh(std::string(FLOWREP_DATA_DIR) + "/spheroid.obj", aligned).ok());
  const FR::Input_preparation_result prep = FR::prepare_input(input, mesh, FR::Input_preparation_options());
  ASSERT_TRUE(prep.ok() && prep.remeshed) << prep.message; // triangles: --remesh auto remeshes
  Result res, ref;
  FR::compute_curve_network(mesh, res);
  FR::compute_curve_network(aligned, ref);
  const long found = long(res.network().number_of_curves()), wanted = long(ref.network().number_of_curves());
  EXPECT_LE(std::abs(found - wanted), 1) << found << " curves, the aligned spheroid " << wanted; // the invariance target
  EXPECT_LT(res.max_region_error(), 20.0);
}

// The remesh of the decimated rounded box winds the grid lines around two of its axes
// into helices (dislocations on its flat faces), which §6.2.2 cuts into turns. A turn
// whose two ends dangle at the ends of the mesh edge it steps across is closed through
// that edge instead of shortened (doc/design_decisions.md, "Spiral turns closed across
// their seam"); shortening opened a gap in the cycle, and a curve stayed only to carry
// the seam (8 curves for the aligned box's 6). The invariance target holds.
TEST(ComputeCurveNetwork, SpiralTurnsAreClosedAcrossTheirSeam)
{
  Mesh input, mesh, aligned;
  FR::Mesh_read_options triangles;
  triangles.require_quads = false;
  ASSERT_TRUE(FR::read_mesh(std::string(FLOWREP_DATA_DIR) + "/real/rounded_box_decimated.obj", input, triangles).ok());
  ASSERT_TRUE(FR::read_mesh(std::string(FLOWREP_DATA_DIR) + "/rounded_box.obj", aligned).ok());
  const FR::Input_preparation_result prep = FR::prepare_input(input, mesh, FR::Input_preparation_options());
  ASSERT_TRUE(prep.ok() && prep.remeshed) << prep.message;
  Result res, ref;
  FR::compute_curve_network(mesh, res);
  FR::compute_curve_network(aligned, ref);
  const long found = long(res.network().number_of_curves()), wanted = long(ref.network().number_of_curves());
  EXPECT_LE(std::abs(found - wanted), 1) << found << " curves, the aligned rounded box " << wanted;
  EXPECT_LT(res.max_region_error(), 20.0);
}

// The remesh of the isotropic beveled crease: its caps are flat, but the jet fits of the
// cap vertices beside the bevel's 22.5-degree side ring straddle it, and their pull made
// the cap's rows polar for three to four rows inside the rim, with some forty
// dislocations where the rings shrink; too few reliable flowlines ran from trim to trim
// across the top cap (37.8 % of its interior unpredicted), its d_c was the planarity
// fallback of §5.1 (22.6 degrees, the bevel's first row in the cap) and two flowlines
// crossed it: 4 curves for the aligned mesh's 2. Beside a curvature the lattice cannot
// follow, a vertex whose faces are coplanar keeps no pull (doc/design_decisions.md, "No
// curvature pull where the one-ring is flat"): the trims alone describe it, as on the
// aligned mesh.
TEST(ComputeCurveNetwork, FlatCapsBesideABevelKeepNoCurvaturePull)
{
  Mesh input, aligned;
  FR::Mesh_read_options triangles;
  triangles.require_quads = false;
  ASSERT_TRUE(FR::read_mesh(std::string(FLOWREP_DATA_DIR) + "/real/beveled_crease_isotropic.obj", input, triangles).ok());
  ASSERT_TRUE(FR::read_mesh(std::string(FLOWREP_DATA_DIR) + "/beveled_crease.obj", aligned).ok());
  Result ref;
  FR::compute_curve_network(aligned, ref);
  const long wanted = long(ref.network().number_of_curves());
  FR::Input_preparation_options options;
  options.remeshing.flat_one_ring_release = true; // the default; false gives 4 curves
  Mesh mesh;
  const FR::Input_preparation_result prep = FR::prepare_input(input, mesh, options);
  ASSERT_TRUE(prep.ok() && prep.remeshed) << prep.message; // triangles: --remesh auto remeshes
  Result res;
  FR::compute_curve_network(mesh, res);
  const long found = long(res.network().number_of_curves());
  EXPECT_LE(std::abs(found - wanted), 1) << found << " curves, the aligned beveled crease " << wanted; // 4 when off
  EXPECT_LT(res.max_region_error(), 20.0);
}

// With the flat one-ring release on, a crease vertex seeds no release: its jet fit
// straddles the crease (κ ℓ >= 0.4 on QuadriFlow's oloid, whose surface has κ ℓ ≈ 0.03
// beside it), and seeding there cut the pull of the curved flanks within four rings of
// both creases to a fifth (their one-ring turns by 0.9 degrees for the smoothed tensor's
// 5), the flowlines bent along the creases and met them at valence-2 joints
// (doc/design_decisions.md, "No curvature pull where the one-ring is flat").
TEST(ComputeCurveNetwork, CreaseVerticesSeedNoPullRelease)
{
  Mesh input, mesh;
  ASSERT_TRUE(FR::read_mesh(std::string(FLOWREP_DATA_DIR) + "/real/oloid_quadriflow.obj", input).ok());
  FR::Input_preparation_options options;
  options.remeshing.flat_one_ring_release = true; // the default
  const FR::Input_preparation_result prep = FR::prepare_input(input, mesh, options);
  ASSERT_TRUE(prep.ok() && prep.remeshed) << prep.message; // QuadriFlow's 22-degree edges: remeshed
  Result res;
  FR::compute_curve_network(mesh, res);
  EXPECT_EQ(res.trim_curves().size(), 2u);
  const auto jcs = junction_counts(res.network());
  EXPECT_EQ(jcs.count(FR::Junction_type::VALENCE2) ? jcs.at(FR::Junction_type::VALENCE2) : 0u, 0u); // 2 with crease seeds
}

// The remesh of QuadriFlow's spot (as `flowrep --remesh auto` makes it) has a line that
// §6.2.2 cuts into two turns at a valence-4 vertex; the crossing flowline there goes in the
// simplification, the two turns do not join (the join would wind the spiral up again) and
// shortening either breaks d_max, so the turns met at a valence-2 joint. The final
// shortening moves their common end to the nearest crossing along them (doc/
// design_decisions.md, "Spiral splits slide to a crossing"): no valence-2 joint, no
// flowline beside itself, and the regions' d_c as they were (the same network edges).
// With the flat one-ring release (the default) the remesh has two such joints (one
// without it).
TEST(ComputeCurveNetwork, SpiralSplitsSlideToACrossing)
{
  Mesh input, mesh;
  ASSERT_TRUE(FR::read_mesh(std::string(FLOWREP_DATA_DIR) + "/real/spot_quadriflow.obj", input).ok());
  FR::Input_preparation_options prep_options;
  prep_options.remesh = FR::Remesh_policy::ALWAYS; // what --remesh auto does with its 18-degree edges
  const FR::Input_preparation_result prep = FR::prepare_input(input, mesh, prep_options);
  ASSERT_TRUE(prep.ok() && prep.remeshed) << prep.message;
  Result slid, kept;
  FR::compute_curve_network(mesh, slid);
  FR::Curve_network_options no_slide;
  no_slide.optimizer.slide_spiral_joints = false;
  FR::compute_curve_network(mesh, kept, no_slide);
  EXPECT_EQ(FR::summarize_network_topology(kept.network()).junctions.valence2, 2u); // the joints the slide removes
  EXPECT_EQ(FR::summarize_network_topology(slid.network()).junctions.valence2, 0u);
  for(std::size_t id : slid.network().curve_ids())
    EXPECT_FALSE(runs_beside_itself(mesh, slid.network().curve(id).vertices)) << "flowline " << id;
  EXPECT_LE(slid.network().number_of_curves(), kept.network().number_of_curves());
  EXPECT_LE(slid.max_region_error(), kept.max_region_error() + 1e-9);
}

// §6.2.2 calls a flowline a spiral where "one edge is directly or indirectly parallel to
// another edge". On the remesh of QuadriFlow's spot with the flat one-ring release, a
// reliable flowline of 76 edges loops round a triangle and crosses itself at a valence-4
// vertex, its edges 37 and 69 on opposite sides of one quad, running the other way; the
// split took only returns in the chain's direction and kept it whole, and it stayed in the
// network beside itself. Directly parallel edges (one quad apart) are a completed turn in
// either direction (doc/design_decisions.md, "Flowline extraction", **Spirals**): no
// reliable flowline and no network flowline runs beside itself.
TEST(ComputeCurveNetwork, FlowlinesLoopingBackBesideThemselvesAreSplit)
{
  Mesh input, mesh;
  ASSERT_TRUE(FR::read_mesh(std::string(FLOWREP_DATA_DIR) + "/real/spot_quadriflow.obj", input).ok());
  FR::Input_preparation_options prep_options;
  prep_options.remesh = FR::Remesh_policy::ALWAYS; // what --remesh auto does with its 18-degree edges
  prep_options.remeshing.flat_one_ring_release = true; // the default
  const FR::Input_preparation_result prep = FR::prepare_input(input, mesh, prep_options);
  ASSERT_TRUE(prep.ok() && prep.remeshed) << prep.message;
  Result res;
  FR::compute_curve_network(mesh, res);
  ASSERT_GT(res.flowlines().reliable_flowlines.size(), 100u);
  for(const auto& f : res.flowlines().reliable_flowlines)
    EXPECT_FALSE(runs_beside_itself(mesh, f.vertices)) << "a reliable flowline of " << f.vertices.size() << " vertices";
  for(std::size_t id : res.network().curve_ids())
    EXPECT_FALSE(runs_beside_itself(mesh, res.network().curve(id).vertices)) << "flowline " << id;
}

// ---------------------------------------------------------------- d_max hierarchy
namespace {

using Hierarchy = FR::Curve_network_hierarchy<Mesh>;

// The guarantees of Curve_network_hierarchy on one mesh (doc/design_decisions.md,
// "d_max hierarchy"); returns the number of curves removed between the levels.
std::size_t check_hierarchy(const Mesh& mesh, const std::vector<double>& levels, const std::string& label)
{
  Hierarchy h;
  FR::compute_curve_network_hierarchy(mesh, h, levels);
  EXPECT_EQ(h.number_of_levels(), levels.size()) << label;
  EXPECT_EQ(h.d_max_levels(), levels) << label;
  std::size_t removed = 0;
  for(std::size_t k = 0; k < h.number_of_levels(); ++k) {
    const auto& net = h.network(k);
    // nesting: every curve of level k is one of level k-1, same kind, closedness and edge path
    if(k > 0) {
      const auto& finer = h.network(k - 1);
      EXPECT_LE(net.number_of_curves(), finer.number_of_curves()) << label << " level " << k;
      removed += finer.number_of_curves() - net.number_of_curves();
      for(std::size_t id : net.curve_ids()) {
        EXPECT_TRUE(finer.has_curve(id)) << label << ": curve " << id << " of level " << k << " not in level " << k - 1;
        if(!finer.has_curve(id))
          continue;
        EXPECT_EQ(net.curve(id).kind, finer.curve(id).kind) << label << " curve " << id;
        EXPECT_EQ(net.curve(id).closed, finer.curve(id).closed) << label << " curve " << id;
        EXPECT_TRUE(net.curve(id).vertices == finer.curve(id).vertices)
            << label << ": curve " << id << " changes its edge path from level " << k - 1 << " to " << k;
      }
      // trim curves are in every level
      EXPECT_EQ(count_kind(net, FR::Curve_kind::TRIM), count_kind(finer, FR::Curve_kind::TRIM)) << label;
    }
    // every region below this level's d_max, measured afresh; regions the optimizer could
    // not describe are listed in the level's report (as a single run lists them)
    EXPECT_EQ(h.region_errors(k).size(), net.number_of_regions()) << label;
    const auto& notes = h.report(k).regions_above_threshold;
    std::size_t above = 0;
    for(const FR::Region_error& re : h.region_errors(k))
      above += re.error_deg < h.d_max(k) ? 0 : 1;
    EXPECT_EQ(above, notes.size()) << label << " level " << k;
    const double fresh = max_error_of_network(h.finest(), net);
    if(notes.empty()) {
      EXPECT_LT(fresh, h.d_max(k)) << label << " level " << k;
    }
    EXPECT_LE(fresh, h.max_region_error(k) + 1e-9) << label << " level " << k;
    if(debug())
      std::printf("%s level %g: %zu curves, %zu regions, max d_c %.2f, %.3f s\n", label.c_str(), h.d_max(k),
                  net.number_of_curves(), net.number_of_regions(), fresh, h.level(k).seconds);
  }
  // importance: the coarsest level that keeps the curve; the curve is in every finer one
  for(std::size_t id : h.network(0).curve_ids()) {
    const double imp = h.importance_deg(id);
    std::size_t last = 0;
    for(std::size_t k = 0; k < h.number_of_levels(); ++k)
      if(h.network(k).has_curve(id))
        last = k;
    EXPECT_EQ(imp, h.d_max(last)) << label << " curve " << id;
    for(std::size_t k = 0; k <= last; ++k)
      EXPECT_TRUE(h.network(k).has_curve(id)) << label << " curve " << id << " level " << k;
    if(h.network(0).curve(id).kind == FR::Curve_kind::TRIM) {
      EXPECT_EQ(imp, levels.back()) << label << " trim " << id;
    }
  }
  // network_at(d): the level of the largest d_max <= d, the same object (nothing recomputed)
  for(std::size_t k = 0; k < h.number_of_levels(); ++k) {
    EXPECT_EQ(h.level_at(h.d_max(k)), k) << label;
    EXPECT_EQ(&h.network_at(h.d_max(k)), &h.network(k)) << label;
    const double next = k + 1 < h.number_of_levels() ? h.d_max(k + 1) : 89.0;
    EXPECT_EQ(h.level_at(0.5 * (h.d_max(k) + next)), k) << label;
  }
  EXPECT_THROW(h.network_at(0.5 * levels.front()), std::out_of_range) << label;
  // the finest level is the finest() result's network
  EXPECT_EQ(h.finest().network().curve_ids(), h.network(0).curve_ids()) << label;
  EXPECT_EQ(h.finest().d_max(), levels.front()) << label;
  return removed;
}

} // namespace

// Nesting, d_c below each level's d_max, importance and network_at() on every bundled mesh of
// data/; the coarser levels do remove curves (on the beveled crease, the rounded box, the
// torus, the vase and the spheroid).
TEST(CurveNetworkHierarchy, GuaranteesOnEveryBundledMesh)
{
  std::size_t meshes_with_removals = 0;
  for(const char* name : {"beveled_crease", "capped_cylinder", "cylinder_band", "hyperboloid_band", "rounded_box",
                          "spheroid", "torus", "vase"}) {
    Mesh mesh;
    ASSERT_TRUE(FR::read_mesh(std::string(FLOWREP_DATA_DIR) + "/" + name + ".obj", mesh).ok()) << name;
    const std::size_t removed = check_hierarchy(mesh, FR::default_d_max_levels(), name);
    check_hierarchy(mesh, {5.0, 12.5, 40.0}, std::string(name) + " (5, 12.5, 40)");
    meshes_with_removals += removed > 0 ? 1 : 0;
  }
  EXPECT_GE(meshes_with_removals, 4u);
}

// The anchor level (the level of options.d_max, else the coarsest) is exactly the single run
// at its d_max, whether it is the finest, a middle or the coarsest level; a one-level
// hierarchy is the single run.
TEST(CurveNetworkHierarchy, AnchorLevelIsTheSingleRun)
{
  const auto shape = FR::shapes::make_shape("vase", 0.75);
  struct Case
  {
    std::vector<double> levels;
    double d_max;          // options.d_max
    std::size_t anchor;    // the level that must equal the single run
  };
  for(const Case& c : std::vector<Case>{{{10.0, 30.0}, 10.0, 0}, {{10.0, 20.0, 30.0}, 20.0, 1},
                                        {{10.0, 30.0}, 25.0, 1}, {{20.0}, 20.0, 0}}) {
    const double d = c.levels[c.anchor];
    FR::Curve_network_options op;
    op.d_max = d;
    Result single;
    FR::compute_curve_network(shape.mesh, single, op);
    Hierarchy h;
    op.d_max = c.d_max;
    FR::compute_curve_network_hierarchy(shape.mesh, h, c.levels, op);
    ASSERT_EQ(h.anchor_level(), c.anchor) << d;
    const auto& net = h.network(c.anchor);
    ASSERT_EQ(single.network().curve_ids(), net.curve_ids()) << d;
    for(std::size_t id : single.network().curve_ids())
      EXPECT_TRUE(single.network().curve(id).vertices == net.curve(id).vertices) << d << " curve " << id;
    EXPECT_EQ(single.region_errors().size(), h.region_errors(c.anchor).size()) << d;
  }
}

TEST(CurveNetworkHierarchy, RejectsBadLevelLists)
{
  const auto shape = FR::shapes::make_shape("torus", 0.75);
  Hierarchy h;
  for(const std::vector<double>& bad : std::vector<std::vector<double>>{
          {}, {-5.0}, {0.0, 10.0}, {10.0, 90.0}, {20.0, 10.0}, {10.0, 10.0}, {std::nan("")}}) {
    EXPECT_FALSE(FR::check_d_max_levels(bad).empty());
    EXPECT_THROW(FR::compute_curve_network_hierarchy(shape.mesh, h, bad), std::invalid_argument);
  }
  EXPECT_TRUE(FR::check_d_max_levels({10.0, 15.0, 20.0, 30.0}).empty());
}
