// SPDX-License-Identifier: GPL-3.0-or-later
// Copyright (c) 2026 The FlowRep developers.
// Tests of CGAL/FlowRep/Correlation_clustering.h: optimality against brute
// force on small graphs, known answers (components, singletons, planted
// partition), determinism, options and input validation.
#include <CGAL/FlowRep/Correlation_clustering.h>

#include <boost/graph/adjacency_list.hpp>
#include <boost/graph/connected_components.hpp>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>
#include <limits>
#include <numeric>
#include <random>
#include <tuple>
#include <vector>

namespace {

namespace FR = CGAL::FlowRep;

struct Arc { double weight = 0; };
using Graph = boost::adjacency_list<boost::vecS, boost::vecS, boost::undirectedS, boost::no_property, Arc>;
using Edge_list = std::vector<std::tuple<std::size_t, std::size_t, double>>;

Graph make_graph(std::size_t n, const Edge_list& edges)
{
  Graph g(n);
  for(const auto& [u, v, w] : edges) add_edge(u, v, Arc{w}, g);
  return g;
}

FR::Correlation_clustering_result solve(const Graph& g, const FR::Correlation_clustering_options& o = {})
{
  return FR::correlation_clustering(g, get(&Arc::weight, g), o);
}

// Random graph: each pair is an arc with probability p, weight uniform in [lo, hi].
Edge_list random_edges(std::size_t n, double p, double lo, double hi, std::mt19937& rng)
{
  std::uniform_real_distribution<double> coin(0, 1), w(lo, hi);
  Edge_list edges;
  for(std::size_t u = 0; u < n; ++u)
    for(std::size_t v = u + 1; v < n; ++v)
      if(coin(rng) < p) edges.emplace_back(u, v, w(rng));
  return edges;
}

double objective_of(std::size_t n, const Edge_list& edges, const std::vector<std::size_t>& c)
{
  double sum = 0;
  for(const auto& [u, v, w] : edges)
    if(u != v && c[u] == c[v]) sum += w;
  return sum;
}

// Calls f(labels) for every set partition of {0..n-1} (restricted growth strings).
template <class F>
void for_each_partition(std::size_t n, F f)
{
  std::vector<std::size_t> a(n, 0);
  std::function<void(std::size_t, std::size_t)> assign = [&](std::size_t i, std::size_t used) {
    if(i == n) { f(a); return; }
    for(std::size_t c = 0; c <= used; ++c) {
      a[i] = c;
      assign(i + 1, c == used ? used + 1 : used);
    }
  };
  assign(0, 0);
}

// Optimum over all set partitions, n <= 8: Bell(8) = 4140.
double brute_force_optimum(std::size_t n, const Edge_list& edges)
{
  double best = -std::numeric_limits<double>::infinity();
  for_each_partition(n, [&](const std::vector<std::size_t>& a) {
    best = (std::max)(best, objective_of(n, edges, a));
  });
  return best;
}

std::size_t bell(std::size_t n)
{
  std::size_t count = 0;
  for_each_partition(n, [&](const std::vector<std::size_t>&) { ++count; });
  return count;
}

// Ids are dense and numbered by each cluster's smallest node; each cluster is connected.
void expect_canonical(const Graph& g, const FR::Correlation_clustering_result& r)
{
  const std::size_t n = num_vertices(g);
  ASSERT_EQ(n, r.cluster.size());
  std::size_t next = 0;
  for(std::size_t v = 0; v < n; ++v) {
    ASSERT_LE(r.cluster[v], next) << "ids not in order of smallest node";
    if(r.cluster[v] == next) ++next;
  }
  EXPECT_EQ(next, r.number_of_clusters);
  // connectedness: components of the subgraph of intra-cluster arcs
  Graph inside(n);
  for(auto [e, end] = edges(g); e != end; ++e)
    if(r.cluster[source(*e, g)] == r.cluster[target(*e, g)])
      add_edge(source(*e, g), target(*e, g), inside);
  std::vector<int> comp(n);
  const int k = n ? boost::connected_components(inside, comp.data()) : 0;
  EXPECT_EQ(std::size_t(k), r.number_of_clusters) << "a cluster is not connected";
}

std::vector<std::size_t> canonical_components(const Graph& g)
{
  const std::size_t n = num_vertices(g);
  std::vector<int> comp(n);
  boost::connected_components(g, comp.data());
  std::vector<std::size_t> id(n, n), out(n);
  std::size_t next = 0;
  for(std::size_t v = 0; v < n; ++v) {
    if(id[comp[v]] == n) id[comp[v]] = next++;
    out[v] = id[comp[v]];
  }
  return out;
}

} // namespace

