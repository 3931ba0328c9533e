// SPDX-License-Identifier: GPL-3.0-or-later
// Regularization of the network geometry (§4.5) and curvature re-alignment
// (§9.4.1): curves stay on the surface, crossings become orthogonal, parallel
// loops become planar, topology is unchanged; re-alignment straightens face
// angles of a jittered torus without leaving the surface.
#include <flowrep_shapes/test_shapes.h>

#include <CGAL/FlowRep/Curve_network.h>
#include <CGAL/FlowRep/Network_summary.h>
#include <CGAL/FlowRep/Mesh_context.h>
#include <CGAL/FlowRep/realign_to_curvature.h>
#include <CGAL/FlowRep/regularize_network.h>
#include <CGAL/FlowRep/internal/hinted_projection.h>
#include <CGAL/FlowRep/internal/surface_projection.h>

#include <CGAL/AABB_face_graph_triangle_primitive.h>
#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/Polygon_mesh_processing/compute_normal.h>
#include <CGAL/Polygon_mesh_processing/triangulate_faces.h>

#include <gtest/gtest.h>

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <random>
#include <vector>

using namespace flowrep_test;
using Context = FR::Mesh_context<Mesh>;
using Network = FR::Curve_network<Mesh>;
using FR::Curve_kind;
using FR::Regularized_shape;
using K = FR::shapes::Kernel;

namespace {

/// Independent distance-to-mesh oracle (CGAL's face-graph AABB tree on a triangulated copy).
struct Mesh_distance
{
  using Primitive = CGAL::AABB_face_graph_triangle_primitive<Mesh>;
  using Tree = CGAL::AABB_tree<CGAL::AABB_traits<K, Primitive>>;
  Mesh tri;
  Tree tree;
  explicit Mesh_distance(const Mesh& m) : tri(m)
  {
    CGAL::Polygon_mesh_processing::triangulate_faces(tri);
    tree.insert(faces(tri).first, faces(tri).second, tri);
    tree.accelerate_distance_queries();
  }
  double operator()(const Point& p) const { return std::sqrt(tree.squared_distance(p)); }
};

struct Torus_setup
{
  FR::shapes::Torus_parameters tp; // defaults of make_shape("torus", 1)
  FR::shapes::Generated_shape shape;
  explicit Torus_setup(double jitter, std::uint32_t seed = 7)
  {
    FR::shapes::Perturbation pert;
    pert.seed = seed;
    pert.jitter = jitter;
    shape = FR::shapes::make_shape("torus", 1.0, pert);
  }
};

/// 8 meridian loops (i = 0, 12, ...) and 8 parallel loops (j = 0, 4, ..., 28): 64 X crossings.
std::vector<std::size_t> add_grid_network(Network& net, const FR::shapes::Torus_parameters& tp, std::vector<int>* parallel_j = nullptr)
{
  std::vector<std::size_t> ids;
  for(int i = 0; i < tp.meridians; i += 12)
    ids.push_back(net.add_curve(torus_meridian(tp, i)));
  for(int j = 0; j < tp.parallels; j += 4) {
    ids.push_back(net.add_curve(torus_parallel(tp, j)));
    if(parallel_j)
      parallel_j->push_back(j);
  }
  return ids;
}

double angle_deg(const K::Vector_3& a, const K::Vector_3& b)
{
  const double c = a * b / std::sqrt(a.squared_length() * b.squared_length());
  return std::acos(std::max(-1.0, std::min(1.0, c))) * 180.0 / pi;
}

/// Mean |angle − 90°| between consecutive segments at the X crossings, with
/// positions taken from `pos(curve id, index in path)`.
template <class Pos>
double mean_crossing_deviation(const Network& net, Pos pos)
{
  double sum = 0;
  std::size_t n = 0;
  for(const auto& j : net.junctions()) {
    if(j.type != FR::Junction_type::X_CROSSING)
      continue;
    const auto& vs = net.visits(j.vertex);
    EXPECT_EQ(vs.size(), 2u);
    K::Vector_3 seg[2][2];
    for(int c = 0; c < 2; ++c) {
      const auto& cu = net.curve(vs[std::size_t(c)].curve);
      const std::size_t k = cu.vertices.size(), p = vs[std::size_t(c)].position;
      const Point x = pos(vs[std::size_t(c)].curve, p);
      seg[c][0] = pos(vs[std::size_t(c)].curve, (p + 1) % k) - x;
      seg[c][1] = pos(vs[std::size_t(c)].curve, (p + k - 1) % k) - x;
    }
    for(int a = 0; a < 2; ++a)
      for(int b = 0; b < 2; ++b) {
        sum += std::abs(angle_deg(seg[0][a], seg[1][b]) - 90.0);
        ++n;
      }
  }
  return n ? sum / double(n) : 0.0;
}

double max_plane_distance(const std::vector<Point>& pts)
{
  Eigen::Vector3d c = Eigen::Vector3d::Zero();
  for(const Point& p : pts)
    c += Eigen::Vector3d(p.x(), p.y(), p.z());
  c /= double(pts.size());
  Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();
  for(const Point& p : pts) {
    const Eigen::Vector3d d = Eigen::Vector3d(p.x(), p.y(), p.z()) - c;
    cov += d * d.transpose();
  }
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es(cov);
  const Eigen::Vector3d nrm = es.eigenvectors().col(0);
  double m = 0;
  for(const Point& p : pts)
    m = std::max(m, std::abs((Eigen::Vector3d(p.x(), p.y(), p.z()) - c).dot(nrm)));
  return m;
}

} // namespace

