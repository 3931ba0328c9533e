#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-3.0-or-later
# Copyright (c) 2026 The FlowRep developers.
"""The pipeline benchmark suite and the robustness table.

Runs the `flowrep` program, each run in its own process, and rewrites the
generated blocks of doc/benchmarks.md (the robustness block: doc/evaluation.md):

  <!-- BEGIN pipeline_suite -->  ... <!-- END pipeline_suite -->
      per-stage wall times (network.json `timings_s`), CPU time and peak RSS
      (wait4 ru_maxrss) of the whole pipeline on the 8 generated shapes
      (make_shapes --scale) at ~8K, ~32K and ~128K faces and on the real
      meshes of data/; the growth exponent of time with face count
      (least-squares slope of log t against log n).
  <!-- BEGIN robustness -->  ... <!-- END robustness -->
      for every perturbed variant of every generated shape (make_shapes
      --jitter / --triangles / --singular / --helix) at ~8K faces, its
      network against the clean shape's: curve count, junction statistics,
      max d_c and reconstruction error (flowrep --evaluate).
  <!-- BEGIN million_faces --> ... <!-- END million_faces -->   (only with --million)
      one run on a ~1M-face quad torus, under a time limit.

Only Python's standard library is used. Typical use (the CMake target
`benchmark_suite` does this, with FLOWREP_BUILD_BENCHMARKS=ON):

  python3 test/benchmark/run_pipeline_suite.py --flowrep build/tools/flowrep \
      --make-shapes build/tools/make_shapes [--quick] [--shapes torus,vase]

Exit status: 0 when every run succeeded; with --strict, 1 when a run failed or
timed out (the tables are written in any case, failed runs marked as such);
2 for bad usage.
"""

import argparse
import datetime
import json
import math
import os
import platform
import re
import resource
import shutil
import signal
import subprocess
import sys
import tempfile
import time

SHAPES = ["torus", "capped_cylinder", "vase", "spheroid", "rounded_box",
          "cylinder_band", "hyperboloid_band", "beveled_crease"]
# Shapes that are not surfaces of revolution about z: make_shapes refuses --helix.
NO_HELIX = {"rounded_box"}
REAL_MESHES = ["real/oloid1024_quad.obj", "real/spot_quadrangulated.obj"]
TARGETS = {"8K": 8000, "32K": 32000, "128K": 128000}
# The perturbed variants of the robustness table (make_shapes options, seed 1).
VARIANTS = [
    ("jitter 0.2", ["--jitter", "0.2"]),
    ("triangles 10 %", ["--triangles", "0.1"]),
    ("singular 8 pairs", ["--singular", "8"]),
    ("helix 10°", ["--helix", "10"]),
    ("combined", ["--jitter", "0.05", "--triangles", "0.1", "--singular", "8"]),
]
JUNCTIONS = [("x_crossings", "X"), ("x_flowline_trim", "X fl-trim"), ("t_flowline_trim", "T fl-trim"),
             ("t_flowline_flowline", "T fl-fl"), ("valence2", "val-2"), ("dangling", "dangling"),
             ("other", "other")]
# Pipeline stages as named in timings_s (compute_curve_network's stage_name(), plus the CLI's own).
STAGES = ["read", "context", "trim_curves", "flowlines", "network_init", "refinement", "simplification",
          "local_optimization", "parallel_pair_cleanup", "final_shortening", "regularize", "outputs"]
STAGE_LABEL = {"read": "read", "context": "context", "trim_curves": "trims", "flowlines": "flowlines",
               "network_init": "init", "refinement": "refine", "simplification": "simplify",
               "local_optimization": "local opt", "parallel_pair_cleanup": "pair clean-up",
               "final_shortening": "shorten", "regularize": "regularize", "outputs": "outputs",
               "evaluate": "evaluate"}


# ----------------------------------------------------------------------------- running programs

class Run:
    """One child process: exit status, wall and CPU seconds, peak RSS."""

    def __init__(self):
        self.status = "ok"        # ok | timeout | failed (exit N) | memory
        self.returncode = 0
        self.wall_s = 0.0
        self.cpu_s = 0.0
        self.maxrss_mb = 0.0
        self.stdout = ""
        self.stderr = ""


