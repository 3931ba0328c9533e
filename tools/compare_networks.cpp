// SPDX-License-Identifier: GPL-3.0-or-later
// Copyright (c) 2026 The FlowRep developers.
// Peers on the same mesh, side by side (doc/evaluation.md,
// "Peers: VSA and ridges-only"): FlowRep's curve network, the region
// boundaries of CGAL's Variational Shape Approximation with as many proxies as
// FlowRep has regions, and a ridges-only network (Ridges_3 crest lines snapped
// to mesh edges, plus the boundaries). Each is a `Curve_network` on the input
// mesh, measured the same way: curves, segments, regions, total length, the
// reconstruction error of `evaluate_network()` (both variants) and run time.
// Choices: doc/design_decisions.md "Peer comparison".
//
// Usage: compare_networks MESH [--markdown FILE] [--json FILE]
//        compare_networks --shapes [--scale S | --faces N] [--markdown FILE] [--json FILE]
// --faces N picks, per shape, the resolution scale whose mesh has about N faces.

#include <CGAL/FlowRep/Curve_network.h>
#include <CGAL/FlowRep/IO/read_mesh.h>
#include <CGAL/FlowRep/Mesh_context.h>
#include <CGAL/FlowRep/compute_curve_network.h>
#include <CGAL/FlowRep/compute_principal_curvatures.h>
#include <CGAL/FlowRep/detect_trim_curves.h>
#include <CGAL/FlowRep/evaluate_network.h>
#include <flowrep_shapes/generate_shapes.h>
#include <CGAL/FlowRep/regularize_network.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/bbox.h>
#include <CGAL/Polygon_mesh_processing/measure.h>
#include <CGAL/Polygon_mesh_processing/triangulate_faces.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/Surface_mesh_approximation/approximate_triangle_mesh.h>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <cstdlib>
#include <exception>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

namespace FR = CGAL::FlowRep;
namespace PMP = CGAL::Polygon_mesh_processing;
using Mesh = CGAL::Surface_mesh<CGAL::Epick::Point_3>;
using Context = FR::Mesh_context<Mesh>;
using Network = FR::Curve_network<Mesh>;

namespace {


// One method's network and its measures.
struct Method_result
{
  std::string method;          // flowrep, vsa, ridges, ridges_all
  bool ran = false;            // false: the method itself failed (see message)
  std::string message;
  std::size_t curves = 0;      // Curve_network curves
  std::size_t segments = 0;    // chains of network edges between junctions (same rule for every method)
  std::size_t regions = 0;     // regions of the network on the input mesh
  std::size_t proxies = 0;     // vsa: proxies asked for (= FlowRep's regions)
  double length = 0;           // total length of the network edges, model units
  double length_regularized = 0; // flowrep: total length of the regularized polylines
  double seconds = 0;          // the method's wall time (evaluation excluded)
  double cpu_seconds = 0;      // the method's CPU time (std::clock, this process; single-threaded)
  FR::Network_evaluation evaluation;
};

// Wall and CPU time of one method (the CPU time does not depend on the machine's load).
struct Stopwatch
{
  std::chrono::steady_clock::time_point wall = std::chrono::steady_clock::now();
  std::clock_t cpu = std::clock();
  void stop(Method_result& m) const
  {
    m.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall).count();
    m.cpu_seconds = double(std::clock() - cpu) / CLOCKS_PER_SEC;
  }
};

// Fills curves, segments, regions and length from the network.
void measure(const Context& ctx, const Network& net, Method_result& m)
{
  const Mesh& pm = ctx.mesh();
  auto on_network = [&net](Mesh::Edge_index e) { return net.is_network_edge(e); };
  m.curves = net.number_of_curves();
  m.segments = FR::chain_mesh_edges(ctx, on_network).size();
  m.regions = net.number_of_regions();
  m.length = 0;
  for(Mesh::Edge_index e : edges(pm))
    if(on_network(e))
      m.length += std::sqrt(CGAL::squared_distance(pm.point(source(halfedge(e, pm), pm)),
                                                   pm.point(target(halfedge(e, pm), pm))));
}

