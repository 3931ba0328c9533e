// SPDX-License-Identifier: GPL-3.0-or-later
// Copyright (c) 2026 The FlowRep developers.
// Benchmark of CGAL/FlowRep/extract_flowlines.h (thesis chapter 6) on ~30K-face
// tori: the clean 240 x 128 grid and the perturbed one of the tests (5 %
// tangential jitter, 10 % of the quads split into triangles, 1 % of the
// vertices made singular by edge rotations; generate_shapes.h). Counters split the time between building G1, the two
// clustering rounds, and the extraction stages (seconds per run).
// Run: build/test/benchmark/bench_extract_flowlines
#include <CGAL/FlowRep/Mesh_context.h>
#include <CGAL/FlowRep/extract_flowlines.h>

#include <flowrep_shapes/generate_shapes.h>

#include <benchmark/benchmark.h>

#include <cmath>
#include <memory>
#include <vector>

namespace {

namespace FR = CGAL::FlowRep;
using Mesh = FR::shapes::Mesh;

const Mesh& mesh_for(int kind)
{
  static std::unique_ptr<Mesh> clean, perturbed;
  if(kind == 0) {
    if(!clean) {
      FR::shapes::Torus_parameters tp;
      tp.meridians = 240;
      tp.parallels = 128;
      clean = std::make_unique<Mesh>(FR::shapes::make_torus(tp));
    }
    return *clean;
  }
  if(!perturbed) {
    FR::shapes::Torus_parameters tp;
    tp.meridians = 240;
    tp.parallels = 128;
    FR::shapes::Generated_shape shape = FR::shapes::internal::torus_shape(tp);
    FR::shapes::Perturbation pert;
    pert.seed = 7;
    pert.jitter = 0.05;
    pert.triangle_fraction = 0.10;
    pert.singular_pairs = int(std::lround(0.01 * 240 * 128 / 4.0)); // 1 % of the vertices singular
    FR::shapes::perturb(shape, pert);
    perturbed = std::make_unique<Mesh>(std::move(shape.mesh));
  }
  return *perturbed;
}

void BM_extract_flowlines(benchmark::State& state)
{
  const Mesh& mesh = mesh_for(int(state.range(0)));
  const FR::Mesh_context<Mesh> ctx(mesh);
  const std::vector<bool> trim(num_edges(mesh), false);
  FR::Flowline_extraction_statistics sum;
  std::size_t runs = 0, initial = 0, reliable = 0;
  for(auto _ : state) {
    const auto r = FR::extract_flowlines(ctx, trim);
    benchmark::DoNotOptimize(r.reliable_flowlines.data());
    const auto& s = r.statistics;
    sum.time_edge_graph += s.time_edge_graph;
    sum.time_initial_clustering += s.time_initial_clustering;
    sum.time_initial_flowlines += s.time_initial_flowlines;
    sum.time_flowline_graph += s.time_flowline_graph;
    sum.time_reliable_clustering += s.time_reliable_clustering;
    sum.time_reliable_flowlines += s.time_reliable_flowlines;
    sum.time_total += s.time_total;
    sum.edge_graph_nodes = s.edge_graph_nodes;
    sum.edge_graph_arcs = s.edge_graph_arcs;
    sum.flowline_graph_nodes = s.flowline_graph_nodes;
    sum.flowline_graph_arcs = s.flowline_graph_arcs;
    initial = r.initial_flowlines.size();
    reliable = r.reliable_flowlines.size();
    ++runs;
  }
  const double n = double(runs);
  state.counters["faces"] = double(num_faces(mesh));
  state.counters["G1_nodes"] = double(sum.edge_graph_nodes);
  state.counters["G1_arcs"] = double(sum.edge_graph_arcs);
  state.counters["G2_nodes"] = double(sum.flowline_graph_nodes);
  state.counters["G2_arcs"] = double(sum.flowline_graph_arcs);
  state.counters["initial"] = double(initial);
  state.counters["reliable"] = double(reliable);
  state.counters["t_G1_build"] = sum.time_edge_graph / n;
  state.counters["t_cc1"] = sum.time_initial_clustering / n;
  state.counters["t_initial"] = sum.time_initial_flowlines / n;
  state.counters["t_G2_build"] = sum.time_flowline_graph / n;
  state.counters["t_cc2"] = sum.time_reliable_clustering / n;
  state.counters["t_reliable"] = sum.time_reliable_flowlines / n;
  state.counters["t_total"] = sum.time_total / n;
}

} // namespace

BENCHMARK(BM_extract_flowlines)->Arg(0)->Arg(1)->ArgName("perturbed")->Unit(benchmark::kMillisecond)->MinTime(2.0);

BENCHMARK_MAIN();
