// The runtime dispatch of the batch pair kernels (DUALQUAT_DISPATCH, config.hpp): built into
// dualquat_tests_dispatch (GCC, -O2, with test_batch.cpp, whose batch = scalar tests then run
// the dispatched kernels). Here: which registers run, and the branch edges (exact half-turns,
// dot products of exactly 0, q and -q, the series thresholds) where a different rounding in the
// dispatched code would flip a decision: the results must be the baseline's bits.

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <string>
#include <type_traits>
#include <vector>

#include <doctest/doctest.h>

#include <dualquat/batch.hpp>
#include <dualquat/dualquat.hpp>

#include "support/batch_ops.hpp"

namespace {

namespace dq = ::dualquat;
template <class T>
using DQ = dq::DualQuaternion<T>;

/// Every component the same bits (+0 and -0 differ).
template <class T>
bool same_bits(const DQ<T>& a, const DQ<T>& b) {
    using Bits = std::conditional_t<sizeof(T) == 4, std::uint32_t, std::uint64_t>;
    const T x[8] = {a.real.w, a.real.x, a.real.y, a.real.z, a.dual.w, a.dual.x, a.dual.y, a.dual.z};
    const T y[8] = {b.real.w, b.real.x, b.real.y, b.real.z, b.dual.w, b.dual.x, b.dual.y, b.dual.z};
    for (std::size_t c = 0; c < 8; ++c) {
        Bits bx = 0, by = 0;
        std::memcpy(&bx, &x[c], sizeof bx);
        std::memcpy(&by, &y[c], sizeof by);
        if (bx != by) return false;
    }
    return true;
}

/// Pairs at the kernels' branch edges, exactly representable: a and b = a * e with e a rotation
/// by pi (real part 0: the shortest-path dot is +-0), by tiny and near-pi angles, -a, a itself;
/// with translations from 0 to 1e6.
template <class T>
void edge_pairs(std::vector<DQ<T>>& as, std::vector<DQ<T>>& bs) {
    const T pi = T(3.141592653589793238462643383279502884L);
    const dq::Vector3<T> axes[] = {
        {1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {T(0.6), T(0.8), 0}, {0, T(-0.8), T(0.6)}};
    const T angles[] = {
        0,        T(1e-12),     T(1e-8),      T(1e-6), T(1e-3),      T(0.5),
        T(2.0),   pi - T(1e-3), pi - T(1e-6), pi,      pi + T(1e-6), T(2) * pi - T(1e-3),
        T(2) * pi};
    const T shifts[] = {0, T(1e-3), 1, T(1e3), T(1e6)};
    std::size_t k = 0;
    for (const auto& axis : axes) {
        for (const T angle : angles) {
            for (const T shift : shifts) {
                const dq::Vector3<T> ta{shift, -shift / 2, T(0.25) * shift};
                const DQ<T> a = dq::from_rotation_translation(
                    dq::from_axis_angle(axes[k % 5], T(0.3) * T(k % 7)), ta);
                const DQ<T> half_turn{{0, axis.x, axis.y, axis.z}, {0, 0, 0, 0}};
                const DQ<T> e =
                    angle == pi ? half_turn
                                : dq::from_rotation_translation(dq::from_axis_angle(axis, angle),
                                                                dq::Vector3<T>{shift, 0, -shift});
                as.push_back(a);
                bs.push_back(dq::normalize(a * e));
                as.push_back(a);  // the other hemisphere: dot products of the opposite sign
                bs.push_back(-bs.back());
                ++k;
            }
        }
    }
    as.push_back(as.front());  // b = a and b = -a
    bs.push_back(as.front());
    as.push_back(as.front());
    bs.push_back(-as.front());
}

/// DUALQUAT_TEST_DISPATCH=avx2 or baseline caps the dispatch for the whole program (set before
/// any test runs; CTest runs this binary once so and once uncapped).
const bool test_cap_applied = [] {
    const char* cap = std::getenv("DUALQUAT_TEST_DISPATCH");
    if (cap != nullptr && std::string(cap) == "avx2") dq::limit_dispatch(dq::Dispatch::avx2);
    if (cap != nullptr && std::string(cap) == "baseline")
        dq::limit_dispatch(dq::Dispatch::baseline);
    return true;
}();

/// What the CPU has, read here through the compiler's own CPU check.
[[maybe_unused]] bool cpu_avx512() {
    return __builtin_cpu_supports("avx512f") && __builtin_cpu_supports("avx512dq") &&
           __builtin_cpu_supports("avx512vl") && __builtin_cpu_supports("avx512bw");
}
[[maybe_unused]] bool cpu_avx2() { return __builtin_cpu_supports("avx2"); }

/// The registers() a dispatching SSE2 build reports under a cap.
[[maybe_unused]] std::string expected_registers(dq::Dispatch cap) {
    if (cap == dq::Dispatch::avx512 && cpu_avx512()) return "avx512";
    if (cap != dq::Dispatch::baseline && cpu_avx2()) return "avx2";
    return "sse2";
}

/// Restores the cap it found when it goes out of scope.
struct CapScope {
    dq::Dispatch previous;
    explicit CapScope(dq::Dispatch cap) : previous(dq::limit_dispatch(cap)) {}
    CapScope(const CapScope&) = delete;
    CapScope& operator=(const CapScope&) = delete;
    CapScope(CapScope&&) = delete;
    CapScope& operator=(CapScope&&) = delete;
    ~CapScope() { dq::limit_dispatch(previous); }
};

using dualquat_test::all_ops;
using dualquat_test::batch_op;
using dualquat_test::Op;
using dualquat_test::op_name;
using dualquat_test::scalar_op;

}  // namespace

TEST_SUITE("dispatch") {
    TEST_CASE("batch::registers() names the registers of the build or of the dispatch target") {
        CHECK(test_cap_applied);
        const std::string r = dq::batch::registers();
        MESSAGE("batch::registers(): " << r);
#if DUALQUAT_DISPATCH && !defined(__AVX__)
        CHECK(r == expected_registers(dq::dispatch_limit()));
        for (const dq::Dispatch cap :
             {dq::Dispatch::baseline, dq::Dispatch::avx2, dq::Dispatch::avx512}) {
            const CapScope scope(cap);
            CHECK(dq::dispatch_limit() == cap);
            CHECK(std::string(dq::batch::registers()) == expected_registers(cap));
        }
#elif DUALQUAT_DISPATCH
        CHECK(r == (cpu_avx512() ? "avx512" : "avx"));
#else
        CHECK((r == "avx512" || r == "avx" || r == "sse2" || r == "scalar"));
#endif
    }

#if defined(__GNUC__) && !defined(__clang__) && defined(__x86_64__) && defined(__OPTIMIZE__) && \
    !defined(__FAST_MATH__) && !defined(__AVX512F__) && !defined(DUALQUAT_NO_SIMD)
    TEST_CASE("an optimizing GCC build for x86-64 below AVX-512 dispatches") {
        CHECK(DUALQUAT_DISPATCH == 1);
    }
#endif

    TEST_CASE_TEMPLATE(
        "the batch pair kernels give the scalar functions' bits at the branch edges (half-turns, "
        "dot products of 0, q and -q, tiny and near-pi angles), whatever registers run them (each "
        "cap of limit_dispatch)",
        T, float, double) {
        std::vector<DQ<T>> a, b;
        edge_pairs(a, b);
        const std::size_t n = a.size();
        const T ts[] = {T(-0.5), 0, T(0.25), T(0.5), 1, T(1.5)};
        std::vector<T> t(n);
        for (std::size_t i = 0; i < n; ++i) t[i] = ts[i % 6];
        for (const dq::Dispatch cap :
             {dq::Dispatch::baseline, dq::Dispatch::avx2, dq::Dispatch::avx512}) {
            const CapScope scope(cap);
            const std::string registers = dq::batch::registers();
            CAPTURE(registers);
            for (const Op op : all_ops) {
                for (const T beta : {T(0), T(1), T(2), T(5)}) {
                    if (op != Op::kenlerp && beta != T(0)) continue;
                    const std::string name = op_name(op);
                    CAPTURE(name);
                    CAPTURE(beta);
                    std::vector<DQ<T>> out(n), shared(n);
                    batch_op(op, a.data(), b.data(), t.data(), beta, out.data(), n);
                    batch_op(op, a.data(), b.data(), T(0.5), beta, shared.data(), n);
                    std::size_t differ = 0, differ_shared = 0;
                    for (std::size_t i = 0; i < n; ++i) {
                        differ +=
                            same_bits(out[i], scalar_op(op, a[i], b[i], t[i], beta)) ? 0u : 1u;
                        differ_shared +=
                            same_bits(shared[i], scalar_op(op, a[i], b[i], T(0.5), beta)) ? 0u : 1u;
                    }
                    CHECK(differ == 0);
                    CHECK(differ_shared == 0);
                }
            }
        }
    }

    TEST_CASE_TEMPLATE(
        "batch::dlb on pose arrays gives the scalar bits, and the bits of short calls, on both "
        "sides of the sizes where its loop changes (2^18 float poses: the dispatch; 2^15 double "
        "poses with 64-byte registers: four lanes)",
        T, float, double) {
        std::vector<DQ<T>> ea, eb;
        edge_pairs(ea, eb);
        // batch.hpp's dispatch_dlb_poses_max and wide_dlb_double_poses_max.
        const std::size_t edge = std::size_t{1} << (std::is_same_v<T, float> ? 18 : 15);
        for (const std::size_t n : {edge, edge + 1}) {
            CAPTURE(n);
            std::vector<DQ<T>> a(n), b(n), out(n);
            std::vector<T> t(n);
            for (std::size_t i = 0; i < n; ++i) {
                a[i] = ea[i % ea.size()];
                b[i] = eb[i % eb.size()];
                t[i] = T(i % 9) / T(8);
            }
            dq::batch::dlb(a.data(), b.data(), t.data(), out.data(), n);
            // The same elements in calls of 1000 (the loop for short arrays): equal bits also
            // where the batch and the scalar function contract differently (-march=native).
            std::vector<DQ<T>> chunked(n);
            for (std::size_t i = 0; i < n; i += 1000) {
                dq::batch::dlb(a.data() + i, b.data() + i, t.data() + i, chunked.data() + i,
                               std::min<std::size_t>(1000, n - i));
            }
            std::size_t differ = 0, differ_chunked = 0;
            for (std::size_t i = 0; i < n; ++i) {
                differ += same_bits(out[i], dq::dlb(a[i], b[i], t[i])) ? 0u : 1u;
                differ_chunked += same_bits(out[i], chunked[i]) ? 0u : 1u;
            }
            CHECK(differ == 0);
            CHECK(differ_chunked == 0);
        }
    }
}
