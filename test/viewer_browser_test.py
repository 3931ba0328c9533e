#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-3.0-or-later
# Copyright (c) 2026 The FlowRep developers.
"""network.html in a real browser (headless Chromium, software WebGL), on bundled meshes.

  python3 test/viewer_browser_test.py --flowrep build/tools/flowrep --data data \\
      --work build/test/viewer_browser [--screenshot-copy doc/figures/viewer_vase.png]

For each mesh (default: vase and spheroid) it runs flowrep, then opens
OUTDIR/network.html from file:// with Chromium's --dump-dom and checks that
  * flowrep runs with --dmax-levels 10,15,20,30; the title is "flowrep <d>° <n> curves" for
    the level the URL asks for, with n the number of curves of that level's
    network_dmax<d>.json: for #dmax=20 (network.json's level), 30 and 10 (levels themselves),
    17 (between two levels: the lower one), 55 (above every level: the coarsest) and 2.5
    (below every level: the finest);
  * no JavaScript error is logged (console captured with --enable-logging=stderr);
  * with #...&probe=1 the page hovers the middle of a curve and clicks the middle of the
    view: the tooltip names a curve of network.json with its kind, and the clicked region's
    d_c is the one network.json gives that region;
and with --screenshot that the picture shows both the shaded mesh (many grey levels) and
the curves (pixels of the flowline colour and of the dark trims when there are trims).
Last, it damages one base64 character of a copy of the page and checks that the same
checks fail on it (the page verifies a checksum per embedded array), so the test can fail.
With --corrupt the damaged copy replaces the page itself: the test must then fail
(the ctest viewer_browser_corrupt, WILL_FAIL).

Exit status: 0 pass, 1 fail, 77 skipped (no chromium).
"""

import argparse
import json
import os
import re
import shutil
import signal
import struct
import subprocess
import sys
import zlib

SKIP = 77
LEVELS = (10.0, 15.0, 20.0, 30.0)  # flowrep --dmax-levels; --dmax 20 is network.json
FLOWLINE_RGB = (0x2F, 0x6F, 0xD0)  # network_viewer.js, kindColour.flowline


def find_chromium(explicit):
    if explicit:
        return explicit if shutil.which(explicit) else None
    for name in ("chromium", "chromium-browser", "google-chrome"):
        if shutil.which(name):
            return shutil.which(name)
    return None


def chromium(browser, url, extra, timeout=90, attempts=3):
    """Runs headless Chromium on url; returns (stdout, console lines of stderr). A run that hangs
    (seen now and then on a loaded machine) is killed with its whole process group and retried;
    after `attempts` hangs the result is empty (and the checks fail)."""
    cmd = [browser, "--headless=new", "--no-sandbox", "--disable-gpu", "--enable-unsafe-swiftshader",
           "--use-angle=swiftshader", "--run-all-compositor-stages-before-draw", "--virtual-time-budget=20000",
           "--window-size=900,700", "--hide-scrollbars", "--enable-logging=stderr", "--v=0",
           "--no-first-run", "--disable-extensions", "--disable-background-networking"] + extra + [url]
    for attempt in range(attempts):
        p = subprocess.Popen(cmd, stdout=subprocess.PIPE, stderr=subprocess.PIPE, start_new_session=True)
        try:
            out, err = p.communicate(timeout=timeout)
            break
        except subprocess.TimeoutExpired:
            os.killpg(p.pid, signal.SIGKILL)
            p.communicate()
            print("  chromium hung on %s (attempt %d of %d): killed" % (url, attempt + 1, attempts))
    else:
        return "", []
    err = err.decode("utf-8", "replace")
    console = [l for l in err.splitlines() if "CONSOLE" in l]
    return out.decode("utf-8", "replace"), console


def title_of(dom):
    m = re.search(r"<title>(.*?)</title>", dom, re.S)
    return m.group(1).strip() if m else None


def fmt(d):
    s = ("%.3f" % d).rstrip("0").rstrip(".")
    return s


