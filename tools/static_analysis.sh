#!/usr/bin/env bash
# Static analysis: clang-tidy (.clang-tidy files, run-clang-tidy over compile_commands.json) and
# cppcheck, over include/, tests/, bench/, examples/ and fuzz/. Fails on any finding: the gate is
# zero findings (clang-tidy: WarningsAsErrors '*'; cppcheck: --error-exitcode=1), so a new
# finding fails CI. Exclusions are in the .clang-tidy files and below, each with its reason.
#
#   tools/static_analysis.sh [BUILD_DIR]    default build/dev; configured here if needed
#                                           (configure only: nothing is compiled)
# Environment: CLANG_TIDY (clang-tidy), RUN_CLANG_TIDY (run-clang-tidy), CPPCHECK (cppcheck),
# DUALQUAT_JOBS (nproc).
set -euo pipefail
cd "$(dirname "$0")/.."
root="$(pwd)"
build="${1:-build/dev}"
jobs="${DUALQUAT_JOBS:-$(nproc)}"
clang_tidy="${CLANG_TIDY:-clang-tidy}"
run_clang_tidy="${RUN_CLANG_TIDY:-run-clang-tidy}"
cppcheck="${CPPCHECK:-cppcheck}"
out="build/static-analysis"
mkdir -p "$out"

if [[ ! -f "$build/compile_commands.json" ]]; then
    cmake --preset dev -B "$build" >/dev/null
fi

# The fuzz targets are built by fuzz/fuzz.sh, not CMake: a compilation database of their own
# (without -fsanitize=fuzzer, which analysis does not need).
mkdir -p "$out/fuzz"
python3 - "$root" "$out/fuzz/compile_commands.json" <<'PY'
import glob, json, os, sys
root, dest = sys.argv[1], sys.argv[2]
entries = []
for src in sorted(glob.glob(os.path.join(root, "fuzz", "fuzz_*.cpp"))):
    defs = ["-DDUALQUAT_DISABLE_ASSERTS"] if os.path.basename(src) == "fuzz_raw.cpp" else []
    entries.append({"directory": root, "file": src,
                    "arguments": ["clang++", "-std=c++17", "-Iinclude", *defs, "-c", src]})
with open(dest, "w") as f:
    json.dump(entries, f, indent=1)
PY

status=0

tidy() {  # tidy <database dir> <file regex> <log>
    if ! "$run_clang_tidy" -clang-tidy-binary "$(command -v "$clang_tidy")" -j "$jobs" -quiet \
        -p "$1" -extra-arg=-fno-color-diagnostics "$2" >"$3" 2>&1 ||
        grep -qE '(warning|error): ' "$3"; then
        sed 's/\x1b\[[0-9;]*m//g' "$3" | grep -E '(warning|error): ' | sort -u
        echo "clang-tidy: findings above (full log: $3)"
        status=1
    fi
}
echo "clang-tidy ($("$clang_tidy" --version | grep -o 'version [0-9.]*')) over $build and fuzz/"
tidy "$build" "$root/(include|tests|bench|examples)/|$root/$build/tests/header_check/" \
    "$out/clang-tidy.log"
tidy "$out/fuzz" "$root/fuzz/" "$out/clang-tidy-fuzz.log"
[[ $status -eq 0 ]] && echo "clang-tidy: no findings"

# cppcheck. Suppressed, each for a reason:
# - missingIncludeSystem: standard and third-party headers are not cppcheck's to find.
# - useStlAlgorithm: advice to replace short raw loops (over 4 or 8 components) by algorithms.
# - unusedStructMember: false positives on aggregates read through map iterators
#   (tests/test_reference.cpp Arity).
# - passedByValue in tests/support: the long-double reference vectors are small aggregates
#   passed by value on purpose (value semantics in the reference formulas).
# - returnDanglingLifetime in tests/support/test_support.hpp: doctest::String copies the
#   characters of os.str().c_str() before the temporary dies (false positive).
# - internalAstError in tests/support/test_support.hpp: cppcheck 2.10 cannot parse the variable
#   template is_float_v (its own parser limit, not a finding).
# - passedByValue in include/dualquat/skinning.hpp: the skinning loops take the stream structs
#   by value on purpose (a stream read through a reference is reloaded after every output store,
#   which may alias it; said beside the loops).
# - noExplicitConstructor in include/dualquat/config.hpp: detail::ScalarArg (scalar_t) converts
#   implicitly by design (any arithmetic argument; clang-tidy's NOLINT says so beside it).
# GLM_VERSION: GLM is a system header cppcheck does not read; without it dualquat/glm.hpp's
# version guard (#error) would stop every translation unit that includes the adapter.
cppcheck_args=(--enable=warning,style,performance,portability --inline-suppr --error-exitcode=1
    -q -j "$jobs" -DGLM_VERSION=999 --suppress=missingIncludeSystem --suppress=useStlAlgorithm
    --suppress=unusedStructMember "--suppress=passedByValue:*tests/support/*"
    "--suppress=passedByValue:*include/dualquat/skinning.hpp"
    "--suppress=noExplicitConstructor:*include/dualquat/config.hpp"
    "--suppress=returnDanglingLifetime:*tests/support/test_support.hpp"
    "--suppress=internalAstError:*tests/support/test_support.hpp"
    --template='{file}:{line}: {severity}: {message} [{id}]')
echo "cppcheck ($("$cppcheck" --version)) over $build and fuzz/"
for db in "$build/compile_commands.json" "$out/fuzz/compile_commands.json"; do
    if ! "$cppcheck" --project="$db" "${cppcheck_args[@]}" 2>"$out/cppcheck.log" ||
        [[ -s "$out/cppcheck.log" ]]; then
        sort -u "$out/cppcheck.log"
        echo "cppcheck: findings above ($db)"
        status=1
    fi
done
[[ $status -eq 0 ]] && echo "cppcheck: no findings"
exit "$status"