TEST(CorrelationClustering, EnumeratorCountsBellNumbers)
{
  const std::size_t expected[] = {1, 1, 2, 5, 15, 52, 203, 877, 4140};
  for(std::size_t n = 1; n <= 8; ++n) EXPECT_EQ(expected[n], bell(n)) << n;
}

TEST(CorrelationClustering, NearOptimalOnSmallRandomGraphs)
{
  std::mt19937 rng(20170704);
  const std::size_t instances = 1000;
  std::size_t exact_final = 0, exact_gaec = 0;
  double gap_final = 0, gap_gaec = 0;
  for(std::size_t t = 0; t < instances; ++t) {
    const std::size_t n = 3 + t % 6; // 3..8 nodes
    const double p = std::uniform_real_distribution<double>(0.3, 1.0)(rng);
    const Edge_list edges = random_edges(n, p, -1, 1, rng);
    const Graph g = make_graph(n, edges);
    const FR::Correlation_clustering_result r = solve(g);
    const double opt = brute_force_optimum(n, edges);
    double positive = 0;
    for(const auto& e : edges) positive += (std::max)(std::get<2>(e), 0.);

    expect_canonical(g, r);
    ASSERT_LE(r.objective, opt + 1e-9) << "better than the optimum: objective is wrong";
    ASSERT_GE(r.statistics.objective_after_kernighan_lin, r.statistics.objective_after_gaec - 1e-12)
      << "KL lowered the GAEC objective, instance " << t;
    EXPECT_NEAR(r.objective, objective_of(n, edges, r.cluster), 1e-9);
    EXPECT_NEAR(r.objective, FR::correlation_clustering_objective(g, get(&Arc::weight, g), r.cluster), 1e-9);
    EXPECT_DOUBLE_EQ(r.objective, r.statistics.objective_after_kernighan_lin);

    if(opt - r.objective <= 1e-9) ++exact_final;
    if(opt - r.statistics.objective_after_gaec <= 1e-9) ++exact_gaec;
    if(positive > 0) {
      gap_final += (opt - r.objective) / positive;
      gap_gaec += (opt - r.statistics.objective_after_gaec) / positive;
    }
  }
  gap_final /= instances;
  gap_gaec /= instances;
  std::printf("[ brute force ] %zu instances, 3..8 nodes, weights U(-1,1)\n"
              "                GAEC     : %5.1f %% exact, mean normalised gap %.3f %%\n"
              "                GAEC + KL: %5.1f %% exact, mean normalised gap %.3f %%\n",
              instances, 100. * exact_gaec / instances, 100. * gap_gaec,
              100. * exact_final / instances, 100. * gap_final);
  EXPECT_LT(gap_final, 0.05);
  EXPECT_LE(gap_final, gap_gaec);
  EXPECT_GE(exact_final, exact_gaec);
}

TEST(CorrelationClustering, KernighanLinAloneFromSingletonsIsNearOptimal)
{
  std::mt19937 rng(7);
  FR::Correlation_clustering_options o;
  o.run_gaec = false;
  double gap = 0;
  const std::size_t instances = 300;
  for(std::size_t t = 0; t < instances; ++t) {
    const std::size_t n = 3 + t % 6;
    const Edge_list edges = random_edges(n, 0.7, -1, 1, rng);
    const Graph g = make_graph(n, edges);
    const auto r = solve(g, o);
    EXPECT_EQ(0., r.statistics.objective_after_gaec);
    EXPECT_GE(r.objective, 0.);
    double positive = 0;
    for(const auto& e : edges) positive += (std::max)(std::get<2>(e), 0.);
    if(positive > 0) gap += (brute_force_optimum(n, edges) - r.objective) / positive;
  }
  EXPECT_LT(gap / instances, 0.10);
}

