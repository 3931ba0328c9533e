// SPDX-License-Identifier: GPL-3.0-or-later
// Copyright (c) 2026 The FlowRep developers.
// evaluate_network.h: reconstruction from the network (thesis §8.4,
// doc/design_decisions.md, "Evaluation").

#include <CGAL/FlowRep/evaluate_network.h>

#include <flowrep_shapes/test_shapes.h>

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <string>
#include <vector>

namespace {

using namespace flowrep_test;
using Context = FR::Mesh_context<Mesh>;
using Network = FR::Curve_network<Mesh>;
using FR::Reconstruction_options;
using FR::Reconstruction_result;
using FR::Reconstruction_variant;

FR::shapes::Torus_parameters small_torus()
{
  FR::shapes::Torus_parameters tp;
  tp.meridians = 32;
  tp.parallels = 16;
  return tp;
}

// A torus network of `m` evenly spaced meridians and `p` evenly spaced parallels.
FR::Network_evaluation evaluate_torus(int m, int p)
{
  const auto tp = small_torus();
  const Mesh mesh = FR::shapes::make_torus(tp);
  const Context ctx(mesh);
  Network net(ctx);
  for(int k = 0; k < m; ++k)
    net.add_curve(torus_meridian(tp, k * tp.meridians / m));
  for(int k = 0; k < p; ++k)
    net.add_curve(torus_parallel(tp, k * tp.parallels / p));
  return FR::evaluate_network(net);
}

TEST(EvaluateNetwork, PlanarGridReconstructsExactly)
{
  const Grid g = make_grid(10, 10, 0.5);
  const Context ctx(g.mesh);
  Network net(ctx);
  net.add_curve(make_curve(grid_row(g, 5, 0, 10)));
  net.add_curve(make_curve(grid_col(g, 3, 0, 10)));
  const FR::Network_evaluation e = FR::evaluate_network(net);
  for(const Reconstruction_result* r : {&e.positions, &e.positions_and_normals}) {
    ASSERT_TRUE(r->success) << r->message;
    EXPECT_LT(r->rms_percent, 1e-6);
    EXPECT_LT(r->max_percent, 1e-6);
    EXPECT_NEAR(r->bbox_diagonal, 5.0 * std::sqrt(2.0), 1e-12);
    EXPECT_EQ(r->fixed_vertices + r->faired_vertices, 121u);
  }
  // 121 vertices: 40 on the border, 9 + 9 - 1 inner ones on the two curves.
  EXPECT_EQ(e.positions.fixed_vertices, 57u);
  EXPECT_EQ(e.positions.faired_vertices, 64u);
  EXPECT_GT(e.positions_and_normals.fixed_vertices, e.positions.fixed_vertices);
}

TEST(EvaluateNetwork, FairingIgnoresStartPositions)
{
  // Fairing really moves vertices: perturb the free vertices of a planar grid
  // off the plane; the result is independent of their start, so still planar.
  Grid g = make_grid(8, 8);
  for(int j = 1; j < 8; ++j)
    for(int i = 1; i < 8; ++i)
      if(j != 4)
        g.mesh.point(g.at(i, j)) = Point(i, j, 0.3 * std::sin(double(i * j)));
  // The input surface is now bumpy; the reconstruction is flat, so the error is
  // the bumps' height (> 0) and the faired count is all interior minus the curve.
  const Context ctx(g.mesh);
  Network net(ctx);
  net.add_curve(make_curve(grid_row(g, 4, 0, 8)));
  FR::Reconstruction_mesh<Point> rec;
  const Reconstruction_result r = FR::reconstruct_from_network(net, Reconstruction_options(), &rec);
  ASSERT_TRUE(r.success) << r.message;
  EXPECT_EQ(r.faired_vertices, 7u * 7u - 7u);
  EXPECT_GT(r.max_percent, 0.1);
  ASSERT_EQ(rec.number_of_vertices(), g.mesh.number_of_vertices());
  for(auto v : rec.vertices())
    EXPECT_NEAR(rec.point(v).z(), 0.0, 1e-9);
}

TEST(EvaluateNetwork, TorusErrorDecreasesWithMoreLoops)
{
  const FR::Network_evaluation coarse = evaluate_torus(4, 2);
  const FR::Network_evaluation fine = evaluate_torus(8, 4);
  ASSERT_TRUE(coarse.positions.success) << coarse.positions.message;
  ASSERT_TRUE(fine.positions.success) << fine.positions.message;
  ASSERT_TRUE(coarse.positions_and_normals.success) << coarse.positions_and_normals.message;
  ASSERT_TRUE(fine.positions_and_normals.success) << fine.positions_and_normals.message;
  EXPECT_GT(coarse.positions.rms_percent, 1e-4);
  EXPECT_GT(fine.positions.rms_percent, 0.0);
  EXPECT_LT(fine.positions.rms_percent, coarse.positions.rms_percent);
  EXPECT_LT(fine.positions.max_percent, coarse.positions.max_percent);
  EXPECT_LE(fine.positions_and_normals.rms_percent, coarse.positions_and_normals.rms_percent);
  EXPECT_GE(coarse.positions.rms_faired_percent, coarse.positions.rms_percent);
  EXPECT_GT(coarse.positions.faired_vertices, fine.positions.faired_vertices);
  // The one-ring pins the tangent plane: no worse than positions only.
  EXPECT_LE(coarse.positions_and_normals.rms_percent, coarse.positions.rms_percent);
  EXPECT_LE(fine.positions_and_normals.rms_percent, fine.positions.rms_percent);
  EXPECT_LE(coarse.positions_and_normals.max_percent, coarse.positions.max_percent);
  std::printf("torus 32x16: 4m+2p positions rms %.4f%% max %.4f%%, +normals rms %.4f%% max %.4f%%\n",
              coarse.positions.rms_percent, coarse.positions.max_percent,
              coarse.positions_and_normals.rms_percent, coarse.positions_and_normals.max_percent);
  std::printf("torus 32x16: 8m+4p positions rms %.4f%% max %.4f%%, +normals rms %.4f%% max %.4f%%\n",
              fine.positions.rms_percent, fine.positions.max_percent, fine.positions_and_normals.rms_percent,
              fine.positions_and_normals.max_percent);
}

TEST(EvaluateNetwork, ClosedMeshWithoutCurvesIsNotEvaluable)
{
  const auto tp = small_torus();
  const Mesh mesh = FR::shapes::make_torus(tp);
  const Context ctx(mesh);
  const Network net(ctx);
  const FR::Network_evaluation e = FR::evaluate_network(net);
  for(const Reconstruction_result* r : {&e.positions, &e.positions_and_normals}) {
    EXPECT_FALSE(r->success);
    EXPECT_FALSE(r->message.empty());
    EXPECT_EQ(r->fixed_vertices, 0u);
  }
}

TEST(EvaluateNetwork, FreeComponentWithoutFixedVertexIsNotEvaluable)
{
  // Two disjoint tori, a network only on the first: the second has no boundary condition.
  const auto tp = small_torus();
  Mesh mesh = FR::shapes::make_torus(tp);
  const Mesh other = FR::shapes::make_torus(tp);
  const auto offset = std::uint32_t(mesh.number_of_vertices());
  for(auto v : other.vertices())
    mesh.add_vertex(other.point(v) + FR::shapes::Kernel::Vector_3(5, 0, 0));
  for(auto f : other.faces()) {
    std::vector<V> vs;
    for(auto v : CGAL::vertices_around_face(other.halfedge(f), other))
      vs.push_back(V(std::uint32_t(v) + offset));
    mesh.add_face(vs);
  }
  const Context ctx(mesh);
  Network net(ctx);
  net.add_curve(torus_meridian(tp, 0));
  const Reconstruction_result r = FR::reconstruct_from_network(net);
  EXPECT_FALSE(r.success);
  EXPECT_NE(r.message.find("touch no fixed vertex"), std::string::npos) << r.message;
}

TEST(EvaluateNetwork, BadContinuityIsReported)
{
  const Grid g = make_grid(4, 4);
  const Context ctx(g.mesh);
  const Network net(ctx);
  Reconstruction_options o;
  o.fairing_continuity = 3;
  const Reconstruction_result r = FR::reconstruct_from_network(net, o);
  EXPECT_FALSE(r.success);
  EXPECT_FALSE(r.message.empty());
  // The grid without curves is still evaluable (its border is fixed): flat, 0 error.
  const Reconstruction_result ok = FR::reconstruct_from_network(net);
  ASSERT_TRUE(ok.success) << ok.message;
  EXPECT_EQ(ok.faired_vertices, 9u);
  EXPECT_LT(ok.max_percent, 1e-6);
}

} // namespace
