// The baselines of bench_dlb.cpp, in a translation unit of their own: GCC's inliner budget is
// per translation unit (inline-unit-growth), and next to the library's always-inline kernels the
// baselines' products stopped being inlined (measured: textbook ScLERP 52 -> 66 ns). A user's
// own implementation would not share a file with ours either.

#include "bench_baselines.hpp"
#include "bench_common.hpp"

namespace dqbench {
namespace {

template <class T>
void BM_baseline_glm_dlb(benchmark::State& state) {
    const auto& in = inputs<T>();
    for_each_pair(state, [&](std::size_t i) {
        return glm::normalize(glm::lerp(in.ga[i], in.gb[i], in.t[i]));
    });
}

const dqbench::Registrar rows{[] {
    const int s = dqbench::section::dlb;
    dqbench::add(
        Row{"dlb", "glm"}
            .as_baseline("GLM 0.9.9.8 normalize(lerp): / |r|, dual part not orthogonalized")
            .frame()
            .in_section(s),
        BM_baseline_glm_dlb<float>, BM_baseline_glm_dlb<double>);
}};

}  // namespace
}  // namespace dqbench
