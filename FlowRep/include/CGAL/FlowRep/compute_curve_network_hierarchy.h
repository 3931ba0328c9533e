// SPDX-License-Identifier: GPL-3.0-or-later
// Copyright (c) 2026 The FlowRep developers.
#ifndef CGAL_FLOWREP_COMPUTE_CURVE_NETWORK_HIERARCHY_H
#define CGAL_FLOWREP_COMPUTE_CURVE_NETWORK_HIERARCHY_H

/// \file compute_curve_network_hierarchy.h
/// \ingroup PkgFlowRepRef
/// Every density from one run: the nested d_max hierarchy
/// (`compute_curve_network_hierarchy()`, doc/design_decisions.md, "d_max hierarchy").

#include <CGAL/FlowRep/compute_curve_network.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstddef>
#include <memory>
#include <sstream>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace CGAL {
namespace FlowRep {

/// \ingroup PkgFlowRepRef
/// The default levels of the d_max hierarchy, degrees (thesis §9.2, Fig. 9.1: 10°–30°).
inline std::vector<double> default_d_max_levels() { return {10.0, 15.0, 20.0, 30.0}; }

/*!
  \ingroup PkgFlowRepRef
  Checks a list of d_max levels: not empty, every level finite, in (0°, 90°), and
  strictly increasing. Returns the empty string if it is valid, else the reason.
*/
inline std::string check_d_max_levels(const std::vector<double>& levels)
{
  if(levels.empty())
    return "the list of d_max levels is empty";
  for(std::size_t k = 0; k < levels.size(); ++k) {
    const double d = levels[k];
    if(!std::isfinite(d) || !(d > 0.0) || !(d < 90.0))
    {
      std::ostringstream os;
      os << "d_max level " << d << " is not in (0, 90) degrees";
      return os.str();
    }
    if(k > 0 && !(levels[k - 1] < d))
      return "the d_max levels are not strictly increasing";
  }
  return std::string();
}

/*!
  \ingroup PkgFlowRepRef

  The nested networks of several d_max values computed by one run
  (`compute_curve_network_hierarchy()`): level 0 is the network of the finest
  (smallest) d_max. The anchor level (`anchor_level()`) is exactly what
  `compute_curve_network()` gives for its d_max; the finest level is the anchor
  plus added curves, every other level is reached by removals only (the coarser
  ones from the anchor, the ones between the finest and the anchor from the finest).

  Guarantees (doc/design_decisions.md, "d_max hierarchy"):
  - nesting: every curve of level k+1 is a curve of level k with the same id,
    kind and edge path;
  - every region of level k has d_c < `d_max(k)` (Eq. 4.1) unless the optimizer
    reported it (`report(k).regions_above_threshold`, the regions a single run
    would report too);
  - `importance_deg(id)` is the d_max of the coarsest level that keeps curve `id`.

  Owns the `Curve_network_result` of the run (context, trim curves,
  flowlines, the pipeline's timings, the finest level's network) and a copy of the network of every level, all built on the
  same `Mesh_context`. Movable, not copyable; the mesh must outlive it.
*/
template <class PolygonMesh, class VertexPointMap = CGAL::Default, class GeomTraits = CGAL::Default>
class Curve_network_hierarchy
{
public:
  using Result = Curve_network_result<PolygonMesh, VertexPointMap, GeomTraits>; ///< the finest level's result
  using Network = typename Result::Network;                                     ///< one level's network

  /// One level of the hierarchy.
  struct Level
  {
    double d_max = 20.0;                       ///< degrees
    std::unique_ptr<Network> network;          ///< the network of this level
    std::vector<Region_error> region_errors;   ///< every region with its d_c, by region id
    Network_optimizer_report report;           ///< the optimizer's report after this level (counters cumulative)
    double seconds = 0;                        ///< wall-clock time to reach it from the level computed before it (the anchor: the whole pipeline)
  };

  /// An empty hierarchy (no level).
  Curve_network_hierarchy() = default;
  /// Move constructor.
  Curve_network_hierarchy(Curve_network_hierarchy&&) = default;
  /// Move assignment.
  Curve_network_hierarchy& operator=(Curve_network_hierarchy&&) = default;

