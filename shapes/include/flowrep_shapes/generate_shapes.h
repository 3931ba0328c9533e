// SPDX-License-Identifier: GPL-3.0-or-later
// Copyright (c) 2026 The FlowRep developers.
#ifndef FLOWREP_SHAPES_GENERATE_SHAPES_H
#define FLOWREP_SHAPES_GENERATE_SHAPES_H

// Curvature-aligned quad meshes with known structure (doc/design_decisions.md,
// "Test shapes"), used by the tests, the benchmarks and the tools
// (`tools/make_shapes.cpp`). Test support (CMake target `FlowRep::shapes`), not
// part of the installed package.
//
// Every shape has an analytic description (`Generated_shape`): the closest
// point on the exact surface, the principal directions where they are
// defined, and the ground-truth feature label of every edge (the edge
// property `"e:flowrep_feature"`, see `Edge_feature`). `make_shape()` is the
// registry by name; `perturb()` turns a clean shape into the variants that
// mimic real quad meshers.

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/Euler_operations.h>
#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/iterator.h>

#include <CGAL/FlowRep/Mesh_context.h>
#include <flowrep_shapes/shape_profile.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <functional>
#include <limits>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

namespace CGAL {
namespace FlowRep {
namespace shapes {

/// The kernel of the generated meshes.
using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
/// The mesh type of the generated meshes.
using Mesh = CGAL::Surface_mesh<Kernel::Point_3>;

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
  The index of torus vertex (i, j) of `make_torus(p)`: j + i · parallels,
  with i taken modulo `meridians` and j modulo `parallels` (negative values
  wrap too).
*/
inline Mesh::Vertex_index torus_vertex(const Torus_parameters& p, int i, int j)
{
  i = ((i % p.meridians) + p.meridians) % p.meridians;
  j = ((j % p.parallels) + p.parallels) % p.parallels;
  return Mesh::Vertex_index(std::uint32_t(j + i * p.parallels));
}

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
  for(int i = 0; i < p.meridians; ++i) { // vertices in index order j + i · parallels
    const double u = two_pi * i / p.meridians;
    for(int j = 0; j < p.parallels; ++j) {
      const double v = two_pi * j / p.parallels;
      const double rho = p.major_radius + p.minor_radius * std::cos(v);
      mesh.add_vertex(Kernel::Point_3(rho * std::cos(u), rho * std::sin(u), p.minor_radius * std::sin(v)));
    }
  }
  auto at = [&](int i, int j) { return torus_vertex(p, i, j); };
  for(int i = 0; i < p.meridians; ++i)
    for(int j = 0; j < p.parallels; ++j)
      mesh.add_face(at(i, j), at(i + 1, j), at(i + 1, j + 1), at(i, j + 1));
  return mesh;
}

namespace internal {

// Index of vertex (i, j) of an open (nu+1) x (nv+1) vertex grid, row by row.
inline Mesh::Vertex_index open_grid_vertex(int nu, int i, int j)
{
  return Mesh::Vertex_index(std::uint32_t(i + j * (nu + 1)));
}

// An open grid of nu x nv quads: vertex (i, j) at point(i, j), index
// open_grid_vertex(nu, i, j); faces (i,j) (i+1,j) (i+1,j+1) (i,j+1), row by row.
template <class PointOf>
Mesh open_grid(int nu, int nv, PointOf point)
{
  Mesh mesh;
  for(int j = 0; j <= nv; ++j)
    for(int i = 0; i <= nu; ++i)
      mesh.add_vertex(point(i, j));
  auto at = [nu](int i, int j) { return open_grid_vertex(nu, i, j); };
  for(int j = 0; j < nv; ++j)
    for(int i = 0; i < nu; ++i)
      mesh.add_face(at(i, j), at(i + 1, j), at(i + 1, j + 1), at(i, j + 1));
  return mesh;
}

} // namespace internal

/// Parameters of `make_quad_grid()`.
struct Quad_grid_parameters
{
  int x_cells = 10;     ///< quads along x, at least 1
  int y_cells = 10;     ///< quads along y, at least 1
  double spacing = 1.0; ///< edge length h (model units), positive
};

/*!
  \ingroup PkgFlowRepRef
  The index of grid vertex (i, j), 0 ≤ i ≤ x_cells, 0 ≤ j ≤ y_cells, of
  `make_quad_grid(p)`: i + j · (x_cells + 1).
*/
inline Mesh::Vertex_index quad_grid_vertex(const Quad_grid_parameters& p, int i, int j)
{
  return internal::open_grid_vertex(p.x_cells, i, j);
}

/*!
  \ingroup PkgFlowRepRef
  A flat open quad grid in the plane z = 0: vertex (i, j) at (i h, j h, 0)
  with index `quad_grid_vertex(p, i, j)`, faces (i,j) (i+1,j) (i+1,j+1)
  (i,j+1) with normal +z, row by row. No edge feature labels are added.
  \throws std::invalid_argument if a cell count is below 1 or the spacing is not positive.
*/
inline Mesh make_quad_grid(const Quad_grid_parameters& p = Quad_grid_parameters())
{
  if(p.x_cells < 1 || p.y_cells < 1 || !(p.spacing > 0))
    throw std::invalid_argument("make_quad_grid: need x_cells, y_cells >= 1 and spacing > 0");
  return internal::open_grid(p.x_cells, p.y_cells,
                             [&](int i, int j) { return Kernel::Point_3(i * p.spacing, j * p.spacing, 0); });
}

/// Parameters of `make_cylinder_patch()`.
struct Cylinder_patch_parameters
{
  int segments = 16;    ///< quads around the axis, at least 1
  int rows = 4;         ///< quads along the axis, at least 1
  double angle = 90.0;  ///< opening angle θ of the patch (degrees), in (0, 360)
  double radius = 1.0;  ///< ρ (model units), positive
  double height = 0.0;  ///< H (model units); 0 (default): square faces, H = rows · ρ θ / segments
};

/*!
  \ingroup PkgFlowRepRef
  The index of patch vertex (i, j), 0 ≤ i ≤ segments, 0 ≤ j ≤ rows, of
  `make_cylinder_patch(p)`: i + j · (segments + 1).
*/
inline Mesh::Vertex_index cylinder_patch_vertex(const Cylinder_patch_parameters& p, int i, int j)
{
  return internal::open_grid_vertex(p.segments, i, j);
}

/*!
  \ingroup PkgFlowRepRef
  An open quad patch of the cylinder x² + y² = ρ² gridded by its principal
  directions: vertex (i, j) at angle φ = θ i / segments and height
  z = H j / rows, with index `cylinder_patch_vertex(p, i, j)`; faces
  (i,j) (i+1,j) (i+1,j+1) (i,j+1), row by row, with outward normals. Unlike
  `make_cylinder_band()` the patch does not close around the axis and its
  row count is given. No edge feature labels are added.
  \throws std::invalid_argument if a count is below 1, the angle is not in
  (0, 360), the radius is not positive or the height is negative.
*/
inline Mesh make_cylinder_patch(const Cylinder_patch_parameters& p = Cylinder_patch_parameters())
{
  if(p.segments < 1 || p.rows < 1 || !(p.angle > 0 && p.angle < 360) || !(p.radius > 0) || !(p.height >= 0))
    throw std::invalid_argument("make_cylinder_patch: need segments, rows >= 1, 0 < angle < 360, radius > 0 and "
                                "height >= 0");
  const double theta = p.angle * std::acos(-1.0) / 180.0;
  const double height = p.height > 0 ? p.height : p.rows * p.radius * theta / p.segments;
  return internal::open_grid(p.segments, p.rows, [&](int i, int j) {
    const double phi = theta * i / p.segments;
    return Kernel::Point_3(p.radius * std::cos(phi), p.radius * std::sin(phi), height * j / p.rows);
  });
}

/// A point of the generated meshes.
using Point_3 = Kernel::Point_3;
/// A vector of the generated meshes.
using Vector_3 = Kernel::Vector_3;

/*!
  \ingroup PkgFlowRepRef
  Ground-truth label of a generated edge, stored in the edge property
  `"e:flowrep_feature"` (see `edge_feature_map()`). The trim curves a
  detector should find are the `BORDER` and `CREASE` edges and, on the
  beveled variant, the `BEVEL` edges (the middle line of a crease spread
  over two edge rows).
*/
enum class Edge_feature : unsigned char {
  SMOOTH = 0,     ///< an edge of a smooth or flat part
  BORDER = 1,     ///< a border edge (open boundary)
  CREASE = 2,     ///< an edge of a sharp crease (dihedral angle ≥ 60° by construction)
  BEVEL = 3,      ///< an edge on the middle line of a beveled crease (2 edge rows)
  BEVEL_SIDE = 4  ///< an edge on the first or last line of a beveled crease
};

/// The edge property map of `Edge_feature` labels.
using Edge_feature_map = Mesh::Property_map<Mesh::Edge_index, Edge_feature>;

/// The edge feature labels of `mesh` (property `"e:flowrep_feature"`); added
/// with every edge `SMOOTH` if the mesh has none yet.
inline Edge_feature_map edge_feature_map(Mesh& mesh)
{
  return mesh.add_property_map<Mesh::Edge_index, Edge_feature>("e:flowrep_feature", Edge_feature::SMOOTH).first;
}

/*!
  \ingroup PkgFlowRepRef
  The principal directions of the analytic surface at (the foot point of) a
  point. `defined` is false on flat parts, at umbilic points (sphere patches,
  poles) and on the axis of a surface of revolution; then `d1`, `d2` are
  meaningless. Otherwise `d1` and `d2` are orthonormal tangent vectors.
*/
struct Principal_directions
{
  bool defined = false; ///< false on flat and umbilic parts
  Vector_3 d1;          ///< first unit principal direction
  Vector_3 d2;          ///< second unit principal direction
};

/*!
  \ingroup PkgFlowRepRef
  A generated mesh together with its analytic description (what tests of the
  later stages compare against).
*/
struct Generated_shape
{
  std::string name;             ///< registry name, see `shape_names()`
  Mesh mesh;                    ///< the mesh, with the edge property `"e:flowrep_feature"`
  bool closed = true;           ///< designed without boundary
  std::size_t border_loops = 0; ///< number of boundary loops by design
  bool revolution = false;      ///< a surface of revolution about the z axis (the helical variant needs this)
  /// Smallest curvature radius of the smooth parts (creases and bevels
  /// excluded), in model units; `make_shape()` guarantees it is at least 3
  /// mean edge lengths.
  double min_curvature_radius = std::numeric_limits<double>::infinity();
  /// Fewest edge rows spanned by a circular rounding (fillet); 0 if the shape
  /// has none. At least 4 by construction.
  int min_rounding_rows = 0;
  /// Closest point on the analytic surface (exact or to ~1e-12).
  std::function<Point_3(const Point_3&)> project;
  /// Principal directions of the analytic surface at the foot point of a point.
  std::function<Principal_directions(const Point_3&)> principal_directions;
};

/// Parameters of `make_capped_cylinder()`.
struct Capped_cylinder_parameters
{
  int sectors = 64;     ///< quads around the axis; a multiple of 4, at least 8
  double radius = 1.0;  ///< R
  double height = 2.0;  ///< H; the side has round(H / (2πR / sectors)) rows of quads
};

/// Parameters of `make_beveled_cylinder()`.
struct Beveled_cylinder_parameters
{
  int sectors = 64;     ///< quads around the axis; a multiple of 4, at least 8
  double radius = 1.0;  ///< R
  double height = 2.0;  ///< H (total, bevels included)
};

/// Parameters of `make_vase()` (all lengths in model units, angle in degrees).
struct Vase_parameters
{
  int sectors = 64;                  ///< quads around the axis; a multiple of 4, at least 8
  double radius = 1.0;               ///< radius of the body (vertical wall)
  double bottom_fillet_radius = 0.4; ///< rounding between the flat bottom and the wall
  double shoulder_height = 1.2;      ///< z of the sharp crease at the top of the wall
  double shoulder_angle = 60.0;      ///< turn of the profile at the crease (degrees, inward)
  double neck_radius = 0.5;          ///< radius of the vertical neck
  double neck_fillet_radius = 0.4;   ///< concave rounding between the shoulder cone and the neck
  double height = 2.2;               ///< z of the open top boundary
};

/// Parameters of `make_spheroid()`: x² / a² + y² / a² + z² / c² = 1.
struct Spheroid_parameters
{
  int sectors = 80;                ///< quads around the axis, at least 8
  double equatorial_radius = 1.0;  ///< a
  double polar_radius = 0.75;      ///< c
};

/// Parameters of `make_rounded_box()`: the Minkowski sum of an axis-aligned
/// box and a ball of radius `radius`, centred at the origin.
struct Rounded_box_parameters
{
  int rounding_rows = 10;   ///< edge rows across each 90° fillet; even, at least 4
  double half_x = 1.3;      ///< half extent along x (rounding included)
  double half_y = 1.0;      ///< half extent along y
  double half_z = 0.8;      ///< half extent along z
  double radius = 0.5;      ///< fillet / corner radius; less than every half extent
};

/// Parameters of `make_cylinder_band()`.
struct Cylinder_band_parameters
{
  int sectors = 96;     ///< quads around the axis, at least 8
  double radius = 1.0;  ///< R
  double height = 1.5;  ///< H, from z = -H/2 to H/2
};

/// Parameters of `make_hyperboloid_band()`: x² / a² + y² / a² − z² / c² = 1,
/// −h ≤ z ≤ h.
struct Hyperboloid_band_parameters
{
  int sectors = 80;            ///< quads around the axis, at least 8
  double waist_radius = 0.8;   ///< a
  double c = 1.0;              ///< c (the asymptotic cone has slope a / c)
  double half_height = 1.0;    ///< h
};

namespace internal {

// The mean edge length h, as the pipeline measures it. Mesh_context indexes the
// elements densely: a mesh with removed elements is garbage-collected first.
inline double mean_edge_length(Mesh& mesh)
{
  if(mesh.has_garbage())
    mesh.collect_garbage();
  return Mesh_context<Mesh>(mesh).mean_edge_length();
}

inline Edge_feature to_feature(Ring_kind k)
{
  switch(k) {
  case Ring_kind::CREASE: return Edge_feature::CREASE;
  case Ring_kind::BEVEL: return Edge_feature::BEVEL;
  case Ring_kind::BEVEL_SIDE: return Edge_feature::BEVEL_SIDE;
  default: return Edge_feature::SMOOTH;
  }
}

inline void label_edge(Mesh& mesh, Edge_feature_map& feat, Mesh::Vertex_index a, Mesh::Vertex_index b,
                       Edge_feature f)
{
  const auto h = CGAL::halfedge(a, b, mesh);
  if(h.second)
    feat[mesh.edge(h.first)] = f;
}

inline void label_borders(Mesh& mesh)
{
  Edge_feature_map feat = edge_feature_map(mesh);
  for(auto e : mesh.edges())
    if(mesh.is_border(e))
      feat[e] = Edge_feature::BORDER;
}

/*
  Fills the disk bounded by `rim` (N = 4m vertices at angles θ0 + 2πk/N,
  radius `rd`, height `z`) with quads: a central m × m grid on a square of
  half side rd/2 whose corners sit at the rim angles θ0 + qπ/2, and `rings`
  rings of N quads between the square and the rim (points linearly
  interpolated between the square and the circle). The 4 square corners are
  the only irregular vertices (valence 3).
*/
inline void fill_disk(Mesh& mesh, const std::vector<Mesh::Vertex_index>& rim, double rd, double z, double theta0,
                      bool facing_up, int rings)
{
  const int n = int(rim.size());
  const int m = n / 4;
  const double hd = 0.5 * rd * std::sqrt(2.0);
  std::array<Rz, 4> c;
  for(int q = 0; q < 4; ++q)
    c[std::size_t(q)] = Rz{hd * std::cos(theta0 + q * pi() / 2), hd * std::sin(theta0 + q * pi() / 2)};
  std::vector<Mesh::Vertex_index> grid(std::size_t((m + 1) * (m + 1)));
  auto g = [&](int a, int b) -> Mesh::Vertex_index& { return grid[std::size_t(a + (m + 1) * b)]; };
  for(int b = 0; b <= m; ++b)
    for(int a = 0; a <= m; ++a) {
      const Rz p = c[3] + (double(a) / m) * (c[0] - c[3]) + (double(b) / m) * (c[2] - c[3]);
      g(a, b) = mesh.add_vertex(Point_3(p.r, p.z, z)); // (x, y) stored in (r, z)
    }
  auto boundary = [&](int k) -> Mesh::Vertex_index {
    if(k < m) return g(m, k);
    if(k < 2 * m) return g(2 * m - k, m);
    if(k < 3 * m) return g(0, 3 * m - k);
    return g(k - 3 * m, 0);
  };
  std::vector<std::vector<Mesh::Vertex_index>> level(std::size_t(rings + 1), std::vector<Mesh::Vertex_index>(std::size_t(n)));
  for(int k = 0; k < n; ++k) {
    level[0][std::size_t(k)] = boundary(k);
    level[std::size_t(rings)][std::size_t(k)] = rim[std::size_t(k)];
  }
  for(int l = 1; l < rings; ++l)
    for(int k = 0; k < n; ++k) {
      const Point_3 a = mesh.point(level[0][std::size_t(k)]), b = mesh.point(rim[std::size_t(k)]);
      const double t = double(l) / rings;
      level[std::size_t(l)][std::size_t(k)] =
          mesh.add_vertex(Point_3(a.x() + t * (b.x() - a.x()), a.y() + t * (b.y() - a.y()), z));
    }
  auto quad = [&](Mesh::Vertex_index v0, Mesh::Vertex_index v1, Mesh::Vertex_index v2, Mesh::Vertex_index v3) {
    if(facing_up)
      mesh.add_face(v0, v1, v2, v3);
    else
      mesh.add_face(v3, v2, v1, v0);
  };
  for(int b = 0; b < m; ++b)
    for(int a = 0; a < m; ++a)
      quad(g(a, b), g(a + 1, b), g(a + 1, b + 1), g(a, b + 1));
  for(int l = 0; l < rings; ++l)
    for(int k = 0; k < n; ++k) {
      const std::size_t k1 = std::size_t((k + 1) % n);
      quad(level[std::size_t(l)][std::size_t(k)], level[std::size_t(l + 1)][std::size_t(k)],
           level[std::size_t(l + 1)][k1], level[std::size_t(l)][k1]);
    }
}

// Rings between the square and the rim: about 0.4 rd (the mean gap) over the
// rim spacing 2π rd / sectors, so that the ring quads are nearly square.
inline int disk_rings(int sectors)
{
  return std::max(1, int(std::lround(0.4 * sectors / (2 * pi()))));
}

// The sector angles start at θ0 = -π/4, so that the cap's square patch is axis aligned.
inline double sector_start() { return -0.25 * pi(); }

/*
  Revolves `profile` about the z axis with `sectors` sectors: vertex (i, j) at
  angle θ0 + 2πi/sectors on profile sample j; faces (i,j) (i+1,j) (i+1,j+1)
  (i,j+1), which are outward for a profile running bottom to top with the
  outside on its right. A sample on the axis becomes a pole with a fan of
  triangles; flat end pieces reaching the axis become `fill_disk()` caps.
*/
inline Mesh revolve(const Profile& profile, int sectors)
{
  Mesh mesh;
  Edge_feature_map feat = edge_feature_map(mesh);
  const std::vector<Profile_sample> samples = profile.sample();
  const double theta0 = sector_start();
  std::vector<std::vector<Mesh::Vertex_index>> ring(samples.size());
  for(std::size_t j = 0; j < samples.size(); ++j) {
    const Rz p = samples[j].p;
    if(std::abs(p.r) < 1e-12) {
      ring[j].push_back(mesh.add_vertex(Point_3(0, 0, p.z)));
      continue;
    }
    for(int i = 0; i < sectors; ++i) {
      const double th = theta0 + 2 * pi() * i / sectors;
      ring[j].push_back(mesh.add_vertex(Point_3(p.r * std::cos(th), p.r * std::sin(th), p.z)));
    }
  }
  auto at = [&](std::size_t j, int i) { return ring[j].size() == 1 ? ring[j][0] : ring[j][std::size_t(i % sectors)]; };
  for(std::size_t j = 0; j + 1 < samples.size(); ++j)
    for(int i = 0; i < sectors; ++i) {
      const auto a = at(j, i), b = at(j, i + 1), c = at(j + 1, i + 1), d = at(j + 1, i);
      if(ring[j].size() == 1)
        mesh.add_face(a, c, d);
      else if(ring[j + 1].size() == 1)
        mesh.add_face(a, b, c);
      else
        mesh.add_face(a, b, c, d);
    }
  if(profile.bottom_disk()) {
    const Profile_piece& d = profile.pieces.front();
    fill_disk(mesh, ring.front(), d.p1.r, d.p1.z, theta0, false, disk_rings(sectors));
  }
  if(profile.top_disk()) {
    const Profile_piece& d = profile.pieces.back();
    fill_disk(mesh, ring.back(), d.p0.r, d.p0.z, theta0, true, disk_rings(sectors));
  }
  for(std::size_t j = 0; j < samples.size(); ++j)
    if(ring[j].size() > 1 && samples[j].ring != Ring_kind::SMOOTH)
      for(int i = 0; i < sectors; ++i)
        label_edge(mesh, feat, at(j, i), at(j, i + 1), to_feature(samples[j].ring));
  label_borders(mesh);
  return mesh;
}

// Rows of a piece of length `len` at the target spacing.
inline int rows_for(double len, double spacing, int min_rows)
{
  return std::max(min_rows, int(std::lround(len / spacing)));
}

inline Generated_shape revolution_shape(std::string name, Profile profile, int sectors)
{
  Generated_shape s;
  s.name = std::move(name);
  s.mesh = revolve(profile, sectors);
  s.revolution = true;
  s.min_curvature_radius = profile.min_curvature_radius();
  s.min_rounding_rows = profile.min_rounding_rows();
  const auto prof = std::make_shared<const Profile>(std::move(profile));
  s.project = [prof](const Point_3& p) {
    const double r = std::hypot(p.x(), p.y());
    const auto n = prof->nearest(Rz{r, p.z()});
    const Rz q = prof->pieces[n.first].point(n.second);
    if(r < 1e-300)
      return Point_3(q.r, 0, q.z);
    return Point_3(q.r * p.x() / r, q.r * p.y() / r, q.z);
  };
  s.principal_directions = [prof](const Point_3& p) {
    Principal_directions d;
    const double r = std::hypot(p.x(), p.y());
    if(r < 1e-9)
      return d;
    const auto n = prof->nearest(Rz{r, p.z()});
    const Profile_piece& pc = prof->pieces[n.first];
    if(pc.is_flat())
      return d;
    const Rz t = pc.tangent(n.second);
    d.defined = true;
    d.d1 = Vector_3(t.r * p.x() / r, t.r * p.y() / r, t.z); // meridian
    d.d2 = Vector_3(-p.y() / r, p.x() / r, 0);              // parallel
    return d;
  };
  return s;
}

inline void check_sectors(int sectors, bool multiple_of_4, const char* who)
{
  if(sectors < 8 || (multiple_of_4 && sectors % 4 != 0))
    throw std::invalid_argument(std::string(who) + ": sectors must be >= 8" +
                                (multiple_of_4 ? " and a multiple of 4" : ""));
}

inline Generated_shape capped_cylinder_shape(const Capped_cylinder_parameters& p)
{
  check_sectors(p.sectors, true, "make_capped_cylinder");
  if(!(p.radius > 0) || !(p.height > 0))
    throw std::invalid_argument("make_capped_cylinder: radius and height must be positive");
  const double sp = 2 * pi() * p.radius / p.sectors, h = 0.5 * p.height;
  Profile prof;
  prof.pieces.push_back(Profile_piece::line({0, -h}, {p.radius, -h}));
  prof.pieces.push_back(Profile_piece::line({p.radius, -h}, {p.radius, h}));
  prof.pieces.back().rows = rows_for(p.height, sp, 1);
  prof.pieces.push_back(Profile_piece::line({p.radius, h}, {0, h}));
  return revolution_shape("capped_cylinder", std::move(prof), p.sectors);
}

inline Generated_shape beveled_cylinder_shape(const Beveled_cylinder_parameters& p)
{
  check_sectors(p.sectors, true, "make_beveled_cylinder");
  const double sp = 2 * pi() * p.radius / p.sectors, h = 0.5 * p.height;
  // A quarter circle sampled by 2 chords of length sp: the 90° turn is spread
  // over exactly 2 edge rows (22.5°, 45°, 22.5° dihedral angles).
  const double rb = sp / (2 * std::sin(pi() / 8));
  if(!(p.radius > 2 * rb) || !(h > 2 * rb))
    throw std::invalid_argument("make_beveled_cylinder: radius and height too small for the sectors");
  Profile prof;
  prof.pieces.push_back(Profile_piece::line({0, -h}, {p.radius - rb, -h}));
  prof.pieces.push_back(Profile_piece::arc({p.radius - rb, -h + rb}, rb, -0.5 * pi(), 0.0));
  prof.pieces.back().rows = 2;
  prof.pieces.back().bevel = true;
  prof.pieces.push_back(Profile_piece::line({p.radius, -h + rb}, {p.radius, h - rb}));
  prof.pieces.back().rows = rows_for(p.height - 2 * rb, sp, 1);
  prof.pieces.push_back(Profile_piece::arc({p.radius - rb, h - rb}, rb, 0.0, 0.5 * pi()));
  prof.pieces.back().rows = 2;
  prof.pieces.back().bevel = true;
  prof.pieces.push_back(Profile_piece::line({p.radius - rb, h}, {0, h}));
  return revolution_shape("beveled_crease", std::move(prof), p.sectors);
}

inline Generated_shape vase_shape(const Vase_parameters& p)
{
  check_sectors(p.sectors, true, "make_vase");
  const double R = p.radius, r1 = p.bottom_fillet_radius, r2 = p.neck_fillet_radius;
  const double al = p.shoulder_angle * pi() / 180.0;
  // Shoulder cone from the crease (R, z1) in direction (-sin α, cos α) to P,
  // then a concave arc of radius r2 turning back to vertical at the neck.
  const Rz crease{R, p.shoulder_height};
  const Rz P{p.neck_radius + r2 * (1 - std::cos(al)), 0};
  const double cone = (R - P.r) / std::sin(al);
  const Rz Pz{P.r, crease.z + cone * std::cos(al)};
  const Rz c2{Pz.r + r2 * std::cos(al), Pz.z + r2 * std::sin(al)};
  if(!(r1 > 0) || !(r1 < R) || !(al > 0.2) || !(al < 0.5 * pi()) || !(p.neck_radius > 0) || !(r2 > 0) ||
     !(cone > 0) || !(p.shoulder_height > r1) || !(p.height > c2.z))
    throw std::invalid_argument("make_vase: inconsistent profile parameters");
  const double sp = 2 * pi() * R / p.sectors;
  Profile prof;
  prof.pieces.push_back(Profile_piece::line({0, 0}, {R - r1, 0}));
  prof.pieces.push_back(Profile_piece::arc({R - r1, r1}, r1, -0.5 * pi(), 0.0));
  prof.pieces.push_back(Profile_piece::line({R, r1}, crease));
  prof.pieces.push_back(Profile_piece::line(crease, Pz));
  prof.pieces.push_back(Profile_piece::arc(c2, r2, pi() + al, pi()));
  prof.pieces.push_back(Profile_piece::line({p.neck_radius, c2.z}, {p.neck_radius, p.height}));
  // Rows at the local circumferential spacing (mean radius of the piece), so
  // that the quads are nearly square also on the narrow neck.
  for(std::size_t i = 1; i < prof.pieces.size(); ++i) {
    Profile_piece& pc = prof.pieces[i];
    const double local = sp * 0.5 * (pc.point(0).r + pc.point(1).r) / R;
    pc.rows = rows_for(pc.length(), local, pc.kind == Profile_piece::ARC ? 4 : 1);
  }
  Generated_shape s = revolution_shape("vase", std::move(prof), p.sectors);
  s.closed = false;
  s.border_loops = 1;
  return s;
}

inline Generated_shape spheroid_shape(const Spheroid_parameters& p)
{
  check_sectors(p.sectors, false, "make_spheroid");
  const double a = p.equatorial_radius, c = p.polar_radius;
  if(!(a > 0) || !(c > 0))
    throw std::invalid_argument("make_spheroid: radii must be positive");
  Profile prof;
  prof.pieces.push_back(Profile_piece::parametric(
      [a, c](double t) { return Rz{a * std::sin(pi() * t), -c * std::cos(pi() * t)}; }));
  const double sp = 2 * pi() * a / p.sectors;
  prof.pieces[0].rows = rows_for(prof.pieces[0].length(), sp, 3);
  return revolution_shape("spheroid", std::move(prof), p.sectors);
}

inline Generated_shape cylinder_band_shape(const Cylinder_band_parameters& p)
{
  check_sectors(p.sectors, false, "make_cylinder_band");
  if(!(p.radius > 0) || !(p.height > 0))
    throw std::invalid_argument("make_cylinder_band: radius and height must be positive");
  const double sp = 2 * pi() * p.radius / p.sectors;
  Profile prof;
  prof.pieces.push_back(Profile_piece::line({p.radius, -0.5 * p.height}, {p.radius, 0.5 * p.height}));
  prof.pieces[0].rows = rows_for(p.height, sp, 1);
  Generated_shape s = revolution_shape("cylinder_band", std::move(prof), p.sectors);
  s.closed = false;
  s.border_loops = 2;
  return s;
}

inline Generated_shape hyperboloid_band_shape(const Hyperboloid_band_parameters& p)
{
  check_sectors(p.sectors, false, "make_hyperboloid_band");
  const double a = p.waist_radius, c = p.c, h = p.half_height;
  if(!(a > 0) || !(c > 0) || !(h > 0))
    throw std::invalid_argument("make_hyperboloid_band: parameters must be positive");
  Profile prof;
  prof.pieces.push_back(Profile_piece::parametric([a, c, h](double t) {
    const double z = -h + 2 * h * t;
    return Rz{a * std::sqrt(1 + z * z / (c * c)), z};
  }));
  const double rim = a * std::sqrt(1 + h * h / (c * c));
  const double sp = 2 * pi() * 0.5 * (a + rim) / p.sectors;
  prof.pieces[0].rows = rows_for(prof.pieces[0].length(), sp, 1);
  Generated_shape s = revolution_shape("hyperboloid_band", std::move(prof), p.sectors);
  s.closed = false;
  s.border_loops = 2;
  return s;
}

// One axis of the rounded-box lattice: lattice index i in [0, L] maps to a
// coordinate of the inner box and a "tangent" value t; the surface point of
// lattice point (i, j, k) is inner + radius · normalize(t_x, t_y, t_z).
struct Box_axis
{
  std::vector<double> inner, t;
  int size() const { return int(inner.size()) - 1; }
};

inline Box_axis box_axis(double inner_half, int rounding_rows, int flat_cells)
{
  Box_axis ax;
  const int h2 = rounding_rows / 2, L = rounding_rows + flat_cells;
  for(int i = 0; i <= L; ++i) {
    double c, t;
    if(i <= h2) {
      c = -inner_half;
      t = i == 0 ? -1.0 : -std::tan(0.25 * pi() * (h2 - i) / h2);
    } else if(i < h2 + flat_cells) {
      c = -inner_half + 2 * inner_half * (i - h2) / flat_cells;
      t = 0.0;
    } else {
      c = inner_half;
      t = i == L ? 1.0 : std::tan(0.25 * pi() * (i - h2 - flat_cells) / h2);
    }
    ax.inner.push_back(c);
    ax.t.push_back(t);
  }
  return ax;
}

inline Generated_shape rounded_box_shape(const Rounded_box_parameters& p)
{
  const int n = p.rounding_rows;
  const double rho = p.radius;
  if(n < 4 || n % 2 != 0)
    throw std::invalid_argument("make_rounded_box: rounding_rows must be even and >= 4");
  if(!(rho > 0) || !(p.half_x > rho) || !(p.half_y > rho) || !(p.half_z > rho))
    throw std::invalid_argument("make_rounded_box: need 0 < radius < every half extent");
  const std::array<double, 3> inner{p.half_x - rho, p.half_y - rho, p.half_z - rho};
  const double sp = 0.5 * pi() * rho / n;
  std::array<Box_axis, 3> ax;
  for(std::size_t a = 0; a < 3; ++a)
    ax[a] = box_axis(inner[a], n, std::max(1, int(std::lround(2 * inner[a] / sp))));
  const int Lx = ax[0].size(), Ly = ax[1].size(), Lz = ax[2].size();
  Generated_shape s;
  s.name = "rounded_box";
  Mesh& mesh = s.mesh;
  edge_feature_map(mesh);
  std::vector<Mesh::Vertex_index> vid(std::size_t((Lx + 1) * (Ly + 1) * (Lz + 1)));
  auto V = [&](int i, int j, int k) -> Mesh::Vertex_index& {
    return vid[std::size_t(i + (Lx + 1) * (j + (Ly + 1) * k))];
  };
  for(int k = 0; k <= Lz; ++k)
    for(int j = 0; j <= Ly; ++j)
      for(int i = 0; i <= Lx; ++i) {
        if(i != 0 && i != Lx && j != 0 && j != Ly && k != 0 && k != Lz)
          continue;
        const double tx = ax[0].t[std::size_t(i)], ty = ax[1].t[std::size_t(j)], tz = ax[2].t[std::size_t(k)];
        const double l = std::sqrt(tx * tx + ty * ty + tz * tz);
        V(i, j, k) = mesh.add_vertex(Point_3(ax[0].inner[std::size_t(i)] + rho * tx / l,
                                             ax[1].inner[std::size_t(j)] + rho * ty / l,
                                             ax[2].inner[std::size_t(k)] + rho * tz / l));
      }
  auto quad = [&](bool flip, Mesh::Vertex_index a, Mesh::Vertex_index b, Mesh::Vertex_index c,
                  Mesh::Vertex_index d) {
    if(flip)
      mesh.add_face(d, c, b, a);
    else
      mesh.add_face(a, b, c, d);
  };
  for(int side = 0; side < 2; ++side) {
    const bool flip = side == 0;
    const int X = side ? Lx : 0, Y = side ? Ly : 0, Z = side ? Lz : 0;
    for(int j = 0; j < Ly; ++j)
      for(int i = 0; i < Lx; ++i)
        quad(flip, V(i, j, Z), V(i + 1, j, Z), V(i + 1, j + 1, Z), V(i, j + 1, Z));
    for(int k = 0; k < Lz; ++k)
      for(int j = 0; j < Ly; ++j)
        quad(flip, V(X, j, k), V(X, j + 1, k), V(X, j + 1, k + 1), V(X, j, k + 1));
    for(int i = 0; i < Lx; ++i)
      for(int k = 0; k < Lz; ++k)
        quad(flip, V(i, Y, k), V(i, Y, k + 1), V(i + 1, Y, k + 1), V(i + 1, Y, k));
  }
  s.min_curvature_radius = rho;
  s.min_rounding_rows = n;
  s.project = [inner, rho](const Point_3& p) {
    std::array<double, 3> q{p.x(), p.y(), p.z()}, c;
    for(std::size_t a = 0; a < 3; ++a)
      c[a] = std::clamp(q[a], -inner[a], inner[a]);
    double dx = q[0] - c[0], dy = q[1] - c[1], dz = q[2] - c[2];
    double l = std::sqrt(dx * dx + dy * dy + dz * dz);
    if(l < 1e-300) { // inside the inner box: push out through the nearest face
      std::size_t best = 0;
      double gap = std::numeric_limits<double>::max();
      for(std::size_t a = 0; a < 3; ++a)
        if(inner[a] - std::abs(q[a]) < gap) { gap = inner[a] - std::abs(q[a]); best = a; }
      std::array<double, 3> d{0, 0, 0};
      d[best] = q[best] < 0 ? -1.0 : 1.0;
      c[best] = d[best] * inner[best];
      dx = d[0]; dy = d[1]; dz = d[2]; l = 1.0;
    }
    return Point_3(c[0] + rho * dx / l, c[1] + rho * dy / l, c[2] + rho * dz / l);
  };
  s.principal_directions = [inner](const Point_3& p) {
    Principal_directions d;
    const std::array<double, 3> q{p.x(), p.y(), p.z()};
    int outside = 0;
    std::size_t axis = 0;
    std::array<double, 3> nrm{0, 0, 0};
    for(std::size_t a = 0; a < 3; ++a) {
      const double tol = 1e-9 * (1 + inner[a]);
      if(std::abs(q[a]) > inner[a] + tol) {
        ++outside;
        nrm[a] = q[a] - std::clamp(q[a], -inner[a], inner[a]);
      } else
        axis = a;
    }
    if(outside != 2) // flat face or spherical corner (umbilic)
      return d;
    const Vector_3 n(nrm[0], nrm[1], nrm[2]);
    const Vector_3 e(axis == 0 ? 1.0 : 0.0, axis == 1 ? 1.0 : 0.0, axis == 2 ? 1.0 : 0.0); // fillet axis
    d.defined = true;
    d.d1 = e;
    const Vector_3 t = CGAL::cross_product(n, e);
    d.d2 = t / std::sqrt(t.squared_length());
    return d;
  };
  return s;
}

inline Generated_shape torus_shape(const Torus_parameters& p)
{
  Generated_shape s;
  s.name = "torus";
  s.mesh = make_torus(p);
  edge_feature_map(s.mesh);
  s.revolution = true;
  const double R = p.major_radius, r = p.minor_radius;
  s.min_curvature_radius = std::min(r, R - r);
  s.project = [R, r](const Point_3& q) {
    const double rr = std::hypot(q.x(), q.y());
    const double dr = rr - R, dz = q.z(), l = std::hypot(dr, dz);
    const double fr = l > 0 ? R + r * dr / l : R + r, fz = l > 0 ? r * dz / l : 0.0;
    if(rr < 1e-300)
      return Point_3(fr, 0, fz);
    return Point_3(fr * q.x() / rr, fr * q.y() / rr, fz);
  };
  s.principal_directions = [R](const Point_3& q) {
    Principal_directions d;
    const double rr = std::hypot(q.x(), q.y());
    const double dr = rr - R, dz = q.z(), l = std::hypot(dr, dz);
    if(rr < 1e-9 || l < 1e-12)
      return d;
    d.defined = true;
    d.d1 = Vector_3(-dz / l * q.x() / rr, -dz / l * q.y() / rr, dr / l); // along the tube
    d.d2 = Vector_3(-q.y() / rr, q.x() / rr, 0);                        // around the axis
    return d;
  };
  return s;
}

} // namespace internal

/*!
  \ingroup PkgFlowRepRef
  A closed capped cylinder (axis z, centred at the origin) with sharp 90°
  rims (edges labelled `Edge_feature::CREASE`). The side is gridded by
  meridians and parallels. Each flat cap is a central (sectors/4)²
  grid of quads on a square of half side R/2, plus round(0.4 sectors / 2π)
  rings of `sectors` quads out to the rim: the 4 corners of each
  central square are valence-3 vertices, so the mesh has 8 irregular
  vertices and only quads. Default: 2304 quads.
  \throws std::invalid_argument on invalid parameters.
*/
inline Mesh make_capped_cylinder(const Capped_cylinder_parameters& p = Capped_cylinder_parameters())
{
  return internal::capped_cylinder_shape(p).mesh;
}

/*!
  \ingroup PkgFlowRepRef
  The capped cylinder with both 90° rims beveled over exactly two edge rows:
  the profile turns along a quarter circle of radius s / (2 sin 22.5°)
  sampled by two chords of length s = 2πR/sectors (dihedral angles 22.5°,
  45°, 22.5°). The middle ring is labelled `Edge_feature::BEVEL`, the two
  outer rings `BEVEL_SIDE`. Caps as in `make_capped_cylinder()` (8 valence-3
  vertices, only quads). For the trim-curve detector: a crease no single
  dihedral test at 45°+ sees. Default: 2432 quads.
  \throws std::invalid_argument on invalid parameters.
*/
inline Mesh make_beveled_cylinder(const Beveled_cylinder_parameters& p = Beveled_cylinder_parameters())
{
  return internal::beveled_cylinder_shape(p).mesh;
}

/*!
  \ingroup PkgFlowRepRef
  A vase: a surface of revolution whose profile is a flat bottom disk (quad
  cap as in `make_capped_cylinder()`, 4 valence-3 vertices), a convex quarter
  circle fillet (≥ 4 rows), a vertical wall, one sharp crease (the shoulder,
  where the profile turns inward by `shoulder_angle`), a straight shoulder
  cone, a concave fillet (≥ 4 rows) and a vertical neck ending in the open top
  boundary (one border loop). Each piece has rows at the local
  circumferential spacing, so quads are nearly square. Only quads.
  Default: 2880 quads.
  \throws std::invalid_argument on inconsistent parameters.
*/
inline Mesh make_vase(const Vase_parameters& p = Vase_parameters())
{
  return internal::vase_shape(p).mesh;
}

/*!
  \ingroup PkgFlowRepRef
  A closed spheroid gridded by meridians and parallels (its principal
  directions), the profile sampled uniformly by arc length. The poles are
  fans of `sectors` triangles: the two pole vertices have valence `sectors`
  and are the only irregular vertices (the poles are umbilic, so no grid can
  be aligned there). Default: 2640 quads + 160 triangles.
  \throws std::invalid_argument on invalid parameters.
*/
inline Mesh make_spheroid(const Spheroid_parameters& p = Spheroid_parameters())
{
  return internal::spheroid_shape(p).mesh;
}

/*!
  \ingroup PkgFlowRepRef
  A closed rounded box, built as a "cube sphere" lattice: each of the 6 faces
  of an (n + Fx) × (n + Fy) × (n + Fz) cube lattice is mapped to half of the
  adjacent fillets, its flat face and the 4 adjacent corner thirds
  (n = `rounding_rows`, F = flat cells at the fillet spacing). Flat faces are
  uniform grids; fillets are quarter cylinders spanning n rows (uniform in
  angle); each corner octant of the sphere is three (n/2)² quad patches
  meeting at a valence-3 vertex (8 irregular vertices in all). Only quads.
  Default: 3288 quads.
  \throws std::invalid_argument on invalid parameters.
*/
inline Mesh make_rounded_box(const Rounded_box_parameters& p = Rounded_box_parameters())
{
  return internal::rounded_box_shape(p).mesh;
}

/*!
  \ingroup PkgFlowRepRef
  An open cylinder band (two border loops), gridded by meridians and
  parallels, no irregular vertex. Default: 2208 quads.
  \throws std::invalid_argument on invalid parameters.
*/
inline Mesh make_cylinder_band(const Cylinder_band_parameters& p = Cylinder_band_parameters())
{
  return internal::cylinder_band_shape(p).mesh;
}

/*!
  \ingroup PkgFlowRepRef
  An open band of a one-sheet hyperboloid of revolution (negative Gaussian
  curvature), gridded by meridians (hyperbolas, sampled uniformly by arc
  length) and parallels; two border loops, no irregular vertex.
  Default: 2240 quads.
  \throws std::invalid_argument on invalid parameters.
*/
inline Mesh make_hyperboloid_band(const Hyperboloid_band_parameters& p = Hyperboloid_band_parameters())
{
  return internal::hyperboloid_band_shape(p).mesh;
}

/*!
  \ingroup PkgFlowRepRef
  Perturbations that make a clean generated mesh look like the output of a
  real quad mesher. Applied by `perturb()` in this order: helical twist,
  singular-vertex insertion, triangle splits, tangential jitter. Each
  operation draws from its own `std::mt19937` stream seeded from `seed`, with
  distributions coded in FlowRep (not `std::uniform_*_distribution`), so a
  given seed gives the same mesh on every platform.
*/
struct Perturbation
{
  std::uint32_t seed = 1; ///< random seed
  /// Tangential jitter: every vertex moves by at most `jitter` × h (h: mean
  /// edge length of the unperturbed mesh), uniformly in a disk of its
  /// tangent plane, then back onto the analytic surface; vertices on
  /// exactly two border/crease edges move along their feature line; other
  /// feature vertices stay. The step is also capped at a quarter of the
  /// vertex's shortest edge, so no face folds. Default 0 (off); useful 0.05–0.3.
  double jitter = 0.0;
  /// Fraction of the quads (after singular insertion) split into two
  /// triangles along a random diagonal: exactly round(fraction × quads)
  /// quads are split. Default 0, range [0, 1].
  double triangle_fraction = 0.0;
  /// Number of edge rotations: each joins two quads across an edge whose
  /// 6 vertices are regular (valence 4, no feature, only quads around) and
  /// splits the hexagon along another diagonal pair, turning the old edge's
  /// endpoints into valence-3 vertices and the new edge's into valence-5
  /// vertices (so each adds exactly two valence-3 and two valence-5
  /// vertices); rotations are at least 2 rings apart; a tangential Laplacian
  /// (projected back to the surface) then relaxes the 2-ring around them.
  /// Default 0.
  int singular_pairs = 0;
  /// Helical grid: every vertex turns about the z axis by tan(helix_angle) · z
  /// radians, so on the unit-radius cylinder shapes the meridians become
  /// helices at `helix_angle` degrees to the axis. Keeps vertices on any
  /// surface of revolution about z. Default 0 (off).
  double helix_angle = 0.0;
};

namespace internal {

inline Vector_3 vertex_normal(const Mesh& mesh, Mesh::Vertex_index v)
{
  Vector_3 n(0, 0, 0);
  for(auto f : CGAL::faces_around_target(mesh.halfedge(v), mesh)) {
    if(f == Mesh::null_face())
      continue;
    // Newell's method: area-weighted, works for quads and n-gons.
    double x = 0, y = 0, z = 0;
    for(auto h : CGAL::halfedges_around_face(mesh.halfedge(f), mesh)) {
      const Point_3 &a = mesh.point(mesh.source(h)), &b = mesh.point(mesh.target(h));
      x += (a.y() - b.y()) * (a.z() + b.z());
      y += (a.z() - b.z()) * (a.x() + b.x());
      z += (a.x() - b.x()) * (a.y() + b.y());
    }
    n = n + Vector_3(x, y, z);
  }
  const double l = std::sqrt(n.squared_length());
  return l > 0 ? n / l : n;
}

// Feature edges for perturbations: borders and creases (bevels are smooth
// analytic arcs and may move).
inline std::vector<char> feature_edges(Mesh& mesh)
{
  const auto fm = mesh.property_map<Mesh::Edge_index, Edge_feature>("e:flowrep_feature");
  std::vector<char> fe(mesh.number_of_edges() + mesh.number_of_removed_edges(), 0);
  for(auto e : mesh.edges())
    fe[std::size_t(e)] = mesh.is_border(e) || (fm.second && fm.first[e] == Edge_feature::CREASE);
  return fe;
}

inline void twist(Mesh& mesh, double helix_angle_deg)
{
  const double k = std::tan(helix_angle_deg * pi() / 180.0);
  for(auto v : mesh.vertices()) {
    const Point_3 p = mesh.point(v);
    const double a = k * p.z(), c = std::cos(a), s = std::sin(a);
    mesh.point(v) = Point_3(c * p.x() - s * p.y(), s * p.x() + c * p.y(), p.z());
  }
}

inline int insert_singular_pairs(Mesh& mesh, int count, Shape_random& rng,
                                 const std::function<Point_3(const Point_3&)>& project)
{
  if(count <= 0)
    return 0;
  const std::vector<char> fe = feature_edges(mesh);
  const std::size_t nv = mesh.number_of_vertices() + mesh.number_of_removed_vertices();
  std::vector<char> locked(nv, 0), guarded(nv, 0), region(nv, 0);
  for(auto e : mesh.edges())
    if(fe[std::size_t(e)]) {
      locked[std::size_t(mesh.vertex(e, 0))] = 1;
      locked[std::size_t(mesh.vertex(e, 1))] = 1;
    }
  auto regular = [&](Mesh::Vertex_index v) {
    if(locked[std::size_t(v)] || guarded[std::size_t(v)] || mesh.is_border(v) || mesh.degree(v) != 4)
      return false;
    for(auto f : CGAL::faces_around_target(mesh.halfedge(v), mesh))
      if(f == Mesh::null_face() || mesh.degree(f) != 4)
        return false;
    return true;
  };
  auto ring_mark = [&](std::vector<Mesh::Vertex_index> seeds, int depth, std::vector<char>& mark) {
    for(auto s : seeds)
      mark[std::size_t(s)] = 1;
    for(int d = 0; d < depth; ++d) {
      std::vector<Mesh::Vertex_index> next;
      for(auto s : seeds)
        for(auto w : CGAL::vertices_around_target(mesh.halfedge(s), mesh))
          if(!mark[std::size_t(w)]) {
            mark[std::size_t(w)] = 1;
            next.push_back(w);
          }
      seeds.swap(next);
    }
  };
  std::vector<Mesh::Edge_index> cand(mesh.edges().begin(), mesh.edges().end());
  rng.shuffle(cand);
  int done = 0;
  for(const auto e : cand) {
    if(done == count)
      break;
    if(mesh.is_removed(e) || mesh.is_border(e))
      continue;
    const auto h = mesh.halfedge(e), o = mesh.opposite(h);
    if(mesh.degree(mesh.face(h)) != 4 || mesh.degree(mesh.face(o)) != 4)
      continue;
    // Hexagon, in face(h)'s orientation: t, x1, x2, s, y1, y2.
    const std::array<Mesh::Vertex_index, 6> hex{
        mesh.target(h), mesh.target(mesh.next(h)), mesh.target(mesh.next(mesh.next(h))),
        mesh.source(h), mesh.target(mesh.next(o)), mesh.target(mesh.next(mesh.next(o)))};
    bool ok = true;
    for(std::size_t i = 0; i < 6 && ok; ++i) {
      ok = regular(hex[i]);
      for(std::size_t j = 0; j < i && ok; ++j)
        ok = hex[i] != hex[j];
    }
    if(!ok)
      continue;
    const std::size_t first = 1 + rng.below(2); // new diagonal: (1, 4) or (2, 5)
    const auto u = hex[first], w = hex[first + 3];
    if(CGAL::halfedge(u, w, mesh).second)
      continue;
    const auto hj = CGAL::Euler::join_face(h, mesh);
    Mesh::Halfedge_index hu, hw;
    for(auto g : CGAL::halfedges_around_face(hj, mesh)) {
      if(mesh.target(g) == u) hu = g;
      if(mesh.target(g) == w) hw = g;
    }
    CGAL::Euler::split_face(hu, hw, mesh);
    const std::vector<Mesh::Vertex_index> seeds(hex.begin(), hex.end());
    ring_mark(seeds, 2, guarded);
    ring_mark(seeds, 2, region);
    ++done;
  }
  // Relax the neighbourhoods: tangential Laplacian, projected back.
  std::vector<Mesh::Vertex_index> moving;
  for(auto v : mesh.vertices())
    if(region[std::size_t(v)] && !locked[std::size_t(v)] && !mesh.is_border(v))
      moving.push_back(v);
  for(int it = 0; it < 10; ++it) {
    std::vector<Point_3> next;
    next.reserve(moving.size());
    for(auto v : moving) {
      const Point_3 p = mesh.point(v);
      Vector_3 avg(0, 0, 0);
      int k = 0;
      for(auto w : CGAL::vertices_around_target(mesh.halfedge(v), mesh)) {
        avg = avg + (mesh.point(w) - p);
        ++k;
      }
      avg = avg / double(k);
      const Vector_3 n = vertex_normal(mesh, v);
      const Vector_3 step = 0.5 * (avg - (avg * n) * n);
      next.push_back(project ? project(p + step) : p + step);
    }
    for(std::size_t i = 0; i < moving.size(); ++i)
      mesh.point(moving[i]) = next[i];
  }
  return done;
}

inline void split_quads(Mesh& mesh, double fraction, Shape_random& rng)
{
  std::vector<Mesh::Face_index> quads;
  for(auto f : mesh.faces())
    if(mesh.degree(f) == 4)
      quads.push_back(f);
  const std::size_t k = std::size_t(std::lround(std::clamp(fraction, 0.0, 1.0) * double(quads.size())));
  for(std::size_t i = 0; i < k; ++i)
    std::swap(quads[i], quads[i + rng.below(quads.size() - i)]);
  for(std::size_t i = 0; i < k; ++i) {
    auto h = mesh.halfedge(quads[i]);
    if(rng.below(2))
      h = mesh.next(h);
    auto h2 = mesh.next(mesh.next(h));
    if(CGAL::halfedge(mesh.target(h), mesh.target(h2), mesh).second) {
      h = mesh.next(h);
      h2 = mesh.next(mesh.next(h));
      if(CGAL::halfedge(mesh.target(h), mesh.target(h2), mesh).second)
        continue; // both diagonals already exist elsewhere: leave the quad
    }
    CGAL::Euler::split_face(h, h2, mesh);
  }
}

inline void jitter(Mesh& mesh, double fraction, Shape_random& rng,
                   const std::function<Point_3(const Point_3&)>& project)
{
  const double bound = fraction * mean_edge_length(mesh);
  const std::vector<char> fe = feature_edges(mesh);
  std::vector<Point_3> out;
  std::vector<Mesh::Vertex_index> verts(mesh.vertices().begin(), mesh.vertices().end());
  out.reserve(verts.size());
  for(auto v : verts) {
    const double u1 = rng.uniform01(), u2 = rng.uniform01(); // always two draws per vertex
    const Point_3 p = mesh.point(v);
    std::vector<Mesh::Vertex_index> along;
    double shortest = std::numeric_limits<double>::max();
    for(auto h : CGAL::halfedges_around_target(mesh.halfedge(v), mesh)) {
      shortest = std::min(shortest, std::sqrt(CGAL::squared_distance(p, mesh.point(mesh.source(h)))));
      if(fe[std::size_t(mesh.edge(h))])
        along.push_back(mesh.source(h));
    }
    Vector_3 step(0, 0, 0);
    if(along.size() == 2) {
      Vector_3 t = mesh.point(along[1]) - mesh.point(along[0]);
      t = t / std::sqrt(t.squared_length());
      step = (2 * u1 - 1) * bound * t;
    } else if(along.empty()) {
      const Vector_3 n = vertex_normal(mesh, v);
      Vector_3 a = std::abs(n.x()) < 0.6 ? Vector_3(1, 0, 0) : Vector_3(0, 1, 0);
      a = a - (a * n) * n;
      a = a / std::sqrt(a.squared_length());
      const Vector_3 b = CGAL::cross_product(n, a);
      const double phi = 2 * pi() * u1, m = bound * std::sqrt(u2);
      step = m * (std::cos(phi) * a + std::sin(phi) * b);
    }
    const double len = std::sqrt(step.squared_length());
    if(len > 0.25 * shortest)
      step = step * (0.25 * shortest / len);
    Point_3 q = project ? project(p + step) : p + step;
    // Only the projection can push a move past the bound (second order in
    // the step): shrink the step and project again.
    for(int it = 0; it < 8; ++it) {
      const double moved = std::sqrt(CGAL::squared_distance(p, q));
      if(moved <= bound)
        break;
      step = step * (0.999 * bound / moved);
      q = project ? project(p + step) : p + step;
    }
    out.push_back(q);
  }
  for(std::size_t i = 0; i < verts.size(); ++i)
    mesh.point(verts[i]) = out[i];
}

} // namespace internal

/*!
  \ingroup PkgFlowRepRef
  Applies `perturbation` to `mesh` (see `Perturbation`). `project`, if
  given, maps a point to the closest point of the analytic surface (e.g.
  `Generated_shape::project`); without it, moves stay in the vertex tangent
  planes. Border and `Edge_feature::CREASE` edges (if the mesh has the
  property) are features that the perturbation keeps in place. Removed
  elements are garbage-collected, so indices are contiguous afterwards.
  \returns the number of singular pairs actually inserted (edge rotations);
  less than asked only if the mesh has too few regular places.
*/
inline int perturb_mesh(Mesh& mesh, const Perturbation& perturbation,
                        const std::function<Point_3(const Point_3&)>& project = {})
{
  if(perturbation.helix_angle != 0.0)
    internal::twist(mesh, perturbation.helix_angle);
  internal::Shape_random rot(perturbation.seed * 4u + 1u), tri(perturbation.seed * 4u + 2u),
      jit(perturbation.seed * 4u + 3u);
  const int done = internal::insert_singular_pairs(mesh, perturbation.singular_pairs, rot, project);
  if(perturbation.triangle_fraction > 0)
    internal::split_quads(mesh, perturbation.triangle_fraction, tri);
  if(perturbation.jitter > 0)
    internal::jitter(mesh, perturbation.jitter, jit, project);
  mesh.collect_garbage();
  return done;
}

/*!
  \ingroup PkgFlowRepRef
  Applies `perturbation` to a generated shape, keeping vertices on its
  analytic surface.
  \throws std::invalid_argument if a helical twist is asked for a shape that
  is not a surface of revolution about z, or if fewer singular pairs than
  asked could be inserted.
*/
inline void perturb(Generated_shape& shape, const Perturbation& perturbation)
{
  if(perturbation.helix_angle != 0.0 && !shape.revolution)
    throw std::invalid_argument("perturb: a helical grid needs a surface of revolution about z, not " + shape.name);
  const int done = perturb_mesh(shape.mesh, perturbation, shape.project);
  if(done < perturbation.singular_pairs)
    throw std::invalid_argument("perturb: could insert only " + std::to_string(done) + " of " +
                                std::to_string(perturbation.singular_pairs) + " singular pairs in " + shape.name);
}

/// The names known to `make_shape()`, in a fixed order.
inline std::vector<std::string> shape_names()
{
  return {"torus", "capped_cylinder", "vase", "spheroid", "rounded_box",
          "cylinder_band", "hyperboloid_band", "beveled_crease"};
}

/*!
  \ingroup PkgFlowRepRef
  The shape registry: builds shape `name` (one of `shape_names()`) at
  `resolution_scale` times the default resolution (sector and row counts are
  scaled; shapes with flat caps keep sectors a multiple of 4, the rounded box
  keeps its rounding rows even and ≥ 4), then applies `perturbation`.
  \throws std::invalid_argument for an unknown name, a scale outside
  [0.25, 8], or a scale so coarse that a smooth part's curvature radius
  would drop below 3 mean edge lengths (doc/design_decisions.md, "Test shapes";
  all shapes are fine from 0.75 up); and as `perturb()`.
*/
inline Generated_shape make_shape(const std::string& name, double resolution_scale = 1.0,
                                  const Perturbation& perturbation = Perturbation())
{
  if(!(resolution_scale >= 0.25 && resolution_scale <= 8.0))
    throw std::invalid_argument("make_shape: resolution_scale must be in [0.25, 8]");
  const double s = resolution_scale;
  auto scaled = [s](int n, int multiple, int minimum) {
    return multiple * std::max(minimum, int(std::lround(double(n) * s / multiple)));
  };
  Generated_shape shape;
  if(name == "torus") {
    Torus_parameters p;
    p.meridians = scaled(p.meridians, 1, 3);
    p.parallels = scaled(p.parallels, 1, 3);
    shape = internal::torus_shape(p);
  } else if(name == "capped_cylinder") {
    Capped_cylinder_parameters p;
    p.sectors = scaled(p.sectors, 4, 2);
    shape = internal::capped_cylinder_shape(p);
  } else if(name == "vase") {
    Vase_parameters p;
    p.sectors = scaled(p.sectors, 4, 2);
    shape = internal::vase_shape(p);
  } else if(name == "spheroid") {
    Spheroid_parameters p;
    p.sectors = scaled(p.sectors, 1, 8);
    shape = internal::spheroid_shape(p);
  } else if(name == "rounded_box") {
    Rounded_box_parameters p;
    p.rounding_rows = scaled(p.rounding_rows, 2, 2);
    shape = internal::rounded_box_shape(p);
  } else if(name == "cylinder_band") {
    Cylinder_band_parameters p;
    p.sectors = scaled(p.sectors, 1, 8);
    shape = internal::cylinder_band_shape(p);
  } else if(name == "hyperboloid_band") {
    Hyperboloid_band_parameters p;
    p.sectors = scaled(p.sectors, 1, 8);
    shape = internal::hyperboloid_band_shape(p);
  } else if(name == "beveled_crease") {
    Beveled_cylinder_parameters p;
    p.sectors = scaled(p.sectors, 4, 2);
    shape = internal::beveled_cylinder_shape(p);
  } else
    throw std::invalid_argument("make_shape: unknown shape '" + name + "'");
  const double h = internal::mean_edge_length(shape.mesh);
  if(shape.min_curvature_radius < 3 * h)
    throw std::invalid_argument("make_shape: resolution_scale " + std::to_string(s) + " is too coarse for " + name +
                                ": curvature radius " + std::to_string(shape.min_curvature_radius) +
                                " < 3 mean edge lengths (" + std::to_string(3 * h) + ")");
  perturb(shape, perturbation);
  return shape;
}

} // namespace shapes
} // namespace FlowRep
} // namespace CGAL

#endif // FLOWREP_SHAPES_GENERATE_SHAPES_H
