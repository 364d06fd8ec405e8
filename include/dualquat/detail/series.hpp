#ifndef DUALQUAT_DETAIL_SERIES_HPP
#define DUALQUAT_DETAIL_SERIES_HPP

/// @file
/// @brief The removable singularities of exp, log and pow, and the series that replace them
/// near 0 (docs/math.md §4 and §7), over any lane type (detail/simd.hpp). Internal.

#include <cmath>
#include <cstddef>
#include <type_traits>

#include <dualquat/config.hpp>
#include <dualquat/detail/fast_math.hpp>
#include <dualquat/detail/simd.hpp>

namespace dualquat::detail {
inline namespace DUALQUAT_ABI {

/// Thresholds of docs/math.md §7 (verified there against a 50-digit computation). Below them the
/// truncated series is used; its first omitted term is at most
///  - small(): 2e-3 x^6 relative: 2e-21 (double), 2e-12 (float), for sinc, phi/sin(phi), S;
///  - cancelling(): 3e-3 x^8 relative for c and K (7e-17 / 3e-11); 0.02 x^6 for G, which only
///    multiplies w_d v = O(phi^2 |t|), so its effect stays below one ulp of |t|.
/// Above them the closed forms have no division by anything smaller than sin(threshold), and
/// their cancellation costs at most eps/threshold^2 relative on terms of size O(threshold^2).
template <class T>
struct SeriesThreshold {
    static constexpr bool is_float = std::is_same_v<T, float>;
    [[nodiscard]] DUALQUAT_MEMBER static constexpr T small() noexcept {
        return is_float ? T(3e-2) : T(1e-3);
    }
    [[nodiscard]] DUALQUAT_MEMBER static constexpr T cancelling() noexcept {
        return is_float ? T(0.1) : T(0.02);
    }
};

/// sin(x)/x, given sin(x).
template <class T>
[[nodiscard]] DUALQUAT_INLINE T sinc(T x, T sin_x) noexcept {
    if (detail::math::fabs(x) < SeriesThreshold<T>::small()) {
        const T x2 = x * x;
        return T(1) - x2 * T(1.0L / 6) + x2 * x2 * T(1.0L / 120);
    }
    return sin_x / x;
}

/// (cos x - sinc x) / x^2, the dual-part factor of exp (docs/math.md 4.4), given cos x, sinc x.
template <class T>
[[nodiscard]] DUALQUAT_INLINE T exp_dual_factor(T x, T cos_x, T sinc_x) noexcept {
    if (detail::math::fabs(x) < SeriesThreshold<T>::cancelling()) {
        const T x2 = x * x;
        return T(-1.0L / 3) + x2 * (T(1.0L / 30) + x2 * (T(-1.0L / 840) + x2 * T(1.0L / 45360)));
    }
    return (cos_x - sinc_x) / (x * x);
}

/// Scalars of the power of a unit X with w >= 0 (docs/math.md 4.2): with phi = atan2(s, w),
///   X^tau = (c, S v) + eps (tau S w_d, S v_d - g v),
///   c = cos(tau phi), S = sin(tau phi) / s, g = G w_d, G = (tau c s - sin(tau phi) w) / s^3.
/// `outside`: lanes whose tau phi is beyond the reduction range of sincos_reduced (or NaN); the
/// scalar function takes <cmath> there, the batch kernels the scalar function.
template <class V>
struct PowerScalars {
    V c, S, g;
    simd::mask_t<V> outside;
    V phi, sin_tp;  // phi and sin(tau phi), for KenLERP's bulge (bulge_scalars below)
};

/// @param s |v| of X, @param w its scalar part (>= 0), @param wd the scalar of its dual part.
/// `WithDual = false` skips g (the quaternion slerp needs only c and S).
/// Both sides of each threshold are formed and selected; the series only where a lane needs them
/// (for one value: a branch).
template <bool WithDual, class V>
[[nodiscard]] DUALQUAT_INLINE PowerScalars<V> power_scalars(const V& s, const V& w, const V& wd,
                                                            const V& tau) noexcept {
    using T = simd::value_t<V>;
    using simd::select;
    const V phi = atan2_first_quadrant(s, w);
    const V tp = tau * phi;
    const SinCos<V> sc = sincos(tp);
    const V one = simd::splat<V>(T(1));
    const V inv_s = T(1) / select(s > T(0), s, one);  // only used where s > 0 (below)
    // The series are in phi^2 but their terms grow with tau^2 phi^2: x = max(1, |tau|) phi.
    const V abs_tau = simd::abs(tau);
    const V x = select(abs_tau > T(1), abs_tau, one) * phi;
    // The result built in place (its members updated below): copies of packs held in memory
    // would be calls to memcpy.
    PowerScalars<V> r{sc.cos, sc.sin * inv_s, simd::splat<V>(T(0)), sc.outside, phi, sc.sin};
    if constexpr (WithDual) {
        // G w_d = ((tau c s - sn w) / s) (w_d / s) / s: never forms s^3, which would underflow
        // for tiny s (large |tau|) while the product is representable.
        r.g = (tau * sc.cos * s - sc.sin * w) * inv_s * (wd * inv_s) * inv_s;
    }
    constexpr T threshold =
        WithDual ? SeriesThreshold<T>::cancelling() : SeriesThreshold<T>::small();
    if (simd::any(x < threshold)) {
        // Below `small` the series; above it phi > 0, hence s > 0, and sin(tau phi) / s is exact
        // to rounding (the series also covers s subnormal or 0). In tp = tau phi and phi, not in
        // tau^2 and phi^2: (tau^2 - 1) phi^2 = tp^2 - phi^2 stays below x^2 for any tau, where
        // tau^4 overflows (float tau > 2e9) and meets phi = 0 (a pure translation) as inf * 0.
        const V p2 = phi * phi;
        const V tp2 = tp * tp;
        const V a = tp2 - p2;  // (tau^2 - 1) phi^2
        const V S_series =
            tau * (T(1) - a * T(1.0L / 6) + a * (T(3) * tp2 - T(7) * p2) * T(1.0L / 360));
        r.S = select(x < SeriesThreshold<T>::small(), S_series, r.S);
        if constexpr (WithDual) {
            // G = tau (tau^2 - 1) (-1/3 + b phi^2 / 30 - b (3 tau^2 - 20) phi^4 / 2520),
            // b = tau^2 - 4; g = G w_d, exactly 0 where w_d is (a pure translation: w_d = 0 and
            // tau (tau^2 - 1) may overflow).
            const V b = tp2 - T(4) * p2;  // (tau^2 - 4) phi^2
            const V G =
                tau * (tau * tau - T(1)) *
                (T(-1.0L / 3) + b * T(1.0L / 30) - b * (T(3) * tp2 - T(20) * p2) * T(1.0L / 2520));
            const V g_series = select(simd::abs(wd) <= T(0), simd::splat<V>(T(0)), G * wd);
            r.g = select(x < SeriesThreshold<T>::cancelling(), g_series, r.g);
        }
    }
    return r;
}

/// alpha and gamma of bulge_scalars() below.
template <class V>
struct BulgeScalars {
    V alpha, gamma;
};

/// (-1)^k / (2k + 1)!, k = 1 ... terms: the coefficients of bulge_scalars()' F[u, v] (rounded
/// once, from long double).
template <class T>
struct DividedSincSeries {
    static constexpr std::size_t terms = std::is_same_v<T, float> ? 8 : 13;
    T c[terms]{};
    constexpr DividedSincSeries() noexcept {
        long double ck = -1.0L / 6;
        for (std::size_t k = 1; k <= terms; ++k) {
            c[k - 1] = static_cast<T>(ck);
            ck = -ck / static_cast<long double>((2 * k + 2) * (2 * k + 3));
        }
    }
};

/// The bulge of KenLERP, t_ScLERP(tau) - t_SEP(tau) = alpha Q_perp + gamma L x Q (docs/math.md
/// 5.4), for the relative rotation of half angle phi (in [0, pi/2], s = sin(phi)) about the world
/// axis L, Q = t_B - t_A, Q_perp its part perpendicular to L:
///   alpha = 1/2 (sin(n phi) / s - n), n = 2 tau - 1,     gamma = sin(tau phi) sin(m) / s,
///   m = (tau - 1) phi.
/// Both vanish at tau = 0 and tau = 1 for every phi, and like phi^2 and phi as phi -> 0: formed
/// as written they cancel (alpha fully: sin(n phi) / s is n to first order), so
///  - gamma = sin(tau phi) (tau - 1) (phi / s) sinc(m): products only, with m's own sine;
///  - alpha, for |n phi| <= 3: with sinc(x) = F(x^2), alpha = 1/2 (n phi / s) (sinc(n phi) -
///    sinc(phi)) = 2 (n phi)(tau phi)(tau - 1)(phi / s) F[u, v], u = (n phi)^2, v = phi^2
///    (n^2 - 1 = 4 tau (tau - 1) exactly), and the divided difference
///    F[u, v] = sum_{k >= 1} (-1)^k h_{k-1}(u, v) / (2k + 1)!, h_j(u, v) = sum_i u^i v^(j-i),
///    alternating with terms below 1/6 and |F| >= 0.09 for u <= 9, v <= (pi/2)^2: 13 terms
///    (double) or 8 (float) leave under eps / 10 (tools/check_math.py);
///  - alpha, for |n phi| > 3: as written, sin(n phi) = sin(tau phi) cos m + cos(tau phi) sin m
///    (|sin(n phi) / s| <= phi / (3 s) |n| <= 0.53 |n|: the subtraction loses at most 2 bits).
/// @param sin_tp sin(tau phi), from power_scalars
/// @param cos_tp cos(tau phi), from power_scalars
template <class V>
[[nodiscard]] DUALQUAT_INLINE BulgeScalars<V> bulge_scalars(const V& phi, const V& s, const V& tau,
                                                            const V& sin_tp,
                                                            const V& cos_tp) noexcept {
    using T = simd::value_t<V>;
    using simd::select;
    const V one = simd::splat<V>(T(1));
    const V zero = simd::splat<V>(T(0));
    const V tm1 = tau - T(1);
    const V m = tm1 * phi;
    SinCos<V> sm = sincos(m);
    if constexpr (!std::is_floating_point_v<V>) {
        // |m| beyond the reduction range: |tau| is large, m is tau phi less one phi, and the
        // difference formula has nothing to cancel (lanes beyond it in tau phi are the scalar
        // function's already).
        const V c2 = T(1) - s * s;
        const V cos_phi = simd::sqrt(select(c2 > T(0), c2, zero));
        sm.sin = select(sm.outside, sin_tp * cos_phi - cos_tp * s, sm.sin);
        sm.cos = select(sm.outside, cos_tp * cos_phi + sin_tp * s, sm.cos);
    }
    const V phi_over_s = select(s > T(0), phi / select(s > T(0), s, one), one);
    const V sinc_m = select(simd::abs(m) > T(0), sm.sin / select(simd::abs(m) > T(0), m, one), one);
    const V gamma = sin_tp * (tm1 * phi_over_s * sinc_m);
    const V np = (tau + tm1) * phi;  // n phi
    // Direct: 1/2 (sin(n phi) / s - n), where s > 0 (|n phi| > 3 needs phi > 0).
    const V sin_np = sin_tp * sm.cos + cos_tp * sm.sin;
    V alpha = T(0.5) * (sin_np / select(s > T(0), s, one) - (tau + tm1));
    const auto near = simd::abs(np) <= T(3);
    if (simd::any(near)) {
        constexpr DividedSincSeries<T> series{};
        const V u = np * np;
        const V v = phi * phi;
        // F[u, v] = sum_k c_k h_{k-1}, h_j = u h_{j-1} + v^j, from the largest term.
        V h = one;   // h_0
        V vj = one;  // v^0
        V f = zero;
        for (std::size_t k = 0; k < series.terms; ++k) {
            f = f + series.c[k] * h;
            vj = vj * v;
            h = u * h + vj;
        }
        const V alpha_series = T(2) * (np * (tau * phi)) * (tm1 * phi_over_s) * f;
        alpha = select(near, alpha_series, alpha);
    }
    return {alpha, gamma};
}

}  // namespace DUALQUAT_ABI
}  // namespace dualquat::detail

#endif  // DUALQUAT_DETAIL_SERIES_HPP
