// An engine-style loop on GLM types: two keyframe poses stored the way an engine stores them
// (glm::quat + glm::vec3, or a rigid glm::mat4) are blended once per frame with each
// interpolator, and the result is uploaded as a glm::mat4. No conversion code of our own: the
// adapter <dualquat/glm.hpp> does it, exactly, in every GLM configuration.
#include <array>
#include <cmath>
#include <cstdio>
#include <cstring>

#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/type_ptr.hpp>

#include <dualquat/glm.hpp>

namespace {

struct Keyframe {  // what the animation system stores
    glm::quat rotation;
    glm::vec3 position;
};

std::array<float, 16> g_uniform{};  // stand-in for glUniformMatrix4fv(loc, 1, GL_FALSE, ...)
void upload(const glm::mat4& model) {
    std::memcpy(g_uniform.data(), glm::value_ptr(model), sizeof g_uniform);
}

}  // namespace

int main() {
    const glm::vec3 up(0.0f, 1.0f, 0.0f);
    const Keyframe k0{glm::angleAxis(0.0f, up), glm::vec3(0.0f, 0.0f, 0.0f)};
    const Keyframe k1{glm::angleAxis(glm::radians(150.0f), up), glm::vec3(4.0f, 1.0f, 2.0f)};

    // Pose A with GLM's own constructor (rotate, then translate: our convention too) ...
    const glm::dualquat a(k0.rotation, k0.position);
    // ... pose B from a rigid model matrix, as a scene graph would hand it over.
    const glm::mat4 model_b =
        glm::translate(glm::mat4(1.0f), k1.position) * glm::mat4_cast(k1.rotation);
    const glm::dualquat b = dualquat::to_glm(dualquat::from_glm(model_b));

    const char* const names[] = {"sclerp", "seplerp", "dlb", "kenlerp(0.5)"};
    const glm::vec3 hand(1.0f, 0.0f, 0.0f);  // a point of the body, in body coordinates
    constexpr int frames = 4;
    float worst_end = 0.0f;
    std::printf("where the hand (1, 0, 0) goes, frame by frame\n");
    for (int frame = 0; frame <= frames; ++frame) {
        const float t = static_cast<float>(frame) / static_cast<float>(frames);
        const glm::dualquat poses[] = {dualquat::sclerp(a, b, t), dualquat::seplerp(a, b, t),
                                       dualquat::dlb(a, b, t), dualquat::kenlerp(a, b, t, 0.5f)};
        std::printf("t = %.2f", static_cast<double>(t));
        for (std::size_t i = 0; i < 4; ++i) {
            upload(dualquat::to_glm_mat4(poses[i]));  // what the shader gets
            const glm::vec3 p = dualquat::transform_point(poses[i], hand);
            std::printf("  %s (%5.2f %5.2f %5.2f)", names[i], static_cast<double>(p.x),
                        static_cast<double>(p.y), static_cast<double>(p.z));
            if (frame == frames) {  // every interpolator ends exactly at B
                for (int k = 0; k < 16; ++k) {
                    const float expected = glm::value_ptr(model_b)[k];
                    worst_end = std::fmax(
                        worst_end, std::fabs(g_uniform[static_cast<std::size_t>(k)] - expected));
                }
            }
        }
        std::printf("\n");
    }
    std::printf("largest difference of the uploaded matrices at t = 1 to B: %.3g\n",
                static_cast<double>(worst_end));
    return worst_end <= 1e-5f ? 0 : 1;
}
