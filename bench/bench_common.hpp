#ifndef DUALQUAT_BENCH_COMMON_HPP
#define DUALQUAT_BENCH_COMMON_HPP

// Shared by every bench/bench_*.cpp: the fixed-seed inputs, the timing loop, and the registry
// that names each benchmark `<kernel>/<impl>/<precision>` and declares its baseline, so that the
// summary printed at the end (bench_main.cpp) can put each kernel next to what it is compared
// with. See "Adding rows" below.

#include <cstddef>
#include <cstdint>
#include <random>
#include <string>
#include <utility>
#include <vector>

#include <benchmark/benchmark.h>

#include <dualquat/dualquat.hpp>

#define GLM_ENABLE_EXPERIMENTAL
#include <glm/gtx/dual_quaternion.hpp>

namespace dqbench {

namespace dq = dualquat;

template <class T>
using DQ = dq::DualQuaternion<T>;
template <class T>
using GlmDQ = glm::tdualquat<T, glm::defaultp>;
template <class T>
using GlmVec3 = glm::vec<3, T, glm::defaultp>;

template <class T>
inline constexpr const char* precision_name = sizeof(T) == sizeof(float) ? "float" : "double";

// ------------------------------------------------------------------------------------------------
// Registry: every benchmark is a row `<kernel>/<impl>/<precision>`.
//
// Adding rows (e.g. batch/SIMD kernels in bench/bench_batch.cpp, picked up by the CMake glob):
//
//     template <class T> void BM_sclerp_batch(benchmark::State& state) {
//         const auto& in = dqbench::inputs<T>();
//         std::vector<dqbench::DQ<T>> out(dqbench::pair_count);
//         for (auto _ : state) {
//             my_sclerp_batch(in.a.data(), in.b.data(), in.t.data(), out.data(), out.size());
//             benchmark::DoNotOptimize(out.data());
//             benchmark::ClobberMemory();
//         }
//         state.SetItemsProcessed(state.iterations() * std::int64_t(dqbench::pair_count));
//     }
//     const dqbench::Registrar batch_rows{[] {
//         dqbench::add(dqbench::Row{"sclerp_batch", "dualquat"}.versus("sclerp/dualquat", 0.5)
//                          .in_section(dqbench::section::batch),
//                      BM_sclerp_batch<float>, BM_sclerp_batch<double>);
//     }};
//
// - The summary's "ns" is per item: 1e9 / items_per_second (so call SetItemsProcessed with the
//   number of interpolations), or the CPU time per iteration if a benchmark sets no items.
// - `versus("<kernel>/<impl>", target)` names the baseline row (same precision) and, optionally,
//   the largest acceptable time ratio (0: none); the summary prints ratio and ok/MISS.
// - Rows are printed (and run) by section, then in the order they were added.
// - One kernel family per source file: GCC's inliner works per translation unit
//   (--param inline-unit-growth), so a file that instantiates every kernel inlines less into
//   each loop than a user's file would; kernels and baselines share a file, checks live apart.
// - Benchmarks registered with the plain BENCHMARK() macro still run; the summary lists them at
//   the end without a baseline.
// ------------------------------------------------------------------------------------------------

namespace section {
// Run and summary order. Rows of one group (section / 10) are printed without a blank line.
inline constexpr int sclerp = 10;
inline constexpr int seplerp = 11;
inline constexpr int dlb = 12;
inline constexpr int kenlerp = 13;
inline constexpr int pow = 14;
inline constexpr int screw = 20;
inline constexpr int algebra = 21;
inline constexpr int batch = 30;
inline constexpr int other = 100;
}  // namespace section

struct Row {
    std::string kernel;      // "sclerp", "kenlerp_b0.5", "product", ...
    std::string impl;        // "dualquat", "textbook", "glm", "avx2", ...
    std::string baseline{};  // "<kernel>/<impl>" of the row it is compared with; empty: none
    double target = 0;       // largest acceptable ratio ns / ns(baseline); 0: no target
    std::string what{};      // one line for the label column of Google Benchmark's table
    bool per_frame = false;  // listed in the "cost per frame" lines
    bool reference = false;  // a baseline (labelled BASELINE in the tables)
    int order = section::other;

