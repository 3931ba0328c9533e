// SPDX-License-Identifier: GPL-3.0-or-later
// Copyright (c) 2026 The FlowRep developers.
#ifndef CGAL_FLOWREP_INTERNAL_NETWORK_OPTIMIZER_H
#define CGAL_FLOWREP_INTERNAL_NETWORK_OPTIMIZER_H

/// \file internal/Network_optimizer.h
/// Stages 6–9 of the pipeline (doc/manual.md): the dense descriptive network by
/// refinement and shortening (thesis §7.1), then composite flowlines, greedy
/// simplification, local optimisation, the parallel-pair clean-up and the final
/// shortening (§7.2, Algorithm 2). Not part of the API: `Curve_network_extractor`
/// runs these phases step by step.

#include <CGAL/FlowRep/Curve_network.h>
#include <CGAL/FlowRep/Mesh_context.h>
#include <CGAL/FlowRep/Network_optimizer_options.h>
#include <CGAL/FlowRep/Network_optimizer_traits.h>
#include <CGAL/FlowRep/internal/Optimizer_network_state.h>
#include <CGAL/FlowRep/internal/fragment_cleanup.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <functional>
#include <cstddef>
#include <limits>
#include <map>
#include <queue>
#include <set>
#include <utility>
#include <vector>

namespace CGAL {
namespace FlowRep {
namespace internal {

/*!
  Computes a compact descriptive curve network (thesis Eq. 4.1: minimise
  E_N = Σ_f cost(f) subject to max_c d_c < d_max) from the trim curves and the
  reliable flowlines of a mesh, by the mixed top-down / bottom-up strategy of
  thesis chapter 7 (Algorithm 2):

  1. `initialize()`: the network holds the trim curves; every region gets its d_c (§7.1.1).
  2. `refine()`: for every uncovered region (d_c >= d_max) all candidate
     flowlines that span it are added, shortened (§7.1.2, §7.1.3); when no
     candidate splits a region (a whole torus), the candidates that cross it
     from boundary to boundary or cut a handle are added, coarse to fine
     (`Network_optimizer_options::coarse_to_fine_fallback`,
     doc/design_decisions.md, "Network optimizer"). Repeats until every region is
     covered or nothing can be added.
  3. `simplify()`: composite flowlines (§7.2.2) and a max-priority queue on the
     traits cost; the highest-cost flowline whose removal (plus the shortening of
     the ends it leaves dangling or at valence 2) keeps every region below d_max
     is removed (§7.2.1), until nothing can be removed.
  4. `optimize_locally()`: swap a flowline for its left / right neighbour in the
     same strand when that lowers E_N and keeps the constraint (§7.2.3).
  5. `clean_up_parallel_pairs()`: of two network flowlines closer than 2 h,
     remove the one whose removal raises d_c least, if by less than 20 % (§7.2.3)
     and, by default, every region stays below d_max.
  6. `shorten_final()`: move ends from valence 1 / 2 joints to T-junctions, and
     from flowline–flowline T-junctions to flowline–trim ones, when that keeps
     the constraint (§7.2.3); then remove the open flowlines shorter than
     `Network_optimizer_options::min_flowline_edges` whose removal keeps it.

  `run()` does all six; `Curve_network_extractor` calls them one per
  `Pipeline_stage`, with `Curve_network_options::d_max` and
  `Curve_network_options::optimizer`. Every phase terminates (iteration caps in the options);
  regions that stay at or above d_max are listed in the report with the reason.

  The network is edited through the `Curve_network` given to the constructor;
  the optimizer keeps the candidate flowlines (also the probes of d_c,
  doc/design_decisions.md, "Network model and measures") and its own bookkeeping
  of which curve came from which candidate.

  \tparam PolygonMesh a model of `FaceListGraph`.
  \tparam OptimizerTraits a model of `NetworkOptimizerTraits`;
          default `Descriptive_network_traits`.
  \tparam VertexPointMap, GeomTraits as in `Mesh_context`.
*/
template <class PolygonMesh,
          class OptimizerTraits = Descriptive_network_traits,
          class VertexPointMap = CGAL::Default,
          class GeomTraits = CGAL::Default>
class Network_optimizer
{
  using State = Optimizer_network_state<PolygonMesh, VertexPointMap, GeomTraits>;

public:
  /// \name Types
  /// @{
  using Context = Mesh_context<PolygonMesh, VertexPointMap, GeomTraits>;  ///< mesh data
  using Network = typename State::Network;                                ///< the edited network
  using Traits = OptimizerTraits;                                          ///< cost model
  using vertex_descriptor = typename State::vertex_descriptor; ///< mesh vertex
  using Vertex_path = std::vector<vertex_descriptor>; ///< an edge path as its vertices

