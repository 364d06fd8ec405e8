// The extremes of valid input (issue "Reliability, round 2", items 3, 4, 6, 7, 8): huge
// exponents and t, a subnormal vector part next to a full turn, extrapolation far outside
// [0, 1], uniformly scaled matrices. Each case failed before its fix (NaN, infinity, a drift off
// the unit set, undefined behaviour under UBSan); the expected values are closed forms.

#include <array>
#include <cmath>
#include <cstring>
#include <limits>
#include <vector>

#include <doctest/doctest.h>

#include <dualquat/batch.hpp>
#include <dualquat/dualquat.hpp>

#include "support/test_support.hpp"

namespace dq = dualquat;
using namespace dualquat_test;

namespace {

template <class T>
using DQ = dq::DualQuaternion<T>;

/// Equal componentwise (0 == -0), or the same bits (NaN).
template <class T>
bool same(const DQ<T>& a, const DQ<T>& b) {
    std::array<unsigned char, sizeof a> bits_a{}, bits_b{};
    std::memcpy(bits_a.data(), &a, sizeof a);
    std::memcpy(bits_b.data(), &b, sizeof b);
    return a == b || bits_a == bits_b;
}

/// Exponents from where the series used to overflow (float 3.26e9, double 8.8e76) to near the
/// largest whose translation is still finite.
template <class T>
std::vector<T> huge() {
    if constexpr (is_float_v<T>) {
        return {T(3.26e9), T(1e10), T(1e20), T(1e30), T(1e37)};
    } else {
        return {T(8.8e76), T(1e100), T(1e200), T(1e300)};
    }
}

template <class T>
constexpr T eps() {
    return std::numeric_limits<T>::epsilon();
}

}  // namespace

