// SPDX-License-Identifier: GPL-3.0-or-later
// Copyright (c) 2026 The FlowRep developers.
#ifndef CGAL_FLOWREP_INTERNAL_OPTIMIZER_SHORTENING_H
#define CGAL_FLOWREP_INTERNAL_OPTIMIZER_SHORTENING_H

/// \file internal/optimizer_shortening.h
/// Shortening of flowline ends: the excess ends of a freshly added flowline
/// (§7.1.3), ends left at valence 1 / 2 joints by an edit (§7.2.1), and the
/// final shortening toward trim crossings (§7.2.3); with the tests of a spiral's
/// turns (§6.2.2) that keep a join from winding one up. The opposite, growing
/// ends to the next curve, is internal/optimizer_extension.h. Not part of the API.

#include <CGAL/FlowRep/internal/optimizer_edit_log.h>

#include <CGAL/assertions.h>
#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/iterator.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <map>
#include <utility>
#include <vector>

namespace CGAL {
namespace FlowRep {
namespace internal {

template <class PolygonMesh, class VertexPointMap, class GeomTraits>
class Optimizer_shortening : public Optimizer_edit_log<PolygonMesh, VertexPointMap, GeomTraits>
{
  using Base = Optimizer_edit_log<PolygonMesh, VertexPointMap, GeomTraits>;

protected:
  using typename Base::Info;
  using Base::cosine;
  using Base::end_tangent;
  using Base::erase_curve;
  using Base::m_candidates;
  using Base::m_edge_candidate;
  using Base::m_info;
  using Base::m_ctx;
  using Base::m_log;
  using Base::m_mesh;
  using Base::m_net;
  using Base::m_open;
  using Base::m_options;
  using Base::m_working_of_net;
  using Base::set_path;

public:
  using typename Base::Path;
  using typename Base::halfedge_descriptor;
  using typename Base::vertex_descriptor;
  using Base::affected_regions;
  using Base::begin;
  using Base::commit;
  using Base::curve;
  using Base::flowline_ids;
  using Base::max_error_of;
  using Base::npos;
  using Base::rollback;

  using Base::Base;

  /// The ends at `v` of open flowlines that are not fixed (working id, 0 = first
  /// vertex, 1 = last), ignoring network curve `skip`: what `fix_bad_ends()` fixes.
  std::vector<std::pair<std::size_t, int>> flowline_ends_at(vertex_descriptor v, std::size_t skip = npos) const
  {
    std::vector<std::pair<std::size_t, int>> ends;
    for(const auto& vi : m_net.visits(v)) {
      const std::size_t w = m_working_of_net[vi.curve];
      const auto& c = m_net.curve(vi.curve);
      if(vi.curve == skip || c.closed || m_info[w].fixed)
        continue;
      if(vi.position == 0)
        ends.push_back({w, 0});
      if(vi.position + 1 == c.vertices.size())
        ends.push_back({w, 1});
    }
    return ends;
  }

  /// §7.2.3: bad ends to the nearest intersection; flowline–flowline T ends back to
  /// the nearest trim crossing; each only if d_max still holds. Returns moves made.
  std::size_t shorten_ends_toward_trims()
  {
    std::size_t moves = 0;
    for_each_open_end([&](std::size_t w, int side, vertex_descriptor v) {
      if(m_net.trim_passes_through(v))
        return;
      const Path& p = curve(w).vertices;
      const std::size_t n = p.size();
      // nearest trim crossing from this end, inward
      std::size_t cut = npos;
      for(std::size_t k = 1; k + 1 < n; ++k) {
        const std::size_t i = side == 0 ? k : n - 1 - k;
        if(m_net.trim_passes_through(p[i])) {
          cut = i;
          break;
        }
      }
      const bool bad = m_net.network_valence(v) <= 2;
      if(cut == npos && !bad)
        return;
      begin();
      const std::size_t mk = m_open.back();
      if(cut != npos) {
        Path q = side == 0 ? Path(p.begin() + std::ptrdiff_t(cut), p.end())
                           : Path(p.begin(), p.begin() + std::ptrdiff_t(cut) + 1);
        set_path(w, q, false);
      } else {
        shorten_to_intersection(w, side); // a valence 1 / 2 end left over
      }
      if(!fix_bad_ends(mk) || !(max_error_of(affected_regions(mk)) < m_options.d_max)) {
        rollback();
        return;
      }
      const bool changed = m_log.size() > mk;
      commit();
      moves += changed ? 1 : 0;
    });
    return moves;
  }

