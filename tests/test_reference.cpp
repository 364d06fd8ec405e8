/// @file
/// @brief Accuracy of every operation against the independent 80-digit reference in
/// tests/reference/cases.txt (written by tests/reference/generate.py with mpmath; never by this
/// library). Format and the treatment of unit preconditions: tests/reference/README.md.
///
/// Bars (the issue): double 1e-14, float 2.4e-6; rotation parts absolute (they are unit),
/// translations and dual parts relative to max(1, |t|), where the t's of all inputs and of the
/// result count (a result can be small while its inputs are not: A * A^-1, SEP at t = 1/2
/// between +t and -t...; the rounding of the inputs' large translations is what the error
/// scales with). Two quantities are ill-conditioned by nature and get their condition number
/// as an extra factor, derived in MATH.md §3/§7 and in the comments below: the screw moment
/// near theta = 0 and 2 pi, and the dual part of log near theta = 2 pi. No other loosening.
///
/// An error is |got - expected| / scale per component, maximized over the components; NaN or
/// infinity anywhere in a result fails the case (the comparisons are written so that NaN fails).
///
/// Set the environment variable DUALQUAT_REPORT to print, per operation, a table of the worst
/// error per (precision, category) to stdout.

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <limits>
#include <map>
#include <sstream>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include <doctest/doctest.h>

#include <dualquat/dualquat.hpp>

#include "support/reference_cases.hpp"