  /*!
    What a `NetworkOptimizerTraits` model sees of one network flowline (or of a
    composite flowline): its measures, computed lazily. The concept page lists
    the expressions a model may use; the type itself is not part of the API.
  */
  class Flowline_measures
  {
  public:
    /// p_f, Eq. 5.5, degrees (endiness 0 at ends interior to a composite).
    double projectivity() const { return m_state->projectivity(m_members); }
    /// d_f = 360 − D(f), Eq. 5.6, degrees.
    double dominance() const { return 360.0 - dominance_error(); }
    /// D(f): largest restricted d_c of the regions removing f creates, degrees.
    double dominance_error() const
    {
      if(!m_has_dominance) {
        m_dominance_error = m_state->dominance_error(m_members);
        m_has_dominance = true;
      }
      return m_dominance_error;
    }
    /// Length in mesh units.
    double length() const { return m_state->length(m_members); }
    /// Vertices of the edge path.
    std::size_t number_of_vertices() const { return m_state->number_of_vertices(m_members); }
    /// `true` for a closed loop.
    bool is_closed() const { return m_state->is_closed_chain(m_members); }
    /// `true` for a composite of several network curves.
    bool is_composite() const { return m_members.size() > 1; }
    /// d_max, degrees.
    double d_max() const { return m_state->options().d_max; }

    /// \cond SKIP_IN_MANUAL
    Flowline_measures(State& s, std::vector<std::size_t> members) : m_state(&s), m_members(std::move(members)) {}
    /// \endcond

  private:
    State* m_state;
    std::vector<std::size_t> m_members;
    mutable bool m_has_dominance = false;
    mutable double m_dominance_error = 0;
  };
  /// @}

  /*!
    Prepares the optimizer. `network` must be empty or hold only curves the
    caller wants kept fixed (they are treated like trim curves); it is edited in
    place by the phases. `candidates` are the reliable flowlines (a range of
    objects with members `vertices`, `closed` and `strand`, e.g.
    `Flowline<PolygonMesh>`); they are copied. `d_max` (degrees, Eq. 4.1) is
    `Curve_network_options::d_max`.
    \pre `ctx` and `network` outlive the optimizer.
  */
  template <class FlowlineRange>
  Network_optimizer(const Context& ctx,
                    Network& network,
                    const FlowlineRange& candidates,
                    double d_max,
                    const Network_optimizer_options& options = Network_optimizer_options(),
                    const OptimizerTraits& traits = OptimizerTraits())
      : m_state(ctx, network, d_max, options), m_traits(traits)
  {
    for(const auto& f : candidates)
      m_state.add_candidate(f.vertices, f.closed, int(f.strand));
    m_state.finish_candidates();
  }

  /// The options.
  const Network_optimizer_options& options() const { return m_state.options(); }
  /// d_max, degrees.
  double d_max() const { return m_state.options().d_max; }
  /// The network being optimized.
  const Network& network() const { return m_state.network(); }
  /// What happened so far.
  const Network_optimizer_report& report() const { return m_report; }

  /*!
    §7.1.1: adds the trim curves (a range of objects with members `vertices` and
    `closed`, e.g. `Trim_curve<PolygonMesh>`) and evaluates every region.
  */
  template <class TrimRange>
  void initialize(const TrimRange& trims)
  {
    const auto t0 = clock();
    for(const auto& t : trims)
      m_state.add_trim(Vertex_path(t.vertices.begin(), t.vertices.end()), bool(t.closed));
    end_phase(Pipeline_stage::NETWORK_INIT, t0);
  }

