// SPDX-License-Identifier: GPL-3.0-or-later
// Copyright (c) 2026 The FlowRep developers.
#ifndef CGAL_FLOWREP_IO_RENDER_SVG_H
#define CGAL_FLOWREP_IO_RENDER_SVG_H

/// \file render_svg.h
/// \ingroup PkgFlowRepRef
/// Line drawings of a curve network (pipeline stage 11; doc/design_decisions.md,
/// "Outputs"): the network seen from a general viewpoint with its hidden parts
/// removed, the way the thesis shows its results (Figs. 1.1, 8.1).
///
/// The view is an orthographic projection along the direction given by an
/// azimuth and an elevation (z is up). Visibility: each curve segment is cut
/// into samples about `sample_spacing` mean edge lengths apart; a sample is
/// visible when a ray from its closest point on the mesh (offset by
/// `visibility_offset` towards the viewer) towards the viewer hits no face of
/// the mesh (CGAL AABB tree of the fan-triangulated faces). Where visibility
/// changes between two samples, the transition is located by bisection.

#include <CGAL/FlowRep/Curve_network.h>
#include <CGAL/FlowRep/internal/network_polylines.h>
#include <CGAL/FlowRep/internal/hidden_line_visibility.h>
#include <CGAL/FlowRep/internal/region_colour.h>
#include <CGAL/FlowRep/internal/worker_pool.h>
#include <CGAL/FlowRep/version.h>

#include <CGAL/boost/graph/iterator.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <fstream>
#include <limits>
#include <locale>
#include <map>
#include <ostream>
#include <sstream>
#include <string>
#include <vector>

