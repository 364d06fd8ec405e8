#ifndef DUALQUAT_CONFIG_HPP
#define DUALQUAT_CONFIG_HPP

/// @file
/// @brief Precondition checks, tolerances, the scalar-parameter type, and the configuration every
/// header shares: which SIMD registers the build uses and the ABI namespace named after it.

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <type_traits>

#include <dualquat/version.hpp>

/// @def DUALQUAT_ASSERT(cond, msg)
/// @brief The one precondition check of the library.
///
/// Define it yourself before the first include to route violations into your engine's
/// assertion handler. Otherwise:
/// - `DUALQUAT_ASSERT_THROWS` defined: a violation throws `std::logic_error(msg)`;
/// - `NDEBUG` or `DUALQUAT_DISABLE_ASSERTS` defined (and not `DUALQUAT_ENABLE_ASSERTS`):
///   the check compiles to nothing; the condition is not evaluated;
/// - else it prints the condition, the message and the location to stderr and aborts.
///
/// Translation units may choose differently: the choice is part of the ABI namespace (below),
/// so each keeps its own copies of the functions.
#ifndef DUALQUAT_ASSERT
#if defined(DUALQUAT_ASSERT_THROWS)
#include <stdexcept>
#define DUALQUAT_ASSERT(cond, msg) ((cond) ? static_cast<void>(0) : throw std::logic_error(msg))
/// The assertion mode, a token of the ABI namespace's name (internal).
#define DUALQUAT_ABI_ASSERT throw
#elif (defined(NDEBUG) || defined(DUALQUAT_DISABLE_ASSERTS)) && !defined(DUALQUAT_ENABLE_ASSERTS)
// Neither operand is evaluated; naming both keeps variables used only in checks "used".
#define DUALQUAT_ASSERT(cond, msg) static_cast<void>(sizeof((cond) ? 1 : 0) + sizeof(msg))
/// The assertion mode, a token of the ABI namespace's name (internal).
#define DUALQUAT_ABI_ASSERT off
#else
#define DUALQUAT_ASSERT(cond, msg) \
    ((cond) ? static_cast<void>(0) \
            : ::dualquat::detail::assertion_failed(#cond, msg, __FILE__, __LINE__))
/// The assertion mode, a token of the ABI namespace's name (internal).
#define DUALQUAT_ABI_ASSERT abort
#endif
#else
/// The assertion mode, a token of the ABI namespace's name (internal).
#define DUALQUAT_ABI_ASSERT user
#endif

/// @def DUALQUAT_SIMD
/// @brief 1 where the library uses vector registers, else 0 (not to be defined by users).
///
/// DUALQUAT_NO_SIMD is the one opt-out of the library's SIMD code: define it (before the first
/// include) and every function, scalar and batch, runs plain C++ on plain members. Without it,
/// GCC >= 12 and Clang >= 14 on x86 use vector registers (SSE2 at plain -O2, AVX / AVX2 / AVX-512
/// when your -m flags enable them); other compilers and targets get the plain code anyway.
#if !defined(DUALQUAT_NO_SIMD) && defined(__SSE2__) &&                \
    ((defined(__clang__) && __clang_major__ >= 14) ||                 \
     (!defined(__clang__) && defined(__GNUC__) && __GNUC__ >= 12)) && \
    !defined(__CUDACC__)
#define DUALQUAT_SIMD 1
#else
#define DUALQUAT_SIMD 0
#endif

/// @def DUALQUAT_DISPATCH
/// @brief 1 where the batch kernels choose their registers at run time (not to be defined by
/// users): a build for an older instruction set (the SSE2 of plain -O2) runs `batch::sclerp`,
/// `seplerp`, `kenlerp` and `dlb` (on component arrays, and on float pose arrays up to 2^18
/// elements) with AVX-512 registers on a CPU that has them, the screw interpolators with AVX2's
/// registers on a CPU with AVX2 but not AVX-512, and the blocks of `batch::skin_dq` and
/// `skin_dq_scaled` with 32-byte registers on either (builds below -mavx): the same formulas
/// compiled again inside functions with a target attribute, without contraction into fused
/// multiply-adds, so that the results are the baseline's bits. `limit_dispatch()`
/// (dispatch.hpp) caps the choice. GCC >= 12 on x86-64, optimizing builds (`__OPTIMIZE__`:
/// only then are the kernels inlined into that function), without -ffast-math, below
/// -mavx512f. Define
/// DUALQUAT_NO_DISPATCH (before the first include) to keep the compile-time instruction set
/// only. Clang builds do not dispatch (it has no per-function way to turn contraction off).
///
/// With it, including the library turns GCC's -Wpsabi off for the rest of the translation unit:
/// the kernels' helpers return the dispatch target's wide registers by value, always inlined
/// (none is passed in a call), and GCC warns about their calling convention at the end of the
/// translation unit, where only a pragma still in effect silences it.
#if DUALQUAT_SIMD && !defined(DUALQUAT_NO_DISPATCH) && !defined(__clang__) &&  \
    defined(__x86_64__) && defined(__OPTIMIZE__) && !defined(__FAST_MATH__) && \
    !defined(__AVX512F__)
#define DUALQUAT_DISPATCH 1
#pragma GCC diagnostic ignored "-Wpsabi"
#else
#define DUALQUAT_DISPATCH 0
#endif

/// @cond INTERNAL
// The instruction set the code is compiled for, as one token.
#if defined(__AVX512F__)
#define DUALQUAT_ABI_ISA avx512
#elif defined(__AVX2__) && defined(__FMA__)
#define DUALQUAT_ABI_ISA avx2fma
#elif defined(__AVX2__)
#define DUALQUAT_ABI_ISA avx2
#elif defined(__AVX__)
#define DUALQUAT_ABI_ISA avx
#elif defined(__FMA__)
#define DUALQUAT_ABI_ISA fma
#elif defined(__SSE4_1__)
#define DUALQUAT_ABI_ISA sse41
#elif defined(__SSE2__)
#define DUALQUAT_ABI_ISA sse2
#else
#define DUALQUAT_ABI_ISA generic
#endif
#if DUALQUAT_DISPATCH
#define DUALQUAT_ABI_REGS dispatch
#elif DUALQUAT_SIMD
#define DUALQUAT_ABI_REGS simd
#else
#define DUALQUAT_ABI_REGS plain
#endif
#if defined(__FAST_MATH__)
#define DUALQUAT_ABI_MATH fastmath
#else
#define DUALQUAT_ABI_MATH ieee
#endif

#define DUALQUAT_CAT5_(a, b, c, d, e) a##_##b##_##c##_##d##_##e
#define DUALQUAT_CAT5(a, b, c, d, e) DUALQUAT_CAT5_(a, b, c, d, e)
/// @endcond
/// @def DUALQUAT_ABI
/// @brief The inline namespace of every function of the library, named from the configuration
/// (e.g. `dualquat::abi_simd_avx2fma_abort_ieee::sclerp<float>`): the registers (`dispatch`
/// where DUALQUAT_DISPATCH is 1), the
/// instruction set, the assertion mode and -ffast-math. Translation units built with different
/// flags or macros (a module with -mavx2, one with DUALQUAT_NO_SIMD) keep their own copies
/// instead of the linker merging them into one, which could run AVX2 code from a file compiled
/// for SSE2, or one calling convention's helper from the other's caller. The types
/// (`DualQuaternion<T>` and the rest) are outside it and keep one name in every configuration,
/// so your own functions taking them link across such files; their few member functions are
/// always inlined. The classes whose members compute (trajectory.hpp's Track, CubicBSpline and
/// InterpolatingSpline, and TrackOptions, whose default values make a constructor) are inside it: each configuration has its own, and passing one between
/// files built with different flags fails to link instead of running the other's code.
#define DUALQUAT_ABI \
    DUALQUAT_CAT5(abi, DUALQUAT_ABI_REGS, DUALQUAT_ABI_ISA, DUALQUAT_ABI_ASSERT, DUALQUAT_ABI_MATH)

/// @cond INTERNAL

// Forced inlining of the kernels' building blocks, only when optimizing: at -O0 (debug
// builds, sanitizers) it only multiplies compile time and memory.
#if (defined(__GNUC__) || defined(__clang__)) && defined(__OPTIMIZE__)
#define DUALQUAT_INLINE inline __attribute__((always_inline))
#elif defined(_MSC_VER)
#define DUALQUAT_INLINE __forceinline
#else
#define DUALQUAT_INLINE inline
#endif
// Always inlined, also at -O0: the member functions of the types (outside the ABI namespace), so
// that no out-of-line copy compiled for one instruction set is shared with files compiled for
// another.
#if defined(__GNUC__) || defined(__clang__)
#define DUALQUAT_MEMBER inline __attribute__((always_inline))
#elif defined(_MSC_VER)
#define DUALQUAT_MEMBER __forceinline
#else
#define DUALQUAT_MEMBER inline
#endif
// The same for a lambda's call operator: `[&](auto i) DUALQUAT_LAMBDA_INLINE { ... }`.
#if (defined(__GNUC__) || defined(__clang__)) && defined(__OPTIMIZE__)
#define DUALQUAT_LAMBDA_INLINE __attribute__((always_inline))
#else
#define DUALQUAT_LAMBDA_INLINE
#endif
#if defined(__GNUC__) || defined(__clang__)
#define DUALQUAT_NOINLINE __attribute__((noinline))
#elif defined(_MSC_VER)
#define DUALQUAT_NOINLINE __declspec(noinline)
#else
#define DUALQUAT_NOINLINE
#endif

/// @endcond

namespace dualquat {

namespace detail {
inline namespace DUALQUAT_ABI {

/// The <cmath> functions and <limits> constants the library uses, per configuration. The
/// standard library's inline functions (std::fabs(float), std::isfinite, numeric_limits<T>::max()
/// and the like) are one copy per program: in a program whose files are built with different -m
/// flags, an unoptimized build (where they are calls) may run the -mavx2 file's copy from a file
/// built for SSE2. These call the compilers' builtins (inline instructions or the C library's
/// own functions) from inside the ABI namespace.
/// @cond INTERNAL
namespace math {

#if defined(__GNUC__) || defined(__clang__)
#define DUALQUAT_MATH_1(name)                                            \
    template <class T>                                                   \
    [[nodiscard]] DUALQUAT_MEMBER T name(T x) noexcept {                 \
        if constexpr (std::is_same_v<T, float>) {                        \
            return __builtin_##name##f(x);                               \
        } else {                                                         \
            static_assert(std::is_same_v<T, double>, "float or double"); \
            return __builtin_##name(x);                                  \
        }                                                                \
    }
#define DUALQUAT_MATH_2(name)                                            \
    template <class T>                                                   \
    [[nodiscard]] DUALQUAT_MEMBER T name(T x, T y) noexcept {            \
        if constexpr (std::is_same_v<T, float>) {                        \
            return __builtin_##name##f(x, y);                            \
        } else {                                                         \
            static_assert(std::is_same_v<T, double>, "float or double"); \
            return __builtin_##name(x, y);                               \
        }                                                                \
    }
template <class T>
[[nodiscard]] DUALQUAT_MEMBER bool isfinite(T x) noexcept {
    return __builtin_isfinite(x);
}
template <class T>
[[nodiscard]] DUALQUAT_MEMBER bool isnan(T x) noexcept {
    return __builtin_isnan(x);
}
template <class T>
[[nodiscard]] DUALQUAT_MEMBER T ldexp(T x, int e) noexcept {
    if constexpr (std::is_same_v<T, float>) {
        return __builtin_ldexpf(x, e);
    } else {
        return __builtin_ldexp(x, e);
    }
}
template <class T>
[[nodiscard]] DUALQUAT_MEMBER int ilogb(T x) noexcept {
    if constexpr (std::is_same_v<T, float>) {
        return __builtin_ilogbf(x);
    } else {
        return __builtin_ilogb(x);
    }
}
#else
#define DUALQUAT_MATH_1(name)                            \
    template <class T>                                   \
    [[nodiscard]] DUALQUAT_MEMBER T name(T x) noexcept { \
        return std::name(x);                             \
    }
#define DUALQUAT_MATH_2(name)                                 \
    template <class T>                                        \
    [[nodiscard]] DUALQUAT_MEMBER T name(T x, T y) noexcept { \
        return std::name(x, y);                               \
    }
template <class T>
[[nodiscard]] DUALQUAT_MEMBER bool isfinite(T x) noexcept {
    return std::isfinite(x);
}
template <class T>
[[nodiscard]] DUALQUAT_MEMBER bool isnan(T x) noexcept {
    return std::isnan(x);
}
template <class T>
[[nodiscard]] DUALQUAT_MEMBER T ldexp(T x, int e) noexcept {
    return std::ldexp(x, e);
}
template <class T>
[[nodiscard]] DUALQUAT_MEMBER int ilogb(T x) noexcept {
    return std::ilogb(x);
}
#endif
DUALQUAT_MATH_1(fabs)
DUALQUAT_MATH_1(sqrt)
DUALQUAT_MATH_1(sin)
DUALQUAT_MATH_1(cos)
DUALQUAT_MATH_1(atan)
DUALQUAT_MATH_1(exp)
DUALQUAT_MATH_1(cbrt)
DUALQUAT_MATH_1(round)
DUALQUAT_MATH_2(fmax)
DUALQUAT_MATH_2(fmod)
DUALQUAT_MATH_2(atan2)
#undef DUALQUAT_MATH_1
#undef DUALQUAT_MATH_2

/// std::numeric_limits<T>'s values as constants (no function call in unoptimized builds).
template <class T>
inline constexpr T max_value = std::numeric_limits<T>::max();
template <class T>
inline constexpr T min_normal = std::numeric_limits<T>::min();
template <class T>
inline constexpr T epsilon = std::numeric_limits<T>::epsilon();
template <class T>
inline constexpr T quiet_nan = std::numeric_limits<T>::quiet_NaN();
template <class T>
inline constexpr T infinity = std::numeric_limits<T>::infinity();
template <class T>
inline constexpr T denorm_min = std::numeric_limits<T>::denorm_min();

}  // namespace math
/// @endcond

[[noreturn]] inline void assertion_failed(const char* cond, const char* msg, const char* file,
                                          int line) noexcept {
    std::fprintf(stderr, "dualquat: precondition failed: %s (%s) at %s:%d\n", msg, cond, file,
                 line);
    std::abort();
}

}  // namespace DUALQUAT_ABI

/// `std::type_identity_t` (C++20): keeps a parameter out of template argument deduction.
template <class T>
struct type_identity {
    using type = T;
};
template <class T>
using type_identity_t = typename type_identity<T>::type;

/// a == b exactly (NaN unequal to everything), without -Wfloat-equal in users' builds: the
/// library's exact comparisons are deliberate.
template <class T>
[[nodiscard]] DUALQUAT_MEMBER constexpr bool equal(T a, T b) noexcept {
    return a <= b && a >= b;
}
/// x == 0 (either sign), as equal().
template <class T>
[[nodiscard]] DUALQUAT_MEMBER constexpr bool is_zero(T x) noexcept {
    return x <= T(0) && x >= T(0);
}

/// The argument behind scalar_t<T>: any arithmetic value but bool, converted to T explicitly.
template <class T, bool = std::is_arithmetic_v<T>>
struct ScalarArg {
    T value;
    template <class S, std::enable_if_t<(std::is_arithmetic_v<S> && !std::is_same_v<S, bool>) ||
                                            std::is_same_v<S, T>,
                                        int> = 0>
    DUALQUAT_MEMBER constexpr ScalarArg(const S& s) noexcept  // NOLINT(google-explicit-constructor)
        : value(static_cast<T>(s)) {}
    // NOLINTNEXTLINE(google-explicit-constructor): the point
    DUALQUAT_MEMBER constexpr operator T() const noexcept { return value; }
};
/// Inside the library T may be a SIMD pack: the argument is that pack, referred to, not copied
/// (a pack of several registers held in memory would be copied by a call to memcpy). It lives
/// until the end of the call's full expression, as the parameter does.
template <class T>
struct ScalarArg<T, false> {
    const T& value;
    // NOLINTNEXTLINE(google-explicit-constructor): the point
    DUALQUAT_MEMBER constexpr ScalarArg(const T& s) noexcept : value(s) {}
    // NOLINTNEXTLINE(google-explicit-constructor): the point
    DUALQUAT_MEMBER constexpr operator const T&() const noexcept { return value; }
};

}  // namespace detail

/// @brief The type of every scalar parameter passed by value (`t`, `beta`, an exponent, a weight,
/// a tolerance, an angle): any arithmetic value (not bool), converted to the poses' precision T.
///
/// So `sclerp(a, b, 0.3)` compiles warning-free for float poses (also under -Wconversion), and T
/// is always deduced from the poses, never from a literal. Arrays of scalars (`const T* t`) take
/// exactly T.
template <class T>
using scalar_t = typename detail::type_identity<detail::ScalarArg<T>>::type;

/// pi in the precision T (C++20 has std::numbers::pi_v).
template <class T>
inline constexpr T pi = T(3.141592653589793238462643383279502884L);

/// @brief Comparison tolerances, one place per precision.
///
/// These are for *decisions about input* (is this unit?), never for switching formulas: the
/// formulas switch at the series thresholds of detail/series.hpp, chosen so that both sides agree
/// to rounding.
template <class T>
struct Tolerance {
    static_assert(std::is_same_v<T, float> || std::is_same_v<T, double>,
                  "dualquat is written and tested for float and double");

    /// Largest unit defect (| |r|^2 - 1 | and |r.d| / max(1, |d|)) that the preconditions of
    /// pow, log, sclerp... accept. sqrt(machine epsilon): half the digits. Data that drifted
    /// further has to go through normalize() first; data closer is handled, and the outputs'
    /// error grows by about the defect (first order).
    [[nodiscard]] DUALQUAT_MEMBER static constexpr T unit() noexcept {
        if constexpr (std::is_same_v<T, float>) {
            return T(3.5e-4);
        } else {
            return T(1.5e-8);
        }
    }
};

}  // namespace dualquat

#endif  // DUALQUAT_CONFIG_HPP
