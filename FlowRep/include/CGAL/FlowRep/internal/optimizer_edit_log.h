// SPDX-License-Identifier: GPL-3.0-or-later
// Copyright (c) 2026 The FlowRep developers.
#ifndef CGAL_FLOWREP_INTERNAL_OPTIMIZER_EDIT_LOG_H
#define CGAL_FLOWREP_INTERNAL_OPTIMIZER_EDIT_LOG_H

/// \file internal/optimizer_edit_log.h
/// The edit log of the optimizer's network state: curve edits by working id
/// (add, erase, re-path), logged inside nested transactions (`begin()`,
/// `commit()`, `rollback()`) that `Curve_network::undo_to()` reverts exactly.
/// Not part of the API.

#include <CGAL/FlowRep/internal/optimizer_removal_cache.h>

#include <CGAL/assertions.h>
#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/iterator.h>

#include <algorithm>
#include <cstddef>
#include <set>
#include <utility>
#include <vector>

namespace CGAL {
namespace FlowRep {
namespace internal {

template <class PolygonMesh, class VertexPointMap, class GeomTraits>
class Optimizer_edit_log : public Optimizer_removal_cache<PolygonMesh, VertexPointMap, GeomTraits>
{
  using Base = Optimizer_removal_cache<PolygonMesh, VertexPointMap, GeomTraits>;

protected:
  using typename Base::Info;
  using Base::add_path_regions;
  using Base::drop_saved_prepared_removals;
  using Base::m_candidate_curve;
  using Base::m_candidates;
  using Base::m_info;
  using Base::m_net;
  using Base::m_working_of_net;
  using Base::restore_prepared_removals;
  using Base::save_prepared_removals;
  using Base::set_working;

public:
  using typename Base::Candidate;
  using typename Base::Network;
  using typename Base::Path;
  using Base::curve;
  using Base::npos;

  using Base::Base;

  void add_trim(Path vertices, bool closed)
  {
    if(closed && vertices.size() > 1 && vertices.front() == vertices.back())
      vertices.pop_back();
    if(vertices.size() < (closed ? 3u : 2u))
      return;
    Network_curve<PolygonMesh> c;
    c.kind = Curve_kind::TRIM;
    c.vertices = std::move(vertices);
    c.closed = closed;
    Info info;
    info.fixed = true;
    add_curve(c, info);
  }

  // ------------------------------------------------------------ transactions
  std::size_t mark() const { return m_log.size(); }

  /// Reverts the edits logged since `mk`: the network by `Curve_network::undo_to(net_mk)`
  /// (exactly, with the same curve and region ids, no flood fill), the working curves from the log.
  void rollback_to(std::size_t mk, std::size_t net_mk)
  {
    m_net.undo_to(net_mk);
    while(m_log.size() > mk) {
      const Op op = std::move(m_log.back());
      m_log.pop_back();
      Info& info = m_info[op.w];
      switch(op.type) {
      case Op::ADD: // the curve is gone again
        info.alive = false;
        if(info.candidate != npos && m_candidate_curve[info.candidate] == op.w)
          m_candidate_curve[info.candidate] = npos;
        break;
      case Op::REMOVE: // back, with its old network id (unless this transaction added it: gone again)
        CGAL_assertion(m_net.has_curve(info.net)
                           ? m_working_of_net[info.net] == op.w
                           : std::any_of(m_log.begin() + std::ptrdiff_t(mk), m_log.end(),
                                         [&op](const Op& o) { return o.type == Op::ADD && o.w == op.w; }));
        info.alive = true;
        if(info.candidate != npos)
          m_candidate_curve[info.candidate] = op.w;
        break;
      case Op::SET: break;
      }
      info.begin = op.info.begin;
      info.end = op.info.end;
      info.keep_first = op.info.keep_first;
      info.keep_last = op.info.keep_last;
    }
  }

  void commit()
  {
    if(m_open.empty())
      return;
    m_open.pop_back();
    m_net_open.pop_back();
    if(m_open.empty()) {
      m_log.clear();
      m_net.end_undo();
      drop_saved_prepared_removals();
    }
  }
  void rollback()
  {
    if(m_open.empty())
      return;
    const std::size_t mk = m_open.back(), net_mk = m_net_open.back();
    m_open.pop_back();
    m_net_open.pop_back();
    rollback_to(mk, net_mk);
    if(m_open.empty()) {
      m_log.clear();
      m_net.end_undo();
      restore_prepared_removals();
    }
  }
  void begin()
  {
    if(m_open.empty()) // keep prepared_removal()'s cache for a rollback
      save_prepared_removals();
    m_open.push_back(mark());
    m_net_open.push_back(m_net.begin_undo());
  }

