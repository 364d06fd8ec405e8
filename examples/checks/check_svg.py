#!/usr/bin/env python3
"""Checks the SVG of examples/trajectories_svg.cpp: well-formed XML with an <svg> root, and for
every method id given on the command line an origin path (<path class="origin"
data-method="ID">) with enough finite vertices inside the view box.

Text legibility, from estimated bounding boxes (font size and text-anchor from the <style>
classes; width 0.6 em a character, which over-estimates Helvetica's average 0.55 em; height
from 0.8 em above the baseline to 0.2 em below):
- no two text boxes overlap;
- no drawn element covers a text box: no vertex of a path, no point of a line (sampled), no
  circle centre inside one, except the background grid and axis strokes.

usage: check_svg.py FILE.svg METHOD_ID...
"""
import math
import re
import sys
import xml.etree.ElementTree as ET

SVG = "{http://www.w3.org/2000/svg}"
MIN_VERTICES = 20


def fail(msg):
    print("FAIL: " + msg)
    sys.exit(1)


BACKGROUND = {"axis", "grid", "zero", "plot", "panel"}
EM_WIDTH, ASCENT, DESCENT = 0.6, 0.8, 0.2


def css_rules(root):
    """{class: {property: value}} from the <style> element (simple .a,.b{...} rules)."""
    rules = {}
    for style in root.iter(SVG + "style"):
        for sel, body in re.findall(r"([^{}]+)\{([^}]*)\}", style.text or ""):
            props = dict(kv.split(":", 1) for kv in body.split(";") if ":" in kv)
            for one in sel.split(","):
                one = one.strip()
                if re.fullmatch(r"\.[\w-]+", one):
                    rules.setdefault(one[1:], {}).update(props)
    return rules


def text_boxes(root, rules):
    boxes = []
    for t in root.iter(SVG + "text"):
        props = {}
        for c in t.get("class", "").split():
            props.update(rules.get(c, {}))
        size = float(re.match(r"[\d.]+", props.get("font-size", "16px")).group())
        anchor = t.get("text-anchor", props.get("text-anchor", "start"))
        content = "".join(t.itertext())
        w = EM_WIDTH * size * len(content)
        x, y = float(t.get("x")), float(t.get("y"))
        x0 = x - w / 2 if anchor == "middle" else x - w if anchor == "end" else x
        boxes.append((content, (x0, y - ASCENT * size, x0 + w, y + DESCENT * size)))
    return boxes


def drawn_points(root):
    """(what, x, y) for every path vertex, sampled line point and circle centre, background
    strokes excluded."""
    pts = []
    number = r"[-+]?(?:\d+\.?\d*|\.\d+)(?:[eE][-+]?\d+)?"
    for e in root.iter():
        cls = set(e.get("class", "").split())
        if cls & BACKGROUND:
            continue
        what = f"{e.tag.replace(SVG, '')} {' '.join(sorted(cls))} {e.get('data-method', '')}".strip()
        if e.tag == SVG + "path":
            nums = [float(v) for v in re.findall(number, e.get("d", ""))]
            pts += [(what, x, y) for x, y in zip(nums[0::2], nums[1::2])]
        elif e.tag == SVG + "line":
            x1, y1, x2, y2 = (float(e.get(k)) for k in ("x1", "y1", "x2", "y2"))
            pts += [(what, x1 + (x2 - x1) * i / 16, y1 + (y2 - y1) * i / 16) for i in range(17)]
        elif e.tag == SVG + "circle":
            pts.append((what, float(e.get("cx")), float(e.get("cy"))))
    return pts


def check_text(root):
    boxes = text_boxes(root, css_rules(root))
    problems = []
    for i, (ta, a) in enumerate(boxes):
        for tb, b in boxes[i + 1:]:
            if a[0] < b[2] and b[0] < a[2] and a[1] < b[3] and b[1] < a[3]:
                problems.append(f"text '{ta}' overlaps text '{tb}'")
    for what, x, y in drawn_points(root):
        for t, (x0, y0, x1, y1) in boxes:
            if x0 < x < x1 and y0 < y < y1:
                problems.append(f"{what} at ({x:.1f}, {y:.1f}) covers text '{t}'")
    if problems:
        fail(f"{len(problems)} legibility problems, e.g.:\n  " + "\n  ".join(problems[:15]))
    return len(boxes)


def main():
    if len(sys.argv) < 3:
        fail("usage: check_svg.py FILE.svg METHOD_ID...")
    path, methods = sys.argv[1], sys.argv[2:]
    try:
        root = ET.parse(path).getroot()  # raises on malformed XML
    except (ET.ParseError, OSError) as e:
        fail(f"{path}: not well-formed: {e}")
    if root.tag != SVG + "svg":
        fail(f"{path}: the root element is {root.tag}, not svg")
    x0, y0, w, h = (float(v) for v in root.get("viewBox", "").split())
    paths = root.findall(f".//{SVG}path")
    for m in methods:
        found = [p for p in paths if p.get("data-method") == m and "origin" in p.get("class", "").split()]
        if not found:
            fail(f"no origin path for method '{m}'")
        for p in found:
            nums = [float(v) for v in re.findall(r"[-+]?(?:\d+\.?\d*|\.\d+)(?:[eE][-+]?\d+)?|nan|inf", p.get("d", ""))]
            if len(nums) < 2 * MIN_VERTICES or len(nums) % 2:
                fail(f"method '{m}': path has {len(nums) // 2} vertices, expected >= {MIN_VERTICES}")
            if not all(math.isfinite(v) for v in nums):
                fail(f"method '{m}': path has a non-finite coordinate")
            xs, ys = nums[0::2], nums[1::2]
            if min(xs) < x0 or max(xs) > x0 + w or min(ys) < y0 or max(ys) > y0 + h:
                fail(f"method '{m}': path leaves the view box")
    n_text = check_text(root)
    print(f"OK: {path}: well-formed SVG, {len(paths)} paths, an origin path for each of "
          f"{len(methods)} methods: {' '.join(methods)}; {n_text} text boxes, none overlapping "
          f"another or covered by a drawn element")


if __name__ == "__main__":
    main()