namespace CGAL {
namespace FlowRep {

/// \ingroup PkgFlowRepRef
/// A viewpoint: the direction from the object towards the viewer.
struct Svg_view
{
  /// Type `double`, degrees, default 45. Angle in the xy plane from the +x axis towards +y.
  double azimuth_deg = 45.0;
  /// Type `double`, degrees, default 30. Angle above the xy plane (z is up), in [-90, 90].
  double elevation_deg = 30.0;
};

/// \ingroup PkgFlowRepRef
/// Options of `render_network_svg()`. Lengths in SVG user units (pixels) unless stated.
struct Svg_options
{
  Svg_view view;                       ///< the viewpoint; default: a 3/4 view from above
  double width = 800;                  ///< Type `double`, default 800: page width
  double height = 800;                 ///< Type `double`, default 800: page height
  double margin = 24;                  ///< Type `double`, default 24: free border around the drawing
  bool remove_hidden = true;           ///< Type `bool`, default `true`: hidden-line removal
  bool silhouette = true;              ///< Type `bool`, default `true`: draw the mesh silhouette and boundary
  /// Type `double`, in mean edge lengths, default 0.5: distance between visibility samples.
  double sample_spacing = 0.5;
  /// Type `double`, in mean edge lengths, default 0.01: ray start offset towards the viewer.
  double visibility_offset = 0.01;
  /// Type `int`, default 5: bisection steps locating a visibility change between two samples.
  int transition_bisections = 5;
  double trim_width = 2.2;                   ///< Type `double`, default 2.2: trim curve stroke width
  std::string trim_color = "#1a1a1a";        ///< Type `std::string`, default `#1a1a1a`: trim curve colour
  double flowline_width = 1.1;               ///< Type `double`, default 1.1: flowline stroke width
  /// Per curve id, its importance in degrees (`Curve_network_hierarchy::importance_by_curve()`).
  /// When the flowlines drawn differ in importance, a flowline's stroke width grows linearly
  /// from `flowline_width` (least important) to `flowline_width × (1 + importance_width_gain)`
  /// (most important). Empty: every flowline `flowline_width`.
  std::vector<double> importance_deg;
  double importance_width_gain = 1.5;        ///< Type `double`, default 1.5: see `importance_deg`
  std::string flowline_color = "#3d6fb0";    ///< Type `std::string`, default `#3d6fb0`: flowline colour
  /// Type `bool`, default `false`: colour flowlines by strand (a fixed 8-colour palette) instead of `flowline_color`.
  bool color_flowlines_by_strand = false;
  double silhouette_width = 0.8;             ///< Type `double`, default 0.8: silhouette stroke width
  std::string silhouette_color = "#c4c4c4";  ///< Type `std::string`, default `#c4c4c4`: silhouette colour
  std::string background = "#ffffff";       ///< Type `std::string`, default white; empty: transparent
  /// Type `bool`, default `false`: fill every region (cycle) with its colour, the colour it has
  /// in `regions.ply` (write_regions_ply()), under the curves.
  bool fill_regions = false;
  int decimals = 2;                          ///< Type `int`, default 2 (0 to 6): decimals of the coordinates
  /// Type `unsigned`, default 1: threads that run the hidden-line tests (the silhouette and
  /// each curve are drawn apart, each from its own start); the drawing does not depend on it.
  unsigned threads = 1;
};

/*!
  \ingroup PkgFlowRepRef
  Parses a view given as `"AZIMUTH,ELEVATION"` in degrees (e.g. `"30,20"`, the
  form of `flowrep --view`; spaces around the numbers are allowed; the decimal
  point is `.` whatever the locale). The elevation must be in [-90, 90], both
  numbers finite.
  \returns `true` and sets `view` on success; `false` (leaving `view` alone) otherwise.
*/
inline bool parse_svg_view(const std::string& text, Svg_view& view)
{
  const std::size_t comma = text.find(',');
  if(comma == std::string::npos || text.find(',', comma + 1) != std::string::npos)
    return false;
  auto number = [](const std::string& t, double& x) {
    std::istringstream is(t);
    is.imbue(std::locale::classic());
    is >> x;
    if(is.fail())
      return false;
    is >> std::ws;
    return is.eof() && std::isfinite(x);
  };
  double az = 0, el = 0;
  if(!number(text.substr(0, comma), az) || !number(text.substr(comma + 1), el) || el < -90 || el > 90)
    return false;
  view.azimuth_deg = az;
  view.elevation_deg = el;
  return true;
}

/*!
  \ingroup PkgFlowRepRef
  The orthographic projection of an `Svg_view`, scaled and centred so that a
  set of points (the mesh vertices in `render_network_svg()`) fits the page
  inside the margin. Page coordinates: x to the right, y down.
*/
class Svg_projection
{
public:
  /// A 2D page point.
  using Point_2d = std::array<double, 2>;
  /// A 3D point or vector.
  using Point_3d = std::array<double, 3>;

  /// Projection for `view` fitting `points` into a `width` x `height` page with `margin`.
  Svg_projection(const Svg_view& view, const std::vector<Point_3d>& points, double width, double height, double margin)
  {
    const double deg = std::acos(-1.0) / 180.0;
    const double az = view.azimuth_deg * deg, el = view.elevation_deg * deg;
    m_d = {{std::cos(el) * std::cos(az), std::cos(el) * std::sin(az), std::sin(el)}};
    m_r = {{-std::sin(az), std::cos(az), 0.0}};
    m_u = {{-std::sin(el) * std::cos(az), -std::sin(el) * std::sin(az), std::cos(el)}};
    double x0 = std::numeric_limits<double>::max(), y0 = x0, x1 = -x0, y1 = -x0;
    for(const Point_3d& p : points) {
      const double x = dot(p, m_r), y = -dot(p, m_u);
      x0 = (std::min)(x0, x); x1 = (std::max)(x1, x);
      y0 = (std::min)(y0, y); y1 = (std::max)(y1, y);
    }
    if(points.empty()) {
      x0 = y0 = -1;
      x1 = y1 = 1;
    }
    const double dx = (std::max)(x1 - x0, 1e-300), dy = (std::max)(y1 - y0, 1e-300);
    const double aw = (std::max)(width - 2 * margin, 1.0), ah = (std::max)(height - 2 * margin, 1.0);
    m_scale = (std::min)(aw / dx, ah / dy);
    m_ox = 0.5 * width - m_scale * 0.5 * (x0 + x1);
    m_oy = 0.5 * height - m_scale * 0.5 * (y0 + y1);
  }

