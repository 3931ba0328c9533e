#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-3.0-or-later
# Copyright (c) 2026 The FlowRep developers.
"""Draws an OBJ mesh as an SVG: flat-shaded faces with their edges, painter's
algorithm, the view of flowrep's network.svg (azimuth 45, elevation 30 degrees).
Optionally overlays curves (the `l` lines of flowrep's network.obj) on the
visible faces. Used for the pictures of doc/manual.md ("Remeshing, in
pictures"); convert with `rsvg-convert -w 400 x.svg -o x.png`.

usage: render_mesh.py MESH.obj OUT.svg [--curves network.obj] [--az 45] [--el 30]
"""
import argparse
import math


def load_obj(path):
    V, F, L = [], [], []
    with open(path) as f:
        for line in f:
            s = line.split()
            if not s:
                continue
            if s[0] == "v":
                V.append(tuple(map(float, s[1:4])))
            elif s[0] == "f":
                F.append([int(t.split("/")[0]) - 1 for t in s[1:]])
            elif s[0] == "l":
                L.append([int(t) - 1 for t in s[1:]])
    return V, F, L


def newell(V, f):
    """The area vector of face f (Newell)."""
    n = [0.0, 0.0, 0.0]
    for k in range(len(f)):
        p, q = V[f[k]], V[f[(k + 1) % len(f)]]
        n[0] += (p[1] - q[1]) * (p[2] + q[2])
        n[1] += (p[2] - q[2]) * (p[0] + q[0])
        n[2] += (p[0] - q[0]) * (p[1] + q[1])
    return n


def mean_edge(V, F):
    t, c = 0.0, 0
    for f in F:
        for k in range(len(f)):
            t += math.dist(V[f[k]], V[f[(k + 1) % len(f)]])
            c += 1
    return t / max(c, 1)


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("mesh")
    ap.add_argument("out")
    ap.add_argument("--curves")
    ap.add_argument("--az", type=float, default=45)
    ap.add_argument("--el", type=float, default=30)
    ap.add_argument("--size", type=float, default=800)
    a = ap.parse_args()
    V, F, _ = load_obj(a.mesh)
    az, el = math.radians(a.az), math.radians(a.el)
    # camera frame: eye direction d (towards the viewer), right r, up u (z up)
    d = (math.cos(el) * math.cos(az), math.cos(el) * math.sin(az), math.sin(el))
    r = (-math.sin(az), math.cos(az), 0.0)
    u = (d[1] * r[2] - d[2] * r[1], d[2] * r[0] - d[0] * r[2], d[0] * r[1] - d[1] * r[0])
    dot = lambda p, q: p[0] * q[0] + p[1] * q[1] + p[2] * q[2]
    P = [(dot(p, r), -dot(p, u), dot(p, d)) for p in V]
    xs, ys = [p[0] for p in P], [p[1] for p in P]
    m = 16
    s = (a.size - 2 * m) / max(max(xs) - min(xs), max(ys) - min(ys))
    ox, oy = min(xs), min(ys)
    X = lambda p: ((p[0] - ox) * s + m, (p[1] - oy) * s + m)
    w = (max(xs) - ox) * s + 2 * m
    h = (max(ys) - oy) * s + 2 * m
    faces = []
    for f in F:
        n = newell(V, f)
        nn = math.sqrt(dot(n, n)) or 1.0
        n = [x / nn for x in n]
        facing = dot(n, d)
        if facing <= 0:
            continue  # back face
        depth = sum(P[i][2] for i in f) / len(f)
        g = int(110 + 130 * facing)  # headlight shading
        if len(f) == 4:  # quads grey-blue, triangles red, other polygons violet
            colour = "#%02x%02x%02x" % (g - 30, g - 10, g)
        elif len(f) == 3:
            colour = "#%02x%02x%02x" % (g, int(0.55 * g), int(0.5 * g))
        else:
            colour = "#%02x%02x%02x" % (int(0.7 * g), int(0.55 * g), g)
        faces.append((depth, f, colour))
    faces.sort(key=lambda t: t[0])
    out = ['<svg xmlns="http://www.w3.org/2000/svg" width="%.0f" height="%.0f" viewBox="0 0 %.0f %.0f">' % (w, h, w, h),
           '<rect width="100%" height="100%" fill="white"/>']
    for _, f, colour in faces:
        pts = " ".join("%.1f,%.1f" % X(P[i]) for i in f)
        out.append('<polygon points="%s" fill="%s" stroke="#303030" stroke-width="0.4" stroke-linejoin="round"/>' % (pts, colour))
    if a.curves:
        # a curve segment is drawn when the mesh vertex nearest to its midpoint faces the
        # viewer (back faces hide it; enough for the pictures, not a hidden-line removal)
        VN = [[0.0, 0.0, 0.0] for _ in V]
        for f in F:
            n = newell(V, f)
            for i in f:
                for k in range(3):
                    VN[i][k] += n[k]
        cell = 2.0 * mean_edge(V, F)
        grid = {}
        for i, p in enumerate(V):
            grid.setdefault(tuple(int(math.floor(c / cell)) for c in p), []).append(i)

        def nearest(q):
            key = tuple(int(math.floor(c / cell)) for c in q)
            best, bi = float("inf"), None
            for dx in (-1, 0, 1):
                for dy in (-1, 0, 1):
                    for dz in (-1, 0, 1):
                        for i in grid.get((key[0] + dx, key[1] + dy, key[2] + dz), ()):
                            e = sum((V[i][k] - q[k]) ** 2 for k in range(3))
                            if e < best:
                                best, bi = e, i
            return bi

        CV, _, CL = load_obj(a.curves)
        for line in CL:
            for k in range(len(line) - 1):
                p, q = CV[line[k]], CV[line[k + 1]]
                i = nearest(tuple((p[j] + q[j]) / 2 for j in range(3)))
                if i is None or dot(VN[i], d) <= 0:
                    continue
                pa = X((dot(p, r), -dot(p, u)))
                pb = X((dot(q, r), -dot(q, u)))
                out.append('<line x1="%.1f" y1="%.1f" x2="%.1f" y2="%.1f" stroke="#1f4e9c" stroke-width="2.2" '
                           'stroke-linecap="round"/>' % (pa + pb))
    out.append("</svg>")
    with open(a.out, "w") as f:
        f.write("\n".join(out) + "\n")


if __name__ == "__main__":
    main()
