#ifndef DUALQUAT_SKINNING_HPP
#define DUALQUAT_SKINNING_HPP

/// @file
/// @brief Batch skinning kernels: dual-quaternion skinning (DQS, Kavan et al.), the same with
/// scaled bones (Kavan's two-phase method) and linear blend skinning (LBS, the speed floor and
/// the comparison), over meshes laid out as glTF or an engine has them: k = 1..8 influences per
/// vertex as uint8/uint16/uint32 indices and weights, every stream with its own byte stride.
///
/// ```cpp
/// namespace db = dualquat::batch;
/// // glTF: POSITION, NORMAL (float3, tightly packed), JOINTS_0 (uint8 x4), WEIGHTS_0 (float x4)
/// const db::Influences<std::uint8_t, float> inf{joints, 4, weights, 16, 4};
/// const db::SkinInput<float> in{{positions, 12}, {normals, 12}, {}};
/// const db::SkinOutput<float> out{{skinned, 12}, {skinned_normals, 12}, {}};
/// db::skin_dq(palette, inf, in, out, bone_count, vertex_count);   // palette: DualQuaternionf
/// db::skin_lbs(matrices, inf, in, out, bone_count, vertex_count); // Matrix3x4 or 4x4 palette
/// ```
///
/// Reference: docs/math.md §6 (the per-vertex blend and its cheap normalization), §8.1 (the
/// pivot) and §9 (bones with scale). Kavan, Collins, Žára, O'Sullivan, "Geometric Skinning with
/// Approximate Dual Quaternion Blending", ACM TOG 27(4), 2008, §4 (DLB) and §5.1 (non-rigid
/// joint transformations: the two-phase method).

#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <limits>
#include <optional>
#include <string>
#include <type_traits>
#include <utility>

#include <dualquat/blend.hpp>
#include <dualquat/config.hpp>
#include <dualquat/conversions.hpp>
#include <dualquat/detail/simd.hpp>
#include <dualquat/dispatch.hpp>
#include <dualquat/dual_quaternion.hpp>
#include <dualquat/expected.hpp>
#include <dualquat/quaternion.hpp>
#include <dualquat/vector3.hpp>

