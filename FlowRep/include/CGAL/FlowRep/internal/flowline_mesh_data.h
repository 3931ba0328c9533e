// SPDX-License-Identifier: GPL-3.0-or-later
// Copyright (c) 2026 The FlowRep developers.
#ifndef CGAL_FLOWREP_INTERNAL_FLOWLINE_MESH_DATA_H
#define CGAL_FLOWREP_INTERNAL_FLOWLINE_MESH_DATA_H

/// \file internal/flowline_mesh_data.h
/// Dense, double-precision copy of the mesh connectivity and geometry that the
/// flowline extraction (thesis chapter 6) reads over and over: edge endpoints
/// and directions, the cyclic order of edges around every vertex, the pairs of
/// opposite edges of every quad, and the trim flags. Not part of the API.

#include <boost/graph/graph_traits.hpp>
#include <boost/property_map/property_map.hpp>

#include <CGAL/FlowRep/internal/vector_angle.h>

#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/iterator.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <stdexcept>
#include <type_traits>
#include <vector>

namespace CGAL {
namespace FlowRep {
namespace internal {
namespace flowlines { // names of the flowline extraction, apart from other stages' helpers

constexpr std::size_t fl_npos = std::size_t(-1);

using Vec3 = std::array<double, 3>;

inline Vec3 operator-(const Vec3& a, const Vec3& b) { return {a[0] - b[0], a[1] - b[1], a[2] - b[2]}; }
inline Vec3 operator+(const Vec3& a, const Vec3& b) { return {a[0] + b[0], a[1] + b[1], a[2] + b[2]}; }
inline Vec3 operator*(double s, const Vec3& a) { return {s * a[0], s * a[1], s * a[2]}; }
inline double dot(const Vec3& a, const Vec3& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
inline Vec3 cross(const Vec3& a, const Vec3& b)
{
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}
inline double norm(const Vec3& a) { return std::sqrt(dot(a, a)); }
inline Vec3 normalized(const Vec3& a)
{
  const double l = norm(a);
  return l > 0 ? (1.0 / l) * a : a;
}

inline double rad_to_deg(double a) { return a * 57.295779513082320876798154814105; }

/// Angle in degrees in [0°, 180°] between two non-null vectors (0 if either is null).
/// (Its own conversion to degrees: the flowlines' turn tests meet ties on
/// symmetric meshes, which the last bit of another conversion would break.)
inline double angle_deg(const Vec3& a, const Vec3& b)
{
  return rad_to_deg(clamped_angle_rad(a, b, [](const Vec3& u, const Vec3& v) { return dot(u, v); }));
}

/// `d` projected to the plane with unit normal `n`; `d` itself when the
/// projection degenerates (d almost along n) or n is null.
inline Vec3 project_to_plane(const Vec3& d, const Vec3& n)
{
  const Vec3 p = d - dot(d, n) * n;
  return norm(p) > 1e-9 * norm(d) ? p : d;
}

/// Unsigned angle between two lines (doc/design_decisions.md, "Flowline
/// extraction"), in [0°, 90°], after projecting both directions to the plane with
/// unit normal `n`.
inline double unsigned_angle_in_plane_deg(const Vec3& a, const Vec3& b, const Vec3& n)
{
  const double t = angle_deg(project_to_plane(a, n), project_to_plane(b, n));
  return (std::min)(t, 180.0 - t);
}

/// Turning angle in degrees between an incoming direction and an outgoing
/// one at a vertex with unit normal `n` (0 = straight on), measured in the
/// tangent plane. `into_a` and `into_b` both point away from the vertex.
inline double turn_angle_deg(const Vec3& into_a, const Vec3& into_b, const Vec3& n)
{
  return angle_deg(-1.0 * project_to_plane(into_a, n), project_to_plane(into_b, n));
}

/// Reads a trim flag from a `std::vector<bool>` (or any vector) by dense edge index ...
template <class T, class A, class Edge>
bool read_trim_flag(const std::vector<T, A>& mask, std::size_t edge_index, Edge)
{
  return edge_index < mask.size() && bool(mask[edge_index]);
}
/// ... or from a readable property map on edge descriptors.
template <class Map, class Edge>
bool read_trim_flag(const Map& map, std::size_t, Edge e)
{
  return bool(get(map, e));
}
template <class Map>
struct Is_vector_mask : std::false_type {};
template <class T, class A>
struct Is_vector_mask<std::vector<T, A>> : std::true_type {};

/*
  The mesh, flattened. Vertices and edges are addressed by the context's
  dense indices; all geometry is in double precision.
*/
template <class PolygonMesh>
struct Flowline_mesh_data
{
  using GT = boost::graph_traits<PolygonMesh>;
  using vertex_descriptor = typename GT::vertex_descriptor;
  using edge_descriptor = typename GT::edge_descriptor;

  std::size_t nv = 0, ne = 0;
  std::vector<vertex_descriptor> vertex;  // by vertex index
  std::vector<Vec3> point, normal;        // by vertex index (unit normals)
  std::vector<std::array<std::size_t, 2>> edge_vertices; // by edge index: (source, target)
  std::vector<double> edge_length;
  std::vector<Vec3> edge_direction;       // unit, source -> target
  std::vector<char> edge_is_trim;
  std::vector<char> edge_is_border;
  std::vector<char> vertex_is_trim;       // incident to a trim edge
  std::vector<char> vertex_is_regular;    // interior valence 4 / border valence 3 (§6.1.2)
  std::vector<char> vertex_is_border;
  // Edges around each vertex in cyclic order (CSR: around[around_offset[v] .. around_offset[v+1])).
  std::vector<std::size_t> around_offset, around;
  // Quad-opposite edge pairs (doc/design_decisions.md, "Flowline extraction")
  // with the unsigned angle between them in the quad's plane (for Eqs. 6.2 and
  // 6.3). `same` says whether the canonical directions (source -> target) of a
  // and b correspond across the quad: walking a along its direction corresponds
  // to walking b along its own (true) or against it (false). Spiral detection
  // transports orientations with it.
  struct Opposite_pair { std::size_t a, b; double angle; bool same; };
  std::vector<Opposite_pair> opposite_pairs;
  double h = 0; // mean edge length

  std::size_t other_end(std::size_t e, std::size_t v) const
  {
    return edge_vertices[e][0] == v ? edge_vertices[e][1] : edge_vertices[e][0];
  }
  /// Unit direction of edge e leaving vertex v.
  Vec3 direction_from(std::size_t e, std::size_t v) const
  {
    return edge_vertices[e][0] == v ? edge_direction[e] : -1.0 * edge_direction[e];
  }
  /// Position of edge e in the cyclic order around v (fl_npos if not incident).
  std::size_t position_around(std::size_t v, std::size_t e) const
  {
    for(std::size_t k = around_offset[v]; k < around_offset[v + 1]; ++k)
      if(around[k] == e)
        return k - around_offset[v];
    return fl_npos;
  }
  std::size_t valence(std::size_t v) const { return around_offset[v + 1] - around_offset[v]; }
};

template <class Context, class TrimEdgeMap>
auto make_flowline_mesh_data(const Context& ctx, const TrimEdgeMap& trim, bool border_edges_are_trim)
{
  using PolygonMesh = std::decay_t<decltype(ctx.mesh())>;
  using GT = boost::graph_traits<PolygonMesh>;
  const PolygonMesh& pm = ctx.mesh();
  Flowline_mesh_data<PolygonMesh> d;
  d.nv = ctx.number_of_vertices();
  d.ne = ctx.number_of_edges();
  if constexpr(Is_vector_mask<TrimEdgeMap>::value) {
    if(trim.size() != d.ne)
      throw std::invalid_argument("extract_flowlines: the trim-edge mask must have one entry per mesh edge");
  }
  d.h = CGAL::to_double(ctx.mean_edge_length());
  d.vertex.resize(d.nv);
  d.point.resize(d.nv);
  d.normal.resize(d.nv);
  d.vertex_is_regular.assign(d.nv, 0);
  d.vertex_is_border.assign(d.nv, 0);
  d.vertex_is_trim.assign(d.nv, 0);
  for(auto v : vertices(pm)) {
    const std::size_t i = ctx.index(v);
    d.vertex[i] = v;
    const auto& p = ctx.point(v);
    d.point[i] = {CGAL::to_double(p.x()), CGAL::to_double(p.y()), CGAL::to_double(p.z())};
    const auto& n = ctx.vertex_normal(v);
    d.normal[i] = {CGAL::to_double(n.x()), CGAL::to_double(n.y()), CGAL::to_double(n.z())};
    d.vertex_is_regular[i] = ctx.is_regular(v) ? 1 : 0;
    d.vertex_is_border[i] = ctx.is_border(v) ? 1 : 0;
  }
  d.edge_vertices.resize(d.ne);
  d.edge_length.resize(d.ne);
  d.edge_direction.resize(d.ne);
  d.edge_is_trim.assign(d.ne, 0);
  d.edge_is_border.assign(d.ne, 0);
  for(auto e : edges(pm)) {
    const std::size_t i = ctx.index(e);
    const auto hd = halfedge(e, pm);
    const std::size_t s = ctx.index(source(hd, pm)), t = ctx.index(target(hd, pm));
    d.edge_vertices[i] = {s, t};
    const Vec3 v = d.point[t] - d.point[s];
    d.edge_length[i] = norm(v);
    d.edge_direction[i] = normalized(v);
    d.edge_is_border[i] = ctx.is_border(e) ? 1 : 0;
    const bool is_trim = read_trim_flag(trim, i, e) || (border_edges_are_trim && ctx.is_border(e));
    if(is_trim) {
      d.edge_is_trim[i] = 1;
      d.vertex_is_trim[s] = d.vertex_is_trim[t] = 1;
    }
  }
  // Cyclic order of edges around each vertex.
  d.around_offset.assign(d.nv + 1, 0);
  std::vector<std::vector<std::size_t>> tmp(d.nv);
  for(auto v : vertices(pm)) {
    if(halfedge(v, pm) == GT::null_halfedge())
      continue;
    auto& list = tmp[ctx.index(v)];
    for(auto hd : CGAL::halfedges_around_target(v, pm))
      list.push_back(ctx.index(edge(hd, pm)));
  }
  for(std::size_t v = 0; v < d.nv; ++v)
    d.around_offset[v + 1] = d.around_offset[v] + tmp[v].size();
  d.around.reserve(d.around_offset[d.nv]);
  for(std::size_t v = 0; v < d.nv; ++v)
    d.around.insert(d.around.end(), tmp[v].begin(), tmp[v].end());

  // Opposite edges of quads (doc/design_decisions.md, "Flowline extraction":
  // quads only), angle in the quad's plane.
  for(auto f : faces(pm)) {
    const auto h0 = halfedge(f, pm);
    const auto h1 = next(h0, pm), h2 = next(h1, pm), h3 = next(h2, pm);
    if(next(h3, pm) != h0)
      continue;
    const auto& fn = ctx.face_normal(f);
    const Vec3 n = {CGAL::to_double(fn.x()), CGAL::to_double(fn.y()), CGAL::to_double(fn.z())};
    const typename GT::halfedge_descriptor hs[4] = {h0, h1, h2, h3};
    for(int k = 0; k < 2; ++k) {
      const std::size_t ea = ctx.index(edge(hs[k], pm)), eb = ctx.index(edge(hs[k + 2], pm));
      if(ea == eb)
        continue;
      // Walking hs[k] corresponds to walking hs[k+2] backwards (the quad's
      // opposite sides run in opposite directions around it).
      const bool ca = ctx.index(source(hs[k], pm)) == d.edge_vertices[ea][0];
      const bool cb = ctx.index(source(hs[k + 2], pm)) == d.edge_vertices[eb][0];
      const double a = unsigned_angle_in_plane_deg(d.edge_direction[ea], d.edge_direction[eb], n);
      d.opposite_pairs.push_back({(std::min)(ea, eb), (std::max)(ea, eb), a, ca != cb});
    }
  }
  return d;
}

} // namespace flowlines
} // namespace internal
} // namespace FlowRep
} // namespace CGAL

#endif // CGAL_FLOWREP_INTERNAL_FLOWLINE_MESH_DATA_H
