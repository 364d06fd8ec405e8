#ifndef DUALQUAT_DETAIL_BATCH_KERNELS_HPP
#define DUALQUAT_DETAIL_BATCH_KERNELS_HPP

/// @file
/// @brief The batch kernels, written once for any lane policy of batch_simd.hpp. Internal.
///
/// Each is the scalar kernel of interpolation.hpp / series.hpp / fast_math.hpp with the same
/// formulas and constants (a dot product sums its terms in order here, pairwise in the scalar
/// kernels' registers: results agree to an ulp, not bit for bit), every branch made lane-wise:
/// - the small-angle series of S and G (power_scalars): the closed forms always, the series
///   computed and selected where a lane is below its threshold (skipped when no lane is);
/// - the shortest-path sign (w < 0) on S and on DLB's weight: a sign-bit flip;
/// - the sector of atan2: arithmetic in the 0/1 flags of two comparisons (wider sectors than the
///   scalar function's five, a longer polynomial, BatchAtan); the quadrant of sincos: bit
///   operations instead of table look-ups.
/// What the lanes do not cover — sincos for |t phi| beyond FastMath<T>::reduction_limit (or
/// NaN), normalization outside the safe range of |r|^2 — is reported per lane in `fixup`; the
/// drivers (batch.hpp) recompute those lanes with the scalar function.

#include <cstddef>
#include <limits>

#include <dualquat/detail/batch_simd.hpp>
#include <dualquat/detail/fast_math.hpp>
#include <dualquat/detail/series.hpp>

// -Wpsabi: see batch_simd.hpp.
DUALQUAT_BATCH_DIAGNOSTICS_PUSH

