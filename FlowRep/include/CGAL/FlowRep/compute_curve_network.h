// SPDX-License-Identifier: GPL-3.0-or-later
// Copyright (c) 2026 The FlowRep developers.
#ifndef CGAL_FLOWREP_COMPUTE_CURVE_NETWORK_H
#define CGAL_FLOWREP_COMPUTE_CURVE_NETWORK_H

/// \file compute_curve_network.h
/// \ingroup PkgFlowRepRef
/// The one-call API of FlowRep (`compute_curve_network()`, stages 0–9 of
/// the pipeline, doc/manual.md) and the step-by-step `Curve_network_extractor`.

#include <CGAL/FlowRep/Curve_network.h>
#include <CGAL/FlowRep/Mesh_context.h>
#include <CGAL/FlowRep/Network_optimizer_options.h>
#include <CGAL/FlowRep/Network_optimizer_traits.h>
#include <CGAL/FlowRep/Pipeline_stage.h>
#include <CGAL/FlowRep/detect_trim_curves.h>
#include <CGAL/FlowRep/extract_flowlines.h>
#include <CGAL/FlowRep/internal/Network_optimizer.h>

#include <CGAL/Default.h>
#include <CGAL/boost/graph/named_params_helper.h>

#include <algorithm>
#include <chrono>
#include <cstddef>
#include <functional>
#include <memory>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace CGAL {
namespace FlowRep {

/*!
  \ingroup PkgFlowRepRef
  What the progress callback (`Curve_network_options::progress`) receives after
  each stage.
*/
struct Pipeline_progress
{
  Pipeline_stage stage = Pipeline_stage::CONTEXT; ///< the stage that just ended
  std::size_t stage_index = 0;                    ///< 0-based position of the stage
  std::size_t number_of_stages = 9;               ///< stages in a full run
  double seconds = 0;                             ///< wall-clock time of the stage
  /// Network state after the stage: for `NETWORK_INIT` and later, the statistics of
  /// the optimization phase that just ended (`network.phase == stage`, the entry
  /// `Network_optimizer_report::phases` gets); else all zero.
  Optimizer_phase_statistics network;
};

/*!
  \ingroup PkgFlowRepRef
  Per-stage wall-clock times in seconds, in stage order, with the `timings_s`
  keys of doc/json_schema.md (see `stage_name()`).
*/
struct Pipeline_timings
{
  std::vector<std::pair<std::string, double>> stages; ///< (stage name, seconds), in execution order
  double total = 0;                                   ///< sum over the stages, seconds

  /// Seconds spent in the stage called `name` (0 if it did not run).
  double operator[](const std::string& name) const
  {
    for(const auto& s : stages)
      if(s.first == name)
        return s.second;
    return 0;
  }
};

/*!
  \ingroup PkgFlowRepRef
  Options of `compute_curve_network()` and `Curve_network_extractor`: the
  descriptiveness threshold and the options of every stage. Each nested
  struct documents its own thresholds with unit and default.
*/
struct Curve_network_options
{
  /// d_max: every region of the result must have d_c < d_max (thesis Eq. 4.1).
  /// Degrees; default 20 (thesis §9.2: 10–30 useful). The one home of d_max: every
  /// stage that needs it (the network optimization, the measures its traits see)
  /// reads it from here.
  double d_max = 20.0;
  /// Stage 1: trim curves (dihedral 45°, strong ridges, ...; see `Trim_curve_options`).
  Trim_curve_options trim_curves;
  /// Stages 2–5: strands and flowlines (thesis Eq. 6.1–6.3 weights; see `Flowline_extraction_options`).
  Flowline_extraction_options flowlines;
  /// Stages 8–9: refinement, simplification, local optimisation, parallel pairs
  /// (2 h / 20 %), final shortening; see `Network_optimizer_options`.
  Network_optimizer_options optimizer;
  /// Called after each stage (e.g. to print `--verbose` diagnostics), with the
  /// network statistics of each optimization phase from `NETWORK_INIT` on. The one
  /// progress callback of the pipeline. Default: none.
  std::function<void(const Pipeline_progress&)> progress;
};

/*!
  \ingroup PkgFlowRepRef
  One region of the final network with its descriptiveness (the `regions`
  entries of `network.json`, doc/json_schema.md).
*/
struct Region_error
{
  std::size_t region = 0;  ///< region id in the result's `Curve_network`
  std::size_t faces = 0;   ///< number of faces
  double error_deg = 0;    ///< d_c, degrees
  bool used_fallback = false; ///< the planarity fallback of §5.1 decided d_c
};

/*!
  \ingroup PkgFlowRepRef
  The output of the pipeline: owns the `Mesh_context` and the `Curve_network`
  built on it, plus the intermediate results and the diagnostics. Movable,
  not copyable; the mesh it was computed on must outlive it.
*/
template <class PolygonMesh, class VertexPointMap = CGAL::Default, class GeomTraits = CGAL::Default>
class Curve_network_result
{
public:
  using Context = Mesh_context<PolygonMesh, VertexPointMap, GeomTraits>; ///< mesh data
  using Network = Curve_network<PolygonMesh, VertexPointMap, GeomTraits>; ///< the network

