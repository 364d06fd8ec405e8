#ifndef DUALQUAT_DUAL_QUATERNION_HPP
#define DUALQUAT_DUAL_QUATERNION_HPP

/// @file
/// @brief `DualQuaternion<T>` and its algebra: products, the three conjugates, the dual-number
/// norm, normalization and the inverse.
///
/// Reference: docs/math.md §0 and §2. A unit dual quaternion (|r| = 1, r.d = 0) is a rigid transform;
/// zeta and -zeta are the same transform.

#include <cmath>
#include <limits>
#include <optional>

#include <dualquat/config.hpp>
#include <dualquat/detail/quaternion_registers.hpp>
#include <dualquat/detail/simd.hpp>
#include <dualquat/quaternion.hpp>

namespace dualquat {

/// @brief zeta = real + eps dual, eps^2 = 0. Storage: [r.w r.x r.y r.z d.w d.x d.y d.z].
///
/// As a transform x' = R x + t with real = r (the rotation) and dual = 1/2 t r.
/// `a * b` applies b first, like matrices.
template <class T>
struct DualQuaternion {
    Quaternion<T> real;  ///< r, the rotation
    Quaternion<T> dual;  ///< d = 1/2 t r, the translation t

    /// 1 + eps 0: no motion.
    [[nodiscard]] DUALQUAT_MEMBER static constexpr DualQuaternion identity() noexcept {
        return {Quaternion<T>::identity(), {T(0), T(0), T(0), T(0)}};
    }
};

using DualQuaternionf = DualQuaternion<float>;   ///< DualQuaternion in float
using DualQuaterniond = DualQuaternion<double>;  ///< DualQuaternion in double

/// @brief A dual number a + eps b (the type of the dual-quaternion norm).
template <class T>
struct DualNumber {
    T real;  ///< a
    T dual;  ///< b
};

using DualNumberf = DualNumber<float>;   ///< DualNumber in float
using DualNumberd = DualNumber<double>;  ///< DualNumber in double

namespace detail {
inline namespace DUALQUAT_ABI {

/// A dual quaternion as two quaternion shapes (quaternion.hpp: one pose in registers, or one
/// pose per SIMD lane).
template <class Q>
struct Pose {
    Q r, d;
};

/// The product r_a r_b + eps (r_a d_b + d_a r_b) of two poses in a shape (operator* in
/// registers).
template <class Q>
[[nodiscard]] DUALQUAT_INLINE constexpr Pose<Q> product(const Pose<Q>& a,
                                                        const Pose<Q>& b) noexcept {
    return {product(a.r, b.r), product(a.r, b.d) + product(a.d, b.r)};
}
/// Componentwise sum of poses in a shape (the splines' corner sums, trajectory.hpp).
template <class Q>
[[nodiscard]] DUALQUAT_INLINE constexpr Pose<Q> operator+(const Pose<Q>& a,
                                                          const Pose<Q>& b) noexcept {
    return {a.r + b.r, a.d + b.d};
}

}  // namespace DUALQUAT_ABI
}  // namespace detail

inline namespace DUALQUAT_ABI {

/// Exact comparison, componentwise.
template <class T>
[[nodiscard]] constexpr bool operator==(const DualNumber<T>& a, const DualNumber<T>& b) noexcept {
    return detail::equal(a.real, b.real) && detail::equal(a.dual, b.dual);
}
/// !(a == b).
template <class T>
[[nodiscard]] constexpr bool operator!=(const DualNumber<T>& a, const DualNumber<T>& b) noexcept {
    return !(a == b);
}

/// Componentwise sum.
template <class T>
[[nodiscard]] DUALQUAT_INLINE constexpr DualQuaternion<T> operator+(
    const DualQuaternion<T>& a, const DualQuaternion<T>& b) noexcept {
    return {a.real + b.real, a.dual + b.dual};
}
/// Componentwise difference.
template <class T>
[[nodiscard]] DUALQUAT_INLINE constexpr DualQuaternion<T> operator-(
    const DualQuaternion<T>& a, const DualQuaternion<T>& b) noexcept {
    return {a.real - b.real, a.dual - b.dual};
}
/// -zeta: the same transform, the other sign.
template <class T>
[[nodiscard]] DUALQUAT_INLINE constexpr DualQuaternion<T> operator-(
    const DualQuaternion<T>& a) noexcept {
    return {-a.real, -a.dual};
}
/// Componentwise product with a scalar.
template <class T>
[[nodiscard]] DUALQUAT_INLINE constexpr DualQuaternion<T> operator*(
    const scalar_t<T>& s, const DualQuaternion<T>& a) noexcept {
    return {s * a.real, s * a.dual};
}
/// Componentwise product with a scalar.
template <class T>
[[nodiscard]] DUALQUAT_INLINE constexpr DualQuaternion<T> operator*(const DualQuaternion<T>& a,
                                                                    const scalar_t<T>& s) noexcept {
    return s * a;
}

/// @brief Product @f$ \zeta_1\zeta_2 = r_1 r_2 + \varepsilon(r_1 d_2 + d_1 r_2) @f$: the transform
/// that applies zeta_2 first, then zeta_1. (The quaternion products: quaternion.hpp's formula,
/// run on the quaternions in registers at run time, detail/quaternion_registers.hpp.)
template <class T>
[[nodiscard]] DUALQUAT_INLINE constexpr DualQuaternion<T> operator*(
    const DualQuaternion<T>& a, const DualQuaternion<T>& b) noexcept {
#if DUALQUAT_SIMD
    if (!__builtin_is_constant_evaluated()) {
        using Q = detail::ScalarShape<T>;
        using P = detail::Pose<Q>;
        const P z = detail::product(P{detail::to_shape<Q>(a.real), detail::to_shape<Q>(a.dual)},
                                    P{detail::to_shape<Q>(b.real), detail::to_shape<Q>(b.dual)});
        return {detail::to_quaternion(z.r), detail::to_quaternion(z.d)};
    }
#endif
    return {a.real * b.real, a.real * b.dual + a.dual * b.real};
}

/// Exact, componentwise (zeta and -zeta compare unequal).
template <class T>
[[nodiscard]] constexpr bool operator==(const DualQuaternion<T>& a,
                                        const DualQuaternion<T>& b) noexcept {
    return a.real == b.real && a.dual == b.dual;
}
/// !(a == b).
template <class T>
[[nodiscard]] constexpr bool operator!=(const DualQuaternion<T>& a,
                                        const DualQuaternion<T>& b) noexcept {
    return !(a == b);
}

/// @brief Quaternion conjugate @f$ \zeta^* = r^* + \varepsilon d^* @f$ (the article's conjugate 1).
/// For a unit zeta this is the inverse transform. @f$ (\zeta_1\zeta_2)^* = \zeta_2^*\zeta_1^* @f$.
template <class T>
[[nodiscard]] DUALQUAT_INLINE constexpr DualQuaternion<T> quaternion_conjugate(
    const DualQuaternion<T>& a) noexcept {
    return {conjugate(a.real), conjugate(a.dual)};
}
/// Same as quaternion_conjugate(): the conjugate that inverts a unit dual quaternion.
template <class T>
[[nodiscard]] DUALQUAT_INLINE constexpr DualQuaternion<T> conjugate(
    const DualQuaternion<T>& a) noexcept {
    return quaternion_conjugate(a);
}
/// @brief Dual conjugate @f$ \bar\zeta = r - \varepsilon d @f$ (conjugate 2; rarely needed).
template <class T>
[[nodiscard]] constexpr DualQuaternion<T> dual_conjugate(const DualQuaternion<T>& a) noexcept {
    return {a.real, -a.dual};
}
/// @brief Combined conjugate @f$ \zeta^\dagger = r^* - \varepsilon d^* @f$ (conjugate 3): the one of
/// the point sandwich @f$ \zeta(1 + \varepsilon\vec x)\zeta^\dagger = 1 + \varepsilon(Rx + t) @f$.
/// (The article's footnote recommends conjugate 2 for points; that is wrong, see docs/errata.md E2.)
template <class T>
[[nodiscard]] constexpr DualQuaternion<T> combined_conjugate(const DualQuaternion<T>& a) noexcept {
    return {conjugate(a.real), -conjugate(a.dual)};
}

/// @brief The squared norm @f$ \zeta\zeta^* = |r|^2 + 2\varepsilon\,(r\cdot d) @f$, a dual scalar. (The article
/// calls this the magnitude; it is the squared norm, docs/errata.md E3.)
template <class T>
[[nodiscard]] constexpr DualNumber<T> squared_norm(const DualQuaternion<T>& a) noexcept {
    return {dot(a.real, a.real), T(2) * dot(a.real, a.dual)};
}

/// @brief The dual-number norm @f$ \|\zeta\| = |r| + \varepsilon\,\frac{r\cdot d}{|r|} @f$.
/// r = 0 gives a NaN dual part (the norm is not a dual number there).
template <class T>
[[nodiscard]] DualNumber<T> norm(const DualQuaternion<T>& a) noexcept {
    const T n = norm(a.real);
    return {n, dot(a.real, a.dual) / n};
}

/// @brief Is zeta a unit dual quaternion (a rigid transform) within `tolerance`?
/// @f[ \big||r|^2 - 1\big| \le tol,\qquad |r\cdot d| \le tol\cdot\max(1, |d|) @f]
/// The dual test scales with the translation (|d| = |t|/2), so |t| = 1e6 passes in double and
/// float. NaN or infinite input is never unit.
template <class T>
[[nodiscard]] bool is_unit(const DualQuaternion<T>& a,
                           scalar_t<T> tolerance = Tolerance<T>::unit()) noexcept {
    const T n2 = dot(a.real, a.real);
    const T d2 = dot(a.dual, a.dual);
    const T scale = d2 > T(1) ? detail::math::sqrt(d2) : T(1);
    return detail::math::fabs(n2 - T(1)) <= tolerance && detail::math::isfinite(n2) &&
           detail::math::isfinite(d2) &&
           detail::math::fabs(dot(a.real, a.dual)) <= tolerance * scale;
}

}  // namespace DUALQUAT_ABI

namespace detail {
inline namespace DUALQUAT_ABI {

template <class T>
[[nodiscard]] bool is_finite(const Quaternion<T>& q) noexcept {
    return detail::math::isfinite(q.w) && detail::math::isfinite(q.x) &&
           detail::math::isfinite(q.y) && detail::math::isfinite(q.z);
}

template <class T>
[[nodiscard]] constexpr DualQuaternion<T> nan_dual_quaternion() noexcept {
    const T nan = detail::math::quiet_nan<T>;
    return {{nan, nan, nan, nan}, {nan, nan, nan, nan}};
}

/// |r|^2 is safe to form and invert in this range (any lane type: a mask).
template <class V>
[[nodiscard]] DUALQUAT_INLINE auto squared_norm_in_safe_range(const V& n2) noexcept {
    using T = simd::value_t<V>;
    return simd::mask_and(n2 >= detail::math::min_normal<T> * T(16),
                          n2 <= detail::math::max_value<T> / T(16));
}

/// The result of normalize_kernel and the lanes it does not cover.
template <class Q>
struct Normalized {
    Q r, d;
    // |r|^2 outside the safe range (or NaN); in packs also |k| > 64 (normalize_kernel)
    simd::mask_t<shape_lanes_t<Q>> outside;
};

/// The projection of normalize(), docs/math.md §2: r / |r|, (d - r (r.d) / |r|^2) / |r|: one
/// square root and two divisions, independent of each other.
template <class Q>
[[nodiscard]] DUALQUAT_INLINE Normalized<Q> normalize_kernel(const Q& r, const Q& d_in) noexcept {
    using S = shape_scalar_t<Q>;
    using L = shape_lanes_t<Q>;
    using T = simd::value_t<L>;
    const S n2 = dot4(r, r);
    const S inv = from_lanes<Q>(simd::splat<L>(T(1))) / shape_sqrt(n2);
    const S k = dot4(r, d_in) / n2;  // the component of d along r, removed
    Q d = d_in - k * r;
    // Removing a large component (|k| >> |d - k r|: far inputs blended by DLB into a result near
    // the origin, data with a dual part mostly along r) leaves about eps |k| |r| of it. Below
    // |k| = 64 that is within is_unit()'s tolerance; above, a second pass takes it to
    // eps^2 |k| |r|. One pose makes it here; in packs those lanes are left to the scalar
    // function with the others outside (rare, and one test fewer for every pack).
    const auto large = simd::abs(to_lanes<Q>(k)) > T(64);
    const auto outside = simd::mask_not(squared_norm_in_safe_range(to_lanes<Q>(n2)));
    if constexpr (simd::lane_traits<L>::size > 1) {
        return {inv * r, inv * d, simd::mask_or(outside, large)};
    } else {
        if (large) {
            d = d - (dot4(r, d) / n2) * r;
        }
        return {inv * r, inv * d, outside};
    }
}

// The projection of normalize() for r != 0, when |r|^2 is outside the safe range (|r| below
// ~1e-154 or above ~1e154 in double): divide by the largest component of r first (the result
// does not depend on a positive scale factor). Out of line: it is never the hot path.
template <class T>
[[nodiscard]] DUALQUAT_NOINLINE DualQuaternion<T> normalize_rescaled(
    const DualQuaternion<T>& a) noexcept {
    const Quaternion<T>& r = a.real;
    const T m =
        detail::math::fmax(detail::math::fmax(detail::math::fabs(r.w), detail::math::fabs(r.x)),
                           detail::math::fmax(detail::math::fabs(r.y), detail::math::fabs(r.z)));
    // Division, not (1 / m) *: the reciprocal overflows for subnormal m.
    const DualQuaternion<T> z = {{r.w / m, r.x / m, r.y / m, r.z / m},
                                 {a.dual.w / m, a.dual.x / m, a.dual.y / m, a.dual.z / m}};
    const Normalized<Quaternion<T>> n = normalize_kernel(z.real, z.dual);
    return {n.r, n.d};
}

/// normalize() for r != 0, in the scalar shape.
template <class T>
[[nodiscard]] DUALQUAT_INLINE DualQuaternion<T> normalize_nonzero(
    const DualQuaternion<T>& a) noexcept {
    using Q = ScalarShape<T>;
    const Normalized<Q> n = normalize_kernel(to_shape<Q>(a.real), to_shape<Q>(a.dual));
    if (n.outside) {
        return normalize_rescaled(a);
    }
    return {to_quaternion(n.r), to_quaternion(n.d)};
}

}  // namespace DUALQUAT_ABI
}  // namespace detail

inline namespace DUALQUAT_ABI {

/// @brief Projects any zeta with r != 0 onto the unit dual quaternions (division by the
/// dual-number norm, docs/math.md §2):
/// @f[ \operatorname{normalize}(\zeta) = \frac{r}{|r|} + \varepsilon\Big(\frac{d}{|r|} - r\,\frac{r\cdot d}{|r|^3}\Big) @f]
/// Afterwards |r| = 1 and r.d = 0, and the transform is the one that dividing by |r| alone would
/// give (the part of d along r carries no transform). Unlike GLM's normalize, the result is
/// fit for pow, log and sclerp.
/// @pre r != 0 and finite. With checks off: r = 0 or a non-finite r gives all-NaN; a
/// non-finite dual part gives a non-finite result.
/// @note Renormalize after long chains of products: each product adds about one ulp of defect.
template <class T>
[[nodiscard]] DualQuaternion<T> normalize(const DualQuaternion<T>& a) {
    const Quaternion<T>& r = a.real;
    const bool usable = detail::squared_norm_in_safe_range(dot(r, r)) ||
                        (detail::is_finite(r) && !(r == Quaternion<T>{}));  // rare: rescaled
    DUALQUAT_ASSERT(usable,
                    "normalize(DualQuaternion): the real part is zero or not finite; "
                    "use try_normalize() for data that may be degenerate");
    if (!usable) {
        return detail::nan_dual_quaternion<T>();
    }
#if defined(__FAST_MATH__)
    // Under -ffast-math 1 / sqrt(1) is 0.99999994 in float (RSQRTSS and one Newton step), and a
    // pose renormalized every frame drifted by 3.4e-4 relative in 10^4 frames: a pose that is
    // unit to rounding already is returned as it is. (Without -ffast-math normalize() is a fixed
    // point anyway and this test would cost every call.)
    const Quaternion<T>& d = a.dual;
    const T e4 = T(4) * detail::math::epsilon<T>;
    const T d1 = detail::math::fabs(d.w) + detail::math::fabs(d.x) + detail::math::fabs(d.y) +
                 detail::math::fabs(d.z);
    if (detail::math::fabs(dot(r, r) - T(1)) <= e4 && detail::math::fabs(dot(r, d)) <= e4 * d1) {
        return a;
    }
#endif
    return detail::normalize_nonzero(a);
}

/// @brief normalize() for data that may be degenerate: std::nullopt when r = 0, any component
/// is NaN or infinite, or the result would not pass is_unit() (|d|^2 overflows), the normalized
/// dual quaternion otherwise.
template <class T>
[[nodiscard]] std::optional<DualQuaternion<T>> try_normalize(const DualQuaternion<T>& a) noexcept {
    if (!detail::is_finite(a.real) || !detail::is_finite(a.dual) || a.real == Quaternion<T>{}) {
        return std::nullopt;
    }
    const DualQuaternion<T> z = detail::normalize_nonzero(a);
    // Not representable as a unit dual quaternion (|d|^2 overflows, or the dual part along r is
    // beyond what the projection resolves): unusable by pow, log and the interpolators.
    if (!is_unit(z)) {
        return std::nullopt;
    }
    return z;
}

/// @brief The inverse of any zeta with r != 0:
/// @f[ \zeta^{-1} = r^{-1} - \varepsilon\, r^{-1} d\, r^{-1},\qquad r^{-1} = r^*/|r|^2 @f]
/// For a unit zeta this equals conjugate(zeta), which is cheaper and exact.
/// @pre r != 0 (with checks off: all-NaN).
template <class T>
[[nodiscard]] DualQuaternion<T> inverse(const DualQuaternion<T>& a) {
    const T n2 = dot(a.real, a.real);
    DUALQUAT_ASSERT(n2 > T(0), "inverse(DualQuaternion): the real part is zero (or NaN)");
    if (!(n2 > T(0))) {
        return detail::nan_dual_quaternion<T>();
    }
    const Quaternion<T> ri = (T(1) / n2) * conjugate(a.real);
    return {ri, -(ri * a.dual * ri)};
}

}  // namespace DUALQUAT_ABI

}  // namespace dualquat

#endif  // DUALQUAT_DUAL_QUATERNION_HPP