// Adds one curve per chain of the edges `is_chain_edge` selects (split where their degree is not 2).
template <class EdgePredicate>
void add_chains(const Context& ctx, EdgePredicate is_chain_edge, Network& net)
{
  for(const FR::Mesh_edge_chain<Mesh>& c : FR::chain_mesh_edges(ctx, is_chain_edge)) {
    Network::Curve curve;
    curve.kind = FR::Curve_kind::TRIM;
    curve.closed = c.closed;
    curve.vertices = c.vertices;
    net.add_curve(curve);
  }
}

// Records the polygon each triangle of the triangulated copy comes from.
struct Origin_visitor : PMP::Triangulate_faces::Default_visitor<Mesh>
{
  std::vector<std::size_t>* origin = nullptr;
  std::size_t current = 0;
  void before_subface_creations(Mesh::Face_index f) { current = (*origin)[std::size_t(f)]; }
  void after_subface_created(Mesh::Face_index f)
  {
    if(origin->size() <= std::size_t(f))
      origin->resize(std::size_t(f) + 1, std::size_t(-1));
    (*origin)[std::size_t(f)] = current;
  }
};

// (a) VSA on a triangulated copy; each polygon takes the proxy covering most of
// its area; the network is the set of edges between polygons of different
// proxies, plus the border, chained at junctions.
void run_vsa(const Context& ctx, std::size_t proxies, Network& net, Method_result& m)
{
  const Mesh& pm = ctx.mesh();
  const Stopwatch watch;
  Mesh tm;
  for(std::size_t i = 0; i < ctx.number_of_vertices(); ++i)
    tm.add_vertex(); // vertex i of the copy = vertex of index i
  for(auto v : vertices(pm))
    tm.point(Mesh::Vertex_index(Mesh::size_type(ctx.index(v)))) = pm.point(v);
  std::vector<std::size_t> origin;
  std::vector<Mesh::Vertex_index> ring;
  for(auto f : faces(pm)) {
    ring.clear();
    for(auto v : CGAL::vertices_around_face(halfedge(f, pm), pm))
      ring.push_back(Mesh::Vertex_index(Mesh::size_type(ctx.index(v))));
    const Mesh::Face_index tf = tm.add_face(ring);
    if(tf == Mesh::null_face())
      throw std::runtime_error("vsa: the mesh could not be copied");
    if(origin.size() <= std::size_t(tf))
      origin.resize(std::size_t(tf) + 1, std::size_t(-1));
    origin[std::size_t(tf)] = ctx.index(f);
  }
  Origin_visitor visitor;
  visitor.origin = &origin;
  if(!PMP::triangulate_faces(tm, CGAL::parameters::visitor(visitor)))
    throw std::runtime_error("vsa: the mesh could not be triangulated");
  origin.resize(tm.number_of_faces(), std::size_t(-1));

  auto proxy = tm.add_property_map<Mesh::Face_index, std::size_t>("f:proxy", 0).first;
  CGAL::Surface_mesh_approximation::approximate_triangle_mesh(
      tm, CGAL::parameters::max_number_of_proxies(proxies).face_proxy_map(proxy));

  // Area share of every proxy per polygon; the largest share wins (ties: smaller proxy id).
  std::vector<std::vector<std::pair<std::size_t, double>>> share(ctx.number_of_faces());
  for(Mesh::Face_index tf : tm.faces()) {
    const std::size_t f = origin[std::size_t(tf)];
    if(f >= share.size())
      continue;
    const double a = PMP::face_area(tf, tm);
    bool found = false;
    for(auto& s : share[f])
      if(s.first == proxy[tf]) {
        s.second += a;
        found = true;
      }
    if(!found)
      share[f].emplace_back(proxy[tf], a);
  }
  std::vector<std::size_t> label(ctx.number_of_faces(), std::size_t(-1));
  for(std::size_t f = 0; f < share.size(); ++f) {
    double best = -1;
    for(const auto& s : share[f])
      if(s.second > best || (s.second == best && s.first < label[f])) {
        best = s.second;
        label[f] = s.first;
      }
  }
  add_chains(ctx, [&](Mesh::Edge_index e) {
    const auto h = halfedge(e, pm);
    const auto f1 = face(h, pm), f2 = face(opposite(h, pm), pm);
    return f1 == Mesh::null_face() || f2 == Mesh::null_face() || label[ctx.index(f1)] != label[ctx.index(f2)];
  }, net);
  watch.stop(m);
  m.proxies = proxies;
  m.ran = true;
}

