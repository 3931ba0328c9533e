// SPDX-License-Identifier: GPL-3.0-or-later
// Copyright (c) 2026 The FlowRep developers.
#ifndef CGAL_FLOWREP_CURVE_NETWORK_H
#define CGAL_FLOWREP_CURVE_NETWORK_H

/// \file Curve_network.h
/// \ingroup PkgFlowRepRef
/// The network model of stage 6 (thesis §4.1): curves on mesh
/// edges, junctions, and the regions (cycles) they bound, kept up to date
/// incrementally under insertion, removal and shortening of curves.

#include <CGAL/FlowRep/Mesh_context.h>
#include <CGAL/FlowRep/internal/junction_classification.h>
#include <CGAL/FlowRep/internal/network_region_labels.h>
#include <CGAL/FlowRep/internal/network_undo_log.h>

#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/iterator.h>

#include <algorithm>
#include <cstddef>
#include <map>
#include <set>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace CGAL {
namespace FlowRep {
/// \ingroup PkgFlowRepRef
/// The two kinds of network curves (thesis §4.1).
enum class Curve_kind
{
  TRIM,    ///< open boundary or sharp feature
  FLOWLINE ///< curve following a principal-curvature direction
};

/*!
  \ingroup PkgFlowRepRef
  Junction types (thesis §3.3, §5.2.1, §7.1.3; doc/json_schema.md). The
  classification rules are those of `Curve_network::junction_at()`.
*/
enum class Junction_type
{
  X_CROSSING,          ///< two flowlines cross (valence 4)
  X_FLOWLINE_TRIM,     ///< a flowline crosses a trim curve (valence 4)
  T_FLOWLINE_TRIM,     ///< a flowline ends on a trim curve that passes through (valence 3)
  T_FLOWLINE_FLOWLINE, ///< a flowline ends on a flowline that passes through (valence 3)
  VALENCE2,            ///< L / valence-2 joint: curve ends meet at a vertex with two network edges
  DANGLING,            ///< an open end touching no other network edge (valence 1)
  OTHER                ///< anything else: valence >= 5 (e.g. a pole), trim-only T / X, Y-joints, ...
};

/// \ingroup PkgFlowRepRef
/// Number of `Junction_type` values.
constexpr std::size_t number_of_junction_types = 7;

/// \ingroup PkgFlowRepRef
/// The `network.json` key of a junction type (doc/json_schema.md):
/// `x_crossings`, `x_flowline_trim`, `t_flowline_trim`, `t_flowline_flowline`,
/// `valence2`, `dangling`, `other`.
inline const char* to_string(Junction_type t)
{
  switch(t) {
    case Junction_type::X_CROSSING: return "x_crossings";
    case Junction_type::X_FLOWLINE_TRIM: return "x_flowline_trim";
    case Junction_type::T_FLOWLINE_TRIM: return "t_flowline_trim";
    case Junction_type::T_FLOWLINE_FLOWLINE: return "t_flowline_flowline";
    case Junction_type::VALENCE2: return "valence2";
    case Junction_type::DANGLING: return "dangling";
    case Junction_type::OTHER: return "other";
  }
  return "other";
}

/// \ingroup PkgFlowRepRef
/// The `network.json` name of a curve kind: `trim` or `flowline`.
inline const char* to_string(Curve_kind k) { return k == Curve_kind::TRIM ? "trim" : "flowline"; }

/*!
  \ingroup PkgFlowRepRef
  One curve of a `Curve_network`: an ordered path of mesh vertices in which
  consecutive vertices share a mesh edge. A closed curve also uses the edge
  from the last vertex back to the first; the first vertex is *not* repeated
  at the end.
*/
template <class PolygonMesh>
struct Network_curve
{
  /// Vertex of the mesh.
  using vertex_descriptor = typename boost::graph_traits<PolygonMesh>::vertex_descriptor;

  Curve_kind kind = Curve_kind::FLOWLINE;   ///< trim curve or flowline
  std::vector<vertex_descriptor> vertices;  ///< the vertex path; closed: first != last
  bool closed = false;                      ///< closed loop (uses the edge last -> first)
  std::size_t strand = std::size_t(-1);     ///< reliable strand id of a flowline; -1 = none

