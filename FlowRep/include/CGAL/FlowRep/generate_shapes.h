// SPDX-License-Identifier: GPL-3.0-or-later
// Copyright (c) 2026 The FlowRep developers.
#ifndef CGAL_FLOWREP_GENERATE_SHAPES_H
#define CGAL_FLOWREP_GENERATE_SHAPES_H

/// \file generate_shapes.h
/// \ingroup PkgFlowRepRef
/// Curvature-aligned quad meshes with known structure (DESIGN §5), used by the
/// tests, the benchmarks and `examples/make_shapes.cpp`.

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>

#include <cmath>
#include <stdexcept>
#include <vector>

namespace CGAL {
namespace FlowRep {
namespace shapes {

/// \ingroup PkgFlowRepRef
/// The kernel of the generated meshes.
using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
/// \ingroup PkgFlowRepRef
/// The mesh type of the generated meshes.
using Mesh = CGAL::Surface_mesh<Kernel::Point_3>;

/// \ingroup PkgFlowRepRef
/// Parameters of `make_torus()`.
struct Torus_parameters
{
  int meridians = 96;         ///< quads around the axis (u direction); also the number of meridian loops
  int parallels = 32;         ///< quads around the tube (v direction); also the number of parallel loops
  double major_radius = 1.0;  ///< R, distance of the tube centre from the axis
  double minor_radius = 0.4;  ///< r, tube radius
};

/*!
  \ingroup PkgFlowRepRef
  A closed quad torus gridded by its principal directions: vertex (i, j) sits at
  u = 2πi/meridians, v = 2πj/parallels,
  p = ((R + r cos v) cos u, (R + r cos v) sin u, r sin v); faces are oriented
  with outward normals. Vertex index = j + i · parallels.
  Every mesh edge runs along a meridian (constant u) or a parallel (constant v),
  the principal directions of the torus.
  \throws std::invalid_argument if a count is below 3 or the radii are not 0 < r < R.
*/
inline Mesh make_torus(const Torus_parameters& p = Torus_parameters())
{
  if(p.meridians < 3 || p.parallels < 3 || !(p.minor_radius > 0) || !(p.minor_radius < p.major_radius))
    throw std::invalid_argument("make_torus: need meridians, parallels >= 3 and 0 < r < R");
  Mesh mesh;
  const double two_pi = 2.0 * std::acos(-1.0);
  std::vector<Mesh::Vertex_index> vid(std::size_t(p.meridians) * std::size_t(p.parallels));
  for(int i = 0; i < p.meridians; ++i) {
    const double u = two_pi * i / p.meridians;
    for(int j = 0; j < p.parallels; ++j) {
      const double v = two_pi * j / p.parallels;
      const double rho = p.major_radius + p.minor_radius * std::cos(v);
      vid[std::size_t(j + i * p.parallels)] =
          mesh.add_vertex(Kernel::Point_3(rho * std::cos(u), rho * std::sin(u), p.minor_radius * std::sin(v)));
    }
  }
  auto at = [&](int i, int j) {
    return vid[std::size_t((j % p.parallels) + (i % p.meridians) * p.parallels)];
  };
  for(int i = 0; i < p.meridians; ++i)
    for(int j = 0; j < p.parallels; ++j)
      mesh.add_face(at(i, j), at(i + 1, j), at(i + 1, j + 1), at(i, j + 1));
  return mesh;
}

} // namespace shapes
} // namespace FlowRep
} // namespace CGAL

#endif // CGAL_FLOWREP_GENERATE_SHAPES_H
