// SPDX-License-Identifier: GPL-3.0-or-later
// Copyright (c) 2026 The FlowRep developers.
#ifndef CGAL_FLOWREP_DETECT_TRIM_CURVES_H
#define CGAL_FLOWREP_DETECT_TRIM_CURVES_H

/// \file detect_trim_curves.h
/// \ingroup PkgFlowRepRef
/// Trim curves: open boundaries and sharp features (stage 1 of the pipeline,
/// thesis §7.1.1, decisions in doc/design_decisions.md, "Trim curves").

#include <CGAL/FlowRep/Mesh_context.h>
#include <CGAL/FlowRep/Trim_curve_options.h>
#include <CGAL/FlowRep/compute_principal_curvatures.h>
#include <CGAL/FlowRep/internal/crease_bands.h>
#include <CGAL/FlowRep/internal/crease_sharpness.h>
#include <CGAL/FlowRep/internal/merge_ridges.h>
#include <CGAL/FlowRep/internal/ridge_snapping.h>
#include <CGAL/FlowRep/internal/trim_edge_graph.h>
#include <CGAL/FlowRep/internal/vertex_rings.h>

#include <CGAL/Named_function_parameters.h>
#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/iterator.h>
#include <CGAL/boost/graph/named_params_helper.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <memory>
#include <stdexcept>
#include <utility>
#include <vector>

namespace CGAL {
namespace FlowRep {

namespace internal {

constexpr signed char boundary_source = static_cast<signed char>(Trim_source::BOUNDARY);
constexpr signed char crease_source = static_cast<signed char>(Trim_source::CREASE);
constexpr signed char ridge_source = static_cast<signed char>(Trim_source::RIDGE);

// Crease fragments shorter than this with a free end go right after the
// dihedral test, before ridges are merged (noise must not make a fragment
// "absorb" or "duplicate" anything).
constexpr std::size_t early_spur_edges = 3;

// The sharpness test of `crease_sharpness.h` for a mesh, set up on first use
// (a mesh without candidates pays nothing); null when the option is off.
template <class Context, class Graph>
class Trim_sharpness
{
public:
  Trim_sharpness(const Context& ctx, const Graph& g, const Trim_curve_options& options)
      : m_ctx(ctx), m_g(g), m_options(options)
  {}

