// A real character: Assimp's Testwuson.X (package assimp-testmodels), posed over its "Wuson_Run"
// animation with LBS (batch::skin_lbs, the skin matrices) and DQS (batch::skin_dq_scaled, the
// same matrices split into rigid dual quaternions and scale/shear, Kavan's two-phase method).
// Prints per frame the surface area and volume change against the bind pose for both and the
// largest LBS-DQS distance; writes skinning_character.svg (the vertices of the frame where the
// two differ most, coloured by that distance) and that frame as two OBJ files into argv[1].
// Usage: example_skinning_character OUT_DIR [MODEL]; exit 77 when the model is not installed.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <string>
#include <vector>

#include "support/assimp_rig.hpp"

namespace {

struct Measures {
    double area = 0, volume = 0;
};
Measures measure(const std::vector<float>& p, const std::vector<std::uint32_t>& tri) {
    Measures m;
    const auto at = [&](std::uint32_t v, std::size_t k) {
        return double(p[3 * std::size_t(v) + k]);
    };
    for (std::size_t f = 0; f + 2 < tri.size(); f += 3) {
        double a[3], b[3], c[3];
        for (std::size_t k = 0; k < 3; ++k) {
            a[k] = at(tri[f], k), b[k] = at(tri[f + 1], k), c[k] = at(tri[f + 2], k);
        }
        const double u[3] = {b[0] - a[0], b[1] - a[1], b[2] - a[2]};
        const double v[3] = {c[0] - a[0], c[1] - a[1], c[2] - a[2]};
        const double x[3] = {u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2],
                             u[0] * v[1] - u[1] * v[0]};
        m.area += 0.5 * std::sqrt(x[0] * x[0] + x[1] * x[1] + x[2] * x[2]);
        // Divergence theorem: a closed mesh's volume; for an open one a signed volume.
        m.volume += (a[0] * (b[1] * c[2] - b[2] * c[1]) + a[1] * (b[2] * c[0] - b[0] * c[2]) +
                     a[2] * (b[0] * c[1] - b[1] * c[0])) /
                    6;
    }
    return m;
}

void write_obj(const std::string& path, const std::vector<float>& p,
               const std::vector<std::uint32_t>& tri) {
    std::ofstream f(path);
    for (std::size_t i = 0; i + 2 < p.size(); i += 3)
        f << "v " << p[i] << ' ' << p[i + 1] << ' ' << p[i + 2] << '\n';
    for (std::size_t i = 0; i + 2 < tri.size(); i += 3)
        f << "f " << tri[i] + 1 << ' ' << tri[i + 1] + 1 << ' ' << tri[i + 2] + 1 << '\n';
}

}  // namespace

