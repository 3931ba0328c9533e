// SPDX-License-Identifier: GPL-3.0-or-later
// Copyright (c) 2026 The FlowRep developers.
//
// Tests of IO/read_mesh.h (reader, validation, repair policy, writer), IO/mesh_summary.h
// and IO/input_summary_json.h. Every bad-input cause the reader knows has its own test,
// with its status and message checked.

#include <CGAL/FlowRep/IO/input_summary_json.h>
#include <CGAL/FlowRep/IO/mesh_summary.h>
#include <CGAL/FlowRep/IO/read_mesh.h>
#include <flowrep_shapes/generate_shapes.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polyhedron_3.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/helpers.h>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cstdio>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <random>
#include <limits>
#include <string>
#include <vector>

namespace FR = CGAL::FlowRep;
namespace fs = std::filesystem;
using Mesh = CGAL::Surface_mesh<CGAL::Epick::Point_3>;
using Point = CGAL::Epick::Point_3;
using Status = FR::Mesh_read_status;
using Warning = FR::Mesh_read_warning_code;
using ::testing::HasSubstr;

namespace {

// A fresh directory per test; bad files are written into it.
class IO_test : public ::testing::Test
{
protected:
  void SetUp() override
  {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    std::string name = std::string("flowrep_test_io_") + info->test_suite_name() + "_" + info->name();
    for(char& c : name)
      if(c == '/')
        c = '_';
    m_dir = fs::temp_directory_path() / name;
    fs::remove_all(m_dir);
    fs::create_directories(m_dir);
  }
  void TearDown() override { fs::remove_all(m_dir); }

  std::string write(const std::string& name, const std::string& content) const
  {
    const fs::path p = m_dir / name;
    std::ofstream out(p, std::ios::binary);
    out << content;
    return p.string();
  }
  std::string path(const std::string& name) const { return (m_dir / name).string(); }

  // Reads `content` written as `name`; checks that failure leaves an empty mesh.
  FR::Mesh_read_result read(const std::string& name, const std::string& content, Mesh& mesh,
                            const FR::Mesh_read_options& options = FR::Mesh_read_options()) const
  {
    mesh.add_vertex(Point(7, 7, 7)); // must be gone afterwards, whatever the outcome
    const FR::Mesh_read_result r = FR::read_mesh(write(name, content), mesh, options);
    if(!r.ok())
    {
      EXPECT_EQ(num_vertices(mesh), 0u) << "a rejected file must leave an empty mesh";
      EXPECT_EQ(num_faces(mesh), 0u);
      EXPECT_FALSE(r.message.empty());
    }
    else
      EXPECT_TRUE(CGAL::is_valid_polygon_mesh(mesh));
    return r;
  }

  // Reads `content` written as `name` (as read(), into a scratch mesh) and checks that it
  // is rejected with `status` and a message holding `message`; the result, for more checks.
  FR::Mesh_read_result rejected(const std::string& name, const std::string& content, Status status,
                                const std::string& message,
                                const FR::Mesh_read_options& options = FR::Mesh_read_options()) const
  {
    Mesh mesh;
    const FR::Mesh_read_result r = read(name, content, mesh, options);
    EXPECT_EQ(r.status, status) << name;
    EXPECT_THAT(r.message, HasSubstr(message)) << name;
    return r;
  }

  fs::path m_dir;
};

// Reading a one-triangle file to test the parser: the quad requirement is not the point.
FR::Mesh_read_options triangles_ok()
{
  FR::Mesh_read_options o;
  o.require_quads = false;
  return o;
}

// Face i as a list of vertex indices.
std::vector<std::vector<std::size_t> > face_lists(const Mesh& m)
{
  std::vector<std::vector<std::size_t> > out;
  for(Mesh::Face_index f : m.faces())
  {
    out.emplace_back();
    for(Mesh::Vertex_index v : CGAL::vertices_around_face(m.halfedge(f), m))
      out.back().push_back(std::size_t(v));
  }
  return out;
}

// Quads, triangles, a pentagon and a hexagon, with coordinates that need all 17 digits.
Mesh mixed_mesh()
{
  // A 3x1 strip of quads, a triangle fan on one side, a pentagon and a hexagon on the other.
  Mesh m;
  std::vector<Mesh::Vertex_index> v;
  const double third = 1.0 / 3.0, pi = std::acos(-1.0);
  const double xs[] = {0, third, 2 * third, 1};
  for(double x : xs) v.push_back(m.add_vertex(Point(x, 0.1, 1e-7 * pi)));
  for(double x : xs) v.push_back(m.add_vertex(Point(x, 1.0 + 1e-9, -pi)));
  for(int i = 0; i < 3; ++i) m.add_face(v[i], v[i + 1], v[i + 5], v[i + 4]);
  const auto apex = m.add_vertex(Point(0.5, -0.7, 123456.789));
  for(int i = 0; i < 3; ++i) m.add_face(v[i + 1], v[i], apex);
  // pentagon and hexagon above the strip
  const auto a = m.add_vertex(Point(0.0, 2.0, std::sqrt(2.0)));
  const auto b = m.add_vertex(Point(third, 2.1, std::exp(1.0)));
  const auto c = m.add_vertex(Point(2 * third, 2.0, 0.0));
  const auto d = m.add_vertex(Point(1.0, 2.2, -1e-300));
  m.add_face(v[4], v[5], b, a);                 // quad
  m.add_face(v[5], v[6], c, b);                 // quad
  const auto e = m.add_vertex(Point(1.3, 1.5, 0.25));
  m.add_face(std::vector<Mesh::Vertex_index>{v[6], v[7], e, d, c});              // pentagon
  const auto f = m.add_vertex(Point(1.5, 0.5, 1e10));
  const auto g = m.add_vertex(Point(1.4, -0.2, -3.5));
  const auto h = m.add_vertex(Point(1.2, 1.0, 4.0 / 7.0));
  m.add_face(std::vector<Mesh::Vertex_index>{v[3], g, f, h, e, v[7]});           // hexagon
  return m;
}

const char* tetra_like_quads =  // an open 2x1 quad strip, OBJ
    "v 0 0 0\nv 1 0 0\nv 2 0 0\nv 0 1 0\nv 1 1 0\nv 2 1 0\n";

// A closed cube of 6 quads, outward oriented; `flip` reverses the last face.
std::string cube_obj(bool flip)
{
  std::string s = "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nv 0 0 1\nv 1 0 1\nv 1 1 1\nv 0 1 1\n"
                  "f 1 4 3 2\nf 5 6 7 8\nf 1 2 6 5\nf 2 3 7 6\nf 3 4 8 7\n";
  s += flip ? "f 4 8 5 1\n" : "f 4 1 5 8\n";
  return s;
}

} // namespace

// ------------------------------------------------------------------ round trips

class Round_trip : public IO_test, public ::testing::WithParamInterface<std::string>
{};

TEST_P(Round_trip, KeepsNgonsAndCoordinatesExactly)
{
  const Mesh original = mixed_mesh();
  const std::string file = path("mixed." + GetParam());
  ASSERT_TRUE(FR::write_mesh(file, original));
  Mesh back;
  const FR::Mesh_read_result r = FR::read_mesh(file, back);
  ASSERT_TRUE(r.ok()) << r.message;
  EXPECT_FALSE(r.repaired);
  EXPECT_TRUE(r.vertex_ids_match_file);
  EXPECT_TRUE(r.warnings.empty());
  ASSERT_EQ(num_vertices(back), num_vertices(original));
  ASSERT_EQ(num_faces(back), num_faces(original));
  EXPECT_EQ(face_lists(back), face_lists(original));
  for(Mesh::Vertex_index v : original.vertices())
    EXPECT_EQ(back.point(v), original.point(v)) << "vertex " << std::size_t(v);
  const FR::Mesh_summary s = FR::summarize_mesh(back);
  EXPECT_EQ(s.faces_of_degree(3), 3u);
  EXPECT_EQ(s.faces_of_degree(4), 5u);
  EXPECT_EQ(s.faces_of_degree(5), 1u);
  EXPECT_EQ(s.faces_of_degree(6), 1u);
}

