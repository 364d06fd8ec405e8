// libFuzzer target: arbitrary bytes into every public function, with the precondition checks
// off (DUALQUAT_DISABLE_ASSERTS, i.e. release behaviour). Any bit pattern is an input: NaN with
// any payload, infinities, subnormals, huge values, -0, zero quaternions.
//
// Checked: no crash, no sanitizer report (ASan, UBSan), no hang (libFuzzer -timeout), and the
// documented input policy (README "Input policy"):
// - NaN in an input that the function reads gives NaN in its result; never "plausible"
//   finite output. (transform_vector and rotation() read only the real part, from_matrix
//   ignores the last row: NaN elsewhere does not reach them, by definition.)
// - is_unit() is false for any NaN or infinite input; try_normalize() is nullopt for zero or
//   non-finite input, and any value it gives is unit (is_unit()): that is what "for data that
//   may be degenerate" promises.
// - normalize()/inverse() of a zero real part give all-NaN; from_matrix() gives all-NaN or a
//   unit result.
//
// Byte layout: byte 0 bit 0 selects the precision (0 float, 1 double); the rest is read as raw
// scalars of that precision (little endian), wrapping around (fuzz_support.hpp RawReader):
//   a (8), b (8), t, beta, e, p (3), m (16), screw (angle, distance, direction 3, moment 3),
//   axis (3), angle, tolerance.

#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <optional>

#include <dualquat/dualquat.hpp>
#include <dualquat/glm.hpp>

#include "fuzz_support.hpp"

