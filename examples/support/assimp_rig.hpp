#ifndef DUALQUAT_EXAMPLES_ASSIMP_RIG_HPP
#define DUALQUAT_EXAMPLES_ASSIMP_RIG_HPP

// A skinned, animated character read with Assimp, in the layout of <dualquat/skinning.hpp>:
// bind-pose positions and normals, 4 influences per vertex (uint16 joints, float weights), the
// triangles, and per animation time the bones' skin matrices (column-major 4x4, float) and their
// split into rigid dual quaternions and scale/shear matrices (batch::try_decompose_bone). Used by
// examples/skinning_character.cpp and bench/bench_skinning.cpp. Not part of the library.

#include <array>
#include <assimp/Importer.hpp>
#include <assimp/postprocess.h>
#include <assimp/scene.h>
#include <cstddef>
#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include <dualquat/skinning.hpp>

namespace rig {

namespace db = dualquat::batch;

struct Character {
    std::vector<float> pos, nrm;           // bind pose, xyz per vertex
    std::vector<std::uint32_t> triangles;  // 3 indices per triangle
    std::vector<std::uint16_t> joints;     // 4 per vertex
    std::vector<float> weights;            // 4 per vertex, summing to 1
    std::size_t unweighted = 0;            // vertices without influences (bound to bone 0)
    std::vector<aiMatrix4x4> offsets;      // per bone: mesh space -> bone space
    std::vector<const aiNode*> bone_nodes;
    Assimp::Importer importer;  // owns the scene
    const aiScene* scene = nullptr;
    std::string error;

