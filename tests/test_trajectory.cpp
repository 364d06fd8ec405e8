// Tests of <dualquat/trajectory.hpp>: twists, the derivatives of the interpolators, keyframe
// tracks and the cumulative B-spline. Reference values: tests/reference/trajectory_cases.txt
// (80-digit mpmath, tests/reference/generate_trajectory.py: matrix expm/logm and central
// differences), closed forms (screw parameters), and identities between routes.

#include <array>
#include <cmath>
#include <cstddef>
#include <fstream>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

#include <doctest/doctest.h>

#include <dualquat/trajectory.hpp>

#include "support/reference_cases.hpp"
#include "support/test_support.hpp"

namespace {

using namespace dualquat_test;
template <class T>
using DQ = dq::DualQuaternion<T>;

// ---- the reference file (format: tests/reference/generate_trajectory.py)

struct TrajCase {
    std::size_t lineno = 0;
    std::string op, prec, cat;
    std::vector<std::string> in;
    std::vector<real> out;
};

const std::vector<TrajCase>& traj_cases() {
    static const std::vector<TrajCase> cases = [] {
        std::vector<TrajCase> r;
        const std::string path = std::string(DUALQUAT_REFERENCE_DIR) + "/trajectory_cases.txt";
        std::ifstream f(path);
        std::string line;
        std::size_t n = 0;
        while (std::getline(f, line)) {
            ++n;
            if (line.empty() || line[0] == '#') continue;
            std::istringstream ss(line);
            TrajCase c;
            c.lineno = n;
            ss >> c.op >> c.prec >> c.cat;
            std::string tok;
            bool expected = false;
            while (ss >> tok) {
                if (tok == ":") {
                    expected = true;
                } else if (expected) {
                    c.out.push_back(reference::parse_real(tok));
                } else {
                    c.in.push_back(tok);
                }
            }
            r.push_back(std::move(c));
        }
        return r;
    }();
    return cases;
}

template <class T>
const char* prec_name() {
    return is_float_v<T> ? "f32" : "f64";
}

template <class T>
DQ<T> dq_at(const std::vector<std::string>& in, std::size_t i) {
    using reference::parse_exact;
    return {{parse_exact<T>(in[i]), parse_exact<T>(in[i + 1]), parse_exact<T>(in[i + 2]),
             parse_exact<T>(in[i + 3])},
            {parse_exact<T>(in[i + 4]), parse_exact<T>(in[i + 5]), parse_exact<T>(in[i + 6]),
             parse_exact<T>(in[i + 7])}};
}

using Eight = std::array<real, 8>;

template <class T>
Eight eight(const DQ<T>& z) {
    return {real(z.real.w), real(z.real.x), real(z.real.y), real(z.real.z),
            real(z.dual.w), real(z.dual.x), real(z.dual.y), real(z.dual.z)};
}
Eight eight(const std::vector<real>& v, std::size_t i) {
    return {v[i], v[i + 1], v[i + 2], v[i + 3], v[i + 4], v[i + 5], v[i + 6], v[i + 7]};
}
real max_abs(const Eight& a) {
    real m = 0;
    for (real x : a) m = worst(m, std::fabs(x));
    return m;
}
/// max |a - s b| / scale (NaN propagates).
real diff(const Eight& a, const Eight& b, real s, real scale) {
    real m = 0;
    for (std::size_t i = 0; i < 8; ++i) m = worst(m, std::fabs(a[i] - s * b[i]));
    return m / scale;
}
/// The global sign that aligns a reference pose with the library's.
real sign_of(const Eight& lib, const Eight& ref) {
    return lib[0] * ref[0] + lib[1] * ref[1] + lib[2] * ref[2] + lib[3] * ref[3] < 0 ? -1 : 1;
}

template <class T>
real vec_diff(const dq::Vector3<T>& a, const dq::Vector3<T>& b) {
    return worst(worst(std::fabs(real(a.x) - real(b.x)), std::fabs(real(a.y) - real(b.y))),
                 std::fabs(real(a.z) - real(b.z)));
}
template <class T>
real vec_norm(const dq::Vector3<T>& a) {
    return std::sqrt(real(a.x) * real(a.x) + real(a.y) * real(a.y) + real(a.z) * real(a.z));
}

// Against the reference, relative to max(1, |t|) (derivatives also to their size): the
// issue's bounds for trajectories (values 1e-14 in double, 2.4e-6 = 20 eps in float;
// derivatives 1e-12 in double). Measured: below 3 eps in both (DUALQUAT_REPORT=1).
template <class T>
constexpr T trajectory_value_tol() {
    return is_float_v<T> ? T(2.4e-6) : T(1e-14);
}
template <class T>
constexpr T trajectory_derivative_tol() {
    return is_float_v<T> ? T(2.4e-6) : T(1e-12);
}

std::vector<std::pair<dq::Interpolator, dq::TrackEnds>> every_interpolator_and_end() {
    std::vector<std::pair<dq::Interpolator, dq::TrackEnds>> all;
    for (dq::Interpolator kind : {dq::Interpolator::seplerp, dq::Interpolator::dlb,
                                  dq::Interpolator::sclerp, dq::Interpolator::kenlerp}) {
        for (dq::TrackEnds ends :
             {dq::TrackEnds::clamp, dq::TrackEnds::loop, dq::TrackEnds::extrapolate}) {
            all.emplace_back(kind, ends);
        }
    }
    return all;
}

/// A track's batch sample runs the scalar functions' formulas in SIMD lanes (batch.hpp): the same
/// bits with IEEE arithmetic as written; where the compiler contracts multiply-adds (-mfma) or
/// reassociates (-ffast-math) the two round differently, so there within 16 eps.
template <class T>
constexpr T batch_tol() {
#if defined(__FAST_MATH__) || defined(__FMA__)
    return T(16) * std::numeric_limits<T>::epsilon();
#else
    return T(0);
#endif
}

}  // namespace

