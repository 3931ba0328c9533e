// SPDX-License-Identifier: GPL-3.0-or-later
// The whole pipeline (compute_curve_network, stages 0-9) on generated shapes
// of growing size, with the per-stage times as counters.
// Numbers: doc/benchmarks.md, "Pipeline suite" (the same stages through flowrep).
#include <CGAL/FlowRep/compute_curve_network.h>
#include <flowrep_shapes/generate_shapes.h>

#include <benchmark/benchmark.h>

#include <string>

namespace FR = CGAL::FlowRep;
using FR::shapes::Mesh;

namespace {

void run_pipeline(benchmark::State& state, const std::string& name)
{
  const double scale = double(state.range(0)) / 100.0;
  const auto shape = FR::shapes::make_shape(name, scale);
  FR::Curve_network_result<Mesh> res;
  for(auto _ : state) {
    FR::compute_curve_network(shape.mesh, res, FR::Curve_network_options());
    benchmark::DoNotOptimize(res.network().number_of_curves());
  }
  state.counters["faces"] = double(num_faces(shape.mesh));
  state.counters["curves"] = double(res.network().number_of_curves());
  state.counters["dense"] = double(res.optimizer_report().dense_flowlines);
  for(const auto& s : res.timings().stages)
    state.counters[s.first] = s.second;
}

void BM_pipeline_torus(benchmark::State& state) { run_pipeline(state, "torus"); }
void BM_pipeline_spheroid(benchmark::State& state) { run_pipeline(state, "spheroid"); }

} // namespace

// torus: 3072 faces at scale 1; 160 -> ~7.9K, 310 -> ~29.5K, 640 -> ~126K faces
BENCHMARK(BM_pipeline_torus)->Arg(160)->Arg(310)->Arg(640)->Unit(benchmark::kMillisecond)->Iterations(1);
BENCHMARK(BM_pipeline_spheroid)->Arg(100)->Arg(200)->Unit(benchmark::kMillisecond)->Iterations(1);

BENCHMARK_MAIN();
