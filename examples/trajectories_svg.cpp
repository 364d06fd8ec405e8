// Writes an SVG (argv[1], default trajectories.svg) comparing SEP, DLB, ScLERP and KenLERP
// (beta = 0, 0.5, 1, 2) on one screw motion: 150 degrees about a vertical axis that misses the
// body origin by 2, and 1.5 along that axis. Top view, looking down the screw axis.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>
#include <string>
#include <vector>

#include <dualquat/dualquat.hpp>

namespace dq = dualquat;
using V = dq::Vector3d;
using Pose = dq::DualQuaterniond;

namespace {

struct Method {
    const char *id, *title, *note, *color;
    std::function<Pose(double)> at;
};

constexpr double pi = 3.14159265358979323846;
constexpr V origin{0, 0, 0}, body_point{-0.6, 1.1, 0};  // traced body points
constexpr double axis_len = 0.45;                       // drawn length of the frame's axes
constexpr int samples = 120, frames = 8;                // path vertices, frames drawn
constexpr double panel_w = 300, gap = 14, head = 50, pad = 12, intro = 84, legend = 40;

std::vector<V> trace(const Method& m, const V& body) {
    std::vector<V> pts;
    for (int i = 0; i <= samples; ++i) {
        pts.push_back(dq::transform_point(m.at(double(i) / samples), body));
    }
    return pts;
}

struct View {  // world (x, y) -> pixels: the same scale in every panel, y up
    double left, top, scale, xmin, ymax;
    double px(const V& p) const { return left + pad + (p.x - xmin) * scale; }
    double py(const V& p) const { return top + head + (ymax - p.y) * scale; }

    std::string path(const std::vector<V>& pts) const {
        std::string d;
        char buf[40];
        for (const V& p : pts) {
            std::snprintf(buf, sizeof buf, "%s%.1f %.1f", d.empty() ? "M" : " L", px(p), py(p));
            d += buf;
        }
        return d;
    }
    void line(std::FILE* f, const V& a, const V& b, const char* cls) const {
        std::fprintf(f, "<line x1=\"%.1f\" y1=\"%.1f\" x2=\"%.1f\" y2=\"%.1f\" class=\"%s\"/>\n",
                     px(a), py(a), px(b), py(b), cls);
    }
    void text(std::FILE* f, double x, double y, const char* cls, const char* s) const {
        std::fprintf(f, "<text x=\"%.1f\" y=\"%.1f\" class=\"%s\">%s</text>\n", x, y, cls, s);
    }
};

// World axes with unit ticks, the screw axis (perpendicular to the page) and the panel title.
void decorate(std::FILE* f, const View& v, double h, double xmax, double ymin, const char* title,
              const char* note, const char* color) {
    std::fprintf(f,
                 "<rect x=\"%.1f\" y=\"%.1f\" width=\"%.0f\" height=\"%.0f\" class=\"panel\"/>\n",
                 v.left, v.top, panel_w, h);
    std::fprintf(f, "<text x=\"%.1f\" y=\"%.1f\" class=\"title\" fill=\"%s\">%s</text>\n",
                 v.left + 10, v.top + 21, color, title);
    v.text(f, v.left + 10, v.top + 39, "note", note);
    v.line(f, V{v.xmin, 0, 0}, V{xmax, 0, 0}, "axis");
    v.line(f, V{0, ymin, 0}, V{0, v.ymax, 0}, "axis");
    char n[8];
    for (int k = int(std::ceil(v.xmin)); k <= int(xmax); ++k) {
        std::snprintf(n, sizeof n, "%d", k);
        v.line(f, V{double(k), -0.06, 0}, V{double(k), 0.06, 0}, "axis");
        v.text(f, v.px(V{double(k), 0, 0}) + (k == 0 ? -7 : 0), v.py(origin) + 14, "tick", n);
    }
    for (int k = int(std::ceil(ymin)); k <= int(v.ymax); ++k) {
        std::snprintf(n, sizeof n, "%d", k);
        v.line(f, V{-0.06, double(k), 0}, V{0.06, double(k), 0}, "axis");
        if (k != 0) v.text(f, v.px(origin) - 9, v.py(V{0, double(k), 0}) + 4, "tick", n);
    }
    v.text(f, v.px(V{xmax, 0, 0}) - 4, v.py(origin) - 6, "axlabel", "x");
    v.text(f, v.px(origin) + 6, v.py(V{0, v.ymax, 0}) + 8, "axlabel", "y");
    const V axis{2, 0, 0};  // where the screw axis pierces the page
    std::fprintf(f,
                 "<circle cx=\"%.1f\" cy=\"%.1f\" r=\"5\" class=\"screw\"/><circle cx=\"%.1f\" "
                 "cy=\"%.1f\" r=\"1.5\"/>\n",
                 v.px(axis), v.py(axis), v.px(axis), v.py(axis));
    v.text(f, v.px(axis) + 8, v.py(axis) - 6, "note", "screw axis");
}

// One method: paths of the body origin (solid) and of the off-axis point (dashed), and the body
// at evenly spaced t: x axis red, y axis green, a grey bar to the off-axis point.
void draw_method(std::FILE* f, const View& v, const Method& m) {
    for (int k = 0; k <= frames; ++k) {
        const Pose q = m.at(double(k) / frames);
        const V o = dq::transform_point(q, origin);
        v.line(f, o, dq::transform_point(q, body_point), "body");
        v.line(f, o, o + axis_len * dq::transform_vector(q, V{1, 0, 0}), "ex");
        v.line(f, o, o + axis_len * dq::transform_vector(q, V{0, 1, 0}), "ey");
    }
    std::fprintf(f, "<path class=\"origin\" data-method=\"%s\" stroke=\"%s\" d=\"%s\"/>\n", m.id,
                 m.color, v.path(trace(m, origin)).c_str());
    std::fprintf(f, "<path class=\"point\" data-method=\"%s\" stroke=\"%s\" d=\"%s\"/>\n", m.id,
                 m.color, v.path(trace(m, body_point)).c_str());
    for (int k = 0; k <= frames; ++k) {
        const Pose q = m.at(double(k) / frames);
        const V o = dq::transform_point(q, origin), p = dq::transform_point(q, body_point);
        std::fprintf(f,
                     "<circle cx=\"%.1f\" cy=\"%.1f\" r=\"3.5\" fill=\"%s\" class=\"dot\"/>"
                     "<circle cx=\"%.1f\" cy=\"%.1f\" r=\"2\" class=\"pt\"/>\n",
                     v.px(o), v.py(o), m.color, v.px(p), v.py(p));
    }
}

}  // namespace

