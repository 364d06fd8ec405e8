// The functions each translation unit of the ABI test compiles with its own flags and macros
// (tests/abi/CMakeLists.txt), and the poses they are called with.
#ifndef DUALQUAT_TEST_ABI_POSES_HPP
#define DUALQUAT_TEST_ABI_POSES_HPP

#include <cstdint>

#include <dualquat/dual_quaternion.hpp>
#include <dualquat/skinning.hpp>
#include <dualquat/vector3.hpp>

namespace abi_test {

using DQ = dualquat::DualQuaterniond;
using DQf = dualquat::DualQuaternionf;
using V3f = dualquat::Vector3f;

// Users' own functions take the library's types: they link across every configuration.
DQ plain_normalize(const DQ& z);  // -DDUALQUAT_NO_SIMD
DQ plain_dlb(const DQ& a, const DQ& b, double t);
// A ScLERP Track of keys a, b at times 0 and 1 sampled at t: a class whose members compute, made
// and sampled in each file's configuration.
DQ plain_track(const DQ& a, const DQ& b, double t);
DQ default_normalize(const DQ& z);  // the default flags
DQ default_dlb(const DQ& a, const DQ& b, double t);
DQf default_batch_sclerp(const DQf& a, const DQf& b, float t);
DQ default_track(const DQ& a, const DQ& b, double t);
// batch::skin_dq of 9 vertices at p, all weight on one bone: vertex 0 (a SIMD block, dispatched
// where the build does) and vertex 8 (the one-vertex path).
V3f default_skin(const DQf& bone, const V3f& p, int vertex);
bool avx2_available();           // the avx2 file's functions run only where it is true
DQ avx2_normalize(const DQ& z);  // -mavx2 -mfma
DQ avx2_dlb(const DQ& a, const DQ& b, double t);
DQf avx2_batch_sclerp(const DQf& a, const DQf& b, float t);
DQ avx2_track(const DQ& a, const DQ& b, double t);
V3f avx2_skin(const DQf& bone, const V3f& p, int vertex);

namespace {
// The body of each file's *_skin(), compiled in that file (internal linkage: one copy per file,
// with the file's flags, as a user's own code would be). File: a type of that file's own, so
// that the copies' names differ too (check_isa.py follows functions by name).
template <class File>
V3f skinned_vertex(const DQf& bone, const V3f& p, int vertex) {
    const DQf palette[2] = {DQf::identity(), bone};
    float pos[27], out[27], weights[9];
    std::uint8_t joints[9];
    for (int i = 0; i < 9; ++i) {
        pos[3 * i] = p.x, pos[3 * i + 1] = p.y, pos[3 * i + 2] = p.z;
        weights[i] = 1.0f;
        joints[i] = 1;
    }
    const dualquat::batch::Influences<std::uint8_t, float> inf{joints, 1, weights, 4, 1};
    dualquat::batch::skin_dq(palette, inf, {{pos}, {}, {}}, {{out}, {}, {}}, 2, 9);
    return {out[3 * vertex], out[3 * vertex + 1], out[3 * vertex + 2]};
}
}  // namespace

}  // namespace abi_test

#endif
