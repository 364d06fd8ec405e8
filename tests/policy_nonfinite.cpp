// The input policy with precondition checks off (DUALQUAT_DISABLE_ASSERTS, as in a release
// build): NaN in gives NaN out, zero or infinite input gives a non-finite or visibly non-unit
// result, never a plausible pose, never a trap or an infinite loop.

#include <array>
#include <cmath>
#include <limits>

#include <doctest/doctest.h>

#include <dualquat/dualquat.hpp>

namespace dq = dualquat;

namespace {

template <class T>
bool has_nan(const dq::DualQuaternion<T>& z) {
    const T c[8] = {z.real.w, z.real.x, z.real.y, z.real.z, z.dual.w, z.dual.x, z.dual.y, z.dual.z};
    for (const T x : c) {
        if (std::isnan(x)) return true;
    }
    return false;
}
template <class T>
bool has_nan(const dq::Quaternion<T>& q) {
    return std::isnan(q.w) || std::isnan(q.x) || std::isnan(q.y) || std::isnan(q.z);
}
template <class T>
bool has_nan(const dq::Vector3<T>& v) {
    return std::isnan(v.x) || std::isnan(v.y) || std::isnan(v.z);
}
template <class T>
bool has_nan(const dq::ScrewParameters<T>& s) {
    return std::isnan(s.angle) || std::isnan(s.distance) || has_nan(s.direction) ||
           has_nan(s.moment);
}
template <class T>
bool all_finite(const dq::DualQuaternion<T>& z) {
    const T c[8] = {z.real.w, z.real.x, z.real.y, z.real.z, z.dual.w, z.dual.x, z.dual.y, z.dual.z};
    for (const T x : c) {
        if (!std::isfinite(x)) return false;
    }
    return true;
}

/// A valid pose with one component replaced by `bad`.
template <class T>
dq::DualQuaternion<T> spoiled(int component, T bad) {
    dq::DualQuaternion<T> z = dq::from_rotation_translation(
        dq::from_axis_angle(dq::Vector3<T>{0, T(0.6), T(0.8)}, T(1.2)), dq::Vector3<T>{1, -2, 3});
    T* c[8] = {&z.real.w, &z.real.x, &z.real.y, &z.real.z,
               &z.dual.w, &z.dual.x, &z.dual.y, &z.dual.z};
    *c[component] = bad;
    return z;
}

}  // namespace