  /// The last resort for the valence-2 joints that the final shortening and the
  /// fragment clean-up leave: `try_slide_joint()` on each (doc/design_decisions.md,
  /// "Spiral splits slide to a crossing"). Returns the joints moved.
  std::size_t slide_spiral_joints()
  {
    std::size_t moved = 0;
    for_each_open_end([&](std::size_t, int, vertex_descriptor v) {
      const std::vector<std::pair<std::size_t, int>> ends = flowline_ends_at(v);
      if(m_net.network_valence(v) != 2 || ends.size() != 2)
        return;
      begin();
      const bool slid = try_slide_joint(ends[0], ends[1]);
      commit();
      moved += slid ? 1 : 0;
    });
    return moved;
  }

protected:
  /// Calls `visit(w, side, v)` for each end `side` (0 first vertex, 1 last) at
  /// vertex `v` of each open flowline `w` of the network, as of the call
  /// (`flowline_ids()`): the first end, then the last, which is read after
  /// `visit` has edited the first; a flowline that `visit` removed or closed
  /// is left. The final shortening's walk over the ends (§7.2.3).
  template <class Visit>
  void for_each_open_end(Visit visit)
  {
    for(std::size_t w : flowline_ids())
      for(int side = 0; side < 2; ++side) {
        if(!m_info[w].alive || curve(w).closed)
          break;
        const Path& p = curve(w).vertices;
        visit(w, side, side == 0 ? p.front() : p.back());
      }
  }

  /// Whether halfedge `h` borders a quad: not a border halfedge, and four
  /// `next` steps lead back to it. Serves `straight_on()` (the quad grid's line
  /// through a vertex of four quads; internal/optimizer_extension.h) and
  /// `side_by_side()` (a quad's opposite side).
  bool is_quad(halfedge_descriptor h) const
  {
    return !is_border(h, m_mesh) && next(next(next(next(h, m_mesh), m_mesh), m_mesh), m_mesh) == h &&
           next(h, m_mesh) != h && next(next(h, m_mesh), m_mesh) != h;
  }

  /// §7.1.3 for a freshly added open flowline: each excess end is cut back to
  /// the trim crossing nearest its current end, else kept if it ends on a
  /// curve, else cut to the nearest curve crossing; never into the spanning section.
  bool shorten_refined(std::size_t w)
  {
    Info& info = m_info[w];
    if(info.candidate == npos)
      return false;
    const Path& cv = m_candidates[info.candidate].vertices;
    const std::size_t b = cut_index(w, info.begin, info.keep_first, +1);
    const std::size_t e = cut_index(w, info.end, info.keep_last, -1);
    if(b == info.begin && e == info.end)
      return false;
    if(e <= b)
      return false;
    set_path(w, Path(cv.begin() + std::ptrdiff_t(b), cv.begin() + std::ptrdiff_t(e) + 1), false);
    m_info[w].begin = b;
    m_info[w].end = e;
    return true;
  }

  std::size_t cut_index(std::size_t w, std::size_t from, std::size_t keep, int dir) const
  {
    const Path& cv = m_candidates[m_info[w].candidate].vertices;
    if((dir > 0 && from >= keep) || (dir < 0 && from <= keep))
      return from;
    for(std::size_t i = from;; i = std::size_t(std::ptrdiff_t(i) + dir)) {
      if(trim_at(cv[i], w))
        return i;
      if(i == keep)
        break;
    }
    if(on_other_curve(cv[from], w))
      return from;
    for(std::size_t i = from;; i = std::size_t(std::ptrdiff_t(i) + dir)) {
      if(on_other_curve(cv[i], w))
        return i;
      if(i == keep)
        break;
    }
    return keep;
  }

  bool trim_at(vertex_descriptor v, std::size_t w) const
  {
    for(const auto& vi : m_net.visits(v))
      if(m_working_of_net[vi.curve] != w && m_net.curve(vi.curve).kind == Curve_kind::TRIM)
        return true;
    return false;
  }

