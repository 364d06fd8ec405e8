// Degenerate and hostile inputs, series thresholds, preconditions. Reference values come from
// long-double closed forms in tests/support (never from the code under test).

#include <array>
#include <cmath>
#include <limits>
#include <stdexcept>

#include <doctest/doctest.h>

#include <dualquat/dualquat.hpp>

#include "support/test_support.hpp"

namespace dq = dualquat;
using namespace dualquat_test;

namespace {

// The series thresholds of dualquat::detail, on the variable they test (x = max(1, |tau|) phi
// for pow, phi for log and exp).
template <class T>
constexpr T small_threshold() {
    return dq::detail::SeriesThreshold<T>::small();
}
template <class T>
constexpr T cancelling_threshold() {
    return dq::detail::SeriesThreshold<T>::cancelling();
}

/// The screw motion (angle, d, l, m) rounded to T, and its tau-th power in long double.
template <class T>
struct Screw {
    real angle, distance;
    ref::Vec l, m;
    dq::DualQuaternion<T> element() const {
        return ref::to<T>(ref::from_screw(angle, distance, l, m));
    }
    dq::DualQuaternion<T> power(real tau) const {
        return ref::to<T>(ref::from_screw(tau * angle, tau * distance, l, m));
    }
};

/// A screw whose axis passes through p with direction l (unit), so m = p x l.
template <class T>
Screw<T> screw_through(real angle, real distance, ref::Vec l, ref::Vec p) {
    return {angle, distance, l, ref::cross(p, l)};
}

// The issue's accuracy bars: relative, translations relative to max(1, |t|).
template <class T>
constexpr T accuracy_bar() {
    return is_float_v<T> ? T(2.4e-6) : T(1e-14);
}

}  // namespace

