// Trajectories (<dualquat/trajectory.hpp>): a 1000-key track sampled with velocity at 10^6
// sorted times, and the cumulative B-spline with velocity, against one scalar sclerp (the row
// sclerp/dualquat of bench_sclerp.cpp, in the same binary) and against the textbook B-spline: the
// definition evaluated per sample with exp and products, its derivative by the product rule, the
// per-segment logs of the control-point differences precomputed once.

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <vector>

#include <dualquat/trajectory.hpp>

#include "bench_common.hpp"

namespace dqbench {
namespace {

constexpr int kSection = 40;  // after the batch kernels
constexpr std::size_t kKeys = 1000;
constexpr std::size_t kTimes = 1000000;
constexpr std::size_t kBlock = 1024;  // the batch sample's output, reused (cache-resident)

/// kKeys poses on a random walk (relative angles up to 1.5 rad, steps up to 2 units).
template <class T>
std::vector<DQ<T>> walk(std::size_t n) {
    Rng rng{seed + 7};
    std::vector<DQ<T>> z{
        dq::from_rotation_translation(random_rotation<T>(rng), random_vector<T>(rng, 10))};
    for (std::size_t i = 1; i < n; ++i) {
        const DQ<T> step = dq::from_rotation_translation(
            dq::slerp(dq::Quaternion<T>::identity(), random_rotation<T>(rng), T(0.3)),
            random_vector<T>(rng, 1));
        z.push_back(dq::normalize(z.back() * step));
    }
    return z;
}

template <class T>
struct TrackInputs {
    dq::Track<T> track;
    std::vector<T> times;  // kTimes sorted times over the whole track

    static TrackInputs make(dq::Interpolator kind) {
        Rng rng{seed + 8};
        std::vector<T> key_times{T(0)};
        for (std::size_t i = 1; i < kKeys; ++i) {
            key_times.push_back(key_times.back() + static_cast<T>(rng.uniform(0.02, 0.06)));
        }
        dq::TrackOptions<T> o;
        o.interpolator = kind;
        auto e = dq::Track<T>::try_make(key_times, walk<T>(kKeys), o);
        TrackInputs in{std::move(e).value(), {}};
        const T span = key_times.back() - key_times.front();
        for (std::size_t k = 0; k < kTimes; ++k) {
            in.times.push_back(span * static_cast<T>(k) / static_cast<T>(kTimes));
        }
        return in;
    }
};

/// Value and velocity at 10^6 sorted times through the batch sample_velocity, in blocks of
/// kBlock; items = samples.
template <class T, dq::Interpolator Kind>
void track_velocity(benchmark::State& state) {
    static const TrackInputs<T> in = TrackInputs<T>::make(Kind);  // one per T and Kind
    std::vector<dq::PoseVelocity<T>> out(kBlock);
    for (auto _ : state) {
        for (std::size_t k = 0; k < kTimes; k += kBlock) {
            const std::size_t n = std::min(kBlock, kTimes - k);
            dq::sample_velocity(in.track, in.times.data() + k, out.data(), n);
            benchmark::DoNotOptimize(out.data());
            benchmark::ClobberMemory();
        }
    }
    state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()) *
                            static_cast<std::int64_t>(kTimes));
}
template <class T>
void BM_track_sep_velocity(benchmark::State& state) {
    track_velocity<T, dq::Interpolator::seplerp>(state);
}
template <class T>
void BM_track_sclerp_velocity(benchmark::State& state) {
    track_velocity<T, dq::Interpolator::sclerp>(state);
}

template <class T>
struct SplineInputs {
    dq::CubicBSpline<T> spline;
    std::vector<T> t;  // pair_count random times in the spline's range

    SplineInputs() : spline(dq::CubicBSpline<T>::try_make(T(0), T(1), walk<T>(kKeys)).value()) {
        Rng rng{seed + 9};
        for (std::size_t i = 0; i < pair_count; ++i) {
            t.push_back(static_cast<T>(rng.uniform(0.0, double(spline.segments()))));
        }
    }
};
template <class T>
const SplineInputs<T>& spline_inputs() {
    static const SplineInputs<T> in;
    return in;
}

template <class T>
void BM_bspline_velocity(benchmark::State& state) {
    const SplineInputs<T>& in = spline_inputs<T>();
    for_each_pair(state, [&](std::size_t i) { return dq::sample_velocity(in.spline, in.t[i]); });
}

