// The register form of a quaternion used inside the scalar kernels (detail/quat_simd.hpp): its
// building blocks agree with long-double quaternion algebra (tests/support), lane for lane.
// This file also runs in dualquat_tests_nosimd, where the same functions are the plain form.

#include <cmath>
#include <limits>

#include <doctest/doctest.h>

#include <dualquat/dualquat.hpp>

#include "support/test_support.hpp"

#if defined(DUALQUAT_NO_SIMD)
static_assert(DUALQUAT_QUAT_SIMD == 0, "DUALQUAT_NO_SIMD selects the plain form");
#endif

namespace dq = dualquat;
namespace qs = dualquat::detail::qs;
using namespace dualquat_test;

namespace {

template <class T>
dq::Quaternion<T> random_quaternion(Rng& rng, double h) {
    return {static_cast<T>(rng.uniform(-h, h)), static_cast<T>(rng.uniform(-h, h)),
            static_cast<T>(rng.uniform(-h, h)), static_cast<T>(rng.uniform(-h, h))};
}

/// max over the four components of |got - want|, relative to `scale`.
template <class T>
real quaternion_error(const dq::Quaternion<T>& got, const ref::Quat& want, real scale) {
    const real e =
        std::fmax(std::fmax(std::fabs(real(got.w) - want.w), std::fabs(real(got.x) - want.x)),
                  std::fmax(std::fabs(real(got.y) - want.y), std::fabs(real(got.z) - want.z)));
    return e / scale;
}

template <class T>
real magnitude(const dq::Quaternion<T>& q) {
    const ref::Quat r = ref::of(q);
    return std::sqrt(r.w * r.w + r.x * r.x + r.y * r.y + r.z * r.z);
}

}  // namespace

// The product runs in registers, and is still usable in constant expressions:
// (i + eps k/2)(j - eps/2) = k - eps i.
constexpr dq::DualQuaternion<double> constexpr_product =
    dq::DualQuaternion<double>{{0, 1, 0, 0}, {0, 0, 0, 0.5}} *
    dq::DualQuaternion<double>{{0, 0, 1, 0}, {-0.5, 0, 0, 0}};
static_assert(constexpr_product.real.z == 1 && constexpr_product.dual.x == -1,
              "the dual-quaternion product is constexpr");