TEST(Regularize, CurvesStayOnTheSurfaceOfAJitteredTorus)
{
  Torus_setup t(0.25);
  Context ctx(t.shape.mesh);
  Network net(ctx);
  add_grid_network(net, t.tp);
  const auto reg = FR::regularize_network(net);
  const Mesh_distance dist(t.shape.mesh);
  const double diag = ctx.bbox_diagonal(), h = ctx.mean_edge_length();
  std::size_t checked = 0;
  double worst_mesh = 0, worst_true = 0;
  for(std::size_t id : net.curve_ids()) {
    ASSERT_TRUE(reg.has_curve(id));
    ASSERT_EQ(reg.polyline(id).size(), net.curve(id).vertices.size());
    const bool straight = reg.curves[id].shape == Regularized_shape::STRAIGHT;
    for(const Point& p : reg.polyline(id)) {
      const double dm = dist(p);
      const double dt = std::sqrt(CGAL::squared_distance(p, t.shape.project(p)));
      if(straight) {
        EXPECT_LT(dm, 0.5 * h);
      } else {
        worst_mesh = std::max(worst_mesh, dm);
        worst_true = std::max(worst_true, dt);
      }
      ++checked;
    }
  }
  EXPECT_GT(checked, 1000u);
  EXPECT_LT(worst_mesh, 1e-3 * diag);
  EXPECT_LT(worst_true, 1e-3 * diag);
  std::cout << "[regularize] sweeps " << reg.iterations << (reg.converged ? " (converged)" : "")
            << ", planar " << reg.planar_curves << ", rejected planar " << reg.rejected_planar
            << ", max distance to mesh " << worst_mesh / diag << " diag, to torus " << worst_true / diag << " diag\n";
}

// The smoothing starts each projection from the node's previous hit instead of
// the tree's own hint (internal::Surface_projector::closest(p, near, triangle)):
// the result must be the one of the tree's own search, from a near
// hint and from one on the far side of a non-convex (jittered torus) surface,
// and a query at the hint itself must keep the hint's triangle.
TEST(Regularize, ProjectionFromAnEarlierHitFindsTheClosestPoint)
{
  const Torus_setup t(0.2);
  const Mesh& m = t.shape.mesh;
  // (its own fan triangulation is the reference: Mesh_distance splits quads differently)
  const FR::internal::Surface_projector<K> surface(m, get(CGAL::vertex_point, m));
  const Context ctx(m);
  const double h = CGAL::to_double(ctx.mean_edge_length());
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> off(-2.0 * h, 2.0 * h);
  std::vector<Point> pts;
  for(auto v : vertices(m))
    pts.push_back(m.point(v));
  const auto moved = [&](const Point& p) { return Point(p.x() + off(rng), p.y() + off(rng), p.z() + off(rng)); };
  std::size_t queries = 0;
  for(std::size_t i = 0; i < pts.size(); i += 7, ++queries) {
    const Point p = moved(pts[i]);
    const auto plain = surface.closest(p);
    const auto near = surface.closest(moved(p));                // an earlier hit close by
    const auto far = surface.closest(pts[(i + pts.size() / 2) % pts.size()]); // across the hole
    for(const auto& hint : {near, far}) {
      const auto hit = surface.closest(p, hint.point, hint.triangle);
      const double d = std::sqrt(CGAL::squared_distance(p, hit.point));
      ASSERT_NEAR(d, std::sqrt(CGAL::squared_distance(p, plain.point)), 1e-12 * (1 + d)) << "query " << i;
      EXPECT_NEAR(std::sqrt(CGAL::squared_distance(hit.point, plain.point)), 0.0, 1e-9 * h);
      // a tie (closest point on an edge or a vertex) may pick the other triangle, but
      // the interpolated normal there depends on the shared corners only
      EXPECT_NEAR(std::sqrt((hit.normal - plain.normal).squared_length()), 0.0, 1e-9);
    }
    // a point already on the surface: nothing is strictly closer than the hint
    const auto same = surface.closest(near.point, near.point, near.triangle);
    EXPECT_EQ(same.triangle, near.triangle);
    EXPECT_EQ(same.face_normal, near.face_normal);
  }
  EXPECT_GT(queries, 100u);
}

