#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-3.0-or-later
"""Runs flowrep on every mesh of the real-mesh corpus (data/real/) and judges each
network.json on its own, without trusting the numbers flowrep reports.

From the curves' vertex ids it rebuilds the network: every curve must be a path of
mesh edges, every boundary edge must lie on a curve, and the regions (faces connected
across edges off the network) must be the regions network.json lists. It then counts
trims, curves, regions, regions with d_c >= d_max (d_c as reported per region),
fragments (open flowlines of fewer than 5 edges that network.json does not mark
"required_fragment", and open trims of fewer than 5 edges that do not link two junctions), dangling flowline ends (an end of an open flowline
on no other curve), valence-2 joints (a curve end where exactly two network edges
meet), spiral flowlines (one with two edges on opposite sides of a mesh quad: it winds
around beside itself, which §6.2.2 splits into single turns) and the time.

Invariance (doc/evaluation.md, "Invariance"): a non-aligned version of a generated
shape (data/real/<shape>_{isotropic,decimated,quadriflow,voxel}.obj) must give the network
of the aligned mesh it was made from (data/<shape>.obj; spot_quadriflow: spot_quadrangulated,
oloid_quadriflow: oloid4096_quad), run by the same flowrep: the same trims (as many, and
their total length within 10 % of the reference's, in units of the bounding box diagonal: a
count can match by accident), a curve count within +-1 of the reference's (+-15 % above 8
curves), and every region below d_max.

The expectations per mesh are the table CORPUS below (see doc/manual.md, "Real
meshes"). Each one is marked holding (met by today's pipeline) or pending (not yet):
  --expectations holding   checks the consistency and the holding expectations (ctest `corpus`)
  --expectations all       checks all of them (ctest `corpus_expectations_pending`, disabled
                           until the pipeline meets them: then move them to holding)
  --expectations none      only the consistency checks
Exit 0 when every checked expectation holds, 1 otherwise, 2 on bad usage.

  check_corpus.py --flowrep build/tools/flowrep [--vsa build/test/corpus/corpus_tool]
                  [--markdown FILE] [--only NAME ...] [--work DIR]

--vsa adds the time of CGAL VSA with 50 proxies on the same mesh, measured right after
flowrep in the same run (the doc/evaluation.md table "Real-mesh corpus").
"""
import argparse
import json
import math
import os
import shutil
import subprocess
import sys
import tempfile
import time
from collections import defaultdict

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
REAL = os.path.join(ROOT, "data", "real")

CRANE = "K. Crane (CC0)"
QF_CRANE = "QuadriFlow (Blender 3.4.1) of Crane's mesh"
QF = "QuadriFlow (Blender 3.4.1)"
DEC = "Blender 3.4.1 decimate 0.5"
VOX = "Blender 3.4.1 voxel remesh"
ISO = "CGAL isotropic_remeshing"

# Expected trims of the generated shapes (data/<shape>.obj): boundary loops are trims too.
SHAPE_TRIMS = {"torus": 0, "spheroid": 0, "vase": 2, "rounded_box": 0, "capped_cylinder": 2,
               "beveled_crease": 2, "cylinder_band": 2, "hyperboloid_band": 2}
CLOSED_SHAPES = ["torus", "spheroid", "rounded_box", "capped_cylinder", "beveled_crease"]


