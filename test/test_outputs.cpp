// SPDX-License-Identifier: GPL-3.0-or-later
// Copyright (c) 2026 The FlowRep developers.
//
// Tests of the output writers (IO/write_network.h, IO/render_svg.h,
// IO/write_network_outputs.h, IO/write_network_html.h): JSON round trip and schema, OBJ
// objects and segments, PLY and OBJ + MTL region labels, SVG hidden-line removal,
// well-formedness and determinism, and the data embedded in network.html.

#include <flowrep_shapes/test_shapes.h>

#include <CGAL/FlowRep/Curve_network.h>
#include <CGAL/FlowRep/IO/render_svg.h>
#include <CGAL/FlowRep/IO/write_network.h>
#include <CGAL/FlowRep/IO/write_network_html.h>
#include <CGAL/FlowRep/IO/write_network_outputs.h>
#include <CGAL/FlowRep/Mesh_context.h>
#include <CGAL/FlowRep/internal/exact_fast_aabb_traits.h>
#include <CGAL/FlowRep/internal/view_ray_grid.h>
#include <flowrep_shapes/generate_shapes.h>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <array>
#include <cstdint>
#include <cstring>
#include <stdexcept>
#include <memory>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <limits>
#include <map>
#include <random>
#include <set>
#include <sstream>
#include <string>
#include <vector>

namespace {

using namespace flowrep_test;
using Context = FR::Mesh_context<Mesh>;
using Network = FR::Curve_network<Mesh>;
using Polylines = std::vector<std::vector<Point>>;

// ---------------------------------------------------------------- test networks

/// Torus with 4 meridians, 2 parallels and one open flowline piece.
struct Torus_case
{
  FR::shapes::Torus_parameters tp;
  Mesh mesh;
  std::unique_ptr<Context> ctx;
  std::unique_ptr<Network> net;
  Torus_case()
  {
    tp.meridians = 24;
    tp.parallels = 12;
    mesh = FR::shapes::make_torus(tp);
    ctx = std::make_unique<Context>(mesh);
    net = std::make_unique<Network>(*ctx);
    for(int i : {0, 6, 12, 18})
      net->add_curve(torus_meridian(tp, i));
    for(int j : {0, 6})
      net->add_curve(torus_parallel(tp, j));
    std::vector<V> piece;
    for(int i = 1; i <= 5; ++i)
      piece.push_back(torus_at(tp, i, 3));
    net->add_curve(make_curve(piece, FR::Curve_kind::FLOWLINE, false, 7));
  }
};

/// Capped cylinder (axis z, radius 1, z in [-1, 1]) with both rims as closed trims
/// and two side meridians from rim to rim as flowlines.
struct Cylinder_case
{
  Mesh mesh;
  std::unique_ptr<Context> ctx;
  std::unique_ptr<Network> net;
  std::size_t bottom_rim = 0, top_rim = 0;
  std::vector<V> bottom, top;

  static double angle(const Point& p) { return std::atan2(p.y(), p.x()); }

  std::vector<V> rim(double z) const
  {
    std::vector<V> r;
    for(V v : mesh.vertices()) {
      const Point& p = mesh.point(v);
      if(std::abs(p.z() - z) < 1e-9 && std::abs(std::hypot(p.x(), p.y()) - 1.0) < 1e-9)
        r.push_back(v);
    }
    std::sort(r.begin(), r.end(), [&](V a, V b) { return angle(mesh.point(a)) < angle(mesh.point(b)); });
    return r;
  }

  std::vector<V> side_meridian(double theta) const
  {
    std::vector<V> r;
    for(V v : mesh.vertices()) {
      const Point& p = mesh.point(v);
      if(std::abs(std::hypot(p.x(), p.y()) - 1.0) < 1e-9 && std::abs(angle(p) - theta) < 1e-9)
        r.push_back(v);
    }
    std::sort(r.begin(), r.end(), [&](V a, V b) { return mesh.point(a).z() < mesh.point(b).z(); });
    return r;
  }

