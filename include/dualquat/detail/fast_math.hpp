#ifndef DUALQUAT_DETAIL_FAST_MATH_HPP
#define DUALQUAT_DETAIL_FAST_MATH_HPP

/// @file
/// @brief The two transcendental functions of the interpolation kernels — the first-quadrant
/// atan2 and sin/cos — as inline polynomials. Internal.
///
/// Why not <cmath>: in ScLERP the chain product -> atan2 -> sincos -> product is the critical
/// path, and glibc's atan2 alone is ~24 ns of latency (double, measured here), most of it for
/// the quadrant, special-value and huge-argument logic these kernels never need. The versions
/// below are branch-free on their fast path, plain C++ (no intrinsics, no flags needed), and
/// accurate to about one ulp (measured against mpmath in tools/minimax.py and against <cmath> by
/// tests/test_fast_math.cpp over every reduced range).
///
/// Coefficients: Remez minimax of the result's relative error at 60 digits, rounded to the type
/// (tools/minimax.py prints them and the error of the rounded polynomial):
/// - atan on |y| <= tan(pi/16): 7 terms (double, 1.1e-17), 3 terms (float, 2.3e-9);
/// - sin, cos on |r| <= pi/4: 6 and 5 terms (double, 1.1e-17 and 9.3e-17), 3 and 3 (float).

#include <cmath>

namespace dualquat::detail {

// Forced inlining only when optimizing: at -O0 (debug builds, sanitizers) it only multiplies
// compile time and memory (the batch tests under ASan: > 7 minutes and 7.5 GB with it).
#if (defined(__GNUC__) || defined(__clang__)) && defined(__OPTIMIZE__)
#define DUALQUAT_INLINE inline __attribute__((always_inline))
#elif defined(_MSC_VER)
#define DUALQUAT_INLINE __forceinline
#else
#define DUALQUAT_INLINE inline
#endif

#if defined(__GNUC__) || defined(__clang__)
#define DUALQUAT_NOINLINE __attribute__((noinline))
#elif defined(_MSC_VER)
#define DUALQUAT_NOINLINE __declspec(noinline)
#else
#define DUALQUAT_NOINLINE
#endif

// GCC/Clang vector extensions on x86 with SSE2 or more, as the SIMD code uses them
// (__builtin_shufflevector on vector_size types: GCC >= 12, Clang >= 14; <immintrin.h>).
#if defined(__SSE2__) && ((defined(__clang__) && __clang_major__ >= 14) || \
                          (!defined(__clang__) && defined(__GNUC__) && __GNUC__ >= 12))
#define DUALQUAT_HAS_X86_VECTOR_EXTENSIONS 1
#else
#define DUALQUAT_HAS_X86_VECTOR_EXTENSIONS 0
#endif

template <class T>
struct FastMath;

