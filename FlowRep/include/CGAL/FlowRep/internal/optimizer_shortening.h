// SPDX-License-Identifier: GPL-3.0-or-later
// Copyright (c) 2026 The FlowRep developers.
#ifndef CGAL_FLOWREP_INTERNAL_OPTIMIZER_SHORTENING_H
#define CGAL_FLOWREP_INTERNAL_OPTIMIZER_SHORTENING_H

/// \file internal/optimizer_shortening.h
/// Shortening of flowline ends: the excess ends of a freshly added flowline
/// (§7.1.3), ends left at valence 1 / 2 joints by an edit (§7.2.1), and the
/// final shortening toward trim crossings (§7.2.3). Not part of the API.

#include <CGAL/FlowRep/internal/optimizer_edit_log.h>

#include <CGAL/assertions.h>
#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/iterator.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <set>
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
  using Base::m_info;
  using Base::m_ctx;
  using Base::m_log;
  using Base::m_net;
  using Base::m_open;
  using Base::m_options;
  using Base::m_working_of_net;
  using Base::set_path;

public:
  using typename Base::Path;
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
    for(std::size_t w : flowline_ids())
      for(int side = 0; side < 2; ++side) {
        if(!m_info[w].alive || curve(w).closed)
          break;
        const Path& p = curve(w).vertices;
        const std::size_t n = p.size();
        const vertex_descriptor v = side == 0 ? p.front() : p.back();
        if(m_net.trim_passes_through(v))
          continue;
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
          continue;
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
          continue;
        }
        const bool changed = m_log.size() > mk;
        commit();
        moves += changed ? 1 : 0;
      }
    return moves;
  }

protected:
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
      // vertices touched since mk
      std::set<vertex_descriptor> touched;
      for(std::size_t i = mk; i < m_log.size(); ++i) {
        for(vertex_descriptor v : m_log[i].curve.vertices)
          touched.insert(v);
        if(m_info[m_log[i].w].alive) {
          const auto& c = curve(m_log[i].w);
          if(!c.closed && !c.vertices.empty()) {
            touched.insert(c.vertices.front());
            touched.insert(c.vertices.back());
          }
        }
      }
      bool changed = false, bad = false;
      for(vertex_descriptor v : touched) {
        const std::size_t val = m_net.network_valence(v);
        if(val == 0 || val >= 3)
          continue;
        const std::vector<std::pair<std::size_t, int>> ends = flowline_ends_at(v);
        if(ends.empty())
          continue; // only trims here: not ours to fix
        if(val == 2 && ends.size() == 2 && try_join(ends[0], ends[1])) {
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
    erase_curve(b.first);
    m_info[a.first].candidate = m_info[a.first].candidate; // keeps its own candidate
    set_path(a.first, pa, false);
    return true;
  }

  /// Whether an edge of path `pa` and one of `pb` are opposite sides of a mesh quad: the two
  /// run side by side (consecutive turns of a spiral, §6.2.2), which a join would wind up.
  bool side_by_side(const Path& pa, const Path& pb) const
  {
    const auto& pm = m_ctx.mesh();
    std::set<std::size_t> eb;
    for(std::size_t k = 0; k + 1 < pb.size(); ++k) {
      const auto h = halfedge(pb[k], pb[k + 1], pm);
      if(h.second)
        eb.insert(m_ctx.index(edge(h.first, pm)));
    }
    for(std::size_t k = 0; k + 1 < pa.size(); ++k) {
      const auto hh = halfedge(pa[k], pa[k + 1], pm);
      if(!hh.second)
        continue;
      for(int side = 0; side < 2; ++side) {
        const auto h = side == 0 ? hh.first : opposite(hh.first, pm);
        if(is_border(h, pm) || next(next(next(next(h, pm), pm), pm), pm) != h)
          continue; // a quad's opposite side only
        if(eb.count(m_ctx.index(edge(next(next(h, pm), pm), pm))))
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
