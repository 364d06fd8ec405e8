// Spike (issue 11): can a baseline (SSE2) build run the batch kernels' AVX2 code, chosen at run
// time, without a second translation unit? The kernel's own templates are instantiated for
// 32-byte packs inside a function compiled with __attribute__((target("avx2"))): GCC and Clang
// inline the always_inline formula templates into it (a callee's ISA may be a subset of its
// caller's) and emit AVX2 code for them.
#include "common.hpp"

namespace dd = dualquat::detail;
namespace simd = dualquat::detail::simd;
using dualquat::batch::Components;

// pair_loop's whole packs (n a multiple of the lanes), as an always_inline template so that it is
// compiled with its caller's target.
template <class V, class Op, class T>
DUALQUAT_INLINE void packs(const Op& op, Components<const T> a, Components<const T> b, const T* t,
                           Components<T> out, std::size_t n) {
    constexpr std::size_t N = simd::lane_traits<V>::size;
    const dd::SoaIn<T> ia{a}, ib{b};
    const dd::SoaOut<T> o{out};
    for (std::size_t i = 0; i + N <= n; i += N) {
        const T* ti = t + i;
        dd::pair_block(
            op, ia, ib, simd::load<V>(ti), [ti](std::size_t j) { return ti[j]; }, o, i);
    }
}

#define PROBE(name, attr, V, Op)                                                                \
    template <class T>                                                                          \
    attr void name(Components<const T> a, Components<const T> b, const T* t, Components<T> out, \
                   std::size_t n) {                                                             \
        packs<V>(Op, a, b, t, out, n);                                                          \
    }
#define AVX2 __attribute__((target("avx2")))
#define AVX2FMA __attribute__((target("avx2,fma")))
template <class T>
using Long16 = simd::Pack<T, 16, 4>;  // the library's packs at SSE2 and AVX2 (batch.hpp)
template <class T>
using Long32 = simd::Pack<T, 32, 4>;
template <class T>
using Short16 = simd::Pack<T, 16, 1>;
template <class T>
using Short32 = simd::Pack<T, 32, 1>;
template <class T>
using Long64 = simd::Pack<T, 64, 2>;
template <class T>
using Short64 = simd::Pack<T, 64, 1>;
PROBE(sclerp_sse, , Long16<T>, dd::SclerpOp{})
PROBE(sclerp_avx2, AVX2, Long32<T>, dd::SclerpOp{})
PROBE(sclerp_avx2fma, AVX2FMA, Long32<T>, dd::SclerpOp{})
#define AVX512 __attribute__((target("avx512f,avx512dq,avx512vl,avx512bw")))
PROBE(sclerp_avx512, AVX512, Long64<T>, dd::SclerpOp{})
PROBE(dlb_avx512, AVX512, Short64<T>, dd::DlbOp{})
// The same without contraction (AVX-512 implies FMA): g++'s optimize attribute; clang contracts
// only within an expression and has no such attribute (the rows repeat the ones above).
#if defined(__clang__)
#define AVX512_NO_FMA AVX512
#else
#define AVX512_NO_FMA \
    __attribute__((target("avx512f,avx512dq,avx512vl,avx512bw"), optimize("fp-contract=off")))
#endif
PROBE(sclerp_avx512_nofma, AVX512_NO_FMA, Long64<T>, dd::SclerpOp{})
PROBE(dlb_avx512_nofma, AVX512_NO_FMA, Short64<T>, dd::DlbOp{})
PROBE(dlb_sse, , Short16<T>, dd::DlbOp{})
PROBE(dlb_avx2, AVX2, Short32<T>, dd::DlbOp{})
PROBE(dlb_avx2fma, AVX2FMA, Short32<T>, dd::DlbOp{})

template <class T>
void run(const char* type) {
    constexpr std::size_t n = spike::n;
    spike::Pairs<T> p;
    spike::Soa<T> ref;
    std::printf("%s\n", type);
    using Fn =
        void (*)(Components<const T>, Components<const T>, const T*, Components<T>, std::size_t);
    struct Row {
        const char* name;
        Fn f;
        bool runs = true;
    };
    const bool avx2 = __builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma");
    const bool avx512 = __builtin_cpu_supports("avx512f") && __builtin_cpu_supports("avx512dq") &&
                        __builtin_cpu_supports("avx512vl") && __builtin_cpu_supports("avx512bw");
    const Fn lib_sclerp = [](auto a_, auto b_, const T* t_, auto o_, std::size_t n_) {
        dualquat::batch::sclerp(a_, b_, t_, o_, n_);
    };
    const Fn lib_dlb = [](auto a_, auto b_, const T* t_, auto o_, std::size_t n_) {
        dualquat::batch::dlb(a_, b_, t_, o_, n_);
    };
    const Row rows[] = {{"sclerp library", lib_sclerp},
                        {"sclerp probe sse", sclerp_sse<T>},
                        {"sclerp probe avx2", sclerp_avx2<T>, avx2},
                        {"sclerp probe avx2+fma", sclerp_avx2fma<T>, avx2},
                        {"sclerp probe avx512", sclerp_avx512<T>, avx512},
                        {"sclerp avx512 no fma", sclerp_avx512_nofma<T>, avx512},
                        {"dlb library", lib_dlb},
                        {"dlb probe sse", dlb_sse<T>},
                        {"dlb probe avx2", dlb_avx2<T>, avx2},
                        {"dlb probe avx2+fma", dlb_avx2fma<T>, avx2},
                        {"dlb probe avx512", dlb_avx512<T>, avx512},
                        {"dlb avx512 no fma", dlb_avx512_nofma<T>, avx512}};
    constexpr int R = 7;
    constexpr int rows_n = sizeof rows / sizeof rows[0];
    double ns[rows_n][R];
    for (int r = 0; r < R; ++r) {
        for (int k = 0; k < rows_n; ++k) {
            if (!rows[k].runs) continue;  // that ISA is not on this CPU
            const auto t0 = std::chrono::steady_clock::now();
            for (int it = 0; it < 200; ++it)
                rows[k].f(p.a.in(), p.b.in(), p.t.data(), p.out.out(), n);
            ns[k][r] =
                std::chrono::duration<double, std::nano>(std::chrono::steady_clock::now() - t0)
                    .count() /
                (200.0 * n);
        }
    }
    for (int k = 0; k < rows_n; ++k) {
        if (!rows[k].runs) {
            std::printf("%-24s (not on this CPU)\n", rows[k].name);
            continue;
        }
        std::sort(ns[k], ns[k] + R);
        // bits against the library's result
        rows[k < 6 ? 0 : 6].f(p.a.in(), p.b.in(), p.t.data(), ref.out(), n);
        rows[k].f(p.a.in(), p.b.in(), p.t.data(), p.out.out(), n);
        const spike::Difference d = spike::difference(p.out, ref);
        std::printf(
            "%-24s median %.2f ns  (min %.2f)  components differing from the library: %zu, max "
            "%.1f eps\n",
            rows[k].name, ns[k][R / 2], ns[k][0], d.components, d.worst_eps);
    }
}
int main() {
    run<float>("float");
    run<double>("double");
}
