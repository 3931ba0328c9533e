// SPDX-License-Identifier: GPL-3.0-or-later
// Stage 1 timings (doc/benchmarks.md, "Trim curves"): jet fitting, Ridges_3 +
// snapping + chaining, and the whole detect_trim_curves() call, on ~30K-face
// quad meshes. The CPU column is the CPU time of the whole process (all threads).
#include <CGAL/FlowRep/compute_principal_curvatures.h>
#include <CGAL/FlowRep/detect_trim_curves.h>
#include <flowrep_shapes/generate_shapes.h>


#include <benchmark/benchmark.h>

#include <cmath>
#include <map>
#include <string>

namespace FR = CGAL::FlowRep;
using FR::shapes::Mesh;

namespace {

// 256 x 120 = 30720 quads, no trim curves.
const Mesh& torus_30k()
{
  static const Mesh mesh = [] {
    FR::shapes::Torus_parameters tp;
    tp.meridians = 256;
    tp.parallels = 120;
    return FR::shapes::make_torus(tp);
  }();
  return mesh;
}

// The generated capped cylinder (two sharp rims) and beveled crease (two
// rims beveled over two edge rows: the Ridges_3 case), scaled to ~30K faces.
const Mesh& generated_30k(const char* name)
{
  static std::map<std::string, Mesh> cache;
  auto it = cache.find(name);
  if(it == cache.end()) {
    double scale = 1.0;
    for(int k = 0; k < 2; ++k) { // face count grows with scale^2
      const std::size_t f = num_faces(FR::shapes::make_shape(name, scale).mesh);
      scale *= std::sqrt(30000.0 / double(f));
    }
    it = cache.emplace(name, FR::shapes::make_shape(name, scale).mesh).first;
  }
  return it->second;
}

const char* shape_name(int id) { return id == 0 ? "torus" : id == 1 ? "capped_cylinder" : "beveled_crease"; }
const Mesh& shape(int id) { return id == 0 ? torus_30k() : generated_30k(shape_name(id)); }

void BM_principal_curvatures(benchmark::State& state)
{
  const Mesh& mesh = shape(int(state.range(0)));
  const FR::Mesh_context<Mesh> ctx(mesh);
  FR::Principal_curvature_options opt;
  opt.threads = unsigned(state.range(1));
  for(auto _ : state) {
    auto pc = FR::compute_principal_curvatures(ctx, opt);
    benchmark::DoNotOptimize(pc);
  }
  state.SetLabel(std::string(shape_name(int(state.range(0)))) + " " + std::to_string(num_vertices(mesh)) + " V, " +
                 std::to_string(num_faces(mesh)) + " F");
}

// Ridges_3 on the triangulated copy, snapping, creases, chaining: everything
// after jet fitting.
void BM_trims_after_curvature(benchmark::State& state)
{
  const Mesh& mesh = shape(int(state.range(0)));
  const FR::Mesh_context<Mesh> ctx(mesh);
  const auto pc = FR::compute_principal_curvatures(ctx);
  std::size_t n = 0;
  for(auto _ : state) {
    auto curves = FR::detect_trim_curves(ctx, pc);
    n = curves.size();
    benchmark::DoNotOptimize(curves);
  }
  state.SetLabel(std::string(shape_name(int(state.range(0)))) + ", " + std::to_string(n) + " trim curves");
}

// The whole stage: Mesh_context, jet fitting (threads), ridges, trims.
void BM_detect_trim_curves(benchmark::State& state)
{
  const Mesh& mesh = shape(int(state.range(0)));
  FR::Trim_curve_options opt;
  opt.curvature.threads = unsigned(state.range(1));
  std::size_t n = 0;
  for(auto _ : state) {
    auto curves = FR::detect_trim_curves(mesh, opt);
    n = curves.size();
    benchmark::DoNotOptimize(curves);
  }
  state.SetLabel(std::string(shape_name(int(state.range(0)))) + ", " + std::to_string(n) + " trim curves");
}

} // namespace

BENCHMARK(BM_principal_curvatures)->ArgsProduct({{0, 1, 2}, {1, 2}})->Unit(benchmark::kMillisecond)->MeasureProcessCPUTime()->UseRealTime();
BENCHMARK(BM_trims_after_curvature)->DenseRange(0, 2)->Unit(benchmark::kMillisecond)->MeasureProcessCPUTime()->UseRealTime();
BENCHMARK(BM_detect_trim_curves)->ArgsProduct({{0, 1, 2}, {1, 2}})->Unit(benchmark::kMillisecond)->MeasureProcessCPUTime()->UseRealTime();
BENCHMARK_MAIN();
