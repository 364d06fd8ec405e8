// Spike (README.md): Google Highway 1.0.3 (Debian libhwy-dev) against the library: the DLB kernel
// of xsimd_probe.cpp on Highway vectors, its Sin/Cos and Atan (1.0.3 has no Atan2: atan(s / w)
// for the first quadrant, the library's use), at Highway's static target and through its runtime
// dispatch (foreach_target.h re-includes this file per target; HWY_DYNAMIC_DISPATCH chooses with
// libhwy). Build: see run.sh (links -lhwy).
#include "common.hpp"

// foreach_target.h first (it re-includes this file per target), then the rest:
// clang-format off
#undef HWY_TARGET_INCLUDE
#define HWY_TARGET_INCLUDE "hwy_probe.cpp"
#include <hwy/foreach_target.h>  // IWYU pragma: keep
#include <hwy/highway.h>
#include <hwy/contrib/math/math-inl.h>
// clang-format on

HWY_BEFORE_NAMESPACE();
namespace spike {
namespace HWY_NAMESPACE {
namespace hn = hwy::HWY_NAMESPACE;

template <class T>
void DlbT(const T* const* a, const T* const* b, const T* t, T* const* o, std::size_t count) {
    const hn::ScalableTag<T> d;
    const std::size_t L = hn::Lanes(d);
    using V = hn::Vec<decltype(d)>;
    for (std::size_t i = 0; i < count; i += L) {
        V ar[4], ad[4], br[4], bd[4];
        for (int k = 0; k < 4; ++k) {
            ar[k] = hn::LoadU(d, a[k] + i), ad[k] = hn::LoadU(d, a[k + 4] + i);
            br[k] = hn::LoadU(d, b[k] + i), bd[k] = hn::LoadU(d, b[k + 4] + i);
        }
        const V tt = hn::LoadU(d, t + i);
        const V w = ar[0] * br[0] + ar[1] * br[1] + ar[2] * br[2] + ar[3] * br[3];
        const V ta = hn::Set(d, T(1)) - tt;
        const V tb = hn::IfThenElse(w < hn::Zero(d), hn::Neg(tt), tt);
        V r[4], dd[4];
        for (int k = 0; k < 4; ++k) r[k] = ta * ar[k] + tb * br[k], dd[k] = ta * ad[k] + tb * bd[k];
        const V n2 = r[0] * r[0] + r[1] * r[1] + r[2] * r[2] + r[3] * r[3];
        const V inv = hn::Set(d, T(1)) / hn::Sqrt(n2);
        const V kk = (r[0] * dd[0] + r[1] * dd[1] + r[2] * dd[2] + r[3] * dd[3]) / n2;
        for (int k = 0; k < 4; ++k) {
            hn::StoreU(inv * r[k], d, o[k] + i);
            hn::StoreU(inv * (dd[k] - kk * r[k]), d, o[k + 4] + i);
        }
    }
}
template <class T>
void SinCosT(const T* x, T* s, T* c, std::size_t count) {
    const hn::ScalableTag<T> d;
    for (std::size_t i = 0; i < count; i += hn::Lanes(d)) {
        const auto v = hn::LoadU(d, x + i);
        hn::StoreU(hn::Sin(d, v), d, s + i);
        hn::StoreU(hn::Cos(d, v), d, c + i);
    }
}
template <class T>
void AtanT(const T* s, const T* w, T* o, std::size_t count) {
    const hn::ScalableTag<T> d;
    for (std::size_t i = 0; i < count; i += hn::Lanes(d)) {
        hn::StoreU(hn::Atan(d, hn::LoadU(d, s + i) / hn::LoadU(d, w + i)), d, o + i);
    }
}
void DlbF(const float* const* a, const float* const* b, const float* t, float* const* o,
          std::size_t c) {
    DlbT(a, b, t, o, c);
}
void DlbD(const double* const* a, const double* const* b, const double* t, double* const* o,
          std::size_t c) {
    DlbT(a, b, t, o, c);
}
void SinCosF(const float* x, float* s, float* c, std::size_t k) { SinCosT(x, s, c, k); }
void SinCosD(const double* x, double* s, double* c, std::size_t k) { SinCosT(x, s, c, k); }
void AtanF(const float* s, const float* w, float* o, std::size_t k) { AtanT(s, w, o, k); }
void AtanD(const double* s, const double* w, double* o, std::size_t k) { AtanT(s, w, o, k); }
const char* TargetName() { return hwy::TargetName(HWY_TARGET); }
}  // namespace HWY_NAMESPACE
}  // namespace spike
HWY_AFTER_NAMESPACE();

