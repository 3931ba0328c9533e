// SPDX-License-Identifier: GPL-3.0-or-later
// Copyright (c) 2026 The FlowRep developers.
#ifndef FLOWREP_SHAPES_TEST_SHAPES_H
#define FLOWREP_SHAPES_TEST_SHAPES_H

// The small meshes of the tests and benchmarks that the shape generator
// (generate_shapes.h, same target `FlowRep::shapes`) does not build, and helpers
// to name their vertices and vertex paths. Shapes the generator builds come from
// there (quad grid, cylinder patch, torus); every builder name is unique across
// the two headers:
//  - flowrep_test (network tests): indexed wrappers of the generator's quad grid
//    and cylinder patch (`make_grid`, `make_indexed_cylinder_patch`), a lat/long unit sphere
//    with a pole fan and a given number of parallels (the generator's spheroid
//    picks its rows from the arc length and starts its sectors at -45 degrees);
//  - flowline_test (flowline extraction): a perturbed torus that records what
//    each perturbation did, a capped cylinder with polar (fan) caps
//    (`make_fan_capped_cylinder`; the generator's has square-patch caps),
//    helical grids on a cylinder band and a torus;
//  - trim_test (trim curves): open bent sheets (extrusions of a polyline).

#include <CGAL/FlowRep/Curve_network.h>
#include <CGAL/FlowRep/Mesh_context.h>
#include <flowrep_shapes/generate_shapes.h>

#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <map>
#include <random>
#include <set>
#include <stdexcept>
#include <utility>
#include <vector>