# The expectations that today's pipeline does not meet yet, per mesh. The ctest `corpus`
# checks every other one; `corpus_expectations_pending` (disabled) checks these too. When a
# fix makes one hold, delete it here.
PENDING = {
    # Its 5 trims are gone (doc/design_decisions.md, "Isolated kinks are not trims"), and with
    # them the head region of 1531 faces at 166 degrees that no flowline crossed; since its
    # kinks are no remesh creases either ("Remesh creases are the trim detector's"), 89 curves
    # for the reference's 55 (102 before); its valence-2 joint slides to a crossing ("Spiral
    # splits slide to a crossing"). With the flat one-ring release ("No curvature pull where the
    # one-ring is flat") 82 curves, 360 regions, but the horn-tip regions grow: 47 and 73 faces
    # at 95 and 97 degrees, and 6 faces at 86 at the tail's tip. Before the release: 3 regions
    # of 3-10 faces at 22-73 degrees at the tips of the horns. The remesh's edges are uniform (0.033 at the tips, 0.036 overall), Crane's
    # adaptive (0.023 at the tips, 0.043 overall): each tip is a cap of about ten faces where
    # its valence-3 vertices (five, and three pentagons) sit side by side; a reliable flowline
    # does not pass a valence-3 vertex (a join turns by at most 45 degrees, §6.2.2) and none
    # crosses the cap, so its d_c is the planarity fallback (§5.1). A uniform remesh at edge
    # 0.02 (14289 faces) leaves one (3 faces at 22 degrees, at a tip) and gives 113 curves.
    # The curves: the remesh's 582 irregular vertices (254 triangle-pentagon dislocations) cut
    # the grid lines, 900 of the 966 open ends of its 504 reliable flowlines (21 closed) are
    # at irregular vertices, for 196 of 248 of Crane's 193 (69 closed); the network has 76
    # open curves (25) and 13 closed ones (30). Pulling less toward the curvature (strength 0:
    # 220 irregular vertices, alignment 15.8 degrees for 8.3) gives 84 curves, 4 regions above.
    # With the crease bands (Trim_curve_options::crease_bands;
    # doc/design_decisions.md, "Creases split over two edge rows"): the same 89 curves and 0
    # trims, since the isolated-kink rule counts a chain's runs of band and non-band edges of 3
    # or more (109 curves and 7 valence-2 joints when the bands prolonged two kinks).
    # Not the spacing (doc/design_decisions.md, "The spot's horn tips: remesh-side fixes tried,
    # not kept"): 30 remesh variants (uniform h 0.025-0.042, a finer working mesh, a spacing
    # adapted to the curvature, the failing caps refined, triangle-pentagon pairs merged) leave
    # 1-11 regions >= d_max with 78-120 curves, the count moving like noise; 148 of their 150
    # regions >= d_max contain a valence-3 vertex (176 of the default network's 360 regions do).
    # Met since a network that leaves a region >= d_max is computed again with the reliable joins
    # widened to 90 degrees (doc/design_decisions.md, "Reliable joins through valence-3 vertices, a
    # last resort"): 80 curves, 572 regions, 0 >= d_max (max d_c 19.9); the curves stay pending.
    "spot_quadriflow": {"curves_vs_reference"},
    # Not a property of the surface: every vertex of the reference (oloid4096_quad) lies on one of
    # its two circles, so its d_c sees nothing inside the ruled sheets; the same surface with its
    # rulings cut into 8 gives 13 curves, and the remesh's trims-only region goes to the planarity
    # fallback (76 % of its interior on no trim-to-trim run; doc/design_decisions.md, "The run's
    # side of a slit"). 9 curves since the remesher splits its crease edges within the lattice
    # spacing ("Crease edges within the lattice spacing"; 15 before), 12 before that with the
    # 40-degree dihedral creases, 7 with none (tools/remesh crease=180; but then the remesh rounds
    # the arcs off: 0.94 % of the diagonal away, for 0.11 %). The remesh's trims run the whole
    # arcs (4.19 and 4.04 for 4.19; the reference's 3.85, 3.81): every ruling goes from trim to
    # trim, but the runs across the rulings do not follow the arc between their end normals, so
    # §5.1 needs flowlines on the exact surface too (doc/design_decisions.md, "One-sided
    # curvature beside remesh creases: tried, not kept"; one-sided fits: 17 curves, an arc cut by 0.93 %).
    # With the flat one-ring release 11 curves; 9 again since Eq. 5.1's end normals at a crease are taken one row in
    # ("End normals at a crease, one row in").
    "oloid_quadriflow": {"curves_vs_reference"},
    # The reference's (data/vase.obj) trims are its rim and its shoulder crease, two loops; here the
    # rim loop (46 edges) and 17 of the shoulder's 46: QuadriFlow cuts the 60-degree shoulder crease
    # through its faces along about 70 of its 360 degrees of azimuth, splitting the turn between two
    # parallel edge rows of 20-37 degrees each, and elsewhere its edges turn by 40-60 degrees. No
    # crease angle closes the loop (35: 39 edges, 30: pieces of 13 and 42 on both rows); its crest
    # lines fail the flank test of soft creases (the generated vase's shoulder has a flank contrast of
    # 1.5 against 10, doc/design_decisions.md, "Soft creases need flat flanks"); without that test
    # (which brings spot's 3 crests back) and at strength 0.5 they add a piece of 28 edges beside
    # the crease's 17, still no loop; 12 curves for 8 around the piece.
    # With the crease bands (doc/design_decisions.md, "Creases split over two edge rows") the
    # shoulder is one closed loop of 60 edges, joined through the rungs where the kept row of the
    # band switches: trim length 2.68 for 2.63 (1.46 without the bands), 10 curves for 8 (12).
    # The 2 extra curves are the mesh's singularities breaking the parallels: the reference has 2
    # trims, 4 closed parallels (wall z = 0.5, cone z = 1.37, neck z = 1.77, bottom rim z = 0) and 2
    # meridian flowlines that run top - bottom - top; here the neck parallel (z = 1.84) is the only
    # closed one; the 4 valence-3 vertices of QuadriFlow's bottom disc (z < 0.05) leave only two open
    # arcs of the bottom fillet's parallels (44 and 41 vertices, 268 and 264 degrees of azimuth,
    # ending as T's on other flowlines), and beside the valence-3 and valence-5 vertices on the cone
    # and the neck fillet (z 1.23 and 1.49, azimuth 68 and 51 degrees) the flowlines from the top rim
    # to the shoulder trim wind around the axis (515 and 168 degrees: spirals, 131 and 72 vertices)
    # where the reference has its cone parallel, with a third top - bottom - top meridian:
    # 3 closed parallels become 2 arcs, 2 spirals and 1 meridian (network.svg, baseline a9e3447).
    "vase_quadriflow": {"curves_vs_reference"},
    # This held before the curvature pull came from smoothed tensors (doc/design_decisions.md,
    # "Curvature pull from smoothed curvature tensors"), which made four others hold: the remesh
    # of the isotropic rounded box now gives 8 curves for 6 (its z-lines are helices; closing
    # their turns across the seam, "Spiral turns closed across their seam", took it from 9).
    # The box: not a property of the surface but of the remesh's dislocations, which move with
    # any setting: over seven remeshes with one sweep count changed by one (tools/remesh
    # orientation/position 9 or 11, relax 1 or 3, or none) its curves were 8 23 10 9 8 10 6;
    # releasing the pull of every flat one-ring gave 7 6 7 7 6 6 6 but cost the decimated box
    # its invariance (10 curves) ("No curvature pull where the one-ring is flat"); the release as
    # it is, gated to curvatures the lattice cannot follow, releases no vertex of the boxes: 8.
    "rounded_box_isotropic": {"curves_vs_reference"},
    # The bevels' 45-degree lines run through these meshes' faces (stair-stepped, rounded over
    # a row): still sharp at their resolution, so the reference's trims stay the expectation
    # (doc/design_decisions.md, "Creases through faces of the beveled crease's resamplings").
    # The voxel mesh: 0 trims. Its two rows across the apex turn by 43 degrees (below the crease
    # angle) and along the rims the strips have flank contrasts of 2-9 (its stair-steps turn
    # the flanks by 5-10 degrees per row), below 10: the band candidates fail the sharpness
    # test, and the 64 edges that the strips restore go again as curved bands (flank test).
    # Its remesh: 4 curves (6 before the flat one-ring release and the direct-parallel spiral split).
    "beveled_crease_voxel": {"trims", "trims_vs_reference", "trim_length_vs_reference", "curves_vs_reference"},
}


