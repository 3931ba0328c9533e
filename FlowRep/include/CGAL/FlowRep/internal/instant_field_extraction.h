// SPDX-License-Identifier: GPL-3.0-or-later
// Copyright (c) 2026 The FlowRep developers.
#ifndef CGAL_FLOWREP_INTERNAL_INSTANT_FIELD_EXTRACTION_H
#define CGAL_FLOWREP_INTERNAL_INSTANT_FIELD_EXTRACTION_H

// Graph-based mesh extraction of Instant Meshes (Jakob et al. 2015, §7): the
// integer offset between the lattice origins of the two ends of every input
// edge decides whether they become one output vertex (offset 0: the edge is
// collapsed), an output edge (offset of length 1) or nothing. The faces are
// then the face walks of the output graph, with each vertex's neighbours
// ordered counter-clockwise about its normal.

#include <CGAL/FlowRep/internal/instant_field_solver.h>
#include <CGAL/FlowRep/internal/union_find.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <numeric>
#include <set>
#include <tuple>
#include <utility>
#include <vector>

namespace CGAL {
namespace FlowRep {
namespace internal {

// The extracted polygon mesh, before projection onto the input surface.
struct Extracted_mesh
{
  std::vector<Eigen_vec3> points, normals;
  std::vector<Field_constraint> constraint; // the strongest constraint among the cluster's input vertices
  std::vector<std::uint32_t> anchor;        // an input vertex of that constraint (or any member)
  std::vector<std::vector<std::size_t>> faces;
};

// §7, first step: classify the input edges by the integer offset between the
// lattice points of their ends. Offset 0 (or lattice origins closer than half
// a spacing: the same lattice point, which catches the matches that a rotation
// mismatch near a singularity gets wrong) is a collapse candidate with its
// matching error; an axis offset of length 1 is an output edge; diagonal and
// longer offsets are ignored.
struct Classified_edges
{
  std::vector<std::tuple<double, std::uint32_t, std::uint32_t>> collapse; // (error, i, j)
  std::vector<std::vector<std::uint32_t>> unit;                           // unit-offset neighbours of each vertex
};

// The matched lattice points of the ends of the edge (i, j) (§7: orientations,
// then positions matched).
inline Position_match match_lattice_points(const Field_level& L, std::uint32_t i, std::uint32_t j, double s)
{
  const auto q = compat_orientation_4(L.Q[i], L.N[i], L.Q[j], L.N[j]);
  return compat_position_4(L.V[i], L.N[i], q.first, L.O[i], L.V[j], L.N[j], q.second, L.O[j], s);
}

inline Classified_edges classify_lattice_edges(const Field_level& L, double s, Worker_pool& pool)
{
  const std::size_t n = L.size();
  // by adjacency slot (i, j > i), in parallel: 1 collapse candidate (with its
  // error), 2 unit offset, 0 neither; then gathered in slot order
  enum : unsigned char { NEITHER, COLLAPSE, UNIT };
  std::vector<unsigned char> kind(L.adj.size(), NEITHER);
  std::vector<double> error(L.adj.size(), 0.0);
  parallel_chunks(pool, n, [&](std::size_t i) {
    for(std::size_t k = L.adj_offset[i]; k < L.adj_offset[i + 1]; ++k) {
      const std::uint32_t j = L.adj[k];
      if(j <= i)
        continue;
      const Position_match m = match_lattice_points(L, i, j, s);
      const Eigen::Vector2i diff = (m.index0 - m.index1).cwiseAbs();
      const double close = (L.O[i] - L.O[j]).squaredNorm();
      if(diff.sum() == 0 || close < 0.25 * s * s) {
        kind[k] = COLLAPSE;
        error[k] = diff.sum() == 0 ? m.error : close;
      } else if(diff.sum() == 1)
        kind[k] = UNIT;
    }
  });
  Classified_edges c;
  c.unit.resize(n);
  for(std::uint32_t i = 0; i < n; ++i)
    for(std::size_t k = L.adj_offset[i]; k < L.adj_offset[i + 1]; ++k) {
      const std::uint32_t j = L.adj[k];
      if(kind[k] == COLLAPSE)
        c.collapse.emplace_back(error[k], i, j);
      else if(kind[k] == UNIT) {
        c.unit[i].push_back(j);
        c.unit[j].push_back(i);
      }
    }
  std::sort(c.collapse.begin(), c.collapse.end()); // by error, ties by index: deterministic
  return c;
}

// §7, second step: the collapse candidates are merged in order of increasing
// error, except when the two clusters are already joined by an output edge
// (merging them would fold an edge onto a point). Returns the root of every
// input vertex; `unit` ends up holding, at each root, the roots it is joined to.
inline Union_find<> collapse_clusters(std::size_t n, Classified_edges& c)
{
  Union_find<> uf(n);
  std::vector<std::uint32_t> merged;
  for(const auto& e : c.collapse) {
    const std::uint32_t a = uf.find(std::get<1>(e)), b = uf.find(std::get<2>(e));
    if(a == b)
      continue;
    bool joined = false;
    for(std::uint32_t k : c.unit[a])
      joined = joined || uf.find(k) == b;
    if(joined)
      continue;
    merged.clear();
    for(std::uint32_t k : c.unit[a])
      merged.push_back(uf.find(k));
    for(std::uint32_t k : c.unit[b])
      merged.push_back(uf.find(k));
    uf.unite(a, b);
    const std::uint32_t r = uf.find(a);
    std::sort(merged.begin(), merged.end());
    merged.erase(std::unique(merged.begin(), merged.end()), merged.end());
    c.unit[a].clear();
    c.unit[b].clear();
    c.unit[r] = merged;
  }
  return uf;
}

// §7: the output vertices are the clusters, the output edges the unit-offset
// edges between clusters. Fills the output vertices (weighted means of the
// lattice origins, each weighted by exp(-9 |o - v|^2 / s^2) as in Instant
// Meshes, so that origins far from their vertex count less) and returns the
// output edges; `cluster` maps input vertices to output vertices.
inline std::vector<std::pair<std::uint32_t, std::uint32_t>>
collapse_lattice_graph(const Field_level& L, double s, Extracted_mesh& out, std::vector<std::uint32_t>& cluster,
                       Worker_pool& pool)
{
  const std::size_t n = L.size();
  Classified_edges classified = classify_lattice_edges(L, s, pool);
  Union_find<> uf = collapse_clusters(n, classified);

  // Output vertices numbered by their smallest input vertex.
  const std::uint32_t none = std::uint32_t(-1);
  cluster.assign(n, none);
  std::vector<std::uint32_t> id_of_root(n, none);
  for(std::uint32_t i = 0; i < n; ++i) {
    const std::uint32_t r = uf.find(i);
    if(id_of_root[r] == none) {
      id_of_root[r] = std::uint32_t(out.points.size());
      out.points.push_back(Eigen_vec3::Zero());
      out.normals.push_back(Eigen_vec3::Zero());
      out.constraint.push_back(Field_constraint::FREE);
      out.anchor.push_back(i);
    }
    cluster[i] = id_of_root[r];
  }
  // Position: mean lattice origin of the most constrained members (a corner
  // wins, then constraint lines), so that output vertices stay on creases.
  const std::size_t nc = out.points.size();
  std::vector<double> weight(nc, 0.0);
  const double falloff = 9.0 / (s * s);
  for(std::uint32_t i = 0; i < n; ++i) {
    const std::uint32_t c = cluster[i];
    out.normals[c] += L.N[i] * L.A[i];
    if(L.constraint[i] > out.constraint[c]) {
      out.constraint[c] = L.constraint[i];
      out.anchor[c] = i;
      out.points[c].setZero();
      weight[c] = 0;
    }
    if(L.constraint[i] == out.constraint[c]) {
      const Eigen_vec3& p = L.constraint[i] == Field_constraint::CORNER ? L.V[i] : L.O[i];
      const double w = std::exp(-(L.O[i] - L.V[i]).squaredNorm() * falloff) + 1e-12;
      out.points[c] += w * p;
      weight[c] += w;
    }
  }
  for(std::size_t c = 0; c < nc; ++c) {
    out.points[c] /= weight[c];
    out.normals[c] = tangent_unit(out.normals[c], Eigen_vec3::Zero(), Eigen_vec3(0, 0, 1)); // plain normalisation
  }
  std::vector<std::pair<std::uint32_t, std::uint32_t>> edges;
  for(std::uint32_t r = 0; r < n; ++r)
    for(std::uint32_t k : classified.unit[r]) {
      const std::uint32_t a = cluster[r], b = cluster[k];
      if(a != b)
        edges.emplace_back(std::min(a, b), std::max(a, b));
    }
  std::sort(edges.begin(), edges.end());
  edges.erase(std::unique(edges.begin(), edges.end()), edges.end());
  return edges;
}

// The output graph as adjacency lists, for the clean-up of §7.
struct Lattice_graph
{
  std::vector<std::vector<std::uint32_t>> nbrs;
  std::vector<std::uint32_t> merged_into; // the vertex each vertex was merged into (itself if none)

