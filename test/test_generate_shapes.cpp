// SPDX-License-Identifier: GPL-3.0-or-later
// The shape generator (generate_shapes.h): topology, counts, orientation,
// curvature alignment, smoothness bounds (doc/design_decisions.md, "Test
// shapes") and the perturbations.
#include <flowrep_shapes/generate_shapes.h>

#include <CGAL/boost/graph/helpers.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>
#include <sstream>
#include <cmath>
#include <map>
#include <string>
#include <vector>

namespace S = CGAL::FlowRep::shapes;
using S::Mesh;
using S::Point_3;
using S::Vector_3;

namespace {

const double pi = std::acos(-1.0);
const double deg = 180.0 / pi;

struct Stats
{
  std::size_t vertices = 0, quads = 0, triangles = 0, other = 0, border_loops = 0;
  std::map<std::size_t, std::size_t> irregular; // valence -> count (interior != 4, border != 3)
  std::size_t irregular_count() const
  {
    std::size_t n = 0;
    for(const auto& kv : irregular)
      n += kv.second;
    return n;
  }
};

Stats stats(const Mesh& m)
{
  Stats s;
  s.vertices = m.number_of_vertices();
  for(auto f : m.faces()) {
    const auto d = m.degree(f);
    (d == 4 ? s.quads : d == 3 ? s.triangles : s.other)++;
  }
  for(auto v : m.vertices()) {
    const auto d = m.degree(v);
    if(d != (m.is_border(v) ? 3u : 4u))
      ++s.irregular[d];
  }
  std::vector<bool> seen(m.number_of_halfedges(), false);
  for(auto h : m.halfedges())
    if(m.is_border(h) && !seen[std::size_t(h)]) {
      ++s.border_loops;
      for(auto g : CGAL::halfedges_around_face(h, m))
        seen[std::size_t(g)] = true;
    }
  return s;
}

Vector_3 newell(const Mesh& m, Mesh::Face_index f)
{
  double x = 0, y = 0, z = 0;
  for(auto h : CGAL::halfedges_around_face(m.halfedge(f), m)) {
    const Point_3 &a = m.point(m.source(h)), &b = m.point(m.target(h));
    x += (a.y() - b.y()) * (a.z() + b.z());
    y += (a.z() - b.z()) * (a.x() + b.x());
    z += (a.x() - b.x()) * (a.y() + b.y());
  }
  return Vector_3(0.5 * x, 0.5 * y, 0.5 * z);
}

Point_3 centroid(const Mesh& m, Mesh::Face_index f)
{
  double x = 0, y = 0, z = 0;
  int n = 0;
  for(auto v : CGAL::vertices_around_face(m.halfedge(f), m)) {
    x += m.point(v).x(), y += m.point(v).y(), z += m.point(v).z();
    ++n;
  }
  return Point_3(x / n, y / n, z / n);
}

double det(const Point_3& a, const Point_3& b, const Point_3& c)
{
  return CGAL::determinant(a - CGAL::ORIGIN, b - CGAL::ORIGIN, c - CGAL::ORIGIN);
}

// Signed volume; border loops are closed by a fan from their centroid, so an
// open surface with outward normals also gets a positive value.
double signed_volume(const Mesh& m)
{
  double v = 0;
  for(auto f : m.faces()) {
    const auto h0 = m.halfedge(f);
    const Point_3& a = m.point(m.source(h0));
    for(auto h = m.next(h0); m.target(h) != m.source(h0); h = m.next(h))
      v += det(a, m.point(m.source(h)), m.point(m.target(h)));
  }
  std::vector<bool> seen(m.number_of_halfedges(), false);
  for(auto h : m.halfedges())
    if(m.is_border(h) && !seen[std::size_t(h)]) {
      double x = 0, y = 0, z = 0;
      int n = 0;
      for(auto g : CGAL::halfedges_around_face(h, m)) {
        seen[std::size_t(g)] = true;
        x += m.point(m.target(g)).x(), y += m.point(m.target(g)).y(), z += m.point(m.target(g)).z();
        ++n;
      }
      const Point_3 c(x / n, y / n, z / n);
      for(auto g : CGAL::halfedges_around_face(h, m))
        v += det(c, m.point(m.source(g)), m.point(m.target(g)));
    }
  return v / 6.0;
}

double mean_edge_length(const Mesh& m)
{
  double s = 0;
  for(auto e : m.edges())
    s += std::sqrt(CGAL::squared_distance(m.point(m.vertex(e, 0)), m.point(m.vertex(e, 1))));
  return s / double(m.number_of_edges());
}

// Mean / max angle (degrees) between mesh edges and the nearest analytic
// principal direction, over the edges whose midpoint has defined directions.
struct Alignment
{
  double mean = 0, max = 0;
  std::size_t measured = 0, edges = 0;
};

Alignment alignment(const S::Generated_shape& s)
{
  Alignment a;
  double sum = 0;
  for(auto e : s.mesh.edges()) {
    ++a.edges;
    const Point_3 &p = s.mesh.point(s.mesh.vertex(e, 0)), &q = s.mesh.point(s.mesh.vertex(e, 1));
    const S::Principal_directions pd = s.principal_directions(CGAL::midpoint(p, q));
    if(!pd.defined)
      continue;
    Vector_3 d = q - p;
    const Vector_3 n = CGAL::cross_product(pd.d1, pd.d2);
    d = d - (d * n) * n; // tangential part
    d = d / std::sqrt(d.squared_length());
    const double c = std::min(1.0, std::max(std::abs(d * pd.d1), std::abs(d * pd.d2)));
    const double ang = std::acos(c) * deg;
    sum += ang;
    a.max = std::max(a.max, ang);
    ++a.measured;
  }
  a.mean = a.measured ? sum / double(a.measured) : 0.0;
  return a;
}

// No face folds over: every face normal agrees with its vertices' normals.
bool no_fold(const Mesh& m)
{
  std::vector<Vector_3> vn(m.number_of_vertices(), Vector_3(0, 0, 0));
  for(auto f : m.faces())
    for(auto v : CGAL::vertices_around_face(m.halfedge(f), m))
      vn[std::size_t(v)] = vn[std::size_t(v)] + newell(m, f);
  for(auto f : m.faces()) {
    Vector_3 nf = newell(m, f);
    nf = nf / std::sqrt(nf.squared_length());
    for(auto v : CGAL::vertices_around_face(m.halfedge(f), m)) {
      const Vector_3 n = vn[std::size_t(v)] / std::sqrt(vn[std::size_t(v)].squared_length());
      if(nf * n < 0.2)
        return false;
    }
  }
  return true;
}

std::vector<Point_3> points(const Mesh& m)
{
  std::vector<Point_3> p;
  for(auto v : m.vertices())
    p.push_back(m.point(v));
  return p;
}

// Expected structure of the default (scale 1) clean shapes, from the
// construction (s = 2πR/sectors is the target spacing):
struct Expected
{
  std::string name;
  std::size_t vertices, quads, triangles, border_loops;
  std::map<std::size_t, std::size_t> irregular; // valence -> count
  double volume;                                  // analytic, 0 = not checked
  double volume_tolerance;                        // relative
};

const double box_volume = [] {
  const double A = 0.8, B = 0.5, C = 0.3, r = 0.5; // inner half extents, radius
  return 8 * A * B * C + 8 * r * (A * B + B * C + C * A) + 2 * pi * r * r * (A + B + C) + 4.0 / 3 * pi * r * r * r;
}();

const std::vector<Expected> expected = {
    // 96 x 32 grid.
    {"torus", 3072, 3072, 0, 0, {}, 2 * pi * pi * 1.0 * 0.4 * 0.4, 0.01},
    // side 64 x 20 rows; caps 16x16 + 4 rings x 64 each; 4 valence-3 corners per cap.
    {"capped_cylinder", 2306, 2304, 0, 0, {{3, 8}}, pi * 2.0, 0.01},
    // rows: fillet 8, wall 8, cone 4, neck fillet 7, neck 10 = 37; disk 16x16 + 4 rings.
    {"vase", 2913, 2880, 0, 1, {{3, 4}}, 0, 0},
    // 80 sectors x 35 rows, the first and last rows are pole fans of triangles.
    {"spheroid", 2722, 2640, 160, 0, {{80, 2}}, 4.0 / 3 * pi * 1.0 * 1.0 * 0.75, 0.01},
    // lattice (10+20) x (10+13) x (10+8): 2 (30·23 + 23·18 + 18·30) quads, 8 valence-3 corners.
    {"rounded_box", 3290, 3288, 0, 0, {{3, 8}}, box_volume, 0.01},
    // 96 x 23.
    {"cylinder_band", 2304, 2208, 0, 2, {}, 0, 0},
    // 80 x 28.
    {"hyperboloid_band", 2320, 2240, 0, 2, {}, 0, 0},
    // side 64 x (2 + 18 + 2) rows; caps 16x16 + 4 rings.
    {"beveled_crease", 2434, 2432, 0, 0, {{3, 8}}, 0, 0},
};

class Shape : public ::testing::TestWithParam<Expected>
{};

} // namespace