  Cylinder_case()
  {
    mesh = FR::shapes::make_shape("capped_cylinder").mesh;
    ctx = std::make_unique<Context>(mesh);
    net = std::make_unique<Network>(*ctx);
    bottom = rim(-1.0);
    top = rim(1.0);
    bottom_rim = net->add_curve(make_curve(bottom, FR::Curve_kind::TRIM, true));
    top_rim = net->add_curve(make_curve(top, FR::Curve_kind::TRIM, true));
    for(std::size_t k : {std::size_t(0), bottom.size() / 2}) {
      const double th = angle(mesh.point(bottom[k]));
      net->add_curve(make_curve(side_meridian(th), FR::Curve_kind::FLOWLINE, false, 0));
    }
  }
};

/// Regularized-looking polylines: every curve point pushed outwards by 1 %, for curve `id` only.
Polylines fake_polylines(const Network& net, std::size_t id)
{
  Polylines pl(id + 1);
  for(V v : net.curve(id).vertices) {
    const Point& p = net.mesh().point(v);
    pl[id].push_back(Point(1.01 * p.x(), 1.01 * p.y(), 1.01 * p.z()));
  }
  return pl;
}

void expect_same_curves(const Network& a, const Network& b, const std::vector<std::size_t>& ids_in_b)
{
  const std::vector<std::size_t> ia = a.curve_ids();
  ASSERT_EQ(ia.size(), ids_in_b.size());
  ASSERT_EQ(b.number_of_curves(), ia.size());
  for(std::size_t k = 0; k < ia.size(); ++k) {
    const auto& ca = a.curve(ia[k]);
    const auto& cb = b.curve(ids_in_b[k]);
    EXPECT_EQ(ca.kind, cb.kind) << "curve " << ia[k];
    EXPECT_EQ(ca.closed, cb.closed) << "curve " << ia[k];
    EXPECT_EQ(ca.vertices, cb.vertices) << "curve " << ia[k];
    if(ca.kind == FR::Curve_kind::FLOWLINE) {
      EXPECT_EQ(ca.strand, cb.strand) << "curve " << ia[k];
    }
  }
  EXPECT_EQ(a.number_of_regions(), b.number_of_regions());
  const auto sa = FR::summarize_network_topology(a), sb = FR::summarize_network_topology(b);
  EXPECT_EQ(sa.junctions.total(), sb.junctions.total());
  EXPECT_EQ(sa.network_edges, sb.network_edges);
}

// ---------------------------------------------------------------- JSON

TEST(NetworkJson, TorusRoundTripRebuildsTheSameNetwork)
{
  Torus_case t;
  const Polylines pl = fake_polylines(*t.net, 4);  // parallel j = 0 "regularized"
  FR::Network_json_info info;
  info.input_path = "torus.obj";
  const std::string text = FR::network_to_json(*t.net, info, pl).dump(2);

  Network rebuilt(*t.ctx);
  std::istringstream is(text);
  const auto r = FR::read_network_json(is, rebuilt);
  ASSERT_TRUE(r.ok()) << r.message;
  expect_same_curves(*t.net, rebuilt, r.curve_ids);
  // The regularized polyline comes back, bit for bit; the others are not regularized.
  ASSERT_GT(r.polylines.size(), r.curve_ids[4]);
  EXPECT_EQ(r.polylines[r.curve_ids[4]], pl[4]);
  EXPECT_TRUE(r.polylines[r.curve_ids[0]].empty());
  // Writing the rebuilt network gives the same document.
  EXPECT_EQ(FR::network_to_json(rebuilt, info, r.polylines).dump(2), text);
}

TEST(NetworkJson, CappedCylinderRoundTripKeepsTrimRims)
{
  Cylinder_case c;
  FR::Network_json_info info;
  const nlohmann::json j = nlohmann::json::parse(FR::network_to_json(*c.net, info).dump());
  Network rebuilt(*c.ctx);
  const auto r = FR::read_network_json(j, rebuilt);
  ASSERT_TRUE(r.ok()) << r.message;
  expect_same_curves(*c.net, rebuilt, r.curve_ids);
  EXPECT_EQ(rebuilt.curve(r.curve_ids[0]).kind, FR::Curve_kind::TRIM);
  EXPECT_TRUE(rebuilt.curve(r.curve_ids[0]).closed);
  // caps, and the side cut in two by the meridians
  EXPECT_EQ(rebuilt.number_of_regions(), 4u);
}

TEST(NetworkJson, FileVertexIdsAndMeshVertexIds)
{
  Torus_case t;
  FR::Network_json_info info;
  const std::size_t n = t.ctx->number_of_vertices();
  info.file_vertex_index.resize(n);
  for(std::size_t k = 0; k < n; ++k)
    info.file_vertex_index[k] = n - 1 - k;  // as if the file listed them in reverse
  info.input = {{"path", "x.obj"}, {"vertices", n}, {"faces", t.ctx->number_of_faces()}, {"vertex_ids_match_file", false}};
  const nlohmann::json j = nlohmann::json::parse(FR::network_to_json(*t.net, info).dump());
  const auto& c0 = j["curves"][0];
  ASSERT_TRUE(c0.contains("mesh_vertices"));
  const auto& v0 = t.net->curve(0).vertices;
  for(std::size_t k = 0; k < v0.size(); ++k) {
    EXPECT_EQ(c0["mesh_vertices"][k].get<std::size_t>(), std::size_t(v0[k]));
    EXPECT_EQ(c0["vertices"][k].get<std::size_t>(), n - 1 - std::size_t(v0[k]));
  }
  Network rebuilt(*t.ctx);
  const auto r = FR::read_network_json(j, rebuilt);
  ASSERT_TRUE(r.ok()) << r.message;
  expect_same_curves(*t.net, rebuilt, r.curve_ids);

  // Without mesh_vertices, file ids that do not match the mesh cannot be used.
  nlohmann::json k = j;
  for(auto& c : k["curves"])
    c.erase("mesh_vertices");
  Network other(*t.ctx);
  EXPECT_EQ(FR::read_network_json(k, other).status, FR::Network_json_read_status::MESH_MISMATCH);
  EXPECT_EQ(other.number_of_curves(), 0u);
  // Identity numbering: no mesh_vertices key.
  FR::Network_json_info plain;
  EXPECT_FALSE(FR::network_to_json(*t.net, plain)["curves"][0].contains("mesh_vertices"));
}

// write_network_json() writes the curves and regions as text (internal/network_json_text.h):
// the file must be network_to_json().dump(2) byte for byte, with every optional key of a curve
// (strand, required_fragment, mesh_vertices, a regularized polyline), region errors, numbers
// with exponents and non-finite ones, and with no curve or region at all.
TEST(NetworkJson, WrittenFileIsTheDocumentDumped)
{
  const auto expect_same = [](const Network& net, const FR::Network_json_info& info, const Polylines& pl) {
    std::ostringstream os;
    ASSERT_TRUE(FR::write_network_json(os, net, info, pl));
    EXPECT_EQ(os.str(), FR::network_to_json(net, info, pl).dump(2) + "\n");
  };
  Torus_case t;
  FR::Network_json_info info;
  info.input_path = "torus \"x\".obj";
  info.min_flowline_edges = 6; // the 4-edge piece is a required fragment
  info.importance_deg = {0, 30, 1e-7, 20};
  info.timings_s = {{"read", 0.25}, {"network", std::numeric_limits<double>::infinity()}};
  info.extra = {{"note", "curves"}, {"curves", "not written: a fixed key"}};
  Polylines pl = fake_polylines(*t.net, 4);
  pl[4][0] = Point(1e-300, -0.0, 123456789012345678.0);
  expect_same(*t.net, info, pl);
  info.summary = FR::summarize_network_topology(*t.net);
  for(FR::Region_summary& r : info.summary.regions) {
    r.error_deg = 1.0 / double(r.id + 3);
    r.used_fallback = r.id % 2 == 1;
  }
  info.has_summary = true;
  const std::size_t n = t.ctx->number_of_vertices();
  for(std::size_t k = 0; k < n; ++k)
    info.file_vertex_index.push_back(n - 1 - k);
  expect_same(*t.net, info, pl);
  Network empty(*t.ctx);
  FR::Network_json_info none;
  none.has_summary = true; // no region either
  expect_same(empty, none, Polylines());
}

TEST(NetworkJson, BadDocumentsAreRejectedAndLeaveNoCurve)
{
  Torus_case t;
  const nlohmann::json good = nlohmann::json::parse(FR::network_to_json(*t.net, FR::Network_json_info()).dump());
  auto status_of = [&](const nlohmann::json& j) {
    Network n(*t.ctx);
    const auto r = FR::read_network_json(j, n);
    EXPECT_EQ(n.number_of_curves(), 0u) << r.message;
    return r.status;
  };
  nlohmann::json j = good;
  j["schema_version"] = 2;
  EXPECT_EQ(status_of(j), FR::Network_json_read_status::WRONG_SCHEMA);
  j = good;
  j.erase("curves");
  EXPECT_EQ(status_of(j), FR::Network_json_read_status::PARSE_ERROR);
  j = good;
  j["curves"][1]["kind"] = "ridge";
  EXPECT_EQ(status_of(j), FR::Network_json_read_status::PARSE_ERROR);
  j = good;
  j["curves"][2]["vertices"][0] = 1000000;
  EXPECT_EQ(status_of(j), FR::Network_json_read_status::MESH_MISMATCH);
  j = good;
  j["input"]["vertices"] = 5;
  EXPECT_EQ(status_of(j), FR::Network_json_read_status::MESH_MISMATCH);
  j = good;  // the last curve gets a jump between non-adjacent vertices: earlier curves are rolled back
  j["curves"][6]["vertices"][2] = std::size_t(torus_at(t.tp, 12, 9));
  EXPECT_EQ(status_of(j), FR::Network_json_read_status::INVALID_CURVE);
  Network n(*t.ctx);
  std::istringstream garbage("{ \"schema_version\": 1, ");
  EXPECT_EQ(FR::read_network_json(garbage, n).status, FR::Network_json_read_status::PARSE_ERROR);
}

TEST(NetworkJson, HasEveryDesignKeyWithTheRightType)
{
  Cylinder_case c;
  FR::Network_json_info info;
  info.input_path = "capped_cylinder.obj";
  info.dmax_deg = 20;
  info.options = {{"threads", 1}};
  info.timings_s = {{"read", 0.25}, {"network", 1.5}};
  const nlohmann::json j = nlohmann::json::parse(FR::network_to_json(*c.net, info).dump());

  ASSERT_TRUE(j.is_object());
  ASSERT_TRUE(j["schema_version"].is_number_integer());
  EXPECT_EQ(j["schema_version"].get<int>(), 1);

  const auto& in = j["input"];
  ASSERT_TRUE(in.is_object());
  EXPECT_TRUE(in["path"].is_string());
  EXPECT_EQ(in["path"].get<std::string>(), "capped_cylinder.obj");
  ASSERT_TRUE(in["vertices"].is_number_integer());
  EXPECT_EQ(in["vertices"].get<std::size_t>(), c.mesh.number_of_vertices());
  ASSERT_TRUE(in["faces"].is_number_integer());
  EXPECT_EQ(in["faces"].get<std::size_t>(), c.mesh.number_of_faces());

  ASSERT_TRUE(j["options"].is_object());
  EXPECT_TRUE(j["options"]["dmax_deg"].is_number_float());
  EXPECT_EQ(j["options"]["threads"].get<int>(), 1);

  ASSERT_TRUE(j["curves"].is_array());
  ASSERT_EQ(j["curves"].size(), c.net->number_of_curves());
  std::size_t trims = 0;
  for(const auto& jc : j["curves"]) {
    ASSERT_TRUE(jc["id"].is_number_integer());
    ASSERT_TRUE(jc["kind"].is_string());
    const std::string kind = jc["kind"].get<std::string>();
    EXPECT_TRUE(kind == "trim" || kind == "flowline");
    trims += kind == "trim";
    ASSERT_TRUE(jc["closed"].is_boolean());
    ASSERT_TRUE(jc["vertices"].is_array());
    ASSERT_GE(jc["vertices"].size(), 2u);
    for(const auto& v : jc["vertices"])
      ASSERT_TRUE(v.is_number_integer());
    if(jc["closed"].get<bool>()) {
      EXPECT_NE(jc["vertices"].front(), jc["vertices"].back());
    }
    ASSERT_TRUE(jc["polyline"].is_array());
    EXPECT_EQ(jc["polyline"].size(), jc["vertices"].size());
    for(const auto& p : jc["polyline"]) {
      ASSERT_TRUE(p.is_array());
      ASSERT_EQ(p.size(), 3u);
      for(const auto& x : p)
        ASSERT_TRUE(x.is_number());
    }
    EXPECT_TRUE(jc["length"].is_number());
  }
  EXPECT_EQ(trims, 2u);

  ASSERT_TRUE(j["regions"].is_array());
  ASSERT_EQ(j["regions"].size(), c.net->number_of_regions());
  std::size_t faces = 0;
  for(const auto& r : j["regions"]) {
    ASSERT_TRUE(r["id"].is_number_integer());
    ASSERT_TRUE(r["faces"].is_number_integer());
    ASSERT_TRUE(r["error_deg"].is_number());
    faces += r["faces"].get<std::size_t>();
  }
  EXPECT_EQ(faces, c.mesh.number_of_faces());

  const auto& s = j["summary"];
  ASSERT_TRUE(s.is_object());
  for(const char* k : {"curves", "trim_curves", "flowlines"})
    ASSERT_TRUE(s[k].is_number_integer()) << k;
  EXPECT_EQ(s["curves"].get<std::size_t>(), 4u);
  EXPECT_EQ(s["trim_curves"].get<std::size_t>(), 2u);
  EXPECT_EQ(s["flowlines"].get<std::size_t>(), 2u);
  EXPECT_TRUE(s["max_region_error_deg"].is_number_float());
  ASSERT_TRUE(s["junctions"].is_object());
  for(const char* k : {"x_crossings", "x_flowline_trim", "t_flowline_trim", "t_flowline_flowline", "valence2",
                       "dangling", "other"})
    ASSERT_TRUE(s["junctions"][k].is_number_integer()) << k;
  // each meridian ends on both rims: 4 flowline-trim T junctions
  EXPECT_EQ(s["junctions"]["t_flowline_trim"].get<int>(), 4);

  const auto& t = j["timings_s"];
  ASSERT_TRUE(t.is_object());
  ASSERT_TRUE(t["total"].is_number_float());
  EXPECT_DOUBLE_EQ(t["total"].get<double>(), 1.75);
  EXPECT_DOUBLE_EQ(t["read"].get<double>(), 0.25);
}

// ---------------------------------------------------------------- OBJ

TEST(NetworkObj, OneObjectPerCurveWithItsVerticesAndSegments)
{
  Cylinder_case c;
  const Polylines pl = fake_polylines(*c.net, 2);
  std::ostringstream os;
  ASSERT_TRUE(FR::write_network_obj(os, *c.net, pl));
  std::istringstream is(os.str());
  std::string line, current;
  std::map<std::string, std::size_t> nv;
  std::map<std::string, std::vector<std::size_t>> lines;
  std::size_t total = 0;
  std::map<std::string, std::size_t> first;
  while(std::getline(is, line)) {
    std::istringstream ls(line);
    std::string tag;
    ls >> tag;
    if(tag == "o") {
      ls >> current;
      ASSERT_EQ(nv.count(current), 0u) << "duplicate object " << current;
      nv[current] = 0;
      first[current] = total + 1;
    } else if(tag == "v") {
      ASSERT_FALSE(current.empty());
      double x, y, z;
      ASSERT_TRUE(bool(ls >> x >> y >> z));
      ++nv[current];
      ++total;
    } else if(tag == "l") { // 2-vertex segments only (Blender 3.4 reads one segment per `l` line)
      std::size_t a = 0, b = 0, extra = 0;
      ASSERT_TRUE(bool(ls >> a >> b)) << line;
      EXPECT_FALSE(bool(ls >> extra)) << "more than 2 vertices: " << line;
      if(lines[current].empty())
        lines[current].push_back(a);
      EXPECT_EQ(lines[current].back(), a) << "segments of " << current << " do not follow each other";
      lines[current].push_back(b);
    }
  }
  ASSERT_EQ(nv.size(), c.net->number_of_curves());
  for(std::size_t id : c.net->curve_ids()) {
    const auto& cv = c.net->curve(id);
    const std::string name = std::string(cv.kind == FR::Curve_kind::TRIM ? "trim_" : "flowline_") + std::to_string(id);
    ASSERT_EQ(nv.count(name), 1u) << name;
    EXPECT_EQ(nv[name], cv.vertices.size()) << name;
    const auto& l = lines[name];
    ASSERT_EQ(l.size(), cv.vertices.size() + (cv.closed ? 1 : 0)) << name;
    EXPECT_EQ(l.front(), first[name]);
    if(cv.closed) {
      EXPECT_EQ(l.back(), l.front());
    }
    for(std::size_t k : l) {
      EXPECT_GE(k, first[name]);
      EXPECT_LT(k, first[name] + nv[name]);
    }
  }
  // The regularized polyline of curve 2 is written instead of its edge path.
  std::ostringstream plain;
  FR::write_network_obj(plain, *c.net);
  EXPECT_NE(plain.str(), os.str());
  EXPECT_NE(os.str().find("o flowline_2"), std::string::npos);
}

// ---------------------------------------------------------------- PLY

TEST(RegionsPly, FaceCountAndRegionIdsMatch)
{
  Cylinder_case c;
  std::ostringstream os;
  ASSERT_TRUE(FR::write_regions_ply(os, *c.net));
  std::istringstream is(os.str());
  std::string line;
  std::size_t nv = 0, nf = 0;
  std::vector<std::string> face_props;
  bool in_face = false;
  while(std::getline(is, line) && line != "end_header") {
    std::istringstream ls(line);
    std::string a, b;
    ls >> a >> b;
    if(a == "element") {
      in_face = b == "face";
      (b == "vertex" ? nv : nf) = [&] { std::size_t n; ls >> n; return n; }();
    } else if(a == "property" && in_face) {
      face_props.push_back(line);
    }
  }
  ASSERT_EQ(nv, c.mesh.number_of_vertices());
  ASSERT_EQ(nf, c.mesh.number_of_faces());
  ASSERT_EQ(face_props.size(), 5u);
  EXPECT_EQ(face_props[1], "property int region");
  for(std::size_t k = 0; k < nv; ++k)
    ASSERT_TRUE(bool(std::getline(is, line)));
  std::map<long long, std::set<std::vector<int>>> colours;
  std::size_t k = 0;
  for(auto f : c.mesh.faces()) {
    ASSERT_TRUE(bool(std::getline(is, line)));
    std::istringstream ls(line);
    std::size_t deg;
    ls >> deg;
    EXPECT_EQ(deg, c.mesh.degree(f));
    std::vector<std::size_t> ids(deg);
    for(auto& i : ids) {
      ls >> i;
      EXPECT_LT(i, nv);
    }
    long long region;
    int r, g, b;
    ASSERT_TRUE(bool(ls >> region >> r >> g >> b));
    EXPECT_EQ(region, (long long)(c.net->region_of(f))) << "face " << k;
    colours[region].insert({r, g, b});
    ++k;
  }
  EXPECT_EQ(k, nf);
  ASSERT_EQ(colours.size(), c.net->number_of_regions());
  std::set<std::vector<int>> distinct;
  for(const auto& kv : colours) {
    EXPECT_EQ(kv.second.size(), 1u) << "region " << kv.first << " has several colours";
    distinct.insert(*kv.second.begin());
  }
  EXPECT_EQ(distinct.size(), colours.size()) << "two regions share a colour";
}

// ---------------------------------------------------------------- regions.obj / regions.mtl

TEST(RegionsObj, SameMeshAsThePlyWithOneMaterialPerRegionInItsColour)
{
  Cylinder_case c;
  std::ostringstream obj, mtl, ply;
  ASSERT_TRUE(FR::write_regions_obj(obj, *c.net, "r.mtl"));
  ASSERT_TRUE(FR::write_regions_mtl(mtl, *c.net));
  ASSERT_TRUE(FR::write_regions_ply(ply, *c.net));

  // regions.ply: the face lines (vertex ids, region, colour) after the vertices.
  std::istringstream ps(ply.str());
  std::string line;
  while(std::getline(ps, line) && line != "end_header") {
  }
  for(std::size_t k = 0; k < c.mesh.number_of_vertices(); ++k)
    ASSERT_TRUE(bool(std::getline(ps, line)));
  std::vector<std::vector<std::size_t>> ply_faces;
  std::map<long long, std::array<int, 3>> ply_colour;
  while(std::getline(ps, line)) {
    std::istringstream ls(line);
    std::size_t deg;
    ls >> deg;
    std::vector<std::size_t> ids(deg);
    for(auto& i : ids)
      ls >> i;
    long long region;
    std::array<int, 3> col;
    ASSERT_TRUE(bool(ls >> region >> col[0] >> col[1] >> col[2]));
    ply_faces.push_back(ids);
    ply_colour[region] = col;
  }
  ASSERT_EQ(ply_faces.size(), c.mesh.number_of_faces());

  // regions.mtl: newmtl region_<id> + Kd, one per region.
  std::map<std::string, std::array<double, 3>> kd;
  std::istringstream ms(mtl.str());
  std::string current;
  while(std::getline(ms, line)) {
    std::istringstream ls(line);
    std::string tag;
    ls >> tag;
    if(tag == "newmtl") {
      ls >> current;
      ASSERT_EQ(kd.count(current), 0u) << "duplicate material " << current;
      kd[current] = {-1, -1, -1};
    } else if(tag == "Kd") {
      ASSERT_TRUE(bool(ls >> kd[current][0] >> kd[current][1] >> kd[current][2])) << line;
    }
  }
  ASSERT_EQ(kd.size(), c.net->number_of_regions());
  for(const auto& [region, col] : ply_colour) {
    const std::string name = "region_" + std::to_string(region);
    ASSERT_EQ(kd.count(name), 1u) << name;
    for(int k = 0; k < 3; ++k)
      EXPECT_NEAR(kd[name][k], col[std::size_t(k)] / 255.0, 1e-6) << name;
  }

  // regions.obj: the library, every vertex, then every face in order with its region's material.
  std::istringstream os(obj.str());
  std::size_t nv = 0, nf = 0;
  std::string material, library;
  while(std::getline(os, line)) {
    std::istringstream ls(line);
    std::string tag;
    ls >> tag;
    if(tag == "mtllib")
      ls >> library;
    else if(tag == "v")
      ++nv;
    else if(tag == "usemtl")
      ls >> material;
    else if(tag == "f") {
      ASSERT_LT(nf, ply_faces.size());
      std::vector<std::size_t> ids;
      std::size_t i;
      while(ls >> i)
        ids.push_back(i - 1); // OBJ counts from 1
      EXPECT_EQ(ids, ply_faces[nf]) << "face " << nf;
      const auto f = *std::next(c.mesh.faces().begin(), std::ptrdiff_t(nf));
      EXPECT_EQ(material, "region_" + std::to_string(c.net->region_of(f))) << "face " << nf;
      ++nf;
    }
  }
  EXPECT_EQ(library, "r.mtl");
  EXPECT_EQ(nv, c.mesh.number_of_vertices());
  EXPECT_EQ(nf, c.mesh.number_of_faces());
}

// ---------------------------------------------------------------- SVG

struct Svg_path
{
  std::string id;
  std::vector<std::vector<std::array<double, 2>>> runs;
};

/// The `path` elements of an SVG written by render_network_svg (id and M/L runs).
std::vector<Svg_path> parse_paths(const std::string& svg)
{
  std::vector<Svg_path> out;
  std::size_t pos = 0;
  while((pos = svg.find("<path", pos)) != std::string::npos) {
    const std::size_t end = svg.find("/>", pos);
    const std::string el = svg.substr(pos, end - pos);
    pos = end;
    Svg_path p;
    const std::size_t ip = el.find(" id=\"");
    if(ip != std::string::npos)
      p.id = el.substr(ip + 5, el.find('"', ip + 5) - ip - 5);
    const std::size_t dp = el.find(" d=\"");
    std::istringstream ds(el.substr(dp + 4, el.find('"', dp + 4) - dp - 4));
    std::string tok;
    while(ds >> tok) {
      const char cmd = tok[0];
      if(cmd == 'Z')
        continue; // closes a filled face of the regions group
      double x = std::stod(tok.substr(1)), y;
      ds >> y;
      if(cmd == 'M')
        p.runs.emplace_back();
      p.runs.back().push_back({{x, y}});
    }
    out.push_back(std::move(p));
  }
  return out;
}

double distance_to_runs(const std::array<double, 2>& q, const Svg_path& p)
{
  double best = 1e300;
  for(const auto& run : p.runs)
    for(std::size_t i = 0; i + 1 < run.size(); ++i) {
      const double ax = run[i][0], ay = run[i][1], bx = run[i + 1][0], by = run[i + 1][1];
      const double dx = bx - ax, dy = by - ay, l2 = dx * dx + dy * dy;
      const double t = l2 > 0 ? std::clamp(((q[0] - ax) * dx + (q[1] - ay) * dy) / l2, 0.0, 1.0) : 0.0;
      best = std::min(best, std::hypot(q[0] - ax - t * dx, q[1] - ay - t * dy));
    }
  return best;
}

const Svg_path* find_path(const std::vector<Svg_path>& ps, const std::string& id)
{
  for(const auto& p : ps)
    if(p.id == id)
      return &p;
  return nullptr;
}

TEST(NetworkSvg, HiddenRearHalfOfTheBottomRimIsNotDrawn)
{
  Cylinder_case c;
  FR::Svg_options o;
  o.view.azimuth_deg = 30;
  o.view.elevation_deg = 20;
  const std::string svg = FR::render_network_svg(*c.net, o);
  const FR::Svg_projection proj = FR::svg_projection(*c.net, o);
  const auto paths = parse_paths(svg);
  const Svg_path* bottom = find_path(paths, "trim_" + std::to_string(c.bottom_rim));
  const Svg_path* top = find_path(paths, "trim_" + std::to_string(c.top_rim));
  ASSERT_NE(bottom, nullptr);
  ASSERT_NE(top, nullptr);
  std::size_t front = 0, rear = 0;
  for(V v : c.bottom) {
    const Point& p = c.mesh.point(v);
    double delta = std::atan2(p.y(), p.x()) * 180 / pi - o.view.azimuth_deg;
    delta = std::remainder(delta, 360.0);
    const double d = distance_to_runs(proj.to_page({{p.x(), p.y(), p.z()}}), *bottom);
    if(std::abs(delta) < 80) {
      EXPECT_LT(d, 0.5) << "front rim vertex at " << delta << " deg not drawn";
      ++front;
    } else if(std::abs(delta) > 100) {
      EXPECT_GT(d, 3.0) << "rear rim vertex at " << delta << " deg drawn";
      ++rear;
    }
  }
  EXPECT_GT(front, 20u);
  EXPECT_GT(rear, 20u);
  // The top rim is seen from above: all of it is drawn.
  for(V v : c.top) {
    const Point& p = c.mesh.point(v);
    EXPECT_LT(distance_to_runs(proj.to_page({{p.x(), p.y(), p.z()}}), *top), 0.5);
  }
  // Control: without hidden-line removal the rear half is drawn.
  o.remove_hidden = false;
  const auto all = parse_paths(FR::render_network_svg(*c.net, o));
  const Svg_path* bottom_all = find_path(all, "trim_" + std::to_string(c.bottom_rim));
  ASSERT_NE(bottom_all, nullptr);
  for(V v : c.bottom) {
    const Point& p = c.mesh.point(v);
    EXPECT_LT(distance_to_runs(proj.to_page({{p.x(), p.y(), p.z()}}), *bottom_all), 0.5);
  }
}

/// Minimal XML check: balanced tags, one root `svg`, attributes quoted.
bool well_formed(const std::string& s, std::string& why)
{
  std::vector<std::string> stack;
  std::size_t pos = 0, roots = 0;
  while((pos = s.find('<', pos)) != std::string::npos) {
    if(s.compare(pos, 5, "<?xml") == 0) {
      pos = s.find("?>", pos);
      continue;
    }
    if(s.compare(pos, 4, "<!--") == 0) {
      pos = s.find("-->", pos);
      if(pos == std::string::npos) { why = "unterminated comment"; return false; }
      continue;
    }
    const std::size_t end = s.find('>', pos);
    if(end == std::string::npos) { why = "unterminated tag"; return false; }
    std::string tag = s.substr(pos + 1, end - pos - 1);
    pos = end;
    if(std::count(tag.begin(), tag.end(), '"') % 2 != 0) { why = "unbalanced quotes in <" + tag + ">"; return false; }
    if(tag[0] == '/') {
      if(stack.empty() || stack.back() != tag.substr(1)) { why = "unexpected </" + tag.substr(1) + ">"; return false; }
      stack.pop_back();
      continue;
    }
    const bool self = tag.back() == '/';
    const std::string name = tag.substr(0, tag.find_first_of(" /"));
    if(stack.empty())
      ++roots;
    if(!self)
      stack.push_back(name);
  }
  if(!stack.empty()) { why = "unclosed <" + stack.back() + ">"; return false; }
  if(roots != 1) { why = "not exactly one root element"; return false; }
  return true;
}

// The hidden-line test starts each closest-point search from a hint (a mesh
// vertex, then the previous foot) instead of the tree's own kd-tree search:
// the same answers as a search without a hint, on points along the torus
// curves and off the surface, seen from a view where the tube hides parts of
// them; each answer leaves the hint at the point's foot on the surface.
TEST(NetworkSvg, VisibilityFromAHintIsTheVisibilityWithoutOne)
{
  Torus_case t;
  FR::Svg_options o;
  o.view.elevation_deg = 10; // low: the near side of the tube hides much of the far side
  const FR::Svg_projection proj = FR::svg_projection(*t.net, o);
  const double h = CGAL::to_double(t.ctx->mean_edge_length());
  const FR::internal::Visibility_tester<Context> tester(*t.ctx, proj.eye_direction(), o.visibility_offset * h, true);
  std::size_t hidden = 0, shown = 0;
  for(std::size_t id : t.net->curve_ids()) {
    const auto& c = t.net->curve(id);
    auto chained = tester.hint_at(c.vertices.front());
    ASSERT_TRUE(chained.valid);
    for(std::size_t i = 0; i + 1 < c.vertices.size(); ++i) {
      const auto a = FR::internal::to_array(t.ctx->point(c.vertices[i]));
      const auto b = FR::internal::to_array(t.ctx->point(c.vertices[i + 1]));
      for(double s : {0.0, 0.3, 0.5, 0.8}) { // chords lie off the surface
        const std::array<double, 3> p = {a[0] + s * (b[0] - a[0]), a[1] + s * (b[1] - a[1]), a[2] + s * (b[2] - a[2])};
        typename FR::internal::Visibility_tester<Context>::Hint none;
        const bool reference = tester.visible(p, none);
        ASSERT_EQ(tester.visible(p, chained), reference) << "curve " << id << " point " << i << " + " << s;
        EXPECT_LT(std::abs(std::sqrt(CGAL::squared_distance(chained.point, none.point))), 1e-9 * h);
        (reference ? shown : hidden) += 1;
      }
    }
  }
  EXPECT_GT(hidden, 20u); // both answers occur
  EXPECT_GT(shown, 20u);
}

/// The faces of `mesh` fanned into triangles from their first corner.
std::vector<CGAL::Epick::Triangle_3> fanned_triangles(const Mesh& mesh)
{
  std::vector<CGAL::Epick::Triangle_3> tris;
  for(auto f : faces(mesh)) {
    std::vector<Point> ps;
    for(auto v : CGAL::vertices_around_face(halfedge(f, mesh), mesh))
      ps.push_back(mesh.point(v));
    for(std::size_t i = 1; i + 1 < ps.size(); ++i)
      tris.emplace_back(ps[0], ps[i], ps[i + 1]);
  }
  return tris;
}

// The hidden-line tree's traits (internal/exact_fast_aabb_traits.h) answer as
// CGAL::AABB_traits: the same ray hits and the same closest points and triangles, on
// the torus's fanned quads, for rays from surface points (the hidden-line test's),
// from vertices, through vertices and edges, and along the faces' planes, and for
// closest-point searches started at the query point itself (radius 0) or nearby;
// and a box the ray meets is never reported missed.
TEST(NetworkSvg, ExactFastAabbTraitsAnswerAsCgal)
{
  using K = CGAL::Epick;
  using Triangle = K::Triangle_3;
  using Iterator = std::vector<Triangle>::const_iterator;
  using Primitive = CGAL::AABB_triangle_primitive<K, Iterator>;
  using Plain = CGAL::AABB_tree<CGAL::AABB_traits<K, Primitive>>;
  using Fast_traits = FR::internal::Exact_fast_aabb_traits<K, Primitive>;
  using Fast = CGAL::AABB_tree<Fast_traits>;
  Torus_case t;
  std::vector<Triangle> tris = fanned_triangles(t.mesh);
  Plain plain(tris.begin(), tris.end());
  Fast fast(tris.begin(), tris.end());
  const Fast_traits traits;
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-1, 1), w(0, 1);
  std::size_t hits = 0, misses = 0, zero_radius = 0;
  for(std::size_t k = 0; k < 1500; ++k) {
    const Triangle& a = tris[k % tris.size()];
    const Triangle& b = tris[(7 * k + 3) % tris.size()];
    const double s = w(rng), r = w(rng) * (1 - s);
    const Point on_a = a[0] + s * (a[1] - a[0]) + r * (a[2] - a[0]); // a point of triangle a
    const Point off(on_a.x() + 0.01 * u(rng), on_a.y() + 0.01 * u(rng), on_a.z() + 0.01 * u(rng));
    const K::Vector_3 random_dir(u(rng), u(rng), u(rng));
    std::vector<K::Ray_3> rays = {K::Ray_3(off, random_dir),   K::Ray_3(off, b[1] - off),
                                  K::Ray_3(on_a, random_dir),  K::Ray_3(a[0], random_dir),
                                  K::Ray_3(on_a, b[1] - on_a), K::Ray_3(on_a, CGAL::midpoint(b[0], b[2]) - on_a),
                                  K::Ray_3(on_a, a[1] - on_a), K::Ray_3(a[0], a[2] - a[0])};
    for(const K::Ray_3& ray : rays) {
      const bool reference = plain.do_intersect(ray);
      ASSERT_EQ(fast.do_intersect(ray), reference) << k;
      (reference ? hits : misses) += 1;
      for(const Triangle& tr : {a, b}) { // the predicates one by one
        const Primitive pr(std::find(tris.begin(), tris.end(), tr));
        ASSERT_EQ(traits.do_intersect_object()(ray, pr), CGAL::do_intersect(ray, tr)) << k;
        if(CGAL::do_intersect(ray, tr.bbox())) {
          ASSERT_TRUE(traits.do_intersect_object()(ray, tr.bbox())) << k;
        }
      }
    }
    // closest points from the point itself (radius 0), from a corner, and off the surface
    for(const Point& q : {on_a, off})
      for(const Point& hint : {on_a, a[0], b[1]}) {
        const Iterator at = std::find(tris.begin(), tris.end(), hint == b[1] ? b : a);
        const auto reference = plain.closest_point_and_primitive(q, Plain::Point_and_primitive_id(hint, at));
        const auto got = fast.closest_point_and_primitive(q, Fast::Point_and_primitive_id(hint, at));
        ASSERT_EQ(got.first, reference.first) << k;
        ASSERT_EQ(got.second, reference.second) << k;
        zero_radius += q == hint;
      }
  }
  EXPECT_GT(hits, 1000u); // both answers occur
  EXPECT_GT(misses, 500u) << hits;
  EXPECT_EQ(zero_radius, 1500u);
}