  /// §7.1.2–7.1.3: builds the dense descriptive network. Always terminates.
  void refine()
  {
    const auto t0 = clock();
    const Network_optimizer_options& op = options();
    std::size_t round = 0;
    for(; round < op.max_refinement_rounds; ++round) {
      const std::vector<std::size_t> uncovered = m_state.uncovered_regions();
      if(uncovered.empty())
        break;
      if(m_state.refine_once(uncovered) == 0)
        break; // nothing left to add: those regions stay uncovered (reported)
    }
    m_report.refinement_rounds = round;
    m_report.refinement_complete = m_state.uncovered_regions().empty();
    m_report.dense_flowlines = m_state.number_of_flowlines();
    end_phase(Pipeline_stage::REFINEMENT, t0);
  }

  /// §7.2.1–7.2.2: composites and greedy simplification by a max-priority queue.
  void simplify()
  {
    const auto t0 = clock();
    if(options().simplify)
      run_simplification();
    end_phase(Pipeline_stage::SIMPLIFICATION, t0);
  }

  /*!
    §7.2.2: (re)builds the composite flowlines of the current network (chains of
    open flowlines meeting at shared ends with tangents more than
    `composite_min_angle` apart; their interior ends get endiness 0) and returns
    them as chains of working ids (`state().flowline_ids()`). `simplify()` does
    this itself (and again after every removal); this is for step-by-step use.
    Returns nothing when `use_composites` is off.
  */
  std::vector<std::vector<std::size_t>> build_composites()
  {
    m_state.set_composites_enabled(options().use_composites);
    m_state.build_composites();
    return m_state.composites();
  }

  /// §7.2.3: strand-neighbour swaps while E_N drops.
  void optimize_locally()
  {
    const auto t0 = clock();
    if(options().local_optimization)
      run_local_optimization();
    end_phase(Pipeline_stage::LOCAL_OPTIMIZATION, t0);
  }

  /// §7.2.3: the parallel-pair clean-up.
  void clean_up_parallel_pairs()
  {
    const auto t0 = clock();
    if(options().parallel_pair_cleanup)
      run_parallel_cleanup();
    end_phase(Pipeline_stage::PARALLEL_PAIR_CLEANUP, t0);
  }

  /// §7.2.3: the final shortening pass; then fills the report's region notes.
  void shorten_final()
  {
    const auto t0 = clock();
    if(options().final_shortening)
      m_report.final_shortenings += m_state.shorten_ends_toward_trims();
    if(options().min_flowline_edges > 1) // design_decisions "No fragments"
      m_report.fragment_removals += remove_fragments(m_state, options().min_flowline_edges);
    if(options().final_shortening && options().slide_spiral_joints) // design_decisions "Spiral splits slide to a crossing"
      m_report.final_shortenings += m_state.slide_spiral_joints();
    fill_region_notes();
    end_phase(Pipeline_stage::FINAL_SHORTENING, t0);
  }

  /*!
    The d_max hierarchy (doc/design_decisions.md, "d_max hierarchy"): after
    `shorten_final()`, reaches the network of a larger `coarser_d_max` from the
    current one by removals only: the simplification (§7.2.1–7.2.2), the
    parallel-pair clean-up and the removal of short flowlines run again under the new
    d_max, each removal accepted only if it leaves no end to fix, so that every
    curve left keeps its edge path. No swap, no end moved. The report's counters
    accumulate over the levels.
    \pre `coarser_d_max >= d_max()`
  */
  void coarsen(double coarser_d_max)
  {
    const auto t0 = clock();
    m_state.set_d_max(coarser_d_max);
    m_state.set_removals_keep_paths(true);
    if(options().simplify) {
      run_simplification();
      while(remove_one_group()) // each removes at least two flowlines
        run_simplification();
    }
    if(options().parallel_pair_cleanup)
      run_parallel_cleanup();
    if(options().min_flowline_edges > 1) // the removals of the clean-up only: its extensions move ends
      m_report.fragment_removals += remove_short_flowlines(m_state, options().min_flowline_edges);
    m_state.set_removals_keep_paths(false);
    fill_region_notes();
    end_phase(Pipeline_stage::SIMPLIFICATION, t0);
  }