TEST_SUITE("extremes") {
    TEST_CASE_TEMPLATE("pow of a pure translation is the translation times e, for any finite e", T,
                       float, double) {
        const DQ<T> z = dq::from_translation(dq::Vector3<T>{1, 0, 0});
        for (const T e : huge<T>()) {
            CAPTURE(e);
            CHECK(same(dq::pow(z, e), dq::from_translation(dq::Vector3<T>{e, 0, 0})));
            CHECK(same(dq::pow(z, -e), dq::from_translation(dq::Vector3<T>{-e, 0, 0})));
            CHECK(same(dq::pow(DQ<T>::identity(), e), DQ<T>::identity()));
        }
    }

    TEST_CASE_TEMPLATE(
        "interpolating from the identity to a translation at huge t is the translation times t", T,
        float, double) {
        const DQ<T> a = DQ<T>::identity();
        const DQ<T> b = dq::from_translation(dq::Vector3<T>{1, 0, 0});
        for (const T t : huge<T>()) {
            CAPTURE(t);
            const DQ<T> want = dq::from_translation(dq::Vector3<T>{t, 0, 0});
            CHECK(same(dq::sclerp(a, b, t), want));
            CHECK(same(dq::seplerp(a, b, t), want));
            for (const T beta : {T(0), T(0.5), T(1), T(2)}) {
                CHECK(same(dq::kenlerp(a, b, t, beta), want));
            }
            // The batch functions too (their lanes beyond the sincos range are the scalar's).
            std::vector<DQ<T>> as(11, a), bs(11, b), out(11);
            dq::batch::sclerp(as.data(), bs.data(), t, out.data(), as.size());
            for (const DQ<T>& z : out) CHECK(same(z, want));
            dq::batch::seplerp(as.data(), bs.data(), t, out.data(), as.size());
            for (const DQ<T>& z : out) CHECK(same(z, want));
        }
    }

    TEST_CASE_TEMPLATE(
        "next to a full turn with a subnormal vector part, pow, log and exp stay finite", T, float,
        double) {
        const T tiny = is_float_v<T> ? T(1e-40) : T(1e-310);
        REQUIRE(std::fpclassify(tiny) == FP_SUBNORMAL);
        const DQ<T> z = {{T(-1), tiny, T(0), T(0)}, {T(0), T(0), T(0), T(0)}};
        // A rotation by 2 pi - 2 tiny about x: its half is pi - tiny about x, (~0, 1, 0, 0).
        const DQ<T> h = dq::pow(z, T(0.5));
        CHECK(all_finite(h));
        CHECK(std::fabs(h.real.w) <= T(1e-7));
        CHECK(std::fabs(h.real.x - T(1)) <= eps<T>());
        CHECK(h.real.y == T(0));
        CHECK(h.dual == dq::Quaternion<T>{T(0), T(0), T(0), T(0)});
        const DQ<T> l = dq::log(z);
        CHECK(all_finite(l));
        CHECK(std::fabs(real(l.real.x) - pi) <= 4 * real(eps<T>()) * pi);
        const DQ<T> back = dq::exp(l);
        CHECK(all_finite(back));
        CHECK(back == approx_pose(z, 4 * eps<T>()));
        // With a translation along the axis: the screw (2 pi - 2 tiny, 3, x, 0); its half is
        // (pi - tiny, 1.5, x, 0): the rotation above and the translation (1.5, 0, 0).
        const DQ<T> zt = dq::from_rotation_translation(z.real, dq::Vector3<T>{3, 0, 0});
        const DQ<T> ht = dq::pow(zt, T(0.5));
        CHECK(all_finite(ht));
        // The along-axis translation comes from w_d / s, both subnormal: the input itself carries
        // their relative rounding, denorm_min / tiny (1.4e-5 float, 4.9e-14 double).
        const T input = std::numeric_limits<T>::denorm_min() / tiny;
        const T tol = 4 * eps<T>() + 4 * input;
        CHECK(ht ==
              approx_pose(dq::from_rotation_translation(h.real, dq::Vector3<T>{1.5, 0, 0}), tol));
        const DQ<T> lt = dq::log(zt);
        CHECK(all_finite(lt));
        CHECK(dq::exp(lt) == approx_pose(zt, tol));
    }

    TEST_CASE_TEMPLATE(
        "extrapolating far outside [0, 1] keeps the output unit to 8 eps, rotation and dual part",
        T, float, double) {
        // |r|^2 - 1 = -6e-8 in float: inside the precondition's tolerance, as from_axis_angle
        // makes it.
        const dq::Quaternion<T> r = dq::from_axis_angle(dq::Vector3<T>{1, 2, 3}, T(0.12));
        const DQ<T> a = dq::from_rotation_translation(r, dq::Vector3<T>{0, 0, 0});
        const DQ<T> b = dq::from_rotation_translation(r, dq::Vector3<T>{1, 0, 0});
        const DQ<T> c = dq::from_rotation_translation(
            dq::from_axis_angle(dq::Vector3<T>{1, 2, 3}, T(0.13)), dq::Vector3<T>{1, 0, 0});
        const real input = std::fabs(real(dq::dot(r, r)) - 1);
        for (const T t : {T(3), T(-7), T(1e2), T(1e4), T(-1e4), T(1e6)}) {
            CAPTURE(t);
            const dq::Quaternion<T> q = dq::slerp(r, r, t);
            CHECK(std::fabs(real(dq::dot(q, q)) - 1) <= input + 8 * real(eps<T>()));
            for (const DQ<T>& z : {dq::sclerp(a, b, t), dq::seplerp(a, b, t),
                                   dq::kenlerp(a, b, t, T(2)), dq::sclerp(a, c, t)}) {
                CHECK(std::fabs(real(dq::dot(z.real, z.real)) - 1) <= input + 8 * real(eps<T>()));
                // r . d relative to the result's translation, as is_unit() weighs it.
                const real scale = std::fmax(real(1), translation_norm(z) / 2);
                CHECK(std::fabs(real(dq::dot(z.real, z.dual))) / scale <= 8 * real(eps<T>()));
            }
        }
    }

    TEST_CASE_TEMPLATE("batch functions at t = 1e20 compute without undefined behaviour", T, float,
                       double) {
        // Before: the lane rounding converted t phi to long (UBSan: outside the range of 'long').
        Rng rng{5};
        std::vector<DQ<T>> as, bs;
        for (int i = 0; i < 9; ++i) {
            as.push_back(random_pose<T>(rng));
            bs.push_back(random_pose<T>(rng));
        }
        std::vector<DQ<T>> out(as.size());
        for (const T t : {T(1e20), T(-1e20), std::numeric_limits<T>::max()}) {
            dq::batch::sclerp(as.data(), bs.data(), t, out.data(), as.size());
            for (std::size_t i = 0; i < as.size(); ++i) {
                CHECK(same(out[i], dq::sclerp(as[i], bs[i], t)));
            }
        }
    }

    TEST_CASE_TEMPLATE("from_matrix of a uniformly scaled rotation is the rotation, for any scale",
                       T, float, double) {
        const DQ<T> z = dq::from_rotation_translation(
            dq::from_axis_angle(dq::Vector3<T>{1, -2, 3}, T(2.5)), dq::Vector3<T>{4, 5, -6});
        const std::array<T, 16> m = dq::to_matrix(z);
        const std::vector<T> scales =
            is_float_v<T> ? std::vector<T>{T(1e13), T(1e-15), T(1e30), T(1e-30)}
                          : std::vector<T>{T(1e103), T(1e-110), T(1e300), T(1e-300)};
        for (const T s : scales) {
            CAPTURE(s);
            std::array<T, 16> scaled = m;
            for (const int i : {0, 1, 2, 4, 5, 6, 8, 9, 10})
                scaled[static_cast<std::size_t>(i)] *= s;
            CHECK(dq::from_matrix(scaled) == approx_pose(z, 8 * eps<T>()));
        }
    }
}
