// Tight, single-point checks that a mutation round (issue 12 item 10: one deliberate bug in
// include/dualquat at a time, the suite rerun) found missing: each test here kills a mutant that
// every other test let through.
//
// - log, exp and pow: the vector parts relative to their own size at fixed angles on both sides
//   of each series threshold (docs/math.md §7, detail/series.hpp), at 10x and at 1/10 of each.
//   The thresholds are written here as numbers, not read from the code: a threshold moved in the
//   code moves no test point. (Absolute checks of a vector part of size phi let an error of phi
//   times the bar through.)
// - normalize: one call in the range of its second projection pass (|k| > 64).
// - atan2_first_quadrant: the mean signed error per sector (a shift by a wrong low part of
//   k pi/4 stays inside the 2-ulp bound of test_fast_math.cpp).
// - the shortest-path rule at r_A . r_B = 0 exactly, for DLB and the batch forms.
//
// References in long double from the rounded input itself (so the input's rounding is not
// charged to the function): the screw parameters of the input normalized in long double (K(10):
// theta = 2 atan2(|v|, w), l = v / |v|, d = t . l, m = 1/2 (t x l + cot(theta/2) (t - d l))) and
// from_screw of the scaled parameters; normalize by its definition (docs/math.md §2); closed
// forms for the exact-pi pair. No formula of the library is used.
//
// Bars, in eps of the precision: twice the worst error measured at these points, rounded up to
// a half (GCC 12.2 -O0 SSE2, GCC -O2 -mavx2 -mfma, GCC -O2 DUALQUAT_NO_SIMD, Clang 14 -O2 -mavx2
// -mfma; x86-64).

#include <cmath>
#include <limits>
#include <vector>

#include <doctest/doctest.h>

#include <dualquat/batch.hpp>
#include <dualquat/dualquat.hpp>

#include "support/reference_cases.hpp"
#include "support/test_support.hpp"

namespace dq = dualquat;
using namespace dualquat_test;

namespace {

/// The thresholds of docs/math.md §7 on x = max(1, |tau|) phi (phi for log and exp): small
/// (double 1e-3, float 3e-2) and cancelling (double 0.02, float 0.1), each at 1 -+ 1 %, at 10x
/// and at 1/10 (10x: where a threshold moved up by 10 puts a truncated series on the closed
/// form's side), and one point far below.
template <class T>
std::vector<real> fixed_points() {
    if constexpr (is_float_v<T>) {
        return {1e-3L,    0.0297L, 0.0303L, 0.297L,  0.303L, 0.00297L,
                0.00303L, 0.099L,  0.101L,  0.0099L, 0.0101L};
    } else {
        return {1e-4L,   0.00099L, 0.00101L, 0.0099L, 0.0101L,  0.000099L, 0.000101L,
                0.0198L, 0.0202L,  0.198L,   0.202L,  0.00198L, 0.00202L};
    }
}

struct RefScrew {
    real angle, distance;
    ref::Vec l, m;
};

/// The screw parameters (K(10)) of z normalized in long double; angle in (0, 2 pi).
RefScrew screw_of(ref::Dq z) {
    const real n2 = z.r.w * z.r.w + z.r.x * z.r.x + z.r.y * z.r.y + z.r.z * z.r.z;
    const real n = std::sqrt(n2);
    const real k = (z.r.w * z.d.w + z.r.x * z.d.x + z.r.y * z.d.y + z.r.z * z.d.z) / n2;
    z.d = real(1) / n * (z.d + (-k) * z.r);
    z.r = real(1) / n * z.r;
    const ref::Vec v = ref::vec(z.r);
    const real s = ref::norm(v);
    RefScrew o{};
    o.angle = 2 * std::atan2(s, z.r.w);
    o.l = (real(1) / s) * v;
    const ref::Vec t = ref::translation(z);
    o.distance = ref::dot(t, o.l);
    const real cot = std::cos(o.angle / 2) / std::sin(o.angle / 2);
    o.m = real(0.5) * (ref::cross(t, o.l) + cot * (t - o.distance * o.l));
    return o;
}

/// |a - b| / |b| in eps of T.
template <class T>
real relative(const ref::Vec& a, const ref::Vec& b) {
    return ref::norm(a - b) / ref::norm(b) / static_cast<real>(std::numeric_limits<T>::epsilon());
}

/// Test poses of half angle phi: an axis through the origin with a translation along it, and an
/// axis through (3, -2, 5) without and with one (the dual vector part then has a part
/// perpendicular to the axis).
template <class T>
std::vector<dq::DualQuaternion<T>> poses(real phi) {
    const ref::Vec l = {real(0.48), real(-0.6), real(0.64)};  // unit
    const ref::Vec m = ref::cross(ref::Vec{3, -2, 5}, l);
    const ref::Vec zero = {0, 0, 0};
    return {ref::to<T>(ref::from_screw(2 * phi, real(1.5), l, zero)),
            ref::to<T>(ref::from_screw(2 * phi, real(0), l, m)),
            ref::to<T>(ref::from_screw(2 * phi, real(-2.5), l, m))};
}

template <class T>
constexpr real bar(real float_bar, real double_bar) {
    return is_float_v<T> ? float_bar : double_bar;
}

}  // namespace