// The hidden-line rays' grid (internal/view_ray_grid.h) lists among a ray's candidates
// every triangle the ray meets, so that its exact test on them gives the tree's answer:
// on the torus's fanned quads and 300 random slivers, from six views (one along an
// axis), for rays from points of the triangles (the hidden-line test's), from just
// above them, from their corners and from their edges' midpoints (met at the source);
// and it prunes: a ray reads few of the triangles.
TEST(NetworkSvg, ViewRayGridHoldsEveryTriangleTheRayMeets)
{
  using K = CGAL::Epick;
  using Triangle = K::Triangle_3;
  using Primitive = CGAL::AABB_triangle_primitive<K, std::vector<Triangle>::const_iterator>;
  using Tree = CGAL::AABB_tree<FR::internal::Exact_fast_aabb_traits<K, Primitive>>;
  using P3 = FR::internal::View_ray_grid::P3;
  Torus_case t;
  std::vector<Triangle> tris = fanned_triangles(t.mesh);
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(-1, 1), w(0, 1);
  const CGAL::Bbox_3 box = CGAL::bbox_3(tris.begin(), tris.end());
  for(int k = 0; k < 300; ++k) { // slivers: long and needle-thin, as a trim's
    const Point a(box.xmin() + w(rng) * (box.xmax() - box.xmin()), box.ymin() + w(rng) * (box.ymax() - box.ymin()),
                  box.zmin() + w(rng) * (box.zmax() - box.zmin()));
    const K::Vector_3 along(u(rng), u(rng), u(rng));
    const K::Vector_3 across(1e-4 * u(rng), 1e-4 * u(rng), 1e-4 * u(rng));
    tris.emplace_back(a, a + along, a + 0.5 * along + across);
  }
  const Tree tree(tris.begin(), tris.end());
  const auto hits = tree.traits().do_intersect_object();
  std::size_t rays = 0, met = 0, read = 0;
  for(const std::array<double, 2> view : {std::array<double, 2>{45, 30}, {10, 10}, {-120, 60}, {0, 0}, {200, -45}, {0, 90}}) {
    FR::Svg_view sv;
    sv.azimuth_deg = view[0];
    sv.elevation_deg = view[1];
    const P3 eye = FR::Svg_projection(sv, {}, 800, 800, 24).eye_direction();
    const FR::internal::View_ray_grid grid = FR::internal::view_ray_grid_of(tris, eye, 0.001);
    const K::Vector_3 d(eye[0], eye[1], eye[2]);
    for(std::size_t k = 0; k < tris.size(); k += 3) {
      const Triangle& a = tris[k];
      const double s = w(rng), r = w(rng) * (1 - s);
      const Point on_a = a[0] + s * (a[1] - a[0]) + r * (a[2] - a[0]);
      for(const Point& source : {on_a, on_a + 0.001 * d, a[0], CGAL::midpoint(a[1], a[2])}) {
        const K::Ray_3 ray(source, d);
        ASSERT_TRUE(grid.answers_for(FR::internal::to_array(source)));
        std::set<std::size_t> candidates;
        EXPECT_FALSE(grid.any(FR::internal::to_array(source), [&](std::size_t c) { return !candidates.insert(c).second; }));
        for(std::size_t c = 0; c < tris.size(); ++c)
          if(hits(ray, Primitive(tris.begin() + std::ptrdiff_t(c)))) {
            ASSERT_EQ(candidates.count(c), 1u) << "view " << view[0] << "," << view[1] << " triangle " << c;
            ++met;
          }
        const bool any = grid.any(FR::internal::to_array(source), [&](std::size_t c) {
          return hits(ray, Primitive(tris.begin() + std::ptrdiff_t(c)));
        });
        ASSERT_EQ(any, tree.do_intersect(ray));
        read += candidates.size();
        ++rays;
      }
    }
  }
  EXPECT_GT(met, rays); // the source's own triangle and more
  EXPECT_LT(double(read), 0.02 * double(rays) * double(tris.size())) << read / rays << " of " << tris.size();
}

