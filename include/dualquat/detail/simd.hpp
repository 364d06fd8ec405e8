#ifndef DUALQUAT_DETAIL_SIMD_HPP
#define DUALQUAT_DETAIL_SIMD_HPP

/// @file
/// @brief The one SIMD abstraction of the library: lane types and the operations the formulas
/// use on them. Internal.
///
/// A *lane type* V is either a plain T (one value) or a `Pack<T, W, K>`: K vector registers of
/// W bytes side by side, one value per lane. Every formula of the library (fast_math.hpp,
/// series.hpp, the kernels of dual_quaternion.hpp, conversions.hpp and interpolation.hpp) is a
/// template over V that uses only
/// - the arithmetic operators (+ - * /, unary -; V with V, V with T), and comparisons, which
///   give a mask (`mask_t<V>`: bool for T);
/// - the free functions of this header: select, flag, negate_where, abs, sqrt, any, lane,
///   mask_or / mask_and / mask_not, round_nearest, apply_quadrant, opaque.
/// So the scalar functions (V = T) and the batch kernels (V = Pack) run the same source; where
/// the scalar code branches, the formula is written as a select guarded by `if (any(mask))`,
/// which for V = T is the branch itself.
///
/// Registers: GCC >= 12 and Clang >= 14 vector extensions (`vector_size`) on x86 with SSE2 or
/// more; the compiler emits SSE2, AVX2 or AVX-512 code from the same source, as the -m flags
/// allow, and the ABI namespace (config.hpp) is named after them. Square roots and mask tests are
/// the compilers' own x86 builtins, so no intrinsics header is included (but by Clang at
/// -mavx512f, whose 512-bit builtins differ from GCC's). Without
/// DUALQUAT_SIMD (DUALQUAT_NO_SIMD, other compilers, other targets) only V = T exists.
///
/// K registers interleaved: the long kernels are dependency chains (sqrt -> division ->
/// polynomial -> sincos -> products); K independent chains adjacent in the code keep the
/// execution units busy where one would wait.

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <type_traits>
#include <utility>

#include <dualquat/config.hpp>
#include <dualquat/dispatch.hpp>

#if DUALQUAT_SIMD && defined(__clang__) && defined(__AVX512F__)
#include <immintrin.h>  // Clang's 512-bit square root and mask test
#elif DUALQUAT_DISPATCH
// GCC declares an instruction set's builtins where a target pragma first enables it (its
// intrinsics headers rely on this): these lines declare the AVX and AVX-512 builtins that
// reg_sqrt and reg_any below use for the dispatch target's registers, without <immintrin.h>.
// Only functions with that target attribute reach them.
#pragma GCC push_options
#pragma GCC target("avx512f")
#pragma GCC pop_options
#endif

