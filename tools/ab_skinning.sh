#!/bin/bash
# Two versions of the skinning kernels timed in one process, so that a change can be measured
# on a shared, noisy machine: copy a is include/ at a git revision, copy b the working tree's
# include/ (or any header tree). Each is compiled in its own ABI namespace (a suffix on
# config.hpp's DUALQUAT_ABI), so both link into one program (tools/ab_skinning/main.cpp).
#   tools/ab_skinning.sh [-b DIR] REV ROUNDS [compiler flags...]   flags default -O2
# e.g. tools/ab_skinning.sh HEAD 10; tools/ab_skinning.sh HEAD 10 -O3 -march=native
# Identical copies measure within about 1 %; a link order or a loop's alignment can move a
# kernel by a few % more (docs/skinning.md).
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
b_dir=$root/include
if [ "${1:-}" = -b ]; then
    b_dir=$(cd "$2" && pwd)
    shift 2
fi
rev=${1:?usage: tools/ab_skinning.sh [-b DIR] REV ROUNDS [flags...]}
rounds=${2:?usage: tools/ab_skinning.sh [-b DIR] REV ROUNDS [flags...]}
shift 2
flags=("$@")
[ ${#flags[@]} -gt 0 ] || flags=(-O2)
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
mkdir -p "$work/a" "$work/b"
git -C "$root" archive "$rev" include | tar -x -C "$work/a"
mkdir -p "$work/b/include"
cp -r "$b_dir/dualquat" "$work/b/include/"
for v in a b; do
    cfg=$work/$v/include/dualquat/config.hpp
    sed -i "s/^#define DUALQUAT_CAT5_(a, b, c, d, e) a##_##b##_##c##_##d##_##e\$/&##_$v/" "$cfg"
    grep -q "##_$v\$" "$cfg" || { echo "ab_skinning: DUALQUAT_CAT5_ not found in $cfg" >&2; exit 1; }
    g++ -std=c++17 "${flags[@]}" -DNDEBUG -DVARIANT=v$v -I "$work/$v/include" \
        -c "$root/tools/ab_skinning/variant.cpp" -o "$work/$v.o" &
done
g++ -std=c++17 "${flags[@]}" -DNDEBUG -I "$work/a/include" -I "$root/bench" \
    -c "$root/tools/ab_skinning/main.cpp" \
    -o "$work/main.o"
wait
g++ "$work/main.o" "$work/a.o" "$work/b.o" -o "$work/ab"
"$work/ab" "$rounds"
