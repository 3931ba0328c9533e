// SPDX-License-Identifier: GPL-3.0-or-later
// The per-mesh data of FlowRep's stage 0 on a generated quad torus.
#include <CGAL/FlowRep/Mesh_context.h>
#include <flowrep_shapes/generate_shapes.h>

#include <iostream>

int main()
{
  namespace shapes = CGAL::FlowRep::shapes;
  const shapes::Mesh mesh = shapes::make_torus({/*meridians*/ 48, /*parallels*/ 16});
  const CGAL::FlowRep::Mesh_context<shapes::Mesh> context(mesh);

  std::size_t irregular = 0;
  for(auto v : vertices(mesh))
    irregular += context.is_regular(v) ? 0 : 1;
  std::cout << num_faces(mesh) << " quads, mean edge length " << context.mean_edge_length()
            << ", bbox diagonal " << context.bbox_diagonal() << ", " << irregular
            << " irregular vertices\n";
}
