/// @file
/// @brief The batch skinning kernels (<dualquat/skinning.hpp>): DQS, DQS with scaled bones
/// (two-phase) and LBS, against long-double matrix computations written here (never the
/// library), and their exact properties: one bone == transform_point bit for bit, negated bones
/// change nothing, permuted influences change nothing beyond rounding, every layout (strides,
/// index types, in place) gives the same bits.
///
/// Bars (the issue): positions within 8 eps of the reference relative to the skinned mesh's
/// bounding-box diagonal, normals (unit) within 8 eps absolute.

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

#include <doctest/doctest.h>

#include <dualquat/dualquat.hpp>
#include <dualquat/skinning.hpp>

#include "support/skin_outputs.hpp"
#include "support/test_support.hpp"

namespace {

namespace dq = ::dualquat;
namespace db = ::dualquat::batch;
namespace ref = dualquat_test::ref;
using dualquat_test::is_float_v;
using dualquat_test::pose_with_relative_angle;
using dualquat_test::random_pose;
using dualquat_test::random_unit_quat;
using dualquat_test::real;
using dualquat_test::Rng;
using dualquat_test::worst;
using dualquat_test::skin::at;
using dualquat_test::skin::eps;
using dualquat_test::skin::exact_arithmetic;
using dualquat_test::skin::same_bits;
using dualquat_test::skin::same_outputs;
using dualquat_test::skin::within_eps;

template <class T>
bool same_vector(const dq::Vector3<T>& a, const dq::Vector3<T>& b) {
    if (exact_arithmetic) return a == b;
    return within_eps<T>(ref::of(a), ref::of(b), 4);
}

/// A generated mesh: positions in [-1, 1]^3, unit normals, k influences per vertex with weights
/// summing to 1 (rounded), indices into a palette of `bones`.
template <class T>
struct Mesh {
    std::size_t n = 0, k = 0;
    std::vector<T> pos, nrm, tan, w;
    std::vector<std::uint32_t> idx;
};

template <class T>
Mesh<T> make_mesh(Rng& rng, std::size_t n, std::size_t k, std::size_t bones) {
    Mesh<T> m;
    m.n = n;
    m.k = k;
    for (std::size_t i = 0; i < n; ++i) {
        const ref::Vec p = dualquat_test::random_vector(rng, 1.0);
        const ref::Vec d = dualquat_test::random_direction(rng);
        const ref::Vec t = dualquat_test::random_direction(rng);
        for (const real c : {p.x, p.y, p.z}) m.pos.push_back(static_cast<T>(c));
        for (const real c : {d.x, d.y, d.z}) m.nrm.push_back(static_cast<T>(c));
        for (const real c : {t.x, t.y, t.z}) m.tan.push_back(static_cast<T>(c));
        real sum = 0;
        std::vector<real> w(k);
        for (auto& x : w) {
            x = static_cast<real>(rng.uniform01()) + 0.01L;
            sum += x;
        }
        for (std::size_t j = 0; j < k; ++j) {
            m.w.push_back(static_cast<T>(w[j] / sum));
            m.idx.push_back(
                static_cast<std::uint32_t>(rng.uniform01() * static_cast<double>(bones)));
        }
    }
    return m;
}

/// A palette: bone 0 random, the others within `spread` rad of it, translations up to 1.
template <class T>
std::vector<dq::DualQuaternion<T>> make_palette(Rng& rng, std::size_t bones, double spread) {
    std::vector<dq::DualQuaternion<T>> p;
    const auto base = random_pose<T>(rng, 1.0);
    p.push_back(base);
    for (std::size_t b = 1; b < bones; ++b) {
        p.push_back(pose_with_relative_angle<T>(rng, base, rng.uniform(0.0, spread), 1.0));
    }
    return p;
}

template <class T, class I = std::uint32_t>
struct Packed {
    std::vector<I> idx;
    db::Influences<I, T> inf;
    explicit Packed(const Mesh<T>& m)
        : idx(m.idx.begin(), m.idx.end()),
          inf{idx.data(), m.k * sizeof(I), m.w.data(), m.k * sizeof(T), m.k} {}
};

template <class T>
struct Out {
    std::vector<T> pos, nrm, tan;
    explicit Out(std::size_t n) : pos(3 * n), nrm(3 * n), tan(3 * n) {}
    db::SkinOutput<T> streams() {
        return {
            {pos.data(), 3 * sizeof(T)}, {nrm.data(), 3 * sizeof(T)}, {tan.data(), 3 * sizeof(T)}};
    }
};

template <class T>
db::SkinInput<T> input(const Mesh<T>& m) {
    return {{m.pos.data(), 3 * sizeof(T)},
            {m.nrm.data(), 3 * sizeof(T)},
            {m.tan.data(), 3 * sizeof(T)}};
}

// ---- the long-double references: the vertex's blend, then a 3x4 matrix applied to x.

struct RefM {
    real a[3][3];
    real t[3];
};
ref::Vec apply(const RefM& m, ref::Vec x, bool with_t = true) {
    const real v[3] = {x.x, x.y, x.z};
    real o[3];
    for (int i = 0; i < 3; ++i) {
        o[i] = m.a[i][0] * v[0] + m.a[i][1] * v[1] + m.a[i][2] * v[2] + (with_t ? m.t[i] : 0);
    }
    return {o[0], o[1], o[2]};
}
/// [R | t] of a dual quaternion b with |b_r| != 1, as normalize(b) means it: R of b_r / |b_r|,
/// t = vec(2 b_d b_r^*) / |b_r|^2.
RefM matrix_of(const ref::Dq& b) {
    const ref::Quat r = b.r;
    const real n2 = r.w * r.w + r.x * r.x + r.y * r.y + r.z * r.z;
    const real w = r.w, x = r.x, y = r.y, z = r.z;
    RefM m{};
    m.a[0][0] = (w * w + x * x - y * y - z * z) / n2;
    m.a[0][1] = 2 * (x * y - w * z) / n2;
    m.a[0][2] = 2 * (x * z + w * y) / n2;
    m.a[1][0] = 2 * (x * y + w * z) / n2;
    m.a[1][1] = (w * w - x * x + y * y - z * z) / n2;
    m.a[1][2] = 2 * (y * z - w * x) / n2;
    m.a[2][0] = 2 * (x * z - w * y) / n2;
    m.a[2][1] = 2 * (y * z + w * x) / n2;
    m.a[2][2] = (w * w - x * x - y * y + z * z) / n2;
    const ref::Vec t = (2 / n2) * ref::vec(b.d * ref::conj(r));
    m.t[0] = t.x;
    m.t[1] = t.y;
    m.t[2] = t.z;
    return m;
}

template <class T>
ref::Dq ref_blend(const std::vector<dq::DualQuaternion<T>>& pal, const Mesh<T>& m, std::size_t i) {
    std::size_t piv = 0;
    for (std::size_t j = 1; j < m.k; ++j) {
        if (m.w[i * m.k + j] > m.w[i * m.k + piv]) piv = j;
    }
    const ref::Quat rp = ref::of(pal[m.idx[i * m.k + piv]].real);
    ref::Dq b{{0, 0, 0, 0}, {0, 0, 0, 0}};
    for (std::size_t j = 0; j < m.k; ++j) {
        const ref::Dq z = ref::of(pal[m.idx[i * m.k + j]]);
        const real c = z.r.w * rp.w + z.r.x * rp.x + z.r.y * rp.y + z.r.z * rp.z;
        const real s = (c < 0 ? -1 : 1) * static_cast<real>(m.w[i * m.k + j]);
        b = {b.r + s * z.r, b.d + s * z.d};
    }
    return b;
}

real bbox_diagonal(const std::vector<ref::Vec>& p) {
    ref::Vec lo = p[0], hi = p[0];
    for (const auto& x : p) {
        lo = {std::min(lo.x, x.x), std::min(lo.y, x.y), std::min(lo.z, x.z)};
        hi = {std::max(hi.x, x.x), std::max(hi.y, x.y), std::max(hi.z, x.z)};
    }
    return ref::norm(hi - lo);
}

ref::Vec unit(ref::Vec v) { return (1 / ref::norm(v)) * v; }

/// Worst position error relative to the expected mesh's bbox diagonal, and worst normal error.
template <class T>
std::pair<real, real> errors(const std::vector<ref::Vec>& ep, const std::vector<ref::Vec>& en,
                             const Out<T>& got) {
    const real diag = bbox_diagonal(ep);
    real ep_worst = 0, en_worst = 0;
    for (std::size_t i = 0; i < ep.size(); ++i) {
        ep_worst = worst(ep_worst, ref::norm(at(got.pos, i) - ep[i]) / diag);
        if (!en.empty()) en_worst = worst(en_worst, ref::norm(at(got.nrm, i) - en[i]));
    }
    return {ep_worst, en_worst};
}

template <class T>
db::Matrix3x4<T> to_3x4(const dq::DualQuaternion<T>& z) {
    const std::array<T, 16> m = dq::to_matrix(z);
    return {m[0], m[4], m[8], m[12], m[1], m[5], m[9], m[13], m[2], m[6], m[10], m[14]};
}

}  // namespace