  crease::Sharpness_filter<Graph>* filter()
  {
    if(!m_options.sharp_at_resolution)
      return nullptr;
    if(!m_filter) {
      m_walk = crease::Walk_mesh::build(m_ctx.mesh(), m_ctx, m_g.point);
      m_normal.resize(m_g.number_of_vertices());
      for(std::size_t v = 0; v < m_g.number_of_vertices(); ++v) {
        const auto& n = m_ctx.vertex_normal(m_g.vertex[v]);
        m_normal[v] = {{CGAL::to_double(n.x()), CGAL::to_double(n.y()), CGAL::to_double(n.z())}};
      }
      crease::Sharpness_parameters p;
      p.crease_angle_deg = m_options.sharp_turn_deg;
      p.contrast = m_options.sharp_contrast;
      p.flank_contrast = m_options.sharp_flank_contrast;
      p.min_row_width = m_options.sharp_min_row * CGAL::to_double(m_ctx.mean_edge_length());
      m_filter.reset(new crease::Sharpness_filter<Graph>(m_g, m_walk, m_normal, p, m_options.sharp_max_gap));
    }
    return m_filter.get();
  }

private:
  const Context& m_ctx;
  const Graph& m_g;
  const Trim_curve_options& m_options;
  crease::Walk_mesh m_walk;
  std::vector<crease::Vec3> m_normal;
  std::unique_ptr<crease::Sharpness_filter<Graph>> m_filter;
};

// Keeps the crease edges that pass the sharpness test along their chains.
template <class Graph>
std::size_t keep_sharp_creases(const Graph& g, crease::Sharpness_filter<Graph>& filter, std::vector<signed char>& source)
{
  std::vector<signed char> crease_only(source.size(), no_trim);
  for(std::size_t e = 0; e < source.size(); ++e)
    if(source[e] == crease_source)
      crease_only[e] = crease_source;
  std::vector<unsigned char> keep(source.size(), 0);
  // Corners: vertices of three or more crease candidates (a box's corners).
  std::vector<unsigned char> valence(g.number_of_vertices(), 0), corner(g.number_of_vertices(), 0);
  for(std::size_t e = 0; e < source.size(); ++e)
    if(crease_only[e] == crease_source)
      for(std::size_t v : {g.eu[e], g.ev[e]})
        valence[v] = static_cast<unsigned char>((std::min)(int(valence[v]) + 1, 3));
  for(std::size_t v = 0; v < valence.size(); ++v)
    corner[v] = valence[v] >= 3 ? 1 : 0;
  for(const Edge_chain& c : chain_trim_edges(g, crease_only))
    for(const std::vector<std::size_t>& run : filter.sharp_runs(c.vertices, c.closed, &corner))
      for(std::size_t k = 1; k < run.size(); ++k)
        keep[g.edge_between(run[k - 1], run[k])] = 1;
  std::size_t dropped = 0;
  for(std::size_t e = 0; e < source.size(); ++e)
    if(source[e] == crease_source && !keep[e]) {
      source[e] = no_trim;
      ++dropped;
    }
  return dropped;
}

// Edges whose face normals differ by more than the threshold, kept where they
// are sharp at the mesh's resolution; then crease fragments too short to be
// anything (a spur with a free end) go at once. `band`: 1 for the candidates
// of two-row bands (empty when `options.crease_bands` is off).
template <class Context, class Graph>
void mark_creases(const Context& ctx, const Graph& g, const Trim_curve_options& options,
                  Trim_sharpness<Context, Graph>& sharpness, std::vector<signed char>& source,
                  std::vector<unsigned char>& band, Trim_curve_statistics& stats)
{
  const auto& pm = ctx.mesh();
  const double cos_max = std::cos(options.dihedral_angle_deg * std::acos(-1.0) / 180.0);
  for(std::size_t e = 0; e < g.number_of_edges(); ++e) {
    if(g.border[e])
      continue;
    const auto& n1 = ctx.face_normal(face(g.he[e], pm));
    const auto& n2 = ctx.face_normal(face(opposite(g.he[e], pm), pm));
    if(CGAL::to_double(n1.squared_length()) == 0 || CGAL::to_double(n2.squared_length()) == 0)
      continue; // degenerate face: no reliable angle
    if(CGAL::to_double(n1 * n2) < cos_max)
      source[e] = crease_source;
  }
  // Creases split over two edge rows: the stronger row of each band is a candidate.
  std::vector<double> dihedral;
  if(options.crease_bands && options.sharp_at_resolution) {
    dihedral = dihedral_angles_deg(ctx, g);
    band = mark_crease_bands(ctx, g, dihedral, options.dihedral_angle_deg, options.band_min_row_deg, source,
                             crease_source);
    stats.band_rungs = join_row_switches(ctx, g, band, source, crease_source);
    stats.band_edges = std::size_t(std::count(band.begin(), band.end(), 1));
  }
  const std::vector<signed char> candidates = stats.band_edges > 0 ? source : std::vector<signed char>();
  if(std::find(source.begin(), source.end(), crease_source) != source.end() && sharpness.filter() != nullptr)
    stats.unsharp_crease_edges = keep_sharp_creases(g, *sharpness.filter(), source);
  if(stats.band_edges > 0) { // the unsharp band candidates were no creases
    stats.band_strip_edges = restore_band_strips(g, *sharpness.filter(), band, candidates, source, crease_source,
                                                 options.band_strip_max_edges);
    for(std::size_t e = 0; e < band.size(); ++e)
      stats.unsharp_crease_edges -= (band[e] && source[e] == no_trim) ? 1 : 0;
    stats.curved_band_edges = drop_curved_bands(g, *sharpness.filter(), band, source, crease_source,
                                                options.sharp_flank_contrast);
  }
  remove_spurs(g, source, (std::min)(early_spur_edges, options.min_spur_edges), boundary_source);
  stats.crease_edges = std::size_t(std::count(source.begin(), source.end(), crease_source));
}

// Crest lines of Ridges_3 on a triangulated copy, the strong ones snapped to
// mesh edge paths and merged with the creases (doc/design_decisions.md, "Trim
// curves": one feature seen twice must become one curve, before corners are
// found).
template <class Context, class Graph, class Curvatures>
void add_ridges(const Context& ctx, const Graph& g, const Curvatures& curvatures, const Trim_curve_options& options,
                Trim_sharpness<Context, Graph>& sharpness_test, std::vector<signed char>& source,
                Trim_curve_statistics& stats)
{
  const auto& pm = ctx.mesh();
  const std::size_t nv = g.number_of_vertices();
  const double h = CGAL::to_double(ctx.mean_edge_length());
  std::vector<std::vector<std::size_t>> face_vertices;
  face_vertices.reserve(ctx.number_of_faces());
  for(auto f : faces(pm)) {
    face_vertices.emplace_back();
    for(auto v : CGAL::vertices_around_face(halfedge(f, pm), pm))
      face_vertices.back().push_back(ctx.index(v));
  }
  CGAL::Surface_mesh<CGAL::Epick::Point_3> tm;
  std::vector<Ridge_polyline> lines;
  stats.ridges_ok = make_triangulated_copy(g, face_vertices, tm) && crest_lines(tm, curvatures, lines);
  if(!stats.ridges_ok)
    return;
  stats.ridge_lines = lines.size();

  const Face_adjacency adj = Face_adjacency::build(pm, nv, [&ctx](typename Graph::vertex_descriptor v) { return ctx.index(v); });
  Ridge_snapper<Graph> snapper(g, adj, h, options.snap_corridor_rings, options.snap_waypoint_spacing * h);
  std::vector<std::vector<std::size_t>> paths;
  for(const Ridge_polyline& r : lines) {
    if(r.points.size() < options.min_ridge_points || r.points.size() < 2)
      continue;
    const double m = r.measure(h);
    stats.max_ridge_measure = (std::max)(stats.max_ridge_measure, m);
    if(m < options.ridge_strength_threshold)
      continue;
    ++stats.strong_ridge_lines;
    std::vector<std::size_t> path = snapper.snap(r);
    crease::Sharpness_filter<Graph>* sharpness = sharpness_test.filter();
    if(sharpness == nullptr || path.size() < 2) {
      paths.push_back(std::move(path));
      continue;
    }
    // A crest is kept only where it is sharp at the mesh's resolution, between flat flanks.
    const bool closed = path.size() > 3 && path.front() == path.back();
    if(closed)
      path.pop_back();
    std::size_t kept = 0;
    for(std::vector<std::size_t>& run : sharpness->sharp_runs(path, closed, nullptr, true)) {
      kept += run.size() - 1;
      paths.push_back(std::move(run));
    }
    stats.unsharp_ridge_edges += (closed ? path.size() : path.size() - 1) - kept;
  }
  Ridge_merge_parameters mp;
  mp.duplicate_rings = options.duplicate_rings;
  mp.duplicate_min_edges = options.duplicate_min_edges;
  mp.near_boundary = options.drop_ridges_near_boundary;
  mp.absorb_share = options.crease_absorb_share;
  mp.boundary = boundary_source;
  mp.crease = crease_source;
  mp.ridge = ridge_source;
  const Ridge_merge_counts mc = merge_ridge_paths(g, adj, source, paths, mp);
  stats.snapped_ridge_edges = mc.snapped_edges;
  stats.duplicate_ridge_edges = mc.duplicate_edges;
  stats.absorbed_crease_edges = mc.absorbed_crease_edges;
}

// Folded faces (`Trim_curve_options::unfold_faces`): the faces all of whose
// edges are trim edges (as vertex index lists) and the dihedral angle
// (1 - cosine) of their edges go to `unfold_faces()`.
template <class Context, class Graph>
std::size_t unfold_trim_faces(const Context& ctx, const Graph& g, std::vector<signed char>& trim)
{
  const auto& pm = ctx.mesh();
  std::vector<std::vector<std::size_t>> folded;
  std::vector<double> strength(g.number_of_edges(), 0);
  for(auto f : faces(pm)) {
    std::vector<std::size_t> fv;
    bool all_trim = true;
    for(auto h : CGAL::halfedges_around_face(halfedge(f, pm), pm)) {
      all_trim = all_trim && trim[ctx.index(edge(h, pm))] != no_trim;
      fv.push_back(ctx.index(source(h, pm)));
    }
    if(!all_trim)
      continue;
    for(auto h : CGAL::halfedges_around_face(halfedge(f, pm), pm))
      if(!is_border_edge(h, pm)) {
        const auto& n1 = ctx.face_normal(face(h, pm));
        const auto& n2 = ctx.face_normal(face(opposite(h, pm), pm));
        strength[ctx.index(edge(h, pm))] = 1 - CGAL::to_double(n1 * n2);
      }
    folded.push_back(std::move(fv));
  }
  return unfold_faces(g, trim, folded, strength, boundary_source);
}

// Whether the edges of `c` are exactly the sides of one face.
template <class PolygonMesh, class Graph>
bool bounds_one_face(const PolygonMesh& pm, const Graph& g, const Edge_chain& c)
{
  const auto e0 = g.he[c.edges.front()];
  for(auto h : {e0, opposite(e0, pm)}) {
    if(is_border(h, pm) || std::size_t(CGAL::halfedges_around_face(h, pm).size()) != c.edges.size())
      continue;
    std::size_t sides = 0;
    for(std::size_t e : c.edges)
      for(auto k : {g.he[e], opposite(g.he[e], pm)})
        sides += !is_border(k, pm) && face(k, pm) == face(h, pm);
    if(sides == c.edges.size())
      return true;
  }
  return false;
}

// The edges of an open chain that count as its length where two-row bands
// link fragments (doc/design_decisions.md, "Creases split over two edge
// rows"): its maximal runs of band edges and of non-band edges, each of at
// least `early_spur_edges` (a shorter run is a fragment that the early spur
// rule drops when no run of the other kind links it). All of its edges when
// `band` is empty.
inline std::size_t kink_edges(const Edge_chain& c, const std::vector<unsigned char>& band)
{
  if(band.empty())
    return c.edges.size();
  std::size_t kept = 0, run = 0;
  for(std::size_t k = 0; k < c.edges.size(); ++k) {
    ++run;
    if(k + 1 == c.edges.size() || band[c.edges[k + 1]] != band[c.edges[k]]) {
      kept += run >= early_spur_edges ? run : 0;
      run = 0;
    }
  }
  return kept;
}

// Isolated kinks (doc/design_decisions.md, "Isolated kinks are not trims"):
// chains of crease and crest edges that meet no other trim, open with fewer
// than `min_edges` edges and curved flanks (median flank contrast below
// `flank_contrast`, when `sharpness` is given), or closed around a single
// face, are dropped. Returns the number of edges removed. With two-row bands
// (`band` not empty) an open chain's length is `kink_edges()`: bands never
// make a kink longer by linking fragments to it.
template <class PolygonMesh, class Graph>
std::size_t remove_isolated_kinks(const PolygonMesh& pm, const Graph& g, std::vector<signed char>& source,
                                  std::size_t min_edges, crease::Sharpness_filter<Graph>* sharpness,
                                  double flank_contrast, const std::vector<unsigned char>& band)
{
  if(min_edges == 0)
    return 0;
  const std::vector<std::size_t> deg = trim_degrees(g, source);
  std::size_t removed = 0;
  for(const Edge_chain& c : chain_trim_edges(g, source)) {
    if(std::any_of(c.edges.begin(), c.edges.end(), [&](std::size_t e) { return source[e] == boundary_source; }))
      continue;
    const bool isolated = c.closed ? std::all_of(c.vertices.begin(), c.vertices.end(), [&](std::size_t v) { return deg[v] == 2; })
                                   : deg[c.vertices.front()] == 1 && deg[c.vertices.back()] == 1;
    if(!isolated || (c.closed ? !bounds_one_face(pm, g, c) : kink_edges(c, band) >= min_edges))
      continue;
    if(!c.closed && sharpness != nullptr && flank_contrast > 0 &&
       sharpness->median_flank_contrast(c.vertices, false) >= flank_contrast)
      continue; // a piece of a crease between flat flanks
    for(std::size_t e : c.edges)
      source[e] = no_trim;
    removed += c.edges.size();
  }
  return removed;
}

template <class PolygonMesh, class Graph>
std::vector<Trim_curve<PolygonMesh>> make_trim_curves(const PolygonMesh& pm, const Graph& g,
                                                      const std::vector<signed char>& source)
{
  const std::vector<std::size_t> deg = trim_degrees(g, source);
  std::vector<Trim_curve<PolygonMesh>> curves;
  for(Edge_chain& c : chain_trim_edges(g, source)) {
    std::size_t count[3] = {0, 0, 0};
    for(std::size_t e : c.edges)
      ++count[std::size_t(source[e])];
    int best = 0;
    for(int s = 1; s < 3; ++s)
      if(count[s] > count[best])
        best = s;
    const Trim_source src = static_cast<Trim_source>(best);

    // Canonical form: loops without a corner start at their smallest vertex index.
    if(c.closed && deg[c.vertices.front()] == 2) {
      const std::size_t k = std::size_t(std::min_element(c.vertices.begin(), c.vertices.end()) - c.vertices.begin());
      std::rotate(c.vertices.begin(), c.vertices.begin() + std::ptrdiff_t(k), c.vertices.end());
      std::rotate(c.edges.begin(), c.edges.begin() + std::ptrdiff_t(k), c.edges.end());
    }
    auto reverse = [&c]() {
      if(c.closed) { // keep the start vertex
        std::reverse(c.vertices.begin() + 1, c.vertices.end());
        std::reverse(c.edges.begin(), c.edges.end());
      } else {
        std::reverse(c.vertices.begin(), c.vertices.end());
        std::reverse(c.edges.begin(), c.edges.end());
      }
    };
    if(src == Trim_source::BOUNDARY) {
      const auto h = g.halfedge_from(c.edges.front(), c.vertices.front(), pm);
      if(is_border(h, pm))
        reverse();
    } else if(c.closed ? c.vertices[1] > c.vertices.back() : c.vertices.front() > c.vertices.back()) {
      reverse();
    }

    Trim_curve<PolygonMesh> t;
    t.closed = c.closed;
    t.source = src;
    for(std::size_t v : c.vertices)
      t.vertices.push_back(g.vertex[v]);
    for(std::size_t i = 0; i < c.edges.size(); ++i)
      t.halfedges.push_back(g.halfedge_from(c.edges[i], c.vertices[i], pm));
    curves.push_back(std::move(t));
  }
  return curves;
}

} // namespace internal

/*!
  \ingroup PkgFlowRepRef

  Detects the trim curves of a polygon mesh (thesis §7.1.1,
  doc/design_decisions.md, "Trim curves", "Trims at the mesh's resolution" and
  "Soft creases need flat flanks"):

  1. *boundary* edges;
  2. *creases*: edges whose two face normals make an angle above
     `options.dihedral_angle_deg`, kept where they are sharp at the mesh's
     resolution (`options.sharp_at_resolution`); crease pieces shorter than 3
     edges with a free end are dropped at once;
  3. *ridges*: `CGAL::Ridge_approximation::compute_crest_ridges()`
     (`Ridge_order_3`, MAX and MIN crest lines) on a triangulated copy of the mesh
     (same vertices), fed with `curvatures`; lines with at least
     `options.min_ridge_points` points and strength / length x h at least
     `options.ridge_strength_threshold` are snapped to paths of the mesh's own
     edges (never a triangulation diagonal) by Dijkstra with cost
     length x (1 + distance to the line / h) and kept only along their sharp
     stretches (`options.sharp_at_resolution`) between flat flanks
     (`options.sharp_flank_contrast`); runs of snapped edges along a
     crease (or boundary), within `options.duplicate_rings` face rings of it,
     are dropped;
  4. gaps of up to `options.gap_max_edges` edges that continue a free end
     (onto another free end or a trim) are closed, straight or, where the
     trim stair-steps across a crease, zig-zagging within its corridor
     (`options.gap_corridor_span`), trims with a free end
     shorter than `options.min_spur_edges` are dropped, and of two chains that
     fork around one folded face the weaker is dropped (`options.unfold_faces`);
  5. so are isolated kinks: trims that meet no other trim and no boundary,
     open with fewer than `options.min_isolated_edges` edges or closed around
     a single face; the union is chained into curves split at corners
     (vertices with a number of trim edges other than 2).

  The result is deterministic (independent of `options.curvature.threads`).

  \param ctx the mesh context (normals, mean edge length).
  \param curvatures the jet-fitting result for the same mesh (only read when
         `options.ridges` is set), e.g. from `compute_principal_curvatures(ctx)`:
         later stages reuse it.
  \param options thresholds.
  \param statistics if not null, receives counters of the intermediate steps.
  \throws std::invalid_argument if `options.ridges` is set and `curvatures`
          does not have one entry per vertex of the mesh.
*/
template <class PolygonMesh, class VertexPointMap, class GeomTraits>
std::vector<Trim_curve<PolygonMesh>>
detect_trim_curves(const Mesh_context<PolygonMesh, VertexPointMap, GeomTraits>& ctx,
                   const Principal_curvatures<PolygonMesh,
                                              typename Mesh_context<PolygonMesh, VertexPointMap, GeomTraits>::Geom_traits>&
                       curvatures,
                   const Trim_curve_options& options = Trim_curve_options(),
                   Trim_curve_statistics* statistics = nullptr)
{
  using Graph = internal::Edge_graph<PolygonMesh>;
  const PolygonMesh& pm = ctx.mesh();
  Trim_curve_statistics stats;
  const Graph g = Graph::build(pm, ctx);
  const std::size_t nv = g.number_of_vertices(), ne = g.number_of_edges();
  std::vector<signed char> source(ne, internal::no_trim);
  const signed char boundary = internal::boundary_source, crease = internal::crease_source,
                    ridge = internal::ridge_source;

  // 1. Boundaries.
  if(options.boundaries)
    for(std::size_t e = 0; e < ne; ++e)
      if(g.border[e]) {
        source[e] = boundary;
        ++stats.boundary_edges;
      }

  // 2. Dihedral creases; 3. ridges, snapped to mesh edges and merged with
  // them; both kept only where sharp at the mesh's resolution.
  if(options.ridges && curvatures.size() != nv)
    throw std::invalid_argument("detect_trim_curves: the curvatures are not those of this mesh");
  internal::Trim_sharpness<Mesh_context<PolygonMesh, VertexPointMap, GeomTraits>, Graph> sharpness(ctx, g, options);
  std::vector<unsigned char> band; // two-row band candidates (`options.crease_bands`)
  if(options.creases)
    internal::mark_creases(ctx, g, options, sharpness, source, band, stats);
  if(options.ridges && nv > 0)
    internal::add_ridges(ctx, g, curvatures, options, sharpness, source, stats);

  // 4. Gaps, spurs, chaining. Short ridge fragments go first, so that closing a
  // gap cannot turn one into a connector.
  const std::size_t early = (std::min)(internal::early_spur_edges, options.min_spur_edges);
  stats.spur_edges_removed = internal::remove_spurs(g, source, early, boundary, ridge, early);
  if(options.close_gaps)
    stats.gaps_closed = internal::close_gaps(g, source, options.gap_max_edges, options.gap_max_turn_deg,
                                             [=](signed char a, signed char b) {
      return (a == crease && (b == crease || b == boundary)) ? crease : ridge;
    }, options.gap_max_edge_ratio, options.gap_corridor_span, options.gap_corridor_width);
  stats.spur_edges_removed += internal::remove_spurs(g, source, options.min_spur_edges, boundary, ridge, early);
  if(options.unfold_faces)
    stats.unfolded_edges = internal::unfold_trim_faces(ctx, g, source);
  stats.notch_rungs_removed = internal::flatten_row_notches(ctx, g, source, band, options.notch_max_edges);
  // 5. Isolated kinks.
  stats.isolated_edges_removed = internal::remove_isolated_kinks(pm, g, source, options.min_isolated_edges,
                                                                 sharpness.filter(), options.sharp_flank_contrast, band);

  if(statistics != nullptr) {
    stats.invalid_curvature_vertices = options.ridges ? curvatures.number_of_invalid_vertices() : 0;
    *statistics = stats;
  }
  return internal::make_trim_curves(pm, g, source);
}

/*!
  \ingroup PkgFlowRepRef
  Same as above; computes the principal curvatures itself (with
  `options.curvature`) when `options.ridges` is set.
*/
template <class PolygonMesh, class VertexPointMap, class GeomTraits>
std::vector<Trim_curve<PolygonMesh>>
detect_trim_curves(const Mesh_context<PolygonMesh, VertexPointMap, GeomTraits>& ctx,
                   const Trim_curve_options& options = Trim_curve_options(),
                   Trim_curve_statistics* statistics = nullptr)
{
  using Context = Mesh_context<PolygonMesh, VertexPointMap, GeomTraits>;
  if(options.ridges)
    return detect_trim_curves(ctx, compute_principal_curvatures(ctx, options.curvature), options, statistics);
  const Principal_curvatures<PolygonMesh, typename Context::Geom_traits> none(
      CGAL::get_initialized_vertex_index_map(ctx.mesh()), 0);
  return detect_trim_curves(ctx, none, options, statistics);
}

/*!
  \ingroup PkgFlowRepRef
  Detects the trim curves of `pm` (see the overload taking a `Mesh_context`).

  \tparam PolygonMesh a model of `FaceListGraph`.
  \param pm the mesh (any polygons: quads, triangles, n-gons).
  \param options thresholds.
  \param np optional named parameters:
  \cgalNamedParamsBegin
    \cgalParamNBegin{vertex_point_map}
      \cgalParamDescription{a property map associating points to the vertices of `pm`}
      \cgalParamDefault{`boost::get(CGAL::vertex_point, pm)`}
    \cgalParamNEnd
    \cgalParamNBegin{geom_traits}
      \cgalParamDescription{an instance of a geometric traits class (a kernel)}
      \cgalParamDefault{the kernel of the point type}
    \cgalParamNEnd
  \cgalNamedParamsEnd
*/
template <class PolygonMesh, class NamedParameters = parameters::Default_named_parameters>
std::vector<Trim_curve<PolygonMesh>> detect_trim_curves(const PolygonMesh& pm,
                                                        const Trim_curve_options& options = Trim_curve_options(),
                                                        const NamedParameters& np = parameters::default_values())
{
  using VPM = typename CGAL::GetVertexPointMap<PolygonMesh, NamedParameters>::const_type;
  using GT = typename CGAL::GetGeomTraits<PolygonMesh, NamedParameters>::type;
  using parameters::choose_parameter;
  using parameters::get_parameter;
  const VPM vpm = choose_parameter(get_parameter(np, internal_np::vertex_point), get_const_property_map(vertex_point, pm));
  const GT gt = choose_parameter<GT>(get_parameter(np, internal_np::geom_traits));
  const Mesh_context<PolygonMesh, VPM, GT> ctx(pm, vpm, gt);
  return detect_trim_curves(ctx, options, static_cast<Trim_curve_statistics*>(nullptr));
}

/*!
  \ingroup PkgFlowRepRef
  The per-edge "is a trim edge" mask of a list of curves, indexed by the mesh's
  (initialized) edge index.
*/
template <class PolygonMesh>
std::vector<bool> trim_edge_mask(const PolygonMesh& pm, const std::vector<Trim_curve<PolygonMesh>>& curves)
{
  const auto eim = CGAL::get_initialized_edge_index_map(pm);
  std::vector<bool> mask(static_cast<std::size_t>(num_edges(pm)), false);
  for(const Trim_curve<PolygonMesh>& c : curves)
    for(auto h : c.halfedges)
      mask[get(eim, edge(h, pm))] = true;
  return mask;
}

/*!
  \ingroup PkgFlowRepRef
  A chain of mesh edges found by `chain_mesh_edges()`: a path between two
  corners, or a loop.
*/
template <class PolygonMesh>
struct Mesh_edge_chain
{
  /// The vertices in order; a closed chain does not repeat its first vertex.
  std::vector<typename boost::graph_traits<PolygonMesh>::vertex_descriptor> vertices;
  /// `halfedges[i]`: from `vertices[i]` to `vertices[i + 1]` (mod n if closed).
  std::vector<typename boost::graph_traits<PolygonMesh>::halfedge_descriptor> halfedges;
  /// Whether the chain is a loop.
  bool closed = false;
};

/*!
  \ingroup PkgFlowRepRef
  Chains the edges `e` of the mesh of `ctx` for which `is_chain_edge(e)` holds
  into maximal paths whose interior vertices have exactly two chained edges:
  paths between corners (vertices with another number of chained edges), and
  loops without a corner. This is the rule by which trim edges become trim
  curves (§7.1.1), without the spur and gap rules of `detect_trim_curves()`; it
  turns any edge set (region boundaries, a peer method's feature lines) into
  curves. Deterministic: corners and edges are visited in index order.
  \tparam EdgePredicate callable as `bool(edge_descriptor)`.
*/
template <class PolygonMesh, class VertexPointMap, class GeomTraits, class EdgePredicate>
std::vector<Mesh_edge_chain<PolygonMesh>>
chain_mesh_edges(const Mesh_context<PolygonMesh, VertexPointMap, GeomTraits>& ctx, EdgePredicate is_chain_edge)
{
  const PolygonMesh& pm = ctx.mesh();
  using Graph = internal::Edge_graph<PolygonMesh>;
  const Graph g = Graph::build(pm, ctx);
  std::vector<signed char> mask(g.number_of_edges(), internal::no_trim);
  for(std::size_t e = 0; e < g.number_of_edges(); ++e)
    if(is_chain_edge(edge(g.he[e], pm)))
      mask[e] = 0;
  std::vector<Mesh_edge_chain<PolygonMesh>> chains;
  for(const internal::Edge_chain& c : internal::chain_trim_edges(g, mask)) {
    Mesh_edge_chain<PolygonMesh> out;
    out.closed = c.closed;
    for(std::size_t i = 0; i < c.vertices.size(); ++i) {
      out.vertices.push_back(g.vertex[c.vertices[i]]);
      if(i < c.edges.size())
        out.halfedges.push_back(g.halfedge_from(c.edges[i], c.vertices[i], pm));
    }
    chains.push_back(std::move(out));
  }
  return chains;
}

} // namespace FlowRep
} // namespace CGAL

#endif // CGAL_FLOWREP_DETECT_TRIM_CURVES_H
