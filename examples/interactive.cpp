// Writes one self-contained HTML page (argv[1]; default: interactive.html next to this
// executable, i.e. in the build tree, never the current directory; open it in any browser, no
// network needed) with sliders for t and KenLERP's beta and a toggle per method.
// Every pose on the page is computed here, by dualquat, over a grid of t and beta and embedded
// as data; the page's script only projects the precomputed points and draws them.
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

constexpr double pi = 3.14159265358979323846;
constexpr int t_steps = 100;                         // t = 0, 0.01, ..., 1
constexpr double beta_min = -0.5, beta_step = 0.25;  // beta = -0.5, -0.25, ..., 2.5
constexpr int beta_count = 13;
constexpr double axis_len = 0.6;       // drawn length of the body's axes
constexpr V body_point{-0.6, 1.1, 0};  // the off-axis point (as in the SVG)

// One pose as 24 numbers: the world positions of the body origin, of the tips of its x, y, z
// axes and of the off-axis point; the dual quaternion (real w x y z, dual w x y z); the rotation
// angle in degrees.
void write_pose(std::FILE* f, const Pose& q, bool last) {
    const V pts[] = {V{0, 0, 0}, V{axis_len, 0, 0}, V{0, axis_len, 0}, V{0, 0, axis_len},
                     body_point};
    for (const V& p : pts) {
        const V w = dq::transform_point(q, p);
        std::fprintf(f, "%.4f,%.4f,%.4f,", w.x, w.y, w.z);
    }
    std::fprintf(f, "%.4f,%.4f,%.4f,%.4f,%.4f,%.4f,%.4f,%.4f,%.2f%s", q.real.w, q.real.x, q.real.y,
                 q.real.z, q.dual.w, q.dual.x, q.dual.y, q.dual.z,
                 2 * std::atan2(dq::norm(dq::vector_part(q.real)), std::fabs(q.real.w)) * 180 / pi,
                 last ? "" : ",");
}

void write_method(std::FILE* f, const char* id, const char* name, const char* color, int betas,
                  const std::function<Pose(double, double)>& at) {
    std::fprintf(f, "{\"id\":\"%s\",\"name\":\"%s\",\"color\":\"%s\",\"poses\":[", id, name, color);
    for (int j = 0; j < betas; ++j) {
        std::fprintf(f, "%s[", j == 0 ? "" : ",\n");
        for (int i = 0; i <= t_steps; ++i) {
            write_pose(f, at(double(i) / t_steps, beta_min + j * beta_step), i == t_steps);
        }
        std::fprintf(f, "]");
    }
    std::fprintf(f, "]}");
}

extern const char* const page_head;
extern const char* const page_script;

}  // namespace

