#ifndef DUALQUAT_DISPATCH_HPP
#define DUALQUAT_DISPATCH_HPP

/// @file
/// @brief `limit_dispatch()`: a cap on the registers that the batch and skinning kernels choose
/// at run time (DUALQUAT_DISPATCH, config.hpp). Included by batch.hpp and skinning.hpp.

#include <dualquat/config.hpp>

namespace dualquat {

/// @brief The widest registers the runtime dispatch may choose: the compile-time instruction
/// set's only, AVX2's 32-byte registers, or AVX-512's (the default: what the CPU has).
enum class Dispatch : int { baseline = 0, avx2 = 1, avx512 = 2 };

namespace detail {
/// The cap: one object in the whole program (an inline function's static), whatever flags each
/// translation unit has (outside the ABI namespace on purpose: a cap set in one file holds for
/// the kernels of every file). Constant-initialized: no guard on its first use.
[[nodiscard]] inline int& dispatch_cap() noexcept {
    static int cap = static_cast<int>(Dispatch::avx512);
    return cap;
}
}  // namespace detail

inline namespace DUALQUAT_ABI {

/// @brief Caps the runtime dispatch from now on; returns the previous cap. E.g. Dispatch::avx2
/// on a CPU whose clock drops while AVX-512 runs, Dispatch::baseline for the compile-time
/// instruction set only, or a test of the AVX2 loops on an AVX-512 CPU. The results stay the
/// same bits: every dispatched loop computes the baseline's. A relaxed atomic store: a kernel
/// call already running finishes on its registers. No effect where nothing dispatches (Clang,
/// -O0, -mavx512f, -ffast-math, DUALQUAT_NO_DISPATCH).
inline Dispatch limit_dispatch(Dispatch max) noexcept {
#if defined(__GNUC__)
    return static_cast<Dispatch>(
        __atomic_exchange_n(&detail::dispatch_cap(), static_cast<int>(max), __ATOMIC_RELAXED));
#else
    const int previous = detail::dispatch_cap();
    detail::dispatch_cap() = static_cast<int>(max);
    return static_cast<Dispatch>(previous);
#endif
}

/// @brief The cap that limit_dispatch() set last (Dispatch::avx512 if it was never called).
[[nodiscard]] inline Dispatch dispatch_limit() noexcept {
#if defined(__GNUC__)
    return static_cast<Dispatch>(__atomic_load_n(&detail::dispatch_cap(), __ATOMIC_RELAXED));
#else
    return static_cast<Dispatch>(detail::dispatch_cap());
#endif
}

}  // namespace DUALQUAT_ABI
}  // namespace dualquat

#endif  // DUALQUAT_DISPATCH_HPP