namespace dualquat::detail {
inline namespace DUALQUAT_BATCH_ABI {

template <class V>
struct LaneQuat {
    V w, x, y, z;
};
template <class V>
struct LaneDualQuat {
    LaneQuat<V> real, dual;
};
template <class V>
struct LaneVector3 {
    V x, y, z;
};

// The arithmetic of quaternion.hpp / vector3.hpp on lanes (same operation order).
template <class V>
[[nodiscard]] DUALQUAT_INLINE LaneQuat<V> operator+(const LaneQuat<V>& a, const LaneQuat<V>& b) {
    return {a.w + b.w, a.x + b.x, a.y + b.y, a.z + b.z};
}
template <class V>
[[nodiscard]] DUALQUAT_INLINE LaneQuat<V> operator-(const LaneQuat<V>& a, const LaneQuat<V>& b) {
    return {a.w - b.w, a.x - b.x, a.y - b.y, a.z - b.z};
}
template <class V>
[[nodiscard]] DUALQUAT_INLINE LaneQuat<V> operator*(const V& s, const LaneQuat<V>& a) {
    return {s * a.w, s * a.x, s * a.y, s * a.z};
}
template <class V>
[[nodiscard]] DUALQUAT_INLINE V lane_dot(const LaneQuat<V>& a, const LaneQuat<V>& b) {
    return a.w * b.w + a.x * b.x + a.y * b.y + a.z * b.z;
}
template <class V>
[[nodiscard]] DUALQUAT_INLINE LaneVector3<V> operator+(const LaneVector3<V>& a,
                                                       const LaneVector3<V>& b) {
    return {a.x + b.x, a.y + b.y, a.z + b.z};
}
template <class V>
[[nodiscard]] DUALQUAT_INLINE LaneVector3<V> operator-(const LaneVector3<V>& a,
                                                       const LaneVector3<V>& b) {
    return {a.x - b.x, a.y - b.y, a.z - b.z};
}
template <class V>
[[nodiscard]] DUALQUAT_INLINE LaneVector3<V> operator*(const V& s, const LaneVector3<V>& a) {
    return {s * a.x, s * a.y, s * a.z};
}
template <class V>
[[nodiscard]] DUALQUAT_INLINE V lane_dot(const LaneVector3<V>& a, const LaneVector3<V>& b) {
    return a.x * b.x + a.y * b.y + a.z * b.z;
}
template <class V>
[[nodiscard]] DUALQUAT_INLINE LaneVector3<V> lane_cross(const LaneVector3<V>& a,
                                                        const LaneVector3<V>& b) {
    return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}
template <class V>
[[nodiscard]] DUALQUAT_INLINE LaneVector3<V> lane_vector_part(const LaneQuat<V>& q) {
    return {q.x, q.y, q.z};
}

/// atan(y) = y + y u P(u), u = y^2, on |y| <= tan(pi/8): Remez minimax of the result's
/// relative error at 60 digits (the method and code of tools/minimax.py, on this range), rounded
/// to the type; the rounded polynomial is within 5.4e-18 (double, 11 terms) and 2.9e-9 (float,
/// 5 terms) of atan. The sector bounds tan(pi/8) = sqrt(2) - 1 and tan(3 pi/8) = sqrt(2) + 1.
template <class T>
struct BatchAtan;

template <>
struct BatchAtan<double> {
    static constexpr double tan_pi_8 = 0x1.a827999fcef32p-2;
    static constexpr double tan_3pi_8 = 0x1.3504f333f9de6p+1;
    static constexpr double c[11] = {
        -0x1.555555555553dp-2, 0x1.99999999957cdp-3, -0x1.24924922aa4e3p-3, 0x1.c71c70e50e1c5p-4,
        -0x1.745cf8c36c251p-4, 0x1.3b11179472ccbp-4, -0x1.10eba8bfa70b5p-4, 0x1.df0e7fa7515ebp-5,
        -0x1.9ccf7ca3e88b9p-5, 0x1.37ce1a531a77dp-5, -0x1.255b333cd57b5p-6};
};

template <>
struct BatchAtan<float> {
    static constexpr float tan_pi_8 = 0x1.a8279ap-2f;
    static constexpr float tan_3pi_8 = 0x1.3504f4p+1f;
    static constexpr float c[5] = {-0x1.55554ap-2f, 0x1.999196p-3f, -0x1.23b522p-3f, 0x1.b1ec30p-4f,
                                   -0x1.f1ed8cp-5f};
};

/// The kernels for lane policy L.
template <class L>
struct BatchMath {
    using T = typename L::value_type;
    using V = typename L::V;
    using M = typename L::M;
    using Quat = LaneQuat<V>;
    using DQ = LaneDualQuat<V>;
    using Vec3 = LaneVector3<V>;
    using F = FastMath<T>;

    [[nodiscard]] static DUALQUAT_INLINE V splat(T x) { return L::broadcast(x); }

    /// atan2(s, w) for s, w >= 0, in [0, pi/2], like atan2_first_quadrant (fast_math.hpp) but
    /// with sectors of width pi/4 (BatchAtan), k = 0, 1, 2 at angles k pi/4: the rotation by
    /// k pi/4 needs no constants ((s, w), (s - w, s + w), (-w, s): the ratio is all that counts)
    /// and is arithmetic in the 0/1 flags of the two comparisons, all exact but s - w and s + w:
    /// no select at all, for 4 (double) or 2 (float) more polynomial terms than the scalar
    /// function's 5 sectors. Sector 0 keeps y = s / w: tiny angles keep their relative accuracy.
    /// s = w = 0 gives NaN, as the scalar function.
    [[nodiscard]] static DUALQUAT_INLINE V atan2_first_quadrant(V s, V w) {
        using A = BatchAtan<T>;
        const V f1 = L::flag(s > A::tan_pi_8 * w);   // k >= 1
        const V f2 = L::flag(s > A::tan_3pi_8 * w);  // k == 2
        const V num = (s - f2 * s) - f1 * w;
        const V den = (w - f2 * w) + f1 * s;
        // k pi/4 in two parts; 2 (pi/4) is the exact double of each part.
        const V k = f1 + f2;
        const V angle = k * F::sector_angle[2];
        const V angle_lo = k * F::sector_angle_lo[2];
        const V y = num / den;
        const V u = y * y;
        const V u2 = u * u;
        const auto& a = A::c;
        V p;
        if constexpr (sizeof(a) / sizeof(a[0]) == 11) {
            p = (a[0] + a[1] * u) +
                u2 * ((a[2] + a[3] * u) +
                      u2 * ((a[4] + a[5] * u) +
                            u2 * ((a[6] + a[7] * u) + u2 * ((a[8] + a[9] * u) + u2 * a[10]))));
        } else {
            p = (a[0] + a[1] * u) + u2 * ((a[2] + a[3] * u) + u2 * a[4]);
        }
        return angle + (y + (angle_lo + y * u * p));
    }

    /// sincos (fast_math.hpp) for |x| <= reduction_limit: the same Cody-Waite reduction and
    /// polynomials; the nearest k by L::round_nearest, the quadrant by L::apply_quadrant. Lanes
    /// beyond the limit (or NaN) compute garbage and are the caller's fixup lanes.
    static DUALQUAT_INLINE void sincos(V x, V& sin_x, V& cos_x) {
        typename L::Q q{};
        const V kf = L::round_nearest(x * F::two_over_pi, q);
        const V r = ((x - kf * F::pio2_1) - kf * F::pio2_2) - kf * F::pio2_3;
        const V u = r * r;
        const auto& sc = F::sin_c;
        const auto& cc = F::cos_c;
        V ps;
        V pc;
        if constexpr (sizeof(sc) / sizeof(sc[0]) == 6) {
            const V u2 = u * u;
            ps = (sc[0] + sc[1] * u) + u2 * ((sc[2] + sc[3] * u) + u2 * (sc[4] + sc[5] * u));
            pc = (cc[0] + cc[1] * u) + u2 * ((cc[2] + cc[3] * u) + u2 * cc[4]);
        } else {
            ps = sc[0] + u * (sc[1] + u * sc[2]);
            pc = cc[0] + u * (cc[1] + u * cc[2]);
        }
        sin_x = r + r * u * ps;
        cos_x = (T(1) - T(0.5) * u) + u * u * pc;
        L::apply_quadrant(q, sin_x, cos_x);
    }

    struct Power {
        V c, S, g;
        M fixup;  // |tau phi| beyond the reduction limit of sincos, or NaN
    };

    /// power_scalars (series.hpp), both branches of each threshold computed and selected.
    template <bool WithDual>
    [[nodiscard]] static DUALQUAT_INLINE Power power_scalars(V s, V w, V wd, V tau) {
        const V phi = atan2_first_quadrant(s, w);
        const V arg = tau * phi;
        V sn;
        V cs;
        sincos(arg, sn, cs);
        const M fixup = L::mask_not(L::abs(arg) <= F::reduction_limit);
        const V one = splat(T(1));
        const V inv_s = T(1) / L::select(s > T(0), s, one);
        const V abs_tau = L::abs(tau);
        const V x = L::select(abs_tau > T(1), abs_tau, one) * phi;
        const V p2 = phi * phi;
        const V t2 = tau * tau;
        V S = sn * inv_s;
        V g = splat(T(0));
        if constexpr (WithDual) {
            g = (tau * cs * s - sn * w) * inv_s * (wd * inv_s) * inv_s;
        } else {
            static_cast<void>(wd);
        }
        // The series only where a lane needs them (cancelling() >= small()); typical batches
        // skip this block, a batch with one pure translation in it takes it.
        if (L::any(x <
                   (WithDual ? SeriesThreshold<T>::cancelling() : SeriesThreshold<T>::small()))) {
            const V a = t2 - T(1);
            const V S_series = tau * (T(1) - a * p2 * T(1.0L / 6) +
                                      a * (T(3) * t2 - T(7)) * (p2 * p2) * T(1.0L / 360));
            S = L::select(x < SeriesThreshold<T>::small(), S_series, S);
            if constexpr (WithDual) {
                const V b = t2 - T(4);
                const V G = tau * (t2 - T(1)) *
                            (T(-1.0L / 3) + b * p2 * T(1.0L / 30) -
                             b * (T(3) * t2 - T(20)) * (p2 * p2) * T(1.0L / 2520));
                g = L::select(x < SeriesThreshold<T>::cancelling(), G * wd, g);
            }
        }
        return {cs, S, g, fixup};
    }

    /// screw_step (interpolation.hpp): the rotation of the result, Q1 and c, S, g, with the
    /// shortest-path sign folded into S; w and w_d for the dual part (screw_dual, which forms Q2
    /// after the transcendental part: fewer registers live across it).
    struct Step {
        Quat real, q1;
        V c, S, g, w, wd;
        M fixup;
    };
    template <bool WithDual>
    [[nodiscard]] static DUALQUAT_INLINE Step screw_step(const DQ& a, const DQ& b, V t) {
        const V w = lane_dot(a.real, b.real);
        const Quat q1 = b.real - w * a.real;
        const V wd = WithDual ? lane_dot(a.real, b.dual) + lane_dot(a.dual, b.real) : splat(T(0));
        const Power k = power_scalars<WithDual>(L::sqrt(lane_dot(q1, q1)), L::abs(w), wd, t);
        const V S = L::negate_where(w < T(0), k.S);
        return {k.c * a.real + S * q1, q1, k.c, S, k.g, w, wd, k.fixup};
    }

    /// screw_dual (interpolation.hpp): c d_A + S Q2 - g Q1, Q2 = d_B - w d_A + (t - 1) w_d r_A.
    /// (Distributing Q2 saves five operations an element and measured the same.)
    [[nodiscard]] static DUALQUAT_INLINE Quat screw_dual(const DQ& a, const DQ& b, V t,
                                                         const Step& step) {
        const Quat q2 = b.dual - step.w * a.dual + ((t - T(1)) * step.wd) * a.real;
        return step.c * a.dual + step.S * q2 - step.g * step.q1;
    }

    /// half_chord (interpolation.hpp).
    [[nodiscard]] static DUALQUAT_INLINE Vec3 half_chord(const DQ& a, const DQ& b, V t) {
        const auto half_t = [](const DQ& z) {
            const Vec3 v = lane_vector_part(z.real);
            const Vec3 vd = lane_vector_part(z.dual);
            return z.real.w * vd - z.dual.w * v + lane_cross(v, vd);
        };
        return (T(1) - t) * half_t(a) + t * half_t(b);
    }

    /// pure_times (interpolation.hpp): (0, h) q.
    [[nodiscard]] static DUALQUAT_INLINE Quat pure_times(const Vec3& h, const Quat& q) {
        const Vec3 qv = lane_vector_part(q);
        const Vec3 v = q.w * h + lane_cross(h, qv);
        return {-lane_dot(h, qv), v.x, v.y, v.z};
    }

    [[nodiscard]] static DUALQUAT_INLINE DQ sclerp(const DQ& a, const DQ& b, V t, M& fixup) {
        const Step step = screw_step<true>(a, b, t);
        fixup = step.fixup;
        return {step.real, screw_dual(a, b, t, step)};
    }

    [[nodiscard]] static DUALQUAT_INLINE DQ seplerp(const DQ& a, const DQ& b, V t, M& fixup) {
        const Step step = screw_step<false>(a, b, t);
        fixup = step.fixup;
        return {step.real, pure_times(half_chord(a, b, t), step.real)};
    }

    [[nodiscard]] static DUALQUAT_INLINE DQ kenlerp(const DQ& a, const DQ& b, V t, V beta,
                                                    M& fixup) {
        const Step step = screw_step<true>(a, b, t);
        fixup = step.fixup;
        const Quat d_screw = screw_dual(a, b, t, step);
        const Quat d_chord = pure_times(half_chord(a, b, t), step.real);
        // As kenlerp(): the drift of d_screw along r removed, weighted by beta.
        const V drift = beta * lane_dot(step.real, d_screw);
        return {step.real, (T(1) - beta) * d_chord + beta * d_screw - drift * step.real};
    }

    /// normalize_nonzero (dual_quaternion.hpp) inside the safe range of |r|^2; lanes outside it
    /// (r tiny, huge, zero or not finite) are fixup lanes.
    [[nodiscard]] static DUALQUAT_INLINE DQ normalize(const DQ& z, M& fixup) {
        const V n2 = lane_dot(z.real, z.real);
        const V inv = T(1) / L::sqrt(n2);
        const V k = lane_dot(z.real, z.dual) / n2;
        // Lanes where normalize_nonzero() makes its second projection pass (|k| > 64: a large
        // component along r removed) are fixup lanes too: rare, and a pass here for every lane
        // cost 20 % of a DLB.
        fixup = L::mask_or(L::mask_not(L::mask_and(n2 >= std::numeric_limits<T>::min() * T(16),
                                                   n2 <= std::numeric_limits<T>::max() / T(16))),
                           L::abs(k) > T(64));
        return {inv * z.real, inv * (z.dual - k * z.real)};
    }

    [[nodiscard]] static DUALQUAT_INLINE DQ dlb(const DQ& a, const DQ& b, V t, M& fixup) {
        const V tb = L::negate_where(lane_dot(a.real, b.real) < T(0), t);
        const V ta = T(1) - t;
        return normalize({ta * a.real + tb * b.real, ta * a.dual + tb * b.dual}, fixup);
    }

    /// R p + t, as transform_point (conversions.hpp): rotation and translation share one cross
    /// product, x + 2 (v x (v x p + w p + v_d) + w v_d - w_d v).
    [[nodiscard]] static DUALQUAT_INLINE Vec3 transform_point(const DQ& z, const Vec3& p) {
        const Vec3 v = lane_vector_part(z.real);
        const Vec3 vd = lane_vector_part(z.dual);
        const V w = z.real.w;
        return p +
               splat(T(2)) * (lane_cross(v, lane_cross(v, p) + w * p + vd) + w * vd - z.dual.w * v);
    }
};

}  // namespace DUALQUAT_BATCH_ABI
}  // namespace dualquat::detail

DUALQUAT_BATCH_DIAGNOSTICS_POP

#endif  // DUALQUAT_DETAIL_BATCH_KERNELS_HPP