def run_process(cmd, timeout_s, memory_limit_gb, log=None, cpu_limit_s=None):
    """Runs cmd in its own process, polls wait4() for its own rusage (peak RSS of this child only).

    timeout_s bounds the wall time; cpu_limit_s (RLIMIT_CPU) the CPU time, which does not depend
    on how many other jobs share the machine."""
    out = tempfile.TemporaryFile()
    err = tempfile.TemporaryFile()

    def limit():
        if memory_limit_gb > 0:   # never swap the shared machine to death
            lim = int(memory_limit_gb * (1 << 30))
            resource.setrlimit(resource.RLIMIT_AS, (lim, lim))
        if cpu_limit_s:
            c = int(math.ceil(cpu_limit_s))
            resource.setrlimit(resource.RLIMIT_CPU, (c, c + 5))

    start = time.monotonic()
    proc = subprocess.Popen(cmd, stdout=out, stderr=err, preexec_fn=limit)
    r = Run()
    usage = None
    status = 0
    while True:
        pid, status, usage = os.wait4(proc.pid, os.WNOHANG)
        if pid == proc.pid:
            break
        if time.monotonic() - start > timeout_s:
            proc.kill()
            pid, status, usage = os.wait4(proc.pid, 0)
            r.status = "wall timeout"
            break
        time.sleep(0.02)
    proc.returncode = os.waitstatus_to_exitcode(status) if hasattr(os, "waitstatus_to_exitcode") else status >> 8
    r.wall_s = time.monotonic() - start
    r.cpu_s = usage.ru_utime + usage.ru_stime
    r.maxrss_mb = usage.ru_maxrss / 1024.0   # Linux: kilobytes
    r.returncode = proc.returncode
    out.seek(0)
    err.seek(0)
    r.stdout = out.read().decode("utf-8", "replace")
    r.stderr = err.read().decode("utf-8", "replace")
    if r.status == "ok" and r.returncode in (-signal.SIGXCPU, -signal.SIGKILL) and cpu_limit_s and \
            r.cpu_s >= cpu_limit_s - 1:
        r.status = "CPU timeout"
    if r.status == "ok" and r.returncode != 0:
        oom = "bad_alloc" in r.stderr or "memory" in r.stderr.lower()
        r.status = ("out of memory (limit %g GB)" % memory_limit_gb) if oom else "failed (exit %d)" % r.returncode
    if log:
        log("  %s: %s, %.2f s wall, %.2f s CPU, %.0f MB" % (os.path.basename(cmd[0]), r.status, r.wall_s, r.cpu_s,
                                                          r.maxrss_mb))
    return r


class Suite:
    def __init__(self, args):
        self.args = args
        self.work = args.work_dir
        self.face_cache = {}   # (shape, scale, variant) -> (faces, path)
        self.failures = []

    def log(self, msg):
        if not self.args.quiet:
            print(msg, file=sys.stderr, flush=True)

    # ------------------------------------------------------------------ meshes
    def make_shape(self, shape, scale, variant_name=None, variant_opts=()):
        key = (shape, round(scale, 4), variant_name)
        if key in self.face_cache:
            return self.face_cache[key]
        tag = "clean" if variant_name is None else re.sub(r"[^A-Za-z0-9]+", "_", variant_name)
        d = os.path.join(self.work, "meshes", "%s_%s_%.4f" % (shape, tag, scale))
        os.makedirs(d, exist_ok=True)
        cmd = [self.args.make_shapes, d, "--name", shape, "--scale", "%.4f" % scale] + list(variant_opts)
        p = subprocess.run(cmd, stdout=subprocess.PIPE, stderr=subprocess.PIPE, universal_newlines=True)
        m = re.search(r"^(\S+\.obj): \d+ vertices, (\d+) faces", p.stdout, re.M)
        if p.returncode != 0 or not m:
            raise RuntimeError("make_shapes %s: %s" % (" ".join(cmd[2:]), (p.stderr or p.stdout).strip()))
        res = (int(m.group(2)), m.group(1))
        self.face_cache[key] = res
        return res

    def scale_for(self, shape, target):
        """The make_shapes scale whose face count is closest to target (faces grow ~ scale²)."""
        n1, _ = self.make_shape(shape, 1.0)
        best = (abs(n1 - target), 1.0)
        s = 1.0
        n = n1
        for _ in range(3):
            s = min(8.0, max(0.25, s * math.sqrt(target / float(n))))
            s = round(s, 3)
            n, _ = self.make_shape(shape, s)
            best = min(best, (abs(n - target), s))
            if abs(n - target) < 0.03 * target:
                break
        return best[1]

    # ------------------------------------------------------------------ flowrep
    def flowrep(self, mesh, label, evaluate=False, timeout=None, quiet=True):
        outdir = os.path.join(self.work, "out", label)
        shutil.rmtree(outdir, ignore_errors=True)
        cmd = [self.args.flowrep, mesh, "-o", outdir, "--max-faces", "100000000"] + (["-q"] if quiet else [])
        if evaluate:
            cmd.append("--evaluate")
        self.log("flowrep %s%s" % (label, " --evaluate" if evaluate else ""))
        if timeout:   # an explicit wall limit (the 1M-face run)
            r = run_process(cmd, timeout, self.args.memory_limit_gb, self.log)
        else:         # CPU limit, and a generous wall limit for a loaded machine
            r = run_process(cmd, self.args.wall_factor * self.args.timeout, self.args.memory_limit_gb, self.log,
                            cpu_limit_s=self.args.timeout)
        r.json = None
        if r.status == "ok":
            try:
                with open(os.path.join(outdir, "network.json")) as f:
                    r.json = json.load(f)
            except (OSError, ValueError) as e:
                r.status = "no network.json (%s)" % e
        if r.status != "ok":
            self.failures.append("%s: %s %s" % (label, r.status, r.stderr.strip()[-300:]))
        if not self.args.keep:
            shutil.rmtree(outdir, ignore_errors=True)
        return r


