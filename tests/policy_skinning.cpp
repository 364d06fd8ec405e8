// The skinning kernels with precondition checks off (DUALQUAT_DISABLE_ASSERTS, as in a release
// build): a bone index outside the palette reads the last bone, never memory outside the palette
// (skinning.hpp, clamp_bone()). Vertices in SIMD blocks check their block's indices at once and
// run one by one where one is outside; both paths must clamp alike, and leave the other
// vertices of the block as they are. (Under AddressSanitizer, a read past the palette fails.)

#include <array>
#include <cstddef>
#include <cstdint>
#include <vector>

#include <doctest/doctest.h>

#include <dualquat/dualquat.hpp>
#include <dualquat/skinning.hpp>

#include "support/skin_outputs.hpp"

namespace dq = dualquat;
namespace db = dualquat::batch;

namespace {

template <class T>
struct Rig {
    static constexpr std::size_t bones = 5, n = 37, k = 4;  // blocks of 8 or 4, and a tail
    std::vector<dq::DualQuaternion<T>> poses;
    std::vector<db::Matrix3x4<T>> matrices;
    std::vector<T> pos, nrm, w;
    std::vector<std::uint16_t> idx;

    Rig() {
        for (std::size_t b = 0; b < bones; ++b) {
            const T a = T(0.3) * T(b) - T(0.5);
            const dq::DualQuaternion<T> z = dq::from_rotation_translation(
                dq::from_axis_angle(dq::Vector3<T>{T(1), T(2), T(b)}, a),
                dq::Vector3<T>{T(b), T(1) - a, T(2) * a});
            poses.push_back(z);
            const auto m = dq::to_matrix(z);
            matrices.push_back(
                {m[0], m[4], m[8], m[12], m[1], m[5], m[9], m[13], m[2], m[6], m[10], m[14]});
        }
        for (std::size_t i = 0; i < n; ++i) {
            for (std::size_t c = 0; c < 3; ++c) {
                pos.push_back(T(0.1) * T(i) - T(c));
                nrm.push_back(c == i % 3 ? T(1) : T(0));
            }
            for (std::size_t j = 0; j < k; ++j) {
                idx.push_back(static_cast<std::uint16_t>((i + j) % bones));
                w.push_back(T(1 + j) / T(10));  // 0.1 + 0.2 + 0.3 + 0.4
            }
        }
    }

    /// Positions and normals of skin_dq() (or skin_lbs()) with these indices.
    std::vector<T> skin(const std::vector<std::uint16_t>& indices, bool lbs) const {
        const db::Influences<std::uint16_t, T> inf{indices.data(), k * sizeof(std::uint16_t),
                                                   w.data(), k * sizeof(T), k};
        std::vector<T> out(6 * n);
        const db::SkinInput<T> in{{pos.data()}, {nrm.data()}, {}};
        const db::SkinOutput<T> o{{out.data()}, {out.data() + 3 * n}, {}};
        if (lbs) {
            db::skin_lbs(matrices.data(), inf, in, o, bones, n);
        } else {
            db::skin_dq(poses.data(), inf, in, o, bones, n);
        }
        return out;
    }
};

}  // namespace

TEST_SUITE("policy skinning") {
    TEST_CASE_TEMPLATE(
        "with checks off, a bone index outside the palette reads the last bone, in a block or "
        "alone, and changes no other vertex",
        T, float, double) {
        const Rig<T> rig;
        std::vector<std::uint16_t> bad = rig.idx, clamped = rig.idx;
        // Vertex 1 (a block's), 13 (another block's, two influences) and 36 (the tail).
        for (const auto [vertex, influence, index] :
             {std::array<std::size_t, 3>{1, 2, Rig<T>::bones},
              std::array<std::size_t, 3>{13, 0, 65535}, std::array<std::size_t, 3>{13, 3, 9},
              std::array<std::size_t, 3>{36, 1, 300}}) {
            bad[Rig<T>::k * vertex + influence] = static_cast<std::uint16_t>(index);
            clamped[Rig<T>::k * vertex + influence] = Rig<T>::bones - 1;
        }
        for (const bool lbs : {false, true}) {
            CAPTURE(lbs);
            const std::vector<T> got = rig.skin(bad, lbs), want = rig.skin(clamped, lbs);
            CHECK(dualquat_test::skin::same_outputs(got, want));
            // The bad indices did change those vertices: the comparison can fail.
            const std::vector<T> valid = rig.skin(rig.idx, lbs);
            for (const std::size_t vertex : {std::size_t{1}, std::size_t{13}, std::size_t{36}}) {
                CHECK_FALSE(
                    dualquat_test::skin::same_bits(&want[3 * vertex], &valid[3 * vertex], 3));
            }
        }
    }
}