  /// Number of levels.
  std::size_t number_of_levels() const { return m_levels.size(); }
  /// The level `k` (0 = finest).
  const Level& level(std::size_t k) const { return m_levels.at(k); }
  /// d_max of level `k`, degrees.
  double d_max(std::size_t k) const { return level(k).d_max; }
  /// The d_max of every level, increasing.
  std::vector<double> d_max_levels() const
  {
    std::vector<double> out;
    for(const Level& l : m_levels)
      out.push_back(l.d_max);
    return out;
  }
  /// The network of level `k`.
  const Network& network(std::size_t k) const { return *level(k).network; }
  /// The regions of level `k` with their d_c.
  const std::vector<Region_error>& region_errors(std::size_t k) const { return level(k).region_errors; }
  /// The largest d_c of level `k`, degrees.
  double max_region_error(std::size_t k) const
  {
    double m = 0;
    for(const Region_error& r : region_errors(k))
      m = (std::max)(m, r.error_deg);
    return m;
  }
  /// The optimizer's report after level `k`.
  const Network_optimizer_report& report(std::size_t k) const { return level(k).report; }

  /*!
    The index of the level of d_max `d` (degrees): the level whose d_max is the
    largest one <= `d`, i.e. the nearest level at or below `d`, the sparsest
    network whose regions all have d_c < `d` (17° gives the 15° level of 10,
    15, 20, 30; doc/design_decisions.md, "d_max hierarchy").
    \throws std::out_of_range if `d` is below the finest level's d_max.
  */
  std::size_t level_at(double d) const
  {
    std::size_t k = m_levels.size();
    for(std::size_t i = 0; i < m_levels.size(); ++i)
      if(m_levels[i].d_max <= d)
        k = i;
    if(k == m_levels.size())
      throw std::out_of_range("Curve_network_hierarchy: no level has d_max <= " + std::to_string(d));
    return k;
  }
  /// `network(level_at(d))`: nothing is recomputed.
  const Network& network_at(double d) const { return network(level_at(d)); }

  /// The index of the level whose d_max equals `d` (within 1e-9), or `number_of_levels()` if none.
  std::size_t find_level(double d) const
  {
    for(std::size_t i = 0; i < m_levels.size(); ++i)
      if(std::abs(m_levels[i].d_max - d) <= 1e-9)
        return i;
    return m_levels.size();
  }

  /*!
    The importance of curve `id` of level 0: the d_max of the coarsest level that
    keeps it, degrees (a trim curve is in every level).
    \throws std::out_of_range if `id` is not a curve of level 0.
  */
  double importance_deg(std::size_t id) const
  {
    if(m_levels.empty() || !network(0).has_curve(id))
      throw std::out_of_range("Curve_network_hierarchy: no curve " + std::to_string(id) + " at level 0");
    return m_importance[id];
  }
  /// `importance_deg()` of every curve id of level 0 (0 for ids that are not curves of level 0),
  /// indexed by curve id, e.g. for `Network_json_info::importance_deg`.
  const std::vector<double>& importance_by_curve() const { return m_importance; }

  /// The run's result: context, trims, flowlines, the pipeline's timings, and the finest level's network and regions.
  const Result& finest() const { return m_finest; }
  /// The mesh context every level is built on.
  const typename Result::Context& context() const { return m_finest.context(); }
  /// The index of the anchor level: the one computed by the whole pipeline, exactly the
  /// single run at its d_max (the level of `Curve_network_options::d_max`, else the coarsest).
  std::size_t anchor_level() const { return m_anchor; }
  /// Wall-clock seconds of the whole run (all levels).
  double seconds() const
  {
    double s = 0;
    for(const Level& l : m_levels)
      s += l.seconds;
    return s;
  }

  /// \cond SKIP_IN_MANUAL
  Result m_finest;
  std::vector<Level> m_levels;
  std::vector<double> m_importance;
  std::size_t m_anchor = 0;

