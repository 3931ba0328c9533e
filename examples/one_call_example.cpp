// SPDX-License-Identifier: GPL-3.0-or-later
// FlowRep in one call: read a mesh, compute its descriptive curve network (README example).
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/FlowRep/IO/read_mesh.h>
#include <CGAL/FlowRep/compute_curve_network.h>
#include <iostream>

namespace FR = CGAL::FlowRep;
using Mesh = CGAL::Surface_mesh<CGAL::Epick::Point_3>;

int main(int argc, char** argv)
{
  Mesh mesh;
  const FR::Mesh_read_result read = FR::read_mesh(argc > 1 ? argv[1] : "data/torus.obj", mesh);
  if(!read.ok()) { std::cerr << read.message << '\n'; return 1; }

  FR::Curve_network_options options;
  options.d_max = 20; // degrees: every region must have d_c < d_max
  FR::Curve_network_result<Mesh> result;
  FR::compute_curve_network(mesh, result, options);

  std::cout << result.network().number_of_curves() << " curves, " << result.network().number_of_regions()
            << " regions, max d_c " << result.max_region_error() << " deg"
            << (result.max_region_error() < options.d_max ? " < " : " >= ") << "d_max " << options.d_max << '\n';
}
