// A two-bone cylinder twisted by 180 degrees at its joint, skinned with linear blend skinning
// (blended 4x4 matrices, batch::skin_lbs) and with dual-quaternion skinning (batch::skin_dq, the
// DLB of the bones per vertex); writes skinning_rest.obj, skinning_lbs.obj and skinning_dlb.obj
// into argv[1] (default: the current directory) and prints the volume each loses. LBS collapses
// the middle into a "candy wrapper"; DLB does not.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <utility>
#include <vector>

#include <dualquat/dualquat.hpp>
#include <dualquat/skinning.hpp>

namespace dq = dualquat;
using V = dq::Vector3d;
using Pose = dq::DualQuaterniond;

namespace {

constexpr double pi = 3.14159265358979323846;
constexpr int rings = 41, segments = 32;  // along the cylinder (x in [0, 2]), around it
constexpr double radius = 0.25;
using Tri = std::array<int, 3>;

struct Mesh {
    std::vector<V> v;  // rings * segments side vertices, then the two cap centres
    std::vector<Tri> f;
};

Mesh cylinder() {
    Mesh m;
    for (int i = 0; i < rings; ++i) {
        for (int j = 0; j < segments; ++j) {
            const double a = 2 * pi * j / segments, x = 2.0 * i / (rings - 1);
            m.v.push_back({x, radius * std::cos(a), radius * std::sin(a)});
        }
    }
    m.v.push_back({0, 0, 0});
    m.v.push_back({2, 0, 0});
    const int c0 = rings * segments, c1 = c0 + 1;
    for (int i = 0; i < rings; ++i) {
        for (int j = 0; j < segments; ++j) {  // outward-facing (counter-clockwise) triangles
            const int k = i * segments, a = k + j, b = k + (j + 1) % segments;
            if (i + 1 < rings) {
                m.f.push_back({a, b, b + segments});
                m.f.push_back({a, b + segments, a + segments});
            }
            if (i == 0) m.f.push_back({c0, b, a});
            if (i == rings - 1) m.f.push_back({c1, a, b});
        }
    }
    return m;
}

// Divergence theorem: the volume of a closed, consistently oriented mesh.
double volume(const Mesh& m) {
    double sum = 0;
    for (const Tri& t : m.f) {
        sum += dq::dot(m.v[std::size_t(t[0])],
                       dq::cross(m.v[std::size_t(t[1])], m.v[std::size_t(t[2])]));
    }
    return sum / 6;
}

double thinnest(const Mesh& m) {  // the smallest ring "radius" (farthest vertex from the x axis)
    double r = radius;
    for (int i = 0; i < rings; ++i) {
        double ring = 0;
        for (int j = 0; j < segments; ++j) {
            const V& p = m.v[std::size_t(i * segments + j)];
            ring = std::max(ring, std::hypot(p.y, p.z));
        }
        r = std::min(r, ring);
    }
    return r;
}

void write_obj(const Mesh& m, const std::string& path) {
    std::FILE* f = std::fopen(path.c_str(), "w");
    if (f == nullptr) {
        std::perror(path.c_str());
        std::exit(1);
    }
    for (const V& p : m.v) std::fprintf(f, "v %.6f %.6f %.6f\n", p.x, p.y, p.z);
    for (const Tri& t : m.f) std::fprintf(f, "f %d %d %d\n", t[0] + 1, t[1] + 1, t[2] + 1);
    std::fclose(f);
}

}  // namespace

int main(int argc, char** argv) {
    const std::string dir = argc > 1 ? std::string(argv[1]) + "/" : "";
    const Mesh rest = cylinder();
    // Bone 0 stays; bone 1 turns 180 degrees about its own axis (x) through the joint (1, 0, 0).
    const V joint{1, 0, 0};
    const dq::Quaterniond twist = dq::from_axis_angle(V{1, 0, 0}, pi);
    const Pose bone0 = Pose::identity();
    const Pose bone1 = dq::from_rotation_translation(twist, joint - dq::rotate(twist, joint));
    const std::array<std::array<double, 16>, 2> matrices = {dq::to_matrix(bone0),
                                                            dq::to_matrix(bone1)};
    const std::array<Pose, 2> poses = {bone0, bone1};

    // Two influences per vertex, bones (0, 1) with weights (1 - w, w), w smooth in x.
    const std::size_t n = rest.v.size();
    std::vector<std::uint8_t> joints(2 * n);
    std::vector<double> weights(2 * n);
    for (std::size_t i = 0; i < n; ++i) {
        const double s = std::clamp(rest.v[i].x - 0.5, 0.0, 1.0), w = s * s * (3 - 2 * s);
        joints[2 * i] = 0;
        joints[2 * i + 1] = 1;
        weights[2 * i] = 1 - w;
        weights[2 * i + 1] = w;
    }
    namespace db = dq::batch;
    const db::Influences<std::uint8_t, double> inf{joints.data(), 2, weights.data(),
                                                   2 * sizeof(double), 2};
    Mesh lbs = rest, dlb = rest;  // the vertices are read and written in place, stride 24 bytes
    const db::SkinInput<double> in{{&rest.v[0].x, sizeof(V)}, {}, {}};
    db::skin_lbs(matrices.data(), inf, in, {{&lbs.v[0].x, sizeof(V)}, {}, {}}, 2, n);
    // DQS of two bones with weights (1 - w, w) is dlb(bone0, bone1, w) per vertex.
    db::skin_dq(poses.data(), inf, in, {{&dlb.v[0].x, sizeof(V)}, {}, {}}, 2, n);
    write_obj(rest, dir + "skinning_rest.obj");
    write_obj(lbs, dir + "skinning_lbs.obj");
    write_obj(dlb, dir + "skinning_dlb.obj");

    const double v0 = volume(rest);
    std::printf(
        "two-bone cylinder: length 2, radius %.2f, %d rings x %d segments; bone 1 twisted "
        "by 180 degrees\n\n       volume   loss  thinnest radius\n",
        radius, rings, segments);
    for (const auto& [name, mesh] :
         {std::pair<const char*, const Mesh&>{"rest", rest}, {"LBS", lbs}, {"DLB", dlb}}) {
        std::printf("%-5s  %.4f  %4.1f%%  %.3f\n", name, volume(mesh),
                    100 * (1 - volume(mesh) / v0), thinnest(mesh));
    }
    std::printf(
        "\nLBS: the candy wrapper, the middle pinches to a point. DLB turns each cross-section\n"
        "rigidly here; its small loss is the mesh resolution (flat triangles between twisted\n"
        "rings, it shrinks with more rings). DLB does not preserve volume in general; it is\n"
        "known to bulge at bent joints (docs/errata.md, E13).\n");
    std::printf("wrote %sskinning_rest.obj, %sskinning_lbs.obj, %sskinning_dlb.obj\n", dir.c_str(),
                dir.c_str(), dir.c_str());
    return volume(lbs) < volume(dlb) ? 0 : 1;  // the claim above, checked: examples are tests too
}
