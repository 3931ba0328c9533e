// SPDX-License-Identifier: GPL-3.0-or-later
// FlowRep in one call: read a mesh, compute its descriptive curve network with the
// default options. The README shows this file verbatim from the first include line
// on (the ctest readme_example_in_sync checks it).
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/FlowRep/IO/read_mesh.h>
#include <CGAL/FlowRep/compute_curve_network.h>
#include <iostream>

int main(int argc, char** argv)
{
  CGAL::Surface_mesh<CGAL::Epick::Point_3> mesh;
  const auto read = CGAL::FlowRep::read_mesh(argc > 1 ? argv[1] : "data/torus.obj", mesh);
  if(!read.ok()) { std::cerr << read.message << '\n'; return 2; }
  CGAL::FlowRep::Curve_network_result<decltype(mesh)> result;
  CGAL::FlowRep::compute_curve_network(mesh, result); // default options: d_max = 20 degrees
  std::cout << result.network().number_of_curves() << " curves, " << result.network().number_of_regions()
            << " regions, max d_c " << result.max_region_error() << " deg, d_max " << result.d_max() << " deg\n";
  return result.max_region_error() < result.d_max() ? 0 : 1; // every region is descriptive
}