TEST_SUITE("trajectory") {
    TEST_CASE_TEMPLATE("interpolator derivatives match the 80-digit finite differences", T, float,
                       double) {
        const auto& cases = traj_cases();
        REQUIRE_MESSAGE(!cases.empty(),
                        "tests/reference/trajectory_cases.txt is missing (regenerate: python3 "
                        "tests/reference/generate_trajectory.py)");
        std::size_t n = 0;
        real& worst_value = worst_error<T>("trajectory: interpolator value vs reference");
        real& worst_deriv = worst_error<T>("trajectory: interpolator derivative vs reference");
        for (const TrajCase& c : cases) {
            if (c.prec != prec_name<T>() || c.op.find("_velocity") == std::string::npos) continue;
            CAPTURE(c.lineno);
            CAPTURE(c.op);
            CAPTURE(c.cat);
            REQUIRE(c.in.size() == 18);
            REQUIRE(c.out.size() == 16);
            const DQ<T> a = dq_at<T>(c.in, 0);
            const DQ<T> b = dq_at<T>(c.in, 8);
            const T t = reference::parse_exact<T>(c.in[16]);
            const T beta = reference::parse_exact<T>(c.in[17]);
            dq::PoseVelocity<T> m{};
            if (c.op == "sclerp_velocity") {
                m = dq::sclerp_velocity(a, b, t);
            } else if (c.op == "seplerp_velocity") {
                m = dq::seplerp_velocity(a, b, t);
            } else if (c.op == "dlb_velocity") {
                m = dq::dlb_velocity(a, b, t);
            } else {
                REQUIRE(c.op == "kenlerp_velocity");
                m = dq::kenlerp_velocity(a, b, t, beta);
            }
            const Eight zv = eight(c.out, 0);
            const Eight zd = eight(c.out, 8);
            const real s = sign_of(eight(m.pose), zv);
            const real scale = std::max({real(1), translation_norm(a), translation_norm(b)});
            const real ev = diff(eight(m.pose), zv, s, scale);
            const real ed = diff(eight(m.derivative), zd, s, std::max(scale, max_abs(zd)));
            worst_value = worst(worst_value, ev);
            worst_deriv = worst(worst_deriv, ed);
            CHECK(ev <= trajectory_value_tol<T>());
            CHECK(ed <= trajectory_derivative_tol<T>());
            ++n;
        }
        CHECK(n > 100);
    }

    TEST_CASE_TEMPLATE(
        "sclerp's body twist is constant and equals its screw (theta l, d l + theta m)", T, float,
        double) {
        Rng rng{14};
        const std::array<double, 6> angles = {0, 1e-12, 1e-6, 1e-3, 1.0, 3.141592653589793 - 1e-2};
        for (int i = 0; i < 120; ++i) {
            CAPTURE(i);
            const DQ<T> a = random_pose<T>(rng);
            const DQ<T> b = pose_with_relative_angle<T>(rng, a, angles[std::size_t(i) % 6]);
            // The screw of X = A* B' by the screw-parameter route (docs/math.md §3).
            const DQ<T> bs = dq::dot(a.real, b.real) < T(0) ? -b : b;
            const dq::ScrewParameters<T> sp = dq::to_screw(dq::normalize(dq::conjugate(a) * bs));
            const dq::Vector3<T> w_ref = sp.angle * sp.direction;
            const dq::Vector3<T> v_ref = sp.distance * sp.direction + sp.angle * sp.moment;
            const real scale = std::max({real(1), translation_norm(a), translation_norm(b)});
            const dq::Twist<T> first = dq::body_twist(dq::sclerp_velocity(a, b, T(0)));
            CHECK(vec_diff(first.angular, w_ref) <= single_op_tol<T>());
            // The moment's absolute error is conditioned by 1 / theta (docs/math.md §3).
            if (sp.angle > T(1e-3)) {
                CHECK(vec_diff(first.linear, v_ref) / scale <= single_op_tol<T>() / sp.angle);
            }
            for (T t : {T(-0.5), T(0.25), T(0.5), T(1), T(2)}) {
                CAPTURE(t);
                const dq::Twist<T> tw = dq::body_twist(dq::sclerp_velocity(a, b, t));
                CHECK(vec_diff(tw.angular, first.angular) <= chained_tol<T>());
                CHECK(vec_diff(tw.linear, first.linear) / scale <= chained_tol<T>());
            }
        }
    }

    TEST_CASE_TEMPLATE("SEP's world twist is the constant chord velocity and the slerp rate", T,
                       float, double) {
        Rng rng{15};
        for (int i = 0; i < 100; ++i) {
            CAPTURE(i);
            const DQ<T> a = random_pose<T>(rng);
            const double angle = 0.01 + 3.0 * rng.uniform01();
            const DQ<T> b = pose_with_relative_angle<T>(rng, a, angle);
            const dq::Vector3<T> chord = dq::translation(b) - dq::translation(a);
            const real scale = std::max({real(1), translation_norm(a), translation_norm(b)});
            for (T t : {T(-0.5), T(0), T(0.3), T(1), T(1.5)}) {
                CAPTURE(t);
                const dq::Twist<T> w = dq::world_twist(dq::seplerp_velocity(a, b, t));
                CHECK(vec_diff(w.linear, chord) / scale <= chained_tol<T>());
                CHECK(std::fabs(vec_norm(w.angular) - real(angle)) <= chained_tol<T>());
            }
        }
    }

    TEST_CASE_TEMPLATE("world and body twists convert both ways and rebuild the derivative", T,
                       float, double) {
        Rng rng{16};
        for (int i = 0; i < 100; ++i) {
            CAPTURE(i);
            const DQ<T> a = random_pose<T>(rng);
            const DQ<T> b = random_pose<T>(rng);
            const dq::PoseVelocity<T> m = dq::kenlerp_velocity(a, b, T(0.3), T(0.5));
            const dq::Twist<T> body = dq::body_twist(m);
            const dq::Twist<T> world = dq::world_twist(m);
            const real scale = std::max({real(1), translation_norm(a), translation_norm(b)});
            const dq::Twist<T> back = dq::to_body(m.pose, world);
            CHECK(vec_diff(back.angular, body.angular) <= chained_tol<T>());
            CHECK(vec_diff(back.linear, body.linear) / scale <= chained_tol<T>());
            const dq::Twist<T> fwd = dq::to_world(m.pose, body);
            CHECK(vec_diff(fwd.linear, world.linear) / scale <= chained_tol<T>());
            const DQ<T> d = dq::derivative_from_body_twist(m.pose, body);
            CHECK(diff(eight(d), eight(m.derivative), 1, scale) <= chained_tol<T>());
            // A rotation keeps lengths: the speeds agree in both frames.
            CHECK(std::fabs(vec_norm(world.angular) - vec_norm(body.angular)) <= chained_tol<T>());
            CHECK(std::fabs(vec_norm(world.linear) - vec_norm(body.linear)) / scale <=
                  chained_tol<T>());
        }
    }
}

namespace {

template <class T>
std::vector<DQ<T>> random_keys(Rng& rng, std::size_t n) {
    std::vector<DQ<T>> keys;
    keys.push_back(random_pose<T>(rng));
    for (std::size_t i = 1; i < n; ++i) {
        keys.push_back(pose_with_relative_angle<T>(rng, keys.back(), 0.05 + 2.5 * rng.uniform01()));
    }
    return keys;
}

/// Strictly increasing times with spacings from 0.01 to 3 (non-uniform).
template <class T>
std::vector<T> random_times(Rng& rng, std::size_t n) {
    std::vector<T> t{T(-1)};
    for (std::size_t i = 1; i < n; ++i) t.push_back(t.back() + T(0.01 + 3 * rng.uniform01()));
    return t;
}

template <class T>
dq::Track<T> make_track(std::vector<T> times, std::vector<DQ<T>> poses,
                        dq::TrackOptions<T> options = {}) {
    auto e = dq::Track<T>::try_make(std::move(times), std::move(poses), options);
    REQUIRE_MESSAGE(e.has_value(), e.error());
    return std::move(e).value();
}

template <class T>
DQ<T> interpolate(dq::Interpolator kind, const DQ<T>& a, const DQ<T>& b, T u, T beta) {
    switch (kind) {
        case dq::Interpolator::seplerp:
            return dq::seplerp(a, b, u);
        case dq::Interpolator::dlb:
            return dq::dlb(a, b, u);
        case dq::Interpolator::sclerp:
            return dq::sclerp(a, b, u);
        case dq::Interpolator::kenlerp:
            return dq::kenlerp(a, b, u, beta);
    }
    return a;
}
template <class T>
dq::PoseVelocity<T> interpolate_velocity(dq::Interpolator kind, const DQ<T>& a, const DQ<T>& b, T u,
                                         T beta) {
    switch (kind) {
        case dq::Interpolator::seplerp:
            return dq::seplerp_velocity(a, b, u);
        case dq::Interpolator::dlb:
            return dq::dlb_velocity(a, b, u);
        case dq::Interpolator::sclerp:
            return dq::sclerp_velocity(a, b, u);
        case dq::Interpolator::kenlerp:
            return dq::kenlerp_velocity(a, b, u, beta);
    }
    return {a, a};
}

constexpr std::array<dq::Interpolator, 4> kInterpolators = {
    dq::Interpolator::seplerp, dq::Interpolator::dlb, dq::Interpolator::sclerp,
    dq::Interpolator::kenlerp};

}  // namespace

