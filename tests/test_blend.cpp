/// @file
/// @brief blend() and mean() (<dualquat/blend.hpp>): accuracy against the 80-digit reference
/// (tests/reference/blend_cases.txt, written by tests/reference/generate_blend.py with mpmath,
/// never by this library), the relations to dlb and sclerp, invariances, the pivot, the weights'
/// domain and the honesty of mean()'s convergence status.
///
/// Bars (the issue): double 1e-14, float 2.4e-6 against the reference; rotations absolute,
/// translations relative to max(1, |t_i|) over the inputs (docs/math.md §7: translation errors
/// are absolute in |t|).

#include <array>
#include <cmath>
#include <cstddef>
#include <limits>
#include <map>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include <doctest/doctest.h>

#include <dualquat/blend.hpp>
#include <dualquat/dualquat.hpp>

#include "support/blend_cases.hpp"
#include "support/reference_cases.hpp"
#include "support/test_support.hpp"

namespace {

namespace dq = ::dualquat;
using dualquat_test::approx_pose;
using dualquat_test::chained_tol;
using dualquat_test::is_float_v;
using dualquat_test::pose_with_relative_angle;
using dualquat_test::random_pose;
using dualquat_test::real;
using dualquat_test::Rng;
using dualquat_test::translation_norm;
using dualquat_test::worst;
namespace ref = dualquat_test::ref;

/// The accuracy bars against the 80-digit reference.
template <class T>
constexpr T reference_tol() {
    return is_float_v<T> ? T(2.4e-6) : T(1e-14);
}

/// The bit-for-bit claims hold for IEEE arithmetic as written; -ffast-math (reassociation) and
/// fused multiply-adds (-mfma: contracted differently in blend and in dlb) change the last bits,
/// and there these checks compare to rounding (4 ulps, translations relative to max(1, |t|)).
#if defined(__FAST_MATH__) || defined(__FMA__)
constexpr bool exact_arithmetic = false;
#else
constexpr bool exact_arithmetic = true;
#endif
template <class T>
bool bitwise_equal(const dq::DualQuaternion<T>& a, const dq::DualQuaternion<T>& b) {
    if (exact_arithmetic) return a == b;  // operator== is exact
    return a == approx_pose(b, T(4) * std::numeric_limits<T>::epsilon(), 1);
}
/// Equal bit for bit, or equal to the negation bit for bit.
template <class T>
bool equal_up_to_sign(const dq::DualQuaternion<T>& a, const dq::DualQuaternion<T>& b) {
    if (exact_arithmetic) return a == b || a == -b;
    return a == approx_pose(b, T(4) * std::numeric_limits<T>::epsilon(), 1);
}

template <class T>
real max_translation(const std::vector<dq::DualQuaternion<T>>& poses) {
    real s = 1;
    for (const auto& z : poses) s = worst(s, translation_norm(z));
    return s;
}

template <class T>
dq::DualQuaternion<T> pose_of(T angle, dq::Vector3<T> axis, dq::Vector3<T> t) {
    return ref::to<T>(
        ref::from_rt(ref::axis_angle(ref::of(axis), static_cast<real>(angle)), ref::of(t)));
}

template <class T>
real ref_dot(const dq::Quaternion<T>& a, const dq::Quaternion<T>& b) {
    const ref::Quat p = ref::of(a), q = ref::of(b);
    return p.w * q.w + p.x * q.x + p.y * q.y + p.z * q.z;
}

/// normalize((1 - t) a + sign t b) in long double (the dual-number norm: the rotation r / |r|,
/// the translation vec(2 d r*) / |r|^2).
template <class T>
dq::DualQuaternion<T> ref_dlb(const dq::DualQuaternion<T>& a, const dq::DualQuaternion<T>& b, T t,
                              int sign) {
    const real ta = 1 - static_cast<real>(t), tb = sign * static_cast<real>(t);
    const ref::Dq za = ref::of(a), zb = ref::of(b);
    const ref::Quat r = ta * za.r + tb * zb.r, d = ta * za.d + tb * zb.d;
    const real n2 = r.w * r.w + r.x * r.x + r.y * r.y + r.z * r.z;
    const ref::Vec tr = (2 / n2) * ref::vec(d * ref::conj(r));
    return ref::to<T>(ref::from_rt((1 / std::sqrt(n2)) * r, tr));
}

}  // namespace

