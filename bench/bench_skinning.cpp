// Skinning: dualquat::batch::skin_dq (DQS) and skin_lbs (LBS, 3x4 palette) on a generated mesh
// (16384 vertices, 64 bones, 4 influences, positions + normals), against straightforward GLM
// loops of the same work in the same binary: glm::mat4 LBS (blend four mat4, multiply vec4s) and
// glm::dualquat DQS (sum with the hemisphere flip, glm::normalize, dq * vec3, real * vec3).
// One item = one skinned vertex (position and normal).
//
// Targets (the issue): DQS <= 1.3x our LBS; our LBS <= 0.5x GLM's mat4 LBS; DQS <= 1/3 of GLM's
// DQS. The rows "skin_dqs/dualquat" and "skin_dqs/dualquat_vs_glm" run the same kernel, one
// against each baseline. With Assimp (bench/CMakeLists.txt), also a real character's animation.

#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <vector>

#include <glm/glm.hpp>

#ifdef DUALQUAT_BENCH_HAVE_ASSIMP
#include "support/assimp_rig.hpp"
#endif

#include <dualquat/skinning.hpp>

#include "bench_common.hpp"
#include "skin_mesh.hpp"

namespace dqbench {
namespace {

namespace db = dualquat::batch;

constexpr std::size_t skin_vertices = 16384;
constexpr std::size_t skin_bones = 64;
constexpr std::size_t skin_k = 4;
constexpr int section_skinning = 40;

template <class T>
struct SkinScene : SkinMesh<T> {
    std::vector<glm::mat<4, 4, T, glm::defaultp>> mat4;
    std::vector<GlmDQ<T>> glm_dqs;
    std::vector<T> out_pos, out_nrm;
    using SkinMesh<T>::pos;
    using SkinMesh<T>::nrm;
    using SkinMesh<T>::w;
    using SkinMesh<T>::idx;
    using SkinMesh<T>::bones;
    using SkinMesh<T>::m34;

    SkinScene() : SkinMesh<T>(skin_vertices, skin_bones, skin_k) {
        for (const DQ<T>& z : bones) {
            const std::array<T, 16> m = dq::to_matrix(z);
            glm::mat<4, 4, T, glm::defaultp> g(T(1));
            for (int c = 0; c < 4; ++c) {
                for (int rr = 0; rr < 4; ++rr)
                    g[c][rr] = m[static_cast<std::size_t>(4 * c) + static_cast<std::size_t>(rr)];
            }
            mat4.push_back(g);
            GlmDQ<T> gd;
            gd.real = glm::qua<T, glm::defaultp>(z.real.w, z.real.x, z.real.y, z.real.z);
            gd.dual = glm::qua<T, glm::defaultp>(z.dual.w, z.dual.x, z.dual.y, z.dual.z);
            glm_dqs.push_back(gd);
        }
        out_pos.resize(pos.size());
        out_nrm.resize(nrm.size());
    }

    [[nodiscard]] db::Influences<std::uint16_t, T> influences() const {
        return {idx.data(), skin_k * sizeof(std::uint16_t), w.data(), skin_k * sizeof(T), skin_k};
    }
    [[nodiscard]] db::SkinInput<T> input() const { return {{pos.data()}, {nrm.data()}, {}}; }
    db::SkinOutput<T> output() { return {{out_pos.data()}, {out_nrm.data()}, {}}; }
};

template <class T>
SkinScene<T>& scene() {
    static SkinScene<T> s;
    return s;
}

template <class T>
void finish(benchmark::State& state, SkinScene<T>& s) {
    benchmark::DoNotOptimize(s.out_pos.data());
    benchmark::DoNotOptimize(s.out_nrm.data());
    benchmark::ClobberMemory();
    (void)state;
}

template <class T>
void BM_skin_dqs(benchmark::State& state) {
    SkinScene<T>& s = scene<T>();
    const auto inf = s.influences();
    for (auto _ : state) {
        db::skin_dq(s.bones.data(), inf, s.input(), s.output(), skin_bones, skin_vertices);
        finish(state, s);
    }
    state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(skin_vertices));
}

template <class T>
void BM_skin_lbs(benchmark::State& state) {
    SkinScene<T>& s = scene<T>();
    const auto inf = s.influences();
    for (auto _ : state) {
        db::skin_lbs(s.m34.data(), inf, s.input(), s.output(), skin_bones, skin_vertices);
        finish(state, s);
    }
    state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(skin_vertices));
}

