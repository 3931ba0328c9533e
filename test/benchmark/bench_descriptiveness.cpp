// SPDX-License-Identifier: GPL-3.0-or-later
// Network measures on torus meshes: d_c of one 10K-face region, d_c of all
// regions of a dense network on a 30K-face mesh, dominance of all its
// flowlines, and the incremental region update of one removal + insertion.
// Numbers: doc/benchmarks.md, section "Network measures".
#include <flowrep_shapes/test_shapes.h>

#include <CGAL/FlowRep/Curve_network.h>
#include <CGAL/FlowRep/Mesh_context.h>
#include <CGAL/FlowRep/descriptiveness.h>
#include <CGAL/FlowRep/flowline_costs.h>

#include <benchmark/benchmark.h>

#include <memory>
#include <vector>

using namespace flowrep_test;
using Context = FR::Mesh_context<Mesh>;
using Network = FR::Curve_network<Mesh>;
using Probes = FR::Flowline_probes<Mesh>;

namespace {

struct Setup
{
  FR::shapes::Torus_parameters tp;
  Mesh mesh;
  std::unique_ptr<Context> ctx;
  std::unique_ptr<Network> net;
  std::vector<Curve> loops; // every meridian and parallel: the reliable flowlines
  std::unique_ptr<Probes> probes;
  std::vector<std::size_t> network_flowlines;

  Setup(int meridians, int parallels, int every)
  {
    tp.meridians = meridians;
    tp.parallels = parallels;
    mesh = FR::shapes::make_torus(tp);
    ctx = std::make_unique<Context>(mesh);
    net = std::make_unique<Network>(*ctx);
    for(int i = 0; i < meridians; ++i)
      loops.push_back(torus_meridian(tp, i));
    for(int j = 0; j < parallels; ++j)
      loops.push_back(torus_parallel(tp, j));
    probes = std::make_unique<Probes>(*ctx, loops);
    for(int i = 0; i < meridians; i += every)
      network_flowlines.push_back(net->add_curve(torus_meridian(tp, i)));
    for(int j = 0; j < parallels; j += every)
      network_flowlines.push_back(net->add_curve(torus_parallel(tp, j)));
  }
};

// One meridian + one parallel on a 200 x 50 torus: a single 10K-face region.
void BM_dc_10k_face_region(benchmark::State& state)
{
  Setup s(200, 50, 1000);
  const std::size_t r = s.net->region_ids().front();
  double dc = 0;
  for(auto _ : state) {
    dc = FR::cycle_descriptiveness(*s.net, r, *s.probes);
    benchmark::DoNotOptimize(dc);
  }
  state.counters["faces"] = double(s.net->faces_of_region(r).size());
  state.counters["dc_deg"] = dc;
}
BENCHMARK(BM_dc_10k_face_region)->Unit(benchmark::kMillisecond);

// Every 10th meridian and parallel on a 300 x 100 torus (30K faces): 300 regions.
void BM_dc_all_regions_30k_faces(benchmark::State& state)
{
  Setup s(300, 100, 10);
  double mx = 0;
  for(auto _ : state) {
    mx = 0;
    for(std::size_t r : s.net->region_ids())
      mx = std::max(mx, FR::cycle_descriptiveness(*s.net, r, *s.probes));
    benchmark::DoNotOptimize(mx);
  }
  state.counters["regions"] = double(s.net->number_of_regions());
  state.counters["max_dc_deg"] = mx;
}
BENCHMARK(BM_dc_all_regions_30k_faces)->Unit(benchmark::kMillisecond);

// Indexing the 400 reliable flowlines of the 30K-face torus.
void BM_probe_index_30k_faces(benchmark::State& state)
{
  Setup s(300, 100, 10);
  for(auto _ : state) {
    Probes p(*s.ctx, s.loops);
    benchmark::DoNotOptimize(p.size());
  }
}
BENCHMARK(BM_probe_index_30k_faces)->Unit(benchmark::kMillisecond);

// D(f) of all 40 network flowlines of the dense 30K-face network.
void BM_dominance_all_flowlines_30k_faces(benchmark::State& state)
{
  Setup s(300, 100, 10);
  double mx = 0;
  for(auto _ : state) {
    for(std::size_t id : s.network_flowlines)
      mx = std::max(mx, FR::flowline_dominance(*s.net, id, *s.probes).dominance_deg);
    benchmark::DoNotOptimize(mx);
  }
  state.counters["flowlines"] = double(s.network_flowlines.size());
}
BENCHMARK(BM_dominance_all_flowlines_30k_faces)->Unit(benchmark::kMillisecond);

// Projectivity p_f of all 40 network flowlines.
void BM_projectivity_all_flowlines_30k_faces(benchmark::State& state)
{
  Setup s(300, 100, 10);
  for(auto _ : state) {
    double sum = 0;
    for(std::size_t id : s.network_flowlines)
      sum += FR::flowline_projectivity(*s.net, id).value_deg;
    benchmark::DoNotOptimize(sum);
  }
}
BENCHMARK(BM_projectivity_all_flowlines_30k_faces)->Unit(benchmark::kMillisecond);

// Incremental region update: remove one parallel of the dense network (30
// merges of 100-face regions) and add it back (30 flood-fill splits).
void BM_remove_and_add_parallel_30k_faces(benchmark::State& state)
{
  Setup s(300, 100, 10);
  std::size_t id = s.network_flowlines.back();
  for(auto _ : state) {
    const Curve c = s.net->curve(id);
    s.net->remove_curve(id);
    id = s.net->add_curve(c);
  }
  state.counters["regions"] = double(s.net->number_of_regions());
}
BENCHMARK(BM_remove_and_add_parallel_30k_faces)->Unit(benchmark::kMillisecond);

// For comparison: the from-scratch flood fill of the same network.
void BM_recompute_regions_30k_faces(benchmark::State& state)
{
  Setup s(300, 100, 10);
  for(auto _ : state)
    s.net->recompute_regions();
}
BENCHMARK(BM_recompute_regions_30k_faces)->Unit(benchmark::kMillisecond);

} // namespace

BENCHMARK_MAIN();
