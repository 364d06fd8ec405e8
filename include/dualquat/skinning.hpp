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

#include <dualquat/blend.hpp>
#include <dualquat/config.hpp>
#include <dualquat/conversions.hpp>
#include <dualquat/detail/simd.hpp>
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
using dualquat::detail::hemisphere_sign;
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

/// Vertex i's influences: bone indices (clamped into the palette, so that with checks off a bad
/// index reads a wrong bone, never outside the palette), weights, the pivot (the first influence
/// of the largest weight, docs/math.md §8.1: |b_r| >= max w_j) and the sum of the weights.
template <std::size_t K, class I, class T>
struct VertexInfluences {
    std::size_t bone[K];
    T w[K];
    std::size_t pivot_bone;
    T pivot_w;
    T total;
};
template <std::size_t K, class I, class T>
[[nodiscard]] DUALQUAT_INLINE VertexInfluences<K, I, T> load_influences(const Influences<I, T>& inf,
                                                                        std::size_t i,
                                                                        std::size_t bones) {
    const I* idx = element(inf.indices, inf.index_stride, i);
    const T* w = element(inf.weights, inf.weight_stride, i);
    VertexInfluences<K, I, T> v{};
    DUALQUAT_SKIN_UNROLL
    for (std::size_t j = 0; j < K; ++j) {
        // cppcheck 2.10 reports this store as unread (unreadVariable); v.w is read below.
        // cppcheck-suppress unreadVariable
        v.w[j] = w[j];
        const auto b = static_cast<std::size_t>(idx[j]);
        DUALQUAT_ASSERT(b < bones,
                        "batch::skin: a bone index is outside the palette; check the "
                        "mesh with batch::try_check_influences()");
        v.bone[j] = b < bones ? b : bones - 1;
    }
    v.pivot_bone = v.bone[0];
    v.pivot_w = v.w[0];
    v.total = v.w[0];
    DUALQUAT_SKIN_UNROLL
    for (std::size_t j = 1; j < K; ++j) {
        const bool larger = v.w[j] > v.pivot_w;
        v.pivot_bone = larger ? v.bone[j] : v.pivot_bone;
        v.pivot_w = larger ? v.w[j] : v.pivot_w;
        v.total = v.total + v.w[j];
    }
    return v;
}

// ---- the per-vertex math, written once over the arithmetic type A (the scalar T here).

/// The few operations the per-vertex formulas need beyond + - *, for one vertex (A = T) or one
/// vertex per lane (A a pack of detail/simd.hpp).
template <class A>
[[nodiscard]] DUALQUAT_INLINE A reciprocal_sqrt(const A& x) noexcept {
    namespace simd = ::dualquat::detail::simd;
    return simd::value_t<A>(1) / simd::sqrt(x);  // both correctly rounded
}
template <class A>
[[nodiscard]] DUALQUAT_INLINE A select_equal(const A& a, const A& b, const A& if_equal,
                                             const A& otherwise) noexcept {
    namespace simd = ::dualquat::detail::simd;
    return simd::select(simd::mask_and(a <= b, a >= b), if_equal, otherwise);
}
template <class A>
[[nodiscard]] DUALQUAT_INLINE A splat_as(const A& /*type*/, double x) noexcept {
    namespace simd = ::dualquat::detail::simd;
    return simd::splat<A>(static_cast<simd::value_t<A>>(x));  // small integers only (exact)
}

#if DUALQUAT_SIMD
/// Four float lanes (detail/simd.hpp): one vertex per lane, for the formulas above.
using Lanes4 = ::dualquat::detail::simd::Pack<float, 16, 1>;
using Reg4 = ::dualquat::detail::simd::reg_t<float, 16>;
[[nodiscard]] DUALQUAT_INLINE Lanes4 lanes4(float a, float b, float c, float d) noexcept {
    return {{Reg4{a, b, c, d}}};
}
#endif

