// SPDX-License-Identifier: GPL-3.0-or-later
// Copyright (c) 2026 The FlowRep developers.
#ifndef CGAL_FLOWREP_INTERNAL_REGULARIZE_NETWORK_IMPL_H
#define CGAL_FLOWREP_INTERNAL_REGULARIZE_NETWORK_IMPL_H

// Implementation of regularize_network() (§4.5); see regularize_network.h.

#include <CGAL/FlowRep/Curve_network.h>
#include <CGAL/FlowRep/internal/surface_projection.h>
#include <CGAL/FlowRep/internal/trim_crease_line.h>

#include <CGAL/Kernel/global_functions.h>
#include <CGAL/boost/graph/iterator.h>

#include <Eigen/Dense>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <type_traits>
#include <utility>
#include <vector>

namespace CGAL {
namespace FlowRep {
namespace internal {

// Least-squares plane / line of weighted points (double precision).
struct Principal_fit
{
  Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
  Eigen::Vector3d normal = Eigen::Vector3d::UnitZ(); // smallest-variance axis (plane normal)
  Eigen::Vector3d axis = Eigen::Vector3d::UnitX();   // largest-variance axis (line direction)
};

inline Principal_fit principal_fit(const std::vector<Eigen::Vector3d>& pts, const std::vector<double>& w)
{
  Principal_fit f;
  double sw = 0;
  for(std::size_t i = 0; i < pts.size(); ++i) {
    f.centroid += w[i] * pts[i];
    sw += w[i];
  }
  if(sw <= 0)
    return f;
  f.centroid /= sw;
  Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();
  for(std::size_t i = 0; i < pts.size(); ++i) {
    const Eigen::Vector3d d = pts[i] - f.centroid;
    cov += w[i] * d * d.transpose();
  }
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es(cov);
  f.normal = es.eigenvectors().col(0).normalized(); // eigenvalues increasing
  f.axis = es.eigenvectors().col(2).normalized();
  return f;
}

// Least-squares plane of pts constrained to pass through the fixed ones
// (fixed[i] != 0): through the single fixed point, or containing the line
// through the two fixed points farthest apart (further fixed points are not
// enforced; the caller verifies). Returns (normal, offset) of n·x = d.
inline Eigen::Vector4d constrained_plane(const std::vector<Eigen::Vector3d>& pts, const std::vector<char>& fixed)
{
  std::vector<std::size_t> f;
  for(std::size_t i = 0; i < pts.size(); ++i)
    if(fixed[i])
      f.push_back(i);
  Eigen::Vector3d c, n;
  if(f.empty()) {
    const Principal_fit pf = principal_fit(pts, std::vector<double>(pts.size(), 1.0));
    c = pf.centroid;
    n = pf.normal;
  } else {
    std::size_t a = f[0], b = f[0];
    double best = -1;
    for(std::size_t i : f)
      for(std::size_t j : f)
        if((pts[i] - pts[j]).norm() > best) {
          best = (pts[i] - pts[j]).norm();
          a = i;
          b = j;
        }
    c = pts[a];
    Eigen::Matrix3d P = Eigen::Matrix3d::Identity();
    Eigen::Vector3d u = Eigen::Vector3d::Zero();
    if(best > 0) {
      u = (pts[b] - pts[a]).normalized();
      P -= u * u.transpose();
    }
    Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();
    for(const auto& x : pts) {
      const Eigen::Vector3d d = P * (x - c);
      cov += d * d.transpose();
    }
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es(cov);
    n = es.eigenvectors().col(0);
    for(int k = 0; k < 3; ++k) // smallest eigenvalue among the directions normal to the line
      if(std::abs(es.eigenvectors().col(k).dot(u)) < 0.5) {
        n = es.eigenvectors().col(k);
        break;
      }
    n.normalize();
  }
  Eigen::Vector4d r;
  r << n, n.dot(c);
  return r;
}

template <class Network, class Options, class Result, class Shape>
class Network_regularizer
{
  using Mesh = typename std::decay<decltype(std::declval<const Network&>().mesh())>::type;
  using Context = typename Network::Context;
  using K = typename Context::Geom_traits;
  using Point_3 = typename Context::Point_3;
  using Vector_3 = typename K::Vector_3;
  using vertex_descriptor = typename Network::vertex_descriptor;
  using halfedge_descriptor = typename Network::halfedge_descriptor;
  using Projector = Surface_projector<K>;
  static constexpr std::size_t none = std::size_t(-1);

