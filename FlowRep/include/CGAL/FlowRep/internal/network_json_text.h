// SPDX-License-Identifier: GPL-3.0-or-later
// Copyright (c) 2026 The FlowRep developers.
#ifndef CGAL_FLOWREP_INTERNAL_NETWORK_JSON_TEXT_H
#define CGAL_FLOWREP_INTERNAL_NETWORK_JSON_TEXT_H

// network.json's large arrays (`curves`, `regions`) as text, byte for byte what
// nlohmann::ordered_json::dump(2) writes for them, without building a JSON value
// per number (pipeline stage 11, doc/design_decisions.md, "Outputs"): the curves'
// vertex ids and polylines are most of the file, and one value per number made
// writing a level's network.json dearer than its levels' removals. Not part of the API.

#include <CGAL/FlowRep/Curve_network.h>
#include <CGAL/FlowRep/Network_summary.h>
#include <CGAL/FlowRep/internal/network_polylines.h>

#include <CGAL/number_utils.h>

#include <nlohmann/json.hpp>

#include <array>
#include <charconv>
#include <cmath>
#include <cstddef>
#include <string>
#include <vector>

namespace CGAL {
namespace FlowRep {
namespace internal {

/// One entry of network.json's `curves` (doc/json_schema.md), the values `network_to_json()` writes.
template <class Point>
struct Curve_json_record
{
  std::size_t id = 0;
  const char* kind = "";
  bool closed = false;
  bool has_strand = false;
  std::size_t strand = 0;
  bool required_fragment = false;
  std::vector<std::size_t> vertices;      // ids in the input file's vertex order
  bool has_mesh_vertices = false;         // the file's order is not `vertices(mesh)`'s
  std::vector<std::size_t> mesh_vertices; // ids in `vertices(mesh)` order
  double length = 0;
  double importance_deg = 0;
  bool regularized = false;
  std::vector<Point> polyline;
};

/// The record of curve `id`: `order` is `vertex_order(network)`, `file_id` maps a
/// `vertices(mesh)` position to the file's vertex id, `identity` whether it is the identity.
template <class Network, class Point, class FileId>
Curve_json_record<Point> curve_json_record(const Network& network, std::size_t id,
                                           const std::vector<std::vector<Point>>& polylines,
                                           const std::vector<std::size_t>& order, const FileId& file_id, bool identity,
                                           std::size_t min_flowline_edges, const std::vector<double>& importance_deg,
                                           double dmax_deg)
{
  const auto& ctx = network.context();
  const auto& c = network.curve(id);
  Curve_json_record<Point> r;
  r.id = id;
  r.kind = to_string(c.kind);
  r.closed = c.closed;
  r.has_strand = c.kind == Curve_kind::FLOWLINE && c.strand != std::size_t(-1);
  r.strand = c.strand;
  r.required_fragment = c.kind == Curve_kind::FLOWLINE && !c.closed && c.number_of_edges() < min_flowline_edges;
  r.polyline = curve_polyline(network, id, polylines, &r.regularized);
  std::vector<Point> path;
  path.reserve(c.vertices.size());
  r.vertices.reserve(c.vertices.size());
  r.mesh_vertices.reserve(c.vertices.size());
  for(auto v : c.vertices) {
    const std::size_t m = order[ctx.index(v)];
    r.vertices.push_back(file_id(m));
    r.mesh_vertices.push_back(m);
    path.push_back(ctx.point(v));
  }
  r.has_mesh_vertices = !identity;
  r.length = polyline_length(path, c.closed);
  r.importance_deg = id < importance_deg.size() && importance_deg[id] > 0 ? importance_deg[id] : dmax_deg;
  return r;
}

/// Appends JSON text as nlohmann's serializer writes it with `dump(2)`.
struct Json_text
{
  std::string& out;

