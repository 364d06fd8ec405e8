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

}  // namespace DUALQUAT_ABI

namespace detail {
inline namespace DUALQUAT_ABI {
/// h = v x (v x p + w p + v_d) + w v_d - w_d v: x' = p + 2 h for a unit zeta (transform_point()).
/// Quadratic in zeta, and the part of zeta_d along zeta_r drops out of it, so for any zeta with
/// zeta_r != 0 the transform of normalize(zeta) is p + (2 / |zeta_r|^2) h (the skinning kernels,
/// which blend unnormalized poses, use that form: no square root; docs/math.md §9).
template <class T>
[[nodiscard]] DUALQUAT_INLINE constexpr Vector3<T> point_half_offset(const DualQuaternion<T>& dq,
                                                                     const Vector3<T>& p) noexcept {
    // u = v x p + w p + v_d, then h = v x u + w v_d - w_d v, with cross() written out so that
    // the vector parts v, v_d are read in place: copied into Vector3s, SIMD packs laid out in an
    // SSE2 translation unit are block moves, which GCC splits into 16-byte pieces in the AVX2
    // dispatch target (store-forwarding stalls: skin_dq took 1.23x the time; docs/skinning.md).
    const Quaternion<T>& r = dq.real;
    const Quaternion<T>& d = dq.dual;
    const Vector3<T> u{((r.y * p.z - r.z * p.y) + r.w * p.x) + d.x,
                       ((r.z * p.x - r.x * p.z) + r.w * p.y) + d.y,
                       ((r.x * p.y - r.y * p.x) + r.w * p.z) + d.z};
    return {((r.y * u.z - r.z * u.y) + r.w * d.x) - d.w * r.x,
            ((r.z * u.x - r.x * u.z) + r.w * d.y) - d.w * r.y,
            ((r.x * u.y - r.y * u.x) + r.w * d.z) - d.w * r.z};
}
}  // namespace DUALQUAT_ABI
}  // namespace detail