  enum Role { FIXED, INTERIOR, CROSSING };

  struct Node
  {
    vertex_descriptor v;
    Role role = FIXED;
    Point_3 original, pos;
    Vector_3 normal = Vector_3(0, 0, 1);
    std::array<std::size_t, 2> nb{{none, none}};   // INTERIOR: curve neighbours
    std::array<std::size_t, 2> nb2{{none, none}};  // INTERIOR: the next point beyond nb[s] on the curve (none past an end)
    std::array<std::size_t, 2> slot{{none, none}}; // INTERIOR: slot in nb[s]'s ring if nb[s] is a CROSSING
    std::array<std::size_t, 4> ring{{none, none, none, none}}; // CROSSING: neighbours in cyclic order
    std::size_t uses = 0; // number of curve visits (> 1: shared)
    std::size_t triangle = none; // a surface triangle through pos (the next search starts there), none: unknown
  };

public:
  Network_regularizer(const Network& net, const Options& opt)
      : m_net(net), m_ctx(net.context()), m_opt(opt), m_h(CGAL::to_double(net.context().mean_edge_length())),
        m_surface(net.mesh(), net.context().vertex_point_map())
  {}

  Result run()
  {
    Result res;
    const std::vector<std::size_t> ids = m_net.curve_ids();
    build_nodes(ids);
    if(m_opt.smooth && !m_surface.empty())
      smooth(res);
    std::vector<Point_3> smoothed(m_nodes.size());
    std::vector<std::size_t> smoothed_triangle(m_nodes.size());
    for(std::size_t i = 0; i < m_nodes.size(); ++i) {
      smoothed[i] = m_nodes[i].pos;
      smoothed_triangle[i] = m_nodes[i].triangle;
    }

    // Decide near-linear / near-planar on the smoothed geometry (§4.5).
    const std::size_t max_id = ids.empty() ? 0 : ids.back() + 1;
    res.curves.resize(max_id);
    std::vector<char> linear(max_id, 0), planar(max_id, 0);
    std::vector<Eigen::Vector4d> planes(max_id, Eigen::Vector4d::Zero());
    for(std::size_t id : ids) {
      const auto& c = m_net.curve(id);
      if(c.kind == Curve_kind::TRIM || m_surface.empty())
        continue;
      std::vector<Eigen::Vector3d> pts;
      std::vector<char> fixed;
      for(vertex_descriptor v : c.vertices) {
        pts.push_back(eig(node_of(v).pos));
        fixed.push_back(node_of(v).role == FIXED ? 1 : 0);
      }
      const double thr_l = m_opt.linearity_threshold * m_h, thr_p = m_opt.planarity_threshold * m_h;
      if(m_opt.straighten && !c.closed && pts.size() >= 3) {
        const Principal_fit f = principal_fit(pts, std::vector<double>(pts.size(), 1.0));
        bool ok = true;
        for(const auto& p : pts) {
          const Eigen::Vector3d d = p - f.centroid;
          ok = ok && (d - d.dot(f.axis) * f.axis).norm() <= thr_l;
        }
        if(ok) {
          linear[id] = 1;
          continue;
        }
      }
      if(m_opt.make_planar && pts.size() >= 3) {
        const Eigen::Vector4d pl = constrained_plane(pts, fixed);
        bool ok = true;
        for(const auto& p : pts)
          ok = ok && std::abs(pl.head<3>().dot(p) - pl[3]) <= thr_p;
        if(ok) {
          planar[id] = 1;
          planes[id] = pl;
        }
      }
    }
    if(m_opt.make_planar)
      planarize(ids, planar, planes, smoothed, smoothed_triangle, res);
    if(m_opt.straighten)
      straighten(ids, linear, res);

    for(std::size_t id : ids) {
      const auto& c = m_net.curve(id);
      auto& rc = res.curves[id];
      rc.kind = c.kind;
      rc.closed = c.closed;
      if(c.kind == Curve_kind::TRIM) {
        rc.shape = Shape::TRIM;
        for(vertex_descriptor v : c.vertices)
          rc.points.push_back(node_of(v).pos);
        continue;
      }
      if(rc.points.empty()) { // not straightened
        for(vertex_descriptor v : c.vertices)
          rc.points.push_back(node_of(v).pos);
        if(planar[id]) {
          rc.shape = Shape::PLANAR;
          for(int k = 0; k < 4; ++k)
            rc.plane[k] = planes[id][k];
          ++res.planar_curves;
        } else {
          rc.shape = Shape::SMOOTHED;
        }
      }
    }
    return res;
  }

private:
  static Eigen::Vector3d eig(const Point_3& p)
  {
    return Eigen::Vector3d(CGAL::to_double(p.x()), CGAL::to_double(p.y()), CGAL::to_double(p.z()));
  }
  static Eigen::Vector3d eig(const Vector_3& p)
  {
    return Eigen::Vector3d(CGAL::to_double(p.x()), CGAL::to_double(p.y()), CGAL::to_double(p.z()));
  }
  static Vector_3 vec(const Eigen::Vector3d& v) { return Vector_3(v.x(), v.y(), v.z()); }
  static double len(const Vector_3& v) { return std::sqrt(CGAL::to_double(v.squared_length())); }
  static Vector_3 unit(const Vector_3& v) { return Projector::unit(v); }
  static Vector_3 tangential(const Vector_3& v, const Vector_3& n) { return v - (v * n) * n; }