TEST(Shapes, RegistryListsEveryShape)
{
  const auto names = S::shape_names();
  ASSERT_EQ(names.size(), expected.size());
  for(std::size_t i = 0; i < names.size(); ++i)
    EXPECT_EQ(names[i], expected[i].name);
  EXPECT_THROW(S::make_shape("teapot"), std::invalid_argument);
  EXPECT_THROW(S::make_shape("torus", 0.1), std::invalid_argument);
  EXPECT_THROW(S::make_shape("torus", 20.0), std::invalid_argument);
}

TEST(Shapes, RegistryTorusIsMakeTorus)
{
  const S::Generated_shape s = S::make_shape("torus");
  const Mesh t = S::make_torus();
  ASSERT_EQ(s.mesh.number_of_vertices(), t.number_of_vertices());
  EXPECT_EQ(points(s.mesh), points(t));
}

TEST(Shapes, PublicMakersMatchRegistry)
{
  EXPECT_EQ(points(S::make_capped_cylinder()), points(S::make_shape("capped_cylinder").mesh));
  EXPECT_EQ(points(S::make_vase()), points(S::make_shape("vase").mesh));
  EXPECT_EQ(points(S::make_spheroid()), points(S::make_shape("spheroid").mesh));
  EXPECT_EQ(points(S::make_rounded_box()), points(S::make_shape("rounded_box").mesh));
  EXPECT_EQ(points(S::make_cylinder_band()), points(S::make_shape("cylinder_band").mesh));
  EXPECT_EQ(points(S::make_hyperboloid_band()), points(S::make_shape("hyperboloid_band").mesh));
  EXPECT_EQ(points(S::make_beveled_cylinder()), points(S::make_shape("beveled_crease").mesh));
}

