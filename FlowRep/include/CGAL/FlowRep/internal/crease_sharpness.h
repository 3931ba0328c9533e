// SPDX-License-Identifier: GPL-3.0-or-later
// Copyright (c) 2026 The FlowRep developers.
#ifndef CGAL_FLOWREP_INTERNAL_CREASE_SHARPNESS_H
#define CGAL_FLOWREP_INTERNAL_CREASE_SHARPNESS_H

/// \file crease_sharpness.h
/// "Sharp at the mesh's resolution" (§7.1.1's "conservative settings designed
/// to capture only sharp features"; doc/design_decisions.md, "Trims at the
/// mesh's resolution"): the profile of the surface normal across a candidate
/// trim, sampled along straightest walks on the surface, and the test that
/// tells a crease (the normal turns within about two edge rows, the surface
/// beside it turns much less) from a smooth feature of high curvature.

#include <CGAL/FlowRep/Mesh_context.h>
#include <CGAL/FlowRep/internal/vector_angle.h>

#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/iterator.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <limits>
#include <vector>

namespace CGAL {
namespace FlowRep {
namespace internal {
// Own namespace: the vector helpers below would clash with those of other
// internal headers that a translation unit of the whole pipeline includes.
namespace crease {

using Vec3 = std::array<double, 3>;

inline Vec3 vsub(const Vec3& a, const Vec3& b) { return {{a[0] - b[0], a[1] - b[1], a[2] - b[2]}}; }
inline Vec3 vadd(const Vec3& a, const Vec3& b) { return {{a[0] + b[0], a[1] + b[1], a[2] + b[2]}}; }
inline Vec3 vscale(const Vec3& a, double s) { return {{a[0] * s, a[1] * s, a[2] * s}}; }
inline double vdot(const Vec3& a, const Vec3& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
inline Vec3 vcross(const Vec3& a, const Vec3& b)
{
  return {{a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]}};
}
inline double vnorm(const Vec3& a) { return std::sqrt(vdot(a, a)); }
inline Vec3 vunit(const Vec3& a)
{
  const double n = vnorm(a);
  return n > 0 ? vscale(a, 1 / n) : Vec3{{0, 0, 0}};
}
/// Angle between two vectors in degrees (0 if one is null).
inline double angle_deg(const Vec3& a, const Vec3& b) { return clamped_angle_deg(a, b, vdot); }

/// Faces in index form for walking on the surface: corners in order, unit
/// normals, and the face across each side (side i joins corners i and i+1).
struct Walk_mesh
{
  static constexpr std::size_t npos = (std::numeric_limits<std::size_t>::max)();
  std::vector<std::size_t> offsets;   // corners of face f: [offsets[f], offsets[f+1])
  std::vector<std::size_t> corner;    // vertex index of each corner
  std::vector<std::size_t> across;    // face across the side starting at each corner, or npos
  std::vector<Vec3> normal;           // by face
  std::vector<std::size_t> vf_offsets, vf_corner; // corners around each vertex (indices into `corner`)
  std::vector<std::size_t> corner_face;           // face of each corner
  // What a walk asks of the side starting at each corner, the same values it would compute
  // there (a walk crosses the same sides many times: the slivers of an oloid's creases):
  std::vector<double> side_length;  // its length
  std::vector<Vec3> axis;           // its unit direction
  std::vector<Vec3> out_of;         // unit, in the face's plane, normal to the side (either way)
  std::vector<Vec3> into;           // unit, in the plane of the face across, normal to the side, into that face
  std::vector<std::size_t> back;    // local index in the face across of its side back to this face (last such)

  std::size_t size(std::size_t f) const { return offsets[f + 1] - offsets[f]; }

