#ifndef DUALQUAT_INTERPOLATION_HPP
#define DUALQUAT_INTERPOLATION_HPP

/// @file
/// @brief The four interpolators of Kenwright's "Dual-Quaternion Interpolation" (SEP, DLB,
/// ScLERP, KenLERP) and the quaternion SLERP they share, as corrected in MATH.md §5.
///
/// Common rules:
/// - shortest path: if r_A . r_B < 0, B is replaced by -B (the same pose); when the dot is exactly
///   0 (relative rotation exactly pi, the direction is ambiguous) B is kept. The same rule in every
///   interpolator, so their rotation parts agree. (The article has no sign test: ERRATA E8.)
/// - t outside [0, 1] extrapolates; it is not clamped and not checked.
/// - inputs are unit (checked by DUALQUAT_ASSERT within Tolerance<T>::unit()); the output error
///   grows by about the inputs' unit defect.
///
/// | interpolator | endpoints | constant speed | left-inv. | right-inv. | cost |
/// |---|---|---|---|---|---|
/// | seplerp | exact | yes (angle; origin moves on the chord) | yes | no (depends on body origin) | 1 atan2 + sincos |
/// | dlb     | exact | no | yes | yes | no transcendental |
/// | sclerp  | exact | yes (constant twist) | yes | yes | 1 atan2 + sincos |
/// | kenlerp | exact | only for beta = 1 | yes | only for beta = 1 | sclerp + a blend |

#include <dualquat/config.hpp>
#include <dualquat/conversions.hpp>
#include <dualquat/detail/series.hpp>
#include <dualquat/dual_quaternion.hpp>
#include <dualquat/power.hpp>
#include <dualquat/quaternion.hpp>
#include <dualquat/vector3.hpp>