template <>
struct FastMath<double> {
    // Sectors of width pi/8 around theta_k = k pi/8 (k = 0..4); the boundaries tan((2k+1) pi/16).
    static constexpr double tan1 = 0x1.975f5e0553158p-3;  // tan(pi/16)
    static constexpr double tan3 = 0x1.561b82ab7f990p-1;  // tan(3 pi/16)
    static constexpr double tan5 = 0x1.7f218e25a7461p+0;  // tan(5 pi/16)
    static constexpr double tan7 = 0x1.41bfee2424771p+2;  // tan(7 pi/16)
    // The angles of the rounded (cos, sin) pairs below (not k pi/8: the reduction rotates by
    // the rounded pair), in two parts.
    static constexpr double sector_angle[5] = {0.0, 0x1.921fb54442d19p-2, 0x1.921fb54442d18p-1,
                                               0x1.2d97c7f3321d2p+0, 0x1.921fb54442d18p+0};
    static constexpr double sector_angle_lo[5] = {0.0, -0x1.bdc37e8e85d40p-56,
                                                  0x1.1a62633145c07p-55, 0x1.13a685a9ce6aep-55,
                                                  0x1.1a62633145c07p-54};
    static constexpr double sector_cos[5] = {1.0, 0x1.d906bcf328d46p-1, 0x1.6a09e667f3bcdp-1,
                                             0x1.87de2a6aea963p-2, 0.0};
    static constexpr double sector_sin[5] = {0.0, 0x1.87de2a6aea963p-2, 0x1.6a09e667f3bcdp-1,
                                             0x1.d906bcf328d46p-1, 1.0};
    // atan(y) = y + y u P(u), u = y^2 <= tan(pi/16)^2.
    static constexpr double atan_c[7] = {
        -0x1.55555555553e1p-2, 0x1.999999992405cp-3, -0x1.249248bff08e3p-3, 0x1.c71c1ffc5f4dap-4,
        -0x1.744b43e25a5ecp-4, 0x1.38ee1628ddb3dp-4, -0x1.dc900544a5acap-5};
    // x = k pi/2 + r: Cody-Waite with pi/2 in three parts, the first two with 33 bits, so that
    // k * part is exact for |k| < 2^20; used for |x| <= reduction_limit (|k| < 2^17).
    static constexpr double reduction_limit = 1e5;
    static constexpr double two_over_pi = 0x1.45f306dc9c883p-1;
    static constexpr double pio2_1 = 0x1.921fb544p+0;
    static constexpr double pio2_2 = 0x1.0b4611a6p-34;
    static constexpr double pio2_3 = 0x1.3198a2e037073p-69;
    // sin(r) = r + r u S(u), cos(r) = 1 - u/2 + u^2 C(u), u = r^2 <= (pi/4)^2.
    static constexpr double sin_c[6] = {-0x1.5555555555548p-3,  0x1.111111110f7d0p-7,
                                        -0x1.a01a019bfdf04p-13, 0x1.71de3567d4933p-19,
                                        -0x1.ae5e5a9298627p-26, 0x1.5d8fd1fec6edap-33};
    static constexpr double cos_c[5] = {0x1.5555555552ddbp-5, -0x1.6c16c1672111fp-10,
                                        0x1.a019fa5ffbe38p-16, -0x1.27e00b90d35f4p-22,
                                        0x1.1bbe8e16795bfp-29};
};

template <>
struct FastMath<float> {
    static constexpr float tan1 = 0x1.975f5ep-3f;
    static constexpr float tan3 = 0x1.561b82p-1f;
    static constexpr float tan5 = 0x1.7f218ep+0f;
    static constexpr float tan7 = 0x1.41bfeep+2f;
    static constexpr float sector_angle[5] = {0.0f, 0x1.921fb6p-2f, 0x1.921fb6p-1f, 0x1.2d97c8p+0f,
                                              0x1.921fb6p+0f};
    static constexpr float sector_angle_lo[5] = {0.0f, -0x1.91a474p-28f, -0x1.777a5cp-26f,
                                                 -0x1.15173ap-27f, -0x1.777a5cp-25f};
    static constexpr float sector_cos[5] = {1.0f, 0x1.d906bcp-1f, 0x1.6a09e6p-1f, 0x1.87de2ap-2f,
                                            0.0f};
    static constexpr float sector_sin[5] = {0.0f, 0x1.87de2ap-2f, 0x1.6a09e6p-1f, 0x1.d906bcp-1f,
                                            1.0f};
    static constexpr float atan_c[3] = {-0x1.555506p-2f, 0x1.9939d8p-3f, -0x1.14047ep-3f};
    // pi/2 in three parts of 15, 15 and 24 bits: k * part exact for |k| < 2^9.
    static constexpr float reduction_limit = 800.0f;
    static constexpr float two_over_pi = 0x1.45f306p-1f;
    static constexpr float pio2_1 = 0x1.921cp+0f;
    static constexpr float pio2_2 = 0x1.daap-15f;
    static constexpr float pio2_3 = 0x1.10b462p-30f;
    static constexpr float sin_c[3] = {-0x1.555546p-3f, 0x1.11073ap-7f, -0x1.9943e0p-13f};
    static constexpr float cos_c[3] = {0x1.55554ap-5f, -0x1.6c0c34p-10f, 0x1.99eb9cp-16f};
};

