// SPDX-License-Identifier: GPL-3.0-or-later
// The per-mesh data of FlowRep's stage 0 on a mesh file (the bundled torus by default).
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/FlowRep/IO/read_mesh.h>
#include <CGAL/FlowRep/Mesh_context.h>

#include <iostream>

int main(int argc, char** argv)
{
  using Mesh = CGAL::Surface_mesh<CGAL::Epick::Point_3>;
  Mesh mesh;
  const auto read = CGAL::FlowRep::read_mesh(argc > 1 ? argv[1] : "data/torus.obj", mesh);
  if(!read.ok()) {
    std::cerr << read.message << '\n';
    return 2;
  }
  const CGAL::FlowRep::Mesh_context<Mesh> context(mesh);

  std::size_t irregular = 0;
  for(auto v : vertices(mesh))
    irregular += context.is_regular(v) ? 0 : 1;
  std::cout << num_faces(mesh) << " quads, mean edge length " << context.mean_edge_length()
            << ", bbox diagonal " << context.bbox_diagonal() << ", " << irregular
            << " irregular vertices\n";
}
