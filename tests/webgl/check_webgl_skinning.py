#!/usr/bin/env python3
"""Runs the page of tests/webgl/skinning_page.cpp in headless Chromium (WebGL2 on SwiftShader:
--use-gl=angle --use-angle=swiftshader --enable-unsafe-swiftshader), reads the positions and
normals that shaders/dq_skinning.glsl and shaders/lbs_skinning.glsl produced by transform feedback
from the dumped DOM, and compares them with the CPU kernels' (EXPECTED.json): positions within
1e-5 of the mesh's bounding-box diagonal, normals within 1e-5 (DQS: unit; LBS: as blended).

Exit 77 (CTest SKIP_RETURN_CODE) when no Chromium is found (set DUALQUAT_CHROMIUM, or install
chromium) or when it offers no WebGL2.

usage: check_webgl_skinning.py PAGE.html EXPECTED.json
"""
import html.parser
import json
import math
import os
import pathlib
import shutil
import subprocess
import sys
import tempfile

SKIP = 77
TIMEOUT_S = 120
TOL = 1e-5
FLAGS = ["--headless", "--no-sandbox", "--use-gl=angle", "--use-angle=swiftshader",
         "--enable-unsafe-swiftshader", "--disable-background-networking",
         "--disable-component-update", "--disable-sync", "--no-first-run",
         "--disable-dev-shm-usage", "--enable-logging=stderr", "--v=0"]


def fail(msg):
    print("FAIL: " + msg)
    sys.exit(1)


def find_chromium():
    env = os.environ.get("DUALQUAT_CHROMIUM")
    if env:
        return env
    for name in ("chromium", "chromium-browser", "google-chrome", "google-chrome-stable"):
        found = shutil.which(name)
        if found:
            return found
    return None


class Finder(html.parser.HTMLParser):
    """#status's attributes and #result's text in the dumped DOM."""

    def __init__(self):
        super().__init__()
        self.status, self.result, self._in_result = None, "", False

    def handle_starttag(self, tag, attrs):
        a = dict(attrs)
        if a.get("id") == "status":
            self.status = a
        self._in_result = a.get("id") == "result"

    def handle_endtag(self, tag):
        self._in_result = False

    def handle_data(self, data):
        if self._in_result:
            self.result += data


def worst(got, want, scale, stride=3):
    e = 0.0
    for i in range(0, len(want), stride):
        d = math.sqrt(sum((got[i + k] - want[i + k]) ** 2 for k in range(stride)))
        e = max(e, d / scale) if not math.isnan(d) else float("inf")
    return e


def diagonal(p):
    lo = [min(p[k::3]) for k in range(3)]
    hi = [max(p[k::3]) for k in range(3)]
    return math.sqrt(sum((h - l) ** 2 for h, l in zip(hi, lo)))


def main():
    if len(sys.argv) != 3:
        fail("usage: check_webgl_skinning.py PAGE.html EXPECTED.json")
    page, expected = pathlib.Path(sys.argv[1]).resolve(), pathlib.Path(sys.argv[2])
    chromium = find_chromium()
    if chromium is None:
        print("SKIP: chromium not found (install it, or set DUALQUAT_CHROMIUM)")
        sys.exit(SKIP)
    want = json.loads(expected.read_text())
    with tempfile.TemporaryDirectory(prefix="dq-webgl-") as profile:
        cmd = [chromium, *FLAGS, f"--user-data-dir={profile}", "--dump-dom", page.as_uri()]
        try:
            r = subprocess.run(cmd, capture_output=True, text=True, timeout=TIMEOUT_S)
        except subprocess.TimeoutExpired:
            fail(f"chromium did not finish in {TIMEOUT_S} s")
    errors = [l for l in r.stderr.splitlines() if ":CONSOLE" in l and ("Uncaught" in l or "Error" in l)]
    if errors:
        fail("script errors:\n  " + "\n  ".join(errors))
    f = Finder()
    f.feed(r.stdout)
    if f.status is None:
        fail(f"no #status in the dumped DOM (chromium exit {r.returncode}): {r.stderr[-1500:]}")
    state = f.status.get("data-state")
    if state == "no-webgl2":
        print("SKIP: this Chromium offers no WebGL2")
        sys.exit(SKIP)
    if state != "done":
        fail(f"the page did not finish: #status {f.status}")
    got = json.loads(f.result)
    report = []
    for kind in ("dq", "lbs"):
        out = got[kind]
        pos = [x for i in range(0, len(out), 6) for x in out[i:i + 3]]
        nrm = [x for i in range(0, len(out), 6) for x in out[i + 3:i + 6]]
        if len(pos) != len(want[kind + "_pos"]):
            fail(f"{kind}: {len(pos) // 3} vertices read back, {len(want[kind + '_pos']) // 3} expected")
        ep = worst(pos, want[kind + "_pos"], diagonal(want[kind + "_pos"]))
        en = worst(nrm, want[kind + "_nrm"], 1.0)
        report.append(f"{kind}: positions {ep:.2e} of the bbox diagonal, normals {en:.2e}")
        if not (ep <= TOL and en <= TOL):
            fail(f"GPU and CPU differ beyond {TOL}: " + "; ".join(report))
    print(f"renderer {f.status.get('data-renderer')}: " + "; ".join(report) + f" (bar {TOL})")
    print("OK")


if __name__ == "__main__":
    main()