  Node& node_of(vertex_descriptor v) { return m_nodes[m_node_index[m_ctx.index(v)]]; }
  std::size_t node_id(vertex_descriptor v) const { return m_node_index[m_ctx.index(v)]; }

  void build_nodes(const std::vector<std::size_t>& ids)
  {
    m_node_index.assign(m_ctx.number_of_vertices(), none);
    for(std::size_t id : ids)
      for(vertex_descriptor v : m_net.curve(id).vertices) {
        std::size_t& ni = m_node_index[m_ctx.index(v)];
        if(ni == none) {
          ni = m_nodes.size();
          Node n;
          n.v = v;
          n.original = n.pos = m_ctx.point(v);
          n.normal = m_ctx.vertex_normal(v);
          n.triangle = m_surface.triangle_at_vertex(m_ctx.index(v)); // pos is its corner
          m_nodes.push_back(n);
        }
        ++m_nodes[ni].uses;
      }
    const Mesh& mesh = m_net.mesh();
    for(Node& n : m_nodes) {
      const auto& visits = m_net.visits(n.v);
      bool on_trim = false;
      for(const auto& vi : visits)
        on_trim = on_trim || m_net.curve(vi.curve).kind == Curve_kind::TRIM;
      if(on_trim) {
        if(m_opt.fit_trim_creases)
          fit_to_crease_line(n);
        continue; // FIXED: trim curves keep their geometry
      }
      auto set_through = [&](const typename Network::Visit& vi) {
        const auto& c = m_net.curve(vi.curve);
        const std::size_t k = c.vertices.size(), p = vi.position;
        n.role = INTERIOR;
        n.nb = {{node_id(c.vertices[(p + k - 1) % k]), node_id(c.vertices[(p + 1) % k])}};
        // Two steps away; none when the neighbour is the end of an open curve.
        const bool has_prev2 = c.closed || p >= 2, has_next2 = c.closed || p + 2 < k;
        n.nb2 = {{has_prev2 ? node_id(c.vertices[(p + 2 * k - 2) % k]) : none,
                  has_next2 ? node_id(c.vertices[(p + 2) % k]) : none}};
        if(k < 4 && c.closed) // a 3-loop: the point two steps away is the other neighbour
          n.nb2 = {{n.nb[1], n.nb[0]}};
      };
      auto is_through = [&](const typename Network::Visit& vi) {
        const auto& c = m_net.curve(vi.curve);
        return c.closed || (vi.position != 0 && vi.position + 1 != c.vertices.size());
      };
      if(!m_net.is_junction(n.v)) {
        if(visits.size() == 1 && is_through(visits.front()))
          set_through(visits.front());
        continue;
      }
      const auto type = m_net.junction_at(n.v).type;
      if(type == Junction_type::T_FLOWLINE_FLOWLINE) {
        for(const auto& vi : visits)
          if(is_through(vi))
            set_through(vi); // the T's foot slides along the through flowline
      } else if(type == Junction_type::X_CROSSING) {
        // The four network neighbours in the cyclic order around v.
        std::vector<std::size_t> ring;
        for(halfedge_descriptor h : CGAL::halfedges_around_target(n.v, mesh))
          if(m_net.is_network_edge(edge(h, mesh)) && node_id(source(h, mesh)) != none)
            ring.push_back(node_id(source(h, mesh)));
        if(ring.size() == 4) {
          n.role = CROSSING;
          std::copy(ring.begin(), ring.end(), n.ring.begin());
        }
      }
    }
    // Interior points next to a crossing: their slot in its ring.
    for(std::size_t i = 0; i < m_nodes.size(); ++i) {
      Node& n = m_nodes[i];
      if(n.role != INTERIOR)
        continue;
      for(int s = 0; s < 2; ++s) {
        const Node& x = m_nodes[n.nb[s]];
        if(x.role != CROSSING)
          continue;
        for(std::size_t j = 0; j < 4; ++j)
          if(x.ring[j] == i)
            n.slot[s] = j;
      }
    }
  }