// The hinted search prunes the tree with a tighter sphere than CGAL's (the projection onto
// the hint's triangle) but must give CGAL's answer bit for bit, point and triangle, ties
// included: the last of the triangles sharing a closest edge or vertex, in the tree's order.
// The reference: CGAL's own search with the same hint on a tree of the same triangles.
TEST(Regularize, HintedProjectionGivesTheTreesOwnAnswerBitForBit)
{
  const Torus_setup t(0.2);
  const Mesh& m = t.shape.mesh;
  const FR::internal::Surface_projector<K> surface(m, get(CGAL::vertex_point, m));
  std::vector<K::Triangle_3> triangles; // Surface_projector's fan triangulation, in its order
  for(auto f : faces(m)) {
    std::vector<Point> vs;
    for(auto h : CGAL::halfedges_around_face(halfedge(f, m), m))
      vs.push_back(m.point(target(h, m)));
    for(std::size_t i = 1; i + 1 < vs.size(); ++i)
      triangles.emplace_back(vs[0], vs[i], vs[i + 1]);
  }
  using Primitive = CGAL::AABB_triangle_primitive<K, std::vector<K::Triangle_3>::const_iterator>;
  const CGAL::AABB_tree<CGAL::AABB_traits<K, Primitive>> tree(triangles.cbegin(), triangles.cend());
  const double h = CGAL::to_double(Context(m).mean_edge_length());
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> off(-0.5 * h, 0.5 * h);
  std::size_t queries = 0, ties = 0, other_answers = 0;
  for(auto v : vertices(m)) {
    const Point& x = m.point(v);
    const std::size_t tv = surface.triangle_at_vertex(std::size_t(v));
    // off the surface near the vertex, and straight above it (the vertex is closest:
    // a tie of its triangles where the surface is convex)
    const K::Vector_3 n = CGAL::Polygon_mesh_processing::compute_vertex_normal(v, m);
    const Point moved(x.x() + off(rng), x.y() + off(rng), x.z() + off(rng));
    for(const Point& p : {moved, x + 0.3 * h * n, x}) {
      const auto first = surface.closest(moved); // an earlier hit close by
      for(const auto& [near, tri] : {std::make_pair(x, tv), std::make_pair(first.point, first.triangle)}) {
        const auto hit = surface.closest(p, near, tri);
        const auto ref = tree.closest_point_and_primitive(p, {near, triangles.cbegin() + std::ptrdiff_t(tri)});
        ASSERT_EQ(hit.point, ref.first) << "vertex " << std::size_t(v);
        ASSERT_EQ(hit.triangle, std::size_t(ref.second - triangles.cbegin())) << "vertex " << std::size_t(v);
        ties += hit.point == x && tri != hit.triangle;
        // the shortcut the hinted search does not take: CGAL's search from the projection onto
        // the hint's triangle keeps that triangle at a tie, so it answers otherwise
        const Point on_hint = K().construct_projected_point_3_object()(triangles[tri], p);
        const auto shortcut = tree.closest_point_and_primitive(p, {on_hint, triangles.cbegin() + std::ptrdiff_t(tri)});
        other_answers += shortcut.first != ref.first || shortcut.second != ref.second;
        ++queries;
      }
    }
  }
  EXPECT_GT(queries, 1000u);
  EXPECT_GT(other_answers, 0u); // the ties are there, and their rule matters
  // Points on the surface (an edge's midpoint, a point in a face, a corner), the hinted
  // search run alone: CGAL's answer, and a hint at the point itself is the answer with no
  // triangle projected (the search stops once it holds the query point).
  using Tree = std::decay_t<decltype(tree)>;
  const double slack = FR::internal::hinted_projection_slack(tree);
  std::size_t on_surface = 0;
  for(std::size_t k = 0; k < triangles.size(); ++k) {
    const K::Triangle_3& tr = triangles[k];
    const std::size_t other = (7 * k + 1) % triangles.size();
    for(const Point& p : {CGAL::midpoint(tr[0], tr[1]), tr[0] + 0.3 * (tr[1] - tr[0]) + 0.3 * (tr[2] - tr[0]), tr[2]}) {
      for(std::size_t at : {k, other}) {
        const Tree::Point_and_primitive_id hint(triangles[at][1], triangles.cbegin() + std::ptrdiff_t(at));
        FR::internal::Hinted_projection<Tree> search(p, hint, tree, slack);
        tree.traversal(p, search);
        const auto ref = tree.closest_point_and_primitive(p, hint);
        ASSERT_EQ(search.result().first, ref.first) << k;
        ASSERT_EQ(search.result().second, ref.second) << k;
        on_surface += ref.first == p;
      }
      const Tree::Point_and_primitive_id itself(p, triangles.cbegin() + std::ptrdiff_t(k));
      FR::internal::Hinted_projection<Tree> search(p, itself, tree, slack);
      tree.traversal(p, search);
      EXPECT_EQ(search.projected(), 0u) << k;
      ASSERT_EQ(search.result().second, tree.closest_point_and_primitive(p, itself).second) << k;
    }
  }
  EXPECT_GT(on_surface, triangles.size()); // the search often holds the query point itself
  std::cout << "[regularize] " << queries << " hinted projections, " << ties
            << " at a mesh vertex answered in another triangle than the hint's; the search from the"
               " projection onto the hint's triangle answers otherwise "
            << other_answers << " times\n";
}

