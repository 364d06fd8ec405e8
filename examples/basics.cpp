// The first tour of dualquat: build two poses, convert them, move points, and compare the four
// interpolators (SEP, DLB, ScLERP, KenLERP) along the same motion.
#include <cmath>
#include <cstdio>

#include <dualquat/dualquat.hpp>

namespace dq = dualquat;
using V = dq::Vector3d;

int main() {
    constexpr double deg = 3.14159265358979323846 / 180.0;

    // A pose is "rotate, then translate": x' = R x + t.
    const dq::DualQuaterniond a = dq::DualQuaterniond::identity();
    const dq::DualQuaterniond b = dq::from_rotation_translation(
        dq::from_axis_angle(V{0, 0, 1}, 150 * deg), V{2 + std::sqrt(3.0), -1, 1.5});

    // Conversions: translation, 4x4 matrix (column-major), screw parameters.
    const V t = dq::translation(b);
    const auto m = dq::to_matrix(b);
    const dq::ScrewParametersd s = dq::to_screw(b);
    const V p0 = dq::cross(s.direction, s.moment);  // the point of the screw axis nearest 0
    std::printf("B: t = (%.2f, %.2f, %.2f), matrix column 3 = (%.2f, %.2f, %.2f)\n", t.x, t.y, t.z,
                m[12], m[13], m[14]);
    std::printf(
        "B as a screw: %.1f deg about the line along z through (%.2f, %.2f), %.2f along it\n",
        s.angle / deg, p0.x, p0.y, s.distance);

    // Points get rotation and translation, directions only the rotation.
    const V p = dq::transform_point(b, V{1, 0, 0});
    const V v = dq::transform_vector(b, V{1, 0, 0});
    std::printf("B moves the point (1, 0, 0) to (%.2f, %.2f, %.2f)", p.x, p.y, p.z);
    std::printf(" and the direction (1, 0, 0) to (%.2f, %.2f, %.2f)\n\n", v.x, v.y, v.z);

    // The rotation angle and the body origin at time t, for each interpolator.
    std::printf(
        "   t  angle: ScLERP   DLB | origin: SEP       | DLB               |"
        " ScLERP            | KenLERP beta=2\n");
    for (int i = 0; i <= 4; ++i) {
        const double u = i / 4.0;
        const dq::DualQuaterniond poses[] = {dq::seplerp(a, b, u), dq::dlb(a, b, u),
                                             dq::sclerp(a, b, u), dq::kenlerp(a, b, u, 2.0)};
        std::printf("%4.2f %12.1f %6.1f", u, dq::to_screw(poses[2]).angle / deg,
                    dq::to_screw(poses[1]).angle / deg);
        for (const dq::DualQuaterniond& q : poses) {
            const V o = dq::translation(q);
            std::printf(" | %5.2f %5.2f %5.2f", o.x, o.y, o.z);
        }
        std::printf("\n");
    }
    // SEP, ScLERP and KenLERP share the rotation (constant angular speed); DLB lags and leads.
    // SEP moves the origin on the straight chord, ScLERP on the screw's helix, KenLERP with
    // beta = 2 bulges beyond the helix, twice as far from the chord.
}
