// SPDX-License-Identifier: GPL-3.0-or-later
// Copyright (c) 2026 The FlowRep developers.
// Runs the whole pipeline on every generated shape and reports the
// reconstruction error of its network (evaluate_network.h, doc/design_decisions.md,
// "Evaluation") as a Markdown table. Usage: evaluate_shapes [resolution_scale]

#include <CGAL/FlowRep/compute_curve_network.h>
#include <CGAL/FlowRep/evaluate_network.h>
#include <flowrep_shapes/generate_shapes.h>

#include <cstdio>
#include <cstdlib>
#include <exception>
#include <string>

namespace FR = CGAL::FlowRep;

int main(int argc, char** argv)
{
  const double scale = argc > 1 ? std::atof(argv[1]) : 1.0;
  std::printf("| shape | faces | curves | positions rms %% | max %% | +normals rms %% | max %% |\n");
  std::printf("|---|---|---|---|---|---|---|\n");
  for(const std::string& name : FR::shapes::shape_names()) {
    try {
      const FR::shapes::Generated_shape s = FR::shapes::make_shape(name, scale);
      FR::Curve_network_result<FR::shapes::Mesh> result;
      FR::compute_curve_network(s.mesh, result);
      const FR::Network_evaluation e = FR::evaluate_network(result.network());
      auto cell = [](const FR::Reconstruction_result& r, bool rms) {
        return r.success ? std::to_string(rms ? r.rms_percent : r.max_percent) : std::string("n/a: ") + r.message;
      };
      std::printf("| %s | %zu | %zu | %s | %s | %s | %s |\n", name.c_str(), std::size_t(s.mesh.number_of_faces()),
                  result.network().number_of_curves(), cell(e.positions, true).c_str(),
                  cell(e.positions, false).c_str(), cell(e.positions_and_normals, true).c_str(),
                  cell(e.positions_and_normals, false).c_str());
    } catch(const std::exception& ex) {
      std::printf("| %s | error: %s |\n", name.c_str(), ex.what());
    }
  }
  return 0;
}
