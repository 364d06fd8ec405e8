#ifndef DUALQUAT_TEST_SKIN_OUTPUTS_HPP
#define DUALQUAT_TEST_SKIN_OUTPUTS_HPP

// How the skinning tests compare two skinned streams of 3-vectors (test_skinning.cpp,
// policy_skinning.cpp): bit for bit where the arithmetic is IEEE as written, to rounding where
// the compiler may contract or reassociate.

#include <cstddef>
#include <cstring>
#include <limits>
#include <vector>

#include "support/test_support.hpp"

namespace dualquat_test::skin {

namespace ref = dualquat_test::ref;
using dualquat_test::real;
using dualquat_test::worst;

template <class T>
constexpr real eps() {
    return static_cast<real>(std::numeric_limits<T>::epsilon());
}

/// The exact claims (one bone == transform_point, bit for bit) hold for IEEE arithmetic as
/// written. -ffast-math (reassociation) and fused multiply-adds (-mfma: the compiler may contract
/// a * b + c differently in the kernel's lanes and in transform_point) change the last bits; in
/// such builds these checks compare to rounding instead (4 ulps of the vector's magnitude).
#if defined(__FAST_MATH__) || defined(__FMA__)
inline constexpr bool exact_arithmetic = false;
#else
inline constexpr bool exact_arithmetic = true;
#endif
/// |x - y| <= k eps max(1, |y|): the rounding bar of the comparisons below.
template <class T>
bool within_eps(const ref::Vec& x, const ref::Vec& y, real k) {
    return ref::norm(x - y) <= k * eps<T>() * worst(1, ref::norm(y));
}

template <class T>
ref::Vec at(const std::vector<T>& v, std::size_t i) {
    return {static_cast<real>(v[3 * i]), static_cast<real>(v[3 * i + 1]),
            static_cast<real>(v[3 * i + 2])};
}

template <class T>
bool same_bits(const T* a, const T* b, std::size_t count) {
    return std::memcmp(a, b, count * sizeof(T)) == 0;
}
template <class T>
bool same_bits(const std::vector<T>& a, const std::vector<T>& b) {
    return a.size() == b.size() && same_bits(a.data(), b.data(), a.size());
}

/// Two skinned streams of 3-vectors from the same formulas: the same bits with IEEE arithmetic
/// as written; where the compiler may contract or reassociate (exact_arithmetic false) each in
/// its own way per instantiation, within twice the accuracy bar of the kernels (8 eps of the
/// vector's scale each, the reference tests).
template <class T>
bool same_outputs(const std::vector<T>& a, const std::vector<T>& b) {
    if (exact_arithmetic) return same_bits(a, b);
    if (a.size() != b.size()) return false;
    for (std::size_t i = 0; i < a.size() / 3; ++i) {
        if (!within_eps<T>(at(a, i), at(b, i), 16)) return false;
    }
    return true;
}

}  // namespace dualquat_test::skin

#endif  // DUALQUAT_TEST_SKIN_OUTPUTS_HPP
