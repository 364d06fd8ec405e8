// Tests of the GLM adapter <dualquat/glm.hpp>: exact round trips of every type, agreement with
// GLM's own functions where GLM is right, the GLM-typed operations equal to the native ones bit
// for bit, the traps of GLM that the adapter avoids, types, preconditions and constexpr.
//
// This file is compiled into dualquat_tests with GLM's default configuration, and again, as it
// is, into one executable per other GLM configuration (tests/glm/CMakeLists.txt:
// GLM_FORCE_QUAT_DATA_WXYZ, aligned default types, GLM_FORCE_PRECISION_*, ...). They must be
// separate executables: GLM's configuration macros change the definitions of GLM's classes,
// and two translation units of one program that disagree on them violate the ODR (see
// tests/glm/CMakeLists.txt for what that does at -O0). DUALQUAT_TEST_GLM_CONFIG names the
// configuration in failure messages.
//
// DUALQUAT_REPORT=1 prints the worst differences to GLM's functions at exit.

// Before the first GLM include: did the user (the build) define GLM_ENABLE_EXPERIMENTAL?
#ifdef GLM_ENABLE_EXPERIMENTAL
#define DQ_TEST_USER_EXPERIMENTAL 1
#else
#define DQ_TEST_USER_EXPERIMENTAL 0
#endif

#include <dualquat/glm.hpp>  // first of all GLM includes: it must need nothing before it

// The header defines GLM_ENABLE_EXPERIMENTAL for its own gtx include only.
#if defined(GLM_ENABLE_EXPERIMENTAL) != DQ_TEST_USER_EXPERIMENTAL
#error "dualquat/glm.hpp changed whether GLM_ENABLE_EXPERIMENTAL is defined"
#endif

#include <array>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <random>
#include <stdexcept>
#include <type_traits>
#include <utility>

#include <doctest/doctest.h>
#include <glm/gtc/matrix_transform.hpp>  // glm::translate

#include "support/test_support.hpp"

#ifndef DUALQUAT_TEST_GLM_CONFIG
#define DUALQUAT_TEST_GLM_CONFIG "default"
#endif

