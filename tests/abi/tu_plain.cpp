#include <dualquat/dualquat.hpp>
#include <dualquat/trajectory.hpp>

#include "poses.hpp"

namespace abi_test {
DQ plain_normalize(const DQ& z) { return dualquat::normalize(z); }
DQ plain_dlb(const DQ& a, const DQ& b, double t) { return dualquat::dlb(a, b, t); }
DQ plain_track(const DQ& a, const DQ& b, double t) {
    dualquat::TrackOptions<double> o;
    o.interpolator = dualquat::Interpolator::sclerp;
    return dualquat::sample(dualquat::Track<double>::try_make({0.0, 1.0}, {a, b}, o).value(), t);
}
}  // namespace abi_test
