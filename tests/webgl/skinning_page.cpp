// Writes the WebGL2 page of the GPU skinning test and the CPU kernel's answers: a mesh skinned by
// batch::skin_dq and batch::skin_lbs in float, and a page that skins the same mesh in vertex
// shaders built from shaders/dq_skinning.glsl and shaders/lbs_skinning.glsl with transform
// feedback and writes what it read back into its DOM. check_webgl_skinning.py runs the page in
// headless Chromium and compares. The mesh is either generated (512 vertices, 4 influences, uint8
// joints, 32 bones within a half turn of each other, both signs) or, given CHARACTER (built with
// Assimp), the character's own: its bind-pose vertices, influences and the bones of its first
// animation halfway through (the rigid part for DQS, the skin matrices for LBS).
// usage: webgl_skinning_page SHADER_DIR OUT.html OUT_expected.json [CHARACTER]

#include <array>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <fstream>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include <dualquat/dualquat.hpp>
#include <dualquat/skinning.hpp>

#ifdef DUALQUAT_WEBGL_HAVE_ASSIMP
#include "support/assimp_rig.hpp"
#endif

namespace dq = dualquat;
namespace db = dualquat::batch;

namespace {

/// What the page and the CPU kernels skin: poses as DQs and as the rows of 3x4 matrices.
struct Mesh {
    std::size_t n = 0, bones = 0;
    std::vector<dq::DualQuaternionf> palette;
    std::vector<float> real, dual, rows;  // vec4(x, y, z, w) per quaternion; 3 rows per matrix
    std::vector<float> pos, nrm, w;
    std::vector<std::uint8_t> joints;

    void add_bone(const dq::DualQuaternionf& z, const std::array<float, 16>& m) {
        palette.push_back(z);
        real.insert(real.end(), {z.real.x, z.real.y, z.real.z, z.real.w});
        dual.insert(dual.end(), {z.dual.x, z.dual.y, z.dual.z, z.dual.w});
        rows.insert(rows.end(),
                    {m[0], m[4], m[8], m[12], m[1], m[5], m[9], m[13], m[2], m[6], m[10], m[14]});
        ++bones;
    }
};

std::string read(const std::string& path) {
    std::ifstream f(path);
    if (!f) {
        std::fprintf(stderr, "cannot read %s\n", path.c_str());
        std::exit(1);
    }
    std::stringstream s;
    s << f.rdbuf();
    return s.str();
}

template <class V>
std::string json(const V& v) {
    std::ostringstream s;
    s.precision(9);
    s << '[';
    for (std::size_t i = 0; i < v.size(); ++i) s << (i ? "," : "") << +v[i];
    s << ']';
    return s.str();
}

void generated_mesh(Mesh& mesh) {
    std::mt19937_64 bits(77);
    const auto uniform = [&](double lo, double hi) {
        return lo + (hi - lo) * static_cast<double>(bits() >> 11) * 0x1p-53;
    };
    for (std::size_t b = 0; b < 32; ++b) {
        const double ax = uniform(-1, 1), ay = uniform(-1, 1), az = uniform(-1, 1);
        const double len = std::sqrt(ax * ax + ay * ay + az * az) + 1e-12;
        const double half = 0.5 * uniform(0, 3.0);
        const dq::Quaternionf r{float(std::cos(half)), float(std::sin(half) * ax / len),
                                float(std::sin(half) * ay / len), float(std::sin(half) * az / len)};
        dq::DualQuaternionf z = dq::normalize(dq::from_rotation_translation(
            r, dq::Vector3f{float(uniform(-2, 2)), float(uniform(-2, 2)), float(uniform(-2, 2))}));
        if (b % 3 == 1) z = -z;  // both signs
        mesh.add_bone(z, dq::to_matrix(z));
    }
    mesh.n = 512;
    for (std::size_t i = 0; i < mesh.n; ++i) {
        for (int c = 0; c < 3; ++c) mesh.pos.push_back(float(uniform(-1, 1)));
        const double x = uniform(-1, 1), y = uniform(-1, 1), zz = uniform(-1, 1);
        const double l = std::sqrt(x * x + y * y + zz * zz) + 1e-12;
        mesh.nrm.insert(mesh.nrm.end(), {float(x / l), float(y / l), float(zz / l)});
        double ws[4], sum = 0;
        for (double& v : ws) sum += (v = uniform(0.01, 1));
        for (int k = 0; k < 4; ++k) {
            mesh.w.push_back(i % 17 == 0 ? (k == 2 ? 1.0f : 0.0f) : float(ws[k] / sum));
            mesh.joints.push_back(std::uint8_t(bits() % mesh.bones));
        }
    }
}

#ifdef DUALQUAT_WEBGL_HAVE_ASSIMP
/// The character's bind-pose mesh and its bones at the middle of its first animation.
bool character_mesh(const std::string& path, Mesh& mesh) {
    rig::Character c;
    if (!rig::load(path, c) || c.scene->mNumAnimations == 0) {
        std::fprintf(stderr, "%s: %s\n", path.c_str(),
                     c.error.empty() ? "no animation" : c.error.c_str());
        return false;
    }
    const aiAnimation* anim = c.scene->mAnimations[0];
    rig::Pose pose;
    if (!rig::pose_at(c, anim, 0.5 * anim->mDuration, pose) || c.bones() > 255) {
        std::fprintf(stderr, "%s: a bone does not split, or more than 255 bones\n", path.c_str());
        return false;
    }
    for (std::size_t b = 0; b < c.bones(); ++b) mesh.add_bone(pose.rigid[b], pose.matrices[b]);
    mesh.n = c.vertices();
    mesh.pos = c.pos;
    mesh.nrm = c.nrm;
    mesh.w = c.weights;
    for (const std::uint16_t j : c.joints) mesh.joints.push_back(std::uint8_t(j));
    std::printf("%s: %zu vertices, %zu bones, '%s' at %.1f ticks\n", path.c_str(), mesh.n,
                mesh.bones, anim->mName.C_Str(), 0.5 * anim->mDuration);
    return true;
}
#endif

}  // namespace

