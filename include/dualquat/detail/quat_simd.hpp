#ifndef DUALQUAT_DETAIL_QUAT_SIMD_HPP
#define DUALQUAT_DETAIL_QUAT_SIMD_HPP

/// @file
/// @brief One quaternion in SIMD registers, for the scalar interpolation kernels. Internal.
///
/// GCC 12 at -O2 keeps the quaternion arithmetic of the interpolators scalar (one instruction
/// and a register copy per multiplication: its -O2 vectorizer cost model rejects the shuffles),
/// and that arithmetic, not atan2 or sincos, is most of their instructions. Here a float
/// quaternion is one 4-lane register and a double one two 2-lane registers (lo = (w, x),
/// hi = (y, z)), on x86 with SSE2 or more under GCC >= 12 or Clang >= 14 (vector extensions);
/// the dot product ends with every lane holding it, so it multiplies quaternions without a
/// broadcast. Elsewhere, or with DUALQUAT_NO_SIMD defined (the same in every translation unit),
/// the same functions on plain members. Both forms compute the same formulas; only the order of
/// the additions inside a dot product differs (the tests run both).

#include <cmath>
#include <cstddef>
#include <cstring>

#include <dualquat/detail/fast_math.hpp>
#include <dualquat/quaternion.hpp>
#include <dualquat/vector3.hpp>

#if !defined(DUALQUAT_NO_SIMD) && DUALQUAT_HAS_X86_VECTOR_EXTENSIONS
#define DUALQUAT_QUAT_SIMD 1
#include <immintrin.h>
#else
#define DUALQUAT_QUAT_SIMD 0
#endif