TEST_SUITE("series thresholds, relative") {
    TEST_CASE_TEMPLATE(
        "log's vector parts are relatively accurate at fixed angles on both sides of its "
        "thresholds",
        T, float, double) {
        real& w_om = worst_error<T>("log omega relative (eps), fixed threshold points");
        real& w_u = worst_error<T>("log u relative (eps), fixed threshold points");
        for (const real phi : fixed_points<T>()) {
            for (const auto& z : poses<T>(phi)) {
                CAPTURE(phi);
                CAPTURE(z);
                const ref::Dq zr = ref::of(z);
                const RefScrew s = screw_of(zr);
                // log = (theta/2 l, (d l + theta m) / 2), docs/math.md 4.3.
                const ref::Vec om = (s.angle / 2) * s.l;
                const ref::Vec u = real(0.5) * (s.distance * s.l + s.angle * s.m);
                const auto lg = dq::log(z);
                const real e_om = relative<T>(ref::vec(ref::of(lg.real)), om);
                const real e_u = relative<T>(ref::vec(ref::of(lg.dual)), u);
                w_om = worst(w_om, e_om);
                w_u = worst(w_u, e_u);
                CHECK(e_om <= bar<T>(1.0L, 2.0L));
                CHECK(e_u <= bar<T>(1.5L, 2.5L));
            }
        }
    }

    TEST_CASE_TEMPLATE(
        "exp's vector parts are relatively accurate at fixed angles on both sides of its "
        "thresholds",
        T, float, double) {
        real& w_v = worst_error<T>("exp real vector relative (eps), fixed threshold points");
        real& w_d = worst_error<T>("exp dual vector relative (eps), fixed threshold points");
        const ref::Vec l = {real(0.48), real(-0.6), real(0.64)};
        const ref::Vec m = ref::cross(ref::Vec{3, -2, 5}, l);
        for (const real phi : fixed_points<T>()) {
            for (const real d : {real(0), real(1.5)}) {
                CAPTURE(phi);
                CAPTURE(d);
                // The pure dual vector (theta/2 l, (d l + theta m) / 2), rounded to T.
                const ref::Vec om0 = phi * l;
                const ref::Vec u0 = real(0.5) * (d * l + (2 * phi) * m);
                const dq::DualQuaternion<T> a = {{T(0), T(om0.x), T(om0.y), T(om0.z)},
                                                 {T(0), T(u0.x), T(u0.y), T(u0.z)}};
                CAPTURE(a);
                // Its screw, read back from the rounded values: theta = 2 |omega|,
                // l = omega / |omega|, d = 2 u . l, m = (2 u - d l) / theta (perpendicular to l).
                const ref::Vec om = ref::vec(ref::of(a.real)), u = ref::vec(ref::of(a.dual));
                const real theta = 2 * ref::norm(om);
                const ref::Vec ll = (real(2) / theta) * om;
                const real dd = 2 * ref::dot(u, ll);
                const ref::Vec mm = (real(1) / theta) * (real(2) * u - dd * ll);
                const ref::Dq want = ref::from_screw(theta, dd, ll, mm);
                const auto got = dq::exp(a);
                const real e_v = relative<T>(ref::vec(ref::of(got.real)), ref::vec(want.r));
                const real e_d = relative<T>(ref::vec(ref::of(got.dual)), ref::vec(want.d));
                w_v = worst(w_v, e_v);
                w_d = worst(w_d, e_d);
                CHECK(e_v <= bar<T>(1.5L, 1.5L));
                CHECK(e_d <= bar<T>(1.5L, 1.5L));
            }
        }
    }

    TEST_CASE_TEMPLATE(
        "pow's vector parts are relatively accurate at fixed angles on both sides of its "
        "thresholds",
        T, float, double) {
        real& w_v = worst_error<T>("pow real vector relative (eps), fixed threshold points");
        real& w_d = worst_error<T>("pow dual vector relative (eps), fixed threshold points");
        for (const real x : fixed_points<T>()) {
            for (const real tau :
                 {real(-0.5), real(0.3), real(0.5), real(0.7), real(1.7), real(2), real(-3)}) {
                // pow switches on x = max(1, |tau|) phi.
                const real phi = x / std::fmax(real(1), std::fabs(tau));
                for (const auto& z : poses<T>(phi)) {
                    CAPTURE(x);
                    CAPTURE(tau);
                    CAPTURE(z);
                    const RefScrew s = screw_of(ref::of(z));
                    const ref::Dq want = ref::from_screw(tau * s.angle, tau * s.distance, s.l, s.m);
                    const auto got = dq::pow(z, static_cast<T>(tau));
                    const real e_v = relative<T>(ref::vec(ref::of(got.real)), ref::vec(want.r));
                    const real e_d = relative<T>(ref::vec(ref::of(got.dual)), ref::vec(want.d));
                    w_v = worst(w_v, e_v);
                    w_d = worst(w_d, e_d);
                    CHECK(e_v <= bar<T>(3.0L, 2.5L));
                    CHECK(e_d <= bar<T>(3.0L, 3.0L));
                }
            }
        }
    }
}

