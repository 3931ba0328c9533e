#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-3.0-or-later
# Copyright (c) 2026 The FlowRep developers.
"""flowrep --dmax-levels end to end (doc/design_decisions.md, "d_max hierarchy").

  python3 test/flowrep_dmax_levels_test.py --flowrep build/tools/flowrep --data data --work DIR

* Bad level lists (empty, negative, zero, non-numeric, >= 90) exit with code 2 and say why,
  and write nothing.
* On bundled meshes and Crane's spot, --dmax-levels 10,15,20,30 writes network_dmax<L>.json (schema
  v1) and network_dmax<L>.svg per level; network.json is the level of --dmax (20, or 12.5 added to the list when it is missing),
  and its curves are those of a single run at --dmax;
  the levels are nested (every curve of a coarser level is in the finer one with the same
  vertex path); every region of a level has d_c below its d_max or is listed in
  regions_above_dmax; every curve has importance_deg, the d_max of the coarsest level holding
  it; network.svg draws more important flowlines wider.
* Without --dmax-levels every curve has importance_deg = --dmax.

Exit status: 0 pass, 1 fail.
"""

import argparse
import json
import os
import re
import shutil
import subprocess
import sys

failures = []


def fail(msg):
    failures.append(msg)
    print("FAIL: " + msg)