def corpus():
    """The corpus: file, made by, aligned, reference, and the expectations (key, op, value,
    pending). Every mesh: its trims (SHAPE_TRIMS for the generated shapes), no fragments and
    no valence-2 joint (two curve ends meeting with nothing else there); the curvature-aligned
    ones also no region with d_c >= d_max and no dangling flowline end. A non-aligned version
    of an aligned mesh (its `reference`, a path from the repository root) also the invariance
    expectations: every region below d_max, the reference's trims and curves ("ref" values,
    filled in from the reference's network by resolve_references())."""
    rows = []

    def add(name, made_by, aligned, trims, reference=None):
        pending = PENDING.get(name, set())
        exp = [("trims", "==", trims), ("fragments", "==", 0), ("valence2_joints", "==", 0),
               ("spiral_flowlines", "==", 0)]
        if aligned:
            exp += [("regions_above_dmax", "==", 0), ("dangling_flowline_ends", "==", 0)]
        if reference:
            exp += [("regions_above_dmax", "==", 0), ("trims", "==", "ref"), ("trim_length", "~10%", "ref"),
                    ("curves", "~", "ref")]
        rows.append({"name": name, "file": name + ".obj", "made_by": made_by, "aligned": aligned,
                     "reference": reference,
                     "expect": [(k, op, v, (k + "_vs_reference" if v == "ref" else k) in pending)
                                for k, op, v in exp]})

    add("spot_quadrangulated", CRANE, True, 0)
    add("oloid1024_quad", CRANE, True, 2)
    add("oloid4096_quad", CRANE, True, 2)
    add("spot_quadriflow", QF_CRANE, False, 0, "data/real/spot_quadrangulated.obj")
    add("oloid_quadriflow", QF_CRANE, False, 2, "data/real/oloid4096_quad.obj")
    for shape, trims in SHAPE_TRIMS.items():
        ref = "data/%s.obj" % shape
        add(shape + "_quadriflow", QF, False, trims, ref)
        add(shape + "_decimated", DEC, False, trims, ref)
        if shape in CLOSED_SHAPES:
            add(shape + "_voxel", VOX, False, trims, ref)
        add(shape + "_isotropic", ISO, False, trims, ref)
    return rows