TEST_SUITE("normalize, single call") {
    TEST_CASE_TEMPLATE(
        "one normalize call removes a dual part along r of 64 to 1e4 times the rest to a fraction "
        "of "
        "an ulp (the second projection pass)",
        T, float, double) {
        // d = k r + 1/2 t r: |k| beyond 64 takes the second pass (dual_quaternion.hpp), which
        // leaves eps^2 |k| of the part along r instead of the first pass's eps |k|.
        real& w_rd = worst_error<T>("normalize r.d / max(1, |d|) (eps), |k| in [65, 1e4]");
        real& w_t = worst_error<T>("normalize translation error / |d_in| (eps), |k| in [65, 1e4]");
        const ref::Quat r = ref::axis_angle({real(0.48), real(-0.6), real(0.64)}, real(0.7));
        const ref::Vec t = {real(0.7), real(-1.3), real(0.4)};
        const ref::Dq base = ref::from_rt(r, t);
        for (const real k : {real(65), real(100), real(300), real(-300), real(639), real(641),
                             real(1e3), real(-1e3), real(1e4)}) {
            CAPTURE(k);
            const dq::DualQuaternion<T> z = ref::to<T>(ref::Dq{base.r, base.d + k * base.r});
            const auto n = dq::normalize(z);
            const ref::Dq nr = ref::of(n);
            const real eps = static_cast<real>(std::numeric_limits<T>::epsilon());
            const real rd = nr.r.w * nr.d.w + nr.r.x * nr.d.x + nr.r.y * nr.d.y + nr.r.z * nr.d.z;
            const real dn =
                std::sqrt(nr.d.w * nr.d.w + nr.d.x * nr.d.x + nr.d.y * nr.d.y + nr.d.z * nr.d.z);
            const real e_rd = std::fabs(rd) / std::fmax(real(1), dn) / eps;
            // The transform of the rounded input, by the definition (docs/math.md §2) in long
            // double: the part of d along r removed, both divided by |r|.
            const ref::Dq zi = ref::of(z);
            const real n2 = zi.r.w * zi.r.w + zi.r.x * zi.r.x + zi.r.y * zi.r.y + zi.r.z * zi.r.z;
            const real kk =
                (zi.r.w * zi.d.w + zi.r.x * zi.d.x + zi.r.y * zi.d.y + zi.r.z * zi.d.z) / n2;
            const real inv = real(1) / std::sqrt(n2);
            const ref::Dq want = {inv * zi.r, inv * (zi.d + (-kk) * zi.r)};
            const real din =
                std::sqrt(zi.d.w * zi.d.w + zi.d.x * zi.d.x + zi.d.y * zi.d.y + zi.d.z * zi.d.z);
            const real e_t = ref::norm(ref::translation(nr) - ref::translation(want)) / din / eps;
            w_rd = worst(w_rd, e_rd);
            w_t = worst(w_t, e_t);
            CHECK(e_rd <= bar<T>(0.2L, 0.4L));
            CHECK(e_t <= bar<T>(1.0L, 1.0L));
        }
    }
}

