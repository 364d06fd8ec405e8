// Spike (README.md): xsimd 8.1 (Debian libxsimd-dev, header-only) against the library: the DLB
// kernel written on xsimd::batch (the formula of docs/math.md §2 and interpolation.hpp's
// dlb_blend, without the library's second pass and range fixups), and xsimd's own atan2 and
// sincos, at the architecture the flags give (xsimd::default_arch). Build: see run.sh.
#include <xsimd/xsimd.hpp>

#include "common.hpp"

namespace spike {

template <class T>
void xsimd_dlb(const Soa<T>& a, const Soa<T>& b, const T* t, Soa<T>& o) {
    using B = xsimd::batch<T>;
    constexpr std::size_t L = B::size;
    const auto ld = [](const std::vector<T>& v, std::size_t i) {
        return B::load_unaligned(v.data() + i);
    };
    for (std::size_t i = 0; i < n; i += L) {
        B ar[4], ad[4], br[4], bd[4];
        for (int k = 0; k < 4; ++k) {
            ar[k] = ld(a.c[k], i), ad[k] = ld(a.c[k + 4], i);
            br[k] = ld(b.c[k], i), bd[k] = ld(b.c[k + 4], i);
        }
        const B tt = B::load_unaligned(t + i);
        const B w = ar[0] * br[0] + ar[1] * br[1] + ar[2] * br[2] + ar[3] * br[3];
        const B ta = B(T(1)) - tt;
        const B tb = xsimd::select(w < B(T(0)), -tt, tt);
        B r[4], d[4];
        for (int k = 0; k < 4; ++k) r[k] = ta * ar[k] + tb * br[k], d[k] = ta * ad[k] + tb * bd[k];
        const B n2 = r[0] * r[0] + r[1] * r[1] + r[2] * r[2] + r[3] * r[3];
        const B inv = B(T(1)) / xsimd::sqrt(n2);
        const B kk = (r[0] * d[0] + r[1] * d[1] + r[2] * d[2] + r[3] * d[3]) / n2;
        for (int k = 0; k < 4; ++k) {
            (inv * r[k]).store_unaligned(o.c[k].data() + i);
            (inv * (d[k] - kk * r[k])).store_unaligned(o.c[k + 4].data() + i);
        }
    }
}

template <class T>
void run(const char* type) {
    Pairs<T> p;
    const double lib =
        median_ns([&] { dq::batch::dlb(p.a.in(), p.b.in(), p.t.data(), p.out.out(), n); });
    const double xs = median_ns([&] { xsimd_dlb(p.a, p.b, p.t.data(), p.out); });
    std::printf(
        "%-7s dlb: library %.2f ns, xsimd (%s, %zu lanes) %.2f ns, max %.1f eps from the library\n",
        type, lib, xsimd::default_arch::name(), xsimd::batch<T>::size, xs, p.worst_eps());
    using B = xsimd::batch<T>;
    MathArgs<T> m;
    const double ns_sc = median_ns([&] {
        for (std::size_t i = 0; i < n; i += B::size) {
            const auto r = xsimd::sincos(B::load_unaligned(m.x.data() + i));
            r.first.store_unaligned(m.o1.data() + i);
            r.second.store_unaligned(m.o2.data() + i);
        }
    });
    const double sin_u = m.sin_ulps(m.o1), cos_u = m.cos_ulps(m.o2);
    const double ns_at = median_ns([&] {
        for (std::size_t i = 0; i < n; i += B::size) {
            xsimd::atan2(B::load_unaligned(m.s.data() + i), B::load_unaligned(m.w.data() + i))
                .store_unaligned(m.o1.data() + i);
        }
    });
    std::printf(
        "%-7s xsimd     sincos %5.2f ns (sin %.2f, cos %.2f ulp)  atan2 %5.2f ns (%.2f ulp)\n",
        type, ns_sc, sin_u, cos_u, ns_at, m.atan2_ulps(m.o1));
    ours_math<T>(type);
}

}  // namespace spike

int main() {
    spike::run<float>("float");
    spike::run<double>("double");
}
