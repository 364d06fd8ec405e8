#ifndef DUALQUAT_BENCH_BASELINES_HPP
#define DUALQUAT_BENCH_BASELINES_HPP

// The baselines the library's kernels are timed against, in the same binary and the same run:
//
// - textbook: Kenwright, "Dual-Quaternion Interpolation" (the article in shared/seed), transcribed
//   exactly as printed -- acos-based screw parameters (Eq. 11), the screw power (Eq. 13, i.e.
//   Eq. 10 with (t theta, t d)), ScLERP as A (A^-1 B)^t (Eq. 14), SEP as LERP + SLERP (Eq. 3)
//   with the conversions of Eqs. 1 and 2 as quaternion products -- plus the shortest-path flip
//   (ERRATA E8) so that it computes the same interpolation as ours. This is the implementation a
//   user would otherwise write. It divides by sin(theta/2) and returns NaN (or garbage) for a
//   pure translation, the identity and, in float, for relative rotations below ~5e-4 rad
//   (ERRATA E9).
// - glm: GLM 0.9.9.8's gtx/dual_quaternion (DLB = normalize(lerp(a, b, t)), which divides by
//   |r| but does not orthogonalize the dual part; product; dq * vec3), called directly in
//   bench_kernels.cpp.
//
// Written with dualquat's own types and products: the appendix product rule is the same code
// either way, so a difference in time is a difference of the algorithm, not of the product.

#include <cmath>

#include "bench_common.hpp"

namespace dqbench::textbook {

/// Eq. (11): DQ -> screw parameters, as printed (theta = 2 acos(w_r); l, d, m divide by
/// sin(theta/2); cot = cos / sin).
template <class T>
dq::ScrewParameters<T> to_screw(const DQ<T>& z) {
    const T theta = T(2) * std::acos(z.real.w);
    const T s = std::sin(theta / T(2));
    const T c = std::cos(theta / T(2));
    const dq::Vector3<T> vr = dq::vector_part(z.real);
    const dq::Vector3<T> vd = dq::vector_part(z.dual);
    const dq::Vector3<T> l = vr * (T(1) / s);
    const T d = -z.dual.w * (T(2) / s);
    const dq::Vector3<T> m = vd * (T(1) / s) - (d / T(2)) * (c / s) * l;
    return {theta, d, l, m};
}

/// Eq. (13): zeta^t = cos(t theta_hat / 2) + v_hat sin(t theta_hat / 2), expanded in dual numbers:
/// Eq. (10) with the screw (t theta, t d, l, m).
template <class T>
DQ<T> pow(const DQ<T>& z, T t) {
    const dq::ScrewParameters<T> sp = textbook::to_screw(z);
    const T half = t * sp.angle / T(2);
    const T half_d = t * sp.distance / T(2);
    const T c = std::cos(half);
    const T s = std::sin(half);
    const dq::Vector3<T> rv = s * sp.direction;
    const dq::Vector3<T> dv = s * sp.moment + (half_d * c) * sp.direction;
    return {{c, rv.x, rv.y, rv.z}, {-half_d * s, dv.x, dv.y, dv.z}};
}

/// Eq. (14) with the shortest-path flip: A (A^-1 B')^t, A^-1 = A* for a unit A.
template <class T>
DQ<T> sclerp(const DQ<T>& a, const DQ<T>& b, T t) {
    const DQ<T> bn = dq::dot(a.real, b.real) < T(0) ? -b : b;
    return a * textbook::pow(dq::conjugate(a) * bn, t);
}

/// Eq. (3): SLERP(q0, q1, t) = q0 (q0* q1')^t; the power by angle and axis, as Eqs. (11) and (13)
/// do for the real part.
template <class T>
dq::Quaternion<T> slerp(const dq::Quaternion<T>& q0, const dq::Quaternion<T>& q1, T t) {
    const dq::Quaternion<T> q1n = dq::dot(q0, q1) < T(0) ? -q1 : q1;
    const dq::Quaternion<T> x = dq::conjugate(q0) * q1n;
    const T theta = T(2) * std::acos(x.w);
    const dq::Vector3<T> l = dq::vector_part(x) * (T(1) / std::sin(theta / T(2)));
    const T half = t * theta / T(2);
    const T s = std::sin(half);
    return q0 * dq::Quaternion<T>{std::cos(half), s * l.x, s * l.y, s * l.z};
}

/// Eq. (2): q_t = (2 q_d) q_r^*, t = its vector part.
template <class T>
dq::Vector3<T> translation(const DQ<T>& z) {
    const dq::Quaternion<T> qt = (T(2) * z.dual) * dq::conjugate(z.real);
    return dq::vector_part(qt);
}

/// Eq. (1): q_d = 1/2 q_t q_r with q_t = (0, t) -- in the order of ERRATA E1 (the printed
/// 1/2 q_r q_t is the same product with the factors swapped, at the same cost).
template <class T>
DQ<T> from_rotation_translation(const dq::Quaternion<T>& r, const dq::Vector3<T>& t) {
    const dq::Quaternion<T> qt = {T(0), t.x, t.y, t.z};
    return {r, (qt * r) * T(0.5)};
}

/// SEP(LERP), Eq. (3): extract (Eq. 2), LERP the translations, SLERP the rotations, rebuild
/// (Eq. 1).
template <class T>
DQ<T> sep(const DQ<T>& a, const DQ<T>& b, T t) {
    const dq::Vector3<T> p = (T(1) - t) * textbook::translation(a) + t * textbook::translation(b);
    return textbook::from_rotation_translation(textbook::slerp(a.real, b.real, t), p);
}

}  // namespace dqbench::textbook

#endif  // DUALQUAT_BENCH_BASELINES_HPP
