// SPDX-License-Identifier: GPL-3.0-or-later
// Copyright (c) 2026 The FlowRep developers.
#ifndef CGAL_FLOWREP_INTERNAL_RIDGE_SNAPPING_H
#define CGAL_FLOWREP_INTERNAL_RIDGE_SNAPPING_H

/// \file ridge_snapping.h
/// Crest lines of `CGAL::Ridge_approximation` on a triangulated copy of a
/// polygon mesh, and their snapping to paths of the mesh's own edges
/// (§7.1.1, doc/design_decisions.md, "Trim curves").

#include <CGAL/FlowRep/internal/trim_edge_graph.h>
#include <CGAL/FlowRep/internal/vertex_rings.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/triangulate_faces.h>
#include <CGAL/Ridges.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/Euler_operations.h>
#include <CGAL/boost/graph/helpers.h>

#include <boost/iterator/function_output_iterator.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <functional>
#include <limits>
#include <memory>
#include <queue>
#include <utility>
#include <vector>

namespace CGAL {
namespace FlowRep {
namespace internal {

/// One crest line, in vertex-index form, with its strength measure.
struct Ridge_polyline
{
  std::vector<std::array<double, 3>> points; // crossing points on the triangulated copy's edges
  std::vector<std::size_t> nearest;          // nearest mesh vertex (index) of each point
  std::vector<std::array<std::size_t, 2>> crossed; // endpoints (indices) of the crossed edge of each point
  double strength = 0;                       // Ridges_3 strength: integral of |k| along the line
  double length = 0;
  bool closed = false;
  bool max_ridge = true;                     // MAX_CREST_RIDGE (else MIN_CREST_RIDGE)
  /// strength / length x mean edge length: the mean |k| in units of 1/h
  /// (doc/design_decisions.md, "Trim curves").
  double measure(double h) const { return length > 0 ? strength / length * h : 0; }
};

/// Builds a triangle mesh whose vertex `i` is the vertex of index `i` of the
/// input (triangulating adds no vertices). Returns false if some face could not
/// be triangulated (then the copy is unusable for Ridges_3).
template <class Graph, class FaceVertexIndices>
bool make_triangulated_copy(const Graph& g, const FaceVertexIndices& face_vertices,
                            CGAL::Surface_mesh<CGAL::Epick::Point_3>& tm)
{
  using TM = CGAL::Surface_mesh<CGAL::Epick::Point_3>;
  tm.clear();
  tm.reserve(TM::size_type(g.number_of_vertices()), 0, 0);
  for(const auto& p : g.point)
    tm.add_vertex(CGAL::Epick::Point_3(p[0], p[1], p[2]));
  std::vector<TM::Vertex_index> ring;
  for(const auto& f : face_vertices) {
    ring.clear();
    for(std::size_t i : f)
      ring.push_back(TM::Vertex_index(TM::size_type(i)));
    if(tm.add_face(ring) == TM::null_face())
      return false;
  }
  try {
    CGAL::Polygon_mesh_processing::triangulate_faces(tm); // false if some face was refused
  } catch(...) {
  }
  // Fan-split whatever the triangulator refused (zero-area faces).
  std::vector<TM::Halfedge_index> rest;
  for(TM::Face_index f : tm.faces())
    if(CGAL::halfedges_around_face(tm.halfedge(f), tm).size() > 3)
      rest.push_back(tm.halfedge(f));
  for(TM::Halfedge_index h : rest)
    while(CGAL::halfedges_around_face(h, tm).size() > 3)
      CGAL::Euler::split_face(h, tm.next(tm.next(h)), tm); // cuts off the triangle after h
  return CGAL::is_triangle_mesh(tm) && tm.number_of_vertices() == g.number_of_vertices();
}

/// Runs `Ridge_approximation::compute_crest_ridges` (`Ridge_order_3`: MAX and
/// MIN crest lines) on `tm` with the per-vertex quantities given by index
/// (they are stored as property maps of `tm`). Returns false (and no lines)
/// when the input cannot be made safe for Ridges_3.
template <class Curvatures>
bool crest_lines(CGAL::Surface_mesh<CGAL::Epick::Point_3>& tm, const Curvatures& pc, std::vector<Ridge_polyline>& out)
{
  out.clear();
  using TM = CGAL::Surface_mesh<CGAL::Epick::Point_3>;
  using V = TM::Vertex_index;
  using Vector_3 = CGAL::Epick::Vector_3;
  auto k1 = tm.add_property_map<V, double>("v:flowrep_k1", 0.).first;
  auto k2 = tm.add_property_map<V, double>("v:flowrep_k2", 0.).first;
  auto b0 = tm.add_property_map<V, double>("v:flowrep_b0", 0.).first;
  auto b3 = tm.add_property_map<V, double>("v:flowrep_b3", 0.).first;
  auto P1 = tm.add_property_map<V, double>("v:flowrep_P1", 0.).first;
  auto P2 = tm.add_property_map<V, double>("v:flowrep_P2", 0.).first;
  auto d1 = tm.add_property_map<V, Vector_3>("v:flowrep_d1", Vector_3(1, 0, 0)).first;
  auto d2 = tm.add_property_map<V, Vector_3>("v:flowrep_d2", Vector_3(0, 1, 0)).first;
  for(V v : tm.vertices()) {
    const std::size_t i = std::size_t(v);
    k1[v] = CGAL::to_double(pc.k1_values()[i]);
    k2[v] = CGAL::to_double(pc.k2_values()[i]);
    b0[v] = CGAL::to_double(pc.b0_values()[i]);
    b3[v] = CGAL::to_double(pc.b3_values()[i]);
    P1[v] = CGAL::to_double(pc.P1_values()[i]);
    P2[v] = CGAL::to_double(pc.P2_values()[i]);
    const auto& a = pc.d1_values()[i];
    const auto& b = pc.d2_values()[i];
    d1[v] = Vector_3(CGAL::to_double(a.x()), CGAL::to_double(a.y()), CGAL::to_double(a.z()));
    d2[v] = Vector_3(CGAL::to_double(b.x()), CGAL::to_double(b.y()), CGAL::to_double(b.z()));
  }

  // Ridges_3 assumes every regular facet is crossed on 0 or 2 edges; under
  // NDEBUG a facet with 1 or 3 crossings reads uninitialized halfedges. That
  // parity holds when no extremality is exactly 0 and no edge has (nearly)
  // orthogonal d1's: the facet regularity test multiplies the three dot
  // products in an order whose rounding can flip a near-zero sign. Both happen
  // on planar or symmetric parts (where a fit is exact). So: zero extremalities
  // become a positive infinitesimal (the convention Ridges_3 documents), and
  // the frames at the facets that would break the parity are rotated by a
  // micro-radian until none does.
  const double tiny = 1e-100;
  for(V v : tm.vertices()) {
    if(b0[v] == 0 || !(std::abs(b0[v]) >= tiny))
      b0[v] = b0[v] < 0 ? -tiny : tiny;
    if(b3[v] == 0 || !(std::abs(b3[v]) >= tiny))
      b3[v] = b3[v] < 0 ? -tiny : tiny;
  }
  // Rotates the frame of a vertex by a tiny angle in its tangent plane.
  auto nudge = [&](V w, double angle) {
    const double c = std::cos(angle), sn = std::sin(angle);
    const Vector_3 a = d1[w], b = d2[w];
    d1[w] = c * a + sn * b;
    d2[w] = c * b - sn * a;
  };
  // A facet Ridges_3 deems regular (its own expression and vertex order, so the
  // rounding is the same) must have an even number of crossings for both colours.
  auto facet_is_safe = [&](TM::Face_index f) {
    const TM::Halfedge_index h1 = tm.halfedge(f), h2 = tm.next(h1), h3 = tm.next(h2);
    const V v1 = tm.target(h3), v2 = tm.target(h1), v3 = tm.target(h2);
    if(d1[v1] * d1[v2] * d1[v1] * d1[v3] * d1[v2] * d1[v3] < 0)
      return true; // irregular: skipped by Ridges_3
    for(int colour = 0; colour < 2; ++colour) {
      int crossed = 0;
      for(TM::Halfedge_index h : {h1, h2, h3}) {
        const V p = tm.source(h), q = tm.target(h);
        const double bp = colour == 0 ? b0[p] : b3[p], bq = colour == 0 ? b0[q] : b3[q];
        const double sign = d1[p] * d1[q] * bp * bq;
        if(sign == 0)
          return false; // orthogonal directions or underflow: parity not guaranteed
        crossed += sign < 0 ? 1 : 0;
      }
      if(crossed % 2 != 0)
        return false;
    }
    return true;
  };
  bool safe = false;
  for(int pass = 0; pass < 8 && !safe; ++pass) {
    safe = true;
    for(TM::Face_index f : tm.faces())
      if(!facet_is_safe(f)) {
        safe = false;
        const TM::Halfedge_index h = tm.halfedge(f);
        V w = tm.target(h);
        for(V u : {tm.source(h), tm.target(tm.next(h))})
          if(std::size_t(u) > std::size_t(w))
            w = u;
        nudge(w, 1e-6 * (pass + 1)); // makes a near-zero dot product clearly signed
      }
  }
  if(!safe)
    for(TM::Face_index f : tm.faces())
      if(!facet_is_safe(f))
        return false; // give up rather than let Ridges_3 read uninitialized halfedges

  using Scalar_map = decltype(k1);
  using Vector_map = decltype(d1);
  using Ridge_approximation = CGAL::Ridge_approximation<TM, Scalar_map, Vector_map>;
  using Ridge_line = CGAL::Ridge_line<TM>;

  // Ridges_3 returns new-ed lines: own them at once (doc/design_decisions.md,
  // "Trim curves").
  std::vector<std::unique_ptr<Ridge_line>> lines;
  {
    Ridge_approximation ridges(tm, k1, k2, b0, b3, d1, d2, P1, P2); // keeps references to the maps
    ridges.compute_crest_ridges(
        boost::make_function_output_iterator([&lines](Ridge_line* l) { lines.emplace_back(l); }),
        CGAL::Ridge_order_3);
  }

  out.reserve(lines.size());
  for(const std::unique_ptr<Ridge_line>& l : lines) {
    Ridge_polyline r;
    r.strength = CGAL::to_double(l->strength());
    r.max_ridge = l->line_type() == CGAL::MAX_CREST_RIDGE || l->line_type() == CGAL::MAX_ELLIPTIC_RIDGE ||
                  l->line_type() == CGAL::MAX_HYPERBOLIC_RIDGE;
    for(const auto& rh : *l->line()) {
      // rh.first: p -> q, crossing point = coord * p + (1 - coord) * q
      const std::size_t p = std::size_t(tm.source(rh.first)), q = std::size_t(tm.target(rh.first));
      const double c = CGAL::to_double(rh.second);
      const auto& pp = tm.point(tm.source(rh.first));
      const auto& qq = tm.point(tm.target(rh.first));
      r.points.push_back({{c * pp.x() + (1 - c) * qq.x(), c * pp.y() + (1 - c) * qq.y(), c * pp.z() + (1 - c) * qq.z()}});
      r.nearest.push_back(c >= 0.5 ? p : q);
      r.crossed.push_back({{p, q}});
    }
    for(std::size_t i = 1; i < r.points.size(); ++i) {
      double s = 0;
      for(int c = 0; c < 3; ++c)
        s += (r.points[i][c] - r.points[i - 1][c]) * (r.points[i][c] - r.points[i - 1][c]);
      r.length += std::sqrt(s);
    }
    // A loop ends on the edge it started from (Ridges_3 stops at the visited start facet).
    if(r.points.size() > 3) {
      const auto& f = r.crossed.front();
      const auto& b = r.crossed.back();
      if((f[0] == b[0] && f[1] == b[1]) || (f[0] == b[1] && f[1] == b[0])) {
        r.closed = true;
        r.points.pop_back();
        r.nearest.pop_back();
        r.crossed.pop_back();
      }
    }
    out.push_back(std::move(r));
  }
  return true;
}

inline double squared_distance_to_segment(const std::array<double, 3>& p, const std::array<double, 3>& a,
                                          const std::array<double, 3>& b)
{
  double ab[3], ap[3], ab2 = 0, t = 0;
  for(int c = 0; c < 3; ++c) {
    ab[c] = b[c] - a[c];
    ap[c] = p[c] - a[c];
    ab2 += ab[c] * ab[c];
    t += ab[c] * ap[c];
  }
  t = ab2 > 0 ? (std::max)(0.0, (std::min)(1.0, t / ab2)) : 0.0;
  double s = 0;
  for(int c = 0; c < 3; ++c) {
    const double d = ap[c] - t * ab[c];
    s += d * d;
  }
  return s;
}

/// Snaps ridge polylines to paths of mesh edges: Dijkstra on the edge graph
/// restricted to a corridor of face rings around the crossed edges, with cost
/// edge length x (1 + distance to the polyline / h) (doc/design_decisions.md,
/// "Trim curves"), between waypoints (the nearest mesh vertices of polyline points
/// spaced about `waypoint_spacing` apart along the line) so that the path follows
/// the line's order and cannot short-cut between nearby parts of it.
template <class Graph>
class Ridge_snapper
{
public:
  Ridge_snapper(const Graph& g, const Face_adjacency& adj, double h, std::size_t corridor_rings,
                double waypoint_spacing)
      : m_g(g), m_h(h > 0 ? h : 1.0), m_corridor_rings(corridor_rings),
        m_spacing(waypoint_spacing), m_collector(adj),
        m_in_corridor(g.number_of_vertices(), 0), m_distance(g.number_of_vertices(), 0.0),
        m_cost(g.number_of_vertices(), 0.0), m_prev(g.number_of_vertices(), Graph::npos),
        m_stamp(g.number_of_vertices(), 0)
  {}

