// Batch kernels (dualquat/batch.hpp) against the scalar functions, per element: one call of the
// batch function over the 1024 fixed-seed pairs of bench_common.hpp per iteration (in cache),
// items = elements. And DLB over 10^6 pairs (out of the core's caches) against the bandwidth
// floor of the same bytes, measured in the same run.

#include <algorithm>
#include <cstdint>
#include <cstring>
#include <vector>

#include <dualquat/batch.hpp>

#include "bench_common.hpp"

namespace dqbench {
namespace {

void items(benchmark::State& state, std::size_t per_iteration) {
    state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()) *
                            static_cast<std::int64_t>(per_iteration));
}

/// The batch call once per iteration, its output kept alive.
template <class T, class Call>
void batch_loop(benchmark::State& state, std::vector<DQ<T>>& out, std::size_t n, Call&& call) {
    for (auto _ : state) {
        call();
        benchmark::DoNotOptimize(out.data());
        benchmark::ClobberMemory();
    }
    items(state, n);
}

template <class T>
std::vector<DQ<T>>& out_buffer() {
    static std::vector<DQ<T>> out(pair_count);
    return out;
}

template <class T>
void BM_sclerp_batch(benchmark::State& state) {
    const auto& in = inputs<T>();
    auto& out = out_buffer<T>();
    batch_loop<T>(state, out, pair_count, [&] {
        dq::batch::sclerp(in.a.data(), in.b.data(), in.t.data(), out.data(), pair_count);
    });
}

template <class T>
void BM_sclerp_batch_shared_t(benchmark::State& state) {
    const auto& in = inputs<T>();
    auto& out = out_buffer<T>();
    batch_loop<T>(state, out, pair_count, [&] {
        dq::batch::sclerp(in.a.data(), in.b.data(), T(0.375), out.data(), pair_count);
    });
}

/// The inputs as eight component arrays (batch::Components).
template <class T>
struct Soa {
    std::vector<T> c[8];
    explicit Soa(const std::vector<DQ<T>>& v) {
        for (auto& x : c) x.resize(v.size());
        for (std::size_t i = 0; i < v.size(); ++i) {
            const T e[8] = {v[i].real.w, v[i].real.x, v[i].real.y, v[i].real.z,
                            v[i].dual.w, v[i].dual.x, v[i].dual.y, v[i].dual.z};
            for (std::size_t k = 0; k < 8; ++k) c[k][i] = e[k];
        }
    }
    dq::batch::Components<T> view() {
        return {c[0].data(), c[1].data(), c[2].data(), c[3].data(),
                c[4].data(), c[5].data(), c[6].data(), c[7].data()};
    }
};
template <class T>
struct SoaInputs {
    Soa<T> a{inputs<T>().a}, b{inputs<T>().b}, out{inputs<T>().a};
};
template <class T>
SoaInputs<T>& soa_inputs() {
    static SoaInputs<T> s;
    return s;
}

/// run(a, b, t, out) on the component arrays (SoA) of the pairs.
template <class T, class Run>
void soa_batch(benchmark::State& state, const Run& run) {
    const auto& in = inputs<T>();
    auto& s = soa_inputs<T>();
    for (auto _ : state) {
        run(s.a.view(), s.b.view(), in.t.data(), s.out.view());
        benchmark::DoNotOptimize(s.out.c[0].data());
        benchmark::ClobberMemory();
    }
    items(state, pair_count);
}
template <class T>
void BM_sclerp_batch_soa(benchmark::State& state) {
    soa_batch<T>(state, [](auto a, auto b, const T* t, auto out) {
        dq::batch::sclerp(a, b, t, out, pair_count);
    });
}
template <class T>
void BM_dlb_batch_soa(benchmark::State& state) {
    soa_batch<T>(state, [](auto a, auto b, const T* t, auto out) {
        dq::batch::dlb(a, b, t, out, pair_count);
    });
}

template <class T>
void BM_seplerp_batch(benchmark::State& state) {
    const auto& in = inputs<T>();
    auto& out = out_buffer<T>();
    batch_loop<T>(state, out, pair_count, [&] {
        dq::batch::seplerp(in.a.data(), in.b.data(), in.t.data(), out.data(), pair_count);
    });
}

template <class T>
void BM_dlb_batch(benchmark::State& state) {
    const auto& in = inputs<T>();
    auto& out = out_buffer<T>();
    batch_loop<T>(state, out, pair_count, [&] {
        dq::batch::dlb(in.a.data(), in.b.data(), in.t.data(), out.data(), pair_count);
    });
}

