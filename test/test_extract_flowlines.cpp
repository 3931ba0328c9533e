// SPDX-License-Identifier: GPL-3.0-or-later
// Flowline extraction (thesis chapter 6): strands, flowlines, spirals, loops.
#include <CGAL/FlowRep/extract_flowlines.h>
#include <CGAL/FlowRep/IO/write_flowlines.h>
#include <CGAL/FlowRep/Mesh_context.h>
#include <flowrep_shapes/generate_shapes.h>

#include <flowrep_shapes/test_shapes.h>

#include <CGAL/Polyhedron_3.h>
#include <CGAL/Polyhedron_items_with_id_3.h>
#include <CGAL/boost/graph/copy_face_graph.h>
#include <CGAL/boost/graph/graph_traits_Polyhedron_3.h>
#include <CGAL/boost/graph/properties_Polyhedron_3.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <set>
#include <sstream>
#include <string>
#include <vector>

namespace FR = CGAL::FlowRep;
using namespace flowline_test;
using Result = FR::Flowline_extraction_result<Mesh>;
using Line = FR::Flowline<Mesh>;

namespace {

const double pi = std::acos(-1.0);

std::vector<std::size_t> ids(const Line& f)
{
  std::vector<std::size_t> r;
  for(auto v : f.vertices)
    r.push_back(id(v));
  return r;
}

// Vertex-index pairs of the edges of a flowline, in order.
std::vector<std::pair<std::size_t, std::size_t>> edge_keys(const Line& f)
{
  const auto v = ids(f);
  std::vector<std::pair<std::size_t, std::size_t>> r;
  for(std::size_t k = 0; k + 1 < v.size(); ++k)
    r.push_back(key(v[k], v[k + 1]));
  if(f.closed && v.size() > 1)
    r.push_back(key(v.back(), v.front()));
  return r;
}

// Checks the output invariants every run must satisfy: consecutive vertices
// share a mesh edge, closed paths do not repeat their first vertex, every
// non-trim edge is in exactly one flowline of each list, no trim edge is used,
// and the per-edge strand labels agree with the flowline strands.
void check_partition(const Mesh& mesh, const std::vector<bool>& trim, const std::vector<Line>& lines,
                     const std::vector<std::size_t>& strand_of_edge, bool border_is_trim = true)
{
  std::vector<int> count(num_edges(mesh), 0);
  for(const Line& f : lines) {
    ASSERT_GE(f.vertices.size(), 2u);
    if(f.closed) {
      EXPECT_NE(f.vertices.front(), f.vertices.back());
    }
    const std::size_t n = f.vertices.size();
    for(std::size_t k = 0; k < f.number_of_edges(); ++k) {
      const auto h = mesh.halfedge(f.vertices[k], f.vertices[(k + 1) % n]);
      ASSERT_TRUE(h.is_valid()) << "consecutive flowline vertices must share an edge";
      const std::size_t e = std::size_t(mesh.edge(h));
      ++count[e];
      EXPECT_EQ(strand_of_edge[e], f.strand);
    }
  }
  for(auto e : edges(mesh)) {
    const std::size_t i = std::size_t(e);
    const bool is_trim = trim[i] || (border_is_trim && mesh.is_border(e));
    EXPECT_EQ(count[i], is_trim ? 0 : 1) << "edge " << i;
    if(is_trim) {
      EXPECT_EQ(strand_of_edge[i], Result::npos);
    }
  }
}

// Largest turn between consecutive edges of a flowline, in the tangent plane
// (and in 3D), skipping the vertices in `skip`.
std::pair<double, double> max_turn(const FR::Mesh_context<Mesh>& ctx, const Line& f, const std::set<std::size_t>& skip)
{
  const std::size_t n = f.vertices.size();
  double worst_plane = 0, worst_3d = 0;
  for(std::size_t k = 0; k < n; ++k) {
    if(!f.closed && (k == 0 || k + 1 == n))
      continue;
    const auto v = f.vertices[k];
    if(skip.count(id(v)))
      continue;
    const auto p = ctx.point(v);
    const auto a = ctx.point(f.vertices[(k + n - 1) % n]);
    const auto b = ctx.point(f.vertices[(k + 1) % n]);
    auto din = p - a, dout = b - p;
    const auto nn = ctx.vertex_normal(v);
    auto angle = [](const Mesh::Point::R::Vector_3& x, const Mesh::Point::R::Vector_3& y) {
      const double c = x * y / std::sqrt(x.squared_length() * y.squared_length());
      return std::acos(std::max(-1.0, std::min(1.0, c))) * 180 / pi;
    };
    worst_3d = std::max(worst_3d, angle(din, dout));
    din = din - (din * nn) * nn;
    dout = dout - (dout * nn) * nn;
    worst_plane = std::max(worst_plane, angle(din, dout));
  }
  return {worst_plane, worst_3d};
}

double mean_edges(const std::vector<Line>& lines)
{
  double s = 0;
  for(const Line& f : lines)
    s += double(f.number_of_edges());
  return lines.empty() ? 0 : s / double(lines.size());
}

} // namespace

// ---------------------------------------------------------------- clean torus

class CleanTorus : public ::testing::TestWithParam<std::pair<int, int>> {};

