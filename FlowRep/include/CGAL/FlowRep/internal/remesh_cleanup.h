// SPDX-License-Identifier: GPL-3.0-or-later
// Copyright (c) 2026 The FlowRep developers.
#ifndef CGAL_FLOWREP_INTERNAL_REMESH_CLEANUP_H
#define CGAL_FLOWREP_INTERNAL_REMESH_CLEANUP_H

// The isotropic clean-up of remesh_curvature_aligned()'s working mesh: the
// mesh of CGAL::Polygon_mesh_processing::isotropic_remeshing() with its
// defaults, its tangential relaxation and its projection onto the input's
// patches made on several threads (doc/design_decisions.md,
// "Curvature-aligned remeshing: parallel clean-up").

#include <CGAL/FlowRep/internal/worker_pool.h>

#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/AABB_triangle_primitive.h>
#include <CGAL/Polygon_mesh_processing/compute_normal.h>
#include <CGAL/Polygon_mesh_processing/connected_components.h>
#include <CGAL/Polygon_mesh_processing/remesh.h>
#include <CGAL/Polygon_mesh_processing/shape_predicates.h>
#include <CGAL/Surface_mesh.h>

#include <algorithm>
#include <cstddef>
#include <exception>
#include <functional>
#include <map>
#include <memory>
#include <thread>
#include <utility>
#include <vector>

namespace CGAL {
namespace FlowRep {
namespace internal {

/*
  The projection of isotropic_remeshing()'s default (CGAL 5.5,
  Incremental_remesher::init_remeshing() and project_to_surface()), rebuilt
  outside it so that the closest points can be asked in parallel: one AABB
  tree per patch of the mesh before the remeshing, on its non-degenerate
  triangles in face order, each triangle from the target of the face's
  halfedge on, the trees numbered in the order their patches first appear; a
  vertex goes to the closest point of the tree of the patch of the face of its
  halfedge (of the first tree if that patch has none).
*/
template <class Mesh, class PatchMap>
class Patch_projection
{
public:
  using Kernel = typename CGAL::Kernel_traits<typename Mesh::Point>::Kernel;
  using Point = typename Mesh::Point;
  using Vertex = typename Mesh::Vertex_index;

  // The patches `patch` of `m` before its remeshing; the trees are built by
  // build_trees() (on another thread if the caller wishes: it reads copies).
  Patch_projection(const Mesh& m, PatchMap patch) : m_mesh(m), m_patch(patch)
  {
    std::vector<std::size_t> patch_of;
    for(auto f : faces(m)) {
      if(CGAL::Polygon_mesh_processing::is_degenerate_triangle_face(f, m))
        continue;
      const std::size_t pid = get(patch, f);
      const auto h = m.halfedge(f);
      m_triangles.emplace_back(m.point(m.target(h)), m.point(m.target(m.next(h))),
                               m.point(m.target(m.next(m.next(h)))));
      patch_of.push_back(pid);
      m_tree_of.emplace(pid, m_tree_of.size());
    }
    m_trees.resize(m_tree_of.size());
    m_members.resize(m_tree_of.size());
    for(std::size_t t = 0; t < m_triangles.size(); ++t)
      m_members[m_tree_of.at(patch_of[t])].push_back(t);
  }

  void build_trees()
  {
    for(std::size_t i = 0; i < m_trees.size(); ++i) {
      m_trees[i] = std::make_unique<Tree>();
      for(std::size_t t : m_members[i])
        m_trees[i]->insert(m_triangles.begin() + std::ptrdiff_t(t));
      m_trees[i]->build();
      m_trees[i]->accelerate_distance_queries(); // the default's, built now: parallel queries only read
    }
    m_members.clear();
  }

  // The closest point of v's patch to v (v not on the border).
  Point project(Vertex v) const
  {
    const auto it = m_tree_of.find(std::size_t(get(m_patch, m_mesh.face(m_mesh.halfedge(v)))));
    return m_trees[it == m_tree_of.end() ? 0 : it->second]->closest_point(m_mesh.point(v));
  }

private:
  using Primitive = CGAL::AABB_triangle_primitive<Kernel, typename std::vector<typename Kernel::Triangle_3>::iterator>;
  using Tree = CGAL::AABB_tree<CGAL::AABB_traits<Kernel, Primitive>>;

