// SPDX-License-Identifier: GPL-3.0-or-later
// Copyright (c) 2026 The FlowRep developers.
#ifndef CGAL_FLOWREP_INTERNAL_VIEW_RAY_GRID_H
#define CGAL_FLOWREP_INTERNAL_VIEW_RAY_GRID_H

/// \file view_ray_grid.h
/// The candidates of the drawing's hidden-line rays (doc/design_decisions.md, "A grid
/// of the view for the hidden-line rays"). Every ray of one drawing runs along the eye
/// direction d; in a frame (r, u, d) each ray is nearly a point (x, y) = (r.s, u.s) of
/// the view plane, and only a triangle whose (r, u) shape holds that point, and whose
/// largest d-coordinate is not below the source's, can meet it. A uniform grid over
/// the view plane lists each triangle in the cells its (widened) shape meets; a ray
/// reads the one cell of its point. The widening is a proven bound on the rounding of
/// the frame's coordinates and on the ray's drift away from d (its second point s + d
/// is rounded), so every triangle that the ray meets is among the candidates: the caller
/// runs its exact ray-triangle test on them, and whether one of them is hit is the
/// answer of a tree that runs the same test on the triangles of the boxes it enters.

#include <CGAL/number_utils.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <vector>

namespace CGAL {
namespace FlowRep {
namespace internal {

class View_ray_grid
{
public:
  using P3 = std::array<double, 3>;

  View_ray_grid() = default;

