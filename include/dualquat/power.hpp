#ifndef DUALQUAT_POWER_HPP
#define DUALQUAT_POWER_HPP

/// @file
/// @brief Power, exponential and logarithm of dual quaternions, without the screw axis
/// (docs/math.md §4).
///
/// The screw form (K(13): zeta^tau has parameters (tau theta, tau d, l, m)) is exact but needs
/// the axis, which does not exist for a pure translation and runs off to infinity near one.
/// The axis-free forms below are smooth there: their only singularities are removable and are
/// replaced by series (detail/series.hpp). A pure translation and the identity come out exact.

#include <cmath>

#include <dualquat/config.hpp>
#include <dualquat/conversions.hpp>
#include <dualquat/detail/fast_math.hpp>
#include <dualquat/detail/series.hpp>
#include <dualquat/dual_quaternion.hpp>
#include <dualquat/quaternion.hpp>
#include <dualquat/vector3.hpp>

namespace dualquat {

namespace detail {
inline namespace DUALQUAT_ABI {

/// X^tau for a unit X with X.real.w >= 0 (the case of every interpolator: the sign rule makes
/// the relative motion canonical). docs/math.md 4.2:
/// @f[ X^\tau = (\cos\tau\varphi,\; S\,\vec v) + \varepsilon\,(\tau S\,w_d,\; S\,\vec v_d - G\,w_d\,\vec v) @f]
template <class T>
[[nodiscard]] DualQuaternion<T> pow_nonnegative(const DualQuaternion<T>& x, T tau) noexcept {
    const Vector3<T> v = vector_part(x.real);
    const Vector3<T> vd = vector_part(x.dual);
    const T s = norm(v);
    const PowerScalars<T> k = power_scalars<true>(s, x.real.w, x.dual.w, tau);
    const Vector3<T> rv = k.S * v;
    const Vector3<T> dv = k.S * vd - k.g * v;
    // (S w_d) tau, not tau S w_d: for huge tau, S ~ tau and tau S overflows where w_d = 0.
    return {{k.c, rv.x, rv.y, rv.z}, {(k.S * x.dual.w) * tau, dv.x, dv.y, dv.z}};
}

/// The screw convention for r = -1 exactly (a full turn, v = 0): the axis is the translation's
/// direction, or z for r = -1 with t = 0 (docs/math.md §3). zeta^tau = screw (2 pi tau, tau |t|, l, 0).
/// Only the direction of the result's rotation depends on the choice, and only for non-integer
/// tau: a half of a full turn about an unknown axis has no other answer.
template <class T>
[[nodiscard]] Vector3<T> full_turn_axis(const Vector3<T>& t) noexcept {
    if (is_zero(t.x) && is_zero(t.y) && is_zero(t.z)) {
        return {T(0), T(0), T(1)};
    }
    return unit_direction(t).unit;
}

/// zeta^tau for a unit zeta with w < 0 (angle in (pi, 2 pi]): docs/math.md §7 item 8. With the
/// complement delta = pi - phi = atan2(s, -w), accurate where phi is close to pi, and
/// tau = k + f (k the nearest integer), tau phi = k pi + (f pi - tau delta): only the small
/// remainder enters sin and cos, so integer powers of a near-full turn keep their digits.
template <class T>
[[nodiscard]] DualQuaternion<T> pow_negative(const DualQuaternion<T>& z, T tau) noexcept {
    const Vector3<T> v = vector_part(z.real);
    const Vector3<T> vd = vector_part(z.dual);
    const T w = z.real.w;
    const T wd = z.dual.w;
    const T k = detail::math::round(tau);
    const T f = tau - k;  // exact
    const T sign = is_zero(detail::math::fmod(k, T(2))) ? T(1) : T(-1);
    if (detail::is_zero(v.x) && detail::is_zero(v.y) && detail::is_zero(v.z)) {
        // r = -1: the translation is t = -2 v_d; screw (2 pi, |t|, l, 0) raised to tau. Read as
        // translation() does, so that NaN in w_d (0 for unit input) reaches the result.
        const Vector3<T> t = translation(z);
        const Vector3<T> l = full_turn_axis(t);
        const T c = sign * detail::math::cos(f * pi<T>);   // cos(tau pi)
        const T sn = sign * detail::math::sin(f * pi<T>);  // sin(tau pi)
        const T h = tau * norm(t) / T(2);
        const Vector3<T> rv = sn * l;
        const Vector3<T> dv = (c * tau / T(2)) * t;
        return {{c, rv.x, rv.y, rv.z}, {-h * sn, dv.x, dv.y, dv.z}};
    }
    const Direction<T> dir = unit_direction(v);  // s without underflow
    const T s = dir.length;
    const T delta = atan2_first_quadrant(s, -w);
    const SinCos<T> trig = sincos(f * pi<T> - tau * delta);
    const T c = sign * trig.cos;
    const T sn = sign * trig.sin;
    // S v, S v_d, S w_d and g v.
    Vector3<T> sv{};
    Vector3<T> svd{};
    T swd{};
    Vector3<T> gv{};
    const T x = detail::math::fmax(T(1), detail::math::fabs(tau)) * delta;
    if (is_zero(f) && x < SeriesThreshold<T>::cancelling()) {
        // Integer tau near a full turn: S = -sign S0(delta), G = sign G0(delta) with the
        // w >= 0 series of S and G in delta (exact identity, derived in docs/math.md §7 item 8).
        // power_scalars(s, -w, ...) evaluates S0(delta) and G0(delta) w_d (as cos delta = -w).
        const PowerScalars<T> k0 = power_scalars<true>(s, -w, wd, tau);
        const T S = -sign * k0.S;
        sv = S * v;
        svd = S * vd;
        swd = S * wd;
        gv = (sign * k0.g) * v;
    } else {
        // S = sn / s overflows for a subnormal s (float r = (-1, 1e-40, 0, 0)) where S v is
        // representable: with l = v / s, S v = sn l. In the dual part S v_d - G w_d v both terms
        // grow like 1 / s and cancel along l: with v . v_d = -w w_d (r . d = 0),
        //   S (v_d . l) l - G w_d s l = -(tau c w_d / s) l,
        // so S v_d - g v = sn (v_d_perp / s) - tau c (w_d / s) l, v_d_perp = v_d - (v_d . l) l:
        // only the part of the translation off the axis is amplified (as it must: the axis of a
        // near-full turn is ill-determined), and no product with 1 / s.
        sv = sn * dir.unit;
        const Vector3<T> vd_perp = vd - dot(vd, dir.unit) * dir.unit;
        svd = sn * Vector3<T>{vd_perp.x / s, vd_perp.y / s, vd_perp.z / s};
        swd = sn * (wd / s);
        gv = (tau * c * (wd / s)) * dir.unit;
    }
    const Vector3<T> dv = svd - gv;
    return {{c, sv.x, sv.y, sv.z}, {swd * tau, dv.x, dv.y, dv.z}};
}

}  // namespace DUALQUAT_ABI
}  // namespace detail

inline namespace DUALQUAT_ABI {

/// @brief zeta^e, the power of this exact element (no sign flip), docs/math.md 4.2.
///
/// For unit zeta with screw parameters (theta, d, l, m), zeta^e has (e theta, e d, l, m): e = 1/2
/// is half of the motion, e = -1 the inverse, e = 2 the motion twice. zeta and -zeta are the same
/// transform but their powers are not: -zeta has the angle 2 pi - theta, so (-zeta)^(1/2) takes the
/// long way round. Canonicalize (w >= 0) first when the short motion is wanted; the
/// interpolators do that themselves.
/// @pre zeta unit (within Tolerance<T>::unit()).
/// @note Exact for pure translations and the identity (no division). Near a full turn
/// (theta -> 2 pi, w -> -1) a non-integer power is ill-conditioned by nature (the result's
/// translation grows like |t| / sin(theta / 2)); integer powers stay accurate. For r = -1
/// exactly the rotation axis of a non-integer power is taken along the translation (z if none).
template <class T>
[[nodiscard]] DualQuaternion<T> pow(const DualQuaternion<T>& unit_dq, scalar_t<T> e) {
    DUALQUAT_ASSERT(is_unit(unit_dq), "pow: the dual quaternion must be unit; normalize() it");
    if (unit_dq.real.w >= T(0)) {
        return detail::pow_nonnegative(unit_dq, T(e));
    }
    return detail::pow_negative(unit_dq, T(e));
}

/// @brief The logarithm of a unit dual quaternion: the pure dual vector
/// @f[ \log\zeta = \tfrac12\hat\theta\,\hat v = \tfrac\theta2\,\vec l + \varepsilon\,\tfrac12\,(d\,\vec l + \theta\,\vec m) @f]
/// returned as a dual quaternion with zero scalar parts: real = (0, omega), dual = (0, u).
/// The standard se(3) twist (angular velocity, velocity of the origin) is (2 omega, 2 u).
///
/// Axis-free (docs/math.md 4.3): phi = atan2(s, w), omega = (phi / s) v, u = (phi / s) v_d + K w_d v,
/// K = (phi w - s) / s^3, with series for small phi.
/// It is the log of this exact element (no sign flip): exp(log(zeta)) == zeta. For the principal
/// log (rotation angle <= pi, |omega| <= pi / 2) pass the w >= 0 representative.
/// @pre zeta unit.
/// @note Near w = -1 (a full turn) the log is ill-conditioned (|u| grows like |t| / sin(theta/2));
/// for r = -1 exactly it follows the screw convention of to_screw (axis along t, z if t = 0).
template <class T>
[[nodiscard]] DualQuaternion<T> log(const DualQuaternion<T>& unit_dq) {
    DUALQUAT_ASSERT(is_unit(unit_dq), "log: the dual quaternion must be unit; normalize() it");
    const Vector3<T> v = vector_part(unit_dq.real);
    const Vector3<T> vd = vector_part(unit_dq.dual);
    const T w = unit_dq.real.w;
    const T wd = unit_dq.dual.w;
    Vector3<T> omega{};
    Vector3<T> u{};
    if (w >= T(0)) {
        const T s = norm(v);
        const T phi = detail::atan2_first_quadrant(s, w);
        const T p2 = phi * phi;
        const bool small = phi < detail::SeriesThreshold<T>::small();
        const T inv_s = small ? T(0) : T(1) / s;  // phi > 0 implies s > 0
        const T a = small ? T(1) + p2 * (T(1) / T(6) + p2 * T(7) / T(360)) : phi * inv_s;
        T kwd;  // K w_d
        if (phi < detail::SeriesThreshold<T>::cancelling()) {
            kwd =
                (T(-1) / T(3) + p2 * (T(-2) / T(15) + p2 * (T(-2) / T(63) + p2 * T(-4) / T(675)))) *
                wd;
        } else {
            kwd = (phi * w - s) * inv_s * (wd * inv_s) * inv_s;  // no s^3: see power_scalars
        }
        omega = a * v;
        u = a * vd + kwd * v;
    } else if (detail::is_zero(v.x) && detail::is_zero(v.y) && detail::is_zero(v.z)) {
        // r = -1: screw (2 pi, |t|, l, 0), log = (pi l, |t| l / 2) = (pi l, t / 2).
        const Vector3<T> t = translation(unit_dq);  // -2 v_d; NaN in w_d propagates
        omega = pi<T> * detail::full_turn_axis(t);
        u = T(0.5) * t;
    } else {
        // phi in (pi/2, pi): atan2 is accurate, phi w - s has no cancellation (both terms < 0).
        const detail::Direction<T> dir = detail::unit_direction(v);
        const T s = dir.length;
        const T phi = pi<T> - detail::atan2_first_quadrant(s, -w);
        // With l = v / s: omega = phi l. In u = (phi / s) v_d + K w_d v, K = (phi w - s) / s^3,
        // both terms grow like 1 / s and cancel along l (v . v_d = -w w_d):
        //   (phi / s) (v_d . l) + K w_d s = -w_d / s,
        // so u = phi (v_d_perp / s) - (w_d / s) l, v_d_perp = v_d - (v_d . l) l; divisions, as
        // 1 / s overflows for a subnormal s.
        omega = phi * dir.unit;
        const Vector3<T> vd_perp = vd - dot(vd, dir.unit) * dir.unit;
        // cppcheck 2.10 reports phi as reassigned here (redundantAssignment); it is const.
        // cppcheck-suppress redundantAssignment
        u = phi * Vector3<T>{vd_perp.x / s, vd_perp.y / s, vd_perp.z / s} - (wd / s) * dir.unit;
    }
    return {{T(0), omega.x, omega.y, omega.z}, {T(0), u.x, u.y, u.z}};
}

/// @brief The exponential of a dual quaternion. For a pure dual vector omega + eps u (scalar parts
/// zero, as log() returns) docs/math.md 4.4, with phi = |omega|:
/// @f[ \exp(\vec\omega + \varepsilon\vec u) = (\cos\varphi,\; \operatorname{sinc}\varphi\,\vec\omega) + \varepsilon\big(-\operatorname{sinc}\varphi\,(\vec\omega\cdot\vec u),\; \operatorname{sinc}\varphi\,\vec u + c(\varphi)(\vec\omega\cdot\vec u)\,\vec\omega\big) @f]
/// c = (cos phi - sinc phi) / phi^2. The exp of any pure dual vector is a unit dual quaternion.
/// Scalar parts a + eps b (which commute with everything) multiply the result by
/// e^a (1 + eps b), so exp is defined on every dual quaternion.
template <class T>
[[nodiscard]] DualQuaternion<T> exp(const DualQuaternion<T>& a) noexcept {
    const Vector3<T> omega = vector_part(a.real);
    const Vector3<T> u = vector_part(a.dual);
    const T phi = norm(omega);
    const detail::SinCos<T> trig = detail::sincos(phi);
    const T sc = detail::sinc(phi, trig.sin);
    const T c = detail::exp_dual_factor(phi, trig.cos, sc);
    const T ou = dot(omega, u);
    const Vector3<T> rv = sc * omega;
    const Vector3<T> dv = sc * u + (c * ou) * omega;
    const DualQuaternion<T> pure = {{trig.cos, rv.x, rv.y, rv.z}, {-sc * ou, dv.x, dv.y, dv.z}};
    if (detail::is_zero(a.real.w) && detail::is_zero(a.dual.w)) {
        return pure;
    }
    const T scale = detail::math::exp(a.real.w);
    return {scale * pure.real, scale * (pure.dual + a.dual.w * pure.real)};
}

}  // namespace DUALQUAT_ABI

}  // namespace dualquat

#endif  // DUALQUAT_POWER_HPP