    Row(std::string kernel_name, std::string impl_name)
        : kernel(std::move(kernel_name)), impl(std::move(impl_name)) {}
    Row versus(std::string baseline_row, double max_ratio = 0) const {
        Row r = *this;
        r.baseline = std::move(baseline_row);
        r.target = max_ratio;
        return r;
    }
    Row describe(std::string text) const {
        Row r = *this;
        r.what = std::move(text);
        return r;
    }
    /// Marks a baseline: what a user would otherwise use.
    Row as_baseline(std::string text) const {
        Row r = *this;
        r.reference = true;
        r.what = std::move(text);
        return r;
    }
    Row frame() const {
        Row r = *this;
        r.per_frame = true;
        return r;
    }
    Row in_section(int s) const {
        Row r = *this;
        r.order = s;
        return r;
    }
};

using BenchFn = void (*)(benchmark::State&);

struct Entry {
    Row row;
    std::string precision;
    BenchFn fn;
    [[nodiscard]] std::string name() const { return row.kernel + "/" + row.impl + "/" + precision; }
};

inline std::vector<Entry>& registry() {
    static std::vector<Entry> entries;
    return entries;
}

/// Bench with the runtime dispatch capped at Cap (limit_dispatch) while it runs: what that
/// dispatch target gives on this CPU (Bench's own figure where the build does not dispatch).
template <dq::Dispatch Cap, BenchFn Bench>
void capped(benchmark::State& state) {
    const dq::Dispatch previous = dq::limit_dispatch(Cap);
    Bench(state);
    dq::limit_dispatch(previous);
}

/// One row in both precisions.
inline void add(const Row& row, BenchFn float_fn, BenchFn double_fn) {
    registry().push_back({row, "float", float_fn});
    registry().push_back({row, "double", double_fn});
}

/// Runs `f` during static initialization (before main() registers the rows with Google
/// Benchmark, sorted by section).
struct Registrar {
    explicit Registrar(void (*f)()) { f(); }
};

/// Not timed, run once before the benchmarks: does each kernel compute what its baseline
/// computes (a baseline that computes something else is no baseline)? Each check appends
/// human-readable lines and clears `ok` on a mismatch; main() prints them and exits non-zero.
struct CheckResult {
    std::vector<std::string> lines;
    bool ok = true;
};
using CheckFn = void (*)(CheckResult&);
inline std::vector<CheckFn>& checks() {
    static std::vector<CheckFn> fns;
    return fns;
}
inline void add_check(CheckFn f) { checks().push_back(f); }

// ------------------------------------------------------------------------------------------------
// Inputs: 1024 fixed-seed pose pairs, built once per precision before any timing loop.
// ------------------------------------------------------------------------------------------------

inline constexpr std::size_t pair_count = 1024;  // a power of two: the index wraps with a mask
static_assert((pair_count & (pair_count - 1)) == 0);
inline constexpr std::uint64_t seed = 20240607;

/// mt19937_64 with the bits mapped by hand (std distributions differ between standard libraries).
class Rng {
public:
    explicit Rng(std::uint64_t s) : engine_(s) {}
    double uniform() { return static_cast<double>(engine_() >> 11) * 0x1.0p-53; }  // [0, 1)
    double uniform(double lo, double hi) { return lo + (hi - lo) * uniform(); }
    bool coin() { return (engine_() >> 63) != 0; }

private:
    std::mt19937_64 engine_;
};

/// Uniformly distributed rotation (Shoemake, "Uniform random rotations", Graphics Gems III, 1992),
/// computed in double, rounded to T and renormalized in T.
template <class T>
dq::Quaternion<T> random_rotation(Rng& rng) {
    const double two_pi = 6.283185307179586;
    const double u1 = rng.uniform(), u2 = rng.uniform(), u3 = rng.uniform();
    const double s1 = std::sqrt(1 - u1), s2 = std::sqrt(u1);
    const dq::Quaternion<T> q = {
        static_cast<T>(s2 * std::cos(two_pi * u3)), static_cast<T>(s1 * std::sin(two_pi * u2)),
        static_cast<T>(s1 * std::cos(two_pi * u2)), static_cast<T>(s2 * std::sin(two_pi * u3))};
    return dq::normalize(q);
}

template <class T>
dq::Vector3<T> random_vector(Rng& rng, double half_width) {
    return {static_cast<T>(rng.uniform(-half_width, half_width)),
            static_cast<T>(rng.uniform(-half_width, half_width)),
            static_cast<T>(rng.uniform(-half_width, half_width))};
}

template <class T>
GlmDQ<T> to_glm(const DQ<T>& z) {
    GlmDQ<T> g;  // by field name: glm::qua stores w last
    g.real.w = z.real.w;
    g.real.x = z.real.x;
    g.real.y = z.real.y;
    g.real.z = z.real.z;
    g.dual.w = z.dual.w;
    g.dual.x = z.dual.x;
    g.dual.y = z.dual.y;
    g.dual.z = z.dual.z;
    return g;
}

template <class T>
DQ<T> from_glm(const GlmDQ<T>& g) {
    return {{g.real.w, g.real.x, g.real.y, g.real.z}, {g.dual.w, g.dual.x, g.dual.y, g.dual.z}};
}

template <class T>
struct Inputs {
    std::vector<DQ<T>> a,
        b;                   // unit poses: random rotation, translation in [-10, 10]^3, random sign
    std::vector<T> t;        // interpolation parameter in [0, 1]
    std::vector<DQ<T>> rel;  // canonical relative motion a* (+-b), w >= 0: input of pow()
    std::vector<DQ<T>> raw;  // non-unit: a scaled by [0.5, 2], plus a dual component along real
    std::vector<dq::Vector3<T>> points;          // in [-10, 10]^3
    std::vector<dq::ScrewParameters<T>> screws;  // to_screw(a)
    std::vector<GlmDQ<T>> ga, gb, graw;          // the same poses as GLM types
    std::vector<GlmVec3<T>> gpoints;
    std::size_t flips = 0;  // pairs with r_a . r_b < 0 (the shortest-path flip is taken)