  // A point inside a single crease trim (not on the mesh border, not shared
  // with another trim) moves onto the crease line where the trim's edge path
  // stair-steps across it (doc/design_decisions.md, "Stair-stepped creases in
  // the regularization"); it stays FIXED, and the flowlines ending there
  // follow it, so the network stays connected.
  void fit_to_crease_line(Node& n)
  {
    const Mesh& mesh = m_net.mesh();
    const bool on_border = static_cast<bool>(CGAL::is_border(n.v, mesh));
    // Inside: one trim passes through. On the border: one crease trim ends
    // there, and the others are boundary trims.
    const typename Network::Visit* crease = nullptr;
    for(const auto& vi : m_net.visits(n.v)) {
      const auto& c = m_net.curve(vi.curve);
      if(c.kind != Curve_kind::TRIM)
        continue;
      const bool end = !c.closed && (vi.position == 0 || vi.position + 1 == c.vertices.size());
      if(on_border && is_boundary_curve(c))
        continue;
      if(crease != nullptr || end != on_border)
        return; // a corner, the end of a trim inside, or a trim through a border vertex
      crease = &vi;
    }
    if(crease == nullptr)
      return;
    const auto& c = m_net.curve(crease->curve);
    const long k = long(c.vertices.size()), p = long(crease->position);
    auto at = [&](long i) {
      return c.closed ? c.vertices[std::size_t(((i % k) + k) % k)] : c.vertices[std::size_t((std::max)(0L, (std::min)(k - 1, i)))];
    };
    // The trim's direction at position i, over four edges (near the end of an
    // open trim, its first or last four: a clamped window would take a
    // stair-step's last zig for the direction), and the mean length of its
    // edges there.
    auto tangent = [&](long i) {
      const long lo = c.closed ? i - 2 : (std::max)(0L, (std::min)(i - 2, k - 5));
      return Eigen::Vector3d(eig(m_ctx.point(at(lo + 4))) - eig(m_ctx.point(at(lo))));
    };
    auto edge_length = [&](long i) {
      double sum = 0;
      int count = 0;
      for(long j : {i - 1, i + 1})
        if(at(j) != at(i)) {
          sum += (eig(m_ctx.point(at(j))) - eig(m_ctx.point(at(i)))).norm();
          ++count;
        }
      return count == 0 ? 0.0 : sum / count;
    };
    Crease_line_parameters params;
    params.min_side_angle_deg = m_opt.crease_angle_deg;
    params.roundings = m_opt.fit_rounded_trim_creases;
    // A vertex of another trim than this one, not along the mesh border.
    auto on_other_trim = [&](vertex_descriptor w) {
      if(m_node_index[m_ctx.index(w)] == none)
        return false;
      for(const auto& vi : m_net.visits(w)) {
        const auto& other = m_net.curve(vi.curve);
        if(vi.curve != crease->curve && other.kind == Curve_kind::TRIM && !is_boundary_curve(other))
          return true;
      }
      return false;
    };
    Eigen::Vector3d foot, direction;
    if(!on_border) {
      if(tangent(p).norm() > 0 && crease_line_foot(m_ctx, n.v, tangent(p), edge_length(p), params, on_other_trim, foot))
        n.pos = Point_3(foot.x(), foot.y(), foot.z());
      return;
    }
    // A border end: the crease line there, or else at the next point inwards
    // (a border vertex has few faces).
    const long inward = p == 0 ? 1 : k - 2;
    bool found = false;
    for(long i : {p, inward})
      if(!found && tangent(i).norm() > 0)
        found = crease_line(m_ctx, at(i), tangent(i), edge_length(i), params, on_other_trim, foot, direction);
    if(!found)
      return;
    // The border vertices the end may pass: inside one boundary trim, nothing else there.
    auto blocked = [&](vertex_descriptor w) {
      if(m_node_index[m_ctx.index(w)] == none)
        return true;
      const auto& visits = m_net.visits(w);
      if(visits.size() != 1)
        return true;
      const auto& b = m_net.curve(visits.front().curve);
      return !b.closed && (visits.front().position == 0 || visits.front().position + 1 == b.vertices.size());
    };
    Eigen::Vector3d end;
    std::vector<vertex_descriptor> passed;
    if(!crease_end_on_border(m_ctx, n.v, foot, direction, edge_length(p), params, m_border_share, blocked, end, passed))
      return;
    n.pos = Point_3(end.x(), end.y(), end.z());
    // The border keeps its order: the passed vertices spread evenly between
    // the new end and the vertex that ends its border edge.
    const Eigen::Vector3d last = eig(m_ctx.point(passed.back()));
    for(std::size_t j = 0; j + 1 < passed.size(); ++j) {
      const Eigen::Vector3d q = end + double(j + 1) / double(passed.size()) * (last - end);
      node_of(passed[j]).pos = Point_3(q.x(), q.y(), q.z());
    }
  }

