// SPDX-License-Identifier: GPL-3.0-or-later
// Copyright (c) 2026 The FlowRep developers.
#ifndef CGAL_FLOWREP_IO_WRITE_NETWORK_H
#define CGAL_FLOWREP_IO_WRITE_NETWORK_H

/// \file write_network.h
/// \ingroup PkgFlowRepRef
/// The files a user gets from a FlowRep run (pipeline stage 11;
/// doc/design_decisions.md, "Outputs"): `network.obj` (the curves as polylines),
/// `network.json` (the report other tools read; schema in doc/json_schema.md) with
/// its reader, `regions.ply` (the input mesh with a region id and colour per
/// face), and `regions.obj` + `regions.mtl` (the same mesh with one material per
/// region).
///
/// Polylines: every writer takes an optional `std::vector<std::vector<Point_3>>`
/// indexed by *curve id* (the regularized geometry of stage 10). An entry that
/// is missing (the vector is shorter) or has fewer than 2 points falls back to
/// the positions of the curve's edge-path vertices. For a closed curve the
/// polyline does not repeat its first point at the end (a repeated last point
/// equal to the first is dropped).
///
/// Needs nlohmann/json (Debian: nlohmann-json3-dev; CMake target
/// `nlohmann_json::nlohmann_json`).

#include <CGAL/FlowRep/Curve_network.h>
#include <CGAL/FlowRep/Network_summary.h>
#include <CGAL/FlowRep/IO/network_summary_json.h>
#include <CGAL/FlowRep/version.h>
#include <CGAL/FlowRep/internal/network_json_text.h>
#include <CGAL/FlowRep/internal/network_polylines.h>
#include <CGAL/FlowRep/internal/region_colour.h>

