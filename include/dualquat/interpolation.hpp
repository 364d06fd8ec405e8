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
#include <dualquat/detail/fast_math.hpp>
#include <dualquat/detail/series.hpp>
#include <dualquat/dual_quaternion.hpp>
#include <dualquat/power.hpp>
#include <dualquat/quaternion.hpp>
#include <dualquat/vector3.hpp>

namespace dualquat {

namespace detail {

/// The shortest-path rule as a factor: -1 when r_A . r_B < 0, else +1 (0 and NaN keep B).
template <class T>
[[nodiscard]] constexpr T shortest_path_sign(T dot_ab) noexcept {
    return dot_ab < T(0) ? T(-1) : T(1);
}

/// A pose in SIMD registers (detail/quat_simd.hpp).
template <class T>
struct PoseRegs {
    qs::Quat<T> r, d;
};
template <class T>
[[nodiscard]] DUALQUAT_INLINE PoseRegs<T> load(const DualQuaternion<T>& z) noexcept {
    return {qs::load(z.real), qs::load(z.dual)};
}

/// The power of the relative motion, applied to A, without forming X = A* B or the product
/// A X^tau. For unit A and B, with w = r_A . r_B = X.real.w and w_d = r_A . d_B + d_A . r_B =
/// X.dual.w, the products collapse (r_A r_A* = 1 and r_A d_A* + d_A r_A* = 2 r_A . d_A = 0):
///   Q1 = r_B - w r_A                      = r_A (0, v_X),          |Q1| = |v_X| = s,
///   Q2 = d_B - w d_A + (tau - 1) w_d r_A  = r_A (tau w_dX, v_dX) + d_A (0, v_X).
/// The shortest-path sign sg folds into the scalars ((sg X)^tau has the scalar |w| and the same
/// G w_d v), so no branch and no negated copy of B:
///   A (sg X)^tau = (c r_A + S Q1) + eps (c d_A + S Q2 - g Q1),
///   c = cos(tau phi), S = sg sin(tau phi) / s, g = G(|w|) w_d, phi = atan2(s, |w|).
/// In three stages: screw_prepare (w, Q1, s, w_d), screw_scalars (c, S, g: atan2, sincos and the
/// series), screw_step (the rest). The scalar functions run them in a row (Q1, Q2 and the rest
/// are computed while atan2 and sincos run); the batch functions run each stage over a block of
/// elements, the second one in SIMD lanes (batch.hpp).
template <class T>
struct ScrewPrep {
    qs::Scalar<T> w;
    qs::Quat<T> q1;
    T s, wd;  // |Q1|; w_d (0 without the dual part)
};

template <bool WithDual, class T>
[[nodiscard]] DUALQUAT_INLINE ScrewPrep<T> screw_prepare(const PoseRegs<T>& a,
                                                         const PoseRegs<T>& b) noexcept {
    const qs::Scalar<T> w = qs::dot(a.r, b.r);
    const qs::Quat<T> q1 = b.r - w * a.r;
    return {w, q1, qs::value(qs::sqrt(qs::dot(q1, q1))),
            WithDual ? qs::value(qs::dot2(a.r, b.d, a.d, b.r)) : T(0)};
}

/// Half the SEP translation, 1/2 ((1 - t) t_A + t t_B) (the same for B and -B), in the lanes
/// x, y, z: 1/2 t is the vector part of d r* (MATH.md §1).
template <class T>
[[nodiscard]] DUALQUAT_INLINE qs::Quat<T> half_chord(const PoseRegs<T>& a, const PoseRegs<T>& b,
                                                     T t) noexcept {
    return qs::splat(T(1) - t) * qs::half_translation(a.r, a.d) +
           qs::splat(t) * qs::half_translation(b.r, b.d);
}

/// c, S, g of the power, the shortest-path sign folded into S.
template <bool WithDual, class T>
[[nodiscard]] DUALQUAT_INLINE PowerScalars<T> screw_scalars(const ScrewPrep<T>& p, T t) noexcept {
    const T w = qs::value(p.w);
    PowerScalars<T> k = power_scalars<WithDual>(p.s, std::fabs(w), p.wd, t);
    k.S = shortest_path_sign(w) * k.S;
    return k;
}

template <class T>
struct ScrewStep {
    qs::Quat<T> real, q1, q2;  // the rotation of the result; Q1; Q2 (when asked for)
    qs::Scalar<T> c, S, g;
};

template <bool WithDual, class T>
[[nodiscard]] DUALQUAT_INLINE ScrewStep<T> screw_step(const PoseRegs<T>& a, const PoseRegs<T>& b,
                                                      const ScrewPrep<T>& p,
                                                      const PowerScalars<T>& k, T t) noexcept {
    const qs::Scalar<T> c = qs::splat(k.c);
    const qs::Scalar<T> S = qs::splat(k.S);
    ScrewStep<T> step{c * a.r + S * p.q1, p.q1, {}, c, S, qs::splat(k.g)};
    if constexpr (WithDual) {
        step.q2 = b.d - p.w * a.d + qs::splat((t - T(1)) * p.wd) * a.r;
    }
    return step;
}

/// The dual part of A (sg X)^tau from a screw_step<true>: c d_A + S Q2 - g Q1.
template <class T>
[[nodiscard]] DUALQUAT_INLINE qs::Quat<T> screw_dual(const PoseRegs<T>& a,
                                                     const ScrewStep<T>& step) noexcept {
    return step.c * a.d + step.S * step.q2 - step.g * step.q1;
}

/// The interpolators that raise the relative motion to a power, as their last stage
/// (finish: from the prepared values and c, S, g to the result), whether they need w_d, and what
/// else they form from the inputs alone (early: SEP's chord), before the transcendental stage:
/// x86 GCC does not reorder before register allocation, and the chord's one quaternion live
/// across the chain instead of both dual parts made SEP 14 % (float) and 16 % (double) faster.
struct NoEarly {};
struct SclerpKernel {
    static constexpr bool with_dual = true;
    template <class T>
    [[nodiscard]] DUALQUAT_INLINE NoEarly early(const PoseRegs<T>&, const PoseRegs<T>&,
                                                T) const noexcept {
        return {};
    }
    template <class T>
    [[nodiscard]] DUALQUAT_INLINE DualQuaternion<T> finish(const PoseRegs<T>& a,
                                                           const PoseRegs<T>& b,
                                                           const ScrewPrep<T>& p,
                                                           const PowerScalars<T>& k, T t,
                                                           NoEarly) const noexcept {
        const ScrewStep<T> step = screw_step<true>(a, b, p, k, t);
        return {qs::store(step.real), qs::store(screw_dual(a, step))};
    }
};

/// early() of the kernels that blend the chord: half_chord.
struct ChordEarly {
    template <class T>
    [[nodiscard]] DUALQUAT_INLINE qs::Quat<T> early(const PoseRegs<T>& a, const PoseRegs<T>& b,
                                                    T t) const noexcept {
        return half_chord(a, b, t);
    }
};

struct SeplerpKernel : ChordEarly {
    static constexpr bool with_dual = false;
    template <class T>
    [[nodiscard]] DUALQUAT_INLINE DualQuaternion<T> finish(const PoseRegs<T>& a,
                                                           const PoseRegs<T>& b,
                                                           const ScrewPrep<T>& p,
                                                           const PowerScalars<T>& k, T t,
                                                           const qs::Quat<T>& h) const noexcept {
        const ScrewStep<T> step = screw_step<false>(a, b, p, k, t);
        // 1/2 t r with the rotation of the result (d = 1/2 t r).
        return {qs::store(step.real), qs::store(qs::pure_times(h, step.real))};
    }
};

template <class T>
struct KenlerpKernel : ChordEarly {
    static constexpr bool with_dual = true;
    T beta;
    [[nodiscard]] DUALQUAT_INLINE DualQuaternion<T> finish(const PoseRegs<T>& a,
                                                           const PoseRegs<T>& b,
                                                           const ScrewPrep<T>& p,
                                                           const PowerScalars<T>& k, T t,
                                                           const qs::Quat<T>& h) const noexcept {
        const ScrewStep<T> step = screw_step<true>(a, b, p, k, t);
        // The rotation is shared, so the dual parts blend like the translations:
        // 1/2 ((1 - beta) t_SEP + beta t_ScLERP) r = (1 - beta) 1/2 t_SEP r + beta d_ScLERP.
        const qs::Quat<T> d_screw = screw_dual(a, step);
        const qs::Quat<T> d_chord = qs::pure_times(h, step.real);
        // d_chord is perpendicular to r; d_screw carries the inputs' unit defect r . d, with a
        // weight below 1, and beta > 1 would amplify it call after call (a = kenlerp(a, b, t, 2)
        // repeated drifted off the unit manifold by x1.6 a call). Its part along r carries no
        // transform (MATH.md §2): remove it.
        const qs::Scalar<T> screw_weight = qs::splat(beta);
        const qs::Scalar<T> drift = screw_weight * qs::dot(step.real, d_screw);
        return {qs::store(step.real), qs::store(qs::splat(T(1) - beta) * d_chord +
                                                screw_weight * d_screw - drift * step.real)};
    }
};

/// dlb() without its precondition check.
template <class T>
[[nodiscard]] DUALQUAT_INLINE DualQuaternion<T> dlb_kernel(const DualQuaternion<T>& a,
                                                           const DualQuaternion<T>& b,
                                                           T t) noexcept {
    const PoseRegs<T> ra = load(a);
    const PoseRegs<T> rb = load(b);
    const qs::Scalar<T> ta = qs::splat(T(1) - t);
    const qs::Scalar<T> tb = qs::splat(shortest_path_sign(qs::value(qs::dot(ra.r, rb.r))) * t);
    return normalize_nonzero(ta * ra.r + tb * rb.r, ta * ra.d + tb * rb.d);
}

/// The three stages in a row, for one pair.
template <class Kernel, class T>
[[nodiscard]] DUALQUAT_INLINE DualQuaternion<T> screw_interpolate(const Kernel& kernel,
                                                                  const DualQuaternion<T>& a,
                                                                  const DualQuaternion<T>& b,
                                                                  T t) noexcept {
    const PoseRegs<T> ra = load(a);
    const PoseRegs<T> rb = load(b);
    const ScrewPrep<T> p = screw_prepare<Kernel::with_dual>(ra, rb);
    const auto e = kernel.early(ra, rb, t);
    return kernel.finish(ra, rb, p, screw_scalars<Kernel::with_dual>(p, t), t, e);
}

}  // namespace detail

/// @brief Spherical linear interpolation of unit quaternions along the shortest arc:
/// @f[ \mathrm{SLERP}(q_0, q_1, t) = q_0\,(q_0^* q_1')^t,\qquad q_1' = \pm q_1,\ q_0\cdot q_1' \ge 0 @f]
/// (Shoemake 1985), the power by atan2 and the S of MATH.md 4.2: no acos, no division by
/// sin(angle), exact for equal inputs and for t = 0.
/// @pre q0, q1 unit.
template <class T>
[[nodiscard]] Quaternion<T> slerp(const Quaternion<T>& q0, const Quaternion<T>& q1, scalar_t<T> t) {
    DUALQUAT_ASSERT(std::fabs(dot(q0, q0) - T(1)) <= Tolerance<T>::unit() &&
                        std::fabs(dot(q1, q1) - T(1)) <= Tolerance<T>::unit(),
                    "slerp: the quaternions must be unit; normalize() them");
    // q0 (q0* q1')^t = c q0 + S (q1 - w q0): detail::screw_step with the dual parts left out.
    const detail::PoseRegs<T> a = {detail::qs::load(q0), {}};
    const detail::PoseRegs<T> b = {detail::qs::load(q1), {}};
    const detail::ScrewPrep<T> p = detail::screw_prepare<false>(a, b);
    const detail::PowerScalars<T> k = detail::screw_scalars<false>(p, T(t));
    return detail::qs::store(detail::screw_step<false>(a, b, p, k, T(t)).real);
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
                                        scalar_t<T> t) {
    DUALQUAT_ASSERT(is_unit(a) && is_unit(b), "seplerp: inputs must be unit; normalize() them");
    return detail::screw_interpolate(detail::SeplerpKernel{}, a, b, T(t));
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
                                    scalar_t<T> t) {
    DUALQUAT_ASSERT(is_unit(a) && is_unit(b), "dlb: inputs must be unit; normalize() them");
    return detail::dlb_kernel(a, b, T(t));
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
/// @note The result's r . d carries the rounding of the inputs' translations, about
/// eps max(|t_A|, |t_B|), and is_unit() weighs it against the result's own translation: from
/// far poses to one near the origin in float (max |t| above ~700) a debug build's precondition
/// check on the next call may reject it; normalize() such a result first. (Removing it always
/// costs 12-25 % of a sclerp; dlb, kenlerp and seplerp do not have this limit.)
template <class T>
[[nodiscard]] DualQuaternion<T> sclerp(const DualQuaternion<T>& a, const DualQuaternion<T>& b,
                                       scalar_t<T> t) {
    DUALQUAT_ASSERT(is_unit(a) && is_unit(b), "sclerp: inputs must be unit; normalize() them");
    return detail::screw_interpolate(detail::SclerpKernel{}, a, b, T(t));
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
                                        scalar_t<T> t, scalar_t<T> beta) {
    DUALQUAT_ASSERT(is_unit(a) && is_unit(b), "kenlerp: inputs must be unit; normalize() them");
    return detail::screw_interpolate(detail::KenlerpKernel<T>{{}, beta}, a, b, T(t));
}

}  // namespace dualquat

#endif  // DUALQUAT_INTERPOLATION_HPP