  static constexpr double m_border_share = 0.9; // a crease end slides along at most this share of its last border edge

  // A trim along the mesh border (its first edge is a border edge).
  bool is_boundary_curve(const typename Network::Curve& c) const
  {
    if(c.vertices.size() < 2)
      return false;
    const auto he = halfedge(c.vertices[0], c.vertices[1], m_net.mesh());
    return he.second && CGAL::is_border_edge(he.first, m_net.mesh());
  }

  // Rotation angles (about the normal of crossing x) that bring its four
  // segments to 90° spacing with the least total rotation (circular mean).
  std::array<double, 4> equalising_rotations(const Node& x) const
  {
    const Vector_3 n = x.normal;
    Vector_3 e1 = unit(tangential(m_nodes[x.ring[0]].pos - x.pos, n));
    if(e1 == Vector_3(0, 0, 0))
      e1 = unit(tangential(Vector_3(1, 0, 0), n));
    const Vector_3 e2 = CGAL::cross_product(n, e1);
    const double pi = std::acos(-1.0), half_pi = 0.5 * pi;
    auto wrap = [pi](double a) {
      while(a > pi)
        a -= 2 * pi;
      while(a < -pi)
        a += 2 * pi;
      return a;
    };
    double phi[4];
    for(std::size_t j = 0; j < 4; ++j) {
      const Vector_3 d = m_nodes[x.ring[j]].pos - x.pos;
      phi[j] = std::atan2(CGAL::to_double(d * e2), CGAL::to_double(d * e1));
    }
    // The cyclic order of halfedges_around_target may run either way around n.
    double turn = 0;
    for(std::size_t j = 0; j < 4; ++j)
      turn += wrap(phi[(j + 1) % 4] - phi[j]);
    const double sgn = turn >= 0 ? 1.0 : -1.0;
    double sx = 0, sy = 0;
    for(std::size_t j = 0; j < 4; ++j) {
      const double off = phi[j] - sgn * half_pi * double(j);
      sx += std::cos(off);
      sy += std::sin(off);
    }
    const double base = std::atan2(sy, sx);
    std::array<double, 4> rot;
    for(std::size_t j = 0; j < 4; ++j)
      rot[j] = wrap(base + sgn * half_pi * double(j) - phi[j]);
    return rot;
  }