  /// `ctx`: a `Mesh_context` of `pm`; `point`: the points of its vertices by index, those
  /// the walks are given.
  template <class PolygonMesh, class Context, class Points>
  static Walk_mesh build(const PolygonMesh& pm, const Context& ctx, const Points& point)
  {
    Walk_mesh w;
    const std::size_t nf = ctx.number_of_faces(), nv = ctx.number_of_vertices();
    std::vector<typename boost::graph_traits<PolygonMesh>::face_descriptor> by_index(nf);
    for(auto f : faces(pm))
      by_index[ctx.index(f)] = f;
    w.offsets.assign(nf + 1, 0);
    w.normal.resize(nf);
    w.corner.reserve(4 * nf);
    w.across.reserve(4 * nf);
    w.corner_face.reserve(4 * nf);
    for(std::size_t i = 0; i < nf; ++i) {
      const auto f = by_index[i];
      for(auto h : CGAL::halfedges_around_face(halfedge(f, pm), pm)) {
        w.corner.push_back(ctx.index(source(h, pm)));
        const auto g = face(opposite(h, pm), pm);
        w.across.push_back(g == boost::graph_traits<PolygonMesh>::null_face() ? npos : ctx.index(g));
        w.corner_face.push_back(i);
      }
      w.offsets[i + 1] = w.corner.size();
      const auto& n = ctx.face_normal(f);
      w.normal[i] = {{CGAL::to_double(n.x()), CGAL::to_double(n.y()), CGAL::to_double(n.z())}};
    }
    w.vf_offsets.assign(nv + 1, 0);
    for(std::size_t c : w.corner)
      ++w.vf_offsets[c + 1];
    for(std::size_t v = 0; v < nv; ++v)
      w.vf_offsets[v + 1] += w.vf_offsets[v];
    w.vf_corner.resize(w.corner.size());
    std::vector<std::size_t> fill(w.vf_offsets.begin(), w.vf_offsets.end() - 1);
    for(std::size_t k = 0; k < w.corner.size(); ++k)
      w.vf_corner[fill[w.corner[k]]++] = k;
    w.side_geometry(point);
    return w;
  }

private:
  template <class Points>
  void side_geometry(const Points& point)
  {
    const std::size_t nc = corner.size();
    side_length.resize(nc);
    axis.resize(nc);
    out_of.resize(nc);
    into.assign(nc, Vec3{{0, 0, 0}});
    back.assign(nc, npos);
    for(std::size_t f = 0; f + 1 < offsets.size(); ++f) {
      const std::size_t b = offsets[f], n = size(f);
      for(std::size_t i = 0; i < n; ++i) {
        const std::size_t c = b + i, ia = corner[c], ib = corner[b + (i + 1) % n];
        const Vec3 d = vsub(point[ib], point[ia]);
        side_length[c] = vnorm(d);
        axis[c] = vunit(d);
        out_of[c] = vunit(vcross(normal[f], axis[c]));
        const std::size_t g = across[c];
        if(g == npos)
          continue;
        const std::size_t nb = offsets[g], nsz = size(g);
        Vec3 in = vunit(vcross(normal[g], axis[c]));
        Vec3 centre{{0, 0, 0}};
        for(std::size_t j = 0; j < nsz; ++j)
          centre = vadd(centre, point[corner[nb + j]]);
        centre = vscale(centre, 1.0 / double(nsz));
        if(vdot(in, vsub(centre, point[ia])) < 0)
          in = vscale(in, -1);
        into[c] = in;
        for(std::size_t j = 0; j < nsz; ++j)
          if(across[nb + j] == f)
            back[c] = j;
      }
    }
  }
};

/// The surface normal integrated over bins of arc length along a walk on the
/// surface: bin k covers [k, k+1) x the bin width.
template <std::size_t Bins>
struct Walk_profile
{
  std::array<Vec3, Bins> normal{};   // sum of length x face normal
  std::array<bool, Bins> valid{};    // the walk reached the end of the bin
  bool border = false;               // the walk ended at the border of the mesh (else: it failed, or went all the way)
};

// Where a walk goes on from vertex `v` in `direction`: into the face whose
// corner sector holds the direction (projected on the face's plane), or, when
// the direction runs along an edge (no sector holds it strictly, as on a grid
// line, whose two faces lean apart), along that edge to its other end.
struct Walk_step
{
  std::size_t face = Walk_mesh::npos; // the face ahead, or
  std::size_t to = Walk_mesh::npos;   // the other end of the edge ahead
  Vec3 dir{};                         // the direction in that face / along that edge
  Vec3 normal{};                      // along an edge: the mean normal of its faces
};

template <class Points>
Walk_step step_from_vertex(const Walk_mesh& wm, const Points& point, std::size_t v, const Vec3& direction)
{
  Walk_step st;
  double best = -std::numeric_limits<double>::max(), best_edge = -2;
  for(std::size_t k = wm.vf_offsets[v]; k < wm.vf_offsets[v + 1]; ++k) {
    const std::size_t c = wm.vf_corner[k], f = wm.corner_face[c], b = wm.offsets[f], n = wm.size(f);
    const std::size_t i = c - b;
    const Vec3& nf = wm.normal[f];
    if(vdot(nf, nf) == 0)
      continue;
    const std::size_t next = wm.corner[b + (i + 1) % n];
    const Vec3 e1 = vunit(vsub(point[next], point[v]));                         // to the next corner
    const Vec3 e2 = vunit(vsub(point[wm.corner[b + (i + n - 1) % n]], point[v])); // to the previous one
    const Vec3 d = vunit(vsub(direction, vscale(nf, vdot(direction, nf))));
    // Inside the sector (counter-clockwise from e1 to e2 about nf): both signed sines > 0.
    const double score = (std::min)(vdot(vcross(e1, d), nf), vdot(vcross(d, e2), nf));
    if(score > best) {
      best = score;
      st.face = f;
      st.dir = d;
    }
    const double along = vdot(e1, d); // the edge to the next corner, against the direction in this face
    if(along > best_edge) {
      best_edge = along;
      st.to = next;
      const std::size_t g = wm.across[c];
      st.normal = (g != Walk_mesh::npos) ? vunit(vadd(nf, wm.normal[g])) : nf;
    }
    const std::size_t prev = wm.corner[b + (i + n - 1) % n];
    const double back = vdot(e2, d);
    if(back > best_edge) {
      best_edge = back;
      st.to = prev;
      const std::size_t g = wm.across[b + (i + n - 1) % n];
      st.normal = (g != Walk_mesh::npos) ? vunit(vadd(nf, wm.normal[g])) : nf;
    }
  }
  const double cos_edge = 0.9998; // within about 1 degree of an edge: along it
  if(st.to != Walk_mesh::npos && (best_edge >= cos_edge || (best <= 1e-3 && best_edge >= 0.94))) {
    st.face = Walk_mesh::npos;
    st.dir = vunit(vsub(point[st.to], point[v]));
  } else {
    st.to = Walk_mesh::npos;
  }
  return st;
}

/// The surface normal integrated over bins of arc length along a straightest
/// walk (a polyline that unfolds every face it crosses and goes straight on
/// through the vertices it meets), from vertex `v` in a tangent direction.
/// The walk stops once it has filled the first `reach` bins (at most `Bins`):
/// those bins, and `border` whenever one of them is left invalid, are the
/// full walk's bit for bit (the same steps up to there); a later bin is then
/// valid only if complete.
template <std::size_t Bins, class Points>
Walk_profile<Bins> walk_normals(const Walk_mesh& wm, const Points& point, std::size_t v, const Vec3& direction,
                                double bin_width, std::size_t reach = Bins)
{
  Walk_profile<Bins> out;
  const double total = bin_width * double(Bins);
  const double stop = bin_width * double((std::min)(reach, Bins));
  double walked = 0;
  // Adds `normal` over the arc length [walked, walked + length).
  auto integrate = [&](const Vec3& normal, double length) {
    const double s0 = walked, s1 = (std::min)(walked + length, total);
    for(std::size_t k = std::size_t(s0 / bin_width); k < Bins && double(k) * bin_width < s1; ++k) {
      const double lo = (std::max)(s0, double(k) * bin_width), hi = (std::min)(s1, double(k + 1) * bin_width);
      if(hi > lo)
        out.normal[k] = vadd(out.normal[k], vscale(normal, hi - lo));
      if(s1 >= double(k + 1) * bin_width * (1 - 1e-12))
        out.valid[k] = true;
    }
    walked += length;
  };
  Vec3 dir = direction, x = point[v];
  std::size_t at_vertex = v;           // the walk is at a vertex (npos: on a side)
  std::size_t face = Walk_mesh::npos;
  std::size_t entry = Walk_mesh::npos; // local index of the side entered by
  for(int step = 0; step < 256 && walked < stop; ++step) {
    if(at_vertex != Walk_mesh::npos) {
      const Walk_step st = step_from_vertex(wm, point, at_vertex, dir);
      if(st.to != Walk_mesh::npos) { // along an edge
        integrate(st.normal, vnorm(vsub(point[st.to], point[at_vertex])));
        dir = st.dir;
        at_vertex = st.to;
        x = point[at_vertex];
        continue;
      }
      if(st.face == Walk_mesh::npos || st.face == face) {
        out.border = wm.vf_offsets[at_vertex + 1] > wm.vf_offsets[at_vertex] && st.face == face;
        break; // nothing ahead (the border)
      }
      face = st.face;
      dir = st.dir;
      entry = Walk_mesh::npos;
    }
    const std::size_t b = wm.offsets[face], n = wm.size(face);
    const Vec3& nf = wm.normal[face];
    const Vec3 side = vunit(vcross(nf, dir)); // the ray is the line side . (p - x) = 0
    double lambda = std::numeric_limits<double>::max();
    std::size_t exit = Walk_mesh::npos, exit_vertex = Walk_mesh::npos;
    Vec3 y{};
    for(std::size_t i = 0; i < n; ++i) {
      if(i == entry)
        continue;
      const std::size_t ia = wm.corner[b + i], ib = wm.corner[b + (i + 1) % n];
      if(ia == at_vertex || ib == at_vertex)
        continue;
      const Vec3& pa = point[ia];
      const Vec3& pb = point[ib];
      const double tol = 1e-6 * wm.side_length[b + i];
      const double wa = vdot(side, vsub(pa, x)), wb = vdot(side, vsub(pb, x));
      std::size_t hit_vertex = Walk_mesh::npos;
      Vec3 p;
      if(std::abs(wa) <= tol) { // through a corner
        hit_vertex = ia;
        p = pa;
      } else if(std::abs(wb) <= tol) {
        hit_vertex = ib;
        p = pb;
      } else if((wa > 0) != (wb > 0)) {
        p = vadd(pa, vscale(vsub(pb, pa), wa / (wa - wb)));
      } else {
        continue;
      }
      const double l = vdot(dir, vsub(p, x));
      if(l > 1e-12 * bin_width && l < lambda) {
        lambda = l;
        exit = i;
        exit_vertex = hit_vertex;
        y = p;
      }
    }
    if(exit == Walk_mesh::npos)
      break; // the ray leaves no side (a folded face): stop here
    integrate(nf, lambda);
    x = y;
    if(exit_vertex != Walk_mesh::npos) { // on through the vertex
      at_vertex = exit_vertex;
      continue;
    }
    const std::size_t next = wm.across[b + exit];
    if(next == Walk_mesh::npos) {
      out.border = true;
      break;
    }
    if(vdot(wm.normal[next], wm.normal[next]) == 0)
      break; // a degenerate face: the walk fails
    // Unfold: keep the angle with the crossed side, rotate into the next face.
    const std::size_t c = b + exit;
    const Vec3& axis = wm.axis[c];
    Vec3 out_of = wm.out_of[c]; // in the old face's plane, across the side
    if(vdot(out_of, dir) < 0)
      out_of = vscale(out_of, -1);
    const Vec3& into = wm.into[c]; // in the new face's plane, away from the side
    dir = vunit(vadd(vscale(axis, vdot(dir, axis)), vscale(into, vdot(dir, out_of))));
    entry = wm.back[c];
    face = next;
    at_vertex = Walk_mesh::npos;
  }
  return out;
}

/// Thresholds of the sharpness test.
struct Sharpness_parameters
{
  double crease_angle_deg = default_crease_angle_deg; // the normal turns at least this much across the band
  double contrast = 3;          // band turn per edge row over the largest turn beside the band
  double bin_width = 1;         // the sampling step across the curve, in local edge lengths
  double min_row_width = 0;     // ... but never narrower than this (a length)
  // Soft creases (crest lines): the median, along a run, of the band's turn over the largest
  // turn across a flank on either side (`flank_rows` rows, from `flank_gap` rows past the
  // band) must reach this (0: no such test).
  double flank_contrast = 0;
};

// The flanks whose turn the flank contrast compares with the band's: strips as wide as the
// widest band (three rows), from two rows past the band's edge (beyond a two-row bevel of
// which the band may hold only one kink, and beyond the rounding of its shoulders).
constexpr std::size_t flank_rows = 3;
constexpr std::size_t flank_gap = 2;
// The bins per side that the band test reads: the widest band (three turns) reaches two
// bins past the curve on one side, and the turn beside it one more.
constexpr std::size_t band_reach = 4;

/// What the test saw at one vertex of a candidate curve.
struct Sharpness
{
  bool sharp = false;
  double turn = 0;     // the turn of the normal across the best band, degrees
  double contrast = 0; // its turn per row over the largest turn beside it (inf when flat beside)
  double flank = 0;    // its turn over the largest turn across a flank on either side (inf when flat)
  // With the flanks read: some band of the test turns by at least the crease angle between flanks
  // flat by `flank_contrast`, however much the rows just beside it turn (a strip of up to three rows).
  bool strip = false;
};

/*
  The cross-section at vertex `v` of a candidate curve with tangent `t`:
  straightest walks in the two directions normal to the curve sample the
  surface normal in 8 bins of one edge length on each side (L8 ... L1 | R1 ...
  R8). delta[i] is the turn between neighbouring bins (delta[7]: across the
  curve). A band of w = 1, 2 or 3 consecutive turns containing the middle one
  (at most two face rows) is sharp when the normal turns across it by at least
  the crease angle and its turn per row is at least `contrast` times the
  largest turn just beside it: a crease or a two-row bevel has flat neighbours,
  a rounding over four rows or a smooth ear keeps turning beside any band, and
  so does a protrusion thinner than a few rows (its other side is the next
  turn). For the best band, `flank` compares its turn with the turn across
  `flank_rows` bins on either side, from `flank_gap` bins past the band (up
  to the border or the last bin a walk reached): the surface beyond a
  designed bevel is much flatter than the bevel, the surface beside a smooth
  feature (spot's neck) is not. `strip`: some band (not only the best) turns
  by at least the crease angle with a flank contrast of at least
  `flank_contrast`, whatever the rows just beside it turn: the flanks start
  two rows past the band, so a crease that the mesh spreads over up to three
  rows, its shoulder rows turning by more than a third of its middle's, is a strip
  (doc/design_decisions.md, "Crease strips of up to three rows"). Without
  `with_flank` the walks stop at the `band_reach` bins the band test reads
  (the same `sharp`, `turn` and `contrast`, about half the steps), `flank`
  is left 0 and `strip` false.
*/
template <class Points>
Sharpness cross_section_sharpness(const Walk_mesh& wm, const Points& point, std::size_t v, const Vec3& n,
                                  const Vec3& t, double h, const Sharpness_parameters& p, bool with_flank = true)
{
  Sharpness s;
  const Vec3 b = vunit(vcross(n, t));
  if(vdot(b, b) == 0 || !(h > 0))
    return s;
  const double row = (std::max)(p.bin_width * h, p.min_row_width);
  constexpr std::size_t P = 8, N = 2 * P; // bins per side, in all
  const std::size_t reach = with_flank ? P : band_reach;
  const Walk_profile<P> right = walk_normals<P>(wm, point, v, b, row, reach);
  const Walk_profile<P> left = walk_normals<P>(wm, point, v, vscale(b, -1), row, reach);
  std::array<Vec3, N> bin;
  std::array<bool, N> ok;
  for(std::size_t k = 0; k < P; ++k) {
    bin[P - 1 - k] = left.normal[k];
    ok[P - 1 - k] = left.valid[k];
    bin[P + k] = right.normal[k];
    ok[P + k] = right.valid[k];
  }
  // Past the border of the mesh nothing turns; a walk that failed (a folded or
  // degenerate face) leaves its bins unknown, and no band may rest on them.
  std::array<bool, N> known;
  for(std::size_t k = 0; k < P; ++k) {
    known[P - 1 - k] = ok[P - 1 - k] || left.border;
    known[P + k] = ok[P + k] || right.border;
  }
  std::array<double, N - 1> delta;
  for(std::size_t i = 0; i + 1 < N; ++i)
    delta[i] = (ok[i] && ok[i + 1]) ? angle_deg(bin[i], bin[i + 1]) : 0.0;
  // The turn across the flank that starts `flank_gap` bins past bin `edge` in direction
  // `step` and spans up to `flank_rows` bins (to the last bin the walk reached; none: 0).
  auto flank_turn = [&](std::size_t edge, long step) {
    const long from = long(edge) + step * long(flank_gap);
    if(from < 0 || from >= long(N) || !ok[std::size_t(from)])
      return 0.0;
    for(std::size_t r = flank_rows; r > 0; --r) {
      const long k = from + step * long(r);
      if(k >= 0 && k < long(N) && ok[std::size_t(k)])
        return angle_deg(bin[std::size_t(from)], bin[std::size_t(k)]);
    }
    return 0.0;
  };
  double best = -1;
  std::size_t best_i = 0, best_j = 0;
  // The turn of a band over the largest turn across its flanks (inf when flat).
  auto flank_contrast = [&](double turn, std::size_t i, std::size_t j) {
    const double flank = (std::max)(flank_turn(i, -1), flank_turn(j + 1, 1));
    return flank > 0 ? turn / flank : std::numeric_limits<double>::infinity();
  };
  for(std::size_t w = 1; w <= 3; ++w)
    for(std::size_t i = P - w; i <= P - 1; ++i) { // band of turns [i, i + w - 1] containing P - 1
      const std::size_t j = i + w - 1;
      if(!ok[i] || !ok[j + 1] || !known[i - 1] || !known[j + 2])
        continue;
      const double turn = angle_deg(bin[i], bin[j + 1]);
      if(with_flank && p.flank_contrast > 0 && !s.strip && turn >= p.crease_angle_deg)
        s.strip = flank_contrast(turn, i, j) >= p.flank_contrast;
      // Every turn beside the band counts, however large: a thin protrusion (spot's tail)
      // turns as much beside its crest as across it. (A box of one face per side needs no
      // exception: its vertices are corners, see Sharpness_filter::sharp_runs().)
      const double beside = (std::max)(delta[i - 1], delta[j + 1]);
      const double per_row = turn / double(w);
      const double c = beside > 0 ? per_row / beside : std::numeric_limits<double>::infinity();
      const double score = (std::min)(turn / p.crease_angle_deg, c / p.contrast);
      if(score > best) {
        best = score;
        best_i = i;
        best_j = j;
        s.turn = turn;
        s.contrast = c;
      }
    }
  if(best >= 0 && with_flank)
    s.flank = flank_contrast(s.turn, best_i, best_j);
  s.sharp = best >= 1;
  return s;
}

/// The sharpness test along vertex paths of a mesh `Edge_graph`: per vertex,
/// the cross-section of `cross_section_sharpness()` with the path's tangent
/// over two edges either way and the mean length of its path edges there as
/// the row width; an edge is sharp when both its ends are, and runs of at most
/// `max_gap` unsharp edges between sharp ones are bridged (a crease is judged
/// along its length, not edge by edge). So are such runs at an end of an open
/// path that lies on the mesh border: a trim ends at a boundary, and there the
/// cross-section has only one side to measure.
template <class Graph>
class Sharpness_filter
{
public:
  Sharpness_filter(const Graph& g, const Walk_mesh& wm, const std::vector<Vec3>& vertex_normal,
                   const Sharpness_parameters& p, std::size_t max_gap)
      : m_g(g), m_wm(wm), m_normal(vertex_normal), m_p(p), m_max_gap(max_gap)
  {}