namespace {

using namespace dualquat_test;
template <class T>
using DQ = dq::DualQuaternion<T>;

const char* const kConfig = DUALQUAT_TEST_GLM_CONFIG;

// ---- bits and values

template <class T>
using Bits = std::conditional_t<sizeof(T) == 4, std::uint32_t, std::uint64_t>;

template <class T>
Bits<T> bits(T x) {
    Bits<T> u;
    std::memcpy(&u, &x, sizeof u);
    return u;
}
template <class T>
T from_bits(Bits<T> u) {
    T x;
    std::memcpy(&x, &u, sizeof x);
    return x;
}

template <class T>
bool same(const dq::Quaternion<T>& a, const dq::Quaternion<T>& b) {
    return bits(a.w) == bits(b.w) && bits(a.x) == bits(b.x) && bits(a.y) == bits(b.y) &&
           bits(a.z) == bits(b.z);
}
template <class T>
bool same(const dq::Vector3<T>& a, const dq::Vector3<T>& b) {
    return bits(a.x) == bits(b.x) && bits(a.y) == bits(b.y) && bits(a.z) == bits(b.z);
}
template <class T>
bool same(const DQ<T>& a, const DQ<T>& b) {
    return same(a.real, b.real) && same(a.dual, b.dual);
}

/// Special values (signed zeros, subnormals, extremes, infinities, NaNs with a payload) first,
/// then random bit patterns (std::mt19937_64 is specified bit for bit).
template <class T>
class ValuePool {
public:
    explicit ValuePool(std::uint64_t seed) : bits_(seed) {}
    T next() {
        using L = std::numeric_limits<T>;
        const std::array<T, 14> special = {
            T(0),           -T(0),        T(1),          T(-0.1),       L::denorm_min(),
            -L::min(),      L::max(),     L::lowest(),   L::infinity(), -L::infinity(),
            L::quiet_NaN(), L::epsilon(), payload_nan(), T(1e-30)};
        if (i_ < special.size()) return special[i_++];
        return from_bits<T>(static_cast<Bits<T>>(bits_()));
    }

private:
    static T payload_nan() {
        return from_bits<T>(sizeof(T) == 4 ? Bits<T>(0x7fc01234u) : Bits<T>(0x7ff8000000001234u));
    }
    std::mt19937_64 bits_;
    std::size_t i_ = 0;
};

// ---- GLM values built by field name (never the four-scalar constructor: its order is one of
// the configuration-dependent things under test)

template <class T, glm::qualifier Q>
glm::qua<T, Q> glm_quat(T w, T x, T y, T z) {
    glm::qua<T, Q> q{};
    q.w = w;
    q.x = x;
    q.y = y;
    q.z = z;
    return q;
}

template <class T, glm::qualifier Q>
T entry(const glm::mat<4, 4, T, Q>& m, int c, int r) {
    return m[static_cast<glm::length_t>(c)][static_cast<glm::length_t>(r)];
}

/// max |a - b| over the 16 entries, in long double; NaN if any is NaN.
template <class T, glm::qualifier Q, glm::qualifier P>
real max_diff(const glm::mat<4, 4, T, Q>& a, const glm::mat<4, 4, T, P>& b) {
    real m = 0;
    for (int c = 0; c < 4; ++c) {
        for (int r = 0; r < 4; ++r) {
            m = worst(m, std::fabs(static_cast<real>(entry(a, c, r)) -
                                   static_cast<real>(entry(b, c, r))));
        }
    }
    return m;
}

template <class T, glm::qualifier Q>
real distance(const glm::vec<3, T, Q>& a, const glm::vec<3, T, Q>& b) {
    return ref::norm(ref::of(dq::from_glm(a)) - ref::of(dq::from_glm(b)));
}

template <class T>
dq::Vector3<T> random_translation(Rng& rng, double h = 10) {
    return ref::to<T>(random_vector(rng, h));
}

/// Every qualifier GLM has in this configuration (defaultp is one of them).
template <class T, template <class, glm::qualifier> class Check>
void for_each_qualifier() {
    Check<T, glm::packed_highp>::run();
    Check<T, glm::packed_mediump>::run();
    Check<T, glm::packed_lowp>::run();
#if GLM_CONFIG_ALIGNED_GENTYPES == GLM_ENABLE
    Check<T, glm::aligned_highp>::run();
    Check<T, glm::aligned_lowp>::run();
#endif
}

// ---- round trips

template <class T, glm::qualifier Q>
struct RoundTrips {
    static void run() {
        CAPTURE(kConfig);
        CAPTURE(static_cast<int>(Q));
        ValuePool<T> pool{0x5eed0001u + static_cast<unsigned>(Q)};
        for (int i = 0; i < 200; ++i) {
            CAPTURE(i);
            const T w = pool.next(), x = pool.next(), y = pool.next(), z = pool.next();
            const T dw = pool.next(), dx = pool.next(), dy = pool.next(), dz = pool.next();

            // GLM -> ours -> GLM, every field by name, bit for bit.
            const glm::qua<T, Q> gq = glm_quat<T, Q>(w, x, y, z);
            const dq::Quaternion<T> q = dq::from_glm(gq);
            CHECK(same(q, dq::Quaternion<T>{w, x, y, z}));
            const glm::qua<T, Q> gq2 = dq::to_glm<T, Q>(q);
            CHECK(same(dq::Quaternion<T>{gq2.w, gq2.x, gq2.y, gq2.z}, q));

            const glm::vec<3, T, Q> gv(x, y, z);
            const dq::Vector3<T> v = dq::from_glm(gv);
            CHECK(same(v, dq::Vector3<T>{x, y, z}));
            const glm::vec<3, T, Q> gv2 = dq::to_glm<T, Q>(v);
            CHECK(same(dq::Vector3<T>{gv2.x, gv2.y, gv2.z}, v));

            const glm::tdualquat<T, Q> gz(gq, glm_quat<T, Q>(dw, dx, dy, dz));
            const DQ<T> zeta = dq::from_glm(gz);
            CHECK(same(zeta, DQ<T>{{w, x, y, z}, {dw, dx, dy, dz}}));
            const glm::tdualquat<T, Q> gz2 = dq::to_glm<T, Q>(zeta);
            CHECK(same(dq::from_glm(gz2.real), q));
            CHECK(same(dq::Quaternion<T>{gz2.dual.w, gz2.dual.x, gz2.dual.y, gz2.dual.z},
                       dq::Quaternion<T>{dw, dx, dy, dz}));

            // ours -> GLM -> ours
            CHECK(same(dq::from_glm(dq::to_glm<T, Q>(q)), q));
            CHECK(same(dq::from_glm(dq::to_glm<T, Q>(v)), v));
            CHECK(same(dq::from_glm(dq::to_glm<T, Q>(zeta)), zeta));
        }
    }
};

template <class T, glm::qualifier Q>
struct MatrixChecks {
    static void run() {
        CAPTURE(kConfig);
        CAPTURE(static_cast<int>(Q));
        Rng rng{0x6d617434u};
        for (int i = 0; i < 200; ++i) {
            CAPTURE(i);
            const DQ<T> z = random_pose<T>(rng);
            const std::array<T, 16> a = dq::to_matrix(z);
            const glm::mat<4, 4, T, Q> m = dq::to_glm_mat4<T, Q>(z);
            bool same_entries = true;
            for (int c = 0; c < 4; ++c) {
                for (int r = 0; r < 4; ++r) {
                    same_entries = same_entries && bits(entry(m, c, r)) ==
                                                       bits(a[static_cast<std::size_t>(4 * c + r)]);
                }
            }
            CHECK(same_entries);  // m[col][row] == to_matrix(z)[4 col + row], bit for bit
            // from_glm(mat4) is from_matrix of the same 16 numbers, bit for bit.
            CHECK(same(dq::from_glm(m), dq::from_matrix(a)));
            // A rigid matrix comes back as its pose (from_matrix's accuracy).
            CHECK(dq::from_glm(m) == approx_pose(z, single_op_tol<T>()));
            CHECK(max_diff(dq::to_glm_mat4<T, Q>(dq::from_glm(m)), m) <=
                  static_cast<real>(single_op_tol<T>()) * worst(real(1), translation_norm(z)));
            // With scale: the nearest rotation, the scale dropped (m[3] is t either way).
            const glm::mat<4, 4, T, Q> scaled = glm::scale(m, glm::vec<3, T, Q>(T(2), T(2), T(2)));
            CHECK(dq::from_glm(scaled) == approx_pose(z, single_op_tol<T>()));
        }
    }
};

// ---- agreement with GLM where GLM is right

template <class T, glm::qualifier Q>
struct GlmAgreement {
    static void run() {
        CAPTURE(kConfig);
        CAPTURE(static_cast<int>(Q));
        const real tol = static_cast<real>(single_op_tol<T>());
        real& e_mat4_cast = worst_error<T>("glm::mat4_cast(q) vs to_glm_mat4(from_rotation)");
        real& e_translate = worst_error<T>("glm::translate(1, t) vs to_glm_mat4(from_translation)");
        real& e_ctor = worst_error<T>("glm::tdualquat(q, t) vs to_glm(from_rotation_translation)");
        real& e_point = worst_error<T>("glm dq * vec3 vs transform_point");
        real& e_dlb = worst_error<T>("glm::normalize(glm::lerp) minus its r.d part vs dlb");
        Rng rng{0x61677265u};
        for (int i = 0; i < 300; ++i) {
            CAPTURE(i);
            const glm::qua<T, Q> gq = dq::to_glm<T, Q>(random_unit_quaternion<T>(rng));
            const glm::vec<3, T, Q> gt = dq::to_glm<T, Q>(random_translation<T>(rng));
            const real scale = worst(real(1), ref::norm(ref::of(dq::from_glm(gt))));

            // glm::mat4_cast: the rotation matrix of q.
            const real d_rot = max_diff(glm::mat4_cast(gq),
                                        dq::to_glm_mat4<T, Q>(dq::from_rotation(dq::from_glm(gq))));
            e_mat4_cast = worst(e_mat4_cast, d_rot);
            CHECK(d_rot <= tol);

            // glm::translate of the identity.
            const real d_tr =
                max_diff(glm::translate(glm::mat<4, 4, T, Q>(T(1)), gt),
                         dq::to_glm_mat4<T, Q>(dq::from_translation(dq::from_glm(gt)))) /
                scale;
            e_translate = worst(e_translate, d_tr);
            CHECK(d_tr <= tol);

            // GLM's constructor tdualquat(q, t) is r + eps 1/2 t r, our convention.
            const glm::tdualquat<T, Q> gz(gq, gt);
            const DQ<T> z = dq::from_rotation_translation(dq::from_glm(gq), dq::from_glm(gt));
            CHECK(dq::from_glm(gz) == approx_dq(z, single_op_tol<T>()).record(e_ctor));

            // dq * vec3 is R p + t.
            const glm::vec<3, T, Q> gp = dq::to_glm<T, Q>(random_translation<T>(rng));
            const real d_p = distance(gz * gp, dq::transform_point(gz, gp)) /
                             worst(scale, ref::norm(ref::of(dq::from_glm(gp))));
            e_point = worst(e_point, d_p);
            CHECK(d_p <= tol);

            // GLM's DLB (glm::lerp, then glm::normalize) is ours once the part of d along r,
            // which glm::normalize leaves, is projected out: d - (r.d) r for |r| = 1.
            const glm::tdualquat<T, Q> ga = dq::to_glm<T, Q>(random_pose<T>(rng));
            const glm::tdualquat<T, Q> gb = dq::to_glm<T, Q>(random_pose<T>(rng));
            const T t = rng.uniform(T(0), T(1));  // glm::lerp asserts t in [0, 1]
            // (The projection is done in our types: GLM 0.9.9.8's qua - qua does not compile
            // for aligned types with GLM_FORCE_INTRINSICS.)
            DQ<T> by_glm = dq::from_glm(glm::normalize(glm::lerp(ga, gb, t)));
            by_glm.dual = by_glm.dual - dq::dot(by_glm.real, by_glm.dual) * by_glm.real;
            CHECK(by_glm ==
                  approx_dq(dq::from_glm(dq::dlb(ga, gb, t)), single_op_tol<T>()).record(e_dlb));
        }
    }
};

// ---- the operations on GLM types are the native ones, bit for bit

template <class T, glm::qualifier Q>
struct SameAsNative {
    static void run() {
        CAPTURE(kConfig);
        CAPTURE(static_cast<int>(Q));
        using G = glm::tdualquat<T, Q>;
        const auto g = [](const DQ<T>& z) { return dq::to_glm<T, Q>(z); };
        const auto n = [](const G& z) { return dq::from_glm(z); };
        Rng rng{0x6e617469u};
        for (int i = 0; i < 200; ++i) {
            CAPTURE(i);
            // Random poses with random signs (half the pairs need the shortest-path flip, and
            // half the single poses have w < 0), every fourth pair close together.
            const DQ<T> a = random_pose<T>(rng);
            const DQ<T> b =
                (i % 4 == 0) ? pose_with_relative_angle(rng, a, 1e-4, 1e-3) : random_pose<T>(rng);
            const T t = rng.uniform(T(-0.5), T(1.5));
            const T beta = rng.uniform(T(-1), T(2));
            const T e = rng.uniform(T(-2), T(2));
            CHECK(same(n(dq::sclerp(g(a), g(b), t)), dq::sclerp(a, b, t)));
            CHECK(same(n(dq::seplerp(g(a), g(b), t)), dq::seplerp(a, b, t)));
            CHECK(same(n(dq::dlb(g(a), g(b), t)), dq::dlb(a, b, t)));
            CHECK(same(n(dq::kenlerp(g(a), g(b), t, beta)), dq::kenlerp(a, b, t, beta)));
            CHECK(same(n(dq::pow(g(a), e)), dq::pow(a, e)));
            // normalize: any zeta with r != 0 (here scaled, with a component of d along r).
            const DQ<T> messy = {rng.uniform(T(0.1), T(3)) * a.real,
                                 a.dual + rng.uniform(T(-1), T(1)) * a.real};
            CHECK(same(n(dq::normalize(g(messy))), dq::normalize(messy)));
            const dq::Vector3<T> p = random_translation<T>(rng);
            CHECK(same(dq::from_glm(dq::transform_point(g(a), dq::to_glm<T, Q>(p))),
                       dq::transform_point(a, p)));
            CHECK(same(dq::from_glm(dq::transform_vector(g(a), dq::to_glm<T, Q>(p))),
                       dq::transform_vector(a, p)));
            // A point of the default qualifier with a dual quaternion of another one.
            CHECK(same(dq::from_glm(dq::transform_point(g(a), dq::to_glm(p))),
                       dq::transform_point(a, p)));
            CHECK(max_diff(dq::to_glm_mat4(g(a)), dq::to_glm_mat4<T, Q>(a)) == real(0));
        }
    }
};

// ---- types, overloads, deduction

template <class A, class B>
constexpr bool same_type = std::is_same_v<A, B>;

// Conversions: our types from GLM, glm::defaultp (or the qualifier named) to GLM.
static_assert(same_type<decltype(dq::from_glm(std::declval<glm::qua<float, glm::lowp>>())),
                        dq::Quaternion<float>>);
static_assert(same_type<decltype(dq::from_glm(std::declval<glm::dvec3>())), dq::Vector3<double>>);
static_assert(same_type<decltype(dq::from_glm(std::declval<glm::ddualquat>())), DQ<double>>);
static_assert(same_type<decltype(dq::from_glm(std::declval<glm::mat4>())), DQ<float>>);
static_assert(same_type<decltype(dq::to_glm(std::declval<dq::Quaterniond>())),
                        glm::qua<double, glm::defaultp>>);
static_assert(same_type<decltype(dq::to_glm(std::declval<dq::Vector3f>())),
                        glm::vec<3, float, glm::defaultp>>);
static_assert(same_type<decltype(dq::to_glm(std::declval<dq::DualQuaternionf>())),
                        glm::tdualquat<float, glm::defaultp>>);
static_assert(same_type<decltype(dq::to_glm<float, glm::lowp>(std::declval<dq::DualQuaternionf>())),
                        glm::lowp_dualquat>);
static_assert(same_type<decltype(dq::to_glm_mat4(std::declval<dq::DualQuaterniond>())),
                        glm::mat<4, 4, double, glm::defaultp>>);

// Operations on GLM types keep the argument's qualifier; the scalars are not deduced (a double
// literal, an int for a float type); a point keeps its own qualifier.
static_assert(same_type<decltype(dq::sclerp(std::declval<glm::dualquat>(),
                                            std::declval<glm::dualquat>(), 0.5)),
                        glm::dualquat>);
static_assert(same_type<decltype(dq::seplerp(std::declval<glm::lowp_ddualquat>(),
                                             std::declval<glm::lowp_ddualquat>(), 1)),
                        glm::lowp_ddualquat>);
static_assert(same_type<decltype(dq::dlb(std::declval<glm::ddualquat>(),
                                         std::declval<glm::ddualquat>(), 0.25)),
                        glm::ddualquat>);
static_assert(same_type<decltype(dq::kenlerp(std::declval<glm::dualquat>(),
                                             std::declval<glm::dualquat>(), 0.5, 1)),
                        glm::dualquat>);
static_assert(
    same_type<decltype(dq::pow(std::declval<glm::mediump_dualquat>(), 2)), glm::mediump_dualquat>);
static_assert(same_type<decltype(dq::normalize(std::declval<glm::dualquat>())), glm::dualquat>);
static_assert(same_type<decltype(dq::transform_point(std::declval<glm::dualquat>(),
                                                     std::declval<glm::vec3>())),
                        glm::vec3>);
static_assert(same_type<decltype(dq::transform_vector(std::declval<glm::ddualquat>(),
                                                      std::declval<glm::lowp_dvec3>())),
                        glm::lowp_dvec3>);
static_assert(same_type<decltype(dq::to_glm_mat4(std::declval<glm::lowp_dualquat>())),
                        glm::mat<4, 4, float, glm::lowp>>);

// The native overloads are untouched by the GLM ones (no ambiguity, same return types).
static_assert(same_type<decltype(dq::sclerp(std::declval<dq::DualQuaternionf>(),
                                            std::declval<dq::DualQuaternionf>(), 0.5)),
                        dq::DualQuaternionf>);
static_assert(
    same_type<decltype(dq::normalize(std::declval<dq::DualQuaterniond>())), dq::DualQuaterniond>);
static_assert(same_type<decltype(dq::normalize(std::declval<dq::Quaterniond>())), dq::Quaterniond>);
static_assert(
    same_type<decltype(dq::pow(std::declval<dq::DualQuaternionf>(), 2)), dq::DualQuaternionf>);
static_assert(same_type<decltype(dq::transform_point(std::declval<dq::DualQuaterniond>(),
                                                     std::declval<dq::Vector3d>())),
                        dq::Vector3d>);

// The conversions that cannot fail do not throw.
static_assert(noexcept(dq::from_glm(std::declval<glm::dualquat>())));
static_assert(noexcept(dq::to_glm(std::declval<dq::DualQuaterniond>())));
static_assert(noexcept(dq::to_glm_mat4(std::declval<dq::DualQuaterniond>())));

// ---- constexpr, where GLM's constructors are constexpr in this configuration

#if GLM_CONFIG_CONSTEXP == GLM_ENABLE
constexpr dq::Quaterniond kQ{0.5, -0.5, 0.25, 0.75};
constexpr DQ<double> kZ =
    dq::from_rotation_translation(dq::Quaterniond{0, 1, 0, 0}, dq::Vector3d{1, 2, 3});
static_assert(dq::to_glm(kQ).w == 0.5 && dq::to_glm(kQ).x == -0.5 && dq::to_glm(kQ).z == 0.75);
static_assert(dq::from_glm(dq::to_glm(kQ)) == kQ);
static_assert(dq::from_glm(dq::to_glm(dq::Vector3d{1, 2, 3})) == dq::Vector3d{1, 2, 3});
static_assert(dq::from_glm(dq::to_glm(kZ)) == kZ);
static_assert(dq::from_glm(dq::transform_point(dq::to_glm(kZ), glm::dvec3(1, 1, 1))) ==
              dq::Vector3d{2, 1, 2});  // rotate by pi about x, then translate
constexpr glm::mat<4, 4, double, glm::defaultp> kM = dq::to_glm_mat4(kZ);
static_assert(kM[3][1] == 2 && kM[1][1] == -1);  // (GLM's non-const mat4::operator[] is not)
#endif

}  // namespace