// The regularizer starts every projection from a hint, so that the tree never
// builds its own kd-tree hint: a node starts at its mesh vertex with
// triangle_at_vertex(), a triangle with that vertex as a corner. From there a
// query at the vertex returns the vertex itself, and one at a moved point the
// closest point of the tree's own search; a vertex on no face has no triangle.
TEST(Regularize, EveryMeshVertexHasATriangleToStartItsProjectionFrom)
{
  const Torus_setup t(0.2);
  Mesh m = t.shape.mesh;
  const auto lonely = m.add_vertex(Point(10, 10, 10)); // on no face
  const FR::internal::Surface_projector<K> surface(m, get(CGAL::vertex_point, m));
  const double h = CGAL::to_double(Context(t.shape.mesh).mean_edge_length());
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> off(-h, h);
  std::size_t checked = 0;
  for(auto v : vertices(m)) {
    const std::size_t tri = surface.triangle_at_vertex(std::size_t(v.idx())); // Surface_mesh: the index map
    if(v == lonely) {
      EXPECT_EQ(tri, surface.none);
      continue;
    }
    ASSERT_NE(tri, surface.none) << "vertex " << v.idx();
    const Point& p = m.point(v);
    const auto at = surface.closest(p, p, tri);
    EXPECT_EQ(at.point, p); // nothing is closer than the vertex itself
    EXPECT_EQ(at.triangle, tri);
    EXPECT_LT(std::sqrt((at.normal - surface.closest(p).normal).squared_length()), 1e-12);
    if(v.idx() % 5 == 0) {
      const Point q(p.x() + off(rng), p.y() + off(rng), p.z() + off(rng));
      const double d = surface.distance(q);
      EXPECT_NEAR(surface.distance(q, p, tri), d, 1e-12 * (1 + d));
      EXPECT_NEAR(std::sqrt(CGAL::squared_distance(surface.closest(q, p, tri).point, surface.closest(q).point)), 0.0,
                  1e-9 * h);
    }
    ++checked;
  }
  EXPECT_EQ(checked, num_vertices(m) - 1);
  EXPECT_EQ(surface.triangle_at_vertex(num_vertices(m) + 3), surface.none);
}

TEST(Regularize, CrossingsBecomeMoreOrthogonalOnAPerturbedTorus)
{
  Torus_setup t(0.3, 11);
  Context ctx(t.shape.mesh);
  Network net(ctx);
  add_grid_network(net, t.tp);
  ASSERT_EQ(FR::summarize_network_topology(net).junctions.x_crossings, 64u);
  const double before = mean_crossing_deviation(net, [&](std::size_t id, std::size_t i) {
    return ctx.point(net.curve(id).vertices[i]);
  });
  FR::Regularization_options opt;
  opt.make_planar = false; // measure the smoother itself
  const auto reg = FR::regularize_network(net, opt);
  const double after = mean_crossing_deviation(net, [&](std::size_t id, std::size_t i) { return reg.polyline(id)[i]; });
  const auto full = FR::regularize_network(net);
  const double after_full =
      mean_crossing_deviation(net, [&](std::size_t id, std::size_t i) { return full.polyline(id)[i]; });
  std::cout << "[regularize] mean |X-crossing angle - 90 deg|: before " << before << ", smoothed " << after
            << ", smoothed + planarized " << after_full << "\n";
  RecordProperty("crossing_deviation_before_deg", std::to_string(before));
  RecordProperty("crossing_deviation_after_deg", std::to_string(after_full));
  EXPECT_GT(before, 1.0); // the jitter really disturbed them
  EXPECT_LT(after, 0.5 * before);
  EXPECT_LT(after_full, 0.5 * before);
}