namespace {

namespace dq = ::dualquat;
using real = long double;  // all comparisons in extended precision (x86: 64-bit mantissa)

const real kPi = 3.141592653589793238462643383279502884L;
const real kNaN = std::numeric_limits<real>::quiet_NaN();

// ------------------------------------------------------------------ the data file

using dualquat_test::reference::arities;
using dualquat_test::reference::Case;
using dualquat_test::reference::data;
using dualquat_test::reference::parse_exact;

template <class T>
struct Reader {
    const Case& c;
    std::size_t i = 0;
    T scalar() { return parse_exact<T>(c.in.at(i++)); }
    dq::Vector3<T> vec() {
        const T x = scalar(), y = scalar(), z = scalar();
        return {x, y, z};
    }
    dq::Quaternion<T> quat() {
        const T w = scalar(), x = scalar(), y = scalar(), z = scalar();
        return {w, x, y, z};
    }
    dq::DualQuaternion<T> dual_quat() {
        const dq::Quaternion<T> r = quat();
        return {r, quat()};
    }
};

// ------------------------------------------------------------------ long double helpers

template <class T>
real L(T x) {
    return static_cast<real>(x);
}

struct Q4 {
    real w, x, y, z;
};
template <class T>
Q4 lq(const dq::Quaternion<T>& q) {
    return {L(q.w), L(q.x), L(q.y), L(q.z)};
}
real qdot(const Q4& a, const Q4& b) { return a.w * b.w + a.x * b.x + a.y * b.y + a.z * b.z; }
real qlen(const Q4& a) { return std::sqrt(qdot(a, a)); }
template <class T>
real vlen(const dq::Vector3<T>& v) {
    return std::sqrt(L(v.x) * L(v.x) + L(v.y) * L(v.y) + L(v.z) * L(v.z));
}
real vlen3(real x, real y, real z) { return std::sqrt(x * x + y * y + z * z); }

/// |t| of a dual quaternion's transform, 2 |d| / |r| (exact for unit input; for any input the
/// size of its dual part in translation units).
template <class T>
real tmag(const dq::DualQuaternion<T>& z) {
    return 2 * qlen(lq(z.dual)) / qlen(lq(z.real));
}
/// The same for an expected dual quaternion stored as 8 values starting at `o`.
real tmag_expected(const std::vector<real>& e, std::size_t o = 0) {
    const Q4 r{e[o], e[o + 1], e[o + 2], e[o + 3]}, d{e[o + 4], e[o + 5], e[o + 6], e[o + 7]};
    return 2 * qlen(d) / qlen(r);
}

/// Unit defect of an input dual quaternion, in the units of the comparison: | |r| - 1 | for the
/// real part and |r.d| / max(1, |t|) for the dual part. The reference is computed from the
/// input's full dual normalization (README.md); the library works on the input as it is.
/// That difference is first order in this defect (about one ulp, since the inputs are unit
/// poses rounded to T) and is allowed for as `allowance` below, with a first-order factor per
/// operation. The report counts the cases that needed it.
template <class T>
real dq_defect(const dq::DualQuaternion<T>& z) {
    const Q4 r = lq(z.real), d = lq(z.dual);
    return std::max(std::fabs(qlen(r) - 1), std::fabs(qdot(r, d)) / std::max(real(1), 2 * qlen(d)));
}
template <class T>
real quat_defect(const dq::Quaternion<T>& q) {
    return std::fabs(qlen(lq(q)) - 1);
}

template <class T>
std::vector<real> flat(const dq::DualQuaternion<T>& z) {
    return {L(z.real.w), L(z.real.x), L(z.real.y), L(z.real.z),
            L(z.dual.w), L(z.dual.x), L(z.dual.y), L(z.dual.z)};
}
template <class T>
std::vector<real> flat(const dq::Quaternion<T>& q) {
    return {L(q.w), L(q.x), L(q.y), L(q.z)};
}
template <class T>
std::vector<real> flat(const dq::Vector3<T>& v) {
    return {L(v.x), L(v.y), L(v.z)};
}

/// Scales for a dual quaternion result: real part absolute, dual part relative to `ts`.
std::vector<real> dq_scale(real rs, real ts) { return {rs, rs, rs, rs, ts, ts, ts, ts}; }

// ------------------------------------------------------------------ evaluating one case

struct Outcome {
    std::vector<real> got;    // the library's result, in the order of the expected values
    std::vector<real> scale;  // error_i = |got_i - expected_i| / scale_i
    bool up_to_sign = false;  // a pose: the expected value or its negation
    real allowance = 0;       // added to the bar (first-order effect of the input's unit defect)
};

template <class T>
Outcome evaluate(const Case& c) {
    Reader<T> in{c};
    const std::vector<real>& e = c.out;
    const std::string& op = c.op;
    Outcome o;
    if (op == "from_rotation_translation") {
        const dq::Quaternion<T> r = in.quat();
        const dq::Vector3<T> t = in.vec();
        o.got = flat(dq::from_rotation_translation(r, t));
        o.scale = dq_scale(1, std::max({real(1), vlen(t), tmag_expected(e)}));
        // d = t r / 2 is bilinear: a defect delta of |r| moves it by delta |t| / 2.
        o.allowance = 2 * quat_defect(r);
    } else if (op == "rotation") {
        const dq::DualQuaternion<T> z = in.dual_quat();
        o.got = flat(dq::rotation(z));
        o.scale = std::vector<real>(4, 1);
        o.allowance = 2 * dq_defect(z);
    } else if (op == "translation") {
        const dq::DualQuaternion<T> z = in.dual_quat();
        o.got = flat(dq::translation(z));
        o.scale = std::vector<real>(3, std::max({real(1), tmag(z), vlen3(e[0], e[1], e[2])}));
        o.allowance = 2 * dq_defect(z);
    } else if (op == "transform_point" || op == "transform_vector") {
        const dq::DualQuaternion<T> z = in.dual_quat();
        const dq::Vector3<T> p = in.vec();
        const bool point = op == "transform_point";
        o.got = flat(point ? dq::transform_point(z, p) : dq::transform_vector(z, p));
        // R p + t: the error scales with |p| and, for points, |t| (and the result).
        real s = std::max({real(1), vlen(p), vlen3(e[0], e[1], e[2])});
        if (point) {
            s = std::max(s, tmag(z));
        }
        o.scale = std::vector<real>(3, s);
        // R(q) for |q| = 1 + delta differs from R(q / |q|) by up to 4 delta |p|.
        o.allowance = 4 * dq_defect(z);
    } else if (op == "to_matrix") {
        const dq::DualQuaternion<T> z = in.dual_quat();
        const std::array<T, 16> m = dq::to_matrix(z);
        for (const T x : m) {
            o.got.push_back(L(x));
        }
        o.scale = std::vector<real>(16, 1);  // rotation block and last row: absolute
        const real ts = std::max({real(1), tmag(z), vlen3(e[12], e[13], e[14])});
        o.scale[12] = o.scale[13] = o.scale[14] = ts;
        o.allowance = 4 * dq_defect(z);  // as for transform_vector
    } else if (op == "from_matrix") {
        std::array<T, 16> m{};
        for (T& x : m) {
            x = in.scalar();
        }
        o.got = flat(dq::from_matrix(m));
        o.up_to_sign = true;
        o.scale =
            dq_scale(1, std::max({real(1), vlen3(L(m[12]), L(m[13]), L(m[14])), tmag_expected(e)}));
        // No allowance: the result is defined for any block with det > 0 (its nearest rotation,
        // the polar factor), and that is what the reference computes for the exact input.
    } else if (op == "to_screw") {
        const dq::DualQuaternion<T> z = in.dual_quat();
        const dq::ScrewParameters<T> s = dq::to_screw(z);
        o.got = {L(s.angle),       L(s.distance), L(s.direction.x), L(s.direction.y),
                 L(s.direction.z), L(s.moment.x), L(s.moment.y),    L(s.moment.z)};
        const real ts = std::max(real(1), tmag(z));
        // Moment m = (t x l + cot(theta/2) (t - (t.l) l)) / 2: the cotangent makes it
        // ill-conditioned at theta -> 0 and at theta -> 2 pi (the axis runs off to infinity as the
        // rotation vanishes); its absolute error is ~ eps max(1,|t|) / min(1, theta, 2pi - theta)
        // (MATH.md §3 "Conditioning" and the §7 table, which gives this very scale). The
        // degenerate v = 0 cases have m = 0 exactly by convention and no such factor.
        const bool degenerate = z.real.x == T(0) && z.real.y == T(0) && z.real.z == T(0);
        const real th = e[0];
        const real ms = degenerate ? ts : ts / std::min({real(1), th, 2 * kPi - th});
        o.scale = {1, ts, 1, 1, 1, ms, ms, ms};
        o.allowance = 2 * dq_defect(z);
    } else if (op == "from_screw") {
        const T th = in.scalar(), dist = in.scalar();
        const dq::Vector3<T> l = in.vec(), m = in.vec();
        o.got = flat(dq::from_screw(dq::ScrewParameters<T>{th, dist, l, m}));
        o.scale = dq_scale(1, std::max({real(1), std::fabs(L(dist)), tmag_expected(e)}));
        // The reference uses l/|l| and m without its component along l (README.md).
        const real ll = vlen(l);
        const real lm = (L(l.x) * L(m.x) + L(l.y) * L(m.y) + L(l.z) * L(m.z)) / ll;
        o.allowance = 2 * std::max(std::fabs(ll - 1), std::fabs(lm) / std::max(real(1), vlen(m)));
    } else if (op == "pow") {
        const dq::DualQuaternion<T> z = in.dual_quat();
        const T ex = in.scalar();
        o.got = flat(dq::pow(z, ex));
        o.scale = dq_scale(1, std::max({real(1), tmag(z), tmag_expected(e)}));
        o.allowance = 2 * (1 + std::fabs(L(ex))) * dq_defect(z);
    } else if (op == "log") {
        const dq::DualQuaternion<T> z = in.dual_quat();
        o.got = flat(dq::log(z));
        // u = (d l + theta m) / 2. A relative perturbation eta of the input's direction moves
        // u by about (theta/2) |cot(theta/2)| |t| eta: the factor is <= 1 for theta <= pi and grows
        // like pi / (2 pi - theta) as the rotation approaches a full turn, where the log itself
        // is singular (the screw axis runs off to infinity). It is exactly 1 where the input is
        // a pure translation or r = +-1 (v = 0: no axis to perturb).
        const bool degenerate = z.real.x == T(0) && z.real.y == T(0) && z.real.z == T(0);
        const real half = vlen3(e[1], e[2], e[3]);  // theta / 2
        const real cond =
            degenerate ? real(1)
                       : std::max(real(1), std::fabs(half * std::cos(half) / std::sin(half)));
        o.scale = dq_scale(1, std::max(real(1), tmag(z)) * cond);
        o.allowance = 2 * dq_defect(z);
    } else if (op == "exp") {
        const dq::DualQuaternion<T> z = in.dual_quat();
        o.got = flat(dq::exp(z));
        // No precondition (any input is exact). Scalar parts a + eps b scale the result by
        // e^a (1 + eps b): the scales follow the result's size.
        const real rs = std::max(real(1), vlen3(e[0], e[1], e[2]) + std::fabs(e[3]));
        const real u = vlen3(L(z.dual.x), L(z.dual.y), L(z.dual.z));
        const real rexp = qlen(Q4{e[0], e[1], e[2], e[3]});
        const real ds = std::max({real(1), 2 * qlen(Q4{e[4], e[5], e[6], e[7]}),
                                  (2 * u + std::fabs(L(z.dual.w))) * rexp});
        o.scale = dq_scale(rs, ds);
    } else if (op == "product") {
        const dq::DualQuaternion<T> a = in.dual_quat();
        const dq::DualQuaternion<T> b = in.dual_quat();
        o.got = flat(a * b);
        o.scale = dq_scale(1, std::max({real(1), tmag(a), tmag(b), tmag_expected(e)}));
    } else if (op == "inverse") {
        const dq::DualQuaternion<T> z = in.dual_quat();
        o.got = flat(dq::inverse(z));
        // r^-1 has size 1/|r|, r^-1 d r^-1 size |d| / |r|^2: the errors scale with them.
        const real nr = qlen(lq(z.real));
        o.scale = dq_scale(std::max(real(1), 1 / nr),
                           std::max({real(1), 2 * qlen(lq(z.dual)) / (nr * nr), tmag_expected(e)}));
    } else if (op == "normalize") {
        const dq::DualQuaternion<T> z = in.dual_quat();
        o.got = flat(dq::normalize(z));
        o.up_to_sign = true;
        // d/|r| - r (r.d)/|r|^3 is a projection of d/|r|: its absolute error is ~eps |d| / |r|,
        // also when the part of d along r is large and the result's translation small.
        o.scale = dq_scale(1, std::max({real(1), tmag(z), tmag_expected(e)}));
    } else if (op == "norm") {
        const dq::DualQuaternion<T> z = in.dual_quat();
        const dq::DualNumber<T> n = dq::norm(z);
        o.got = {L(n.real), L(n.dual)};
        // Homogeneous of degree 1: |r| relative; r.d/|r| has absolute error ~eps |d|.
        const real nr = qlen(lq(z.real));
        o.scale = {nr, std::max(nr, qlen(lq(z.dual)))};
    } else if (op == "seplerp" || op == "dlb" || op == "sclerp" || op == "kenlerp") {
        const dq::DualQuaternion<T> a = in.dual_quat();
        const dq::DualQuaternion<T> b = in.dual_quat();
        const T t = in.scalar();
        real beta = 0;
        if (op == "seplerp") {
            o.got = flat(dq::seplerp(a, b, t));
        } else if (op == "dlb") {
            o.got = flat(dq::dlb(a, b, t));
        } else if (op == "sclerp") {
            o.got = flat(dq::sclerp(a, b, t));
        } else {
            const T bt = in.scalar();
            beta = L(bt);
            o.got = flat(dq::kenlerp(a, b, t, bt));
        }
        o.up_to_sign = true;
        o.scale = dq_scale(1, std::max({real(1), tmag(a), tmag(b), tmag_expected(e)}));
        // Two inputs, each entering with weight up to (1 + |t|) (plus one for the A factor),
        // the KenLERP deviation scaled by beta.
        o.allowance = 2 * (2 + std::fabs(L(t))) * (1 + std::fabs(beta)) *
                      std::max(dq_defect(a), dq_defect(b));
    } else {
        throw std::logic_error("unknown op " + op);
    }
    return o;
}

// ------------------------------------------------------------------ comparing

template <class T>
constexpr real bar() {
    return std::is_same_v<T, float> ? real(2.4e-6L) : real(1e-14L);
}
template <class T>
constexpr real eps() {
    return static_cast<real>(std::numeric_limits<T>::epsilon());
}

real nan_max(real a, real b) { return (std::isnan(a) || std::isnan(b)) ? kNaN : std::max(a, b); }

struct Verdict {
    real err = kNaN;  // max_i |got_i - s expected_i| / scale_i (NaN if anything is not finite)
    std::size_t worst_i = 0;
    real sign = 1;
    bool pass = false;
    bool used_allowance = false;
    std::string what;  // why it failed, if it did
};

Verdict judge(const Case& c, const Outcome& o, real tol) {
    Verdict v;
    if (o.got.size() != c.out.size() || o.scale.size() != c.out.size()) {
        v.what = "wrong number of result components";
        return v;
    }
    for (std::size_t i = 0; i < o.got.size(); ++i) {
        if (!std::isfinite(o.got[i])) {  // NaN or infinity from finite input: always a failure
            v.what = "non-finite result";
            v.worst_i = i;
            return v;
        }
    }
    auto error_for = [&](real s, std::size_t& at) {
        real m = 0;
        for (std::size_t i = 0; i < o.got.size(); ++i) {
            const real ei = std::fabs(o.got[i] - s * c.out[i]) / o.scale[i];
            if (std::isnan(ei) || ei > m) {
                m = nan_max(m, ei);
                at = i;
            }
        }
        return m;
    };
    std::size_t at_p = 0, at_m = 0;
    const real ep = error_for(1, at_p);
    const real em = o.up_to_sign ? error_for(-1, at_m) : kNaN;
    if (o.up_to_sign && !std::isnan(ep) && !std::isnan(em) && em < ep) {
        v.err = em;
        v.worst_i = at_m;
        v.sign = -1;
    } else {
        v.err = ep;
        v.worst_i = at_p;
    }
    v.pass = v.err <= tol + o.allowance;  // false for NaN
    v.used_allowance = v.pass && !(v.err <= tol);
    if (!v.pass) {
        v.what = "error above the bar";
    }
    return v;
}

struct Stat {
    std::size_t n = 0, fails = 0, allowed = 0;
    real worst = 0;
    std::size_t worst_lineno = 0;  // line of cases.txt with the worst error
};

template <class T>
void run_precision(const std::string& op, const char* prec, std::map<std::string, Stat>& stats) {
    const real tol = bar<T>();
    std::size_t printed = 0;
    for (const Case& c : data().cases) {
        if (c.op != op || c.prec != prec) {
            continue;
        }
        CAPTURE(c.cat);
        Stat& st = stats[c.cat];
        ++st.n;
        Verdict v;
        Outcome o;
        try {
            o = evaluate<T>(c);
            v = judge(c, o, tol);
        } catch (const std::exception& ex) {
            v.what = std::string("threw: ") + ex.what();
        }
        if (std::isnan(v.err) || v.err > st.worst || st.worst_lineno == 0) {
            st.worst = nan_max(st.worst, v.err);
            st.worst_lineno = c.lineno;
        }
        st.allowed += v.used_allowance ? 1u : 0u;
        if (!v.pass) {
            ++st.fails;
            if (printed++ < 25) {
                std::ostringstream msg;
                msg.precision(21);
                msg << op << " " << prec << " " << c.cat << " (cases.txt:" << c.lineno
                    << "): " << v.what << ": error " << static_cast<double>(v.err) << " > bar "
                    << static_cast<double>(tol) << " + allowance "
                    << static_cast<double>(o.allowance);
                if (!o.got.empty() && v.worst_i < o.got.size()) {
                    msg << "; component " << v.worst_i << ": got " << o.got[v.worst_i]
                        << ", expected " << v.sign * c.out[v.worst_i] << ", scale "
                        << o.scale[v.worst_i];
                }
                msg << "\n  case: " << c.line;
                FAIL_CHECK(msg.str());
            }
        }
    }
    std::size_t fails = 0;
    for (const auto& kv : stats) {
        fails += kv.second.fails;
    }
    CHECK_MESSAGE(fails == 0, op << " " << prec << ": " << fails << " cases above the bar "
                                 << static_cast<double>(tol) << " (the first 25 are listed)");
}

using Table = std::map<std::string, std::map<std::string, Stat>>;  // prec -> category -> stat

// The table of worst errors, one row per (operation, precision, category), printed once each
// and only with DUALQUAT_REPORT set. (Not as doctest MESSAGEs too: those are always printed,
// so every row appeared twice with the report and 1 800 lines without it.) The failures
// themselves are reported by run_precision(), case by case.
void report(const std::string& op, const Table& table) {
    if (std::getenv("DUALQUAT_REPORT") == nullptr) {
        return;
    }
    static bool header_printed = false;
    if (!header_printed) {
        header_printed = true;
        std::printf("\n%-26s %-4s %-18s %6s %12s %9s %8s %6s  %s\n", "operation", "prec",
                    "category", "cases", "worst err", "err/eps", "allowed", "fails", "worst case");
    }
    for (const auto& [prec, cats] : table) {
        const real e = prec == "f32" ? eps<float>() : eps<double>();
        for (const auto& [cat, st] : cats) {
            std::printf("%-26s %-4s %-18s %6zu %12.3Le %9.2Lf %8zu %6zu  cases.txt:%zu\n",
                        op.c_str(), prec.c_str(), cat.c_str(), st.n, st.worst, st.worst / e,
                        st.allowed, st.fails, st.worst_lineno);
        }
    }
    std::fflush(stdout);
}

void run_op(const std::string& op) {
    REQUIRE_MESSAGE(data().error.empty(), data().error);
    Table table;
    run_precision<double>(op, "f64", table["f64"]);
    run_precision<float>(op, "f32", table["f32"]);
    CHECK_MESSAGE(!table["f64"].empty(), "no f64 reference cases for " << op);
    CHECK_MESSAGE(!table["f32"].empty(), "no f32 reference cases for " << op);
    report(op, table);
}

}  // namespace

