// The everyday conveniences of conversions.hpp and screw.hpp (issue 15): one-call poses,
// to_axis_angle, the 3x3 rotation matrix, from_matrix of raw arrays, cast, approx_equal_pose and
// the deleted pose * point. Reference values are long-double closed forms (Rodrigues' formula,
// ref::axis_angle, atan2 in long double), never the code under test.

#include <array>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <type_traits>
#include <utility>

#include <doctest/doctest.h>

#include <dualquat/dualquat.hpp>

#include "support/test_support.hpp"

#ifdef DUALQUAT_IO_HPP
#error "the umbrella header must not include <dualquat/io.hpp> (it would force <ostream>)"
#endif

namespace dq = dualquat;
using namespace dualquat_test;

namespace {

template <class T>
constexpr T eps() {
    return std::numeric_limits<T>::epsilon();
}

/// Rodrigues: R = cos a I + sin a [n]x + (1 - cos a) n n^T, column-major, in long double.
std::array<real, 9> rodrigues(ref::Vec n, real a) {
    const real c = std::cos(a), s = std::sin(a), k = 1 - c;
    // element (row i, column j) at 3 j + i
    return {c + k * n.x * n.x,       k * n.x * n.y + s * n.z, k * n.x * n.z - s * n.y,
            k * n.x * n.y - s * n.z, c + k * n.y * n.y,       k * n.y * n.z + s * n.x,
            k * n.x * n.z + s * n.y, k * n.y * n.z - s * n.x, c + k * n.z * n.z};
}

template <class T, std::size_t N>
std::array<T, N> rounded(const std::array<real, N>& m) {
    std::array<T, N> r{};
    for (std::size_t i = 0; i < N; ++i) r[i] = static_cast<T>(m[i]);
    return r;
}

ref::Vec unit(ref::Vec v) { return (1 / ref::norm(v)) * v; }

/// |a - s b| minimised over the sign, in long double.
template <class T>
real rotation_distance(const dq::Quaternion<T>& a, ref::Quat b) {
    const ref::Quat x = ref::of(a);
    const real same =
        std::hypot(std::hypot(x.w - b.w, x.x - b.x), std::hypot(x.y - b.y, x.z - b.z));
    const real flip =
        std::hypot(std::hypot(x.w + b.w, x.x + b.x), std::hypot(x.y + b.y, x.z + b.z));
    return std::fmin(same, flip);
}

// Detection of `pose * v`.
template <class A, class B, class = void>
struct has_product : std::false_type {};
template <class A, class B>
struct has_product<A, B, std::void_t<decltype(std::declval<A>() * std::declval<B>())>>
    : std::true_type {};

}  // namespace

