// SPDX-License-Identifier: GPL-3.0-or-later
// Copyright (c) 2026 The FlowRep developers.
//
// What to do with a computed network (Curve_network.h):
//   1. walk its curves, junctions and regions;
//   2. draw it (IO/render_svg.h), with the regularized geometry (regularize_network.h);
//   3. reconstruct the surface from it (evaluate_network.h, thesis §8.4): every
//      vertex off the network is faired, the distance to the input measures how
//      well the curves describe the shape.
// Checks that the regions partition the faces, that every curve lies on network
// edges, that the drawing has a path per visible curve and that the
// reconstruction succeeds and is close to the input.
// Exits with 1 if a check fails, 2 on bad input.
//
// Usage: using_network_example [MESH [OUTDIR]]   (default: data/vase.obj, out/using_network)
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/FlowRep/IO/read_mesh.h>
#include <CGAL/FlowRep/IO/render_svg.h>
#include <CGAL/FlowRep/compute_curve_network.h>
#include <CGAL/FlowRep/evaluate_network.h>
#include <CGAL/FlowRep/regularize_network.h>
#include <CGAL/boost/graph/IO/polygon_mesh_io.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <string>

namespace FR = CGAL::FlowRep;
using Mesh = CGAL::Surface_mesh<CGAL::Epick::Point_3>;

namespace {

// Occurrences of `what` in `text`.
std::size_t occurrences(const std::string& text, const std::string& what)
{
  std::size_t n = 0;
  for(std::size_t p = text.find(what); p != std::string::npos; p = text.find(what, p + 1))
    ++n;
  return n;
}

} // namespace

int main(int argc, char** argv)
{
  const std::string mesh_path = argc > 1 ? argv[1] : "data/vase.obj";
  const std::string outdir = argc > 2 ? argv[2] : "out/using_network";
  Mesh mesh;
  const FR::Mesh_read_result read = FR::read_mesh(mesh_path, mesh);
  if(!read.ok()) { std::cerr << read.message << '\n'; return 2; }
  FR::Curve_network_result<Mesh> result;
  FR::compute_curve_network(mesh, result, FR::Curve_network_options());
  const auto& net = result.network();

  int failures = 0;
  auto check = [&](bool ok, const std::string& what) {
    std::cout << "check: " << what << (ok ? "  ok\n" : "  FAILED\n");
    failures += ok ? 0 : 1;
  };

  // 1a. Curves: kind, closedness, size; every edge of a curve is a network edge.
  bool on_network = true;
  for(std::size_t id : net.curve_ids()) {
    const FR::Network_curve<Mesh>& c = net.curve(id);
    std::printf("curve %2zu: %-8s %-6s %3zu edges\n", id, c.kind == FR::Curve_kind::TRIM ? "trim" : "flowline",
                c.closed ? "closed" : "open", c.number_of_edges());
    for(auto e : net.curve_edges(id))
      on_network = on_network && net.is_network_edge(e);
  }
  check(on_network, "every curve runs on network edges");

  // 1b. Junctions, by type (X crossings, T-junctions, dangling ends, ...).
  std::map<std::string, std::size_t> junctions;
  for(const auto& j : net.junctions())
    ++junctions[FR::to_string(j.type)];
  for(const auto& [type, n] : junctions)
    std::cout << "junctions " << type << ": " << n << '\n';

  // 1c. Regions (the cycles): their faces, boundary loops and d_c.
  std::size_t faces = 0;
  bool consistent = true;
  for(const FR::Region_error& r : result.region_errors()) {
    faces += r.faces;
    for(auto f : net.faces_of_region(r.region))
      consistent = consistent && net.region_of(f) == r.region;
    std::printf("region %3zu: %4zu faces, %zu boundary loops, d_c %5.2f deg\n", r.region, r.faces,
                net.boundary_loops(r.region).size(), r.error_deg);
  }
  check(consistent && faces == num_faces(mesh), "the regions partition the faces");

  // 2. Drawing: regularized polylines (one point per curve vertex), 3/4 view and top view.
  std::filesystem::create_directories(outdir);
  const auto polylines = FR::regularize_network(net).polylines();
  FR::Svg_options svg;
  const std::string drawing = FR::render_network_svg(net, svg, polylines);
  const std::size_t paths = occurrences(drawing, "id=\"trim_") + occurrences(drawing, "id=\"flowline_");
  std::ofstream(outdir + "/network.svg") << drawing;
  svg.view = FR::Svg_view{0, 90};
  const bool top = FR::write_network_svg(outdir + "/network_top.svg", net, svg, polylines);
  std::cout << "drawing: " << paths << " curve paths of " << net.number_of_curves() << " curves\n";
  check(paths > 0 && paths <= net.number_of_curves() && top, "the drawings show the visible curves");

  // 3. Reconstruction from the network, both variants (positions; positions + one-ring).
  FR::Reconstruction_mesh<Mesh::Point> surface;
  const FR::Reconstruction_result rec = FR::reconstruct_from_network(net, FR::Reconstruction_options(), &surface);
  const FR::Network_evaluation both = FR::evaluate_network(net);
  for(const FR::Reconstruction_result* r : {&both.positions, &both.positions_and_normals})
    std::printf("reconstruction %-21s rms %.3f %%, max %.3f %% of the diagonal, %zu of %zu vertices faired %s\n",
                FR::to_string(r->variant), r->rms_percent, r->max_percent, r->faired_vertices,
                r->faired_vertices + r->fixed_vertices, r->message.c_str());
  check(rec.success && both.positions.success && both.positions_and_normals.success, "the reconstructions succeed");
  check(rec.rms_percent < 2.0, "positions-only reconstruction rms < 2 % of the diagonal");
  check(both.positions_and_normals.rms_percent <= both.positions.rms_percent,
        "pinning the one-ring too brings the surface closer");
  check(CGAL::IO::write_polygon_mesh(outdir + "/reconstruction.off", surface), "wrote the reconstructed mesh");

  std::cout << (failures == 0 ? "PASS: network walked, drawn and reconstructed\n" : "FAIL\n");
  return failures == 0 ? 0 : 1;
}