  bool has_edge(std::uint32_t a, std::uint32_t b) const
  {
    return std::find(nbrs[a].begin(), nbrs[a].end(), b) != nbrs[a].end();
  }
  void add_edge(std::uint32_t a, std::uint32_t b)
  {
    if(a != b && !has_edge(a, b)) {
      nbrs[a].push_back(b);
      nbrs[b].push_back(a);
    }
  }
  void remove_edge(std::uint32_t a, std::uint32_t b)
  {
    nbrs[a].erase(std::remove(nbrs[a].begin(), nbrs[a].end(), b), nbrs[a].end());
    nbrs[b].erase(std::remove(nbrs[b].begin(), nbrs[b].end(), a), nbrs[b].end());
  }
  // Moves every edge of `from` to `to` and isolates `from`.
  void merge_into(std::uint32_t to, std::uint32_t from)
  {
    merged_into[from] = to;
    const std::vector<std::uint32_t> old = nbrs[from];
    for(std::uint32_t w : old) {
      remove_edge(from, w);
      add_edge(to, w);
    }
  }
  std::size_t common_neighbours(std::uint32_t a, std::uint32_t b) const
  {
    std::size_t count = 0;
    for(std::uint32_t k : nbrs[a])
      count += k != b && has_edge(b, k);
    return count;
  }
};

// Height of i over the segment (j, k) when (j, k) is the longest side of the
// triangle (i, j, k), else infinity.
inline double height_over_longest_side(const Eigen_vec3& pi, const Eigen_vec3& pj, const Eigen_vec3& pk)
{
  const double a = (pj - pk).norm(), b = (pi - pj).norm(), c = (pi - pk).norm();
  if(!(a > std::max(b, c)))
    return std::numeric_limits<double>::infinity();
  const double h = 0.5 * (a + b + c);
  return 2 * std::sqrt(std::max(0.0, h * (h - a) * (h - b) * (h - c))) / a;
}

// Merges output vertex `from` into `to` (mean position and normal; the stronger
// constraint wins, and a corner keeps its place).
inline void merge_output_vertices(Extracted_mesh& m, Lattice_graph& g, std::uint32_t to, std::uint32_t from)
{
  if(m.constraint[from] > m.constraint[to]) {
    m.constraint[to] = m.constraint[from];
    m.anchor[to] = m.anchor[from];
    m.points[to] = m.points[from];
  } else if(m.constraint[from] == m.constraint[to] && m.constraint[to] != Field_constraint::CORNER)
    m.points[to] = 0.5 * (m.points[to] + m.points[from]);
  m.normals[to] = tangent_unit(m.normals[to] + m.normals[from], Eigen_vec3::Zero(), m.normals[to]);
  g.merge_into(to, from);
}

// Snapping (Instant Meshes, extraction step 5): a vertex i lying within 0.3 s
// of an edge (j, k) of a triangle (i, j, k) is a T-junction left by the
// collapse. If i is that close to j or k the two are merged; else i moves to
// the middle of (j, k), which is replaced by (i, k). Returns whether anything changed.
inline bool snap_t_junctions(Extracted_mesh& m, Lattice_graph& g, double s)
{
  const double threshold = 0.3 * s;
  using Candidate = std::tuple<double, std::uint32_t, std::uint32_t, std::uint32_t>;
  std::vector<Candidate> candidates;
  for(std::uint32_t i = 0; i < g.nbrs.size(); ++i)
    for(std::uint32_t j : g.nbrs[i])
      for(std::uint32_t k : g.nbrs[j])
        if(k != i) {
          const double h = height_over_longest_side(m.points[i], m.points[j], m.points[k]);
          if(h < threshold)
            candidates.emplace_back(h, i, j, k);
        }
  std::sort(candidates.begin(), candidates.end());
  bool changed = false;
  for(const Candidate& c : candidates) {
    const std::uint32_t i = std::get<1>(c), j = std::get<2>(c), k = std::get<3>(c);
    if(!g.has_edge(i, j) || !g.has_edge(j, k) ||
       height_over_longest_side(m.points[i], m.points[j], m.points[k]) != std::get<0>(c))
      continue;
    const double dij = (m.points[i] - m.points[j]).norm(), dik = (m.points[i] - m.points[k]).norm();
    if(dij < threshold || dik < threshold)
      merge_output_vertices(m, g, i, dij < threshold ? j : k);
    else {
      if(m.constraint[i] == Field_constraint::CORNER)
        continue;
      const bool on_line = m.constraint[j] != Field_constraint::FREE && m.constraint[k] != Field_constraint::FREE;
      m.points[i] = 0.5 * (m.points[j] + m.points[k]);
      m.normals[i] = tangent_unit(m.normals[j] + m.normals[k], Eigen_vec3::Zero(), m.normals[i]);
      if(on_line && m.constraint[i] == Field_constraint::FREE) {
        m.constraint[i] = Field_constraint::LINE;
        m.anchor[i] = m.constraint[j] == Field_constraint::LINE ? m.anchor[j] : m.anchor[k];
      }
      g.remove_edge(j, k);
      g.add_edge(i, k);
    }
    changed = true;
  }
  return changed;
}

// Removing unnecessary edges (Instant Meshes, extraction step 5): an edge with
// a triangle on each side is the diagonal of a quad split in two; those whose
// length is closest to the diagonal expected from the triangles' other sides
// go first, and an edge is removed only while it still has two triangles.
inline bool remove_quad_diagonals(const Extracted_mesh& m, Lattice_graph& g)
{
  std::vector<std::tuple<double, std::uint32_t, std::uint32_t>> candidates;
  for(std::uint32_t i = 0; i < g.nbrs.size(); ++i)
    for(std::uint32_t j : g.nbrs[i]) {
      if(j < i || g.common_neighbours(i, j) != 2)
        continue;
      double length = 0;
      for(std::uint32_t k : g.nbrs[i])
        if(k != j && g.has_edge(j, k))
          length += (m.points[k] - m.points[i]).norm() + (m.points[k] - m.points[j]).norm();
      const double expected = length / 4 * std::sqrt(2.0), diagonal = (m.points[i] - m.points[j]).norm();
      candidates.emplace_back(std::abs(diagonal - expected) / std::max(std::min(diagonal, expected), 1e-300), i, j);
    }
  std::sort(candidates.begin(), candidates.end());
  bool changed = false;
  for(const auto& c : candidates)
    if(g.common_neighbours(std::get<1>(c), std::get<2>(c)) == 2) {
      g.remove_edge(std::get<1>(c), std::get<2>(c));
      changed = true;
    }
  return changed;
}

// The whole clean-up of the extracted graph, until nothing changes (a few rounds).
// `cluster` (input vertex -> output vertex) follows the merges.
inline std::vector<std::pair<std::uint32_t, std::uint32_t>>
clean_lattice_graph(Extracted_mesh& m, const std::vector<std::pair<std::uint32_t, std::uint32_t>>& edges, double s,
                    std::vector<std::uint32_t>& cluster)
{
  Lattice_graph g;
  g.nbrs.resize(m.points.size());
  g.merged_into.resize(m.points.size());
  std::iota(g.merged_into.begin(), g.merged_into.end(), 0u);
  for(const auto& e : edges)
    g.add_edge(e.first, e.second);
  for(int round = 0; round < 16; ++round) {
    bool changed = false;
    for(int inner = 0; inner < 16 && snap_t_junctions(m, g, s); ++inner)
      changed = true;
    changed = remove_quad_diagonals(m, g) || changed;
    if(!changed)
      break;
  }
  for(std::uint32_t& c : cluster)
    while(g.merged_into[c] != c)
      c = g.merged_into[c];
  std::vector<std::pair<std::uint32_t, std::uint32_t>> out;
  for(std::uint32_t a = 0; a < g.nbrs.size(); ++a)
    for(std::uint32_t b : g.nbrs[a])
      if(a < b)
        out.emplace_back(a, b);
  return out;
}

// The output graph with a rotation system: neighbours of each vertex sorted
// counter-clockwise about its normal.
struct Rotation_graph
{
  std::vector<std::vector<std::uint32_t>> nbrs;

