#include <cstdint>

#include <dualquat/batch.hpp>
#include <dualquat/dualquat.hpp>
#include <dualquat/skinning.hpp>
#include <dualquat/trajectory.hpp>

#include "poses.hpp"

namespace abi_test {
DQ default_normalize(const DQ& z) { return dualquat::normalize(z); }
DQ default_dlb(const DQ& a, const DQ& b, double t) { return dualquat::dlb(a, b, t); }
DQf default_batch_sclerp(const DQf& a, const DQf& b, float t) {
    DQf as[5] = {a, a, a, a, a}, bs[5] = {b, b, b, b, b}, out[5];
    dualquat::batch::sclerp(as, bs, t, out, 5);
    return out[4];
}
DQ default_track(const DQ& a, const DQ& b, double t) {
    dualquat::TrackOptions<double> o;
    o.interpolator = dualquat::Interpolator::sclerp;
    return dualquat::sample(dualquat::Track<double>::try_make({0.0, 1.0}, {a, b}, o).value(), t);
}
V3f default_skin(const DQf& bone, const V3f& p, int vertex) {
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
}  // namespace abi_test