  /// The vertex path `path` (consecutive vertices joined by edges; closed when
  /// `closed`, without repeating its first vertex) cut into its sharp runs
  /// (a vertex flagged in `corner`, where candidates meet and no cross-section
  /// is defined, passes: its edges are judged by their other ends):
  /// vertex paths of at least one edge. A closed path that is sharp all round
  /// comes back whole, its first vertex repeated at the end. With `soft` (a
  /// crest line: the turn is spread over rows, no edge is a kink) a run is
  /// kept only when the median flank contrast of its vertices (corners
  /// aside) reaches `flank_contrast`: the crease is judged along its length.
  std::vector<std::vector<std::size_t>> sharp_runs(const std::vector<std::size_t>& path, bool closed,
                                                   const std::vector<unsigned char>* corner = nullptr,
                                                   bool soft = false)
  {
    std::vector<std::vector<std::size_t>> runs;
    const std::size_t nvx = path.size();
    const std::size_t ne = closed ? nvx : (nvx == 0 ? 0 : nvx - 1);
    if(ne == 0)
      return runs;
    std::vector<unsigned char> vsharp(nvx, 0), is_corner(nvx, 0);
    std::vector<double> flank(nvx, 0);
    const bool with_flank = soft && m_p.flank_contrast > 0; // only then is the flank read
    for(std::size_t i = 0; i < nvx; ++i) {
      is_corner[i] = (corner != nullptr && (*corner)[path[i]]) ? 1 : 0;
      vsharp[i] = (is_corner[i] || vertex_is_sharp(path, closed, i, flank[i], with_flank)) ? 1 : 0;
    }
    std::vector<unsigned char> keep(ne, 0);
    for(std::size_t k = 0; k < ne; ++k)
      keep[k] = vsharp[k] && vsharp[(k + 1) % nvx];
    bridge_gaps(keep, closed);
    if(!closed) {
      bridge_end_at_border(keep, path.front(), false);
      bridge_end_at_border(keep, path.back(), true);
    }
    // Runs as positions along the path.
    std::vector<std::vector<std::size_t>> at;
    if(std::all_of(keep.begin(), keep.end(), [](unsigned char c) { return c != 0; })) {
      at.emplace_back();
      for(std::size_t i = 0; i < nvx; ++i)
        at.back().push_back(i);
      if(closed)
        at.back().push_back(0);
    } else {
      // Start after an unkept edge so that a run of a closed path is not cut in two.
      std::size_t start = 0;
      if(closed)
        while(keep[start])
          ++start;
      std::vector<std::size_t> run;
      for(std::size_t s = 0; s < ne; ++s) {
        const std::size_t k = (start + s) % ne;
        if(keep[k]) {
          if(run.empty())
            run.push_back(k);
          run.push_back((k + 1) % nvx);
        } else if(!run.empty()) {
          at.push_back(std::move(run));
          run.clear();
        }
      }
      if(!run.empty())
        at.push_back(std::move(run));
    }
    for(const std::vector<std::size_t>& r : at) {
      if(with_flank && median_flank(r, is_corner, flank) < m_p.flank_contrast)
        continue;
      runs.emplace_back();
      for(std::size_t i : r)
        runs.back().push_back(path[i]);
    }
    return runs;
  }