TEST(CorrelationClustering, AllPositiveGivesConnectedComponents)
{
  std::mt19937 rng(11);
  for(int t = 0; t < 20; ++t) {
    const std::size_t n = 60;
    // sparse: several components and isolated nodes
    const Edge_list edges = random_edges(n, 0.02 + 0.002 * t, 0.1, 2.0, rng);
    const Graph g = make_graph(n, edges);
    const auto r = solve(g);
    EXPECT_EQ(canonical_components(g), r.cluster);
    double total = 0;
    for(const auto& e : edges) total += std::get<2>(e);
    EXPECT_NEAR(total, r.objective, 1e-9);
  }
}

TEST(CorrelationClustering, AllNegativeGivesSingletons)
{
  std::mt19937 rng(12);
  const std::size_t n = 50;
  const Graph g = make_graph(n, random_edges(n, 0.2, -2.0, -0.01, rng));
  const auto r = solve(g);
  EXPECT_EQ(n, r.number_of_clusters);
  std::vector<std::size_t> identity(n);
  std::iota(identity.begin(), identity.end(), 0);
  EXPECT_EQ(identity, r.cluster);
  EXPECT_EQ(0., r.objective);
}

TEST(CorrelationClustering, RecoversPlantedPartition)
{
  std::mt19937 rng(13);
  const std::size_t blocks = 6, size = 25, n = blocks * size;
  // Nodes interleaved so that blocks are not index ranges.
  const auto block_of = [&](std::size_t v) { return (v * 7) % blocks; };
  std::uniform_real_distribution<double> coin(0, 1), in(0.3, 1.5), out(-1.5, -0.3), noise(-0.2, 0.2);
  Edge_list edges;
  for(std::size_t u = 0; u < n; ++u)
    for(std::size_t v = u + 1; v < n; ++v) {
      const bool same = block_of(u) == block_of(v);
      if(coin(rng) < (same ? 0.4 : 0.15))
        edges.emplace_back(u, v, coin(rng) < 0.1 ? noise(rng) : (same ? in(rng) : out(rng)));
    }
  const Graph g = make_graph(n, edges);
  const auto r = solve(g);
  ASSERT_EQ(blocks, r.number_of_clusters);
  for(std::size_t u = 0; u < n; ++u)
    for(std::size_t v = u + 1; v < n; ++v)
      ASSERT_EQ(block_of(u) == block_of(v), r.cluster[u] == r.cluster[v]) << u << " " << v;
  expect_canonical(g, r);
}

TEST(CorrelationClustering, DeterministicAndIndependentOfEdgeOrder)
{
  std::mt19937 rng(14);
  for(int t = 0; t < 30; ++t) {
    const std::size_t n = 200;
    Edge_list edges = random_edges(n, 0.03, -1, 1, rng);
    // some parallel arcs, with weights that do not sum exactly in every order
    for(int k = 0; k < 40; ++k) {
      const auto e = edges[rng() % edges.size()];
      edges.emplace_back(std::get<1>(e), std::get<0>(e), 0.1 * std::get<2>(e) + 1e-3);
    }
    const Graph g = make_graph(n, edges);
    const auto r1 = solve(g), r2 = solve(g);
    EXPECT_EQ(r1.cluster, r2.cluster);
    EXPECT_EQ(r1.objective, r2.objective);

    Edge_list shuffled = edges;
    std::shuffle(shuffled.begin(), shuffled.end(), rng);
    for(auto& e : shuffled)
      if(rng() % 2) std::swap(std::get<0>(e), std::get<1>(e));
    const auto r3 = solve(make_graph(n, shuffled));
    EXPECT_EQ(r1.cluster, r3.cluster) << "instance " << t;
    EXPECT_EQ(r1.objective, r3.objective);
    expect_canonical(g, r1);
    EXPECT_GE(r1.statistics.objective_after_kernighan_lin, r1.statistics.objective_after_gaec);
  }
}