TEST_SUITE("trajectory") {
    TEST_CASE_TEMPLATE("a two-key ScLERP track equals sclerp", T, float, double) {
        Rng rng{21};
        dq::TrackOptions<T> o;
        o.interpolator = dq::Interpolator::sclerp;
        o.ends = dq::TrackEnds::extrapolate;
        for (int i = 0; i < 100; ++i) {
            CAPTURE(i);
            const DQ<T> a = random_pose<T>(rng);
            const DQ<T> b = pose_with_relative_angle<T>(rng, a, 3.0 * rng.uniform01());
            const dq::Track<T> unit_times = make_track<T>({T(0), T(1)}, {a, b}, o);
            const dq::Track<T> other_times = make_track<T>({T(2), T(6)}, {a, b}, o);
            for (T t : {T(-0.5), T(0), T(0.25), T(0.5), T(1), T(1.5)}) {
                CAPTURE(t);
                CHECK(dq::sample(unit_times, t) == approx_pose(dq::sclerp(a, b, t), T(0)));
                CHECK(dq::sample(other_times, T(2) + T(4) * t) ==
                      approx_pose(dq::sclerp(a, b, t), chained_tol<T>()));
            }
        }
    }

    TEST_CASE_TEMPLATE("a track samples its interpolator on each key interval, any spacing", T,
                       float, double) {
        Rng rng{22};
        const std::vector<DQ<T>> keys = random_keys<T>(rng, 12);
        const std::vector<T> times = random_times<T>(rng, 12);
        for (dq::Interpolator kind : kInterpolators) {
            CAPTURE(int(kind));
            dq::TrackOptions<T> o;
            o.interpolator = kind;
            o.beta = T(0.5);
            const dq::Track<T> track = make_track<T>(times, keys, o);
            for (std::size_t i = 0; i + 1 < keys.size(); ++i) {
                CAPTURE(i);
                for (T u : {T(0), T(0.2), T(0.5), T(0.9)}) {
                    const T dt = times[i + 1] - times[i];
                    const T t = times[i] + u * dt;
                    const T uu = (t - times[i]) * (T(1) / dt);  // u as documented
                    const DQ<T>& a = track.poses()[i];
                    const DQ<T>& b = track.poses()[i + 1];
                    const real scale = std::max(translation_norm(a), translation_norm(b));
                    CHECK(dq::sample(track, t) ==
                          approx_pose(interpolate(kind, a, b, uu, o.beta), T(0)));
                    const dq::PoseVelocity<T> m = dq::sample_velocity(track, t);
                    const dq::PoseVelocity<T> e = interpolate_velocity(kind, a, b, uu, o.beta);
                    CHECK(m.pose == approx_dq(e.pose, T(0)));
                    const Eight expected = eight((T(1) / dt) * e.derivative);
                    CHECK(diff(eight(m.derivative), expected, 1,
                               std::max({real(1), scale, max_abs(expected)})) <=
                          single_op_tol<T>());
                }
            }
            // Through every key (the keys as given, up to sign).
            for (std::size_t i = 0; i < keys.size(); ++i) {
                CAPTURE(i);
                CHECK(dq::sample(track, times[i]) ==
                      approx_pose(keys[i], single_op_tol<T>(), translation_norm(keys[i])));
            }
        }
    }

    TEST_CASE_TEMPLATE("a track clamps, loops or extrapolates at its ends", T, float, double) {
        Rng rng{23};
        std::vector<DQ<T>> keys = random_keys<T>(rng, 5);
        keys.back() = keys.front();  // a seamless loop
        const std::vector<T> times = {T(1), T(1.5), T(3), T(3.25), T(5)};
        dq::TrackOptions<T> o;
        o.interpolator = dq::Interpolator::sclerp;
        SUBCASE("clamp holds the end keys with zero velocity") {
            o.ends = dq::TrackEnds::clamp;
            const dq::Track<T> tr = make_track<T>(times, keys, o);
            CHECK(dq::sample(tr, T(1)) == approx_pose(keys.front(), T(0)));
            CHECK(dq::sample(tr, T(5)) ==
                  approx_pose(keys.back(), single_op_tol<T>(), translation_norm(keys.back())));
            for (T t : {T(-1e6), T(0), T(0.999)}) {
                CHECK(dq::sample(tr, t) == approx_pose(keys.front(), T(0)));
                CHECK(dq::sample_velocity(tr, t).derivative == approx_dq(DQ<T>{}, T(0)));
            }
            for (T t : {T(5.001), T(7), T(1e6)}) {
                CHECK(dq::sample(tr, t) == approx_pose(keys.back(), T(0)));
                CHECK(dq::sample_velocity(tr, t).derivative == approx_dq(DQ<T>{}, T(0)));
            }
        }
        SUBCASE("loop repeats with the period t_last - t_first") {
            o.ends = dq::TrackEnds::loop;
            const dq::Track<T> tr = make_track<T>(times, keys, o);
            for (T t : {T(1.2), T(2), T(3.1), T(4.9)}) {
                CAPTURE(t);
                for (T k : {T(-3), T(-1), T(1), T(2), T(10)}) {
                    CAPTURE(k);
                    const real scale = translation_norm(keys[0]) + 10;
                    CHECK(dq::sample(tr, t + T(4) * k) ==
                          approx_pose(dq::sample(tr, t), T(4e3) * std::numeric_limits<T>::epsilon(),
                                      scale));
                }
            }
        }
        SUBCASE("extrapolate continues the end segments") {
            o.ends = dq::TrackEnds::extrapolate;
            const dq::Track<T> tr = make_track<T>(times, keys, o);
            const DQ<T>& a = tr.poses()[0];
            const DQ<T>& b = tr.poses()[1];
            CHECK(dq::sample(tr, T(0)) ==
                  approx_pose(dq::sclerp(a, b, T(-2)), chained_tol<T>(), translation_norm(b) + 10));
            const DQ<T>& c = tr.poses()[3];
            const DQ<T>& d = tr.poses()[4];
            CHECK(dq::sample(tr, T(5.875)) == approx_pose(dq::sclerp(c, d, T(1.5)),
                                                          chained_tol<T>(),
                                                          translation_norm(d) + 10));
        }
        SUBCASE("a one-key track is that key") {
            for (dq::TrackEnds ends :
                 {dq::TrackEnds::clamp, dq::TrackEnds::loop, dq::TrackEnds::extrapolate}) {
                o.ends = ends;
                const dq::Track<T> tr = make_track<T>({T(2)}, {keys[1]}, o);
                CHECK(dq::sample(tr, T(-3)) == approx_pose(keys[1], T(0)));
                CHECK(dq::sample(tr, T(9)) == approx_pose(keys[1], T(0)));
            }
        }
        SUBCASE("a NaN time gives NaN, never undefined behaviour") {
            for (dq::TrackEnds ends :
                 {dq::TrackEnds::clamp, dq::TrackEnds::loop, dq::TrackEnds::extrapolate}) {
                o.ends = ends;
                const dq::Track<T> tr = make_track<T>(times, keys, o);
                CHECK(std::isnan(dq::sample(tr, std::numeric_limits<T>::quiet_NaN()).real.w));
            }
        }
    }

    TEST_CASE_TEMPLATE("batch sampling equals scalar sampling, sorted or not, every interpolator",
                       T, float, double) {
        Rng rng{24};
        const std::size_t n = 200;
        const std::vector<DQ<T>> keys = random_keys<T>(rng, n);
        const std::vector<T> times = random_times<T>(rng, n);
        for (const auto& kind_and_ends : every_interpolator_and_end()) {
            const dq::Interpolator kind = kind_and_ends.first;  // no structured binding: clang 14
            const dq::TrackEnds ends = kind_and_ends.second;    // captures none in CAPTURE's lambda
            CAPTURE(int(kind));
            CAPTURE(int(ends));
            dq::TrackOptions<T> o;
            o.interpolator = kind;
            o.ends = ends;
            o.beta = T(0.5);  // KenLERP halfway between SEP and ScLERP
            const dq::Track<T> tr = make_track<T>(times, keys, o);
            std::vector<T> q;
            q.reserve(3100);
            // sorted, dense and sparse, with repeats, beyond both ends; then shuffled
            for (int k = 0; k < 3000; ++k) q.push_back(times.front() - 2 + T(k) * T(0.13));
            q.push_back(q.back());
            for (int k = 0; k < 50; ++k) q.push_back(times.front() + T(k) * T(11));
            std::vector<T> shuffled = q;
            for (std::size_t k = shuffled.size(); k > 1; --k) {
                std::swap(shuffled[k - 1], shuffled[std::size_t(rng.uniform01() * double(k))]);
            }
            for (const std::vector<T>* qs : {&q, &shuffled}) {
                std::vector<DQ<T>> out(qs->size());
                std::vector<dq::PoseVelocity<T>> outv(qs->size());
                dq::sample(tr, qs->data(), out.data(), qs->size());
                dq::sample_velocity(tr, qs->data(), outv.data(), qs->size());
                for (std::size_t k = 0; k < qs->size(); ++k) {
                    CAPTURE(k);
                    const T t = (*qs)[k];
                    // Extrapolated u grows with the distance beyond the end key, and so do the
                    // last bits where the two round differently (batch_tol).
                    const T beyond =
                        ends != dq::TrackEnds::extrapolate
                            ? T(0)
                            : std::max({T(0), (times[0] - t) / (times[1] - times[0]),
                                        (t - times[n - 1]) / (times[n - 1] - times[n - 2])});
                    const T tol = batch_tol<T>() * (T(1) + beyond);
                    CHECK(out[k] == approx_dq(dq::sample(tr, t), tol));
                    // DLB's velocity takes its pose from the scalar function
                    CHECK(outv[k].pose == approx_dq(out[k], tol));
                    CHECK(outv[k].derivative ==
                          approx_dq(dq::sample_velocity(tr, t).derivative, tol));
                }
            }
        }
    }

    TEST_CASE_TEMPLATE("Track::try_make says which element is wrong and what", T, float, double) {
        Rng rng{25};
        std::vector<DQ<T>> keys = random_keys<T>(rng, 4);
        std::vector<T> times = {T(0), T(1), T(2), T(3)};
        const T nan = std::numeric_limits<T>::quiet_NaN();
        const T inf = std::numeric_limits<T>::infinity();
        auto fails_with = [](const dq::Expected<dq::Track<T>>& e, const std::string& part) {
            CAPTURE(e.error());
            CHECK(!e.has_value());
            CHECK(e.error().find(part) != std::string::npos);
        };
        SUBCASE("valid, and slightly non-unit poses within the tolerance") {
            keys[1] = (T(1) + T(0.25) * dq::Tolerance<T>::unit()) * keys[1];
            const auto e = dq::Track<T>::try_make(times, keys);
            CHECK(e.has_value());
            CHECK(e.error().empty());
        }
        SUBCASE("empty") { fails_with(dq::Track<T>::try_make({}, {}), "no keys"); }
        SUBCASE("size mismatch") {
            times.pop_back();
            fails_with(dq::Track<T>::try_make(times, keys), "3 times but 4 poses");
        }
        SUBCASE("unsorted") {
            times[2] = T(0.5);
            fails_with(dq::Track<T>::try_make(times, keys), "times[2] = 0.5 is before times[1]");
        }
        SUBCASE("repeated") {
            times[3] = times[2];
            fails_with(dq::Track<T>::try_make(times, keys), "times[3] = 2 repeats times[2]");
        }
        SUBCASE("NaN and infinite times") {
            times[1] = nan;
            fails_with(dq::Track<T>::try_make(times, keys), "times[1] is nan");
            times[1] = T(1);
            times[3] = inf;
            fails_with(dq::Track<T>::try_make(times, keys), "times[3] is inf");
        }
        SUBCASE("NaN pose") {
            keys[2].dual.y = nan;
            fails_with(dq::Track<T>::try_make(times, keys), "poses[2] has a NaN");
        }
        SUBCASE("non-unit poses") {
            keys[3] = T(1.01) * keys[3];
            fails_with(dq::Track<T>::try_make(times, keys), "poses[3] is not a unit");
            keys[3] = dq::normalize(keys[3]);
            keys[0].dual = keys[0].dual + T(0.1) * keys[0].real;  // r.d != 0
            fails_with(dq::Track<T>::try_make(times, keys), "poses[0] is not a unit");
        }
        SUBCASE("NaN beta") {
            dq::TrackOptions<T> o;
            o.beta = nan;
            fails_with(dq::Track<T>::try_make(times, keys, o), "beta is nan");
        }
    }
}

