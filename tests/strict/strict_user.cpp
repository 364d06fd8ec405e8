// A user's translation unit under strict warnings (tests/CMakeLists.txt: -Werror and the flags of
// issue "One source for each formula"), with the headers included by plain -I, as
// add_subdirectory, FetchContent or a copied include/ directory give them: every public function
// instantiated for float and double, so that a warning in any header breaks the build.

#include <array>
#include <cstddef>
#include <cstdio>
#include <sstream>
#include <vector>

#include <dualquat/batch.hpp>
#include <dualquat/blend.hpp>
#include <dualquat/dualquat.hpp>
#include <dualquat/io.hpp>
#include <dualquat/skinning.hpp>
#include <dualquat/trajectory.hpp>

namespace {

template <class T>
int use_everything() {
    namespace dq = dualquat;
    const dq::Quaternion<T> r = dq::from_axis_angle(dq::Vector3<T>{0, 0, 1}, 0.3);
    const dq::Quaternion<T> r2 = dq::from_axis_angle({1, 2, 3}, T(1.2));
    const dq::DualQuaternion<T> a = dq::from_rotation_translation(r, dq::Vector3<T>{1, 2, 3});
    const dq::DualQuaternion<T> b = dq::from_rotation_translation(r2, dq::Vector3<T>{-4, 5, 6});
    const dq::DualQuaternion<T> s[] = {dq::sclerp(a, b, 0.3),
                                       dq::seplerp(a, b, 0.3),
                                       dq::dlb(a, b, 0.3),
                                       dq::kenlerp(a, b, 0.3, 2),
                                       dq::pow(a, 0.5),
                                       dq::exp(dq::log(a)),
                                       dq::normalize(2 * a),
                                       a * b,
                                       dq::inverse(a),
                                       dq::conjugate(a),
                                       dq::from_matrix(dq::to_matrix(a)),
                                       dq::from_screw(dq::to_screw(a))};
    int ok = 0;
    for (const auto& z : s) ok += dq::is_unit(z) ? 1 : 0;
    ok += a == b ? 1 : 0;
    ok += a != b ? 1 : 0;
    ok += dq::try_normalize(a).has_value() ? 1 : 0;
    const dq::Vector3<T> p = dq::transform_point(a, dq::Vector3<T>{1, 0, 0});
    const dq::Vector3<T> v = dq::transform_vector(a, dq::Vector3<T>{1, 0, 0});
    ok += p == v ? 1 : 0;
    const dq::Quaternion<T> q = dq::slerp(r, r2, 0.25);
    ok += q == r ? 1 : 0;
    const dq::DualNumber<T> n = dq::norm(a);
    ok += n == dq::DualNumber<T>{T(1), T(0)} ? 1 : 0;

    std::vector<dq::DualQuaternion<T>> as(13, a), bs(13, b), out(13);
    std::vector<T> t(13, T(0.25));
    dq::batch::sclerp(as.data(), bs.data(), t.data(), out.data(), as.size());
    dq::batch::seplerp(as.data(), bs.data(), 0.5, out.data(), as.size());
    dq::batch::dlb(as.data(), bs.data(), t.data(), out.data(), as.size());
    dq::batch::kenlerp(as.data(), bs.data(), t.data(), 2, out.data(), as.size());
    dq::batch::normalize(as.data(), out.data(), as.size());
    std::vector<dq::Vector3<T>> pts(13, p), pout(13);
    dq::batch::transform_point(a, pts.data(), pout.data(), pts.size());
    dq::batch::transform_point(as.data(), pts.data(), pout.data(), pts.size());
    for (const auto& z : out) ok += dq::is_unit(z) ? 1 : 0;

    const dq::AxisAngle<T> aa = dq::to_axis_angle(r2);
    ok += aa.angle > T(0) ? 1 : 0;
    const dq::DualQuaternion<T> c = dq::from_axis_angle_translation(aa.axis, aa.angle, p);
    ok += dq::approx_equal_pose(c, dq::normalize(dq::cast<T>(dq::cast<double>(c))), 1e-5) ? 1 : 0;
    ok += dq::approx_equal_rotation(
              dq::from_rotation_matrix(std::array<T, 9>{1, 0, 0, 0, 1, 0, 0, 0, 1}), r, 1e-3)
              ? 1
              : 0;
    const std::array<T, 16> m = dq::to_matrix(b);
    ok += dq::is_unit(dq::from_matrix(m.data())) ? 1 : 0;
    const dq::DualQuaternion<T> poses[3] = {a, b, c};
    const T weights[3] = {T(0.2), T(0.5), T(0.3)};
    ok += dq::is_unit(dq::blend(poses, weights, 3)) ? 1 : 0;
    ok += dq::mean(poses, weights, 3).converged ? 1 : 0;
    const std::vector<T> times = {T(0), T(1), T(2.5)};
    const std::vector<dq::DualQuaternion<T>> keys = {a, b, c};
    auto track = dq::Track<T>::try_make(times, keys, {dq::Interpolator::sclerp});
    if (track) {
        const dq::DualQuaternion<T> at = dq::sample(*track, 0.7);
        const dq::Twist<T> tw = dq::world_twist(dq::sample_velocity(*track, 0.7));
        ok += dq::is_unit(at) && dot(tw.angular, tw.angular) >= T(0) ? 1 : 0;
    }
    std::ostringstream os;
    os << a << r << p << n << aa << dq::to_screw(a);
    ok += os.str().empty() ? 0 : 1;
    return ok;
}

}  // namespace

int main() {
    const int n = use_everything<float>() + use_everything<double>();
    std::printf("%d\n", n);
    return n > 0 ? 0 : 1;
}
