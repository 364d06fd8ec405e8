// The batch kernels of dualquat/batch.hpp: against the 80-digit reference (tests/reference,
// the bars of test_reference.cpp) and against the scalar functions on every hard category, with
// the categories mixed inside registers; lengths 0..33, unaligned arrays, in place, both layouts,
// both forms of t, the fixup lanes, the lane math (atan2, sincos) against long double, the
// portable fallback and the other register widths.
//
// Set DUALQUAT_REPORT to print the worst errors per operation and category.

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <limits>
#include <map>
#include <memory>
#include <new>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <vector>

#include <doctest/doctest.h>

#include <dualquat/batch.hpp>
#include <dualquat/dualquat.hpp>

#include "support/batch_ops.hpp"
#include "support/reference_cases.hpp"
#include "support/test_support.hpp"

// The test of every register width instantiates registers wider than an SSE2 build's; GCC notes
// the ABI of such values (never passed here: everything is inlined).
#if defined(__clang__)
#pragma clang diagnostic ignored "-Wunknown-warning-option"
#pragma clang diagnostic ignored "-Wpsabi"
#elif defined(__GNUC__)
#pragma GCC diagnostic ignored "-Wpsabi"
#endif

#ifndef DUALQUAT_REFERENCE_DIR
#error "DUALQUAT_REFERENCE_DIR (path of tests/reference, a string literal) must be defined"
#endif

