#ifndef DUALQUAT_TRAJECTORY_HPP
#define DUALQUAT_TRAJECTORY_HPP

/// @file
/// @brief Trajectories: keyframe tracks, the cumulative cubic B-spline on dual quaternions and
/// an interpolating C^1 spline (docs/math.md §10), with their velocities (the twists and the
/// interpolators' derivatives they use are in <dualquat/velocity.hpp>).

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdio>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include <dualquat/batch.hpp>
#include <dualquat/config.hpp>
#include <dualquat/conversions.hpp>
#include <dualquat/dual_quaternion.hpp>
#include <dualquat/expected.hpp>
#include <dualquat/interpolation.hpp>
#include <dualquat/power.hpp>
#include <dualquat/quaternion.hpp>
#include <dualquat/vector3.hpp>
#include <dualquat/velocity.hpp>

namespace dualquat {

namespace detail {
inline namespace DUALQUAT_ABI {

/// A number for a message: shortest form that shows the value ("nan", "inf", "0.5", "1e-09").
template <class T>
[[nodiscard]] std::string format_number(T x) {
    std::array<char, 32> buf{};
    std::snprintf(buf.data(), buf.size(), "%.9g", static_cast<double>(x));
    return buf.data();
}

/// A log Omega = omega + eps u (pure dual vector) of the splines as a dual angle times a line,
///   Omega = phi L,   phi = (theta + eps d) / 2,   L = (0, l) + eps (0, m),
/// from the screw (theta, d, l, m) of exp(Omega) (log = 1/2 (theta l, d l + theta m)):
/// theta = 2 |omega|, l = omega / |omega|, d = 2 u . l, m = u_perp / |omega|; omega = 0 is the
/// translation by 2 u (theta = 0, l = u / |u|, m = 0). L is a unit line (|l| = 1, l . m = 0,
/// so L^2 = -1), which makes exp(lambda Omega) = cos(lambda phi) + sin(lambda phi) L (K(13):
/// the power scales the dual angle and keeps the line), and a spline segment a sum over the
/// products of its lines (segment_corners, cumulative_product).
/// Where m is not representable (|omega| below |u_perp| / max: a rotation below 1e-32 rad in
/// float, 1e-300 in double, with a translation) the step is taken as its translation 2 u: the
/// rotation it leaves out moves no output by more than |omega| |t| (about 1e-26 absolute),
/// far below rounding.
template <class T>
struct LogStep {
    DualQuaternion<T> log;   ///< Omega
    DualNumber<T> phi;       ///< (theta + eps d) / 2
    DualQuaternion<T> line;  ///< L
};

template <class T>
[[nodiscard]] LogStep<T> log_step(const DualQuaternion<T>& log_dq) noexcept {
    const Vector3<T> w = vector_part(log_dq.real);
    const Vector3<T> u = vector_part(log_dq.dual);
    const Vector3<T> zero{T(0), T(0), T(0)};
    // phi = (|omega|, u . l) = (theta / 2, d / 2), L = (l, m).
    const auto step = [&log_dq](T half_angle, T half_distance, const Vector3<T>& l,
                                const Vector3<T>& m) {
        return LogStep<T>{log_dq, {half_angle, half_distance}, {pure(l), pure(m)}};
    };
    const auto translation_step = [&]() {
        if (u == zero) return step(T(0), T(0), {T(0), T(0), T(1)}, zero);
        const Direction<T> dir = unit_direction(u);
        return step(T(0), dir.length, dir.unit, zero);
    };
    if (w == zero) return translation_step();
    const Direction<T> dir = unit_direction(w);
    const T ul = dot(u, dir.unit);
    const Vector3<T> m = (u - ul * dir.unit) / dir.length;
    if (!(::dualquat::detail::math::isfinite(m.x) && ::dualquat::detail::math::isfinite(m.y) &&
          ::dualquat::detail::math::isfinite(m.z))) {
        return translation_step();
    }
    return step(dir.length, ul, dir.unit, m);
}

/// What a spline segment Q A_1 A_2 A_3 (A_j = exp(lambda_j phi_j L_j)) needs per sample: the
/// eight corner poses C_S = Q prod_{j in S} L_j (product in the order of j) for the subsets S of
/// its three steps, index s = sum_{j in S} 2^j (seven products, once per segment), and the dual
/// angles phi_j = (theta_j + eps d_j) / 2 as four lanes (the fourth zero).
template <class T>
struct SegmentCorners {
    DualQuaternion<T> p[8];
    T half_angle[4];     ///< theta_j / 2
    T half_distance[4];  ///< d_j / 2
};

template <class T>
[[nodiscard]] SegmentCorners<T> segment_corners(const DualQuaternion<T>& q,
                                                const LogStep<T>* omega) noexcept {
    SegmentCorners<T> c{};
    c.p[0] = q;
    for (std::size_t j = 0; j < 3; ++j) {
        const std::size_t bit = std::size_t(1) << j;
        for (std::size_t s = 0; s < bit; ++s) c.p[s | bit] = c.p[s] * omega[j].line;
        c.half_angle[j] = omega[j].phi.real;
        c.half_distance[j] = omega[j].phi.dual;
    }
    return c;
}

}  // namespace DUALQUAT_ABI
}  // namespace detail

// ------------------------------------------------------------------------- keyframe tracks

/// @brief The interpolator between two keys of a Track.
///
/// `seplerp` (rotation by SLERP, translation linear, per channel) is what most animation
/// engines and file formats do (glTF, FBX and Assimp channels, game engines' animation curves):
/// use it to reproduce their playback. `sclerp` moves along the screw between keys (constant
/// twist per segment, bi-invariant), `dlb` is the cheap screw-like blend (no transcendental
/// function; not of constant speed), `kenlerp` blends SEP and ScLERP by TrackOptions::beta.
enum class Interpolator { seplerp, dlb, sclerp, kenlerp };

/// @brief What a Track does at times before its first key and after its last.
/// - `clamp`: holds the end key (velocity zero);
/// - `loop`: repeats with the period t_last - t_first (the last key should equal the first
///   for a seamless loop; no segment is added from the last key back to the first);
/// - `extrapolate`: continues the end segment's interpolator past its keys (DLB saturates
///   there, docs/math.md 5.2: prefer another interpolator to extrapolate).
enum class TrackEnds { clamp, loop, extrapolate };

inline namespace DUALQUAT_ABI {

/// How a Track samples between and beyond its keys. (With Track in the per-configuration
/// namespace: its default member values make an inline constructor, config.hpp.)
template <class T>
struct TrackOptions {
    Interpolator interpolator = Interpolator::seplerp;  ///< between keys
    TrackEnds ends = TrackEnds::clamp;                  ///< before the first, after the last
    T beta = T(1);  ///< KenLERP's blend (0: SEP, 1: ScLERP); unused by the others
};

}  // namespace DUALQUAT_ABI

inline namespace DUALQUAT_ABI {

/// @brief Keyframes: strictly increasing times (any spacing) and unit poses, validated once
/// (docs/math.md §10.3).
///
/// Made by Track::try_make() only, which checks the data in every build (release too) and says
/// which element is wrong; a Track therefore always holds valid data and sampling has no
/// precondition. The poses are stored with their signs aligned (r_i . r_{i+1} >= 0), so the
/// sampled dual quaternions are continuous across keys (the transforms are those given).
/// (In the per-configuration namespace, config.hpp: its members compute, so a build with other
/// flags has its own Track type rather than sharing one copy of the code.)
template <class T>
class Track {
public:
    /// @brief A validated track, or the message that says what is wrong: no keys, as many times
    /// as poses, finite times, strictly increasing (sorted, no repeated time), finite and unit
    /// poses (within Tolerance<T>::unit(); normalize() data that drifted), finite beta.
    [[nodiscard]] static Expected<Track> try_make(std::vector<T> times,
                                                  std::vector<DualQuaternion<T>> poses,
                                                  TrackOptions<T> options = {}) {
        using E = Expected<Track>;
        if (times.size() != poses.size()) {
            return E::failure("Track: " + std::to_string(times.size()) + " times but " +
                              std::to_string(poses.size()) +
                              " poses; give exactly one time per pose");
        }
        if (times.empty()) {
            return E::failure("Track: no keys; a track needs at least one (time, pose) key");
        }
        if (!::dualquat::detail::math::isfinite(options.beta)) {
            return E::failure("Track: options.beta is " + detail::format_number(options.beta) +
                              "; the KenLERP blend must be finite");
        }
        for (std::size_t i = 0; i < times.size(); ++i) {
            const std::string at = "[" + std::to_string(i) + "]";
            if (!::dualquat::detail::math::isfinite(times[i])) {
                return E::failure("Track: times" + at + " is " + detail::format_number(times[i]) +
                                  "; key times must be finite");
            }
            if (i > 0 && !(times[i] > times[i - 1])) {
                return E::failure(
                    "Track: times" + at + " = " + detail::format_number(times[i]) +
                    (::dualquat::detail::equal(times[i], times[i - 1]) ? " repeats times["
                                                                       : " is before times[") +
                    std::to_string(i - 1) + "] = " + detail::format_number(times[i - 1]) +
                    "; key times must be strictly increasing (" +
                    (::dualquat::detail::equal(times[i], times[i - 1]) ? "remove the repeated key"
                                                                       : "sort the keys by time") +
                    ")");
            }
            const DualQuaternion<T>& z = poses[i];
            if (!detail::is_finite(z.real) || !detail::is_finite(z.dual)) {
                return E::failure("Track: poses" + at +
                                  " has a NaN or infinite component; poses must be finite");
            }
            if (!is_unit(z)) {
                return E::failure("Track: poses" + at +
                                  " is not a unit dual quaternion (|r|^2 - 1 = " +
                                  detail::format_number(dot(z.real, z.real) - T(1)) +
                                  ", r.d = " + detail::format_number(dot(z.real, z.dual)) +
                                  "); normalize() it, or check that it is a rigid transform");
            }
            if (i > 0 && dot(poses[i - 1].real, z.real) < T(0)) {
                poses[i] = -z;  // the same transform
            }
        }
        return E::success(Track(std::move(times), std::move(poses), options));
    }

    /// The key times, strictly increasing.
    [[nodiscard]] const std::vector<T>& times() const noexcept { return times_; }
    /// The key poses (signs aligned with their predecessors).
    [[nodiscard]] const std::vector<DualQuaternion<T>>& poses() const noexcept { return poses_; }
    /// The options given to try_make().
    [[nodiscard]] const TrackOptions<T>& options() const noexcept { return options_; }
    /// The number of keys.
    [[nodiscard]] std::size_t size() const noexcept { return times_.size(); }
    /// Per key interval, what the velocity needs besides the value (empty for DLB).
    [[nodiscard]] const std::vector<detail::SegmentRates<T>>& rates() const noexcept {
        return rates_;
    }
    /// Per key interval, 1 / (t_{i+1} - t_i): u = (t - t_i) times it (no division a sample).
    [[nodiscard]] const std::vector<T>& inverse_spacings() const noexcept { return inv_dt_; }

private:
    Track(std::vector<T> times, std::vector<DualQuaternion<T>> poses, TrackOptions<T> options)
        : times_(std::move(times)), poses_(std::move(poses)), options_(options) {
        for (std::size_t i = 0; i + 1 < times_.size(); ++i) {
            inv_dt_.push_back(T(1) / (times_[i + 1] - times_[i]));
        }
        if (options_.interpolator != Interpolator::dlb) {
            for (std::size_t i = 0; i + 1 < poses_.size(); ++i) {
                rates_.push_back(detail::segment_rates(poses_[i], poses_[i + 1]));
            }
        }
    }
    std::vector<T> times_;
    std::vector<DualQuaternion<T>> poses_;
    TrackOptions<T> options_;
    std::vector<detail::SegmentRates<T>> rates_;
    std::vector<T> inv_dt_;
};

}  // namespace DUALQUAT_ABI

namespace detail {
inline namespace DUALQUAT_ABI {

/// Where a time falls: segment i (keys i, i + 1), its parameter u and 1 / (t_{i+1} - t_i);
/// `hold` when a clamped end holds key i (velocity zero; t strictly outside the keys).
template <class T>
struct TrackSpot {
    std::size_t i;
    T u, inv_dt;
    bool hold;
};

/// The segment of t (largest i <= n - 2 with times[i] <= t, 0 before the first key) by binary
/// search: O(log n). NaN t gives some valid segment (and a NaN u).
template <class T>
[[nodiscard]] std::size_t find_segment(const std::vector<T>& times, T t) noexcept {
    const std::size_t last = times.size() - 2;
    const auto it =
        std::upper_bound(times.begin() + 1, times.begin() + std::ptrdiff_t(last) + 1, t);
    return std::size_t(it - times.begin()) - 1;
}

/// find_segment() starting from a hint (the previous sample's segment): galloping forward, so
/// sorted times cost O(1) amortized (O(log gap) each); times before the hint search from 0.
template <class T>
[[nodiscard]] std::size_t find_segment(const std::vector<T>& times, T t,
                                       std::size_t hint) noexcept {
    const std::size_t last = times.size() - 2;
    if (!(t >= times[hint])) {
        return find_segment(times, t);
    }
    std::size_t lo = hint;  // times[lo] <= t
    std::size_t step = 1;
    while (lo + step <= last && times[lo + step] <= t) {
        lo += step;
        step *= 2;
    }
    const std::size_t hi = std::min(lo + step, last + 1);  // candidates lo .. hi - 1
    const auto first = times.begin() + std::ptrdiff_t(lo) + 1;
    const auto it = std::upper_bound(first, times.begin() + std::ptrdiff_t(hi), t);
    return std::size_t(it - times.begin()) - 1;
}

template <class T>
[[nodiscard]] TrackSpot<T> locate(const Track<T>& track, T t, std::size_t hint, bool hinted) {
    const std::vector<T>& times = track.times();
    const std::size_t n = times.size();
    if (n == 1) {
        return {0, T(0), T(0), true};
    }
    const T t0 = times.front();
    const T t1 = times.back();
    switch (track.options().ends) {
        case TrackEnds::clamp:
            if (t < t0) return {0, T(0), T(0), true};
            if (t > t1) return {n - 1, T(0), T(0), true};
            break;
        case TrackEnds::loop:
            if (t < t0 || t >= t1) {
                const T period = t1 - t0;
                T k = ::dualquat::detail::math::fmod(t - t0, period);
                if (k < T(0)) k += period;
                t = t0 + k;
                if (!(t < t1)) t = t0;  // k + period rounded up to the period
            }
            break;
        case TrackEnds::extrapolate:
            break;
    }
    const std::size_t i =
        hinted ? find_segment(times, t, std::min(hint, n - 2)) : find_segment(times, t);
    const T inv_dt = track.inverse_spacings()[i];
    return {i, (t - times[i]) * inv_dt, inv_dt, false};
}

/// The interpolator's operation of batch.hpp: its kernel in lanes, and its scalar function
/// (`scalar`, what track_value calls).
template <Interpolator K, class T>
[[nodiscard]] auto batch_op(const Track<T>& track) {
    if constexpr (K == Interpolator::seplerp) {
        return SeplerpOp{};
    } else if constexpr (K == Interpolator::dlb) {
        return DlbOp{};
    } else if constexpr (K == Interpolator::sclerp) {
        return SclerpOp{};
    } else {
        return KenlerpOp<T>{{{{}, track.options().beta}}};
    }
}

template <Interpolator K, class T>
[[nodiscard]] DualQuaternion<T> track_value(const Track<T>& track, const TrackSpot<T>& s) {
    const DualQuaternion<T>& a = track.poses()[s.i];
    if (s.hold) return a;
    return batch_op<K>(track).scalar(a, track.poses()[s.i + 1], s.u);
}

/// d zeta / dt of segment s at its value z (zero where a clamped end holds): the derivative in u
/// from the interval's rates, divided by the interval, d/dt = (d/du) / (t_{i+1} - t_i).
template <Interpolator K, class T>
[[nodiscard]] DualQuaternion<T> track_derivative(const Track<T>& track, const TrackSpot<T>& s,
                                                 const DualQuaternion<T>& z) {
    if (s.hold) return {};
    const SegmentRates<T>& rates = track.rates()[s.i];
    DualQuaternion<T> d{};
    if constexpr (K == Interpolator::seplerp) {
        d = seplerp_derivative(z, rates);
    } else if constexpr (K == Interpolator::sclerp) {
        d = sclerp_derivative(z, rates);
    } else {
        d = kenlerp_derivative(z, rates, track.options().beta);
    }
    return s.inv_dt * d;
}

template <Interpolator K, class T>
[[nodiscard]] PoseVelocity<T> track_velocity(const Track<T>& track, const TrackSpot<T>& s) {
    const DualQuaternion<T>& a = track.poses()[s.i];
    if (s.hold) return {a, DualQuaternion<T>{}};
    if constexpr (K == Interpolator::dlb) {
        PoseVelocity<T> m = dlb_velocity(a, track.poses()[s.i + 1], s.u);
        m.derivative = s.inv_dt * m.derivative;
        return m;
    } else {
        // The value by the interpolator itself, the derivative from the interval's rates.
        const DualQuaternion<T> z = track_value<K>(track, s);
        return {z, track_derivative<K>(track, s, z)};
    }
}

/// The batch samples, 64 times at a time: their key intervals (galloping from the previous
/// one: O(1) amortized for sorted times), then the interpolator's batch kernel on the key pairs
/// (SIMD lanes, the scalar function's formulas: the same values as sample(track, t)), then
/// emit(k, spot, value) per time; a held end emits its key.
template <Interpolator K, class T, class Emit>
void sample_in_blocks(const Track<T>& track, const T* times, std::size_t n, const Emit& emit) {
    constexpr std::size_t block = 64;
    TrackSpot<T> spot[block];
    std::size_t ia[block];
    std::size_t ib[block];
    T u[block];
    DualQuaternion<T> z[block];
    const DualQuaternion<T>* poses = track.poses().data();
    std::size_t hint = 0;
    for (std::size_t k0 = 0; k0 < n; k0 += block) {
        const std::size_t m = std::min(block, n - k0);
        for (std::size_t j = 0; j < m; ++j) {
            spot[j] = locate(track, times[k0 + j], hint, true);
            hint = spot[j].hold ? hint : spot[j].i;
            ia[j] = spot[j].i;
            ib[j] = spot[j].hold ? spot[j].i : spot[j].i + 1;
            u[j] = spot[j].u;
        }
        checked_pair_loop<true>("sample(track)", batch_op<K>(track), IndexedIn<T>{poses, ia},
                                IndexedIn<T>{poses, ib}, u, AosOut<T>{z}, m);
        for (std::size_t j = 0; j < m; ++j) {
            emit(k0 + j, spot[j], spot[j].hold ? poses[ia[j]] : z[j]);
        }
    }
}

/// f(std::integral_constant<Interpolator, kind>{}): the interpolator chosen once, outside the
/// batch loops (the loop body then inlines one interpolator, not a switch over four).
template <class F>
decltype(auto) with_interpolator(Interpolator kind, F&& f) {
    switch (kind) {
        case Interpolator::dlb:
            return f(std::integral_constant<Interpolator, Interpolator::dlb>{});
        case Interpolator::sclerp:
            return f(std::integral_constant<Interpolator, Interpolator::sclerp>{});
        case Interpolator::kenlerp:
            return f(std::integral_constant<Interpolator, Interpolator::kenlerp>{});
        case Interpolator::seplerp:
            break;
    }
    return f(std::integral_constant<Interpolator, Interpolator::seplerp>{});
}

}  // namespace DUALQUAT_ABI
}  // namespace detail

inline namespace DUALQUAT_ABI {

/// @brief The track's pose at time t: the key interval [t_i, t_{i+1}) by binary search
/// (O(log n); the last interval is closed), then the track's interpolator at
/// u = (t - t_i) h_i with h_i = 1 / (t_{i+1} - t_i) (inverse_spacings(), formed once); the ends
/// by TrackOptions::ends.
/// @note NaN t gives a NaN pose (clamp and loop too); never undefined behaviour.
template <class T>
[[nodiscard]] DualQuaternion<T> sample(const Track<T>& track, scalar_t<T> t) {
    const detail::TrackSpot<T> s = detail::locate(track, T(t), 0, false);
    return detail::with_interpolator(track.options().interpolator, [&](auto kind) {
        return detail::track_value<decltype(kind)::value>(track, s);
    });
}

/// @brief The pose at time t and its time derivative (d zeta / dt; body_twist() and
/// world_twist() turn it into velocities). Clamped ends have zero velocity. At a key the
/// velocity is the one of the segment that starts there (tracks are C^0 at keys, not C^1).
template <class T>
[[nodiscard]] PoseVelocity<T> sample_velocity(const Track<T>& track, scalar_t<T> t) {
    const detail::TrackSpot<T> s = detail::locate(track, T(t), 0, false);
    return detail::with_interpolator(track.options().interpolator, [&](auto kind) {
        return detail::track_velocity<decltype(kind)::value>(track, s);
    });
}

/// @brief sample() at n times into out[0..n). Any order; for sorted (non-decreasing) times the
/// lookup costs O(1) amortized (the search starts from the previous sample's key interval). The
/// values come from the interpolator's batch kernel (batch.hpp: several times in SIMD lanes),
/// which runs the scalar function's formulas: the results are those of sample(track, t) (to
/// the last bit where the compiler does not contract multiply-adds).
/// @pre times and out point to n elements (out may not alias times).
template <class T>
void sample(const Track<T>& track, const T* times, DualQuaternion<T>* out, std::size_t n) {
    detail::with_interpolator(track.options().interpolator, [&](auto kind) {
        detail::sample_in_blocks<decltype(kind)::value>(
            track, times, n,
            [out](std::size_t k, const detail::TrackSpot<T>&, const DualQuaternion<T>& z) {
                out[k] = z;
            });
    });
}

/// @brief sample_velocity() at n times into out[0..n), with the lookup and (but for DLB, whose
/// derivative needs its blend) the batch kernels of the batch sample().
template <class T>
void sample_velocity(const Track<T>& track, const T* times, PoseVelocity<T>* out, std::size_t n) {
    detail::with_interpolator(track.options().interpolator, [&](auto kind) {
        constexpr Interpolator K = decltype(kind)::value;
        if constexpr (K == Interpolator::dlb) {  // its derivative needs the blend, not the value
            std::size_t hint = 0;
            for (std::size_t k = 0; k < n; ++k) {
                const detail::TrackSpot<T> s = detail::locate(track, times[k], hint, true);
                hint = s.hold ? hint : s.i;
                out[k] = detail::track_velocity<K>(track, s);
            }
        } else {
            detail::sample_in_blocks<K>(track, times, n,
                                        [&track, out](std::size_t k, const detail::TrackSpot<T>& s,
                                                      const DualQuaternion<T>& z) {
                                            out[k] = {z, detail::track_derivative<K>(track, s, z)};
                                        });
        }
    });
}

// ------------------------------------------------------------- cumulative cubic B-spline

}  // namespace DUALQUAT_ABI

/// @brief How a B-spline treats rotation and translation.
/// - `coupled`: on dual quaternions, the screw-coupled form (Kim, Kim & Shin 1995 on SE(3)):
///   left- and right-invariant;
/// - `split`: translation as a cubic B-spline in R^3, rotation as the cumulative B-spline on
///   S^3 (Basalt's and Sophus' R^3 x SO(3)): left-invariant only (it depends on the body origin).
enum class SplineForm { coupled, split };

inline namespace DUALQUAT_ABI {

/// @brief A uniform C^2 cumulative cubic B-spline through (near) control poses Q_0..Q_{n-1},
/// docs/math.md §10.4. Segment i (i = 0..n-4) spans the times [t0 + i dt, t0 + (i+1) dt]:
/// @f[ \zeta(u) = Q_i\prod_{j=1}^{3}\exp\big(\tilde B_j(u)\,\Omega_{i+j}\big),\qquad \Omega_k = \log(Q_{k-1}^*Q_k) @f]
/// with the cumulative basis @f$ \tilde B_1 = (5 + 3u - 3u^2 + u^3)/6 @f$,
/// @f$ \tilde B_2 = (1 + 3u + 3u^2 - 2u^3)/6 @f$, @f$ \tilde B_3 = u^3/6 @f$ (Kim, Kim & Shin,
/// "A general construction scheme for unit quaternion curves with simple high order
/// derivatives", SIGGRAPH 1995). It approximates the control poses (it does not pass through
/// them). Made by try_make() only, which validates the data in every build.
/// (In the per-configuration namespace, config.hpp: its members compute, so a build with other
/// flags has its own CubicBSpline type rather than sharing one copy of the code.)
template <class T>
class CubicBSpline {
public:
    /// @brief A validated spline, or why not: at least 4 control poses, finite t0, finite
    /// dt > 0, finite and unit poses (within Tolerance<T>::unit()). Signs are aligned
    /// (r_k . r_{k+1} >= 0) and the logs of consecutive differences computed once here.
    [[nodiscard]] static Expected<CubicBSpline> try_make(scalar_t<T> t0, scalar_t<T> dt,
                                                         std::vector<DualQuaternion<T>> controls,
                                                         SplineForm form = SplineForm::coupled) {
        using E = Expected<CubicBSpline>;
        const T start = t0;
        const T step = dt;
        if (controls.size() < 4) {
            return E::failure("CubicBSpline: " + std::to_string(controls.size()) +
                              " control poses; a cubic B-spline needs at least 4");
        }
        if (!::dualquat::detail::math::isfinite(start)) {
            return E::failure("CubicBSpline: t0 is " + detail::format_number(start) +
                              "; the start time must be finite");
        }
        if (!(step > T(0)) || !::dualquat::detail::math::isfinite(step)) {
            return E::failure("CubicBSpline: dt is " + detail::format_number(step) +
                              "; the knot spacing must be finite and positive");
        }
        for (std::size_t k = 0; k < controls.size(); ++k) {
            const std::string at = "controls[" + std::to_string(k) + "]";
            const DualQuaternion<T>& z = controls[k];
            if (!detail::is_finite(z.real) || !detail::is_finite(z.dual)) {
                return E::failure("CubicBSpline: " + at +
                                  " has a NaN or infinite component; poses must be finite");
            }
            if (!is_unit(z)) {
                return E::failure(
                    "CubicBSpline: " + at + " is not a unit dual quaternion (|r|^2 - 1 = " +
                    detail::format_number(dot(z.real, z.real) - T(1)) +
                    ", r.d = " + detail::format_number(dot(z.real, z.dual)) + "); normalize() it");
            }
            if (k > 0 && dot(controls[k - 1].real, z.real) < T(0)) {
                controls[k] = -z;
            }
        }
        CubicBSpline s(start, step, std::move(controls), form);
        return E::success(std::move(s));
    }

    /// The time of the first knot.
    [[nodiscard]] T t0() const noexcept { return t0_; }
    /// The knot spacing.
    [[nodiscard]] T dt() const noexcept { return dt_; }
    /// 1 / dt (the derivatives' time scale, one division at construction).
    [[nodiscard]] T inverse_dt() const noexcept { return inv_dt_; }
    /// Coupled or split.
    [[nodiscard]] SplineForm form() const noexcept { return form_; }
    /// The control poses (signs aligned).
    [[nodiscard]] const std::vector<DualQuaternion<T>>& controls() const noexcept {
        return controls_;
    }
    /// Number of segments, n - 3; the spline's times are [t0, t0 + segments() dt].
    [[nodiscard]] std::size_t segments() const noexcept { return controls_.size() - 3; }
    /// Omega_k = log(Q_{k-1}* Q_k) for k = 1..n-1 at [k - 1] (split: of the rotations only),
    /// each also as its dual angle and line (Omega = phi L).
    [[nodiscard]] const std::vector<detail::LogStep<T>>& steps() const noexcept { return steps_; }
    /// Per segment i the eight corner poses Q_i prod_{j in S} L_{i+j} (docs/math.md §10.4;
    /// split: of the rotations only): eight poses of storage per segment.
    [[nodiscard]] const std::vector<detail::SegmentCorners<T>>& corners() const noexcept {
        return corners_;
    }
    /// The control translations (split form; empty for coupled).
    [[nodiscard]] const std::vector<Vector3<T>>& translations() const noexcept {
        return translations_;
    }

private:
    CubicBSpline(T t0, T dt, std::vector<DualQuaternion<T>> controls, SplineForm form)
        : t0_(t0), dt_(dt), inv_dt_(T(1) / dt), form_(form), controls_(std::move(controls)) {
        for (std::size_t k = 1; k < controls_.size(); ++k) {
            const DualQuaternion<T>& a = controls_[k - 1];
            const DualQuaternion<T>& b = controls_[k];
            if (form_ == SplineForm::coupled) {
                steps_.push_back(detail::log_step(log(normalize(conjugate(a) * b))));
            } else {
                steps_.push_back(
                    detail::log_step(log(from_rotation(normalize(conjugate(a.real) * b.real)))));
            }
        }
        if (form_ == SplineForm::split) {
            for (const DualQuaternion<T>& z : controls_) {
                translations_.push_back(translation(z));
            }
        }
        for (std::size_t i = 0; i + 3 < controls_.size(); ++i) {
            const DualQuaternion<T>& q = controls_[i];
            corners_.push_back(detail::segment_corners(
                form_ == SplineForm::coupled ? q : from_rotation(q.real), steps_.data() + i));
        }
    }
    T t0_, dt_, inv_dt_;
    SplineForm form_;
    std::vector<DualQuaternion<T>> controls_;
    std::vector<detail::LogStep<T>> steps_;
    std::vector<detail::SegmentCorners<T>> corners_;
    std::vector<Vector3<T>> translations_;
};

}  // namespace DUALQUAT_ABI

namespace detail {
inline namespace DUALQUAT_ABI {

/// The cumulative cubic basis B~_1..3 (u) and its first two derivatives in u (four lanes, the
/// fourth zero, as the sines are taken).
template <class T>
struct CumulativeBasis {
    T b[4], d1[4], d2[4];
};
template <class T>
[[nodiscard]] constexpr CumulativeBasis<T> cumulative_cubic_basis(T u) noexcept {
    const T u2 = u * u;
    const T u3 = u2 * u;
    const T v = T(1) - u;
    const T sixth = T(1) / T(6);  // a product, not three divisions
    return {{(T(5) + T(3) * u - T(3) * u2 + u3) * sixth,
             (T(1) + T(3) * u + T(3) * u2 - T(2) * u3) * sixth, u3 * sixth, T(0)},
            {v * v / T(2), (T(1) + T(2) * u - T(2) * u2) / T(2), u2 / T(2), T(0)},
            {u - T(1), T(1) - T(2) * u, u, T(0)}};
}

/// The basis with its derivatives in time: d/dt = (d/du) / h for a segment of duration h, so the
/// products below give time derivatives directly.
template <class T>
[[nodiscard]] constexpr CumulativeBasis<T> in_time(CumulativeBasis<T> k, T inv_h) noexcept {
    const T inv_h2 = inv_h * inv_h;
    k.d1[0] *= inv_h, k.d1[1] *= inv_h, k.d1[2] *= inv_h;
    k.d2[0] *= inv_h2, k.d2[1] *= inv_h2, k.d2[2] *= inv_h2;
    return k;
}

/// times_dual_number() for a pose in a shape, with the dual number as two shape scalars.
template <class S, class Q>
[[nodiscard]] DUALQUAT_INLINE Pose<Q> times_dual_number(const Pose<Q>& x, const S& a,
                                                        const S& b) noexcept {
    return {a * x.r, a * x.d + b * x.r};
}

/// A dual number with its first Order derivatives (of a scalar or lane type V): the
/// coefficients of the corner form below.
template <int Order, class V>
struct DualJet {
    DualNumber<V> d[static_cast<std::size_t>(Order) + 1];
};

template <class V>
[[nodiscard]] DUALQUAT_INLINE constexpr DualNumber<V> operator+(const DualNumber<V>& a,
                                                                const DualNumber<V>& b) noexcept {
    return {a.real + b.real, a.dual + b.dual};
}
template <class V>
[[nodiscard]] DUALQUAT_INLINE constexpr DualNumber<V> operator-(const DualNumber<V>& a,
                                                                const DualNumber<V>& b) noexcept {
    return {a.real - b.real, a.dual - b.dual};
}
/// (a + eps b)(c + eps d) = ac + eps (ad + bc).
template <class V>
[[nodiscard]] DUALQUAT_INLINE constexpr DualNumber<V> operator*(const DualNumber<V>& a,
                                                                const DualNumber<V>& b) noexcept {
    return {a.real * b.real, a.real * b.dual + a.dual * b.real};
}

/// Leibniz: (fg)' = f'g + fg', (fg)'' = f''g + 2f'g' + fg''.
template <int Order, class V>
[[nodiscard]] DUALQUAT_INLINE constexpr DualJet<Order, V> operator*(
    const DualJet<Order, V>& f, const DualJet<Order, V>& g) noexcept {
    DualJet<Order, V> r{};
    r.d[0] = f.d[0] * g.d[0];
    if constexpr (Order >= 1) r.d[1] = f.d[1] * g.d[0] + f.d[0] * g.d[1];
    if constexpr (Order >= 2) {
        const DualNumber<V> mixed = f.d[1] * g.d[1];
        r.d[2] = f.d[2] * g.d[0] + (mixed + mixed) + f.d[0] * g.d[2];
    }
    return r;
}

/// The cosine and sine of a factor's dual angle lambda phi (lambda = B~_j(u)) with their
/// derivatives, from sin h and cos h, h = lambda theta / 2:
///   c = cos h - eps hd sin h,  s = sin h + eps hd cos h  (hd = lambda d / 2),
///   c' = -v s,  s' = v c,  c'' = -w s - v^2 c,  s'' = w c - v^2 s  (v = lambda' phi,
///   w = lambda'' phi),
/// per lane of V (one factor per lane, or V a scalar).
template <int Order, class V>
struct FactorJets {
    DualJet<Order, V> cos, sin;
};
template <int Order, class V>
[[nodiscard]] DUALQUAT_INLINE FactorJets<Order, V> factor_jets(const SinCos<V>& h, V lambda,
                                                               V lambda1, V lambda2,
                                                               const DualNumber<V>& phi) noexcept {
    const V hd = lambda * phi.dual;
    FactorJets<Order, V> f{};
    const DualNumber<V> c{h.cos, -(hd * h.sin)};
    const DualNumber<V> s{h.sin, hd * h.cos};
    f.cos.d[0] = c;
    f.sin.d[0] = s;
    if constexpr (Order >= 1) {
        const DualNumber<V> v{lambda1 * phi.real, lambda1 * phi.dual};
        const DualNumber<V> vs = v * s;
        f.cos.d[1] = {-vs.real, -vs.dual};
        f.sin.d[1] = v * c;
        if constexpr (Order >= 2) {
            const DualNumber<V> w{lambda2 * phi.real, lambda2 * phi.dual};
            const DualNumber<V> v2 = v * v;
            const DualNumber<V> ws = w * s;
            f.cos.d[2] = DualNumber<V>{-ws.real, -ws.dual} - v2 * c;
            f.sin.d[2] = w * c - v2 * s;
        }
    }
    return f;
}

/// A pose and its first Order derivatives.
template <int Order, class T>
struct PoseJet {
    DualQuaternion<T> d[static_cast<std::size_t>(Order) + 1];
};

/// zeta = Q_i A_1 A_2 A_3 with A_j = exp(B~_j Omega_j) = cos(B~_j phi_j) + sin(B~_j phi_j) L_j,
/// and its derivatives up to Order (in u, or in time with in_time()), docs/math.md §10.4.
/// Dual numbers commute with dual quaternions, so the product expands over the corners:
///   zeta = sum_S a_S C_S,   a_S = prod_{j in S} s_j prod_{j not in S} c_j
/// (c_j, s_j the dual cosine and sine of factor j, C_S = Q_i prod_{j in S} L_j, precomputed),
/// and a derivative acts on the dual-number coefficients only: zeta^(k) = sum_S a_S^(k) C_S.
/// Per sample: one sine and cosine per factor, the eight coefficients with their derivatives
/// (three jet products where a register holds four lanes, the three factors spread over the
/// lanes as x_1 x_2 with x_1 = (c, s, c, s), x_2 = (c, c, s, s), times c_3 or s_3), then eight
/// dual numbers times a pose per derivative, in the scalar shape (registers); no
/// dual-quaternion product (the chain z_j = z_{j-1} A_j takes five for value and velocity, the
/// textbook product rule twelve). The sines are the library's sincos (<cmath> for an angle
/// beyond its reduction range).
template <int Order, class T>
[[nodiscard]] PoseJet<Order, T> cumulative_product(const SegmentCorners<T>& corners,
                                                   const CumulativeBasis<T>& k) {
    using Q = ScalarShape<T>;
    constexpr std::size_t orders = static_cast<std::size_t>(Order) + 1;
    T coef[orders][2][8];  // a_S^(o): [o][real, dual][s], all written below
#if DUALQUAT_SIMD
    using P = simd::Pack<T, 16, sizeof(T) / 4>;  // four lanes: factor j in lane j
    using Jet = DualJet<Order, P>;
    const P lambda = simd::load<P>(k.b);
    const DualNumber<P> phi{simd::load<P>(corners.half_angle),
                            simd::load<P>(corners.half_distance)};
    SinCos<P> h = sincos_reduced(lambda * phi.real);
    if (simd::any(h.outside)) {  // an angle beyond the reduction range: <cmath>
        T x[4]{};
        T sn[4]{};
        T cs[4]{};
        simd::store(x, lambda * phi.real);
        for (std::size_t j = 0; j < 4; ++j) {
            const SinCos<T> one = sincos(x[j]);
            sn[j] = one.sin;
            cs[j] = one.cos;
        }
        h.sin = simd::load<P>(sn);
        h.cos = simd::load<P>(cs);
    }
    const FactorJets<Order, P> f =
        factor_jets<Order>(h, lambda, simd::load<P>(k.d1), simd::load<P>(k.d2), phi);
    // Lane patterns of the factors: pick<I...> takes lane I of (cos lanes, sin lanes).
    const auto spread = [](const Jet& c, const Jet& s, auto pattern) DUALQUAT_LAMBDA_INLINE {
        Jet out{};
        for (std::size_t o = 0; o < orders; ++o) {
            out.d[o] = {pattern(c.d[o].real, s.d[o].real), pattern(c.d[o].dual, s.d[o].dual)};
        }
        return out;
    };
    const Jet x1 = spread(f.cos, f.sin, [](P c, P s) { return simd::pick<0, 4, 0, 4>(c, s); });
    const Jet x2 = spread(f.cos, f.sin, [](P c, P s) { return simd::pick<1, 1, 5, 5>(c, s); });
    const Jet x3c = spread(f.cos, f.sin, [](P c, P s) { return simd::pick<2, 2, 2, 2>(c, s); });
    const Jet x3s = spread(f.cos, f.sin, [](P c, P s) { return simd::pick<6, 6, 6, 6>(c, s); });
    const Jet pair = x1 * x2;
    const Jet lo = pair * x3c;  // s = 0..3
    const Jet hi = pair * x3s;  // s = 4..7
    for (std::size_t o = 0; o < orders; ++o) {
        simd::store(coef[o][0], lo.d[o].real);
        simd::store(coef[o][1], lo.d[o].dual);
        simd::store(coef[o][0] + 4, hi.d[o].real);
        simd::store(coef[o][1] + 4, hi.d[o].dual);
    }
#else
    FactorJets<Order, T> f[3];
    for (std::size_t j = 0; j < 3; ++j) {
        f[j] = factor_jets<Order>(sincos(k.b[j] * corners.half_angle[j]), k.b[j], k.d1[j], k.d2[j],
                                  {corners.half_angle[j], corners.half_distance[j]});
    }
    const auto x = [&f](std::size_t j, std::size_t bit) { return bit ? f[j].sin : f[j].cos; };
    for (std::size_t s = 0; s < 8; ++s) {
        const DualJet<Order, T> a = x(0, s & 1) * x(1, (s >> 1) & 1) * x(2, s >> 2);
        for (std::size_t o = 0; o < orders; ++o) {
            coef[o][0][s] = a.d[o].real;
            coef[o][1][s] = a.d[o].dual;
        }
    }
#endif
    Pose<Q> out[orders]{};
    for (std::size_t s = 0; s < 8; ++s) {
        const Pose<Q> c = scalar_pose(corners.p[s]);
        simd::each<orders>([&](auto oc) DUALQUAT_LAMBDA_INLINE {
            constexpr std::size_t o = decltype(oc)::value;
            out[o] = out[o] + times_dual_number(c, from_lanes<Q>(coef[o][0][s]),
                                                from_lanes<Q>(coef[o][1][s]));
        });
    }
    PoseJet<Order, T> r{};
    for (std::size_t o = 0; o < orders; ++o) r.d[o] = to_dual_quaternion(out[o]);
    return r;
}

/// Segment i at u, derivatives in time (d/dt = (d/du) / dt).
template <int Order, class T>
[[nodiscard]] PoseJet<Order, T> bspline_segment(const CubicBSpline<T>& s, std::size_t i, T u) {
    const CumulativeBasis<T> k = in_time(cumulative_cubic_basis(u), s.inverse_dt());
    PoseJet<Order, T> rot = cumulative_product<Order>(s.corners()[i], k);
    if (s.form() == SplineForm::coupled) return rot;
    // Split: the rotation by the same product on rotations (dual parts zero), the translation
    // p = p_i + sum B~_j (p_{i+j} - p_{i+j-1}); then zeta = r + eps 1/2 p r and its derivatives.
    const Vector3<T>* p = s.translations().data() + i;
    Vector3<T> pos = p[0];
    Vector3<T> vel{T(0), T(0), T(0)};
    Vector3<T> acc{T(0), T(0), T(0)};
    for (std::size_t j = 0; j < 3; ++j) {
        const Vector3<T> dp = p[j + 1] - p[j];
        pos = pos + k.b[j] * dp;
        vel = vel + k.d1[j] * dp;
        acc = acc + k.d2[j] * dp;
    }
    const Quaternion<T> P = pure(pos);
    const Quaternion<T> V = pure(vel);
    const Quaternion<T> r = rot.d[0].real;
    rot.d[0].dual = T(0.5) * (P * r);
    if constexpr (Order >= 1) rot.d[1].dual = T(0.5) * (V * r + P * rot.d[1].real);
    if constexpr (Order >= 2) {
        rot.d[2].dual = T(0.5) * (pure(acc) * r + T(2) * (V * rot.d[1].real) + P * rot.d[2].real);
    }
    return rot;
}

/// The public derivative aggregates of a pose jet.
template <class T>
[[nodiscard]] PoseVelocity<T> velocity_of(const PoseJet<1, T>& z) noexcept {
    return {z.d[0], z.d[1]};
}
template <class T>
[[nodiscard]] PoseAcceleration<T> acceleration_of(const PoseJet<2, T>& z) noexcept {
    return {z.d[0], z.d[1], z.d[2]};
}

/// The segment of t and its parameter: i = floor((t - t0) / dt) within [0, segments - 1],
/// u = (t - t0) / dt - i (outside [0, 1] beyond the ends: the end polynomials continue).
/// NaN t gives segment 0 and a NaN u.
template <class T>
[[nodiscard]] std::pair<std::size_t, T> bspline_locate(const CubicBSpline<T>& s, T t) noexcept {
    const T x = (t - s.t0()) / s.dt();
    T f = std::floor(x);
    const T last = T(s.segments() - 1);
    if (!(f >= T(0))) f = T(0);
    if (f > last) f = last;
    return {static_cast<std::size_t>(f), x - f};
}

}  // namespace DUALQUAT_ABI
}  // namespace detail

inline namespace DUALQUAT_ABI {

/// @brief Segment `segment` at parameter u with the first and second time derivatives.
/// @pre segment < spline.segments() (checked; with checks off it is clamped).
template <class T>
[[nodiscard]] PoseAcceleration<T> sample_segment(const CubicBSpline<T>& spline, std::size_t segment,
                                                 scalar_t<T> u) {
    DUALQUAT_ASSERT(segment < spline.segments(), "sample_segment: no such segment");
    return detail::acceleration_of(
        detail::bspline_segment<2>(spline, std::min(segment, spline.segments() - 1), T(u)));
}

/// @brief The spline's pose at time t (outside [t0, t0 + segments dt] the end segments'
/// polynomials continue). NaN t gives NaN.
template <class T>
[[nodiscard]] DualQuaternion<T> sample(const CubicBSpline<T>& spline, scalar_t<T> t) {
    const auto [i, u] = detail::bspline_locate(spline, T(t));
    return detail::bspline_segment<0>(spline, i, u).d[0];
}

/// @brief The pose and its time derivative (sixteen dual numbers times a corner pose, no
/// dual-quaternion product: docs/math.md §10.4; body_twist() for velocities).
template <class T>
[[nodiscard]] PoseVelocity<T> sample_velocity(const CubicBSpline<T>& spline, scalar_t<T> t) {
    const auto [i, u] = detail::bspline_locate(spline, T(t));
    return detail::velocity_of(detail::bspline_segment<1>(spline, i, u));
}

/// @brief The pose with its first and second time derivatives (C^2 across segments).
template <class T>
[[nodiscard]] PoseAcceleration<T> sample_acceleration(const CubicBSpline<T>& spline,
                                                      scalar_t<T> t) {
    const auto [i, u] = detail::bspline_locate(spline, T(t));
    return detail::acceleration_of(detail::bspline_segment<2>(spline, i, u));
}

// -------------------------------------------------- interpolating C^1 spline (cumulative Hermite)

}  // namespace DUALQUAT_ABI

namespace detail {
inline namespace DUALQUAT_ABI {

/// The cumulative cubic Bernstein basis (Kim, Kim & Shin 1995, the Hermite/Bezier form):
/// 1 - (1 - u)^3, 3u^2 - 2u^3, u^3, with derivatives in u.
template <class T>
[[nodiscard]] constexpr CumulativeBasis<T> cumulative_bernstein_basis(T u) noexcept {
    const T v = T(1) - u;
    const T u2 = u * u;
    return {{T(1) - v * v * v, T(3) * u2 - T(2) * u2 * u, u2 * u, T(0)},
            {T(3) * v * v, T(6) * u * v, T(3) * u2, T(0)},
            {T(-6) * v, T(6) - T(12) * u, T(6) * u, T(0)}};
}

}  // namespace DUALQUAT_ABI
}  // namespace detail

inline namespace DUALQUAT_ABI {

/// @brief A C^1 spline through every key (t_i, zeta_i), any spacing: on each interval the
/// cumulative cubic Hermite curve of Kim, Kim & Shin (1995) on dual quaternions, with body
/// velocities at the keys from the neighbours (docs/math.md §10.5):
/// @f[ \zeta(u) = \zeta_i\,e^{\tilde\beta_1(u)\,\omega_1}e^{\tilde\beta_2(u)\,\omega_2}e^{\tilde\beta_3(u)\,\omega_3},\quad \omega_1 = \tfrac{h_i}{3}\xi_i,\ \omega_3 = \tfrac{h_i}{3}\xi_{i+1},\ \omega_2 = \log\big(e^{-\omega_1}\zeta_i^*\zeta_{i+1}e^{-\omega_3}\big) @f]
/// @f[ \xi_i = \frac{h_i\,\ell_{i-1} + h_{i-1}\,\ell_i}{h_{i-1} + h_i},\qquad \ell_k = \frac{\log(\zeta_k^*\zeta_{k+1})}{h_k} @f]
/// (xi = zeta* zeta', half the body twist; one-sided at the end keys). It passes through every
/// key, its body velocity at key i is 2 xi_i from both sides (C^1; not C^2), it is bi-invariant,
/// and keys on one screw at a uniform rate give ScLERP exactly. Outside the keys' times the end
/// intervals' curves continue. Made by try_make() only.
/// (In the per-configuration namespace, config.hpp: its members compute, so a build with other
/// flags has its own InterpolatingSpline type rather than sharing one copy of the code.)
template <class T>
class InterpolatingSpline {
public:
    /// @brief A validated spline, or why not: the checks of Track::try_make (at least one key,
    /// one time per pose, finite strictly increasing times, finite unit poses).
    [[nodiscard]] static Expected<InterpolatingSpline> try_make(
        std::vector<T> times, std::vector<DualQuaternion<T>> poses) {
        Expected<Track<T>> track = Track<T>::try_make(std::move(times), std::move(poses));
        if (!track) {
            std::string message = track.error();
            message.replace(0, 5, "InterpolatingSpline");  // "Track" -> the type the caller made
            return Expected<InterpolatingSpline>::failure(std::move(message));
        }
        return Expected<InterpolatingSpline>::success(
            InterpolatingSpline(std::move(track).value()));
    }

    /// The key times.
    [[nodiscard]] const std::vector<T>& times() const noexcept { return keys_.times(); }
    /// The keys, signs aligned (r_i . r_{i+1} >= 0).
    [[nodiscard]] const std::vector<DualQuaternion<T>>& poses() const noexcept {
        return keys_.poses();
    }
    /// omega_1, omega_2, omega_3 of interval i at [3 i .. 3 i + 2] (u units).
    [[nodiscard]] const std::vector<detail::LogStep<T>>& segment_logs() const noexcept {
        return omega_;
    }
    /// Per interval the eight corner poses zeta_i prod_{j in S} L_j of its three steps.
    [[nodiscard]] const std::vector<detail::SegmentCorners<T>>& corners() const noexcept {
        return corners_;
    }

private:
    explicit InterpolatingSpline(Track<T> keys) : keys_(std::move(keys)) {
        const std::vector<T>& t = keys_.times();
        const std::vector<DualQuaternion<T>>& z = keys_.poses();
        const std::size_t n = t.size();
        if (n < 2) return;
        std::vector<DualQuaternion<T>> rate(n - 1);  // l_k
        for (std::size_t k = 0; k + 1 < n; ++k) {
            rate[k] = (T(1) / (t[k + 1] - t[k])) * log(normalize(conjugate(z[k]) * z[k + 1]));
        }
        std::vector<DualQuaternion<T>> xi(n);
        xi[0] = rate[0];
        xi[n - 1] = rate[n - 2];
        for (std::size_t k = 1; k + 1 < n; ++k) {
            const T h0 = t[k] - t[k - 1];
            const T h1 = t[k + 1] - t[k];
            xi[k] = (T(1) / (h0 + h1)) * (h1 * rate[k - 1] + h0 * rate[k]);
        }
        for (std::size_t k = 0; k + 1 < n; ++k) {
            const T h = t[k + 1] - t[k];
            const DualQuaternion<T> w1 = (h / T(3)) * xi[k];
            const DualQuaternion<T> w3 = (h / T(3)) * xi[k + 1];
            DualQuaternion<T> mid =
                normalize(exp(T(-1) * w1) * conjugate(z[k]) * z[k + 1] * exp(T(-1) * w3));
            // The principal log (w >= 0): the short way for the middle factor; the curve then
            // ends at -zeta_{k+1} for tangents that turn it past pi (the same pose).
            if (mid.real.w < T(0)) mid = -mid;
            omega_.push_back(detail::log_step(w1));
            omega_.push_back(detail::log_step(log(mid)));
            omega_.push_back(detail::log_step(w3));
            corners_.push_back(detail::segment_corners(z[k], omega_.data() + 3 * k));
        }
    }
    Track<T> keys_;
    std::vector<detail::LogStep<T>> omega_;
    std::vector<detail::SegmentCorners<T>> corners_;
};

}  // namespace DUALQUAT_ABI

namespace detail {
inline namespace DUALQUAT_ABI {

template <int Order, class T>
[[nodiscard]] PoseJet<Order, T> interpolating_eval(const InterpolatingSpline<T>& s, T t) {
    const std::vector<T>& times = s.times();
    if (times.size() == 1) {
        PoseJet<Order, T> still{};
        still.d[0] = s.poses()[0];
        return still;
    }
    const std::size_t i = find_segment(times, t);
    const T h = times[i + 1] - times[i];
    return cumulative_product<Order>(
        s.corners()[i], in_time(cumulative_bernstein_basis((t - times[i]) / h), T(1) / h));
}

}  // namespace DUALQUAT_ABI
}  // namespace detail

inline namespace DUALQUAT_ABI {

/// @brief The interpolating spline at time t (interval by binary search, O(log n)).
template <class T>
[[nodiscard]] DualQuaternion<T> sample(const InterpolatingSpline<T>& spline, scalar_t<T> t) {
    return detail::interpolating_eval<0>(spline, T(t)).d[0];
}
/// @brief The pose and its time derivative.
template <class T>
[[nodiscard]] PoseVelocity<T> sample_velocity(const InterpolatingSpline<T>& spline, scalar_t<T> t) {
    return detail::velocity_of(detail::interpolating_eval<1>(spline, T(t)));
}
/// @brief The pose with its first and second time derivatives (the second jumps at keys).
template <class T>
[[nodiscard]] PoseAcceleration<T> sample_acceleration(const InterpolatingSpline<T>& spline,
                                                      scalar_t<T> t) {
    return detail::acceleration_of(detail::interpolating_eval<2>(spline, T(t)));
}

}  // namespace DUALQUAT_ABI
}  // namespace dualquat

#endif  // DUALQUAT_TRAJECTORY_HPP