  std::size_t position(std::uint32_t v, std::uint32_t w) const
  {
    const auto& r = nbrs[v];
    return std::size_t(std::find(r.begin(), r.end(), w) - r.begin());
  }
  void remove_edge(std::uint32_t a, std::uint32_t b)
  {
    nbrs[a].erase(nbrs[a].begin() + std::ptrdiff_t(position(a, b)));
    nbrs[b].erase(nbrs[b].begin() + std::ptrdiff_t(position(b, a)));
  }
};

inline Rotation_graph make_rotation_graph(const Extracted_mesh& m,
                                          const std::vector<std::pair<std::uint32_t, std::uint32_t>>& edges)
{
  Rotation_graph g;
  g.nbrs.resize(m.points.size());
  for(const auto& e : edges) {
    g.nbrs[e.first].push_back(e.second);
    g.nbrs[e.second].push_back(e.first);
  }
  for(std::size_t v = 0; v < g.nbrs.size(); ++v) {
    const Eigen_vec3& n = m.normals[v];
    const Eigen_vec3 x = any_tangent(n), y = n.cross(x);
    std::vector<std::pair<double, std::uint32_t>> by_angle;
    for(std::uint32_t w : g.nbrs[v]) {
      const Eigen_vec3 d = m.points[w] - m.points[v];
      by_angle.emplace_back(std::atan2(y.dot(d), x.dot(d)), w);
    }
    std::sort(by_angle.begin(), by_angle.end());
    for(std::size_t k = 0; k < by_angle.size(); ++k)
      g.nbrs[v][k] = by_angle[k].second;
  }
  return g;
}

// Removes vertices of degree one, repeatedly (dangling edges bound no face).
inline void prune_dangling_edges(Rotation_graph& g)
{
  std::vector<std::uint32_t> stack;
  for(std::uint32_t v = 0; v < g.nbrs.size(); ++v)
    if(g.nbrs[v].size() == 1)
      stack.push_back(v);
  while(!stack.empty()) {
    const std::uint32_t v = stack.back();
    stack.pop_back();
    if(g.nbrs[v].size() != 1)
      continue;
    const std::uint32_t w = g.nbrs[v][0];
    g.remove_edge(v, w);
    if(g.nbrs[w].size() == 1)
      stack.push_back(w);
  }
}

// The face of every directed edge (u, v) of a rotation system, stored at the
// slot of v in u's neighbour list (flat arrays: the walks and the bridge test
// of a million-face extraction look every directed edge up once or twice).
struct Directed_edge_faces
{
  static constexpr std::size_t none = std::size_t(-1);
  std::vector<std::size_t> offset; // by vertex: the slot of its first neighbour
  std::vector<std::size_t> face;   // by slot

