// SPDX-License-Identifier: GPL-3.0-or-later
// Curve_network: regions (incremental vs from scratch), boundary loops,
// junction classification, summary counts.
#include <flowrep_shapes/test_shapes.h>

#include <CGAL/FlowRep/Curve_network.h>
#include <CGAL/FlowRep/Network_summary.h>
#include <CGAL/FlowRep/Mesh_context.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <map>
#include <random>
#include <set>
#include <sstream>
#include <stdexcept>
#include <string>

using namespace flowrep_test;
using Context = FR::Mesh_context<Mesh>;
using Network = FR::Curve_network<Mesh>;
using FR::Curve_kind;
using FR::Junction_type;

namespace {

/// The regions as a set of sorted face-index sets (id-independent).
std::set<std::vector<std::size_t>> region_sets(const Network& net)
{
  std::set<std::vector<std::size_t>> s;
  for(std::size_t r : net.region_ids()) {
    std::vector<std::size_t> fs;
    for(auto f : net.faces_of_region(r))
      fs.push_back(net.context().index(f));
    std::sort(fs.begin(), fs.end());
    s.insert(fs);
  }
  return s;
}

std::multiset<std::size_t> region_sizes(const Network& net)
{
  std::multiset<std::size_t> s;
  for(std::size_t r : net.region_ids())
    s.insert(net.faces_of_region(r).size());
  return s;
}

/// Every face in exactly one region, labels consistent with faces_of_region.
void expect_consistent(const Network& net)
{
  std::size_t total = 0;
  for(std::size_t r : net.region_ids()) {
    ASSERT_TRUE(net.has_region(r));
    for(auto f : net.faces_of_region(r))
      ASSERT_EQ(net.region_of(f), r);
    total += net.faces_of_region(r).size();
  }
  EXPECT_EQ(total, net.context().number_of_faces());
  EXPECT_EQ(net.canonical_region_labels(), net.region_labels_from_scratch());
}

} // namespace

TEST(CurveNetworkRegions, TorusMeridiansAndParallels)
{
  FR::shapes::Torus_parameters tp;
  tp.meridians = 24;
  tp.parallels = 12;
  const Mesh mesh = FR::shapes::make_torus(tp);
  const Context ctx(mesh);
  Network net(ctx);
  EXPECT_EQ(net.number_of_regions(), 1u);

  std::vector<std::size_t> meridian_ids;
  for(int i : {0, 8, 16})
    meridian_ids.push_back(net.add_curve(torus_meridian(tp, i)));
  // Three meridians cut the torus into three tubes.
  EXPECT_EQ(net.number_of_regions(), 3u);
  for(int j : {0, 6})
    net.add_curve(torus_parallel(tp, j));
  ASSERT_EQ(net.number_of_regions(), 6u);
  EXPECT_EQ(region_sizes(net), (std::multiset<std::size_t>{48, 48, 48, 48, 48, 48}));
  expect_consistent(net);
  const auto six = region_sets(net);

  // Every region is a 8 x 6 rectangle bounded by one loop of 28 halfedges.
  for(std::size_t r : net.region_ids()) {
    const auto loops = net.boundary_loops(r);
    ASSERT_EQ(loops.size(), 1u);
    EXPECT_EQ(loops[0].size(), 28u);
    for(auto h : loops[0]) {
      EXPECT_EQ(net.region_of(face(h, mesh)), r);
      EXPECT_TRUE(net.is_network_edge(edge(h, mesh)));
    }
  }

  // Removing the middle meridian merges two pairs.
  net.remove_curve(meridian_ids[1]);
  ASSERT_EQ(net.number_of_regions(), 4u);
  EXPECT_EQ(region_sizes(net), (std::multiset<std::size_t>{48, 48, 96, 96}));
  EXPECT_EQ(net.removed_regions().size(), 2u);
  EXPECT_EQ(net.changed_regions().size(), 2u);
  for(std::size_t r : net.removed_regions())
    EXPECT_FALSE(net.has_region(r));
  expect_consistent(net);

  // Adding it back restores the same six face sets.
  net.add_curve(torus_meridian(tp, 8));
  ASSERT_EQ(net.number_of_regions(), 6u);
  EXPECT_EQ(region_sets(net), six);
  EXPECT_EQ(net.changed_regions().size(), 4u); // the two split regions and the two new ones
  expect_consistent(net);

  // A region stamp tells which d_c to recompute.
  for(std::size_t r : net.changed_regions())
    EXPECT_EQ(net.region_stamp(r), net.operation_count());
}