  /// An empty result (`has_network()` is `false`).
  Curve_network_result() = default;
  /// Move constructor (the network keeps referring to the moved context).
  Curve_network_result(Curve_network_result&&) = default;
  /// Move assignment.
  Curve_network_result& operator=(Curve_network_result&&) = default;

  /// `true` once a pipeline filled it.
  bool has_network() const { return m_network != nullptr; }
  /// The mesh context (normals, mean edge length h, ...). \pre `has_network()`
  const Context& context() const { return *m_context; }
  /// The final curve network: trim curves and flowlines, regions, junctions. \pre `has_network()`
  const Network& network() const { return *m_network; }
  /// Mutable access, e.g. for a later regularization stage. \pre `has_network()`
  Network& network() { return *m_network; }
  /// The trim curves of stage 1.
  const std::vector<Trim_curve<PolygonMesh>>& trim_curves() const { return m_trims; }
  /// The flowline extraction (initial and reliable flowlines, strands, statistics).
  const Flowline_extraction_result<PolygonMesh>& flowlines() const { return m_flowlines; }
  /// What the optimizer did: per-phase statistics, dense count, regions left above d_max.
  const Network_optimizer_report& optimizer_report() const { return m_report; }
  /// Per-stage times.
  const Pipeline_timings& timings() const { return m_timings; }
  /// Every region of the final network with its d_c, by increasing region id.
  const std::vector<Region_error>& region_errors() const { return m_region_errors; }
  /// The largest d_c over all regions, degrees (0 without regions).
  double max_region_error() const
  {
    double m = 0;
    for(const Region_error& r : m_region_errors)
      m = (std::max)(m, r.error_deg);
    return m;
  }
  /// The d_max the network was computed with, degrees.
  double d_max() const { return m_d_max; }