namespace dualquat {

namespace detail {

/// The rotation part of X^tau for a unit quaternion X with w >= 0: (cos tau phi, S v).
/// Written with the same scalars as pow_nonnegative(), so that the real part of sclerp and
/// slerp agree bit for bit.
template <class T>
[[nodiscard]] Quaternion<T> rotation_pow_nonnegative(const Quaternion<T>& x, T tau) noexcept {
    const Vector3<T> v = vector_part(x);
    const PowerScalars<T> k = power_scalars<false>(norm(v), x.w, T(0), tau);
    return {k.c, k.S * v.x, k.S * v.y, k.S * v.z};
}

/// The shortest-path rule: B is replaced by -B when r_A . r_B < 0 (not when it is 0 or NaN).
template <class T>
[[nodiscard]] constexpr bool needs_flip(const Quaternion<T>& ra, const Quaternion<T>& rb) noexcept {
    return dot(ra, rb) < T(0);
}

}  // namespace detail

/// @brief Spherical linear interpolation of unit quaternions along the shortest arc:
/// @f[ \mathrm{SLERP}(q_0, q_1, t) = q_0\,(q_0^* q_1')^t,\qquad q_1' = \pm q_1,\ q_0\cdot q_1' \ge 0 @f]
/// (Shoemake 1985), the power by atan2 and the S of MATH.md 4.2: no acos, no division by
/// sin(angle), exact for equal inputs and for t = 0.
/// @pre q0, q1 unit.
template <class T>
[[nodiscard]] Quaternion<T> slerp(const Quaternion<T>& q0, const Quaternion<T>& q1,
                                  detail::type_identity_t<T> t) {
    DUALQUAT_ASSERT(std::fabs(dot(q0, q0) - T(1)) <= Tolerance<T>::unit() &&
                        std::fabs(dot(q1, q1) - T(1)) <= Tolerance<T>::unit(),
                    "slerp: the quaternions must be unit; normalize() them");
    const Quaternion<T> q1n = detail::needs_flip(q0, q1) ? -q1 : q1;
    return q0 * detail::rotation_pow_nonnegative(conjugate(q0) * q1n, t);
}

/// @brief SEP: the translation interpolated linearly, the rotation by SLERP, then recombined
/// (K(3)):
/// @f[ r(t) = \mathrm{SLERP}(r_A, r_B, t),\quad \vec t(t) = (1 - t)\,\vec t_A + t\,\vec t_B,\quad \zeta = r + \varepsilon\tfrac12\,\vec t\,r @f]
/// The body origin moves on the straight chord at constant speed while the body turns at constant
/// angular speed. Left-invariant (a change of world frame commutes with it), not right-invariant
/// (the result depends on which body point is the origin).
/// @pre a, b unit.
template <class T>
[[nodiscard]] DualQuaternion<T> seplerp(const DualQuaternion<T>& a, const DualQuaternion<T>& b,
                                        detail::type_identity_t<T> t) {
    DUALQUAT_ASSERT(is_unit(a) && is_unit(b), "seplerp: inputs must be unit; normalize() them");
    const Quaternion<T> rb = detail::needs_flip(a.real, b.real) ? -b.real : b.real;
    const Quaternion<T> r = a.real * detail::rotation_pow_nonnegative(conjugate(a.real) * rb, t);
    const Vector3<T> p = (T(1) - t) * translation(a) + t * translation(b);
    return from_rotation_translation(r, p);
}

/// @brief DLB, dual-quaternion linear blending (Kavan et al., "Geometric skinning with
/// approximate dual quaternion blending", 2008), normalized with the dual-number norm:
/// @f[ \mathrm{DLB}(A, B, t) = \operatorname{normalize}\big((1 - t)\,A + t\,B'\big) @f]
/// Bi-invariant and cheap (no transcendental function), on the same screw axis as ScLERP but
/// not at constant speed (for a 120 degree turn it is 27.8 degrees at t = 1/4, not 30).
/// With the sign rule |r|^2 = 1 - 2 t (1 - t)(1 - r_A . r_B') >= 1/2 on [0, 1] and >= 1 outside,
/// so it is never singular; outside [0, 1] it saturates (do not extrapolate with DLB).
/// The article's Eq. (4) divides by zeta zeta*, which is not the norm (ERRATA E3, E4).
/// @pre a, b unit.
template <class T>
[[nodiscard]] DualQuaternion<T> dlb(const DualQuaternion<T>& a, const DualQuaternion<T>& b,
                                    detail::type_identity_t<T> t) {
    DUALQUAT_ASSERT(is_unit(a) && is_unit(b), "dlb: inputs must be unit; normalize() them");
    const T tb = detail::needs_flip(a.real, b.real) ? -t : t;
    return detail::normalize_nonzero((T(1) - t) * a + tb * b);
}

/// @brief ScLERP, screw linear interpolation (Kavan et al., "Dual quaternions for rigid
/// transformation blending", 2006; the article's Eq. (14) — its Eq. (5) is constant, ERRATA E5):
/// @f[ \mathrm{ScLERP}(A, B, t) = A\,(A^* B')^t @f]
/// The body moves along the screw from A to B at constant twist: constant angular speed and
/// constant speed along the axis. Bi-invariant; symmetric: sclerp(A, B, t) == sclerp(B, A, 1 - t).
/// Its rotation part is slerp(r_A, r_B, t). Accurate for every relative angle, including 0,
/// tiny (no fallback that freezes the rotation) and near pi.
/// @pre a, b unit.
/// @note For a relative rotation of exactly pi the direction is ambiguous (B is kept); near pi a
/// tiny change of B can flip it.
template <class T>
[[nodiscard]] DualQuaternion<T> sclerp(const DualQuaternion<T>& a, const DualQuaternion<T>& b,
                                       detail::type_identity_t<T> t) {
    DUALQUAT_ASSERT(is_unit(a) && is_unit(b), "sclerp: inputs must be unit; normalize() them");
    const DualQuaternion<T> bn = detail::needs_flip(a.real, b.real) ? -b : b;
    return a * detail::pow_nonnegative(conjugate(a) * bn, t);
}

/// @brief KenLERP (Kenwright): SEP and ScLERP blended by a bias beta, as the article's prose
/// describes it (its Eq. (6) as printed gives ScLERP at beta = 0: ERRATA E6, E7), MATH.md 5.4:
/// @f[ r(t) = \mathrm{SLERP}(r_A, r_B, t),\quad \vec t(t) = (1 - \beta)\,\vec t_{SEP}(t) + \beta\,\vec t_{ScLERP}(t),\quad \zeta = r + \varepsilon\tfrac12\,\vec t\,r @f]
/// beta = 0 is SEP (decoupled), beta = 1 is ScLERP (coupled); beta in (0, 1) runs between the
/// chord and the helical arc, beta > 1 pushes the path beyond the arc (the sideways bulge is beta
/// times the sagitta 2 |m| sin^2(theta / 4)), beta < 0 bends it the other way. The rotation is the
/// same for every beta (the rotation parts of SEP and ScLERP are equal), endpoints are exact for
/// every beta, and it is left-invariant; for beta != 1 not of constant speed and not
/// right-invariant.
/// @pre a, b unit.
template <class T>
[[nodiscard]] DualQuaternion<T> kenlerp(const DualQuaternion<T>& a, const DualQuaternion<T>& b,
                                        detail::type_identity_t<T> t,
                                        detail::type_identity_t<T> beta) {
    DUALQUAT_ASSERT(is_unit(a) && is_unit(b), "kenlerp: inputs must be unit; normalize() them");
    const DualQuaternion<T> bn = detail::needs_flip(a.real, b.real) ? -b : b;
    const DualQuaternion<T> screw = a * detail::pow_nonnegative(conjugate(a) * bn, t);
    const Vector3<T> chord = (T(1) - t) * translation(a) + t * translation(b);
    const Vector3<T> p = (T(1) - beta) * chord + beta * translation(screw);
    return from_rotation_translation(screw.real, p);
}

}  // namespace dualquat

#endif  // DUALQUAT_INTERPOLATION_HPP
