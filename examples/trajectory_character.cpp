// Reads one bone channel of a real animation (Assimp; default: the hind leg of the Wuson run in
// assimp-testmodels' models/X/Testwuson.X) into a dualquat::Track and writes an SVG (argv[2],
// default trajectory_character.svg) of the path of the bone's tip under the file's own SEP
// keyframes, the interpolating C1 spline and the C2 B-spline, with the tip's speed over time.
// usage: example_trajectory_character [MODEL [OUT.svg [CHANNEL]]]
#include <algorithm>
#include <assimp/Importer.hpp>
#include <assimp/scene.h>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include <dualquat/dualquat.hpp>
#include <dualquat/trajectory.hpp>

namespace dq = dualquat;
using V = dq::Vector3d;
using Pose = dq::DualQuaterniond;

namespace {

struct Curve {
    const char *id, *title, *color;
    std::vector<V> path;        // the tip in the channel's parent frame
    std::vector<double> speed;  // |d tip / dt|
};

V vec(const aiVector3D& a) { return {double(a.x), double(a.y), double(a.z)}; }

// Position of a key list at time t, linear between keys (what the file's players do).
V position_at(const aiNodeAnim& ch, double t) {
    const unsigned n = ch.mNumPositionKeys;
    unsigned k = 0;
    while (k + 1 < n && ch.mPositionKeys[k + 1].mTime <= t) ++k;
    const V a = vec(ch.mPositionKeys[k].mValue);
    if (k + 1 >= n) return a;
    const V b = vec(ch.mPositionKeys[k + 1].mValue);
    const double u = (t - ch.mPositionKeys[k].mTime) /
                     (ch.mPositionKeys[k + 1].mTime - ch.mPositionKeys[k].mTime);
    return a + u * (b - a);
}

template <class F>
Curve trace(const char* id, const char* title, const char* color, F&& at, double t0, double t1,
            const V& tip) {
    Curve c{id, title, color, {}, {}};
    for (int i = 0; i <= 400; ++i) {
        const double t = t0 + (t1 - t0) * i / 400.0;
        const dq::PoseVelocity<double> m = at(t);
        const dq::Twist<double> w = dq::world_twist(m);
        const V x = dq::transform_point(m.pose, tip);
        // A body point moves with v_origin + omega x (x - p).
        const V v = w.linear + dq::cross(w.angular, x - dq::translation(m.pose));
        c.path.push_back(x);
        c.speed.push_back(dq::norm(v));
    }
    return c;
}

std::string polyline(const std::vector<double>& xs, const std::vector<double>& ys) {
    std::string d;
    char buf[48];
    for (std::size_t i = 0; i < xs.size(); ++i) {
        std::snprintf(buf, sizeof buf, "%s%.1f %.1f", i != 0 ? " L" : "M", xs[i], ys[i]);
        d += buf;
    }
    return d;
}

}  // namespace