namespace dualquat::detail {
inline namespace DUALQUAT_ABI {
namespace simd {

/// The unsigned integer of a float's or double's width.
template <class T>
using bits_t = std::conditional_t<sizeof(T) == 4, std::uint32_t, std::uint64_t>;

/// f(std::integral_constant<std::size_t, I>) for I = 0 .. K-1, unrolled (a loop over an array of
/// registers would keep them in memory at -O2).
template <class F, std::size_t... I>
DUALQUAT_INLINE void each_impl(F& f, std::index_sequence<I...>) noexcept {
    (f(std::integral_constant<std::size_t, I>{}), ...);
}
template <std::size_t K, class F>
DUALQUAT_INLINE void each(F&& f) noexcept {
    each_impl(f, std::make_index_sequence<K>{});
}

/// Rounding to the nearest integer by adding and subtracting 1.5 * 2^(digits - 1): exact and
/// branch-free for |x| < 2^(digits - 2), no conversion to an integer (which is undefined
/// behaviour out of range), and the integer's low bits are the low bits of the sum's
/// significand (k mod 4 included, also for negative k). The sum passes through opaque(), so
/// that -ffast-math cannot fold (x + m) - m to x.
template <class T>
inline constexpr T round_magic = std::is_same_v<T, float> ? T(0x1.8p23) : T(0x1.8p52);

// ---- one lane: V = T ------------------------------------------------------------------------

/// Makes x opaque to the optimizer (no instruction): the reassociation of -ffast-math and the
/// contraction into fused multiply-adds stop at it. Used where the order of the rounding
/// matters: the argument reduction of sincos and the magic rounding (under -ffast-math), and the quantities that decide
/// a branch (the shortest-path sign, the series thresholds), which the scalar and the batch code
/// must decide alike.
template <class T, std::enable_if_t<std::is_floating_point_v<T>, int> = 0>
DUALQUAT_INLINE void opaque(T& x) noexcept {
#if defined(__GNUC__) || defined(__clang__)
#if defined(__SSE2__)
    __asm__("" : "+x"(x));
#else
    __asm__("" : "+r,m"(x));
#endif
#else
    static_cast<void>(x);
#endif
}

template <class T, std::enable_if_t<std::is_floating_point_v<T>, int> = 0>
[[nodiscard]] DUALQUAT_INLINE T select(bool m, T a, T b) noexcept {
    return m ? a : b;
}
/// 1 where m, else 0.
template <class T>
[[nodiscard]] DUALQUAT_INLINE T flag(bool m) noexcept {
    return m ? T(1) : T(0);
}
/// -x where m, else x.
template <class T, std::enable_if_t<std::is_floating_point_v<T>, int> = 0>
[[nodiscard]] DUALQUAT_INLINE T negate_where(bool m, T x) noexcept {
    return m ? -x : x;
}
template <class T, std::enable_if_t<std::is_floating_point_v<T>, int> = 0>
[[nodiscard]] DUALQUAT_INLINE T abs(T x) noexcept {
    return detail::math::fabs(x);
}
template <class T, std::enable_if_t<std::is_floating_point_v<T>, int> = 0>
[[nodiscard]] DUALQUAT_INLINE T sqrt(T x) noexcept {
    return detail::math::sqrt(x);
}
[[nodiscard]] DUALQUAT_INLINE bool any(bool m) noexcept { return m; }
[[nodiscard]] DUALQUAT_INLINE bool lane(bool m, std::size_t) noexcept { return m; }
[[nodiscard]] DUALQUAT_INLINE bool mask_or(bool a, bool b) noexcept { return a || b; }
[[nodiscard]] DUALQUAT_INLINE bool mask_and(bool a, bool b) noexcept { return a && b; }
[[nodiscard]] DUALQUAT_INLINE bool mask_not(bool a) noexcept { return !a; }

/// The nearest integer to x (|x| < 2^(digits - 2)), and in q bits whose low two are k mod 4.
/// Beyond that range the result is meaningless (and defined): the callers recompute those.
template <class T, std::enable_if_t<std::is_floating_point_v<T>, int> = 0>
[[nodiscard]] DUALQUAT_INLINE T round_nearest(T x, bits_t<T>& q) noexcept {
    T kd = x + round_magic<T>;
#if defined(__FAST_MATH__)
    opaque(kd);  // -ffast-math would fold (x + magic) - magic into x
#endif
    std::memcpy(&q, &kd, sizeof q);
    return kd - round_magic<T>;
}
/// (sin x, cos x) from (sin r, cos r), x = k pi/2 + r, quadrant k mod 4 in q's low bits:
/// (s, c), (c, -s), (-s, -c), (-c, s).
template <class T, std::enable_if_t<std::is_floating_point_v<T>, int> = 0>
DUALQUAT_INLINE void apply_quadrant(bits_t<T> q, T& s, T& c) noexcept {
    const bool odd = (q & 1u) != 0u;
    const T s0 = odd ? c : s;
    const T c0 = odd ? s : c;
    s = (q & 2u) != 0u ? -s0 : s0;
    c = ((q + 1u) & 2u) != 0u ? -c0 : c0;
}

template <class T, std::enable_if_t<std::is_floating_point_v<T>, int> = 0>
[[nodiscard]] DUALQUAT_INLINE T load(const T* p) noexcept {
    return *p;
}
template <class T, std::enable_if_t<std::is_floating_point_v<T>, int> = 0>
DUALQUAT_INLINE void store(T* p, T v) noexcept {
    *p = v;
}

template <class V>
struct lane_traits {
    using value_type = V;
    using mask = bool;
    using bits = bits_t<V>;
    static constexpr std::size_t size = 1;
    static constexpr std::size_t register_bytes = sizeof(V);
};

#if DUALQUAT_SIMD

// ---- one register: W bytes of T --------------------------------------------------------------

template <class T, std::size_t W>
struct RegType {
    using type __attribute__((vector_size(W))) = T;
    using bits __attribute__((vector_size(W))) = bits_t<T>;
};
/// A vector register of W bytes of T (a GCC/Clang vector-extension type).
template <class T, std::size_t W>
using reg_t = typename RegType<T, W>::type;
/// Its integer twin: the comparisons' masks and the bit operations.
template <class T, std::size_t W>
using reg_bits_t = typename RegType<T, W>::bits;

/// The widest register of the compile-time target. Registers wider than it occur only in a
/// function with a wider target attribute (the runtime dispatch, DUALQUAT_DISPATCH): the
/// helpers below give them the instructions of their width (GCC's builtins, declared above),
/// and move them through may_alias vector types (a memcpy of them goes through the stack in
/// such functions). Taking them in halves instead cost store-forwarding stalls there: GCC
/// extracted each half through memory.
#if defined(__AVX512F__)
inline constexpr std::size_t target_bytes = 64;
#elif defined(__AVX__)
inline constexpr std::size_t target_bytes = 32;
#else
inline constexpr std::size_t target_bytes = 16;
#endif

/// Two halves joined.
template <class H, std::size_t... I>
[[nodiscard]] DUALQUAT_INLINE auto reg_join(const H& lo, const H& hi,
                                            std::index_sequence<I...> /*all*/) noexcept {
    return __builtin_shufflevector(lo, hi, static_cast<int>(I)...);
}

/// A register from memory (any alignment) and back.
template <class R>
[[nodiscard]] DUALQUAT_INLINE R reg_load(const unsigned char* p) noexcept {
    if constexpr (sizeof(R) > target_bytes) {
        using E = std::remove_cv_t<std::remove_reference_t<decltype(R{}[0])>>;
        using U __attribute__((vector_size(sizeof(R)), aligned(alignof(E)), may_alias)) = E;
        return *static_cast<const U*>(static_cast<const void*>(p));
    } else {
        R r{};
        std::memcpy(&r, p, sizeof r);
        return r;
    }
}
template <class R>
DUALQUAT_INLINE void reg_store(unsigned char* p, const R& r) noexcept {
    if constexpr (sizeof(R) > target_bytes) {
        using E = std::remove_cv_t<std::remove_reference_t<decltype(R{}[0])>>;
        using U __attribute__((vector_size(sizeof(R)), aligned(alignof(E)), may_alias)) = E;
        *static_cast<U*>(static_cast<void*>(p)) = r;
    } else {
        std::memcpy(p, &r, sizeof r);
    }
}

/// x in every lane of a register (an initializer list: R{} + x would add 0 at run time, as
/// x + 0 is not x for x = -0).
template <class R, class T, std::size_t... I>
[[nodiscard]] DUALQUAT_INLINE R reg_splat_impl(T x, std::index_sequence<I...>) noexcept {
    return R{(static_cast<void>(I), x)...};
}
template <class R, class T>
[[nodiscard]] DUALQUAT_INLINE R reg_splat(T x) noexcept {
    return reg_splat_impl<R>(x, std::make_index_sequence<sizeof(R) / sizeof(T)>{});
}

/// sqrt in every lane (the compilers' own x86 builtins: no errno branch, no intrinsics header).
template <class R>
[[nodiscard]] DUALQUAT_INLINE R reg_sqrt(const R& x) noexcept {
    constexpr bool is_float =
        std::is_same_v<std::remove_cv_t<std::remove_reference_t<decltype(x[0])>>, float>;
    if constexpr (sizeof(R) == 16) {
        if constexpr (is_float) {
            return __builtin_ia32_sqrtps(x);
        } else {
            return __builtin_ia32_sqrtpd(x);
        }
#if defined(__AVX__) || DUALQUAT_DISPATCH
    } else if constexpr (sizeof(R) == 32) {
        if constexpr (is_float) {
            return __builtin_ia32_sqrtps256(x);
        } else {
            return __builtin_ia32_sqrtpd256(x);
        }
#endif
#if defined(__clang__) && defined(__AVX512F__)
    } else if constexpr (sizeof(R) == 64) {
        if constexpr (is_float) {
            return __builtin_bit_cast(R, _mm512_sqrt_ps(__builtin_bit_cast(__m512, x)));
        } else {
            return __builtin_bit_cast(R, _mm512_sqrt_pd(__builtin_bit_cast(__m512d, x)));
        }
#elif defined(__AVX512F__) || DUALQUAT_DISPATCH
    } else if constexpr (sizeof(R) == 64) {
        // What GCC's _mm512_sqrt_ps/pd expand to, with the input as the (unused) merge source:
        // every lane, the current rounding (4).
        if constexpr (is_float) {
            return __builtin_ia32_sqrtps512_mask(x, x, static_cast<short>(-1), 4);
        } else {
            return __builtin_ia32_sqrtpd512_mask(x, x, static_cast<char>(-1), 4);
        }
#endif
    } else {
        static_assert(sizeof(R) == 16, "a register wider than the target and the dispatch have");
        return x;
    }
}

/// Whether any lane of a mask register is set.
template <class M>
[[nodiscard]] DUALQUAT_INLINE bool reg_any(const M& m) noexcept {
    if constexpr (sizeof(M) == 16) {
        using C __attribute__((vector_size(16))) = char;
        return __builtin_ia32_pmovmskb128(__builtin_bit_cast(C, m)) != 0;
#if defined(__AVX__) || DUALQUAT_DISPATCH
    } else if constexpr (sizeof(M) == 32) {
        using L __attribute__((vector_size(32))) = long long;
        const L b = __builtin_bit_cast(L, m);
        return __builtin_ia32_ptestz256(b, b) == 0;
#endif
#if defined(__clang__) && defined(__AVX512F__)
    } else if constexpr (sizeof(M) == 64) {
        const __m512i b = __builtin_bit_cast(__m512i, m);
        return _mm512_test_epi32_mask(b, b) != 0;
#elif defined(__AVX512F__) || DUALQUAT_DISPATCH
    } else if constexpr (sizeof(M) == 64) {
        using I __attribute__((vector_size(64))) = int;
        const I b = __builtin_bit_cast(I, m);
        return __builtin_ia32_ptestmd512(b, b, static_cast<unsigned short>(0xFFFF)) != 0;
#endif
    } else {
        static_assert(sizeof(M) == 16, "a register wider than the target and the dispatch have");
        return false;
    }
}

template <class R>
DUALQUAT_INLINE void reg_opaque(R& x) noexcept {
    if constexpr (sizeof(R) == 64) {
#if defined(__AVX512F__)
        __asm__("" : "+v"(x));
#else
        // Below -mavx512f only the dispatch target (DUALQUAT_DISPATCH, batch.hpp) has 64-byte
        // registers, and it is compiled without contraction and without -ffast-math: nothing
        // to keep from the optimizer there (with -mfma, GCC warns that a 64-byte operand does
        // not match the constraint, even inside that target).
        static_cast<void>(x);
#endif
    } else {
        __asm__("" : "+x"(x));
    }
}

// ---- Pack<T, W, K>: K registers of W bytes, lane i of the pack = lane i % L of register i / L --

template <class T, std::size_t W, std::size_t K>
struct PackMask {
    reg_bits_t<T, W> p[K];
};

// The part-wise operations (functors: always inlined, unlike lambdas).
struct Add {
    template <class R>
    DUALQUAT_INLINE R operator()(const R& a, const R& b) const noexcept {
        return a + b;
    }
};
struct Sub {
    template <class R>
    DUALQUAT_INLINE R operator()(const R& a, const R& b) const noexcept {
        return a - b;
    }
};
struct Mul {
    template <class R>
    DUALQUAT_INLINE R operator()(const R& a, const R& b) const noexcept {
        return a * b;
    }
};
struct Div {
    template <class R>
    DUALQUAT_INLINE R operator()(const R& a, const R& b) const noexcept {
        return a / b;
    }
};
/// A comparison's mask (signed lanes) as the unsigned bits of reg_bits_t.
template <class M>
[[nodiscard]] DUALQUAT_INLINE auto as_bits(const M& m) noexcept {
    using E = std::make_unsigned_t<std::remove_cv_t<std::remove_reference_t<decltype(m[0])>>>;
    using U __attribute__((vector_size(sizeof(M)))) = E;
    return __builtin_bit_cast(U, m);
}
struct Less {
    template <class R>
    DUALQUAT_INLINE auto operator()(const R& a, const R& b) const noexcept {
        return as_bits(a < b);
    }
};
struct LessEq {
    template <class R>
    DUALQUAT_INLINE auto operator()(const R& a, const R& b) const noexcept {
        return as_bits(a <= b);
    }
};
struct Or {
    template <class R>
    DUALQUAT_INLINE R operator()(const R& a, const R& b) const noexcept {
        return a | b;
    }
};
struct And {
    template <class R>
    DUALQUAT_INLINE R operator()(const R& a, const R& b) const noexcept {
        return a & b;
    }
};

/// out.p[i] = f(a.p[i], b.p[i]) for every register.
template <class Out, class F, class A, class B, std::size_t... I>
[[nodiscard]] DUALQUAT_INLINE Out map2(F f, const A& a, const B& b,
                                       std::index_sequence<I...>) noexcept {
    return Out{{f(a.p[I], b.p[I])...}};
}

template <class T, std::size_t W, std::size_t K>
struct Pack {
    static_assert(W == 16 || W == 32 || W == 64, "16, 32 or 64 bytes");
    using value_type = T;
    using R = reg_t<T, W>;
    using Mask = PackMask<T, W, K>;
    using Seq = std::make_index_sequence<K>;
    static constexpr std::size_t lanes_per_reg = W / sizeof(T);
    static constexpr std::size_t size = K * lanes_per_reg;

    R p[K];

    /// x in every lane.
    [[nodiscard]] static DUALQUAT_INLINE Pack broadcast(T x) noexcept {
        const R r = reg_splat<R>(x);
        Pack out{};
        each<K>([&](auto i) DUALQUAT_LAMBDA_INLINE { out.p[i] = r; });
        return out;
    }

    friend DUALQUAT_INLINE Pack operator+(const Pack& a, const Pack& b) noexcept {
        return map2<Pack>(Add{}, a, b, Seq{});
    }
    friend DUALQUAT_INLINE Pack operator-(const Pack& a, const Pack& b) noexcept {
        return map2<Pack>(Sub{}, a, b, Seq{});
    }
    friend DUALQUAT_INLINE Pack operator*(const Pack& a, const Pack& b) noexcept {
        return map2<Pack>(Mul{}, a, b, Seq{});
    }
    friend DUALQUAT_INLINE Pack operator/(const Pack& a, const Pack& b) noexcept {
        return map2<Pack>(Div{}, a, b, Seq{});
    }
    /// The sign flipped, as the scalar -x (0 - x would make -(+0) = +0, not -0).
    friend DUALQUAT_INLINE Pack operator-(const Pack& a) noexcept {
        Pack r{};
        each<K>([&](auto i) DUALQUAT_LAMBDA_INLINE { r.p[i] = -a.p[i]; });
        return r;
    }
    friend DUALQUAT_INLINE Pack operator+(const Pack& a, T b) noexcept { return a + broadcast(b); }
    friend DUALQUAT_INLINE Pack operator-(const Pack& a, T b) noexcept { return a - broadcast(b); }
    friend DUALQUAT_INLINE Pack operator*(const Pack& a, T b) noexcept { return a * broadcast(b); }
    friend DUALQUAT_INLINE Pack operator/(const Pack& a, T b) noexcept { return a / broadcast(b); }
    friend DUALQUAT_INLINE Pack operator+(T a, const Pack& b) noexcept { return broadcast(a) + b; }
    friend DUALQUAT_INLINE Pack operator-(T a, const Pack& b) noexcept { return broadcast(a) - b; }
    friend DUALQUAT_INLINE Pack operator*(T a, const Pack& b) noexcept { return broadcast(a) * b; }
    friend DUALQUAT_INLINE Pack operator/(T a, const Pack& b) noexcept { return broadcast(a) / b; }
    friend DUALQUAT_INLINE Mask operator<(const Pack& a, const Pack& b) noexcept {
        return map2<Mask>(Less{}, a, b, Seq{});
    }
    friend DUALQUAT_INLINE Mask operator<=(const Pack& a, const Pack& b) noexcept {
        return map2<Mask>(LessEq{}, a, b, Seq{});
    }
    friend DUALQUAT_INLINE Mask operator>(const Pack& a, const Pack& b) noexcept { return b < a; }
    friend DUALQUAT_INLINE Mask operator>=(const Pack& a, const Pack& b) noexcept { return b <= a; }
    friend DUALQUAT_INLINE Mask operator<(const Pack& a, T b) noexcept { return a < broadcast(b); }
    friend DUALQUAT_INLINE Mask operator<=(const Pack& a, T b) noexcept {
        return a <= broadcast(b);
    }
    friend DUALQUAT_INLINE Mask operator>(const Pack& a, T b) noexcept { return broadcast(b) < a; }
    friend DUALQUAT_INLINE Mask operator>=(const Pack& a, T b) noexcept {
        return broadcast(b) <= a;
    }
};

template <class T, std::size_t W, std::size_t K>
struct lane_traits<Pack<T, W, K>> {
    using value_type = T;
    using mask = PackMask<T, W, K>;
    using bits = PackMask<T, W, K>;
    static constexpr std::size_t size = Pack<T, W, K>::size;
    static constexpr std::size_t register_bytes = W;
};

// The free functions of the lane-type interface, for packs. Masks are all-ones or all-zeros per
// lane, so select and the sign operations are bit operations (cheaper than a blend below
// SSE4.1).

template <class T, std::size_t W, std::size_t K>
[[nodiscard]] DUALQUAT_INLINE Pack<T, W, K> select(const PackMask<T, W, K>& m,
                                                   const Pack<T, W, K>& a,
                                                   const Pack<T, W, K>& b) noexcept {
    using B = reg_bits_t<T, W>;
    Pack<T, W, K> r{};
    each<K>([&](auto i) DUALQUAT_LAMBDA_INLINE {
        r.p[i] = __builtin_bit_cast(reg_t<T, W>, (__builtin_bit_cast(B, a.p[i]) & m.p[i]) |
                                                     (__builtin_bit_cast(B, b.p[i]) & ~m.p[i]));
    });
    return r;
}
/// 1 where m, else 0: the bits of 1.0 kept where m. (`flag<V>(m)`: V is not deduced.)
template <class P, std::enable_if_t<!std::is_floating_point_v<P>, int> = 0>
[[nodiscard]] DUALQUAT_INLINE P flag(const typename lane_traits<P>::mask& m) noexcept {
    using T = typename P::value_type;
    using B = reg_bits_t<T, sizeof(typename P::R)>;
    constexpr std::size_t K = P::size / P::lanes_per_reg;
    const B one = __builtin_bit_cast(B, P::broadcast(T(1)).p[0]);
    P r{};
    each<K>([&](auto i) DUALQUAT_LAMBDA_INLINE {
        r.p[i] = __builtin_bit_cast(typename P::R, one & m.p[i]);
    });
    return r;
}
template <class T, std::size_t W, std::size_t K>
[[nodiscard]] DUALQUAT_INLINE Pack<T, W, K> negate_where(const PackMask<T, W, K>& m,
                                                         const Pack<T, W, K>& x) noexcept {
    using B = reg_bits_t<T, W>;
    const bits_t<T> sign = bits_t<T>(1) << (8 * sizeof(T) - 1);
    Pack<T, W, K> r{};
    each<K>([&](auto i) DUALQUAT_LAMBDA_INLINE {
        r.p[i] = __builtin_bit_cast(reg_t<T, W>, __builtin_bit_cast(B, x.p[i]) ^ (m.p[i] & sign));
    });
    return r;
}
template <class T, std::size_t W, std::size_t K>
[[nodiscard]] DUALQUAT_INLINE Pack<T, W, K> abs(const Pack<T, W, K>& x) noexcept {
    using B = reg_bits_t<T, W>;
    const bits_t<T> magnitude = ~(bits_t<T>(1) << (8 * sizeof(T) - 1));
    Pack<T, W, K> r{};
    each<K>([&](auto i) DUALQUAT_LAMBDA_INLINE {
        r.p[i] = __builtin_bit_cast(reg_t<T, W>, __builtin_bit_cast(B, x.p[i]) & magnitude);
    });
    return r;
}
template <class T, std::size_t W, std::size_t K>
[[nodiscard]] DUALQUAT_INLINE Pack<T, W, K> sqrt(const Pack<T, W, K>& x) noexcept {
    Pack<T, W, K> r{};
    each<K>([&](auto i) DUALQUAT_LAMBDA_INLINE { r.p[i] = reg_sqrt(x.p[i]); });
    return r;
}
template <class T, std::size_t W, std::size_t K>
[[nodiscard]] DUALQUAT_INLINE PackMask<T, W, K> mask_or(const PackMask<T, W, K>& a,
                                                        const PackMask<T, W, K>& b) noexcept {
    return map2<PackMask<T, W, K>>(Or{}, a, b, std::make_index_sequence<K>{});
}
template <class T, std::size_t W, std::size_t K>
[[nodiscard]] DUALQUAT_INLINE PackMask<T, W, K> mask_and(const PackMask<T, W, K>& a,
                                                         const PackMask<T, W, K>& b) noexcept {
    return map2<PackMask<T, W, K>>(And{}, a, b, std::make_index_sequence<K>{});
}
template <class T, std::size_t W, std::size_t K>
[[nodiscard]] DUALQUAT_INLINE PackMask<T, W, K> mask_not(const PackMask<T, W, K>& a) noexcept {
    PackMask<T, W, K> r{};
    each<K>([&](auto i) DUALQUAT_LAMBDA_INLINE { r.p[i] = ~a.p[i]; });
    return r;
}
/// One test of the OR of all registers.
template <class T, std::size_t W, std::size_t K>
[[nodiscard]] DUALQUAT_INLINE bool any(const PackMask<T, W, K>& m) noexcept {
    reg_bits_t<T, W> r = m.p[0];
    each<K>([&](auto i) DUALQUAT_LAMBDA_INLINE {
        if constexpr (i > 0) r |= m.p[i];
    });
    return reg_any(r);
}
template <class T, std::size_t W, std::size_t K>
[[nodiscard]] DUALQUAT_INLINE bool lane(const PackMask<T, W, K>& m, std::size_t i) noexcept {
    constexpr std::size_t L = W / sizeof(T);
    return m.p[i / L][i % L] != 0;
}
template <class T, std::size_t W, std::size_t K>
DUALQUAT_INLINE void opaque(Pack<T, W, K>& x) noexcept {
    each<K>([&](auto i) DUALQUAT_LAMBDA_INLINE { reg_opaque(x.p[i]); });
}
template <class T, std::size_t W, std::size_t K>
[[nodiscard]] DUALQUAT_INLINE Pack<T, W, K> round_nearest(const Pack<T, W, K>& x,
                                                          PackMask<T, W, K>& q) noexcept {
    Pack<T, W, K> kd = x + round_magic<T>;
#if defined(__FAST_MATH__)
    opaque(kd);  // -ffast-math would fold (x + magic) - magic into x
#endif
    each<K>([&](auto i)
                DUALQUAT_LAMBDA_INLINE { q.p[i] = __builtin_bit_cast(reg_bits_t<T, W>, kd.p[i]); });
    return kd - round_magic<T>;
}
template <class T, std::size_t W, std::size_t K>
DUALQUAT_INLINE void apply_quadrant(const PackMask<T, W, K>& q, Pack<T, W, K>& s,
                                    Pack<T, W, K>& c) noexcept {
    using B = reg_bits_t<T, W>;
    using U = bits_t<T>;
    constexpr int sign_shift = 8 * sizeof(T) - 2;  // bit 1 -> the sign bit
    each<K>([&](auto i) DUALQUAT_LAMBDA_INLINE {
        // The swap of odd quadrants by xor: s ^ ((s ^ c) & odd) is c where odd, s elsewhere;
        // odd = -(q & 1) is all ones there (no 64-bit compare: SSE2 has none).
        const B odd = B{} - (q.p[i] & U(1));
        const B bs = __builtin_bit_cast(B, s.p[i]);
        const B bc = __builtin_bit_cast(B, c.p[i]);
        const B swap = (bs ^ bc) & odd;
        const B sign_s = (q.p[i] & U(2)) << sign_shift;
        const B sign_c = ((q.p[i] + U(1)) & U(2)) << sign_shift;
        s.p[i] = __builtin_bit_cast(reg_t<T, W>, bs ^ swap ^ sign_s);
        c.p[i] = __builtin_bit_cast(reg_t<T, W>, bc ^ swap ^ sign_c);
    });
}

/// Lanes from memory (any alignment) and back.
template <class P>
[[nodiscard]] DUALQUAT_INLINE P load(const typename P::value_type* p) noexcept {
    // Register by register (reg_load: wider than the target through may_alias types, see
    // target_bytes): GCC keeps a pack of several registers moved by one memcpy in memory (a
    // store and a load more per register).
    P r{};
    each<P::size / P::lanes_per_reg>([&](auto i) DUALQUAT_LAMBDA_INLINE {
        r.p[i] = reg_load<typename P::R>(
            static_cast<const unsigned char*>(static_cast<const void*>(p + i * P::lanes_per_reg)));
    });
    return r;
}
template <class T, std::size_t W, std::size_t K>
DUALQUAT_INLINE void store(T* p, const Pack<T, W, K>& v) noexcept {
    each<K>([&](auto i) DUALQUAT_LAMBDA_INLINE {
        reg_store(static_cast<unsigned char*>(static_cast<void*>(p + i * (W / sizeof(T)))), v.p[i]);
    });
}

// ---- elements of C components stored one after the other (AoS) <-> one pack per component --

/// Index lists of __builtin_shufflevector, computed at compile time.
namespace shuffle {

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

template <class R, int... I>
[[nodiscard]] DUALQUAT_INLINE R apply(const R& a, const R& b,
                                      std::integer_sequence<int, I...>) noexcept {
    return __builtin_shufflevector(a, b, I...);
}

template <Kind K, int Arg = 0, class R>
[[nodiscard]] DUALQUAT_INLINE R two(const R& a, const R& b) noexcept {
    constexpr int n = static_cast<int>(sizeof(R) / sizeof(a[0]));
    return apply(a, b, make<K, n, Arg>(std::make_index_sequence<static_cast<std::size_t>(n)>{}));
}

/// The even elements of the 8N values of eight registers, then the odd ones. (Named
/// registers, not an array: GCC's -O2 keeps arrays of registers in memory.)
template <class R>
DUALQUAT_INLINE void unzip(R& v0, R& v1, R& v2, R& v3, R& v4, R& v5, R& v6, R& v7) noexcept {
    const R w0 = two<even>(v0, v1), w1 = two<even>(v2, v3), w2 = two<even>(v4, v5),
            w3 = two<even>(v6, v7), w4 = two<odd>(v0, v1), w5 = two<odd>(v2, v3),
            w6 = two<odd>(v4, v5), w7 = two<odd>(v6, v7);
    v0 = w0, v1 = w1, v2 = w2, v3 = w3, v4 = w4, v5 = w5, v6 = w6, v7 = w7;
}
/// The first half of the 8N values interleaved with the second half.
template <class R>
DUALQUAT_INLINE void zip(R& v0, R& v1, R& v2, R& v3, R& v4, R& v5, R& v6, R& v7) noexcept {
    const R w0 = two<zip_lo>(v0, v4), w1 = two<zip_hi>(v0, v4), w2 = two<zip_lo>(v1, v5),
            w3 = two<zip_hi>(v1, v5), w4 = two<zip_lo>(v2, v6), w5 = two<zip_hi>(v2, v6),
            w6 = two<zip_lo>(v3, v7), w7 = two<zip_hi>(v3, v7);
    v0 = w0, v1 = w1, v2 = w2, v3 = w3, v4 = w4, v5 = w5, v6 = w6, v7 = w7;
}

}  // namespace shuffle

/// Lanes of two four-lane packs of 16-byte registers (four floats, or two registers of two
/// doubles): lane k of the result is lane I_k of the eight lanes of a then b. The corner
/// coefficients of the splines (trajectory.hpp) spread three factors over lanes this way.
template <int I, class T, std::size_t K>
[[nodiscard]] DUALQUAT_INLINE reg_t<T, 16> pick_register(const Pack<T, 16, K>& a,
                                                         const Pack<T, 16, K>& b) noexcept {
    return (I < 4 ? a : b).p[(I % 4) / 2];
}
template <int I0, int I1, int I2, int I3, class T, std::size_t K>
[[nodiscard]] DUALQUAT_INLINE Pack<T, 16, K> pick(const Pack<T, 16, K>& a,
                                                  const Pack<T, 16, K>& b) noexcept {
    static_assert(Pack<T, 16, K>::size == 4, "four lanes");
    Pack<T, 16, K> out{};
    if constexpr (K == 1) {
        out.p[0] = __builtin_shufflevector(a.p[0], b.p[0], I0, I1, I2, I3);
    } else {  // output register r from lanes I_{2r}, I_{2r+1}, two per register
        out.p[0] = __builtin_shufflevector(pick_register<I0>(a, b), pick_register<I1>(a, b), I0 % 2,
                                           2 + I1 % 2);
        out.p[1] = __builtin_shufflevector(pick_register<I2>(a, b), pick_register<I3>(a, b), I2 % 2,
                                           2 + I3 % 2);
    }
    return out;
}

/// N = W / sizeof(T) elements of 8 components (dual quaternions) stored one after the other at
/// p, into one register per component (lane i = element i), and back. The 8N values have index
/// (lane, component) = 8 lane + component and must get (component, lane) = N component + lane:
/// a rotation of the index bits by 3 to the right, or by log2(N) to the left. A perfect
/// unshuffle (even elements, then odd) rotates them right by one, a perfect shuffle (zip) left
/// by one. Named registers throughout (no arrays: see unzip).
template <class R>
DUALQUAT_INLINE void reg_load_aos8(const unsigned char* p, R& v0, R& v1, R& v2, R& v3, R& v4, R& v5,
                                   R& v6, R& v7) noexcept {
    constexpr std::size_t N = sizeof(R) / sizeof(v0[0]);
    constexpr std::size_t B = sizeof(R);
    v0 = reg_load<R>(p), v1 = reg_load<R>(p + B), v2 = reg_load<R>(p + 2 * B);
    v3 = reg_load<R>(p + 3 * B), v4 = reg_load<R>(p + 4 * B), v5 = reg_load<R>(p + 5 * B);
    v6 = reg_load<R>(p + 6 * B), v7 = reg_load<R>(p + 7 * B);
    if constexpr (N <= 8) {  // rotate left by log2(N) (fewer stages)
        shuffle::zip(v0, v1, v2, v3, v4, v5, v6, v7);
        if constexpr (N >= 4) shuffle::zip(v0, v1, v2, v3, v4, v5, v6, v7);
        if constexpr (N >= 8) shuffle::zip(v0, v1, v2, v3, v4, v5, v6, v7);
    } else {
        shuffle::unzip(v0, v1, v2, v3, v4, v5, v6, v7);
        shuffle::unzip(v0, v1, v2, v3, v4, v5, v6, v7);
        shuffle::unzip(v0, v1, v2, v3, v4, v5, v6, v7);
    }
}
template <class R>
DUALQUAT_INLINE void reg_store_aos8(unsigned char* p, const R& c0, const R& c1, const R& c2,
                                    const R& c3, const R& c4, const R& c5, const R& c6,
                                    const R& c7) noexcept {
    R v0 = c0, v1 = c1, v2 = c2, v3 = c3, v4 = c4, v5 = c5, v6 = c6, v7 = c7;
    constexpr std::size_t N = sizeof(R) / sizeof(v0[0]);
    constexpr std::size_t B = sizeof(R);
    if constexpr (N <= 8) {  // the inverse rotation
        shuffle::unzip(v0, v1, v2, v3, v4, v5, v6, v7);
        if constexpr (N >= 4) shuffle::unzip(v0, v1, v2, v3, v4, v5, v6, v7);
        if constexpr (N >= 8) shuffle::unzip(v0, v1, v2, v3, v4, v5, v6, v7);
    } else {
        shuffle::zip(v0, v1, v2, v3, v4, v5, v6, v7);
        shuffle::zip(v0, v1, v2, v3, v4, v5, v6, v7);
        shuffle::zip(v0, v1, v2, v3, v4, v5, v6, v7);
    }
    reg_store(p, v0), reg_store(p + B, v1), reg_store(p + 2 * B, v2), reg_store(p + 3 * B, v3);
    reg_store(p + 4 * B, v4), reg_store(p + 5 * B, v5), reg_store(p + 6 * B, v6);
    reg_store(p + 7 * B, v7);
}
/// The same for 3 components (points).
template <class R>
DUALQUAT_INLINE void reg_load_aos3(const unsigned char* p, R& x, R& y, R& z) noexcept {
    using shuffle::gather3_ab;
    using shuffle::gather3_c;
    constexpr std::size_t B = sizeof(R);
    const R v0 = reg_load<R>(p), v1 = reg_load<R>(p + B), v2 = reg_load<R>(p + 2 * B);
    x = shuffle::two<gather3_c, 0>(shuffle::two<gather3_ab, 0>(v0, v1), v2);
    y = shuffle::two<gather3_c, 1>(shuffle::two<gather3_ab, 1>(v0, v1), v2);
    z = shuffle::two<gather3_c, 2>(shuffle::two<gather3_ab, 2>(v0, v1), v2);
}
template <class R>
DUALQUAT_INLINE void reg_store_aos3(unsigned char* p, const R& x, const R& y, const R& z) noexcept {
    using shuffle::scatter3_ab;
    using shuffle::scatter3_c;
    constexpr std::size_t B = sizeof(R);
    reg_store(p, shuffle::two<scatter3_c, 0>(shuffle::two<scatter3_ab, 0>(x, y), z));
    reg_store(p + B, shuffle::two<scatter3_c, 1>(shuffle::two<scatter3_ab, 1>(x, y), z));
    reg_store(p + 2 * B, shuffle::two<scatter3_c, 2>(shuffle::two<scatter3_ab, 2>(x, y), z));
}

/// Pack::size elements at p into one pack per component (register k of every component holds
/// elements k L .. k L + L - 1), and back.
template <class T, std::size_t W, std::size_t K>
DUALQUAT_INLINE void load_aos(const T* p, Pack<T, W, K>& c0, Pack<T, W, K>& c1, Pack<T, W, K>& c2,
                              Pack<T, W, K>& c3, Pack<T, W, K>& c4, Pack<T, W, K>& c5,
                              Pack<T, W, K>& c6, Pack<T, W, K>& c7) noexcept {
    constexpr std::size_t L = W / sizeof(T);
    each<K>([&](auto k) DUALQUAT_LAMBDA_INLINE {
        reg_load_aos8(static_cast<const unsigned char*>(static_cast<const void*>(p + k * L * 8)),
                      c0.p[k], c1.p[k], c2.p[k], c3.p[k], c4.p[k], c5.p[k], c6.p[k], c7.p[k]);
    });
}
template <class T, std::size_t W, std::size_t K>
DUALQUAT_INLINE void store_aos(T* p, const Pack<T, W, K>& c0, const Pack<T, W, K>& c1,
                               const Pack<T, W, K>& c2, const Pack<T, W, K>& c3,
                               const Pack<T, W, K>& c4, const Pack<T, W, K>& c5,
                               const Pack<T, W, K>& c6, const Pack<T, W, K>& c7) noexcept {
    constexpr std::size_t L = W / sizeof(T);
    each<K>([&](auto k) DUALQUAT_LAMBDA_INLINE {
        reg_store_aos8(static_cast<unsigned char*>(static_cast<void*>(p + k * L * 8)), c0.p[k],
                       c1.p[k], c2.p[k], c3.p[k], c4.p[k], c5.p[k], c6.p[k], c7.p[k]);
    });
}
template <class T, std::size_t W, std::size_t K>
DUALQUAT_INLINE void load_aos(const T* p, Pack<T, W, K>& x, Pack<T, W, K>& y,
                              Pack<T, W, K>& z) noexcept {
    constexpr std::size_t L = W / sizeof(T);
    each<K>([&](auto k) DUALQUAT_LAMBDA_INLINE {
        reg_load_aos3(static_cast<const unsigned char*>(static_cast<const void*>(p + k * L * 3)),
                      x.p[k], y.p[k], z.p[k]);
    });
}
template <class T, std::size_t W, std::size_t K>
DUALQUAT_INLINE void store_aos(T* p, const Pack<T, W, K>& x, const Pack<T, W, K>& y,
                               const Pack<T, W, K>& z) noexcept {
    constexpr std::size_t L = W / sizeof(T);
    each<K>([&](auto k) DUALQUAT_LAMBDA_INLINE {
        reg_store_aos3(static_cast<unsigned char*>(static_cast<void*>(p + k * L * 3)), x.p[k],
                       y.p[k], z.p[k]);
    });
}

/// The widest register the target has, and the packs of the batch kernels: one register for the
/// short kernels (DLB, normalize, points), `long_parts` interleaved for those with a
/// transcendental chain (ScLERP, SEP, KenLERP; AVX-512 has 32 registers, the others 16).
#if defined(__AVX512F__)
inline constexpr std::size_t register_bytes = 64;
inline constexpr std::size_t long_parts = 2;
#elif defined(__AVX__)
inline constexpr std::size_t register_bytes = 32;
inline constexpr std::size_t long_parts = 4;
#else
inline constexpr std::size_t register_bytes = 16;
inline constexpr std::size_t long_parts = 4;
#endif

#endif  // DUALQUAT_SIMD

// ---- scalar AoS "transposition": the element itself (one lane)

template <class T, std::enable_if_t<std::is_floating_point_v<T>, int> = 0>
DUALQUAT_INLINE void load_aos(const T* p, T& c0, T& c1, T& c2, T& c3, T& c4, T& c5, T& c6,
                              T& c7) noexcept {
    c0 = p[0], c1 = p[1], c2 = p[2], c3 = p[3], c4 = p[4], c5 = p[5], c6 = p[6], c7 = p[7];
}
template <class T, std::enable_if_t<std::is_floating_point_v<T>, int> = 0>
DUALQUAT_INLINE void store_aos(T* p, T c0, T c1, T c2, T c3, T c4, T c5, T c6, T c7) noexcept {
    p[0] = c0, p[1] = c1, p[2] = c2, p[3] = c3, p[4] = c4, p[5] = c5, p[6] = c6, p[7] = c7;
}
template <class T, std::enable_if_t<std::is_floating_point_v<T>, int> = 0>
DUALQUAT_INLINE void load_aos(const T* p, T& x, T& y, T& z) noexcept {
    x = p[0], y = p[1], z = p[2];
}
template <class T, std::enable_if_t<std::is_floating_point_v<T>, int> = 0>
DUALQUAT_INLINE void store_aos(T* p, T x, T y, T z) noexcept {
    p[0] = x, p[1] = y, p[2] = z;
}

template <class V>
using mask_t = typename lane_traits<V>::mask;
template <class V>
using value_t = typename lane_traits<V>::value_type;

/// V with x in every lane.
template <class V>
[[nodiscard]] DUALQUAT_INLINE V splat(value_t<V> x) noexcept {
    if constexpr (std::is_floating_point_v<V>) {
        return x;
    } else {
        return V::broadcast(x);
    }
}

}  // namespace simd

#if DUALQUAT_DISPATCH
/// @cond INTERNAL
// The dispatch targets (config.hpp, DUALQUAT_DISPATCH) of the batch and skinning kernels, both
// without contraction into fused multiply-adds, so that the results are the baseline's bits:
// AVX-512 (turned off explicitly, as AVX-512 implies FMA), and AVX2 (which does not).
#define DUALQUAT_TARGET_AVX512 \
    __attribute__((target("avx512f,avx512dq,avx512vl,avx512bw"), optimize("fp-contract=off")))
#define DUALQUAT_TARGET_AVX2 __attribute__((target("avx2")))
/// @endcond
/// The dispatch target the kernels run now: the widest that this CPU has (its features as
/// libgcc read them at start-up), that limit_dispatch() allows and that is wider than the
/// compile-time target (AVX2 is not, from -mavx on); Dispatch::baseline if none.
[[nodiscard]] inline Dispatch dispatch_target() noexcept {
    const Dispatch cap = ::dualquat::dispatch_limit();
    if (cap >= Dispatch::avx512 && __builtin_cpu_supports("avx512f") &&
        __builtin_cpu_supports("avx512dq") && __builtin_cpu_supports("avx512vl") &&
        __builtin_cpu_supports("avx512bw")) {
        return Dispatch::avx512;
    }
    if (simd::target_bytes < 32 && cap >= Dispatch::avx2 && __builtin_cpu_supports("avx2")) {
        return Dispatch::avx2;
    }
    return Dispatch::baseline;
}
#endif

}  // namespace DUALQUAT_ABI
}  // namespace dualquat::detail

#endif  // DUALQUAT_DETAIL_SIMD_HPP