def curve_tolerance(reference_curves):
    """The invariance target's curve tolerance: +-1 up to 8 curves, +-15 % above."""
    return 1 if reference_curves <= 8 else max(1, int(0.15 * reference_curves))


def resolve_references(rows, flowrep, work):
    """Runs flowrep on every reference mesh once and replaces the "ref" targets of the rows
    by its trims and curves. Returns the failures (a reference that does not run)."""
    failures, networks = [], {}
    for r in rows:
        ref = r.get("reference")
        if not ref:
            continue
        if ref not in networks:
            out = os.path.join(work, "reference_" + os.path.splitext(os.path.basename(ref))[0])
            rc, _, err = run_flowrep(flowrep, os.path.join(ROOT, ref), out)
            if rc != 0:
                failures.append("%s: reference flowrep exit %d: %s" % (ref, rc, err[-500:]))
                networks[ref] = None
            else:
                networks[ref] = judge(os.path.join(ROOT, ref), os.path.join(out, "network.json"))[0]
        m = networks[ref]
        r["reference_measured"] = m
        r["expect"] = [(k, op, (m[k] if m else None) if v == "ref" else v, pending)
                       for k, op, v, pending in r["expect"]]
    return failures


# ------------------------------------------------------------------ mesh and network

def load_mesh(path):
    """Vertices and faces (0-based) of an OBJ or OFF file."""
    V, F = [], []
    if path.lower().endswith(".off"):
        with open(path) as f:
            toks = [t for line in f for t in line.split("#")[0].split()]
        nv, nf = int(toks[1]), int(toks[2])
        p = 4
        for _ in range(nv):
            V.append(tuple(map(float, toks[p:p + 3])))
            p += 3
        for _ in range(nf):
            k = int(toks[p])
            F.append(tuple(int(t) for t in toks[p + 1:p + 1 + k]))
            p += 1 + k
        return V, F
    with open(path) as f:
        for line in f:
            s = line.split()
            if not s:
                continue
            if s[0] == "v":
                V.append(tuple(map(float, s[1:4])))
            elif s[0] == "f":
                F.append(tuple(int(t.split("/")[0]) - 1 for t in s[1:]))
    return V, F


