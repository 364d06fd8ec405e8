// Issue "Reliability, round 2", items 1 and 2: translation units built with different macros
// (DUALQUAT_NO_SIMD) and instruction sets (-mavx2 -mfma) linked into one program, at -O0 where
// nothing is inlined. Each must run its own copy of the library's functions (the inline ABI
// namespace): before it, the linker kept one copy of each, called with the other's calling
// convention (wrong poses) or with instructions the CPU may lack (SIGILL). The expected values
// are closed forms: normalize(2 z) = z; DLB at t = 1/2 of two rotations about one axis is the
// half-angle rotation (the normalized sum of two unit quaternions), with the translation of the
// normalized sum of the dual parts; ScLERP of rotations about z by 0 and theta is the rotation
// by t theta; a two-key ScLERP Track is that ScLERP; a vertex skinned with all its weight on one
// bone is transform_point of it.
#include <cmath>
#include <cstdio>

#include <dualquat/dualquat.hpp>

#include "poses.hpp"

namespace {

using abi_test::DQ;
using abi_test::DQf;

int failures = 0;

void check(const char* what, bool ok) {
    if (!ok) {
        std::printf("FAILED: %s\n", what);
        ++failures;
    }
}

template <class Z>
double distance(const Z& a, const Z& b) {
    const double d[8] = {a.real.w - b.real.w, a.real.x - b.real.x, a.real.y - b.real.y,
                         a.real.z - b.real.z, a.dual.w - b.dual.w, a.dual.x - b.dual.x,
                         a.dual.y - b.dual.y, a.dual.z - b.dual.z};
    double m = 0;
    for (const double x : d) m = std::fmax(m, std::fabs(x));
    return m;
}

}  // namespace

int main() {
    const double theta = 1.1;
    // z: rotation by 0.7 about (0, 0.6, 0.8), translation (1, -2, 3).
    const DQ z = {{std::cos(0.35), 0, 0.6 * std::sin(0.35), 0.8 * std::sin(0.35)}, {0, 0, 0, 0}};
    const DQ zt = dualquat::from_rotation_translation(z.real, dualquat::Vector3d{1, -2, 3});
    const DQ z2 = {{2 * zt.real.w, 2 * zt.real.x, 2 * zt.real.y, 2 * zt.real.z},
                   {2 * zt.dual.w, 2 * zt.dual.x, 2 * zt.dual.y, 2 * zt.dual.z}};
    const DQ a = DQ::identity();
    const DQ b = {{std::cos(theta / 2), 0, 0, std::sin(theta / 2)}, {0, 0, 0, 0}};
    const DQ half = {{std::cos(theta / 4), 0, 0, std::sin(theta / 4)}, {0, 0, 0, 0}};
    const double tol = 1e-14;

    check("normalize, DUALQUAT_NO_SIMD file", distance(abi_test::plain_normalize(z2), zt) < tol);
    check("normalize, default file", distance(abi_test::default_normalize(z2), zt) < tol);
    check("dlb, DUALQUAT_NO_SIMD file", distance(abi_test::plain_dlb(a, b, 0.5), half) < tol);
    check("dlb, default file", distance(abi_test::default_dlb(a, b, 0.5), half) < tol);
    check("track, DUALQUAT_NO_SIMD file", distance(abi_test::plain_track(a, b, 0.5), half) < tol);
    check("track, default file", distance(abi_test::default_track(a, b, 0.5), half) < tol);

    const DQf af = DQf::identity();
    const DQf bf = {{std::cos(0.55f), 0, 0, std::sin(0.55f)}, {0, 0, 0, 0}};
    const DQf want = {{std::cos(0.55f * 0.3f), 0, 0, std::sin(0.55f * 0.3f)}, {0, 0, 0, 0}};
    check("batch sclerp, default file",
          distance(abi_test::default_batch_sclerp(af, bf, 0.3f), want) < 1e-6);
    // All weight on one bone: the skinned vertex is transform_point(bone, p).
    const DQf bone = dualquat::from_rotation_translation(bf.real, dualquat::Vector3f{1, -2, 3});
    const abi_test::V3f p{0.5f, -0.25f, 2.0f};
    const abi_test::V3f moved = dualquat::transform_point(bone, p);
    const auto skinned = [&](const abi_test::V3f& x) {
        return std::fmax(std::fabs(x.x - moved.x),
                         std::fmax(std::fabs(x.y - moved.y), std::fabs(x.z - moved.z))) < 1e-6;
    };
    check("skin_dq block, default file", skinned(abi_test::default_skin(bone, p, 0)));
    check("skin_dq one vertex, default file", skinned(abi_test::default_skin(bone, p, 8)));
    if (abi_test::avx2_available()) {
        check("normalize, avx2 file", distance(abi_test::avx2_normalize(z2), zt) < tol);
        check("dlb, avx2 file", distance(abi_test::avx2_dlb(a, b, 0.5), half) < tol);
        check("track, avx2 file", distance(abi_test::avx2_track(a, b, 0.5), half) < tol);
        check("batch sclerp, avx2 file",
              distance(abi_test::avx2_batch_sclerp(af, bf, 0.3f), want) < 1e-6);
        check("skin_dq block, avx2 file", skinned(abi_test::avx2_skin(bone, p, 0)));
        check("skin_dq one vertex, avx2 file", skinned(abi_test::avx2_skin(bone, p, 8)));
    } else {
        std::printf("no AVX2 + FMA on this CPU: the avx2 file's functions not called\n");
    }
    std::printf("%s\n", failures == 0 ? "all configurations agree" : "configurations differ");
    return failures == 0 ? 0 : 1;
}
