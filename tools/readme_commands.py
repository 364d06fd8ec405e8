#!/usr/bin/env python3
"""Runs the shell commands of the README, so that they cannot go stale (CTest: readme.commands).

    tools/readme_commands.py [--list] [--keep] README.md

What counts as a command:
- every line of a fenced block marked sh, bash, shell or console ("$ " prompts removed);
- every line of an indented (4-space) code block that starts like a command (see COMMAND);
- every inline `code span` that starts like a command (cmake, ctest, python3, ./..., build/...,
  tools/..., fuzz/..., bench/..., with optional VAR=value prefixes).
Trailing comments ("  # ...") are dropped and backslash continuations joined.

The commands run in order, top to bottom, each in its own bash in one fresh copy of the source
tree (the files git tracks plus the untracked ones it does not ignore; the whole tree outside
build/ when git is missing), as a new user would on a fresh clone. Some are not run, each with
its reason printed:
- `cmake --workflow ...`: CI runs the workflows themselves;
- placeholders (`...`, `<file>`): not a command as written;
- the network (git clone, curl, wget, pip install, apt-get update): nothing is downloaded;
- a display (xdg-open, open, a browser): there is none in CI;
- long or CI-only jobs (tools/static_analysis.sh, fuzzing for more than 120 s).
An `apt-get install` line is checked, not run: it must not start with a bare `sudo` (root
containers and CI images have none: write `$(command -v sudo) apt-get ...` or say it), and
`apt-get -s install PACKAGES` must resolve every package name (offline, against the local
package lists; skipped where apt-get is missing).

A command that uses build/<preset>/.../<name> which the skipped workflows would have built gets
it built first (`cmake --preset <preset>` if needed, `cmake --build build/<preset> --target
<name>`). After the last command, files the commands left outside build/ and install/ fail the
run (a README command must not write into the source tree).

Exit status: 0 all run commands passed, 1 a command failed, 77 (CTest skip) when bash or cmake
is missing.
"""
import os
import pathlib
import re
import shutil
import subprocess
import sys
import tempfile
import time

COMMAND = re.compile(
    r"^(?:[A-Z_][A-Z0-9_]*=\S*\s+)*(?:cmake|ctest|python3|\./\S+|build/\S+|tools/\S+|fuzz/\S+|"
    r"bench/\S+|sudo|apt-get|apt|git|xdg-open)(?:\s|$)")
FENCE = re.compile(r"^(\s*)(```+|~~~+)\s*([\w+-]*)")
SHELL_FENCES = {"sh", "bash", "shell", "console", "shell-session"}
TIMEOUT_S = 1200  # per command


def strip_comment(line):
    """The line without a trailing ' # comment' outside quotes."""
    quote = None
    for i, c in enumerate(line):
        if quote:
            if c == quote:
                quote = None
        elif c in "'\"":
            quote = c
        elif c == "#" and (i == 0 or line[i - 1].isspace()):
            return line[:i].rstrip()
    return line.rstrip()


def extract(text):
    """[(line number, command, where)] in document order."""
    found, lines = [], text.splitlines()
    i, in_fence, fence, lang, prev_blank = 0, False, "", "", True
    pending = ""
    while i < len(lines):
        raw = lines[i]
        m = FENCE.match(raw)
        if m and not in_fence:
            in_fence, fence, lang = True, m.group(2), m.group(3).lower()
            i += 1
            continue
        if in_fence:
            if raw.strip().startswith(fence[:3]) and raw.strip().strip(fence[0]) == "":
                in_fence = False
            elif lang in SHELL_FENCES:
                line = raw.strip()
                if lang in ("console", "shell-session"):
                    if not line.startswith("$ "):
                        i += 1
                        continue
                    line = line[2:]
                line = strip_comment(line)
                if line.endswith("\\"):
                    pending += line[:-1] + " "
                elif line or pending:
                    found.append((i + 1, (pending + line).strip(), "block"))
                    pending = ""
            i += 1
            continue
        if raw.startswith("    ") and prev_blank and raw.strip():
            # an indented code block: starts after a blank line, not in a list item
            block_start = i
            while i < len(lines) and (lines[i].startswith("    ") or not lines[i].strip()):
                line = strip_comment(lines[i].strip())
                if COMMAND.match(line):
                    found.append((i + 1, line, "indented"))
                i += 1
            if i == block_start:
                i += 1
            prev_blank = False
            continue
        for span in re.findall(r"(?<!`)`([^`]+)`(?!`)", raw):
            span = span.strip()
            if COMMAND.match(span) and (" " in span or span.endswith((".sh", ".py"))):
                found.append((i + 1, span, "inline"))
        prev_blank = raw.strip() == ""
        i += 1
    return found