namespace dualquat::batch {

/// A 3x4 affine matrix [A | t], row-major: x' = A x + t with x'_i = m[4 i] x + m[4 i + 1] y +
/// m[4 i + 2] z + m[4 i + 3]. (A 4x4 palette uses the column-major std::array<T, 16> of
/// to_matrix() and glm::mat4.)
template <class T>
using Matrix3x4 = std::array<T, 12>;

/// A 3x3 matrix, column-major: element (row i, column j) is m[3 j + i].
template <class T>
using Matrix3x3 = std::array<T, 9>;

/// Read-only 3-vectors: vertex i's (x, y, z) at byte offset i * stride from data (data and
/// stride aligned to alignof(T), as glTF's accessors are). data == nullptr: the stream is absent
/// (normals and tangents are optional).
template <class T>
struct Vec3Stream {
    const T* data = nullptr;             ///< the first vertex's x; nullptr: absent
    std::size_t stride = 3 * sizeof(T);  ///< bytes from one vertex to the next
};

/// Writable 3-vectors, laid out as Vec3Stream. Only (x, y, z) are written: the w of a glTF
/// tangent (its handedness, unchanged by a rotation) stays as it is.
template <class T>
struct Vec3Out {
    T* data = nullptr;                   ///< the first vertex's x; nullptr: not written
    std::size_t stride = 3 * sizeof(T);  ///< bytes from one vertex to the next
};

/// k influences per vertex: vertex i's bone indices are k consecutive I at byte offset
/// i * index_stride from indices, its weights k consecutive T at byte offset i * weight_stride
/// from weights (glTF: JOINTS_0 and WEIGHTS_0 with k = 4; ozz-animation's layout with k fixed
/// per call).
template <class I, class T>
struct Influences {
    static_assert(std::is_same_v<I, std::uint8_t> || std::is_same_v<I, std::uint16_t> ||
                      std::is_same_v<I, std::uint32_t>,
                  "bone indices are uint8, uint16 or uint32");
    const I* indices = nullptr;     ///< vertex 0's k bone indices
    std::size_t index_stride = 0;   ///< bytes; k * sizeof(I) when tightly packed
    const T* weights = nullptr;     ///< vertex 0's k weights
    std::size_t weight_stride = 0;  ///< bytes; k * sizeof(T) when tightly packed
    std::size_t k = 4;              ///< influences per vertex, 1..8
};

/// The rest-pose vertex streams; normals and tangents may be absent.
template <class T>
struct SkinInput {
    Vec3Stream<T> positions;  ///< required
    Vec3Stream<T> normals;    ///< optional (unit vectors)
    Vec3Stream<T> tangents;   ///< optional
};

/// The skinned vertex streams; an output is written where both it and its input are present.
/// An output may be its own input (same data and stride: skinning in place).
template <class T>
struct SkinOutput {
    Vec3Out<T> positions;  ///< required
    Vec3Out<T> normals;    ///< written where present in both
    Vec3Out<T> tangents;   ///< written where present in both
};

/// The most influences a vertex may have.
inline constexpr std::size_t max_influences = 8;

namespace detail {
inline namespace DUALQUAT_ABI {

using dualquat::detail::accumulate;
using dualquat::detail::hemisphere_weight;
using dualquat::detail::weighted;

// Strided access: vertex i's element at byte offset i * stride, read and written as T (the
// streams' bases and strides are multiples of alignof(T), as glTF requires of its accessors).
template <class T>
[[nodiscard]] DUALQUAT_INLINE const unsigned char* bytes(const T* p) noexcept {
    return static_cast<const unsigned char*>(static_cast<const void*>(p));
}
template <class T>
[[nodiscard]] DUALQUAT_INLINE const T* element(const T* base, std::size_t stride,
                                               std::size_t i) noexcept {
    return static_cast<const T*>(static_cast<const void*>(bytes(base) + i * stride));
}
template <class T>
[[nodiscard]] DUALQUAT_INLINE T* element(T* base, std::size_t stride, std::size_t i) noexcept {
    return static_cast<T*>(
        static_cast<void*>(static_cast<unsigned char*>(static_cast<void*>(base)) + i * stride));
}
template <class T>
[[nodiscard]] DUALQUAT_INLINE Vector3<T> load3(const Vec3Stream<T>& s, std::size_t i) noexcept {
    const T* v = element(s.data, s.stride, i);
    return {v[0], v[1], v[2]};
}
template <class T>
DUALQUAT_INLINE void store3(const Vec3Out<T>& s, std::size_t i, const Vector3<T>& x) noexcept {
    T* v = element(s.data, s.stride, i);
    v[0] = x.x;
    v[1] = x.y;
    v[2] = x.z;
}

// Loops over the K influences and the matrix elements, unrolled completely: the per-influence
// arrays are then indexed by constants only and stay in registers (GCC -O2 unrolls none of them
// by itself, and a blended matrix accumulated in memory costs a store-to-load chain per term).
/// @cond INTERNAL
#if defined(__GNUC__) || defined(__clang__)
#define DUALQUAT_SKIN_UNROLL _Pragma("GCC unroll 16")
#else
#define DUALQUAT_SKIN_UNROLL
#endif
/// @endcond

/// What one call transforms, per vertex.
struct Present {
    bool normals, tangents;
};
template <class T>
[[nodiscard]] Present present(const SkinInput<T>& in, const SkinOutput<T>& out) noexcept {
    return {in.normals.data != nullptr && out.normals.data != nullptr,
            in.tangents.data != nullptr && out.tangents.data != nullptr};
}

template <class I, class T>
void check_call(const void* palette, const Influences<I, T>& inf, const SkinInput<T>& in,
                const SkinOutput<T>& out, std::size_t bones, std::size_t n) {
    (void)palette;
    (void)inf;
    (void)in;
    (void)out;
    (void)bones;
    DUALQUAT_ASSERT(n == 0 || (palette != nullptr && bones > 0),
                    "batch::skin: an empty palette for a non-empty mesh");
    DUALQUAT_ASSERT(n == 0 || (inf.indices != nullptr && inf.weights != nullptr),
                    "batch::skin: null influence pointers");
    DUALQUAT_ASSERT(inf.k >= 1 && inf.k <= max_influences,
                    "batch::skin: k influences per vertex must be 1..8");
    DUALQUAT_ASSERT(n == 0 || (in.positions.data != nullptr && out.positions.data != nullptr),
                    "batch::skin: positions in and out are required");
}

/// Calls f(std::integral_constant<std::size_t, K>) for the runtime k (1..8): the loops over
/// influences are unrolled per K. k outside 1..8 (checks off) does nothing.
template <class F, std::size_t... J>
DUALQUAT_INLINE void with_k(std::size_t k, const F& f, std::index_sequence<J...> /*0..7*/) {
    static_cast<void>(
        ((k == J + 1 ? (f(std::integral_constant<std::size_t, J + 1>{}), true) : false) || ...));
}
template <class F>
DUALQUAT_INLINE void with_k(std::size_t k, const F& f) {
    with_k(k, f, std::make_index_sequence<max_influences>{});
}

/// The body of every public skinning function: the preconditions, nothing to do for n = 0 or
/// no bones, then loop(std::integral_constant<std::size_t, k>) for the influences' k.
template <class P, class I, class T, class F>
void skin_call(const P* palette, const Influences<I, T>& influences, const SkinInput<T>& in,
               const SkinOutput<T>& out, std::size_t bones, std::size_t n, const F& loop) {
    check_call(palette, influences, in, out, bones, n);
    if (n == 0 || bones == 0) {
        return;
    }
    with_k(influences.k, loop);
}

// ---- a block of L vertices: their influences, one array per influence, lane l for vertex i + l
// (L = 1: one vertex; L > 1: one vertex per lane of a SIMD pack).

/// The block's influences: bone indices (so that with checks off a bad index reads a wrong bone,
/// never outside the palette: one vertex's clamped, a block's read from the mesh once
/// in_palette() found them all inside), weights, and, for the kernels that need
/// them (DQS, not LBS), the pivot (the first influence of the largest weight, docs/math.md §8.1:
/// |b_r| >= max w_j) and the sum of the weights. A is the lane type: lane l of a value belongs
/// to vertex i + l.
template <std::size_t K, std::size_t L, class A, class I>
struct BlockInfluences {
    std::uint32_t clamped[K];  ///< one vertex: its bone indices, clamped
    const I* indices;          ///< blocks: the first vertex's, each < bones (in_palette())
    std::size_t index_stride;  ///< blocks
    const ::dualquat::detail::simd::value_t<A>* weights;  ///< blocks: the first vertex's
    std::size_t weight_stride;                            ///< blocks
    std::uint32_t pivot_bone[L];                          ///< one vertex and double blocks
    /// The bone index of lane l's influence j (a block's read from the mesh where it is used:
    /// copied into the block, they would be stored and loaded again).
    [[nodiscard]] DUALQUAT_INLINE std::uint32_t bone(std::size_t j, std::size_t l) const noexcept {
        if constexpr (L == 1) {
            return clamped[j];
        } else {
            return static_cast<std::uint32_t>(element(indices, index_stride, l)[j]);
        }
    }
    A w[K];     ///< blocks: 1 for the pivot, 0 for the others where one_bone()
    A pivot_j;  ///< blocks: the pivot's influence j in each lane (as a value)
    A pivot_w;
    A total;
    /// Blocks: the lanes whose pivot is influence J (a constant: see load_influences()).
    template <std::size_t J>
    [[nodiscard]] DUALQUAT_INLINE auto pivot_is(
        std::integral_constant<std::size_t, J> /*j*/) const noexcept {
        namespace simd = ::dualquat::detail::simd;
        const A jj = simd::splat<A>(simd::value_t<A>(J));
        return simd::mask_and(pivot_j <= jj, pivot_j >= jj);
    }
    /// Float blocks select the pivot's bone among the influences' by pivot_j (BlockBones);
    /// one vertex and double blocks, whose bones are gathered element by element, read
    /// pivot_bone.
    static constexpr bool selects_pivot =
        !std::is_floating_point_v<A> && std::is_same_v<::dualquat::detail::simd::value_t<A>, float>;
};

/// Where a vertex has one effective bone: the pivot's weight is the whole sum (every other weight
/// 0, or below rounding against it). A mask in lanes, a bool for one vertex. load_influences()
/// gives such a vertex weight 1 for its pivot and 0 for the other influences, so that its blend
/// is the bone itself (1 z_p + 0 z_j: z_p exactly, but that an exact zero of z_p may come out as
/// the other zero), with no fetch or select of the whole pivot.
template <class A>
[[nodiscard]] DUALQUAT_INLINE auto one_bone(const A& total, const A& pivot_w) noexcept {
    namespace simd = ::dualquat::detail::simd;
    return simd::mask_and(total <= pivot_w, total >= pivot_w);
}

/// The index clamped into the palette (bones - 1 for one beyond it: with checks off a bad index
/// reads a wrong bone, never outside the palette).
template <class I>
[[nodiscard]] DUALQUAT_INLINE std::uint32_t clamp_bone(I index, std::size_t bones) {
    const auto b = static_cast<std::size_t>(index);
    DUALQUAT_ASSERT(b < bones,
                    "batch::skin: a bone index is outside the palette; check the "
                    "mesh with batch::try_check_influences()");
    // Fits: b and bones - 1 are at most the largest I, a 32-bit type or narrower.
    return static_cast<std::uint32_t>(b < bones ? b : bones - 1);
}

/// One vertex (L = 1). With Pivot, the pivot by integer masks, without a branch: the weights'
/// order is data, and a mispredicted branch a vertex costs more than the rest of this
/// bookkeeping (GCC turns a float comparison here into one). For weights >= 0 (the
/// precondition) the order of their bits with the sign cleared is their order, -0 = +0. One
/// effective bone: its weights as one_bone() says, as in a block.
template <bool Pivot, std::size_t K, class I, class T>
DUALQUAT_INLINE void load_influences(const Influences<I, T>& inf, std::size_t i, std::size_t bones,
                                     BlockInfluences<K, 1, T, I>& v) {
    const I* idx = element(inf.indices, inf.index_stride, i);
    const T* w = element(inf.weights, inf.weight_stride, i);
    using Bits = ::dualquat::detail::simd::bits_t<T>;
    constexpr Bits magnitude = ~(Bits{1} << (8 * sizeof(T) - 1));
    std::uint32_t pivot = 0, pivot_j = 0;  // the pivot's bone and its influence
    Bits pivot_bits = 0;
    T total{};
    DUALQUAT_SKIN_UNROLL
    for (std::size_t j = 0; j < K; ++j) {
        const std::uint32_t b = clamp_bone(idx[j], bones);
        const T wj = w[j];
        v.clamped[j] = b;
        v.w[j] = wj;
        if constexpr (Pivot) {
            const Bits wb = __builtin_bit_cast(Bits, wj) & magnitude;
            const Bits larger = Bits{0} - static_cast<Bits>(j == 0 || wb > pivot_bits);
            pivot ^= (pivot ^ b) & static_cast<std::uint32_t>(larger);
            pivot_j ^=
                (pivot_j ^ static_cast<std::uint32_t>(j)) & static_cast<std::uint32_t>(larger);
            pivot_bits ^= (pivot_bits ^ wb) & larger;
            total = j == 0 ? wj : total + wj;
        }
    }
    if constexpr (Pivot) {
        v.pivot_bone[0] = pivot;
        v.pivot_w = __builtin_bit_cast(T, pivot_bits);
        v.total = total;
        const bool single = one_bone(total, v.pivot_w);
        DUALQUAT_SKIN_UNROLL
        for (std::size_t j = 0; j < K; ++j) {
            v.w[j] = single ? (j == pivot_j ? T(1) : T(0)) : v.w[j];
        }
    }
}

/// The 3x4 that a column-major 4x4 ends in (its last row ignored): element 4 r + c of the 3x4 is
/// element 4 c + r of the 4x4.
template <class A>
[[nodiscard]] DUALQUAT_INLINE Matrix3x4<A> as3x4(const std::array<A, 16>& m) noexcept {
    return {m[0], m[4], m[8], m[12], m[1], m[5], m[9], m[13], m[2], m[6], m[10], m[14]};
}

// ---- values in lanes: lane l of a lane value belongs to vertex i + l. A = T for one vertex.

/// How a block of Lanes<A>::count vertices reads its values: `fetch(p)` the bone p(l) of each lane
/// (a pose or a matrix, component by component in lanes), `load`/`store` a 3-vector stream's
/// vertices. One vertex: plain copies.
template <class A>
struct Lanes {
    static constexpr std::size_t count = 1;
    template <class P, class PtrOf>
    [[nodiscard]] static DUALQUAT_INLINE decltype(auto) fetch(const PtrOf& ptr_of) noexcept {
        if constexpr (std::is_same_v<P, std::array<A, 16>>) {
            return as3x4(*ptr_of(0));
        } else {
            return static_cast<const P&>(*ptr_of(0));  // the bone in place: no copy
        }
    }
    [[nodiscard]] static DUALQUAT_INLINE Vector3<A> load(const Vec3Stream<A>& s,
                                                         std::size_t i) noexcept {
        return load3(s, i);
    }
    static DUALQUAT_INLINE void store(const Vec3Out<A>& s, std::size_t i,
                                      const Vector3<A>& x) noexcept {
        store3(s, i, x);
    }
};

#if DUALQUAT_SIMD
/// @cond INTERNAL
#define DUALQUAT_SKIN_LANES 1
/// @endcond
namespace lanes {
namespace simd = ::dualquat::detail::simd;
using Reg4 = simd::reg_t<float, 16>;

/// A block's registers are W bytes: 32 with AVX (a build with -mavx, or the dispatch target
/// below), else 16 (SSE). A lane value spans R of them (simd::Pack<T, W, R>).
#if defined(__AVX__)
inline constexpr std::size_t bytes = 32;  // the compile-time target's
#else
inline constexpr std::size_t bytes = 16;
#endif
/// Whether the compile-time target has AVX-512 (64-byte registers, masked loads).
#if defined(__AVX512F__)
inline constexpr bool avx512 = true;
#else
inline constexpr bool avx512 = false;
#endif
/// Lane e of a pack.
template <class P>
[[nodiscard]] DUALQUAT_INLINE typename P::value_type at(const P& x, std::size_t e) noexcept {
    return x.p[e / P::lanes_per_reg][e % P::lanes_per_reg];
}

[[nodiscard]] DUALQUAT_INLINE Reg4 load4(const float* p) noexcept {
    Reg4 r;
    std::memcpy(&r, p, sizeof r);
    return r;
}
using Pair = simd::reg_t<double, 16>;  // 8 bytes (x, y) moved as one
/// x, y, z and a 0 (the last lane of a block: the 4 bytes after z may be outside the stream).
[[nodiscard]] DUALQUAT_INLINE Reg4 load3(const float* p) noexcept {
    double xy = 0;
    std::memcpy(&xy, p, sizeof xy);
    const Reg4 lo = __builtin_bit_cast(Reg4, Pair{xy, 0.0});
    const Reg4 hi{p[2], 0.0f, 0.0f, 0.0f};
    return __builtin_shufflevector(lo, hi, 0, 1, 4, 5);
}
/// Whether every bone index of vertices i .. i + L - 1 is < bones: a comparison a vertex in
/// registers, where clamping each index (clamp_bone()) took a compare and a move. A block with
/// an index outside (checks off, a bad mesh) runs vertex by vertex, with clamp_bone().
template <std::size_t K, std::size_t L, class I, class T>
[[nodiscard]] DUALQUAT_INLINE bool in_palette(const Influences<I, T>& inf, std::size_t i,
                                              std::size_t bones) noexcept {
    static_assert(std::is_unsigned_v<I> && sizeof(I) <= 4);
    if (bones - 1 >= static_cast<std::size_t>(std::numeric_limits<I>::max())) {
        return true;  // every I is a bone
    }
    // 16-byte chunks of a vertex's indices. (Element types that depend on I: GCC drops
    // vector_size from a non-dependent one here.)
    using Row __attribute__((vector_size(16))) = I;
    using Words __attribute__((vector_size(16))) =
        std::conditional_t<sizeof(I) != 0, std::uint64_t, I>;
    constexpr std::size_t per = 16 / sizeof(I);
    const Row last = Row{} + static_cast<I>(bones - 1);
    // Chunk c as one load where it is 8 or 16 bytes (a memcpy into the vector itself makes GCC
    // store the indices and reload them wider, a failed store forwarding).
    const auto chunk = [&](const I* idx, std::size_t c) DUALQUAT_LAMBDA_INLINE {
        const std::size_t count = K - c * per < per ? K - c * per : per;
        Row r{};
        if (count * sizeof(I) == 16) {
            std::memcpy(&r, idx + c * per, 16);
        } else if (count * sizeof(I) == 8) {
            std::uint64_t x = 0;
            std::memcpy(&x, idx + c * per, 8);
            r = __builtin_bit_cast(Row, Words{x});
        } else {
            for (std::size_t j = 0; j < count; ++j) {
                r[j] = idx[c * per + j];
            }
        }
        return r;
    };
    Row outside{};
    DUALQUAT_SKIN_UNROLL
    for (std::size_t l = 0; l < L; ++l) {
        const I* idx = element(inf.indices, inf.index_stride, i + l);
        DUALQUAT_SKIN_UNROLL
        for (std::size_t c = 0; c * per < K; ++c) {
            outside |= static_cast<Row>(chunk(idx, c) > last);
        }
    }
    const auto w = __builtin_bit_cast(Words, outside);
    return (w[0] | w[1]) == 0;
}
/// x, y, z of r to p (12 bytes: what follows z is kept).
DUALQUAT_INLINE void store3(float* p, const Reg4& r) noexcept {
    const double xy = __builtin_bit_cast(Pair, r)[0];
    std::memcpy(p, &xy, sizeof xy);
    p[2] = r[2];
}

/// Index i of a step of the 4x4 transposition in each 16-byte quarter of two n-float registers
/// a, b (b's elements from n on): step 0 interleaves the low (High: high) pairs, a0 b0 a1 b1;
/// step 1 joins them, a0 a1 b0 b1.
template <int Step, bool High>
[[nodiscard]] constexpr int transpose_index(std::size_t i, std::size_t n) noexcept {
    const int q = static_cast<int>(i / 4 * 4) + (High ? 2 : 0);
    const int b = static_cast<int>(n) + q;
    const int k[2][4] = {{q, b, q + 1, b + 1}, {q, q + 1, b, b + 1}};
    return k[Step][i % 4];
}
template <int Step, bool High, class R, std::size_t... I>
[[nodiscard]] DUALQUAT_INLINE R transpose_step(const R& a, const R& b,
                                               std::index_sequence<I...> /*all*/) noexcept {
    return __builtin_shufflevector(a, b, transpose_index<Step, High>(I, sizeof...(I))...);
}
/// The 4x4 transposition in each 16-byte quarter of a register: lane l of out[c] is element c of
/// row l (with 32- or 64-byte registers, the rows of lanes 4q .. 4q + 3 in quarter q of
/// in[l % 4]). Its own inverse.
template <class R>
[[nodiscard]] DUALQUAT_INLINE std::array<R, 4> transpose(const R& r0, const R& r1, const R& r2,
                                                         const R& r3) noexcept {
    constexpr auto all = std::make_index_sequence<sizeof(R) / sizeof(float)>{};
    const R t0 = transpose_step<0, false>(r0, r1, all), t1 = transpose_step<0, true>(r0, r1, all);
    const R t2 = transpose_step<0, false>(r2, r3, all), t3 = transpose_step<0, true>(r2, r3, all);
    return {transpose_step<1, false>(t0, t2, all), transpose_step<1, true>(t0, t2, all),
            transpose_step<1, false>(t1, t3, all), transpose_step<1, true>(t1, t3, all)};
}

/// The rows quarter(0), quarter(1), ... joined into one register of Q 16-byte quarters.
template <std::size_t Q, std::size_t First = 0, class QuarterOf>
[[nodiscard]] DUALQUAT_INLINE auto join(const QuarterOf& quarter) noexcept {
    if constexpr (Q == 1) {
        return quarter(First);
    } else {
        const auto lo = join<Q / 2, First>(quarter), hi = join<Q / 2, First + Q / 2>(quarter);
        return simd::reg_join(lo, hi, std::make_index_sequence<4 * Q>{});
    }
}
/// Quarter q (four floats) of a register.
template <std::size_t q, class R, std::size_t... I>
[[nodiscard]] DUALQUAT_INLINE Reg4 quarter(const R& r,
                                           std::index_sequence<I...> /*0..3*/) noexcept {
    return __builtin_shufflevector(r, r, static_cast<int>(4 * q + I)...);
}

/// Lane l of out[c] = row(l)[c], c = 0..3: the four floats at row(l) for each lane, register
/// by register.
template <std::size_t W, std::size_t R, class RowOf>
[[nodiscard]] DUALQUAT_INLINE std::array<simd::Pack<float, W, R>, 4> columns(
    const RowOf& row) noexcept {
    using Reg = simd::reg_t<float, W>;
    constexpr std::size_t per_reg = W / sizeof(float), Q = W / 16;
    std::array<simd::Pack<float, W, R>, 4> out{};
    simd::each<R>([&](auto k) DUALQUAT_LAMBDA_INLINE {
        const auto in = [&](std::size_t l) DUALQUAT_LAMBDA_INLINE {
            return Reg(join<Q>([&](std::size_t q) DUALQUAT_LAMBDA_INLINE {
                return row(k * per_reg + l + 4 * q);
            }));
        };
        const std::array<Reg, 4> c = transpose(in(0), in(1), in(2), in(3));
        for (std::size_t q = 0; q < 4; ++q) {
            out[q].p[k] = c[q];
        }
    });
    return out;
}
/// The inverse: row l of the result = (c0[l], c1[l], c2[l], c3[l]), passed to put(l, row).
template <std::size_t W, std::size_t R, class Put>
DUALQUAT_INLINE void rows(const simd::Pack<float, W, R>& c0, const simd::Pack<float, W, R>& c1,
                          const simd::Pack<float, W, R>& c2, const simd::Pack<float, W, R>& c3,
                          const Put& put) noexcept {
    using Reg = simd::reg_t<float, W>;
    simd::each<R>([&](auto k) DUALQUAT_LAMBDA_INLINE {
        const std::array<Reg, 4> t = transpose(c0.p[k], c1.p[k], c2.p[k], c3.p[k]);
        const std::size_t o = k * (W / sizeof(float));
        for (std::size_t l = 0; l < 4; ++l) {
            simd::each<W / 16>([&](auto q) DUALQUAT_LAMBDA_INLINE {
                put(o + l + 4 * q, quarter<q>(t[l], std::make_index_sequence<4>{}));
            });
        }
    });
}

}  // namespace lanes

namespace lanes {
/// A two-register shuffle within each 16-byte quarter: element t of quarter q of the result is
/// element P_t of quarter q of a (P_t < 4) or of b (P_t - 4); n floats a register.
template <int P0, int P1, int P2, int P3>
[[nodiscard]] constexpr int quad_index(std::size_t i, std::size_t n) noexcept {
    const int q = static_cast<int>(i / 4 * 4);
    const int p[4] = {P0, P1, P2, P3};
    const int e = p[i % 4];
    return e < 4 ? q + e : static_cast<int>(n) + q + e - 4;
}
template <int P0, int P1, int P2, int P3, class R, std::size_t... I>
[[nodiscard]] DUALQUAT_INLINE R quad_shuffle(const R& a, const R& b,
                                             std::index_sequence<I...> /*all*/) noexcept {
    return __builtin_shufflevector(a, b, quad_index<P0, P1, P2, P3>(I, sizeof...(I))...);
}
}  // namespace lanes

/// A block of 8 float vertices, one per lane of the pack.
template <std::size_t W, std::size_t R>
struct Lanes<lanes::simd::Pack<float, W, R>> {
    using A = lanes::simd::Pack<float, W, R>;
    static constexpr std::size_t count = A::size;
    template <class P, class PtrOf>
    [[nodiscard]] static DUALQUAT_INLINE auto fetch(const PtrOf& ptr_of) noexcept {
        const auto at = [&](std::size_t offset) DUALQUAT_LAMBDA_INLINE {
            return lanes::columns<W, R>([&](std::size_t l) DUALQUAT_LAMBDA_INLINE {
                return lanes::load4(static_cast<const float*>(static_cast<const void*>(ptr_of(l))) +
                                    offset);
            });
        };
        if constexpr (std::is_same_v<P, Quaternion<float>>) {
            const auto r = at(0);
            return Quaternion<A>{r[0], r[1], r[2], r[3]};
        } else if constexpr (std::is_same_v<P, DualQuaternion<float>>) {
            const auto r = at(0), d = at(4);  // (w, x, y, z) of the real and the dual part
            return DualQuaternion<A>{{r[0], r[1], r[2], r[3]}, {d[0], d[1], d[2], d[3]}};
        } else if constexpr (std::is_same_v<P, Matrix3x4<float>>) {
            const auto a = at(0), b = at(4), c = at(8);  // rows 0, 1, 2
            return Matrix3x4<A>{a[0], a[1], a[2], a[3], b[0], b[1],
                                b[2], b[3], c[0], c[1], c[2], c[3]};
        } else {
            static_assert(std::is_same_v<P, Matrix3x3<float>>);
            const auto a = at(0), b = at(4), c = at(5);  // elements 0..3, 4..7, 5..8
            return Matrix3x3<A>{a[0], a[1], a[2], a[3], b[0], b[1], b[2], b[3], c[3]};
        }
    }
    [[nodiscard]] static DUALQUAT_INLINE Vector3<A> load(const Vec3Stream<float>& s,
                                                         std::size_t i) noexcept {
        if (s.stride == 3 * sizeof(float)) {
            // Packed: each 4 vertices are the rows (x0 y0 z0 x1) (y1 z1 x2 y2) (z2 x3 y3 z3),
            // loaded whole and taken apart by 9 shuffles within quarters (store()'s inverse).
            using Reg = lanes::simd::reg_t<float, W>;
            constexpr auto all = std::make_index_sequence<W / sizeof(float)>{};
            const float* p = element(s.data, s.stride, i);
            Vector3<A> x{};
            lanes::simd::each<R>([&](auto k) DUALQUAT_LAMBDA_INLINE {
                const auto row = [&](std::size_t m) DUALQUAT_LAMBDA_INLINE {
                    return Reg(lanes::join<W / 16>([&](std::size_t q) DUALQUAT_LAMBDA_INLINE {
                        return lanes::load4(p + 12 * (k * (W / 16) + q) + 4 * m);
                    }));
                };
                const Reg r0 = row(0), r1 = row(1), r2 = row(2);
                x.x.p[k] = lanes::quad_shuffle<0, 1, 4, 6>(
                    lanes::quad_shuffle<0, 3, 6, 6>(r0, r1, all),
                    lanes::quad_shuffle<2, 2, 5, 5>(r1, r2, all), all);
                x.y.p[k] = lanes::quad_shuffle<0, 2, 4, 6>(
                    lanes::quad_shuffle<1, 1, 4, 4>(r0, r1, all),
                    lanes::quad_shuffle<3, 3, 6, 6>(r1, r2, all), all);
                x.z.p[k] = lanes::quad_shuffle<0, 2, 4, 6>(
                    lanes::quad_shuffle<2, 2, 5, 5>(r0, r1, all),
                    lanes::quad_shuffle<0, 0, 7, 7>(r2, r2, all), all);
            });
            return x;
        }
        // 16 bytes from each vertex but the block's last (the 4 after z are the next vertex's
        // or between vertices, inside the stream), when the stride leaves room for them.
        const bool wide = s.stride >= 3 * sizeof(float);
        const auto c = lanes::columns<W, R>([&](std::size_t l) DUALQUAT_LAMBDA_INLINE {
            const float* v = element(s.data, s.stride, i + l);
            return wide && l + 1 < count ? lanes::load4(v) : lanes::load3(v);
        });
        return {c[0], c[1], c[2]};
    }
    static DUALQUAT_INLINE void store(const Vec3Out<float>& s, std::size_t i,
                                      const Vector3<A>& x) noexcept {
        if (s.stride == 3 * sizeof(float)) {
            // Packed: each 4 vertices are 48 bytes, the rows (x0 y0 z0 x1) (y1 z1 x2 y2)
            // (z2 x3 y3 z3), made by 9 shuffles within quarters and stored one by one.
            using Reg = lanes::simd::reg_t<float, W>;
            constexpr auto all = std::make_index_sequence<W / sizeof(float)>{};
            float* p = element(s.data, s.stride, i);
            lanes::simd::each<R>([&](auto k) DUALQUAT_LAMBDA_INLINE {
                const Reg& x0 = x.x.p[k];
                const Reg& y0 = x.y.p[k];
                const Reg& z0 = x.z.p[k];
                const Reg a = lanes::quad_shuffle<0, 4, 1, 5>(x0, y0, all);  // x0 y0 x1 y1
                const Reg b = lanes::quad_shuffle<2, 6, 3, 7>(x0, y0, all);  // x2 y2 x3 y3
                const Reg rows[3] = {lanes::quad_shuffle<0, 1, 4, 6>(
                                         a, lanes::quad_shuffle<0, 0, 6, 6>(z0, a, all), all),
                                     lanes::quad_shuffle<0, 2, 4, 5>(
                                         lanes::quad_shuffle<3, 3, 5, 5>(a, z0, all), b, all),
                                     lanes::quad_shuffle<0, 2, 4, 6>(
                                         lanes::quad_shuffle<2, 2, 6, 6>(z0, b, all),
                                         lanes::quad_shuffle<3, 3, 7, 7>(b, z0, all), all)};
                lanes::simd::each<W / 16>([&](auto q) DUALQUAT_LAMBDA_INLINE {
                    for (std::size_t m = 0; m < 3; ++m) {
                        const lanes::Reg4 r =
                            lanes::quarter<q>(rows[m], std::make_index_sequence<4>{});
                        std::memcpy(p + 12 * (k * (W / 16) + q) + 4 * m, &r, sizeof r);
                    }
                });
            });
            return;
        }
        // 12 bytes a vertex: what lies after z (a glTF tangent's w, another stream) is kept.
        lanes::rows<W, R>(x.x, x.y, x.z, x.z,
                          [&](std::size_t l, const lanes::Reg4& r) DUALQUAT_LAMBDA_INLINE {
                              lanes::store3(element(s.data, s.stride, i + l), r);
                          });
    }
};

/// Double meshes: one vertex per lane as for float (4 a block: two SSE registers or one AVX), the
/// values moved in and out element by element (two to four loads make a register: no
/// transposition pays for doubles).
namespace lanes {

/// Lane l of register k: at(k * per + l)[e], l < per.
template <class R, std::size_t per, class At, std::size_t... L>
[[nodiscard]] DUALQUAT_INLINE R gather_reg(const At& at, std::size_t e, std::size_t k,
                                           std::index_sequence<L...> /*lanes*/) noexcept {
    return R{at(k * per + L)[e]...};
}
/// Lane l of the result: at(l)[e].
template <class P, class At>
[[nodiscard]] DUALQUAT_INLINE P gather(const At& at, std::size_t e) noexcept {
    constexpr std::size_t per = P::lanes_per_reg;
    P r{};
    simd::each<P::size / per>([&](auto k) DUALQUAT_LAMBDA_INLINE {
        r.p[k] = gather_reg<typename P::R, per>(at, e, k, std::make_index_sequence<per>{});
    });
    return r;
}
}  // namespace lanes

template <std::size_t W, std::size_t R>
struct Lanes<lanes::simd::Pack<double, W, R>> {
    using A = lanes::simd::Pack<double, W, R>;
    static constexpr std::size_t count = A::size;
    template <class At>
    [[nodiscard]] static DUALQUAT_INLINE A gather(const At& at, std::size_t e) noexcept {
        return lanes::gather<A>(at, e);
    }
    template <class P, class PtrOf>
    [[nodiscard]] static DUALQUAT_INLINE auto fetch(const PtrOf& ptr_of) noexcept {
        const auto at = [&](std::size_t l) DUALQUAT_LAMBDA_INLINE {
            return static_cast<const double*>(static_cast<const void*>(ptr_of(l)));
        };
        const auto g = [&](std::size_t e) DUALQUAT_LAMBDA_INLINE { return gather(at, e); };
        if constexpr (std::is_same_v<P, Quaternion<double>>) {
            return Quaternion<A>{g(0), g(1), g(2), g(3)};
        } else if constexpr (std::is_same_v<P, DualQuaternion<double>>) {
            return DualQuaternion<A>{{g(0), g(1), g(2), g(3)}, {g(4), g(5), g(6), g(7)}};
        } else {
            static_assert(std::is_same_v<P, Matrix3x3<double>>);
            return Matrix3x3<A>{g(0), g(1), g(2), g(3), g(4), g(5), g(6), g(7), g(8)};
        }
    }
    [[nodiscard]] static DUALQUAT_INLINE Vector3<A> load(const Vec3Stream<double>& s,
                                                         std::size_t i) noexcept {
        const auto at = [&](std::size_t l)
                            DUALQUAT_LAMBDA_INLINE { return element(s.data, s.stride, i + l); };
        return {gather(at, 0), gather(at, 1), gather(at, 2)};
    }
    static DUALQUAT_INLINE void store(const Vec3Out<double>& s, std::size_t i,
                                      const Vector3<A>& x) noexcept {
        DUALQUAT_SKIN_UNROLL
        for (std::size_t l = 0; l < count; ++l) {
            double* v = element(s.data, s.stride, i + l);
            v[0] = lanes::at(x.x, l);
            v[1] = lanes::at(x.y, l);
            v[2] = lanes::at(x.z, l);
        }
    }
};

/// A block of vertices in lanes: the indices clamped one by one, the weights moved into lanes (in
/// float by transpositions of four per vertex where k is 4 or 8), then the pivot in lanes: the
/// same choice as for one vertex (the first of the largest |w_j|, compared as floating-point
/// numbers, which for weights >= 0 is the order of their bits), without a branch or a
/// per-vertex dependency chain.
template <bool Pivot, std::size_t K, std::size_t L, class I, class T, std::size_t W, std::size_t R>
DUALQUAT_INLINE void load_influences(const Influences<I, T>& inf, std::size_t i, std::size_t bones,
                                     BlockInfluences<K, L, lanes::simd::Pack<T, W, R>, I>& v) {
    namespace simd = lanes::simd;
    using P = simd::Pack<T, W, R>;
    const auto weights = [&](std::size_t l) DUALQUAT_LAMBDA_INLINE {
        return element(inf.weights, inf.weight_stride, i + l);
    };
    // Every index < bones: skin_loop_body() runs a block only after lanes::in_palette().
    static_cast<void>(bones);
    v.indices = element(inf.indices, inf.index_stride, i);
    v.index_stride = inf.index_stride;
    v.weights = element(inf.weights, inf.weight_stride, i);
    v.weight_stride = inf.weight_stride;
    if constexpr (std::is_same_v<T, float> && K % 4 == 0) {
        DUALQUAT_SKIN_UNROLL
        for (std::size_t j = 0; j < K; j += 4) {
            const std::array<P, 4> c = lanes::columns<W, R>(
                [&](std::size_t l) DUALQUAT_LAMBDA_INLINE { return lanes::load4(weights(l) + j); });
            DUALQUAT_SKIN_UNROLL
            for (std::size_t q = 0; q < 4; ++q) {
                v.w[j + q] = c[q];
            }
        }
    } else {
        DUALQUAT_SKIN_UNROLL
        for (std::size_t j = 0; j < K; ++j) {
            v.w[j] = lanes::gather<P>(weights, j);
        }
    }
    if constexpr (Pivot) {
        // The pivot's influence j in lanes; where the bones are not selected by it
        // (selects_pivot), its bone index per lane too.
        constexpr bool in_lanes = BlockInfluences<K, L, P, I>::selects_pivot;
        P pivot_w = simd::abs(v.w[0]), total = v.w[0];
        P pivot_j = simd::splat<P>(T(0));  // the influence, 0..K-1, in lanes
        // j a compile-time constant (simd::each, not an unrolled loop): GCC built splat(j) of a
        // loop's j lane by lane, 4 inserts and a join each time (the same for pivot_is(j)).
        simd::each<K - 1>([&](auto j1) DUALQUAT_LAMBDA_INLINE {
            constexpr std::size_t j = decltype(j1)::value + 1;
            const P a = simd::abs(v.w[j]);
            const auto larger = a > pivot_w;
            pivot_w = simd::select(larger, a, pivot_w);
            pivot_j = simd::select(larger, simd::splat<P>(T(j)), pivot_j);
            total = total + v.w[j];
        });
        v.pivot_j = pivot_j;
        if constexpr (!in_lanes) {
            DUALQUAT_SKIN_UNROLL
            for (std::size_t l = 0; l < L; ++l) {
                v.pivot_bone[l] = v.bone(static_cast<std::size_t>(lanes::at(pivot_j, l)), l);
            }
        }
        v.pivot_w = pivot_w;
        v.total = total;
        // Lanes of one effective bone blend their pivot alone (one_bone()): no fetch of the
        // pivot of its own, dq_pose() and block_scaled() no select of it (bench character_dqs:
        // Testwuson.X, 1624 of its 3205 vertices on one bone, 297 of 400 blocks with such a
        // lane, 0.93x the time of a fetch and selects of the pivot at -O2 and native). Skipped
        // where no lane has one bone (the generated mesh of skin_dqs): done in every block,
        // without the branch, skin_dqs float took about 1.09x the time (Zen 5, -O3
        // -march=native).
        const auto single = one_bone(total, pivot_w);
        if (simd::any(single)) {
            const P one = simd::splat<P>(T(1)), zero = simd::splat<P>(T(0));
            simd::each<K>([&](auto j) DUALQUAT_LAMBDA_INLINE {
                v.w[j] = simd::select(single, simd::select(v.pivot_is(j), one, zero), v.w[j]);
            });
        }
    }
}
#endif

// ---- the per-vertex formulas, written once over the lane type A (one vertex: A = T).

/// The few operations the formulas need beyond + - *.
template <class A>
[[nodiscard]] DUALQUAT_INLINE A reciprocal_sqrt(const A& x) noexcept {
    namespace simd = ::dualquat::detail::simd;
    return simd::value_t<A>(1) / simd::sqrt(x);  // both correctly rounded
}
/// x / |x|, and 0 for x = 0.
template <class A>
[[nodiscard]] DUALQUAT_INLINE Vector3<A> unit_or_zero(const Vector3<A>& x) noexcept {
    namespace simd = ::dualquat::detail::simd;
    using T = simd::value_t<A>;
    const A len2 = dot(x, x);
    const auto positive = len2 > T(0);
    const A inv = reciprocal_sqrt(simd::select(positive, len2, simd::splat<A>(T(1))));
    const A s = simd::select(positive, inv, simd::splat<A>(T(1)));
    return s * x;
}

/// select(m, a, b) of every component of a quaternion, a pose or a 3x3 matrix in lanes.
template <class M, class A>
[[nodiscard]] DUALQUAT_INLINE Quaternion<A> select_parts(const M& m, const Quaternion<A>& a,
                                                         const Quaternion<A>& b) noexcept {
    namespace simd = ::dualquat::detail::simd;
    return {simd::select(m, a.w, b.w), simd::select(m, a.x, b.x), simd::select(m, a.y, b.y),
            simd::select(m, a.z, b.z)};
}

/// A vertex's DQS map (docs/math.md §9): the unnormalized pose b and k = 2 / |b_r|^2, so that
/// x' = x + k h(b, x) and n' = n + k h_R(b_r, n), h and h_R the half offsets of transform_point()
/// and rotate(), quadratic in b: the transform of normalize(b) without a square root (the part of
/// b_d along b_r, which normalize() removes, drops out of h). For one bone, b = the bone and
/// k = 2: transform_point() and rotate() themselves, bit for bit (x + 2 h = x + (h + h), also
/// fused). Tangents rotate as normals.
template <class A>
struct DqMap {
    DualQuaternion<A> b;
    A k;
    [[nodiscard]] DUALQUAT_INLINE Vector3<A> point(const Vector3<A>& p) const noexcept {
        return p + k * ::dualquat::detail::point_half_offset(b, p);
    }
    [[nodiscard]] DUALQUAT_INLINE Vector3<A> normal(const Vector3<A>& n) const noexcept {
        return n + k * ::dualquat::detail::rotation_half_offset(b.real, n);
    }
    [[nodiscard]] DUALQUAT_INLINE Vector3<A> tangent(const Vector3<A>& t) const noexcept {
        return normal(t);
    }
};

/// The vertex's pose: the blend() of its bones (docs/math.md §6, §8.1),
/// b = sum_j w_j s_j zeta_j with s_j the hemisphere sign against the pivot zp (the bone of the
/// largest weight), in influence order, as a DqMap. Where the pivot's weight is the whole sum
/// (every other weight 0, or below rounding against it) the blend is that bone, and the bone
/// itself is the map's: a rigidly bound vertex gets transform_point(bone, x) bit for bit (the
/// renormalization would change only the bone's own rounding): its weights are 1 and 0
/// (one_bone()), and k = 2. zr: the pivot's real part.
template <std::size_t K, class A, class PoseOf>
[[nodiscard]] DUALQUAT_INLINE DqMap<A> dq_pose(const PoseOf& bone, const A (&w)[K],
                                               const Quaternion<A>& zr, const A& pivot_w,
                                               const A& total) noexcept {
    namespace simd = ::dualquat::detail::simd;
    using T = simd::value_t<A>;
    // bone(j): influence j's pose, fetched where it is summed (fewer live registers).
    const DualQuaternion<A>& z0 = bone(0);
    DualQuaternion<A> b = weighted(hemisphere_weight(z0.real, zr, w[0]), z0);
    DUALQUAT_SKIN_UNROLL
    for (std::size_t j = 1; j < K; ++j) {
        const DualQuaternion<A>& z = bone(j);
        accumulate(b, hemisphere_weight(z.real, zr, w[j]), z);
    }
    const A two = simd::splat<A>(T(2));
    A k = two /
          (b.real.w * b.real.w + b.real.x * b.real.x + b.real.y * b.real.y + b.real.z * b.real.z);
    k = simd::select(one_bone(total, pivot_w), two, k);
    return {b, k};
}

/// The weighted sum sum_j w_j M_j of K matrices (LBS's blended 3x4, the two-phase method's
/// scale/shear), element by element, in influence order.
template <std::size_t K, class A, class MatrixOf>
[[nodiscard]] DUALQUAT_INLINE auto matrix_sum(const MatrixOf& bone, const A (&w)[K]) noexcept {
    const auto& m0 = bone(0);  // a reference to the bone (one vertex) or lanes
    std::remove_cv_t<std::remove_reference_t<decltype(m0)>> m;
    DUALQUAT_SKIN_UNROLL
    for (std::size_t e = 0; e < m.size(); ++e) {
        m[e] = w[0] * m0[e];
    }
    DUALQUAT_SKIN_UNROLL
    for (std::size_t j = 1; j < K; ++j) {
        const auto& mj = bone(j);
        DUALQUAT_SKIN_UNROLL
        for (std::size_t e = 0; e < m.size(); ++e) {
            m[e] = m[e] + w[j] * mj[e];
        }
    }
    return m;
}

template <class A>
[[nodiscard]] DUALQUAT_INLINE Vector3<A> affine_point(const Matrix3x4<A>& m,
                                                      const Vector3<A>& p) noexcept {
    return {m[0] * p.x + m[1] * p.y + m[2] * p.z + m[3],
            m[4] * p.x + m[5] * p.y + m[6] * p.z + m[7],
            m[8] * p.x + m[9] * p.y + m[10] * p.z + m[11]};
}
template <class A>
[[nodiscard]] DUALQUAT_INLINE Vector3<A> affine_vector(const Matrix3x4<A>& m,
                                                       const Vector3<A>& n) noexcept {
    return {m[0] * n.x + m[1] * n.y + m[2] * n.z, m[4] * n.x + m[5] * n.y + m[6] * n.z,
            m[8] * n.x + m[9] * n.y + m[10] * n.z};
}
template <class A>
[[nodiscard]] DUALQUAT_INLINE Vector3<A> apply3(const Matrix3x3<A>& s,
                                                const Vector3<A>& p) noexcept {
    return {s[0] * p.x + s[3] * p.y + s[6] * p.z, s[1] * p.x + s[4] * p.y + s[7] * p.z,
            s[2] * p.x + s[5] * p.y + s[8] * p.z};
}
/// cof(S) n / |cof(S) n|, cof(S) = det(S) S^-T: the normal under x -> S x (docs/math.md §9), for
/// det S > 0 (a zero result stays zero).
template <class A>
[[nodiscard]] DUALQUAT_INLINE Vector3<A> cofactor_normal(const Matrix3x3<A>& s,
                                                         const Vector3<A>& n) noexcept {
    // Columns c0, c1, c2 of S: cof(S) has the columns c1 x c2, c2 x c0, c0 x c1.
    const Vector3<A> c0{s[0], s[1], s[2]}, c1{s[3], s[4], s[5]}, c2{s[6], s[7], s[8]};
    return unit_or_zero(n.x * cross(c1, c2) + n.y * cross(c2, c0) + n.z * cross(c0, c1));
}

/// The other kernels' per-vertex maps, over the lane type A (DQS's: DqMap): LBS (m = the
/// blended matrix) and the two-phase DQS (s = the blended scale/shear, then q).
template <class A>
struct LbsMap {
    Matrix3x4<A> m;
    [[nodiscard]] DUALQUAT_INLINE Vector3<A> point(const Vector3<A>& p) const noexcept {
        return affine_point(m, p);
    }
    [[nodiscard]] DUALQUAT_INLINE Vector3<A> normal(const Vector3<A>& n) const noexcept {
        return affine_vector(m, n);
    }
    [[nodiscard]] DUALQUAT_INLINE Vector3<A> tangent(const Vector3<A>& t) const noexcept {
        return affine_vector(m, t);
    }
};
template <class A>
struct ScaledMap {
    Matrix3x3<A> s;
    DqMap<A> q;
    [[nodiscard]] DUALQUAT_INLINE Vector3<A> point(const Vector3<A>& p) const noexcept {
        return q.point(apply3(s, p));
    }
    [[nodiscard]] DUALQUAT_INLINE Vector3<A> normal(const Vector3<A>& n) const noexcept {
        return q.normal(cofactor_normal(s, n));
    }
    /// A tangent lies in the surface: it maps like a difference of points, S t, then rotates;
    /// unit again.
    [[nodiscard]] DUALQUAT_INLINE Vector3<A> tangent(const Vector3<A>& t) const noexcept {
        return q.normal(unit_or_zero(apply3(s, t)));
    }
};

/// What each kernel reads of its palette for a block: a bone(j) of every lane's influence j and
/// the pivot's, fetched in lanes.
template <class A, std::size_t K, std::size_t L, class P, class I>
struct BlockBones {
    const P* palette;
    const BlockInfluences<K, L, A, I>& v;
    [[nodiscard]] DUALQUAT_INLINE decltype(auto) bone(std::size_t j) const noexcept {
        return at(bone_index(j));
    }
    /// The pivot's real part (a palette of poses: the hemisphere signs' reference).
    [[nodiscard]] DUALQUAT_INLINE decltype(auto) pivot_real() const noexcept {
        using Real = decltype(P::real);
        if constexpr (picks_pivot) {
            // Float blocks: the pivot is the influence j = pivot_j of each lane, selected among
            // the influences' bones, which the blend fetches anyway (the same loads and
            // transpositions, which the compiler may share), instead of an index looked up per
            // lane and a fetch of its own (measured faster: docs/skinning.md).
            auto r = at<Real>(bone_index(0));
            ::dualquat::detail::simd::each<K - 1>([&](auto j1) DUALQUAT_LAMBDA_INLINE {
                constexpr std::integral_constant<std::size_t, decltype(j1)::value + 1> j{};
                r = select_parts(v.pivot_is(j), at<Real>(bone_index(j)), r);
            });
            return r;
        } else {
            return at<Real>(pivot_index());
        }
    }

private:
    static constexpr bool picks_pivot = BlockInfluences<K, L, A, I>::selects_pivot;

    /// Lane l's bone index of influence j, of the pivot.
    [[nodiscard]] DUALQUAT_INLINE auto bone_index(std::size_t j) const noexcept {
        return [this, j](std::size_t l) DUALQUAT_LAMBDA_INLINE { return v.bone(j, l); };
    }
    [[nodiscard]] DUALQUAT_INLINE auto pivot_index() const noexcept {
        return [this](std::size_t l) DUALQUAT_LAMBDA_INLINE { return v.pivot_bone[l]; };
    }
    /// Lane l: the bone index_of(l), whole (Part = P) or its real part.
    template <class Part = P, class IndexOf>
    [[nodiscard]] DUALQUAT_INLINE decltype(auto) at(const IndexOf& index_of) const noexcept {
        return Lanes<A>::template fetch<Part>([&](std::size_t l) DUALQUAT_LAMBDA_INLINE {
            const P& b = palette[index_of(l)];
            if constexpr (std::is_same_v<Part, P>) {
                return &b;
            } else {
                return &b.real;
            }
        });
    }
};

/// The blended DQS map of the block (dq_pose()), from a palette of poses.
template <class A, std::size_t K, std::size_t L, class T, class I>
[[nodiscard]] DUALQUAT_INLINE DqMap<A> block_pose(const DualQuaternion<T>* palette,
                                                  const BlockInfluences<K, L, A, I>& v) noexcept {
    const BlockBones<A, K, L, DualQuaternion<T>, I> bones{palette, v};
    return dq_pose<K>([&](std::size_t j)
                          DUALQUAT_LAMBDA_INLINE -> decltype(auto) { return bones.bone(j); },
                      v.w, bones.pivot_real(), v.pivot_w, v.total);
}

/// One block of Lanes<A>::count vertices from vertex i: the influences (with the pivot where
/// Pivot), the map make(v, avx512) returns, the streams through it. An output that aliases its
/// input is read before it is written. Avx512: the block's code runs with AVX-512 (the build's
/// or the dispatch target's), which one kernel's blocks use (blended_rows_in_lanes()).
template <std::size_t K, bool Pivot, class A, bool Avx512 = false, class T, class I, class Make>
DUALQUAT_INLINE void skin_block(const Influences<I, T>& inf, const SkinInput<T>& in,
                                const SkinOutput<T>& out, std::size_t bones, std::size_t i,
                                Present has, const Make& make) {
    using L = Lanes<A>;
    // load_influences() writes every member that make() reads; value-initialized here, the block
    // would first be zeroed by stores that the compiler does not remove.
    BlockInfluences<K, L::count, A, I> v;  // NOLINT(cppcoreguidelines-pro-type-member-init)
    load_influences<Pivot>(inf, i, bones, v);
    const auto map = make(v, std::bool_constant<Avx512>{});
    L::store(out.positions, i, map.point(L::load(in.positions, i)));
    if (has.normals) {
        L::store(out.normals, i, map.normal(L::load(in.normals, i)));
    }
    if (has.tangents) {
        L::store(out.tangents, i, map.tangent(L::load(in.tangents, i)));
    }
}

/// Vertices first .. last - 1 one at a time, out of line: a block whose indices are not all in
/// the palette (checks off, a bad mesh), which clamp_bone() then clamps. The streams by value:
/// by reference, the caller's would be reloaded after each of its stores.
template <std::size_t K, bool Pivot, class T, class I, class Make>
DUALQUAT_NOINLINE void skin_vertices(const Influences<I, T> inf, const SkinInput<T> in,
                                     const SkinOutput<T> out, std::size_t bones, std::size_t first,
                                     std::size_t last, Present has, const Make& make) {
    for (std::size_t i = first; i < last; ++i) {
        skin_block<K, Pivot, T>(inf, in, out, bones, i, has, make);
    }
}

/// Whether every stream is tightly packed: k indices and k weights a vertex, 3-vectors of three
/// T (absent ones as their default says).
template <std::size_t K, class I, class T>
[[nodiscard]] bool packed(const Influences<I, T>& inf, const SkinInput<T>& in,
                          const SkinOutput<T>& out) noexcept {
    constexpr std::size_t vec3 = 3 * sizeof(T);
    return inf.index_stride == K * sizeof(I) && inf.weight_stride == K * sizeof(T) &&
           in.positions.stride == vec3 && in.normals.stride == vec3 && in.tangents.stride == vec3 &&
           out.positions.stride == vec3 && out.normals.stride == vec3 &&
           out.tangents.stride == vec3;
}

/// Every vertex through skin_block(): with Blocks, a block of vertices at a time in lanes of R
/// W-byte registers a value (the same formulas in SIMD lanes), the rest one vertex at a time.
/// make is generic over the lane type; Pivot: it reads the pivot and the sum of the weights.
/// Packed: packed() holds, and the loop runs on copies of the streams whose strides are the
/// constants they equal, so that a block addresses its vertices by offsets from one pointer a
/// stream (a lane's address a load each otherwise; measured: docs/skinning.md).
// The loops take the streams by value: a stream read through a reference would be reloaded
// after every store of an output (which may alias it, as far as the compiler knows).
template <std::size_t K, bool Blocks, bool Pivot, bool Packed, std::size_t W, std::size_t R,
          bool Avx512, class T, class I, class Make>
DUALQUAT_INLINE void skin_loop_body(const Influences<I, T> inf, const SkinInput<T> in,
                                    const SkinOutput<T> out, std::size_t bones, std::size_t n,
                                    const Make& make) {
    if constexpr (Packed) {
        constexpr std::size_t vec3 = 3 * sizeof(T);
        const auto in3 = [](const Vec3Stream<T>& x) { return Vec3Stream<T>{x.data, vec3}; };
        const auto out3 = [](const Vec3Out<T>& x) { return Vec3Out<T>{x.data, vec3}; };
        skin_loop_body<K, Blocks, Pivot, false, W, R, Avx512>(
            Influences<I, T>{inf.indices, K * sizeof(I), inf.weights, K * sizeof(T), inf.k},
            SkinInput<T>{in3(in.positions), in3(in.normals), in3(in.tangents)},
            SkinOutput<T>{out3(out.positions), out3(out.normals), out3(out.tangents)}, bones, n,
            make);
        return;
    }
    const Present has = present(in, out);
    std::size_t blocks_end = 0;  // the vertices before it run in blocks of lanes
#if DUALQUAT_SKIN_LANES
    if constexpr (Blocks) {
        using P = lanes::simd::Pack<T, W, R>;
        constexpr std::size_t lanes = Lanes<P>::count;
        blocks_end = n - n % lanes;
        for (std::size_t i = 0; i < blocks_end; i += lanes) {
            if (lanes::in_palette<K, lanes>(inf, i, bones)) {
                skin_block<K, Pivot, P, Avx512>(inf, in, out, bones, i, has, make);
            } else {
                skin_vertices<K, Pivot>(inf, in, out, bones, i, i + lanes, has, make);
            }
        }
    }
#endif
    for (std::size_t i = blocks_end; i < n; ++i) {
        skin_block<K, Pivot, T>(inf, in, out, bones, i, has, make);
    }
}

#if DUALQUAT_DISPATCH && DUALQUAT_SKIN_LANES
/// The runtime dispatch of the blocks (config.hpp, DUALQUAT_DISPATCH): skin_loop_body() with
/// AVX's 32-byte registers (as an -mavx build's blocks), in one of the batch kernels' dispatch
/// targets (AVX-512 or AVX2, without contraction: the baseline's bits), run by skin_loop() where
/// the build is below AVX and the CPU has the target (limit_dispatch() allowing). Only these
/// functions and what they inline contain AVX instructions. (64-byte registers in the AVX-512
/// target were measured and not taken: docs/skinning.md.)
template <std::size_t K, bool Pivot, bool Packed, class T, class I, class Make>
DUALQUAT_TARGET_AVX512 DUALQUAT_NOINLINE void skin_loop_avx512(const Influences<I, T> inf,
                                                               const SkinInput<T> in,
                                                               const SkinOutput<T> out,
                                                               std::size_t bones, std::size_t n,
                                                               const Make& make) {
    skin_loop_body<K, true, Pivot, Packed, 32, 1, true>(inf, in, out, bones, n, make);
}
template <std::size_t K, bool Pivot, bool Packed, class T, class I, class Make>
DUALQUAT_TARGET_AVX2 DUALQUAT_NOINLINE void skin_loop_avx2(const Influences<I, T> inf,
                                                           const SkinInput<T> in,
                                                           const SkinOutput<T> out,
                                                           std::size_t bones, std::size_t n,
                                                           const Make& make) {
    skin_loop_body<K, true, Pivot, Packed, 32, 1, false>(inf, in, out, bones, n, make);
}
#endif

/// skin_loop_body() in the dispatch target where it runs, else with the compile-time target's
/// registers: with AVX one 32-byte register a value (8 float vertices a block, 4 double), with
/// SSE SseRegs 16-byte registers side by side: independent chains of the formula, interleaved in
/// the code, where one would keep the CPU waiting (DQS takes two, three spill the 16 SSE
/// registers; the two-phase DQS, with a 3x3 matrix more to hold, one: docs/skinning.md).
template <std::size_t K, bool Blocks, bool Pivot, bool Packed, std::size_t SseRegs, class T,
          class I, class Make>
void skin_loop_in(const Influences<I, T> inf, const SkinInput<T> in, const SkinOutput<T> out,
                  std::size_t bones, std::size_t n, const Make& make) {
#if DUALQUAT_SKIN_LANES
#if DUALQUAT_DISPATCH
    if constexpr (Blocks && lanes::bytes < 32) {
        const Dispatch target = ::dualquat::detail::dispatch_target();
        if (target == Dispatch::avx512) {
            skin_loop_avx512<K, Pivot, Packed>(inf, in, out, bones, n, make);
            return;
        }
        if (target == Dispatch::avx2) {
            skin_loop_avx2<K, Pivot, Packed>(inf, in, out, bones, n, make);
            return;
        }
    }
#endif
    skin_loop_body<K, Blocks, Pivot, Packed, lanes::bytes, lanes::bytes == 16 ? SseRegs : 1,
                   lanes::avx512>(inf, in, out, bones, n, make);
#else
    skin_loop_body<K, Blocks, Pivot, Packed, 0, 0, false>(inf, in, out, bones, n, make);
#endif
}
/// skin_loop_in(), with the strides as constants where the streams are packed: blocks of four
/// influences, glTF's layout (each other k so too would add as much compile time again: a TU
/// with every skinning kernel 7.2 -> 8.6 s with k = 4 alone, 10.3-11.0 with all, g++ -O2).
template <std::size_t K, bool Blocks, bool Pivot, std::size_t SseRegs, class T, class I, class Make>
void skin_loop(const Influences<I, T>& inf, const SkinInput<T>& in, const SkinOutput<T>& out,
               std::size_t bones, std::size_t n, const Make& make) {
#if DUALQUAT_SKIN_LANES
    if constexpr (Blocks && K == 4) {
        if (packed<K>(inf, in, out)) {
            skin_loop_in<K, Blocks, Pivot, true, SseRegs>(inf, in, out, bones, n, make);
            return;
        }
    }
#endif
    skin_loop_in<K, Blocks, Pivot, false, SseRegs>(inf, in, out, bones, n, make);
}

template <std::size_t K, class T, class I>
void skin_dq_loop(const DualQuaternion<T>* palette, const Influences<I, T>& inf,
                  const SkinInput<T>& in, const SkinOutput<T>& out, std::size_t bones,
                  std::size_t n) {
    skin_loop<K, true, true, 2>(inf, in, out, bones, n,
                                [palette](const auto& v, auto /*avx512*/)
                                    DUALQUAT_LAMBDA_INLINE { return block_pose(palette, v); });
}

/// The block's two-phase map: phase 1, linear, S = sum_j (w_j / W) S_j (where the pivot's
/// weight is W, one bone, that bone's S_j itself, as for the pose); phase 2, the DLB of the
/// rigid parts.
template <class A, std::size_t K, std::size_t L, class T, class I>
[[nodiscard]] DUALQUAT_INLINE ScaledMap<A> block_scaled(
    const DualQuaternion<T>* rigid, const Matrix3x3<T>* scale_shear,
    const BlockInfluences<K, L, A, I>& v) noexcept {
    const BlockBones<A, K, L, Matrix3x3<T>, I> s_of{scale_shear, v};
    Matrix3x3<A> s = matrix_sum<K>(
        [&](std::size_t j) DUALQUAT_LAMBDA_INLINE -> decltype(auto) { return s_of.bone(j); }, v.w);
    const A inv = T(1) / v.total;
    const auto single = one_bone(v.total, v.pivot_w);  // s is the pivot's S_j already
    DUALQUAT_SKIN_UNROLL
    for (std::size_t e = 0; e < 9; ++e) {
        s[e] = ::dualquat::detail::simd::select(single, s[e], inv * s[e]);
    }
    return {s, block_pose(rigid, v)};
}

template <std::size_t K, class T, class I>
void skin_dq_scaled_loop(const DualQuaternion<T>* rigid, const Matrix3x3<T>* scale_shear,
                         const Influences<I, T>& inf, const SkinInput<T>& in,
                         const SkinOutput<T>& out, std::size_t bones, std::size_t n) {
    skin_loop<K, true, true, 1>(
        inf, in, out, bones, n,
        [rigid, scale_shear](const auto& v, auto /*avx512*/)
            DUALQUAT_LAMBDA_INLINE { return block_scaled(rigid, scale_shear, v); });
}

#if DUALQUAT_SKIN_LANES
namespace lanes {
/// Four T in one register (float; double with AVX) or two (double with SSE): a column (4x4) or a
/// row (3x4) of a bone matrix.
template <class T>
inline constexpr std::size_t row_bytes = 4 * sizeof(T) < bytes ? 4 * sizeof(T) : bytes;
template <class T>
using Row = simd::Pack<T, row_bytes<T>, 4 * sizeof(T) / row_bytes<T>>;
}  // namespace lanes

/// LBS of one vertex with the blended matrix's columns in registers, lane r = row r:
/// C_c = sum_j w_j col_c(M_j), then x' = ((C0 x + C1 y) + C2 z) + C3 and n' = (C0 n_x + C1 n_y)
/// + C2 n_z: per row the operations of matrix_sum() and affine_point()/affine_vector() in their
/// order (the same bits), four rows at once and no transposition per bone. A 4x4 palette's
/// columns are in memory; a 3x4 palette's rows are blended, then transposed once.
template <class T>
struct ColumnsMap {
    lanes::Row<T> c[4];
    [[nodiscard]] DUALQUAT_INLINE Vector3<T> apply(const Vector3<T>& p,
                                                   bool translate) const noexcept {
        lanes::Row<T> r = c[0] * p.x + c[1] * p.y;
        r = r + c[2] * p.z;
        if (translate) {
            r = r + c[3];
        }
        return {lanes::at(r, 0), lanes::at(r, 1), lanes::at(r, 2)};
    }
    [[nodiscard]] DUALQUAT_INLINE Vector3<T> point(const Vector3<T>& p) const noexcept {
        return apply(p, true);
    }
    [[nodiscard]] DUALQUAT_INLINE Vector3<T> normal(const Vector3<T>& n) const noexcept {
        return apply(n, false);
    }
    [[nodiscard]] DUALQUAT_INLINE Vector3<T> tangent(const Vector3<T>& t) const noexcept {
        return apply(t, false);
    }
};
/// sum_j weight(j) load(j) in influence order, register by register: a row or a column of one
/// vertex's blended matrix (blended_row()), a whole 3x4 (lanes of one register, the AVX-512
/// blocks). The operations of matrix_sum() element by element: the same bits.
template <std::size_t K, class LoadOf, class WeightOf>
[[nodiscard]] DUALQUAT_INLINE auto weighted_sum(const LoadOf& load,
                                                const WeightOf& weight) noexcept {
    auto r = weight(0) * load(0);
    DUALQUAT_SKIN_UNROLL
    for (std::size_t j = 1; j < K; ++j) {
        r = r + weight(j) * load(j);
    }
    return r;
}
/// sum_j w_j R_j of the four T at offset o of each influence's bone: a column (4x4) or a row
/// (3x4) of the blended matrix, in influence order.
template <std::size_t K, class M, class T, class I>
[[nodiscard]] DUALQUAT_INLINE lanes::Row<T> blended_row(const M* palette,
                                                        const BlockInfluences<K, 1, T, I>& v,
                                                        std::size_t o) noexcept {
    return weighted_sum<K>(
        [&](std::size_t j) DUALQUAT_LAMBDA_INLINE {
            return lanes::simd::load<lanes::Row<T>>(palette[v.clamped[j]].data() + o);
        },
        [&](std::size_t j) DUALQUAT_LAMBDA_INLINE { return v.w[j]; });
}
template <std::size_t K, class M, class T, class I>
[[nodiscard]] DUALQUAT_INLINE ColumnsMap<T> lbs_columns(
    const M* palette, const BlockInfluences<K, 1, T, I>& v) noexcept {
    if constexpr (std::is_same_v<M, std::array<T, 16>>) {
        return {{blended_row(palette, v, 0), blended_row(palette, v, 4), blended_row(palette, v, 8),
                 blended_row(palette, v, 12)}};
    } else {
        const lanes::Row<T> r0 = blended_row(palette, v, 0), r1 = blended_row(palette, v, 4),
                            r2 = blended_row(palette, v, 8);
        ColumnsMap<T> m{};
        if constexpr (std::is_same_v<T, float>) {
            const std::array<lanes::Reg4, 4> c =
                lanes::transpose(r0.p[0], r1.p[0], r2.p[0], r2.p[0]);
            for (std::size_t e = 0; e < 4; ++e) {
                m.c[e].p[0] = c[e];
            }
        } else {
            // Column e = (r0[e], r1[e], r2[e], r2[e]): two unpacks per pair of doubles.
            constexpr std::size_t per = lanes::row_bytes<T> / sizeof(T);
            DUALQUAT_SKIN_UNROLL
            for (std::size_t e = 0; e < 4; ++e) {
                const T col[4] = {lanes::at(r0, e), lanes::at(r1, e), lanes::at(r2, e),
                                  lanes::at(r2, e)};
                DUALQUAT_SKIN_UNROLL
                for (std::size_t q = 0; q < 4; ++q) {
                    m.c[e].p[q / per][q % per] = col[q];
                }
            }
        }
        return m;
    }
}
#if DUALQUAT_DISPATCH || defined(__AVX512F__)
/// A float block's blended 3x4 matrices in lanes, with AVX-512: each lane's whole 3x4 in one
/// 64-byte register (a masked load: 12 floats), blended with the weights broadcast from the mesh,
/// then transposed once into lanes, where the bones' rows transposed into lanes one by one took
/// 36 shuffles a bone (357 instructions a block of 8 vertices instead of 519, -O3
/// -march=native: docs/skinning.md). Element by element the operations of matrix_sum(), in its
/// order: the same bits.
template <std::size_t K, std::size_t L, std::size_t W, std::size_t R, class I>
[[nodiscard]] DUALQUAT_INLINE Matrix3x4<lanes::simd::Pack<float, W, R>> blended_rows_in_lanes(
    const Matrix3x4<float>* palette,
    const BlockInfluences<K, L, lanes::simd::Pack<float, W, R>, I>& v) noexcept {
    using A = lanes::simd::Pack<float, W, R>;
    using Z = lanes::simd::reg_t<float, 64>;
    Z m[L];
    DUALQUAT_SKIN_UNROLL
    for (std::size_t l = 0; l < L; ++l) {
        const float* w = element(v.weights, v.weight_stride, l);
        m[l] = weighted_sum<K>(
            [&](std::size_t j) DUALQUAT_LAMBDA_INLINE {
                return __builtin_ia32_loadups512_mask(palette[v.bone(j, l)].data(), Z{}, 0x0fff);
            },
            [&](std::size_t j) DUALQUAT_LAMBDA_INLINE { return w[j]; });
    }
    const auto row = [&](auto r) DUALQUAT_LAMBDA_INLINE {  // lane l: row r of m[l]
        return lanes::columns<W, R>([&](std::size_t l) DUALQUAT_LAMBDA_INLINE {
            return lanes::quarter<decltype(r)::value>(m[l], std::make_index_sequence<4>{});
        });
    };
    const std::array<A, 4> a = row(std::integral_constant<std::size_t, 0>{}),
                           b = row(std::integral_constant<std::size_t, 1>{}),
                           c = row(std::integral_constant<std::size_t, 2>{});
    return {a[0], a[1], a[2], a[3], b[0], b[1], b[2], b[3], c[0], c[1], c[2], c[3]};
}
#endif
#endif

/// The block's LBS map: the blended matrix sum_j w_j M_j (in lanes for a block: with AVX-512
/// each lane's blended first, blended_rows_in_lanes(); one vertex with SIMD: its columns in one
/// register, lbs_columns()).
template <bool Avx512 = false, class A, std::size_t K, std::size_t L, class M, class I>
[[nodiscard]] DUALQUAT_INLINE auto block_lbs(const M* palette,
                                             const BlockInfluences<K, L, A, I>& v) noexcept {
#if DUALQUAT_SKIN_LANES
    if constexpr (std::is_floating_point_v<A>) {
        return lbs_columns(palette, v);
    } else if constexpr (Avx512) {
        return LbsMap<A>{blended_rows_in_lanes(palette, v)};
    } else
#endif
    {
        const BlockBones<A, K, L, M, I> m_of{palette, v};
        return LbsMap<A>{matrix_sum<K>(
            [&](std::size_t j) DUALQUAT_LAMBDA_INLINE -> decltype(auto) { return m_of.bone(j); },
            v.w)};
    }
}

template <std::size_t K, class M, class T, class I>
void skin_lbs_loop(const M* palette, const Influences<I, T>& inf, const SkinInput<T>& in,
                   const SkinOutput<T>& out, std::size_t bones, std::size_t n) {
    // Float 3x4 palettes: blocks of vertices in lanes, as DQS (0.85x the time of one vertex at a
    // time, harness, g++ -O2, Zen 5). 4x4 palettes and double: one vertex at a time with the
    // blended matrix's columns in registers (lbs_columns()): a 4x4's columns are those registers
    // in memory, where lanes would transpose four rows a bone (Testwuson.X's frames, 4x4, took
    // 1.34x the time in lanes at -O2).
    constexpr bool blocks = std::is_same_v<T, float> && std::is_same_v<M, Matrix3x4<T>>;
    skin_loop<K, blocks, false, 1>(inf, in, out, bones, n,
                                   [palette](const auto& v, auto avx512) DUALQUAT_LAMBDA_INLINE {
                                       return block_lbs<decltype(avx512)::value>(palette, v);
                                   });
}
}  // namespace DUALQUAT_ABI
}  // namespace detail

inline namespace DUALQUAT_ABI {

/// @brief Dual-quaternion skinning (Kavan et al. 2008, DLB per vertex): for each vertex,
/// @f[ b = \sum_{j<k} w_j\,s_j\,\zeta_{b_j},\quad s_j = \operatorname{sign}(r_{b_j}\cdot r_{b_p}),
///     \quad c = b/|b_r|,\quad x' = \operatorname{transform\_point}(c, x),\quad
///     n' = R(c_r)\,n @f]
/// (computed as x + (2 / |b_r|^2) h(b, x), h quadratic in b: no square root; docs/math.md §9)
/// with the pivot p the influence of the largest weight (docs/math.md §8.1; the blend() of the
/// vertex's bones), and the same rotation for tangents. Weights need not sum to 1. The outputs
/// do not depend on the signs of the bones, nor (beyond rounding) on the order of the influences.
/// A vertex with all its weight on one bone gets transform_point(bone, x) and
/// transform_vector(bone, n), bit for bit (the bone as it is, not renormalized; with -ffast-math
/// or fused multiply-adds contracted differently in the lanes and in transform_point, to
/// rounding; the other bones are added with weight 0, so an output that is an exact zero may
/// have the other sign). Meshes run 8 float or 4 double vertices at a time in SIMD lanes, the
/// same formula.
/// @param palette bone poses, unit (either sign), `bones` of them.
/// @param influences k = 1..8 bone indices and weights per vertex.
/// @param in rest positions (required), normals and tangents (optional).
/// @param out skinned positions (required), normals and tangents (written where in and out are
/// both present); may alias `in` exactly (in place), must not overlap it otherwise.
/// @param bones palette size; @param n vertex count.
/// @pre Every index < bones, every vertex's weights finite, >= 0, one > 0 (blend()'s precondition;
/// not checked per vertex). Data from a file: check once with try_check_influences().
/// @note With checks off: an index >= bones reads bone bones - 1 (never outside the palette); a
/// vertex whose weights are all 0 gets NaN. Two bones more than a half turn apart, both
/// influencing a vertex, blend through the other sign (docs/math.md §6).
template <class T, class I>
void skin_dq(const DualQuaternion<T>* palette, const Influences<I, T>& influences,
             const SkinInput<T>& in, const SkinOutput<T>& out, std::size_t bones, std::size_t n) {
    detail::skin_call(palette, influences, in, out, bones, n, [&](auto k) {
        detail::skin_dq_loop<decltype(k)::value>(palette, influences, in, out, bones, n);
    });
}

/// @brief Dual-quaternion skinning of bones with scale or shear, Kavan's two-phase method
/// (Kavan et al. 2008, §5.1; derived in docs/math.md §9): each bone's matrix is M_j = Q_j S_j,
/// Q_j rigid, S_j a scale/shear applied first (decompose_bone()). Per vertex
/// @f[ S = \sum_j w_j S_j,\quad x' = Q(S x),\quad n' = R_Q\,\frac{\operatorname{cof}(S)\,n}{|\operatorname{cof}(S)\,n|} @f]
/// with Q the DLB of the Q_j as in skin_dq(), the weights divided by their sum W in S (so that
/// only their ratios matter, as in skin_dq()), and cof(S) = det(S) S^-T. Where every S_j = I it
/// is skin_dq() to rounding (S is I only to rounding: W (1 / W)); a vertex on one bone gets
/// Q_j (S_j x) without any blend rounding.
/// @param rigid the Q_j, unit; @param scale_shear the S_j (column-major 3x3), det > 0.
/// @param influences as for skin_dq(). @param in as for skin_dq().
/// @param out as for skin_dq(). @param bones as for skin_dq(). @param n as for skin_dq().
/// @pre as skin_dq(); the blended S has det > 0 (true when every S_j is symmetric positive
/// definite, as decompose_bone() makes them: a positive combination of such matrices is one).
template <class T, class I>
void skin_dq_scaled(const DualQuaternion<T>* rigid, const Matrix3x3<T>* scale_shear,
                    const Influences<I, T>& influences, const SkinInput<T>& in,
                    const SkinOutput<T>& out, std::size_t bones, std::size_t n) {
    DUALQUAT_ASSERT(n == 0 || scale_shear != nullptr, "batch::skin_dq_scaled: null scale_shear");
    detail::skin_call(rigid, influences, in, out, bones, n, [&](auto k) {
        detail::skin_dq_scaled_loop<decltype(k)::value>(rigid, scale_shear, influences, in, out,
                                                        bones, n);
    });
}

/// @brief Linear blend skinning with 3x4 matrices: per vertex M = sum_j w_j M_j, x' = M x (with
/// the translation), n' = A n (the blended 3x3 block; neither normalized nor inverse-transposed,
/// as engines' LBS does before a shader normalizes). The comparison and the speed floor of
/// skin_dq(); the layout and preconditions are those of skin_dq().
/// @pre as skin_dq(), and the weights of each vertex summing to 1 (LBS is affine only then).
template <class T, class I>
void skin_lbs(const Matrix3x4<T>* palette, const Influences<I, T>& influences,
              const SkinInput<T>& in, const SkinOutput<T>& out, std::size_t bones, std::size_t n) {
    detail::skin_call(palette, influences, in, out, bones, n, [&](auto k) {
        detail::skin_lbs_loop<decltype(k)::value>(palette, influences, in, out, bones, n);
    });
}

/// @brief skin_lbs() with column-major 4x4 matrices (to_matrix(), glm::mat4); the last row is
/// ignored.
template <class T, class I>
void skin_lbs(const std::array<T, 16>* palette, const Influences<I, T>& influences,
              const SkinInput<T>& in, const SkinOutput<T>& out, std::size_t bones, std::size_t n) {
    detail::skin_call(palette, influences, in, out, bones, n, [&](auto k) {
        detail::skin_lbs_loop<decltype(k)::value>(palette, influences, in, out, bones, n);
    });
}

}  // namespace DUALQUAT_ABI

/// A bone matrix split for skin_dq_scaled(): M = Q S (S first), Q rigid, S symmetric positive
/// definite (the polar decomposition of M's 3x3 block).
template <class T>
struct BoneDecomposition {
    DualQuaternion<T> rigid;   ///< Q: the rotation and translation
    Matrix3x3<T> scale_shear;  ///< S: symmetric positive definite, column-major
};

inline namespace DUALQUAT_ABI {

/// @brief The polar split M = Q S of a column-major 4x4 bone (skin) matrix: Q = from_matrix(M)
/// (the nearest rotation R of the block A, and M's translation), S = R^T A (docs/math.md §9).
/// std::nullopt when the 3x3 block is singular, a reflection or not finite (no such split).
template <class T>
[[nodiscard]] std::optional<BoneDecomposition<T>> try_decompose_bone(const std::array<T, 16>& m) {
    const T det = m[0] * (m[5] * m[10] - m[6] * m[9]) - m[4] * (m[1] * m[10] - m[2] * m[9]) +
                  m[8] * (m[1] * m[6] - m[2] * m[5]);
    if (!(det > T(0)) || !::dualquat::detail::math::isfinite(det)) {
        return std::nullopt;
    }
    for (std::size_t e = 0; e < 16; ++e) {
        if (!::dualquat::detail::math::isfinite(m[e])) {
            return std::nullopt;
        }
    }
    BoneDecomposition<T> d{};
    d.rigid = from_matrix(m);
    if (!is_unit(d.rigid)) {
        return std::nullopt;
    }
    const std::array<T, 16> r = to_matrix(d.rigid);
    // S = R^T A: S(i, j) = sum_l R(l, i) A(l, j), both column-major.
    for (std::size_t i = 0; i < 3; ++i) {
        for (std::size_t j = 0; j < 3; ++j) {
            d.scale_shear[3 * j + i] =
                r[4 * i] * m[4 * j] + r[4 * i + 1] * m[4 * j + 1] + r[4 * i + 2] * m[4 * j + 2];
        }
    }
    return d;
}

/// @brief Checks a mesh's influences once (data from a file): every index < bones, every weight
/// finite and >= 0, every vertex with a weight > 0, k in 1..8. The message names the first
/// offending vertex and value.
template <class I, class T>
[[nodiscard]] Expected<bool> try_check_influences(const Influences<I, T>& inf, std::size_t bones,
                                                  std::size_t n) {
    if (inf.k < 1 || inf.k > max_influences) {
        return Expected<bool>::failure("influences: k = " + std::to_string(inf.k) +
                                       " per vertex; the kernels take 1..8");
    }
    if (n > 0 && (inf.indices == nullptr || inf.weights == nullptr)) {
        return Expected<bool>::failure("influences: null index or weight pointer");
    }
    for (std::size_t i = 0; i < n; ++i) {
        bool positive = false;
        for (std::size_t j = 0; j < inf.k; ++j) {
            I idx;
            T w;
            std::memcpy(&idx, detail::bytes(inf.indices) + i * inf.index_stride + j * sizeof(I),
                        sizeof idx);
            std::memcpy(&w, detail::bytes(inf.weights) + i * inf.weight_stride + j * sizeof(T),
                        sizeof w);
            if (static_cast<std::size_t>(idx) >= bones) {
                return Expected<bool>::failure(
                    "influences: vertex " + std::to_string(i) + ", influence " + std::to_string(j) +
                    ": bone index " + std::to_string(idx) + " outside the palette of " +
                    std::to_string(bones) + " bones; pass the whole palette or remap the indices");
            }
            if (!(w >= T(0) && w <= ::dualquat::detail::math::max_value<T>)) {
                return Expected<bool>::failure(
                    "influences: vertex " + std::to_string(i) + ", influence " + std::to_string(j) +
                    ": weight " + std::to_string(w) +
                    " is negative or not finite; weights must be finite and >= 0");
            }
            positive = positive || w > T(0);
        }
        if (!positive) {
            return Expected<bool>::failure("influences: vertex " + std::to_string(i) +
                                           " has all weights 0; give it a weight > 0 on a bone");
        }
    }
    return Expected<bool>::success(true);
}

}  // namespace DUALQUAT_ABI
}  // namespace dualquat::batch

#endif  // DUALQUAT_SKINNING_HPP