  /// The vertex path (indices) of the snapped line, consecutive vertices joined
  /// by mesh edges; a closed line gives a path whose last vertex is its first.
  /// Empty if no path was found.
  std::vector<std::size_t> snap(const Ridge_polyline& r)
  {
    std::vector<std::size_t> clean;
    if(r.points.size() < 2)
      return clean;
    ++m_line;
    build_corridor(r);

    // Waypoints along the polyline.
    std::vector<std::size_t> way;
    double run = 0;
    way.push_back(r.nearest.front());
    for(std::size_t i = 1; i < r.points.size(); ++i) {
      run += std::sqrt(squared(r.points[i], r.points[i - 1]));
      const bool last = i + 1 == r.points.size();
      if((run >= m_spacing && !last) || (last && !r.closed)) {
        if(r.nearest[i] != way.back())
          way.push_back(r.nearest[i]);
        run = 0;
      }
    }
    if(r.closed && way.size() >= 3 && way.back() != way.front())
      way.push_back(way.front());
    if(way.size() < 2)
      return clean;

    std::vector<std::size_t> path; // vertex sequence
    path.push_back(way.front());
    for(std::size_t k = 1; k < way.size(); ++k) {
      std::vector<std::size_t> piece;
      if(!shortest_path(way[k - 1], way[k], piece))
        return clean; // corridor broken (should not happen): give the line up
      path.insert(path.end(), piece.begin() + 1, piece.end());
    }
    // Remove back-and-forth steps (a -> b -> a).
    for(std::size_t v : path) {
      if(!clean.empty() && clean.back() == v)
        continue;
      if(clean.size() >= 2 && clean[clean.size() - 2] == v)
        clean.pop_back();
      else
        clean.push_back(v);
    }
    if(clean.size() < 2)
      clean.clear();
    return clean;
  }

private:
  static double squared(const std::array<double, 3>& a, const std::array<double, 3>& b)
  {
    return (a[0] - b[0]) * (a[0] - b[0]) + (a[1] - b[1]) * (a[1] - b[1]) + (a[2] - b[2]) * (a[2] - b[2]);
  }

