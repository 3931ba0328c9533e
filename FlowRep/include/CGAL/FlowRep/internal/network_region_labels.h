// SPDX-License-Identifier: GPL-3.0-or-later
// Copyright (c) 2026 The FlowRep developers.
#ifndef CGAL_FLOWREP_INTERNAL_NETWORK_REGION_LABELS_H
#define CGAL_FLOWREP_INTERNAL_NETWORK_REGION_LABELS_H

/// \file internal/network_region_labels.h
/// The regions (cycles) of `Curve_network` (thesis §4.1): a label per face,
/// kept up to date incrementally (union by size across freed edges, a
/// multi-source flood where new edges may split a region), each step logged in
/// the network's undo record. Not part of the API.

#include <CGAL/FlowRep/internal/network_undo_log.h>

#include <CGAL/assertions.h>
#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/iterator.h>

#include <algorithm>
#include <cstddef>
#include <map>
#include <stdexcept>
#include <string>
#include <set>
#include <utility>
#include <vector>

namespace CGAL {
namespace FlowRep {
namespace internal {

// The walk of `Curve_network::boundary_loops()` from boundary halfedge `h` to the next one:
// turn around target(h) from next(h), crossing the edges of halfedges that are not boundary
// (`is_boundary(n)` false). Each halfedge out of target(h) is visited at most once, so a full
// turn (back at next(h)) means the boundary is inconsistent with the mesh: that throws
// std::logic_error naming `what`, instead of walking on with a halfedge off the boundary.
template <typename Graph, typename IsBoundary>
typename boost::graph_traits<Graph>::halfedge_descriptor
next_boundary_halfedge(typename boost::graph_traits<Graph>::halfedge_descriptor h, const Graph& g,
                       const IsBoundary& is_boundary, const std::string& what)
{
  const auto first = next(h, g);
  auto n = first;
  while(!is_boundary(n)) {
    n = next(opposite(n, g), g);
    if(n == first)
      throw std::logic_error(what + ": a full turn around a vertex found no boundary halfedge");
  }
  return n;
}

/*
  The region labelling of a `Curve_network` over `Context` (a `Mesh_context`).
  The network edges are read from the network's table `edge_curves` (curve ids
  per edge index, empty: not a network edge), passed to each call that floods.
*/
template <class PolygonMesh, class Context, class Curve>
class Network_region_labels
{
  using GT = boost::graph_traits<PolygonMesh>;
  using halfedge_descriptor = typename GT::halfedge_descriptor;
  using edge_descriptor = typename GT::edge_descriptor;
  using face_descriptor = typename GT::face_descriptor;

public:
  using Edge_curves = std::vector<std::vector<std::size_t>>;
  using Undo_log = Network_undo_log<Curve, edge_descriptor, face_descriptor>;
  using Undo_record = typename Undo_log::Record;
  static constexpr std::size_t null_region = std::size_t(-1);

  explicit Network_region_labels(const Context& ctx)
      : m_ctx(ctx), m_mesh(ctx.mesh()),
        m_face_region(ctx.number_of_faces(), null_region),
        m_face_mark(ctx.number_of_faces(), 0),
        m_faces_by_index(ctx.number_of_faces())
  {
    for(face_descriptor f : faces(m_mesh))
      m_faces_by_index[ctx.index(f)] = f;
  }

  std::size_t number_of_regions() const { return m_alive_regions.size(); }
  std::vector<std::size_t> region_ids() const { return std::vector<std::size_t>(m_alive_regions.begin(), m_alive_regions.end()); }
  bool has_region(std::size_t r) const { return r < m_regions.size() && m_regions[r].alive; }
  std::size_t region_of(face_descriptor f) const
  {
    return f == GT::null_face() ? null_region : m_face_region[m_ctx.index(f)];
  }
  const std::vector<face_descriptor>& faces_of_region(std::size_t r) const { return m_regions[r].faces; }
  std::size_t region_stamp(std::size_t r) const { return m_regions[r].stamp; }
  std::size_t operation_count() const { return m_operation; }
  const std::vector<std::size_t>& changed_regions() const { return m_changed; }
  const std::vector<std::size_t>& removed_regions() const { return m_removed; }

  /// `Curve_network::recompute_regions()` (the undo record already ended).
  void recompute_regions(const Edge_curves& edge_curves, Undo_log& undo)
  {
    begin_operation();
    for(std::size_t r : m_alive_regions) {
      m_regions[r].alive = false;
      m_regions[r].faces.clear();
      m_removed.push_back(r);
    }
    m_alive_regions.clear();
    std::fill(m_face_region.begin(), m_face_region.end(), null_region);
    for(face_descriptor f : faces(m_mesh)) {
      if(m_face_region[m_ctx.index(f)] != null_region)
        continue;
      const std::size_t r = new_region(undo);
      flood(f, edge_curves, [&](face_descriptor g) { return m_face_region[m_ctx.index(g)] == null_region; },
            [&](face_descriptor g) {
              m_face_region[m_ctx.index(g)] = r;
              m_regions[r].faces.push_back(g);
            });
    }
    finish_operation();
  }