  /// \cond SKIP_IN_MANUAL
  std::unique_ptr<Context> m_context;
  std::unique_ptr<Network> m_network;
  std::vector<Trim_curve<PolygonMesh>> m_trims;
  Flowline_extraction_result<PolygonMesh> m_flowlines;
  Network_optimizer_report m_report;
  Pipeline_timings m_timings;
  std::vector<Region_error> m_region_errors;
  double m_d_max = 20.0;
  /// \endcond
};

/*!
  \ingroup PkgFlowRepRef

  Step-by-step FlowRep (like `Variational_shape_approximation` next to
  `approximate_triangle_mesh()`): each call runs one stage, running the
  earlier ones first if needed, so that a caller can inspect or replace
  intermediate results (e.g. `set_trim_curves()` before `extract_flowlines()`).

  \code
  Curve_network_extractor<Mesh> ex(mesh, options);
  ex.detect_trim_curves();
  ex.extract_flowlines();
  ex.refine();                       // the dense network
  std::size_t dense = ex.network().number_of_curves();
  ex.run();                          // the rest
  auto result = ex.release_result();
  \endcode

  \tparam PolygonMesh a model of `FaceListGraph` (quads, triangles, n-gons).
  \tparam OptimizerTraits a model of `NetworkOptimizerTraits`; default `Descriptive_network_traits`.
  \tparam VertexPointMap, GeomTraits as in `Mesh_context`.
*/
template <class PolygonMesh,
          class OptimizerTraits = Descriptive_network_traits,
          class VertexPointMap = CGAL::Default,
          class GeomTraits = CGAL::Default>
class Curve_network_extractor
{
public:
  using Result = Curve_network_result<PolygonMesh, VertexPointMap, GeomTraits>; ///< output type
  using Context = typename Result::Context;                                     ///< mesh data
  using Network = typename Result::Network;                                     ///< the network
  using Vertex_point_map = typename Context::Vertex_point_map; ///< positions
  using Geom_traits = typename Context::Geom_traits;            ///< kernel
  /// The jet fit stage 1 reads (`set_principal_curvatures()`).
  using Curvatures = Principal_curvatures<PolygonMesh, Geom_traits>;

  /*!
    Stage 0: computes the `Mesh_context` of `mesh`.
    \throws std::invalid_argument if `mesh` has no face.
  */
  Curve_network_extractor(const PolygonMesh& mesh,
                          const Curve_network_options& options,
                          Vertex_point_map vpm,
                          const Geom_traits& gt = Geom_traits(),
                          const OptimizerTraits& traits = OptimizerTraits())
      : m_options(options), m_traits(traits)
  {
    if(num_faces(mesh) == 0)
      throw std::invalid_argument("compute_curve_network: the mesh has no face");
    m_result.m_d_max = m_options.d_max;
    const auto t0 = Clock::now();
    m_result.m_context = std::make_unique<Context>(mesh, vpm, gt);
    m_result.m_network = std::make_unique<Network>(*m_result.m_context);
    finish(Pipeline_stage::CONTEXT, t0);
  }

  /// Same, with the mesh's internal vertex point map.
  explicit Curve_network_extractor(const PolygonMesh& mesh,
                                   const Curve_network_options& options = Curve_network_options())
      : Curve_network_extractor(mesh, options, get(CGAL::vertex_point, mesh))
  {}

  /// The options in use.
  const Curve_network_options& options() const { return m_options; }
  /// The next stage `run()` would execute.
  Pipeline_stage next_stage() const { return m_next; }
  /// The mesh context.
  const Context& context() const { return *m_result.m_context; }
  /// The network in its current state.
  const Network& network() const { return *m_result.m_network; }
  /// The trim curves (empty before stage 1).
  const std::vector<Trim_curve<PolygonMesh>>& trim_curves() const { return m_result.m_trims; }
  /// The flowline extraction (empty before stage 2).
  const Flowline_extraction_result<PolygonMesh>& flowlines() const { return m_result.m_flowlines; }
  /// The optimizer's report so far.
  const Network_optimizer_report& optimizer_report() const
  {
    return m_optimizer ? m_optimizer->report() : m_result.m_report;
  }
  /// Times of the stages run so far.
  const Pipeline_timings& timings() const { return m_result.m_timings; }

  /*!
    Hands stage 1 the jet fit of the mesh (one entry per vertex), made with
    options equal to `options().trim_curves.curvature` up to `threads`
    (`same_jet_fit()`), e.g. the one `prepare_input()` measured the alignment
    with: the trims are then the same as with their own fit, without fitting
    again. `curvatures` must outlive stage 1; null: stage 1 fits itself.
  */
  void set_principal_curvatures(const Curvatures* curvatures) { m_curvatures = curvatures; }