class DSU:
    def __init__(self, n):
        self.p = list(range(n))

    def find(self, x):
        while self.p[x] != x:
            self.p[x] = self.p[self.p[x]]
            x = self.p[x]
        return x

    def union(self, a, b):
        a, b = self.find(a), self.find(b)
        if a != b:
            self.p[max(a, b)] = min(a, b)


def judge(mesh_path, net_path):
    """The measured numbers of one network.json, and the consistency problems found."""
    J = json.load(open(net_path))
    inp = J.get("input") or {}
    out_dir = os.path.dirname(os.path.abspath(net_path))
    ids = "vertices"
    for key in ("remeshed_mesh", "repaired_mesh"):  # the mesh the curves index, when not the file
        if inp.get(key):
            mesh_path = os.path.join(out_dir, inp[key])
            if key == "repaired_mesh":
                ids = "mesh_vertices"
            break
    V, F = load_mesh(mesh_path)
    edge_faces = defaultdict(list)
    for fi, f in enumerate(F):
        for k in range(len(f)):
            a, b = f[k], f[(k + 1) % len(f)]
            edge_faces[(min(a, b), max(a, b))].append(fi)
    problems = []
    curves = J.get("curves", [])
    net_edges = set()
    ends = defaultdict(int)  # vertex -> number of open-curve ends there
    for c in curves:
        vs = c.get(ids) or c["vertices"]
        if len(vs) < 2:
            problems.append("curve %s has fewer than 2 vertices" % c.get("id"))
            continue
        pairs = list(zip(vs, vs[1:])) + ([(vs[-1], vs[0])] if c.get("closed") else [])
        for a, b in pairs:
            e = (min(a, b), max(a, b))
            if e not in edge_faces:
                problems.append("curve %s uses %s, not a mesh edge" % (c.get("id"), e))
                break
            net_edges.add(e)
        if not c.get("closed"):
            ends[vs[0]] += 1
            ends[vs[-1]] += 1
    boundary = [e for e, fs in edge_faces.items() if len(fs) == 1]
    missing = sum(1 for e in boundary if e not in net_edges)
    if missing:
        problems.append("%d boundary edges are on no curve" % missing)
    dsu = DSU(len(F))
    for e, fs in edge_faces.items():
        if e not in net_edges and len(fs) == 2:
            dsu.union(fs[0], fs[1])
    regions = len({dsu.find(i) for i in range(len(F))})
    reported = J.get("regions", [])
    if len(reported) != regions:
        problems.append("regions: %d recomputed from the curves, %d reported" % (regions, len(reported)))
    degree = defaultdict(int)
    for a, b in net_edges:
        degree[a] += 1
        degree[b] += 1

    def is_fragment(c):
        vs = c.get(ids) or c["vertices"]
        if c.get("closed") or len(vs) - 1 >= 5:
            return False
        if c.get("kind") == "flowline":
            return not c.get("required_fragment")  # the only curve keeping a region below d_max
        return degree.get(vs[0], 0) < 3 or degree.get(vs[-1], 0) < 3  # a short trim not linking two junctions

    dangling_flowline = 0
    for c in curves:
        vs = c.get(ids) or c["vertices"]
        if c.get("kind") == "flowline" and not c.get("closed") and len(vs) > 1:
            dangling_flowline += sum(1 for v in (vs[0], vs[-1]) if degree.get(v) == 1)
    quad_opposite = defaultdict(list)  # edge -> the opposite edges of its quads
    for f in F:
        if len(f) == 4:
            for k in range(2):
                a = (min(f[k], f[k + 1]), max(f[k], f[k + 1]))
                b = (min(f[k + 2], f[(k + 3) % 4]), max(f[k + 2], f[(k + 3) % 4]))
                quad_opposite[a].append(b)
                quad_opposite[b].append(a)

    def is_spiral(c):
        vs = c.get(ids) or c["vertices"]
        pos = {(min(a, b), max(a, b)): k for k, (a, b) in enumerate(zip(vs, vs[1:]))}
        return any(o in pos and abs(pos[o] - k) > 2 for e, k in pos.items() for o in quad_opposite[e])

    diagonal = math.dist([min(p[i] for p in V) for i in range(3)], [max(p[i] for p in V) for i in range(3)])
    trim_length = 0.0
    for c in curves:
        vs = c.get(ids) or c["vertices"]
        if c.get("kind") == "trim":
            trim_length += sum(math.dist(V[a], V[b]) for a, b in
                               list(zip(vs, vs[1:])) + ([(vs[-1], vs[0])] if c.get("closed") else []))
    dmax = float((J.get("options") or {}).get("dmax_deg", 20.0))
    errors = [r.get("error_deg", 0.0) for r in reported]
    timings = J.get("timings_s") or {}
    return {
        "faces": len(F),
        "curves": len(curves),
        "trims": sum(1 for c in curves if c.get("kind") == "trim"),
        "trim_length": trim_length / diagonal if diagonal > 0 else 0.0,  # in bounding box diagonals
        "flowlines": sum(1 for c in curves if c.get("kind") == "flowline"),
        "regions": regions,
        "regions_above_dmax": sum(1 for e in errors if e >= dmax),
        "max_dc": max(errors, default=0.0),
        "fragments": sum(1 for c in curves if is_fragment(c)),
        "dangling_flowline_ends": dangling_flowline,
        "valence2_joints": sum(1 for v, d in degree.items() if d == 2 and ends[v] > 0),
        "spiral_flowlines": sum(1 for c in curves if c.get("kind") == "flowline" and is_spiral(c)),
        "flowrep_total_s": timings.get("total"),
        "repaired": bool(inp.get("repaired")),
        "remeshed": bool(inp.get("remeshed_mesh")),
        "alignment_deg": inp.get("alignment_deg"),
    }, problems