TEST_SUITE("edge cases") {
    TEST_CASE_TEMPLATE("pow is continuous and accurate on both sides of every series threshold", T,
                       float, double) {
        const ref::Vec l = {real(0.48), real(-0.6), real(0.64)};  // unit
        const ref::Vec p = {real(3), real(-2), real(5)};
        for (const T threshold : {small_threshold<T>(), cancelling_threshold<T>()}) {
            for (const real tau : {real(-0.5), real(0.3), real(0.7), real(1.7), real(2)}) {
                const real x_scale = std::fmax(real(1), std::fabs(tau));
                for (const real side : {real(1) - real(1e-4), real(1) + real(1e-4)}) {
                    CAPTURE(threshold);
                    CAPTURE(tau);
                    CAPTURE(side);
                    // pow switches on x = max(1, |tau|) phi, phi = angle / 2.
                    const real phi = static_cast<real>(threshold) * side / x_scale;
                    const Screw<T> s = screw_through<T>(2 * phi, real(1.5), l, p);
                    const auto got = dq::pow(s.element(), static_cast<T>(tau));
                    CHECK(got == approx_dq(s.power(tau), accuracy_bar<T>(), 10));
                }
            }
        }
    }

    TEST_CASE_TEMPLATE("log and exp are continuous and accurate on both sides of their thresholds",
                       T, float, double) {
        const ref::Vec l = {real(0), real(0.6), real(0.8)};
        const ref::Vec p = {real(-4), real(1), real(2)};
        for (const T threshold : {small_threshold<T>(), cancelling_threshold<T>()}) {
            for (const real side : {real(1) - real(1e-4), real(1) + real(1e-4)}) {
                CAPTURE(threshold);
                CAPTURE(side);
                const real phi = static_cast<real>(threshold) * side;
                const Screw<T> s = screw_through<T>(2 * phi, real(-2.5), l, p);
                const auto z = s.element();
                const auto lg = dq::log(z);
                // log = (theta/2 l, (d l + theta m)/2), MATH.md 4.3.
                const ref::Vec om = (s.angle / 2) * s.l;
                const ref::Vec u = real(0.5) * (s.distance * s.l + s.angle * s.m);
                const dq::DualQuaternion<T> want =
                    ref::to<T>(ref::Dq{{0, om.x, om.y, om.z}, {0, u.x, u.y, u.z}});
                CHECK(lg == approx_dq(want, accuracy_bar<T>(), 10));
                // exp at the same |omega| = phi (exp switches on phi too).
                CHECK(dq::exp(want) == approx_dq(z, accuracy_bar<T>(), 10));
            }
        }
    }

    TEST_CASE_TEMPLATE("pure translations and the identity have exact powers, logs and screws", T,
                       float, double) {
        const dq::Vector3<T> t = {T(3), T(-4), T(12)};
        const auto z = dq::from_translation(t);
        for (const T tau : {T(-0.5), T(0), T(0.25), T(0.7), T(1), T(2), T(7)}) {
            CAPTURE(tau);
            CHECK(dq::pow(z, tau) == dq::from_translation(tau * t));
            CHECK(dq::pow(dq::DualQuaternion<T>::identity(), tau) ==
                  dq::DualQuaternion<T>::identity());
        }
        CHECK(dq::log(z) == dq::DualQuaternion<T>{{0, 0, 0, 0}, {0, t.x / 2, t.y / 2, t.z / 2}});
        CHECK(dq::exp(dq::log(z)) == z);
        const auto screw = dq::to_screw(z);
        CHECK(screw.angle == T(0));
        CHECK(screw.distance == T(13));
        CHECK(dq::norm(screw.direction - t / T(13)) <= 2 * std::numeric_limits<T>::epsilon());
        CHECK(screw.moment == dq::Vector3<T>{0, 0, 0});
        const auto id = dq::to_screw(dq::DualQuaternion<T>::identity());
        CHECK(id.angle == T(0));
        CHECK(id.distance == T(0));
        CHECK(id.direction == dq::Vector3<T>{0, 0, 1});
        CHECK(id.moment == dq::Vector3<T>{0, 0, 0});
        // r = -1: the same transform as the identity, the angle of this element is 2 pi.
        const auto full = dq::to_screw(-z);
        CHECK(full.angle ==
              doctest::Approx(2 * static_cast<double>(pi))
                  .epsilon(4 * static_cast<double>(std::numeric_limits<T>::epsilon())));
        CHECK(full.distance == T(13));
        CHECK(dq::from_screw(full) == approx_dq(-z, accuracy_bar<T>()));
    }

    TEST_CASE_TEMPLATE("sclerp between pure translations is the linear interpolation", T, float,
                       double) {
        const dq::Vector3<T> ta = {T(1), T(-2), T(3)}, tb = {T(-5), T(4), T(0.5)};
        const auto a = dq::from_translation(ta), b = dq::from_translation(tb);
        for (const T tau : {T(-0.5), T(0), T(0.25), T(0.5), T(1), T(1.5), T(2)}) {
            CAPTURE(tau);
            const auto want = dq::from_translation((T(1) - tau) * ta + tau * tb);
            CHECK(dq::sclerp(a, b, tau) == approx_pose(want, accuracy_bar<T>()));
            CHECK(dq::seplerp(a, b, tau) == approx_pose(want, accuracy_bar<T>()));
            CHECK(dq::kenlerp(a, b, tau, T(2)) == approx_pose(want, accuracy_bar<T>()));
            if (tau >= T(0) && tau <= T(1)) {
                CHECK(dq::dlb(a, b, tau) == approx_pose(want, accuracy_bar<T>()));
            }
        }
    }

    TEST_CASE_TEMPLATE("interpolating a pose with its negation stays at that pose", T, float,
                       double) {
        Rng rng(11);
        for (int i = 0; i < 200; ++i) {
            CAPTURE(i);
            const auto a = random_pose<T>(rng, 100);
            const T tau = rng.uniform(T(-0.5), T(2));
            const real scale = translation_norm(a);
            CHECK(dq::sclerp(a, -a, tau) == approx_pose(a, accuracy_bar<T>(), scale));
            CHECK(dq::seplerp(a, -a, tau) == approx_pose(a, accuracy_bar<T>(), scale));
            CHECK(dq::dlb(a, -a, tau) == approx_pose(a, accuracy_bar<T>(), scale));
            CHECK(dq::kenlerp(a, -a, tau, T(2)) == approx_pose(a, accuracy_bar<T>(), scale));
        }
    }

    TEST_CASE_TEMPLATE("a relative rotation of exactly pi keeps B's sign, deterministically", T,
                       float, double) {
        // r_A . r_B = 0 exactly: both directions are shortest; the rule keeps B as given.
        const auto a = dq::DualQuaternion<T>::identity();
        const auto b = dq::from_rotation(dq::Quaternion<T>{0, 0, 0, 1});  // pi about +z
        const auto mid = dq::sclerp(a, b, T(0.5));
        const auto mid_neg = dq::sclerp(a, -b, T(0.5));
        const T h = std::sqrt(T(0.5));
        CHECK(mid ==
              approx_pose(dq::from_rotation(dq::Quaternion<T>{h, 0, 0, h}), accuracy_bar<T>()));
        CHECK(mid_neg ==
              approx_pose(dq::from_rotation(dq::Quaternion<T>{h, 0, 0, -h}), accuracy_bar<T>()));
        CHECK(dq::from_rotation(dq::slerp(a.real, b.real, T(0.5))) ==
              approx_pose(mid, accuracy_bar<T>()));
    }

    TEST_CASE_TEMPLATE("dlb is finite for any t, also far outside [0, 1]", T, float, double) {
        Rng rng(5);
        for (int i = 0; i < 100; ++i) {
            const auto a = random_pose<T>(rng), b = random_pose<T>(rng);
            for (const T tau : {T(-1e6), T(-10), T(0.5), T(10), T(1e6)}) {
                CAPTURE(i);
                CAPTURE(tau);
                const auto z = dq::dlb(a, b, tau);
                CHECK(all_finite(z));
                CHECK(unit_defect(z) <= static_cast<real>(unit_tol<T>()));
            }
        }
    }

    TEST_CASE_TEMPLATE("integer powers of a near-full turn keep their digits", T, float, double) {
        // theta = 2 pi - delta: w close to -1. MATH.md §7 item 8: the naive sin(tau phi) / s loses
        // ~1/delta digits; the complement form must not.
        const ref::Vec l = {real(0.6), real(0), real(0.8)};
        const ref::Vec p = {real(1), real(2), real(-1)};
        for (const real delta : {real(1e-3), real(1e-6), real(1e-9), real(1e-12)}) {
            const Screw<T> s = screw_through<T>(2 * pi - delta, real(0.75), l, p);
            const auto z = s.element();
            REQUIRE(z.real.w < T(0));
            const auto z2 = z * z;
            const auto zinv = dq::conjugate(z);
            const auto z3 = z2 * z;
            CAPTURE(delta);
            CHECK(dq::pow(z, T(2)) == approx_dq(z2, accuracy_bar<T>(), 10));
            CHECK(dq::pow(z, T(-1)) == approx_dq(zinv, accuracy_bar<T>(), 10));
            CHECK(dq::pow(z, T(3)) == approx_dq(z3, accuracy_bar<T>(), 10));
            CHECK(dq::pow(z, T(1)) == approx_dq(z, accuracy_bar<T>(), 10));
            CHECK(dq::pow(z, T(0)) ==
                  approx_dq(dq::DualQuaternion<T>::identity(), accuracy_bar<T>()));
        }
    }

    TEST_CASE_TEMPLATE("powers of elements past a half turn follow the group law", T, float,
                       double) {
        // w < 0: pow is the power of this exact element (the long way round), so
        // pow(z, a) pow(z, b) = pow(z, a + b) still holds, and pow(z, 1/2)^2 = z.
        Rng rng(17);
        for (int i = 0; i < 300; ++i) {
            CAPTURE(i);
            auto z = random_pose<T>(rng);
            if (z.real.w > T(0)) z = -z;
            if (z.real.w > T(-0.05)) continue;  // keep away from w = 0 (both branches valid)
            const T a = rng.uniform(T(-1), T(2)), b = rng.uniform(T(-1), T(2));
            const auto lhs = dq::pow(z, a) * dq::pow(z, b);
            // The result's dual part grows like 1/sin(theta/2): scale the bar by it.
            const real w = static_cast<real>(z.real.w);
            const real scale = 10 / std::sqrt(1 - w * w);
            CHECK(lhs == approx_dq(dq::pow(z, a + b), chained_tol<T>(), scale));
            const auto half = dq::pow(z, T(0.5));
            CHECK(half * half == approx_dq(z, chained_tol<T>(), scale));
        }
    }

    TEST_CASE_TEMPLATE("a full turn r = -1 has a power and a log by the screw convention", T, float,
                       double) {
        const dq::Vector3<T> t = {T(0), T(3), T(4)};
        const auto z = -dq::from_translation(t);  // r = -1, t = (0, 3, 4)
        // screw (2 pi, 5, t/5, 0): the half power is pi about t/5 with translation t/2.
        const auto half = dq::pow(z, T(0.5));
        const auto want =
            dq::from_rotation_translation(dq::Quaternion<T>{0, 0, T(0.6), T(0.8)}, T(0.5) * t);
        CHECK(half == approx_pose(want, accuracy_bar<T>()));
        CHECK(dq::exp(dq::log(z)) == approx_dq(z, accuracy_bar<T>()));
        CHECK(dq::pow(z, T(2)) == approx_dq(z * z, accuracy_bar<T>()));
        const auto zero_t = dq::pow(-dq::DualQuaternion<T>::identity(), T(0.5));
        CHECK(zero_t ==
              approx_dq(dq::from_rotation(dq::Quaternion<T>{0, 0, 0, 1}), accuracy_bar<T>()));
    }

    TEST_CASE_TEMPLATE("to_screw is finite and right for rotations below the square-root underflow",
                       T, float, double) {
        // |v| so small that |v|^2 underflows: the direction must still be v / |v|.
        const T tiny = std::numeric_limits<T>::min() * T(64);  // normal, its square is 0
        const dq::DualQuaternion<T> z = dq::from_rotation_translation(
            dq::Quaternion<T>{1, T(0.6) * tiny, T(0.8) * tiny, 0}, dq::Vector3<T>{1, 2, 3});
        const auto s = dq::to_screw(z);
        CHECK(s.direction.x == doctest::Approx(0.6).epsilon(1e-6));
        CHECK(s.direction.y == doctest::Approx(0.8).epsilon(1e-6));
        CHECK(s.direction.z == T(0));
        CHECK(std::isfinite(s.angle));
        CHECK(std::isfinite(s.distance));
        CHECK(std::isfinite(s.moment.z));  // huge (|t_perp| / theta) but representable? else inf
        CHECK(!std::isnan(s.moment.x));
        CHECK(!std::isnan(s.moment.y));
    }

    TEST_CASE_TEMPLATE("normalize works for any nonzero scale of the real part", T, float, double) {
        const auto z = dq::from_rotation_translation(
            dq::from_axis_angle(dq::Vector3<T>{0, 0, 1}, T(1)), dq::Vector3<T>{4, 5, 6});
        // From just above the subnormals (below, the input itself loses digits) to near overflow of
        // the components themselves (|d| is about 5 here).
        for (const T k : {T(1e-30), std::numeric_limits<T>::min() * T(1e4), T(1e-3), T(7), T(1e30),
                          std::numeric_limits<T>::max() / T(64)}) {
            CAPTURE(k);
            dq::DualQuaternion<T> scaled = k * z;
            scaled.dual = scaled.dual + (k * T(0.25)) * z.real;  // a component along r: r.d != 0
            const auto n = dq::normalize(scaled);
            CHECK(unit_defect(n) <= static_cast<real>(unit_tol<T>()));
            CHECK(n == approx_pose(z, accuracy_bar<T>() * 4));
            const auto maybe = dq::try_normalize(scaled);
            REQUIRE(maybe.has_value());
            CHECK(*maybe == n);
        }
    }

    TEST_CASE_TEMPLATE("is_unit accepts large translations and rejects drift", T, float, double) {
        Rng rng(3);
        for (int i = 0; i < 100; ++i) {
            CAPTURE(i);
            const auto z = random_pose<T>(rng, 1e6);
            CHECK(dq::is_unit(z));
        }
        auto z = dq::from_translation(dq::Vector3<T>{T(1e6), 0, 0});
        CHECK(dq::is_unit(z));
        z.real.w = T(1.01);
        CHECK_FALSE(dq::is_unit(z));
        z.real.w = T(1);
        z.dual.w = T(1e6) * T(0.01);  // r.d = 1e4 = 1 % of |d|
        CHECK_FALSE(dq::is_unit(z));
        CHECK_FALSE(dq::is_unit(dq::DualQuaternion<T>{}));
        const T nan = std::numeric_limits<T>::quiet_NaN();
        CHECK_FALSE(dq::is_unit(dq::DualQuaternion<T>{{nan, 0, 0, 0}, {0, 0, 0, 0}}));
    }

    TEST_CASE_TEMPLATE("from_matrix returns the nearest rotation of a matrix with scale or shear",
                       T, float, double) {
        const auto z = dq::from_rotation_translation(
            dq::from_axis_angle(dq::Vector3<T>{T(0.6), 0, T(0.8)}, T(2.5)),
            dq::Vector3<T>{1, -2, 3});
        const std::array<T, 16> m = dq::to_matrix(z);
        SUBCASE("non-uniform scale M = R diag(s): the rotation is R") {
            std::array<T, 16> scaled = m;
            const T s[3] = {T(2), T(0.5), T(30)};
            for (int c = 0; c < 3; ++c) {
                for (int r = 0; r < 3; ++r) scaled[static_cast<std::size_t>(4 * c + r)] *= s[c];
            }
            CHECK(dq::from_matrix(scaled) == approx_pose(z, single_op_tol<T>()));
        }
        SUBCASE("shear: the result U is the polar factor, U^T M symmetric positive definite") {
            std::array<T, 16> sheared = m;
            // M' = M (I + 0.4 e_x e_y^T): column 1 += 0.4 column 0.
            for (int r = 0; r < 3; ++r) {
                sheared[static_cast<std::size_t>(4 + r)] += T(0.4) * m[static_cast<std::size_t>(r)];
            }
            const auto u = dq::to_matrix(dq::from_matrix(sheared));
            real p[3][3];  // P = U^T M'
            for (int i = 0; i < 3; ++i) {
                for (int j = 0; j < 3; ++j) {
                    p[i][j] = 0;
                    for (int k = 0; k < 3; ++k) {
                        p[i][j] += static_cast<real>(u[static_cast<std::size_t>(4 * i + k)]) *
                                   static_cast<real>(sheared[static_cast<std::size_t>(4 * j + k)]);
                    }
                }
            }
            const real tol = static_cast<real>(single_op_tol<T>());
            CHECK(std::fabs(p[0][1] - p[1][0]) <= tol);
            CHECK(std::fabs(p[0][2] - p[2][0]) <= tol);
            CHECK(std::fabs(p[1][2] - p[2][1]) <= tol);
            CHECK(p[0][0] > 0);
            CHECK(p[0][0] * p[1][1] - p[0][1] * p[1][0] > 0);
            // and it is not simply R: the shear rotated the frame
            CHECK(dq::from_matrix(sheared) != approx_pose(z, T(1e-2)));
        }
        SUBCASE("a reflection or a singular block violates the precondition") {
            std::array<T, 16> mirrored = m;
            for (int r = 0; r < 3; ++r) mirrored[static_cast<std::size_t>(r)] *= T(-1);
            CHECK_THROWS_AS((void)dq::from_matrix(mirrored), std::logic_error);
            std::array<T, 16> flat = m;
            for (int r = 0; r < 3; ++r) flat[static_cast<std::size_t>(8 + r)] = T(0);
            CHECK_THROWS_AS((void)dq::from_matrix(flat), std::logic_error);
        }
    }

    TEST_CASE_TEMPLATE("violated preconditions are reported, not silently computed", T, float,
                       double) {
        const dq::DualQuaternion<T> zero{};
        const auto a = dq::from_translation(dq::Vector3<T>{1, 2, 3});
        const dq::DualQuaternion<T> twice = T(2) * a;
        CHECK_THROWS_AS((void)dq::normalize(zero), std::logic_error);
        CHECK_THROWS_AS((void)dq::inverse(zero), std::logic_error);
        CHECK_THROWS_AS((void)dq::normalize(dq::Quaternion<T>{}), std::logic_error);
        CHECK_THROWS_AS((void)dq::sclerp(a, twice, T(0.5)), std::logic_error);
        CHECK_THROWS_AS((void)dq::seplerp(twice, a, T(0.5)), std::logic_error);
        CHECK_THROWS_AS((void)dq::dlb(a, twice, T(0.5)), std::logic_error);
        CHECK_THROWS_AS((void)dq::kenlerp(a, twice, T(0.5), T(1)), std::logic_error);
        CHECK_THROWS_AS((void)dq::pow(twice, T(0.5)), std::logic_error);
        CHECK_THROWS_AS((void)dq::log(twice), std::logic_error);
        CHECK_THROWS_AS((void)dq::to_screw(twice), std::logic_error);
        CHECK_THROWS_AS((void)dq::from_axis_angle(dq::Vector3<T>{0, 0, 0}, T(1)), std::logic_error);
        CHECK_THROWS_AS(
            (void)dq::from_screw(dq::ScrewParameters<T>{T(1), T(0), {1, 1, 0}, {0, 0, 0}}),
            std::logic_error);
        CHECK_THROWS_AS(
            (void)dq::from_screw(dq::ScrewParameters<T>{T(1), T(0), {1, 0, 0}, {1, 0, 0}}),
            std::logic_error);
        CHECK_FALSE(dq::try_normalize(zero).has_value());
        // Slightly non-unit input is accepted (within Tolerance<T>::unit()).
        const dq::DualQuaternion<T> nearly = (T(1) + T(0.1) * dq::Tolerance<T>::unit()) * a;
        CHECK_NOTHROW((void)dq::sclerp(a, nearly, T(0.5)));
    }

    TEST_CASE_TEMPLATE("slightly non-unit input costs about its unit defect, no more", T, float,
                       double) {
        Rng rng(23);
        // |r|^2 - 1 = 2 defect: within the precondition's tolerance.
        const T defect = T(0.25) * dq::Tolerance<T>::unit();
        for (int i = 0; i < 200; ++i) {
            CAPTURE(i);
            const auto a = random_pose<T>(rng), b = random_pose<T>(rng);
            const T tau = rng.uniform(T(-0.5), T(1.5));
            const auto a1 = (T(1) + defect) * a;
            const auto b1 = (T(1) - defect) * b;
            // First order in the defect (worst case, errors relative to 20 > |t_in| = 10 sqrt(3)):
            // a translation read from (1 + defect) zeta is (1 + 2 defect) t.
            // - sclerp: the result is (1 + defect) times a unit one; |t_out| <= 35: 3.5 defect;
            // - dlb normalizes: only the blend weights shift, by defect: < 4 defect;
            // - seplerp: two reads weighted |1 - tau| + |tau| <= 2, plus the (1 + defect) rotation
            //   of the output: 6.9 defect;
            // - kenlerp at beta = 2: -1 chord + 2 screw, then the output rotation: 21 defect.
            const T bar = T(4) * defect;
            CHECK(dq::sclerp(a1, b1, tau) == approx_pose(dq::sclerp(a, b, tau), bar, 20));
            CHECK(dq::dlb(a1, b1, tau) == approx_pose(dq::dlb(a, b, tau), bar, 20));
            CHECK(dq::seplerp(a1, b1, tau) == approx_pose(dq::seplerp(a, b, tau), 2 * bar, 20));
            CHECK(dq::kenlerp(a1, b1, tau, T(2)) ==
                  approx_pose(dq::kenlerp(a, b, tau, T(2)), 6 * bar, 20));
        }
    }

}  // TEST_SUITE
