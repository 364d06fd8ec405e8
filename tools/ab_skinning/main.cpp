// tools/ab_skinning.sh's driver: the bench's generated mesh (bench/skin_mesh.hpp: 16384
// vertices, 64 bones, 4 uint16 influences, positions + normals, float) through two copies of
// skin_dq and skin_lbs (variant.cpp built from two header trees), in one process: whether their
// outputs have the same bits, then ROUNDS rounds of 40 calls of each, the copies' order
// alternating round by round; per kernel the median of the per-round ratios b / a and the
// ratio of the minima, and skin_dq / skin_lbs for each copy.
#include <algorithm>
#include <array>
#include <chrono>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <vector>

#include <dualquat/dualquat.hpp>
#include <dualquat/skinning.hpp>

#include "skin_mesh.hpp"

using Kernel = void (*)(const void*, const std::uint16_t*, const float*, const float*, const float*,
                        float*, float*, std::size_t, std::size_t);
extern "C" {
void va_dq(const void*, const std::uint16_t*, const float*, const float*, const float*, float*,
           float*, std::size_t, std::size_t);
void va_lbs(const void*, const std::uint16_t*, const float*, const float*, const float*, float*,
            float*, std::size_t, std::size_t);
void vb_dq(const void*, const std::uint16_t*, const float*, const float*, const float*, float*,
           float*, std::size_t, std::size_t);
void vb_lbs(const void*, const std::uint16_t*, const float*, const float*, const float*, float*,
            float*, std::size_t, std::size_t);
}

namespace {
constexpr std::size_t vertices = 16384, bones = 64, k = 4;

double median(std::vector<double> x) {
    std::sort(x.begin(), x.end());
    return x[x.size() / 2];
}
}  // namespace

int main(int argc, char** argv) {
    const int rounds = argc > 1 ? std::atoi(argv[1]) : 10;
    const dqbench::SkinMesh<float> mesh(vertices, bones, k);
    const std::vector<float>&pos = mesh.pos, &nrm = mesh.nrm, &w = mesh.w;
    const std::vector<std::uint16_t>& idx = mesh.idx;
    std::array<std::vector<float>, 2> out_pos{pos, pos}, out_nrm{nrm, nrm};
    struct Row {
        const char* name;
        std::array<Kernel, 2> f;
        const void* palette;
    };
    const std::array<Row, 2> rows{
        {{"dq", {va_dq, vb_dq}, mesh.bones.data()}, {"lbs", {va_lbs, vb_lbs}, mesh.m34.data()}}};
    const auto run = [&](const Row& row, int v) {
        row.f[v](row.palette, idx.data(), w.data(), pos.data(), nrm.data(), out_pos[v].data(),
                 out_nrm[v].data(), bones, vertices);
    };
    for (const Row& row : rows) {
        run(row, 0);
        run(row, 1);
        const bool same =
            std::memcmp(out_pos[0].data(), out_pos[1].data(), pos.size() * sizeof(float)) == 0 &&
            std::memcmp(out_nrm[0].data(), out_nrm[1].data(), nrm.size() * sizeof(float)) == 0;
        std::printf("%s: outputs %s\n", row.name, same ? "the same bits" : "DIFFER");
    }
    std::array<std::array<std::vector<double>, 2>, 2> t;  // [kernel][copy]: per-round medians
    std::array<std::array<double, 2>, 2> least{{{1e300, 1e300}, {1e300, 1e300}}};
    for (int r = 0; r < rounds; ++r) {
        for (std::size_t kk = 0; kk < rows.size(); ++kk) {
            for (int v0 = 0; v0 < 2; ++v0) {
                const int v = (r % 2 == 1) ? 1 - v0 : v0;
                std::vector<double> s;
                for (int rep = 0; rep < 40; ++rep) {
                    const auto a = std::chrono::steady_clock::now();
                    run(rows[kk], v);
                    const auto b = std::chrono::steady_clock::now();
                    s.push_back(std::chrono::duration<double, std::micro>(b - a).count());
                }
                t[kk][v].push_back(median(s));
                least[kk][v] = std::min(least[kk][v], *std::min_element(s.begin(), s.end()));
            }
        }
    }
    for (std::size_t kk = 0; kk < rows.size(); ++kk) {
        std::vector<double> ratio;
        for (int r = 0; r < rounds; ++r) {
            ratio.push_back(t[kk][1][r] / t[kk][0][r]);
        }
        std::printf(
            "%-4s a: %7.2f us (min %7.2f) | b: %7.2f us (min %7.2f) | b / a: %.3f, of the "
            "minima %.3f\n",
            rows[kk].name, median(t[kk][0]), least[kk][0], median(t[kk][1]), least[kk][1],
            median(ratio), least[kk][1] / least[kk][0]);
    }
    std::array<std::vector<double>, 2> q;
    for (int r = 0; r < rounds; ++r) {
        for (int v = 0; v < 2; ++v) {
            q[v].push_back(t[0][v][r] / t[1][v][r]);
        }
    }
    std::printf("dq / lbs: a %.3f (minima %.3f), b %.3f (minima %.3f)\n", median(q[0]),
                least[0][0] / least[1][0], median(q[1]), least[0][1] / least[1][1]);
    return 0;
}