TEST_SUITE("quaternion registers") {
    TEST_CASE_TEMPLATE(
        "load and store round-trip every bit and permute, lane and flip move lanes "
        "exactly",
        T, float, double) {
#if !defined(__FAST_MATH__)  // (-ffast-math assumes no infinities and no signed zeros)
        const T inf = std::numeric_limits<T>::infinity();
        const dq::Quaternion<T> q = {T(1.5), -T(0), std::numeric_limits<T>::denorm_min(), -inf};
        const dq::Quaternion<T> back = qs::store(qs::load(q));
        CHECK(std::signbit(back.x));
        CHECK(back.w == q.w);
        CHECK(back.y == q.y);
        CHECK(back.z == q.z);
#endif

        const dq::Quaternion<T> p = {T(1), T(2), T(3), T(4)};
        const dq::Quaternion<T> r = qs::store(qs::permute<3, 0, 2, 1>(qs::load(p)));
        CHECK(r.w == T(4));
        CHECK(r.x == T(1));
        CHECK(r.y == T(3));
        CHECK(r.z == T(2));
        const dq::Quaternion<T> l = qs::store(qs::lane<2>(qs::load(p)) * qs::load(p));
        CHECK(l.w == T(3));
        CHECK(l.z == T(12));
        const dq::Quaternion<T> f = qs::store(qs::flip<10>(qs::load(p)));  // lanes x and z
        CHECK(f.w == T(1));
        CHECK(f.x == T(-2));
        CHECK(f.y == T(3));
        CHECK(f.z == T(-4));
    }

    TEST_CASE_TEMPLATE(
        "dot, dot2 and sqrt hold the result in every lane and agree with long "
        "double to an ulp",
        T, float, double) {
        Rng rng(7101);
        real worst = 0;
        for (int i = 0; i < 2000; ++i) {
            const double h = i % 3 == 0 ? 1e6 : 1.0;
            const dq::Quaternion<T> a = random_quaternion<T>(rng, h),
                                    b = random_quaternion<T>(rng, 1.0),
                                    c = random_quaternion<T>(rng, h),
                                    d = random_quaternion<T>(rng, 1.0);
            const ref::Quat ra = ref::of(a), rb = ref::of(b), rc = ref::of(c), rd = ref::of(d);
            const auto rdot = [](const ref::Quat& x, const ref::Quat& y) {
                return x.w * y.w + x.x * y.x + x.y * y.y + x.z * y.z;
            };
            const auto rabs = [](const ref::Quat& x, const ref::Quat& y) {
                return std::fabs(x.w * y.w) + std::fabs(x.x * y.x) + std::fabs(x.y * y.y) +
                       std::fabs(x.z * y.z);
            };
            const dq::Quaternion<T> d1 =
                qs::store(qs::dot(qs::load(a), qs::load(b)) *
                          qs::load(dq::Quaternion<T>{T(1), T(1), T(1), T(1)}));
            const dq::Quaternion<T> d2 =
                qs::store(qs::dot2(qs::load(a), qs::load(b), qs::load(c), qs::load(d)) *
                          qs::load(dq::Quaternion<T>{T(1), T(1), T(1), T(1)}));
            // Every lane the same value (a broadcast), within a few ulps of the condition.
            CHECK(d1.w == d1.x);
            CHECK(d1.y == d1.z);
            CHECK(d1.w == d1.z);
            CHECK(d2.w == d2.z);
            CHECK(d2.x == d2.y);
            const real eps = static_cast<real>(std::numeric_limits<T>::epsilon());
            worst = std::fmax(worst, std::fabs(real(d1.w) - rdot(ra, rb)) / (eps * rabs(ra, rb)));
            worst = std::fmax(worst, std::fabs(real(d2.w) - (rdot(ra, rb) + rdot(rc, rd))) /
                                         (eps * (rabs(ra, rb) + rabs(rc, rd))));
            const T n2 = static_cast<T>(rng.uniform(0.0, 4.0));
            CHECK(qs::value(qs::sqrt(qs::splat(n2))) == std::sqrt(n2));
        }
        MESSAGE("dot/dot2 worst error " << static_cast<double>(worst) << " eps of sum |a_i b_i|");
        // Three roundings of a sum of four (eight) products: at most 3 (4) units of eps * sum.
        CHECK(worst <= real(4));
    }

    TEST_CASE_TEMPLATE(
        "pure_times and product are the Hamilton product and half_translation is half the "
        "translation of a pose",
        T, float, double) {
        Rng rng(7102);
        real worst_product = 0, worst_translation = 0;
        const real eps = static_cast<real>(std::numeric_limits<T>::epsilon());
        for (int i = 0; i < 2000; ++i) {
            // pure_times: h in lanes x, y, z; lane w is garbage and must not be read.
            const dq::Quaternion<T> h = random_quaternion<T>(rng, i % 2 ? 1e3 : 1.0);
            const dq::Quaternion<T> q = random_quaternion<T>(rng, 1.0);
            const ref::Quat rh = {0, real(h.x), real(h.y), real(h.z)};
            const ref::Quat want = rh * ref::of(q);
            const dq::Quaternion<T> got = qs::store(qs::pure_times(qs::load(h), qs::load(q)));
            const real scale = eps * ref::norm(ref::vec(rh)) * magnitude(q);
            worst_product = std::fmax(worst_product, quaternion_error(got, want, scale));
            // product: all four lanes of p.
            const ref::Quat full = ref::of(h) * ref::of(q);
            const dq::Quaternion<T> got_full = qs::store(qs::product(qs::load(h), qs::load(q)));
            worst_product = std::fmax(
                worst_product, quaternion_error(got_full, full, eps * magnitude(h) * magnitude(q)));

            // half_translation: lanes x, y, z are t / 2 = vec(d r*), lane w is r . d.
            const dq::DualQuaternion<T> z =
                i % 4 == 0 ? random_pose<T>(rng, 1e5) : random_pose<T>(rng);
            const ref::Dq rz = ref::of(z);
            const ref::Quat want_h = rz.d * ref::conj(rz.r);
            const dq::Quaternion<T> got_h =
                qs::store(qs::half_translation(qs::load(z.real), qs::load(z.dual)));
            const real tscale = eps * std::fmax(real(1), ref::norm(ref::vec(want_h)));
            worst_translation =
                std::fmax(worst_translation, quaternion_error(got_h, want_h, tscale));
        }
        const dq::Quaternion<T> garbage = {std::numeric_limits<T>::quiet_NaN(), T(1), T(2), T(3)};
        const dq::Quaternion<T> unit = {T(1), T(0), T(0), T(0)};
        const dq::Quaternion<T> g = qs::store(qs::pure_times(qs::load(garbage), qs::load(unit)));
        CHECK(g.w == T(0));  // the NaN in lane w of h is not read
        CHECK(g.x == T(1));
        CHECK(g.z == T(3));
        MESSAGE("pure_times/product worst "
                << static_cast<double>(worst_product) << " eps |h||q|, half_translation worst "
                << static_cast<double>(worst_translation) << " eps max(1,|t|/2)");
        CHECK(worst_product <= real(4));
        CHECK(worst_translation <= real(8));
    }
}