INSTANTIATE_TEST_SUITE_P(Formats, Round_trip, ::testing::Values("obj", "off", "ply", "OBJ"));

TEST_F(IO_test, RoundTripBinaryPlyAndTorus)
{
  FR::shapes::Torus_parameters tp;
  tp.meridians = 12;
  tp.parallels = 8;
  const Mesh torus = FR::shapes::make_torus(tp);
  FR::Mesh_write_options wo;
  wo.binary_ply = true;
  ASSERT_TRUE(FR::write_mesh(path("torus.ply"), torus, wo));
  Mesh back;
  const FR::Mesh_read_result r = FR::read_mesh(path("torus.ply"), back);
  ASSERT_TRUE(r.ok()) << r.message;
  EXPECT_EQ(face_lists(back), face_lists(torus));
  for(Mesh::Vertex_index v : torus.vertices())
    EXPECT_EQ(back.point(v), torus.point(v));
  const FR::Mesh_summary s = FR::summarize_mesh(back);
  EXPECT_EQ(s.faces_of_degree(4), 96u);
  EXPECT_EQ(s.boundary_loops, 0u);
  EXPECT_EQ(s.irregular_vertices, 0u);
}

TEST_F(IO_test, WriteMeshRejectsUnknownExtension)
{
  EXPECT_FALSE(FR::write_mesh(path("mixed.stl"), mixed_mesh()));
  EXPECT_FALSE(FR::write_mesh((m_dir / "no_such_dir" / "m.obj").string(), mixed_mesh()));
}

TEST_F(IO_test, ReadsIntoPolyhedron)
{
  ASSERT_TRUE(FR::write_mesh(path("mixed.off"), mixed_mesh()));
  CGAL::Polyhedron_3<CGAL::Epick> poly;
  const FR::Mesh_read_result r = FR::read_mesh(path("mixed.off"), poly);
  ASSERT_TRUE(r.ok()) << r.message;
  EXPECT_EQ(poly.size_of_vertices(), 17u);
  EXPECT_EQ(poly.size_of_facets(), 10u);
}

// ------------------------------------------------------------------ accepted syntax

TEST_F(IO_test, ObjSyntaxVariants)
{
  Mesh m;
  // CRLF, comments, texture/normal indices, negative indices, tabs, ignored statements.
  const FR::Mesh_read_result r =
      read("variants.obj",
           "# a comment\r\nmtllib x.mtl\r\no strip\r\nv 0 0 0\r\nv 1 0 0 # trailing\r\nv 2 0 0\r\n"
           "v 0 1 0\nv 1 1 0\nv 2 1 0 1.0 0.5 0.5\nvt 0 0\nvn 0 0 1\ng g1\ns off\nusemtl m\n"
           "f 1/1/1 2/1/1 5/1/1 4/1/1\nf\t-5//1\t-4//1\t-1//1\t-2//1\nl 1 2\n",
           m);
  ASSERT_TRUE(r.ok()) << r.message;
  EXPECT_EQ(num_vertices(m), 6u);
  const auto faces = face_lists(m);
  ASSERT_EQ(faces.size(), 2u);
  EXPECT_EQ(faces[0], (std::vector<std::size_t>{0, 1, 4, 3}));
  EXPECT_EQ(faces[1], (std::vector<std::size_t>{1, 2, 5, 4}));
}

TEST_F(IO_test, OffSyntaxVariants)
{
  Mesh m;
  // Counts on the header line, comments, vertex colours, face colours, NOFF normals.
  FR::Mesh_read_result r = read("a.off",
                                "OFF 4 1 0\n# comment\n\n0 0 0 255 0 0\n1 0 0\n1 1 0 # c\n0 1 0\n"
                                "4 0 1 2 3 0.5 0.5 0.5\n",
                                m);
  ASSERT_TRUE(r.ok()) << r.message;
  EXPECT_EQ(num_faces(m), 1u);
  EXPECT_EQ(CGAL::degree(*m.faces().begin(), m), 4u);
  r = read("b.off", "NOFF\n3 1 3\n0 0 0 0 0 1\n1 0 0 0 0 1\n0 1 0 0 0 1\n3 0 1 2\n", m, triangles_ok());
  ASSERT_TRUE(r.ok()) << r.message;
  EXPECT_EQ(m.point(Mesh::Vertex_index(1)), Point(1, 0, 0));
  r = read("c.off", "4OFF\n3 1 0\n0 0 0 2\n2 0 0 2\n0 2 0 2\n3 0 1 2\n", m, triangles_ok());
  ASSERT_TRUE(r.ok()) << r.message;
  EXPECT_EQ(m.point(Mesh::Vertex_index(1)), Point(1, 0, 0));
}

// ------------------------------------------------------------------ bad input, one test per cause

TEST_F(IO_test, MissingFile)
{
  Mesh m;
  const FR::Mesh_read_result r = FR::read_mesh(path("absent.obj"), m);
  EXPECT_EQ(r.status, Status::FILE_NOT_FOUND);
  EXPECT_THAT(r.message, HasSubstr("absent.obj: no such file"));
  EXPECT_STREQ(FR::to_string(r.status), "FILE_NOT_FOUND");
}

TEST_F(IO_test, UnreadableFile)
{
  Mesh m;
  fs::create_directories(m_dir / "folder.obj");
  const FR::Mesh_read_result r = FR::read_mesh(path("folder.obj"), m);
  EXPECT_EQ(r.status, Status::FILE_UNREADABLE);
  EXPECT_THAT(r.message, HasSubstr("folder.obj: is a directory"));
}

TEST_F(IO_test, UnknownFormat)
{
  rejected("mesh.stl", "solid x\nendsolid x\n", Status::UNKNOWN_FORMAT,
           "unknown format '.stl' (supported: .obj, .off, .ply)");
  rejected("mesh", cube_obj(false), Status::UNKNOWN_FORMAT, "no file extension");
}

TEST_F(IO_test, GarbageContent)
{
  std::string garbage = "\x7f" "ELF\x02\x01\x01";
  garbage += std::string("\0\0\0\x13\x37 binary junk\n\xff\xfe", 19);
  FR::Mesh_read_result r = rejected("garbage.obj", garbage, Status::PARSE_ERROR, "line 1: unknown OBJ statement '?ELF");
  EXPECT_EQ(r.line, 1u);
  r = rejected("garbage.off", garbage, Status::PARSE_ERROR, "line 1: expected an OFF header");
  EXPECT_EQ(r.line, 1u);
  r = rejected("garbage.ply", garbage, Status::PARSE_ERROR, "not a valid PLY polygon file");
  EXPECT_EQ(r.line, 0u);
}

TEST_F(IO_test, MalformedObjLineHasLineNumber)
{
  FR::Mesh_read_result r = rejected("bad_face.obj", std::string(tetra_like_quads) + "f 1 2 5 4\nf 2 3 x 5\n",
                                    Status::PARSE_ERROR, "bad_face.obj: line 8: face index 'x' is not an integer");
  EXPECT_EQ(r.line, 8u);
  r = rejected("bad_vertex.obj", "v 0 0 0\n# c\nv 1 0\nv 0 1 0\nf 1 2 3\n", Status::PARSE_ERROR,
               "line 3: vertex needs 3 coordinates, found 2");
  EXPECT_EQ(r.line, 3u);
  rejected("bad_number.obj", "v 0 0 0\nv 1 0 zero\n", Status::PARSE_ERROR,
           "line 2: vertex coordinate 'zero' is not a number");
}