  const Mesh& m_mesh;
  PatchMap m_patch;
  std::vector<typename Kernel::Triangle_3> m_triangles;
  std::map<std::size_t, std::size_t> m_tree_of; // patch id -> tree
  std::vector<std::vector<std::size_t>> m_members;
  std::vector<std::unique_ptr<Tree>> m_trees;
};

// The vertices the clean-up moves (relaxes and projects): those none of whose
// edges is a constraint or a border. In isotropic_remeshing() of all faces
// these are the ones with no edge on a patch border or on the border, the
// patches being split by the constrained edges (CGAL 5.5,
// Incremental_remesher::is_on_patch(), tangential_relaxation_impl()).
template <class Mesh, class CreaseMap>
bool moves_in_cleanup(const Mesh& m, CreaseMap crease, typename Mesh::Vertex_index v)
{
  if(m.is_removed(v) || m.is_isolated(v))
    return false;
  for(auto h : CGAL::halfedges_around_target(v, m))
    if(m.is_border(h) || m.is_border(m.opposite(h)) || get(crease, m.edge(h)))
      return false;
  return true;
}

// `fn(c)` for c in [0, n), in parallel chunks (each c independent).
template <class Fn>
void parallel_chunks(Worker_pool& pool, std::size_t n, const Fn& fn)
{
  const std::size_t chunk = 256;
  pool.parallel_for((n + chunk - 1) / chunk, [&](std::size_t k) {
    for(std::size_t c = k * chunk; c < std::min(n, (k + 1) * chunk); ++c)
      fn(c);
  });
}

/*
  One step of CGAL::Polygon_mesh_processing::tangential_relaxation() (CGAL
  5.5) as isotropic_remeshing() makes it, constraints not relaxed: the vertex
  normals, the barycentres of the one-rings and their projections onto the
  tangent planes are computed in parallel (each depends on the positions
  before the step only), then the vertices are moved one after the other in
  index order, each move halved until no incident face turns over (at most
  five times, else cancelled), as CGAL moves them: a move sees the moves made
  before it. The same operations in the same order give the same positions.
*/
// `moves` is set to moves_in_cleanup() of every vertex, for the projection
// that follows (the relaxation does not change the connectivity).
template <class Point, class CreaseMap>
void cleanup_relaxation(CGAL::Surface_mesh<Point>& m, CreaseMap crease, Worker_pool& pool, std::vector<char>& moves)
{
  namespace PMP = CGAL::Polygon_mesh_processing;
  using Mesh = CGAL::Surface_mesh<Point>;
  using Vector = typename CGAL::Kernel_traits<Point>::Kernel::Vector_3;
  using Vertex = typename Mesh::Vertex_index;
  using Face = typename Mesh::Face_index;
  auto face_normal = m.template add_property_map<Face, Vector>("f:flowrep_cleanup_normal", CGAL::NULL_VECTOR).first;
  parallel_chunks(pool, m.num_faces(), [&](std::size_t i) {
    const Face f(static_cast<typename Face::size_type>(i));
    if(!m.is_removed(f))
      face_normal[f] = PMP::compute_face_normal(f, m);
  });
  const std::size_t n = m.num_vertices(); // used and removed
  moves.assign(n, 0);
  std::vector<Point> target(n);
  parallel_chunks(pool, n, [&](std::size_t i) {
    const Vertex v(static_cast<typename Vertex::size_type>(i));
    if(!moves_in_cleanup(m, crease, v))
      return;
    moves[i] = 1;
    const Vector vn = PMP::compute_vertex_normal(v, m, CGAL::parameters::face_normal_map(face_normal));
    Vector move = CGAL::NULL_VECTOR;
    unsigned int star_size = 0;
    for(auto h : CGAL::halfedges_around_target(v, m)) {
      move = move + Vector(m.point(v), m.point(m.source(h)));
      ++star_size;
    }
    move = (1. / static_cast<double>(star_size)) * move;
    const Point qv = m.point(v) + move;
    target[i] = qv + (vn * Vector(qv, m.point(v))) * vn;
  });
  m.remove_property_map(face_normal);
  // no edge around a moved vertex is constrained: every pair of consecutive
  // faces is checked (CGAL's check_normals())
  auto faces_agree = [&m](Vertex v) {
    bool first_run = true;
    Vector prev = CGAL::NULL_VECTOR, first = CGAL::NULL_VECTOR;
    for(auto hd : CGAL::halfedges_around_target(v, m)) {
      if(m.is_border(hd))
        continue;
      const Vector nf = PMP::compute_face_normal(m.face(hd), m);
      if(nf == CGAL::NULL_VECTOR)
        continue;
      if(first_run) {
        first_run = false;
        first = nf;
      } else if(CGAL::to_double(nf * prev) <= 0)
        return false;
      prev = nf;
    }
    return !(CGAL::to_double(first * prev) <= 0);
  };
  for(std::size_t i = 0; i < n; ++i) {
    if(!moves[i])
      continue;
    const Vertex v(static_cast<typename Vertex::size_type>(i));
    const Point initial = m.point(v);
    const Vector move(initial, target[i]);
    m.point(v) = target[i];
    double frac = 1.;
    while(frac > 0.03 && !faces_agree(v)) {
      frac = 0.5 * frac;
      m.point(v) = initial + frac * move;
    }
    if(frac <= 0.02)
      m.point(v) = initial;
  }
}

/*
  The projection functor of isotropic_remeshing() that makes the relaxation
  step too (the call's own is switched off): CGAL asks for the projections of
  the vertices of a pass one after the other (those that move in the
  clean-up, moves_in_cleanup()), after the pass's splits, collapses and flips.
  At the first question of a pass the relaxation is made (cleanup_relaxation())
  and the projections of all the vertices it moved are computed in parallel;
  the pass ends when each of them has been asked for. A question about another
  vertex (none, if CGAL's statuses are as moves_in_cleanup() has them) is
  answered with its projection alone.
*/
template <class Mesh, class CreaseMap, class Projection>
struct Cleanup_passes
{
  Mesh& m;
  CreaseMap crease;
  const Projection& projection;
  Worker_pool& pool;
  std::function<void()> wait_for_trees;
  std::vector<char> moves;
  std::vector<typename Mesh::Point> answers;
  std::size_t expected = 0, answered = 0;