# ----------------------------------------------------------------------------- formatting helpers

def fmt_s(x):
    if x is None:
        return "—"
    if x >= 100:
        return "%.0f" % x
    if x >= 10:
        return "%.1f" % x
    if x >= 0.01:
        return "%.2f" % x
    return "<0.01"


def fmt_int(n):
    return "{:,}".format(n).replace(",", " ")


def slope(xs, ys):
    """Least-squares slope of ys against xs (None for fewer than two distinct xs)."""
    n = len(xs)
    if n < 2:
        return None
    mx, my = sum(xs) / n, sum(ys) / n
    sxx = sum((x - mx) ** 2 for x in xs)
    if sxx <= 0:
        return None
    return sum((x - mx) * (y - my) for x, y in zip(xs, ys)) / sxx


def pooled_slope(groups):
    """Common slope of log t vs log n with one intercept per group (per shape): demean within groups."""
    xs, ys = [], []
    for pts in groups:
        if len(pts) < 2:
            continue
        mx = sum(p[0] for p in pts) / len(pts)
        my = sum(p[1] for p in pts) / len(pts)
        xs += [p[0] - mx for p in pts]
        ys += [p[1] - my for p in pts]
    if len(xs) < 2:
        return None
    sxx = sum(x * x for x in xs)
    return sum(x * y for x, y in zip(xs, ys)) / sxx if sxx > 0 else None


def fmt_exp(e):
    return "—" if e is None else "%.2f" % e


def source_commit(root):
    """The source tree's commit (short hash and commit date), "+ uncommitted changes" when files
    other than the rewritten doc differ from it; "unknown" outside a git checkout."""
    def git(*a):
        return subprocess.run(["git", "-C", root] + list(a), stdout=subprocess.PIPE, stderr=subprocess.DEVNULL,
                              universal_newlines=True)
    try:
        head = git("log", "-1", "--format=%h %cd", "--date=format:%Y-%m-%d", "--abbrev=10")
        if head.returncode != 0 or not head.stdout.strip():
            return "unknown (not a git checkout)"
        sha, date = head.stdout.split()
        dirty = [line for line in git("status", "--porcelain", "--untracked-files=no").stdout.splitlines()
                 if not line[3:].startswith("doc/")]
        return "`%s` (%s)%s" % (sha, date, " + uncommitted changes" if dirty else "")
    except (OSError, ValueError):
        return "unknown (no git)"


def machine_lines(args, load_before, load_after, command):
    model = "unknown"
    try:
        out = subprocess.run(["lscpu"], stdout=subprocess.PIPE, universal_newlines=True).stdout
        m = re.search(r"^Model name:\s*(.+)$", out, re.M)
        if m:
            model = m.group(1).strip()
    except OSError:
        pass
    mem = ""
    try:
        with open("/proc/meminfo") as f:
            kb = int(re.search(r"MemTotal:\s+(\d+)", f.read()).group(1))
            mem = ", %.0f GB RAM" % (kb / 1048576.0)
    except (OSError, AttributeError):
        pass
    return [
        "- Machine: %d cores, `lscpu` model name \"%s\"%s, %s %s; Python %s." % (
            os.cpu_count() or 0, model, mem, platform.system(), platform.release(), platform.python_version()),
        "- Load (`uptime`): before the run: %s; after: %s. The machine is shared, so wall times include "
        "waiting for a core; the CPU column is less sensitive to that." % (load_before, load_after),
        "- Code: source tree at commit %s. Generated %s UTC; command:" % (
            args.commit, datetime.datetime.utcnow().strftime("%Y-%m-%d %H:%M")),
        "  ```",
        "  " + command,
        "  ```",
    ]