int main(int argc, char** argv) {
    // Default: beside the executable (build/<preset>/examples/), so that running it from the
    // source tree leaves no untracked file there.
    std::string self = argc > 0 ? argv[0] : "";
    const std::size_t slash = self.find_last_of('/');
    const std::string default_out =
        (slash == std::string::npos ? std::string(".") : self.substr(0, slash)) +
        "/interactive.html";
    const char* out = argc > 1 ? argv[1] : default_out.c_str();
    // The motion of the SVG example: from A (identity) by 150 deg about the vertical line through
    // (2, 0, 0) and 1.5 along it.
    const Pose a = Pose::identity();
    const Pose b = dq::from_screw(
        dq::ScrewParametersd{150 * pi / 180, 1.5, V{0, 0, 1}, dq::cross(V{2, 0, 0}, V{0, 0, 1})});
    const dq::ScrewParametersd s = dq::to_screw(b * dq::conjugate(a));  // the axis, in world
    const V p0 = dq::cross(s.direction, s.moment), lo = p0 - s.direction,
            hi = p0 + 2.5 * s.direction;

    std::FILE* f = std::fopen(out, "w");
    if (f == nullptr) {
        std::perror(out);
        return 1;
    }
    std::fputs(page_head, f);
    std::fprintf(f, "<script>\nconst DATA = {\"version\":\"%d.%d.%d\",\"steps\":%d,\"beta\":[",
                 DUALQUAT_VERSION_MAJOR, DUALQUAT_VERSION_MINOR, DUALQUAT_VERSION_PATCH, t_steps);
    for (int j = 0; j < beta_count; ++j) {
        std::fprintf(f, "%s%g", j == 0 ? "" : ",", beta_min + j * beta_step);
    }
    std::fprintf(f, "],\"axis\":[%.4f,%.4f,%.4f,%.4f,%.4f,%.4f],\"methods\":[\n", lo.x, lo.y, lo.z,
                 hi.x, hi.y, hi.z);
    write_method(f, "sep", "SEP", "#1f77b4", 1,
                 [&](double t, double) { return dq::seplerp(a, b, t); });
    std::fputs(",\n", f);
    write_method(f, "dlb", "DLB", "#ff7f0e", 1, [&](double t, double) { return dq::dlb(a, b, t); });
    std::fputs(",\n", f);
    write_method(f, "sclerp", "ScLERP", "#9467bd", 1,
                 [&](double t, double) { return dq::sclerp(a, b, t); });
    std::fputs(",\n", f);
    write_method(f, "kenlerp", "KenLERP", "#e377c2", beta_count,
                 [&](double t, double beta) { return dq::kenlerp(a, b, t, beta); });
    std::fputs("]};\n</script>\n<script>\n", f);
    std::fputs(page_script, f);
    std::fputs("</script>\n</body>\n</html>\n", f);
    if (std::fclose(f) != 0) {
        std::perror(out);
        return 1;
    }
    std::printf("wrote %s: %d poses (t step 1/%d, beta %g..%g step %g); open it in a browser\n",
                out, 3 * (t_steps + 1) + beta_count * (t_steps + 1), t_steps, beta_min,
                beta_min + (beta_count - 1) * beta_step, beta_step);
}

