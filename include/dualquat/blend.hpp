#ifndef DUALQUAT_BLEND_HPP
#define DUALQUAT_BLEND_HPP

/// @file
/// @brief Weighted blends of n poses: `blend` (Kavan's DLB of n dual quaternions, the skinning
/// blend) and `mean` (the bi-invariant screw mean, Kavan's DIB, iterated to convergence).
///
/// ```cpp
/// const dualquat::DualQuaternionf bones[3] = {a, b, c};
/// const float w[3] = {0.5f, 0.3f, 0.2f};
/// const auto p = dualquat::blend(bones, w, 3);               // DLB: one normalization
/// const auto m = dualquat::mean(bones, w, 3);                // DIB: iterated, m.converged
/// const auto q = dualquat::blend({a, b}, {0.25, 0.75});      // initializer lists
/// ```
///
/// Reference: docs/math.md §6 (the skinning blend) and §8 (8.1: the pivot; 8.2: the weights'
/// domain; 8.3: the mean and its convergence). Kavan, Collins, Žára, O'Sullivan, "Geometric Skinning with Approximate Dual
/// Quaternion Blending", ACM TOG 27(4), 2008 (DLB and DIB).

#include <array>  // std::size, std::data (also declared here; <iterator> is much heavier to compile)
#include <cmath>
#include <cstddef>
#include <initializer_list>
#include <limits>
#include <type_traits>

#include <dualquat/config.hpp>
#include <dualquat/detail/simd.hpp>
#include <dualquat/dual_quaternion.hpp>
#include <dualquat/power.hpp>
#include <dualquat/quaternion.hpp>

