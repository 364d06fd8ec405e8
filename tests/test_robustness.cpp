// Iteration and drift: what happens when results are fed back in, as engines do every frame.
//
// - a = interpolate(a, b, 0.1) repeated (exponential smoothing towards a target) must converge
//   to b and then stay there: unit, within the chained tolerance, at any number of steps.
//   (Magnum's ScLERP stalls 8e-3 rad short of b in float; a drifting unit defect would instead
//   trip the precondition or overflow after a few hundred frames.)
// - 10^6 chained products leave the unit manifold by at most about one ulp per product, and
//   normalize() brings them back without moving the pose.
// - Round trips (screw, exp/log, matrix, pow) repeated on canonical (w >= 0) poses drift by a
//   few ulps per trip, no more.
//
// Fixed seeds; about a second in a Debug build. Tolerances: MATH.md §7 (tests/support).

#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <vector>

#include <doctest/doctest.h>

#include "support/test_support.hpp"

namespace {

using namespace dualquat_test;
template <class T>
using DQ = dq::DualQuaternion<T>;

template <class T>
constexpr real eps() {
    return static_cast<real>(std::numeric_limits<T>::epsilon());
}

/// A start pose, a target, and what makes the pair hard.
template <class T>
struct Pair {
    DQ<T> a, b;
    const char* kind;
};

/// The hard categories of the property tests, for iteration: random poses (|t| up to 10 and
/// 1e3), tiny and near-pi relative angles (the latter needs the shortest-path flip at every
/// step), pure translations, |t| = 1e6, and B = -A (the same pose).
template <class T>
std::vector<Pair<T>> iteration_pairs(std::uint64_t seed) {
    Rng rng{seed};
    std::vector<Pair<T>> pairs;
    pairs.reserve(20);
    for (int i = 0; i < 6; ++i) {
        pairs.push_back({random_pose<T>(rng), random_pose<T>(rng), "random, |t| <= 10"});
    }
    for (int i = 0; i < 3; ++i) {
        pairs.push_back({random_pose<T>(rng, 1e3), random_pose<T>(rng, 1e3), "random, |t| <= 1e3"});
    }
    for (int i = 0; i < 3; ++i) {
        const DQ<T> a = random_pose<T>(rng);
        pairs.push_back({a, pose_with_relative_angle(rng, a, 1e-4, 1e-2), "relative angle 1e-4"});
    }
    for (int i = 0; i < 3; ++i) {
        const DQ<T> a = random_pose<T>(rng);
        pairs.push_back({a, pose_with_relative_angle(rng, a, 3.1), "relative angle 3.1"});
    }
    for (int i = 0; i < 2; ++i) {
        const DQ<T> a = random_pose<T>(rng);
        pairs.push_back({a, pose_with_relative_angle(rng, a, 0.0), "relative pure translation"});
    }
    for (int i = 0; i < 2; ++i) {
        const ref::Dq big = ref::from_rt(random_unit_quat(rng), real(1e6) * random_direction(rng));
        const DQ<T> a = ref::to<T>(big);
        pairs.push_back({a, pose_with_relative_angle(rng, a, 1.0, 1e3), "|t| = 1e6"});
    }
    const DQ<T> a = random_pose<T>(rng);
    pairs.push_back({a, -a, "B = -A"});
    return pairs;
}

/// The rotation angle between the poses a and b, either sign (in reference precision).
template <class T>
real relative_angle(const DQ<T>& a, const DQ<T>& b) {
    const ref::Quat q = ref::conj(ref::of(a).r) * ref::of(b).r;
    return 2 * std::atan2(ref::norm(ref::vec(q)), std::fabs(q.w));
}

constexpr int kSteps = 3000;   // beyond where a (1 + t^2)-per-step drift would show in double
constexpr int kSettled = 400;  // 0.9^400 < 1e-18: the geometric approach is over

/// a = step(a, b) repeated kSteps times: after kSettled steps, a must be b (pose within the
/// chained tolerance, rotation within the atan2 angle tolerance) and unit, at every later step.
template <class T, class Step>
void check_converges_and_stays(const Pair<T>& p, Step step) {
    INFO("pair: ", doctest::String(p.kind));
    const real scale = worst(translation_norm(p.a), translation_norm(p.b));
    DQ<T> a = p.a;
    real worst_pose = 0;
    real worst_angle = 0;
    real worst_defect = 0;
    for (int n = 1; n <= kSteps; ++n) {
        a = step(a, p.b);
        if (n >= kSettled) {
            worst_pose = worst(worst_pose, pose_error(a, p.b, scale).value());
            worst_angle = worst(worst_angle, relative_angle(a, p.b));
            worst_defect = worst(worst_defect, unit_defect(a));
        }
    }
    CAPTURE(worst_pose);
    CAPTURE(worst_angle);
    CAPTURE(worst_defect);
    CHECK(worst_pose <= chained_tol<T>());
    CHECK(worst_angle <= angle_tol<T>());
    CHECK(worst_defect <= unit_tol<T>());
    CHECK(a == approx_pose(p.b, chained_tol<T>(), scale));
}

/// sin and cos of exact binary x next to k pi / 2 (where they are tiny and only an exact
/// argument reduction keeps their relative accuracy) and elsewhere, up to the reduction limit of
/// dualquat::detail::sincos (1e5 double, 800 float). References: mpmath at 50 digits, as
/// literals, so that they do not depend on the flags the test is compiled with (under
/// -ffast-math GCC evaluates std::sin(long double) with the x87 fsin: 7e-11 relative at 5e4).
struct SinCosCase {
    double x;
    real sin, cos;
};
constexpr SinCosCase kSinCosDouble[] = {
    {0x1.921fb54442d18p+0, 9.99999999999999999999999999999998125e-1L,
     6.12323399573676588613032966137500146e-17L},
    {0x1.921fb54442d18p+1, 1.22464679914735317722606593227499800e-16L,
     -9.99999999999999999999999999999992501e-1L},
    {0x1.2d97c7f3321d2p+2, -9.99999999999999999999999999999983128e-1L,
     -1.83697019872102976583909889841249126e-16L},
    {0x1.5fdbbe9bba775p+3, -9.99999999999999999999999999999908140e-1L,
     -4.28626379701573612029123076296237246e-16L},
    {0x1.921fb54442d18p+6, -3.91886975727153016712341098326997269e-15L,
     9.99999999999999999999999999992321230e-1L},
    {0x1.8fc485b45c6d5p+9, 9.99999999999999999999999999132081826e-1L,
     -4.16633693771101306913868594383055704e-14L},
    {0x1.88b2f704a940ap+10, 6.66653524794503745954990715009326514e-14L,
     9.99999999999999999999999997777865389e-1L},
    {0x1.9639000140efep+15, -3.99590525351957891123027638637000406e-13L,
     -9.99999999999999999999999920163706024e-1L},
    {0x1.869e77079fdc2p+16, 9.99999999999999999999999992145412567e-1L,
     -1.25336247215584771725811999105035857e-13L},
    {0x1.0000000000000p-1, 4.79425538604203000273287935215571388e-1L,
     8.77582561890372716116281582603829652e-1L},
    {0x1.4000000000000p+1, 5.98472144103956494051854702186162272e-1L,
     -8.01143615546933714833502790467351664e-1L},
    {0x1.9100000000000p+6, -2.77282856454851303353672057019435887e-1L,
     9.60788331276061203442344561362049986e-1L},
    {0x1.a862400000000p+15, 1.52970268643462173048337735987064501e-1L,
     -9.88230791319086056672973732224001233e-1L},
    {0x1.869f800000000p+16, 5.10491615074779813644375342710255607e-1L,
     -8.59882730922271074376846500979509171e-1L},
};
constexpr SinCosCase kSinCosFloat[] = {
    // x exactly representable in float
    {0x1.921fb60000000p+0, 9.99999999999999044657192052540821978e-1L,
     -4.37113900018624143885728940026521523e-8L},
    {0x1.921fb60000000p+1, -8.74227800037247452584216606738406423e-8L,
     -9.99999999999996178628768210165113271e-1L},
    {0x1.2d97c80000000p+2, -9.99999999999999928898613069292507661e-1L,
     1.19248804548060346424555659005059016e-8L},
    {0x1.5fdbbe0000000p+3, -9.99999999999957930649629519738589359e-1L,
     -2.90066717740865184202018441472856856e-7L},
    {0x1.921fb60000000p+6, 2.79752896011554642299878480397428705e-6L,
     9.99999999996086915858649758621681171e-1L},
    {0x1.8efb760000000p+8, -2.28120563371326576298300888312188611e-6L,
     -9.99999999997398050428354043708116049e-1L},
    {0x1.8fc4860000000p+9, 9.99999999959348060425741943285839079e-1L,
     -9.01686637068907289000324245708034668e-6L},
    {0x1.0000000000000p-1, 4.79425538604203000273287935215571388e-1L,
     8.77582561890372716116281582603829652e-1L},
    {0x1.4000000000000p+1, 5.98472144103956494051854702186162272e-1L,
     -8.01143615546933714833502790467351664e-1L},
    {0x1.9100000000000p+6, -2.77282856454851303353672057019435887e-1L,
     9.60788331276061203442344561362049986e-1L},
    {0x1.84e0000000000p+9, -9.78894090706290524387178065654090839e-1L,
     2.04368195129048050244024847888531901e-1L},
};
/// atan2(s, w) in the first quadrant; s, w exactly representable in float.
struct Atan2Case {
    double s, w;
    real angle;
};
constexpr Atan2Case kAtan2[] = {
    {0x1.4484c00000000p-100, 0x1.0000000000000p+0, 1.00000000317107685097105134713526475e-30L},
    {0x1.5798ee0000000p-27, 0x1.0000000000000p+0, 9.99999993922528995744517556605992290e-9L},
    {0x1.99999a0000000p-4, 0x1.cccccc0000000p-1, 1.10657225716932713959077162126553014e-1L},
    {0x1.975f5e0000000p-3, 0x1.0000000000000p+0, 1.96349540700295361858108386438189309e-1L},
    {0x1.0000000000000p+0, 0x1.0000000000000p+0, 7.85398163397448309615660845819875721e-1L},
    {0x1.8000000000000p+1, 0x1.0000000000000p+2, 6.43501108793284386802809228717322638e-1L},
    {0x1.0000000000000p+0, 0x1.5798ee0000000p-27, 1.57079631679489668000603173419457588L},
    {0x1.0000000000000p+0, 0x0.0p+0, 1.57079632679489661923132169163975144L},
    {0x1.0000000000000p-1, 0x1.0000000000000p-4, 1.44644133224813518419996684247588042L},
};

}  // namespace