  bool on_other_curve(vertex_descriptor v, std::size_t w) const
  {
    for(const auto& vi : m_net.visits(v))
      if(m_working_of_net[vi.curve] != w)
        return true;
    return false;
  }

  /// §7.2.1: after edits since `mk`, shorten every flowline end at a valence 1 or 2
  /// joint back to its nearest network intersection (joining two compatible ends
  /// at a valence-2 joint into one curve instead). False if a bad end remains.
  bool fix_bad_ends(std::size_t mk)
  {
    const std::size_t cap = 4 * (m_info.size() + 4);
    for(std::size_t it = 0; it < cap; ++it) {
      // vertices touched since mk at a valence 1 or 2 joint, in increasing order (the
      // others cannot hold a bad end; filtering first keeps the sort short)
      std::vector<vertex_descriptor> touched;
      auto touch = [&](vertex_descriptor v) {
        const std::size_t val = m_net.network_valence(v);
        if(val == 1 || val == 2)
          touched.push_back(v);
      };
      for(std::size_t i = mk; i < m_log.size(); ++i) {
        for(vertex_descriptor v : m_log[i].curve.vertices)
          touch(v);
        if(m_info[m_log[i].w].alive) {
          const auto& c = curve(m_log[i].w);
          if(!c.closed && !c.vertices.empty()) {
            touch(c.vertices.front());
            touch(c.vertices.back());
          }
        }
      }
      std::sort(touched.begin(), touched.end());
      touched.erase(std::unique(touched.begin(), touched.end()), touched.end());
      bool changed = false, bad = false;
      for(vertex_descriptor v : touched) {
        const std::size_t val = m_net.network_valence(v);
        const std::vector<std::pair<std::size_t, int>> ends = flowline_ends_at(v);
        if(ends.empty())
          continue; // only trims here: not ours to fix
        if(val == 2 && ends.size() == 2 && try_join(ends[0], ends[1])) {
          changed = true;
          break;
        }
        if(val == 1 && try_close_seam(ends[0].first)) {
          changed = true;
          break;
        }
        if(!shorten_to_intersection(ends[0].first, ends[0].second))
          bad = true;
        changed = true;
        break;
      }
      if(!changed)
        return !bad;
    }
    return false;
  }

  /// Cuts end `side` of `w` back to its nearest vertex on another curve (or
  /// removes `w` if it has none). Always changes the network.
  bool shorten_to_intersection(std::size_t w, int side)
  {
    const Path p = curve(w).vertices;
    const std::size_t n = p.size();
    for(std::size_t k = 1; k < n; ++k) {
      const std::size_t i = side == 0 ? k : n - 1 - k;
      if(on_other_curve(p[i], w)) {
        if(k + 1 == n) // the whole curve lies between two intersections? keep >= 1 edge
          break;
        Path q = side == 0 ? Path(p.begin() + std::ptrdiff_t(i), p.end())
                           : Path(p.begin(), p.begin() + std::ptrdiff_t(i) + 1);
        set_path(w, q, false);
        return true;
      }
    }
    erase_curve(w);
    ++m_deleted_by_shortening;
    return true;
  }

  /// Joins two flowline ends meeting at a valence-2 joint when their tangents are compatible.
  bool try_join(std::pair<std::size_t, int> a, std::pair<std::size_t, int> b)
  {
    const double min_cos = std::cos(m_options.composite_min_angle * 3.14159265358979323846 / 180.0);
    if(!(cosine(end_tangent(a.first, a.second), end_tangent(b.first, b.second)) < min_cos))
      return false;
    if(a.first == b.first) { // both ends of one curve: close it
      Path p = curve(a.first).vertices;
      if(p.size() < 4)
        return false;
      p.pop_back();
      set_path(a.first, p, true);
      return true;
    }
    Path pa = curve(a.first).vertices, pb = curve(b.first).vertices;
    if(side_by_side(pa, pb))
      return false; // two turns of a split spiral (§6.2.2): joining them would wind it up again
    if(a.second == 0)
      std::reverse(pa.begin(), pa.end()); // pa now ends at the joint
    if(b.second == 1)
      std::reverse(pb.begin(), pb.end()); // pb now starts at the joint
    pa.insert(pa.end(), pb.begin() + 1, pb.end());
    if(completes_turn(pa))
      return false; // the joined flowline would wind past a full turn (§6.2.2; design_decisions "Joins do not wind spirals up")
    erase_curve(b.first);
    m_info[a.first].candidate = m_info[a.first].candidate; // keeps its own candidate
    set_path(a.first, pa, false);
    return true;
  }

