// Property-based tests: identities between different operations of the library (MATH.md §2-§5),
// on fixed-seed random inputs mixed with hard ones (tiny and near-pi relative angles, antipodal
// signs, pure translations, the identity, |t| up to 1e6, series thresholds). Expected values are
// either a second route through the library that must agree by a theorem, or an independent
// long-double formula from tests/support/test_support.hpp. Tolerances: MATH.md §7.
//
// DUALQUAT_REPORT=1 prints the worst error of each property at exit.

#include <algorithm>
#include <array>
#include <cmath>
#include <type_traits>
#include <utility>

#include <doctest/doctest.h>

#include "support/test_support.hpp"

namespace {

using namespace dualquat_test;
template <class T>
using DQ = dq::DualQuaternion<T>;
using ref::Vec;

// t of the issue: interpolation, extrapolation on both sides, the endpoints.
template <class T>
constexpr std::array<T, 8> kTaus = {T(-0.5), T(0), T(0.25), T(0.5), T(0.7), T(1), T(1.5), T(2)};
template <class T>
constexpr std::array<T, 4> kBetas = {T(0), T(0.5), T(1), T(2)};

// Relative angles just inside |r_A . r_B| >= 1e-3 (the sign decision is unambiguous there).
constexpr double kNearPi = 3.141592653589793 - 2.5e-3;
constexpr double kTwoPi = 2 * 3.141592653589793;

// ---- small helpers

/// B or -B, whichever is on A's side (the sign rule of MATH.md §5).
template <class T>
DQ<T> shortest(const DQ<T>& a, const DQ<T>& b) {
    const T c =
        a.real.w * b.real.w + a.real.x * b.real.x + a.real.y * b.real.y + a.real.z * b.real.z;
    return c < T(0) ? -b : b;
}

/// A pure rotation in dual-quaternion form (to compare quaternions with approx_pose).
template <class T>
DQ<T> rotation_only(const dq::Quaternion<T>& q) {
    return {q, {T(0), T(0), T(0), T(0)}};
}

/// Largest translation among the arguments: the magnitude errors are absolute in.
template <class... Z>
real magnitude(const Z&... z) {
    real m = 0;
    ((m = worst(m, translation_norm(z))), ...);
    return m;
}

template <class T>
real to_real(T x) {
    return static_cast<real>(x);
}

/// Independent slerp: q0 (q0* q1')^t with q1' on q0's side.
ref::Quat ref_slerp(ref::Quat q0, ref::Quat q1, real t) {
    if (q0.w * q1.w + q0.x * q1.x + q0.y * q1.y + q0.z * q1.z < 0) q1 = real(-1) * q1;
    const ref::Quat x = ref::conj(q0) * q1;
    const real s = ref::norm(ref::vec(x));
    if (s == 0) return q0;
    const real phi = std::atan2(s, x.w);
    const Vec v = (std::sin(t * phi) / s) * ref::vec(x);
    return q0 * ref::Quat{std::cos(t * phi), v.x, v.y, v.z};
}

/// 2 atan2(|v|, |w|): the rotation angle in [0, pi] of either sign.
template <class T>
real rotation_angle(const DQ<T>& z) {
    const ref::Quat r = ref::of(z.real);
    return 2 * std::atan2(ref::norm(ref::vec(r)), std::fabs(r.w));
}

// ---- 4x4 matrices in reference precision, column-major like to_matrix (m[4 * col + row])

using Mat = std::array<real, 16>;

template <class T>
Mat mat(const std::array<T, 16>& m) {
    Mat r{};
    for (std::size_t i = 0; i < 16; ++i) r[i] = static_cast<real>(m[i]);
    return r;
}

Mat operator*(const Mat& a, const Mat& b) {
    Mat c{};
    for (std::size_t col = 0; col < 4; ++col)
        for (std::size_t row = 0; row < 4; ++row)
            for (std::size_t k = 0; k < 4; ++k) c[4 * col + row] += a[4 * k + row] * b[4 * col + k];
    return c;
}

/// [R t; 0 1]^-1 = [R^T -R^T t; 0 1].
Mat rigid_inverse(const Mat& m) {
    Mat r{};
    for (std::size_t i = 0; i < 3; ++i)
        for (std::size_t j = 0; j < 3; ++j) r[4 * j + i] = m[4 * i + j];
    for (std::size_t i = 0; i < 3; ++i)
        r[12 + i] = -(r[i] * m[12] + r[4 + i] * m[13] + r[8 + i] * m[14]);
    r[15] = 1;
    return r;
}

/// expm([[w]x v; 0 0]) in closed form (Rodrigues; V = I + B W + C W^2), series below 1e-2.
Mat se3_exp(Vec w, Vec v) {
    const real th = ref::norm(w), t2 = th * th;
    real a, b, c;
    if (th < real(1e-2)) {
        a = 1 - t2 / 6 * (1 - t2 / 20 * (1 - t2 / 42));
        b = real(0.5) * (1 - t2 / 12 * (1 - t2 / 30 * (1 - t2 / 56)));
        c = (1 - t2 / 20 * (1 - t2 / 42 * (1 - t2 / 72))) / 6;
    } else {
        a = std::sin(th) / th;
        b = (1 - std::cos(th)) / t2;
        c = (th - std::sin(th)) / (t2 * th);
    }
    const real W[3][3] = {{0, -w.z, w.y}, {w.z, 0, -w.x}, {-w.y, w.x, 0}};
    real W2[3][3];
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j)
            W2[i][j] = W[i][0] * W[0][j] + W[i][1] * W[1][j] + W[i][2] * W[2][j];
    const real vv[3] = {v.x, v.y, v.z};
    Mat m{};
    for (int i = 0; i < 3; ++i) {
        real ti = 0;
        for (int j = 0; j < 3; ++j) {
            const real id = i == j ? 1 : 0;
            m[static_cast<std::size_t>(4 * j + i)] = id + a * W[i][j] + b * W2[i][j];
            ti += (id + b * W[i][j] + c * W2[i][j]) * vv[j];
        }
        m[static_cast<std::size_t>(12 + i)] = ti;
    }
    m[15] = 1;
    return m;
}

/// Rotation block and last row absolutely, translation column relative to max(1, |t_b|, scale).
real matrix_error(const Mat& a, const Mat& b, real scale) {
    real e = 0;
    for (std::size_t col = 0; col < 3; ++col)
        for (std::size_t row = 0; row < 4; ++row)
            e = worst(e, std::fabs(a[4 * col + row] - b[4 * col + row]));
    e = worst(e, std::fabs(a[15] - b[15]));
    const Vec ta{a[12], a[13], a[14]}, tb{b[12], b[13], b[14]};
    return worst(e, ref::norm(ta - tb) / worst(worst(real(1), ref::norm(tb)), scale));
}

// ---- input generators

template <class T>
DQ<T> signed_dq(Rng& rng, const ref::Dq& z) {
    return ref::to<T>(rng.coin() ? -z : z);
}

/// Rotation by `angle` about a random axis, then a translation in [-h, h]^3, times `sign`.
template <class T>
DQ<T> motion(Rng& rng, double angle, double h, real sign) {
    const ref::Quat r = ref::axis_angle(random_direction(rng), static_cast<real>(angle));
    const ref::Dq z =
        ref::from_rt(r, random_vector(rng, h));  // (draws sequenced: same inputs on every compiler)
    return ref::to<T>(sign > 0 ? z : -z);
}