TEST(Shapes, InvalidParametersThrow)
{
  S::Capped_cylinder_parameters cp;
  cp.sectors = 30; // not a multiple of 4
  EXPECT_THROW(S::make_capped_cylinder(cp), std::invalid_argument);
  S::Rounded_box_parameters bp;
  bp.rounding_rows = 3;
  EXPECT_THROW(S::make_rounded_box(bp), std::invalid_argument);
  bp.rounding_rows = 10;
  bp.radius = 0.9;
  EXPECT_THROW(S::make_rounded_box(bp), std::invalid_argument);
  S::Vase_parameters vp;
  vp.height = 1.0; // below the shoulder
  EXPECT_THROW(S::make_vase(vp), std::invalid_argument);
}

namespace {

// Normal of a planar face from its first two edges.
Vector_3 face_normal(const Mesh& m, Mesh::Face_index f)
{
  const auto h = m.halfedge(f);
  const Point_3 &a = m.point(m.source(h)), &b = m.point(m.target(h)), &c = m.point(m.target(m.next(h)));
  const Vector_3 n = CGAL::cross_product(b - a, c - b);
  return n / std::sqrt(n.squared_length());
}

// A valid all-quad disk (one border loop) of `nv` vertices and `nq` quads.
void expect_open_quad_disk(const Mesh& m, std::size_t nv, std::size_t nq)
{
  ASSERT_TRUE(CGAL::is_valid_polygon_mesh(m));
  const Stats st = stats(m);
  EXPECT_EQ(st.vertices, nv);
  EXPECT_EQ(st.quads, nq);
  EXPECT_EQ(st.triangles + st.other, 0u);
  EXPECT_EQ(st.border_loops, 1u);
}

} // namespace

