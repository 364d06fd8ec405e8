// The polynomial atan2 and sincos of detail/fast_math.hpp against long-double <cmath> (glibc's
// sinl/cosl/atan2l: 64-bit significands, correctly reduced), in ulps of the result.

#include <array>
#include <cmath>
#include <cstdint>
#include <limits>

#include <doctest/doctest.h>

#include <dualquat/detail/fast_math.hpp>
#include <dualquat/detail/simd.hpp>

#include "support/test_support.hpp"

namespace dq = dualquat;
using dualquat_test::real;
using dualquat_test::Rng;

namespace {

/// |approx - exact| in units of the precision's epsilon times |exact| (relative error / eps).
template <class T>
real ulps(T approx, real exact) {
    if (std::isnan(approx)) return std::numeric_limits<real>::infinity();
    const real scale = std::fabs(exact) > 0 ? std::fabs(exact) : real(1);
    return std::fabs(static_cast<real>(approx) - exact) / scale /
           static_cast<real>(std::numeric_limits<T>::epsilon());
}

template <class T>
void check_atan(T s, T w, real& worst) {
    const T got = dq::detail::atan2_first_quadrant(s, w);
    const real e = ulps(got, std::atan2(static_cast<real>(s), static_cast<real>(w)));
    worst = dualquat_test::worst(worst, e);
}

template <class T>
void check_sincos(T x, real& worst_sin, real& worst_cos) {
    const auto got = dq::detail::sincos(x);
    // sin and cos are compared relative to max(|f(x)|, |r|-scale 2^-k): near a zero of the
    // function the meaningful error is absolute (the argument x itself carries half an ulp).
    const real xs = static_cast<real>(x);
    const real floor = static_cast<real>(std::numeric_limits<T>::epsilon()) * std::fabs(xs);
    const real s = std::sin(xs), c = std::cos(xs);
    const real es = std::fabs(static_cast<real>(got.sin) - s) /
                    std::fmax(std::fabs(s), floor > 0 ? floor : real(1e-300)) /
                    static_cast<real>(std::numeric_limits<T>::epsilon());
    const real ec = std::fabs(static_cast<real>(got.cos) - c) /
                    std::fmax(std::fabs(c), floor > 0 ? floor : real(1e-300)) /
                    static_cast<real>(std::numeric_limits<T>::epsilon());
    worst_sin = dualquat_test::worst(worst_sin, es);
    worst_cos = dualquat_test::worst(worst_cos, ec);
}

}  // namespace