template <class T>
void BM_kenlerp_batch(benchmark::State& state) {
    const auto& in = inputs<T>();
    auto& out = out_buffer<T>();
    batch_loop<T>(state, out, pair_count, [&] {
        dq::batch::kenlerp(in.a.data(), in.b.data(), in.t.data(), T(0.5), out.data(), pair_count);
    });
}

template <class T>
void BM_normalize_batch(benchmark::State& state) {
    const auto& in = inputs<T>();
    auto& out = out_buffer<T>();
    batch_loop<T>(state, out, pair_count,
                  [&] { dq::batch::normalize(in.raw.data(), out.data(), pair_count); });
}

template <class T>
void BM_transform_point_batch(benchmark::State& state) {
    const auto& in = inputs<T>();
    static std::vector<dq::Vector3<T>> out(pair_count);
    for (auto _ : state) {
        dq::batch::transform_point(in.a.data(), in.points.data(), out.data(), pair_count);
        benchmark::DoNotOptimize(out.data());
        benchmark::ClobberMemory();
    }
    items(state, pair_count);
}

template <class T>
void BM_transform_points_one_pose_batch(benchmark::State& state) {
    const auto& in = inputs<T>();
    static std::vector<dq::Vector3<T>> out(pair_count);
    for (auto _ : state) {
        dq::batch::transform_point(in.a[1], in.points.data(), out.data(), pair_count);
        benchmark::DoNotOptimize(out.data());
        benchmark::ClobberMemory();
    }
    items(state, pair_count);
}

// ---- out of cache: 10^6 pairs (float 100 MB, double 200 MB with the output), the 1024 pairs
// repeated. The floor moves the same bytes with no arithmetic: out = a (memcpy) while every
// cache line of b and t is read.

inline constexpr std::size_t big_count = 1000000;

template <class T>
struct BigInputs {
    std::vector<DQ<T>> a, b, out;
    std::vector<T> t;
    BigInputs() : a(big_count), b(big_count), out(big_count), t(big_count) {
        const auto& in = inputs<T>();
        for (std::size_t i = 0; i < big_count; ++i) {
            a[i] = in.a[i % pair_count];
            b[i] = in.b[i % pair_count];
            t[i] = in.t[i % pair_count];
        }
    }
};
template <class T>
BigInputs<T>& big_inputs() {
    static BigInputs<T> big;
    return big;
}

/// Reads one word per 64-byte line (the hardware reads the line).
inline std::uint64_t touch_lines(const void* p, std::size_t bytes) {
    const auto* c = static_cast<const unsigned char*>(p);
    std::uint64_t acc = 0;
    for (std::size_t i = 0; i < bytes; i += 64) {
        std::uint64_t w = 0;
        std::memcpy(&w, c + i, sizeof w);
        acc |= w;
    }
    return acc;
}

template <class T>
void BM_copy_floor_big(benchmark::State& state) {
    auto& big = big_inputs<T>();
    for (auto _ : state) {
        std::memcpy(static_cast<void*>(big.out.data()), big.a.data(), big_count * sizeof(DQ<T>));
        std::uint64_t acc = touch_lines(big.b.data(), big_count * sizeof(DQ<T>));
        acc |= touch_lines(big.t.data(), big_count * sizeof(T));
        benchmark::DoNotOptimize(acc);
        benchmark::DoNotOptimize(big.out.data());
        benchmark::ClobberMemory();
    }
    items(state, big_count);
}

template <class T>
void BM_dlb_batch_big(benchmark::State& state) {
    auto& big = big_inputs<T>();
    for (auto _ : state) {
        dq::batch::dlb(big.a.data(), big.b.data(), big.t.data(), big.out.data(), big_count);
        benchmark::DoNotOptimize(big.out.data());
        benchmark::ClobberMemory();
    }
    items(state, big_count);
}

/// The scalar function over the same 10^6 pairs: what a plain loop gets.
template <class T>
void BM_dlb_loop_big(benchmark::State& state) {
    auto& big = big_inputs<T>();
    for (auto _ : state) {
        for (std::size_t i = 0; i < big_count; ++i) {
            big.out[i] = dq::dlb(big.a[i], big.b[i], big.t[i]);
        }
        benchmark::DoNotOptimize(big.out.data());
        benchmark::ClobberMemory();
    }
    items(state, big_count);
}