TEST(CurveNetworkRegions, WholeTorusHasNoBoundaryAndOneMeridianDoesNotSplit)
{
  FR::shapes::Torus_parameters tp;
  tp.meridians = 12;
  tp.parallels = 6;
  const Mesh mesh = FR::shapes::make_torus(tp);
  const Context ctx(mesh);
  Network net(ctx);
  ASSERT_EQ(net.number_of_regions(), 1u);
  EXPECT_TRUE(net.boundary_loops(net.region_ids()[0]).empty());
  net.add_curve(torus_meridian(tp, 0));
  ASSERT_EQ(net.number_of_regions(), 1u); // a cut handle, not a split
  const auto loops = net.boundary_loops(net.region_ids()[0]);
  ASSERT_EQ(loops.size(), 2u); // the two sides of the meridian
  EXPECT_EQ(loops[0].size(), 6u);
  EXPECT_EQ(loops[1].size(), 6u);
  net.add_curve(torus_parallel(tp, 0));
  EXPECT_EQ(net.number_of_regions(), 1u); // a disk now
  EXPECT_EQ(net.boundary_loops(net.region_ids()[0]).size(), 1u);
  net.add_curve(torus_parallel(tp, 3));
  EXPECT_EQ(net.number_of_regions(), 2u);
  expect_consistent(net);
}

TEST(CurveNetworkRegions, SlitAndShorteningOnGrid)
{
  const Grid g = make_grid(8, 8);
  const Context ctx(g.mesh);
  Network net(ctx);
  // Border loop of 32 halfedges.
  {
    const auto loops = net.boundary_loops(net.region_ids()[0]);
    ASSERT_EQ(loops.size(), 1u);
    EXPECT_EQ(loops[0].size(), 32u);
  }
  // A dangling curve is a slit: no split, but both of its sides are boundary.
  const std::size_t id = net.add_curve(make_curve(grid_row(g, 4, 0, 5)));
  ASSERT_EQ(net.number_of_regions(), 1u);
  {
    const auto loops = net.boundary_loops(net.region_ids()[0]);
    ASSERT_EQ(loops.size(), 1u);
    EXPECT_EQ(loops[0].size(), 32u + 2u * 5u);
  }
  // Extending it to the other border splits the grid.
  net.set_curve_vertices(id, grid_row(g, 4, 0, 8));
  ASSERT_EQ(net.number_of_regions(), 2u);
  EXPECT_EQ(region_sizes(net), (std::multiset<std::size_t>{32, 32}));
  expect_consistent(net);
  // Shortening it at an end merges them again.
  net.set_curve_vertices(id, grid_row(g, 4, 0, 7));
  ASSERT_EQ(net.number_of_regions(), 1u);
  expect_consistent(net);
  EXPECT_THROW(net.set_curve_vertices(id, {g.at(0, 0), g.at(2, 0)}), std::invalid_argument);
  EXPECT_THROW(net.remove_curve(99), std::out_of_range);
  EXPECT_THROW(net.add_curve(make_curve({g.at(0, 0)})), std::invalid_argument);
  net.remove_curve(id);
  EXPECT_FALSE(net.has_curve(id));
  EXPECT_EQ(net.number_of_curves(), 0u);
  EXPECT_THROW(net.remove_curve(id), std::out_of_range);
}

