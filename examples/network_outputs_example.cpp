// SPDX-License-Identifier: GPL-3.0-or-later
// Copyright (c) 2026 The FlowRep developers.
//
// The output files of a FlowRep run (doc/design_decisions.md, "Outputs") for a
// hand-made network on a generated torus: every 8th meridian and every 4th
// parallel as flowlines. Writes OUTDIR (default out/torus_network) /network.obj,
// network.json, regions.ply, network.svg and a top and a side view.
#include <CGAL/FlowRep/Curve_network.h>
#include <CGAL/FlowRep/IO/write_network_outputs.h>
#include <CGAL/FlowRep/Mesh_context.h>
#include <CGAL/FlowRep/generate_shapes.h>

#include <iostream>
#include <string>

namespace FR = CGAL::FlowRep;
using Mesh = FR::shapes::Mesh;

int main(int argc, char** argv)
{
  const std::string outdir = argc > 1 ? argv[1] : "out/torus_network";
  FR::shapes::Torus_parameters tp;  // 96 x 32 quads; vertex (i, j) has index j + i * parallels
  const Mesh mesh = FR::shapes::make_torus(tp);
  const FR::Mesh_context<Mesh> context(mesh);
  FR::Curve_network<Mesh> network(context);
  auto at = [&](int i, int j) { return Mesh::Vertex_index(std::uint32_t(j % tp.parallels + (i % tp.meridians) * tp.parallels)); };
  for(int i = 0; i < tp.meridians; i += 8) {
    FR::Network_curve<Mesh> c;
    c.closed = true;
    c.strand = 0;
    for(int j = 0; j < tp.parallels; ++j)
      c.vertices.push_back(at(i, j));
    network.add_curve(c);
  }
  for(int j = 0; j < tp.parallels; j += 4) {
    FR::Network_curve<Mesh> c;
    c.closed = true;
    c.strand = 1;
    for(int i = 0; i < tp.meridians; ++i)
      c.vertices.push_back(at(i, j));
    network.add_curve(c);
  }

  FR::Network_json_info info;
  info.input_path = "torus (generated)";
  FR::Network_outputs_options options;
  options.svg.color_flowlines_by_strand = true;
  options.views = {FR::Svg_view{0, 90}, FR::Svg_view{-90, 0}};
  const FR::Network_outputs_result r = FR::write_network_outputs(outdir, network, info, options);
  if(!r.ok) {
    std::cerr << r.message << "\n";
    return 1;
  }
  for(const std::string& f : r.files)
    std::cout << "wrote " << f << "\n";
  return 0;
}