  /*!
    The d_max hierarchy built top-down (doc/design_decisions.md, "d_max hierarchy"):
    after `shorten_final()`, reaches the network of a smaller `finer_d_max` by
    additions only. Every flowline of the current network is locked (kept like a
    trim: never removed, shortened or moved), then refinement (§7.1), the
    simplification, the local swaps, the parallel-pair clean-up and the final
    shortening (§7.2) run under the new d_max on the flowlines they add. The
    candidates, their affinity and the d_c caches are those of the coarser level.
    `energy()` and the phase statistics count the locked flowlines as flowlines.
    The report's counters accumulate over the levels.
    \pre `finer_d_max <= d_max()`
  */
  void refine_finer(double finer_d_max)
  {
    const std::vector<std::size_t> locked = m_state.lock_flowlines();
    m_locked.insert(m_locked.end(), locked.begin(), locked.end());
    m_state.set_d_max(finer_d_max);
    refine();
    simplify();
    optimize_locally();
    clean_up_parallel_pairs();
    shorten_final();
  }

  /// The d_max hierarchy: opens a transaction that `restore_anchor()` reverts, so that
  /// `coarsen()` can reach the coarser levels from the current network (the anchor
  /// level) and the network comes back to it exactly, with the same curve and region ids.
  void save_anchor()
  {
    m_anchor_d_max = d_max();
    m_state.begin();
  }
  /// Reverts everything since `save_anchor()`, d_max included.
  void restore_anchor()
  {
    m_state.rollback();
    m_state.set_d_max(m_anchor_d_max);
    fill_region_notes();
  }

  /// The largest group `remove_one_group()` removes at once.
  static constexpr std::size_t max_removal_group = 6;

  /// For `coarsen()`: a flowline on which others end cannot go alone without moving
  /// their ends; this tries it together with the flowlines it would leave with an end
  /// to fix (and theirs, up to `max_removal_group` flowlines), highest cost first,
  /// keeping every region below d_max. Returns `true` after one such removal.
  bool remove_one_group()
  {
    const std::vector<std::size_t> ids = m_state.flowline_ids();
    m_state.prefetch_costs(ids, {}, m_state.thread_count());
    std::vector<std::pair<double, std::size_t>> order;
    for(std::size_t w : ids)
      order.emplace_back(cost({w}), w);
    std::sort(order.begin(), order.end(), std::greater<std::pair<double, std::size_t>>());
    for(const auto& cw : order) {
      std::vector<std::size_t> group{cw.second};
      for(std::vector<std::size_t> more = m_state.flowlines_left_with_an_end_to_fix(group);
          !more.empty() && group.size() <= max_removal_group; more = m_state.flowlines_left_with_an_end_to_fix(group))
        group.insert(group.end(), more.begin(), more.end());
      if(group.size() < 2 || group.size() > max_removal_group)
        continue;
      if(m_state.try_remove(group, nullptr)) {
        m_report.removals += group.size();
        return true;
      }
      ++m_report.rejected_removals;
    }
    return false;
  }

  /// Runs all phases (thesis Algorithm 2) and returns the report.
  template <class TrimRange>
  const Network_optimizer_report& run(const TrimRange& trims)
  {
    initialize(trims);
    refine();
    simplify();
    optimize_locally();
    clean_up_parallel_pairs();
    shorten_final();
    return m_report;
  }

  /// E_N = Σ cost(f) over the flowlines of the current network (Eq. 4.1), degrees.
  double energy()
  {
    double e = 0;
    for(std::size_t w : m_state.flowline_ids())
      e += cost({w});
    for(std::size_t w : m_locked) // the d_max hierarchy's locked flowlines (refine_finer())
      e += cost({w});
    return e;
  }

  /// The traits cost of the flowline made of `members` (working ids of the
  /// optimizer's bookkeeping, `state().flowline_ids()`; several for a composite).
  double cost(const std::vector<std::size_t>& members)
  {
    Flowline_measures m(m_state, members);
    return m_traits.cost(m);
  }

  /// d_c of region `r` of the current network, degrees (§5.1,
  /// doc/design_decisions.md, "Network model and measures", with the strip rule
  /// of `Network_optimizer_options::strip_regions_use_fallback`).
  double region_error(std::size_t r) { return m_state.region_error(r); }
  /// Whether the planarity fallback of §5.1 decided `region_error(r)`.
  bool region_used_fallback(std::size_t r) { return m_state.region_used_fallback(r); }