def classify(cmd):
    """(action, reason): action is run, apt or skip."""
    if re.search(r"\bcmake\s+--workflow\b", cmd):
        return "skip", "a workflow: CI runs it"
    if re.search(r"\.\.\.|\u2026|<[\w .-]+>", cmd):
        return "skip", "has a placeholder"
    if re.search(r"\b(apt-get|apt)\s+(-\S+\s+)*install\b", cmd):
        return "apt", "checked offline (names resolve, no bare sudo), not run"
    if re.search(r"\b(git\s+(clone|fetch|pull)|curl|wget|pip3?\s+install|apt-get\s+update)\b", cmd):
        return "skip", "needs the network"
    if re.search(r"(^|[;&|]\s*)(xdg-open|open|sensible-browser|firefox)\b", cmd):
        return "skip", "needs a display"
    if "tools/static_analysis.sh" in cmd:
        return "skip", "CI-only job (minutes of clang-tidy): CI runs it"
    m = re.search(r"-max_total_time=(\d+)", cmd)
    if m and int(m.group(1)) > 120:
        return "skip", f"a long run ({m.group(1)} s)"
    return "run", ""


def source_files(root):
    try:
        out = subprocess.run(["git", "ls-files", "-z", "--cached", "--others", "--exclude-standard"],
                             cwd=root, capture_output=True, check=True).stdout
        return [f for f in out.decode().split("\0") if f]
    except (OSError, subprocess.CalledProcessError):
        return [str(p.relative_to(root)) for p in root.rglob("*")
                if p.is_file() and p.relative_to(root).parts[0] not in ("build", "install", ".git")]


def copy_tree(root, dest):
    """A fresh copy; a git repository of its own (one commit) when git is there, like a clone:
    scripts that ask git for the file list work, and `git status` shows what the commands left."""
    for rel in source_files(root):
        src = root / rel
        if not src.is_file():  # deleted in the work tree, not yet in git
            continue
        (dest / rel).parent.mkdir(parents=True, exist_ok=True)
        shutil.copy2(src, dest / rel)
    if shutil.which("git"):
        for cmd in (["git", "init", "-q"], ["git", "add", "-A"],
                    ["git", "-c", "user.name=readme", "-c", "user.email=readme@invalid", "commit",
                     "-qm", "copy of the source tree"]):
            subprocess.run(cmd, cwd=dest, check=True, capture_output=True)


def build_missing(cmd, tree):
    """Builds build/<preset>/.../<name> paths the command uses and the workflows would have built."""
    for m in re.finditer(r"(?:\./)?build/([\w-]+)/((?:[\w.-]+/)*)([\w.-]+)", cmd):
        preset, name = m.group(1), m.group(3)
        path = tree / "build" / preset / m.group(2) / name
        if path.exists() or "." in name:
            continue
        steps = []
        if not (tree / "build" / preset / "CMakeCache.txt").exists():
            steps.append(["cmake", "--preset", preset])
        steps.append(["cmake", "--build", f"build/{preset}", "--target", name])
        for s in steps:
            print(f"      (first, what a skipped workflow builds: {' '.join(s)})", flush=True)
            r = subprocess.run(s, cwd=tree, capture_output=True, text=True)
            if r.returncode != 0:
                return f"{' '.join(s)} failed:\n{(r.stdout + r.stderr)[-3000:]}"
    return None