TEST(NetworkSvg, WellFormedDeterministicAndOnThePage)
{
  Torus_case t;
  FR::Svg_options o;
  o.color_flowlines_by_strand = true;
  const std::string a = FR::render_network_svg(*t.net, o);
  const std::string b = FR::render_network_svg(*t.net, o);
  EXPECT_EQ(a, b);
  std::string why;
  EXPECT_TRUE(well_formed(a, why)) << why;
  EXPECT_EQ(a.rfind("<?xml", 0), 0u);
  EXPECT_NE(a.find("<svg xmlns=\"http://www.w3.org/2000/svg\""), std::string::npos);
  EXPECT_NE(a.find("<g id=\"silhouette\""), std::string::npos);
  EXPECT_NE(a.find("<g id=\"flowlines\""), std::string::npos);
  EXPECT_NE(a.find("<g id=\"trims\""), std::string::npos);
  const auto paths = parse_paths(a);
  std::size_t curves = 0;
  for(const auto& p : paths) {
    curves += !p.id.empty();
    for(const auto& run : p.runs) {
      EXPECT_GE(run.size(), 2u);
      for(const auto& q : run) {
        EXPECT_GE(q[0], o.margin - 0.01);
        EXPECT_LE(q[0], o.width - o.margin + 0.01);
        EXPECT_GE(q[1], o.margin - 0.01);
        EXPECT_LE(q[1], o.height - o.margin + 0.01);
      }
    }
  }
  EXPECT_EQ(curves, t.net->number_of_curves());  // from a 3/4 view every torus curve shows somewhere
  // Parts of the torus are hidden behind the tube: the drawing with hidden lines has less ink.
  o.remove_hidden = false;
  const std::string full = FR::render_network_svg(*t.net, o);
  EXPECT_GT(full.size(), a.size());
  // Another view is another drawing; fixed two-decimal coordinates.
  o.remove_hidden = true;
  o.view.azimuth_deg = -30;
  EXPECT_NE(FR::render_network_svg(*t.net, o), a);
  EXPECT_EQ(FR::internal::format_fixed(-0.001, 2), "0.00");
  EXPECT_EQ(FR::internal::format_fixed(-12.345, 2), "-12.35");
  EXPECT_EQ(FR::internal::format_fixed(3.0, 0), "3");
}

