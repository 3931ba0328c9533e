// SPDX-License-Identifier: GPL-3.0-or-later
// Copyright (c) 2026 The FlowRep developers.
#ifndef CGAL_FLOWREP_MESH_CONTEXT_H
#define CGAL_FLOWREP_MESH_CONTEXT_H

/// \file Mesh_context.h
/// \ingroup PkgFlowRepRef
/// Per-mesh data that every stage of the pipeline reads (stage 0 of the
/// pipeline, doc/manual.md).

#include <CGAL/Default.h>
#include <CGAL/Kernel_traits.h>
#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/iterator.h>
#include <CGAL/boost/graph/named_params_helper.h>
#include <CGAL/boost/graph/properties.h>

#include <boost/property_map/property_map.hpp>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <vector>

namespace CGAL {
namespace FlowRep {

/// \ingroup PkgFlowRepRef
/// The crease angle, in degrees, shared by the stages that tell a crease from a
/// smooth turn: the trim detector's dihedral and sharpness thresholds
/// (`Trim_curve_options::dihedral_angle_deg`, `Trim_curve_options::sharp_turn_deg`)
/// and the regularization's crease-line fit (`Regularization_options::crease_angle_deg`).
/// Whoever changes one of them for a mesh should change the others with it.
inline constexpr double default_crease_angle_deg = 45;

/*!
  \ingroup PkgFlowRepRef

  The per-mesh quantities that the later stages of FlowRep need, computed once
  on construction and stored in vector-backed property maps indexed by the
  mesh's (initialized) element indices:

  - face normals (unit; Newell's method, so quads and n-gons are handled),
  - vertex normals (unit, area-weighted: the sum of the Newell vectors of the
    incident faces),
  - vertex valence and the regular / irregular flag (interior valence 4,
    boundary valence 3, thesis §6.1.2),
  - border flags of vertices and edges,
  - the mean edge length `h` (the unit of most FlowRep thresholds) and the
    bounding-box diagonal.

  The context keeps a reference to the mesh: the mesh must outlive it and must
  not be modified while it is in use.

  \tparam PolygonMesh a model of `FaceListGraph` (e.g. `CGAL::Surface_mesh`).
  \tparam VertexPointMap a readable property map from vertices to points;
          default: the internal `vertex_point` map.
  \tparam GeomTraits a kernel; default: the kernel of the point type.
*/
template <class PolygonMesh,
          class VertexPointMap = CGAL::Default,
          class GeomTraits = CGAL::Default>
class Mesh_context
{
  using GT = boost::graph_traits<PolygonMesh>;

public:
  /// \name Types
  /// @{

  /// The vertex point map: `VertexPointMap`, or the mesh's internal `vertex_point` map.
  using Vertex_point_map = typename CGAL::Default::Get<
      VertexPointMap,
      typename boost::property_map<PolygonMesh, CGAL::vertex_point_t>::const_type>::type;
  /// The point type (value type of `Vertex_point_map`).
  using Point_3 = typename boost::property_traits<Vertex_point_map>::value_type;
  /// The kernel: `GeomTraits`, or the kernel of `Point_3`.
  using Geom_traits = typename CGAL::Default::Get<
      GeomTraits, typename CGAL::Kernel_traits<Point_3>::Kernel>::type;
  /// The number type of `Geom_traits`.
  using FT = typename Geom_traits::FT;
  /// The vector type of `Geom_traits`.
  using Vector_3 = typename Geom_traits::Vector_3;
  /// Vertex descriptor of `PolygonMesh` (`boost::graph_traits`).
  using vertex_descriptor = typename GT::vertex_descriptor;
  /// Halfedge descriptor of `PolygonMesh`.
  using halfedge_descriptor = typename GT::halfedge_descriptor;
  /// Edge descriptor of `PolygonMesh`.
  using edge_descriptor = typename GT::edge_descriptor;
  /// Face descriptor of `PolygonMesh`.
  using face_descriptor = typename GT::face_descriptor;
  /// Read-only property map from vertices to dense indices in `[0, number_of_vertices())`.
  using Vertex_index_map = typename CGAL::GetInitializedVertexIndexMap<PolygonMesh>::const_type;
  /// Read-only property map from edges to dense indices in `[0, number_of_edges())`.
  using Edge_index_map = typename CGAL::GetInitializedEdgeIndexMap<PolygonMesh>::const_type;
  /// Read-only property map from faces to dense indices in `[0, number_of_faces())`.
  using Face_index_map = typename CGAL::GetInitializedFaceIndexMap<PolygonMesh>::const_type;
  /// Read-only property map from vertices to unit normals.
  using Vertex_normal_map =
      boost::iterator_property_map<typename std::vector<Vector_3>::const_iterator, Vertex_index_map,
                                   Vector_3, const Vector_3&>;
  /// Read-only property map from faces to unit normals.
  using Face_normal_map =
      boost::iterator_property_map<typename std::vector<Vector_3>::const_iterator, Face_index_map,
                                   Vector_3, const Vector_3&>;
  /// @}