  /// Number of mesh edges the curve uses.
  std::size_t number_of_edges() const
  {
    if(vertices.size() < 2)
      return 0;
    return closed ? vertices.size() : vertices.size() - 1;
  }
};

/*!
  \ingroup PkgFlowRepRef

  A network of trim curves and flowlines on a polygon mesh (thesis §4.1) with
  its junctions and its *regions* (the cycles): the maximal sets of faces
  connected across edges that carry no network curve.

  Region maintenance is incremental: removing a curve merges the regions on
  both sides of each edge that stops being a network edge (union by size: the
  smaller region's faces are relabelled into the larger one, which keeps its
  id); inserting a curve flood-fills only the regions that contain one of its
  new edges and splits them into their connected components (the largest
  component keeps the id). A region id is never reused; `changed_regions()`,
  `removed_regions()` and `region_stamp()` tell callers whose cached
  descriptiveness is stale. `recompute_regions()` rebuilds everything from
  scratch (for testing).

  Curve ids are stable (never reused) and returned by `add_curve()`.

  Tentative edits: operations made between `begin_undo()` and `end_undo()`
  are recorded and `undo_to()` reverts them exactly, restoring the curve ids,
  region ids, face lists and region stamps they had (a cache keyed by
  `(r, region_stamp(r))` stays valid), in time proportional to the faces that
  changed region, with no flood fill.

  The network keeps a reference to the `Mesh_context` (and through it to the
  mesh): both must outlive it and must not change while it is in use. Const
  member functions (and the measures of `descriptiveness.h` and
  `flowline_costs.h`, which only read the network) keep no scratch state and
  may run concurrently while nobody modifies the network.

  \tparam PolygonMesh a model of `FaceListGraph` and `HalfedgeListGraph`.
  \tparam VertexPointMap, GeomTraits as in `Mesh_context`.
*/
template <class PolygonMesh, class VertexPointMap = CGAL::Default, class GeomTraits = CGAL::Default>
class Curve_network
{
  using GT = boost::graph_traits<PolygonMesh>;

public:
  /// \name Types
  /// @{

  /// The per-mesh data the network reads (normals, indices, border flags).
  using Context = Mesh_context<PolygonMesh, VertexPointMap, GeomTraits>;
  /// A network curve.
  using Curve = Network_curve<PolygonMesh>;
  /// Vertex of the mesh.
  using vertex_descriptor = typename GT::vertex_descriptor;
  /// Halfedge of the mesh.
  using halfedge_descriptor = typename GT::halfedge_descriptor;
  /// Edge of the mesh.
  using edge_descriptor = typename GT::edge_descriptor;
  /// Face of the mesh.
  using face_descriptor = typename GT::face_descriptor;

  /// A vertex where curves meet or end.
  struct Junction
  {
    vertex_descriptor vertex;  ///< the mesh vertex
    std::size_t valence = 0;   ///< number of distinct network edges incident to `vertex`
    Junction_type type = Junction_type::OTHER; ///< classification (see `junction_at()`)
  };

  /// One passage of a curve through a vertex: curve id and index in its vertex path.
  struct Visit
  {
    std::size_t curve;    ///< curve id
    std::size_t position; ///< index of the vertex in the curve's path
  };

  /// "No region": returned by `region_of()` for a null face.
  static constexpr std::size_t null_region = std::size_t(-1);
  /// @}

  /// An empty network: one region per connected component of the mesh.
  explicit Curve_network(const Context& ctx)
      : m_ctx(ctx), m_mesh(ctx.mesh()),
        m_edge_curves(ctx.number_of_edges()),
        m_vertex_valence(ctx.number_of_vertices(), 0),
        m_vertex_visits(ctx.number_of_vertices()),
        m_labels(ctx)
  {
    recompute_regions();
  }

  /// \name Access
  /// @{

  /// The mesh context the network was built on.
  const Context& context() const { return m_ctx; }
  /// The mesh.
  const PolygonMesh& mesh() const { return m_mesh; }
  /// @}

  /// \name Curves
  /// @{

