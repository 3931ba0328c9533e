#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-3.0-or-later
# Copyright (c) 2026 The FlowRep developers.
"""Compare two or more `flowrep` binaries on one mesh (doc/benchmarks.md,
"Optimizer speed").

The host this project is measured on is shared and its speed drifts by up to
2-3x within minutes, so single runs of two builds are not comparable. This
script runs the binaries *alternately* (A B A B ...), `--reps` times each, and
reports per column the minimum over the runs (the least disturbed one): wall
and CPU seconds of the whole process and the stage times of `network.json`
(`timings_s`). It also checks that every binary wrote the same network
(`network.json` without its timings and paths), since a speed change that
changes the output is a different kind of change; a network that differs only
in its curve and region ids (the same curves and regions, reached by other
edits) is reported as such and counts as the same.

With `--callgrind` each binary is run once under `valgrind --tool=callgrind`
and the instruction count of the whole run is reported instead: exact and
independent of the machine's load, but ~50x slower (use ~8K-face meshes).

  python3 test/benchmark/compare_builds.py --mesh M.obj --reps 3 --threads 2 \\
      before=/path/to/old/flowrep after=build/tools/flowrep

Exit status: 0, or 1 if a run failed or the networks differ.
"""

import argparse
import json
import os
import re
import resource
import subprocess
import sys
import tempfile
import time

STAGES = ["read", "trim_curves", "flowlines", "refinement", "simplification",
          "local_optimization", "regularize", "outputs"]


def parse_binaries(specs):
    out = []
    for s in specs:
        label, sep, path = s.partition("=")
        if not sep or not label or not path:
            sys.exit("binaries are given as LABEL=PATH, got '%s'" % s)
        if not os.access(path, os.X_OK):
            sys.exit("not an executable: %s" % path)
        out.append((label, path))
    if len({label for label, _ in out}) != len(out):
        sys.exit("labels must differ")
    return out


def network_of(path):
    """network.json without what legitimately differs between runs."""
    def strip(d):
        if isinstance(d, dict):
            return {k: strip(v) for k, v in d.items() if k not in ("timings_s", "path") and "second" not in k}
        if isinstance(d, list):
            return [strip(x) for x in d]
        return d
    with open(path) as f:
        return strip(json.load(f))


def without_ids(net):
    """`net` with the curve and region ids left out and both lists sorted: the
    same network built by a different sequence of edits numbers them differently
    (ids are never reused)."""
    def key(x):
        return json.dumps(x, sort_keys=True)
    out = dict(net)
    for k in ("curves", "regions"):
        out[k] = sorted(({f: v for f, v in x.items() if f != "id"} for x in net.get(k, [])), key=key)
    return out


def timed_run(binary, mesh, threads, out_dir):
    """One `flowrep` run: (wall s, CPU s, timings_s) or None on failure."""
    before = resource.getrusage(resource.RUSAGE_CHILDREN)
    t0 = time.monotonic()
    r = subprocess.run([binary, "-q", "--threads", str(threads), "-o", out_dir, mesh],
                       stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True)
    wall = time.monotonic() - t0
    after = resource.getrusage(resource.RUSAGE_CHILDREN)
    if r.returncode != 0:
        print("run failed (%d): %s %s\n%s" % (r.returncode, binary, mesh, r.stderr.strip()), file=sys.stderr)
        return None
    cpu = (after.ru_utime - before.ru_utime) + (after.ru_stime - before.ru_stime)
    with open(os.path.join(out_dir, "network.json")) as f:
        timings = json.load(f)["timings_s"]
    return wall, cpu, timings


def callgrind_run(binary, mesh, threads, out_dir):
    """Instructions of one run under callgrind, or None on failure."""
    cg_out = out_dir + ".callgrind.out"
    r = subprocess.run(["valgrind", "--tool=callgrind", "--callgrind-out-file=" + cg_out,
                        binary, "-q", "--threads", str(threads), "-o", out_dir, mesh],
                       stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True)
    m = re.search(r"Collected\s*:\s*(\d+)", r.stderr) or re.search(r"I\s+refs:\s*([\d,]+)", r.stderr)
    if r.returncode != 0 or m is None:
        print("callgrind run failed (%d): %s\n%s" % (r.returncode, binary, r.stderr.strip()[-2000:]), file=sys.stderr)
        return None
    return int(m.group(1).replace(",", ""))


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("binaries", nargs="+", metavar="LABEL=PATH", help="flowrep binaries to compare")
    ap.add_argument("--mesh", required=True, help="input mesh")
    ap.add_argument("--reps", type=int, default=3, help="runs of each binary, alternately (default 3)")
    ap.add_argument("--threads", type=int, default=2, help="flowrep --threads (default 2)")
    ap.add_argument("--callgrind", action="store_true", help="count instructions (one run each) instead of timing")
    args = ap.parse_args()
    if args.reps < 1:
        sys.exit("--reps must be at least 1")
    if not os.path.isfile(args.mesh):
        sys.exit("no such mesh: %s" % args.mesh)
    binaries = parse_binaries(args.binaries)
    status = 0
    with tempfile.TemporaryDirectory(prefix="flowrep_compare_") as tmp:
        dirs = {label: os.path.join(tmp, label) for label, _ in binaries}
        if args.callgrind:
            counts = {}
            for label, path in binaries:
                counts[label] = callgrind_run(path, args.mesh, args.threads, dirs[label])
                status |= counts[label] is None
            print("| code | instructions (10^9) | change |")
            print("|---|---:|---:|")
            base = counts[binaries[0][0]]
            for label, _ in binaries:
                c = counts[label]
                change = "" if c is None or base is None or label == binaries[0][0] else "%+.1f %%" % (100.0 * (c - base) / base)
                print("| %s | %s | %s |" % (label, "failed" if c is None else "%.3f" % (c / 1e9), change))
        else:
            runs = {label: [] for label, _ in binaries}
            for _ in range(args.reps):
                for label, path in binaries:
                    r = timed_run(path, args.mesh, args.threads, dirs[label])
                    if r is None:
                        status = 1
                    else:
                        runs[label].append(r)
            cols = ["wall", "CPU"] + STAGES
            print("| code | " + " | ".join(cols) + " |")
            print("|---|" + "---:|" * len(cols))
            for label, _ in binaries:
                rs = runs[label]
                if not rs:
                    print("| %s | failed |" % label)
                    continue
                vals = [min(r[0] for r in rs), min(r[1] for r in rs)]
                vals += [min(r[2].get(s, 0.0) for r in rs) for s in STAGES]
                print("| %s | " % label + " | ".join("%.2f" % v for v in vals) + " |")
        nets = {}
        for label, _ in binaries:
            p = os.path.join(dirs[label], "network.json")
            if os.path.isfile(p):
                nets[label] = network_of(p)
        first = binaries[0][0]
        for label, _ in binaries[1:]:
            if first in nets and label in nets:
                same = nets[first] == nets[label]
                renumbered = not same and without_ids(nets[first]) == without_ids(nets[label])
                print("network of %s: %s that of %s" % (label, "the same as" if same else
                      "the same but for the curve and region ids as" if renumbered else "DIFFERENT from", first))
                status |= not (same or renumbered)
    print("mesh %s, --threads %d, %s" % (args.mesh, args.threads,
                                          "callgrind, one run each" if args.callgrind
                                          else "min of %d alternate runs per column" % args.reps))
    return status


if __name__ == "__main__":
    sys.exit(main())