  // v rotated by angle a about the unit axis n (Rodrigues).
  static Vector_3 rotate(const Vector_3& v, const Vector_3& n, double a)
  {
    return std::cos(a) * v + std::sin(a) * CGAL::cross_product(n, v) + ((1 - std::cos(a)) * (n * v)) * n;
  }

  // Laplacian of node i along the curve through a and b: the mean of its
  // neighbours projected to its tangent plane, minus its position (§4.5).
  Vector_3 laplacian(std::size_t i, std::size_t a, std::size_t b) const
  {
    const Node& n = m_nodes[i];
    const Vector_3 d = 0.5 * ((m_nodes[a].pos - n.pos) + (m_nodes[b].pos - n.pos));
    return tangential(d, n.normal);
  }

  // Smoothing move of an interior point: the plain Laplacian (thesis), or, when
  // curvature-preserving, the Laplacian minus the mean Laplacian of the two
  // neighbours along the curve (zero on curves of constant curvature, such as
  // torus parallels, which the plain rule shortens towards geodesics).
  Vector_3 laplacian_delta(std::size_t i) const
  {
    const Node& n = m_nodes[i];
    const Vector_3 li = laplacian(i, n.nb[0], n.nb[1]);
    if(!m_opt.curvature_preserving)
      return li;
    Vector_3 mean(0, 0, 0);
    for(int s = 0; s < 2; ++s)
      if(n.nb2[s] != none)
        mean = mean + 0.5 * laplacian(n.nb[s], n.nb2[s], i);
    return tangential(li - mean, n.normal);
  }

  Vector_3 interior_delta(std::size_t i) const
  {
    const Node& n = m_nodes[i];
    Vector_3 sum = laplacian_delta(i);
    double wsum = 1.0;
    if(m_opt.orthogonality_weight > 0)
      for(int s = 0; s < 2; ++s) {
        if(n.slot[s] == none)
          continue;
        const Node& x = m_nodes[n.nb[s]];
        // The segment from the crossing, rotated about its normal to the equalised direction.
        const Point_3 target = x.pos + rotate(n.pos - x.pos, x.normal, equalising_rotations(x)[n.slot[s]]);
        sum = sum + m_opt.orthogonality_weight * tangential(target - n.pos, n.normal);
        wsum += m_opt.orthogonality_weight;
      }
    return sum / wsum;
  }

  // Zhou & Shimada's angle-based rule (ref. [41]) in the tangent plane of the crossing.
  Vector_3 crossing_delta(const Node& x) const
  {
    Vector_3 acc(0, 0, 0);
    for(std::size_t j = 0; j < 4; ++j) {
      const Point_3& nj = m_nodes[x.ring[j]].pos;
      const Vector_3 a = unit(tangential(m_nodes[x.ring[(j + 3) % 4]].pos - nj, x.normal));
      const Vector_3 b = unit(tangential(m_nodes[x.ring[(j + 1) % 4]].pos - nj, x.normal));
      const Vector_3 c = tangential(x.pos - nj, x.normal);
      Vector_3 d = unit(a + b);
      if(d == Vector_3(0, 0, 0))
        d = unit(c);
      if(d * c < 0)
        d = -d;
      acc = acc + ((nj + len(c) * d) - x.pos);
    }
    return tangential(acc / 4.0, x.normal);
  }

  // Moves node n by delta: clamp to max_offset around its mesh vertex, project to the surface.
  double move(Node& n, const Vector_3& delta)
  {
    const Point_3 old = n.pos;
    Point_3 p = n.pos + delta;
    const double lim = m_opt.max_offset * m_h;
    const Vector_3 off = p - n.original;
    const double lo = len(off);
    if(lo > lim)
      p = n.original + off * (lim / lo);
    const auto hit = closest(p, n.pos, n.triangle);
    n.pos = hit.point;
    n.normal = hit.normal;
    n.triangle = hit.triangle;
    return len(n.pos - old);
  }

