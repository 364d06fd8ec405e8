// The generated mesh of the skinning benchmark (bench_skinning.cpp), also skinned by
// tools/ab_skinning.sh: bones with rotations within about 1 rad of each other and translations
// up to 1 (an animated rig), unit normals, k influences a vertex on neighbouring bones with
// weights in [0.01, 1] normalized to sum 1; the bones also as 3x4 matrices (skin_lbs's palette).
// Deterministic: one mt19937_64 seeded 4242, bones first, then vertices.
#pragma once

#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <random>
#include <vector>

#include <dualquat/dualquat.hpp>
#include <dualquat/skinning.hpp>

namespace dqbench {

template <class T>
struct SkinMesh {
    std::vector<dualquat::DualQuaternion<T>> bones;  ///< unit poses
    std::vector<dualquat::batch::Matrix3x4<T>> m34;  ///< the same bones, [R t] row by row
    std::vector<T> pos, nrm, w;                      ///< 3 a vertex, 3, k
    std::vector<std::uint16_t> idx;                  ///< k a vertex

    SkinMesh(std::size_t vertices, std::size_t bone_count, std::size_t k) {
        namespace dq = dualquat;
        std::mt19937_64 bits(4242);
        const auto uniform = [&](double lo, double hi) {
            return lo + (hi - lo) * static_cast<double>(bits() >> 11) * 0x1p-53;
        };
        for (std::size_t b = 0; b < bone_count; ++b) {
            const double ax = uniform(-1, 1), ay = uniform(-1, 1), az = uniform(-1, 1);
            const double len = std::sqrt(ax * ax + ay * ay + az * az) + 1e-9;
            const double half = 0.5 * uniform(0, 1.0);
            const dq::Quaternion<T> r{static_cast<T>(std::cos(half)),
                                      static_cast<T>(std::sin(half) * ax / len),
                                      static_cast<T>(std::sin(half) * ay / len),
                                      static_cast<T>(std::sin(half) * az / len)};
            const dq::Vector3<T> t{static_cast<T>(uniform(-1, 1)), static_cast<T>(uniform(-1, 1)),
                                   static_cast<T>(uniform(-1, 1))};
            bones.push_back(dq::normalize(dq::from_rotation_translation(r, t)));
            const std::array<T, 16> m = dq::to_matrix(bones.back());  // column-major
            m34.push_back(
                {m[0], m[4], m[8], m[12], m[1], m[5], m[9], m[13], m[2], m[6], m[10], m[14]});
        }
        std::vector<double> ws(k);
        for (std::size_t i = 0; i < vertices; ++i) {
            for (int c = 0; c < 3; ++c) pos.push_back(static_cast<T>(uniform(-1, 1)));
            const double nx = uniform(-1, 1), ny = uniform(-1, 1), nz = uniform(-1, 1);
            const double nl = std::sqrt(nx * nx + ny * ny + nz * nz) + 1e-9;
            nrm.push_back(static_cast<T>(nx / nl));
            nrm.push_back(static_cast<T>(ny / nl));
            nrm.push_back(static_cast<T>(nz / nl));
            double sum = 0;
            for (double& x : ws) {
                x = uniform(0.01, 1);
                sum += x;
            }
            // Neighbouring bones, as on a real mesh (palette reads stay in cache either way).
            const auto base =
                static_cast<std::size_t>(uniform(0, static_cast<double>(bone_count - k)));
            for (std::size_t j = 0; j < k; ++j) {
                w.push_back(static_cast<T>(ws[j] / sum));
                idx.push_back(static_cast<std::uint16_t>(base + j));
            }
        }
    }
};

}  // namespace dqbench
