#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# Makes the tool-made meshes of data/real/ from the generated shapes of data/, with real
# tools: Blender's QuadriFlow, Blender's decimation and voxel remesher, and CGAL's
# isotropic remeshing. Run ONCE by hand; its output is committed. Never run by the tests
# or CI (they do not need Blender). From the repository root:
#
#   apt-get install -y blender               # Debian's blender (3.4.1 made the committed files)
#   cmake --build build --target corpus_tool # CGAL triangulate / isotropic remeshing
#   bash data/real/make_corpus.sh [build]    # build directory, default build
#
# Each command below is the exact command that made the file it names.
set -euo pipefail
root=$(cd "$(dirname "$0")/../.." && pwd)
build=${1:-$root/build}
tool="$build/test/corpus/corpus_tool"
out="$root/data/real"
tools="$out/tools"
cd "$root"
blend() { blender -b --factory-startup --python "$@" > /dev/null 2>&1; }

shapes="torus spheroid vase rounded_box capped_cylinder beveled_crease cylinder_band hyperboloid_band"
# Voxel sizes: about 5000 faces for each closed shape (sqrt(area / 5000)).
declare -A voxel=([torus]=0.056 [spheroid]=0.046 [rounded_box]=0.062 [capped_cylinder]=0.061 [beveled_crease]=0.060)

for s in $shapes; do
  in="data/$s.obj"
  faces=$(grep -c '^f ' "$in")
  # (a) QuadriFlow quads, about as many faces as the input.
  [ -f "$out/${s}_quadriflow.obj" ] || blend "$tools/quadriflow_remesh.py" -- "$in" "$out/${s}_quadriflow.obj" "$faces"
  # (b) Blender-decimated triangles, half the faces.
  [ -f "$out/${s}_decimated.obj" ] || blend "$tools/blender_remesh.py" -- "$in" "$out/${s}_decimated.obj" decimate 0.5
  # (c) Blender voxel quads, closed shapes only.
  if [ -n "${voxel[$s]:-}" ] && [ ! -f "$out/${s}_voxel.obj" ]; then
    blend "$tools/blender_remesh.py" -- "$in" "$out/${s}_voxel.obj" voxel "${voxel[$s]}"
  fi
  # (d) CGAL isotropic remeshing of the triangulated shape, target = its mean edge length,
  #     sharp edges (detect_sharp_edges, 60 degrees) protected.
  [ -f "$out/${s}_isotropic.obj" ] || "$tool" isotropic "$in" "$out/${s}_isotropic.obj"
done
