// SPDX-License-Identifier: GPL-3.0-or-later
// Copyright (c) 2026 The FlowRep developers.
//
// A custom model of the concept NetworkOptimizerTraits (Network_optimizer_traits.h):
// the thesis cost p_f + d_f (Eq. 4.1) plus a penalty proportional to the length
// of the flowline. The simplification removes the flowline of largest cost first
// (§7.2.1), so long flowlines go first and the network keeps shorter ones where
// the descriptiveness constraint allows it.
//
// The example runs the pipeline with the default traits and with the custom
// one and checks that (1) the custom cost was used, (2) the two networks
// differ, the custom one with less flowline length, and (3) both still meet d_max (every region has d_c < d_max).
// Exits with 1 if a check fails, 2 on bad input.
//
// Usage: custom_traits_example [MESH]    (default: data/vase.obj)
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/FlowRep/IO/read_mesh.h>
#include <CGAL/FlowRep/compute_curve_network.h>

#include <cmath>
#include <cstdio>
#include <iostream>
#include <set>
#include <vector>

namespace FR = CGAL::FlowRep;
using Mesh = CGAL::Surface_mesh<CGAL::Epick::Point_3>;

// The model. The optimizer calls cost(m) with a flowline-measures object m
// (see the concept page); only the measures called here are computed.
struct Length_penalizing_traits
{
  double degrees_per_unit = 0;      // penalty per model unit of flowline length
  std::size_t* calls = nullptr;     // counts the cost evaluations (for the check below)

  template <class FlowlineMeasures>
  double cost(const FlowlineMeasures& m) const
  {
    if(calls != nullptr)
      ++*calls;
    return m.projectivity() + m.dominance() + degrees_per_unit * m.length();
  }

  // A model may also define `bool allow_removal(const FlowlineMeasures& m) const`
  // to veto single removals (see Keep_loops_traits in the manual).
};

namespace {

using Result = FR::Curve_network_result<Mesh>;

// The flowlines of a network as a set of vertex paths, to compare two networks.
std::set<std::vector<std::size_t>> flowline_paths(const Result& r)
{
  std::set<std::vector<std::size_t>> paths;
  for(std::size_t id : r.network().curve_ids())
    if(r.network().curve(id).kind == FR::Curve_kind::FLOWLINE) {
      std::vector<std::size_t> p;
      for(auto v : r.network().curve(id).vertices)
        p.push_back(std::size_t(v));
      paths.insert(p);
    }
  return paths;
}

// Total length of the flowlines (model units) of a network.
double flowline_length(const Result& r)
{
  double len = 0;
  for(std::size_t id : r.network().curve_ids()) {
    const auto& c = r.network().curve(id);
    if(c.kind != FR::Curve_kind::FLOWLINE)
      continue;
    const std::size_t n = c.vertices.size();
    for(std::size_t i = 0; i + (c.closed ? 0 : 1) < n; ++i)
      len += std::sqrt(CGAL::squared_distance(r.context().mesh().point(c.vertices[i]),
                                              r.context().mesh().point(c.vertices[(i + 1) % n])));
  }
  return len;
}

void print(const char* name, const Result& r)
{
  std::printf("%-9s %2zu flowlines, total length %7.3f, %3zu regions, max d_c %5.2f deg\n", name,
              flowline_paths(r).size(), flowline_length(r), r.network().number_of_regions(), r.max_region_error());
}

} // namespace

int main(int argc, char** argv)
{
  Mesh mesh;
  const FR::Mesh_read_result read = FR::read_mesh(argc > 1 ? argv[1] : "data/vase.obj", mesh);
  if(!read.ok()) { std::cerr << read.message << '\n'; return 2; }
  FR::Curve_network_options options;
  options.d_max = 20; // degrees

  // The default model, Descriptive_network_traits: cost = p_f + d_f.
  Result reference;
  FR::compute_curve_network(mesh, reference, options);

  // The custom model: 2 degrees of cost per mean edge length h of flowline.
  std::size_t calls = 0;
  Length_penalizing_traits traits;
  traits.degrees_per_unit = 2.0 / FR::Mesh_context<Mesh>(mesh).mean_edge_length();
  traits.calls = &calls;
  Result custom; // the traits type is deduced from the last argument
  FR::compute_curve_network(mesh, custom, options, CGAL::parameters::default_values(), traits);
  // Step by step works the same: FR::Curve_network_extractor<Mesh, Length_penalizing_traits>
  //   ex(mesh, options, get(CGAL::vertex_point, mesh), CGAL::Epick(), traits);

  print("default", reference);
  print("custom", custom);
  std::printf("custom cost evaluated %zu times\n", calls);

  int failures = 0;
  auto check = [&](bool ok, const char* what) {
    std::cout << "check: " << what << (ok ? "  ok\n" : "  FAILED\n");
    failures += ok ? 0 : 1;
  };
  check(calls > 0, "the optimizer used the custom cost");
  check(flowline_paths(custom) != flowline_paths(reference), "the custom network differs from the default one");
  check(flowline_length(custom) < flowline_length(reference), "the length penalty shortens the flowlines in total");
  check(reference.max_region_error() < options.d_max, "default network: max d_c < d_max");
  check(custom.max_region_error() < options.d_max, "custom network: max d_c < d_max");
  std::cout << (failures == 0 ? "PASS: custom traits network differs and meets d_max\n" : "FAIL\n");
  return failures == 0 ? 0 : 1;
}