namespace {

template <class T>
dq::CubicBSpline<T> make_spline(T t0, T dt, std::vector<DQ<T>> controls, dq::SplineForm form) {
    auto e = dq::CubicBSpline<T>::try_make(t0, dt, std::move(controls), form);
    REQUIRE_MESSAGE(e.has_value(), e.error());
    return std::move(e).value();
}

constexpr std::array<dq::SplineForm, 2> kForms = {dq::SplineForm::coupled, dq::SplineForm::split};

real scale_of(const std::vector<DQ<float>>& c) {
    real s = 1;
    for (const auto& z : c) s = std::max(s, translation_norm(z));
    return s;
}
real scale_of(const std::vector<DQ<double>>& c) {
    real s = 1;
    for (const auto& z : c) s = std::max(s, translation_norm(z));
    return s;
}

/// Control poses with hard steps: random, tiny, zero (pure translation), near pi, with
/// alternating signs.
template <class T>
std::vector<DQ<T>> hard_controls(Rng& rng, std::size_t n, double max_translation = 10) {
    const std::array<double, 7> angles = {1.3,  1e-12, 0.0, 3.141592653589793 - 1e-2,
                                          1e-6, 0.4,   2.5};
    std::vector<DQ<T>> c{random_pose<T>(rng, max_translation)};
    for (std::size_t k = 1; k < n; ++k) {
        c.push_back(
            pose_with_relative_angle<T>(rng, c.back(), angles[k % angles.size()], max_translation));
    }
    return c;
}

}  // namespace

