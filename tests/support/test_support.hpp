#ifndef DUALQUAT_TEST_SUPPORT_HPP
#define DUALQUAT_TEST_SUPPORT_HPP

/// @file
/// @brief Shared helpers of the unit tests: a portable fixed-seed RNG, random poses, tolerances
/// (MATH.md §7), pose/dual-quaternion matchers for doctest and an error report.
///
/// The matchers compare in long double and never call the library, so an expected value is
/// never judged by the code under test:
///
///     CHECK(actual == approx_pose(expected, chained_tol<T>()));   // same transform (either sign)
///     CHECK(actual == approx_dq(expected, single_op_tol<T>()));   // same element, componentwise
///     CHECK(actual != approx_pose(other, T(1e-2)));               // measurably different
///
/// Set the environment variable DUALQUAT_REPORT to print the worst errors recorded with
/// worst_error() at exit.

#include <array>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <map>
#include <random>
#include <sstream>
#include <string>
#include <type_traits>

#include <doctest/doctest.h>

#include <dualquat/dualquat.hpp>

namespace dualquat_test {

namespace dq = ::dualquat;

/// Precision of the reference computations in the matchers and helpers.
using real = long double;

template <class T>
constexpr bool is_float_v = std::is_same_v<T, float>;

// ---- tolerances (MATH.md §7 table). Translations are compared relative to max(1, |t|).

/// A single operation against an independent reference (conversions, transforms, exp/log, ...).
template <class T>
constexpr T single_op_tol() {
    return is_float_v<T> ? T(1e-5) : T(1e-12);
}
/// Chained property tests (invariances, symmetry, constant twist, group law).
template <class T>
constexpr T chained_tol() {
    return is_float_v<T> ? T(5e-5) : T(1e-11);
}
/// Unit checks | |r|^2 - 1 | and |r.d| / max(1, |t|).
template <class T>
constexpr T unit_tol() {
    return is_float_v<T> ? T(1e-5) : T(1e-12);
}
/// Angles obtained through atan2.
template <class T>
constexpr T angle_tol() {
    return is_float_v<T> ? T(2e-6) : T(1e-12);
}

inline const real pi = 3.141592653589793238462643383279502884L;

/// max that propagates NaN (std::fmax drops it, which would let a NaN error pass).
inline real worst(real a, real b) { return (std::isnan(a) || a > b) ? a : b; }

// ---- random numbers: std::mt19937_64 is specified bit for bit; the mapping to reals is ours
// (the std distributions differ between standard libraries).

class Rng {
public:
    explicit Rng(std::uint64_t seed) : bits_(seed) {}

    /// Uniform in [0, 1): the top 53 bits.
    double uniform01() { return static_cast<double>(bits_() >> 11) * 0x1p-53; }

    /// Uniform in [lo, hi), computed in double, rounded to T.
    template <class T>
    T uniform(T lo, T hi) {
        const double a = static_cast<double>(lo);
        const double b = static_cast<double>(hi);
        return static_cast<T>(a + (b - a) * uniform01());
    }

