// SPDX-License-Identifier: GPL-3.0-or-later
// Copyright (c) 2026 The FlowRep developers.
#ifndef FLOWREP_TEST_NETWORK_TEST_SHAPES_H
#define FLOWREP_TEST_NETWORK_TEST_SHAPES_H

// Small shapes with known structure for the network tests and benchmarks:
// a planar quad grid, an open cylinder patch, a lat/long sphere, plus helpers
// to build vertex paths on them and on the torus of generate_shapes.h.

#include <CGAL/FlowRep/Curve_network.h>
#include <CGAL/FlowRep/generate_shapes.h>

#include <cmath>
#include <cstdint>
#include <vector>

namespace flowrep_test {

namespace FR = CGAL::FlowRep;
using Mesh = FR::shapes::Mesh;
using Point = FR::shapes::Kernel::Point_3;
using V = Mesh::Vertex_index;
using Curve = FR::Network_curve<Mesh>;

const double pi = std::acos(-1.0);

/// A grid of (nx+1) x (ny+1) vertices in the plane z = 0; vertex (i, j) has index i + j (nx+1).
struct Grid
{
  Mesh mesh;
  int nx = 0, ny = 0;
  V at(int i, int j) const { return V(std::uint32_t(i + j * (nx + 1))); }
};

inline Grid make_grid(int nx, int ny, double h = 1.0)
{
  Grid g;
  g.nx = nx;
  g.ny = ny;
  for(int j = 0; j <= ny; ++j)
    for(int i = 0; i <= nx; ++i)
      g.mesh.add_vertex(Point(i * h, j * h, 0));
  for(int j = 0; j < ny; ++j)
    for(int i = 0; i < nx; ++i)
      g.mesh.add_face(g.at(i, j), g.at(i + 1, j), g.at(i + 1, j + 1), g.at(i, j + 1));
  return g;
}

/*
  Open cylinder patch of radius rho: vertex (i, j) at angle phi = theta i / nphi,
  height z = height j / nz, index i + j (nphi+1); outward normals.
*/
struct Cylinder_patch
{
  Mesh mesh;
  int nphi = 0, nz = 0;
  double theta = 0, rho = 1, height = 1;
  V at(int i, int j) const { return V(std::uint32_t(i + j * (nphi + 1))); }
};

inline Cylinder_patch make_cylinder_patch(int nphi, int nz, double theta_deg, double rho = 1.0, double height = -1)
{
  Cylinder_patch c;
  c.nphi = nphi;
  c.nz = nz;
  c.theta = theta_deg * pi / 180.0;
  c.rho = rho;
  // Square-ish faces unless told otherwise.
  c.height = height > 0 ? height : nz * rho * c.theta / nphi;
  for(int j = 0; j <= nz; ++j)
    for(int i = 0; i <= nphi; ++i) {
      const double phi = c.theta * i / nphi;
      c.mesh.add_vertex(Point(rho * std::cos(phi), rho * std::sin(phi), c.height * j / nz));
    }
  for(int j = 0; j < nz; ++j)
    for(int i = 0; i < nphi; ++i)
      c.mesh.add_face(c.at(i, j), c.at(i + 1, j), c.at(i + 1, j + 1), c.at(i, j + 1));
  return c;
}

/*
  Unit sphere gridded by meridians and parallels: vertex 0 = north pole,
  ring j (1..nlat-1, colatitude pi j / nlat) has nlong vertices, then the south pole.
*/
struct Sphere
{
  Mesh mesh;
  int nlong = 0, nlat = 0;
  V north() const { return V(0); }
  V south() const { return V(std::uint32_t(1 + (nlat - 1) * nlong)); }
  V at(int l, int j) const // ring j in [1, nlat-1], longitude l (mod nlong)
  {
    if(j == 0)
      return north();
    if(j == nlat)
      return south();
    l = ((l % nlong) + nlong) % nlong;
    return V(std::uint32_t(1 + (j - 1) * nlong + l));
  }
};

inline Sphere make_sphere(int nlong, int nlat)
{
  Sphere s;
  s.nlong = nlong;
  s.nlat = nlat;
  s.mesh.add_vertex(Point(0, 0, 1));
  for(int j = 1; j < nlat; ++j) {
    const double th = pi * j / nlat;
    for(int l = 0; l < nlong; ++l) {
      const double ph = 2 * pi * l / nlong;
      s.mesh.add_vertex(Point(std::sin(th) * std::cos(ph), std::sin(th) * std::sin(ph), std::cos(th)));
    }
  }
  s.mesh.add_vertex(Point(0, 0, -1));
  for(int l = 0; l < nlong; ++l) {
    s.mesh.add_face(s.north(), s.at(l, 1), s.at(l + 1, 1));
    for(int j = 1; j + 1 < nlat; ++j)
      s.mesh.add_face(s.at(l, j), s.at(l, j + 1), s.at(l + 1, j + 1), s.at(l + 1, j));
    s.mesh.add_face(s.at(l, nlat - 1), s.south(), s.at(l + 1, nlat - 1));
  }
  return s;
}

/// Torus vertex (i, j) of `make_torus` (index j + i * parallels).
inline V torus_at(const FR::shapes::Torus_parameters& tp, int i, int j)
{
  i = ((i % tp.meridians) + tp.meridians) % tp.meridians;
  j = ((j % tp.parallels) + tp.parallels) % tp.parallels;
  return V(std::uint32_t(j + i * tp.parallels));
}

/// Closed meridian loop (constant i) of the torus.
inline Curve torus_meridian(const FR::shapes::Torus_parameters& tp, int i, FR::Curve_kind k = FR::Curve_kind::FLOWLINE)
{
  Curve c;
  c.kind = k;
  c.closed = true;
  c.strand = 0;
  for(int j = 0; j < tp.parallels; ++j)
    c.vertices.push_back(torus_at(tp, i, j));
  return c;
}

/// Closed parallel loop (constant j) of the torus.
inline Curve torus_parallel(const FR::shapes::Torus_parameters& tp, int j, FR::Curve_kind k = FR::Curve_kind::FLOWLINE)
{
  Curve c;
  c.kind = k;
  c.closed = true;
  c.strand = 1;
  for(int i = 0; i < tp.meridians; ++i)
    c.vertices.push_back(torus_at(tp, i, j));
  return c;
}

inline Curve make_curve(std::vector<V> vs, FR::Curve_kind k = FR::Curve_kind::FLOWLINE, bool closed = false,
                        std::size_t strand = std::size_t(-1))
{
  Curve c;
  c.kind = k;
  c.vertices = std::move(vs);
  c.closed = closed;
  c.strand = strand;
  return c;
}

/// Grid row j from i0 to i1 (inclusive, either direction).
inline std::vector<V> grid_row(const Grid& g, int j, int i0, int i1)
{
  std::vector<V> r;
  for(int i = i0;; i += (i1 >= i0 ? 1 : -1)) {
    r.push_back(g.at(i, j));
    if(i == i1)
      break;
  }
  return r;
}

/// Grid column i from j0 to j1 (inclusive, either direction).
inline std::vector<V> grid_col(const Grid& g, int i, int j0, int j1)
{
  std::vector<V> r;
  for(int j = j0;; j += (j1 >= j0 ? 1 : -1)) {
    r.push_back(g.at(i, j));
    if(j == j1)
      break;
  }
  return r;
}

} // namespace flowrep_test

#endif // FLOWREP_TEST_NETWORK_TEST_SHAPES_H
