// The small kernels against GLM 0.9.9.8: product, transform_point (GLM: dq * vec3) and
// normalize (GLM: q / |r|, which leaves the dual part unorthogonalized).

#include "bench_baselines.hpp"
#include "bench_common.hpp"

namespace dqbench {
namespace {

template <class T>
void BM_product(benchmark::State& state) {
    const auto& in = inputs<T>();
    for_each_pair(state, [&](std::size_t i) { return in.a[i] * in.b[i]; });
}

template <class T>
void BM_transform_point(benchmark::State& state) {
    const auto& in = inputs<T>();
    for_each_pair(state, [&](std::size_t i) { return dq::transform_point(in.a[i], in.points[i]); });
}

template <class T>
void BM_normalize(benchmark::State& state) {
    const auto& in = inputs<T>();
    for_each_pair(state, [&](std::size_t i) { return dq::normalize(in.raw[i]); });
}

const dqbench::Registrar rows{[] {
    const int s = dqbench::section::algebra;
    dqbench::add(Row{"product", "dualquat"}.versus("product/glm").in_section(s), BM_product<float>,
                 BM_product<double>);
    dqbench::add(Row{"transform_point", "dualquat"}.versus("transform_point/glm").in_section(s),
                 BM_transform_point<float>, BM_transform_point<double>);
    dqbench::add(Row{"normalize", "dualquat"}.versus("normalize/glm").in_section(s),
                 BM_normalize<float>, BM_normalize<double>);
}};

}  // namespace
}  // namespace dqbench
