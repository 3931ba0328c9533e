// SPDX-License-Identifier: GPL-3.0-or-later
// Copyright (c) 2026 The FlowRep developers.
#ifndef CGAL_FLOWREP_INTERNAL_DESCRIPTIVENESS_IMPL_H
#define CGAL_FLOWREP_INTERNAL_DESCRIPTIVENESS_IMPL_H

/// \file descriptiveness_impl.h
/// The cycle-descriptiveness engine behind `descriptiveness.h` (§5.1,
/// doc/design_decisions.md, "Network model and measures"). Not part of the
/// public API.

#include <CGAL/FlowRep/Curve_network.h>
#include <CGAL/FlowRep/internal/network_geometry.h>
#include <CGAL/FlowRep/internal/region_view.h>

#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/iterator.h>

#include <algorithm>
#include <array>
#include <cstddef>
#include <cstdint>
#include <cmath>
#include <utility>
#include <vector>

namespace CGAL {
namespace FlowRep {
namespace internal {

/// `true` if the unordered pairs {a1, b1} and {a2, b2} of neighbours of `v`
/// interleave in the cyclic order of the edges around `v`
/// (doc/design_decisions.md, "Network model and measures").
template <class PolygonMesh, class Vertex>
bool interleave_around(const PolygonMesh& pm, Vertex v, Vertex a1, Vertex b1, Vertex a2, Vertex b2)
{
  int pa1 = -1, pb1 = -1, pa2 = -1, pb2 = -1, k = 0;
  for(auto h : CGAL::halfedges_around_target(v, pm)) {
    const Vertex u = source(h, pm);
    if(u == a1) pa1 = k;
    if(u == b1) pb1 = k;
    if(u == a2) pa2 = k;
    if(u == b2) pb2 = k;
    ++k;
  }
  if(pa1 < 0 || pb1 < 0 || pa2 < 0 || pb2 < 0)
    return false;
  if(pa1 == pa2 || pa1 == pb2 || pb1 == pa2 || pb1 == pb2 || pa1 == pb1 || pa2 == pb2)
    return false;
  const int lo = (std::min)(pa1, pb1), hi = (std::max)(pa1, pb1);
  const bool in_a = pa2 > lo && pa2 < hi;
  const bool in_b = pb2 > lo && pb2 < hi;
  return in_a != in_b;
}

/// The flowline f of the restricted variant (§5.2.2): which vertices it passes and how.
template <class PolygonMesh>
class Crossing_test
{
  using vertex_descriptor = typename boost::graph_traits<PolygonMesh>::vertex_descriptor;

public:
  template <class Context>
  Crossing_test(const Context& ctx, const std::vector<vertex_descriptor>& path, bool closed)
      : m_pm(ctx.mesh()), m_path(path), m_closed(closed)
  {
    // (vertex index, position), sorted: one allocation instead of a hash map of vectors
    m_pos.reserve(path.size());
    for(std::size_t i = 0; i < path.size(); ++i) {
      const std::size_t vi = ctx.index(path[i]);
      m_pos.emplace_back(vi, i);
      m_filter[(vi / 64) % filter_words] |= std::uint64_t(1) << (vi % 64);
    }
    std::sort(m_pos.begin(), m_pos.end());
  }

  /*
    `true` if a curve passing through `v` from `a` to `b` crosses f at `v`: f
    passes through `v` too (as an interior vertex, or any vertex when closed)
    and the two pairs of edges interleave around `v`.
  */
  template <class Context>
  bool crosses_at(const Context& ctx, vertex_descriptor v, vertex_descriptor a, vertex_descriptor b) const
  {
    const std::size_t vi = ctx.index(v);
    if((m_filter[(vi / 64) % filter_words] & (std::uint64_t(1) << (vi % 64))) == 0)
      return false; // f does not pass through v
    auto it = std::lower_bound(m_pos.begin(), m_pos.end(), std::make_pair(vi, std::size_t(0)));
    const std::size_t n = m_path.size();
    for(; it != m_pos.end() && it->first == vi; ++it) {
      const std::size_t i = it->second;
      if(!m_closed && (i == 0 || i + 1 == n))
        continue;
      const vertex_descriptor fa = m_path[i == 0 ? n - 1 : i - 1];
      const vertex_descriptor fb = m_path[i + 1 == n ? 0 : i + 1];
      if(interleave_around(m_pm, v, fa, fb, a, b))
        return true;
    }
    return false;
  }

