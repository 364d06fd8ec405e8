#!/usr/bin/env python3
"""Loads the page of examples/interactive.cpp in headless Chromium and checks that it drew.

1. --dump-dom of PAGE#selftest (the page then draws every method at every beta and every 5th t,
   in both views): the element #status must end with data-state="drawn" and
   data-selftest="passed". The page sets them only after a draw completed, and its window
   'error' handler sets data-state="error"; uncaught errors in Chromium's console log fail too.
2. --screenshot of PAGE (same window size): inside the canvas (its rectangle is reported in
   #status data-canvas) the PNG must not be blank: many distinct colours, and every method
   colour of the page's data on at least MIN_PIXELS pixels (so the canvas itself drew them).
3. At a NARROW window (800 px wide): no horizontal overflow (the page's scrollWidth, reported
   in #status data-scroll-width, at most its clientWidth), and every row of the pose table
   (#readout, from the dumped DOM) has as many cells as its header row (colspan counted); a
   second screenshot, SCREENSHOT with "-800" before the suffix.

Exit 77 (CTest SKIP_RETURN_CODE) when no Chromium is found: set DUALQUAT_CHROMIUM to its path,
or install it (Debian: apt-get install chromium).

usage: check_html.py PAGE.html SCREENSHOT.png
"""
import html.parser
import os
import pathlib
import re
import shutil
import struct
import subprocess
import sys
import tempfile
import zlib

SKIP = 77
TIMEOUT_S = 120
WINDOW = "1280,800"
NARROW = "800,1000"
MIN_COLOURS = 64
MIN_PIXELS = 40
FLAGS = ["--headless", "--no-sandbox", "--disable-gpu", "--disable-background-networking",
         "--disable-component-update", "--disable-sync", "--no-first-run", "--disable-quic",
         "--disable-dev-shm-usage", "--hide-scrollbars", "--enable-logging=stderr", "--v=0"]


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


def run_chromium(chromium, args):
    with tempfile.TemporaryDirectory(prefix="dq-chromium-") as profile:
        cmd = [chromium, *FLAGS, f"--user-data-dir={profile}", *args]
        try:
            r = subprocess.run(cmd, capture_output=True, text=True, timeout=TIMEOUT_S)
        except subprocess.TimeoutExpired:
            fail(f"chromium did not finish in {TIMEOUT_S} s: {' '.join(cmd)}")
        except OSError as e:
            fail(f"cannot run {chromium}: {e}")
    console = [line for line in r.stderr.splitlines() if ":CONSOLE" in line]
    errors = [line for line in console if "Uncaught" in line or "Error" in line]
    if errors:
        fail("script errors in the console:\n  " + "\n  ".join(errors))
    if r.returncode != 0:
        fail(f"chromium exited with {r.returncode}:\n{r.stderr[-2000:]}")
    return r.stdout, console


class StatusFinder(html.parser.HTMLParser):
    """The attributes of the element with id="status" in the dumped DOM (script text is not
    markup to the parser, so the page's source cannot fake the marker)."""

    def __init__(self):
        super().__init__()
        self.status = None

    def handle_starttag(self, tag, attrs):
        a = dict(attrs)
        if a.get("id") == "status":
            self.status = a


class TableRows(html.parser.HTMLParser):
    """Cell counts (colspan included) of each row of the table with id="readout"."""

    def __init__(self):
        super().__init__()
        self.depth, self.rows = 0, []

    def handle_starttag(self, tag, attrs):
        a = dict(attrs)
        if tag == "table" and a.get("id") == "readout":
            self.depth = 1
        elif tag == "table" and self.depth:
            self.depth += 1
        elif self.depth == 1 and tag == "tr":
            self.rows.append(0)
        elif self.depth == 1 and tag in ("td", "th") and self.rows:
            self.rows[-1] += int(a.get("colspan") or 1)

    def handle_endtag(self, tag):
        if tag == "table" and self.depth:
            self.depth -= 1