TEST(Shapes, QuadGridAndCylinderPatchIndexingAndGeometry)
{
  S::Quad_grid_parameters gp;
  gp.x_cells = 5;
  gp.y_cells = 3;
  gp.spacing = 0.5;
  const Mesh g = S::make_quad_grid(gp);
  expect_open_quad_disk(g, 24, 15);
  EXPECT_EQ(std::size_t(S::quad_grid_vertex(gp, 4, 2)), 4u + 2u * 6u);
  EXPECT_EQ(g.point(S::quad_grid_vertex(gp, 4, 2)), Point_3(2.0, 1.0, 0));
  for(auto f : g.faces()) // normal +z
    EXPECT_GT(face_normal(g, f).z(), 0.999);

  S::Cylinder_patch_parameters cp;
  cp.segments = 6;
  cp.rows = 2;
  cp.angle = 90;
  cp.radius = 2.0;
  const Mesh c = S::make_cylinder_patch(cp);
  expect_open_quad_disk(c, 21, 12);
  // Default height: square faces, rows · ρθ / segments = 2 · 2 (π/2) / 6.
  const Point_3 top = c.point(S::cylinder_patch_vertex(cp, 6, 2));
  EXPECT_NEAR(top.x(), 0.0, 1e-12);
  EXPECT_NEAR(top.y(), 2.0, 1e-12);
  EXPECT_NEAR(top.z(), 2 * 2.0 * (pi / 2) / 6, 1e-12);
  for(auto v : c.vertices())
    EXPECT_NEAR(std::hypot(c.point(v).x(), c.point(v).y()), 2.0, 1e-12);
  for(auto f : c.faces()) { // outward: the normal points away from the axis
    const Vector_3 n = face_normal(c, f);
    const Point_3 p = c.point(c.target(c.halfedge(f)));
    EXPECT_GT(n.x() * p.x() + n.y() * p.y(), 0);
  }
  cp.height = 3.0;
  EXPECT_DOUBLE_EQ(S::make_cylinder_patch(cp).point(S::cylinder_patch_vertex(cp, 0, 2)).z(), 3.0);

  S::Torus_parameters tp;
  tp.meridians = 8;
  tp.parallels = 5;
  const Mesh t = S::make_torus(tp);
  EXPECT_EQ(std::size_t(S::torus_vertex(tp, 3, 2)), 2u + 3u * 5u);
  EXPECT_EQ(S::torus_vertex(tp, -1, 7), S::torus_vertex(tp, 7, 2)); // wraps both ways
  const Point_3 q = t.point(S::torus_vertex(tp, 2, 0)); // u = π/2, v = 0
  EXPECT_NEAR(q.y(), tp.major_radius + tp.minor_radius, 1e-12);

  gp.x_cells = 0;
  EXPECT_THROW(S::make_quad_grid(gp), std::invalid_argument);
  cp.angle = 360;
  EXPECT_THROW(S::make_cylinder_patch(cp), std::invalid_argument);
  cp.angle = 90;
  cp.height = -1;
  EXPECT_THROW(S::make_cylinder_patch(cp), std::invalid_argument);
}

TEST_P(Shape, CountsTopologyAndValidity)
{
  const Expected& ex = GetParam();
  const S::Generated_shape s = S::make_shape(ex.name);
  ASSERT_TRUE(CGAL::is_valid_polygon_mesh(s.mesh));
  const Stats st = stats(s.mesh);
  EXPECT_EQ(st.vertices, ex.vertices);
  EXPECT_EQ(st.quads, ex.quads);
  EXPECT_EQ(st.triangles, ex.triangles);
  EXPECT_EQ(st.other, 0u);
  EXPECT_EQ(st.border_loops, ex.border_loops);
  EXPECT_EQ(s.border_loops, ex.border_loops);
  EXPECT_EQ(s.closed, ex.border_loops == 0);
  EXPECT_EQ(CGAL::is_closed(s.mesh), ex.border_loops == 0);
  EXPECT_EQ(st.irregular, ex.irregular);
  // Euler characteristic: sphere 2, torus 0, disk (vase) 1, annulus 0.
  const long chi = long(s.mesh.number_of_vertices()) - long(s.mesh.number_of_edges()) + long(s.mesh.number_of_faces());
  const long expected_chi = ex.name == "torus" ? 0 : ex.border_loops == 0 ? 2 : 2 - long(ex.border_loops);
  EXPECT_EQ(chi, expected_chi);
  // Feature labels: border edges are BORDER and vice versa.
  const auto fm = s.mesh.property_map<Mesh::Edge_index, S::Edge_feature>("e:flowrep_feature");
  ASSERT_TRUE(fm.second);
  for(auto e : s.mesh.edges())
    EXPECT_EQ(s.mesh.is_border(e), fm.first[e] == S::Edge_feature::BORDER);
}

