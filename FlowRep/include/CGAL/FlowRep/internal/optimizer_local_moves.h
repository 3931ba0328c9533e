// SPDX-License-Identifier: GPL-3.0-or-later
// Copyright (c) 2026 The FlowRep developers.
#ifndef CGAL_FLOWREP_INTERNAL_OPTIMIZER_LOCAL_MOVES_H
#define CGAL_FLOWREP_INTERNAL_OPTIMIZER_LOCAL_MOVES_H

/// \file internal/optimizer_local_moves.h
/// The local moves of §7.2.3: strand neighbours and the swap of a flowline for
/// one of them (local optimisation), and the parallel-pair clean-up.
/// Not part of the API.

#include <CGAL/FlowRep/internal/optimizer_removal.h>

#include <CGAL/assertions.h>
#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/iterator.h>

#include <algorithm>
#include <array>
#include <cstddef>
#include <map>
#include <set>
#include <utility>
#include <vector>

namespace CGAL {
namespace FlowRep {
namespace internal {

template <class PolygonMesh, class VertexPointMap, class GeomTraits>
class Optimizer_local_moves : public Optimizer_removal<PolygonMesh, VertexPointMap, GeomTraits>
{
  using Base = Optimizer_removal<PolygonMesh, VertexPointMap, GeomTraits>;

protected:
  using Base::add_candidate_flowline;
  using Base::curves_bounding;
  using Base::erase_curve;
  using Base::fix_bad_ends;
  using Base::m_candidate_curve;
  using Base::m_candidates;
  using Base::m_ctx;
  using Base::m_deleted_by_shortening;
  using Base::m_edge_candidate;
  using Base::m_h;
  using Base::m_info;
  using Base::m_log;
  using Base::m_mesh;
  using Base::m_net;
  using Base::m_open;
  using Base::m_options;
  using Base::m_working_of_net;
  using Base::regions_beside;
  using Base::representative_face;
  using Base::shorten_refined;
  using Base::squared_distance;

public:
  using typename Base::Candidate;
  using typename Base::Path;
  using typename Base::halfedge_descriptor;
  using typename Base::vertex_descriptor;
  using Base::affected_regions;
  using Base::begin;
  using Base::commit;
  using Base::curve;
  using Base::flowline_ids;
  using Base::mark;
  using Base::max_error_of;
  using Base::max_error_prefetched;
  using Base::npos;
  using Base::rollback;

  using Base::Base;

  /// The immediate left and right neighbours of `w` in its strand (§7.2.3):
  /// candidates across quads from its edges, not in the network.
  std::vector<std::size_t> strand_neighbours(std::size_t w) const
  {
    const auto& c = curve(w);
    std::map<std::size_t, std::size_t> count[2];
    const std::size_t n = c.vertices.size();
    for(std::size_t i = 0; i + 1 < n + (c.closed ? 1 : 0); ++i) {
      const auto hb = halfedge(c.vertices[i], c.vertices[(i + 1) % n], m_mesh);
      if(!hb.second)
        continue;
      const halfedge_descriptor hs[2] = {hb.first, opposite(hb.first, m_mesh)};
      for(int side = 0; side < 2; ++side) {
        const halfedge_descriptor h = hs[side];
        if(is_border(h, m_mesh) || CGAL::halfedges_around_face(h, m_mesh).size() != 4)
          continue;
        const std::size_t o = m_edge_candidate[m_ctx.index(edge(next(next(h, m_mesh), m_mesh), m_mesh))];
        if(o == npos || o == m_info[w].candidate || m_candidate_curve[o] != npos)
          continue;
        if(int(c.strand) != m_candidates[o].strand && c.strand != std::size_t(-1))
          continue;
        ++count[side][o];
      }
    }
    std::vector<std::size_t> out;
    for(int side = 0; side < 2; ++side) {
      std::size_t best = npos, bc = 0;
      for(const auto& kv : count[side])
        if(kv.second > bc) {
          bc = kv.second;
          best = kv.first;
        }
      if(best != npos && std::find(out.begin(), out.end(), best) == out.end())
        out.push_back(best);
    }
    return out;
  }

  /// Opens a transaction replacing `w` by candidate `cand`; true (transaction left
  /// open: commit() or rollback()) if the result keeps d_max and has no bad end.
  bool begin_swap(std::size_t w, std::size_t cand, std::size_t* added)
  {
    begin();
    const std::size_t mk = m_open.back();
    const Candidate& cd = m_candidates[cand];
    // protected section: the part of `cand` beside `w`
    std::set<std::size_t> wv;
    for(vertex_descriptor v : curve(w).vertices)
      wv.insert(m_ctx.index(v));
    std::size_t lo = npos, hi = 0;
    for(std::size_t i = 0; i < cd.vertices.size(); ++i)
      for(halfedge_descriptor h : CGAL::halfedges_around_target(cd.vertices[i], m_mesh))
        if(wv.count(m_ctx.index(source(h, m_mesh)))) {
          lo = (std::min)(lo, i);
          hi = (std::max)(hi, i);
        }
    if(lo == npos || lo == hi || uses_network_edge(cd, w)) {
      rollback();
      return false;
    }
    erase_curve(w);
    const std::size_t nw = add_candidate_flowline(cand, {lo, hi}); // a swap does not mark `cand` tried
    if(!cd.closed)
      for(int pass = 0; pass < 4 && shorten_refined(nw); ++pass) {
      }
    if(!fix_bad_ends(mk) || !m_info[nw].alive || !(max_error_prefetched(affected_regions(mk)) < m_options.d_max)) {
      rollback();
      return false;
    }
    *added = nw;
    return true;
  }