TEST_SUITE("trajectory") {
    TEST_CASE_TEMPLATE("the cumulative B-spline matches the 80-digit reference, both forms", T,
                       float, double) {
        std::size_t n = 0;
        real& wv = worst_error<T>("trajectory: B-spline value vs reference");
        real& w1 = worst_error<T>("trajectory: B-spline first derivative vs reference");
        real& w2 = worst_error<T>("trajectory: B-spline second derivative vs reference");
        for (const TrajCase& c : traj_cases()) {
            if (c.prec != prec_name<T>() || c.op.rfind("bspline_", 0) != 0) continue;
            CAPTURE(c.lineno);
            CAPTURE(c.op);
            CAPTURE(c.cat);
            const T t0 = reference::parse_exact<T>(c.in[0]);
            const T dt = reference::parse_exact<T>(c.in[1]);
            const auto m = static_cast<std::size_t>(std::stoi(c.in[2]));
            REQUIRE(c.in.size() == 4 + 8 * m);
            REQUIRE(c.out.size() == 24);
            std::vector<DQ<T>> controls;
            controls.reserve(m);
            for (std::size_t k = 0; k < m; ++k) controls.push_back(dq_at<T>(c.in, 3 + 8 * k));
            const T t = reference::parse_exact<T>(c.in[3 + 8 * m]);
            const dq::SplineForm form =
                c.op == "bspline_split" ? dq::SplineForm::split : dq::SplineForm::coupled;
            const dq::CubicBSpline<T> s = make_spline(t0, dt, controls, form);
            const dq::PoseAcceleration<T> r = dq::sample_acceleration(s, t);
            const real sg = sign_of(eight(r.pose), eight(c.out, 0));
            const real scale = scale_of(controls);
            const Eight e1 = eight(c.out, 8);
            const Eight e2 = eight(c.out, 16);
            const real ev = diff(eight(r.pose), eight(c.out, 0), sg, scale);
            const real ed1 = diff(eight(r.first), e1, sg, std::max(scale, max_abs(e1)));
            const real ed2 = diff(eight(r.second), e2, sg, std::max(scale, max_abs(e2)));
            wv = worst(wv, ev);
            w1 = worst(w1, ed1);
            w2 = worst(w2, ed2);
            CHECK(ev <= trajectory_value_tol<T>());
            CHECK(ed1 <= trajectory_derivative_tol<T>());
            CHECK(ed2 <= trajectory_derivative_tol<T>());
            // The other entry points agree with sample_acceleration.
            CHECK(dq::sample(s, t) == approx_dq(r.pose, T(0)));
            CHECK(dq::sample_velocity(s, t).derivative == approx_dq(r.first, T(0)));
            ++n;
        }
        CHECK(n >= 60);
    }

    TEST_CASE_TEMPLATE("the B-spline is C2 at every knot, both forms", T, float, double) {
        Rng rng{31};
        // double: the 1e-10; float: the chained tolerance.
        const T tol = is_float_v<T> ? chained_tol<T>() : T(1e-10);
        for (dq::SplineForm form : kForms) {
            CAPTURE(int(form));
            for (int rep = 0; rep < 10; ++rep) {
                const std::vector<DQ<T>> c = hard_controls<T>(rng, 12);
                const dq::CubicBSpline<T> s = make_spline(T(0.5), T(0.25), c, form);
                const real scale = scale_of(c);
                for (std::size_t i = 0; i + 1 < s.segments(); ++i) {
                    CAPTURE(i);
                    const dq::PoseAcceleration<T> l = dq::sample_segment(s, i, T(1));
                    const dq::PoseAcceleration<T> r = dq::sample_segment(s, i + 1, T(0));
                    CHECK(diff(eight(l.pose), eight(r.pose), 1, scale) <= tol);
                    CHECK(diff(eight(l.first), eight(r.first), 1,
                               std::max(scale, max_abs(eight(r.first)))) <= tol);
                    CHECK(diff(eight(l.second), eight(r.second), 1,
                               std::max(scale, max_abs(eight(r.second)))) <= tol);
                }
            }
        }
    }

    TEST_CASE_TEMPLATE("the B-spline is left-invariant, both forms", T, float, double) {
        Rng rng{32};
        for (dq::SplineForm form : kForms) {
            CAPTURE(int(form));
            for (int rep = 0; rep < 20; ++rep) {
                CAPTURE(rep);
                const std::vector<DQ<T>> c = hard_controls<T>(rng, 7);
                const DQ<T> g = random_pose<T>(rng);
                std::vector<DQ<T>> gc;
                gc.reserve(c.size());
                for (const DQ<T>& z : c) gc.push_back(dq::normalize(g * z));
                const dq::CubicBSpline<T> s = make_spline(T(0), T(1), c, form);
                const dq::CubicBSpline<T> gs = make_spline(T(0), T(1), gc, form);
                const real scale = scale_of(gc) + scale_of(c);
                for (T t : {T(0.1), T(1.5), T(2.9), T(3.6)}) {
                    CHECK(dq::sample(gs, t) ==
                          approx_pose(g * dq::sample(s, t), chained_tol<T>(), scale));
                }
            }
        }
    }

    TEST_CASE_TEMPLATE("the coupled B-spline is right-invariant, the split one is not", T, float,
                       double) {
        Rng rng{33};
        for (int rep = 0; rep < 20; ++rep) {
            CAPTURE(rep);
            std::vector<DQ<T>> c{random_pose<T>(rng)};
            for (int k = 1; k < 6; ++k)
                c.push_back(pose_with_relative_angle<T>(rng, c.back(), 1.2));
            // A change of body origin by 25 units and a rotation.
            const DQ<T> d = dq::from_rotation_translation(
                dq::from_axis_angle(dq::Vector3<T>{T(0), T(0.6), T(0.8)}, T(0.9)),
                dq::Vector3<T>{T(20), T(-12), T(8)});
            std::vector<DQ<T>> cd;
            cd.reserve(c.size());
            for (const DQ<T>& z : c) cd.push_back(dq::normalize(z * d));
            const real scale = scale_of(cd) + scale_of(c);
            for (T t : {T(0.3), T(1.5), T(2.7)}) {
                CAPTURE(t);
                const DQ<T> coupled =
                    dq::sample(make_spline(T(0), T(1), cd, dq::SplineForm::coupled), t);
                CHECK(coupled ==
                      approx_pose(
                          dq::sample(make_spline(T(0), T(1), c, dq::SplineForm::coupled), t) * d,
                          chained_tol<T>(), scale));
                const DQ<T> split =
                    dq::sample(make_spline(T(0), T(1), cd, dq::SplineForm::split), t);
                // Measurably different: relative to the expected |t| (about 30) alone.
                CHECK(split !=
                      approx_pose(
                          dq::sample(make_spline(T(0), T(1), c, dq::SplineForm::split), t) * d,
                          T(1e-2)));
            }
        }
    }

    TEST_CASE_TEMPLATE(
        "B-spline closed forms: same rotation in both forms; equal for pure translations; constant "
        "for equal controls",
        T, float, double) {
        Rng rng{34};
        const std::vector<DQ<T>> c = hard_controls<T>(rng, 8);
        const dq::CubicBSpline<T> sc = make_spline(T(0), T(0.5), c, dq::SplineForm::coupled);
        const dq::CubicBSpline<T> ss = make_spline(T(0), T(0.5), c, dq::SplineForm::split);
        for (T t : {T(0.05), T(0.8), T(1.7), T(2.45)}) {
            CAPTURE(t);
            const DQ<T> a = dq::sample(sc, t);
            const DQ<T> b = dq::sample(ss, t);
            CHECK(DQ<T>{a.real, {}} == approx_dq(DQ<T>{b.real, {}}, chained_tol<T>()));
        }
        // The same rotation everywhere: the coupled steps are pure translations.
        std::vector<DQ<T>> tr;
        tr.reserve(6);
        const dq::Quaternion<T> r = random_unit_quaternion<T>(rng);
        for (int k = 0; k < 6; ++k) {
            tr.push_back(
                dq::from_rotation_translation(r, dq::Vector3<T>{T(k), T(k * k) / T(4), T(-2 * k)}));
        }
        const dq::CubicBSpline<T> tc = make_spline(T(0), T(1), tr, dq::SplineForm::coupled);
        const dq::CubicBSpline<T> ts = make_spline(T(0), T(1), tr, dq::SplineForm::split);
        for (T t : {T(0.25), T(1.5), T(2.75)}) {
            const dq::PoseAcceleration<T> x = dq::sample_acceleration(tc, t);
            const dq::PoseAcceleration<T> y = dq::sample_acceleration(ts, t);
            CHECK(x.pose == approx_pose(y.pose, chained_tol<T>(), 20));
            CHECK(diff(eight(x.first), eight(y.first), 1, 20) <= chained_tol<T>());
            CHECK(diff(eight(x.second), eight(y.second), 1, 20) <= chained_tol<T>());
        }
        // Equal controls: constant, zero derivatives.
        const std::vector<DQ<T>> same(5, c[3]);
        for (dq::SplineForm form : kForms) {
            const dq::PoseAcceleration<T> z =
                dq::sample_acceleration(make_spline(T(0), T(1), same, form), T(0.6));
            CHECK(z.pose == approx_pose(c[3], single_op_tol<T>(), translation_norm(c[3])));
            CHECK(max_abs(eight(z.first)) <= real(single_op_tol<T>()) * scale_of(same));
            CHECK(max_abs(eight(z.second)) <= real(single_op_tol<T>()) * scale_of(same));
        }
    }

    TEST_CASE_TEMPLATE(
        "far outside its knots the B-spline is still Q_i prod from_screw(B~_j screw_j): factor "
        "angles beyond the fast sincos range take <cmath>",
        T, float, double) {
        Rng rng{36};
        const std::vector<DQ<T>> c = hard_controls<T>(rng, 6, 2);
        const dq::CubicBSpline<T> s = make_spline(T(0), T(1), c, dq::SplineForm::coupled);
        // u = 40 (float) / 120 (double) past the last knot: B~_1 ~ u^3 / 6 = 1e4 / 3e5, so
        // B~_1 theta / 2 passes the reduction limit (800 / 1e5) for the steps of 1.3 and 2.5 rad.
        const T u = sizeof(T) == sizeof(float) ? T(40) : T(120);
        const std::size_t i = s.segments() - 1;
        const T b[3] = {(T(5) + T(3) * u - T(3) * u * u + u * u * u) / T(6),
                        (T(1) + T(3) * u + T(3) * u * u - T(2) * u * u * u) / T(6),
                        u * u * u / T(6)};
        DQ<T> want = s.controls()[i];
        real beyond = 0;
        for (std::size_t j = 0; j < 3; ++j) {
            // The step's screw: theta = 2 phi, d = 2 phi_d, L = (l, m).
            const auto& st = s.steps()[i + j];
            const T angle = T(2) * st.phi.real;
            beyond = std::max(beyond, real(std::fabs(b[j] * angle / T(2))));
            want = want * dq::from_screw(dq::ScrewParameters<T>{
                              b[j] * angle, b[j] * T(2) * st.phi.dual,
                              dq::vector_part(st.line.real), dq::vector_part(st.line.dual)});
        }
        CHECK(beyond > (sizeof(T) == sizeof(float) ? 800 : 1e5));  // the case is the one named
        const DQ<T> got = dq::sample(s, T(i) + u);                 // segment i at parameter u
        const real scale = std::max(real(1), max_abs(eight(want)));
        CHECK(diff(eight(got), eight(want), 1, scale) <=
              8 * real(std::numeric_limits<T>::epsilon()));
    }

    TEST_CASE_TEMPLATE("CubicBSpline::try_make says what is wrong", T, float, double) {
        Rng rng{35};
        std::vector<DQ<T>> c = random_keys<T>(rng, 5);
        const T nan = std::numeric_limits<T>::quiet_NaN();
        auto fails_with = [](const dq::Expected<dq::CubicBSpline<T>>& e, const std::string& part) {
            CAPTURE(e.error());
            CHECK(!e.has_value());
            CHECK(e.error().find(part) != std::string::npos);
        };
        CHECK(dq::CubicBSpline<T>::try_make(0, 1, c).has_value());
        fails_with(dq::CubicBSpline<T>::try_make(0, 1, {c[0], c[1], c[2]}), "3 control poses");
        fails_with(dq::CubicBSpline<T>::try_make(0, 0, c), "dt is 0");
        fails_with(dq::CubicBSpline<T>::try_make(0, -1, c), "dt is -1");
        fails_with(dq::CubicBSpline<T>::try_make(0, nan, c), "dt is nan");
        fails_with(dq::CubicBSpline<T>::try_make(nan, 1, c), "t0 is nan");
        std::vector<DQ<T>> bad = c;
        bad[4].real.x = nan;
        fails_with(dq::CubicBSpline<T>::try_make(0, 1, bad), "controls[4] has a NaN");
        bad = c;
        bad[2] = T(0.9) * bad[2];
        fails_with(dq::CubicBSpline<T>::try_make(0, 1, bad), "controls[2] is not a unit");
    }
}

