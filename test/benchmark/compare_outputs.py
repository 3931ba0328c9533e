#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-3.0-or-later
# Copyright (c) 2026 The FlowRep developers.
"""Check that a `flowrep` binary writes the same files as a baseline, byte for
byte, on every bundled mesh (data/*.obj): a refactoring must not change them.

  python3 test/benchmark/compare_outputs.py --flowrep build/tools/flowrep \\
      --baseline /path/to/baseline/out [--out out/compare] [meshes...]

The baseline directory holds one folder per mesh (`<baseline>/vase/...`), as
`flowrep data/vase.obj -o <baseline>/vase` writes it; run this from the
repository root so that the input paths recorded in network.json agree. Every
file of the baseline folder must exist in the new one with the same bytes,
except network.json, which is compared without its `timings_s` object (run
times). Extra arguments after `--` are passed to flowrep.

Exit status: 0 if every mesh matches, 1 otherwise.
"""

import argparse
import glob
import json
import os
import subprocess
import sys


def without_timings(path):
    with open(path) as f:
        d = json.load(f)
    d.pop("timings_s", None)
    return d


def compare(base_dir, new_dir):
    """List of differences between two output folders (empty: identical)."""
    diffs = []
    for name in sorted(os.listdir(base_dir)):
        a, b = os.path.join(base_dir, name), os.path.join(new_dir, name)
        if not os.path.exists(b):
            diffs.append("%s: missing" % name)
        elif name == "network.json":
            if without_timings(a) != without_timings(b):
                diffs.append("%s: differs (timings aside)" % name)
        else:
            with open(a, "rb") as fa, open(b, "rb") as fb:
                if fa.read() != fb.read():
                    diffs.append("%s: differs" % name)
    for name in sorted(os.listdir(new_dir)):
        if not os.path.exists(os.path.join(base_dir, name)):
            diffs.append("%s: not in the baseline" % name)
    return diffs


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--flowrep", required=True, help="the flowrep binary to check")
    ap.add_argument("--baseline", required=True, help="folder of baseline outputs, one folder per mesh")
    ap.add_argument("--out", default="out/compare", help="where the new outputs go (default out/compare)")
    ap.add_argument("meshes", nargs="*", help="mesh names (default: every data/*.obj)")
    argv = sys.argv[1:]
    extra = argv[argv.index("--") + 1:] if "--" in argv else []
    args = ap.parse_args(argv[:argv.index("--")] if "--" in argv else argv)
    meshes = args.meshes or sorted(os.path.splitext(os.path.basename(p))[0] for p in glob.glob("data/*.obj"))
    if not meshes:
        sys.exit("no mesh found: run from the repository root")
    failed = 0
    for m in meshes:
        base = os.path.join(args.baseline, m)
        if not os.path.isdir(base):
            print("%-22s no baseline in %s" % (m, base))
            failed += 1
            continue
        out = os.path.join(args.out, m)
        os.makedirs(out, exist_ok=True)
        for f in os.listdir(out):
            os.remove(os.path.join(out, f))
        run = subprocess.run([args.flowrep, "data/%s.obj" % m, "-o", out, "-q"] + extra,
                             stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
        if run.returncode != 0:
            print("%-22s flowrep failed (exit %d): %s" % (m, run.returncode, run.stdout.strip()[-300:]))
            failed += 1
            continue
        diffs = compare(base, out)
        files = len(os.listdir(base))
        print("%-22s %s" % (m, "identical (%d files)" % files if not diffs else "; ".join(diffs)))
        failed += 1 if diffs else 0
    print("%d of %d meshes identical" % (len(meshes) - failed, len(meshes)))
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
