#ifndef DUALQUAT_CONVERSIONS_HPP
#define DUALQUAT_CONVERSIONS_HPP

/// @file
/// @brief Rotation + translation <-> dual quaternion, point and vector transforms, and 4x4
/// matrices (column-major, like GLM and OpenGL).
///
/// Reference: docs/math.md §1. Convention x' = R x + t ("rotate, then translate"), d = 1/2 t r.
/// The article's Eq. (1) prints d = 1/2 r t, which is x' = R (x + t): docs/errata.md E1.

#include <array>
#include <cmath>
#include <limits>

#include <dualquat/config.hpp>
#include <dualquat/dual_quaternion.hpp>
#include <dualquat/quaternion.hpp>
#include <dualquat/vector3.hpp>

namespace dualquat {
inline namespace DUALQUAT_ABI {

/// @brief The transform x' = R x + t as a dual quaternion:
/// @f[ \zeta = r + \varepsilon\,\tfrac12\,t\,r,\qquad \tfrac12 t r = \big(-\tfrac12\,\vec t\cdot\vec v,\; \tfrac12(w\,\vec t + \vec t\times\vec v)\big) @f]
/// @pre |unit_r| = 1 (the result is unit exactly when r is).
template <class T>
[[nodiscard]] DUALQUAT_INLINE constexpr DualQuaternion<T> from_rotation_translation(
    const Quaternion<T>& unit_r, const Vector3<T>& t) noexcept {
    const Vector3<T> v = vector_part(unit_r);
    const Vector3<T> vd = T(0.5) * (unit_r.w * t + cross(t, v));
    return {unit_r, {T(-0.5) * dot(t, v), vd.x, vd.y, vd.z}};
}

/// A pure rotation (t = 0).
template <class T>
[[nodiscard]] constexpr DualQuaternion<T> from_rotation(const Quaternion<T>& unit_r) noexcept {
    return {unit_r, {T(0), T(0), T(0), T(0)}};
}

/// A pure translation: 1 + eps (0, t/2).
template <class T>
[[nodiscard]] constexpr DualQuaternion<T> from_translation(const Vector3<T>& t) noexcept {
    return {Quaternion<T>::identity(), {T(0), T(0.5) * t.x, T(0.5) * t.y, T(0.5) * t.z}};
}

/// The rotation r (the real part). Of a unit zeta it is a unit quaternion, either sign.
template <class T>
[[nodiscard]] constexpr Quaternion<T> rotation(const DualQuaternion<T>& unit_dq) noexcept {
    return unit_dq.real;
}

/// @brief The translation @f$ t = \operatorname{vec}(2\,d\,r^*) = 2\,(w\,\vec v_d - w_d\,\vec v + \vec v\times\vec v_d) @f$.
/// @pre zeta unit. (For a zeta with |r| != 1, normalize first: docs/errata.md E11.)
template <class T>
[[nodiscard]] DUALQUAT_INLINE constexpr Vector3<T> translation(
    const DualQuaternion<T>& unit_dq) noexcept {
    const Quaternion<T>& r = unit_dq.real;
    const Quaternion<T>& d = unit_dq.dual;
    const Vector3<T> v = vector_part(r);
    const Vector3<T> vd = vector_part(d);
    return T(2) * (r.w * vd - d.w * v + cross(v, vd));
}

/// @brief x' = R x + t, in closed form (no quaternion products; equal to the sandwich
/// zeta (1 + eps x) zeta^dagger with the combined conjugate, docs/math.md §1):
/// @f[ x' = x + 2\,\big(\vec v\times(\vec v\times x + w\,x + \vec v_d) + w\,\vec v_d - w_d\,\vec v\big) @f]
/// (R x = x + 2 v x (v x x + w x) and t = 2 (w v_d - w_d v + v x v_d) share one cross product.)
/// @pre zeta unit.
template <class T>
[[nodiscard]] DUALQUAT_INLINE constexpr Vector3<T> transform_point(const DualQuaternion<T>& unit_dq,
                                                                   const Vector3<T>& p) noexcept {
    const Vector3<T> v = vector_part(unit_dq.real);
    const Vector3<T> vd = vector_part(unit_dq.dual);
    const auto& w = unit_dq.real.w;
    const Vector3<T> h = cross(v, cross(v, p) + w * p + vd) + w * vd - unit_dq.dual.w * v;
    return p + (h + h);  // 2 h, exactly; written so that T may be a SIMD pack (batch.hpp)
}

/// @brief x' = R x: directions and normals are rotated, never translated.
/// @pre zeta unit.
template <class T>
[[nodiscard]] DUALQUAT_INLINE constexpr Vector3<T> transform_vector(
    const DualQuaternion<T>& unit_dq, const Vector3<T>& v) noexcept {
    return rotate(unit_dq.real, v);
}

/// @brief The 4x4 homogeneous matrix [R t; 0 1], column-major: element (row i, column j) is
/// `m[4 * j + i]`, the translation is m[12], m[13], m[14] (the layout of glm::mat4 and OpenGL).
/// @pre zeta unit.
template <class T>
[[nodiscard]] constexpr std::array<T, 16> to_matrix(const DualQuaternion<T>& unit_dq) noexcept {
    const Quaternion<T>& q = unit_dq.real;
    const T xx = q.x * q.x, yy = q.y * q.y, zz = q.z * q.z;
    const T xy = q.x * q.y, xz = q.x * q.z, yz = q.y * q.z;
    const T wx = q.w * q.x, wy = q.w * q.y, wz = q.w * q.z;
    const Vector3<T> t = translation(unit_dq);
    return {T(1) - T(2) * (yy + zz),
            T(2) * (xy + wz),
            T(2) * (xz - wy),
            T(0),  // column 0
            T(2) * (xy - wz),
            T(1) - T(2) * (xx + zz),
            T(2) * (yz + wx),
            T(0),  // column 1
            T(2) * (xz + wy),
            T(2) * (yz - wx),
            T(1) - T(2) * (xx + yy),
            T(0),  // column 2
            t.x,
            t.y,
            t.z,
            T(1)};
}

}  // namespace DUALQUAT_ABI

namespace detail {
inline namespace DUALQUAT_ABI {

// A 3x3 matrix, column-major like the 4x4 ones: c[3 * col + row].
template <class T>
using Matrix3 = std::array<T, 9>;

// X^T X = I to a few ulps: columns of unit length and orthogonal (NaN fails).
template <class T>
[[nodiscard]] bool is_orthonormal(const Matrix3<T>& x) noexcept {
    const T tol = T(64) * detail::math::epsilon<T>;
    for (std::size_t i = 0; i < 3; ++i) {
        for (std::size_t j = i; j < 3; ++j) {
            const T c =
                x[3 * i] * x[3 * j] + x[3 * i + 1] * x[3 * j + 1] + x[3 * i + 2] * x[3 * j + 2];
            if (!(detail::math::fabs(c - (i == j ? T(1) : T(0))) <= tol)) {
                return false;
            }
        }
    }
    return true;
}

// The rotation nearest to a 3x3 block with positive determinant: the orthogonal factor of its
// polar decomposition, by Newton's iteration X <- (g X + (g X)^-T) / 2 with the determinant
// scaling g = det^(-1/3) (Higham, "Computing the polar decomposition", 1986). It converges
// quadratically; a rotation is a fixed point (one step, changes at rounding level), a uniformly
// scaled rotation takes one step. Returns false if the block is singular or a reflection.
template <class T>
[[nodiscard]] bool nearest_rotation(Matrix3<T>& x) noexcept {
    constexpr int max_steps = 30;  // quadratic convergence: ~6 steps even for strong shear
    for (int step = 0; step < max_steps; ++step) {
        // Cofactors: cof = det * X^-T.
        const Matrix3<T> cof = {
            x[4] * x[8] - x[5] * x[7], x[5] * x[6] - x[3] * x[8], x[3] * x[7] - x[4] * x[6],
            x[2] * x[7] - x[1] * x[8], x[0] * x[8] - x[2] * x[6], x[1] * x[6] - x[0] * x[7],
            x[1] * x[5] - x[2] * x[4], x[2] * x[3] - x[0] * x[5], x[0] * x[4] - x[1] * x[3]};
        const T det = x[0] * cof[0] + x[1] * cof[1] + x[2] * cof[2];
        if (!(det > T(0)) || !detail::math::isfinite(det)) {
            return false;
        }
        const T g = T(1) / detail::math::cbrt(det);
        const T h = T(1) / (g * det);  // (g X)^-T = cof / (g det)
        T change = T(0);
        for (std::size_t i = 0; i < 9; ++i) {
            const T next = T(0.5) * (g * x[i] + h * cof[i]);
            change = detail::math::fmax(change, detail::math::fabs(next - x[i]));
            x[i] = next;
        }
        if (change <= T(8) * detail::math::epsilon<T>) {
            // The exit test sees the last change only: a block singular to working precision
            // can stall far from a rotation, and NaN entries are invisible to std::fmax.
            return is_orthonormal(x);
        }
    }
    // Not converged: the block is singular to working precision (det > 0 only by rounding, e.g.
    // a column of 1e-34 next to one of 5e13 in float); what the iteration left is no rotation.
    return false;
}

// Shepperd's method: the unit quaternion of an orthonormal 3x3 block, from the largest of
// (trace, R00, R11, R22) so that the square root and the divisor are at least 1/2.
template <class T>
[[nodiscard]] Quaternion<T> quaternion_from_rotation_matrix(const Matrix3<T>& m) noexcept {
    const T r00 = m[0], r10 = m[1], r20 = m[2];
    const T r01 = m[3], r11 = m[4], r21 = m[5];
    const T r02 = m[6], r12 = m[7], r22 = m[8];
    const T trace = r00 + r11 + r22;
    Quaternion<T> q{};
    if (trace >= r00 && trace >= r11 && trace >= r22) {
        const T s = detail::math::sqrt(T(1) + trace) * T(2);  // 4 w
        q = {s / T(4), (r21 - r12) / s, (r02 - r20) / s, (r10 - r01) / s};
    } else if (r00 >= r11 && r00 >= r22) {
        const T s = detail::math::sqrt(T(1) + r00 - r11 - r22) * T(2);  // 4 x
        q = {(r21 - r12) / s, s / T(4), (r01 + r10) / s, (r02 + r20) / s};
    } else if (r11 >= r22) {
        const T s = detail::math::sqrt(T(1) - r00 + r11 - r22) * T(2);  // 4 y
        q = {(r02 - r20) / s, (r01 + r10) / s, s / T(4), (r12 + r21) / s};
    } else {
        const T s = detail::math::sqrt(T(1) - r00 - r11 + r22) * T(2);  // 4 z
        q = {(r10 - r01) / s, (r02 + r20) / s, (r12 + r21) / s, s / T(4)};
    }
    // One sign for one matrix, whichever branch ran; then remove the last rounding of |q|. (Not
    // normalize(): its precondition check may throw, and this function is noexcept; |q| >= 1/2
    // here, the block being orthonormal.)
    const Quaternion<T> c = q.w < T(0) ? -q : q;
    return (T(1) / detail::math::sqrt(dot(c, c))) * c;
}

}  // namespace DUALQUAT_ABI
}  // namespace detail

inline namespace DUALQUAT_ABI {

/// @brief The rigid transform of a 4x4 column-major matrix (the layout of to_matrix()).
///
/// The translation is column 3 (m[12], m[13], m[14]). The rotation is that of the upper-left
/// 3x3 block, read by Shepperd's method after projecting the block onto the nearest rotation
/// (polar decomposition): a rigid matrix comes back exactly (to rounding), a matrix with scale
/// or shear gives its nearest rotation (for M = R S with S symmetric positive definite, that is R),
/// so a model matrix with scale loses the scale, never the rotation. The last row is ignored.
/// The result has w >= 0.
/// @pre The 3x3 block has a positive determinant (not singular, not a reflection). With checks
/// off such a block, and any NaN or infinity in it, gives all-NaN.
template <class T>
[[nodiscard]] DualQuaternion<T> from_matrix(const std::array<T, 16>& m) {
    detail::Matrix3<T> block = {m[0], m[1], m[2], m[4], m[5], m[6], m[8], m[9], m[10]};
    // The rotation does not depend on a positive scale factor: scaled by a power of two (exact)
    // to entries near 1, the determinant neither overflows nor underflows (float scale 1e13 did,
    // and gave NaN).
    T largest = T(0);
    for (const T e : block) largest = detail::math::fmax(largest, detail::math::fabs(e));
    if (largest > T(0) && largest <= detail::math::max_value<T>) {
        const T scale = detail::math::ldexp(T(1), -detail::math::ilogb(largest));
        for (T& e : block) e *= scale;
    }
    const bool ok = detail::nearest_rotation(block);
    DUALQUAT_ASSERT(ok,
                    "from_matrix: the 3x3 block is singular, a reflection or not finite: "
                    "no rotation to extract");
    if (!ok) {
        return detail::nan_dual_quaternion<T>();
    }
    return from_rotation_translation(detail::quaternion_from_rotation_matrix(block),
                                     Vector3<T>{m[12], m[13], m[14]});
}

}  // namespace DUALQUAT_ABI
}  // namespace dualquat

#endif  // DUALQUAT_CONVERSIONS_HPP