TEST(CorrelationClustering, UniqueOptimumFoundForAnyEdgeOrder)
{
  // Two triangles joined by a negative arc, plus a weak positive bridge that
  // does not outweigh it: the unique optimum is {0,1,2} {3,4,5}.
  Edge_list edges = {{0, 1, 2}, {1, 2, 2}, {0, 2, 2}, {3, 4, 2}, {4, 5, 2}, {3, 5, 2},
                     {2, 3, -3}, {1, 4, 0.5}, {0, 5, -0.5}};
  std::mt19937 rng(15);
  for(int t = 0; t < 50; ++t) {
    std::shuffle(edges.begin(), edges.end(), rng);
    const auto r = solve(make_graph(6, edges));
    EXPECT_EQ((std::vector<std::size_t>{0, 0, 0, 1, 1, 1}), r.cluster);
    EXPECT_DOUBLE_EQ(12., r.objective);
  }
}

TEST(CorrelationClustering, KernighanLinRepairsGreedyMistake)
{
  // GAEC contracts the heaviest arc (1,2) first and then cannot separate 1 and 2;
  // the optimum puts 1 with 0 and 2 with 3.
  const Edge_list edges = {{1, 2, 3}, {0, 1, 2.5}, {2, 3, 2.5}, {0, 2, -2}, {1, 3, -2}};
  const Graph g = make_graph(4, edges);
  FR::Correlation_clustering_options gaec_only;
  gaec_only.run_kernighan_lin = false;
  const auto greedy = solve(g, gaec_only);
  const auto refined = solve(g);
  EXPECT_DOUBLE_EQ(greedy.objective, greedy.statistics.objective_after_gaec);
  EXPECT_EQ(0u, greedy.statistics.kernighan_lin_iterations);
  EXPECT_DOUBLE_EQ(brute_force_optimum(4, edges), refined.objective);
  EXPECT_DOUBLE_EQ(5., refined.objective);
  EXPECT_LT(greedy.objective, refined.objective);
  EXPECT_EQ((std::vector<std::size_t>{0, 0, 1, 1}), refined.cluster);
  EXPECT_GE(refined.statistics.kernighan_lin_iterations, 1u);
  EXPECT_EQ(refined.statistics.kernighan_lin_iterations, refined.statistics.objective_per_kl_iteration.size());
}

TEST(CorrelationClustering, ParallelArcsSummedSelfLoopsIgnored)
{
  // 0-1: +1 and -3 (sum -2: apart); 1-2: +1 and +1; self-loops of any weight.
  const Graph g = make_graph(3, {{0, 1, 1}, {1, 0, -3}, {1, 2, 1}, {2, 1, 1}, {0, 0, 50}, {2, 2, -50}});
  const auto r = solve(g);
  EXPECT_EQ((std::vector<std::size_t>{0, 1, 1}), r.cluster);
  EXPECT_DOUBLE_EQ(2., r.objective);
  EXPECT_DOUBLE_EQ(2., FR::correlation_clustering_objective(g, get(&Arc::weight, g), r.cluster));
  EXPECT_DOUBLE_EQ(-2. + 2., FR::correlation_clustering_objective(g, get(&Arc::weight, g), {0, 0, 0}));
}

TEST(CorrelationClustering, ObjectiveHelper)
{
  const Graph g = make_graph(4, {{0, 1, 1.5}, {1, 2, -1}, {2, 3, 2}, {0, 3, 0.25}});
  const auto w = get(&Arc::weight, g);
  EXPECT_DOUBLE_EQ(0., FR::correlation_clustering_objective(g, w, {0, 1, 2, 3}));
  EXPECT_DOUBLE_EQ(2.75, FR::correlation_clustering_objective(g, w, {7, 7, 7, 7}));
  EXPECT_DOUBLE_EQ(3.5, FR::correlation_clustering_objective(g, w, {5, 5, 9, 9}));
  EXPECT_THROW(FR::correlation_clustering_objective(g, w, {0, 1}), std::invalid_argument);
  // A cycle cannot be cut at one arc only: the optimum drops 1-2 and 0-3.
  const auto r = solve(g);
  EXPECT_DOUBLE_EQ(3.5, r.objective);
  EXPECT_EQ((std::vector<std::size_t>{0, 0, 1, 1}), r.cluster);
}