// What a user writes with GLM: blend four mat4 with the weights, transform vec4(p, 1), vec4(n, 0).
template <class T>
void BM_skin_lbs_glm(benchmark::State& state) {
    SkinScene<T>& s = scene<T>();
    using V3 = glm::vec<3, T, glm::defaultp>;
    using V4 = glm::vec<4, T, glm::defaultp>;
    for (auto _ : state) {
        for (std::size_t i = 0; i < skin_vertices; ++i) {
            const std::uint16_t* j = &s.idx[skin_k * i];
            const T* w = &s.w[skin_k * i];
            const glm::mat<4, 4, T, glm::defaultp> m = w[0] * s.mat4[j[0]] + w[1] * s.mat4[j[1]] +
                                                       w[2] * s.mat4[j[2]] + w[3] * s.mat4[j[3]];
            const V3 p(s.pos[3 * i], s.pos[3 * i + 1], s.pos[3 * i + 2]);
            const V3 n(s.nrm[3 * i], s.nrm[3 * i + 1], s.nrm[3 * i + 2]);
            const V4 pp = m * V4(p, T(1));
            const V4 nn = m * V4(n, T(0));
            s.out_pos[3 * i] = pp.x;
            s.out_pos[3 * i + 1] = pp.y;
            s.out_pos[3 * i + 2] = pp.z;
            s.out_nrm[3 * i] = nn.x;
            s.out_nrm[3 * i + 1] = nn.y;
            s.out_nrm[3 * i + 2] = nn.z;
        }
        finish(state, s);
    }
    state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(skin_vertices));
}

// What a user writes with GLM's dual quaternions: flip into the first bone's hemisphere, sum,
// glm::normalize, transform the point with dq * vec3 and the normal with the real part.
template <class T>
void BM_skin_dqs_glm(benchmark::State& state) {
    SkinScene<T>& s = scene<T>();
    using V3 = glm::vec<3, T, glm::defaultp>;
    for (auto _ : state) {
        for (std::size_t i = 0; i < skin_vertices; ++i) {
            const std::uint16_t* j = &s.idx[skin_k * i];
            const T* w = &s.w[skin_k * i];
            const GlmDQ<T>& q0 = s.glm_dqs[j[0]];
            GlmDQ<T> b = q0 * w[0];
            for (std::size_t k = 1; k < skin_k; ++k) {
                const GlmDQ<T>& q = s.glm_dqs[j[k]];
                const T wk = glm::dot(q.real, q0.real) < T(0) ? -w[k] : w[k];
                b = b + q * wk;
            }
            b = glm::normalize(b);
            const V3 p(s.pos[3 * i], s.pos[3 * i + 1], s.pos[3 * i + 2]);
            const V3 n(s.nrm[3 * i], s.nrm[3 * i + 1], s.nrm[3 * i + 2]);
            const V3 pp = b * p;
            const V3 nn = b.real * n;
            s.out_pos[3 * i] = pp.x;
            s.out_pos[3 * i + 1] = pp.y;
            s.out_pos[3 * i + 2] = pp.z;
            s.out_nrm[3 * i] = nn.x;
            s.out_nrm[3 * i + 1] = nn.y;
            s.out_nrm[3 * i + 2] = nn.z;
        }
        finish(state, s);
    }
    state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(skin_vertices));
}

