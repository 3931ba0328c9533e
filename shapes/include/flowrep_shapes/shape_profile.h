// SPDX-License-Identifier: GPL-3.0-or-later
// Copyright (c) 2026 The FlowRep developers.
#ifndef FLOWREP_SHAPES_SHAPE_PROFILE_H
#define FLOWREP_SHAPES_SHAPE_PROFILE_H

// Profile curves of surfaces of revolution about the z axis, used by the
// shape generator (`generate_shapes.h`): a chain of line segments, circular
// arcs and general parametric curves in the (r, z) half plane. Pure 2D
// geometry; the mesh is built in `generate_shapes.h`.

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <limits>
#include <random>
#include <utility>
#include <vector>

namespace CGAL {
namespace FlowRep {
namespace shapes {
namespace internal {

inline double pi() { return std::acos(-1.0); }

// A point or vector of the (r, z) half plane.
struct Rz
{
  double r = 0, z = 0;
};
inline Rz operator+(Rz a, Rz b) { return {a.r + b.r, a.z + b.z}; }
inline Rz operator-(Rz a, Rz b) { return {a.r - b.r, a.z - b.z}; }
inline Rz operator*(double s, Rz a) { return {s * a.r, s * a.z}; }
inline double dot(Rz a, Rz b) { return a.r * b.r + a.z * b.z; }
inline double norm(Rz a) { return std::sqrt(dot(a, a)); }
inline Rz unit(Rz a)
{
  const double n = norm(a);
  return n > 0 ? (1.0 / n) * a : Rz{0, 0};
}

/// One piece of a profile. `t` runs over [0, 1] in the direction of the
/// profile (bottom to top); the outward normal is the tangent turned
/// clockwise, (t_z, -t_r).
struct Profile_piece
{
  enum Kind { LINE, ARC, CURVE };
  Kind kind = LINE;
  Rz p0, p1;                       // LINE
  Rz center;                       // ARC: c + radius (cos a, sin a),
  double radius = 0, a0 = 0, a1 = 0; //      a = a0 + t (a1 - a0)
  std::function<Rz(double)> curve; // CURVE: the point at parameter t in [0, 1]
  int rows = 1;                    // edge rows when sampled (0: a disk, filled separately)
  bool bevel = false;              // a crease beveled over `rows` rows (sharp by design)
  std::vector<double> arc_table;   // CURVE: cumulative arc length at t = k / (size - 1)

  static Profile_piece line(Rz a, Rz b)
  {
    Profile_piece p;
    p.kind = LINE;
    p.p0 = a;
    p.p1 = b;
    return p;
  }
  static Profile_piece arc(Rz c, double radius, double a0, double a1)
  {
    Profile_piece p;
    p.kind = ARC;
    p.center = c;
    p.radius = radius;
    p.a0 = a0;
    p.a1 = a1;
    return p;
  }
  static Profile_piece parametric(std::function<Rz(double)> f)
  {
    Profile_piece p;
    p.kind = CURVE;
    p.curve = std::move(f);
    const int n = 4096;
    p.arc_table.assign(n + 1, 0.0);
    Rz prev = p.curve(0.0);
    for(int k = 1; k <= n; ++k) {
      const Rz q = p.curve(double(k) / n);
      p.arc_table[std::size_t(k)] = p.arc_table[std::size_t(k - 1)] + norm(q - prev);
      prev = q;
    }
    return p;
  }