TEST(Regularize, ParallelLoopOfAJitteredTorusBecomesPlanar)
{
  Torus_setup t(0.25);
  Context ctx(t.shape.mesh);
  Network net(ctx);
  std::vector<int> js;
  const auto ids = add_grid_network(net, t.tp, &js);
  const double diag = ctx.bbox_diagonal();
  const auto reg = FR::regularize_network(net);
  std::size_t planar_parallels = 0;
  for(std::size_t k = 0; k < js.size(); ++k) {
    const std::size_t id = ids[8 + k];
    if(reg.curves[id].shape == Regularized_shape::PLANAR) {
      ++planar_parallels;
      EXPECT_LT(max_plane_distance(reg.polyline(id)), 1e-3 * diag) << "parallel j = " << js[k];
    }
  }
  // j = 4 (v = 45°): transversal plane; the input loop is not planar.
  const std::size_t id = ids[8 + 1];
  ASSERT_EQ(js[1], 4);
  std::vector<Point> input;
  for(auto v : net.curve(id).vertices)
    input.push_back(ctx.point(v));
  EXPECT_GT(max_plane_distance(input), 1e-3 * diag);
  EXPECT_EQ(reg.curves[id].shape, Regularized_shape::PLANAR);
  EXPECT_LT(max_plane_distance(reg.polyline(id)), 1e-3 * diag);
  // Every parallel except the two tangent ones (j = 8, 24) should make it; meridians too.
  EXPECT_GE(planar_parallels, 6u);
  EXPECT_GE(reg.planar_curves, 14u);
  std::cout << "[regularize] planar parallels " << planar_parallels << " of 8, planar curves " << reg.planar_curves
            << " of 16; parallel j=4 off-plane " << max_plane_distance(input) / diag << " -> "
            << max_plane_distance(reg.polyline(id)) / diag << " diag\n";
}

TEST(Regularize, TopologyIsUnchanged)
{
  Torus_setup t(0.25);
  Context ctx(t.shape.mesh);
  Network net(ctx);
  add_grid_network(net, t.tp);
  // A trim curve and an open flowline ending on it (T junction), to cover fixed points.
  std::vector<V> open;
  for(int j = 0; j <= 10; ++j)
    open.push_back(torus_at(t.tp, 6, j));
  const std::size_t open_id = net.add_curve(make_curve(open));
  const std::size_t trim_id = net.add_curve(torus_parallel(t.tp, 10, Curve_kind::TRIM));
  std::vector<std::vector<V>> paths;
  for(std::size_t id : net.curve_ids())
    paths.push_back(net.curve(id).vertices);
  const auto labels = net.canonical_region_labels();
  const auto summary = FR::summarize_network_topology(net);
  const std::size_t ops = net.operation_count();

  const auto reg = FR::regularize_network(net);

  EXPECT_EQ(net.operation_count(), ops);
  EXPECT_EQ(net.canonical_region_labels(), labels);
  const auto after = FR::summarize_network_topology(net);
  EXPECT_EQ(after.curves, summary.curves);
  EXPECT_EQ(after.junctions.total(), summary.junctions.total());
  EXPECT_EQ(after.regions.size(), summary.regions.size());
  std::size_t k = 0;
  for(std::size_t id : net.curve_ids()) {
    EXPECT_EQ(net.curve(id).vertices, paths[k++]);
    EXPECT_EQ(reg.polyline(id).size(), net.curve(id).vertices.size());
    EXPECT_EQ(reg.curves[id].closed, net.curve(id).closed);
    EXPECT_EQ(reg.curves[id].kind, net.curve(id).kind);
  }
  const auto all = reg.polylines();
  ASSERT_EQ(all.size(), reg.curves.size());
  for(std::size_t id : net.curve_ids())
    EXPECT_EQ(all[id], reg.polyline(id));
  // Shared points are shared: a vertex on several curves has one position.
  for(std::size_t a : net.curve_ids())
    for(std::size_t i = 0; i < net.curve(a).vertices.size(); ++i)
      for(const auto& vi : net.visits(net.curve(a).vertices[i]))
        EXPECT_EQ(reg.polyline(vi.curve)[vi.position], reg.polyline(a)[i]);
  // Everything (incl. the T foot sliding along parallel 0) stays on the surface.
  const Mesh_distance dist(t.shape.mesh);
  for(std::size_t id : net.curve_ids())
    for(const Point& p : reg.polyline(id))
      EXPECT_LT(dist(p), reg.curves[id].shape == Regularized_shape::STRAIGHT ? 0.5 * ctx.mean_edge_length()
                                                                             : 1e-3 * ctx.bbox_diagonal());
  EXPECT_EQ(net.junction_at(open.front()).type, FR::Junction_type::T_FLOWLINE_FLOWLINE);
  EXPECT_NE(reg.polyline(open_id).front(), ctx.point(open.front())); // the foot moved (smoothed)
  // Trim curves keep their geometry, and so does the flowline end on the trim.
  EXPECT_EQ(reg.curves[trim_id].shape, Regularized_shape::TRIM);
  for(std::size_t i = 0; i < net.curve(trim_id).vertices.size(); ++i)
    EXPECT_EQ(reg.polyline(trim_id)[i], ctx.point(net.curve(trim_id).vertices[i]));
  EXPECT_EQ(reg.polyline(open_id).back(), ctx.point(open.back()));
}

