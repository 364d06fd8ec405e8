#!/usr/bin/env python3
"""Issue "Reliability, round 2", item 2: no VEX-encoded (AVX) instruction is reachable from the
baseline (SSE2) translation units of the ABI test program. Disassembles the executable, follows
the calls from the baseline files' functions (abi_test::plain_*, abi_test::default_*)
through every function of the program, transitively (not into the shared libraries), and fails
on any AVX instruction (a v-prefixed mnemonic) met on the way. Without the per-configuration
names the linker keeps one copy of a library function, possibly the -mavx2 file's, and the
baseline code calls it.

The standard library's own inline templates (std::vector<double>'s members, std::upper_bound)
are not followed: every program that compiles them in files with different instruction sets
shares one copy of each, whatever library it uses, and no header can give them other names.
They are counted and listed apart (a note, not a failure).

With --dispatch (the program built optimizing, where GCC builds dispatch at run time,
DUALQUAT_DISPATCH): the dispatch targets (the library's pair_loop_avx512, pair_loop_avx2 and skin_loop_avx512,
called only after the CPU check) are the allowed exception; they are not followed, and the
check fails if none is reachable (the dispatch would be gone)."""
import re
import subprocess
import sys

args = [a for a in sys.argv[1:] if a != "--dispatch"]
dispatch = "--dispatch" in sys.argv[1:]
exe = args[0]
dispatch_targets = set()
out = subprocess.run(["objdump", "-d", "--no-show-raw-insn", "-C", exe], check=True,
                     capture_output=True, text=True).stdout
func = None
funcs = {}
for line in out.splitlines():
    m = re.match(r"^[0-9a-f]+ <(.*)>:$", line)
    if m:
        func = m.group(1)
        funcs[func] = []
    elif func is not None and "\t" in line:
        funcs[func].append(line.split("\t", 1)[1].strip())

def qualified_name(f):
    """The function's own name in a demangled signature: before its parameter list, after its
    return type (angle brackets and parentheses of template arguments skipped)."""
    depth = 0
    start = 0
    for i, ch in enumerate(f):
        if ch in "<(" and not (ch == "(" and depth == 0):
            depth += 1
        elif ch in ">)" and depth > 0:
            depth -= 1
        elif ch == " " and depth == 0:
            start = i + 1
        elif ch == "(" and depth == 0:
            return f[start:i]
    return f[start:]


roots = [f for f in funcs if re.match(r"abi_test::(plain|default)_", f)]
seen = set()
std_seen = set()
stack = list(roots)
bad = []
while stack:
    f = stack.pop()
    if f in seen or f not in funcs:
        continue
    seen.add(f)
    if qualified_name(f).startswith(("std::", "__gnu_cxx::")):
        std_seen.add(f)
        continue
    if dispatch and re.search(r"::(pair_loop|skin_loop)_avx(512|2)<", qualified_name(f) + "<"):
        dispatch_targets.add(f)
        continue
    for ins in funcs[f]:
        parts = ins.split()
        mnemonic = parts[0] if parts else ""
        if mnemonic.startswith("v") and mnemonic not in ("verr", "verw"):
            bad.append(f"{f}: {ins}")
        m = re.search(r"(?:call|jmp)\w*\s+[0-9a-f]+ <(.*)>$", ins)
        if m and "@plt" not in m.group(1):
            target = re.sub(r"\+0x[0-9a-f]+$", "", m.group(1))
            stack.append(target)
print(f"{len(roots)} baseline entry points, {len(seen)} functions reachable from them "
      f"({len(std_seen)} of the standard library, not followed)")
if len(roots) < 5:
    print("FAILED: the baseline entry points are missing")
    sys.exit(1)
if dispatch:
    print(f"{len(dispatch_targets)} dispatch targets reached, not followed")
    if not dispatch_targets:
        print("FAILED: no dispatch target reachable from the baseline code")
        sys.exit(1)
for b in bad[:20]:
    print("FAILED, AVX instruction reachable from baseline code:", b)
sys.exit(1 if bad else 0)
