// SPDX-License-Identifier: GPL-3.0-or-later
// Copyright (c) 2026 The FlowRep developers.
#ifndef CGAL_FLOWREP_EXTRACT_FLOWLINES_H
#define CGAL_FLOWREP_EXTRACT_FLOWLINES_H

/// \file extract_flowlines.h
/// \ingroup PkgFlowRepRef
/// Stages 2–5 of the pipeline (doc/manual.md): initial strands, initial
/// (conservative) flowlines, reliable strands and reliable flowlines
/// (thesis chapter 6, Algorithm 1).

#include <CGAL/FlowRep/Correlation_clustering.h>
#include <CGAL/FlowRep/flowline_costs.h>
#include <CGAL/FlowRep/internal/flowline_affinity.h>
#include <CGAL/FlowRep/internal/flowline_mesh_data.h>
#include <CGAL/FlowRep/internal/flowline_paths.h>
#include <CGAL/FlowRep/internal/reliable_flowlines.h>

#include <boost/graph/graph_traits.hpp>

#include <chrono>
#include <cmath>
#include <cstddef>
#include <stdexcept>
#include <type_traits>
#include <utility>
#include <vector>

namespace CGAL {
namespace FlowRep {

/*!
  \ingroup PkgFlowRepRef
  A flowline: a path of mesh edges following a principal-curvature direction.
  Consecutive vertices share a mesh edge; a closed flowline also has an edge
  from its last vertex back to its first, and does not repeat the first
  vertex at the end (`vertices.front() != vertices.back()`).
*/
template <class PolygonMesh>
struct Flowline
{
  /// Vertex type of the mesh.
  using vertex_descriptor = typename boost::graph_traits<PolygonMesh>::vertex_descriptor;
  /// The ordered vertices of the path.
  std::vector<vertex_descriptor> vertices;
  /// `true` for a closed loop.
  bool closed = false;
  /// Id of the strand (cluster) the flowline belongs to: the initial strand
  /// for initial flowlines, the reliable strand for reliable ones.
  std::size_t strand = std::size_t(-1);

  /// Number of mesh edges of the path.
  std::size_t number_of_edges() const
  {
    return vertices.empty() ? 0 : (closed ? vertices.size() : vertices.size() - 1);
  }
};

/*!
  \ingroup PkgFlowRepRef
  Parameters of `extract_flowlines()`. Angles are in degrees
  (doc/design_decisions.md, "Flowline extraction"); defaults are the thesis
  values (§6.1.1, §6.2.1).
*/
struct Flowline_extraction_options
{
  /// \name Edge affinity graph G1 (§6.1.1)
  /// @{

  /// w_n of Eq. 6.1, the weight of orthogonal edges sharing a vertex (negative). Default −5.
  double w_n = -5;
  /// σ1 of Eq. 6.1 for edges sharing a vertex, degrees. Default 5°.
  double sigma1 = 5;
  /// σ2 of Eq. 6.1 (also used on flowline ends in G2), degrees. Default 15°.
  double sigma2 = 15;
  /// w_p of Eq. 6.2, the weight of opposite quad edges. Default 0.05.
  double w_p = 0.05;
  /// σ3 of Eqs. 6.2 and 6.3, degrees. Default 5°.
  double sigma3 = 5;
  /// @}

  /// \name Flowline affinity graph G2 (§6.2.1)
  /// @{

  /// σ1 of Eq. 6.1 on the end tangents of initial flowlines, degrees. Default 7.5°.
  double sigma1_flowline = 7.5;
  /// Length over which flowline end tangents are averaged, in mean edge lengths. Default 5.
  double tangent_window = 5;
  /// Arc weight between crossing flowlines. Default −25.
  double crossing_weight = -25;
  /// @}

  /// \name Flowline formation (§6.1.2, §6.2.2)
  /// @{