  /// The grid of triangles `corners` (three points each, doubles) for rays from sources
  /// with coordinates of magnitude at most `source_bound` along `eye` (of length about 1).
  /// Empty (every query answered "not here") if the bounds below cannot be given.
  View_ray_grid(const std::vector<std::array<P3, 3>>& corners, const P3& eye, double source_bound)
  {
    const double eps = std::numeric_limits<double>::epsilon();
    const double eye_length = std::sqrt(dot(eye, eye));
    double lc = source_bound;
    for(const auto& t : corners)
      for(const P3& p : t)
        for(double x : p)
          lc = (std::max)(lc, std::abs(x));
    double dmax = 0;
    for(double x : eye)
      dmax = (std::max)(dmax, std::abs(x));
    if(corners.empty() || !(eye_length > 0.99 && eye_length < 1.01) || !(lc < 1e12) || !std::isfinite(lc))
      return;
    m_frame[2] = eye;
    // r: a unit vector across d (from the axis d is least along), u = d x r
    int k = 0;
    for(int i = 1; i < 3; ++i)
      if(std::abs(eye[i]) < std::abs(eye[k]))
        k = i;
    P3 axis = {{0, 0, 0}};
    axis[std::size_t(k)] = 1;
    m_frame[0] = unit(cross(eye, axis));
    m_frame[1] = unit(cross(eye, m_frame[0]));
    // Bounds (each a factor 2 or more above what they bound). A frame coordinate
    // fl(f . p) of a point with |p_i| <= lc is off by at most 3.01 eps |f|_1 lc <= 11 eps lc
    // (|f| <= 1.01): delta. A triangle point X the ray meets is s + t (q - s) with t >= 0,
    // q = fl(s + d), |q_i - s_i - d_i| <= eps (lc + dmax); |X - s| <= 2 sqrt(3) lc and
    // |q - s| >= 1/2, so t <= 7 lc, and f . X = f . s + t (f . d + f . (q - s - d)) with
    // |f . d| <= |fl(f . d)| + 11 eps and |f . (q - s - d)| <= 1.8 eps (lc + dmax).
    const double delta = 11 * eps * lc;
    double drift = 0;
    for(int i = 0; i < 2; ++i)
      drift = (std::max)(drift, 7 * lc * (std::abs(dot(m_frame[std::size_t(i)], eye)) + 11 * eps + 1.8 * eps * (lc + dmax)));
    // fl(f . s) is within 2 delta + drift of the box [min fl(f . a), max fl(f . a)] of a
    // triangle the ray meets; the widening W is twice that (so that the rounding of
    // "box -/+ W" cannot take it back) and the grid's and boxes' coordinates are in doubles.
    m_widening = 2 * (2 * delta + drift) + std::numeric_limits<double>::min();
    m_source_bound = source_bound;
    if(!(m_widening < 1e-6 * lc + 1e-300))
      return;
    // The point fl((r, u) . s) of a ray that meets a triangle is within W / 2 per
    // coordinate (the rounding of the corners and of the point, and the drift), so within
    // W, of the triangle of the computed corners. Each edge test below tolerates W and the rounding of its own
    // evaluation (<= 3 eps (|n_x x| + |n_y y| + |c|) <= 16 eps lc, the normal's own
    // rounding turning the line by about eps: <= 7 eps lc more): the margin M.
    m_margin = m_widening + 64 * eps * lc;
    const double inf = std::numeric_limits<double>::infinity();
    double x0 = inf, x1 = -inf, y0 = inf, y1 = -inf;
    m_triangles.reserve(corners.size());
    std::vector<std::array<std::array<double, 2>, 3>> flat;
    flat.reserve(corners.size());
    for(const auto& t : corners) {
      Triangle tr;
      std::array<std::array<double, 2>, 3> c;
      double top = -inf;
      for(std::size_t v = 0; v < 3; ++v) {
        c[v] = {{dot(m_frame[0], t[v]), dot(m_frame[1], t[v])}};
        top = (std::max)(top, dot(m_frame[2], t[v]));
      }
      tr.top = top + m_widening;
      for(std::size_t i = 0; i < 2; ++i) {
        tr.lo[i] = (std::min)({c[0][i], c[1][i], c[2][i]}) - m_widening;
        tr.hi[i] = (std::max)({c[0][i], c[1][i], c[2][i]}) + m_widening;
      }
      set_edges(c, tr);
      x0 = (std::min)(x0, tr.lo[0]);
      x1 = (std::max)(x1, tr.hi[0]);
      y0 = (std::min)(y0, tr.lo[1]);
      y1 = (std::max)(y1, tr.hi[1]);
      m_triangles.push_back(tr);
      flat.push_back(c);
    }
    // about two cells per triangle, square cells
    const double cell = std::sqrt((std::max)((x1 - x0) * (y1 - y0), 1e-300) / double(2 * corners.size()));
    if(!(cell > 0) || !std::isfinite(cell) || corners.size() >= std::size_t((std::numeric_limits<std::uint32_t>::max)()))
      return;
    m_origin = {{x0, y0}};
    m_cell = cell;
    m_inverse_cell = 1 / cell;
    m_cells[0] = std::size_t(std::clamp(std::ceil((x1 - x0) * m_inverse_cell), 1.0, 4096.0));
    m_cells[1] = std::size_t(std::clamp(std::ceil((y1 - y0) * m_inverse_cell), 1.0, 4096.0));
    // far above the rounding of a cell's bounds and of the clipped x-ranges
    m_cell_slack = 1e-9 * (std::abs(x0) + std::abs(x1) + std::abs(y0) + std::abs(y1) + cell);
    // the triangles of each cell, in their order (a compressed row list)
    std::vector<std::size_t> count(m_cells[0] * m_cells[1] + 1, 0);
    for_each_cell_pair(flat, [&](std::size_t c, std::size_t) { ++count[c + 1]; });
    for(std::size_t c = 1; c < count.size(); ++c)
      count[c] += count[c - 1];
    m_start.assign(count.begin(), count.end());
    m_items.resize(count.back());
    for_each_cell_pair(flat, [&](std::size_t c, std::size_t t) { m_items[count[c]++] = std::uint32_t(t); });
    m_ready = true;
  }

  /// Whether the grid answers for rays from `source`: it does when it is built and the
  /// source's coordinates are within the bound given.
  bool answers_for(const P3& source) const
  {
    if(!m_ready)
      return false;
    for(double x : source)
      if(!(std::abs(x) <= m_source_bound))
        return false;
    return true;
  }

