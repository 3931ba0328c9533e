// SPDX-License-Identifier: GPL-3.0-or-later
// Copyright (c) 2026 The FlowRep developers.
// Curvature-aligned quad-dominant remeshing of a mesh file or of a generated
// shape made non-aligned (triangulated, then isotropically remeshed, creases kept):
//   remesh (mesh.obj | shape:NAME[@SCALE]) [out.obj] [in=input.obj] [key=value ...]
// in=PATH writes the input as remeshed (the non-aligned shape) to PATH.
// keys: target (edge length), faces (target_face_count), ratio (working_edge_ratio), pull (curvature_pull),
// saturation (anisotropy_saturation), smoothing (curvature_smoothing), flat (flat_one_ring_release, 0/1),
// orientation, position (sweeps per level), relax, max_degree, cleanup, crease (deg: the
// dihedral creases of detect_sharp_edges instead of the trim edges),
// jet (degree of the curvature fit), rings, neighbours (its neighbourhood), threads (0 = all cores),
// measure (0: skip the alignment and Hausdorff measures, print the counts and times only).
// Prints the face counts, the alignment with the principal directions before and
// after (curvature_alignment_deg), the two-sided Hausdorff distance and the times.

#include <flowrep_shapes/generate_shapes.h>
#include <CGAL/FlowRep/remesh_curvature_aligned.h>

#include <CGAL/Polygon_mesh_processing/detect_features.h>
#include <CGAL/Polygon_mesh_processing/distance.h>
#include <CGAL/Polygon_mesh_processing/remesh.h>
#include <CGAL/Polygon_mesh_processing/triangulate_faces.h>
#include <CGAL/boost/graph/IO/polygon_mesh_io.h>

#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <string>

namespace FR = CGAL::FlowRep;
namespace PMP = CGAL::Polygon_mesh_processing;
using Mesh = FR::shapes::Mesh;

static bool load_input(const std::string& what, Mesh& mesh)
{
  if(what.rfind("shape:", 0) != 0)
    return CGAL::IO::read_polygon_mesh(what, mesh) && !faces(mesh).empty();
  std::string name = what.substr(6);
  double scale = 1.0;
  const std::size_t at = name.find('@');
  if(at != std::string::npos) {
    scale = std::stod(name.substr(at + 1));
    name = name.substr(0, at);
  }
  mesh = FR::shapes::make_shape(name, scale).mesh;
  const double h = FR::shapes::internal::mean_edge_length(mesh);
  PMP::triangulate_faces(mesh);
  // as the corpus' isotropic meshes (data/real/README.md): creases above 40 degrees and the border kept
  auto sharp = mesh.add_property_map<Mesh::Edge_index, bool>("e:sharp", false).first;
  PMP::detect_sharp_edges(mesh, 40.0, sharp);
  for(auto e : edges(mesh))
    if(mesh.is_border(e))
      sharp[e] = true;
  PMP::isotropic_remeshing(faces(mesh), h, mesh,
                           CGAL::parameters::number_of_iterations(3).edge_is_constrained_map(sharp));
  mesh.remove_property_map(sharp);
  mesh.collect_garbage();
  return true;
}

static void set_option(FR::Curvature_aligned_remeshing_options& o, const std::string& key, double value)
{
  if(key == "target") o.target_edge_length = value;
  else if(key == "faces") o.target_face_count = std::size_t(value);
  else if(key == "ratio") o.working_edge_ratio = value;
  else if(key == "pull") o.curvature_pull = value;
  else if(key == "saturation") o.anisotropy_saturation = value;
  else if(key == "smoothing") o.curvature_smoothing = int(value);
  else if(key == "flat") o.flat_one_ring_release = value != 0;
  else if(key == "orientation") o.orientation_iterations = int(value);
  else if(key == "position") o.position_iterations = int(value);
  else if(key == "relax") o.relaxation_iterations = int(value);
  else if(key == "max_degree") o.max_face_degree = std::size_t(value);
  else if(key == "cleanup") o.cleanup_iterations = unsigned(value);
  else if(key == "crease") { // the dihedral creases of detect_sharp_edges instead of the trim edges
    o.crease_source = FR::Remesh_crease_source::SHARP_EDGES;
    o.crease_angle_deg = value;
  }
  else if(key == "jet") o.curvature.jet_degree = o.curvature.monge_degree = std::size_t(value);
  else if(key == "rings") o.curvature.min_rings = std::size_t(value);
  else if(key == "neighbours") o.curvature.min_neighbours = std::size_t(value);
  else if(key == "threads") o.threads = o.curvature.threads = o.trim_curves.curvature.threads = unsigned(value);
  else throw std::invalid_argument("unknown option " + key);
}