  /// Largest turn, in degrees, between consecutive edges of a flowline at a
  /// vertex, measured in the vertex's tangent plane. Initial flowlines end
  /// where their strand turns more; reliable flowlines join initial ones only
  /// through turns up to this angle, except at trim vertices (where they may
  /// cross a sharp feature, doc/design_decisions.md, "Flowline extraction").
  /// Default 45°.
  double max_turn_angle = 45;
  /// Largest angle, in degrees, between the averaged end tangents of two
  /// initial flowlines that a reliable flowline joins. Default 45° (the
  /// positive branch of Eq. 6.1).
  double max_join_angle = 45;
  /// Largest turn, in degrees, of the joins that make reliable flowlines
  /// (§6.2.2) and of the near-miss bridges, both in the tangent plane and
  /// between end tangents; 0 (the default) keeps `max_turn_angle` and
  /// `max_join_angle` there. Above 60° a reliable flowline may pass a valence-3
  /// vertex; `flowrep` takes 90° only as a last resort, for a network that
  /// leaves a region at or above d_max otherwise (doc/design_decisions.md,
  /// "Reliable joins through valence-3 vertices, a last resort").
  double reliable_join_angle = 0;
  /// Split spirals where they complete a turn (doc/design_decisions.md,
  /// "Flowline extraction"). Default `true`.
  bool split_spirals = true;
  /// Number of split phases tried per spiral; the most projectable wins. Default 8.
  std::size_t spiral_phase_candidates = 8;
  /// Longest chain of opposite quad edges followed when looking for the
  /// earlier edge a spiral has come back to (doc/design_decisions.md, "Flowline
  /// extraction"), in edges: spirals whose turns lie further apart than this are
  /// not split. Default 64.
  std::size_t spiral_chain_limit = 64;
  /// Treat border edges as trim edges (boundary loops are trim
  /// curves, §7.1.1) even if the trim map does not say so. Default `true`.
  bool border_edges_are_trim = true;
  /// @}

  /// Projectivity p_f (§5.2.1, Eq. 5.5) that ranks alternatives: closed
  /// loops and open paths of equal length, spiral split phases. An open end
  /// at a trim vertex counts as a flowline–trim T-junction. Thesis defaults.
  Projectivity_options projectivity;