namespace {

template <class T>
dq::InterpolatingSpline<T> make_interpolating(std::vector<T> times, std::vector<DQ<T>> poses) {
    auto e = dq::InterpolatingSpline<T>::try_make(std::move(times), std::move(poses));
    REQUIRE_MESSAGE(e.has_value(), e.error());
    return std::move(e).value();
}

}  // namespace

TEST_SUITE("trajectory") {
    TEST_CASE_TEMPLATE("the interpolating spline passes through every key and is C1 there", T,
                       float, double) {
        Rng rng{41};
        const T tol = is_float_v<T> ? chained_tol<T>() : T(1e-10);
        for (int rep = 0; rep < 10; ++rep) {
            CAPTURE(rep);
            const std::vector<DQ<T>> keys = hard_controls<T>(rng, 9);
            const std::vector<T> times = random_times<T>(rng, 9);
            const dq::InterpolatingSpline<T> s = make_interpolating(times, keys);
            const real scale = scale_of(keys);
            for (std::size_t i = 0; i < keys.size(); ++i) {
                CAPTURE(i);
                CHECK(dq::sample(s, times[i]) == approx_pose(keys[i], single_op_tol<T>(), scale));
                if (i == 0 || i + 1 == keys.size()) continue;
                // Left limit: the previous interval just before the key.
                const T before = std::nextafter(times[i], -std::numeric_limits<T>::infinity());
                const dq::PoseVelocity<T> l = dq::sample_velocity(s, before);
                const dq::PoseVelocity<T> r = dq::sample_velocity(s, times[i]);
                const Eight er = eight(r.derivative);
                CHECK(diff(eight(l.derivative), er, sign_of(eight(l.pose), eight(r.pose)),
                           std::max(scale, max_abs(er))) <= tol);
            }
        }
    }

    TEST_CASE_TEMPLATE(
        "the interpolating spline's body velocity at a key is the neighbours' weighted rate", T,
        float, double) {
        Rng rng{42};
        const std::vector<DQ<T>> keys = random_keys<T>(rng, 5);
        const std::vector<T> times = {T(0), T(0.5), T(2), T(2.25), T(4)};
        const dq::InterpolatingSpline<T> s = make_interpolating(times, keys);
        const std::vector<DQ<T>>& z = s.poses();
        const real scale = scale_of(keys);
        for (std::size_t i = 1; i + 1 < keys.size(); ++i) {
            CAPTURE(i);
            // 2 log(z_k* z_{k+1}) / h_k by the screw parameters (docs/math.md §3).
            auto rate = [&](std::size_t k) {
                const dq::ScrewParameters<T> sp =
                    dq::to_screw(dq::normalize(dq::conjugate(z[k]) * z[k + 1]));
                const T h = times[k + 1] - times[k];
                return dq::Twist<T>{
                    (sp.angle / h) * sp.direction,
                    (T(1) / h) * (sp.distance * sp.direction + sp.angle * sp.moment)};
            };
            const dq::Twist<T> a = rate(i - 1);
            const dq::Twist<T> b = rate(i);
            const T h0 = times[i] - times[i - 1];
            const T h1 = times[i + 1] - times[i];
            const T w0 = h1 / (h0 + h1);
            const T w1 = h0 / (h0 + h1);
            const dq::Twist<T> got = dq::body_twist(dq::sample_velocity(s, times[i]));
            CHECK(vec_diff(got.angular, w0 * a.angular + w1 * b.angular) <= chained_tol<T>());
            CHECK(vec_diff(got.linear, w0 * a.linear + w1 * b.linear) / scale <=
                  chained_tol<T>() * T(10));  // the moments' 1/theta conditioning (angles >= 0.05)
        }
    }

    TEST_CASE_TEMPLATE("the interpolating spline is ScLERP for keys on one screw at a uniform rate",
                       T, float, double) {
        Rng rng{43};
        for (int rep = 0; rep < 20; ++rep) {
            CAPTURE(rep);
            const DQ<T> a = random_pose<T>(rng);
            const DQ<T> x = dq::normalize(
                dq::conjugate(a) * pose_with_relative_angle<T>(rng, a, 0.1 + 2 * rng.uniform01()));
            std::vector<DQ<T>> keys{a};
            std::vector<T> times{T(0)};
            for (int k = 1; k < 5; ++k) {
                keys.push_back(dq::normalize(a * dq::pow(x.real.w < T(0) ? -x : x, T(k))));
                times.push_back(T(0.75) * T(k));
            }
            const dq::InterpolatingSpline<T> s = make_interpolating(times, keys);
            const real scale = scale_of(keys);
            for (T t : {T(0.1), T(1.2), T(2.0), T(2.9)}) {
                CAPTURE(t);
                const auto i = static_cast<std::size_t>(t / T(0.75));
                CHECK(dq::sample(s, t) ==
                      approx_pose(dq::sclerp(keys[i], keys[i + 1], (t - times[i]) / T(0.75)),
                                  chained_tol<T>() * T(10), scale));
            }
        }
        // Two keys: sclerp.
        const DQ<T> a = random_pose<T>(rng);
        const DQ<T> b = random_pose<T>(rng);
        const dq::InterpolatingSpline<T> two = make_interpolating<T>({T(0), T(1)}, {a, b});
        for (T t : {T(0), T(0.3), T(0.8), T(1)}) {
            CHECK(dq::sample(two, t) == approx_pose(dq::sclerp(a, b, t), chained_tol<T>(), 20));
        }
    }

    TEST_CASE_TEMPLATE("the interpolating spline is left- and right-invariant", T, float, double) {
        Rng rng{44};
        for (int rep = 0; rep < 10; ++rep) {
            CAPTURE(rep);
            const std::vector<DQ<T>> keys = random_keys<T>(rng, 6);
            const std::vector<T> times = random_times<T>(rng, 6);
            const DQ<T> c = random_pose<T>(rng);
            const DQ<T> d = random_pose<T>(rng);
            std::vector<DQ<T>> ck, kd;
            for (const DQ<T>& z : keys) {
                ck.push_back(dq::normalize(c * z));
                kd.push_back(dq::normalize(z * d));
            }
            const dq::InterpolatingSpline<T> s = make_interpolating(times, keys);
            const dq::InterpolatingSpline<T> sc = make_interpolating(times, ck);
            const dq::InterpolatingSpline<T> sd = make_interpolating(times, kd);
            const real scale = scale_of(keys) + scale_of(ck) + scale_of(kd);
            for (std::size_t i = 0; i + 1 < times.size(); ++i) {
                const T t = times[i] + T(0.4) * (times[i + 1] - times[i]);
                CAPTURE(t);
                CHECK(dq::sample(sc, t) ==
                      approx_pose(c * dq::sample(s, t), chained_tol<T>() * T(10), scale));
                CHECK(dq::sample(sd, t) ==
                      approx_pose(dq::sample(s, t) * d, chained_tol<T>() * T(10), scale));
            }
        }
    }

    TEST_CASE(
        "the interpolating spline's derivatives are those of its values (central differences, "
        "double)") {
        Rng rng{45};
        const std::vector<DQ<double>> keys = hard_controls<double>(rng, 7);
        const std::vector<double> times = random_times<double>(rng, 7);
        const dq::InterpolatingSpline<double> s = make_interpolating(times, keys);
        const real scale = scale_of(keys);
        for (std::size_t i = 0; i + 1 < times.size(); ++i) {
            CAPTURE(i);
            const double h = times[i + 1] - times[i];
            const double t = times[i] + 0.37 * h;
            const double e = 1e-4 * h;
            const dq::PoseAcceleration<double> m = dq::sample_acceleration(s, t);
            Eight d1{}, d2{};
            const Eight p = eight(dq::sample(s, t + e)), q = eight(dq::sample(s, t - e));
            const Eight p2 = eight(dq::sample(s, t + 2 * e)), q2 = eight(dq::sample(s, t - 2 * e));
            const Eight c = eight(m.pose);
            for (std::size_t k = 0; k < 8; ++k) {  // fourth-order differences
                d1[k] = (8 * (p[k] - q[k]) - (p2[k] - q2[k])) / (12 * real(e));
                d2[k] =
                    (16 * (p[k] + q[k]) - (p2[k] + q2[k]) - 30 * c[k]) / (12 * real(e) * real(e));
            }
            CHECK(diff(eight(m.first), d1, 1, std::max(scale, max_abs(d1))) <= 1e-8);
            CHECK(diff(eight(m.second), d2, 1, std::max(scale, max_abs(d2))) <= 1e-5);
        }
    }

    TEST_CASE_TEMPLATE("InterpolatingSpline::try_make says which element is wrong", T, float,
                       double) {
        Rng rng{46};
        const std::vector<DQ<T>> keys = random_keys<T>(rng, 3);
        const auto e = dq::InterpolatingSpline<T>::try_make({T(0), T(2), T(1)}, keys);
        CAPTURE(e.error());
        CHECK(!e.has_value());
        CHECK(e.error().rfind("InterpolatingSpline: times[2] = 1 is before times[1]", 0) == 0);
        const dq::InterpolatingSpline<T> one = make_interpolating<T>({T(3)}, {keys[1]});
        CHECK(dq::sample(one, T(-7)) == approx_pose(keys[1], T(0)));
    }
}

