// SPDX-License-Identifier: GPL-3.0-or-later
// Copyright (c) 2026 The FlowRep developers.
//
// FlowRep stage by stage with Curve_network_extractor (compute_curve_network.h):
// runs one stage per call, prints what each stage produced, and checks the
// invariants that hold between stages (thesis Algorithm 2):
//   - after the refinement (§7.1) every region has d_c < d_max;
//   - the simplification (§7.2) only removes flowlines and keeps d_c < d_max;
//   - the later phases keep d_max and end with no more flowlines than the dense network.
// Exits with 1 if an invariant fails, 2 on bad usage or input.
//
// With --figures DIR it also draws one SVG per stage into DIR (the figures of
// the user manual's pipeline section, made at doc build time):
//   stage1_trims.svg      the input mesh's silhouette and its trim curves
//   stage2_flowlines.svg  the reliable flowlines, coloured by strand
//   stage3_dense.svg      the dense network after the refinement
//   stage4_simplified.svg the network after the simplification
//   stage5_final.svg      the final network, regularized (§4.5)
//   stage6_regions.svg    the final network's regions (cycles), each in its colour
//
// Usage: step_by_step_example [MESH] [--figures DIR]    (default MESH: data/vase.obj)
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/FlowRep/IO/read_mesh.h>
#include <CGAL/FlowRep/IO/render_svg.h>
#include <CGAL/FlowRep/compute_curve_network.h>
#include <CGAL/FlowRep/regularize_network.h>

#include <cstdio>
#include <fstream>
#include <iostream>
#include <string>
#include <vector>

namespace FR = CGAL::FlowRep;
using Mesh = CGAL::Surface_mesh<CGAL::Epick::Point_3>;
using Extractor = FR::Curve_network_extractor<Mesh>;
using Network = Extractor::Network;

namespace {

int failures = 0;

// Prints "ok" or "FAILED" for one invariant and counts the failures.
void check(bool ok, const std::string& what)
{
  std::cout << "  check: " << what << (ok ? "  ok\n" : "  FAILED\n");
  failures += ok ? 0 : 1;
}

std::size_t count(const Network& net, FR::Curve_kind kind)
{
  std::size_t n = 0;
  for(std::size_t id : net.curve_ids())
    n += net.curve(id).kind == kind;
  return n;
}

// The state after an optimizer phase: the last entry of the report.
const FR::Optimizer_phase_statistics& last_phase(const Extractor& ex)
{
  return ex.optimizer_report().phases.back();
}

void print_phase(const FR::Optimizer_phase_statistics& s)
{
  std::printf("%-22s %3zu flowlines, %3zu trim curves, %3zu regions, max d_c %6.2f deg  (%.3f s)\n",
              FR::stage_name(s.phase), s.flowlines, s.trim_curves, s.regions, s.max_region_error, s.seconds);
}

// The look of the manual's figures: 480 x 480, the default 3/4 view.
FR::Svg_options figure_style(bool by_strand = false, bool regions = false)
{
  FR::Svg_options svg;
  svg.width = svg.height = 480;
  svg.color_flowlines_by_strand = by_strand;
  svg.fill_regions = regions;
  return svg;
}

// Draws `net` into DIR/name when figures are asked for, and checks that the
// drawing shows curves (and the filled regions when asked for).
template <class Polylines = std::vector<std::vector<Mesh::Point>>>
void figure(const std::string& dir, const std::string& name, const Network& net,
            const FR::Svg_options& svg = figure_style(), const Polylines& polylines = Polylines())
{
  if(dir.empty())
    return;
  const std::string text = FR::render_network_svg(net, svg, polylines);
  check(net.number_of_curves() == 0 || text.find("<path id=\"") != std::string::npos,
        name + " draws the network's curves");
  if(svg.fill_regions)
    check(text.find("<g id=\"regions\"") != std::string::npos && text.find(" Z\"") != std::string::npos,
          name + " fills the regions");
  const std::string path = dir + "/" + name;
  std::ofstream out(path, std::ios::binary);
  out << text;
  out.close();
  check(bool(out), "wrote " + path);
}

} // namespace

