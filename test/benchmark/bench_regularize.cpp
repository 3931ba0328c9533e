// SPDX-License-Identifier: GPL-3.0-or-later
// Regularization (§4.5) and curvature re-alignment (§9.4.1) on jittered tori.
// Numbers: doc/benchmarks.md, section "Regularization and re-alignment".
#include <flowrep_shapes/test_shapes.h>

#include <CGAL/FlowRep/realign_to_curvature.h>
#include <CGAL/FlowRep/regularize_network.h>

#include <benchmark/benchmark.h>

using namespace flowrep_test;

namespace {

FR::shapes::Generated_shape jittered_torus(double scale)
{
  FR::shapes::Perturbation p;
  p.seed = 3;
  p.jitter = 0.25;
  return FR::shapes::make_shape("torus", scale, p);
}

FR::shapes::Torus_parameters torus_parameters(double scale)
{
  FR::shapes::Torus_parameters tp;
  tp.meridians = int(std::lround(tp.meridians * scale));
  tp.parallels = int(std::lround(tp.parallels * scale));
  return tp;
}

// Every 4th meridian and parallel loop: (96 s / 4) × (32 s / 4) crossings.
void BM_regularize_torus_network(benchmark::State& state)
{
  const double scale = double(state.range(0));
  const auto shape = jittered_torus(scale);
  const auto tp = torus_parameters(scale);
  FR::Mesh_context<Mesh> ctx(shape.mesh);
  FR::Curve_network<Mesh> net(ctx);
  for(int i = 0; i < tp.meridians; i += 4)
    net.add_curve(torus_meridian(tp, i));
  for(int j = 0; j < tp.parallels; j += 4)
    net.add_curve(torus_parallel(tp, j));
  std::size_t points = 0;
  for(std::size_t id : net.curve_ids())
    points += net.curve(id).vertices.size();
  unsigned int sweeps = 0;
  for(auto _ : state) {
    const auto reg = FR::regularize_network(net);
    sweeps = reg.iterations;
    benchmark::DoNotOptimize(reg.curves.data());
  }
  state.counters["faces"] = double(shape.mesh.number_of_faces());
  state.counters["curves"] = double(net.number_of_curves());
  state.counters["points"] = double(points);
  state.counters["sweeps"] = double(sweeps);
}
BENCHMARK(BM_regularize_torus_network)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond);

void BM_realign_torus(benchmark::State& state)
{
  const double scale = double(state.range(0));
  const auto shape = jittered_torus(scale);
  unsigned int sweeps = 0;
  for(auto _ : state) {
    state.PauseTiming();
    Mesh m = shape.mesh;
    state.ResumeTiming();
    const auto res = FR::realign_to_curvature(m, std::vector<V>());
    sweeps = res.iterations;
    benchmark::DoNotOptimize(m.points().data());
  }
  state.counters["faces"] = double(shape.mesh.number_of_faces());
  state.counters["sweeps"] = double(sweeps);
}
BENCHMARK(BM_realign_torus)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond);

} // namespace

BENCHMARK_MAIN();