  /// The page position of `p`.
  Point_2d to_page(const Point_3d& p) const { return {{m_ox + m_scale * dot(p, m_r), m_oy - m_scale * dot(p, m_u)}}; }
  /// Unit vector from the object towards the viewer.
  const Point_3d& eye_direction() const { return m_d; }
  /// Page units per model unit.
  double scale() const { return m_scale; }

private:
  static double dot(const Point_3d& a, const Point_3d& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
  Point_3d m_d{}, m_r{}, m_u{};
  double m_scale = 1, m_ox = 0, m_oy = 0;
};

namespace internal {

/// Locale-independent fixed-point formatting ("-0.00" printed as "0.00").
inline std::string format_fixed(double x, int decimals)
{
  decimals = std::clamp(decimals, 0, 6);
  if(!std::isfinite(x))
    x = 0;
  long long scale = 1;
  for(int i = 0; i < decimals; ++i)
    scale *= 10;
  const long long q = std::llround(x * double(scale));
  const bool neg = q < 0;
  const unsigned long long a = static_cast<unsigned long long>(neg ? -q : q);
  std::string s = neg ? "-" : "";
  s += std::to_string(a / static_cast<unsigned long long>(scale));
  if(decimals > 0) {
    std::string frac = std::to_string(a % static_cast<unsigned long long>(scale));
    s += '.' + std::string(std::size_t(decimals) - frac.size(), '0') + frac;
  }
  return s;
}

/// Collects the visible parts of 3D polylines as page-space runs.
template <class Tester>
class Svg_path_builder
{
public:
  using P3 = std::array<double, 3>;
  using P2 = std::array<double, 2>;

  Svg_path_builder(const Svg_projection& proj, const Tester& tester, double spacing, int bisections)
      : m_proj(proj), m_tester(tester), m_spacing(spacing), m_bisections(bisections)
  {
  }

  /// Starts the closest-point searches of the next segments at mesh vertex `v`
  /// (a vertex near them: that of the first polyline point).
  template <class Vertex>
  void start_near(Vertex v)
  {
    m_hint = m_tester.hint_at(v);
  }

  /// Adds the visible part of segment ab.
  void add_segment(const P3& a, const P3& b)
  {
    const double len = std::sqrt(sq(b[0] - a[0]) + sq(b[1] - a[1]) + sq(b[2] - a[2]));
    const std::size_t n = (std::max)(std::size_t(1), std::size_t(std::ceil(len / m_spacing - 1e-9)));
    // a polyline's segments chain: the visibility of a is that found for the previous end
    bool vprev = m_has_last && a == m_last ? m_last_visible : m_tester.visible(a, m_hint);
    for(std::size_t k = 0; k < n; ++k) {
      const double t0 = double(k) / double(n), t1 = double(k + 1) / double(n);
      const bool vnext = m_tester.visible(lerp(a, b, t1), m_hint);
      if(vprev && vnext) {
        add_piece(lerp(a, b, t0), lerp(a, b, t1));
      } else if(vprev != vnext) {
        double lo = t0, hi = t1; // visibility at lo is vprev, at hi is vnext
        for(int i = 0; i < m_bisections; ++i) {
          const double mid = 0.5 * (lo + hi);
          (m_tester.visible(lerp(a, b, mid), m_hint) == vprev ? lo : hi) = mid;
        }
        if(vprev)
          add_piece(lerp(a, b, t0), lerp(a, b, lo));
        else
          add_piece(lerp(a, b, hi), lerp(a, b, t1));
      }
      vprev = vnext;
    }
    m_has_last = true;
    m_last = b;
    m_last_visible = vprev;
  }