namespace {

using namespace dualquat_fuzz;

template <class T>
struct Inputs {
    dq::DualQuaternion<T> a, b;
    T t, beta, e;
    dq::Vector3<T> p;
    std::array<T, 16> m;
    dq::ScrewParameters<T> screw;
    dq::Vector3<T> axis;
    T angle, tolerance;
};

template <class T>
Inputs<T> read_inputs(RawReader& in) {
    Inputs<T> x{};
    x.a = in.dual_quaternion<T>();
    x.b = in.dual_quaternion<T>();
    x.t = in.scalar<T>();
    x.beta = in.scalar<T>();
    x.e = in.scalar<T>();
    x.p = in.vector<T>();
    for (T& c : x.m) {
        c = in.scalar<T>();
    }
    x.screw.angle = in.scalar<T>();
    x.screw.distance = in.scalar<T>();
    x.screw.direction = in.vector<T>();
    x.screw.moment = in.vector<T>();
    x.axis = in.vector<T>();
    x.angle = in.scalar<T>();
    x.tolerance = in.scalar<T>();
    return x;
}

template <class T>
void print_inputs(const Inputs<T>& x) {
    print("a", x.a);
    print("b", x.b);
    std::fprintf(stderr,
                 "  t = %.17Lg, beta = %.17Lg, e = %.17Lg, angle = %.17Lg, tolerance = %.17Lg\n",
                 real(x.t), real(x.beta), real(x.e), real(x.angle), real(x.tolerance));
    std::fprintf(stderr, "  p = (%.17Lg, %.17Lg, %.17Lg)\n", real(x.p.x), real(x.p.y), real(x.p.z));
    std::fprintf(stderr, "  m =");
    for (const T c : x.m) {
        std::fprintf(stderr, " %.17Lg", real(c));
    }
    std::fprintf(stderr, "\n");
}

// Both need the inputs `x` in scope.
#define DQ_FUZZ_REQUIRE(cond, what)                            \
    do {                                                       \
        if (!(cond)) {                                         \
            print_inputs(x);                                   \
            fail(what, precision_name<T>(), real(0), real(0)); \
        }                                                      \
    } while (false)

template <class... X>
bool any_has_nan(const X&... x) {
    return (any_nan(x) || ...);
}

/// NaN in (any of `inputs`) must give NaN out, else the input policy is violated.
#define DQ_FUZZ_NAN_OUT(result, what, ...)                                            \
    do {                                                                              \
        const auto dq_fuzz_r = (result);                                              \
        sink(dq_fuzz_r);                                                              \
        if (any_has_nan(__VA_ARGS__) && !any_nan(dq_fuzz_r)) {                        \
            print_inputs(x);                                                          \
            fail("NaN in, no NaN out: " what, precision_name<T>(), real(0), real(0)); \
        }                                                                             \
    } while (false)

template <class T>
void algebra(const Inputs<T>& x) {
    const dq::Quaternion<T>& q = x.a.real;
    const dq::Quaternion<T>& q2 = x.b.real;
    const dq::Vector3<T>& p = x.p;
    const dq::Vector3<T> v2 = dq::vector_part(q2);

    // vector3.hpp
    DQ_FUZZ_NAN_OUT(p + v2, "Vector3 +", p, v2);
    DQ_FUZZ_NAN_OUT(p - v2, "Vector3 -", p, v2);
    DQ_FUZZ_NAN_OUT(-p, "Vector3 unary -", p);
    DQ_FUZZ_NAN_OUT(x.t * p, "scalar * Vector3", x.t, p);
    DQ_FUZZ_NAN_OUT(p * x.t, "Vector3 * scalar", x.t, p);
    DQ_FUZZ_NAN_OUT(p / x.t, "Vector3 / scalar", x.t, p);
    sink(p == v2);
    sink(p != v2);
    DQ_FUZZ_NAN_OUT(dq::dot(p, v2), "dot(Vector3)", p, v2);
    DQ_FUZZ_NAN_OUT(dq::cross(p, v2), "cross", p, v2);
    DQ_FUZZ_NAN_OUT(dq::norm(p), "norm(Vector3)", p);

    // quaternion.hpp
    sink(dq::Quaternion<T>::identity());
    DQ_FUZZ_NAN_OUT(dq::vector_part(q), "vector_part", q.x, q.y, q.z);
    DQ_FUZZ_NAN_OUT(q + q2, "Quaternion +", q, q2);
    DQ_FUZZ_NAN_OUT(q - q2, "Quaternion -", q, q2);
    DQ_FUZZ_NAN_OUT(-q, "Quaternion unary -", q);
    DQ_FUZZ_NAN_OUT(x.t * q, "scalar * Quaternion", x.t, q);
    DQ_FUZZ_NAN_OUT(q * x.t, "Quaternion * scalar", x.t, q);
    DQ_FUZZ_NAN_OUT(q * q2, "Quaternion product", q, q2);
    sink(q == q2);
    sink(q != q2);
    DQ_FUZZ_NAN_OUT(dq::dot(q, q2), "dot(Quaternion)", q, q2);
    DQ_FUZZ_NAN_OUT(dq::conjugate(q), "conjugate(Quaternion)", q);
    DQ_FUZZ_NAN_OUT(dq::norm(q), "norm(Quaternion)", q);
    DQ_FUZZ_NAN_OUT(dq::normalize(q), "normalize(Quaternion)", q);
    DQ_FUZZ_NAN_OUT(dq::inverse(q), "inverse(Quaternion)", q);
    DQ_FUZZ_NAN_OUT(dq::from_axis_angle(x.axis, x.angle), "from_axis_angle", x.axis, x.angle);
    DQ_FUZZ_NAN_OUT(dq::rotate(q, p), "rotate", q, p);
    if (all_finite(q) && !(q == dq::Quaternion<T>{})) {
        const dq::Quaternion<T> u = dq::normalize(q);
        DQ_FUZZ_REQUIRE(std::fabs(real(dq::dot(u, u)) - 1) <= unit_tol<T>(),
                        "normalize(Quaternion) of a finite nonzero quaternion is not unit");
    }
    if (q == dq::Quaternion<T>{}) {
        DQ_FUZZ_REQUIRE(all_nan(std::array<T, 4>{dq::normalize(q).w, dq::normalize(q).x,
                                                 dq::normalize(q).y, dq::normalize(q).z}),
                        "normalize(zero Quaternion) must be all-NaN");
    }

    // dual_quaternion.hpp
    const dq::DualQuaternion<T>& a = x.a;
    const dq::DualQuaternion<T>& b = x.b;
    sink(dq::DualQuaternion<T>::identity());
    DQ_FUZZ_NAN_OUT(a + b, "DualQuaternion +", a, b);
    DQ_FUZZ_NAN_OUT(a - b, "DualQuaternion -", a, b);
    DQ_FUZZ_NAN_OUT(-a, "DualQuaternion unary -", a);
    DQ_FUZZ_NAN_OUT(x.t * a, "scalar * DualQuaternion", x.t, a);
    DQ_FUZZ_NAN_OUT(a * x.t, "DualQuaternion * scalar", x.t, a);
    DQ_FUZZ_NAN_OUT(a * b, "DualQuaternion product", a, b);
    sink(a == b);
    sink(a != b);
    DQ_FUZZ_NAN_OUT(dq::quaternion_conjugate(a), "quaternion_conjugate", a);
    DQ_FUZZ_NAN_OUT(dq::conjugate(a), "conjugate(DualQuaternion)", a);
    DQ_FUZZ_NAN_OUT(dq::dual_conjugate(a), "dual_conjugate", a);
    DQ_FUZZ_NAN_OUT(dq::combined_conjugate(a), "combined_conjugate", a);
    DQ_FUZZ_NAN_OUT(dq::squared_norm(a), "squared_norm", a);
    DQ_FUZZ_NAN_OUT(dq::norm(a), "norm(DualQuaternion)", a);
    const dq::DualNumber<T> n = dq::norm(a);
    sink(n == dq::squared_norm(b));
    sink(n != dq::squared_norm(b));

    const bool unit = dq::is_unit(a);
    sink(unit);
    sink(dq::is_unit(a, x.tolerance));
    DQ_FUZZ_REQUIRE(!(unit && !all_finite(a)), "is_unit accepted a NaN or infinite input");
    DQ_FUZZ_REQUIRE(!(dq::is_unit(a, x.tolerance) && !all_finite(a)),
                    "is_unit(tolerance) accepted a NaN or infinite input");

    DQ_FUZZ_NAN_OUT(dq::normalize(a), "normalize(DualQuaternion)", a);
    DQ_FUZZ_NAN_OUT(dq::inverse(a), "inverse(DualQuaternion)", a);
    if (a.real == dq::Quaternion<T>{}) {
        DQ_FUZZ_REQUIRE(all_nan(dq::normalize(a)), "normalize(r = 0) must be all-NaN");
        DQ_FUZZ_REQUIRE(all_nan(dq::inverse(a)), "inverse(r = 0) must be all-NaN");
    }
    const std::optional<dq::DualQuaternion<T>> tn = dq::try_normalize(a);
    const bool usable = all_finite(a) && !(a.real == dq::Quaternion<T>{});
    DQ_FUZZ_REQUIRE(usable || !tn.has_value(),
                    "try_normalize gave a value for zero or non-finite input");
    if (tn) {
        sink(*tn);
        DQ_FUZZ_REQUIRE(dq::is_unit(*tn), "try_normalize gave a value that is not unit");
    }
}

template <class T>
void conversions(const Inputs<T>& x) {
    const dq::DualQuaternion<T>& a = x.a;
    const dq::Vector3<T>& p = x.p;
    DQ_FUZZ_NAN_OUT(dq::from_rotation_translation(a.real, p), "from_rotation_translation", a.real,
                    p);
    DQ_FUZZ_NAN_OUT(dq::from_rotation(a.real), "from_rotation", a.real);
    DQ_FUZZ_NAN_OUT(dq::from_translation(p), "from_translation", p);
    DQ_FUZZ_NAN_OUT(dq::rotation(a), "rotation", a.real);
    DQ_FUZZ_NAN_OUT(dq::translation(a), "translation", a);
    DQ_FUZZ_NAN_OUT(dq::transform_point(a, p), "transform_point", a, p);
    DQ_FUZZ_NAN_OUT(dq::transform_vector(a, p), "transform_vector", a.real, p);
    DQ_FUZZ_NAN_OUT(dq::to_matrix(a), "to_matrix", a);

    // from_matrix: all-NaN (rejected) or unit; the last row is ignored.
    const dq::DualQuaternion<T> fm = dq::from_matrix(x.m);
    sink(fm);
    const std::array<T, 12> read = {x.m[0], x.m[1], x.m[2],  x.m[4],  x.m[5],  x.m[6],
                                    x.m[8], x.m[9], x.m[10], x.m[12], x.m[13], x.m[14]};
    if (any_nan(read)) {
        DQ_FUZZ_REQUIRE(any_nan(fm), "NaN in, no NaN out: from_matrix");
    }
    const std::array<T, 9> block = {x.m[0], x.m[1], x.m[2], x.m[4], x.m[5],
                                    x.m[6], x.m[8], x.m[9], x.m[10]};
    if (!all_finite(block)) {
        DQ_FUZZ_REQUIRE(all_nan(fm), "from_matrix of a non-finite block must be all-NaN");
    }
    DQ_FUZZ_REQUIRE(all_nan(fm) || !moderate(fm) || dq::is_unit(fm),
                    "from_matrix gave a result of moderate size that is not unit");
    DQ_FUZZ_REQUIRE(all_nan(fm) || all_finite(fm.real),
                    "from_matrix accepted a block but its rotation is not finite");

    // screw.hpp
    DQ_FUZZ_NAN_OUT(dq::from_screw(x.screw), "from_screw", x.screw);
    DQ_FUZZ_NAN_OUT(dq::to_screw(a), "to_screw", a);
    sink(dq::from_screw(dq::to_screw(a)));
}

template <class T>
void interpolation(const Inputs<T>& x) {
    const dq::DualQuaternion<T>& a = x.a;
    const dq::DualQuaternion<T>& b = x.b;
    DQ_FUZZ_NAN_OUT(dq::pow(a, x.e), "pow", a, x.e);
    DQ_FUZZ_NAN_OUT(dq::log(a), "log", a);
    DQ_FUZZ_NAN_OUT(dq::exp(a), "exp", a);
    DQ_FUZZ_NAN_OUT(dq::exp(dq::log(a)), "exp(log)", a);
    DQ_FUZZ_NAN_OUT(dq::slerp(a.real, b.real, x.t), "slerp", a.real, b.real, x.t);
    DQ_FUZZ_NAN_OUT(dq::seplerp(a, b, x.t), "seplerp", a, b, x.t);
    DQ_FUZZ_NAN_OUT(dq::dlb(a, b, x.t), "dlb", a, b, x.t);
    DQ_FUZZ_NAN_OUT(dq::sclerp(a, b, x.t), "sclerp", a, b, x.t);
    DQ_FUZZ_NAN_OUT(dq::kenlerp(a, b, x.t, x.beta), "kenlerp", a, b, x.t, x.beta);
    // The same on normalized input, where the kernels do real work on any non-degenerate data.
    if (const auto an = dq::try_normalize(a)) {
        if (const auto bn = dq::try_normalize(b)) {
            DQ_FUZZ_NAN_OUT(dq::sclerp(*an, *bn, x.t), "sclerp(normalized)", x.t);
            DQ_FUZZ_NAN_OUT(dq::seplerp(*an, *bn, x.t), "seplerp(normalized)", x.t);
            DQ_FUZZ_NAN_OUT(dq::dlb(*an, *bn, x.t), "dlb(normalized)", x.t);
            DQ_FUZZ_NAN_OUT(dq::kenlerp(*an, *bn, x.t, x.beta), "kenlerp(normalized)", x.t, x.beta);
            DQ_FUZZ_NAN_OUT(dq::pow(*an, x.e), "pow(normalized)", x.e);
            sink(dq::log(*an));
            sink(dq::to_screw(*an));
        }
    }
}

template <class T>
void adapter(const Inputs<T>& x) {
    const glm::tdualquat<T, glm::defaultp> ga = dq::to_glm(x.a);
    const glm::tdualquat<T, glm::defaultp> gb = dq::to_glm(x.b);
    const glm::vec<3, T, glm::defaultp> gp = dq::to_glm(x.p);
    glm::mat<4, 4, T, glm::defaultp> gm(T(1));
    for (std::size_t c = 0; c < 4; ++c) {
        for (std::size_t r = 0; r < 4; ++r) {
            gm[static_cast<glm::length_t>(c)][static_cast<glm::length_t>(r)] = x.m[4 * c + r];
        }
    }
    sink(dq::from_glm(ga));
    sink(dq::from_glm(ga.real));
    sink(dq::from_glm(gp));
    sink(dq::from_glm(gm));
    sink(dq::from_glm(dq::to_glm(x.a.real)));
    sink(dq::from_glm(dq::to_glm_mat4(x.a)));
    sink(dq::from_glm(dq::to_glm_mat4(ga)));
    sink(dq::from_glm(dq::sclerp(ga, gb, x.t)));
    sink(dq::from_glm(dq::seplerp(ga, gb, x.t)));
    sink(dq::from_glm(dq::dlb(ga, gb, x.t)));
    sink(dq::from_glm(dq::kenlerp(ga, gb, x.t, x.beta)));
    sink(dq::from_glm(dq::pow(ga, x.e)));
    sink(dq::from_glm(dq::normalize(ga)));
    sink(dq::from_glm(dq::transform_point(ga, gp)));
    sink(dq::from_glm(dq::transform_vector(ga, gp)));
}

template <class T>
void run(RawReader& in) {
    const Inputs<T> x = read_inputs<T>(in);
    algebra(x);
    conversions(x);
    interpolation(x);
    adapter(x);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    if (size == 0) {
        return 0;
    }
    RawReader in(data + 1, size - 1);
    if ((data[0] & 1u) == 0) {
        run<float>(in);
    } else {
        run<double>(in);
    }
    return 0;
}