  /*!
    Inserts a curve and splits the regions it separates.
    \returns its id (stable, never reused).
    \throws std::invalid_argument if the path has fewer than 2 vertices (3 when
            closed), if two consecutive vertices (or last and first of a closed
            curve) do not share a mesh edge, or if a closed path repeats its first vertex at the end.
  */
  std::size_t add_curve(const Curve& c)
  {
    std::vector<edge_descriptor> edges = path_edges(c.vertices, c.closed);
    m_labels.begin_operation();
    const std::size_t id = m_curves.size();
    m_curves.push_back(Record{true, c, {}});
    m_undo.record(Undo_record{Undo_record::CURVE_ADDED, id});
    std::vector<edge_descriptor> added;
    attach(id, std::move(edges), added);
    apply_added_edges(added);
    m_labels.finish_operation();
    return id;
  }

  /*!
    Removes a curve and merges the regions it separated.
    \throws std::out_of_range if `id` is not a curve of the network.
  */
  void remove_curve(std::size_t id)
  {
    check_id(id);
    m_labels.begin_operation();
    if(m_undo.is_recording())
      m_undo.record(Undo_record{Undo_record::CURVE_REMOVED, id, 0, m_curves[id].curve, m_curves[id].edges});
    std::vector<edge_descriptor> freed;
    detach(id, freed);
    m_curves[id].alive = false;
    m_curves[id].curve.vertices.clear();
    apply_removed_edges(freed);
    m_labels.finish_operation();
  }

  /*!
    Replaces the vertex path of curve `id` (e.g. to shorten it at an end),
    keeping its kind, strand and closedness, and updates the regions: the
    regions across edges it no longer uses are merged, those it newly cuts are split.
    \throws std::out_of_range on an unknown id, std::invalid_argument on an invalid path.
  */
  void set_curve_vertices(std::size_t id, std::vector<vertex_descriptor> path)
  {
    check_id(id);
    set_curve_vertices(id, std::move(path), m_curves[id].curve.closed);
  }

  /// As above, also setting whether the curve is closed.
  void set_curve_vertices(std::size_t id, std::vector<vertex_descriptor> path, bool closed)
  {
    check_id(id);
    std::vector<edge_descriptor> edges = path_edges(path, closed);
    m_labels.begin_operation();
    if(m_undo.is_recording())
      m_undo.record(Undo_record{Undo_record::CURVE_PATH, id, 0, m_curves[id].curve, m_curves[id].edges});
    std::vector<edge_descriptor> freed, added;
    relink(id, std::move(path), closed, std::move(edges), freed, added);
    m_labels.merge_across(freed, m_undo); // merge first, then split what the new edges cut
    m_labels.split_at(added, m_edge_curves, m_undo);
    m_labels.finish_operation();
  }

  /// `true` if `id` is a live curve.
  bool has_curve(std::size_t id) const { return id < m_curves.size() && m_curves[id].alive; }

  /// The curve with id `id` (precondition: `has_curve(id)`).
  const Curve& curve(std::size_t id) const { return m_curves[id].curve; }

  /// The mesh edges of curve `id` in path order.
  const std::vector<edge_descriptor>& curve_edges(std::size_t id) const { return m_curves[id].edges; }

  /// Ids of all live curves, increasing.
  std::vector<std::size_t> curve_ids() const
  {
    std::vector<std::size_t> ids;
    for(std::size_t i = 0; i < m_curves.size(); ++i)
      if(m_curves[i].alive)
        ids.push_back(i);
    return ids;
  }

  /// Number of live curves.
  std::size_t number_of_curves() const { return m_number_of_curves; }
  /// @}

  /// \name Edges and vertices
  /// @{

  /// `true` if at least one curve uses `e`.
  bool is_network_edge(edge_descriptor e) const { return !m_edge_curves[m_ctx.index(e)].empty(); }

  /// Ids of the curves using `e` (one entry per use).
  const std::vector<std::size_t>& curves_on_edge(edge_descriptor e) const { return m_edge_curves[m_ctx.index(e)]; }

  /// Number of distinct network edges incident to `v`.
  std::size_t network_valence(vertex_descriptor v) const { return m_vertex_valence[m_ctx.index(v)]; }

