// SPDX-License-Identifier: GPL-3.0-or-later
// Copyright (c) 2026 The FlowRep developers.
#ifndef CGAL_FLOWREP_INTERNAL_INSTANT_FIELD_SOLVER_H
#define CGAL_FLOWREP_INTERNAL_INSTANT_FIELD_SOLVER_H

// The multiresolution hierarchy and the Gauss-Seidel smoothing of the
// orientation and position fields of Instant Meshes (Jakob et al. 2015, §4-§6),
// with the curvature pull and the crease / boundary constraints of
// doc/design_decisions.md "Curvature-aligned remeshing".
//
// The sweeps are Gauss-Seidel by colour classes (a greedy colouring in vertex
// order, so no two neighbours share a class): the vertices of one class are
// updated in parallel, and since none reads another's value the fields do not
// depend on the thread count.

#include <CGAL/FlowRep/internal/instant_field_math.h>
#include <CGAL/FlowRep/internal/worker_pool.h>

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <numeric>
#include <tuple>
#include <utility>
#include <vector>

namespace CGAL {
namespace FlowRep {
namespace internal {

// How a vertex of the field graph is constrained.
enum class Field_constraint : unsigned char
{
  FREE = 0,
  LINE = 1,  // on a crease or boundary curve: orientation along it, lattice origin on it
  CORNER = 2 // end or junction of crease curves: orientation fixed, lattice origin at the vertex
};

// One level of the hierarchy (§6): a graph on points with normals and areas,
// the per-vertex constraints, the curvature pull, and the two fields.
struct Field_level
{
  std::vector<Eigen_vec3> V, N;
  std::vector<double> A;
  std::vector<std::size_t> adj_offset; // CSR adjacency: neighbours of i in adj[adj_offset[i], adj_offset[i+1])
  std::vector<std::uint32_t> adj;
  std::vector<Field_constraint> constraint;
  std::vector<Eigen_vec3> constraint_dir; // unit tangent of the constraint curve (LINE, CORNER)
  std::vector<Eigen_vec3> pull_dir;       // principal direction d1 (tangent)
  std::vector<double> pull_weight;  // anisotropy in [0, 1] times the pull strength
  std::vector<std::uint32_t> parent; // index in the next coarser level
  std::vector<Eigen_vec3> Q, O;           // orientation field, lattice origins
  std::vector<std::uint32_t> colour_order;  // vertices grouped by colour class
  std::vector<std::size_t> colour_offset;   // class c is colour_order[colour_offset[c], colour_offset[c+1])