TEST_CASE(
    "the reference data file is complete: every operation, both precisions, hard categories") {
    REQUIRE_MESSAGE(data().error.empty(), data().error);
    std::map<std::pair<std::string, std::string>, std::size_t> n;
    std::map<std::string, std::size_t> per_cat;
    for (const Case& c : data().cases) {
        ++n[{c.op, c.prec}];
        ++per_cat[c.cat];
    }
    for (const auto& kv : arities()) {
        const std::string& op = kv.first;
        for (const char* prec : {"f32", "f64"}) {
            CAPTURE(op);
            CAPTURE(prec);
            CHECK(n[{op, prec}] >= 150);
        }
    }
    for (const char* cat : {"random", "identity", "pure_rotation", "pure_translation", "large_t",
                            "angle1e-12", "angle1e-3", "near_pi", "near_2pi", "rel1e-12", "rel1e-3",
                            "near_pi_pos", "near_pi_neg", "antipodal", "dot_zero"}) {
        CAPTURE(cat);
        CHECK(per_cat[cat] > 0);
    }
}

TEST_CASE("from_rotation_translation matches the 80-digit reference on every category") {
    run_op("from_rotation_translation");
}
TEST_CASE("rotation matches the 80-digit reference on every category") { run_op("rotation"); }
TEST_CASE("translation matches the 80-digit reference on every category") { run_op("translation"); }
TEST_CASE("transform_point matches the 80-digit reference on every category") {
    run_op("transform_point");
}
TEST_CASE("transform_vector matches the 80-digit reference on every category") {
    run_op("transform_vector");
}
TEST_CASE("the dual quaternion product matches the 80-digit reference on every category") {
    run_op("product");
}
TEST_CASE("inverse matches the 80-digit reference on unit and non-unit input") {
    run_op("inverse");
}
TEST_CASE("normalize matches the 80-digit reference on non-unit input, r.d != 0 included") {
    run_op("normalize");
}
TEST_CASE("the dual-number norm matches the 80-digit reference") { run_op("norm"); }
TEST_CASE("to_matrix matches the 80-digit reference on every category") { run_op("to_matrix"); }
TEST_CASE("from_matrix matches the 80-digit reference on every category, scaled blocks included") {
    run_op("from_matrix");
}
TEST_CASE("to_screw matches the 80-digit reference on every category") { run_op("to_screw"); }
TEST_CASE("from_screw matches the 80-digit reference on every category") { run_op("from_screw"); }
TEST_CASE("pow matches the 80-digit reference for every exponent, w < 0 and near 2 pi included") {
    run_op("pow");
}
TEST_CASE("log matches the 80-digit reference on every category") { run_op("log"); }
TEST_CASE("exp matches the 80-digit reference on every category") { run_op("exp"); }
TEST_CASE("seplerp matches the 80-digit reference on every category") { run_op("seplerp"); }
TEST_CASE("dlb matches the 80-digit reference on every category") { run_op("dlb"); }
TEST_CASE("sclerp matches the 80-digit reference on every category") { run_op("sclerp"); }
TEST_CASE("kenlerp matches the 80-digit reference for every beta on every category") {
    run_op("kenlerp");
}