  /*!
    Moves the joint of two open flowline ends `a`, `b` that meet at a valence-2 joint and
    do not join (two turns of a spiral split there, §6.2.2) along the path the two form
    together, to the nearest vertex of it on another network curve where neither part
    runs beside itself nor completes a turn and each keeps `min_flowline_edges` edges.
    The network's edges, hence its regions and their d_c, stay as they are; the two
    ends become ends at a crossing instead of a valence-2 joint, the split point of
    §6.2.2 "which results in the most projectable flowlines" (endiness, §5.2) once the
    network is known (doc/design_decisions.md, "Spiral splits slide to a crossing").
  */
  bool try_slide_joint(std::pair<std::size_t, int> a, std::pair<std::size_t, int> b)
  {
    if(!m_options.slide_spiral_joints || a.first == b.first)
      return false;
    Path pa = curve(a.first).vertices, pb = curve(b.first).vertices;
    if(a.second == 0)
      std::reverse(pa.begin(), pa.end()); // pa now ends at the joint
    if(b.second == 1)
      std::reverse(pb.begin(), pb.end()); // pb now starts at the joint
    Path joined = pa;
    joined.insert(joined.end(), pb.begin() + 1, pb.end());
    const std::size_t n = joined.size(), j0 = pa.size() - 1, min_edges = m_options.min_flowline_edges;
    auto crossed = [&](vertex_descriptor v) {
      for(const auto& vi : m_net.visits(v)) {
        const std::size_t w = m_working_of_net[vi.curve];
        if(w != a.first && w != b.first)
          return true;
      }
      return false;
    };
    auto turn_free = [&](const Path& q) { return !beside_itself(q) && !completes_turn(q); };
    for(std::size_t d = 1; d < n; ++d)
      for(int dir = 0; dir < 2; ++dir) {
        if(dir == 0 ? d > j0 : j0 + d >= n)
          continue;
        const std::size_t i = dir == 0 ? j0 - d : j0 + d;
        if(i < min_edges || i + min_edges >= n || !crossed(joined[i]))
          continue;
        const Path qa(joined.begin(), joined.begin() + std::ptrdiff_t(i) + 1), qb(joined.begin() + std::ptrdiff_t(i), joined.end());
        if(!turn_free(qa) || !turn_free(qb))
          continue;
        set_path(a.first, qa, false);
        set_path(b.first, qb, false);
        return true;
      }
    return false;
  }

  /*!
    Closes open flowline `w` through the mesh edge (b, a) between its ends a and b when
    both ends are dangling and `w` steps across that edge: its first edge and its last
    lie in the two different faces of (b, a), so `w` is one turn of a spiral (§6.2.2)
    that ends one row beside where it began. Shortening both ends (§7.2.1) would open a
    gap in the cycle the turn describes; the closed turn describes it whole, with one
    step of one edge (doc/design_decisions.md, "Spiral turns closed across their seam").
  */
  bool try_close_seam(std::size_t w)
  {
    if(!m_options.close_spiral_seams)
      return false;
    if(curve(w).closed)
      return false;
    const Path p = curve(w).vertices; // a copy: set_path() replaces the curve
    if(p.size() < 8 || p.front() == p.back())
      return false;
    if(m_net.network_valence(p.front()) != 1 || m_net.network_valence(p.back()) != 1)
      return false;
    const auto hb = halfedge(p.back(), p.front(), m_mesh); // b -> a
    if(!hb.second || is_border(hb.first, m_mesh) || is_border(opposite(hb.first, m_mesh), m_mesh))
      return false;
    const halfedge_descriptor h = hb.first, g = opposite(h, m_mesh);
    auto in_face = [&](halfedge_descriptor f, vertex_descriptor v) {
      for(halfedge_descriptor x : halfedges_around_face(f, m_mesh))
        if(target(x, m_mesh) == v)
          return true;
      return false;
    };
    const vertex_descriptor last = p[p.size() - 2], first = p[1];
    // the face of (b, a) on the side of the last edge, and the one on the side of the first
    halfedge_descriptor fl = h, ff = g;
    if(!(in_face(h, last) && in_face(g, first)))
      std::swap(fl, ff);
    if(!(in_face(fl, last) && in_face(ff, first)) || in_face(fl, first) || in_face(ff, last) ||
       !is_quad(fl) || !is_quad(ff))
      return false;
    // The spiral goes on past both ends: the quad beside the last edge holds the edge into a
    // (the previous turn's last edge), the one beside the first edge the edge out of b (the
    // next turn's first); both must be ends of reliable flowlines there, the cuts of §6.2.2.
    if(!cut_at(w, p.front(), side_vertex(fl, p.front(), p.back())) ||
       !cut_at(w, p.back(), side_vertex(ff, p.back(), p.front())))
      return false;
    set_path(w, p, true);
    return true;
  }

