// The functions each translation unit of the ABI test compiles with its own flags and macros
// (tests/abi/CMakeLists.txt), and the poses they are called with.
#ifndef DUALQUAT_TEST_ABI_POSES_HPP
#define DUALQUAT_TEST_ABI_POSES_HPP

#include <dualquat/dual_quaternion.hpp>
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

}  // namespace abi_test

#endif