  Rz point(double t) const
  {
    switch(kind) {
    case LINE: return p0 + t * (p1 - p0);
    case ARC: {
      const double a = a0 + t * (a1 - a0);
      return center + radius * Rz{std::cos(a), std::sin(a)};
    }
    default: return curve(t);
    }
  }
  Rz tangent(double t) const
  {
    switch(kind) {
    case LINE: return unit(p1 - p0);
    case ARC: {
      const double a = a0 + t * (a1 - a0);
      const double s = a1 > a0 ? 1.0 : -1.0;
      return Rz{-s * std::sin(a), s * std::cos(a)};
    }
    default: {
      const double e = 1e-6;
      const double ta = std::max(0.0, t - e), tb = std::min(1.0, t + e);
      return unit(curve(tb) - curve(ta));
    }
    }
  }
  double length() const
  {
    switch(kind) {
    case LINE: return norm(p1 - p0);
    case ARC: return radius * std::abs(a1 - a0);
    default: return arc_table.back();
    }
  }
  // The parameter at arc length fraction s in [0, 1] (uniform spacing).
  double parameter_at(double s) const
  {
    if(kind != CURVE)
      return s;
    const double target = s * arc_table.back();
    const auto it = std::lower_bound(arc_table.begin(), arc_table.end(), target);
    if(it == arc_table.begin())
      return 0.0;
    if(it == arc_table.end())
      return 1.0;
    const std::size_t k = std::size_t(it - arc_table.begin());
    const double l0 = arc_table[k - 1], l1 = arc_table[k];
    const double f = l1 > l0 ? (target - l0) / (l1 - l0) : 0.0;
    return (double(k - 1) + f) / double(arc_table.size() - 1);
  }
  // Nearest point: returns the parameter t of the foot point of q.
  double nearest(Rz q) const
  {
    switch(kind) {
    case LINE: {
      const Rz d = p1 - p0;
      const double l2 = dot(d, d);
      return l2 > 0 ? std::clamp(dot(q - p0, d) / l2, 0.0, 1.0) : 0.0;
    }
    case ARC: {
      const double phi = std::atan2(q.z - center.z, q.r - center.r);
      const double half = 0.5 * (a1 - a0);
      const double rel = std::remainder(phi - a0 - half, 2 * pi()) + half;
      return std::clamp(rel / (a1 - a0), 0.0, 1.0);
    }
    default: {
      // Coarse scan, then golden-section refinement of the squared distance.
      const int n = 64;
      int best = 0;
      double best_d = std::numeric_limits<double>::max();
      for(int k = 0; k <= n; ++k) {
        const Rz d = curve(double(k) / n) - q;
        if(dot(d, d) < best_d) {
          best_d = dot(d, d);
          best = k;
        }
      }
      double lo = std::max(0.0, double(best - 1) / n), hi = std::min(1.0, double(best + 1) / n);
      const double g = 0.5 * (std::sqrt(5.0) - 1.0);
      auto f = [&](double t) { const Rz d = curve(t) - q; return dot(d, d); };
      double x1 = hi - g * (hi - lo), x2 = lo + g * (hi - lo);
      double f1 = f(x1), f2 = f(x2);
      for(int it = 0; it < 60; ++it) {
        if(f1 < f2) {
          hi = x2; x2 = x1; f2 = f1; x1 = hi - g * (hi - lo); f1 = f(x1);
        } else {
          lo = x1; x1 = x2; f1 = f2; x2 = lo + g * (hi - lo); f2 = f(x2);
        }
      }
      return 0.5 * (lo + hi);
    }
    }
  }
  // A horizontal line: a flat disk or annulus, where principal directions are undefined.
  bool is_flat() const { return kind == LINE && p0.z == p1.z; }
};

/// Feature label of the ring of edges at one profile sample.
enum class Ring_kind { SMOOTH, CREASE, BEVEL, BEVEL_SIDE };

struct Profile_sample
{
  Rz p;
  Ring_kind ring = Ring_kind::SMOOTH;
};

/// A chain of pieces. A first (last) piece that is a horizontal line from
/// (to) r = 0 is a flat disk cap, filled by a quad patch instead of being
/// revolved (its `rows` are ignored).
struct Profile
{
  std::vector<Profile_piece> pieces;

  bool bottom_disk() const
  {
    return !pieces.empty() && pieces.front().is_flat() && pieces.front().p0.r == 0.0;
  }
  bool top_disk() const
  {
    return !pieces.empty() && pieces.back().is_flat() && pieces.back().p1.r == 0.0;
  }

  // The revolved samples, bottom to top (disk caps excluded: the first and
  // last samples are then the rims of the disks).
  std::vector<Profile_sample> sample() const
  {
    std::vector<Profile_sample> out;
    const std::size_t first = bottom_disk() ? 1 : 0;
    const std::size_t last = top_disk() ? pieces.size() - 1 : pieces.size();
    for(std::size_t i = first; i < last; ++i) {
      const Profile_piece& pc = pieces[i];
      const int start = out.empty() ? 0 : 1;
      for(int k = start; k <= pc.rows; ++k) {
        Profile_sample s;
        s.p = pc.point(pc.parameter_at(double(k) / pc.rows));
        if(k == 0 && i > 0)
          s.ring = joint_kind(i - 1, i);
        if(pc.bevel)
          s.ring = (k == 0 || k == pc.rows) ? Ring_kind::BEVEL_SIDE : Ring_kind::BEVEL;
        if(k == pc.rows && i + 1 < pieces.size()) {
          const Ring_kind j = joint_kind(i, i + 1);
          if(s.ring == Ring_kind::SMOOTH)
            s.ring = j;
          if(pieces[i + 1].bevel)
            s.ring = Ring_kind::BEVEL_SIDE;
        }
        out.push_back(s);
      }
    }
    return out;
  }