int main(int argc, char** argv)
{
  if(argc < 2) {
    std::cerr << "usage: remesh (mesh.obj | shape:NAME[@SCALE]) [out.obj] [in=input.obj] [key=value ...]\n";
    return 2;
  }
  Mesh input;
  if(!load_input(argv[1], input)) {
    std::cerr << "cannot read " << argv[1] << "\n";
    return 2;
  }
  std::string out_path, in_path;
  bool measure = true;
  FR::Curvature_aligned_remeshing_options options;
  for(int i = 2; i < argc; ++i) {
    const std::string arg = argv[i];
    const std::size_t eq = arg.find('=');
    if(eq == std::string::npos)
      out_path = arg;
    else if(arg.substr(0, eq) == "in")
      in_path = arg.substr(eq + 1);
    else if(arg.substr(0, eq) == "measure")
      measure = std::stod(arg.substr(eq + 1)) != 0;
    else
      set_option(options, arg.substr(0, eq), std::stod(arg.substr(eq + 1)));
  }
  if(!in_path.empty() && !CGAL::IO::write_polygon_mesh(in_path, input, CGAL::parameters::stream_precision(17))) {
    std::cerr << "cannot write " << in_path << "\n";
    return 1;
  }
  Mesh output;
  const FR::Curvature_aligned_remeshing_result r = FR::remesh_curvature_aligned(input, output, options);
  if(!r.ok()) {
    std::cerr << r.message << "\n";
    return 1;
  }
  if(!measure)
    std::printf("input %zu faces; output %zu faces, %.1f %% quads, %zu triangles, %zu irregular vertices, %zu border edges\n"
                "time %.3f s (preparation %.3f, fields %.3f, extraction %.3f), %zu working vertices, %zu levels\n",
                std::size_t(num_faces(input)), r.faces, 100 * r.quad_share(), r.triangles, r.irregular_vertices,
                r.border_edges, r.seconds, r.seconds_preparation, r.seconds_fields, r.seconds_extraction,
                r.working_vertices, r.hierarchy_levels);
  // written before the measures, so that a mesh the measures cannot handle is still there to look at
  if(!out_path.empty() && !CGAL::IO::write_polygon_mesh(out_path, output, CGAL::parameters::stream_precision(10))) {
    std::cerr << "cannot write " << out_path << "\n";
    return 1;
  }
  if(!measure)
    return 0;
  const FR::Mesh_context<Mesh> in_ctx(input), out_ctx(output);
  Mesh tin = input, tout = output; // the distance needs triangles
  PMP::triangulate_faces(tin);
  PMP::triangulate_faces(tout);
  const double hd = std::max(PMP::approximate_Hausdorff_distance<CGAL::Sequential_tag>(tin, tout),
                             PMP::approximate_Hausdorff_distance<CGAL::Sequential_tag>(tout, tin));
  std::printf("input %zu faces, alignment %.2f deg; output %zu faces, %.1f %% quads, %zu triangles, "
              "%zu irregular vertices, %zu border edges, alignment %.2f deg, Hausdorff %.3f %% of the diagonal\n"
              "time %.3f s (preparation %.3f, fields %.3f, extraction %.3f), %zu working vertices, %zu levels\n",
              std::size_t(num_faces(input)), FR::curvature_alignment_deg(in_ctx), r.faces, 100 * r.quad_share(),
              r.triangles, r.irregular_vertices, r.border_edges, FR::curvature_alignment_deg(out_ctx),
              100 * hd / CGAL::to_double(in_ctx.bbox_diagonal()), r.seconds, r.seconds_preparation, r.seconds_fields,
              r.seconds_extraction, r.working_vertices, r.hierarchy_levels);
  return 0;
}