template <class T>
struct PairCase {
    DQ<T> a, b;
    const char* kind;
};

constexpr int kPairKinds = 15;

constexpr int kPairRounds = 50;  // loops run kPairRounds * kPairKinds pairs (heavier ones half)

/// A random pose whose rotation is not within ~1 degree of the ambiguous r_A . r_B = 0 to a's
/// (MATH.md §7 item 5: there the shortest-path sign is a coin toss for every rounding).
template <class T>
DQ<T> random_partner(Rng& rng, const DQ<T>& a, double max_translation = 10) {
    for (;;) {
        const DQ<T> b = random_pose<T>(rng, max_translation);
        const T c =
            a.real.w * b.real.w + a.real.x * b.real.x + a.real.y * b.real.y + a.real.z * b.real.z;
        if (std::fabs(c) >= T(1e-2)) return b;
    }
}

template <class T>
PairCase<T> pair_case(Rng& rng, int i) {
    const DQ<T> a = random_pose<T>(rng);
    const DQ<T> id = DQ<T>::identity();
    switch (i % kPairKinds) {
        case 0:
            return {a, random_partner(rng, a), "independent random poses"};
        case 1:
            return {a, pose_with_relative_angle(rng, a, 0.0),
                    "relative angle 0 (pure relative translation)"};
        case 2:
            return {a, pose_with_relative_angle(rng, a, 1e-12), "relative angle 1e-12"};
        case 3:
            return {a, pose_with_relative_angle(rng, a, 1e-9), "relative angle 1e-9"};
        case 4:
            return {a, pose_with_relative_angle(rng, a, 1e-6), "relative angle 1e-6"};
        case 5:
            return {a, pose_with_relative_angle(rng, a, 1e-3), "relative angle 1e-3"};
        case 6:
            return {a, pose_with_relative_angle(rng, a, kNearPi), "relative angle pi - 2.5e-3"};
        case 7:
            return {a, -a, "antipodal B = -A"};
        case 8:
            return {a, a, "B = A"};
        case 9:
            return {id, id, "identity, identity"};
        case 10:
            return {id, random_partner(rng, id), "identity, random pose"};
        case 11: {
            const ref::Quat one{1, 0, 0, 0};
            return {signed_dq<T>(rng, ref::from_rt(one, random_vector(rng, 10))),
                    signed_dq<T>(rng, ref::from_rt(one, random_vector(rng, 10))),
                    "pure translations"};
        }
        case 12: {
            const DQ<T> far = random_pose<T>(rng, 1e6);
            return {far, random_partner(rng, far, 1e6), "|t| up to 1e6"};
        }
        case 13: {
            const DQ<T> far = random_pose<T>(rng, 1e6);
            return {far, pose_with_relative_angle(rng, far, 1e-6, 1e6),
                    "|t| up to 1e6, relative angle 1e-6"};
        }
        default:
            return {a, pose_with_relative_angle(rng, a, 2.0943951023931953, 0.0),
                    "120 degrees, no relative translation"};
    }
}

template <class T>
struct PoseCase {
    DQ<T> x;
    const char* kind;
};

constexpr int kPoseKinds = 16;
constexpr int kPoseRounds = 120;  // loops run kPoseRounds * kPoseKinds poses (heavier ones half)

// Half angles phi at the series thresholds of detail/series.hpp (x = max(1, |tau|) phi against
// 1e-3 and 0.02 in double, 3e-2 and 0.1 in float), on both sides, for |tau| <= 1 and tau = 2.
constexpr std::array<double, 16> kThresholdHalfAngles = {
    0.999e-3,  1.001e-3,  0.0199,  0.0201,  0.0299,  0.0301,  0.0999,  0.1001,
    0.4995e-3, 0.5005e-3, 0.00995, 0.01005, 0.01495, 0.01505, 0.04995, 0.05005};

template <class T>
PoseCase<T> pose_case(Rng& rng, int i) {
    const DQ<T> id = DQ<T>::identity();
    switch (i % kPoseKinds) {
        case 0:
            return {random_pose<T>(rng), "random pose"};
        case 1:
            return {id, "identity"};
        case 2:
            return {-id, "-identity (w = -1)"};
        case 3:
            return {motion<T>(rng, 0, 10, 1), "pure translation"};
        case 4:
            return {motion<T>(rng, 0, 10, -1), "pure translation, w = -1"};
        case 5:
            return {motion<T>(rng, 1e-12, 10, 1), "angle 1e-12"};
        case 6:
            return {motion<T>(rng, 1e-9, 10, 1), "angle 1e-9"};
        case 7:
            return {motion<T>(rng, 1e-6, 10, 1), "angle 1e-6"};
        case 8:
            return {motion<T>(rng, 1e-3, 10, 1), "angle 1e-3"};
        case 9: {
            const Vec l = random_direction(rng);
            return {signed_dq<T>(rng, ref::from_rt({0, l.x, l.y, l.z}, random_vector(rng, 10))),
                    "angle pi exactly (w = 0)"};
        }
        case 10:
            return {motion<T>(rng, kNearPi, 10, rng.coin() ? 1 : -1), "angle pi - 2.5e-3"};
        case 11:
            return {motion<T>(rng, kTwoPi - 1e-3, 10, 1), "angle 2 pi - 1e-3 (w < 0)"};
        case 12:
            return {motion<T>(rng, kTwoPi - 1e-9, 10, 1), "angle 2 pi - 1e-9 (w < 0)"};
        case 13:
            return {random_pose<T>(rng, 1e6), "|t| up to 1e6"};
        case 14:
            return {motion<T>(rng, rng.uniform(0.0, kTwoPi), 0, 1), "pure rotation"};
        default: {
            const double half = kThresholdHalfAngles[static_cast<std::size_t>(i / kPoseKinds) %
                                                     kThresholdHalfAngles.size()];
            return {motion<T>(rng, 2 * half, 10, 1), "half angle at a series threshold"};
        }
    }
}

}  // namespace

