#ifndef DUALQUAT_QUATERNION_HPP
#define DUALQUAT_QUATERNION_HPP

/// @file
/// @brief `Quaternion<T>`: Hamilton quaternions, w first. A unit quaternion is a rotation.

#include <cmath>
#include <limits>

#include <dualquat/config.hpp>
#include <dualquat/vector3.hpp>

namespace dualquat {

/// @brief q = w + x i + y j + z k, Hamilton convention (i^2 = j^2 = k^2 = ijk = -1, ij = k).
///
/// Stored w first, in declaration order: `Quaternion<double>{w, x, y, z}`. (GLM and Eigen store
/// w last; the adapters convert by field name.) q and -q are the same rotation.
template <class T>
struct Quaternion {
    T w, x, y, z;

    [[nodiscard]] static constexpr Quaternion identity() noexcept {
        return {T(1), T(0), T(0), T(0)};
    }
};

using Quaternionf = Quaternion<float>;
using Quaterniond = Quaternion<double>;

/// The vector part (x, y, z).
template <class T>
[[nodiscard]] constexpr Vector3<T> vector_part(const Quaternion<T>& q) noexcept {
    return {q.x, q.y, q.z};
}

template <class T>
[[nodiscard]] constexpr Quaternion<T> operator+(const Quaternion<T>& a,
                                                const Quaternion<T>& b) noexcept {
    return {a.w + b.w, a.x + b.x, a.y + b.y, a.z + b.z};
}
template <class T>
[[nodiscard]] constexpr Quaternion<T> operator-(const Quaternion<T>& a,
                                                const Quaternion<T>& b) noexcept {
    return {a.w - b.w, a.x - b.x, a.y - b.y, a.z - b.z};
}
template <class T>
[[nodiscard]] constexpr Quaternion<T> operator-(const Quaternion<T>& a) noexcept {
    return {-a.w, -a.x, -a.y, -a.z};
}
template <class T>
[[nodiscard]] constexpr Quaternion<T> operator*(scalar_t<T> s, const Quaternion<T>& a) noexcept {
    return {s * a.w, s * a.x, s * a.y, s * a.z};
}
template <class T>
[[nodiscard]] constexpr Quaternion<T> operator*(const Quaternion<T>& a, scalar_t<T> s) noexcept {
    return s * a;
}

/// @brief Hamilton product
/// @f[ q_1 q_2 = (w_1 w_2 - \vec v_1\cdot\vec v_2,\; w_1\vec v_2 + w_2\vec v_1 + \vec v_1\times\vec v_2) @f]
/// As rotations, `a * b` applies b first.
template <class T>
[[nodiscard]] constexpr Quaternion<T> operator*(const Quaternion<T>& a,
                                                const Quaternion<T>& b) noexcept {
    return {a.w * b.w - a.x * b.x - a.y * b.y - a.z * b.z,
            a.w * b.x + a.x * b.w + a.y * b.z - a.z * b.y,
            a.w * b.y - a.x * b.z + a.y * b.w + a.z * b.x,
            a.w * b.z + a.x * b.y - a.y * b.x + a.z * b.w};
}

/// Exact comparison (q and -q compare unequal: they are different quaternions).
template <class T>
[[nodiscard]] constexpr bool operator==(const Quaternion<T>& a, const Quaternion<T>& b) noexcept {
    return a.w == b.w && a.x == b.x && a.y == b.y && a.z == b.z;
}
template <class T>
[[nodiscard]] constexpr bool operator!=(const Quaternion<T>& a, const Quaternion<T>& b) noexcept {
    return !(a == b);
}

/// 4-D dot product w_a w_b + v_a . v_b (the cosine of half the relative angle for unit input).
template <class T>
[[nodiscard]] constexpr T dot(const Quaternion<T>& a, const Quaternion<T>& b) noexcept {
    return a.w * b.w + a.x * b.x + a.y * b.y + a.z * b.z;
}

/// q* = (w, -v). For a unit quaternion it is the inverse.
template <class T>
[[nodiscard]] constexpr Quaternion<T> conjugate(const Quaternion<T>& q) noexcept {
    return {q.w, -q.x, -q.y, -q.z};
}

template <class T>
[[nodiscard]] T norm(const Quaternion<T>& q) noexcept {
    return std::sqrt(dot(q, q));
}

/// @brief q / |q|.
/// @pre q != 0. Checked by DUALQUAT_ASSERT; with checks off, q = 0 gives all-NaN (never a
/// plausible rotation), and NaN input gives NaN.
template <class T>
[[nodiscard]] Quaternion<T> normalize(const Quaternion<T>& q) {
    const T n2 = dot(q, q);
    if (n2 >= std::numeric_limits<T>::min() && n2 <= std::numeric_limits<T>::max()) {
        return (T(1) / std::sqrt(n2)) * q;
    }
    // |q|^2 underflows or overflows, or q is zero or not finite (n2 is NaN exactly when a
    // component is): divide by the largest component first, the result does not depend on a
    // positive scale factor. Division, not a reciprocal: 1 / m overflows for subnormal m.
    const T m = std::fmax(std::fmax(std::fabs(q.w), std::fabs(q.x)),
                          std::fmax(std::fabs(q.y), std::fabs(q.z)));
    const bool usable = !std::isnan(n2) && m > T(0) && m <= std::numeric_limits<T>::max();
    DUALQUAT_ASSERT(usable, "normalize(Quaternion): the quaternion is zero or not finite");
    if (!usable) {
        const T nan = std::numeric_limits<T>::quiet_NaN();
        return {nan, nan, nan, nan};
    }
    const Quaternion<T> s = {q.w / m, q.x / m, q.y / m, q.z / m};
    return (T(1) / std::sqrt(dot(s, s))) * s;
}

/// @brief q^-1 = q* / |q|^2 (any q != 0; for unit q prefer conjugate()).
/// @pre q != 0 (with checks off: all-NaN).
template <class T>
[[nodiscard]] Quaternion<T> inverse(const Quaternion<T>& q) {
    const T n2 = dot(q, q);
    DUALQUAT_ASSERT(n2 > T(0), "inverse(Quaternion): the quaternion is zero (or NaN)");
    if (!(n2 > T(0))) {
        const T nan = std::numeric_limits<T>::quiet_NaN();
        return {nan, nan, nan, nan};
    }
    return (T(1) / n2) * conjugate(q);
}

/// @brief Rotation by `angle` radians about `unit_axis` (right-handed):
/// @f[ q = (\cos\tfrac\theta2,\; \sin\tfrac\theta2\,\hat n) @f]
/// @pre |unit_axis| = 1 (within Tolerance<T>::unit()).
template <class T>
[[nodiscard]] Quaternion<T> from_axis_angle(const Vector3<T>& unit_axis, scalar_t<T> angle) {
    DUALQUAT_ASSERT(std::fabs(dot(unit_axis, unit_axis) - T(1)) <= Tolerance<T>::unit(),
                    "from_axis_angle: the axis must be a unit vector");
    const T h = angle / T(2);
    const T s = std::sin(h);
    return {std::cos(h), s * unit_axis.x, s * unit_axis.y, s * unit_axis.z};
}

/// @brief R(q) v for a unit quaternion, without building a matrix:
/// @f[ \vec u = \vec q\times v + w\,v,\qquad R v = v + 2\,\vec q\times\vec u @f]
/// (18 multiplications; equal to q v q* for unit q.)
template <class T>
[[nodiscard]] constexpr Vector3<T> rotate(const Quaternion<T>& unit_q,
                                          const Vector3<T>& v) noexcept {
    const Vector3<T> q = vector_part(unit_q);
    const Vector3<T> u = cross(q, v) + unit_q.w * v;
    return v + T(2) * cross(q, u);
}

}  // namespace dualquat

#endif  // DUALQUAT_QUATERNION_HPP