  /// Working ids of the optimizable flowlines whose cost the edits of the open
  /// transaction(s) may change: those bounding a touched region (in the current
  /// network) and those edited (added, removed, re-pathed). A flowline bounding a
  /// touched region before the edits and still alive bounds one after them too
  /// (its faces stay connected to a face beside a changed edge), so the set is
  /// complete for both networks (Eq. 4.1 delta of a swap, §7.2.3).
  std::vector<std::size_t> flowlines_affected_by_open_edits() const
  {
    const std::size_t mk = m_open.empty() ? m_log.size() : m_open.front();
    std::set<std::size_t> ws;
    for(std::size_t w : curves_bounding(affected_regions(mk)))
      if(w < m_info.size() && !m_info[w].fixed)
        ws.insert(w);
    for(std::size_t i = mk; i < m_log.size(); ++i)
      if(!m_info[m_log[i].w].fixed)
        ws.insert(m_log[i].w);
    return std::vector<std::size_t>(ws.begin(), ws.end());
  }

  /// §7.2.3: the pairs of network flowlines closer than `parallel_pair_distance` h: of
  /// the shorter one's vertices, at least half have a nearest vertex of the other at a
  /// distance in (0, d] (a shared vertex, at distance 0, does not count).
  std::vector<std::pair<std::size_t, std::size_t>> parallel_pairs() const
  {
    const double d = m_options.parallel_pair_distance * m_h;
    const double d2 = d * d;
    const std::vector<std::size_t> ids = flowline_ids();
    using Box = std::array<double, 6>; // min x, y, z, max x, y, z
    using Xyz = std::array<double, 3>;
    constexpr std::size_t chunk = 16; // consecutive path vertices per box
    // Each flowline's points, its box, and the boxes of its chunks of `chunk` vertices; widened
    // by d on every side a box is the box of the points within d of it (min (x - d) = min x - d
    // exactly, since rounding is monotonic).
    std::vector<std::vector<Xyz>> pts(ids.size());
    std::vector<Box> tight(ids.size());
    std::vector<std::vector<Box>> chunks(ids.size());
    const auto grow = [](Box& b, const Xyz& p) {
      for(int k = 0; k < 3; ++k) {
        b[k] = (std::min)(b[k], p[k]);
        b[k + 3] = (std::max)(b[k + 3], p[k]);
      }
    };
    const Box empty = {1e300, 1e300, 1e300, -1e300, -1e300, -1e300};
    for(std::size_t a = 0; a < ids.size(); ++a) {
      const Path& path = curve(ids[a]).vertices;
      pts[a].reserve(path.size());
      tight[a] = empty;
      for(std::size_t i = 0; i < path.size(); ++i) {
        const auto p = m_ctx.point(path[i]);
        pts[a].push_back(Xyz{CGAL::to_double(p.x()), CGAL::to_double(p.y()), CGAL::to_double(p.z())});
        if(i % chunk == 0)
          chunks[a].push_back(empty);
        grow(tight[a], pts[a].back());
        grow(chunks[a].back(), pts[a].back());
      }
    }
    // A point farther than d (1 + 1e-9) from a box of points along an axis is farther than d
    // from each of them: that coordinate's difference, rounded, is at least as large
    // (rounding is monotonic), so its rounded square alone exceeds d2. Skipping those
    // points leaves the test below unchanged: the nearest one is in (0, d] or at 0 either way.
    const double far = d * (1 + 1e-9);
    const auto beyond = [&](const Xyz& p, const Box& t) {
      for(int k = 0; k < 3; ++k)
        if(t[k] - p[k] > far || p[k] - t[k + 3] > far)
          return true;
      return false;
    };
    std::vector<std::pair<std::size_t, std::size_t>> out;
    for(std::size_t a = 0; a < ids.size(); ++a)
      for(std::size_t b = a + 1; b < ids.size(); ++b) {
        bool overlap = true;
        for(int k = 0; k < 3; ++k)
          overlap = overlap && tight[a][k] - d <= tight[b][k + 3] + d && tight[b][k] - d <= tight[a][k + 3] + d;
        if(!overlap)
          continue;
        const bool a_shorter = pts[a].size() <= pts[b].size();
        const std::vector<Xyz>& s = a_shorter ? pts[a] : pts[b];
        const std::size_t li = a_shorter ? b : a;
        const std::vector<Xyz>& l = pts[li];
        std::size_t close = 0;
        for(const Xyz& v : s) {
          if(beyond(v, tight[li]))
            continue; // not close
          double best = 1e300;
          for(std::size_t c = 0; c < chunks[li].size() && best > 0; ++c) {
            if(beyond(v, chunks[li][c]))
              continue;
            const std::size_t end = (std::min)(l.size(), (c + 1) * chunk);
            for(std::size_t i = c * chunk; i < end; ++i) {
              const double dx = v[0] - l[i][0], dy = v[1] - l[i][1], dz = v[2] - l[i][2]; // squared_distance()
              best = (std::min)(best, dx * dx + dy * dy + dz * dz);
            }
          }
          close += (best <= d2 && best > 0) ? 1 : 0;
        }
        if(2 * close >= s.size())
          out.emplace_back(ids[a], ids[b]);
      }
    return out;
  }