// One curve that cuts its region into three parts (along row 4, down to the border
// and up again): the split floods from both sides of the new edges at once and stops
// when one flood is left; the largest part keeps the region's id and the order of its
// face list, the two others get new ids, and undoing the insertion restores the list.
TEST(CurveNetworkRegions, OneCurveSplitsARegionIntoThreeAndTheLargestKeepsItsId)
{
  const Grid g = make_grid(8, 8);
  const Context ctx(g.mesh);
  Network net(ctx);
  const std::size_t whole = net.region_ids()[0];
  const std::vector<Mesh::Face_index> faces_before = net.faces_of_region(whole);
  std::vector<V> p = grid_row(g, 4, 0, 3);
  for(const std::vector<V>& piece : {grid_col(g, 3, 4, 0), grid_row(g, 0, 3, 4), grid_col(g, 4, 0, 4),
                                     grid_row(g, 4, 4, 8)})
    p.insert(p.end(), piece.begin() + 1, piece.end());
  const std::size_t mark = net.begin_undo();
  net.add_curve(make_curve(p));
  ASSERT_EQ(net.number_of_regions(), 3u);
  // below the curve left of column 3 (3 x 4 faces), right of column 4 (4 x 4), the rest
  EXPECT_EQ(region_sizes(net), (std::multiset<std::size_t>{12, 16, 36}));
  ASSERT_TRUE(net.has_region(whole));
  EXPECT_EQ(net.faces_of_region(whole).size(), 36u);
  std::vector<Mesh::Face_index> kept;
  for(auto f : faces_before)
    if(net.region_of(f) == whole)
      kept.push_back(f);
  EXPECT_EQ(net.faces_of_region(whole), kept); // in the order it had
  for(std::size_t r : net.region_ids())
    EXPECT_TRUE(r == whole || r > whole);
  expect_consistent(net);
  net.undo_to(mark);
  net.end_undo();
  ASSERT_EQ(net.number_of_regions(), 1u);
  EXPECT_EQ(net.faces_of_region(whole), faces_before);
}

// Regression (doc/reliability.md, "Iteration caps"): the turn around a vertex to the next
// boundary halfedge was capped at (boundary halfedges + 64) steps, so a slit ending at a pole
// of valence 200 on a closed sphere (2 boundary halfedges) ran out of steps and carried on
// with a halfedge off the boundary. The turn is now bounded by a full turn around the vertex.
TEST(CurveNetworkRegions, SlitAtHighValenceVertexGivesOneLoopOfTwoHalfedges)
{
  const Sphere sphere = make_sphere(200, 4);
  const Context ctx(sphere.mesh);
  Network net(ctx);
  ASSERT_EQ(degree(sphere.north(), sphere.mesh), 200u);
  net.add_curve(make_curve({sphere.north(), sphere.at(0, 1)}));
  ASSERT_EQ(net.number_of_regions(), 1u);
  const auto loops = net.boundary_loops(net.region_ids()[0]);
  ASSERT_EQ(loops.size(), 1u);
  ASSERT_EQ(loops[0].size(), 2u);  // the two sides of the one-edge slit
  EXPECT_EQ(opposite(loops[0][0], sphere.mesh), loops[0][1]);
  for(auto h : loops[0])
    EXPECT_TRUE(net.is_boundary_halfedge(h));
  // A slit of two edges through the pole: still one loop, now of 4 halfedges.
  net.add_curve(make_curve({sphere.at(100, 1), sphere.north()}));
  const auto loops2 = net.boundary_loops(net.region_ids()[0]);
  ASSERT_EQ(loops2.size(), 1u);
  EXPECT_EQ(loops2[0].size(), 4u);
}

// The guard of the boundary walk (doc/reliability.md, "Iteration caps"): the turn around a
// vertex visits each halfedge out of it once, then raises an error naming the caller instead
// of walking on with a halfedge off the boundary. A predicate that accepts no halfedge stands
// for region labels inconsistent with the mesh, which the network itself never produces.
TEST(CurveNetworkRegions, BoundaryWalkStopsAfterOneTurnWithAnError)
{
  const Sphere sphere = make_sphere(12, 4);
  const Mesh& m = sphere.mesh;
  const auto into_pole = halfedge(sphere.north(), m);
  ASSERT_EQ(target(into_pole, m), sphere.north());
  std::set<Mesh::Halfedge_index> seen;
  auto none = [&](Mesh::Halfedge_index n) {
    EXPECT_EQ(source(n, m), sphere.north());
    EXPECT_TRUE(seen.insert(n).second) << "a halfedge was visited twice";
    return false;
  };
  try {
    FR::internal::next_boundary_halfedge(into_pole, m, none, "the test walk");
    ADD_FAILURE() << "no error after a full turn";
  } catch(const std::logic_error& e) {
    EXPECT_EQ(std::string(e.what()), "the test walk: a full turn around a vertex found no boundary halfedge");
  }
  EXPECT_EQ(seen.size(), degree(sphere.north(), m));  // exactly one full turn
  // With one boundary halfedge out of the pole, the walk ends there, wherever it starts.
  const auto wanted = CGAL::halfedge(sphere.north(), sphere.at(5, 1), m).first;
  auto only_wanted = [&](Mesh::Halfedge_index n) { return n == wanted; };
  for(auto h : CGAL::halfedges_around_target(into_pole, m))
    EXPECT_EQ(FR::internal::next_boundary_halfedge(h, m, only_wanted, "walk"), wanted);
}