int main(int argc, char** argv) {
    const std::string dir = argc > 1 ? std::string(argv[1]) + "/" : "";
    const std::string model = argc > 2 ? argv[2] : "/usr/share/assimp/models/X/Testwuson.X";
    if (!std::ifstream(model)) {
        std::printf("SKIP: %s not found (Debian package assimp-testmodels)\n", model.c_str());
        return 77;
    }
    rig::Character c;
    if (!rig::load(model, c) || c.scene->mNumAnimations == 0) {
        std::printf("cannot use %s: %s\n", model.c_str(), c.error.c_str());
        return 1;
    }
    const aiAnimation* anim = c.scene->mAnimations[0];
    const std::size_t n = c.vertices();
    std::printf("%s: %zu vertices, %zu triangles, %zu bones, animation '%s'\n", model.c_str(), n,
                c.triangles.size() / 3, c.bones(), anim->mName.C_Str());
    const Measures rest = measure(c.pos, c.triangles);
    std::vector<float> lbs(3 * n), dqs(3 * n), nl(3 * n), nd(3 * n);
    std::vector<float> worst_lbs, worst_dqs, worst_d;
    double worst_max = -1;
    rig::Pose pose;
    const int frames = 30;
    std::printf("\nframe  area LBS  area DQS   vol LBS   vol DQS  max |LBS-DQS| / height\n");
    float lo = 1e30f, hi = -1e30f;
    for (std::size_t i = 1; i < 3 * n; i += 3)
        lo = std::min(lo, c.pos[i]), hi = std::max(hi, c.pos[i]);
    const double height = std::max(1e-9, double(hi) - double(lo));
    for (int f = 0; f <= frames; ++f) {
        const double t = anim->mDuration * f / frames;
        if (!rig::pose_at(c, anim, t, pose)) {
            std::printf("frame %d: a bone matrix is singular or a reflection\n", f);
            return 1;
        }
        const rig::db::SkinInput<float> in{{c.pos.data()}, {c.nrm.data()}, {}};
        rig::db::skin_lbs(pose.matrices.data(), c.influences(), in, {{lbs.data()}, {nl.data()}, {}},
                          c.bones(), n);
        rig::db::skin_dq_scaled(pose.rigid.data(), pose.scale_shear.data(), c.influences(), in,
                                {{dqs.data()}, {nd.data()}, {}}, c.bones(), n);
        std::vector<float> d(n);
        double dmax = 0;
        for (std::size_t i = 0; i < n; ++i) {
            const auto dx = double(lbs[3 * i] - dqs[3 * i]),
                       dy = double(lbs[3 * i + 1] - dqs[3 * i + 1]),
                       dz = double(lbs[3 * i + 2] - dqs[3 * i + 2]);
            d[i] = float(std::sqrt(dx * dx + dy * dy + dz * dz));
            dmax = std::max(dmax, double(d[i]));
        }
        const Measures ml = measure(lbs, c.triangles), md = measure(dqs, c.triangles);
        std::printf("%5d  %+7.2f%%  %+7.2f%%  %+7.2f%%  %+7.2f%%  %.4f\n", f,
                    100 * (ml.area / rest.area - 1), 100 * (md.area / rest.area - 1),
                    100 * (ml.volume / rest.volume - 1), 100 * (md.volume / rest.volume - 1),
                    dmax / height);
        if (dmax > worst_max) worst_max = dmax, worst_lbs = lbs, worst_dqs = dqs, worst_d = d;
    }
    // Front view (x right, y up) of the frame where LBS and DQS differ most.
    const std::string svg = dir + "skinning_character.svg";
    std::ofstream s(svg);
    s.precision(4);  // pixels to 0.1
    float x0 = 1e30f, x1 = -1e30f, y0 = 1e30f, y1 = -1e30f;
    for (std::size_t i = 0; i < n; ++i) {
        x0 = std::min(x0, worst_dqs[3 * i]), x1 = std::max(x1, worst_dqs[3 * i]);
        y0 = std::min(y0, worst_dqs[3 * i + 1]), y1 = std::max(y1, worst_dqs[3 * i + 1]);
    }
    const double scale = 560 / std::max(1e-9, double(std::max(x1 - x0, y1 - y0)));
    s << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"600\" height=\"640\">\n"
      << "<rect width=\"600\" height=\"640\" fill=\"white\"/>\n"
      << "<text x=\"10\" y=\"630\" font-size=\"12\">DQS vertices coloured by |LBS - DQS| (blue 0, "
         "red "
      << worst_max << ")</text>\n<g id=\"vertices\">\n";
    for (std::size_t i = 0; i < n; ++i) {
        const double u =
            std::sqrt(double(worst_d[i]) / std::max(1e-12, worst_max));  // sqrt: show small ones
        const int red = int(255 * u), blue = int(255 * (1 - u));
        s << "<circle cx=\"" << 20 + scale * double(worst_dqs[3 * i] - x0) << "\" cy=\""
          << 600 - scale * double(worst_dqs[3 * i + 1] - y0) << "\" r=\"1.3\" fill=\"rgb(" << red
          << ",40," << blue << ")\"/>\n";
    }
    s << "</g>\n</svg>\n";
    write_obj(dir + "skinning_character_lbs.obj", worst_lbs, c.triangles);
    write_obj(dir + "skinning_character_dqs.obj", worst_dqs, c.triangles);
    std::printf(
        "\nwrote %s, %sskinning_character_{lbs,dqs}.obj (the frame where they differ most)\n",
        svg.c_str(), dir.c_str());
    return worst_max > 0 ? 0 : 1;
}
