// SPDX-License-Identifier: GPL-3.0-or-later
// Copyright (c) 2026 The FlowRep developers.
#ifndef CGAL_FLOWREP_IO_WRITE_FLOWLINES_H
#define CGAL_FLOWREP_IO_WRITE_FLOWLINES_H

/// \file IO/write_flowlines.h
/// \ingroup PkgFlowRepRef
/// Debug dump of flowlines as coloured polylines (OBJ with vertex colours, or
/// PLY with vertex and edge elements), one colour per strand, for
/// `flowrep --dump-flowlines`.

#include <CGAL/FlowRep/extract_flowlines.h>

#include <CGAL/boost/graph/properties.h>

#include <array>
#include <cctype>
#include <cmath>
#include <cstddef>
#include <fstream>
#include <ostream>
#include <string>
#include <vector>

namespace CGAL {
namespace FlowRep {

/*!
  \ingroup PkgFlowRepRef
  A colour per strand id (8-bit RGB): hues spread by the golden ratio, so
  that strands with nearby ids look different. `std::size_t(-1)` (no strand)
  is grey. Deterministic.
*/
inline std::array<unsigned char, 3> strand_colour(std::size_t strand)
{
  if(strand == std::size_t(-1))
    return {128, 128, 128};
  const double golden = 0.61803398874989484820;
  const double hue = std::fmod(0.1 + golden * double(strand % 100003), 1.0) * 6.0;
  const double s = 0.8, v = 0.95;
  const int sector = int(hue) % 6;
  const double f = hue - std::floor(hue);
  const double p = v * (1 - s), q = v * (1 - s * f), t = v * (1 - s * (1 - f));
  double rgb[3];
  switch(sector) {
  case 0: rgb[0] = v; rgb[1] = t; rgb[2] = p; break;
  case 1: rgb[0] = q; rgb[1] = v; rgb[2] = p; break;
  case 2: rgb[0] = p; rgb[1] = v; rgb[2] = t; break;
  case 3: rgb[0] = p; rgb[1] = q; rgb[2] = v; break;
  case 4: rgb[0] = t; rgb[1] = p; rgb[2] = v; break;
  default: rgb[0] = v; rgb[1] = p; rgb[2] = q; break;
  }
  return {static_cast<unsigned char>(std::lround(255 * rgb[0])), static_cast<unsigned char>(std::lround(255 * rgb[1])),
          static_cast<unsigned char>(std::lround(255 * rgb[2]))};
}

/*!
  \ingroup PkgFlowRepRef
  Writes `flowlines` as OBJ polylines: one object `flowline_N` per flowline
  (followed by a comment with its strand and closed flag), its own copy of
  the vertices with the strand colour as OBJ vertex colour (`v x y z r g b`,
  components in [0, 1], read by MeshLab and Blender), and one `l` element;
  a closed flowline repeats its first vertex at the end of the `l` element.
  \returns `os.good()` after writing.
*/
template <class PolygonMesh, class VertexPointMap>
bool write_flowlines_obj(std::ostream& os, const PolygonMesh& pm, const std::vector<Flowline<PolygonMesh>>& flowlines,
                         VertexPointMap vpm)
{
  (void)pm;
  os.precision(17);
  os << "# FlowRep flowlines: " << flowlines.size() << " curves, coloured by strand\n";
  std::size_t base = 1;
  for(std::size_t i = 0; i < flowlines.size(); ++i) {
    const auto& f = flowlines[i];
    const auto c = strand_colour(f.strand);
    os << "o flowline_" << i << "\n# strand ";
    if(f.strand == std::size_t(-1))
      os << "none";
    else
      os << f.strand;
    os << " closed " << (f.closed ? 1 : 0) << "\n";
    for(auto v : f.vertices) {
      const auto& p = get(vpm, v);
      os << "v " << CGAL::to_double(p.x()) << ' ' << CGAL::to_double(p.y()) << ' ' << CGAL::to_double(p.z()) << ' '
         << c[0] / 255.0 << ' ' << c[1] / 255.0 << ' ' << c[2] / 255.0 << '\n';
    }
    os << 'l';
    for(std::size_t k = 0; k < f.vertices.size(); ++k)
      os << ' ' << base + k;
    if(f.closed && !f.vertices.empty())
      os << ' ' << base;
    os << '\n';
    base += f.vertices.size();
  }
  return os.good();
}

/// \ingroup PkgFlowRepRef
/// `write_flowlines_obj()` with the mesh's internal vertex point map.
template <class PolygonMesh>
bool write_flowlines_obj(std::ostream& os, const PolygonMesh& pm, const std::vector<Flowline<PolygonMesh>>& flowlines)
{
  return write_flowlines_obj(os, pm, flowlines, get(CGAL::vertex_point, pm));
}

/*!
  \ingroup PkgFlowRepRef
  Writes `flowlines` as an ASCII PLY file with a `vertex` element (x, y, z,
  red, green, blue) and an `edge` element (vertex1, vertex2, red, green,
  blue): every flowline has its own vertex copies in its strand colour.
  \returns `os.good()` after writing.
*/
template <class PolygonMesh, class VertexPointMap>
bool write_flowlines_ply(std::ostream& os, const PolygonMesh& pm, const std::vector<Flowline<PolygonMesh>>& flowlines,
                         VertexPointMap vpm)
{
  (void)pm;
  std::size_t nv = 0, ne = 0;
  for(const auto& f : flowlines) {
    nv += f.vertices.size();
    ne += f.number_of_edges();
  }
  os.precision(17);
  os << "ply\nformat ascii 1.0\ncomment FlowRep flowlines coloured by strand\n"
     << "element vertex " << nv << "\nproperty double x\nproperty double y\nproperty double z\n"
     << "property uchar red\nproperty uchar green\nproperty uchar blue\n"
     << "element edge " << ne << "\nproperty int vertex1\nproperty int vertex2\n"
     << "property uchar red\nproperty uchar green\nproperty uchar blue\nend_header\n";
  for(const auto& f : flowlines) {
    const auto c = strand_colour(f.strand);
    for(auto v : f.vertices) {
      const auto& p = get(vpm, v);
      os << CGAL::to_double(p.x()) << ' ' << CGAL::to_double(p.y()) << ' ' << CGAL::to_double(p.z()) << ' '
         << int(c[0]) << ' ' << int(c[1]) << ' ' << int(c[2]) << '\n';
    }
  }
  std::size_t base = 0;
  for(const auto& f : flowlines) {
    const auto c = strand_colour(f.strand);
    const std::size_t n = f.vertices.size();
    for(std::size_t k = 0; k < f.number_of_edges(); ++k)
      os << base + k << ' ' << base + (k + 1) % n << ' ' << int(c[0]) << ' ' << int(c[1]) << ' ' << int(c[2]) << '\n';
    base += n;
  }
  return os.good();
}

/// \ingroup PkgFlowRepRef
/// `write_flowlines_ply()` with the mesh's internal vertex point map.
template <class PolygonMesh>
bool write_flowlines_ply(std::ostream& os, const PolygonMesh& pm, const std::vector<Flowline<PolygonMesh>>& flowlines)
{
  return write_flowlines_ply(os, pm, flowlines, get(CGAL::vertex_point, pm));
}

/*!
  \ingroup PkgFlowRepRef
  Writes `flowlines` to `filename`, as OBJ or PLY according to its extension
  (`.obj` / `.ply`, case-insensitive).
  \returns `false` if the extension is neither or the file cannot be written.
*/
template <class PolygonMesh>
bool write_flowlines(const std::string& filename, const PolygonMesh& pm,
                     const std::vector<Flowline<PolygonMesh>>& flowlines)
{
  const std::size_t dot = filename.find_last_of('.');
  if(dot == std::string::npos)
    return false;
  std::string ext = filename.substr(dot + 1);
  for(char& ch : ext)
    ch = char(std::tolower(static_cast<unsigned char>(ch)));
  if(ext != "obj" && ext != "ply")
    return false;
  std::ofstream os(filename);
  if(!os)
    return false;
  return ext == "obj" ? write_flowlines_obj(os, pm, flowlines) : write_flowlines_ply(os, pm, flowlines);
}

} // namespace FlowRep
} // namespace CGAL

#endif // CGAL_FLOWREP_IO_WRITE_FLOWLINES_H
