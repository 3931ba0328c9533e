// SPDX-License-Identifier: GPL-3.0-or-later
// Copyright (c) 2026 The FlowRep developers.
#ifndef CGAL_FLOWREP_INTERNAL_NETWORK_POLYLINES_H
#define CGAL_FLOWREP_INTERNAL_NETWORK_POLYLINES_H

// The geometry the writers and the SVG renderer draw for a curve: the
// regularized polyline when one is given, else the edge-path positions.

#include <CGAL/number_utils.h>

#include <cmath>
#include <cstddef>
#include <vector>

namespace CGAL {
namespace FlowRep {
namespace internal {

/// The geometry written for curve `id`: the given polyline or the edge-path positions.
template <class Network, class Point>
std::vector<Point> curve_polyline(const Network& network, std::size_t id, const std::vector<std::vector<Point>>& polylines,
                                  bool* regularized = nullptr)
{
  const auto& c = network.curve(id);
  std::vector<Point> pts;
  if(id < polylines.size() && polylines[id].size() >= 2) {
    pts = polylines[id];
    if(c.closed && pts.size() > 2 && pts.front() == pts.back())
      pts.pop_back();
    if(regularized)
      *regularized = true;
    return pts;
  }
  for(auto v : c.vertices)
    pts.push_back(network.context().point(v));
  if(regularized)
    *regularized = false;
  return pts;
}

template <class Point>
double polyline_length(const std::vector<Point>& pts, bool closed)
{
  double len = 0;
  const std::size_t n = pts.size();
  const std::size_t ne = n < 2 ? 0 : (closed ? n : n - 1);
  for(std::size_t i = 0; i < ne; ++i) {
    const Point& a = pts[i];
    const Point& b = pts[(i + 1) % n];
    const double dx = CGAL::to_double(b.x()) - CGAL::to_double(a.x());
    const double dy = CGAL::to_double(b.y()) - CGAL::to_double(a.y());
    const double dz = CGAL::to_double(b.z()) - CGAL::to_double(a.z());
    len += std::sqrt(dx * dx + dy * dy + dz * dz);
  }
  return len;
}

} // namespace internal
} // namespace FlowRep
} // namespace CGAL

#endif // CGAL_FLOWREP_INTERNAL_NETWORK_POLYLINES_H