TEST_SUITE("skinning") {
    TEST_CASE_TEMPLATE("skin_dq matches a long-double matrix reference within 8 eps, k = 1..8", T,
                       float, double) {
        Rng rng{2401};
        for (std::size_t k = 1; k <= 8; ++k) {
            for (const double spread : {1e-6, 0.5, 1.5, 3.0}) {
                CAPTURE(k);
                CAPTURE(spread);
                const auto pal = make_palette<T>(rng, 20, spread);
                const Mesh<T> m = make_mesh<T>(rng, 500, k, pal.size());
                Packed<T> p(m);
                Out<T> out(m.n);
                db::skin_dq(pal.data(), p.inf, input(m), out.streams(), pal.size(), m.n);
                std::vector<ref::Vec> ep, en;
                for (std::size_t i = 0; i < m.n; ++i) {
                    const RefM r = matrix_of(ref_blend(pal, m, i));
                    ep.push_back(apply(r, at(m.pos, i)));
                    en.push_back(apply(r, at(m.nrm, i), false));
                }
                const auto [e_pos, e_nrm] = errors(ep, en, out);
                CHECK(e_pos <= 8 * eps<T>());
                CHECK(e_nrm <= 8 * eps<T>());
                real& slot = dualquat_test::worst_error<T>("skin_dq position / bbox diagonal");
                slot = worst(slot, e_pos);
                real& slot_n = dualquat_test::worst_error<T>("skin_dq normal");
                slot_n = worst(slot_n, e_nrm);
            }
        }
    }

    TEST_CASE_TEMPLATE("skin_dq: all weight on one bone is transform_point, bit for bit", T, float,
                       double) {
        Rng rng{2402};
        const auto pal = make_palette<T>(rng, 30, 3.0);
        for (std::size_t k : {1u, 4u, 8u}) {
            CAPTURE(k);
            Mesh<T> m = make_mesh<T>(rng, 300, k, pal.size());
            // One bone, with a weight other than 1 (the blend's normalization would change its
            // bits); every fifth vertex keeps its blend, so that blocks of lanes mix both kinds.
            const auto rigid = [](std::size_t i) { return i % 5 != 4; };
            for (std::size_t i = 0; i < m.n; ++i) {
                if (!rigid(i)) continue;
                for (std::size_t j = 0; j < k; ++j) m.w[i * k + j] = T(0);
                m.w[i * k + i % k] = T(0.25) + T(0.5) * T(i % 3);
            }
            Packed<T> p(m);
            Out<T> out(m.n);
            db::skin_dq(pal.data(), p.inf, input(m), out.streams(), pal.size(), m.n);
            for (std::size_t i = 0; i < m.n; ++i) {
                if (!rigid(i) && k > 1) continue;
                CAPTURE(i);
                const auto& bone = pal[m.idx[i * k + i % k]];
                const dq::Vector3<T> x{m.pos[3 * i], m.pos[3 * i + 1], m.pos[3 * i + 2]};
                const dq::Vector3<T> nv{m.nrm[3 * i], m.nrm[3 * i + 1], m.nrm[3 * i + 2]};
                const dq::Vector3<T> e = dq::transform_point(bone, x);
                const dq::Vector3<T> en = dq::transform_vector(bone, nv);
                const dq::Vector3<T> g{out.pos[3 * i], out.pos[3 * i + 1], out.pos[3 * i + 2]};
                const dq::Vector3<T> gn{out.nrm[3 * i], out.nrm[3 * i + 1], out.nrm[3 * i + 2]};
                CHECK(same_vector(g, e));
                CHECK(same_vector(gn, en));
            }
        }
    }

    TEST_CASE_TEMPLATE(
        "skin_dq and skin_dq_scaled: one effective bone (the other weights 0 or below rounding "
        "against it, the pivot any influence) is that bone's map, identity and pure "
        "translations too",
        T, float, double) {
        Rng rng{2411};
        auto pal = make_palette<T>(rng, 12, 3.0);
        const dq::DualQuaternion<T> identity = dq::DualQuaternion<T>::identity();
        pal.push_back(identity);
        pal.push_back(-identity);
        for (const T c : {T(1e6), T(-3), T(0.5)}) {
            pal.push_back(dq::from_translation(dq::Vector3<T>{c, T(0), -c}));
            pal.push_back(-pal.back());
        }
        std::vector<db::Matrix3x3<T>> scales;
        for (std::size_t b = 0; b < pal.size(); ++b) {
            const T e = static_cast<T>(rng.uniform(-0.2, 0.2));
            scales.push_back({T(1.21), e, T(0), e, T(0.9), T(0), T(0), T(0), T(1.1)});
        }
        for (std::size_t k : {2u, 4u, 8u}) {
            CAPTURE(k);
            Mesh<T> m = make_mesh<T>(rng, 301, k, pal.size());
            // Every third vertex keeps its blend (blocks of lanes mix both kinds); the others put
            // 0.75 on influence i % k and 0 or 0.75 2^-60 (which the sum rounds away) on the rest.
            const auto single = [](std::size_t i) { return i % 3 != 2; };
            for (std::size_t i = 0; i < m.n; ++i) {
                if (!single(i)) continue;
                for (std::size_t j = 0; j < k; ++j) {
                    m.w[i * k + j] = j == i % k ? T(0.75) : i % 3 == 0 ? T(0) : T(0.75 * 0x1p-60);
                }
                if (i % 4 == 0) m.idx[i * k + i % k] = static_cast<std::uint32_t>(12 + i % 8);
            }
            Packed<T> p(m);
            Out<T> out(m.n), scaled(m.n);
            db::skin_dq(pal.data(), p.inf, input(m), out.streams(), pal.size(), m.n);
            db::skin_dq_scaled(pal.data(), scales.data(), p.inf, input(m), scaled.streams(),
                               pal.size(), m.n);
            for (std::size_t i = 0; i < m.n; ++i) {
                if (!single(i)) continue;
                CAPTURE(i);
                const std::uint32_t b = m.idx[i * k + i % k];
                const dq::Vector3<T> x{m.pos[3 * i], m.pos[3 * i + 1], m.pos[3 * i + 2]};
                const dq::Vector3<T> nv{m.nrm[3 * i], m.nrm[3 * i + 1], m.nrm[3 * i + 2]};
                const dq::Vector3<T> g{out.pos[3 * i], out.pos[3 * i + 1], out.pos[3 * i + 2]};
                const dq::Vector3<T> gn{out.nrm[3 * i], out.nrm[3 * i + 1], out.nrm[3 * i + 2]};
                CHECK(same_vector(g, dq::transform_point(pal[b], x)));
                CHECK(same_vector(gn, dq::transform_vector(pal[b], nv)));
                // The two-phase kernel: Q_j (S_j x), S_j applied as it is (its column-major
                // elements), no blend rounding.
                const auto& s = scales[b];
                const dq::Vector3<T> sx{s[0] * x.x + s[3] * x.y + s[6] * x.z,
                                        s[1] * x.x + s[4] * x.y + s[7] * x.z,
                                        s[2] * x.x + s[5] * x.y + s[8] * x.z};
                const dq::Vector3<T> gs{scaled.pos[3 * i], scaled.pos[3 * i + 1],
                                        scaled.pos[3 * i + 2]};
                CHECK(same_vector(gs, dq::transform_point(pal[b], sx)));
            }
        }
    }

    TEST_CASE_TEMPLATE("skin_dq: negating any bone changes no output bit", T, float, double) {
        Rng rng{2403};
        auto pal = make_palette<T>(rng, 16, 2.5);
        const Mesh<T> m = make_mesh<T>(rng, 400, 4, pal.size());
        Packed<T> p(m);
        Out<T> a(m.n), b(m.n);
        db::skin_dq(pal.data(), p.inf, input(m), a.streams(), pal.size(), m.n);
        for (std::size_t j = 0; j < pal.size(); j += 2) pal[j] = -pal[j];
        db::skin_dq(pal.data(), p.inf, input(m), b.streams(), pal.size(), m.n);
        CHECK(same_bits(a.pos, b.pos));
        CHECK(same_bits(a.nrm, b.nrm));
        CHECK(same_bits(a.tan, b.tan));
    }

    TEST_CASE_TEMPLATE("skin_dq: permuting a vertex's influences changes nothing beyond rounding",
                       T, float, double) {
        Rng rng{2404};
        const auto pal = make_palette<T>(rng, 16, 1.5);
        for (std::size_t k : {2u, 4u, 8u}) {
            CAPTURE(k);
            const Mesh<T> m = make_mesh<T>(rng, 400, k, pal.size());
            Mesh<T> r = m;
            for (std::size_t i = 0; i < m.n; ++i) {
                for (std::size_t j = 0; j < k; ++j) {  // reversed order
                    r.w[i * k + j] = m.w[i * k + k - 1 - j];
                    r.idx[i * k + j] = m.idx[i * k + k - 1 - j];
                }
            }
            Packed<T> pm(m), pr(r);
            Out<T> a(m.n), b(m.n);
            db::skin_dq(pal.data(), pm.inf, input(m), a.streams(), pal.size(), m.n);
            db::skin_dq(pal.data(), pr.inf, input(r), b.streams(), pal.size(), m.n);
            std::vector<ref::Vec> ep, en;
            for (std::size_t i = 0; i < m.n; ++i) {
                ep.push_back(at(a.pos, i));
                en.push_back(at(a.nrm, i));
            }
            const auto [e_pos, e_nrm] = errors(ep, en, b);
            CHECK(e_pos <= 8 * eps<T>());
            CHECK(e_nrm <= 8 * eps<T>());
        }
    }

    TEST_CASE_TEMPLATE("skinning reads every layout: strides, index types, in place", T, float,
                       double) {
        Rng rng{2405};
        const auto pal = make_palette<T>(rng, 40, 1.5);
        const Mesh<T> m = make_mesh<T>(rng, 257, 4, pal.size());
        Packed<T> p(m);
        Out<T> ref_out(m.n);
        db::skin_dq(pal.data(), p.inf, input(m), ref_out.streams(), pal.size(), m.n);

        SUBCASE("uint8 and uint16 indices") {
            Packed<T, std::uint8_t> p8(m);
            Packed<T, std::uint16_t> p16(m);
            Out<T> a(m.n), b(m.n);
            db::skin_dq(pal.data(), p8.inf, input(m), a.streams(), pal.size(), m.n);
            db::skin_dq(pal.data(), p16.inf, input(m), b.streams(), pal.size(), m.n);
            CHECK(same_outputs(a.pos, ref_out.pos));
            CHECK(same_outputs(b.nrm, ref_out.nrm));
        }
        SUBCASE(
            "one interleaved vertex buffer (glTF: position, normal, tangent xyzw, joints, "
            "weights)") {
            struct Vertex {
                T p[3], n[3], t[4];
                std::uint8_t j[4];
                T w[4];
            };
            std::vector<Vertex> v(m.n);
            for (std::size_t i = 0; i < m.n; ++i) {
                for (int c = 0; c < 3; ++c) {
                    v[i].p[c] = m.pos[3 * i + std::size_t(c)];
                    v[i].n[c] = m.nrm[3 * i + std::size_t(c)];
                    v[i].t[c] = m.tan[3 * i + std::size_t(c)];
                }
                v[i].t[3] = T(-1);
                for (std::size_t j = 0; j < 4; ++j) {
                    v[i].j[j] = static_cast<std::uint8_t>(m.idx[4 * i + j]);
                    v[i].w[j] = m.w[4 * i + j];
                }
            }
            const std::size_t s = sizeof(Vertex);
            const db::Influences<std::uint8_t, T> inf{v[0].j, s, v[0].w, s, 4};
            // In place: the outputs are the inputs.
            const db::SkinInput<T> in{{v[0].p, s}, {v[0].n, s}, {v[0].t, s}};
            const db::SkinOutput<T> out{{v[0].p, s}, {v[0].n, s}, {v[0].t, s}};
            db::skin_dq(pal.data(), inf, in, out, pal.size(), m.n);
            Out<T> got(m.n);
            bool handedness_kept = true;
            for (std::size_t i = 0; i < m.n; ++i) {
                for (std::size_t c = 0; c < 3; ++c) {
                    got.pos[3 * i + c] = v[i].p[c];
                    got.nrm[3 * i + c] = v[i].n[c];
                    got.tan[3 * i + c] = v[i].t[c];
                }
                handedness_kept = handedness_kept && v[i].t[3] == T(-1);  // not touched
            }
            CHECK(same_outputs(got.pos, ref_out.pos));
            CHECK(same_outputs(got.nrm, ref_out.nrm));
            CHECK(same_outputs(got.tan, ref_out.tan));
            CHECK(handedness_kept);
        }
        SUBCASE("absent normals and tangents are neither read nor written") {
            Out<T> a(m.n);
            std::fill(a.nrm.begin(), a.nrm.end(), T(7));
            db::SkinInput<T> in = input(m);
            in.normals = {};
            db::skin_dq(pal.data(), p.inf, in, a.streams(), pal.size(), m.n);
            CHECK(same_outputs(a.pos, ref_out.pos));
            CHECK(same_outputs(a.tan, ref_out.tan));
            CHECK(std::all_of(a.nrm.begin(), a.nrm.end(), [](T x) { return x == T(7); }));
        }
    }

    TEST_CASE_TEMPLATE("skin_lbs matches the long-double blended matrix, 3x4 and 4x4 alike", T,
                       float, double) {
        Rng rng{2406};
        for (std::size_t k = 1; k <= 8; ++k) {
            CAPTURE(k);
            const auto pal = make_palette<T>(rng, 20, 1.5);
            std::vector<db::Matrix3x4<T>> m34;
            std::vector<std::array<T, 16>> m44;
            for (const auto& z : pal) {
                m34.push_back(to_3x4(z));
                m44.push_back(dq::to_matrix(z));
            }
            const Mesh<T> m = make_mesh<T>(rng, 300, k, pal.size());
            Packed<T> p(m);
            Out<T> a(m.n), b(m.n);
            db::skin_lbs(m34.data(), p.inf, input(m), a.streams(), pal.size(), m.n);
            db::skin_lbs(m44.data(), p.inf, input(m), b.streams(), pal.size(), m.n);
            std::vector<ref::Vec> ep, en;
            for (std::size_t i = 0; i < m.n; ++i) {
                RefM r{};
                for (std::size_t j = 0; j < k; ++j) {
                    const db::Matrix3x4<T>& mj = m34[m.idx[i * k + j]];
                    const real w = static_cast<real>(m.w[i * k + j]);
                    for (int row = 0; row < 3; ++row) {
                        for (int c = 0; c < 3; ++c)
                            r.a[row][c] += w * static_cast<real>(mj[std::size_t(4 * row + c)]);
                        r.t[row] += w * static_cast<real>(mj[std::size_t(4 * row + 3)]);
                    }
                }
                ep.push_back(apply(r, at(m.pos, i)));
                en.push_back(apply(r, at(m.nrm, i), false));
            }
            for (const Out<T>* o : {&a, &b}) {
                const auto [e_pos, e_nrm] = errors(ep, en, *o);
                CHECK(e_pos <= 8 * eps<T>());
                CHECK(e_nrm <= 8 * eps<T>());
            }
        }
    }

    TEST_CASE_TEMPLATE(
        "every vertex of a mesh gets the bits of that vertex skinned alone: the SIMD blocks and "
        "the one-vertex path run the same formulas (DQS, two-phase DQS, LBS 3x4 = 4x4)",
        T, float, double) {
        Rng rng{2410};
        const auto pal = make_palette<T>(rng, 24, 2.5);
        std::vector<db::Matrix3x3<T>> scales;
        std::vector<db::Matrix3x4<T>> m34;
        std::vector<std::array<T, 16>> m44;
        for (std::size_t b = 0; b < pal.size(); ++b) {
            // A symmetric positive definite scale/shear (diagonally dominant), a different one
            // per bone.
            const T e = static_cast<T>(rng.uniform(-0.2, 0.2));
            scales.push_back({T(1.21), e, T(0), e, static_cast<T>(rng.uniform(0.8, 1.3)), T(0),
                              T(0), T(0), static_cast<T>(rng.uniform(0.8, 1.3))});
            m34.push_back(to_3x4(pal[b]));
            m44.push_back(dq::to_matrix(pal[b]));
        }
        // 8 vertices a block with AVX, 4 with SSE: 37 vertices leave a tail either way.
        for (std::size_t k = 1; k <= 8; ++k) {
            CAPTURE(k);
            Mesh<T> m = make_mesh<T>(rng, 37, k, pal.size());
            for (std::size_t i = 0; i < m.n; i += 5) {  // some vertices on one bone
                for (std::size_t j = 0; j < k; ++j) m.w[i * k + j] = T(j == (i / 5) % k ? 1 : 0);
            }
            const Packed<T> p(m);
            const auto run = [&](int kernel, const db::Influences<std::uint32_t, T>& inf,
                                 const db::SkinInput<T>& in, const db::SkinOutput<T>& out,
                                 std::size_t n) {
                switch (kernel) {
                    case 0:
                        db::skin_dq(pal.data(), inf, in, out, pal.size(), n);
                        break;
                    case 1:
                        db::skin_dq_scaled(pal.data(), scales.data(), inf, in, out, pal.size(), n);
                        break;
                    case 2:
                        db::skin_lbs(m34.data(), inf, in, out, pal.size(), n);
                        break;
                    default:
                        db::skin_lbs(m44.data(), inf, in, out, pal.size(), n);
                        break;
                }
            };
            std::vector<Out<T>> whole;
            for (int kernel = 0; kernel < 4; ++kernel) {
                CAPTURE(kernel);
                whole.emplace_back(m.n);
                run(kernel, p.inf, input(m), whole.back().streams(), m.n);
                Out<T> alone(m.n);
                for (std::size_t i = 0; i < m.n; ++i) {
                    const db::Influences<std::uint32_t, T> inf{
                        p.idx.data() + i * k, p.inf.index_stride, m.w.data() + i * k,
                        p.inf.weight_stride, k};
                    const db::SkinInput<T> in{
                        {m.pos.data() + 3 * i}, {m.nrm.data() + 3 * i}, {m.tan.data() + 3 * i}};
                    const db::SkinOutput<T> out{{alone.pos.data() + 3 * i},
                                                {alone.nrm.data() + 3 * i},
                                                {alone.tan.data() + 3 * i}};
                    run(kernel, inf, in, out, 1);
                }
                CHECK(same_outputs(whole.back().pos, alone.pos));
                CHECK(same_outputs(whole.back().nrm, alone.nrm));
                CHECK(same_outputs(whole.back().tan, alone.tan));
            }
            CHECK(same_outputs(whole[2].pos, whole[3].pos));  // 3x4 and 4x4 palettes
            CHECK(same_outputs(whole[2].nrm, whole[3].nrm));
        }
    }

    TEST_CASE_TEMPLATE("skin_dq_scaled: the two-phase blend of scaled bones", T, float, double) {
        Rng rng{2407};
        const auto pal = make_palette<T>(rng, 12, 1.5);
        // Each bone matrix M_j = Q_j S_j with a non-uniform scale along a random frame (S
        // symmetric positive definite), formed in long double.
        std::vector<std::array<T, 16>> mats;
        std::vector<db::Matrix3x3<T>> scales;
        std::vector<RefM> ref_s;
        for (std::size_t b = 0; b < pal.size(); ++b) {
            const ref::Quat f = random_unit_quat(rng);
            const real d[3] = {static_cast<real>(rng.uniform(0.8, 1.3)),
                               static_cast<real>(rng.uniform(0.8, 1.3)), 1.21L};
            const RefM fr = matrix_of({f, {0, 0, 0, 0}});
            RefM s{};
            for (int i = 0; i < 3; ++i)
                for (int j = 0; j < 3; ++j)
                    for (int l = 0; l < 3; ++l) s.a[i][j] += fr.a[i][l] * d[l] * fr.a[j][l];
            ref_s.push_back(s);
            db::Matrix3x3<T> st;
            for (int i = 0; i < 3; ++i)
                for (int j = 0; j < 3; ++j) st[std::size_t(3 * j + i)] = static_cast<T>(s.a[i][j]);
            scales.push_back(st);
            const RefM q = matrix_of(ref::of(pal[b]));
            std::array<T, 16> mm{};
            for (int i = 0; i < 3; ++i) {
                for (int j = 0; j < 3; ++j) {
                    real e = 0;
                    for (int l = 0; l < 3; ++l)
                        e += q.a[i][l] * static_cast<real>(st[std::size_t(3 * j + l)]);
                    mm[std::size_t(4 * j + i)] = static_cast<T>(e);
                }
                mm[std::size_t(12 + i)] = static_cast<T>(q.t[i]);
            }
            mm[15] = T(1);
            mats.push_back(mm);
        }
        const Mesh<T> m = make_mesh<T>(rng, 400, 4, pal.size());
        Packed<T> p(m);

        SUBCASE("against the long-double two-phase formula") {
            Out<T> out(m.n);
            db::skin_dq_scaled(pal.data(), scales.data(), p.inf, input(m), out.streams(),
                               pal.size(), m.n);
            std::vector<ref::Vec> ep, en;
            for (std::size_t i = 0; i < m.n; ++i) {
                RefM s{};
                real total = 0;
                for (std::size_t j = 0; j < 4; ++j) total += static_cast<real>(m.w[i * 4 + j]);
                for (std::size_t j = 0; j < 4; ++j) {
                    const db::Matrix3x3<T>& sj = scales[m.idx[i * 4 + j]];
                    for (int r = 0; r < 3; ++r)
                        for (int c = 0; c < 3; ++c)
                            s.a[r][c] += static_cast<real>(m.w[i * 4 + j]) / total *
                                         static_cast<real>(sj[std::size_t(3 * c + r)]);
                }
                const RefM q = matrix_of(ref_blend(pal, m, i));
                ep.push_back(apply(q, apply(s, at(m.pos, i), false)));
                // cof(S) n = det(S) S^-T n, normalized: S^-T n by the inverse in long double.
                const real(&a)[3][3] = s.a;
                const real det = a[0][0] * (a[1][1] * a[2][2] - a[1][2] * a[2][1]) -
                                 a[0][1] * (a[1][0] * a[2][2] - a[1][2] * a[2][0]) +
                                 a[0][2] * (a[1][0] * a[2][1] - a[1][1] * a[2][0]);
                RefM cof{};
                for (int r = 0; r < 3; ++r) {
                    for (int c = 0; c < 3; ++c) {
                        const int r1 = (r + 1) % 3, r2 = (r + 2) % 3, c1 = (c + 1) % 3,
                                  c2 = (c + 2) % 3;
                        cof.a[r][c] = a[r1][c1] * a[r2][c2] - a[r1][c2] * a[r2][c1];
                    }
                }
                CHECK(det > 0);
                en.push_back(apply(q, unit(apply(cof, at(m.nrm, i), false)), false));
            }
            const auto [e_pos, e_nrm] = errors(ep, en, out);
            CHECK(e_pos <= 8 * eps<T>());
            CHECK(e_nrm <= 8 * eps<T>());
        }
        SUBCASE("with S_j = I it is skin_dq to rounding") {
            std::vector<db::Matrix3x3<T>> id(
                pal.size(), {T(1), T(0), T(0), T(0), T(1), T(0), T(0), T(0), T(1)});
            Out<T> a(m.n), b(m.n);
            db::skin_dq_scaled(pal.data(), id.data(), p.inf, input(m), a.streams(), pal.size(),
                               m.n);
            db::skin_dq(pal.data(), p.inf, input(m), b.streams(), pal.size(), m.n);
            std::vector<ref::Vec> ep, en;
            for (std::size_t i = 0; i < m.n; ++i) {
                ep.push_back(at(b.pos, i));
                en.push_back(at(b.nrm, i));
            }
            const auto [e_pos, e_nrm] = errors(ep, en, a);
            CHECK(e_pos <= 8 * eps<T>());
            CHECK(e_nrm <= 8 * eps<T>());
        }
        SUBCASE("try_decompose_bone splits M = Q S") {
            for (std::size_t b = 0; b < mats.size(); ++b) {
                CAPTURE(b);
                const auto d = db::try_decompose_bone(mats[b]);
                REQUIRE(d.has_value());
                CHECK(d->rigid == dualquat_test::approx_pose(
                                      pal[b], T(64) * std::numeric_limits<T>::epsilon()));
                for (std::size_t e = 0; e < 9; ++e) {
                    CHECK(std::fabs(static_cast<real>(d->scale_shear[e]) -
                                    ref_s[b].a[e % 3][e / 3]) <= 64 * eps<T>());
                }
            }
            std::array<T, 16> reflect = dq::to_matrix(pal[0]);
            for (int i = 0; i < 3; ++i) reflect[std::size_t(i)] = -reflect[std::size_t(i)];
            CHECK_FALSE(db::try_decompose_bone(reflect).has_value());
            std::array<T, 16> nan_m = mats[0];
            nan_m[13] = std::numeric_limits<T>::quiet_NaN();
            CHECK_FALSE(db::try_decompose_bone(nan_m).has_value());
        }
    }

    TEST_CASE_TEMPLATE(
        "skinning preconditions, and try_check_influences for data from files (bad indices, "
        "negative weights, k; for NaN weights too)",
        T, float, double) {
        Rng rng{2408};
        const auto pal = make_palette<T>(rng, 4, 1.0);
        Mesh<T> m = make_mesh<T>(rng, 10, 4, pal.size());
        Packed<T> p(m);
        Out<T> out(m.n);
        CHECK(db::try_check_influences(p.inf, pal.size(), m.n).has_value());
        SUBCASE("k outside 1..8") {
            auto inf = p.inf;
            inf.k = 9;
            CHECK_THROWS_AS(db::skin_dq(pal.data(), inf, input(m), out.streams(), pal.size(), m.n),
                            std::logic_error);
            inf.k = 0;
            CHECK_THROWS_AS(db::skin_lbs(static_cast<const db::Matrix3x4<T>*>(nullptr), inf,
                                         input(m), out.streams(), pal.size(), 0),
                            std::logic_error);
            CHECK(db::try_check_influences(inf, pal.size(), m.n).error().find("k = 0") !=
                  std::string::npos);
        }
        SUBCASE("bone index outside the palette") {
            p.idx[4 * 7 + 2] = 4;
            CHECK_THROWS_AS(
                db::skin_dq(pal.data(), p.inf, input(m), out.streams(), pal.size(), m.n),
                std::logic_error);
            const auto e = db::try_check_influences(p.inf, pal.size(), m.n);
            CHECK_FALSE(e.has_value());
            CHECK(e.error().find("vertex 7, influence 2: bone index 4") != std::string::npos);
        }
        SUBCASE("negative, NaN and all-zero weights") {
            m.w[4 * 3 + 1] = T(-0.5);
            CHECK(db::try_check_influences(p.inf, pal.size(), m.n).error().find("vertex 3") !=
                  std::string::npos);
            m.w[4 * 3 + 1] = std::numeric_limits<T>::quiet_NaN();
            CHECK(db::try_check_influences(p.inf, pal.size(), m.n).error().find("vertex 3") !=
                  std::string::npos);
            for (std::size_t j = 0; j < 4; ++j) m.w[std::size_t{12} + j] = T(0);
            CHECK(db::try_check_influences(p.inf, pal.size(), m.n).error().find("all weights 0") !=
                  std::string::npos);
        }
    }
}