namespace {
/// A perturbed 16 x 8 torus (with triangles and singular vertices) for random edits.
Mesh perturbed_torus(FR::shapes::Torus_parameters& tp)
{
  tp.meridians = 16;
  tp.parallels = 8;
  Mesh mesh = FR::shapes::make_torus(tp);
  FR::shapes::Perturbation pert;
  pert.seed = 4242u;
  pert.jitter = 0.2;
  pert.triangle_fraction = 0.15;
  pert.singular_pairs = 2;
  EXPECT_EQ(FR::shapes::perturb_mesh(mesh, pert), 2);
  return mesh;
}

/// Random network operations: open walks, grid loops, removals, path edits.
struct Random_edits
{
  enum Kind { NONE, ADD, REJECTED, REMOVE, EDIT };

  Random_edits(const Mesh& m, const FR::shapes::Torus_parameters& t, Network& n, unsigned seed)
      : mesh(m), tp(t), net(n), rng(seed), all(m.vertices().begin(), m.vertices().end())
  {
  }

  std::size_t uniform(std::size_t n) { return std::size_t(rng() % n); }

  std::vector<V> random_walk()
  {
    std::vector<V> path{all[uniform(all.size())]};
    const std::size_t len = 2 + uniform(12);
    while(path.size() < len) {
      std::vector<V> nbs;
      for(auto h : CGAL::halfedges_around_target(path.back(), mesh)) {
        const V u = source(h, mesh);
        if(std::find(path.begin(), path.end(), u) == path.end())
          nbs.push_back(u);
      }
      if(nbs.empty())
        break;
      path.push_back(nbs[uniform(nbs.size())]);
    }
    return path;
  }

  Kind apply()
  {
    const std::vector<std::size_t> ids = net.curve_ids();
    const std::size_t kind = uniform(100);
    if(ids.empty() || kind < 40) {
      auto p = random_walk();
      if(p.size() < 2)
        return NONE;
      net.add_curve(make_curve(p, uniform(2) ? Curve_kind::TRIM : Curve_kind::FLOWLINE));
      return ADD;
    }
    if(kind < 50) {
      // Grid loops; an edge rotation may have broken one: then it is rejected.
      try {
        net.add_curve(uniform(2) ? torus_meridian(tp, int(uniform(16))) : torus_parallel(tp, int(uniform(8))));
        return ADD;
      } catch(const std::invalid_argument&) {
        return REJECTED;
      }
    }
    if(kind < 80) {
      net.remove_curve(ids[uniform(ids.size())]);
      return REMOVE;
    }
    const std::size_t id = ids[uniform(ids.size())];
    std::vector<V> p = net.curve(id).vertices;
    if(net.curve(id).closed) {
      // Open the loop: drop its closing edge.
      net.set_curve_vertices(id, p, false);
    } else if(p.size() > 3 && uniform(3) != 0) {
      // Shorten at a random end.
      const std::size_t drop = 1 + uniform(std::min<std::size_t>(2, p.size() - 3));
      if(uniform(2))
        p.erase(p.begin(), p.begin() + std::ptrdiff_t(drop));
      else
        p.resize(p.size() - drop);
      net.set_curve_vertices(id, p);
    } else {
      auto q = random_walk();
      if(q.size() >= 2)
        net.set_curve_vertices(id, q);
    }
    return EDIT;
  }

  const Mesh& mesh;
  const FR::shapes::Torus_parameters& tp;
  Network& net;
  std::mt19937 rng;
  std::vector<V> all;
};
} // namespace

