// SPDX-License-Identifier: GPL-3.0-or-later
// Copyright (c) 2026 The FlowRep developers.
#ifndef CGAL_FLOWREP_IO_WRITE_NETWORK_HTML_H
#define CGAL_FLOWREP_IO_WRITE_NETWORK_HTML_H

/// \file write_network_html.h
/// \ingroup PkgFlowRepRef
/// `network.html`: the interactive viewer (doc/manual.md, "The interactive viewer";
/// doc/design_decisions.md, "The interactive viewer"). One self-contained page that works from
/// `file://` without network access: three.js (version `internal::three_js_version`, MIT) and
/// the viewer's code are embedded, the mesh and the curves are base64 typed arrays in a JSON
/// block. The page shows the shaded mesh, trims dark and flowlines coloured, a d_max slider
/// over the levels it is given, region colours on demand, the curve under the pointer and the
/// d_c of a clicked region.

#include <CGAL/FlowRep/Curve_network.h>
#include <CGAL/FlowRep/Network_summary.h>
#include <CGAL/FlowRep/IO/internal/viewer_assets.h>  // generated: cmake/FlowRepViewerAssets.cmake
#include <CGAL/FlowRep/internal/network_polylines.h>
#include <CGAL/FlowRep/internal/region_colour.h>
#include <CGAL/FlowRep/version.h>

#include <CGAL/boost/graph/iterator.h>
#include <CGAL/number_utils.h>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <ostream>
#include <stdexcept>
#include <string>
#include <unordered_map>
#include <utility>
#include <vector>