// One Svg_renderer for several networks of a mesh (the levels of a d_max hierarchy)
// reuses the visible runs of a curve id only while the curve keeps its geometry:
// every drawing is the one render_network_svg() makes alone, also after a curve
// is removed, gets another path under the same id or regularized points, and when
// the importance range (the flowlines' stroke widths) changes.
TEST(NetworkSvg, OneRendererDrawsEveryNetworkAsAloneDrawn)
{
  Torus_case t;
  FR::Svg_options o;
  o.color_flowlines_by_strand = true;
  FR::Svg_renderer<Mesh> r(*t.ctx, o);
  EXPECT_EQ(r.render(*t.net), FR::render_network_svg(*t.net, o));
  const std::vector<std::size_t> ids = t.net->curve_ids();
  // the open piece (the last curve) moves to another parallel, same id
  std::vector<V> moved;
  for(int i = 1; i <= 5; ++i)
    moved.push_back(torus_at(t.tp, i, 9));
  t.net->set_curve_vertices(ids.back(), moved, false);
  const std::string after_move = r.render(*t.net);
  EXPECT_EQ(after_move, FR::render_network_svg(*t.net, o));
  t.net->remove_curve(ids[0]);
  EXPECT_EQ(r.render(*t.net), FR::render_network_svg(*t.net, o));
  const Polylines pl = fake_polylines(*t.net, ids[1]);
  EXPECT_EQ(r.render(*t.net, pl), FR::render_network_svg(*t.net, o, pl));
  EXPECT_EQ(r.render(*t.net), FR::render_network_svg(*t.net, o));
  FR::Svg_options oi = o; // importance by curve id: the stroke widths depend on the range drawn
  oi.importance_deg.assign(ids.back() + 1, 10.0);
  oi.importance_deg[ids.back()] = 30.0;
  FR::Svg_renderer<Mesh> ri(*t.ctx, oi);
  EXPECT_EQ(ri.render(*t.net), FR::render_network_svg(*t.net, oi));
  t.net->remove_curve(ids.back());
  EXPECT_EQ(ri.render(*t.net), FR::render_network_svg(*t.net, oi));
}