namespace dualquat::detail::qs {

#if DUALQUAT_QUAT_SIMD

/// A 16-byte register of T.
template <class T>
struct Reg {
    using V __attribute__((vector_size(16))) = T;
};
template <class T>
using V = typename Reg<T>::V;
template <class T>
constexpr int lanes = static_cast<int>(16 / sizeof(T));  // 4 (float) or 2 (double)
template <class T>
constexpr std::size_t regs = static_cast<std::size_t>(4 / lanes<T>);  // per quaternion: 1 or 2

/// A scalar in every lane.
template <class T>
struct Scalar {
    V<T> v;
};
/// (w, x, y, z) in regs<T> registers.
template <class T>
struct Quat {
    V<T> p[regs<T>];
};

template <class T>
[[nodiscard]] DUALQUAT_INLINE Scalar<T> splat(T x) noexcept {
    if constexpr (lanes<T> == 4) {
        return {V<T>{x, x, x, x}};
    } else {
        return {V<T>{x, x}};
    }
}
template <class T>
[[nodiscard]] DUALQUAT_INLINE T value(Scalar<T> s) noexcept {
    return s.v[0];
}
template <class T>
[[nodiscard]] DUALQUAT_INLINE Quat<T> load(const Quaternion<T>& q) noexcept {
    // Register by register: one memcpy of both made GCC copy the pose through the stack.
    const auto* bytes = static_cast<const unsigned char*>(static_cast<const void*>(&q));
    Quat<T> r{};
    for (std::size_t i = 0; i < regs<T>; ++i) std::memcpy(&r.p[i], bytes + 16 * i, 16);
    return r;
}
template <class T>
[[nodiscard]] DUALQUAT_INLINE Quaternion<T> store(const Quat<T>& q) noexcept {
    Quaternion<T> r{};
    auto* bytes = static_cast<unsigned char*>(static_cast<void*>(&r));
    for (std::size_t i = 0; i < regs<T>; ++i) std::memcpy(bytes + 16 * i, &q.p[i], 16);
    return r;
}
template <class T>
[[nodiscard]] DUALQUAT_INLINE Quat<T> operator+(Quat<T> a, const Quat<T>& b) noexcept {
    for (std::size_t i = 0; i < regs<T>; ++i) a.p[i] += b.p[i];
    return a;
}
template <class T>
[[nodiscard]] DUALQUAT_INLINE Quat<T> operator-(Quat<T> a, const Quat<T>& b) noexcept {
    for (std::size_t i = 0; i < regs<T>; ++i) a.p[i] -= b.p[i];
    return a;
}
template <class T>
[[nodiscard]] DUALQUAT_INLINE Quat<T> operator*(Scalar<T> s, Quat<T> a) noexcept {
    for (std::size_t i = 0; i < regs<T>; ++i) a.p[i] *= s.v;
    return a;
}
/// Lane j of the result is lane I_j of q (a compile-time permutation of w, x, y, z).
template <int I0, int I1, int I2, int I3, class T>
[[nodiscard]] DUALQUAT_INLINE Quat<T> permute(const Quat<T>& q) noexcept {
    if constexpr (lanes<T> == 4) {
        return {{__builtin_shufflevector(q.p[0], q.p[0], I0, I1, I2, I3)}};
    } else {
        // Element e is lane e % 2 of register e / 2; lanes 2, 3 of a shuffle are the second's.
        return {{__builtin_shufflevector(q.p[I0 / 2], q.p[I1 / 2], I0 % 2, 2 + I1 % 2),
                 __builtin_shufflevector(q.p[I2 / 2], q.p[I3 / 2], I2 % 2, 2 + I3 % 2)}};
    }
}
/// The element I of q in every lane.
template <int I, class T>
[[nodiscard]] DUALQUAT_INLINE Scalar<T> lane(const Quat<T>& q) noexcept {
    if constexpr (lanes<T> == 4) {
        return {__builtin_shufflevector(q.p[0], q.p[0], I, I, I, I)};
    } else {
        return {__builtin_shufflevector(q.p[I / 2], q.p[I / 2], I % 2, I % 2)};
    }
}
/// q with the signs of the lanes j where bit j of M is set flipped (bit 0: w).
template <int M, class T>
[[nodiscard]] DUALQUAT_INLINE Quat<T> flip(Quat<T> q) noexcept {
    constexpr T s[4] = {M & 1 ? T(-1) : T(1), M & 2 ? T(-1) : T(1), M & 4 ? T(-1) : T(1),
                        M & 8 ? T(-1) : T(1)};
    if constexpr (lanes<T> == 4) {
        q.p[0] *= V<T>{s[0], s[1], s[2], s[3]};
    } else {
        q.p[0] *= V<T>{s[0], s[1]};
        q.p[1] *= V<T>{s[2], s[3]};
    }
    return q;
}
/// The lane-wise product.
template <class T>
[[nodiscard]] DUALQUAT_INLINE Quat<T> mul(Quat<T> a, const Quat<T>& b) noexcept {
    for (std::size_t i = 0; i < regs<T>; ++i) a.p[i] *= b.p[i];
    return a;
}
/// (m_w + m_y) + (m_x + m_z) in every lane.
template <class T>
[[nodiscard]] DUALQUAT_INLINE Scalar<T> hsum(const Quat<T>& m) noexcept {
    if constexpr (lanes<T> == 4) {
        const V<T> h = m.p[0] + __builtin_shufflevector(m.p[0], m.p[0], 2, 3, 0, 1);
        return {h + __builtin_shufflevector(h, h, 1, 0, 3, 2)};
    } else {
        const V<T> h = m.p[0] + m.p[1];
        return {h + __builtin_shufflevector(h, h, 1, 0)};
    }
}
/// sqrt in every lane, without std::sqrt's errno branch (the argument is never negative here).
template <class T>
[[nodiscard]] DUALQUAT_INLINE Scalar<T> sqrt(Scalar<T> s) noexcept {
    if constexpr (lanes<T> == 4) {
        return {__builtin_bit_cast(V<T>, _mm_sqrt_ps(__builtin_bit_cast(__m128, s.v)))};
    } else {
        return {__builtin_bit_cast(V<T>, _mm_sqrt_pd(__builtin_bit_cast(__m128d, s.v)))};
    }
}

#else  // plain members

template <class T>
struct Scalar {
    T v;
};
template <class T>
struct Quat {
    Quaternion<T> q;
};

template <class T>
[[nodiscard]] DUALQUAT_INLINE Scalar<T> splat(T x) noexcept {
    return {x};
}
template <class T>
[[nodiscard]] DUALQUAT_INLINE T value(Scalar<T> s) noexcept {
    return s.v;
}
template <class T>
[[nodiscard]] DUALQUAT_INLINE Quat<T> load(const Quaternion<T>& q) noexcept {
    return {q};
}
template <class T>
[[nodiscard]] DUALQUAT_INLINE Quaternion<T> store(const Quat<T>& q) noexcept {
    return q.q;
}
template <class T>
[[nodiscard]] DUALQUAT_INLINE Quat<T> operator+(const Quat<T>& a, const Quat<T>& b) noexcept {
    return {a.q + b.q};
}
template <class T>
[[nodiscard]] DUALQUAT_INLINE Quat<T> operator-(const Quat<T>& a, const Quat<T>& b) noexcept {
    return {a.q - b.q};
}
template <class T>
[[nodiscard]] DUALQUAT_INLINE Quat<T> operator*(Scalar<T> s, const Quat<T>& a) noexcept {
    return {s.v * a.q};
}
template <int I, class T>
[[nodiscard]] DUALQUAT_INLINE T element(const Quaternion<T>& q) noexcept {
    return I == 0 ? q.w : I == 1 ? q.x : I == 2 ? q.y : q.z;
}
template <int I0, int I1, int I2, int I3, class T>
[[nodiscard]] DUALQUAT_INLINE Quat<T> permute(const Quat<T>& a) noexcept {
    return {{element<I0>(a.q), element<I1>(a.q), element<I2>(a.q), element<I3>(a.q)}};
}
template <int I, class T>
[[nodiscard]] DUALQUAT_INLINE Scalar<T> lane(const Quat<T>& a) noexcept {
    return {element<I>(a.q)};
}
template <int M, class T>
[[nodiscard]] DUALQUAT_INLINE Quat<T> flip(const Quat<T>& a) noexcept {
    return {{M & 1 ? -a.q.w : a.q.w, M & 2 ? -a.q.x : a.q.x, M & 4 ? -a.q.y : a.q.y,
             M & 8 ? -a.q.z : a.q.z}};
}
template <class T>
[[nodiscard]] DUALQUAT_INLINE Quat<T> mul(const Quat<T>& a, const Quat<T>& b) noexcept {
    return {{a.q.w * b.q.w, a.q.x * b.q.x, a.q.y * b.q.y, a.q.z * b.q.z}};
}
template <class T>
[[nodiscard]] DUALQUAT_INLINE Scalar<T> hsum(const Quat<T>& m) noexcept {
    return {(m.q.w + m.q.y) + (m.q.x + m.q.z)};
}
template <class T>
[[nodiscard]] DUALQUAT_INLINE Scalar<T> sqrt(Scalar<T> s) noexcept {
    return {std::sqrt(s.v)};
}

#endif

// ---- shared by both forms

template <class T>
[[nodiscard]] DUALQUAT_INLINE Scalar<T> operator+(Scalar<T> a, Scalar<T> b) noexcept {
    return {a.v + b.v};
}
template <class T>
[[nodiscard]] DUALQUAT_INLINE Scalar<T> operator-(Scalar<T> a, Scalar<T> b) noexcept {
    return {a.v - b.v};
}

template <class T>
[[nodiscard]] DUALQUAT_INLINE Scalar<T> operator*(Scalar<T> a, Scalar<T> b) noexcept {
    return {a.v * b.v};
}
template <class T>
[[nodiscard]] DUALQUAT_INLINE Scalar<T> operator/(Scalar<T> a, Scalar<T> b) noexcept {
    return {a.v / b.v};
}

/// a . b in every lane.
template <class T>
[[nodiscard]] DUALQUAT_INLINE Scalar<T> dot(const Quat<T>& a, const Quat<T>& b) noexcept {
    return hsum(mul(a, b));
}
/// a . b + c . d in every lane, summed lane-wise first (one horizontal sum).
template <class T>
[[nodiscard]] DUALQUAT_INLINE Scalar<T> dot2(const Quat<T>& a, const Quat<T>& b, const Quat<T>& c,
                                             const Quat<T>& d) noexcept {
    return hsum(mul(a, b) + mul(c, d));
}

/// (0, h) q, with h the lanes x, y, z of a quaternion (its w is not read): 3 of the 4 terms of
/// the Hamilton product p q = p_w q + p_x (-q_x, q_w, -q_z, q_y) + p_y (-q_y, q_z, q_w, -q_x)
///                                  + p_z (-q_z, -q_y, q_x, q_w).
template <class T>
[[nodiscard]] DUALQUAT_INLINE Quat<T> pure_times(const Quat<T>& h, const Quat<T>& q) noexcept {
    return lane<1>(h) * flip<5>(permute<1, 0, 3, 2>(q)) +
           lane<2>(h) * flip<9>(permute<2, 3, 0, 1>(q)) +
           lane<3>(h) * flip<3>(permute<3, 2, 1, 0>(q));
}

/// The Hamilton product p q (the four terms above).
template <class T>
[[nodiscard]] DUALQUAT_INLINE Quat<T> product(const Quat<T>& p, const Quat<T>& q) noexcept {
    return lane<0>(p) * q + pure_times(p, q);
}

/// Half the translation of (r, d) in the lanes x, y, z: the vector part of d r*,
/// w v_d - w_d v + v x v_d (MATH.md §1). Lane w holds r . d, the unit defect.
template <class T>
[[nodiscard]] DUALQUAT_INLINE Quat<T> half_translation(const Quat<T>& r,
                                                       const Quat<T>& d) noexcept {
    // d r* with r* = (w, -v): the product above with q = r*, its sign flips folded in.
    return lane<0>(d) * flip<14>(r) + lane<1>(d) * flip<8>(permute<1, 0, 3, 2>(r)) +
           lane<2>(d) * flip<2>(permute<2, 3, 0, 1>(r)) +
           lane<3>(d) * flip<4>(permute<3, 2, 1, 0>(r));
}

}  // namespace dualquat::detail::qs

#endif  // DUALQUAT_DETAIL_QUAT_SIMD_HPP