  /// The vertices of f, in order.
  const std::vector<vertex_descriptor>& path() const { return m_path; }
  /// `true` if f is a closed loop.
  bool closed() const { return m_closed; }

private:
  const PolygonMesh& m_pm;
  std::vector<vertex_descriptor> m_path;
  bool m_closed;
  std::vector<std::pair<std::size_t, std::size_t>> m_pos; // (vertex index, position in m_path), sorted
  static constexpr std::size_t filter_words = 64;
  std::array<std::uint64_t, filter_words> m_filter{}; // bit (vertex index mod 4096) set for the vertices of f
};

/// Calls `fn(n, f)` with the normal `n` of every face `f` around `v` for which `keep(f)` holds.
template <class Context, class Vertex, class Keep, class Fn>
void for_each_face_normal(const Context& ctx, Vertex v, const Keep& keep, const Fn& fn)
{
  const auto& pm = ctx.mesh();
  for(auto h : CGAL::halfedges_around_target(v, pm)) {
    if(CGAL::is_border(h, pm))
      continue;
    const auto f = face(h, pm);
    if(keep(f))
      fn(Vec3::from(ctx.face_normal(f)), f);
  }
}

/// Mean of the normals of the faces around `v` for which `keep(f)` holds, normalized.
template <class Context, class Vertex, class Keep>
Vec3 mean_face_normal(const Context& ctx, Vertex v, bool area_weighted, const Keep& keep)
{
  Vec3 s;
  for_each_face_normal(ctx, v, keep, [&](const Vec3& n, auto f) {
    s += area_weighted ? n * CGAL::to_double(ctx.face_area(f)) : n;
  });
  return s.normalized();
}

/// Mean of the normals of the faces around `v` that `view` contains (§5.1: "that belong to the region").
/// The definition; the engine reads the same bits from `Flowline_probes::region_vertex_normal()`,
/// which walks stored stars instead of a circulator (the dominance test compares the two).
template <class Context, class View, class Vertex>
Vec3 region_vertex_normal(const Context& ctx, const View& view, Vertex v, bool area_weighted)
{
  return mean_face_normal(ctx, v, area_weighted, [&view](auto f) { return view.contains(f); });
}

/*
  The normal at the end `b` of a probe run whose first interior vertex is `u`
  (Eq. 5.1's n_i^1, n_i^2: "the normals at the cycle intersections"): the mean
  of the normals of the faces around `b` that lie on the run's side, those
  reached from the edge (b, u) without crossing a network edge of the view or
  the mesh border (doc/design_decisions.md, "The run's side of a slit"). Where
  a slit (a dangling trim, a curve that does not split the region) passes
  through `b`, the cycle passes `b` on both of its sides, and the run meets it
  on one. Where `b` has fewer than two such edges (the tip of a slit) the
  region surrounds `b`, and the result is `region_vertex_normal()`'s (`whole`:
  a callable giving it, the probes' stored one in the engine). Where the region
  meets `b` in one sector only (the cycle passes `b` once) the faces are all
  its faces around `b`, added in the same order: the same bits again.
*/
template <class Context, class View, class Vertex, class Whole>
Vec3 run_end_normal(const Context& ctx, const View& view, Vertex b, Vertex u, bool area_weighted, const Whole& whole)
{
  const auto& pm = ctx.mesh();
  using halfedge_descriptor = typename Context::halfedge_descriptor;
  // The star of b in circulator order: face k lies between edges k and k + 1.
  static thread_local std::vector<halfedge_descriptor> star;
  static thread_local std::vector<char> cut, keep;
  star.clear();
  cut.clear();
  std::size_t k0 = std::size_t(-1), sectors = 0;
  for(halfedge_descriptor h : CGAL::halfedges_around_target(b, pm)) {
    if(source(h, pm) == u)
      k0 = star.size();
    star.push_back(h);
    cut.push_back(view.is_cut(edge(h, pm)) || CGAL::is_border_edge(h, pm) ? 1 : 0);
    sectors += cut.back();
  }
  const std::size_t d = star.size();
  if(k0 == std::size_t(-1) || sectors < 2)
    return whole(); // the region surrounds b: all its faces there
  keep.assign(d, 0);
  for(std::size_t k = k0;; k = (k + 1) % d) { // forward from edge k0 to the next cut
    keep[k] = 1;
    if(cut[(k + 1) % d] || (k + 1) % d == k0)
      break;
  }
  for(std::size_t k = (k0 + d - 1) % d; !cut[(k + 1) % d] && !keep[k]; k = (k + d - 1) % d)
    keep[k] = 1; // backward from edge k0 to the previous cut
  Vec3 s;
  for(std::size_t k = 0; k < d; ++k) {
    if(!keep[k] || CGAL::is_border(star[k], pm))
      continue;
    const auto f = face(star[k], pm);
    if(view.contains(f)) {
      const Vec3 n = Vec3::from(ctx.face_normal(f));
      s += area_weighted ? n * CGAL::to_double(ctx.face_area(f)) : n;
    }
  }
  return s.normalized();
}

/// Whether a trim curve that is not on the mesh border runs along an edge at `b`
/// that `view` cuts: `b` lies on a crease of the region's boundary (§4.1).
template <class Context, class View, class Vertex>
bool on_crease_trim(const Context& ctx, const View& view, Vertex b)
{
  const auto& pm = ctx.mesh();
  for(const auto h : CGAL::halfedges_around_target(b, pm)) {
    const auto e = edge(h, pm);
    if(CGAL::is_border_edge(h, pm) || !view.is_cut(e))
      continue;
    for(std::size_t id : view.network().curves_on_edge(e))
      if(view.network().curve(id).kind == Curve_kind::TRIM)
        return true;
  }
  return false;
}

/// Everything the engine reports; the public `Descriptiveness_result` copies it.
struct Dc_raw
{
  double error_deg = 0;
  bool has_boundary = true;
  bool used_fallback = false;
  double fallback_error_deg = 0;
  std::size_t interior_vertices = 0;
  std::size_t boundary_vertices = 0;
  std::size_t predicted_vertices = 0;
  std::size_t predictions = 0;
  std::size_t runs = 0;
  std::vector<std::pair<std::size_t, double>> strand_errors;
};

/// Sum of the face normals of the view (times the face areas if `area_weighted`),
/// added in increasing face index order: the same bits however the view's face
/// lists are ordered (they follow the history of splits and merges).
template <class Context, class View>
Vec3 summed_face_normals(const Context& ctx, const View& view, bool area_weighted)
{
  using face_descriptor = typename Context::face_descriptor;
  static thread_local std::vector<std::pair<std::size_t, face_descriptor>> order;
  order.clear();
  view.for_each_face([&](face_descriptor f) { order.emplace_back(ctx.index(f), f); });
  std::sort(order.begin(), order.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
  Vec3 sum;
  for(const auto& kf : order) {
    const Vec3 n = Vec3::from(ctx.face_normal(kf.second));
    sum += area_weighted ? n * CGAL::to_double(ctx.face_area(kf.second)) : n;
  }
  return sum;
}

/// Max angle between a face normal and the region's mean face normal (§5.1 fallback).
template <class Context, class View>
double planarity_fallback(const Context& ctx, const View& view, bool area_weighted)
{
  const Vec3 mean = summed_face_normals(ctx, view, area_weighted);
  if(mean.norm() <= 1e-12 * double((std::max)(std::size_t(1), view.number_of_faces())))
    return 180.0; // no meaningful mean normal (e.g. a sphere with a pin hole)
  double worst = 0;
  view.for_each_face([&](auto f) {
    const Vec3 n = Vec3::from(ctx.face_normal(f));
    if(!n.is_null())
      worst = (std::max)(worst, angle_deg(n, mean));
  });
  return worst;
}

/*
  One Eq. 5.2 error before its arc tangent. The error is the angle between the
  predicted normal np and the true normal nt, atan2(|np x nt|, np . nt) in
  degrees (`angle_deg()`); the engine keeps y = |np x nt| and x = np . nt and a
  pseudo-angle `key` that grows with the true angle, y / (x + y) on [0, 90°] and
  2 - y / (y - x) on (90°, 180°] (0 for no angle; 2 for 180° and for a null
  normal, whose error is 180 and whose y is -1). `percentile_of_angles()`
  selects by the key and takes the arc tangent of the few samples near the
  selected ones only: the same value, bit for bit, as the percentile of the
  `angle_deg()` values. (The arc tangents were a fifth of the local
  optimisation's instructions.)
*/
struct Angle_sample
{
  double key = 0, y = 0, x = 0;

  static Angle_sample between(const Vec3& np, const Vec3& nt)
  {
    Angle_sample s;
    if(np.is_null() || nt.is_null()) {
      s.key = 2;
      s.y = -1;
      return s;
    }
    s.y = np.cross(nt).norm(); // as angle_deg(np, nt) computes them
    s.x = np.dot(nt);
    if(s.y == 0)
      s.key = std::signbit(s.x) ? 2 : 0; // atan2(+0, -0 or x < 0) = 180°, atan2(+0, +0 or x > 0) = 0
    else if(s.x >= 0)
      s.key = s.y / (s.x + s.y);
    else
      s.key = 2 - s.y / (s.y - s.x);
    return s;
  }

  /// The error in degrees, as `angle_deg(np, nt)` (180 for a null normal).
  double degrees() const { return y < 0 ? 180.0 : rad_to_deg(std::atan2(y, x)); }
};

/*
  `percentile()` of the `degrees()` of `samples` (the same order statistics,
  bit for bit), by selection instead of a full sort, and with arc tangents only
  for the samples whose key lies within a margin of the keys at the two
  selected ranks. Reorders `samples`; `scratch` is reused memory.

  Why the same: the key and the arc tangent are both computed from the same y
  and x, each to a few ulps of its exact value, and both grow with the exact
  angle; so two keys further apart than the margin (1e-9 relative, far above
  those ulps) order their degrees the same way. Let K_lo, K_hi be the keys at
  ranks lo and lo + 1 in key order. A sample with key below K_lo - margin is
  below every sample keyed K_lo or more (n - lo of them), so its rank is below
  lo; let `below` count them. A sample with key above K_hi + margin is above
  all samples keyed K_hi or less, and there are at least lo + 2 of those, so
  its rank is above lo + 1. Ranks lo and lo + 1 are therefore ranks lo - below
  and lo - below + 1 among the samples in between, whose degrees are computed.
*/
inline double percentile_of_angles(std::vector<Angle_sample>& samples, double p, std::vector<double>& scratch)
{
  if(samples.empty())
    return 0;
  const std::size_t n = samples.size();
  const double pos = std::clamp(p, 0.0, 100.0) / 100.0 * double(n - 1);
  const std::size_t lo = static_cast<std::size_t>(std::floor(pos));
  const double t = pos - double(lo);
  const auto by_key = [](const Angle_sample& a, const Angle_sample& b) { return a.key < b.key; };
  std::nth_element(samples.begin(), samples.begin() + std::ptrdiff_t(lo), samples.end(), by_key);
  const double k_lo = samples[lo].key;
  const double k_hi =
      lo + 1 < n ? std::min_element(samples.begin() + std::ptrdiff_t(lo) + 1, samples.end(), by_key)->key : k_lo;
  const auto margin = [](double k) { return 1e-9 * k + 1e-290; };
  const double lo_cut = k_lo - margin(k_lo), hi_cut = k_hi + margin(k_hi);
  std::size_t below = 0;
  scratch.clear();
  for(const Angle_sample& s : samples) {
    if(s.key < lo_cut)
      ++below;
    else if(s.key <= hi_cut)
      scratch.push_back(s.degrees());
  }
  const std::size_t r = lo - below; // lo >= below, and ranks r, r + 1 are in scratch (above)
  std::nth_element(scratch.begin(), scratch.begin() + std::ptrdiff_t(r), scratch.end());
  const double vlo = scratch[r];
  const double vhi = lo + 1 < n ? *std::min_element(scratch.begin() + std::ptrdiff_t(r) + 1, scratch.end()) : vlo;
  return vlo * (1 - t) + vhi * t;
}

/*
  Scratch memory of the engine, reused between calls on one thread so that an
  evaluation costs time proportional to its region, not to the mesh: per mesh
  vertex a stamp and an interior slot, per probe occurrence (Flowline_probes
  numbering) a stamp for "already in a run". A stamp equal to `stamp` is valid
  for the current call only.
*/
template <class Vertex>
struct Dc_workspace
{
  static constexpr std::uint32_t no_slot = std::uint32_t(-1);
  /// Per mesh vertex: the call that last classified it and its interior slot
  /// (side by side: one cache line for both).
  struct Mark
  {
    std::uint32_t stamp = 0, slot = no_slot;
  };
  std::uint32_t stamp = 0;
  std::vector<Mark> vertex;
  std::vector<std::uint32_t> occurrence_stamp;
  std::vector<std::pair<std::size_t, Vertex>> interior; // (vertex index, vertex)
  std::vector<char> predicted;                          // per interior slot
  std::vector<std::pair<std::size_t, std::vector<Angle_sample>>> strands; // (strand key, Eq. 5.2 errors)
  std::size_t used_strands = 0;
  std::vector<double> percentile_scratch; // of percentile_of_angles()

  /// The error list of strand `key` (cleared at `begin()`, capacity kept).
  std::vector<Angle_sample>& bucket(std::size_t key)
  {
    for(std::size_t i = 0; i < used_strands; ++i)
      if(strands[i].first == key)
        return strands[i].second;
    if(used_strands == strands.size())
      strands.emplace_back();
    strands[used_strands].first = key;
    strands[used_strands].second.clear();
    return strands[used_strands++].second;
  }

  void begin(std::size_t vertices, std::size_t occurrences)
  {
    if(vertex.size() < vertices)
      vertex.resize(vertices);
    if(occurrence_stamp.size() < occurrences)
      occurrence_stamp.resize(occurrences, 0);
    if(++stamp == 0) { // wrapped: forget every old mark
      std::fill(vertex.begin(), vertex.end(), Mark());
      std::fill(occurrence_stamp.begin(), occurrence_stamp.end(), 0);
      stamp = 1;
    }
    interior.clear();
    predicted.clear();
    used_strands = 0;
  }

  std::uint32_t slot(std::size_t vi) const { return vertex[vi].stamp == stamp ? vertex[vi].slot : no_slot; }
  /// Marks vertex `vi` as classified by this call, not interior (yet).
  void mark(std::size_t vi) { vertex[vi] = Mark{stamp, no_slot}; }
};

/// Which vertices of the region the engine classifies (`compute_descriptiveness_impl()`).
enum class Dc_vertex_scope
{
  /// All of them first: the result counts interior, boundary and predicted vertices.
  WHOLE_REGION,
  /// With a restriction only, and when the region has more faces than f has
  /// vertices: just those the runs crossing f reach, on demand; the result's
  /// vertex counts are then not filled in (0) and `has_boundary` stays `true`
  /// (a region without boundary gives no prediction instead). Same error and
  /// predictions, in time proportional to the runs.
  RUNS_ONLY
};

/// Position `k` of a path of `n` vertices taken modulo `n` (`k` within a few
/// turns of [0, n), so a loop beats a division); `*turns` (if given) receives
/// the number of whole turns taken off (k = turns · n + result).
inline std::size_t wrap_position(long long k, long long n, long long* turns = nullptr)
{
  long long t = 0;
  for(; k < 0; k += n)
    --t;
  for(; k >= n; k -= n)
    ++t;
  if(turns != nullptr)
    *turns = t;
  return std::size_t(k);
}

/*
  The engine. `Probes` is a `Flowline_probes`; `Options` a
  `Descriptiveness_options`; `restriction` (may be null) limits predictions to
  runs that cross the given flowline (§5.2.2): then no planarity fallback is
  applied (the caller decides from `predictions == 0`).

  A run that crosses f passes through a vertex of f (at one of its positions
  s-1 .. t+1, doc/design_decisions.md, "Network model and measures"), so the
  restricted variant only walks the runs through or next to the vertices of f;
  the ordinary one walks every run through the interior. Runs are found in any
  order: a closed probe's run is counted from its vertex of smallest index, so
  each run gives the same predictions, bit for bit, however it was found.

  An interior vertex has all its faces in the region (none of its edges is a
  network edge), so its region-restricted normal is its normal over all faces,
  which `probes` precomputes.
*/
template <class Network, class Probes, class Options, class Restriction>
Dc_raw compute_descriptiveness_impl(const Network& net,
                                    const Region_view<Network>& view,
                                    const Probes& probes,
                                    const Options& opt,
                                    const Restriction* restriction,
                                    Dc_vertex_scope scope = Dc_vertex_scope::WHOLE_REGION)
{
  using vertex_descriptor = typename Network::vertex_descriptor;
  using Workspace = Dc_workspace<vertex_descriptor>;
  const auto& ctx = net.context();
  const auto& pm = net.mesh();
  Dc_raw out;
  static thread_local Workspace ws;
  ws.begin(ctx.number_of_vertices(), probes.number_of_occurrences());
  // (on demand only when the region is larger than f: seeding from f then pays)
  const bool on_demand = restriction != nullptr && scope == Dc_vertex_scope::RUNS_ONLY &&
                         view.number_of_faces() > restriction->path().size();

  auto add_interior = [&](std::size_t vi, vertex_descriptor v) {
    ws.vertex[vi].slot = std::uint32_t(ws.interior.size());
    ws.interior.emplace_back(vi, v);
    ws.predicted.push_back(0);
  };
  // 1. The region's vertices, split into boundary (network or mesh border) and interior.
  if(!on_demand) {
    view.for_each_face([&](auto f) {
      for(auto h : CGAL::halfedges_around_face(halfedge(f, pm), pm)) {
        const vertex_descriptor v = target(h, pm);
        const std::size_t vi = ctx.index(v);
        if(ws.vertex[vi].stamp == ws.stamp)
          continue;
        ws.mark(vi);
        if(view.on_network(v) || ctx.is_border(v))
          ++out.boundary_vertices;
        else
          add_interior(vi, v);
      }
    });
    out.interior_vertices = ws.interior.size();
    // A whole closed surface is uncovered (§7.1.1; doc/design_decisions.md,
    // "Network model and measures").
    if(out.boundary_vertices == 0) {
      out.has_boundary = false;
      out.error_deg = opt.no_boundary_error_deg;
      return out;
    }
  }
  // Interior slot of vertex `v` (index `vi`), `no_slot` if not interior. On
  // demand: a vertex on no kept network edge and not on the border is interior
  // iff its faces are in the view, and then all of them are.
  auto slot_of = [&](vertex_descriptor v, std::size_t vi) -> std::uint32_t {
    if(ws.vertex[vi].stamp == ws.stamp || !on_demand)
      return ws.slot(vi);
    ws.mark(vi);
    if(!ctx.is_border(v) && !view.on_network(v) && view.contains(face(halfedge(v, pm), pm)))
      add_interior(vi, v);
    return ws.vertex[vi].slot;
  };

  // 2. Every maximal run of a probe flowline through interior vertices that goes
  //    from boundary to boundary predicts its vertices' normals (Eq. 5.1,
  //    doc/design_decisions.md, "Network model and measures").
  auto walk_run = [&](std::size_t p, std::size_t pos) {
    if(ws.occurrence_stamp[probes.occurrence_id(p, pos)] == ws.stamp)
      return; // already in a run
    const auto& path = probes.path(p);
    const bool closed = probes.closed(p);
    const long long n = (long long)path.size();
    auto wrap = [n](long long k) { return wrap_position(k, n); };
    auto at = [&](long long k) { return path[wrap(k)]; };
    auto is_int = [&](long long k) {
      const vertex_descriptor v = at(k);
      return slot_of(v, ctx.index(v)) != Workspace::no_slot;
    };
    long long s = (long long)pos, t = s;
    bool whole_loop = false;
    while(true) {
      if(!closed && s == 0)
        break;
      if(closed && t - (s - 1) >= n) {
        whole_loop = true;
        break;
      }
      if(!is_int(s - 1))
        break;
      --s;
    }
    while(!whole_loop) {
      if(!closed && t + 1 == n)
        break;
      if(closed && (t + 1) - s >= n) {
        whole_loop = true;
        break;
      }
      if(!is_int(t + 1))
        break;
      ++t;
    }
    for(long long k = s; k <= t; ++k)
      ws.occurrence_stamp[probes.occurrence_id(p, wrap(k))] = ws.stamp;
    if(whole_loop || (!closed && (s == 0 || t + 1 == n)))
      return; // the run does not reach the boundary at both ends
    if(closed) { // count positions from the run's first vertex in index order (the full walk's
      long long first = s; // start), so that arc lengths round alike whatever the seed
      for(long long k = s + 1; k <= t; ++k) {
        const std::size_t a = ctx.index(at(k)), b = ctx.index(at(first));
        if(a < b || (a == b && wrap(k) < wrap(first)))
          first = k;
      }
      const long long shift = first - (long long)wrap(first);
      s -= shift;
      t -= shift;
    }
    const vertex_descriptor b1 = at(s - 1), b2 = at(t + 1);
    if(restriction != nullptr) {
      bool crosses = false;
      for(long long k = s - 1; k <= t + 1 && !crosses; ++k) {
        if(!closed && (k == 0 || k + 1 == n))
          continue; // the probe must pass through the crossing vertex
        crosses = restriction->crosses_at(ctx, at(k), at(k - 1), at(k + 1));
      }
      if(!crosses)
        return;
    }
    ++out.runs;
    // the normals at the cycle intersections, on the run's side (Eq. 5.1); at a
    // crease, one row in (Descriptiveness_options::crease_end_normals_inside)
    const bool aw = opt.area_weighted_normals;
    const auto end_normal = [&](vertex_descriptor b, vertex_descriptor u) {
      if(opt.crease_end_normals_inside && on_crease_trim(ctx, view, b))
        return probes.region_vertex_normal(ctx, view, ctx.index(u), aw);
      return run_end_normal(ctx, view, b, u, aw,
                            [&] { return probes.region_vertex_normal(ctx, view, ctx.index(b), aw); });
    };
    const Vec3 n1 = end_normal(b1, at(s));
    const Vec3 n2 = end_normal(b2, at(t));
    const double a0 = probes.arc(p, s - 1), a1 = probes.arc(p, t + 1);
    std::vector<Angle_sample>& errors = ws.bucket(probes.strand_key(p));
    for(long long k = s; k <= t; ++k) {
      const std::size_t i = wrap(k);
      const std::size_t vi = ctx.index(path[i]);
      const double ak = probes.arc(p, k), d1 = ak - a0, d2 = a1 - ak;
      // Eq. 5.1 with the weights of true linear interpolation
      // (doc/design_decisions.md, "Network model and measures").
      const Vec3 np = (n1 * d2 + n2 * d1).normalized();
      const Vec3& nt = probes.position_normal(p, i, opt.area_weighted_normals);
      errors.push_back(Angle_sample::between(np, nt)); // Eq. 5.2 (180° for a null normal)
      ws.predicted[ws.slot(vi)] = 1;
      ++out.predictions;
    }
  };
  // (seeding from f pays when f is shorter than the region is large)
  if(restriction == nullptr || (!on_demand && restriction->path().size() >= ws.interior.size())) {
    for(std::size_t i = 0; i < ws.interior.size(); ++i)
      for(const auto& occ : probes.occurrences(ws.interior[i].first))
        walk_run(occ.first, occ.second);
  } else {
    // seeds: the probe positions at a vertex of f and their two neighbours
    for(const vertex_descriptor u : restriction->path())
      for(const auto& occ : probes.occurrences(ctx.index(u))) {
        const std::size_t p = occ.first, i = occ.second, n = probes.path(p).size();
        const bool closed = probes.closed(p);
        for(int d = -1; d <= 1; ++d) {
          if(!closed && ((d < 0 && i == 0) || (d > 0 && i + 1 == n)))
            continue;
          const std::size_t k = (i + n + std::size_t(d + 1) - 1) % n; // i + d, wrapped
          const vertex_descriptor w = probes.path(p)[k];
          if(slot_of(w, ctx.index(w)) != Workspace::no_slot)
            walk_run(p, k);
        }
      }
  }
  for(char c : ws.predicted)
    out.predicted_vertices += c ? 1 : 0;

  // 3. 90th percentile per strand, maximum over strands (§5.1).
  std::sort(ws.strands.begin(), ws.strands.begin() + std::ptrdiff_t(ws.used_strands),
            [](const auto& a, const auto& b) { return a.first < b.first; });
  for(std::size_t i = 0; i < ws.used_strands; ++i) {
    const double q = percentile_of_angles(ws.strands[i].second, opt.percentile, ws.percentile_scratch);
    out.strand_errors.emplace_back(ws.strands[i].first, q);
    out.error_deg = (std::max)(out.error_deg, q);
  }

  // 4. Planarity fallback when too many interior vertices got no prediction (§5.1).
  if(restriction == nullptr && !ws.interior.empty()) {
    const std::size_t unpredicted = ws.interior.size() - out.predicted_vertices;
    if(double(unpredicted) / double(ws.interior.size()) > opt.fallback_unpredicted_fraction) {
      out.used_fallback = true;
      out.fallback_error_deg = planarity_fallback(ctx, view, opt.area_weighted_normals);
      out.error_deg = out.fallback_error_deg;
    }
  }
  return out;
}

} // namespace internal
} // namespace FlowRep
} // namespace CGAL

#endif // CGAL_FLOWREP_INTERNAL_DESCRIPTIVENESS_IMPL_H
