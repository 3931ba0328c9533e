#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-3.0-or-later
# Copyright (c) 2026 The FlowRep developers.
"""Four times the faces of a non-aligned generated torus: every triangle split
into four at its edge midpoints, every vertex then projected onto the analytic
torus (major radius 1, minor radius 0.4, axis z: `make_shape("torus")`). The
remesher's benchmark makes its 1M-face input so (doc/benchmarks.md, "Speed and
memory"), since `make_shape()` stops at the resolution scale 8 (about 580K faces):

  build/tools/remesh shape:torus@5.25 first.obj in=input250k.obj measure=0
  python3 test/benchmark/subdivide_torus.py input250k.obj input1m.obj
"""

import math
import sys


def main(src, dst, major=1.0, minor=0.4):
    points, faces = [], []
    for line in open(src):
        if line.startswith("v "):
            points.append(tuple(map(float, line.split()[1:4])))
        elif line.startswith("f "):
            faces.append([int(t.split("/")[0]) - 1 for t in line.split()[1:]])
    middle = {}

    def midpoint(a, b):
        key = (min(a, b), max(a, b))
        if key not in middle:
            pa, pb = points[a], points[b]
            points.append(tuple((x + y) / 2 for x, y in zip(pa, pb)))
            middle[key] = len(points) - 1
        return middle[key]

    split = []
    for f in faces:
        if len(f) != 3:
            sys.exit("subdivide_torus.py: the input must be triangles")
        a, b, c = f
        ab, bc, ca = midpoint(a, b), midpoint(b, c), midpoint(c, a)
        split += [(a, ab, ca), (ab, b, bc), (ca, bc, c), (ab, bc, ca)]
    with open(dst, "w") as out:
        for x, y, z in points:
            rho = math.hypot(x, y)
            cx, cy = major * x / rho, major * y / rho  # the tube's centre line below (x, y, z)
            dx, dy, dz = x - cx, y - cy, z
            d = math.sqrt(dx * dx + dy * dy + dz * dz)
            out.write("v %.17g %.17g %.17g\n" % (cx + minor * dx / d, cy + minor * dy / d, minor * dz / d))
        for a, b, c in split:
            out.write("f %d %d %d\n" % (a + 1, b + 1, c + 1))
    print(len(points), "vertices", len(split), "faces")


if __name__ == "__main__":
    if len(sys.argv) != 3:
        sys.exit("usage: subdivide_torus.py input.obj output.obj")
    main(sys.argv[1], sys.argv[2])