# ------------------------------------------------------------------ running

def run_flowrep(flowrep, mesh_path, out_dir):
    # flowrep's defaults: triangle meshes and non-aligned quads are remeshed (--remesh auto)
    args = [flowrep, mesh_path, "-q", "-o", out_dir]
    t0 = time.monotonic()
    p = subprocess.run(args, stdout=subprocess.PIPE, stderr=subprocess.PIPE, universal_newlines=True)
    return p.returncode, time.monotonic() - t0, p.stderr.strip()


def run_vsa(tool, mesh_path):
    p = subprocess.run([tool, "vsa", mesh_path, "50"], stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                       universal_newlines=True)
    for line in p.stdout.splitlines():
        s = line.split()
        if len(s) >= 2 and s[0] == "vsa_seconds":
            return float(s[1])
    return None


def holds(value, op, target):
    if target is None:  # the reference did not run
        return False
    if op == "~":  # the invariance target's curve count
        return abs(value - target) <= curve_tolerance(target)
    if op == "~10%":  # the invariance target's trim length
        return abs(value - target) <= 0.1 * target
    return {"==": value == target, "<=": value <= target, ">=": value >= target}[op]


def fmt(x, digits=2):
    if x is None:
        return "n/a"
    if isinstance(x, float):
        return "%.*f" % (digits, x)
    return str(x)


def reference_cell(r):
    """'trims / curves' of the reference network, with the invariance verdict; '—' without one."""
    ref = r.get("reference_measured")
    if not r.get("reference"):
        return "—"
    if ref is None:
        return "failed"
    m = r["measured"]
    ok = (m["trims"] == ref["trims"] and holds(m["trim_length"], "~10%", ref["trim_length"]) and
          holds(m["curves"], "~", ref["curves"]) and m["regions_above_dmax"] == 0)
    return "%d / %d (%s)" % (ref["trims"], ref["curves"], "invariant" if ok else "not invariant")


