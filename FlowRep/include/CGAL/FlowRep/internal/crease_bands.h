// SPDX-License-Identifier: GPL-3.0-or-later
// Copyright (c) 2026 The FlowRep developers.
#ifndef CGAL_FLOWREP_INTERNAL_CREASE_BANDS_H
#define CGAL_FLOWREP_INTERNAL_CREASE_BANDS_H

/// \file crease_bands.h
/// Two-row crease bands (doc/design_decisions.md, "Creases split over two edge
/// rows"): a crease whose turn a mesh splits between two parallel edge rows
/// one face row apart (a stair-stepped or rounded crease, a two-row bevel) has
/// no edge above the crease angle, but the two rows together turn the normal
/// by at least that much. Their edges are crease candidates of the sharpness
/// test (§7.1.1's "only sharp features", at the mesh's resolution), and of
/// the two rows only the stronger is a candidate, so that the crease is one
/// edge path.

#include <CGAL/FlowRep/internal/trim_edge_graph.h>
#include <CGAL/FlowRep/internal/vector_angle.h>

#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/iterator.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <type_traits>
#include <vector>

namespace CGAL {
namespace FlowRep {
namespace internal {

// The angle between two face normals, in degrees (0 when one is null).
template <class Vector>
double normal_angle_deg(const Vector& a, const Vector& b)
{
  return clamped_angle_deg(a, b, [](const Vector& u, const Vector& v) { return CGAL::to_double(u * v); });
}

/// The dihedral angle of every edge of the `Edge_graph` `g` of the mesh of
/// `ctx` (the angle between its two face normals, degrees; 0 on the border).
template <class Context, class Graph>
std::vector<double> dihedral_angles_deg(const Context& ctx, const Graph& g)
{
  const auto& pm = ctx.mesh();
  std::vector<double> angle(g.number_of_edges(), 0);
  for(std::size_t e = 0; e < g.number_of_edges(); ++e)
    if(!g.border[e])
      angle[e] = normal_angle_deg(ctx.face_normal(face(g.he[e], pm)), ctx.face_normal(face(opposite(g.he[e], pm), pm)));
  return angle;
}

// Of the two rows of a band, only the one turning more is a candidate (a
// non-maximum suppression across the band, as an edge detector thins its
// edges to one pixel): `e` (halfedge `h`) is taken when no edge of the row
// beside it has a larger dihedral angle (ties: the smaller edge index). The
// row beside it is, in each of its two faces, the sides that share no vertex
// with `e` (the opposite side of a quad); a triangle has none, and there they
// are those of the faces across its two other sides (on a strip of triangles,
// the edges of the other row). Where the band stair-steps from one pair of
// rows to the next, the kept edges step with it, and the gaps between them
// are closed as a stair-stepped crease's (`close_gaps()`). Beside a dihedral
// crease a row never is a candidate.
template <class PolygonMesh, class Context>
bool strongest_across(const PolygonMesh& pm, const Context& ctx, const std::vector<double>& dihedral, std::size_t e,
                      typename boost::graph_traits<PolygonMesh>::halfedge_descriptor h)
{
  const auto u = source(h, pm), v = target(h, pm);
  // Whether a side of the face of `f` that avoids `u` and `v` turns more; `any`: whether it has one.
  auto stronger_side = [&](typename boost::graph_traits<PolygonMesh>::halfedge_descriptor f, bool& any) {
    any = false;
    for(auto k : CGAL::halfedges_around_face(f, pm)) {
      const auto a = source(k, pm), b = target(k, pm);
      if(a == u || a == v || b == u || b == v)
        continue;
      any = true;
      const std::size_t o = ctx.index(edge(k, pm));
      if(dihedral[o] > dihedral[e] || (dihedral[o] == dihedral[e] && o < e))
        return true;
    }
    return false;
  };
  for(auto side : {h, opposite(h, pm)}) {
    bool any = false;
    if(stronger_side(side, any))
      return false;
    if(any)
      continue;
    for(auto k = next(side, pm); k != side; k = next(k, pm)) // a triangle: the faces across its other sides
      if(!is_border(opposite(k, pm), pm) && stronger_side(opposite(k, pm), any))
        return false;
  }
  return true;
}

// Whether the two faces A, B of halfedge `h` and some face C touching a vertex
// of A or B make an angle of at least `crease_deg` (C against A or B), the
// faces visited A's vertices first, then B's.
template <class Context, class Halfedge>
bool turns_with_a_parallel_row(const Context& ctx, Halfedge h, double crease_deg)
{
  const auto& pm = ctx.mesh();
  using PolygonMesh = typename std::decay<decltype(pm)>::type;
  const auto null_face = boost::graph_traits<PolygonMesh>::null_face();
  const auto fa = face(h, pm), fb = face(opposite(h, pm), pm);
  const auto& na = ctx.face_normal(fa);
  const auto& nb = ctx.face_normal(fb);
  for(auto f : {fa, fb})
    for(auto v : CGAL::vertices_around_face(halfedge(f, pm), pm))
      for(auto c : CGAL::faces_around_target(halfedge(v, pm), pm))
        if(c != null_face && (normal_angle_deg(na, ctx.face_normal(c)) >= crease_deg ||
                              normal_angle_deg(nb, ctx.face_normal(c)) >= crease_deg))
          return true;
  return false;
}

/*
  Band candidates: edges that are no crease (`source[e]` no trim) with a
  dihedral angle of at least `min_row_deg` whose turn, together with that of
  a parallel row one face row away, reaches `crease_deg`: some face C
  touching a vertex of one of the edge's faces A, B (on a quad strip the face
  beyond the next row; on a triangle strip the face beyond the row through
  the apex of A or B) makes an angle of at least `crease_deg` with A or B.
  Of two parallel rows only the stronger is taken (`strongest_across()`).
  They become `crease` in `source` and 1 in the returned mask; the sharpness
  test decides which stay (the turn within two rows, flat beside it).
*/
template <class Context, class Graph>
std::vector<unsigned char> mark_crease_bands(const Context& ctx, const Graph& g, const std::vector<double>& dihedral,
                                             double crease_deg, double min_row_deg, std::vector<signed char>& source,
                                             signed char crease)
{
  const auto& pm = ctx.mesh();
  std::vector<unsigned char> band(g.number_of_edges(), 0);
  for(std::size_t e = 0; e < g.number_of_edges(); ++e) {
    if(g.border[e] || source[e] != no_trim || !(dihedral[e] >= min_row_deg) || dihedral[e] >= crease_deg)
      continue;
    if(turns_with_a_parallel_row(ctx, g.he[e], crease_deg) && strongest_across(pm, ctx, dihedral, e, g.he[e])) {
      source[e] = crease;
      band[e] = 1;
    }
  }
  return band;
}

/*
  Row switches: where the crease crosses a face row obliquely, the stronger
  row of the band changes from one row to the parallel one, and the kept
  edges of the two rows (`strongest_across()`) end at the two ends of a rung,
  the edge shared by the last face of one row and the first of the other. A
  rung is one edge across the crease, so it is no gap of the stair-step rules
  (it turns by 90° and does not advance along the crease). Each free end `a`
  of the candidates (`source[e] != no_trim`, one edge `ea` at `a`) whose
  neighbour `b` across a non-candidate edge `r` is another free end (edge
  `eb`) is joined through `r` when `ea` or `eb` is a band edge and `ea` and
  `eb` are sides of the two different faces of `r`: the two pieces leave the
  rung on opposite sides, as the rows of a band do. The rung becomes a band
  candidate (`crease` in `source`, 1 in `band`) and goes through the
  sharpness test with its chain. Returns the number of rungs joined.
*/
template <class Context, class Graph>
std::size_t join_row_switches(const Context& ctx, const Graph& g, std::vector<unsigned char>& band,
                              std::vector<signed char>& source, signed char crease)
{
  const auto& pm = ctx.mesh();
  std::vector<std::size_t> deg = trim_degrees(g, source);
  // The one candidate edge at a free end `v`.
  auto end_edge = [&](std::size_t v) {
    for(auto it = g.begin(v); it != g.end(v); ++it)
      if(source[it->second] != no_trim)
        return it->second;
    return Graph::npos;
  };
  // Whether edge `s` is a side of the face of halfedge `f`.
  auto side_of = [&](auto f, std::size_t s) {
    if(is_border(f, pm))
      return false;
    for(auto k : CGAL::halfedges_around_face(f, pm))
      if(ctx.index(edge(k, pm)) == s)
        return true;
    return false;
  };
  std::size_t joined = 0;
  for(std::size_t a = 0; a < g.number_of_vertices(); ++a) {
    if(deg[a] != 1)
      continue;
    const std::size_t ea = end_edge(a);
    for(auto it = g.begin(a); it != g.end(a); ++it) {
      const std::size_t b = it->first, r = it->second;
      if(source[r] != no_trim || g.border[r] || deg[b] != 1)
        continue;
      const std::size_t eb = end_edge(b);
      if(!band[ea] && !band[eb])
        continue;
      const auto h = g.he[r], o = opposite(h, pm);
      if(!((side_of(h, ea) && side_of(o, eb)) || (side_of(o, ea) && side_of(h, eb))))
        continue;
      source[r] = crease;
      band[r] = 1;
      ++deg[a];
      ++deg[b];
      ++joined;
      break;
    }
  }
  return joined;
}

/*
  Crease strips of up to three rows (doc/design_decisions.md, "Crease strips
  of up to three rows"): where a mesh spreads a crease over three or four
  rows along a stretch (QuadriFlow's beveled crease: 90 degrees over rows of
  11-34 degrees), the rows just beside its strongest two turn by more than a
  third of them and the sharpness test drops the stretch, so that the crease
  falls into pieces. From each free end of the crease edges the test kept
  (in vertex order), the shortest path of at most `max_edges` band
  candidates (`band`, crease in `candidates`, the candidates before the
  test) that the test dropped (`source[e] == no_trim`) to another free end
  is restored when every vertex inside it has a strip
  (`Sharpness_filter::strip_at()`: some band of up to three rows turns by the
  crease angle between flat flanks): the crease is judged along its length,
  and the sharp pieces on both sides carry the stretch; where the candidates
  fork around a face, the shorter way is taken. A rounding with no sharp run beside it (a 90-degree turn over four
  rows) gains nothing. `Filter` is a `crease::Sharpness_filter`. Returns the
  number of edges restored.
*/
template <class Graph, class Filter>
std::size_t restore_band_strips(const Graph& g, Filter& filter, const std::vector<unsigned char>& band,
                                const std::vector<signed char>& candidates, std::vector<signed char>& source,
                                signed char crease, std::size_t max_edges)
{
  if(max_edges == 0)
    return 0;
  const std::size_t nv = g.number_of_vertices(), npos = Graph::npos;
  std::vector<signed char> kept(source.size(), no_trim);
  for(std::size_t e = 0; e < source.size(); ++e)
    if(source[e] == crease)
      kept[e] = crease;
  std::vector<std::size_t> deg = trim_degrees(g, kept);
  auto dropped_band = [&](std::size_t e) { return band[e] && candidates[e] == crease && source[e] == no_trim; };
  std::vector<std::size_t> from(nv, npos), via(nv, npos), depth(nv, 0), visited;
  std::size_t restored = 0;
  for(std::size_t a = 0; a < nv; ++a) {
    if(deg[a] != 1)
      continue;
    // Breadth-first through dropped band candidates to the nearest other free end.
    for(std::size_t v : visited)
      from[v] = npos;
    visited.assign(1, a);
    from[a] = a;
    std::size_t b = npos;
    for(std::size_t q = 0; q < visited.size() && b == npos; ++q) {
      const std::size_t v = visited[q];
      if(depth[v] == max_edges || (v != a && deg[v] > 0)) // not through a kept crease
        continue;
      for(auto it = g.begin(v); it != g.end(v) && b == npos; ++it) {
        const std::size_t w = it->first;
        if(from[w] != npos || !dropped_band(it->second))
          continue;
        from[w] = v;
        via[w] = it->second;
        depth[w] = depth[v] + 1;
        visited.push_back(w);
        if(deg[w] == 1)
          b = w;
      }
    }
    if(b == npos)
      continue;
    std::vector<std::size_t> path(1, b), edges;
    for(std::size_t v = b; v != a; v = from[v]) {
      edges.push_back(via[v]);
      path.push_back(from[v]);
    }
    bool all = true;
    for(std::size_t k = 1; k + 1 < path.size() && all; ++k)
      all = filter.strip_at(path, false, k);
    if(!all)
      continue;
    for(std::size_t e : edges) {
      source[e] = crease;
      ++restored;
    }
    deg[a] += 1;
    deg[b] += 1;
  }
  return restored;
}

/*
  A band carries no kink of the mesh: like a soft crease (doc/design_decisions.md,
  "Soft creases need flat flanks") it must lie between flanks much flatter than
  itself, unless it links two dihedral creases. Each run of consecutive band
  edges of a crease chain (as a vertex path) whose two ends are not both on a
  dihedral crease edge of the chain or a corner (a vertex of three or more
  crease edges) is dropped when the median flank contrast of its vertices is
  below `flank_contrast`: a smooth feature (spot's horns and neck) turns
  beside the band too, while a crease that the mesh splits over two rows
  along a stretch (QuadriFlow's vase shoulder, between a wall and a cone only
  a few rows long) is carried by dihedral creases on either side of the
  stretch. `Filter` is a `crease::Sharpness_filter`. Returns the number of
  edges dropped.
*/
template <class Graph, class Filter>
std::size_t drop_curved_bands(const Graph& g, Filter& filter, const std::vector<unsigned char>& band,
                              std::vector<signed char>& source, signed char crease, double flank_contrast)
{
  if(!(flank_contrast > 0))
    return 0;
  std::vector<signed char> crease_only(source.size(), no_trim);
  for(std::size_t e = 0; e < source.size(); ++e)
    if(source[e] == crease)
      crease_only[e] = crease;
  const std::vector<std::size_t> deg = trim_degrees(g, crease_only);
  std::size_t dropped = 0;
  for(const Edge_chain& c : chain_trim_edges(g, crease_only)) {
    const std::size_t n = c.edges.size(), nv = c.vertices.size();
    // Start after a non-band edge, so that a run of a closed chain is not cut in two.
    std::size_t start = 0;
    while(start < n && band[c.edges[start]])
      ++start;
    const bool all = start == n;
    if(all || !c.closed)
      start = 0;
    for(std::size_t s = 0; s < n;) {
      if(!band[c.edges[(start + s) % n]]) {
        ++s;
        continue;
      }
      // An end of the run is carried when it is a corner or a dihedral crease edge of the
      // chain continues it (`k`: that edge's position, n or more past an open chain's end).
      auto carried = [&](std::size_t vertex, std::size_t k, bool exists) {
        return deg[vertex] >= 3 || (exists && !band[c.edges[k % n]]);
      };
      const std::size_t k0 = (start + s) % n;
      const bool first = carried(c.vertices[k0], k0 + n - 1, c.closed || k0 > 0);
      std::vector<std::size_t> run_edges, run_vertices(1, c.vertices[k0]);
      while(s < n && band[c.edges[(start + s) % n]]) {
        run_edges.push_back(c.edges[(start + s) % n]);
        run_vertices.push_back(c.vertices[(start + s + 1) % nv]);
        ++s;
      }
      const bool linked = !all && first && carried(run_vertices.back(), start + s, c.closed || start + s < n);
      const bool closed = all && c.closed;
      if(closed)
        run_vertices.pop_back();
      if(!linked && filter.median_flank_contrast(run_vertices, closed) < flank_contrast)
        for(std::size_t e : run_edges) {
          source[e] = no_trim;
          ++dropped;
        }
    }
  }
  return dropped;
}

/*
  Row notches (doc/design_decisions.md, "A row switch and back is a notch"):
  where the mesh's rows wave about a crease, the kept band row can switch to
  the parallel row and back within a few edges: the trim leaves its row
  through a rung x0-y0, runs k edges y0 ... yk along the next row and comes
  back through a rung yk-xk, around a strip of k quads whose other long side
  x0 ... xk joins the two rungs' outer ends; its two rungs make four corners
  of the regions beside it. Each such notch with k <= `max_edges` (every face
  of the strip a quad, the inner vertices y1 ... yk-1 and the rungs' inner
  ends on no other trim edge, the outer side x0 ... xk on no trim edge but at
  its ends) whose strip turns less from the surface `notch_far_rows` rows
  beyond the piece than from that beyond its outer side is replaced by the
  outer side, which takes the piece's `source` (and band) value: the strip
  goes to the region it is nearer to. Repeats until no notch is left.
  Returns the number of rungs taken out (2 per notch).
*/
// Rows looked across on each side of a notch's strip (`flatten_row_notches()`).
constexpr std::size_t notch_far_rows = 3;

template <class Context, class Graph>
std::size_t flatten_row_notches(const Context& ctx, const Graph& g, std::vector<signed char>& source,
                                std::vector<unsigned char>& band, std::size_t max_edges)
{
  if(max_edges == 0)
    return 0;
  const auto& pm = ctx.mesh();
  using halfedge_descriptor = typename boost::graph_traits<typename std::decay<decltype(pm)>::type>::halfedge_descriptor;
  auto vi = [&](halfedge_descriptor h) { return ctx.index(target(h, pm)); };
  auto ei = [&](halfedge_descriptor h) { return ctx.index(edge(h, pm)); };
  auto is_quad = [&](halfedge_descriptor h) { return !is_border(h, pm) && CGAL::is_quad(h, pm); };
  // The face `rows` quads straight on across the rows from the face of `h`,
  // leaving it through `h` (the last face reached where the rows end).
  auto across_rows = [&](halfedge_descriptor h) {
    auto f = face(h, pm);
    for(std::size_t i = 0; i < notch_far_rows && !is_border(opposite(h, pm), pm); ++i) {
      h = opposite(h, pm);
      f = face(h, pm);
      if(!is_quad(h))
        break;
      h = next(next(h, pm), pm);
    }
    return f;
  };
  // Whether the strip's faces (of the piece's halfedges `strip`) turn less
  // from the surface a few rows beyond the piece than from that beyond the
  // outer side: the normal turns over more rows than the band's two, so the
  // faces next to the strip share its tilt (QuadriFlow's beveled crease: a
  // strip tilted by 69 degrees from the cap between rows of 22 and 21).
  auto strip_belongs_across = [&](const std::vector<halfedge_descriptor>& strip) {
    double beyond_piece = 0, beyond_side = 0;
    for(halfedge_descriptor piece : strip) {
      const auto& n = ctx.face_normal(face(piece, pm));
      beyond_piece += normal_angle_deg(n, ctx.face_normal(across_rows(piece)));
      beyond_side += normal_angle_deg(n, ctx.face_normal(across_rows(next(next(piece, pm), pm))));
    }
    return beyond_piece < beyond_side;
  };
  std::size_t removed = 0;
  for(bool changed = true; changed;) {
    changed = false;
    std::vector<std::size_t> deg = trim_degrees(g, source);
    for(std::size_t r = 0; r < g.number_of_edges() && !changed; ++r) {
      if(source[r] == no_trim || g.border[r])
        continue;
      for(halfedge_descriptor h : {g.he[r], opposite(g.he[r], pm)}) {
        // h: x0 -> y0 in the strip's first face.
        if(deg[vi(h)] != 2)
          continue;
        std::vector<std::size_t> inner, outer; // the piece's and the outer side's edges
        std::vector<halfedge_descriptor> strip; // the piece's halfedges, each in its strip face
        std::size_t closing = Graph::npos;     // the second rung
        halfedge_descriptor k = h;
        while(inner.size() < max_edges && is_quad(k)) {
          const halfedge_descriptor piece = next(k, pm), across = next(piece, pm), side = next(across, pm);
          if(source[ei(piece)] == no_trim || g.border[ei(piece)] || source[ei(side)] != no_trim ||
             deg[vi(piece)] != 2)
            break;
          inner.push_back(ei(piece));
          outer.push_back(ei(side));
          strip.push_back(piece);
          if(source[ei(across)] != no_trim) { // y_i -> x_i is the second rung
            closing = g.border[ei(across)] ? Graph::npos : ei(across);
            break;
          }
          if(deg[vi(across)] != 0 || is_border(opposite(across, pm), pm))
            break; // x_i on another trim, or the strip ends at the border
          k = opposite(across, pm);
        }
        if(closing == Graph::npos || !strip_belongs_across(strip))
          continue;
        const signed char s = source[inner.front()];
        const unsigned char b = band.empty() ? 0 : band[inner.front()];
        for(std::size_t e : inner)
          source[e] = no_trim;
        source[r] = source[closing] = no_trim;
        for(std::size_t e : outer) {
          source[e] = s;
          if(!band.empty())
            band[e] = b;
        }
        if(!band.empty())
          band[r] = band[closing] = 0;
        removed += 2;
        changed = true;
        break;
      }
    }
  }
  return removed;
}

} // namespace internal
} // namespace FlowRep
} // namespace CGAL

#endif // CGAL_FLOWREP_INTERNAL_CREASE_BANDS_H