TEST_F(IO_test, FaceIndexOutOfRange)
{
  // CGAL 5.5.1's own OBJ reader accepts this index (one past the end).
  FR::Mesh_read_result r = rejected("range.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\n\nf 1 2 4\n", Status::PARSE_ERROR,
                                    "line 5: face index 4 exceeds the vertex count 3");
  EXPECT_EQ(r.line, 5u);
  rejected("zero.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 0 1 2\n", Status::PARSE_ERROR,
           "line 4: face index 0 (OBJ indices start at 1)");
  r = rejected("range.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 3\n", Status::PARSE_ERROR,
               "line 6: face index 3 is outside [0, 3)");
  EXPECT_EQ(r.line, 6u);
  rejected("range.ply",
           "ply\nformat ascii 1.0\nelement vertex 3\nproperty double x\nproperty double y\n"
           "property double z\nelement face 1\nproperty list uchar int vertex_indices\nend_header\n"
           "0 0 0\n1 0 0\n0 1 0\n3 0 1 9\n",
           Status::PARSE_ERROR, "face 0 references vertex 9 but there are only 3 vertices");
}

TEST_F(IO_test, TruncatedOff)
{
  rejected("short.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n", Status::PARSE_ERROR,
           "line 4: unexpected end of file after 2 of 3 vertices");
  FR::Mesh_read_result r = rejected("short_face.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n4 0 1 2\n", Status::PARSE_ERROR,
                                    "line 6: face announces 4 vertices but lists 3");
  EXPECT_EQ(r.line, 6u);
}

TEST_F(IO_test, EmptyMesh)
{
  Mesh m;
  rejected("points.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\n", Status::EMPTY_MESH,
           "points.obj: the file has no faces (3 vertices)");
  rejected("empty.obj", "", Status::EMPTY_MESH, "the file has no faces (0 vertices)");
  FR::Mesh_read_result r = read("empty.off", "OFF\n0 0 0\n", m);
  EXPECT_EQ(r.status, Status::EMPTY_MESH);
}

TEST_F(IO_test, NanCoordinate)
{
  FR::Mesh_read_result r = rejected("nan.obj", "v 0 0 0\nv 1 nan 0\nv 0 1 0\nf 1 2 3\n", Status::NON_FINITE_COORDINATES,
                                    "line 2: vertex 1 has a non-finite coordinate 'nan'");
  EXPECT_EQ(r.line, 2u);
  EXPECT_STREQ(FR::to_string(r.status), "NON_FINITE_COORDINATES");

  // Binary PLY: the check runs on the soup CGAL read.
  std::string ply = "ply\nformat binary_little_endian 1.0\nelement vertex 3\nproperty float x\n"
                    "property float y\nproperty float z\nelement face 1\n"
                    "property list uchar int vertex_indices\nend_header\n";
  const float coords[9] = {0, 0, 0, 1, 0, std::numeric_limits<float>::quiet_NaN(), 0, 1, 0};
  ply.append(reinterpret_cast<const char*>(coords), sizeof coords);
  const unsigned char n = 3;
  const std::int32_t ids[3] = {0, 1, 2};
  ply.append(reinterpret_cast<const char*>(&n), 1);
  ply.append(reinterpret_cast<const char*>(ids), sizeof ids);
  rejected("nan.ply", ply, Status::NON_FINITE_COORDINATES, "nan.ply: vertex 1 has a non-finite coordinate");
}

TEST_F(IO_test, InfCoordinate)
{
  FR::Mesh_read_result r =
      rejected("inf.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 -inf\n3 0 1 2\n", Status::NON_FINITE_COORDINATES,
               "line 5: vertex 2 has a non-finite coordinate '-inf'");
  EXPECT_EQ(r.line, 5u);
  rejected("overflow.obj", "v 0 0 0\nv 1e999 0 0\nv 0 1 0\nf 1 2 3\n", Status::NON_FINITE_COORDINATES,
           "line 2: vertex 1 has a non-finite coordinate '1e999'");
}

TEST_F(IO_test, DegenerateFaceRepeatedVertex)
{
  const FR::Mesh_read_result r = rejected("repeat.obj", std::string(tetra_like_quads) + "f 1 2 5 4\nf 2 3 3 5\n",
                                          Status::DEGENERATE_FACE, "repeat.obj: face 1 (line 8) uses vertex 2 twice");
  EXPECT_EQ(r.line, 8u);
  EXPECT_STREQ(FR::to_string(r.status), "DEGENERATE_FACE");
}

TEST_F(IO_test, DegenerateFaceZeroArea)
{
  FR::Mesh_read_result r = rejected("flat.obj", "v 0 0 0\nv 1 1 1\nv 2 2 2\nv 0 1 0\nf 1 2 4\nf 2 3 4\nf 1 2 3\n",
                                    Status::DEGENERATE_FACE, "face 2 (line 7) has zero area");
  EXPECT_EQ(r.line, 7u);
  rejected("pinched.obj", "v 0 0 0\nv 1 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3 4\n", Status::DEGENERATE_FACE,
           "face 0 (line 5) has vertices 1 and 2 at the same position");
  rejected("two.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\nf 1 2\n", Status::DEGENERATE_FACE,
           "face 1 (line 5) has only 2 vertices");
}

// Three triangles on the edge (0, 1): a fin. orient_polygon_soup() (CGAL 5.5.1) marks the
// edge and cuts *every* face at it off from the others: both edge vertices become
// non-manifold and get two copies each, leaving three separate triangles.
const char* fin_obj = "v 0 0 0\nv 1 0 0\nv 0.5 1 0\nv 0.5 -1 0\nv 0.5 0 1\n"
                      "f 1 2 3\nf 2 1 4\nf 1 2 5\n";

// The opt-ins of the repairs that change the surface (the fixtures are all-triangle).
FR::Mesh_read_options splitting_options()
{
  FR::Mesh_read_options o;
  o.split_non_manifold = true;
  o.require_quads = false;
  return o;
}

TEST_F(IO_test, NonManifoldEdgeIsRejectedByDefault)
{
  Mesh m;
  const FR::Mesh_read_result r =
      rejected("fin.obj", fin_obj, Status::NON_MANIFOLD,
               "fin.obj: non-manifold: the edge between vertices 0 and 1 (lines 1 and 2) has 3 "
               "faces; 1 non-manifold edges and 2 non-manifold vertices in all");
  EXPECT_EQ(r.line, 1u);
  EXPECT_EQ(r.non_manifold_edges, 1u);
  EXPECT_EQ(r.non_manifold_vertices, 2u);
  EXPECT_STREQ(FR::to_string(r.status), "NON_MANIFOLD");
  // PLY has no lines: the message names the file vertices only.
  const FR::Mesh_read_result ply =
      read("fin.ply", "ply\nformat ascii 1.0\nelement vertex 5\nproperty float x\nproperty float y\n"
                      "property float z\nelement face 3\nproperty list uchar int vertex_indices\nend_header\n"
                      "0 0 0\n1 0 0\n0.5 1 0\n0.5 -1 0\n0.5 0 1\n3 0 1 2\n3 1 0 3\n3 0 1 4\n", m);
  EXPECT_EQ(ply.status, Status::NON_MANIFOLD);
  EXPECT_THAT(ply.message, HasSubstr("fin.ply: non-manifold: the edge between vertices 0 and 1 has 3 faces"));
  EXPECT_EQ(ply.line, 0u);
}

TEST_F(IO_test, NonManifoldEdgeIsSplitOnOptIn)
{
  Mesh m;
  const FR::Mesh_read_result r = read("fin.obj", fin_obj, m, splitting_options());
  ASSERT_TRUE(r.ok()) << r.message;
  EXPECT_TRUE(r.repaired);
  EXPECT_FALSE(r.vertex_ids_match_file);
  EXPECT_TRUE(r.has_warning(Warning::NON_MANIFOLD_SPLIT));
  EXPECT_TRUE(r.has_warning(Warning::NO_QUADS));
  EXPECT_EQ(r.non_manifold_edges, 1u);
  EXPECT_EQ(r.non_manifold_vertices, 2u);
  EXPECT_EQ(r.split_vertices, 4u);
  EXPECT_EQ(num_faces(m), 3u);
  EXPECT_EQ(num_vertices(m), 9u);
  ASSERT_EQ(r.file_vertex_index.size(), 9u);
  // The four copies trace back to the edge's file vertices 0 and 1.
  std::vector<std::size_t> copies(r.file_vertex_index.begin() + 5, r.file_vertex_index.end());
  std::sort(copies.begin(), copies.end());
  EXPECT_EQ(copies, (std::vector<std::size_t>{0, 0, 1, 1}));
  const FR::Mesh_summary s = FR::summarize_mesh(m);
  EXPECT_EQ(s.boundary_loops, 3u);  // three separate triangles
  EXPECT_EQ(s.boundary_edges, 9u);
  for(const auto& w : r.warnings)
    if(w.code == Warning::NON_MANIFOLD_SPLIT)
    {
      EXPECT_EQ(w.message, "1 non-manifold edges and 2 non-manifold vertices were cut apart by adding 4 vertex copies");
    }
}