const dqbench::Registrar rows{[] {
    const int s = dqbench::section::batch;
    const auto add = [](const Row& r, dqbench::BenchFn f, dqbench::BenchFn d) {
        dqbench::add(r, f, d);
    };
    add(Row{"sclerp", "batch"}
            .versus("sclerp/dualquat", 0.40)
            .describe("batch::sclerp, AoS, t per element, n = 1024")
            .in_section(s),
        BM_sclerp_batch<float>, BM_sclerp_batch<double>);
    add(Row{"sclerp", "batch_avx2"}
            .versus("sclerp/dualquat")
            .describe("batch::sclerp, limit_dispatch(Dispatch::avx2)")
            .in_section(s),
        dqbench::capped<dq::Dispatch::avx2, BM_sclerp_batch<float>>,
        dqbench::capped<dq::Dispatch::avx2, BM_sclerp_batch<double>>);
    add(Row{"sclerp", "batch_base"}
            .versus("sclerp/dualquat")
            .describe("batch::sclerp, limit_dispatch(Dispatch::baseline)")
            .in_section(s),
        dqbench::capped<dq::Dispatch::baseline, BM_sclerp_batch<float>>,
        dqbench::capped<dq::Dispatch::baseline, BM_sclerp_batch<double>>);
    add(Row{"sclerp", "batch_1t"}
            .versus("sclerp/dualquat")
            .describe("batch::sclerp, AoS, one t")
            .in_section(s),
        BM_sclerp_batch_shared_t<float>, BM_sclerp_batch_shared_t<double>);
    add(Row{"sclerp", "soa"}
            .versus("sclerp/dualquat")
            .describe("batch::sclerp on batch::Components (SoA)")
            .in_section(s),
        BM_sclerp_batch_soa<float>, BM_sclerp_batch_soa<double>);
    add(Row{"seplerp", "batch"}
            .versus("seplerp/dualquat")
            .describe("batch::seplerp, AoS")
            .in_section(s),
        BM_seplerp_batch<float>, BM_seplerp_batch<double>);
    add(Row{"dlb", "batch"}.versus("dlb/dualquat").describe("batch::dlb, AoS").in_section(s),
        BM_dlb_batch<float>, BM_dlb_batch<double>);
    add(Row{"dlb", "soa"}
            .versus("dlb/dualquat")
            .describe("batch::dlb on batch::Components (SoA)")
            .in_section(s),
        BM_dlb_batch_soa<float>, BM_dlb_batch_soa<double>);
    add(Row{"kenlerp_b0.5", "batch"}
            .versus("kenlerp_b0.5/dualquat")
            .describe("batch::kenlerp, beta = 0.5")
            .in_section(s),
        BM_kenlerp_batch<float>, BM_kenlerp_batch<double>);
    add(Row{"normalize", "batch"}
            .versus("normalize/dualquat")
            .describe("batch::normalize of non-unit input")
            .in_section(s),
        BM_normalize_batch<float>, BM_normalize_batch<double>);
    add(Row{"transform_point", "batch"}
            .versus("transform_point/dualquat")
            .describe("batch::transform_point, pose i on point i")
            .in_section(s),
        BM_transform_point_batch<float>, BM_transform_point_batch<double>);
    add(Row{"transform_point", "one_pose"}
            .versus("transform_point/dualquat")
            .describe("batch::transform_point, one pose, 1024 points")
            .in_section(s),
        BM_transform_points_one_pose_batch<float>, BM_transform_points_one_pose_batch<double>);
    add(Row{"copy_1e6", "floor"}
            .as_baseline("memcpy(out, a) + a read of every line of b and t: dlb's bytes")
            .in_section(s + 1),
        BM_copy_floor_big<float>, BM_copy_floor_big<double>);
    add(Row{"dlb_1e6", "batch"}
            .versus("copy_1e6/floor", 1.25)
            .describe("batch::dlb, n = 10^6")
            .in_section(s + 1),
        BM_dlb_batch_big<float>, BM_dlb_batch_big<double>);
    add(Row{"dlb_1e6", "loop"}
            .versus("copy_1e6/floor")
            .describe("for i: out[i] = dlb(a[i], b[i], t[i]), n = 10^6")
            .in_section(s + 1),
        BM_dlb_loop_big<float>, BM_dlb_loop_big<double>);
}};

}  // namespace
}  // namespace dqbench
