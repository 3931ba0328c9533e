// SPDX-License-Identifier: GPL-3.0-or-later
// Copyright (c) 2026 The FlowRep developers.
#ifndef CGAL_FLOWREP_IO_WRITE_NETWORK_OUTPUTS_H
#define CGAL_FLOWREP_IO_WRITE_NETWORK_OUTPUTS_H

/// \file write_network_outputs.h
/// \ingroup PkgFlowRepRef
/// One call that writes every output file of a FlowRep run into a directory
/// (doc/design_decisions.md, "Outputs"): `network.obj`, `network.json`, `regions.ply`,
/// `regions.obj` + `regions.mtl`, `network.svg`, one SVG per extra view and `network.html`.

#include <CGAL/FlowRep/IO/render_svg.h>
#include <CGAL/FlowRep/IO/write_network_html.h>
#include <CGAL/FlowRep/IO/write_network.h>

#include <algorithm>
#include <chrono>
#include <exception>
#include <filesystem>
#include <fstream>
#include <string>
#include <system_error>
#include <utility>
#include <vector>

namespace CGAL {
namespace FlowRep {

/// \ingroup PkgFlowRepRef
/// Which files `write_network_outputs()` writes, and how the drawings look.
struct Network_outputs_options
{
  bool write_obj = true;   ///< Type `bool`, default `true`: `network.obj`
  bool write_json = true;  ///< Type `bool`, default `true`: `network.json`
  bool write_ply = true;   ///< Type `bool`, default `true`: `regions.ply`
  bool write_regions_obj = true; ///< Type `bool`, default `true`: `regions.obj` and `regions.mtl`
  bool write_svg = true;   ///< Type `bool`, default `true`: `network.svg` and the extra views
  bool write_html = true;  ///< Type `bool`, default `true`: `network.html`, the interactive viewer
  /// Options of `network.html` (its `title` defaults to the input file name).
  Network_html_options html;
  /// The d_max levels of `network.html`; empty: one level, the network at `info.dmax_deg` with
  /// the region errors of `info.summary` (`network_html_level()`).
  std::vector<Network_html_level> html_levels;
  /// Style of the drawings, and the view of `network.svg` (default: the 3/4 view of `Svg_view`).
  Svg_options svg;
  /// Extra views, each drawn with the style of `svg` into `network_az<A>_el<E>.svg`
  /// (angles in degrees, at most 2 decimals, trailing zeros dropped; e.g. `network_az-30_el20.svg`).
  std::vector<Svg_view> views;
};

/// \ingroup PkgFlowRepRef
/// What `write_network_outputs()` did.
struct Network_outputs_result
{
  bool ok = true;                  ///< every requested file was written
  std::string message;             ///< empty on success, else which file failed and why
  std::vector<std::string> files;  ///< the paths written, in writing order
};

namespace internal {

inline std::string angle_label(double deg)
{
  std::string s = format_fixed(deg, 2);
  while(!s.empty() && s.back() == '0')
    s.pop_back();
  if(!s.empty() && s.back() == '.')
    s.pop_back();
  return s == "-0" ? "0" : s;
}

} // namespace internal

/// \ingroup PkgFlowRepRef
/// The file name of the drawing for `view` among the extra views: `network_az<A>_el<E>.svg`.
inline std::string svg_view_file_name(const Svg_view& view)
{
  return "network_az" + internal::angle_label(view.azimuth_deg) + "_el" + internal::angle_label(view.elevation_deg) +
         ".svg";
}

/*!
  \ingroup PkgFlowRepRef
  Writes all outputs of a run into `directory` (created if needed):
  `network.obj` (`write_network_obj()`), `regions.ply` (`write_regions_ply()`),
  `regions.obj` and `regions.mtl` (`write_regions_obj()`, `write_regions_mtl()`),
  `network.svg` (`render_network_svg()` with `options.svg`), one
  `svg_view_file_name(v)` per `v` in `options.views`, `network.html`
  (`write_network_html()` with `options.html` and `options.html_levels`), and last `network.json`
  (`network_to_json()`), whose `timings_s` gets an entry `outputs` (the time
  spent writing the other files; added to `total` too when `info` gives one).
  `polylines` as in write_network.h (indexed by curve id; empty entries fall
  back to the edge paths). `svg`, if not null, draws `network.svg`: a renderer
  made with `options.svg` on the network's context, which keeps what it computed
  for the drawings that follow (the other levels of a d_max hierarchy,
  `Svg_renderer`); null: one is made for it.

  Never throws for I/O problems: the result says which file failed.
*/
template <class PolygonMesh, class VPM, class GT, class Point>
Network_outputs_result write_network_outputs(const std::string& directory,
                                             const Curve_network<PolygonMesh, VPM, GT>& network,
                                             const Network_json_info& info,
                                             const Network_outputs_options& options,
                                             const std::vector<std::vector<Point>>& polylines,
                                             Svg_renderer<PolygonMesh, VPM, GT>* svg = nullptr)
{
  namespace fs = std::filesystem;
  Network_outputs_result r;
  const auto start = std::chrono::steady_clock::now();
  std::error_code ec;
  fs::create_directories(fs::path(directory), ec);
  if(ec) {
    r.ok = false;
    r.message = "cannot create " + directory + ": " + ec.message();
    return r;
  }
  auto emit = [&](const std::string& name, auto&& write) {
    if(!r.ok)
      return;
    const std::string path = (fs::path(directory) / name).string();
    std::ofstream out(path, std::ios::binary);
    bool good = bool(out);
    try {
      good = good && write(out);
    } catch(const std::exception& e) {
      r.ok = false;
      r.message = "cannot write " + path + ": " + e.what();
      return;
    }
    out.close();
    if(!good || !out) {
      r.ok = false;
      r.message = "cannot write " + path;
      return;
    }
    r.files.push_back(path);
  };
  if(options.write_obj)
    emit("network.obj", [&](std::ostream& os) { return write_network_obj(os, network, polylines); });
  if(options.write_ply)
    emit("regions.ply", [&](std::ostream& os) { return write_regions_ply(os, network); });
  if(options.write_regions_obj) {
    emit("regions.obj", [&](std::ostream& os) { return write_regions_obj(os, network, "regions.mtl"); });
    emit("regions.mtl", [&](std::ostream& os) { return write_regions_mtl(os, network); });
  }
  if(options.write_svg) {
    emit("network.svg", [&](std::ostream& os) {
      return bool(os << (svg ? svg->render(network, polylines) : render_network_svg(network, options.svg, polylines)));
    });
    for(const Svg_view& v : options.views) {
      Svg_options o = options.svg;
      o.view = v;
      emit(svg_view_file_name(v), [&](std::ostream& os) { return bool(os << render_network_svg(network, o, polylines)); });
    }
  }
  if(options.write_html) {
    std::vector<Network_html_level> levels = options.html_levels;
    if(levels.empty())
      levels.push_back(network_html_level(network, info.dmax_deg,
                                          info.has_summary ? info.summary : summarize_network_topology(network)));
    Network_html_options html = options.html;
    if(html.title.empty())
      html.title = fs::path(info.input_path).filename().string();
    emit("network.html", [&](std::ostream& os) { return write_network_html(os, network, levels, html, polylines); });
  }
  if(options.write_json) {
    Network_json_info with_time = info;
    const double dt = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    auto total = std::find_if(with_time.timings_s.begin(), with_time.timings_s.end(),
                              [](const std::pair<std::string, double>& t) { return t.first == "total"; });
    if(total != with_time.timings_s.end()) {
      total->second += dt;
      with_time.timings_s.insert(total, {"outputs", dt});
    } else {
      with_time.timings_s.emplace_back("outputs", dt);
    }
    emit("network.json", [&](std::ostream& os) { return write_network_json(os, network, with_time, polylines); });
  }
  return r;
}

/// \ingroup PkgFlowRepRef
/// `write_network_outputs()` with the edge-path geometry (no regularized polylines).
template <class PolygonMesh, class VPM, class GT>
Network_outputs_result write_network_outputs(const std::string& directory,
                                             const Curve_network<PolygonMesh, VPM, GT>& network,
                                             const Network_json_info& info,
                                             const Network_outputs_options& options = Network_outputs_options())
{
  using Point = typename Curve_network<PolygonMesh, VPM, GT>::Context::Point_3;
  return write_network_outputs(directory, network, info, options, std::vector<std::vector<Point>>());
}

} // namespace FlowRep
} // namespace CGAL

#endif // CGAL_FLOWREP_IO_WRITE_NETWORK_OUTPUTS_H