TEST_P(CleanTorus, MeridiansAndParallelsAreExactlyTheLoops)
{
  const auto [n, m] = GetParam();
  FR::shapes::Torus_parameters tp;
  tp.meridians = n;
  tp.parallels = m;
  const Mesh mesh = FR::shapes::make_torus(tp);
  const FR::Mesh_context<Mesh> ctx(mesh);
  const std::vector<bool> trim(num_edges(mesh), false);
  const Result r = FR::extract_flowlines(ctx, trim);

  // meridian edge: both ends in the same column i (vertex index = j + i m)
  auto is_meridian = [&](std::pair<std::size_t, std::size_t> e) { return e.first / m == e.second / m; };
  for(const auto* lines : {&r.initial_flowlines, &r.reliable_flowlines}) {
    int meridians = 0, parallels = 0;
    for(const Line& f : *lines) {
      EXPECT_TRUE(f.closed);
      const auto ek = edge_keys(f);
      const auto mer = std::count_if(ek.begin(), ek.end(), is_meridian);
      EXPECT_TRUE(mer == 0 || std::size_t(mer) == ek.size()) << "a flowline mixes the two families";
      if(std::size_t(mer) == ek.size()) {
        ++meridians;
        EXPECT_EQ(ek.size(), std::size_t(m));
      } else {
        ++parallels;
        EXPECT_EQ(ek.size(), std::size_t(n));
      }
    }
    EXPECT_EQ(meridians, n);
    EXPECT_EQ(parallels, m);
    EXPECT_EQ(lines->size(), std::size_t(n + m));
  }
  check_partition(mesh, trim, r.initial_flowlines, r.initial_strand_of_edge);
  check_partition(mesh, trim, r.reliable_flowlines, r.reliable_strand_of_edge);

  // Strand families never mix: no strand holds a meridian and a parallel edge.
  for(const auto* labels : {&r.initial_strand_of_edge, &r.reliable_strand_of_edge}) {
    std::map<std::size_t, std::set<bool>> families;
    for(auto e : edges(mesh)) {
      const auto h = mesh.halfedge(e);
      families[(*labels)[std::size_t(e)]].insert(is_meridian(key(id(mesh.source(h)), id(mesh.target(h)))));
    }
    for(const auto& [s, fam] : families)
      EXPECT_EQ(fam.size(), 1u) << "strand " << s << " mixes meridian and parallel edges";
  }
  EXPECT_EQ(r.statistics.edge_graph_nodes, num_edges(mesh));
  EXPECT_GT(r.statistics.initial_objective, 0);
}

INSTANTIATE_TEST_SUITE_P(Grids, CleanTorus,
                         ::testing::Values(std::make_pair(24, 12), std::make_pair(17, 9), std::make_pair(48, 16)));

// ---------------------------------------------------------------- perturbed torus

namespace {

// Share of the clean loops recovered by single flowlines: a
// flowline recovers a loop if >= 95 % of its edges lie on the loop's edges
// or their replacements (the two halves of a grid edge split by an inserted
// vertex) and it covers >= 95 % of the loop's edges.
double recovered_share(const Perturbed_torus& t, const std::vector<Line>& lines, int* recovered_count = nullptr)
{
  // flowline edges, and for every edge key the flowline holding it
  std::map<std::pair<std::size_t, std::size_t>, std::size_t> line_of_edge;
  std::vector<std::vector<std::pair<std::size_t, std::size_t>>> line_edges;
  for(std::size_t i = 0; i < lines.size(); ++i) {
    line_edges.push_back(edge_keys(lines[i]));
    for(const auto& e : line_edges.back())
      line_of_edge[e] = i;
  }
  int recovered = 0;
  for(const auto& loop : t.loops) {
    std::set<std::pair<std::size_t, std::size_t>> on_loop;
    std::vector<std::vector<std::pair<std::size_t, std::size_t>>> pieces; // per loop edge: its current edges
    for(std::size_t k = 0; k < loop.size(); ++k) {
      const auto e = key(loop[k], loop[(k + 1) % loop.size()]);
      const auto it = t.replaced.find(e);
      if(it == t.replaced.end())
        pieces.push_back({e});
      else
        pieces.push_back({key(e.first, it->second), key(it->second, e.second)});
      on_loop.insert(pieces.back().begin(), pieces.back().end());
    }
    // candidate flowlines: those holding an edge of the loop
    std::set<std::size_t> candidates;
    for(const auto& p : pieces)
      for(const auto& e : p)
        if(line_of_edge.count(e))
          candidates.insert(line_of_edge[e]);
    bool ok = false;
    for(std::size_t c : candidates) {
      const auto& le = line_edges[c];
      const std::size_t inside = std::size_t(std::count_if(le.begin(), le.end(), [&](const auto& e) { return on_loop.count(e) > 0; }));
      const std::set<std::pair<std::size_t, std::size_t>> mine(le.begin(), le.end());
      std::size_t covered = 0;
      for(const auto& p : pieces)
        if(std::all_of(p.begin(), p.end(), [&](const auto& e) { return mine.count(e) > 0; }))
          ++covered;
      if(double(inside) >= 0.95 * double(le.size()) && double(covered) >= 0.95 * double(pieces.size()))
        ok = true;
    }
    recovered += ok ? 1 : 0;
  }
  if(recovered_count)
    *recovered_count = recovered;
  return double(recovered) / double(t.loops.size());
}

} // namespace