// (b) Ridges_3 crest lines with the trim-curve thresholds (`strength_threshold`;
// detect_trim_curves' default is 0.6), snapped to mesh edges, plus the
// boundaries: detect_trim_curves without dihedral creases, and without the
// sharpness test of FlowRep's trims (the peer is the crest lines as they are).
void run_ridges(const Context& ctx, double strength_threshold, Network& net, Method_result& m)
{
  const Stopwatch watch;
  FR::Trim_curve_options options;
  options.creases = false;
  options.sharp_at_resolution = false;
  options.ridge_strength_threshold = strength_threshold;
  for(const auto& t : FR::detect_trim_curves(ctx, options)) {
    Network::Curve curve;
    curve.kind = FR::Curve_kind::TRIM;
    curve.closed = t.closed;
    curve.vertices = t.vertices;
    net.add_curve(curve);
  }
  watch.stop(m);
  m.ran = true;
}

struct Mesh_comparison
{
  std::string name;
  double scale = 0;            // resolution scale of a generated shape (0: a mesh file)
  std::size_t faces = 0;
  double bbox_diagonal = 0;
  std::vector<Method_result> methods;
};

Mesh_comparison compare(const std::string& name, const Mesh& mesh)
{
  Mesh_comparison out;
  out.name = name;
  out.faces = mesh.number_of_faces();
  const CGAL::Bbox_3 bb = PMP::bbox(mesh);
  out.bbox_diagonal = std::sqrt(CGAL::square(bb.xmax() - bb.xmin()) + CGAL::square(bb.ymax() - bb.ymin()) +
                                CGAL::square(bb.zmax() - bb.zmin()));
  const Context ctx(mesh);

  // (0) FlowRep: default options, then regularization as the flowrep tool does it.
  Method_result fr;
  fr.method = "flowrep";
  FR::Curve_network_result<Mesh> result;
  try {
    const Stopwatch watch;
    FR::compute_curve_network(mesh, result);
    const auto reg = FR::regularize_network(result.network());
    watch.stop(fr);
    for(std::size_t id : result.network().curve_ids()) {
      if(!reg.has_curve(id))
        continue;
      const auto& p = reg.polyline(id);
      for(std::size_t i = 1; i < p.size(); ++i)
        fr.length_regularized += std::sqrt(CGAL::squared_distance(p[i - 1], p[i]));
      if(result.network().curve(id).closed && p.size() > 2 && p.front() != p.back())
        fr.length_regularized += std::sqrt(CGAL::squared_distance(p.back(), p.front()));
    }
    measure(ctx, result.network(), fr);
    fr.evaluation = FR::evaluate_network(result.network());
    fr.ran = true;
  } catch(const std::exception& e) {
    fr.message = e.what();
  }
  out.methods.push_back(fr);

  auto peer = [&](const std::string& method, auto&& run) {
    Method_result m;
    m.method = method;
    try {
      Network net(ctx);
      run(net, m);
      measure(ctx, net, m);
      m.evaluation = FR::evaluate_network(net);
    } catch(const std::exception& e) {
      m.ran = false;
      m.message = e.what();
    }
    out.methods.push_back(m);
  };
  const std::size_t proxies = fr.ran ? (std::max)(fr.regions, std::size_t(1)) : std::size_t(1);
  peer("vsa", [&](Network& net, Method_result& m) {
    if(!fr.ran)
      throw std::runtime_error("no FlowRep region count");
    run_vsa(ctx, proxies, net, m);
  });
  peer("ridges", [&](Network& net, Method_result& m) { run_ridges(ctx, FR::Trim_curve_options().ridge_strength_threshold, net, m); });
  peer("ridges_all", [&](Network& net, Method_result& m) { run_ridges(ctx, 0.0, net, m); });
  return out;
}