  /// `true` if a network edge is incident to `v`.
  bool is_network_vertex(vertex_descriptor v) const { return network_valence(v) > 0; }

  /// Every passage of a curve through `v` (a closed curve or a self-touching path may pass several times).
  const std::vector<Visit>& visits(vertex_descriptor v) const { return m_vertex_visits[m_ctx.index(v)]; }
  /// @}

  /// \name Regions (cycles)
  /// @{

  /// Number of regions.
  std::size_t number_of_regions() const { return m_labels.number_of_regions(); }

  /// Ids of the regions, increasing.
  std::vector<std::size_t> region_ids() const { return m_labels.region_ids(); }

  /// `true` if `r` is the id of a current region.
  bool has_region(std::size_t r) const { return m_labels.has_region(r); }

  /// The region of face `f`.
  std::size_t region_of(face_descriptor f) const { return m_labels.region_of(f); }

  /// The faces of region `r` (no particular order).
  const std::vector<face_descriptor>& faces_of_region(std::size_t r) const { return m_labels.faces_of_region(r); }

  /*!
    Value of the operation counter when region `r`'s face set or boundary
    last changed (or when it was created). A cache of per-region measures keyed
    by `(r, region_stamp(r))` is always valid.
  */
  std::size_t region_stamp(std::size_t r) const { return m_labels.region_stamp(r); }

  /// Number of mutating operations so far (`add_curve`, `remove_curve`, `set_curve_vertices`, `recompute_regions`).
  std::size_t operation_count() const { return m_labels.operation_count(); }

  /// Regions created or modified by the last operation (increasing ids): their d_c must be recomputed.
  const std::vector<std::size_t>& changed_regions() const { return m_labels.changed_regions(); }

  /// Region ids that ceased to exist in the last operation (increasing).
  const std::vector<std::size_t>& removed_regions() const { return m_labels.removed_regions(); }


  /*!
    `true` if halfedge `h` bounds region `region_of(face(h))`: its face is in a
    region, and its edge is a network edge or the opposite face is null or in
    another region. Both halfedges of a network edge with the same region on both
    sides (a slit, e.g. a dangling curve) are boundary halfedges.
  */
  bool is_boundary_halfedge(halfedge_descriptor h) const
  {
    const face_descriptor f = face(h, m_mesh);
    if(f == GT::null_face())
      return false;
    if(is_network_edge(edge(h, m_mesh)))
      return true;
    return region_of(face(opposite(h, m_mesh), m_mesh)) != region_of(f);
  }

  /*!
    The boundary loops of region `r`: closed cycles of boundary halfedges
    (see `is_boundary_halfedge()`), each in the order of the halfedges' face
    orientation; the region lies to the left of every loop. Empty for a region
    without boundary (e.g. a whole closed surface).

    From each boundary halfedge the next one is found by turning around its
    target inside the region; a full turn around the vertex bounds the search.
    \throws std::logic_error when a full turn finds no boundary halfedge, or the
    next boundary halfedge is not one of the region's (the region labels are
    inconsistent with the mesh: a bug, never seen on a valid network).
  */
  std::vector<std::vector<halfedge_descriptor>> boundary_loops(std::size_t r) const
  {
    std::vector<halfedge_descriptor> hs;
    for(face_descriptor f : faces_of_region(r))
      for(halfedge_descriptor h : CGAL::halfedges_around_face(halfedge(f, m_mesh), m_mesh))
        if(is_boundary_halfedge(h))
          hs.push_back(h);
    std::sort(hs.begin(), hs.end());
    std::vector<char> used(hs.size(), 0);
    auto slot = [&](halfedge_descriptor h) {
      const auto it = std::lower_bound(hs.begin(), hs.end(), h);
      if(it == hs.end() || *it != h)
        throw std::logic_error("Curve_network::boundary_loops(): region " + std::to_string(r) +
                               ": the next boundary halfedge is not on the region's boundary");
      return std::size_t(it - hs.begin());
    };
    std::vector<std::vector<halfedge_descriptor>> loops;
    for(face_descriptor f : faces_of_region(r))
      for(halfedge_descriptor h0 : CGAL::halfedges_around_face(halfedge(f, m_mesh), m_mesh)) {
        if(!is_boundary_halfedge(h0) || used[slot(h0)])
          continue;
        std::vector<halfedge_descriptor> loop;
        halfedge_descriptor h = h0;
        while(!used[slot(h)]) {
          used[slot(h)] = 1;
          loop.push_back(h);
          // Next boundary halfedge: turn around target(h) inside the region's fan, at most
          // once around (its degree bounds the turn, not the number of boundary halfedges:
          // a slit ending at a vertex of valence 200 needs up to 199 steps).
          h = internal::next_boundary_halfedge(
              h, m_mesh, [this](halfedge_descriptor n) { return is_boundary_halfedge(n); },
              "Curve_network::boundary_loops(): region " + std::to_string(r));
        }
        loops.push_back(std::move(loop));
      }
    return loops;
  }

