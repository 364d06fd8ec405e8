#ifndef DUALQUAT_FUZZ_SUPPORT_HPP
#define DUALQUAT_FUZZ_SUPPORT_HPP

/// @file
/// @brief Shared helpers of the libFuzzer targets: byte readers (raw bit patterns and bounded
/// values), a sink that keeps every result alive, long-double pose comparisons that never call
/// the library, and the report-and-trap used when a checked property fails.
///
/// Byte layouts are documented in each target and reproduced by fuzz/make_corpus.py.

#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <limits>
#include <type_traits>

#include <dualquat/dualquat.hpp>

namespace dualquat_fuzz {

namespace dq = ::dualquat;
using real = long double;

// ---- input

/// Reads raw little-endian bit patterns from the input, front to back. Past the end it wraps
/// around (short inputs still fill every argument); an empty input reads zeros.
class RawReader {
public:
    RawReader(const std::uint8_t* data, std::size_t size) : data_(data), size_(size) {}

    std::uint8_t byte() {
        if (size_ == 0) {
            return 0;
        }
        const std::uint8_t b = data_[pos_];
        pos_ = (pos_ + 1) % size_;
        return b;
    }

    template <class U>
    U bits() {
        static_assert(std::is_trivially_copyable_v<U>);
        std::uint8_t buf[sizeof(U)] = {};
        for (std::uint8_t& b : buf) {
            b = byte();
        }
        U value;
        std::memcpy(&value, buf, sizeof(U));
        return value;
    }

    /// Any bit pattern of T: NaN (any payload), infinities, subnormals, huge, -0.
    template <class T>
    T scalar() {
        return bits<T>();
    }
    template <class T>
    dq::Vector3<T> vector() {
        const T x = scalar<T>();
        const T y = scalar<T>();
        const T z = scalar<T>();
        return {x, y, z};
    }
    template <class T>
    dq::Quaternion<T> quaternion() {
        const T w = scalar<T>();
        const T x = scalar<T>();
        const T y = scalar<T>();
        const T z = scalar<T>();
        return {w, x, y, z};
    }
    template <class T>
    dq::DualQuaternion<T> dual_quaternion() {
        const dq::Quaternion<T> r = quaternion<T>();
        const dq::Quaternion<T> d = quaternion<T>();
        return {r, d};
    }

private:
    const std::uint8_t* data_;
    std::size_t size_;
    std::size_t pos_ = 0;
};

/// Maps 16-bit words to bounded values (the same words give the same values in float and
/// double, so one corpus serves both). Past the end it reads zeros.
class BoundedReader {
public:
    BoundedReader(const std::uint8_t* data, std::size_t size) : data_(data), size_(size) {}