TEST_SUITE("fast math, bias") {
    TEST_CASE_TEMPLATE(
        "atan2_first_quadrant is unbiased: the mean signed error over each sector is below 0.02 "
        "ulp",
        T, float, double) {
        // A wrong low part of k pi/4 (or of a sector's offset) shifts every angle of the sector by
        // the same amount, up to half an ulp, which the 2-ulp bound of test_fast_math.cpp lets
        // through; the mean of 20000 signed errors (standard error about 0.002 ulp) does not.
        Rng rng(2026);
        const real eps = static_cast<real>(std::numeric_limits<T>::epsilon());
        // Sectors of the reduction: [0, pi/8], [pi/8, 3 pi/8], [3 pi/8, pi/2].
        const real bounds[4] = {0, pi / 8, 3 * pi / 8, pi / 2};
        for (int sector = 0; sector < 3; ++sector) {
            CAPTURE(sector);
            real sum = 0;
            const int n = 20000;
            for (int i = 0; i < n; ++i) {
                const real phi = bounds[sector] + (bounds[sector + 1] - bounds[sector]) *
                                                      static_cast<real>(rng.uniform01());
                const T s = static_cast<T>(std::sin(phi)), w = static_cast<T>(std::cos(phi));
                const real exact = std::atan2(static_cast<real>(s), static_cast<real>(w));
                const T got = dq::detail::atan2_first_quadrant(s, w);
                sum += (static_cast<real>(got) - exact) / exact / eps;
            }
            const real mean = sum / n;
            worst_error<T>("fast_math atan2 mean signed error (ulp), per sector") =
                worst(worst_error<T>("fast_math atan2 mean signed error (ulp), per sector"),
                      std::fabs(mean));
            CHECK(std::fabs(mean) <= real(0.02));
        }
    }
}

