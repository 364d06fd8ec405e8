#ifndef DUALQUAT_DETAIL_QUATERNION_REGISTERS_HPP
#define DUALQUAT_DETAIL_QUATERNION_REGISTERS_HPP

/// @file
/// @brief The quaternion shapes the formulas run on, and the one the scalar functions use: a
/// quaternion in SIMD registers (detail/simd.hpp's registers). Internal.
///
/// A float quaternion is one 4-lane register, a double one two 2-lane registers (lo = (w, x),
/// hi = (y, z)); a scalar of the shape (what lane<I>, hsum and the dot products return) holds
/// its value in every lane, so it multiplies a quaternion without a broadcast. The primitives
/// are those of Quaternion<V> in quaternion.hpp, with the same summation order; every formula
/// (product, dot products, half translation, the kernels) is the one written over any shape.
/// Compilers do not vectorize this arithmetic themselves at -O2 (their cost models reject the
/// shuffles); this shape is the reason the scalar functions are fast. Without DUALQUAT_SIMD the
/// scalar functions run on Quaternion<T> itself.
///
/// Shape traits: `shape_traits<Q>::lanes` is the type the transcendental stage runs on (T for
/// both scalar shapes, the pack for Quaternion<Pack>), `to_lanes` reads a shape scalar as that
/// type, `from_lanes` makes one.

#include <cstddef>
#include <cstring>

#include <dualquat/config.hpp>
#include <dualquat/detail/simd.hpp>
#include <dualquat/quaternion.hpp>

