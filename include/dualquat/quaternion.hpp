#ifndef DUALQUAT_QUATERNION_HPP
#define DUALQUAT_QUATERNION_HPP

/// @file
/// @brief `Quaternion<T>`: Hamilton quaternions, w first. A unit quaternion is a rotation.

#include <cmath>
#include <limits>
#include <type_traits>

#include <dualquat/config.hpp>
#include <dualquat/detail/simd.hpp>
#include <dualquat/vector3.hpp>

namespace dualquat {

/// @brief q = w + x i + y j + z k, Hamilton convention (i^2 = j^2 = k^2 = ijk = -1, ij = k).
///
/// Stored w first, in declaration order: `Quaternion<double>{w, x, y, z}`. (GLM and Eigen store
/// w last; the adapters convert by field name.) q and -q are the same rotation.
template <class T>
struct Quaternion {
    T w;  ///< the scalar part (cos of half the angle for a rotation)
    T x;  ///< i component
    T y;  ///< j component
    T z;  ///< k component

    /// (1, 0, 0, 0): no rotation.
    [[nodiscard]] DUALQUAT_MEMBER static constexpr Quaternion identity() noexcept {
        return {T(1), T(0), T(0), T(0)};
    }
};

using Quaternionf = Quaternion<float>;   ///< Quaternion in float
using Quaterniond = Quaternion<double>;  ///< Quaternion in double

namespace detail {
inline namespace DUALQUAT_ABI {

// The quaternion formulas of the library are written once, over a *quaternion shape* Q: a
// Quaternion<V> with V a lane type (detail/simd.hpp: one quaternion, or one per SIMD lane), or
// a quaternion held in SIMD registers (detail/quaternion_registers.hpp). A shape provides
// q + q, q - q, s * q, and these primitives: mul (the lane-wise product), hsum (the sum of the
// four components, in every lane), lane<I> (component I as a scalar of the shape), permute<...>
// (the components reordered) and flip<M> (the components whose bit is set in M negated; bit 0:
// w). Below: the primitives of Quaternion<V>, then the formulas on any shape.

template <class V>
[[nodiscard]] DUALQUAT_INLINE constexpr Quaternion<V> mul(const Quaternion<V>& a,
                                                          const Quaternion<V>& b) noexcept {
    Quaternion<V> m = {a.w * b.w, a.x * b.x, a.y * b.y, a.z * b.z};
#if defined(__FMA__)
    // The products of a dot product stay products: fused into the sums below they would round
    // differently from the register shape's, whose sums are of shuffled products (never fused),
    // and the dot decides the shortest-path sign.
    if (!__builtin_is_constant_evaluated()) {
        simd::opaque(m.w), simd::opaque(m.x), simd::opaque(m.y), simd::opaque(m.z);
    }
#endif
    return m;
}
/// q opaque to the optimizer (simd::opaque): -ffast-math neither reassociates across it nor
/// folds a second projection pass into the first.
template <class V>
DUALQUAT_INLINE void shape_opaque(Quaternion<V>& q) noexcept {
    simd::opaque(q.w), simd::opaque(q.x), simd::opaque(q.y), simd::opaque(q.z);
}
/// The components summed pairwise, (w + y) + (x + z): the order every shape uses, so that the
/// same dot product rounds alike in registers and in lanes.
template <class V>
[[nodiscard]] DUALQUAT_INLINE constexpr V hsum(const Quaternion<V>& m) noexcept {
    return (m.w + m.y) + (m.x + m.z);
}
template <int I, class V>
[[nodiscard]] DUALQUAT_INLINE constexpr V lane(const Quaternion<V>& q) noexcept {
    if constexpr (I == 0) {
        return q.w;
    } else if constexpr (I == 1) {
        return q.x;
    } else if constexpr (I == 2) {
        return q.y;
    } else {
        return q.z;
    }
}
template <int I0, int I1, int I2, int I3, class V>
[[nodiscard]] DUALQUAT_INLINE constexpr Quaternion<V> permute(const Quaternion<V>& q) noexcept {
    return {lane<I0>(q), lane<I1>(q), lane<I2>(q), lane<I3>(q)};
}
template <int M, class V>
[[nodiscard]] DUALQUAT_INLINE constexpr Quaternion<V> flip(const Quaternion<V>& q) noexcept {
    return {M & 1 ? -q.w : q.w, M & 2 ? -q.x : q.x, M & 4 ? -q.y : q.y, M & 8 ? -q.z : q.z};
}

/// a . b = (a_w b_w + a_y b_y) + (a_x b_x + a_z b_z), in every lane.
template <class Q>
[[nodiscard]] DUALQUAT_INLINE constexpr auto dot4(const Q& a, const Q& b) noexcept {
    return hsum(mul(a, b));
}
/// a . b + c . d, summed lane-wise first (one horizontal sum).
template <class Q>
[[nodiscard]] DUALQUAT_INLINE constexpr auto dot4_sum(const Q& a, const Q& b, const Q& c,
                                                      const Q& d) noexcept {
    return hsum(mul(a, b) + mul(c, d));
}

/// (0, h) q, with h the components x, y, z of a quaternion (its w is not read): the last three
/// terms of the Hamilton product below.
template <class Q>
[[nodiscard]] DUALQUAT_INLINE constexpr Q pure_times(const Q& h, const Q& q) noexcept {
    return (lane<1>(h) * flip<5>(permute<1, 0, 3, 2>(q)) +
            lane<2>(h) * flip<9>(permute<2, 3, 0, 1>(q))) +
           lane<3>(h) * flip<3>(permute<3, 2, 1, 0>(q));
}

/// The Hamilton product as a sum of signed permutations of q (docs/math.md §0):
///   p q = p_w q + p_x (-q_x, q_w, -q_z, q_y) + p_y (-q_y, q_z, q_w, -q_x)
///             + p_z (-q_z, -q_y, q_x, q_w).
template <class Q>
[[nodiscard]] DUALQUAT_INLINE constexpr Q product(const Q& p, const Q& q) noexcept {
    return lane<0>(p) * q + pure_times(p, q);
}

/// Half the translation of (r, d) in the components x, y, z: the vector part of d r*,
/// w v_d - w_d v + v x v_d (docs/math.md §1). Component w holds r . d, the unit defect.
template <class Q>
[[nodiscard]] DUALQUAT_INLINE constexpr Q half_translation(const Q& r, const Q& d) noexcept {
    // d r* with r* = (w, -v): the product above with q = r*, its sign flips folded in.
    return ((lane<0>(d) * flip<14>(r) + lane<1>(d) * flip<8>(permute<1, 0, 3, 2>(r))) +
            lane<2>(d) * flip<2>(permute<2, 3, 0, 1>(r))) +
           lane<3>(d) * flip<4>(permute<3, 2, 1, 0>(r));
}

/// h = q_v x (q_v x v + w v): R(q) v = v + 2 h for a unit q (rotate()). Quadratic in q, so for
/// any q != 0 the rotation of q / |q| is v + (2 / |q|^2) h (the skinning kernels, which blend
/// unnormalized poses, use that form: no square root).
template <class T>
[[nodiscard]] DUALQUAT_INLINE constexpr Vector3<T> rotation_half_offset(
    const Quaternion<T>& q, const Vector3<T>& v) noexcept {
    // c = q_v x v + w v, then q_v x c: cross() written out, the vector part read in place (see
    // point_half_offset()).
    const Vector3<T> c{(q.y * v.z - q.z * v.y) + q.w * v.x, (q.z * v.x - q.x * v.z) + q.w * v.y,
                       (q.x * v.y - q.y * v.x) + q.w * v.z};
    return {q.y * c.z - q.z * c.y, q.z * c.x - q.x * c.z, q.x * c.y - q.y * c.x};
}

}  // namespace DUALQUAT_ABI
}  // namespace detail

inline namespace DUALQUAT_ABI {

/// The vector part (x, y, z).
template <class T>
[[nodiscard]] DUALQUAT_INLINE constexpr Vector3<T> vector_part(const Quaternion<T>& q) noexcept {
    return {q.x, q.y, q.z};
}

/// Componentwise sum.
template <class T>
[[nodiscard]] DUALQUAT_INLINE constexpr Quaternion<T> operator+(const Quaternion<T>& a,
                                                                const Quaternion<T>& b) noexcept {
    return {a.w + b.w, a.x + b.x, a.y + b.y, a.z + b.z};
}
/// Componentwise difference.
template <class T>
[[nodiscard]] DUALQUAT_INLINE constexpr Quaternion<T> operator-(const Quaternion<T>& a,
                                                                const Quaternion<T>& b) noexcept {
    return {a.w - b.w, a.x - b.x, a.y - b.y, a.z - b.z};
}
/// Componentwise negation.
template <class T>
[[nodiscard]] DUALQUAT_INLINE constexpr Quaternion<T> operator-(const Quaternion<T>& a) noexcept {
    return {-a.w, -a.x, -a.y, -a.z};
}
/// Componentwise product with a scalar.
template <class T>
[[nodiscard]] DUALQUAT_INLINE constexpr Quaternion<T> operator*(const scalar_t<T>& s,
                                                                const Quaternion<T>& a) noexcept {
    const T& k = s;
    return {k * a.w, k * a.x, k * a.y, k * a.z};
}
/// Componentwise product with a scalar.
template <class T>
[[nodiscard]] DUALQUAT_INLINE constexpr Quaternion<T> operator*(const Quaternion<T>& a,
                                                                const scalar_t<T>& s) noexcept {
    return s * a;
}

/// @brief Hamilton product
/// @f[ q_1 q_2 = (w_1 w_2 - \vec v_1\cdot\vec v_2,\; w_1\vec v_2 + w_2\vec v_1 + \vec v_1\times\vec v_2) @f]
/// As rotations, `a * b` applies b first.
template <class T>
[[nodiscard]] DUALQUAT_INLINE constexpr Quaternion<T> operator*(const Quaternion<T>& a,
                                                                const Quaternion<T>& b) noexcept {
    return detail::product(a, b);
}

/// Exact comparison (q and -q compare unequal: they are different quaternions).
template <class T>
[[nodiscard]] constexpr bool operator==(const Quaternion<T>& a, const Quaternion<T>& b) noexcept {
    return detail::equal(a.w, b.w) && detail::equal(a.x, b.x) && detail::equal(a.y, b.y) &&
           detail::equal(a.z, b.z);
}
/// !(a == b).
template <class T>
[[nodiscard]] constexpr bool operator!=(const Quaternion<T>& a, const Quaternion<T>& b) noexcept {
    return !(a == b);
}

/// 4-D dot product w_a w_b + v_a . v_b (the cosine of half the relative angle for unit input),
/// summed as (w_a w_b + y_a y_b) + (x_a x_b + z_a z_b).
template <class T>
[[nodiscard]] DUALQUAT_INLINE constexpr T dot(const Quaternion<T>& a,
                                              const Quaternion<T>& b) noexcept {
    return detail::dot4(a, b);
}

/// q* = (w, -v). For a unit quaternion it is the inverse.
template <class T>
[[nodiscard]] DUALQUAT_INLINE constexpr Quaternion<T> conjugate(const Quaternion<T>& q) noexcept {
    return {q.w, -q.x, -q.y, -q.z};
}

/// The Euclidean norm |q| = sqrt(q . q).
template <class T>
[[nodiscard]] T norm(const Quaternion<T>& q) noexcept {
    return detail::math::sqrt(dot(q, q));
}

/// @brief q / |q|.
/// @pre q != 0. Checked by DUALQUAT_ASSERT; with checks off, q = 0 gives all-NaN (never a
/// plausible rotation), and NaN input gives NaN.
template <class T>
[[nodiscard]] Quaternion<T> normalize(const Quaternion<T>& q) {
    const T n2 = dot(q, q);
    if (n2 >= detail::math::min_normal<T> && n2 <= detail::math::max_value<T>) {
        return (T(1) / detail::math::sqrt(n2)) * q;
    }
    // |q|^2 underflows or overflows, or q is zero or not finite (n2 is NaN exactly when a
    // component is): divide by the largest component first, the result does not depend on a
    // positive scale factor. Division, not a reciprocal: 1 / m overflows for subnormal m.
    const T m =
        detail::math::fmax(detail::math::fmax(detail::math::fabs(q.w), detail::math::fabs(q.x)),
                           detail::math::fmax(detail::math::fabs(q.y), detail::math::fabs(q.z)));
    const bool usable = !detail::math::isnan(n2) && m > T(0) && m <= detail::math::max_value<T>;
    DUALQUAT_ASSERT(usable, "normalize(Quaternion): the quaternion is zero or not finite");
    if (!usable) {
        const T nan = detail::math::quiet_nan<T>;
        return {nan, nan, nan, nan};
    }
    const Quaternion<T> s = {q.w / m, q.x / m, q.y / m, q.z / m};
    return (T(1) / detail::math::sqrt(dot(s, s))) * s;
}

/// @brief q^-1 = q* / |q|^2 (any q != 0; for unit q prefer conjugate()).
/// @pre q != 0 (with checks off: all-NaN).
template <class T>
[[nodiscard]] Quaternion<T> inverse(const Quaternion<T>& q) {
    const T n2 = dot(q, q);
    DUALQUAT_ASSERT(n2 > T(0), "inverse(Quaternion): the quaternion is zero (or NaN)");
    if (!(n2 > T(0))) {
        const T nan = detail::math::quiet_nan<T>;
        return {nan, nan, nan, nan};
    }
    return (T(1) / n2) * conjugate(q);
}

/// @brief Rotation by `angle` radians about `axis` (right-handed):
/// @f[ q = (\cos\tfrac\theta2,\; \sin\tfrac\theta2\,\hat n),\qquad \hat n = \vec n / |\vec n| @f]
/// The axis need not be unit: it is normalized. The precision is the axis's
/// (`from_axis_angle(Vector3f{0, 0, 1}, 0.3)` is float); a braced axis takes the angle's
/// (`from_axis_angle({0, 0, 1}, 0.3f)`).
/// @param axis the rotation axis, any length but 0
/// @param angle radians, any value
/// @return a unit quaternion
/// @pre axis != 0 and finite. With checks off: all-NaN.
template <class T>
[[nodiscard]] Quaternion<T> from_axis_angle(const Vector3<T>& axis, scalar_t<T> angle) {
    const T n2 = dot(axis, axis);
    const bool usable = n2 > T(0) && n2 <= detail::math::max_value<T>;
    DUALQUAT_ASSERT(usable, "from_axis_angle: the axis is zero or not finite");
    if (!usable) {
        const T nan = detail::math::quiet_nan<T>;
        return {nan, nan, nan, nan};
    }
    // A unit axis is used as it is (exactly: no rounding of a division by 1).
    const Vector3<T> n = detail::math::fabs(n2 - T(1)) <= T(4) * detail::math::epsilon<T>
                             ? axis
                             : detail::unit_direction(axis).unit;
    const T h = T(angle) / T(2);
    const T s = detail::math::sin(h);
    return {detail::math::cos(h), s * n.x, s * n.y, s * n.z};
}
/// @brief from_axis_angle() with a braced axis, `from_axis_angle({0, 0, 1}, 0.3f)`: the
/// precision is the angle's (float or double).
template <class T, std::enable_if_t<std::is_floating_point_v<T>, int> = 0>
[[nodiscard]] Quaternion<T> from_axis_angle(const detail::type_identity_t<T> (&axis)[3], T angle) {
    return from_axis_angle(Vector3<T>{axis[0], axis[1], axis[2]}, angle);
}

/// The angle first, as GLM's angleAxis(angle, axis) and Eigen's AngleAxis(angle, axis) take it,
/// does not compile: from_axis_angle takes (axis, angle), the order of its name.
template <class S, class T, std::enable_if_t<std::is_arithmetic_v<S>, int> = 0>
Quaternion<T> from_axis_angle(S, const Vector3<T>&) {
    static_assert(!std::is_arithmetic_v<S>,
                  "from_axis_angle takes (axis, angle): the axis first, as in its name "
                  "(GLM's angleAxis and Eigen's AngleAxis take the angle first)");
    return {};
}

/// @brief R(q) v for a unit quaternion, without building a matrix:
/// @f[ \vec u = \vec q\times v + w\,v,\qquad R v = v + 2\,\vec q\times\vec u @f]
/// (18 multiplications; equal to q v q* for unit q.)
template <class T>
[[nodiscard]] DUALQUAT_INLINE constexpr Vector3<T> rotate(const Quaternion<T>& unit_q,
                                                          const Vector3<T>& v) noexcept {
    const Vector3<T> h = detail::rotation_half_offset(unit_q, v);
    return v + (h + h);  // 2 h, exactly; written so that T may be a SIMD pack
}

}  // namespace DUALQUAT_ABI

}  // namespace dualquat

#endif  // DUALQUAT_QUATERNION_HPP