def markdown(results, with_vsa):
    head = ["mesh", "made by", "input alignment", "remeshed", "faces", "trims (expected / found)", "curves", "regions", "regions ≥ d_max",
            "max d_c", "fragments", "dangling flowline ends", "valence-2 joints", "spiral flowlines", "reference trims / curves", "FlowRep s"]
    if with_vsa:
        head += ["VSA (50 proxies) s", "FlowRep / VSA"]
    lines = ["| " + " | ".join(head) + " |", "|" + "---|" * len(head)]
    for r in results:
        m = r.get("measured")
        name = "`%s`%s" % (r["file"], "" if not r["aligned"] else " (aligned)")
        if m is None:
            lines.append("| %s | %s | — | — | — | failed: %s |%s" % (name, r["made_by"], r.get("error", "?"),
                                                                     " |" * (len(head) - 6)))
            continue
        exp_trims = next(v for k, op, v, _ in r["expect"] if k == "trims")
        align = m.get("alignment_deg")
        row = [name, r["made_by"], "%.1f°" % align if align is not None else "—", "yes" if m.get("remeshed") else "no",
               str(m["faces"]), "%d / %d" % (exp_trims, m["trims"]), str(m["curves"]),
               str(m["regions"]), str(m["regions_above_dmax"]), "%.1f°" % m["max_dc"], str(m["fragments"]),
               str(m["dangling_flowline_ends"]), str(m["valence2_joints"]), str(m["spiral_flowlines"]), reference_cell(r), fmt(m["flowrep_total_s"])]
        if with_vsa:
            vsa = r.get("vsa_s")
            row += [fmt(vsa), fmt(m["flowrep_total_s"] / vsa, 1) + "×" if vsa and m["flowrep_total_s"] else "n/a"]
        lines.append("| " + " | ".join(row) + " |")
    return "\n".join(lines) + "\n"