// With fill_regions, the faces seen from the viewpoint are painted in their
// region's colour (the colours of regions.ply), under the curves; the bottom cap
// of the cylinder, seen from above, is back-facing and not painted.
TEST(NetworkSvg, FillRegionsPaintsTheVisibleRegionsInTheirColours)
{
  Cylinder_case c;
  FR::Svg_options o;
  o.view.azimuth_deg = 30;
  o.view.elevation_deg = 20;
  EXPECT_EQ(FR::render_network_svg(*c.net, o).find("<g id=\"regions\""), std::string::npos); // off by default
  o.fill_regions = true;
  const std::string svg = FR::render_network_svg(*c.net, o);
  std::string why;
  EXPECT_TRUE(well_formed(svg, why)) << why;
  const std::size_t group = svg.find("<g id=\"regions\"");
  ASSERT_NE(group, std::string::npos);
  EXPECT_LT(group, svg.find("<g id=\"silhouette\"")); // under the curves
  std::set<std::string> fills;
  const std::size_t group_end = svg.find("</g>", group);
  for(std::size_t pos = svg.find("fill=\"#", group); pos < group_end; pos = svg.find("fill=\"#", pos + 1))
    fills.insert(svg.substr(pos + 6, 7));
  // Expected: the colours of the regions having a face that looks towards the viewer.
  const auto e = FR::svg_projection(*c.net, o).eye_direction();
  const std::vector<std::size_t> rids = c.net->region_ids();
  ASSERT_EQ(rids.size(), 4u); // two caps, two halves of the side
  std::set<std::string> seen, hidden;
  for(std::size_t k = 0; k < rids.size(); ++k) {
    bool front = false;
    for(auto f : c.net->faces_of_region(rids[k])) {
      const auto n = c.ctx->face_normal(f);
      front = front || n.x() * e[0] + n.y() * e[1] + n.z() * e[2] > 0;
    }
    (front ? seen : hidden).insert(FR::internal::region_colour_hex(k));
  }
  EXPECT_EQ(fills, seen);
  EXPECT_EQ(hidden.size(), 1u); // the bottom cap
  // The regions group has at least one closed face outline per painted region.
  const std::string regions = svg.substr(group, group_end - group);
  EXPECT_GE(std::count(regions.begin(), regions.end(), 'Z'), std::ptrdiff_t(seen.size()));
  // The hex colour is the regions.ply colour.
  for(std::size_t k = 0; k < 5; ++k) {
    const auto rgb = FR::internal::region_colour(k);
    const std::string hex = FR::internal::region_colour_hex(k);
    ASSERT_EQ(hex.size(), 7u);
    for(int i = 0; i < 3; ++i)
      EXPECT_EQ(std::stoi(hex.substr(1 + 2 * i, 2), nullptr, 16), int(rgb[i])) << hex;
  }
}