def png_pixels(data):
    """(width, height, list of RGB tuples) of an 8-bit, non-interlaced RGB or RGBA PNG."""
    if data[:8] != b"\x89PNG\r\n\x1a\n":
        fail("the screenshot is not a PNG")
    pos, idat, header = 8, b"", None
    while pos < len(data):
        (n,), kind = struct.unpack(">I", data[pos:pos + 4]), data[pos + 4:pos + 8]
        body = data[pos + 8:pos + 8 + n]
        pos += 12 + n
        if kind == b"IHDR":
            header = struct.unpack(">IIBBBBB", body)
        elif kind == b"IDAT":
            idat += body
    if header is None:
        fail("PNG without IHDR")
    w, h, depth, ctype, _, _, interlace = header
    if depth != 8 or ctype not in (2, 6) or interlace:
        fail(f"unsupported PNG format (depth {depth}, colour type {ctype}, interlace {interlace})")
    bpp = 3 if ctype == 2 else 4
    raw, stride = zlib.decompress(idat), w * bpp
    prev, pixels, i = bytearray(stride), [], 0
    for _ in range(h):
        f, line = raw[i], bytearray(raw[i + 1:i + 1 + stride])
        i += 1 + stride
        for x in range(stride):  # undo the row filter (PNG spec, section 9)
            a = line[x - bpp] if x >= bpp else 0
            b = prev[x]
            c = prev[x - bpp] if x >= bpp else 0
            if f == 1:
                line[x] = (line[x] + a) & 255
            elif f == 2:
                line[x] = (line[x] + b) & 255
            elif f == 3:
                line[x] = (line[x] + (a + b) // 2) & 255
            elif f == 4:
                p = a + b - c
                pa, pb, pc = abs(p - a), abs(p - b), abs(p - c)
                line[x] = (line[x] + (a if pa <= pb and pa <= pc else b if pb <= pc else c)) & 255
        pixels.extend(tuple(line[x:x + 3]) for x in range(0, stride, bpp))
        prev = line
    return w, h, pixels


def main():
    if len(sys.argv) != 3:
        fail("usage: check_html.py PAGE.html SCREENSHOT.png")
    page, shot = pathlib.Path(sys.argv[1]).resolve(), pathlib.Path(sys.argv[2]).resolve()
    chromium = find_chromium()
    if chromium is None:
        print("SKIP: chromium not found (install it, e.g. apt-get install chromium, or set "
              "DUALQUAT_CHROMIUM); the interactive page was written but not loaded")
        sys.exit(SKIP)
    if not page.is_file():
        fail(f"{page} does not exist (the example did not run?)")
    url = page.as_uri()

    dom, console = run_chromium(chromium, ["--dump-dom", f"--window-size={WINDOW}", url + "#selftest"])
    finder = StatusFinder()
    finder.feed(dom)
    st = finder.status
    if st is None:
        fail("no #status element in the dumped DOM")
    if st.get("data-state") != "drawn" or st.get("data-selftest") != "passed":
        fail(f"the page did not finish drawing: #status attributes {st}")
    print(f"DOM: #status data-state={st['data-state']} data-selftest={st['data-selftest']} "
          f"data-draws={st.get('data-draws')}; {len(console)} console messages, no errors")

    shot.unlink(missing_ok=True)
    run_chromium(chromium, [f"--screenshot={shot}", f"--window-size={WINDOW}", url])
    if not shot.is_file():
        fail("chromium wrote no screenshot")
    w, h, pixels = png_pixels(shot.read_bytes())
    try:
        cx, cy, cw, ch = (int(v) for v in st.get("data-canvas", "").split(","))
    except ValueError:
        fail(f"#status has no canvas rectangle: {st}")
    if cw <= 0 or ch <= 0 or cx < 0 or cy < 0 or cx + cw > w or cy + ch > h:
        fail(f"canvas rectangle {cx},{cy},{cw},{ch} is not inside the {w}x{h} screenshot")
    counts = {}
    for y in range(cy, cy + ch):
        for p in pixels[y * w + cx:y * w + cx + cw]:
            counts[p] = counts.get(p, 0) + 1
    colours = sorted(set(re.findall(r'"color":"#([0-9a-fA-F]{6})"', page.read_text("utf-8"))))
    if not colours:
        fail("no method colours found in the page's data")
    missing = []
    for c in colours:
        rgb = tuple(int(c[k:k + 2], 16) for k in (0, 2, 4))
        if counts.get(rgb, 0) < MIN_PIXELS:
            missing.append(f"#{c} ({counts.get(rgb, 0)} px)")
    if len(counts) < MIN_COLOURS or missing:
        fail(f"blank or incomplete screenshot: {len(counts)} distinct colours (need "
             f"{MIN_COLOURS}); method colours under {MIN_PIXELS} px: {missing}")
    print(f"screenshot {shot.name}: {w}x{h}; in the canvas ({cw}x{ch} at {cx},{cy}) "
          f"{len(counts)} distinct colours and every method colour "
          f"({', '.join('#' + c for c in colours)}) on >= {MIN_PIXELS} px")

    # 3. the narrow window
    dom, _ = run_chromium(chromium, ["--dump-dom", f"--window-size={NARROW}", url])
    finder = StatusFinder()
    finder.feed(dom)
    st = finder.status or {}
    if st.get("data-state") != "drawn":
        fail(f"at {NARROW}: the page did not draw: #status attributes {st}")
    try:
        scroll, client = int(st["data-scroll-width"]), int(st["data-client-width"])
    except (KeyError, ValueError):
        fail(f"at {NARROW}: #status reports no scroll/client width: {st}")
    if scroll > client:
        fail(f"at {NARROW}: horizontal overflow, scrollWidth {scroll} > clientWidth {client}")
    table = TableRows()
    table.feed(dom)
    if len(table.rows) < 2:
        fail(f"the pose table has {len(table.rows)} rows")
    bad = [i for i, n in enumerate(table.rows) if n != table.rows[0]]
    if bad:
        fail(f"pose table rows {bad} have {[table.rows[i] for i in bad]} cells, the header "
             f"{table.rows[0]}")
    narrow_shot = shot.with_name(shot.stem + "-800" + shot.suffix)
    narrow_shot.unlink(missing_ok=True)
    run_chromium(chromium, [f"--screenshot={narrow_shot}", f"--window-size={NARROW}", url])
    if not narrow_shot.is_file():
        fail("chromium wrote no narrow screenshot")
    print(f"at {NARROW}: scrollWidth {scroll} <= clientWidth {client}; pose table: "
          f"{len(table.rows)} rows of {table.rows[0]} cells; screenshot {narrow_shot.name}")
    print("OK")


if __name__ == "__main__":
    main()