    bool coin() { return (bits_() >> 63) != 0u; }

private:
    std::mt19937_64 bits_;
};

// ---- long-double reference arithmetic (independent of the library)

namespace ref {

struct Quat {
    real w, x, y, z;
};
struct Vec {
    real x, y, z;
};
/// A dual quaternion in reference precision.
struct Dq {
    Quat r, d;
};

inline Vec operator+(Vec a, Vec b) { return {a.x + b.x, a.y + b.y, a.z + b.z}; }
inline Vec operator-(Vec a, Vec b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
inline Vec operator*(real s, Vec a) { return {s * a.x, s * a.y, s * a.z}; }
inline real dot(Vec a, Vec b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
inline Vec cross(Vec a, Vec b) {
    return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}
inline real norm(Vec a) { return std::sqrt(dot(a, a)); }
inline Vec vec(Quat q) { return {q.x, q.y, q.z}; }

inline Quat operator+(Quat a, Quat b) { return {a.w + b.w, a.x + b.x, a.y + b.y, a.z + b.z}; }
inline Quat operator*(real s, Quat a) { return {s * a.w, s * a.x, s * a.y, s * a.z}; }
inline Quat conj(Quat q) { return {q.w, -q.x, -q.y, -q.z}; }
/// Hamilton product.
inline Quat operator*(Quat a, Quat b) {
    return {a.w * b.w - a.x * b.x - a.y * b.y - a.z * b.z,
            a.w * b.x + a.x * b.w + a.y * b.z - a.z * b.y,
            a.w * b.y - a.x * b.z + a.y * b.w + a.z * b.x,
            a.w * b.z + a.x * b.y - a.y * b.x + a.z * b.w};
}
inline Dq operator*(const Dq& a, const Dq& b) { return {a.r * b.r, a.r * b.d + a.d * b.r}; }
inline Dq operator-(const Dq& a) { return {real(-1) * a.r, real(-1) * a.d}; }

/// R x for unit q (closed form of MATH.md §1).
inline Vec rotate(Quat q, Vec x) {
    const Vec u = cross(vec(q), x) + q.w * x;
    return x + real(2) * cross(vec(q), u);
}
/// t = vec(2 d r*) (MATH.md §1); for |r| != 1 this is what "reading t" means there.
inline Vec translation(const Dq& z) { return real(2) * vec(z.d * conj(z.r)); }
/// zeta = r + eps t r / 2.
inline Dq from_rt(Quat r, Vec t) { return {r, real(0.5) * (Quat{0, t.x, t.y, t.z} * r)}; }
inline Quat axis_angle(Vec unit_axis, real angle) {
    const real s = std::sin(angle / 2);
    return {std::cos(angle / 2), s * unit_axis.x, s * unit_axis.y, s * unit_axis.z};
}
/// K(10): rotate by `angle` about the line (l, m), translate by `distance` along l.
inline Dq from_screw(real angle, real distance, Vec l, Vec m) {
    const real c = std::cos(angle / 2), s = std::sin(angle / 2), h = distance / 2;
    const Vec rv = s * l, dv = s * m + (h * c) * l;
    return {{c, rv.x, rv.y, rv.z}, {-h * s, dv.x, dv.y, dv.z}};
}

template <class T>
Quat of(const dq::Quaternion<T>& q) {
    return {static_cast<real>(q.w), static_cast<real>(q.x), static_cast<real>(q.y),
            static_cast<real>(q.z)};
}
template <class T>
Vec of(const dq::Vector3<T>& v) {
    return {static_cast<real>(v.x), static_cast<real>(v.y), static_cast<real>(v.z)};
}
template <class T>
Dq of(const dq::DualQuaternion<T>& z) {
    return {of(z.real), of(z.dual)};
}
template <class T>
dq::Quaternion<T> to(Quat q) {
    return {static_cast<T>(q.w), static_cast<T>(q.x), static_cast<T>(q.y), static_cast<T>(q.z)};
}
template <class T>
dq::Vector3<T> to(Vec v) {
    return {static_cast<T>(v.x), static_cast<T>(v.y), static_cast<T>(v.z)};
}
template <class T>
dq::DualQuaternion<T> to(const Dq& z) {
    return {to<T>(z.r), to<T>(z.d)};
}

}  // namespace ref

// ---- random inputs (generated in reference precision, rounded once to T)

/// A uniformly distributed unit vector.
inline ref::Vec random_direction(Rng& rng) {
    const real z = static_cast<real>(rng.uniform(-1.0, 1.0));
    const real phi = static_cast<real>(rng.uniform(0.0, 2.0)) * pi;
    const real rho = std::sqrt(1 - z * z);
    return {rho * std::cos(phi), rho * std::sin(phi), z};
}

/// A uniform vector in the cube [-h, h]^3.
inline ref::Vec random_vector(Rng& rng, double h) {
    return {static_cast<real>(rng.uniform(-h, h)), static_cast<real>(rng.uniform(-h, h)),
            static_cast<real>(rng.uniform(-h, h))};
}

/// Uniform on S^3 (Shoemake 1992), both signs.
inline ref::Quat random_unit_quat(Rng& rng) {
    const real u1 = static_cast<real>(rng.uniform01());
    const real a = static_cast<real>(rng.uniform(0.0, 2.0)) * pi;
    const real b = static_cast<real>(rng.uniform(0.0, 2.0)) * pi;
    const real s1 = std::sqrt(1 - u1), s2 = std::sqrt(u1);
    return {s1 * std::sin(a), s1 * std::cos(a), s2 * std::sin(b), s2 * std::cos(b)};
}

template <class T>
dq::Quaternion<T> random_unit_quaternion(Rng& rng) {
    return ref::to<T>(random_unit_quat(rng));
}

/// A rigid transform: rotation uniform, translation uniform in the cube [-h, h]^3, and a random
/// global sign (so that half of all pairs need the shortest-path flip).
template <class T>
dq::DualQuaternion<T> random_pose(Rng& rng, double max_translation = 10) {
    const ref::Quat r = random_unit_quat(rng);
    ref::Dq z = ref::from_rt(r, random_vector(rng, max_translation));
    if (rng.coin()) z = -z;
    return ref::to<T>(z);
}

/// B = A X with X a rotation by exactly `relative_angle` about a random axis (in A's frame)
/// followed by a translation uniform in [-h, h]^3 (h = 0: pure rotation; angle 0: pure
/// translation); random global sign. The product is formed in reference precision.
template <class T>
dq::DualQuaternion<T> pose_with_relative_angle(Rng& rng, const dq::DualQuaternion<T>& a,
                                               double relative_angle, double max_translation = 10) {
    const ref::Quat rx = ref::axis_angle(random_direction(rng), static_cast<real>(relative_angle));
    ref::Dq b = ref::of(a) * ref::from_rt(rx, random_vector(rng, max_translation));
    if (rng.coin()) b = -b;
    return ref::to<T>(b);
}

// ---- errors

/// Magnitude of the translation read from zeta (for error scales).
template <class T>
real translation_norm(const dq::DualQuaternion<T>& z) {
    return ref::norm(ref::translation(ref::of(z)));
}

template <class T>
bool all_finite(const dq::DualQuaternion<T>& z) {
    const T c[8] = {z.real.w, z.real.x, z.real.y, z.real.z, z.dual.w, z.dual.x, z.dual.y, z.dual.z};
    for (const T x : c) {
        if (!std::isfinite(x)) return false;
    }
    return true;
}

/// Componentwise errors of two dual quaternions. value() is NaN if anything is not finite.
struct Error {
    real first = 0;   ///< rotation (approx_pose) or real part (approx_dq), absolute
    real second = 0;  ///< translation / dual part, relative to `scale`
    real scale = 1;   ///< max(1, |expected|, caller's scale)
    bool finite = true;
    real value() const {
        return finite ? worst(first, second) : std::numeric_limits<real>::quiet_NaN();
    }
};

/// Pose error, up to the global sign: rotation components absolutely, translations
/// t = vec(2 d r*) relative to max(1, |t_expected|, scale).
template <class T>
Error pose_error(const dq::DualQuaternion<T>& actual, const dq::DualQuaternion<T>& expected,
                 real scale = 0) {
    Error e;
    e.finite = all_finite(actual) && all_finite(expected);
    const ref::Dq a = ref::of(actual), b = ref::of(expected);
    const real ea[4] = {a.r.w, a.r.x, a.r.y, a.r.z}, eb[4] = {b.r.w, b.r.x, b.r.y, b.r.z};
    real same = 0, flipped = 0;
    for (int i = 0; i < 4; ++i) {
        same = worst(same, std::fabs(ea[i] - eb[i]));
        flipped = worst(flipped, std::fabs(ea[i] + eb[i]));
    }
    e.first = (same < flipped) ? same : flipped;
    const ref::Vec ta = ref::translation(a), tb = ref::translation(b);
    e.scale = worst(worst(real(1), ref::norm(tb)), scale);
    e.second = ref::norm(ta - tb) / e.scale;
    return e;
}

/// Element error, no sign freedom: real part absolutely, dual part relative to
/// max(1, |dual_expected|, scale).
template <class T>
Error dq_error(const dq::DualQuaternion<T>& actual, const dq::DualQuaternion<T>& expected,
               real scale = 0) {
    Error e;
    e.finite = all_finite(actual) && all_finite(expected);
    const ref::Dq a = ref::of(actual), b = ref::of(expected);
    const real ra[8] = {a.r.w, a.r.x, a.r.y, a.r.z, a.d.w, a.d.x, a.d.y, a.d.z};
    const real rb[8] = {b.r.w, b.r.x, b.r.y, b.r.z, b.d.w, b.d.x, b.d.y, b.d.z};
    real dual_norm = 0, dual_err = 0;
    for (int i = 0; i < 4; ++i) {
        e.first = worst(e.first, std::fabs(ra[i] - rb[i]));
        dual_err = worst(dual_err, std::fabs(ra[i + 4] - rb[i + 4]));
        dual_norm += rb[i + 4] * rb[i + 4];
    }
    e.scale = worst(worst(real(1), std::sqrt(dual_norm)), scale);
    e.second = dual_err / e.scale;
    return e;
}

/// max(| |r|^2 - 1 |, |r.d| / max(1, |t|)); NaN if not finite.
template <class T>
real unit_defect(const dq::DualQuaternion<T>& z) {
    if (!all_finite(z)) return std::numeric_limits<real>::quiet_NaN();
    const ref::Dq a = ref::of(z);
    const real n2 = a.r.w * a.r.w + a.r.x * a.r.x + a.r.y * a.r.y + a.r.z * a.r.z;
    const real rd = a.r.w * a.d.w + a.r.x * a.d.x + a.r.y * a.d.y + a.r.z * a.d.z;
    return worst(std::fabs(n2 - 1), std::fabs(rd) / worst(real(1), translation_norm(z)));
}

// ---- matchers

/// `actual == approx_pose(expected, tol)`: poses within tol (see pose_error); false on NaN/inf.
/// `actual != approx_pose(other, tol)`: finite and farther apart than tol (NaN is neither).
/// `.record(slot)` also folds the error into a worst_error() slot.
template <class T, bool Pose>
class Approx {
public:
    Approx(const dq::DualQuaternion<T>& expected, T tol, real scale)
        : expected_(expected), tol_(static_cast<real>(tol)), scale_(scale) {}

    Approx& record(real& slot) {
        slot_ = &slot;
        return *this;
    }

    bool matches(const dq::DualQuaternion<T>& actual) const {
        error_ = Pose ? pose_error(actual, expected_, scale_) : dq_error(actual, expected_, scale_);
        if (slot_ != nullptr) *slot_ = worst(*slot_, error_.value());
        return error_.value() <= tol_;
    }
    bool differs(const dq::DualQuaternion<T>& actual) const {
        error_ = Pose ? pose_error(actual, expected_, scale_) : dq_error(actual, expected_, scale_);
        return error_.finite && error_.value() > tol_;
    }

    const dq::DualQuaternion<T>& expected() const { return expected_; }
    real tolerance() const { return tol_; }
    const Error& error() const { return error_; }

private:
    dq::DualQuaternion<T> expected_;
    real tol_;
    real scale_;
    real* slot_ = nullptr;
    mutable Error error_{};  // of the last comparison, for the failure message
};

template <class T, bool P>
bool operator==(const dq::DualQuaternion<T>& a, const Approx<T, P>& m) {
    return m.matches(a);
}
template <class T, bool P>
bool operator!=(const dq::DualQuaternion<T>& a, const Approx<T, P>& m) {
    return m.differs(a);
}

/// Same rigid transform up to the global sign. `scale`: the translation magnitudes that went into
/// the computation, if larger than the expected one (errors are absolute in |t|).
template <class T>
Approx<T, true> approx_pose(const dq::DualQuaternion<T>& expected, T tol, real scale = 0) {
    return {expected, tol, scale};
}
/// Same element (no sign freedom), componentwise; dual part relative to max(1, |dual|, scale).
template <class T>
Approx<T, false> approx_dq(const dq::DualQuaternion<T>& expected, T tol, real scale = 0) {
    return {expected, tol, scale};
}

// ---- worst-error report (printed at exit when DUALQUAT_REPORT is set)

struct ErrorReport {
    struct Entry {
        real worst = 0;
        real epsilon = 0;
    };
    std::map<std::string, Entry> entries;
    ~ErrorReport() {
        if (std::getenv("DUALQUAT_REPORT") == nullptr || entries.empty()) return;
        std::printf("\nworst errors (rotation absolute, translation relative to max(1,|t|)):\n");
        for (const auto& [name, e] : entries) {
            std::printf("  %-72s %11.3Le = %9.2Lf eps\n", name.c_str(), e.worst,
                        e.worst / e.epsilon);
        }
    }
};

inline ErrorReport& error_report() {
    static ErrorReport report;
    return report;
}

/// The slot of `property` for precision T (starts at 0); fold errors in with worst().
template <class T>
real& worst_error(const std::string& property) {
    auto& e = error_report().entries[property + (is_float_v<T> ? " [float]" : " [double]")];
    e.epsilon = static_cast<real>(std::numeric_limits<T>::epsilon());
    return e.worst;
}

// ---- printing

template <class T>
std::string to_string(const dq::DualQuaternion<T>& z) {
    std::ostringstream os;
    os.precision(std::numeric_limits<T>::max_digits10);
    const ref::Vec t = ref::translation(ref::of(z));
    os << "{r (" << z.real.w << ", " << z.real.x << ", " << z.real.y << ", " << z.real.z << ") d ("
       << z.dual.w << ", " << z.dual.x << ", " << z.dual.y << ", " << z.dual.z << ") t ("
       << static_cast<T>(t.x) << ", " << static_cast<T>(t.y) << ", " << static_cast<T>(t.z) << ")}";
    return os.str();
}

}  // namespace dualquat_test

namespace doctest {

template <class T>
struct StringMaker<::dualquat::DualQuaternion<T>> {
    static String convert(const ::dualquat::DualQuaternion<T>& z) {
        return dualquat_test::to_string(z).c_str();
    }
};

template <class T, bool P>
struct StringMaker<dualquat_test::Approx<T, P>> {
    static String convert(const dualquat_test::Approx<T, P>& m) {
        const dualquat_test::Error& e = m.error();
        std::ostringstream os;
        os.precision(3);
        os << (P ? "approx_pose(" : "approx_dq(") << dualquat_test::to_string(m.expected())
           << ", tol " << m.tolerance() << ") [error: " << (P ? "rotation " : "real ") << e.first
           << (P ? ", translation " : ", dual ") << e.second << " (relative to " << e.scale << ")"
           << (e.finite ? "" : ", NOT FINITE") << "]";
        return os.str().c_str();
    }
};

}  // namespace doctest

#endif  // DUALQUAT_TEST_SUPPORT_HPP