  void indent(std::size_t n) { out.append(n, ' '); }
  /// `"key": ` at indentation `n`; `key` needs no escaping.
  void key(const char* k, std::size_t n)
  {
    indent(n);
    out += '"';
    out += k;
    out += "\": ";
  }
  void value(bool b) { out += b ? "true" : "false"; }
  void value(std::size_t i)
  {
    char buf[24];
    const auto r = std::to_chars(buf, buf + sizeof buf, i);
    out.append(buf, r.ptr);
  }
  /// nlohmann's number text: `null` when not finite, else its shortest round-trip digits.
  void value(double x)
  {
    if(!std::isfinite(x)) {
      out += "null";
      return;
    }
    char buf[64];
    const char* end = nlohmann::detail::to_chars(buf, buf + sizeof buf, x);
    out.append(buf, std::size_t(end - buf));
  }
  void value(const char* s) { out += nlohmann::ordered_json(s).dump(); }
  /// An array of numbers, the array's own line at indentation `n`.
  template <class Numbers>
  void array(const Numbers& a, std::size_t n)
  {
    if(a.empty()) {
      out += "[]";
      return;
    }
    out += "[\n";
    for(std::size_t i = 0; i < a.size(); ++i) {
      if(i > 0)
        out += ",\n";
      indent(n + 2);
      value(a[i]);
    }
    out += '\n';
    indent(n);
    out += ']';
  }
  /// `"key": value` at indentation `n`, after a `,\n` unless it is the first.
  template <class T>
  void member(const char* k, const T& v, std::size_t n, bool first = false)
  {
    if(!first)
      out += ",\n";
    key(k, n);
    value(v);
  }
};

/// Appends curve record `r` as an object whose braces are at indentation `n`.
template <class Point>
void append_curve_json(std::string& out, const Curve_json_record<Point>& r, std::size_t n)
{
  Json_text t{out};
  out += "{\n";
  t.member("id", r.id, n + 2, true);
  t.member("kind", r.kind, n + 2);
  t.member("closed", r.closed, n + 2);
  if(r.has_strand)
    t.member("strand", r.strand, n + 2);
  if(r.required_fragment)
    t.member("required_fragment", true, n + 2);
  out += ",\n";
  t.key("vertices", n + 2);
  t.array(r.vertices, n + 2);
  if(r.has_mesh_vertices) {
    out += ",\n";
    t.key("mesh_vertices", n + 2);
    t.array(r.mesh_vertices, n + 2);
  }
  t.member("length", r.length, n + 2);
  t.member("importance_deg", r.importance_deg, n + 2);
  t.member("regularized", r.regularized, n + 2);
  out += ",\n";
  t.key("polyline", n + 2);
  if(r.polyline.empty())
    out += "[]";
  else {
    out += "[\n";
    for(std::size_t i = 0; i < r.polyline.size(); ++i) {
      if(i > 0)
        out += ",\n";
      t.indent(n + 4);
      const Point& p = r.polyline[i];
      t.array(std::array<double, 3>{CGAL::to_double(p.x()), CGAL::to_double(p.y()), CGAL::to_double(p.z())}, n + 4);
    }
    out += '\n';
    t.indent(n + 2);
    out += ']';
  }
  out += '\n';
  t.indent(n);
  out += '}';
}

/// Appends an array of objects, one `append(out, element, n + 2)` each, whose brackets are at indentation `n`.
template <class Range, class Append>
void append_object_array(std::string& out, const Range& elements, std::size_t n, const Append& append)
{
  if(elements.empty()) {
    out += "[]";
    return;
  }
  out += "[\n";
  bool first = true;
  for(const auto& e : elements) {
    if(!first)
      out += ",\n";
    first = false;
    out.append(n + 2, ' ');
    append(out, e, n + 2);
  }
  out += '\n';
  out.append(n, ' ');
  out += ']';
}

/// Appends one entry of `regions` (`to_json(Region_summary)`: a `nlohmann::json` object,
/// so its keys come sorted) as an object whose braces are at indentation `n`.
inline void append_region_json(std::string& out, const Region_summary& r, std::size_t n)
{
  Json_text t{out};
  out += "{\n";
  t.member("error_deg", r.error_deg, n + 2, true);
  t.member("faces", r.faces, n + 2);
  t.member("fallback", r.used_fallback, n + 2);
  t.member("id", r.id, n + 2);
  out += '\n';
  t.indent(n);
  out += '}';
}

} // namespace internal
} // namespace FlowRep
} // namespace CGAL

#endif // CGAL_FLOWREP_INTERNAL_NETWORK_JSON_TEXT_H
