#!/usr/bin/env python3
"""The README's function table is complete: every function declared at namespace scope in
include/dualquat/*.hpp outside namespace detail (operators aside: the table writes them as
expressions) appears in the README section of its header as `name(`. Exit 1 with the missing
names. Run from the repository root: tools/check_function_table.py [README.md]."""
import pathlib
import re
import sys

root = pathlib.Path(__file__).resolve().parent.parent
readme = (root / (sys.argv[1] if len(sys.argv) > 1 else "README.md")).read_text()


def public_functions(text):
    # Drop the detail namespaces (the headers close them with "}  // namespace detail").
    text = re.sub(r"namespace detail \{.*?\}  // namespace detail", "", text, flags=re.S)
    text = re.sub(r"//[^\n]*", "", text)  # comments
    names = set()
    lines = text.split("\n")
    for i, line in enumerate(lines):
        if line.startswith((" ", "\t", "#")) or "(" not in line or line.rstrip().endswith("\\"):
            continue
        prev = lines[i - 1] if i > 0 else ""
        if not (prev.startswith("template <") or line.startswith("[[nodiscard]]")):
            continue
        head = line.split("(", 1)[0]
        if "operator" in head or "static_assert" in head:
            continue
        m = re.search(r"([A-Za-z_]\w*)\s*$", head)
        if m and len(m.group(1)) > 1 and m.group(1) not in ("DUALQUAT_INLINE", "constexpr", "inline"):
            names.add(m.group(1))
    return names


sections = {}
for m in re.finditer(r"\*\*`([a-z_0-9]+\.hpp)`\*\*(.*?)(?=\*\*`[a-z_0-9]+\.hpp`\*\*|\n## )", readme, re.S):
    sections[m.group(1)] = sections.get(m.group(1), "") + m.group(2)

missing = []
count = 0
for header in sorted((root / "include" / "dualquat").glob("*.hpp")):
    names = public_functions(header.read_text())
    count += len(names)
    section = sections.get(header.name)
    for name in sorted(names):
        if section is None or not re.search(r"`[^`]*\b" + re.escape(name) + r"\b", section):
            missing.append(f"{header.name}: {name}")
print(f"{count} public functions in {len(list((root / 'include' / 'dualquat').glob('*.hpp')))} headers; "
      f"{len(missing)} missing from the README's function table")
for m in missing:
    print("  missing:", m)
sys.exit(1 if missing else 0)