int main(int argc, char** argv) {
    const std::string model = argc > 1 ? argv[1] : "/usr/share/assimp/models/X/Testwuson.X";
    const std::string out = argc > 2 ? argv[2] : "trajectory_character.svg";
    const std::string channel = argc > 3 ? argv[3] : "HindLeg_L_03";
    Assimp::Importer importer;
    const aiScene* scene = importer.ReadFile(model, 0);
    if (scene == nullptr || scene->mNumAnimations == 0) {
        std::fprintf(stderr, "%s: no animation (%s)\n", model.c_str(), importer.GetErrorString());
        return 77;  // the test models are not installed: skipped
    }
    const aiAnimation& anim = *scene->mAnimations[0];
    const aiNodeAnim* ch = nullptr;
    for (unsigned i = 0; i < anim.mNumChannels; ++i) {
        if (channel == anim.mChannels[i]->mNodeName.C_Str()) ch = anim.mChannels[i];
    }
    if (ch == nullptr || ch->mNumRotationKeys < 4) {
        std::fprintf(stderr, "no channel %s with 4 rotation keys or more\n", channel.c_str());
        return 1;
    }
    // Keys at the rotation keys' times (seconds); poses from the file's quaternions, normalized
    // (files store 6-7 digits), the position interpolated the engines' way.
    const double tps = anim.mTicksPerSecond > 0 ? anim.mTicksPerSecond : 25.0;
    std::vector<double> times;
    std::vector<Pose> poses;
    for (unsigned k = 0; k < ch->mNumRotationKeys; ++k) {
        const aiQuatKey& key = ch->mRotationKeys[k];
        const dq::Quaterniond r =
            dq::normalize(dq::Quaterniond{double(key.mValue.w), double(key.mValue.x),
                                          double(key.mValue.y), double(key.mValue.z)});
        times.push_back(key.mTime / tps);
        poses.push_back(dq::from_rotation_translation(r, position_at(*ch, key.mTime)));
    }
    auto track = dq::Track<double>::try_make(times, poses);  // SEP, as the file's players do
    auto through = dq::InterpolatingSpline<double>::try_make(times, poses);
    const double dt = (times.back() - times.front()) / double(times.size() - 1);
    auto bspline = dq::CubicBSpline<double>::try_make(times[1], dt, poses);  // keys as controls
    if (!track || !through || !bspline) {
        std::fprintf(stderr, "bad channel: %s%s%s\n", track.error().c_str(),
                     through.error().c_str(), bspline.error().c_str());
        return 1;
    }
    const V tip{0.307, 0, 0};  // the next bone's offset (HindLeg_L_04 in the file)
    const double t0 = times[1], t1 = times[1] + dt * double(bspline->segments());
    std::vector<Curve> curves = {
        trace(
            "sep", "SEP keyframes (the file's playback), C0", "#1f77b4",
            [&](double t) { return dq::sample_velocity(*track, t); }, t0, t1, tip),
        trace(
            "interpolating", "interpolating spline through the keys, C1", "#d62728",
            [&](double t) { return dq::sample_velocity(*through, t); }, t0, t1, tip),
        trace(
            "bspline", "cumulative B-spline (keys as controls), C2", "#2ca02c",
            [&](double t) { return dq::sample_velocity(*bspline, t); }, t0, t1, tip)};

    // Left panel: the path in the plane of its two widest coordinates; right: speed over time.
    double lo[3] = {1e300, 1e300, 1e300}, hi[3] = {-1e300, -1e300, -1e300}, vmax = 0;
    for (const Curve& c : curves) {
        for (const V& p : c.path) {
            const double q[3] = {p.x, p.y, p.z};
            for (int a = 0; a < 3; ++a)
                lo[a] = std::min(lo[a], q[a]), hi[a] = std::max(hi[a], q[a]);
        }
        for (double s : c.speed) vmax = std::max(vmax, s);
    }
    int ax[3] = {0, 1, 2};
    std::sort(ax, ax + 3, [&](int a, int b) { return hi[a] - lo[a] > hi[b] - lo[b]; });
    const double span = std::max(hi[ax[0]] - lo[ax[0]], hi[ax[1]] - lo[ax[1]]);
    FILE* f = std::fopen(out.c_str(), "w");
    if (f == nullptr) return 1;
    std::fprintf(
        f,
        "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<svg xmlns=\"http://www.w3.org/2000/svg\" "
        "width=\"900\" height=\"494\" viewBox=\"0 0 900 494\" font-family=\"Helvetica, Arial, "
        "sans-serif\">\n<rect width=\"100%%\" height=\"100%%\" fill=\"#f4f4f4\"/>\n");
    std::fprintf(f,
                 "<text x=\"14\" y=\"28\" font-size=\"19\" font-weight=\"bold\">%s: bone %s, %zu "
                 "keys over %.2f s</text>\n",
                 model.substr(model.find_last_of('/') + 1).c_str(), channel.c_str(), times.size(),
                 times.back() - times.front());
    std::fprintf(f,
                 "<rect x=\"14\" y=\"60\" width=\"400\" height=\"340\" fill=\"#fff\" "
                 "stroke=\"#bbb\"/><text x=\"24\" y=\"80\" font-size=\"13\">path of the bone tip "
                 "(axes %c, %c)</text>\n<rect x=\"430\" y=\"60\" width=\"456\" height=\"340\" "
                 "fill=\"#fff\" stroke=\"#bbb\"/><text x=\"440\" y=\"80\" font-size=\"13\">speed "
                 "of the tip over time (max %.2f units/s)</text>\n",
                 "xyz"[ax[0]], "xyz"[ax[1]], vmax);
    for (std::size_t k = 0; k < curves.size(); ++k) {
        const Curve& c = curves[k];
        std::vector<double> px, py, sx, sy;
        for (std::size_t i = 0; i < c.path.size(); ++i) {
            const double q[3] = {c.path[i].x, c.path[i].y, c.path[i].z};
            px.push_back(34 + 360 * (q[ax[0]] - lo[ax[0]]) / span);
            py.push_back(380 - 280 * (q[ax[1]] - lo[ax[1]]) / span);
            sx.push_back(450 + 416 * double(i) / double(c.path.size() - 1));
            sy.push_back(380 - 280 * c.speed[i] / vmax);
        }
        std::fprintf(f,
                     "<path class=\"origin\" data-method=\"%s\" d=\"%s\" fill=\"none\" "
                     "stroke=\"%s\" stroke-width=\"1.8\"/>\n",
                     c.id, polyline(px, py).c_str(), c.color);
        std::fprintf(f,
                     "<path class=\"speed\" data-method=\"%s\" d=\"%s\" fill=\"none\" "
                     "stroke=\"%s\" stroke-width=\"1.5\"/>\n",
                     c.id, polyline(sx, sy).c_str(), c.color);
        std::fprintf(f, "<text x=\"14\" y=\"%zu\" font-size=\"11\" fill=\"%s\">%s</text>\n",
                     422 + 18 * k, c.color, c.title);
    }
    std::fprintf(f,
                 "<text x=\"14\" y=\"484\" font-size=\"12\" fill=\"#555\">Speed kinks at the keys "
                 "under SEP (C0); the interpolating spline passes through the keys with continuous "
                 "speed; the B-spline smooths them (C2).</text>\n</svg>\n");
    std::fclose(f);
    std::printf("wrote %s (path extent %.3f x %.3f x %.3f)\n", out.c_str(), hi[ax[0]] - lo[ax[0]],
                hi[ax[1]] - lo[ax[1]], hi[ax[2]] - lo[ax[2]]);
    return 0;
}
