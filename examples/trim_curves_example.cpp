// SPDX-License-Identifier: GPL-3.0-or-later
// Copyright (c) 2026 The FlowRep developers.
//
// Stage 1 only: the trim curves of a mesh (detect_trim_curves.h, thesis §7.1.1):
// open boundaries, sharp creases (dihedral angle) and strong ridges (crest
// lines of CGAL::Ridge_approximation snapped to mesh edges, which find a crease
// rounded over a few edge rows). Prints every curve, writes them as OBJ
// polylines (IO/write_trim_curves_obj.h) and checks
//   - the number of curves (with --expect N),
//   - that every curve is a consistent edge path,
//   - that the OBJ file holds one polyline per curve.
// Exits with 1 if a check fails, 2 on bad usage or input.
//
// Usage: trim_curves_example MESH [--expect N] [-o OUT.obj]
//   e.g. trim_curves_example data/beveled_crease.obj --expect 2 -o trims.obj
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/FlowRep/IO/read_mesh.h>
#include <CGAL/FlowRep/IO/write_trim_curves_obj.h>
#include <CGAL/FlowRep/Mesh_context.h>
#include <CGAL/FlowRep/detect_trim_curves.h>

#include <cstdio>
#include <fstream>
#include <iostream>
#include <string>

namespace FR = CGAL::FlowRep;
using Mesh = CGAL::Surface_mesh<CGAL::Epick::Point_3>;

int main(int argc, char** argv)
{
  std::string mesh_path, out_path = "trims.obj";
  long expected = -1;
  for(int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if(a == "--expect" && i + 1 < argc)
      expected = std::stol(argv[++i]);
    else if(a == "-o" && i + 1 < argc)
      out_path = argv[++i];
    else if(mesh_path.empty() && !a.empty() && a[0] != '-')
      mesh_path = a;
    else
      mesh_path.clear(), i = argc; // bad usage
  }
  if(mesh_path.empty()) {
    std::cerr << "usage: trim_curves_example MESH [--expect N] [-o OUT.obj]\n";
    return 2;
  }

  Mesh mesh;
  const FR::Mesh_read_result read = FR::read_mesh(mesh_path, mesh);
  if(!read.ok()) { std::cerr << read.message << '\n'; return 2; }

  // The defaults (doc/design_decisions.md, "Trim curves"): creases above 45°,
  // ridges of strength >= 0.6 / h.
  const FR::Mesh_context<Mesh> context(mesh);
  FR::Trim_curve_options options;
  FR::Trim_curve_statistics stats; // optional: what each step found
  const std::vector<FR::Trim_curve<Mesh>> trims = FR::detect_trim_curves(context, options, &stats);

  std::cout << mesh_path << ": " << stats.boundary_edges << " boundary edges, " << stats.crease_edges
            << " crease edges, " << stats.strong_ridge_lines << " of " << stats.ridge_lines
            << " crest lines strong enough (" << stats.snapped_ridge_edges << " snapped edges)\n";
  bool consistent = true;
  for(std::size_t i = 0; i < trims.size(); ++i) {
    const FR::Trim_curve<Mesh>& t = trims[i];
    std::printf("  trim_%zu: %-8s %-6s %zu edges\n", i, FR::trim_source_name(t.source), t.closed ? "closed" : "open",
                t.halfedges.size());
    // halfedges[k] runs from vertices[k] to vertices[k + 1] (to vertices[0] at the end of a loop)
    consistent = consistent && !t.halfedges.empty() &&
                 t.halfedges.size() + (t.closed ? 0 : 1) == t.vertices.size();
    for(std::size_t k = 0; consistent && k < t.halfedges.size(); ++k)
      consistent = source(t.halfedges[k], mesh) == t.vertices[k] &&
                   target(t.halfedges[k], mesh) == t.vertices[(k + 1) % t.vertices.size()];
  }
  std::cout << trims.size() << " trim curves\n";

  if(!FR::write_trim_curves_obj(out_path, mesh, trims)) {
    std::cerr << "cannot write " << out_path << '\n';
    return 2;
  }
  std::size_t objects = 0; // one "o trim_<i>" line per curve
  std::ifstream in(out_path);
  for(std::string line; std::getline(in, line);)
    objects += line.rfind("o trim_", 0) == 0;
  std::cout << "wrote " << out_path << '\n';

  int failures = 0;
  auto check = [&](bool ok, const std::string& what) {
    std::cout << "check: " << what << (ok ? "  ok\n" : "  FAILED\n");
    failures += ok ? 0 : 1;
  };
  if(expected >= 0)
    check(trims.size() == std::size_t(expected), "expected " + std::to_string(expected) + " trim curves");
  check(consistent, "every trim curve is a consistent edge path");
  check(objects == trims.size(), "the OBJ file has one polyline per curve");
  std::cout << (failures == 0 ? "PASS: " + std::to_string(trims.size()) + " trim curves\n" : std::string("FAIL\n"));
  return failures == 0 ? 0 : 1;
}