#if HWY_ONCE
namespace spike {
HWY_EXPORT(DlbF);
HWY_EXPORT(DlbD);
HWY_EXPORT(SinCosF);
HWY_EXPORT(SinCosD);
HWY_EXPORT(AtanF);
HWY_EXPORT(AtanD);
HWY_EXPORT(TargetName);

/// NAME##F (float) or NAME##D (double) for the run's T, through Highway's dynamic or static dispatch.
#define SPIKE_HWY_CALL(NAME, ...)                           \
    do {                                                    \
        if constexpr (std::is_same_v<T, float>) {           \
            if (dynamic)                                    \
                HWY_DYNAMIC_DISPATCH(NAME##F)(__VA_ARGS__); \
            else                                            \
                HWY_STATIC_DISPATCH(NAME##F)(__VA_ARGS__);  \
        } else {                                            \
            if (dynamic)                                    \
                HWY_DYNAMIC_DISPATCH(NAME##D)(__VA_ARGS__); \
            else                                            \
                HWY_STATIC_DISPATCH(NAME##D)(__VA_ARGS__);  \
        }                                                   \
    } while (false)

template <class T>
void run(const char* type, bool dynamic) {
    Pairs<T> p;
    const T* a[8];
    const T* b[8];
    T* o[8];
    for (int k = 0; k < 8; ++k)
        a[k] = p.a.c[k].data(), b[k] = p.b.c[k].data(), o[k] = p.out.c[k].data();
    const auto dlb = [&] { SPIKE_HWY_CALL(Dlb, a, b, p.t.data(), o, n); };
    const double lib =
        median_ns([&] { dq::batch::dlb(p.a.in(), p.b.in(), p.t.data(), p.out.out(), n); });
    const double hw = median_ns(dlb);
    const char* target =
        dynamic ? HWY_DYNAMIC_DISPATCH(TargetName)() : HWY_STATIC_DISPATCH(TargetName)();
    std::printf(
        "%-7s dlb: library %.2f ns, highway %s (%s) %.2f ns, max %.1f eps from the library\n", type,
        lib, dynamic ? "dynamic" : "static", target, hw, p.worst_eps());
    MathArgs<T> m;
    const double ns_sc =
        median_ns([&] { SPIKE_HWY_CALL(SinCos, m.x.data(), m.o1.data(), m.o2.data(), n); });
    const double sin_u = m.sin_ulps(m.o1), cos_u = m.cos_ulps(m.o2);
    const double ns_at =
        median_ns([&] { SPIKE_HWY_CALL(Atan, m.s.data(), m.w.data(), m.o1.data(), n); });
    std::printf(
        "%-7s highway   sin+cos %5.2f ns (sin %.2f, cos %.2f ulp)  atan(s/w) %5.2f ns (%.2f ulp)\n",
        type, ns_sc, sin_u, cos_u, ns_at, m.atan2_ulps(m.o1));
}
}  // namespace spike

int main() {
    for (bool dynamic : {false, true}) {
        spike::run<float>("float", dynamic);
        spike::run<double>("double", dynamic);
    }
    spike::ours_math<float>("float");
    spike::ours_math<double>("double");
}
#endif
