// Not timed: before the benchmarks run, check on the benchmark's own inputs that every kernel
// computes what its baseline computes (a baseline that computes something else is no baseline),
// and show where the textbook formulas break down. Kept apart from the timed files so that these
// extra calls do not change GCC's inlining decisions there.

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <string>

#include "bench_baselines.hpp"
#include "bench_common.hpp"

namespace dqbench {
namespace {

// ---- not timed: do the kernels and the baselines compute the same thing? -----------------------

// Largest componentwise difference of two dual quaternions up to sign (z and -z are one pose);
// NaN if either has a NaN.
template <class T>
double pose_error(const DQ<T>& x, const DQ<T>& y) {
    const T xs[8] = {x.real.w, x.real.x, x.real.y, x.real.z,
                     x.dual.w, x.dual.x, x.dual.y, x.dual.z};
    const T ys[8] = {y.real.w, y.real.x, y.real.y, y.real.z,
                     y.dual.w, y.dual.x, y.dual.y, y.dual.z};
    double plus = 0;
    double minus = 0;
    for (int k = 0; k < 8; ++k) {
        if (std::isnan(xs[k]) || std::isnan(ys[k])) {
            return std::numeric_limits<double>::quiet_NaN();
        }
        plus = std::max(plus, static_cast<double>(std::fabs(xs[k] - ys[k])));
        minus = std::max(minus, static_cast<double>(std::fabs(xs[k] + ys[k])));
    }
    return std::min(plus, minus);
}

template <class T>
double vector_error(const dq::Vector3<T>& x, const dq::Vector3<T>& y) {
    const dq::Vector3<T> d = x - y;
    const auto e = static_cast<double>(std::max({std::fabs(d.x), std::fabs(d.y), std::fabs(d.z)}));
    return std::isnan(d.x) || std::isnan(d.y) || std::isnan(d.z)
               ? std::numeric_limits<double>::quiet_NaN()
               : e;
}

// The pose a GLM result stands for: rotation r / |r| and translation vec(2 d r*) / |r|^2 (GLM's
// normalize leaves a dual component along r; it carries no transform).
template <class T>
DQ<T> pose_of_glm(const dqbench::GlmDQ<T>& g) {
    const DQ<T> z = dqbench::from_glm(g);
    const dq::Quaternion<T> r = dq::normalize(z.real);
    const T n2 = dq::dot(z.real, z.real);
    const dq::Quaternion<T> qt = (T(2) / n2) * (z.dual * dq::conjugate(z.real));
    return dq::from_rotation_translation(r, dq::vector_part(qt));
}

struct MaxError {
    double value = 0;
    bool nan = false;
    void add(double e) {
        if (std::isnan(e)) {
            nan = true;
        } else {
            value = std::max(value, e);
        }
    }
};

template <class T>
void check_precision(dqbench::CheckResult& out) {
    const auto& in = inputs<T>();
    MaxError sclerp, sep, dlb, pw, screw, prod, point, norm;
    for (std::size_t i = 0; i < dqbench::pair_count; ++i) {
        const DQ<T>& a = in.a[i];
        const DQ<T>& b = in.b[i];
        const T t = in.t[i];
        sclerp.add(pose_error(dq::sclerp(a, b, t), textbook::sclerp(a, b, t)));
        sep.add(pose_error(dq::seplerp(a, b, t), textbook::sep(a, b, t)));
        dlb.add(pose_error(dq::dlb(a, b, t),
                           pose_of_glm(glm::normalize(glm::lerp(in.ga[i], in.gb[i], t)))));
        pw.add(pose_error(dq::pow(in.rel[i], t), textbook::pow(in.rel[i], t)));
        const dq::ScrewParameters<T> s1 = dq::to_screw(a);
        const dq::ScrewParameters<T> s2 = textbook::to_screw(a);
        screw.add(std::max({static_cast<double>(std::fabs(s1.angle - s2.angle)),
                            static_cast<double>(std::fabs(s1.distance - s2.distance)),
                            vector_error(s1.direction, s2.direction),
                            vector_error(s1.moment, s2.moment) /
                                std::max(1.0, static_cast<double>(dq::norm(s1.moment)))}));
        prod.add(pose_error(a * b, dqbench::from_glm(in.ga[i] * in.gb[i])));
        const dqbench::GlmVec3<T> gp = in.ga[i] * in.gpoints[i];
        point.add(
            vector_error(dq::transform_point(a, in.points[i]), dq::Vector3<T>{gp.x, gp.y, gp.z}));
        norm.add(pose_error(dq::normalize(in.raw[i]), pose_of_glm(glm::normalize(in.graw[i]))));
    }
    // Poses have |t| <= 17; the textbook's acos costs digits for small angles (ERRATA E9).
    const double tol = sizeof(T) == sizeof(float) ? 2e-2 : 1e-8;
    const struct {
        const char* what;
        const MaxError& e;
    } rows[] = {{"sclerp~textbook", sclerp},    {"seplerp~textbook", sep},    {"dlb~glm", dlb},
                {"pow~textbook", pw},           {"to_screw~textbook", screw}, {"product~glm", prod},
                {"transform_point~glm", point}, {"normalize~glm", norm}};
    std::string line = std::string(dqbench::precision_name<T>) + ": ";
    bool ok = true;
    for (const auto& r : rows) {
        char buf[64];
        std::snprintf(buf, sizeof buf, "%s %.1e%s  ", r.what, r.e.value, r.e.nan ? " (NaN!)" : "");
        line += buf;
        if (r.e.nan || r.e.value > tol) {
            ok = false;
        }
    }
    char flips[80];
    std::snprintf(flips, sizeof flips, "| %zu of %zu pairs take the shortest-path flip", in.flips,
                  dqbench::pair_count);
    out.lines.push_back(line + flips);
    if (!ok) {
        out.ok = false;
        out.lines.push_back(std::string("MISMATCH (") + dqbench::precision_name<T> +
                            "): a kernel and its baseline disagree beyond the tolerance");
    }
}

template <class T>
DQ<double> to_double(const DQ<T>& z) {
    const auto c = [](T x) { return static_cast<double>(x); };
    return {{c(z.real.w), c(z.real.x), c(z.real.y), c(z.real.z)},
            {c(z.dual.w), c(z.dual.x), c(z.dual.y), c(z.dual.z)}};
}

template <class T>
double error_vs_double(const DQ<T>& z, const DQ<double>& reference) {
    return pose_error(to_double(z), reference);
}

// Where the textbook formulas break down (ERRATA E9): the relative motion is a pure translation
// (sin(theta/2) = 0: 0/0), or a rotation too small for acos in float. Errors against
// dualquat::sclerp in double of the same (rounded) inputs.
template <class T>
void check_degenerate(dqbench::CheckResult& out) {
    const dq::Quaternion<T> r = dq::normalize(dq::Quaternion<T>{T(0.8), T(0.1), T(-0.5), T(0.3)});
    const DQ<T> a = dq::from_rotation_translation(r, dq::Vector3<T>{T(1), T(2), T(3)});
    const DQ<T> b = dq::from_rotation_translation(r, dq::Vector3<T>{T(-4), T(5), T(0.5)});
    const DQ<T> c = dq::from_rotation_translation(
        r * dq::from_axis_angle(dq::Vector3<T>{T(0), T(0), T(1)}, T(2e-4)),
        dq::Vector3<T>{T(-4), T(5), T(0.5)});
    const T t = T(0.25);
    // The float inputs are unit to float precision only: renormalize in double.
    const auto d = [](const DQ<T>& z) { return dq::normalize(to_double(z)); };
    const DQ<double> ref_ab = dq::sclerp(d(a), d(b), 0.25);
    const DQ<double> ref_ac = dq::sclerp(d(a), d(c), 0.25);
    char buf[200];
    std::snprintf(buf, sizeof buf,
                  "%s sclerp, error: pure translation A->B: dualquat %.1e, textbook %.1e | "
                  "rotation of 2e-4 rad: dualquat %.1e, textbook %.1e",
                  dqbench::precision_name<T>, error_vs_double(dq::sclerp(a, b, t), ref_ab),
                  error_vs_double(textbook::sclerp(a, b, t), ref_ab),
                  error_vs_double(dq::sclerp(a, c, t), ref_ac),
                  error_vs_double(textbook::sclerp(a, c, t), ref_ac));
    out.lines.emplace_back(buf);
}

const dqbench::Registrar kernel_checks{[] {
    dqbench::add_check(check_precision<float>);
    dqbench::add_check(check_precision<double>);
    dqbench::add_check(check_degenerate<float>);
    dqbench::add_check(check_degenerate<double>);
}};

}  // namespace
}  // namespace dqbench