  void smooth(Result& res)
  {
    for(Node& n : m_nodes)
      if(n.role != FIXED) {
        const auto hit = closest(n.pos, n.pos, n.triangle);
        n.normal = hit.normal;
        n.triangle = hit.triangle;
      }
    for(unsigned int it = 0; it < m_opt.max_iterations; ++it) {
      std::vector<Point_3> start(m_nodes.size());
      for(std::size_t i = 0; i < m_nodes.size(); ++i)
        start[i] = m_nodes[i].pos;
      for(std::size_t i = 0; i < m_nodes.size(); ++i) { // one Gauss–Seidel sweep
        Node& n = m_nodes[i];
        if(n.role == INTERIOR)
          move(n, m_opt.step * interior_delta(i));
        else if(n.role == CROSSING)
          move(n, m_opt.step * crossing_delta(n));
      }
      double max_move = 0;
      for(std::size_t i = 0; i < m_nodes.size(); ++i)
        max_move = std::max(max_move, len(m_nodes[i].pos - start[i]));
      res.iterations = it + 1;
      res.last_max_displacement = max_move;
      if(max_move <= m_opt.tolerance * m_h) {
        res.converged = true;
        break;
      }
    }
    if(m_opt.max_iterations == 0)
      res.converged = true;
  }

  // The closest surface point to p, searched from `near` in `triangle` (none: no hint).
  typename Projector::Hit closest(const Point_3& p, const Point_3& near, std::size_t triangle) const
  {
    return triangle == none ? m_surface.closest(p) : m_surface.closest(p, near, triangle);
  }

  double distance_to_surface(const Point_3& p, const Point_3& near, std::size_t triangle) const
  {
    return triangle == none ? m_surface.distance(p) : m_surface.distance(p, near, triangle);
  }

  // Gauss–Newton onto the intersection of the surface with the planes (rows n·x = d),
  // from p, a surface point in `triangle`; each projection starts from the last hit.
  typename Projector::Hit onto_planes(Point_3 p, std::size_t triangle, const std::vector<Eigen::Vector4d>& planes) const
  {
    const double tol = m_opt.planarity_tolerance * m_h * 0.1;
    Point_3 near = p;
    for(unsigned int it = 0; it < m_opt.projection_iterations; ++it) {
      const auto hit = closest(p, near, triangle);
      p = near = hit.point;
      triangle = hit.triangle;
      const Eigen::Vector3d x = eig(p), n = eig(hit.face_normal);
      double worst = 0;
      Eigen::VectorXd r(planes.size());
      for(std::size_t k = 0; k < planes.size(); ++k) {
        r[Eigen::Index(k)] = planes[k].head<3>().dot(x) - planes[k][3];
        worst = std::max(worst, std::abs(r[Eigen::Index(k)]));
      }
      if(worst <= tol)
        break;
      Eigen::Vector3d e1 = n.unitOrthogonal(), e2 = n.cross(e1);
      Eigen::MatrixXd J(planes.size(), 2);
      for(std::size_t k = 0; k < planes.size(); ++k) {
        J(Eigen::Index(k), 0) = planes[k].head<3>().dot(e1);
        J(Eigen::Index(k), 1) = planes[k].head<3>().dot(e2);
      }
      Eigen::Matrix2d A = J.transpose() * J;
      A += 1e-12 * (1.0 + A.trace()) * Eigen::Matrix2d::Identity();
      const Eigen::Vector2d s = A.ldlt().solve(-J.transpose() * r);
      Eigen::Vector3d step = s[0] * e1 + s[1] * e2;
      if(step.norm() > m_h)
        step *= m_h / step.norm();
      p = Point_3(x[0] + step[0], x[1] + step[1], x[2] + step[2]);
    }
    return closest(p, near, triangle);
  }