// Two cones (open square pyramids) whose apexes are the same file vertex 0.
const char* bowtie_obj =
    "v 0 0 0\n"
    "v 1 -1 -1\nv 1 1 -1\nv 1 1 1\nv 1 -1 1\n"
    "v -1 -1 -1\nv -1 -1 1\nv -1 1 1\nv -1 1 -1\n"
    "f 1 2 3\nf 1 3 4\nf 1 4 5\nf 1 5 2\n"
    "f 1 6 7\nf 1 7 8\nf 1 8 9\nf 1 9 6\n";

TEST_F(IO_test, NonManifoldVertexIsRejectedByDefault)
{
  const FR::Mesh_read_result r = rejected("bowtie.obj", bowtie_obj, Status::NON_MANIFOLD,
                                          "bowtie.obj: non-manifold: vertex 0 (line 1) joins 2 separate fans of faces; "
                                          "0 non-manifold edges and 1 non-manifold vertices in all");
  EXPECT_EQ(r.line, 1u);
}

TEST_F(IO_test, NonManifoldVertexIsSplitOnOptIn)
{
  Mesh m;
  const FR::Mesh_read_result r = read("bowtie.obj", bowtie_obj, m, splitting_options());
  ASSERT_TRUE(r.ok()) << r.message;
  EXPECT_TRUE(r.repaired);
  EXPECT_FALSE(r.vertex_ids_match_file);
  EXPECT_TRUE(r.has_warning(Warning::NON_MANIFOLD_SPLIT));
  EXPECT_EQ(r.non_manifold_vertices, 1u);
  EXPECT_EQ(r.non_manifold_edges, 0u);
  EXPECT_EQ(r.split_vertices, 1u);
  EXPECT_EQ(num_vertices(m), 10u);
  ASSERT_EQ(r.file_vertex_index.size(), 10u);
  EXPECT_EQ(r.file_vertex_index.back(), 0u);  // the copy of the apex
  EXPECT_EQ(FR::summarize_mesh(m).boundary_loops, 2u);
}

// A Moebius strip of 6 quads (the bad-input matrix's row `non_orientable`): the last quad
// joins the first one with a half twist.
const char* moebius_obj =
    "v 1.3 0 0\nv 0.6299 1.091 0.15\nv -0.575 0.9959 0.2598\nv -1 0 0.3\nv -0.425 -0.7361 0.2598\n"
    "v 0.3701 -0.641 0.15\nv 0.7 0 0\nv 0.3701 0.641 -0.15\nv -0.425 0.7361 -0.2598\nv -1 0 -0.3\n"
    "v -0.575 -0.9959 -0.2598\nv 0.6299 -1.091 -0.15\n"
    "f 1 2 8 7\nf 2 3 9 8\nf 3 4 10 9\nf 4 5 11 10\nf 5 6 12 11\nf 6 7 1 12\n";

TEST_F(IO_test, NonOrientableSurfaceIsRejectedByDefault)
{
  const FR::Mesh_read_result r = rejected("moebius.obj", moebius_obj, Status::NON_ORIENTABLE,
                                          "moebius.obj: non-orientable: the faces cannot be oriented consistently");
  EXPECT_THAT(r.message, HasSubstr("(1 conflicting edges)"));
  EXPECT_THAT(r.message, ::testing::MatchesRegex(".*conflicts at the edge between vertices [0-9]+ and [0-9]+ "
                                                 "\\(lines [0-9]+ and [0-9]+\\).*"));
  EXPECT_GE(r.line, 1u);
  EXPECT_LE(r.line, 12u);
  EXPECT_STREQ(FR::to_string(r.status), "NON_ORIENTABLE");
}

TEST_F(IO_test, NonOrientableSurfaceIsCutOpenOnOptIn)
{
  Mesh m;
  FR::Mesh_read_options o;
  o.split_non_manifold = true;
  const FR::Mesh_read_result r = read("moebius.obj", moebius_obj, m, o);
  ASSERT_TRUE(r.ok()) << r.message;
  EXPECT_TRUE(r.repaired);
  EXPECT_TRUE(r.has_warning(Warning::NON_MANIFOLD_SPLIT));
  EXPECT_GT(r.split_vertices, 0u);
  EXPECT_EQ(num_faces(m), 6u);
  EXPECT_EQ(num_vertices(m), 12u + r.split_vertices);
  EXPECT_EQ(FR::summarize_mesh(m).boundary_loops, 1u);  // cut open across the strip: a disk
}

TEST_F(IO_test, InconsistentOrientationIsRepaired)
{
  Mesh m;
  const FR::Mesh_read_result r = read("flipped_cube.obj", cube_obj(true), m);
  ASSERT_TRUE(r.ok()) << r.message;
  EXPECT_TRUE(r.repaired);
  EXPECT_TRUE(r.vertex_ids_match_file);  // only a face was reversed
  EXPECT_TRUE(r.has_warning(Warning::ORIENTATION_REPAIRED));
  EXPECT_FALSE(r.has_warning(Warning::NON_MANIFOLD_SPLIT));
  EXPECT_EQ(r.reversed_faces, 1u);
  EXPECT_TRUE(CGAL::is_closed(m));
  EXPECT_EQ(num_vertices(m), 8u);
  EXPECT_EQ(num_faces(m), 6u);
  // The clean cube needs no repair at all.
  const FR::Mesh_read_result clean = read("cube.obj", cube_obj(false), m);
  ASSERT_TRUE(clean.ok());
  EXPECT_FALSE(clean.repaired);
  EXPECT_TRUE(clean.warnings.empty());
}

TEST_F(IO_test, InconsistentOrientationRejectedWithoutRepair)
{
  FR::Mesh_read_options o;
  o.repair = false;
  rejected("flipped_cube.obj", cube_obj(true), Status::NON_MANIFOLD,
           "consistently oriented polygon mesh, and repair is disabled", o);
}

TEST_F(IO_test, AllTrianglesAreRejectedByDefault)
{
  Mesh m;
  const std::string tris = "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nf 1 2 3\nf 1 3 4\n";
  const FR::Mesh_read_result r =
      rejected("tris.obj", tris, Status::NO_QUADS,
               "tris.obj: the mesh has no quads (2 faces, none with 4 vertices): FlowRep needs a "
               "quad-dominant mesh whose edges follow the principal curvature directions");
  EXPECT_STREQ(FR::to_string(r.status), "NO_QUADS");
  // A pentagon is no quad either; one quad among triangles is enough.
  EXPECT_EQ(read("penta.obj", "v 0 0 0\nv 1 0 0\nv 1.5 1 0\nv 0.5 1.5 0\nv -0.5 1 0\nf 1 2 3 4 5\n", m).status,
            Status::NO_QUADS);
  const FR::Mesh_read_result one = read("one_quad.obj", tris + "v 2 0 0\nv 2 1 0\nf 2 5 6 3\n", m);
  EXPECT_TRUE(one.ok()) << one.message;
  EXPECT_FALSE(one.has_warning(Warning::NO_QUADS));
}

