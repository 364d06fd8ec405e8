#include <dualquat/batch.hpp>
#include <dualquat/dualquat.hpp>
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
struct default_file;
V3f default_skin(const DQf& bone, const V3f& p, int vertex) {
    return skinned_vertex<default_file>(bone, p, vertex);
}
}  // namespace abi_test