def uptime_load():
    try:
        out = subprocess.run(["uptime"], stdout=subprocess.PIPE, universal_newlines=True).stdout
        m = re.search(r"load average[s]?:\s*(.+)$", out.strip())
        return "load average " + m.group(1) if m else out.strip()
    except OSError:
        return "unknown"


# ----------------------------------------------------------------------------- the two tables

def pipeline_suite(suite, shapes, targets, real_meshes):
    rows = []   # dict: name, label, scale, faces, run
    for shape in shapes:
        for tname in targets:
            try:
                s = suite.scale_for(shape, TARGETS[tname])
                faces, path = suite.make_shape(shape, s)
            except RuntimeError as e:
                suite.failures.append(str(e))
                continue
            r = suite.flowrep(path, "%s_%s" % (shape, tname))
            rows.append({"name": shape, "target": tname, "scale": s, "faces": faces, "run": r})
    for mesh in real_meshes:
        path = os.path.join(suite.args.data_dir, mesh)
        if not os.path.exists(path):
            suite.failures.append("%s: not found" % path)
            continue
        r = suite.flowrep(path, os.path.splitext(os.path.basename(mesh))[0])
        faces = r.json["input"]["faces"] if r.json else None
        rows.append({"name": mesh, "target": "data/real/", "scale": None, "faces": faces, "run": r})
    return rows


def stage_columns(rows):
    present = []
    for row in rows:
        j = row["run"].json
        if not j:
            continue
        for k in j.get("timings_s", {}):
            if k != "total" and k not in present:
                present.append(k)
    ordered = [s for s in STAGES if s in present] + [s for s in present if s not in STAGES]
    # Drop stages below 0.01 s in every run: they only widen the table.
    keep = []
    for s in ordered:
        if any(row["run"].json and row["run"].json["timings_s"].get(s, 0) >= 0.01 for row in rows):
            keep.append(s)
    return keep, [s for s in ordered if s not in keep]


def pipeline_markdown(rows, machine):
    L = []
    L += machine
    L.append("")
    stages, small = stage_columns(rows)
    head = ["mesh", "scale", "faces", "status", "total s", "CPU s", "peak RSS MB"] + \
        [STAGE_LABEL.get(s, s) for s in stages] + ["curves", "regions", "max d_c °"]
    L.append("| " + " | ".join(head) + " |")
    L.append("|" + "|".join(["---", "---:", "---:", "---"] + ["---:"] * (len(head) - 4)) + "|")
    for row in rows:
        r = row["run"]
        j = r.json
        t = j["timings_s"] if j else {}
        cells = [row["name"] if row["scale"] is not None else "`%s`" % row["name"],
                 "%.3f" % row["scale"] if row["scale"] is not None else "—",
                 fmt_int(row["faces"]) if row["faces"] else "—",
                 r.status,
                 fmt_s(t.get("total", r.wall_s if r.status == "timeout" else None)) if j else
                 (">%s" % fmt_s(r.wall_s) if "timeout" in r.status else "—"),
                 fmt_s(r.cpu_s), "%.0f" % r.maxrss_mb]
        cells += [fmt_s(t.get(s)) if j else "—" for s in stages]
        if j:
            sm = j["summary"]
            cells += [str(sm["curves"]), str(sm.get("regions", len(j.get("regions", [])))),
                      "%.2f" % sm["max_region_error_deg"]]
        else:
            cells += ["—"] * 3
        L.append("| " + " | ".join(cells) + " |")
    L.append("")
    L.append("Times in seconds of wall-clock time per stage from `network.json` `timings_s` (`total`: the whole "
             "`flowrep` run, reading and writing included); CPU: user + system time of the process; peak RSS: "
             "`ru_maxrss` of the process (`wait4`)."
             + (" Stages below 0.01 s in every run are left out: %s." % ", ".join("`%s`" % s for s in small)
                if small else ""))
    L.append("")
    # Growth exponents: per shape and pooled (one intercept per shape).
    gen = [row for row in rows if row["scale"] is not None and row["run"].json]
    by_shape = {}
    for row in gen:
        by_shape.setdefault(row["name"], []).append(row)
    if any(len(v) >= 2 for v in by_shape.values()):
        L.append("Growth exponents k in t ∝ n^k (least-squares slope of log t against log n, n = faces, "
                 "over the resolutions of each shape; *all shapes*: a common slope with one intercept per "
                 "shape). Wall time unless marked CPU; per stage: stages that take ≥ 0.05 s in the largest run "
                 "of the shape.")
        L.append("")
        head = ["shape", "faces", "total", "CPU", "peak RSS"] + [STAGE_LABEL.get(s, s) for s in stages]
        L.append("| " + " | ".join(head) + " |")
        L.append("|" + "|".join(["---", "---"] + ["---:"] * (len(head) - 2)) + "|")
        cols = ["total", "cpu", "rss"] + stages
        pooled = {k: [] for k in cols}
        for name, rs in by_shape.items():
            if len(rs) < 2:
                continue
            big = max(rs, key=lambda r: r["faces"])
            cells = [name, "%s–%s" % (fmt_int(min(r["faces"] for r in rs)), fmt_int(big["faces"]))]
            for k in cols:
                pts = []
                for r in rs:
                    if k == "cpu":
                        v = r["run"].cpu_s
                    elif k == "rss":
                        v = r["run"].maxrss_mb
                    else:
                        v = r["run"].json["timings_s"].get(k)
                    if v and v > 0:
                        pts.append((math.log(r["faces"]), math.log(v)))
                if k in stages and big["run"].json["timings_s"].get(k, 0) < 0.05:
                    pts = []
                if len(pts) >= 2:
                    pooled[k].append(pts)
                cells.append(fmt_exp(slope([p[0] for p in pts], [p[1] for p in pts])))
            L.append("| " + " | ".join(cells) + " |")
        cells = ["*all shapes*", ""]
        for k in ["total", "cpu", "rss"] + stages:
            cells.append("**%s**" % fmt_exp(pooled_slope(pooled[k])) if pooled[k] else "—")
        L.append("| " + " | ".join(cells) + " |")
        L.append("")
    return L