TEST_SUITE("trajectory") {
    TEST_CASE_TEMPLATE(
        "spline steps whose screw moment overflows are their translation (rotations near the "
        "underflow)",
        T, float, double) {
        // A rotation of 2 * 1e-39 (float, subnormal) or 2 * 1e-309 (double) with a sideways
        // translation of 10: the moment u_perp / |omega| overflows, the step is the translation.
        const T tiny = is_float_v<T> ? T(1e-39) : T(1e-309);
        const DQ<T> q1 = dq::from_rotation_translation(dq::Quaternion<T>{T(1), tiny, T(0), T(0)},
                                                       dq::Vector3<T>{T(0), T(10), T(0)});
        const DQ<T> q1_exact = dq::from_translation(dq::Vector3<T>{T(0), T(10), T(0)});
        const DQ<T> q2 = dq::from_translation(dq::Vector3<T>{T(1), T(12), T(0)});
        const DQ<T> q3 = dq::from_translation(dq::Vector3<T>{T(3), T(13), T(1)});
        const std::vector<DQ<T>> c = {DQ<T>::identity(), q1, q2, q3, DQ<T>::identity()};
        const std::vector<DQ<T>> c_exact = {DQ<T>::identity(), q1_exact, q2, q3, DQ<T>::identity()};
        const dq::CubicBSpline<T> s = make_spline(T(0), T(1), c, dq::SplineForm::coupled);
        const dq::CubicBSpline<T> e = make_spline(T(0), T(1), c_exact, dq::SplineForm::coupled);
        // The branch under test: the step's moment overflowed, it is the translation 2 u
        // (angle 0).
        REQUIRE(s.steps()[0].phi.real == T(0));
        REQUIRE(e.steps()[0].phi.real == T(0));
        for (T t : {T(0.2), T(0.9), T(1.4)}) {
            CAPTURE(t);
            const dq::PoseAcceleration<T> a = dq::sample_acceleration(s, t);
            const dq::PoseAcceleration<T> b = dq::sample_acceleration(e, t);
            CHECK(a.pose == approx_pose(b.pose, single_op_tol<T>(), 15));
            CHECK(diff(eight(a.first), eight(b.first), 1, 15) <= single_op_tol<T>());
            CHECK(diff(eight(a.second), eight(b.second), 1, 15) <= single_op_tol<T>());
        }
    }
}

