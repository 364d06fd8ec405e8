#ifndef DUALQUAT_DETAIL_BATCH_SIMD_HPP
#define DUALQUAT_DETAIL_BATCH_SIMD_HPP

/// @file
/// @brief The lanes of the batch kernels (dualquat/batch.hpp): what a kernel needs from a
/// register of N values, as policies. Internal.
///
/// - ScalarLanes<T>: one lane, plain C++17; the fallback for every compiler and target.
/// - VectorLanes<T, N>: N lanes in a GCC/Clang vector-extension type (`vector_size`), on x86 with
///   SSE2 or more: the compiler emits SSE2, AVX2 or AVX-512 code from the same source, as the
///   user's -m flags allow. Square roots, and the mask tests of any(), go through <immintrin.h>.
/// - MultiLanes<B, K>: K registers of B interleaved (instruction-level parallelism for the long
///   kernels).
///
/// The kernels (batch_kernels.hpp) use only the members below, so every policy computes the same
/// formulas in the same order; the lanes never branch (a lane-wise select or bit operation
/// replaces every `?:` of the scalar kernels), so a pure translation and a 3-radian turn can
/// share a register.
///
/// Why vector extensions (measured, README "Batch kernels"): a plain loop over the scalar code
/// does not vectorize at all without -fno-math-errno (std::sqrt); std::experimental::simd is
/// libstdc++-only, as fast as this on GCC, and gave wrong results with Clang 14 + AVX-512 here;
/// vector extensions compile with GCC >= 12 and Clang >= 14 warning-free under -Wpedantic, need
/// no library, and allow the shuffles of the AoS transposition (__builtin_shufflevector).
///
/// Configuration (define before the first include, the same in every translation unit):
/// - DUALQUAT_BATCH_SCALAR: always use ScalarLanes;
/// - DUALQUAT_BATCH_VECTOR_BYTES (16, 32 or 64): the register width of VectorLanes; by default
///   64 with AVX-512F, 32 with AVX, 16 otherwise (64 measured 10-25 % faster than 32 on a
///   Sapphire Rapids; on CPUs that slow down for 512-bit code, 32 may be the better choice);
/// - DUALQUAT_BATCH_PARTS (1 to 8): registers interleaved in ScLERP, SEP and KenLERP; by default
///   2 with AVX-512 (32 registers), 4 otherwise.

#include <cfloat>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <type_traits>
#include <utility>

#include <dualquat/detail/fast_math.hpp>

#if !defined(DUALQUAT_BATCH_SCALAR) && DUALQUAT_HAS_X86_VECTOR_EXTENSIONS
#define DUALQUAT_BATCH_HAS_VECTOR 1
#include <immintrin.h>
#else
#define DUALQUAT_BATCH_HAS_VECTOR 0
#endif

#if DUALQUAT_BATCH_HAS_VECTOR && !defined(DUALQUAT_BATCH_VECTOR_BYTES)
#if defined(__AVX512F__)
#define DUALQUAT_BATCH_VECTOR_BYTES 64
#elif defined(__AVX__)
#define DUALQUAT_BATCH_VECTOR_BYTES 32
#else
#define DUALQUAT_BATCH_VECTOR_BYTES 16
#endif
#endif
#ifndef DUALQUAT_BATCH_PARTS
#if DUALQUAT_BATCH_HAS_VECTOR && defined(__AVX512F__)
#define DUALQUAT_BATCH_PARTS 2
#else
#define DUALQUAT_BATCH_PARTS 4
#endif
#endif
static_assert(DUALQUAT_BATCH_PARTS >= 1 && DUALQUAT_BATCH_PARTS <= 8,
              "DUALQUAT_BATCH_PARTS: 1 to 8 registers per step");
#if DUALQUAT_BATCH_HAS_VECTOR
static_assert(DUALQUAT_BATCH_VECTOR_BYTES == 16 || DUALQUAT_BATCH_VECTOR_BYTES == 32 ||
                  DUALQUAT_BATCH_VECTOR_BYTES == 64,
              "DUALQUAT_BATCH_VECTOR_BYTES: 16, 32 or 64");
#endif

// The instruction set and width the batch code is compiled for are part of its symbols (an inline
// namespace, e.g. dualquat::batch::batch_avx2fma_32::sclerp<float>): translation units built
// with different -m flags then keep their own copies instead of the linker merging them into
// one (which could run AVX2 code from a file compiled for SSE2 on a CPU without AVX2).
#define DUALQUAT_BATCH_CAT2(a, b) a##_##b
#define DUALQUAT_BATCH_CAT(a, b) DUALQUAT_BATCH_CAT2(a, b)
#if !DUALQUAT_BATCH_HAS_VECTOR
#define DUALQUAT_BATCH_ABI DUALQUAT_BATCH_CAT(batch_scalar, DUALQUAT_BATCH_PARTS)
#elif defined(__AVX512F__)
#define DUALQUAT_BATCH_ABI                                                            \
    DUALQUAT_BATCH_CAT(DUALQUAT_BATCH_CAT(batch_avx512, DUALQUAT_BATCH_VECTOR_BYTES), \
                       DUALQUAT_BATCH_PARTS)
#elif defined(__AVX2__) && defined(__FMA__)
#define DUALQUAT_BATCH_ABI                                                             \
    DUALQUAT_BATCH_CAT(DUALQUAT_BATCH_CAT(batch_avx2fma, DUALQUAT_BATCH_VECTOR_BYTES), \
                       DUALQUAT_BATCH_PARTS)