  /// Error before / after removing `w` (with end fixing), without keeping the
  /// removal. False if the removal leaves an end that shortening cannot fix
  /// (`open_cleanup_removal()`).
  bool evaluate_removal(std::size_t w, double* before, double* after)
  {
    *before = max_error_of(regions_beside(w));
    if(this->keeping_paths_rejects(w)) { // open_cleanup_removal() would fail: same answer without the edit
      *after = 0;
      return false;
    }
    const std::size_t mk = mark();
    const bool ok = open_cleanup_removal(w);
    *after = ok ? max_error_of(affected_regions(mk)) : 0;
    rollback();
    return ok;
  }

  /// Removes `w` if the max error of the touched regions stays below `factor` × before
  /// (or below d_max) and no unfixable end is left.
  bool remove_relaxed(std::size_t w, double factor, std::vector<std::size_t>* faces_out)
  {
    const double before = max_error_of(regions_beside(w));
    if(this->keeping_paths_rejects(w)) // open_cleanup_removal() would fail: same answer without the edit
      return false;
    const std::size_t mk = mark();
    if(!open_cleanup_removal(w)) {
      rollback();
      return false;
    }
    const std::vector<std::size_t> regions = affected_regions(mk);
    const double after = max_error_of(regions);
    // below d_max, or a rise by less than `factor` that stays below factor × d_max
    // (regions already at d_max before, e.g. left uncovered, must not grow further)
    const bool ok = after < m_options.d_max || (after < factor * before && after < factor * m_options.d_max);
    if(!ok) {
      rollback();
      return false;
    }
    for(std::size_t r : regions)
      faces_out->push_back(representative_face(r));
    commit();
    return true;
  }

protected:
  /// §7.2.3 parallel-pair clean-up: opens a transaction removing `w` with end
  /// fixing (commit() or rollback() it). False if that leaves a valence 1 / 2 end
  /// that shortening cannot fix: a bad end left after fixing, an end of a fixed
  /// curve (trim) that the removal turns into a valence 1 / 2 joint, or a flowline
  /// that the fixing would delete whole (no intersection left to shorten it back
  /// to: the clean-up removes one flowline of a pair, never a cascade).
  bool open_cleanup_removal(std::size_t w)
  {
    begin();
    const std::size_t mk = m_open.back();
    std::vector<std::pair<vertex_descriptor, std::size_t>> valence;
    for(vertex_descriptor v : curve(w).vertices)
      valence.push_back({v, m_net.network_valence(v)});
    erase_curve(w);
    const std::size_t deleted = m_deleted_by_shortening;
    if(this->removals_keep_paths() ? !this->leaves_no_end_to_fix(mk)
                                   : (!fix_bad_ends(mk) || m_deleted_by_shortening != deleted))
      return false;
    for(const auto& vv : valence) {
      const std::size_t now = m_net.network_valence(vv.first);
      if(now == 0 || now >= 3 || vv.second <= 2)
        continue;
      for(const auto& vi : m_net.visits(vv.first)) {
        const auto& c = m_net.curve(vi.curve);
        if(m_info[m_working_of_net[vi.curve]].fixed && !c.closed &&
           (vi.position == 0 || vi.position + 1 == c.vertices.size()))
          return false; // a trim end now at a valence 1 / 2 joint
      }
    }
    return true;
  }

  /// `true` if candidate `cd` uses an edge of a network curve other than `w`.
  bool uses_network_edge(const Candidate& cd, std::size_t w) const
  {
    const std::size_t n = cd.vertices.size();
    for(std::size_t i = 0; i + 1 < n + (cd.closed ? 1 : 0); ++i) {
      const auto hb = halfedge(cd.vertices[i], cd.vertices[(i + 1) % n], m_mesh);
      if(!hb.second)
        continue;
      for(std::size_t id : m_net.curves_on_edge(edge(hb.first, m_mesh)))
        if(m_working_of_net[id] != w)
          return true;
    }
    return false;
  }
};

} // namespace internal
} // namespace FlowRep
} // namespace CGAL

#endif // CGAL_FLOWREP_INTERNAL_OPTIMIZER_LOCAL_MOVES_H