TEST_SUITE("trajectory") {
    TEST_CASE_TEMPLATE("the interpolating spline matches the 80-digit reference", T, float,
                       double) {
        std::size_t count = 0;
        real& wv = worst_error<T>("trajectory: interpolating spline value vs reference");
        real& w1 = worst_error<T>("trajectory: interpolating spline first derivative vs reference");
        real& w2 =
            worst_error<T>("trajectory: interpolating spline second derivative vs reference");
        for (const TrajCase& c : traj_cases()) {
            if (c.prec != prec_name<T>() || c.op != "interpolating") continue;
            CAPTURE(c.lineno);
            CAPTURE(c.cat);
            const auto n = static_cast<std::size_t>(std::stoi(c.in[0]));
            REQUIRE(c.in.size() == 2 + 9 * n);
            REQUIRE(c.out.size() == 24);
            std::vector<T> times;
            std::vector<DQ<T>> poses;
            for (std::size_t k = 0; k < n; ++k)
                times.push_back(reference::parse_exact<T>(c.in[1 + k]));
            for (std::size_t k = 0; k < n; ++k) poses.push_back(dq_at<T>(c.in, 1 + n + 8 * k));
            const T t = reference::parse_exact<T>(c.in[1 + 9 * n]);
            const dq::InterpolatingSpline<T> s = make_interpolating(times, poses);
            const dq::PoseAcceleration<T> r = dq::sample_acceleration(s, t);
            const real sg = sign_of(eight(r.pose), eight(c.out, 0));
            const real scale = scale_of(poses);
            const Eight e1 = eight(c.out, 8);
            const Eight e2 = eight(c.out, 16);
            const real ev = diff(eight(r.pose), eight(c.out, 0), sg, scale);
            const real ed1 = diff(eight(r.first), e1, sg, std::max(scale, max_abs(e1)));
            const real ed2 = diff(eight(r.second), e2, sg, std::max(scale, max_abs(e2)));
            wv = worst(wv, ev);
            w1 = worst(w1, ed1);
            w2 = worst(w2, ed2);
            CHECK(ev <= trajectory_value_tol<T>());
            CHECK(ed1 <= trajectory_derivative_tol<T>());
            CHECK(ed2 <= trajectory_derivative_tol<T>());
            ++count;
        }
        CHECK(count >= 20);
    }
}