TEST_SUITE("shortest path at exactly pi") {
    TEST_CASE_TEMPLATE(
        "dlb, sclerp and their batch forms keep B's sign when r_A . r_B is exactly 0", T, float,
        double) {
        // A = identity, B = pi about +z with a translation: r_A . r_B = 0 exactly, both directions
        // are shortest, and the documented rule (interpolation.hpp) keeps B. Closed forms:
        // DLB's rotation is ((1 - t), 0, 0, t) / sqrt((1 - t)^2 + t^2), ScLERP's is
        // (cos(pi t / 2), 0, 0, sin(pi t / 2)); with -B both would turn about -z.
        const auto a = dq::DualQuaternion<T>::identity();
        const auto b = dq::from_rotation_translation(dq::Quaternion<T>{0, 0, 0, 1},
                                                     dq::Vector3<T>{T(1), T(-2), T(0.5)});
        const T ts[5] = {T(0.25), T(0.5), T(0.75), T(0.1), T(0.9)};
        dq::DualQuaternion<T> as[5], bs[5], out_dlb[5], out_sclerp[5];
        for (int i = 0; i < 5; ++i) {
            as[i] = a;
            bs[i] = b;
        }
        dq::batch::dlb(as, bs, ts, out_dlb, 5);
        dq::batch::sclerp(as, bs, ts, out_sclerp, 5);
        const real tol = 4 * static_cast<real>(std::numeric_limits<T>::epsilon());
        for (int i = 0; i < 5; ++i) {
            const real t = static_cast<real>(ts[i]);
            CAPTURE(t);
            const real n = std::sqrt((1 - t) * (1 - t) + t * t);
            const ref::Quat want_dlb = {(1 - t) / n, 0, 0, t / n};
            const ref::Quat want_sclerp = {std::cos(pi * t / 2), 0, 0, std::sin(pi * t / 2)};
            for (const auto& got : {dq::dlb(a, b, ts[i]), out_dlb[i]}) {
                const ref::Quat r = ref::of(got.real);
                CHECK(std::fabs(r.w - want_dlb.w) <= tol);
                CHECK(std::fabs(r.x) <= tol);
                CHECK(std::fabs(r.y) <= tol);
                CHECK(std::fabs(r.z - want_dlb.z) <= tol);
            }
            for (const auto& got : {dq::sclerp(a, b, ts[i]), out_sclerp[i]}) {
                const ref::Quat r = ref::of(got.real);
                CHECK(std::fabs(r.w - want_sclerp.w) <= tol);
                CHECK(std::fabs(r.x) <= tol);
                CHECK(std::fabs(r.y) <= tol);
                CHECK(std::fabs(r.z - want_sclerp.z) <= tol);
            }
        }
    }
}

TEST_SUITE("extrapolation drift, moderate t") {
    TEST_CASE_TEMPLATE(
        "extrapolating to t between 2 and 20 keeps the input's unit defect and r . d at rounding",
        T, float, double) {
        // Beyond |t| = 2 the interpolators remove the component of Q1 along r_A and the result's
        // dual part along r (interpolation.hpp); test_extremes.cpp checks t = 1e4 and 1e6, these
        // points the range just above the switch, where the drift without the removal is about
        // |t| ulps. Equal rotations (the float r, |r|^2 - 1 = -6e-8) and translations 1
        // apart.
        real& w_n =
            worst_error<T>("slerp/sclerp ||q|^2 - 1| (eps), t in [2.5, 19], equal rotations");
        real& w_rd = worst_error<T>("sclerp |r.d| / max(1, |d|) (eps), t in [2.5, 19]");
        const real eps = static_cast<real>(std::numeric_limits<T>::epsilon());
        const auto r = dq::from_axis_angle(dq::Vector3<T>{T(0.48), T(-0.6), T(0.64)}, T(0.12));
        const auto a = dq::from_rotation_translation(r, dq::Vector3<T>{T(1), T(2), T(-1)});
        const auto b = dq::from_rotation_translation(r, dq::Vector3<T>{T(1.5), T(2.5), T(-0.3)});
        const auto n2m1 = [](const ref::Quat& q) {
            return std::fabs(q.w * q.w + q.x * q.x + q.y * q.y + q.z * q.z - 1);
        };
        const real input_defect = n2m1(ref::of(r)) / eps;
        for (const T t : {T(2.5), T(5), T(10), T(19), T(-5), T(-19)}) {
            CAPTURE(t);
            const real e_slerp = n2m1(ref::of(dq::slerp(r, r, t))) / eps;
            const ref::Dq z = ref::of(dq::sclerp(a, b, t));
            const real e_sclerp = n2m1(z.r) / eps;
            const real rd = z.r.w * z.d.w + z.r.x * z.d.x + z.r.y * z.d.y + z.r.z * z.d.z;
            const real dn =
                std::sqrt(z.d.w * z.d.w + z.d.x * z.d.x + z.d.y * z.d.y + z.d.z * z.d.z);
            const real e_rd = std::fabs(rd) / std::fmax(real(1), dn) / eps;
            w_n = worst(w_n, worst(e_slerp, e_sclerp));
            w_rd = worst(w_rd, e_rd);
            CHECK(e_slerp <= input_defect + bar<T>(0.1L, 0.25L));
            CHECK(e_sclerp <= input_defect + bar<T>(0.1L, 0.25L));
            CHECK(e_rd <= bar<T>(0.05L, 0.0625L));
        }
    }
}