namespace {

const char* const page_head = R"html(<!DOCTYPE html>
<html lang="en">
<head>
<meta charset="utf-8">
<title>dualquat: SEP, DLB, ScLERP and KenLERP side by side</title>
<style>
body { font: 14px Helvetica, Arial, sans-serif; margin: 16px; color: #222; background: #f4f4f4; }
h1 { font-size: 20px; margin: 0 0 4px; }
p.lead { margin: 0 0 12px; color: #444; max-width: 1180px; }
#wrap { display: flex; flex-wrap: wrap; gap: 16px; align-items: flex-start; }
canvas { background: #fff; border: 1px solid #bbb; cursor: grab; max-width: 100%; }
#controls { width: 390px; max-width: 100%; box-sizing: border-box; }
fieldset { border: 1px solid #bbb; background: #fff; margin: 0 0 10px; }
label.row { display: block; margin: 6px 0; }
input[type=range] { width: 100%; }
.swatch { display: inline-block; width: 22px; height: 4px; vertical-align: middle; margin: 0 6px; }
table { border-collapse: collapse; font: 12px monospace; background: #fff; }
td, th { padding: 2px 6px; border-bottom: 1px solid #eee; text-align: right; }
th { text-align: left; }
tr.dq td { color: #666; border: 0; }
#status { color: #888; font-size: 12px; }
button { margin: 2px 4px 2px 0; }
</style>
</head>
<body>
<h1>One screw motion, four interpolators</h1>
<p class="lead">From A (identity) to B: 150&deg; about the vertical screw axis (dashed) through
(2, 0, 0), and 1.5 along it. Solid: the body origin's path, dashed: an off-axis body point's,
bold up to the current t, dots every 1/10 of t (equal gaps: constant speed). The moving frame:
x red, y green, z blue. Drag the view to rotate it.</p>
<div id="wrap">
<canvas id="view"></canvas>
<div id="controls">
<fieldset><legend>Time and bias</legend>
<label class="row">t = <b id="t-value"></b><input type="range" id="t" min="0" value="60"></label>
<label class="row">KenLERP &beta; = <b id="beta-value"></b>
<input type="range" id="beta" min="0" value="4"></label>
<button id="play">Play</button><button id="top">Top view</button><button id="reset">3D view</button>
</fieldset>
<fieldset id="methods"><legend>Methods</legend></fieldset>
<fieldset><legend>Poses at t (from the C++ library)</legend><table id="readout"></table></fieldset>
</div>
</div>
<p id="status" data-state="loading">loading&hellip;</p>
)html";

const char* const page_script = R"js('use strict';
const statusEl = document.getElementById('status');
window.addEventListener('error', (e) => {
  statusEl.dataset.state = 'error';
  statusEl.textContent = 'script error: ' + e.message;
});
const N = 24;  // numbers per pose, see write_pose() in examples/interactive.cpp
const canvas = document.getElementById('view'), g = canvas.getContext('2d');
const dpr = window.devicePixelRatio || 1;  // sizes in CSS pixels; sharp on HiDPI
let W = 760, H = 680;
// At most 760 x 680, narrower when the window is (the side panel then wraps below the view,
// instead of being clipped).
function size() {
  const avail = document.getElementById('wrap').clientWidth - 2;  // minus the border
  W = Math.max(280, Math.min(760, avail));
  H = Math.round(W * 680 / 760);
  canvas.style.width = W + 'px'; canvas.style.height = H + 'px';
  canvas.width = Math.round(W * dpr); canvas.height = Math.round(H * dpr);
  fit = null;
}
const tSlider = document.getElementById('t'), betaSlider = document.getElementById('beta');
tSlider.max = DATA.steps;
betaSlider.max = DATA.beta.length - 1;
const shown = {};
for (const m of DATA.methods) {
  shown[m.id] = true;
  const label = document.createElement('label');
  label.className = 'row';
  label.innerHTML = '<input type="checkbox" checked><span class="swatch"></span>' + m.name +
                    (m.poses.length > 1 ? ' (uses &beta;)' : '');
  label.querySelector('.swatch').style.background = m.color;
  label.querySelector('input').addEventListener('change', (e) => {
    shown[m.id] = e.target.checked;
    draw();
  });
  document.getElementById('methods').appendChild(label);
}
const VIEW3D = [-0.3, 1.0];  // yaw about z, elevation (pi/2: top view)
let [yaw, elev] = VIEW3D, playing = false, draws = 0;

// The precomputed pose of method m at grid indices (ti, bi): an array of N numbers.
function pose(m, ti, bi) {
  const a = m.poses[Math.min(bi, m.poses.length - 1)];
  return a.slice(ti * N, ti * N + N);
}
// Orthographic view: turn by yaw about the vertical axis, tilt by elev (pi/2: top view).
function view(p) {
  const c = Math.cos(yaw), s = Math.sin(yaw);
  const x = c * p[0] - s * p[1], y = s * p[0] + c * p[1];
  return [x, y * Math.sin(elev) + p[2] * Math.cos(elev)];
}
let fit = null;
size();
const box = [Infinity, -Infinity, Infinity, -Infinity];  // world x, y range of all poses
for (const m of DATA.methods) for (const a of m.poses) for (let i = 0; i < a.length; i += 3) {
  if (i % N >= 15) continue;
  box[0] = Math.min(box[0], a[i]); box[1] = Math.max(box[1], a[i]);
  box[2] = Math.min(box[2], a[i + 1]); box[3] = Math.max(box[3], a[i + 1]);
}
function fitView() {  // scale and centre from the projected bounding box of all poses
  let x0 = Infinity, x1 = -Infinity, y0 = Infinity, y1 = -Infinity;
  for (const m of DATA.methods) for (const a of m.poses) for (let i = 0; i < a.length; i += N)
    for (let k = 0; k < 15; k += 3) {
      const q = view(a.slice(i + k, i + k + 3));
      x0 = Math.min(x0, q[0]); x1 = Math.max(x1, q[0]);
      y0 = Math.min(y0, q[1]); y1 = Math.max(y1, q[1]);
    }
  const k = 0.9 * Math.min(W / (x1 - x0), H / (y1 - y0));
  fit = { k, cx: (x0 + x1) / 2, cy: (y0 + y1) / 2 };
}
function px(p) {
  const q = view(p);
  return [W / 2 + fit.k * (q[0] - fit.cx), H / 2 - fit.k * (q[1] - fit.cy)];
}
function seg(a, b, color, width, dash) {
  const p = px(a), q = px(b);
  g.strokeStyle = color; g.lineWidth = width; g.setLineDash(dash || []);
  g.beginPath(); g.moveTo(p[0], p[1]); g.lineTo(q[0], q[1]); g.stroke();
}
function text(p, s, color) {
  const q = px(p);
  g.fillStyle = color; g.fillText(s, q[0] + 5, q[1] - 5);
}
function trace(m, bi, k, upto, color, width, dash) {  // path of point k over t = 0 .. upto
  g.strokeStyle = color; g.lineWidth = width; g.setLineDash(dash || []);
  g.beginPath();
  const a = m.poses[Math.min(bi, m.poses.length - 1)];
  for (let i = 0; i <= upto; ++i) {
    const q = px(a.slice(i * N + k, i * N + k + 3));
    if (i === 0) g.moveTo(q[0], q[1]); else g.lineTo(q[0], q[1]);
  }
  g.stroke();
}
// The body frame of pose q: its x, y, z axes, the line to the off-axis point, and a dot in the
// method's colour at each axis tip. Methods that reach nearly the same pose (ScLERP, DLB and
// KenLERP at beta = 1 differ by millimetres) would draw identical triads; each method's triad
// is drawn at its own length (scale), so that nested triads stay apart, told by the tip dots.
function frame(q, color, width, scale) {
  const o = q.slice(0, 3), s = scale || 1;
  const tip = (k) => o.map((v, i) => v + s * (q[k + i] - v));
  seg(o, q.slice(12, 15), color, width);
  for (const [k, c] of [[3, '#d62728'], [6, '#2ca02c'], [9, '#1f4fd6']]) {
    const t = tip(k);
    seg(o, t, c, width + 1);
    if (scale) {
      const p = px(t);
      g.fillStyle = color;
      g.beginPath(); g.arc(p[0], p[1], 3.5, 0, 2 * Math.PI); g.fill();
    }
  }
}
function draw() {
  if (!fit) fitView();
  const ti = +tSlider.value, bi = +betaSlider.value;
  document.getElementById('t-value').textContent = (ti / DATA.steps).toFixed(2);
  document.getElementById('beta-value').textContent = DATA.beta[bi].toFixed(2);
  g.setTransform(dpr, 0, 0, dpr, 0, 0);
  g.clearRect(0, 0, W, H);
  g.font = '13px Helvetica, Arial, sans-serif';
  const gx0 = Math.floor(box[0]), gx1 = Math.ceil(box[1]);
  const gy0 = Math.floor(box[2]), gy1 = Math.ceil(box[3]);
  for (let i = gx0; i <= gx1; ++i) seg([i, gy0, 0], [i, gy1, 0], '#e8e8e8', 1);  // grid, z = 0
  for (let i = gy0; i <= gy1; ++i) seg([gx0, i, 0], [gx1, i, 0], '#e8e8e8', 1);
  seg([0, 0, 0], [1, 0, 0], '#e99', 1); text([1, 0, 0], 'x', '#c66');
  seg([0, 0, 0], [0, 1, 0], '#9c9', 1); text([0, 1, 0], 'y', '#6a6');
  seg([0, 0, 0], [0, 0, 1], '#99e', 1); text([0, 0, 1], 'z', '#66c');
  const ax = DATA.axis;
  seg(ax.slice(0, 3), ax.slice(3, 6), '#333', 1.5, [8, 5]);
  text(ax.slice(3, 6), 'screw axis', '#333');
  const ends = DATA.methods[0];
  frame(pose(ends, 0, 0), '#aaa', 1); text(pose(ends, 0, 0), 'A', '#555');
  frame(pose(ends, DATA.steps, 0), '#aaa', 1); text(pose(ends, DATA.steps, 0), 'B', '#555');
  // Six columns; every row has six cells (the test counts them): the body origin under x y z,
  // the quaternions r and d under w x y z, the rotation angle in the first column.
  const rows = ['<tr><th>method / angle</th><th></th><th>w</th><th>x</th><th>y</th><th>z</th></tr>'];
  DATA.methods.forEach((m, index) => {
    if (!shown[m.id]) return;
    trace(m, bi, 0, DATA.steps, m.color + '55', 2);
    trace(m, bi, 12, DATA.steps, m.color + '55', 1.5, [6, 4]);
    trace(m, bi, 0, ti, m.color, 3.5);
    trace(m, bi, 12, ti, m.color, 2, [6, 4]);
    g.fillStyle = m.color;
    for (let i = 0; i <= DATA.steps; i += DATA.steps / 10) {
      const q = px(pose(m, i, bi));
      g.beginPath(); g.arc(q[0], q[1], 3, 0, 2 * Math.PI); g.fill();
    }
    const q = pose(m, ti, bi);
    frame(q, m.color, 2.5, 1 - 0.2 * index);
    const o = px(q);
    g.fillStyle = m.color;
    g.beginPath(); g.arc(o[0], o[1], 5, 0, 2 * Math.PI); g.fill();
    const f = (v) => (v < 0 ? '' : '&nbsp;') + v.toFixed(3);
    const cells = (a) => a.map((v) => '<td>' + f(v) + '</td>').join('');
    rows.push('<tr><th style="color:' + m.color + '">' + m.name + '</th><td>origin</td><td></td>' +
              cells(q.slice(0, 3)) + '</tr>' +
              '<tr class="dq"><td>' + q[23].toFixed(1) + '&deg;</td><td>r</td>' +
              cells(q.slice(15, 19)) + '</tr>' +
              '<tr class="dq"><td></td><td>&epsilon; d</td>' + cells(q.slice(19, 23)) + '</tr>');
  });
  document.getElementById('readout').innerHTML = rows.join('');
  const r = canvas.getBoundingClientRect();  // for the test's screenshot check
  statusEl.dataset.canvas =
      [r.left + scrollX, r.top + scrollY, r.width, r.height].map(Math.round).join(',');
  const root = document.documentElement;  // for the test's overflow check at 800 px
  statusEl.dataset.scrollWidth = String(root.scrollWidth);
  statusEl.dataset.clientWidth = String(root.clientWidth);
  statusEl.dataset.state = 'drawn';
  statusEl.dataset.draws = String(++draws);
  statusEl.textContent =
      'All poses computed by dualquat ' + DATA.version + ' (C++) and embedded in this page.';
}
tSlider.addEventListener('input', draw);
window.addEventListener('resize', () => { size(); draw(); });
betaSlider.addEventListener('input', draw);
function setView(v) { [yaw, elev] = v; fit = null; draw(); }
document.getElementById('top').addEventListener('click', () => setView([0, Math.PI / 2]));
document.getElementById('reset').addEventListener('click', () => setView(VIEW3D));
document.getElementById('play').addEventListener('click', (e) => {
  playing = !playing;
  e.target.textContent = playing ? 'Pause' : 'Play';
  if (playing) requestAnimationFrame(step);
});
function step() {
  if (!playing) return;
  tSlider.value = (+tSlider.value + 1) % (DATA.steps + 1);
  draw();
  requestAnimationFrame(step);
}
let drag = null;
canvas.addEventListener('pointerdown', (e) => {
  drag = [e.clientX, e.clientY, yaw, elev];
  canvas.setPointerCapture(e.pointerId);
});
canvas.addEventListener('pointerup', () => { drag = null; });
canvas.addEventListener('pointermove', (e) => {
  if (!drag) return;
  yaw = drag[2] + (e.clientX - drag[0]) * 0.01;
  elev = Math.max(0, Math.min(Math.PI / 2, drag[3] + (e.clientY - drag[1]) * 0.01));
  fit = null;
  draw();
});
if (location.hash === '#top') [yaw, elev] = [0, Math.PI / 2];
draw();
if (location.hash === '#selftest') {  // used by the test: every control, method, beta, view
  for (const id of ['top', 'reset', 'play', 'play']) document.getElementById(id).click();
  for (const box of document.querySelectorAll('#methods input')) { box.click(); box.click(); }
  for (const v of [[0, Math.PI / 2], VIEW3D]) {
    setView(v);
    for (let bi = 0; bi < DATA.beta.length; ++bi) for (let ti = 0; ti <= DATA.steps; ti += 5) {
      tSlider.value = ti; betaSlider.value = bi; draw();
    }
  }
  statusEl.dataset.selftest = 'passed';
}
)js";

}  // namespace