  void fill_importance()
  {
    m_importance.clear();
    if(m_levels.empty())
      return;
    const Network& n0 = network(0);
    for(std::size_t id : n0.curve_ids()) {
      if(m_importance.size() <= id)
        m_importance.resize(id + 1, 0.0);
      for(const Level& l : m_levels)
        if(l.network->has_curve(id))
          m_importance[id] = l.d_max;
    }
  }
  /// \endcond
};

/*!
  \ingroup PkgFlowRepRef

  Computes the nested d_max hierarchy of `mesh` in one run (doc/design_decisions.md,
  "d_max hierarchy"): the pipeline of `compute_curve_network()` runs once at the
  anchor level, the level equal to `options.d_max` (the coarsest level if none
  is), which is therefore exactly the single run there. Each coarser level is
  reached from the one before by the simplification's removals (§7.2.1–7.2.2),
  the parallel-pair clean-up and the removal of short flowlines under its d_max,
  each removal accepted only if every other curve keeps its edge path; then the
  network goes back to the anchor. The finest level locks the anchor's network
  and adds to it: refinement (§7.1) and the whole simplification (§7.2) under
  its d_max, on the added flowlines only; the levels between the finest and the
  anchor are reached from the finest by removals of added flowlines, as the
  coarser levels are from the anchor. Candidates and caches are shared by all
  levels.

  \param mesh the input; it must outlive `hierarchy`.
  \param hierarchy receives the levels.
  \param levels the d_max of each level, degrees, strictly increasing, each in (0, 90)
         (default `default_d_max_levels()`: 10, 15, 20, 30).
  \param options the options of every stage; `options.d_max` chooses the anchor level.
  \param np, traits as in `compute_curve_network()`.
  \param curvatures null, or the jet fit of `mesh` for stage 1
         (`Curve_network_extractor::set_principal_curvatures()`).

  \throws std::invalid_argument if `levels` is not valid (`check_d_max_levels()`) or `mesh` has no face.
*/
template <class OptimizerTraits = Descriptive_network_traits,
          class PolygonMesh,
          class VertexPointMap,
          class GeomTraits,
          class NamedParameters = parameters::Default_named_parameters>
void compute_curve_network_hierarchy(const PolygonMesh& mesh,
                                     Curve_network_hierarchy<PolygonMesh, VertexPointMap, GeomTraits>& hierarchy,
                                     const std::vector<double>& levels = default_d_max_levels(),
                                     const Curve_network_options& options = Curve_network_options(),
                                     const NamedParameters& np = parameters::default_values(),
                                     const OptimizerTraits& traits = OptimizerTraits(),
                                     const typename Curve_network_extractor<PolygonMesh, OptimizerTraits, VertexPointMap,
                                                                            GeomTraits>::Curvatures* curvatures = nullptr)
{
  using Hierarchy = Curve_network_hierarchy<PolygonMesh, VertexPointMap, GeomTraits>;
  using Extractor = Curve_network_extractor<PolygonMesh, OptimizerTraits, VertexPointMap, GeomTraits>;
  using Network = typename Hierarchy::Network;
  using VPM = typename Extractor::Vertex_point_map;
  using GT = typename Extractor::Geom_traits;
  using Clock = std::chrono::steady_clock;
  using parameters::choose_parameter;
  using parameters::get_parameter;

  const std::string why = check_d_max_levels(levels);
  if(!why.empty())
    throw std::invalid_argument("compute_curve_network_hierarchy: " + why);
  const VPM vpm = choose_parameter(get_parameter(np, internal_np::vertex_point),
                                   get_const_property_map(CGAL::vertex_point, mesh));
  const GT gt = choose_parameter<GT>(get_parameter(np, internal_np::geom_traits));

  // the anchor level is the single run at its d_max; coarser levels by removals from it,
  // finer ones by additions to it (doc/design_decisions.md, "d_max hierarchy")
  Hierarchy h;
  h.m_levels.resize(levels.size());
  h.m_anchor = levels.size() - 1;
  for(std::size_t k = 0; k < levels.size(); ++k)
    if(std::abs(levels[k] - options.d_max) <= 1e-9)
      h.m_anchor = k;
  Curve_network_options anchor = options;
  anchor.d_max = levels[h.m_anchor];
  auto t0 = Clock::now();
  Extractor ex(mesh, anchor, vpm, gt, traits);
  ex.set_principal_curvatures(curvatures);
  auto record = [&](std::size_t k) {
    typename Hierarchy::Level& l = h.m_levels[k];
    l.d_max = levels[k];
    l.network = std::make_unique<Network>(ex.network());
    l.region_errors = ex.region_errors();
    l.report = ex.optimizer_report();
    const auto t1 = Clock::now();
    l.seconds = std::chrono::duration<double>(t1 - t0).count();
    t0 = t1;
  };
  ex.run();
  record(h.m_anchor);
  if(h.m_anchor + 1 < levels.size()) {
    ex.save_level();
    for(std::size_t k = h.m_anchor + 1; k < levels.size(); ++k) {
      ex.coarsen(levels[k]);
      record(k);
    }
    ex.restore_level();
  }
  if(h.m_anchor > 0) {
    // one refinement, to the finest level; the finer levels between it and the
    // anchor by removals from it, the anchor's flowlines locked
    ex.refine_finer(levels[0]);
    record(0);
    if(h.m_anchor > 1) {
      ex.save_level();
      for(std::size_t k = 1; k < h.m_anchor; ++k) {
        ex.coarsen(levels[k]);
        record(k);
      }
      ex.restore_level();
    }
  }
  h.m_finest = ex.release_result(); // its network is the last state: the finest level
  h.fill_importance();
  hierarchy = std::move(h);
}

} // namespace FlowRep
} // namespace CGAL

#endif // CGAL_FLOWREP_COMPUTE_CURVE_NETWORK_HIERARCHY_H
