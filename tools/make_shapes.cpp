// SPDX-License-Identifier: GPL-3.0-or-later
// Copyright (c) 2026 The FlowRep developers.
//
// make_shapes: writes the generated test shapes (generate_shapes.h) as OBJ
// files, quads kept, 17 significant digits.
//
//   make_shapes OUTDIR [--name NAME] [--scale S] [--seed N] [--jitter F]
//               [--triangles F] [--singular N] [--helix DEG] [--list]
//
// Without --name, every shape is written. A clean shape is written as
// OUTDIR/<name>.obj, a perturbed one as OUTDIR/<name>_perturbed_seed<N>.obj.

#include <flowrep_shapes/generate_shapes.h>

#include <CGAL/boost/graph/IO/polygon_mesh_io.h>

#include <cstdlib>
#include <exception>
#include <fstream>
#include <iostream>
#include <string>
#include <vector>

namespace shapes = CGAL::FlowRep::shapes;

namespace {

int usage(const char* argv0)
{
  std::cerr << "usage: " << argv0
            << " OUTDIR [--name NAME] [--scale S] [--seed N] [--jitter F] [--triangles F]"
               " [--singular N] [--helix DEG] [--list]\n";
  return 2;
}

} // namespace

int main(int argc, char** argv)
{
  std::string outdir, name;
  double scale = 1.0;
  shapes::Perturbation pert;
  bool perturbed = false;
  try {
    for(int i = 1; i < argc; ++i) {
      const std::string a = argv[i];
      auto value = [&]() -> std::string {
        if(i + 1 >= argc)
          throw std::invalid_argument("missing value after " + a);
        return argv[++i];
      };
      if(a == "--list") {
        for(const auto& n : shapes::shape_names())
          std::cout << n << "\n";
        return 0;
      } else if(a == "--help" || a == "-h") {
        usage(argv[0]);
        return 0;
      } else if(a == "--name")
        name = value();
      else if(a == "--scale")
        scale = std::stod(value());
      else if(a == "--seed")
        pert.seed = std::uint32_t(std::stoul(value()));
      else if(a == "--jitter")
        pert.jitter = std::stod(value()), perturbed = true;
      else if(a == "--triangles")
        pert.triangle_fraction = std::stod(value()), perturbed = true;
      else if(a == "--singular")
        pert.singular_pairs = std::stoi(value()), perturbed = true;
      else if(a == "--helix")
        pert.helix_angle = std::stod(value()), perturbed = true;
      else if(!a.empty() && a[0] == '-')
        throw std::invalid_argument("unknown option " + a);
      else if(outdir.empty())
        outdir = a;
      else
        throw std::invalid_argument("unexpected argument " + a);
    }
  } catch(const std::exception& e) {
    std::cerr << "make_shapes: " << e.what() << "\n";
    return usage(argv[0]);
  }
  if(outdir.empty())
    return usage(argv[0]);

  const std::vector<std::string> names = name.empty() ? shapes::shape_names() : std::vector<std::string>{name};
  for(const auto& n : names) {
    try {
      const shapes::Generated_shape s = shapes::make_shape(n, scale, pert);
      const std::string file =
          outdir + "/" + n + (perturbed ? "_perturbed_seed" + std::to_string(pert.seed) : std::string()) + ".obj";
      if(!CGAL::IO::write_polygon_mesh(file, s.mesh, CGAL::parameters::stream_precision(17))) {
        std::cerr << "make_shapes: cannot write " << file << "\n";
        return 1;
      }
      std::cout << file << ": " << s.mesh.number_of_vertices() << " vertices, " << s.mesh.number_of_faces()
                << " faces\n";
    } catch(const std::exception& e) {
      std::cerr << "make_shapes: " << n << ": " << e.what() << "\n";
      return 1;
    }
  }
  return 0;
}