TEST_P(Shape, OutwardOrientation)
{
  const Expected& ex = GetParam();
  const S::Generated_shape s = S::make_shape(ex.name);
  const double vol = signed_volume(s.mesh);
  EXPECT_GT(vol, 0.0);
  if(ex.volume > 0) {
    EXPECT_NEAR(vol, ex.volume, ex.volume * ex.volume_tolerance);
  }
  // No face is folded, and every vertex lies on the analytic surface.
  EXPECT_TRUE(no_fold(s.mesh));
  for(auto v : s.mesh.vertices())
    ASSERT_LT(std::sqrt(CGAL::squared_distance(s.mesh.point(v), s.project(s.mesh.point(v)))), 1e-9);
}

TEST_P(Shape, CurvatureAligned)
{
  const Expected& ex = GetParam();
  const S::Generated_shape s = S::make_shape(ex.name);
  const Alignment a = alignment(s);
  EXPECT_LT(a.mean, 1.0) << ex.name;
  EXPECT_LT(a.max, 1.0) << ex.name;
  // The measure is not vacuous: a good share of the edges has defined directions.
  EXPECT_GT(double(a.measured), 0.2 * double(a.edges)) << ex.name;
}

// doc/design_decisions.md, "Test shapes": curvature radius >= 3 mean edge
// lengths on every smooth part and roundings over >= 4 edge rows, at every
// resolution; measured on the mesh (dihedral angle across each smooth edge /
// distance of the face centroids).
TEST_P(Shape, SmoothPartsAreSmoothAtEveryResolution)
{
  const Expected& ex = GetParam();
  for(const double scale : {0.75, 1.0, 2.0}) {
    const S::Generated_shape s = S::make_shape(ex.name, scale);
    const Mesh& m = s.mesh;
    const double h = mean_edge_length(m);
    EXPECT_GE(s.min_curvature_radius, 3 * h) << ex.name << " scale " << scale;
    if(s.min_rounding_rows > 0) {
      EXPECT_GE(s.min_rounding_rows, 4);
    }
    const auto fm = m.property_map<Mesh::Edge_index, S::Edge_feature>("e:flowrep_feature").first;
    double min_radius = std::numeric_limits<double>::infinity(), max_smooth = 0, min_crease = 180;
    double bevel = 0, bevel_side = 0;
    std::size_t creases = 0, bevels = 0;
    for(auto e : m.edges()) {
      if(m.is_border(e))
        continue;
      const auto h0 = m.halfedge(e);
      const auto f0 = m.face(h0), f1 = m.face(m.opposite(h0));
      Vector_3 n0 = newell(m, f0), n1 = newell(m, f1);
      n0 = n0 / std::sqrt(n0.squared_length());
      n1 = n1 / std::sqrt(n1.squared_length());
      const double ang = std::acos(std::max(-1.0, std::min(1.0, n0 * n1)));
      switch(fm[e]) {
      case S::Edge_feature::SMOOTH: {
        max_smooth = std::max(max_smooth, ang * deg);
        const double d = std::sqrt(CGAL::squared_distance(centroid(m, f0), centroid(m, f1)));
        if(ang > 1e-9)
          min_radius = std::min(min_radius, d / ang);
        break;
      }
      case S::Edge_feature::CREASE:
        min_crease = std::min(min_crease, ang * deg);
        ++creases;
        break;
      case S::Edge_feature::BEVEL:
        bevel = std::max(bevel, ang * deg);
        ++bevels;
        break;
      case S::Edge_feature::BEVEL_SIDE:
        bevel_side = std::max(bevel_side, ang * deg);
        break;
      default: break;
      }
    }
    EXPECT_GE(min_radius, 3 * h) << ex.name << " scale " << scale;
    // A 90° rounding over >= 4 rows turns by <= 22.5° per row.
    EXPECT_LE(max_smooth, 22.5) << ex.name << " scale " << scale;
    if(creases > 0) {
      EXPECT_GE(min_crease, 59.0) << ex.name;
    }
    if(ex.name == "capped_cylinder") {
      EXPECT_EQ(creases, 2 * std::size_t(std::lround(64 * scale / 4) * 4));
    }
    if(ex.name == "vase") {
      EXPECT_EQ(creases, std::size_t(std::lround(64 * scale / 4) * 4));
    }
    if(ex.name == "beveled_crease") {
      EXPECT_EQ(creases, 0u);
      EXPECT_EQ(bevels, 2 * std::size_t(std::lround(64 * scale / 4) * 4));
      EXPECT_NEAR(bevel, 45.0, 0.5);      // the middle ring
      EXPECT_NEAR(bevel_side, 22.5, 0.5); // the two outer rings
    }
  }
}