  /// The optimizer's state, for tests and tools (read-only).
  const State& state() const { return m_state; }

private:
  using Clock = std::chrono::steady_clock;
  static Clock::time_point clock() { return Clock::now(); }

  void end_phase(Pipeline_stage p, Clock::time_point t0)
  {
    Optimizer_phase_statistics s;
    s.seconds = std::chrono::duration<double>(clock() - t0).count(); // the diagnostics below are not timed
    s.phase = p;
    s.flowlines = m_state.number_of_flowlines() + m_locked.size(); // locked: refine_finer()
    s.trim_curves = m_state.number_of_trims() - m_locked.size();
    s.regions = m_state.number_of_regions();
    s.max_region_error = m_state.max_region_error();
    s.hit_cap = m_hit_cap;
    if(p == Pipeline_stage::REFINEMENT) // refine() reports its cap through the report fields
      s.hit_cap = !m_report.refinement_complete && m_report.refinement_rounds >= options().max_refinement_rounds;
    m_hit_cap = false;
    if(options().compute_energy)
      s.energy = energy();
    m_report.phases.push_back(s); // Curve_network_extractor hands it to Curve_network_options::progress
  }

  // ------------------------------------------------------------ §7.2.1–7.2.2
  struct Item
  {
    std::vector<std::size_t> members; // working-curve ids (one, or a composite chain)
    double cost = 0;
    bool stale = true;
    bool queued = false;
    bool dead = false;
  };

  /// The simplification's max-priority queue (§7.2.1) and the items it ranks.
  struct Simplification_queue
  {
    std::vector<Item> items;
    std::map<std::vector<std::size_t>, std::size_t> item_of; // sorted members -> index in `items`
    std::priority_queue<std::pair<double, std::size_t>> queue; // (cost, item): max cost first
  };

  /// The index of the item of `members` in `q.items`, made if new.
  std::size_t ensure_item(Simplification_queue& q, std::vector<std::size_t> members)
  {
    std::vector<std::size_t> key = members;
    std::sort(key.begin(), key.end());
    auto it = q.item_of.find(key);
    if(it != q.item_of.end())
      return it->second;
    Item item;
    item.members = std::move(members);
    q.items.push_back(item);
    q.item_of.emplace(key, q.items.size() - 1);
    return q.items.size() - 1;
  }

  /// Queues item `i` (re-evaluating its cost if stale), unless it is dead or already queued.
  void push_item(Simplification_queue& q, std::size_t i)
  {
    Item& it = q.items[i];
    if(it.dead || it.queued)
      return;
    if(it.stale) {
      it.cost = cost(it.members);
      it.stale = false;
    }
    it.queued = true;
    q.queue.push(std::make_pair(it.cost, i));
  }

  /// After a removal (or at the start): kills the items with a removed member,
  /// rebuilds the composites (§7.2.2), makes the items of the new flowlines and
  /// composites, kills the composites that no longer exist; returns the new
  /// items (rejected ones come back through stale marking, not here).
  std::vector<std::size_t> refresh_items(Simplification_queue& q)
  {
    for(Item& it : q.items)
      if(!it.dead)
        for(std::size_t w : it.members)
          if(!m_state.is_alive_flowline(w)) {
            it.dead = true;
            break;
          }
    m_state.build_composites();
    std::vector<std::size_t> fresh;
    const std::size_t before = q.items.size();
    for(std::size_t w : m_state.flowline_ids())
      ensure_item(q, {w});
    if(options().use_composites)
      for(const std::vector<std::size_t>& chain : m_state.composites())
        ensure_item(q, chain);
    for(std::size_t j = before; j < q.items.size(); ++j)
      fresh.push_back(j);
    std::set<std::vector<std::size_t>> current;
    for(const std::vector<std::size_t>& chain : m_state.composites()) {
      std::vector<std::size_t> k = chain;
      std::sort(k.begin(), k.end());
      current.insert(k);
    }
    for(auto& kv : q.item_of)
      if(kv.first.size() > 1 && !current.count(kv.first))
        q.items[kv.second].dead = true;
    return fresh;
  }

