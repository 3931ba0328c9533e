// SPDX-License-Identifier: GPL-3.0-or-later
// Copyright (c) 2026 The FlowRep developers.
//
// flowrep: the command-line program (DESIGN §6). For now it reads and validates the
// input mesh, prints a summary and writes OUTDIR/network.json with the input summary,
// the options and empty curve / region lists; later stages fill in the pipeline.
//
// Exit codes: 0 ok, 1 bad input (the mesh was rejected, or has more faces than --max-faces),
//             2 bad usage (command line),
//             3 the output could not be written.

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>

#include <CGAL/FlowRep/IO/input_summary_json.h>
#include <CGAL/FlowRep/IO/mesh_summary.h>
#include <CGAL/FlowRep/IO/read_mesh.h>
#include <CGAL/FlowRep/Mesh_context.h>
#include <CGAL/FlowRep/version.h>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <string>

namespace FR = CGAL::FlowRep;
using Mesh = CGAL::Surface_mesh<CGAL::Epick::Point_3>;

namespace {

enum Exit_code { EXIT_OK = 0, EXIT_BAD_INPUT = 1, EXIT_BAD_USAGE = 2, EXIT_OUTPUT_FAILED = 3 };

struct Command_line
{
  std::string input;
  std::string outdir;
  double dmax_deg = 20.0;  // DESIGN §4
  std::size_t max_faces = 2000000;  // face budget (doc/reliability.md): refuse bigger meshes
  bool quiet = false;
  bool verbose = false;
};

// The network.json skeleton of DESIGN §6 with nothing computed yet (to be replaced by
// IO/write_network_json.h once the pipeline exists).
nlohmann::ordered_json network_json(const nlohmann::ordered_json& input, const Command_line& cl, double read_s, double total_s)
{
  return {{"schema_version", FR::json_schema_version},
          {"flowrep_version", FR::version_string},
          {"input", input},
          {"options", {{"dmax_deg", cl.dmax_deg}}},
          {"curves", nlohmann::ordered_json::array()},
          {"regions", nlohmann::ordered_json::array()},
          {"summary",
           {{"curves", 0},
            {"trim_curves", 0},
            {"flowlines", 0},
            {"max_region_error_deg", 0.0},
            {"junctions",
             {{"x_crossings", 0},
              {"x_flowline_trim", 0},
              {"t_flowline_trim", 0},
              {"t_flowline_flowline", 0},
              {"valence2", 0},
              {"dangling", 0},
              {"other", 0}}}}},
          {"timings_s", {{"read", read_s}, {"total", total_s}}}};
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
  app.add_option("--max-faces", cl.max_faces,
                 "refuse meshes with more faces than N (exit 1; default 2000000)")
      ->check(CLI::Validator(
          [](std::string& s) {
            const bool digits = !s.empty() && s.find_first_not_of("0123456789") == std::string::npos;
            return digits && s.find_first_not_of('0') != std::string::npos ? std::string()
                                                                            : "must be a positive integer";
          },
          ""))
      ->type_name("N");
  auto* quiet = app.add_flag("-q,--quiet", cl.quiet, "print errors only");
  app.add_flag("-v,--verbose", cl.verbose, "print more details")->excludes(quiet);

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

  Mesh mesh;
  const FR::Mesh_read_result r = FR::read_mesh(cl.input, mesh);
  const double read_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  if(!r.ok())
  {
    std::cerr << "flowrep: error: " << FR::to_string(r.status) << ": " << r.message << "\n";
    return EXIT_BAD_INPUT;
  }
  if(static_cast<std::size_t>(num_faces(mesh)) > cl.max_faces)
  {
    std::cerr << "flowrep: error: out of budget: the mesh has " << num_faces(mesh) << " faces, more than --max-faces "
              << cl.max_faces << "; raise --max-faces to process it anyway\n";
    return EXIT_BAD_INPUT;
  }
  if(!cl.quiet)
    for(const FR::Mesh_read_warning& w : r.warnings)
      std::cerr << "flowrep: warning: " << w.message << "\n";

  const FR::Mesh_context<Mesh> context(mesh);
  const FR::Mesh_summary summary = FR::summarize_mesh(context);
  if(!cl.quiet)
    print_summary(std::cout, cl.input, summary, r, cl.verbose);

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
    // DESIGN §6: vertex ids in network.json refer to this mesh, not to the input file.
    repaired_name = "repaired_mesh.obj";
    if(!FR::write_mesh((outdir / repaired_name).string(), mesh))
    {
      std::cerr << "flowrep: error: cannot write " << (outdir / repaired_name).string() << "\n";
      return EXIT_OUTPUT_FAILED;
    }
  }

  const double total_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  const nlohmann::ordered_json j =
      network_json(FR::input_summary_json(cl.input, summary, r, repaired_name), cl, read_s, total_s);
  const fs::path json_path = outdir / "network.json";
  std::ofstream out(json_path);
  out << j.dump(2) << "\n";
  out.close();
  if(!out)
  {
    std::cerr << "flowrep: error: cannot write " << json_path.string() << "\n";
    return EXIT_OUTPUT_FAILED;
  }
  if(!cl.quiet)
    std::cout << "wrote " << json_path.string() << "\n";
  return EXIT_OK;
}