TEST_F(IO_test, AllTrianglesGiveNoQuadsWarningOnOptIn)
{
  Mesh m;
  FR::Mesh_read_options o;
  o.require_quads = false;
  const FR::Mesh_read_result r = read("tris.obj", "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nf 1 2 3\nf 1 3 4\n", m, o);
  ASSERT_TRUE(r.ok()) << r.message;
  ASSERT_EQ(r.warnings.size(), 1u);
  EXPECT_EQ(r.warnings[0].code, Warning::NO_QUADS);
  EXPECT_EQ(r.warnings[0].message,
            "the mesh has no quads (2 faces, none with 4 vertices): FlowRep expects a quad-dominant mesh; continuing");
  EXPECT_FALSE(r.repaired);
  EXPECT_EQ(num_faces(m), 2u);
}

TEST_F(IO_test, FaceBudgetRejectsBeforeValidation)
{
  Mesh m;
  FR::Mesh_read_options o;
  o.max_faces = 2;
  // Three faces, the third degenerate: the budget is checked first, right after parsing.
  const std::string three = std::string(tetra_like_quads) + "f 1 2 5 4\nf 2 3 6 5\nf 1 1 1\n";
  const FR::Mesh_read_result r = rejected("three.obj", three, Status::TOO_MANY_FACES,
                                          "three.obj: the file has 3 faces, more than the budget of 2 faces", o);
  EXPECT_EQ(r.file_faces, 3u);
  EXPECT_STREQ(FR::to_string(r.status), "TOO_MANY_FACES");
  o.max_faces = 3;
  EXPECT_EQ(read("three.obj", three, m, o).status, Status::DEGENERATE_FACE);
  o.max_faces = 2;
  EXPECT_TRUE(read("two.obj", std::string(tetra_like_quads) + "f 1 2 5 4\nf 2 3 6 5\n", m, o).ok());
}

TEST_F(IO_test, IsolatedVerticesAreRemovedAndTraced)
{
  Mesh m;
  const FR::Mesh_read_result r =
      read("isolated.obj", "v 9 9 9\nv 0 0 0\nv 1 0 0\nv 5 5 5\nv 1 1 0\nv 0 1 0\nf 2 3 5 6\n", m);
  ASSERT_TRUE(r.ok()) << r.message;
  EXPECT_TRUE(r.has_warning(Warning::ISOLATED_VERTICES_REMOVED));
  EXPECT_EQ(r.removed_isolated_vertices, 2u);
  EXPECT_TRUE(r.repaired);
  EXPECT_FALSE(r.vertex_ids_match_file);
  EXPECT_EQ(r.file_vertex_index, (std::vector<std::size_t>{1, 2, 4, 5}));
  EXPECT_EQ(num_vertices(m), 4u);
}

TEST_F(IO_test, DuplicateVerticesAndFacesAreMerged)
{
  Mesh m;
  // Two quads written face by face (seam vertices repeated), plus a repeated face.
  const std::string obj = "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nv 1 0 0\nv 2 0 0\nv 2 1 0\nv 1 1 0\n"
                          "f 1 2 3 4\nf 5 6 7 8\nf 6 7 8 5\n";
  FR::Mesh_read_result r = read("seam.obj", obj, m);
  ASSERT_TRUE(r.ok()) << r.message;
  EXPECT_TRUE(r.has_warning(Warning::DUPLICATE_VERTICES_MERGED));
  EXPECT_TRUE(r.has_warning(Warning::DUPLICATE_FACES_REMOVED));
  EXPECT_EQ(r.merged_vertices, 2u);
  EXPECT_EQ(r.removed_duplicate_faces, 1u);
  EXPECT_EQ(num_vertices(m), 6u);
  EXPECT_EQ(num_faces(m), 2u);
  EXPECT_EQ(FR::summarize_mesh(m).boundary_edges, 6u);  // welded: one interior edge
  for(std::size_t i : r.file_vertex_index)
    EXPECT_LT(i, 7u);  // merged copies trace to the first file vertex at that position (never 7)

  FR::Mesh_read_options o;
  o.merge_duplicate_vertices = false;
  r = read("seam.obj", "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nv 1 0 0\nv 2 0 0\nv 2 1 0\nv 1 1 0\n"
                       "f 1 2 3 4\nf 5 6 7 8\n", m, o);
  ASSERT_TRUE(r.ok()) << r.message;
  EXPECT_FALSE(r.repaired);
  EXPECT_EQ(num_vertices(m), 8u);
  EXPECT_EQ(FR::summarize_mesh(m).boundary_loops, 2u);
}

// ------------------------------------------------------------------ summary and JSON

TEST_F(IO_test, SummaryAndInputJson)
{
  Mesh m;
  const FR::Mesh_read_result r =
      read("strip.obj", std::string(tetra_like_quads) + "v 3 0.5 0\nf 1 2 5 4\nf 2 3 6 5\nf 3 7 6\n", m);
  ASSERT_TRUE(r.ok()) << r.message;
  const FR::Mesh_summary s = FR::summarize_mesh(m);
  EXPECT_EQ(s.vertices, 7u);
  EXPECT_EQ(s.faces, 3u);
  EXPECT_EQ(s.edges, 9u);
  EXPECT_EQ(s.faces_of_degree(4), 2u);
  EXPECT_EQ(s.faces_of_degree(3), 1u);
  EXPECT_EQ(s.boundary_loops, 1u);
  EXPECT_EQ(s.boundary_edges, 7u);
  // Every vertex is on the boundary; valence 2 (irregular) at 0, 3 and 6, valence 3 elsewhere.
  EXPECT_EQ(s.irregular_vertices, 3u);
  const double expected_mean = (7.0 + 2.0 * std::sqrt(1.25)) / 9.0;
  EXPECT_NEAR(s.mean_edge_length, expected_mean, 1e-12);

  const nlohmann::ordered_json j = FR::input_summary_json("strip.obj", s, r);
  EXPECT_EQ(j.at("path"), "strip.obj");
  EXPECT_EQ(j.at("vertices"), 7);
  EXPECT_EQ(j.at("faces"), 3);
  EXPECT_EQ(j.at("faces_by_degree").at("4"), 2);
  EXPECT_EQ(j.at("faces_by_degree").at("3"), 1);
  EXPECT_EQ(j.at("boundary_loops"), 1);
  EXPECT_EQ(j.at("irregular_vertices"), 3);
  EXPECT_NEAR(j.at("mean_edge_length").get<double>(), expected_mean, 1e-12);
  EXPECT_EQ(j.at("repaired"), false);
  EXPECT_FALSE(j.contains("repair"));

  const FR::Mesh_read_result rr = read("fin.obj", fin_obj, m, splitting_options());
  ASSERT_TRUE(rr.ok());
  const nlohmann::ordered_json jr = FR::input_summary_json("fin.obj", FR::summarize_mesh(m), rr, "repaired_mesh.obj");
  EXPECT_EQ(jr.at("repaired"), true);
  EXPECT_EQ(jr.at("vertex_ids_match_file"), false);
  EXPECT_EQ(jr.at("repaired_mesh"), "repaired_mesh.obj");
  EXPECT_EQ(jr.at("repair").at("split_vertices"), 4);
  EXPECT_EQ(jr.at("warnings").size(), 2u);
}

// ------------------------------------------------------------------ fuzzer findings
// Inputs found by cmake/fuzz.sh (doc/reliability.md, "Fuzzing"); the files are kept in
// test/fuzz/regressions/ as the fuzzer wrote them.