int main(int argc, char** argv) {
    if (argc != 4 && argc != 5) {
        std::fprintf(stderr, "usage: %s SHADER_DIR OUT.html OUT_expected.json [CHARACTER]\n",
                     argv[0]);
        return 2;
    }
    Mesh mesh;
    if (argc == 5) {
#ifdef DUALQUAT_WEBGL_HAVE_ASSIMP
        if (!character_mesh(argv[4], mesh)) return 1;
#else
        std::fprintf(stderr, "built without Assimp: no CHARACTER\n");
        return 2;
#endif
    } else {
        generated_mesh(mesh);
    }
    const std::size_t n = mesh.n, bones = mesh.bones;
    const std::vector<float>& pos = mesh.pos;
    const std::vector<float>& nrm = mesh.nrm;
    const std::vector<float>& w = mesh.w;
    const std::vector<std::uint8_t>& joints = mesh.joints;
    const std::vector<float>& rows = mesh.rows;
    const std::vector<float>& real = mesh.real;
    const std::vector<float>& dual = mesh.dual;
    const std::vector<dq::DualQuaternionf>& palette = mesh.palette;
    std::vector<db::Matrix3x4<float>> mats(bones);
    for (std::size_t b = 0; b < bones; ++b) {
        for (std::size_t e = 0; e < 12; ++e) mats[b][e] = rows[12 * b + e];
    }
    const db::Influences<std::uint8_t, float> inf{joints.data(), 4, w.data(), 16, 4};
    const db::SkinInput<float> in{{pos.data()}, {nrm.data()}, {}};
    std::vector<float> dq_pos(3 * n), dq_nrm(3 * n), lbs_pos(3 * n), lbs_nrm(3 * n);
    db::skin_dq(palette.data(), inf, in, {{dq_pos.data()}, {dq_nrm.data()}, {}}, bones, n);
    db::skin_lbs(mats.data(), inf, in, {{lbs_pos.data()}, {lbs_nrm.data()}, {}}, bones, n);

    const std::string dir = argv[1];
    std::ofstream page(argv[2]);
    page
        << R"(<!DOCTYPE html><html><head><meta charset="utf-8"><title>dualquat GPU skinning test</title></head><body>
<div id="status" data-state="loading"></div><pre id="result"></pre>
<script type="text/plain" id="dq_glsl">)"
        << read(dir + "/dq_skinning.glsl") << R"(</script>
