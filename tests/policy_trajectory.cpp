// Trajectory validation with precondition checks off (DUALQUAT_DISABLE_ASSERTS, as in a release
// build): Track, CubicBSpline and InterpolatingSpline still reject bad data at construction (their
// checks are not asserts), and sampling a valid one at a NaN time gives NaN, never a plausible
// pose or undefined behaviour.

#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include <doctest/doctest.h>

#include <dualquat/dualquat.hpp>
#include <dualquat/trajectory.hpp>

namespace dq = dualquat;

TEST_SUITE("policy_trajectory") {
    TEST_CASE_TEMPLATE("trajectories validate their data with the checks compiled out", T, float,
                       double) {
        const T nan = std::numeric_limits<T>::quiet_NaN();
        const dq::DualQuaternion<T> a = dq::from_translation(dq::Vector3<T>{T(1), T(2), T(3)});
        const dq::DualQuaternion<T> b = dq::from_rotation_translation(
            dq::from_axis_angle(dq::Vector3<T>{T(0), T(0), T(1)}, T(1)),
            dq::Vector3<T>{T(-1), T(0), T(2)});
        const dq::DualQuaternion<T> bad = T(2) * b;
        CHECK(dq::Track<T>::try_make({T(0), T(1)}, {a, b}).has_value());
        CHECK(!dq::Track<T>::try_make({T(0), T(1)}, {a, bad}).has_value());
        CHECK(!dq::Track<T>::try_make({T(1), T(1)}, {a, b}).has_value());
        CHECK(!dq::Track<T>::try_make({T(0), nan}, {a, b}).has_value());
        CHECK(!dq::Track<T>::try_make({}, {}).has_value());
        CHECK(!dq::CubicBSpline<T>::try_make(0, 1, {a, b, a, bad}).has_value());
        CHECK(!dq::CubicBSpline<T>::try_make(0, 0, {a, b, a, b}).has_value());
        CHECK(!dq::InterpolatingSpline<T>::try_make({T(0), T(-1)}, {a, b}).has_value());

        const auto track = dq::Track<T>::try_make({T(0), T(1)}, {a, b});
        CHECK(std::isnan(dq::sample(*track, nan).real.w));
        const auto spline = dq::CubicBSpline<T>::try_make(0, 1, {a, b, a, b});
        CHECK(std::isnan(dq::sample(*spline, nan).real.w));
        const auto through = dq::InterpolatingSpline<T>::try_make({T(0), T(1)}, {a, b});
        CHECK(std::isnan(dq::sample(*through, nan).real.w));
    }
}