// The perturbed torus of the issue, from the shape generator: 5 % tangential
// jitter, 10 % of the quads split into triangles, 1 % of the vertices made
// singular (edge rotations: each adds two valence-3 and two valence-5
// vertices and removes one loop edge, so that loop can be recovered only up
// to that edge). The clean loops are the vertex sequences of the unperturbed
// grid (the perturbation keeps the vertex indices).
Perturbed_torus generated_perturbed_torus(int n, int m, unsigned seed)
{
  Perturbed_torus t = make_perturbed_torus(n, m, 0, 0, 0, seed); // clean grid: its loops
  FR::shapes::Torus_parameters tp;
  tp.meridians = n;
  tp.parallels = m;
  FR::shapes::Generated_shape shape = FR::shapes::internal::torus_shape(tp);
  FR::shapes::Perturbation pert;
  pert.seed = seed;
  pert.jitter = 0.05;
  pert.triangle_fraction = 0.10;
  pert.singular_pairs = int(std::lround(0.01 * n * m / 4.0));
  FR::shapes::perturb(shape, pert);
  t.mesh = shape.mesh;
  t.singular_inserted = std::size_t(4 * pert.singular_pairs);
  t.triangle_splits = std::size_t(std::count_if(faces(t.mesh).begin(), faces(t.mesh).end(),
                                                [&](Mesh::Face_index f) { return t.mesh.degree(f) == 3; }) / 2);
  return t;
}

struct Perturbed_case
{
  bool generator; // true: generate_shapes.h perturbation; false: test_shapes.h (edge-midpoint insertions, n-gons)
  unsigned seed;
};

class PerturbedTorus : public ::testing::TestWithParam<Perturbed_case> {};

TEST_P(PerturbedTorus, LoopsAreRecoveredAndTwoStagesBeatOne)
{
  const auto [generator, seed] = GetParam();
  const Perturbed_torus t =
      generator ? generated_perturbed_torus(80, 24, seed) : make_perturbed_torus(60, 20, 0.05, 0.10, 0.01, seed);
  ASSERT_GE(t.singular_inserted, generator ? 16u : 10u);
  ASSERT_GE(t.triangle_splits, generator ? 180u : 90u);
  const FR::Mesh_context<Mesh> ctx(t.mesh);
  const std::vector<bool> trim(num_edges(t.mesh), false);
  const Result r = FR::extract_flowlines(ctx, trim);
  check_partition(t.mesh, trim, r.initial_flowlines, r.initial_strand_of_edge);
  check_partition(t.mesh, trim, r.reliable_flowlines, r.reliable_strand_of_edge);

  int rec_initial = 0, rec_reliable = 0;
  const double share_initial = recovered_share(t, r.initial_flowlines, &rec_initial);
  const double share = recovered_share(t, r.reliable_flowlines, &rec_reliable);
  EXPECT_GE(share, 0.90) << rec_reliable << " of " << t.loops.size() << " loops recovered";
  EXPECT_GT(share, share_initial);

  // No flowline turns by more than 45° between consecutive edges (no trims here).
  double worst_plane = 0, worst_3d = 0;
  for(const auto* lines : {&r.initial_flowlines, &r.reliable_flowlines})
    for(const Line& f : *lines) {
      const auto [p, q] = max_turn(ctx, f, {});
      worst_plane = std::max(worst_plane, p);
      worst_3d = std::max(worst_3d, q);
    }
  EXPECT_LE(worst_plane, 45.0);
  EXPECT_LE(worst_3d, 45.0);

  // Two stages beat one (§6.2, Fig. 4.6): reliable flowlines are longer on average.
  const double mi = mean_edges(r.initial_flowlines), mr = mean_edges(r.reliable_flowlines);
  EXPECT_GT(mr, mi);
  EXPECT_DOUBLE_EQ(mi, r.statistics.mean_initial_edges);
  EXPECT_DOUBLE_EQ(mr, r.statistics.mean_reliable_edges);
  std::cout << "[ perturbed torus, " << (generator ? "generate_shapes" : "midpoint insertions") << ", seed " << seed
            << " ] initial flowlines " << r.initial_flowlines.size() << " (mean " << mi << " edges, " << rec_initial
            << " loops recovered), reliable " << r.reliable_flowlines.size() << " (mean " << mr << " edges, "
            << rec_reliable << " of " << t.loops.size() << " loops recovered); strands "
            << r.statistics.initial_strands << " -> " << r.statistics.reliable_strands << "; max turn " << worst_plane
            << " deg (tangent plane), " << worst_3d << " deg (3D)\n";
  RecordProperty("mean_initial_edges", std::to_string(mi));
  RecordProperty("mean_reliable_edges", std::to_string(mr));
}

INSTANTIATE_TEST_SUITE_P(Seeds, PerturbedTorus,
                         ::testing::Values(Perturbed_case{true, 1u}, Perturbed_case{true, 2u}, Perturbed_case{true, 3u},
                                           Perturbed_case{false, 1u}, Perturbed_case{false, 2u}));

// ---------------------------------------------------------------- capped cylinder