  /*!
    Rebuilds all regions from scratch by flood fill (new ids; for testing and
    as a reset). Counts as an operation: every new region is "changed".
    Ends the undo record (`end_undo()`).
  */
  void recompute_regions()
  {
    end_undo();
    m_labels.recompute_regions(m_edge_curves, m_undo);
  }

  /*!
    Region labels computed from scratch, without touching the network: for each
    face index, the smallest face index of its region. Compare with
    `canonical_region_labels()` to check the incremental maintenance.
  */
  std::vector<std::size_t> region_labels_from_scratch() const { return m_labels.region_labels_from_scratch(m_edge_curves); }

  /// The current (incremental) regions in the canonical form of `region_labels_from_scratch()`.
  std::vector<std::size_t> canonical_region_labels() const { return m_labels.canonical_region_labels(); }
  /// @}

  /// \name Undo
  /// @{

  /*!
    Starts recording the operations that follow for `undo_to()` (if no record
    is open yet) and returns the current position in the record. Nested
    tentative edits take one position each.
  */
  std::size_t begin_undo() { return m_undo.begin(); }

  /// `true` between `begin_undo()` and `end_undo()`.
  bool is_recording_undo() const { return m_undo.is_recording(); }

  /*!
    Reverts the operations recorded since `position` (a value returned by
    `begin_undo()` since the record was opened), latest first: curves,
    junctions and regions are exactly as they were then, with the same ids,
    face lists and stamps. Counts as one operation: `changed_regions()` are
    the regions it brought back or changed, `removed_regions()` those it took
    away. Recording continues.
    \throws std::out_of_range if `position` is beyond the record.
  */
  void undo_to(std::size_t position)
  {
    if(position > m_undo.size())
      throw std::out_of_range("Curve_network::undo_to: position beyond the undo record");
    m_labels.begin_operation();
    while(m_undo.size() > position) {
      revert(m_undo.back());
      m_undo.pop_back();
    }
    m_labels.finish_operation();
  }

  /// Stops recording and forgets the record: the operations become permanent.
  void end_undo() { m_undo.end(); }
  /// @}

  /// \name Junctions
  /// @{

  /*!
    `true` if `v` is a junction: a network vertex that is not a plain passage
    of a single curve (valence 2 with exactly one visit, an interior vertex of
    an open curve or any vertex of a closed one).
  */
  bool is_junction(vertex_descriptor v) const
  {
    const std::size_t val = network_valence(v);
    if(val == 0)
      return false;
    if(val == 2) {
      const auto& vs = visits(v);
      if(vs.size() == 1 && !is_end_visit(vs.front()))
        return false;
    }
    return true;
  }

