// The baselines of bench_algebra.cpp, in a translation unit of their own: GCC's inliner budget is
// per translation unit (inline-unit-growth), and next to the library's always-inline kernels the
// baselines' products stopped being inlined (measured: textbook ScLERP 52 -> 66 ns). A user's
// own implementation would not share a file with ours either.

#include "bench_baselines.hpp"
#include "bench_common.hpp"

namespace dqbench {
namespace {

template <class T>
void BM_baseline_glm_product(benchmark::State& state) {
    const auto& in = inputs<T>();
    for_each_pair(state, [&](std::size_t i) { return in.ga[i] * in.gb[i]; });
}

template <class T>
void BM_baseline_glm_transform_point(benchmark::State& state) {
    const auto& in = inputs<T>();
    for_each_pair(state, [&](std::size_t i) { return in.ga[i] * in.gpoints[i]; });
}

template <class T>
void BM_baseline_glm_normalize(benchmark::State& state) {
    const auto& in = inputs<T>();
    for_each_pair(state, [&](std::size_t i) { return glm::normalize(in.graw[i]); });
}

const dqbench::Registrar rows{[] {
    const int s = dqbench::section::algebra;
    dqbench::add(Row{"product", "glm"}.as_baseline("GLM dualquat * dualquat").in_section(s),
                 BM_baseline_glm_product<float>, BM_baseline_glm_product<double>);
    dqbench::add(Row{"transform_point", "glm"}.as_baseline("GLM dualquat * vec3").in_section(s),
                 BM_baseline_glm_transform_point<float>, BM_baseline_glm_transform_point<double>);
    dqbench::add(Row{"normalize", "glm"}
                     .as_baseline("GLM normalize: q / |r|, dual part not orthogonalized")
                     .in_section(s),
                 BM_baseline_glm_normalize<float>, BM_baseline_glm_normalize<double>);
}};

}  // namespace
}  // namespace dqbench
