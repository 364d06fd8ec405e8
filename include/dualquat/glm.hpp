#ifndef DUALQUAT_GLM_HPP
#define DUALQUAT_GLM_HPP

/// @file
/// @brief GLM adapter: conversions between GLM's types and ours (both ways, exact), and the
/// interpolators, pow, normalize and the point transform called directly on GLM types.
///
///     #include <dualquat/glm.hpp>
///     glm::dualquat a = dualquat::to_glm(dualquat::from_glm(model_a));  // any rigid glm::mat4
///     glm::mat4 m = dualquat::to_glm_mat4(dualquat::sclerp(a, b, t));   // also seplerp, dlb...
///
/// The only header of the library that includes GLM (>= 0.9.9; tested with 0.9.9.8). CMake:
/// link `dualquat::glm` (`find_package(dualquat COMPONENTS glm)`).
///
/// What it avoids (measured with GLM 0.9.9.8):
/// - glm::qua's storage order depends on GLM_FORCE_QUAT_DATA_WXYZ (0.9.9.8: x, y, z, w unless
///   defined), and in GLM 1.x its constructor order too (GLM_FORCE_QUAT_DATA_XYZW). Every
///   conversion here goes by field name (`q.w`, `q.x`, ...) or through the (scalar, vector)
///   constructor, never through memory layout or the four-scalar constructor: it is exact (a
///   copy of each field, bit for bit, NaN payloads and -0 included) in every configuration.
/// - glm::normalize(dualquat) divides by |r| only, leaving r.d != 0: dualquat::normalize()
///   removes it. glm::lerp(dualquat) (DLB) asserts t in [0, 1] and does not normalize:
///   dualquat::dlb() normalizes with the dual-number norm and takes any t.
/// - glm::mat3x4_cast stores [R|t] transposed in a column-major mat3x4 (and does not compile
///   unless <glm/gtx/norm.hpp> is included): to_glm_mat4() gives the usual glm::mat4.
/// - dualquat * vec4 in GLM ignores w, so directions get translated: transform_vector()
///   rotates only.
///
/// @note **GLM_ENABLE_EXPERIMENTAL.** glm::tdualquat lives in <glm/gtx/dual_quaternion.hpp>, one
/// of GLM's "experimental" extensions. Newer GLM (g-truc/glm master) refuses to compile it
/// (`#error`) unless GLM_ENABLE_EXPERIMENTAL is defined; 0.9.9.8 compiles it either way and
/// only uses the macro to choose which `#pragma message` to print under GLM_FORCE_MESSAGES
/// (checked both ways). The macro is needed by GLM, not by this library, so this header
/// therefore defines GLM_ENABLE_EXPERIMENTAL if (and only if) you have not defined it, for that
/// one include, and undefines it right after: the other gtx headers you include keep behaving
/// as your configuration says.
///
/// @note **One GLM configuration per program.** GLM's configuration macros (GLM_FORCE_*) change
/// the definitions of GLM's own classes: two translation units built with and without
/// GLM_FORCE_QUAT_DATA_WXYZ see two different `glm::qua<float, glm::packed_highp>` under one
/// name, which breaks the One Definition Rule in GLM itself. It is not theoretical: at -O0 the
/// linker keeps one copy of the inline `glm::qua(w, x, y, z)` constructor (and of from_glm()),
/// and the other translation unit then reads w from another member's slot. The functions here
/// are templates too, with the same mangled names in both, so they share that requirement
/// (and add none): build
/// every translation unit that includes GLM with the same GLM_FORCE_* macros. (The tests
/// check each configuration in its own executable, tests/glm/CMakeLists.txt.)
///
/// @note **Call the GLM overloads qualified.** `dualquat::normalize(g)`, not `normalize(g)`
/// after `using namespace dualquat`: argument-dependent lookup also finds glm::normalize, with
/// the same signature, and the call is ambiguous. (sclerp, seplerp, dlb, kenlerp, pow,
/// transform_point and transform_vector have no GLM namesake for these types.)
///
/// Types: T is float or double, Q any glm::qualifier. from_glm() gives our types; to_glm()
/// gives glm::defaultp (or the qualifier you name: `to_glm<float, glm::lowp>(q)`); the
/// operations on GLM types return the qualifier of their arguments. Scalars (t, beta, e) do
/// not take part in deduction, so `dualquat::sclerp(a, b, 0.5)` compiles for glm::dualquat.

#include <array>

#include <glm/glm.hpp>
#include <glm/gtc/quaternion.hpp>

#include <dualquat/config.hpp>
#include <dualquat/conversions.hpp>
#include <dualquat/dual_quaternion.hpp>
#include <dualquat/interpolation.hpp>
#include <dualquat/power.hpp>
#include <dualquat/quaternion.hpp>
#include <dualquat/vector3.hpp>

#if !defined(GLM_VERSION) || GLM_VERSION < 990
#error "dualquat/glm.hpp needs GLM 0.9.9 or newer (glm::qua and glm::qualifier)"
#endif

