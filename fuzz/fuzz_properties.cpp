// libFuzzer target: bytes mapped to finite unit inputs (poses, t, beta, exponents, points,
// scale/shear factors), every public function checked against the properties it documents, in
// float and double, within the core tolerances of MATH.md §7 (chained: 5e-5 float, 1e-11 double,
// translations relative to max(1, |t|); unit defect 1e-5 / 1e-12). Precondition checks are ON
// (an assertion on valid unit input is a finding too). A violation prints the property and
// traps, so libFuzzer keeps the input.
//
// Byte layout (fuzz_support.hpp BoundedReader: 16-bit little-endian words mapped to ranges;
// zeros past the end), reproduced by fuzz/make_corpus.py:
//   mode, signs,                      b's relation to a (below), bit 0/1: negate a/b
//   a: 4 words rotation, 1 byte scale code, 3 words translation
//   X: 3 words axis, 1 byte angle code, 1 word angle, 1 byte scale code, 3 words translation,
//      4 words rotation (b's own, mode 0)
//   t: 1 byte code, 1 word; beta: 1 byte code, 1 word; e1, e2: 2 words
//   p: 3 words; matrix factor: 3 words scale, 3 words shear
// mode % 8: 0 b independent (X is b's own rotation and translation); 1 b = a X with a relative
// angle 2^-k (k = angle code % 64); 2 angle pi - 2^-k; 3 angle 2 pi - 2^-k (the shortest path
// flips); 4 pure relative translation; 5 b = a (with signs: b = -a); 6 relative angle uniform
// in [0, pi]; 7 relative angle exactly pi (X = (0, axis)).
// Scale codes % 4: 0, 1, 1e3, 1e6 (the translation's magnitude).

#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <limits>
#include <optional>