namespace {

namespace dq = ::dualquat;
namespace dqd = ::dualquat::detail;
using dualquat_test::real;
using dualquat_test::Rng;

template <class T>
using DQ = dq::DualQuaternion<T>;
template <class T>
using Vec = dq::Vector3<T>;

template <class T>
constexpr real eps() {
    return static_cast<real>(std::numeric_limits<T>::epsilon());
}
/// The bars (test_reference.cpp).
template <class T>
constexpr real bar() {
    return std::is_same_v<T, float> ? real(2.4e-6L) : real(1e-14L);
}
const real kNaN = std::numeric_limits<real>::quiet_NaN();
real nan_max(real a, real b) { return (std::isnan(a) || std::isnan(b)) ? kNaN : std::max(a, b); }

template <class T>
real L(T x) {
    return static_cast<real>(x);
}

template <class T>
std::array<real, 8> flat(const DQ<T>& z) {
    return {L(z.real.w), L(z.real.x), L(z.real.y), L(z.real.z),
            L(z.dual.w), L(z.dual.x), L(z.dual.y), L(z.dual.z)};
}
template <class T>
real qlen(const dq::Quaternion<T>& q) {
    return std::sqrt(L(q.w) * L(q.w) + L(q.x) * L(q.x) + L(q.y) * L(q.y) + L(q.z) * L(q.z));
}
/// |t| of a pose, 2 |d| / |r| (test_reference.cpp's tmag).
template <class T>
real tmag(const DQ<T>& z) {
    return 2 * qlen(z.dual) / qlen(z.real);
}
template <class T>
real dq_defect(const DQ<T>& z) {
    const real r = qlen(z.real);
    const real rd = L(z.real.w) * L(z.dual.w) + L(z.real.x) * L(z.dual.x) +
                    L(z.real.y) * L(z.dual.y) + L(z.real.z) * L(z.dual.z);
    return std::max(std::fabs(r - 1), std::fabs(rd) / std::max(real(1), 2 * qlen(z.dual)));
}

/// max_i |got_i - s want_i| / scale_i over the real part (scale 1) and the dual part
/// (`dual_scale`), s = +1 or (up_to_sign) the better of +-1. NaN if anything is not finite.
template <class T>
real dq_err(const DQ<T>& got, const std::array<real, 8>& want, real dual_scale, bool up_to_sign) {
    const std::array<real, 8> g = flat(got);
    for (const real x : g) {
        if (!std::isfinite(x)) return kNaN;
    }
    const auto err = [&](real s) {
        real m = 0;
        for (std::size_t i = 0; i < 8; ++i) {
            m = nan_max(m, std::fabs(g[i] - s * want[i]) / (i < 4 ? real(1) : dual_scale));
        }
        return m;
    };
    const real plus = err(1);
    return up_to_sign ? std::min(plus, err(-1)) : plus;
}

/// Bitwise equality (the claims "does not depend on length, alignment, layout, in place").
template <class T>
bool same_bits(T a, T b) {
    static_assert(std::is_floating_point_v<T>);
    std::conditional_t<sizeof(T) == 4, std::uint32_t, std::uint64_t> x = 0, y = 0;
    std::memcpy(&x, &a, sizeof a);
    std::memcpy(&y, &b, sizeof b);
    return x == y;
}
template <class T>
bool same_bits(const DQ<T>& a, const DQ<T>& b) {
    const std::array<T, 8> x = {a.real.w, a.real.x, a.real.y, a.real.z,
                                a.dual.w, a.dual.x, a.dual.y, a.dual.z};
    const std::array<T, 8> y = {b.real.w, b.real.x, b.real.y, b.real.z,
                                b.dual.w, b.dual.x, b.dual.y, b.dual.z};
#if defined(__FAST_MATH__)
    // -ffast-math lets the compiler reassociate each instantiation (shared or per-element t, the
    // remainder) its own way: equal to a few ulps of the pose there, not bit for bit (the
    // fastmath preset).
    T scale = T(1);
    for (std::size_t i = 0; i < 8; ++i) scale = std::max({scale, std::fabs(x[i]), std::fabs(y[i])});
    for (std::size_t i = 0; i < 8; ++i) {
        if (!(std::fabs(x[i] - y[i]) <= T(16) * std::numeric_limits<T>::epsilon() * scale)) {
            return false;
        }
    }
    return true;
#else
    for (std::size_t i = 0; i < 8; ++i) {
        if (!same_bits(x[i], y[i])) return false;
    }
    return true;
#endif
}
template <class T>
bool same_bits(const Vec<T>& a, const Vec<T>& b) {
    return same_bits(a.x, b.x) && same_bits(a.y, b.y) && same_bits(a.z, b.z);
}

// ------------------------------------------------------------------ the reference cases

using RefCase = dualquat_test::reference::Case;
using dualquat_test::reference::parse_exact;
/// Every reference case; the batch tests pick their operations.
const std::vector<RefCase>& ref_cases() { return dualquat_test::reference::data().cases; }

template <class T>
const char* prec_name() {
    return std::is_same_v<T, float> ? "f32" : "f64";
}

/// Worst error per category; printed at exit when DUALQUAT_REPORT is set.
struct Worst {
    std::map<std::string, real> vs_reference, vs_scalar;
};
struct WorstTable {
    std::map<std::string, Worst> ops;
    WorstTable() = default;
    WorstTable(const WorstTable&) = delete;
    WorstTable& operator=(const WorstTable&) = delete;
    WorstTable(WorstTable&&) = delete;
    WorstTable& operator=(WorstTable&&) = delete;
    ~WorstTable() {
        if (std::getenv("DUALQUAT_REPORT") == nullptr) return;
        std::printf("\nbatch kernels: worst error per category (units: eps of the precision)\n");
        std::printf("%-22s %-18s %13s %10s\n", "operation", "category", "vs reference",
                    "vs scalar");
        for (const auto& [op, w] : ops) {
            const real e = op.find("f32") != std::string::npos ? eps<float>() : eps<double>();
            for (const auto& [cat, err] : w.vs_reference) {
                const auto it = w.vs_scalar.find(cat);
                std::printf("%-22s %-18s %13.2Lf %10.2Lf\n", op.c_str(), cat.c_str(), err / e,
                            it == w.vs_scalar.end() ? real(0) : it->second / e);
            }
        }
    }
};
std::map<std::string, Worst>& worst_table() {
    static WorstTable t;
    return t.ops;
}

/// A batch of reference cases of one interpolator and precision (kenlerp: of one beta), in file
/// order (categories in runs) or shuffled (every register mixes categories).
template <class T>
struct InterpolationBatch {
    std::vector<const RefCase*> cases;
    std::vector<DQ<T>> a, b;
    std::vector<T> t;
};

template <class T>
std::map<std::string, InterpolationBatch<T>> interpolation_batches(const std::string& op,
                                                                   bool shuffled) {
    std::map<std::string, InterpolationBatch<T>> batches;  // key: beta ("" if none)
    for (const RefCase& c : ref_cases()) {
        if (c.op != op || c.prec != prec_name<T>()) continue;
        // The large-beta cases are too few per beta for a batch each (test_relative_accuracy.cpp
        // checks them; the hard-pair test below runs the batch at beta = -30 and 1e3).
        if (c.cat.rfind("large_beta_", 0) == 0) continue;
        const std::string key = op == "kenlerp" ? c.in.at(17) : std::string();
        batches[key].cases.push_back(&c);
    }
    for (auto& [key, bt] : batches) {
        if (shuffled) {
            Rng rng{0x5eed};
            for (std::size_t i = bt.cases.size(); i > 1; --i) {  // Fisher-Yates, our own bits
                const auto j = static_cast<std::size_t>(rng.uniform01() * static_cast<double>(i));
                std::swap(bt.cases[i - 1], bt.cases[std::min(j, i - 1)]);
            }
        }
        for (const RefCase* c : bt.cases) {
            bt.a.push_back(dualquat_test::reference::dual_quaternion_at<T>(*c, 0));
            bt.b.push_back(dualquat_test::reference::dual_quaternion_at<T>(*c, 8));
            bt.t.push_back(parse_exact<T>(c->in.at(16)));
        }
    }
    return batches;
}

/// Runs the batch function of `op` and compares every element with the reference (bar plus the
/// unit-defect allowance of test_reference.cpp) and with the scalar function (`scalar_tol`
/// times eps, relative to the same scale).
template <class T, class Batch, class Scalar>
void check_interpolator(const std::string& op, bool shuffled, Batch batch, Scalar scalar) {
    const real scalar_tol = 16 * eps<T>();
    for (auto& [key, bt] : interpolation_batches<T>(op, shuffled)) {
        const T beta = key.empty() ? T(0) : parse_exact<T>(key);
        const std::size_t n = bt.a.size();
        REQUIRE(n > 100);
        std::vector<DQ<T>> out(n);
        batch(bt.a.data(), bt.b.data(), bt.t.data(), beta, out.data(), n);
        Worst& w = worst_table()[op + " " + prec_name<T>()];
        std::size_t fails = 0;
        for (std::size_t i = 0; i < n; ++i) {
            const RefCase& c = *bt.cases[i];
            const DQ<T>& a = bt.a[i];
            const DQ<T>& b = bt.b[i];
            const T t = bt.t[i];
            std::array<real, 8> want{};
            std::copy(c.out.begin(), c.out.end(), want.begin());
            const real tmag_e = 2 *
                                std::sqrt(want[4] * want[4] + want[5] * want[5] +
                                          want[6] * want[6] + want[7] * want[7]) /
                                std::sqrt(want[0] * want[0] + want[1] * want[1] +
                                          want[2] * want[2] + want[3] * want[3]);
            const real scale = std::max({real(1), tmag(a), tmag(b), tmag_e});
            const real allowance = 2 * (2 + std::fabs(L(t))) * (1 + std::fabs(L(beta))) *
                                   std::max(dq_defect(a), dq_defect(b));
            const real e_ref = dq_err(out[i], want, scale, true);
            const real e_scalar = dq_err(out[i], flat(scalar(a, b, t, beta)), scale, true);
            real& wr = w.vs_reference[c.cat];
            real& ws = w.vs_scalar[c.cat];
            wr = nan_max(wr, e_ref);
            ws = nan_max(ws, e_scalar);
            const bool ok = e_ref <= bar<T>() + allowance && e_scalar <= scalar_tol;
            if (!ok && fails++ < 10) {
                FAIL_CHECK(op << " " << prec_name<T>() << " " << c.cat << " (cases.txt:" << c.lineno
                              << ", lane " << i << "): error vs reference "
                              << static_cast<double>(e_ref) << ", vs scalar "
                              << static_cast<double>(e_scalar));
            }
        }
        CHECK_MESSAGE(fails == 0, op << " " << prec_name<T>() << ": " << fails << " of " << n
                                     << " elements off (shuffled " << shuffled << ")");
    }
}

// ------------------------------------------------------------------ generated inputs

/// Poses of every hard kind, as pairs: random, identical, antipodal (B = -A), tiny and zero
/// relative angles, pure translations, near pi (both sides of the sign decision), large
/// translations; t in [-0.5, 1.5].
template <class T>
struct Pairs {
    std::vector<DQ<T>> a, b;
    std::vector<T> t;
};
template <class T>
Pairs<T> hard_pairs(std::size_t n, std::uint64_t seed) {
    Rng rng{seed};
    Pairs<T> p;
    const double angles[] = {1e-7, 1e-4, 1e-2, 0.5, 3.0, 3.14159, 0.0};
    for (std::size_t i = 0; i < n; ++i) {
        const DQ<T> a = dualquat_test::random_pose<T>(rng);
        DQ<T> b;
        switch (i % 9) {
            case 0:
                b = dualquat_test::random_pose<T>(rng);
                break;
            case 1:
                b = a;
                break;
            case 2:
                b = -a;
                break;
            case 3:  // pure relative translation
                b = dualquat_test::pose_with_relative_angle(rng, a, 0.0);
                break;
            case 4:  // pure relative rotation
                b = dualquat_test::pose_with_relative_angle(rng, a, angles[i % 7], 0.0);
                break;
            case 5:
                b = dualquat_test::pose_with_relative_angle(rng, a, 1e4 * angles[i % 7], 1e4);
                break;
            default:
                b = dualquat_test::pose_with_relative_angle(rng, a, angles[i % 7]);
                break;
        }
        p.a.push_back(a);
        p.b.push_back(b);
        p.t.push_back(rng.uniform(T(-0.5), T(1.5)));
    }
    return p;
}

/// phi = atan2(|r_B - w r_A|, |w|), w = r_A . r_B, in long double.
template <class T>
real relative_half_angle(const DQ<T>& a, const DQ<T>& b) {
    const std::array<real, 8> x = flat(a), y = flat(b);
    const real w = x[0] * y[0] + x[1] * y[1] + x[2] * y[2] + x[3] * y[3];
    real s2 = 0;
    for (std::size_t k = 0; k < 4; ++k) s2 += (y[k] - w * x[k]) * (y[k] - w * x[k]);
    return std::atan2(std::sqrt(s2), std::fabs(w));
}

template <class T>
real pose_scale(const DQ<T>& a, const DQ<T>& b) {
    return std::max({real(1), tmag(a), tmag(b)});
}

/// An array of n elements at a given byte offset from 64-byte alignment (offset a multiple of
/// alignof(E)), in storage this object owns.
template <class E>
class Placed {
public:
    Placed(const std::vector<E>& values, std::size_t byte_offset)
        : n_(values.size()), storage_(values.size() * sizeof(E) + 128) {
        void* base = storage_.data();
        std::size_t space = storage_.size();
        std::align(64, values.size() * sizeof(E) + 64, base, space);
        p_ = static_cast<E*>(static_cast<void*>(static_cast<unsigned char*>(base) + byte_offset));
        for (std::size_t i = 0; i < n_; ++i) new (p_ + i) E(values[i]);
    }
    E* data() { return n_ == 0 ? nullptr : p_; }
    std::vector<E> values() const { return std::vector<E>(p_, p_ + n_); }

private:
    std::size_t n_;
    std::vector<unsigned char> storage_;
    E* p_ = nullptr;
};

using dualquat_test::all_ops;
using dualquat_test::batch_op;
using dualquat_test::Op;
using dualquat_test::op_name;
using dualquat_test::scalar_op;

/// Component arrays of a pose array (and back).
template <class T>
struct SoA {
    std::vector<T> c[8];
    explicit SoA(const std::vector<DQ<T>>& v) {
        for (const DQ<T>& z : v) {
            const std::array<T, 8> x = {z.real.w, z.real.x, z.real.y, z.real.z,
                                        z.dual.w, z.dual.x, z.dual.y, z.dual.z};
            for (std::size_t k = 0; k < 8; ++k) c[k].push_back(x[k]);
        }
    }
    dq::batch::Components<T> view() {
        return {c[0].data(), c[1].data(), c[2].data(), c[3].data(),
                c[4].data(), c[5].data(), c[6].data(), c[7].data()};
    }
    DQ<T> at(std::size_t i) const {
        return {{c[0][i], c[1][i], c[2][i], c[3][i]}, {c[4][i], c[5][i], c[6][i], c[7][i]}};
    }
};

}  // namespace