// Only for this include, and only if the user has not decided (see the file's note).
#ifdef GLM_ENABLE_EXPERIMENTAL
#include <glm/gtx/dual_quaternion.hpp>
#else
#define GLM_ENABLE_EXPERIMENTAL
#include <glm/gtx/dual_quaternion.hpp>
#undef GLM_ENABLE_EXPERIMENTAL
#endif

namespace dualquat {
inline namespace DUALQUAT_ABI {

// ---- GLM -> dualquat

/// The quaternion w + x i + y j + z k of a glm::qua, read by field name (GLM stores w last
/// unless GLM_FORCE_QUAT_DATA_WXYZ; ours is w first). Exact.
template <class T, glm::qualifier Q>
[[nodiscard]] constexpr Quaternion<T> from_glm(const glm::qua<T, Q>& q) noexcept {
    return {q.w, q.x, q.y, q.z};
}

/// A glm::vec3 as a Vector3. Exact.
template <class T, glm::qualifier Q>
[[nodiscard]] constexpr Vector3<T> from_glm(const glm::vec<3, T, Q>& v) noexcept {
    return {v.x, v.y, v.z};
}

/// A glm::tdualquat (glm::dualquat, glm::ddualquat) as a DualQuaternion: real and dual part by
/// name. GLM uses our convention (its `tdualquat(q, t)` is r + eps 1/2 t r), so the transform is
/// the same. Exact.
template <class T, glm::qualifier Q>
[[nodiscard]] constexpr DualQuaternion<T> from_glm(const glm::tdualquat<T, Q>& z) noexcept {
    return {from_glm(z.real), from_glm(z.dual)};
}

/// @brief The rigid transform of a glm::mat4 (column-major, `m[col][row]`, translation in
/// `m[3]`): from_matrix() of its 16 entries, copied field by field in its column-major order.
/// A matrix with scale or shear gives its nearest rotation (the scale is dropped); the last row
/// is ignored. See from_matrix().
/// @pre The upper-left 3x3 block has a positive determinant (checked by DUALQUAT_ASSERT).
template <class T, glm::qualifier Q>
[[nodiscard]] DualQuaternion<T> from_glm(const glm::mat<4, 4, T, Q>& m) {
    const std::array<T, 16> a = {m[0].x, m[0].y, m[0].z, m[0].w,   // column 0
                                 m[1].x, m[1].y, m[1].z, m[1].w,   // column 1
                                 m[2].x, m[2].y, m[2].z, m[2].w,   // column 2
                                 m[3].x, m[3].y, m[3].z, m[3].w};  // column 3: t, 1
    return dualquat::from_matrix(a);
}

// ---- dualquat -> GLM

/// A Quaternion as a glm::qua<T, Q> (default glm::defaultp), by field name: the (scalar,
/// vector) constructor means w and (x, y, z) in every GLM version and configuration, unlike
/// the four-scalar one. Exact.
template <class T, glm::qualifier Q = glm::defaultp>
[[nodiscard]] constexpr glm::qua<T, Q> to_glm(const Quaternion<T>& q) noexcept {
    return glm::qua<T, Q>(q.w, glm::vec<3, T, Q>(q.x, q.y, q.z));
}

/// A Vector3 as a glm::vec<3, T, Q> (default glm::defaultp). Exact.
template <class T, glm::qualifier Q = glm::defaultp>
[[nodiscard]] constexpr glm::vec<3, T, Q> to_glm(const Vector3<T>& v) noexcept {
    return glm::vec<3, T, Q>(v.x, v.y, v.z);
}

/// A DualQuaternion as a glm::tdualquat<T, Q> (default glm::defaultp; glm::dualquat for
/// float). Exact.
template <class T, glm::qualifier Q = glm::defaultp>
[[nodiscard]] constexpr glm::tdualquat<T, Q> to_glm(const DualQuaternion<T>& z) noexcept {
    return glm::tdualquat<T, Q>(to_glm<T, Q>(z.real), to_glm<T, Q>(z.dual));
}

/// @brief The homogeneous matrix [R t; 0 1] as a glm::mat4 (to_matrix(), entry by entry:
/// `m[col][row] == to_matrix(z)[4 * col + row]`), ready for glUniformMatrix4fv.
/// @pre zeta unit.
template <class T, glm::qualifier Q = glm::defaultp>
[[nodiscard]] constexpr glm::mat<4, 4, T, Q> to_glm_mat4(
    const DualQuaternion<T>& unit_dq) noexcept {
    using Column = glm::vec<4, T, Q>;
    const std::array<T, 16> a = dualquat::to_matrix(unit_dq);
    return glm::mat<4, 4, T, Q>(Column(a[0], a[1], a[2], a[3]), Column(a[4], a[5], a[6], a[7]),
                                Column(a[8], a[9], a[10], a[11]),
                                Column(a[12], a[13], a[14], a[15]));
}

/// to_glm_mat4() of a glm::tdualquat: the same matrix, with the argument's qualifier.
/// @pre zeta unit.
template <class T, glm::qualifier Q>
[[nodiscard]] constexpr glm::mat<4, 4, T, Q> to_glm_mat4(
    const glm::tdualquat<T, Q>& unit_dq) noexcept {
    return to_glm_mat4<T, Q>(from_glm(unit_dq));
}

// ---- the operations on GLM types. Each converts its arguments exactly, calls the native
// function and converts back exactly: the result is bit for bit that of the native call.

/// sclerp() on glm::tdualquat: A (A* B')^t, constant twist, bi-invariant.
/// @pre a, b unit.
template <class T, glm::qualifier Q>
[[nodiscard]] glm::tdualquat<T, Q> sclerp(const glm::tdualquat<T, Q>& a,
                                          const glm::tdualquat<T, Q>& b, scalar_t<T> t) {
    return to_glm<T, Q>(dualquat::sclerp(from_glm(a), from_glm(b), t));
}

/// seplerp() on glm::tdualquat: SLERP of the rotation, the translation on the chord.
/// @pre a, b unit.
template <class T, glm::qualifier Q>
[[nodiscard]] glm::tdualquat<T, Q> seplerp(const glm::tdualquat<T, Q>& a,
                                           const glm::tdualquat<T, Q>& b, scalar_t<T> t) {
    return to_glm<T, Q>(dualquat::seplerp(from_glm(a), from_glm(b), t));
}

/// @brief dlb() on glm::tdualquat: normalize((1 - t) A + t B') with the dual-number norm.
/// Unlike glm::lerp(dualquat) it is normalized (r.d = 0) and takes t outside [0, 1].
/// @pre a, b unit.
template <class T, glm::qualifier Q>
[[nodiscard]] glm::tdualquat<T, Q> dlb(const glm::tdualquat<T, Q>& a, const glm::tdualquat<T, Q>& b,
                                       scalar_t<T> t) {
    return to_glm<T, Q>(dualquat::dlb(from_glm(a), from_glm(b), t));
}

/// kenlerp() on glm::tdualquat: beta = 0 is SEP, beta = 1 is ScLERP.
/// @pre a, b unit.
template <class T, glm::qualifier Q>
[[nodiscard]] glm::tdualquat<T, Q> kenlerp(const glm::tdualquat<T, Q>& a,
                                           const glm::tdualquat<T, Q>& b, scalar_t<T> t,
                                           scalar_t<T> beta) {
    return to_glm<T, Q>(dualquat::kenlerp(from_glm(a), from_glm(b), t, beta));
}

/// pow() on glm::tdualquat: zeta^e of this exact element (no sign flip).
/// @pre zeta unit.
template <class T, glm::qualifier Q>
[[nodiscard]] glm::tdualquat<T, Q> pow(const glm::tdualquat<T, Q>& unit_dq, scalar_t<T> e) {
    return to_glm<T, Q>(dualquat::pow(from_glm(unit_dq), e));
}

/// @brief normalize() on glm::tdualquat: division by the dual-number norm, so |r| = 1 and
/// r.d = 0 afterwards (glm::normalize divides by |r| only). Call it qualified (file note).
/// @pre r != 0 and finite.
template <class T, glm::qualifier Q>
[[nodiscard]] glm::tdualquat<T, Q> normalize(const glm::tdualquat<T, Q>& z) {
    return to_glm<T, Q>(dualquat::normalize(from_glm(z)));
}

/// @brief transform_point() on GLM types: R p + t (the same as GLM's `dq * p`, in closed form).
/// The result has the point's qualifier P, which may differ from the dual quaternion's (in
/// GLM, glm::dualquat is always highp while glm::vec3 follows GLM_FORCE_DEFAULT_ALIGNED_GENTYPES).
/// @pre zeta unit.
template <class T, glm::qualifier Q, glm::qualifier P>
[[nodiscard]] constexpr glm::vec<3, T, P> transform_point(const glm::tdualquat<T, Q>& unit_dq,
                                                          const glm::vec<3, T, P>& p) noexcept {
    return to_glm<T, P>(dualquat::transform_point(from_glm(unit_dq), from_glm(p)));
}

/// @brief transform_vector() on GLM types: R v, never translated (GLM's `dq * vec4(v, 0)`
/// translates it anyway). The result has the vector's qualifier P.
/// @pre zeta unit.
template <class T, glm::qualifier Q, glm::qualifier P>
[[nodiscard]] constexpr glm::vec<3, T, P> transform_vector(const glm::tdualquat<T, Q>& unit_dq,
                                                           const glm::vec<3, T, P>& v) noexcept {
    return to_glm<T, P>(dualquat::transform_vector(from_glm(unit_dq), from_glm(v)));
}

}  // namespace DUALQUAT_ABI
}  // namespace dualquat

#endif  // DUALQUAT_GLM_HPP