  /*!
    Classifies vertex `v` (meaningful when `is_junction(v)`; for other vertices
    the type is `OTHER` with valence 0 or 2). Rules, with the *valence* being the
    number of distinct network edges at `v`, a *through* visit being a curve
    passing `v` (interior vertex of an open path, any vertex of a closed one) and
    an *end* visit the first or last vertex of an open curve:
    - valence 1: `DANGLING`;
    - valence 2: `VALENCE2`;
    - valence 3, one through visit and one flowline end: `T_FLOWLINE_TRIM` if the
      through curve is a trim curve, `T_FLOWLINE_FLOWLINE` if it is a flowline;
    - valence 4, the four edges form two *lines* that interleave in the cyclic
      order around `v` (doc/design_decisions.md, "Network model and measures"),
      a line being a through visit or two ends of curves of the same kind on
      opposite edges: `X_CROSSING` for two flowline lines, `X_FLOWLINE_TRIM` for
      a flowline line and a trim line;
    - everything else (valence >= 5, trim-only T or X junctions, three ends at
      valence 3, touching curves, curves sharing edges, ...): `OTHER`.
  */
  Junction junction_at(vertex_descriptor v) const
  {
    return internal::classify_junction(*this, v);
  }

  /// All junctions, in the order of the mesh's vertex range.
  std::vector<Junction> junctions() const
  {
    std::vector<Junction> js;
    for(vertex_descriptor v : vertices(m_mesh))
      if(is_junction(v))
        js.push_back(junction_at(v));
    return js;
  }

  /// `true` if a trim curve passes through `v` (a through visit of a trim
  /// curve, doc/design_decisions.md, "Network model and measures").
  bool trim_passes_through(vertex_descriptor v) const
  {
    for(const Visit& vi : visits(v))
      if(kind(vi.curve) == Curve_kind::TRIM && !is_end_visit(vi))
        return true;
    return false;
  }
  /// @}

private:
  struct Record
  {
    bool alive = false;
    Curve curve;
    std::vector<edge_descriptor> edges;
  };
  using Labels = internal::Network_region_labels<PolygonMesh, Context, Curve>;
  using Undo_record = typename Labels::Undo_record;

  void revert(Undo_record& u)
  {
    switch(u.kind) {
    case Undo_record::CURVE_ADDED: {
      std::vector<edge_descriptor> freed;
      detach(u.id, freed);
      for(edge_descriptor e : freed)
        update_valence(e, -1);
      m_curves[u.id].alive = false;
      m_curves[u.id].curve.vertices.clear();
      break;
    }
    case Undo_record::CURVE_REMOVED: {
      m_curves[u.id].alive = true;
      m_curves[u.id].curve = std::move(u.curve);
      std::vector<edge_descriptor> added;
      attach(u.id, std::move(u.edges), added);
      for(edge_descriptor e : added)
        update_valence(e, +1);
      break;
    }
    case Undo_record::CURVE_PATH: {
      std::vector<edge_descriptor> freed, added;
      relink(u.id, std::move(u.curve.vertices), u.curve.closed, std::move(u.edges), freed, added);
      break;
    }
    default: // a region step
      m_labels.revert(u);
      break;
    }
  }


  Curve_kind kind(std::size_t id) const { return m_curves[id].curve.kind; }

  bool is_end_visit(const Visit& vi) const
  {
    const Curve& c = m_curves[vi.curve].curve;
    return !c.closed && (vi.position == 0 || vi.position + 1 == c.vertices.size());
  }

  void check_id(std::size_t id) const
  {
    if(!has_curve(id))
      throw std::out_of_range("Curve_network: no curve with id " + std::to_string(id));
  }

  std::vector<edge_descriptor> path_edges(const std::vector<vertex_descriptor>& p, bool closed) const
  {
    if(p.size() < (closed ? 3u : 2u))
      throw std::invalid_argument("Curve_network: a curve needs at least 2 vertices (3 if closed)");
    if(closed && p.front() == p.back())
      throw std::invalid_argument("Curve_network: a closed curve must not repeat its first vertex");
    std::vector<edge_descriptor> es;
    const std::size_t ne = closed ? p.size() : p.size() - 1;
    es.reserve(ne);
    for(std::size_t i = 0; i < ne; ++i) {
      const auto hb = halfedge(p[i], p[(i + 1) % p.size()], m_mesh);
      if(!hb.second)
        throw std::invalid_argument("Curve_network: consecutive curve vertices do not share a mesh edge");
      es.push_back(edge(hb.first, m_mesh));
    }
    return es;
  }