  typename Mesh::Point answer(typename Mesh::Vertex_index v)
  {
    using Vertex = typename Mesh::Vertex_index;
    if(answered == expected) { // a new pass
      wait_for_trees();
      cleanup_relaxation(m, crease, pool, moves);
      answers.resize(moves.size());
      parallel_chunks(pool, moves.size(), [&](std::size_t i) {
        if(moves[i])
          answers[i] = projection.project(Vertex(static_cast<typename Vertex::size_type>(i)));
      });
      expected = std::size_t(std::count(moves.begin(), moves.end(), char(1)));
      answered = 0;
    }
    if(v.idx() < moves.size() && moves[v.idx()]) {
      ++answered;
      return answers[v.idx()];
    }
    return projection.project(v);
  }
};

// isotropic_remeshing() of all of `m` at `length` with `iterations`, the edges
// of `crease` constrained and not protected, one relaxation step per
// iteration; the same mesh as that call with its defaults, its relaxation and
// projection made on `threads` threads (Cleanup_passes, cleanup_relaxation(),
// Patch_projection). The patch trees are built on a second thread during the
// first iteration's splits, collapses and flips (doc/design_decisions.md,
// "Curvature-aligned remeshing: parallel clean-up").
template <class Point, class CreaseMap>
void isotropic_cleanup(CGAL::Surface_mesh<Point>& m, double length, unsigned iterations, CreaseMap crease,
                       unsigned threads)
{
  namespace PMP = CGAL::Polygon_mesh_processing;
  using Mesh = CGAL::Surface_mesh<Point>;
  using PatchMap = typename Mesh::template Property_map<typename Mesh::Face_index, std::size_t>;
  using Projection = Patch_projection<Mesh, PatchMap>;
  PatchMap patch = m.template add_property_map<typename Mesh::Face_index, std::size_t>("f:flowrep_cleanup_patch", 0).first;
  // the default face_patch_map: connected components between constrained edges
  PMP::connected_components(m, patch,
                            CGAL::parameters::edge_is_constrained_map(crease)
                                .face_index_map(CGAL::get_initialized_face_index_map(m)));
  Worker_pool pool(threads);
  Projection projection(m, patch);
  std::exception_ptr error;
  std::thread builder;
  auto build = [&] {
    try {
      projection.build_trees();
    } catch(...) {
      error = std::current_exception();
    }
  };
  if(threads > 1)
    builder = std::thread(build);
  else
    build();
  struct Joiner // the builder is joined however the clean-up ends
  {
    std::thread& t;
    ~Joiner()
    {
      if(t.joinable())
        t.join();
    }
  } joiner{builder};
  auto wait_for_trees = [&] {
    if(builder.joinable())
      builder.join();
    if(error)
      std::rethrow_exception(error);
  };
  Cleanup_passes<Mesh, CreaseMap, Projection> passes{m, crease, projection, pool, wait_for_trees, {}, {}};
  struct Functor
  {
    Cleanup_passes<Mesh, CreaseMap, Projection>* passes;
    Point operator()(typename Mesh::Vertex_index v) const { return passes->answer(v); }
  };
  PMP::isotropic_remeshing(faces(m), length, m,
                           CGAL::parameters::number_of_iterations(iterations)
                               .edge_is_constrained_map(crease)
                               .protect_constraints(false)
                               .face_patch_map(patch)
                               .number_of_relaxation_steps(0)
                               .projection_functor(Functor{&passes}));
  m.remove_property_map(patch);
}

} // namespace internal
} // namespace FlowRep
} // namespace CGAL

#endif // CGAL_FLOWREP_INTERNAL_REMESH_CLEANUP_H