int main(int argc, char** argv) {
    const char* out = argc > 1 ? argv[1] : "trajectories.svg";
    // A at the origin, axes aligned; B = A moved by the screw (150 deg, 1.5 along z, axis
    // through (2, 0, 0): moment = point x direction).
    const Pose a = Pose::identity();
    const Pose b = dq::from_screw(
        dq::ScrewParametersd{150 * pi / 180, 1.5, V{0, 0, 1}, dq::cross(V{2, 0, 0}, V{0, 0, 1})});
    const auto ken = [&](double beta) {
        return [&a, &b, beta](double t) { return dq::kenlerp(a, b, t, beta); };
    };
    const std::vector<Method> methods = {
        {"sep", "SEP", "origin on the chord, constant speed", "#1f77b4",
         [&](double t) { return dq::seplerp(a, b, t); }},
        {"dlb", "DLB", "on the screw, uneven speed", "#ff7f0e",
         [&](double t) { return dq::dlb(a, b, t); }},
        {"sclerp", "ScLERP", "on the screw, constant twist", "#9467bd",
         [&](double t) { return dq::sclerp(a, b, t); }},
        {"kenlerp-0", "KenLERP \u03b2 = 0", "decoupled: the same as SEP", "#17becf", ken(0.0)},
        {"kenlerp-0.5", "KenLERP \u03b2 = 0.5", "between the chord and the screw", "#e377c2",
         ken(0.5)},
        {"kenlerp-1", "KenLERP \u03b2 = 1", "coupled: the same as ScLERP", "#8c564b", ken(1.0)},
        {"kenlerp-2", "KenLERP \u03b2 = 2", "twice the bulge: beyond the screw", "#bcbd22",
         ken(2.0)},
    };

    // One world window for all panels: every traced point and frame tip, plus a margin.
    double xmin = 0, xmax = 0, ymin = 0, ymax = 0;
    for (const Method& m : methods) {
        for (const V& body : {origin, body_point, V{axis_len, 0, 0}, V{0, axis_len, 0}}) {
            for (const V& p : trace(m, body)) {
                xmin = std::min(xmin, p.x), xmax = std::max(xmax, p.x);
                ymin = std::min(ymin, p.y), ymax = std::max(ymax, p.y);
            }
        }
    }
    xmin -= 0.3, xmax += 0.5, ymin -= 0.3, ymax += 0.3;
    const double scale = (panel_w - 2 * pad) / (xmax - xmin);
    const double panel_h = head + (ymax - ymin) * scale + pad;
    const double width = 4 * panel_w + 5 * gap, height = intro + 2 * panel_h + gap + legend;

    std::FILE* f = std::fopen(out, "w");
    if (f == nullptr) {
        std::perror(out);
        return 1;
    }
    std::fprintf(f,
                 "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<svg xmlns=\"http://www.w3.org/"
                 "2000/svg\" width=\"%.0f\" height=\"%.0f\" viewBox=\"0 0 %.0f %.0f\" "
                 "font-family=\"Helvetica, Arial, sans-serif\">\n",
                 width, height, width, height);
    std::fprintf(f,
                 "<style>.panel{fill:#fff;stroke:#bbb}.title{font-size:17px;font-weight:bold}"
                 ".note,.tick,.axlabel{font-size:12px;fill:#555}.axlabel{font-style:italic}"
                 ".tick{text-anchor:middle}.axis{stroke:#aaa}.screw{fill:none;stroke:#333}"
                 ".origin{fill:none;stroke-width:2.5}.point{fill:none;stroke-width:1.5;"
                 "stroke-dasharray:6 3}.body{stroke:#777}.ex{stroke:#d62728;stroke-width:2}"
                 ".ey{stroke:#2ca02c;stroke-width:2}.pt{fill:#333}.dot{stroke:#fff;stroke-width:1}"
                 ".h1{font-size:20px;font-weight:bold}.h2{font-size:13px;fill:#333}</style>\n"
                 "<rect width=\"100%%\" height=\"100%%\" fill=\"#f4f4f4\"/>\n");
    const View page{0, 0, 1, 0, 0};
    page.text(f, gap, 28, "h1",
              "One screw motion, four interpolators (top view, down the screw axis)");
    page.text(f, gap, 50, "h2",
              "From A (identity) to B: 150\u00b0 about the vertical axis through (2, 0) and 1.5 "
              "along it. Solid: body origin; dashed: an off-axis body point; the body drawn at "
              "t = 0, 1/8, \u2026, 1 (x axis red, y axis green).");
    page.text(f, gap, 68, "h2",
              "Equal gaps between the frames mean constant speed. KenLERP's \u03b2 dials the "
              "origin's path from the chord (SEP) to the screw (ScLERP) and beyond.");
    // Row 1: SEP, DLB, ScLERP and all origin paths; row 2: KenLERP beta = 0, 0.5, 1, 2.
    for (int i = 0; i < 8; ++i) {
        const View v{gap + (i % 4) * (panel_w + gap), intro + (i >= 4 ? 1 : 0) * (panel_h + gap),
                     scale, xmin, ymax};
        if (i == 3) {
            decorate(f, v, panel_h, xmax, ymin, "All origin paths",
                     "DLB runs on ScLERP's path; KenLERP 0, 1 dotted", "#333");
            for (const Method& m : methods) {
                const bool same =
                    m.id == std::string("kenlerp-0") || m.id == std::string("kenlerp-1");
                std::fprintf(
                    f, "<path class=\"origin\" data-method=\"%s\" stroke=\"%s\" %sd=\"%s\"/>\n",
                    m.id, m.color, same ? "stroke-dasharray=\"2 4\" " : "",
                    v.path(trace(m, origin)).c_str());
            }
            continue;
        }
        const Method& m = methods[std::size_t(i < 3 ? i : i - 1)];
        decorate(f, v, panel_h, xmax, ymin, m.title, m.note, m.color);
        draw_method(f, v, m);
    }
    double x = gap;
    const double y = height - legend / 2 + 4;
    for (const Method& m : methods) {
        std::fprintf(f,
                     "<line x1=\"%.0f\" y1=\"%.0f\" x2=\"%.0f\" y2=\"%.0f\" stroke=\"%s\" "
                     "stroke-width=\"3\"/>\n",
                     x, y - 4, x + 24, y - 4, m.color);
        page.text(f, x + 30, y, "h2", m.title);
        x += 166;
    }
    std::fprintf(f, "</svg>\n");
    if (std::fclose(f) != 0) {
        std::perror(out);
        return 1;
    }
    std::printf("wrote %s (%zu methods, %d frames each)\n", out, methods.size(), frames + 1);
}