  /// Ends the current run (the next piece starts a new subpath).
  void break_run() { m_open = false; }

  const std::vector<std::vector<P2>>& runs() const { return m_runs; }

private:
  static double sq(double x) { return x * x; }
  static P3 lerp(const P3& a, const P3& b, double t)
  {
    if(t <= 0)
      return a; // exact ends, so that consecutive segments chain into one run
    if(t >= 1)
      return b;
    return {{a[0] + t * (b[0] - a[0]), a[1] + t * (b[1] - a[1]), a[2] + t * (b[2] - a[2])}};
  }

  void add_piece(const P3& a, const P3& b)
  {
    const P2 pa = m_proj.to_page(a), pb = m_proj.to_page(b);
    if(!m_open || m_runs.back().back() != pa) {
      m_runs.push_back({pa});
      m_open = true;
    }
    m_runs.back().push_back(pb);
  }

  const Svg_projection& m_proj;
  const Tester& m_tester;
  typename Tester::Hint m_hint; // where the next closest-point search starts
  double m_spacing;
  int m_bisections;
  bool m_open = false;
  bool m_has_last = false; // m_last: the end of the last segment added, m_last_visible its visibility
  P3 m_last{};
  bool m_last_visible = false;
  std::vector<std::vector<P2>> m_runs;
};

/// The SVG `d` attribute of page-space runs: "M x y L x y ..." per run.
inline std::string svg_path_data(const std::vector<std::vector<std::array<double, 2>>>& runs, int decimals)
{
  std::string d;
  for(const auto& run : runs) {
    for(std::size_t i = 0; i < run.size(); ++i) {
      if(!d.empty())
        d += ' ';
      d += (i == 0 ? 'M' : 'L');
      d += format_fixed(run[i][0], decimals) + ' ' + format_fixed(run[i][1], decimals);
    }
  }
  return d;
}

inline std::string xml_escape(const std::string& s)
{
  std::string o;
  for(char c : s) {
    switch(c) {
      case '&': o += "&amp;"; break;
      case '<': o += "&lt;"; break;
      case '>': o += "&gt;"; break;
      case '"': o += "&quot;"; break;
      default: o += c;
    }
  }
  return o;
}

inline const char* strand_color(std::size_t strand)
{
  static const char* palette[8] = {"#3d6fb0", "#c0504d", "#4f9a59", "#8064a2", "#d08a2e", "#2f9fa8", "#a0527c", "#6b7a2f"};
  return strand == std::size_t(-1) ? nullptr : palette[strand % 8];
}

/// "#rrggbb" of the k-th region colour.
inline std::string region_colour_hex(std::size_t k)
{
  static const char* digits = "0123456789abcdef";
  std::string s = "#";
  for(unsigned char c : region_colour(k)) {
    s += digits[c >> 4];
    s += digits[c & 15];
  }
  return s;
}

/// The `g id="regions"` group: the front-facing faces filled with their region's colour,
/// painted back to front (painter's algorithm on the face centroids); consecutive faces
/// of one region share a `path`.
template <class Network>
void write_svg_regions(std::ostream& os, const Network& network, const Svg_projection& proj, int dec)
{
  const auto& ctx = network.context();
  const auto& mesh = network.mesh();
  const auto& e = proj.eye_direction();
  const std::vector<std::size_t> rids = network.region_ids();
  struct Face_item
  {
    double depth;
    std::size_t rank;
    std::vector<std::array<double, 2>> corners;
  };
  std::vector<Face_item> items;
  for(auto f : faces(mesh)) {
    const auto n = ctx.face_normal(f);
    const std::size_t r = network.region_of(f);
    if(CGAL::to_double(n.x()) * e[0] + CGAL::to_double(n.y()) * e[1] + CGAL::to_double(n.z()) * e[2] <= 0 ||
       !network.has_region(r))
      continue;
    Face_item it{0.0, std::size_t(std::lower_bound(rids.begin(), rids.end(), r) - rids.begin()), {}};
    for(auto v : CGAL::vertices_around_face(halfedge(f, mesh), mesh)) {
      const auto p = to_array(ctx.point(v));
      it.depth += p[0] * e[0] + p[1] * e[1] + p[2] * e[2];
      it.corners.push_back(proj.to_page(p));
    }
    it.depth /= double((std::max)(std::size_t(1), it.corners.size()));
    items.push_back(std::move(it));
  }
  std::stable_sort(items.begin(), items.end(), [](const Face_item& a, const Face_item& b) { return a.depth < b.depth; });
  os << "<g id=\"regions\" stroke-width=\"0.6\" stroke-linejoin=\"round\">\n";
  for(std::size_t i = 0; i < items.size();) {
    const std::size_t rank = items[i].rank;
    std::string d;
    for(; i < items.size() && items[i].rank == rank; ++i)
      d += (d.empty() ? "" : " ") + svg_path_data({items[i].corners}, dec) + " Z";
    const std::string c = region_colour_hex(rank);
    os << "<path fill=\"" << c << "\" stroke=\"" << c << "\" d=\"" << d << "\"/>\n";
  }
  os << "</g>\n";
}

/// The projection of the drawings of networks on `ctx`: fits the mesh vertices to the page.
template <class Context>
Svg_projection svg_projection_of(const Context& ctx, const Svg_options& options)
{
  std::vector<Svg_projection::Point_3d> pts;
  for(auto v : vertices(ctx.mesh()))
    pts.push_back(to_array(ctx.point(v)));
  return Svg_projection(options.view, pts, options.width, options.height, options.margin);
}

} // namespace internal

/*!
  \ingroup PkgFlowRepRef
  The projection `render_network_svg()` uses for `network` and `options`
  (fits the mesh vertices to the page). Tests use it to locate points in the drawing.
*/
template <class PolygonMesh, class VPM, class GT>
Svg_projection svg_projection(const Curve_network<PolygonMesh, VPM, GT>& network, const Svg_options& options)
{
  return internal::svg_projection_of(network.context(), options);
}

/*!
  \ingroup PkgFlowRepRef
  Draws curve networks of one mesh as SVG documents (strings) following one
  `Svg_options`, as `render_network_svg()` does. What does not depend on the
  network is computed once: the hidden-line tester (an AABB tree of the mesh),
  the projection and the silhouette; and the visible runs of a curve are kept
  by curve id and reused when a later network has a curve of that id with the
  same kind, closedness and geometry. The nested levels of a d_max hierarchy
  share their curves (doc/design_decisions.md, "d_max hierarchy"), so drawing
  all of them costs little more than drawing the finest one. Each document is
  exactly what `render_network_svg()` gives for that network.

  \pre every network drawn lies on `ctx`, which outlives the renderer.
*/
template <class PolygonMesh, class VPM = CGAL::Default, class GT = CGAL::Default>
class Svg_renderer
{
public:
  using Network = Curve_network<PolygonMesh, VPM, GT>; ///< the networks drawn
  using Context = typename Network::Context;          ///< their mesh context

