// SPDX-License-Identifier: GPL-3.0-or-later
// Copyright (c) 2026 The FlowRep developers.
#ifndef CGAL_FLOWREP_INTERNAL_SOUP_WELD_H
#define CGAL_FLOWREP_INTERNAL_SOUP_WELD_H

/// \file soup_weld.h
/// Welding of coincident vertices in a polygon soup, used by `CGAL::FlowRep::read_mesh()`
/// (doc/design_decisions.md, "Coincident vertices"): real remeshers (QuadriFlow written
/// with 6 significant digits) leave faces whose vertices coincide or nearly do. Such a
/// face is merged away instead of rejecting the whole file, as long as the repair stays
/// small. Also the face measure (vector area against the longest edge) that the reader's
/// validation uses.

#include <CGAL/number_utils.h>

#include <CGAL/FlowRep/internal/union_find.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <iomanip>
#include <numeric>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

namespace CGAL {
namespace FlowRep {
namespace internal {

template <typename Point>
std::array<double, 3> to_double_array(const Point& p)
{
  return {{CGAL::to_double(p.x()), CGAL::to_double(p.y()), CGAL::to_double(p.z())}};
}

/// The norm of a polygon's vector area and its longest squared edge length.
struct Face_measure
{
  double area_norm = 0;
  double longest2 = 0;
};

/// Vector area (sum of p_i x p_{i+1}, relative to p_0) and longest squared edge of `face`.
template <typename Point>
Face_measure measure_face(const std::vector<Point>& points, const std::vector<std::size_t>& face)
{
  const std::array<double, 3> p0 = to_double_array(points[face[0]]);
  std::array<double, 3> area{{0, 0, 0}};
  Face_measure m;
  for(std::size_t k = 0; k < face.size(); ++k)
  {
    const std::array<double, 3> a = to_double_array(points[face[k]]);
    const std::array<double, 3> b = to_double_array(points[face[(k + 1) % face.size()]]);
    const double ax = a[0] - p0[0], ay = a[1] - p0[1], az = a[2] - p0[2];
    const double bx = b[0] - p0[0], by = b[1] - p0[1], bz = b[2] - p0[2];
    area[0] += ay * bz - az * by;
    area[1] += az * bx - ax * bz;
    area[2] += ax * by - ay * bx;
    const double ex = b[0] - a[0], ey = b[1] - a[1], ez = b[2] - a[2];
    m.longest2 = (std::max)(m.longest2, ex * ex + ey * ey + ez * ez);
  }
  // |area| scaled by its largest component, so that squaring neither overflows (edges beyond
  // ~1e77) nor underflows (edges below ~1e-81) before the squared edge lengths do.
  const double amax = (std::max)({std::abs(area[0]), std::abs(area[1]), std::abs(area[2])});
  const double x = amax == 0 ? 0.0 : area[0] / amax, y = amax == 0 ? 0.0 : area[1] / amax,
               z = amax == 0 ? 0.0 : area[2] / amax;
  m.area_norm = amax == 0 ? 0.0 : 0.5 * amax * std::sqrt(x * x + y * y + z * z);
  return m;
}

/// `true` when `face` has zero area: the norm of its vector area is at most
/// `tolerance` times the square of its longest edge.
template <typename Point>
bool has_zero_area(const std::vector<Point>& points, const std::vector<std::size_t>& face, double tolerance)
{
  const Face_measure m = measure_face(points, face);
  return !(m.area_norm > tolerance * m.longest2);
}

/// What `weld_coincident_vertices()` found and did.
struct Weld_report
{
  double tolerance = 0;                  ///< the absolute distance below which vertices coincide
  std::size_t defect_faces = 0;          ///< faces with coincident vertices that make them degenerate
  std::size_t welded_vertices = 0;       ///< vertices merged into another one
  std::size_t removed_faces = 0;         ///< faces that collapsed and were removed
  std::size_t reduced_faces = 0;         ///< faces kept with fewer vertices
  std::size_t rejected_faces = 0;        ///< defect faces the validation rejects as they are (two vertices at
                                         ///< one position, one vertex twice, or zero area)
  bool refused = false;                  ///< too many faces would change, and some are rejected: nothing changed
  bool kept = false;                     ///< too many faces would change, but none is rejected: nothing changed
                                         ///< (in both cases the counts say what the weld would have done)