  /// Options of both correlation-clustering rounds.
  Correlation_clustering_options clustering;
};

/*!
  \ingroup PkgFlowRepRef
  Counters and timings of one `extract_flowlines()` run. Times are wall-clock seconds.
*/
struct Flowline_extraction_statistics
{
  std::size_t edge_graph_nodes = 0;       ///< nodes of G1 (non-trim edges)
  std::size_t edge_graph_arcs = 0;        ///< arcs of G1
  std::size_t flowline_graph_nodes = 0;   ///< nodes of G2 (initial flowlines)
  std::size_t flowline_graph_arcs = 0;    ///< arcs of G2
  std::size_t initial_strands = 0;        ///< clusters of G1
  std::size_t reliable_strands = 0;       ///< clusters of G2
  double initial_objective = 0;           ///< Σ c_e inside clusters of G1
  double reliable_objective = 0;          ///< Σ c_e inside clusters of G2
  std::size_t initial_spiral_splits = 0;  ///< pieces added by splitting initial spirals
  std::size_t reliable_spiral_splits = 0; ///< pieces added by splitting reliable spirals
  double mean_initial_edges = 0;          ///< mean edge count of the initial flowlines
  double mean_reliable_edges = 0;         ///< mean edge count of the reliable flowlines
  double time_edge_graph = 0;             ///< building G1
  double time_initial_clustering = 0;     ///< clustering G1
  double time_initial_flowlines = 0;      ///< tracing and splitting initial flowlines
  double time_flowline_graph = 0;         ///< building G2
  double time_reliable_clustering = 0;    ///< clustering G2
  double time_reliable_flowlines = 0;     ///< joining and splitting reliable flowlines
  double time_total = 0;                  ///< everything, including the mesh flattening
};

/*!
  \ingroup PkgFlowRepRef
  Output of `extract_flowlines()`.
*/
template <class PolygonMesh>
struct Flowline_extraction_result
{
  /// "No strand": the label of trim edges.
  static constexpr std::size_t npos = std::size_t(-1);
  /// Initial (conservative) flowlines, §6.1.2; `strand` = initial strand.
  std::vector<Flowline<PolygonMesh>> initial_flowlines;
  /// Reliable flowlines, §6.2.2; `strand` = reliable strand. The optimizer's input.
  std::vector<Flowline<PolygonMesh>> reliable_flowlines;
  /// Initial strand of each edge, by the context's edge index; `npos` for trim edges.
  std::vector<std::size_t> initial_strand_of_edge;
  /// Reliable strand of each edge, by edge index; `npos` for trim edges.
  std::vector<std::size_t> reliable_strand_of_edge;
  /// Counters and timings.
  Flowline_extraction_statistics statistics;
};

namespace internal {
namespace flowlines {

template <class Context>
using Context_mesh_t = std::decay_t<decltype(std::declval<const Context&>().mesh())>;

template <class PolygonMesh, class MeshData>
Flowline<PolygonMesh> make_flowline(const MeshData& d, const Edge_path& p)
{
  Flowline<PolygonMesh> f;
  f.closed = p.closed;
  f.strand = p.strand;
  f.vertices.reserve(p.verts.size());
  for(std::size_t v : p.verts)
    f.vertices.push_back(d.vertex[v]);
  return f;
}

template <class MeshData>
std::vector<Edge_path> split_spirals(const MeshData& d, std::vector<Edge_path> paths, const std::vector<std::size_t>& label,
                                     const Flowline_extraction_options& opt, const Path_scorer& score,
                                     std::size_t& splits)
{
  if(!opt.split_spirals)
    return paths;
  Spiral_splitter<MeshData> splitter(d, label, opt.spiral_chain_limit, opt.spiral_phase_candidates, score);
  std::vector<Edge_path> out;
  out.reserve(paths.size());
  for(const Edge_path& p : paths)
    for(Edge_path& q : splitter.split(p, splits))
      out.push_back(std::move(q));
  return out;
}

inline void check_options(const Flowline_extraction_options& o)
{
  auto positive = [](double x) { return x > 0 && std::isfinite(x); };
  auto angle = [](double x) { return x >= 0 && x <= 180; };
  if(!positive(o.sigma1) || !positive(o.sigma2) || !positive(o.sigma3) || !positive(o.sigma1_flowline) ||
     !positive(o.tangent_window))
    throw std::invalid_argument("extract_flowlines: sigma1, sigma2, sigma3, sigma1_flowline and tangent_window must be positive");
  if(!angle(o.max_turn_angle) || !angle(o.max_join_angle) || !angle(o.reliable_join_angle))
    throw std::invalid_argument("extract_flowlines: max_turn_angle, max_join_angle and reliable_join_angle must be in [0, 180] degrees");
  if(!std::isfinite(o.w_n) || !std::isfinite(o.w_p) || !std::isfinite(o.crossing_weight))
    throw std::invalid_argument("extract_flowlines: w_n, w_p and crossing_weight must be finite");
}

inline double mean_edges(const std::vector<Edge_path>& paths)
{
  if(paths.empty())
    return 0;
  double s = 0;
  for(const Edge_path& p : paths)
    s += double(p.edges.size());
  return s / double(paths.size());
}

} // namespace flowlines
} // namespace internal

/*!
  \ingroup PkgFlowRepRef
  Extracts the flowlines of a curvature-aligned quad-dominant mesh (thesis
  chapter 6, Algorithm 1, with the choices of doc/design_decisions.md, "Flowline
  extraction"):

  1. G1: one node per non-trim edge; arcs between edges sharing a vertex
     (Eq. 6.1) and between opposite edges of quads (Eq. 6.2).
  2. Initial strands: correlation clustering of G1.
  3. Initial flowlines: each strand's edges, cut at irregular vertices, trim
     vertices and wherever the strand does not continue straight (§6.1.2);
     spirals are cut where they complete a turn (doc/design_decisions.md,
     "Flowline extraction").
  4. G2: one node per initial flowline; arcs for shared ends (Eq. 6.1 on end
     tangents with σ1 = `sigma1_flowline`), crossings (`crossing_weight`) and
     opposite edges (Eq. 6.3).
  5. Reliable strands: correlation clustering of G2.
  6. Reliable flowlines: per strand, closed loops first (most projectable
     first), then the longest open paths that cannot be extended (ties: most
     projectable), joining initial flowlines only where their end tangents
     agree; spirals are cut again.

  Trim edges take no part in flowlines; reliable flowlines may pass through
  trim vertices (doc/design_decisions.md, "Flowline extraction"). Every non-trim
  edge lies in exactly one initial and exactly one reliable flowline. The result
  is deterministic.

  \tparam Context `Mesh_context<PolygonMesh, ...>` or any type with the same
          `vertex_descriptor` type and accessors (`mesh()`, `point(v)`,
          `vertex_normal(v)`, `face_normal(f)`,
          `index(v)`, `index(e)`, `number_of_vertices()`, `number_of_edges()`,
          `is_regular(v)`, `is_border(v)`, `is_border(e)`, `mean_edge_length()`).
  \tparam TrimEdgeMap either a `std::vector<bool>` (or any `std::vector` of
          values convertible to `bool`) indexed by the context's edge index, or
          a readable property map from edge descriptors to `bool`.

  \param ctx the mesh context (normals define the tangent planes).
  \param is_trim_edge which edges belong to trim curves (boundaries, creases).
  \param options parameters (thesis defaults).

  \throws std::invalid_argument if a vector mask does not have one entry per
          edge, or an option is out of range (a σ or the tangent window not
          positive, an angle limit outside [0°, 180°], a non-finite weight).
*/
template <class Context, class TrimEdgeMap>
Flowline_extraction_result<internal::flowlines::Context_mesh_t<Context>>
extract_flowlines(const Context& ctx, const TrimEdgeMap& is_trim_edge,
                  const Flowline_extraction_options& options = Flowline_extraction_options())
{
  namespace fl = internal::flowlines;
  using PolygonMesh = fl::Context_mesh_t<Context>;
  using Clock = std::chrono::steady_clock;
  using fl::Edge_path;
  using fl::fl_npos;
  auto seconds = [](Clock::time_point a, Clock::time_point b) { return std::chrono::duration<double>(b - a).count(); };

  fl::check_options(options);
  Flowline_extraction_result<PolygonMesh> result;
  auto& st = result.statistics;
  const auto t_start = Clock::now();
  const auto d = fl::make_flowline_mesh_data(ctx, is_trim_edge, options.border_edges_are_trim);

  fl::Affinity_weights w;
  w.w_n = options.w_n;
  w.sigma1 = options.sigma1;
  w.sigma2 = options.sigma2;
  w.w_p = options.w_p;
  w.sigma3 = options.sigma3;
  w.sigma1_flowline = options.sigma1_flowline;
  w.crossing_weight = options.crossing_weight;
  w.tangent_window = options.tangent_window;
  // p_f of §5.2.1 (flowline_costs.h); an open end at a trim vertex is a
  // flowline-trim T-junction (endiness 30), any other open end costs 60.
  std::vector<typename Context::vertex_descriptor> scratch_path;
  const fl::Path_scorer score = [&](const std::vector<std::size_t>& verts, bool closed) {
    scratch_path.clear();
    for(std::size_t v : verts)
      scratch_path.push_back(d.vertex[v]);
    const auto& po = options.projectivity;
    auto endiness = [&](std::size_t v) { return d.vertex_is_trim[v] ? po.trim_t_endiness : po.other_endiness; };
    const double e1 = verts.empty() ? 0 : endiness(verts.front()), e2 = verts.empty() ? 0 : endiness(verts.back());
    return path_projectivity(ctx, scratch_path, closed, e1, e2, po).value_deg;
  };

  // 1. G1 (Eqs. 6.1, 6.2).
  auto t0 = Clock::now();
  std::vector<std::size_t> node_of_edge, edge_of_node;
  const fl::Affinity_graph g1 = fl::build_edge_graph(d, w, node_of_edge, edge_of_node);
  st.edge_graph_nodes = num_vertices(g1);
  st.edge_graph_arcs = num_edges(g1);
  auto t1 = Clock::now();
  st.time_edge_graph = seconds(t0, t1);

  // 2. Initial strands.
  std::vector<std::size_t> initial_label(d.ne, fl_npos);
  if(num_vertices(g1) > 0) {
    const Correlation_clustering_result cc1 =
        correlation_clustering(g1, get(&fl::Affinity_arc::weight, g1), options.clustering);
    st.initial_objective = cc1.objective;
    st.initial_strands = cc1.number_of_clusters;
    for(std::size_t i = 0; i < edge_of_node.size(); ++i)
      initial_label[edge_of_node[i]] = cc1.cluster[i];
  }
  t0 = Clock::now();
  st.time_initial_clustering = seconds(t1, t0);

  // 3. Initial flowlines (§6.1.2; doc/design_decisions.md, "Flowline
  //    extraction").
  std::vector<Edge_path> initial = fl::trace_strand_paths(d, initial_label, options.max_turn_angle);
  initial = fl::split_spirals(d, std::move(initial), initial_label, options, score, st.initial_spiral_splits);
  t1 = Clock::now();
  st.time_initial_flowlines = seconds(t0, t1);

  // 4. G2 (Eqs. 6.1, 6.3, crossings).
  const fl::Affinity_graph g2 = fl::build_flowline_graph(d, initial, w);
  st.flowline_graph_nodes = num_vertices(g2);
  st.flowline_graph_arcs = num_edges(g2);
  t0 = Clock::now();
  st.time_flowline_graph = seconds(t1, t0);

  // 5. Reliable strands.
  std::vector<std::size_t> reliable_of_initial(initial.size(), fl_npos);
  if(num_vertices(g2) > 0) {
    const Correlation_clustering_result cc2 =
        correlation_clustering(g2, get(&fl::Affinity_arc::weight, g2), options.clustering);
    st.reliable_objective = cc2.objective;
    st.reliable_strands = cc2.number_of_clusters;
    for(std::size_t i = 0; i < initial.size(); ++i)
      reliable_of_initial[i] = cc2.cluster[i];
  }
  std::vector<std::size_t> reliable_label(d.ne, fl_npos);
  for(std::size_t i = 0; i < initial.size(); ++i)
    for(std::size_t e : initial[i].edges)
      reliable_label[e] = reliable_of_initial[i];
  t1 = Clock::now();
  st.time_reliable_clustering = seconds(t0, t1);

  // 6. Reliable flowlines (§6.2.2).
  fl::Reliable_extraction_parameters rp;
  rp.max_join_angle = options.max_join_angle;
  rp.max_turn_angle = options.max_turn_angle;
  rp.tangent_window = options.tangent_window;
  if(options.reliable_join_angle > 0)
    rp.max_join_angle = rp.max_turn_angle = options.reliable_join_angle;
  std::vector<Edge_path> reliable = fl::Flowline_joiner<std::decay_t<decltype(d)>>(d, initial, reliable_of_initial, rp, score).extract();
  for(const Edge_path& p : reliable) // a bridged flowline keeps one strand (reliable_flowlines.h)
    for(std::size_t e : p.edges)
      reliable_label[e] = p.strand;
  reliable = fl::split_spirals(d, std::move(reliable), reliable_label, options, score, st.reliable_spiral_splits);
  t0 = Clock::now();
  st.time_reliable_flowlines = seconds(t1, t0);

  // Output.
  st.mean_initial_edges = fl::mean_edges(initial);
  st.mean_reliable_edges = fl::mean_edges(reliable);
  result.initial_strand_of_edge = std::move(initial_label);
  result.reliable_strand_of_edge = std::move(reliable_label);
  result.initial_flowlines.reserve(initial.size());
  for(const Edge_path& p : initial)
    result.initial_flowlines.push_back(fl::make_flowline<PolygonMesh>(d, p));
  result.reliable_flowlines.reserve(reliable.size());
  for(const Edge_path& p : reliable)
    result.reliable_flowlines.push_back(fl::make_flowline<PolygonMesh>(d, p));
  st.time_total = seconds(t_start, Clock::now());
  return result;
}

} // namespace FlowRep
} // namespace CGAL

#endif // CGAL_FLOWREP_EXTRACT_FLOWLINES_H