  /// The vertex of quad `f` (a face of edge (u, o)) adjacent to u other than o.
  vertex_descriptor side_vertex(halfedge_descriptor f, vertex_descriptor u, vertex_descriptor o) const
  {
    for(halfedge_descriptor x : halfedges_around_face(f, m_mesh))
      if(source(x, m_mesh) == u && target(x, m_mesh) != o)
        return target(x, m_mesh);
      else if(target(x, m_mesh) == u && source(x, m_mesh) != o)
        return source(x, m_mesh);
    return u;
  }

  /// Whether the candidate flowline owning mesh edge (u, x) ends at u and is of the strand
  /// of network flowline `w`'s candidate: a spiral cut at u (§6.2.2).
  bool cut_at(std::size_t w, vertex_descriptor u, vertex_descriptor x) const
  {
    const auto e = halfedge(u, x, m_mesh);
    if(!e.second || m_info[w].candidate == npos)
      return false;
    const std::size_t k = m_edge_candidate[m_ctx.index(edge(e.first, m_mesh))];
    if(k == npos || m_candidates[k].closed || m_candidates[k].strand != m_candidates[m_info[w].candidate].strand)
      return false;
    return m_candidates[k].vertices.front() == u || m_candidates[k].vertices.back() == u;
  }

  /// Whether an edge of path `pa` and one of `pb` are opposite sides of a mesh quad: the two
  /// run side by side (consecutive turns of a spiral, §6.2.2), which a join would wind up.
  bool side_by_side(const Path& pa, const Path& pb) const
  {
    const std::map<std::size_t, std::size_t> eb = edge_positions(pb);
    return opposite_edge_in(pa, eb, [](std::size_t, std::size_t) { return true; });
  }

  /// Whether two edges of path `p` more than two steps apart are opposite sides of a mesh
  /// quad: `p` runs beside itself, a spiral past its full turn (§6.2.2), which the
  /// extraction cuts where the turn completes (doc/design_decisions.md, "Extensions do
  /// not wind spirals up"). Two steps apart is a path around one quad's corner.
  bool beside_itself(const Path& p) const
  {
    const std::map<std::size_t, std::size_t> ep = edge_positions(p);
    return opposite_edge_in(p, ep, [](std::size_t k, std::size_t j) { return (k > j ? k - j : j - k) > 2; });
  }