// =====================================================================================
TEST_SUITE("properties") {
    // ---- ScLERP, MATH.md §5.3 --------------------------------------------------------

    TEST_CASE_TEMPLATE("sclerp reproduces A at t = 0 and B at t = 1", T, float, double) {
        real& worst0 = worst_error<T>("sclerp(A, B, 0) = A");
        real& worst1 = worst_error<T>("sclerp(A, B, 1) = B");
        Rng rng{101};
        for (int i = 0; i < 2 * kPairRounds * kPairKinds; ++i) {
            CAPTURE(i);
            const PairCase<T> c = pair_case<T>(rng, i);
            CAPTURE(c.kind);
            const real s = magnitude(c.a, c.b);
            CHECK(dq::sclerp(c.a, c.b, T(0)) ==
                  approx_pose(c.a, single_op_tol<T>(), s).record(worst0));
            CHECK(dq::sclerp(c.a, c.b, T(1)) ==
                  approx_pose(c.b, single_op_tol<T>(), s).record(worst1));
        }
    }

    TEST_CASE_TEMPLATE("sclerp equals the right form (B' A*)^t A", T, float, double) {
        real& w = worst_error<T>("sclerp(A, B, t) = (B' A*)^t A");
        Rng rng{102};
        for (int i = 0; i < kPairRounds * kPairKinds; ++i) {
            CAPTURE(i);
            const PairCase<T> c = pair_case<T>(rng, i);
            CAPTURE(c.kind);
            const DQ<T> y = shortest(c.a, c.b) * dq::conjugate(c.a);
            for (const T t : kTaus<T>) {
                CAPTURE(t);
                CHECK(dq::sclerp(c.a, c.b, t) ==
                      approx_pose(dq::pow(y, t) * c.a, chained_tol<T>(), magnitude(c.a, c.b))
                          .record(w));
            }
        }
    }

    TEST_CASE_TEMPLATE("sclerp is symmetric: sclerp(A, B, t) = sclerp(B, A, 1 - t)", T, float,
                       double) {
        real& w = worst_error<T>("sclerp symmetry");
        Rng rng{103};
        for (int i = 0; i < kPairRounds * kPairKinds; ++i) {
            CAPTURE(i);
            const PairCase<T> c = pair_case<T>(rng, i);
            CAPTURE(c.kind);
            for (const T t : kTaus<T>) {
                CAPTURE(t);
                CHECK(dq::sclerp(c.b, c.a, T(1) - t) ==
                      approx_pose(dq::sclerp(c.a, c.b, t), chained_tol<T>(), magnitude(c.a, c.b))
                          .record(w));
            }
        }
    }

    TEST_CASE_TEMPLATE("sclerp is left-invariant: sclerp(C A, C B, t) = C sclerp(A, B, t)", T,
                       float, double) {
        real& w = worst_error<T>("sclerp left invariance");
        Rng rng{104};
        for (int i = 0; i < kPairRounds * kPairKinds; ++i) {
            CAPTURE(i);
            const PairCase<T> c = pair_case<T>(rng, i);
            CAPTURE(c.kind);
            const DQ<T> g = (i % 3 == 0) ? random_pose<T>(rng, 1e3) : random_pose<T>(rng);
            for (const T t : kTaus<T>) {
                CAPTURE(t);
                CHECK(dq::sclerp(g * c.a, g * c.b, t) == approx_pose(g * dq::sclerp(c.a, c.b, t),
                                                                     chained_tol<T>(),
                                                                     magnitude(c.a, c.b, g))
                                                             .record(w));
            }
        }
    }

    TEST_CASE_TEMPLATE("sclerp is right-invariant: sclerp(A D, B D, t) = sclerp(A, B, t) D", T,
                       float, double) {
        real& w = worst_error<T>("sclerp right invariance");
        Rng rng{105};
        for (int i = 0; i < kPairRounds * kPairKinds; ++i) {
            CAPTURE(i);
            const PairCase<T> c = pair_case<T>(rng, i);
            CAPTURE(c.kind);
            const DQ<T> d = (i % 3 == 0) ? random_pose<T>(rng, 1e3) : random_pose<T>(rng);
            for (const T t : kTaus<T>) {
                CAPTURE(t);
                CHECK(dq::sclerp(c.a * d, c.b * d, t) == approx_pose(dq::sclerp(c.a, c.b, t) * d,
                                                                     chained_tol<T>(),
                                                                     magnitude(c.a, c.b, d))
                                                             .record(w));
            }
        }
    }

    TEST_CASE_TEMPLATE("sclerp has a constant twist: S(t)^-1 S(t + h) = X^h with X = A* B'", T,
                       float, double) {
        real& w = worst_error<T>("sclerp constant twist");
        Rng rng{106};
        const std::array<T, 3> hs = {T(0.125), T(-0.3), T(0.5)};
        for (int i = 0; i < kPairRounds / 2 * kPairKinds; ++i) {
            CAPTURE(i);
            const PairCase<T> c = pair_case<T>(rng, i);
            CAPTURE(c.kind);
            const DQ<T> x = dq::conjugate(c.a) * shortest(c.a, c.b);
            for (const T h : hs) {
                const DQ<T> xh = dq::pow(x, h);
                for (const T t : kTaus<T>) {
                    CAPTURE(h);
                    CAPTURE(t);
                    const DQ<T> step =
                        dq::conjugate(dq::sclerp(c.a, c.b, t)) * dq::sclerp(c.a, c.b, t + h);
                    CHECK(step == approx_pose(xh, chained_tol<T>(), magnitude(c.a, c.b)).record(w));
                }
            }
        }
    }

    TEST_CASE_TEMPLATE("the rotation part of sclerp is the slerp of the rotations", T, float,
                       double) {
        real& w = worst_error<T>("rotation(sclerp) = slerp(r_A, r_B)");
        Rng rng{107};
        for (int i = 0; i < kPairRounds * kPairKinds; ++i) {
            CAPTURE(i);
            const PairCase<T> c = pair_case<T>(rng, i);
            CAPTURE(c.kind);
            for (const T t : kTaus<T>) {
                CAPTURE(t);
                CHECK(rotation_only(dq::rotation(dq::sclerp(c.a, c.b, t))) ==
                      approx_pose(rotation_only(dq::slerp(c.a.real, c.b.real, t)), chained_tol<T>())
                          .record(w));
            }
        }
    }

    TEST_CASE_TEMPLATE("sclerp is the matrix geodesic M_A expm(t logm(M_A^-1 M_B))", T, float,
                       double) {
        // Without a matrix logm: L = hat(2 log(A* B')) must be the principal logarithm of
        // M_A^-1 M_B (its exponential, by an independent closed form, is M_A^-1 M_B, and its
        // rotation angle is at most pi, which makes it unique), and M(sclerp(t)) = M_A expm(t L).
        real& w_log = worst_error<T>("expm(hat(2 log(A* B'))) = M_A^-1 M_B");
        real& w_geo = worst_error<T>("M(sclerp(t)) = M_A expm(t L)");
        real& w_grp = worst_error<T>("M(S(t)) M_A^-1 M(S(s)) = M(S(t + s))");
        Rng rng{108};
        for (int i = 0; i < kPairRounds * kPairKinds; ++i) {
            CAPTURE(i);
            const PairCase<T> c = pair_case<T>(rng, i);
            CAPTURE(c.kind);
            const real s = magnitude(c.a, c.b);
            const Mat ma = mat(dq::to_matrix(c.a)), mb = mat(dq::to_matrix(c.b));
            const DQ<T> l = dq::log(dq::conjugate(c.a) * shortest(c.a, c.b));
            const Vec omega2 = real(2) * ref::of(dq::vector_part(l.real));
            const Vec u2 = real(2) * ref::of(dq::vector_part(l.dual));
            CHECK(ref::norm(omega2) <= pi + to_real(angle_tol<T>()));  // principal
            const real e_log = matrix_error(se3_exp(omega2, u2), rigid_inverse(ma) * mb, s);
            w_log = worst(w_log, e_log);
            CHECK(e_log <= to_real(chained_tol<T>()));
            for (const T t : kTaus<T>) {
                CAPTURE(t);
                const real tt = to_real(t);
                const Mat mt = mat(dq::to_matrix(dq::sclerp(c.a, c.b, t)));
                const real e_geo = matrix_error(mt, ma * se3_exp(tt * omega2, tt * u2), s);
                w_geo = worst(w_geo, e_geo);
                CHECK(e_geo <= to_real(chained_tol<T>()));
                const T t2 = T(0.25);
                const Mat product =
                    mt * rigid_inverse(ma) * mat(dq::to_matrix(dq::sclerp(c.a, c.b, t2)));
                const real e_grp =
                    matrix_error(product, mat(dq::to_matrix(dq::sclerp(c.a, c.b, t + t2))), s);
                w_grp = worst(w_grp, e_grp);
                CHECK(e_grp <= to_real(chained_tol<T>()));
            }
        }
    }

    TEST_CASE_TEMPLATE("sclerp gives the same path for B and -B", T, float, double) {
        real& w = worst_error<T>("sclerp(A, -B, t) = sclerp(A, B, t)");
        Rng rng{109};
        for (int i = 0; i < kPairRounds * kPairKinds; ++i) {
            CAPTURE(i);
            const PairCase<T> c = pair_case<T>(rng, i);
            CAPTURE(c.kind);
            for (const T t : kTaus<T>) {
                CAPTURE(t);
                CHECK(dq::sclerp(c.a, -c.b, t) ==
                      approx_pose(dq::sclerp(c.a, c.b, t), single_op_tol<T>(), magnitude(c.a, c.b))
                          .record(w));
                CHECK(dq::sclerp(-c.a, c.b, t) ==
                      approx_pose(dq::sclerp(c.a, c.b, t), single_op_tol<T>(), magnitude(c.a, c.b))
                          .record(w));
            }
        }
    }

    TEST_CASE_TEMPLATE("every interpolator returns a unit dual quaternion", T, float, double) {
        real& w = worst_error<T>("unit defect of sclerp/seplerp/dlb/kenlerp");
        Rng rng{110};
        for (int i = 0; i < kPairRounds / 2 * kPairKinds; ++i) {
            CAPTURE(i);
            const PairCase<T> c = pair_case<T>(rng, i);
            CAPTURE(c.kind);
            for (const T t : kTaus<T>) {
                CAPTURE(t);
                const real e = worst(worst(unit_defect(dq::sclerp(c.a, c.b, t)),
                                           unit_defect(dq::seplerp(c.a, c.b, t))),
                                     unit_defect(dq::dlb(c.a, c.b, t)));
                w = worst(w, e);
                CHECK(e <= to_real(unit_tol<T>()));
                for (const T beta : kBetas<T>) {
                    CAPTURE(beta);
                    const real ek = unit_defect(dq::kenlerp(c.a, c.b, t, beta));
                    w = worst(w, ek);
                    CHECK(ek <= to_real(unit_tol<T>()));
                }
            }
        }
    }

    // ---- SEP (decoupled), MATH.md §5.1 -----------------------------------------------

    TEST_CASE_TEMPLATE(
        "seplerp rotates by slerp and moves the origin on the chord at constant speed", T, float,
        double) {
        real& w = worst_error<T>("seplerp = (slerp, (1 - t) t_A + t t_B) (reference)");
        Rng rng{201};
        for (int i = 0; i < kPairRounds * kPairKinds; ++i) {
            CAPTURE(i);
            const PairCase<T> c = pair_case<T>(rng, i);
            CAPTURE(c.kind);
            const ref::Dq a = ref::of(c.a), b = ref::of(c.b);
            const Vec ta = ref::translation(a), tb = ref::translation(b);
            for (const T t : kTaus<T>) {
                CAPTURE(t);
                const real tt = to_real(t);
                const ref::Dq want = ref::from_rt(ref_slerp(a.r, b.r, tt), (1 - tt) * ta + tt * tb);
                CHECK(dq::seplerp(c.a, c.b, t) ==
                      approx_pose(ref::to<T>(want), single_op_tol<T>(), magnitude(c.a, c.b))
                          .record(w));
            }
        }
    }

    TEST_CASE_TEMPLATE("seplerp is left-invariant: seplerp(C A, C B, t) = C seplerp(A, B, t)", T,
                       float, double) {
        real& w = worst_error<T>("seplerp left invariance");
        Rng rng{202};
        for (int i = 0; i < kPairRounds * kPairKinds; ++i) {
            CAPTURE(i);
            const PairCase<T> c = pair_case<T>(rng, i);
            CAPTURE(c.kind);
            const DQ<T> g = random_pose<T>(rng);
            for (const T t : kTaus<T>) {
                CAPTURE(t);
                CHECK(dq::seplerp(g * c.a, g * c.b, t) == approx_pose(g * dq::seplerp(c.a, c.b, t),
                                                                      chained_tol<T>(),
                                                                      magnitude(c.a, c.b, g))
                                                              .record(w));
            }
        }
    }

    TEST_CASE_TEMPLATE(
        "seplerp is not right-invariant: at 120 degrees the new pivot's path moves off the arc", T,
        float, double) {
        // B = A X, X a 120-degree rotation about l (any translation); D puts the body origin at p
        // (|p| = 2, p perpendicular to l). seplerp(A D, B D) moves A's point p on the chord;
        // seplerp(A, B) D moves it on the arc. Difference: R_A [(1 - t) p + t R_X p - R_X^t p],
        // of length |p| (1 - cos 60 deg) = 1 at t = 1/2.
        real& w = worst_error<T>("seplerp(A D, B D) - seplerp(A, B) D = chord - arc (reference)");
        Rng rng{203};
        const real theta = 2 * pi / 3;
        for (int i = 0; i < 250; ++i) {
            CAPTURE(i);
            const DQ<T> a = random_pose<T>(rng);
            const Vec l = random_direction(rng);
            const ref::Quat rx = ref::axis_angle(l, theta);
            const DQ<T> b = signed_dq<T>(rng, ref::of(a) * ref::from_rt(rx, random_vector(rng, 5)));
            const Vec q = ref::cross(l, random_direction(rng));
            const Vec pp = (2 / ref::norm(q)) * q;  // |p| = 2, perpendicular to l
            const DQ<T> d = ref::to<T>(ref::from_rt(random_unit_quat(rng), pp));
            const real s = magnitude(a, b, d);
            for (const T t : {T(0.25), T(0.5), T(0.7)}) {
                CAPTURE(t);
                const real tt = to_real(t);
                const DQ<T> moved = dq::seplerp(a * d, b * d, t);
                const DQ<T> carried = dq::seplerp(a, b, t) * d;
                CHECK(moved != approx_pose(carried, T(1e-2)));  // must differ, by a lot
                // ... by exactly the chord-arc offset, with the same rotation:
                const Vec want = ref::rotate(ref::of(a.real),
                                             (1 - tt) * pp + tt * ref::rotate(rx, pp) -
                                                 ref::rotate(ref::axis_angle(l, tt * theta), pp));
                const Vec got =
                    ref::translation(ref::of(moved)) - ref::translation(ref::of(carried));
                const real e = ref::norm(got - want) / worst(real(1), s);
                w = worst(w, e);
                CHECK(e <= to_real(chained_tol<T>()));
                CHECK(rotation_only(moved.real) ==
                      approx_pose(rotation_only(carried.real), chained_tol<T>()));
                if (t == T(0.5)) {
                    CHECK(std::fabs(ref::norm(got) - 1) <=
                          to_real(chained_tol<T>()) * worst(real(1), s));
                }
            }
        }
    }

    // ---- DLB, MATH.md §5.2 -----------------------------------------------------------

    TEST_CASE_TEMPLATE("dlb reproduces the endpoints and is left- and right-invariant", T, float,
                       double) {
        real& w_end = worst_error<T>("dlb endpoints");
        real& w_left = worst_error<T>("dlb left invariance");
        real& w_right = worst_error<T>("dlb right invariance");
        Rng rng{301};
        for (int i = 0; i < kPairRounds * kPairKinds; ++i) {
            CAPTURE(i);
            const PairCase<T> c = pair_case<T>(rng, i);
            CAPTURE(c.kind);
            const DQ<T> g = random_pose<T>(rng), d = random_pose<T>(rng);
            const real s = magnitude(c.a, c.b, g, d);
            CHECK(dq::dlb(c.a, c.b, T(0)) == approx_pose(c.a, single_op_tol<T>(), s).record(w_end));
            CHECK(dq::dlb(c.a, c.b, T(1)) == approx_pose(c.b, single_op_tol<T>(), s).record(w_end));
            for (const T t : kTaus<T>) {
                CAPTURE(t);
                CHECK(dq::dlb(g * c.a, g * c.b, t) ==
                      approx_pose(g * dq::dlb(c.a, c.b, t), chained_tol<T>(), s).record(w_left));
                CHECK(dq::dlb(c.a * d, c.b * d, t) ==
                      approx_pose(dq::dlb(c.a, c.b, t) * d, chained_tol<T>(), s).record(w_right));
            }
        }
    }

    TEST_CASE_TEMPLATE("dlb equals sclerp when the relative motion is a pure translation", T, float,
                       double) {
        real& w = worst_error<T>("dlb = sclerp for a pure relative translation");
        Rng rng{302};
        for (int i = 0; i < 400; ++i) {
            CAPTURE(i);
            const DQ<T> a = random_pose<T>(rng, i % 2 == 0 ? 10 : 1e6);
            const DQ<T> b = pose_with_relative_angle(rng, a, 0.0, i % 2 == 0 ? 10 : 1e6);
            for (const T t : kTaus<T>) {
                CAPTURE(t);
                CHECK(
                    dq::dlb(a, b, t) ==
                    approx_pose(dq::sclerp(a, b, t), chained_tol<T>(), magnitude(a, b)).record(w));
            }
        }
    }

    TEST_CASE_TEMPLATE("dlb runs at non-constant speed: 120 degrees give 27.80 degrees at t = 1/4",
                       T, float, double) {
        // MATH.md 5.2: A^-1 DLB(t) is the screw (2 f(O), d f'(O), l, m) of X = A^-1 B' = (theta, d,
        // l, m), O = theta / 2, f = atan2(t sin O, 1 - t + t cos O): same axis, non-uniform rate.
        real& w = worst_error<T>("A* dlb(A, B, t) = screw(2 f, d f', l, m) (reference)");
        Rng rng{303};
        const real theta = 2 * pi / 3, om = theta / 2;
        for (int i = 0; i < 250; ++i) {
            CAPTURE(i);
            const DQ<T> a = random_pose<T>(rng);
            const Vec l = random_direction(rng);
            const Vec m = ref::cross(random_vector(rng, 5), l);
            const real dist = static_cast<real>(rng.uniform(-5.0, 5.0));
            const DQ<T> b = signed_dq<T>(rng, ref::of(a) * ref::from_screw(theta, dist, l, m));
            for (const T t : {T(0.1), T(0.25), T(0.5), T(0.7), T(0.9)}) {
                CAPTURE(t);
                const real tt = to_real(t);
                const real f = std::atan2(tt * std::sin(om), 1 - tt + tt * std::cos(om));
                const real fp = tt * (tt + (1 - tt) * std::cos(om)) /
                                ((1 - tt) * (1 - tt) + 2 * tt * (1 - tt) * std::cos(om) + tt * tt);
                const DQ<T> rel = dq::conjugate(a) * dq::dlb(a, b, t);
                CHECK(rel == approx_pose(ref::to<T>(ref::from_screw(2 * f, dist * fp, l, m)),
                                         chained_tol<T>(), magnitude(a, b))
                                 .record(w));
                if (t == T(0.25)) {
                    const real deg = rotation_angle(rel) * 180 / pi;
                    CHECK(std::fabs(deg - real(27.80)) <= real(0.005));
                    CHECK(std::fabs(deg - 30) >= real(2));  // sclerp would give 30 degrees
                }
            }
        }
    }

    // ---- KenLERP, MATH.md §5.4 -------------------------------------------------------

    TEST_CASE_TEMPLATE("kenlerp reproduces the endpoints for every beta", T, float, double) {
        real& w = worst_error<T>("kenlerp endpoints");
        Rng rng{401};
        for (int i = 0; i < kPairRounds * kPairKinds; ++i) {
            CAPTURE(i);
            const PairCase<T> c = pair_case<T>(rng, i);
            CAPTURE(c.kind);
            const real s = magnitude(c.a, c.b);
            for (const T beta : kBetas<T>) {
                CAPTURE(beta);
                CHECK(dq::kenlerp(c.a, c.b, T(0), beta) ==
                      approx_pose(c.a, single_op_tol<T>(), s).record(w));
                CHECK(dq::kenlerp(c.a, c.b, T(1), beta) ==
                      approx_pose(c.b, single_op_tol<T>(), s).record(w));
            }
        }
    }

    TEST_CASE_TEMPLATE("kenlerp with beta = 0 is seplerp and with beta = 1 is sclerp", T, float,
                       double) {
        real& w0 = worst_error<T>("kenlerp(beta = 0) = seplerp");
        real& w1 = worst_error<T>("kenlerp(beta = 1) = sclerp");
        Rng rng{402};
        for (int i = 0; i < kPairRounds * kPairKinds; ++i) {
            CAPTURE(i);
            const PairCase<T> c = pair_case<T>(rng, i);
            CAPTURE(c.kind);
            const real s = magnitude(c.a, c.b);
            for (const T t : kTaus<T>) {
                CAPTURE(t);
                CHECK(dq::kenlerp(c.a, c.b, t, T(0)) ==
                      approx_pose(dq::seplerp(c.a, c.b, t), chained_tol<T>(), s).record(w0));
                CHECK(dq::kenlerp(c.a, c.b, t, T(1)) ==
                      approx_pose(dq::sclerp(c.a, c.b, t), chained_tol<T>(), s).record(w1));
            }
        }
    }

    TEST_CASE_TEMPLATE("kenlerp is left-invariant for every beta", T, float, double) {
        real& w = worst_error<T>("kenlerp left invariance");
        Rng rng{403};
        for (int i = 0; i < kPairRounds / 2 * kPairKinds; ++i) {
            CAPTURE(i);
            const PairCase<T> c = pair_case<T>(rng, i);
            CAPTURE(c.kind);
            const DQ<T> g = random_pose<T>(rng);
            const real s = magnitude(c.a, c.b, g);
            for (const T t : kTaus<T>) {
                for (const T beta : kBetas<T>) {
                    CAPTURE(t);
                    CAPTURE(beta);
                    CHECK(dq::kenlerp(g * c.a, g * c.b, t, beta) ==
                          approx_pose(g * dq::kenlerp(c.a, c.b, t, beta), chained_tol<T>(), s)
                              .record(w));
                }
            }
        }
    }

    TEST_CASE_TEMPLATE(
        "kenlerp bends the chord by beta times the arc's offset; the sagitta is 2|m| "
        "sin^2(theta/4)",
        T, float, double) {
        // X = A^-1 B' = screw (theta, d, l, m), p = l x m the axis point nearest A's origin. Then
        // t_ken(t, beta) = (1 - t) t_A + t t_B + beta R_A [(1 - t) p - R_X(t) p + t R_X(1) p] and
        // the rotation is slerp (MATH.md 5.4). At t = 1/2: |t_sclerp - t_sep| = 2 |m|
        // sin^2(theta/4), and beta = 2 bulges twice that.
        real& w = worst_error<T>("kenlerp = chord + beta Delta (reference)");
        real& w_sag = worst_error<T>("sagitta |t_sclerp - t_sep| = 2|m| sin^2(theta/4)");
        Rng rng{404};
        for (int i = 0; i < 300; ++i) {
            CAPTURE(i);
            const DQ<T> a = random_pose<T>(rng);
            const real theta = i % 3 == 0 ? 2 * pi / 3 : static_cast<real>(rng.uniform(0.3, 3.0));
            const Vec l = random_direction(rng);
            const Vec m = ref::cross(random_vector(rng, 5), l);
            const Vec p = ref::cross(l, m);
            const real dist = static_cast<real>(rng.uniform(-5.0, 5.0));
            const DQ<T> b = signed_dq<T>(rng, ref::of(a) * ref::from_screw(theta, dist, l, m));
            const ref::Quat ra = ref::of(a.real);
            const Vec ta = ref::translation(ref::of(a)), tb = ref::translation(ref::of(b));
            const real s = magnitude(a, b);
            for (const T t : kTaus<T>) {
                const real tt = to_real(t);
                const ref::Quat rt = ref::axis_angle(l, tt * theta);
                const Vec delta =
                    ref::rotate(ra, (1 - tt) * p - ref::rotate(rt, p) +
                                        tt * ref::rotate(ref::axis_angle(l, theta), p));
                for (const T beta : kBetas<T>) {
                    CAPTURE(t);
                    CAPTURE(beta);
                    const ref::Dq want =
                        ref::from_rt(ra * rt, (1 - tt) * ta + tt * tb + to_real(beta) * delta);
                    CHECK(dq::kenlerp(a, b, t, beta) ==
                          approx_pose(ref::to<T>(want), chained_tol<T>(), s).record(w));
                }
            }
            const T half = T(0.5);
            const Vec t_sep = ref::translation(ref::of(dq::seplerp(a, b, half)));
            const real sagitta = 2 * ref::norm(m) * std::pow(std::sin(theta / 4), 2);
            const real dev1 = ref::norm(ref::translation(ref::of(dq::sclerp(a, b, half))) - t_sep);
            const real dev2 =
                ref::norm(ref::translation(ref::of(dq::kenlerp(a, b, half, T(2)))) - t_sep);
            const real e =
                worst(std::fabs(dev1 - sagitta), std::fabs(dev2 - 2 * sagitta)) / worst(real(1), s);
            w_sag = worst(w_sag, e);
            CHECK(e <= to_real(chained_tol<T>()));
        }
    }

    // ---- pow, exp, log, MATH.md §4 ---------------------------------------------------

    TEST_CASE_TEMPLATE("pow obeys the group law pow(x, a) pow(x, b) = pow(x, a + b)", T, float,
                       double) {
        real& w = worst_error<T>("pow group law");
        Rng rng{501};
        for (int i = 0; i < kPoseRounds / 2 * kPoseKinds; ++i) {
            CAPTURE(i);
            const PoseCase<T> c = pose_case<T>(rng, i);
            CAPTURE(c.kind);
            for (int k = 0; k < 6; ++k) {
                const T ea = kTaus<T>[static_cast<std::size_t>(rng.uniform(0.0, 8.0))];
                const T eb = k < 3 ? rng.uniform(T(-2), T(2))
                                   : kTaus<T>[static_cast<std::size_t>(rng.uniform(0.0, 8.0))];
                CAPTURE(ea);
                CAPTURE(eb);
                const DQ<T> xa = dq::pow(c.x, ea), xb = dq::pow(c.x, eb),
                            xab = dq::pow(c.x, ea + eb);
                // Element equality (no sign freedom); errors are absolute in the largest
                // translation.
                CHECK(xa * xb ==
                      approx_dq(xab, chained_tol<T>(), magnitude(c.x, xa, xb, xab)).record(w));
            }
        }
        // Large exponents on small angles: the series are chosen by x = max(1, |tau|) phi, not phi.
        real& w_big = worst_error<T>("pow group law, |tau| phi up to 3 with phi at the thresholds");
        for (int i = 0; i < 400; ++i) {
            CAPTURE(i);
            const double phi =
                kThresholdHalfAngles[static_cast<std::size_t>(i) % kThresholdHalfAngles.size()];
            const DQ<T> x = motion<T>(rng, 2 * phi, 10, 1);
            const T magnitude_big = static_cast<T>(rng.uniform(0.3, 3.0) / phi);
            const T big = rng.coin() ? magnitude_big : -magnitude_big;
            CAPTURE(phi);
            CAPTURE(big);
            const DQ<T> xa = dq::pow(x, big), x2a = dq::pow(x, T(2) * big),
                        xa1 = dq::pow(x, big + T(1));
            CHECK(xa * xa == approx_dq(x2a, chained_tol<T>(), magnitude(x, xa, x2a)).record(w_big));
            CHECK(xa * x == approx_dq(xa1, chained_tol<T>(), magnitude(x, xa, xa1)).record(w_big));
        }
    }

    TEST_CASE_TEMPLATE("pow has the integer powers x^2 = x x, x^-1 = x*, x^0 = 1, x^1 = x", T,
                       float, double) {
        real& w2 = worst_error<T>("pow(x, 2) = x x");
        real& wm1 = worst_error<T>("pow(x, -1) = conjugate(x)");
        real& w0 = worst_error<T>("pow(x, 0) = identity, pow(x, 1) = x");
        Rng rng{502};
        for (int i = 0; i < kPoseRounds * kPoseKinds; ++i) {
            CAPTURE(i);
            const PoseCase<T> c = pose_case<T>(rng, i);
            CAPTURE(c.kind);
            const real s = magnitude(c.x);
            CHECK(dq::pow(c.x, T(2)) == approx_dq(c.x * c.x, single_op_tol<T>(), 2 * s).record(w2));
            CHECK(dq::pow(c.x, T(-1)) ==
                  approx_dq(dq::conjugate(c.x), single_op_tol<T>(), s).record(wm1));
            CHECK(dq::pow(c.x, T(0)) ==
                  approx_dq(DQ<T>::identity(), single_op_tol<T>(), s).record(w0));
            CHECK(dq::pow(c.x, T(1)) == approx_dq(c.x, single_op_tol<T>(), s).record(w0));
        }
    }

    TEST_CASE_TEMPLATE("exp(log(x)) = x and log(exp(xi)) = xi for |omega| < pi/2", T, float,
                       double) {
        real& w_el = worst_error<T>("exp(log(x)) = x");
        real& w_le = worst_error<T>("log(exp(xi)) = xi");
        real& w_unit = worst_error<T>("unit defect of exp(xi)");
        Rng rng{503};
        for (int i = 0; i < kPoseRounds * kPoseKinds; ++i) {
            CAPTURE(i);
            const PoseCase<T> c = pose_case<T>(rng, i);
            CAPTURE(c.kind);
            const DQ<T> l = dq::log(c.x);
            CHECK(l.real.w == T(0));  // a pure dual vector
            CHECK(l.dual.w == T(0));
            // log of this exact element: no sign freedom. Near a full turn |u| ~ |t| / sin(theta/2)
            // and the errors are absolute in it: scale with |u|.
            const real s = worst(magnitude(c.x), 2 * ref::norm(ref::of(dq::vector_part(l.dual))));
            CHECK(dq::exp(l) == approx_dq(c.x, chained_tol<T>(), s).record(w_el));
        }
        const std::array<double, 12> half_angles = {0,        1e-12,    1e-9,   1e-6,
                                                    0.999e-3, 1.001e-3, 0.0199, 0.0201,
                                                    0.0299,   0.0301,   0.0999, 0.1001};
        for (int i = 0; i < 1500; ++i) {
            CAPTURE(i);
            const double phi =
                i % 2 == 0 ? rng.uniform(0.0, 1.5607963267948966)
                           : half_angles[static_cast<std::size_t>(i / 2) % half_angles.size()];
            CAPTURE(phi);
            const Vec om = static_cast<real>(phi) * random_direction(rng);
            const Vec u = random_vector(rng, i % 7 == 0 ? 1e5 : 5);
            const ref::Dq xi_ref{{0, om.x, om.y, om.z}, {0, u.x, u.y, u.z}};
            const DQ<T> xi = ref::to<T>(xi_ref);
            const DQ<T> e = dq::exp(xi);
            const real ud = unit_defect(e);
            w_unit = worst(w_unit, ud);
            CHECK(ud <= to_real(unit_tol<T>()));
            CHECK(dq::log(e) == approx_dq(xi, chained_tol<T>()).record(w_le));
        }
    }

    // ---- screw parameters, MATH.md §3 ------------------------------------------------

    TEST_CASE_TEMPLATE("from_screw(to_screw(x)) = x, the same element", T, float, double) {
        real& w = worst_error<T>("from_screw(to_screw(x)) = x");
        Rng rng{601};
        for (int i = 0; i < kPoseRounds * kPoseKinds; ++i) {
            CAPTURE(i);
            const PoseCase<T> c = pose_case<T>(rng, i);
            CAPTURE(c.kind);
            const dq::ScrewParameters<T> sp = dq::to_screw(c.x);
            // For angles past pi, sin(angle/2) of the stored angle is only absolutely accurate and
            // multiplies the moment: errors are absolute in pi |m| there (conditioning, MATH.md
            // §3).
            const real s = c.x.real.w < T(0) ? pi * ref::norm(ref::of(sp.moment)) : 0;
            CHECK(dq::from_screw(sp) ==
                  approx_dq(c.x, single_op_tol<T>(), worst(magnitude(c.x), s)).record(w));
        }
    }

    TEST_CASE_TEMPLATE("to_screw(from_screw(s)) = s for angles in (0, 2 pi)", T, float, double) {
        real& w_angle = worst_error<T>("to_screw(from_screw(s)): angle");
        real& w_dist = worst_error<T>("to_screw(from_screw(s)): distance, direction");
        real& w_moment =
            worst_error<T>("to_screw(from_screw(s)): moment x min(1, theta, 2pi - theta)");
        Rng rng{602};
        const std::array<double, 8> angles = {
            1e-6, 1e-3, 0.5, 1, 3.141592653589793, kTwoPi - 1e-3, kTwoPi - 1e-6, 6};
        for (int i = 0; i < 2000; ++i) {
            CAPTURE(i);
            const double angle = i % 2 == 0 ? rng.uniform(1e-3, kTwoPi - 1e-3)
                                            : angles[static_cast<std::size_t>(i / 2) % 8];
            const Vec l = random_direction(rng);
            const dq::ScrewParameters<T> in = {static_cast<T>(angle), rng.uniform(T(-5), T(5)),
                                               ref::to<T>(l),
                                               ref::to<T>(ref::cross(random_vector(rng, 5), l))};
            CAPTURE(in.angle);
            const DQ<T> z = dq::from_screw(in);
            const dq::ScrewParameters<T> out = dq::to_screw(z);
            const real scale = worst(real(1), magnitude(z));
            const real th = to_real(in.angle);
            const real cond = std::min({real(1), th, 2 * pi - th});
            const real e_angle = std::fabs(to_real(out.angle) - th);
            const real e_dist =
                worst(std::fabs(to_real(out.distance) - to_real(in.distance)) / scale,
                      ref::norm(ref::of(out.direction) - ref::of(in.direction)));
            const real e_moment =
                ref::norm(ref::of(out.moment) - ref::of(in.moment)) * cond / scale;
            w_angle = worst(w_angle, e_angle);
            w_dist = worst(w_dist, e_dist);
            w_moment = worst(w_moment, e_moment);
            CHECK(e_angle <= to_real(angle_tol<T>()));
            CHECK(e_dist <= to_real(single_op_tol<T>()));
            CHECK(e_moment <= to_real(single_op_tol<T>()));
        }
    }

    // ---- conversions and algebra, MATH.md §1-§2 --------------------------------------

    TEST_CASE_TEMPLATE("from_matrix(to_matrix(x)) = x up to sign", T, float, double) {
        real& w = worst_error<T>("from_matrix(to_matrix(x)) = x");
        Rng rng{701};
        for (int i = 0; i < kPoseRounds * kPoseKinds; ++i) {
            CAPTURE(i);
            const PoseCase<T> c = pose_case<T>(rng, i);
            CAPTURE(c.kind);
            CHECK(dq::from_matrix(dq::to_matrix(c.x)) ==
                  approx_pose(c.x, chained_tol<T>()).record(w));
        }
    }

    TEST_CASE_TEMPLATE("transform_point and transform_vector agree with the 4x4 matrix", T, float,
                       double) {
        real& w_p = worst_error<T>("transform_point = M (p, 1)");
        real& w_v = worst_error<T>("transform_vector = M (v, 0)");
        real& w_ref = worst_error<T>("transform_point = R p + t (reference)");
        Rng rng{702};
        for (int i = 0; i < kPoseRounds * kPoseKinds; ++i) {
            CAPTURE(i);
            const PoseCase<T> c = pose_case<T>(rng, i);
            CAPTURE(c.kind);
            const std::array<T, 16> m = dq::to_matrix(c.x);
            CHECK(m[3] == T(0));  // last row (0 0 0 1)
            CHECK(m[7] == T(0));
            CHECK(m[11] == T(0));
            CHECK(m[15] == T(1));
            const Vec p = random_vector(rng, i % 5 == 0 ? 1e4 : 10);
            const dq::Vector3<T> pt = ref::to<T>(p);
            const Vec pr = ref::of(pt);
            const Mat M = mat(m);
            const Vec mp{M[0] * pr.x + M[4] * pr.y + M[8] * pr.z + M[12],
                         M[1] * pr.x + M[5] * pr.y + M[9] * pr.z + M[13],
                         M[2] * pr.x + M[6] * pr.y + M[10] * pr.z + M[14]};
            const Vec mv = mp - Vec{M[12], M[13], M[14]};
            const ref::Dq x = ref::of(c.x);
            const Vec want = ref::rotate(x.r, pr) + ref::translation(x);
            const real scale = worst(real(1), magnitude(c.x) + ref::norm(pr));
            const real e_p = ref::norm(ref::of(dq::transform_point(c.x, pt)) - mp) / scale;
            const real e_v = ref::norm(ref::of(dq::transform_vector(c.x, pt)) - mv) / scale;
            const real e_ref = ref::norm(ref::of(dq::transform_point(c.x, pt)) - want) / scale;
            w_p = worst(w_p, e_p);
            w_v = worst(w_v, e_v);
            w_ref = worst(w_ref, e_ref);
            CHECK(e_p <= to_real(single_op_tol<T>()));
            CHECK(e_v <= to_real(single_op_tol<T>()));
            CHECK(e_ref <= to_real(single_op_tol<T>()));
        }
    }

    TEST_CASE_TEMPLATE("transform_point of a product is the composition: (a b) p = a (b p)", T,
                       float, double) {
        real& w =
            worst_error<T>("transform_point(a b, p) = transform_point(a, transform_point(b, p))");
        Rng rng{703};
        for (int i = 0; i < kPoseRounds * kPoseKinds; ++i) {
            CAPTURE(i);
            const PoseCase<T> c = pose_case<T>(rng, i);
            CAPTURE(c.kind);
            const DQ<T> b = i % 2 == 0 ? random_pose<T>(rng) : pose_case<T>(rng, i / 2).x;
            const dq::Vector3<T> p = ref::to<T>(random_vector(rng, 10));
            const Vec got = ref::of(dq::transform_point(c.x * b, p));
            const Vec want = ref::of(dq::transform_point(c.x, dq::transform_point(b, p)));
            const real e = ref::norm(got - want) /
                           worst(real(1), magnitude(c.x) + magnitude(b) + ref::norm(ref::of(p)));
            w = worst(w, e);
            CHECK(e <= to_real(chained_tol<T>()));
        }
    }

    TEST_CASE_TEMPLATE("inverse(x) x = x inverse(x) = identity", T, float, double) {
        real& w = worst_error<T>("inverse(x) x = identity (unit x)");
        real& w_gen = worst_error<T>("inverse(z) z = identity (non-unit z)");
        Rng rng{704};
        const DQ<T> one = DQ<T>::identity();
        for (int i = 0; i < kPoseRounds * kPoseKinds; ++i) {
            CAPTURE(i);
            const PoseCase<T> c = pose_case<T>(rng, i);
            CAPTURE(c.kind);
            const real s = magnitude(c.x);
            CHECK(dq::inverse(c.x) * c.x == approx_dq(one, chained_tol<T>(), s).record(w));
            CHECK(c.x * dq::inverse(c.x) == approx_dq(one, chained_tol<T>(), s).record(w));
            CHECK(dq::inverse(c.x) == approx_dq(dq::conjugate(c.x), chained_tol<T>(), s).record(w));
            // A general (non-unit) z: |r| in [0.5, 2], d anything.
            const real k = static_cast<real>(rng.uniform(0.5, 2.0));
            const ref::Quat r = k * random_unit_quat(rng);
            const Vec dv = random_vector(rng, 5);
            const DQ<T> z = ref::to<T>(
                ref::Dq{r, {static_cast<real>(rng.uniform(-5.0, 5.0)), dv.x, dv.y, dv.z}});
            const real sz = 4 * std::sqrt(ref::norm(dv) * ref::norm(dv) + 25) / (k * k);
            CHECK(dq::inverse(z) * z == approx_dq(one, chained_tol<T>(), sz).record(w_gen));
            CHECK(z * dq::inverse(z) == approx_dq(one, chained_tol<T>(), sz).record(w_gen));
        }
    }

    TEST_CASE_TEMPLATE(
        "normalize gives a unit dual quaternion with the transform of r/|r| and t = vec(2 d r*)", T,
        float, double) {
        real& w = worst_error<T>("normalize(z) = (r/|r|, t = vec(2 d r*) / |r|^2) (reference)");
        real& w_unit = worst_error<T>("unit defect of normalize(z)");
        real& w_fix = worst_error<T>("normalize(x) = x for unit x");
        Rng rng{705};
        const std::array<double, 4> extreme = {1e-20, 1e-3, 1e3, 1e20};
        for (int i = 0; i < 2000; ++i) {
            CAPTURE(i);
            // z = k (r, d): r a random unit quaternion, d arbitrary (also along r).
            const double k = i % 4 == 0 ? extreme[static_cast<std::size_t>(i / 4) % 4]
                                        : std::pow(10.0, rng.uniform(-1.0, 1.0));
            CAPTURE(k);
            const real kr = static_cast<real>(k);
            const ref::Quat r = random_unit_quat(rng);
            const Vec dv = random_vector(rng, 10);
            const ref::Quat d{static_cast<real>(rng.uniform(-10.0, 10.0)), dv.x, dv.y, dv.z};
            const DQ<T> z = ref::to<T>(ref::Dq{kr * r, kr * d});
            // Reference from the rounded input: divide by |r| and read t = vec(2 d r*).
            const ref::Dq zr = ref::of(z);
            const real n =
                std::sqrt(zr.r.w * zr.r.w + zr.r.x * zr.r.x + zr.r.y * zr.r.y + zr.r.z * zr.r.z);
            const DQ<T> want = ref::to<T>(ref::Dq{(1 / n) * zr.r, (1 / n) * zr.d});
            const DQ<T> got = dq::normalize(z);
            const real ud = unit_defect(got);
            w_unit = worst(w_unit, ud);
            CHECK(ud <= to_real(unit_tol<T>()));
            CHECK(got == approx_pose(want, single_op_tol<T>()).record(w));
            // A unit input comes back as the same element.
            const PoseCase<T> c = pose_case<T>(rng, i);
            CAPTURE(c.kind);
            CHECK(dq::normalize(c.x) ==
                  approx_dq(c.x, single_op_tol<T>(), magnitude(c.x)).record(w_fix));
        }
    }

    // ---- compile-time claims ---------------------------------------------------------

    template <class T>
    constexpr bool is_plain_v =
        std::is_aggregate_v<T>&& std::is_trivially_copyable_v<T>&& std::is_standard_layout_v<T>;

    TEST_CASE_TEMPLATE("the types are standard-layout, trivially copyable aggregates", T, float,
                       double) {
        static_assert(is_plain_v<dq::Vector3<T>>);
        static_assert(is_plain_v<dq::Quaternion<T>>);
        static_assert(is_plain_v<dq::DualQuaternion<T>>);
        static_assert(is_plain_v<dq::DualNumber<T>>);
        static_assert(is_plain_v<dq::ScrewParameters<T>>);
        static_assert(sizeof(dq::DualQuaternion<T>) == 8 * sizeof(T), "storage: 8 scalars");
        // And they behave as aggregates: brace initialization in declaration order.
        const DQ<T> z{{T(1), T(2), T(3), T(4)}, {T(5), T(6), T(7), T(8)}};
        CHECK(z.real.w == T(1));
        CHECK(z.dual.z == T(8));
    }

    TEST_CASE(
        "scalar parameters are not deduced: sclerp(a, b, 0.5) compiles for DualQuaternion<float>") {
        using F = dq::DualQuaternionf;
        const F a = F::identity();
        const F b = dq::from_translation(dq::Vector3f{2, 0, 0});
        static_assert(std::is_same_v<decltype(dq::sclerp(a, b, 0.5)), F>);
        static_assert(std::is_same_v<decltype(dq::seplerp(a, b, 0.5)), F>);
        static_assert(std::is_same_v<decltype(dq::dlb(a, b, 0.5)), F>);
        static_assert(std::is_same_v<decltype(dq::kenlerp(a, b, 0.5, 1.0)), F>);
        static_assert(std::is_same_v<decltype(dq::pow(a, 0.5)), F>);
        static_assert(std::is_same_v<decltype(dq::pow(a, 2)), F>);
        static_assert(std::is_same_v<decltype(dq::slerp(a.real, b.real, 0.5)), dq::Quaternionf>);
        const F half = dq::from_translation(dq::Vector3f{1, 0, 0});
        CHECK(dq::sclerp(a, b, 0.5) == approx_pose(half, single_op_tol<float>()));
        CHECK(dq::kenlerp(a, b, 0.5, 2.0) == approx_pose(half, single_op_tol<float>()));
        CHECK(dq::pow(b, 0.5) == approx_dq(half, single_op_tol<float>()));
    }

}  // TEST_SUITE