TEST_SUITE("input policy (checks off)") {
    TEST_CASE_TEMPLATE("NaN in any component gives NaN out of every operation", T, float, double) {
        const T nan = std::numeric_limits<T>::quiet_NaN();
        const auto good = dq::from_rotation_translation(
            dq::from_axis_angle(dq::Vector3<T>{1, 0, 0}, T(-0.4)), dq::Vector3<T>{5, 0, -1});
        for (int c = 0; c < 8; ++c) {
            CAPTURE(c);
            const auto z = spoiled(c, nan);
            for (const T t : {T(0), T(0.5), T(1)}) {
                CAPTURE(t);
                CHECK(has_nan(dq::sclerp(z, good, t)));
                CHECK(has_nan(dq::sclerp(good, z, t)));
                CHECK(has_nan(dq::seplerp(z, good, t)));
                CHECK(has_nan(dq::seplerp(good, z, t)));
                CHECK(has_nan(dq::dlb(z, good, t)));
                CHECK(has_nan(dq::dlb(good, z, t)));
                CHECK(has_nan(dq::kenlerp(z, good, t, T(0.5))));
                CHECK(has_nan(dq::kenlerp(good, z, t, T(2))));
                CHECK(has_nan(dq::pow(z, t)));
            }
            CHECK(has_nan(dq::normalize(z)));
            CHECK_FALSE(dq::try_normalize(z).has_value());
            CHECK(has_nan(dq::log(z)));
            CHECK(has_nan(dq::exp(z)));
            CHECK(has_nan(dq::to_screw(z)));
            CHECK(has_nan(dq::inverse(z)));
            CHECK(has_nan(z * good));
            CHECK_FALSE(dq::is_unit(z));
            CHECK(has_nan(dq::from_matrix(dq::to_matrix(z))));
            // A NaN in the dual part cannot change the rotation, so only transform_point must see
            // it.
            if (c < 4) CHECK(has_nan(dq::transform_vector(z, dq::Vector3<T>{1, 2, 3})));
            CHECK(has_nan(dq::transform_point(z, dq::Vector3<T>{1, 2, 3})));
        }
        CHECK(has_nan(dq::sclerp(good, good, nan)));
        CHECK(has_nan(dq::seplerp(good, good, nan)));
        CHECK(has_nan(dq::dlb(good, good, nan)));
        CHECK(has_nan(dq::kenlerp(good, good, T(0.5), nan)));
        CHECK(has_nan(dq::pow(good, nan)));
        CHECK(has_nan(dq::from_screw(dq::ScrewParameters<T>{nan, 1, {0, 0, 1}, {0, 0, 0}})));
        CHECK(has_nan(dq::slerp(good.real, dq::Quaternion<T>{nan, 0, 0, 0}, T(0.5))));
    }

    TEST_CASE_TEMPLATE("infinite input gives a non-finite result", T, float, double) {
        const T inf = std::numeric_limits<T>::infinity();
        const auto good = dq::DualQuaternion<T>::identity();
        for (int c = 0; c < 8; ++c) {
            CAPTURE(c);
            const auto z = spoiled(c, inf);
            CHECK_FALSE(all_finite(dq::sclerp(z, good, T(0.5))));
            CHECK_FALSE(all_finite(dq::dlb(good, z, T(0.5))));
            CHECK_FALSE(all_finite(dq::seplerp(good, z, T(0.5))));
            CHECK_FALSE(all_finite(dq::normalize(z)));
            CHECK_FALSE(dq::try_normalize(z).has_value());
            CHECK_FALSE(dq::is_unit(z));
        }
    }

    TEST_CASE_TEMPLATE("zero input gives NaN where a division by its norm is needed", T, float,
                       double) {
        const dq::DualQuaternion<T> zero{};
        CHECK(has_nan(dq::normalize(zero)));
        CHECK(has_nan(dq::inverse(zero)));
        CHECK(has_nan(dq::normalize(dq::Quaternion<T>{})));
        CHECK(has_nan(dq::inverse(dq::Quaternion<T>{})));
        CHECK_FALSE(dq::try_normalize(zero).has_value());
        CHECK_FALSE(dq::is_unit(zero));
        // A singular or mirrored 3x3 block has no rotation.
        std::array<T, 16> singular{};
        singular[15] = T(1);
        CHECK(has_nan(dq::from_matrix(singular)));
        std::array<T, 16> mirror = dq::to_matrix(dq::DualQuaternion<T>::identity());
        mirror[0] = T(-1);
        CHECK(has_nan(dq::from_matrix(mirror)));
    }

    TEST_CASE_TEMPLATE("non-unit input to an interpolator gives a visibly non-unit result", T,
                       float, double) {
        // Not a promise of any particular value: the precondition is violated. But never a unit
        // pose that could pass for a valid answer, and never NaN from finite input.
        const auto a = dq::from_translation(dq::Vector3<T>{1, 2, 3});
        const dq::DualQuaternion<T> zero{};
        for (const T t : {T(0.25), T(0.75)}) {
            CAPTURE(t);
            const auto s = dq::sclerp(zero, a, t);
            CHECK(all_finite(s));
            CHECK_FALSE(dq::is_unit(s));
            const auto k = dq::kenlerp(T(3) * a, a, t, T(1));
            CHECK(all_finite(k));
            CHECK_FALSE(dq::is_unit(k));
        }
    }

}  // TEST_SUITE