TEST(NetworkSvg, ParseView)
{
  FR::Svg_view v;
  ASSERT_TRUE(FR::parse_svg_view("30,20", v));
  EXPECT_DOUBLE_EQ(v.azimuth_deg, 30);
  EXPECT_DOUBLE_EQ(v.elevation_deg, 20);
  ASSERT_TRUE(FR::parse_svg_view(" -45.5 , 90 ", v));
  EXPECT_DOUBLE_EQ(v.azimuth_deg, -45.5);
  EXPECT_DOUBLE_EQ(v.elevation_deg, 90);
  for(const char* bad : {"", "30", "30,", ",20", "30,20,1", "a,b", "30,91", "30,-90.5", "nan,0", "30;20", "1e999,0"}) {
    FR::Svg_view w;
    EXPECT_FALSE(FR::parse_svg_view(bad, w)) << bad;
    EXPECT_DOUBLE_EQ(w.azimuth_deg, FR::Svg_view().azimuth_deg) << bad;
  }
}

// ---------------------------------------------------------------- everything at once

TEST(NetworkOutputs, WritesEveryFileIntoTheDirectory)
{
  Cylinder_case c;
  namespace fs = std::filesystem;
  const fs::path dir = fs::path(FLOWREP_BINARY_DIR) / "test_outputs" / "capped_cylinder";
  fs::remove_all(dir);
  FR::Network_json_info info;
  info.input_path = "capped_cylinder.obj";
  info.timings_s = {{"network", 0.5}, {"total", 0.75}};
  FR::Network_outputs_options opt;
  opt.views = {FR::Svg_view{-30, 20}, FR::Svg_view{90.5, 0}};
  const auto r = FR::write_network_outputs(dir.string(), *c.net, info, opt);
  ASSERT_TRUE(r.ok) << r.message;
  EXPECT_EQ(r.files.size(), 9u);
  for(const char* f : {"network.obj", "network.json", "regions.ply", "regions.obj", "regions.mtl", "network.svg",
                       "network_az-30_el20.svg", "network_az90.5_el0.svg", "network.html"})
    EXPECT_TRUE(fs::exists(dir / f)) << f;
  // The drawing on disk is the rendered string, byte for byte.
  {
    std::ifstream svg(dir / "network.svg", std::ios::binary);
    std::stringstream ss;
    ss << svg.rdbuf();
    EXPECT_EQ(ss.str(), FR::render_network_svg(*c.net, opt.svg));
    ASSERT_TRUE(FR::write_network_svg((dir / "again.svg").string(), *c.net, opt.svg));
    std::ifstream again(dir / "again.svg", std::ios::binary);
    std::stringstream sa;
    sa << again.rdbuf();
    EXPECT_EQ(sa.str(), ss.str());
  }
  std::ifstream in(dir / "network.json");
  const nlohmann::json j = nlohmann::json::parse(in);
  ASSERT_TRUE(j["timings_s"]["outputs"].is_number());
  EXPECT_GE(j["timings_s"]["total"].get<double>(), 0.75);
  Network rebuilt(*c.ctx);
  const auto rr = FR::read_network_json(j, rebuilt);
  ASSERT_TRUE(rr.ok()) << rr.message;
  expect_same_curves(*c.net, rebuilt, rr.curve_ids);

  // An impossible directory is reported, not thrown.
  const auto bad = FR::write_network_outputs((dir / "network.obj" / "sub").string(), *c.net, info, opt);
  EXPECT_FALSE(bad.ok);
  EXPECT_FALSE(bad.message.empty());
}

// ---------------------------------------------------------------- HTML viewer

/// The bytes of a base64 text (the alphabet of write_network_html.h); throws on a bad digit.
std::string from_base64(const std::string& text)
{
  const std::string digits = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  std::uint32_t acc = 0;
  int bits = 0;
  for(char ch : text) {
    if(ch == '=')
      break;
    const std::size_t d = digits.find(ch);
    if(d == std::string::npos)
      throw std::runtime_error("bad base64 digit");
    acc = (acc << 6) | std::uint32_t(d);
    bits += 6;
    if(bits >= 8) {
      bits -= 8;
      out += char((acc >> bits) & 0xff);
    }
  }
  return out;
}

/// The values of an embedded typed array, after checking its size and checksum.
template <class T>
std::vector<T> typed_array(const nlohmann::json& a)
{
  const std::string bytes = from_base64(a["base64"].get<std::string>());
  EXPECT_EQ(bytes.size(), 4 * a["count"].get<std::size_t>());
  EXPECT_EQ(FR::internal::fnv1a(bytes), a["fnv1a"].get<std::uint32_t>());
  std::vector<T> v(bytes.size() / 4);
  std::memcpy(v.data(), bytes.data(), 4 * v.size());  // little-endian host, as the page's typed arrays
  return v;
}

/// The text of `<script ... id="<id>">` in `page`.
std::string script_text(const std::string& page, const std::string& id)
{
  const std::size_t open = page.find("id=\"" + id + "\">");
  if(open == std::string::npos)
    return std::string();
  const std::size_t begin = open + id.size() + 6;
  return page.substr(begin, page.find("</script>", begin) - begin);
}

