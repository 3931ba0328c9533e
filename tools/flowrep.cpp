// SPDX-License-Identifier: GPL-3.0-or-later
// Copyright (c) 2026 The FlowRep developers.
//
// flowrep: the command-line program (doc/manual.md), a thin layer over the API. It reads and
// validates the input mesh, runs the whole pipeline (compute_curve_network: trim curves,
// strands and flowlines, refinement, simplification, local optimisation), regularizes the
// curve geometry, and writes OUTDIR/network.obj, network.json, regions.ply, regions.obj
// (+ regions.mtl), network.svg (plus one SVG per --view) and network.html (unless --no-html);
// with --dmax-levels also network_dmax<L>.json and network_dmax<L>.svg per level.
// A mesh with too few quads or whose edges do not follow the curvature is first remeshed
// (--remesh, prepare_input.h; OUTDIR/remeshed_mesh.obj); under --remesh auto a mesh kept as it
// is whose network leaves a region with d_c >= d_max is remeshed and run again.
//
// Exit codes: 0 ok, 1 bad input (the mesh was rejected: unreadable, invalid, non-manifold,
//             non-orientable, without quads under --remesh never, or with more faces than
//             --max-faces; or its remesh failed),
//             2 bad usage (command line),
//             3 the output could not be written.

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>

#include <CGAL/FlowRep/IO/input_summary_json.h>
#include <CGAL/FlowRep/IO/mesh_summary.h>
#include <CGAL/FlowRep/IO/network_summary_json.h>
#include <CGAL/FlowRep/IO/read_mesh.h>
#include <CGAL/FlowRep/IO/write_flowlines.h>
#include <CGAL/FlowRep/IO/write_network_outputs.h>
#include <CGAL/FlowRep/IO/write_trim_curves_obj.h>
#include <CGAL/FlowRep/Mesh_context.h>
#include <CGAL/FlowRep/Network_summary.h>
#include <CGAL/FlowRep/compute_curve_network.h>
#include <CGAL/FlowRep/compute_curve_network_hierarchy.h>
#include <CGAL/FlowRep/detect_trim_curves.h>
#include <CGAL/FlowRep/evaluate_network.h>
#include <CGAL/FlowRep/prepare_input.h>
#include <CGAL/FlowRep/realign_to_curvature.h>
#include <CGAL/FlowRep/regularize_network.h>
#include <CGAL/FlowRep/version.h>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <map>
#include <string>
#include <thread>
#include <utility>
#include <unordered_map>
#include <vector>

namespace FR = CGAL::FlowRep;
using Mesh = CGAL::Surface_mesh<CGAL::Epick::Point_3>;

namespace {

enum Exit_code { EXIT_OK = 0, EXIT_BAD_INPUT = 1, EXIT_BAD_USAGE = 2, EXIT_OUTPUT_FAILED = 3 };

struct Command_line
{
  std::string input;
  std::string outdir;
  double dmax_deg = 20.0;  // thesis §4.1
  std::string dmax_levels;  // --dmax-levels: the d_max hierarchy's levels, e.g. "10,15,20,30"
  std::size_t max_faces = 500000;  // face budget (doc/reliability.md): refuse bigger meshes
  bool repair_non_manifold = false;
  bool allow_triangles = false;
  std::string remesh = "auto";
  double max_alignment_deg = FR::Input_preparation_options().max_alignment_deg;
  double remesh_edge_length = 0;  // --remesh-edge-length: the remesh's lattice spacing (0: the default)
  std::size_t remesh_faces = 0;   // --remesh-faces: the remesh's face target (0: the default)
  bool quiet = false;
  bool verbose = false;
  bool realign = false;
  bool regularize = true;
  bool dump_trims = false;
  bool dump_flowlines = false;
  bool evaluate = false;
  bool html = true;
  std::size_t html_face_budget = 300000;  // network.html: above it, feature edges instead of the mesh
  unsigned threads = 2;
  std::vector<std::string> views;
};

// The remesh of --remesh auto's second criterion (prepare_input.h, remesh_after_network()),
// started on a thread of its own beside the optimizer of the network of the mesh as it is, once
// that network's refinement has left a region at or above d_max (doc/design_decisions.md,
// "Remeshing beside the first network"). Joined before its owner goes.
struct Remesh_ahead
{
  std::thread worker;
  std::vector<FR::Trim_curve<Mesh>> trims; // stage 1's trims of the mesh as it is, detected here as stage 1 does
  Mesh mesh;                               // the remeshed mesh, if `result.ok()`
  FR::Prepared_curvatures<Mesh> curvatures;
  FR::Input_preparation_result result;
  bool failed = false; // it threw: the remesh is made again after the network, as without it
  ~Remesh_ahead()
  {
    if(worker.joinable())
      worker.join();
  }
};

// Whether the remesher reads the same creases from `a` as from `b` (remesh_trims_of(): the
// halfedges and their source).
bool same_trims(const std::vector<FR::Trim_curve<Mesh>>& a, const std::vector<FR::Trim_curve<Mesh>>& b)
{
  if(a.size() != b.size())
    return false;
  for(std::size_t i = 0; i < a.size(); ++i)
    if(a[i].vertices != b[i].vertices || a[i].halfedges != b[i].halfedges || a[i].closed != b[i].closed ||
       a[i].source != b[i].source)
      return false;
  return true;
}

void print_summary(std::ostream& os, const std::string& path, const FR::Mesh_summary& s, const FR::Mesh_read_result& r,
                   bool verbose)
{
  os << "flowrep " << FR::version_string << ": " << path << "\n";
  os << "  vertices           " << s.vertices << "\n";
  os << "  faces              " << s.faces << "  (by degree:";
  for(const auto& kv : s.faces_by_degree)
    os << " " << kv.first << "-gons " << kv.second;
  os << ")\n";
  os << "  boundary loops     " << s.boundary_loops << "\n";
  os << "  irregular vertices " << s.irregular_vertices << "\n";
  os << "  mean edge length   " << std::setprecision(6) << s.mean_edge_length << "\n";
  if(r.repaired)
    os << "  repaired           yes (vertex ids " << (r.vertex_ids_match_file ? "match" : "do not match")
       << " the file)\n";
  if(verbose)
  {
    os << "  edges              " << s.edges << " (" << s.boundary_edges << " on the boundary)\n";
    os << "  bbox diagonal      " << s.bbox_diagonal << "\n";
    os << "  file               " << r.file_vertices << " vertices, " << r.file_faces << " faces\n";
  }
}

// Parses the --dmax-levels list "10,15,20,30" into `levels` (which holds --dmax):
// sorted, without duplicates. Returns the empty string, or what is wrong.
std::string parse_dmax_levels(const std::string& text, std::vector<double>& levels)
{
  if(text.find_first_not_of(" ,") == std::string::npos)
    return "the list is empty";
  std::size_t begin = 0;
  while(begin <= text.size()) {
    const std::size_t comma = std::min(text.find(',', begin), text.size());
    const std::string item = text.substr(begin, comma - begin);
    char* end = nullptr;
    const double d = std::strtod(item.c_str(), &end);
    if(item.empty() || end != item.c_str() + item.size())
      return "'" + item + "' is not a number";
    levels.push_back(d);
    begin = comma + 1;
  }
  std::sort(levels.begin(), levels.end());
  levels.erase(std::unique(levels.begin(), levels.end()), levels.end());
  return std::string();
}

} // namespace