TEST_SUITE("blend") {
    TEST_CASE_TEMPLATE("blend and mean match the 80-digit reference for n = 1..8 in every category",
                       T, float, double) {
        namespace br = dualquat_test::blend_reference;
        const br::Data& d = br::data();
        REQUIRE_MESSAGE(d.error.empty(), d.error);
        const std::string prec = is_float_v<T> ? "f32" : "f64";
        std::map<std::string, real> worst_by;  // op/category -> worst error, for the report
        std::map<std::size_t, int> per_n;
        int checked = 0;
        for (const br::Case& c : d.cases) {
            if (c.prec != prec) continue;
            CAPTURE(c.lineno);
            CAPTURE(c.cat);
            std::vector<dq::DualQuaternion<T>> poses(c.n);
            std::vector<T> w(c.n);
            std::size_t k = 0;
            const auto next = [&] { return dualquat_test::reference::parse_exact<T>(c.in[k++]); };
            for (auto& z : poses) {
                z.real = {next(), next(), next(), next()};
                z.dual = {next(), next(), next(), next()};
            }
            for (auto& x : w) x = next();
            const dq::DualQuaternion<T> expected = {
                {static_cast<T>(c.out[0]), static_cast<T>(c.out[1]), static_cast<T>(c.out[2]),
                 static_cast<T>(c.out[3])},
                {static_cast<T>(c.out[4]), static_cast<T>(c.out[5]), static_cast<T>(c.out[6]),
                 static_cast<T>(c.out[7])}};
            dq::DualQuaternion<T> got{};
            if (c.op == "blend") {
                got = dq::blend(poses.data(), w.data(), c.n);
            } else {
                const dq::MeanResult<T> m = dq::mean(poses.data(), w.data(), c.n);
                CHECK(m.converged);
                got = m.pose;
            }
            auto matcher = approx_pose(expected, reference_tol<T>(), max_translation(poses));
            matcher.record(worst_by[c.op + " " + c.cat]);
            CHECK_MESSAGE(got == matcher, c.op, " n=", c.n, " error ", matcher.error().value());
            ++per_n[c.n];
            ++checked;
        }
        CHECK(checked >= 300);
        for (std::size_t n = 1; n <= 8; ++n) {
            CAPTURE(n);
            CHECK(per_n[n] >= 20);
        }
        for (const auto& [name, e] : worst_by) {
            real& slot = dualquat_test::worst_error<T>("blend.hpp reference " + name);
            slot = worst(slot, e);
        }
    }

    TEST_CASE_TEMPLATE("blend of two poses with weights (1 - t, t) is dlb bit for bit up to sign",
                       T, float, double) {
        Rng rng{1301};
        const double angles[] = {0.0, 1e-12, 1e-6, 1e-3, 0.5, 2.0, 3.14159, 3.1415926};
        int i = 0;
        int near_zero = 0;
        for (const double angle : angles) {
            for (int rep = 0; rep < 60; ++rep, ++i) {
                CAPTURE(i);
                const auto a = random_pose<T>(rng, rep % 3 == 0 ? 1e6 : 10);
                const auto b = pose_with_relative_angle<T>(rng, a, angle, rep % 5 == 0 ? 0 : 10);
                const T t = rep < 6 ? T(rep) / T(5) : rng.uniform(T(0), T(1));
                const dq::DualQuaternion<T> poses[2] = {a, b};
                const T w[2] = {T(1) - t, t};
                const auto got = dq::blend(poses, w, 2);
                const real c = std::fabs(ref_dot(a.real, b.real));
                if (c > 4 * static_cast<real>(std::numeric_limits<T>::epsilon())) {
                    CHECK(equal_up_to_sign(got, dq::dlb(a, b, t)));
                } else {
                    // r_a . r_b within rounding of 0: dlb sums its dot product in another order
                    // (SIMD lanes) and may take the other branch of the hemisphere rule, which is
                    // discontinuous there. Either branch, computed in long double, is correct.
                    ++near_zero;
                    const auto plus = ref_dlb(a, b, t, 1), minus = ref_dlb(a, b, t, -1);
                    const real scale = worst(translation_norm(a), translation_norm(b));
                    CHECK((got == approx_pose(plus, chained_tol<T>(), scale) ||
                           got == approx_pose(minus, chained_tol<T>(), scale)));
                }
            }
        }
        CHECK(near_zero <= 60);  // at most the cases at 3.1415926 rad: the others are bit for bit
        CHECK(i - near_zero >= 420);
        // t <= 1/2: the pivot is a, as in dlb, so not even the sign differs.
        const auto a = random_pose<T>(rng), b = random_pose<T>(rng);
        const dq::DualQuaternion<T> poses[2] = {a, b};
        const T w[2] = {T(0.5), T(0.5)};
        CHECK(bitwise_equal(dq::blend(poses, w, 2), dq::dlb(a, b, T(0.5))));
    }

    TEST_CASE_TEMPLATE(
        "blend pivots on the largest weight: the case that breaks first-element and "
        "running-sum pivots",
        T, float, double) {
        // Element 0: small weight, a half turn about x. Two heavy poses 0.1 rad apart, straddling
        // the hemisphere boundary of element 0 (their dots with it are +-sin 0.05): pivoting on
        // element 0 (OpenCV's gdqblend) or on the running sum (which starts as element 0) flips
        // one heavy pose and cancels the two, leaving a rotation of about 126 degrees.
        const dq::Vector3<T> x{T(1), T(0), T(0)};
        Rng rng{5};
        const auto c = random_pose<T>(rng);
        const std::vector<dq::DualQuaternion<T>> poses = {
            c * pose_of<T>(T(3.141592653589793), x, {T(0.1), T(0.2), T(0.3)}),
            c * pose_of<T>(T(-0.1), x, {T(0.3), T(-0.2), T(0.1)}),
            c * pose_of<T>(T(0.1), x, {T(-0.1), T(0.4), T(0.2)})};
        const std::vector<T> w = {T(0.05), T(0.45), T(0.5)};
        const auto b = dq::blend(poses, w);

        // The first-element pivot, in long double.
        ref::Quat sum{0, 0, 0, 0};
        const ref::Quat r0 = ref::of(poses[0].real);
        for (std::size_t i = 0; i < 3; ++i) {
            const ref::Quat ri = ref::of(poses[i].real);
            const real s = (ri.w * r0.w + ri.x * r0.x + ri.y * r0.y + ri.z * r0.z) < 0 ? -1 : 1;
            sum = sum + (s * static_cast<real>(w[i])) * ri;
        }
        // Ours stays within 0.06 rad (half angle) of the heavy poses' mean c; the first-element
        // pivot's is 63 degrees (half angle) from it.
        const ref::Quat rb = ref::of(b.real), rc = ref::of(c.real);
        const real cos_ours = std::fabs(rb.w * rc.w + rb.x * rc.x + rb.y * rc.y + rb.z * rc.z);
        const real cos_first =
            std::fabs(sum.w * rc.w + sum.x * rc.x + sum.y * rc.y + sum.z * rc.z) /
            std::sqrt(sum.w * sum.w + sum.x * sum.x + sum.y * sum.y + sum.z * sum.z);
        CHECK(cos_ours > std::cos(real(0.06)));
        CHECK(cos_first < std::cos(real(1.0)));

        // The pivot is the pose, not its position: any order gives the same blend (to rounding).
        const std::vector<dq::DualQuaternion<T>> reordered = {poses[2], poses[0], poses[1]};
        const std::vector<T> wr = {w[2], w[0], w[1]};
        CHECK(dq::blend(reordered, wr) == approx_pose(b, chained_tol<T>()));
    }

    TEST_CASE_TEMPLATE("blend does not depend on the signs of the poses, bit for bit up to sign", T,
                       float, double) {
        Rng rng{1302};
        for (int i = 0; i < 300; ++i) {
            CAPTURE(i);
            const std::size_t n = 1 + static_cast<std::size_t>(i % 8);
            std::vector<dq::DualQuaternion<T>> poses(n), flipped(n);
            std::vector<T> w(n);
            const auto base = random_pose<T>(rng, 100);
            for (std::size_t j = 0; j < n; ++j) {
                poses[j] = pose_with_relative_angle<T>(rng, base, rng.uniform(0.0, 3.0), 10);
                flipped[j] = rng.coin() ? -poses[j] : poses[j];
                w[j] = rng.uniform(T(0.01), T(1));
            }
            CHECK(equal_up_to_sign(dq::blend(poses, w), dq::blend(flipped, w)));
        }
    }

    TEST_CASE_TEMPLATE("blend is bi-invariant: blend(C X_i D) = C blend(X_i) D", T, float, double) {
        Rng rng{1303};
        for (int i = 0; i < 300; ++i) {
            CAPTURE(i);
            const std::size_t n = 1 + static_cast<std::size_t>(i % 8);
            std::vector<dq::DualQuaternion<T>> x(n), cxd(n);
            std::vector<T> w(n);
            const auto c = random_pose<T>(rng), d = random_pose<T>(rng);
            const auto base = random_pose<T>(rng);
            for (std::size_t j = 0; j < n; ++j) {
                x[j] = pose_with_relative_angle<T>(rng, base, rng.uniform(0.0, 1.5), 10);
                cxd[j] = dq::normalize(c * x[j] * d);
                w[j] = rng.uniform(T(0), T(1));
            }
            w[0] = T(0.5);  // at least one weight > 0
            CHECK(dq::blend(cxd, w) ==
                  approx_pose(dq::normalize(c * dq::blend(x, w) * d), chained_tol<T>(), 40));
        }
    }

    TEST_CASE_TEMPLATE("blend depends only on the ratios of the weights", T, float, double) {
        Rng rng{1304};
        for (int i = 0; i < 200; ++i) {
            CAPTURE(i);
            const std::size_t n = 2 + static_cast<std::size_t>(i % 7);
            std::vector<dq::DualQuaternion<T>> poses(n);
            std::vector<T> w(n), w8(n), wk(n);
            for (std::size_t j = 0; j < n; ++j) {
                poses[j] = random_pose<T>(rng);
                w[j] = rng.uniform(T(0.01), T(1));
                w8[j] = T(8) * w[j];  // exact: the same blend bit for bit
                wk[j] = T(1e-3) * w[j];
            }
            const auto b = dq::blend(poses, w);
            CHECK(bitwise_equal(dq::blend(poses, w8), b));
            CHECK(dq::blend(poses, wk) == approx_pose(b, chained_tol<T>()));
        }
    }

    TEST_CASE_TEMPLATE("blend: zero weights drop their poses, one pose is itself", T, float,
                       double) {
        Rng rng{1305};
        for (int i = 0; i < 100; ++i) {
            CAPTURE(i);
            const auto a = random_pose<T>(rng), b = random_pose<T>(rng), c = random_pose<T>(rng);
            const std::vector<dq::DualQuaternion<T>> three = {c, a, b};
            const std::vector<dq::DualQuaternion<T>> two = {a, b};
            const T t = rng.uniform(T(0.05), T(0.95));
            const std::vector<T> w3 = {T(0), T(1) - t, t};
            const std::vector<T> w2 = {T(1) - t, t};
            CHECK(equal_up_to_sign(dq::blend(three, w3), dq::blend(two, w2)));
            const T one[1] = {T(0.3)};
            CHECK(dq::blend(&a, one, 1) == approx_pose(a, chained_tol<T>()));
            // All weight on one pose of several: that pose (normalize of a unit pose).
            const std::vector<T> only_b = {T(0), T(0), T(2)};
            CHECK(dq::blend(three, only_b) == approx_pose(b, chained_tol<T>()));
        }
    }

    TEST_CASE_TEMPLATE("blend rejects n = 0, zero total weight, negative, NaN and infinite weights",
                       T, float, double) {
        const auto a = pose_of<T>(T(0.3), {T(0), T(0), T(1)}, {T(1), T(2), T(3)});
        const auto b = pose_of<T>(T(-1.1), {T(0), T(1), T(0)}, {T(-1), T(0), T(2)});
        const dq::DualQuaternion<T> poses[2] = {a, b};
        const T nan = std::numeric_limits<T>::quiet_NaN();
        const T inf = std::numeric_limits<T>::infinity();
        SUBCASE("n = 0") {
            const T w[2] = {T(1), T(1)};
            CHECK_THROWS_AS((void)dq::blend(poses, w, 0), std::logic_error);
            CHECK_THROWS_AS((void)dq::blend(std::vector<dq::DualQuaternion<T>>{}, std::vector<T>{}),
                            std::logic_error);
        }
        SUBCASE("zero total weight") {
            const T w[2] = {T(0), T(0)};
            CHECK_THROWS_AS((void)dq::blend(poses, w, 2), std::logic_error);
        }
        SUBCASE("negative weight") {
            const T w[2] = {T(1.5), T(-0.5)};
            CHECK_THROWS_AS((void)dq::blend(poses, w, 2), std::logic_error);
        }
        SUBCASE("NaN weight") {
            const T w[2] = {T(1), nan};
            CHECK_THROWS_AS((void)dq::blend(poses, w, 2), std::logic_error);
        }
        SUBCASE("infinite weight") {
            const T w[2] = {inf, T(1)};
            CHECK_THROWS_AS((void)dq::blend(poses, w, 2), std::logic_error);
        }
        SUBCASE("non-unit pose") {
            const dq::DualQuaternion<T> bad[2] = {T(2) * a, b};
            const T w[2] = {T(1), T(1)};
            CHECK_THROWS_AS((void)dq::blend(bad, w, 2), std::logic_error);
        }
        SUBCASE("lengths differ") {
            CHECK_THROWS_AS((void)dq::blend({a, b}, {0.5}), std::logic_error);
        }
    }

    TEST_CASE_TEMPLATE("blend and mean take pointers, initializer lists and containers", T, float,
                       double) {
        const auto a = pose_of<T>(T(0.3), {T(0), T(0), T(1)}, {T(1), T(2), T(3)});
        const auto b = pose_of<T>(T(-1.1), {T(0), T(1), T(0)}, {T(-1), T(0), T(2)});
        const auto c = pose_of<T>(T(0.7), {T(1), T(0), T(0)}, {T(0), T(-3), T(1)});
        const dq::DualQuaternion<T> p[3] = {a, b, c};
        const T w[3] = {T(0.25), T(0.5), T(0.25)};
        const auto expected = dq::blend(p, w, 3);
        CHECK(bitwise_equal(dq::blend({a, b, c}, {0.25, 0.5, 0.25}), expected));
        CHECK(bitwise_equal(dq::blend(std::vector<dq::DualQuaternion<T>>{a, b, c},
                                      std::vector<T>{w[0], w[1], w[2]}),
                            expected));
        CHECK(bitwise_equal(dq::blend(std::array<dq::DualQuaternion<T>, 3>{a, b, c},
                                      std::array<T, 3>{w[0], w[1], w[2]}),
                            expected));
        CHECK(bitwise_equal(dq::blend(p, w), expected));  // C arrays

        const auto m = dq::mean(p, w, 3);
        REQUIRE(m.converged);
        CHECK(bitwise_equal(dq::mean({a, b, c}, {0.25, 0.5, 0.25}).pose, m.pose));
        CHECK(bitwise_equal(
            dq::mean(std::vector<dq::DualQuaternion<T>>{a, b, c}, std::vector<T>{w[0], w[1], w[2]})
                .pose,
            m.pose));
        CHECK(bitwise_equal(dq::mean(p, w).pose, m.pose));
        const auto m1 = dq::mean(p, w, 1e-3, 100, 3);  // a loose tolerance: fewer steps
        CHECK(m1.converged);
        CHECK(m1.iterations <= m.iterations);
        CHECK(dq::mean({a, b, c}, {0.25, 0.5, 0.25}, 1e-3, 100).iterations == m1.iterations);
    }
}