def robustness(suite, shapes, scale_target, variants):
    rows = []
    for shape in shapes:
        try:
            s = suite.scale_for(shape, scale_target) if scale_target else 1.0
            faces, path = suite.make_shape(shape, s)
        except RuntimeError as e:
            suite.failures.append(str(e))
            continue
        clean = suite.flowrep(path, "%s_clean" % shape, evaluate=True)
        rows.append({"shape": shape, "variant": "clean", "faces": faces, "scale": s, "run": clean, "clean": clean})
        for vname, vopts in variants:
            if "--helix" in vopts and shape in NO_HELIX:
                continue
            try:
                vfaces, vpath = suite.make_shape(shape, s, vname, vopts)
            except RuntimeError as e:
                suite.failures.append(str(e))
                rows.append({"shape": shape, "variant": vname, "faces": None, "scale": s, "run": None,
                             "clean": clean, "error": str(e)})
                continue
            r = suite.flowrep(vpath, "%s_%s" % (shape, re.sub(r"[^A-Za-z0-9]+", "_", vname)), evaluate=True)
            rows.append({"shape": shape, "variant": vname, "faces": vfaces, "scale": s, "run": r, "clean": clean})
    return rows


def rec(j, variant):
    r = j.get("reconstruction", {}).get(variant, {}) if j else {}
    return r.get("rms_percent") if r.get("success") else None


def delta(v, c, fmt="%d"):
    if v is None:
        return "—"
    if c is None:
        return fmt % v
    d = v - c
    if fmt == "%d":
        return "%d" % v if d == 0 else "%d (%+d)" % (v, d)
    return (fmt % v) + (" (%+.2f)" % d if abs(d) >= 0.005 else "")