  /// The median over the vertices of the vertex path `path` of their flank
  /// contrast (see `Sharpness::flank`): whether the surface beside a candidate
  /// is much flatter than the band across it, judged along its length.
  double median_flank_contrast(const std::vector<std::size_t>& path, bool closed)
  {
    std::vector<double> flank(path.size(), 0);
    for(std::size_t i = 0; i < path.size(); ++i)
      vertex_is_sharp(path, closed, i, flank[i], true);
    std::vector<std::size_t> all(path.size());
    for(std::size_t i = 0; i < path.size(); ++i)
      all[i] = i;
    return median_flank(all, std::vector<unsigned char>(path.size(), 0), flank);
  }

  /// Whether vertex `i` of the vertex path `path` (see `sharp_runs()`) has
  /// a strip (`Sharpness::strip`; false when `flank_contrast` is 0).
  bool strip_at(const std::vector<std::size_t>& path, bool closed, std::size_t i)
  {
    double flank = 0;
    bool strip = false;
    if(m_p.flank_contrast > 0)
      vertex_is_sharp(path, closed, i, flank, true, &strip);
    return strip;
  }

  std::size_t vertices_tested() const { return m_tested; }

private:
  // The median flank contrast over the positions `run` of a path (a closed
  // run repeats its first position; corners have no cross-section).
  static double median_flank(const std::vector<std::size_t>& run, const std::vector<unsigned char>& is_corner,
                             const std::vector<double>& flank)
  {
    std::vector<double> f;
    for(std::size_t k = 0; k < run.size(); ++k)
      if(!is_corner[run[k]] && (k == 0 || run[k] != run.front()))
        f.push_back(flank[run[k]]);
    if(f.empty())
      return std::numeric_limits<double>::infinity();
    std::nth_element(f.begin(), f.begin() + std::ptrdiff_t(f.size() / 2), f.end());
    return f[f.size() / 2];
  }

