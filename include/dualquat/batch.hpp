#ifndef DUALQUAT_BATCH_HPP
#define DUALQUAT_BATCH_HPP

/// @file
/// @brief Batch kernels: sclerp, seplerp, dlb, kenlerp, normalize and transform_point over arrays,
/// vectorized (SSE2 at plain -O2; AVX2 / AVX-512 when the user's flags enable them; plain C++
/// elsewhere). Standard library only.
///
/// ```cpp
/// std::vector<dualquat::DualQuaternionf> a = ..., b = ..., out(a.size());
/// std::vector<float> t = ...;
/// dualquat::batch::sclerp(a.data(), b.data(), t.data(), out.data(), a.size());  // t per element
/// dualquat::batch::sclerp(a.data(), b.data(), 0.25f, out.data(), a.size());     // one t for all
/// ```
///
/// Two layouts:
/// - arrays of the library's types (AoS: std::vector<DualQuaternion<T>>::data(), C arrays);
/// - batch::Components<T>: eight arrays, one per component (SoA): no transposition into
///   registers, 15 % less time for float ScLERP with AVX-512, about the same elsewhere (the
///   transposition hides behind the arithmetic). For data that is stored that way already.
///
/// Common rules:
/// - Any length (0 included; the pointers may then be null), any alignment. Results do not depend
///   on either: a remainder of less than a register is padded with identities and goes through
///   the same vector code.
/// - Each output element is what the scalar function computes for the same inputs, to a few ulps
///   (the same formulas with every branch a lane-wise select; the atan2 polynomial covers wider
///   sectors; FMA contraction may differ): the same accuracy bars (tests/test_batch.cpp), the
///   same shortest-path rule, the same NaN policy. Lanes the vector code does not cover are
///   recomputed by the scalar function: |t phi| beyond the sincos reduction range (|t| above
///   ~6e4 in double, ~500 in float), |r|^2 of DLB or normalize outside its safe range, NaN.
/// - The output may be exactly one of the inputs (in place); any other overlap is undefined.
/// - Preconditions are those of the scalar functions, checked for every element by
///   DUALQUAT_ASSERT before anything is written (not at all with NDEBUG).
/// - No allocation; thread-compatible (no shared state).
///
/// The functions live in namespace dualquat::batch (`batch::sclerp(...)`): ADL never mixes them
/// up with the scalar `sclerp(a, b, t)`.

#include <cstddef>
#include <cstring>
#include <string>
#include <type_traits>
#include <utility>

#include <dualquat/config.hpp>
#include <dualquat/conversions.hpp>
#include <dualquat/detail/batch_kernels.hpp>
#include <dualquat/detail/batch_simd.hpp>
#include <dualquat/detail/fast_math.hpp>
#include <dualquat/dual_quaternion.hpp>
#include <dualquat/interpolation.hpp>
#include <dualquat/quaternion.hpp>
#include <dualquat/vector3.hpp>

// -Wpsabi: see batch_simd.hpp.
DUALQUAT_BATCH_DIAGNOSTICS_PUSH