  void attach(std::size_t id, std::vector<edge_descriptor> edges, std::vector<edge_descriptor>& added)
  {
    for(edge_descriptor e : edges) {
      auto& list = m_edge_curves[m_ctx.index(e)];
      if(list.empty())
        added.push_back(e);
      list.push_back(id);
    }
    const Curve& c = m_curves[id].curve;
    for(std::size_t i = 0; i < c.vertices.size(); ++i)
      m_vertex_visits[m_ctx.index(c.vertices[i])].push_back(Visit{id, i});
    m_curves[id].edges = std::move(edges);
    ++m_number_of_curves;
  }

  void detach(std::size_t id, std::vector<edge_descriptor>& freed)
  {
    for(edge_descriptor e : m_curves[id].edges) {
      auto& list = m_edge_curves[m_ctx.index(e)];
      auto it = std::find(list.begin(), list.end(), id);
      if(it != list.end())
        list.erase(it);
      if(list.empty())
        freed.push_back(e);
    }
    for(vertex_descriptor v : m_curves[id].curve.vertices) {
      auto& vs = m_vertex_visits[m_ctx.index(v)];
      vs.erase(std::remove_if(vs.begin(), vs.end(), [id](const Visit& x) { return x.curve == id; }), vs.end());
    }
    m_curves[id].edges.clear();
    --m_number_of_curves;
  }

  /// Gives curve `id` the path `path` (edges `edges`) and updates the edge
  /// lists, visits and valences; `freed` / `added`: the edges that stopped /
  /// started being network edges (the regions are left to the caller).
  void relink(std::size_t id, std::vector<vertex_descriptor> path, bool closed, std::vector<edge_descriptor> edges,
              std::vector<edge_descriptor>& freed, std::vector<edge_descriptor>& added)
  {
    // Remember the old network status of every edge we touch.
    std::vector<edge_descriptor> touched = m_curves[id].edges;
    touched.insert(touched.end(), edges.begin(), edges.end());
    std::vector<std::pair<edge_descriptor, bool>> before;
    for(edge_descriptor e : touched)
      before.emplace_back(e, is_network_edge(e));
    std::vector<edge_descriptor> dummy;
    detach(id, dummy);
    m_curves[id].curve.vertices = std::move(path);
    m_curves[id].curve.closed = closed;
    attach(id, std::move(edges), dummy);
    std::set<std::size_t> done;
    for(const auto& eb : before) {
      const std::size_t ei = m_ctx.index(eb.first);
      if(!done.insert(ei).second)
        continue;
      const bool now = is_network_edge(eb.first);
      if(eb.second && !now) {
        freed.push_back(eb.first);
      } else if(!eb.second && now) {
        added.push_back(eb.first);
      }
    }
    // Vertex valences follow the edge statuses.
    for(edge_descriptor e : freed)
      update_valence(e, -1);
    for(edge_descriptor e : added)
      update_valence(e, +1);
  }

  void update_valence(edge_descriptor e, int delta)
  {
    const halfedge_descriptor h = halfedge(e, m_mesh);
    for(vertex_descriptor v : {source(h, m_mesh), target(h, m_mesh)}) {
      std::size_t& val = m_vertex_valence[m_ctx.index(v)];
      val = delta > 0 ? val + 1 : val - 1;
    }
  }

  void apply_added_edges(const std::vector<edge_descriptor>& added)
  {
    for(edge_descriptor e : added)
      update_valence(e, +1);
    m_labels.split_at(added, m_edge_curves, m_undo);
  }

  void apply_removed_edges(const std::vector<edge_descriptor>& freed)
  {
    for(edge_descriptor e : freed)
      update_valence(e, -1);
    m_labels.merge_across(freed, m_undo);
  }

  const Context& m_ctx;
  const PolygonMesh& m_mesh;
  std::vector<Record> m_curves;
  std::size_t m_number_of_curves = 0;
  std::vector<std::vector<std::size_t>> m_edge_curves;
  std::vector<std::size_t> m_vertex_valence;
  std::vector<std::vector<Visit>> m_vertex_visits;
  Labels m_labels;
  internal::Network_undo_log<Curve, edge_descriptor, face_descriptor> m_undo;
};

} // namespace FlowRep
} // namespace CGAL

#endif // CGAL_FLOWREP_CURVE_NETWORK_H
