// Shared by the spike's library probes: component arrays of random unit pairs, a timer, the
// comparison with the library's batch::dlb, and the accuracy of atan2/sin/cos against long
// double.
#pragma once
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <limits>
#include <random>
#include <vector>

#include <dualquat/batch.hpp>

namespace spike {
namespace dq = dualquat;

constexpr std::size_t n = 4096;

template <class T>
struct Soa {
    std::vector<T> c[8];
    Soa() {
        for (auto& v : c) v.resize(n);
    }
    dq::batch::Components<const T> in() const {
        return {c[0].data(), c[1].data(), c[2].data(), c[3].data(),
                c[4].data(), c[5].data(), c[6].data(), c[7].data()};
    }
    dq::batch::Components<T> out() {
        return {c[0].data(), c[1].data(), c[2].data(), c[3].data(),
                c[4].data(), c[5].data(), c[6].data(), c[7].data()};
    }
};

struct Difference {
    std::size_t components;  // that differ at all
    double worst_eps;        // the largest difference, in eps (the components are O(1))
};
template <class T>
Difference difference(const Soa<T>& got, const Soa<T>& ref) {
    Difference d{0, 0};
    for (int k = 0; k < 8; ++k)
        for (std::size_t i = 0; i < n; ++i) {
            const double e = std::abs(double(got.c[k][i]) - double(ref.c[k][i]));
            d.components += e > 0;
            d.worst_eps = std::max(d.worst_eps, e / double(std::numeric_limits<T>::epsilon()));
        }
    return d;
}

template <class T>
struct Pairs {
    Soa<T> a, b, out, ref;
    std::vector<T> t = std::vector<T>(n);
    Pairs() {
        std::mt19937_64 g(7);
        std::uniform_real_distribution<double> u(-1, 1);
        const auto pose = [&](Soa<T>& s, std::size_t i) {
            dq::Vector3<double> axis{u(g), u(g), u(g)};
            axis = (1.0 / std::sqrt(dq::dot(axis, axis))) * axis;
            const dq::DualQuaternion<double> z = dq::from_rotation_translation(
                dq::from_axis_angle(axis, 3.0 * u(g)), dq::Vector3<double>{u(g), u(g), u(g)});
            const double v[8] = {z.real.w, z.real.x, z.real.y, z.real.z,
                                 z.dual.w, z.dual.x, z.dual.y, z.dual.z};
            for (int k = 0; k < 8; ++k) s.c[k][i] = static_cast<T>(v[k]);
        };
        for (std::size_t i = 0; i < n; ++i) {
            pose(a, i);
            pose(b, i);
            t[i] = static_cast<T>(u(g));
        }
        dq::batch::dlb(a.in(), b.in(), t.data(), ref.out(), n);
    }
    /// The largest difference of out to the library's batch::dlb, in eps.
    double worst_eps() const { return difference(out, ref).worst_eps; }
};

/// Median ns per element of f() over 7 samples of 200 calls on n elements.
template <class F>
double median_ns(const F& f) {
    double s[7];
    for (double& x : s) {
        const auto t0 = std::chrono::steady_clock::now();
        for (int it = 0; it < 200; ++it) f();
        x = std::chrono::duration<double, std::nano>(std::chrono::steady_clock::now() - t0)
                .count() /
            (200.0 * n);
    }
    std::sort(s, s + 7);
    return s[3];
}

/// Arguments for the transcendental checks: angles in [-pi, pi] (the screw angle's range) and
/// first-quadrant (sin, cos) pairs with magnitudes from 1e-6 to 1.
template <class T>
struct MathArgs {
    std::vector<T> x, s, w;
    std::vector<T> o1 = std::vector<T>(n), o2 = std::vector<T>(n);
    MathArgs() {
        std::mt19937_64 g(11);
        std::uniform_real_distribution<double> u(0, 1);
        for (std::size_t i = 0; i < n; ++i) {
            x.push_back(static_cast<T>((2 * u(g) - 1) * 3.141592653589793));
            const double a = 1.5707963267948966 * u(g), m = std::pow(10.0, -6 * u(g));
            s.push_back(static_cast<T>(m * std::sin(a)));
            w.push_back(static_cast<T>(m * std::cos(a)));
        }
    }
    /// Max error in ulps of the result's magnitude (at least 1/2 ulp of 1 near 0).
    template <class Ref>
    double worst_ulps(const std::vector<T>& got, const Ref& ref) const {
        double worst = 0;
        for (std::size_t i = 0; i < n; ++i) {
            const long double r = ref(i);
            const long double scale = std::max<long double>(std::fabs(r), 1e-30L);
            const long double ulp =
                scale * static_cast<long double>(std::numeric_limits<T>::epsilon());
            worst = std::max(worst, static_cast<double>(std::fabs(got[i] - r) / ulp));
        }
        return worst;
    }
    double atan2_ulps(const std::vector<T>& got) const {
        return worst_ulps(got, [&](std::size_t i) {
            return std::atan2(static_cast<long double>(s[i]), static_cast<long double>(w[i]));
        });
    }
    double sin_ulps(const std::vector<T>& got) const {
        return worst_ulps(got,
                          [&](std::size_t i) { return std::sin(static_cast<long double>(x[i])); });
    }
    double cos_ulps(const std::vector<T>& got) const {
        return worst_ulps(got,
                          [&](std::size_t i) { return std::cos(static_cast<long double>(x[i])); });
    }
};

/// The library's own kernels on the same arguments (packs of the build's width).
template <class T>
void ours_math(const char* type) {
    namespace dd = dq::detail;
    using V = dd::ShortLanes<T>;
    constexpr std::size_t L = dd::simd::lane_traits<V>::size;
    MathArgs<T> m;
    const double ns_sc = median_ns([&] {
        for (std::size_t i = 0; i < n; i += L) {
            const auto r = dd::sincos(dd::simd::load<V>(m.x.data() + i));
            dd::simd::store(m.o1.data() + i, r.sin);
            dd::simd::store(m.o2.data() + i, r.cos);
        }
    });
    const double sin_u = m.sin_ulps(m.o1), cos_u = m.cos_ulps(m.o2);
    const double ns_at = median_ns([&] {
        for (std::size_t i = 0; i < n; i += L) {
            dd::simd::store(m.o1.data() + i,
                            dd::atan2_first_quadrant(dd::simd::load<V>(m.s.data() + i),
                                                     dd::simd::load<V>(m.w.data() + i)));
        }
    });
    std::printf(
        "%-7s ours      sincos %5.2f ns (sin %.2f, cos %.2f ulp)  atan2 %5.2f ns (%.2f ulp)\n",
        type, ns_sc, sin_u, cos_u, ns_at, m.atan2_ulps(m.o1));
}

}  // namespace spike