  /// Computes everything for `pm`, reading positions from `vpm`.
  explicit Mesh_context(const PolygonMesh& pm,
                        Vertex_point_map vpm,
                        const Geom_traits& traits = Geom_traits())
      : m_mesh(pm), m_vpm(vpm), m_traits(traits),
        m_vim(CGAL::get_initialized_vertex_index_map(pm)),
        m_eim(CGAL::get_initialized_edge_index_map(pm)),
        m_fim(CGAL::get_initialized_face_index_map(pm))
  {
    compute_face_normals();
    compute_vertex_data();
    compute_edge_data();
  }

  /// Computes everything for `pm` with its internal vertex point map.
  explicit Mesh_context(const PolygonMesh& pm)
      : Mesh_context(pm, get(CGAL::vertex_point, pm))
  {}

  /// \name Access
  /// @{

  /// The mesh this context was computed for.
  const PolygonMesh& mesh() const { return m_mesh; }
  /// The vertex point map positions are read from.
  Vertex_point_map vertex_point_map() const { return m_vpm; }
  /// The kernel instance.
  const Geom_traits& geom_traits() const { return m_traits; }
  /// Position of `v`.
  const Point_3& point(vertex_descriptor v) const { return get(m_vpm, v); }

  /// Dense index in `[0, number_of_vertices())`.
  std::size_t index(vertex_descriptor v) const { return get(m_vim, v); }
  /// Dense index in `[0, number_of_edges())`.
  std::size_t index(edge_descriptor e) const { return get(m_eim, e); }
  /// Dense index in `[0, number_of_faces())`.
  std::size_t index(face_descriptor f) const { return get(m_fim, f); }

  /// Number of vertices of the mesh at construction.
  std::size_t number_of_vertices() const { return m_vertex_normals.size(); }
  /// Number of edges of the mesh at construction.
  std::size_t number_of_edges() const { return m_edge_is_border.size(); }
  /// Number of faces of the mesh at construction.
  std::size_t number_of_faces() const { return m_face_normals.size(); }

  /// Unit area-weighted vertex normal (the null vector at an isolated vertex).
  const Vector_3& vertex_normal(vertex_descriptor v) const { return m_vertex_normals[index(v)]; }
  /// Unit face normal (Newell's method; the null vector for a zero-area face).
  const Vector_3& face_normal(face_descriptor f) const { return m_face_normals[index(f)]; }
  /// Face area (magnitude of the Newell vector / 2; exact for planar polygons).
  FT face_area(face_descriptor f) const { return m_face_areas[index(f)]; }
  /// The vertex normals as a property map (valid while the context lives).
  Vertex_normal_map vertex_normal_map() const { return Vertex_normal_map(m_vertex_normals.cbegin(), m_vim); }
  /// The face normals as a property map (valid while the context lives).
  Face_normal_map face_normal_map() const { return Face_normal_map(m_face_normals.cbegin(), m_fim); }

  /// Number of incident edges.
  std::size_t valence(vertex_descriptor v) const { return m_valence[index(v)]; }
  /// `true` on a border vertex (incident to a border halfedge).
  bool is_border(vertex_descriptor v) const { return m_vertex_is_border[index(v)] != 0; }
  /// `true` on an edge with only one incident face.
  bool is_border(edge_descriptor e) const { return m_edge_is_border[index(e)] != 0; }
  /// Regular: valence 4 inside, valence 3 on the border (§6.1.2); everything else is irregular.
  bool is_regular(vertex_descriptor v) const { return valence(v) == (is_border(v) ? 3u : 4u); }