TEST_SUITE("glm") {
    TEST_CASE_TEMPLATE(
        "quaternions, vectors and dual quaternions round-trip bit for bit by field name", T, float,
        double) {
        for_each_qualifier<T, RoundTrips>();
    }

    TEST_CASE_TEMPLATE("to_glm_mat4 is to_matrix entry by entry and from_glm(mat4) is from_matrix",
                       T, float, double) {
        for_each_qualifier<T, MatrixChecks>();
    }

    TEST_CASE_TEMPLATE("the conversions agree with GLM's own functions where GLM is right", T,
                       float, double) {
        for_each_qualifier<T, GlmAgreement>();
    }

    TEST_CASE_TEMPLATE("GLM's traps: glm::normalize keeps r.d, dq * vec4 translates directions", T,
                       float, double) {
        using GDQ = glm::tdualquat<T, glm::defaultp>;
        Rng rng{0x74726170u};
        for (int i = 0; i < 50; ++i) {
            CAPTURE(i);
            const DQ<T> a = random_pose<T>(rng);
            const DQ<T> b = pose_with_relative_angle(rng, a, 2.0944);  // 120 degrees apart
            // (1 - t) A + t B is not unit, and its r.d is not 0.
            const GDQ blend = glm::lerp(dq::to_glm(a), dq::to_glm(b), T(0.5));
            const GDQ by_glm = glm::normalize(blend);
            const GDQ by_us = dq::normalize(blend);
            const real scale = worst(real(1), translation_norm(dq::from_glm(by_us)));
            const real r_dot_d = static_cast<real>(glm::dot(by_glm.real, by_glm.dual));
            CHECK(std::fabs(r_dot_d) / scale > real(1e-3));
            CHECK(unit_defect(dq::from_glm(by_us)) <= static_cast<real>(unit_tol<T>()));
            // The same transform either way (the removed part of d carries none).
            CHECK(dq::from_glm(by_glm) == approx_pose(dq::from_glm(by_us), single_op_tol<T>()));

            // Directions: GLM's dq * vec4(v, 0) is R v + t; transform_vector is R v.
            const GDQ g = dq::to_glm(a);
            const glm::vec<3, T, glm::defaultp> v = dq::to_glm(random_translation<T>(rng, 1));
            const glm::vec<4, T, glm::defaultp> by_glm4 =
                g * glm::vec<4, T, glm::defaultp>(v, T(0));
            const glm::vec<3, T, glm::defaultp> rotated = dq::transform_vector(g, v);
            const glm::vec<4, T, glm::defaultp> by_matrix =
                dq::to_glm_mat4(g) * glm::vec<4, T, glm::defaultp>(v, T(0));
            CHECK(distance(rotated, glm::vec<3, T, glm::defaultp>(by_matrix)) <=
                  static_cast<real>(single_op_tol<T>()));
            CHECK(distance(glm::vec<3, T, glm::defaultp>(by_glm4), dq::transform_point(g, v)) <=
                  static_cast<real>(single_op_tol<T>()) * scale);
            CHECK(distance(glm::vec<3, T, glm::defaultp>(by_glm4), rotated) > real(1e-2));
        }
    }

    TEST_CASE_TEMPLATE(
        "sclerp, seplerp, dlb, kenlerp, pow, normalize and transforms on GLM types are "
        "the native results bit for bit",
        T, float, double) {
        for_each_qualifier<T, SameAsNative>();
    }

    TEST_CASE_TEMPLATE("the operations on GLM types check the native preconditions", T, float,
                       double) {
        using G = glm::tdualquat<T, glm::defaultp>;
        const G unit = dq::to_glm(dq::from_translation(dq::Vector3<T>{T(1), T(2), T(3)}));
        const G twice = dq::to_glm(DQ<T>{{T(2), T(0), T(0), T(0)}, {T(0), T(0), T(0), T(0)}});
        const G zero = dq::to_glm(DQ<T>{{T(0), T(0), T(0), T(0)}, {T(1), T(0), T(0), T(0)}});
        CHECK_THROWS_AS((void)dq::sclerp(twice, unit, T(0.5)), std::logic_error);
        CHECK_THROWS_AS((void)dq::seplerp(unit, twice, T(0.5)), std::logic_error);
        CHECK_THROWS_AS((void)dq::dlb(twice, unit, T(0.5)), std::logic_error);
        CHECK_THROWS_AS((void)dq::kenlerp(unit, twice, T(0.5), T(0.5)), std::logic_error);
        CHECK_THROWS_AS((void)dq::pow(twice, T(0.5)), std::logic_error);
        CHECK_THROWS_AS((void)dq::normalize(zero), std::logic_error);
        // No rotation in a singular or reflecting block.
        glm::mat<4, 4, T, glm::defaultp> flat(T(1));
        flat[2][2] = T(0);
        glm::mat<4, 4, T, glm::defaultp> mirror(T(1));
        mirror[0][0] = T(-1);
        CHECK_THROWS_AS((void)dq::from_glm(flat), std::logic_error);
        CHECK_THROWS_AS((void)dq::from_glm(mirror), std::logic_error);
        // glm::lerp asserts t in [0, 1]; dlb extrapolates (and saturates) without complaint.
        CHECK(unit_defect(dq::from_glm(
                  dq::dlb(unit, dq::to_glm(dq::from_translation(dq::Vector3<T>{T(-1), T(0), T(0)})),
                          T(3)))) <= static_cast<real>(unit_tol<T>()));
    }

    TEST_CASE("the storage order of glm::qua is the one this configuration asks for") {
        // Not a test of the adapter but of the build: each configuration executable really has the
        // layout it claims, so the round trips above ran against it.
        CAPTURE(kConfig);
        const glm::quat q = glm_quat<float, glm::defaultp>(1, 2, 3, 4);
        float first = 0;
        // NOLINTNEXTLINE(bugprone-undefined-memory-manipulation): reads the layout on purpose
        std::memcpy(&first, &q, sizeof first);
#if GLM_VERSION_MAJOR == 0 && GLM_VERSION_MINOR == 9 && GLM_VERSION_PATCH == 9 && \
    GLM_VERSION_REVISION <= 8
#ifdef GLM_FORCE_QUAT_DATA_WXYZ
        CHECK(first == 1.0f);  // w first
#else
        CHECK(first == 2.0f);  // x first (0.9.9's default)
#endif
#else
        // GLM 1.x stores w first unless GLM_FORCE_QUAT_DATA_XYZW; not asserted for versions that
        // were not tested here.
        MESSAGE("GLM " << GLM_VERSION << " stores " << (first == 1.0f ? "w" : "x") << " first");
#endif
        // Whatever the layout, the names are what counts.
        CHECK(dq::from_glm(q) == dq::Quaternionf{1, 2, 3, 4});
    }

}  // TEST_SUITE