  /// Computes ahead, several at a time (`Network_optimizer_options::threads`),
  /// the costs that pushing the single-flowline items `item_ids` will ask for.
  void prefetch_items(const Simplification_queue& q, const std::vector<std::size_t>& item_ids)
  {
    std::vector<std::size_t> ws;
    for(std::size_t j : item_ids)
      if(!q.items[j].dead && q.items[j].stale && !q.items[j].queued && q.items[j].members.size() == 1)
        ws.push_back(q.items[j].members[0]);
    m_state.prefetch_costs(ws, {}, m_state.thread_count());
  }

  void run_simplification()
  {
    Simplification_queue q;
    std::vector<Item>& items = q.items;
    auto& queue = q.queue;
    if(options().use_composites)
      m_state.set_composites_enabled(true);
    const std::vector<std::size_t> initial = refresh_items(q);
    prefetch_items(q, initial);
    for(std::size_t i : initial)
      push_item(q, i);
    m_report.composites = m_state.composites().size();

    const std::size_t max_pops =
        (items.size() + 1) * (std::max<std::size_t>)(1, options().max_queue_pops_per_flowline);
    std::size_t pops = 0;
    while(!queue.empty() && pops < max_pops) {
      ++pops;
      const std::size_t i = queue.top().second;
      queue.pop();
      Item& it = items[i];
      it.queued = false;
      if(it.dead)
        continue;
      if(it.stale) { // lazy update: re-evaluate and put back
        push_item(q, i);
        continue;
      }
      // §7.2.1: remove if every region stays below d_max (and the traits agree)
      Flowline_measures m(m_state, it.members);
      if(!traits_allow_removal(m_traits, m)) {
        ++m_report.rejected_removals;
        continue;
      }
      std::vector<std::size_t> neighbours;
      if(!m_state.try_remove(it.members, &neighbours)) {
        ++m_report.rejected_removals;
        continue;
      }
      ++m_report.removals;
      it.dead = true;
      const std::vector<std::size_t> fresh = refresh_items(q);
      // neighbours' costs (and merged regions' d_c, cached by content) change
      std::set<std::size_t> touched(neighbours.begin(), neighbours.end());
      std::vector<std::size_t> to_push;
      for(std::size_t j = 0; j < items.size(); ++j) {
        Item& o = items[j];
        if(o.dead)
          continue;
        bool hit = false;
        for(std::size_t w : o.members)
          hit = hit || touched.count(w) != 0;
        if(hit) {
          o.stale = true;
          if(!o.queued)
            to_push.push_back(j);
        }
      }
      to_push.insert(to_push.end(), fresh.begin(), fresh.end());
      prefetch_items(q, to_push);
      for(std::size_t j : to_push)
        push_item(q, j);
    }
    m_hit_cap = !queue.empty(); // stopped by max_pops, not by an empty queue
  }

  // ------------------------------------------------------------ §7.2.3 swaps
  /// The cost of every flowline of the current network, by working id (computed
  /// ahead on the state's threads): what `run_local_optimization()` starts from.
  std::map<std::size_t, double> costs_of_all_flowlines()
  {
    const std::vector<std::size_t> ids = m_state.flowline_ids();
    m_state.prefetch_costs(ids, {}, m_state.thread_count());
    std::map<std::size_t, double> costs;
    for(std::size_t w : ids)
      costs.emplace(w, cost({w}));
    return costs;
  }