TEST(CorrelationClustering, OptionsAndEdgeCases)
{
  // empty graph, isolated nodes
  EXPECT_EQ(0u, solve(Graph(0)).number_of_clusters);
  const auto isolated = solve(Graph(5));
  EXPECT_EQ(5u, isolated.number_of_clusters);
  EXPECT_EQ((std::vector<std::size_t>{0, 1, 2, 3, 4}), isolated.cluster);

  std::mt19937 rng(16);
  const Graph g = make_graph(100, random_edges(100, 0.05, -1, 1, rng));
  FR::Correlation_clustering_options none;
  none.run_gaec = false;
  none.run_kernighan_lin = false;
  const auto singletons = solve(g, none);
  EXPECT_EQ(100u, singletons.number_of_clusters);
  EXPECT_EQ(0., singletons.objective);

  FR::Correlation_clustering_options one;
  one.max_kernighan_lin_iterations = 1;
  one.run_gaec = false;
  const auto r1 = solve(g, one);
  EXPECT_EQ(1u, r1.statistics.kernighan_lin_iterations);
  EXPECT_TRUE(r1.statistics.hit_iteration_cap); // singletons are far from a local optimum
  const auto full = solve(g);
  EXPECT_FALSE(full.statistics.hit_iteration_cap);
  ASSERT_FALSE(full.statistics.objective_per_kl_iteration.empty());
  EXPECT_DOUBLE_EQ(full.objective, full.statistics.objective_per_kl_iteration.back());
  EXPECT_TRUE(std::is_sorted(full.statistics.objective_per_kl_iteration.begin(),
                             full.statistics.objective_per_kl_iteration.end()));
  EXPECT_GE(full.statistics.seconds_gaec, 0.);
  EXPECT_GE(full.statistics.seconds_kernighan_lin, 0.);
}

TEST(CorrelationClustering, RejectsNonFiniteWeights)
{
  const Graph g = make_graph(3, {{0, 1, 1}, {1, 2, std::numeric_limits<double>::quiet_NaN()}});
  EXPECT_THROW(solve(g), std::invalid_argument);
  const Graph h = make_graph(2, {{0, 1, std::numeric_limits<double>::infinity()}});
  EXPECT_THROW(solve(h), std::invalid_argument);
}

TEST(CorrelationClustering, KernighanLinImprovesGaecOnNoisyGrid)
{
  // 8-neighbourhood grid with U(-1, 1) weights: GAEC leaves room that KLj takes
  // (+1.2 % on a 150 x 150 grid, see doc/design_decisions.md).
  std::mt19937 rng(17);
  const std::size_t side = 60;
  std::uniform_real_distribution<double> w(-1, 1);
  Edge_list edges;
  for(std::size_t i = 0; i < side; ++i)
    for(std::size_t j = 0; j < side; ++j) {
      const std::size_t v = i * side + j;
      if(j + 1 < side) edges.emplace_back(v, v + 1, w(rng));
      if(i + 1 < side) edges.emplace_back(v, v + side, w(rng));
      if(i + 1 < side && j + 1 < side) edges.emplace_back(v, v + side + 1, w(rng));
      if(i + 1 < side && j > 0) edges.emplace_back(v, v + side - 1, w(rng));
    }
  const Graph g = make_graph(side * side, edges);
  const auto r = solve(g);
  const auto& st = r.statistics;
  EXPECT_GT(st.objective_after_kernighan_lin, st.objective_after_gaec * 1.002);
  EXPECT_GE(st.kernighan_lin_iterations, 2u);
  EXPECT_FALSE(st.hit_iteration_cap);
  for(std::size_t i = 1; i < st.objective_per_kl_iteration.size(); ++i)
    EXPECT_GE(st.objective_per_kl_iteration[i], st.objective_per_kl_iteration[i - 1]);
  EXPECT_NEAR(r.objective, objective_of(side * side, edges, r.cluster), 1e-9);
  expect_canonical(g, r);
  std::printf("[ noisy grid  ] %zu nodes: GAEC %.3f, GAEC + KL %.3f (+%.2f %%), %zu KL iterations\n",
              side * side, st.objective_after_gaec, st.objective_after_kernighan_lin,
              100 * (st.objective_after_kernighan_lin / st.objective_after_gaec - 1),
              st.kernighan_lin_iterations);
}
