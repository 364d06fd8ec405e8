#!/usr/bin/env bash
# Compile time of a user's translation unit: <dualquat/dualquat.hpp> (or another header) and one
# sclerp, against the same TU with GLM's dual quaternion (gtx/dual_quaternion.hpp, one lerp), the
# two compiled alternately, user CPU seconds of `g++ -std=c++17 -O2 -c`, medians.
# Usage: tools/compile_time.sh [runs (default 15)] [header (default dualquat.hpp)]
# Environment: CXX (default g++). Timings only, never a test: run it on a quiet machine.
set -euo pipefail
cd "$(dirname "$0")/.."
runs="${1:-15}"
header="${2:-dualquat.hpp}"
cxx="${CXX:-g++}"
dir="$(mktemp -d)"
trap 'rm -rf "$dir"' EXIT
cat >"$dir/dq.cpp" <<CPP
#include <dualquat/${header}>
dualquat::DualQuaternion<float> f(const dualquat::DualQuaternion<float>& a,
                                  const dualquat::DualQuaternion<float>& b, float t) {
    return dualquat::sclerp(a, b, t);
}
CPP
cat >"$dir/glm.cpp" <<CPP
#define GLM_ENABLE_EXPERIMENTAL
#include <glm/gtx/dual_quaternion.hpp>
glm::fdualquat f(const glm::fdualquat& a, const glm::fdualquat& b, float t) {
    return glm::normalize(glm::lerp(a, b, t));
}
CPP
for ((i = 0; i < runs; ++i)); do
    for tu in dq glm; do
        /usr/bin/time -f "$tu %U" -a -o "$dir/times" \
            "$cxx" -std=c++17 -O2 -Iinclude -c "$dir/$tu.cpp" -o /dev/null
    done
done
median() { grep "^$1 " "$dir/times" | awk '{print $2}' | sort -n | awk '{a[NR] = $1} END {print a[int((NR + 1) / 2)]}'; }
dq="$(median dq)"
glm="$(median glm)"
echo "compile time, $("$cxx" --version | head -n 1), -std=c++17 -O2 -c, median of $runs (user s):"
echo "  <dualquat/${header}> + sclerp: $dq"
echo "  <glm/gtx/dual_quaternion.hpp> + normalize(lerp): $glm"
awk -v a="$dq" -v b="$glm" 'BEGIN { if (b > 0) printf "  ratio: %.2f\n", a / b }'