  // Eq. 4.1: a swap is kept when E_N = Σ_f cost(f) of the whole network drops. Only
  // flowlines bounding a region the swap touches (or edited by it) can change cost
  // (p_f depends on the curve and its ends, d_f on the two regions beside it), so
  // E_N(after) − E_N(before) is the sum over that set S, evaluated in both networks.
  // `committed` holds the cost of every flowline of the committed network, so the
  // "before" side needs no rollback, and an accepted swap is committed as it stands
  // (its "after" costs become the committed ones of S).
  void run_local_optimization()
  {
    const double tol = options().energy_tolerance;
    const std::size_t max_passes = options().max_local_optimization_passes;
    std::map<std::size_t, double> committed;
    if(max_passes > 0)
      committed = costs_of_all_flowlines();
    std::size_t pass = 0, swaps = 0;
    for(; pass < max_passes; ++pass) {
      swaps = 0;
      for(std::size_t w : m_state.flowline_ids()) {
        if(!m_state.is_alive_flowline(w))
          continue;
        for(std::size_t cand : m_state.strand_neighbours(w)) {
          if(!m_state.is_alive_flowline(w))
            break;
          std::size_t added = 0;
          if(!m_state.begin_swap(w, cand, &added))
            continue; // the swapped network violates d_max or leaves bad ends
          const std::vector<std::size_t> affected = m_state.flowlines_affected_by_open_edits();
          m_state.prefetch_costs(affected, {}, m_state.thread_count());
          std::vector<std::pair<std::size_t, double>> after_costs;
          double after = 0, before = 0;
          for(std::size_t a : affected)
            if(m_state.is_alive_flowline(a)) {
              after_costs.emplace_back(a, cost({a}));
              after += after_costs.back().second;
            }
          for(std::size_t a : affected) { // the members of S alive before the swap
            const auto it = committed.find(a);
            if(it != committed.end())
              before += it->second;
          }
          if(!(after < before - tol)) {
            m_state.rollback();
            continue;
          }
          for(std::size_t a : affected)
            committed.erase(a);
          committed.insert(after_costs.begin(), after_costs.end());
          m_state.commit();
          ++swaps;
          w = added;
        }
      }
      m_report.swaps += swaps;
      if(swaps == 0)
        break;
    }
    // the last allowed pass still swapped: E_N might have dropped further
    m_hit_cap = pass == max_passes && (max_passes == 0 || swaps > 0);
  }

  // ------------------------------------------------------------ §7.2.3 pairs
  void run_parallel_cleanup()
  {
    const double tol = options().parallel_pair_tolerance;
    const std::size_t max_rounds =
        options().max_parallel_cleanup_rounds_per_flowline * (m_state.number_of_flowlines() + 1);
    bool changed = true;
    std::size_t round = 0;
    for(; changed && round < max_rounds; ++round) {
      changed = false;
      std::size_t kept = 0;
      for(const auto& pr : m_state.parallel_pairs()) {
        if(!m_state.is_alive_flowline(pr.first) || !m_state.is_alive_flowline(pr.second))
          continue;
        // pick the one whose removal increases the error least
        double best_increase = std::numeric_limits<double>::infinity();
        std::size_t best = pr.first;
        for(std::size_t w : {pr.first, pr.second}) {
          double before = 0, after = 0;
          if(!m_state.evaluate_removal(w, &before, &after))
            continue; // leaves an end that shortening cannot fix
          const double inc = before > 0 ? (after - before) / before : (after > 0 ? 1e9 : 0);
          if(inc < best_increase) {
            best_increase = inc;
            best = w;
          }
        }
        if(best_increase < tol) {
          std::vector<std::size_t> faces;
          if(m_state.remove_relaxed(best, options().parallel_pair_keeps_d_max ? 1.0 : 1.0 + tol, &faces)) {
            ++m_report.parallel_removals;
            m_report.parallel_cleanup_faces.insert(m_report.parallel_cleanup_faces.end(), faces.begin(),
                                                   faces.end());
            changed = true;
            break;
          }
        }
        ++kept;
      }
      if(!changed)
        m_report.parallel_pairs_kept = kept;
    }
    // the last allowed round still removed a flowline: more pairs may be left
    m_hit_cap = changed && round == max_rounds;
  }

  void fill_region_notes()
  {
    m_report.regions_above_threshold.clear();
    std::set<std::size_t> parallel_regions;
    for(std::size_t f : m_report.parallel_cleanup_faces)
      parallel_regions.insert(m_state.region_of_face_index(f));
    for(const auto& note : m_state.regions_above(d_max())) {
      Optimizer_region_note n = note;
      n.reason = parallel_regions.count(m_state.region_of_face_index(n.representative_face))
                     ? "parallel-pair clean-up"
                     : "no flowline left to add";
      m_report.regions_above_threshold.push_back(n);
    }
  }

  State m_state;
  OptimizerTraits m_traits;
  Network_optimizer_report m_report;
  std::vector<std::size_t> m_locked; // working ids of the flowlines refine_finer() locked
  double m_anchor_d_max = 0;         // save_anchor()
  bool m_hit_cap = false; // the running phase stopped at its iteration cap
};

} // namespace internal
} // namespace FlowRep
} // namespace CGAL

#endif // CGAL_FLOWREP_INTERNAL_NETWORK_OPTIMIZER_H
