// One copy of the skinning kernels, compiled by tools/ab_skinning.sh once per header tree under
// its own ABI namespace (config.hpp's DUALQUAT_ABI gets a suffix), with C entry points named
// from VARIANT (va or vb).
#include <cstddef>
#include <cstdint>

#include <dualquat/dualquat.hpp>
#include <dualquat/skinning.hpp>

#define DUALQUAT_AB_CAT2(a, b) a##b
#define DUALQUAT_AB_CAT(a, b) DUALQUAT_AB_CAT2(a, b)

namespace {
namespace db = dualquat::batch;
db::Influences<std::uint16_t, float> influences(const std::uint16_t* idx, const float* w) {
    return {idx, 4 * sizeof(std::uint16_t), w, 4 * sizeof(float), 4};
}
}  // namespace

extern "C" void DUALQUAT_AB_CAT(VARIANT, _dq)(const void* palette, const std::uint16_t* idx,
                                              const float* w, const float* pos, const float* nrm,
                                              float* out_pos, float* out_nrm, std::size_t bones,
                                              std::size_t n) {
    db::skin_dq(static_cast<const dualquat::DualQuaternion<float>*>(palette), influences(idx, w),
                db::SkinInput<float>{{pos}, {nrm}, {}},
                db::SkinOutput<float>{{out_pos}, {out_nrm}, {}}, bones, n);
}
extern "C" void DUALQUAT_AB_CAT(VARIANT, _lbs)(const void* palette, const std::uint16_t* idx,
                                               const float* w, const float* pos, const float* nrm,
                                               float* out_pos, float* out_nrm, std::size_t bones,
                                               std::size_t n) {
    db::skin_lbs(static_cast<const db::Matrix3x4<float>*>(palette), influences(idx, w),
                 db::SkinInput<float>{{pos}, {nrm}, {}},
                 db::SkinOutput<float>{{out_pos}, {out_nrm}, {}}, bones, n);
}