TEST(CurveNetworkRegions, RandomOperationsMatchFromScratch)
{
  FR::shapes::Torus_parameters tp;
  Mesh mesh = perturbed_torus(tp);
  const Context ctx(mesh);
  ASSERT_GT(ctx.number_of_faces(), 128u); // the splits added triangles
  Network net(ctx);
  Random_edits edits_of(mesh, tp, net, 20260u);

  std::size_t adds = 0, removes = 0, edits = 0, rejected = 0, splits_seen = 0, merges_seen = 0;
  for(int op = 0; op < 1000; ++op) {
    const std::size_t before = net.number_of_regions();
    switch(edits_of.apply()) {
    case Random_edits::NONE: continue;
    case Random_edits::ADD: ++adds; break;
    case Random_edits::REJECTED: ++rejected; break;
    case Random_edits::REMOVE: ++removes; break;
    case Random_edits::EDIT: ++edits; break;
    }
    const std::size_t after = net.number_of_regions();
    splits_seen += after > before;
    merges_seen += after < before;
    ASSERT_EQ(net.canonical_region_labels(), net.region_labels_from_scratch()) << "after operation " << op;
    for(std::size_t r : net.changed_regions())
      ASSERT_TRUE(net.has_region(r));
    for(std::size_t r : net.removed_regions())
      ASSERT_FALSE(net.has_region(r));
  }
  expect_consistent(net);
  EXPECT_GT(adds, 300u);
  EXPECT_LT(rejected, 50u);
  EXPECT_GT(removes, 200u);
  EXPECT_GT(edits, 100u);
  EXPECT_GT(splits_seen, 20u); // the test exercised both directions
  EXPECT_GT(merges_seen, 20u);

  // Recomputing from scratch gives the same partition.
  const auto sets = region_sets(net);
  net.recompute_regions();
  EXPECT_EQ(region_sets(net), sets);
}

namespace {
/// Everything observable about a network, ids, face order and stamps included
/// (the order of the curves passing through an edge or a vertex aside).
std::string full_state(const Network& net)
{
  const Context& ctx = net.context();
  const Mesh& m = ctx.mesh();
  std::ostringstream os;
  os << "curves " << net.number_of_curves() << ':';
  for(std::size_t id : net.curve_ids()) {
    const auto& c = net.curve(id);
    os << ' ' << id << '/' << int(c.kind) << '/' << c.closed << '/' << c.strand << '[';
    for(V v : c.vertices)
      os << ctx.index(v) << ',';
    os << "] edges[";
    for(auto e : net.curve_edges(id))
      os << ctx.index(e) << ',';
    os << ']';
  }
  os << "\nedges:";
  for(auto e : edges(m)) {
    std::vector<std::size_t> users = net.curves_on_edge(e);
    std::sort(users.begin(), users.end());
    for(std::size_t u : users)
      os << ' ' << ctx.index(e) << ':' << u;
  }
  os << "\nvertices:";
  for(V v : vertices(m)) {
    std::vector<std::pair<std::size_t, std::size_t>> vis;
    for(const auto& x : net.visits(v))
      vis.emplace_back(x.curve, x.position);
    std::sort(vis.begin(), vis.end());
    os << ' ' << net.network_valence(v);
    for(const auto& x : vis)
      os << '(' << x.first << ',' << x.second << ')';
  }
  os << "\nregions " << net.number_of_regions() << ':';
  for(std::size_t r : net.region_ids()) {
    os << ' ' << r << '@' << net.region_stamp(r) << '[';
    for(auto f : net.faces_of_region(r))
      os << ctx.index(f) << ',';
    os << ']';
  }
  os << "\nfaces:";
  for(auto f : faces(m))
    os << ' ' << net.region_of(f);
  return os.str();
}
} // namespace