  // Whether vertex `i` of `path` is sharp; `flank` receives its flank contrast (with
  // `with_flank`, else 0), `strip` (when not null) whether it has a strip.
  bool vertex_is_sharp(const std::vector<std::size_t>& path, bool closed, std::size_t i, double& flank,
                       bool with_flank, bool* strip = nullptr)
  {
    const std::size_t n = path.size();
    auto at = [&](long k) {
      if(closed)
        return path[std::size_t(((k % long(n)) + long(n)) % long(n))];
      return path[std::size_t((std::max)(0L, (std::min)(long(n) - 1, k)))];
    };
    const std::size_t v = path[i];
    const Vec3& nv = m_normal[v];
    Vec3 t = vsub(m_g.point[at(long(i) + 2)], m_g.point[at(long(i) - 2)]);
    t = vunit(vsub(t, vscale(nv, vdot(t, nv))));
    // A row is as wide as the candidate's own edges here: the mesh resolves the
    // surface at that spacing (a mesh of long rulings has short edges along
    // its creases, and its faces are planar across them).
    double h = 0;
    std::size_t count = 0;
    for(long k : {long(i) - 1, long(i) + 1})
      if(closed || (k >= 0 && k < long(n))) {
        h += std::sqrt(m_g.squared_distance(v, at(k)));
        ++count;
      }
    ++m_tested;
    if(count == 0 || !(h > 0))
      return false;
    const Sharpness sh = cross_section_sharpness(m_wm, m_g.point, v, nv, t, h / double(count), m_p, with_flank);
    flank = sh.flank;
    if(strip != nullptr)
      *strip = sh.strip;
    return sh.sharp;
  }

