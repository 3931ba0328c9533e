// SPDX-License-Identifier: GPL-3.0-or-later
// internal::Network_optimizer (thesis chapter 7, Algorithm 2) on generated shapes: the
// d_c constraint checked from the network itself, junction hygiene, resolution
// control, simplification ratio, ablation traits and a user-written traits class.
#include <CGAL/FlowRep/Curve_network.h>
#include <CGAL/FlowRep/Mesh_context.h>
#include <CGAL/FlowRep/internal/Network_optimizer.h>
#include <CGAL/FlowRep/descriptiveness.h>
#include <flowrep_shapes/generate_shapes.h>
#include <flowrep_shapes/test_shapes.h>
#include <CGAL/FlowRep/IO/network_summary_json.h>
#include <CGAL/FlowRep/internal/worker_pool.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstddef>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <memory>
#include <mutex>
#include <set>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

namespace FR = CGAL::FlowRep;
using FR::shapes::Mesh;
using Context = FR::Mesh_context<Mesh>;
using Network = FR::Curve_network<Mesh>;
using vertex_descriptor = Mesh::Vertex_index;
// the optimizer options plus d_max (in the pipeline: Curve_network_options::d_max)
using Settings = FR::internal::Optimizer_settings;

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
  Settings op;
  op.d_max = dmax;
  op.coarse_to_fine_fallback = coarse_to_fine;
  FR::internal::Network_optimizer<Mesh, Traits> opt(net.context(), net, fl, op.d_max, op);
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

/// Every test starts from the small torus, its context and its principal-curvature loops
/// (a fixture: the context refers to the mesh, so it is never copied).
class NetworkOptimizer : public ::testing::Test
{
protected:
  const FR::shapes::Torus_parameters tp = small_torus();
  const Mesh mesh = FR::shapes::make_torus(tp);
  const Context ctx{mesh};
  const std::vector<Test_flowline> fl = torus_flowlines(tp);
};

TEST_F(NetworkOptimizer, TorusAtTwentyDegrees)
{
  Network net(ctx);
  const auto rep = optimize_torus(20.0, net, fl);

  // the dense network: everything (no single loop splits a torus,
  // doc/design_decisions.md, "Network optimizer")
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
  EXPECT_EQ(rep.phases[1].phase, FR::Pipeline_stage::REFINEMENT);
  EXPECT_EQ(rep.phases[1].flowlines, rep.dense_flowlines);
  EXPECT_EQ(rep.phases.back().flowlines, n);
}

TEST_F(NetworkOptimizer, TorusCoarseToFineAddsFewerLoopsAndCoversEveryRegion)
{
  Network net(ctx);
  const auto rep = optimize_torus(20.0, net, fl, nullptr, true);
  EXPECT_LT(rep.dense_flowlines, fl.size()); // only part of the crossing loops
  EXPECT_TRUE(rep.refinement_complete);
  EXPECT_LT(max_error_from_network(net, fl), 20.0);
  const std::size_t n = count_flowlines(net);
  EXPECT_GE(n, 2u);
  EXPECT_LE(n, 16u);
  EXPECT_LE(2 * n, rep.dense_flowlines); // the extra levels leave the simplification a choice
  for(std::size_t id : net.curve_ids())
    EXPECT_TRUE(net.curve(id).closed);
}

