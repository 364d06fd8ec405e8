// The umbrella header stays light: <dualquat/dualquat.hpp> brings no string, container,
// algorithm, stream or memory header of the standard library, so that a translation unit with it
// compiles about as fast as one with GLM's dual quaternion (README "Functions"; batch, skinning,
// trajectory and io, which need them, are included by the user). Checked by libstdc++'s include
// guards at run time, so a heavier umbrella fails this test rather than the build; another
// standard library skips (exit 77).
#include <cstdio>

#include <dualquat/dualquat.hpp>

int main() {
#if defined(__GLIBCXX__)
    const char* const heavy[] = {
#if defined(_BASIC_STRING_H)
        "<string>",
#endif
#if defined(_STL_VECTOR_H)
        "<vector>",
#endif
#if defined(_STL_ALGO_H)
        "<algorithm>",
#endif
#if defined(_GLIBCXX_OSTREAM)
        "<ostream>",
#endif
#if defined(_GLIBCXX_MEMORY) || defined(_GLIBCXX_FUNCTIONAL)
        "<memory> or <functional>",
#endif
        nullptr
    };
    int found = 0;
    for (const char* const* h = heavy; *h != nullptr; ++h, ++found) {
        std::printf(
            "<dualquat/dualquat.hpp> includes %s: move what needs it out of the umbrella "
            "header\n",
            *h);
    }
    // The umbrella's functions are there (an empty header would pass the guards vacuously).
    const dualquat::DualQuaternionf a = dualquat::DualQuaternionf::identity();
    if (!(dualquat::sclerp_velocity(a, a, 0.5f).pose == a)) {
        std::printf("sclerp of the identity with itself is not the identity\n");
        return 1;
    }
    if (found == 0) std::printf("<dualquat/dualquat.hpp> brings no heavy standard header\n");
    return found == 0 ? 0 : 1;
#else
    std::printf("not libstdc++: its include guards are not known here\n");
    return 77;
#endif
}