TEST_SUITE("fast math") {
    TEST_CASE_TEMPLATE("atan2_first_quadrant is within 2 ulps of atan2 on the whole quadrant", T,
                       float, double) {
        Rng rng(41);
        real worst = 0;
        // Uniform angles, both magnitudes of (s, w).
        for (int i = 0; i < 200000; ++i) {
            const real phi = static_cast<real>(rng.uniform01()) * dualquat_test::pi / 2;
            const real len = std::exp(static_cast<real>(rng.uniform(-3.0, 3.0)));
            check_atan(static_cast<T>(len * std::sin(phi)), static_cast<T>(len * std::cos(phi)),
                       worst);
        }
        // Tiny and near-right angles, log-uniform down to the subnormals' edge.
        for (int i = 0; i < 20000; ++i) {
            const T tiny =
                static_cast<T>(std::pow(real(10), static_cast<real>(rng.uniform(-30.0, -0.5))));
            check_atan(tiny, T(1), worst);
            check_atan(T(1), tiny, worst);
        }
        // The sector boundaries tan((2k+1) pi/16), from both sides.
        for (int k = 0; k < 4; ++k) {
            const real b = std::tan((2 * k + 1) * dualquat_test::pi / 16);
            for (int j = -50; j <= 50; ++j) {
                const T s = static_cast<T>(b * (1 + j * real(1e-7)));
                check_atan(s, T(1), worst);
            }
        }
        check_atan(T(0), T(1), worst);
        check_atan(T(1), T(0), worst);
        check_atan(T(1), T(1), worst);
        CAPTURE(worst);
        CHECK(worst <= 2);
        dualquat_test::worst_error<T>("fast_math atan2_first_quadrant (relative)") =
            worst * static_cast<real>(std::numeric_limits<T>::epsilon());
    }

    TEST_CASE_TEMPLATE("sincos is within 2 ulps of sin and cos up to the reduction limit", T, float,
                       double) {
        using F = dq::detail::FastMath<T>;
        Rng rng(43);
        real ws = 0, wc = 0;
        const auto limit = static_cast<double>(F::reduction_limit);
        for (int i = 0; i < 200000; ++i) {
            check_sincos(rng.uniform(T(-4), T(4)), ws, wc);  // the interpolators' range
            check_sincos(static_cast<T>(rng.uniform(-limit, limit)), ws, wc);
        }
        for (int i = 0; i < 20000; ++i) {
            const T tiny =
                static_cast<T>(std::pow(real(10), static_cast<real>(rng.uniform(-30.0, 0.0))));
            check_sincos(tiny, ws, wc);
            check_sincos(-tiny, ws, wc);
        }
        // Next to the multiples of pi/4 (quadrant and reduction boundaries).
        for (int k = -40; k <= 40; ++k) {
            const real c = k * dualquat_test::pi / 4;
            for (int j = -20; j <= 20; ++j) {
                check_sincos(static_cast<T>(c + j * real(1e-6)), ws, wc);
            }
        }
        CAPTURE(ws);
        CAPTURE(wc);
        CHECK(ws <= 2);
        CHECK(wc <= 2);
        dualquat_test::worst_error<T>("fast_math sin (relative)") =
            ws * static_cast<real>(std::numeric_limits<T>::epsilon());
        dualquat_test::worst_error<T>("fast_math cos (relative)") =
            wc * static_cast<real>(std::numeric_limits<T>::epsilon());
    }

    TEST_CASE_TEMPLATE("sincos falls back to <cmath> beyond the reduction limit and for NaN", T,
                       float, double) {
        using F = dq::detail::FastMath<T>;
        for (const T x : {F::reduction_limit * T(1.5), T(1e30), -T(1e30)}) {
            const auto got = dq::detail::sincos(x);
            CHECK(got.sin == std::sin(x));
            CHECK(got.cos == std::cos(x));
        }
        const auto n = dq::detail::sincos(std::numeric_limits<T>::quiet_NaN());
        CHECK(std::isnan(n.sin));
        CHECK(std::isnan(n.cos));
        CHECK(std::isnan(
            dq::detail::atan2_first_quadrant(std::numeric_limits<T>::quiet_NaN(), T(1))));
        CHECK(std::isnan(
            dq::detail::atan2_first_quadrant(T(1), std::numeric_limits<T>::quiet_NaN())));
    }

}  // TEST_SUITE

#if DUALQUAT_SIMD
TEST_SUITE("simd") {
    // The splines' corner coefficients spread three factors over four lanes with pick
    // (trajectory.hpp); four floats are one register, four doubles two.
    TEST_CASE_TEMPLATE("pick takes lane I of a then b, in one register or two", T, float, double) {
        using P = dq::detail::simd::Pack<T, 16, sizeof(T) / 4>;
        const T a_lanes[4] = {T(10), T(11), T(12), T(13)};
        const T b_lanes[4] = {T(20), T(21), T(22), T(23)};
        const P a = dq::detail::simd::load<P>(a_lanes);
        const P b = dq::detail::simd::load<P>(b_lanes);
        const auto lanes = [](const P& p) {
            T out[4]{};
            dq::detail::simd::store(out, p);
            return std::array<T, 4>{out[0], out[1], out[2], out[3]};
        };
        CHECK(lanes(dq::detail::simd::pick<0, 4, 0, 4>(a, b)) ==
              std::array<T, 4>{T(10), T(20), T(10), T(20)});
        CHECK(lanes(dq::detail::simd::pick<1, 1, 5, 5>(a, b)) ==
              std::array<T, 4>{T(11), T(11), T(21), T(21)});
        CHECK(lanes(dq::detail::simd::pick<2, 2, 6, 6>(a, b)) ==
              std::array<T, 4>{T(12), T(12), T(22), T(22)});
        CHECK(lanes(dq::detail::simd::pick<7, 3, 6, 1>(a, b)) ==
              std::array<T, 4>{T(23), T(13), T(22), T(11)});
    }
}
#endif