  void planarize(const std::vector<std::size_t>& ids, std::vector<char>& planar,
                 const std::vector<Eigen::Vector4d>& planes, const std::vector<Point_3>& smoothed,
                 const std::vector<std::size_t>& smoothed_triangle, Result& res)
  {
    for(std::size_t round = 0; round <= ids.size(); ++round) {
      // Planes through each node.
      std::vector<std::vector<Eigen::Vector4d>> node_planes(m_nodes.size());
      for(std::size_t id : ids)
        if(planar[id]) {
          std::vector<std::size_t> seen;
          for(vertex_descriptor v : m_net.curve(id).vertices) {
            const std::size_t ni = node_id(v);
            if(std::find(seen.begin(), seen.end(), ni) != seen.end())
              continue;
            seen.push_back(ni);
            node_planes[ni].push_back(planes[id]);
          }
        }
      for(std::size_t i = 0; i < m_nodes.size(); ++i) {
        Node& n = m_nodes[i];
        n.pos = smoothed[i];
        n.triangle = smoothed_triangle[i];
        if(n.role != FIXED && !node_planes[i].empty()) {
          const auto hit = onto_planes(smoothed[i], smoothed_triangle[i], node_planes[i]);
          n.pos = hit.point;
          n.triangle = hit.triangle;
        }
      }
      // Verify: every point on its plane, on the surface, not walked away.
      bool rejected = false;
      const double tol = m_opt.planarity_tolerance * m_h;
      for(std::size_t id : ids) {
        if(!planar[id])
          continue;
        bool ok = true;
        for(vertex_descriptor v : m_net.curve(id).vertices) {
          const Node& n = node_of(v);
          const Eigen::Vector3d x = eig(n.pos);
          ok = ok && std::abs(planes[id].head<3>().dot(x) - planes[id][3]) <= tol &&
               len(n.pos - smoothed[node_id(v)]) <= m_opt.planarity_threshold * m_h + tol &&
               (n.role == FIXED || distance_to_surface(n.pos, n.pos, n.triangle) <= tol);
        }
        if(!ok) {
          planar[id] = 0;
          ++res.rejected_planar;
          rejected = true;
        }
      }
      if(!rejected)
        return;
    }
  }

  void straighten(const std::vector<std::size_t>& ids, const std::vector<char>& linear, Result& res)
  {
    for(std::size_t id : ids) {
      if(!linear[id])
        continue;
      const auto& c = m_net.curve(id);
      std::vector<Point_3> cur;
      for(vertex_descriptor v : c.vertices)
        cur.push_back(node_of(v).pos);
      // Anchors: ends and points shared with other curves (or visited twice).
      std::vector<std::size_t> anchors;
      for(std::size_t i = 0; i < cur.size(); ++i)
        if(i == 0 || i + 1 == cur.size() || node_of(c.vertices[i]).uses > 1)
          anchors.push_back(i);
      std::vector<double> s(cur.size(), 0.0);
      for(std::size_t i = 1; i < cur.size(); ++i)
        s[i] = s[i - 1] + len(cur[i] - cur[i - 1]);
      std::vector<Point_3> out = cur;
      bool ok = true;
      for(std::size_t a = 0; a + 1 < anchors.size(); ++a) {
        const std::size_t i0 = anchors[a], i1 = anchors[a + 1];
        const double span = s[i1] - s[i0];
        for(std::size_t i = i0 + 1; i < i1; ++i) {
          const double t = span > 0 ? (s[i] - s[i0]) / span : 0.0;
          out[i] = cur[i0] + t * (cur[i1] - cur[i0]);
          const Node& n = node_of(c.vertices[i]); // out[i] replaces its point
          ok = ok && distance_to_surface(out[i], n.pos, n.triangle) <= m_opt.linearity_threshold * m_h;
        }
      }
      if(!ok)
        continue;
      auto& rc = res.curves[id];
      rc.points = std::move(out);
      rc.shape = Shape::STRAIGHT;
      ++res.straight_curves;
    }
  }

  const Network& m_net;
  const Context& m_ctx;
  const Options& m_opt;
  double m_h;
  Projector m_surface;
  std::vector<Node> m_nodes;
  std::vector<std::size_t> m_node_index;
};

} // namespace internal
} // namespace FlowRep
} // namespace CGAL

#endif // CGAL_FLOWREP_INTERNAL_REGULARIZE_NETWORK_IMPL_H