def robustness_markdown(rows, machine, variants):
    L = []
    L += machine
    L.append("")
    L.append("Variants (make_shapes options, seed 1, applied to the clean shape's resolution): " +
             "; ".join("*%s*: `%s`" % (n, " ".join(o)) for n, o in variants) +
             ". *helix* is skipped for the rounded box (not a surface of revolution).")
    L.append("")
    head = ["shape", "variant", "faces", "curves", "trims / flowlines", "regions", "junctions " +
            " / ".join(l for _, l in JUNCTIONS), "max d_c °", "rec. RMS % (pos.)", "rec. RMS % (+normals)",
            "total s"]
    L.append("| " + " | ".join(head) + " |")
    L.append("|---|---|" + "---:|" * (len(head) - 2))
    summary = {}
    for row in rows:
        r = row["run"]
        j = r.json if r else None
        cj = row["clean"].json if row["variant"] != "clean" else None
        if not j:
            status = row.get("error") or (r.status if r else "not run")
            L.append("| %s | %s | %s | %s |%s" % (row["shape"], row["variant"],
                                                   fmt_int(row["faces"]) if row["faces"] else "—", status,
                                                   " |" * (len(head) - 4)))
            continue
        sm = j["summary"]
        cs = cj["summary"] if cj else None
        jn = " / ".join(delta(sm["junctions"][k], cs["junctions"][k] if cs else None) for k, _ in JUNCTIONS)
        regions = sm.get("regions", len(j.get("regions", [])))
        cregions = cs.get("regions", len(cj.get("regions", []))) if cs else None
        pos, nrm = rec(j, "positions"), rec(j, "positions_and_normals")
        cpos = rec(cj, "positions") if cj else None
        cnrm = rec(cj, "positions_and_normals") if cj else None
        cells = [row["shape"], row["variant"], fmt_int(row["faces"]),
                 delta(sm["curves"], cs["curves"] if cs else None),
                 "%s / %s" % (delta(sm["trim_curves"], cs["trim_curves"] if cs else None),
                              delta(sm["flowlines"], cs["flowlines"] if cs else None)),
                 delta(regions, cregions), jn,
                 delta(sm["max_region_error_deg"], cs["max_region_error_deg"] if cs else None, "%.2f"),
                 delta(pos, cpos, "%.2f") if pos is not None else "n/a",
                 delta(nrm, cnrm, "%.2f") if nrm is not None else "n/a",
                 fmt_s(j["timings_s"].get("total"))]
        L.append("| " + " | ".join(cells) + " |")
        if cs:
            s = summary.setdefault(row["variant"], {"n": 0, "same": 0, "dcurves": [], "dmax": [], "dpos": [],
                                                    "dnrm": [], "over": 0})
            s["n"] += 1
            s["same"] += sm["curves"] == cs["curves"]
            s["dcurves"].append(sm["curves"] - cs["curves"])
            s["dmax"].append(sm["max_region_error_deg"] - cs["max_region_error_deg"])
            s["over"] += sm["max_region_error_deg"] > j["options"]["dmax_deg"]
            if pos is not None and cpos is not None:
                s["dpos"].append(pos - cpos)
            if nrm is not None and cnrm is not None:
                s["dnrm"].append(nrm - cnrm)
    L.append("")
    L.append("Each variant's numbers are followed by its difference from the clean shape's (in parentheses, "
             "left out when 0); junction columns as in `network.json` `summary.junctions` "
             "(doc/json_schema.md); reconstruction: RMS distance in % of the bounding-box diagonal, both "
             "variants of `flowrep --evaluate` (doc/design_decisions.md, \"Evaluation\").")
    L.append("")
    if summary:
        L.append("Per variant, over the shapes:")
        L.append("")
        L.append("| variant | shapes | same curve count | mean \\|Δ curves\\| | Δ curves range | mean Δ max d_c ° "
                 "| max d_c > d_max | mean Δ rec. RMS % (pos.) | mean Δ rec. RMS % (+normals) |")
        L.append("|---|---:|---:|---:|---:|---:|---:|---:|---:|")

        def mean(v):
            return sum(v) / len(v) if v else None

        for vname, _ in variants:
            s = summary.get(vname)
            if not s:
                continue
            L.append("| %s | %d | %d | %.1f | %+d … %+d | %+.2f | %d | %s | %s |" % (
                vname, s["n"], s["same"], mean([abs(d) for d in s["dcurves"]]), min(s["dcurves"]),
                max(s["dcurves"]), mean(s["dmax"]), s["over"],
                "%+.2f" % mean(s["dpos"]) if s["dpos"] else "—", "%+.2f" % mean(s["dnrm"]) if s["dnrm"] else "—"))
        L.append("")
    return L


# ----------------------------------------------------------------------------- 1M faces

def write_torus_obj(path, meridians, parallels, R=1.0, r=0.4):
    """The quad torus of generate_shapes.h make_torus() (vertex j + i·parallels, outward faces)."""
    with open(path, "w") as f:
        f.write("# quad torus %d x %d (run_pipeline_suite.py)\n" % (meridians, parallels))
        for i in range(meridians):
            u = 2 * math.pi * i / meridians
            cu, su = math.cos(u), math.sin(u)
            f.write("".join("v %.17g %.17g %.17g\n" % ((R + r * math.cos(2 * math.pi * j / parallels)) * cu,
                                                       (R + r * math.cos(2 * math.pi * j / parallels)) * su,
                                                       r * math.sin(2 * math.pi * j / parallels))
                            for j in range(parallels)))

        def at(i, j):
            return (j % parallels) + (i % meridians) * parallels + 1

        for i in range(meridians):
            f.write("".join("f %d %d %d %d\n" % (at(i, j), at(i + 1, j), at(i + 1, j + 1), at(i, j + 1))
                            for j in range(parallels)))