TEST(CurveNetworkUndo, UndoRestoresTheExactState)
{
  FR::shapes::Torus_parameters tp;
  Mesh mesh = perturbed_torus(tp);
  const Context ctx(mesh);
  Network net(ctx);
  Random_edits edits_of(mesh, tp, net, 777u);
  for(int i = 0; i < 30; ++i)
    edits_of.apply();
  std::size_t undone = 0, kept = 0, nested = 0, region_changes = 0;
  for(int round = 0; round < 300; ++round) {
    const std::string s0 = full_state(net);
    const std::size_t regions0 = net.number_of_regions();
    const std::size_t p0 = net.begin_undo();
    EXPECT_TRUE(net.is_recording_undo());
    for(std::size_t k = 1 + edits_of.uniform(4); k > 0; --k)
      edits_of.apply();
    if(edits_of.uniform(2) == 0) { // a nested tentative edit, undone
      const std::string s1 = full_state(net);
      const std::size_t p1 = net.begin_undo();
      for(std::size_t k = 1 + edits_of.uniform(3); k > 0; --k)
        edits_of.apply();
      net.undo_to(p1);
      ASSERT_EQ(full_state(net), s1) << "round " << round;
      ++nested;
    }
    region_changes += net.number_of_regions() != regions0;
    if(edits_of.uniform(3) != 0) {
      net.undo_to(p0);
      ASSERT_EQ(full_state(net), s0) << "round " << round;
      for(std::size_t r : net.changed_regions())
        ASSERT_TRUE(net.has_region(r));
      for(std::size_t r : net.removed_regions())
        ASSERT_FALSE(net.has_region(r));
      ++undone;
    } else {
      ++kept;
    }
    net.end_undo();
    EXPECT_FALSE(net.is_recording_undo());
    ASSERT_EQ(net.canonical_region_labels(), net.region_labels_from_scratch()) << "round " << round;
  }
  expect_consistent(net);
  EXPECT_GT(undone, 150u);
  EXPECT_GT(kept, 50u);
  EXPECT_GT(nested, 100u);
  EXPECT_GT(region_changes, 50u); // the undone edits did split and merge regions
  // ids stay unique: new curves and regions never take an id an undo gave back
  const std::size_t p = net.begin_undo();
  const std::size_t id = net.add_curve(make_curve(edits_of.random_walk()));
  const std::vector<std::size_t> ids = net.curve_ids();
  net.undo_to(p);
  EXPECT_FALSE(net.has_curve(id));
  EXPECT_GT(net.add_curve(make_curve(edits_of.random_walk())), id);
  EXPECT_EQ(ids.back(), id);
  EXPECT_THROW(net.undo_to(net.begin_undo() + 1), std::out_of_range);
}

// ---------------------------------------------------------------- junctions

namespace {
struct Grid_net
{
  Grid g = make_grid(10, 10);
  Context ctx{g.mesh};
  Network net{ctx};
};
} // namespace

TEST(CurveNetworkJunctions, XCrossingAndDanglingEnds)
{
  Grid_net t;
  t.net.add_curve(make_curve(grid_row(t.g, 5, 1, 9)));
  t.net.add_curve(make_curve(grid_col(t.g, 5, 1, 9)));
  const auto j = t.net.junction_at(t.g.at(5, 5));
  EXPECT_EQ(j.valence, 4u);
  EXPECT_EQ(j.type, Junction_type::X_CROSSING);
  EXPECT_EQ(t.net.junction_at(t.g.at(1, 5)).type, Junction_type::DANGLING);
  EXPECT_EQ(t.net.junction_at(t.g.at(1, 5)).valence, 1u);
  EXPECT_FALSE(t.net.is_junction(t.g.at(3, 5))); // plain passage
  EXPECT_FALSE(t.net.is_junction(t.g.at(3, 3))); // not on the network
  const auto all = t.net.junctions();
  EXPECT_EQ(all.size(), 5u);
  const auto s = FR::summarize_network_topology(t.net);
  EXPECT_EQ(s.junctions.x_crossings, 1u);
  EXPECT_EQ(s.junctions.dangling, 4u);
  EXPECT_EQ(s.junctions.total(), 5u);
  EXPECT_EQ(s.flowlines, 2u);
  EXPECT_EQ(s.trim_curves, 0u);
  ASSERT_EQ(s.valence_histogram.size(), 5u);
  EXPECT_EQ(s.valence_histogram[1], 4u);
  EXPECT_EQ(s.valence_histogram[4], 1u);
  EXPECT_EQ(s.network_edges, 16u);
  EXPECT_EQ(s.regions.size(), 1u);
}