  std::size_t changed_faces() const { return removed_faces + reduced_faces; }
};

/// `x` with 3 significant digits, e.g. "1.23e-05".
inline std::string short_number(double x)
{
  std::ostringstream os;
  os << std::setprecision(3) << x;
  return os.str();
}

/// `face` with every vertex replaced by `rep(v)` and cyclically repeated neighbours
/// dropped; empty when the result repeats a vertex elsewhere (the face is pinched) or
/// has fewer than 3 vertices: it collapsed.
template <typename Rep>
std::vector<std::size_t> welded_face(const std::vector<std::size_t>& face, Rep rep)
{
  std::vector<std::size_t> out;
  for(std::size_t v : face)
  {
    const std::size_t w = rep(v);
    if(out.empty() || out.back() != w)
      out.push_back(w);
  }
  while(out.size() > 1 && out.front() == out.back())
    out.pop_back();
  std::vector<std::size_t> sorted(out);
  std::sort(sorted.begin(), sorted.end());
  if(out.size() < 3 || std::adjacent_find(sorted.begin(), sorted.end()) != sorted.end())
    out.clear();
  return out;
}

/// Welds coincident vertices where they make a face degenerate.
///
/// Two vertices of one face coincide when they are at most `relative_tolerance` times the
/// median edge length of the soup apart, and at most `relative_tolerance` times the median
/// edge length of that face (or are the same vertex). A face is a defect when it
/// has two coincident vertices at exactly the same position (or one vertex twice), or when
/// merging its coincident vertices collapses it (fewer than 3 vertices left, a vertex left
/// twice, or zero area). Only the coincident pairs of defect faces are merged, each set into
/// its smallest vertex id (whose position is kept): a face that merely has a short edge (the
/// tips of Crane's oloid have edges of 1e-6 of the mean length) is left alone. Then every
/// face is rewritten; a face that collapses, or has zero area after losing a vertex, is
/// removed. Merged-away vertices are left unused (the caller drops them).
///
/// Nothing is changed when no face is a defect, when the soup has an index out of range, a
/// face of fewer than 3 vertices or a non-finite coordinate (the validation reports those),
/// or when more than `max_changed_fraction` of the faces would be removed or lose a vertex:
/// then `refused` is set if some defect face is one the validation rejects as it is (two
/// vertices at one position, one vertex twice, zero area), and `kept` otherwise (the faces
/// only nearly collapse, and the file is read as it is). `face_lines` (one entry per face,
/// or empty) is kept in step.
template <typename Point>
Weld_report weld_coincident_vertices(const std::vector<Point>& points, std::vector<std::vector<std::size_t> >& faces,
                                     std::vector<std::size_t>& face_lines, double relative_tolerance,
                                     double max_changed_fraction, double degenerate_area_tolerance)
{
  Weld_report report;
  std::vector<std::array<double, 3> > c;
  c.reserve(points.size());
  for(const Point& p : points)
  {
    c.push_back(to_double_array(p));
    if(!std::isfinite(c.back()[0]) || !std::isfinite(c.back()[1]) || !std::isfinite(c.back()[2]))
      return report;
  }
  std::vector<double> lengths;
  auto distance = [&](std::size_t a, std::size_t b) {
    const double dx = c[a][0] - c[b][0], dy = c[a][1] - c[b][1], dz = c[a][2] - c[b][2];
    return std::sqrt(dx * dx + dy * dy + dz * dz);
  };
  for(const std::vector<std::size_t>& face : faces)
  {
    if(face.size() < 3)
      return report;
    for(std::size_t v : face)
      if(v >= points.size())
        return report;
    for(std::size_t k = 0; k < face.size(); ++k)
      lengths.push_back(distance(face[k], face[(k + 1) % face.size()]));
  }
  if(lengths.empty())
    return report;
  // The median, not the mean: a few huge edges must not make every small face coincident.
  std::nth_element(lengths.begin(), lengths.begin() + lengths.size() / 2, lengths.end());
  if(!std::isfinite(lengths[lengths.size() / 2]))
    return report;
  report.tolerance = relative_tolerance * lengths[lengths.size() / 2];

  // Defect faces, their coincident pairs merged in `welded`.
  Union_find<std::size_t> welded(points.size());
  std::vector<std::pair<std::size_t, std::size_t> > pairs;
  std::vector<std::size_t> local(points.size());
  std::vector<double> face_edges;
  for(std::size_t f = 0; f < faces.size(); ++f)
  {
    const std::vector<std::size_t>& face = faces[f];
    pairs.clear();
    // The face's own scale bounds the tolerance too: in a mesh whose faces differ in size by
    // many orders of magnitude, the mean edge length says nothing about a small face.
    face_edges.clear();
    for(std::size_t k = 0; k < face.size(); ++k)
      face_edges.push_back(distance(face[k], face[(k + 1) % face.size()]));
    std::nth_element(face_edges.begin(), face_edges.begin() + face_edges.size() / 2, face_edges.end());
    const double tolerance = (std::min)(report.tolerance, relative_tolerance * face_edges[face_edges.size() / 2]);
    bool exact = false;  // two vertices at one position, or one vertex twice
    for(std::size_t a = 0; a < face.size(); ++a)
      for(std::size_t b = a + 1; b < face.size(); ++b)
      {
        const bool same = face[a] == face[b];
        const double d = same ? 0.0 : distance(face[a], face[b]);
        if(!(d <= tolerance))
          continue;
        pairs.emplace_back(face[a], face[b]);
        exact = exact || d == 0;
      }
    if(pairs.empty())
      continue;
    // Merge this face's pairs alone to see whether it collapses.
    for(std::size_t v : face)
      local[v] = v;
    auto local_find = [&](std::size_t v) {
      while(local[v] != v)
        v = local[v];
      return v;
    };
    for(const auto& p : pairs)
    {
      const std::size_t a = local_find(p.first), b = local_find(p.second);
      if(a != b)
        local[(std::max)(a, b)] = (std::min)(a, b);
    }
    const std::vector<std::size_t> merged = welded_face(face, local_find);
    const bool collapses = merged.empty() || has_zero_area(points, merged, degenerate_area_tolerance);
    if(!exact && !collapses)
      continue;
    if(exact || has_zero_area(points, face, degenerate_area_tolerance))
      ++report.rejected_faces;
    ++report.defect_faces;
    for(const auto& p : pairs)
      welded.unite(p.first, p.second);
  }
  if(report.defect_faces == 0)
    return report;

  // Every face rewritten: removed when it collapses, counted when it loses a vertex.
  std::vector<std::vector<std::size_t> > out;
  std::vector<std::size_t> out_lines;
  out.reserve(faces.size());
  for(std::size_t f = 0; f < faces.size(); ++f)
  {
    std::vector<std::size_t> face = welded_face(faces[f], [&](std::size_t v) { return welded.find(v); });
    if(face.empty() || (face.size() < faces[f].size() && has_zero_area(points, face, degenerate_area_tolerance)))
    {
      ++report.removed_faces;
      continue;
    }
    if(face.size() < faces[f].size())
      ++report.reduced_faces;
    out.push_back(std::move(face));
    if(f < face_lines.size())
      out_lines.push_back(face_lines[f]);
  }
  if(double(report.changed_faces()) > max_changed_fraction * double(faces.size()))
  {
    // Faces that only nearly collapse pass the validation as they are: keep the file as it is.
    (report.rejected_faces > 0 ? report.refused : report.kept) = true;
    return report;
  }
  std::vector<char> used(points.size(), 0);
  for(const std::vector<std::size_t>& face : faces)
    for(std::size_t v : face)
      used[v] = 1;
  for(std::size_t v = 0; v < points.size(); ++v)
    report.welded_vertices += (used[v] && welded.find(v) != v) ? 1 : 0;
  faces.swap(out);
  if(!face_lines.empty())
    face_lines.swap(out_lines);
  return report;
}

} // namespace internal
} // namespace FlowRep
} // namespace CGAL

#endif // CGAL_FLOWREP_INTERNAL_SOUP_WELD_H
