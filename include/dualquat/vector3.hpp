#ifndef DUALQUAT_VECTOR3_HPP
#define DUALQUAT_VECTOR3_HPP

/// @file
/// @brief `Vector3<T>`: a point, a direction or a translation, with the few operations the
/// library needs. Not a linear-algebra package: convert to yours at the boundary.

#include <cmath>

#include <dualquat/config.hpp>

namespace dualquat {

/// @brief Three components, public, in this order. A plain aggregate: `Vector3<double>{1, 2, 3}`.
template <class T>
struct Vector3 {
    T x;  ///< first component
    T y;  ///< second component
    T z;  ///< third component
};

using Vector3f = Vector3<float>;   ///< Vector3 in float
using Vector3d = Vector3<double>;  ///< Vector3 in double

inline namespace DUALQUAT_ABI {

/// Componentwise sum.
template <class T>
[[nodiscard]] DUALQUAT_INLINE constexpr Vector3<T> operator+(const Vector3<T>& a,
                                                             const Vector3<T>& b) noexcept {
    return {a.x + b.x, a.y + b.y, a.z + b.z};
}
/// Componentwise difference.
template <class T>
[[nodiscard]] DUALQUAT_INLINE constexpr Vector3<T> operator-(const Vector3<T>& a,
                                                             const Vector3<T>& b) noexcept {
    return {a.x - b.x, a.y - b.y, a.z - b.z};
}
/// Componentwise negation.
template <class T>
[[nodiscard]] DUALQUAT_INLINE constexpr Vector3<T> operator-(const Vector3<T>& a) noexcept {
    return {-a.x, -a.y, -a.z};
}
/// Componentwise product with a scalar.
template <class T>
[[nodiscard]] DUALQUAT_INLINE constexpr Vector3<T> operator*(const scalar_t<T>& s,
                                                             const Vector3<T>& a) noexcept {
    return {s * a.x, s * a.y, s * a.z};
}
/// Componentwise product with a scalar.
template <class T>
[[nodiscard]] DUALQUAT_INLINE constexpr Vector3<T> operator*(const Vector3<T>& a,
                                                             const scalar_t<T>& s) noexcept {
    return s * a;
}
/// Division by a scalar: IEEE semantics (s = 0 gives infinities or NaN, never a trap).
template <class T>
[[nodiscard]] DUALQUAT_INLINE constexpr Vector3<T> operator/(const Vector3<T>& a,
                                                             const scalar_t<T>& s) noexcept {
    return {a.x / s, a.y / s, a.z / s};
}

/// Exact comparison. For a tolerance, compare `norm(a - b)` yourself.
template <class T>
[[nodiscard]] constexpr bool operator==(const Vector3<T>& a, const Vector3<T>& b) noexcept {
    return detail::equal(a.x, b.x) && detail::equal(a.y, b.y) && detail::equal(a.z, b.z);
}
/// !(a == b).
template <class T>
[[nodiscard]] constexpr bool operator!=(const Vector3<T>& a, const Vector3<T>& b) noexcept {
    return !(a == b);
}

/// The dot product a . b.
template <class T>
[[nodiscard]] DUALQUAT_INLINE constexpr T dot(const Vector3<T>& a, const Vector3<T>& b) noexcept {
    return a.x * b.x + a.y * b.y + a.z * b.z;
}
/// The cross product a x b (right-handed).
template <class T>
[[nodiscard]] DUALQUAT_INLINE constexpr Vector3<T> cross(const Vector3<T>& a,
                                                         const Vector3<T>& b) noexcept {
    return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}
/// Euclidean length. Squares may underflow below ~1e-154 (double) / 1e-19 (float); the
/// functions that divide by a length use detail::unit_direction instead.
template <class T>
[[nodiscard]] T norm(const Vector3<T>& a) noexcept {
    return detail::math::sqrt(dot(a, a));
}

}  // namespace DUALQUAT_ABI

namespace detail {
inline namespace DUALQUAT_ABI {

/// a / |a| and |a| without underflow or overflow of the squares: scaled by the largest
/// component first. @pre a != 0 (checked by the callers, which have a convention for 0).
template <class T>
struct Direction {
    Vector3<T> unit;
    T length;
};
template <class T>
[[nodiscard]] Direction<T> unit_direction(const Vector3<T>& a) noexcept {
    const T m =
        detail::math::fmax(detail::math::fabs(a.x),
                           detail::math::fmax(detail::math::fabs(a.y), detail::math::fabs(a.z)));
    const Vector3<T> s = a / m;  // largest component is +-1: no under/overflow below
    const T n = norm(s);
    return {s / n, m * n};
}

}  // namespace DUALQUAT_ABI
}  // namespace detail

}  // namespace dualquat

#endif  // DUALQUAT_VECTOR3_HPP