  std::vector<std::size_t> region_labels_from_scratch(const Edge_curves& edge_curves) const
  {
    const std::size_t nf = m_ctx.number_of_faces();
    std::vector<std::size_t> label(nf, null_region);
    std::vector<face_descriptor> stack;
    for(std::size_t i = 0; i < nf; ++i) {
      if(label[i] != null_region)
        continue;
      label[i] = i;
      stack.assign(1, m_faces_by_index[i]);
      while(!stack.empty()) {
        const face_descriptor g = stack.back();
        stack.pop_back();
        for_each_face_across(g, edge_curves, [&](face_descriptor o) {
          if(label[m_ctx.index(o)] == null_region) {
            label[m_ctx.index(o)] = i;
            stack.push_back(o);
          }
        });
      }
    }
    return label;
  }

  std::vector<std::size_t> canonical_region_labels() const
  {
    std::vector<std::size_t> label(m_ctx.number_of_faces(), null_region);
    for(std::size_t r : m_alive_regions) {
      std::size_t m = null_region;
      for(face_descriptor f : m_regions[r].faces)
        m = (std::min)(m, m_ctx.index(f));
      for(face_descriptor f : m_regions[r].faces)
        label[m_ctx.index(f)] = m;
    }
    return label;
  }

  void begin_operation()
  {
    ++m_operation;
    m_changed.clear();
    m_removed.clear();
  }

  void finish_operation()
  {
    std::vector<std::size_t> ch;
    for(std::size_t r : m_changed_set)
      if(m_regions[r].alive)
        ch.push_back(r);
    m_changed = std::move(ch);
    m_changed_set.clear();
    std::sort(m_removed.begin(), m_removed.end());
    m_removed.erase(std::unique(m_removed.begin(), m_removed.end()), m_removed.end());
  }

  void mark_changed(std::size_t r, Undo_log& undo)
  {
    if(r == null_region)
      return;
    if(undo.is_recording() && m_regions[r].stamp != m_operation)
      undo.record(Undo_record{Undo_record::REGION_STAMP, r, m_regions[r].stamp});
    m_regions[r].stamp = m_operation;
    m_changed_set.insert(r);
  }

  std::size_t new_region(Undo_log& undo)
  {
    const std::size_t r = m_regions.size();
    m_regions.push_back(Region_record{true, {}, m_operation});
    undo.record(Undo_record{Undo_record::REGION_CREATED, r});
    m_alive_regions.insert(r);
    m_changed_set.insert(r);
    return r;
  }

  /// Calls `fn(o)` for each face `o` beside face `g` across an edge that is
  /// neither a network edge nor on the mesh border.
  template <class Fn>
  void for_each_face_across(face_descriptor g, const Edge_curves& edge_curves, Fn fn) const
  {
    for(halfedge_descriptor h : CGAL::halfedges_around_face(halfedge(g, m_mesh), m_mesh)) {
      if(!edge_curves[m_ctx.index(edge(h, m_mesh))].empty())
        continue;
      const face_descriptor o = face(opposite(h, m_mesh), m_mesh);
      if(o != GT::null_face())
        fn(o);
    }
  }

  /// Depth-first flood fill from `seed` across non-network edges, visiting faces accepted by `accept`.
  template <class Accept, class Visit_face>
  void flood(face_descriptor seed, const Edge_curves& edge_curves, Accept accept, Visit_face visit)
  {
    std::vector<face_descriptor> stack(1, seed);
    visit(seed);
    while(!stack.empty()) {
      const face_descriptor g = stack.back();
      stack.pop_back();
      for_each_face_across(g, edge_curves, [&](face_descriptor o) {
        if(accept(o)) {
          visit(o);
          stack.push_back(o);
        }
      });
    }
  }

