#ifndef DUALQUAT_DUAL_QUATERNION_HPP
#define DUALQUAT_DUAL_QUATERNION_HPP

/// @file
/// @brief `DualQuaternion<T>` and its algebra: products, the three conjugates, the dual-number
/// norm, normalization and the inverse.
///
/// Reference: MATH.md §0 and §2. A unit dual quaternion (|r| = 1, r.d = 0) is a rigid transform;
/// zeta and -zeta are the same transform.

#include <cmath>
#include <limits>
#include <optional>

#include <dualquat/config.hpp>
#include <dualquat/detail/fast_math.hpp>
#include <dualquat/detail/quat_simd.hpp>
#include <dualquat/quaternion.hpp>

namespace dualquat {

/// @brief zeta = real + eps dual, eps^2 = 0. Storage: [r.w r.x r.y r.z d.w d.x d.y d.z].
///
/// As a transform x' = R x + t with real = r (the rotation) and dual = 1/2 t r.
/// `a * b` applies b first, like matrices.
template <class T>
struct DualQuaternion {
    Quaternion<T> real, dual;

    [[nodiscard]] static constexpr DualQuaternion identity() noexcept {
        return {Quaternion<T>::identity(), {T(0), T(0), T(0), T(0)}};
    }
};

using DualQuaternionf = DualQuaternion<float>;
using DualQuaterniond = DualQuaternion<double>;

/// @brief A dual number a + eps b (the type of the dual-quaternion norm).
template <class T>
struct DualNumber {
    T real, dual;
};

using DualNumberf = DualNumber<float>;
using DualNumberd = DualNumber<double>;

template <class T>
[[nodiscard]] constexpr bool operator==(const DualNumber<T>& a, const DualNumber<T>& b) noexcept {
    return a.real == b.real && a.dual == b.dual;
}
template <class T>
[[nodiscard]] constexpr bool operator!=(const DualNumber<T>& a, const DualNumber<T>& b) noexcept {
    return !(a == b);
}

template <class T>
[[nodiscard]] constexpr DualQuaternion<T> operator+(const DualQuaternion<T>& a,
                                                    const DualQuaternion<T>& b) noexcept {
    return {a.real + b.real, a.dual + b.dual};
}
template <class T>
[[nodiscard]] constexpr DualQuaternion<T> operator-(const DualQuaternion<T>& a,
                                                    const DualQuaternion<T>& b) noexcept {
    return {a.real - b.real, a.dual - b.dual};
}
/// -zeta: the same transform, the other sign.
template <class T>
[[nodiscard]] constexpr DualQuaternion<T> operator-(const DualQuaternion<T>& a) noexcept {
    return {-a.real, -a.dual};
}
template <class T>
[[nodiscard]] constexpr DualQuaternion<T> operator*(scalar_t<T> s,
                                                    const DualQuaternion<T>& a) noexcept {
    return {s * a.real, s * a.dual};
}
template <class T>
[[nodiscard]] constexpr DualQuaternion<T> operator*(const DualQuaternion<T>& a,
                                                    scalar_t<T> s) noexcept {
    return s * a;
}

/// @brief Product @f$ \zeta_1\zeta_2 = r_1 r_2 + \varepsilon(r_1 d_2 + d_1 r_2) @f$: the transform
/// that applies zeta_2 first, then zeta_1.
template <class T>
[[nodiscard]] constexpr DualQuaternion<T> operator*(const DualQuaternion<T>& a,
                                                    const DualQuaternion<T>& b) noexcept {
#if DUALQUAT_QUAT_SIMD
    // In registers at run time (float: 73 instructions against 161 in lanes of one; still
    // constexpr: the builtin exists wherever the SIMD form is compiled).
    if (!__builtin_is_constant_evaluated()) {
        namespace qs = detail::qs;
        const qs::Quat<T> ar = qs::load(a.real);
        const qs::Quat<T> br = qs::load(b.real);
        return {qs::store(qs::product(ar, br)),
                qs::store(qs::product(ar, qs::load(b.dual)) + qs::product(qs::load(a.dual), br))};
    }
#endif
    return {a.real * b.real, a.real * b.dual + a.dual * b.real};
}

/// Exact, componentwise (zeta and -zeta compare unequal). Compare poses with a tolerance and up
/// to sign yourself; see the tests' approx_pose for one way.
template <class T>
[[nodiscard]] constexpr bool operator==(const DualQuaternion<T>& a,
                                        const DualQuaternion<T>& b) noexcept {
    return a.real == b.real && a.dual == b.dual;
}
template <class T>
[[nodiscard]] constexpr bool operator!=(const DualQuaternion<T>& a,
                                        const DualQuaternion<T>& b) noexcept {
    return !(a == b);
}

/// @brief Quaternion conjugate @f$ \zeta^* = r^* + \varepsilon d^* @f$ (the article's conjugate 1).
/// For a unit zeta this is the inverse transform. @f$ (\zeta_1\zeta_2)^* = \zeta_2^*\zeta_1^* @f$.
template <class T>
[[nodiscard]] constexpr DualQuaternion<T> quaternion_conjugate(
    const DualQuaternion<T>& a) noexcept {
    return {conjugate(a.real), conjugate(a.dual)};
}
/// Same as quaternion_conjugate(): the conjugate that inverts a unit dual quaternion.
template <class T>
[[nodiscard]] constexpr DualQuaternion<T> conjugate(const DualQuaternion<T>& a) noexcept {
    return quaternion_conjugate(a);
}
/// @brief Dual conjugate @f$ \bar\zeta = r - \varepsilon d @f$ (conjugate 2; rarely needed).
template <class T>
[[nodiscard]] constexpr DualQuaternion<T> dual_conjugate(const DualQuaternion<T>& a) noexcept {
    return {a.real, -a.dual};
}
/// @brief Combined conjugate @f$ \zeta^\dagger = r^* - \varepsilon d^* @f$ (conjugate 3): the one of
/// the point sandwich @f$ \zeta(1 + \varepsilon\vec x)\zeta^\dagger = 1 + \varepsilon(Rx + t) @f$.
/// (The article's footnote recommends conjugate 2 for points; that is wrong, see ERRATA E2.)
template <class T>
[[nodiscard]] constexpr DualQuaternion<T> combined_conjugate(const DualQuaternion<T>& a) noexcept {
    return {conjugate(a.real), -conjugate(a.dual)};
}

/// @brief @f$ \zeta\zeta^* = |r|^2 + 2\varepsilon\,(r\cdot d) @f$, a dual scalar. (The article
/// calls this the magnitude; it is the squared norm, ERRATA E3.)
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
    const T scale = d2 > T(1) ? std::sqrt(d2) : T(1);
    return std::fabs(n2 - T(1)) <= tolerance && std::isfinite(n2) && std::isfinite(d2) &&
           std::fabs(dot(a.real, a.dual)) <= tolerance * scale;
}

