// tools/ab_skinning.sh's driver: the bench's generated mesh (bench/bench_skinning.cpp: 16384
// vertices, 64 bones, 4 uint16 influences, positions + normals, float) through two copies of
// skin_dq and skin_lbs (variant.cpp built from two header trees), in one process: whether their
// outputs have the same bits, then ROUNDS rounds of 40 calls of each, the copies' order
// alternating round by round; per kernel the median of the per-round ratios b / a and the
// ratio of the minima, and skin_dq / skin_lbs for each copy.
#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <random>
#include <vector>

#include <dualquat/dualquat.hpp>
#include <dualquat/skinning.hpp>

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
namespace dq = dualquat;
constexpr std::size_t vertices = 16384, bones = 64, k = 4;

double median(std::vector<double> x) {
    std::sort(x.begin(), x.end());
    return x[x.size() / 2];
}
}  // namespace

int main(int argc, char** argv) {
    const int rounds = argc > 1 ? std::atoi(argv[1]) : 10;
    std::mt19937_64 bits(4242);
    const auto uniform = [&](double lo, double hi) {
        return lo + (hi - lo) * static_cast<double>(bits() >> 11) * 0x1p-53;
    };
    std::vector<dq::DualQuaternion<float>> poses;
    std::vector<dq::batch::Matrix3x4<float>> matrices;
    for (std::size_t b = 0; b < bones; ++b) {
        const double ax = uniform(-1, 1), ay = uniform(-1, 1), az = uniform(-1, 1);
        const double len = std::sqrt(ax * ax + ay * ay + az * az) + 1e-9;
        const double half = 0.5 * uniform(0, 1.0);
        const dq::Quaternion<float> r{static_cast<float>(std::cos(half)),
                                      static_cast<float>(std::sin(half) * ax / len),
                                      static_cast<float>(std::sin(half) * ay / len),
                                      static_cast<float>(std::sin(half) * az / len)};
        const dq::Vector3<float> t{static_cast<float>(uniform(-1, 1)),
                                   static_cast<float>(uniform(-1, 1)),
                                   static_cast<float>(uniform(-1, 1))};
        const auto z = dq::normalize(dq::from_rotation_translation(r, t));
        poses.push_back(z);
        const auto m = dq::to_matrix(z);
        matrices.push_back(
            {m[0], m[4], m[8], m[12], m[1], m[5], m[9], m[13], m[2], m[6], m[10], m[14]});
    }
    std::vector<float> pos, nrm, w;
    std::vector<std::uint16_t> idx;
    for (std::size_t i = 0; i < vertices; ++i) {
        for (int c = 0; c < 3; ++c) {
            pos.push_back(static_cast<float>(uniform(-1, 1)));
        }
        const double nx = uniform(-1, 1), ny = uniform(-1, 1), nz = uniform(-1, 1);
        const double nl = std::sqrt(nx * nx + ny * ny + nz * nz) + 1e-9;
        nrm.push_back(static_cast<float>(nx / nl));
        nrm.push_back(static_cast<float>(ny / nl));
        nrm.push_back(static_cast<float>(nz / nl));
        std::array<double, k> ws{};
        double sum = 0;
        for (double& x : ws) {
            x = uniform(0.01, 1);
            sum += x;
        }
        const auto base = static_cast<std::size_t>(uniform(0, bones - k));
        for (std::size_t j = 0; j < k; ++j) {
            w.push_back(static_cast<float>(ws[j] / sum));
            idx.push_back(static_cast<std::uint16_t>(base + j));
        }
    }
    std::array<std::vector<float>, 2> out_pos{pos, pos}, out_nrm{nrm, nrm};
    struct Row {
        const char* name;
        std::array<Kernel, 2> f;
        const void* palette;
    };
    const std::array<Row, 2> rows{
        {{"dq", {va_dq, vb_dq}, poses.data()}, {"lbs", {va_lbs, vb_lbs}, matrices.data()}}};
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
