// Linear blend skinning (LBS) of one vertex with 4 influences, GLSL ES 3.00 / GLSL 3.30: the
// kernel of batch::skin_lbs (<dualquat/skinning.hpp>), checked against it by tests/webgl. A bone
// is a 3x4 matrix [A | t] given as its three rows (vec4 each, the batch::Matrix3x4 layout):
// x'_i = row_i . (x, 1). M = sum_j w_j M_j; x' = M (x, 1); n' = A n (not normalized).

void lbs_blend(vec4 rows0[3], vec4 rows1[3], vec4 rows2[3], vec4 rows3[3], vec4 weights,
               out vec4 m[3]) {
    for (int i = 0; i < 3; ++i) {
        m[i] = weights.x * rows0[i] + weights.y * rows1[i] + weights.z * rows2[i] +
               weights.w * rows3[i];
    }
}

vec3 lbs_transform_point(vec4 m[3], vec3 x) {
    vec4 h = vec4(x, 1.0);
    return vec3(dot(m[0], h), dot(m[1], h), dot(m[2], h));
}

vec3 lbs_transform_vector(vec4 m[3], vec3 n) {
    return vec3(dot(m[0].xyz, n), dot(m[1].xyz, n), dot(m[2].xyz, n));
}
