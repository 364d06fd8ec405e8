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
///   registers. For data that is stored that way already.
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
#include <dualquat/detail/quaternion_registers.hpp>
#include <dualquat/detail/simd.hpp>
#include <dualquat/dispatch.hpp>
#include <dualquat/dual_quaternion.hpp>
#include <dualquat/interpolation.hpp>
#include <dualquat/quaternion.hpp>
#include <dualquat/vector3.hpp>

namespace dualquat {
namespace batch {

/// @brief Dual quaternions as eight arrays (structure of arrays): element i is
/// {{real_w[i], real_x[i], real_y[i], real_z[i]}, {dual_w[i], dual_x[i], dual_y[i], dual_z[i]}}.
/// A view: it owns nothing. `Components<const T>` for inputs; a `Components<T>` converts to it.
template <class T>
struct Components {
    T* real_w;  ///< component real w of every element
    T* real_x;  ///< component real x of every element
    T* real_y;  ///< component real y of every element
    T* real_z;  ///< component real z of every element
    T* dual_w;  ///< component dual w of every element
    T* dual_x;  ///< component dual x of every element
    T* dual_y;  ///< component dual y of every element
    T* dual_z;  ///< component dual z of every element

    /// The read-only view of the same arrays.
    template <class U = T, std::enable_if_t<!std::is_const_v<U>, int> = 0>
    DUALQUAT_MEMBER operator Components<const U>() const noexcept {  // NOLINT: like T* -> const T*
        return {real_w, real_x, real_y, real_z, dual_w, dual_x, dual_y, dual_z};
    }
};

}  // namespace batch

namespace detail {
inline namespace DUALQUAT_ABI {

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

/// The lane types of the batch kernels: one register (DLB, normalize, points), and several
/// interleaved for the kernels with a transcendental chain (simd::long_parts); without
/// DUALQUAT_SIMD one element at a time.
#if DUALQUAT_SIMD
template <class T>
using ShortLanes = simd::Pack<T, simd::register_bytes, 1>;
template <class T>
using LongLanes = simd::Pack<T, simd::register_bytes, simd::long_parts>;
#else
template <class T>
using ShortLanes = T;
template <class T>
using LongLanes = T;
#endif

/// Elements i .. i + size - 1 of V's lanes (AoS), as one pose of packs (a Pose, or a
/// DualQuaternion for the public formulas: built in place, since g++ kept a Pose converted to one
/// in memory, a store and a load of every component), and back.
template <class V, class R = Pose<Quaternion<V>>, class T>
[[nodiscard]] DUALQUAT_INLINE R load_poses(const DualQuaternion<T>* p) noexcept {
    V rw{}, rx{}, ry{}, rz{}, dw{}, dx{}, dy{}, dz{};
    simd::load_aos(&p->real.w, rw, rx, ry, rz, dw, dx, dy, dz);
    return {{rw, rx, ry, rz}, {dw, dx, dy, dz}};
}
template <class V, class T>
DUALQUAT_INLINE void store_poses(DualQuaternion<T>* p, const Pose<Quaternion<V>>& z) noexcept {
    simd::store_aos(&p->real.w, z.r.w, z.r.x, z.r.y, z.r.z, z.d.w, z.d.x, z.d.y, z.d.z);
}
template <class V, class T>
[[nodiscard]] DUALQUAT_INLINE Vector3<V> load_points(const Vector3<T>* p) noexcept {
    Vector3<V> v{};
    simd::load_aos(&p->x, v.x, v.y, v.z);
    return v;
}
template <class V, class T>
DUALQUAT_INLINE void store_points(Vector3<T>* p, const Vector3<V>& v) noexcept {
    simd::store_aos(&p->x, v.x, v.y, v.z);
}

/// Out of cache the hardware prefetchers follow the streams but start late; a software prefetch
/// 4 KiB ahead keeps the memory busy while the loops compute.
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

// ---- layouts: where element i lives. load/store move V's lanes of elements starting at i,
// get/set one element (fixup lanes, remainders, the staged loop).

template <class T>
struct AosIn {
    static constexpr bool interleaved = true;  // packs come from a transposition
    const DualQuaternion<T>* p;
    template <class V>
    [[nodiscard]] DUALQUAT_INLINE Pose<Quaternion<V>> load(std::size_t i) const noexcept {
        return load_poses<V>(p + i);
    }
    [[nodiscard]] DualQuaternion<T> get(std::size_t i) const noexcept { return p[i]; }
    [[nodiscard]] bool non_null() const noexcept { return p != nullptr; }
    void prefetch(std::size_t i) const noexcept { batch_prefetch(p + i); }
};
/// Poses picked by index, p[index[i]] (a track's key pairs, trajectory.hpp): gathered in AoS
/// order, then moved into lanes as AosIn does.
template <class T>
struct IndexedIn {
    static constexpr bool interleaved = true;
    const DualQuaternion<T>* p;
    const std::size_t* index;
    template <class V>
    [[nodiscard]] DUALQUAT_INLINE Pose<Quaternion<V>> load(std::size_t i) const noexcept {
        constexpr std::size_t N = simd::lane_traits<V>::size;
        DualQuaternion<T> g[N];
        for (std::size_t j = 0; j < N; ++j) g[j] = p[index[i + j]];
        return load_poses<V>(g);
    }
    [[nodiscard]] DualQuaternion<T> get(std::size_t i) const noexcept { return p[index[i]]; }
    [[nodiscard]] bool non_null() const noexcept { return p != nullptr && index != nullptr; }
    void prefetch(std::size_t) const noexcept {}  // neighbouring keys: already in cache
};
template <class T>
struct AosOut {
    DualQuaternion<T>* p;
    template <class V>
    DUALQUAT_INLINE void store(std::size_t i, const Pose<Quaternion<V>>& z) const noexcept {
        store_poses(p + i, z);
    }
    void set(std::size_t i, const DualQuaternion<T>& z) const noexcept { p[i] = z; }
    [[nodiscard]] bool non_null() const noexcept { return p != nullptr; }
    void prefetch(std::size_t i) const noexcept { batch_prefetch(p + i); }
};
template <class T>
struct SoaIn {
    static constexpr bool interleaved = false;  // a pack is one load
    batch::Components<const T> c;
    template <class V>
    [[nodiscard]] DUALQUAT_INLINE Pose<Quaternion<V>> load(std::size_t i) const noexcept {
        using simd::load;
        return {{load<V>(c.real_w + i), load<V>(c.real_x + i), load<V>(c.real_y + i),
                 load<V>(c.real_z + i)},
                {load<V>(c.dual_w + i), load<V>(c.dual_x + i), load<V>(c.dual_y + i),
                 load<V>(c.dual_z + i)}};
    }
    [[nodiscard]] DualQuaternion<T> get(std::size_t i) const noexcept {
        return {{c.real_w[i], c.real_x[i], c.real_y[i], c.real_z[i]},
                {c.dual_w[i], c.dual_x[i], c.dual_y[i], c.dual_z[i]}};
    }
    [[nodiscard]] bool non_null() const noexcept { return detail::non_null(c); }
    void prefetch(std::size_t) const noexcept {}  // eight streams: left to the hardware
};
template <class T>
struct SoaOut {
    batch::Components<T> c;
    template <class V>
    DUALQUAT_INLINE void store(std::size_t i, const Pose<Quaternion<V>>& z) const noexcept {
        using simd::store;
        store(c.real_w + i, z.r.w), store(c.real_x + i, z.r.x), store(c.real_y + i, z.r.y);
        store(c.real_z + i, z.r.z), store(c.dual_w + i, z.d.w), store(c.dual_x + i, z.d.x);
        store(c.dual_y + i, z.d.y), store(c.dual_z + i, z.d.z);
    }
    void set(std::size_t i, const DualQuaternion<T>& z) const noexcept {
        c.real_w[i] = z.real.w, c.real_x[i] = z.real.x, c.real_y[i] = z.real.y;
        c.real_z[i] = z.real.z, c.dual_w[i] = z.dual.w, c.dual_x[i] = z.dual.x;
        c.dual_y[i] = z.dual.y, c.dual_z[i] = z.dual.z;
    }
    [[nodiscard]] bool non_null() const noexcept { return detail::non_null(c); }
    void prefetch(std::size_t) const noexcept {}
};

template <class In>
[[nodiscard]] bool all_unit_in(const In& a, std::size_t n) noexcept {
    for (std::size_t i = 0; i < n; ++i) {
        if (!is_unit(a.get(i))) return false;
    }
    return true;
}
template <class In>
[[nodiscard]] bool all_normalizable(const In& a, std::size_t n) noexcept {
    for (std::size_t i = 0; i < n; ++i) {
        if (!normalizable(a.get(i))) return false;
    }
    return true;
}

/// A pose of packs and the lanes to recompute with the scalar function.
template <class V>
struct LanePoses {
    Pose<Quaternion<V>> z{};
    simd::mask_t<V> fixup;
};

// ---- the operations: the kernel in lanes (the scalar function's kernel on packs), and the
// scalar function for the fixup lanes.

/// The interpolators with a power: the stages of interpolation.hpp in a row, on packs.
template <class Kernel>
struct ScrewOp {
    Kernel kernel;
    static constexpr bool screw = true;
    template <class V>
    [[nodiscard]] DUALQUAT_INLINE LanePoses<V> lanes(const Pose<Quaternion<V>>& a,
                                                     const Pose<Quaternion<V>>& b,
                                                     const V& t) const noexcept {
        const ScrewPrep<Quaternion<V>> p = screw_prepare<Kernel::with_dual>(a, b, t);
        const auto e = kernel.early(a, b, t);
        const PowerScalars<V> k = screw_scalars<Kernel::with_dual>(p, t);
        return {kernel.finish(a, b, p, k, t, e), k.outside};
    }
};
struct SclerpOp : ScrewOp<SclerpKernel> {
    template <class T>
    [[nodiscard]] DualQuaternion<T> scalar(const DualQuaternion<T>& a, const DualQuaternion<T>& b,
                                           T t) const {
        return ::dualquat::sclerp(a, b, t);
    }
};
struct SeplerpOp : ScrewOp<SeplerpKernel> {
    template <class T>
    [[nodiscard]] DualQuaternion<T> scalar(const DualQuaternion<T>& a, const DualQuaternion<T>& b,
                                           T t) const {
        return ::dualquat::seplerp(a, b, t);
    }
};
template <class T>
struct KenlerpOp : ScrewOp<KenlerpKernel<T>> {
    [[nodiscard]] DualQuaternion<T> scalar(const DualQuaternion<T>& a, const DualQuaternion<T>& b,
                                           T t) const {
        return ::dualquat::kenlerp(a, b, t, this->kernel.beta);
    }
};
struct DlbOp {
    static constexpr bool screw = false;
    template <class V>
    [[nodiscard]] DUALQUAT_INLINE LanePoses<V> lanes(const Pose<Quaternion<V>>& a,
                                                     const Pose<Quaternion<V>>& b,
                                                     const V& t) const noexcept {
        const Normalized<Quaternion<V>> n = dlb_kernel(a, b, t);
        return {{n.r, n.d}, n.outside};
    }
    template <class T>
    [[nodiscard]] DualQuaternion<T> scalar(const DualQuaternion<T>& a, const DualQuaternion<T>& b,
                                           T t) const {
        return ::dualquat::dlb(a, b, t);
    }
};

/// The lanes of a block the vector code does not cover, recomputed by the scalar function into
/// a copy before anything is stored (so the output may be one of the inputs). Out of line: rare,
/// and inlined it made the compiler route every block through the copy.
template <class V, class Scalar, class Out>
DUALQUAT_NOINLINE void store_with_fixups(const LanePoses<V>& r, const Scalar& scalar,
                                         const Out& out, std::size_t i) {
    using T = simd::value_t<V>;
    constexpr std::size_t N = simd::lane_traits<V>::size;
    DualQuaternion<T> tmp[N];
    store_poses(tmp, r.z);
    for (std::size_t j = 0; j < N; ++j) {
        if (simd::lane(r.fixup, j)) tmp[j] = scalar(j);
    }
    for (std::size_t j = 0; j < N; ++j) out.set(i + j, tmp[j]);
}

/// A block with fixup lanes of a short kernel (DLB), out of line and computed again there: with
/// the block's result passed to a function, g++ stored every component to the stack in every
/// pass (the result is read there only), which bound by memory cost more than the kernel. The
/// dispatch target's registers get a copy compiled for that target (their square root is its
/// instruction).
template <class V, class Op, class In, class Out, class TAt>
DUALQUAT_INLINE void block_with_fixups(const Op& op, const In& a, const In& b, const V& t,
                                       const TAt& t_at, const Out& out, std::size_t i) {
    store_with_fixups(
        op.lanes(a.template load<V>(i), b.template load<V>(i), t),
        [&](std::size_t j) { return op.scalar(a.get(i + j), b.get(i + j), t_at(j)); }, out, i);
}
template <class V, class Op, class In, class Out, class TAt>
DUALQUAT_NOINLINE void pair_block_with_fixups(const Op& op, const In& a, const In& b, const V& t,
                                              const TAt& t_at, const Out& out, std::size_t i) {
    block_with_fixups(op, a, b, t, t_at, out, i);
}
#if DUALQUAT_DISPATCH
template <class V, class Op, class In, class Out, class TAt>
DUALQUAT_TARGET_AVX512 DUALQUAT_NOINLINE void pair_block_with_fixups_avx512(
    const Op& op, const In& a, const In& b, const V& t, const TAt& t_at, const Out& out,
    std::size_t i) {
    block_with_fixups(op, a, b, t, t_at, out, i);
}
#endif
/// V's lanes of elements from i: the kernel, stored, or with its fixup lanes recomputed.
template <class V, class Op, class In, class Out, class TAt>
DUALQUAT_INLINE void pair_block(const Op& op, const In& a, const In& b, const V& t, const TAt& t_at,
                                const Out& out, std::size_t i) {
    const LanePoses<V> r = op.lanes(a.template load<V>(i), b.template load<V>(i), t);
    if (!simd::any(r.fixup)) {
        out.store(i, r.z);
    } else if constexpr (!Op::screw) {
#if DUALQUAT_DISPATCH
        if constexpr (simd::lane_traits<V>::register_bytes > simd::target_bytes) {
            pair_block_with_fixups_avx512(op, a, b, t, t_at, out, i);
        } else
#endif
        {
            pair_block_with_fixups(op, a, b, t, t_at, out, i);
        }
    } else {
        // The screw kernels are long: computed once (and bound by arithmetic, not memory).
        store_with_fixups(
            r, [&](std::size_t j) { return op.scalar(a.get(i + j), b.get(i + j), t_at(j)); }, out,
            i);
    }
}

/// out[i] = op(a[i], b[i], t[i]) (PerElement) or op(a[i], b[i], *t): whole packs, then the
/// remainder padded with identities (t = 0) through the same code. Inlined into pair_loop() and
/// into the dispatch target (pair_loop_avx512()), each compiling it for its own registers.
template <class V, bool PerElement, class Op, class In, class Out>
DUALQUAT_INLINE void pair_loop_body(const Op& op, const In& a, const In& b,
                                    const simd::value_t<V>* t, const Out& out, std::size_t n) {
    using T = simd::value_t<V>;
    constexpr std::size_t N = simd::lane_traits<V>::size;
    if (n == 0) return;
    const V shared = simd::splat<V>(PerElement ? T(0) : *t);
    constexpr std::size_t prefetch_distance = batch_prefetch_bytes / sizeof(DualQuaternion<T>);
    std::size_t i = 0;
    for (; i + N <= n; i += N) {
        if (i + prefetch_distance < n) {
            a.prefetch(i + prefetch_distance);
            b.prefetch(i + prefetch_distance);
            out.prefetch(i + prefetch_distance);
            if (PerElement) batch_prefetch(t + i + prefetch_distance);
        }
        const T* ti = PerElement ? t + i : t;
        const V tl = PerElement ? simd::load<V>(ti) : shared;
        pair_block(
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
        const V tl = PerElement ? simd::load<V>(pt) : shared;
        pair_block(
            op, AosIn<T>{pa}, AosIn<T>{pb}, tl, [&pt](std::size_t j) { return pt[j]; },
            AosOut<T>{po}, 0);
        for (std::size_t j = 0; j < rem; ++j) out.set(i + j, po[j]);
    }
}
template <class V, bool PerElement, class Op, class In, class Out>
void pair_loop(const Op& op, const In& a, const In& b, const simd::value_t<V>* t, const Out& out,
               std::size_t n) {
    pair_loop_body<V, PerElement>(op, a, b, t, out, n);
}

/// DLB on float pose arrays dispatches up to this many elements (8 MiB an array): up to there
/// the wide loop measured faster than the baseline's, over 10^6 elements (bound by memory)
/// slower (docs/performance.md). A bound on the arrays, not on the CPU's cache sizes.
inline constexpr std::size_t dispatch_dlb_poses_max = std::size_t{1} << 18;
/// DLB on double pose arrays with 64-byte registers runs them up to this many elements (2 MiB an
/// array), four 32-byte lanes beyond (checked_pair_loop()).
inline constexpr std::size_t wide_dlb_double_poses_max = std::size_t{1} << 15;

#if DUALQUAT_DISPATCH
// The dispatch targets: pair_loop_body() in a function compiled for a wider instruction set,
// without contraction (the baseline's bits; detail/simd.hpp), run by dispatched_pair_loop()
// where the CPU has it and limit_dispatch() allows it. AVX-512: its 32 registers, two
// interleaved for the screw kernels (as at -mavx512f). AVX2, for the CPUs without AVX-512: the
// screw kernels only, four 32-byte registers interleaved (as at -mavx2); DLB stays on the
// baseline there (an -mavx2 build's DLB measured slower than SSE2's, docs/performance.md).
// Only these functions, what they inline and the fixup block they call
// (pair_block_with_fixups_avx512) contain wider instructions (tests/abi checks that nothing else
// reachable from baseline code does).
template <bool PerElement, class Op, class In, class Out, class T>
DUALQUAT_TARGET_AVX512 DUALQUAT_NOINLINE void pair_loop_avx512(const Op& op, const In& a,
                                                               const In& b, const T* t,
                                                               const Out& out, std::size_t n) {
    using V = std::conditional_t<Op::screw, simd::Pack<T, 64, 2>, simd::Pack<T, 64, 1>>;
    pair_loop_body<V, PerElement>(op, a, b, t, out, n);
}
template <bool PerElement, class Op, class In, class Out, class T>
DUALQUAT_TARGET_AVX2 DUALQUAT_NOINLINE void pair_loop_avx2(const Op& op, const In& a, const In& b,
                                                           const T* t, const Out& out,
                                                           std::size_t n) {
    static_assert(Op::screw, "DLB is not dispatched to AVX2 (its fixup block is AVX-512's)");
    pair_loop_body<simd::Pack<T, 32, 4>, PerElement>(op, a, b, t, out, n);
}
/// A dispatch target run, where the CPU has it and the kernel gains from it; false otherwise
/// (the caller runs its own loop). DLB on double pose arrays stays on the baseline (in cache it
/// gained little, bound by memory it lost much), on float ones beyond the bound above.
template <bool PerElement, class Op, class In, class Out, class T>
bool dispatched_pair_loop(const Op& op, const In& a, const In& b, const T* t, const Out& out,
                          std::size_t n) {
    constexpr bool poses_dlb = !Op::screw && In::interleaved;
    const Dispatch target = dispatch_target();
    if constexpr (!poses_dlb || std::is_same_v<T, float>) {
        if ((!poses_dlb || n <= dispatch_dlb_poses_max) && target == Dispatch::avx512) {
            pair_loop_avx512<PerElement>(op, a, b, t, out, n);
            return true;
        }
    }
    if constexpr (Op::screw && simd::target_bytes < 32) {  // (no AVX2 loop compiled above it)
        if (target == Dispatch::avx2) {
            pair_loop_avx2<PerElement>(op, a, b, t, out, n);
            return true;
        }
    }
    return false;
}
#endif

#if DUALQUAT_SIMD
/// The interpolators with a power where a register holds two elements (double without AVX):
/// blocks of up to 64 elements in three passes of the same stages. screw_prepare per element in
/// the scalar shape (registers); atan2, sincos and the series (screw_scalars) in lanes over the
/// block's s, w, w_d, t as arrays; the kernel's finish per element. Whole poses in two-lane
/// registers keep 16 components an element live across the transcendental chain, more than the
/// registers hold. Every stage is the scalar function's, so the results are its bits.
template <bool PerElement, class Op, class In, class Out, class T>
void staged_pair_loop(const Op& op, const In& a, const In& b, const T* t, const Out& out,
                      std::size_t n) {
    using Q = ScalarShape<T>;
    using V = simd::Pack<T, 16, 8>;
    using Kernel = decltype(op.kernel);
    constexpr bool with_dual = Kernel::with_dual;
    constexpr std::size_t N = V::size;
    constexpr std::size_t block = 64;
    static_assert(block % N == 0);
    alignas(64) T s[block], w[block], wd[block], tt[block], c[block], S[block], g[block];
    alignas(64) T phi[Kernel::with_phi ? block : 1], sin_tp[Kernel::with_phi ? block : 1];
    bool fix[block];  // written only where any_fix[j / N]
    bool any_fix[block / N];
    for (std::size_t i0 = 0; i0 < n; i0 += block) {
        const std::size_t m = n - i0 < block ? n - i0 : block;
        for (std::size_t j = 0; j < m; ++j) {
            tt[j] = PerElement ? t[i0 + j] : *t;
            const ScrewPrep<Q> p = screw_prepare<with_dual>(scalar_pose(a.get(i0 + j)),
                                                            scalar_pose(b.get(i0 + j)), tt[j]);
            s[j] = p.s;
            w[j] = to_lanes<Q>(p.w);
            wd[j] = p.wd;
        }
        const std::size_t padded = (m + N - 1) / N * N;
        for (std::size_t j = m; j < padded; ++j) {  // identity pairs: s = 0, w = 1
            s[j] = T(0), w[j] = T(1), wd[j] = T(0), tt[j] = T(0);
        }
        for (std::size_t j = 0; j < padded; j += N) {
            using simd::load;
            const V wj = load<V>(w + j);
            PowerScalars<V> k = power_scalars<with_dual>(load<V>(s + j), simd::abs(wj),
                                                         load<V>(wd + j), load<V>(tt + j));
            simd::store(c + j, k.c);
            simd::store(S + j, simd::negate_where(wj < T(0), k.S));  // as screw_scalars
            simd::store(g + j, k.g);
            if constexpr (Kernel::with_phi) {
                simd::store(phi + j, k.phi);
                simd::store(sin_tp + j, k.sin_tp);
            }
            any_fix[j / N] = simd::any(k.outside);
            if (any_fix[j / N]) {
                for (std::size_t l = 0; l < N; ++l) fix[j + l] = simd::lane(k.outside, l);
            }
        }
        for (std::size_t j = 0; j < m; ++j) {
            const std::size_t i = i0 + j;
            if (any_fix[j / N] && fix[j]) {
                out.set(i, op.scalar(a.get(i), b.get(i), tt[j]));
                continue;
            }
            const Pose<Q> ra = scalar_pose(a.get(i));
            const Pose<Q> rb = scalar_pose(b.get(i));
            const shape_scalar_t<Q> wj = from_lanes<Q>(w[j]);
            const ScrewPrep<Q> p{wj, screw_q1(ra, rb, wj, tt[j]), s[j], wd[j]};  // screw_prepare's
            const PowerScalars<T> k{c[j],
                                    S[j],
                                    g[j],
                                    false,
                                    Kernel::with_phi ? phi[j] : T(0),
                                    Kernel::with_phi ? sin_tp[j] : T(0)};
            out.set(i, to_dual_quaternion(
                           op.kernel.finish(ra, rb, p, k, tt[j], op.kernel.early(ra, rb, tt[j]))));
        }
    }
}
#endif

/// The preconditions of the pair functions (checked for every element before anything is
/// written), then the loop for Op and the register width. `name` is the public function's.
template <bool PerElement, class Op, class In, class Out, class T>
void checked_pair_loop(const char* name, const Op& op, const In& a, const In& b, const T* t,
                       const Out& out, std::size_t n) {
    DUALQUAT_ASSERT(n == 0 || (a.non_null() && b.non_null() && out.non_null() && t != nullptr),
                    (std::string(name) + ": null pointer").c_str());
    DUALQUAT_ASSERT(all_unit_in(a, n) && all_unit_in(b, n),
                    (std::string(name) + ": inputs must be unit; normalize() them").c_str());
#if DUALQUAT_DISPATCH
    // First: on a CPU with AVX-512 the dispatched loop takes the screw interpolators (both
    // layouts) and DLB (but on double pose arrays and long float ones), so the loops below run
    // there only for those, and on every other CPU or build.
    if (dispatched_pair_loop<PerElement>(op, a, b, t, out, n)) {
        return;
    }
#endif
#if DUALQUAT_SIMD
    // Two lanes a register (double below AVX) and poses in memory one after the other: the
    // transposition into packs would cost what the two lanes save, so the screw interpolators
    // run in stages and DLB in the scalar shape. Component arrays load a pack with one load:
    // they take the packs (the benchmark's sclerp/soa and dlb/soa rows).
    if constexpr (simd::register_bytes / sizeof(T) <= 2 && In::interleaved) {
        if constexpr (Op::screw) {
            staged_pair_loop<PerElement>(op, a, b, t, out, n);
        } else {
            for (std::size_t i = 0; i < n; ++i) {
                out.set(i, dlb_scalar(a.get(i), b.get(i), PerElement ? t[i] : *t));
            }
        }
        return;
    }
#endif
#if DUALQUAT_SIMD
    // DLB on double pose arrays beyond the bound, with 64-byte registers (a -mavx512f build):
    // bound by memory, the loop of eight lanes measured slower than the scalar loop and the loop
    // of four 32-byte lanes faster; in cache the eight lanes are the faster
    // (docs/performance.md).
    if constexpr (!Op::screw && In::interleaved && std::is_same_v<T, double> &&
                  simd::register_bytes == 64) {
        if (n > wide_dlb_double_poses_max) {
            pair_loop<simd::Pack<T, 32, 1>, PerElement>(op, a, b, t, out, n);
            return;
        }
    }
#endif
    using V = std::conditional_t<Op::screw, LongLanes<T>, ShortLanes<T>>;
    pair_loop<V, PerElement>(op, a, b, t, out, n);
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

template <class V, class In, class Out>
DUALQUAT_INLINE void normalize_block(const In& in, const Out& out, std::size_t i) {
    const Pose<Quaternion<V>> z = in.template load<V>(i);
    const Normalized<Quaternion<V>> n = normalize_kernel(z.r, z.d);
    const LanePoses<V> r = {{n.r, n.d}, n.outside};
    if (!simd::any(r.fixup)) {
        out.store(i, r.z);
    } else {
        // The out-of-line call gets a copy: with r's own address taken g++ kept r in memory on
        // the common path too (two stores of every component for every pack). pair_block()
        // computes DLB's block again out of line instead (pair_block_with_fixups), which here
        // measured slower; the copy there made the double loop on component arrays slower.
        const LanePoses<V> cold = r;
        store_with_fixups(
            cold, [&](std::size_t j) { return ::dualquat::normalize(in.get(i + j)); }, out, i);
    }
}

template <class V, class In, class Out>
void normalize_loop(const In& in, const Out& out, std::size_t n) {
    using T = simd::value_t<V>;
    constexpr std::size_t N = simd::lane_traits<V>::size;
    constexpr std::size_t prefetch_distance = batch_prefetch_bytes / sizeof(DualQuaternion<T>);
    std::size_t i = 0;
    for (; i + N <= n; i += N) {
        if (i + prefetch_distance < n) {
            in.prefetch(i + prefetch_distance);
            out.prefetch(i + prefetch_distance);
        }
        normalize_block<V>(in, out, i);
    }
    if (i < n) {
        const std::size_t rem = n - i;
        DualQuaternion<T> pin[N];
        DualQuaternion<T> pout[N];
        for (std::size_t j = 0; j < N; ++j) {
            pin[j] = j < rem ? in.get(i + j) : DualQuaternion<T>::identity();
        }
        normalize_block<V>(AosIn<T>{pin}, AosOut<T>{pout}, 0);
        for (std::size_t j = 0; j < rem; ++j) out.set(i + j, pout[j]);
    }
}

/// transform_point (conversions.hpp) on packs: point i through pose(i). Inlined into its two
/// callers, so that the one pose of the first is a local there (no store to out can alias it).
/// That caller keeps it as one element and splats it in pose_at: the splat is hoisted out of the
/// loop, where a splatted pose kept for the remainder was stored to the stack in every pass.
template <class V, class PoseAt, class T>
DUALQUAT_INLINE void transform_loop(const PoseAt& pose_at, const Vector3<T>* p, Vector3<T>* out,
                                    std::size_t n) {
    constexpr std::size_t N = simd::lane_traits<V>::size;
    std::size_t i = 0;
    for (; i + N <= n; i += N) {
        store_points(out + i, ::dualquat::transform_point(pose_at(i), load_points<V>(p + i)));
    }
    if (i < n) {
        const std::size_t rem = n - i;
        Vector3<T> pin[N];
        Vector3<T> pout[N];
        for (std::size_t j = 0; j < N; ++j) pin[j] = j < rem ? p[i + j] : Vector3<T>{};
        store_points(pout, ::dualquat::transform_point(pose_at(i, rem), load_points<V>(pin)));
        std::memcpy(static_cast<void*>(out + i), pout, rem * sizeof(Vector3<T>));
    }
}

/// A pose with one element in every lane.
template <class V, class T>
[[nodiscard]] DUALQUAT_INLINE DualQuaternion<V> splat_pose(const DualQuaternion<T>& z) noexcept {
    using simd::splat;
    return {{splat<V>(z.real.w), splat<V>(z.real.x), splat<V>(z.real.y), splat<V>(z.real.z)},
            {splat<V>(z.dual.w), splat<V>(z.dual.x), splat<V>(z.dual.y), splat<V>(z.dual.z)}};
}

/// The poses from element i in V's lanes (rem < size: the first rem, identities after).
template <class V, class T>
struct PosesAt {
    const DualQuaternion<T>* pose;
    [[nodiscard]] DUALQUAT_INLINE DualQuaternion<V> operator()(std::size_t i) const noexcept {
        return load_poses<V, DualQuaternion<V>>(pose + i);
    }
    [[nodiscard]] DualQuaternion<V> operator()(std::size_t i, std::size_t rem) const noexcept {
        constexpr std::size_t N = simd::lane_traits<V>::size;
        DualQuaternion<T> q[N];
        for (std::size_t j = 0; j < N; ++j) {
            q[j] = j < rem ? pose[i + j] : DualQuaternion<T>::identity();
        }
        return load_poses<V, DualQuaternion<V>>(q);
    }
};

}  // namespace DUALQUAT_ABI
}  // namespace detail

namespace batch {
inline namespace DUALQUAT_ABI {

/// @brief The registers the screw kernels (sclerp, seplerp, kenlerp) of this translation unit's
/// configuration run on this CPU now: where they dispatch at run time (DUALQUAT_DISPATCH,
/// config.hpp), "avx512" on a CPU with AVX-512 and "avx2" on one with AVX2 (as far as
/// limit_dispatch() allows); else the compile-time instruction set's: "avx512", "avx", "sse2",
/// or "scalar" (no vector registers). DLB runs on AVX-512 with them (on component arrays, and on
/// float pose arrays up to 2^18 elements), on AVX2 CPUs on the baseline's. For logs and bug
/// reports.
[[nodiscard]] inline const char* registers() noexcept {
#if DUALQUAT_DISPATCH
    switch (::dualquat::detail::dispatch_target()) {
        case Dispatch::avx512:
            return "avx512";
        case Dispatch::avx2:
            return "avx2";
        case Dispatch::baseline:
            break;
    }
#endif
#if DUALQUAT_SIMD
    return ::dualquat::detail::simd::register_bytes == 64   ? "avx512"
           : ::dualquat::detail::simd::register_bytes == 32 ? "avx"
                                                            : "sse2";
#else
    return "scalar";
#endif
}

/// @brief out[i] = sclerp(a[i], b[i], t[i]) for i < n (interpolation.hpp), vectorized.
/// @pre a[i], b[i] unit; the arrays valid for n elements; out == a, out == b or no overlap.
template <class T>
void sclerp(const DualQuaternion<T>* a, const DualQuaternion<T>* b, const T* t,
            DualQuaternion<T>* out, std::size_t n) {
    ::dualquat::detail::pairs<true>("batch::sclerp", ::dualquat::detail::SclerpOp{}, a, b, t, out,
                                    n);
}
/// @brief out[i] = sclerp(a[i], b[i], t) for i < n: one t for the whole batch.
template <class T>
void sclerp(const DualQuaternion<T>* a, const DualQuaternion<T>* b, scalar_t<T> t,
            DualQuaternion<T>* out, std::size_t n) {
    const T shared = t;
    ::dualquat::detail::pairs<false>("batch::sclerp", ::dualquat::detail::SclerpOp{}, a, b, &shared,
                                     out, n);
}
/// @brief sclerp on eight component arrays (batch::Components), t per element.
template <class T>
void sclerp(::dualquat::detail::type_identity_t<Components<const T>> a,
            ::dualquat::detail::type_identity_t<Components<const T>> b, const T* t,
            Components<T> out, std::size_t n) {
    ::dualquat::detail::pairs<true>("batch::sclerp", ::dualquat::detail::SclerpOp{}, a, b, t, out,
                                    n);
}
/// @brief sclerp on eight component arrays, one t for the batch.
template <class T>
void sclerp(::dualquat::detail::type_identity_t<Components<const T>> a,
            ::dualquat::detail::type_identity_t<Components<const T>> b, scalar_t<T> t,
            Components<T> out, std::size_t n) {
    const T shared = t;
    ::dualquat::detail::pairs<false>("batch::sclerp", ::dualquat::detail::SclerpOp{}, a, b, &shared,
                                     out, n);
}

/// @brief out[i] = seplerp(a[i], b[i], t[i]) for i < n.
/// @pre as for batch::sclerp.
template <class T>
void seplerp(const DualQuaternion<T>* a, const DualQuaternion<T>* b, const T* t,
             DualQuaternion<T>* out, std::size_t n) {
    ::dualquat::detail::pairs<true>("batch::seplerp", ::dualquat::detail::SeplerpOp{}, a, b, t, out,
                                    n);
}
/// @brief out[i] = seplerp(a[i], b[i], t) for i < n.
template <class T>
void seplerp(const DualQuaternion<T>* a, const DualQuaternion<T>* b, scalar_t<T> t,
             DualQuaternion<T>* out, std::size_t n) {
    const T shared = t;
    ::dualquat::detail::pairs<false>("batch::seplerp", ::dualquat::detail::SeplerpOp{}, a, b,
                                     &shared, out, n);
}
/// @brief seplerp on eight component arrays, t per element.
template <class T>
void seplerp(::dualquat::detail::type_identity_t<Components<const T>> a,
             ::dualquat::detail::type_identity_t<Components<const T>> b, const T* t,
             Components<T> out, std::size_t n) {
    ::dualquat::detail::pairs<true>("batch::seplerp", ::dualquat::detail::SeplerpOp{}, a, b, t, out,
                                    n);
}
/// @brief seplerp on eight component arrays, one t for the batch.
template <class T>
void seplerp(::dualquat::detail::type_identity_t<Components<const T>> a,
             ::dualquat::detail::type_identity_t<Components<const T>> b, scalar_t<T> t,
             Components<T> out, std::size_t n) {
    const T shared = t;
    ::dualquat::detail::pairs<false>("batch::seplerp", ::dualquat::detail::SeplerpOp{}, a, b,
                                     &shared, out, n);
}

/// @brief out[i] = dlb(a[i], b[i], t[i]) for i < n.
/// @pre as for batch::sclerp.
template <class T>
void dlb(const DualQuaternion<T>* a, const DualQuaternion<T>* b, const T* t, DualQuaternion<T>* out,
         std::size_t n) {
    ::dualquat::detail::pairs<true>("batch::dlb", ::dualquat::detail::DlbOp{}, a, b, t, out, n);
}
/// @brief out[i] = dlb(a[i], b[i], t) for i < n.
template <class T>
void dlb(const DualQuaternion<T>* a, const DualQuaternion<T>* b, scalar_t<T> t,
         DualQuaternion<T>* out, std::size_t n) {
    const T shared = t;
    ::dualquat::detail::pairs<false>("batch::dlb", ::dualquat::detail::DlbOp{}, a, b, &shared, out,
                                     n);
}
/// @brief dlb on eight component arrays, t per element.
template <class T>
void dlb(::dualquat::detail::type_identity_t<Components<const T>> a,
         ::dualquat::detail::type_identity_t<Components<const T>> b, const T* t, Components<T> out,
         std::size_t n) {
    ::dualquat::detail::pairs<true>("batch::dlb", ::dualquat::detail::DlbOp{}, a, b, t, out, n);
}
/// @brief dlb on eight component arrays, one t for the batch.
template <class T>
void dlb(::dualquat::detail::type_identity_t<Components<const T>> a,
         ::dualquat::detail::type_identity_t<Components<const T>> b, scalar_t<T> t,
         Components<T> out, std::size_t n) {
    const T shared = t;
    ::dualquat::detail::pairs<false>("batch::dlb", ::dualquat::detail::DlbOp{}, a, b, &shared, out,
                                     n);
}

/// @brief out[i] = kenlerp(a[i], b[i], t[i], beta) for i < n (one beta for the batch).
/// @pre as for batch::sclerp.
template <class T>
void kenlerp(const DualQuaternion<T>* a, const DualQuaternion<T>* b, const T* t, scalar_t<T> beta,
             DualQuaternion<T>* out, std::size_t n) {
    ::dualquat::detail::pairs<true>(
        "batch::kenlerp", ::dualquat::detail::KenlerpOp<T>{{{{}, T(beta)}}}, a, b, t, out, n);
}
/// @brief out[i] = kenlerp(a[i], b[i], t, beta) for i < n.
template <class T>
void kenlerp(const DualQuaternion<T>* a, const DualQuaternion<T>* b, scalar_t<T> t,
             scalar_t<T> beta, DualQuaternion<T>* out, std::size_t n) {
    const T shared = t;
    ::dualquat::detail::pairs<false>(
        "batch::kenlerp", ::dualquat::detail::KenlerpOp<T>{{{{}, T(beta)}}}, a, b, &shared, out, n);
}
/// @brief kenlerp on eight component arrays, t per element.
template <class T>
void kenlerp(::dualquat::detail::type_identity_t<Components<const T>> a,
             ::dualquat::detail::type_identity_t<Components<const T>> b, const T* t,
             scalar_t<T> beta, Components<T> out, std::size_t n) {
    ::dualquat::detail::pairs<true>(
        "batch::kenlerp", ::dualquat::detail::KenlerpOp<T>{{{{}, T(beta)}}}, a, b, t, out, n);
}
/// @brief kenlerp on eight component arrays, one t for the batch.
template <class T>
void kenlerp(::dualquat::detail::type_identity_t<Components<const T>> a,
             ::dualquat::detail::type_identity_t<Components<const T>> b, scalar_t<T> t,
             scalar_t<T> beta, Components<T> out, std::size_t n) {
    const T shared = t;
    ::dualquat::detail::pairs<false>(
        "batch::kenlerp", ::dualquat::detail::KenlerpOp<T>{{{{}, T(beta)}}}, a, b, &shared, out, n);
}

/// @brief out[i] = normalize(in[i]) for i < n (dual_quaternion.hpp).
/// @pre in[i].real != 0 and finite (checks off: all-NaN there, as normalize()); out == in or no
/// overlap.
template <class T>
void normalize(const DualQuaternion<T>* in, DualQuaternion<T>* out, std::size_t n) {
    DUALQUAT_ASSERT(n == 0 || (in && out), "batch::normalize: null pointer");
    DUALQUAT_ASSERT(::dualquat::detail::all_normalizable(::dualquat::detail::AosIn<T>{in}, n),
                    "batch::normalize: a real part is zero or not finite; "
                    "use try_normalize() for data that may be degenerate");
    ::dualquat::detail::normalize_loop<::dualquat::detail::ShortLanes<T>>(
        ::dualquat::detail::AosIn<T>{in}, ::dualquat::detail::AosOut<T>{out}, n);
}
/// @brief normalize on eight component arrays.
template <class T>
void normalize(::dualquat::detail::type_identity_t<Components<const T>> in, Components<T> out,
               std::size_t n) {
    DUALQUAT_ASSERT(
        n == 0 || (::dualquat::detail::non_null(in) && ::dualquat::detail::non_null(out)),
        "batch::normalize: null pointer");
    DUALQUAT_ASSERT(::dualquat::detail::all_normalizable(::dualquat::detail::SoaIn<T>{in}, n),
                    "batch::normalize: a real part is zero or not finite; "
                    "use try_normalize() for data that may be degenerate");
    ::dualquat::detail::normalize_loop<::dualquat::detail::ShortLanes<T>>(
        ::dualquat::detail::SoaIn<T>{in}, ::dualquat::detail::SoaOut<T>{out}, n);
}

/// @brief out[i] = transform_point(pose, p[i]) = R p[i] + t for i < n: many points, one pose.
/// @pre pose unit (as transform_point(); not checked); out == p or no overlap.
template <class T>
void transform_point(const DualQuaternion<T>& pose, const Vector3<T>* p, Vector3<T>* out,
                     std::size_t n) {
    DUALQUAT_ASSERT(n == 0 || (p && out), "batch::transform_point: null pointer");
    using V = ::dualquat::detail::ShortLanes<T>;
    const DualQuaternion<T> z = pose;  // a local: no store to out can change it
    ::dualquat::detail::transform_loop<V>(
        [&z](std::size_t, std::size_t = 0) noexcept {
            return ::dualquat::detail::splat_pose<V>(z);  // hoisted out of the loop
        },
        p, out, n);
}

/// @brief out[i] = transform_point(pose[i], p[i]) for i < n: one pose per point.
/// @pre pose[i] unit (not checked); out == p or no overlap.
template <class T>
void transform_point(const DualQuaternion<T>* pose, const Vector3<T>* p, Vector3<T>* out,
                     std::size_t n) {
    DUALQUAT_ASSERT(n == 0 || (pose && p && out), "batch::transform_point: null pointer");
    ::dualquat::detail::transform_loop<::dualquat::detail::ShortLanes<T>>(
        ::dualquat::detail::PosesAt<::dualquat::detail::ShortLanes<T>, T>{pose}, p, out, n);
}

}  // namespace DUALQUAT_ABI
}  // namespace batch

}  // namespace dualquat

#endif  // DUALQUAT_BATCH_HPP