  void reset(const Rotation_graph& g)
  {
    offset.assign(g.nbrs.size() + 1, 0);
    for(std::size_t v = 0; v < g.nbrs.size(); ++v)
      offset[v + 1] = offset[v] + g.nbrs[v].size();
    face.assign(offset.back(), none);
  }
  std::size_t of(const Rotation_graph& g, std::uint32_t u, std::uint32_t v) const
  {
    return face[offset[u] + g.position(u, v)];
  }
};

// The face walks of the rotation system: the face left of the directed edge
// (u, v) continues at v with the neighbour preceding u counter-clockwise.
// `face_of` receives the face of every directed edge.
inline std::vector<std::vector<std::size_t>> face_walks(const Rotation_graph& g, Directed_edge_faces& face_of)
{
  face_of.reset(g);
  std::vector<std::vector<std::size_t>> faces;
  for(std::uint32_t u0 = 0; u0 < g.nbrs.size(); ++u0)
    for(std::size_t k0 = 0; k0 < g.nbrs[u0].size(); ++k0) {
      std::size_t slot = face_of.offset[u0] + k0;
      if(face_of.face[slot] != Directed_edge_faces::none)
        continue;
      const std::uint32_t v0 = g.nbrs[u0][k0];
      const std::size_t f = faces.size();
      faces.emplace_back();
      std::uint32_t u = u0, v = v0;
      do {
        face_of.face[slot] = f;
        faces[f].push_back(u);
        const auto& r = g.nbrs[v];
        const std::size_t k = (g.position(v, u) + r.size() - 1) % r.size();
        slot = face_of.offset[v] + k;
        u = v;
        v = r[k];
      } while(!(u == u0 && v == v0));
    }
  return faces;
}

// Bridges (both sides of an edge in the same face) make faces that visit a
// vertex twice: they are removed, with the dangling edges they leave, and the
// faces walked again (a few rounds at most).
inline std::vector<std::vector<std::size_t>> extract_faces(Rotation_graph& g)
{
  Directed_edge_faces face_of;
  std::vector<std::vector<std::size_t>> faces;
  for(int round = 0; round < 8; ++round) {
    prune_dangling_edges(g);
    faces = face_walks(g, face_of);
    std::vector<std::pair<std::uint32_t, std::uint32_t>> bridges;
    for(std::uint32_t u = 0; u < g.nbrs.size(); ++u)
      for(std::size_t k = 0; k < g.nbrs[u].size(); ++k) {
        const std::uint32_t v = g.nbrs[u][k];
        if(u < v && face_of.of(g, v, u) == face_of.face[face_of.offset[u] + k])
          bridges.emplace_back(u, v);
      }
    if(bridges.empty())
      break;
    std::sort(bridges.begin(), bridges.end());
    for(const auto& b : bridges)
      g.remove_edge(b.first, b.second);
  }
  return faces;
}

// Twice the signed area vector of a polygon (Newell).
inline Eigen_vec3 newell_vector(const Extracted_mesh& m, const std::vector<std::size_t>& face)
{
  Eigen_vec3 a = Eigen_vec3::Zero();
  for(std::size_t k = 0; k < face.size(); ++k)
    a += m.points[face[k]].cross(m.points[face[(k + 1) % face.size()]]);
  return a;
}

inline bool has_repeated_vertex(std::vector<std::size_t> face)
{
  std::sort(face.begin(), face.end());
  return std::adjacent_find(face.begin(), face.end()) != face.end();
}

// The undirected edges of the face walks (a sorted vector: the walks of a
// million-face extraction have two million) and the diagonals that
// split_long_face() adds to them.
class Face_edge_set
{
public:
  explicit Face_edge_set(const std::vector<std::vector<std::size_t>>& walks)
  {
    for(const auto& f : walks)
      for(std::size_t k = 0; k < f.size(); ++k)
        m_walk_edges.push_back(key(f[k], f[(k + 1) % f.size()]));
    std::sort(m_walk_edges.begin(), m_walk_edges.end());
    m_walk_edges.erase(std::unique(m_walk_edges.begin(), m_walk_edges.end()), m_walk_edges.end());
  }
  bool contains(std::size_t a, std::size_t b) const
  {
    const auto e = key(a, b);
    return std::binary_search(m_walk_edges.begin(), m_walk_edges.end(), e) || m_added.count(e) > 0;
  }
  void insert(std::size_t a, std::size_t b)
  {
    if(!contains(a, b))
      m_added.insert(key(a, b));
  }

private:
  static std::pair<std::size_t, std::size_t> key(std::size_t a, std::size_t b)
  {
    return std::make_pair((std::min)(a, b), (std::max)(a, b));
  }
  std::vector<std::pair<std::size_t, std::size_t>> m_walk_edges;
  std::set<std::pair<std::size_t, std::size_t>> m_added;
};

// Cuts a quad off `face` along the shortest diagonal (k, k+3) that is not an
// edge yet, until at most `max_degree` sides remain; falls back to triangles
// about the centroid when no such diagonal exists.
inline void split_long_face(std::vector<std::size_t> f, std::size_t max_degree, Face_edge_set& edges,
                            Extracted_mesh& m)
{
  while(f.size() > max_degree) {
    const std::size_t n = f.size();
    std::size_t best = n;
    double best_len = std::numeric_limits<double>::infinity();
    for(std::size_t k = 0; k < n; ++k) {
      const std::size_t a = f[k], b = f[(k + 3) % n];
      const double len = (m.points[a] - m.points[b]).squaredNorm();
      if(len < best_len && !edges.contains(a, b)) {
        best_len = len;
        best = k;
      }
    }
    if(best == n)
      break;
    std::vector<std::size_t> quad, rest;
    for(std::size_t k = 0; k < 4; ++k)
      quad.push_back(f[(best + k) % n]);
    for(std::size_t k = 3; k <= n; ++k)
      rest.push_back(f[(best + k) % n]);
    edges.insert(quad.front(), quad.back());
    m.faces.push_back(std::move(quad));
    f = std::move(rest);
  }
  if(f.size() <= max_degree) {
    m.faces.push_back(std::move(f));
    return;
  }
  Eigen_vec3 c = Eigen_vec3::Zero(), n = Eigen_vec3::Zero();
  for(std::size_t v : f) {
    c += m.points[v];
    n += m.normals[v];
  }
  const std::size_t centre = m.points.size();
  m.points.push_back(c / double(f.size()));
  m.normals.push_back(tangent_unit(n, Eigen_vec3::Zero(), Eigen_vec3(0, 0, 1)));
  m.constraint.push_back(Field_constraint::FREE);
  m.anchor.push_back(m.anchor[f[0]]);
  for(std::size_t k = 0; k < f.size(); ++k)
    m.faces.push_back({f[k], f[(k + 1) % f.size()], centre});
}

// Which side of the input's boundary walk `f` runs on: the sum, over its edges
// between two boundary clusters, of the edge times the direction of the input's
// border halfedges there (`border_dir`). Positive: `f` runs the way the border
// halfedges do, i.e. it is the walk around a hole; negative: a face beside the
// boundary (consistently oriented faces run their boundary edges the other way);
// 0: no boundary edge, no answer.
inline double border_agreement(const Extracted_mesh& m, const std::vector<std::size_t>& f,
                               const std::vector<Eigen_vec3>& border_dir)
{
  double s = 0;
  for(std::size_t k = 0; k < f.size(); ++k) {
    const std::size_t a = f[k], b = f[(k + 1) % f.size()];
    s += (m.points[b] - m.points[a]).dot(border_dir[a] + border_dir[b]);
  }
  return s;
}

// Keeps the faces of the surface: a face walk that still visits a vertex twice
// is dropped, and so is the walk around a hole of the input: one that runs
// along the boundary the way the input's border halfedges do
// (border_agreement() > 0; doc/design_decisions.md, "Holes of the input in the
// extraction"), or, with no boundary edge to tell, one turning clockwise about
// the normals while touching a boundary. Faces with more than `max_degree`
// sides are split (split_long_face).
inline void select_faces(std::vector<std::vector<std::size_t>> walks, const std::vector<char>& on_border,
                         const std::vector<Eigen_vec3>& border_dir, std::size_t max_degree, Extracted_mesh& m)
{
  m.faces.clear();
  Face_edge_set edges(walks);
  for(auto& f : walks) {
    if(f.size() < 3 || has_repeated_vertex(f))
      continue;
    Eigen_vec3 n = Eigen_vec3::Zero();
    bool border = false;
    for(std::size_t v : f) {
      n += m.normals[v];
      border = border || on_border[v];
    }
    if(border) {
      const double side = border_agreement(m, f, border_dir);
      if(side > 0 || (side == 0 && newell_vector(m, f).dot(n) < 0))
        continue;
    }
    split_long_face(std::move(f), max_degree, edges, m);
  }
}

// §7: the whole extraction. `on_border[i]` flags the input vertices on a boundary,
// `border_dir[i]` is the sum of the unit directions of their border halfedges.
inline Extracted_mesh extract_lattice_mesh(const Field_level& L, double s, const std::vector<char>& on_border,
                                           const std::vector<Eigen_vec3>& border_dir, std::size_t max_degree,
                                           Worker_pool& pool)
{
  Extracted_mesh m;
  std::vector<std::uint32_t> cluster;
  const auto raw_edges = collapse_lattice_graph(L, s, m, cluster, pool);
  const auto edges = clean_lattice_graph(m, raw_edges, s, cluster);
  std::vector<char> cluster_on_border(m.points.size(), 0);
  std::vector<Eigen_vec3> cluster_border_dir(m.points.size(), Eigen_vec3::Zero());
  for(std::size_t i = 0; i < cluster.size(); ++i)
    if(on_border[i]) {
      cluster_on_border[cluster[i]] = 1;
      cluster_border_dir[cluster[i]] += border_dir[i];
    }
  Rotation_graph g = make_rotation_graph(m, edges);
  select_faces(extract_faces(g), cluster_on_border, cluster_border_dir, max_degree, m);
  return m;
}

} // namespace internal
} // namespace FlowRep
} // namespace CGAL

#endif // CGAL_FLOWREP_INTERNAL_INSTANT_FIELD_EXTRACTION_H
