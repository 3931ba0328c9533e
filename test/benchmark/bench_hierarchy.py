#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-3.0-or-later
# Copyright (c) 2026 The FlowRep developers.
"""The d_max hierarchy against single runs (doc/benchmarks.md, "d_max hierarchy").

  python3 test/benchmark/bench_hierarchy.py --flowrep build/tools/flowrep --runs 3 \\
      --levels 10,15,20,25,30 --single 20 data/vase.obj data/real/spot_quadrangulated.obj ...

For each mesh: one `flowrep --dmax-levels LEVELS -v` run and one single `flowrep --dmax D -v`
run per level (all with --no-html --no-regularize --threads 1), each repeated --runs times.
Prints a Markdown table: the pipeline time (timings_s without read, outputs and total) of
the hierarchy and of the single runs at --single and at the finest level, the ratios (min
over the runs of each), the wall-clock time of the whole command (reading, every stage and
the files written: the hierarchy writes one JSON and one SVG per level) of the hierarchy
and of the single run at --single with their ratio, and
per level the curve count and E_N of the hierarchy level against the independent single run.
"""

import argparse
import json
import os
import re
import subprocess
import sys
import tempfile
import time

SKIP = {"read", "outputs", "total", "regularize"}


def run(flowrep, mesh, out, args):
    t0 = time.perf_counter()
    p = subprocess.run([flowrep, mesh, "-o", out, "-v", "--no-html", "--no-regularize", "--threads", "1"] + args,
                       stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    wall = time.perf_counter() - t0
    if p.returncode != 0:
        raise RuntimeError("%s %s: exit %d\n%s" % (mesh, args, p.returncode, p.stderr))
    with open(os.path.join(out, "network.json")) as f:
        j = json.load(f)
    t = sum(v for k, v in j["timings_s"].items() if k not in SKIP)
    return j, t, p.stderr, wall


def label(d):
    return ("%.2f" % d).rstrip("0").rstrip(".")


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--flowrep", required=True)
    ap.add_argument("--runs", type=int, default=3)
    ap.add_argument("--levels", default="10,15,20,25,30")
    ap.add_argument("--single", type=float, default=20.0)
    ap.add_argument("meshes", nargs="+")
    a = ap.parse_args()
    levels = [float(x) for x in a.levels.split(",")]
    work = tempfile.mkdtemp(prefix="bench_hierarchy_")
    cost_rows, level_rows = [], []
    for mesh in a.meshes:
        name = os.path.splitext(os.path.basename(mesh))[0]
        th, ts = [], {d: [] for d in levels}
        wh, ws = [], []
        single = {}
        for _ in range(a.runs):
            _, t, err, w = run(a.flowrep, mesh, os.path.join(work, "h"), ["--dmax-levels", a.levels, "--dmax", label(a.single)])
            th.append(t)
            wh.append(w)
            hier = {}
            for m in re.finditer(r"level d_max ([0-9.]+): (\d+) curves, (\d+) flowlines, .*? E_N ([0-9.e+-]+)", err):
                hier[float(m.group(1))] = (int(m.group(2)), float(m.group(4)))
            for d in levels:
                j, t1, err1, w1 = run(a.flowrep, mesh, os.path.join(work, "s"), ["--dmax", label(d)])
                ts[d].append(t1)
                if d == a.single:
                    ws.append(w1)
                e = re.findall(r"level d_max [0-9.]+: \d+ curves, .*? E_N ([0-9.e+-]+)", err1)
                single[d] = (len(j["curves"]), float(e[-1]) if e else float("nan"))
        fine, one = min(ts[levels[0]]), min(ts[a.single])
        cost_rows.append("| %s | %.3f | %.3f | %.2f | %.3f | %.2f | %.3f | %.3f | %.2f |"
                         % (name, min(th), one, min(th) / one, fine, min(th) / fine, min(wh), min(ws), min(wh) / min(ws)))
        for d in levels:
            hc, he = hier[d]
            sc, se = single[d]
            dc = "%+.0f %%" % (100.0 * (hc - sc) / sc) if sc else "—"
            de = "%+.1f %%" % (100.0 * (he - se) / se) if se else ("0" if he == se else "—")
            level_rows.append("| %s | %s | %d | %d | %s | %.1f | %.1f | %s |" % (name, label(d), hc, sc, dc, he, se, de))
    print("| mesh | %d levels (s) | single %s° (s) | ratio | single %s° (s) | ratio | whole run, %d levels (s) | whole run, single %s° (s) | ratio |"
          % (len(levels), label(a.single), label(levels[0]), len(levels), label(a.single)))
    print("|---|---:|---:|---:|---:|---:|---:|---:|---:|")
    print("\n".join(cost_rows))
    print()
    print("| mesh | d_max | curves (hierarchy) | curves (single) | Δ | E_N (hierarchy) | E_N (single) | Δ |")
    print("|---|---:|---:|---:|---:|---:|---:|---:|")
    print("\n".join(level_rows))
    return 0


if __name__ == "__main__":
    sys.exit(main())