TEST(CurveNetworkJunctions, XFlowlineTrim)
{
  Grid_net t;
  t.net.add_curve(make_curve(grid_row(t.g, 5, 0, 10), Curve_kind::TRIM));
  t.net.add_curve(make_curve(grid_col(t.g, 5, 2, 8)));
  EXPECT_EQ(t.net.junction_at(t.g.at(5, 5)).type, Junction_type::X_FLOWLINE_TRIM);
  EXPECT_EQ(FR::summarize_network_topology(t.net).junctions.x_flowline_trim, 1u);
}

TEST(CurveNetworkJunctions, TFlowlineTrimAndTFlowlineFlowline)
{
  {
    Grid_net t;
    t.net.add_curve(make_curve(grid_row(t.g, 5, 0, 10), Curve_kind::TRIM));
    t.net.add_curve(make_curve(grid_col(t.g, 5, 5, 9)));
    const auto j = t.net.junction_at(t.g.at(5, 5));
    EXPECT_EQ(j.valence, 3u);
    EXPECT_EQ(j.type, Junction_type::T_FLOWLINE_TRIM);
  }
  {
    Grid_net t;
    t.net.add_curve(make_curve(grid_row(t.g, 5, 0, 10)));
    t.net.add_curve(make_curve(grid_col(t.g, 5, 9, 5))); // ends at (5,5), reversed path
    EXPECT_EQ(t.net.junction_at(t.g.at(5, 5)).type, Junction_type::T_FLOWLINE_FLOWLINE);
    const auto s = FR::summarize_network_topology(t.net);
    EXPECT_EQ(s.junctions.t_flowline_flowline, 1u);
    EXPECT_EQ(s.junctions.dangling, 3u); // (5,9) and the row's two ends on the (non-network) mesh border
  }
  {
    // A trim ending on a flowline is not a flowline T: OTHER.
    Grid_net t;
    t.net.add_curve(make_curve(grid_row(t.g, 5, 0, 10)));
    t.net.add_curve(make_curve(grid_col(t.g, 5, 5, 9), Curve_kind::TRIM));
    EXPECT_EQ(t.net.junction_at(t.g.at(5, 5)).type, Junction_type::OTHER);
  }
}

TEST(CurveNetworkJunctions, Valence2Joint)
{
  Grid_net t;
  t.net.add_curve(make_curve(grid_row(t.g, 5, 2, 5)));
  t.net.add_curve(make_curve(grid_col(t.g, 5, 5, 8)));
  const auto j = t.net.junction_at(t.g.at(5, 5));
  EXPECT_EQ(j.valence, 2u);
  EXPECT_EQ(j.type, Junction_type::VALENCE2);
  // An L turn inside one curve is a plain passage, not a joint.
  Grid_net u;
  std::vector<V> l = grid_row(u.g, 5, 2, 5);
  l.push_back(u.g.at(5, 6));
  u.net.add_curve(make_curve(l));
  EXPECT_FALSE(u.net.is_junction(u.g.at(5, 5)));
}

TEST(CurveNetworkJunctions, OtherCases)
{
  {
    // Three flowline ends (Y / T without a through curve).
    Grid_net t;
    t.net.add_curve(make_curve(grid_row(t.g, 5, 2, 5)));
    t.net.add_curve(make_curve(grid_row(t.g, 5, 8, 5)));
    t.net.add_curve(make_curve(grid_col(t.g, 5, 8, 5)));
    EXPECT_EQ(t.net.junction_at(t.g.at(5, 5)).valence, 3u);
    EXPECT_EQ(t.net.junction_at(t.g.at(5, 5)).type, Junction_type::OTHER);
  }
  {
    // Two curves touching at a vertex without crossing (non-interleaved).
    Grid_net t;
    t.net.add_curve(make_curve({t.g.at(4, 5), t.g.at(5, 5), t.g.at(5, 6)}));
    t.net.add_curve(make_curve({t.g.at(6, 5), t.g.at(5, 5), t.g.at(5, 4)}));
    EXPECT_EQ(t.net.junction_at(t.g.at(5, 5)).valence, 4u);
    EXPECT_EQ(t.net.junction_at(t.g.at(5, 5)).type, Junction_type::OTHER);
  }
  {
    // Two trims crossing.
    Grid_net t;
    t.net.add_curve(make_curve(grid_row(t.g, 5, 0, 10), Curve_kind::TRIM));
    t.net.add_curve(make_curve(grid_col(t.g, 5, 0, 10), Curve_kind::TRIM));
    EXPECT_EQ(t.net.junction_at(t.g.at(5, 5)).type, Junction_type::OTHER);
  }
  {
    // A pole where six meridian flowlines meet: valence 6.
    const Sphere s = make_sphere(12, 8);
    const Context ctx(s.mesh);
    Network net(ctx);
    for(int l = 0; l < 12; l += 2) {
      std::vector<V> p;
      for(int j = 0; j <= 4; ++j)
        p.push_back(s.at(l, j));
      net.add_curve(make_curve(p));
    }
    const auto j = net.junction_at(s.north());
    EXPECT_EQ(j.valence, 6u);
    EXPECT_EQ(j.type, Junction_type::OTHER);
    const auto sum = FR::summarize_network_topology(net);
    EXPECT_EQ(sum.junctions.other, 1u);
    EXPECT_EQ(sum.junctions.dangling, 6u);
    EXPECT_EQ(sum.valence_histogram[6], 1u);
  }
}