/// The vertex's pose: the blend() of its bones (docs/math.md §6, §8.1),
/// b = sum_j w_j s_j zeta_j with s_j the hemisphere sign against the pivot zp (the bone of the
/// largest weight), in influence order, then c = b / |b_r|: with it the point and rotation
/// formulas below give the transform of normalize(b) (the part of b_d along b_r, which
/// normalize() removes, drops out of both). Where the pivot's weight is the whole sum (every
/// other weight 0, or below rounding against it) the blend is that bone, and the bone itself is
/// returned: a rigidly bound vertex gets transform_point(bone, x) bit for bit (the
/// renormalization would change only the bone's own rounding). Written once over the arithmetic
/// type A: one vertex (A = T) or one vertex per lane (a SIMD pack).
template <std::size_t K, class A, class PoseOf>
[[nodiscard]] DUALQUAT_INLINE DualQuaternion<A> dq_pose(const PoseOf& bone, const A (&w)[K],
                                                        const DualQuaternion<A>& zp,
                                                        const A& pivot_w, const A& total) noexcept {
    // bone(j): influence j's pose, fetched where it is summed (fewer live registers).
    const DualQuaternion<A> z0 = bone(0);
    DualQuaternion<A> b = weighted(A(hemisphere_sign(z0.real, zp.real) * w[0]), z0);
    DUALQUAT_SKIN_UNROLL
    for (std::size_t j = 1; j < K; ++j) {
        const DualQuaternion<A> z = bone(j);
        accumulate(b, A(hemisphere_sign(z.real, zp.real) * w[j]), z);
    }
    const A inv = reciprocal_sqrt(b.real.w * b.real.w + b.real.x * b.real.x + b.real.y * b.real.y +
                                  b.real.z * b.real.z);
    const auto pick = [&](const A& one_bone, const A& blended) {
        return select_equal(total, pivot_w, one_bone, inv * blended);
    };
    return {{pick(zp.real.w, b.real.w), pick(zp.real.x, b.real.x), pick(zp.real.y, b.real.y),
             pick(zp.real.z, b.real.z)},
            {pick(zp.dual.w, b.dual.w), pick(zp.dual.x, b.dual.x), pick(zp.dual.y, b.dual.y),
             pick(zp.dual.z, b.dual.z)}};
}

/// R(c) p + t and R(c_r) n: transform_point() and rotate(), for one vertex or for lanes (the
/// library's formulas are written for both).
template <class A>
[[nodiscard]] DUALQUAT_INLINE Vector3<A> dq_point(const DualQuaternion<A>& c,
                                                  const Vector3<A>& p) noexcept {
    return transform_point(c, p);
}
template <class A>
[[nodiscard]] DUALQUAT_INLINE Vector3<A> dq_rotate(const Quaternion<A>& r,
                                                   const Vector3<A>& n) noexcept {
    return rotate(r, n);
}

/// One vertex: its bones, then dq_pose().
template <std::size_t K, class A, class I>
[[nodiscard]] DUALQUAT_INLINE DualQuaternion<A> dq_vertex_pose(
    const DualQuaternion<A>* palette, const VertexInfluences<K, I, A>& v) noexcept {
    return dq_pose<K>([&](std::size_t j) { return palette[v.bone[j]]; }, v.w, palette[v.pivot_bone],
                      v.pivot_w, v.total);
}