  std::size_t size() const { return V.size(); }
  std::size_t degree(std::size_t i) const { return adj_offset[i + 1] - adj_offset[i]; }
};

// CSR adjacency from a list of undirected edges (i, j), duplicates allowed, no
// edge (i, i): the neighbours of every vertex in ascending order, each once
// (what sorting the edges (min, max) and filling the lists in that order gives,
// by a counting sort and a sort of each short list).
inline void build_adjacency(std::size_t n, const std::vector<std::pair<std::uint32_t, std::uint32_t>>& edges,
                            Field_level& level)
{
  std::vector<std::size_t> count(n + 1, 0);
  for(const auto& e : edges) {
    ++count[e.first + 1];
    ++count[e.second + 1];
  }
  std::partial_sum(count.begin(), count.end(), count.begin());
  std::vector<std::uint32_t> all(count[n]);
  std::vector<std::size_t> fill(count.begin(), count.end() - 1);
  for(const auto& e : edges) {
    all[fill[e.first]++] = e.second;
    all[fill[e.second]++] = e.first;
  }
  level.adj_offset.assign(n + 1, 0);
  level.adj.clear();
  level.adj.reserve(all.size());
  for(std::size_t i = 0; i < n; ++i) {
    const auto begin = all.begin() + std::ptrdiff_t(count[i]), end = all.begin() + std::ptrdiff_t(count[i + 1]);
    std::sort(begin, end);
    level.adj.insert(level.adj.end(), begin, std::unique(begin, end));
    level.adj_offset[i + 1] = level.adj.size();
  }
}

// Combines two 4-directions weighted by wa, wb (result tangent at n).
inline Eigen_vec3 blend_rosy4(const Eigen_vec3& a, double wa, const Eigen_vec3& b, double wb, const Eigen_vec3& nb, const Eigen_vec3& n)
{
  const auto m = compat_orientation_4(a, n, b, nb);
  return tangent_unit(m.first * wa + m.second * wb, n, a);
}

// §6: one coarser level by greedy matching of neighbouring vertices, edges
// taken by decreasing score (similar normals, similar areas first; ties by
// index, so the result is deterministic).
inline Field_level coarsen(Field_level& fine)
{
  using Scored = std::tuple<double, std::uint32_t, std::uint32_t>;
  std::vector<Scored> scored;
  for(std::uint32_t i = 0; i < fine.size(); ++i)
    for(std::size_t k = fine.adj_offset[i]; k < fine.adj_offset[i + 1]; ++k) {
      const std::uint32_t j = fine.adj[k];
      if(j <= i)
        continue;
      const double ratio = fine.A[i] > fine.A[j] ? fine.A[j] / fine.A[i] : fine.A[i] / fine.A[j];
      scored.emplace_back(-fine.N[i].dot(fine.N[j]) * ratio, i, j);
    }
  std::sort(scored.begin(), scored.end());
  const std::uint32_t none = std::uint32_t(-1);
  fine.parent.assign(fine.size(), none);
  Field_level coarse;
  auto add_coarse = [&](std::uint32_t a, std::uint32_t b) {
    const std::uint32_t c = std::uint32_t(coarse.V.size());
    fine.parent[a] = c;
    double area = fine.A[a];
    Eigen_vec3 v = fine.V[a] * fine.A[a], n = fine.N[a] * fine.A[a];
    if(b != none) {
      fine.parent[b] = c;
      area += fine.A[b];
      v += fine.V[b] * fine.A[b];
      n += fine.N[b] * fine.A[b];
    }
    const double nn = n.norm();
    coarse.V.push_back(v / area);
    coarse.N.push_back(nn > 0 ? Eigen_vec3(n / nn) : fine.N[a]);
    coarse.A.push_back(area);
  };
  for(const Scored& s : scored)
    if(fine.parent[std::get<1>(s)] == none && fine.parent[std::get<2>(s)] == none)
      add_coarse(std::get<1>(s), std::get<2>(s));
  for(std::uint32_t i = 0; i < fine.size(); ++i)
    if(fine.parent[i] == none)
      add_coarse(i, none);

  const std::size_t nc = coarse.V.size();
  std::vector<std::pair<std::uint32_t, std::uint32_t>> edges;
  for(std::uint32_t i = 0; i < fine.size(); ++i)
    for(std::size_t k = fine.adj_offset[i]; k < fine.adj_offset[i + 1]; ++k)
      if(fine.parent[i] != fine.parent[fine.adj[k]])
        edges.emplace_back(fine.parent[i], fine.parent[fine.adj[k]]);
  build_adjacency(nc, edges, coarse);

  // Constraints and pull, aggregated from the children (first child wins for a constraint).
  coarse.constraint.assign(nc, Field_constraint::FREE);
  coarse.constraint_dir.assign(nc, Eigen_vec3::Zero());
  coarse.pull_dir.assign(nc, Eigen_vec3::Zero());
  coarse.pull_weight.assign(nc, 0.0);
  std::vector<double> pull_sum(nc, 0.0);
  std::vector<int> children(nc, 0);
  for(std::uint32_t i = 0; i < fine.size(); ++i) {
    const std::uint32_t c = fine.parent[i];
    const Eigen_vec3& n = coarse.N[c];
    if(fine.constraint[i] > coarse.constraint[c]) {
      coarse.constraint[c] = fine.constraint[i];
      coarse.constraint_dir[c] = tangent_unit(fine.constraint_dir[i], n, any_tangent(n));
    }
    const double w = fine.pull_weight[i];
    if(children[c] == 0)
      coarse.pull_dir[c] = tangent_unit(fine.pull_dir[i], n, any_tangent(n));
    else
      coarse.pull_dir[c] = blend_rosy4(coarse.pull_dir[c], pull_sum[c] + 1e-12, fine.pull_dir[i], w + 1e-12,
                                       fine.N[i], n);
    pull_sum[c] += w;
    ++children[c];
  }
  for(std::size_t c = 0; c < nc; ++c)
    coarse.pull_weight[c] = pull_sum[c] / children[c];
  return coarse;
}

// The hierarchy: levels[0] is the input graph; coarsen until `min_vertices`
// or until a level shrinks by less than 10 %.
inline void build_hierarchy(std::vector<Field_level>& levels, std::size_t min_vertices)
{
  while(levels.back().size() > min_vertices) {
    Field_level coarse = coarsen(levels.back());
    if(coarse.size() > levels.back().size() * 9 / 10) {
      levels.back().parent.clear();
      break;
    }
    levels.push_back(std::move(coarse));
  }
}

// The colour classes of a level: greedy colouring in vertex order.
inline void colour_level(Field_level& L)
{
  const std::uint32_t none = std::uint32_t(-1);
  std::vector<std::uint32_t> colour(L.size(), none);
  std::vector<char> used;
  std::uint32_t classes = 0;
  for(std::size_t i = 0; i < L.size(); ++i) {
    used.assign(used.size(), 0);
    for(std::size_t k = L.adj_offset[i]; k < L.adj_offset[i + 1]; ++k)
      if(colour[L.adj[k]] != none) {
        if(colour[L.adj[k]] >= used.size())
          used.resize(colour[L.adj[k]] + 1, 0);
        used[colour[L.adj[k]]] = 1;
      }
    std::uint32_t c = 0;
    while(c < used.size() && used[c])
      ++c;
    colour[i] = c;
    classes = std::max(classes, c + 1);
  }
  L.colour_offset.assign(classes + 1, 0);
  for(std::uint32_t c : colour)
    ++L.colour_offset[c + 1];
  std::partial_sum(L.colour_offset.begin(), L.colour_offset.end(), L.colour_offset.begin());
  L.colour_order.assign(L.size(), 0);
  std::vector<std::size_t> fill(L.colour_offset.begin(), L.colour_offset.end() - 1);
  for(std::uint32_t i = 0; i < L.size(); ++i)
    L.colour_order[fill[colour[i]]++] = i;
}

// The storage order of a level for its sweeps: breadth first over its graph
// (each connected component from its lowest vertex, neighbours in adjacency
// order), so that the neighbours a sweep reads lie close together in memory
// instead of scattered by the isotropic remeshing's vertex order.
inline std::vector<std::uint32_t> breadth_first_order(const Field_level& L)
{
  std::vector<std::uint32_t> order;
  order.reserve(L.size());
  std::vector<char> seen(L.size(), 0);
  for(std::uint32_t root = 0; root < L.size(); ++root) {
    if(seen[root])
      continue;
    seen[root] = 1;
    order.push_back(root);
    for(std::size_t head = order.size() - 1; head < order.size(); ++head) {
      const std::uint32_t i = order[head];
      for(std::size_t k = L.adj_offset[i]; k < L.adj_offset[i + 1]; ++k)
        if(!seen[L.adj[k]]) {
          seen[L.adj[k]] = 1;
          order.push_back(L.adj[k]);
        }
    }
  }
  return order;
}

// What the sweeps of a level read and write, with vertex order[p] stored at
// p: the same graph (every adjacency list in its own order, translated), the
// same constraints, pull and fields, and the same colour classes, each listed
// by ascending storage index. The vertices of a class have no neighbour in
// it, so the order within a class does not change a Gauss-Seidel sweep: the
// sweeps over the copy compute what they would over `L`, bit for bit.
inline Field_level sweep_copy(const Field_level& L, const std::vector<std::uint32_t>& order)
{
  const std::size_t n = L.size();
  std::vector<std::uint32_t> slot(n);
  for(std::uint32_t p = 0; p < n; ++p)
    slot[order[p]] = p;
  Field_level S;
  auto gather = [&order](const auto& from, auto& to) {
    to.resize(from.size());
    for(std::size_t p = 0; p < from.size(); ++p)
      to[p] = from[order[p]];
  };
  gather(L.V, S.V);
  gather(L.N, S.N);
  gather(L.constraint, S.constraint);
  gather(L.constraint_dir, S.constraint_dir);
  gather(L.pull_dir, S.pull_dir);
  gather(L.pull_weight, S.pull_weight);
  gather(L.Q, S.Q);
  gather(L.O, S.O);
  S.adj_offset.assign(n + 1, 0);
  S.adj.reserve(L.adj.size());
  for(std::size_t p = 0; p < n; ++p) {
    for(std::size_t k = L.adj_offset[order[p]]; k < L.adj_offset[order[p] + 1]; ++k)
      S.adj.push_back(slot[L.adj[k]]);
    S.adj_offset[p + 1] = S.adj.size();
  }
  S.colour_offset = L.colour_offset;
  S.colour_order.resize(n);
  for(std::size_t r = 0; r < n; ++r)
    S.colour_order[r] = slot[L.colour_order[r]];
  for(std::size_t c = 0; c + 1 < S.colour_offset.size(); ++c)
    std::sort(S.colour_order.begin() + std::ptrdiff_t(S.colour_offset[c]),
              S.colour_order.begin() + std::ptrdiff_t(S.colour_offset[c + 1]));
  return S;
}

// One Gauss-Seidel sweep: `update(i)` on every vertex, class after class, the
// vertices of a class in parallel chunks.
template <class Update>
void colour_sweep(const Field_level& L, Worker_pool& pool, const Update& update)
{
  const std::size_t chunk = 256;
  for(std::size_t c = 0; c + 1 < L.colour_offset.size(); ++c) {
    const std::size_t begin = L.colour_offset[c], end = L.colour_offset[c + 1];
    pool.parallel_for((end - begin + chunk - 1) / chunk, [&](std::size_t k) {
      const std::size_t stop = std::min(end, begin + (k + 1) * chunk);
      for(std::size_t r = begin + k * chunk; r < stop; ++r)
        update(L.colour_order[r]);
    });
  }
}

// §4: the orientation update of one vertex. The running average of the
// matched neighbour directions is followed by the curvature pull (the
// principal direction as an extra neighbour of weight pull_weight x degree);
// constrained vertices keep their direction.
// `T[i]` is n x q of every vertex, kept up to date with `L.Q`.
inline void smooth_orientation_at(Field_level& L, std::vector<Eigen_vec3>& T, std::size_t i)
{
  const Eigen_vec3& n = L.N[i];
  if(L.constraint[i] != Field_constraint::FREE) {
    L.Q[i] = L.constraint_dir[i];
    T[i] = n.cross(L.Q[i]);
    return;
  }
  Eigen_vec3 sum = L.Q[i];
  double weight_sum = 0;
  for(std::size_t k = L.adj_offset[i]; k < L.adj_offset[i + 1]; ++k) {
    const std::uint32_t j = L.adj[k];
    const auto m = compat_orientation_4_at(sum, n.cross(sum), L.Q[j], T[j]);
    sum = tangent_unit(m.first * weight_sum + m.second, n, sum);
    weight_sum += 1.0;
  }
  const double pull = L.pull_weight[i] * double(L.degree(i));
  if(pull > 0) {
    const auto m = compat_orientation_4(sum, n, L.pull_dir[i], n);
    sum = tangent_unit(m.first * weight_sum + m.second * pull, n, sum);
  }
  L.Q[i] = sum;
  T[i] = n.cross(sum);
}

// What the position sweeps of one level read and do not change: the middle
// point of every directed edge (middle_point(), in the order of `adj`) and the
// second lattice axis n x q of every vertex (the orientation field is solved
// before the position field).
struct Position_tables
{
  std::vector<Eigen_vec3> middle; // by adjacency entry
  std::vector<Eigen_vec3> T;      // by vertex