namespace {

// Every ruling of the side lies in one reliable flowline (which may continue
// onto the caps); every interior horizontal loop is a closed reliable
// flowline of exactly its edges; no turn above 45° except at trim vertices.
void check_capped_cylinder(const Mesh& mesh, const std::vector<bool>& trim,
                           const std::vector<std::vector<std::size_t>>& rulings,
                           const std::vector<std::vector<std::size_t>>& side_loops)
{
  const FR::Mesh_context<Mesh> ctx(mesh);
  const Result r = FR::extract_flowlines(ctx, trim);
  check_partition(mesh, trim, r.initial_flowlines, r.initial_strand_of_edge);
  check_partition(mesh, trim, r.reliable_flowlines, r.reliable_strand_of_edge);
  std::map<std::pair<std::size_t, std::size_t>, std::size_t> line_of_edge;
  for(std::size_t i = 0; i < r.reliable_flowlines.size(); ++i)
    for(const auto& e : edge_keys(r.reliable_flowlines[i]))
      line_of_edge[e] = i;
  std::set<std::size_t> trim_vertices;
  for(auto e : edges(mesh))
    if(trim[std::size_t(e)]) {
      trim_vertices.insert(id(mesh.vertex(e, 0)));
      trim_vertices.insert(id(mesh.vertex(e, 1)));
    }
  ASSERT_FALSE(rulings.empty());
  ASSERT_FALSE(side_loops.empty());
  std::size_t continuing = 0;
  for(const auto& ruling : rulings) {
    std::set<std::size_t> holders;
    for(std::size_t k = 0; k + 1 < ruling.size(); ++k)
      holders.insert(line_of_edge.at(key(ruling[k], ruling[k + 1])));
    EXPECT_EQ(holders.size(), 1u) << "a ruling is split";
    if(r.reliable_flowlines[*holders.begin()].number_of_edges() > ruling.size() - 1)
      ++continuing;
  }
  for(const auto& loop : side_loops) {
    const std::size_t f = line_of_edge.at(key(loop[0], loop[1]));
    const Line& line = r.reliable_flowlines[f];
    EXPECT_TRUE(line.closed);
    EXPECT_EQ(line.number_of_edges(), loop.size());
    for(std::size_t k = 0; k < loop.size(); ++k)
      EXPECT_EQ(line_of_edge.at(key(loop[k], loop[(k + 1) % loop.size()])), f);
  }
  for(const Line& f : r.reliable_flowlines)
    EXPECT_LE(max_turn(ctx, f, trim_vertices).first, 45.0);
  std::cout << "[ capped cylinder ] " << rulings.size() << " rulings, " << continuing
            << " of them continue across a rim onto a cap; " << r.reliable_flowlines.size() << " reliable flowlines\n";
}

} // namespace

TEST(CappedCylinder, PolarCapsRulingsSpanRimToRimAndHorizontalLoopsClose)
{
  const Fan_capped_cylinder c = make_fan_capped_cylinder(32, 12, 6, 1.0, 2.0);
  const std::vector<bool> trim = sharp_edges(c.mesh, 45);
  ASSERT_EQ(std::count(trim.begin(), trim.end(), true), 64); // the two rims
  check_capped_cylinder(c.mesh, trim, c.rulings, c.side_loops);
}

TEST(CappedCylinder, GeneratedShapeRulingsSpanRimToRimAndHorizontalLoopsClose)
{
  // generate_shapes.h: caps are a square grid with four valence-3 corners and rings to the rim.
  FR::shapes::Generated_shape shape = FR::shapes::make_shape("capped_cylinder", 0.5);
  const Mesh& mesh = shape.mesh;
  const auto feat = FR::shapes::edge_feature_map(shape.mesh);
  const std::vector<bool> trim = edge_mask(mesh, [&](Mesh::Edge_index e) {
    return feat[e] == FR::shapes::Edge_feature::CREASE || feat[e] == FR::shapes::Edge_feature::BORDER;
  });
  // Side vertices: on the unit cylinder; rulings by angle, horizontal loops by height.
  double zmin = 1e300, zmax = -1e300;
  for(auto v : vertices(mesh)) {
    zmin = std::min(zmin, mesh.point(v).z());
    zmax = std::max(zmax, mesh.point(v).z());
  }
  std::map<long, std::vector<std::pair<double, std::size_t>>> by_angle;
  std::map<long, std::vector<std::pair<double, std::size_t>>> by_height;
  for(auto v : vertices(mesh)) {
    const auto& p = mesh.point(v);
    if(std::abs(std::hypot(p.x(), p.y()) - 1.0) > 1e-9)
      continue;
    by_angle[std::lround(std::atan2(p.y(), p.x()) * 1e6)].emplace_back(p.z(), id(v));
    if(p.z() > zmin + 1e-9 && p.z() < zmax - 1e-9)
      by_height[std::lround(p.z() * 1e6)].emplace_back(std::atan2(p.y(), p.x()), id(v));
  }
  std::vector<std::vector<std::size_t>> rulings, loops;
  for(auto& [a, list] : by_angle) {
    std::sort(list.begin(), list.end());
    rulings.emplace_back();
    for(const auto& [z, v] : list)
      rulings.back().push_back(v);
  }
  for(auto& [h, list] : by_height) {
    std::sort(list.begin(), list.end());
    loops.emplace_back();
    for(const auto& [a, v] : list)
      loops.back().push_back(v);
  }
  ASSERT_EQ(rulings.size(), 32u);
  for(const auto& ruling : rulings)
    for(std::size_t k = 0; k + 1 < ruling.size(); ++k)
      ASSERT_TRUE(mesh.halfedge(VI(Mesh::size_type(ruling[k])), VI(Mesh::size_type(ruling[k + 1]))).is_valid());
  check_capped_cylinder(mesh, trim, rulings, loops);
}

