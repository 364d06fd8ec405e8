#ifndef DUALQUAT_VELOCITY_HPP
#define DUALQUAT_VELOCITY_HPP

/// @file
/// @brief Twists and the closed-form time derivatives of the four interpolators (docs/math.md
/// §10.1, §10.2); the tracks and splines built on them are in <dualquat/trajectory.hpp>.
///
/// A motion zeta(t) (body to world, x' = R x + p) has the derivative zeta'(t). Its twist:
/// - body frame: @f$ \zeta^*\dot\zeta = \tfrac12(\vec\omega_b + \varepsilon\,\vec v_b) @f$, with
///   omega_b the angular velocity and v_b the velocity of the body origin, both in body
///   coordinates;
/// - world frame: omega = R omega_b and v = R v_b = dp/dt (the velocity of the body origin in world
///   coordinates, not the spatial twist's velocity of the world origin).

#include <dualquat/config.hpp>
#include <dualquat/conversions.hpp>
#include <dualquat/dual_quaternion.hpp>
#include <dualquat/interpolation.hpp>
#include <dualquat/power.hpp>
#include <dualquat/quaternion.hpp>
#include <dualquat/vector3.hpp>

namespace dualquat {

// ------------------------------------------------------------------------------------ twists

/// @brief The velocity of a rigid motion: angular velocity and the linear velocity of the body
/// origin, both in one frame (world or body; the function that made it says which).
template <class T>
struct Twist {
    Vector3<T> angular;  ///< angular velocity, rad per unit of the curve parameter
    Vector3<T> linear;   ///< velocity of the body origin
};
using Twistf = Twist<float>;   ///< Twist in float
using Twistd = Twist<double>;  ///< Twist in double

/// @brief A pose and its derivative with respect to the curve parameter (time for tracks and
/// splines, t for the two-pose interpolators).
template <class T>
struct PoseVelocity {
    DualQuaternion<T> pose;        ///< the pose
    DualQuaternion<T> derivative;  ///< its derivative
};
using PoseVelocityf = PoseVelocity<float>;   ///< PoseVelocity in float
using PoseVelocityd = PoseVelocity<double>;  ///< PoseVelocity in double

/// @brief A pose with its first and second derivatives.
template <class T>
struct PoseAcceleration {
    DualQuaternion<T> pose;    ///< the pose
    DualQuaternion<T> first;   ///< its first derivative
    DualQuaternion<T> second;  ///< its second derivative
};
using PoseAccelerationf = PoseAcceleration<float>;   ///< PoseAcceleration in float
using PoseAccelerationd = PoseAcceleration<double>;  ///< PoseAcceleration in double

inline namespace DUALQUAT_ABI {

/// @brief The body-frame twist of a motion at a pose, docs/math.md §10.1:
/// @f[ \tfrac12(\vec\omega_b + \varepsilon\,\vec v_b) = \zeta^*\dot\zeta @f]
/// (its scalar parts are d/dt of |r|^2 / 2 and of r.d, zero on the unit manifold).
/// @pre unit_pose unit, derivative tangent to the unit manifold there.
template <class T>
[[nodiscard]] constexpr Twist<T> body_twist(const DualQuaternion<T>& unit_pose,
                                            const DualQuaternion<T>& derivative) noexcept {
    const DualQuaternion<T> xi = conjugate(unit_pose) * derivative;
    return {T(2) * vector_part(xi.real), T(2) * vector_part(xi.dual)};
}
/// body_twist() of a pose and its derivative held together.
template <class T>
[[nodiscard]] constexpr Twist<T> body_twist(const PoseVelocity<T>& m) noexcept {
    return body_twist(m.pose, m.derivative);
}

/// @brief A twist in body coordinates expressed in world coordinates: (R omega_b, R v_b).
template <class T>
[[nodiscard]] constexpr Twist<T> to_world(const DualQuaternion<T>& unit_pose,
                                          const Twist<T>& body) noexcept {
    return {rotate(unit_pose.real, body.angular), rotate(unit_pose.real, body.linear)};
}
/// @brief A twist in world coordinates expressed in body coordinates: (R^T omega, R^T v).
template <class T>
[[nodiscard]] constexpr Twist<T> to_body(const DualQuaternion<T>& unit_pose,
                                         const Twist<T>& world) noexcept {
    const Quaternion<T> ri = conjugate(unit_pose.real);
    return {rotate(ri, world.angular), rotate(ri, world.linear)};
}

/// @brief The world-frame twist: the angular velocity and dp/dt, the velocity of the body origin.
/// @f[ \vec\omega = R\,\vec\omega_b,\qquad \vec v = R\,\vec v_b = \dot{\vec p} @f]
/// @pre as body_twist().
template <class T>
[[nodiscard]] constexpr Twist<T> world_twist(const DualQuaternion<T>& unit_pose,
                                             const DualQuaternion<T>& derivative) noexcept {
    return to_world(unit_pose, body_twist(unit_pose, derivative));
}
/// world_twist() of a pose and its derivative held together.
template <class T>
[[nodiscard]] constexpr Twist<T> world_twist(const PoseVelocity<T>& m) noexcept {
    return world_twist(m.pose, m.derivative);
}

/// @brief The derivative of the pose that moves with a body twist:
/// @f$ \dot\zeta = \zeta\,\tfrac12(\vec\omega_b + \varepsilon\,\vec v_b) @f$.
template <class T>
[[nodiscard]] constexpr DualQuaternion<T> derivative_from_body_twist(
    const DualQuaternion<T>& unit_pose, const Twist<T>& body) noexcept {
    const Vector3<T> w = T(0.5) * body.angular;
    const Vector3<T> v = T(0.5) * body.linear;
    return unit_pose * DualQuaternion<T>{{T(0), w.x, w.y, w.z}, {T(0), v.x, v.y, v.z}};
}

// ------------------------------------------------------- derivatives of the interpolators

}  // namespace DUALQUAT_ABI

namespace detail {
inline namespace DUALQUAT_ABI {

template <class T>
[[nodiscard]] constexpr Quaternion<T> pure(const Vector3<T>& v) noexcept {
    return {T(0), v.x, v.y, v.z};
}

/// q (a + eps b) for a dual number a + eps b (it commutes with every dual quaternion).
template <class T>
[[nodiscard]] constexpr DualQuaternion<T> times_dual_number(const DualQuaternion<T>& q, T a,
                                                            T b) noexcept {
    return {a * q.real, a * q.dual + b * q.real};
}

/// What the derivatives of ScLERP, SEP and KenLERP need of a key pair, independent of t: the log
/// of X = A* B' (B' = +-B by the shortest-path rule; X renormalized, its defect is about the sum
/// of the inputs', which may exceed what log() accepts) and the chord p_B - p_A. The real part of
/// log X is the log of the relative rotation r_A* r_B' (log() reads only the real part for it).
/// A Track computes them once per key interval.
template <class T>
struct SegmentRates {
    DualQuaternion<T> log_x;
    Vector3<T> chord;
};

template <class T>
[[nodiscard]] SegmentRates<T> segment_rates(const DualQuaternion<T>& a,
                                            const DualQuaternion<T>& b) {
    const T sg = dot(a.real, b.real) < T(0) ? T(-1) : T(1);  // the sign rule of interpolation.hpp
    return {log(normalize(conjugate(a) * (sg * b))), translation(b) - translation(a)};
}

/// dzeta/dt of ScLERP at its value z: z log X.
template <class T>
[[nodiscard]] DualQuaternion<T> sclerp_derivative(const DualQuaternion<T>& z,
                                                  const SegmentRates<T>& k) noexcept {
    return z * k.log_x;
}

/// dzeta/dt of SEP at its value z: r' = r l (l = log Y), p' = the chord, and with
/// d = 1/2 p r: d' = 1/2 (p' r + p r') = 1/2 p' r + d l (p r l = 2 d l): no translation needed.
template <class T>
[[nodiscard]] DualQuaternion<T> seplerp_derivative(const DualQuaternion<T>& z,
                                                   const SegmentRates<T>& k) noexcept {
    const Quaternion<T>& l = k.log_x.real;
    return {z.real * l, T(0.5) * (pure(k.chord) * z.real) + z.dual * l};
}

/// dzeta/dt of KenLERP at its value z: the rotation of SEP, p' = (1 - beta) chord + beta R v_X
/// with 2 log X = omega_X + eps v_X; as for SEP d' = 1/2 p' r + d l, and 1/2 (R v) r = 1/2 r v.
template <class T>
[[nodiscard]] DualQuaternion<T> kenlerp_derivative(const DualQuaternion<T>& z,
                                                   const SegmentRates<T>& k, T beta) noexcept {
    const Quaternion<T>& l = k.log_x.real;
    const Quaternion<T> half_pdot_r =
        (T(0.5) * (T(1) - beta)) * (pure(k.chord) * z.real) + beta * (z.real * k.log_x.dual);
    return {z.real * l, half_pdot_r + z.dual * l};
}

}  // namespace DUALQUAT_ABI
}  // namespace detail

inline namespace DUALQUAT_ABI {

/// @brief ScLERP and its derivative in t, docs/math.md §10.2:
/// @f[ \zeta(t) = A X^t,\quad X = A^* B',\qquad \dot\zeta = \zeta\,\log X @f]
/// The body twist 2 log X (ScLERP's screw, (theta l, d l + theta m)) does not depend on t.
/// @pre a, b unit.
template <class T>
[[nodiscard]] PoseVelocity<T> sclerp_velocity(const DualQuaternion<T>& a,
                                              const DualQuaternion<T>& b, scalar_t<T> t) {
    DUALQUAT_ASSERT(is_unit(a) && is_unit(b), "sclerp_velocity: inputs must be unit");
    const DualQuaternion<T> z = sclerp(a, b, t);
    return {z, detail::sclerp_derivative(z, detail::segment_rates(a, b))};
}

/// @brief SEP and its derivative in t, docs/math.md §10.2:
/// @f[ r(t) = r_A Y^t,\ Y = r_A^* r_B',\quad \dot r = r\,\log Y,\qquad \dot{\vec p} = \vec p_B - \vec p_A,\qquad \dot\zeta = \dot r + \varepsilon\tfrac12(\dot{\vec p}\,r + \vec p\,\dot r) @f]
/// @pre a, b unit.
template <class T>
[[nodiscard]] PoseVelocity<T> seplerp_velocity(const DualQuaternion<T>& a,
                                               const DualQuaternion<T>& b, scalar_t<T> t) {
    DUALQUAT_ASSERT(is_unit(a) && is_unit(b), "seplerp_velocity: inputs must be unit");
    const DualQuaternion<T> z = seplerp(a, b, t);
    return {z, detail::seplerp_derivative(z, detail::segment_rates(a, b))};
}

/// @brief KenLERP and its derivative in t, docs/math.md §10.2: the rotation of SEP, and
/// @f[ \dot{\vec p} = (1 - \beta)(\vec p_B - \vec p_A) + \beta\,R(t)\,\vec v_X,\qquad 2\log X = \vec\omega_X + \varepsilon\,\vec v_X @f]
/// (R(t) v_X is the velocity of ScLERP's body origin; the rotations of the two are equal).
/// @pre a, b unit.
template <class T>
[[nodiscard]] PoseVelocity<T> kenlerp_velocity(const DualQuaternion<T>& a,
                                               const DualQuaternion<T>& b, scalar_t<T> t,
                                               scalar_t<T> beta) {
    DUALQUAT_ASSERT(is_unit(a) && is_unit(b), "kenlerp_velocity: inputs must be unit");
    const DualQuaternion<T> z = kenlerp(a, b, t, beta);
    return {z, detail::kenlerp_derivative(z, detail::segment_rates(a, b), T(beta))};
}

/// @brief DLB and its derivative in t, docs/math.md §10.2: with m = (1 - t) A + t B', its dual
/// norm n = ||m|| and zeta = m / n,
/// @f[ \dot\zeta = (\dot m - \zeta\,\dot n)\,n^{-1},\quad \dot m = B' - A,\quad \dot n = \frac{r_m\cdot\dot r_m}{|r_m|} + \varepsilon\Big(\frac{\dot r_m\cdot d_m + r_m\cdot\dot d_m}{|r_m|} - \frac{(r_m\cdot d_m)(r_m\cdot\dot r_m)}{|r_m|^3}\Big) @f]
/// @pre a, b unit.
template <class T>
[[nodiscard]] PoseVelocity<T> dlb_velocity(const DualQuaternion<T>& a, const DualQuaternion<T>& b,
                                           scalar_t<T> t) {
    DUALQUAT_ASSERT(is_unit(a) && is_unit(b), "dlb_velocity: inputs must be unit");
    const T tt = t;
    const DualQuaternion<T> bs = (dot(a.real, b.real) < T(0) ? T(-1) : T(1)) * b;
    const DualQuaternion<T> m = (T(1) - tt) * a + tt * bs;
    const DualQuaternion<T> m_dot = bs - a;
    const DualQuaternion<T> z = dlb(a, b, tt);
    // n = n0 + eps n1 and its derivative, as dual numbers.
    const T n0 = norm(m.real);
    const T inv = T(1) / n0;
    const T n1 = dot(m.real, m.dual) * inv;
    const T n0_dot = dot(m.real, m_dot.real) * inv;
    const T n1_dot = (dot(m_dot.real, m.dual) + dot(m.real, m_dot.dual)) * inv - n1 * n0_dot * inv;
    // n^-1 = 1 / n0 - eps n1 / n0^2.
    return {z, detail::times_dual_number(m_dot - detail::times_dual_number(z, n0_dot, n1_dot), inv,
                                         -n1 * inv * inv)};
}
}  // namespace DUALQUAT_ABI
}  // namespace dualquat

#endif  // DUALQUAT_VELOCITY_HPP
