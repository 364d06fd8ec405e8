#ifndef DUALQUAT_INTERPOLATION_HPP
#define DUALQUAT_INTERPOLATION_HPP

/// @file
/// @brief The four interpolators of Kenwright's "Dual-Quaternion Interpolation" (SEP, DLB,
/// ScLERP, KenLERP) and the quaternion SLERP they share, as corrected in docs/math.md §5.
///
/// Common rules:
/// - shortest path: if r_A . r_B < 0, B is replaced by -B (the same pose); when the dot is exactly
///   0 (relative rotation exactly pi, the direction is ambiguous) B is kept. The same rule in every
///   interpolator, so their rotation parts agree. (The article has no sign test: docs/errata.md E8.)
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
#include <dualquat/detail/quaternion_registers.hpp>
#include <dualquat/detail/series.hpp>
#include <dualquat/detail/simd.hpp>
#include <dualquat/dual_quaternion.hpp>
#include <dualquat/quaternion.hpp>

namespace dualquat {

namespace detail {
inline namespace DUALQUAT_ABI {

// The kernels of the interpolators, written once over a quaternion shape Q (quaternion.hpp): the
// scalar functions below run them on one pose in registers, the batch functions (batch.hpp) on
// one pose per SIMD lane. S is the shape's scalar, L its lane type (T, or a pack), t an L.

/// The power of the relative motion, applied to A, without forming X = A* B or the product
/// A X^tau (docs/math.md §5.3). For unit A and B, with w = r_A . r_B = X.real.w and
/// w_d = r_A . d_B + d_A . r_B = X.dual.w, the products collapse (r_A r_A* = 1 and
/// r_A d_A* + d_A r_A* = 2 r_A . d_A = 0):
///   Q1 = r_B - w r_A                      = r_A (0, v_X),          |Q1| = |v_X| = s,
///   Q2 = d_B - w d_A + (tau - 1) w_d r_A  = r_A (tau w_dX, v_dX) + d_A (0, v_X).
/// The shortest-path sign sg folds into the scalars ((sg X)^tau has the scalar |w| and the same
/// G w_d v), so no branch and no negated copy of B:
///   A (sg X)^tau = (c r_A + S Q1) + eps (c d_A + S Q2 - g Q1),
///   c = cos(tau phi), S = sg sin(tau phi) / s, g = G(|w|) w_d, phi = atan2(s, |w|).
/// In three stages: screw_prepare (w, Q1, s, w_d), screw_scalars (c, S, g: atan2, sincos and the
/// series, series.hpp), and the kernel's finish (the rest).
template <class Q>
struct ScrewPrep {
    shape_scalar_t<Q> w;
    Q q1;
    shape_lanes_t<Q> s, wd;  // |Q1|; w_d (0 without the dual part)
};

/// d without its component along r, in the lanes of `where` (elsewhere d exactly).
template <class Q, class M>
[[nodiscard]] DUALQUAT_INLINE Q remove_along(const Q& r, const Q& d, const M& where) noexcept {
    using L = shape_lanes_t<Q>;
    return d - (from_lanes<Q>(simd::flag<L>(where)) * (dot4(r, d) / dot4(r, r))) * r;
}

/// Q1 = r_B - w r_A, w = r_A . r_B.
template <class Q, class L>
[[nodiscard]] DUALQUAT_INLINE Q screw_q1(const Pose<Q>& a, const Pose<Q>& b,
                                         const shape_scalar_t<Q>& w, const L& t) noexcept {
    using T = simd::value_t<L>;
    Q q1 = b.r - w * a.r;
    // r_B - w r_A is r_A (0, v_X) for a unit r_A, perpendicular to it. A unit defect
    // e = 1 - |r_A|^2 (inside the precondition's tolerance) leaves w e r_A in it, and rounding
    // about eps r_A: a component along r_A that the power multiplies by about tau. For t in
    // [0, 1] it keeps the result's norm between |r_A| and |r_B| (a defect shrinks call after
    // call); extrapolating it grows with |t| (float slerp(r, r, 1e4) was 1.2e-3 off the unit
    // sphere). Beyond |t| = 2 it is removed, so the output keeps the input's defect.
    const auto far = simd::abs(t) > T(2);
    if (simd::any(far)) {
        q1 = remove_along(a.r, q1, far);
    }
    return q1;  // one named result, built in place (a copy of a pack quaternion is a memcpy call)
}

template <bool WithDual, class Q, class L>
[[nodiscard]] DUALQUAT_INLINE ScrewPrep<Q> screw_prepare(const Pose<Q>& a, const Pose<Q>& b,
                                                         const L& t) noexcept {
    using T = simd::value_t<L>;
    const shape_scalar_t<Q> w = dot4(a.r, b.r);
    ScrewPrep<Q> p{w, screw_q1(a, b, w, t), {}, {}};  // Q1 built in its place
    p.s = to_lanes<Q>(shape_sqrt(dot4(p.q1, p.q1)));
    p.wd = WithDual ? to_lanes<Q>(dot4_sum(a.r, b.d, a.d, b.r)) : simd::splat<L>(T(0));
    return p;
}

/// c, S, g of the power, the shortest-path sign folded into S: B is replaced by -B where
/// r_A . r_B < 0 (0 and NaN keep B).
template <bool WithDual, class Q, class L = shape_lanes_t<Q>>
[[nodiscard]] DUALQUAT_INLINE PowerScalars<L> screw_scalars(const ScrewPrep<Q>& p,
                                                            const L& t) noexcept {
    const L w = to_lanes<Q>(p.w);
    PowerScalars<L> k = power_scalars<WithDual>(p.s, simd::abs(w), p.wd, t);
    k.S = simd::negate_where(w < simd::value_t<L>(0), k.S);
    return k;
}

/// The rotation of the result, c r_A + S Q1.
template <class Q, class L>
[[nodiscard]] DUALQUAT_INLINE Q screw_real(const Pose<Q>& a, const ScrewPrep<Q>& p,
                                           const PowerScalars<L>& k) noexcept {
    return from_lanes<Q>(k.c) * a.r + from_lanes<Q>(k.S) * p.q1;
}

/// The dual part of the result, c d_A + S Q2 - g Q1.
template <class Q, class L>
[[nodiscard]] DUALQUAT_INLINE Q screw_dual(const Pose<Q>& a, const Pose<Q>& b,
                                           const ScrewPrep<Q>& p, const PowerScalars<L>& k,
                                           const L& t) noexcept {
    using T = simd::value_t<L>;
    const Q q2 = b.d - p.w * a.d + from_lanes<Q>((t - T(1)) * p.wd) * a.r;
    return (from_lanes<Q>(k.c) * a.d + from_lanes<Q>(k.S) * q2) - from_lanes<Q>(k.g) * p.q1;
}

/// Extrapolation multiplies the rounding of the inputs' r . d by about |t| (a float sclerp of
/// two poses 1 apart at t = 1e4: r . d = 6e-4 relative, rejected by the next call's
/// precondition). Beyond |t| = 2 the component along r, which carries no transform
/// (docs/math.md §2), is removed, in two passes as in normalize(): the part along r grows like
/// t^2 w_d, w_d the rounding of the inputs' r . d (4.8e6 for float poses 2e5 from the origin at
/// t = 3.5e4), and one pass leaves eps times it (r . d = 0.4, 1e-5 relative; the second pass
/// leaves eps |d|).
/// In place: d is the result's dual part (a copy of a pack quaternion is a memcpy call).
template <class Q, class L>
DUALQUAT_INLINE void remove_extrapolation_drift(const Q& r, Q& d, const L& t) noexcept {
    const auto far = simd::abs(t) > simd::value_t<L>(2);
    if (simd::any(far)) {
        Q once = remove_along(r, d, far);
        shape_opaque(once);  // -ffast-math would fold the second pass into the first
        d = remove_along(r, once, far);
    }
}

/// Half the SEP translation, 1/2 ((1 - t) t_A + t t_B) (the same for B and -B), in the
/// components x, y, z: 1/2 t is the vector part of d r* (docs/math.md §1).
template <class Q, class L>
[[nodiscard]] DUALQUAT_INLINE Q half_chord(const Pose<Q>& a, const Pose<Q>& b,
                                           const L& t) noexcept {
    using T = simd::value_t<L>;
    return from_lanes<Q>(T(1) - t) * half_translation(a.r, a.d) +
           from_lanes<Q>(t) * half_translation(b.r, b.d);
}

/// The interpolators that raise the relative motion to a power: whether they need w_d, what they
/// form from the inputs alone before the transcendental stage (early: SEP's chord; the scalar
/// compilers do not move it there themselves, and the one quaternion live across the chain
/// instead of both dual parts is the faster), and finish: from the prepared values and c, S, g
/// to the result.
struct NoEarly {};
struct SclerpKernel {
    static constexpr bool with_dual = true;
    static constexpr bool with_phi = false;  // finish() reads PowerScalars' phi and sin_tp
    template <class Q, class L>
    [[nodiscard]] DUALQUAT_INLINE NoEarly early(const Pose<Q>&, const Pose<Q>&,
                                                const L&) const noexcept {
        return {};
    }
    /// ScLERP, docs/math.md §5.3: A (A* B')^t.
    template <class Q, class L>
    [[nodiscard]] DUALQUAT_INLINE Pose<Q> finish(const Pose<Q>& a, const Pose<Q>& b,
                                                 const ScrewPrep<Q>& p, const PowerScalars<L>& k,
                                                 const L& t, NoEarly) const noexcept {
        Pose<Q> z{screw_real(a, p, k), screw_dual(a, b, p, k, t)};
        remove_extrapolation_drift(z.r, z.d, t);
        return z;
    }
};

/// early() of the kernels that blend the chord: half_chord.
struct ChordEarly {
    template <class Q, class L>
    [[nodiscard]] DUALQUAT_INLINE Q early(const Pose<Q>& a, const Pose<Q>& b,
                                          const L& t) const noexcept {
        return half_chord(a, b, t);
    }
};

struct SeplerpKernel : ChordEarly {
    static constexpr bool with_dual = false;
    static constexpr bool with_phi = false;
    /// SEP, docs/math.md §5.1: the rotation of ScLERP, the chord's translation h = 1/2 t:
    /// d = (0, h) r.
    template <class Q, class L>
    [[nodiscard]] DUALQUAT_INLINE Pose<Q> finish(const Pose<Q>& a, const Pose<Q>&,
                                                 const ScrewPrep<Q>& p, const PowerScalars<L>& k,
                                                 const L&, const Q& h) const noexcept {
        Pose<Q> z{screw_real(a, p, k), {}};
        z.d = pure_times(h, z.r);
        return z;
    }
};

/// Half KenLERP's translation for |beta| > 2, h + beta/2 (t_ScLERP - t_SEP), the bulge formed
/// without the difference (docs/math.md 5.4, bulge_scalars): beta multiplies its error.
template <class Q, class L, class T>
[[nodiscard]] DUALQUAT_INLINE Q kenlerp_far_half_translation(const Pose<Q>& a, const Pose<Q>& b,
                                                             const ScrewPrep<Q>& p,
                                                             const PowerScalars<L>& k, const L& t,
                                                             const Q& h, T beta) noexcept {
    using simd::select;
    const BulgeScalars<L> bs = bulge_scalars(k.phi, p.s, t, k.sin_tp, k.c);
    // s L = vec(r_B r_A*) (the relative rotation in world axes), signed as B' = sg B;
    // 1/2 Q = 1/2 (t_B - t_A), the same for B and -B.
    const Quaternion<L> sl = to_quaternion(half_translation(a.r, b.r));
    const Quaternion<L> hq =
        to_quaternion(Q(half_translation(b.r, b.d) - half_translation(a.r, a.d)));
    const L one = simd::splat<L>(T(1));
    const L s = select(p.s > T(0), p.s, one);
    const L sign_over_s = simd::negate_where(to_lanes<Q>(p.w) < T(0), one) / s;
    const L zero = simd::splat<L>(T(0));
    const Vector3<L> l = {select(p.s > T(0), sl.x * sign_over_s, zero),
                          select(p.s > T(0), sl.y * sign_over_s, zero),
                          select(p.s > T(0), sl.z * sign_over_s, zero)};
    const Vector3<L> q = vector_part(hq);
    const Vector3<L> q_perp = q - dot(q, l) * l;
    const Vector3<L> bulge = bs.alpha * q_perp + bs.gamma * cross(l, q);
    const L bt = simd::splat<L>(beta);
    return h + to_shape<Q>(Quaternion<L>{zero, bt * bulge.x, bt * bulge.y, bt * bulge.z});
}

template <class T>
struct KenlerpKernel : ChordEarly {
    static constexpr bool with_dual = true;
    static constexpr bool with_phi = true;
    T beta;
    /// KenLERP, docs/math.md §5.4. The rotation is shared, so the dual parts blend like the
    /// translations: 1/2 ((1 - beta) t_SEP + beta t_ScLERP) r = (1 - beta) 1/2 t_SEP r +
    /// beta d_ScLERP; beyond |beta| = 2, 1/2 (t_SEP + beta bulge) r.
    template <class Q, class L>
    [[nodiscard]] DUALQUAT_INLINE Pose<Q> finish(const Pose<Q>& a, const Pose<Q>& b,
                                                 const ScrewPrep<Q>& p, const PowerScalars<L>& k,
                                                 const L& t, const Q& h) const noexcept {
        if (detail::math::fabs(beta) > T(2)) {
            Pose<Q> z{screw_real(a, p, k), {}};
            z.d = pure_times(kenlerp_far_half_translation(a, b, p, k, t, h, beta), z.r);
            return z;
        }
        // Built in place: the dual part starts as ScLERP's, d_screw.
        Pose<Q> z{screw_real(a, p, k), screw_dual(a, b, p, k, t)};
        const Q& real = z.r;
        const Q d_chord = pure_times(h, real);
        // d_chord is perpendicular to r; d_screw carries the inputs' unit defect r . d, with a
        // weight below 1, and beta > 1 would amplify it call after call: its part along r
        // carries no transform (docs/math.md §2) and is removed.
        const shape_scalar_t<Q> screw_weight = from_lanes<Q>(simd::splat<L>(beta));
        const shape_scalar_t<Q> drift = screw_weight * dot4(real, z.d);
        const shape_scalar_t<Q> chord_weight = from_lanes<Q>(simd::splat<L>(T(1) - beta));
        z.d = (chord_weight * d_chord + screw_weight * z.d) - drift * real;
        remove_extrapolation_drift(real, z.d, t);
        return z;
    }
};

/// DLB, docs/math.md §5.2: (1 - t) A + t B', B' = -B where r_A . r_B < 0, then normalized
/// (normalize_kernel).
template <class Q, class L>
[[nodiscard]] DUALQUAT_INLINE Pose<Q> dlb_blend(const Pose<Q>& a, const Pose<Q>& b,
                                                const L& t) noexcept {
    using T = simd::value_t<L>;
    const L w = to_lanes<Q>(dot4(a.r, b.r));
    const shape_scalar_t<Q> ta = from_lanes<Q>(T(1) - t);
    const shape_scalar_t<Q> tb = from_lanes<Q>(simd::negate_where(w < T(0), t));
    return {ta * a.r + tb * b.r, ta * a.d + tb * b.d};
}
template <class Q, class L>
[[nodiscard]] DUALQUAT_INLINE Normalized<Q> dlb_kernel(const Pose<Q>& a, const Pose<Q>& b,
                                                       const L& t) noexcept {
    const Pose<Q> z = dlb_blend(a, b, t);
    return normalize_kernel(z.r, z.d);
}

/// A pose in the scalar shape, and back.
template <class T>
[[nodiscard]] DUALQUAT_INLINE Pose<ScalarShape<T>> scalar_pose(
    const DualQuaternion<T>& z) noexcept {
    return {to_shape<ScalarShape<T>>(z.real), to_shape<ScalarShape<T>>(z.dual)};
}
template <class Q>
[[nodiscard]] DUALQUAT_INLINE auto to_dual_quaternion(const Pose<Q>& z) noexcept {
    return DualQuaternion<decltype(to_quaternion(z.r).w)>{to_quaternion(z.r), to_quaternion(z.d)};
}

/// The three stages in a row, for one pair in the scalar shape.
template <class Kernel, class T>
[[nodiscard]] DUALQUAT_INLINE DualQuaternion<T> screw_interpolate(const Kernel& kernel,
                                                                  const DualQuaternion<T>& a,
                                                                  const DualQuaternion<T>& b,
                                                                  T t) noexcept {
    const auto pa = scalar_pose(a);
    const auto pb = scalar_pose(b);
    const auto p = screw_prepare<Kernel::with_dual>(pa, pb, t);
    const auto e = kernel.early(pa, pb, t);
    return to_dual_quaternion(
        kernel.finish(pa, pb, p, screw_scalars<Kernel::with_dual>(p, t), t, e));
}

/// dlb() without its precondition check.
template <class T>
[[nodiscard]] DUALQUAT_INLINE DualQuaternion<T> dlb_scalar(const DualQuaternion<T>& a,
                                                           const DualQuaternion<T>& b,
                                                           T t) noexcept {
    const auto z = dlb_blend(scalar_pose(a), scalar_pose(b), t);
    const auto n = normalize_kernel(z.r, z.d);
    if (n.outside) {
        // |r|^2 outside the safe range: only for inputs far off the unit set.
        return normalize_rescaled(to_dual_quaternion(z));
    }
    return {to_quaternion(n.r), to_quaternion(n.d)};
}

}  // namespace DUALQUAT_ABI
}  // namespace detail

inline namespace DUALQUAT_ABI {

/// @brief Spherical linear interpolation of unit quaternions along the shortest arc:
/// @f[ \mathrm{SLERP}(q_0, q_1, t) = q_0\,(q_0^* q_1')^t,\qquad q_1' = \pm q_1,\ q_0\cdot q_1' \ge 0 @f]
/// (Shoemake 1985), the power by atan2 and the S of docs/math.md 4.2: no acos, no division by
/// sin(angle), exact for equal inputs and for t = 0.
/// @pre q0, q1 unit.
template <class T>
[[nodiscard]] Quaternion<T> slerp(const Quaternion<T>& q0, const Quaternion<T>& q1, scalar_t<T> t) {
    DUALQUAT_ASSERT(detail::math::fabs(dot(q0, q0) - T(1)) <= Tolerance<T>::unit() &&
                        detail::math::fabs(dot(q1, q1) - T(1)) <= Tolerance<T>::unit(),
                    "slerp: the quaternions must be unit; normalize() them");
    // q0 (q0* q1')^t = c q0 + S (q1 - w q0): the rotation of ScLERP, without the dual parts.
    using Q = detail::ScalarShape<T>;
    const detail::Pose<Q> a = {detail::to_shape<Q>(q0), {}};
    const detail::Pose<Q> b = {detail::to_shape<Q>(q1), {}};
    const detail::ScrewPrep<Q> p = detail::screw_prepare<false>(a, b, T(t));
    return detail::to_quaternion(detail::screw_real(a, p, detail::screw_scalars<false>(p, T(t))));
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
/// The article's Eq. (4) divides by zeta zeta*, which is not the norm (docs/errata.md E3, E4).
/// @pre a, b unit.
template <class T>
[[nodiscard]] DualQuaternion<T> dlb(const DualQuaternion<T>& a, const DualQuaternion<T>& b,
                                    scalar_t<T> t) {
    DUALQUAT_ASSERT(is_unit(a) && is_unit(b), "dlb: inputs must be unit; normalize() them");
    return detail::dlb_scalar(a, b, T(t));
}

/// @brief ScLERP, screw linear interpolation (Kavan et al., "Dual quaternions for rigid
/// transformation blending", 2006; the article's Eq. (14) — its Eq. (5) is constant, docs/errata.md E5):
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
/// check on the next call may reject it; normalize() such a result first. (Removing it for every
/// t would cost a projection per call; it is removed for |t| > 2, where extrapolation amplifies
/// it.)
template <class T>
[[nodiscard]] DualQuaternion<T> sclerp(const DualQuaternion<T>& a, const DualQuaternion<T>& b,
                                       scalar_t<T> t) {
    DUALQUAT_ASSERT(is_unit(a) && is_unit(b), "sclerp: inputs must be unit; normalize() them");
    return detail::screw_interpolate(detail::SclerpKernel{}, a, b, T(t));
}

/// @brief KenLERP (Kenwright): SEP and ScLERP blended by a bias beta, as the article's prose
/// describes it (its Eq. (6) as printed gives ScLERP at beta = 0: docs/errata.md E6, E7), docs/math.md 5.4:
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

}  // namespace DUALQUAT_ABI

}  // namespace dualquat

#endif  // DUALQUAT_INTERPOLATION_HPP