int main(int argc, char** argv)
{
  const auto start = std::chrono::steady_clock::now();
  Command_line cl;
  CLI::App app{"flowrep: descriptive curve networks on curvature-aligned quad meshes (Gori et al. 2017).\n"
               "Exit codes: 0 ok, 1 bad input, 2 bad usage, 3 output not written.",
               "flowrep"};
  app.set_version_flag("--version", std::string("flowrep ") + FR::version_string);
  app.add_option("INPUT", cl.input, "input polygon mesh (.obj, .off, .ply)")->required();
  app.add_option("-o,--output", cl.outdir, "output directory (default: out/<mesh name>)");
  app.add_option("--dmax", cl.dmax_deg, "maximum cycle error d_max in degrees, in (0, 90] (default 20)")
      ->check(CLI::Validator(
          [](std::string& s) {
            char* end = nullptr;
            const double d = std::strtod(s.c_str(), &end);
            const bool number = !s.empty() && end == s.c_str() + s.size();
            return number && d > 0 && d <= 90 ? std::string() : "must be a number in (0, 90]";
          },
          "DEG in (0, 90]"));
  app.add_option("--dmax-levels", cl.dmax_levels,
                 "compute the nested d_max hierarchy of these levels in one run (degrees, comma-separated, each in "
                 "(0, 90), e.g. 10,15,20,30; --dmax is added if missing) and write network_dmax<L>.json and "
                 "network_dmax<L>.svg per level; "
                 "network.json is the level --dmax")
      ->type_name("DEG,...");
  app.add_option("--max-faces", cl.max_faces,
                 "refuse meshes with more faces than N (exit 1; default 500000: time and memory grow with the "
                 "faces, about 25 s and 1.2 GB at 500K faces and 70 s and 2.3 GB at 1M on a torus)")
      ->check(CLI::Validator(
          [](std::string& s) {
            const bool digits = !s.empty() && s.find_first_not_of("0123456789") == std::string::npos;
            return digits && s.find_first_not_of('0') != std::string::npos ? std::string()
                                                                            : "must be a positive integer";
          },
          ""))
      ->type_name("N");
  app.add_flag("--repair-non-manifold", cl.repair_non_manifold,
               "cut non-manifold edges and vertices, and non-orientable surfaces, apart instead of rejecting the mesh");
  auto* remesh = app.add_option("--remesh", cl.remesh,
                                "remesh the input into a curvature-aligned quad-dominant mesh first: auto (default: "
                                "when fewer than half its faces are quads or its edges are more than --max-alignment "
                                "off the principal directions, or, after the fact, when the network of the mesh as it "
                                "is leaves a region with d_c >= d_max), always, or never")
                     ->check(CLI::IsMember({"auto", "always", "never"}))
                     ->type_name("WHEN");
  app.add_option("--max-alignment", cl.max_alignment_deg,
                 "with --remesh auto: remesh when the edges are more than DEG off the principal directions "
                 "(input.alignment_deg; default 17.5)")
      ->check(CLI::Range(0.0, 45.0))
      ->type_name("DEG");
  auto* remesh_edge = app.add_option("--remesh-edge-length", cl.remesh_edge_length,
                                     "edge length of the remeshed mesh, in the mesh's units (default: the input's "
                                     "mean edge length)")
                          ->check(CLI::PositiveNumber)
                          ->type_name("L");
  auto* remesh_faces = app.add_option("--remesh-faces", cl.remesh_faces,
                                      "about N faces in the remeshed mesh: edge length sqrt(area / N) (default: the "
                                      "input's mean edge length)")
                           ->check(CLI::PositiveNumber)
                           ->excludes(remesh_edge)
                           ->type_name("N");
  app.add_flag("--allow-triangles", cl.allow_triangles,
               "process the mesh as it is, even without any quad (no remesh; FlowRep needs a quad-dominant, "
               "curvature-aligned mesh)")
      ->excludes(remesh)
      ->excludes(remesh_edge)
      ->excludes(remesh_faces);
  auto* quiet = app.add_flag("-q,--quiet", cl.quiet, "print errors only");
  app.add_flag("-v,--verbose", cl.verbose, "print more details (per-stage diagnostics)")->excludes(quiet);
  app.add_flag("--realign", cl.realign, "re-align the mesh to curvature before extraction (thesis §9.4.1)");
  app.add_flag("!--no-regularize", cl.regularize, "keep the raw edge-path geometry (skip §4.5 regularization)");
  app.add_option("--view", cl.views, "extra SVG view AZIMUTH,ELEVATION in degrees (repeatable)")->type_name("AZ,EL");
  app.add_option("--threads", cl.threads, "worker threads for the curvature fits and the optimizer's d_c evaluations; with 2 or more, --remesh auto's "
                 "remesh after the network can start beside it (default 2; results do not depend on it)")
      ->check(CLI::Range(1u, 256u));
  app.add_flag("--dump-trims", cl.dump_trims, "also write trims.obj (the trim curves of stage 1)");
  app.add_flag("--evaluate", cl.evaluate,
               "reconstruct the surface from the network (thesis §8.4) and add the errors to network.json");
  app.add_flag("!--no-html", cl.html, "do not write network.html (the interactive viewer)");
  app.add_option("--html-face-budget", cl.html_face_budget,
                 "network.html draws the mesh's boundary and feature edges instead of the shaded mesh above N faces "
                 "(default 300000)")
      ->type_name("N");
  app.add_flag("--dump-flowlines", cl.dump_flowlines, "also write flowlines.obj (reliable flowlines coloured by strand)");

  try
  {
    app.parse(argc, argv);
  }
  catch(const CLI::Success& e)  // --help, --version
  {
    return app.exit(e);
  }
  catch(const CLI::ParseError& e)
  {
    app.exit(e);
    return EXIT_BAD_USAGE;
  }

  if((cl.remesh_edge_length > 0 || cl.remesh_faces > 0) && cl.remesh == "never") {
    std::cerr << "flowrep: error: --remesh-edge-length and --remesh-faces set the remesh, which --remesh never "
                 "turns off\n";
    return EXIT_BAD_USAGE;
  }
  if(cl.remesh_faces > cl.max_faces) {
    std::cerr << "flowrep: error: --remesh-faces " << cl.remesh_faces << " is above the face budget --max-faces "
              << cl.max_faces << "\n";
    return EXIT_BAD_USAGE;
  }

  std::vector<double> levels{cl.dmax_deg}; // the d_max hierarchy (one level without --dmax-levels)
  if(app.count("--dmax-levels") > 0) {
    std::string why = parse_dmax_levels(cl.dmax_levels, levels);
    if(why.empty())
      why = FR::check_d_max_levels(levels);
    if(!why.empty()) {
      std::cerr << "flowrep: error: --dmax-levels " << cl.dmax_levels << ": " << why
                << " (expected comma-separated degrees in (0, 90), e.g. 10,15,20,30)\n";
      return EXIT_BAD_USAGE;
    }
  }

  Mesh mesh;
  FR::Mesh_read_options read_options;
  read_options.split_non_manifold = cl.repair_non_manifold;
  read_options.require_quads = cl.remesh == "never" && !cl.allow_triangles;
  read_options.max_faces = cl.max_faces;  // checked right after parsing, before anything is built
  FR::Mesh_read_result r = FR::read_mesh(cl.input, mesh, read_options);
  const double read_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  if(r.status == FR::Mesh_read_status::TOO_MANY_FACES)
  {
    // doc/reliability.md, "The face budget": the pipeline's time grows faster than linearly.
    std::cerr << "flowrep: error: out of budget: the mesh has " << r.file_faces << " faces, more than --max-faces "
              << cl.max_faces << "; raise --max-faces to process it anyway (time and memory grow with the faces: "
              << "about 25 s and 1.2 GB at 500K faces, 70 s and 2.3 GB at 1M on a torus)\n";
    return EXIT_BAD_INPUT;
  }
  if(!r.ok())
  {
    std::cerr << "flowrep: error: " << FR::to_string(r.status) << ": " << r.message;
    const bool splittable = r.status == FR::Mesh_read_status::NON_ORIENTABLE ||
                            (r.status == FR::Mesh_read_status::NON_MANIFOLD &&
                             r.non_manifold_edges + r.non_manifold_vertices > 0);
    if(splittable)
      std::cerr << "; --repair-non-manifold cuts the surface apart there instead";
    if(r.status == FR::Mesh_read_status::NO_QUADS)
      std::cerr << "; without --remesh never it is remeshed, --allow-triangles processes it as it is";
    std::cerr << "\n";
    return EXIT_BAD_INPUT;
  }

  const FR::Mesh_context<Mesh> context(mesh);
  const FR::Mesh_summary summary = FR::summarize_mesh(context);
  if(!cl.quiet)
    print_summary(std::cout, cl.input, summary, r, cl.verbose);

  // ------------------------------------------------------------- remesh (prepare_input.h)
  FR::Input_preparation_options prep_options;
  prep_options.remesh = cl.allow_triangles || cl.remesh == "never" ? FR::Remesh_policy::NEVER
                        : cl.remesh == "always"                   ? FR::Remesh_policy::ALWAYS
                                                                  : FR::Remesh_policy::AUTO;
  prep_options.max_alignment_deg = cl.max_alignment_deg;
  prep_options.remeshing.target_edge_length = cl.remesh_edge_length;
  prep_options.remeshing.target_face_count = cl.remesh_faces;
  if(cl.remesh_edge_length > 0) { // about area / L^2 quads: refused above the face budget, before any work
    double area = 0;
    for(auto f : faces(mesh))
      area += CGAL::to_double(context.face_area(f));
    const double estimate = area / (cl.remesh_edge_length * cl.remesh_edge_length);
    if(estimate > double(cl.max_faces)) {
      std::cerr << "flowrep: error: --remesh-edge-length " << cl.remesh_edge_length << " gives about "
                << std::llround(estimate) << " faces for this mesh's area, above the face budget --max-faces "
                << cl.max_faces << "\n";
      return EXIT_BAD_USAGE;
    }
  }
  prep_options.curvature.threads = cl.threads;
  prep_options.remeshing.curvature.threads = cl.threads;
  // stage 1's trim options are the remesher's (the same object), so the trims of stage 1 on the
  // mesh as it is are the remesher's trims of it (remesh_after_network() below)
  FR::Trim_curve_options trim_options;
  trim_options.curvature.threads = cl.threads;
  prep_options.remeshing.trim_curves = trim_options;
  Mesh remeshed;
  // the jet fit of the mesh the pipeline runs on, made for the alignment measure: stage 1 takes
  // it instead of fitting again (run_pipeline() below)
  FR::Prepared_curvatures<Mesh> prep_curvatures;
  FR::Input_preparation_result prep = FR::prepare_input(mesh, remeshed, prep_options, &prep_curvatures);
  if(!prep.ok()) {
    if(prep_options.remesh == FR::Remesh_policy::ALWAYS) {
      std::cerr << "flowrep: error: REMESH_FAILED: " << cl.input << ": " << prep.reason << ", but "
                << prep.message << "\n";
      return EXIT_BAD_INPUT;
    }
    // --remesh auto: the user did not ask for the remesh, so its failure is no reason to
    // refuse the mesh; the pipeline runs on it as it is, and says so (network.json
    // input.remesh_failed; doc/design_decisions.md, "When the input is remeshed").
    if(!cl.quiet)
      std::cerr << "flowrep: warning: REMESH_FAILED: " << cl.input << ": " << prep.reason << ", but "
                << prep.message << "; continuing with the mesh as it is (--remesh always makes this an error)\n";
    prep.remeshed = false;
  }
  if(prep.remeshed) // the missing quads are what the remesh is for
    r.warnings.erase(std::remove_if(r.warnings.begin(), r.warnings.end(),
                                    [](const FR::Mesh_read_warning& w) {
                                      return w.code == FR::Mesh_read_warning_code::NO_QUADS;
                                    }),
                     r.warnings.end());
  if(!cl.quiet)
    for(const FR::Mesh_read_warning& w : r.warnings)
      std::cerr << "flowrep: warning: " << w.message << "\n";
  auto print_remesh = [&](const FR::Input_preparation_result& p) {
    if(p.remeshed)
      std::cout << "remeshed (" << p.reason << "): " << p.remeshing.faces << " faces, " << std::setprecision(3)
                << 100 * p.remeshing.quad_share() << " % quads, " << p.remeshing.irregular_vertices
                << " irregular vertices, alignment " << p.alignment_deg_after << " deg, " << p.hausdorff_percent_diag
                << " % of the diagonal from the input, " << p.seconds << " s\n";
    else if(cl.verbose)
      std::cout << "  not remeshed       " << p.reason << "\n";
  };
  if(!cl.quiet) {
    std::cout << "  alignment          " << std::setprecision(3) << prep.alignment_deg
              << " deg off the principal directions\n";
    print_remesh(prep);
  }

  namespace fs = std::filesystem;
  const fs::path outdir = cl.outdir.empty() ? fs::path("out") / fs::path(cl.input).stem() : fs::path(cl.outdir);
  std::error_code ec;
  fs::create_directories(outdir, ec);
  if(ec)
  {
    std::cerr << "flowrep: error: cannot create " << outdir.string() << ": " << ec.message() << "\n";
    return EXIT_OUTPUT_FAILED;
  }

  std::string repaired_name;
  if(r.repaired)
  {
    // doc/json_schema.md: vertex ids in network.json refer to this mesh, not to the input file.
    repaired_name = "repaired_mesh.obj";
    if(!FR::write_mesh((outdir / repaired_name).string(), mesh))
    {
      std::cerr << "flowrep: error: cannot write " << (outdir / repaired_name).string() << "\n";
      return EXIT_OUTPUT_FAILED;
    }
  }

  // ------------------------------------------------------------- the pipeline
  std::vector<FR::Svg_view> views;
  for(const std::string& text : cl.views) {
    FR::Svg_view v;
    if(!FR::parse_svg_view(text, v)) {
      std::cerr << "flowrep: error: --view " << text << ": expected AZIMUTH,ELEVATION in degrees\n";
      return EXIT_BAD_USAGE;
    }
    views.push_back(v);
  }

  FR::Curve_network_options options;
  options.d_max = cl.dmax_deg;
  options.trim_curves = trim_options;
  options.optimizer.threads = cl.threads;
  options.optimizer.compute_energy = cl.verbose;
  const auto pipeline_start = std::chrono::steady_clock::now();
  // stage 1 takes the jet fit `curvatures` of the mesh instead of fitting it again
  const auto reuses_fit = [&](const FR::Prepared_curvatures<Mesh>& curvatures) {
    return curvatures.has_value() && !cl.realign &&
           FR::same_jet_fit(prep_options.curvature, options.trim_curves.curvature);
  };
  // --remesh auto, second criterion, ahead (Remesh_ahead): with a second thread to spare, one
  // level, no re-alignment (that moves the mesh) and the mesh kept as it is by prepare_input()
  Remesh_ahead ahead;
  bool may_remesh_ahead = cl.threads >= 2 && !cl.realign && levels.size() == 1 &&
                          prep_options.remesh == FR::Remesh_policy::AUTO && prep_options.remesh_when_network_fails &&
                          !prep.remeshed && prep.ok();
  const auto start_remesh_ahead = [&]() {
    may_remesh_ahead = false;
    if(cl.verbose)
      std::cerr << "flowrep: the refinement left a region at or above d_max: remeshing beside the optimizer\n";
    ahead.worker = std::thread([&]() {
      try {
        const FR::Mesh_context<Mesh> ctx(mesh); // stage 1's trims (Curve_network_extractor::detect_trim_curves())
        ahead.trims = reuses_fit(prep_curvatures) && options.trim_curves.ridges
                          ? FR::detect_trim_curves(ctx, *prep_curvatures, options.trim_curves)
                          : FR::detect_trim_curves(ctx, options.trim_curves);
        FR::Remeshing_precomputed<Mesh> known;
        known.trim_curves = &ahead.trims;
        // any nonzero count: the remesh does not depend on it (set_regions_above_dmax_before())
        ahead.result = FR::remesh_after_network(mesh, ahead.mesh, prep, 1, prep_options, &ahead.curvatures, known);
      } catch(...) {
        ahead.failed = true;
      }
    });
  };
  options.progress = [&](const FR::Pipeline_progress& p) {
    // no region reaches d_max after the refinement (every later edit keeps the regions it touches
    // below d_max), so a network that breaks the promise has broken it by then
    if(may_remesh_ahead && p.stage == FR::Pipeline_stage::REFINEMENT && !(p.network.max_region_error < cl.dmax_deg))
      start_remesh_ahead();
    if(cl.verbose && p.stage >= FR::Pipeline_stage::NETWORK_INIT) { // one line per optimizer phase
      const FR::Optimizer_phase_statistics& s = p.network;
      std::cerr << "flowrep:        " << FR::phase_json_name(s.phase) << ": " << s.flowlines << " flowlines, "
                << s.regions << " regions, max d_c " << std::setprecision(4) << s.max_region_error << " deg, E_N "
                << s.energy << (s.hit_cap ? " (stopped at its iteration cap)" : "") << "\n";
    }
    const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - pipeline_start).count();
    if(cl.quiet || (!cl.verbose && elapsed < 1.0))
      return; // progress only for runs longer than a second
    std::cerr << "flowrep: [" << std::setw(3) << (100 * (p.stage_index + 1)) / p.number_of_stages << "%] "
              << FR::stage_name(p.stage) << " (" << std::fixed << std::setprecision(2) << p.seconds << " s)\n"
              << std::defaultfloat;
  };

  std::vector<std::pair<std::string, double>> timings{{"read", read_s}};
  // Realigns (if asked) and runs the pipeline on `m`, whose jet fit `curvatures` may hold (the same
  // options as stage 1's, and `m` not moved by the re-alignment); false (with the message) if it threw.
  auto run_pipeline = [&](Mesh& m, FR::Curve_network_hierarchy<Mesh>& res,
                          const FR::Prepared_curvatures<Mesh>& curvatures) {
    if(cl.realign) {
      // §9.4.1: trim vertices stay fixed, so the trim curves come first (doc/design_decisions.md,
      // "Regularization and re-alignment").
      const auto t0 = std::chrono::steady_clock::now();
      std::vector<Mesh::Vertex_index> fixed;
      for(const auto& t : FR::detect_trim_curves(m, options.trim_curves))
        fixed.insert(fixed.end(), t.vertices.begin(), t.vertices.end());
      const FR::Realignment_result rr = FR::realign_to_curvature(m, fixed);
      timings.emplace_back("realign", std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
      if(cl.verbose)
        std::cerr << "flowrep: re-alignment: " << rr.iterations << " sweeps, " << rr.movable_vertices
                  << " movable vertices, max displacement " << rr.max_total_displacement << "\n";
    }
    try {
      const bool reuse = reuses_fit(curvatures);
      // one level without --dmax-levels
      FR::compute_curve_network_hierarchy(m, res, levels, options, CGAL::parameters::default_values(),
                                          FR::Descriptive_network_traits(), reuse ? &*curvatures : nullptr);
    } catch(const std::exception& e) {
      std::cerr << "flowrep: error: the pipeline failed: " << e.what() << "\n";
      return false;
    }
    return true;
  };

  FR::Curve_network_hierarchy<Mesh> hierarchy;
  if(!run_pipeline(prep.remeshed ? remeshed : mesh, hierarchy, prep_curvatures))
    return EXIT_BAD_INPUT;
  // --remesh auto, second criterion (prepare_input.h, remesh_after_network()): the mesh was kept
  // as it is and its network breaks the d_max promise, so it is remeshed and run again; the
  // remeshed network is kept unless it leaves more regions at or above d_max.
  std::string remesh_not_kept;
  // the promise of the network the user asked for: the level --dmax
  const auto regions_above = [&](const FR::Curve_network_hierarchy<Mesh>& h) {
    return h.report(h.find_level(cl.dmax_deg)).regions_above_threshold.size();
  };
  const std::size_t raw_above = regions_above(hierarchy);
  may_remesh_ahead = false;
  FR::Prepared_curvatures<Mesh> second_curvatures;
  // the jet fit of the mesh the kept network lies on (`prep.remeshed ? remeshed : mesh`)
  const FR::Prepared_curvatures<Mesh>* work_curvatures = &prep_curvatures;
  FR::Input_preparation_result second;
  const bool started_ahead = ahead.worker.joinable();
  if(started_ahead)
    ahead.worker.join();
  if(started_ahead && !ahead.failed && raw_above > 0 && same_trims(ahead.trims, hierarchy.finest().trim_curves())) {
    second = ahead.result; // what remesh_after_network() below makes with the same trims
    FR::set_regions_above_dmax_before(second, prep, raw_above);
    if(second.ok()) {
      remeshed = std::move(ahead.mesh);
      second_curvatures = std::move(ahead.curvatures);
    }
  } else {
    FR::Remeshing_precomputed<Mesh> as_is; // the remesher's creases: the trims of that network's stage 1
    as_is.trim_curves = &hierarchy.finest().trim_curves();
    second = FR::remesh_after_network(mesh, remeshed, prep, raw_above, prep_options, &second_curvatures, as_is);
  }
  if(second.remeshed && !second.ok()) {
    if(!cl.quiet)
      std::cerr << "flowrep: warning: REMESH_FAILED: " << cl.input << ": " << second.reason << ", but "
                << second.message << "; keeping the network of the mesh as it is\n";
    prep.message = second.message; // network.json input.remesh_failed
  } else if(second.remeshed) {
    if(!cl.quiet)
      std::cerr << "flowrep: note: the network of the mesh as it is left " << raw_above
                << " region(s) with d_c >= d_max; remeshing it and computing the network again (--remesh never "
                   "keeps the first)\n";
    timings.emplace_back("network_as_is", hierarchy.seconds());
    FR::Curve_network_hierarchy<Mesh> again;
    if(!run_pipeline(remeshed, again, second_curvatures))
      return EXIT_BAD_INPUT;
    const std::size_t remeshed_above = regions_above(again);
    if(remeshed_above <= raw_above) {
      hierarchy = std::move(again);
      prep = second;
      work_curvatures = &second_curvatures;
      if(!cl.quiet)
        print_remesh(prep);
    } else {
      remesh_not_kept = "the network of the remeshed mesh left " + std::to_string(remeshed_above) +
                        " region(s) with d_c >= d_max, more than the " + std::to_string(raw_above) +
                        " of the mesh as it is";
      if(!cl.quiet)
        std::cerr << "flowrep: note: " << remesh_not_kept << "; keeping the latter\n";
    }
  }
  // The last resort (doc/design_decisions.md, "Reliable joins through valence-3 vertices, a
  // last resort"): a network that still leaves a region at or above d_max is computed again with
  // the reliable flowlines' joins widened to 90 degrees (a flowline may then pass a valence-3 vertex),
  // and kept if it leaves fewer such regions.
  constexpr int wide_join_angle_deg = 90; // an integer in network.json (input.wide_reliable_joins)
  std::size_t narrow_joins_above = 0;
  if(const std::size_t above = regions_above(hierarchy);
     above > 0 && !cl.realign && options.flowlines.reliable_join_angle == 0) {
    options.flowlines.reliable_join_angle = wide_join_angle_deg;
    FR::Curve_network_hierarchy<Mesh> wide;
    const bool ran = run_pipeline(prep.remeshed ? remeshed : mesh, wide, *work_curvatures);
    options.flowlines.reliable_join_angle = 0;
    if(!ran)
      return EXIT_BAD_INPUT;
    if(regions_above(wide) < above) {
      if(!cl.quiet)
        std::cerr << "flowrep: note: the network left " << above << " region(s) with d_c >= d_max; with the "
                  << "reliable flowlines' joins widened to 90 degrees " << regions_above(wide) << "\n";
      timings.emplace_back("network_narrow_joins", hierarchy.seconds());
      hierarchy = std::move(wide);
      narrow_joins_above = above;
    }
  }
  const Mesh& work = prep.remeshed ? remeshed : mesh; // the mesh the network lies on
  const std::string remeshed_name = prep.remeshed ? "remeshed_mesh.obj" : "";
  if(prep.remeshed && !FR::write_mesh((outdir / remeshed_name).string(), remeshed))
  {
    std::cerr << "flowrep: error: cannot write " << (outdir / remeshed_name).string() << "\n";
    return EXIT_OUTPUT_FAILED;
  }
  if(prep.remeshed)
    timings.emplace_back("remesh", prep.seconds);
  const std::size_t main_level = hierarchy.find_level(cl.dmax_deg);
  if(cl.verbose)
    for(std::size_t k = 0; k < hierarchy.number_of_levels(); ++k) {
      const auto& ph = hierarchy.report(k).phases.back();
      std::cerr << "flowrep: level d_max " << hierarchy.d_max(k) << ": " << hierarchy.network(k).number_of_curves()
                << " curves, " << ph.flowlines << " flowlines, " << ph.regions << " regions, max d_c "
                << std::setprecision(4) << hierarchy.max_region_error(k) << " deg, E_N " << ph.energy << ", "
                << hierarchy.level(k).seconds << " s\n";
    }
  const auto& result = hierarchy.finest(); // context, trims, flowlines, the pipeline's timings
  const auto& network = hierarchy.network(main_level);
  for(const auto& st : result.timings().stages)
    timings.push_back(st);
  if(hierarchy.number_of_levels() > 1) // doc/design_decisions.md, "d_max hierarchy"
    timings.emplace_back("other_levels", hierarchy.seconds() - hierarchy.level(hierarchy.anchor_level()).seconds);

  // the regularized geometry of every level (§4.5: it depends on the level's junctions)
  std::vector<std::vector<std::vector<Mesh::Point>>> level_polylines(hierarchy.number_of_levels());
  if(cl.regularize) {
    const auto t0 = std::chrono::steady_clock::now();
    for(std::size_t k = 0; k < hierarchy.number_of_levels(); ++k) {
      level_polylines[k] = FR::regularize_network(hierarchy.network(k)).polylines();
      if(prep.remeshed) // regularized on the remeshed surface; the curves belong on the input
        FR::project_onto_surface(mesh, level_polylines[k]);
    }
    timings.emplace_back("regularize", std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
  }
  const auto& polylines = level_polylines[main_level];

  FR::Network_json_info base;
  base.input = FR::input_summary_json(cl.input, summary, r, repaired_name);
  base.input["alignment_deg"] = prep.alignment_deg;
  if(!prep.ok())
    base.input["remesh_failed"] = prep.message;
  if(!remesh_not_kept.empty())
    base.input["remesh_not_kept"] = remesh_not_kept;
  if(narrow_joins_above > 0) // the last resort above was taken
    base.input["wide_reliable_joins"] = {{"reliable_join_angle_deg", wide_join_angle_deg},
                                         {"regions_above_dmax_before", narrow_joins_above}};
  if(prep.remeshed) {
    // doc/json_schema.md: the curves' vertex ids refer to remeshed_mesh.obj (no time here:
    // it is timings_s.remesh, so that network.json without timings_s is reproducible)
    base.input["vertex_ids_match_file"] = false;
    base.input["remeshed_mesh"] = remeshed_name;
    base.input["remesh"] = {{"reason", prep.reason},
                            {"regions_above_dmax_before", prep.regions_above_dmax_before},
                            {"edge_length", prep.remeshing.target_edge_length},
                            {"faces", prep.remeshing.faces},
                            {"quad_share", prep.remeshing.quad_share()},
                            {"irregular_vertices", prep.remeshing.irregular_vertices},
                            {"alignment_deg_before", prep.alignment_deg},
                            {"alignment_deg_after", prep.alignment_deg_after},
                            {"hausdorff_percent_diag", prep.hausdorff_percent_diag}};
  }
  base.input_path = cl.input;
  base.options = {{"realign", cl.realign},
                  {"regularize", cl.regularize},
                  {"repair_non_manifold", cl.repair_non_manifold},
                  {"allow_triangles", cl.allow_triangles}}; // --threads does not change the result
  if(hierarchy.number_of_levels() > 1)
    base.options["dmax_levels_deg"] = hierarchy.d_max_levels();
  if(cl.remesh_edge_length > 0)
    base.options["remesh_edge_length"] = cl.remesh_edge_length;
  if(cl.remesh_faces > 0)
    base.options["remesh_faces"] = cl.remesh_faces;
  if(!prep.remeshed)
    base.file_vertex_index = r.file_vertex_index;
  base.min_flowline_edges = options.optimizer.min_flowline_edges;
  base.importance_deg = hierarchy.importance_by_curve();
  // network.json's content for level k: its network summary, region errors and optimizer report
  auto level_info = [&](std::size_t k) {
    FR::Network_json_info info = base;
    info.dmax_deg = hierarchy.d_max(k);
    info.summary = FR::summarize_network_topology(hierarchy.network(k));
    std::unordered_map<std::size_t, const FR::Region_error*> error_of;
    for(const FR::Region_error& re : hierarchy.region_errors(k))
      error_of[re.region] = &re;
    for(FR::Region_summary& rs : info.summary.regions)
      if(const auto it = error_of.find(rs.id); it != error_of.end()) {
        rs.error_deg = it->second->error_deg;
        rs.used_fallback = it->second->used_fallback;
      }
    info.summary.max_region_error_deg = hierarchy.max_region_error(k);
    info.summary.errors_evaluated = true;
    info.has_summary = true;
    info.extra = {{"optimizer", FR::optimizer_report_to_json(hierarchy.report(k))},
                  {"regions_above_dmax", FR::regions_above_dmax_to_json(hierarchy.report(k), hierarchy.network(k))}};
    return info;
  };
  FR::Network_json_info info = level_info(main_level);
  const auto& report = hierarchy.report(main_level);
  if(cl.evaluate) {
    // doc/design_decisions.md, "Evaluation": fair everything but the network (and its one-ring)
    // and measure the distance.
    const auto t0 = std::chrono::steady_clock::now();
    const FR::Network_evaluation ev = FR::evaluate_network(network);
    nlohmann::ordered_json rec = nlohmann::ordered_json::object();
    for(const FR::Reconstruction_result* rr : {&ev.positions, &ev.positions_and_normals}) {
      nlohmann::ordered_json j = {{"success", rr->success}};
      if(rr->success)
        j.update({{"rms_percent", rr->rms_percent}, {"max_percent", rr->max_percent},
                  {"fixed_vertices", rr->fixed_vertices}, {"faired_vertices", rr->faired_vertices}});
      else
        j["message"] = rr->message;
      rec[FR::to_string(rr->variant)] = j;
    }
    info.extra["reconstruction"] = rec;
    timings.emplace_back("evaluate", std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
    if(!cl.quiet)
      for(const FR::Reconstruction_result* rr : {&ev.positions, &ev.positions_and_normals}) {
        std::cout << "reconstruction (" << FR::to_string(rr->variant) << "): ";
        if(rr->success)
          std::cout << "RMS " << std::setprecision(3) << rr->rms_percent << " %, max " << rr->max_percent
                    << " % of the bbox diagonal\n";
        else
          std::cout << "not evaluable: " << rr->message << "\n";
      }
  }
  double total_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  timings.emplace_back("total", total_s);
  info.timings_s = timings;

  FR::Network_outputs_options out;
  out.views = views;
  out.svg.importance_deg = base.importance_deg;
  out.svg.threads = cl.threads; // the hidden-line tests; the drawing does not depend on it
  out.write_html = false; // below, over every level
  // network.svg and the levels' drawings share the hidden-line tests of their common curves (nesting)
  FR::Svg_renderer<Mesh> svg_renderer(network.context(), out.svg);
  const FR::Network_outputs_result written =
      FR::write_network_outputs(outdir.string(), network, info, out, polylines, &svg_renderer);
  if(!written.ok) {
    std::cerr << "flowrep: error: " << written.message << "\n";
    return EXIT_OUTPUT_FAILED;
  }
  std::vector<std::string> files = written.files;
  if(!cl.dmax_levels.empty()) // network_dmax<L>.json: every level, schema v1
    for(std::size_t k = 0; k < hierarchy.number_of_levels(); ++k) {
      FR::Network_json_info li = k == main_level ? info : level_info(k);
      li.timings_s = timings;
      const std::string stem = (outdir / ("network_dmax" + FR::internal::angle_label(hierarchy.d_max(k)))).string();
      const std::string path = stem + ".json";
      std::ofstream os(path, std::ios::binary);
      if(!os || !FR::write_network_json(os, hierarchy.network(k), li, level_polylines[k])) {
        std::cerr << "flowrep: error: cannot write " << path << "\n";
        return EXIT_OUTPUT_FAILED;
      }
      files.push_back(path);
      // network_dmax<L>.svg: the level drawn as network.svg is, so the levels of one run can be
      // compared; the level of --dmax is network.svg, drawn above, and copied
      const std::string svg_path = stem + ".svg";
      bool svg_ok = true;
      if(k == main_level) {
        std::error_code copy_error;
        fs::copy_file(outdir / "network.svg", svg_path, fs::copy_options::overwrite_existing, copy_error);
        svg_ok = !copy_error;
      } else {
        std::ofstream ss(svg_path, std::ios::binary);
        const std::string svg = svg_renderer.render(hierarchy.network(k), level_polylines[k]);
        svg_ok = ss && (ss << svg) && ss.flush();
      }
      if(!svg_ok) {
        std::cerr << "flowrep: error: cannot write " << svg_path << "\n";
        return EXIT_OUTPUT_FAILED;
      }
      files.push_back(svg_path);
    }
  if(cl.html) { // the viewer: level 0's curves (every level's are among them), a slider over the levels
    std::vector<FR::Network_html_level> html_levels;
    for(std::size_t k = 0; k < hierarchy.number_of_levels(); ++k) {
      const auto& nk = hierarchy.network(k);
      FR::Network_html_level l = FR::network_html_level(nk, hierarchy.d_max(k), level_info(k).summary);
      for(Mesh::Face_index f : faces(work)) {
        const std::size_t rg = nk.region_of(f);
        l.face_region.push_back(rg == nk.null_region ? -1 : static_cast<long long>(rg));
      }
      html_levels.push_back(std::move(l));
    }
    FR::Network_html_options html;
    html.face_budget = cl.html_face_budget;
    html.title = fs::path(cl.input).filename().string();
    html.importance_deg = base.importance_deg;
    html.initial_level = main_level;
    const std::string path = (outdir / "network.html").string();
    std::ofstream os(path, std::ios::binary);
    if(!os || !FR::write_network_html(os, hierarchy.network(0), html_levels, html, level_polylines[0]) ||
       !(os.flush())) {
      std::cerr << "flowrep: error: cannot write " << path << "\n";
      return EXIT_OUTPUT_FAILED;
    }
    files.push_back(path);
  }
  if(cl.dump_trims && !FR::write_trim_curves_obj((outdir / "trims.obj").string(), work, result.trim_curves())) {
    std::cerr << "flowrep: error: cannot write " << (outdir / "trims.obj").string() << "\n";
    return EXIT_OUTPUT_FAILED;
  }
  if(cl.dump_flowlines) {
    std::ofstream os(outdir / "flowlines.obj");
    if(!os || !FR::write_flowlines_obj(os, work, result.flowlines().reliable_flowlines, work.points())) {
      std::cerr << "flowrep: error: cannot write " << (outdir / "flowlines.obj").string() << "\n";
      return EXIT_OUTPUT_FAILED;
    }
  }

  total_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  if(!cl.quiet && !report.regions_above_threshold.empty()) {
    // Eq. 4.1 not met: one warning, grouped by reason (the regions: regions_above_dmax in network.json)
    std::map<std::string, std::vector<std::string>> by_reason;
    for(const auto& row : info.extra["regions_above_dmax"])
      by_reason[row["reason"].get<std::string>()].push_back(
          std::to_string(row["id"].get<std::size_t>()) + " (" + std::to_string(row["faces"].get<std::size_t>()) +
          " faces, " + std::to_string(int(std::lround(row["d_c_deg"].get<double>()))) + " deg)");
    std::cerr << "flowrep: warning: " << report.regions_above_threshold.size() << " region(s) keep d_c >= d_max "
              << cl.dmax_deg << " deg";
    for(const auto& [reason, rows] : by_reason) {
      std::cerr << "; " << reason << ":";
      for(const std::string& r : rows)
        std::cerr << " " << r;
    }
    std::cerr << " (regions_above_dmax in network.json)\n";
  }
  if(!cl.quiet) {
    const FR::Network_summary& ns = info.summary;
    std::cout << "network: " << ns.curves << " curves (" << ns.trim_curves << " trim, " << ns.flowlines
              << " flowlines, " << ns.closed_curves << " closed), " << ns.regions.size() << " regions, max d_c "
              << std::setprecision(4) << ns.max_region_error_deg << " deg (d_max " << cl.dmax_deg << ")\n";
    std::cout << "junctions: " << ns.junctions.x_crossings << " X, " << ns.junctions.x_flowline_trim
              << " X flowline-trim, " << ns.junctions.t_flowline_trim << " T flowline-trim, "
              << ns.junctions.t_flowline_flowline << " T flowline-flowline, " << ns.junctions.valence2
              << " valence-2, " << ns.junctions.dangling << " dangling, " << ns.junctions.other << " other\n";
    for(const std::string& f : files)
      std::cout << "wrote " << f << "\n";
    std::cout << "total " << std::setprecision(3) << total_s << " s\n";
  }
  return EXIT_OK;
}