TEST(CylinderBand, TwistedGridKeepsFamiliesApart)
{
  // generate_shapes.h "helical grid": the rulings become helices at 30° to the axis.
  FR::shapes::Perturbation pert;
  pert.helix_angle = 30;
  FR::shapes::Generated_shape shape = FR::shapes::make_shape("cylinder_band", 0.5, pert);
  const Mesh& mesh = shape.mesh;
  const FR::Mesh_context<Mesh> ctx(mesh);
  const std::vector<bool> trim(num_edges(mesh), false); // the two border loops are trim by default
  const Result r = FR::extract_flowlines(ctx, trim);
  check_partition(mesh, trim, r.reliable_flowlines, r.reliable_strand_of_edge);
  double zmin = 1e300, zmax = -1e300;
  std::set<long> heights;
  for(auto v : vertices(mesh)) {
    zmin = std::min(zmin, mesh.point(v).z());
    zmax = std::max(zmax, mesh.point(v).z());
    heights.insert(std::lround(mesh.point(v).z() * 1e6));
  }
  std::size_t helices = 0, loops = 0;
  for(const Line& f : r.reliable_flowlines) {
    std::size_t rising = 0;
    for(const auto& e : edge_keys(f))
      rising += std::abs(mesh.point(VI(Mesh::size_type(e.first))).z() - mesh.point(VI(Mesh::size_type(e.second))).z()) > 1e-9;
    ASSERT_TRUE(rising == 0 || rising == f.number_of_edges()) << "a flowline mixes helices and horizontal edges";
    if(rising == 0) {
      EXPECT_TRUE(f.closed);
      ++loops;
    } else {
      EXPECT_FALSE(f.closed);
      // border to border
      const double z0 = mesh.point(f.vertices.front()).z(), z1 = mesh.point(f.vertices.back()).z();
      EXPECT_NEAR(std::min(z0, z1), zmin, 1e-9);
      EXPECT_NEAR(std::max(z0, z1), zmax, 1e-9);
      ++helices;
    }
  }
  EXPECT_EQ(helices, 48u);
  EXPECT_EQ(loops, heights.size() - 2); // every interior ring
}

// ---------------------------------------------------------------- helical grid

TEST(HelicalGrid, SpiralsAreSplitIntoSingleTurns)
{
  const int around = 24, turns = 8;
  const Helical_grid g = make_helical_grid(around, turns, 1.0);
  const FR::Mesh_context<Mesh> ctx(g.mesh);
  const std::vector<bool> trim(num_edges(g.mesh), false); // the border is trim by default
  const Result r = FR::extract_flowlines(ctx, trim);
  check_partition(g.mesh, trim, r.initial_flowlines, r.initial_strand_of_edge);
  check_partition(g.mesh, trim, r.reliable_flowlines, r.reliable_strand_of_edge);
  EXPECT_GT(r.statistics.initial_spiral_splits, 0u);

  for(const auto* lines : {&r.initial_flowlines, &r.reliable_flowlines}) {
    std::size_t helix_lines = 0, full_turns = 0, helix_edges = 0;
    for(const Line& f : *lines) {
      const auto ek = edge_keys(f);
      const auto h = std::count_if(ek.begin(), ek.end(), [&](const auto& e) { return g.helix_edge(e.first, e.second); });
      ASSERT_TRUE(h == 0 || std::size_t(h) == ek.size()) << "a flowline mixes helix and ruling edges";
      if(h == 0)
        continue;
      ++helix_lines;
      helix_edges += ek.size();
      EXPECT_FALSE(f.closed);
      // a single turn: at most `around` edges, so no edge is quad-opposite
      // to another one of the same flowline (edge k and edge k + around)
      EXPECT_LE(ek.size(), std::size_t(around));
      const std::set<std::pair<std::size_t, std::size_t>> es(ek.begin(), ek.end());
      for(const auto& e : ek)
        EXPECT_EQ(es.count(key(e.first + std::size_t(around), e.second + std::size_t(around))), 0u)
            << "flowline winds more than once";
      full_turns += ek.size() == std::size_t(around) ? 1 : 0;
    }
    // interior helix: (turns - 1) turns between the two border turns
    EXPECT_EQ(helix_edges, std::size_t((turns - 1) * around));
    EXPECT_GE(full_turns, std::size_t(turns - 3));
    EXPECT_LE(helix_lines, std::size_t(turns + 1));
  }
}

TEST(HelicalTorus, ClosedSpiralIsCutIntoTurnsAndMeridiansStayLoops)
{
  const int around = 20, rows = 10, N = around * rows;
  const Mesh mesh = make_helical_torus(around, rows, 1.0, 0.35);
  const FR::Mesh_context<Mesh> ctx(mesh);
  const std::vector<bool> trim(num_edges(mesh), false);
  const Result r = FR::extract_flowlines(ctx, trim);
  check_partition(mesh, trim, r.reliable_flowlines, r.reliable_strand_of_edge);
  auto spiral_edge = [&](const std::pair<std::size_t, std::size_t>& e) {
    return (e.second - e.first) % std::size_t(N) == 1 || (e.first + std::size_t(N) - e.second) % std::size_t(N) == 1;
  };
  std::size_t meridians = 0, pieces = 0, full_turns = 0, spiral_edges = 0;
  for(const Line& f : r.reliable_flowlines) {
    const auto ek = edge_keys(f);
    const auto sp = std::count_if(ek.begin(), ek.end(), spiral_edge);
    ASSERT_TRUE(sp == 0 || std::size_t(sp) == ek.size());
    if(sp == 0) {
      EXPECT_TRUE(f.closed);
      EXPECT_EQ(ek.size(), std::size_t(rows));
      ++meridians;
    } else {
      EXPECT_FALSE(f.closed) << "the spiral must be cut";
      EXPECT_LE(ek.size(), std::size_t(around));
      ++pieces;
      spiral_edges += ek.size();
      full_turns += ek.size() == std::size_t(around) ? 1 : 0;
    }
  }
  EXPECT_EQ(meridians, std::size_t(around));
  EXPECT_EQ(spiral_edges, std::size_t(N));
  EXPECT_EQ(pieces, std::size_t(rows));
  EXPECT_EQ(full_turns, std::size_t(rows));
}

// ---------------------------------------------------------------- options, inputs, debug dump