  /// Stage 1: trim curves.
  const std::vector<Trim_curve<PolygonMesh>>& detect_trim_curves()
  {
    if(m_next <= Pipeline_stage::TRIM_CURVES) {
      const auto t0 = Clock::now();
      m_result.m_trims = m_curvatures != nullptr && m_options.trim_curves.ridges
                             ? CGAL::FlowRep::detect_trim_curves(context(), *m_curvatures, m_options.trim_curves)
                             : CGAL::FlowRep::detect_trim_curves(context(), m_options.trim_curves);
      finish(Pipeline_stage::TRIM_CURVES, t0);
    }
    return m_result.m_trims;
  }

  /// Replaces the trim curves (before `extract_flowlines()`); marks stage 1 done.
  void set_trim_curves(std::vector<Trim_curve<PolygonMesh>> trims)
  {
    if(m_next > Pipeline_stage::TRIM_CURVES)
      throw std::logic_error("Curve_network_extractor: trim curves are already in use");
    m_result.m_trims = std::move(trims);
    m_next = Pipeline_stage::FLOWLINES;
  }

  /// Stages 2–5: strands and reliable flowlines.
  const Flowline_extraction_result<PolygonMesh>& extract_flowlines()
  {
    detect_trim_curves();
    if(m_next <= Pipeline_stage::FLOWLINES) {
      const auto t0 = Clock::now();
      const std::vector<bool> mask = trim_edge_mask(context().mesh(), m_result.m_trims);
      m_result.m_flowlines = CGAL::FlowRep::extract_flowlines(context(), mask, m_options.flowlines);
      finish(Pipeline_stage::FLOWLINES, t0);
    }
    return m_result.m_flowlines;
  }

  /// Stages 6–7: the network of the trim curves and its regions (§7.1.1).
  void initialize_network()
  {
    extract_flowlines();
    if(m_next <= Pipeline_stage::NETWORK_INIT) {
      const auto t0 = Clock::now();
      m_optimizer = std::make_unique<Optimizer>(context(), *m_result.m_network,
                                                m_result.m_flowlines.reliable_flowlines, m_options.d_max,
                                                m_options.optimizer, m_traits);
      m_optimizer->initialize(m_result.m_trims);
      finish(Pipeline_stage::NETWORK_INIT, t0);
    }
  }

  /// Stage 8: the dense descriptive network (§7.1).
  void refine() { step(Pipeline_stage::REFINEMENT, [this] { m_optimizer->refine(); }); }
  /// Stage 9a: composites and greedy simplification (§7.2.1–7.2.2).
  void simplify() { step(Pipeline_stage::SIMPLIFICATION, [this] { m_optimizer->simplify(); }); }
  /// Stage 9b: local optimisation (§7.2.3).
  void optimize_locally() { step(Pipeline_stage::LOCAL_OPTIMIZATION, [this] { m_optimizer->optimize_locally(); }); }
  /// Stage 9c: parallel-pair clean-up (§7.2.3).
  void clean_up_parallel_pairs()
  {
    step(Pipeline_stage::PARALLEL_PAIR_CLEANUP, [this] { m_optimizer->clean_up_parallel_pairs(); });
  }
  /// Stage 9d: final shortening (§7.2.3).
  void shorten_final() { step(Pipeline_stage::FINAL_SHORTENING, [this] { m_optimizer->shorten_final(); }); }

  /// Runs every remaining stage.
  void run() { shorten_final(); }

  /// The d_max hierarchy (compute_curve_network_hierarchy.h): runs every remaining
  /// stage, then coarsens the network to `coarser_d_max` by removals only, every
  /// curve left keeping its edge path. \pre `coarser_d_max >= options().d_max`
  void coarsen(double coarser_d_max)
  {
    run();
    m_optimizer->coarsen(coarser_d_max);
    now_at_level(coarser_d_max);
  }

