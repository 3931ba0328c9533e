// SPDX-License-Identifier: GPL-3.0-or-later
// Flowline extraction (thesis chapter 6): the "Done when" list of issue 5.
#include <CGAL/FlowRep/extract_flowlines.h>
#include <CGAL/FlowRep/IO/write_flowlines.h>
#include <CGAL/FlowRep/Mesh_context.h>
#include <CGAL/FlowRep/generate_shapes.h>

#include "flowline_test_shapes.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <set>
#include <sstream>
#include <string>
#include <vector>

namespace FR = CGAL::FlowRep;
using namespace flowline_test;
using Result = FR::Flowline_extraction_result<Mesh>;
using Line = FR::Flowline<Mesh>;

namespace {

const double pi = std::acos(-1.0);

std::vector<std::size_t> ids(const Line& f)
{
  std::vector<std::size_t> r;
  for(auto v : f.vertices)
    r.push_back(id(v));
  return r;
}

// Vertex-index pairs of the edges of a flowline, in order.
std::vector<std::pair<std::size_t, std::size_t>> edge_keys(const Line& f)
{
  const auto v = ids(f);
  std::vector<std::pair<std::size_t, std::size_t>> r;
  for(std::size_t k = 0; k + 1 < v.size(); ++k)
    r.push_back(key(v[k], v[k + 1]));
  if(f.closed && v.size() > 1)
    r.push_back(key(v.back(), v.front()));
  return r;
}

// Checks the output invariants every run must satisfy: consecutive vertices
// share a mesh edge, closed paths do not repeat their first vertex, every
// non-trim edge is in exactly one flowline of each list, no trim edge is used,
// and the per-edge strand labels agree with the flowline strands.
void check_partition(const Mesh& mesh, const std::vector<bool>& trim, const std::vector<Line>& lines,
                     const std::vector<std::size_t>& strand_of_edge, bool border_is_trim = true)
{
  std::vector<int> count(num_edges(mesh), 0);
  for(const Line& f : lines) {
    ASSERT_GE(f.vertices.size(), 2u);
    if(f.closed) {
      EXPECT_NE(f.vertices.front(), f.vertices.back());
    }
    const std::size_t n = f.vertices.size();
    for(std::size_t k = 0; k < f.number_of_edges(); ++k) {
      const auto h = mesh.halfedge(f.vertices[k], f.vertices[(k + 1) % n]);
      ASSERT_TRUE(h.is_valid()) << "consecutive flowline vertices must share an edge";
      const std::size_t e = std::size_t(mesh.edge(h));
      ++count[e];
      EXPECT_EQ(strand_of_edge[e], f.strand);
    }
  }
  for(auto e : edges(mesh)) {
    const std::size_t i = std::size_t(e);
    const bool is_trim = trim[i] || (border_is_trim && mesh.is_border(e));
    EXPECT_EQ(count[i], is_trim ? 0 : 1) << "edge " << i;
    if(is_trim) {
      EXPECT_EQ(strand_of_edge[i], Result::npos);
    }
  }
}

// Largest turn between consecutive edges of a flowline, in the tangent plane
// (and in 3D), skipping the vertices in `skip`.
std::pair<double, double> max_turn(const FR::Mesh_context<Mesh>& ctx, const Line& f, const std::set<std::size_t>& skip)
{
  const std::size_t n = f.vertices.size();
  double worst_plane = 0, worst_3d = 0;
  for(std::size_t k = 0; k < n; ++k) {
    if(!f.closed && (k == 0 || k + 1 == n))
      continue;
    const auto v = f.vertices[k];
    if(skip.count(id(v)))
      continue;
    const auto p = ctx.point(v);
    const auto a = ctx.point(f.vertices[(k + n - 1) % n]);
    const auto b = ctx.point(f.vertices[(k + 1) % n]);
    auto din = p - a, dout = b - p;
    const auto nn = ctx.vertex_normal(v);
    auto angle = [](const Mesh::Point::R::Vector_3& x, const Mesh::Point::R::Vector_3& y) {
      const double c = x * y / std::sqrt(x.squared_length() * y.squared_length());
      return std::acos(std::max(-1.0, std::min(1.0, c))) * 180 / pi;
    };
    worst_3d = std::max(worst_3d, angle(din, dout));
    din = din - (din * nn) * nn;
    dout = dout - (dout * nn) * nn;
    worst_plane = std::max(worst_plane, angle(din, dout));
  }
  return {worst_plane, worst_3d};
}

double mean_edges(const std::vector<Line>& lines)
{
  double s = 0;
  for(const Line& f : lines)
    s += double(f.number_of_edges());
  return lines.empty() ? 0 : s / double(lines.size());
}

} // namespace

// ---------------------------------------------------------------- clean torus

class CleanTorus : public ::testing::TestWithParam<std::pair<int, int>> {};

TEST_P(CleanTorus, MeridiansAndParallelsAreExactlyTheLoops)
{
  const auto [n, m] = GetParam();
  FR::shapes::Torus_parameters tp;
  tp.meridians = n;
  tp.parallels = m;
  const Mesh mesh = FR::shapes::make_torus(tp);
  const FR::Mesh_context<Mesh> ctx(mesh);
  const std::vector<bool> trim(num_edges(mesh), false);
  const Result r = FR::extract_flowlines(ctx, trim);

  // meridian edge: both ends in the same column i (vertex index = j + i m)
  auto is_meridian = [&](std::pair<std::size_t, std::size_t> e) { return e.first / m == e.second / m; };
  for(const auto* lines : {&r.initial_flowlines, &r.reliable_flowlines}) {
    int meridians = 0, parallels = 0;
    for(const Line& f : *lines) {
      EXPECT_TRUE(f.closed);
      const auto ek = edge_keys(f);
      const auto mer = std::count_if(ek.begin(), ek.end(), is_meridian);
      EXPECT_TRUE(mer == 0 || std::size_t(mer) == ek.size()) << "a flowline mixes the two families";
      if(std::size_t(mer) == ek.size()) {
        ++meridians;
        EXPECT_EQ(ek.size(), std::size_t(m));
      } else {
        ++parallels;
        EXPECT_EQ(ek.size(), std::size_t(n));
      }
    }
    EXPECT_EQ(meridians, n);
    EXPECT_EQ(parallels, m);
    EXPECT_EQ(lines->size(), std::size_t(n + m));
  }
  check_partition(mesh, trim, r.initial_flowlines, r.initial_strand_of_edge);
  check_partition(mesh, trim, r.reliable_flowlines, r.reliable_strand_of_edge);

  // Strand families never mix: no strand holds a meridian and a parallel edge.
  for(const auto* labels : {&r.initial_strand_of_edge, &r.reliable_strand_of_edge}) {
    std::map<std::size_t, std::set<bool>> families;
    for(auto e : edges(mesh)) {
      const auto h = mesh.halfedge(e);
      families[(*labels)[std::size_t(e)]].insert(is_meridian(key(id(mesh.source(h)), id(mesh.target(h)))));
    }
    for(const auto& [s, fam] : families)
      EXPECT_EQ(fam.size(), 1u) << "strand " << s << " mixes meridian and parallel edges";
  }
  EXPECT_EQ(r.statistics.edge_graph_nodes, num_edges(mesh));
  EXPECT_GT(r.statistics.initial_objective, 0);
}

INSTANTIATE_TEST_SUITE_P(Grids, CleanTorus,
                         ::testing::Values(std::make_pair(24, 12), std::make_pair(17, 9), std::make_pair(48, 16)));