  /// Whether `hit(t)` holds for a candidate t of the ray from `source` along the eye
  /// direction (precondition: `answers_for(source)`): every triangle the ray meets is a
  /// candidate, so with the exact ray-triangle test as `hit`, whether the ray meets a
  /// triangle. Stops at the first hit.
  template <class Hit>
  bool any(const P3& source, Hit&& hit) const
  {
    const double x = dot(m_frame[0], source), y = dot(m_frame[1], source), z = dot(m_frame[2], source);
    const std::size_t c = cell(x, 0) + m_cells[0] * cell(y, 1);
    for(std::size_t i = m_start[c]; i < m_start[c + 1]; ++i) {
      const std::uint32_t t = m_items[i];
      const Triangle& b = m_triangles[t];
      if(z > b.top || x < b.lo[0] || x > b.hi[0] || y < b.lo[1] || y > b.hi[1])
        continue;
      if(b.has_edges && (b.edge[0][0] * x + b.edge[0][1] * y < b.edge[0][2] ||
                         b.edge[1][0] * x + b.edge[1][1] * y < b.edge[1][2] ||
                         b.edge[2][0] * x + b.edge[2][1] * y < b.edge[2][2]))
        continue;
      if(hit(std::size_t(t)))
        return true;
    }
    return false;
  }

private:
  struct Triangle
  {
    std::array<double, 2> lo, hi; // the widened (r, u) box
    double top;                   // the widened largest d-coordinate
    // per edge (n_x, n_y, c - M): the point is beyond the edge by more than M when
    // n . (x, y) < c - M (n the unit normal into the triangle); none for a needle
    std::array<std::array<double, 3>, 3> edge;
    bool has_edges;
  };

  // The inward edge lines of triangle c, unless it is too thin for the side of its third
  // corner to be sure (|(b - a) x (c - a)| at most 1e-12 |b - a| |c - a|, far above its
  // rounding): then its box alone decides.
  void set_edges(const std::array<std::array<double, 2>, 3>& c, Triangle& t) const
  {
    t.has_edges = false;
    const auto cross = [](const std::array<double, 2>& a, const std::array<double, 2>& b, const std::array<double, 2>& p) {
      return (b[0] - a[0]) * (p[1] - a[1]) - (b[1] - a[1]) * (p[0] - a[0]);
    };
    const double area = cross(c[0], c[1], c[2]);
    const double l01 = std::hypot(c[1][0] - c[0][0], c[1][1] - c[0][1]);
    const double l02 = std::hypot(c[2][0] - c[0][0], c[2][1] - c[0][1]);
    if(!(std::abs(area) > 1e-12 * l01 * l02))
      return;
    const double side = area > 0 ? 1.0 : -1.0;
    for(std::size_t k = 0; k < 3; ++k) {
      const auto& a = c[k];
      const auto& b = c[(k + 1) % 3];
      const double l = std::hypot(b[0] - a[0], b[1] - a[1]);
      if(!(l > 0))
        return;
      const double nx = -side * (b[1] - a[1]) / l, ny = side * (b[0] - a[0]) / l;
      t.edge[k] = {{nx, ny, nx * a[0] + ny * a[1] - m_margin}};
    }
    t.has_edges = true;
  }

  static double dot(const P3& a, const P3& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
  static P3 cross(const P3& a, const P3& b)
  {
    return {{a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]}};
  }
  static P3 unit(const P3& v)
  {
    const double l = std::sqrt(dot(v, v));
    return {{v[0] / l, v[1] / l, v[2] / l}};
  }

  // The cell of coordinate v along axis i: monotonic in v (rounding is), so a point in
  // a box is in a cell of the box's range.
  std::size_t cell(double v, int i) const
  {
    const double f = std::floor((v - m_origin[std::size_t(i)]) * m_inverse_cell);
    const double last = double(m_cells[std::size_t(i)] - 1);
    return std::size_t(f > 0 ? (f < last ? f : last) : 0.0);
  }

