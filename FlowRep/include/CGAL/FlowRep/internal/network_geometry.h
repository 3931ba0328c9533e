// SPDX-License-Identifier: GPL-3.0-or-later
// Copyright (c) 2026 The FlowRep developers.
#ifndef CGAL_FLOWREP_INTERNAL_NETWORK_GEOMETRY_H
#define CGAL_FLOWREP_INTERNAL_NETWORK_GEOMETRY_H

/// \file network_geometry.h
/// Small double-precision vector helpers shared by the network measures
/// (`descriptiveness.h`, `flowline_costs.h`). Not part of the public API.

#include <CGAL/number_utils.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <vector>

namespace CGAL {
namespace FlowRep {
namespace internal {

/// A plain double 3-vector: the measures work in degrees on doubles whatever the kernel.
struct Vec3
{
  double x = 0, y = 0, z = 0;

  Vec3() = default;
  Vec3(double a, double b, double c) : x(a), y(b), z(c) {}

  /// From any CGAL point or vector type.
  template <class P>
  static Vec3 from(const P& p)
  {
    return Vec3(CGAL::to_double(p.x()), CGAL::to_double(p.y()), CGAL::to_double(p.z()));
  }

  Vec3 operator+(const Vec3& o) const { return Vec3(x + o.x, y + o.y, z + o.z); }
  Vec3 operator-(const Vec3& o) const { return Vec3(x - o.x, y - o.y, z - o.z); }
  Vec3 operator*(double s) const { return Vec3(x * s, y * s, z * s); }
  Vec3& operator+=(const Vec3& o)
  {
    x += o.x;
    y += o.y;
    z += o.z;
    return *this;
  }
  double dot(const Vec3& o) const { return x * o.x + y * o.y + z * o.z; }
  Vec3 cross(const Vec3& o) const { return Vec3(y * o.z - z * o.y, z * o.x - x * o.z, x * o.y - y * o.x); }
  double norm() const { return std::sqrt(dot(*this)); }
  /// Unit vector, or the null vector when the length is zero.
  Vec3 normalized() const
  {
    const double n = norm();
    return n > 0 ? *this * (1.0 / n) : Vec3();
  }
  bool is_null() const { return x == 0 && y == 0 && z == 0; }
};

inline double rad_to_deg(double a) { return a * 180.0 / 3.14159265358979323846; }

/// Angle in degrees between two (not necessarily unit) non-null vectors, in [0, 180].
/// Uses atan2(|a x b|, a.b), accurate also for tiny angles.
inline double angle_deg(const Vec3& a, const Vec3& b)
{
  return rad_to_deg(std::atan2(a.cross(b).norm(), a.dot(b)));
}

/// Angle in degrees between two unoriented directions (e.g. plane normals), in [0, 90].
inline double unoriented_angle_deg(const Vec3& a, const Vec3& b)
{
  return rad_to_deg(std::atan2(a.cross(b).norm(), std::abs(a.dot(b))));
}

/*
  The p-th percentile (p in [0, 100]) of `values` by linear interpolation
  between order statistics (position p/100 * (n - 1), the "linear" method of
  NumPy / R type 7). Reorders `values`. Returns 0 for an empty set.
*/
inline double percentile(std::vector<double>& values, double p)
{
  if(values.empty())
    return 0;
  std::sort(values.begin(), values.end());
  const double pos = std::clamp(p, 0.0, 100.0) / 100.0 * double(values.size() - 1);
  const std::size_t lo = static_cast<std::size_t>(std::floor(pos));
  const std::size_t hi = (std::min)(lo + 1, values.size() - 1);
  const double t = pos - double(lo);
  return values[lo] * (1 - t) + values[hi] * t;
}

} // namespace internal
} // namespace FlowRep
} // namespace CGAL

#endif // CGAL_FLOWREP_INTERNAL_NETWORK_GEOMETRY_H
