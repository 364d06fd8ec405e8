#!/usr/bin/env bash
# The SIMD spike (README.md): patches a copy of the headers (wider_than_target.patch), builds
# dispatch_probe.cpp with g++ and clang++ at -O2 (baseline SSE2) and -O2 -march=native, runs
# each; then xsimd_probe.cpp (libxsimd-dev) at both flag sets and hwy_probe.cpp (libhwy-dev,
# static and dynamic dispatch) at -O2, with the unpatched headers. Not part of the CMake build or
# CI.
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cp -r "$here/../../include" "$work/include"
patch -s -d "$work" -p1 < "$here/wider_than_target.patch"
lscpu | grep -E 'Model name|CPU family|^Model:' || true
for cxx in g++ clang++; do
    for flags in "-O2" "-O2 -march=native"; do
        # -Wno-psabi: the fixup function (out of line, baseline ISA) takes 32/64-byte packs.
        # shellcheck disable=SC2086
        "$cxx" -std=c++17 $flags -DNDEBUG -Wno-psabi -I"$work/include" "$here/dispatch_probe.cpp" \
            -o "$work/probe"
        echo "== $cxx $flags"
        "$work/probe"
    done
done
if [[ -f /usr/include/xsimd/xsimd.hpp ]]; then
    for flags in "-O2" "-O2 -march=native"; do
        # shellcheck disable=SC2086
        g++ -std=c++17 $flags -DNDEBUG -I"$here/../../include" -I"$here" "$here/xsimd_probe.cpp" \
            -o "$work/xsimd_probe"
        echo "== xsimd, g++ $flags"
        "$work/xsimd_probe"
    done
else
    echo "== xsimd: not installed (apt-get install libxsimd-dev)"
fi
if [[ -f /usr/include/hwy/highway.h ]]; then
    g++ -std=c++17 -O2 -DNDEBUG -I"$here/../../include" -I"$here" "$here/hwy_probe.cpp" \
        -o "$work/hwy_probe" -lhwy
    echo "== highway, g++ -O2"
    "$work/hwy_probe"
else
    echo "== highway: not installed (apt-get install libhwy-dev)"
fi