#include <CGAL/boost/graph/iterator.h>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <exception>
#include <fstream>
#include <istream>
#include <limits>
#include <locale>
#include <ostream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace CGAL {
namespace FlowRep {

/*!
  \ingroup PkgFlowRepRef
  What `network.json` says besides the network itself (doc/json_schema.md): the
  input summary, the options, the per-stage timings, the vertex numbering of the
  input file, and optionally the region errors.
*/
struct Network_json_info
{
  /// The `input` object, e.g. from `input_summary_json()`. Missing required keys are
  /// filled in: `path` from `input_path`, `vertices` and `faces` from the mesh.
  nlohmann::ordered_json input = nlohmann::ordered_json::object();
  /// Type `std::string`, default empty. The input file, for `input.path` when `input` has none.
  std::string input_path;
  /// Type `double`, degrees, default 20 (thesis §4.1). Written as
  /// `options.dmax_deg`.
  double dmax_deg = 20.0;
  /// More options to record: copied into `options` after `dmax_deg`.
  nlohmann::ordered_json options = nlohmann::ordered_json::object();
  /// Per-stage wall-clock times in seconds, in stage order, written as `timings_s`.
  /// A `total` entry is added (the sum of the others) when none is given.
  std::vector<std::pair<std::string, double>> timings_s;
  /// For every mesh vertex, in `vertices(mesh)` order, its 0-based index in the input
  /// file (`Mesh_read_result::file_vertex_index`). Empty: the identity. When it is not the
  /// identity, every curve also gets `mesh_vertices` (ids in the mesh as read, which is
  /// what `read_network_json()` rebuilds from).
  std::vector<std::size_t> file_vertex_index;
  /// The network summary to write (`summary` and `regions`), e.g. from `summarize_network()`
  /// with the region errors. When `has_summary` is `false`, `summarize_network_topology()`
  /// is used (region errors 0).
  Network_summary summary;
  /// Type `bool`, default `false`. `summary` holds the summary to write.
  bool has_summary = false;
  /// Extra top-level keys (e.g. `reconstruction`), copied after the fixed ones.
  nlohmann::ordered_json extra = nlohmann::ordered_json::object();
  /// Type `std::size_t`, default 5 (`Network_optimizer_options::min_flowline_edges`).
  /// Open flowlines with fewer edges get `"required_fragment": true`: the
  /// optimizer's fragment clean-up keeps them only because removing them would
  /// leave a region at or above d_max. 0: no curve is marked.
  std::size_t min_flowline_edges = 5;
  /// Per curve id, the d_max (degrees) of the coarsest level of a d_max hierarchy that
  /// keeps the curve (`Curve_network_hierarchy::importance_by_curve()`), written as the
  /// curve's `importance_deg`. Ids past its end (or with 0): `dmax_deg` (a single run
  /// is a hierarchy of one level).
  std::vector<double> importance_deg;
};

namespace internal {

/// Mesh vertex -> position in `vertices(mesh)` order (the numbering `write_mesh()` and the PLY writer use).
template <class Network>
std::vector<std::size_t> vertex_order(const Network& network)
{
  const auto& ctx = network.context();
  std::vector<std::size_t> order(ctx.number_of_vertices(), 0);
  std::size_t k = 0;
  for(auto v : vertices(network.mesh()))
    order[ctx.index(v)] = k++;
  return order;
}

/// An ostream set up for lossless, locale-independent numbers.
inline void prepare_stream(std::ostream& os)
{
  os.imbue(std::locale::classic());
  os.precision(17);
}

/// Appends `x` to `out` as `prepare_stream()`'s stream writes it (`%.17g`): the
/// same text, without the stream's per-number formatting cost.
inline void append_number(std::string& out, double x)
{
  char buf[32];
  const auto r = std::to_chars(buf, buf + sizeof buf, x, std::chars_format::general, 17);
  out.append(buf, r.ptr);
}

/// Appends the integer `i` to `out` in decimal.
inline void append_number(std::string& out, long long i)
{
  char buf[24];
  const auto r = std::to_chars(buf, buf + sizeof buf, i);
  out.append(buf, r.ptr);
}

/// Appends the coordinates of `p` as `x y z` (`append_number()` each).
template <class Point>
void append_point(std::string& out, const Point& p)
{
  append_number(out, CGAL::to_double(p.x()));
  out += ' ';
  append_number(out, CGAL::to_double(p.y()));
  out += ' ';
  append_number(out, CGAL::to_double(p.z()));
}

/// Lines formatted into `line`, written to `os` in blocks of about 64 KB.
struct Block_writer
{
  std::ostream& os;
  std::string line;
  void flush_if_full(bool last = false)
  {
    if(last || line.size() > (std::size_t(1) << 16)) {
      os.write(line.data(), std::streamsize(line.size()));
      line.clear();
    }
  }
};

} // namespace internal

/*!
  \ingroup PkgFlowRepRef
  Writes the network as OBJ polylines: for every curve, in increasing id order,
  an object `o trim_<id>` or `o flowline_<id>` with its points (`v`) and one
  2-vertex `l` line per segment, in order along the curve (a closed curve's
  last segment returns to its first point). Two-vertex lines, not one `l` line
  through all the points: Blender's OBJ importer (3.4) keeps only the first
  segment of a longer line. `polylines` as in the file comment of write_network.h.
  \returns `true` if the stream is still good.
*/
template <class PolygonMesh, class VPM, class GT, class Point>
bool write_network_obj(std::ostream& os, const Curve_network<PolygonMesh, VPM, GT>& network,
                       const std::vector<std::vector<Point>>& polylines)
{
  internal::prepare_stream(os);
  const Network_summary s = summarize_network_topology(network);
  os << "# FlowRep " << version_string << " curve network: " << s.curves << " curves (" << s.trim_curves
     << " trim curves, " << s.flowlines << " flowlines)\n";
  std::size_t base = 1;
  for(std::size_t id : network.curve_ids()) {
    const auto& c = network.curve(id);
    const std::vector<Point> pts = internal::curve_polyline(network, id, polylines);
    os << "o " << to_string(c.kind) << '_' << id << '\n';
    for(const Point& p : pts)
      os << "v " << CGAL::to_double(p.x()) << ' ' << CGAL::to_double(p.y()) << ' ' << CGAL::to_double(p.z()) << '\n';
    const std::size_t n = pts.size();
    const std::size_t segments = n < 2 ? 0 : (c.closed ? n : n - 1);
    for(std::size_t i = 0; i < segments; ++i)
      os << "l " << base + i << ' ' << base + (i + 1) % n << '\n';
    base += n;
  }
  return bool(os);
}

/// \ingroup PkgFlowRepRef
/// `write_network_obj()` with the edge-path geometry.
template <class PolygonMesh, class VPM, class GT>
bool write_network_obj(std::ostream& os, const Curve_network<PolygonMesh, VPM, GT>& network)
{
  using Point = typename Curve_network<PolygonMesh, VPM, GT>::Context::Point_3;
  return write_network_obj(os, network, std::vector<std::vector<Point>>());
}

namespace internal {

/// Calls `f(record)` with the `Curve_json_record` of every curve of `network`, by increasing id.
/// \throws std::invalid_argument if `info.file_vertex_index` is neither empty nor one entry per mesh vertex.
template <class PolygonMesh, class VPM, class GT, class Point, class F>
void for_each_curve_json_record(const Curve_network<PolygonMesh, VPM, GT>& network, const Network_json_info& info,
                                const std::vector<std::vector<Point>>& polylines, const F& f)
{
  const std::size_t nv = network.context().number_of_vertices();
  if(!info.file_vertex_index.empty() && info.file_vertex_index.size() != nv)
    throw std::invalid_argument("network_to_json: file_vertex_index has " + std::to_string(info.file_vertex_index.size()) +
                                " entries for " + std::to_string(nv) + " mesh vertices");
  const std::vector<std::size_t> order = vertex_order(network);
  bool identity = true;
  for(std::size_t k = 0; k < info.file_vertex_index.size(); ++k)
    identity = identity && info.file_vertex_index[k] == k;
  auto file_id = [&](std::size_t mesh_id) {
    return info.file_vertex_index.empty() ? mesh_id : info.file_vertex_index[mesh_id];
  };
  for(std::size_t id : network.curve_ids())
    f(curve_json_record(network, id, polylines, order, file_id, identity, info.min_flowline_edges, info.importance_deg,
                        info.dmax_deg));
}

/// `network_to_json()`'s document with the given `curves` and `regions` values.
template <class PolygonMesh, class VPM, class GT>
nlohmann::ordered_json network_json_document(const Curve_network<PolygonMesh, VPM, GT>& network,
                                             const Network_json_info& info, const Network_summary& summary,
                                             nlohmann::ordered_json curves, nlohmann::ordered_json regions)
{
  using json = nlohmann::ordered_json;
  const auto& ctx = network.context();
  json input = info.input.is_object() ? info.input : json::object();
  if(!input.contains("path"))
    input["path"] = info.input_path;
  if(!input.contains("vertices"))
    input["vertices"] = ctx.number_of_vertices();
  if(!input.contains("faces"))
    input["faces"] = ctx.number_of_faces();

  json options = json::object();
  options["dmax_deg"] = info.dmax_deg;
  if(info.options.is_object())
    for(auto it = info.options.begin(); it != info.options.end(); ++it)
      if(it.key() != "dmax_deg")
        options[it.key()] = it.value();

  json timings = json::object();
  double sum = 0;
  bool has_total = false;
  for(const auto& t : info.timings_s) {
    timings[t.first] = t.second;
    if(t.first == "total")
      has_total = true;
    else
      sum += t.second;
  }
  if(!has_total)
    timings["total"] = sum;

  json j = json::object();
  j["schema_version"] = json_schema_version;
  j["flowrep_version"] = version_string;
  j["input"] = std::move(input);
  j["options"] = std::move(options);
  j["curves"] = std::move(curves);
  j["regions"] = std::move(regions);
  j["summary"] = json(nlohmann::json(summary));
  j["timings_s"] = std::move(timings);
  if(info.extra.is_object())
    for(auto it = info.extra.begin(); it != info.extra.end(); ++it)
      if(!j.contains(it.key()))
        j[it.key()] = it.value();
  return j;
}

} // namespace internal

/*!
  \ingroup PkgFlowRepRef
  The `network.json` document of `network` (doc/json_schema.md):
  `schema_version`, `flowrep_version`, `input`, `options`, `curves`, `regions`,
  `summary`, `timings_s`, then the keys of `info.extra`.
  Each curve: `id`, `kind`, `closed`, `strand` (only for flowlines with a strand),
  `vertices` (0-based ids in the input file's vertex order, via
  `info.file_vertex_index`), `mesh_vertices` (ids in `vertices(mesh)` order; only
  when they differ from `vertices`), `length` (of the edge path, model units),
  `regularized` (whether `polyline` is the regularized geometry) and
  `polyline` (`[[x, y, z], ...]`).
  \throws std::invalid_argument if `info.file_vertex_index` is neither empty nor one entry per mesh vertex.
*/
template <class PolygonMesh, class VPM, class GT, class Point>
nlohmann::ordered_json network_to_json(const Curve_network<PolygonMesh, VPM, GT>& network, const Network_json_info& info,
                                       const std::vector<std::vector<Point>>& polylines)
{
  using json = nlohmann::ordered_json;
  json curves = json::array();
  internal::for_each_curve_json_record(network, info, polylines, [&](const internal::Curve_json_record<Point>& r) {
    json jc = json::object();
    jc["id"] = r.id;
    jc["kind"] = r.kind;
    jc["closed"] = r.closed;
    if(r.has_strand)
      jc["strand"] = r.strand;
    if(r.required_fragment)
      jc["required_fragment"] = true;
    jc["vertices"] = r.vertices;
    if(r.has_mesh_vertices)
      jc["mesh_vertices"] = r.mesh_vertices;
    jc["length"] = r.length;
    jc["importance_deg"] = r.importance_deg;
    jc["regularized"] = r.regularized;
    json pl = json::array();
    for(const Point& p : r.polyline)
      pl.push_back(json::array({CGAL::to_double(p.x()), CGAL::to_double(p.y()), CGAL::to_double(p.z())}));
    jc["polyline"] = std::move(pl);
    curves.push_back(std::move(jc));
  });
  const Network_summary summary = info.has_summary ? info.summary : summarize_network_topology(network);
  return internal::network_json_document(network, info, summary, std::move(curves), json(regions_to_json(summary)));
}

/// \ingroup PkgFlowRepRef
/// `network_to_json()` with the edge-path geometry.
template <class PolygonMesh, class VPM, class GT>
nlohmann::ordered_json network_to_json(const Curve_network<PolygonMesh, VPM, GT>& network, const Network_json_info& info)
{
  using Point = typename Curve_network<PolygonMesh, VPM, GT>::Context::Point_3;
  return network_to_json(network, info, std::vector<std::vector<Point>>());
}

/*!
  \ingroup PkgFlowRepRef
  Writes `network_to_json()` to `os`, indented by 2, with a final newline.
  \returns `true` if the stream is still good.
  \throws as `network_to_json()`.
*/
template <class PolygonMesh, class VPM, class GT, class Point>
bool write_network_json(std::ostream& os, const Curve_network<PolygonMesh, VPM, GT>& network, const Network_json_info& info,
                        const std::vector<std::vector<Point>>& polylines)
{
  // network_to_json(...).dump(2), with the curves and regions written as text
  // (internal/network_json_text.h): the document holds a placeholder for each,
  // found as a top-level key (indentation 2 after a newline: nothing nested is).
  using json = nlohmann::ordered_json;
  const char* const placeholder = "\x01";
  const Network_summary summary = info.has_summary ? info.summary : summarize_network_topology(network);
  std::string curves = "[";
  internal::for_each_curve_json_record(network, info, polylines, [&](const internal::Curve_json_record<Point>& r) {
    curves += curves.size() == 1 ? "\n    " : ",\n    ";
    internal::append_curve_json(curves, r, 4);
  });
  curves += curves.size() == 1 ? "]" : "\n  ]";
  std::string regions;
  internal::append_object_array(regions, summary.regions, 2, internal::append_region_json);
  const std::string text = internal::network_json_document(network, info, summary, json(placeholder), json(placeholder)).dump(2);
  const std::string curves_key = "\n  \"curves\": \"\\u0001\"", regions_key = "\n  \"regions\": \"\\u0001\"";
  const std::size_t c = text.find(curves_key), r = text.find(regions_key);
  if(c == std::string::npos || r == std::string::npos || r < c) // cannot happen: the keys are written in this order
    throw std::logic_error("write_network_json: no curves or regions key");
  const std::size_t quoted = 8; // the placeholder as dumped: "\u0001"
  const std::size_t c_value = c + curves_key.size() - quoted, r_value = r + regions_key.size() - quoted;
  os.write(text.data(), std::streamsize(c_value));
  os << curves;
  os.write(text.data() + c_value + quoted, std::streamsize(r_value - (c_value + quoted)));
  os << regions;
  os.write(text.data() + r_value + quoted, std::streamsize(text.size() - (r_value + quoted)));
  os << '\n';
  return bool(os);
}

/// \ingroup PkgFlowRepRef
/// `write_network_json()` with the edge-path geometry.
template <class PolygonMesh, class VPM, class GT>
bool write_network_json(std::ostream& os, const Curve_network<PolygonMesh, VPM, GT>& network, const Network_json_info& info)
{
  using Point = typename Curve_network<PolygonMesh, VPM, GT>::Context::Point_3;
  return write_network_json(os, network, info, std::vector<std::vector<Point>>());
}

/// \ingroup PkgFlowRepRef
/// Why `read_network_json()` failed.
enum class Network_json_read_status
{
  OK = 0,           ///< the network was rebuilt
  PARSE_ERROR,      ///< not JSON, or a required key is missing or has the wrong type
  WRONG_SCHEMA,     ///< `schema_version` is not the one this reader knows (1)
  MESH_MISMATCH,    ///< the document was written for another mesh (vertex count, ids out of range)
  INVALID_CURVE     ///< a curve path is not a valid network curve on this mesh (see `message`)
};

/// \ingroup PkgFlowRepRef
/// The result of `read_network_json()`.
template <class Point>
struct Network_json_read_result
{
  Network_json_read_status status = Network_json_read_status::OK; ///< `OK` on success
  std::string message;                       ///< empty on success; what went wrong and where otherwise
  /// For every curve of the document, in document order, the id it got in the network.
  std::vector<std::size_t> curve_ids;
  /// The `polyline` of each rebuilt curve with `regularized` true, indexed by its *new*
  /// curve id (empty entries otherwise): ready to pass back to the writers.
  std::vector<std::vector<Point>> polylines;
  /// `true` on success.
  bool ok() const { return status == Network_json_read_status::OK; }
};

/*!
  \ingroup PkgFlowRepRef
  Rebuilds the curves of a `network.json` document on the mesh it was written
  for (the mesh as read, i.e. the repaired mesh if the reader repaired it):
  kind, closed flag, strand and vertex path of every curve are added to
  `network` with `add_curve()`, in document order. Vertex ids come from
  `mesh_vertices` when present, else from `vertices` (then the file and mesh
  numberings must agree, `input.vertex_ids_match_file` not `false`), both in
  `vertices(mesh)` order.

  Never throws for a bad document: the status names the cause, and on failure
  no curve is left in `network` (curves added so far are removed again).
*/
template <class PolygonMesh, class VPM, class GT>
Network_json_read_result<typename Curve_network<PolygonMesh, VPM, GT>::Context::Point_3>
read_network_json(const nlohmann::json& j, Curve_network<PolygonMesh, VPM, GT>& network)
{
  using Network = Curve_network<PolygonMesh, VPM, GT>;
  using Point = typename Network::Context::Point_3;
  using Result = Network_json_read_result<Point>;
  using vertex_descriptor = typename Network::vertex_descriptor;
  Result r;
  auto fail = [&r](Network_json_read_status s, std::string m) {
    r.status = s;
    r.message = std::move(m);
    return r;
  };
  std::vector<vertex_descriptor> by_position;
  for(vertex_descriptor v : vertices(network.mesh()))
    by_position.push_back(v);

  std::vector<typename Network::Curve> parsed;
  std::vector<std::vector<Point>> parsed_polylines;
  try {
    if(!j.is_object() || !j.contains("schema_version") || !j["schema_version"].is_number_integer())
      return fail(Network_json_read_status::PARSE_ERROR, "no integer \"schema_version\"");
    if(j["schema_version"].get<int>() != json_schema_version)
      return fail(Network_json_read_status::WRONG_SCHEMA,
                  "schema_version " + j["schema_version"].dump() + ", expected " + std::to_string(json_schema_version));
    bool ids_match_file = true;
    if(j.contains("input") && j["input"].is_object()) {
      const auto& in = j["input"];
      if(in.contains("vertices") && in["vertices"].is_number_integer() &&
         in["vertices"].get<long long>() != (long long)(by_position.size()))
        return fail(Network_json_read_status::MESH_MISMATCH,
                    "input.vertices is " + in["vertices"].dump() + ", the mesh has " + std::to_string(by_position.size()));
      if(in.contains("vertex_ids_match_file") && in["vertex_ids_match_file"].is_boolean())
        ids_match_file = in["vertex_ids_match_file"].get<bool>();
    }
    if(!j.contains("curves") || !j["curves"].is_array())
      return fail(Network_json_read_status::PARSE_ERROR, "no \"curves\" array");
    std::size_t index = 0;
    for(const auto& jc : j["curves"]) {
      const std::string where = "curves[" + std::to_string(index++) + "]: ";
      if(!jc.is_object() || !jc.contains("kind") || !jc["kind"].is_string() || !jc.contains("closed") ||
         !jc["closed"].is_boolean())
        return fail(Network_json_read_status::PARSE_ERROR, where + "needs a string \"kind\" and a boolean \"closed\"");
      typename Network::Curve c;
      const std::string kind = jc["kind"].get<std::string>();
      if(kind == "trim")
        c.kind = Curve_kind::TRIM;
      else if(kind == "flowline")
        c.kind = Curve_kind::FLOWLINE;
      else
        return fail(Network_json_read_status::PARSE_ERROR, where + "unknown kind \"" + kind + "\"");
      c.closed = jc["closed"].get<bool>();
      if(jc.contains("strand") && jc["strand"].is_number_integer() && jc["strand"].get<long long>() >= 0)
        c.strand = std::size_t(jc["strand"].get<long long>());
      const char* key = jc.contains("mesh_vertices") ? "mesh_vertices" : "vertices";
      if(std::string(key) == "vertices" && !ids_match_file)
        return fail(Network_json_read_status::MESH_MISMATCH,
                    where + "the file's vertex ids do not match the mesh and there is no \"mesh_vertices\"");
      if(!jc.contains(key) || !jc[key].is_array())
        return fail(Network_json_read_status::PARSE_ERROR, where + "no \"" + key + "\" array");
      for(const auto& jv : jc[key]) {
        if(!jv.is_number_integer() || jv.get<long long>() < 0)
          return fail(Network_json_read_status::PARSE_ERROR, where + "vertex id " + jv.dump() + " is not a non-negative integer");
        const std::size_t k = std::size_t(jv.get<long long>());
        if(k >= by_position.size())
          return fail(Network_json_read_status::MESH_MISMATCH,
                      where + "vertex id " + std::to_string(k) + " >= " + std::to_string(by_position.size()));
        c.vertices.push_back(by_position[k]);
      }
      std::vector<Point> pl;
      const bool regularized = jc.contains("regularized") && jc["regularized"].is_boolean() && jc["regularized"].get<bool>();
      if(regularized && jc.contains("polyline") && jc["polyline"].is_array()) {
        for(const auto& jp : jc["polyline"]) {
          if(!jp.is_array() || jp.size() != 3 || !jp[0].is_number() || !jp[1].is_number() || !jp[2].is_number())
            return fail(Network_json_read_status::PARSE_ERROR, where + "a polyline point is not [x, y, z]");
          pl.emplace_back(jp[0].get<double>(), jp[1].get<double>(), jp[2].get<double>());
        }
      }
      parsed.push_back(std::move(c));
      parsed_polylines.push_back(std::move(pl));
    }
  } catch(const std::exception& e) {
    return fail(Network_json_read_status::PARSE_ERROR, e.what());
  }

  for(std::size_t i = 0; i < parsed.size(); ++i) {
    try {
      const std::size_t id = network.add_curve(parsed[i]);
      r.curve_ids.push_back(id);
      if(r.polylines.size() <= id)
        r.polylines.resize(id + 1);
      r.polylines[id] = std::move(parsed_polylines[i]);
    } catch(const std::exception& e) {
      for(std::size_t id : r.curve_ids)
        network.remove_curve(id);
      r.curve_ids.clear();
      r.polylines.clear();
      return fail(Network_json_read_status::INVALID_CURVE, "curves[" + std::to_string(i) + "]: " + e.what());
    }
  }
  return r;
}

/*!
  \ingroup PkgFlowRepRef
  Parses `is` as JSON and calls `read_network_json()`; a syntax error gives
  `Network_json_read_status::PARSE_ERROR`. Never throws for bad input.
*/
template <class PolygonMesh, class VPM, class GT>
Network_json_read_result<typename Curve_network<PolygonMesh, VPM, GT>::Context::Point_3>
read_network_json(std::istream& is, Curve_network<PolygonMesh, VPM, GT>& network)
{
  nlohmann::json j = nlohmann::json::parse(is, nullptr, false);
  if(j.is_discarded()) {
    Network_json_read_result<typename Curve_network<PolygonMesh, VPM, GT>::Context::Point_3> r;
    r.status = Network_json_read_status::PARSE_ERROR;
    r.message = "not valid JSON";
    return r;
  }
  return read_network_json(j, network);
}

/*!
  \ingroup PkgFlowRepRef
  Writes `regions.ply`: the mesh (ASCII PLY, vertices in `vertices(mesh)` order,
  faces in `faces(mesh)` order) with, per face, the property `region` (the
  network's region id, the `id` of the `regions` array of `network.json`) and a
  colour `red`, `green`, `blue`. Colours are deterministic: the k-th region
  (in increasing id order) gets the k-th colour of a golden-ratio hue sequence.
  \returns `true` if the stream is still good.
*/
template <class PolygonMesh, class VPM, class GT>
bool write_regions_ply(std::ostream& os, const Curve_network<PolygonMesh, VPM, GT>& network)
{
  internal::prepare_stream(os);
  const auto& ctx = network.context();
  const PolygonMesh& mesh = network.mesh();
  const std::vector<std::size_t> order = internal::vertex_order(network);
  const std::vector<std::size_t> rids = network.region_ids();
  std::size_t max_degree = 0;
  for(auto f : faces(mesh))
    max_degree = (std::max)(max_degree, std::size_t(CGAL::halfedges_around_face(halfedge(f, mesh), mesh).size()));
  os << "ply\nformat ascii 1.0\n"
     << "comment FlowRep " << version_string << " regions: per-face region id (as in network.json) and colour\n"
     << "element vertex " << ctx.number_of_vertices() << "\n"
     << "property double x\nproperty double y\nproperty double z\n"
     << "element face " << ctx.number_of_faces() << "\n"
     << "property list " << (max_degree > 255 ? "int" : "uchar") << " int vertex_indices\n"
     << "property int region\nproperty uchar red\nproperty uchar green\nproperty uchar blue\n"
     << "end_header\n";
  internal::Block_writer out{os, {}};
  std::string& line = out.line;
  for(auto v : vertices(mesh)) {
    internal::append_point(line, ctx.point(v));
    line += '\n';
    out.flush_if_full();
  }
  std::vector<std::size_t> ids;
  for(auto f : faces(mesh)) {
    ids.clear();
    for(auto v : CGAL::vertices_around_face(halfedge(f, mesh), mesh))
      ids.push_back(order[ctx.index(v)]);
    internal::append_number(line, (long long)(ids.size()));
    for(std::size_t i : ids) {
      line += ' ';
      internal::append_number(line, (long long)(i));
    }
    const std::size_t r = network.region_of(f);
    const std::size_t rank = std::size_t(std::lower_bound(rids.begin(), rids.end(), r) - rids.begin());
    const auto col = internal::region_colour(rank);
    line += ' ';
    internal::append_number(line, r == Curve_network<PolygonMesh, VPM, GT>::null_region ? -1 : (long long)(r));
    for(int c = 0; c < 3; ++c) {
      line += ' ';
      internal::append_number(line, (long long)(col[c]));
    }
    line += '\n';
    out.flush_if_full();
  }
  out.flush_if_full(true);
  return bool(os);
}

namespace internal {

/// The material name of region `r` in `regions.obj` / `regions.mtl`.
template <class Network>
std::string region_material(std::size_t r)
{
  return r == Network::null_region ? std::string("region_none") : "region_" + std::to_string(r);
}

/// Appends `x` in [0, 1] with 6 decimals (a colour channel of an MTL file).
inline void append_channel(std::string& out, double x)
{
  char buf[16];
  const auto r = std::to_chars(buf, buf + sizeof buf, x, std::chars_format::fixed, 6);
  out.append(buf, r.ptr);
}

} // namespace internal

/*!
  \ingroup PkgFlowRepRef
  Writes `regions.obj`: the mesh as an OBJ file (vertices in `vertices(mesh)`
  order, faces in `faces(mesh)` order, as in `regions.ply`) that gives every
  face the material of its region, `usemtl region_<id>` (the `id` of the
  `regions` array of `network.json`; `region_none` for a face without region),
  from the material library `mtl_file_name` (`write_regions_mtl()`). For
  viewers that ignore per-face colours of PLY files (Blender).
  \returns `true` if the stream is still good.
*/
template <class PolygonMesh, class VPM, class GT>
bool write_regions_obj(std::ostream& os, const Curve_network<PolygonMesh, VPM, GT>& network,
                       const std::string& mtl_file_name = "regions.mtl")
{
  using Network = Curve_network<PolygonMesh, VPM, GT>;
  internal::prepare_stream(os);
  const auto& ctx = network.context();
  const PolygonMesh& mesh = network.mesh();
  const std::vector<std::size_t> order = internal::vertex_order(network);
  os << "# FlowRep " << version_string << " regions: " << network.number_of_regions()
     << " regions, one material each (colours as regions.ply)\n"
     << "mtllib " << mtl_file_name << "\no regions\n";
  internal::Block_writer out{os, {}};
  std::string& line = out.line;
  for(auto v : vertices(mesh)) {
    line += "v ";
    internal::append_point(line, ctx.point(v));
    line += '\n';
    out.flush_if_full();
  }
  std::size_t current = 0;
  bool first = true;
  for(auto f : faces(mesh)) {
    const std::size_t r = network.region_of(f);
    if(first || r != current) {
      line += "usemtl " + internal::region_material<Network>(r) + '\n';
      current = r;
      first = false;
    }
    line += 'f';
    for(auto v : CGAL::vertices_around_face(halfedge(f, mesh), mesh)) {
      line += ' ';
      internal::append_number(line, (long long)(order[ctx.index(v)] + 1));
    }
    line += '\n';
    out.flush_if_full();
  }
  out.flush_if_full(true);
  return bool(os);
}

/*!
  \ingroup PkgFlowRepRef
  Writes `regions.mtl`, the material library of `write_regions_obj()`: one
  material `region_<id>` per region in increasing id order (and `region_none`
  when a face has no region), whose diffuse colour `Kd` is the face colour of
  that region in `regions.ply`.
  \returns `true` if the stream is still good.
*/
template <class PolygonMesh, class VPM, class GT>
bool write_regions_mtl(std::ostream& os, const Curve_network<PolygonMesh, VPM, GT>& network)
{
  using Network = Curve_network<PolygonMesh, VPM, GT>;
  internal::prepare_stream(os);
  const std::vector<std::size_t> rids = network.region_ids();
  bool unlabelled = false;
  for(auto f : faces(network.mesh()))
    unlabelled = unlabelled || network.region_of(f) == Network::null_region;
  std::string text = "# FlowRep " + std::string(version_string) + " region materials: Kd = the colour of the region in regions.ply\n";
  auto material = [&text](const std::string& name, std::size_t rank) {
    const auto col = internal::region_colour(rank);
    text += "newmtl " + name + "\nKd";
    for(int c = 0; c < 3; ++c) {
      text += ' ';
      internal::append_channel(text, double(col[c]) / 255.0);
    }
    text += '\n';
  };
  for(std::size_t k = 0; k < rids.size(); ++k)
    material(internal::region_material<Network>(rids[k]), k);
  if(unlabelled) // regions.ply: a face without region takes the colour after the last region's
    material(internal::region_material<Network>(Network::null_region), rids.size());
  os << text;
  return bool(os);
}

} // namespace FlowRep
} // namespace CGAL

#endif // CGAL_FLOWREP_IO_WRITE_NETWORK_H