inline namespace DUALQUAT_ABI {

/// @brief x' = R x + t, in closed form (no quaternion products; equal to the sandwich
/// zeta (1 + eps x) zeta^dagger with the combined conjugate, docs/math.md §1):
/// @f[ x' = x + 2\,\big(\vec v\times(\vec v\times x + w\,x + \vec v_d) + w\,\vec v_d - w_d\,\vec v\big) @f]
/// (R x = x + 2 v x (v x x + w x) and t = 2 (w v_d - w_d v + v x v_d) share one cross product.)
/// @pre zeta unit.
template <class T>
[[nodiscard]] DUALQUAT_INLINE constexpr Vector3<T> transform_point(const DualQuaternion<T>& unit_dq,
                                                                   const Vector3<T>& p) noexcept {
    const Vector3<T> h = detail::point_half_offset(unit_dq, p);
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

// ---- conveniences (issue 15): one-call poses, axis-angle out, 3x3 and raw-array matrices,
// float <-> double, comparison up to sign.

/// @brief The pose "rotate by `angle` radians about `axis`, then translate by `t`" in one
/// call: from_rotation_translation(from_axis_angle(axis, angle), t), x' = R x + t.
/// @param axis the rotation axis, right-handed, any length but 0 (it is normalized).
/// @param angle the rotation angle in radians (any value; angle + 2 pi gives -zeta).
/// @param t the translation, applied after the rotation.
/// @return the unit dual quaternion r + eps 1/2 t r.
/// @pre axis != 0 and finite, as for from_axis_angle().
template <class T>
[[nodiscard]] DualQuaternion<T> from_axis_angle_translation(const Vector3<T>& axis,
                                                            scalar_t<T> angle,
                                                            const Vector3<T>& t) {
    return from_rotation_translation(from_axis_angle(axis, angle), t);
}

}  // namespace DUALQUAT_ABI

/// @brief A rotation as a unit axis and an angle in [0, pi] (what to_axis_angle() returns).
template <class T>
struct AxisAngle {
    Vector3<T> axis;  ///< unit length, right-handed
    T angle;          ///< radians, in [0, pi]
};

using AxisAnglef = AxisAngle<float>;   ///< AxisAngle in float
using AxisAngled = AxisAngle<double>;  ///< AxisAngle in double

inline namespace DUALQUAT_ABI {

/// @brief The axis and angle of the rotation q, the inverse of from_axis_angle():
/// @f[ \theta = 2\operatorname{atan2}(|\vec v|, |w|) \in [0, \pi],\qquad \hat n = \operatorname{sign}(w)\,\vec v / |\vec v| @f]
/// (atan2, not 2 acos(w): acos loses half the digits near w = 1, docs/math.md §3.)
///
/// The result describes the rotation, not the element: q and -q give the same axis and angle
/// (the sign of w is folded into the axis), and from_axis_angle(axis, angle) gives back q or -q.
/// Both atan2 and v / |v| are invariant under a positive scale, so a non-unit q gives the axis
/// and angle of normalize(q).
/// @param q a rotation quaternion, any nonzero length.
/// @return axis (unit) and angle in [0, pi].
/// @note Degenerate cases, decided on v = 0 exactly (no tolerance, so nothing jumps):
/// - identity (v = 0, also q = -1 and q = 0): angle 0, axis (0, 0, 1);
/// - angle pi (w = 0): either axis is right (a half turn about n is one about -n); the axis is
///   v / |v| as stored, so q and -q give opposite axes there, and only there;
/// - tiny v (below 1e-154 in double): v is scaled by its largest component first, so the squares
///   do not underflow and the angle keeps full relative precision.
/// NaN in q gives NaN.
template <class T>
[[nodiscard]] AxisAngle<T> to_axis_angle(const Quaternion<T>& q) noexcept {
    const Vector3<T> v = vector_part(q);
    if (v == Vector3<T>{T(0), T(0), T(0)}) {
        return {{T(0), T(0), T(1)}, T(0)};
    }
    // |v| = m |v / m| without under- or overflow of the squares, m the largest component. (A
    // NaN component stays in v / m or makes m NaN: NaN reaches the result either way.)
    const T m =
        detail::math::fmax(detail::math::fabs(v.x),
                           detail::math::fmax(detail::math::fabs(v.y), detail::math::fabs(v.z)));
    const Vector3<T> s = v / m;
    const T ns = norm(s);  // in [1, sqrt 3]
    const T sign = q.w < T(0) ? T(-1) : T(1);
    // atan2(|v|, |w|), scaled on the side that cannot overflow: m ns for m <= 1, |w| / m above.
    const T w = detail::math::fabs(q.w);
    const T half = m <= T(1) ? detail::math::atan2(m * ns, w) : detail::math::atan2(ns, w / m);
    return {(sign / ns) * s, T(2) * half};
}

}  // namespace DUALQUAT_ABI

namespace detail {
inline namespace DUALQUAT_ABI {

// max |X^T X - I| entry and the determinant of a column-major 3x3 block (the checks of
// from_rotation_matrix()).
template <class T>
[[nodiscard]] T orthonormality_defect(const Matrix3<T>& x) noexcept {
    T defect = T(0);
    for (std::size_t i = 0; i < 3; ++i) {
        for (std::size_t j = i; j < 3; ++j) {
            const T c =
                x[3 * i] * x[3 * j] + x[3 * i + 1] * x[3 * j + 1] + x[3 * i + 2] * x[3 * j + 2];
            const T e = detail::math::fabs(c - (i == j ? T(1) : T(0)));
            defect = detail::math::isnan(e) || e > defect ? e : defect;
        }
    }
    return defect;
}
template <class T>
[[nodiscard]] constexpr T determinant(const Matrix3<T>& x) noexcept {
    return x[0] * (x[4] * x[8] - x[5] * x[7]) - x[3] * (x[1] * x[8] - x[2] * x[7]) +
           x[6] * (x[1] * x[5] - x[2] * x[4]);
}

}  // namespace DUALQUAT_ABI
}  // namespace detail

inline namespace DUALQUAT_ABI {

/// @brief The unit quaternion of a 3x3 rotation matrix, column-major: element (row i, column j)
/// is `m[3 * j + i]` (the layout of glm::mat3 and OpenGL; for a row-major matrix pass its
/// transpose, which is the inverse rotation otherwise).
///
/// Shepperd's method (S. W. Shepperd, "Quaternion from rotation matrix", J. Guidance and
/// Control 1(3), 1978): of the four equivalent formulas it uses the one of the largest of
/// (trace, R00, R11, R22), so that the square root is of at least 1 and the divisor at least 1,
/// with w = sqrt(1 + trace) / 2 for the trace branch:
/// @f[ w = \tfrac12\sqrt{1 + R_{00} + R_{11} + R_{22}},\quad x = \frac{R_{21} - R_{12}}{4w},\quad y = \frac{R_{02} - R_{20}}{4w},\quad z = \frac{R_{10} - R_{01}}{4w} @f]
/// and its cyclic counterparts. Exact (to rounding) at every angle, also at pi (trace = -1),
/// where the trace formula alone divides by zero. The result has w >= 0 and |q| = 1 to rounding.
/// @param column_major the rotation matrix, m[3 * col + row].
/// @return the unit quaternion q with R(q) = m (of the two, the one with w >= 0).
/// @pre m is orthonormal with determinant +1: max |m^T m - I| <= Tolerance<T>::unit() and
/// det m > 0 (checked by DUALQUAT_ASSERT).
/// @note Slightly non-orthonormal input (a defect delta below the tolerance: rounded or
/// accumulated matrices) is accepted; the result is normalized, and its rotation is within
/// O(delta) of the nearest rotation matrix. For matrices with scale, shear or larger errors use
/// from_matrix(), which projects onto the nearest rotation first (polar decomposition). With
/// checks off, a matrix outside the precondition gives some unit quaternion (NaN for NaN input).
template <class T>
[[nodiscard]] Quaternion<T> from_rotation_matrix(const std::array<T, 9>& column_major) {
    DUALQUAT_ASSERT(detail::orthonormality_defect(column_major) <= Tolerance<T>::unit() &&
                        detail::determinant(column_major) > T(0),
                    "from_rotation_matrix: the matrix is not a rotation (orthonormal, det +1); "
                    "use from_matrix() for matrices with scale or shear");
    return detail::quaternion_from_rotation_matrix(column_major);
}

/// @brief from_matrix() of 16 scalars in memory, column-major (the layout of glm::mat4,
/// OpenGL and to_matrix()): element (row i, column j) is `m[4 * j + i]`, the translation is
/// m[12], m[13], m[14]. Takes `T[16]` arrays and `glm::value_ptr(mat)`.
/// @param column_major pointer to 16 scalars.
/// @return as from_matrix(const std::array<T, 16>&).
/// @pre column_major points to 16 readable scalars (not null: checked); the preconditions of
/// from_matrix(). With checks off a null pointer gives all-NaN.
template <class T>
[[nodiscard]] DualQuaternion<T> from_matrix(const T* column_major) {
    DUALQUAT_ASSERT(column_major != nullptr, "from_matrix: null pointer");
    if (column_major == nullptr) {
        return detail::nan_dual_quaternion<T>();
    }
    std::array<T, 16> m{};
    for (std::size_t i = 0; i < 16; ++i) {
        m[i] = column_major[i];
    }
    return from_matrix(m);
}

/// @brief There is no `pose * point`: use transform_point() or transform_vector().
///
/// A Vector3 is a point, a direction or a translation (vector3.hpp), and a product cannot say
/// which: a point is rotated and translated, a direction or normal only rotated. GLM's
/// `dualquat * vec3` translates everything, so code ported from it would silently move normals.
/// The two names make the choice visible; this deleted overload turns `pose * v` into a compile
/// error that points here.
/// @param pose a rigid transform.
/// @param v a point or a direction: say which with transform_point() or transform_vector().
template <class T>
void operator*(const DualQuaternion<T>& pose, const Vector3<T>& v) = delete;

/// @brief Float <-> double (or any precision the library supports) of a Vector3: each component
/// static_cast to U. `cast<float>(v)` rounds to nearest; float to double is exact.
/// Call it qualified, `dualquat::cast<float>(v)` (or after `using namespace dualquat`): in C++17
/// a call with explicit template arguments finds a function by ADL only if a template of that
/// name is visible.
/// @param v the vector in precision T.
/// @return the vector in precision U.
template <class U, class T>
[[nodiscard]] constexpr Vector3<U> cast(const Vector3<T>& v) noexcept {
    return {static_cast<U>(v.x), static_cast<U>(v.y), static_cast<U>(v.z)};
}
/// @brief cast() of a Quaternion, componentwise. Rounding to float leaves a unit defect of about
/// float's epsilon, within Tolerance<float>::unit(); normalize() removes it.
/// @param q the quaternion in precision T.
/// @return the quaternion in precision U.
template <class U, class T>
[[nodiscard]] constexpr Quaternion<U> cast(const Quaternion<T>& q) noexcept {
    return {static_cast<U>(q.w), static_cast<U>(q.x), static_cast<U>(q.y), static_cast<U>(q.z)};
}
/// @brief cast() of a DualQuaternion, componentwise: the same pose, rounded.
/// @note To float the result is unit to about float's epsilon, which is_unit() accepts. To
/// double it keeps the float pose's unit defect (~1e-7), above double's Tolerance<double>::unit()
/// (1.5e-8): `normalize(cast<double>(z))` before pow, log, to_screw or the interpolators.
/// @param z the dual quaternion in precision T.
/// @return the dual quaternion in precision U.
template <class U, class T>
[[nodiscard]] constexpr DualQuaternion<U> cast(const DualQuaternion<T>& z) noexcept {
    return {cast<U>(z.real), cast<U>(z.dual)};
}
/// @brief cast() of a DualNumber.
/// @param n the dual number in precision T.
/// @return the dual number in precision U.
template <class U, class T>
[[nodiscard]] constexpr DualNumber<U> cast(const DualNumber<T>& n) noexcept {
    return {static_cast<U>(n.real), static_cast<U>(n.dual)};
}
/// @brief cast() of an AxisAngle.
/// @param a the axis and angle in precision T.
/// @return the axis and angle in precision U.
template <class U, class T>
[[nodiscard]] constexpr AxisAngle<U> cast(const AxisAngle<T>& a) noexcept {
    return {cast<U>(a.axis), static_cast<U>(a.angle)};
}
/// @brief cast() of a 4x4 or 3x3 matrix (or any std::array of scalars), elementwise.
/// @param m the elements in precision T.
/// @return the elements in precision U.
template <class U, class T, std::size_t N>
[[nodiscard]] constexpr std::array<U, N> cast(const std::array<T, N>& m) noexcept {
    std::array<U, N> r{};
    for (std::size_t i = 0; i < N; ++i) {
        r[i] = static_cast<U>(m[i]);
    }
    return r;
}

/// @brief Are two rotations the same within `tolerance`, up to sign (q and -q are one rotation)?
/// @f[ \min_{s=\pm1} |a - s\,b| \le tol @f]
/// For unit quaternions |a - b| = 2 sin(phi / 4) with phi the angle of the rotation between
/// them, so `tol` is about phi / 2: tol = 1e-6 accepts rotations up to about 2e-6 rad apart.
/// @param a a rotation (a unit quaternion; any length is compared as it is).
/// @param b the other.
/// @param tolerance absolute, on the 4-vector distance; for reference, float rounding leaves
/// ~1e-7 and a chain of products a few times that (1e-5 float, 1e-12 double are typical).
/// @return false if any component is NaN.
template <class T>
[[nodiscard]] bool approx_equal_rotation(const Quaternion<T>& a, const Quaternion<T>& b,
                                         scalar_t<T> tolerance) noexcept {
    const Quaternion<T> b_near = dot(a, b) < T(0) ? -b : b;
    const Quaternion<T> e = a - b_near;
    return dot(e, e) <= T(tolerance) * T(tolerance);  // NaN compares false
}

/// @brief Are two unit dual quaternions the same rigid transform within `tolerance`, up to
/// sign (zeta and -zeta are one pose)? Rotation and translation are compared separately:
/// @f[ \min_{s=\pm1} |r_a - s\,r_b| \le tol,\qquad |t_a - t_b| \le tol\cdot\max(1, |t_a|, |t_b|) @f]
/// So `tol` is an absolute bound on the rotations (about half the angle between them in
/// radians, see approx_equal_rotation()) and a relative one on translations longer than 1 (a
/// bound in your length unit below): tol = 1e-5 accepts 1e-5 m at |t| = 1 m and 10 m at
/// |t| = 1e6 m, matching the error float arithmetic makes there. (The unit of length matters
/// for |t| < 1: in millimetres a bound of 1e-5 is 1e-5 mm.)
/// @param a a pose.
/// @param b the other.
/// @param tolerance for typical use: 1e-5 float, 1e-12 double after a few operations.
/// @return false if anything is NaN or infinite.
/// @pre Unit inputs (translations are read as translation(), which assumes |r| = 1).
/// @note operator== stays exact; this is the comparison for tests and for "has the pose
/// changed?". It replaces the tests' approx_pose (not installed).
template <class T>
[[nodiscard]] bool approx_equal_pose(const DualQuaternion<T>& a, const DualQuaternion<T>& b,
                                     scalar_t<T> tolerance) noexcept {
    const T tol = tolerance;
    const Vector3<T> ta = translation(a), tb = translation(b);
    const Vector3<T> dt = ta - tb;
    // max(1, |t_a|, |t_b|)^2 as the larger squared length; compare squares (no square roots).
    const T scale2 = detail::math::fmax(T(1), detail::math::fmax(dot(ta, ta), dot(tb, tb)));
    return approx_equal_rotation(a.real, b.real, tol) && detail::math::isfinite(scale2) &&
           dot(dt, dt) <= tol * tol * scale2;
}

}  // namespace DUALQUAT_ABI
}  // namespace dualquat

#endif  // DUALQUAT_CONVERSIONS_HPP
