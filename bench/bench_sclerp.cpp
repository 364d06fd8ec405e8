// ScLERP: dualquat::sclerp against the textbook one (the article's Eq. 11 + 13 + 14, acos).
// One operation per iteration on 1024 fixed-seed pose pairs (bench_common.hpp).

#include "bench_baselines.hpp"
#include "bench_common.hpp"

namespace dqbench {
namespace {

template <class T>
void BM_sclerp(benchmark::State& state) {
    const auto& in = inputs<T>();
    for_each_pair(state, [&](std::size_t i) { return dq::sclerp(in.a[i], in.b[i], in.t[i]); });
}

const dqbench::Registrar rows{[] {
    const int s = dqbench::section::sclerp;
    dqbench::add(Row{"sclerp", "dualquat"}.versus("sclerp/textbook", 0.70).frame().in_section(s),
                 BM_sclerp<float>, BM_sclerp<double>);
}};

}  // namespace
}  // namespace dqbench
