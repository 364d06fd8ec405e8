#!/usr/bin/env python3
"""Checks the SVG of examples/trajectories_svg.cpp: well-formed XML with an <svg> root, and for
every method id given on the command line an origin path (<path class="origin"
data-method="ID">) with enough finite vertices inside the view box.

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
    print(f"OK: {path}: well-formed SVG, {len(paths)} paths, an origin path for each of "
          f"{len(methods)} methods: {' '.join(methods)}")


if __name__ == "__main__":
    main()