namespace flowrep_test {

namespace FR = CGAL::FlowRep;
using Mesh = FR::shapes::Mesh;
using Point = FR::shapes::Kernel::Point_3;
using V = Mesh::Vertex_index;
using Curve = FR::Network_curve<Mesh>;

const double pi = std::acos(-1.0);

/// A `make_quad_grid` grid of (nx+1) x (ny+1) vertices in the plane z = 0; vertex (i, j) has index i + j (nx+1).
struct Grid
{
  Mesh mesh;
  FR::shapes::Quad_grid_parameters param;
  int nx = 0, ny = 0;
  V at(int i, int j) const { return FR::shapes::quad_grid_vertex(param, i, j); }
};

inline Grid make_grid(int nx, int ny, double h = 1.0)
{
  Grid g;
  g.nx = g.param.x_cells = nx;
  g.ny = g.param.y_cells = ny;
  g.param.spacing = h;
  g.mesh = FR::shapes::make_quad_grid(g.param);
  return g;
}

/*
  A `make_indexed_cylinder_patch` open cylinder patch of radius rho: vertex (i, j) at
  angle phi = theta i / nphi, height z = height j / nz, index i + j (nphi+1);
  outward normals.
*/
struct Cylinder_patch
{
  Mesh mesh;
  FR::shapes::Cylinder_patch_parameters param;
  int nphi = 0, nz = 0;
  double theta = 0, rho = 1, height = 1; // theta in radians
  V at(int i, int j) const { return FR::shapes::cylinder_patch_vertex(param, i, j); }
};

/// `height` <= 0: square-ish faces (height = nz rho theta / nphi).
inline Cylinder_patch make_indexed_cylinder_patch(int nphi, int nz, double theta_deg, double rho = 1.0, double height = -1)
{
  Cylinder_patch c;
  c.nphi = c.param.segments = nphi;
  c.nz = c.param.rows = nz;
  c.param.angle = theta_deg;
  c.rho = c.param.radius = rho;
  c.param.height = height > 0 ? height : 0.0;
  c.theta = theta_deg * pi / 180.0;
  c.height = height > 0 ? height : nz * rho * c.theta / nphi;
  c.mesh = FR::shapes::make_cylinder_patch(c.param);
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

/// Torus vertex (i, j) of `make_torus` (index j + i * parallels, both wrapped).
inline V torus_at(const FR::shapes::Torus_parameters& tp, int i, int j) { return FR::shapes::torus_vertex(tp, i, j); }

/// Closed loop of the torus: a meridian (strand 0, constant i = `index`) or a parallel (strand 1, constant j = `index`).
inline Curve torus_loop(const FR::shapes::Torus_parameters& tp, bool meridian, int index, FR::Curve_kind k)
{
  Curve c;
  c.kind = k;
  c.closed = true;
  c.strand = meridian ? 0 : 1;
  for(int t = 0; t < (meridian ? tp.parallels : tp.meridians); ++t)
    c.vertices.push_back(meridian ? torus_at(tp, index, t) : torus_at(tp, t, index));
  return c;
}

/// Closed meridian loop (constant i) of the torus.
inline Curve torus_meridian(const FR::shapes::Torus_parameters& tp, int i, FR::Curve_kind k = FR::Curve_kind::FLOWLINE)
{
  return torus_loop(tp, true, i, k);
}

/// Closed parallel loop (constant j) of the torus.
inline Curve torus_parallel(const FR::shapes::Torus_parameters& tp, int j, FR::Curve_kind k = FR::Curve_kind::FLOWLINE)
{
  return torus_loop(tp, false, j, k);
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

/// Grid vertices from (i0, j0) to (i1, j1), both included, along a row (j0 == j1) or a column (i0 == i1).
inline std::vector<V> grid_path(const Grid& g, int i0, int j0, int i1, int j1)
{
  const int di = i1 > i0 ? 1 : (i1 < i0 ? -1 : 0), dj = j1 > j0 ? 1 : (j1 < j0 ? -1 : 0);
  std::vector<V> r{g.at(i0, j0)};
  for(int i = i0, j = j0; i != i1 || j != j1;)
    r.push_back(g.at(i += di, j += dj));
  return r;
}

/// Grid row j from i0 to i1 (inclusive, either direction).
inline std::vector<V> grid_row(const Grid& g, int j, int i0, int i1) { return grid_path(g, i0, j, i1, j); }

/// Grid column i from j0 to j1 (inclusive, either direction).
inline std::vector<V> grid_col(const Grid& g, int i, int j0, int j1) { return grid_path(g, i, j0, i, j1); }

} // namespace flowrep_test

namespace flowline_test {

namespace FR = CGAL::FlowRep;
using flowrep_test::Mesh;
using flowrep_test::Point;
using VI = Mesh::Vertex_index;

inline std::size_t id(VI v) { return std::size_t(v); }
inline std::pair<std::size_t, std::size_t> key(std::size_t a, std::size_t b)
{
  return a < b ? std::make_pair(a, b) : std::make_pair(b, a);
}

// Dense trim mask from a predicate on edges.
template <class Pred>
std::vector<bool> edge_mask(const Mesh& m, Pred pred)
{
  std::vector<bool> mask(num_edges(m), false);
  for(auto e : edges(m))
    mask[std::size_t(e)] = pred(e);
  return mask;
}

// Edges with a dihedral angle above `deg` (a stand-in for the trim detector).
inline std::vector<bool> sharp_edges(const Mesh& m, double deg)
{
  const FR::Mesh_context<Mesh> ctx(m);
  const double c = std::cos(deg * std::acos(-1.0) / 180);
  return edge_mask(m, [&](Mesh::Edge_index e) {
    if(m.is_border(e))
      return false;
    const auto h = m.halfedge(e);
    const auto n1 = ctx.face_normal(m.face(h)), n2 = ctx.face_normal(m.face(m.opposite(h)));
    return n1 * n2 < c;
  });
}

/*
  A torus grid with the perturbations of the issue: tangential jitter,
  a share of quads split into triangles, and inserted singular vertices
  (a vertex in the middle of a grid edge; one adjacent quad becomes a quad and a
  triangle (valence 3) or a fan of three triangles on one side and a triangle
  plus quad on the other (valence 5)). Loops are recorded as the original
  vertex sequences; `replaced` maps a split grid edge to its inserted vertex.
*/
struct Perturbed_torus
{
  Mesh mesh;
  int n = 0, m = 0; // meridians, parallels
  std::vector<std::vector<std::size_t>> loops; // closed vertex sequences: n meridians then m parallels
  std::map<std::pair<std::size_t, std::size_t>, std::size_t> replaced; // grid edge -> inserted vertex
  std::size_t triangle_splits = 0, singular_inserted = 0;
};

inline Perturbed_torus make_perturbed_torus(int n, int m, double jitter, double split_share, double singular_share,
                                            unsigned seed)
{
  Perturbed_torus t;
  t.n = n;
  t.m = m;
  FR::shapes::Torus_parameters tp;
  tp.meridians = n;
  tp.parallels = m;
  const Mesh clean = FR::shapes::make_torus(tp);
  auto at = [&](int i, int j) { return id(FR::shapes::torus_vertex(tp, i, j)); };
  for(int i = 0; i < n; ++i) {
    std::vector<std::size_t> loop;
    for(int j = 0; j < m; ++j)
      loop.push_back(at(i, j));
    t.loops.push_back(loop);
  }
  for(int j = 0; j < m; ++j) {
    std::vector<std::size_t> loop;
    for(int i = 0; i < n; ++i)
      loop.push_back(at(i, j));
    t.loops.push_back(loop);
  }
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> uni(0, 1);
  // Tangential jitter of every vertex within jitter * h.
  const FR::Mesh_context<Mesh> ctx(clean);
  const double h = ctx.mean_edge_length();
  std::vector<Point> pts;
  for(auto v : vertices(clean)) {
    const auto& p = clean.point(v);
    const auto& nn = ctx.vertex_normal(v);
    // tangent basis
    FR::shapes::Kernel::Vector_3 a = std::abs(nn.z()) < 0.9 ? FR::shapes::Kernel::Vector_3(0, 0, 1)
                                                             : FR::shapes::Kernel::Vector_3(1, 0, 0);
    auto t1 = CGAL::cross_product(nn, a);
    t1 = t1 / std::sqrt(t1.squared_length());
    const auto t2 = CGAL::cross_product(nn, t1);
    const double r = jitter * h * std::sqrt(uni(rng)), phi = 2 * std::acos(-1.0) * uni(rng);
    pts.push_back(p + r * std::cos(phi) * t1 + r * std::sin(phi) * t2);
  }
  for(const auto& p : pts)
    t.mesh.add_vertex(p);
  // Faces of the grid; choose the perturbation of each quad.
  // Quad q = (i, j) has corners (i,j), (i+1,j), (i+1,j+1), (i,j+1).
  const int nq = n * m;
  std::vector<int> kind(std::size_t(nq), 0); // 0 quad, 1 diagonal split, 2 singular insertion host
  std::set<int> touched;                      // quads already modified (and their neighbours for insertions)
  for(int q = 0; q < nq; ++q)
    if(uni(rng) < split_share)
      kind[std::size_t(q)] = 1;
  const int wanted_singular = int(std::lround(singular_share * double(n * m)));
  // Singular vertices go in the middle of a meridian-direction grid edge
  // (i,j)-(i,j+1), shared by quads (i-1, j) and (i, j); both must be plain quads.
  std::vector<std::array<int, 2>> inserts;
  std::set<int> blocked;
  for(int tries = 0; tries < 100 * (wanted_singular + 1) && int(inserts.size()) < wanted_singular; ++tries) {
    const int i = int(uni(rng) * n) % n, j = int(uni(rng) * m) % m;
    const int qa = ((i - 1 + n) % n) * m + j, qb = i * m + j;
    if(kind[std::size_t(qa)] || kind[std::size_t(qb)] || blocked.count(qa) || blocked.count(qb))
      continue;
    // keep insertions apart so that their modified faces never touch
    for(int di = -2; di <= 2; ++di)
      for(int dj = -2; dj <= 2; ++dj)
        blocked.insert(((i + di + n) % n) * m + (j + dj + m) % m);
    kind[std::size_t(qa)] = kind[std::size_t(qb)] = 2;
    inserts.push_back({i, j});
  }
  auto V = [&](std::size_t k) { return VI(static_cast<Mesh::size_type>(k)); };
  for(int i = 0; i < n; ++i)
    for(int j = 0; j < m; ++j) {
      const int q = i * m + j;
      const std::size_t a = at(i, j), b = at(i + 1, j), c = at(i + 1, j + 1), d = at(i, j + 1);
      if(kind[std::size_t(q)] == 0)
        t.mesh.add_face(V(a), V(b), V(c), V(d));
      else if(kind[std::size_t(q)] == 1) {
        ++t.triangle_splits;
        if(uni(rng) < 0.5) {
          t.mesh.add_face(V(a), V(b), V(c));
          t.mesh.add_face(V(a), V(c), V(d));
        } else {
          t.mesh.add_face(V(a), V(b), V(d));
          t.mesh.add_face(V(b), V(c), V(d));
        }
      }
    }
  for(std::size_t k = 0; k < inserts.size(); ++k) {
    const int i = inserts[k][0], j = inserts[k][1];
    // grid edge e = (i,j)-(i,j+1): left quad (i-1,j) = (l0, e0, e1, l1), right quad (i,j) = (e0, r0, r1, e1)
    const std::size_t e0 = at(i, j), e1 = at(i, j + 1);
    const std::size_t l0 = at(i - 1, j), l1 = at(i - 1, j + 1), r0 = at(i + 1, j), r1 = at(i + 1, j + 1);
    const auto p = CGAL::midpoint(t.mesh.point(V(e0)), t.mesh.point(V(e1)));
    const std::size_t s = id(t.mesh.add_vertex(p));
    t.replaced[key(e0, e1)] = s;
    ++t.singular_inserted;
    // Right side: quad (e0, r0, r1, s) + triangle (s, r1, e1): s gets r1.
    t.mesh.add_face(V(e0), V(r0), V(r1), V(s));
    t.mesh.add_face(V(s), V(r1), V(e1));
    if(k % 2 == 0) {
      // Valence 3: left side stays one face, a pentagon (l0, e0, s, e1, l1).
      t.mesh.add_face(std::vector<VI>{V(l0), V(e0), V(s), V(e1), V(l1)});
    } else {
      // Valence 5: left side becomes the fan (l0, e0, s), (l0, s, l1), (l1, s, e1).
      t.mesh.add_face(V(l0), V(e0), V(s));
      t.mesh.add_face(V(l0), V(s), V(l1));
      t.mesh.add_face(V(l1), V(s), V(e1));
    }
  }
  return t;
}

/*
  Capped cylinder: side grid of `around` x `rows` quads (radius R, height H),
  caps of `rings` rings of quads around a triangle fan at the centre. The
  rims are sharp 90° creases. `rulings[i]` is the bottom-to-top vertex
  sequence of ruling i, `side_loops[k]` the k-th interior horizontal loop.
*/
struct Fan_capped_cylinder
{
  Mesh mesh;
  std::vector<std::vector<std::size_t>> rulings, side_loops;
};

inline Fan_capped_cylinder make_fan_capped_cylinder(int around, int rows, int rings, double R, double H)
{
  Fan_capped_cylinder c;
  const double two_pi = 2 * std::acos(-1.0);
  // side vertices (i, k), k = 0..rows
  std::vector<std::vector<std::size_t>> side(std::size_t(around), std::vector<std::size_t>(std::size_t(rows + 1)));
  for(int i = 0; i < around; ++i)
    for(int k = 0; k <= rows; ++k) {
      const double u = two_pi * i / around;
      side[std::size_t(i)][std::size_t(k)] =
          id(c.mesh.add_vertex(Point(R * std::cos(u), R * std::sin(u), H * k / rows)));
    }
  auto V = [](std::size_t k) { return VI(static_cast<Mesh::size_type>(k)); };
  for(int i = 0; i < around; ++i)
    for(int k = 0; k < rows; ++k) {
      const int i1 = (i + 1) % around;
      c.mesh.add_face(V(side[std::size_t(i)][std::size_t(k)]), V(side[std::size_t(i1)][std::size_t(k)]),
                      V(side[std::size_t(i1)][std::size_t(k + 1)]), V(side[std::size_t(i)][std::size_t(k + 1)]));
    }
  for(int i = 0; i < around; ++i)
    c.rulings.push_back(side[std::size_t(i)]);
  for(int k = 1; k < rows; ++k) {
    std::vector<std::size_t> loop;
    for(int i = 0; i < around; ++i)
      loop.push_back(side[std::size_t(i)][std::size_t(k)]);
    c.side_loops.push_back(loop);
  }
  // caps: ring r = rings is the rim (shared), r = 1..rings-1 interior, centre
  for(int top = 0; top < 2; ++top) {
    const double z = top ? H : 0;
    std::vector<std::vector<std::size_t>> ring(std::size_t(rings + 1));
    ring[std::size_t(rings)].resize(std::size_t(around));
    for(int i = 0; i < around; ++i)
      ring[std::size_t(rings)][std::size_t(i)] = side[std::size_t(i)][std::size_t(top ? rows : 0)];
    for(int r = 1; r < rings; ++r)
      for(int i = 0; i < around; ++i) {
        const double u = two_pi * i / around, rad = R * r / rings;
        ring[std::size_t(r)].push_back(id(c.mesh.add_vertex(Point(rad * std::cos(u), rad * std::sin(u), z))));
      }
    const std::size_t centre = id(c.mesh.add_vertex(Point(0, 0, z)));
    for(int i = 0; i < around; ++i) {
      const std::size_t i1 = std::size_t((i + 1) % around), ii = std::size_t(i);
      // outward normal: +z on top, -z at the bottom
      for(int r = 1; r < rings; ++r) {
        const auto& in = ring[std::size_t(r)];
        const auto& out = ring[std::size_t(r + 1)];
        if(top)
          c.mesh.add_face(V(in[ii]), V(out[ii]), V(out[i1]), V(in[i1]));
        else
          c.mesh.add_face(V(in[ii]), V(in[i1]), V(out[i1]), V(out[ii]));
      }
      const auto& in = ring[1];
      if(top)
        c.mesh.add_face(V(centre), V(in[ii]), V(in[i1]));
      else
        c.mesh.add_face(V(centre), V(in[i1]), V(in[ii]));
    }
  }
  return c;
}

/*
  A helical (misaligned) grid on a cylinder band: vertex k sits at angle
  2πk/around and height k·dz/around, with dz = 2πR/around; edges (k, k+1)
  form one long helix and edges (k, k+around) vertical rulings. After
  `turns` turns the band ends. helix_edge(a, b) tells the helix edges.
*/
struct Helical_grid
{
  Mesh mesh;
  int around = 0;
  bool helix_edge(std::size_t a, std::size_t b) const { return (a > b ? a - b : b - a) == 1; }
};

inline Helical_grid make_helical_grid(int around, int turns, double R)
{
  Helical_grid g;
  g.around = around;
  const double two_pi = 2 * std::acos(-1.0), dz = two_pi * R / around;
  const int N = around * (turns + 1) + 1;
  for(int k = 0; k < N; ++k) {
    const double u = two_pi * k / around;
    g.mesh.add_vertex(Point(R * std::cos(u), R * std::sin(u), dz * k / around));
  }
  auto V = [](int k) { return VI(static_cast<Mesh::size_type>(k)); };
  for(int k = 0; k + around + 1 < N; ++k)
    g.mesh.add_face(V(k), V(k + 1), V(k + 1 + around), V(k + around));
  return g;
}

/*
  A torus with a helical grid: vertex k (k < N = around * rows) sits at
  u = 2πk/around, v = 2πk/N; edges (k, k+1 mod N) form one closed spiral
  that winds `rows` times around the axis, edges (k, k+around mod N) form
  `around` closed meridian loops of `rows` edges.
*/
inline Mesh make_helical_torus(int around, int rows, double R, double r)
{
  Mesh mesh;
  const double two_pi = 2 * std::acos(-1.0);
  const int N = around * rows;
  for(int k = 0; k < N; ++k) {
    const double u = two_pi * k / around, v = two_pi * k / N, rho = R + r * std::cos(v);
    mesh.add_vertex(Point(rho * std::cos(u), rho * std::sin(u), r * std::sin(v)));
  }
  auto V = [N](int k) { return VI(static_cast<Mesh::size_type>(k % N)); };
  for(int k = 0; k < N; ++k)
    mesh.add_face(V(k), V(k + 1), V(k + 1 + around), V(k + around));
  return mesh;
}

} // namespace flowline_test

// Bent sheets built inside the trim-curve tests: open L-shaped sheets whose 90°
// turn is a true crease, a bevel over two edge rows (45° each: right at the
// dihedral threshold) or a rounding over more rows. generate_shapes.h has the
// closed counterparts; these add the open-boundary T-junctions.
namespace trim_test {

using flowrep_test::Mesh;
using flowrep_test::Point;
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

#endif // FLOWREP_SHAPES_TEST_SHAPES_H