#elif defined(__AVX2__)
#define DUALQUAT_BATCH_ABI                                                          \
    DUALQUAT_BATCH_CAT(DUALQUAT_BATCH_CAT(batch_avx2, DUALQUAT_BATCH_VECTOR_BYTES), \
                       DUALQUAT_BATCH_PARTS)
#elif defined(__AVX__)
#define DUALQUAT_BATCH_ABI                                                         \
    DUALQUAT_BATCH_CAT(DUALQUAT_BATCH_CAT(batch_avx, DUALQUAT_BATCH_VECTOR_BYTES), \
                       DUALQUAT_BATCH_PARTS)
#elif defined(__SSE4_1__)
#define DUALQUAT_BATCH_ABI                                                           \
    DUALQUAT_BATCH_CAT(DUALQUAT_BATCH_CAT(batch_sse41, DUALQUAT_BATCH_VECTOR_BYTES), \
                       DUALQUAT_BATCH_PARTS)
#else
#define DUALQUAT_BATCH_ABI                                                          \
    DUALQUAT_BATCH_CAT(DUALQUAT_BATCH_CAT(batch_sse2, DUALQUAT_BATCH_VECTOR_BYTES), \
                       DUALQUAT_BATCH_PARTS)
#endif

// Registers wider than the target's (a DUALQUAT_BATCH_VECTOR_BYTES above the default, the
// tests of every width) make GCC and Clang note that passing them by value "changes the ABI":
// every function of the batch headers is inlined, none passes a register across a call. The
// batch headers silence -Wpsabi between DUALQUAT_BATCH_DIAGNOSTICS_PUSH and _POP.
#if defined(__clang__)
#define DUALQUAT_BATCH_DIAGNOSTICS_PUSH                                  \
    _Pragma("clang diagnostic push")                                     \
        _Pragma("clang diagnostic ignored \"-Wunknown-warning-option\"") \
            _Pragma("clang diagnostic ignored \"-Wpsabi\"")
#define DUALQUAT_BATCH_DIAGNOSTICS_POP _Pragma("clang diagnostic pop")
#elif defined(__GNUC__)
#define DUALQUAT_BATCH_DIAGNOSTICS_PUSH \
    _Pragma("GCC diagnostic push") _Pragma("GCC diagnostic ignored \"-Wpsabi\"")
#define DUALQUAT_BATCH_DIAGNOSTICS_POP _Pragma("GCC diagnostic pop")
#else
#define DUALQUAT_BATCH_DIAGNOSTICS_PUSH
#define DUALQUAT_BATCH_DIAGNOSTICS_POP
#endif
DUALQUAT_BATCH_DIAGNOSTICS_PUSH