    std::uint8_t byte() { return pos_ < size_ ? data_[pos_++] : std::uint8_t{0}; }
    std::uint16_t word() {
        const auto lo = static_cast<std::uint16_t>(byte());
        const auto hi = static_cast<std::uint16_t>(byte());
        return static_cast<std::uint16_t>(lo | (hi << 8));
    }
    /// Uniform grid on [lo, hi], both ends included (word 0 gives lo, 0xffff gives hi).
    real uniform(real lo, real hi) { return lo + (hi - lo) * (real(word()) / real(65535)); }

private:
    const std::uint8_t* data_;
    std::size_t size_;
    std::size_t pos_ = 0;
};

// ---- keeping results alive (the functions are [[nodiscard]] and inline: an unused result could
// be optimized away together with the code under test)

inline volatile std::uint64_t g_sink = 0;

template <class T>
void sink(T x) {
    if constexpr (std::is_same_v<T, bool>) {
        g_sink = g_sink + (x ? 1u : 0u);
    } else if constexpr (std::is_same_v<T, float>) {
        std::uint32_t b;
        std::memcpy(&b, &x, sizeof b);
        g_sink = g_sink ^ b;
    } else {
        static_assert(std::is_same_v<T, double>);
        std::uint64_t b;
        std::memcpy(&b, &x, sizeof b);
        g_sink = g_sink ^ b;
    }
}
template <class T>
void sink(const dq::Vector3<T>& v) {
    sink(v.x);
    sink(v.y);
    sink(v.z);
}
template <class T>
void sink(const dq::Quaternion<T>& q) {
    sink(q.w);
    sink(q.x);
    sink(q.y);
    sink(q.z);
}
template <class T>
void sink(const dq::DualQuaternion<T>& z) {
    sink(z.real);
    sink(z.dual);
}
template <class T>
void sink(const dq::DualNumber<T>& n) {
    sink(n.real);
    sink(n.dual);
}
template <class T>
void sink(const dq::ScrewParameters<T>& s) {
    sink(s.angle);
    sink(s.distance);
    sink(s.direction);
    sink(s.moment);
}
template <class T, std::size_t N>
void sink(const std::array<T, N>& a) {
    for (const T x : a) {
        sink(x);
    }
}

// ---- classification of values

template <class T>
std::array<T, 8> components(const dq::DualQuaternion<T>& z) {
    return {z.real.w, z.real.x, z.real.y, z.real.z, z.dual.w, z.dual.x, z.dual.y, z.dual.z};
}
template <class T, std::enable_if_t<std::is_floating_point_v<T>, int> = 0>
bool any_nan(T x) {
    return std::isnan(x);
}
template <class T>
bool any_nan(const dq::DualNumber<T>& n) {
    return std::isnan(n.real) || std::isnan(n.dual);
}
template <class T, std::size_t N>
bool any_nan(const std::array<T, N>& a) {
    for (const T x : a) {
        if (std::isnan(x)) {
            return true;
        }
    }
    return false;
}
template <class T, std::size_t N>
bool all_finite(const std::array<T, N>& a) {
    for (const T x : a) {
        if (!std::isfinite(x)) {
            return false;
        }
    }
    return true;
}
template <class T, std::size_t N>
bool all_nan(const std::array<T, N>& a) {
    for (const T x : a) {
        if (!std::isnan(x)) {
            return false;
        }
    }
    return true;
}
template <class T>
bool any_nan(const dq::DualQuaternion<T>& z) {
    return any_nan(components(z));
}
template <class T>
bool all_finite(const dq::DualQuaternion<T>& z) {
    return all_finite(components(z));
}
template <class T>
bool all_nan(const dq::DualQuaternion<T>& z) {
    return all_nan(components(z));
}
template <class T>
bool all_finite(const dq::Quaternion<T>& q) {
    return all_finite(std::array<T, 4>{q.w, q.x, q.y, q.z});
}
template <class T>
bool any_nan(const dq::Quaternion<T>& q) {
    return any_nan(std::array<T, 4>{q.w, q.x, q.y, q.z});
}
template <class T>
bool any_nan(const dq::Vector3<T>& v) {
    return any_nan(std::array<T, 3>{v.x, v.y, v.z});
}
template <class T>
bool any_nan(const dq::ScrewParameters<T>& s) {
    return std::isnan(s.angle) || std::isnan(s.distance) || any_nan(s.direction) ||
           any_nan(s.moment);
}

/// Every component below sqrt(max) / 4 in magnitude: squared norms of such values are finite.
/// (is_unit() forms |d|^2, so it rejects |d| beyond ~1.3e154 in double and ~1.8e19 in float.)
template <class T>
bool moderate(const dq::DualQuaternion<T>& z) {
    const T bound = std::sqrt(std::numeric_limits<T>::max()) / T(4);
    for (const T x : components(z)) {
        if (!(std::fabs(x) <= bound)) {
            return false;
        }
    }
    return true;
}

// ---- failures

/// Prints what failed and traps, so that libFuzzer saves the input as a crash artifact.
[[noreturn]] inline void fail(const char* what, const char* precision, real error, real bar) {
    std::fprintf(stderr, "dualquat fuzz: property violated [%s]: %s (error %.6Lg > bar %.6Lg)\n",
                 precision, what, error, bar);
    __builtin_trap();
}

template <class T>
const char* precision_name() {
    return std::is_same_v<T, float> ? "float" : "double";
}

template <class T>
void print(const char* name, const dq::DualQuaternion<T>& z) {
    std::fprintf(stderr,
                 "  %s = {(%.17Lg, %.17Lg, %.17Lg, %.17Lg), (%.17Lg, %.17Lg, %.17Lg, %.17Lg)}\n",
                 name, real(z.real.w), real(z.real.x), real(z.real.y), real(z.real.z),
                 real(z.dual.w), real(z.dual.x), real(z.dual.y), real(z.dual.z));
}

// ---- long-double comparisons (independent of the library)

struct RefQuat {
    real w, x, y, z;
};
struct RefVec {
    real x, y, z;
};

/// A dual quaternion in reference precision.
struct RefDq {
    RefQuat r, d;
};

template <class T>
RefQuat ref(const dq::Quaternion<T>& q) {
    return {real(q.w), real(q.x), real(q.y), real(q.z)};
}
inline RefQuat mul(RefQuat a, RefQuat b) {
    return {a.w * b.w - a.x * b.x - a.y * b.y - a.z * b.z,
            a.w * b.x + a.x * b.w + a.y * b.z - a.z * b.y,
            a.w * b.y - a.x * b.z + a.y * b.w + a.z * b.x,
            a.w * b.z + a.x * b.y - a.y * b.x + a.z * b.w};
}
inline RefQuat conj(RefQuat q) { return {q.w, -q.x, -q.y, -q.z}; }
inline RefQuat add(RefQuat a, RefQuat b) { return {a.w + b.w, a.x + b.x, a.y + b.y, a.z + b.z}; }
inline RefQuat scale(real s, RefQuat a) { return {s * a.w, s * a.x, s * a.y, s * a.z}; }
inline RefDq mul(const RefDq& a, const RefDq& b) {
    return {mul(a.r, b.r), add(mul(a.r, b.d), mul(a.d, b.r))};
}
/// The transform x' = R x + t: (r, t r / 2).
inline RefDq from_rt(RefQuat r, RefVec t) {
    return {r, scale(real(0.5), mul(RefQuat{0, t.x, t.y, t.z}, r))};
}
template <class T>
dq::DualQuaternion<T> round_to(const RefDq& z) {
    return {{static_cast<T>(z.r.w), static_cast<T>(z.r.x), static_cast<T>(z.r.y),
             static_cast<T>(z.r.z)},
            {static_cast<T>(z.d.w), static_cast<T>(z.d.x), static_cast<T>(z.d.y),
             static_cast<T>(z.d.z)}};
}
inline real norm(RefVec v) { return std::sqrt(v.x * v.x + v.y * v.y + v.z * v.z); }
/// t = vec(2 d r*).
template <class T>
RefVec ref_translation(const dq::DualQuaternion<T>& z) {
    const RefQuat q = mul(ref(z.dual), conj(ref(z.real)));
    return {2 * q.x, 2 * q.y, 2 * q.z};
}
template <class T>
real translation_norm(const dq::DualQuaternion<T>& z) {
    return norm(ref_translation(z));
}

/// max that propagates NaN.
inline real worst(real a, real b) { return (std::isnan(a) || a > b) ? a : b; }

/// Same rigid transform up to the global sign: rotation components absolutely, translations
/// relative to max(1, |t_expected|, scale). NaN if anything is not finite.
template <class T>
real pose_error(const dq::DualQuaternion<T>& actual, const dq::DualQuaternion<T>& expected,
                real scale = 0) {
    if (!all_finite(actual) || !all_finite(expected)) {
        return std::numeric_limits<real>::quiet_NaN();
    }
    const RefQuat a = ref(actual.real);
    const RefQuat b = ref(expected.real);
    const real same = worst(worst(std::fabs(a.w - b.w), std::fabs(a.x - b.x)),
                            worst(std::fabs(a.y - b.y), std::fabs(a.z - b.z)));
    const real flip = worst(worst(std::fabs(a.w + b.w), std::fabs(a.x + b.x)),
                            worst(std::fabs(a.y + b.y), std::fabs(a.z + b.z)));
    const RefVec ta = ref_translation(actual);
    const RefVec tb = ref_translation(expected);
    const real s = worst(worst(real(1), norm(tb)), scale);
    const RefVec dt = {ta.x - tb.x, ta.y - tb.y, ta.z - tb.z};
    return worst(same < flip ? same : flip, norm(dt) / s);
}

/// Same element (no sign freedom): real part absolutely, dual part relative to
/// max(1, |dual_expected|, scale).
template <class T>
real element_error(const dq::DualQuaternion<T>& actual, const dq::DualQuaternion<T>& expected,
                   real scale = 0) {
    if (!all_finite(actual) || !all_finite(expected)) {
        return std::numeric_limits<real>::quiet_NaN();
    }
    const std::array<T, 8> a = components(actual);
    const std::array<T, 8> b = components(expected);
    real r = 0;
    real d = 0;
    real dn = 0;
    for (std::size_t i = 0; i < 4; ++i) {
        r = worst(r, std::fabs(real(a[i]) - real(b[i])));
        d = worst(d, std::fabs(real(a[i + 4]) - real(b[i + 4])));
        dn += real(b[i + 4]) * real(b[i + 4]);
    }
    return worst(r, d / worst(worst(real(1), std::sqrt(dn)), scale));
}

/// max(| |r|^2 - 1 |, |r.d| / max(1, |t|, scale)); NaN if not finite. `scale`: the translation
/// magnitudes that went into computing z (its rounding errors are absolute in them).
template <class T>
real unit_defect(const dq::DualQuaternion<T>& z, real scale = 0) {
    if (!all_finite(z)) {
        return std::numeric_limits<real>::quiet_NaN();
    }
    const RefQuat r = ref(z.real);
    const RefQuat d = ref(z.dual);
    const real n2 = r.w * r.w + r.x * r.x + r.y * r.y + r.z * r.z;
    const real rd = r.w * d.w + r.x * d.x + r.y * d.y + r.z * d.z;
    return worst(std::fabs(n2 - 1),
                 std::fabs(rd) / worst(worst(real(1), translation_norm(z)), scale));
}

// ---- the core tolerances (MATH.md §7): chained property tests, unit checks

template <class T>
constexpr real chained_tol() {
    return std::is_same_v<T, float> ? real(5e-5) : real(1e-11);
}
template <class T>
constexpr real unit_tol() {
    return std::is_same_v<T, float> ? real(1e-5) : real(1e-12);
}

}  // namespace dualquat_fuzz

#endif  // DUALQUAT_FUZZ_SUPPORT_HPP
