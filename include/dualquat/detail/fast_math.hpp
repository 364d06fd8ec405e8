#ifndef DUALQUAT_DETAIL_FAST_MATH_HPP
#define DUALQUAT_DETAIL_FAST_MATH_HPP

/// @file
/// @brief The two transcendental functions of the interpolation kernels — the first-quadrant
/// atan2 and sin/cos — as inline polynomials over any lane type (detail/simd.hpp). Internal.
///
/// Why not <cmath>: in ScLERP the chain dot products -> atan2 -> sincos -> products is the
/// critical path, and libm's atan2 spends most of its time on the quadrant, special-value and
/// huge-argument logic these kernels never need; and libm does not run in SIMD lanes. The
/// versions below are branch-free, written once for one value and for a pack of them, and
/// accurate to about one ulp (tests/test_fast_math.cpp checks them against long-double libm over
/// every reduced range).
///
/// Coefficients: Remez minimax of the result's relative error at 60 digits, rounded to the type
/// (tools/minimax.py prints them and the error of the rounded polynomial):
/// - atan on |y| <= tan(pi/8): 11 terms (double, 5.4e-18), 5 terms (float, 2.9e-9);
/// - sin, cos on |r| <= pi/4: 6 and 5 terms (double, 1.1e-17 and 9.3e-17), 3 and 3 (float).

#include <cmath>
#include <type_traits>

#include <dualquat/config.hpp>
#include <dualquat/detail/simd.hpp>