  /// Removal: union by size of the regions on both sides of each freed edge (§4.1).
  void merge_across(const std::vector<edge_descriptor>& freed, Undo_log& undo)
  {
    for(edge_descriptor e : freed) {
      const halfedge_descriptor h = halfedge(e, m_mesh);
      const std::size_t a = region_of(face(h, m_mesh));
      const std::size_t b = region_of(face(opposite(h, m_mesh), m_mesh));
      if(a == null_region || b == null_region || a == b) {
        mark_changed(a, undo);
        mark_changed(b, undo);
        continue;
      }
      std::size_t big = a, small = b;
      if(m_regions[a].faces.size() < m_regions[b].faces.size() ||
         (m_regions[a].faces.size() == m_regions[b].faces.size() && b < a))
        std::swap(big, small);
      if(undo.is_recording()) {
        Undo_record u{Undo_record::REGION_MERGED, big, small};
        u.size = m_regions[big].faces.size();
        undo.record(std::move(u));
      }
      for(face_descriptor f : m_regions[small].faces) {
        m_face_region[m_ctx.index(f)] = big;
        m_regions[big].faces.push_back(f);
      }
      m_regions[small].faces.clear();
      m_regions[small].faces.shrink_to_fit();
      m_regions[small].alive = false;
      m_alive_regions.erase(small);
      m_changed_set.erase(small);
      m_removed.push_back(small);
      mark_changed(big, undo);
    }
  }


  /// Insertion: each region holding a new network edge is split into its
  /// components (`split_region()`), seeded by the faces beside its new edges.
  void split_at(const std::vector<edge_descriptor>& added, const Edge_curves& edge_curves, Undo_log& undo)
  {
    std::map<std::size_t, std::vector<face_descriptor>> seeds; // region -> faces beside new edges
    for(edge_descriptor e : added) {
      const halfedge_descriptor h = halfedge(e, m_mesh);
      for(halfedge_descriptor g : {h, opposite(h, m_mesh)}) {
        const face_descriptor f = face(g, m_mesh);
        const std::size_t r = region_of(f);
        if(r != null_region)
          seeds[r].push_back(f);
      }
    }
    for(auto& rs : seeds) {
      mark_changed(rs.first, undo);
      split_region(rs.first, rs.second, edge_curves, undo);
    }
  }

  /*
    Splits region `r` (connected before the new edges; each of its components
    now holds a face of `seeds`) into its components: a breadth-first flood from
    every seed at once, the floods united where they meet, until at most one is
    still growing. A flood that ran out is a whole component; the faces no
    finished flood reached form the last one. The floods advance a layer at a
    time, so the work is bounded by about twice the smaller sides, not by the
    region (a flowline beside another cuts a strip off a large region). The
    components, ordered by their first face in the region's face list, keep that
    list's order; the largest keeps the id `r` (the first of equal ones).
  */
  void split_region(std::size_t r, const std::vector<face_descriptor>& seeds, const Edge_curves& edge_curves, Undo_log& undo)
  {
    // Flood k marks its faces `base + k`: every older mark is below `base`.
    const std::size_t base = m_mark + 1;
    std::vector<std::size_t>& parent = m_flood_parent;   // union-find over the floods
    std::vector<std::size_t>& pending = m_flood_pending; // queued faces, per root
    std::vector<std::size_t>& reached = m_flood_reached; // marked faces, per root
    std::vector<std::pair<face_descriptor, std::size_t>>& queue = m_flood_queue; // (face, flood)
    parent.clear();
    pending.clear();
    reached.clear();
    queue.clear();
    for(face_descriptor s : seeds) {
      std::size_t& mk = m_face_mark[m_ctx.index(s)];
      if(mk >= base)
        continue;
      mk = base + parent.size();
      queue.emplace_back(s, parent.size());
      parent.push_back(parent.size());
      pending.push_back(1);
      reached.push_back(1);
    }
    m_mark = base + parent.size();
    auto find = [&](std::size_t k) {
      while(parent[k] != k)
        k = parent[k] = parent[parent[k]];
      return k;
    };
    std::size_t growing = parent.size(); // roots with queued faces
    for(std::size_t head = 0; head < queue.size() && growing > 1; ++head) {
      const std::size_t a = find(queue[head].second);
      for_each_face_across(queue[head].first, edge_curves, [&](face_descriptor o) { // (queue grows inside: no reference into it)
        if(m_face_region[m_ctx.index(o)] != r)
          return;
        std::size_t& mk = m_face_mark[m_ctx.index(o)];
        if(mk < base) {
          mk = base + a;
          queue.emplace_back(o, a);
          ++pending[a];
          ++reached[a];
        } else if(mk != base + a) {
          const std::size_t b = find(mk - base);
          if(b != a) { // two floods of one component meet (b is still growing)
            parent[b] = a;
            pending[a] += pending[b];
            reached[a] += reached[b];
            --growing;
          }
        }
      });
      if(--pending[a] == 0)
        --growing; // flood a ran out: a whole component
    }
    // The roots: finished ones, and at most one still growing (the rest of the faces).
    const std::size_t none = std::size_t(-1);
    std::size_t rest = none, components = 0;
    for(std::size_t k = 0; k < parent.size(); ++k)
      if(parent[k] == k) {
        ++components;
        if(pending[k] > 0)
          rest = k;
      }
    if(components <= 1)
      return; // still one region
    std::size_t rest_size = m_regions[r].faces.size();
    for(std::size_t k = 0; k < parent.size(); ++k)
      if(parent[k] == k && k != rest)
        rest_size -= reached[k];
    if(rest != none)
      reached[rest] = rest_size; // with the faces no flood reached
    // The components in the order of their first face in the list.
    std::vector<std::size_t> comp_of_root(parent.size(), none);
    for(std::size_t k = 0; k < parent.size(); ++k)
      parent[k] = find(k);
    std::vector<std::vector<face_descriptor>> comps;
    for(face_descriptor f : m_regions[r].faces) {
      const std::size_t mk = m_face_mark[m_ctx.index(f)];
      const std::size_t root = mk >= base ? parent[mk - base] : rest;
      CGAL_assertion(root != none); // all floods finished: every face was reached
      std::size_t& c = comp_of_root[root];
      if(c == none) {
        c = comps.size();
        comps.emplace_back();
        comps.back().reserve(reached[root]);
      }
      comps[c].push_back(f);
    }
    CGAL_assertion(comps.size() == components);
    std::size_t keep = 0;
    for(std::size_t i = 1; i < comps.size(); ++i)
      if(comps[i].size() > comps[keep].size())
        keep = i;
    std::vector<std::size_t> split_off;
    for(std::size_t i = 0; i < comps.size(); ++i) {
      if(i == keep)
        continue;
      const std::size_t nr = new_region(undo);
      split_off.push_back(nr);
      for(face_descriptor f : comps[i])
        m_face_region[m_ctx.index(f)] = nr;
      m_regions[nr].faces = std::move(comps[i]);
    }
    if(undo.is_recording()) {
      Undo_record u{Undo_record::REGION_SPLIT, r};
      u.faces = std::move(m_regions[r].faces);
      u.ids = std::move(split_off);
      undo.record(std::move(u));
    }
    m_regions[r].faces = std::move(comps[keep]);
  }