/// The textbook evaluation: zeta = Q_i A_1 A_2 A_3 with A_j = exp(B~_j Omega_{i+j}) and
/// zeta' = Q_i (A_1' A_2 A_3 + A_1 A_2' A_3 + A_1 A_2 A_3') with A_j' = B~_j' A_j Omega_{i+j}.
template <class T>
dq::PoseVelocity<T> textbook_bspline_velocity(const dq::CubicBSpline<T>& s, T t) {
    const T x = (t - s.t0()) / s.dt();
    const std::size_t i = std::min(static_cast<std::size_t>(std::max(x, T(0))), s.segments() - 1);
    const T u = x - T(i);
    const T b[3] = {(T(5) + T(3) * u - T(3) * u * u + u * u * u) / T(6),
                    (T(1) + T(3) * u + T(3) * u * u - T(2) * u * u * u) / T(6), u * u * u / T(6)};
    const T db[3] = {(T(1) - u) * (T(1) - u) / T(2), (T(1) + T(2) * u - T(2) * u * u) / T(2),
                     u * u / T(2)};
    const auto* step = s.steps().data() + i;
    DQ<T> a[3], da[3];
    for (std::size_t j = 0; j < 3; ++j) {
        a[j] = dq::exp(b[j] * step[j].log);
        da[j] = a[j] * (db[j] * step[j].log);
    }
    const DQ<T>& q = s.controls()[i];
    const DQ<T> a12 = a[0] * a[1];
    const DQ<T> a23 = a[1] * a[2];
    const DQ<T> sum = da[0] * a23 + a[0] * da[1] * a[2] + a12 * da[2];
    return {q * (a12 * a[2]), (T(1) / s.dt()) * (q * sum)};
}

template <class T>
void BM_bspline_velocity_textbook(benchmark::State& state) {
    const SplineInputs<T>& in = spline_inputs<T>();
    for_each_pair(state,
                  [&](std::size_t i) { return textbook_bspline_velocity(in.spline, in.t[i]); });
}

/// Not timed: the textbook B-spline computes what sample_velocity computes.
template <class T>
void check_textbook(CheckResult& out) {
    const SplineInputs<T>& in = spline_inputs<T>();
    double worst = 0;
    for (std::size_t i = 0; i < pair_count; ++i) {
        const dq::PoseVelocity<T> a = dq::sample_velocity(in.spline, in.t[i]);
        const dq::PoseVelocity<T> b = textbook_bspline_velocity(in.spline, in.t[i]);
        const DQ<T> d = a.derivative - b.derivative;
        const DQ<T> v = a.pose - b.pose;
        for (T e :
             {v.real.w, v.real.x, v.real.y, v.real.z, v.dual.w, v.dual.x, v.dual.y, v.dual.z,
              d.real.w, d.real.x, d.real.y, d.real.z, d.dual.w, d.dual.x, d.dual.y, d.dual.z}) {
            worst = std::max(worst, double(std::fabs(e)));
        }
    }
    const double tol = sizeof(T) == sizeof(float) ? 1e-2 : 1e-9;  // poses up to |t| ~ 1e3
    out.lines.push_back(std::string("bspline_velocity textbook/") + precision_name<T> + ": " +
                        std::to_string(worst));
    if (!(worst <= tol)) out.ok = false;
}

const dqbench::Registrar rows{[] {
    dqbench::add(Row{"track_sep_velocity", "dualquat"}
                     .versus("sclerp/dualquat", 1.5)
                     .describe("1000-key SEP track, 1e6 sorted times, value + velocity")
                     .in_section(kSection),
                 BM_track_sep_velocity<float>, BM_track_sep_velocity<double>);
    dqbench::add(Row{"track_sclerp_velocity", "dualquat"}
                     .versus("sclerp/dualquat", 1.5)
                     .describe("1000-key ScLERP track, 1e6 sorted times, value + velocity")
                     .in_section(kSection),
                 BM_track_sclerp_velocity<float>, BM_track_sclerp_velocity<double>);
    dqbench::add(Row{"bspline_velocity", "textbook"}
                     .as_baseline("Q prod exp(B~ Omega), derivative by the product rule")
                     .in_section(kSection),
                 BM_bspline_velocity_textbook<float>, BM_bspline_velocity_textbook<double>);
    dqbench::add(Row{"bspline_velocity", "dualquat"}
                     .versus("bspline_velocity/textbook", 0.5)
                     .describe("cumulative B-spline, value + velocity (corner sums: math.md 10.4)")
                     .in_section(kSection),
                 BM_bspline_velocity<float>, BM_bspline_velocity<double>);
    dqbench::add(Row{"bspline_velocity_vs_sclerp", "dualquat"}
                     .versus("sclerp/dualquat", 4.0)
                     .describe("the same, against one scalar sclerp")
                     .in_section(kSection),
                 BM_bspline_velocity<float>, BM_bspline_velocity<double>);
    dqbench::add_check(check_textbook<float>);
    dqbench::add_check(check_textbook<double>);
}};

}  // namespace
}  // namespace dqbench