namespace dualquat::detail {
inline namespace DUALQUAT_ABI {

template <class T>
struct FastMath;

template <>
struct FastMath<double> {
    // atan2: sectors of width pi/4 at k pi/4, k = 0, 1, 2; their bounds tan(pi/8) = sqrt(2) - 1
    // and tan(3 pi/8) = sqrt(2) + 1; pi/4 in two parts (2 pi/4 is the exact double of each).
    static constexpr double tan_pi_8 = 0x1.a827999fcef32p-2;
    static constexpr double tan_3pi_8 = 0x1.3504f333f9de6p+1;
    static constexpr double pi_4 = 0x1.921fb54442d18p-1;
    static constexpr double pi_4_lo = 0x1.1a62633145c07p-55;
    // atan(y) = y + y u P(u), u = y^2 <= tan(pi/8)^2.
    static constexpr double atan_c[11] = {
        -0x1.555555555553dp-2, 0x1.99999999957cdp-3, -0x1.24924922aa4e3p-3, 0x1.c71c70e50e1c5p-4,
        -0x1.745cf8c36c251p-4, 0x1.3b11179472ccbp-4, -0x1.10eba8bfa70b5p-4, 0x1.df0e7fa7515ebp-5,
        -0x1.9ccf7ca3e88b9p-5, 0x1.37ce1a531a77dp-5, -0x1.255b333cd57b5p-6};
    // x = k pi/2 + r: Cody-Waite with pi/2 in three parts, the first two with 33 bits, so that
    // k * part is exact for |k| < 2^20; used for |x| <= reduction_limit (|k| < 2^17).
    static constexpr double reduction_limit = 1e5;
    static constexpr double two_over_pi = 0x1.45f306dc9c883p-1;
    static constexpr double pio2_1 = 0x1.921fb544p+0;
    static constexpr double pio2_2 = 0x1.0b4611a6p-34;
    static constexpr double pio2_3 = 0x1.3198a2e037073p-69;
    // sin(r) = r + r u S(u), cos(r) = 1 - u/2 + u^2 C(u), u = r^2 <= (pi/4)^2.
    static constexpr double sin_c[6] = {-0x1.5555555555548p-3,  0x1.111111110f7d0p-7,
                                        -0x1.a01a019bfdf04p-13, 0x1.71de3567d4933p-19,
                                        -0x1.ae5e5a9298627p-26, 0x1.5d8fd1fec6edap-33};
    static constexpr double cos_c[5] = {0x1.5555555552ddbp-5, -0x1.6c16c1672111fp-10,
                                        0x1.a019fa5ffbe38p-16, -0x1.27e00b90d35f4p-22,
                                        0x1.1bbe8e16795bfp-29};
};

template <>
struct FastMath<float> {
    static constexpr float tan_pi_8 = 0x1.a8279ap-2f;
    static constexpr float tan_3pi_8 = 0x1.3504f4p+1f;
    static constexpr float pi_4 = 0x1.921fb6p-1f;
    static constexpr float pi_4_lo = -0x1.777a5cp-26f;
    static constexpr float atan_c[5] = {-0x1.55554ap-2f, 0x1.999196p-3f, -0x1.23b522p-3f,
                                        0x1.b1ec30p-4f, -0x1.f1ed8cp-5f};
    // pi/2 in three parts of 15, 15 and 24 bits: k * part exact for |k| < 2^9.
    static constexpr float reduction_limit = 800.0f;
    static constexpr float two_over_pi = 0x1.45f306p-1f;
    static constexpr float pio2_1 = 0x1.921cp+0f;
    static constexpr float pio2_2 = 0x1.daap-15f;
    static constexpr float pio2_3 = 0x1.10b462p-30f;
    static constexpr float sin_c[3] = {-0x1.555546p-3f, 0x1.11073ap-7f, -0x1.9943e0p-13f};
    static constexpr float cos_c[3] = {0x1.55554ap-5f, -0x1.6c0c34p-10f, 0x1.99eb9cp-16f};
};

/// atan2(s, w) for s >= 0 and w >= 0, in [0, pi/2]. One division: the angle is reduced to its
/// sector k pi/4 (k = 0, 1, 2) by rotating (s, w) to (s, w), (s - w, s + w) or (-w, s) — the
/// ratio is all that counts, so no constants — decided by two comparisons and done as
/// arithmetic in their 0/1 flags (all exact but s - w and s + w), so that |y| <= tan(pi/8).
/// Sector 0 keeps y = s / w: tiny angles keep their relative accuracy. NaN in gives NaN out;
/// s = w = 0 gives NaN (std::atan2 gives 0).
template <class V>
[[nodiscard]] DUALQUAT_INLINE V atan2_first_quadrant(const V& s, const V& w) noexcept {
    using F = FastMath<simd::value_t<V>>;
    const V f1 = simd::flag<V>(s > F::tan_pi_8 * w);   // k >= 1
    const V f2 = simd::flag<V>(s > F::tan_3pi_8 * w);  // k == 2
    const V num = (s - f2 * s) - f1 * w;
    const V den = (w - f2 * w) + f1 * s;
    const V k = f1 + f2;
    const V y = num / den;
    const V u = y * y;
    const V u2 = u * u;
    const auto& a = F::atan_c;
    V p{};
    if constexpr (sizeof(a) / sizeof(a[0]) == 11) {
        p = (a[0] + a[1] * u) +
            u2 * ((a[2] + a[3] * u) +
                  u2 * ((a[4] + a[5] * u) +
                        u2 * ((a[6] + a[7] * u) + u2 * ((a[8] + a[9] * u) + u2 * a[10]))));
    } else {
        p = (a[0] + a[1] * u) + u2 * ((a[2] + a[3] * u) + u2 * a[4]);
    }
    return k * F::pi_4 + (y + (k * F::pi_4_lo + y * u * p));
}

template <class V>
struct SinCos {
    V sin, cos;
    simd::mask_t<V> outside;  // |x| beyond the reduction limit, or NaN: sin and cos meaningless
};

/// sin(x) and cos(x) for |x| <= FastMath<T>::reduction_limit (1e5 double, 800 float):
/// Cody-Waite reduction to |r| <= pi/4 and two short polynomials; the quadrant by bit operations.
/// Lanes beyond the limit, or NaN, are flagged in `outside` (their values are meaningless, not
/// undefined): sincos() below takes <cmath> there, the batch kernels the scalar function.
template <class V>
[[nodiscard]] DUALQUAT_INLINE SinCos<V> sincos_reduced(const V& x) noexcept {
#if defined(__clang__)
#pragma clang fp reassociate(off)  // -ffast-math: the three-part reduction must stay as written
#endif
    using F = FastMath<simd::value_t<V>>;
    typename simd::lane_traits<V>::bits q{};
    const V kf = simd::round_nearest(x * F::two_over_pi, q);
    V r = x - kf * F::pio2_1;
#if defined(__FAST_MATH__) && defined(__GNUC__) && !defined(__clang__)
    // GCC has no such pragma: under -ffast-math it folds the three parts of pi/2 into one (error
    // eps |x| / 2, 5e4 ulps at |x| = 1e5). opaque() keeps each partial result.
    simd::opaque(r);
    r = r - kf * F::pio2_2;
    simd::opaque(r);
    r = r - kf * F::pio2_3;
#else
    r = (r - kf * F::pio2_2) - kf * F::pio2_3;
#endif
    const V u = r * r;
    const auto& sc = F::sin_c;
    const auto& cc = F::cos_c;
    V ps{};
    V pc{};
    if constexpr (sizeof(sc) / sizeof(sc[0]) == 6) {
        const V u2 = u * u;
        ps = (sc[0] + sc[1] * u) + u2 * ((sc[2] + sc[3] * u) + u2 * (sc[4] + sc[5] * u));
        pc = (cc[0] + cc[1] * u) + u2 * ((cc[2] + cc[3] * u) + u2 * cc[4]);
    } else {
        ps = sc[0] + u * (sc[1] + u * sc[2]);
        pc = cc[0] + u * (cc[1] + u * cc[2]);
    }
    SinCos<V> out{r + r * u * ps, (simd::value_t<V>(1) - simd::value_t<V>(0.5) * u) + u * u * pc,
                  simd::mask_not(simd::abs(x) <= F::reduction_limit)};
    simd::apply_quadrant(q, out.sin, out.cos);
    return out;
}

/// sin(x) and cos(x): sincos_reduced; for one value, <cmath> beyond its limit or for NaN (and
/// `outside` false); for a pack, the lanes beyond it stay flagged for the caller.
template <class V>
[[nodiscard]] DUALQUAT_INLINE SinCos<V> sincos(const V& x) noexcept {
    SinCos<V> r = sincos_reduced(x);
    if constexpr (std::is_floating_point_v<V>) {
        if (r.outside) {
            r.sin = detail::math::sin(x);
            r.cos = detail::math::cos(x);
            r.outside = false;
        }
    }
    return r;
}

}  // namespace DUALQUAT_ABI
}  // namespace dualquat::detail

#endif  // DUALQUAT_DETAIL_FAST_MATH_HPP
