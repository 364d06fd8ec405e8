// SEP(LERP): dualquat::seplerp against the textbook one (the article's Eqs. 1-3, acos SLERP).

#include "bench_baselines.hpp"
#include "bench_common.hpp"

namespace dqbench {
namespace {

template <class T>
void BM_seplerp(benchmark::State& state) {
    const auto& in = inputs<T>();
    for_each_pair(state, [&](std::size_t i) { return dq::seplerp(in.a[i], in.b[i], in.t[i]); });
}

const dqbench::Registrar rows{[] {
    const int s = dqbench::section::seplerp;
    dqbench::add(Row{"seplerp", "dualquat"}.versus("seplerp/textbook", 0.80).frame().in_section(s),
                 BM_seplerp<float>, BM_seplerp<double>);
}};

}  // namespace
}  // namespace dqbench
