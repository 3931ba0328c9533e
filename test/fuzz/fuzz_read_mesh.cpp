// SPDX-License-Identifier: GPL-3.0-or-later
// Copyright (c) 2026 The FlowRep developers.
//
// libFuzzer target body for CGAL::FlowRep::read_mesh() (doc/reliability.md, "Fuzzing").
// One object file holds the heavy CGAL code; fuzz_format.cpp, compiled once per format
// with FLOWREP_FUZZ_FORMAT="obj" / "off" / "ply", names the extension the input is
// written under, giving one fuzzer per reader (fuzz_read_obj, fuzz_read_off, fuzz_read_ply).
//
// read_mesh() reads a path (format by extension), so each input is written to a scratch
// file first. Beyond "no crash, no sanitizer report, no leak", every input must satisfy:
//   - failure: a status other than OK, a non-empty message, an empty mesh;
//   - success: a valid polygon mesh with at least one face, finite coordinates, no
//     zero-length edge, finite positive mean edge length and bbox diagonal, and a
//     file_vertex_index that traces every mesh vertex to a file
//     vertex; Mesh_context and summarize_mesh (stage 0 of the pipeline) agree with it.
// A violated invariant aborts (a "crash" for libFuzzer), so the input is kept.

#include <CGAL/FlowRep/IO/mesh_summary.h>
#include <CGAL/FlowRep/IO/read_mesh.h>
#include <CGAL/FlowRep/Mesh_context.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/helpers.h>

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <string>
#include <unistd.h>

extern const char* const flowrep_fuzz_format;  // "obj", "off" or "ply" (fuzz_format.cpp)

namespace {

using Mesh = CGAL::Surface_mesh<CGAL::Epick::Point_3>;
namespace FR = CGAL::FlowRep;

std::string& scratch_path()
{
  static std::string path;
  return path;
}

void remove_scratch() { std::remove(scratch_path().c_str()); }

[[noreturn]] void violated(const char* what, const FR::Mesh_read_result& r)
{
  std::fprintf(stderr, "flowrep fuzz: invariant violated: %s (status %s, message '%s')\n", what,
               FR::to_string(r.status), r.message.c_str());
  std::abort();
}

void check(bool condition, const char* what, const FR::Mesh_read_result& r)
{
  if(!condition)
    violated(what, r);
}

} // namespace

extern "C" int LLVMFuzzerInitialize(int*, char***)
{
  // /dev/shm when there is one: no disk traffic for ~10^4 files per second.
  const char* dir = (access("/dev/shm", W_OK) == 0) ? "/dev/shm" : (std::getenv("TMPDIR") ? std::getenv("TMPDIR") : "/tmp");
  // Fixed-length name: the path is part of every message, and a message of another length
  // would take other paths through std::string and make runs with a fixed seed differ.
  char pid[16];
  std::snprintf(pid, sizeof pid, "%010ld", static_cast<long>(getpid()));
  scratch_path() = std::string(dir) + "/flowrep_fuzz_" + pid + "." + flowrep_fuzz_format;
  std::atexit(remove_scratch);
  return 0;
}

namespace {

// Reads the scratch file with `options` and checks the invariants; returns the status.
FR::Mesh_read_status read_and_check(const FR::Mesh_read_options& options)
{
  Mesh mesh;
  const FR::Mesh_read_result r = FR::read_mesh(scratch_path(), mesh, options);
  if(!r.ok())
  {
    check(!r.message.empty(), "a rejection has a message", r);
    check(num_vertices(mesh) == 0 && num_faces(mesh) == 0, "a rejected file leaves an empty mesh", r);
    return r.status;
  }
  check(r.message.empty(), "success has no error message", r);
  check(num_faces(mesh) > 0, "an accepted mesh has a face", r);
  check(CGAL::is_valid_polygon_mesh(mesh), "an accepted mesh is a valid polygon mesh", r);
  check(r.file_vertex_index.size() == num_vertices(mesh), "file_vertex_index has one entry per vertex", r);
  for(std::size_t i : r.file_vertex_index)
    check(i < r.file_vertices, "file_vertex_index names a file vertex", r);
  for(const auto& v : vertices(mesh))
  {
    const auto& p = mesh.point(v);
    check(std::isfinite(p.x()) && std::isfinite(p.y()) && std::isfinite(p.z()), "coordinates are finite", r);
  }
  for(const auto& e : edges(mesh))
  {
    const auto h = halfedge(e, mesh);
    check(mesh.point(source(h, mesh)) != mesh.point(target(h, mesh)), "no zero-length edge", r);
  }

  const FR::Mesh_context<Mesh> context(mesh);
  const FR::Mesh_summary s = FR::summarize_mesh(context);
  check(s.vertices == num_vertices(mesh) && s.faces == num_faces(mesh) && s.edges == num_edges(mesh),
        "the summary counts the mesh", r);
  std::size_t by_degree = 0;
  for(const auto& kv : s.faces_by_degree)
  {
    check(kv.first >= 3, "every face has at least 3 vertices", r);
    by_degree += kv.second;
  }
  check(by_degree == s.faces, "faces_by_degree sums to the face count", r);
  check(s.boundary_edges <= s.edges && s.irregular_vertices <= s.vertices, "summary bounds", r);
  check(std::isfinite(s.mean_edge_length) && s.mean_edge_length > 0, "the mean edge length is finite and positive", r);
  check(std::isfinite(s.bbox_diagonal) && s.bbox_diagonal > 0, "the bbox diagonal is finite and positive", r);
  return r.status;
}

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
  {
    std::ofstream out(scratch_path(), std::ios::binary | std::ios::trunc);
    out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  }
  // The default options (non-manifold, non-orientable and quad-less meshes rejected), then,
  // for the files rejected only for those reasons, the opt-ins that cut them apart and accept
  // triangles, so that the repair paths are fuzzed too.
  const FR::Mesh_read_status status = read_and_check(FR::Mesh_read_options());
  if(status == FR::Mesh_read_status::NON_MANIFOLD || status == FR::Mesh_read_status::NON_ORIENTABLE ||
     status == FR::Mesh_read_status::NO_QUADS)
  {
    FR::Mesh_read_options permissive;
    permissive.split_non_manifold = true;
    permissive.require_quads = false;
    read_and_check(permissive);
  }
  return 0;
}