<script type="text/plain" id="lbs_glsl">)"
        << read(dir + "/lbs_skinning.glsl") << R"(</script>
<script type="application/json" id="data">{"n":)"
        << n << ",\"bones\":" << bones << ",\"pos\":" << json(pos) << ",\"nrm\":" << json(nrm)
        << ",\"weights\":" << json(w) << ",\"joints\":" << json(joints)
        << ",\"real\":" << json(real) << ",\"dual\":" << json(dual) << ",\"rows\":" << json(rows)
        << R"(}</script>
<script>
const status = document.getElementById('status');
window.addEventListener('error', e => { status.dataset.state = 'error'; status.textContent = String(e.message); });
const D = JSON.parse(document.getElementById('data').textContent);
const HEAD = '#version 300 es\nprecision highp float;\nprecision highp int;\n';
const COMMON = `in vec3 a_pos; in vec3 a_nrm; in uvec4 a_joints; in vec4 a_weights;
out vec3 v_pos; out vec3 v_nrm;\n`;
const DQ_MAIN = `uniform vec4 u_real[${D.bones}]; uniform vec4 u_dual[${D.bones}];
void main() {
  ivec4 j = ivec4(a_joints);
  vec4 br, bd;
  float k;
  dq_skin_pose(u_real[j.x], u_dual[j.x], u_real[j.y], u_dual[j.y], u_real[j.z], u_dual[j.z],
               u_real[j.w], u_dual[j.w], a_weights, br, bd, k);
  v_pos = dq_transform_point(br, bd, k, a_pos);
  v_nrm = dq_rotate(br, k, a_nrm);
  gl_Position = vec4(0.0); gl_PointSize = 1.0;
}`;
const LBS_MAIN = `uniform vec4 u_rows[${3 * D.bones}];
void main() {
  ivec4 j = ivec4(a_joints);
  vec4 r0[3] = vec4[3](u_rows[3*j.x], u_rows[3*j.x+1], u_rows[3*j.x+2]);
  vec4 r1[3] = vec4[3](u_rows[3*j.y], u_rows[3*j.y+1], u_rows[3*j.y+2]);
  vec4 r2[3] = vec4[3](u_rows[3*j.z], u_rows[3*j.z+1], u_rows[3*j.z+2]);
  vec4 r3[3] = vec4[3](u_rows[3*j.w], u_rows[3*j.w+1], u_rows[3*j.w+2]);
  vec4 m[3];
  lbs_blend(r0, r1, r2, r3, a_weights, m);
  v_pos = lbs_transform_point(m, a_pos);
  v_nrm = lbs_transform_vector(m, a_nrm);
  gl_Position = vec4(0.0); gl_PointSize = 1.0;
}`;
const FS = HEAD + 'out vec4 o; void main() { o = vec4(0.0); }';
function run(gl, lib, main, uniforms) {
  const sh = (type, src) => { const s = gl.createShader(type); gl.shaderSource(s, src); gl.compileShader(s);
    if (!gl.getShaderParameter(s, gl.COMPILE_STATUS)) throw new Error('shader: ' + gl.getShaderInfoLog(s)); return s; };
  const p = gl.createProgram();
  gl.attachShader(p, sh(gl.VERTEX_SHADER, HEAD + lib + COMMON + main));
  gl.attachShader(p, sh(gl.FRAGMENT_SHADER, FS));
  gl.transformFeedbackVaryings(p, ['v_pos', 'v_nrm'], gl.INTERLEAVED_ATTRIBS);
  gl.linkProgram(p);
  if (!gl.getProgramParameter(p, gl.LINK_STATUS)) throw new Error('link: ' + gl.getProgramInfoLog(p));
  gl.useProgram(p);
  const vao = gl.createVertexArray(); gl.bindVertexArray(vao);
  const attr = (name, data, size, type, integer) => {
    const loc = gl.getAttribLocation(p, name); if (loc < 0) throw new Error('no attribute ' + name);
    const b = gl.createBuffer(); gl.bindBuffer(gl.ARRAY_BUFFER, b); gl.bufferData(gl.ARRAY_BUFFER, data, gl.STATIC_DRAW);
    gl.enableVertexAttribArray(loc);
    if (integer) gl.vertexAttribIPointer(loc, size, type, 0, 0); else gl.vertexAttribPointer(loc, size, type, false, 0, 0);
  };
  attr('a_pos', new Float32Array(D.pos), 3, gl.FLOAT, false);
  attr('a_nrm', new Float32Array(D.nrm), 3, gl.FLOAT, false);
  attr('a_joints', new Uint8Array(D.joints), 4, gl.UNSIGNED_BYTE, true);
  attr('a_weights', new Float32Array(D.weights), 4, gl.FLOAT, false);
  for (const [name, values] of Object.entries(uniforms)) gl.uniform4fv(gl.getUniformLocation(p, name + '[0]'), new Float32Array(values));
  const out = gl.createBuffer(); gl.bindBuffer(gl.TRANSFORM_FEEDBACK_BUFFER, out);
  gl.bufferData(gl.TRANSFORM_FEEDBACK_BUFFER, D.n * 6 * 4, gl.STATIC_READ);
  const tf = gl.createTransformFeedback(); gl.bindTransformFeedback(gl.TRANSFORM_FEEDBACK, tf);
  gl.bindBufferBase(gl.TRANSFORM_FEEDBACK_BUFFER, 0, out);
  gl.enable(gl.RASTERIZER_DISCARD);
  gl.beginTransformFeedback(gl.POINTS); gl.drawArrays(gl.POINTS, 0, D.n); gl.endTransformFeedback();
  gl.disable(gl.RASTERIZER_DISCARD);
  gl.bindTransformFeedback(gl.TRANSFORM_FEEDBACK, null);
  const r = new Float32Array(D.n * 6);
  gl.bindBuffer(gl.TRANSFORM_FEEDBACK_BUFFER, out); gl.getBufferSubData(gl.TRANSFORM_FEEDBACK_BUFFER, 0, r);
  const e = gl.getError(); if (e !== gl.NO_ERROR) throw new Error('GL error ' + e);
  return Array.from(r);
}
const gl = document.createElement('canvas').getContext('webgl2');
if (!gl) { status.dataset.state = 'no-webgl2'; }
else {
  const dq = run(gl, document.getElementById('dq_glsl').textContent, DQ_MAIN, {u_real: D.real, u_dual: D.dual});
  const lbs = run(gl, document.getElementById('lbs_glsl').textContent, LBS_MAIN, {u_rows: D.rows});
  document.getElementById('result').textContent = JSON.stringify({dq, lbs});
  status.dataset.state = 'done';
  status.dataset.renderer = gl.getParameter(gl.RENDERER);
}
</script></body></html>
)";
    std::ofstream(argv[3]) << "{\"dq_pos\":" << json(dq_pos) << ",\"dq_nrm\":" << json(dq_nrm)
                           << ",\"lbs_pos\":" << json(lbs_pos) << ",\"lbs_nrm\":" << json(lbs_nrm)
                           << "}\n";
    std::printf("wrote %s and %s\n", argv[2], argv[3]);
    return 0;
}