def read_png(path):
    """(width, height, rows of (r, g, b) tuples) of an 8-bit RGB/RGBA non-interlaced PNG."""
    with open(path, "rb") as f:
        data = f.read()
    if data[:8] != b"\x89PNG\r\n\x1a\n":
        raise ValueError(path + ": not a PNG")
    pos, idat, w = 8, b"", 0
    while pos < len(data):
        n, kind = struct.unpack(">I4s", data[pos:pos + 8])
        body = data[pos + 8:pos + 8 + n]
        if kind == b"IHDR":
            w, h, depth, colour, _, _, interlace = struct.unpack(">IIBBBBB", body)
            if depth != 8 or colour not in (2, 6) or interlace:
                raise ValueError(path + ": unsupported PNG format")
            bpp = 3 if colour == 2 else 4
        elif kind == b"IDAT":
            idat += body
        pos += 12 + n
    raw = zlib.decompress(idat)
    stride = w * bpp
    rows, prev = [], bytearray(stride)
    for y in range(h):
        ft = raw[y * (stride + 1)]
        line = bytearray(raw[y * (stride + 1) + 1:(y + 1) * (stride + 1)])
        if ft == 1:
            for i in range(bpp, stride):
                line[i] = (line[i] + line[i - bpp]) & 255
        elif ft == 2:
            for i in range(stride):
                line[i] = (line[i] + prev[i]) & 255
        elif ft == 3:
            for i in range(stride):
                line[i] = (line[i] + ((line[i - bpp] if i >= bpp else 0) + prev[i]) // 2) & 255
        elif ft == 4:
            for i in range(stride):
                a = line[i - bpp] if i >= bpp else 0
                b = prev[i]
                c = prev[i - bpp] if i >= bpp else 0
                p = a + b - c
                pa, pb, pc = abs(p - a), abs(p - b), abs(p - c)
                line[i] = (line[i] + (a if pa <= pb and pa <= pc else (b if pb <= pc else c))) & 255
        rows.append(bytes(line))
        prev = line
    return w, h, [[tuple(r[x * bpp:x * bpp + 3]) for x in range(w)] for r in rows]


PANEL_ROWS = 240  # the page's panel (dark text) is above this row of the 900 x 700 screenshot


def analyse_png(path):
    """Counts below the panel: distinct grey levels of the shading, flowline-coloured pixels,
    dark (trim) pixels."""
    _, _, rows = read_png(path)
    greys, flowline, dark = set(), 0, 0
    for row in rows[PANEL_ROWS:]:
        for r, g, b in row:
            if max(r, g, b) - min(r, g, b) <= 6 and 40 < r < 250:
                greys.add(r)
            if b - r > 60 and b > 120 and b - g > 20:
                flowline += 1
            if max(r, g, b) < 45:
                dark += 1
    return len(greys), flowline, dark


def check_probe(dom, net, failures, tag):
    """The hover and click of #...&probe=1 against network.json."""
    m = re.search(r'<pre id="flowrep-probe"[^>]*>(.*?)</pre>', dom, re.S)
    if not m:
        failures.append(tag + ": no probe output")
        return
    text = m.group(1)
    print("  %s probe: %s" % (tag, text.replace("\n", " | ")))
    kinds = {c["id"]: c["kind"] for c in net["curves"]}
    h = re.search(r"hover curve (\d+) \((\w+)", text)
    if not h or kinds.get(int(h.group(1))) != h.group(2):
        failures.append("%s: the hover shows no curve of network.json with its kind: %r" % (tag, text))
    dc = {r["id"]: r["error_deg"] for r in net["regions"]}
    c = re.search(r"click region (\d+): d_c ([0-9.]+)", text)
    if not c or int(c.group(1)) not in dc or abs(float(c.group(2)) - dc[int(c.group(1))]) > 0.005 + 1e-9:
        failures.append("%s: the click shows no region of network.json with its d_c: %r" % (tag, text))


def check_page(browser, html, expectations, failures, tag, net):
    """expectations: list of (hash value, expected title); the first also probes; appends to failures."""
    ok = True
    for k, (d, expected) in enumerate(expectations):
        dom, console = chromium(browser, "file://" + os.path.abspath(html) + "#dmax=" + d + ("&probe=1" if k == 0 else ""),
                                ["--dump-dom"])
        title = title_of(dom)
        errors = [l for l in console if "Uncaught" in l or "Error" in l]
        print("  %s #dmax=%s: title %r (expected %r), %d console line(s)" % (tag, d, title, expected, len(console)))
        for l in console:
            print("    console: " + l[-300:])
        if title != expected:
            failures.append("%s #dmax=%s: title %r, expected %r" % (tag, d, title, expected))
            ok = False
        if errors:
            failures.append("%s #dmax=%s: JavaScript error logged: %s" % (tag, d, errors[0][-300:]))
            ok = False
        if k == 0:
            check_probe(dom, net, failures, tag)
    return ok


def corrupt(src, dst):
    """Copies src to dst with one base64 character of the embedded positions changed."""
    with open(src, "rb") as f:
        text = f.read()
    m = re.search(rb'"positions":\{"type":"f32","count":\d+,"fnv1a":\d+,"base64":"([A-Za-z0-9+/]{16,})', text)
    if not m:
        m = re.search(rb'"curve_points":\{"type":"f32","count":\d+,"fnv1a":\d+,"base64":"([A-Za-z0-9+/]{16,})', text)
    if not m:
        raise RuntimeError(src + ": no embedded array to damage")
    i = m.start(1) + (m.end(1) - m.start(1)) // 2
    text = text[:i] + (b"B" if text[i:i + 1] != b"B" else b"C") + text[i + 1:]
    with open(dst, "wb") as f:
        f.write(text)


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--flowrep", required=True)
    ap.add_argument("--data", required=True, help="directory of the bundled meshes")
    ap.add_argument("--work", required=True, help="scratch directory")
    ap.add_argument("--chromium", default=None, help="browser binary (default: chromium on PATH)")
    ap.add_argument("--meshes", nargs="+", default=["vase", "spheroid"])
    ap.add_argument("--screenshot-copy", default=None, help="also copy the first mesh's screenshot here")
    ap.add_argument("--corrupt", action="store_true", help="damage the pages first: the test must fail")
    args = ap.parse_args()

    browser = find_chromium(args.chromium)
    if not browser:
        print("viewer_browser: no chromium on PATH: skipped")
        return SKIP
    os.makedirs(args.work, exist_ok=True)
    failures = []
    for k, name in enumerate(args.meshes):
        out = os.path.join(args.work, name)
        shutil.rmtree(out, ignore_errors=True)
        p = subprocess.run([args.flowrep, os.path.join(args.data, name + ".obj"), "-o", out, "-q",
                            "--dmax-levels", ",".join(fmt(d) for d in LEVELS)])
        html = os.path.join(out, "network.html")
        if p.returncode != 0 or not os.path.exists(html):
            failures.append("%s: flowrep failed (exit %d) or wrote no network.html" % (name, p.returncode))
            continue
        with open(os.path.join(out, "network.json")) as f:
            net = json.load(f)
        dmax, n = net["options"]["dmax_deg"], len(net["curves"])
        trims = sum(1 for c in net["curves"] if c["kind"] == "trim")
        expected = "flowrep %s\u00b0 %d curves" % (fmt(dmax), n)
        print("%s: network.json has %d curves (%d trims) at d_max %s; network.html %d bytes"
              % (name, n, trims, fmt(dmax), os.path.getsize(html)))
        if args.corrupt:
            corrupt(html, html)
        # The d_max slider's levels (network_dmax<L>.json): each level by its own d_max, a d between
        # two levels shows the lower one, a d above every level the coarsest, a d below every
        # level the finest.
        counts = {}
        for d in LEVELS:
            path = os.path.join(out, "network_dmax%s.json" % fmt(d))
            if not os.path.exists(path):
                failures.append("%s: no %s" % (name, os.path.basename(path)))
                continue
            with open(path) as f:
                counts[d] = len(json.load(f)["curves"])
        if len(counts) != len(LEVELS):
            continue
        print("  %s: curves per level %s" % (name, ", ".join("%s: %d" % (fmt(d), counts[d]) for d in LEVELS)))
        if counts[dmax] != n:
            failures.append("%s: network.json has %d curves, network_dmax%s.json %d" % (name, n, fmt(dmax), counts[dmax]))
        title = lambda d: "flowrep %s\u00b0 %d curves" % (fmt(d), counts[d])
        check_page(browser, html, [(fmt(dmax), expected), (fmt(LEVELS[-1]), title(LEVELS[-1])),
                                   (fmt(LEVELS[0]), title(LEVELS[0])), (fmt(0.5 * (LEVELS[1] + LEVELS[2])), title(LEVELS[1])),
                                   (fmt(LEVELS[-1] + 25), title(LEVELS[-1])), (fmt(LEVELS[0] / 4), title(LEVELS[0]))],
                   failures, name, net)

        png = os.path.join(out, "viewer.png")
        if os.path.exists(png):
            os.remove(png)
        chromium(browser, "file://" + os.path.abspath(html) + "#dmax=" + fmt(dmax), ["--screenshot=" + png])
        if not os.path.exists(png):
            failures.append(name + ": no screenshot written")
        else:
            greys, flowline, dark = analyse_png(png)
            print("  %s screenshot: %d grey levels, %d flowline pixels, %d dark pixels" % (name, greys, flowline, dark))
            if greys < 40:
                failures.append("%s: the screenshot has %d grey levels (no shaded mesh?)" % (name, greys))
            if flowline < 300:
                failures.append("%s: the screenshot has %d flowline-coloured pixels" % (name, flowline))
            if trims > 0 and dark < 100:
                failures.append("%s: the screenshot has %d dark (trim) pixels for %d trims" % (name, dark, trims))
            if k == 0 and args.screenshot_copy and not args.corrupt:
                shutil.copyfile(png, args.screenshot_copy)

        if not args.corrupt:
            # The checks must be able to fail: one damaged base64 character.
            bad = os.path.join(out, "network_damaged.html")
            corrupt(html, bad)
            caught = []
            check_page(browser, bad, [(fmt(dmax), expected)], caught, name + " (damaged)", net)
            if not caught:
                failures.append(name + ": the damaged page passed the checks")
            else:
                print("  %s: the damaged page fails as it must: %s" % (name, caught[0]))

    for f in failures:
        print("FAIL: " + f)
    print("viewer_browser: %d failure(s)" % len(failures))
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