/// The blended 3x4 matrix sum_j w_j M_j (LBS).
template <std::size_t K, class A, class I>
[[nodiscard]] DUALQUAT_INLINE Matrix3x4<A> matrix_sum(const Matrix3x4<A>* palette,
                                                      const VertexInfluences<K, I, A>& v) noexcept {
    Matrix3x4<A> m;
    const Matrix3x4<A>& m0 = palette[v.bone[0]];
    DUALQUAT_SKIN_UNROLL
    for (std::size_t e = 0; e < 12; ++e) {
        m[e] = v.w[0] * m0[e];
    }
    DUALQUAT_SKIN_UNROLL
    for (std::size_t j = 1; j < K; ++j) {
        const Matrix3x4<A>& mj = palette[v.bone[j]];
        DUALQUAT_SKIN_UNROLL
        for (std::size_t e = 0; e < 12; ++e) {
            m[e] = m[e] + v.w[j] * mj[e];
        }
    }
    return m;
}
/// The same of column-major 4x4 matrices, read as 3x4 (the last row is ignored).
template <std::size_t K, class A, class I>
[[nodiscard]] DUALQUAT_INLINE Matrix3x4<A> matrix_sum(const std::array<A, 16>* palette,
                                                      const VertexInfluences<K, I, A>& v) noexcept {
    // Element 4 r + c of the 3x4 is element 4 c + r of the column-major 4x4.
    Matrix3x4<A> m;
    const std::array<A, 16>& m0 = palette[v.bone[0]];
    DUALQUAT_SKIN_UNROLL
    for (std::size_t e = 0; e < 12; ++e) {
        m[e] = v.w[0] * m0[4 * (e % 4) + e / 4];
    }
    DUALQUAT_SKIN_UNROLL
    for (std::size_t j = 1; j < K; ++j) {
        const std::array<A, 16>& mj = palette[v.bone[j]];
        DUALQUAT_SKIN_UNROLL
        for (std::size_t e = 0; e < 12; ++e) {
            m[e] = m[e] + v.w[j] * mj[4 * (e % 4) + e / 4];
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

/// The blended scale/shear S = sum_j (w_j / W) S_j (column-major 3x3; W = sum_j w_j, so that
/// like the DLB phase it depends only on the weights' ratios). Where the pivot's weight is W
/// (one bone), that bone's S_j itself, as for the pose.
template <std::size_t K, class A, class I>
[[nodiscard]] DUALQUAT_INLINE Matrix3x3<A> scale_sum(const Matrix3x3<A>* palette,
                                                     const VertexInfluences<K, I, A>& v) noexcept {
    if (v.total == v.pivot_w) {
        return palette[v.pivot_bone];
    }
    Matrix3x3<A> s;
    const Matrix3x3<A>& s0 = palette[v.bone[0]];
    DUALQUAT_SKIN_UNROLL
    for (std::size_t e = 0; e < 9; ++e) {
        s[e] = v.w[0] * s0[e];
    }
    DUALQUAT_SKIN_UNROLL
    for (std::size_t j = 1; j < K; ++j) {
        const Matrix3x3<A>& sj = palette[v.bone[j]];
        DUALQUAT_SKIN_UNROLL
        for (std::size_t e = 0; e < 9; ++e) {
            s[e] = s[e] + v.w[j] * sj[e];
        }
    }
    const A inv = A(1) / v.total;
    DUALQUAT_SKIN_UNROLL
    for (std::size_t e = 0; e < 9; ++e) {
        s[e] = inv * s[e];
    }
    return s;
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
    const Vector3<A> m = n.x * cross(c1, c2) + n.y * cross(c2, c0) + n.z * cross(c0, c1);
    const A len2 = dot(m, m);
    return len2 > A(0) ? (A(1) / ::dualquat::detail::math::sqrt(len2)) * m : m;
}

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
template <class F>
DUALQUAT_INLINE void with_k(std::size_t k, const F& f) {
    switch (k) {
        case 1:
            f(std::integral_constant<std::size_t, 1>{});
            break;
        case 2:
            f(std::integral_constant<std::size_t, 2>{});
            break;
        case 3:
            f(std::integral_constant<std::size_t, 3>{});
            break;
        case 4:
            f(std::integral_constant<std::size_t, 4>{});
            break;
        case 5:
            f(std::integral_constant<std::size_t, 5>{});
            break;
        case 6:
            f(std::integral_constant<std::size_t, 6>{});
            break;
        case 7:
            f(std::integral_constant<std::size_t, 7>{});
            break;
        case 8:
            f(std::integral_constant<std::size_t, 8>{});
            break;
        default:
            break;
    }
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

#if DUALQUAT_SIMD
/// @cond INTERNAL
#define DUALQUAT_SKIN_LANES 1
/// @endcond
/// The poses of four vertices' bones in lanes: lane l of z[c] is component c of pose(l): two
/// 4x4 transpositions.
template <class PoseOf>
[[nodiscard]] DUALQUAT_INLINE DualQuaternion<Lanes4> gather4(const PoseOf& pose_of) noexcept {
    namespace simd = ::dualquat::detail::simd;
    const auto row = [&](std::size_t l, std::size_t half) {
        return simd::reg_load<Reg4>(
            static_cast<const unsigned char*>(static_cast<const void*>(&pose_of(l).real.w)) +
            16 * half);
    };
    const auto transpose = [](Reg4 r0, Reg4 r1, Reg4 r2, Reg4 r3) {
        const Reg4 t0 = __builtin_shufflevector(r0, r1, 0, 4, 1, 5);
        const Reg4 t1 = __builtin_shufflevector(r0, r1, 2, 6, 3, 7);
        const Reg4 t2 = __builtin_shufflevector(r2, r3, 0, 4, 1, 5);
        const Reg4 t3 = __builtin_shufflevector(r2, r3, 2, 6, 3, 7);
        return Quaternion<Lanes4>{{{__builtin_shufflevector(t0, t2, 0, 1, 4, 5)}},
                                  {{__builtin_shufflevector(t0, t2, 2, 3, 6, 7)}},
                                  {{__builtin_shufflevector(t1, t3, 0, 1, 4, 5)}},
                                  {{__builtin_shufflevector(t1, t3, 2, 3, 6, 7)}}};
    };
    return {transpose(row(0, 0), row(1, 0), row(2, 0), row(3, 0)),
            transpose(row(0, 1), row(1, 1), row(2, 1), row(3, 1))};
}

[[nodiscard]] DUALQUAT_INLINE Vector3<Lanes4> load3x4(const Vec3Stream<float>& s,
                                                      std::size_t i) noexcept {
    const float* a = element(s.data, s.stride, i);
    const float* b = element(s.data, s.stride, i + 1);
    const float* c = element(s.data, s.stride, i + 2);
    const float* d = element(s.data, s.stride, i + 3);
    return {lanes4(a[0], b[0], c[0], d[0]), lanes4(a[1], b[1], c[1], d[1]),
            lanes4(a[2], b[2], c[2], d[2])};
}
DUALQUAT_INLINE void store3x4(const Vec3Out<float>& s, std::size_t i,
                              const Vector3<Lanes4>& x) noexcept {
    for (std::size_t l = 0; l < 4; ++l) {
        float* o = element(s.data, s.stride, i + l);
        o[0] = x.x.p[0][l];
        o[1] = x.y.p[0][l];
        o[2] = x.z.p[0][l];
    }
}

/// Four vertices i..i+3 in lanes: the same dq_pose(), dq_point() and dq_rotate() as one vertex.
template <std::size_t K, class I>
DUALQUAT_INLINE void skin_dq_lanes(const DualQuaternion<float>* palette,
                                   const Influences<I, float>& inf, const SkinInput<float>& in,
                                   const SkinOutput<float>& out, std::size_t bones, std::size_t i,
                                   Present has) {
    const VertexInfluences<K, I, float> v[4] = {
        load_influences<K>(inf, i, bones), load_influences<K>(inf, i + 1, bones),
        load_influences<K>(inf, i + 2, bones), load_influences<K>(inf, i + 3, bones)};
    Lanes4 w[K];
    DUALQUAT_SKIN_UNROLL
    for (std::size_t j = 0; j < K; ++j) {
        w[j] = lanes4(v[0].w[j], v[1].w[j], v[2].w[j], v[3].w[j]);
    }
    const auto bone = [&](std::size_t j) {
        return gather4(
            [&](std::size_t l) -> const DualQuaternion<float>& { return palette[v[l].bone[j]]; });
    };
    const DualQuaternion<Lanes4> zp = gather4(
        [&](std::size_t l) -> const DualQuaternion<float>& { return palette[v[l].pivot_bone]; });
    const Lanes4 pivot_w = lanes4(v[0].pivot_w, v[1].pivot_w, v[2].pivot_w, v[3].pivot_w);
    const Lanes4 total = lanes4(v[0].total, v[1].total, v[2].total, v[3].total);
    const DualQuaternion<Lanes4> c = dq_pose<K>(bone, w, zp, pivot_w, total);
    store3x4(out.positions, i, dq_point(c, load3x4(in.positions, i)));
    if (has.normals) {
        store3x4(out.normals, i, dq_rotate(c.real, load3x4(in.normals, i)));
    }
    if (has.tangents) {
        store3x4(out.tangents, i, dq_rotate(c.real, load3x4(in.tangents, i)));
    }
}
#endif

// The loops take the streams by value: a stream read through a reference would be reloaded
// after every store of an output (which may alias it, as far as the compiler knows).
template <std::size_t K, class T, class I>
void skin_dq_loop(const DualQuaternion<T>* palette, const Influences<I, T> inf,
                  const SkinInput<T> in, const SkinOutput<T> out, std::size_t bones,
                  std::size_t n) {
    const Present has = present(in, out);
    std::size_t i = 0;
#if DUALQUAT_SKIN_LANES
    if constexpr (std::is_same_v<T, float>) {
        // Four vertices at a time; an output that aliases its input is read before it is
        // written, lane by lane, as in the one-vertex loop.
        const std::size_t blocks = n / 4;
        for (std::size_t b = 0; b < blocks; ++b) {
            skin_dq_lanes<K>(palette, inf, in, out, bones, 4 * b, has);
        }
        i = 4 * blocks;
    }
#endif
    for (; i < n; ++i) {
        const VertexInfluences<K, I, T> v = load_influences<K>(inf, i, bones);
        const DualQuaternion<T> c = dq_vertex_pose<K>(palette, v);
        store3(out.positions, i, dq_point(c, load3(in.positions, i)));
        if (has.normals) {
            store3(out.normals, i, dq_rotate(c.real, load3(in.normals, i)));
        }
        if (has.tangents) {
            store3(out.tangents, i, dq_rotate(c.real, load3(in.tangents, i)));
        }
    }
}

template <std::size_t K, class T, class I>
void skin_dq_scaled_loop(const DualQuaternion<T>* rigid, const Matrix3x3<T>* scale_shear,
                         const Influences<I, T> inf, const SkinInput<T> in, const SkinOutput<T> out,
                         std::size_t bones, std::size_t n) {
    const Present has = present(in, out);
    for (std::size_t i = 0; i < n; ++i) {
        const VertexInfluences<K, I, T> v = load_influences<K>(inf, i, bones);
        const Matrix3x3<T> s = scale_sum<K>(scale_shear, v);      // phase 1: linear
        const DualQuaternion<T> c = dq_vertex_pose<K>(rigid, v);  // phase 2: DLB
        store3(out.positions, i, dq_point(c, apply3(s, load3(in.positions, i))));
        if (has.normals) {
            store3(out.normals, i, dq_rotate(c.real, cofactor_normal(s, load3(in.normals, i))));
        }
        if (has.tangents) {
            // A tangent lies in the surface: it maps like a difference of points, S t, then
            // rotates; unit again.
            const Vector3<T> t = apply3(s, load3(in.tangents, i));
            const T len2 = dot(t, t);
            const Vector3<T> tu =
                len2 > T(0) ? (T(1) / ::dualquat::detail::math::sqrt(len2)) * t : t;
            store3(out.tangents, i, dq_rotate(c.real, tu));
        }
    }
}

template <std::size_t K, class M, class T, class I>
void skin_lbs_loop(const M* palette, const Influences<I, T> inf, const SkinInput<T> in,
                   const SkinOutput<T> out, std::size_t bones, std::size_t n) {
    const Present has = present(in, out);
    for (std::size_t i = 0; i < n; ++i) {
        const VertexInfluences<K, I, T> v = load_influences<K>(inf, i, bones);
        const Matrix3x4<T> m = matrix_sum<K>(palette, v);
        store3(out.positions, i, affine_point(m, load3(in.positions, i)));
        if (has.normals) {
            store3(out.normals, i, affine_vector(m, load3(in.normals, i)));
        }
        if (has.tangents) {
            store3(out.tangents, i, affine_vector(m, load3(in.tangents, i)));
        }
    }
}

}  // namespace DUALQUAT_ABI
}  // namespace detail

inline namespace DUALQUAT_ABI {

/// @brief Dual-quaternion skinning (Kavan et al. 2008, DLB per vertex): for each vertex,
/// @f[ b = \sum_{j<k} w_j\,s_j\,\zeta_{b_j},\quad s_j = \operatorname{sign}(r_{b_j}\cdot r_{b_p}),
///     \quad c = b/|b_r|,\quad x' = \operatorname{transform\_point}(c, x),\quad
///     n' = R(c_r)\,n @f]
/// with the pivot p the influence of the largest weight (docs/math.md §8.1; the blend() of the
/// vertex's bones), and the same rotation for tangents. Weights need not sum to 1. The outputs
/// do not depend on the signs of the bones, nor (beyond rounding) on the order of the influences.
/// A vertex with all its weight on one bone gets transform_point(bone, x) and
/// transform_vector(bone, n), bit for bit (the bone as it is, not renormalized; with -ffast-math
/// or fused multiply-adds contracted differently in the lanes and in transform_point, to
/// rounding). Float meshes run four vertices at a time in SSE lanes, the same formula.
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
