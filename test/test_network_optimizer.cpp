// SPDX-License-Identifier: GPL-3.0-or-later
// Network_optimizer (thesis chapter 7, Algorithm 2) on generated shapes: the
// d_c constraint checked from the network itself, junction hygiene, resolution
// control, simplification ratio, ablation traits and a user-written traits class.
#include <CGAL/FlowRep/Curve_network.h>
#include <CGAL/FlowRep/Mesh_context.h>
#include <CGAL/FlowRep/Network_optimizer.h>
#include <CGAL/FlowRep/descriptiveness.h>
#include <CGAL/FlowRep/generate_shapes.h>

#include <gtest/gtest.h>

#include <cstddef>
#include <cstdio>
#include <cstdlib>
#include <set>
#include <vector>

namespace FR = CGAL::FlowRep;
using FR::shapes::Mesh;
using Context = FR::Mesh_context<Mesh>;
using Network = FR::Curve_network<Mesh>;
using vertex_descriptor = Mesh::Vertex_index;

namespace {

/// A candidate flowline as the flowline stage hands it over.
struct Test_flowline
{
  std::vector<vertex_descriptor> vertices;
  bool closed = true;
  std::size_t strand = 0;
};

struct No_trim
{
  std::vector<vertex_descriptor> vertices;
  bool closed = false;
};

/// The torus' principal-curvature loops: meridians (strand 0) and parallels (strand 1).
std::vector<Test_flowline> torus_flowlines(const FR::shapes::Torus_parameters& tp)
{
  std::vector<Test_flowline> out;
  for(int i = 0; i < tp.meridians; ++i) {
    Test_flowline f;
    f.strand = 0;
    for(int j = 0; j < tp.parallels; ++j)
      f.vertices.push_back(vertex_descriptor(std::size_t(j + i * tp.parallels)));
    out.push_back(f);
  }
  for(int j = 0; j < tp.parallels; ++j) {
    Test_flowline f;
    f.strand = 1;
    for(int i = 0; i < tp.meridians; ++i)
      f.vertices.push_back(vertex_descriptor(std::size_t(j + i * tp.parallels)));
    out.push_back(f);
  }
  return out;
}

FR::shapes::Torus_parameters small_torus()
{
  FR::shapes::Torus_parameters tp;
  tp.meridians = 48;
  tp.parallels = 16;
  return tp;
}

/// Recomputes every region's d_c from the network (fresh probes, no cache).
double max_error_from_network(const Network& net, const std::vector<Test_flowline>& fl)
{
  std::vector<FR::Network_curve<Mesh>> probes;
  for(const auto& f : fl) {
    FR::Network_curve<Mesh> c;
    c.vertices = f.vertices;
    c.closed = f.closed;
    c.strand = f.strand;
    probes.push_back(c);
  }
  const FR::Flowline_probes<Mesh> pr(net.context(), probes);
  double m = 0;
  for(std::size_t r : net.region_ids())
    m = (std::max)(m, FR::cycle_descriptiveness(net, r, pr));
  return m;
}

std::size_t count_flowlines(const Network& net)
{
  std::size_t n = 0;
  for(std::size_t id : net.curve_ids())
    n += net.curve(id).kind == FR::Curve_kind::FLOWLINE ? 1 : 0;
  return n;
}

template <class Traits = FR::Descriptive_network_traits>
FR::Network_optimizer_report optimize_torus(double dmax, Network& net, const std::vector<Test_flowline>& fl,
                                            std::set<std::vector<std::size_t>>* signature = nullptr,
                                            bool coarse_to_fine = false)
{
  FR::Network_optimizer_options op;
  op.d_max = dmax;
  op.coarse_to_fine_fallback = coarse_to_fine;
  FR::Network_optimizer<Mesh, Traits> opt(net.context(), net, fl, op);
  const auto rep = opt.run(std::vector<No_trim>());
  if(signature)
    for(std::size_t id : net.curve_ids()) {
      std::vector<std::size_t> vs;
      for(auto v : net.curve(id).vertices)
        vs.push_back(std::size_t(v));
      std::sort(vs.begin(), vs.end());
      signature->insert(vs);
    }
  return rep;
}

/// A minimal user-written model of NetworkOptimizerTraits: longest flowlines go first,
/// and nothing shorter than 10 vertices is ever removed.
struct Longest_first_traits
{
  template <class M>
  double cost(const M& m) const
  {
    return m.length();
  }
  template <class M>
  bool allow_removal(const M& m) const
  {
    return m.number_of_vertices() >= 10;
  }
};

} // namespace

TEST(NetworkOptimizer, TorusAtTwentyDegrees)
{
  const auto tp = small_torus();
  const Mesh mesh = FR::shapes::make_torus(tp);
  const Context ctx(mesh);
  Network net(ctx);
  const auto fl = torus_flowlines(tp);
  const auto rep = optimize_torus(20.0, net, fl);

  // the dense network: everything (no single loop splits a torus, DESIGN §3.11)
  EXPECT_EQ(rep.dense_flowlines, fl.size());
  EXPECT_TRUE(rep.refinement_complete);
  // every region below d_max, from the network itself
  EXPECT_LT(max_error_from_network(net, fl), 20.0);
  EXPECT_TRUE(rep.regions_above_threshold.empty());
  // only closed loops, only X-crossings, at most 16 curves
  const std::size_t n = count_flowlines(net);
  EXPECT_GE(n, 2u);
  EXPECT_LE(n, 16u);
  for(std::size_t id : net.curve_ids())
    EXPECT_TRUE(net.curve(id).closed);
  for(const auto& j : net.junctions()) {
    EXPECT_EQ(j.type, FR::Junction_type::X_CROSSING);
    EXPECT_NE(j.type, FR::Junction_type::DANGLING);
    EXPECT_NE(j.type, FR::Junction_type::VALENCE2);
  }
  // simplification at most halves the dense network
  EXPECT_LE(2 * n, rep.dense_flowlines);
  // phases reported in order
  ASSERT_EQ(rep.phases.size(), 6u);
  EXPECT_EQ(rep.phases[1].phase, FR::Optimizer_phase::REFINEMENT);
  EXPECT_EQ(rep.phases[1].flowlines, rep.dense_flowlines);
  EXPECT_EQ(rep.phases.back().flowlines, n);
}