  void build_corridor(const Ridge_polyline& r)
  {
    m_corridor.clear();
    std::vector<std::size_t> ring;
    auto add = [&](std::size_t v) {
      if(m_in_corridor[v] != m_line) {
        m_in_corridor[v] = m_line;
        m_corridor.push_back(v);
      }
    };
    for(const auto& c : r.crossed) {
      add(c[0]);
      add(c[1]);
    }
    const std::size_t seeds = m_corridor.size();
    for(std::size_t i = 0; i < seeds; ++i) {
      m_collector.collect(m_corridor[i], 0, m_corridor_rings, m_corridor_rings, ring);
      for(std::size_t v : ring)
        add(v);
    }
    const std::size_t ns = r.closed ? r.points.size() : r.points.size() - 1;
    for(std::size_t v : m_corridor) {
      double best = (std::numeric_limits<double>::max)();
      for(std::size_t s = 0; s < ns; ++s)
        best = (std::min)(best, squared_distance_to_segment(m_g.point[v], r.points[s], r.points[(s + 1) % r.points.size()]));
      m_distance[v] = std::sqrt(best);
    }
  }

  bool shortest_path(std::size_t from, std::size_t to, std::vector<std::size_t>& piece)
  {
    piece.clear();
    if(from == to) {
      piece.push_back(from);
      return true;
    }
    ++m_query;
    using Item = std::pair<double, std::size_t>;
    std::priority_queue<Item, std::vector<Item>, std::greater<Item>> queue;
    auto touch = [&](std::size_t v) {
      if(m_stamp[v] != m_query) {
        m_stamp[v] = m_query;
        m_cost[v] = (std::numeric_limits<double>::max)();
        m_prev[v] = Graph::npos;
      }
    };
    touch(from);
    m_cost[from] = 0;
    queue.push(Item(0, from));
    while(!queue.empty()) {
      const Item top = queue.top();
      queue.pop();
      const std::size_t u = top.second;
      if(top.first > m_cost[u])
        continue;
      if(u == to)
        break;
      for(auto it = m_g.begin(u); it != m_g.end(u); ++it) {
        const std::size_t w = it->first;
        if(m_in_corridor[w] != m_line)
          continue;
        touch(w);
        const double c = top.first + m_g.length[it->second] * (1 + 0.5 * (m_distance[u] + m_distance[w]) / m_h);
        if(c < m_cost[w]) {
          m_cost[w] = c;
          m_prev[w] = u;
          queue.push(Item(c, w));
        }
      }
    }
    if(m_stamp[to] != m_query || m_prev[to] == Graph::npos)
      return false;
    for(std::size_t v = to; v != Graph::npos; v = m_prev[v])
      piece.push_back(v);
    std::reverse(piece.begin(), piece.end());
    return true;
  }

  const Graph& m_g;
  double m_h;
  std::size_t m_corridor_rings;
  double m_spacing;
  Ring_collector m_collector;
  std::vector<std::size_t> m_corridor;
  std::vector<std::size_t> m_in_corridor;
  std::vector<double> m_distance;
  std::vector<double> m_cost;
  std::vector<std::size_t> m_prev;
  std::vector<std::size_t> m_stamp;
  std::size_t m_line = 0, m_query = 0;
};

} // namespace internal
} // namespace FlowRep
} // namespace CGAL

#endif // CGAL_FLOWREP_INTERNAL_RIDGE_SNAPPING_H