TEST(CurveNetworkJunctions, CrossingMadeOfTwoEnds)
{
  // A flowline passing (5,5) and two flowline pieces ending there from opposite
  // sides: a valence-4 crossing of two lines.
  Grid_net t;
  t.net.add_curve(make_curve(grid_row(t.g, 5, 1, 9)));
  t.net.add_curve(make_curve(grid_col(t.g, 5, 1, 5)));
  t.net.add_curve(make_curve(grid_col(t.g, 5, 9, 5)));
  EXPECT_EQ(t.net.junction_at(t.g.at(5, 5)).type, Junction_type::X_CROSSING);
  // The same pieces meeting a trim.
  Grid_net u;
  u.net.add_curve(make_curve(grid_row(u.g, 5, 0, 10), Curve_kind::TRIM));
  u.net.add_curve(make_curve(grid_col(u.g, 5, 1, 5)));
  u.net.add_curve(make_curve(grid_col(u.g, 5, 9, 5)));
  EXPECT_EQ(u.net.junction_at(u.g.at(5, 5)).type, Junction_type::X_FLOWLINE_TRIM);
}

TEST(CurveNetworkJunctions, NamesAndSummaryOfClosedLoops)
{
  EXPECT_STREQ(FR::to_string(Junction_type::X_CROSSING), "x_crossings");
  EXPECT_STREQ(FR::to_string(Junction_type::X_FLOWLINE_TRIM), "x_flowline_trim");
  EXPECT_STREQ(FR::to_string(Junction_type::T_FLOWLINE_TRIM), "t_flowline_trim");
  EXPECT_STREQ(FR::to_string(Junction_type::T_FLOWLINE_FLOWLINE), "t_flowline_flowline");
  EXPECT_STREQ(FR::to_string(Junction_type::VALENCE2), "valence2");
  EXPECT_STREQ(FR::to_string(Junction_type::DANGLING), "dangling");
  EXPECT_STREQ(FR::to_string(Junction_type::OTHER), "other");
  EXPECT_STREQ(FR::to_string(Curve_kind::TRIM), "trim");
  EXPECT_STREQ(FR::to_string(Curve_kind::FLOWLINE), "flowline");

  FR::shapes::Torus_parameters tp;
  tp.meridians = 12;
  tp.parallels = 6;
  const Mesh mesh = FR::shapes::make_torus(tp);
  const Context ctx(mesh);
  Network net(ctx);
  for(int i : {0, 4, 8})
    net.add_curve(torus_meridian(tp, i));
  net.add_curve(torus_parallel(tp, 0, Curve_kind::TRIM));
  const auto s = FR::summarize_network_topology(net);
  EXPECT_EQ(s.curves, 4u);
  EXPECT_EQ(s.closed_curves, 4u);
  EXPECT_EQ(s.closed_flowlines, 3u);
  EXPECT_EQ(s.closed_trim_curves, 1u);
  EXPECT_EQ(s.junctions.x_flowline_trim, 3u);
  EXPECT_EQ(s.junctions.total(), 3u);
  EXPECT_EQ(s.regions.size(), 3u);
}
