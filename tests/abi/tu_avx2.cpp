#include <dualquat/batch.hpp>
#include <dualquat/dualquat.hpp>
#include <dualquat/trajectory.hpp>

#include "poses.hpp"

namespace abi_test {
bool avx2_available() { return __builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma"); }
DQ avx2_normalize(const DQ& z) { return dualquat::normalize(z); }
DQ avx2_dlb(const DQ& a, const DQ& b, double t) { return dualquat::dlb(a, b, t); }
DQf avx2_batch_sclerp(const DQf& a, const DQf& b, float t) {
    DQf as[13] = {a, a, a, a, a, a, a, a, a, a, a, a, a};
    DQf bs[13] = {b, b, b, b, b, b, b, b, b, b, b, b, b};
    DQf out[13];
    dualquat::batch::sclerp(as, bs, t, out, 13);
    return out[12];
}
DQ avx2_track(const DQ& a, const DQ& b, double t) {
    dualquat::TrackOptions<double> o;
    o.interpolator = dualquat::Interpolator::sclerp;
    return dualquat::sample(dualquat::Track<double>::try_make({0.0, 1.0}, {a, b}, o).value(), t);
}
struct avx2_file;
V3f avx2_skin(const DQf& bone, const V3f& p, int vertex) {
    return skinned_vertex<avx2_file>(bone, p, vertex);
}
}  // namespace abi_test