TEST(Regularize, CleanTorusStaysPut)
{
  Torus_setup t(0.0);
  Context ctx(t.shape.mesh);
  Network net(ctx);
  add_grid_network(net, t.tp);
  FR::Regularization_options opt;
  opt.make_planar = false;
  const auto reg = FR::regularize_network(net, opt);
  EXPECT_TRUE(reg.converged);
  double worst = 0;
  for(std::size_t id : net.curve_ids())
    for(std::size_t i = 0; i < net.curve(id).vertices.size(); ++i)
      worst = std::max(worst, std::sqrt(CGAL::squared_distance(reg.polyline(id)[i], ctx.point(net.curve(id).vertices[i]))));
  EXPECT_LT(worst, 0.02 * ctx.mean_edge_length());
}

TEST(Regularize, NearLinearFlowlineIsStraightened)
{
  Grid g = make_grid(10, 10, 1.0);
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-0.2, 0.2);
  for(int j = 1; j < 10; ++j)
    for(int i = 1; i < 10; ++i) {
      const Point p = g.mesh.point(g.at(i, j));
      g.mesh.point(g.at(i, j)) = Point(p.x() + u(rng), p.y() + u(rng), 0);
    }
  Context ctx(g.mesh);
  Network net(ctx);
  const std::size_t row = net.add_curve(make_curve(grid_row(g, 5, 0, 10)));
  const std::size_t col = net.add_curve(make_curve(grid_col(g, 5, 0, 10)));
  const auto reg = FR::regularize_network(net);
  for(std::size_t id : {row, col}) {
    ASSERT_EQ(reg.curves[id].shape, Regularized_shape::STRAIGHT) << id;
    const auto& pl = reg.polyline(id);
    // Straight between the anchors (ends and the crossing at index 5).
    for(std::size_t i : {std::size_t(1), std::size_t(4), std::size_t(6), std::size_t(9)}) {
      const std::size_t a = i < 5 ? 0 : 5, b = i < 5 ? 5 : 10;
      const double d = std::sqrt(CGAL::squared_distance(pl[i], K::Line_3(pl[a], pl[b])));
      EXPECT_LT(d, 1e-9);
    }
    for(const Point& p : pl)
      EXPECT_NEAR(p.z(), 0.0, 1e-12);
  }
  EXPECT_EQ(reg.straight_curves, 2u);
  EXPECT_EQ(reg.polyline(row)[5], reg.polyline(col)[5]);
}

TEST(Regularize, RejectsInvalidOptions)
{
  Grid g = make_grid(3, 3);
  Context ctx(g.mesh);
  Network net(ctx);
  FR::Regularization_options opt;
  opt.step = 0;
  EXPECT_THROW(FR::regularize_network(net, opt), std::invalid_argument);
  opt = FR::Regularization_options();
  opt.max_offset = -1;
  EXPECT_THROW(FR::regularize_network(net, opt), std::invalid_argument);
  opt = FR::Regularization_options();
  opt.crease_angle_deg = 200;
  EXPECT_THROW(FR::regularize_network(net, opt), std::invalid_argument);
  EXPECT_NO_THROW(FR::regularize_network(net)); // empty network
}

namespace {

double mean_quad_angle_deviation(const Mesh& m)
{
  double sum = 0;
  std::size_t n = 0;
  for(auto f : m.faces()) {
    std::vector<Point> c;
    for(auto v : CGAL::vertices_around_face(m.halfedge(f), m))
      c.push_back(m.point(v));
    if(c.size() != 4)
      continue;
    for(std::size_t i = 0; i < 4; ++i) {
      sum += std::abs(angle_deg(c[(i + 3) % 4] - c[i], c[(i + 1) % 4] - c[i]) - 90.0);
      ++n;
    }
  }
  return sum / double(n);
}

} // namespace