std::string html_page(const Network& net, const std::vector<FR::Network_html_level>& levels,
                      const FR::Network_html_options& opt)
{
  std::ostringstream os;
  EXPECT_TRUE(FR::write_network_html(os, net, levels, opt));
  return os.str();
}

TEST(NetworkHtml, EmbedsTheMeshTheCurvesAndEveryLevel)
{
  Cylinder_case c;
  const Network& net = *c.net;
  // Two levels: the network, and a coarser one with the two rims only and one region.
  FR::Network_summary summary = FR::summarize_network_topology(net);
  for(FR::Region_summary& r : summary.regions)
    r.error_deg = 3.0 + double(r.id);
  FR::Network_html_level coarse;
  coarse.dmax_deg = 30;
  coarse.curves = {c.top_rim, c.bottom_rim};
  coarse.face_region.assign(c.ctx->number_of_faces(), 7);
  coarse.regions = {FR::Region_summary{7, c.ctx->number_of_faces(), 12.5, false}};
  FR::Network_html_options opt;
  opt.title = "cylinder <test>";
  opt.importance_deg.assign(net.curve_ids().back() + 1, std::nan(""));
  opt.importance_deg[c.top_rim] = 30;
  const std::string page = html_page(net, {FR::network_html_level(net, 20, summary), coarse}, opt);

  const nlohmann::json j = nlohmann::json::parse(script_text(page, "flowrep-data"));
  EXPECT_EQ(j["title"], "cylinder <test>");  // written as \u003c: nothing ends the script early
  EXPECT_EQ(script_text(page, "flowrep-data").find('<'), std::string::npos);
  EXPECT_FALSE(j["mesh_omitted"].get<bool>());
  // The mesh: every vertex, every face fanned into (degree - 2) triangles.
  const auto positions = typed_array<float>(j["positions"]);
  ASSERT_EQ(positions.size(), 3 * c.ctx->number_of_vertices());
  for(V v : c.mesh.vertices())
    EXPECT_FLOAT_EQ(positions[3 * c.ctx->index(v) + 2], float(c.mesh.point(v).z()));
  const auto triangles = typed_array<std::uint32_t>(j["triangles"]);
  const auto triangle_face = typed_array<std::uint32_t>(j["triangle_face"]);
  std::size_t expected_triangles = 0;
  for(auto f : c.mesh.faces())
    expected_triangles += c.mesh.degree(f) - 2;
  EXPECT_EQ(triangles.size(), 3 * expected_triangles);
  ASSERT_EQ(triangle_face.size(), expected_triangles);
  EXPECT_TRUE(std::is_sorted(triangle_face.begin(), triangle_face.end()));
  EXPECT_EQ(triangle_face.back(), c.ctx->number_of_faces() - 1);
  EXPECT_LT(*std::max_element(triangles.begin(), triangles.end()), c.ctx->number_of_vertices());

  // The curves: each with its kind, length and points; importance only where known.
  const auto points = typed_array<float>(j["curve_points"]);
  ASSERT_EQ(j["curves"].size(), net.number_of_curves());
  for(const auto& jc : j["curves"]) {
    const auto& curve = net.curve(jc["id"].get<std::size_t>());
    EXPECT_EQ(jc["kind"], FR::to_string(curve.kind));
    EXPECT_EQ(jc["closed"].get<bool>(), curve.closed);
    EXPECT_EQ(jc.contains("importance_deg"), jc["id"] == c.top_rim);
    ASSERT_EQ(jc["count"].get<std::size_t>(), curve.vertices.size());
    const std::size_t first = jc["first"].get<std::size_t>();
    double length = 0;
    for(std::size_t k = 0; k < curve.vertices.size(); ++k) {
      const Point& p = c.mesh.point(curve.vertices[k]);
      EXPECT_FLOAT_EQ(points[3 * (first + k)], float(p.x()));
      if(k > 0 || curve.closed)
        length += std::sqrt(CGAL::squared_distance(p, c.mesh.point(curve.vertices[(k + curve.vertices.size() - 1) %
                                                                                  curve.vertices.size()])));
    }
    EXPECT_NEAR(jc["length"].get<double>(), length, 1e-9);
  }
  // The levels: visible curves, the region of each face, the d_c of each region.
  ASSERT_EQ(j["levels"].size(), 2u);
  const auto& fine = j["levels"][0];
  EXPECT_EQ(fine["curves"].get<std::vector<std::size_t>>(), net.curve_ids());
  const auto fine_regions = typed_array<std::int32_t>(fine["face_region"]);
  std::size_t k = 0;
  for(auto f : c.mesh.faces())
    EXPECT_EQ(fine_regions[k++], std::int32_t(net.region_of(f)));
  ASSERT_EQ(fine["regions"].size(), net.number_of_regions());
  for(const auto& r : fine["regions"])
    EXPECT_DOUBLE_EQ(r["d_c_deg"].get<double>(), 3.0 + r["id"].get<double>());
  const auto& coarse_j = j["levels"][1];
  EXPECT_EQ(coarse_j["curves"].get<std::vector<std::size_t>>(),
            (std::vector<std::size_t>{(std::min)(c.top_rim, c.bottom_rim), (std::max)(c.top_rim, c.bottom_rim)}));
  const auto coarse_regions = typed_array<std::int32_t>(coarse_j["face_region"]);
  EXPECT_EQ(std::count(coarse_regions.begin(), coarse_regions.end(), 7), std::ptrdiff_t(c.ctx->number_of_faces()));
  EXPECT_DOUBLE_EQ(coarse_j["max_d_c_deg"].get<double>(), 12.5);

  // three.js, its OrbitControls and the viewer, embedded whole.
  std::size_t three = 0;
  for(const char* const* chunk = FR::internal::three_js_chunks; *chunk; ++chunk)
    three += std::strlen(*chunk);
  EXPECT_GT(three, 100000u);
  EXPECT_EQ(script_text(page, "flowrep-three").size(), three);
  EXPECT_NE(script_text(page, "flowrep-orbit-controls").find("class OrbitControls"), std::string::npos);
  EXPECT_NE(page.find("document.title = 'flowrep '"), std::string::npos);
  // Deterministic.
  EXPECT_EQ(page, html_page(net, {FR::network_html_level(net, 20, summary), coarse}, opt));
}

TEST(NetworkHtml, AboveTheFaceBudgetTheMeshGivesWayToItsFeatureEdges)
{
  Cylinder_case c;
  FR::Network_html_options opt;
  opt.face_budget = c.ctx->number_of_faces() - 1;
  const auto level = FR::network_html_level(*c.net, 20, FR::summarize_network_topology(*c.net));
  const nlohmann::json j = nlohmann::json::parse(script_text(html_page(*c.net, {level}, opt), "flowrep-data"));
  EXPECT_TRUE(j["mesh_omitted"].get<bool>());
  EXPECT_EQ(j["positions"]["count"], 0);
  EXPECT_EQ(j["levels"][0]["face_region"]["count"], 0);
  // The closed capped cylinder: its only edges sharper than 40 degrees are the two rims.
  EXPECT_EQ(j["feature_edges_count"].get<std::size_t>(), c.bottom.size() + c.top.size());
  EXPECT_EQ(typed_array<float>(j["feature_edges"]).size(), 6 * (c.bottom.size() + c.top.size()));
  opt.face_budget = c.ctx->number_of_faces();  // at the budget: the mesh is kept
  const nlohmann::json k = nlohmann::json::parse(script_text(html_page(*c.net, {level}, opt), "flowrep-data"));
  EXPECT_FALSE(k["mesh_omitted"].get<bool>());
}

TEST(NetworkHtml, BadLevelsAreRefused)
{
  Cylinder_case c;
  std::ostringstream os;
  EXPECT_THROW(FR::write_network_html(os, *c.net, {}), std::invalid_argument);
  FR::Network_html_level level;
  level.curves = {999};
  EXPECT_THROW(FR::write_network_html(os, *c.net, {level}), std::invalid_argument);
  level.curves = c.net->curve_ids();
  level.face_region = {0, 1};
  EXPECT_THROW(FR::write_network_html(os, *c.net, {level}), std::invalid_argument);
}

} // namespace