TEST(ExtractFlowlines, PropertyMapTrimsAndWrongMaskSize)
{
  FR::shapes::Torus_parameters tp;
  tp.meridians = 12;
  tp.parallels = 8;
  Mesh mesh = FR::shapes::make_torus(tp);
  auto pmap = mesh.add_property_map<Mesh::Edge_index, bool>("e:test_trim", false).first;
  const FR::Mesh_context<Mesh> ctx(mesh);
  // Trim one parallel loop through a property map on edges.
  std::vector<bool> mask(num_edges(mesh), false);
  for(int i = 0; i < tp.meridians; ++i) {
    const auto h = mesh.halfedge(VI(Mesh::size_type(i * tp.parallels)), VI(Mesh::size_type(((i + 1) % tp.meridians) * tp.parallels)));
    ASSERT_TRUE(h.is_valid());
    pmap[mesh.edge(h)] = true;
    mask[std::size_t(mesh.edge(h))] = true;
  }
  const Result a = FR::extract_flowlines(ctx, pmap);
  const Result b = FR::extract_flowlines(ctx, mask);
  check_partition(mesh, mask, a.reliable_flowlines, a.reliable_strand_of_edge);
  ASSERT_EQ(a.reliable_flowlines.size(), b.reliable_flowlines.size());
  for(std::size_t i = 0; i < a.reliable_flowlines.size(); ++i)
    EXPECT_EQ(ids(a.reliable_flowlines[i]), ids(b.reliable_flowlines[i])); // deterministic, same input
  // The meridians now start and end at the trim loop (they may cross it:
  // doc/design_decisions.md, "Flowline extraction"), the 7 other parallels stay
  // closed loops.
  std::size_t closed_parallels = 0;
  for(const Line& f : a.reliable_flowlines)
    if(f.closed && f.number_of_edges() == std::size_t(tp.meridians))
      ++closed_parallels;
  EXPECT_EQ(closed_parallels, std::size_t(tp.parallels - 1));
  EXPECT_THROW(FR::extract_flowlines(ctx, std::vector<bool>(3, false)), std::invalid_argument);
  FR::Flowline_extraction_options bad;
  bad.sigma1 = 0;
  EXPECT_THROW(FR::extract_flowlines(ctx, mask, bad), std::invalid_argument);
  bad = FR::Flowline_extraction_options();
  bad.max_turn_angle = -1;
  EXPECT_THROW(FR::extract_flowlines(ctx, mask, bad), std::invalid_argument);
  bad = FR::Flowline_extraction_options();
  bad.crossing_weight = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(FR::extract_flowlines(ctx, mask, bad), std::invalid_argument);
}

TEST(ExtractFlowlines, WorksOnPolyhedron3)
{
  using Polyhedron = CGAL::Polyhedron_3<FR::shapes::Kernel, CGAL::Polyhedron_items_with_id_3>;
  FR::shapes::Torus_parameters tp;
  tp.meridians = 14;
  tp.parallels = 7;
  Polyhedron poly;
  CGAL::copy_face_graph(FR::shapes::make_torus(tp), poly);
  CGAL::set_halfedgeds_items_id(poly);
  const FR::Mesh_context<Polyhedron> ctx(poly);
  const auto r = FR::extract_flowlines(ctx, std::vector<bool>(ctx.number_of_edges(), false));
  ASSERT_EQ(r.reliable_flowlines.size(), std::size_t(tp.meridians + tp.parallels));
  std::size_t edges_total = 0;
  for(const auto& f : r.reliable_flowlines) {
    EXPECT_TRUE(f.closed);
    EXPECT_TRUE(f.number_of_edges() == std::size_t(tp.meridians) || f.number_of_edges() == std::size_t(tp.parallels));
    edges_total += f.number_of_edges();
  }
  EXPECT_EQ(edges_total, ctx.number_of_edges());
}

namespace {

// A planar fan of `k` quads around vertex 0 (spokes 1..k at radius 1, outer
// vertices k+1..2k between them at radius 1.4): vertex 0 has valence k.
Mesh make_quad_fan(int k)
{
  Mesh m;
  std::vector<Mesh::Vertex_index> s, o;
  const auto c = m.add_vertex(Mesh::Point(0, 0, 0));
  for(int i = 0; i < k; ++i)
    s.push_back(m.add_vertex(Mesh::Point(std::cos(2 * pi * i / k), std::sin(2 * pi * i / k), 0)));
  for(int i = 0; i < k; ++i)
    o.push_back(m.add_vertex(
        Mesh::Point(1.4 * std::cos(2 * pi * (i + 0.5) / k), 1.4 * std::sin(2 * pi * (i + 0.5) / k), 0)));
  for(int i = 0; i < k; ++i)
    m.add_face(c, s[i], o[i], s[(i + 1) % k]);
  return m;
}

// The internal edge path a -> b -> ... of strand `strand`.
template <class Ctx>
FR::internal::flowlines::Edge_path spoke_path(const Mesh& m, const Ctx& ctx, std::vector<std::size_t> verts,
                                              std::size_t strand)
{
  FR::internal::flowlines::Edge_path p;
  p.verts = verts;
  p.strand = strand;
  for(std::size_t i = 0; i + 1 < verts.size(); ++i)
    p.edges.push_back(ctx.index(edge(halfedge(Mesh::Vertex_index(Mesh::size_type(verts[i])),
                                              Mesh::Vertex_index(Mesh::size_type(verts[i + 1])), m).first, m)));
  return p;
}

} // namespace

