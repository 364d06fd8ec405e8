#ifndef DUALQUAT_SCREW_HPP
#define DUALQUAT_SCREW_HPP

/// @file
/// @brief Screw parameters (Chasles): a rotation by `angle` about a line and a translation by
/// `distance` along it (docs/math.md §3; Daniilidis, "Hand-eye calibration using dual quaternions",
/// IJRR 1999).

#include <cmath>

#include <dualquat/config.hpp>
#include <dualquat/conversions.hpp>
#include <dualquat/detail/fast_math.hpp>
#include <dualquat/dual_quaternion.hpp>
#include <dualquat/quaternion.hpp>
#include <dualquat/vector3.hpp>

namespace dualquat {

/// @brief (theta, d, l, m): rotate by `angle` theta about the line with unit `direction` l and
/// `moment` m = p x l (p any point of the line, l . m = 0), and translate by `distance` d along l.
/// The point of the line nearest the origin is l x m. `distance` is a length; the pitch is d / theta.
template <class T>
struct ScrewParameters {
    T angle;               ///< theta, radians
    T distance;            ///< d, along the axis
    Vector3<T> direction;  ///< l, unit
    Vector3<T> moment;     ///< m = p x l
};

using ScrewParametersf = ScrewParameters<float>;   ///< ScrewParameters in float
using ScrewParametersd = ScrewParameters<double>;  ///< ScrewParameters in double

inline namespace DUALQUAT_ABI {

/// @brief The unit dual quaternion of a screw (K(10), correct in the article):
/// @f[ r = (\cos\tfrac\theta2,\; \sin\tfrac\theta2\,\vec l),\qquad d = \big(-\tfrac d2\sin\tfrac\theta2,\; \sin\tfrac\theta2\,\vec m + \tfrac d2\cos\tfrac\theta2\,\vec l\big) @f]
/// Any angle (also outside [0, 2 pi]) and any sign of the distance.
/// @pre |direction| = 1 and direction . moment = 0 (within Tolerance<T>::unit(), the latter
/// relative to max(1, |moment|)).
template <class T>
[[nodiscard]] DualQuaternion<T> from_screw(const ScrewParameters<T>& screw) {
    const Vector3<T>& l = screw.direction;
    const Vector3<T>& m = screw.moment;
    DUALQUAT_ASSERT(detail::math::fabs(dot(l, l) - T(1)) <= Tolerance<T>::unit(),
                    "from_screw: the direction must be a unit vector");
    const T h = screw.angle / T(2);
    const T c = detail::math::cos(h);  // glibc's sincos is as fast here: not in a dependency chain
    const T s = detail::math::sin(h);
    const T half_d = screw.distance / T(2);
    const Vector3<T> rv = s * l;
    const Vector3<T> dv = s * m + (half_d * c) * l;
    const DualQuaternion<T> z = {{c, rv.x, rv.y, rv.z}, {-half_d * s, dv.x, dv.y, dv.z}};
    // l . m = 0 is checked where it matters: it enters the result as
    // r . d = sin^2(theta / 2) (l . m), which is_unit() weighs against the translation. (l . m
    // against |m| alone rejects to_screw()'s own output at |t| = 1e6 in float: there m carries a
    // rounding error of about eps |t| / theta in a random direction, which sin(theta / 2) cancels.)
    DUALQUAT_ASSERT(is_unit(z), "from_screw: the moment must be perpendicular to the direction");
    return z;
}

/// @brief The screw parameters of a unit dual quaternion, by the robust route of docs/math.md §3
/// (not the article's K(11): its acos loses half the digits near w = 1 and its divisions by
/// sin(theta/2) are 0/0 for a pure translation, docs/errata.md E9). With s = |v| and t = translation:
/// @f[ \theta = 2\operatorname{atan2}(s, w),\quad \vec l = \vec v/s,\quad d = \vec t\cdot\vec l,\quad \vec m = \tfrac12\Big(\vec t\times\vec l + \frac{w}{s}\,(\vec t - d\,\vec l)\Big) @f]
///
/// The angle is that of this element, in [0, 2 pi]: -zeta gives (2 pi - theta, -d, -l, -m), the
/// same motion about the same (reversed) line.
/// @note Degenerate cases, decided on v = 0 exactly (no tolerance, so no jump):
/// - pure translation: angle 0 (2 pi if w = -1), direction t / |t|, distance |t|, moment 0;
/// - identity (or r = -1 with t = 0): angle 0 (2 pi), direction (0, 0, 1), distance 0, moment 0.
/// from_screw() reproduces zeta in every case.
/// @note Conditioning: as theta -> 0 with a sideways translation t_perp the axis runs off to
/// infinity, |moment| ~ |t_perp| / theta, and the moment's absolute error grows like
/// eps |t| / theta. Use screw parameters for display and analysis; pow, log and the
/// interpolators do not go through them.
/// @pre zeta unit.
template <class T>
[[nodiscard]] ScrewParameters<T> to_screw(const DualQuaternion<T>& unit_dq) {
    DUALQUAT_ASSERT(is_unit(unit_dq), "to_screw: the dual quaternion must be unit; normalize() it");
    const Vector3<T> v = vector_part(unit_dq.real);
    const T w = unit_dq.real.w;
    const Vector3<T> t = translation(unit_dq);
    const Vector3<T> zero = {T(0), T(0), T(0)};
    if (v == zero) {
        const T angle = detail::math::atan2(T(0), w) * T(2);  // 0 for w = 1, 2 pi for w = -1
        if (t == zero) {
            return {angle, T(0), {T(0), T(0), T(1)}, zero};
        }
        const detail::Direction<T> dir = detail::unit_direction(t);
        return {angle, dir.length, dir.unit, zero};
    }
    const T s2 = dot(v, v);
    if (detail::squared_norm_in_safe_range(s2)) {
        // |v| above ~1e-154 (double): 1 / s and (w / s) t_perp are finite, one division.
        const T s = detail::math::sqrt(s2);
        const T inv_s = T(1) / s;
        const Vector3<T> l = inv_s * v;
        const T d = dot(t, l);
        const Vector3<T> m = T(0.5) * (cross(t, l) + (w * inv_s) * (t - d * l));
        // theta = 2 atan2(s, w) in [0, 2 pi], by the library's first-quadrant atan2.
        const T half = w >= T(0) ? detail::atan2_first_quadrant(s, w)
                                 : pi<T> - detail::atan2_first_quadrant(s, -w);
        return {T(2) * half, d, l, m};
    }
    // Tiny v: its squares underflow; scale first (unit_direction), and (w t_perp) / s rather
    // than (w / s) t_perp: for subnormal s the cotangent overflows, and inf * 0 would be NaN
    // where t_perp = 0.
    const detail::Direction<T> axis = detail::unit_direction(v);
    const Vector3<T>& l = axis.unit;
    const T s = axis.length;
    const T d = dot(t, l);
    const Vector3<T> t_perp = t - d * l;
    const Vector3<T> m = T(0.5) * (cross(t, l) + (w * t_perp) / s);
    return {T(2) * detail::math::atan2(s, w), d, l, m};
}

/// @brief Float <-> double of screw parameters, each member static_cast to U (see the cast()
/// of conversions.hpp).
/// @param screw the screw parameters in precision T.
/// @return the screw parameters in precision U.
template <class U, class T>
[[nodiscard]] constexpr ScrewParameters<U> cast(const ScrewParameters<T>& screw) noexcept {
    return {static_cast<U>(screw.angle), static_cast<U>(screw.distance), cast<U>(screw.direction),
            cast<U>(screw.moment)};
}

}  // namespace DUALQUAT_ABI
}  // namespace dualquat

#endif  // DUALQUAT_SCREW_HPP