// A violated precondition on valid unit input is a finding: print the input, then trap.
namespace dualquat_fuzz {
[[noreturn]] void precondition_failed(const char* cond, const char* msg, const char* file,
                                      int line) noexcept;
}
#define DUALQUAT_ASSERT(cond, msg) \
    ((cond) ? static_cast<void>(0) \
            : ::dualquat_fuzz::precondition_failed(#cond, msg, __FILE__, __LINE__))

#include <dualquat/batch.hpp>
#include <dualquat/dualquat.hpp>
#include <dualquat/glm.hpp>

#include "fuzz_support.hpp"

namespace {

using namespace dualquat_fuzz;

const real kPi = 3.141592653589793238462643383279502884L;

RefQuat unit_quat(BoundedReader& in) {
    RefQuat q{in.uniform(-1, 1), in.uniform(-1, 1), in.uniform(-1, 1), in.uniform(-1, 1)};
    const real n2 = q.w * q.w + q.x * q.x + q.y * q.y + q.z * q.z;
    if (n2 < real(1e-4)) {
        return {1, 0, 0, 0};
    }
    return scale(1 / std::sqrt(n2), q);
}

RefVec unit_axis(BoundedReader& in) {
    RefVec v{in.uniform(-1, 1), in.uniform(-1, 1), in.uniform(-1, 1)};
    const real n = norm(v);
    if (n < real(1e-2)) {
        return {0, 0, 1};
    }
    return {v.x / n, v.y / n, v.z / n};
}

real magnitude_of(std::uint8_t code) {
    constexpr std::array<real, 4> magnitudes = {0, 1, 1e3L, 1e6L};
    return magnitudes[code % 4u];
}

RefVec translation_of(BoundedReader& in) {
    const real m = magnitude_of(in.byte());
    return {m * in.uniform(-1, 1), m * in.uniform(-1, 1), m * in.uniform(-1, 1)};
}

/// t, beta: exact special values by code, else uniform on [lo, hi].
real parameter(BoundedReader& in, real lo, real hi) {
    const std::uint8_t code = in.byte();
    const real u = in.uniform(lo, hi);
    switch (code % 8) {
        case 0:
            return 0;
        case 1:
            return 1;
        case 2:
            return real(0.5);
        default:
            return u;
    }
}

/// The inputs in reference precision, decoded once.
struct Decoded {
    std::uint8_t mode;
    RefDq a, b;
    real t, beta, e1, e2;
    RefVec p;
    std::array<real, 3> scales, shears;
};

Decoded decode(const std::uint8_t* data, std::size_t size) {
    BoundedReader in(data, size);
    Decoded x{};
    x.mode = static_cast<std::uint8_t>(in.byte() % 8);
    const std::uint8_t signs = in.byte();
    const RefQuat ra = unit_quat(in);
    x.a = from_rt(ra, translation_of(in));
    const RefVec axis = unit_axis(in);
    const std::uint8_t angle_code = in.byte();
    const real u = in.uniform(0, 1);
    const RefVec tx = translation_of(in);
    const RefQuat rb = unit_quat(in);  // b's own rotation (mode 0)
    const real tiny = std::ldexp(real(1), -static_cast<int>(angle_code % 64));
    real angle = 0;
    switch (x.mode) {
        case 1:
            angle = tiny;
            break;
        case 2:
            angle = kPi - tiny;
            break;
        case 3:
            angle = 2 * kPi - tiny;
            break;
        case 6:
            angle = kPi * u;
            break;
        case 7:
            angle = kPi;
            break;
        default:
            break;
    }
    const real h = angle / 2;
    RefQuat rx = {std::cos(h), std::sin(h) * axis.x, std::sin(h) * axis.y, std::sin(h) * axis.z};
    if (x.mode == 7) {
        rx = {0, axis.x, axis.y, axis.z};  // exactly pi
    }
    switch (x.mode) {
        case 0:
            x.b = from_rt(rb, tx);  // independent
            break;
        case 4:
            x.b = mul(x.a, from_rt({1, 0, 0, 0}, tx));
            break;
        case 5:
            x.b = x.a;
            break;
        default:
            x.b = mul(x.a, from_rt(rx, tx));
            break;
    }
    if ((signs & 1u) != 0) {
        x.a = {scale(-1, x.a.r), scale(-1, x.a.d)};
    }
    if ((signs & 2u) != 0) {
        x.b = {scale(-1, x.b.r), scale(-1, x.b.d)};
    }
    x.t = parameter(in, -1, 2);
    x.beta = parameter(in, -1, 3);
    x.e1 = in.uniform(-1, 3);
    x.e2 = in.uniform(-1, 3);
    x.p = {in.uniform(-10, 10), in.uniform(-10, 10), in.uniform(-10, 10)};
    for (real& s : x.scales) {
        s = std::exp2(in.uniform(-2, 2));  // scale factors in [1/4, 4]
    }
    for (real& s : x.shears) {
        s = in.uniform(real(-0.5), real(0.5));
    }
    return x;
}

/// The input being checked, kept for precondition failures (which only know the condition).
struct Current {
    Decoded in;
    const char* precision;
};
Current& current() {
    static Current c{};
    return c;
}

template <class T>
struct Checker {
    const Decoded& in;
    dq::DualQuaternion<T> a, b;
    T t, beta;
    real scale;  // max(1, |t_a|, |t_b|): errors are absolute in the translations

    void print_input() const {
        std::fprintf(stderr, "[%s] mode %d, t = %.17Lg, beta = %.17Lg, e1 = %.17Lg, e2 = %.17Lg\n",
                     precision_name<T>(), static_cast<int>(in.mode), real(t), real(beta), in.e1,
                     in.e2);
        print("a", a);
        print("b", b);
    }
    void fail_with(const char* what, real error, real bar) const {
        print_input();
        fail(what, precision_name<T>(), error, bar);
    }
    /// error <= bar, where NaN (non-finite) fails.
    void check(real error, real bar, const char* what) const {
        if (!(error <= bar)) {
            fail_with(what, error, bar);
        }
    }
    void check_pose(const dq::DualQuaternion<T>& actual, const dq::DualQuaternion<T>& expected,
                    const char* what, real factor = 1) const {
        check(pose_error(actual, expected, scale), factor * chained_tol<T>(), what);
    }
    void check_element(const dq::DualQuaternion<T>& actual, const dq::DualQuaternion<T>& expected,
                       const char* what) const {
        check(element_error(actual, expected, scale), chained_tol<T>(), what);
    }
    /// A unit result: finite, defect within the unit-check tolerance (relative to the
    /// translations that went into it), and accepted by is_unit(), so that it can be passed on.
    void check_unit(const dq::DualQuaternion<T>& z, const char* what) const {
        check(unit_defect(z, scale), unit_tol<T>(), what);
        if (!dq::is_unit(z)) {
            fail_with(what, unit_defect(z), 0);
        }
    }
    /// sclerp's documented limit (interpolation.hpp): its r . d carries the rounding of the
    /// inputs' translations, eps max |t|, which is_unit() weighs against the result's own |d|.
    /// Accepted by is_unit() whenever that rounding is below a quarter of its tolerance.
    void check_unit_sclerp(const dq::DualQuaternion<T>& z, const char* what) const {
        check(unit_defect(z, scale), unit_tol<T>(), what);
        const real rounding = static_cast<real>(std::numeric_limits<T>::epsilon()) * 4 * scale;
        if (rounding <= static_cast<real>(dq::Tolerance<T>::unit()) / 4 && !dq::is_unit(z)) {
            fail_with(what, unit_defect(z), 0);
        }
    }
};

template <class T>
void interpolators(const Checker<T>& c) {
    const auto& a = c.a;
    const auto& b = c.b;
    const T t = c.t;
    const dq::DualQuaternion<T> s = dq::sclerp(a, b, t);
    const dq::DualQuaternion<T> e = dq::seplerp(a, b, t);
    const dq::DualQuaternion<T> d = dq::dlb(a, b, t);
    const dq::DualQuaternion<T> k = dq::kenlerp(a, b, t, c.beta);
    c.check_unit_sclerp(s, "sclerp output is unit");
    c.check_unit(e, "seplerp output is unit");
    c.check_unit(d, "dlb output is unit");
    c.check_unit(k, "kenlerp output is unit");

    c.check_pose(dq::sclerp(a, b, T(0)), a, "sclerp(a, b, 0) = a");
    c.check_pose(dq::sclerp(a, b, T(1)), b, "sclerp(a, b, 1) = b");
    c.check_pose(dq::seplerp(a, b, T(0)), a, "seplerp(a, b, 0) = a");
    c.check_pose(dq::seplerp(a, b, T(1)), b, "seplerp(a, b, 1) = b");
    c.check_pose(dq::dlb(a, b, T(0)), a, "dlb(a, b, 0) = a");
    c.check_pose(dq::dlb(a, b, T(1)), b, "dlb(a, b, 1) = b");
    c.check_pose(dq::kenlerp(a, b, T(0), c.beta), a, "kenlerp(a, b, 0, beta) = a");
    c.check_pose(dq::kenlerp(a, b, T(1), c.beta), b, "kenlerp(a, b, 1, beta) = b");

    // beta = 0 is SEP, beta = 1 is ScLERP; the rotation of all of them is SLERP.
    c.check_pose(dq::kenlerp(a, b, t, T(0)), e, "kenlerp(beta = 0) = seplerp");
    c.check_pose(dq::kenlerp(a, b, t, T(1)), s, "kenlerp(beta = 1) = sclerp");
    const dq::DualQuaternion<T> q = dq::from_rotation(dq::slerp(a.real, b.real, t));
    c.check_pose(dq::from_rotation(s.real), q, "rotation of sclerp = slerp");
    c.check_pose(dq::from_rotation(e.real), q, "rotation of seplerp = slerp");

    // Away from the sign ambiguity at a relative angle of pi, which way round is well defined:
    // sclerp is symmetric, and the relative motion is the same from both sides.
    const real w = std::fabs(real(dq::dot(a.real, b.real)));
    if (w >= real(1e-3)) {
        c.check_pose(dq::sclerp(b, a, T(1) - t), s, "sclerp(a, b, t) = sclerp(b, a, 1 - t)");
        c.check_pose(dq::seplerp(b, a, T(1) - t), e, "seplerp(a, b, t) = seplerp(b, a, 1 - t)");
    }
}

template <class T>
void algebra_and_conversions(const Checker<T>& c, const dq::DualQuaternion<T>& x) {
    const T e1 = static_cast<T>(c.in.e1);
    const T e2 = static_cast<T>(c.in.e2);

    // Screw parameters and the log of this element: near a full turn (w -> -1) both are
    // ill-conditioned by nature (the axis runs off like |t| / sin(theta / 2); in float 2 pi - theta
    // below ~1e-6 is not even representable in the angle), as their notes say. Checked on the
    // canonical representative (w >= 0), the one to use for analysis.
    const dq::DualQuaternion<T> xc = x.real.w < T(0) ? -x : x;
    c.check_element(dq::from_screw(dq::to_screw(xc)), xc, "from_screw(to_screw(x)) = x (w >= 0)");
    c.check_element(dq::exp(dq::log(xc)), xc, "exp(log(x)) = x (w >= 0)");

    c.check_element(dq::normalize(x), x, "normalize(x) = x for unit x");
    const std::optional<dq::DualQuaternion<T>> tn = dq::try_normalize(x);
    if (!tn) {
        c.fail_with("try_normalize(unit x) has a value", 0, 0);
    }
    c.check_element(*tn, x, "try_normalize(x) = x for unit x");
    c.check_element(dq::inverse(x), dq::conjugate(x), "inverse(x) = conjugate(x) for unit x");
    c.check_element(x * dq::conjugate(x), dq::DualQuaternion<T>::identity(), "x x* = 1");

    // log and non-integer powers of an element near a full turn are ill-conditioned (their size
    // grows like |t| / s, s = |v|) but finite wherever that size is representable: no
    // intermediate overflow.
    const real sv = std::sqrt(real(x.real.x) * real(x.real.x) + real(x.real.y) * real(x.real.y) +
                              real(x.real.z) * real(x.real.z));
    const real size = worst(real(1), translation_norm(x)) / (sv > 0 ? sv : real(1));
    if (size < real(std::numeric_limits<T>::max()) * real(1e-6)) {
        if (!all_finite(dq::log(x))) {
            c.fail_with("log(x) is finite where |t| / |v| is representable", size, 0);
        }
        if (!all_finite(dq::pow(x, e1))) {
            c.fail_with("pow(x, e) is finite where |t| / |v| is representable", size, 0);
        }
    }

    // Powers: of this element; the group law for the canonical (w >= 0) representative, where
    // no power is ill-conditioned; integer powers for either sign.
    c.check_element(dq::pow(x, T(1)), x, "pow(x, 1) = x");
    c.check_element(dq::pow(x, T(0)), dq::DualQuaternion<T>::identity(), "pow(x, 0) = 1");
    c.check_element(dq::pow(x, T(-1)), dq::conjugate(x), "pow(x, -1) = x*");
    c.check_element(dq::pow(x, T(2)), x * x, "pow(x, 2) = x x");
    const dq::DualQuaternion<T> p1 = dq::pow(xc, e1);
    c.check_unit(p1, "pow(x, e) is unit");
    c.check_element(p1 * dq::pow(xc, e2), dq::pow(xc, e1 + e2),
                    "pow(x, e1) pow(x, e2) = pow(x, e1 + e2)");

    // Matrices and point transforms.
    const std::array<T, 16> m = dq::to_matrix(x);
    c.check_pose(dq::from_matrix(m), x, "from_matrix(to_matrix(x)) = x");
    const dq::Vector3<T> p = {static_cast<T>(c.in.p.x), static_cast<T>(c.in.p.y),
                              static_cast<T>(c.in.p.z)};
    const dq::Vector3<T> xp = dq::transform_point(x, p);
    const dq::Vector3<T> xv = dq::transform_vector(x, p);
    const real pscale = worst(c.scale, real(10));
    real point_error = 0;
    real vector_error = 0;
    for (std::size_t row = 0; row < 3; ++row) {
        const int i = static_cast<int>(row);
        const real mv =
            real(m[row]) * real(p.x) + real(m[4 + row]) * real(p.y) + real(m[8 + row]) * real(p.z);
        const real mp = mv + real(m[12 + row]);
        const real got_p = real(i == 0 ? xp.x : i == 1 ? xp.y : xp.z);
        const real got_v = real(i == 0 ? xv.x : i == 1 ? xv.y : xv.z);
        point_error = worst(point_error, std::fabs(got_p - mp) / pscale);
        vector_error = worst(vector_error, std::fabs(got_v - mv) / real(10));
    }
    c.check(point_error, chained_tol<T>(), "transform_point(x, p) = M p");
    c.check(vector_error, chained_tol<T>(), "transform_vector(x, v) = R v");

    // GLM adapter: exact conversions, the operations bit for bit the native ones.
    const glm::tdualquat<T, glm::defaultp> g = dq::to_glm(x);
    const dq::DualQuaternion<T> back = dq::from_glm(g);
    if (!(back == x)) {
        c.fail_with("from_glm(to_glm(x)) == x", 0, 0);
    }
    const dq::DualQuaternion<T> viaglm = dq::from_glm(dq::sclerp(g, dq::to_glm(c.b), c.t));
    const dq::DualQuaternion<T> native = dq::sclerp(x, c.b, c.t);
    if (!(viaglm == native) && all_finite(native)) {
        c.fail_with("sclerp on GLM types == native sclerp", 0, 0);
    }
    c.check_pose(dq::from_glm(dq::to_glm_mat4(x)), x, "from_glm(to_glm_mat4(x)) = x");
}

/// from_matrix of R S, S symmetric positive definite (scale and shear): the rotation is R.
template <class T>
void matrix_with_scale_and_shear(const Checker<T>& c, const dq::DualQuaternion<T>& x) {
    const std::array<T, 16> m = dq::to_matrix(x);
    // S = L L^T with L lower triangular, diagonal in [1/4, 4] and shears below: positive definite.
    const std::array<real, 3>& d = c.in.scales;
    const std::array<real, 3>& h = c.in.shears;
    using Matrix = std::array<std::array<real, 3>, 3>;
    const Matrix l = {{{d[0], 0, 0}, {h[0], d[1], 0}, {h[1], h[2], d[2]}}};
    Matrix s{};
    for (std::size_t i = 0; i < 3; ++i) {
        for (std::size_t j = 0; j < 3; ++j) {
            for (std::size_t k = 0; k < 3; ++k) {
                s[i][j] += l[i][k] * l[j][k];
            }
        }
    }
    std::array<T, 16> ms = m;
    for (std::size_t i = 0; i < 3; ++i) {
        for (std::size_t j = 0; j < 3; ++j) {
            real acc = 0;
            for (std::size_t k = 0; k < 3; ++k) {
                acc += real(m[4 * k + i]) * s[k][j];
            }
            ms[4 * j + i] = static_cast<T>(acc);
        }
    }
    // The polar factor is as well conditioned as S (its condition number is below 16^2 here); the
    // error bound of the iteration grows with it. Rotations are compared absolutely.
    c.check_pose(dq::from_matrix(ms), x, "from_matrix(R S) = R (scale and shear dropped)", 4);
}

/// The extremes of valid input (issue "Reliability, round 2", items 3-8): huge exponents and t,
/// a subnormal vector part next to a full turn, exact-pi pairs through the batch functions,
/// uniformly scaled matrices, extrapolation far outside [0, 1].
template <class T>
void extremes(const Checker<T>& c) {
    const Decoded& x = c.in;
    const int k = static_cast<int>((x.e1 + 1) * 1000 + (x.e2 + 1) * 7);  // >= 0
    constexpr int max_e = std::numeric_limits<T>::max_exponent;
    // Huge exponents: a pure translation raised to E is the translation times E, exactly.
    const T huge = std::ldexp(T(1), 8 + k % (max_e - 16));
    const dq::Vector3<T> unit_t = {T(1), T(-0.5), T(0.25)};
    const dq::DualQuaternion<T> tr = dq::from_translation(unit_t);
    const dq::DualQuaternion<T> id = dq::DualQuaternion<T>::identity();
    const dq::DualQuaternion<T> want = dq::from_translation(huge * unit_t);
    if (!(dq::pow(tr, huge) == want) || !(dq::sclerp(id, tr, huge) == want) ||
        !(dq::seplerp(id, tr, huge) == want) || !(dq::pow(id, huge) == id)) {
        c.fail_with("pow / sclerp / seplerp of a translation at a huge exponent is exact", 1, 0);
    }
    // Next to a full turn with a subnormal vector part, about a: finite results.
    const dq::Vector3<T> v = dq::vector_part(c.a.real);
    const T n = dq::norm(v);
    const T tiny = std::numeric_limits<T>::denorm_min() * T(1 + k % 1000);
    const dq::Vector3<T> axis = n > T(0.1) ? (T(1) / n) * v : dq::Vector3<T>{T(0), T(0), T(1)};
    const dq::DualQuaternion<T> z = {{T(-1), tiny * axis.x, tiny * axis.y, tiny * axis.z},
                                     {T(0), T(0), T(0), T(0)}};
    const dq::DualQuaternion<T> l = dq::log(z);
    if (!all_finite(dq::pow(z, c.t)) || !all_finite(l) || !all_finite(dq::exp(l))) {
        c.fail_with("pow, log, exp next to a full turn with a subnormal vector part are finite", 1,
                    0);
    }
    // The batch functions give the scalar function's results for the pair (exact pi in mode 7)
    // at every position of a block.
    std::array<dq::DualQuaternion<T>, 7> as{}, bs{}, out{};
    as.fill(c.a);
    bs.fill(c.b);
    dq::batch::sclerp(as.data(), bs.data(), c.t, out.data(), out.size());
    const dq::DualQuaternion<T> s = dq::sclerp(c.a, c.b, c.t);
    for (const dq::DualQuaternion<T>& o : out) {
        c.check_element(o, s, "batch::sclerp == sclerp (exact-pi pairs included)");
    }
    dq::batch::dlb(as.data(), bs.data(), c.t, out.data(), out.size());
    const dq::DualQuaternion<T> d = dq::dlb(c.a, c.b, c.t);
    for (const dq::DualQuaternion<T>& o : out) {
        c.check_element(o, d, "batch::dlb == dlb (exact-pi pairs included)");
    }
    // A uniformly scaled rigid matrix gives the rotation back, for any representable scale.
    std::array<T, 16> m = dq::to_matrix(c.a);
    const int e = k % (2 * max_e - 16) - (max_e - 8);
    for (const std::size_t i : {0u, 1u, 2u, 4u, 5u, 6u, 8u, 9u, 10u}) m[i] = std::ldexp(m[i], e);
    c.check_pose(dq::from_matrix(m), c.a, "from_matrix of a uniformly scaled rotation", 4);
    // Extrapolation far outside [0, 1] keeps the result unit (a 10-minute run found float poses
    // 1e6 from the origin whose sclerp to t = 3.6e4 had r . d 1.1e-5 relative, before the second
    // removal pass of interpolation.hpp's without_extrapolation_drift).
    const T far = T(1 + k % 1000) * T(37);
    c.check_unit_sclerp(dq::sclerp(c.a, c.b, far), "sclerp extrapolated (t up to 3.7e4) is unit");
    c.check_unit_sclerp(dq::kenlerp(c.a, c.b, far, c.beta),
                        "kenlerp extrapolated (t up to 3.7e4) is unit");
    const dq::Quaternion<T> q = dq::slerp(c.a.real, c.a.real, far);
    c.check(std::fabs(real(dq::dot(q, q)) - 1), unit_tol<T>(), "slerp(r, r, t) for huge t is unit");
}

template <class T>
void run(const Decoded& in) {
    Checker<T> c{
        in, round_to<T>(in.a), round_to<T>(in.b), static_cast<T>(in.t), static_cast<T>(in.beta), 0};
    c.scale = worst(worst(real(1), translation_norm(c.a)), translation_norm(c.b));
    current() = {in, precision_name<T>()};
    c.check_unit(c.a, "input a is unit (rounded from a long-double unit pose)");
    c.check_unit(c.b, "input b is unit (rounded from a long-double unit pose)");
    interpolators(c);
    algebra_and_conversions(c, c.a);
    algebra_and_conversions(c, c.b);
    // A computed pose as input too; renormalized, as sclerp's documented limit asks for results
    // from far poses near the origin (a no-op to rounding otherwise).
    algebra_and_conversions(c, dq::normalize(dq::sclerp(c.a, c.b, c.t)));
    matrix_with_scale_and_shear(c, c.a);
    extremes(c);
}

}  // namespace

namespace dualquat_fuzz {
void precondition_failed(const char* cond, const char* msg, const char* file, int line) noexcept {
    const Current& c = current();
    std::fprintf(stderr, "[%s] mode %d, t = %.17Lg, beta = %.17Lg, e1 = %.17Lg, e2 = %.17Lg\n",
                 c.precision != nullptr ? c.precision : "?", static_cast<int>(c.in.mode), c.in.t,
                 c.in.beta, c.in.e1, c.in.e2);
    std::fprintf(stderr, "dualquat fuzz: precondition failed on valid input: %s (%s) at %s:%d\n",
                 msg, cond, file, line);
    __builtin_trap();
}
}  // namespace dualquat_fuzz

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const Decoded in = decode(data, size);
    run<float>(in);
    run<double>(in);
    return 0;
}
