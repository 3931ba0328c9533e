// SPDX-License-Identifier: GPL-3.0-or-later
// Copyright (c) 2026 The FlowRep developers.
//
// corpus_tool: the two CGAL steps of the real-mesh corpus (data/real/).
//
//   corpus_tool isotropic IN OUT [ANGLE_DEG]
//     CGAL's isotropic remeshing of IN split into triangles (the non-aligned version (d) of
//     a generated shape, written once by data/real/make_corpus.sh): triangulate_faces(),
//     then isotropic_remeshing() with the target edge length = IN's mean edge length,
//     3 iterations, the sharp edges of detect_sharp_edges() (dihedral angle above
//     ANGLE_DEG, default 40) and the border kept as constrained polylines (their vertices
//     move only along them). Writes OUT as OBJ with 17 digits.
//
//   corpus_tool vsa IN [PROXIES]
//     Times CGAL's Variational Shape Approximation on IN as test/corpus/check_corpus.py
//     sets it beside FlowRep: a copy split into triangles, approximate_triangle_mesh() with
//     PROXIES proxies (default 50). Prints "vsa_seconds S faces F" (wall time of the
//     triangulation and the approximation, the reading excluded).

#include <CGAL/FlowRep/IO/read_mesh.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/detect_features.h>
#include <CGAL/Polygon_mesh_processing/remesh.h>
#include <CGAL/Polygon_mesh_processing/triangulate_faces.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/Surface_mesh_approximation/approximate_triangle_mesh.h>

#include <chrono>
#include <cmath>
#include <cstdlib>
#include <iostream>
#include <string>

namespace FR = CGAL::FlowRep;
namespace PMP = CGAL::Polygon_mesh_processing;
using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Mesh = CGAL::Surface_mesh<Kernel::Point_3>;

namespace {

int usage()
{
  std::cerr << "usage: corpus_tool isotropic IN OUT [ANGLE_DEG]\n"
               "       corpus_tool vsa IN [PROXIES]\n";
  return 2;
}

bool read(const std::string& path, Mesh& mesh)
{
  FR::Mesh_read_options options;
  options.require_quads = false;
  const FR::Mesh_read_result r = FR::read_mesh(path, mesh, options);
  if(!r.ok())
    std::cerr << "corpus_tool: error: " << FR::to_string(r.status) << ": " << r.message << "\n";
  return r.ok();
}

double mean_edge_length(const Mesh& mesh)
{
  double sum = 0;
  for(Mesh::Edge_index e : mesh.edges())
    sum += std::sqrt(CGAL::squared_distance(mesh.point(mesh.vertex(e, 0)), mesh.point(mesh.vertex(e, 1))));
  return mesh.number_of_edges() > 0 ? sum / double(mesh.number_of_edges()) : 0.0;
}

int isotropic(const std::string& in, const std::string& out, double angle_deg)
{
  Mesh mesh;
  if(!read(in, mesh))
    return 1;
  const double target = mean_edge_length(mesh);
  if(!PMP::triangulate_faces(mesh))
  {
    std::cerr << "corpus_tool: error: " << in << " could not be triangulated\n";
    return 1;
  }
  auto sharp = mesh.add_property_map<Mesh::Edge_index, bool>("e:sharp", false).first;
  PMP::detect_sharp_edges(mesh, angle_deg, sharp);
  std::size_t sharp_edges = 0;
  for(Mesh::Edge_index e : mesh.edges())
    sharp_edges += sharp[e] ? 1 : 0;
  PMP::isotropic_remeshing(faces(mesh), target, mesh,
                           CGAL::parameters::number_of_iterations(3).edge_is_constrained_map(sharp)
                               .protect_constraints(false));
  mesh.collect_garbage();
  if(!FR::write_mesh(out, mesh))
  {
    std::cerr << "corpus_tool: error: cannot write " << out << "\n";
    return 1;
  }
  std::cout << out << ": " << mesh.number_of_faces() << " triangles, target edge length " << target << ", "
            << sharp_edges << " sharp edges constrained\n";
  return 0;
}

int vsa(const std::string& in, std::size_t proxies)
{
  Mesh mesh;
  if(!read(in, mesh))
    return 1;
  const auto t0 = std::chrono::steady_clock::now();
  if(!PMP::triangulate_faces(mesh))
  {
    std::cerr << "corpus_tool: error: " << in << " could not be triangulated\n";
    return 1;
  }
  auto proxy = mesh.add_property_map<Mesh::Face_index, std::size_t>("f:proxy", 0).first;
  CGAL::Surface_mesh_approximation::approximate_triangle_mesh(
      mesh, CGAL::parameters::max_number_of_proxies(proxies).face_proxy_map(proxy));
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::cout << "vsa_seconds " << seconds << " faces " << mesh.number_of_faces() << "\n";
  return 0;
}

} // namespace

int main(int argc, char** argv)
{
  if(argc < 3)
    return usage();
  const std::string command = argv[1];
  if(command == "isotropic" && (argc == 4 || argc == 5))
    return isotropic(argv[2], argv[3], argc == 5 ? std::atof(argv[4]) : 40.0);
  if(command == "vsa" && (argc == 3 || argc == 4))
  {
    const long proxies = argc == 4 ? std::atol(argv[3]) : 50;
    if(proxies < 1)
      return usage();
    return vsa(argv[2], std::size_t(proxies));
  }
  return usage();
}
