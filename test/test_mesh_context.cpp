// SPDX-License-Identifier: GPL-3.0-or-later
// Mesh_context on shapes whose values are known analytically.
#include <CGAL/FlowRep/Mesh_context.h>
#include <flowrep_shapes/generate_shapes.h>

#include <gtest/gtest.h>

#include <cmath>

namespace FR = CGAL::FlowRep;
using FR::shapes::Mesh;

namespace {
const double pi = std::acos(-1.0);
}

TEST(MeshContext, TorusCountsAndRegularity)
{
  FR::shapes::Torus_parameters tp;
  tp.meridians = 24;
  tp.parallels = 12;
  const Mesh mesh = FR::shapes::make_torus(tp);
  const FR::Mesh_context<Mesh> ctx(mesh);
  EXPECT_EQ(ctx.number_of_vertices(), 24u * 12u);
  EXPECT_EQ(ctx.number_of_faces(), 24u * 12u);
  EXPECT_EQ(ctx.number_of_edges(), 2u * 24u * 12u);
  for(auto v : vertices(mesh)) {
    EXPECT_EQ(ctx.valence(v), 4u);
    EXPECT_TRUE(ctx.is_regular(v));
    EXPECT_FALSE(ctx.is_border(v));
  }
  for(auto e : edges(mesh))
    EXPECT_FALSE(ctx.is_border(e));
}

TEST(MeshContext, TorusMeanEdgeLengthAndNormals)
{
  FR::shapes::Torus_parameters tp;
  tp.meridians = 96;
  tp.parallels = 32;
  const double R = tp.major_radius, r = tp.minor_radius;
  const Mesh mesh = FR::shapes::make_torus(tp);
  const FR::Mesh_context<Mesh> ctx(mesh);

  // Exact chord lengths: meridian edges (along v) have length 2 r sin(pi/n_v);
  // parallel edges at tube angle v have 2 (R + r cos v) sin(pi/n_u).
  double total = 0;
  for(int j = 0; j < tp.parallels; ++j) {
    const double v = 2 * pi * j / tp.parallels;
    total += 2 * r * std::sin(pi / tp.parallels) + 2 * (R + r * std::cos(v)) * std::sin(pi / tp.meridians);
  }
  const double expected = total * tp.meridians / double(ctx.number_of_edges());
  EXPECT_NEAR(ctx.mean_edge_length(), expected, 1e-12);

  // Outward unit normals: n = (cos v cos u, cos v sin u, sin v); the discrete
  // normal agrees with it up to O(h^2).
  double worst = 0;
  for(auto v : vertices(mesh)) {
    const auto& p = mesh.point(v);
    const double u = std::atan2(p.y(), p.x());
    const double rho = std::hypot(p.x(), p.y());
    const double tv = std::atan2(p.z(), rho - R);
    const auto& n = ctx.vertex_normal(v);
    const double dot = n.x() * std::cos(tv) * std::cos(u) + n.y() * std::cos(tv) * std::sin(u) + n.z() * std::sin(tv);
    worst = std::max(worst, std::acos(std::min(1.0, dot)) * 180 / pi);
    EXPECT_NEAR(std::sqrt(n.squared_length()), 1.0, 1e-12);
  }
  EXPECT_LT(worst, 1.0) << "worst vertex normal deviation in degrees";

  // Bounding box: [-(R+r), R+r]^2 x [-r, r] up to the grid's sampling of the extremes.
  const double diag = std::sqrt(2 * 4 * (R + r) * (R + r) + 4 * r * r);
  EXPECT_NEAR(ctx.bbox_diagonal(), diag, 1e-2 * diag);

  // Face areas sum to the torus area 4 pi^2 R r (up to discretisation).
  double area = 0;
  for(auto f : faces(mesh))
    area += ctx.face_area(f);
  EXPECT_NEAR(area, 4 * pi * pi * R * r, 0.01 * 4 * pi * pi * R * r);
}

TEST(MeshContext, BorderAndIrregularVertices)
{
  // A 3x3 grid of unit quads: 16 vertices, corners valence 2, edge-mids valence 3, inner 4.
  Mesh mesh;
  Mesh::Vertex_index vid[4][4];
  for(int i = 0; i < 4; ++i)
    for(int j = 0; j < 4; ++j)
      vid[i][j] = mesh.add_vertex(FR::shapes::Kernel::Point_3(i, j, 0));
  for(int i = 0; i < 3; ++i)
    for(int j = 0; j < 3; ++j)
      mesh.add_face(vid[i][j], vid[i + 1][j], vid[i + 1][j + 1], vid[i][j + 1]);
  const FR::Mesh_context<Mesh> ctx(mesh);
  int corners = 0, border_regular = 0, inner = 0, border_edges = 0;
  for(auto v : vertices(mesh)) {
    if(ctx.valence(v) == 2) {
      ++corners;
      EXPECT_TRUE(ctx.is_border(v));
      EXPECT_FALSE(ctx.is_regular(v));
    } else if(ctx.is_border(v)) {
      ++border_regular;
      EXPECT_TRUE(ctx.is_regular(v));
    } else {
      ++inner;
      EXPECT_EQ(ctx.valence(v), 4u);
    }
    EXPECT_NEAR(ctx.vertex_normal(v).z(), 1.0, 1e-12);
  }
  for(auto e : edges(mesh))
    border_edges += ctx.is_border(e) ? 1 : 0;
  EXPECT_EQ(corners, 4);
  EXPECT_EQ(border_regular, 8);
  EXPECT_EQ(inner, 4);
  EXPECT_EQ(border_edges, 12);
  EXPECT_DOUBLE_EQ(ctx.mean_edge_length(), 1.0);
  EXPECT_NEAR(ctx.bbox_diagonal(), std::sqrt(18.0), 1e-12);
}