    explicit Inputs(std::uint64_t s) {
        Rng rng{s};
        for (std::size_t i = 0; i < pair_count; ++i) {
            DQ<T> pa =
                dq::from_rotation_translation(random_rotation<T>(rng), random_vector<T>(rng, 10));
            DQ<T> pb =
                dq::from_rotation_translation(random_rotation<T>(rng), random_vector<T>(rng, 10));
            // Random signs: the same poses, but about half of the pairs need the flip, and which
            // ones is unpredictable for the branch predictor.
            if (rng.coin()) pa = -pa;
            if (rng.coin()) pb = -pb;
            const bool flip = dq::dot(pa.real, pb.real) < T(0);
            flips += flip ? 1U : 0U;
            a.push_back(pa);
            b.push_back(pb);
            t.push_back(static_cast<T>(rng.uniform()));
            rel.push_back(dq::conjugate(pa) * (flip ? -pb : pb));
            const T scale = static_cast<T>(rng.uniform(0.5, 2.0));
            const T along = static_cast<T>(rng.uniform(-0.5, 0.5));
            DQ<T> r = scale * pa;
            r.dual = r.dual + along * r.real;
            raw.push_back(r);
            points.push_back(random_vector<T>(rng, 10));
            screws.push_back(dq::to_screw(pa));
            ga.push_back(to_glm(pa));
            gb.push_back(to_glm(pb));
            graw.push_back(to_glm(r));
            const dq::Vector3<T>& p = points.back();
            gpoints.push_back(GlmVec3<T>(p.x, p.y, p.z));
        }
    }
};

#if defined(__GNUC__) || defined(__clang__)
#define DQBENCH_KERNEL __attribute__((noinline, flatten))
#else
#define DQBENCH_KERNEL
#endif

/// One call of the operation under test, compiled on its own: everything it calls is inlined
/// into it (flatten), and it is not inlined into the timing loop (noinline). Every kernel, ours
/// and the baselines', gets the same treatment, so the numbers do not depend on GCC's per-file
/// inlining budget or on what else the loop contains: without it the textbook ScLERP moved
/// between 51 and 66 ns with the contents of its source file, and KenLERP (beta = 2) between 38
/// and 64 ns with the constant beta folded into the loop.
template <class Op>
DQBENCH_KERNEL auto call_kernel(const Op& op, std::size_t i) {
    return op(i);
}

/// The inputs of precision T, built on first use (outside every timing loop).
template <class T>
const Inputs<T>& inputs() {
    static const Inputs<T> in{seed};
    return in;
}

/// The timing loop: one operation per iteration on pair i, cycling through the 1024 pairs; the
/// result goes through DoNotOptimize (the non-const overload, the one every benchmark version
/// keeps undeprecated). Items = operations, so items_per_second is operations per second.
/// The operation runs through call_kernel() (above).
template <class Op>
inline void for_each_pair(benchmark::State& state, Op&& op) {
    std::size_t i = 0;
    for (auto _ : state) {
        auto result = call_kernel(op, i);
        benchmark::DoNotOptimize(result);
        i = (i + 1) & (pair_count - 1);
    }
    state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()));
}

}  // namespace dqbench

#endif  // DUALQUAT_BENCH_COMMON_HPP
