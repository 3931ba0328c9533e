// SPDX-License-Identifier: GPL-3.0-or-later
// Copyright (c) 2026 The FlowRep developers.
#ifndef CGAL_FLOWREP_IO_WRITE_TRIM_CURVES_OBJ_H
#define CGAL_FLOWREP_IO_WRITE_TRIM_CURVES_OBJ_H

/// \file write_trim_curves_obj.h
/// \ingroup PkgFlowRepRef
/// Debug output of trim curves as OBJ polylines (`flowrep --dump-trims`).

#include <CGAL/FlowRep/detect_trim_curves.h>

#include <CGAL/Named_function_parameters.h>
#include <CGAL/boost/graph/named_params_helper.h>

#include <cstddef>
#include <fstream>
#include <ostream>
#include <string>
#include <vector>

namespace CGAL {
namespace FlowRep {

/// \ingroup PkgFlowRepRef
/// The name of a trim source as written by `write_trim_curves_obj()` ("boundary", "crease", "ridge").
inline const char* trim_source_name(Trim_source s)
{
  switch(s) {
  case Trim_source::BOUNDARY: return "boundary";
  case Trim_source::CREASE: return "crease";
  case Trim_source::RIDGE: return "ridge";
  }
  return "unknown";
}

/*!
  \ingroup PkgFlowRepRef
  Writes `curves` to `os` as OBJ polylines: one object `trim_N` per curve (N is
  the curve's position in `curves`), preceded by a comment line
  `# trim_N <source> <open|closed> <edges> edges`, with its own `v` lines and
  one `l` line; a closed curve's `l` line repeats its first vertex at the end.
  Coordinates are written with 17 significant digits.

  \cgalNamedParamsBegin
    \cgalParamNBegin{vertex_point_map}
      \cgalParamDescription{a property map associating points to the vertices of `pm`}
      \cgalParamDefault{`boost::get(CGAL::vertex_point, pm)`}
    \cgalParamNEnd
  \cgalNamedParamsEnd
  \return `true` if the stream is still good afterwards.
*/
template <class PolygonMesh, class NamedParameters = parameters::Default_named_parameters>
bool write_trim_curves_obj(std::ostream& os, const PolygonMesh& pm, const std::vector<Trim_curve<PolygonMesh>>& curves,
                           const NamedParameters& np = parameters::default_values())
{
  using parameters::choose_parameter;
  using parameters::get_parameter;
  const auto vpm = choose_parameter(get_parameter(np, internal_np::vertex_point), get_const_property_map(vertex_point, pm));
  const auto old_precision = os.precision(17);
  os << "# FlowRep trim curves: " << curves.size() << " curves\n";
  std::size_t base = 1; // OBJ indices are 1-based and global
  for(std::size_t i = 0; i < curves.size(); ++i) {
    const Trim_curve<PolygonMesh>& c = curves[i];
    os << "# trim_" << i << ' ' << trim_source_name(c.source) << ' ' << (c.closed ? "closed" : "open") << ' '
       << c.halfedges.size() << " edges\n";
    os << "o trim_" << i << '\n';
    for(auto v : c.vertices) {
      const auto& p = get(vpm, v);
      os << "v " << CGAL::to_double(p.x()) << ' ' << CGAL::to_double(p.y()) << ' ' << CGAL::to_double(p.z()) << '\n';
    }
    os << 'l';
    for(std::size_t k = 0; k < c.vertices.size(); ++k)
      os << ' ' << base + k;
    if(c.closed)
      os << ' ' << base;
    os << '\n';
    base += c.vertices.size();
  }
  os.precision(old_precision);
  return bool(os);
}

/// \ingroup PkgFlowRepRef
/// Same as above, to the file `filename`; returns `false` if it cannot be written.
template <class PolygonMesh, class NamedParameters = parameters::Default_named_parameters>
bool write_trim_curves_obj(const std::string& filename, const PolygonMesh& pm,
                           const std::vector<Trim_curve<PolygonMesh>>& curves,
                           const NamedParameters& np = parameters::default_values())
{
  std::ofstream os(filename);
  return os && write_trim_curves_obj(os, pm, curves, np) && bool(os.flush());
}

} // namespace FlowRep
} // namespace CGAL

#endif // CGAL_FLOWREP_IO_WRITE_TRIM_CURVES_OBJ_H
