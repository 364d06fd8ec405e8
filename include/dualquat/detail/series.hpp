#ifndef DUALQUAT_DETAIL_SERIES_HPP
#define DUALQUAT_DETAIL_SERIES_HPP

/// @file
/// @brief The removable singularities of exp, log and pow, and the series that replace them
/// near 0 (MATH.md §4 and §7). Internal.

#include <cmath>
#include <type_traits>

#include <dualquat/detail/fast_math.hpp>

namespace dualquat::detail {

/// Thresholds of MATH.md §7 (all verified there against a 50-digit computation). Below them the
/// truncated series is used; its first omitted term is at most
///  - small(): 2e-3 x^6 relative: 2e-21 (double), 2e-12 (float), for sinc, phi/sin(phi), S;
///  - cancelling(): 3e-3 x^8 relative for c and K (7e-17 / 3e-11); 0.02 x^6 for G, which only
///    multiplies w_d v = O(phi^2 |t|), so its effect stays below one ulp of |t|.
/// Above them the closed forms have no division by anything smaller than sin(threshold) and their
/// cancellation costs at most eps/threshold^2 relative on terms that are O(threshold^2) in size.
template <class T>
struct SeriesThreshold {
    static constexpr bool is_float = std::is_same_v<T, float>;
    [[nodiscard]] static constexpr T small() noexcept { return is_float ? T(3e-2) : T(1e-3); }
    [[nodiscard]] static constexpr T cancelling() noexcept { return is_float ? T(0.1) : T(0.02); }
};

/// sin(x)/x, given sin(x).
template <class T>
[[nodiscard]] DUALQUAT_INLINE T sinc(T x, T sin_x) noexcept {
    if (std::fabs(x) < SeriesThreshold<T>::small()) {
        const T x2 = x * x;
        return T(1) - x2 * T(1.0L / 6) + x2 * x2 * T(1.0L / 120);
    }
    return sin_x / x;
}

/// (cos x - sinc x) / x^2, the dual-part factor of exp (MATH.md 4.4), given cos(x) and sinc(x).
template <class T>
[[nodiscard]] DUALQUAT_INLINE T exp_dual_factor(T x, T cos_x, T sinc_x) noexcept {
    if (std::fabs(x) < SeriesThreshold<T>::cancelling()) {
        const T x2 = x * x;
        return T(-1.0L / 3) + x2 * (T(1.0L / 30) + x2 * (T(-1.0L / 840) + x2 * T(1.0L / 45360)));
    }
    return (cos_x - sinc_x) / (x * x);
}

/// Scalars of the power of a unit X with w >= 0 (MATH.md 4.2): with phi = atan2(s, w),
///   X^tau = (c, S v) + eps (tau S w_d, S v_d - g v),
///   c = cos(tau phi), S = sin(tau phi) / s, g = G w_d, G = (tau c s - sin(tau phi) w) / s^3.
template <class T>
struct PowerScalars {
    T c, S, g;
};

/// @param s |v| of X, @param w its scalar part (>= 0), @param wd the scalar of its dual part.
/// `WithDual = false` skips g (the quaternion slerp needs only c and S).
/// The critical path is s -> atan2 -> sincos -> S; 1/s is formed from s alone, in parallel.
template <bool WithDual, class T>
[[nodiscard]] DUALQUAT_INLINE PowerScalars<T> power_scalars(T s, T w, T wd, T tau) noexcept {
    const T phi = atan2_first_quadrant(s, w);
    const SinCos<T> sc = sincos(tau * phi);
    const T inv_s = T(1) / (s > T(0) ? s : T(1));  // only used where s > 0 (below)
    // The series are in phi^2 but their terms grow with tau^2 phi^2: x = max(1, |tau|) phi.
    const T abs_tau = std::fabs(tau);
    const T x = (abs_tau > T(1) ? abs_tau : T(1)) * phi;
    const T p2 = phi * phi;
    const T t2 = tau * tau;
    // Below `small` the series; above it phi > 0, hence s > 0, and sin(tau phi) / s is exact to
    // rounding (the series also covers s subnormal or 0, where the quotient loses digits).
    // Constants as products, not quotients: a division by 6 costs as much as the whole series.
    T S;
    if (x < SeriesThreshold<T>::small()) {
        const T a = t2 - T(1);
        S = tau *
            (T(1) - a * p2 * T(1.0L / 6) + a * (T(3) * t2 - T(7)) * (p2 * p2) * T(1.0L / 360));
    } else {
        S = sc.sin * inv_s;
    }
    T g = T(0);
    if constexpr (WithDual) {
        if (x < SeriesThreshold<T>::cancelling()) {
            const T b = t2 - T(4);
            const T G = tau * (t2 - T(1)) *
                        (T(-1.0L / 3) + b * p2 * T(1.0L / 30) -
                         b * (T(3) * t2 - T(20)) * (p2 * p2) * T(1.0L / 2520));
            g = G * wd;
        } else {
            // G w_d = ((tau c s - sn w) / s) (w_d / s) / s: never forms s^3, which would
            // underflow for tiny s (large |tau|) while the product is representable.
            g = (tau * sc.cos * s - sc.sin * w) * inv_s * (wd * inv_s) * inv_s;
        }
    } else {
        static_cast<void>(wd);
    }
    return {sc.cos, S, g};
}

}  // namespace dualquat::detail

#endif  // DUALQUAT_DETAIL_SERIES_HPP