  /// Reverts a region step of the undo record (curve steps are the network's).
  void revert(Undo_record& u)
  {
    switch(u.kind) {
    case Undo_record::REGION_STAMP:
      m_regions[u.id].stamp = u.value;
      m_changed_set.insert(u.id);
      break;
    case Undo_record::REGION_CREATED:
      m_regions[u.id].alive = false;
      m_regions[u.id].faces.clear();
      m_regions[u.id].faces.shrink_to_fit();
      m_alive_regions.erase(u.id);
      m_changed_set.erase(u.id);
      m_removed.push_back(u.id);
      break;
    case Undo_record::REGION_SPLIT:
      for(std::size_t nr : u.ids)
        for(face_descriptor f : m_regions[nr].faces)
          m_face_region[m_ctx.index(f)] = u.id;
      m_regions[u.id].faces = std::move(u.faces);
      m_changed_set.insert(u.id);
      break;
    case Undo_record::REGION_MERGED: {
      std::vector<face_descriptor>& big = m_regions[u.id].faces;
      Region_record& small = m_regions[u.value];
      small.faces.assign(big.begin() + std::ptrdiff_t(u.size), big.end());
      big.resize(u.size);
      for(face_descriptor f : small.faces)
        m_face_region[m_ctx.index(f)] = u.value;
      small.alive = true;
      m_alive_regions.insert(u.value);
      m_changed_set.insert(u.value);
      m_changed_set.insert(u.id);
      m_removed.erase(std::remove(m_removed.begin(), m_removed.end(), u.value), m_removed.end());
      break;
    }
    default: break;
    }
  }

private:
  struct Region_record
  {
    bool alive = false;
    std::vector<face_descriptor> faces;
    std::size_t stamp = 0;
  };

  const Context& m_ctx;
  const PolygonMesh& m_mesh;
  std::vector<std::size_t> m_face_region;
  std::vector<std::size_t> m_face_mark;
  std::size_t m_mark = 0;
  // split_region()'s floods (kept to reuse their storage)
  std::vector<std::size_t> m_flood_parent, m_flood_pending, m_flood_reached;
  std::vector<std::pair<face_descriptor, std::size_t>> m_flood_queue;
  std::vector<face_descriptor> m_faces_by_index;
  std::vector<Region_record> m_regions;
  std::set<std::size_t> m_alive_regions;
  std::set<std::size_t> m_changed_set;
  std::vector<std::size_t> m_changed;
  std::vector<std::size_t> m_removed;
  std::size_t m_operation = 0;
};

} // namespace internal
} // namespace FlowRep
} // namespace CGAL

#endif // CGAL_FLOWREP_INTERNAL_NETWORK_REGION_LABELS_H