namespace dualquat {
namespace batch {
inline namespace DUALQUAT_BATCH_ABI {

/// @brief Dual quaternions as eight arrays (structure of arrays): element i is
/// {{real_w[i], real_x[i], real_y[i], real_z[i]}, {dual_w[i], dual_x[i], dual_y[i], dual_z[i]}}.
/// A view: it owns nothing. `Components<const T>` for inputs; a `Components<T>` converts to it.
template <class T>
struct Components {
    T* real_w;
    T* real_x;
    T* real_y;
    T* real_z;
    T* dual_w;
    T* dual_x;
    T* dual_y;
    T* dual_z;

    template <class U = T, std::enable_if_t<!std::is_const_v<U>, int> = 0>
    operator Components<const U>() const noexcept {  // NOLINT: implicit, like T* -> const T*
        return {real_w, real_x, real_y, real_z, dual_w, dual_x, dual_y, dual_z};
    }
};

}  // namespace DUALQUAT_BATCH_ABI
}  // namespace batch

namespace detail {
inline namespace DUALQUAT_BATCH_ABI {

template <class T>
[[nodiscard]] bool all_unit(const DualQuaternion<T>* a, std::size_t n) noexcept {
    for (std::size_t i = 0; i < n; ++i) {
        if (!is_unit(a[i])) return false;
    }
    return true;
}

/// The precondition of normalize() (dual_quaternion.hpp): r usable.
template <class T>
[[nodiscard]] bool normalizable(const DualQuaternion<T>& a) noexcept {
    const Quaternion<T>& r = a.real;
    return squared_norm_in_safe_range(dot(r, r)) || (is_finite(r) && !(r == Quaternion<T>{}));
}

// The layouts are read and written with memcpy: any alignment, no aliasing questions.
static_assert(sizeof(DualQuaternion<float>) == 8 * sizeof(float) &&
                  sizeof(DualQuaternion<double>) == 8 * sizeof(double),
              "DualQuaternion<T> is 8 contiguous T");
static_assert(sizeof(Vector3<float>) == 3 * sizeof(float) &&
                  sizeof(Vector3<double>) == 3 * sizeof(double),
              "Vector3<T> is 3 contiguous T");

template <class P>
[[nodiscard]] DUALQUAT_INLINE const unsigned char* bytes_of(const P* p) noexcept {
    return static_cast<const unsigned char*>(static_cast<const void*>(p));
}
template <class P>
[[nodiscard]] DUALQUAT_INLINE unsigned char* bytes_of(P* p) noexcept {
    return static_cast<unsigned char*>(static_cast<void*>(p));
}

template <class L, class T>
[[nodiscard]] DUALQUAT_INLINE LaneDualQuat<typename L::V> load_lanes(const DualQuaternion<T>* p) {
    typename L::V c[8];
    L::template load_aos<8>(bytes_of(p), c);
    return {{c[0], c[1], c[2], c[3]}, {c[4], c[5], c[6], c[7]}};
}
template <class L, class T>
DUALQUAT_INLINE void store_lanes(DualQuaternion<T>* p, const LaneDualQuat<typename L::V>& z) {
    const typename L::V c[8] = {z.real.w, z.real.x, z.real.y, z.real.z,
                                z.dual.w, z.dual.x, z.dual.y, z.dual.z};
    L::template store_aos<8>(bytes_of(p), c);
}
template <class L, class T>
[[nodiscard]] DUALQUAT_INLINE LaneVector3<typename L::V> load_lanes(const Vector3<T>* p) {
    typename L::V c[3];
    L::template load_aos<3>(bytes_of(p), c);
    return {c[0], c[1], c[2]};
}
template <class L, class T>
DUALQUAT_INLINE void store_lanes(Vector3<T>* p, const LaneVector3<typename L::V>& v) {
    const typename L::V c[3] = {v.x, v.y, v.z};
    L::template store_aos<3>(bytes_of(p), c);
}

/// Out of cache, the batch loops keep the memory busy while they compute: DLB at n = 10^6 went
/// from 1.33 to 1.24 times the bandwidth floor (double, SSE2); in cache it costs nothing
/// measurable. The hardware prefetchers follow the streams but start late. 4 KiB ahead.
inline constexpr std::size_t batch_prefetch_bytes = 4096;
DUALQUAT_INLINE void batch_prefetch(const void* p) noexcept {
#if defined(__GNUC__) || defined(__clang__)
    __builtin_prefetch(p);
#else
    static_cast<void>(p);
#endif
}

template <class T>
[[nodiscard]] bool non_null(const batch::Components<T>& c) noexcept {
    return c.real_w && c.real_x && c.real_y && c.real_z && c.dual_w && c.dual_x && c.dual_y &&
           c.dual_z;
}

// ---- layouts: where element i lives. load/store move a register of elements starting at i,
// get/set one element (fixup lanes, remainders).

template <class T>
struct AosIn {
    const DualQuaternion<T>* p;
    template <class L>
    [[nodiscard]] DUALQUAT_INLINE LaneDualQuat<typename L::V> load(std::size_t i) const {
        return load_lanes<L>(p + i);
    }
    [[nodiscard]] DualQuaternion<T> get(std::size_t i) const { return p[i]; }
    [[nodiscard]] bool non_null() const noexcept { return p != nullptr; }
    void prefetch(std::size_t i) const { batch_prefetch(p + i); }
};
template <class T>
struct AosOut {
    DualQuaternion<T>* p;
    template <class L>
    DUALQUAT_INLINE void store(std::size_t i, const LaneDualQuat<typename L::V>& z) const {
        store_lanes<L>(p + i, z);
    }
    void set(std::size_t i, const DualQuaternion<T>& z) const { p[i] = z; }
    [[nodiscard]] bool non_null() const noexcept { return p != nullptr; }
    void prefetch(std::size_t i) const { batch_prefetch(p + i); }
};
template <class T>
struct SoaIn {
    batch::Components<const T> c;
    template <class L>
    [[nodiscard]] DUALQUAT_INLINE LaneDualQuat<typename L::V> load(std::size_t i) const {
        return {{L::load(bytes_of(c.real_w + i)), L::load(bytes_of(c.real_x + i)),
                 L::load(bytes_of(c.real_y + i)), L::load(bytes_of(c.real_z + i))},
                {L::load(bytes_of(c.dual_w + i)), L::load(bytes_of(c.dual_x + i)),
                 L::load(bytes_of(c.dual_y + i)), L::load(bytes_of(c.dual_z + i))}};
    }
    [[nodiscard]] DualQuaternion<T> get(std::size_t i) const {
        return {{c.real_w[i], c.real_x[i], c.real_y[i], c.real_z[i]},
                {c.dual_w[i], c.dual_x[i], c.dual_y[i], c.dual_z[i]}};
    }
    [[nodiscard]] bool non_null() const noexcept { return detail::non_null(c); }
    void prefetch(std::size_t) const {}  // eight streams: left to the hardware prefetcher
};
template <class T>
struct SoaOut {
    batch::Components<T> c;
    template <class L>
    DUALQUAT_INLINE void store(std::size_t i, const LaneDualQuat<typename L::V>& z) const {
        L::store(bytes_of(c.real_w + i), z.real.w);
        L::store(bytes_of(c.real_x + i), z.real.x);
        L::store(bytes_of(c.real_y + i), z.real.y);
        L::store(bytes_of(c.real_z + i), z.real.z);
        L::store(bytes_of(c.dual_w + i), z.dual.w);
        L::store(bytes_of(c.dual_x + i), z.dual.x);
        L::store(bytes_of(c.dual_y + i), z.dual.y);
        L::store(bytes_of(c.dual_z + i), z.dual.z);
    }
    void set(std::size_t i, const DualQuaternion<T>& z) const {
        c.real_w[i] = z.real.w, c.real_x[i] = z.real.x, c.real_y[i] = z.real.y;
        c.real_z[i] = z.real.z, c.dual_w[i] = z.dual.w, c.dual_x[i] = z.dual.x;
        c.dual_y[i] = z.dual.y, c.dual_z[i] = z.dual.z;
    }
    [[nodiscard]] bool non_null() const noexcept { return detail::non_null(c); }
    void prefetch(std::size_t) const {}  // eight streams: left to the hardware prefetcher
};

template <class T>
[[nodiscard]] bool all_unit(const SoaIn<T>& a, std::size_t n) noexcept {
    for (std::size_t i = 0; i < n; ++i) {
        if (!is_unit(a.get(i))) return false;
    }
    return true;
}
template <class T>
[[nodiscard]] bool all_unit(const AosIn<T>& a, std::size_t n) noexcept {
    return all_unit(a.p, n);
}
template <class In>
[[nodiscard]] bool all_normalizable(const In& a, std::size_t n) noexcept {
    for (std::size_t i = 0; i < n; ++i) {
        if (!normalizable(a.get(i))) return false;
    }
    return true;
}

// ---- the operations: the lane kernel and the scalar function for the fixup lanes

struct BatchSclerp {
    template <class L>
    [[nodiscard]] DUALQUAT_INLINE auto lanes(const LaneDualQuat<typename L::V>& a,
                                             const LaneDualQuat<typename L::V>& b, typename L::V t,
                                             typename L::M& fixup) const {
        return BatchMath<L>::sclerp(a, b, t, fixup);
    }
    [[nodiscard]] static SclerpKernel kernel() noexcept { return {}; }
    template <class T>
    [[nodiscard]] DualQuaternion<T> scalar(const DualQuaternion<T>& a, const DualQuaternion<T>& b,
                                           T t) const {
        return ::dualquat::sclerp(a, b, t);
    }
};
struct BatchSeplerp {
    template <class L>
    [[nodiscard]] DUALQUAT_INLINE auto lanes(const LaneDualQuat<typename L::V>& a,
                                             const LaneDualQuat<typename L::V>& b, typename L::V t,
                                             typename L::M& fixup) const {
        return BatchMath<L>::seplerp(a, b, t, fixup);
    }
    [[nodiscard]] static SeplerpKernel kernel() noexcept { return {}; }
    template <class T>
    [[nodiscard]] DualQuaternion<T> scalar(const DualQuaternion<T>& a, const DualQuaternion<T>& b,
                                           T t) const {
        return ::dualquat::seplerp(a, b, t);
    }
};
struct BatchDlb {
    template <class L>
    [[nodiscard]] DUALQUAT_INLINE auto lanes(const LaneDualQuat<typename L::V>& a,
                                             const LaneDualQuat<typename L::V>& b, typename L::V t,
                                             typename L::M& fixup) const {
        return BatchMath<L>::dlb(a, b, t, fixup);
    }
    template <class T>
    [[nodiscard]] DualQuaternion<T> scalar(const DualQuaternion<T>& a, const DualQuaternion<T>& b,
                                           T t) const {
        return ::dualquat::dlb(a, b, t);
    }
};
template <class T>
struct BatchKenlerp {
    T beta;
    template <class L>
    [[nodiscard]] DUALQUAT_INLINE auto lanes(const LaneDualQuat<typename L::V>& a,
                                             const LaneDualQuat<typename L::V>& b, typename L::V t,
                                             typename L::M& fixup) const {
        return BatchMath<L>::kenlerp(a, b, t, L::broadcast(beta), fixup);
    }
    [[nodiscard]] KenlerpKernel<T> kernel() const noexcept { return {{}, beta}; }
    [[nodiscard]] DualQuaternion<T> scalar(const DualQuaternion<T>& a, const DualQuaternion<T>& b,
                                           T t) const {
        return ::dualquat::kenlerp(a, b, t, beta);
    }
};

/// One register of elements i..i+N: the lane kernel, then the fixup lanes recomputed into a copy
/// before anything is stored (so the output may be one of the inputs).
template <class L, class Op, class In, class Out, class TAt>
DUALQUAT_INLINE void pair_block(const Op& op, const In& a, const In& b, typename L::V t,
                                const TAt& t_at, const Out& out, std::size_t i) {
    using T = typename L::value_type;
    typename L::M fixup{};
    const auto r = op.template lanes<L>(a.template load<L>(i), b.template load<L>(i), t, fixup);
    if (!L::any(fixup)) {
        out.template store<L>(i, r);
        return;
    }
    DualQuaternion<T> tmp[L::size];
    store_lanes<L>(tmp, r);
    for (std::size_t j = 0; j < L::size; ++j) {
        if (L::lane(fixup, j)) tmp[j] = op.scalar(a.get(i + j), b.get(i + j), t_at(j));
    }
    for (std::size_t j = 0; j < L::size; ++j) out.set(i + j, tmp[j]);
}

/// Whether Op raises the relative motion to a power (kernel(): interpolation.hpp's
/// SclerpKernel, SeplerpKernel, KenlerpKernel): then staged_pair_loop.
template <class Op, class = void>
struct has_screw_kernel : std::false_type {};
template <class Op>
struct has_screw_kernel<Op, std::void_t<decltype(std::declval<const Op&>().kernel())>>
    : std::true_type {};

/// The interpolators with a power, over blocks of up to ~64 elements in three passes, the stages
/// of interpolation.hpp: screw_prepare per element (quaternions in registers, quat_simd.hpp);
/// atan2, sincos and the series (screw_scalars) in L's lanes, over the block's scalars s, w,
/// w_d, t as contiguous arrays (a remainder padded with identity pairs, t = 0); the kernel's
/// finish per element. Putting whole poses in lanes instead (pair_loop) keeps 16 components an
/// element live across the transcendental chain: with two lanes a register GCC spilled most of
/// them (a third of the instructions of SSE2 double ScLERP were stack accesses). Each element's
/// result depends on that element only (bit for bit, whatever the length and position); fixup
/// lanes (|t phi| beyond sincos' reduction, NaN) are the scalar function's.
template <class L, bool PerElement, class Op, class In, class Out>
void staged_pair_loop(const Op& op, const In& a, const In& b, const typename L::value_type* t,
                      const Out& out, std::size_t n) {
    using T = typename L::value_type;
    using V = typename L::V;
    using Kernel = decltype(op.kernel());
    constexpr bool with_dual = Kernel::with_dual;
    constexpr std::size_t N = L::size;
    constexpr std::size_t block = N * ((64 + N - 1) / N);
    const Kernel kernel = op.kernel();
    alignas(64) T s[block], w[block], wd[block], tt[block], c[block], S[block], g[block];
    bool fix[block];  // written only where any_fix[j / N]
    bool any_fix[block / N];
    for (std::size_t i0 = 0; i0 < n; i0 += block) {
        const std::size_t m = n - i0 < block ? n - i0 : block;
        for (std::size_t j = 0; j < m; ++j) {
            const ScrewPrep<T> p =
                screw_prepare<with_dual>(load(a.get(i0 + j)), load(b.get(i0 + j)));
            s[j] = p.s;
            w[j] = qs::value(p.w);
            wd[j] = p.wd;
            tt[j] = PerElement ? t[i0 + j] : *t;
        }
        const std::size_t padded = (m + N - 1) / N * N;
        for (std::size_t j = m; j < padded; ++j) {  // identity pairs: s = 0, w = 1
            s[j] = T(0), w[j] = T(1), wd[j] = T(0), tt[j] = T(0);
        }
        for (std::size_t j = 0; j < padded; j += N) {
            const V wj = L::load(bytes_of(w + j));
            const auto k = BatchMath<L>::template power_scalars<with_dual>(
                L::load(bytes_of(s + j)), L::abs(wj), L::load(bytes_of(wd + j)),
                L::load(bytes_of(tt + j)));
            L::store(bytes_of(c + j), k.c);
            L::store(bytes_of(S + j), L::negate_where(wj < T(0), k.S));  // shortest path
            L::store(bytes_of(g + j), k.g);
            any_fix[j / N] = L::any(k.fixup);
            if (any_fix[j / N]) {
                for (std::size_t l = 0; l < N; ++l) fix[j + l] = L::lane(k.fixup, l);
            }
        }
        for (std::size_t j = 0; j < m; ++j) {
            const std::size_t i = i0 + j;
            if (any_fix[j / N] && fix[j]) {
                out.set(i, op.scalar(a.get(i), b.get(i), tt[j]));
                continue;
            }
            const PoseRegs<T> ra = load(a.get(i));
            const PoseRegs<T> rb = load(b.get(i));
            const qs::Scalar<T> wj = qs::splat(w[j]);
            const ScrewPrep<T> p{wj, rb.r - wj * ra.r, s[j], wd[j]};  // as screw_prepare's
            out.set(i, kernel.finish(ra, rb, p, PowerScalars<T>{c[j], S[j], g[j]}, tt[j],
                                     kernel.early(ra, rb, tt[j])));
        }
    }
}

/// Where staged_pair_loop is the faster (measured, GCC 12, n = 1024, ns an element): with
/// registers of at most two lanes (SSE2 double: ScLERP 16.3 -> 14.1, SEP 18.3 -> 17.6, KenLERP
/// 24.1 -> 22.9). With four lanes or more the poses in lanes win (SSE2 float: SEP 8.9 against
/// 10.8, KenLERP 12.1 against 14.3; AVX-512 ScLERP 3.9 against 5.3). Both layouts take the same
/// path, so that they give the same bits (SoA, gathered element by element, is slower there).
template <class Op, class T>
constexpr bool use_staged_pair_loop() noexcept {
    if constexpr (has_screw_kernel<Op>::value) {
        return BatchRegister<T>::size <= 2;
    } else {
        return false;
    }
}

/// out[i] = op(a[i], b[i], t[i]) (PerElement) or op(a[i], b[i], *t): whole registers, then the
/// remainder padded with identities (t = 0) through the same code.
template <class L, bool PerElement, class Op, class In, class Out>
void pair_loop(const Op& op, const In& a, const In& b, const typename L::value_type* t,
               const Out& out, std::size_t n) {
    using T = typename L::value_type;
    using V = typename L::V;
    constexpr std::size_t N = L::size;
    if (n == 0) return;
    const V shared = L::broadcast(PerElement ? T(0) : *t);
    constexpr std::size_t prefetch_distance = batch_prefetch_bytes / sizeof(DualQuaternion<T>);
    std::size_t i = 0;
    for (; i + N <= n; i += N) {
        if (i + prefetch_distance < n) {  // software prefetch (batch_prefetch: why)
            a.prefetch(i + prefetch_distance);
            b.prefetch(i + prefetch_distance);
            out.prefetch(i + prefetch_distance);
            if (PerElement) batch_prefetch(t + i + prefetch_distance);
        }
        const T* ti = PerElement ? t + i : t;
        const V tl = PerElement ? L::load(bytes_of(ti)) : shared;
        pair_block<L>(
            op, a, b, tl, [ti](std::size_t j) { return PerElement ? ti[j] : *ti; }, out, i);
    }
    if (i < n) {
        const std::size_t rem = n - i;
        DualQuaternion<T> pa[N];
        DualQuaternion<T> pb[N];
        DualQuaternion<T> po[N];
        T pt[N];
        for (std::size_t j = 0; j < N; ++j) {
            pa[j] = j < rem ? a.get(i + j) : DualQuaternion<T>::identity();
            pb[j] = j < rem ? b.get(i + j) : DualQuaternion<T>::identity();
            pt[j] = j < rem ? (PerElement ? t[i + j] : *t) : T(0);
        }
        const V tl = PerElement ? L::load(bytes_of(pt)) : shared;
        pair_block<L>(
            op, AosIn<T>{pa}, AosIn<T>{pb}, tl, [&pt](std::size_t j) { return pt[j]; },
            AosOut<T>{po}, 0);
        for (std::size_t j = 0; j < rem; ++j) out.set(i + j, po[j]);
    }
}

/// The preconditions of the pair functions (checked for every element before anything is
/// written), then the driver for Op and the register width. `name` is the public function's, for
/// the messages. The interpolators with a power interleave DUALQUAT_BATCH_PARTS registers
/// (BatchLanesLong); DLB, without a transcendental chain, one register per step (BatchLanes).
template <bool PerElement, class Op, class In, class Out, class T>
void checked_pair_loop(const char* name, const Op& op, const In& a, const In& b, const T* t,
                       const Out& out, std::size_t n) {
    DUALQUAT_ASSERT(n == 0 || (a.non_null() && b.non_null() && out.non_null() && t != nullptr),
                    (std::string(name) + ": null pointer").c_str());
    DUALQUAT_ASSERT(all_unit(a, n) && all_unit(b, n),
                    (std::string(name) + ": inputs must be unit; normalize() them").c_str());
    using L = std::conditional_t<has_screw_kernel<Op>::value, BatchLanesLong<T>, BatchLanes<T>>;
    if constexpr (std::is_same_v<Op, BatchDlb> && BatchRegister<T>::size <= 2) {
        // DLB with two lanes a register: the scalar kernel, its quaternions in registers
        // (quat_simd.hpp), is the faster (SSE2 double, n = 1024: 6.7 ns an element, 7.6 in
        // lanes, where the transposition costs what the two lanes save).
        for (std::size_t i = 0; i < n; ++i) {
            out.set(i, dlb_kernel(a.get(i), b.get(i), PerElement ? t[i] : *t));
        }
    } else if constexpr (use_staged_pair_loop<Op, T>()) {
        // The lane stage has four inputs an element live, not sixteen: eight registers
        // interleaved (measured, SSE2 double ScLERP: 18.2, 16.8, 16.1, 14.2, 13.9 ns an element
        // with 1, 2, 3, 6, 8).
        staged_pair_loop<MultiLanes<BatchRegister<T>, 8>, PerElement>(op, a, b, t, out, n);
    } else {
        pair_loop<L, PerElement>(op, a, b, t, out, n);
    }
}

/// The bodies of the public pair functions, per layout: pose arrays, component arrays.
template <bool PerElement, class Op, class T>
void pairs(const char* name, const Op& op, const DualQuaternion<T>* a, const DualQuaternion<T>* b,
           const T* t, DualQuaternion<T>* out, std::size_t n) {
    checked_pair_loop<PerElement>(name, op, AosIn<T>{a}, AosIn<T>{b}, t, AosOut<T>{out}, n);
}
template <bool PerElement, class Op, class T>
void pairs(const char* name, const Op& op, batch::Components<const T> a,
           batch::Components<const T> b, const T* t, batch::Components<T> out, std::size_t n) {
    checked_pair_loop<PerElement>(name, op, SoaIn<T>{a}, SoaIn<T>{b}, t, SoaOut<T>{out}, n);
}

template <class L, class In, class Out>
DUALQUAT_INLINE void normalize_block(const In& in, const Out& out, std::size_t i) {
    using T = typename L::value_type;
    typename L::M fixup{};
    const auto r = BatchMath<L>::normalize(in.template load<L>(i), fixup);
    if (!L::any(fixup)) {
        out.template store<L>(i, r);
        return;
    }
    DualQuaternion<T> tmp[L::size];
    store_lanes<L>(tmp, r);
    for (std::size_t j = 0; j < L::size; ++j) {
        if (L::lane(fixup, j)) tmp[j] = ::dualquat::normalize(in.get(i + j));
    }
    for (std::size_t j = 0; j < L::size; ++j) out.set(i + j, tmp[j]);
}

template <class L, class In, class Out>
void normalize_loop(const In& in, const Out& out, std::size_t n) {
    using T = typename L::value_type;
    constexpr std::size_t N = L::size;
    constexpr std::size_t prefetch_distance = batch_prefetch_bytes / sizeof(DualQuaternion<T>);
    std::size_t i = 0;
    for (; i + N <= n; i += N) {
        if (i + prefetch_distance < n) {
            in.prefetch(i + prefetch_distance);
            out.prefetch(i + prefetch_distance);
        }
        normalize_block<L>(in, out, i);
    }
    if (i < n) {
        const std::size_t rem = n - i;
        DualQuaternion<T> pin[N];
        DualQuaternion<T> pout[N];
        for (std::size_t j = 0; j < N; ++j) {
            pin[j] = j < rem ? in.get(i + j) : DualQuaternion<T>::identity();
        }
        normalize_block<L>(AosIn<T>{pin}, AosOut<T>{pout}, 0);
        for (std::size_t j = 0; j < rem; ++j) out.set(i + j, pout[j]);
    }
}

/// Points through one pose: its components are broadcast once.
template <class L, class T>
void transform_points_loop(const DualQuaternion<T>& pose, const Vector3<T>* p, Vector3<T>* out,
                           std::size_t n) {
    using K = BatchMath<L>;
    constexpr std::size_t N = L::size;
    const LaneDualQuat<typename L::V> z{{L::broadcast(pose.real.w), L::broadcast(pose.real.x),
                                         L::broadcast(pose.real.y), L::broadcast(pose.real.z)},
                                        {L::broadcast(pose.dual.w), L::broadcast(pose.dual.x),
                                         L::broadcast(pose.dual.y), L::broadcast(pose.dual.z)}};
    std::size_t i = 0;
    for (; i + N <= n; i += N) {
        store_lanes<L>(out + i, K::transform_point(z, load_lanes<L>(p + i)));
    }
    if (i < n) {
        const std::size_t rem = n - i;
        Vector3<T> pin[N];
        Vector3<T> pout[N];
        for (std::size_t j = 0; j < N; ++j) pin[j] = j < rem ? p[i + j] : Vector3<T>{};
        store_lanes<L>(pout, K::transform_point(z, load_lanes<L>(pin)));
        std::memcpy(static_cast<void*>(out + i), pout, rem * sizeof(Vector3<T>));
    }
}

/// Point i through pose i.
template <class L, class T>
void transform_pairs_loop(const DualQuaternion<T>* pose, const Vector3<T>* p, Vector3<T>* out,
                          std::size_t n) {
    using K = BatchMath<L>;
    constexpr std::size_t N = L::size;
    std::size_t i = 0;
    for (; i + N <= n; i += N) {
        store_lanes<L>(out + i, K::transform_point(load_lanes<L>(pose + i), load_lanes<L>(p + i)));
    }
    if (i < n) {
        const std::size_t rem = n - i;
        DualQuaternion<T> qin[N];
        Vector3<T> pin[N];
        Vector3<T> pout[N];
        for (std::size_t j = 0; j < N; ++j) {
            qin[j] = j < rem ? pose[i + j] : DualQuaternion<T>::identity();
            pin[j] = j < rem ? p[i + j] : Vector3<T>{};
        }
        store_lanes<L>(pout, K::transform_point(load_lanes<L>(qin), load_lanes<L>(pin)));
        std::memcpy(static_cast<void*>(out + i), pout, rem * sizeof(Vector3<T>));
    }
}

}  // namespace DUALQUAT_BATCH_ABI
}  // namespace detail

namespace batch {
inline namespace DUALQUAT_BATCH_ABI {

/// @brief out[i] = sclerp(a[i], b[i], t[i]) for i < n (interpolation.hpp), vectorized.
/// @pre a[i], b[i] unit; the arrays valid for n elements; out == a, out == b or no overlap.
template <class T>
void sclerp(const DualQuaternion<T>* a, const DualQuaternion<T>* b, const T* t,
            DualQuaternion<T>* out, std::size_t n) {
    detail::pairs<true>("batch::sclerp", detail::BatchSclerp{}, a, b, t, out, n);
}
/// @brief out[i] = sclerp(a[i], b[i], t) for i < n: one t for the whole batch.
template <class T>
void sclerp(const DualQuaternion<T>* a, const DualQuaternion<T>* b, scalar_t<T> t,
            DualQuaternion<T>* out, std::size_t n) {
    const T shared = t;
    detail::pairs<false>("batch::sclerp", detail::BatchSclerp{}, a, b, &shared, out, n);
}
/// @brief sclerp on eight component arrays (batch::Components), t per element.
template <class T>
void sclerp(detail::type_identity_t<Components<const T>> a,
            detail::type_identity_t<Components<const T>> b, const T* t, Components<T> out,
            std::size_t n) {
    detail::pairs<true>("batch::sclerp", detail::BatchSclerp{}, a, b, t, out, n);
}
/// @brief sclerp on eight component arrays, one t for the batch.
template <class T>
void sclerp(detail::type_identity_t<Components<const T>> a,
            detail::type_identity_t<Components<const T>> b, scalar_t<T> t, Components<T> out,
            std::size_t n) {
    const T shared = t;
    detail::pairs<false>("batch::sclerp", detail::BatchSclerp{}, a, b, &shared, out, n);
}

/// @brief out[i] = seplerp(a[i], b[i], t[i]) for i < n.
/// @pre as for batch::sclerp.
template <class T>
void seplerp(const DualQuaternion<T>* a, const DualQuaternion<T>* b, const T* t,
             DualQuaternion<T>* out, std::size_t n) {
    detail::pairs<true>("batch::seplerp", detail::BatchSeplerp{}, a, b, t, out, n);
}
/// @brief out[i] = seplerp(a[i], b[i], t) for i < n.
template <class T>
void seplerp(const DualQuaternion<T>* a, const DualQuaternion<T>* b, scalar_t<T> t,
             DualQuaternion<T>* out, std::size_t n) {
    const T shared = t;
    detail::pairs<false>("batch::seplerp", detail::BatchSeplerp{}, a, b, &shared, out, n);
}
/// @brief seplerp on eight component arrays, t per element.
template <class T>
void seplerp(detail::type_identity_t<Components<const T>> a,
             detail::type_identity_t<Components<const T>> b, const T* t, Components<T> out,
             std::size_t n) {
    detail::pairs<true>("batch::seplerp", detail::BatchSeplerp{}, a, b, t, out, n);
}
/// @brief seplerp on eight component arrays, one t for the batch.
template <class T>
void seplerp(detail::type_identity_t<Components<const T>> a,
             detail::type_identity_t<Components<const T>> b, scalar_t<T> t, Components<T> out,
             std::size_t n) {
    const T shared = t;
    detail::pairs<false>("batch::seplerp", detail::BatchSeplerp{}, a, b, &shared, out, n);
}

/// @brief out[i] = dlb(a[i], b[i], t[i]) for i < n.
/// @pre as for batch::sclerp.
template <class T>
void dlb(const DualQuaternion<T>* a, const DualQuaternion<T>* b, const T* t, DualQuaternion<T>* out,
         std::size_t n) {
    detail::pairs<true>("batch::dlb", detail::BatchDlb{}, a, b, t, out, n);
}
/// @brief out[i] = dlb(a[i], b[i], t) for i < n.
template <class T>
void dlb(const DualQuaternion<T>* a, const DualQuaternion<T>* b, scalar_t<T> t,
         DualQuaternion<T>* out, std::size_t n) {
    const T shared = t;
    detail::pairs<false>("batch::dlb", detail::BatchDlb{}, a, b, &shared, out, n);
}
/// @brief dlb on eight component arrays, t per element.
template <class T>
void dlb(detail::type_identity_t<Components<const T>> a,
         detail::type_identity_t<Components<const T>> b, const T* t, Components<T> out,
         std::size_t n) {
    detail::pairs<true>("batch::dlb", detail::BatchDlb{}, a, b, t, out, n);
}
/// @brief dlb on eight component arrays, one t for the batch.
template <class T>
void dlb(detail::type_identity_t<Components<const T>> a,
         detail::type_identity_t<Components<const T>> b, scalar_t<T> t, Components<T> out,
         std::size_t n) {
    const T shared = t;
    detail::pairs<false>("batch::dlb", detail::BatchDlb{}, a, b, &shared, out, n);
}

/// @brief out[i] = kenlerp(a[i], b[i], t[i], beta) for i < n (one beta for the batch).
/// @pre as for batch::sclerp.
template <class T>
void kenlerp(const DualQuaternion<T>* a, const DualQuaternion<T>* b, const T* t, scalar_t<T> beta,
             DualQuaternion<T>* out, std::size_t n) {
    detail::pairs<true>("batch::kenlerp", detail::BatchKenlerp<T>{beta}, a, b, t, out, n);
}
/// @brief out[i] = kenlerp(a[i], b[i], t, beta) for i < n.
template <class T>
void kenlerp(const DualQuaternion<T>* a, const DualQuaternion<T>* b, scalar_t<T> t,
             scalar_t<T> beta, DualQuaternion<T>* out, std::size_t n) {
    const T shared = t;
    detail::pairs<false>("batch::kenlerp", detail::BatchKenlerp<T>{beta}, a, b, &shared, out, n);
}
/// @brief kenlerp on eight component arrays, t per element.
template <class T>
void kenlerp(detail::type_identity_t<Components<const T>> a,
             detail::type_identity_t<Components<const T>> b, const T* t, scalar_t<T> beta,
             Components<T> out, std::size_t n) {
    detail::pairs<true>("batch::kenlerp", detail::BatchKenlerp<T>{beta}, a, b, t, out, n);
}
/// @brief kenlerp on eight component arrays, one t for the batch.
template <class T>
void kenlerp(detail::type_identity_t<Components<const T>> a,
             detail::type_identity_t<Components<const T>> b, scalar_t<T> t, scalar_t<T> beta,
             Components<T> out, std::size_t n) {
    const T shared = t;
    detail::pairs<false>("batch::kenlerp", detail::BatchKenlerp<T>{beta}, a, b, &shared, out, n);
}

/// @brief out[i] = normalize(in[i]) for i < n (dual_quaternion.hpp).
/// @pre in[i].real != 0 and finite (checks off: all-NaN there, as normalize()); out == in or no
/// overlap.
template <class T>
void normalize(const DualQuaternion<T>* in, DualQuaternion<T>* out, std::size_t n) {
    DUALQUAT_ASSERT(n == 0 || (in && out), "batch::normalize: null pointer");
    DUALQUAT_ASSERT(detail::all_normalizable(detail::AosIn<T>{in}, n),
                    "batch::normalize: a real part is zero or not finite; "
                    "use try_normalize() for data that may be degenerate");
    detail::normalize_loop<detail::BatchLanes<T>>(detail::AosIn<T>{in}, detail::AosOut<T>{out}, n);
}
/// @brief normalize on eight component arrays.
template <class T>
void normalize(detail::type_identity_t<Components<const T>> in, Components<T> out, std::size_t n) {
    DUALQUAT_ASSERT(n == 0 || (detail::non_null(in) && detail::non_null(out)),
                    "batch::normalize: null pointer");
    DUALQUAT_ASSERT(detail::all_normalizable(detail::SoaIn<T>{in}, n),
                    "batch::normalize: a real part is zero or not finite; "
                    "use try_normalize() for data that may be degenerate");
    detail::normalize_loop<detail::BatchLanes<T>>(detail::SoaIn<T>{in}, detail::SoaOut<T>{out}, n);
}

/// @brief out[i] = transform_point(pose, p[i]) = R p[i] + t for i < n: many points, one pose.
/// @pre pose unit (as transform_point(); not checked); out == p or no overlap.
template <class T>
void transform_point(const DualQuaternion<T>& pose, const Vector3<T>* p, Vector3<T>* out,
                     std::size_t n) {
    DUALQUAT_ASSERT(n == 0 || (p && out), "batch::transform_point: null pointer");
    detail::transform_points_loop<detail::BatchLanes<T>>(pose, p, out, n);
}

/// @brief out[i] = transform_point(pose[i], p[i]) for i < n: one pose per point.
/// @pre pose[i] unit (not checked); out == p or no overlap.
template <class T>
void transform_point(const DualQuaternion<T>* pose, const Vector3<T>* p, Vector3<T>* out,
                     std::size_t n) {
    DUALQUAT_ASSERT(n == 0 || (pose && p && out), "batch::transform_point: null pointer");
    detail::transform_pairs_loop<detail::BatchLanes<T>>(pose, p, out, n);
}

}  // namespace DUALQUAT_BATCH_ABI
}  // namespace batch

}  // namespace dualquat

DUALQUAT_BATCH_DIAGNOSTICS_POP

#endif  // DUALQUAT_BATCH_HPP
