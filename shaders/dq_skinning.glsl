// Dual-quaternion skinning (DQS) of one vertex with 4 influences, GLSL ES 3.00 / GLSL 3.30: the
// per-vertex kernel of <dualquat/skinning.hpp> (batch::skin_dq), the one accepted second copy of
// that formula, kept equal to it by tests/webgl (headless Chromium, transform feedback, against
// the CPU kernel). Math: docs/math.md §6, §8.1, §9.
//
// A bone is a unit dual quaternion r + eps d, each quaternion stored as vec4(x, y, z, w) (vector
// part in xyz, scalar in w: GLSL's convention; dualquat's Quaternion is {w, x, y, z}). Either
// sign. Weights need not sum to 1; at least one > 0.
//
//   b = sum_j w_j s_j zeta_j,  s_j = sign(r_j . r_p) (+1 at 0), p = the first largest weight
//   k = 2 / |b_r|^2;  x' = x + k (v x (v x x + w x + v_d) + w v_d - w_d v);  n' = n + k v x (v x n + w n)
//   (v, w, v_d, w_d of b: the transform of b / |b_r| without a square root; one effective
//   influence: b = that bone, k = 2)
//
// Include this text after the #version and precision lines.

void dq_skin_pivot(vec4 weights, out int pivot) {
    pivot = 0;
    float best = weights.x;
    if (weights.y > best) { best = weights.y; pivot = 1; }
    if (weights.z > best) { best = weights.z; pivot = 2; }
    if (weights.w > best) { pivot = 3; }
}

// The vertex's blended pose (b_real, b_dual, not normalized) and its k from its 4 bones.
void dq_skin_pose(vec4 real0, vec4 dual0, vec4 real1, vec4 dual1, vec4 real2, vec4 dual2,
                  vec4 real3, vec4 dual3, vec4 weights, out vec4 b_real, out vec4 b_dual,
                  out float k) {
    int p;
    dq_skin_pivot(weights, p);
    vec4 rp = p == 0 ? real0 : p == 1 ? real1 : p == 2 ? real2 : real3;
    vec4 dp = p == 0 ? dual0 : p == 1 ? dual1 : p == 2 ? dual2 : dual3;
    float wp = p == 0 ? weights.x : p == 1 ? weights.y : p == 2 ? weights.z : weights.w;
    float s0 = (dot(real0, rp) < 0.0 ? -1.0 : 1.0) * weights.x;
    float s1 = (dot(real1, rp) < 0.0 ? -1.0 : 1.0) * weights.y;
    float s2 = (dot(real2, rp) < 0.0 ? -1.0 : 1.0) * weights.z;
    float s3 = (dot(real3, rp) < 0.0 ? -1.0 : 1.0) * weights.w;
    vec4 br = s0 * real0 + s1 * real1 + s2 * real2 + s3 * real3;
    vec4 bd = s0 * dual0 + s1 * dual1 + s2 * dual2 + s3 * dual3;
    // One effective influence: the bone itself (as the CPU kernel does).
    bool one = weights.x + weights.y + weights.z + weights.w == wp;
    b_real = one ? rp : br;
    b_dual = one ? dp : bd;
    k = one ? 2.0 : 2.0 / dot(br, br);
}

vec3 dq_transform_point(vec4 b_real, vec4 b_dual, float k, vec3 x) {
    vec3 v = b_real.xyz;
    vec3 vd = b_dual.xyz;
    return x + k * (cross(v, cross(v, x) + b_real.w * x + vd) + b_real.w * vd - b_dual.w * v);
}

vec3 dq_rotate(vec4 b_real, float k, vec3 n) {
    vec3 u = cross(b_real.xyz, n) + b_real.w * n;
    return n + k * cross(b_real.xyz, u);
}