namespace CGAL {
namespace FlowRep {

/// \ingroup PkgFlowRepRef
/// One density level of the viewer: its d_max, the curves visible there and its regions.
struct Network_html_level
{
  double dmax_deg = 20.0;            ///< the level's d_max, degrees
  std::vector<std::size_t> curves;   ///< ids (in the written network) of the curves visible at this level
  /// Region id of every face, in `faces(mesh)` order; -1: no region. Empty: the regions of the
  /// written network.
  std::vector<long long> face_region;
  /// Per region: `id`, `faces` and its d_c `error_deg` (shown when the region is clicked).
  std::vector<Region_summary> regions;
};

/// \ingroup PkgFlowRepRef
/// Options of `write_network_html()`.
struct Network_html_options
{
  /// Type `std::size_t`, default 300000: above this many faces the page omits the shaded mesh
  /// and draws its boundary and feature edges instead (and says so).
  std::size_t face_budget = 300000;
  /// Type `double`, degrees, default 40: the dihedral angle above which an edge is a feature
  /// edge (drawn instead of the mesh above the face budget).
  double feature_angle_deg = 40.0;
  std::string title;                 ///< shown on the page, e.g. the input file name
  /// Per curve id, the coarsest d_max (degrees) at which the curve survives; NaN or absent:
  /// unknown (not shown).
  std::vector<double> importance_deg;
  /// Index into the levels of the level shown first (when the URL has no `#dmax=`).
  std::size_t initial_level = 0;
};

/// \ingroup PkgFlowRepRef
/// The level of `network` itself: all its curves and its regions, with the d_c of `summary`
/// (by region id; regions missing there get d_c 0).
template <class PolygonMesh, class VPM, class GT>
Network_html_level network_html_level(const Curve_network<PolygonMesh, VPM, GT>& network, double dmax_deg,
                                      const Network_summary& summary)
{
  Network_html_level level;
  level.dmax_deg = dmax_deg;
  level.curves = network.curve_ids();
  std::unordered_map<std::size_t, const Region_summary*> by_id;
  for(const Region_summary& r : summary.regions)
    by_id[r.id] = &r;
  for(std::size_t r : network.region_ids()) {
    auto it = by_id.find(r);
    Region_summary rs = it != by_id.end() ? *it->second : Region_summary();
    rs.id = r;
    rs.faces = network.faces_of_region(r).size();
    level.regions.push_back(rs);
  }
  return level;
}

namespace internal {

/// FNV-1a (32 bits) of `bytes`: the page checks every embedded array against it.
inline std::uint32_t fnv1a(const std::string& bytes)
{
  std::uint32_t h = 2166136261u;
  for(unsigned char c : bytes) {
    h ^= c;
    h *= 16777619u;
  }
  return h;
}

inline std::string base64(const std::string& bytes)
{
  static const char* digits = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  out.reserve((bytes.size() + 2) / 3 * 4);
  for(std::size_t i = 0; i < bytes.size(); i += 3) {
    const std::size_t n = (std::min)(std::size_t(3), bytes.size() - i);
    std::uint32_t v = std::uint32_t((unsigned char)bytes[i]) << 16;
    if(n > 1)
      v |= std::uint32_t((unsigned char)bytes[i + 1]) << 8;
    if(n > 2)
      v |= std::uint32_t((unsigned char)bytes[i + 2]);
    out += digits[(v >> 18) & 63];
    out += digits[(v >> 12) & 63];
    out += n > 1 ? digits[(v >> 6) & 63] : '=';
    out += n > 2 ? digits[v & 63] : '=';
  }
  return out;
}

/// Little-endian bytes of 32-bit values, as a Float32Array / Uint32Array / Int32Array reads them.
class Typed_array_writer
{
public:
  void push_u32(std::uint32_t v)
  {
    for(int k = 0; k < 4; ++k)
      bytes_ += char((v >> (8 * k)) & 0xff);
  }
  void push_i32(std::int32_t v) { push_u32(std::uint32_t(v)); }
  void push_f32(double x)
  {
    const float f = float(x);
    std::uint32_t v;
    std::memcpy(&v, &f, sizeof v);
    push_u32(v);
  }
  template <class Point>
  void push_point(const Point& p)
  {
    push_f32(CGAL::to_double(p.x()));
    push_f32(CGAL::to_double(p.y()));
    push_f32(CGAL::to_double(p.z()));
  }
  /// `{"type", "count", "fnv1a", "base64"}`: what the page decodes.
  nlohmann::ordered_json to_json(const char* type) const
  {
    nlohmann::ordered_json j;
    j["type"] = type;
    j["count"] = bytes_.size() / 4;
    j["fnv1a"] = fnv1a(bytes_);
    j["base64"] = base64(bytes_);
    return j;
  }

private:
  std::string bytes_;
};

/// Writes the chunks of one embedded file (cmake/FlowRepViewerAssets.cmake).
inline void write_chunks(std::ostream& os, const char* const* chunks)
{
  for(; *chunks; ++chunks)
    os << *chunks;
}

template <class Vector>
Vector polygon_normal(const std::vector<Vector>& pts)
{
  // Newell's method: the area-weighted normal of a (possibly non-planar) polygon.
  double x = 0, y = 0, z = 0;
  for(std::size_t i = 0; i < pts.size(); ++i) {
    const Vector& a = pts[i];
    const Vector& b = pts[(i + 1) % pts.size()];
    x += (a.y() - b.y()) * (a.z() + b.z());
    y += (a.z() - b.z()) * (a.x() + b.x());
    z += (a.x() - b.x()) * (a.y() + b.y());
  }
  const double n = std::sqrt(x * x + y * y + z * z);
  return n > 0 ? Vector(x / n, y / n, z / n) : Vector(0, 0, 0);
}

} // namespace internal

/*!
  \ingroup PkgFlowRepRef
  Writes `network.html`, the interactive viewer of `network` (doc/manual.md, "The interactive
  viewer"), to `os`.

  `levels` lists the density levels of the d_max slider (at least one; e.g.
  `network_html_level(network, d_max, summary)` for the network itself); each names the ids of
  its visible curves among those of `network`, whose geometry is `polylines` (indexed by curve
  id; empty entries fall back to the edge paths, as in write_network.h). The page opens on
  `options.initial_level`, or on the level its URL names with `#dmax=<d>`: the level with the
  largest d_max not above `d`, or the finest level when `d` is below every level. Once drawn,
  the page's title is `flowrep <d_max>° <n> curves` (the level shown, its visible curves).

  Embedded per curve: id, kind, closed, length (of the edge path, as in `network.json`),
  importance (when known) and polyline; per level: d_max, the visible curves, the region of
  every face and each region's d_c and colour (the colours of `regions.ply`). With more faces
  than `options.face_budget` the mesh is replaced by its boundary and feature edges.

  \throws std::invalid_argument when `levels` is empty, names a curve `network` does not have,
  or has a `face_region` whose size is not the number of faces.
  \returns `true` if the stream is still good.
*/
template <class PolygonMesh, class VPM, class GT, class Point>
bool write_network_html(std::ostream& os, const Curve_network<PolygonMesh, VPM, GT>& network,
                        const std::vector<Network_html_level>& levels, const Network_html_options& options,
                        const std::vector<std::vector<Point>>& polylines)
{
  using json = nlohmann::ordered_json;
  using Network = Curve_network<PolygonMesh, VPM, GT>;
  if(levels.empty())
    throw std::invalid_argument("write_network_html: no level to show");
  const auto& ctx = network.context();
  const PolygonMesh& mesh = network.mesh();
  const std::size_t nf = ctx.number_of_faces();
  const bool omit_mesh = nf > options.face_budget;

  json data;
  data["flowrep_version"] = version_string;
  data["three_js_version"] = internal::three_js_version;
  data["title"] = options.title;
  data["vertices"] = ctx.number_of_vertices();
  data["faces"] = nf;
  data["face_budget"] = options.face_budget;
  data["mesh_omitted"] = omit_mesh;

  // The mesh: vertex positions, its faces fanned into triangles, and the face of each triangle.
  internal::Typed_array_writer positions, triangles, triangle_face, feature_edges;
  std::vector<double> box{std::numeric_limits<double>::max(), std::numeric_limits<double>::max(),
                          std::numeric_limits<double>::max(), std::numeric_limits<double>::lowest(),
                          std::numeric_limits<double>::lowest(), std::numeric_limits<double>::lowest()};
  std::vector<typename Network::Context::Point_3> by_index(ctx.number_of_vertices());
  for(auto v : vertices(mesh)) {
    const auto& p = ctx.point(v);
    by_index[ctx.index(v)] = p;  // the triangles below refer to ctx.index()
    const double c[3] = {CGAL::to_double(p.x()), CGAL::to_double(p.y()), CGAL::to_double(p.z())};
    for(int k = 0; k < 3; ++k) {
      box[k] = (std::min)(box[k], c[k]);
      box[3 + k] = (std::max)(box[3 + k], c[k]);
    }
  }
  if(!omit_mesh)
    for(const auto& p : by_index)
      positions.push_point(p);
  data["bbox"] = ctx.number_of_vertices() > 0 ? json(box) : json(std::vector<double>(6, 0.0));
  std::size_t feature_count = 0;
  if(!omit_mesh) {
    std::uint32_t k = 0;
    for(auto f : faces(mesh)) {
      std::vector<std::uint32_t> ids;
      for(auto v : CGAL::vertices_around_face(halfedge(f, mesh), mesh))
        ids.push_back(std::uint32_t(ctx.index(v)));
      for(std::size_t i = 1; i + 1 < ids.size(); ++i) {
        triangles.push_u32(ids[0]);
        triangles.push_u32(ids[i]);
        triangles.push_u32(ids[i + 1]);
        triangle_face.push_u32(k);
      }
      ++k;
    }
  } else {
    // Above the face budget: the boundary edges and the edges sharper than feature_angle_deg.
    struct V3 {
      double a[3];
      V3(double x, double y, double z) : a{x, y, z} {}
      double x() const { return a[0]; }
      double y() const { return a[1]; }
      double z() const { return a[2]; }
    };
    auto face_normal = [&](auto f) {
      std::vector<V3> pts;
      for(auto v : CGAL::vertices_around_face(halfedge(f, mesh), mesh)) {
        const auto& p = ctx.point(v);
        pts.emplace_back(CGAL::to_double(p.x()), CGAL::to_double(p.y()), CGAL::to_double(p.z()));
      }
      return internal::polygon_normal(pts);
    };
    const double cos_limit = std::cos(options.feature_angle_deg * 3.14159265358979323846 / 180.0);
    for(auto e : edges(mesh)) {
      const auto h = halfedge(e, mesh);
      const auto f0 = face(h, mesh), f1 = face(opposite(h, mesh), mesh);
      bool keep = f0 == boost::graph_traits<PolygonMesh>::null_face() ||
                  f1 == boost::graph_traits<PolygonMesh>::null_face();
      if(!keep) {
        const V3 n0 = face_normal(f0), n1 = face_normal(f1);
        keep = n0.x() * n1.x() + n0.y() * n1.y() + n0.z() * n1.z() < cos_limit;
      }
      if(keep && feature_count < options.face_budget) {
        feature_edges.push_point(ctx.point(source(h, mesh)));
        feature_edges.push_point(ctx.point(target(h, mesh)));
        ++feature_count;
      }
    }
  }
  data["positions"] = positions.to_json("f32");
  data["triangles"] = triangles.to_json("u32");
  data["triangle_face"] = triangle_face.to_json("u32");
  data["feature_edges"] = feature_edges.to_json("f32");

  // The curves: every curve of a level, with its polyline in one array.
  std::vector<std::size_t> ids;
  for(const Network_html_level& l : levels)
    for(std::size_t id : l.curves) {
      if(!network.has_curve(id))
        throw std::invalid_argument("write_network_html: level " + std::to_string(l.dmax_deg) + " names curve " +
                                    std::to_string(id) + ", which the network does not have");
      ids.push_back(id);
    }
  std::sort(ids.begin(), ids.end());
  ids.erase(std::unique(ids.begin(), ids.end()), ids.end());
  internal::Typed_array_writer points;
  json curves = json::array();
  std::uint32_t first = 0;
  for(std::size_t id : ids) {
    const auto& c = network.curve(id);
    const std::vector<Point> pts = internal::curve_polyline(network, id, polylines);
    std::vector<typename Network::Context::Point_3> path;
    for(auto v : c.vertices)
      path.push_back(ctx.point(v));
    for(const Point& p : pts)
      points.push_point(p);
    json jc;
    jc["id"] = id;
    jc["kind"] = to_string(c.kind);
    jc["closed"] = c.closed;
    jc["length"] = internal::polyline_length(path, c.closed);
    if(id < options.importance_deg.size() && std::isfinite(options.importance_deg[id]))
      jc["importance_deg"] = options.importance_deg[id];
    jc["first"] = first;
    jc["count"] = pts.size();
    first += std::uint32_t(pts.size());
    curves.push_back(std::move(jc));
  }
  data["curve_points"] = points.to_json("f32");
  data["curves"] = std::move(curves);

  // The levels: visible curves, the region of each face, and each region's d_c and colour.
  json jl = json::array();
  for(const Network_html_level& l : levels) {
    if(!l.face_region.empty() && l.face_region.size() != nf)
      throw std::invalid_argument("write_network_html: level " + std::to_string(l.dmax_deg) + " has " +
                                  std::to_string(l.face_region.size()) + " face regions for " + std::to_string(nf) +
                                  " faces");
    internal::Typed_array_writer face_region;
    if(!omit_mesh) {
      if(l.face_region.empty())
        for(auto f : faces(mesh)) {
          const std::size_t r = network.region_of(f);
          face_region.push_i32(r == Network::null_region ? -1 : std::int32_t(r));
        }
      else
        for(long long r : l.face_region)
          face_region.push_i32(std::int32_t(r));
    }
    std::vector<Region_summary> regions = l.regions;
    std::sort(regions.begin(), regions.end(),
              [](const Region_summary& a, const Region_summary& b) { return a.id < b.id; });
    json jr = json::array();
    double max_dc = 0;
    for(std::size_t rank = 0; rank < regions.size(); ++rank) {
      const auto col = internal::region_colour(rank);  // as regions.ply: the k-th region by id
      jr.push_back({{"id", regions[rank].id},
                    {"faces", regions[rank].faces},
                    {"d_c_deg", regions[rank].error_deg},
                    {"colour", {col[0], col[1], col[2]}}});
      max_dc = (std::max)(max_dc, regions[rank].error_deg);
    }
    std::vector<std::size_t> visible = l.curves;
    std::sort(visible.begin(), visible.end());
    visible.erase(std::unique(visible.begin(), visible.end()), visible.end());
    jl.push_back({{"dmax_deg", l.dmax_deg},
                  {"curves", visible},
                  {"max_d_c_deg", max_dc},
                  {"face_region", face_region.to_json("i32")},
                  {"regions", std::move(jr)}});
  }
  data["levels"] = std::move(jl);
  data["initial_level"] = (std::min)(options.initial_level, levels.size() - 1);
  data["feature_edges_count"] = feature_count;

  // JSON inside <script>: a '<' can only be in a string, where \u003c means the same.
  std::string text = data.dump();
  std::string safe;
  safe.reserve(text.size());
  for(char ch : text)
    safe += ch == '<' ? std::string("\\u003c") : std::string(1, ch);

  os << "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n"
     << "<meta name=\"viewport\" content=\"width=device-width, initial-scale=1\">\n"
     << "<meta name=\"generator\" content=\"FlowRep " << version_string << ", three.js "
     << internal::three_js_version << "\">\n<title>flowrep</title>\n</head>\n<body>\n"
     << "<noscript>This viewer needs JavaScript and WebGL.</noscript>\n"
     << "<script type=\"application/json\" id=\"flowrep-data\">" << safe << "</script>\n"
     << "<!-- three.js " << internal::three_js_version
     << " (https://threejs.org), MIT licence, Copyright 2010-2024 three.js authors -->\n"
     ;
  // The modules, as text: the page imports each from a blob: URL (network_viewer.js).
  const std::pair<const char*, const char* const*> modules[] = {
      {"three", internal::three_js_chunks},
      {"orbit-controls", internal::orbit_controls_js_chunks},
      {"line-segments-geometry", internal::line_segments_geometry_js_chunks},
      {"line-material", internal::line_material_js_chunks},
      {"line-segments2", internal::line_segments2_js_chunks}};
  for(const auto& m : modules) {
    os << "<script type=\"text/plain\" id=\"flowrep-" << m.first << "\">";
    internal::write_chunks(os, m.second);
    os << "</script>\n";
  }
  os << "<script type=\"module\">\n";
  internal::write_chunks(os, internal::network_viewer_js_chunks);
  os << "</script>\n</body>\n</html>\n";
  return bool(os);
}

/// \ingroup PkgFlowRepRef
/// `write_network_html()` with the edge-path geometry (no regularized polylines).
template <class PolygonMesh, class VPM, class GT>
bool write_network_html(std::ostream& os, const Curve_network<PolygonMesh, VPM, GT>& network,
                        const std::vector<Network_html_level>& levels,
                        const Network_html_options& options = Network_html_options())
{
  using Point = typename Curve_network<PolygonMesh, VPM, GT>::Context::Point_3;
  return write_network_html(os, network, levels, options, std::vector<std::vector<Point>>());
}

} // namespace FlowRep
} // namespace CGAL

#endif // CGAL_FLOWREP_IO_WRITE_NETWORK_HTML_H