std::string percent(const FR::Reconstruction_result& r, bool rms)
{
  if(!r.success)
    return "n/a";
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3f", rms ? r.rms_percent : r.max_percent);
  return buf;
}

void write_markdown(std::ostream& os, const std::vector<Mesh_comparison>& all)
{
  os << "| mesh | faces | method | regions | curves | segments | length / diag | fixed % | positions RMS % | max % | "
        "+normals RMS % | max % | wall s | CPU s |\n";
  os << "|---|---:|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|\n";
  std::vector<std::string> notes;
  for(const Mesh_comparison& c : all)
    for(const Method_result& m : c.methods) {
      if(!m.ran) {
        os << "| " << c.name << " | " << c.faces << " | " << m.method << " | failed: " << m.message << " |||||||||||\n";
        continue;
      }
      // Share of the vertices the positions variant keeps fixed (network + border).
      const FR::Reconstruction_result& p = m.evaluation.positions;
      const std::size_t nv = p.fixed_vertices + p.faired_vertices;
      char fixed[32] = "n/a";
      if(p.success && nv > 0)
        std::snprintf(fixed, sizeof fixed, "%.1f", 100.0 * double(p.fixed_vertices) / double(nv));
      char buf[512];
      std::snprintf(buf, sizeof buf, "| %s | %zu | %s | %zu | %zu | %zu | %.2f | %s | %s | %s | %s | %s | %.2f | %.2f |\n",
                    c.name.c_str(), c.faces, m.method.c_str(), m.regions, m.curves, m.segments,
                    c.bbox_diagonal > 0 ? m.length / c.bbox_diagonal : 0.0, fixed,
                    percent(m.evaluation.positions, true).c_str(), percent(m.evaluation.positions, false).c_str(),
                    percent(m.evaluation.positions_and_normals, true).c_str(),
                    percent(m.evaluation.positions_and_normals, false).c_str(), m.seconds, m.cpu_seconds);
      os << buf;
      for(const FR::Reconstruction_result* r : {&m.evaluation.positions, &m.evaluation.positions_and_normals})
        if(!r->success)
          notes.push_back(c.name + " " + m.method + " " + FR::to_string(r->variant) + ": " + r->message);
    }
  if(!notes.empty()) {
    os << "\nn/a:\n";
    for(const std::string& n : notes)
      os << "- " << n << "\n";
  }
}

nlohmann::ordered_json to_json(const FR::Reconstruction_result& r)
{
  nlohmann::ordered_json j = {{"success", r.success}};
  if(r.success)
    j.update({{"rms_percent", r.rms_percent}, {"max_percent", r.max_percent}, {"fixed_vertices", r.fixed_vertices},
              {"faired_vertices", r.faired_vertices}});
  else
    j["message"] = r.message;
  return j;
}

nlohmann::ordered_json to_json(const std::vector<Mesh_comparison>& all)
{
  nlohmann::ordered_json meshes = nlohmann::ordered_json::array();
  for(const Mesh_comparison& c : all) {
    nlohmann::ordered_json methods = nlohmann::ordered_json::array();
    for(const Method_result& m : c.methods) {
      nlohmann::ordered_json j = {{"method", m.method}, {"ran", m.ran}};
      if(!m.ran) {
        j["message"] = m.message;
      } else {
        j.update({{"regions", m.regions}, {"curves", m.curves}, {"segments", m.segments}, {"length", m.length}});
        if(m.method == "flowrep")
          j["length_regularized"] = m.length_regularized;
        if(m.method == "vsa")
          j["proxies"] = m.proxies;
        j["seconds"] = m.seconds;
        j["cpu_seconds"] = m.cpu_seconds;
        j["reconstruction"] = {{"positions", to_json(m.evaluation.positions)},
                               {"positions_and_normals", to_json(m.evaluation.positions_and_normals)}};
      }
      methods.push_back(j);
    }
    nlohmann::ordered_json j = {{"mesh", c.name}};
    if(c.scale > 0)
      j["scale"] = c.scale;
    j.update({{"faces", c.faces}, {"bbox_diagonal", c.bbox_diagonal}, {"methods", methods}});
    meshes.push_back(j);
  }
  return {{"compare_networks", meshes}};
}