TEST(Realign, JitteredTorusFaceAnglesApproachTheCleanOnes)
{
  const double clean = mean_quad_angle_deviation(Torus_setup(0.0).shape.mesh);
  Torus_setup t(0.25);
  Mesh& m = t.shape.mesh;
  const Mesh input = m;
  const double jittered = mean_quad_angle_deviation(m);
  // Parallel j = 0 plays a trim curve: its vertices must not move.
  std::vector<V> fixed;
  for(int i = 0; i < t.tp.meridians; ++i)
    fixed.push_back(torus_at(t.tp, i, 0));
  const auto res = FR::realign_to_curvature(m, fixed);
  const double after = mean_quad_angle_deviation(m);
  std::cout << "[realign] mean |quad angle - 90 deg|: clean " << clean << ", jittered " << jittered << ", realigned "
            << after << " (" << res.iterations << " sweeps" << (res.converged ? ", converged" : "") << ")\n";
  EXPECT_GT(jittered - clean, 1.0);
  EXPECT_LE(after - clean, 0.5 * (jittered - clean));
  EXPECT_EQ(res.movable_vertices, m.number_of_vertices() - fixed.size());
  for(V v : fixed)
    EXPECT_EQ(m.point(v), input.point(v));
  const Mesh_distance dist(input);
  const double diag = Context(input).bbox_diagonal();
  double worst = 0, worst_true = 0;
  for(auto v : m.vertices()) {
    worst = std::max(worst, dist(m.point(v)));
    worst_true = std::max(worst_true, std::sqrt(CGAL::squared_distance(m.point(v), t.shape.project(m.point(v)))));
  }
  EXPECT_LT(worst, 1e-3 * diag);
  EXPECT_LT(worst_true, 1e-3 * diag);
}

TEST(Realign, HighValenceAndBorderVerticesStayFixed)
{
  FR::shapes::Perturbation pert;
  pert.seed = 5;
  pert.jitter = 0.2;
  pert.singular_pairs = 2;
  auto band = FR::shapes::make_shape("cylinder_band", 1.0, pert);
  Mesh& m = band.mesh;
  const Mesh input = m;
  const auto res = FR::realign_to_curvature(m, std::vector<V>());
  std::size_t high = 0, border = 0, moved = 0;
  for(auto v : m.vertices()) {
    const bool b = m.is_border(v);
    const bool hv = m.degree(v) > 4;
    high += hv;
    border += b;
    if(b || hv)
      EXPECT_EQ(m.point(v), input.point(v));
    else
      moved += m.point(v) != input.point(v);
  }
  EXPECT_EQ(high, 4u); // two valence-5 vertices per singular pair
  EXPECT_GT(border, 0u);
  EXPECT_GT(moved, m.number_of_vertices() / 2);
  EXPECT_EQ(res.movable_vertices, m.number_of_vertices() - high - border);
  FR::Realignment_options bad;
  bad.step = -1;
  EXPECT_THROW(FR::realign_to_curvature(m, std::vector<V>(), bad), std::invalid_argument);
}

TEST(Regularize, PlainThesisRuleSlidesAParallelTowardsTheEquator)
{
  // Why `curvature_preserving` is the default: the plain Laplacian is a
  // curve-shortening flow; a torus parallel is not a geodesic and slides.
  Torus_setup t(0.0);
  Context ctx(t.shape.mesh);
  Network net(ctx);
  const std::size_t id = net.add_curve(torus_parallel(t.tp, 4));
  FR::Regularization_options opt;
  opt.make_planar = false;
  opt.curvature_preserving = false;
  const auto plain = FR::regularize_network(net, opt);
  opt.curvature_preserving = true;
  const auto kept = FR::regularize_network(net, opt);
  auto max_move = [&](const std::vector<Point>& pl) {
    double m = 0;
    for(std::size_t i = 0; i < pl.size(); ++i)
      m = std::max(m, std::sqrt(CGAL::squared_distance(pl[i], ctx.point(net.curve(id).vertices[i]))));
    return m / ctx.mean_edge_length();
  };
  EXPECT_GT(max_move(plain.polyline(id)), 0.3);
  EXPECT_LT(max_move(kept.polyline(id)), 0.02);
  EXPECT_TRUE(kept.converged);
}

namespace {

/// Walks straight (opposite edge at valence-4 vertices) from halfedge h until
/// the border or back to the start; returns the vertices visited.
std::vector<V> walk_straight(const Mesh& m, Mesh::Halfedge_index h, bool* closed)
{
  std::vector<V> path{m.source(h)};
  *closed = false;
  for(;;) {
    const V v = m.target(h);
    if(v == path.front()) {
      *closed = true;
      break;
    }
    path.push_back(v);
    if(m.is_border(v) || m.degree(v) != 4)
      break;
    h = m.next(m.opposite(m.next(h)));
  }
  return path;
}

} // namespace

