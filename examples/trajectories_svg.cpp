// Writes an SVG (argv[1]; default: trajectories.svg next to this executable, in the build tree)
// comparing SEP, DLB, ScLERP and KenLERP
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
// The tick labels sit outside the plot area, left and below, where no path or frame can cover
// them: the label gutters' widths.
constexpr double y_gutter = 22, x_gutter = 18;

std::vector<V> trace(const Method& m, const V& body) {
    std::vector<V> pts;
    for (int i = 0; i <= samples; ++i) {
        pts.push_back(dq::transform_point(m.at(double(i) / samples), body));
    }
    return pts;
}

struct View {  // world (x, y) -> pixels: the same scale in every panel, y up
    double left, top, scale, xmin, ymax;
    double px(const V& p) const { return left + pad + y_gutter + (p.x - xmin) * scale; }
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

// The plot area with a unit grid (the lines x = 0 and y = 0 darker, under the paths), the tick
// labels outside it (left and below: nothing is drawn there), the screw axis (perpendicular to
// the page) and the panel title.
void decorate(std::FILE* f, const View& v, double h, double xmax, double ymin, const char* title,
              const char* note, const char* color) {
    std::fprintf(f,
                 "<rect x=\"%.1f\" y=\"%.1f\" width=\"%.0f\" height=\"%.0f\" class=\"panel\"/>\n",
                 v.left, v.top, panel_w, h);
    std::fprintf(f, "<text x=\"%.1f\" y=\"%.1f\" class=\"title\" fill=\"%s\">%s</text>\n",
                 v.left + 10, v.top + 21, color, title);
    v.text(f, v.left + 10, v.top + 39, "note", note);
    const double x0 = v.px(V{v.xmin, 0, 0}), x1 = v.px(V{xmax, 0, 0});
    const double y0 = v.py(V{0, v.ymax, 0}), y1 = v.py(V{0, ymin, 0});
    std::fprintf(f, "<rect x=\"%.1f\" y=\"%.1f\" width=\"%.1f\" height=\"%.1f\" class=\"plot\"/>\n",
                 x0, y0, x1 - x0, y1 - y0);
    char n[8];
    for (int k = int(std::ceil(v.xmin)); k <= int(std::floor(xmax)); ++k) {
        std::snprintf(n, sizeof n, "%d", k);
        v.line(f, V{double(k), ymin, 0}, V{double(k), v.ymax, 0}, k == 0 ? "zero" : "grid");
        std::fprintf(f, "<line x1=\"%.1f\" y1=\"%.1f\" x2=\"%.1f\" y2=\"%.1f\" class=\"axis\"/>\n",
                     v.px(V{double(k), 0, 0}), y1, v.px(V{double(k), 0, 0}), y1 + 4);
        v.text(f, v.px(V{double(k), 0, 0}), y1 + 15, "tick", n);
    }
    for (int k = int(std::ceil(ymin)); k <= int(std::floor(v.ymax)); ++k) {
        std::snprintf(n, sizeof n, "%d", k);
        v.line(f, V{v.xmin, double(k), 0}, V{xmax, double(k), 0}, k == 0 ? "zero" : "grid");
        std::fprintf(f, "<line x1=\"%.1f\" y1=\"%.1f\" x2=\"%.1f\" y2=\"%.1f\" class=\"axis\"/>\n",
                     x0 - 4, v.py(V{0, double(k), 0}), x0, v.py(V{0, double(k), 0}));
        v.text(f, x0 - 7, v.py(V{0, double(k), 0}) + 4, "tick ytick", n);
    }
    v.text(f, x1 + 4, y1 + 15, "axlabel", "x");
    v.text(f, x0 + 4, y0 + 12, "axlabel", "y");  // inside the corner: the paths stay clear of it
    const V axis{2, 0, 0};                       // where the screw axis pierces the page
    std::fprintf(f,
                 "<circle cx=\"%.1f\" cy=\"%.1f\" r=\"5\" class=\"screw\"/><circle cx=\"%.1f\" "
                 "cy=\"%.1f\" r=\"1.5\"/>\n",
                 v.px(axis), v.py(axis), v.px(axis), v.py(axis));
    v.text(f, v.px(axis) + 8, v.py(axis) - 8, "note", "screw axis");
}

// Rings where a constant-speed motion along the same path (ScLERP) is at t = k / frames, with a
// line to where `m` is: the gaps show an uneven speed.
void draw_speed_reference(std::FILE* f, const View& v, const Method& m, const Method& reference) {
    for (int k = 1; k < frames; ++k) {
        const double t = double(k) / frames;
        const V o = dq::transform_point(m.at(t), origin);
        const V r = dq::transform_point(reference.at(t), origin);
        v.line(f, o, r, "lag");
        std::fprintf(f, "<circle cx=\"%.1f\" cy=\"%.1f\" r=\"5\" stroke=\"%s\" class=\"ring\"/>\n",
                     v.px(r), v.py(r), reference.color);
    }
}

// Rotation angle in degrees of a pose (A is the identity: the angle travelled).
double angle_deg(const Pose& q) {
    return 2 * std::atan2(dq::norm(dq::vector_part(q.real)), std::fabs(q.real.w)) * 180 / pi;
}

// An inset plot of angle(t) - t angle(1) for `m` against the constant-speed line (0): DLB's
// uneven speed as a curve, in the corner (x, y) of the panel that the paths leave empty.
void draw_speed_inset(std::FILE* f, double x, double y, const Method& m, const Method& reference) {
    const double w = 112, h = 56, top = 16;  // plot below a title line
    const double total = angle_deg(m.at(1));
    double lo = 0, hi = 0;
    std::vector<double> dev;
    for (int i = 0; i <= samples; ++i) {
        const double t = double(i) / samples;
        dev.push_back(angle_deg(m.at(t)) - t * total);
        lo = std::min(lo, dev.back()), hi = std::max(hi, dev.back());
    }
    const double span = std::max(1.0, std::ceil(std::max(-lo, hi)));
    const auto X = [&](double t) { return x + 22 + t * (w - 26); };
    const auto Y = [&](double d) { return y + top + h / 2 - d / span * (h / 2 - 6); };
    std::fprintf(f,
                 "<rect x=\"%.1f\" y=\"%.1f\" width=\"%.0f\" height=\"%.0f\" class=\"inset\"/>\n",
                 x, y, w, top + h);
    std::fprintf(
        f, "<text x=\"%.1f\" y=\"%.1f\" class=\"small\">angle \u2212 t\u00b7%.0f\u00b0</text>\n",
        x + 4, y + 11, total);
    std::fprintf(f,
                 "<line x1=\"%.1f\" y1=\"%.1f\" x2=\"%.1f\" y2=\"%.1f\" stroke=\"%s\" "
                 "stroke-width=\"2\"/>\n",
                 X(0), Y(0), X(1), Y(0), reference.color);
    std::string d;
    char buf[40];
    for (int i = 0; i <= samples; ++i) {
        std::snprintf(buf, sizeof buf, "%s%.1f %.1f", d.empty() ? "M" : " L",
                      X(double(i) / samples), Y(dev[std::size_t(i)]));
        d += buf;
    }
    std::fprintf(f, "<path class=\"curve\" stroke=\"%s\" d=\"%s\"/>\n", m.color, d.c_str());
    std::fprintf(f, "<text x=\"%.1f\" y=\"%.1f\" class=\"small ytick\">0</text>\n", X(0) - 3,
                 Y(0) + 3);
    std::fprintf(f, "<text x=\"%.1f\" y=\"%.1f\" class=\"small ytick\">%+.0f\u00b0</text>\n",
                 X(0) - 3, Y(lo < 0 ? -span : span) + 3, lo < 0 ? -span : span);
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
    // Default: beside the executable, so that running it from the source tree leaves no file.
    const std::string self = argc > 0 ? argv[0] : "";
    const std::size_t slash = self.find_last_of('/');
    const std::string default_out =
        (slash == std::string::npos ? std::string(".") : self.substr(0, slash)) +
        "/trajectories.svg";
    const char* out = argc > 1 ? argv[1] : default_out.c_str();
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
        {"dlb", "DLB", "on the screw, uneven speed (rings: ScLERP)", "#ff7f0e",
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
    xmin = std::floor(xmin * 2) / 2, ymin = std::floor(ymin * 2) / 2;  // the grid fits in
    const double scale = (panel_w - 2 * pad - y_gutter) / (xmax - xmin);
    const double panel_h = head + (ymax - ymin) * scale + x_gutter + pad;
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
                 ".tick{text-anchor:middle}.ytick{text-anchor:end}.axis{stroke:#999}"
                 ".plot{fill:none;stroke:#ccc}.grid{stroke:#eee}.zero{stroke:#bbb}"
                 ".screw{fill:none;stroke:#333}.ring{fill:none;stroke-width:1.5}"
                 ".lag{stroke:#333;stroke-width:1}.inset{fill:#fafafa;stroke:#ccc}"
                 ".small{font-size:10px;fill:#555}.curve{fill:none;stroke-width:2}"
                 ".origin.band{stroke-width:8;stroke-opacity:0.35}"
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
              "along it. Solid: body origin; dashed: an off-axis point; the body at "
              "t = 0, 1/8, \u2026, 1 (x axis red, y green).");
    page.text(
        f, gap, 68, "h2",
        "Equal gaps between the frames mean constant speed; rings: where ScLERP (constant "
        "speed) is at the same t. KenLERP's \u03b2 dials the path from the chord to the screw "
        "and beyond.");
    // Row 1: SEP, DLB, ScLERP and all origin paths; row 2: KenLERP beta = 0, 0.5, 1, 2.
    for (int i = 0; i < 8; ++i) {
        const View v{gap + (i % 4) * (panel_w + gap), intro + (i >= 4 ? 1 : 0) * (panel_h + gap),
                     scale, xmin, ymax};
        const Method& dlb = methods[1];
        const Method& sclerp = methods[2];
        if (i == 3) {
            decorate(f, v, panel_h, xmax, ymin, "All origin paths",
                     "ScLERP wide, DLB thin on it; KenLERP 0, 1 dotted", "#333");
            // ScLERP first, as a wide translucent band, so that DLB (on the same path) shows on
            // top of it; the methods that coincide with others dotted; then the speed rings.
            for (const std::size_t k : {2u, 0u, 4u, 6u, 3u, 5u, 1u}) {  // DLB last, on top
                const Method& m = methods[k];
                std::fprintf(
                    f, "<path class=\"origin%s\" data-method=\"%s\" stroke=\"%s\" %sd=\"%s\"/>\n",
                    k == 2 ? " band" : "", m.id, m.color,
                    k == 3 || k == 5 ? "stroke-dasharray=\"2 4\" " : "",
                    v.path(trace(m, origin)).c_str());
            }
            draw_speed_reference(f, v, dlb, sclerp);
            for (int k = 1; k < frames; ++k) {
                const V o = dq::transform_point(dlb.at(double(k) / frames), origin);
                std::fprintf(f,
                             "<circle cx=\"%.1f\" cy=\"%.1f\" r=\"3\" fill=\"%s\" "
                             "class=\"dot\"/>\n",
                             v.px(o), v.py(o), dlb.color);
            }
            continue;
        }
        const Method& m = methods[std::size_t(i < 3 ? i : i - 1)];
        decorate(f, v, panel_h, xmax, ymin, m.title, m.note, m.color);
        draw_method(f, v, m);
        if (i == 1) {
            draw_speed_reference(f, v, m, sclerp);
            // bottom left of the plot, where the paths leave room
            draw_speed_inset(f, v.px(V{xmin, 0, 0}) + 4, v.py(V{0, ymin, 0}) - 76, m, sclerp);
        }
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
