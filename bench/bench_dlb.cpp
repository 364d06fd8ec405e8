// DLB: dualquat::dlb (full unit normalization) against GLM 0.9.9.8's normalize(lerp(a, b, t)).

#include "bench_baselines.hpp"
#include "bench_common.hpp"

namespace dqbench {
namespace {

template <class T>
void BM_dlb(benchmark::State& state) {
    const auto& in = inputs<T>();
    for_each_pair(state, [&](std::size_t i) { return dq::dlb(in.a[i], in.b[i], in.t[i]); });
}

const dqbench::Registrar rows{[] {
    const int s = dqbench::section::dlb;
    dqbench::add(Row{"dlb", "dualquat"}.versus("dlb/glm", 1.10).frame().in_section(s),
                 BM_dlb<float>, BM_dlb<double>);
}};

}  // namespace
}  // namespace dqbench