def check_apt(cmd):
    errors = []
    if re.match(r"^\s*sudo\s", cmd):
        errors.append("starts with a bare `sudo`, which fails where there is none (root "
                      "containers, CI images): write `$(command -v sudo) apt-get ...` or say it")
    m = re.search(r"\b(?:apt-get|apt)\s+((?:-\S+\s+)*)install\s+(.*)", cmd)
    pkgs = [p for p in re.split(r"\s+", m.group(2).split("&&")[0].split(";")[0]) if p and not p.startswith("-")]
    if not shutil.which("apt-get"):
        print("      (apt-get not found: the package names are not checked)")
    else:
        r = subprocess.run(["apt-get", "-s", "-qq", "install", *pkgs], capture_output=True,
                           text=True)
        if r.returncode != 0:
            errors.append(f"apt-get -s install {' '.join(pkgs)}: "
                          f"{(r.stdout + r.stderr).strip()[-1500:]}")
        else:
            print(f"      ({len(pkgs)} package names resolve: {' '.join(pkgs)})")
    return "; ".join(errors) if errors else None


def main(argv):
    args = [a for a in argv if not a.startswith("--")]
    if len(args) != 1:
        sys.exit(__doc__)
    readme = pathlib.Path(args[0]).resolve()
    commands = extract(readme.read_text("utf-8"))
    plan = [(n, c, w, *classify(c)) for n, c, w in commands]
    if "--list" in argv:
        for n, c, w, action, reason in plan:
            print(f"{readme.name}:{n} [{w}] {action.upper():4} {c}" + (f"   ({reason})" if reason else ""))
        return 0
    for tool in ("bash", "cmake"):
        if not shutil.which(tool):
            print(f"SKIP: {tool} not found")
            return 77

    root = readme.parent
    tmp = pathlib.Path(tempfile.mkdtemp(prefix="dq-readme-"))
    tree = tmp / root.name
    copy_tree(root, tree)
    before = set(source_files(tree))
    print(f"{len(plan)} commands in {readme.name}; running in a fresh copy: {tree}", flush=True)
    failures, ran, skipped = [], 0, 0
    for n, cmd, where, action, reason in plan:
        head = f"{readme.name}:{n} [{where}]"
        if action == "skip":
            skipped += 1
            print(f"SKIP {head} {cmd}\n      ({reason})", flush=True)
            continue
        print(f"RUN  {head} {cmd}", flush=True)
        t0 = time.time()
        if action == "apt":
            error = check_apt(cmd)
        else:
            error = build_missing(cmd, tree)
            if error is None:
                try:
                    r = subprocess.run(["bash", "-c", "set -o pipefail; " + cmd], cwd=tree,
                                       capture_output=True, text=True, timeout=TIMEOUT_S)
                    out = (r.stdout + r.stderr).strip()
                    print("      | " + "\n      | ".join(out.splitlines()[-6:]) if out else "", flush=True)
                    if r.returncode != 0:
                        error = f"exit status {r.returncode}:\n{out[-3000:]}"
                except subprocess.TimeoutExpired:
                    error = f"did not finish in {TIMEOUT_S} s"
        ran += 1
        if error:
            failures.append(f"{head} {cmd}: {error}")
            print(f"FAIL {head}: {error}", flush=True)
        else:
            print(f"  ok ({time.time() - t0:.0f} s)", flush=True)
    # Files the commands left in the source tree (outside the build and install trees, which
    # .gitignore names): new files, as `git status` would show them after a fresh clone.
    after = set(source_files(tree))
    left = sorted(f for f in after - before if f.split("/")[0] not in ("build", "install"))
    if left:
        failures.append("files written into the source tree: " + ", ".join(left))
        print("FAIL the commands left files in the source tree: " + ", ".join(left))
    if "--keep" not in argv:
        shutil.rmtree(tmp, ignore_errors=True)
    print(f"\n{ran} run, {skipped} skipped, {len(failures)} failed")
    for f in failures:
        print("  " + f.splitlines()[0])
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