  /*!
    Whether open path `p` has completed a turn in the sense of the extraction's
    spiral split (§6.2.2; doc/design_decisions.md, "Flowline extraction",
    **Spirals**, and "Joins do not wind spirals up"): a chain of c <=
    `spiral_chain_limit` quad-opposite steps leads from an edge k of `p` to an edge
    j of `p` that `p` runs through in the direction the chain transports, with c <
    |k - j|. A chain step crosses a quad from one side to the opposite one; the
    chains are not restricted to a strand, since the network's flowlines are no
    longer labelled.
  */
  bool completes_turn(const Path& p) const
  {
    // p's halfedges, in p's direction, each with the first position k of p along it: a list, and
    // a table by halfedge (`halfedge_slot()`) for the chains' lookups, emptied again below; a
    // thread's own, as the optimizer's threads shorten ends side by side
    static thread_local std::vector<std::size_t> position;
    std::vector<std::pair<halfedge_descriptor, std::size_t>> along;
    auto at = [&](halfedge_descriptor h) -> std::size_t& {
      const std::size_t s = halfedge_slot(h);
      if(s >= position.size())
        position.resize((std::max)(s + 1, 2 * m_ctx.number_of_edges()), npos);
      return position[s];
    };
    for(std::size_t k = 0; k + 1 < p.size(); ++k) {
      const auto h = halfedge(p[k], p[k + 1], m_mesh);
      if(h.second && at(h.first) == npos) {
        at(h.first) = k;
        along.emplace_back(h.first, k);
      }
    }
    // The chains run from each halfedge h0 of p with the quad to cross on their left only: a
    // chain of c steps from the opposite of p's halfedge x (across the quads on x's right) to
    // the opposite of p's halfedge y is, run backwards, the chain of c steps from y across the
    // quads on y's left to x (each step's quad the same, its sides in turn), and on an
    // orientable mesh neither closes around before the other, so both find the same pairs.
    bool turn = false;
    for(std::size_t a = 0; a < along.size() && !turn; ++a) {
      const auto [h0, k] = along[a];
      halfedge_descriptor g = h0;
      for(std::size_t c = 1; c <= m_options.spiral_chain_limit && is_quad(g); ++c) {
        g = opposite(next(next(g, m_mesh), m_mesh), m_mesh); // the quad's opposite side, same orientation
        const std::size_t j = at(g);
        if(j != npos && c < (j > k ? j - k : k - j)) {
          turn = true;
          break;
        }
        if(g == h0 || opposite(g, m_mesh) == h0)
          break; // the chain closed around
      }
    }
    for(const auto& hk : along)
      at(hk.first) = npos;
    return turn;
  }

  /// An index of halfedge `h` in [0, 2 E): twice its edge's, plus 1 if it runs from the
  /// higher vertex index to the lower (an edge descriptor may hold either halfedge).
  std::size_t halfedge_slot(halfedge_descriptor h) const
  {
    return 2 * m_ctx.index(edge(h, m_mesh)) +
           (m_ctx.index(source(h, m_mesh)) < m_ctx.index(target(h, m_mesh)) ? 0 : 1);
  }

  /// Mesh edge index -> position along `p` of each edge of `p`.
  std::map<std::size_t, std::size_t> edge_positions(const Path& p) const
  {
    std::map<std::size_t, std::size_t> pos;
    for(std::size_t k = 0; k + 1 < p.size(); ++k) {
      const auto h = halfedge(p[k], p[k + 1], m_mesh);
      if(h.second)
        pos.emplace(m_ctx.index(edge(h.first, m_mesh)), k);
    }
    return pos;
  }

  /// Whether edge k of `pa` and the opposite side of one of its quads, an edge at
  /// position j in `pos`, satisfy `accept(k, j)`.
  template <class Accept>
  bool opposite_edge_in(const Path& pa, const std::map<std::size_t, std::size_t>& pos, Accept accept) const
  {
    for(std::size_t k = 0; k + 1 < pa.size(); ++k) {
      const auto hh = halfedge(pa[k], pa[k + 1], m_mesh);
      if(!hh.second)
        continue;
      for(int side = 0; side < 2; ++side) {
        const auto h = side == 0 ? hh.first : opposite(hh.first, m_mesh);
        if(!is_quad(h))
          continue; // a quad's opposite side only
        const auto it = pos.find(m_ctx.index(edge(next(next(h, m_mesh), m_mesh), m_mesh)));
        if(it != pos.end() && accept(k, it->second))
          return true;
      }
    }
    return false;
  }

  std::size_t m_deleted_by_shortening = 0; // flowlines shorten_to_intersection() deleted whole
};

} // namespace internal
} // namespace FlowRep
} // namespace CGAL

#endif // CGAL_FLOWREP_INTERNAL_OPTIMIZER_SHORTENING_H