// Near-miss bridging (reliable_flowlines.h): ends of different strands that
// continue each other are joined through a regular vertex (opposite edges) and
// through a valence-5 vertex (a 36° turn); a 90° or 108° turn is not joined.
TEST(ReliableFlowlines, NearMissesAreBridgedThroughRegularAndIrregularVertices)
{
  namespace fl = FR::internal::flowlines;
  for(int k : {4, 5}) {
    const Mesh m = make_quad_fan(k);
    const FR::Mesh_context<Mesh> ctx(m);
    ASSERT_EQ(ctx.is_regular(Mesh::Vertex_index(0)), k == 4);
    const auto d = fl::make_flowline_mesh_data(ctx, std::vector<bool>(num_edges(m), false), false);
    // spokes 1 and 3 continue each other; spoke 2 turns off (90° or 108°)
    const std::size_t across = 3; // 180° (k = 4) or 144° (k = 5) from spoke 1
    std::vector<fl::Edge_path> paths{spoke_path(m, ctx, {1, 0}, 7), spoke_path(m, ctx, {0, across}, 8),
                                     spoke_path(m, ctx, {2, 0}, 9)};
    const std::vector<fl::Edge_path> out = fl::bridge_near_misses(d, paths, fl::Reliable_extraction_parameters());
    ASSERT_EQ(out.size(), 2u) << "valence " << k;
    std::set<std::vector<std::size_t>> got;
    for(const fl::Edge_path& p : out) {
      got.insert(p.verts);
      EXPECT_EQ(p.edges.size() + 1, p.verts.size());
    }
    EXPECT_TRUE(got.count({1, 0, across}) || got.count({across, 0, 1})) << "valence " << k;
    EXPECT_TRUE(got.count({2, 0})) << "valence " << k;
    // the same ends in one strand are not bridged (the greedy extraction decided them)
    paths[1].strand = 7;
    EXPECT_EQ(fl::bridge_near_misses(d, paths, fl::Reliable_extraction_parameters()).size(), 3u);
  }
  // a valence-3 vertex turns every pair by 60°: beyond max_turn_angle, nothing joins
  const Mesh m3 = make_quad_fan(3);
  const FR::Mesh_context<Mesh> c3(m3);
  const auto d3 = fl::make_flowline_mesh_data(c3, std::vector<bool>(num_edges(m3), false), false);
  const std::vector<fl::Edge_path> three{spoke_path(m3, c3, {1, 0}, 1), spoke_path(m3, c3, {0, 2}, 2),
                                         spoke_path(m3, c3, {0, 3}, 3)};
  EXPECT_EQ(fl::bridge_near_misses(d3, three, fl::Reliable_extraction_parameters()).size(), 3u);
}

// Flowline_extraction_options::reliable_join_angle, the last resort of
// doc/design_decisions.md, "Reliable joins through valence-3 vertices, a last
// resort": the rounded box's eight corners are valence-3 vertices (every pair of
// their edges turns by about 60°), which end every reliable flowline at the
// default 45°; at 90° the joins and bridges of §6.2.2 carry flowlines through
// them.
TEST(ReliableFlowlines, WideJoinsPassValenceThreeVertices)
{
  const FR::shapes::Generated_shape shape = FR::shapes::make_shape("rounded_box", 0.5);
  const FR::Mesh_context<Mesh> ctx(shape.mesh);
  std::size_t corners = 0;
  for(auto v : vertices(shape.mesh))
    corners += CGAL::halfedges_around_target(v, shape.mesh).size() == 3;
  ASSERT_EQ(corners, 8u);
  auto through_valence_three = [&](const Result& r) {
    std::size_t count = 0;
    for(const Line& f : r.reliable_flowlines) {
      const std::vector<std::size_t> v = ids(f);
      for(std::size_t i = f.closed ? 0 : 1; i + (f.closed ? 0 : 1) < v.size(); ++i)
        count += CGAL::halfedges_around_target(Mesh::Vertex_index(Mesh::size_type(v[i])), shape.mesh).size() == 3;
    }
    return count;
  };
  const std::vector<bool> no_trims(ctx.number_of_edges(), false);
  FR::Flowline_extraction_options options;
  EXPECT_EQ(through_valence_three(FR::extract_flowlines(ctx, no_trims, options)), 0u);
  options.reliable_join_angle = 90;
  EXPECT_GT(through_valence_three(FR::extract_flowlines(ctx, no_trims, options)), 0u);
}

// A grid loop cut into pieces of different strands (as the reliable strand
// clustering of a real mesh cuts them) is bridged back into one closed
// flowline, not into an open one whose two ends meet (reliable_flowlines.h).
TEST(ReliableFlowlines, BridgedPiecesOfALoopCloseIt)
{
  namespace fl = FR::internal::flowlines;
  FR::shapes::Torus_parameters tp;
  tp.meridians = 12;
  tp.parallels = 6;
  const Mesh mesh = FR::shapes::make_torus(tp);
  const FR::Mesh_context<Mesh> ctx(mesh);
  const Result r = FR::extract_flowlines(ctx, std::vector<bool>(ctx.number_of_edges(), false));
  const Line* loop = nullptr;
  for(const Line& f : r.reliable_flowlines)
    if(f.closed && f.number_of_edges() == std::size_t(tp.meridians))
      loop = &f;
  ASSERT_NE(loop, nullptr);
  const std::vector<std::size_t> v = ids(*loop);
  ASSERT_EQ(v.size(), std::size_t(tp.meridians));
  const auto d = fl::make_flowline_mesh_data(ctx, std::vector<bool>(num_edges(mesh), false), false);
  // three open pieces 0..4, 4..8, 8..0 of three strands
  std::vector<fl::Edge_path> pieces{spoke_path(mesh, ctx, {v[0], v[1], v[2], v[3], v[4]}, 1),
                                    spoke_path(mesh, ctx, {v[8], v[7], v[6], v[5], v[4]}, 2),
                                    spoke_path(mesh, ctx, {v[8], v[9], v[10], v[11], v[0]}, 3)};
  const std::vector<fl::Edge_path> out = fl::bridge_near_misses(d, pieces, fl::Reliable_extraction_parameters());
  ASSERT_EQ(out.size(), 1u);
  EXPECT_TRUE(out[0].closed);
  EXPECT_EQ(out[0].edges.size(), std::size_t(tp.meridians));
  EXPECT_EQ(out[0].verts.size(), std::size_t(tp.meridians)); // a loop does not repeat its first vertex
  EXPECT_EQ(std::set<std::size_t>(out[0].verts.begin(), out[0].verts.end()).size(), v.size());
  EXPECT_EQ(std::set<std::size_t>(out[0].edges.begin(), out[0].edges.end()).size(), v.size());
  // two pieces of the loop alone stay one open flowline
  pieces.pop_back();
  const std::vector<fl::Edge_path> open = fl::bridge_near_misses(d, pieces, fl::Reliable_extraction_parameters());
  ASSERT_EQ(open.size(), 1u);
  EXPECT_FALSE(open[0].closed);
  EXPECT_EQ(open[0].verts.size(), 9u);
}