  /// Prepares the drawings of networks on `ctx` with `options`.
  Svg_renderer(const Context& ctx, const Svg_options& options)
      : m_ctx(ctx), m_options(options), m_proj(internal::svg_projection_of(ctx, options)),
        m_h((std::max)(double(CGAL::to_double(ctx.mean_edge_length())), 1e-300)),
        m_tester(ctx, m_proj.eye_direction(), options.visibility_offset * m_h, options.remove_hidden),
        m_spacing((std::max)(options.sample_spacing, 1e-3) * m_h), m_dec(std::clamp(options.decimals, 0, 6))
  {}

  /// The SVG document of `network` (see `render_network_svg()`); `polylines` as there.
  template <class Point>
  std::string render(const Network& network, const std::vector<std::vector<Point>>& polylines)
  {
    const Svg_options& options = m_options;
    const int dec = m_dec;
    const std::string W = internal::format_fixed(options.width, dec), H = internal::format_fixed(options.height, dec);

    std::ostringstream os;
    os << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
       << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << W << "\" height=\"" << H << "\" viewBox=\"0 0 " << W
       << ' ' << H << "\">\n"
       << "<!-- FlowRep " << version_string << " curve network: orthographic view, azimuth "
       << internal::format_fixed(options.view.azimuth_deg, 2) << " deg, elevation "
       << internal::format_fixed(options.view.elevation_deg, 2) << " deg"
       << (options.remove_hidden ? ", hidden lines removed" : "") << " -->\n";
    if(!options.background.empty())
      os << "<rect x=\"0\" y=\"0\" width=\"" << W << "\" height=\"" << H << "\" fill=\""
         << internal::xml_escape(options.background) << "\"/>\n";
    if(options.fill_regions)
      internal::write_svg_regions(os, network, m_proj, dec);

    // the curves, flowlines first, then trims (drawn last, on top), with their geometry
    std::vector<std::size_t> drawn;
    for(const Curve_kind kind : {Curve_kind::FLOWLINE, Curve_kind::TRIM})
      for(std::size_t id : network.curve_ids())
        if(network.curve(id).kind == kind)
          drawn.push_back(id);
    std::vector<Drawn_curve> shapes(drawn.size());
    std::vector<std::size_t> to_draw; // indices into `drawn` whose runs are not kept yet
    for(std::size_t k = 0; k < drawn.size(); ++k) {
      const auto& c = network.curve(drawn[k]);
      Drawn_curve& s = shapes[k];
      s.kind = c.kind;
      s.closed = c.closed;
      s.has_start = !c.vertices.empty();
      if(s.has_start)
        s.start = c.vertices.front();
      for(const Point& q : internal::curve_polyline(network, drawn[k], polylines))
        s.points.push_back(internal::to_array(q));
      const auto it = m_curves.find(drawn[k]);
      if(it != m_curves.end() && it->second.same_shape(s))
        s.path_data = it->second.path_data;
      else
        to_draw.push_back(k);
    }
    // task 0: the silhouette (once), task 1 + j: the runs of curve drawn[to_draw[j]]
    const bool need_silhouette = options.silhouette && !m_has_silhouette;
    internal::Worker_pool pool((std::max)(1u, options.threads));
    pool.parallel_for(to_draw.size() + 1, [&](std::size_t j) {
      if(j == 0) {
        if(need_silhouette)
          m_silhouette = silhouette_data();
      } else
        shapes[to_draw[j - 1]].path_data = curve_data(shapes[to_draw[j - 1]]);
    });
    m_has_silhouette = m_has_silhouette || need_silhouette;
    for(std::size_t k : to_draw)
      m_curves[drawn[k]] = shapes[k];

    // the importance range of the flowlines drawn (their stroke width grows with it)
    auto importance = [&](std::size_t id) { return id < options.importance_deg.size() ? options.importance_deg[id] : 0.0; };
    double imp_lo = std::numeric_limits<double>::infinity(), imp_hi = -imp_lo;
    for(std::size_t id : network.curve_ids())
      if(network.curve(id).kind == Curve_kind::FLOWLINE && importance(id) > 0) {
        imp_lo = (std::min)(imp_lo, importance(id));
        imp_hi = (std::max)(imp_hi, importance(id));
      }
    auto curve_element = [&](std::size_t k) {
      const std::size_t id = drawn[k];
      if(shapes[k].path_data.empty())
        return std::string(); // nothing visible
      const auto& c = network.curve(id);
      const bool trim = c.kind == Curve_kind::TRIM;
      std::ostringstream es;
      es << "<path id=\"" << to_string(c.kind) << '_' << id << '"';
      const char* sc = trim || !options.color_flowlines_by_strand ? nullptr : internal::strand_color(c.strand);
      if(sc)
        es << " stroke=\"" << sc << '"';
      if(!trim && imp_hi > imp_lo && importance(id) > 0)
        es << " stroke-width=\""
           << internal::format_fixed(options.flowline_width * (1.0 + options.importance_width_gain *
                                                                          (importance(id) - imp_lo) / (imp_hi - imp_lo)),
                                     2)
           << '"';
      es << " d=\"" << shapes[k].path_data << "\"/>\n";
      return es.str();
    };

    if(options.silhouette) {
      os << "<g id=\"silhouette\" fill=\"none\" stroke=\"" << internal::xml_escape(options.silhouette_color)
         << "\" stroke-width=\"" << internal::format_fixed(options.silhouette_width, 2)
         << "\" stroke-linecap=\"round\" stroke-linejoin=\"round\">\n";
      if(!m_silhouette.empty())
        os << "<path d=\"" << m_silhouette << "\"/>\n";
      os << "</g>\n";
    }
    std::size_t k = 0;
    for(const Curve_kind kind : {Curve_kind::FLOWLINE, Curve_kind::TRIM}) {
      const bool trim = kind == Curve_kind::TRIM;
      os << "<g id=\"" << (trim ? "trims" : "flowlines") << "\" fill=\"none\" stroke=\""
         << internal::xml_escape(trim ? options.trim_color : options.flowline_color) << "\" stroke-width=\""
         << internal::format_fixed(trim ? options.trim_width : options.flowline_width, 2)
         << "\" stroke-linecap=\"round\" stroke-linejoin=\"round\">\n";
      for(; k < drawn.size() && network.curve(drawn[k]).kind == kind; ++k)
        os << curve_element(k);
      os << "</g>\n";
    }
    os << "</svg>\n";
    return os.str();
  }