TEST_F(NetworkOptimizer, ResolutionControlOnTorus)
{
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

TEST_F(NetworkOptimizer, AblationTraitsDifferAndKeepTheConstraint)
{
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

TEST_F(NetworkOptimizer, UserWrittenTraits)
{
  Network net(ctx);
  const auto rep = optimize_torus<Longest_first_traits>(20.0, net, fl);
  EXPECT_LT(max_error_from_network(net, fl), 20.0);
  EXPECT_GT(rep.removals, 0u);
  EXPECT_LT(count_flowlines(net), fl.size());
}

TEST_F(NetworkOptimizer, NoCandidatesLeavesTheTorusUncoveredAndSaysSo)
{
  Network net(ctx);
  const std::vector<Test_flowline> none;
  const auto rep = optimize_torus(20.0, net, none);
  EXPECT_FALSE(rep.refinement_complete);
  ASSERT_EQ(rep.regions_above_threshold.size(), 1u);
  EXPECT_EQ(rep.regions_above_threshold[0].reason, "no flowline left to add");
  EXPECT_EQ(rep.regions_above_threshold[0].faces, ctx.number_of_faces());
}

// ------------------------------------------------------------------------------
// §7.2.2 composites, §7.2.3 parallel pairs, swaps and iteration caps, driven by
// hand-made candidate flowlines on the small torus (meridians: strand 0).

namespace {

/// Meridians closed (strand 0); every parallel as two open halves (strand 1) that
/// meet at meridians 0 and M/2 with opposite tangents.
std::vector<Test_flowline> torus_with_split_parallels(const FR::shapes::Torus_parameters& tp)
{
  std::vector<Test_flowline> out;
  for(const auto& f : torus_flowlines(tp))
    if(f.strand == 0)
      out.push_back(f);
  const int half = tp.meridians / 2;
  for(int j = 0; j < tp.parallels; ++j)
    for(int k = 0; k < 2; ++k) {
      Test_flowline f;
      f.strand = 1;
      f.closed = false;
      for(int i = k * half; i <= (k + 1) * half; ++i)
        f.vertices.push_back(vertex_descriptor(std::size_t(j + (i % tp.meridians) * tp.parallels)));
      out.push_back(f);
    }
  return out;
}

/// The candidates `fls` given to optimizer state `st`, then refinement rounds
/// until every region is covered or nothing more can be added.
template <class State>
void refine_state(State& st, const std::vector<Test_flowline>& fls)
{
  for(const auto& f : fls)
    st.add_candidate(f.vertices, f.closed, int(f.strand));
  st.finish_candidates();
  for(std::vector<std::size_t> u = st.uncovered_regions(); !u.empty() && st.refine_once(u) > 0;
      u = st.uncovered_regions()) {
  }
}

/// Initialisation without trim curves, then the refinement (the dense network).
template <class Opt>
const FR::Network_optimizer_report& initialize_and_refine(Opt& opt)
{
  opt.initialize(std::vector<No_trim>());
  opt.refine();
  return opt.report();
}

template <class Opt>
std::vector<std::size_t> open_flowlines(const Opt& opt)
{
  std::vector<std::size_t> out;
  for(std::size_t w : opt.state().flowline_ids())
    if(!opt.state().curve(w).closed)
      out.push_back(w);
  return out;
}

} // namespace

TEST_F(NetworkOptimizer, CompositesOfSplitParallels)
{
  Network net(ctx);
  const auto split = torus_with_split_parallels(tp);
  Settings op;
  op.coarse_to_fine_fallback = false; // the dense network holds every half
  FR::internal::Network_optimizer<Mesh> opt(ctx, net, split, op.d_max, op);
  initialize_and_refine(opt);
  const std::vector<std::size_t> halves = open_flowlines(opt);
  ASSERT_EQ(halves.size(), std::size_t(2 * tp.parallels)); // every half spans the meridian strips

  std::map<std::size_t, double> alone;
  for(std::size_t w : halves)
    alone[w] = opt.cost({w});
  const auto chains = opt.build_composites();
  // the two halves of every parallel form one closed composite
  ASSERT_EQ(chains.size(), std::size_t(tp.parallels));
  for(const auto& ch : chains) {
    ASSERT_EQ(ch.size(), 2u);
    const auto& a = opt.state().curve(ch[0]).vertices;
    const auto& b = opt.state().curve(ch[1]).vertices;
    EXPECT_TRUE((a.front() == b.front() && a.back() == b.back()) || (a.front() == b.back() && a.back() == b.front()));
    // interior ends get endiness 0: both ends of each half lose their 60
    // (doc/design_decisions.md, "Network model and measures")
    for(std::size_t w : ch)
      EXPECT_NEAR(opt.cost({w}), alone[w] - 120.0, 1e-9);
    // the composite is a closed loop: no endiness at all
    EXPECT_LT(opt.cost(ch), alone[ch[0]] + alone[ch[1]] - 239.0);
  }

  opt.simplify();
  const auto& rep = opt.report();
  EXPECT_EQ(rep.composites, std::size_t(tp.parallels));
  EXPECT_GT(rep.removals, 0u);
  EXPECT_LT(max_error_from_network(net, fl), op.d_max);
  // composites were removed whole: no parallel is left as a lone half
  std::map<std::size_t, int> halves_per_parallel;
  for(std::size_t w : open_flowlines(opt))
    ++halves_per_parallel[std::size_t(opt.state().curve(w).vertices.front()) % std::size_t(tp.parallels)];
  for(const auto& kv : halves_per_parallel)
    EXPECT_EQ(kv.second, 2) << "parallel " << kv.first;
  for(const auto& j : net.junctions()) {
    EXPECT_NE(j.type, FR::Junction_type::DANGLING);
    EXPECT_NE(j.type, FR::Junction_type::VALENCE2);
  }
  if(std::getenv("FLOWREP_DEBUG"))
    std::printf("composites: removals %zu rejected %zu flowlines %zu open %zu\n", rep.removals,
                rep.rejected_removals, opt.state().number_of_flowlines(), open_flowlines(opt).size());
}

namespace {

Test_flowline meridian(const FR::shapes::Torus_parameters& tp, int i)
{
  return torus_flowlines(tp)[std::size_t(i)];
}
Test_flowline parallel(const FR::shapes::Torus_parameters& tp, int j)
{
  return torus_flowlines(tp)[std::size_t(tp.meridians + j)];
}

/// A 20-degree torus network (as `TorusAtTwentyDegrees` finds it) plus meridian 4,
/// one edge beside meridian 3: a close parallel pair the simplification never made.
std::vector<Test_flowline> torus_with_close_pair(const FR::shapes::Torus_parameters& tp)
{
  std::vector<Test_flowline> fl;
  for(int i : {3, 4, 17, 20, 34})
    fl.push_back(meridian(tp, i));
  for(int j : {2, 6, 12})
    fl.push_back(parallel(tp, j));
  return fl;
}

bool has_meridian(const Network& net, const FR::shapes::Torus_parameters& tp, int i)
{
  const Test_flowline m = meridian(tp, i);
  for(std::size_t id : net.curve_ids())
    if(net.curve(id).vertices.size() == m.vertices.size() &&
       std::set<vertex_descriptor>(net.curve(id).vertices.begin(), net.curve(id).vertices.end()) ==
           std::set<vertex_descriptor>(m.vertices.begin(), m.vertices.end()))
      return true;
  return false;
}

} // namespace

TEST_F(NetworkOptimizer, ParallelPairCleanupRemovesOneOfACloseParallelPair)
{
  Network net(ctx);
  Settings op;
  op.max_queue_pops_per_flowline = 1; // stop the simplification early: close pairs are left
  op.parallel_pair_keeps_d_max = false; // the rule of §7.2.3: up to 20 % above d_max
  FR::internal::Network_optimizer<Mesh> opt(ctx, net, fl, op.d_max, op);
  initialize_and_refine(opt);
  opt.simplify();
  const std::size_t before = count_flowlines(net);
  opt.clean_up_parallel_pairs();
  const auto& rep = opt.report();
  if(std::getenv("FLOWREP_DEBUG"))
    std::printf("parallel: before %zu removals %zu kept %zu faces %zu\n", before, rep.parallel_removals,
                rep.parallel_pairs_kept, rep.parallel_cleanup_faces.size());
  EXPECT_GE(rep.parallel_removals, 1u);
  EXPECT_EQ(count_flowlines(net), before - rep.parallel_removals);
  ASSERT_FALSE(rep.parallel_cleanup_faces.empty());
  opt.shorten_final();
  // the merged regions: listed, and d_c < 1.2 d_max, from the network itself
  EXPECT_LT(max_error_from_network(net, fl), 1.2 * op.d_max);
  std::set<std::size_t> merged;
  for(std::size_t f : rep.parallel_cleanup_faces)
    merged.insert(opt.state().region_of_face_index(f));
  for(std::size_t r : merged)
    EXPECT_LT(opt.region_error(r), 1.2 * op.d_max);
  for(const auto& n : rep.regions_above_threshold) {
    EXPECT_EQ(n.reason, "parallel-pair clean-up");
    EXPECT_TRUE(merged.count(opt.state().region_of_face_index(n.representative_face)));
    EXPECT_LT(n.error, 1.2 * op.d_max);
  }
  const auto* ph = rep.phase(FR::Pipeline_stage::PARALLEL_PAIR_CLEANUP);
  ASSERT_NE(ph, nullptr);
  EXPECT_FALSE(ph->hit_cap);
  // by default the clean-up keeps every region below d_max (Eq. 4.1)
  Network net2(ctx);
  Settings op2;
  op2.max_queue_pops_per_flowline = 1;
  FR::internal::Network_optimizer<Mesh> opt2(ctx, net2, fl, op2.d_max, op2);
  initialize_and_refine(opt2);
  opt2.simplify();
  opt2.clean_up_parallel_pairs();
  opt2.shorten_final();
  EXPECT_TRUE(opt2.report().regions_above_threshold.empty());
  EXPECT_LT(max_error_from_network(net2, fl), op2.d_max);
}

TEST_F(NetworkOptimizer, ParallelPairWithAnUnfixableEndIsKept)
{
  // The optimizer's probes are the 8 loops only, so its d_c of the big regions is
  // coarse: d_max 90 keeps them all covered and leaves meridians 3 / 4 the only
  // close pair. Without the stub the clean-up removes one of them; with a fixed
  // (trim-like) stub from meridian 3 to meridian 4 along parallel 9, removing
  // either would leave the stub's end dangling, which no shortening can fix.
  const auto close_pair = torus_with_close_pair(tp);
  Settings op;
  op.d_max = 90;
  for(bool with_stub : {false, true}) {
    Network net(ctx);
    if(with_stub) {
      FR::Network_curve<Mesh> stub;
      stub.kind = FR::Curve_kind::TRIM;
      stub.closed = false;
      stub.vertices = {vertex_descriptor(std::size_t(9 + 3 * tp.parallels)),
                       vertex_descriptor(std::size_t(9 + 4 * tp.parallels))};
      net.add_curve(stub);
    }
    FR::internal::Network_optimizer<Mesh> opt(ctx, net, close_pair, op.d_max, op);
    // Nothing splits a torus: every loop goes in (doc/design_decisions.md,
    // "Network optimizer").
    initialize_and_refine(opt);
    ASSERT_EQ(count_flowlines(net), close_pair.size());
    ASSERT_TRUE(opt.report().refinement_complete);
    opt.clean_up_parallel_pairs();
    const auto& rep = opt.report();
    EXPECT_EQ(rep.parallel_removals, with_stub ? 0u : 1u) << "stub " << with_stub;
    EXPECT_EQ(rep.parallel_pairs_kept, with_stub ? 1u : 0u) << "stub " << with_stub;
    EXPECT_EQ(has_meridian(net, tp, 3) && has_meridian(net, tp, 4), with_stub);
    EXPECT_TRUE(has_meridian(net, tp, 3) || has_meridian(net, tp, 4));
    EXPECT_EQ(rep.parallel_cleanup_faces.empty(), with_stub);
  }
}

TEST_F(NetworkOptimizer, EveryCapIsReportedWhenHit)
{
  // The flag of phase p in the report, checked to be the one network.json gets
  // (`optimizer.phases[].hit_cap`, and `optimizer.hit_cap` for any phase).
  auto flag = [](const FR::Network_optimizer_report& r, FR::Pipeline_stage p) {
    const auto* s = r.phase(p);
    const bool in_report = s != nullptr && s->hit_cap;
    const auto j = FR::optimizer_report_to_json(r);
    EXPECT_EQ(j.at("hit_cap").get<bool>(), r.hit_cap());
    bool in_json = false;
    for(const auto& e : j.at("phases"))
      if(e.at("phase").get<std::string>() == FR::phase_json_name(p))
        in_json = in_json || e.at("hit_cap").get<bool>();
    EXPECT_EQ(in_json, in_report) << FR::stage_name(p);
    return in_report;
  };
  { // defaults: no cap reached
    Network net(ctx);
    const auto rep = optimize_torus(20.0, net, fl);
    EXPECT_FALSE(rep.hit_cap());
    EXPECT_FALSE(FR::optimizer_report_to_json(rep).at("hit_cap").get<bool>());
    for(const auto& s : rep.phases)
      EXPECT_FALSE(flag(rep, s.phase)) << FR::stage_name(s.phase);
  }
  { // one queue pop per item: the queue is left non-empty
    Network net(ctx);
    Settings op;
    op.max_queue_pops_per_flowline = 1;
    FR::internal::Network_optimizer<Mesh> opt(ctx, net, fl, op.d_max, op);
    const auto& rep = opt.run(std::vector<No_trim>());
    EXPECT_TRUE(flag(rep, FR::Pipeline_stage::SIMPLIFICATION));
    EXPECT_TRUE(rep.hit_cap());
    EXPECT_LT(max_error_from_network(net, fl), 20.0); // stopping early keeps the constraint
  }
  { // refinement: one round cannot cover a torus from meridians and parallels alone? it can;
    // zero rounds cannot
    Network net(ctx);
    Settings op;
    op.max_refinement_rounds = 0;
    FR::internal::Network_optimizer<Mesh> opt(ctx, net, fl, op.d_max, op);
    const auto& rep = opt.run(std::vector<No_trim>());
    EXPECT_TRUE(flag(rep, FR::Pipeline_stage::REFINEMENT));
    EXPECT_FALSE(rep.refinement_complete);
  }
  { // parallel-pair clean-up with no round allowed, on the close pair that it removes otherwise
    Network net(ctx);
    Settings op;
    op.max_parallel_cleanup_rounds_per_flowline = 0;
    const auto pair = torus_with_close_pair(tp);
    FR::internal::Network_optimizer<Mesh> opt(ctx, net, pair, op.d_max, op);
    initialize_and_refine(opt);
    opt.clean_up_parallel_pairs();
    EXPECT_TRUE(flag(opt.report(), FR::Pipeline_stage::PARALLEL_PAIR_CLEANUP));
    EXPECT_EQ(opt.report().parallel_removals, 0u);
  }
  { // local optimisation with no pass allowed
    Network net(ctx);
    Settings op;
    op.max_local_optimization_passes = 0;
    FR::internal::Network_optimizer<Mesh> opt(ctx, net, fl, op.d_max, op);
    const auto& rep = opt.run(std::vector<No_trim>());
    EXPECT_TRUE(flag(rep, FR::Pipeline_stage::LOCAL_OPTIMIZATION));
    EXPECT_EQ(rep.swaps, 0u);
    EXPECT_FALSE(flag(rep, FR::Pipeline_stage::FINAL_SHORTENING));
  }
}

// The refinement flag means "stopped with regions left uncovered", not "used all
// its rounds": with exactly the rounds a full refinement needs it stays down, with
// one round fewer it goes up, and either way the network.json object says the same.
TEST_F(NetworkOptimizer, RefinementCapIsReportedOnlyWhenItStopsTheRefinement)
{
  auto refine = [&](std::size_t rounds) {
    Network net(ctx);
    Settings op;
    op.d_max = 20;
    op.max_refinement_rounds = rounds;
    FR::internal::Network_optimizer<Mesh> opt(ctx, net, fl, op.d_max, op);
    return initialize_and_refine(opt);
  };
  const auto full = refine(FR::Network_optimizer_options().max_refinement_rounds);
  ASSERT_TRUE(full.refinement_complete);
  ASSERT_GE(full.refinement_rounds, 1u);
  const auto exact = refine(full.refinement_rounds);
  const auto* s = exact.phase(FR::Pipeline_stage::REFINEMENT);
  ASSERT_NE(s, nullptr);
  EXPECT_TRUE(exact.refinement_complete);
  EXPECT_FALSE(s->hit_cap);
  EXPECT_FALSE(FR::optimizer_report_to_json(exact).at("hit_cap").get<bool>());
  const auto short_by_one = refine(full.refinement_rounds - 1);
  s = short_by_one.phase(FR::Pipeline_stage::REFINEMENT);
  ASSERT_NE(s, nullptr);
  EXPECT_FALSE(short_by_one.refinement_complete);
  EXPECT_TRUE(s->hit_cap);
  EXPECT_TRUE(FR::optimizer_report_to_json(short_by_one).at("hit_cap").get<bool>());
}

// The simplification and the swaps evaluate D(f) of a single flowline by a
// virtual merge (Region_view, no network edit); it must equal the value from
// removing the flowline tentatively, and must not touch the network. The
// removals below also check (CGAL assertions, sanitizer build) that the
// content sums a removal gives its merged regions equal their faces' sums.
TEST_F(NetworkOptimizer, VirtualDominanceMatchesTentativeRemoval)
{
  Network net(ctx);
  Settings op;
  op.coarse_to_fine_fallback = false; // every loop: one region per face
  FR::internal::Optimizer_network_state<Mesh, CGAL::Default, CGAL::Default> st(ctx, net, op.d_max, op);
  refine_state(st, fl);
  ASSERT_EQ(st.number_of_flowlines(), fl.size());
  auto compare_all = [&](const char* when) {
    std::size_t positive = 0;
    for(std::size_t w : st.flowline_ids()) {
      const std::size_t ops = net.operation_count(), regions = net.number_of_regions();
      const double virtual_d = st.dominance_error({w});
      EXPECT_EQ(net.operation_count(), ops) << when;
      EXPECT_EQ(net.number_of_regions(), regions) << when;
      EXPECT_NEAR(virtual_d, st.removal_dominance_error({w}), 1e-9) << when << " flowline " << w;
      // that tentative removal was rolled back: what was prepared for w before it holds again
      EXPECT_EQ(st.dominance_error({w}), virtual_d) << when << " flowline " << w << " after a rollback";
      positive += virtual_d > 0 ? 1 : 0;
    }
    EXPECT_GT(positive, 0u) << when; // not trivially zero
  };
  compare_all("dense");
  // coarser regions: drop every other loop of each strand
  std::size_t k = 0;
  for(std::size_t w : st.flowline_ids())
    if(k++ % 2 == 0)
      st.try_remove({w}, nullptr);
  ASSERT_LT(st.number_of_flowlines(), fl.size());
  compare_all("after removals");
}

// Optimizer_measures keeps the d_c and the content sums of a region by (id,
// stamp), in a table by id (the stamp seen last) in front of a map of every
// (id, stamp): an edit that keeps a region's id gives it a new stamp, an undo
// gives the old one back. Either way the cached values must be those of the
// region as it is, i.e. what measures with empty caches compute.
TEST_F(NetworkOptimizer, RegionCachesFollowStampsThroughEditsAndUndo)
{
  using Measures = FR::internal::Optimizer_measures<Mesh, CGAL::Default, CGAL::Default>;
  Settings op;
  Network net(ctx);
  auto loop = [&](std::size_t i) {
    FR::Network_curve<Mesh> c;
    c.kind = FR::Curve_kind::FLOWLINE;
    c.vertices = fl[i].vertices;
    c.closed = true;
    c.strand = fl[i].strand;
    return c;
  };
  const std::size_t m = std::size_t(tp.meridians), p = std::size_t(tp.parallels);
  for(std::size_t i : {std::size_t(0), m / 2, m, m + p / 2}) // two meridians, two parallels
    net.add_curve(loop(i));
  auto make_measures = [&] {
    auto ms = std::make_unique<Measures>(ctx, net, op);
    std::vector<std::vector<vertex_descriptor>> paths;
    std::vector<bool> closed;
    std::vector<int> strands;
    for(const auto& f : fl) {
      paths.push_back(f.vertices);
      closed.push_back(f.closed);
      strands.push_back(int(f.strand));
    }
    ms->set_probes(paths, closed, strands);
    return ms;
  };
  using Sums = Measures::Content_sums;
  auto sums = [&](Measures& ms, std::size_t r) {
    const std::vector<std::size_t> one{r};
    return ms.merged_content_sums(Measures::index_range(one), {}, {});
  };
  const auto cached = make_measures();
  std::map<std::size_t, std::pair<double, Sums>> before; // region id -> (d_c, sums)
  for(std::size_t r : net.region_ids())
    before[r] = {cached->region_error(r), sums(*cached, r)};
  ASSERT_EQ(before.size(), 4u);

  const std::size_t mark = net.begin_undo();
  net.add_curve(loop(m / 4)); // splits the regions between meridians 0 and m/2
  const auto fresh = make_measures();
  std::size_t kept_ids_changed = 0;
  for(std::size_t r : net.region_ids()) {
    const double d = cached->region_error(r);
    EXPECT_EQ(d, fresh->region_error(r)) << "region " << r << " after the edit";
    EXPECT_TRUE(sums(*cached, r) == sums(*fresh, r)) << "region " << r << " after the edit";
    const auto it = before.find(r);
    kept_ids_changed += it != before.end() && !(it->second.second == sums(*fresh, r)) ? 1 : 0;
  }
  EXPECT_GT(kept_ids_changed, 0u); // some region kept its id and changed: the stamps are what tells
  net.undo_to(mark);
  net.end_undo();
  ASSERT_EQ(net.number_of_regions(), before.size());
  for(std::size_t r : net.region_ids()) {
    ASSERT_TRUE(before.count(r)) << "region " << r;
    EXPECT_EQ(cached->region_error(r), before[r].first) << "region " << r << " after the undo";
    EXPECT_TRUE(sums(*cached, r) == before[r].second) << "region " << r << " after the undo";
  }
}

// Local optimisation sums a swap's change of E_N (Eq. 4.1) over
// flowlines_affected_by_open_edits() only, and keeps the "after" costs of that
// set as the committed ones (§7.2.3): every flowline whose p_f or D(f) the swap
// changes must be in it. Checked for every swap the state can make, on a
// network whose regions are a few faces (the set comes from the touched
// regions' faces) and on one with four big regions and fewer network edges than
// faces (it comes from the curves' edges). d_max = 90°: no swap is refused.
TEST_F(NetworkOptimizer, SwapsChangeOnlyTheCostsOfTheAffectedFlowlines)
{
  Settings op;
  op.coarse_to_fine_fallback = false; // every loop: one region per face
  op.d_max = 90;
  auto check_swaps = [&](auto keep, const char* when) {
    Network net(ctx);
    FR::internal::Optimizer_network_state<Mesh, CGAL::Default, CGAL::Default> st(ctx, net, op.d_max, op);
    refine_state(st, fl);
    for(std::size_t w : st.flowline_ids()) {
      if(!keep(fl[st.candidate_of(w)])) {
        EXPECT_TRUE(st.try_remove({w}, nullptr)) << when;
      }
    }
    std::size_t edges = 0, smallest = fl.size() * 1000;
    for(std::size_t id : net.curve_ids())
      edges += net.curve_edges(id).size();
    for(std::size_t r : net.region_ids())
      smallest = (std::min)(smallest, net.faces_of_region(r).size());
    auto measures = [&](std::size_t a) { return std::make_pair(st.projectivity({a}), st.dominance_error({a})); };
    std::size_t swaps = 0, neighbours_changed = 0;
    for(std::size_t w : st.flowline_ids())
      for(std::size_t cand : st.strand_neighbours(w)) {
        std::map<std::size_t, std::pair<double, double>> before;
        for(std::size_t a : st.flowline_ids())
          before[a] = measures(a);
        std::size_t added = 0;
        if(!st.begin_swap(w, cand, &added))
          continue;
        ++swaps;
        const std::vector<std::size_t> list = st.flowlines_affected_by_open_edits();
        const std::set<std::size_t> affected(list.begin(), list.end());
        EXPECT_EQ(affected.size(), list.size()) << when;
        EXPECT_TRUE(affected.count(w) && affected.count(added)) << when;
        for(std::size_t a : st.flowline_ids()) {
          const auto it = before.find(a);
          if(it != before.end() && it->second == measures(a))
            continue;
          EXPECT_TRUE(affected.count(a)) << when << ": swapping " << w << " for candidate " << cand
                                         << " changes the cost of " << a;
          neighbours_changed += a != added ? 1 : 0;
        }
        st.rollback();
      }
    EXPECT_GT(swaps, 0u) << when;
    EXPECT_GT(neighbours_changed, 0u) << when; // not only the swapped pair
    return std::make_pair(edges, smallest);
  };
  // the index of a meridian (strand 0) or parallel among its strand (torus_flowlines())
  auto index = [&](const Test_flowline& f) {
    return std::size_t(f.vertices[0]) / (f.strand == 0 ? std::size_t(tp.parallels) : 1);
  };
  // every other loop of each strand: regions of 2 x 2 faces, far more network edges
  const auto fine = check_swaps([&](const Test_flowline& f) { return index(f) % 2 == 1; }, "fine network");
  EXPECT_GT(fine.first, 16 * fine.second);
  // two meridians and two parallels: four regions of 192 faces, 128 network edges
  const auto coarse = check_swaps([&](const Test_flowline& f) {
    return index(f) % std::size_t(f.strand == 0 ? tp.meridians / 2 : tp.parallels / 2) == 1;
  }, "coarse network");
  EXPECT_LT(coarse.first, coarse.second);
}

// A removal whose d_c is already known to fail d_max is rejected without an
// edit when removal_fixes_no_end() says the edit would fix no end; that
// prediction must be what the edit does. Split parallels give both answers: a
// half can go alone, a meridian through the joints of the halves leaves two
// ends meeting there, which fix_bad_ends() joins.
TEST_F(NetworkOptimizer, RemovalFixesNoEndPredictsTheEdit)
{
  const auto split = torus_with_split_parallels(tp);
  Settings op;
  op.coarse_to_fine_fallback = false;
  // (the dense network's regions are a face or two wide: no single removal fails
  // d_max here, so a failed try_remove() is an end that could not be fixed)
  std::size_t flowlines = 0, alone = 0, fixing = 0;
  for(std::size_t k = 0;; ++k) {
    Network net(ctx);
    FR::internal::Optimizer_network_state<Mesh, CGAL::Default, CGAL::Default> st(ctx, net, op.d_max, op);
    refine_state(st, split);
    const std::vector<std::size_t> ids = st.flowline_ids();
    flowlines = ids.size();
    if(k == ids.size())
      break;
    const std::size_t w = ids[k];
    const bool predicted = st.removal_fixes_no_end(w);
    std::map<std::size_t, std::vector<vertex_descriptor>> others;
    for(std::size_t o : ids)
      if(o != w)
        others[o] = st.curve(o).vertices;
    const bool removed = st.try_remove({w}, nullptr);
    bool untouched = removed;
    for(const auto& [o, path] : others)
      untouched = untouched && st.is_alive_flowline(o) && st.curve(o).vertices == path;
    EXPECT_EQ(predicted, untouched) << "flowline " << w;
    (predicted ? alone : fixing) += 1;
  }
  EXPECT_EQ(alone + fixing, flowlines);
  EXPECT_GT(alone, 0u);
  EXPECT_GT(fixing, 0u);
}

// E_N is computed only for the report (flowrep --verbose): it must not change
// the network, not even its curve ids.
TEST_F(NetworkOptimizer, ComputingTheEnergyDoesNotChangeTheNetwork)
{
  std::vector<std::vector<std::pair<std::size_t, std::vector<vertex_descriptor>>>> runs;
  for(bool energy : {false, true}) {
    Network net(ctx);
    Settings op;
    op.compute_energy = energy;
    FR::internal::Network_optimizer<Mesh> opt(ctx, net, fl, op.d_max, op);
    const auto rep = opt.run(std::vector<No_trim>());
    EXPECT_EQ(rep.phases.back().energy > 0, energy);
    std::vector<std::pair<std::size_t, std::vector<vertex_descriptor>>> curves;
    for(std::size_t id : net.curve_ids())
      curves.emplace_back(id, net.curve(id).vertices);
    runs.push_back(curves);
  }
  ASSERT_FALSE(runs[0].empty());
  EXPECT_EQ(runs[0], runs[1]);
}

// Network_optimizer_options::threads only decides how many d_c are computed at
// once ahead of the costs and d_max checks: the same network, the same phase
// statistics, for 1, 2 and 3 threads; and with 2 or more something was
// really computed ahead.
TEST_F(NetworkOptimizer, ThreadsDoNotChangeTheNetwork)
{
  std::vector<std::vector<std::pair<std::size_t, std::vector<vertex_descriptor>>>> runs;
  std::vector<std::vector<double>> stats;
  for(unsigned threads : {1u, 2u, 3u}) {
    Network net(ctx);
    Settings op;
    op.threads = threads;
    FR::internal::Network_optimizer<Mesh> opt(ctx, net, fl, op.d_max, op);
    const auto rep = opt.run(std::vector<No_trim>());
    if(threads == 1)
      EXPECT_EQ(opt.state().prefetched_evaluations(), 0u);
    else
      EXPECT_GT(opt.state().prefetched_evaluations(), 0u);
    std::vector<std::pair<std::size_t, std::vector<vertex_descriptor>>> curves;
    for(std::size_t id : net.curve_ids())
      curves.emplace_back(id, net.curve(id).vertices);
    runs.push_back(curves);
    std::vector<double> s{double(rep.removals), double(rep.swaps), double(rep.dense_flowlines)};
    for(const auto& ph : rep.phases) {
      s.push_back(double(ph.flowlines));
      s.push_back(double(ph.regions));
      s.push_back(ph.max_region_error);
    }
    stats.push_back(s);
  }
  ASSERT_FALSE(runs[0].empty());
  EXPECT_EQ(runs[0], runs[1]);
  EXPECT_EQ(runs[0], runs[2]);
  EXPECT_EQ(stats[0], stats[1]);
  EXPECT_EQ(stats[0], stats[2]);
}

// On the whole torus (a closed region of genus 1) refinement decides "splits"
// by Z/2 homology: a small square loop (the border of 2 x 2 quads) splits it,
// no meridian or parallel does. With the square among the candidates it is the
// only splitter, so the first round adds it alone; without it, no candidate
// splits and the first round falls back to the coarse-to-fine loops.
TEST_F(NetworkOptimizer, ContractibleLoopSplitsTheTorus)
{
  Test_flowline square;
  for(auto ij : std::vector<std::pair<int, int>>{{0, 0}, {1, 0}, {2, 0}, {2, 1}, {2, 2}, {1, 2}, {0, 2}, {0, 1}})
    square.vertices.push_back(FR::shapes::torus_vertex(tp, ij.first, ij.second));
  square.strand = 0;
  std::vector<Test_flowline> with_square = fl;
  with_square.push_back(square);
  Settings op;
  op.max_refinement_rounds = 1;
  std::size_t dense[2] = {0, 0};
  for(int k = 0; k < 2; ++k) {
    Network net(ctx);
    FR::internal::Network_optimizer<Mesh> opt(ctx, net, k == 0 ? with_square : fl, op.d_max, op);
    dense[k] = opt.run(std::vector<No_trim>()).dense_flowlines;
  }
  EXPECT_EQ(dense[0], 1u);
  EXPECT_GT(dense[1], 2u);
}

// §6.2.2 splits a spiral into single turns, so that one turn can describe the
// surface; the optimizer must not wind them up again. On a helical torus (one
// spiral of `rows` turns, cut where each turn completes, on meridian 0) the
// turns meet end to end on meridian 0: removing that meridian leaves two turns
// meeting at each of its vertices with straight tangents, a valence-2 joint that
// fix_bad_ends() would join (thesis §7.2.1 shortens the ends instead, and the
// optimizer joins only flowlines that do not run side by side,
// doc/design_decisions.md, "Spirals stay split in the network").
TEST(NetworkOptimizerSpiral, RemovalDoesNotWindTheTurnsOfASplitSpiralUp)
{
  const int around = 24, rows = 8, N = around * rows;
  const Mesh mesh = flowline_test::make_helical_torus(around, rows, 1.0, 0.35);
  const Context ctx(mesh);
  auto vertex = [N](int k) { return vertex_descriptor(std::size_t(k % N)); };
  std::vector<Test_flowline> fl;
  for(int t = 0; t < rows; ++t) { // turn t: vertices t * around .. (t + 1) * around
    Test_flowline f;
    f.closed = false;
    f.strand = 1;
    for(int k = 0; k <= around; ++k)
      f.vertices.push_back(vertex(t * around + k));
    fl.push_back(f);
  }
  for(int i = 0; i < around; ++i) { // meridian i: vertices i + j * around
    Test_flowline f;
    f.strand = 0;
    for(int j = 0; j < rows; ++j)
      f.vertices.push_back(vertex(i + j * around));
    fl.push_back(f);
  }
  // Two turn edges of one curve on opposite sides of a quad (k, k+1, k+1+around,
  // k+around): (k, k+1) and (k+around, k+1+around).
  auto winds = [&](const std::vector<vertex_descriptor>& vs) {
    std::set<std::pair<std::size_t, std::size_t>> es;
    for(std::size_t k = 0; k + 1 < vs.size(); ++k)
      es.insert(std::minmax(std::size_t(vs[k]), std::size_t(vs[k + 1])));
    for(const auto& e : es)
      if((e.second - e.first == 1 || e.second - e.first == std::size_t(N - 1)) && // a turn edge
         es.count(std::minmax((e.first + std::size_t(around)) % std::size_t(N),
                              (e.second + std::size_t(around)) % std::size_t(N))))
        return true;
    return false;
  };
  Settings op;
  op.coarse_to_fine_fallback = false;
  Network net(ctx);
  FR::internal::Optimizer_network_state<Mesh, CGAL::Default, CGAL::Default> st(ctx, net, op.d_max, op);
  refine_state(st, fl);
  std::size_t meridian0 = 0, turns = 0;
  bool found = false;
  for(std::size_t w : st.flowline_ids()) {
    const auto& c = st.curve(w);
    ASSERT_FALSE(winds(c.vertices));
    turns += c.closed ? 0 : 1;
    if(c.closed && std::find(c.vertices.begin(), c.vertices.end(), vertex(0)) != c.vertices.end()) {
      meridian0 = w;
      found = true;
    }
  }
  ASSERT_EQ(turns, std::size_t(rows)) << "the dense network holds every turn";
  ASSERT_TRUE(found) << "and meridian 0";
  const bool removed = st.try_remove({meridian0}, nullptr);
  std::size_t open = 0;
  for(std::size_t w : st.flowline_ids()) {
    EXPECT_FALSE(winds(st.curve(w).vertices)) << "flowline " << w << " winds twice around";
    open += st.curve(w).closed ? 0 : 1;
  }
  if(removed) {
    EXPECT_FALSE(st.is_alive_flowline(meridian0));
    EXPECT_EQ(open, std::size_t(rows)) << "the turns stay apart (shortened, not joined)";
  }
}

// The optimizer's worker pool: every index runs exactly once in every call,
// the workers really take part, an exception reaches the caller, and the pool
// keeps working after it.
TEST(WorkerPool, EveryIndexOnceOnSeveralThreadsAndExceptionsReachTheCaller)
{
  FR::internal::Worker_pool pool(3);
  EXPECT_EQ(pool.size(), 3u);
  for(std::size_t call = 0; call < 300; ++call) {
    const std::size_t n = call % 41;
    std::vector<std::atomic<int>> runs(n);
    pool.parallel_for(n, [&](std::size_t i) { runs[i].fetch_add(1); });
    for(std::size_t i = 0; i < n; ++i)
      ASSERT_EQ(runs[i].load(), 1) << "call " << call << ", index " << i;
  }
  std::mutex m;
  std::set<std::thread::id> seen;
  pool.parallel_for(60, [&](std::size_t) {
    std::this_thread::sleep_for(std::chrono::milliseconds(2)); // long enough for every worker to wake up
    std::lock_guard<std::mutex> lock(m);
    seen.insert(std::this_thread::get_id());
  });
  EXPECT_GE(seen.size(), 2u);
  EXPECT_TRUE(seen.count(std::this_thread::get_id())); // the caller works too
  EXPECT_THROW(pool.parallel_for(100,
                                 [](std::size_t i) {
                                   if(i == 37)
                                     throw std::runtime_error("index 37");
                                 }),
               std::runtime_error);
  std::atomic<std::size_t> sum(0);
  pool.parallel_for(100, [&](std::size_t i) { sum.fetch_add(i); });
  EXPECT_EQ(sum.load(), 4950u);
  FR::internal::Worker_pool single(1); // no worker: the caller runs everything
  std::set<std::thread::id> alone;
  single.parallel_for(10, [&](std::size_t) { alone.insert(std::this_thread::get_id()); });
  EXPECT_EQ(alone, std::set<std::thread::id>{std::this_thread::get_id()});
}