def gallery(rows, work, directory):
    """Writes the manual's page "Real-mesh corpus, one picture per mesh" (doc/manual.md, "Real
    meshes"): DIRECTORY/corpus_gallery.md and each run's network.svg as DIRECTORY/corpus_NAME.svg,
    with the counts the checker measured (not the ones flowrep reports)."""
    os.makedirs(directory, exist_ok=True)
    lines = ["# Real-mesh corpus, one picture per mesh {#corpus_gallery}", "",
             "Every mesh of `data/real/` as `flowrep` draws it with its defaults (`network.svg`: trims dark,",
             "flowlines blue, hidden lines removed), drawn when this reference was built, with the counts",
             "that `test/corpus/check_corpus.py` measures on the network (\\ref manual_real_meshes). Where",
             "the mesh was remeshed, the picture is of the remeshed mesh's network.", ""]
    for r in rows:
        m = r.get("measured")
        lines.append("## %s {#corpus_%s}" % (r["file"].replace("_", "\\_"), r["name"]))
        lines.append("")
        if m is None:
            lines += ["%s. flowrep failed: %s." % (r["made_by"], r.get("error", "?")), ""]
            continue
        svg = os.path.join(work, r["name"], "network.svg")
        ok = os.path.exists(svg)
        if ok:
            shutil.copyfile(svg, os.path.join(directory, "corpus_%s.svg" % r["name"]))
        exp_trims = next(v for k, op, v, _ in r["expect"] if k == "trims")
        ref = r.get("reference_measured")
        lines.append("%s; %d faces%s%s. Trims %d (expected %d), curves %d, regions %d, regions with d_c at or "
                     "above d_max %d (max d_c %.1f°), fragments %d, dangling flowline ends %d, valence-2 joints %d%s."
                     % (r["made_by"], m["faces"], ", curvature-aligned" if r["aligned"] else "",
                        ", remeshed" if m.get("remeshed") else "", m["trims"], exp_trims, m["curves"], m["regions"],
                        m["regions_above_dmax"], m["max_dc"], m["fragments"], m["dangling_flowline_ends"],
                        m["valence2_joints"],
                        "; its aligned reference `%s`: %d trims, %d curves" % (r["reference"], ref["trims"], ref["curves"])
                        if ref else ""))
        lines.append("")
        if ok:
            lines += ["\\image html corpus_%s.svg \"%s\" width=360px" % (r["name"], r["file"]), ""]
    with open(os.path.join(directory, "corpus_gallery.md"), "w") as f:
        f.write("\n".join(lines))


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--flowrep", required=True, help="the flowrep program")
    ap.add_argument("--vsa", help="corpus_tool: also time CGAL VSA (50 proxies) on every mesh")
    ap.add_argument("--expectations", choices=["holding", "all", "none"], default="holding")
    ap.add_argument("--markdown", help="write the table to FILE (default: stdout)")
    ap.add_argument("--json", help="write the measured numbers to FILE")
    ap.add_argument("--only", nargs="*", help="only these corpus meshes (names without .obj)")
    ap.add_argument("--work", help="output directory of the flowrep runs (default: a temporary one)")
    ap.add_argument("--gallery", help="write the manual's page of one picture per mesh (corpus_gallery.md and "
                    "corpus_NAME.svg) to DIR")
    args = ap.parse_args()
    if not os.path.isfile(args.flowrep):
        print("check_corpus: no flowrep program at %s" % args.flowrep, file=sys.stderr)
        return 2
    rows = corpus()
    stray = set(PENDING) - {r["name"] for r in rows}
    if stray:
        print("check_corpus: PENDING names meshes not in the corpus: %s" % ", ".join(sorted(stray)), file=sys.stderr)
        return 2
    if args.only:
        unknown = set(args.only) - {r["name"] for r in rows}
        if unknown:
            print("check_corpus: not in the corpus: %s" % ", ".join(sorted(unknown)), file=sys.stderr)
            return 2
        rows = [r for r in rows if r["name"] in args.only]
    work = args.work or tempfile.mkdtemp(prefix="flowrep_corpus_")
    failures = resolve_references(rows, args.flowrep, work)
    for r in rows:
        path = os.path.join(REAL, r["file"])
        if not os.path.exists(path):
            r["error"] = "missing"
            failures.append("%s: missing from data/real/" % r["file"])
            continue
        out = os.path.join(work, r["name"])
        rc, wall, err = run_flowrep(args.flowrep, path, out)
        if rc != 0:
            r["error"] = "flowrep exit %d" % rc
            failures.append("%s: flowrep exit %d: %s" % (r["file"], rc, err[-500:]))
            continue
        m, problems = judge(path, os.path.join(out, "network.json"))
        m["wall_s"] = wall
        if m["flowrep_total_s"] is None:
            m["flowrep_total_s"] = wall
        r["measured"] = m
        if args.vsa:
            r["vsa_s"] = run_vsa(args.vsa, path)
        failures += ["%s: %s" % (r["file"], p) for p in problems]
        for key, op, target, pending in r["expect"]:
            if args.expectations == "none" or (pending and args.expectations == "holding"):
                continue
            if not holds(m[key], op, target):
                failures.append("%s: expected %s %s %s, found %s%s" % (r["file"], key, op, fmt(target, 3), fmt(m[key], 3),
                                                                        " (pending)" if pending else ""))
        print("%-28s %6d faces  %3d curves  %2d trims  %4d regions  %3d >= d_max  %3d fragments  "
              "%3d dangling  %6.2f s" % (r["file"], m["faces"], m["curves"], m["trims"], m["regions"],
                                        m["regions_above_dmax"], m["fragments"], m["dangling_flowline_ends"],
                                        m["flowrep_total_s"]), file=sys.stderr)
    table = markdown(rows, bool(args.vsa))
    if args.gallery:
        gallery(rows, work, args.gallery)
    if args.markdown:
        with open(args.markdown, "w") as f:
            f.write(table)
    else:
        sys.stdout.write(table)
    if args.json:
        with open(args.json, "w") as f:
            json.dump([{k: v for k, v in r.items()} for r in rows], f, indent=1)
    checked = sum(1 for r in rows for e in r["expect"]
                  if args.expectations == "all" or (args.expectations == "holding" and not e[3]))
    for f in failures:
        print("FAIL " + f, file=sys.stderr)
    print("%d meshes, %d expectations checked (%s), %d failures" % (len(rows), checked, args.expectations,
                                                                    len(failures)), file=sys.stderr)
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