  void fill(const Field_level& L, Worker_pool& pool)
  {
    const std::size_t n = L.size(), chunk = 256;
    middle.resize(L.adj.size());
    T.resize(n);
    pool.parallel_for((n + chunk - 1) / chunk, [&](std::size_t c) {
      for(std::size_t i = c * chunk; i < std::min(n, (c + 1) * chunk); ++i) {
        T[i] = L.N[i].cross(L.Q[i]);
        for(std::size_t k = L.adj_offset[i]; k < L.adj_offset[i + 1]; ++k)
          middle[k] = middle_point(L.V[i], L.N[i], L.V[L.adj[k]], L.N[L.adj[k]]);
      }
    });
  }
};

// §5: the position update of one vertex: the running average of the matched
// lattice points of the neighbours, kept in the tangent plane, then on the
// constraint line (LINE) or at the vertex (CORNER), then rounded to the
// lattice point nearest the vertex (position_round_4).
inline void smooth_position_at(Field_level& L, const Position_tables& tables, std::size_t i, double s)
{
  const Eigen_vec3 &v = L.V[i], &n = L.N[i], &q = L.Q[i], &t = tables.T[i];
  if(L.constraint[i] == Field_constraint::CORNER) {
    L.O[i] = v;
    return;
  }
  Eigen_vec3 sum = L.O[i];
  double weight_sum = 0;
  for(std::size_t k = L.adj_offset[i]; k < L.adj_offset[i + 1]; ++k) {
    const std::uint32_t j = L.adj[k];
    const Position_match m = compat_position_4_at(tables.middle[k], q, t, sum, L.Q[j], tables.T[j], L.O[j], s);
    sum = (m.point0 * weight_sum + m.point1) / (weight_sum + 1.0);
    weight_sum += 1.0;
    sum -= n * n.dot(sum - v);
  }
  if(L.constraint[i] == Field_constraint::LINE) {
    const Eigen_vec3& d = L.constraint_dir[i];
    sum = v + d * d.dot(sum - v);
  }
  L.O[i] = position_round_4(sum, q, n, v, s);
}

// Initial orientation at the coarsest level: the principal direction where the
// curvature is anisotropic, the constraint where there is one, else any tangent.
inline void initialise_orientations(Field_level& L)
{
  L.Q.resize(L.size());
  for(std::size_t i = 0; i < L.size(); ++i) {
    if(L.constraint[i] != Field_constraint::FREE)
      L.Q[i] = L.constraint_dir[i];
    else if(L.pull_weight[i] > 0)
      L.Q[i] = tangent_unit(L.pull_dir[i], L.N[i], any_tangent(L.N[i]));
    else
      L.Q[i] = any_tangent(L.N[i]);
  }
}

// §6: the fields are solved on the coarsest level first, then copied to the
// children (projected into their tangent planes) and smoothed again.
inline void solve_orientation_field(std::vector<Field_level>& levels, int iterations, Worker_pool& pool)
{
  initialise_orientations(levels.back());
  std::vector<Eigen_vec3> T; // n x q, by vertex of the level being smoothed
  for(std::size_t l = levels.size(); l-- > 0;) {
    Field_level& L = levels[l];
    if(l + 1 < levels.size()) {
      const Field_level& C = levels[l + 1];
      L.Q.resize(L.size());
      for(std::size_t i = 0; i < L.size(); ++i)
        L.Q[i] = tangent_unit(C.Q[L.parent[i]], L.N[i], any_tangent(L.N[i]));
    }
    if(L.colour_offset.empty())
      colour_level(L);
    const std::vector<std::uint32_t> order = breadth_first_order(L);
    Field_level S = sweep_copy(L, order);
    T.resize(S.size());
    for(std::size_t p = 0; p < S.size(); ++p)
      T[p] = S.N[p].cross(S.Q[p]);
    for(int it = 0; it < iterations; ++it)
      colour_sweep(S, pool, [&S, &T](std::size_t p) { smooth_orientation_at(S, T, p); });
    for(std::size_t p = 0; p < S.size(); ++p)
      L.Q[order[p]] = S.Q[p];
  }
}

inline void solve_position_field(std::vector<Field_level>& levels, int iterations, double s, Worker_pool& pool)
{
  Position_tables tables; // one level at a time, the finest last: its buffers are reused
  for(std::size_t l = levels.size(); l-- > 0;) {
    Field_level& L = levels[l];
    L.O.resize(L.size());
    for(std::size_t i = 0; i < L.size(); ++i) {
      if(l + 1 < levels.size()) {
        const Eigen_vec3& o = levels[l + 1].O[L.parent[i]];
        L.O[i] = o - L.N[i] * L.N[i].dot(o - L.V[i]);
      } else
        L.O[i] = L.V[i];
    }
    if(L.colour_offset.empty())
      colour_level(L);
    const std::vector<std::uint32_t> order = breadth_first_order(L);
    Field_level S = sweep_copy(L, order);
    tables.fill(S, pool);
    for(int it = 0; it < iterations; ++it)
      colour_sweep(S, pool, [&S, &tables, s](std::size_t p) { smooth_position_at(S, tables, p, s); });
    for(std::size_t p = 0; p < S.size(); ++p)
      L.O[order[p]] = S.O[p];
  }
}

} // namespace internal
} // namespace FlowRep
} // namespace CGAL

#endif // CGAL_FLOWREP_INTERNAL_INSTANT_FIELD_SOLVER_H