class Regularize_band : public ::testing::TestWithParam<const char*>
{};

TEST_P(Regularize_band, FlowlinesBetweenBorderTrimsBecomePlanarOrStraight)
{
  FR::shapes::Perturbation pert;
  pert.seed = 9;
  pert.jitter = 0.2;
  auto shape = FR::shapes::make_shape(GetParam(), 1.0, pert);
  const Mesh& m = shape.mesh;
  Context ctx(m);
  Network net(ctx);
  // The two border loops as trim curves.
  std::vector<std::size_t> trims;
  std::vector<char> done(m.number_of_halfedges(), 0);
  for(auto h : m.halfedges()) {
    if(!m.is_border(h) || done[std::size_t(h)])
      continue;
    std::vector<V> loop;
    for(auto g : CGAL::halfedges_around_face(h, m)) {
      done[std::size_t(g)] = 1;
      loop.push_back(m.target(g));
    }
    trims.push_back(net.add_curve(make_curve(loop, Curve_kind::TRIM, true)));
  }
  ASSERT_EQ(trims.size(), 2u);
  // Six meridian flowlines from border to border, started at bottom-border vertices.
  const std::vector<V> bottom = net.curve(trims[0]).vertices; // a copy: add_curve() reallocates
  std::vector<std::size_t> meridians;
  std::vector<V> middles;
  for(std::size_t k = 0; k < 6; ++k) {
    const V b = bottom[k * bottom.size() / 6];
    Mesh::Halfedge_index up;
    for(auto h : CGAL::halfedges_around_source(b, m))
      if(!m.is_border(m.edge(h)))
        up = h;
    bool closed = false;
    const std::vector<V> path = walk_straight(m, up, &closed);
    ASSERT_FALSE(closed);
    ASSERT_GT(path.size(), 10u);
    meridians.push_back(net.add_curve(make_curve(path)));
    middles.push_back(path[path.size() / 2]);
  }
  // One parallel loop through the middle of the first meridian.
  {
    const auto& mp = net.curve(meridians[0]).vertices;
    const std::size_t i = mp.size() / 2;
    const auto side = m.halfedge(mp[i], mp[i + 1]);
    bool closed = false;
    const auto along = m.next(m.opposite(side)); // leaves mp[i] along the parallel
    const std::vector<V> loop = walk_straight(m, along, &closed);
    ASSERT_TRUE(closed);
    net.add_curve(make_curve(loop, Curve_kind::FLOWLINE, true));
  }
  const std::size_t parallel = net.curve_ids().back();
  const auto reg = FR::regularize_network(net);
  const Mesh_distance dist(m);
  const double diag = ctx.bbox_diagonal(), h = ctx.mean_edge_length();
  for(std::size_t id : trims) {
    EXPECT_EQ(reg.curves[id].shape, Regularized_shape::TRIM);
    for(std::size_t i = 0; i < net.curve(id).vertices.size(); ++i)
      EXPECT_EQ(reg.polyline(id)[i], ctx.point(net.curve(id).vertices[i]));
  }
  std::size_t shaped = 0;
  for(std::size_t id : meridians) {
    const auto s = reg.curves[id].shape;
    shaped += s == Regularized_shape::PLANAR || s == Regularized_shape::STRAIGHT;
    EXPECT_EQ(reg.polyline(id).front(), ctx.point(net.curve(id).vertices.front()));
    EXPECT_EQ(reg.polyline(id).back(), ctx.point(net.curve(id).vertices.back()));
    for(const Point& p : reg.polyline(id))
      EXPECT_LT(dist(p), s == Regularized_shape::STRAIGHT ? 0.5 * h : 1e-3 * diag);
    if(s == Regularized_shape::PLANAR) {
      EXPECT_LT(max_plane_distance(reg.polyline(id)), 1e-3 * diag);
    }
  }
  EXPECT_EQ(shaped, meridians.size());
  EXPECT_EQ(reg.curves[parallel].shape, Regularized_shape::PLANAR);
  EXPECT_LT(max_plane_distance(reg.polyline(parallel)), 1e-3 * diag);
  for(const Point& p : reg.polyline(parallel))
    EXPECT_LT(dist(p), 1e-3 * diag);
  std::cout << "[regularize] " << GetParam() << ": planar " << reg.planar_curves << ", straight "
            << reg.straight_curves << ", rejected " << reg.rejected_planar << "\n";
}

INSTANTIATE_TEST_SUITE_P(Bands, Regularize_band, ::testing::Values("cylinder_band", "hyperboloid_band"));
