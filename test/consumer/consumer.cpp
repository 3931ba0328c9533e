// SPDX-License-Identifier: GPL-3.0-or-later
// A program built against an installed FlowRep (see CMakeLists.txt here): a unit
// cube made of six quads, whose mean edge length is exactly 1, and the network.json
// of its empty network (IO/write_network.h needs nlohmann-json: FlowRep::FlowRep
// must bring it in), and its network.html (IO/write_network_html.h includes the header
// generated at build time: it must be installed too).
#include <CGAL/FlowRep.h>
#include <CGAL/FlowRep/IO/write_network.h>
#include <CGAL/FlowRep/IO/write_network_html.h>
#include <CGAL/FlowRep/Mesh_context.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>

#include <cmath>
#include <cstdlib>
#include <iostream>
#include <sstream>

int main()
{
  using K = CGAL::Exact_predicates_inexact_constructions_kernel;
  using Mesh = CGAL::Surface_mesh<K::Point_3>;
  Mesh mesh;
  Mesh::Vertex_index v[8];
  for(int i = 0; i < 8; ++i)
    v[i] = mesh.add_vertex(K::Point_3(i & 1, (i >> 1) & 1, (i >> 2) & 1));
  const int quads[6][4] = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4},
                           {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
  for(const auto& q : quads)
    if(mesh.add_face(v[q[0]], v[q[1]], v[q[2]], v[q[3]]) == Mesh::null_face())
      return EXIT_FAILURE;

  const CGAL::FlowRep::Mesh_context<Mesh> context(mesh);
  const CGAL::FlowRep::Curve_network<Mesh> network(context);
  const auto json = CGAL::FlowRep::network_to_json(network, CGAL::FlowRep::Network_json_info());
  std::ostringstream html;
  CGAL::FlowRep::write_network_html(
      html, network, {CGAL::FlowRep::network_html_level(network, 20, CGAL::FlowRep::summarize_network_topology(network))});
  const bool page = html.str().find("id=\"flowrep-three\">") != std::string::npos && html.str().size() > 700000;
  std::cout << "FlowRep " << CGAL::FlowRep::version_string << '\n'
            << "network.html: " << html.str().size() << " bytes\n"
            << "faces: " << context.number_of_faces() << '\n'
            << "mean edge length: " << context.mean_edge_length() << '\n'
            << "network.json schema_version: " << json["schema_version"] << '\n';
  return page && std::abs(context.mean_edge_length() - 1.0) < 1e-12 &&
                 json["schema_version"] == CGAL::FlowRep::json_schema_version
             ? EXIT_SUCCESS
             : EXIT_FAILURE;
}