// data/<name>.obj is the default clean shape, written by
// `make_shapes data` with 17 significant digits (exact round trip).
TEST_P(Shape, BundledDataMatchesGenerator)
{
  const Expected& ex = GetParam();
  std::ifstream in(std::string(FLOWREP_DATA_DIR) + "/" + ex.name + ".obj");
  ASSERT_TRUE(in.good()) << "missing data/" << ex.name << ".obj";
  std::vector<Point_3> pts;
  std::vector<std::vector<std::size_t>> faces;
  std::string line;
  while(std::getline(in, line)) {
    std::istringstream ls(line);
    std::string tag;
    ls >> tag;
    if(tag == "v") {
      double x, y, z;
      ls >> x >> y >> z;
      pts.emplace_back(x, y, z);
    } else if(tag == "f") {
      std::vector<std::size_t> f;
      std::string tok;
      while(ls >> tok)
        f.push_back(std::stoul(tok.substr(0, tok.find('/'))) - 1);
      faces.push_back(f);
    }
  }
  const S::Generated_shape s = S::make_shape(ex.name);
  EXPECT_EQ(pts, points(s.mesh)) << "regenerate data/ with: make_shapes data";
  ASSERT_EQ(faces.size(), s.mesh.number_of_faces());
  std::size_t i = 0;
  for(auto f : s.mesh.faces()) {
    std::vector<std::size_t> g;
    for(auto v : CGAL::vertices_around_face(s.mesh.halfedge(f), s.mesh))
      g.push_back(std::size_t(v));
    ASSERT_EQ(faces[i++], g);
  }
}

INSTANTIATE_TEST_SUITE_P(Generator, Shape, ::testing::ValuesIn(expected),
                         [](const ::testing::TestParamInfo<Expected>& i) { return i.param.name; });

TEST(Shapes, TooCoarseResolutionIsRefused)
{
  // At a quarter of the default resolution the torus tube (r = 0.4) would be
  // less than 3 mean edge lengths.
  EXPECT_THROW(S::make_shape("torus", 0.25), std::invalid_argument);
  EXPECT_THROW(S::make_shape("vase", 0.25), std::invalid_argument);
}

// ---------------------------------------------------------------- perturbations

TEST(Perturbation, DeterministicPerSeed)
{
  S::Perturbation p;
  p.seed = 7;
  p.jitter = 0.2;
  p.triangle_fraction = 0.1;
  p.singular_pairs = 4;
  const Mesh a = S::make_shape("capped_cylinder", 1.0, p).mesh;
  const Mesh b = S::make_shape("capped_cylinder", 1.0, p).mesh;
  EXPECT_EQ(points(a), points(b));
  ASSERT_EQ(a.number_of_faces(), b.number_of_faces());
  for(auto f : a.faces()) {
    std::vector<std::size_t> fa, fb;
    for(auto v : CGAL::vertices_around_face(a.halfedge(f), a)) fa.push_back(std::size_t(v));
    for(auto v : CGAL::vertices_around_face(b.halfedge(f), b)) fb.push_back(std::size_t(v));
    ASSERT_EQ(fa, fb);
  }
  p.seed = 8;
  const Mesh c = S::make_shape("capped_cylinder", 1.0, p).mesh;
  EXPECT_NE(points(a), points(c));
}