TEST_SUITE("conveniences") {
    TEST_CASE_TEMPLATE("from_axis_angle_translation is the pose rotate-then-translate", T, float,
                       double) {
        Rng rng{151};
        for (int i = 0; i < 300; ++i) {
            CAPTURE(i);
            const ref::Vec n = random_direction(rng);
            const double angles[] = {0, 1e-12, 1e-3, 1, 3.14159, 6.2831, -2, 40};
            const real a = static_cast<real>(angles[i % 8]);
            const double h = i % 3 == 0 ? 1e6 : 10;
            const ref::Vec t = ref::of(ref::to<T>(random_vector(rng, h)));
            const dq::Vector3<T> nt = ref::to<T>(n);
            const T at = static_cast<T>(a);
            const auto z = dq::from_axis_angle_translation(nt, at, ref::to<T>(t));
            const ref::Dq expected =
                ref::from_rt(ref::axis_angle(ref::of(nt), static_cast<real>(at)), t);
            CHECK(z == approx_dq(ref::to<T>(expected), single_op_tol<T>()));
            CHECK(unit_defect(z) <= static_cast<real>(unit_tol<T>()));
            // the point law x' = R x + t
            const dq::Vector3<T> x{T(0.5), T(-2), T(3)};
            const ref::Vec expect_x =
                ref::rotate(ref::axis_angle(ref::of(nt), static_cast<real>(at)), ref::of(x)) + t;
            const ref::Vec got = ref::of(dq::transform_point(z, x));
            CHECK(ref::norm(got - expect_x) / std::fmax(real(1), ref::norm(t)) <=
                  static_cast<real>(single_op_tol<T>()));
        }
        // The axis is normalized, as from_axis_angle does; only a zero axis is rejected.
        CHECK(dq::from_axis_angle_translation(dq::Vector3<T>{T(2), T(0), T(0)}, T(1),
                                              dq::Vector3<T>{T(1), T(2), T(3)}) ==
              dq::from_axis_angle_translation(dq::Vector3<T>{T(1), T(0), T(0)}, T(1),
                                              dq::Vector3<T>{T(1), T(2), T(3)}));
        CHECK_THROWS_AS((void)dq::from_axis_angle_translation(dq::Vector3<T>{T(0), T(0), T(0)},
                                                              T(1), dq::Vector3<T>{}),
                        std::logic_error);
    }

    TEST_CASE_TEMPLATE("to_axis_angle inverts from_axis_angle at every angle, q and -q alike", T,
                       float, double) {
        // The expected values are those of the rounded quaternion itself, in long double:
        // angle 2 atan2(|v|, |w|), axis sign(w) v / |v|.
        const auto expect = [](const dq::Quaternion<T>& q) {
            const ref::Quat r = ref::of(q);
            const ref::Vec v = ref::vec(r);
            const real s = r.w < 0 ? -1 : 1;
            return std::pair<ref::Vec, real>{(s / ref::norm(v)) * v,
                                             2 * std::atan2(ref::norm(v), std::fabs(r.w))};
        };
        Rng rng{152};
        const double angles[] = {1e-30, 1e-12,     1e-7,   1e-5,       1e-3,    0.1, 1,
                                 2,     3,         3.1415, 3.14159265, 3.1416,  3.2, 4,
                                 6,     6.2831853, 7,      -1,         -3.1416, 20};
        for (int i = 0; i < 400; ++i) {
            const real a = static_cast<real>(angles[i % 20]);
            CAPTURE(i);
            CAPTURE(static_cast<double>(a));
            const ref::Vec n = random_direction(rng);
            const dq::Quaternion<T> q = ref::to<T>(ref::axis_angle(n, a));
            const auto [axis, angle] = expect(q);
            for (const dq::Quaternion<T>& p : {q, -q}) {
                const dq::AxisAngle<T> got = dq::to_axis_angle(p);
                CHECK(got.angle >= T(0));
                CHECK(got.angle <= dq::pi<T>);
                // relative: the angle keeps its digits down to 1e-30
                CHECK(std::fabs(static_cast<real>(got.angle) - angle) <=
                      4 * static_cast<real>(eps<T>()) * angle);
                CHECK(ref::norm(ref::of(got.axis) - axis) <= 4 * static_cast<real>(eps<T>()));
                // the round trip gives q or -q
                CHECK(dq::approx_equal_rotation(dq::from_axis_angle(got.axis, got.angle), q,
                                                4 * eps<T>()));
            }
        }
    }

    TEST_CASE_TEMPLATE("to_axis_angle's degenerate cases", T, float, double) {
        const dq::Vector3<T> z_axis{T(0), T(0), T(1)};
        SUBCASE("identity, -identity and zero: angle 0 about z") {
            for (const dq::Quaternion<T>& q :
                 {dq::Quaternion<T>::identity(), -dq::Quaternion<T>::identity(),
                  dq::Quaternion<T>{T(0), T(0), T(0), T(0)}}) {
                const dq::AxisAngle<T> got = dq::to_axis_angle(q);
                CHECK(got.angle == T(0));
                CHECK(got.axis == z_axis);
            }
        }
        SUBCASE("a half turn (w = 0): angle pi, the stored axis") {
            const real r = 1 / std::sqrt(real(3));
            const dq::Quaternion<T> q = {T(0), static_cast<T>(r), static_cast<T>(-r),
                                         static_cast<T>(r)};
            const dq::AxisAngle<T> got = dq::to_axis_angle(q);
            CHECK(got.angle == doctest::Approx(static_cast<double>(dq::pi<T>))
                                   .epsilon(static_cast<double>(eps<T>())));
            CHECK(ref::norm(ref::of(got.axis) - ref::Vec{r, -r, r}) <=
                  2 * static_cast<real>(eps<T>()));
            // -q: the opposite axis, the same rotation
            const dq::AxisAngle<T> neg = dq::to_axis_angle(-q);
            CHECK(neg.axis == -got.axis);
            CHECK(neg.angle == got.angle);
        }
        SUBCASE("just short of a half turn on either side of w = 0") {
            const T w = T(1e-6);
            const T c = std::sqrt(T(1) - w * w);
            const dq::AxisAngle<T> a = dq::to_axis_angle(dq::Quaternion<T>{w, c, T(0), T(0)});
            const dq::AxisAngle<T> b = dq::to_axis_angle(dq::Quaternion<T>{-w, c, T(0), T(0)});
            const real expected = 2 * std::atan2(static_cast<real>(c), static_cast<real>(w));
            CHECK(std::fabs(static_cast<real>(a.angle) - expected) <=
                  2 * static_cast<real>(eps<T>()));
            CHECK(b.angle == a.angle);  // w -> -w: the same angle about -x
            CHECK(a.axis == dq::Vector3<T>{T(1), T(0), T(0)});
            CHECK(b.axis == dq::Vector3<T>{T(-1), T(0), T(0)});
        }
        SUBCASE("subnormal vector part: the angle keeps its relative precision") {
            const T tiny = std::numeric_limits<T>::denorm_min() * T(1024);
            const dq::AxisAngle<T> got =
                dq::to_axis_angle(dq::Quaternion<T>{T(1), T(0), tiny, T(0)});
            CHECK(got.angle == T(2) * tiny);
            CHECK(got.axis == dq::Vector3<T>{T(0), T(1), T(0)});
        }
        SUBCASE("non-unit q: the axis and angle of normalize(q)") {
            const dq::Quaternion<T> q =
                dq::from_axis_angle(dq::Vector3<T>{T(0.6), T(0), T(0.8)}, T(1.2));
            const dq::AxisAngle<T> unit = dq::to_axis_angle(q);
            for (const T scale : {T(1e-20), T(3), T(1e20)}) {
                CAPTURE(scale);
                // scaling rounds each component once (1/2 ulp): a few ulps of change at most
                const dq::AxisAngle<T> got = dq::to_axis_angle(scale * q);
                CHECK(std::fabs(got.angle - unit.angle) <= T(4) * eps<T>());
                CHECK(std::fabs(got.axis.x - unit.axis.x) <= T(4) * eps<T>());
                CHECK(std::fabs(got.axis.z - unit.axis.z) <= T(4) * eps<T>());
            }
        }
        SUBCASE("NaN gives NaN") {
            const T nan = std::numeric_limits<T>::quiet_NaN();
            CHECK(std::isnan(dq::to_axis_angle(dq::Quaternion<T>{T(1), nan, T(0), T(0)}).angle));
            CHECK(std::isnan(dq::to_axis_angle(dq::Quaternion<T>{nan, T(0), T(1), T(0)}).angle));
        }
    }

    TEST_CASE_TEMPLATE("from_rotation_matrix is exact at every angle and in all four branches", T,
                       float, double) {
        Rng rng{153};
        // small angles (trace branch), moderate, and half turns about axes near x, y, z and the
        // diagonals (the R00, R11, R22 branches, where the trace formula divides by ~0)
        const double angles[] = {0, 1e-12, 1e-6, 1e-3, 0.5, 2, 3.1, 3.14159, 3.14159265358979, 3.2};
        for (int i = 0; i < 400; ++i) {
            CAPTURE(i);
            const real a = static_cast<real>(angles[i % 10]);
            ref::Vec n = random_direction(rng);
            if (i % 40 < 4) {  // exact axes: x, y, z, diagonal
                const ref::Vec axes[] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}, unit({1, 1, 1})};
                n = axes[i % 40];
            }
            const std::array<T, 9> m = rounded<T>(rodrigues(n, a));
            const dq::Quaternion<T> q = dq::from_rotation_matrix(m);
            CHECK(q.w >= T(0));
            // |q|^2 - 1 after the final scaling: 1/sqrt, the products and the sum, a few eps
            CHECK(std::fabs(static_cast<real>(dq::dot(q, q)) - 1) <=
                  4 * static_cast<real>(eps<T>()));
            // against the long-double quaternion of the same axis and angle
            CHECK(rotation_distance(q, ref::axis_angle(n, a)) <=
                  static_cast<real>(single_op_tol<T>()));
        }
        SUBCASE("a half turn about each coordinate axis, exactly") {
            const std::array<T, 9> rx = {1, 0, 0, 0, -1, 0, 0, 0, -1};
            const std::array<T, 9> ry = {-1, 0, 0, 0, 1, 0, 0, 0, -1};
            const std::array<T, 9> rz = {-1, 0, 0, 0, -1, 0, 0, 0, 1};
            CHECK(dq::from_rotation_matrix(rx) == dq::Quaternion<T>{T(0), T(1), T(0), T(0)});
            CHECK(dq::from_rotation_matrix(ry) == dq::Quaternion<T>{T(0), T(0), T(1), T(0)});
            CHECK(dq::from_rotation_matrix(rz) == dq::Quaternion<T>{T(0), T(0), T(0), T(1)});
            const std::array<T, 9> id = {1, 0, 0, 0, 1, 0, 0, 0, 1};
            CHECK(dq::from_rotation_matrix(id) == dq::Quaternion<T>::identity());
        }
        SUBCASE("column-major: a quarter turn about z maps x to y") {
            // column 0 is the image of x: (0, 1, 0)
            const std::array<T, 9> m = {0, 1, 0, -1, 0, 0, 0, 0, 1};
            const dq::Quaternion<T> q = dq::from_rotation_matrix(m);
            const dq::Vector3<T> y = dq::rotate(q, dq::Vector3<T>{T(1), T(0), T(0)});
            CHECK(std::fabs(y.x) <= eps<T>());
            CHECK(std::fabs(y.y - T(1)) <= T(2) * eps<T>());
        }
        SUBCASE("the 3x3 block of to_matrix comes back") {
            for (int k = 0; k < 100; ++k) {
                const auto z = random_pose<T>(rng);
                const std::array<T, 16> m4 = dq::to_matrix(z);
                const std::array<T, 9> m3 = {m4[0], m4[1], m4[2], m4[4], m4[5],
                                             m4[6], m4[8], m4[9], m4[10]};
                CHECK(rotation_distance(dq::from_rotation_matrix(m3), ref::of(z.real)) <=
                      static_cast<real>(single_op_tol<T>()));
            }
        }
    }

    TEST_CASE_TEMPLATE(
        "from_rotation_matrix on slightly non-orthonormal input: unit, within 5 delta", T, float,
        double) {
        // delta below the precondition's tolerance: rounded or accumulated matrices. The bound:
        // in the branch taken the square root is of at least 1 (s >= 2), so a perturbation of
        // delta per entry moves s / 4 by at most 3/4 delta and each quotient by at most
        // 5/2 delta; |dq| <= sqrt(0.75^2 + 3 * 2.5^2) delta = 4.4 delta, and normalizing does
        // not increase it by more than a factor (1 + O(delta)).
        const T delta = is_float_v<T> ? T(1e-4) : T(5e-9);
        Rng rng{154};
        for (int i = 0; i < 300; ++i) {
            CAPTURE(i);
            const double angles[] = {0, 1e-3, 1, 2.5, 3.14159265358979};
            const real a = static_cast<real>(angles[i % 5]);
            const ref::Vec n = random_direction(rng);
            std::array<real, 9> m = rodrigues(n, a);
            for (real& x : m)
                x += static_cast<real>(delta) * static_cast<real>(rng.uniform(-1.0, 1.0));
            const dq::Quaternion<T> q = dq::from_rotation_matrix(rounded<T>(m));
            // |q|^2 - 1 after the final scaling: 1/sqrt, the products and the sum, a few eps
            CHECK(std::fabs(static_cast<real>(dq::dot(q, q)) - 1) <=
                  4 * static_cast<real>(eps<T>()));
            CHECK(rotation_distance(q, ref::axis_angle(n, a)) <= 5 * static_cast<real>(delta));
        }
    }

    TEST_CASE_TEMPLATE("from_rotation_matrix rejects what is not a rotation", T, float, double) {
        const std::array<T, 9> reflection = {1, 0, 0, 0, 1, 0, 0, 0, -1};
        const std::array<T, 9> scaled = {2, 0, 0, 0, 2, 0, 0, 0, 2};
        const std::array<T, 9> sheared = {1, 0, 0, T(0.01), 1, 0, 0, 0, 1};
        const T nan = std::numeric_limits<T>::quiet_NaN();
        const std::array<T, 9> with_nan = {1, 0, 0, 0, nan, 0, 0, 0, 1};
        // just outside the tolerance, and just inside
        const T d = T(1.5) * dq::Tolerance<T>::unit();
        const std::array<T, 9> outside = {1 + d, 0, 0, 0, 1, 0, 0, 0, 1};
        const std::array<T, 9> inside = {1 + d / T(4), 0, 0, 0, 1, 0, 0, 0, 1};
        for (const auto& m : {reflection, scaled, sheared, with_nan, outside}) {
            CHECK_THROWS_AS((void)dq::from_rotation_matrix(m), std::logic_error);
        }
        CHECK(dq::approx_equal_rotation(dq::from_rotation_matrix(inside),
                                        dq::Quaternion<T>::identity(), T(4) * eps<T>()));
    }

    TEST_CASE_TEMPLATE("from_matrix of a T[16] or a pointer reads column-major", T, float, double) {
        Rng rng{155};
        for (int i = 0; i < 200; ++i) {
            CAPTURE(i);
            const ref::Vec n = random_direction(rng);
            const real a = static_cast<real>(rng.uniform(0.0, 3.14159));
            const ref::Vec t = random_vector(rng, i % 2 ? 1e6 : 10);
            const std::array<real, 9> r = rodrigues(n, a);
            // [R t; 0 1], column-major: column j at 4 j
            const T m[16] = {
                static_cast<T>(r[0]), static_cast<T>(r[1]), static_cast<T>(r[2]), T(0),
                static_cast<T>(r[3]), static_cast<T>(r[4]), static_cast<T>(r[5]), T(0),
                static_cast<T>(r[6]), static_cast<T>(r[7]), static_cast<T>(r[8]), T(0),
                static_cast<T>(t.x),  static_cast<T>(t.y),  static_cast<T>(t.z),  T(1)};
            const dq::DualQuaternion<T> z = dq::from_matrix(m);  // T[16] decays to const T*
            const ref::Dq expected = ref::from_rt(ref::axis_angle(n, a), ref::of(ref::to<T>(t)));
            CHECK(z == approx_pose(ref::to<T>(expected), single_op_tol<T>()));
            std::array<T, 16> arr{};
            for (std::size_t k = 0; k < 16; ++k) arr[k] = m[k];
            CHECK(dq::from_matrix(static_cast<const T*>(m)) ==
                  dq::from_matrix(arr));  // same, bit for bit
        }
        CHECK_THROWS_AS((void)dq::from_matrix(static_cast<const T*>(nullptr)), std::logic_error);
    }

    TEST_CASE_TEMPLATE("cast converts every type between float and double", T, float, double) {
        using U = std::conditional_t<std::is_same_v<T, float>, double, float>;
        Rng rng{156};
        for (int i = 0; i < 200; ++i) {
            CAPTURE(i);
            const auto z = random_pose<T>(rng, i % 2 ? 1e6 : 10);
            const dq::DualQuaternion<U> u = dq::cast<U>(z);
            static_assert(std::is_same_v<decltype(u), const dq::DualQuaternion<U>>);
            // componentwise: static_cast, so exact or rounded to nearest
            CHECK(u.real.w == static_cast<U>(z.real.w));
            CHECK(u.dual.z == static_cast<U>(z.dual.z));
            // the same pose. Narrowing gives a unit pose; widening keeps float's unit defect
            // (~1e-7), which double's is_unit() (1.5e-8) rejects until normalize()d.
            if constexpr (std::is_same_v<U, float>) {
                CHECK(dq::is_unit(u));
            } else {
                CHECK(dq::is_unit(dq::normalize(u)));
                CHECK(unit_defect(z) <= static_cast<real>(unit_tol<T>()));
            }
            const ref::Vec tz = ref::translation(ref::of(z)), tu = ref::translation(ref::of(u));
            CHECK(ref::norm(tu - tz) / std::fmax(real(1), ref::norm(tz)) <=
                  static_cast<real>(single_op_tol<float>()));
            if constexpr (std::is_same_v<T, float>) {
                CHECK(dq::cast<float>(u) == z);  // float -> double -> float is exact
            }
        }
        const dq::Vector3<T> v{T(0.1), T(-2), T(3e5)};
        CHECK(dq::cast<U>(v) ==
              dq::Vector3<U>{static_cast<U>(v.x), static_cast<U>(v.y), static_cast<U>(v.z)});
        const dq::DualNumber<T> n{T(1), T(0.3)};
        CHECK(dq::cast<U>(n) == dq::DualNumber<U>{U(1), static_cast<U>(T(0.3))});
        const dq::AxisAngle<T> aa{{T(0), T(1), T(0)}, T(0.7)};
        CHECK(dq::cast<U>(aa).angle == static_cast<U>(T(0.7)));
        const dq::ScrewParameters<T> s{T(1), T(2), {T(0), T(0), T(1)}, {T(0.5), T(0), T(0)}};
        const dq::ScrewParameters<U> su = dq::cast<U>(s);
        CHECK(su.distance == U(2));
        CHECK(su.moment == dq::Vector3<U>{static_cast<U>(T(0.5)), U(0), U(0)});
        const std::array<T, 16> m = dq::to_matrix(dq::DualQuaternion<T>::identity());
        CHECK(dq::cast<U>(m)[15] == U(1));
        // constexpr
        static_assert(dq::cast<float>(dq::Vector3<double>{1, 2, 3}) == dq::Vector3<float>{1, 2, 3});
        static_assert(dq::cast<double>(dq::Quaternion<float>::identity()) ==
                      dq::Quaterniond::identity());
    }

    TEST_CASE_TEMPLATE(
        "approx_equal_pose compares up to sign, rotation absolute, translation scaled", T, float,
        double) {
        const auto a = dq::from_axis_angle_translation(dq::Vector3<T>{T(0), T(0.6), T(0.8)}, T(1),
                                                       dq::Vector3<T>{T(1), T(2), T(3)});
        SUBCASE("the same pose, either sign, tolerance 0") {
            CHECK(dq::approx_equal_pose(a, a, T(0)));
            CHECK(dq::approx_equal_pose(a, -a, T(0)));
            CHECK(dq::approx_equal_rotation(a.real, -a.real, T(0)));
        }
        SUBCASE("rotations phi apart: |r_a - r_b| = 2 sin(phi / 4) ~ phi / 2") {
            const T phi = T(1e-3);
            const auto b =
                a * dq::from_rotation(dq::from_axis_angle(dq::Vector3<T>{T(1), T(0), T(0)}, phi));
            const T d = T(2) * std::sin(phi / T(4));
            CHECK(dq::approx_equal_pose(a, b, d * T(1.02)));
            CHECK_FALSE(dq::approx_equal_pose(a, b, d * T(0.98)));
            CHECK(dq::approx_equal_pose(a, -b, d * T(1.02)));
        }
        SUBCASE("translations: relative above |t| = 1, absolute below") {
            const auto far = dq::from_translation(dq::Vector3<T>{T(1e6), T(0), T(0)});
            const auto far_moved = dq::from_translation(dq::Vector3<T>{T(1e6) + T(5), T(0), T(0)});
            CHECK(dq::approx_equal_pose(far, far_moved, T(1e-5)));        // 5 < 1e-5 * 1e6
            CHECK_FALSE(dq::approx_equal_pose(far, far_moved, T(1e-6)));  // 5 > 1
            const auto near = dq::from_translation(dq::Vector3<T>{T(0.1), T(0), T(0)});
            const auto near_moved = dq::from_translation(dq::Vector3<T>{T(0.1), T(1e-4), T(0)});
            CHECK(dq::approx_equal_pose(near, near_moved, T(1.1e-4)));
            CHECK_FALSE(dq::approx_equal_pose(near, near_moved, T(0.9e-4)));
        }
        SUBCASE("a pure translation never equals the rotation") {
            CHECK_FALSE(dq::approx_equal_pose(
                a, dq::from_translation(dq::Vector3<T>{T(1), T(2), T(3)}), T(1e-2)));
        }
        SUBCASE("NaN and infinity are never equal, not even to themselves") {
            const T nan = std::numeric_limits<T>::quiet_NaN();
            const T inf = std::numeric_limits<T>::infinity();
            dq::DualQuaternion<T> b = a;
            b.real.x = nan;
            CHECK_FALSE(dq::approx_equal_pose(b, b, T(1)));
            CHECK_FALSE(dq::approx_equal_pose(a, b, T(1)));
            dq::DualQuaternion<T> c = a;
            c.dual.y = nan;
            CHECK_FALSE(dq::approx_equal_pose(a, c, T(1)));
            CHECK_FALSE(dq::approx_equal_pose(c, c, T(1)));
            dq::DualQuaternion<T> e = a;
            e.dual.z = inf;
            CHECK_FALSE(dq::approx_equal_pose(e, e, T(1)));
        }
        SUBCASE("agrees with the tests' own approx_pose on random near pairs") {
            Rng rng{157};
            for (int i = 0; i < 300; ++i) {
                CAPTURE(i);
                const auto p = random_pose<T>(rng, i % 2 ? 1e5 : 10);
                const auto q = pose_with_relative_angle(rng, p, 1e-3, 1e-3);
                // approx_pose's rotation measure is the max component, ours the 4-norm: they
                // agree away from the boundary (factor 2 either side)
                const T tol = T(1e-2);
                CHECK(dq::approx_equal_pose(p, q, tol));
                CHECK(p == approx_pose(q, tol));
                CHECK_FALSE(dq::approx_equal_pose(p, q, T(1e-6)));
                CHECK(p != approx_pose(q, T(1e-6)));
            }
        }
    }

    TEST_CASE("there is no pose * point: transform_point and transform_vector say which") {
        static_assert(!has_product<dq::DualQuaterniond, dq::Vector3d>::value);
        static_assert(!has_product<dq::DualQuaternionf, dq::Vector3f>::value);
        // the products that exist still do
        static_assert(has_product<dq::DualQuaterniond, dq::DualQuaterniond>::value);
        static_assert(has_product<dq::DualQuaterniond, double>::value);
        static_assert(has_product<float, dq::DualQuaternionf>::value);
        CHECK(true);
    }
}