def million(suite, timeout):
    m, p = 1728, 576   # 18 × the default 96 × 32 torus: 995 328 quads
    path = os.path.join(suite.work, "torus_1M.obj")
    write_torus_obj(path, m, p)
    r = suite.flowrep(path, "torus_1M", timeout=timeout, quiet=False)
    L = ["Quad torus %d × %d = %s faces (the `make_torus()` grid of generate_shapes.h, 18 × the default "
         "resolution, written by the script because `make_shape()` caps the scale at 8), one `flowrep` run "
         "with `timeout %d` s and a %g GB address-space limit." % (m, p, fmt_int(m * p), timeout,
                                                                    suite.args.memory_limit_gb), ""]
    L.append("- status: **%s**, wall %.1f s, CPU %.1f s, peak RSS %.0f MB" % (r.status, r.wall_s, r.cpu_s,
                                                                          r.maxrss_mb))
    if r.json:
        L.append("- stages (s): " + ", ".join("%s %s" % (k, fmt_s(v)) for k, v in r.json["timings_s"].items()))
        sm = r.json["summary"]
        L.append("- network: %d curves, %s regions, max d_c %.2f°" % (sm["curves"], sm.get("regions", "?"),
                                                                    sm["max_region_error_deg"]))
    else:
        # Without network.json the progress lines on stderr say how far it got (flowrep prints them after 1 s).
        prog = [l for l in r.stderr.splitlines() if l.startswith("flowrep: [")]
        L.append("- last stages finished before the stop (flowrep's progress lines): " +
                 ("; ".join("`%s`" % l[len("flowrep: "):] for l in prog[-4:]) if prog else "none printed"))
    L.append("")
    return L, r


# ----------------------------------------------------------------------------- the document

def replace_block(text, name, lines):
    begin, end = "<!-- BEGIN %s -->" % name, "<!-- END %s -->" % name
    block = begin + "\n<!-- generated by test/benchmark/run_pipeline_suite.py: do not edit by hand -->\n" + \
        "\n".join(lines).rstrip() + "\n" + end
    if begin in text and end in text:
        a = text.index(begin)
        b = text.index(end) + len(end)
        return text[:a] + block + text[b:]
    return text.rstrip() + "\n\n" + block + "\n"