int main(int argc, char** argv)
{
  std::string mesh_path = "data/vase.obj", figures;
  for(int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if(a == "--figures" && i + 1 < argc)
      figures = argv[++i];
    else if(!a.empty() && a[0] != '-')
      mesh_path = a;
    else {
      std::cerr << "usage: step_by_step_example [MESH] [--figures DIR]\n";
      return 2;
    }
  }

  Mesh mesh;
  const FR::Mesh_read_result read = FR::read_mesh(mesh_path, mesh);
  if(!read.ok()) { std::cerr << read.message << '\n'; return 2; }

  FR::Curve_network_options options;
  options.d_max = 20; // degrees
  const double d_max = options.d_max;
  Extractor ex(mesh, options); // stage 0: the Mesh_context (normals, mean edge length h)
  std::cout << mesh_path << ": " << num_faces(mesh) << " faces, h = " << ex.context().mean_edge_length()
            << ", d_max " << d_max << " deg\n";

  // Stage 1: trim curves (boundaries, creases, strong ridges).
  const auto& trims = ex.detect_trim_curves();
  std::size_t closed_trims = 0;
  for(const auto& t : trims)
    closed_trims += t.closed;
  std::cout << "trim curves            " << trims.size() << " (" << closed_trims << " closed)\n";
  bool well_formed = true; // a closed curve has one halfedge per vertex, an open one one fewer
  for(const auto& t : trims)
    well_formed = well_formed && t.halfedges.size() + (t.closed ? 0 : 1) == t.vertices.size();
  check(well_formed, "every trim curve is a consistent edge path");

  // Stages 2-5: strands (correlation clustering) and reliable flowlines.
  const auto& fl = ex.extract_flowlines();
  std::cout << "flowlines              " << fl.initial_flowlines.size() << " initial in "
            << fl.statistics.initial_strands << " strands, " << fl.reliable_flowlines.size() << " reliable in "
            << fl.statistics.reliable_strands << " strands\n";
  check(!fl.reliable_flowlines.empty(), "the optimizer has reliable flowlines to choose from");

  // Stages 6-7: the network of the trim curves alone, its regions and their d_c.
  ex.initialize_network();
  print_phase(last_phase(ex));
  check(count(ex.network(), FR::Curve_kind::TRIM) == trims.size() &&
            count(ex.network(), FR::Curve_kind::FLOWLINE) == 0,
        "the initial network holds exactly the trim curves");
  figure(figures, "stage1_trims.svg", ex.network());
  if(!figures.empty()) { // the candidates: trim curves plus every reliable flowline, in a scratch network
    Network candidates(ex.context());
    for(std::size_t id : ex.network().curve_ids())
      candidates.add_curve(ex.network().curve(id));
    for(const auto& f : fl.reliable_flowlines) {
      FR::Network_curve<Mesh> c;
      c.vertices = f.vertices;
      c.closed = f.closed;
      c.strand = f.strand;
      candidates.add_curve(c);
    }
    figure(figures, "stage2_flowlines.svg", candidates, figure_style(true));
  }

  // Stage 8: refinement, the dense descriptive network (§7.1).
  ex.refine();
  const FR::Optimizer_phase_statistics dense = last_phase(ex);
  print_phase(dense);
  check(dense.phase == FR::Pipeline_stage::REFINEMENT && dense.flowlines == ex.optimizer_report().dense_flowlines,
        "the report counts the dense flowlines");
  if(ex.optimizer_report().refinement_complete)
    check(dense.max_region_error < d_max, "after refinement max d_c < d_max");
  figure(figures, "stage3_dense.svg", ex.network());

  // Stage 9a: composites and greedy simplification, largest cost first (§7.2.1-7.2.2).
  ex.simplify();
  const FR::Optimizer_phase_statistics simplified = last_phase(ex);
  print_phase(simplified);
  std::cout << "  " << ex.optimizer_report().composites << " composites, " << ex.optimizer_report().removals
            << " removals, " << ex.optimizer_report().rejected_removals << " rejected (would break d_max)\n";
  check(simplified.flowlines <= dense.flowlines, "simplification: flowlines <= after refinement");
  check(simplified.max_region_error < d_max, "after simplification max d_c < d_max");
  figure(figures, "stage4_simplified.svg", ex.network());

  // Stage 9b-d: local optimisation, parallel-pair clean-up, final shortening (§7.2.3).
  ex.optimize_locally();
  const FR::Optimizer_phase_statistics local = last_phase(ex);
  print_phase(local);
  check(local.max_region_error < d_max, "a swap is kept only if max d_c stays < d_max");
  ex.clean_up_parallel_pairs();
  const FR::Optimizer_phase_statistics cleaned = last_phase(ex);
  print_phase(cleaned);
  check(cleaned.flowlines <= local.flowlines, "the parallel-pair clean-up only removes flowlines");
  ex.shorten_final();
  print_phase(last_phase(ex));
  check(last_phase(ex).flowlines == cleaned.flowlines, "the final shortening moves ends, keeps every flowline");
  check(last_phase(ex).flowlines <= dense.flowlines, "final flowlines <= after refinement");

  // Hand over the result (the same as compute_curve_network() returns).
  const FR::Curve_network_result<Mesh> result = ex.release_result();
  std::printf("final                  %zu curves, %zu regions, max d_c %.2f deg, total %.3f s\n",
              result.network().number_of_curves(), result.network().number_of_regions(), result.max_region_error(),
              result.timings().total);
  check(result.max_region_error() < d_max, "final max d_c < d_max");
  check(result.region_errors().size() == result.network().number_of_regions(), "one d_c per final region");

  // Stage 10: the regularized curve geometry, drawn as the last two figures: the
  // curves, then the regions (cycles) they bound, each filled with its colour.
  if(!figures.empty()) {
    const auto polylines = FR::regularize_network(result.network()).polylines();
    figure(figures, "stage5_final.svg", result.network(), figure_style(), polylines);
    figure(figures, "stage6_regions.svg", result.network(), figure_style(false, true), polylines);
  }

  std::cout << (failures == 0 ? "PASS: every stage invariant holds\n" : "FAIL\n");
  return failures == 0 ? 0 : 1;
}
