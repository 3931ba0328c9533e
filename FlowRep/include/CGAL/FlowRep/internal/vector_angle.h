// SPDX-License-Identifier: GPL-3.0-or-later
// Copyright (c) 2026 The FlowRep developers.
#ifndef CGAL_FLOWREP_INTERNAL_VECTOR_ANGLE_H
#define CGAL_FLOWREP_INTERNAL_VECTOR_ANGLE_H

/// \file vector_angle.h
/// The angle between two vectors as the clamped arc cosine of their normalized
/// scalar product, shared by the stages that compare normals and directions
/// (the crease sharpness test, the two-row crease bands, the flowline turns).

#include <algorithm>
#include <cmath>

namespace CGAL {
namespace FlowRep {
namespace internal {

/// The angle between `a` and `b` in radians, in [0, pi]; 0 when one is null.
/// `dot(u, v)` is their scalar product as a `double` (any vector type).
template <class Vector, class Dot>
double clamped_angle_rad(const Vector& a, const Vector& b, Dot dot)
{
  const double la = std::sqrt(dot(a, a)), lb = std::sqrt(dot(b, b));
  if(!(la > 0) || !(lb > 0))
    return 0;
  return std::acos((std::max)(-1.0, (std::min)(1.0, dot(a, b) / (la * lb))));
}

/// `clamped_angle_rad()` in degrees, in [0, 180].
template <class Vector, class Dot>
double clamped_angle_deg(const Vector& a, const Vector& b, Dot dot)
{
  return clamped_angle_rad(a, b, dot) * 180.0 / std::acos(-1.0);
}

} // namespace internal
} // namespace FlowRep
} // namespace CGAL

#endif // CGAL_FLOWREP_INTERNAL_VECTOR_ANGLE_H
