// Consumer of an installed / add_subdirectory'd dualquat (see CMakeLists.txt here).
// Returns 0 iff transforming p by the pure translation (1,2,3) gives p + (1,2,3).
#include <cmath>

#include <dualquat/dualquat.hpp>

#ifdef DUALQUAT_PACKAGE_TEST_GLM
#include <dualquat/glm.hpp>  // the installed adapter, GLM reachable through dualquat::glm
#endif

namespace {
bool near(double a, double b) { return std::abs(a - b) <= 1e-12; }
}  // namespace

int main() {
    const auto dq = dualquat::from_rotation_translation(dualquat::Quaternion<double>{1, 0, 0, 0},
                                                        dualquat::Vector3<double>{1, 2, 3});
    const dualquat::Vector3<double> p{0.5, -4.0, 2.0};
    const dualquat::Vector3<double> q = dualquat::transform_point(dq, p);
    bool ok = near(q.x, p.x + 1.0) && near(q.y, p.y + 2.0) && near(q.z, p.z + 3.0);
#ifdef DUALQUAT_PACKAGE_TEST_GLM
    const glm::dvec3 g = dualquat::transform_point(dualquat::to_glm(dq), glm::dvec3{p.x, p.y, p.z});
    ok = ok && near(g.x, q.x) && near(g.y, q.y) && near(g.z, q.z);
#endif
    return ok ? 0 : 1;
}