TEST_SUITE("robustness") {
    TEST_CASE_TEMPLATE("a = sclerp(a, b, 0.1) repeated converges to b and stays unit", T, float,
                       double) {
        for (const Pair<T>& p : iteration_pairs<T>(301)) {
            check_converges_and_stays(
                p, [](const DQ<T>& a, const DQ<T>& b) { return dq::sclerp(a, b, T(0.1)); });
        }
    }

    TEST_CASE_TEMPLATE("a = seplerp / dlb / kenlerp(a, b, 0.1) repeated converges to b", T, float,
                       double) {
        const std::vector<Pair<T>> pairs = iteration_pairs<T>(302);
        SUBCASE("seplerp") {
            for (const Pair<T>& p : pairs) {
                check_converges_and_stays(
                    p, [](const DQ<T>& a, const DQ<T>& b) { return dq::seplerp(a, b, T(0.1)); });
            }
        }
        SUBCASE("dlb") {
            for (const Pair<T>& p : pairs) {
                check_converges_and_stays(
                    p, [](const DQ<T>& a, const DQ<T>& b) { return dq::dlb(a, b, T(0.1)); });
            }
        }
        SUBCASE("kenlerp, beta = 0.5 and 2") {
            for (const Pair<T>& p : pairs) {
                check_converges_and_stays(p, [](const DQ<T>& a, const DQ<T>& b) {
                    return dq::kenlerp(a, b, T(0.1), T(0.5));
                });
                check_converges_and_stays(p, [](const DQ<T>& a, const DQ<T>& b) {
                    return dq::kenlerp(a, b, T(0.1), T(2));
                });
            }
        }
    }

    TEST_CASE_TEMPLATE("chasing a moving target: a = interpolate(a, b_n, 0.1) stays unit", T, float,
                       double) {
        // The target moves every step, so the iterate never settles at a fixed point: a unit
        // defect that an interpolator passes on with a gain above 1 grows without bound here.
        Rng rng{308};
        const DQ<T> start = random_pose<T>(rng);
        const DQ<T> delta = ref::to<T>(
            ref::from_screw(real(0.02), real(0.05), random_direction(rng), ref::Vec{0, 0, 0}));
        DQ<T> b = start;
        DQ<T> s = start;
        DQ<T> e = start;
        DQ<T> d = start;
        DQ<T> k = start;
        real worst_defect = 0;
        for (int n = 1; n <= kSteps; ++n) {
            b = b * delta;
            if (n % 100 == 0) {
                b = dq::normalize(b);
            }
            s = dq::sclerp(s, b, T(0.1));
            e = dq::seplerp(e, b, T(0.1));
            d = dq::dlb(d, b, T(0.1));
            k = dq::kenlerp(k, b, T(0.1), T(2));
            worst_defect = worst(worst(worst_defect, unit_defect(s)), unit_defect(k));
            worst_defect = worst(worst(worst_defect, unit_defect(e)), unit_defect(d));
        }
        CAPTURE(worst_defect);
        CHECK(worst_defect <= unit_tol<T>());
        // Steady state: the lag of exponential smoothing with gain 0.1 is 9 steps of the target.
        const real scale = translation_norm(b);
        CHECK(s == approx_pose(b * dq::pow(delta, T(-9)), T(0.05), scale));
    }

    TEST_CASE_TEMPLATE(
        "the sclerp and seplerp iterations follow their path: n steps of 0.1 are "
        "one step of 1 - 0.9^n",
        T, float, double) {
        // ScLERP and SEP are one-parameter families along a fixed path, so
        // interp(interp(a, b, s), b, t) = interp(a, b, s + t - s t). Errors add up over the steps.
        for (const Pair<T>& p : iteration_pairs<T>(303)) {
            INFO("pair: ", doctest::String(p.kind));
            const real scale = worst(translation_norm(p.a), translation_norm(p.b));
            DQ<T> s = p.a;
            DQ<T> e = p.a;
            real remaining = 1;  // 0.9^n
            for (int n = 1; n <= 20; ++n) {
                s = dq::sclerp(s, p.b, T(0.1));
                e = dq::seplerp(e, p.b, T(0.1));
                remaining *= real(0.9);
            }
            const T t = static_cast<T>(1 - remaining);
            CHECK(s == approx_pose(dq::sclerp(p.a, p.b, t), chained_tol<T>(), scale));
            CHECK(e == approx_pose(dq::seplerp(p.a, p.b, t), chained_tol<T>(), scale));
        }
    }

    TEST_CASE_TEMPLATE("10^6 chained products drift by at most one ulp each; normalize restores", T,
                       float, double) {
        Rng rng{304};
        std::array<DQ<T>, 16> steps{};
        for (DQ<T>& z : steps) {
            z = random_pose<T>(rng, 1);
        }
        DQ<T> chain = DQ<T>::identity();
        for (int n = 1; n <= 1000000; ++n) {
            chain = chain * steps[static_cast<std::size_t>(n) % steps.size()];
            if (n == 1000 || n == 10000 || n == 100000 || n == 1000000) {
                CAPTURE(n);
                const real defect = unit_defect(chain);
                CAPTURE(defect);
                CHECK(defect <= n * eps<T>());
                const DQ<T> unit = dq::normalize(chain);
                CHECK(dq::is_unit(unit));
                CHECK(unit_defect(unit) <= unit_tol<T>());
                // Normalizing removes the defect and nothing else: t is read |r|^2 times too
                // long from the drifted chain, so the two agree to about the defect.
                CHECK(unit == approx_pose(chain, static_cast<T>(2 * defect) + unit_tol<T>()));
            }
        }
    }

    TEST_CASE_TEMPLATE("renormalizing every 1000 products keeps a chain unit forever", T, float,
                       double) {
        // The guidance of the README: float drifts up to ~0.1 ulp per product here, the
        // precondition tolerance (Tolerance<T>::unit(), 3.5e-4 in float) is reached after a few
        // 10^4 products; renormalizing every 10^3 keeps the defect below 10^3 ulps.
        Rng rng{305};
        std::array<DQ<T>, 16> steps{};
        for (DQ<T>& z : steps) {
            z = random_pose<T>(rng, 1);
        }
        DQ<T> chain = DQ<T>::identity();
        real worst_defect = 0;
        for (int n = 1; n <= 200000; ++n) {
            chain = chain * steps[static_cast<std::size_t>(n) % steps.size()];
            if (n % 1000 == 0) {
                worst_defect = worst(worst_defect, unit_defect(chain));
                chain = dq::normalize(chain);
            }
        }
        CAPTURE(worst_defect);
        CHECK(worst_defect <= 1000 * eps<T>());
        CHECK(dq::is_unit(chain));
    }

    TEST_CASE_TEMPLATE("normalize repeated does not drift: a fixed point for unit input", T, float,
                       double) {
        // Engines renormalize every frame "to be safe": that must not move the pose. Unit input
        // is a fixed point to rounding (also under -ffast-math, where 1 / sqrt may be an
        // approximation refined by one Newton step).
        Rng rng{306};
        for (int i = 0; i < 50; ++i) {
            CAPTURE(i);
            const DQ<T> x = random_pose<T>(rng, 100);
            DQ<T> z = x;
            for (int n = 0; n < 1000; ++n) {
                z = dq::normalize(z);
            }
            CHECK(z == approx_dq(x, T(8) * std::numeric_limits<T>::epsilon()));
        }
    }

    TEST_CASE_TEMPLATE("normalize repeated on far-from-unit input stays at its projection", T,
                       float, double) {
        // Scaled by up to 1e3 either way, with a dual part along r up to 1e3 times |r|: the first
        // call removes it (leaving a rounding residue relative to what it removed), later calls
        // may move the element by a few ulps (measured: 20 eps in 1000 calls; under -ffast-math
        // in float 180 eps), never the pose beyond the chained tolerance.
        Rng rng{309};
        for (int i = 0; i < 50; ++i) {
            CAPTURE(i);
            const real k = std::pow(real(10), static_cast<real>(rng.uniform(-3.0, 3.0)));
            const DQ<T> x = random_pose<T>(rng, 100);
            DQ<T> z = {static_cast<T>(k) * x.real,
                       static_cast<T>(k) * x.dual + rng.uniform(T(-1), T(1)) * x.real};
            // The projection in reference precision: r / |r|, (d - r (r.d) / |r|^2) / |r|.
            const ref::Dq zr = ref::of(z);
            const real n2 = zr.r.w * zr.r.w + zr.r.x * zr.r.x + zr.r.y * zr.r.y + zr.r.z * zr.r.z;
            const real rd = zr.r.w * zr.d.w + zr.r.x * zr.d.x + zr.r.y * zr.d.y + zr.r.z * zr.d.z;
            const real inv = 1 / std::sqrt(n2);
            const DQ<T> expected = ref::to<T>(ref::Dq{
                inv * zr.r, inv * ref::Quat{zr.d.w - rd / n2 * zr.r.w, zr.d.x - rd / n2 * zr.r.x,
                                            zr.d.y - rd / n2 * zr.r.y, zr.d.z - rd / n2 * zr.r.z}});
            for (int n = 0; n < 1000; ++n) {
                z = dq::normalize(z);
            }
            CHECK(z == approx_pose(expected, chained_tol<T>()));
            CHECK(unit_defect(z) <= unit_tol<T>());
        }
    }

    TEST_CASE_TEMPLATE("round trips repeated 100 times on w >= 0 poses drift a few ulps per trip",
                       T, float, double) {
        // Near a full turn (w -> -1) log, pow and to_screw are ill-conditioned by nature (their
        // notes); canonical poses are the case of repeated round trips in practice.
        constexpr int trips = 100;
        const T bar = static_cast<T>(trips * 8 * eps<T>());
        Rng rng{307};
        for (int i = 0; i < 40; ++i) {
            CAPTURE(i);
            DQ<T> x0 = i % 4 == 0 ? pose_with_relative_angle<T>(rng, DQ<T>::identity(), 1e-3)
                                  : random_pose<T>(rng, i % 3 == 0 ? 1e3 : 10);
            if (x0.real.w < T(0)) {
                x0 = -x0;
            }
            const real scale = translation_norm(x0);
            DQ<T> screw = x0;
            DQ<T> explog = x0;
            DQ<T> matrix = x0;
            DQ<T> power = x0;
            for (int n = 0; n < trips; ++n) {
                screw = dq::from_screw(dq::to_screw(screw));
                explog = dq::exp(dq::log(explog));
                matrix = dq::from_matrix(dq::to_matrix(matrix));
                power = dq::pow(dq::pow(power, T(0.5)), T(2));
            }
            CHECK(screw == approx_pose(x0, bar, scale));
            CHECK(explog == approx_pose(x0, bar, scale));
            CHECK(matrix == approx_pose(x0, bar, scale));
            CHECK(power == approx_pose(x0, bar, scale));
            CHECK(unit_defect(screw) <= bar);
            CHECK(unit_defect(explog) <= bar);
            CHECK(unit_defect(matrix) <= bar);
            CHECK(unit_defect(power) <= bar);
        }
    }

    TEST_CASE_TEMPLATE("the kernels' sincos and atan2 keep their accuracy whatever the flags", T,
                       float, double) {
        // The interpolators' transcendental functions are inline polynomials (detail/fast_math.hpp)
        // compiled with the user's flags: -ffast-math may reassociate the three-part argument
        // reduction of sincos into one product with a rounded pi/2 (error eps |x| / 2). Compared
        // with literal references, so that this holds in the fastmath preset too.
        const real ulp = eps<T>();
        real worst_ulps = 0;
        const auto check = [&](T x, real s, real c) {
            const dq::detail::SinCos<T> got = dq::detail::sincos(x);
            const real es = std::fabs(real(got.sin) - s) / (ulp * std::fabs(s));
            const real ec = std::fabs(real(got.cos) - c) / (ulp * std::fabs(c));
            CAPTURE(x);
            CHECK(es <= 4);
            CHECK(ec <= 4);
            worst_ulps = worst(worst(worst_ulps, es), ec);
        };
        if constexpr (is_float_v<T>) {
            for (const SinCosCase& k : kSinCosFloat) {
                check(static_cast<T>(k.x), k.sin, k.cos);
                check(static_cast<T>(-k.x), -k.sin, k.cos);
            }
        } else {
            for (const SinCosCase& k : kSinCosDouble) {
                check(k.x, k.sin, k.cos);
                check(-k.x, -k.sin, k.cos);
            }
        }
        for (const Atan2Case& k : kAtan2) {
            const T s = static_cast<T>(k.s);
            const T w = static_cast<T>(k.w);
            CAPTURE(s);
            CAPTURE(w);
            const real e =
                std::fabs(real(dq::detail::atan2_first_quadrant(s, w)) - k.angle) / (ulp * k.angle);
            CHECK(e <= 4);
            worst_ulps = worst(worst_ulps, e);
        }
        worst_error<T>("fast_math sincos/atan2 vs literals (ulps)") = worst_ulps * ulp;
    }
}  // TEST_SUITE