namespace detail {

template <class T>
[[nodiscard]] bool is_finite(const Quaternion<T>& q) noexcept {
    return std::isfinite(q.w) && std::isfinite(q.x) && std::isfinite(q.y) && std::isfinite(q.z);
}

template <class T>
[[nodiscard]] constexpr DualQuaternion<T> nan_dual_quaternion() noexcept {
    const T nan = std::numeric_limits<T>::quiet_NaN();
    return {{nan, nan, nan, nan}, {nan, nan, nan, nan}};
}

// |r|^2 is safe to form and invert in this range.
template <class T>
[[nodiscard]] constexpr bool squared_norm_in_safe_range(T n2) noexcept {
    return n2 >= std::numeric_limits<T>::min() * T(16) &&
           n2 <= std::numeric_limits<T>::max() / T(16);
}

// The projection of normalize() for r != 0, when |r|^2 is outside the safe range (|r| below
// ~1e-154 or above ~1e154 in double): divide by the largest component of r first (the result
// does not depend on a positive scale factor). Out of line: it is never the hot path.
template <class T>
[[nodiscard]] DUALQUAT_NOINLINE DualQuaternion<T> normalize_rescaled(
    const DualQuaternion<T>& a) noexcept {
    const Quaternion<T>& r = a.real;
    const T m = std::fmax(std::fmax(std::fabs(r.w), std::fabs(r.x)),
                          std::fmax(std::fabs(r.y), std::fabs(r.z)));
    // Division, not (1 / m) *: the reciprocal overflows for subnormal m.
    const DualQuaternion<T> z = {{r.w / m, r.x / m, r.y / m, r.z / m},
                                 {a.dual.w / m, a.dual.x / m, a.dual.y / m, a.dual.z / m}};
    const T n2 = dot(z.real, z.real);
    const T inv = T(1) / std::sqrt(n2);
    const T k = dot(z.real, z.dual) * (inv * inv);
    const Quaternion<T> d = z.dual - k * z.real;
    return {inv * z.real, inv * (d - (dot(z.real, d) * (inv * inv)) * z.real)};
}

// The projection of normalize() for r != 0: r / |r|, (d - r (r.d) / |r|^2) / |r|: one
// square root and two divisions, independent of each other (one division and two products
// measured 6 % slower in double: a longer chain).
template <class T>
[[nodiscard]] DUALQUAT_INLINE DualQuaternion<T> normalize_nonzero(qs::Quat<T> r,
                                                                  qs::Quat<T> d) noexcept {
    const qs::Scalar<T> n2 = qs::dot(r, r);
    if (!squared_norm_in_safe_range(qs::value(n2))) {
        return normalize_rescaled(DualQuaternion<T>{qs::store(r), qs::store(d)});
    }
    const qs::Scalar<T> inv = qs::splat(T(1)) / qs::sqrt(n2);
    const qs::Scalar<T> k = qs::dot(r, d) / n2;  // the component of d along r, removed
    d = d - k * r;
    // Removing a large component (|k| >> |d - k r|: far inputs blended by DLB into a result near
    // the origin, data with a dual part mostly along r) leaves about eps |k| |r| of it. Below
    // |k| = 64 that is within is_unit()'s tolerance; above, a second pass takes it to
    // eps^2 |k| |r|. (A branch, taken for such data only: the pass costs 50 % of a DLB.)
    if (std::fabs(qs::value(k)) > T(64)) {
        d = d - (qs::dot(r, d) / n2) * r;
    }
    return {qs::store(inv * r), qs::store(inv * d)};
}
template <class T>
[[nodiscard]] DUALQUAT_INLINE DualQuaternion<T> normalize_nonzero(
    const DualQuaternion<T>& a) noexcept {
    return normalize_nonzero(qs::load(a.real), qs::load(a.dual));
}

}  // namespace detail

/// @brief Projects any zeta with r != 0 onto the unit dual quaternions (division by the
/// dual-number norm, MATH.md §2):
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
    const T e4 = T(4) * std::numeric_limits<T>::epsilon();
    const T d1 = std::fabs(d.w) + std::fabs(d.x) + std::fabs(d.y) + std::fabs(d.z);
    if (std::fabs(dot(r, r) - T(1)) <= e4 && std::fabs(dot(r, d)) <= e4 * d1) {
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

}  // namespace dualquat

#endif  // DUALQUAT_DUAL_QUATERNION_HPP