  /// Regions touched by the edits since `mk` (faces beside changed edges).
  std::vector<std::size_t> affected_regions(std::size_t mk) const
  {
    std::set<std::size_t> rs;
    for(std::size_t i = mk; i < m_log.size(); ++i) {
      const Op& op = m_log[i];
      add_path_regions(op.curve.vertices, op.curve.closed, rs);
      if(m_info[op.w].alive) {
        const auto& c = m_net.curve(m_info[op.w].net);
        add_path_regions(c.vertices, c.closed, rs);
      }
    }
    rs.erase(Network::null_region);
    return std::vector<std::size_t>(rs.begin(), rs.end());
  }

protected:
  struct Op
  {
    enum Type { ADD, REMOVE, SET } type;
    std::size_t w;
    Network_curve<PolygonMesh> curve; // REMOVE: the removed curve; SET: the old path
    Info info;
  };

  std::size_t add_curve(const Network_curve<PolygonMesh>& c, Info info)
  {
    info.alive = true;
    info.net = m_net.add_curve(c);
    m_info.push_back(info);
    const std::size_t w = m_info.size() - 1;
    set_working(info.net, w);
    if(info.candidate != npos)
      m_candidate_curve[info.candidate] = w;
    log(Op{Op::ADD, w, Network_curve<PolygonMesh>(), info});
    return w;
  }

  void erase_curve(std::size_t w)
  {
    Info& info = m_info[w];
    Network_curve<PolygonMesh> old = m_net.curve(info.net);
    m_net.remove_curve(info.net);
    info.alive = false;
    if(info.candidate != npos && m_candidate_curve[info.candidate] == w)
      m_candidate_curve[info.candidate] = npos;
    log(Op{Op::REMOVE, w, std::move(old), info});
  }

  void set_path(std::size_t w, const Path& p, bool closed)
  {
    Info& info = m_info[w];
    Network_curve<PolygonMesh> old = m_net.curve(info.net);
    const Info old_info = info;
    // keep the candidate range in sync (open curves cut from their candidate)
    if(info.candidate != npos && !closed && !old.closed && !p.empty()) {
      const Path& cv = m_candidates[info.candidate].vertices;
      for(std::size_t i = info.begin; i <= info.end && i < cv.size(); ++i)
        if(cv[i] == p.front() && i + p.size() - 1 <= info.end && cv[i + p.size() - 1] == p.back()) {
          const std::size_t b = i, e = i + p.size() - 1;
          info.begin = b;
          info.end = e;
          break;
        }
    }
    m_net.set_curve_vertices(info.net, p, closed);
    log(Op{Op::SET, w, std::move(old), old_info});
  }

  void log(Op op)
  {
    if(!m_open.empty())
      m_log.push_back(std::move(op));
  }

  /// Adds candidate `c` whole as a flowline, its spanning section [first, last]
  /// protected (§7.1.3); its working id. Shared by refinement and the swap of the
  /// local optimisation (§7.2.3); does not mark `c` tried.
  std::size_t add_candidate_flowline(std::size_t c, std::pair<std::size_t, std::size_t> section)
  {
    const Candidate& cand = m_candidates[c];
    Network_curve<PolygonMesh> nc;
    nc.kind = Curve_kind::FLOWLINE;
    nc.vertices = cand.vertices;
    nc.closed = cand.closed;
    nc.strand = cand.strand < 0 ? std::size_t(-1) : std::size_t(cand.strand);
    Info info;
    info.candidate = c;
    info.begin = 0;
    info.end = cand.vertices.size() - 1;
    info.keep_first = section.first;
    info.keep_last = section.second;
    return add_curve(nc, info);
  }

  std::vector<Op> m_log;
  std::vector<std::size_t> m_open;     // log position of each open transaction
  std::vector<std::size_t> m_net_open; // and its Curve_network::begin_undo() position
};

} // namespace internal
} // namespace FlowRep
} // namespace CGAL

#endif // CGAL_FLOWREP_INTERNAL_OPTIMIZER_EDIT_LOG_H