/// atan2(s, w) for s >= 0 and w >= 0, in [0, pi/2]. One division: the angle is reduced to its
/// sector of width pi/8 by the rotation (s, w) -> (s cos t - w sin t, w cos t + s sin t),
/// decided by comparisons (no division), so that |y| <= tan(pi/16) and the polynomial is short.
/// Sector 0 (angles below pi/16) computes y = s / w directly: tiny angles keep their relative
/// accuracy. NaN in gives NaN out; s = w = 0 gives NaN (std::atan2 gives 0).
template <class T>
[[nodiscard]] DUALQUAT_INLINE T atan2_first_quadrant(T s, T w) noexcept {
    using F = FastMath<T>;
    const int k = static_cast<int>(s > F::tan1 * w) + static_cast<int>(s > F::tan3 * w) +
                  static_cast<int>(s > F::tan5 * w) + static_cast<int>(s > F::tan7 * w);
    const T c = F::sector_cos[k];
    const T sn = F::sector_sin[k];
    const T y = (s * c - w * sn) / (w * c + s * sn);
    const T u = y * y;
    const auto& a = F::atan_c;
    T p;
    if constexpr (sizeof(a) / sizeof(a[0]) == 7) {
        const T u2 = u * u;
        p = (a[0] + a[1] * u) + u2 * ((a[2] + a[3] * u) + u2 * ((a[4] + a[5] * u) + u2 * a[6]));
    } else {
        p = a[0] + u * (a[1] + u * a[2]);
    }
    return F::sector_angle[k] + (y + (F::sector_angle_lo[k] + y * u * p));
}

template <class T>
struct SinCos {
    T sin, cos;
};

/// sin(x) and cos(x) together. |x| <= reduction_limit (1e5 double, 800 float): Cody-Waite
/// reduction to |r| <= pi/4 and two short polynomials; larger |x| and NaN go to <cmath>.
template <class T>
[[nodiscard]] DUALQUAT_INLINE SinCos<T> sincos(T x) noexcept {
#if defined(__clang__)
#pragma clang fp reassociate(off)  // -ffast-math: the three-part reduction must stay as written
#endif
    using F = FastMath<T>;
    if (!(std::fabs(x) <= F::reduction_limit)) {
        return {std::sin(x), std::cos(x)};
    }
    const T scaled = x * F::two_over_pi;
    const int k = static_cast<int>(scaled + std::copysign(T(0.5), scaled));  // nearest
    const T kf = static_cast<T>(k);
#if defined(__FAST_MATH__) && defined(__GNUC__) && !defined(__clang__)
    // GCC has no such pragma: under -ffast-math it folds the three parts of pi/2 into one (error
    // eps |x| / 2, 5e4 ulps at |x| = 1e5). An empty asm makes each partial result opaque.
    T r = x - kf * F::pio2_1;
    __asm__("" : "+g"(r));
    r = r - kf * F::pio2_2;
    __asm__("" : "+g"(r));
    r = r - kf * F::pio2_3;
#else
    const T r = ((x - kf * F::pio2_1) - kf * F::pio2_2) - kf * F::pio2_3;
#endif
    const T u = r * r;
    const auto& sc = F::sin_c;
    const auto& cc = F::cos_c;
    T ps;
    T pc;
    if constexpr (sizeof(sc) / sizeof(sc[0]) == 6) {
        const T u2 = u * u;
        ps = (sc[0] + sc[1] * u) + u2 * ((sc[2] + sc[3] * u) + u2 * (sc[4] + sc[5] * u));
        pc = (cc[0] + cc[1] * u) + u2 * ((cc[2] + cc[3] * u) + u2 * cc[4]);
    } else {
        ps = sc[0] + u * (sc[1] + u * sc[2]);
        pc = cc[0] + u * (cc[1] + u * cc[2]);
    }
    const T sin_r = r + r * u * ps;
    const T cos_r = (T(1) - T(0.5) * u) + u * u * pc;
    // Quadrant q = k mod 4: (sin, cos) = (s, c), (c, -s), (-s, -c), (-c, s). Selected by
    // index, not by branches: q is random in an interpolation loop.
    const unsigned q = static_cast<unsigned>(k) & 3u;
    const T both[2] = {sin_r, cos_r};
    const T sign[2] = {T(1), T(-1)};
    return {sign[(q >> 1) & 1u] * both[q & 1u], sign[((q + 1u) >> 1) & 1u] * both[(q & 1u) ^ 1u]};
}

}  // namespace dualquat::detail

#endif  // DUALQUAT_DETAIL_FAST_MATH_HPP