#ifdef DUALQUAT_BENCH_HAVE_ASSIMP
// The realistic workload: Testwuson.X (assimp-testmodels), every one of 31 frames of its first
// animation skinned per iteration, the bone poses computed before timing. One item = one vertex
// of one frame. DQS here is the two-phase kernel (the rig's matrices are split into rigid and
// scale/shear parts), LBS uses the matrices.
struct CharacterWork {
    rig::Character c;
    std::vector<rig::Pose> frames;
    std::vector<float> out_pos, out_nrm;
    bool ok = false;
    CharacterWork() {
        if (!rig::load(DUALQUAT_BENCH_CHARACTER, c) || c.scene->mNumAnimations == 0) return;
        const aiAnimation* anim = c.scene->mAnimations[0];
        for (int f = 0; f <= 30; ++f) {
            rig::Pose p;
            if (!rig::pose_at(c, anim, anim->mDuration * f / 30, p)) return;
            frames.push_back(std::move(p));
        }
        out_pos.resize(c.pos.size());
        out_nrm.resize(c.nrm.size());
        ok = true;
    }
};
CharacterWork& character() {
    static CharacterWork w;
    return w;
}

template <bool Dqs>
void BM_character(benchmark::State& state) {
    CharacterWork& w = character();
    if (!w.ok) {
        state.SkipWithError("cannot load " DUALQUAT_BENCH_CHARACTER);
        return;
    }
    const db::SkinInput<float> in{{w.c.pos.data()}, {w.c.nrm.data()}, {}};
    const db::SkinOutput<float> out{{w.out_pos.data()}, {w.out_nrm.data()}, {}};
    const std::size_t n = w.c.vertices();
    for (auto _ : state) {
        for (const rig::Pose& p : w.frames) {
            if constexpr (Dqs) {
                db::skin_dq_scaled(p.rigid.data(), p.scale_shear.data(), w.c.influences(), in, out,
                                   w.c.bones(), n);
            } else {
                db::skin_lbs(p.matrices.data(), w.c.influences(), in, out, w.c.bones(), n);
            }
            benchmark::DoNotOptimize(w.out_pos.data());
            benchmark::ClobberMemory();
        }
    }
    state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(n * w.frames.size()));
}
#endif

const dqbench::Registrar rows{[] {
    const int s = section_skinning;
    dqbench::add(Row{"skin_lbs", "glm_mat4"}
                     .as_baseline("glm::mat4 LBS, 4 influences, positions + normals")
                     .in_section(s),
                 BM_skin_lbs_glm<float>, BM_skin_lbs_glm<double>);
    dqbench::add(Row{"skin_lbs", "dualquat"}.versus("skin_lbs/glm_mat4", 0.5).in_section(s),
                 BM_skin_lbs<float>, BM_skin_lbs<double>);
    dqbench::add(Row{"skin_dqs", "glm"}
                     .as_baseline("glm::dualquat DQS: sum, normalize, dq * p")
                     .in_section(s),
                 BM_skin_dqs_glm<float>, BM_skin_dqs_glm<double>);
    dqbench::add(Row{"skin_dqs", "dualquat"}.versus("skin_lbs/dualquat", 1.3).in_section(s),
                 BM_skin_dqs<float>, BM_skin_dqs<double>);
    dqbench::add(Row{"skin_dqs", "dualquat_vs_glm"}.versus("skin_dqs/glm", 1.0 / 3.0).in_section(s),
                 BM_skin_dqs<float>, BM_skin_dqs<double>);
    dqbench::add(Row{"skin_dqs", "dualquat_avx2"}
                     .versus("skin_lbs/dualquat")
                     .describe("skin_dq, limit_dispatch(Dispatch::avx2)")
                     .in_section(s),
                 dqbench::capped<dq::Dispatch::avx2, BM_skin_dqs<float>>,
                 dqbench::capped<dq::Dispatch::avx2, BM_skin_dqs<double>>);
#ifdef DUALQUAT_BENCH_HAVE_ASSIMP
    dqbench::registry().push_back(
        {Row{"character_lbs", "dualquat"}.describe("Testwuson.X, 31 frames, LBS 4x4").in_section(s),
         "float", BM_character<false>});
    dqbench::registry().push_back({Row{"character_dqs", "dualquat"}
                                       .versus("character_lbs/dualquat", 1.3)
                                       .describe("Testwuson.X, 31 frames, two-phase DQS")
                                       .in_section(s),
                                   "float", BM_character<true>});
#endif
}};

}  // namespace
}  // namespace dqbench