namespace {

std::string be32(std::uint32_t w)
{
  const char b[4] = {char(w >> 24), char(w >> 16), char(w >> 8), char(w)};
  return std::string(b, 4);
}
std::string be_float(float f)
{
  std::uint32_t w;
  std::memcpy(&w, &f, 4);
  return be32(w);
}

// Binary OFF, Geomview layout: counts, float32 vertices, faces "k i_1..i_k ncolours".
std::string binary_cube_off(const std::string& keyword = "OFF")
{
  const float p[8][3] = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}, {0, 0, 1}, {1, 0, 1}, {1, 1, 1}, {0, 1, 1}};
  const int f[6][4] = {{0, 3, 2, 1}, {4, 5, 6, 7}, {0, 1, 5, 4}, {1, 2, 6, 5}, {2, 3, 7, 6}, {3, 0, 4, 7}};
  std::string s = keyword + " BINARY\n" + be32(8) + be32(6) + be32(12);
  for(const auto& q : p)
  {
    for(float c : q)
      s += be_float(c);
    if(keyword == "COFF")
      s += be_float(1) + be_float(0) + be_float(0) + be_float(1);  // RGBA
  }
  for(int i = 0; i < 6; ++i)
  {
    s += be32(4);
    for(int k : f[i])
      s += be32(std::uint32_t(k));
    s += be32(i == 0 ? 3 : 0);  // the first face carries an RGB colour
    if(i == 0)
      s += be_float(0.5f) + be_float(0.5f) + be_float(0.5f);
  }
  return s;
}

std::string read_file(const std::string& path)
{
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

} // namespace

// CGAL's binary OFF reader skipped the per-face colour count, so a file with more than one
// face did not read; ours follows the Geomview layout.
TEST_F(IO_test, BinaryOffCubeWithFaceColours)
{
  for(const std::string keyword : {"OFF", "COFF"})
  {
    Mesh m;
    const FR::Mesh_read_result r = read("cube.off", binary_cube_off(keyword), m);
    ASSERT_TRUE(r.ok()) << keyword << ": " << r.message;
    EXPECT_EQ(num_vertices(m), 8u);
    EXPECT_EQ(num_faces(m), 6u);
    EXPECT_TRUE(CGAL::is_closed(m));
    EXPECT_FALSE(r.repaired);
  }
}

// fuzz_read_off: a face announcing 0x23000000 vertices made CGAL's reader allocate 4.7 GB
// before reading them (libFuzzer: out-of-memory).
TEST_F(IO_test, FuzzBinaryOffHugeFaceCountIsRejectedWithoutAllocating)
{
  rejected("huge_face.off", read_file(FLOWREP_TEST_DIR "/fuzz/regressions/off_binary_huge_face_count.off"),
           Status::PARSE_ERROR, "binary OFF: face 0 index 67108864 is outside [0, 4)");

  std::string s = "OFF BINARY\n" + be32(3) + be32(1) + be32(0);
  for(float c : {0.f, 0.f, 0.f, 1.f, 0.f, 0.f, 0.f, 1.f, 0.f})
    s += be_float(c);
  rejected("max_face.off", s + be32(0x7fffffff) + be32(0) + be32(1), Status::PARSE_ERROR, "file ends inside face 0");
  rejected("negative_face.off", s + be32(0xffffffff), Status::PARSE_ERROR, "face 0 has a negative vertex count");
  rejected("bad_index.off", s + be32(3) + be32(0) + be32(1) + be32(3) + be32(0), Status::PARSE_ERROR,
           "face 0 index 3 is outside [0, 3)");
  rejected("no_colour_count.off", s + be32(3) + be32(0) + be32(1) + be32(2), Status::PARSE_ERROR,
           "lacks a colour count");
  rejected("negative_counts.off", "OFF BINARY\n" + be32(0xfffffffe) + be32(1) + be32(0), Status::PARSE_ERROR,
           "negative vertex or face count");
  Mesh m;
  const FR::Mesh_read_result r = read("ok.off", s + be32(3) + be32(0) + be32(1) + be32(2) + be32(0), m, triangles_ok());
  EXPECT_TRUE(r.ok()) << r.message;
  EXPECT_EQ(num_faces(m), 1u);

  std::string nan = "OFF BINARY\n" + be32(3) + be32(1) + be32(0);
  for(float c : {0.f, 0.f, 0.f, 1.f, std::numeric_limits<float>::quiet_NaN(), 0.f, 0.f, 1.f, 0.f})
    nan += be_float(c);
  rejected("nan.off", nan + be32(3) + be32(0) + be32(1) + be32(2) + be32(0), Status::NON_FINITE_COORDINATES,
           "vertex 1 has a non-finite coordinate");
}

// fuzz_read_ply: a 'property' line before any 'element' made CGAL's PLY_reader call
// back() on an empty vector (undefined behaviour; abort under _GLIBCXX_ASSERTIONS).
TEST_F(IO_test, FuzzPlyPropertyBeforeElementIsRejected)
{
  // The mutated 'element' line (which CGAL skips as unknown) is rejected first.
  const FR::Mesh_read_result r =
      rejected("fuzz.ply", read_file(FLOWREP_TEST_DIR "/fuzz/regressions/ply_property_before_element.ply"),
               Status::PARSE_ERROR, "line 4: unknown header keyword 'elemint8vertex'");
  EXPECT_EQ(r.line, 4u);
  rejected("first.ply", "ply\nformat ascii 1.0\nproperty float x\nend_header\n", Status::PARSE_ERROR,
           "line 3: 'property' before any 'element'");
}

// List counts and element counts are checked against the bytes that follow, before CGAL
// resizes anything to them; an element without properties cannot spin for 10^17 entries.
TEST_F(IO_test, PlyCountsMustFitInTheFile)
{
  const std::string header = "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
                             "property float z\nelement face 1\nproperty list uchar int vertex_indices\nend_header\n";
  const std::string vertices = "0 0 0\n1 0 0\n0 1 0\n";
  Mesh m;
  FR::Mesh_read_result r = read("ok.ply", header + vertices + "3 0 1 2\n", m, triangles_ok());
  ASSERT_TRUE(r.ok()) << r.message;
  rejected("long_list.ply", header + vertices + "4000000000 0 1 2\n", Status::PARSE_ERROR,
           "element 'face' entry 0: a list of 4000000000 items does not fit");
  rejected("negative_list.ply", header + vertices + "-3 0 1 2\n", Status::PARSE_ERROR,
           "list count '-3' is not a non-negative integer");
  rejected("short.ply", header + "0 0 0\n1 0 0\n", Status::PARSE_ERROR,
           "the file ends at element 'vertex' entry 2 (the header announces 3)");
  rejected("empty_element.ply", "ply\nformat ascii 1.0\nelement junk 100000000000000000\n" + header.substr(21),
           Status::PARSE_ERROR, "element 'junk' has 100000000000000000 entries but no properties");
  rejected("no_end.ply", "ply\nformat ascii 1.0\nelement vertex 3\n", Status::PARSE_ERROR, "no 'end_header'");
  rejected("bad_type.ply", "ply\nformat ascii 1.0\nelement vertex 3\nproperty quad x\nend_header\n",
           Status::PARSE_ERROR, "line 4: unknown property type 'quad'");

  // Binary: a uint list count of 2^32 - 16.
  std::string bin = "ply\nformat binary_little_endian 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
                    "property float z\nelement face 1\nproperty list uint int vertex_indices\nend_header\n";
  const float coords[9] = {0, 0, 0, 1, 0, 0, 0, 1, 0};
  bin.append(reinterpret_cast<const char*>(coords), sizeof coords);
  const std::uint32_t n = 0xfffffff0u;
  const std::int32_t ids[3] = {0, 1, 2};
  rejected("huge_list.ply",
           bin + std::string(reinterpret_cast<const char*>(&n), 4) +
               std::string(reinterpret_cast<const char*>(ids), sizeof ids),
           Status::PARSE_ERROR, "a list of 4294967280 items does not fit in the rest of the file");
  const std::uint32_t three = 3;
  r = read("binary_ok.ply", bin + std::string(reinterpret_cast<const char*>(&three), 4) +
                                std::string(reinterpret_cast<const char*>(ids), sizeof ids), m, triangles_ok());
  EXPECT_TRUE(r.ok()) << r.message;
}

