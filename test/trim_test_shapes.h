// SPDX-License-Identifier: GPL-3.0-or-later
// Bent sheets built inside the trim-curve tests: open L-shaped sheets whose 90°
// turn is a true crease, a bevel over two edge rows (45° each: right at the
// dihedral threshold) or a rounding over more rows. generate_shapes.h has the
// closed counterparts; these add the open-boundary T-junctions.
#ifndef FLOWREP_TEST_TRIM_TEST_SHAPES_H
#define FLOWREP_TEST_TRIM_TEST_SHAPES_H

#include <CGAL/FlowRep/generate_shapes.h>

#include <array>
#include <cmath>
#include <cstddef>
#include <stdexcept>
#include <vector>

namespace trim_test {

using Mesh = CGAL::FlowRep::shapes::Mesh;
using Point = CGAL::FlowRep::shapes::Kernel::Point_3;
using Vector = CGAL::FlowRep::shapes::Kernel::Vector_3;

struct Polygon_soup
{
  std::vector<Point> points;
  std::vector<std::vector<std::size_t>> faces;
};

inline Mesh to_mesh(const Polygon_soup& s)
{
  Mesh m;
  std::vector<Mesh::Vertex_index> vid;
  for(const Point& p : s.points)
    vid.push_back(m.add_vertex(p));
  for(const auto& f : s.faces) {
    std::vector<Mesh::Vertex_index> r;
    for(std::size_t i : f)
      r.push_back(vid[i]);
    if(m.add_face(r) == Mesh::null_face())
      throw std::runtime_error("to_mesh: add_face failed");
  }
  return m;
}

// A sheet: the (y, z) profile extruded along x over [0, W] with nx segments.
inline Polygon_soup sheet(const std::vector<std::array<double, 2>>& profile, double W, int nx)
{
  Polygon_soup s;
  const std::size_t m = profile.size();
  for(int i = 0; i <= nx; ++i)
    for(const auto& p : profile)
      s.points.push_back(Point(W * i / nx, p[0], p[1]));
  for(int i = 0; i < nx; ++i)
    for(std::size_t k = 0; k + 1 < m; ++k) {
      const std::size_t a = std::size_t(i) * m + k;
      s.faces.push_back({a, a + m, a + m + 1, a + 1});
    }
  return s;
}

// An L-shaped sheet turning by 90 degrees: flat for `flat` rows, then the turn
// spread evenly over `kinks` edge rows (1: a true crease; 2: a crease beveled
// over two edge rows, 45 degrees each; 4 and more: a rounding), then flat
// again. Edge length 1/`res`.
inline Polygon_soup bent_sheet(int kinks, int flat = 10, int nx = 24, double res = 10)
{
  const double pi = std::acos(-1.0);
  const double h = 1.0 / res;
  std::vector<std::array<double, 2>> pr{{{0, 0}}};
  double dir = 0; // angle of the profile direction from +y towards +z
  auto step = [&]() { pr.push_back({{pr.back()[0] + h * std::cos(dir), pr.back()[1] + h * std::sin(dir)}}); };
  for(int k = 0; k < flat; ++k)
    step();
  for(int k = 0; k < kinks; ++k) {
    dir += 0.5 * pi / kinks;
    if(k + 1 < kinks)
      step();
  }
  for(int k = 0; k < flat; ++k)
    step();
  return sheet(pr, nx * h, nx);
}

} // namespace trim_test

#endif // FLOWREP_TEST_TRIM_TEST_SHAPES_H