TEST(NetworkOptimizer, TorusCoarseToFineAddsFewerLoopsAndCoversEveryRegion)
{
  const auto tp = small_torus();
  const Mesh mesh = FR::shapes::make_torus(tp);
  const Context ctx(mesh);
  Network net(ctx);
  const auto fl = torus_flowlines(tp);
  const auto rep = optimize_torus(20.0, net, fl, nullptr, true);
  EXPECT_LT(rep.dense_flowlines, fl.size()); // only part of the crossing loops
  EXPECT_TRUE(rep.refinement_complete);
  EXPECT_LT(max_error_from_network(net, fl), 20.0);
  const std::size_t n = count_flowlines(net);
  EXPECT_GE(n, 2u);
  EXPECT_LE(n, 16u);
  for(std::size_t id : net.curve_ids())
    EXPECT_TRUE(net.curve(id).closed);
}

TEST(NetworkOptimizer, ResolutionControlOnTorus)
{
  const auto tp = small_torus();
  const Mesh mesh = FR::shapes::make_torus(tp);
  const Context ctx(mesh);
  const auto fl = torus_flowlines(tp);
  std::size_t counts[3];
  const double dmax[3] = {10.0, 20.0, 30.0};
  for(int k = 0; k < 3; ++k) {
    Network net(ctx);
    optimize_torus(dmax[k], net, fl);
    counts[k] = count_flowlines(net);
    if(std::getenv("FLOWREP_DEBUG")) {
      std::printf("dmax %g:", dmax[k]);
      for(std::size_t id : net.curve_ids()) {
        const auto& c = net.curve(id);
        const std::size_t a = std::size_t(c.vertices[0]), b = std::size_t(c.vertices[1]);
        if(b == a + 1) std::printf(" M%zu", a / std::size_t(tp.parallels));
        else std::printf(" P%zu", a % std::size_t(tp.parallels));
      }
      std::printf("  maxerr %.2f\n", max_error_from_network(net, fl));
    }
    EXPECT_LT(max_error_from_network(net, fl), dmax[k]);
  }
  RecordProperty("flowlines_10", int(counts[0]));
  RecordProperty("flowlines_20", int(counts[1]));
  RecordProperty("flowlines_30", int(counts[2]));
  EXPECT_LE(counts[2], counts[0]);
  EXPECT_LE(counts[1], counts[0]);
}

TEST(NetworkOptimizer, AblationTraitsDifferAndKeepTheConstraint)
{
  const auto tp = small_torus();
  const Mesh mesh = FR::shapes::make_torus(tp);
  const Context ctx(mesh);
  const auto fl = torus_flowlines(tp);
  std::set<std::vector<std::size_t>> a, b, c;
  Network na(ctx), nb(ctx), nc(ctx);
  optimize_torus<FR::Descriptive_network_traits>(20.0, na, fl, &a);
  optimize_torus<FR::Projectivity_only_traits>(20.0, nb, fl, &b);
  optimize_torus<FR::Dominance_only_traits>(20.0, nc, fl, &c);
  EXPECT_LT(max_error_from_network(na, fl), 20.0);
  EXPECT_LT(max_error_from_network(nb, fl), 20.0);
  EXPECT_LT(max_error_from_network(nc, fl), 20.0);
  EXPECT_TRUE(a != b || a != c || b != c);
  EXPECT_NE(b, c);
}

TEST(NetworkOptimizer, UserWrittenTraits)
{
  const auto tp = small_torus();
  const Mesh mesh = FR::shapes::make_torus(tp);
  const Context ctx(mesh);
  Network net(ctx);
  const auto fl = torus_flowlines(tp);
  const auto rep = optimize_torus<Longest_first_traits>(20.0, net, fl);
  EXPECT_LT(max_error_from_network(net, fl), 20.0);
  EXPECT_GT(rep.removals, 0u);
  EXPECT_LT(count_flowlines(net), fl.size());
}

TEST(NetworkOptimizer, NoCandidatesLeavesTheTorusUncoveredAndSaysSo)
{
  const auto tp = small_torus();
  const Mesh mesh = FR::shapes::make_torus(tp);
  const Context ctx(mesh);
  Network net(ctx);
  const std::vector<Test_flowline> none;
  const auto rep = optimize_torus(20.0, net, none);
  EXPECT_FALSE(rep.refinement_complete);
  ASSERT_EQ(rep.regions_above_threshold.size(), 1u);
  EXPECT_EQ(rep.regions_above_threshold[0].reason, "no flowline left to add");
  EXPECT_EQ(rep.regions_above_threshold[0].faces, ctx.number_of_faces());
}