TEST(Perturbation, RandomStreamIsPortable)
{
  // The raw mt19937 sequence is fixed by the standard (10000th output of the
  // default seed is 4123659995); our distributions are built on it only.
  std::mt19937 g;
  g.discard(9999);
  EXPECT_EQ(g(), 4123659995u);
  S::internal::Shape_random r(5489u);
  EXPECT_NEAR(r.uniform01(), (3499211612.0 + 0.5) / 4294967296.0, 1e-15);
  for(int i = 0; i < 1000; ++i)
    ASSERT_LT(r.below(7), 7u);
}

TEST(Perturbation, JitterIsBoundedTangentialAndOnSurface)
{
  for(const auto& name : S::shape_names()) {
    const S::Generated_shape clean = S::make_shape(name);
    const double h = mean_edge_length(clean.mesh);
    S::Perturbation p;
    p.jitter = 0.25;
    p.seed = 3;
    const S::Generated_shape jit = S::make_shape(name, 1.0, p);
    ASSERT_EQ(jit.mesh.number_of_vertices(), clean.mesh.number_of_vertices());
    double max_move = 0, sum = 0;
    for(auto v : clean.mesh.vertices()) {
      const double d = std::sqrt(CGAL::squared_distance(clean.mesh.point(v), jit.mesh.point(v)));
      max_move = std::max(max_move, d);
      sum += d;
      // On the analytic surface (vertices move tangentially and are projected back).
      ASSERT_LT(std::sqrt(CGAL::squared_distance(jit.mesh.point(v), jit.project(jit.mesh.point(v)))), 1e-6 * h)
          << name;
    }
    EXPECT_LE(max_move, 0.25 * h * (1 + 1e-9)) << name;
    EXPECT_GT(sum / double(clean.mesh.number_of_vertices()), 0.05 * h) << name; // it did move
    EXPECT_TRUE(CGAL::is_valid_polygon_mesh(jit.mesh)) << name;
    EXPECT_TRUE(no_fold(jit.mesh)) << name;
    EXPECT_EQ(stats(jit.mesh).border_loops, clean.border_loops) << name;
    // Creases and borders stay where they are (vertices slide along them).
    const auto fm = jit.mesh.property_map<Mesh::Edge_index, S::Edge_feature>("e:flowrep_feature").first;
    for(auto e : jit.mesh.edges())
      if(fm[e] == S::Edge_feature::CREASE || fm[e] == S::Edge_feature::BORDER)
        for(int i = 0; i < 2; ++i) {
          const Point_3 a = clean.mesh.point(clean.mesh.vertex(e, i)), b = jit.mesh.point(jit.mesh.vertex(e, i));
          ASSERT_NEAR(a.z(), b.z(), 1e-9) << name; // every crease/border here is a horizontal circle
          ASSERT_NEAR(std::hypot(a.x(), a.y()), std::hypot(b.x(), b.y()), 1e-9) << name;
        }
  }
}

TEST(Perturbation, TriangleSplitFraction)
{
  S::Perturbation p;
  p.triangle_fraction = 0.3;
  const S::Generated_shape box = S::make_shape("rounded_box", 1.0, p);
  const Stats st = stats(box.mesh);
  const std::size_t split = std::size_t(std::lround(0.3 * 3288));
  EXPECT_EQ(st.quads, 3288 - split);
  EXPECT_EQ(st.triangles, 2 * split);
  EXPECT_TRUE(CGAL::is_valid_polygon_mesh(box.mesh));
  EXPECT_TRUE(no_fold(box.mesh));
  // The spheroid already has 160 pole triangles.
  const Stats sp = stats(S::make_shape("spheroid", 1.0, p).mesh);
  const std::size_t ssplit = std::size_t(std::lround(0.3 * 2640));
  EXPECT_EQ(sp.quads, 2640 - ssplit);
  EXPECT_EQ(sp.triangles, 160 + 2 * ssplit);
  // Splitting adds no vertex and keeps the surface area.
  EXPECT_EQ(st.vertices, 3290u);
}