namespace dualquat::detail {
inline namespace DUALQUAT_ABI {

/// Quaternion<V> as a shape: its scalar is V.
template <class Q>
struct shape_traits {
    using scalar = decltype(Q{}.w);
    using lanes = scalar;
    [[nodiscard]] static DUALQUAT_INLINE constexpr scalar from_lanes(const lanes& x) noexcept {
        return x;
    }
    [[nodiscard]] static DUALQUAT_INLINE constexpr lanes to_lanes(const scalar& x) noexcept {
        return x;
    }
};

#if DUALQUAT_SIMD

/// A scalar in every lane of one 16-byte register.
template <class T>
struct RegScalar {
    simd::reg_t<T, 16> v;

    friend DUALQUAT_INLINE RegScalar operator+(RegScalar a, RegScalar b) noexcept {
        return {a.v + b.v};
    }
    friend DUALQUAT_INLINE RegScalar operator-(RegScalar a, RegScalar b) noexcept {
        return {a.v - b.v};
    }
    friend DUALQUAT_INLINE RegScalar operator*(RegScalar a, RegScalar b) noexcept {
        return {a.v * b.v};
    }
    friend DUALQUAT_INLINE RegScalar operator/(RegScalar a, RegScalar b) noexcept {
        return {a.v / b.v};
    }
};

/// (w, x, y, z) in 16-byte registers: one (float) or two (double).
template <class T>
struct RegQuat {
    static constexpr std::size_t regs = 4 * sizeof(T) / 16;
    simd::reg_t<T, 16> p[regs];

    friend DUALQUAT_INLINE RegQuat operator+(RegQuat a, const RegQuat& b) noexcept {
        simd::each<regs>([&](auto i) DUALQUAT_LAMBDA_INLINE { a.p[i] += b.p[i]; });
        return a;
    }
    friend DUALQUAT_INLINE RegQuat operator-(RegQuat a, const RegQuat& b) noexcept {
        simd::each<regs>([&](auto i) DUALQUAT_LAMBDA_INLINE { a.p[i] -= b.p[i]; });
        return a;
    }
    friend DUALQUAT_INLINE RegQuat operator*(RegScalar<T> s, RegQuat a) noexcept {
        simd::each<regs>([&](auto i) DUALQUAT_LAMBDA_INLINE { a.p[i] *= s.v; });
        return a;
    }
};

template <class T>
struct shape_traits<RegQuat<T>> {
    using scalar = RegScalar<T>;
    using lanes = T;
    [[nodiscard]] static DUALQUAT_INLINE scalar from_lanes(T x) noexcept {
        return {simd::reg_splat<simd::reg_t<T, 16>>(x)};
    }
    [[nodiscard]] static DUALQUAT_INLINE T to_lanes(const scalar& x) noexcept { return x.v[0]; }
};

template <class T>
DUALQUAT_INLINE void shape_opaque(RegQuat<T>& q) noexcept {
    simd::each<RegQuat<T>::regs>([&](auto i) DUALQUAT_LAMBDA_INLINE { simd::reg_opaque(q.p[i]); });
}

template <class T>
[[nodiscard]] DUALQUAT_INLINE RegScalar<T> shape_sqrt(RegScalar<T> s) noexcept {
    return {simd::reg_sqrt(s.v)};
}

template <class T>
[[nodiscard]] DUALQUAT_INLINE RegQuat<T> to_shape(const Quaternion<T>& q,
                                                  const RegQuat<T>* /*tag*/) noexcept {
    // Register by register: one memcpy of both made GCC copy the pose through the stack.
    const auto* bytes = static_cast<const unsigned char*>(static_cast<const void*>(&q));
    RegQuat<T> r{};
    simd::each<RegQuat<T>::regs>(
        [&](auto i) DUALQUAT_LAMBDA_INLINE { std::memcpy(&r.p[i], bytes + 16 * i, 16); });
    return r;
}
template <class T>
[[nodiscard]] DUALQUAT_INLINE Quaternion<T> to_quaternion(const RegQuat<T>& q) noexcept {
    Quaternion<T> r{};
    auto* bytes = static_cast<unsigned char*>(static_cast<void*>(&r));
    simd::each<RegQuat<T>::regs>(
        [&](auto i) DUALQUAT_LAMBDA_INLINE { std::memcpy(bytes + 16 * i, &q.p[i], 16); });
    return r;
}

template <class T>
[[nodiscard]] DUALQUAT_INLINE RegQuat<T> mul(RegQuat<T> a, const RegQuat<T>& b) noexcept {
    simd::each<RegQuat<T>::regs>([&](auto i) DUALQUAT_LAMBDA_INLINE { a.p[i] *= b.p[i]; });
    return a;
}
/// (m_w + m_y) + (m_x + m_z) in every lane.
template <class T>
[[nodiscard]] DUALQUAT_INLINE RegScalar<T> hsum(const RegQuat<T>& m) noexcept {
    if constexpr (RegQuat<T>::regs == 1) {
        const auto h = m.p[0] + __builtin_shufflevector(m.p[0], m.p[0], 2, 3, 0, 1);
        return {h + __builtin_shufflevector(h, h, 1, 0, 3, 2)};
    } else {
        const auto h = m.p[0] + m.p[1];
        return {h + __builtin_shufflevector(h, h, 1, 0)};
    }
}
/// Lane j of the result is component I_j of q.
template <int I0, int I1, int I2, int I3, class T>
[[nodiscard]] DUALQUAT_INLINE RegQuat<T> permute(const RegQuat<T>& q) noexcept {
    if constexpr (RegQuat<T>::regs == 1) {
        return {{__builtin_shufflevector(q.p[0], q.p[0], I0, I1, I2, I3)}};
    } else {
        // Component e is lane e % 2 of register e / 2; lanes 2, 3 of a shuffle are the second's.
        return {{__builtin_shufflevector(q.p[I0 / 2], q.p[I1 / 2], I0 % 2, 2 + I1 % 2),
                 __builtin_shufflevector(q.p[I2 / 2], q.p[I3 / 2], I2 % 2, 2 + I3 % 2)}};
    }
}
/// Component I in every lane.
template <int I, class T>
[[nodiscard]] DUALQUAT_INLINE RegScalar<T> lane(const RegQuat<T>& q) noexcept {
    if constexpr (RegQuat<T>::regs == 1) {
        return {__builtin_shufflevector(q.p[0], q.p[0], I, I, I, I)};
    } else {
        return {__builtin_shufflevector(q.p[I / 2], q.p[I / 2], I % 2, I % 2)};
    }
}
/// q with the components whose bit is set in M negated (bit 0: w).
template <int M, class T>
[[nodiscard]] DUALQUAT_INLINE RegQuat<T> flip(RegQuat<T> q) noexcept {
    constexpr T s[4] = {M & 1 ? T(-1) : T(1), M & 2 ? T(-1) : T(1), M & 4 ? T(-1) : T(1),
                        M & 8 ? T(-1) : T(1)};
    if constexpr (RegQuat<T>::regs == 1) {
        q.p[0] *= simd::reg_t<T, 16>{s[0], s[1], s[2], s[3]};
    } else {
        q.p[0] *= simd::reg_t<T, 16>{s[0], s[1]};
        q.p[1] *= simd::reg_t<T, 16>{s[2], s[3]};
    }
    return q;
}

/// The shape of the scalar functions: a quaternion in registers.
template <class T>
using ScalarShape = RegQuat<T>;

#else

template <class T>
using ScalarShape = Quaternion<T>;

#endif  // DUALQUAT_SIMD

/// sqrt of a shape scalar (a lane type, or a register scalar above).
template <class V>
[[nodiscard]] DUALQUAT_INLINE V shape_sqrt(const V& x) noexcept {
    return simd::sqrt(x);
}

template <class V>
[[nodiscard]] DUALQUAT_INLINE constexpr Quaternion<V> to_shape(const Quaternion<V>& q,
                                                               const Quaternion<V>*) noexcept {
    return q;
}
template <class V>
[[nodiscard]] DUALQUAT_INLINE constexpr Quaternion<V> to_quaternion(
    const Quaternion<V>& q) noexcept {
    return q;
}
template <class Q, class T>
[[nodiscard]] DUALQUAT_INLINE Q to_shape(const Quaternion<T>& q) noexcept {
    return to_shape(q, static_cast<const Q*>(nullptr));
}

template <class Q>
using shape_scalar_t = typename shape_traits<Q>::scalar;
template <class Q>
using shape_lanes_t = typename shape_traits<Q>::lanes;
template <class Q>
[[nodiscard]] DUALQUAT_INLINE shape_lanes_t<Q> to_lanes(const shape_scalar_t<Q>& x) noexcept {
    return shape_traits<Q>::to_lanes(x);
}
template <class Q>
[[nodiscard]] DUALQUAT_INLINE shape_scalar_t<Q> from_lanes(const shape_lanes_t<Q>& x) noexcept {
    return shape_traits<Q>::from_lanes(x);
}

}  // namespace DUALQUAT_ABI
}  // namespace dualquat::detail

#endif  // DUALQUAT_DETAIL_QUATERNION_REGISTERS_HPP