  /// The d_max hierarchy (compute_curve_network_hierarchy.h): runs every remaining
  /// stage and remembers the network, which `restore_level()` brings back exactly
  /// after `coarsen()`.
  void save_level()
  {
    run();
    m_optimizer->save_anchor();
    m_saved_d_max = m_options.d_max;
  }
  /// Brings back the network of `save_level()`, with its d_max.
  void restore_level()
  {
    m_optimizer->restore_anchor();
    now_at_level(m_saved_d_max);
  }

  /// The d_max hierarchy built top-down (compute_curve_network_hierarchy.h): runs every
  /// remaining stage, then locks the network's flowlines and refines and simplifies
  /// under `finer_d_max` what it adds, every curve of the current network keeping its
  /// edge path. \pre `finer_d_max <= options().d_max`
  void refine_finer(double finer_d_max)
  {
    run();
    m_optimizer->refine_finer(finer_d_max);
    now_at_level(finer_d_max);
  }

  /// Every region of the current network with its d_c, by increasing region id.
  std::vector<Region_error> region_errors()
  {
    initialize_network();
    std::vector<Region_error> out;
    for(std::size_t r : m_result.m_network->region_ids())
      out.push_back(Region_error{r, m_result.m_network->faces_of_region(r).size(), m_optimizer->region_error(r),
                                 m_optimizer->region_used_fallback(r)});
    return out;
  }

  /// Runs every remaining stage and hands the result over (the extractor is spent afterwards).
  Result release_result()
  {
    run();
    m_result.m_report = m_optimizer->report();
    m_result.m_region_errors = region_errors();
    m_optimizer.reset();
    return std::move(m_result);
  }

private:
  using Clock = std::chrono::steady_clock;
  using Optimizer = internal::Network_optimizer<PolygonMesh, OptimizerTraits, VertexPointMap, GeomTraits>; // stages 6–9

  template <class F>
  void step(Pipeline_stage s, F f)
  {
    // run everything before `s` first
    if(m_next < s) {
      initialize_network();
      const Pipeline_stage order[] = {Pipeline_stage::REFINEMENT, Pipeline_stage::SIMPLIFICATION,
                                      Pipeline_stage::LOCAL_OPTIMIZATION, Pipeline_stage::PARALLEL_PAIR_CLEANUP,
                                      Pipeline_stage::FINAL_SHORTENING};
      for(Pipeline_stage p : order) {
        if(p >= s)
          break;
        if(m_next == p)
          run_stage(p);
      }
    }
    if(m_next == s) {
      const auto t0 = Clock::now();
      f();
      finish(s, t0);
    }
  }

  // the d_max hierarchy: the network is now that of level `d_max`
  void now_at_level(double d_max)
  {
    m_options.d_max = d_max;
    m_result.m_d_max = d_max;
    m_result.m_report = m_optimizer->report();
  }

  void run_stage(Pipeline_stage p)
  {
    switch(p) {
    case Pipeline_stage::REFINEMENT: refine(); break;
    case Pipeline_stage::SIMPLIFICATION: simplify(); break;
    case Pipeline_stage::LOCAL_OPTIMIZATION: optimize_locally(); break;
    case Pipeline_stage::PARALLEL_PAIR_CLEANUP: clean_up_parallel_pairs(); break;
    case Pipeline_stage::FINAL_SHORTENING: shorten_final(); break;
    default: break;
    }
  }

  void finish(Pipeline_stage s, Clock::time_point t0)
  {
    const double sec = std::chrono::duration<double>(Clock::now() - t0).count();
    m_result.m_timings.stages.emplace_back(stage_name(s), sec);
    m_result.m_timings.total += sec;
    m_next = static_cast<Pipeline_stage>(static_cast<int>(s) + 1);
    if(m_optimizer)
      m_result.m_report = m_optimizer->report();
    if(m_options.progress) {
      Pipeline_progress p;
      p.stage = s;
      p.stage_index = static_cast<std::size_t>(s);
      p.seconds = sec;
      if(m_optimizer && !m_optimizer->report().phases.empty())
        p.network = m_optimizer->report().phases.back();
      m_options.progress(p);
    }
  }