  /// `render()` with the edge-path geometry.
  std::string render(const Network& network)
  {
    return render(network, std::vector<std::vector<typename Context::Point_3>>());
  }

private:
  using Tester = internal::Visibility_tester<Context>;
  using Builder = internal::Svg_path_builder<Tester>;
  using P3 = std::array<double, 3>;

  /// A curve as drawn: what its visible runs depend on, and their path data.
  struct Drawn_curve
  {
    Curve_kind kind = Curve_kind::FLOWLINE;
    bool closed = false;
    bool has_start = false;
    typename Context::vertex_descriptor start{}; // where the closest-point searches start
    std::vector<P3> points;
    std::string path_data; // empty: nothing visible
    bool same_shape(const Drawn_curve& o) const
    {
      return kind == o.kind && closed == o.closed && has_start == o.has_start && (!has_start || start == o.start) &&
             points == o.points;
    }
  };

  /// The silhouette's path data: mesh edges between a front- and a back-facing face, and border edges.
  std::string silhouette_data() const
  {
    const auto& mesh = m_ctx.mesh();
    const auto& e = m_proj.eye_direction();
    auto front = [&](typename Context::face_descriptor f) {
      const auto n = m_ctx.face_normal(f);
      return CGAL::to_double(n.x()) * e[0] + CGAL::to_double(n.y()) * e[1] + CGAL::to_double(n.z()) * e[2] > 0;
    };
    Builder b(m_proj, m_tester, m_spacing, m_options.transition_bisections);
    for(auto ed : edges(mesh)) {
      const auto hd = halfedge(ed, mesh);
      const auto f1 = face(hd, mesh), f2 = face(opposite(hd, mesh), mesh);
      const bool border = f1 == boost::graph_traits<PolygonMesh>::null_face() ||
                          f2 == boost::graph_traits<PolygonMesh>::null_face();
      if(!border && front(f1) == front(f2))
        continue;
      b.start_near(source(hd, mesh));
      b.add_segment(internal::to_array(m_ctx.point(source(hd, mesh))), internal::to_array(m_ctx.point(target(hd, mesh))));
    }
    return b.runs().empty() ? std::string() : internal::svg_path_data(b.runs(), m_dec);
  }

