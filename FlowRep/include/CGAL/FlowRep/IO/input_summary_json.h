// SPDX-License-Identifier: GPL-3.0-or-later
// Copyright (c) 2026 The FlowRep developers.
#ifndef CGAL_FLOWREP_IO_INPUT_SUMMARY_JSON_H
#define CGAL_FLOWREP_IO_INPUT_SUMMARY_JSON_H

/// \file input_summary_json.h
/// \ingroup PkgFlowRepRef
/// The `input` object of `network.json` (doc/json_schema.md). Needs nlohmann/json
/// (Debian: nlohmann-json3-dev; CMake target `nlohmann_json::nlohmann_json`).

#include <CGAL/FlowRep/IO/mesh_summary.h>
#include <CGAL/FlowRep/IO/Mesh_read_result.h>

#include <nlohmann/json.hpp>

#include <string>

namespace CGAL {
namespace FlowRep {

/// \ingroup PkgFlowRepRef
/// The `input` object of `network.json`: `path`, `format`, `vertices`, `edges`, `faces`,
/// `faces_by_degree` (degree as a string key -> count), `boundary_loops`, `boundary_edges`,
/// `irregular_vertices`, `mean_edge_length`, `bbox_diagonal`, `repaired`,
/// `vertex_ids_match_file`, `warnings` (list of `{code, message}`), and, when the reader
/// repaired the mesh, `repair` (the counts of `Mesh_read_result`) and `repaired_mesh`
/// (`repaired_mesh_file`, if not empty: the file holding the mesh the vertex ids refer to).
/// Counts describe the mesh as read (after any repair).
inline nlohmann::ordered_json input_summary_json(const std::string& path, const Mesh_summary& s,
                                         const Mesh_read_result& r,
                                         const std::string& repaired_mesh_file = std::string())
{
  nlohmann::ordered_json by_degree = nlohmann::ordered_json::object();
  for(const auto& kv : s.faces_by_degree)
    by_degree[std::to_string(kv.first)] = kv.second;
  nlohmann::ordered_json warnings = nlohmann::ordered_json::array();
  for(const Mesh_read_warning& w : r.warnings)
    warnings.push_back({{"code", to_string(w.code)}, {"message", w.message}});

  nlohmann::ordered_json j = {
    {"path", path},
    {"format", r.format},
    {"vertices", s.vertices},
    {"edges", s.edges},
    {"faces", s.faces},
    {"faces_by_degree", by_degree},
    {"boundary_loops", s.boundary_loops},
    {"boundary_edges", s.boundary_edges},
    {"irregular_vertices", s.irregular_vertices},
    {"mean_edge_length", s.mean_edge_length},
    {"bbox_diagonal", s.bbox_diagonal},
    {"repaired", r.repaired},
    {"vertex_ids_match_file", r.vertex_ids_match_file},
    {"warnings", warnings}};
  if(r.repaired)
  {
    j["repair"] = {{"file_vertices", r.file_vertices},
                   {"file_faces", r.file_faces},
                   {"removed_isolated_vertices", r.removed_isolated_vertices},
                   {"merged_vertices", r.merged_vertices},
                   {"welded_vertices", r.welded_vertices},
                   {"removed_collapsed_faces", r.removed_collapsed_faces},
                   {"welded_faces", r.welded_faces},
                   {"removed_duplicate_faces", r.removed_duplicate_faces},
                   {"reversed_faces", r.reversed_faces},
                   {"non_manifold_edges", r.non_manifold_edges},
                   {"non_manifold_vertices", r.non_manifold_vertices},
                   {"split_vertices", r.split_vertices}};
    if(!repaired_mesh_file.empty())
      j["repaired_mesh"] = repaired_mesh_file;
  }
  return j;
}

} // namespace FlowRep
} // namespace CGAL

#endif // CGAL_FLOWREP_IO_INPUT_SUMMARY_JSON_H