TEST(Perturbation, SingularInsertionAddsValence3And5Pairs)
{
  for(const std::string name : {"torus", "capped_cylinder", "rounded_box", "cylinder_band", "vase"}) {
    const S::Generated_shape clean = S::make_shape(name);
    S::Perturbation p;
    p.singular_pairs = 6;
    p.seed = 11;
    const S::Generated_shape s = S::make_shape(name, 1.0, p);
    ASSERT_TRUE(CGAL::is_valid_polygon_mesh(s.mesh)) << name;
    EXPECT_TRUE(no_fold(s.mesh)) << name;
    const Stats a = stats(clean.mesh), b = stats(s.mesh);
    EXPECT_EQ(b.quads, a.quads) << name; // one edge removed, one added: still quads only
    EXPECT_EQ(b.triangles, a.triangles) << name;
    EXPECT_EQ(b.vertices, a.vertices) << name;
    auto count = [](const Stats& st, std::size_t val) {
      const auto it = st.irregular.find(val);
      return it == st.irregular.end() ? std::size_t(0) : it->second;
    };
    EXPECT_EQ(count(b, 3), count(a, 3) + 12) << name;
    EXPECT_EQ(count(b, 5), count(a, 5) + 12) << name;
    EXPECT_EQ(b.irregular_count(), a.irregular_count() + 24) << name;
    for(auto v : s.mesh.vertices())
      ASSERT_LT(std::sqrt(CGAL::squared_distance(s.mesh.point(v), s.project(s.mesh.point(v)))), 1e-9) << name;
  }
  // Asking for more than fits is reported.
  S::Perturbation too_many;
  too_many.singular_pairs = 100000;
  EXPECT_THROW(S::make_shape("cylinder_band", 1.0, too_many), std::invalid_argument);
}

TEST(Perturbation, HelicalGridIsMisaligned)
{
  S::Perturbation p;
  p.helix_angle = 20.0;
  for(const std::string name : {"cylinder_band", "capped_cylinder"}) {
    const S::Generated_shape s = S::make_shape(name, 1.0, p);
    ASSERT_TRUE(CGAL::is_valid_polygon_mesh(s.mesh));
    EXPECT_TRUE(no_fold(s.mesh));
    const Alignment a = alignment(s);
    EXPECT_GT(a.mean, 5.0) << name; // about half the edges are at ~20°
    EXPECT_NEAR(a.max, 20.0, 1.0) << name;
    for(auto v : s.mesh.vertices())
      ASSERT_LT(std::sqrt(CGAL::squared_distance(s.mesh.point(v), s.project(s.mesh.point(v)))), 1e-9);
  }
  EXPECT_THROW(S::make_shape("rounded_box", 1.0, p), std::invalid_argument);
}

TEST(Perturbation, AllAtOnceStaysValid)
{
  S::Perturbation p;
  p.seed = 21;
  p.jitter = 0.2;
  p.triangle_fraction = 0.15;
  p.singular_pairs = 5;
  p.helix_angle = 10.0;
  for(const std::string name : {"torus", "vase", "hyperboloid_band", "beveled_crease"}) {
    const S::Generated_shape s = S::make_shape(name, 1.0, p);
    EXPECT_TRUE(CGAL::is_valid_polygon_mesh(s.mesh)) << name;
    EXPECT_TRUE(no_fold(s.mesh)) << name;
    EXPECT_GT(signed_volume(s.mesh), 0.0) << name;
    EXPECT_EQ(stats(s.mesh).border_loops, s.border_loops) << name;
  }
  // perturb_mesh works on a plain mesh too (no projection: moves stay tangential).
  Mesh m = S::make_cylinder_band();
  S::Perturbation q;
  q.jitter = 0.1;
  q.singular_pairs = 2;
  EXPECT_EQ(S::perturb_mesh(m, q), 2);
  EXPECT_TRUE(CGAL::is_valid_polygon_mesh(m));
}