// Coordinates whose squared edge lengths leave double precision used to be reported as
// "zero area"; the message now names the cause (found while building the bad-input matrix).
TEST_F(IO_test, FaceTooLargeOrSmallForDoublePrecision)
{
  Mesh m;
  rejected("huge.obj", "v 0 0 0\nv 1e200 0 0\nv 0 1e200 0\nf 1 2 3\n", Status::DEGENERATE_FACE,
           "face 0 (line 4) cannot be measured in double precision (its squared edge "
           "lengths overflow");
  rejected("tiny.obj", "v 0 0 0\nv 1e-200 0 0\nv 0 1e-200 0\nf 1 2 3\n", Status::DEGENERATE_FACE,
           "lengths underflow to 0");
  FR::Mesh_read_result r =
      read("big.obj", "v 0 0 0\nv 1e150 0 0\nv 1e150 1e150 0\nv 0 1e150 0\nf 1 2 3 4\n", m); // still fine
  EXPECT_TRUE(r.ok()) << r.message;
  r = read("small.obj", "v 0 0 0\nv 1e-150 0 0\nv 1e-150 1e-150 0\nv 0 1e-150 0\nf 1 2 3 4\n", m);
  EXPECT_TRUE(r.ok()) << r.message;
  r = read("flat.obj", "v 0 0 0\nv 1e200 0 0\nv 2e200 0 0\nf 1 2 3\n", m);  // overflow wins over zero area
  EXPECT_EQ(r.status, Status::DEGENERATE_FACE);
}

// ------------------------------------------------------------------ input as real tools write it

TEST_F(IO_test, OffFacesSpanningSeveralLines)
{
  Mesh m;
  // A quad and a triangle, each face wrapped over lines (with a comment and a blank line in
  // between), the last with a face colour after its last index: libigl and MeshLab read it.
  const FR::Mesh_read_result r = read(
      "wrapped.off", "OFF\n5 2 0\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n2 0.5 0\n4 0 1\n2 3\n3 1 # wrapped\n\n4\n2 255 0 0\n", m);
  ASSERT_TRUE(r.ok()) << r.message;
  EXPECT_EQ(face_lists(m), (std::vector<std::vector<std::size_t> >{{0, 1, 2, 3}, {1, 4, 2}}));
  EXPECT_FALSE(r.repaired);
  // A face still short at the end of the file names the line where it starts.
  const FR::Mesh_read_result bad = rejected("cut.off", "OFF\n4 1 0\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n4 0 1\n2\n",
                                            Status::PARSE_ERROR, "line 7: face announces 4 vertices but lists 3");
  EXPECT_EQ(bad.line, 7u);
}

namespace {

// A torus of nu x nv quads (R = 0.1, r = 0.04) written as OBJ with 6 significant digits, as
// Blender's exporter writes; `collapse` (at most 24) quads, 4 apart around the torus and 5
// across, are made degenerate as QuadriFlow leaves them: of quad (A, B, C, D), B is put onto
// A exactly and C 1e-6 from D as written (C with 9 digits: under the weld tolerance, 1e-4
// of the mean edge length 0.0145). Then the quad (A, A, C, D) collapses, its neighbour
// across AB has A twice (both are degenerate), and its neighbour across CD becomes a triangle.
std::string quadriflow_like_torus(int nu, int nv, int collapse)
{
  const double pi = std::acos(-1.0);
  std::vector<std::array<double, 3> > p;
  for(int i = 0; i < nu; ++i)
    for(int j = 0; j < nv; ++j)
    {
      const double u = 2 * pi * i / nu, v = 2 * pi * j / nv;
      p.push_back({{(0.1 + 0.04 * std::cos(v)) * std::cos(u), (0.1 + 0.04 * std::cos(v)) * std::sin(u),
                    0.04 * std::sin(v)}});
    }
  auto id = [&](int i, int j) { return ((i + nu) % nu) * nv + (j + nv) % nv; };
  std::vector<std::array<int, 4> > quads;
  for(int i = 0; i < nu; ++i)
    for(int j = 0; j < nv; ++j)
      quads.push_back({{id(i, j), id(i + 1, j), id(i + 1, j + 1), id(i, j + 1)}});
  char buf[128];
  auto as_written = [&](double x) {  // x with 6 significant digits
    std::snprintf(buf, sizeof buf, "%.6g", x);
    return std::strtod(buf, nullptr);
  };
  std::vector<char> fine(p.size(), 0);
  for(int k = 0; k < collapse; ++k)
  {
    const std::array<int, 4>& q = quads[std::size_t(id(4 * (k % 12), 5 * (k / 12)))];
    p[q[1]] = p[q[0]];
    for(int c = 0; c < 3; ++c)
      p[q[2]][c] = as_written(p[q[3]][c]);
    p[q[2]][0] += 1e-6;
    fine[std::size_t(q[2])] = 1;
  }
  std::string s = "# QuadriFlow-like\n";
  for(std::size_t i = 0; i < p.size(); ++i)
  {
    std::snprintf(buf, sizeof buf, fine[i] ? "v %.9g %.9g %.9g\n" : "v %.6g %.6g %.6g\n", p[i][0], p[i][1], p[i][2]);
    s += buf;
  }
  for(const auto& q : quads)
  {
    std::snprintf(buf, sizeof buf, "f %d %d %d %d\n", q[0] + 1, q[1] + 1, q[2] + 1, q[3] + 1);
    s += buf;
  }
  return s;
}

} // namespace

TEST_F(IO_test, CoincidentVerticesOfQuadriflowOutputAreWelded)
{
  Mesh m;
  const std::string obj = quadriflow_like_torus(48, 16, 2);  // 768 quads, 2 collapsed: 6 changed < 1 %
  FR::Mesh_read_result r = read("qf.obj", obj, m);
  ASSERT_TRUE(r.ok()) << r.message;
  ASSERT_TRUE(r.has_warning(Warning::COINCIDENT_VERTICES_WELDED));
  // Each collapsed quad: B into A and C into D; the quad is removed, and its neighbours
  // across AB and CD become triangles. The other faces at B and C only change vertex ids.
  EXPECT_EQ(r.welded_vertices, 4u);
  EXPECT_EQ(r.removed_collapsed_faces, 2u);
  EXPECT_EQ(r.welded_faces, 4u);
  EXPECT_EQ(r.removed_isolated_vertices, 0u) << "welded vertices are not reported as isolated";
  EXPECT_FALSE(r.has_warning(Warning::ISOLATED_VERTICES_REMOVED));
  EXPECT_TRUE(r.repaired);
  EXPECT_FALSE(r.vertex_ids_match_file);
  EXPECT_EQ(num_faces(m), 766u);
  EXPECT_EQ(num_vertices(m), 764u);
  const FR::Mesh_summary s = FR::summarize_mesh(m);
  EXPECT_EQ(s.boundary_edges, 0u) << "the weld closes the surface again";
  EXPECT_EQ(s.faces_of_degree(3), 4u);
  EXPECT_EQ(long(s.vertices) - long(s.edges) + long(s.faces), 0) << "still a torus";
  for(const FR::Mesh_read_warning& w : r.warnings)
    if(w.code == Warning::COINCIDENT_VERTICES_WELDED) {
      EXPECT_EQ(w.message, "4 coincident vertices (closer than 0.0001 median edge lengths) of 4 degenerate faces "
                           "were merged: 2 faces that collapsed were removed, 4 faces lost a vertex");
    }
  // Every mesh vertex traces to a file vertex that was kept (the lower of each pair).
  std::vector<std::size_t> sorted = r.file_vertex_index;
  std::sort(sorted.begin(), sorted.end());
  EXPECT_EQ(std::adjacent_find(sorted.begin(), sorted.end()), sorted.end());

  // Without the weld, the same file is rejected at its first degenerate face.
  FR::Mesh_read_options off;
  off.weld_tolerance = 0;
  rejected("qf.obj", obj, Status::DEGENERATE_FACE, "at the same position", off);
}

