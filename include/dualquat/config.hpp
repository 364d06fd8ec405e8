#ifndef DUALQUAT_CONFIG_HPP
#define DUALQUAT_CONFIG_HPP

/// @file
/// @brief Precondition checks, tolerances and the small type utilities every header shares.

#include <cstdio>
#include <cstdlib>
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
/// Every translation unit of a program must see the same definition (the functions that use
/// it are inline).
#ifndef DUALQUAT_ASSERT
#if defined(DUALQUAT_ASSERT_THROWS)
#include <stdexcept>
#define DUALQUAT_ASSERT(cond, msg) ((cond) ? static_cast<void>(0) : throw std::logic_error(msg))
#elif (defined(NDEBUG) || defined(DUALQUAT_DISABLE_ASSERTS)) && !defined(DUALQUAT_ENABLE_ASSERTS)
// Neither operand is evaluated; naming both keeps variables used only in checks "used".
#define DUALQUAT_ASSERT(cond, msg) static_cast<void>(sizeof((cond) ? 1 : 0) + sizeof(msg))
#else
#define DUALQUAT_ASSERT(cond, msg) \
    ((cond) ? static_cast<void>(0) \
            : ::dualquat::detail::assertion_failed(#cond, msg, __FILE__, __LINE__))
#endif
#endif

namespace dualquat {

namespace detail {

[[noreturn]] inline void assertion_failed(const char* cond, const char* msg, const char* file,
                                          int line) noexcept {
    std::fprintf(stderr, "dualquat: precondition failed: %s (%s) at %s:%d\n", msg, cond, file,
                 line);
    std::abort();
}

/// `std::type_identity_t` (C++20): keeps a scalar parameter out of template argument
/// deduction, so that `sclerp(a, b, 0.5)` compiles for `DualQuaternion<float>`.
template <class T>
struct type_identity {
    using type = T;
};
template <class T>
using type_identity_t = typename type_identity<T>::type;

/// The argument behind scalar_t<T>: any arithmetic value but bool, converted to T explicitly.
template <class T>
struct ScalarArg {
    T value;
    template <class S,
              std::enable_if_t<std::is_arithmetic_v<S> && !std::is_same_v<S, bool>, int> = 0>
    constexpr ScalarArg(S s) noexcept  // NOLINT(google-explicit-constructor): the point
        : value(static_cast<T>(s)) {}
    constexpr operator T() const noexcept { return value; }  // NOLINT(google-explicit-constructor)
};

}  // namespace detail

/// @brief The type of every scalar parameter passed by value (`t`, `beta`, an exponent, a weight,
/// a tolerance): any arithmetic value (not bool), converted to the poses' precision T.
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
    [[nodiscard]] static constexpr T unit() noexcept {
        if constexpr (std::is_same_v<T, float>) {
            return T(3.5e-4);
        } else {
            return T(1.5e-8);
        }
    }
};

}  // namespace dualquat

#endif  // DUALQUAT_CONFIG_HPP