namespace dualquat::detail {
inline namespace DUALQUAT_BATCH_ABI {

/// The unsigned integer of a float's or double's width.
template <class T>
using batch_bits_t = std::conditional_t<sizeof(T) == 4, std::uint32_t, std::uint64_t>;

/// Rounding to the nearest integer by adding and subtracting 1.5 * 2^(digits - 1): exact for
/// |x| < 2^(digits - 2) and branch-free, and the integer's low bits are the low bits of the sum's
/// significand (k mod 4 included, also for negative k). Needs arithmetic in T (FLT_EVAL_METHOD 0)
/// and no reassociation (-ffast-math would fold it to x); otherwise the policies convert to an
/// integer instead.
template <class T>
inline constexpr T round_magic = std::is_same_v<T, float> ? T(0x1.8p23) : T(0x1.8p52);

#if defined(__FAST_MATH__) || !defined(FLT_EVAL_METHOD) || FLT_EVAL_METHOD != 0
#define DUALQUAT_BATCH_ROUND_BY_CONVERSION 1
#else
#define DUALQUAT_BATCH_ROUND_BY_CONVERSION 0
#endif

/// One lane: every operation is the scalar one.
template <class T>
struct ScalarLanes {
    using value_type = T;
    using V = T;
    using M = bool;
    using Q = batch_bits_t<T>;  // the integer whose low two bits are the sincos quadrant
    static constexpr std::size_t size = 1;

    [[nodiscard]] static DUALQUAT_INLINE V broadcast(T x) noexcept { return x; }
    [[nodiscard]] static DUALQUAT_INLINE V select(M m, V a, V b) noexcept { return m ? a : b; }
    /// 1 where m, else 0.
    [[nodiscard]] static DUALQUAT_INLINE V flag(M m) noexcept { return m ? T(1) : T(0); }
    /// -x where m, else x.
    [[nodiscard]] static DUALQUAT_INLINE V negate_where(M m, V x) noexcept { return m ? -x : x; }
    [[nodiscard]] static DUALQUAT_INLINE M mask_or(M a, M b) noexcept { return a || b; }
    [[nodiscard]] static DUALQUAT_INLINE M mask_and(M a, M b) noexcept { return a && b; }
    [[nodiscard]] static DUALQUAT_INLINE M mask_not(M a) noexcept { return !a; }
    [[nodiscard]] static DUALQUAT_INLINE bool any(M m) noexcept { return m; }
    [[nodiscard]] static DUALQUAT_INLINE bool lane(M m, std::size_t) noexcept { return m; }
    [[nodiscard]] static DUALQUAT_INLINE V sqrt(V x) noexcept { return std::sqrt(x); }
    [[nodiscard]] static DUALQUAT_INLINE V abs(V x) noexcept { return std::fabs(x); }

    /// The nearest integer to x (|x| < 2^(digits - 2)) and its bits (q mod 4 = k mod 4).
    [[nodiscard]] static DUALQUAT_INLINE V round_nearest(V x, Q& q) noexcept {
#if DUALQUAT_BATCH_ROUND_BY_CONVERSION
        using S = std::make_signed_t<Q>;
        const S k = static_cast<S>(x + std::copysign(T(0.5), x));
        q = static_cast<Q>(k);
        return static_cast<T>(k);
#else
        const T kd = x + round_magic<T>;
        std::memcpy(&q, &kd, sizeof q);
        return kd - round_magic<T>;
#endif
    }
    /// (sin x, cos x) from (sin r, cos r), x = k pi/2 + r, quadrant k mod 4 in q's low bits:
    /// (s, c), (c, -s), (-s, -c), (-c, s).
    static DUALQUAT_INLINE void apply_quadrant(Q q, V& s, V& c) noexcept {
        const bool odd = (q & 1u) != 0u;
        const V s0 = odd ? c : s;
        const V c0 = odd ? s : c;
        s = (q & 2u) != 0u ? -s0 : s0;
        c = ((q + 1u) & 2u) != 0u ? -c0 : c0;
    }

    [[nodiscard]] static DUALQUAT_INLINE V load(const unsigned char* p) noexcept {
        V v;
        std::memcpy(&v, p, sizeof v);
        return v;
    }
    static DUALQUAT_INLINE void store(unsigned char* p, V v) noexcept {
        std::memcpy(p, &v, sizeof v);
    }
    /// Components 0..C-1 of one element of C values.
    template <std::size_t C>
    static DUALQUAT_INLINE void load_aos(const unsigned char* p, V (&c)[C]) noexcept {
        std::memcpy(c, p, sizeof c);
    }
    template <std::size_t C>
    static DUALQUAT_INLINE void store_aos(unsigned char* p, const V (&c)[C]) noexcept {
        std::memcpy(p, c, sizeof c);
    }
};

#if DUALQUAT_BATCH_HAS_VECTOR

/// Index lists of __builtin_shufflevector (GCC >= 12, Clang), computed at compile time.
namespace batch_shuffle {

enum Kind { even, odd, zip_lo, zip_hi, gather3_ab, gather3_c, scatter3_ab, scatter3_c };

/// Lane j of the result of shuffling two registers of N lanes (indices 0..2N-1).
/// gather3_*: component c of points stored x y z x y z... in three registers (first from the
/// first two, then the third); scatter3_*: register k of that storage from x, y (then z).
[[nodiscard]] constexpr int index(Kind kind, int n, int j, int arg) noexcept {
    switch (kind) {
        case even:
            return 2 * j;
        case odd:
            return 2 * j + 1;
        case zip_lo:
            return (j % 2 == 0 ? 0 : n) + j / 2;
        case zip_hi:
            return (j % 2 == 0 ? 0 : n) + n / 2 + j / 2;
        case gather3_ab: {
            const int e = 3 * j + arg;  // arg = component
            return e < 2 * n ? e : 0;
        }
        case gather3_c: {
            const int e = 3 * j + arg;
            return e < 2 * n ? j : n + (e - 2 * n);
        }
        case scatter3_ab: {
            const int e = arg * n + j;  // arg = register
            const int c = e % 3;
            return c == 0 ? e / 3 : c == 1 ? n + e / 3 : 0;
        }
        case scatter3_c: {
            const int e = arg * n + j;
            return e % 3 == 2 ? n + e / 3 : j;
        }
    }
    return 0;
}

template <Kind K, int N, int Arg, std::size_t... J>
constexpr auto make(std::index_sequence<J...>) noexcept {
    return std::integer_sequence<int, index(K, N, static_cast<int>(J), Arg)...>{};
}

template <class V, int... I>
[[nodiscard]] DUALQUAT_INLINE V apply(V a, V b, std::integer_sequence<int, I...>) noexcept {
    return __builtin_shufflevector(a, b, I...);
}

}  // namespace batch_shuffle

/// N lanes of T in one register.
template <class T, std::size_t N>
struct VectorLanes {
    static_assert(N >= 2 && (N & (N - 1)) == 0, "a power of two of lanes");
    using value_type = T;
    using U = batch_bits_t<T>;
    using V __attribute__((vector_size(sizeof(T) * N))) = T;
    using Q __attribute__((vector_size(sizeof(T) * N))) = U;
    using M = decltype(V{} < V{});
    static constexpr std::size_t size = N;

    template <std::size_t... I>
    [[nodiscard]] static DUALQUAT_INLINE V broadcast_impl(T x, std::index_sequence<I...>) noexcept {
        return V{(static_cast<void>(I), x)...};
    }
    [[nodiscard]] static DUALQUAT_INLINE V broadcast(T x) noexcept {
        return broadcast_impl(x, std::make_index_sequence<N>{});
    }
    [[nodiscard]] static DUALQUAT_INLINE V select(M m, V a, V b) noexcept { return m ? a : b; }
    // Bit operations with the all-ones lanes of a mask: cheaper than a select without SSE4.1.
    [[nodiscard]] static DUALQUAT_INLINE V flag(M m) noexcept {
        return __builtin_bit_cast(V, __builtin_bit_cast(Q, m) & __builtin_bit_cast(U, T(1)));
    }
    [[nodiscard]] static DUALQUAT_INLINE V negate_where(M m, V x) noexcept {
        const Q sign = __builtin_bit_cast(Q, m) & (U(1) << (8 * sizeof(T) - 1));
        return __builtin_bit_cast(V, __builtin_bit_cast(Q, x) ^ sign);
    }
    [[nodiscard]] static DUALQUAT_INLINE M mask_or(M a, M b) noexcept { return a | b; }
    [[nodiscard]] static DUALQUAT_INLINE M mask_and(M a, M b) noexcept { return a & b; }
    [[nodiscard]] static DUALQUAT_INLINE M mask_not(M a) noexcept { return ~a; }
    [[nodiscard]] static DUALQUAT_INLINE bool any(M m) noexcept {
        if constexpr (sizeof(V) == 16) {
            return _mm_movemask_epi8(__builtin_bit_cast(__m128i, m)) != 0;
#if defined(__AVX__)
        } else if constexpr (sizeof(V) == 32) {
            const __m256i b = __builtin_bit_cast(__m256i, m);
            return _mm256_testz_si256(b, b) == 0;
#endif
#if defined(__AVX512F__)
        } else if constexpr (sizeof(V) == 64) {
            const __m512i b = __builtin_bit_cast(__m512i, m);
            return _mm512_test_epi32_mask(b, b) != 0;
#endif
        } else {
            bool r = false;
            for (std::size_t i = 0; i < N; ++i) r = r || m[i] != 0;
            return r;
        }
    }
    [[nodiscard]] static DUALQUAT_INLINE bool lane(M m, std::size_t i) noexcept {
        return m[i] != 0;
    }

    [[nodiscard]] static DUALQUAT_INLINE V sqrt(V x) noexcept {
        if constexpr (std::is_same_v<T, float> && N == 4) {
            return __builtin_bit_cast(V, _mm_sqrt_ps(__builtin_bit_cast(__m128, x)));
        } else if constexpr (std::is_same_v<T, double> && N == 2) {
            return __builtin_bit_cast(V, _mm_sqrt_pd(__builtin_bit_cast(__m128d, x)));
#if defined(__AVX__)
        } else if constexpr (std::is_same_v<T, float> && N == 8) {
            return __builtin_bit_cast(V, _mm256_sqrt_ps(__builtin_bit_cast(__m256, x)));
        } else if constexpr (std::is_same_v<T, double> && N == 4) {
            return __builtin_bit_cast(V, _mm256_sqrt_pd(__builtin_bit_cast(__m256d, x)));
#endif
#if defined(__AVX512F__)
        } else if constexpr (std::is_same_v<T, float> && N == 16) {
            // The masked form: GCC 12's _mm512_sqrt_ps warns (-Wmaybe-uninitialized) about its
            // own _mm512_undefined_ps() where it is inlined.
            const __m512 v = __builtin_bit_cast(__m512, x);
            return __builtin_bit_cast(V, _mm512_mask_sqrt_ps(v, static_cast<__mmask16>(0xFFFF), v));
        } else if constexpr (std::is_same_v<T, double> && N == 8) {
            const __m512d v = __builtin_bit_cast(__m512d, x);
            return __builtin_bit_cast(V, _mm512_mask_sqrt_pd(v, static_cast<__mmask8>(0xFF), v));
#endif
        } else {
            // Wider than the target's registers: the two halves.
            using H = VectorLanes<T, N / 2>;
            const typename H::V lo = half<0>(x);
            const typename H::V hi = half<1>(x);
            return join(H::sqrt(lo), H::sqrt(hi));
        }
    }
    [[nodiscard]] static DUALQUAT_INLINE V abs(V x) noexcept {
        const Q magnitude = __builtin_bit_cast(Q, x) & ~(U(1) << (8 * sizeof(T) - 1));
        return __builtin_bit_cast(V, magnitude);
    }

    [[nodiscard]] static DUALQUAT_INLINE V round_nearest(V x, Q& q) noexcept {
#if DUALQUAT_BATCH_ROUND_BY_CONVERSION
        using S = std::make_signed_t<U>;
        using SV __attribute__((vector_size(sizeof(T) * N))) = S;
        const V half = select(x < V{}, broadcast(T(-0.5)), broadcast(T(0.5)));
        const SV k = __builtin_convertvector(x + half, SV);
        q = __builtin_bit_cast(Q, k);
        return __builtin_convertvector(k, V);
#else
        const V kd = x + round_magic<T>;
        q = __builtin_bit_cast(Q, kd);
        return kd - round_magic<T>;
#endif
    }
    static DUALQUAT_INLINE void apply_quadrant(Q q, V& s, V& c) noexcept {
        constexpr int sign_shift = 8 * sizeof(T) - 2;  // bit 1 -> the sign bit
        // The swap of odd quadrants by xor: s ^ ((s ^ c) & odd) is c where odd, s elsewhere;
        // odd = -(q & 1) is all ones there (no 64-bit compare: SSE2 has none).
        const Q odd = Q{} - (q & U(1));
        const Q bs = __builtin_bit_cast(Q, s);
        const Q bc = __builtin_bit_cast(Q, c);
        const Q swap = (bs ^ bc) & odd;
        const Q sign_s = (q & U(2)) << sign_shift;
        const Q sign_c = ((q + U(1)) & U(2)) << sign_shift;
        s = __builtin_bit_cast(V, bs ^ swap ^ sign_s);
        c = __builtin_bit_cast(V, bc ^ swap ^ sign_c);
    }

    [[nodiscard]] static DUALQUAT_INLINE V load(const unsigned char* p) noexcept {
        V v;
        std::memcpy(&v, p, sizeof v);
        return v;
    }
    static DUALQUAT_INLINE void store(unsigned char* p, V v) noexcept {
        std::memcpy(p, &v, sizeof v);
    }

    /// Elements of C components (C = 8: dual quaternions, C = 3: vectors), N of them stored one
    /// after the other at p, into one register per component (lane i = element i). Straight-line
    /// code (no loops over arrays of registers: GCC's -O2 would keep those in memory).
    template <std::size_t C>
    static DUALQUAT_INLINE void load_aos(const unsigned char* p, V (&c)[C]) noexcept {
        static_assert(C == 8 || C == 3);
        if constexpr (C == 8) {
            // The 8N values have index (lane, component) = 8 lane + component and must get
            // (component, lane) = N component + lane: a rotation of the index bits by 3 to the
            // right, or by log2(N) to the left. A perfect unshuffle (even elements, then odd)
            // rotates them right by one, a perfect shuffle (zip) left by one.
            V v0 = load(p), v1 = load(p + sizeof(V)), v2 = load(p + 2 * sizeof(V)),
              v3 = load(p + 3 * sizeof(V)), v4 = load(p + 4 * sizeof(V)),
              v5 = load(p + 5 * sizeof(V)), v6 = load(p + 6 * sizeof(V)),
              v7 = load(p + 7 * sizeof(V));
            if constexpr (N <= 8) {  // rotate left by log2(N) instead (fewer stages)
                zip(v0, v1, v2, v3, v4, v5, v6, v7);
                if constexpr (N >= 4) zip(v0, v1, v2, v3, v4, v5, v6, v7);
                if constexpr (N >= 8) zip(v0, v1, v2, v3, v4, v5, v6, v7);
            } else {
                unzip(v0, v1, v2, v3, v4, v5, v6, v7);
                unzip(v0, v1, v2, v3, v4, v5, v6, v7);
                unzip(v0, v1, v2, v3, v4, v5, v6, v7);
            }
            c[0] = v0, c[1] = v1, c[2] = v2, c[3] = v3, c[4] = v4, c[5] = v5, c[6] = v6, c[7] = v7;
        } else {
            const V v0 = load(p), v1 = load(p + sizeof(V)), v2 = load(p + 2 * sizeof(V));
            c[0] = gather3<0>(v0, v1, v2);
            c[1] = gather3<1>(v0, v1, v2);
            c[2] = gather3<2>(v0, v1, v2);
        }
    }
    template <std::size_t C>
    static DUALQUAT_INLINE void store_aos(unsigned char* p, const V (&c)[C]) noexcept {
        static_assert(C == 8 || C == 3);
        if constexpr (C == 8) {
            V v0 = c[0], v1 = c[1], v2 = c[2], v3 = c[3], v4 = c[4], v5 = c[5], v6 = c[6],
              v7 = c[7];
            if constexpr (N <= 8) {  // the inverse rotation
                unzip(v0, v1, v2, v3, v4, v5, v6, v7);
                if constexpr (N >= 4) unzip(v0, v1, v2, v3, v4, v5, v6, v7);
                if constexpr (N >= 8) unzip(v0, v1, v2, v3, v4, v5, v6, v7);
            } else {
                zip(v0, v1, v2, v3, v4, v5, v6, v7);
                zip(v0, v1, v2, v3, v4, v5, v6, v7);
                zip(v0, v1, v2, v3, v4, v5, v6, v7);
            }
            store(p, v0), store(p + sizeof(V), v1), store(p + 2 * sizeof(V), v2);
            store(p + 3 * sizeof(V), v3), store(p + 4 * sizeof(V), v4);
            store(p + 5 * sizeof(V), v5), store(p + 6 * sizeof(V), v6);
            store(p + 7 * sizeof(V), v7);
        } else {
            store(p, scatter3<0>(c[0], c[1], c[2]));
            store(p + sizeof(V), scatter3<1>(c[0], c[1], c[2]));
            store(p + 2 * sizeof(V), scatter3<2>(c[0], c[1], c[2]));
        }
    }

private:
    template <int Part, std::size_t... I>
    [[nodiscard]] static DUALQUAT_INLINE auto half_impl(V x, std::index_sequence<I...>) noexcept {
        using H __attribute__((vector_size(sizeof(T) * N / 2))) = T;
        return H{x[I + Part * N / 2]...};
    }
    template <int Part>
    [[nodiscard]] static DUALQUAT_INLINE auto half(V x) noexcept {
        return half_impl<Part>(x, std::make_index_sequence<N / 2>{});
    }
    template <class H, std::size_t... I>
    [[nodiscard]] static DUALQUAT_INLINE V join_impl(H lo, H hi,
                                                     std::index_sequence<I...>) noexcept {
        return V{(I < N / 2 ? lo[I % (N / 2)] : hi[I % (N / 2)])...};
    }
    template <class H>
    [[nodiscard]] static DUALQUAT_INLINE V join(H lo, H hi) noexcept {
        return join_impl(lo, hi, std::make_index_sequence<N>{});
    }

    /// The even elements of the 8N values, then the odd ones.
    static DUALQUAT_INLINE void unzip(V& v0, V& v1, V& v2, V& v3, V& v4, V& v5, V& v6,
                                      V& v7) noexcept {
        using batch_shuffle::even;
        using batch_shuffle::odd;
        const V w0 = shuffle<even>(v0, v1), w1 = shuffle<even>(v2, v3), w2 = shuffle<even>(v4, v5),
                w3 = shuffle<even>(v6, v7);
        const V w4 = shuffle<odd>(v0, v1), w5 = shuffle<odd>(v2, v3), w6 = shuffle<odd>(v4, v5),
                w7 = shuffle<odd>(v6, v7);
        v0 = w0, v1 = w1, v2 = w2, v3 = w3, v4 = w4, v5 = w5, v6 = w6, v7 = w7;
    }
    /// The first half of the 8N values interleaved with the second half.
    static DUALQUAT_INLINE void zip(V& v0, V& v1, V& v2, V& v3, V& v4, V& v5, V& v6,
                                    V& v7) noexcept {
        using batch_shuffle::zip_hi;
        using batch_shuffle::zip_lo;
        const V w0 = shuffle<zip_lo>(v0, v4), w1 = shuffle<zip_hi>(v0, v4),
                w2 = shuffle<zip_lo>(v1, v5), w3 = shuffle<zip_hi>(v1, v5);
        const V w4 = shuffle<zip_lo>(v2, v6), w5 = shuffle<zip_hi>(v2, v6),
                w6 = shuffle<zip_lo>(v3, v7), w7 = shuffle<zip_hi>(v3, v7);
        v0 = w0, v1 = w1, v2 = w2, v3 = w3, v4 = w4, v5 = w5, v6 = w6, v7 = w7;
    }
    template <batch_shuffle::Kind K, int Arg = 0>
    [[nodiscard]] static DUALQUAT_INLINE V shuffle(V a, V b) noexcept {
        return batch_shuffle::apply(
            a, b, batch_shuffle::make<K, static_cast<int>(N), Arg>(std::make_index_sequence<N>{}));
    }
    template <int C>
    [[nodiscard]] static DUALQUAT_INLINE V gather3(V a, V b, V c) noexcept {
        return shuffle<batch_shuffle::gather3_c, C>(shuffle<batch_shuffle::gather3_ab, C>(a, b), c);
    }
    template <int R>
    [[nodiscard]] static DUALQUAT_INLINE V scatter3(V x, V y, V z) noexcept {
        return shuffle<batch_shuffle::scatter3_c, R>(shuffle<batch_shuffle::scatter3_ab, R>(x, y),
                                                     z);
    }
};

#endif  // DUALQUAT_BATCH_HAS_VECTOR

/// K registers of policy B side by side, as one register of K * B::size lanes: every operation
/// is K independent operations, adjacent in the code. The kernels are long dependency chains
/// (sqrt -> division -> polynomial -> sincos -> products, ~150 cycles); one register of them
/// fills the out-of-order window before the next one starts, K of them interleaved keep the
/// execution units busy. ScLERP per element, GCC 12 -O2 (SSE2), n = 1024: float 10.3 / 8.3 / 7.0
/// ns and double 23.3 / 17.0 / 14.0 ns for K = 1 / 2 / 4 (more spill code beyond); AVX-512: float
/// 4.0 / 3.1, double 8.8 / 6.9 ns for K = 1 / 2. The short kernels (DLB, normalize) gain nothing.
/// Element i is lane i % B::size of part i / B::size.
template <class B, std::size_t K>
struct MultiLanes {
    static_assert(K >= 1);
    using value_type = typename B::value_type;
    using T = value_type;
    static constexpr std::size_t parts = K;
    static constexpr std::size_t size = B::size * K;
    using BV = typename B::V;
    using BM = typename B::M;
    using Seq = std::make_index_sequence<K>;

    struct M {
        BM p[K];
    };
    struct Q {
        typename B::Q p[K];
    };
    // The part operations (functors: always inlined, unlike lambdas).
    struct Add {
        DUALQUAT_INLINE BV operator()(const BV& x, const BV& y) const noexcept { return x + y; }
    };
    struct Sub {
        DUALQUAT_INLINE BV operator()(const BV& x, const BV& y) const noexcept { return x - y; }
    };
    struct Mul {
        DUALQUAT_INLINE BV operator()(const BV& x, const BV& y) const noexcept { return x * y; }
    };
    struct Div {
        DUALQUAT_INLINE BV operator()(const BV& x, const BV& y) const noexcept { return x / y; }
    };
    struct Neg {
        DUALQUAT_INLINE BV operator()(const BV& x, const BV&) const noexcept { return -x; }
    };
    struct Less {
        DUALQUAT_INLINE BM operator()(const BV& x, const BV& y) const noexcept { return x < y; }
    };
    struct LessEq {
        DUALQUAT_INLINE BM operator()(const BV& x, const BV& y) const noexcept { return x <= y; }
    };
    struct V {
        BV p[K];

        // The arithmetic the kernels use, part by part (hidden friends, found by ADL).
        friend DUALQUAT_INLINE V operator+(const V& a, const V& b) noexcept {
            return map(a, b, Add{}, Seq{});
        }
        friend DUALQUAT_INLINE V operator-(const V& a, const V& b) noexcept {
            return map(a, b, Sub{}, Seq{});
        }
        friend DUALQUAT_INLINE V operator*(const V& a, const V& b) noexcept {
            return map(a, b, Mul{}, Seq{});
        }
        friend DUALQUAT_INLINE V operator/(const V& a, const V& b) noexcept {
            return map(a, b, Div{}, Seq{});
        }
        friend DUALQUAT_INLINE V operator-(const V& a) noexcept { return map(a, a, Neg{}, Seq{}); }
        friend DUALQUAT_INLINE V operator+(const V& a, T b) noexcept { return a + broadcast(b); }
        friend DUALQUAT_INLINE V operator-(const V& a, T b) noexcept { return a - broadcast(b); }
        friend DUALQUAT_INLINE V operator*(const V& a, T b) noexcept { return a * broadcast(b); }
        friend DUALQUAT_INLINE V operator/(const V& a, T b) noexcept { return a / broadcast(b); }
        friend DUALQUAT_INLINE V operator+(T a, const V& b) noexcept { return broadcast(a) + b; }
        friend DUALQUAT_INLINE V operator-(T a, const V& b) noexcept { return broadcast(a) - b; }
        friend DUALQUAT_INLINE V operator*(T a, const V& b) noexcept { return broadcast(a) * b; }
        friend DUALQUAT_INLINE V operator/(T a, const V& b) noexcept { return broadcast(a) / b; }
        friend DUALQUAT_INLINE M operator<(const V& a, const V& b) noexcept {
            return compare(a, b, Less{}, Seq{});
        }
        friend DUALQUAT_INLINE M operator>(const V& a, const V& b) noexcept { return b < a; }
        friend DUALQUAT_INLINE M operator<=(const V& a, const V& b) noexcept {
            return compare(a, b, LessEq{}, Seq{});
        }
        friend DUALQUAT_INLINE M operator>=(const V& a, const V& b) noexcept { return b <= a; }
        friend DUALQUAT_INLINE M operator<(const V& a, T b) noexcept { return a < broadcast(b); }
        friend DUALQUAT_INLINE M operator>(const V& a, T b) noexcept { return broadcast(b) < a; }
        friend DUALQUAT_INLINE M operator<=(const V& a, T b) noexcept { return a <= broadcast(b); }
        friend DUALQUAT_INLINE M operator>=(const V& a, T b) noexcept { return broadcast(b) <= a; }
    };

    template <class F, std::size_t... I>
    [[nodiscard]] static DUALQUAT_INLINE V map(const V& a, const V& b, F f,
                                               std::index_sequence<I...>) noexcept {
        return V{{f(a.p[I], b.p[I])...}};
    }
    template <class F, std::size_t... I>
    [[nodiscard]] static DUALQUAT_INLINE M compare(const V& a, const V& b, F f,
                                                   std::index_sequence<I...>) noexcept {
        return M{{f(a.p[I], b.p[I])...}};
    }
    template <std::size_t... I>
    [[nodiscard]] static DUALQUAT_INLINE V broadcast_impl(T x, std::index_sequence<I...>) noexcept {
        return V{{(static_cast<void>(I), B::broadcast(x))...}};
    }
    [[nodiscard]] static DUALQUAT_INLINE V broadcast(T x) noexcept {
        return broadcast_impl(x, Seq{});
    }

    template <std::size_t... I>
    [[nodiscard]] static DUALQUAT_INLINE V select_impl(const M& m, const V& a, const V& b,
                                                       std::index_sequence<I...>) noexcept {
        return V{{B::select(m.p[I], a.p[I], b.p[I])...}};
    }
    [[nodiscard]] static DUALQUAT_INLINE V select(const M& m, const V& a, const V& b) noexcept {
        return select_impl(m, a, b, Seq{});
    }
    template <std::size_t... I>
    [[nodiscard]] static DUALQUAT_INLINE V flag_impl(const M& m,
                                                     std::index_sequence<I...>) noexcept {
        return V{{B::flag(m.p[I])...}};
    }
    [[nodiscard]] static DUALQUAT_INLINE V flag(const M& m) noexcept { return flag_impl(m, Seq{}); }
    template <std::size_t... I>
    [[nodiscard]] static DUALQUAT_INLINE V negate_where_impl(const M& m, const V& x,
                                                             std::index_sequence<I...>) noexcept {
        return V{{B::negate_where(m.p[I], x.p[I])...}};
    }
    [[nodiscard]] static DUALQUAT_INLINE V negate_where(const M& m, const V& x) noexcept {
        return negate_where_impl(m, x, Seq{});
    }
    template <std::size_t... I>
    [[nodiscard]] static DUALQUAT_INLINE M mask_or_impl(const M& a, const M& b,
                                                        std::index_sequence<I...>) noexcept {
        return M{{B::mask_or(a.p[I], b.p[I])...}};
    }
    [[nodiscard]] static DUALQUAT_INLINE M mask_or(const M& a, const M& b) noexcept {
        return mask_or_impl(a, b, Seq{});
    }
    template <std::size_t... I>
    [[nodiscard]] static DUALQUAT_INLINE M mask_and_impl(const M& a, const M& b,
                                                         std::index_sequence<I...>) noexcept {
        return M{{B::mask_and(a.p[I], b.p[I])...}};
    }
    [[nodiscard]] static DUALQUAT_INLINE M mask_and(const M& a, const M& b) noexcept {
        return mask_and_impl(a, b, Seq{});
    }
    template <std::size_t... I>
    [[nodiscard]] static DUALQUAT_INLINE M mask_not_impl(const M& a,
                                                         std::index_sequence<I...>) noexcept {
        return M{{B::mask_not(a.p[I])...}};
    }
    [[nodiscard]] static DUALQUAT_INLINE M mask_not(const M& a) noexcept {
        return mask_not_impl(a, Seq{});
    }
    template <std::size_t... I>
    [[nodiscard]] static DUALQUAT_INLINE BM or_all(const M& m,
                                                   std::index_sequence<0, I...>) noexcept {
        BM r = m.p[0];
        ((r = B::mask_or(r, m.p[I])), ...);
        return r;
    }
    /// One test of the OR of all parts.
    [[nodiscard]] static DUALQUAT_INLINE bool any(const M& m) noexcept {
        return B::any(or_all(m, Seq{}));
    }
    [[nodiscard]] static DUALQUAT_INLINE bool lane(const M& m, std::size_t i) noexcept {
        return B::lane(m.p[i / B::size], i % B::size);
    }
    template <std::size_t... I>
    [[nodiscard]] static DUALQUAT_INLINE V sqrt_impl(const V& x,
                                                     std::index_sequence<I...>) noexcept {
        return V{{B::sqrt(x.p[I])...}};
    }
    [[nodiscard]] static DUALQUAT_INLINE V sqrt(const V& x) noexcept { return sqrt_impl(x, Seq{}); }
    template <std::size_t... I>
    [[nodiscard]] static DUALQUAT_INLINE V abs_impl(const V& x,
                                                    std::index_sequence<I...>) noexcept {
        return V{{B::abs(x.p[I])...}};
    }
    [[nodiscard]] static DUALQUAT_INLINE V abs(const V& x) noexcept { return abs_impl(x, Seq{}); }
    template <std::size_t... I>
    [[nodiscard]] static DUALQUAT_INLINE V round_nearest_impl(const V& x, Q& q,
                                                              std::index_sequence<I...>) noexcept {
        return V{{B::round_nearest(x.p[I], q.p[I])...}};
    }
    [[nodiscard]] static DUALQUAT_INLINE V round_nearest(const V& x, Q& q) noexcept {
        return round_nearest_impl(x, q, Seq{});
    }
    static DUALQUAT_INLINE void apply_quadrant(const Q& q, V& s, V& c) noexcept {
        apply_quadrant_impl(q, s, c, Seq{});
    }
    template <std::size_t... I>
    static DUALQUAT_INLINE void apply_quadrant_impl(const Q& q, V& s, V& c,
                                                    std::index_sequence<I...>) noexcept {
        (B::apply_quadrant(q.p[I], s.p[I], c.p[I]), ...);
    }

    template <std::size_t... I>
    [[nodiscard]] static DUALQUAT_INLINE V load_impl(const unsigned char* p,
                                                     std::index_sequence<I...>) noexcept {
        return V{{B::load(p + I * sizeof(BV))...}};
    }
    [[nodiscard]] static DUALQUAT_INLINE V load(const unsigned char* p) noexcept {
        return load_impl(p, Seq{});
    }
    template <std::size_t... I>
    static DUALQUAT_INLINE void store_impl(unsigned char* p, const V& v,
                                           std::index_sequence<I...>) noexcept {
        (B::store(p + I * sizeof(BV), v.p[I]), ...);
    }
    static DUALQUAT_INLINE void store(unsigned char* p, const V& v) noexcept {
        store_impl(p, v, Seq{});
    }
    /// Part k holds elements k N .. k N + N - 1 (N = B::size), C components each.
    template <std::size_t C>
    static DUALQUAT_INLINE void load_aos(const unsigned char* p, V (&c)[C]) noexcept {
        load_aos_impl<C>(p, c, Seq{});
    }
    template <std::size_t C, std::size_t... I>
    static DUALQUAT_INLINE void load_aos_impl(const unsigned char* p, V (&c)[C],
                                              std::index_sequence<I...>) noexcept {
        (load_part<C, I>(p, c), ...);
    }
    template <std::size_t C, std::size_t Part>
    static DUALQUAT_INLINE void load_part(const unsigned char* p, V (&c)[C]) noexcept {
        BV b[C];
        B::template load_aos<C>(p + Part * B::size * C * sizeof(T), b);
        copy_in<C, Part>(c, b, std::make_index_sequence<C>{});
    }
    template <std::size_t C, std::size_t Part, std::size_t... J>
    static DUALQUAT_INLINE void copy_in(V (&c)[C], const BV (&b)[C],
                                        std::index_sequence<J...>) noexcept {
        ((c[J].p[Part] = b[J]), ...);
    }
    template <std::size_t C>
    static DUALQUAT_INLINE void store_aos(unsigned char* p, const V (&c)[C]) noexcept {
        store_aos_impl<C>(p, c, Seq{});
    }
    template <std::size_t C, std::size_t... I>
    static DUALQUAT_INLINE void store_aos_impl(unsigned char* p, const V (&c)[C],
                                               std::index_sequence<I...>) noexcept {
        (store_part<C, I>(p, c, std::make_index_sequence<C>{}), ...);
    }
    template <std::size_t C, std::size_t Part, std::size_t... J>
    static DUALQUAT_INLINE void store_part(unsigned char* p, const V (&c)[C],
                                           std::index_sequence<J...>) noexcept {
        const BV b[C] = {c[J].p[Part]...};
        B::template store_aos<C>(p + Part * B::size * C * sizeof(T), b);
    }
};

#if DUALQUAT_BATCH_HAS_VECTOR
template <class T>
using BatchRegister = VectorLanes<T, DUALQUAT_BATCH_VECTOR_BYTES / sizeof(T)>;
#else
template <class T>
using BatchRegister = ScalarLanes<T>;
#endif

/// The policies of the public batch functions: one register per step for the short kernels
/// (DLB, normalize, transform_point: more parts only add spills), DUALQUAT_BATCH_PARTS for
/// the interpolators with a transcendental chain (ScLERP, SEP, KenLERP).
template <class T>
using BatchLanes = MultiLanes<BatchRegister<T>, 1>;
template <class T>
using BatchLanesLong = MultiLanes<BatchRegister<T>, DUALQUAT_BATCH_PARTS>;

}  // namespace DUALQUAT_BATCH_ABI
}  // namespace dualquat::detail

DUALQUAT_BATCH_DIAGNOSTICS_POP

#endif  // DUALQUAT_DETAIL_BATCH_SIMD_HPP
