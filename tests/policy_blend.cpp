// blend() and mean() with precondition checks off (DUALQUAT_DISABLE_ASSERTS, as in a release
// build): the defined results of docs/math.md §8.2. n = 0, zero total weight and NaN weights give
// all-NaN (never a plausible pose), negative weights are summed as given, mean() of NaN stops at
// once and says it did not converge.

#include <cmath>
#include <limits>

#include <doctest/doctest.h>

#include <dualquat/dualquat.hpp>

namespace dq = dualquat;

namespace {

template <class T>
bool all_nan(const dq::DualQuaternion<T>& z) {
    return std::isnan(z.real.w) && std::isnan(z.real.x) && std::isnan(z.real.y) &&
           std::isnan(z.real.z) && std::isnan(z.dual.w) && std::isnan(z.dual.x) &&
           std::isnan(z.dual.y) && std::isnan(z.dual.z);
}

template <class T>
dq::DualQuaternion<T> pose(T half_angle, T tx) {
    return dq::from_rotation_translation(
        dq::Quaternion<T>{std::cos(half_angle), T(0), T(0), std::sin(half_angle)},
        dq::Vector3<T>{tx, T(1), T(-2)});
}

}  // namespace

TEST_SUITE("policy blend") {
    TEST_CASE_TEMPLATE("blend with checks off: degenerate weights give all-NaN", T, float, double) {
        const dq::DualQuaternion<T> p[2] = {pose(T(0.2), T(1)), pose(T(-0.4), T(3))};
        const T nan = std::numeric_limits<T>::quiet_NaN();
        const T zero[2] = {T(0), T(0)};
        const T with_nan[2] = {T(1), nan};
        const T nan_first[2] = {nan, T(1)};
        const T cancel[2] = {T(1), T(-1)};
        const dq::DualQuaternion<T> same[2] = {p[0], p[0]};
        CHECK(all_nan(dq::blend(p, zero, 0)));
        CHECK(all_nan(dq::blend(p, zero, 2)));
        CHECK(all_nan(dq::blend(p, with_nan, 2)));
        CHECK(all_nan(dq::blend(p, nan_first, 2)));
        CHECK(all_nan(dq::blend(same, cancel, 2)));
        CHECK_FALSE(dq::mean(p, zero, 2).converged);
        CHECK(all_nan(dq::mean(p, with_nan, 2).pose));
        CHECK_FALSE(dq::mean(p, with_nan, 2).converged);
        CHECK(dq::mean(p, with_nan, 2).iterations <= 1);
        CHECK_FALSE(dq::mean(p, zero, 0).converged);
    }

    TEST_CASE_TEMPLATE("blend with checks off: negative weights are summed as given", T, float,
                       double) {
        // Pivot a (the largest weight), r_a . r_b > 0: the blend is normalize(2 a - b), formed
        // here with the same operations.
        const auto a = pose(T(0.2), T(1)), b = pose(T(-0.4), T(3));
        const dq::DualQuaternion<T> p[2] = {a, b};
        const T w[2] = {T(2), T(-1)};
        const auto expected = dq::normalize(T(2) * a + T(-1) * b);
        CHECK(dq::blend(p, w, 2) == expected);
    }
}