  /// The path data of the visible runs of curve `s`.
  std::string curve_data(const Drawn_curve& s) const
  {
    Builder b(m_proj, m_tester, m_spacing, m_options.transition_bisections);
    if(s.has_start)
      b.start_near(s.start);
    const std::size_t n = s.points.size();
    const std::size_t ne = n < 2 ? 0 : (s.closed ? n : n - 1);
    for(std::size_t i = 0; i < ne; ++i)
      b.add_segment(s.points[i], s.points[(i + 1) % n]);
    return b.runs().empty() ? std::string() : internal::svg_path_data(b.runs(), m_dec);
  }

  const Context& m_ctx;
  Svg_options m_options;
  Svg_projection m_proj;
  double m_h;
  Tester m_tester;
  double m_spacing;
  int m_dec;
  bool m_has_silhouette = false;
  std::string m_silhouette;
  std::map<std::size_t, Drawn_curve> m_curves; // by curve id: the last shape drawn with that id
};

/*!
  \ingroup PkgFlowRepRef
  Draws `network` as an SVG document (a string) following `options`.

  Structure (stable, so that tools and tests can read it): a background
  `rect` (unless `background` is empty), then, with `fill_regions`, the group
  `g id="regions"` (`path` elements filled with the region colours, no `id`),
  then the groups `g id="silhouette"`
  (one `path`; mesh edges between a front- and a back-facing face, and mesh
  boundary edges; visibility-tested like the curves), `g id="flowlines"` and
  `g id="trims"` (trims drawn last, on top), each curve one `path` with
  `id="trim_<id>"` / `id="flowline_<id>"` holding one `M ... L ...` subpath
  per visible run. A curve with no visible part has no `path`. Coordinates are
  printed with `decimals` fixed decimals, so the output is deterministic.

  `polylines` as in write_network.h: indexed by curve id, empty entries fall
  back to the edge-path geometry. To draw several networks of one mesh, use one
  `Svg_renderer`.
*/
template <class PolygonMesh, class VPM, class GT, class Point>
std::string render_network_svg(const Curve_network<PolygonMesh, VPM, GT>& network, const Svg_options& options,
                               const std::vector<std::vector<Point>>& polylines)
{
  return Svg_renderer<PolygonMesh, VPM, GT>(network.context(), options).render(network, polylines);
}

/// \ingroup PkgFlowRepRef
/// `render_network_svg()` with the edge-path geometry.
template <class PolygonMesh, class VPM, class GT>
std::string render_network_svg(const Curve_network<PolygonMesh, VPM, GT>& network,
                               const Svg_options& options = Svg_options())
{
  using Point = typename Curve_network<PolygonMesh, VPM, GT>::Context::Point_3;
  return render_network_svg(network, options, std::vector<std::vector<Point>>());
}

/// \ingroup PkgFlowRepRef
/// Writes `render_network_svg()` to the file `path`. \returns `true` on success.
template <class PolygonMesh, class VPM, class GT, class Point>
bool write_network_svg(const std::string& path, const Curve_network<PolygonMesh, VPM, GT>& network,
                       const Svg_options& options, const std::vector<std::vector<Point>>& polylines)
{
  std::ofstream out(path, std::ios::binary);
  out << render_network_svg(network, options, polylines);
  out.close();
  return bool(out);
}

/// \ingroup PkgFlowRepRef
/// `write_network_svg()` with the edge-path geometry.
template <class PolygonMesh, class VPM, class GT>
bool write_network_svg(const std::string& path, const Curve_network<PolygonMesh, VPM, GT>& network,
                       const Svg_options& options = Svg_options())
{
  using Point = typename Curve_network<PolygonMesh, VPM, GT>::Context::Point_3;
  return write_network_svg(path, network, options, std::vector<std::vector<Point>>());
}

} // namespace FlowRep
} // namespace CGAL

#endif // CGAL_FLOWREP_IO_RENDER_SVG_H