namespace dualquat {

/// @brief What mean() returns: the pose, how many update steps it took, and whether the last
/// step was within the tolerance.
template <class T>
struct MeanResult {
    DualQuaternion<T> pose;  ///< the mean (unit); when not converged, the last iterate
    int iterations;          ///< update steps computed (1 when the start was the mean already)
    bool converged;          ///< the last step was within the tolerance (never true for NaN)
};

/// The defaults of mean(): the tolerance on the last update step and the iteration limit.
template <class T>
struct MeanDefaults {
    /// 16 ulps of the step (a half angle in radians, a translation relative to max(1, |t|)):
    /// four times the rounding floor of one step measured on every reference category
    /// (docs/math.md §8.3); a converged mean is then within the 1e-14 / 2.4e-6 bars.
    [[nodiscard]] static constexpr T tolerance() noexcept {
        return T(16) * ::dualquat::detail::math::epsilon<T>;
    }
    /// The iteration converges linearly (docs/math.md §8.3); poses within a quarter turn of their
    /// mean take at most 12 steps in double. 64 leaves room for spreads near a half turn and ends
    /// iterations that do not converge.
    static constexpr int max_iterations = 64;
};

namespace detail {
inline namespace DUALQUAT_ABI {

// ---- the accumulation and the hemisphere rule, written once over the arithmetic type A (the
// precision T now; a SIMD pack of T when the batch kernels run them in lanes).

/// w where the rotation r is in the hemisphere of the pivot (r . pivot >= 0, 0 and NaN
/// included), -w otherwise: the weight that flips a pose onto the pivot's side. A negation, the
/// value of the product with a sign factor of +-1 (but for a NaN weight's sign bit), one
/// multiplication less a pose.
template <class A>
[[nodiscard]] DUALQUAT_INLINE A hemisphere_weight(const Quaternion<A>& r,
                                                  const Quaternion<A>& pivot, const A& w) noexcept {
    using T = simd::value_t<A>;
    const A c = r.w * pivot.w + r.x * pivot.x + r.y * pivot.y + r.z * pivot.z;
    return simd::negate_where(c < T(0), w);
}

/// w z, componentwise (the first term of a weighted sum: no addition to zero, which would turn
/// a -0 into +0).
template <class A>
[[nodiscard]] DUALQUAT_INLINE DualQuaternion<A> weighted(const A& w,
                                                         const DualQuaternion<A>& z) noexcept {
    return {{w * z.real.w, w * z.real.x, w * z.real.y, w * z.real.z},
            {w * z.dual.w, w * z.dual.x, w * z.dual.y, w * z.dual.z}};
}

/// acc + w z, componentwise.
template <class A>
DUALQUAT_INLINE void accumulate(DualQuaternion<A>& acc, const A& w,
                                const DualQuaternion<A>& z) noexcept {
    acc.real.w = acc.real.w + w * z.real.w;
    acc.real.x = acc.real.x + w * z.real.x;
    acc.real.y = acc.real.y + w * z.real.y;
    acc.real.z = acc.real.z + w * z.real.z;
    acc.dual.w = acc.dual.w + w * z.dual.w;
    acc.dual.x = acc.dual.x + w * z.dual.x;
    acc.dual.y = acc.dual.y + w * z.dual.y;
    acc.dual.z = acc.dual.z + w * z.dual.z;
}

/// The first index of the largest weight (NaN weights never win; 0 if none does).
template <class T, class WeightAt>
[[nodiscard]] std::size_t pivot_index(const WeightAt& weight, std::size_t n) noexcept {
    std::size_t k = 0;
    T best = weight(0);
    for (std::size_t i = 1; i < n; ++i) {
        const T w = weight(i);
        if (w > best || ::dualquat::detail::math::isnan(
                            best)) {  // a NaN first weight is replaced by any number
            best = w;
            k = i;
        }
    }
    return k;
}

/// The precondition of blend and mean: w_i finite and >= 0, and one of them > 0.
template <class T, class WeightAt>
[[nodiscard]] bool valid_weights(const WeightAt& weight, std::size_t n) noexcept {
    bool positive = false;
    for (std::size_t i = 0; i < n; ++i) {
        const T w = weight(i);
        if (!(w >= T(0) && w <= ::dualquat::detail::math::max_value<T>)) {
            return false;
        }
        positive = positive || w > T(0);
    }
    return positive;
}

template <class T, class PoseAt>
[[nodiscard]] bool all_unit_at(const PoseAt& pose, std::size_t n) noexcept {
    for (std::size_t i = 0; i < n; ++i) {
        if (!is_unit(pose(i))) {
            return false;
        }
    }
    return true;
}

/// sum_i w_i s_i zeta_i with s_i the hemisphere sign against the pivot k, in index order.
template <class T, class PoseAt, class WeightAt>
[[nodiscard]] DualQuaternion<T> blend_sum(const PoseAt& pose, const WeightAt& weight, std::size_t k,
                                          std::size_t n) noexcept {
    const Quaternion<T> pivot = pose(k).real;
    DualQuaternion<T> acc = weighted(hemisphere_weight(pose(0).real, pivot, T(weight(0))), pose(0));
    for (std::size_t i = 1; i < n; ++i) {
        const DualQuaternion<T> z = pose(i);
        accumulate(acc, hemisphere_weight(z.real, pivot, T(weight(i))), z);
    }
    return acc;
}

/// blend() on accessors (pointers, initializer lists and containers share it).
template <class T, class PoseAt, class WeightAt>
[[nodiscard]] DualQuaternion<T> blend_at(const PoseAt& pose, const WeightAt& weight,
                                         std::size_t n) {
    DUALQUAT_ASSERT(n > 0, "blend: no poses (n = 0); a blend needs at least one");
    DUALQUAT_ASSERT((valid_weights<T>(weight, n)),
                    "blend: the weights must be finite and >= 0, at least one > 0");
    DUALQUAT_ASSERT((all_unit_at<T>(pose, n)), "blend: the poses must be unit; normalize() them");
    if (n == 0) {
        return nan_dual_quaternion<T>();
    }
    const DualQuaternion<T> b = blend_sum<T>(pose, weight, pivot_index<T>(weight, n), n);
    // Zero (all weights 0, or negative weights cancelling it) or NaN: no pose to project to.
    // Outside the precondition only; normalize() asserts on it otherwise.
    const T r2 = dot(b.real, b.real);
    if (!(r2 > T(0)) || !(r2 <= ::dualquat::detail::math::max_value<T>)) {
        return nan_dual_quaternion<T>();
    }
    return normalize(b);
}

template <class T>
[[nodiscard]] T pure_vector_norm(const Quaternion<T>& q) noexcept {
    return ::dualquat::detail::math::sqrt(q.x * q.x + q.y * q.y + q.z * q.z);
}

/// mean() on accessors.
template <class T, class PoseAt, class WeightAt>
[[nodiscard]] MeanResult<T> mean_at(const PoseAt& pose, const WeightAt& weight, std::size_t n,
                                    T tolerance, int max_iterations) {
    DUALQUAT_ASSERT(n > 0, "mean: no poses (n = 0); a mean needs at least one");
    DUALQUAT_ASSERT((valid_weights<T>(weight, n)),
                    "mean: the weights must be finite and >= 0, at least one > 0");
    DUALQUAT_ASSERT((all_unit_at<T>(pose, n)), "mean: the poses must be unit; normalize() them");
    DUALQUAT_ASSERT(tolerance >= T(0) && max_iterations >= 0,
                    "mean: the tolerance and max_iterations must be >= 0");
    if (n == 0) {
        return {nan_dual_quaternion<T>(), 0, false};
    }
    DualQuaternion<T> b = blend_at<T>(pose, weight, n);
    T total = T(0);
    T scale = T(1);  // max(1, |t_i|): |t| = 2 |d| for a unit pose
    for (std::size_t i = 0; i < n; ++i) {
        total += weight(i);
        scale = ::dualquat::detail::math::fmax(scale, T(2) * norm(pose(i).dual));
    }
    const T inv_total = T(1) / total;
    for (int it = 1; it <= max_iterations; ++it) {
        // x = sum_i (w_i / W) log(b* q_i'), q_i' on the side of b (the principal log).
        const DualQuaternion<T> bc = conjugate(b);
        DualQuaternion<T> x = {{T(0), T(0), T(0), T(0)}, {T(0), T(0), T(0), T(0)}};
        for (std::size_t i = 0; i < n; ++i) {
            // b* q_i carries the rounding of both translations in r . d, about eps |t|, which
            // is_unit() weighs against its own (small) translation: project it first.
            DualQuaternion<T> z = normalize(bc * pose(i));
            if (z.real.w < T(0)) {
                z = -z;
            }
            accumulate(x, T(weight(i) * inv_total), log(z));
        }
        const T step = ::dualquat::detail::math::fmax(pure_vector_norm(x.real),
                                                      pure_vector_norm(x.dual) / scale);
        if (::dualquat::detail::math::isnan(
                step)) {  // NaN (checks off): stop, honestly not converged
            return {nan_dual_quaternion<T>(), it, false};
        }
        const DualQuaternion<T> next = b * exp(x);
        b = normalize(next);
        if (step <= tolerance) {
            return {b, it, true};
        }
    }
    return {b, max_iterations, false};
}

template <class C>
using element_of = std::remove_cv_t<std::remove_pointer_t<decltype(std::data(std::declval<C&>()))>>;

template <class P>
struct pose_scalar {};
template <class T>
struct pose_scalar<DualQuaternion<T>> {
    using type = T;
};
/// T of a contiguous container of DualQuaternion<T> (substitution failure for anything else).
template <class C>
using container_scalar_t = typename pose_scalar<element_of<const C>>::type;

/// The shorter of two lengths (the count used where the checks are off and they differ).
[[nodiscard]] constexpr std::size_t shorter(std::size_t a, std::size_t b) noexcept {
    return b < a ? b : a;
}

}  // namespace DUALQUAT_ABI
}  // namespace detail

inline namespace DUALQUAT_ABI {

/// @brief DLB of n poses (Kavan et al. 2008), the skinning blend: every pose flipped into the
/// hemisphere of the pivot (the pose of the largest weight), summed with its weight, and
/// projected onto the unit dual quaternions with the dual-number norm (docs/math.md §2, §8.1):
/// @f[ k = \arg\max_i w_i,\quad s_i = \operatorname{sign}(r_i\cdot r_k),\quad
///     \operatorname{blend} = \operatorname{normalize}\Big(\sum_{i} w_i\,s_i\,\zeta_i\Big) @f]
/// (s_i = +1 at 0). Weights need not sum to 1: the result depends only on their ratios.
/// With the largest weight as pivot |sum w_i s_i r_i| >= max_i w_i > 0, so the normalization is
/// never singular (docs/math.md §8.1), and the result does not depend on the order of the poses
/// beyond rounding (except between tied largest weights: the lowest index wins). A first-element
/// or running-sum pivot (OpenCV's gdqblend) has neither property: a light first pose a quarter
/// turn from two heavy ones on both sides of its hemisphere boundary cancels them.
/// Two poses with weights (1 - t, t), t in [0, 1], give dlb(a, b, t), bit for bit up to the sign
/// of the whole dual quaternion (the pivot is b when t > 1/2: every sign flips, exactly). Two
/// exceptions, both rounding: where r_a . r_b is within a few ulps of 0 (relative rotation within
/// ~1e-7 rad (float) of a half turn) dlb forms the dot product in SIMD lanes, with another order
/// of additions, and may take the other branch of the hemisphere rule (discontinuous there; both
/// are correct blends); and a compiler that contracts a * b + c into a fused multiply-add in one
/// place and not the other may change the last bit.
/// @param poses n unit dual quaternions (either sign each).
/// @param weights n weights.
/// @param n the number of poses, >= 1.
/// @return The unit blend (r . d = 0).
/// @pre n >= 1, every pose unit, every weight finite and >= 0, at least one weight > 0.
/// @note With checks off: n = 0, all weights 0 or a NaN weight give all-NaN; negative weights
/// are summed as they are (an affine blend, like dlb outside [0, 1]), all-NaN if they cancel the
/// real part. The largest weight's first occurrence is the pivot (ties: the lowest index).
/// @note Poses more than a half turn from the pivot are blended through the other sign; where
/// the influences' rotations spread over more than a half turn, no sign choice makes the blend
/// continuous (docs/math.md §8.1).
template <class T>
[[nodiscard]] DualQuaternion<T> blend(const DualQuaternion<T>* poses, const T* weights,
                                      std::size_t n) {
    DUALQUAT_ASSERT(n == 0 || (poses != nullptr && weights != nullptr),
                    "blend: null pointer with n > 0");
    return detail::blend_at<T>([poses](std::size_t i) { return poses[i]; },
                               [weights](std::size_t i) { return weights[i]; }, n);
}

/// @brief blend() of initializer lists: `blend({a, b, c}, {0.2, 0.3, 0.5})` (the weights may be
/// any arithmetic values; they are converted to T).
/// @pre poses.size() == weights.size(), and the preconditions of blend(). With checks off the
/// shorter length is used.
template <class T>
[[nodiscard]] DualQuaternion<T> blend(std::initializer_list<DualQuaternion<T>> poses,
                                      std::initializer_list<scalar_t<T>> weights) {
    DUALQUAT_ASSERT(poses.size() == weights.size(), "blend: as many weights as poses are needed");
    const DualQuaternion<T>* p = poses.begin();
    const scalar_t<T>* w = weights.begin();
    return detail::blend_at<T>([p](std::size_t i) { return p[i]; },
                               [w](std::size_t i) { return T(w[i]); },
                               detail::shorter(poses.size(), weights.size()));
}

/// @brief blend() of two contiguous containers (std::vector, std::array, C arrays, spans) of
/// DualQuaternion<T> and of T.
/// @pre std::size(poses) == std::size(weights), and the preconditions of blend(). With checks
/// off the shorter length is used.
template <class Poses, class Weights, class T = detail::container_scalar_t<Poses>,
          std::enable_if_t<std::is_same_v<detail::element_of<const Weights>, T>, int> = 0>
[[nodiscard]] DualQuaternion<T> blend(const Poses& poses, const Weights& weights) {
    DUALQUAT_ASSERT(std::size(poses) == std::size(weights),
                    "blend: as many weights as poses are needed");
    const std::size_t n = detail::shorter(std::size(poses), std::size(weights));
    return blend(n == 0 ? nullptr : std::data(poses), n == 0 ? nullptr : std::data(weights), n);
}

/// @brief mean() with its own stopping rule: stop when a step is within `tolerance` (half angle
/// in radians; translation relative to max(1, |t_i|)) or after `max_iterations` steps
/// (0: the blend() start, not converged).
/// @pre tolerance >= 0, max_iterations >= 0, and the preconditions of blend().
template <class T>
[[nodiscard]] MeanResult<T> mean(const DualQuaternion<T>* poses, const T* weights,
                                 scalar_t<T> tolerance, int max_iterations, std::size_t n) {
    DUALQUAT_ASSERT(n == 0 || (poses != nullptr && weights != nullptr),
                    "mean: null pointer with n > 0");
    return detail::mean_at<T>([poses](std::size_t i) { return poses[i]; },
                              [weights](std::size_t i) { return weights[i]; }, n, T(tolerance),
                              max_iterations);
}

/// @brief The weighted screw mean of n poses, Kavan's DIB (dual-quaternion iterative blending,
/// Kavan et al. 2008), iterated from the blend() of the poses (docs/math.md §8.3):
/// @f[ b_0 = \operatorname{blend}(\zeta_i, w_i),\qquad
///     b_{j+1} = b_j \exp\Big(\sum_i \tfrac{w_i}{W}\,\log(b_j^*\,\zeta_i')\Big),\qquad W = \sum_i w_i @f]
/// with zeta_i' = +-zeta_i on the side of b_j ((b_j* zeta_i').real.w >= 0: the principal log).
/// Its fixed point is the exponential barycenter of the poses: bi-invariant,
/// mean(C X_i D) = C mean(X_i) D, and for two poses sclerp(a, b, w_b / (w_a + w_b)). It stops
/// when an update step is within MeanDefaults<T>::tolerance() (half angle in radians;
/// translation relative to max(1, |t_i|)) or after MeanDefaults<T>::max_iterations steps.
/// @param poses n unit dual quaternions (either sign each).
/// @param weights n weights.
/// @param n the number of poses, >= 1.
/// @return The mean, the number of steps, and whether the last step was within the tolerance.
/// @pre The preconditions of blend().
/// @note Convergence is linear, fast for poses within a quarter turn of each other (docs/math.md
/// §8.3); for rotations spread over more than a half turn the principal logs jump and the
/// iteration may cycle: then `converged` is false and `pose` is the last iterate (it never loops
/// past max_iterations). NaN in the input gives an all-NaN pose, not converged.
template <class T>
[[nodiscard]] MeanResult<T> mean(const DualQuaternion<T>* poses, const T* weights, std::size_t n) {
    return mean(poses, weights, MeanDefaults<T>::tolerance(), MeanDefaults<T>::max_iterations, n);
}

/// @brief mean() of initializer lists. @pre as for the blend() of initializer lists.
template <class T>
[[nodiscard]] MeanResult<T> mean(std::initializer_list<DualQuaternion<T>> poses,
                                 std::initializer_list<scalar_t<T>> weights,
                                 scalar_t<T> tolerance = MeanDefaults<T>::tolerance(),
                                 int max_iterations = MeanDefaults<T>::max_iterations) {
    DUALQUAT_ASSERT(poses.size() == weights.size(), "mean: as many weights as poses are needed");
    const DualQuaternion<T>* p = poses.begin();
    const scalar_t<T>* w = weights.begin();
    return detail::mean_at<T>(
        [p](std::size_t i) { return p[i]; }, [w](std::size_t i) { return T(w[i]); },
        detail::shorter(poses.size(), weights.size()), T(tolerance), max_iterations);
}

/// @brief mean() of two contiguous containers. @pre as for the blend() of containers.
template <class Poses, class Weights, class T = detail::container_scalar_t<Poses>,
          std::enable_if_t<std::is_same_v<detail::element_of<const Weights>, T>, int> = 0>
[[nodiscard]] MeanResult<T> mean(const Poses& poses, const Weights& weights,
                                 scalar_t<T> tolerance = MeanDefaults<T>::tolerance(),
                                 int max_iterations = MeanDefaults<T>::max_iterations) {
    DUALQUAT_ASSERT(std::size(poses) == std::size(weights),
                    "mean: as many weights as poses are needed");
    const std::size_t n = detail::shorter(std::size(poses), std::size(weights));
    return mean(n == 0 ? nullptr : std::data(poses), n == 0 ? nullptr : std::data(weights),
                tolerance, max_iterations, n);
}

}  // namespace DUALQUAT_ABI
}  // namespace dualquat

#endif  // DUALQUAT_BLEND_HPP
