// SPDX-License-Identifier: GPL-3.0-or-later
// Copyright (c) 2026 The FlowRep developers.
// Benchmark of CGAL/FlowRep/Correlation_clustering.h on the edge graph of a
// quad torus (thesis §6.1.1): nodes are mesh edges; arcs join edges sharing a
// vertex (Eq. 6.1) and opposite edges of each quad (Eq. 6.2). The torus
// positions get a light deterministic tangential jitter so that the angles
// (and thus the weights) vary as on a real curvature-aligned mesh.
// Run: build/test/benchmark/bench_correlation_clustering
// peak_rss_MB is the process's peak resident set (getrusage ru_maxrss);
// graph_rss_MB the peak before the first solve (input graph built). Run one
// benchmark per process (--benchmark_filter) to read the solver's share.
#include <CGAL/FlowRep/Correlation_clustering.h>

#include <boost/graph/adjacency_list.hpp>

#include <benchmark/benchmark.h>

#include <sys/resource.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <map>
#include <memory>
#include <random>
#include <vector>

namespace {

struct Arc { double weight = 0; };
using Graph = boost::adjacency_list<boost::vecS, boost::vecS, boost::undirectedS, boost::no_property, Arc>;
using Vec = std::array<double, 3>;

Vec operator-(const Vec& a, const Vec& b) { return {a[0] - b[0], a[1] - b[1], a[2] - b[2]}; }
Vec operator+(const Vec& a, const Vec& b) { return {a[0] + b[0], a[1] + b[1], a[2] + b[2]}; }
Vec operator*(double s, const Vec& a) { return {s * a[0], s * a[1], s * a[2]}; }
double dot(const Vec& a, const Vec& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
Vec cross(const Vec& a, const Vec& b)
{
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}
Vec normalized(const Vec& a)
{
  const double l = std::sqrt(dot(a, a));
  return l > 0 ? (1 / l) * a : a;
}

// Angle in degrees, in [0, 90], between the unsigned directions d1, d2 projected
// to the plane of normal n (doc/design_decisions.md, "Flowline extraction").
double unsigned_angle(const Vec& d1, const Vec& d2, const Vec& n)
{
  const Vec p1 = normalized(d1 - dot(d1, n) * n), p2 = normalized(d2 - dot(d2, n) * n);
  const double c = std::min(1.0, std::abs(dot(p1, p2)));
  return std::acos(c) * 180.0 / std::acos(-1.0);
}

double vertex_weight(double alpha) // Eq. 6.1: w_n = -5, sigma_1 = 5, sigma_2 = 15
{
  if(alpha <= 45) return std::exp(-std::pow(alpha / 5.0, 2));
  return -5.0 * std::exp(-std::pow((90.0 - alpha) / 15.0, 2));
}

double opposite_weight(double alpha) // Eq. 6.2: w_p = 0.05, sigma_3 = 5
{
  return 0.05 * std::exp(-std::pow(alpha / 5.0, 2));
}

// The edge graph of a meridians x parallels quad torus (R = 1, r = 0.4).
struct Edge_graph
{
  Graph graph;
  std::size_t faces = 0;
};

std::unique_ptr<Edge_graph> make_torus_edge_graph(int meridians, int parallels, double jitter,
                                                  unsigned seed)
{
  const double R = 1.0, r = 0.4, two_pi = 2 * std::acos(-1.0);
  const int M = meridians, P = parallels;
  auto vid = [&](int i, int j) { return std::size_t(((j % P + P) % P) + ((i % M + M) % M) * P); };
  std::vector<Vec> pos(std::size_t(M) * P);
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> xi(-1, 1);
  for(int i = 0; i < M; ++i)
    for(int j = 0; j < P; ++j) {
      const double u = two_pi * i / M, v = two_pi * j / P, rho = R + r * std::cos(v);
      const Vec p = {rho * std::cos(u), rho * std::sin(u), r * std::sin(v)};
      const Vec tu = {-std::sin(u), std::cos(u), 0};
      const Vec tv = {-std::sin(v) * std::cos(u), -std::sin(v) * std::sin(u), std::cos(v)};
      const double hu = two_pi * rho / M, hv = two_pi * r / P;
      const double a = xi(rng), b = xi(rng);
      pos[vid(i, j)] = p + (jitter * a * hu) * tu + (jitter * b * hv) * tv;
    }
  // Quad (i, j) = (i,j) (i+1,j) (i+1,j+1) (i,j+1); its normal from the diagonals.
  std::vector<Vec> face_normal(std::size_t(M) * P), vertex_normal(pos.size(), Vec{0, 0, 0});
  for(int i = 0; i < M; ++i)
    for(int j = 0; j < P; ++j) {
      const Vec n = cross(pos[vid(i + 1, j + 1)] - pos[vid(i, j)], pos[vid(i, j + 1)] - pos[vid(i + 1, j)]);
      face_normal[vid(i, j)] = normalized(n);
      for(const std::size_t v : {vid(i, j), vid(i + 1, j), vid(i + 1, j + 1), vid(i, j + 1)})
        vertex_normal[v] = vertex_normal[v] + n;
    }
  for(Vec& n : vertex_normal) n = normalized(n);

  // Edge ids: 2 vid(i,j) runs (i,j)->(i,j+1) (meridian), 2 vid(i,j)+1 runs (i,j)->(i+1,j).
  auto meridian_edge = [&](int i, int j) { return 2 * vid(i, j); };
  auto parallel_edge = [&](int i, int j) { return 2 * vid(i, j) + 1; };
  auto direction = [&](std::size_t e) {
    const std::size_t v = e / 2;
    const int i = int(v) / P, j = int(v) % P;
    return e % 2 == 0 ? pos[vid(i, j + 1)] - pos[v] : pos[vid(i + 1, j)] - pos[v];
  };

  auto out = std::make_unique<Edge_graph>();
  out->faces = std::size_t(M) * P;
  Graph& g = out->graph;
  g = Graph(2 * pos.size());
  for(int i = 0; i < M; ++i)
    for(int j = 0; j < P; ++j) {
      // Eq. 6.1 at vertex (i, j): all pairs of its four edges.
      const std::array<std::size_t, 4> star = {meridian_edge(i, j), meridian_edge(i, j - 1),
                                               parallel_edge(i, j), parallel_edge(i - 1, j)};
      const Vec& n = vertex_normal[vid(i, j)];
      for(int a = 0; a < 4; ++a)
        for(int b = a + 1; b < 4; ++b)
          add_edge(star[a], star[b],
                   Arc{vertex_weight(unsigned_angle(direction(star[a]), direction(star[b]), n))}, g);
      // Eq. 6.2 in quad (i, j): the two pairs of opposite edges.
      const Vec& fn = face_normal[vid(i, j)];
      const std::size_t opposite[2][2] = {{parallel_edge(i, j), parallel_edge(i, j + 1)},
                                          {meridian_edge(i, j), meridian_edge(i + 1, j)}};
      for(const auto& pair : opposite)
        add_edge(pair[0], pair[1],
                 Arc{opposite_weight(unsigned_angle(direction(pair[0]), direction(pair[1]), fn))}, g);
    }
  return out;
}

// Meshes by face count: 30K = 250 x 120, 120K = 500 x 240 (same aspect ratio).
const Edge_graph& torus(std::int64_t faces, double jitter)
{
  static std::map<std::pair<std::int64_t, int>, std::unique_ptr<Edge_graph>> cache;
  auto& slot = cache[{faces, int(jitter * 1000)}];
  if(!slot) {
    const int scale = faces >= 100000 ? 2 : 1;
    slot = make_torus_edge_graph(250 * scale, 120 * scale, jitter, 20170704u);
  }
  return *slot;
}

double peak_rss_mb()
{
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return double(usage.ru_maxrss) / 1024.0; // ru_maxrss is in KiB on Linux
}

void run(benchmark::State& state, bool gaec, bool kl, double jitter)
{
  const Edge_graph& mesh = torus(state.range(0), jitter);
  const Graph& g = mesh.graph;
  CGAL::FlowRep::Correlation_clustering_options options;
  options.run_gaec = gaec;
  options.run_kernighan_lin = kl;
  CGAL::FlowRep::Correlation_clustering_result result;
  const double peak_before = peak_rss_mb(); // graph built; run one benchmark per process to isolate
  for(auto _ : state) {
    result = CGAL::FlowRep::correlation_clustering(g, get(&Arc::weight, g), options);
    benchmark::DoNotOptimize(result.cluster.data());
  }
  state.counters["faces"] = double(mesh.faces);
  state.counters["nodes"] = double(num_vertices(g));
  state.counters["arcs"] = double(num_edges(g));
  state.counters["clusters"] = double(result.number_of_clusters);
  state.counters["objective"] = result.objective;
  state.counters["obj_gaec"] = result.statistics.objective_after_gaec;
  state.counters["kl_iters"] = double(result.statistics.kernighan_lin_iterations);
  state.counters["s_gaec"] = result.statistics.seconds_gaec;
  state.counters["s_kl"] = result.statistics.seconds_kernighan_lin;
  state.counters["peak_rss_MB"] = peak_rss_mb();
  state.counters["graph_rss_MB"] = peak_before;
}

void BM_gaec_kl(benchmark::State& s) { run(s, true, true, 0.1); }
void BM_gaec_only(benchmark::State& s) { run(s, true, false, 0.1); }
void BM_gaec_kl_strong_jitter(benchmark::State& s) { run(s, true, true, 0.3); }

} // namespace

BENCHMARK(BM_gaec_kl)->Arg(30000)->Arg(120000)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_gaec_only)->Arg(30000)->Arg(120000)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_gaec_kl_strong_jitter)->Arg(30000)->Arg(120000)->Unit(benchmark::kMillisecond);

BENCHMARK_MAIN();