  // Calls f(cell, t) for every cell that may hold a point within W of triangle t: row by
  // row, the x-range of the triangle in the row's band (widened by W and the slack) by
  // clipping its edges, widened by W and the slack.
  template <class F>
  void for_each_cell_pair(const std::vector<std::array<std::array<double, 2>, 3>>& flat, F&& f) const
  {
    const double pad = m_widening + m_cell_slack;
    for(std::size_t t = 0; t < flat.size(); ++t) {
      const Triangle& b = m_triangles[t];
      const auto& c = flat[t];
      const std::size_t j0 = cell(b.lo[1] - m_cell_slack, 1), j1 = cell(b.hi[1] + m_cell_slack, 1);
      for(std::size_t j = j0; j <= j1; ++j) {
        // the band of the points of row j (the first and the last rows: up to the infinities)
        const double inf = std::numeric_limits<double>::infinity();
        const double ya = j == 0 ? -inf : m_origin[1] + double(j) * m_cell - pad;
        const double yb = j + 1 == m_cells[1] ? inf : m_origin[1] + double(j + 1) * m_cell + pad;
        double lo = inf, hi = -inf;
        for(std::size_t k = 0; k < 3; ++k) {
          const auto& p = c[k];
          const auto& q = c[(k + 1) % 3];
          if(p[1] >= ya && p[1] <= yb) {
            lo = (std::min)(lo, p[0]);
            hi = (std::max)(hi, p[0]);
          }
          for(double yy : {ya, yb})
            if((p[1] - yy) * (q[1] - yy) < 0) { // the edge crosses the band's side
              const double x = std::clamp(p[0] + (yy - p[1]) / (q[1] - p[1]) * (q[0] - p[0]), (std::min)(p[0], q[0]),
                                          (std::max)(p[0], q[0]));
              lo = (std::min)(lo, x);
              hi = (std::max)(hi, x);
            }
        }
        if(!(lo <= hi))
          continue; // the triangle misses the band
        for(std::size_t i = cell(lo - pad, 0), i1 = cell(hi + pad, 0); i <= i1; ++i)
          f(i + m_cells[0] * j, t);
      }
    }
  }

  bool m_ready = false;
  std::array<P3, 3> m_frame{}; // r, u, d
  double m_widening = 0;       // W
  double m_margin = 0;         // M: W and the rounding of an edge test
  double m_source_bound = 0;
  std::array<double, 2> m_origin{};
  double m_cell = 1, m_inverse_cell = 1, m_cell_slack = 0;
  std::array<std::size_t, 2> m_cells{{1, 1}};
  std::vector<Triangle> m_triangles;
  std::vector<std::size_t> m_start;   // by cell: its first item; one more at the end
  std::vector<std::uint32_t> m_items; // triangle indices
};

/// The grid of `triangles` (`Triangle_3`s) for rays from sources within `offset` of them
/// (the bound given: twice their largest coordinate and `offset`; the caller asks
/// `answers_for()` of each source, and a source beyond takes another test).
template <class Triangle>
View_ray_grid view_ray_grid_of(const std::vector<Triangle>& triangles, const View_ray_grid::P3& eye, double offset)
{
  std::vector<std::array<View_ray_grid::P3, 3>> corners;
  corners.reserve(triangles.size());
  double bound = 0;
  for(const Triangle& t : triangles) {
    std::array<View_ray_grid::P3, 3> c;
    for(int v = 0; v < 3; ++v) {
      c[std::size_t(v)] = {{CGAL::to_double(t[v].x()), CGAL::to_double(t[v].y()), CGAL::to_double(t[v].z())}};
      for(double x : c[std::size_t(v)])
        bound = (std::max)(bound, std::abs(x));
    }
    corners.push_back(c);
  }
  return View_ray_grid(corners, eye, 2 * bound + std::abs(offset));
}

} // namespace internal
} // namespace FlowRep
} // namespace CGAL

#endif // CGAL_FLOWREP_INTERNAL_VIEW_RAY_GRID_H
