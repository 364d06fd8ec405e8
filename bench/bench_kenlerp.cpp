// KenLERP at beta = 0.5 and beta = 2, against dualquat::sclerp (bench_sclerp.cpp): the rotation
// is shared, only the translation is blended, so it should cost little more than ScLERP.

#include "bench_baselines.hpp"
#include "bench_common.hpp"

namespace dqbench {
namespace {

template <class T>
void BM_kenlerp_half(benchmark::State& state) {
    const auto& in = inputs<T>();
    for_each_pair(state,
                  [&](std::size_t i) { return dq::kenlerp(in.a[i], in.b[i], in.t[i], T(0.5)); });
}

template <class T>
void BM_kenlerp_two(benchmark::State& state) {
    const auto& in = inputs<T>();
    for_each_pair(state,
                  [&](std::size_t i) { return dq::kenlerp(in.a[i], in.b[i], in.t[i], T(2)); });
}

const dqbench::Registrar rows{[] {
    const int s = dqbench::section::kenlerp;
    dqbench::add(
        Row{"kenlerp_b0.5", "dualquat"}.versus("sclerp/dualquat", 1.15).frame().in_section(s),
        BM_kenlerp_half<float>, BM_kenlerp_half<double>);
    dqbench::add(Row{"kenlerp_b2", "dualquat"}.versus("sclerp/dualquat", 1.15).in_section(s),
                 BM_kenlerp_two<float>, BM_kenlerp_two<double>);
}};

}  // namespace
}  // namespace dqbench