TEST_SUITE("extrapolation drift, far poses") {
    TEST_CASE_TEMPLATE(
        "extrapolating poses up to 1e6 from the origin to t = 3.7e4 leaves r . d at "
        "rounding in every interpolator",
        T, float, double) {
        // Issue 12 item 6, found by fuzz_properties: the part of the dual part along r grows
        // like t^2 w_d (w_d the rounding of the inputs' r . d); one removal pass left eps times
        // it, 150 eps of the translation in float (kenlerp, beta = 2) and 52 eps (sclerp) on
        // these pairs. Equal rotations (s = 0, the series path), relative angles 1e-3 and 1,
        // translations 1 and 10^k apart; r . d relative to max(1, |t_A|, |t_B|, |t|) as is_unit()
        // weighs it, and |r|^2 - 1 against the inputs' own defect.
        real& w_rd = worst_error<T>("r . d / max(1, |t_A|, |t_B|, |t|) (eps), t up to 3.7e4");
        real& w_n = worst_error<T>("||r|^2 - 1| beyond the inputs' (eps), t up to 3.7e4");
        const real eps = static_cast<real>(std::numeric_limits<T>::epsilon());
        const auto qdot = [](const ref::Quat& p, const ref::Quat& q) {
            return p.w * q.w + p.x * q.x + p.y * q.y + p.z * q.z;
        };
        Rng rng{0xd41f7};
        for (int it = 0; it < 600; ++it) {
            CAPTURE(it);
            const double h = std::pow(10.0, rng.uniform(0.0, 6.0));
            const ref::Quat ra = random_unit_quat(rng);
            const double angle = it % 3 == 0 ? 0.0 : it % 3 == 1 ? 1e-3 : 1.0;
            const ref::Quat rel = ref::axis_angle(random_direction(rng), static_cast<real>(angle));
            const ref::Vec ta = random_vector(rng, h);
            const ref::Vec tb = ta + random_vector(rng, it % 2 == 0 ? 1.0 : h);
            const dq::DualQuaternion<T> a = ref::to<T>(ref::from_rt(ra, ta));
            const dq::DualQuaternion<T> b = ref::to<T>(ref::from_rt(ra * rel, tb));
            if (!dq::is_unit(a) || !dq::is_unit(b)) continue;  // float rounding of far poses
            const T t = T(1 + it % 1000) * T(37) * (it % 4 == 3 ? T(-1) : T(1));
            const real in_defect = std::fmax(std::fabs(qdot(ref::of(a.real), ref::of(a.real)) - 1),
                                             std::fabs(qdot(ref::of(b.real), ref::of(b.real)) - 1));
            const real scale = std::fmax(real(1), std::fmax(ref::norm(ta), ref::norm(tb)));
            const dq::DualQuaternion<T> outs[] = {
                dq::sclerp(a, b, t), dq::seplerp(a, b, t), dq::kenlerp(a, b, t, T(0.5)),
                dq::kenlerp(a, b, t, T(2)), dq::kenlerp(a, b, t, T(30))};
            for (const dq::DualQuaternion<T>& z : outs) {
                const ref::Dq zr = ref::of(z);
                const real e_rd = std::fabs(qdot(zr.r, zr.d)) /
                                  std::fmax(scale, ref::norm(ref::translation(zr))) / eps;
                const real e_n =
                    std::fmax(real(0), std::fabs(qdot(zr.r, zr.r) - 1) - in_defect) / eps;
                w_rd = worst(w_rd, e_rd);
                w_n = worst(w_n, e_n);
                CHECK(e_rd <= 1);
                CHECK(e_n <= 4);
                CHECK(dq::is_unit(z));
            }
        }
    }
}