  // A joint whose tangents differ by more than 1 degree is a crease.
  Ring_kind joint_kind(std::size_t a, std::size_t b) const
  {
    const double c = dot(pieces[a].tangent(1.0), pieces[b].tangent(0.0));
    return c < std::cos(pi() / 180.0) ? Ring_kind::CREASE : Ring_kind::SMOOTH;
  }

  // Index of the nearest piece and the parameter of the foot point.
  std::pair<std::size_t, double> nearest(Rz q) const
  {
    std::size_t best = 0;
    double best_t = 0, best_d = std::numeric_limits<double>::max();
    for(std::size_t i = 0; i < pieces.size(); ++i) {
      const double t = pieces[i].nearest(q);
      const Rz d = pieces[i].point(t) - q;
      if(dot(d, d) < best_d) {
        best_d = dot(d, d);
        best = i;
        best_t = t;
      }
    }
    return {best, best_t};
  }

  // Smallest curvature radius of the smooth (non-bevel) pieces: the meridian
  // radius and the parallel's normal-curvature radius r / |n_r|, sampled.
  double min_curvature_radius() const
  {
    double best = std::numeric_limits<double>::infinity();
    for(const Profile_piece& pc : pieces) {
      if(pc.bevel)
        continue;
      if(pc.kind == Profile_piece::ARC)
        best = std::min(best, pc.radius);
      const int n = 400;
      for(int k = 0; k <= n; ++k) {
        const double t = double(k) / n;
        const Rz p = pc.point(t), tg = pc.tangent(t);
        if(p.r > 1e-6 && std::abs(tg.z) > 1e-12)
          best = std::min(best, p.r / std::abs(tg.z)); // n_r = t_z
        if(pc.kind == Profile_piece::CURVE && k > 0 && k < n) {
          // Meridian curvature from three nearby points (circumscribed circle).
          const double e = 1e-3;
          const Rz a = pc.point(t - e), c = pc.point(t + e);
          const double la = norm(p - a), lb = norm(c - p), lc = norm(c - a);
          const double cross = (p.r - a.r) * (c.z - a.z) - (p.z - a.z) * (c.r - a.r);
          if(std::abs(cross) > 1e-18)
            best = std::min(best, la * lb * lc / (2.0 * std::abs(cross)));
        }
      }
    }
    return best;
  }

  // Fewest edge rows of a circular rounding (0 if there is none).
  int min_rounding_rows() const
  {
    int best = 0;
    for(const Profile_piece& pc : pieces)
      if(pc.kind == Profile_piece::ARC && !pc.bevel && pc.rows > 0)
        best = best == 0 ? pc.rows : std::min(best, pc.rows);
    return best;
  }
};

/// Deterministic random numbers: the raw `std::mt19937` sequence is fixed by
/// the C++ standard; the distributions are coded here so that results do not
/// depend on the standard library's distribution implementations.
class Shape_random
{
  std::mt19937 m_engine;

public:
  explicit Shape_random(std::uint32_t seed) : m_engine(seed) {}
  /// Uniform in the open interval (0, 1).
  double uniform01() { return (double(m_engine()) + 0.5) / 4294967296.0; }
  /// Uniform integer in [0, n), n > 0 (rejection sampling, no modulo bias).
  std::size_t below(std::size_t n)
  {
    const std::uint64_t range = 4294967296ull;
    const std::uint64_t limit = range - range % std::uint64_t(n);
    for(;;) {
      const std::uint64_t x = std::uint64_t(m_engine());
      if(x < limit)
        return std::size_t(x % std::uint64_t(n));
    }
  }
  /// Fisher-Yates shuffle.
  template <class T>
  void shuffle(std::vector<T>& v)
  {
    for(std::size_t i = v.size(); i > 1; --i)
      std::swap(v[i - 1], v[below(i)]);
  }
};

} // namespace internal
} // namespace shapes
} // namespace FlowRep
} // namespace CGAL

#endif // FLOWREP_SHAPES_SHAPE_PROFILE_H