def run(flowrep, args):
    p = subprocess.run([flowrep] + args, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    return p.returncode, p.stdout, p.stderr


def load(path):
    with open(path) as f:
        return json.load(f)


def label(d):
    return ("%.2f" % d).rstrip("0").rstrip(".")


def check_levels(flowrep, mesh, work, levels, dmax):
    name = os.path.splitext(os.path.basename(mesh))[0]
    out = os.path.join(work, name + "_" + label(dmax))
    shutil.rmtree(out, ignore_errors=True)
    args = [mesh, "-o", out, "-q", "--dmax-levels", ",".join(label(d) for d in levels)]
    if dmax != 20:
        args += ["--dmax", label(dmax)]
    rc, _, err = run(flowrep, args)
    if rc != 0:
        fail("%s: flowrep %s: exit %d: %s" % (name, " ".join(args), rc, err))
        return
    all_levels = sorted(set(levels) | {dmax})
    # every level has its network (schema v1) and its drawing; the one of --dmax is network.svg
    nets, svgs = {}, {}
    for d in all_levels:
        path = os.path.join(out, "network_dmax%s.json" % label(d))
        svg_path = os.path.join(out, "network_dmax%s.svg" % label(d))
        missing = [p for p in (path, svg_path) if not os.path.exists(p)]
        if missing:
            fail("%s: %s missing" % (name, missing[0]))
            return
        nets[d] = load(path)
        if nets[d]["schema_version"] != 1 or nets[d]["options"]["dmax_deg"] != d:
            fail("%s: %s: schema %s, dmax_deg %s" % (name, path, nets[d]["schema_version"],
                                                     nets[d]["options"]["dmax_deg"]))
        with open(svg_path, "rb") as f:
            svgs[d] = f.read()
    with open(os.path.join(out, "network.svg"), "rb") as f:
        if f.read() != svgs[dmax]:
            fail("%s: network.svg is not network_dmax%s.svg" % (name, label(dmax)))
    for d in all_levels:
        if svgs[d].count(b"<path") < 1:
            fail("%s: network_dmax%s.svg draws nothing" % (name, label(d)))
    main = load(os.path.join(out, "network.json"))
    strip = lambda j: {k: v for k, v in j.items() if k != "timings_s"}
    if strip(main) != strip(nets[dmax]):
        fail("%s: network.json is not the level %s" % (name, label(dmax)))
    # the level of --dmax is the single run at --dmax (the hierarchy's anchor)
    single_out = out + "_single"
    shutil.rmtree(single_out, ignore_errors=True)
    rc, _, err = run(flowrep, [mesh, "-o", single_out, "-q", "--dmax", label(dmax)])
    if rc != 0:
        fail("%s: single run at %s: exit %d: %s" % (name, label(dmax), rc, err))
    else:
        key = lambda j: sorted((c["id"], c["kind"], c["closed"], c["vertices"]) for c in j["curves"])
        if key(load(os.path.join(single_out, "network.json"))) != key(main):
            fail("%s: network.json of --dmax-levels is not the single run at --dmax %s" % (name, label(dmax)))
    # nesting and d_c per level
    for a, b in zip(all_levels, all_levels[1:]):
        fine = {c["id"]: c for c in nets[a]["curves"]}
        for c in nets[b]["curves"]:
            f = fine.get(c["id"])
            if f is None or f["vertices"] != c["vertices"] or f["kind"] != c["kind"] or f["closed"] != c["closed"]:
                fail("%s: curve %d of level %s is not the same curve in level %s" % (name, c["id"], label(b), label(a)))
    for d, j in nets.items():
        listed = {r["id"] for r in j.get("regions_above_dmax", [])}
        for r in j["regions"]:
            if not r["error_deg"] < d and r["id"] not in listed:
                fail("%s level %s: region %d has d_c %.3f" % (name, label(d), r["id"], r["error_deg"]))
        for c in j["curves"]:
            expected = max(e for e in all_levels if any(x["id"] == c["id"] for x in nets[e]["curves"]))
            if c.get("importance_deg") != expected:
                fail("%s level %s: curve %d importance_deg %s, expected %s" % (name, label(d), c["id"],
                                                                              c.get("importance_deg"), expected))
    counts = [len(nets[d]["curves"]) for d in all_levels]
    print("%s (--dmax %s): curves per level %s" % (name, label(dmax), dict(zip(map(label, all_levels), counts))))
    if counts != sorted(counts, reverse=True):
        fail("%s: the curve counts do not decrease with d_max: %s" % (name, counts))
    # network.svg: a wider stroke for the more important flowlines of network.json's level
    imp = {c["id"]: c["importance_deg"] for c in main["curves"] if c["kind"] == "flowline"}
    with open(os.path.join(out, "network.svg")) as f:
        svg = f.read()
    widths = {}
    for m in re.finditer(r'<path id="flowline_(\d+)"[^>]*?(?: stroke-width="([0-9.]+)")?[^>]* d=', svg):
        widths[int(m.group(1))] = float(m.group(2)) if m.group(2) else None
    if len(set(imp.values())) > 1:
        pairs = [(imp[i], w) for i, w in widths.items() if i in imp and w is not None]
        if len(pairs) < 2 or any(wa > wb for ia, wa in pairs for ib, wb in pairs if ia < ib):
            fail("%s: network.svg stroke widths do not grow with importance: %s" % (name, sorted(pairs)))
    return nets


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--flowrep", required=True)
    ap.add_argument("--data", required=True)
    ap.add_argument("--work", required=True)
    args = ap.parse_args()
    os.makedirs(args.work, exist_ok=True)
    mesh = os.path.join(args.data, "vase.obj")

    for bad, why in [("", "empty"), (",", "empty"), ("-5", "not in (0, 90)"), ("0,10", "not in (0, 90)"),
                     ("abc", "not a number"), ("10,abc", "not a number"), ("10,,20", "not a number"),
                     ("90", "not in (0, 90)"), ("10,95", "not in (0, 90)"), ("nan", "not in (0, 90)")]:
        out = os.path.join(args.work, "bad")
        shutil.rmtree(out, ignore_errors=True)
        rc, _, err = run(args.flowrep, [mesh, "-o", out, "-q", "--dmax-levels", bad])
        if rc != 2 or "--dmax-levels" not in err or why not in err:
            fail("--dmax-levels %r: exit %d, stderr %r (expected exit 2 and %r)" % (bad, rc, err, why))
        if os.path.exists(os.path.join(out, "network.json")):
            fail("--dmax-levels %r: network.json written" % bad)

    for m in ("vase", "beveled_crease", "rounded_box"):
        check_levels(args.flowrep, os.path.join(args.data, m + ".obj"), args.work, [10, 15, 20, 30], 20)
    check_levels(args.flowrep, os.path.join(args.data, "torus.obj"), args.work, [10, 15, 20, 30], 12.5)
    # a real mesh whose fragment clean-up extends flowlines: the coarser levels must not
    check_levels(args.flowrep, os.path.join(args.data, "real", "spot_quadrangulated.obj"), args.work,
                 [10, 15, 20, 30], 20)

    # without --dmax-levels: one level, importance_deg = --dmax, no level file
    out = os.path.join(args.work, "single")
    shutil.rmtree(out, ignore_errors=True)
    rc, _, err = run(args.flowrep, [mesh, "-o", out, "-q", "--dmax", "15"])
    if rc != 0:
        fail("single run: exit %d: %s" % (rc, err))
    else:
        j = load(os.path.join(out, "network.json"))
        if any(c.get("importance_deg") != 15 for c in j["curves"]):
            fail("single run: a curve without importance_deg 15")
        if any(f.startswith("network_dmax") for f in os.listdir(out)):
            fail("single run: a level file was written")

    print("flowrep_dmax_levels: %d failure(s)" % len(failures))
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