// The resolution scale (3 decimals, within make_shape's [0.25, 8]) whose shape
// `name` has the face count closest to `target`; faces grow ~ scale² (a search
// like test/benchmark/run_pipeline_suite.py's; at 8K both reach the same face counts).
double scale_for_faces(const std::string& name, double target)
{
  auto faces_at = [&](double s) { return double(FR::shapes::make_shape(name, s).mesh.number_of_faces()); };
  double s = 1.0, n = faces_at(s);
  double best_scale = s, best_gap = std::abs(n - target);
  for(int i = 0; i < 3 && best_gap >= 0.03 * target; ++i) {
    s = std::round(std::clamp(s * std::sqrt(target / n), 0.25, 8.0) * 1000.0) / 1000.0;
    n = faces_at(s);
    if(std::abs(n - target) < best_gap) {
      best_gap = std::abs(n - target);
      best_scale = s;
    }
  }
  return best_scale;
}

} // namespace

int main(int argc, char** argv)
{
  CLI::App app{"compare_networks: FlowRep, VSA and a ridges-only network on the same mesh"};
  std::string input, markdown_file, json_file;
  bool all_shapes = false;
  double scale = 1.0;
  std::size_t target_faces = 0;
  app.add_option("mesh", input, "input mesh (OBJ, OFF, PLY)");
  app.add_flag("--shapes", all_shapes, "run on the 8 generated shapes (generate_shapes.h) instead");
  auto* scale_option =
      app.add_option("--scale", scale, "resolution scale of the generated shapes (0.25 .. 8)")->capture_default_str();
  app.add_option("--faces", target_faces, "with --shapes: per shape, the scale giving about N faces")
      ->check(CLI::PositiveNumber)
      ->excludes(scale_option);
  app.add_option("--markdown", markdown_file, "write the Markdown table to FILE (default: stdout)");
  app.add_option("--json", json_file, "write the results as JSON to FILE");
  CLI11_PARSE(app, argc, argv);
  if(all_shapes == !input.empty()) {
    std::cerr << "compare_networks: give either a mesh or --shapes\n";
    return 2;
  }

  std::vector<Mesh_comparison> all;
  try {
    if(all_shapes) {
      for(const std::string& name : FR::shapes::shape_names()) {
        const double s = target_faces > 0 ? scale_for_faces(name, double(target_faces)) : scale;
        all.push_back(compare(name, FR::shapes::make_shape(name, s).mesh));
        all.back().scale = s;
      }
    } else {
      Mesh mesh;
      const FR::Mesh_read_result r = FR::read_mesh(input, mesh);
      if(!r.ok()) {
        std::cerr << "compare_networks: error: " << FR::to_string(r.status) << ": " << r.message << "\n";
        return 1;
      }
      all.push_back(compare(input.substr(input.find_last_of("/\\") + 1), mesh));
    }
  } catch(const std::exception& e) {
    std::cerr << "compare_networks: error: " << e.what() << "\n";
    return 1;
  }

  std::ostringstream md;
  write_markdown(md, all);
  if(markdown_file.empty()) {
    std::cout << md.str();
  } else {
    std::ofstream f(markdown_file);
    f << md.str();
    if(!f) {
      std::cerr << "compare_networks: error: cannot write " << markdown_file << "\n";
      return 3;
    }
  }
  if(!json_file.empty()) {
    std::ofstream f(json_file);
    f << to_json(all).dump(2) << "\n";
    if(!f) {
      std::cerr << "compare_networks: error: cannot write " << json_file << "\n";
      return 3;
    }
  }
  return 0;
}
