// SPDX-License-Identifier: GPL-3.0-or-later
// Principal curvatures (jet fitting) and trim curves on shapes with known answers.
#include <CGAL/FlowRep/compute_principal_curvatures.h>
#include <CGAL/FlowRep/generate_shapes.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

namespace FR = CGAL::FlowRep;
using FR::shapes::Mesh;
using Kernel = FR::shapes::Kernel;

namespace {
const double pi = std::acos(-1.0);
}

// Torus: k2 = -1/r along the meridians, k1 = -cos v / (R + r cos v) along the
// parallels (outward normals, CGAL sign convention).
TEST(PrincipalCurvatures, TorusMatchesAnalytic)
{
  FR::shapes::Torus_parameters tp;
  const double R = tp.major_radius, r = tp.minor_radius;
  const Mesh mesh = FR::shapes::make_torus(tp);
  const auto pc = FR::compute_principal_curvatures(mesh);
  ASSERT_EQ(pc.size(), num_vertices(mesh));
  EXPECT_EQ(pc.number_of_invalid_vertices(), 0u);
  double worst_k1 = 0, worst_k2 = 0, worst_d1 = 0, worst_d2 = 0;
  for(auto v : vertices(mesh)) {
    const auto& p = mesh.point(v);
    const double u = std::atan2(p.y(), p.x());
    const double tv = std::atan2(p.z(), std::hypot(p.x(), p.y()) - R);
    const double k1 = -std::cos(tv) / (R + r * std::cos(tv)), k2 = -1 / r;
    worst_k1 = std::max(worst_k1, std::abs(pc.k1(v) - k1) * r); // relative to max |k| = 1/r
    worst_k2 = std::max(worst_k2, std::abs(pc.k2(v) - k2) / std::abs(k2));
    const Kernel::Vector_3 tu(-std::sin(u), std::cos(u), 0);
    const Kernel::Vector_3 tvv(-std::sin(tv) * std::cos(u), -std::sin(tv) * std::sin(u), std::cos(tv));
    worst_d1 = std::max(worst_d1, std::acos(std::min(1.0, std::abs(pc.d1(v) * tu))) * 180 / pi);
    worst_d2 = std::max(worst_d2, std::acos(std::min(1.0, std::abs(pc.d2(v) * tvv))) * 180 / pi);
  }
  std::printf("worst k1 %g k2 %g d1 %g d2 %g\n", worst_k1, worst_k2, worst_d1, worst_d2);
  EXPECT_LT(worst_k1, 0.03);
  EXPECT_LT(worst_k2, 0.03);
  EXPECT_LT(worst_d1, 2.0);
  EXPECT_LT(worst_d2, 2.0);
}

TEST(PrincipalCurvatures, ThreadCountInvariance)
{
  FR::shapes::Torus_parameters tp;
  tp.meridians = 40;
  tp.parallels = 17;
  const Mesh mesh = FR::shapes::make_torus(tp);
  FR::Principal_curvature_options o1;
  o1.threads = 1;
  const auto ref = FR::compute_principal_curvatures(mesh, o1);
  for(unsigned t : {2u, 3u, 7u}) {
    FR::Principal_curvature_options o;
    o.threads = t;
    const auto pc = FR::compute_principal_curvatures(mesh, o);
    EXPECT_TRUE(pc.k1_values() == ref.k1_values()) << t;
    EXPECT_TRUE(pc.k2_values() == ref.k2_values()) << t;
    EXPECT_TRUE(pc.b0_values() == ref.b0_values()) << t;
    EXPECT_TRUE(pc.b3_values() == ref.b3_values()) << t;
    EXPECT_TRUE(pc.P1_values() == ref.P1_values()) << t;
    EXPECT_TRUE(pc.P2_values() == ref.P2_values()) << t;
    EXPECT_TRUE(pc.d1_values() == ref.d1_values()) << t;
    EXPECT_TRUE(pc.d2_values() == ref.d2_values()) << t;
  }
}