TEST_SUITE("kenlerp far from beta in [0, 1]") {
    TEST_CASE_TEMPLATE(
        "kenlerp's translation stays within a few eps of the 80-digit reference for "
        "|beta| from 3 to 1e6",
        T, float, double) {
        // The result is t_SEP + beta (t_ScLERP - t_SEP): formed as a difference, beta multiplies
        // its rounding (issue 12 item 9: ~1.7e3 eps at beta = 1e3; 605 eps on these cases). The
        // error is measured against the first-order conditioning of the exact function at the
        // rounded inputs: the chord's terms |1 - t| |t_A| + |t| |t_B|, and the bulge's change
        // under a change of eps in the inputs, beta |t (t - 1)| (2 + |2t - 1|) (|t_A| + |t_B|)
        // (the bulge is linear in t_B - t_A, whose rounding is eps (|t_A| + |t_B|); it and its
        // derivatives along the angle vanish at t = 0 and t = 1; docs/math.md 5.4), or the
        // result's size if larger. Cases: tests/reference/cases.txt, categories large_beta_*
        // (random pairs, relative angles 1e-12 ... 1e-1 and at the series thresholds, near pi and
        // 2 pi, pure relative translations; t from -0.5 to 3).
        namespace rc = dualquat_test::reference;
        REQUIRE_MESSAGE(rc::data().error.empty(), rc::data().error);
        real& w =
            worst_error<T>("kenlerp translation (eps of its conditioning), |beta| in [3, 1e6]");
        const real eps = static_cast<real>(std::numeric_limits<T>::epsilon());
        const char* prec = is_float_v<T> ? "f32" : "f64";
        std::size_t n = 0;
        for (const rc::Case& c : rc::data().cases) {
            if (c.op != "kenlerp" || c.prec != prec || c.cat.rfind("large_beta_", 0) != 0) {
                continue;
            }
            CAPTURE(c.lineno);
            CAPTURE(c.cat);
            const dq::DualQuaternion<T> a = rc::dual_quaternion_at<T>(c, 0);
            const dq::DualQuaternion<T> b = rc::dual_quaternion_at<T>(c, 8);
            const T t = rc::parse_exact<T>(c.in.at(16));
            const T beta = rc::parse_exact<T>(c.in.at(17));
            const ref::Dq want = {{c.out[0], c.out[1], c.out[2], c.out[3]},
                                  {c.out[4], c.out[5], c.out[6], c.out[7]}};
            const ref::Vec tw = ref::translation(want);
            const ref::Vec got = ref::translation(ref::of(dq::kenlerp(a, b, t, beta)));
            const real lt = static_cast<real>(t);
            const real ta = ref::norm(ref::translation(ref::of(a)));
            const real tb = ref::norm(ref::translation(ref::of(b)));
            const real chord = std::fabs(1 - lt) * ta + std::fabs(lt) * tb;
            const real bulge = std::fabs(static_cast<real>(beta)) * std::fabs(lt * (lt - 1)) *
                               (2 + std::fabs(2 * lt - 1)) * (ta + tb);
            const real scale = std::fmax(real(1), std::fmax(chord + bulge, ref::norm(tw)));
            const real e = ref::norm(got - tw) / scale / eps;
            w = worst(w, e);
            CHECK(e <= bar<T>(5, 8));
            ++n;
        }
        CHECK(n >= 100);
    }
}