def main():
    here = os.path.dirname(os.path.abspath(__file__))
    root = os.path.dirname(os.path.dirname(here))
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--flowrep", required=True, help="the flowrep program")
    ap.add_argument("--make-shapes", required=True, help="the make_shapes program")
    ap.add_argument("--data-dir", default=os.path.join(root, "data"))
    ap.add_argument("--doc", help="Markdown file whose marker blocks are rewritten (created if absent; "
                    "default doc/benchmarks.md, and doc/evaluation.md for the robustness block)")
    ap.add_argument("--robustness-doc", help="Markdown file of the robustness block (default: --doc if "
                    "given, else doc/evaluation.md: it measures the networks, not the speed)")
    ap.add_argument("--work-dir", help="scratch directory (default: a temporary one, removed afterwards)")
    ap.add_argument("--quick", action="store_true", help="8K and 32K faces only")
    ap.add_argument("--tiny", action="store_true",
                    help="smoke test: one shape (--shapes, default cylinder_band) at scale 1, one variant, no data/")
    ap.add_argument("--shapes", help="comma-separated subset of: " + ",".join(SHAPES))
    ap.add_argument("--resolutions", help="comma-separated subset of 8K,32K,128K")
    ap.add_argument("--no-real", action="store_true", help="skip the meshes of data/")
    ap.add_argument("--no-pipeline", action="store_true", help="skip the pipeline table")
    ap.add_argument("--no-robustness", action="store_true", help="skip the robustness table")
    ap.add_argument("--million", action="store_true", help="also run the ~1M-face torus (its own block)")
    ap.add_argument("--million-timeout", type=float, default=600)
    ap.add_argument("--timeout", type=float, default=300,
                    help="CPU seconds per flowrep run (default 300); the wall limit is --wall-factor times that")
    ap.add_argument("--wall-factor", type=float, default=4, help="wall limit / CPU limit per run (default 4)")
    ap.add_argument("--memory-limit-gb", type=float, default=8, help="address-space limit per run (0: none)")
    ap.add_argument("--keep", action="store_true", help="keep the meshes and flowrep outputs in --work-dir")
    ap.add_argument("--strict", action="store_true", help="exit 1 if any run failed")
    ap.add_argument("--quiet", action="store_true", help="no progress on stderr")
    args = ap.parse_args()
    if args.robustness_doc is None:
        args.robustness_doc = args.doc or os.path.join(root, "doc", "evaluation.md")
    if args.doc is None:
        args.doc = os.path.join(root, "doc", "benchmarks.md")

    shapes = SHAPES
    if args.shapes:
        shapes = [s.strip() for s in args.shapes.split(",") if s.strip()]
        bad = [s for s in shapes if s not in SHAPES]
        if bad:
            ap.error("unknown shape(s): %s" % ", ".join(bad))
    targets = ["8K", "32K"] if args.quick else list(TARGETS)
    if args.resolutions:
        targets = [t.strip() for t in args.resolutions.split(",")]
        if any(t not in TARGETS for t in targets):
            ap.error("--resolutions: expected a subset of 8K,32K,128K")
    real = [] if args.no_real else REAL_MESHES
    variants = VARIANTS
    robust_target = TARGETS["8K"]
    if args.tiny:
        shapes = shapes if args.shapes else ["cylinder_band"]
        shapes = shapes[:1]
        real, variants, robust_target = [], VARIANTS[:1], None
    for prog in (args.flowrep, args.make_shapes):
        if not os.access(prog, os.X_OK):
            ap.error("not an executable: %s" % prog)

    temp = None
    if not args.work_dir:
        temp = tempfile.mkdtemp(prefix="flowrep_suite_")
        args.work_dir = temp
    os.makedirs(args.work_dir, exist_ok=True)
    args.commit = source_commit(root)
    suite = Suite(args)
    def rel(a):   # paths inside the source tree as the reader's clone would have them
        return os.path.relpath(a, root) if os.path.isabs(a) and a.startswith(root + os.sep) else a

    command = " ".join(["python3", rel(os.path.abspath(__file__))] + [rel(a) for a in sys.argv[1:]])
    t0 = time.monotonic()
    load_before = uptime_load()
    blocks = []
    rows, rrows = [], []

    def write_block(name, lines):   # each block as soon as it is ready: a later stop loses nothing
        blocks.append((name, lines))
        doc = args.robustness_doc if name == "robustness" else args.doc
        text = ""
        if os.path.exists(doc):
            with open(doc) as f:
                text = f.read()
        with open(doc, "w") as f:
            f.write(replace_block(text, name, lines))
        if not args.quiet:
            print("\n".join(lines), flush=True)

    try:
        if not args.no_pipeline:
            if args.tiny:
                rows = []
                for shape in shapes:
                    faces, path = suite.make_shape(shape, 1.0)
                    rows.append({"name": shape, "target": "tiny", "scale": 1.0, "faces": faces,
                                 "run": suite.flowrep(path, shape + "_tiny")})
            else:
                rows = pipeline_suite(suite, shapes, targets, real)
            load_mid = uptime_load()
            write_block("pipeline_suite", pipeline_markdown(rows, machine_lines(args, load_before, load_mid, command)))
        if not args.no_robustness:
            lb = uptime_load()
            rrows = robustness(suite, shapes, robust_target, variants)
            write_block("robustness", robustness_markdown(rrows, machine_lines(args, lb, uptime_load(), command),
                                                          variants))
        if args.million:
            lb = uptime_load()
            lines, _ = million(suite, args.million_timeout)
            write_block("million_faces", machine_lines(args, lb, uptime_load(), command) + [""] + lines)
    finally:
        if temp and not args.keep:
            shutil.rmtree(temp, ignore_errors=True)

    suite.log("wrote %s in %.0f s" % (", ".join("%s (%s)" % (args.robustness_doc if n == "robustness" else args.doc, n)
                                                for n, _ in blocks), time.monotonic() - t0))
    if args.strict and not args.no_pipeline and not any(r["run"].json for r in rows):
        suite.failures.append("the pipeline table has no successful row")
    if args.strict and not args.no_robustness and not any(r["run"] and r["run"].json for r in rrows):
        suite.failures.append("the robustness table has no successful row")
    for msg in suite.failures:
        suite.log("FAILED: " + msg)
    return 1 if (args.strict and suite.failures) else 0


if __name__ == "__main__":
    sys.exit(main())