    [[nodiscard]] std::size_t vertices() const { return pos.size() / 3; }
    [[nodiscard]] std::size_t bones() const { return offsets.size(); }
    [[nodiscard]] db::Influences<std::uint16_t, float> influences() const {
        return {joints.data(), 4 * sizeof(std::uint16_t), weights.data(), 4 * sizeof(float), 4};
    }
};

/// Loads the first mesh with bones; false (and c.error) if there is none.
inline bool load(const std::string& path, Character& c) {
    c.scene =
        c.importer.ReadFile(path, aiProcess_Triangulate | aiProcess_JoinIdenticalVertices |
                                      aiProcess_LimitBoneWeights | aiProcess_GenSmoothNormals);
    if (c.scene == nullptr) {
        c.error = c.importer.GetErrorString();
        return false;
    }
    const aiMesh* mesh = nullptr;
    for (unsigned m = 0; m < c.scene->mNumMeshes && mesh == nullptr; ++m) {
        if (c.scene->mMeshes[m]->mNumBones > 0 && c.scene->mMeshes[m]->HasNormals()) {
            mesh = c.scene->mMeshes[m];
        }
    }
    if (mesh == nullptr) {
        c.error = path + ": no mesh with bones and normals";
        return false;
    }
    const std::size_t n = mesh->mNumVertices;
    for (std::size_t i = 0; i < n; ++i) {
        const aiVector3D& p = mesh->mVertices[i];
        const aiVector3D& q = mesh->mNormals[i];
        c.pos.insert(c.pos.end(), {p.x, p.y, p.z});
        c.nrm.insert(c.nrm.end(), {q.x, q.y, q.z});
    }
    for (unsigned f = 0; f < mesh->mNumFaces; ++f) {
        if (mesh->mFaces[f].mNumIndices == 3) {
            for (unsigned k = 0; k < 3; ++k) c.triangles.push_back(mesh->mFaces[f].mIndices[k]);
        }
    }
    c.joints.assign(4 * n, 0);
    c.weights.assign(4 * n, 0.0f);
    std::vector<unsigned> count(n, 0);
    for (unsigned b = 0; b < mesh->mNumBones; ++b) {
        const aiBone* bone = mesh->mBones[b];
        c.offsets.push_back(bone->mOffsetMatrix);
        c.bone_nodes.push_back(c.scene->mRootNode->FindNode(bone->mName));
        for (unsigned k = 0; k < bone->mNumWeights; ++k) {
            const aiVertexWeight& vw = bone->mWeights[k];
            const unsigned slot = count[vw.mVertexId]++;
            if (slot < 4) {
                c.joints[4 * vw.mVertexId + slot] = static_cast<std::uint16_t>(b);
                c.weights[4 * vw.mVertexId + slot] = vw.mWeight;
            }
        }
    }
    for (std::size_t i = 0; i < n; ++i) {
        float sum = 0;
        for (std::size_t k = 0; k < 4; ++k) sum += c.weights[4 * i + k];
        if (sum > 0) {
            for (std::size_t k = 0; k < 4; ++k) c.weights[4 * i + k] /= sum;
        } else {
            c.weights[4 * i] = 1;
            ++c.unweighted;
        }
    }
    return true;
}

template <class Key>
std::size_t key_before(const Key* keys, unsigned n, double t) {
    std::size_t k = 0;
    while (k + 1 < n && keys[k + 1].mTime <= t) ++k;
    return k;
}

/// The node's local transform at time t (ticks): the channel's keys interpolated (positions and
/// scales linearly, rotations by slerp), or its static transform.
inline aiMatrix4x4 local_at(const aiNode* node, const aiAnimation* anim, double t) {
    const aiNodeAnim* ch = nullptr;
    for (unsigned i = 0; anim != nullptr && i < anim->mNumChannels; ++i) {
        if (anim->mChannels[i]->mNodeName == node->mName) ch = anim->mChannels[i];
    }
    if (ch == nullptr || ch->mNumPositionKeys == 0 || ch->mNumRotationKeys == 0) {
        return node->mTransformation;
    }
    const auto lerp_key = [t](const aiVectorKey* keys, unsigned n) {
        const std::size_t k = key_before(keys, n, t);
        if (k + 1 >= n) return keys[k].mValue;
        const double f = (t - keys[k].mTime) / (keys[k + 1].mTime - keys[k].mTime);
        return keys[k].mValue + static_cast<float>(f) * (keys[k + 1].mValue - keys[k].mValue);
    };
    const aiVector3D p = lerp_key(ch->mPositionKeys, ch->mNumPositionKeys);
    const aiVector3D s = ch->mNumScalingKeys > 0 ? lerp_key(ch->mScalingKeys, ch->mNumScalingKeys)
                                                 : aiVector3D(1, 1, 1);
    const std::size_t k = key_before(ch->mRotationKeys, ch->mNumRotationKeys, t);
    aiQuaternion r = ch->mRotationKeys[k].mValue;
    if (k + 1 < ch->mNumRotationKeys) {
        const double f = (t - ch->mRotationKeys[k].mTime) /
                         (ch->mRotationKeys[k + 1].mTime - ch->mRotationKeys[k].mTime);
        aiQuaternion::Interpolate(r, ch->mRotationKeys[k].mValue, ch->mRotationKeys[k + 1].mValue,
                                  static_cast<float>(f));
        r.Normalize();
    }
    aiMatrix4x4 m(aiMatrix3x3(r.GetMatrix()));
    m.a1 *= s.x, m.b1 *= s.x, m.c1 *= s.x;
    m.a2 *= s.y, m.b2 *= s.y, m.c2 *= s.y;
    m.a3 *= s.z, m.b3 *= s.z, m.c3 *= s.z;
    m.a4 = p.x, m.b4 = p.y, m.c4 = p.z;
    return m;
}

inline aiMatrix4x4 global_at(const aiNode* node, const aiAnimation* anim, double t) {
    aiMatrix4x4 g = local_at(node, anim, t);
    for (const aiNode* p = node->mParent; p != nullptr; p = p->mParent)
        g = local_at(p, anim, t) * g;
    return g;
}

/// Column-major float 4x4 of an Assimp (row-major) matrix.
inline std::array<float, 16> column_major(const aiMatrix4x4& m) {
    return {m.a1, m.b1, m.c1, m.d1, m.a2, m.b2, m.c2, m.d2,
            m.a3, m.b3, m.c3, m.d3, m.a4, m.b4, m.c4, m.d4};
}

/// The pose of every bone at time t (ticks) of `anim`: skin matrices (mesh space -> posed mesh
/// space), and their split for skin_dq_scaled(). False if a matrix cannot be split.
struct Pose {
    std::vector<std::array<float, 16>> matrices;
    std::vector<dualquat::DualQuaternionf> rigid;
    std::vector<db::Matrix3x3<float>> scale_shear;
};
inline bool pose_at(const Character& c, const aiAnimation* anim, double t, Pose& out) {
    aiMatrix4x4 root_inverse = c.scene->mRootNode->mTransformation;
    root_inverse.Inverse();
    out.matrices.clear();
    out.rigid.clear();
    out.scale_shear.clear();
    for (std::size_t b = 0; b < c.bones(); ++b) {
        const aiMatrix4x4 skin = root_inverse * global_at(c.bone_nodes[b], anim, t) * c.offsets[b];
        out.matrices.push_back(column_major(skin));
        const auto d = db::try_decompose_bone(out.matrices.back());
        if (!d) return false;
        out.rigid.push_back(d->rigid);
        out.scale_shear.push_back(d->scale_shear);
    }
    return true;
}

}  // namespace rig

#endif  // DUALQUAT_EXAMPLES_ASSIMP_RIG_HPP