TEST(ExtractFlowlines, EmptyMeshAndAllTrim)
{
  const Mesh empty;
  const FR::Mesh_context<Mesh> c0(empty);
  const Result r0 = FR::extract_flowlines(c0, std::vector<bool>());
  EXPECT_TRUE(r0.reliable_flowlines.empty());
  FR::shapes::Torus_parameters tp;
  tp.meridians = 6;
  tp.parallels = 4;
  const Mesh mesh = FR::shapes::make_torus(tp);
  const FR::Mesh_context<Mesh> ctx(mesh);
  const Result r = FR::extract_flowlines(ctx, std::vector<bool>(num_edges(mesh), true));
  EXPECT_TRUE(r.initial_flowlines.empty());
  EXPECT_TRUE(r.reliable_flowlines.empty());
  EXPECT_EQ(r.statistics.edge_graph_nodes, 0u);
}

TEST(WriteFlowlines, ObjAndPlyDumpsMatchTheFlowlines)
{
  FR::shapes::Torus_parameters tp;
  tp.meridians = 10;
  tp.parallels = 6;
  const Mesh mesh = FR::shapes::make_torus(tp);
  const FR::Mesh_context<Mesh> ctx(mesh);
  const Result r = FR::extract_flowlines(ctx, std::vector<bool>(num_edges(mesh), false));
  const auto& lines = r.reliable_flowlines;
  ASSERT_EQ(lines.size(), 16u);

  std::ostringstream obj;
  ASSERT_TRUE(FR::write_flowlines_obj(obj, mesh, lines));
  std::istringstream in(obj.str());
  std::string tok, line;
  std::size_t nv = 0, nl = 0, objects = 0, l_refs = 0;
  std::set<std::string> colours;
  while(std::getline(in, line)) {
    std::istringstream ls(line);
    ls >> tok;
    if(tok == "v") {
      ++nv;
      double x, y, z, cr, cg, cb;
      ASSERT_TRUE(bool(ls >> x >> y >> z >> cr >> cg >> cb));
      EXPECT_TRUE(cr >= 0 && cr <= 1 && cg >= 0 && cg <= 1 && cb >= 0 && cb <= 1);
      colours.insert(std::to_string(cr) + std::to_string(cg) + std::to_string(cb));
    } else if(tok == "l") {
      ++nl;
      std::size_t k;
      while(ls >> k) {
        ++l_refs;
        EXPECT_GE(k, 1u);
        EXPECT_LE(k, nv);
      }
    } else if(tok == "o")
      ++objects;
  }
  EXPECT_EQ(nl, lines.size());
  EXPECT_EQ(objects, lines.size());
  std::size_t expect_v = 0, expect_refs = 0, expect_e = 0;
  for(const Line& f : lines) {
    expect_v += f.vertices.size();
    expect_refs += f.vertices.size() + (f.closed ? 1 : 0);
    expect_e += f.number_of_edges();
  }
  EXPECT_EQ(nv, expect_v);
  EXPECT_EQ(l_refs, expect_refs);
  EXPECT_EQ(colours.size(), r.statistics.reliable_strands) << "one colour per strand";

  std::ostringstream ply;
  ASSERT_TRUE(FR::write_flowlines_ply(ply, mesh, lines));
  const std::string s = ply.str();
  EXPECT_NE(s.find("element vertex " + std::to_string(expect_v) + "\n"), std::string::npos);
  EXPECT_NE(s.find("element edge " + std::to_string(expect_e) + "\n"), std::string::npos);
  const std::size_t body = s.find("end_header\n") + 11;
  EXPECT_EQ(std::size_t(std::count(s.begin() + std::ptrdiff_t(body), s.end(), '\n')), expect_v + expect_e);

  const std::string dir = FLOWREP_BINARY_DIR;
  EXPECT_TRUE(FR::write_flowlines(dir + "/test_flowlines_dump.obj", mesh, lines));
  EXPECT_TRUE(FR::write_flowlines(dir + "/test_flowlines_dump.PLY", mesh, lines));
  EXPECT_FALSE(FR::write_flowlines(dir + "/test_flowlines_dump.txt", mesh, lines));
  EXPECT_FALSE(FR::write_flowlines(dir + "/no/such/dir/x.obj", mesh, lines));
  EXPECT_NE(FR::strand_colour(0), FR::strand_colour(1));
}
