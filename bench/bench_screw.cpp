// Screw parameters: dualquat::to_screw (atan2, no division by sin(theta/2)) against the
// article's Eq. 11 (acos), and dualquat::from_screw (Eq. 10).

#include "bench_baselines.hpp"
#include "bench_common.hpp"

namespace dqbench {
namespace {

template <class T>
void BM_to_screw(benchmark::State& state) {
    const auto& in = inputs<T>();
    for_each_pair(state, [&](std::size_t i) { return dq::to_screw(in.a[i]); });
}

template <class T>
void BM_from_screw(benchmark::State& state) {
    const auto& in = inputs<T>();
    for_each_pair(state, [&](std::size_t i) { return dq::from_screw(in.screws[i]); });
}

const dqbench::Registrar rows{[] {
    const int s = dqbench::section::screw;
    dqbench::add(Row{"to_screw", "dualquat"}.versus("to_screw/textbook").in_section(s),
                 BM_to_screw<float>, BM_to_screw<double>);
    dqbench::add(Row{"from_screw", "dualquat"}.describe("Eq. 10").in_section(s),
                 BM_from_screw<float>, BM_from_screw<double>);
}};

}  // namespace
}  // namespace dqbench