TEST_SUITE("mean") {
    TEST_CASE_TEMPLATE("mean of two poses is sclerp(a, b, w_b / (w_a + w_b))", T, float, double) {
        Rng rng{1311};
        const double angles[] = {0.0, 1e-9, 1e-4, 0.3, 1.5, 2.5, 3.0};
        int i = 0;
        for (const double angle : angles) {
            for (int rep = 0; rep < 40; ++rep, ++i) {
                CAPTURE(i);
                const auto a = random_pose<T>(rng, 10);
                const auto b = pose_with_relative_angle<T>(rng, a, angle, rep % 4 == 0 ? 0 : 10);
                const T wa = rng.uniform(T(0.05), T(2)), wb = rng.uniform(T(0.05), T(2));
                const dq::DualQuaternion<T> poses[2] = {a, b};
                const T w[2] = {wa, wb};
                const auto m = dq::mean(poses, w, 2);
                CHECK(m.converged);
                const real scale = worst(translation_norm(a), translation_norm(b));
                CHECK(m.pose ==
                      approx_pose(dq::sclerp(a, b, wb / (wa + wb)), chained_tol<T>(), scale));
            }
        }
    }

    TEST_CASE_TEMPLATE("mean is bi-invariant: mean(C X_i D) = C mean(X_i) D", T, float, double) {
        Rng rng{1312};
        for (int i = 0; i < 200; ++i) {
            CAPTURE(i);
            const std::size_t n = 1 + static_cast<std::size_t>(i % 8);
            std::vector<dq::DualQuaternion<T>> x(n), cxd(n);
            std::vector<T> w(n);
            const auto c = random_pose<T>(rng), d = random_pose<T>(rng);
            const auto base = random_pose<T>(rng);
            for (std::size_t j = 0; j < n; ++j) {
                x[j] = pose_with_relative_angle<T>(rng, base, rng.uniform(0.0, 1.5), 10);
                cxd[j] = dq::normalize(c * x[j] * d);
                w[j] = rng.uniform(T(0.05), T(1));
            }
            const auto mx = dq::mean(x, w), mcxd = dq::mean(cxd, w);
            REQUIRE(mx.converged);
            REQUIRE(mcxd.converged);
            CHECK(mcxd.pose == approx_pose(dq::normalize(c * mx.pose * d), chained_tol<T>(), 40));
        }
    }

    TEST_CASE_TEMPLATE(
        "mean of poses on one screw is the pose at the mean parameter; blend's is not", T, float,
        double) {
        // X(s) = screw(s, pitch s, line through p along l): a one-parameter subgroup, so the logs
        // commute and the screw mean is X(sum w_i s_i / W) exactly (closed form, long double).
        const ref::Vec l{0, 0.6L, 0.8L}, p{1, 2, -1};
        const ref::Vec m = ref::cross(p, l);
        const real pitch = 0.7L;
        const real s[4] = {-0.9L, 0.2L, 1.1L, 1.6L};
        const T w[4] = {T(0.3), T(0.1), T(0.4), T(0.2)};
        std::vector<dq::DualQuaternion<T>> poses;
        real mean_s = 0;
        for (int i = 0; i < 4; ++i) {
            poses.push_back(ref::to<T>(ref::from_screw(s[i], pitch * s[i], l, m)));
            mean_s += static_cast<real>(w[i]) * s[i];
        }
        const auto expected = ref::to<T>(ref::from_screw(mean_s, pitch * mean_s, l, m));
        const auto r = dq::mean(poses.data(), w, 4);
        REQUIRE(r.converged);
        CHECK(r.pose == approx_pose(expected, chained_tol<T>(), 5));
        CHECK(dq::blend(poses.data(), w, 4) != approx_pose(expected, T(1e-3)));
    }

    TEST_CASE_TEMPLATE("mean's convergence status is honest", T, float, double) {
        Rng rng{1313};
        const auto base = random_pose<T>(rng);
        std::vector<dq::DualQuaternion<T>> poses(5);
        std::vector<T> w(5);
        for (std::size_t j = 0; j < 5; ++j) {
            poses[j] = pose_with_relative_angle<T>(rng, base, 1.4, 10);
            w[j] = rng.uniform(T(0.1), T(1));
        }
        const auto full = dq::mean(poses, w);
        REQUIRE(full.converged);
        REQUIRE(full.iterations >= 3);
        SUBCASE("max_iterations = 0: the blend, not converged") {
            const auto m = dq::mean(poses.data(), w.data(), dq::MeanDefaults<T>::tolerance(), 0, 5);
            CHECK_FALSE(m.converged);
            CHECK(m.iterations == 0);
            CHECK(bitwise_equal(m.pose, dq::blend(poses, w)));
        }
        SUBCASE("stopped before the tolerance: not converged, the last iterate") {
            const int k = full.iterations - 1;
            const auto m = dq::mean(poses.data(), w.data(), dq::MeanDefaults<T>::tolerance(), k, 5);
            CHECK_FALSE(m.converged);
            CHECK(m.iterations == k);
            CHECK(m.pose == approx_pose(full.pose, chained_tol<T>(), 20));
        }
        SUBCASE("tolerance 0: converged only on an exactly zero step") {
            const auto m = dq::mean(poses.data(), w.data(), 0, 40, 5);
            CHECK(m.iterations <= 40);
            if (!m.converged) CHECK(m.iterations == 40);
        }
        SUBCASE("equal poses: the first step is zero") {
            const std::vector<dq::DualQuaternion<T>> same = {base, -base, base};
            const std::vector<T> w3 = {T(1), T(2), T(3)};
            const auto m = dq::mean(same, w3);
            CHECK(m.converged);
            CHECK(m.iterations == 1);
            CHECK(m.pose == approx_pose(base, chained_tol<T>()));
        }
    }

    TEST_CASE_TEMPLATE("mean rejects what blend rejects, and a negative tolerance or limit", T,
                       float, double) {
        const auto a = pose_of<T>(T(0.3), {T(0), T(0), T(1)}, {T(1), T(2), T(3)});
        const auto b = pose_of<T>(T(-1.1), {T(0), T(1), T(0)}, {T(-1), T(0), T(2)});
        const dq::DualQuaternion<T> poses[2] = {a, b};
        const T ok[2] = {T(1), T(1)};
        const T zero[2] = {T(0), T(0)};
        const T neg[2] = {T(2), T(-1)};
        CHECK_THROWS_AS((void)dq::mean(poses, zero, 2), std::logic_error);
        CHECK_THROWS_AS((void)dq::mean(poses, neg, 2), std::logic_error);
        CHECK_THROWS_AS((void)dq::mean(poses, ok, 0), std::logic_error);
        CHECK_THROWS_AS((void)dq::mean(poses, ok, -1.0, 10, 2), std::logic_error);
        CHECK_THROWS_AS((void)dq::mean(poses, ok, 1e-6, -1, 2), std::logic_error);
    }
}