TEST_F(IO_test, CoincidentVerticesBeyondOnePercentAreRefused)
{
  // 20 collapsed quads of 768: 60 faces would change (7.8 %).
  const std::string obj = quadriflow_like_torus(48, 16, 20);
  const FR::Mesh_read_result r = rejected("qf20.obj", obj, Status::DEGENERATE_FACE,
                                          "at the same position; 40 faces are degenerate through coincident "
                                          "vertices, and merging them would change 60 of 768 faces (7.81 %), "
                                          "more than the 1 % the reader repairs");
  EXPECT_GT(r.line, 1u);
  FR::Mesh_read_options loose;
  loose.max_weld_changed_fraction = 0.1;
  Mesh m;
  const FR::Mesh_read_result ok = read("qf20.obj", obj, m, loose);
  ASSERT_TRUE(ok.ok()) << ok.message;
  EXPECT_EQ(ok.removed_collapsed_faces, 20u);
  EXPECT_EQ(num_faces(m), 748u);
}

TEST_F(IO_test, ShortEdgesOfProperFacesAreNotWelded)
{
  // A quad whose edge (0, 1) is 1e-9 of the mean edge length long is still a proper
  // polygon (a triangle in shape): nothing is welded.
  Mesh m;
  FR::Mesh_read_result r = read("short.obj", "v 0 0 0\nv 1e-9 0 0\nv 1 1 0\nv 0 1 0\nf 1 2 3 4\n", m);
  ASSERT_TRUE(r.ok()) << r.message;
  EXPECT_FALSE(r.repaired);
  EXPECT_TRUE(r.warnings.empty());
  EXPECT_EQ(num_vertices(m), 4u);
  // With its opposite edge as short, it collapses when welded, but its area (1e-9) passes the
  // validation: welding the whole file (100 % of the faces) is not done, it is read as is.
  r = read("fold.obj", "v 0 0 0\nv 1e-9 0 0\nv 1e-9 1 0\nv 0 1 0\nf 1 2 3 4\n", m);
  ASSERT_TRUE(r.ok()) << r.message;
  EXPECT_FALSE(r.repaired);
  EXPECT_TRUE(r.has_warning(Warning::COINCIDENT_VERTICES_KEPT));
  EXPECT_EQ(num_faces(m), 1u);
}

// The real meshes of the corpus read as their tools wrote them: Crane's meshes untouched
// (the oloid's tips have edges of 1e-6 of the mean length in proper faces), QuadriFlow's
// written at full precision also. QuadriFlow's oloid has faces that nearly collapse at the
// tips (102 of 8090, and welding would change 136: 1.7 %): kept as they are, with a warning.
TEST_F(IO_test, RealCorpusMeshesRead)
{
  struct Expected { const char* file; std::size_t vertices, faces; };
  for(const Expected& e : {Expected{"spot_quadrangulated.obj", 2930, 2928}, Expected{"oloid1024_quad.obj", 1026, 1024},
                           Expected{"oloid4096_quad.obj", 4098, 4096}, Expected{"spot_quadriflow.obj", 4466, 4464},
                           Expected{"oloid_quadriflow.obj", 4096, 8090}})
  {
    Mesh m;
    const FR::Mesh_read_result r = FR::read_mesh(std::string(FLOWREP_DATA_DIR) + "/real/" + e.file, m);
    ASSERT_TRUE(r.ok()) << r.message;
    EXPECT_FALSE(r.has_warning(Warning::COINCIDENT_VERTICES_WELDED)) << e.file;
    EXPECT_EQ(r.has_warning(Warning::COINCIDENT_VERTICES_KEPT), std::string(e.file) == "oloid_quadriflow.obj")
        << e.file;
    EXPECT_EQ(r.file_faces, e.faces) << e.file;
    EXPECT_EQ(num_faces(m) + r.removed_duplicate_faces, e.faces) << e.file;
    EXPECT_EQ(num_vertices(m) + r.removed_isolated_vertices + r.merged_vertices, e.vertices) << e.file;
    EXPECT_TRUE(CGAL::is_valid_polygon_mesh(m)) << e.file;
  }
}

// internal::is_polygon_mesh_soup() replaces CGAL's is_polygon_soup_a_polygon_mesh()
// in read_mesh() (linear instead of a std::set of all oriented edges): the same
// answer on the cases named in CGAL's definition, on a generated mesh and its
// broken variants, and on thousands of random small soups where both answers occur.
TEST(SoupTopology, SameAnswerAsCgal)
{
  namespace PMP = CGAL::Polygon_mesh_processing;
  using Soup = std::vector<std::vector<std::size_t>>;
  std::size_t yes = 0, no = 0;
  auto same = [&](const Soup& s, const char* what) {
    const bool cgal = PMP::is_polygon_soup_a_polygon_mesh(s);
    EXPECT_EQ(FR::internal::is_polygon_mesh_soup(s), cgal) << what;
    (cgal ? yes : no) += 1;
    return cgal;
  };
  // the cases of the definition
  EXPECT_TRUE(same({}, "empty"));
  EXPECT_TRUE(same({{0, 1, 2}}, "one triangle"));
  EXPECT_FALSE(same({{0, 1}}, "two vertices"));
  EXPECT_FALSE(same({{0, 1, 0, 2}}, "a vertex twice, not adjacent"));
  EXPECT_FALSE(same({{0, 1, 2, 3, 4, 5, 6, 7, 8, 3}}, "a vertex twice in a long polygon"));
  EXPECT_FALSE(same({{0, 0, 1}}, "a vertex twice, adjacent"));
  EXPECT_TRUE(same({{0, 1, 2}, {0, 2, 3}}, "two triangles, opposite orientations on the shared edge"));
  EXPECT_FALSE(same({{0, 1, 2}, {0, 1, 3}}, "the same oriented edge twice"));
  EXPECT_FALSE(same({{0, 1, 2}, {1, 0, 3}, {0, 1, 4}}, "an edge in three faces"));
  EXPECT_FALSE(same({{0, 1, 2}, {0, 3, 4}}, "a bow tie: two fans at vertex 0"));
  EXPECT_TRUE(same({{0, 1, 2}, {0, 2, 3}, {0, 3, 4}, {0, 4, 1}}, "a closed fan"));
  EXPECT_FALSE(same({{0, 1, 2}, {0, 2, 3}, {0, 3, 1}, {0, 4, 5}, {0, 5, 6}, {0, 6, 4}}, "two closed fans at 0"));
  EXPECT_TRUE(same({{5, 6, 7}}, "vertices 0-4 in no polygon"));
  // a real mesh (every vertex a closed fan) and broken copies of it
  const Mesh torus = FR::shapes::make_torus(FR::shapes::Torus_parameters());
  Soup soup;
  for(auto f : faces(torus)) {
    soup.emplace_back();
    for(auto v : CGAL::vertices_around_face(halfedge(f, torus), torus))
      soup.back().push_back(std::size_t(v.idx()));
  }
  EXPECT_TRUE(same(soup, "torus"));
  Soup flipped = soup;
  std::reverse(flipped[10].begin(), flipped[10].end());
  EXPECT_FALSE(same(flipped, "torus with one face reversed"));
  Soup opened = soup;
  opened.erase(opened.begin() + 3);
  EXPECT_TRUE(same(opened, "torus with a hole"));
  Soup pinched = opened;
  pinched.erase(pinched.begin() + 40); // another hole sharing no edge but, maybe, a vertex
  same(pinched, "torus with two holes");
  Soup doubled = soup;
  doubled.push_back(soup[7]);
  EXPECT_FALSE(same(doubled, "torus with a face twice"));
  // random soups of triangles and quads over a few vertices
  std::mt19937 rng(3);
  for(int trial = 0; trial < 4000; ++trial) {
    const std::size_t nv = 4 + rng() % 6, nf = 1 + rng() % 6;
    Soup s;
    for(std::size_t f = 0; f < nf; ++f) {
      std::vector<std::size_t> p(3 + rng() % 2);
      for(std::size_t& v : p)
        v = rng() % nv;
      s.push_back(p);
    }
    same(s, "random soup");
  }
  EXPECT_GT(yes, 100u);
  EXPECT_GT(no, 100u);
}