  void bridge_gaps(std::vector<unsigned char>& keep, bool closed) const
  {
    const std::size_t ne = keep.size();
    std::vector<unsigned char> out = keep;
    for(std::size_t k = 0; k < ne; ++k) {
      if(!keep[k] || (!closed && k + 1 == ne) || keep[(k + 1) % ne])
        continue;
      // keep[k] and an unkept run after it: bridge it when short and followed by a kept edge.
      std::size_t len = 0;
      while(len < ne && !keep[(k + 1 + len) % ne] && (closed || k + 1 + len < ne))
        ++len;
      const std::size_t after = k + 1 + len;
      if(len <= m_max_gap && (closed ? len < ne : after < ne))
        for(std::size_t j = 1; j <= len; ++j)
          out[(k + j) % ne] = 1;
    }
    keep.swap(out);
  }

  // An unkept run of at most `max_gap` edges at one end of an open path whose
  // end vertex `v` is on the border, after a kept edge: kept.
  void bridge_end_at_border(std::vector<unsigned char>& keep, std::size_t v, bool at_back) const
  {
    const std::size_t ne = keep.size();
    if(!on_border(v))
      return;
    std::size_t len = 0;
    while(len < ne && !keep[at_back ? ne - 1 - len : len])
      ++len;
    if(len == 0 || len == ne || len > m_max_gap)
      return;
    for(std::size_t j = 0; j < len; ++j)
      keep[at_back ? ne - 1 - j : j] = 1;
  }

  bool on_border(std::size_t v) const
  {
    for(auto it = m_g.begin(v); it != m_g.end(v); ++it)
      if(m_g.border[it->second])
        return true;
    return false;
  }

  const Graph& m_g;
  const Walk_mesh& m_wm;
  const std::vector<Vec3>& m_normal;
  Sharpness_parameters m_p;
  std::size_t m_max_gap;
  std::size_t m_tested = 0;
};

} // namespace crease
} // namespace internal
} // namespace FlowRep
} // namespace CGAL

#endif // CGAL_FLOWREP_INTERNAL_CREASE_SHARPNESS_H
