// SPDX-License-Identifier: GPL-3.0-or-later
// Small shapes built inside the trim-curve tests (surfaces of revolution and
// bent sheets given by a profile) plus the two perturbations of DESIGN §5.
#ifndef FLOWREP_TEST_TRIM_TEST_SHAPES_H
#define FLOWREP_TEST_TRIM_TEST_SHAPES_H

#include <CGAL/FlowRep/generate_shapes.h>

#include <array>
#include <cmath>
#include <cstddef>
#include <random>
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

// Surface of revolution around z of the profile (rho_k, z_k), n segments around.
// A profile point with rho = 0 at either end becomes a pole (triangle fan).
// Outward normals when the profile runs "up the outside" (bottom cap outward from
// the centre, side upwards, top cap inwards to the centre).
inline Polygon_soup revolve(const std::vector<std::array<double, 2>>& profile, int n)
{
  const double two_pi = 2 * std::acos(-1.0);
  Polygon_soup s;
  const int m = int(profile.size());
  std::vector<std::vector<std::size_t>> id(static_cast<std::size_t>(m));
  for(int k = 0; k < m; ++k) {
    const double rho = profile[std::size_t(k)][0], z = profile[std::size_t(k)][1];
    if(rho == 0) {
      id[std::size_t(k)].assign(std::size_t(n), s.points.size());
      s.points.push_back(Point(0, 0, z));
      continue;
    }
    for(int i = 0; i < n; ++i) {
      const double u = two_pi * i / n;
      id[std::size_t(k)].push_back(s.points.size());
      s.points.push_back(Point(rho * std::cos(u), rho * std::sin(u), z));
    }
  }
  for(int k = 0; k + 1 < m; ++k)
    for(int i = 0; i < n; ++i) {
      const int j = (i + 1) % n;
      const std::size_t a = id[std::size_t(k)][std::size_t(i)], b = id[std::size_t(k)][std::size_t(j)],
                        c = id[std::size_t(k + 1)][std::size_t(j)], d = id[std::size_t(k + 1)][std::size_t(i)];
      if(a == b)
        s.faces.push_back({a, c, d});
      else if(c == d)
        s.faces.push_back({a, b, c});
      else
        s.faces.push_back({a, b, c, d});
    }
  return s;
}

// Profile helpers: points from a to b in `steps` equal steps (a excluded).
inline void line_to(std::vector<std::array<double, 2>>& pr, std::array<double, 2> b, int steps)
{
  const std::array<double, 2> a = pr.back();
  for(int k = 1; k <= steps; ++k)
    pr.push_back({{a[0] + (b[0] - a[0]) * k / steps, a[1] + (b[1] - a[1]) * k / steps}});
}

// Capped cylinder: radius r, height H, n around, rows along the side; caps in
// polar rings of the same spacing with a triangle fan at the centre.
inline Polygon_soup capped_cylinder(double r = 1, double H = 2, int n = 48, int rows = 16)
{
  const int cap_rows = std::max(2, int(std::round(r / (H / rows))));
  std::vector<std::array<double, 2>> pr{{{0, 0}}};
  line_to(pr, {{r, 0}}, cap_rows);
  line_to(pr, {{r, H}}, rows);
  line_to(pr, {{0, H}}, cap_rows);
  return revolve(pr, n);
}

inline Polygon_soup cylinder_band(double r = 1, double H = 1.5, int n = 48, int rows = 12)
{
  std::vector<std::array<double, 2>> pr{{{r, 0}}};
  line_to(pr, {{r, H}}, rows);
  return revolve(pr, n);
}

// Open vase with a crease: a cone widening upwards, then a cylinder; the profile
// turns by `turn_deg` at the crease.
inline Polygon_soup vase(double turn_deg = 60, int n = 48)
{
  const double pi = std::acos(-1.0);
  const double t = turn_deg * pi / 180; // cone slope angle from vertical
  const double c = 0.35; // height of the cone
  std::vector<std::array<double, 2>> pr{{{1.0 - std::tan(t) * c, 0}}};
  line_to(pr, {{1.0, c}}, 5);
  line_to(pr, {{1.0, c + 1.0}}, 8);
  return revolve(pr, n);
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

// Tangential jitter: every vertex moves by up to `amount` x (its shortest edge)
// in its tangent plane (normal from the incident faces). Deterministic.
inline Mesh jitter(const Mesh& in, double amount, unsigned seed = 7)
{
  Mesh m = in;
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> U(-1.0, 1.0);
  std::vector<Point> moved;
  for(auto v : m.vertices()) {
    Vector n(0, 0, 0);
    double shortest = 1e300;
    for(auto h : CGAL::halfedges_around_target(m.halfedge(v), m)) {
      shortest = std::min(shortest, std::sqrt(CGAL::squared_distance(m.point(m.source(h)), m.point(v))));
      if(!m.is_border(h)) {
        const auto& a = m.point(m.source(h));
        const auto& b = m.point(v);
        const auto& c = m.point(m.target(m.next(h)));
        n = n + CGAL::cross_product(b - a, c - b);
      }
    }
    Vector d(U(rng), U(rng), U(rng));
    if(n.squared_length() > 0) {
      n = n / std::sqrt(n.squared_length());
      d = d - (d * n) * n;
    }
    const double len = std::sqrt(d.squared_length());
    moved.push_back(len > 0 ? m.point(v) + d * (amount * shortest * std::abs(U(rng)) / len) : m.point(v));
  }
  std::size_t i = 0;
  for(auto v : m.vertices())
    m.point(v) = moved[i++];
  return m;
}

// Splits a share of the quads of a soup into two triangles (random diagonal).
inline Polygon_soup split_quads(Polygon_soup s, double share, unsigned seed = 11)
{
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> U(0.0, 1.0);
  std::vector<std::vector<std::size_t>> out;
  for(const auto& f : s.faces) {
    if(f.size() == 4 && U(rng) < share) {
      if(U(rng) < 0.5) {
        out.push_back({f[0], f[1], f[2]});
        out.push_back({f[0], f[2], f[3]});
      } else {
        out.push_back({f[0], f[1], f[3]});
        out.push_back({f[1], f[2], f[3]});
      }
    } else
      out.push_back(f);
  }
  s.faces = out;
  return s;
}

} // namespace trim_test

#endif // FLOWREP_TEST_TRIM_TEST_SHAPES_H