  /// Mean edge length `h`, the unit of most FlowRep distance thresholds.
  FT mean_edge_length() const { return m_mean_edge_length; }
  /// Length of the diagonal of the axis-aligned bounding box.
  FT bbox_diagonal() const { return m_bbox_diagonal; }
  /// @}

private:
  Vector_3 newell_vector(face_descriptor f) const
  {
    FT x = 0, y = 0, z = 0;
    for(halfedge_descriptor h : CGAL::halfedges_around_face(halfedge(f, m_mesh), m_mesh)) {
      const Point_3& p = point(source(h, m_mesh));
      const Point_3& q = point(target(h, m_mesh));
      x += (p.y() - q.y()) * (p.z() + q.z());
      y += (p.z() - q.z()) * (p.x() + q.x());
      z += (p.x() - q.x()) * (p.y() + q.y());
    }
    return Vector_3(x, y, z);
  }

  static Vector_3 normalized(const Vector_3& v)
  {
    const FT len = std::sqrt(CGAL::to_double(v.squared_length()));
    return len > FT(0) ? v / len : v;
  }

  void compute_face_normals()
  {
    const std::size_t nf = static_cast<std::size_t>(num_faces(m_mesh));
    m_face_normals.assign(nf, Vector_3(0, 0, 0));
    m_face_areas.assign(nf, FT(0));
    m_newell.assign(nf, Vector_3(0, 0, 0));
    for(face_descriptor f : faces(m_mesh)) {
      const Vector_3 n = newell_vector(f);
      m_newell[index(f)] = n;
      m_face_areas[index(f)] = std::sqrt(CGAL::to_double(n.squared_length())) / 2;
      m_face_normals[index(f)] = normalized(n);
    }
  }

  void compute_vertex_data()
  {
    const std::size_t nv = static_cast<std::size_t>(num_vertices(m_mesh));
    m_vertex_normals.assign(nv, Vector_3(0, 0, 0));
    m_valence.assign(nv, 0);
    m_vertex_is_border.assign(nv, 0);
    FT lo[3] = {std::numeric_limits<FT>::max(), std::numeric_limits<FT>::max(), std::numeric_limits<FT>::max()};
    FT hi[3] = {-lo[0], -lo[1], -lo[2]};
    for(vertex_descriptor v : vertices(m_mesh)) {
      const std::size_t i = index(v);
      const Point_3& p = point(v);
      for(int c = 0; c < 3; ++c) {
        lo[c] = (std::min)(lo[c], FT(p[c]));
        hi[c] = (std::max)(hi[c], FT(p[c]));
      }
      if(halfedge(v, m_mesh) == GT::null_halfedge())
        continue; // isolated vertex
      Vector_3 sum(0, 0, 0);
      for(halfedge_descriptor h : CGAL::halfedges_around_target(v, m_mesh)) {
        ++m_valence[i];
        if(CGAL::is_border(h, m_mesh))
          m_vertex_is_border[i] = 1;
        else
          sum = sum + m_newell[index(face(h, m_mesh))]; // area-weighted: |Newell| = 2 area
      }
      m_vertex_normals[i] = normalized(sum);
    }
    m_bbox_diagonal = nv == 0 ? FT(0)
                              : std::sqrt(CGAL::square(hi[0] - lo[0]) + CGAL::square(hi[1] - lo[1]) +
                                          CGAL::square(hi[2] - lo[2]));
  }

  void compute_edge_data()
  {
    const std::size_t ne = static_cast<std::size_t>(num_edges(m_mesh));
    m_edge_is_border.assign(ne, 0);
    const auto squared_distance = m_traits.compute_squared_distance_3_object();
    FT total = 0;
    for(edge_descriptor e : edges(m_mesh)) {
      m_edge_is_border[index(e)] = CGAL::is_border(e, m_mesh) ? 1 : 0;
      const halfedge_descriptor h = halfedge(e, m_mesh);
      total += std::sqrt(CGAL::to_double(squared_distance(point(source(h, m_mesh)), point(target(h, m_mesh)))));
    }
    m_mean_edge_length = ne == 0 ? FT(0) : total / FT(ne);
  }

  const PolygonMesh& m_mesh;
  Vertex_point_map m_vpm;
  Geom_traits m_traits;
  Vertex_index_map m_vim;
  Edge_index_map m_eim;
  Face_index_map m_fim;
  std::vector<Vector_3> m_newell;
  std::vector<Vector_3> m_face_normals;
  std::vector<FT> m_face_areas;
  std::vector<Vector_3> m_vertex_normals;
  std::vector<std::size_t> m_valence;
  std::vector<unsigned char> m_vertex_is_border;
  std::vector<unsigned char> m_edge_is_border;
  FT m_mean_edge_length = 0;
  FT m_bbox_diagonal = 0;
};

} // namespace FlowRep
} // namespace CGAL

#endif // CGAL_FLOWREP_MESH_CONTEXT_H