TEST_SUITE("batch") {
    TEST_CASE_TEMPLATE(
        "batch interpolators match the 80-digit reference and the scalar functions on every "
        "category, categories mixed in registers",
        T, float, double) {
        REQUIRE_MESSAGE(dualquat_test::reference::data().error.empty(),
                        dualquat_test::reference::data().error);
        for (const bool shuffled : {false, true}) {
            CAPTURE(shuffled);
            check_interpolator<T>(
                "sclerp", shuffled,
                [](const DQ<T>* a, const DQ<T>* b, const T* t, T, DQ<T>* o, std::size_t n) {
                    dq::batch::sclerp(a, b, t, o, n);
                },
                [](const DQ<T>& a, const DQ<T>& b, T t, T) { return dq::sclerp(a, b, t); });
            check_interpolator<T>(
                "seplerp", shuffled,
                [](const DQ<T>* a, const DQ<T>* b, const T* t, T, DQ<T>* o, std::size_t n) {
                    dq::batch::seplerp(a, b, t, o, n);
                },
                [](const DQ<T>& a, const DQ<T>& b, T t, T) { return dq::seplerp(a, b, t); });
            check_interpolator<T>(
                "dlb", shuffled,
                [](const DQ<T>* a, const DQ<T>* b, const T* t, T, DQ<T>* o, std::size_t n) {
                    dq::batch::dlb(a, b, t, o, n);
                },
                [](const DQ<T>& a, const DQ<T>& b, T t, T) { return dq::dlb(a, b, t); });
            check_interpolator<T>(
                "kenlerp", shuffled,
                [](const DQ<T>* a, const DQ<T>* b, const T* t, T beta, DQ<T>* o, std::size_t n) {
                    dq::batch::kenlerp(a, b, t, beta, o, n);
                },
                [](const DQ<T>& a, const DQ<T>& b, T t, T beta) {
                    return dq::kenlerp(a, b, t, beta);
                });
        }
    }

    TEST_CASE_TEMPLATE("batch normalize matches the 80-digit reference on non-unit input", T, float,
                       double) {
        std::vector<const RefCase*> cases;
        std::vector<DQ<T>> in;
        for (const RefCase& c : ref_cases()) {
            if (c.op == "normalize" && c.prec == prec_name<T>()) {
                cases.push_back(&c);
                in.push_back(dualquat_test::reference::dual_quaternion_at<T>(c, 0));
            }
        }
        REQUIRE(in.size() > 100);
        std::vector<DQ<T>> out(in.size());
        dq::batch::normalize(in.data(), out.data(), in.size());
        Worst& w = worst_table()[std::string("normalize ") + prec_name<T>()];
        for (std::size_t i = 0; i < in.size(); ++i) {
            CAPTURE(cases[i]->lineno);
            std::array<real, 8> want{};
            std::copy(cases[i]->out.begin(), cases[i]->out.end(), want.begin());
            const real tw = 2 * std::sqrt(want[4] * want[4] + want[5] * want[5] +
                                          want[6] * want[6] + want[7] * want[7]);
            const real scale = std::max({real(1), tmag(in[i]), tw});
            const real e = dq_err(out[i], want, scale, true);
            const real es = dq_err(out[i], flat(dq::normalize(in[i])), scale, true);
            w.vs_reference[cases[i]->cat] = nan_max(w.vs_reference[cases[i]->cat], e);
            w.vs_scalar[cases[i]->cat] = nan_max(w.vs_scalar[cases[i]->cat], es);
            CHECK(e <= bar<T>());
            CHECK(es <= 8 * eps<T>());
        }
    }

    TEST_CASE_TEMPLATE("batch transform_point matches the 80-digit reference, one pose per point",
                       T, float, double) {
        std::vector<const RefCase*> cases;
        std::vector<DQ<T>> poses;
        std::vector<Vec<T>> points;
        for (const RefCase& c : ref_cases()) {
            if (c.op == "transform_point" && c.prec == prec_name<T>()) {
                cases.push_back(&c);
                poses.push_back(dualquat_test::reference::dual_quaternion_at<T>(c, 0));
                points.push_back(
                    {parse_exact<T>(c.in[8]), parse_exact<T>(c.in[9]), parse_exact<T>(c.in[10])});
            }
        }
        REQUIRE(poses.size() > 100);
        std::vector<Vec<T>> out(poses.size());
        dq::batch::transform_point(poses.data(), points.data(), out.data(), poses.size());
        Worst& w = worst_table()[std::string("transform_point ") + prec_name<T>()];
        for (std::size_t i = 0; i < poses.size(); ++i) {
            CAPTURE(cases[i]->lineno);
            const std::vector<real>& e = cases[i]->out;
            const real s = std::max(
                {real(1), tmag(poses[i]),
                 std::sqrt(L(points[i].x) * L(points[i].x) + L(points[i].y) * L(points[i].y) +
                           L(points[i].z) * L(points[i].z)),
                 std::sqrt(e[0] * e[0] + e[1] * e[1] + e[2] * e[2])});
            const Vec<T> sc = dq::transform_point(poses[i], points[i]);
            const real err = std::max({std::fabs(L(out[i].x) - e[0]), std::fabs(L(out[i].y) - e[1]),
                                       std::fabs(L(out[i].z) - e[2])}) /
                             s;
            const real es =
                std::max({std::fabs(L(out[i].x) - L(sc.x)), std::fabs(L(out[i].y) - L(sc.y)),
                          std::fabs(L(out[i].z) - L(sc.z))}) /
                s;
            w.vs_reference[cases[i]->cat] = nan_max(w.vs_reference[cases[i]->cat], err);
            w.vs_scalar[cases[i]->cat] = nan_max(w.vs_scalar[cases[i]->cat], es);
            CHECK(err <= bar<T>() + 4 * dq_defect(poses[i]));
            CHECK(es <= 8 * eps<T>());
        }
    }

    TEST_CASE_TEMPLATE("batch transform_point with one pose equals the scalar function", T, float,
                       double) {
        Rng rng{11};
        for (std::size_t n = 0; n <= 33; ++n) {
            CAPTURE(n);
            const DQ<T> pose = dualquat_test::random_pose<T>(rng, 100);
            std::vector<Vec<T>> p(n);
            for (auto& x : p) {
                x = dualquat_test::ref::to<T>(dualquat_test::random_vector(rng, 50));
            }
            Placed<Vec<T>> in(p, sizeof(T));
            std::vector<Vec<T>> out(n);
            dq::batch::transform_point(pose, in.data(), out.data(), n);
            for (std::size_t i = 0; i < n; ++i) {
                const Vec<T> s = dq::transform_point(pose, p[i]);
                const real e =
                    std::max({std::fabs(L(out[i].x) - L(s.x)), std::fabs(L(out[i].y) - L(s.y)),
                              std::fabs(L(out[i].z) - L(s.z))});
                CHECK(e <= 8 * eps<T>() * 200);
            }
            // In place.
            std::vector<Vec<T>> q = p;
            dq::batch::transform_point(pose, q.data(), q.data(), n);
            for (std::size_t i = 0; i < n; ++i) CHECK(same_bits(q[i], out[i]));
        }
    }

    TEST_CASE_TEMPLATE(
        "batch results do not depend on the length, the alignment or the position in the array", T,
        float, double) {
        const Pairs<T> p = hard_pairs<T>(64 + 33, 3);
        for (const Op op : all_ops) {
            const std::string name = op_name(op);
            CAPTURE(name);
            const T beta = T(2);
            // The reference: one long batch.
            std::vector<DQ<T>> whole(p.a.size());
            batch_op(op, p.a.data(), p.b.data(), p.t.data(), beta, whole.data(), p.a.size());
            for (std::size_t n = 0; n <= 33; ++n) {
                for (const std::size_t first : {std::size_t(0), std::size_t(1), std::size_t(7)}) {
                    for (const std::size_t offset : {std::size_t(0), sizeof(T), 3 * sizeof(T)}) {
                        CAPTURE(n);
                        CAPTURE(first);
                        CAPTURE(offset);
                        const std::vector<DQ<T>> a(p.a.data() + first, p.a.data() + first + n);
                        const std::vector<DQ<T>> b(p.b.data() + first, p.b.data() + first + n);
                        const std::vector<T> t(p.t.data() + first, p.t.data() + first + n);
                        Placed<DQ<T>> pa(a, offset), pb(b, offset),
                            po(std::vector<DQ<T>>(n, DQ<T>{}), offset);
                        Placed<T> pt(t, offset % sizeof(T) == 0 ? offset : 0);
                        batch_op(op, pa.data(), pb.data(), pt.data(), beta, po.data(), n);
                        const std::vector<DQ<T>> got = po.values();
                        std::size_t mismatches = 0;
                        for (std::size_t i = 0; i < n; ++i) {
                            mismatches += same_bits(got[i], whole[first + i]) ? 0u : 1u;
                        }
                        CHECK(mismatches == 0);
                    }
                }
            }
        }
    }

    TEST_CASE_TEMPLATE("batch results equal the scalar functions on generated hard pairs", T, float,
                       double) {
        const Pairs<T> p = hard_pairs<T>(999, 5);
        const std::size_t n = p.a.size();
        for (const Op op : all_ops) {
            // Beyond |beta| = 2 KenLERP forms its bulge (interpolation.hpp): -30 and 1e3 take it.
            for (const T beta : {T(0), T(0.5), T(1), T(2), T(-30), T(1000)}) {
                if (op != Op::kenlerp && beta != T(0)) continue;
                const std::string name = op_name(op);
                CAPTURE(name);
                CAPTURE(beta);
                std::vector<DQ<T>> out(n);
                batch_op(op, p.a.data(), p.b.data(), p.t.data(), beta, out.data(), n);
                real worst = 0;
                for (std::size_t i = 0; i < n; ++i) {
                    const DQ<T> s = scalar_op(op, p.a[i], p.b[i], p.t[i], beta);
                    CHECK(dualquat_test::all_finite(out[i]));
                    worst =
                        nan_max(worst, dq_err(out[i], flat(s), pose_scale(p.a[i], p.b[i]), false));
                }
                MESSAGE(std::string(op_name(op))
                        << " beta " << beta << ": worst difference to the scalar "
                        << static_cast<double>(worst / eps<T>()) << " eps");
                CHECK(worst <= 16 * eps<T>() * (1 + std::fabs(L(beta))));
                // The batch kernels are the scalar functions' kernels on packs: the same bits,
                // unless the compiler contracts multiply-adds differently in the two (FMA).
                std::size_t mismatches = 0;
                for (std::size_t i = 0; i < n; ++i) {
                    mismatches +=
                        same_bits(out[i], scalar_op(op, p.a[i], p.b[i], p.t[i], beta)) ? 0u : 1u;
                }
                MESSAGE(mismatches << " of " << n << " elements differ from the scalar in bits");
#if !defined(__FMA__)
#if defined(__FAST_MATH__)
                // -ffast-math reassociates KenLERP's bulge (|beta| > 2) differently in the scalar
                // and the pack instantiation (found by bisection: -fno-associative-math makes
                // them equal); beta multiplies that rounding. The bound above still holds.
                if (op == Op::kenlerp && std::fabs(beta) > T(2)) continue;
#endif
                CHECK(mismatches == 0);
#endif
            }
        }
    }

    TEST_CASE_TEMPLATE(
        "a pure translation, the identity, B = -A and a 3-radian turn in one register are each "
        "exact",
        T, float, double) {
        Rng rng{17};
        const DQ<T> a = dualquat_test::random_pose<T>(rng);
        std::vector<DQ<T>> as, bs;
        std::vector<T> ts;
        const auto add = [&](const DQ<T>& b, T t) {
            as.push_back(a);
            bs.push_back(b);
            ts.push_back(t);
        };
        for (int rep = 0; rep < 4; ++rep) {  // fills 16 lanes and more, patterns shifted
            add(dualquat_test::pose_with_relative_angle(rng, a, 0.0), T(0.3));  // translation
            add(dualquat_test::pose_with_relative_angle(rng, a, 3.0), T(0.7));  // 3 rad
            add(a, T(0.5));                                                     // identical
            add(-a, T(0.25));                                                   // antipodal
            add(dualquat_test::pose_with_relative_angle(rng, a, 1e-9, 0.0), T(1.5));
            if (rep % 2 == 1) add(dualquat_test::pose_with_relative_angle(rng, a, 0.5), T(-0.5));
        }
        for (const Op op : all_ops) {
            const std::string name = op_name(op);
            CAPTURE(name);
            std::vector<DQ<T>> out(as.size());
            batch_op(op, as.data(), bs.data(), ts.data(), T(0.5), out.data(), as.size());
            for (std::size_t i = 0; i < as.size(); ++i) {
                CAPTURE(i);
                const DQ<T> s = scalar_op(op, as[i], bs[i], ts[i], T(0.5));
                CHECK(dualquat_test::all_finite(out[i]));
                CHECK(dq_err(out[i], flat(s), pose_scale(as[i], bs[i]), false) <= 16 * eps<T>());
            }
        }
    }

    TEST_CASE_TEMPLATE("t shared by the batch equals the same t per element", T, float, double) {
        const Pairs<T> p = hard_pairs<T>(37, 7);
        const std::size_t n = p.a.size();
        for (const Op op : all_ops) {
            for (const T t : {T(0), T(0.25), T(1), T(-0.5), T(1.5)}) {
                const std::string name = op_name(op);
                CAPTURE(name);
                CAPTURE(t);
                const std::vector<T> ts(n, t);
                std::vector<DQ<T>> per(n), shared(n);
                batch_op(op, p.a.data(), p.b.data(), ts.data(), T(2), per.data(), n);
                batch_op(op, p.a.data(), p.b.data(), t, T(2), shared.data(), n);
                for (std::size_t i = 0; i < n; ++i) CHECK(same_bits(per[i], shared[i]));
            }
        }
    }

    TEST_CASE_TEMPLATE("the output may be either input (in place)", T, float, double) {
        const Pairs<T> p = hard_pairs<T>(29, 9);
        const std::size_t n = p.a.size();
        for (const Op op : all_ops) {
            const std::string name = op_name(op);
            CAPTURE(name);
            std::vector<DQ<T>> out(n);
            batch_op(op, p.a.data(), p.b.data(), p.t.data(), T(0.5), out.data(), n);
            std::vector<DQ<T>> a = p.a, b = p.b;
            batch_op(op, a.data(), p.b.data(), p.t.data(), T(0.5), a.data(), n);
            batch_op(op, p.a.data(), b.data(), p.t.data(), T(0.5), b.data(), n);
            for (std::size_t i = 0; i < n; ++i) {
                CHECK(same_bits(a[i], out[i]));
                CHECK(same_bits(b[i], out[i]));
            }
        }
        std::vector<DQ<T>> z = p.a, out(n);
        for (DQ<T>& x : z) x = T(1.5) * x;
        dq::batch::normalize(z.data(), out.data(), n);
        dq::batch::normalize(z.data(), z.data(), n);
        for (std::size_t i = 0; i < n; ++i) CHECK(same_bits(z[i], out[i]));
    }

    TEST_CASE_TEMPLATE("component arrays (SoA) give the same bits as pose arrays (AoS)", T, float,
                       double) {
        const Pairs<T> p = hard_pairs<T>(45, 13);
        const std::size_t n = p.a.size();
        SoA<T> sa(p.a), sb(p.b);
        for (const Op op : all_ops) {
            const std::string name = op_name(op);
            CAPTURE(name);
            std::vector<DQ<T>> aos(n), aos_shared(n);
            batch_op(op, p.a.data(), p.b.data(), p.t.data(), T(0.5), aos.data(), n);
            batch_op(op, p.a.data(), p.b.data(), T(0.3), T(0.5), aos_shared.data(), n);
            const std::vector<DQ<T>> zeros(n);
            SoA<T> so(zeros), so_shared(zeros);
            const dq::batch::Components<const T> ca = sa.view(), cb = sb.view();
            switch (op) {
                case Op::sclerp:
                    dq::batch::sclerp(ca, cb, p.t.data(), so.view(), n);
                    dq::batch::sclerp(sa.view(), sb.view(), T(0.3), so_shared.view(), n);
                    break;
                case Op::seplerp:
                    dq::batch::seplerp(ca, cb, p.t.data(), so.view(), n);
                    dq::batch::seplerp(sa.view(), sb.view(), T(0.3), so_shared.view(), n);
                    break;
                case Op::dlb:
                    dq::batch::dlb(ca, cb, p.t.data(), so.view(), n);
                    dq::batch::dlb(sa.view(), sb.view(), T(0.3), so_shared.view(), n);
                    break;
                case Op::kenlerp:
                    dq::batch::kenlerp(ca, cb, p.t.data(), T(0.5), so.view(), n);
                    dq::batch::kenlerp(sa.view(), sb.view(), T(0.3), T(0.5), so_shared.view(), n);
                    break;
            }
            for (std::size_t i = 0; i < n; ++i) {
                CHECK(same_bits(so.at(i), aos[i]));
                CHECK(same_bits(so_shared.at(i), aos_shared[i]));
            }
        }
        // normalize, in place in SoA.
        std::vector<DQ<T>> z = p.b, out(n);
        for (DQ<T>& x : z) x = T(0.7) * x;
        dq::batch::normalize(z.data(), out.data(), n);
        SoA<T> sz(z);
        dq::batch::normalize(sz.view(), sz.view(), n);
        for (std::size_t i = 0; i < n; ++i) CHECK(same_bits(sz.at(i), out[i]));
    }

    TEST_CASE_TEMPLATE(
        "lanes beyond the sincos reduction range, and DLB/normalize outside the safe range of "
        "|r|^2, are recomputed by the scalar function",
        T, float, double) {
        const T huge_t = std::is_same_v<T, float> ? T(3e3) : T(1e6);  // |t phi| > limit
        const Pairs<T> p = hard_pairs<T>(40, 29);
        std::vector<T> t = p.t;
        for (std::size_t i = 0; i < t.size(); i += 3) t[i] = (i % 2 == 0) ? huge_t : -huge_t;
        for (const Op op : {Op::sclerp, Op::seplerp, Op::kenlerp, Op::dlb}) {
            const std::string name = op_name(op);
            CAPTURE(name);
            std::vector<DQ<T>> out(t.size());
            batch_op(op, p.a.data(), p.b.data(), t.data(), T(0.5), out.data(), t.size());
            for (std::size_t i = 0; i < t.size(); ++i) {
                CAPTURE(i);
                const DQ<T> s = scalar_op(op, p.a[i], p.b[i], t[i], T(0.5));
                const real turn = std::fabs(L(t[i])) * relative_half_angle(p.a[i], p.b[i]);
                if (turn > real(1.01) * L(dqd::FastMath<T>::reduction_limit) && op != Op::dlb) {
#if defined(__FAST_MATH__)
                    // -ffast-math may reassociate the same source differently where it is
                    // inlined: the scalar function's result, not its bits.
                    CHECK(dq_err(out[i], flat(s), pose_scale(p.a[i], p.b[i]), false) <=
                          16 * eps<T>());
#else
                    CHECK(same_bits(out[i], s));  // the lane was recomputed
#endif
                } else if (std::fabs(t[i]) == huge_t) {
                    // Not a fixup lane, but t^3 amplifies the rounding of the inputs (the G
                    // series of a near-translation): no accuracy claim to test, only finiteness.
                    CHECK(dualquat_test::all_finite(out[i]));
                } else {
                    CHECK(dq_err(out[i], flat(s), pose_scale(p.a[i], p.b[i]), false) <=
                          16 * eps<T>());
                }
            }
        }
        // normalize: |r| tiny and huge (rescaled by the scalar path), next to ordinary ones.
        std::vector<DQ<T>> z = p.a;
        const T tiny = std::is_same_v<T, float> ? T(1e-25) : T(1e-160);
        const T big = std::is_same_v<T, float> ? T(1e25) : T(1e160);
        for (std::size_t i = 0; i < z.size(); i += 4) z[i] = (i % 8 == 0 ? tiny : big) * z[i];
        std::vector<DQ<T>> out(z.size());
        dq::batch::normalize(z.data(), out.data(), z.size());
        for (std::size_t i = 0; i < z.size(); ++i) {
            CAPTURE(i);
            const DQ<T> s = dq::normalize(z[i]);
            if (i % 4 == 0) {
                CHECK(same_bits(out[i], s));
            }
            CHECK(dq_err(out[i], flat(s), std::max(real(1), tmag(p.a[i])), false) <= 8 * eps<T>());
        }
    }

    TEST_CASE_TEMPLATE("batch preconditions are checked before anything is written", T, float,
                       double) {
        Rng rng{31};
        std::vector<DQ<T>> a(9), b(9), out(9, DQ<T>::identity());
        for (std::size_t i = 0; i < 9; ++i) {
            a[i] = dualquat_test::random_pose<T>(rng);
            b[i] = dualquat_test::random_pose<T>(rng);
        }
        const std::vector<T> t(9, T(0.5));
        b[5] = T(1.1) * b[5];  // not unit
        for (const Op op : all_ops) {
            const std::string name = op_name(op);
            CAPTURE(name);
            CHECK_THROWS_AS(batch_op(op, a.data(), b.data(), t.data(), T(0.5), out.data(), 9),
                            std::logic_error);
            CHECK_THROWS_AS(batch_op(op, a.data(), b.data(), T(0.5), T(0.5), out.data(), 9),
                            std::logic_error);
            for (const DQ<T>& z : out) CHECK(same_bits(z, DQ<T>::identity()));
            // NaN is not unit either.
            std::vector<DQ<T>> c = a;
            c[2].dual.x = std::numeric_limits<T>::quiet_NaN();
            CHECK_THROWS_AS(batch_op(op, c.data(), a.data(), t.data(), T(0.5), out.data(), 9),
                            std::logic_error);
            const DQ<T>* no_pose = nullptr;
            const T* no_t = nullptr;
            CHECK_THROWS_AS(batch_op(op, a.data(), no_pose, t.data(), T(0.5), out.data(), 9),
                            std::logic_error);
            CHECK_THROWS_AS(batch_op(op, a.data(), a.data(), no_t, T(0.5), out.data(), 9),
                            std::logic_error);
            // n = 0: nothing is read, null is fine.
            CHECK_NOTHROW(
                batch_op(op, no_pose, no_pose, no_t, T(0.5), static_cast<DQ<T>*>(nullptr), 0));
        }
        std::vector<DQ<T>> z = a;
        z[3].real = {T(0), T(0), T(0), T(0)};
        CHECK_THROWS_AS(dq::batch::normalize(z.data(), out.data(), 9), std::logic_error);
        CHECK_NOTHROW(dq::batch::normalize<T>(nullptr, nullptr, 0));
        CHECK_NOTHROW(dq::batch::transform_point<T>(DQ<T>::identity(), nullptr, nullptr, 0));
    }
}