  Curve_network_options m_options;
  OptimizerTraits m_traits;
  Result m_result;
  std::unique_ptr<Optimizer> m_optimizer;
  Pipeline_stage m_next = Pipeline_stage::CONTEXT;
  const Curvatures* m_curvatures = nullptr; // set_principal_curvatures()
  double m_saved_d_max = 0; // save_level()
};

/*!
  \ingroup PkgFlowRepRef

  Computes the descriptive curve network of `mesh` (stages 0–9 of the pipeline in
  doc/manual.md; thesis chapters 5–7): trim curves, strands and reliable flowlines,
  then the optimized network with every region's d_c below `options.d_max` (regions
  that could not be described are listed in `result.optimizer_report()`).

  It accepts any valid polygon mesh, including one without quads: the
  quad-dominant, manifold, orientable input FlowRep needs is checked by
  `read_mesh()` (`Mesh_read_options::require_quads`, `split_non_manifold`), not
  here. On an all-triangle mesh the result is a network of trim curves and
  edge paths that follow no curvature lines.

  \tparam OptimizerTraits a model of `NetworkOptimizerTraits` (default:
          `Descriptive_network_traits`, cost p_f + d_f); give it explicitly,
          e.g. `compute_curve_network<Projectivity_only_traits>(mesh, result)`.
  \tparam PolygonMesh a model of `FaceListGraph` (e.g. `Surface_mesh`, `Polyhedron_3`).
          Its vertex, halfedge, edge and face index maps must be valid: for a
          `Polyhedron_3`, use `Polyhedron_items_with_id_3` and call
          `CGAL::set_halfedgeds_items_id()` first (the mesh is taken as const).
  \param mesh the input; it must outlive `result`.
  \param result receives the context, the network and the diagnostics; its
         `VertexPointMap` / `GeomTraits` must match those of `np`.
  \param options d_max and the options of every stage.
  \param np optional named parameters:
  \cgalNamedParamsBegin
    \cgalParamNBegin{vertex_point_map}
      \cgalParamDescription{a property map associating points to the vertices of `mesh`}
      \cgalParamDefault{`boost::get(CGAL::vertex_point, mesh)`}
    \cgalParamNEnd
    \cgalParamNBegin{geom_traits}
      \cgalParamDescription{an instance of a geometric traits class (a kernel)}
      \cgalParamDefault{the kernel of the point type}
    \cgalParamNEnd
  \cgalNamedParamsEnd
  \param traits the cost model (default-constructed by default).

  \throws std::invalid_argument if `mesh` has no face.
*/
template <class OptimizerTraits = Descriptive_network_traits,
          class PolygonMesh,
          class VertexPointMap,
          class GeomTraits,
          class NamedParameters = parameters::Default_named_parameters>
void compute_curve_network(const PolygonMesh& mesh,
                           Curve_network_result<PolygonMesh, VertexPointMap, GeomTraits>& result,
                           const Curve_network_options& options = Curve_network_options(),
                           const NamedParameters& np = parameters::default_values(),
                           const OptimizerTraits& traits = OptimizerTraits())
{
  using Extractor = Curve_network_extractor<PolygonMesh, OptimizerTraits, VertexPointMap, GeomTraits>;
  using VPM = typename Extractor::Vertex_point_map;
  using GT = typename Extractor::Geom_traits;
  using parameters::choose_parameter;
  using parameters::get_parameter;
  const VPM vpm = choose_parameter(get_parameter(np, internal_np::vertex_point),
                                   get_const_property_map(CGAL::vertex_point, mesh));
  const GT gt = choose_parameter<GT>(get_parameter(np, internal_np::geom_traits));
  Extractor ex(mesh, options, vpm, gt, traits);
  result = ex.release_result();
}

} // namespace FlowRep
} // namespace CGAL

#endif // CGAL_FLOWREP_COMPUTE_CURVE_NETWORK_H
